// Rendered frames against the geometry they came from: calibration, depth, masks, disparity.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "sim/egl_context.h"
#include "sim/ground_truth.h"
#include "sim/instance_masks.h"
#include "sim/stereo_renderer.h"
#include "sim/world.h"
#include "tests/sim/one_person_scene.h"

namespace followsim {
namespace {

using test::oneStandingPerson;

struct Rendered {
  cv::Mat left, right, depth, depth_right, mask_left, mask_right;
  std::vector<PersonTruth> labels;
};

Rendered render(World& world, const SceneConfig& config) {
  StereoRenderer renderer(world, config.camera);
  Rendered r;
  renderer.renderColour(r.left, r.right, &r.depth, &r.depth_right);
  instanceMaskFromDepth(world, 0, r.depth, r.mask_left);
  instanceMaskFromDepth(world, 1, r.depth_right, r.mask_right);
  r.labels = labelPeople(world, r.mask_left, r.mask_right);
  return r;
}

TEST(StereoRenderer, ProjectedPelvisLandsInsideItsMask) {
  processEglContext();
  for (double d : {2.0, 4.0, 6.0}) {
    for (double lateral : {-0.8, 0.0, 0.9}) {
      const SceneConfig config = oneStandingPerson(d, lateral);
      World world(config);
      const Rendered r = render(world, config);
      const PersonTruth& t = r.labels[0];
      ASSERT_TRUE(t.in_left) << "person at " << d << " m not rendered";
      const Eigen::Vector2d uv = world.calibration().intrinsics.project(t.p_C_pelvis);
      const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
      ASSERT_GE(u, 0);
      ASSERT_LT(u, r.mask_left.cols);
      ASSERT_GE(v, 0);
      ASSERT_LT(v, r.mask_left.rows);
      EXPECT_EQ(r.mask_left.at<unsigned short>(v, u), 1) << "pelvis pixel (" << u << ", " << v
                                                         << ") outside the mask at " << d << " m";
      EXPECT_TRUE(t.box_left.contains(cv::Point2d(u, v)));
    }
  }
}

TEST(StereoRenderer, DepthAtPelvisMatchesItsCameraFrameDepth) {
  processEglContext();
  const SceneConfig config = oneStandingPerson(3.0);
  World world(config);
  const Rendered r = render(world, config);
  const PersonTruth& t = r.labels[0];
  const Eigen::Vector2d uv = world.calibration().intrinsics.project(t.p_C_pelvis);
  const float z = r.depth.at<float>(static_cast<int>(uv.y()), static_cast<int>(uv.x()));
  // The surface is in front of the pelvis centre by about the pelvis's half depth.
  EXPECT_LT(z, t.p_C_pelvis.z());
  EXPECT_GT(z, t.p_C_pelvis.z() - 0.2);
}

TEST(StereoRenderer, PatchDisparityEqualsFocalTimesBaselineOverDepth) {
  processEglContext();
  for (double d : {2.0, 3.5, 5.0}) {
    const SceneConfig config = oneStandingPerson(d);
    World world(config);
    const Rendered r = render(world, config);
    const PersonTruth& t = r.labels[0];
    // A textured patch on the torso in the left image, found in the right image along the row.
    const Eigen::Vector2d uv = world.calibration().intrinsics.project(t.p_C_pelvis);
    const int half = std::max(6, static_cast<int>(t.box_left.width * 0.2));
    const cv::Rect patch(static_cast<int>(uv.x()) - half, static_cast<int>(t.box_left.y + 0.3 * t.box_left.height) - half,
                         2 * half + 1, 2 * half + 1);
    cv::Mat gl, gr;
    cv::cvtColor(r.left, gl, cv::COLOR_BGR2GRAY);
    cv::cvtColor(r.right, gr, cv::COLOR_BGR2GRAY);
    const cv::Rect band(0, patch.y, gr.cols, patch.height);
    cv::Mat score;
    cv::matchTemplate(gr(band), gl(patch), score, cv::TM_SQDIFF);
    cv::Point best;
    cv::minMaxLoc(score, nullptr, nullptr, &best, nullptr);
    // Sub-pixel peak from a parabola through the neighbours.
    double x = best.x;
    if (best.x > 0 && best.x < score.cols - 1) {
      const float a = score.at<float>(0, best.x - 1), b = score.at<float>(0, best.x),
                  c = score.at<float>(0, best.x + 1);
      if (a + c - 2 * b > 0) x += 0.5 * (a - c) / (a + c - 2 * b);
    }
    const double disparity = patch.x - x;
    cv::Mat patch_depth = r.depth(patch);
    const double z = cv::mean(patch_depth)[0];
    const double expected = world.calibration().disparityPx(z);
    EXPECT_NEAR(disparity, expected, 1.0) << "at " << d << " m (depth " << z << " m)";
  }
}

TEST(StereoRenderer, MaskBoxesMatchRightImageShiftedByDisparity) {
  processEglContext();
  const SceneConfig config = oneStandingPerson(3.0);
  World world(config);
  const Rendered r = render(world, config);
  const PersonTruth& t = r.labels[0];
  ASSERT_TRUE(t.in_right);
  const double disparity = world.calibration().disparityPx(t.p_C_pelvis.z());
  EXPECT_NEAR(t.box_left.x - t.box_right.x, disparity, 0.15 * disparity);
  EXPECT_NEAR(t.box_left.y, t.box_right.y, 1.0);
}

TEST(StereoRenderer, HogPeopleDetectorFiresOnAWholePersonFromTwoToSixMetres) {
  processEglContext();
  cv::HOGDescriptor hog;
  hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  for (double d : {2.5, 4.0, 6.0}) {
    const SceneConfig config = oneStandingPerson(d, 0.0, M_PI);
    World world(config);
    const Rendered r = render(world, config);
    std::vector<cv::Rect> found;
    hog.detectMultiScale(r.left, found, 0, cv::Size(8, 8), cv::Size(16, 16), 1.05, 2);
    double best_iou = 0;
    for (const auto& f : found) {
      const cv::Rect2d b(f);
      best_iou = std::max(best_iou, (b & r.labels[0].box_left).area() / (b | r.labels[0].box_left).area());
    }
    // HOG boxes carry a margin around the person: IoU with the tight mask box is modest.
    EXPECT_GT(best_iou, 0.3) << "no HOG detection on the person at " << d << " m (" << found.size()
                             << " detections)";
  }
}

}  // namespace
}  // namespace followsim
