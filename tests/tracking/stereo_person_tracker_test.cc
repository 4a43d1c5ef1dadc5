#include "tracking/stereo_person_tracker.h"

#include <gtest/gtest.h>

#include <opencv2/core/utility.hpp>

#include "synthetic_stereo.h"

namespace followsim {
namespace {

using testing::makeFrame;
using testing::personBox;
using testing::SyntheticPerson;
using testing::testCalibration;

class StereoPersonTrackerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cv::setNumThreads(1);
    context.calibration = testCalibration();
    tracker = makeTracker("stereo", context);
  }
  TargetEstimate step(const std::vector<SyntheticPerson>& people) {
    return tracker->update(makeFrame(context.calibration, people, k++), Odometry{});
  }
  void start(const SyntheticPerson& p) {
    tracker->init(makeFrame(context.calibration, {p}, k), personBox(context.calibration, p), Odometry{});
  }
  TrackerContext context;
  std::unique_ptr<Tracker> tracker;
  std::int64_t k = 0;
};

TEST_F(StereoPersonTrackerTest, IsRegisteredAsStereo) { EXPECT_EQ(tracker->name(), "stereo"); }

TEST_F(StereoPersonTrackerTest, TracksAWalkingPersonWithRange) {
  SyntheticPerson p;
  start(p);
  for (int i = 0; i < 30; ++i) {
    p.x_m = 0.01 * i;
    p.z_m = 3.0 + 0.02 * i;
    const TargetEstimate e = step({p});
    ASSERT_TRUE(e.seen) << "frame " << i;
    EXPECT_EQ(e.state, TrackState::kTracking);
    const cv::Rect2d truth = personBox(context.calibration, p);
    EXPECT_LT(std::abs((e.box.x + 0.5 * e.box.width) - (truth.x + 0.5 * truth.width)), 10) << i;
    EXPECT_NEAR(e.p_CT.z(), p.z_m, 0.25) << i;
  }
}

TEST_F(StereoPersonTrackerTest, StateTransitionsThroughOcclusionLossAndReacquisition) {
  SyntheticPerson p;
  start(p);
  for (int i = 0; i < 5; ++i) ASSERT_EQ(step({p}).state, TrackState::kTracking);
  // The target vanishes: coasting on the prediction first ...
  TargetEstimate e = step({});
  EXPECT_EQ(e.state, TrackState::kOccluded);
  EXPECT_FALSE(e.seen);
  EXPECT_TRUE(e.has_position);
  EXPECT_NEAR(e.p_CT.z(), 3.0, 0.3);
  const double c0 = e.confidence;
  for (int i = 0; i < 10; ++i) e = step({});
  EXPECT_EQ(e.state, TrackState::kOccluded);
  EXPECT_LT(e.confidence, c0);
  // ... then lost after the timeout (1.5 s = 23 frames at 15 Hz).
  for (int i = 0; i < 15; ++i) e = step({});
  EXPECT_EQ(e.state, TrackState::kLost);
  EXPECT_FALSE(e.has_position);
  // It comes back a little to the side and is re-acquired.
  p.x_m = 0.25;
  bool back = false;
  for (int i = 0; i < 10 && !back; ++i) back = step({p}).state == TrackState::kTracking;
  EXPECT_TRUE(back);
  e = step({p});
  EXPECT_TRUE(e.seen);
  EXPECT_NEAR(e.p_CT.x(), 0.25, 0.1);
  EXPECT_NEAR(e.p_CT.z(), 3.0, 0.3);
}

