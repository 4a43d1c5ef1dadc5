// The path follower in the closed loop (oracle tracker: ground truth, so this is about the
// controller): through the hallway's doorway into room N1, where the plain follower ends in the
// door frame; round the L corner past people coming the other way; through a crowd (issue 14).

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "scenarios/loop/run_metrics.h"
#include "scenarios/loop/runner.h"
#include "scenarios/spec/spec.h"

namespace followsim {
namespace {

RunResult runScene(const std::string& file) {
  RunOptions options;
  options.tracker = "oracle";
  Runner runner(loadScenario(scenariosDir() + "/" + file), options);
  return runner.run();
}

// The longest the robot stood (commanded no forward motion) while the target was more than
// 2.5 m away along the ground, s: a freeze, not waiting at the follow distance.
double longestStandstill(const std::vector<TickRecord>& ticks) {
  double longest = 0, since = -1;
  for (const auto& t : ticks) {
    const bool standing = t.command.v_mps < 0.05 && t.target_distance_m > 2.5;
    if (standing && since < 0) since = t.t_s;
    if (!standing) since = -1;
    if (since >= 0) longest = std::max(longest, t.t_s - since);
  }
  return longest;
}

double yieldShare(const std::vector<TickRecord>& ticks) {
  const auto n = std::count_if(ticks.begin(), ticks.end(), [](const TickRecord& t) { return t.follower_mode == "yielding"; });
  return static_cast<double>(n) / static_cast<double>(ticks.size());
}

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

TEST(CornerOncoming, PassesThePeopleComingTheOtherWayWithoutFreezing) {
  const RunResult result = runScene("hallway_corner_oncoming.yaml");
  ASSERT_FALSE(result.ticks.empty());
  const Metrics m = computeMetrics(result.ticks, result.spec);
  EXPECT_EQ(m.safety.robot_caused_collisions, 0);
  EXPECT_LE(m.following.rms_error_m, 0.5);
  EXPECT_LT(longestStandstill(result.ticks), 1.5) << "robot and oncoming people froze";
  // Each oncoming person was passed (the scene's waypoints put them on either side: keeping right
  // is PathFollower.PassesSomeoneOncomingOnTheRight's), a body's width clear of the footprint.
  std::map<std::string, double> nearest;
  for (const auto& t : result.ticks)
    for (const auto& p : t.people) {
      if (p.target) continue;
      const double d = (p.p_W_pelvis.head<2>() - t.robot_W.head<2>()).norm();
      auto [it, fresh] = nearest.try_emplace(p.id, d);
      if (!fresh) it->second = std::min(it->second, d);
    }
  ASSERT_EQ(nearest.size(), 3u);
  for (const auto& [id, d] : nearest) {
    EXPECT_GT(d, 0.6) << id;
    EXPECT_LT(d, 2.0) << id << " was never met: the scene no longer tests passing people";
  }
  const auto& last = result.ticks.back().robot_W;
  EXPECT_GT(last.y(), 4.0) << "the robot went round the corner into corridor B";
}

TEST(CrowdPath, FollowsThroughTwentyWalkersGivingWayRarely) {
  const RunResult result = runScene("hall_crowd_path.yaml");
  ASSERT_FALSE(result.ticks.empty());
  const Metrics m = computeMetrics(result.ticks, result.spec);
  EXPECT_EQ(m.safety.robot_caused_collisions, 0);
  EXPECT_LE(m.following.rms_error_m, 0.5);
  EXPECT_GE(m.safety.min_bystander_distance_m, 0.6);
  EXPECT_LT(yieldShare(result.ticks), 0.15) << "it gave way to walkers who were no reason to";
  EXPECT_LT(longestStandstill(result.ticks), 1.5);
}

}  // namespace
}  // namespace followsim
