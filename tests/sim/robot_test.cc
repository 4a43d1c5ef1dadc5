#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/world.h"

namespace followsim {
namespace {

SceneConfig emptyHall() {
  SceneConfig c;
  c.world = "hall";
  return c;
}

double groundSpeed(const World& world) {
  const double* v = world.data()->qvel;  // free joint: linear velocity first, world frame
  return std::hypot(v[0], v[1]);
}

TEST(Robot, CameraPitchTiltsBothOpticalAxesDownAboutTheirCentres) {
  SceneConfig level = emptyHall();
  level.robot.start = {1.0, 2.0, 0.7};
  SceneConfig pitched = level;
  pitched.camera.pitch_rad = 0.25;
  const World a(level), b(pitched);
  for (int which : {0, 1}) {
    const Eigen::Isometry3d X_WA = a.cameraPose_W(which), X_WB = b.cameraPose_W(which);
    // Same optical centre; the optical axis (camera z) dips by the pitch, in the robot's heading.
    EXPECT_NEAR((X_WA.translation() - X_WB.translation()).norm(), 0, 1e-9) << which;
    const Eigen::Vector3d z_A = X_WA.linear().col(2), z_B = X_WB.linear().col(2);
    EXPECT_NEAR(z_A.z(), 0, 1e-9);
    EXPECT_NEAR(z_B.z(), -std::sin(0.25), 1e-9);
    EXPECT_NEAR(std::atan2(z_B.y(), z_B.x()), 0.7, 1e-9);
    // The baseline direction (camera x) is unchanged, so the pair stays rectified.
    EXPECT_NEAR((X_WA.linear().col(0) - X_WB.linear().col(0)).norm(), 0, 1e-9) << which;
  }
}

TEST(Robot, CalibrationCarriesTheCameraMountAsConfigured) {
  const World standard(emptyHall());
  const CameraMount& m = standard.calibration().mount;
  // The repository robot's mount, exactly (the tracker's arithmetic depends on these bits).
  EXPECT_EQ(m.height_m, 1.0);
  EXPECT_EQ(m.forward_m, 0.11);
  EXPECT_EQ(m.left_m, 0.06);
  EXPECT_EQ(m.pitch_rad, 0.0);
  SceneConfig low = emptyHall();
  low.camera.mount_height_m = 0.7;
  low.camera.baseline_m = 0.2;
  low.camera.pitch_rad = 0.2;
  const World w(low);
  EXPECT_EQ(w.calibration().mount.height_m, 0.7);
  EXPECT_EQ(w.calibration().mount.left_m, 0.1);
  EXPECT_EQ(w.calibration().mount.pitch_rad, 0.2);
  // And that is where the rendered camera is: the left optical centre above the floor.
  EXPECT_NEAR(w.cameraPose_W(0).translation().z(), 0.7, 1e-9);
}

TEST(Robot, ReachesCommandedSpeedWithinFivePercent) {
  for (double speed : {0.5, 1.0, 1.2}) {
    World world(emptyHall());
    world.setCommand(speed, 0);
    world.advanceTo(3.0);
    EXPECT_NEAR(groundSpeed(world), speed, 0.05 * speed) << "commanded " << speed << " m/s";
    EXPECT_NEAR(world.odometry().v_mps, speed, 0.05 * speed);
  }
}

TEST(Robot, DrivesStraightAndOdometryAgreesWithGroundTruth) {
  SceneConfig c = emptyHall();
  c.robot.start = {1.0, -2.0, 0.5};
  World world(c);
  world.setCommand(0.8, 0);
  world.advanceTo(5.0);
  const Pose2 p = world.robotPose();
  const Odometry& o = world.odometry();
  // Straight along the start heading.
  EXPECT_NEAR(p.yaw_rad, 0.5, 0.02);
  const double along = std::cos(0.5) * (p.x_m - 1.0) + std::sin(0.5) * (p.y_m + 2.0);
  const double across = -std::sin(0.5) * (p.x_m - 1.0) + std::cos(0.5) * (p.y_m + 2.0);
  EXPECT_GT(along, 3.5);
  EXPECT_NEAR(across, 0, 0.03);
  // Odometry is relative to the start pose.
  EXPECT_NEAR(o.x_m, along, 0.03 * along);
  EXPECT_NEAR(o.y_m, across, 0.05);
}

TEST(Robot, TurnsInPlaceCounterClockwiseForPositiveYawRate) {
  World world(emptyHall());
  world.setCommand(0, 1.0);
  world.advanceTo(1.0);
  EXPECT_GT(world.robotPose().yaw_rad, 0.5);
  EXPECT_LT(std::hypot(world.robotPose().x_m, world.robotPose().y_m), 0.05);
  EXPECT_NEAR(world.odometry().omega_radps, 1.0, 0.1);
}

TEST(World, MissingWorldFileIsNamedInTheError) {
  SceneConfig c = emptyHall();
  c.world = "no_such_world";
  try {
    World world(c);
    FAIL() << "a missing world loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_world.xml"), std::string::npos) << e.what();
  }
}

TEST(World, PeopleTouchTheRobotAndContactsAreCounted) {
  SceneConfig c = emptyHall();
  PersonConfig p;
  p.id = "walker";
  p.start = {3.0, 0.0};
  p.path.push_back(WalkTo{{-2.0, 0.0}, 1.0});  // straight through the robot
  c.people.push_back(p);
  World world(c);
  int contacts = 0;
  for (double t = 0.1; t <= 5.0; t += 0.1) contacts = std::max(contacts, world.advanceTo(t));
  EXPECT_GT(contacts, 0);
}

TEST(World, ContactsSayWhichPersonTheRobotTouched) {
  SceneConfig c = emptyHall();
  PersonConfig far;
  far.id = "far";
  far.start = {0.0, 4.0};
  c.people.push_back(far);
  PersonConfig walker;
  walker.id = "walker";
  walker.start = {3.0, 0.0};
  walker.path.push_back(WalkTo{{-2.0, 0.0}, 1.0});  // straight through the robot
  c.people.push_back(walker);
  World world(c);
  int touching_ticks = 0;
  for (double t = 0.1; t <= 5.0; t += 0.1) {
    const int contacts = world.advanceTo(t);
    const World::RobotContacts& touched = world.lastContacts();
    EXPECT_FALSE(touched.obstacle) << "t = " << t;
    if (contacts == 0) {
      EXPECT_TRUE(touched.people.empty()) << "t = " << t;
      continue;
    }
    ++touching_ticks;
    EXPECT_EQ(touched.people, std::vector<int>{1}) << "t = " << t;
  }
  EXPECT_GT(touching_ticks, 0);
}

TEST(World, ContactsSayWhenTheRobotTouchedStaticGeometry) {
  SceneConfig c = emptyHall();
  c.robot.start = {4.0, 6.0, 0.0};  // facing pillar_nw (radius 0.3 m at (5, 6)), 0.4 m short of it
  World world(c);
  world.setCommand(0.5, 0);
  bool touched_pillar = false;
  for (double t = 0.1; t <= 3.0; t += 0.1) {
    const int contacts = world.advanceTo(t);
    EXPECT_EQ(world.lastContacts().obstacle, contacts > 0) << "t = " << t;
    EXPECT_TRUE(world.lastContacts().people.empty());
    touched_pillar = touched_pillar || contacts > 0;
  }
  EXPECT_TRUE(touched_pillar);
}

}  // namespace
}  // namespace followsim
