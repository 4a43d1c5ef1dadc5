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

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxCrumbs = 4000;    // 800 m of path at the default spacing
constexpr double kArriveTolerance_m = 0.05;
constexpr double kCreepSpeed_mps = 0.15;
constexpr double kArcStep_s = 0.05;         // footprint poses along a candidate arc
constexpr double kPredictHorizon_s = 3.0;   // a lost target's mask moves on as it walked this long
constexpr double kLostMaskGrowth_mps = 0.3; // and grows this fast, as where it is grows uncertain
constexpr double kStandstill_mps = 0.05;    // slower than this, the robot stands (freeze timer)
constexpr double kChord_s = 1.0;            // a candidate's velocity for the time to collision:
                                            // along its chord over this long
constexpr double kPersonMatch_m = 0.05;     // a return this near a person's extent is theirs
constexpr double kShortcutMargin_m = 0.1;   // a straight way keeps this much more off returns
constexpr double kHeadAlongPathSpeed_mps = 0.3;  // a seen target: from this speed on, heading along the way
constexpr double kEscapeAim_rad = std::numbers::pi / 3;  // out of a freeze, aim this far right of the path

using planar::num;
using planar::rotation;
using planar::wrapAngle;

// A point of the robot frame at odometry pose `then`, in the robot frame at `now`.
Eigen::Vector2d moveWithOdometry(const Eigen::Vector2d& p, const Odometry& then, const Odometry& now) {
  const Eigen::Vector2d p_O = Eigen::Vector2d(then.x_m, then.y_m) + rotation(then.yaw_rad) * p;
  return rotation(-now.yaw_rad) * (p_O - Eigen::Vector2d(now.x_m, now.y_m));
}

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

// Walking towards the robot (velocity in the robot frame): against its heading more than across it.
bool towardsRobot(const Eigen::Vector2d& v_R) { return v_R.x() < -std::abs(v_R.y()); }

// The robot's velocity (robot frame) holding (v, omega): along its chord over kChord_s.
Eigen::Vector2d chordVelocity(double v, double omega) {
  const double a = 0.5 * omega * kChord_s;
  return {v * std::cos(a), v * std::sin(a)};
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
  positive(half_length_m, "half_length_m");
  positive(half_width_m, "half_width_m");
  nonNegative(clearance_m, "clearance_m");
  nonNegative(stop_margin_m, "stop_margin_m");
  positive(horizon_s, "horizon_s");
  positive(crumb_spacing_m, "crumb_spacing_m");
  positive(crumb_reached_m, "crumb_reached_m");
  positive(lookahead_m, "lookahead_m");
  nonNegative(target_mask_m, "target_mask_m");
  nonNegative(yield_distance_m, "yield_distance_m");
  nonNegative(yield_time_s, "yield_time_s");
  nonNegative(person_radius_m, "person_radius_m");
  nonNegative(person_inflation_m, "person_inflation_m");
  nonNegative(pass_right_weight, "pass_right_weight");
  nonNegative(coast_s, "coast_s");
  positive(freeze_s, "freeze_s");
  nonNegative(escape_s, "escape_s");
  nonNegative(escape_speed_mps, "escape_speed_mps");
  positive(people.link_m, "people.link_m");
  positive(people.max_width_m, "people.max_width_m");
  positive(people.range_m, "people.range_m");
  positive(people.gate_m, "people.gate_m");
  positive(people.forget_s, "people.forget_s");
  positive(people.moving_mps, "people.moving_mps");
  positive(clearance_reward_m, "clearance_reward_m");
  if (horizon_s > 10) problems.push_back("horizon_s must be at most 10 (got " + num(horizon_s) + ")");
  if (v_samples < 2 || v_samples > 50) problems.push_back("v_samples must be in [2, 50] (got " + num(v_samples) + ")");
  if (omega_samples < 3 || omega_samples > 100)
    problems.push_back("omega_samples must be in [3, 100] (got " + num(omega_samples) + ")");
  return problems;
}

