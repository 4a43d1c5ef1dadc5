// The closed loop itself: latency, events, what observers are given.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "scenarios/loop/run_metrics.h"
#include "scenarios/loop/runner.h"
#include "scenarios/spec/spec.h"

namespace followsim {
namespace {

const char* kScenario = R"(name: runner_test
duration: 3
world: hall
camera: {width: 320, height: 240, rate_hz: 10, latency_ms: 200}
tracker: {type: oracle}
people:
  - id: target
    target: true
    start: [3, 0]
    path:
      - {to: [3, 2], speed: 1.0}
events:
  - {at: 1.5, lights: {intensity: 0.2}}
)";

struct Recorder : RunObserver {
  std::vector<TickRecord> ticks;
  std::vector<double> brightness;
  bool saw_depth = false;
  void onTick(const TickView& v) override {
    ticks.push_back(v.record);
    brightness.push_back(cv::mean(v.frame.left)[1]);
    saw_depth = saw_depth || !v.depth_left.empty();
  }
};

TEST(Runner, LatencyDelaysFramesToTheTrackerByWholeTicks) {
  const ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  Runner runner(spec, {});
  Recorder rec;
  runner.addObserver(rec);
  const RunResult result = runner.run();
  ASSERT_EQ(result.ticks.size(), 31u);  // 0 .. 3 s at 10 Hz
  // 200 ms at 10 Hz: the first two ticks have no frame for the tracker yet.
  EXPECT_FALSE(result.ticks[0].tracker_ran);
  EXPECT_FALSE(result.ticks[1].tracker_ran);
  ASSERT_TRUE(result.ticks[2].tracker_ran);
  // The oracle without noise reports the box of the frame it was given: two ticks old.
  for (size_t k = 5; k < result.ticks.size(); ++k) {
    const cv::Rect2d then = result.ticks[k - 2].people[0].box_left;
    const cv::Rect2d got = result.ticks[k].estimate.box;
    EXPECT_NEAR(got.x, then.x, 1e-9) << "tick " << k;
    EXPECT_NEAR(got.y, then.y, 1e-9) << "tick " << k;
  }
  // The person walks sideways, so the current box differs from the delayed one.
  EXPECT_GT(std::abs(result.ticks[20].estimate.box.x - result.ticks[20].people[0].box_left.x), 2.0);
}

TEST(Runner, EstimateOnTheGroundIsWhereTheTargetWasWhenItsFrameWasTaken) {
  // The noiseless oracle's p_CT is the target's pelvis in the camera of the frame it was given (two
  // ticks old), so placed with that frame's camera pose it lands on the pelvis of two ticks ago.
  const ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  Runner runner(spec, {});
  const RunResult result = runner.run();
  ASSERT_EQ(result.ticks.size(), 31u);
  EXPECT_FALSE(result.ticks[0].estimate_xy_W.has_value());
  for (size_t k = 2; k < result.ticks.size(); ++k) {
    ASSERT_TRUE(result.ticks[k].estimate_xy_W.has_value()) << "tick " << k;
    const Eigen::Vector2d then = result.ticks[k - 2].people[0].p_W_pelvis.head<2>();
    EXPECT_LT((*result.ticks[k].estimate_xy_W - then).norm(), 1e-6) << "tick " << k;
  }
  // The target walks at 1 m/s: the current pelvis is 0.2 m on.
  EXPECT_GT((*result.ticks[20].estimate_xy_W - result.ticks[20].people[0].p_W_pelvis.head<2>()).norm(), 0.15);
}

TEST(Runner, LightEventDimsTheImagesFromItsTime) {
  ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  Runner runner(spec, {});
  Recorder rec;
  runner.addObserver(rec);
  runner.run();
  ASSERT_EQ(rec.brightness.size(), 31u);
  EXPECT_LT(rec.brightness[20], 0.6 * rec.brightness[10]);
  EXPECT_NEAR(rec.brightness[10], rec.brightness[5], 0.1 * rec.brightness[5]);
  EXPECT_TRUE(rec.saw_depth) << "the instance masks come from the depth: every observer sees it";
}

// onFrame comes first in every tick, with the scene's truth but before the tracker and the
// controller have filled in the record; onTick last, with all of it.
TEST(Runner, OnFrameComesBeforeTheEstimateAndOnTickAfterIt) {
  struct Order : RunObserver {
    std::vector<std::string> calls;
    void onFrame(const TickView& v) override {
      calls.push_back(v.record.tracker_ran ? "frame after tracker" : "frame");
      EXPECT_FALSE(v.record.people.empty());
    }
    void onTick(const TickView& v) override { calls.push_back(v.record.tracker_ran ? "tick tracked" : "tick"); }
  };
  const ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  Runner runner(spec, {});
  Order order;
  runner.addObserver(order);
  runner.run();
  ASSERT_EQ(order.calls.size(), 62u);
  for (size_t k = 0; k < 31; ++k) {
    EXPECT_EQ(order.calls[2 * k], "frame") << k;
    EXPECT_EQ(order.calls[2 * k + 1], k < 2 ? "tick" : "tick tracked") << k;  // 200 ms latency
  }
}

// The amodal boxes (costly with a crowd) are made only when some observer asks for them; the
// rest of the labels always.
TEST(Runner, AmodalBoxesAreMadeOnlyWhenAnObserverWantsThem) {
  struct WantsAmodal : Recorder {
    bool wantsAmodalBoxes() const override { return true; }
  };
  const ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  for (const bool wanted : {false, true}) {
    Recorder plain;
    WantsAmodal amodal;
    Runner runner(spec, {});
    runner.addObserver(wanted ? amodal : plain);
    runner.run();
    const Recorder& seen = wanted ? amodal : plain;
    ASSERT_EQ(seen.ticks.size(), 31u);
    for (const TickRecord& r : seen.ticks) {
      const PersonTruth& target = r.people.at(r.target);
      ASSERT_TRUE(target.in_left) << "tick " << r.index;
      EXPECT_EQ(target.amodal_left.has_value(), wanted) << "tick " << r.index;
      EXPECT_EQ(target.amodal_right.has_value(), wanted) << "tick " << r.index;
    }
  }
}

// Past its start the tracker runs on its own thread, beside the masks and labels of the same
// tick: it must give what it gives in line, tick by tick (a tracker that read buffers being
// written, or whose result came a tick late, would not).
TEST(Runner, TrackerOnItsOwnThreadGivesTheEstimatesOfOneInLine) {
  ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  spec.tracker.type = "stereo";
  spec.scene.camera.latency_ms = 0;  // the frame the tracker reads is the one being labelled
  std::vector<std::vector<TickRecord>> runs;
  for (bool own_thread : {false, true}) {
    RunOptions options;
    options.tracker_thread = own_thread;
    Runner runner(spec, options);
    Recorder rec;
    runner.addObserver(rec);
    runner.run();
    runs.push_back(rec.ticks);
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  int seen = 0;
  for (std::size_t k = 0; k < runs[0].size(); ++k) {
    const TargetEstimate& a = runs[0][k].estimate;
    const TargetEstimate& b = runs[1][k].estimate;
    seen += runs[0][k].tracker_ran && a.seen;
    EXPECT_EQ(runs[0][k].tracker_ran, runs[1][k].tracker_ran) << "tick " << k;
    EXPECT_EQ(a.seen, b.seen) << "tick " << k;
    EXPECT_EQ(a.box, b.box) << "tick " << k;
    EXPECT_EQ(a.p_CT, b.p_CT) << "tick " << k;
    EXPECT_EQ(runs[0][k].command.v_mps, runs[1][k].command.v_mps) << "tick " << k;
    EXPECT_EQ(runs[0][k].command.omega_radps, runs[1][k].command.omega_radps) << "tick " << k;
  }
  EXPECT_GT(seen, 20) << "the stereo tracker should see the target on most of the 31 ticks";
}

TEST(Runner, StopAtEndsTheRunEarly) {
  const ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  RunOptions options;
  options.stop_at_s = 1.0;
  Runner runner(spec, options);
  EXPECT_EQ(runner.run().ticks.size(), 11u);
}

// A tick at a time (the Python Env): without overrides the ticks of run(); an override stands in
// for the tracker's estimate or the follower's command of its tick only.
TEST(Runner, SteppedTickByTickIsRunAndOverridesStandInForOneTick) {
  const ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  RunOptions options;
  options.stop_at_s = 1.0;
  options.tracker_thread = false;
  const RunResult whole = Runner(spec, options).run();

  Runner runner(spec, options);
  runner.start();
  TargetEstimate given;
  given.seen = true;
  given.box = cv::Rect2d(10, 20, 30, 60);
  given.has_position = true;
  given.p_CT = Eigen::Vector3d(0, 0, 2);
  int k = 0;
  for (; runner.sense(); ++k) {
    EXPECT_EQ(runner.view().record.index, k);
    EXPECT_FALSE(runner.view().record.people.empty());
    TickOverride override;
    if (k == 4) override.command = VelocityCommand{0.25, -0.5};
    if (k == 6) override.estimate = given;
    runner.act(override);
  }
  const RunResult stepped = runner.finish();
  ASSERT_EQ(k, 11);
  ASSERT_EQ(stepped.ticks.size(), whole.ticks.size());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(stepped.ticks[i].estimate.box, whole.ticks[i].estimate.box) << "tick " << i;
    EXPECT_EQ(stepped.ticks[i].command.v_mps, whole.ticks[i].command.v_mps) << "tick " << i;
    EXPECT_EQ(stepped.ticks[i].follower_mode, whole.ticks[i].follower_mode) << "tick " << i;
    EXPECT_EQ(stepped.ticks[i].robot_W, whole.ticks[i].robot_W) << "tick " << i;
  }
  EXPECT_EQ(stepped.ticks[4].command.v_mps, 0.25);
  EXPECT_EQ(stepped.ticks[4].command.omega_radps, -0.5);
  EXPECT_EQ(stepped.ticks[4].follower_mode, kExternalCommandMode);
  EXPECT_NE(stepped.ticks[4].command.v_mps, whole.ticks[4].command.v_mps);
  EXPECT_NE(stepped.ticks[5].follower_mode, kExternalCommandMode);
  EXPECT_NE(stepped.ticks[5].robot_W, whole.ticks[5].robot_W) << "the command moved the robot";
  EXPECT_TRUE(stepped.ticks[6].tracker_ran);
  EXPECT_EQ(stepped.ticks[6].estimate.box, given.box);
  ASSERT_TRUE(stepped.ticks[6].estimate_xy_W.has_value());
  // 2 m along the optical axis of a level camera: 2 m ahead of it, on the ground.
  const Eigen::Vector3d robot = stepped.ticks[6].robot_W;
  const Eigen::Vector2d ahead(std::cos(robot.z()), std::sin(robot.z()));
  EXPECT_NEAR((*stepped.ticks[6].estimate_xy_W - robot.head<2>()).dot(ahead), 2.0 + 0.11, 0.05);
  EXPECT_NE(stepped.ticks[7].estimate.box, given.box) << "the oracle is back the tick after";

  // With the tracker on its own thread an estimate override is refused: it would already be at
  // work (the oracle, which reads the labels, never runs there).
  ScenarioSpec stereo = spec;
  stereo.tracker.type = "stereo";
  Runner threaded(stereo, RunOptions{});
  threaded.start();
  for (int i = 0; i < 3 && threaded.sense(); ++i) threaded.act();
  ASSERT_TRUE(threaded.sense());
  TickOverride late;
  late.estimate = given;
  EXPECT_THROW(threaded.act(late), std::logic_error);
}

TEST(Runner, ABystanderWalkingIntoTheRobotIsAPersonCausedCollision) {
  // The robot holds its place 1.5 m behind a standing target; a bystander walks across the hall
  // straight through where the robot stands.
  const ScenarioSpec spec = parseScenario(R"(name: bumped
duration: 5
world: hall
camera: {width: 160, height: 120, rate_hz: 10}
tracker: {type: oracle}
people:
  - id: target
    target: true
    start: [1.5, 0]
  - id: walker
    start: [0, 3]
    path:
      - {to: [0, -3], speed: 1.2}
)",
                                          "bumped.yaml");
  Runner runner(spec, {});
  const RunResult result = runner.run();
  int touching = 0;
  for (const TickRecord& t : result.ticks) {
    EXPECT_FALSE(t.contact_static) << "t = " << t.t_s;
    if (t.contacts == 0) {
      EXPECT_TRUE(t.contact_people.empty()) << "t = " << t.t_s;
      continue;
    }
    ++touching;
    EXPECT_EQ(t.contact_people, std::vector<int>{1}) << "t = " << t.t_s;
  }
  ASSERT_GT(touching, 0) << "the walker never touched the robot";
  const SafetyMetrics s = computeMetrics(result.ticks, result.spec).safety;
  EXPECT_GE(s.collisions, 1);
  EXPECT_EQ(s.person_caused_collisions, s.collisions);
  EXPECT_EQ(s.robot_caused_collisions, 0);
  EXPECT_EQ(s.collision_events[0].people, std::vector<std::string>{"walker"});
  EXPECT_GT(s.collision_events[0].person_approach_mps, 0.5);
  EXPECT_LT(s.min_bystander_distance_m, 0.5);
  EXPECT_GT(s.intimate_space_s, 0);
}

}  // namespace
}  // namespace followsim
