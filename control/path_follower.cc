#include "control/path_follower.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "control/planar.h"

namespace followsim {

namespace {

constexpr std::size_t kMaxCrumbs = 4000;    // 800 m of path at the default spacing
constexpr double kArriveTolerance_m = 0.05;
constexpr double kCreepSpeed_mps = 0.15;
constexpr double kLostMaskGrowth_mps = 0.3; // and grows this fast, as where it is grows uncertain
constexpr double kStandstill_mps = 0.05;    // slower than this, the robot stands (freeze timer)
constexpr double kShortcutMargin_m = 0.1;   // a straight way keeps this much more off returns
constexpr double kHeadAlongPathSpeed_mps = 0.3;  // a seen target: from this speed on, heading along the way
constexpr double kEscapeAim_rad = std::numbers::pi / 3;  // out of a freeze, aim this far right of the path

using planar::num;
using planar::rotation;
using planar::wrapAngle;

double pathLength(const std::vector<Eigen::Vector2d>& path) {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

// The point `ahead_m` along the path from its start (its end when the path is shorter).
Eigen::Vector2d alongPath(const std::vector<Eigen::Vector2d>& path, double ahead_m) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double seg = (path[i] - path[i - 1]).norm();
    if (seg >= ahead_m && seg > 0) return path[i - 1] + (path[i] - path[i - 1]) * (ahead_m / seg);
    ahead_m -= seg;
  }
  return path.back();
}

}  // namespace

std::vector<std::string> PathFollowerParams::validate() const {
  std::vector<std::string> problems = follower.validate();
  auto positive = [&](double x, const char* name) {
    if (!(x > 0) || !std::isfinite(x)) problems.push_back(std::string(name) + " must be positive (got " + num(x) + ")");
  };
  auto nonNegative = [&](double x, const char* name) {
    if (!(x >= 0) || !std::isfinite(x)) problems.push_back(std::string(name) + " must be >= 0 (got " + num(x) + ")");
  };
  LocalPlannerParams::validate(problems);
  positive(crumb_spacing_m, "crumb_spacing_m");
  positive(crumb_reached_m, "crumb_reached_m");
  positive(lookahead_m, "lookahead_m");
  nonNegative(coast_s, "coast_s");
  positive(freeze_s, "freeze_s");
  nonNegative(escape_s, "escape_s");
  nonNegative(escape_speed_mps, "escape_speed_mps");
  return problems;
}

PathFollower::PathFollower(const PathFollowerParams& params)
    : params_(params), search_(params.follower), planner_(params, params.follower) {
  const auto problems = params_.validate();
  if (!problems.empty()) {
    std::string msg = "invalid path follower parameters:";
    for (const auto& p : problems) msg += "\n  " + p;
    throw std::invalid_argument(msg);
  }
}

std::string PathFollower::modeName() const {
  switch (mode_) {
    case Mode::kFollowing: return "following";
    case Mode::kYielding: return "yielding";
    case Mode::kBlocked: return "blocked";
    case Mode::kEscaping: return "escaping";
    case Mode::kCoasting: return "coasting";
    case Mode::kGoingToLastSeen: return "going_to_last_seen";
    case Mode::kTurningToHeading: return "turning_to_heading";
    case Mode::kStopped: return "stopped";
  }
  return "unknown";
}

VelocityCommand PathFollower::doStep(const TargetInRobot& target, const Odometry& odom, double dt_s) {
  return doStepWithScan(target, odom, PlanarScan{}, dt_s);
}

void PathFollower::remember(const Eigen::Vector2d& p_OT, const Eigen::Vector2d& p_OR) {
  search_.see(t_s_, p_OT, p_OR);
  last_seen_s_ = t_s_;
  if (crumbs_.empty() || (p_OT - crumbs_.back()).norm() >= params_.crumb_spacing_m) crumbs_.push_back(p_OT);
  if (crumbs_.size() > kMaxCrumbs) crumbs_.pop_front();

  velocity_.add(t_s_, p_OT);
}

