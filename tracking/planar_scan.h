#pragma once
// A planar range scan of what stands round the robot: a 2-D laser scanner's (sim/laser_scanner.h)
// or one made from the stereo depth (tracking/depth_scan.h). Plain data, no MuJoCo, so a
// controller reads a real robot's scan the same way.
//
// Sensor frame: level, at (origin_forward_m, origin_left_m) in the robot frame, x forward and
// y left as the robot's (no yaw of its own). Beam i looks along angle_min_rad + i * angle_step_rad
// (counter-clockwise from forward) and reads ranges_m[i]: the distance from the sensor origin to the
// nearest return, or +infinity when nothing lies between range_min_m and range_max_m.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "tracking/types.h"

namespace followsim {

struct PlanarScan {
  static constexpr double kNoReturn = std::numeric_limits<double>::infinity();

  double stamp_s = 0;      // when it was taken
  Odometry odom;           // the robot's odometry then (a controller moves the returns to its own now)
  double origin_forward_m = 0, origin_left_m = 0;  // sensor origin in the robot frame
  double height_m = 0;     // beam plane above the floor (a depth scan: its band's middle)
  double angle_min_rad = 0, angle_step_rad = 0;
  double range_min_m = 0, range_max_m = 0;
  std::vector<double> ranges_m;  // one per beam; kNoReturn for none

  bool empty() const { return ranges_m.empty(); }
  double angle(std::size_t i) const { return angle_min_rad + static_cast<double>(i) * angle_step_rad; }
  bool hit(std::size_t i) const { return std::isfinite(ranges_m[i]); }
  // Beam i's return in the robot frame when the scan was taken (x forward, y left); hit(i) must hold.
  Eigen::Vector2d point_R(std::size_t i) const {
    const double a = angle(i), r = ranges_m[i];
    return {origin_forward_m + r * std::cos(a), origin_left_m + r * std::sin(a)};
  }
};

}  // namespace followsim
