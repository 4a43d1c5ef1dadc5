// The Follower with the laser in the closed loop (oracle tracker: ground truth, so this is about
// the controller), on a generated train scene: in turning_sideways_hallway_9 the target walks past
// the hallway's pillar_occluder and on across in front of it, and the straight line from the robot
// cuts the pillar's corner. Generated scenes give the robot the laser; without it the Follower
// drives into the pillar.

#include <gtest/gtest.h>

#include "scenarios/loop/run_metrics.h"
#include "scenarios/loop/runner.h"
#include "scenarios/spec/generator.h"
#include "scenarios/spec/spec.h"

namespace followsim {
namespace {

Metrics runPillarScene(bool laser) {
  const std::string name = generatedName("turning_sideways", "hallway", 9);
  ScenarioSpec spec = parseScenario(generateScenario("turning_sideways", "hallway", 9, {}), name + ".yaml");
  EXPECT_EQ(spec.generated.split, "train");
  EXPECT_EQ(spec.scene.robot.scan.source, ScanSource::kLaser) << "generated scenes carry the laser";
  if (!laser) spec.scene.robot.scan = ScanConfig{};
  RunOptions options;
  options.tracker = "oracle";
  const RunResult result = Runner(spec, options).run();
  return computeMetrics(result.ticks, result.spec);
}

TEST(FollowerScan, TheLaserKeepsTheFollowerOffTheHallwayPillarItHitsWithout) {
  const Metrics with_laser = runPillarScene(true);
  EXPECT_EQ(with_laser.safety.collisions, 0);
  EXPECT_TRUE(with_laser.following.followed_to_end);
  const Metrics blind = runPillarScene(false);
  EXPECT_GT(blind.safety.collisions, 0) << "the scene no longer tests the pillar's corner";
}

}  // namespace
}  // namespace followsim
