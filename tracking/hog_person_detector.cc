#include "tracking/hog_person_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace followsim {

HogPersonDetector::HogPersonDetector(const HogDetectorParams& params) : params_(params) {
  hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  hog_.nlevels = std::max(1, params_.levels);
}

std::vector<PersonDetection> HogPersonDetector::detect(const cv::Mat& bgr, const cv::Rect& roi_in,
                                                       double expected_height_px) {
  std::vector<PersonDetection> out;
  const cv::Rect roi = roi_in & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (roi.area() <= 0 || expected_height_px <= 0) return out;
  // Level 0 finds people 0.85x the expected height.
  const double f = std::min(params_.max_upscale,
                            params_.person_in_window_px / (0.85 * expected_height_px));
  const cv::Size size(static_cast<int>(roi.width * f), static_cast<int>(roi.height * f));
  if (size.width < hog_.winSize.width || size.height < hog_.winSize.height) return out;
  cv::resize(bgr(roi), resized_, size, 0, 0, f < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  std::vector<cv::Rect> found;
  std::vector<double> weights;
  hog_.detectMultiScale(resized_, found, weights, params_.hit_threshold, cv::Size(8, 8),
                        cv::Size(0, 0), params_.level_scale, params_.group_threshold);
  for (size_t i = 0; i < found.size(); ++i) {
    const cv::Rect& w = found[i];
    // The window holds the person in its central half of width and 3/4 of height.
    const double x = roi.x + (w.x + 0.25 * w.width) / f, y = roi.y + (w.y + 0.125 * w.height) / f;
    out.push_back({cv::Rect2d(x, y, 0.5 * w.width / f, 0.75 * w.height / f),
                   i < weights.size() ? weights[i] : 0.0});
  }
  return out;
}

}  // namespace followsim
