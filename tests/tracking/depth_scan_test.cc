#include "tracking/depth_scan.h"

#include <gtest/gtest.h>

#include <cmath>

namespace followsim {
namespace {

StereoCalibration camera() {
  StereoCalibration c;
  c.intrinsics = CameraIntrinsics::fromFovy(160, 120, 60);
  c.mount.height_m = 1.0;
  return c;
}

TEST(DepthScan, AWallAheadReadsItsDistanceInEveryColumn) {
  const StereoCalibration c = camera();
  cv::Mat depth(120, 160, CV_32F, cv::Scalar(2.0f));  // a wall 2 m ahead, square to the camera
  PlanarScan scan;
  scanFromDepth(depth, c, DepthScanParams{}, 1.5, Odometry{}, scan);
  ASSERT_GE(scan.ranges_m.size(), 120u);
  EXPECT_DOUBLE_EQ(scan.origin_forward_m, c.mount.forward_m);
  EXPECT_DOUBLE_EQ(scan.stamp_s, 1.5);
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    ASSERT_TRUE(scan.hit(i)) << "beam " << i;
    // The nearest point of the wall in the beam's direction: 2 / cos(angle), within a beam's width.
    EXPECT_NEAR(scan.ranges_m[i], 2.0 / std::cos(scan.angle(i)), 0.02) << "beam " << i;
  }
}

TEST(DepthScan, TheFloorIsNoObstacle) {
  StereoCalibration c = camera();
  c.mount.pitch_rad = 0.3;  // looking down at the floor
  const CameraIntrinsics& k = c.intrinsics;
  cv::Mat depth(120, 160, CV_32F, cv::Scalar(0.0f));
  // Depth of the floor plane seen through each pixel below the horizon.
  const double cp = std::cos(c.mount.pitch_rad), sp = std::sin(c.mount.pitch_rad);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const double ry = (v - k.cy) / k.fy;
      const double down = ry * cp + sp;  // drop per metre of z
      if (down > 1e-3) depth.at<float>(v, u) = static_cast<float>(c.mount.height_m / down);
    }
  PlanarScan scan;
  scanFromDepth(depth, c, DepthScanParams{}, 0, Odometry{}, scan);
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) EXPECT_FALSE(scan.hit(i)) << "beam " << i;
  // A box 0.5 m tall standing on it, 3 m ahead in the middle columns, is seen.
  for (int v = 0; v < k.height; ++v)
    for (int u = 70; u < 90; ++u) {
      const double ry = (v - k.cy) / k.fy;
      const double z = 3.0 / (cp - ry * sp);  // the box's face, 3 m ahead of the camera
      const double height = c.mount.height_m - ry * z * cp - z * sp;
      if (height >= 0 && height <= 0.5) depth.at<float>(v, u) = static_cast<float>(z);
    }
  scanFromDepth(depth, c, DepthScanParams{}, 0, Odometry{}, scan);
  int hits = 0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) hits += scan.hit(i);
  EXPECT_GE(hits, 15);
}

TEST(DepthScan, RejectsADepthImageOfAnotherSize) {
  cv::Mat depth(10, 10, CV_32F, cv::Scalar(1.0f));
  PlanarScan scan;
  EXPECT_THROW(scanFromDepth(depth, camera(), DepthScanParams{}, 0, Odometry{}, scan), std::invalid_argument);
}

}  // namespace
}  // namespace followsim
