// Closed-loop regression of our stereo person tracker on the cheapest challenge scenarios
// (scenarios/challenge/, one per challenge of the thesis's Figure 1.1): the tracker, the
// controller and the scene run in-process exactly as `followsim run` does, and each scenario's
// expect: block must pass. Only scenarios the tracker passes today are listed; the others (see
// tools/quality_table.sh) are known gaps, not regressions. Each run is 18-24 s of simulated
// time, about 20-40 s of wall time on the 2-core CPU machine (llvmpipe).

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scenarios/metrics.h"
#include "scenarios/runner.h"
#include "scenarios/spec.h"

namespace followsim {
namespace {

class StereoTrackerChallenge : public ::testing::TestWithParam<std::string> {};

TEST_P(StereoTrackerChallenge, PassesItsExpectations) {
  const std::filesystem::path file =
      std::filesystem::path(scenariosDir()) / "challenge" / (GetParam() + ".yaml");
  const ScenarioSpec spec = loadScenario(file);
  ASSERT_EQ(spec.tracker.type, "stereo") << file << ": challenge scenarios run the stereo tracker";
  RunOptions options;
  options.tracker = "stereo";
  Runner runner(spec, options);
  const RunResult result = runner.run();
  ASSERT_FALSE(result.ticks.empty());
  const auto checks = evaluate(computeMetrics(result.ticks, result.spec), result.spec.expect);
  ASSERT_FALSE(checks.empty()) << spec.name << " has no expect: block";
  for (const auto& c : checks) EXPECT_TRUE(c.passed) << spec.name << ": " << describe(c);
}

INSTANTIATE_TEST_SUITE_P(Cheapest, StereoTrackerChallenge,
                         ::testing::Values("squatting", "partial_occlusion_child",
                                           "crossing_other_clothes"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace followsim
