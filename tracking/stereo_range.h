#pragma once
// Range of an image region from the stereo pair, without a full-frame disparity map (STEVI's
// region-level stereo): the region's pixels in the left image are matched along the epipolar
// line in the right image, and the region's disparity gives its depth.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "tracking/camera_model.h"
#include "tracking/types.h"

namespace followsim {

struct StereoRangeParams {
  double min_depth_m = 0.5;   // search only disparities for depths in [min, max]
  double max_depth_m = 12.0;
  // (implementation parameters with documented defaults go here)
};

struct RegionRange {
  bool valid = false;            // a trustworthy match was found
  double depth_m = 0;            // along the optical axis, left camera
  double disparity_px = 0;       // left x minus right x
  double confidence = 0;         // 0..1: how distinct the match is
  Eigen::Vector3d p_C{0, 0, 0};  // the region's centre at that depth, left camera frame
};

class StereoRange {
 public:
  explicit StereoRange(const StereoCalibration& calibration, const StereoRangeParams& params = {});
  // Range of the person (or object) inside box_left. Invalid when the box is empty, outside the
  // image, or the match is ambiguous (textureless, occluded in the right image).
  RegionRange measure(const StereoFrame& frame, const cv::Rect2d& box_left) const;

  const StereoCalibration& calibration() const { return calibration_; }

 private:
  StereoCalibration calibration_;
  StereoRangeParams params_;
};

}  // namespace followsim
