#include "tracking/depth_scan.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace followsim {

void scanFromDepth(const cv::Mat& depth_m, const StereoCalibration& calibration, const DepthScanParams& params,
                   double stamp_s, const Odometry& odom, PlanarScan& out) {
  const CameraIntrinsics& k = calibration.intrinsics;
  if (depth_m.type() != CV_32FC1 || depth_m.cols != k.width || depth_m.rows != k.height)
    throw std::invalid_argument("scanFromDepth: the depth image must be CV_32FC1 of the calibration's size");
  const CameraMount& mount = calibration.mount;
  const double cp = std::cos(mount.pitch_rad), sp = std::sin(mount.pitch_rad);
  // Beams evenly spaced in angle, one column's angular width apart at the centre (where columns are
  // widest in angle), so that every beam has a column: fewer beams than columns.
  const double half_fov = std::atan2(k.width / 2.0, k.fx);
  const int beams = std::max(1, static_cast<int>(std::floor(2 * half_fov * k.fx)) + 1);
  out.stamp_s = stamp_s;
  out.odom = odom;
  out.origin_forward_m = mount.forward_m;
  out.origin_left_m = mount.left_m;
  out.height_m = (params.band_min_m + params.band_max_m) / 2;
  out.range_min_m = params.range_min_m;
  out.range_max_m = params.range_max_m;
  out.angle_min_rad = -half_fov;
  out.angle_step_rad = beams > 1 ? 2 * half_fov / (beams - 1) : 0;
  out.ranges_m.assign(beams, PlanarScan::kNoReturn);
  for (int v = 0; v < k.height; ++v) {
    const float* row = depth_m.ptr<float>(v);
    const double ry = (v - k.cy) / k.fy;
    for (int u = 0; u < k.width; ++u) {
      const double z = row[u];
      if (!(z > 0) || !std::isfinite(z)) continue;
      const double x_C = (u - k.cx) / k.fx * z, y_C = ry * z;
      // Camera axes in the robot frame: x_C is robot -y; y_C is (-sin p, 0, -cos p), z_C (cos p, 0, -sin p).
      const double height = mount.height_m - y_C * cp - z * sp;
      if (height < params.band_min_m || height > params.band_max_m) continue;
      const double ahead = -y_C * sp + z * cp, left = -x_C;
      const double r = std::hypot(ahead, left);
      if (r < params.range_min_m || r > params.range_max_m) continue;
      const int i = static_cast<int>(std::lround((std::atan2(left, ahead) - out.angle_min_rad) / out.angle_step_rad));
      if (i < 0 || i >= beams) continue;
      if (r < out.ranges_m[i]) out.ranges_m[i] = r;
    }
  }
}

StereoDepthScanner::StereoDepthScanner(const StereoCalibration& calibration, const DepthScanParams& params)
    : half_(calibration), params_(params) {
  CameraIntrinsics& k = half_.intrinsics;
  k.width = calibration.intrinsics.width / 2;
  k.height = calibration.intrinsics.height / 2;
  // Pixel centres: full-resolution pixel 2i + 0.5 is half-resolution pixel i.
  k.fx /= 2;
  k.fy /= 2;
  k.cx = (k.cx - 0.5) / 2;
  k.cy = (k.cy - 0.5) / 2;
}

void StereoDepthScanner::scan(const StereoFrame& frame, const Odometry& odom, PlanarScan& out) {
  constexpr int kDisparities = 64, kBlock = 9;
  cv::cvtColor(frame.left, grey_left_, cv::COLOR_BGR2GRAY);
  cv::cvtColor(frame.right, grey_right_, cv::COLOR_BGR2GRAY);
  const cv::Size size(half_.intrinsics.width, half_.intrinsics.height);
  cv::resize(grey_left_, small_left_, size, 0, 0, cv::INTER_AREA);
  cv::resize(grey_right_, small_right_, size, 0, 0, cv::INTER_AREA);
  cv::Ptr<cv::StereoBM> matcher = cv::StereoBM::create(kDisparities, kBlock);
  matcher->setUniquenessRatio(15);
  matcher->setTextureThreshold(10);
  matcher->setSpeckleWindowSize(50);
  matcher->setSpeckleRange(2);
  matcher->compute(small_left_, small_right_, disparity_);  // CV_16S, 16 x disparity
  depth_.create(size, CV_32F);
  const double fb = half_.intrinsics.fx * half_.baseline_m * 16;
  for (int v = 0; v < size.height; ++v) {
    const short* d = disparity_.ptr<short>(v);
    float* z = depth_.ptr<float>(v);
    for (int u = 0; u < size.width; ++u) z[u] = d[u] > 0 ? static_cast<float>(fb / d[u]) : 0.0f;
  }
  scanFromDepth(depth_, half_, params_, frame.stamp_s, odom, out);
}

}  // namespace followsim
