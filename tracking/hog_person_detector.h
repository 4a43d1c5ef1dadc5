#pragma once
// Person candidates from OpenCV's HOG people detector (Dalal-Triggs, 64x128 window), run on a
// region of interest resized so that the expected person is about the detector's trained size:
// a few pyramid levels around that size instead of a full-frame, full-resolution pyramid.

#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

namespace followsim {

struct HogDetectorParams {
  double person_in_window_px = 96;  // person height inside the 128 px window the SVM learned
  int levels = 4;                   // pyramid levels, from 0.85x to about 1.3x the expected height
  double level_scale = 1.12;
  double hit_threshold = 0.0;       // SVM margin a window needs
  double max_upscale = 1.6;         // never enlarge the image more than this
  int group_threshold = 1;          // cv::groupRectangles threshold (0: no grouping)
};

struct PersonDetection {
  cv::Rect2d box;  // the person (not the detector window), left image px
  double score = 0;
};

class HogPersonDetector {
 public:
  explicit HogPersonDetector(const HogDetectorParams& params = {});
  // People about expected_height_px tall (> 0) inside roi (clipped to the image). Returns nothing
  // when the resized region is smaller than the detector window. Reuses internal buffers.
  std::vector<PersonDetection> detect(const cv::Mat& bgr, const cv::Rect& roi,
                                      double expected_height_px);

 private:
  HogDetectorParams params_;
  cv::HOGDescriptor hog_;
  cv::Mat resized_;
};

}  // namespace followsim
