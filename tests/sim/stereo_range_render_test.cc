// StereoRange on rendered frames: the range of a person's region against the rendered depth.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <vector>

#include "sim/egl_context.h"
#include "sim/ground_truth.h"
#include "sim/instance_masks.h"
#include "sim/stereo_renderer.h"
#include "sim/world.h"
#include "tests/sim/one_person_scene.h"
#include "tracking/stereo_range.h"

namespace followsim {
namespace {

using test::oneStandingPerson;

// The central part of a person's box that StereoRange measures (torso): the same fractions as
// its defaults, so the truth is the depth of the surface the matcher actually sees.
cv::Rect coreOf(const cv::Rect2d& box, const StereoRangeParams& p, const cv::Size& image) {
  const cv::Rect2d core(box.x + p.core_left * box.width, box.y + p.core_top * box.height,
                        (p.core_right - p.core_left) * box.width,
                        (p.core_bottom - p.core_top) * box.height);
  return cv::Rect(cv::Point(static_cast<int>(core.x), static_cast<int>(core.y)),
                  cv::Point(static_cast<int>(std::ceil(core.br().x)),
                            static_cast<int>(std::ceil(core.br().y)))) &
         cv::Rect(cv::Point(0, 0), image);
}

// Median metric depth of the person's own pixels inside the core: the honest range of the region.
double medianPersonDepth(const cv::Mat& depth, const cv::Mat& mask, const cv::Rect& core) {
  std::vector<float> z;
  for (int v = core.y; v < core.br().y; ++v) {
    for (int u = core.x; u < core.br().x; ++u) {
      if (mask.at<unsigned short>(v, u) == 1 && depth.at<float>(v, u) > kNoDepth) {
        z.push_back(depth.at<float>(v, u));
      }
    }
  }
  if (z.empty()) return 0;
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  return z[z.size() / 2];
}

struct Case {
  double distance_m;
  double lateral_m;
  double heading_rad;  // M_PI faces the robot, M_PI / 2 is sideways
  double bound;        // allowed relative error against the rendered torso depth
};

TEST(StereoRangeRender, ErrorWithinThreePercentAtTwoAndFivePercentAtFiveMetres) {
  processEglContext();
  std::vector<Case> cases;
  for (double d : {2.0, 3.0, 4.0, 5.0}) {
    // Linear between the 3 % at 2 m and 5 % at 5 m.
    const double bound = 0.03 + (d - 2.0) * (0.02 / 3.0);
    for (double lateral : {0.0, 0.25 * d}) {
      for (double heading : {M_PI, M_PI / 2}) cases.push_back({d, lateral, heading, bound});
    }
  }
  double worst = 0;
  for (const Case& c : cases) {
    const SceneConfig config = oneStandingPerson(c.distance_m, c.lateral_m, c.heading_rad);
    World world(config);
    StereoRenderer renderer(world, config.camera);
    StereoFrame frame;
    cv::Mat depth, depth_right, mask_left, mask_right;
    renderer.renderColour(frame.left, frame.right, &depth, &depth_right);
    instanceMaskFromDepth(world, 0, depth, mask_left);
    instanceMaskFromDepth(world, 1, depth_right, mask_right);
    const std::vector<PersonTruth> labels = labelPeople(world, mask_left, mask_right);
    ASSERT_TRUE(labels[0].in_left);
    const cv::Rect2d& box = labels[0].box_left;

    const StereoRange range(world.calibration());
    const RegionRange r = range.measure(frame, box);
    const double truth =
        medianPersonDepth(depth, mask_left, coreOf(box, StereoRangeParams{}, depth.size()));
    const double pelvis_z = labels[0].p_C_pelvis.z();
    ASSERT_GT(truth, 0);
    const double error = (r.depth_m - truth) / truth;
    std::printf(
        "[ range    ] %.1f m lateral %+.2f m %s: depth %.3f m  torso %.3f m (%+.2f %%)  "
        "pelvis z %.3f m (%+.2f %%)  disparity %.2f px  confidence %.2f  windows %d/%d\n",
        c.distance_m, c.lateral_m, c.heading_rad == M_PI ? "facing  " : "sideways", r.depth_m,
        truth, 100 * error, pelvis_z, 100 * (r.depth_m - pelvis_z) / pelvis_z, r.disparity_px,
        r.confidence, r.patches_in_cluster, r.patches_matched);
    ASSERT_TRUE(r.valid) << "no range at " << c.distance_m << " m";
    EXPECT_LT(std::abs(error), c.bound) << "at " << c.distance_m << " m, lateral " << c.lateral_m
                                        << " m, heading " << c.heading_rad;
    EXPECT_GT(r.confidence, 0.3);
    // The box centre backprojected at that depth lies near the body's line of sight.
    EXPECT_NEAR(r.p_C.z(), r.depth_m, 1e-9);
    EXPECT_NEAR(r.p_C.x(), labels[0].p_C_pelvis.x(), 0.15);
    worst = std::max(worst, std::abs(error) / c.bound);

    if (c.distance_m == 2.0 && c.lateral_m == 0 && c.heading_rad == M_PI) {
      // Timing, not an assertion: the tracker's whole budget is 10 ms per pair.
      constexpr int kCalls = 200;
      const auto t0 = std::chrono::steady_clock::now();
      double sink = 0;
      for (int i = 0; i < kCalls; ++i) sink += range.measure(frame, box).depth_m;
      const auto t1 = std::chrono::steady_clock::now();
      std::printf("[ range    ] measure() on a %.0fx%.0f px box: %.0f us per call (%g)\n",
                  box.width, box.height,
                  std::chrono::duration<double, std::micro>(t1 - t0).count() / kCalls,
                  sink / kCalls);
    }
  }
  std::printf("[ range    ] worst error %.0f %% of its bound\n", 100 * worst);
}

}  // namespace
}  // namespace followsim
