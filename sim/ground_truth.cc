#include "sim/ground_truth.h"

#include <algorithm>
#include <climits>

#include "sim/amodal_box.h"
#include "sim/world.h"

namespace followsim {

namespace {

struct Extent {
  int x0 = INT_MAX, y0 = INT_MAX, x1 = -1, y1 = -1, count = 0;
};

// Bounding box and pixel count of every id in one pass. Most of a mask is background: spans of
// 16 pixels that are all background are skipped by one OR over them (a loop the compiler
// vectorizes) before any pixel is looked at.
std::vector<Extent> extents(const cv::Mat& mask, int people) {
  constexpr int kSpan = 16;
  std::vector<Extent> e(people + 1);
  for (int r = 0; r < mask.rows; ++r) {
    const auto* row = mask.ptr<unsigned short>(r);
    for (int x0 = 0; x0 < mask.cols; x0 += kSpan) {
      const int x1 = std::min(mask.cols, x0 + kSpan);
      unsigned any = 0;
      for (int x = x0; x < x1; ++x) any |= row[x];
      if (any == 0) continue;
      for (int x = x0; x < x1; ++x) {
        const int id = row[x];
        if (id == 0 || id > people) continue;
        Extent& b = e[id];
        b.x0 = std::min(b.x0, x);
        b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, r);
        b.y1 = std::max(b.y1, r);
        ++b.count;
      }
    }
  }
  return e;
}

cv::Rect2d toRect(const Extent& b) {
  return b.count ? cv::Rect2d(b.x0, b.y0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1) : cv::Rect2d();
}

}  // namespace

std::vector<PersonTruth> labelPeople(const World& world, const cv::Mat& mask_left,
                                     const cv::Mat& mask_right, bool amodal_boxes) {
  const int n = world.personCount();
  const auto left = extents(mask_left, n);
  const auto right = mask_right.empty() ? std::vector<Extent>(n + 1) : extents(mask_right, n);
  const Eigen::Isometry3d X_CW = world.cameraPose_W(0).inverse();
  const auto& k = world.calibration().intrinsics;

  std::vector<PersonTruth> labels(n);
  for (int i = 0; i < n; ++i) {
    PersonTruth& t = labels[i];
    t.id = world.personConfig(i).id;
    t.target = world.personConfig(i).target;
    t.p_W_pelvis = world.personPelvis_W(i);
    t.p_C_pelvis = X_CW * t.p_W_pelvis;
    t.heading_rad = world.personHeading(i);
    t.in_left = left[i + 1].count > 0;
    t.box_left = toRect(left[i + 1]);
    t.pixels_left = left[i + 1].count;
    t.in_right = right[i + 1].count > 0;
    t.box_right = toRect(right[i + 1]);
    if (amodal_boxes) {
      t.amodal_left = amodalBox(world, i, 0);
      t.amodal_right = amodalBox(world, i, 1);
    }

    // Seen share of the skeleton: a point counts when its pixel shows this person (its own limbs
    // in front of it still count as seen).
    const auto points = world.personSkeleton_W(i);
    int seen = 0;
    for (const auto& p_W : points) {
      const Eigen::Vector3d p_C = X_CW * p_W;
      if (p_C.z() <= 0.05) continue;
      const Eigen::Vector2d uv = k.project(p_C);
      const int u = static_cast<int>(std::lround(uv.x()));
      const int v = static_cast<int>(std::lround(uv.y()));
      if (u < 0 || v < 0 || u >= mask_left.cols || v >= mask_left.rows) continue;
      if (mask_left.at<unsigned short>(v, u) == i + 1) ++seen;
    }
    t.visible_fraction = points.empty() ? 0.0 : static_cast<double>(seen) / points.size();
  }
  return labels;
}

}  // namespace followsim
