#include "tracking/patch_disparity.h"

#include <gtest/gtest.h>

#include "synthetic_stereo.h"

namespace followsim {
namespace {

using testing::makeFrame;
using testing::personBox;
using testing::SyntheticPerson;
using testing::testCalibration;

TEST(PatchDisparity, RecoversDisparityOfPersonAtThreeMetres) {
  const auto c = testCalibration();
  SyntheticPerson p;
  const StereoFrame f = makeFrame(c, {p}, 0);
  const cv::Rect2d b = personBox(c, p);
  PatchDisparity pd;
  const auto samples = pd.measure(f, cv::Rect2d(b.x + 0.2 * b.width, b.y + 0.2 * b.height,
                                                0.6 * b.width, 0.7 * b.height), 2, 60);
  ASSERT_GE(samples.size(), 10u);
  const DepthAgreement a = dominantDisparity(samples, 1.0);
  EXPECT_NEAR(a.disparity_px, std::round(c.disparityPx(3.0)), 0.6);
  EXPECT_GT(a.ratio, 0.8);
}

TEST(PatchDisparity, OccluderInFrontLowersDepthRatio) {
  const auto c = testCalibration();
  SyntheticPerson target, occluder;
  occluder.z_m = 1.8;
  occluder.x_m = 0.15;  // covers much of the target's box
  const StereoFrame f = makeFrame(c, {target, occluder}, 0);
  const cv::Rect2d b = personBox(c, target);
  PatchDisparity pd;
  const auto samples = pd.measure(f, b, 2, 60);
  const DepthAgreement a = agreeWith(samples, c.disparityPx(3.0), 1.5);
  EXPECT_LT(a.ratio, 0.6);
}

}  // namespace
}  // namespace followsim
