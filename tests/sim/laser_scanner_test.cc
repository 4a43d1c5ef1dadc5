#include "sim/laser_scanner.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <ctime>
#include <numbers>

#include "sim/world.h"
#include "tests/instrumented_build.h"

namespace followsim {
namespace {

ScanConfig laser(double noise_sigma_m = 0) {
  ScanConfig c;
  c.source = ScanSource::kLaser;
  c.noise_sigma_m = noise_sigma_m;
  return c;
}

// The hallway with the robot at (0, 0) facing east and people standing about it.
SceneConfig hallwayWithPeople(int count) {
  SceneConfig c;
  c.world = "hallway";
  for (int i = 0; i < count; ++i) {
    PersonConfig p;
    p.id = "p" + std::to_string(i);
    p.target = i == 0;
    p.start = {1.5 + 1.1 * i, i % 2 == 0 ? 0.5 : -0.6};
    c.people.push_back(p);
  }
  return c;
}

TEST(LaserScanner, GivesMjRaysDistancesBeamByBeam) {
  installMujocoHandlers();
  World world(hallwayWithPeople(5));
  world.advanceTo(0.5);
  LaserScanner scanner(world, laser());
  PlanarScan scan;
  scanner.scan(0, world.odometry(), scan);
  ASSERT_EQ(scan.ranges_m.size(), 360u);
  const Pose2 pose = world.robotPose();
  const mjtNum origin[3] = {pose.x_m + 0.2 * std::cos(pose.yaw_rad), pose.y_m + 0.2 * std::sin(pose.yaw_rad), 0.27};
  // Groups 0 (static) and 2 (people), not 1 (the robot).
  const mjtByte groups[mjNGROUP] = {1, 0, 1, 0, 0, 0};
  int hits = 0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double a = pose.yaw_rad + scan.angle(i);
    const mjtNum dir[3] = {std::cos(a), std::sin(a), 0};
    int geom = -1;
    const double x = mj_ray(world.model(), world.data(), origin, dir, groups, 1, -1, &geom);
    if (x < 0 || x > scan.range_max_m) {
      EXPECT_FALSE(scan.hit(i)) << "beam " << i;
    } else {
      ASSERT_TRUE(scan.hit(i)) << "beam " << i << ": mj_ray hits geom " << geom << " at " << x;
      EXPECT_NEAR(scan.ranges_m[i], x, 1e-9) << "beam " << i;
      ++hits;
    }
  }
  EXPECT_GT(hits, 300);  // the hallway's walls are within 10 m of most beams
}

TEST(LaserScanner, NeverSeesTheRobotItselfAndSeesPeoplesLegs) {
  installMujocoHandlers();
  SceneConfig c;
  c.world = "hall";  // open: nothing within 3 m of the start but the person
  PersonConfig p;
  p.id = "target";
  p.target = true;
  p.start = {2.2, 0};
  c.people.push_back(p);
  World world(c);
  world.advanceTo(0.1);
  LaserScanner scanner(world, laser());
  PlanarScan scan;
  scanner.scan(0, world.odometry(), scan);
  double ahead = PlanarScan::kNoReturn;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (!scan.hit(i)) continue;
    // The beams start inside the chassis (0.2 m ahead, 0.27 m up): none may stop on the robot.
    EXPECT_GT(scan.ranges_m[i], 1.0) << "beam " << i << " at " << scan.angle(i);
    if (std::abs(scan.angle(i)) < 0.1) ahead = std::min(ahead, scan.ranges_m[i]);
  }
  // The person's shins, 2.0 m from the laser, less the leg's radius.
  EXPECT_GT(ahead, 1.8);
  EXPECT_LT(ahead, 2.0);
}

TEST(LaserScanner, NoiseIsSeededAndHasItsSigma) {
  installMujocoHandlers();
  World world(hallwayWithPeople(1));
  world.advanceTo(0.1);
  LaserScanner clean(world, laser(0)), noisy(world, laser(0.02)), again(world, laser(0.02));
  PlanarScan a, b, c, d;
  clean.scan(3, world.odometry(), a);
  noisy.scan(3, world.odometry(), b);
  again.scan(3, world.odometry(), c);
  again.scan(4, world.odometry(), d);
  EXPECT_EQ(b.ranges_m, c.ranges_m) << "the same seed and tick give the same scan";
  EXPECT_NE(b.ranges_m, d.ranges_m) << "another tick draws other noise";
  double sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.ranges_m.size(); ++i)
    if (a.hit(i) && b.hit(i)) {
      sum2 += (b.ranges_m[i] - a.ranges_m[i]) * (b.ranges_m[i] - a.ranges_m[i]);
      ++n;
    }
  ASSERT_GT(n, 200);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.004);
}

TEST(LaserScanner, SectorBeamsSpanTheFieldOfView) {
  installMujocoHandlers();
  World world(hallwayWithPeople(1));
  ScanConfig c = laser();
  c.beams = 181;
  c.fov_rad = std::numbers::pi;
  LaserScanner scanner(world, c);
  PlanarScan scan;
  scanner.scan(0, world.odometry(), scan);
  ASSERT_EQ(scan.ranges_m.size(), 181u);
  EXPECT_NEAR(scan.angle(0), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(scan.angle(180), std::numbers::pi / 2, 1e-12);
}

// Issue 14 item 7: social force and scan together within 1 ms a tick for 40 people
// (ReactivePeopleCost measures the social force: 0.18 ms a tick).
TEST(LaserScannerCost, ThreeHundredSixtyBeamsAmongFortyPeopleTakeUnderAMillisecond) {
  installMujocoHandlers();
  SceneConfig c;
  c.world = "hall";
  for (int i = 0; i < 40; ++i) {
    PersonConfig p;
    p.id = "p" + std::to_string(i);
    p.target = i == 0;
    p.start = {1.5 + (i % 8) * 1.4, -5.0 + (i / 8) * 2.3 + (i % 2) * 0.4};
    c.people.push_back(p);
  }
  World world(c);
  world.advanceTo(0.1);
  LaserScanner scanner(world, laser(0.01));
  PlanarScan scan;
  constexpr int kScans = 200;
  const std::clock_t start = std::clock();
  for (int k = 0; k < kScans; ++k) scanner.scan(k, world.odometry(), scan);
  const double ms = 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / kScans;
  RecordProperty("scan_ms", std::to_string(ms));
  std::printf("360-beam scan among 40 people: %.3f ms of CPU\n", ms);
  if (test::kInstrumentedBuild) GTEST_SKIP() << test::kNoBudgetWhenInstrumented;
  EXPECT_LT(ms, 0.8);
}

}  // namespace
}  // namespace followsim
