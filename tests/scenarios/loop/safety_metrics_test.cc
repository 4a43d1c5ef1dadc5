// The safety metrics (who caused a collision, time in bystanders' intimate and personal space, the
// nearest bystander) and the path-length ratio, on synthetic tick sequences with hand-computed
// answers; definitions in scenarios/results/metrics.h.

#include "scenarios/loop/run_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace followsim {
namespace {

constexpr double kRate = 10;  // Hz: ticks 0.1 s apart

ScenarioSpec spec() {
  ScenarioSpec s;
  s.duration_s = 100;
  s.settle_s = 0;
  s.scene.camera.rate_hz = kRate;
  s.controller.follow_distance_m = 1.5;
  return s;
}

PersonTruth person(const std::string& id, double x, double y, bool target = false) {
  PersonTruth p;
  p.id = id;
  p.target = target;
  p.p_W_pelvis = {x, y, 1.0};
  return p;
}

// n ticks 0.1 s apart: the robot at the origin facing +x, the target standing 5 m ahead (people[0]),
// one bystander "walker" (people[1]) standing at (3, 0); no contacts.
std::vector<TickRecord> scene(int n) {
  std::vector<TickRecord> ticks(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    TickRecord& t = ticks[static_cast<std::size_t>(i)];
    t.index = i;
    t.t_s = i / kRate;
    t.people = {person("target", 5, 0, true), person("walker", 3, 0)};
    t.target = 0;
  }
  return ticks;
}

// Marks ticks [first, last] as touching people[who].
void touch(std::vector<TickRecord>& ticks, int first, int last, int who) {
  for (int i = first; i <= last; ++i) {
    TickRecord& t = ticks[static_cast<std::size_t>(i)];
    t.contacts = 1;
    t.contact_people = {who};
  }
}

TEST(SafetyMetrics, PersonWalkingIntoAStandingRobotIsPersonCaused) {
  auto ticks = scene(30);
  // The walker comes at the robot along -x at 1 m/s: x = 3 - 0.1 i; it touches at x = 0.4 (tick 26).
  for (std::size_t i = 0; i < ticks.size(); ++i)
    ticks[i].people[1].p_W_pelvis.x() = 3.0 - 0.1 * static_cast<double>(i);
  touch(ticks, 26, 28, 1);
  const SafetyMetrics s = computeMetrics(ticks, spec()).safety;
  EXPECT_EQ(s.collisions, 1);
  EXPECT_EQ(s.person_caused_collisions, 1);
  EXPECT_EQ(s.robot_caused_collisions, 0);
  ASSERT_EQ(s.collision_events.size(), 1u);
  const Collision& c = s.collision_events[0];
  EXPECT_FALSE(c.robot_caused);
  EXPECT_NEAR(c.start_s, 2.6, 1e-12);
  EXPECT_EQ(c.ticks, 3);
  EXPECT_NEAR(c.duration_s, 0.3, 1e-9);
  EXPECT_EQ(c.people, std::vector<std::string>{"walker"});
  EXPECT_FALSE(c.static_geometry);
  // Over the tick 2.5 -> 2.6 s the walker went from 0.5 m to 0.4 m, the robot nowhere.
  EXPECT_NEAR(c.robot_approach_mps, 0.0, 1e-9);
  EXPECT_NEAR(c.person_approach_mps, 1.0, 1e-9);
}

TEST(SafetyMetrics, RobotDrivingIntoAStandingPersonIsRobotCaused) {
  auto ticks = scene(40);
  // The robot drives along +x at 0.5 m/s (x = 0.05 i) into the walker standing at (2, 0); the gap
  // falls below 0.5 m at tick 31 (robot at 1.55 m).
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    ticks[i].robot_W.x() = 0.05 * static_cast<double>(i);
    ticks[i].people[1].p_W_pelvis.x() = 2.0;
  }
  touch(ticks, 31, 33, 1);
  const SafetyMetrics s = computeMetrics(ticks, spec()).safety;
  EXPECT_EQ(s.collisions, 1);
  EXPECT_EQ(s.robot_caused_collisions, 1);
  EXPECT_EQ(s.person_caused_collisions, 0);
  ASSERT_EQ(s.collision_events.size(), 1u);
  EXPECT_TRUE(s.collision_events[0].robot_caused);
  EXPECT_NEAR(s.collision_events[0].start_s, 3.1, 1e-12);
  EXPECT_NEAR(s.collision_events[0].robot_approach_mps, 0.5, 1e-9);
  EXPECT_NEAR(s.collision_events[0].person_approach_mps, 0.0, 1e-9);
}

