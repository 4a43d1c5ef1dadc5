#pragma once
// The following controller: holds follow_distance_m behind the target and keeps it centred,
// within speed, acceleration and turn-rate limits; when the target is lost it drives to where
// the target was last seen, turns towards where it was heading, and stops after a bounded time.
//
// Following: v = (target speed away from the robot) + distance_gain * (d - follow_distance_m),
// capped to ramp down between slow_distance_m and safety_distance_m (zero forward inside it,
// even against max_accel_mps2) and to what still brakes to a stop at stop_short_m inside
// follow_distance_m (never nearer than slow_distance_m) were the target to stop dead, and scaled by max(0, cos bearing) so it turns before driving;
// omega = heading_gain * bearing + (target speed across the line of sight) / d. The target's
// velocity is a line fit over the last 1 s of seen positions in the odometry frame.
// Target not seen (or only predicted by the tracker): drive to the last-seen point, stopping
// last_seen_stop_m short of it (or, for a target lost inside follow_distance_m while standing
// or coming closer, as far short as it then was: it may still stand there, unseen); turn in
// place towards where the target would be had it walked on as it was walking (for up to 3 s
// after the loss; a target slower than 0.2 m/s is looked for along its last bearing), the way
// round that the target's bearing was turning in its last second seen (faster than 0.1 rad/s),
// even where the other way is shorter; then sweep the same way at search_turn_rate_radps (a
// target lost standing: to and fro, 0.6 rad either side of its last bearing, for it most
// likely stands hidden where it stood); stop lost_timeout_s after the loss. Never seen: stopped.
// Every command is rate-limited against the previous one and clamped to the limits.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller.h"
#include "control/target_velocity.h"
#include "control/types.h"
#include "tracking/types.h"

namespace followsim {

struct FollowerParams {
  double follow_distance_m = 1.5;     // desired planar distance to the target
  double max_speed_mps = 1.2;         // forward speed limit (never drives backwards faster than
                                      // max_reverse_mps)
  double max_reverse_mps = 0.2;
  double max_accel_mps2 = 1.0;        // |dv/dt| limit
  double max_omega_radps = 1.5;       // |yaw rate| limit
  double max_alpha_radps2 = 4.0;      // |d omega/dt| limit
  double safety_distance_m = 0.7;     // stop (no forward motion) inside this distance to the target
  double slow_distance_m = 1.1;       // forward speed ramps to zero between this and safety
  double stop_short_m = 0.4;          // braking for a target that stops dead ends this far inside
                                      // follow_distance_m (inside the ±0.5 m band; a camera close
                                      // up sees too little of the person to track it)
  double distance_gain = 1.0;         // 1/s: forward speed per metre of distance error
  double heading_gain = 2.5;          // 1/s: yaw rate per radian of bearing error
  double lost_timeout_s = 8.0;        // how long to search for a lost target before stopping
  double search_turn_rate_radps = 0.6;
  // How far short of the last-seen point the robot stops when the target is lost (the target
  // may be standing just behind whatever hid it; a target lost nearer than follow_distance_m
  // while standing or coming closer stops it as far short as it then was). At
  // follow_distance_m or more the robot only turns towards where the target was heading.
  double last_seen_stop_m = 0.75;

  // Every problem at once, one line each; empty when valid.
  std::vector<std::string> validate() const;
};

enum class FollowerMode { kFollowing, kGoingToLastSeen, kTurningToHeading, kStopped };
std::string_view toString(FollowerMode m);

// Our controller (control/controller.h: step() checks dt_s, then calls doStep()).
class Follower : public Controller {
 public:
  // Throws std::invalid_argument listing every problem when params.validate() is not empty.
  explicit Follower(const FollowerParams& params);

  std::string name() const override { return "follower"; }
  std::string modeName() const override { return std::string(toString(mode_)); }
  FollowerMode mode() const { return mode_; }
  const FollowerParams& params() const { return params_; }

 protected:
  VelocityCommand doStep(const TargetInRobot& target, const Odometry& odom, double dt_s) override;

 private:
  VelocityCommand follow(const Eigen::Vector2d& p_RT, double yaw_rad) const;
  double forwardCap(double d_m) const;
  VelocityCommand goToLastSeen(const Eigen::Vector2d& p_OR, double yaw_rad);
  VelocityCommand turnToHeading(const Eigen::Vector2d& p_OR, double yaw_rad);
  void remember(const Eigen::Vector2d& p_OT, const Eigen::Vector2d& p_OR);
  void startSearch();
  VelocityCommand limit(const VelocityCommand& wanted, double dt_s) const;

  FollowerParams params_;
  FollowerMode mode_ = FollowerMode::kStopped;
  double t_s_ = 0;                      // follower time, sum of dt_s
  VelocityCommand last_cmd_;            // for the acceleration limits
  TargetVelocityFit velocity_;          // of the last-seen positions, odometry frame
  bool has_last_seen_ = false;
  Eigen::Vector2d last_seen_p_OT_{0, 0};
  double last_bearing_O_rad_ = 0;       // direction robot -> target when last seen, odom frame
  double last_seen_distance_m_ = 0;     // robot -> target when last seen
  double search_stop_m_ = 0;            // how far short of the last-seen point this search stops
  double lost_at_s_ = 0;                // follower time of the loss
  double heading_goal_rad_ = 0;         // yaw to turn to after reaching the last-seen point:
                                        // towards the target's predicted position
  bool searching_ = false;              // heading reached: sweeping at search_turn_rate_radps
  double search_sign_ = 1;              // +1 sweeps left, -1 right
  bool lost_standing_ = false;          // lost while standing still: sweeps about its last bearing
  double unwrapped_bearing_rad_ = 0;    // last_bearing_O_rad_ without its jumps at +-pi
  TargetVelocityFit bearing_fit_;       // of unwrapped_bearing_rad_ (as x): its rate, the same
                                        // least-squares line over the same window
  double around_sign_ = 0;              // lost walking round the robot: +1 to its left, -1 right;
                                        // else 0
};

}  // namespace followsim
