#include "tracking/patch_disparity.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace followsim {

std::vector<PatchSample> PatchDisparity::measure(const StereoFrame& frame, const cv::Rect2d& region,
                                                 double min_disparity_px, double max_disparity_px) {
  std::vector<PatchSample> out;
  const cv::Rect image(0, 0, frame.left.cols, frame.left.rows);
  const cv::Rect box = cv::Rect(region) & image;
  if (box.width < 4 || box.height < 4) return out;
  const int d_min = std::max(0, static_cast<int>(std::floor(min_disparity_px)));
  const int d_max = std::max(d_min + 2, static_cast<int>(std::ceil(max_disparity_px)));
  int patch = std::clamp(std::min(box.width, box.height) / params_.grid_cols | 1,
                         params_.min_patch_px, params_.max_patch_px);
  patch |= 1;
  const int half = patch / 2;

  // Grey copies of just the band the patches and their matches read.
  const int y0 = std::max(0, box.y - half), y1 = std::min(image.height, box.br().y + half);
  const int x0 = std::max(0, box.x - half - d_max), x1 = std::min(image.width, box.br().x + half);
  if (y1 - y0 < patch || x1 - x0 < patch) return out;
  const cv::Rect band(x0, y0, x1 - x0, y1 - y0);
  cv::cvtColor(frame.left(band), grey_left_, cv::COLOR_BGR2GRAY);
  cv::cvtColor(frame.right(band), grey_right_, cv::COLOR_BGR2GRAY);

  std::vector<int> sad(static_cast<size_t>(d_max + 1));
  out.reserve(static_cast<size_t>(params_.grid_cols * params_.grid_rows));
  for (int gy = 0; gy < params_.grid_rows; ++gy) {
    for (int gx = 0; gx < params_.grid_cols; ++gx) {
      const int cx = box.x + static_cast<int>((gx + 0.5) * box.width / params_.grid_cols);
      const int cy = box.y + static_cast<int>((gy + 0.5) * box.height / params_.grid_rows);
      const int lx = cx - half - x0, ly = cy - half - y0;
      if (lx < 0 || ly < 0 || lx + patch > band.width || ly + patch > band.height) continue;
      // Texture: flat patches match anywhere.
      int texture = 0;
      for (int r = 0; r < patch; ++r) {
        const uchar* p = grey_left_.ptr<uchar>(ly + r) + lx;
        for (int c = 0; c + 1 < patch; ++c) texture += std::abs(p[c + 1] - p[c]);
      }
      if (texture < params_.min_texture * patch * (patch - 1)) continue;
      int best = std::numeric_limits<int>::max(), best_d = -1;
      for (int d = d_min; d <= d_max; ++d) {
        sad[d] = std::numeric_limits<int>::max();
        const int rx = lx - d;
        if (rx < 0) break;
        int s = 0;
        for (int r = 0; r < patch; ++r) {
          const uchar* a = grey_left_.ptr<uchar>(ly + r) + lx;
          const uchar* b = grey_right_.ptr<uchar>(ly + r) + rx;
          for (int c = 0; c < patch; ++c) s += std::abs(a[c] - b[c]);
        }
        sad[d] = s;
        if (s < best) best = s, best_d = d;
      }
      if (best_d < 0) continue;
      int second = std::numeric_limits<int>::max();
      for (int d = d_min; d <= d_max; ++d)
        if (std::abs(d - best_d) > 1) second = std::min(second, sad[d]);
      if (second != std::numeric_limits<int>::max() && best > params_.uniqueness * second) continue;
      double sub = best_d;
      if (best_d > d_min && best_d < d_max && sad[best_d - 1] != std::numeric_limits<int>::max() &&
          sad[best_d + 1] != std::numeric_limits<int>::max()) {
        const double a = sad[best_d - 1], b = sad[best_d], c = sad[best_d + 1];
        const double den = a - 2 * b + c;
        if (den > 0) sub += 0.5 * (a - c) / den;
      }
      out.push_back({cv::Point2d(cx, cy), sub});
    }
  }
  return out;
}

DepthAgreement agreeWith(const std::vector<PatchSample>& samples, double reference_px,
                         double tolerance_px) {
  DepthAgreement a;
  a.samples = static_cast<int>(samples.size());
  if (samples.empty()) return a;
  std::vector<double> in;
  in.reserve(samples.size());
  for (const auto& s : samples)
    if (std::abs(s.disparity_px - reference_px) <= tolerance_px) in.push_back(s.disparity_px);
  a.inliers = static_cast<int>(in.size());
  a.ratio = static_cast<double>(in.size()) / static_cast<double>(samples.size());
  if (!in.empty()) {
    std::nth_element(in.begin(), in.begin() + in.size() / 2, in.end());
    a.disparity_px = in[in.size() / 2];
  }
  return a;
}

DepthAgreement dominantDisparity(const std::vector<PatchSample>& samples, double tolerance_px) {
  DepthAgreement best;
  best.samples = static_cast<int>(samples.size());
  for (const auto& s : samples) {
    const DepthAgreement a = agreeWith(samples, s.disparity_px, tolerance_px);
    if (a.inliers > best.inliers) best = agreeWith(samples, a.disparity_px, tolerance_px);
  }
  return best;
}

}  // namespace followsim
