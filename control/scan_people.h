#pragma once
// People in the obstacle scan, with their walking velocity, for the path follower's yielding
// (control/path_follower.h). Plain geometry on the scan's returns, no ground truth:
//
// - Clusters: a return within link_m of another joins its cluster (the two shins of a walker,
//   some 0.1-0.5 m apart at the laser's height, make one). A cluster no wider than max_width_m is
//   a person candidate (a wall's is wider); its centre is its returns' mean.
// - Tracks: each candidate goes to the nearest track predicted within gate_m (greedy, nearest pair
//   first), or starts one; a track not matched for forget_s is dropped. A track's velocity is
//   TargetVelocityFit's line through its centres over the last second (control/target_velocity.h),
//   which averages out the swing of the legs.
// - A track is moving when that speed reaches moving_mps; what does not move (a pillar, a chair,
//   a person standing) is an obstacle like any other, and the planner goes round it.
// This is the geometric leg detector and nearest-neighbour tracker of the laser people-tracking
// literature (e.g. Arras, Martinez Mozos & Burgard, ICRA 2007, without the learned classifier).

#include <Eigen/Core>
#include <vector>

#include "control/target_velocity.h"

namespace followsim {

struct ScanPeopleParams {
  double link_m = 0.45;       // returns this near each other are one thing
  double max_width_m = 0.8;   // a cluster wider than this is no person
  double range_m = 6.0;       // returns farther from the robot are left out
  double gate_m = 0.6;        // a track takes a cluster this near its prediction
  double forget_s = 0.5;      // an unmatched track is dropped after this
  double moving_mps = 0.3;    // a track this fast is someone walking
};

struct ScanPerson {
  Eigen::Vector2d p_O{0, 0};  // centre of its returns, odometry frame
  Eigen::Vector2d v_O{0, 0};  // m/s, odometry frame (zero until the fit is valid)
  double radius_m = 0;        // its returns' largest distance from the centre
  bool moving = false;
};

class ScanPeople {
 public:
  explicit ScanPeople(const ScanPeopleParams& params = {}) : params_(params) {}

  // One fresh scan at t_s: its returns in the odometry frame and the robot's position there.
  // Returns, for each point, the index of the person candidate it belongs to in people(), or -1.
  const std::vector<int>& update(double t_s, const std::vector<Eigen::Vector2d>& points_O,
                                 const Eigen::Vector2d& p_OR);
  // The tracks matched in the last update, one per person candidate of that scan.
  const std::vector<ScanPerson>& people() const { return people_; }

 private:
  struct Track {
    Eigen::Vector2d p_O;
    double last_s;
    TargetVelocityFit fit;
  };
  ScanPeopleParams params_;
  std::vector<Track> tracks_;
  std::vector<ScanPerson> people_;
  std::vector<int> owner_;
};

// Time to collision (Karamouzas, Skinner & Guy, Phys. Rev. Lett. 113, 238701, 2014): the first
// t >= 0 at which two discs moving at constant velocity come within radius_sum_m of each other;
// 0 when they already overlap and are closing, +infinity when they never meet (or part).
double timeToCollision(const Eigen::Vector2d& p_a, const Eigen::Vector2d& v_a, const Eigen::Vector2d& p_b,
                       const Eigen::Vector2d& v_b, double radius_sum_m);

}  // namespace followsim