TEST(SafetyMetrics, TheFasterApproachAlongTheLineBetweenCentresCausedIt) {
  // The robot drives along +x at 0.3 m/s (0.3 m at t = 1 s); the walker moves at (vx, vy) m/s and
  // is at `contact` at t = 1 s, the tick (10) at which they touch.
  auto run = [](Eigen::Vector2d contact, double vx, double vy) {
    auto ticks = scene(12);
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      const double t = ticks[i].t_s;
      ticks[i].robot_W.x() = 0.3 * t;
      ticks[i].people[1].p_W_pelvis.head<2>() = contact + (t - 1.0) * Eigen::Vector2d(vx, vy);
    }
    touch(ticks, 10, 11, 1);
    return computeMetrics(ticks, spec()).safety;
  };
  const Eigen::Vector2d ahead(0.75, 0);  // 0.45 m ahead of the robot at t = 1 s
  // Both close in head on, the walker faster (0.8 m/s): the walker's doing.
  const SafetyMetrics faster_walker = run(ahead, -0.8, 0);
  EXPECT_EQ(faster_walker.person_caused_collisions, 1);
  EXPECT_EQ(faster_walker.robot_caused_collisions, 0);
  EXPECT_NEAR(faster_walker.collision_events[0].person_approach_mps, 0.8, 1e-9);
  EXPECT_NEAR(faster_walker.collision_events[0].robot_approach_mps, 0.3, 1e-9);
  // Both close in, the walker slower (0.2 m/s): the robot's.
  EXPECT_EQ(run(ahead, -0.2, 0).robot_caused_collisions, 1);
  // A tie is the robot's: both close 0.25 m over the tick (numbers exact in binary, so the two
  // speeds are the same double).
  auto tie = scene(12);
  tie[9].robot_W.x() = 0.25;
  tie[10].robot_W.x() = 0.5;
  tie[9].people[1].p_W_pelvis.x() = 1.25;
  tie[10].people[1].p_W_pelvis.x() = 1.0;
  touch(tie, 10, 10, 1);
  const SafetyMetrics tied = computeMetrics(tie, spec()).safety;
  EXPECT_EQ(tied.collision_events[0].robot_approach_mps, tied.collision_events[0].person_approach_mps);
  EXPECT_EQ(tied.robot_caused_collisions, 1);
  // The walker crosses the robot's way at 1.5 m/s, far faster than the robot drives, from
  // (0.75, -0.075) at t = 0.9 s to (0.75, 0.075). From the robot at (0.27, 0) then, u = (0.48,
  // -0.075) / 0.4858 = (0.9880, -0.1544): the robot's approach is 0.03 * 0.9880 / 0.1 = 0.2964 m/s,
  // the walker's only 0.15 * 0.1544 / 0.1 = 0.2316 m/s, so the robot drove into it.
  const SafetyMetrics crossing = run({0.75, 0.075}, 0, 1.5);
  EXPECT_EQ(crossing.robot_caused_collisions, 1);
  EXPECT_EQ(crossing.person_caused_collisions, 0);
  EXPECT_NEAR(crossing.collision_events[0].robot_approach_mps, 0.2964, 1e-3);
  EXPECT_NEAR(crossing.collision_events[0].person_approach_mps, 0.2316, 1e-3);
}

TEST(SafetyMetrics, StaticGeometryAndUnnamedContactsAreRobotCaused) {
  auto ticks = scene(30);
  for (std::size_t i = 0; i < ticks.size(); ++i)
    ticks[i].people[1].p_W_pelvis.x() = 3.0 - 0.1 * static_cast<double>(i);
  // The walker comes in (as in the person-caused case) while the robot touches a wall: a wall
  // never moves, so the robot moved into something.
  touch(ticks, 26, 27, 1);
  ticks[26].contact_static = true;
  // An episode with contacts but nobody and nothing named.
  ticks[29].contacts = 1;
  const SafetyMetrics s = computeMetrics(ticks, spec()).safety;
  EXPECT_EQ(s.collisions, 2);
  EXPECT_EQ(s.robot_caused_collisions, 2);
  EXPECT_EQ(s.person_caused_collisions, 0);
  ASSERT_EQ(s.collision_events.size(), 2u);
  EXPECT_TRUE(s.collision_events[0].static_geometry);
  EXPECT_EQ(s.collision_events[0].people, std::vector<std::string>{"walker"});
  EXPECT_TRUE(std::isnan(s.collision_events[0].robot_approach_mps));
  EXPECT_TRUE(s.collision_events[1].people.empty());
}

