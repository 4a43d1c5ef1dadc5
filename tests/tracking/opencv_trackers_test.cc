#include "tracking/opencv_trackers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace followsim {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kMargin = 32;          // background canvas is this much wider on each side
constexpr int kBackgroundDisp = 4;   // px: the wall behind
constexpr int kTargetDisp = 16;      // px: the target, nearer
constexpr double kStepPx = 2.0;      // target motion per frame, to the right

// A textured wall and a textured rectangle (the "person") in front of it, as a stereo pair: the
// right image is the left one shifted by the known disparity of each surface.
class Scene {
 public:
  Scene() {
    cv::RNG rng(7);
    cv::Mat noise(kHeight, kWidth + 2 * kMargin, CV_8UC3);
    rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar(60, 60, 60), cv::Scalar(160, 160, 160));
    cv::GaussianBlur(noise, background_, cv::Size(0, 0), 2.0);
    cv::Mat blocks(12, 5, CV_8UC3);  // 8 px blocks of saturated colour
    rng.fill(blocks, cv::RNG::UNIFORM, cv::Scalar(0, 0, 0), cv::Scalar(255, 255, 255));
    cv::resize(blocks, target_, cv::Size(40, 96), 0, 0, cv::INTER_NEAREST);
  }

  cv::Rect2d box(int i) const { return {60.0 + kStepPx * i, 70.0, static_cast<double>(target_.cols), static_cast<double>(target_.rows)}; }

  StereoFrame frame(int i, bool with_target = true) const {
    StereoFrame f;
    f.index = i;
    f.stamp_s = i / 15.0;
    f.left = background_(cv::Rect(kMargin, 0, kWidth, kHeight)).clone();
    f.right = background_(cv::Rect(kMargin + kBackgroundDisp, 0, kWidth, kHeight)).clone();
    if (with_target) {
      const cv::Rect b = box(i);
      target_.copyTo(f.left(b));
      target_.copyTo(f.right(b - cv::Point(kTargetDisp, 0)));
    }
    return f;
  }

  StereoCalibration calibration() const {
    StereoCalibration c;
    c.intrinsics = CameraIntrinsics::fromFovy(kWidth, kHeight, 60.0);
    c.baseline_m = 0.12;
    return c;
  }

 private:
  cv::Mat background_;
  cv::Mat target_;
};

double centreError(const cv::Rect2d& a, const cv::Rect2d& b) {
  const cv::Point2d d = (a.tl() + a.br()) * 0.5 - (b.tl() + b.br()) * 0.5;
  return std::hypot(d.x, d.y);
}

const std::vector<std::string> kBaselines = {"kcf", "csrt", "mil", "boosting"};

class OpenCvBaseline : public ::testing::TestWithParam<std::string> {
 protected:
  TrackerContext context() const {
    TrackerContext c;
    c.calibration = scene_.calibration();
    return c;
  }
  Scene scene_;
};

TEST_P(OpenCvBaseline, IsNamedCorrectlyInTheRegistry) {
  const auto names = trackerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), GetParam()), names.end());
  auto tracker = makeTracker(GetParam(), context());
  ASSERT_NE(tracker, nullptr);
  EXPECT_EQ(tracker->name(), GetParam());
  EXPECT_NE(dynamic_cast<OpenCvTracker*>(tracker.get()), nullptr);
}

TEST_P(OpenCvBaseline, UpdateBeforeInitThrows) {
  auto tracker = makeTracker(GetParam(), context());
  EXPECT_THROW(tracker->update(scene_.frame(0), {}), std::logic_error);
}

TEST_P(OpenCvBaseline, InitRejectsBoxOutsideTheImage) {
  auto tracker = makeTracker(GetParam(), context());
  EXPECT_THROW(tracker->init(scene_.frame(0), cv::Rect2d(400, 300, 20, 20), {}), std::invalid_argument);
}

TEST_P(OpenCvBaseline, FollowsMovingTexturedRectangleWithinTenPixels) {
  auto tracker = makeTracker(GetParam(), context());
  tracker->init(scene_.frame(0), scene_.box(0), {});
  const StereoRange range(scene_.calibration());
  for (int i = 0; i < 40; ++i) {
    const StereoFrame f = scene_.frame(i);
    const TargetEstimate e = tracker->update(f, {});
    ASSERT_TRUE(e.seen) << GetParam() << " lost the target at frame " << i;
    EXPECT_EQ(e.state, TrackState::kTracking);
    EXPECT_LT(centreError(e.box, scene_.box(i)), 10.0) << GetParam() << " frame " << i;
    EXPECT_GE(e.confidence, OpenCvTracker::kFoundConfidence);
    EXPECT_LE(e.confidence, 1.0);
    // The position is the stereo module's range of the reported box, nothing else.
    const RegionRange r = range.measure(f, e.box);
    ASSERT_EQ(e.has_position, r.valid) << i;
    if (r.valid) {
      EXPECT_EQ(e.p_CT, r.p_C) << i;
    }
  }
}

// When the target vanishes a baseline either keeps reporting a box (drift: seen, with a box
// inside the image) or says it lost the target (not seen, no position, confidence 0); either way
// it keeps running.
TEST_P(OpenCvBaseline, ReportsHonestlyWhenTheTargetVanishes) {
  auto tracker = makeTracker(GetParam(), context());
  tracker->init(scene_.frame(0), scene_.box(0), {});
  for (int i = 0; i < 5; ++i) tracker->update(scene_.frame(i), {});
  for (int i = 5; i < 20; ++i) {
    const TargetEstimate e = tracker->update(scene_.frame(i, false), {});
    EXPECT_GT(e.box.area(), 0) << i;
    if (e.seen) {
      EXPECT_EQ(e.state, TrackState::kTracking);
    } else {
      EXPECT_EQ(e.state, TrackState::kLost);
      EXPECT_FALSE(e.has_position);
      EXPECT_EQ(e.confidence, 0.0);
    }
  }
}

TEST_P(OpenCvBaseline, SecondInitStartsOver) {
  auto tracker = makeTracker(GetParam(), context());
  tracker->init(scene_.frame(0), scene_.box(0), {});
  for (int i = 0; i < 10; ++i) tracker->update(scene_.frame(i), {});
  tracker->init(scene_.frame(30), scene_.box(30), {});
  const TargetEstimate e = tracker->update(scene_.frame(31), {});
  ASSERT_TRUE(e.seen);
  EXPECT_LT(centreError(e.box, scene_.box(31)), 10.0);
}

INSTANTIATE_TEST_SUITE_P(OpenCvTrackers, OpenCvBaseline, ::testing::ValuesIn(kBaselines),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(OpenCvTracker, KindNamesMatchTheRegistry) {
  EXPECT_EQ(trackerName(OpenCvTrackerKind::kKcf), "kcf");
  EXPECT_EQ(trackerName(OpenCvTrackerKind::kCsrt), "csrt");
  EXPECT_EQ(trackerName(OpenCvTrackerKind::kMil), "mil");
  EXPECT_EQ(trackerName(OpenCvTrackerKind::kBoosting), "boosting");
}

}  // namespace
}  // namespace followsim
