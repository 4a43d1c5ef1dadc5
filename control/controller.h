#pragma once
// The following-controller interface: one step per camera tick from the tracker's estimate (in
// the robot frame), the wheel odometry and the latest obstacle scan to a velocity command. The
// Follower and the PathFollower are ours; others come from plugins (control/controller_plugin.h).
//
// The scan came after the plugin ABI was fixed: step() with a scan calls doStepWithScan(), a
// virtual declared after every older one, whose default drops the scan and calls doStep(). A
// plugin built against the older header never has doStepWithScan() called on it (the loop calls
// it on the wrapper, control/controller_plugin.cc, which calls the plugin's step() without a
// scan), so plugins keep working unchanged.

#include <string>

#include "control/types.h"
#include "tracking/planar_scan.h"
#include "tracking/types.h"

namespace followsim {

class Controller {
 public:
  virtual ~Controller() = default;

  // One control step. `target` is the tracker's estimate in the robot frame, `odom` the wheel
  // odometry at this step, dt_s the time since the last step. Throws std::invalid_argument when
  // dt_s is not a positive number.
  VelocityCommand step(const TargetInRobot& target, const Odometry& odom, double dt_s);
  // The same with the latest obstacle scan (empty when the run has no scan source; possibly
  // older than this step: scan.odom says where the robot was when it was taken).
  VelocityCommand step(const TargetInRobot& target, const Odometry& odom, const PlanarScan& scan, double dt_s);

  virtual std::string name() const = 0;
  // What the controller is doing after the last step, one word for the timeline's follower_mode
  // column (the Follower's: following, going_to_last_seen, turning_to_heading, stopped, and with a scan
  // blocked).
  virtual std::string modeName() const = 0;

 protected:
  virtual VelocityCommand doStep(const TargetInRobot& target, const Odometry& odom, double dt_s) = 0;
  // Last of the virtuals (see the top of this file). The default ignores the scan.
  virtual VelocityCommand doStepWithScan(const TargetInRobot& target, const Odometry& odom,
                                         const PlanarScan& /*scan*/, double dt_s) {
    return doStep(target, odom, dt_s);
  }
};

}  // namespace followsim
