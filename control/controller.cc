#include "control/controller.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace followsim {

namespace {
void checkDt(const Controller& c, double dt_s) {
  if (!(dt_s > 0) || !std::isfinite(dt_s)) {
    std::ostringstream got;
    got << dt_s;
    throw std::invalid_argument(c.name() + ": step: dt_s must be positive (got " + got.str() + ")");
  }
}
}  // namespace

VelocityCommand Controller::step(const TargetInRobot& target, const Odometry& odom, double dt_s) {
  checkDt(*this, dt_s);
  return doStep(target, odom, dt_s);
}

VelocityCommand Controller::step(const TargetInRobot& target, const Odometry& odom, const PlanarScan& scan,
                                 double dt_s) {
  checkDt(*this, dt_s);
  return doStepWithScan(target, odom, scan, dt_s);
}

}  // namespace followsim
