// robot.scan and controller.type: path_follower in the scenario file.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "scenarios/spec/spec.h"

namespace followsim {
namespace {

const char* const kMinimal = R"(name: minimal
duration: 10
world: hall
people:
  - id: target
    target: true
    start: [2, 0]
)";

std::string problemsOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return "";
}

TEST(ScenarioSpec, NoScanAndThePlainFollowerByDefault) {
  const ScenarioSpec s = parseScenario(kMinimal, "t.yaml");
  EXPECT_EQ(s.scene.robot.scan.source, ScanSource::kNone);
  EXPECT_EQ(s.controller_type, "follower");
}

TEST(ScenarioSpec, LaserScanAndPathFollowerKeysAreRead) {
  const ScenarioSpec s = parseScenario(std::string(kMinimal) + R"(robot:
  scan: {source: laser, beams: 720, fov_deg: 270, range_min: 0.1, range_max: 8, rate_hz: 10,
         noise_sigma: 0.02, height: 0.3, forward: 0.25}
controller: {type: path_follower, follow_distance: 1.4, clearance: 0.08, stop_margin: 0.1, horizon: 1.5,
             lookahead: 0.9, crumb_spacing: 0.25, yield_distance: 1.8}
)",
                                       "t.yaml");
  const ScanConfig& c = s.scene.robot.scan;
  EXPECT_EQ(c.source, ScanSource::kLaser);
  EXPECT_EQ(c.beams, 720);
  EXPECT_NEAR(c.fov_rad, 270 * std::numbers::pi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(c.range_min_m, 0.1);
  EXPECT_DOUBLE_EQ(c.range_max_m, 8);
  EXPECT_DOUBLE_EQ(c.rate_hz, 10);
  EXPECT_DOUBLE_EQ(c.noise_sigma_m, 0.02);
  EXPECT_DOUBLE_EQ(c.height_m, 0.3);
  EXPECT_DOUBLE_EQ(c.forward_m, 0.25);
  EXPECT_EQ(s.controller_type, "path_follower");
  EXPECT_DOUBLE_EQ(s.controller.follow_distance_m, 1.4);
  EXPECT_DOUBLE_EQ(s.path_follower.clearance_m, 0.08);
  EXPECT_DOUBLE_EQ(s.path_follower.stop_margin_m, 0.1);
  EXPECT_DOUBLE_EQ(s.path_follower.horizon_s, 1.5);
  EXPECT_DOUBLE_EQ(s.path_follower.lookahead_m, 0.9);
  EXPECT_DOUBLE_EQ(s.path_follower.crumb_spacing_m, 0.25);
  EXPECT_DOUBLE_EQ(s.path_follower.yield_distance_m, 1.8);
}

TEST(ScenarioSpec, StereoScanTakesABand) {
  const ScenarioSpec s =
      parseScenario(std::string(kMinimal) + "robot: {scan: {source: stereo, band: [0.2, 1.5]}}\n", "t.yaml");
  EXPECT_EQ(s.scene.robot.scan.source, ScanSource::kStereo);
  EXPECT_DOUBLE_EQ(s.scene.robot.scan.band_min_m, 0.2);
  EXPECT_DOUBLE_EQ(s.scene.robot.scan.band_max_m, 1.5);
}

TEST(ScenarioSpec, BadScanKeysNameFileLineColumnAndKey) {
  const std::string msg = problemsOf(std::string(kMinimal) + R"(robot:
  scan: {source: sonar, beams: 100000, range_max: 1000, noise_sigma: -1}
)");
  EXPECT_NE(msg.find("test.yaml:9:18: key 'robot.scan.source': unknown scan source 'sonar' (known: laser, stereo)"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("test.yaml:9:32: key 'robot.scan.beams': must be at most 3600"), std::string::npos) << msg;
  EXPECT_NE(msg.find("key 'robot.scan.range_max': must be at most 100 m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("key 'robot.scan.noise_sigma': must be >= 0, got -1"), std::string::npos) << msg;
}

TEST(ScenarioSpec, ScanKeysOfTheOtherSourceAndAMissingSourceFail) {
  std::string msg = problemsOf(std::string(kMinimal) + "robot: {scan: {source: stereo, beams: 90}}\n");
  EXPECT_NE(msg.find("key 'robot.scan.beams': a setting of the laser (source: laser)"), std::string::npos) << msg;
  msg = problemsOf(std::string(kMinimal) + "robot: {scan: {source: laser, band: [0.1, 1]}}\n");
  EXPECT_NE(msg.find("key 'robot.scan.band': a setting of the stereo scan"), std::string::npos) << msg;
  msg = problemsOf(std::string(kMinimal) + "robot: {scan: {beams: 90}}\n");
  EXPECT_NE(msg.find("key 'robot.scan.source': missing (required)"), std::string::npos) << msg;
  msg = problemsOf(std::string(kMinimal) + "robot: {scan: {source: laser, range_min: 5, range_max: 4}}\n");
  EXPECT_NE(msg.find("key 'robot.scan.range_min': must be below range_max (4 m), got 5"), std::string::npos) << msg;
}

TEST(ScenarioSpec, PlannerKeysBelongToTheirControllersAndTheirValidate) {
  // The local planner's keys are either follower's; the path's and yielding's the path follower's.
  EXPECT_DOUBLE_EQ(parseScenario(std::string(kMinimal) + "controller: {clearance: 0.1}\n", "t.yaml").path_follower.clearance_m,
                   0.1);
  std::string msg = problemsOf(std::string(kMinimal) + "controller: {lookahead: 0.9}\n");
  EXPECT_NE(msg.find("test.yaml:8:25: key 'controller.lookahead': a setting of the path follower"), std::string::npos)
      << msg;
  msg = problemsOf(std::string(kMinimal) + "controller: {yield_distance: 1.8}\n");
  EXPECT_NE(msg.find("key 'controller.yield_distance': a setting of the path follower"), std::string::npos) << msg;
  msg = problemsOf(std::string(kMinimal) + "controller: {horizon: -1}\n");
  EXPECT_NE(msg.find("horizon_s must be positive"), std::string::npos) << msg;
  msg = problemsOf(std::string(kMinimal) + "controller: {type: path_follower, horizon: -1}\n");
  EXPECT_NE(msg.find("horizon_s must be positive"), std::string::npos) << msg;
  msg = problemsOf(std::string(kMinimal) + "controller: {type: pathfollower}\n");
  EXPECT_NE(msg.find("unknown controller 'pathfollower' (known: follower, path_follower, plugin)"), std::string::npos)
      << msg;
}

}  // namespace
}  // namespace followsim
