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
// Target not seen (or only predicted by the tracker): drive straight to the last-seen point,
// stopping short of it, and look for the target there as control/target_search.h says; stop
// lost_timeout_s after the loss. Never seen: stopped.
// Every command is rate-limited against the previous one and clamped to the limits.
// With an obstacle scan, the command is the local planner's (control/local_planner.h): of the
// commands within those limits that can still brake short of what the scan sees, the one nearest
// this law's (the law's own when that keeps clear); people are obstacles where the scan sees
// them (no yielding: on the train seeds it did no better, and turning aside for a crosser swings
// the camera off the target). So the robot steers round a pillar between it and the target
// instead of driving into it. Without a scan, the law's own command.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller.h"
#include "control/follower_params.h"
#include "control/local_planner.h"
#include "control/target_search.h"
#include "control/target_velocity.h"
#include "control/types.h"
#include "tracking/types.h"

namespace followsim {

// blocked is a step's only (with a scan: no way that brakes short of its returns, or the hard
// stop); mode() is never blocked.
enum class FollowerMode { kFollowing, kGoingToLastSeen, kTurningToHeading, kStopped, kBlocked };
std::string_view toString(FollowerMode m);

// Our controller (control/controller.h: step() checks dt_s, then calls doStep()).
class Follower : public Controller {
 public:
  // Throws std::invalid_argument listing every problem when params.validate() is not empty.
  // planner: how it steers when the run has a scan.
  explicit Follower(const FollowerParams& params, const LocalPlannerParams& planner = {});

  std::string name() const override { return "follower"; }
  std::string modeName() const override { return std::string(toString(shown_)); }
  FollowerMode mode() const { return mode_; }
  const FollowerParams& params() const { return params_; }

 protected:
  VelocityCommand doStep(const TargetInRobot& target, const Odometry& odom, double dt_s) override;
  VelocityCommand doStepWithScan(const TargetInRobot& target, const Odometry& odom, const PlanarScan& scan,
                                 double dt_s) override;

 private:
  VelocityCommand follow(const Eigen::Vector2d& p_RT, double yaw_rad) const;
  double forwardCap(double d_m) const;
  VelocityCommand goToLastSeen(const Eigen::Vector2d& p_OR, double yaw_rad);
  VelocityCommand limit(const VelocityCommand& wanted, double dt_s) const;

  FollowerParams params_;
  FollowerMode mode_ = FollowerMode::kStopped;
  FollowerMode shown_ = FollowerMode::kStopped;  // mode_, or blocked this step
  double t_s_ = 0;                      // follower time, sum of dt_s
  VelocityCommand last_cmd_;            // for the acceleration limits
  TargetVelocityFit velocity_;          // of the last-seen positions, odometry frame
  TargetSearch search_;                 // the last sighting, and the search once lost
  LocalPlanner planner_;                // this step's scan, and the way through it
};

}  // namespace followsim