PathFollower::PathFollower(const PathFollowerParams& params)
    : params_(params), search_(params.follower) {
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
  if (!scanned_) return p;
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
  for (const auto& q : points_R_) {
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

void PathFollower::readScan(const PlanarScan& scan, const Odometry& odom, const Eigen::Vector2d* target_R,
                            double target_mask_m) {
  points_R_.clear();
  person_.clear();
  walkers_.clear();
  scanned_ = !scan.empty();
  if (scan.empty()) return;
  const bool fresh = scan.stamp_s != last_scan_stamp_s_;
  last_scan_stamp_s_ = scan.stamp_s;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (!scan.hit(i)) continue;
    const Eigen::Vector2d p_R = moveWithOdometry(scan.point_R(i), scan.odom, odom);
    if (target_R && (p_R - *target_R).norm() < target_mask_m) continue;
    points_R_.push_back(p_R);
  }
  const Eigen::Matrix2d R_OR = rotation(odom.yaw_rad), R_RO = R_OR.transpose();
  const Eigen::Vector2d p_OR(odom.x_m, odom.y_m);
  if (fresh) {
    std::vector<Eigen::Vector2d> points_O;
    points_O.reserve(points_R_.size());
    for (const auto& p : points_R_) points_O.push_back(p_OR + R_OR * p);
    people_.update(scan.stamp_s, points_O, p_OR);
  }
  // A return within a person's extent is theirs (a scan reused between fresh ones included).
  person_.assign(points_R_.size(), 0);
  for (const auto& q : people_.people()) {
    const Eigen::Vector2d q_R = R_RO * (q.p_O - p_OR);
    for (std::size_t i = 0; i < points_R_.size(); ++i)
      if ((points_R_[i] - q_R).norm() <= q.radius_m + kPersonMatch_m) person_[i] = 1;
    if (q.moving && q_R.norm() <= params_.yield_distance_m) walkers_.push_back({q_R, R_RO * q.v_O});
  }
}

double PathFollower::timeToTouch(double v, double omega, double clearance_m, bool inflate) const {
  const double grow = inflate ? params_.person_inflation_m : 0.0;
  const double hl = params_.half_length_m + clearance_m, hw = params_.half_width_m + clearance_m;
  const double reach2 = (hl + grow) * (hl + grow) + (hw + grow) * (hw + grow);
  const int steps = static_cast<int>(std::ceil(params_.horizon_s / kArcStep_s));
  double x = 0, y = 0, th = 0;
  for (int k = 0; k <= steps; ++k) {
    const double c = std::cos(th), s = std::sin(th);
    for (std::size_t i = 0; i < points_R_.size(); ++i) {
      const double dx = points_R_[i].x() - x, dy = points_R_[i].y() - y;
      if (dx * dx + dy * dy > reach2) continue;
      const double lx = c * dx + s * dy, ly = -s * dx + c * dy, g = person_[i] ? grow : 0.0;
      if (std::abs(lx) <= hl + g && std::abs(ly) <= hw + g) return k * kArcStep_s;
    }
    // Exact arc (or straight line) to the next pose.
    if (std::abs(omega) < 1e-6) {
      x += v * kArcStep_s * c;
      y += v * kArcStep_s * s;
    } else {
      const double th1 = th + omega * kArcStep_s;
      x += v / omega * (std::sin(th1) - s);
      y -= v / omega * (std::cos(th1) - c);
      th = th1;
    }
  }
  return kInf;
}

bool PathFollower::canStopBefore(double v, double omega, double t_touch) const {
  if (t_touch == kInf) return true;
  const FollowerParams& f = params_.follower;
  const double av = std::abs(v), aw = std::abs(omega);
  if (av < 1e-9 && aw < 1e-9) return t_touch > 0;
  // Braking at max_accel (max_alpha) from v (omega) covers v^2 / 2a (omega^2 / 2 alpha): it must end
  // short of the touch, with stop_margin_m to spare.
  // The touch lies between the last clear pose and the first touching one: count from the clear one.
  const double t_clear = std::max(0.0, t_touch - kArcStep_s);
  const bool v_ok = av < 1e-9 || av * av <= 2 * f.max_accel_mps2 * (av * t_clear - params_.stop_margin_m);
  const bool w_ok = aw < 1e-9 || aw * aw <= 2 * f.max_alpha_radps2 * aw * t_clear;
  return v_ok && w_ok;
}

double PathFollower::clearanceAlong(double v, double omega) const {
  // The nearest return to the footprint's centre line over the first second, less the half width.
  double best = params_.clearance_reward_m;
  const double t_end = std::min(1.0, params_.horizon_s);
  for (double t = 0; t <= t_end + 1e-9; t += 0.25) {
    double x, y;
    if (std::abs(omega) < 1e-6) {
      x = v * t;
      y = 0;
    } else {
      x = v / omega * std::sin(omega * t);
      y = v / omega * (1 - std::cos(omega * t));
    }
    for (std::size_t i = 0; i < points_R_.size(); ++i) {
      const double d = std::hypot(points_R_[i].x() - x, points_R_[i].y() - y) - params_.half_width_m -
                       (person_[i] ? params_.person_inflation_m : 0.0);
      best = std::min(best, std::max(0.0, d));
    }
  }
  return best;
}

// Centre distance at which the robot's disc (the footprint's half diagonal) meets a person's body.
double PathFollower::conflictReach() const {
  return std::hypot(params_.half_length_m, params_.half_width_m) + params_.person_radius_m + params_.clearance_m;
}

double PathFollower::timeToConflict(double v, double omega) const {
  if (v <= 0 || walkers_.empty()) return kInf;
  const double reach = conflictReach();
  const Eigen::Vector2d v_R = chordVelocity(v, omega);
  double first = kInf;
  for (const auto& w : walkers_) {
    const double t = timeToCollision(Eigen::Vector2d::Zero(), v_R, w.p_R, w.v_R, reach);
    if (!(t < params_.yield_time_s)) continue;
    // Ours to avoid when the robot would be the one that caused it, as the safety metrics judge a
    // contact (scenarios/results/metrics.h): it approaches at least as fast as the person does.
    const Eigen::Vector2d r = w.p_R + (w.v_R - v_R) * t;
    const Eigen::Vector2d n = r.norm() > 1e-9 ? Eigen::Vector2d(r.normalized()) : Eigen::Vector2d(1, 0);
    if (v_R.dot(n) >= -w.v_R.dot(n)) first = std::min(first, t);
  }
  return first;
}

bool PathFollower::conflictIsOncoming(double v, double omega) const {
  if (v <= 0) return false;
  const double reach = conflictReach();
  const Eigen::Vector2d v_R = chordVelocity(v, omega);
  for (const auto& w : walkers_) {
    if (towardsRobot(w.v_R) &&
        timeToCollision(Eigen::Vector2d::Zero(), v_R, w.p_R, w.v_R, reach) < params_.yield_time_s)
      return true;
  }
  return false;
}

VelocityCommand PathFollower::plan(const VelocityCommand& preferred, double dt_s, bool escaping) {
  const FollowerParams& f = params_.follower;
  const double dv = f.max_accel_mps2 * dt_s, dw = f.max_alpha_radps2 * dt_s;
  const double v_lo = std::max(-f.max_reverse_mps, last_cmd_.v_mps - dv), v_hi = std::min(f.max_speed_mps, last_cmd_.v_mps + dv);
  const double w_lo = std::max(-f.max_omega_radps, last_cmd_.omega_radps - dw),
               w_hi = std::min(f.max_omega_radps, last_cmd_.omega_radps + dw);
  // The law's own command within the window (what the plain limits would give), then the window's grid.
  const VelocityCommand own{std::clamp(preferred.v_mps, v_lo, std::max(v_lo, v_hi)),
                            std::clamp(preferred.omega_radps, w_lo, std::max(w_lo, w_hi))};
  const bool yield = !escaping && timeToConflict(own.v_mps, own.omega_radps) < kInf;
  // Past someone oncoming (or out of a freeze), turning right scores.
  const double right = escaping || conflictIsOncoming(own.v_mps, own.omega_radps) ? params_.pass_right_weight : 0.0;
  if (points_R_.empty() && !yield && right == 0) return own;
  std::vector<VelocityCommand> candidates{own};
  const double v_top = std::min(v_hi, std::max(v_lo, preferred.v_mps));  // never faster than the law
  for (int i = 0; i < params_.v_samples; ++i) {
    const double v = v_lo + (v_top - v_lo) * i / (params_.v_samples - 1);
    for (int j = 0; j < params_.omega_samples; ++j)
      candidates.push_back({v, w_lo + (w_hi - w_lo) * j / (params_.omega_samples - 1)});
  }
  if (yield && v_lo < 0 && v_top > 0) candidates.push_back({0, own.omega_radps});  // standing never conflicts
  // With the grown footprint and people's bodies first; when nothing keeps that clear (the robot
  // is already that near something), without the bodies, then with the bare footprint, so that
  // it can still get away. At each level, the best command that conflicts with nobody walking;
  // when every one does, the one that leaves the most time.
  struct Level {
    double clearance;
    bool inflate;
  };
  const Level levels[] = {{params_.clearance_m, true}, {params_.clearance_m, false}, {0.0, false}};
  for (const Level& level : levels) {
    double best_score = -kInf;
    bool found = false, conflicted = true;
    VelocityCommand best{0, 0};
    for (const auto& c : candidates) {
      if (!canStopBefore(c.v_mps, c.omega_radps, timeToTouch(c.v_mps, c.omega_radps, level.clearance, level.inflate)))
        continue;
      const double t_conflict = yield ? timeToConflict(c.v_mps, c.omega_radps) : kInf;
      const bool conflicts = t_conflict < kInf;
      if (found && conflicts && !conflicted) continue;
      const double turn_right = right * c.omega_radps / f.max_omega_radps;
      // All conflict so far: the one that leaves the most time, then the slowest.
      const double score = conflicts ? t_conflict - 0.1 * c.v_mps - turn_right
                                     : -std::abs(c.v_mps - preferred.v_mps) / f.max_speed_mps -
                                           std::abs(c.omega_radps - preferred.omega_radps) / f.max_omega_radps +
                                           0.5 * clearanceAlong(c.v_mps, c.omega_radps) / params_.clearance_reward_m -
                                           turn_right;
      if (!found || (conflicted && !conflicts) || score > best_score) {
        best_score = score;
        best = c;
        found = true;
        conflicted = conflicts;
      }
    }
    if (found) {
      if (yield && best.v_mps < own.v_mps - 1e-9) mode_ = Mode::kYielding;  // held back, not just turned aside
      return best;
    }
  }
  mode_ = Mode::kBlocked;
  return {std::clamp(0.0, v_lo, std::max(v_lo, v_hi)), 0};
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
    readScan(scan, odom, &target.p_RT, params_.target_mask_m);
  } else if (search_.hasLastSeen()) {
    const double unseen_s = std::min(t_s_ - last_seen_s_, kPredictHorizon_s);
    const Eigen::Vector2d predicted_O = search_.lastSeen() + (velocity_.valid() ? Eigen::Vector2d(velocity_.velocity() * unseen_s) : Eigen::Vector2d::Zero());
    const Eigen::Vector2d predicted_R = rotation(-odom.yaw_rad) * (predicted_O - p_OR);
    readScan(scan, odom, &predicted_R, params_.target_mask_m + kLostMaskGrowth_mps * unseen_s);
  } else {
    readScan(scan, odom, nullptr, 0);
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
  VelocityCommand cmd = plan(preferred, dt_s, escaping);
  // The hard stop: whatever was chosen, no forward motion onto a return within braking distance.
  if (cmd.v_mps > 0 && !points_R_.empty() && !canStopBefore(cmd.v_mps, 0, timeToTouch(cmd.v_mps, cmd.omega_radps, 0))) {
    cmd.v_mps = 0;
    if (!canStopBefore(0, cmd.omega_radps, timeToTouch(0, cmd.omega_radps, 0))) cmd.omega_radps = 0;
    mode_ = Mode::kBlocked;
  }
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
