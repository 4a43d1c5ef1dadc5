#include "tracking/oracle_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace followsim {
namespace {

// A target walking away and to the right: every frame's truth differs from the others.
TargetTruth walkingTruth(std::int64_t i) {
  TargetTruth t;
  t.in_view = true;
  t.visible_fraction = 1.0;
  t.p_CT = {0.02 * static_cast<double>(i), 0.1, 3.0 + 0.01 * static_cast<double>(i)};
  t.box = cv::Rect2d(100.0 + static_cast<double>(i), 50, 40, 120);
  return t;
}

StereoFrame frameAt(std::int64_t index) {
  StereoFrame f;
  f.left = cv::Mat::zeros(48, 64, CV_8UC3);
  f.right = f.left;
  f.index = index;
  f.stamp_s = static_cast<double>(index) / 15.0;
  return f;
}

TrackerContext contextWith(const OracleParams& p, std::uint64_t seed = 1,
                           TruthSource truth = walkingTruth) {
  TrackerContext c;
  c.calibration.intrinsics = CameraIntrinsics::fromFovy(640, 480, 60.0);
  c.oracle = p;
  c.seed = seed;
  c.truth = std::move(truth);
  return c;
}

// init on frame 0, then one estimate per frame 1..n.
std::vector<TargetEstimate> run(OracleTracker& tracker, int n) {
  const cv::Rect2d box(10, 10, 20, 20);
  tracker.init(frameAt(0), box, {});
  std::vector<TargetEstimate> out;
  for (int i = 1; i <= n; ++i) out.push_back(tracker.update(frameAt(i), {}));
  return out;
}

void expectSame(const TargetEstimate& a, const TargetEstimate& b) {
  EXPECT_EQ(a.seen, b.seen);
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.has_position, b.has_position);
  EXPECT_EQ(a.box, b.box);
  EXPECT_EQ(a.p_CT, b.p_CT);
  EXPECT_EQ(a.confidence, b.confidence);
}

TEST(OracleTracker, IsNamedOracleInTheRegistry) {
  auto tracker = makeTracker("oracle", contextWith({}));
  EXPECT_EQ(tracker->name(), "oracle");
}

TEST(OracleTracker, ConstructorThrowsWithoutGroundTruth) {
  EXPECT_THROW(OracleTracker(contextWith({}, 1, TruthSource{})), std::invalid_argument);
}

TEST(OracleTracker, ConstructorRejectsOutOfRangeParams) {
  OracleParams p;
  p.dropout_prob = 1.5;
  EXPECT_THROW(OracleTracker{contextWith(p)}, std::invalid_argument);
  p = {};
  p.latency_frames = -1;
  EXPECT_THROW(OracleTracker{contextWith(p)}, std::invalid_argument);
}

TEST(OracleTracker, UpdateBeforeInitThrows) {
  OracleTracker tracker(contextWith({}));
  EXPECT_THROW(tracker.update(frameAt(0), {}), std::logic_error);
}

TEST(OracleTracker, ZeroNoiseReproducesTruthExactly) {
  OracleTracker tracker(contextWith({}));
  const auto out = run(tracker, 60);
  for (int i = 1; i <= 60; ++i) {
    const TargetEstimate& e = out[i - 1];
    const TargetTruth t = walkingTruth(i);
    ASSERT_TRUE(e.seen) << i;
    EXPECT_EQ(e.state, TrackState::kTracking);
    EXPECT_TRUE(e.has_position);
    EXPECT_EQ(e.p_CT, t.p_CT) << i;
    EXPECT_EQ(e.box, t.box) << i;
    EXPECT_EQ(e.confidence, 1.0);
  }
}

TEST(OracleTracker, LatencyReportsTruthOfThatManyFramesAgo) {
  OracleParams p;
  p.latency_frames = 3;
  OracleTracker tracker(contextWith(p));
  const auto out = run(tracker, 30);
  for (int i = 1; i <= 30; ++i) {
    // Before three frames of history exist, the oldest (the init frame) stands in.
    const TargetTruth t = walkingTruth(i >= 3 ? i - 3 : 0);
    EXPECT_EQ(out[i - 1].p_CT, t.p_CT) << i;
    EXPECT_EQ(out[i - 1].box, t.box) << i;
  }
}

TEST(OracleTracker, NoiseHasTheConfiguredSpreadAndMovesPositionWithTheBox) {
  OracleParams p;
  p.box_noise_px = 2.0;
  p.range_noise_frac = 0.05;
  const auto context = contextWith(p, 42);
  OracleTracker tracker(context);
  const int n = 5000;
  const auto out = run(tracker, n);
  double sum_du2 = 0, sum_range = 0, sum_range2 = 0;
  for (int i = 1; i <= n; ++i) {
    const TargetEstimate& e = out[i - 1];
    const TargetTruth t = walkingTruth(i);
    const double du = e.box.x - t.box.x;
    sum_du2 += du * du;
    const double r = e.p_CT.z() / t.p_CT.z();
    sum_range += r;
    sum_range2 += r * r;
    // The reported point projects where the noisy box says it is.
    const auto& k = context.calibration.intrinsics;
    const Eigen::Vector2d shift = k.project(e.p_CT) - k.project(t.p_CT);
    EXPECT_NEAR(shift.x(), du, 1e-6);
    EXPECT_NEAR(shift.y(), e.box.y - t.box.y, 1e-6);
  }
  EXPECT_NEAR(std::sqrt(sum_du2 / n), 2.0, 0.15);
  const double mean = sum_range / n;
  EXPECT_NEAR(mean, 1.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum_range2 / n - mean * mean), 0.05, 0.004);
}

