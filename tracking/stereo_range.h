#pragma once
// Range of an image region from the stereo pair, without a full-frame disparity map (STEVI's
// region-level stereo): the region's pixels in the left image are matched along the epipolar
// line in the right image, and the region's disparity gives its depth.
//
// Method: a grid of small patches over the central part of the box (a person's torso; the box
// sides and legs often hold background) is matched by ZNCC along the same row of the right image
// over the disparities of [min_depth_m, max_depth_m], refined to sub-pixel by a parabola, and
// kept only when textured, distinct (best vs second-best cost) and left-right consistent. The
// region's disparity is the median of the nearest well-supported cluster of patch disparities,
// so background patches that slipped into the core do not pull it.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "tracking/camera_model.h"
#include "tracking/types.h"

namespace followsim {

struct StereoRangeParams {
  double min_depth_m = 0.5;  // search only disparities for depths in [min, max]
  double max_depth_m = 12.0;

  // The part of the box that is matched, as fractions of its width (left to right) and height
  // (top to bottom): the torso of a standing person.
  double core_left = 0.25, core_right = 0.75;
  double core_top = 0.15, core_bottom = 0.65;
  // Boxes smaller than this (after clipping to the image) are not ranged, pixels.
  int min_box_width_px = 8;
  int min_box_height_px = 16;

  // Matching window side, pixels at working resolution (odd, 3..15).
  int patch_px = 9;
  int max_patches = 48;  // the grid is thinned to at most this many windows
  // Cores wider than this are matched at a reduced resolution (integer factor), pixels.
  int max_core_width_px = 64;
  double min_patch_stddev = 2.0;  // grey levels: flatter windows are skipped as textureless
  double min_zncc = 0.8;          // a window's best match must correlate at least this well
  // Best cost (1 - ZNCC) over the second-best one (the lowest other local minimum along the
  // row): a window whose ratio is larger is ambiguous (repeated or weak texture) and dropped.
  double max_uniqueness_ratio = 0.7;
  bool left_right_check = true;  // the right window must match back to the same disparity
  double left_right_tolerance_px = 1.0;  // full resolution; at least one working pixel

  // Windows agree when their disparities differ by at most max(cluster_tolerance_px,
  // cluster_tolerance_fraction * disparity).
  double cluster_tolerance_px = 0.75;
  double cluster_tolerance_fraction = 0.04;
  // A cluster must hold at least this many windows, and this share of the best-supported
  // cluster's windows, to be chosen as the nearest one.
  int min_cluster_patches = 3;
  double min_cluster_share = 0.5;
};

struct RegionRange {
  bool valid = false;            // a trustworthy match was found
  double depth_m = 0;            // along the optical axis, left camera
  double disparity_px = 0;       // left x minus right x
  // 0..1: how distinct the match is: the mean over agreeing windows of (1 - uniqueness ratio) *
  // ZNCC, scaled down while fewer than 2 * min_cluster_patches windows agree.
  double confidence = 0;
  Eigen::Vector3d p_C{0, 0, 0};  // the region's centre at that depth, left camera frame
  int patches_matched = 0;       // windows that passed every check
  int patches_in_cluster = 0;    // of which agree with the chosen disparity
};

class StereoRange {
 public:
  explicit StereoRange(const StereoCalibration& calibration, const StereoRangeParams& params = {});
  // Range of the person (or object) inside box_left. Invalid when the box is empty, outside the
  // image or too small, or the match is ambiguous (textureless, occluded in the right image).
  // p_C is the centre of box_left (as given, not clipped) backprojected at depth_m.
  // Uses internal scratch buffers: one StereoRange must not measure from two threads at once.
  RegionRange measure(const StereoFrame& frame, const cv::Rect2d& box_left) const;

  const StereoCalibration& calibration() const { return calibration_; }
  const StereoRangeParams& params() const { return params_; }

 private:
  struct Match {
    double disparity_px;  // full resolution
    double confidence;    // 0..1
  };

  StereoCalibration calibration_;
  StereoRangeParams params_;
  // Grey bands of both images (working resolution) and per-window results, reused per call.
  mutable std::vector<float> grey_left_, grey_right_;
  mutable std::vector<float> costs_, sums_;
  mutable std::vector<Match> matches_;
  mutable std::vector<int> support_;
};

}  // namespace followsim
