#include "tracking/ground_kalman.h"

#include <gtest/gtest.h>

#include <cmath>

namespace followsim {
namespace {

const Eigen::Matrix2d kR = 0.05 * 0.05 * Eigen::Matrix2d::Identity();

TEST(GroundKalman, PredictsThroughTwentyFrameGap) {
  GroundKalman kf;
  const double dt = 1.0 / 15, vx = 0.9, vy = -0.3;
  auto truth = [&](int k) { return Eigen::Vector2d(2 + vx * k * dt, 1 + vy * k * dt); };
  kf.init(truth(0), kR);
  for (int k = 1; k <= 45; ++k) {
    kf.predict(dt);
    kf.update(truth(k), kR);
  }
  for (int k = 46; k <= 65; ++k) kf.predict(dt);
  EXPECT_LT((kf.position() - truth(65)).norm(), 0.1);
  EXPECT_NEAR(kf.velocity().x(), vx, 0.05);
  EXPECT_NEAR(kf.velocity().y(), vy, 0.05);
}

TEST(GroundKalman, OdometryCompensationKeepsStillTargetPut) {
  // The robot drives forward and turns; a person stands still at (4, 1) in the odometry frame.
  const Eigen::Vector2d target_O(4, 1);
  CameraMount mount;
  GroundKalman kf;
  Odometry odom;
  for (int k = 0; k < 60; ++k) {
    odom.x_m = 0.03 * k;
    odom.y_m = 0.004 * k * k * 0.1;
    odom.yaw_rad = 0.01 * k;
    const Eigen::Vector3d p_C = odomToCamera(target_O, 0.1, odom, mount);
    ASSERT_GT(p_C.z(), 0);
    const Eigen::Vector2d z_O = cameraToOdom(p_C, odom, mount);
    if (k == 0) kf.init(z_O, kR);
    else {
      kf.predict(1.0 / 15);
      kf.update(z_O, cameraCovarianceToOdom(0.02, 0.05, odom));
    }
  }
  EXPECT_LT((kf.position() - target_O).norm(), 0.01);
  EXPECT_LT(kf.velocity().norm(), 0.02);
}

TEST(GroundKalman, CameraAndOdometryFramesRoundTrip) {
  Odometry odom;
  odom.x_m = 1.5, odom.y_m = -2, odom.yaw_rad = 0.7;
  const Eigen::Vector3d p_C(0.4, 0.05, 2.5);
  const Eigen::Vector3d back = odomToCamera(cameraToOdom(p_C, odom), 0.05, odom);
  EXPECT_LT((back - p_C).norm(), 1e-9);
  // Straight ahead of an unmoved robot: robot x = camera z + forward offset.
  const Eigen::Vector2d ahead = cameraToOdom({0, 0, 2}, Odometry{});
  EXPECT_NEAR(ahead.x(), 2.11, 1e-9);
  EXPECT_NEAR(ahead.y(), 0.06, 1e-9);
}

TEST(GroundKalman, MahalanobisGateSeparatesNearAndFarMeasurements) {
  GroundKalman kf;
  kf.init({3, 0}, kR);
  for (int k = 0; k < 10; ++k) {
    kf.predict(1.0 / 15);
    kf.update({3, 0}, kR);
  }
  kf.predict(1.0 / 15);
  EXPECT_LT(kf.mahalanobis2({3.05, 0.0}, kR), 13.8);
  EXPECT_GT(kf.mahalanobis2({2.0, 0.0}, kR), 13.8);  // a person a metre nearer
}

}  // namespace
}  // namespace followsim
