#pragma once
// Plain data passed along the render -> track -> control path.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string_view>

namespace followsim {

// One stereo pair. Images are BGR 8-bit, row 0 at the top, both of the calibration's size.
struct StereoFrame {
  cv::Mat left;
  cv::Mat right;
  double stamp_s = 0;     // capture time
  std::int64_t index = 0; // camera tick number, from 0
};

// Wheel odometry: planar pose of the robot base in the odometry frame (x forward at start,
// y left, yaw counter-clockwise), and its body-frame velocities.
struct Odometry {
  double x_m = 0, y_m = 0, yaw_rad = 0;
  double v_mps = 0, omega_radps = 0;
  double stamp_s = 0;
};

enum class TrackState { kTracking, kOccluded, kLost };
std::string_view toString(TrackState s);

// What a tracker says about its target in one frame.
struct TargetEstimate {
  bool seen = false;             // the target is observed in this frame (not only predicted)
  cv::Rect2d box;                // in the left image, pixels; meaningful when seen
  Eigen::Vector3d p_CT{0, 0, 0}; // target position in the left camera frame, metres
  bool has_position = false;     // p_CT holds a measurement or a prediction
  double confidence = 0;         // 0..1
  TrackState state = TrackState::kLost;
};

}  // namespace followsim