void PathFollower::prune(const Eigen::Vector2d& p_OR) {
  // The newest crumb the robot has reached, and everything before it, are behind it.
  std::size_t reached = 0;
  for (std::size_t i = 0; i < crumbs_.size(); ++i)
    if ((crumbs_[i] - p_OR).norm() < params_.crumb_reached_m) reached = i + 1;
  crumbs_.erase(crumbs_.begin(), crumbs_.begin() + static_cast<std::ptrdiff_t>(reached));
}

std::vector<Eigen::Vector2d> PathFollower::path(const Odometry& odom, const Eigen::Vector2d& goal_O) const {
  const Eigen::Vector2d p_OR(odom.x_m, odom.y_m);
  std::vector<Eigen::Vector2d> p{p_OR};
  for (const auto& c : crumbs_) p.push_back(c);
  p.push_back(goal_O);
  if (!planner_.scanned()) return p;
  // Pulled straight: from each corner on to the last point the scan leaves a straight way to.
  const Eigen::Matrix2d R_RO = rotation(-odom.yaw_rad);
  std::vector<Eigen::Vector2d> p_R;
  p_R.reserve(p.size());
  for (const auto& q : p) p_R.push_back(R_RO * (q - p_OR));
  std::vector<Eigen::Vector2d> pulled{p_OR};
  for (std::size_t i = 0; i + 1 < p.size();) {
    std::size_t k = p.size() - 1;
    while (k > i + 1 && !straightIsClear(p_R[i], p_R[k])) --k;
    pulled.push_back(p[k]);
    i = k;
  }
  return pulled;
}

bool PathFollower::straightIsClear(const Eigen::Vector2d& a_R, const Eigen::Vector2d& b_R) const {
  const double len = (b_R - a_R).norm();
  if (len < 1e-6) return true;
  const Eigen::Vector2d u = (b_R - a_R) / len;
  const double margin = params_.half_width_m + params_.clearance_m + kShortcutMargin_m;
  for (const auto& q : planner_.points()) {
    const Eigen::Vector2d r = q - a_R;
    const double s = r.dot(u);  // returns beside or behind the way's start are the planner's
    if (s > 0 && s <= len && std::abs(u.x() * r.y() - u.y() * r.x()) < margin) return false;
  }
  return true;
}

