#pragma once
// Planar helpers shared by the controllers (odometry and robot frames, x forward, y left).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace followsim::planar {

// An angle wrapped into [-pi, pi].
inline double wrapAngle(double a) { return std::remainder(a, 2 * std::numbers::pi); }
// The rotation by yaw_rad (counter-clockwise).
inline Eigen::Matrix2d rotation(double yaw_rad) { return Eigen::Rotation2Dd(yaw_rad).toRotationMatrix(); }
// A number as a parameter check's message prints it.
inline std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace followsim::planar