TEST(OracleTracker, DropoutsStartAtTheConfiguredRateAndLastTheConfiguredFrames) {
  OracleParams p;
  p.dropout_prob = 0.05;
  p.dropout_frames = 4;
  OracleTracker tracker(contextWith(p, 7));
  const int n = 20000;
  const auto out = run(tracker, n);
  int dropped = 0, run_length = 0;
  for (int i = 0; i < n; ++i) {
    if (!out[i].seen) {
      ++dropped;
      ++run_length;
      // Short dropouts coast on the last position.
      EXPECT_EQ(out[i].state, TrackState::kOccluded);
      EXPECT_TRUE(out[i].has_position);
    }
    if (out[i].seen || i == n - 1) {
      // Back-to-back dropouts chain, so a run of unseen frames is a multiple of the length.
      if (out[i].seen) {
        EXPECT_EQ(run_length % p.dropout_frames, 0) << "frame " << i;
      }
      run_length = 0;
    }
  }
  const double starts = dropped / static_cast<double>(p.dropout_frames);
  // A dropout can only start on a frame that is not already inside one.
  const double eligible = n - (p.dropout_frames - 1) * starts;
  EXPECT_NEAR(starts / eligible, p.dropout_prob, 0.01);

  OracleTracker again(contextWith(p, 7));
  const auto repeat = run(again, 500);
  OracleTracker other(contextWith(p, 8));
  const auto different = run(other, 500);
  int differs = 0;
  for (int i = 0; i < 500; ++i) {
    EXPECT_EQ(repeat[i].seen, out[i].seen) << i;
    differs += different[i].seen != out[i].seen;
  }
  EXPECT_GT(differs, 0);
}

TEST(OracleTracker, SameSeedGivesIdenticalOutputs) {
  OracleParams p;
  p.box_noise_px = 3.0;
  p.range_noise_frac = 0.1;
  p.latency_frames = 2;
  p.dropout_prob = 0.1;
  p.dropout_frames = 3;
  OracleTracker a(contextWith(p, 99)), b(contextWith(p, 99)), c(contextWith(p, 100));
  const auto out_a = run(a, 300), out_b = run(b, 300), out_c = run(c, 300);
  // A second init restarts the stream.
  const auto out_a2 = run(a, 300);
  int differs = 0;
  for (int i = 0; i < 300; ++i) {
    expectSame(out_a[i], out_b[i]);
    expectSame(out_a[i], out_a2[i]);
    differs += out_a[i].p_CT != out_c[i].p_CT;
  }
  EXPECT_GT(differs, 250);
}

TEST(OracleTracker, LowVisibilityIsOccludedWithLastPositionThenLost) {
  // Fully visible up to frame 10, then mostly hidden.
  auto truth = [](std::int64_t i) {
    TargetTruth t = walkingTruth(i);
    if (i > 10) t.visible_fraction = 0.1;
    return t;
  };
  OracleTracker tracker(contextWith({}, 1, truth));
  const auto out = run(tracker, 40);
  for (int i = 1; i <= 10; ++i) EXPECT_TRUE(out[i - 1].seen) << i;
  const int coast = OracleTracker::kCoastFrames;
  double previous_confidence = 1.0;
  for (int i = 11; i <= 10 + coast; ++i) {
    const TargetEstimate& e = out[i - 1];
    EXPECT_FALSE(e.seen) << i;
    EXPECT_EQ(e.state, TrackState::kOccluded) << i;
    ASSERT_TRUE(e.has_position) << i;
    EXPECT_EQ(e.p_CT, walkingTruth(10).p_CT) << i;
    EXPECT_LT(e.confidence, previous_confidence) << i;
    EXPECT_GT(e.confidence, 0.0) << i;
    previous_confidence = e.confidence;
  }
  for (int i = 11 + coast; i <= 40; ++i) {
    const TargetEstimate& e = out[i - 1];
    EXPECT_FALSE(e.seen) << i;
    EXPECT_EQ(e.state, TrackState::kLost) << i;
    EXPECT_FALSE(e.has_position) << i;
    EXPECT_EQ(e.confidence, 0.0) << i;
  }
}

TEST(OracleTracker, OutOfViewIsNotSeenAndRecoversWhenBack) {
  auto truth = [](std::int64_t i) {
    TargetTruth t = walkingTruth(i);
    t.in_view = i < 5 || i > 30;
    return t;
  };
  OracleTracker tracker(contextWith({}, 1, truth));
  const auto out = run(tracker, 40);
  EXPECT_TRUE(out[3].seen);
  EXPECT_FALSE(out[10].seen);
  EXPECT_EQ(out[29].state, TrackState::kLost);
  EXPECT_TRUE(out[30].seen);
  EXPECT_EQ(out[30].state, TrackState::kTracking);
  EXPECT_EQ(out[30].p_CT, walkingTruth(31).p_CT);
}

}  // namespace
}  // namespace followsim
