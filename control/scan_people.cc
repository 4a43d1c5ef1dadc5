#include "control/scan_people.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace followsim {

const std::vector<int>& ScanPeople::update(double t_s, const std::vector<Eigen::Vector2d>& points_O,
                                           const Eigen::Vector2d& p_OR) {
  const std::size_t n = points_O.size();
  owner_.assign(n, -1);
  // Clusters by flood fill over the link distance (a few hundred returns: the square is cheap).
  std::vector<int> cluster(n, -1);
  std::vector<std::vector<std::size_t>> members;
  const double link2 = params_.link_m * params_.link_m, range2 = params_.range_m * params_.range_m;
  for (std::size_t i = 0; i < n; ++i) {
    if (cluster[i] >= 0 || (points_O[i] - p_OR).squaredNorm() > range2) continue;
    const int c = static_cast<int>(members.size());
    members.push_back({i});
    cluster[i] = c;
    for (std::size_t k = 0; k < members[c].size(); ++k) {
      const Eigen::Vector2d q = points_O[members[c][k]];
      for (std::size_t j = 0; j < n; ++j)
        if (cluster[j] < 0 && (points_O[j] - q).squaredNorm() <= link2 && (points_O[j] - p_OR).squaredNorm() <= range2) {
          cluster[j] = c;
          members[c].push_back(j);
        }
    }
  }
  // Person candidates: narrow clusters, their centre and radius.
  struct Candidate {
    Eigen::Vector2d c;
    double r;
    int cluster;
  };
  std::vector<Candidate> candidates;
  for (std::size_t c = 0; c < members.size(); ++c) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto i : members[c]) centre += points_O[i];
    centre /= static_cast<double>(members[c].size());
    double r = 0;
    for (const auto i : members[c]) r = std::max(r, (points_O[i] - centre).norm());
    if (2 * r <= params_.max_width_m) candidates.push_back({centre, r, static_cast<int>(c)});
  }
  // Nearest pairs first, each track and candidate used once.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    const Track& tr = tracks_[t];
    const Eigen::Vector2d predicted = tr.p_O + (tr.fit.valid() ? Eigen::Vector2d(tr.fit.velocity() * (t_s - tr.last_s)) : Eigen::Vector2d::Zero());
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const double d = (candidates[k].c - predicted).norm();
      if (d <= params_.gate_m) pairs.emplace_back(d, t, k);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> track_of(candidates.size(), -1);
  std::vector<char> used(tracks_.size(), 0);
  for (const auto& [d, t, k] : pairs) {
    if (used[t] || track_of[k] >= 0) continue;
    used[t] = 1;
    track_of[k] = static_cast<int>(t);
  }
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (track_of[k] < 0) {
      track_of[k] = static_cast<int>(tracks_.size());
      tracks_.push_back({candidates[k].c, t_s, TargetVelocityFit{}});
      used.push_back(1);
    }
    Track& tr = tracks_[static_cast<std::size_t>(track_of[k])];
    tr.p_O = candidates[k].c;
    tr.last_s = t_s;
    tr.fit.add(t_s, candidates[k].c);
  }
  people_.clear();
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Track& tr = tracks_[static_cast<std::size_t>(track_of[k])];
    ScanPerson p;
    p.p_O = candidates[k].c;
    p.radius_m = candidates[k].r;
    if (tr.fit.valid()) p.v_O = tr.fit.velocity();
    p.moving = p.v_O.norm() >= params_.moving_mps;
    for (const auto i : members[static_cast<std::size_t>(candidates[k].cluster)]) owner_[i] = static_cast<int>(people_.size());
    people_.push_back(p);
  }
  std::erase_if(tracks_, [&](const Track& tr) { return tr.last_s < t_s - params_.forget_s; });
  return owner_;
}

double timeToCollision(const Eigen::Vector2d& p_a, const Eigen::Vector2d& v_a, const Eigen::Vector2d& p_b,
                       const Eigen::Vector2d& v_b, double radius_sum_m) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d dp = p_b - p_a, dv = v_b - v_a;
  const double c = dp.squaredNorm() - radius_sum_m * radius_sum_m, b = dp.dot(dv), a = dv.squaredNorm();
  if (c <= 0) return b < 0 ? 0.0 : kNever;  // overlapping: closing or parting
  if (b >= 0 || a < 1e-12) return kNever;   // not closing
  const double disc = b * b - a * c;
  if (disc <= 0) return kNever;             // they pass wider than radius_sum_m
  return c / (-b + std::sqrt(disc));        // (-b - sqrt(disc)) / a, without the cancellation
}

}  // namespace followsim
