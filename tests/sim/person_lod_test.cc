// Level of detail for distant people: the levels chosen, and what a coarser part changes in the
// rendered frames and their masks.

#include "sim/person_lod.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "sim/egl_context.h"
#include "sim/instance_masks.h"
#include "sim/stereo_renderer.h"
#include "sim/world.h"
#include "tests/sim/one_person_scene.h"

namespace followsim {
namespace {

// The hall's tessellation (models/worlds/*.xml: numslices 14, numstacks 8).
constexpr int kSlices = 14, kStacks = 8;

TEST(PersonLod, EachLevelIsTheCoarsestWithinTheBudget) {
  const double model_sag = tessellationSag(kSlices, kStacks);
  int last_slices = 0;
  for (double radius_px = 60; radius_px >= 0.05; radius_px *= 0.9) {
    const LodLevel level = lodLevel(radius_px, 0.5, kSlices, kStacks);
    if (level.slices == 0) {
      EXPECT_EQ(last_slices, 0) << "a larger part was batched than one of " << radius_px << " px";
      continue;
    }
    EXPECT_LT(level.slices, kSlices);
    EXPECT_LE(radius_px * (tessellationSag(level.slices, level.stacks) - model_sag), 0.5) << radius_px << " px";
    if (last_slices > 0) {
      EXPECT_LE(level.slices, last_slices) << "a smaller part got a finer level at " << radius_px << " px";
    }
    last_slices = level.slices;
  }
  EXPECT_EQ(lodLevel(0.3, 0.5, kSlices, kStacks).slices, 4) << "a part of a pixel gets the coarsest level";
  EXPECT_EQ(lodLevel(100, 0.5, kSlices, kStacks).slices, 0) << "a large part stays MuJoCo's";
}

TEST(PersonLod, ZeroBudgetOrACoarseModelBatchesNothing) {
  EXPECT_EQ(lodLevel(1, 0, kSlices, kStacks).slices, 0);
  EXPECT_EQ(lodLevel(1, 0.5, 4, 2).slices, 0) << "no level is coarser than 4 slices";
}

TEST(PersonLod, SagIsMujocosTessellationDepth) {
  // A 14-slice, 8-stack sphere of radius 1: its faces' centres lie 1 - cos(pi/14) cos(pi/16) inside.
  EXPECT_NEAR(tessellationSag(14, 8), 0.0438, 1e-4);
  EXPECT_GT(tessellationSag(8, 4), tessellationSag(14, 8));
}

struct Frames {
  cv::Mat left, right, depth, mask;
};

Frames renderAt(double distance_m, double lod_px) {
  processEglContext();
  SceneConfig config = test::oneStandingPerson(distance_m);
  config.camera.lod_px = lod_px;
  World world(config);
  StereoRenderer renderer(world, config.camera);
  Frames f;
  renderer.renderColour(f.left, f.right, &f.depth);
  instanceMaskFromDepth(world, 0, f.depth, f.mask);
  return f;
}

// Pixels (of any channel) that differ by more than `threshold` grey levels.
int changedPixels(const cv::Mat& a, const cv::Mat& b, int threshold) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  int n = 0;
  for (int r = 0; r < diff.rows; ++r)
    for (int c = 0; c < diff.cols; ++c) {
      const cv::Vec3b d = diff.at<cv::Vec3b>(r, c);
      n += std::max({d[0], d[1], d[2]}) > threshold;
    }
  return n;
}

TEST(PersonLodRender, ADistantPersonChangesLittleAndOnlyWithLodOn) {
  const Frames off = renderAt(12, 0), on = renderAt(12, 0.5), off_again = renderAt(12, 0);
  EXPECT_EQ(changedPixels(off.left, off_again.left, 0), 0) << "rendering is not repeatable";
  const int changed = changedPixels(off.left, on.left, 0);
  EXPECT_GT(changed, 0) << "lod_px 0.5 drew the person at 12 m as MuJoCo does: no part was batched";
  const int person = cv::countNonZero(off.mask);
  ASSERT_GT(person, 200);
  EXPECT_LT(changedPixels(off.left, on.left, 24), person / 10)
      << changed << " pixels changed of the person's " << person;
}

TEST(PersonLodRender, MaskCoversTheCoarserPartsAsItCoversMujocos) {
  // The person's pixels: nearer than the hall without anyone in it.
  processEglContext();
  SceneConfig empty = test::oneStandingPerson(6);
  empty.people.clear();
  World world(empty);
  StereoRenderer renderer(world, empty.camera);
  cv::Mat l, r, background;
  renderer.renderColour(l, r, &background);
  for (double d : {6.0, 12.0}) {
    for (double lod_px : {0.0, 0.5}) {
      const Frames f = renderAt(d, lod_px);
      const cv::Mat drawn = f.depth < background - 0.01f;
      const int person = cv::countNonZero(drawn), masked = cv::countNonZero((f.mask > 0) & drawn);
      ASSERT_GT(person, 100);
      EXPECT_GE(masked, 0.97 * person) << "at " << d << " m, lod_px " << lod_px << ": " << masked << " of the "
                                       << person << " pixels drawn of the person are in its mask";
      EXPECT_LE(cv::countNonZero(f.mask), person + person / 50) << "mask beyond the person at " << d << " m";
    }
  }
}

}  // namespace
}  // namespace followsim
