#pragma once

#include <Eigen/Core>

#include "tracking/types.h"

namespace followsim {

// Body-frame velocity for a differential-drive base.
struct VelocityCommand {
  double v_mps = 0;        // forward speed
  double omega_radps = 0;  // yaw rate, counter-clockwise positive
};

// The tracker's estimate moved into the robot base frame (x forward, y left, planar).
struct TargetInRobot {
  bool seen = false;               // observed this frame
  bool has_position = false;       // p_RT is a measurement or the tracker's prediction
  Eigen::Vector2d p_RT{0, 0};      // target position in the robot frame, metres
  double confidence = 0;           // 0..1
  TrackState state = TrackState::kLost;
};

}  // namespace followsim
