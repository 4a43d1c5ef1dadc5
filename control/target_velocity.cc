#include "control/target_velocity.h"

#include <algorithm>

namespace followsim {

void TargetVelocityFit::add(double t_s, const Eigen::Vector2d& p_OT) {
  const auto stale = std::find_if(recent_.begin(), recent_.end(),
                                  [&](const Sample& s) { return s.t_s >= t_s - kWindow_s; });
  recent_.erase(recent_.begin(), stale);
  if (recent_.size() >= kMaxSamples) recent_.erase(recent_.begin());
  recent_.push_back({t_s, p_OT});

  valid_ = false;
  if (recent_.size() < 3 || recent_.back().t_s - recent_.front().t_s < kMinSpan_s) return;
  double t_mean = 0;
  Eigen::Vector2d p_mean = Eigen::Vector2d::Zero();
  for (const auto& s : recent_) {
    t_mean += s.t_s;
    p_mean += s.p_OT;
  }
  t_mean /= recent_.size();
  p_mean /= recent_.size();
  double stt = 0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (const auto& s : recent_) {
    stt += (s.t_s - t_mean) * (s.t_s - t_mean);
    stp += (s.t_s - t_mean) * (s.p_OT - p_mean);
  }
  v_OT_ = stp / stt;
  valid_ = true;
}

}  // namespace followsim
