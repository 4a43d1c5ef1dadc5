#include "control/local_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/planar.h"

namespace followsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kArcStep_s = 0.05;         // footprint poses along a candidate arc
constexpr double kChord_s = 1.0;            // a candidate's velocity for the time to collision:
                                            // along its chord over this long
constexpr double kPersonMatch_m = 0.05;     // a return this near a person's extent is theirs

using planar::num;
using planar::rotation;

// A point of the robot frame at odometry pose `then`, in the robot frame at `now`.
Eigen::Vector2d moveWithOdometry(const Eigen::Vector2d& p, const Odometry& then, const Odometry& now) {
  const Eigen::Vector2d p_O = Eigen::Vector2d(then.x_m, then.y_m) + rotation(then.yaw_rad) * p;
  return rotation(-now.yaw_rad) * (p_O - Eigen::Vector2d(now.x_m, now.y_m));
}

// Walking towards the robot (velocity in the robot frame): against its heading more than across it.
bool towardsRobot(const Eigen::Vector2d& v_R) { return v_R.x() < -std::abs(v_R.y()); }

// The robot's velocity (robot frame) holding (v, omega): along its chord over kChord_s.
Eigen::Vector2d chordVelocity(double v, double omega) {
  const double a = 0.5 * omega * kChord_s;
  return {v * std::cos(a), v * std::sin(a)};
}

}  // namespace

void LocalPlannerParams::validate(std::vector<std::string>& problems) const {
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
  nonNegative(target_mask_m, "target_mask_m");
  nonNegative(yield_distance_m, "yield_distance_m");
  nonNegative(yield_time_s, "yield_time_s");
  nonNegative(person_radius_m, "person_radius_m");
  nonNegative(person_inflation_m, "person_inflation_m");
  nonNegative(pass_right_weight, "pass_right_weight");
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
}

LocalPlanner::LocalPlanner(const LocalPlannerParams& params, const FollowerParams& limits)
    : params_(params), limits_(limits), people_(params.people) {}

void LocalPlanner::read(const PlanarScan& scan, const Odometry& odom, const Eigen::Vector2d* target_R, double mask_m) {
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
    if (target_R && (p_R - *target_R).norm() < mask_m) continue;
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

double LocalPlanner::timeToTouch(double v, double omega, double clearance_m, bool inflate) const {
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

bool LocalPlanner::canStopBefore(double v, double omega, double t_touch) const {
  if (t_touch == kInf) return true;
  const FollowerParams& f = limits_;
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

double LocalPlanner::clearanceAlong(double v, double omega) const {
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
double LocalPlanner::conflictReach() const {
  return std::hypot(params_.half_length_m, params_.half_width_m) + params_.person_radius_m + params_.clearance_m;
}

double LocalPlanner::timeToConflict(double v, double omega) const {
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

bool LocalPlanner::conflictIsOncoming(double v, double omega) const {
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

LocalPlanner::Plan LocalPlanner::plan(const VelocityCommand& preferred, const VelocityCommand& last_cmd, double dt_s,
                                      const Style& style) const {
  const FollowerParams& f = limits_;
  const double dv = f.max_accel_mps2 * dt_s, dw = f.max_alpha_radps2 * dt_s;
  const double v_lo = std::max(-f.max_reverse_mps, last_cmd.v_mps - dv), v_hi = std::min(f.max_speed_mps, last_cmd.v_mps + dv);
  const double w_lo = std::max(-f.max_omega_radps, last_cmd.omega_radps - dw),
               w_hi = std::min(f.max_omega_radps, last_cmd.omega_radps + dw);
  // The law's own command within the window (what the plain limits would give), then the window's grid.
  const VelocityCommand own{std::clamp(preferred.v_mps, v_lo, std::max(v_lo, v_hi)),
                            std::clamp(preferred.omega_radps, w_lo, std::max(w_lo, w_hi))};
  const bool yield = style.yield_to_walkers && !style.escaping && timeToConflict(own.v_mps, own.omega_radps) < kInf;
  // Past someone oncoming (or out of a freeze), turning right scores.
  const double right = style.escaping || (style.yield_to_walkers && conflictIsOncoming(own.v_mps, own.omega_radps))
                           ? params_.pass_right_weight
                           : 0.0;
  if (points_R_.empty() && !yield && right == 0) return {own};
  if (style.own_when_clear && !yield && right == 0 &&
      canStopBefore(own.v_mps, own.omega_radps, timeToTouch(own.v_mps, own.omega_radps, params_.clearance_m, true)))
    return {own};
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
    if (found)  // yielded: held back, not just turned aside
      return {best, yield && best.v_mps < own.v_mps - 1e-9 ? Outcome::kYielded : Outcome::kFree};
  }
  return {{std::clamp(0.0, v_lo, std::max(v_lo, v_hi)), 0}, Outcome::kBlocked};
}

bool LocalPlanner::hardStop(VelocityCommand& cmd) const {
  if (!(cmd.v_mps > 0) || points_R_.empty() || canStopBefore(cmd.v_mps, 0, timeToTouch(cmd.v_mps, cmd.omega_radps, 0)))
    return false;
  cmd.v_mps = 0;
  if (!canStopBefore(0, cmd.omega_radps, timeToTouch(0, cmd.omega_radps, 0))) cmd.omega_radps = 0;
  return true;
}


}  // namespace followsim