TEST(SafetyMetrics, AnEpisodeIsJudgedOnceAtItsFirstTickAndTheCausesSumToTheCollisions) {
  auto ticks = scene(40);
  // Episode 1 (ticks 5-12): the robot, at 1 m/s until it stops at 0.5 m (tick 5), drives into the
  // walker standing at (1, 0); from tick 8 a second person walking in touches it too, within the
  // same episode. Episode 2 (ticks 30-31): the walker, back from 2 m at 1 m/s, walks into the
  // stopped robot.
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const double t = ticks[i].t_s;
    ticks[i].robot_W.x() = std::min(0.5, 1.0 * t);  // stops at 0.5 m
    ticks[i].people[1].p_W_pelvis.x() = i < 20 ? 1.0 : 1.0 + 0.1 * static_cast<double>(30 - i);
    ticks[i].people.push_back(person("second", 0.5, 0.5 - 0.1 * static_cast<double>(i)));
  }
  touch(ticks, 5, 12, 1);
  for (int i = 8; i <= 12; ++i) ticks[static_cast<std::size_t>(i)].contact_people = {1, 2};
  touch(ticks, 30, 31, 1);
  const SafetyMetrics s = computeMetrics(ticks, spec()).safety;
  EXPECT_EQ(s.collisions, 2);
  EXPECT_EQ(s.contact_ticks, 10);
  EXPECT_EQ(s.robot_caused_collisions, 1);
  EXPECT_EQ(s.person_caused_collisions, 1);
  EXPECT_EQ(s.robot_caused_collisions + s.person_caused_collisions, s.collisions);
  ASSERT_EQ(s.collision_events.size(), 2u);
  EXPECT_TRUE(s.collision_events[0].robot_caused);
  EXPECT_EQ(s.collision_events[0].people, std::vector<std::string>{"walker"}) << "whom at its first tick";
  EXPECT_EQ(s.collision_events[0].ticks, 8);
  EXPECT_FALSE(s.collision_events[1].robot_caused);
  EXPECT_NEAR(s.collision_events[1].start_s, 3.0, 1e-12);
}

TEST(SafetyMetrics, TimeInIntimateAndPersonalSpaceSumsTickDurations) {
  auto ticks = scene(5);
  // Uneven ticks: durations 0.1, 0.1, 0.2, 0.1 and the last repeating the one before, 0.1.
  const double t[] = {0, 0.1, 0.2, 0.4, 0.5};
  // The nearest bystander at 2.0, 1.0, 0.4, 0.3 and 1.3 m: a second bystander is farther at
  // every tick but the first, where it is the nearest at 2.0 m. The target stands 0.2 m away
  // throughout and is nobody's bystander.
  const double walker[] = {3.0, 1.0, 0.4, 0.3, 1.3};
  const double other[] = {2.0, 1.1, 0.5, 2.0, 1.4};
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    ticks[i].t_s = t[i];
    ticks[i].robot_W = {1.0, 2.0, 0.3};
    ticks[i].people[0].p_W_pelvis.head<2>() = Eigen::Vector2d(1.2, 2.0);
    ticks[i].people[1].p_W_pelvis.head<2>() = Eigen::Vector2d(1.0, 2.0 + walker[i]);
    ticks[i].people.push_back(person("other", 1.0 - other[i], 2.0));
    ticks[i].nearest_person_m = 0.2;
  }
  const SafetyMetrics s = computeMetrics(ticks, spec()).safety;
  // Intimate (< 0.45 m): ticks 2 (0.2 s) and 3 (0.1 s). Personal (< 1.2 m): ticks 1, 2 and 3.
  EXPECT_NEAR(s.intimate_space_s, 0.2 + 0.1, 1e-9);
  EXPECT_NEAR(s.personal_space_s, 0.1 + 0.2 + 0.1, 1e-9);
  EXPECT_NEAR(s.min_bystander_distance_m, 0.3, 1e-12);
  EXPECT_NEAR(s.min_person_distance_m, 0.2, 1e-12) << "the target still counts as a person";
}

