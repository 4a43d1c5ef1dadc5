#include "control/target_search.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/planar.h"

namespace followsim {

namespace {

constexpr double kStandingSpeed_mps = 0.2;   // slower targets count as standing still
constexpr double kHeadingTolerance_rad = 0.1;
constexpr double kStandingSweep_rad = 0.6;   // a target lost standing: sweep this far either side
constexpr double kGoingRound_radps = 0.1;    // a target whose bearing turns faster goes round the robot

using planar::wrapAngle;

}  // namespace

void TargetSearch::see(double t_s, const Eigen::Vector2d& p_OT, const Eigen::Vector2d& p_OR) {
  has_last_seen_ = true;
  last_seen_p_OT_ = p_OT;
  const Eigen::Vector2d r = p_OT - p_OR;
  last_bearing_O_rad_ = std::atan2(r.y(), r.x());
  last_seen_distance_m_ = r.norm();
  unwrapped_bearing_rad_ += wrapAngle(last_bearing_O_rad_ - unwrapped_bearing_rad_);
  bearing_fit_.add(t_s, {unwrapped_bearing_rad_, 0});
}

void TargetSearch::start(double lost_at_s, const TargetVelocityFit& velocity) {
  lost_at_s_ = lost_at_s;
  searching_ = false;
  search_sign_ = 1;
  lost_standing_ = !velocity.valid() || velocity.velocity().norm() < kStandingSpeed_mps;
  // Where the target was walking to; a target standing still is looked for where it stood.
  heading_goal_rad_ = lost_standing_ ? last_bearing_O_rad_
                                     : std::atan2(velocity.velocity().y(), velocity.velocity().x());
  // A target lost inside follow distance while standing or coming closer is still about where
  // it was, unseen. One walking away or across is looked for where it went.
  const Eigen::Vector2d v = velocity.valid() ? velocity.velocity() : Eigen::Vector2d::Zero();
  const double away = v.dot(Eigen::Vector2d(std::cos(last_bearing_O_rad_), std::sin(last_bearing_O_rad_)));
  const bool still_there = last_seen_distance_m_ < params_.follow_distance_m &&
                           (v.norm() < kStandingSpeed_mps || away <= -kStandingSpeed_mps);
  stop_short_m_ = still_there ? std::max(params_.last_seen_stop_m, last_seen_distance_m_)
                              : params_.last_seen_stop_m;
  // Which way round the robot the target was going, from the slope of its bearing alone: close
  // up, where it is lost walking past, its range (and so its velocity) is least sure, its
  // bearing is not.
  around_sign_ = 0;
  if (!lost_standing_ && bearing_fit_.valid()) {
    const double rate_radps = bearing_fit_.velocity().x();
    if (std::abs(rate_radps) >= kGoingRound_radps) around_sign_ = rate_radps > 0 ? 1 : -1;
  }
}

VelocityCommand TargetSearch::turn(double t_s, const Eigen::Vector2d& p_OR, double yaw_rad,
                                   const TargetVelocityFit& velocity) {
  if (!searching_) {
    // Look where the target would be now, had it walked on as it was walking: a person hidden
    // while crossing the view comes out ahead of where it went in.
    const double lost_for_s = std::min(t_s - lost_at_s_, kPredictHorizon_s);
    if (velocity.valid() && velocity.velocity().norm() >= kStandingSpeed_mps) {
      const Eigen::Vector2d r = last_seen_p_OT_ + velocity.velocity() * lost_for_s - p_OR;
      heading_goal_rad_ = r.norm() > 0.1 ? std::atan2(r.y(), r.x()) : std::atan2(velocity.velocity().y(), velocity.velocity().x());
    }
    double e = wrapAngle(heading_goal_rad_ - yaw_rad);
    // The turn goes the way the target was going round the robot, even where the other way is
    // shorter: a prediction from a range error lands on the wrong side, and one passing behind
    // the robot would flip the shorter way.
    if (around_sign_ * e < -kHeadingTolerance_rad) e += around_sign_ * 2 * std::numbers::pi;
    if (std::abs(e) > kHeadingTolerance_rad || lost_for_s < kPredictHorizon_s) {
      search_sign_ = e > 0 ? 1 : -1;
      return {0, params_.heading_gain * e};
    }
    searching_ = true;
    if (around_sign_ != 0) search_sign_ = around_sign_;
  }
  // A target lost while standing is most likely still there, behind whoever hid it: sweep to
  // and fro about its last bearing. One lost walking: keep sweeping, slowly, until the timeout,
  // the way it was going round the robot (walking straight away or towards it: the way the
  // robot was turning).
  if (lost_standing_ && search_sign_ * wrapAngle(yaw_rad - heading_goal_rad_) >= kStandingSweep_rad)
    search_sign_ = -search_sign_;
  return {0, search_sign_ * params_.search_turn_rate_radps};
}

}  // namespace followsim
