// Amodal boxes against the rendered instance masks they must agree with.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/amodal_box.h"
#include "sim/egl_context.h"
#include "sim/ground_truth.h"
#include "sim/instance_masks.h"
#include "sim/stereo_renderer.h"
#include "sim/world.h"
#include <Eigen/Geometry>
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

bool inside(const cv::Rect2d& box, const cv::Size& image) {
  return box.x > 0 && box.y > 0 && box.br().x < image.width && box.br().y < image.height;
}

TEST(AmodalBox, IsTheMaskBoxOfAWholePersonInBothImages) {
  processEglContext();
  int compared = 0;
  for (double d : {2.4, 3.3, 5.0, 8.0, 13.0})
    for (double lateral : {-0.7, 0.0, 0.45})
      for (double heading : {M_PI, 0.5 * M_PI, 0.3}) {
        const SceneConfig config = oneStandingPerson(d, lateral, heading);
        World world(config);
        const Rendered r = render(world, config);
        const PersonTruth& t = r.labels[0];
        const std::string where = "at " + std::to_string(d) + " m, " + std::to_string(lateral) + " m left, heading " +
                                  std::to_string(heading);
        ASSERT_TRUE(t.in_left && t.in_right) << where;
        ASSERT_TRUE(t.amodal_left && t.amodal_right) << where;
        // Nothing in front: where the mask keeps off the border, the boxes are one box.
        for (const auto& [visible, amodal] : {std::pair{t.box_left, *t.amodal_left}, std::pair{t.box_right, *t.amodal_right}}) {
          if (!inside(visible, r.mask_left.size())) continue;
          EXPECT_EQ(amodal, visible) << where;
          ++compared;
        }
      }
  EXPECT_GT(compared, 80);
}

// The case: at 1.5 m the image cuts off the feet; the amodal box reaches below the image
// and its other sides are the visible box's.
TEST(AmodalBox, ReachesPastTheBorderThatCutsThePersonAndHoldsTheRest) {
  processEglContext();
  const SceneConfig config = oneStandingPerson(1.5);
  World world(config);
  const Rendered r = render(world, config);
  const PersonTruth& t = r.labels[0];
  ASSERT_TRUE(t.in_left && t.amodal_left);
  const cv::Rect2d& v = t.box_left;
  const cv::Rect2d& a = *t.amodal_left;
  EXPECT_EQ(v.br().y, r.mask_left.rows);  // cut at the bottom
  EXPECT_GT(a.br().y, r.mask_left.rows + 50);
  EXPECT_EQ(a.x, v.x);
  EXPECT_EQ(a.y, v.y);
  EXPECT_EQ(a.width, v.width);
}

// Extreme image column of the corners of person 0's feet in the left camera: the leftmost
// (`leftmost`) or the rightmost, in project()'s coordinates (pixel centres at whole numbers).
double footExtremeU(const World& world, bool leftmost) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const Eigen::Isometry3d X_CW = world.cameraPose_W(0).inverse();
  double extreme = leftmost ? INFINITY : -INFINITY;
  for (const char* name : {"person0_foot_l", "person0_foot_r"}) {
    const int g = mj_name2id(m, mjOBJ_GEOM, name);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WG(d->geom_xmat + 9 * g);
    const double* s = m->geom_size + 3 * g;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner(c & 1 ? s[0] : -s[0], c & 2 ? s[1] : -s[1], c & 4 ? s[2] : -s[2]);
      const double u = world.calibration().intrinsics.project(X_CW * (Eigen::Vector3d(d->geom_xpos + 3 * g) + R_WG * corner)).x();
      extreme = leftmost ? std::min(extreme, u) : std::max(extreme, u);
    }
  }
  return extreme;
}

