#include "control/follower.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/planar.h"

namespace followsim {

namespace {

constexpr double kArriveTolerance_m = 0.05;   // last-seen point reached within this
constexpr double kCreepSpeed_mps = 0.15;     // so the approach does not decay forever

using planar::num;
using planar::rotation;
using planar::wrapAngle;

}  // namespace

std::vector<std::string> FollowerParams::validate() const {
  std::vector<std::string> problems;
  auto positive = [&](double x, const char* name) {
    if (!(x > 0) || !std::isfinite(x))
      problems.push_back(std::string(name) + " must be positive (got " + num(x) + ")");
  };
  auto nonNegative = [&](double x, const char* name) {
    if (!(x >= 0) || !std::isfinite(x))
      problems.push_back(std::string(name) + " must be >= 0 (got " + num(x) + ")");
  };
  positive(follow_distance_m, "follow_distance_m");
  positive(max_speed_mps, "max_speed_mps");
  nonNegative(max_reverse_mps, "max_reverse_mps");
  positive(max_accel_mps2, "max_accel_mps2");
  positive(max_omega_radps, "max_omega_radps");
  positive(max_alpha_radps2, "max_alpha_radps2");
  positive(safety_distance_m, "safety_distance_m");
  positive(slow_distance_m, "slow_distance_m");
  nonNegative(stop_short_m, "stop_short_m");
  positive(distance_gain, "distance_gain");
  positive(heading_gain, "heading_gain");
  nonNegative(lost_timeout_s, "lost_timeout_s");
  nonNegative(search_turn_rate_radps, "search_turn_rate_radps");
  if (last_seen_stop_m < safety_distance_m)
    problems.push_back("last_seen_stop_m (" + num(last_seen_stop_m) +
                       ") must be at least safety_distance_m (" + num(safety_distance_m) + ")");
  if (safety_distance_m >= follow_distance_m)
    problems.push_back("safety_distance_m (" + num(safety_distance_m) +
                       ") must be less than follow_distance_m (" + num(follow_distance_m) + ")");
  if (!(slow_distance_m >= safety_distance_m && slow_distance_m <= follow_distance_m))
    problems.push_back("slow_distance_m (" + num(slow_distance_m) +
                       ") must lie between safety_distance_m (" + num(safety_distance_m) +
                       ") and follow_distance_m (" + num(follow_distance_m) + ")");
  if (search_turn_rate_radps > max_omega_radps)
    problems.push_back("search_turn_rate_radps (" + num(search_turn_rate_radps) +
                       ") must not exceed max_omega_radps (" + num(max_omega_radps) + ")");
  return problems;
}

std::string_view toString(FollowerMode m) {
  switch (m) {
    case FollowerMode::kFollowing: return "following";
    case FollowerMode::kGoingToLastSeen: return "going_to_last_seen";
    case FollowerMode::kTurningToHeading: return "turning_to_heading";
    case FollowerMode::kStopped: return "stopped";
    case FollowerMode::kBlocked: return "blocked";
  }
  return "unknown";
}

Follower::Follower(const FollowerParams& params, const LocalPlannerParams& planner)
    : params_(params),
      search_(params),
      planner_(planner, params) {
  auto problems = params_.validate();
  planner.validate(problems);
  if (!problems.empty()) {
    std::string msg = "invalid follower parameters:";
    for (const auto& p : problems) msg += "\n  " + p;
    throw std::invalid_argument(msg);
  }
}

VelocityCommand Follower::doStep(const TargetInRobot& target, const Odometry& odom, double dt_s) {
  return doStepWithScan(target, odom, PlanarScan{}, dt_s);
}

VelocityCommand Follower::doStepWithScan(const TargetInRobot& target, const Odometry& odom, const PlanarScan& scan,
                                         double dt_s) {
  t_s_ += dt_s;
  const Eigen::Vector2d p_OR(odom.x_m, odom.y_m);
  const double yaw = odom.yaw_rad;
  // A coasting prediction is not trusted for following: the robot goes where it last saw it.
  const bool usable = target.has_position &&
                      (target.seen || target.state == TrackState::kTracking) &&
                      target.p_RT.allFinite();

  VelocityCommand wanted;
  if (usable) {
    mode_ = FollowerMode::kFollowing;
    const Eigen::Vector2d p_OT = p_OR + rotation(yaw) * target.p_RT;
    velocity_.add(t_s_, p_OT);
    search_.see(t_s_, p_OT, p_OR);
    wanted = follow(target.p_RT, yaw);
  } else if (!search_.hasLastSeen()) {
    mode_ = FollowerMode::kStopped;
  } else {
    if (mode_ == FollowerMode::kFollowing) {
      mode_ = FollowerMode::kGoingToLastSeen;
      search_.start(t_s_, velocity_);
    }
    // The tolerance absorbs rounding in t_s_, a sum of dt_s: a timeout of whole steps ends
    // on its step.
    if (mode_ != FollowerMode::kStopped && t_s_ - search_.lostAt() >= params_.lost_timeout_s - 1e-9)
      mode_ = FollowerMode::kStopped;
    if (mode_ == FollowerMode::kGoingToLastSeen) wanted = goToLastSeen(p_OR, yaw);
    if (mode_ == FollowerMode::kTurningToHeading) wanted = search_.turn(t_s_, p_OR, yaw, velocity_);
  }

  // A seen target's own legs are in the scan, and the distance law keeps off them: masked. Lost,
  // what the scan sees is all obstacle: a mask where the target might be by now could hide the
  // person who hid it.
  planner_.read(scan, odom, usable ? &target.p_RT : nullptr, planner_.params().target_mask_m);
  shown_ = mode_;
  VelocityCommand cmd;
  if (planner_.scanned()) {
    const LocalPlanner::Plan planned = planner_.plan(wanted, last_cmd_, dt_s, {.own_when_clear = true, .yield_to_walkers = false});
    cmd = planned.cmd;
    if (planned.outcome == LocalPlanner::Outcome::kBlocked) shown_ = FollowerMode::kBlocked;
    if (planner_.hardStop(cmd)) shown_ = FollowerMode::kBlocked;
  } else {
    cmd = limit(wanted, dt_s);
  }
  // Near a seen target the distance cap wins over the acceleration limit: a person stepping
  // towards the robot must not be driven into.
  if (usable) cmd.v_mps = std::min(cmd.v_mps, forwardCap(target.p_RT.norm()));
  last_cmd_ = cmd;
  return cmd;
}

double Follower::forwardCap(double d_m) const {
  const double s = params_.safety_distance_m, slow = params_.slow_distance_m;
  const double ramp = slow > s ? std::clamp((d_m - s) / (slow - s), 0.0, 1.0) : (d_m > s ? 1 : 0);
  return params_.max_speed_mps * ramp;
}

VelocityCommand Follower::follow(const Eigen::Vector2d& p_RT, double yaw_rad) const {
  const double d = p_RT.norm();
  if (d < 1e-6) return {};
  const double bearing = std::atan2(p_RT.y(), p_RT.x());
  const Eigen::Vector2d u_R = p_RT / d;
  // The target's own motion as feedforward, so a walking target is held at follow distance
  // rather than at the distance where the P term alone makes walking speed.
  const Eigen::Vector2d v_RT =
      velocity_.valid() ? Eigen::Vector2d(rotation(-yaw_rad) * velocity_.velocity()) : Eigen::Vector2d::Zero();
  const double away = v_RT.dot(u_R);
  const double sideways = u_R.x() * v_RT.y() - u_R.y() * v_RT.x();

  VelocityCommand c;
  c.v_mps = std::clamp(away + params_.distance_gain * (d - params_.follow_distance_m),
                       -params_.max_reverse_mps, params_.max_speed_mps);
  // Never faster than what still brakes to a stop at stop_short_m inside follow distance (and
  // not nearer than slow_distance_m) within max_accel, were the target to stop dead now: its
  // walking speed is a lagging estimate, and a target that stops (to squat, to turn) must not
  // be closed in on.
  const double stop_at_m =
      std::max(params_.slow_distance_m, params_.follow_distance_m - params_.stop_short_m);
  const double braking = std::sqrt(2 * params_.max_accel_mps2 * std::max(0.0, d - stop_at_m));
  if (c.v_mps > 0) c.v_mps = std::min({c.v_mps, forwardCap(d), braking});
  // Turn before driving: no translation while the target is to the side or behind.
  c.v_mps *= std::max(0.0, std::cos(bearing));
  c.omega_radps = params_.heading_gain * bearing + sideways / d;
  return c;
}

VelocityCommand Follower::goToLastSeen(const Eigen::Vector2d& p_OR, double yaw_rad) {
  const Eigen::Vector2d r_R = rotation(-yaw_rad) * (search_.lastSeen() - p_OR);
  const double dist = r_R.norm();
  if (dist <= search_.stopShortM() + kArriveTolerance_m) {
    mode_ = FollowerMode::kTurningToHeading;
    return {};
  }
  const double bearing = std::atan2(r_R.y(), r_R.x());
  const double left = dist - search_.stopShortM();
  VelocityCommand c;
  c.v_mps = std::min({params_.max_speed_mps, params_.distance_gain * left,
                      std::sqrt(2 * params_.max_accel_mps2 * left)});
  c.v_mps = std::max(c.v_mps, std::min(kCreepSpeed_mps, params_.max_speed_mps));
  c.v_mps *= std::max(0.0, std::cos(bearing));
  c.omega_radps = params_.heading_gain * bearing;
  return c;
}

VelocityCommand Follower::limit(const VelocityCommand& wanted, double dt_s) const {
  const double dv = params_.max_accel_mps2 * dt_s, dw = params_.max_alpha_radps2 * dt_s;
  VelocityCommand c;
  c.v_mps = std::clamp(wanted.v_mps, last_cmd_.v_mps - dv, last_cmd_.v_mps + dv);
  c.v_mps = std::clamp(c.v_mps, -params_.max_reverse_mps, params_.max_speed_mps);
  c.omega_radps = std::clamp(wanted.omega_radps, last_cmd_.omega_radps - dw,
                             last_cmd_.omega_radps + dw);
  c.omega_radps = std::clamp(c.omega_radps, -params_.max_omega_radps, params_.max_omega_radps);
  return c;
}

}  // namespace followsim
