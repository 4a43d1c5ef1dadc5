#pragma once
// The target's walking velocity from where it was seen: a least-squares line through its
// positions over the last kWindow_s, a low-pass on position noise that has no lag for a target
// walking at constant velocity. The Follower's and the PathFollower's feedforward and search.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace followsim {

class TargetVelocityFit {
 public:
  static constexpr double kWindow_s = 1.0;      // the fit spans this much history
  static constexpr double kMinSpan_s = 0.3;     // shorter history gives no velocity
  static constexpr std::size_t kMaxSamples = 64;  // bounds the window at high control rates

  TargetVelocityFit() { recent_.reserve(kMaxSamples); }

  // The target seen at p_OT (odometry frame) at time t_s (not before the last one); refits.
  void add(double t_s, const Eigen::Vector2d& p_OT);
  // Whether there is a velocity: at least 3 positions spanning kMinSpan_s, at the last add().
  bool valid() const { return valid_; }
  // m/s, odometry frame; the last valid fit's (read it only when valid()).
  const Eigen::Vector2d& velocity() const { return v_OT_; }

 private:
  struct Sample {
    double t_s;
    Eigen::Vector2d p_OT;
  };
  std::vector<Sample> recent_;
  Eigen::Vector2d v_OT_{0, 0};
  bool valid_ = false;
};

}  // namespace followsim