// Seen side-on, a standing person's toe is the outermost part, and the toe's vertical edges run
// down a column of pixel centres. Placed a thousandth of a pixel beside a column of centres, the
// edge lies on the column once the rasterizer has put it on its 1/256-pixel grid, and the
// top-left rule decides: the column is filled when the edge is the person's left side, not when
// it is the right. The amodal box follows both.
TEST(AmodalBox, FollowsTheRasterizersSubpixelGridAtAToesVerticalEdge) {
  processEglContext();
  constexpr double kDistanceM = 6.0, kPastColumnPx = 0.001;
  for (const bool toe_left : {true, false}) {
    const double heading = toe_left ? 0.5 * M_PI : -0.5 * M_PI;  // facing the image's left or right
    double lateral = 0;
    for (int step = 0; step < 3; ++step) {
      World world(oneStandingPerson(kDistanceM, lateral, heading));
      const double u = footExtremeU(world, toe_left);
      const double wanted = std::round(u) + kPastColumnPx;
      // Sideways (world y) the toe's column moves by -fx / depth per metre.
      const double depth_m = (world.cameraPose_W(0).inverse() * world.personPelvis_W(0)).z();
      lateral += (u - wanted) * depth_m / world.calibration().intrinsics.fx;
    }
    const SceneConfig config = oneStandingPerson(kDistanceM, lateral, heading);
    World world(config);
    const double u = footExtremeU(world, toe_left);
    const double column = std::round(u);
    ASSERT_NEAR(u - column, kPastColumnPx, 1e-4);
    const Rendered r = render(world, config);
    const PersonTruth& t = r.labels[0];
    ASSERT_TRUE(t.in_left && t.amodal_left);
    if (toe_left)
      EXPECT_EQ(t.box_left.x, column) << "the toe's column is filled";
    else
      EXPECT_EQ(t.box_left.br().x, column) << "the toe's column is left empty";
    EXPECT_EQ(*t.amodal_left, t.box_left) << (toe_left ? "toe left" : "toe right");
    EXPECT_EQ(*t.amodal_right, t.box_right) << (toe_left ? "toe left" : "toe right");
  }
}

// A geom in a group the cameras do not draw is not part of the box: with the head and hair in
// group 3 the mask loses the head, and the amodal box with it.
TEST(AmodalBox, CountsOnlyTheGeomGroupsTheCamerasDraw) {
  processEglContext();
  ASSERT_TRUE(camerasDrawGeomGroup(2));
  ASSERT_FALSE(camerasDrawGeomGroup(3));
  const SceneConfig config = oneStandingPerson(3.0);
  World world(config);
  const Rendered before = render(world, config);
  ASSERT_TRUE(before.labels[0].amodal_left);
  mjModel* m = world.mutableModel();
  int hidden = 0;
  for (const char* name : {"person0_head", "person0_head_1"}) {
    const int g = mj_name2id(m, mjOBJ_GEOM, name);
    ASSERT_GE(g, 0) << name;
    m->geom_group[g] = 3;
    ++hidden;
  }
  const Rendered after = render(world, config);
  const PersonTruth& t = after.labels[0];
  ASSERT_TRUE(t.amodal_left && t.in_left);
  EXPECT_GT(t.box_left.y, before.labels[0].box_left.y + 10);  // the head is gone from the mask
  EXPECT_EQ(*t.amodal_left, t.box_left);
  EXPECT_EQ(*t.amodal_right, t.box_right);
}

// A person so near that the near plane cuts through the body: the box is that of the clipped
// solids, as OpenGL draws them, and holds everything the mask shows.
TEST(AmodalBox, ClipsAtTheNearPlaneAsTheRendererDoes) {
  processEglContext();
  const SceneConfig base = oneStandingPerson(3.0);
  World probe(base);
  const double near_m = cameraNearPlane_m(probe.model());
  const double camera_forward_m = probe.leftCamera_R().x();
  // Torso front (0.064 H in front of the pelvis) just behind the near plane, the arms in front of
  // the torso's front and beside it, partly behind and partly beyond.
  const double torso_front_m = 0.064 * base.people[0].height_m;
  const SceneConfig config = oneStandingPerson(camera_forward_m + near_m + torso_front_m - 0.02, 0.0, M_PI);
  World world(config);
  const Rendered r = render(world, config);
  const PersonTruth& t = r.labels[0];
  ASSERT_TRUE(t.in_left) << "near plane " << near_m << " m";
  ASSERT_TRUE(t.amodal_left);
  const cv::Rect2d& a = *t.amodal_left;
  EXPECT_LE(a.x, t.box_left.x);
  EXPECT_LE(a.y, t.box_left.y);
  EXPECT_GE(a.br().x, t.box_left.br().x);
  EXPECT_GE(a.br().y, t.box_left.br().y);
  EXPECT_TRUE(std::isfinite(a.area()));
}

TEST(AmodalBox, NoneForAPersonBehindTheCamera) {
  processEglContext();
  const SceneConfig config = oneStandingPerson(-2.0);
  World world(config);
  EXPECT_FALSE(amodalBox(world, 0, 0));
  EXPECT_FALSE(amodalBox(world, 0, 1));
}

}  // namespace
}  // namespace followsim
