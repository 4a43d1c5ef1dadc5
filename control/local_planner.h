#pragma once
// The dynamic window planner over the obstacle scan (Fox, Burgard & Thrun 1997) that both
// followers steer with when the run has a scan: the path follower (control/path_follower.h) on
// its way along the target's path, the Follower (control/follower.h) on its straight line to it.
// - Each step it reads the scan: the returns in the robot frame now (the scan may be older: moved
//   by the odometry since), less those within the target mask (the target's own legs), and the
//   people among them (ScanPeople, control/scan_people.h).
// - plan(): the (v, omega) pairs reachable within one step under the acceleration limits, each held
//   for horizon_s, are tested against the returns with the robot's rectangular footprint grown by
//   clearance_m; a pair is admissible when the robot could still brake to a stop before its arc
//   first touches a return. Of those, the one nearest the controller's own command, less a reward
//   for clearance below clearance_reward_m. None admissible: stop.
// - People: a person's returns are their shins; to the planner they count person_inflation_m
//   nearer (arms and body reach beyond the legs). Yield by time to collision (Karamouzas, Skinner
//   & Guy 2014): a command conflicts with a walking person nearer than yield_distance_m when, both
//   holding their velocities, the robot's disc (the footprint's half diagonal) would come within
//   person_radius_m + clearance_m of theirs within yield_time_s, and the robot would be the one
//   that caused it as the safety metrics judge a contact (its approach speed at least the
//   person's). The best command that conflicts with nobody wins (standing never conflicts; all
//   conflicting: the one leaving the most time). Past someone coming towards the robot, turning
//   right earns pass_right_weight, so the two step aside the same way.
// - hardStop(): whatever was chosen, forward motion is zeroed (even against max_accel) when its arc
//   touches a return within the braking distance v^2 / (2 max_accel) + stop_margin_m.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/follower_params.h"
#include "control/scan_people.h"
#include "control/types.h"
#include "tracking/planar_scan.h"

namespace followsim {

struct LocalPlannerParams {
  double half_length_m = 0.29;      // footprint: models/robot.xml's bumpers are 0.57 m long,
  double half_width_m = 0.21;       // its wheels 0.41 m across, centred on the base origin
  double clearance_m = 0.05;        // an arc "touches" a return nearer the footprint than this
  double stop_margin_m = 0.05;      // hard stop: braking distance plus this
  double horizon_s = 2.0;           // each candidate command is held this long
  double target_mask_m = 0.6;       // scan returns this near the target's estimate are the target
                                    // (its pelvis: a stride puts the feet 0.4 m from it)
  double yield_distance_m = 2.0;    // yield only to people this near (centre to base origin)
  double yield_time_s = 2.0;        // yield to a time to collision below this
  double person_radius_m = 0.25;    // a person's body round their legs' centre (time to collision)
  double person_inflation_m = 0.2;  // a person's returns count this much nearer to the planner
  double pass_right_weight = 0.3;   // score for turning right (full rate) past someone oncoming
  ScanPeopleParams people;          // clusters and tracks (control/scan_people.h)
  double clearance_reward_m = 0.5;  // clearance beyond this earns nothing more
  int v_samples = 5;                // speeds sampled across the dynamic window
  int omega_samples = 11;           // yaw rates sampled across it

  // Appends every problem, one line each.
  void validate(std::vector<std::string>& problems) const;
};

class LocalPlanner {
 public:
  // limits: the controller's speed, acceleration and turn-rate limits (FollowerParams).
  LocalPlanner(const LocalPlannerParams& params, const FollowerParams& limits);

  // This step's scan (empty: none) seen from odom; returns within mask_m of target_R (robot
  // frame, when given) are the target's and left out. Fresh scans update the people's tracks.
  void read(const PlanarScan& scan, const Odometry& odom, const Eigen::Vector2d* target_R, double mask_m);
  // Whether this step had a scan, and its returns (robot frame) less the target's.
  bool scanned() const { return scanned_; }
  const LocalPlannerParams& params() const { return params_; }
  const std::vector<Eigen::Vector2d>& points() const { return points_R_; }

  enum class Outcome { kFree, kYielded, kBlocked };
  struct Plan {
    VelocityCommand cmd;
    Outcome outcome = Outcome::kFree;  // yielded: held back for someone walking, not just turned
  };
  // How a controller has the planner steer.
  struct Style {
    bool escaping = false;        // out of a freeze: no yielding, and turning right scores
    // The controller's own command (within the limits) whenever it keeps the grown footprint and
    // the people's bodies clear and conflicts with nobody walking: the scan then steers it only
    // where it must (no reward for clearance).
    bool own_when_clear = false;
    // Yield to people walking into the way (turning aside or slowing), and pass someone oncoming
    // on the right; false: people are obstacles where the scan sees them, as anything else.
    bool yield_to_walkers = true;
  };
  // The command to drive this step, from the controller's own (preferred) and the last one driven.
  Plan plan(const VelocityCommand& preferred, const VelocityCommand& last_cmd, double dt_s, const Style& style) const;
  // The hard stop on cmd; returns whether it stopped it.
  bool hardStop(VelocityCommand& cmd) const;

 private:
  // Time (s) the robot holds (v, omega) before its footprint grown by clearance_m (and, with
  // inflate, people's returns by person_inflation_m) touches a return; 0 when it touches now,
  // infinity when not within horizon_s.
  double timeToTouch(double v, double omega, double clearance_m, bool inflate = false) const;
  // The earliest time to collision (within yield_time_s) of (v, omega) with a walking person,
  // among the contacts the robot would cause; infinity when none.
  double timeToConflict(double v, double omega) const;
  double conflictReach() const;
  // Whether (v, omega) would meet someone walking towards the robot within yield_time_s.
  bool conflictIsOncoming(double v, double omega) const;
  // Whether braking from (v, omega) at the limits ends before a touch at t_touch, stop_margin_m short.
  bool canStopBefore(double v, double omega, double t_touch) const;
  double clearanceAlong(double v, double omega) const;

  LocalPlannerParams params_;
  FollowerParams limits_;
  std::vector<Eigen::Vector2d> points_R_;  // this step's returns, robot frame
  std::vector<char> person_;               // and whether each is a person's
  bool scanned_ = false;
  ScanPeople people_;
  struct Walker {
    Eigen::Vector2d p_R, v_R;  // robot frame now
  };
  std::vector<Walker> walkers_;  // the moving people, robot frame
  double last_scan_stamp_s_ = -1;
};

}  // namespace followsim