TEST(SafetyMetrics, WithoutBystandersNoTimeInTheirSpaceAndNoNearestOne) {
  auto ticks = scene(10);
  for (auto& t : ticks) t.people.resize(1);  // the target alone, 0.3 m away
  for (auto& t : ticks) t.people[0].p_W_pelvis.x() = 0.3;
  const Metrics m = computeMetrics(ticks, spec());
  EXPECT_DOUBLE_EQ(m.safety.intimate_space_s, 0);
  EXPECT_DOUBLE_EQ(m.safety.personal_space_s, 0);
  EXPECT_TRUE(std::isnan(m.safety.min_bystander_distance_m));
  Expectations e;
  e.safety.intimate_space_s_max = 0;
  e.safety.min_bystander_distance_min = 0.5;
  const auto r = evaluate(m, e);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].passed) << describe(r[0]);
  EXPECT_FALSE(r[1].passed);
  EXPECT_NE(r[1].note.find("no bystanders"), std::string::npos) << r[1].note;
}

TEST(SafetyMetrics, PathLengthRatioOnAKnownPath) {
  // 12 ticks. The robot: 6 steps of 0.5 m along +x (3 m), then 5 steps of (0.6, 0.8) (5 m): 8 m.
  // The target: 3 steps of 1 m along +x (3 m), then 8 steps of 0.5 m along +y (4 m): 7 m.
  auto ticks = scene(12);
  Eigen::Vector2d robot(0, 0), target(2, 0);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    if (i > 0) {
      robot += i <= 6 ? Eigen::Vector2d(0.5, 0) : Eigen::Vector2d(0.6, 0.8);
      target += i <= 3 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 0.5);
    }
    ticks[i].robot_W.head<2>() = robot;
    ticks[i].robot_W.z() = 0.1 * static_cast<double>(i);  // turning adds no length
    ticks[i].people[0].p_W_pelvis.head<2>() = target;
  }
  const Metrics m = computeMetrics(ticks, spec());
  EXPECT_NEAR(m.following.robot_path_length_m, 8.0, 1e-9);
  EXPECT_NEAR(m.following.target_path_length_m, 7.0, 1e-9);
  EXPECT_NEAR(m.following.path_length_ratio, 8.0 / 7.0, 1e-9);
  Expectations e;
  e.following.path_length_ratio_max = 1.2;  // 1.143: passes
  EXPECT_TRUE(evaluate(m, e).at(0).passed);
  e.following.path_length_ratio_max = 1.1;  // fails
  const auto r = evaluate(m, e);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].key, "following.path_length_ratio_max");
  EXPECT_FALSE(r[0].passed);
  EXPECT_EQ(describe(r[0]), "FAIL following.path_length_ratio_max: 1.143 <= 1.1");
}

TEST(SafetyMetrics, PathLengthRatioIsUndefinedForATargetThatHardlyMoved) {
  auto ticks = scene(10);
  // The robot drives 0.9 m; the target steps 0.05 m a tick, 0.45 m in all (under 0.5 m).
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    ticks[i].robot_W.x() = 0.1 * static_cast<double>(i);
    ticks[i].people[0].p_W_pelvis.x() = 5.0 + 0.05 * static_cast<double>(i);
  }
  const Metrics m = computeMetrics(ticks, spec());
  EXPECT_NEAR(m.following.robot_path_length_m, 0.9, 1e-9);
  EXPECT_NEAR(m.following.target_path_length_m, 0.45, 1e-9);
  EXPECT_TRUE(std::isnan(m.following.path_length_ratio));
  Expectations e;
  e.following.path_length_ratio_max = 10;
  const auto r = evaluate(m, e);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_NE(r[0].note.find("the target walked 0.45 m"), std::string::npos) << r[0].note;
}