VelocityCommand PathFollower::wanted(const std::vector<Eigen::Vector2d>& path_O, const Odometry& odom, bool following,
                                     const Eigen::Vector2d& p_RT, bool seen) const {
  const FollowerParams& f = params_.follower;
  const Eigen::Vector2d p_OR(odom.x_m, odom.y_m);
  const Eigen::Vector2d carrot_R = rotation(-odom.yaw_rad) * (alongPath(path_O, params_.lookahead_m) - p_OR);
  const double bearing = carrot_R.norm() > 1e-6 ? std::atan2(carrot_R.y(), carrot_R.x()) : 0.0;
  VelocityCommand c;
  if (following) {
    const double d = p_RT.norm();
    // Seen (or coasting: as if seen where it would be by now), the target is as far as the camera
    // sees it (a pillar it walks behind is no way the robot must go round to keep its distance);
    // lost, as far as the way there.
    const double way_m = seen ? d : pathLength(path_O);  // what the distance law runs on
    const Eigen::Vector2d u_R = d > 1e-6 ? Eigen::Vector2d(p_RT / d) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d v_RT =
        velocity_.valid() ? Eigen::Vector2d(rotation(-odom.yaw_rad) * velocity_.velocity()) : Eigen::Vector2d::Zero();
    // The target's speed along its own path, as the Follower's feedforward away from the robot.
    const double away = way_m > d + 0.3 ? v_RT.norm() : v_RT.dot(u_R);
    c.v_mps = std::clamp(away + f.distance_gain * (way_m - f.follow_distance_m), -f.max_reverse_mps, f.max_speed_mps);
    const double stop_at_m = std::max(f.slow_distance_m, f.follow_distance_m - f.stop_short_m);
    const double braking = std::sqrt(2 * f.max_accel_mps2 * std::max(0.0, way_m - stop_at_m));
    const double s = f.safety_distance_m, slow = f.slow_distance_m;
    const double ramp = slow > s ? std::clamp((d - s) / (slow - s), 0.0, 1.0) : (d > s ? 1 : 0);
    if (c.v_mps > 0) c.v_mps = std::min({c.v_mps, braking, f.max_speed_mps * ramp});
    const double sideways = way_m > d + 0.3 || d < 1e-6 ? 0.0 : (u_R.x() * v_RT.y() - u_R.y() * v_RT.x()) / d;
    // Seen and held (not driving on), it faces the target, not the way round what stands
    // between: a target crossing behind a pillar is kept in view; the way counts once it drives.
    const double to_target = std::atan2(p_RT.y(), p_RT.x());
    const double drive = seen ? std::clamp(c.v_mps / kHeadAlongPathSpeed_mps, 0.0, 1.0) : 1.0;
    const double heading = to_target + drive * wrapAngle(bearing - to_target);
    c.omega_radps = f.heading_gain * heading + sideways;
  } else {
    const double left = pathLength(path_O) - search_.stopShortM();
    c.v_mps = std::min({f.max_speed_mps, f.distance_gain * left, std::sqrt(2 * f.max_accel_mps2 * std::max(0.0, left))});
    c.v_mps = std::max(c.v_mps, std::min(kCreepSpeed_mps, f.max_speed_mps));
    c.omega_radps = f.heading_gain * bearing;
  }
  c.v_mps *= std::max(0.0, std::cos(bearing));
  return c;
}

