#pragma once
// The following controller's parameters (control/follower.h), which the path follower
// (control/path_follower.h) and the lost-target search (control/target_search.h) read too.

#include <string>
#include <vector>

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

}  // namespace followsim
