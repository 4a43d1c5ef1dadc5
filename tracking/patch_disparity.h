#pragma once
// Sparse region stereo for the tracker's depth checks: a grid of small patches inside a left-image
// region is matched along the epipolar line of the right image (SAD on grey levels, textured
// patches only, unique minimum, sub-pixel). From the patch disparities come the region's depth
// and the thesis's depth ratio R: the share of the region's textured patches whose disparity
// agrees with the target's (an occluder in front, or background, lowers R).

#include <vector>

#include <opencv2/core.hpp>

#include "tracking/types.h"

namespace followsim {

struct PatchDisparityParams {
  int grid_cols = 7;           // patches across the region
  int grid_rows = 9;           // patches down the region
  int min_patch_px = 7;        // patch side, odd; scaled with the region between these
  int max_patch_px = 13;
  double min_texture = 2.0;    // mean |horizontal grey gradient| a patch needs, grey levels
  double uniqueness = 0.8;     // best SAD must be below this share of the best outside +-1 px
};

struct PatchSample {
  cv::Point2d centre;   // left image, pixels
  double disparity_px;  // left x minus right x, sub-pixel
};

// Disparity agreement of a set of patches with a reference disparity.
struct DepthAgreement {
  double ratio = 0;         // inliers / textured patches (0 when there are none)
  double disparity_px = 0;  // median of the inliers (0 when there are none)
  int inliers = 0;
  int samples = 0;
};

class PatchDisparity {
 public:
  explicit PatchDisparity(const PatchDisparityParams& params = {}) : params_(params) {}
  // Disparities of the textured, unambiguous patches of `region` searched in
  // [min_disparity_px, max_disparity_px]. Empty when the region is empty or outside the image.
  // Reuses internal buffers (not thread-safe).
  std::vector<PatchSample> measure(const StereoFrame& frame, const cv::Rect2d& region,
                                   double min_disparity_px, double max_disparity_px);

 private:
  PatchDisparityParams params_;
  cv::Mat grey_left_, grey_right_;
};

// Patches within tolerance_px of reference_px count as inliers (the depth ratio R).
DepthAgreement agreeWith(const std::vector<PatchSample>& samples, double reference_px,
                         double tolerance_px);
// The disparity most patches agree with (the largest cluster of width 2 * tolerance_px), as
// agreeWith() reports it around that disparity. Zero samples give an empty agreement.
DepthAgreement dominantDisparity(const std::vector<PatchSample>& samples, double tolerance_px);

}  // namespace followsim
