#include "tracking/other_people.h"

#include <Eigen/LU>
#include <algorithm>
#include <limits>

#include "tracking/assignment.h"

namespace followsim {

void OtherPeople::predict(double stamp_s) {
  const double dt = stamp_s - stamp_s_;
  stamp_s_ = stamp_s;
  for (auto& t : tracks_) t.kalman.predict(dt);
  std::erase_if(tracks_, [&](const Track& t) { return stamp_s - t.last_seen_s > params_.timeout_s; });
}

bool OtherPeople::claims(const PersonMeasurement& m, double target_d2) const {
  return std::any_of(tracks_.begin(), tracks_.end(), [&](const Track& t) {
    const double d2 = t.kalman.mahalanobis2(m.p_O, m.R_O);
    return confirmed(t) && stamp_s_ - t.last_seen_s <= params_.claim_seen_s && d2 < params_.gate_chi2 &&
           d2 < target_d2;
  });
}

bool OtherPeople::claimsOutright(const PersonMeasurement& m) const {
  return std::any_of(tracks_.begin(), tracks_.end(), [&](const Track& t) {
    return confirmed(t) && (t.kalman.position() - m.p_O).norm() < params_.duplicate_m &&
           t.kalman.mahalanobis2(m.p_O, m.R_O) < params_.gate_chi2;
  });
}

bool OtherPeople::anyWithin(const Eigen::Vector2d& p_O, double radius_m) const {
  return std::any_of(tracks_.begin(), tracks_.end(),
                     [&](const Track& t) { return (t.kalman.position() - p_O).norm() < radius_m; });
}

void OtherPeople::update(const std::vector<PersonMeasurement>& detections, double stamp_s,
                         const std::optional<Eigen::Vector2d>& target_p_O, const GroundKalman& target) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> cost(detections.size(), std::vector<double>(tracks_.size(), inf));
  for (std::size_t i = 0; i < detections.size(); ++i) {
    // With the target unseen, a detection its prediction explains better may be the target.
    const double target_d2 = !target_p_O && target.initialized()
                                 ? target.mahalanobis2(detections[i].p_O, detections[i].R_O)
                                 : inf;
    for (std::size_t k = 0; k < tracks_.size(); ++k) {
      const double d2 = tracks_[k].kalman.mahalanobis2(detections[i].p_O, detections[i].R_O);
      if (d2 < params_.gate_chi2 && d2 < target_d2) cost[i][k] = d2;
    }
  }
  const std::vector<int> match = assignMinCost(cost, params_.gate_chi2);
  // Positions before this frame's updates: what a left-over detection is compared with.
  std::vector<Eigen::Vector2d> known;
  for (const auto& t : tracks_) known.push_back(t.kalman.position());
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (match[i] < 0) continue;
    Track& t = tracks_[static_cast<std::size_t>(match[i])];
    t.kalman.update(detections[i].p_O, detections[i].R_O);
    t.last_seen_s = stamp_s;
    ++t.hits;
  }
  if (target_p_O) {
    for (std::size_t i = 0; i < detections.size(); ++i) {
      if (match[i] >= 0 || static_cast<int>(tracks_.size()) >= params_.max_tracks) continue;
      const PersonMeasurement& d = detections[i];
      if ((d.p_O - *target_p_O).norm() < params_.spawn_separation_m) continue;
      if (target.mahalanobis2(d.p_O, d.R_O) < params_.gate_chi2) continue;
      const bool duplicate = std::any_of(known.begin(), known.end(), [&](const Eigen::Vector2d& p) {
        return (d.p_O - p).norm() < params_.duplicate_m;
      });
      if (duplicate) continue;
      Track t{GroundKalman(params_.kalman), stamp_s};
      t.kalman.init(d.p_O, d.R_O);
      tracks_.push_back(t);
      known.push_back(d.p_O);
    }
    // Not one seen lately that moves unlike the target: someone passing it.
    std::erase_if(tracks_, [&](const Track& t) {
      const Eigen::Vector2d dv = t.kalman.velocity() - target.velocity();
      const Eigen::Matrix2d S = t.kalman.covariance().bottomRightCorner<2, 2>() +
                                target.covariance().bottomRightCorner<2, 2>();
      const bool passing = stamp_s - t.last_seen_s <= params_.passing_seen_s &&
                           dv.norm() >= params_.passing_speed_mps &&
                           dv.dot(S.inverse() * dv) >= params_.passing_chi2;
      return !passing && (t.kalman.position() - *target_p_O).norm() < params_.merge_m;
    });
  }
}

}  // namespace followsim
