// The labels of whole challenge sequences against each other, as the dataset writes them: in both
// images the amodal box holds the visible box, and where nothing hides or cuts the person the two
// are the same box.
//
// "Hidden or cut", decided without the amodal box (from the mask, the depth and the world):
// - cut: a pixel of the person's mask lies on the image border;
// - hidden: a pixel next to the person's mask (8-neighbourhood), not the person's, shows a surface
//   nearer than the person's far side (the largest depth of any of its geoms' bounding spheres),
//   other than the floor. Anything that hides part of the person is in front of it there, and
//   the hidden part borders the part seen (the body is connected), so every occluder (another
//   person, static geometry) shows next to the mask; a surface beyond the person's far side can
//   hide nothing. The floor cannot hide a person standing on it but shows nearer below the feet.
// A person who is neither is whole in that image.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/loop/dataset_recorder.h"
#include "scenarios/loop/runner.h"
#include "scenarios/spec/spec.h"
#include "sim/world.h"

namespace followsim {
namespace {

namespace fs = std::filesystem;

// The camera rate the sequences run at: a third of the scenarios' 15 Hz keeps the test at about
// a minute; each tick is labelled exactly as at full rate.
constexpr double kCameraRateHz = 5;
// World z below which a surface is the floor (every world's floor is the plane z = 0).
constexpr double kFloorBelowM = 0.01;
// Visible and amodal boxes agree this closely where nothing hides or cuts the person.
constexpr double kAgreementPx = 0.5;

struct Side {
  const char* name;
  int camera;
};
constexpr std::array<Side, 2> kSides{{{"left", 0}, {"right", 1}}};

// Depth along the optical axis of the far side of person `person` in camera `camera`.
double farSide_m(const World& world, int person, int camera) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const Eigen::Isometry3d X_CW = world.cameraPose_W(camera).inverse();
  double far = 0;
  for (int g = 0; g < m->ngeom; ++g)
    if (world.personOfGeom(g) == person)
      far = std::max(far, (X_CW * Eigen::Vector3d(d->geom_xpos + 3 * g)).z() + m->geom_rbound[g]);
  return far;
}

enum class Seen { kWhole, kCut, kHidden };

// `box` is the person's visible box in this image (all its mask's pixels lie in it).
Seen howSeen(const World& world, int person, int camera, const cv::Mat& mask, const cv::Mat& depth,
             const cv::Rect2d& box) {
  const unsigned short id = static_cast<unsigned short>(person + 1);
  const CameraIntrinsics& k = world.calibration().intrinsics;
  const Eigen::Isometry3d X_WC = world.cameraPose_W(camera);
  const double far_m = farSide_m(world, person, camera);
  bool cut = false;
  const cv::Rect roi(box);
  for (int v = roi.y; v < roi.br().y; ++v)
    for (int u = roi.x; u < roi.br().x; ++u) {
      if (mask.at<unsigned short>(v, u) != id) continue;
      cut = cut || u == 0 || v == 0 || u == mask.cols - 1 || v == mask.rows - 1;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int qu = u + du, qv = v + dv;
          if (qu < 0 || qv < 0 || qu >= mask.cols || qv >= mask.rows) continue;
          if (mask.at<unsigned short>(qv, qu) == id) continue;
          const double z = depth.at<float>(qv, qu);
          if (!(z > 0) || z >= far_m) continue;
          const Eigen::Vector3d p_W = X_WC * k.backproject(qu, qv, z);
          if (p_W.z() >= kFloorBelowM) return Seen::kHidden;
        }
    }
  return cut ? Seen::kCut : Seen::kWhole;
}

struct SideStats {
  int visible = 0, whole = 0, cut = 0, hidden = 0;
  double max_difference_px = 0;  // over whole person-frames, any edge
};

// Checks every person of every tick it is shown.
struct LabelChecker : RunObserver {
  std::string scenario;
  std::array<SideStats, 2> stats;

