#pragma once
// Obstacles from the stereo camera, as a planar scan (tracking/planar_scan.h), for robots without a
// laser: depth-image-to-laserscan. Every pixel with a depth is placed in the robot frame through the
// camera's mount (StereoCalibration::mount: height, forward and lateral offset, pitch); those
// between band_min_m and band_max_m above the floor (people, walls, furniture; not the floor) count,
// and each beam, evenly spaced across the horizontal field of view one central column's width apart
// (about one per column), reads the nearest of them in its direction. The scan's origin is the camera's place on the robot.
//
// The depth comes from the pair itself (StereoDepthScanner): OpenCV's block matcher at half
// resolution (64 disparities: nearer than fx/2 * baseline / 64, some 0.4 m for the repository's
// camera, is not seen), with its own uniqueness and texture checks; pixels without a match have no
// depth. What a camera cannot see (outside its field of view, below it close up: the floor within
// mount_height / tan(fovy / 2 + pitch) of it) is no return, as it would be on a real robot.

#include <opencv2/core.hpp>

#include "tracking/camera_model.h"
#include "tracking/planar_scan.h"
#include "tracking/types.h"

namespace followsim {

struct DepthScanParams {
  double band_min_m = 0.1;  // heights above the floor that count
  double band_max_m = 1.8;
  double range_min_m = 0.05;
  double range_max_m = 10;
};

// The scan of a depth image (CV_32F metres along the optical axis, 0 or not finite: none) taken by
// a camera with `calibration` (intrinsics of the image's size) at `odom`, stamped stamp_s. Throws
// std::invalid_argument when the image is not CV_32FC1 of the calibration's size.
void scanFromDepth(const cv::Mat& depth_m, const StereoCalibration& calibration, const DepthScanParams& params,
                   double stamp_s, const Odometry& odom, PlanarScan& out);

// The stereo pair's own depth (block matching), then scanFromDepth().
class StereoDepthScanner {
 public:
  StereoDepthScanner(const StereoCalibration& calibration, const DepthScanParams& params);
  void scan(const StereoFrame& frame, const Odometry& odom, PlanarScan& out);
  // The last depth image (half resolution, CV_32F metres, 0 = none).
  const cv::Mat& depth() const { return depth_; }

 private:
  StereoCalibration half_;  // the calibration at half resolution
  DepthScanParams params_;
  cv::Mat grey_left_, grey_right_, small_left_, small_right_, disparity_, depth_;
};

}  // namespace followsim
