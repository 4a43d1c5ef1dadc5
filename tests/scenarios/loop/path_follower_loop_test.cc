// The path follower in the closed loop (oracle tracker: ground truth, so this is about the
// controller): through the hallway's doorway into room N1, where the plain follower ends in the
// door frame (issue 14).

#include <gtest/gtest.h>

#include "scenarios/loop/run_metrics.h"
#include "scenarios/loop/runner.h"
#include "scenarios/spec/spec.h"

namespace followsim {
namespace {

Metrics runDoorway(bool path_follower) {
  ScenarioSpec spec = loadScenario(scenariosDir() + "/hallway_doorway_follow.yaml");
  if (!path_follower) {
    spec.controller_type = "follower";
    spec.scene.robot.scan = ScanConfig{};  // the plain follower reads no scan
  }
  RunOptions options;
  options.tracker = "oracle";
  Runner runner(spec, options);
  const RunResult result = runner.run();
  return computeMetrics(result.ticks, result.spec);
}

TEST(DoorwayFollow, ThePathFollowerGoesThroughTheDoorWhereThePlainFollowerHitsTheFrame) {
  const Metrics ours = runDoorway(true);
  EXPECT_EQ(ours.safety.collisions, 0);
  EXPECT_EQ(ours.safety.robot_caused_collisions, 0);
  EXPECT_LE(ours.following.rms_error_m, 0.5);
  const Metrics plain = runDoorway(false);
  EXPECT_GE(plain.safety.robot_caused_collisions, 1) << "the scene no longer tests getting round the door frame";
}

}  // namespace
}  // namespace followsim