TEST_F(StereoPersonTrackerTest, SameClothesCrosserInFrontDoesNotStealTheTrack) {
  SyntheticPerson target;  // 3 m away
  start(target);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(step({target}).seen);
  // A person in the same clothes walks across 1.2 m in front; the target is hidden meanwhile
  // (the crosser hides it fully while in front of it).
  SyntheticPerson crosser = target;
  crosser.z_m = 1.8;
  for (int i = 0; i <= 12; ++i) {
    crosser.x_m = -0.6 + 0.1 * i;
    const bool hides = std::abs(crosser.x_m) < 0.35;
    std::vector<SyntheticPerson> people{crosser};
    if (!hides) people.push_back(target);
    const TargetEstimate e = step(people);
    if (e.has_position) {
      EXPECT_NEAR(e.p_CT.z(), 3.0, 0.4) << "crossing frame " << i;
    }
    if (e.seen) {
      const cv::Rect2d truth = personBox(context.calibration, target);
      EXPECT_LT(std::abs((e.box.x + 0.5 * e.box.width) - (truth.x + 0.5 * truth.width)), 20)
          << "crossing frame " << i;
    }
    if (hides) {
      EXPECT_FALSE(e.seen) << "the depth gate lets the crosser in, frame " << i;
    }
  }
  TargetEstimate e;
  for (int i = 0; i < 3; ++i) e = step({target});
  EXPECT_TRUE(e.seen);
  EXPECT_NEAR(e.p_CT.z(), 3.0, 0.3);
}

// The lights drop to 30 % and come back: every frame is still the target's, and as sure as in
// full light.
TEST_F(StereoPersonTrackerTest, KeepsTheTargetThroughSuddenChangesOfLight) {
  struct Outcome {
    int seen = 0;
    double lowest_confidence = 1;
  };
  auto run = [&](Tracker& t) {
    SyntheticPerson p;
    p.pants = cv::Scalar(70, 40, 40);
    k = 0;
    t.init(makeFrame(context.calibration, {p}, k), personBox(context.calibration, p), Odometry{});
    Outcome o;
    for (int i = 0; i < 60; ++i) {
      StereoFrame f = makeFrame(context.calibration, {p}, ++k);
      if (i >= 15 && i < 40) {
        f.left.convertTo(f.left, -1, 0.3);
        f.right.convertTo(f.right, -1, 0.3);
      }
      const TargetEstimate e = t.update(f, Odometry{});
      o.seen += e.seen;
      o.lowest_confidence = std::min(o.lowest_confidence, e.confidence);
    }
    return o;
  };
  const Outcome with_gain = run(*tracker);
  EXPECT_EQ(with_gain.seen, 60);
  EXPECT_GT(with_gain.lowest_confidence, 0.8);
  // Without gain control the dimmed target looks less like itself: the test sees the gain work.
  StereoPersonTrackerParams no_gain;
  no_gain.max_gain = 1;
  StereoPersonTracker plain(context, no_gain);
  const Outcome without = run(plain);
  EXPECT_LT(without.lowest_confidence, with_gain.lowest_confidence - 0.1)
      << "with gain " << with_gain.lowest_confidence << ", without " << without.lowest_confidence;
}

TEST_F(StereoPersonTrackerTest, ReacquiresALostTargetAtAnotherRange) {
  SyntheticPerson p;  // 3 m
  start(p);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(step({p}).seen);
  TargetEstimate e;
  for (int i = 0; i < 30; ++i) e = step({});
  ASSERT_EQ(e.state, TrackState::kLost);
  // Back, twice as far and off to the side: the search looks for people of every size.
  p.z_m = 6.0;
  p.x_m = -1.2;
  int frames = 0;
  for (; frames < 15 && !step({p}).seen; ++frames) {
  }
  EXPECT_LT(frames, 15) << "not re-acquired within 1 s";
  e = step({p});
  ASSERT_TRUE(e.seen);
  EXPECT_NEAR(e.p_CT.z(), 6.0, 0.5);
  EXPECT_NEAR(e.p_CT.x(), -1.2, 0.2);
}

TEST_F(StereoPersonTrackerTest, BoxWidthFollowsTheSilhouette) {
  SyntheticPerson p;  // starts in a front view, 0.5 m wide
  start(p);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(step({p}).seen);
  p.width_m = 0.3;  // turns sideways
  TargetEstimate e;
  for (int i = 0; i < 3; ++i) e = step({p});
  ASSERT_TRUE(e.seen);
  const cv::Rect2d truth = personBox(context.calibration, p);
  EXPECT_NEAR(e.box.width, truth.width, 8);
}

}  // namespace
}  // namespace followsim