VelocityCommand PathFollower::doStepWithScan(const TargetInRobot& target, const Odometry& odom, const PlanarScan& scan,
                                             double dt_s) {
  const FollowerParams& f = params_.follower;
  t_s_ += dt_s;
  const Eigen::Vector2d p_OR(odom.x_m, odom.y_m);
  const bool usable = target.has_position && (target.seen || target.state == TrackState::kTracking) &&
                      target.p_RT.allFinite();
  if (usable) remember(p_OR + rotation(odom.yaw_rad) * target.p_RT, p_OR);
  prune(p_OR);
  // The target's own legs are in the scan: masked where it is, or, lost, where it would be by now
  // (the mask growing with the time it has been unseen).
  if (usable) {
    planner_.read(scan, odom, &target.p_RT, params_.target_mask_m);
  } else if (search_.hasLastSeen()) {
    // It walks on as the search looks for it, as long.
    const double unseen_s = std::min(t_s_ - last_seen_s_, TargetSearch::kPredictHorizon_s);
    const Eigen::Vector2d walked_O = velocity_.valid() ? Eigen::Vector2d(velocity_.velocity() * unseen_s)
                                                       : Eigen::Vector2d::Zero();
    const Eigen::Vector2d predicted_O = search_.lastSeen() + walked_O;
    const Eigen::Vector2d predicted_R = rotation(-odom.yaw_rad) * (predicted_O - p_OR);
    planner_.read(scan, odom, &predicted_R, params_.target_mask_m + kLostMaskGrowth_mps * unseen_s);
  } else {
    planner_.read(scan, odom, nullptr, 0);
  }

  VelocityCommand preferred;
  std::vector<Eigen::Vector2d> path_O;
  Eigen::Vector2d coast_p_RT{0, 0};
  if (usable) {
    behaviour_ = Mode::kFollowing;
    path_O = path(odom, search_.lastSeen());
    preferred = wanted(path_O, odom, true, target.p_RT, target.seen);
  } else if (!search_.hasLastSeen()) {
    behaviour_ = Mode::kStopped;
  } else if ((behaviour_ == Mode::kFollowing || behaviour_ == Mode::kCoasting) && velocity_.valid() &&
             t_s_ - last_seen_s_ < params_.coast_s - 1e-9) {
    // Unseen a moment (someone walked between): on after where it would be by now.
    behaviour_ = Mode::kCoasting;
    const Eigen::Vector2d predicted_O = search_.lastSeen() + velocity_.velocity() * (t_s_ - last_seen_s_);
    coast_p_RT = rotation(-odom.yaw_rad) * (predicted_O - p_OR);
    path_O = path(odom, predicted_O);
    preferred = wanted(path_O, odom, true, coast_p_RT, true);
  } else {
    // Lost (following, coasting, yielding or blocked until now): go where it was last seen.
    if (behaviour_ == Mode::kFollowing || behaviour_ == Mode::kCoasting) {
      behaviour_ = Mode::kGoingToLastSeen;
      search_.start(last_seen_s_ + dt_s, velocity_);  // from the first step it was not seen
    }
    if (behaviour_ != Mode::kStopped && t_s_ - search_.lostAt() >= f.lost_timeout_s - 1e-9) behaviour_ = Mode::kStopped;
    if (behaviour_ == Mode::kGoingToLastSeen) {
      path_O = path(odom, search_.lastSeen());
      if (pathLength(path_O) <= search_.stopShortM() + kArriveTolerance_m)
        behaviour_ = Mode::kTurningToHeading;
      else
        preferred = wanted(path_O, odom, false, Eigen::Vector2d::Zero(), false);
    }
    if (behaviour_ == Mode::kTurningToHeading) preferred = search_.turn(t_s_, p_OR, odom.yaw_rad, velocity_);
  }

  mode_ = behaviour_;  // yielding or blocked below say so for this step only
  // Out of a freeze (standing freeze_s while the law wants to go on; counted below).
  const bool escaping = t_s_ < escape_until_s_;
  if (escaping) {
    mode_ = Mode::kEscaping;
    preferred.v_mps = std::min(preferred.v_mps, params_.escape_speed_mps);
    preferred.omega_radps -= f.heading_gain * kEscapeAim_rad;  // past it on the right, where there is room
  }
  const LocalPlanner::Plan planned = planner_.plan(preferred, last_cmd_, dt_s, {.escaping = escaping});
  VelocityCommand cmd = planned.cmd;
  if (planned.outcome == LocalPlanner::Outcome::kYielded) mode_ = Mode::kYielding;
  if (planned.outcome == LocalPlanner::Outcome::kBlocked) mode_ = Mode::kBlocked;
  // The hard stop: whatever was chosen, no forward motion onto a return within braking distance.
  if (planner_.hardStop(cmd)) mode_ = Mode::kBlocked;
  // Near a seen target the distance cap wins over the acceleration limit, as in the Follower.
  if (usable || behaviour_ == Mode::kCoasting) {
    const double s = f.safety_distance_m, slow = f.slow_distance_m, d = (usable ? target.p_RT : coast_p_RT).norm();
    const double ramp = slow > s ? std::clamp((d - s) / (slow - s), 0.0, 1.0) : (d > s ? 1 : 0);
    cmd.v_mps = std::min(cmd.v_mps, f.max_speed_mps * ramp);
  }
  const bool stuck = preferred.v_mps > kStandstill_mps && cmd.v_mps < kStandstill_mps && std::abs(odom.v_mps) < kStandstill_mps;
  stalled_s_ = stuck ? stalled_s_ + dt_s : 0.0;
  if (stalled_s_ >= params_.freeze_s - 1e-9) {
    escape_until_s_ = t_s_ + params_.escape_s;
    stalled_s_ = 0;
  }
  last_cmd_ = cmd;
  return cmd;
}

}  // namespace followsim
