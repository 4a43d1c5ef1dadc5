#pragma once
// The oracle: a "tracker" that reports the simulator's ground truth, degraded on purpose
// (noise, latency, dropouts) so that controllers can be tested apart from perception. It never
// looks at the images. Always labelled "oracle" in outputs: its scores are not a tracker's.

#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <utility>

#include "tracking/tracker.h"

namespace followsim {

class OracleTracker : public Tracker {
 public:
  // Frames the oracle keeps reporting the last seen position (state kOccluded) after the target
  // stops being seen, before it reports kLost without a position; about 1 s at 15 Hz.
  static constexpr int kCoastFrames = 15;

  // Reads context.truth (once per update, at the frame's index), context.oracle and
  // context.seed; the calibration's fx, fy (when positive) turn box noise into lateral position
  // noise. Throws std::invalid_argument when context.truth is empty or context.oracle is out of
  // range (negative noise, latency or dropout length; dropout_prob outside [0, 1]).
  explicit OracleTracker(const TrackerContext& context);

  std::string name() const override { return "oracle"; }
  bool readsGroundTruth() const override { return true; }

 protected:
  // Restarts the random stream from the seed, so init + the same updates repeat exactly.
  void doInit(const StereoFrame& frame, const cv::Rect2d& initial_box,
              const Odometry& odom) override;
  TargetEstimate doUpdate(const StereoFrame& frame, const Odometry& odom) override;

 private:
  void record(std::int64_t index);

  OracleParams params_;
  TruthSource truth_;
  CameraIntrinsics intrinsics_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};

  std::deque<std::pair<std::int64_t, TargetTruth>> history_;  // newest at the back
  int dropout_left_ = 0;      // frames of the current dropout still to come
  int frames_unseen_ = 0;     // consecutive frames without the target
  bool has_last_ = false;     // the target has been seen since init
  Eigen::Vector3d last_p_CT_{0, 0, 0};
  cv::Rect2d last_box_;
};

}  // namespace followsim