TEST(SafetyMetrics, ExpectationsOnTheNewKeysPassAndFail) {
  auto ticks = scene(40);
  // The robot drives along +x at 0.5 m/s and stops at 1.65 m (tick 33), touching the walker
  // standing at (2.02, 0) from tick 31 (robot-caused, as above). The gap 2.02 - 0.05 i is below
  // 1.2 m from tick 17 (1.17 m) and below 0.45 m from tick 32 (0.42 m): 23 and 8 ticks of 0.1 s.
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    ticks[i].robot_W.x() = std::min(1.65, 0.05 * static_cast<double>(i));
    ticks[i].people[1].p_W_pelvis.x() = 2.02;
  }
  touch(ticks, 31, 33, 1);
  const Metrics m = computeMetrics(ticks, spec());
  EXPECT_NEAR(m.safety.min_bystander_distance_m, 0.37, 1e-9);
  EXPECT_NEAR(m.safety.intimate_space_s, 0.8, 1e-9);
  EXPECT_NEAR(m.safety.personal_space_s, 2.3, 1e-9);
  Expectations e;
  e.safety.robot_caused_collisions_max = 0;   // 1: fails
  e.safety.person_caused_collisions_max = 0;  // 0: passes
  e.safety.intimate_space_s_max = 1.0;        // 0.8: passes
  e.safety.personal_space_s_max = 1.0;        // 2.3: fails
  e.safety.min_bystander_distance_min = 0.5;  // 0.37: fails
  const auto r = evaluate(m, e);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].key, "safety.robot_caused_collisions_max");
  EXPECT_DOUBLE_EQ(r[0].value, 1);
  EXPECT_FALSE(r[0].passed);
  EXPECT_EQ(r[1].key, "safety.person_caused_collisions_max");
  EXPECT_DOUBLE_EQ(r[1].value, 0);
  EXPECT_TRUE(r[1].passed);
  EXPECT_EQ(r[2].key, "safety.intimate_space_s_max");
  EXPECT_TRUE(r[2].passed) << describe(r[2]);
  EXPECT_EQ(r[3].key, "safety.personal_space_s_max");
  EXPECT_FALSE(r[3].passed) << describe(r[3]);
  EXPECT_EQ(r[4].key, "safety.min_bystander_distance_min");
  EXPECT_FALSE(r[4].passed);
  EXPECT_EQ(describe(r[0]), "FAIL safety.robot_caused_collisions_max: 1 <= 0");
  EXPECT_EQ(describe(r[3]), "FAIL safety.personal_space_s_max: 2.3 <= 1");
  EXPECT_EQ(describe(r[4]), "FAIL safety.min_bystander_distance_min: 0.37 >= 0.5");
}

TEST(SafetyMetrics, JsonCarriesTheNewKeys) {
  auto ticks = scene(30);
  for (std::size_t i = 0; i < ticks.size(); ++i)
    ticks[i].people[1].p_W_pelvis.x() = 3.03 - 0.1 * static_cast<double>(i);
  touch(ticks, 26, 28, 1);
  const auto j = toJson(computeMetrics(ticks, spec()));
  EXPECT_EQ(j["safety"]["person_caused_collisions"], 1);
  EXPECT_EQ(j["safety"]["robot_caused_collisions"], 0);
  ASSERT_EQ(j["safety"]["collision_events"].size(), 1u);
  const auto& c = j["safety"]["collision_events"][0];
  EXPECT_EQ(c["cause"], "person");
  EXPECT_EQ(c["people"], nlohmann::json::array({"walker"}));
  EXPECT_EQ(c["start_s"].get<double>(), 2.6);
  EXPECT_EQ(c["person_approach_mps"].get<double>(), 1.0);
  // The walker at 3.03, 2.93, ..., 0.13 m: below 1.2 m from tick 19 (1.13 m), below 0.45 m from
  // tick 26 (0.43 m); 11 and 4 ticks of 0.1 s.
  EXPECT_EQ(j["safety"]["personal_space_s"].get<double>(), 1.1);
  EXPECT_EQ(j["safety"]["intimate_space_s"].get<double>(), 0.4);
  EXPECT_EQ(j["safety"]["min_bystander_distance_m"].get<double>(), 0.13);
  EXPECT_TRUE(j["following"]["path_length_ratio"].is_null()) << "the target stood still";
  EXPECT_EQ(j["following"]["robot_path_length_m"].get<double>(), 0.0);
}

}  // namespace
}  // namespace followsim
