#pragma once
// What the closed loop knew at one camera tick: ground truth, the tracker's estimate and the
// command. Recorders (timeline, metrics, video) observe a stream of these.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/types.hpp>
#include <optional>
#include <string>
#include <vector>

#include "control/types.h"
#include "sim/ground_truth.h"
#include "tracking/types.h"

namespace followsim {

struct TickRecord {
  std::int64_t index = 0;
  double t_s = 0;
  Eigen::Vector3d robot_W{0, 0, 0};     // x_m, y_m, yaw_rad of the robot base, world frame
  Odometry odom;
  std::vector<PersonTruth> people;      // in scenario order; amodal boxes only where an observer
                                        // wants them (RunObserver::wantsAmodalBoxes)
  int target = -1;                      // index into people
  bool tracker_ran = false;             // false while latency holds the first frames back
  TargetEstimate estimate;
  // The estimate's position on the ground plane, world frame (x_m, y_m): p_CT placed with the pose
  // of the left camera when the tracker's frame was taken (camera latency included); empty when
  // the tracker did not run or the estimate has no position. Not written to timeline.csv.
  std::optional<Eigen::Vector2d> estimate_xy_W;
  VelocityCommand command;
  std::string follower_mode;
  double target_distance_m = 0;         // planar, robot base to target pelvis
  double nearest_person_m = 0;          // planar, robot base to any pelvis
  int contacts = 0;                     // robot contacts with people or walls at this tick
  // Whom and what the robot touched at this tick (in any physics step since the last tick): indices
  // into people, ascending, and whether static geometry (walls, pillars, furniture; not the floor).
  // One of them is set exactly when contacts > 0. Not written to timeline.csv.
  std::vector<int> contact_people;
  bool contact_static = false;
};

}  // namespace followsim
