#include "tracking/stereo_range.h"

namespace followsim {

StereoRange::StereoRange(const StereoCalibration& calibration, const StereoRangeParams& params)
    : calibration_(calibration), params_(params) {}

// Placeholder until the region matcher lands: reports no range.
RegionRange StereoRange::measure(const StereoFrame&, const cv::Rect2d&) const { return {}; }

}  // namespace followsim
