// The closed loop itself: latency, events, what observers are given.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "scenarios/runner.h"
#include "scenarios/spec.h"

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

TEST(Runner, LightEventDimsTheImagesFromItsTime) {
  ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  Runner runner(spec, {});
  Recorder rec;
  runner.addObserver(rec);
  runner.run();
  ASSERT_EQ(rec.brightness.size(), 31u);
  EXPECT_LT(rec.brightness[20], 0.6 * rec.brightness[10]);
  EXPECT_NEAR(rec.brightness[10], rec.brightness[5], 0.1 * rec.brightness[5]);
  EXPECT_FALSE(rec.saw_depth) << "depth is read back only when an observer asks for it";
}

TEST(Runner, StopAtEndsTheRunEarly) {
  const ScenarioSpec spec = parseScenario(kScenario, "runner_test.yaml");
  RunOptions options;
  options.stop_at_s = 1.0;
  Runner runner(spec, options);
  EXPECT_EQ(runner.run().ticks.size(), 11u);
}

}  // namespace
}  // namespace followsim
