#include "tracking/oracle_tracker.h"

#include <algorithm>
#include <stdexcept>

namespace followsim {

namespace {

void check(const OracleParams& p) {
  std::string problems;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) problems += (problems.empty() ? "" : "; ") + what;
  };
  need(p.box_noise_px >= 0, "box_noise_px must be >= 0");
  need(p.range_noise_frac >= 0, "range_noise_frac must be >= 0");
  need(p.latency_frames >= 0, "latency_frames must be >= 0");
  need(p.dropout_prob >= 0 && p.dropout_prob <= 1, "dropout_prob must lie in [0, 1]");
  need(p.dropout_frames >= 0, "dropout_frames must be >= 0");
  need(p.min_visible_fraction >= 0 && p.min_visible_fraction <= 1,
       "min_visible_fraction must lie in [0, 1]");
  if (!problems.empty()) throw std::invalid_argument("oracle: " + problems);
}

}  // namespace

OracleTracker::OracleTracker(const TrackerContext& context)
    : params_(context.oracle),
      truth_(context.truth),
      intrinsics_(context.calibration.intrinsics),
      seed_(context.seed),
      rng_(context.seed) {
  if (!truth_) throw std::invalid_argument("oracle: the tracker context has no ground truth");
  check(params_);
}

void OracleTracker::record(std::int64_t index) {
  // A repeated index (update on the init frame) replaces rather than ages the history.
  if (!history_.empty() && history_.back().first == index) history_.pop_back();
  history_.emplace_back(index, truth_(index));
  while (history_.size() > static_cast<std::size_t>(params_.latency_frames) + 1)
    history_.pop_front();
}

void OracleTracker::doInit(const StereoFrame& frame, const cv::Rect2d& /*initial_box*/,
                           const Odometry& /*odom*/) {
  rng_.seed(seed_);
  normal_.reset();
  uniform_.reset();
  history_.clear();
  dropout_left_ = 0;
  frames_unseen_ = 0;
  record(frame.index);
  // The init frame is where the target was pointed out: it counts as last seen if visible.
  const TargetTruth& t = history_.back().second;
  has_last_ = t.in_view && t.visible_fraction >= params_.min_visible_fraction;
  last_p_CT_ = t.p_CT;
  last_box_ = t.box;
}

TargetEstimate OracleTracker::doUpdate(const StereoFrame& frame, const Odometry& /*odom*/) {
  record(frame.index);
  // With too little history yet, the oldest truth stands in for the delayed one.
  const TargetTruth& t = history_.front().second;

  // Every draw is made every frame, so the stream (and so every later frame) does not depend
  // on what the target did.
  const bool dropout_starts = uniform_(rng_) < params_.dropout_prob;
  const double n_u = normal_(rng_), n_v = normal_(rng_), n_r = normal_(rng_);

  if (dropout_left_ == 0 && dropout_starts) dropout_left_ = params_.dropout_frames;
  const bool in_dropout = dropout_left_ > 0;
  if (in_dropout) --dropout_left_;

  TargetEstimate e;
  e.seen = !in_dropout && t.in_view && t.visible_fraction >= params_.min_visible_fraction;
  if (e.seen) {
    const double du = params_.box_noise_px * n_u, dv = params_.box_noise_px * n_v;
    e.box = t.box;
    e.box.x += du;
    e.box.y += dv;
    // Range noise moves the point along its ray; the scale is kept positive so the point
    // stays in front of the camera.
    const double scale = std::max(0.05, 1.0 + params_.range_noise_frac * n_r);
    e.p_CT = t.p_CT * scale;
    // A shifted box centre means a shifted bearing: move the point sideways to match.
    if (intrinsics_.fx > 0 && intrinsics_.fy > 0) {
      e.p_CT.x() += du * e.p_CT.z() / intrinsics_.fx;
      e.p_CT.y() += dv * e.p_CT.z() / intrinsics_.fy;
    }
    e.has_position = true;
    e.confidence = 1.0;
    e.state = TrackState::kTracking;
    frames_unseen_ = 0;
    has_last_ = true;
    last_p_CT_ = e.p_CT;
    last_box_ = e.box;
    return e;
  }

  ++frames_unseen_;
  if (has_last_ && frames_unseen_ <= kCoastFrames) {
    // Coast on the last seen position; confidence fades over the coasting frames.
    e.state = TrackState::kOccluded;
    e.has_position = true;
    e.p_CT = last_p_CT_;
    e.box = last_box_;
    e.confidence = 0.5 * (1.0 - static_cast<double>(frames_unseen_) / (kCoastFrames + 1));
  } else {
    e.state = TrackState::kLost;
  }
  return e;
}

}  // namespace followsim
