#pragma once
// How a follower looks for a target it has lost; the Follower and the PathFollower share it, so
// the two differ only in how they get to where the target was last seen.
// - How far short of the last-seen point the robot stops: last_seen_stop_m, or, for a target lost
//   nearer than follow_distance_m while standing or coming closer, as far short as the robot then
//   was (it may still stand there, unseen; driving in would run into it).
// - There it turns in place towards where the target would be had it walked on as it was walking
//   (for up to 3 s after the loss; a target slower than 0.2 m/s is looked for along its last
//   bearing), the way round the robot that the target's bearing was turning in its last second
//   seen (faster than 0.1 rad/s), even where the other way is shorter;
// - then sweeps the same way at search_turn_rate_radps; a target lost standing: to and fro, 0.6 rad
//   either side of its last bearing, for it most likely stands hidden where it stood.

#include <Eigen/Core>

#include "control/follower_params.h"
#include "control/target_velocity.h"
#include "control/types.h"

namespace followsim {

class TargetSearch {
 public:
  // A lost target is looked for along its path, walking on at its fitted velocity, this long.
  static constexpr double kPredictHorizon_s = 3.0;

  // Reads follow_distance_m, last_seen_stop_m, heading_gain and search_turn_rate_radps.
  explicit TargetSearch(const FollowerParams& params) : params_(params) {}

  // The target seen at p_OT from the robot at p_OR (odometry frame) at time t_s.
  void see(double t_s, const Eigen::Vector2d& p_OT, const Eigen::Vector2d& p_OR);
  // The target first unseen at lost_at_s; velocity: the controller's fit of its seen positions.
  void start(double lost_at_s, const TargetVelocityFit& velocity);

  bool hasLastSeen() const { return has_last_seen_; }
  const Eigen::Vector2d& lastSeen() const { return last_seen_p_OT_; }
  double lostAt() const { return lost_at_s_; }
  // How far short of the last-seen point this search stops.
  double stopShortM() const { return stop_short_m_; }
  // The turn in place once there (v = 0), at time t_s from the robot at p_OR, yaw_rad.
  VelocityCommand turn(double t_s, const Eigen::Vector2d& p_OR, double yaw_rad,
                       const TargetVelocityFit& velocity);

 private:
  FollowerParams params_;
  bool has_last_seen_ = false;
  Eigen::Vector2d last_seen_p_OT_{0, 0};
  double last_bearing_O_rad_ = 0;       // direction robot -> target when last seen, odom frame
  double last_seen_distance_m_ = 0;     // robot -> target when last seen
  double unwrapped_bearing_rad_ = 0;    // last_bearing_O_rad_ without its jumps at +-pi
  TargetVelocityFit bearing_fit_;       // of unwrapped_bearing_rad_ (as x): its rate, the same
                                        // least-squares line over the same window
  double stop_short_m_ = 0;
  double lost_at_s_ = 0;
  double heading_goal_rad_ = 0;         // yaw to turn to: towards the target's predicted position
  bool searching_ = false;              // heading reached: sweeping at search_turn_rate_radps
  double search_sign_ = 1;              // +1 sweeps left, -1 right
  bool lost_standing_ = false;          // lost while standing still: sweeps about its last bearing
  double around_sign_ = 0;              // lost walking round the robot: +1 to its left, -1 right;
                                        // else 0
};

}  // namespace followsim
