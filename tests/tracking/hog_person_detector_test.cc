#include "tracking/hog_person_detector.h"

#include <gtest/gtest.h>

#include <opencv2/core/utility.hpp>

namespace followsim {
namespace {

TEST(HogPersonDetector, FindsNobodyInAnEmptyRoom) {
  cv::setNumThreads(1);
  HogPersonDetector hog;
  const cv::Mat empty(480, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  EXPECT_TRUE(hog.detect(empty, cv::Rect(0, 0, 640, 480), 200).empty());
}

TEST(HogPersonDetector, SkipsRegionsSmallerThanTheWindowAfterScaling) {
  HogPersonDetector hog;
  const cv::Mat image(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  // A 100 x 200 region for a 400 px person shrinks below the 64 x 128 window.
  EXPECT_TRUE(hog.detect(image, cv::Rect(0, 0, 100, 200), 400).empty());
  EXPECT_TRUE(hog.detect(image, cv::Rect(700, 0, 10, 10), 100).empty());
}

}  // namespace
}  // namespace followsim
