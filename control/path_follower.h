#pragma once
// A follower that gets round things (`controller: {type: path_follower}`): it follows the path the
// target walked, not the straight line to it, with a dynamic window local planner over the
// obstacle scan (tracking/planar_scan.h), slows for and yields to people in its way, and never
// drives into what the scan sees.
//
// - Breadcrumbs: the target's seen positions in the odometry frame, one every crumb_spacing_m;
//   crumbs the robot has come within crumb_reached_m of are dropped, with every older one. The
//   path runs robot -> crumbs -> target (or, once the target is lost, the last place it was seen),
//   pulled straight over the scan: from the robot and from each corner on, straight to the last
//   point that no return comes within half_width_m + clearance_m + 0.1 m of the line to. In the
//   open that is the straight line: a tracker's estimates scatter, and their crumbs zigzag.
// - Speed: the Follower's distance law (control/follower.h) on the straight distance while the
//   target is seen or coasting (seen behind a pillar, it is that far), on the distance along the
//   path once it is lost (a target that has turned a corner is not "near" through the wall):
//   (target speed) + distance_gain * (distance - follow_distance_m), capped to brake to a stop at
//   stop_short_m inside follow_distance_m, and by the Follower's ramp on the straight distance.
//   Heading: heading_gain * bearing of the carrot, the point lookahead_m along the path; seen (or
//   coasting) and asked for under 0.3 m/s, turned that much of the way back towards the target,
//   so that it stays in view while the robot waits.
// - The local planner (control/local_planner.h: the dynamic window over the scan, people's bodies,
//   yielding by time to collision, passing on the right, the hard stop) picks the command nearest
//   this law's, with a reward for clearance; mode `yielding` when it slowed for someone walking,
//   `blocked` when nothing was admissible or the hard stop held it. The target's own legs are
//   masked (target_mask_m of its estimate; while it is lost, of where it would be by now, the
//   mask growing).
// - Out of a freeze (the "freezing robot", Trautman & Krause 2010): after freeze_s at a
//   standstill while the law wants to go on, it creeps on for escape_s at no more than
//   escape_speed_mps, with no yielding, aiming past on the right, the footprint, the bodies and
//   the hard stop still in force (mode `escaping`).
// - Target unseen a moment (less than coast_s; a passer-by hides it): followed as if seen where
//   it would be by now, walking on at its fitted velocity (no crumbs are laid for that).
// - Target lost: it drives along the path to where the target was last seen, stopping short of
//   it, looks for it there as the Follower does (control/target_search.h), and stops after
//   lost_timeout_s. Never seen: stopped.
// Without a scan (an empty one) it is a path follower with no obstacle avoidance.

#include <Eigen/Core>
#include <deque>
#include <string>
#include <vector>

#include "control/controller.h"
#include "control/local_planner.h"
#include "control/target_search.h"
#include "control/target_velocity.h"
#include "control/follower.h"

namespace followsim {

struct PathFollowerParams : LocalPlannerParams {  // footprint, clearance, people (control/local_planner.h)
  FollowerParams follower;          // distance law, limits, lost-target timing (control/follower.h)
  double crumb_spacing_m = 0.2;
  double crumb_reached_m = 0.45;
  double lookahead_m = 0.8;
  double coast_s = 1.0;             // a target unseen less than this: followed where it would be
  double freeze_s = 5.0;            // standing this long while the law wants to go: creep on (a
                                    // bystander's pause of a few seconds is waited out)
  double escape_s = 3.0;            // for this long
  double escape_speed_mps = 0.3;    // at most this fast

  std::vector<std::string> validate() const;
};

class PathFollower : public Controller {
 public:
  enum class Mode {
    kFollowing, kCoasting, kYielding, kBlocked, kEscaping, kGoingToLastSeen, kTurningToHeading, kStopped
  };

  // Throws std::invalid_argument listing every problem when params.validate() is not empty.
  explicit PathFollower(const PathFollowerParams& params);

  std::string name() const override { return "path_follower"; }
  // following, coasting (the target unseen a moment), yielding (slowing for someone walking in
  // the way), blocked (no admissible arc, or a hard stop), escaping (creeping out of a freeze),
  // going_to_last_seen, turning_to_heading, stopped.
  std::string modeName() const override;
  Mode mode() const { return mode_; }
  // The breadcrumbs, odometry frame, oldest first.
  const std::deque<Eigen::Vector2d>& crumbs() const { return crumbs_; }
  const PathFollowerParams& params() const { return params_; }

 protected:
  VelocityCommand doStep(const TargetInRobot& target, const Odometry& odom, double dt_s) override;
  VelocityCommand doStepWithScan(const TargetInRobot& target, const Odometry& odom, const PlanarScan& scan,
                                 double dt_s) override;

 private:
  void remember(const Eigen::Vector2d& p_OT, const Eigen::Vector2d& p_OR);
  void prune(const Eigen::Vector2d& p_OR);
  // The path from the robot, odometry frame: the robot, the crumbs, the goal. With a scan, pulled
  // straight: from the robot, and from each corner on, straight to the last of them that the scan
  // leaves a straight way to. So its length is about the shortest way round what is in between:
  // the crumbs of a tracker's noisy estimates zigzag, and a target crossing behind a pillar walks
  // a way that bends back; followed crumb by crumb, the robot would close in too near.
  std::vector<Eigen::Vector2d> path(const Odometry& odom, const Eigen::Vector2d& goal_O) const;
  // Whether no scan return lies within the footprint's half width (plus clearance and a margin)
  // of the straight line from a_R to b_R (robot frame), past a_R.
  bool straightIsClear(const Eigen::Vector2d& a_R, const Eigen::Vector2d& b_R) const;
  // What the speed and heading law asks for (before the planner and the limits); seen: the target
  // is in the camera's view now, or coasting (followed as if seen where it would be by now).
  VelocityCommand wanted(const std::vector<Eigen::Vector2d>& path_O, const Odometry& odom, bool following,
                         const Eigen::Vector2d& p_RT, bool seen) const;

  PathFollowerParams params_;
  Mode behaviour_ = Mode::kStopped;  // following, coasting, going_to_last_seen, turning_to_heading, stopped
  Mode mode_ = Mode::kStopped;       // behaviour_, or yielding / blocked this step
  double t_s_ = 0;
  VelocityCommand last_cmd_;
  std::deque<Eigen::Vector2d> crumbs_;
  TargetVelocityFit velocity_;  // of the seen positions, odometry frame
  TargetSearch search_;         // the last sighting, and the search once lost
  double last_seen_s_ = 0;
  LocalPlanner planner_;         // this step's scan, and the way through it
  double stalled_s_ = 0;          // standing, yielding or blocked, while the law wants to go
  double escape_until_s_ = -1;
};

}  // namespace followsim