  bool wantsRightMask() const override { return true; }
  bool wantsAmodalBoxes() const override { return true; }
  void onFrame(const TickView& view) override {
    const FrameLabels labels = frameLabels(view, 1);
    for (const Side& side : kSides) {
      const cv::Mat& mask = side.camera == 0 ? view.mask_left : view.mask_right;
      const cv::Mat& depth = side.camera == 0 ? view.depth_left : view.depth_right;
      ASSERT_FALSE(depth.empty());
      SideStats& s = stats[side.camera];
      for (std::size_t i = 0; i < labels.people.size(); ++i) {
        const PersonLabel& p = labels.people[i];
        const auto& box = side.camera == 0 ? p.box_left : p.box_right;
        const auto& amodal = side.camera == 0 ? p.amodal_box_left : p.amodal_box_right;
        if (!box) continue;
        const std::string where = scenario + " tick " + std::to_string(view.record.index) + " " + p.id + " " +
                                  side.name;
        ++s.visible;
        ASSERT_TRUE(amodal) << where << ": visible without an amodal box";
        EXPECT_LE(amodal->x, box->x) << where;
        EXPECT_LE(amodal->y, box->y) << where;
        EXPECT_GE(amodal->br().x, box->br().x) << where;
        EXPECT_GE(amodal->br().y, box->br().y) << where;
        switch (howSeen(view.world, static_cast<int>(i), side.camera, mask, depth, *box)) {
          case Seen::kCut: ++s.cut; continue;
          case Seen::kHidden: ++s.hidden; continue;
          case Seen::kWhole: break;
        }
        ++s.whole;
        const double difference = std::max({std::abs(amodal->x - box->x), std::abs(amodal->y - box->y),
                                            std::abs(amodal->br().x - box->br().x),
                                            std::abs(amodal->br().y - box->br().y)});
        s.max_difference_px = std::max(s.max_difference_px, difference);
        EXPECT_LE(difference, kAgreementPx) << where << ": visible " << *box << ", amodal " << *amodal;
      }
    }
  }
};

TEST(ChallengeLabels, AmodalBoxHoldsTheVisibleBoxAndIsItWhereNothingHidesOrCutsThePerson) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(scenariosDir()) / "challenge"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 9u);

  std::array<SideStats, 2> total;
  for (const auto& file : files) {
    ScenarioSpec spec = loadScenario(file);
    spec.scene.camera.rate_hz = kCameraRateHz;
    RunOptions options;
    options.tracker = "oracle";  // the robot's path does not matter here; the oracle is cheap
    Runner runner(spec, options);
    LabelChecker checker;
    checker.scenario = spec.name;
    runner.addObserver(checker);
    runner.run();
    for (const Side& side : kSides) {
      const SideStats& s = checker.stats[side.camera];
      SideStats& t = total[side.camera];
      t.visible += s.visible;
      t.whole += s.whole;
      t.cut += s.cut;
      t.hidden += s.hidden;
      t.max_difference_px = std::max(t.max_difference_px, s.max_difference_px);
      std::printf("%-40s %-5s visible %4d whole %4d cut %4d hidden %4d max |visible - amodal| %.2f px\n",
                  spec.name.c_str(), side.name, s.visible, s.whole, s.cut, s.hidden, s.max_difference_px);
    }
    if (HasFatalFailure() || HasFailure()) return;
  }
  for (const Side& side : kSides) {
    const SideStats& t = total[side.camera];
    std::printf("%-40s %-5s visible %4d whole %4d cut %4d hidden %4d max |visible - amodal| %.2f px\n", "all",
                side.name, t.visible, t.whole, t.cut, t.hidden, t.max_difference_px);
    // The test means something only if it saw many whole people, and some cut and hidden ones.
    EXPECT_GT(t.whole, 300) << side.name;
    EXPECT_GT(t.cut, 10) << side.name;
    EXPECT_GT(t.hidden, 10) << side.name;
  }
}

}  // namespace
}  // namespace followsim
