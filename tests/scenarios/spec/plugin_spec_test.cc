// The scenario file's plugin blocks: `tracker:` and `controller:` with type: plugin, a library
// resolved against the file's folder and checked at load, and params carried as JSON.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scenarios/spec/spec.h"

namespace followsim {
namespace {

namespace fs = std::filesystem;

std::string scenario(const std::string& tracker, const std::string& controller = "{}") {
  return "name: p\nduration: 10\nworld: hall\ntracker: " + tracker + "\ncontroller: " + controller +
         "\npeople:\n  - {id: target, target: true, start: [2, 0]}\n";
}

std::string problemsOf(const std::string& yaml, const std::string& file = "test.yaml") {
  try {
    parseScenario(yaml, file);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return "";
}

TEST(ScenarioSpec, PluginTrackerLibraryIsRelativeToTheFileAndItsParamsBecomeJson) {
  // A bare file name is the file's neighbour, never a search of the library path.
  const fs::path library = FOLLOWSIM_EXAMPLE_TRACKER_PLUGIN;
  const ScenarioSpec s = parseScenario(
      scenario("{type: plugin, library: " + library.filename().string() +
               ", params: {a: 1, b: \"2\", c: [x, 1.5, true], d: null, e: {f: -3e2}}}"),
      (library.parent_path() / "scenario.yaml").string());
  EXPECT_EQ(s.tracker.type, "plugin:" + library.string());
  EXPECT_EQ(s.tracker.plugin_params_json, R"({"a":1,"b":"2","c":["x",1.5,true],"d":null,"e":{"f":-300.0}})");
  EXPECT_TRUE(s.controller_plugin.library.empty()) << "the Follower drives";
}

TEST(ScenarioSpec, PluginTrackerWithoutParamsGetsAnEmptyObject) {
  const ScenarioSpec s =
      parseScenario(scenario(std::string("{type: plugin, library: ") + FOLLOWSIM_EXAMPLE_TRACKER_PLUGIN + "}"), "t.yaml");
  EXPECT_EQ(s.tracker.plugin_params_json, "{}");
}

TEST(ScenarioSpec, PluginControllerTakesFollowDistanceAndMaxSpeedOnly) {
  // 0.6 m would be an error for the Follower (inside its 0.7 m safety distance), not for a plugin.
  const ScenarioSpec s = parseScenario(
      scenario("{type: oracle}", std::string("{type: plugin, library: ") + FOLLOWSIM_EXAMPLE_CONTROLLER_PLUGIN +
                                     ", follow_distance: 0.6, max_speed: 0.9, params: {speed_gain: 1.5}}"),
      "t.yaml");
  EXPECT_EQ(s.controller_plugin.library, fs::path(FOLLOWSIM_EXAMPLE_CONTROLLER_PLUGIN));
  EXPECT_EQ(s.controller_plugin.params_json, R"({"speed_gain":1.5})");
  EXPECT_DOUBLE_EQ(s.controller.follow_distance_m, 0.6);
  EXPECT_DOUBLE_EQ(s.controller.max_speed_mps, 0.9);
  const std::string msg = problemsOf(scenario(
      "{type: oracle}", std::string("{type: plugin, library: ") + FOLLOWSIM_EXAMPLE_CONTROLLER_PLUGIN +
                            ", heading_gain: 2, follow_distance: -1}"));
  EXPECT_NE(msg.find("key 'controller.heading_gain': a setting of the built-in follower"), std::string::npos) << msg;
  EXPECT_NE(msg.find("key 'controller': follow_distance must be positive (got -1)"), std::string::npos) << msg;
}

TEST(ScenarioSpec, PluginProblemsNameTheKey) {
  std::string msg = problemsOf(scenario("{type: plugin}"));
  EXPECT_NE(msg.find("test.yaml:4:10: key 'tracker.library': missing (required with type: plugin)"), std::string::npos)
      << msg;
  msg = problemsOf(scenario("{type: stereo, params: {a: 1}}", "{library: x.so}"));
  EXPECT_NE(msg.find("key 'tracker.params': only with type: plugin"), std::string::npos) << msg;
  EXPECT_NE(msg.find("key 'controller.library': only with type: plugin"), std::string::npos) << msg;
  msg = problemsOf(scenario("{type: oracle}", "{type: mpc}"));
  EXPECT_NE(msg.find("key 'controller.type': unknown controller 'mpc' (known: follower, path_follower, plugin)"), std::string::npos)
      << msg;
  msg = problemsOf(scenario(std::string("{type: plugin, library: ") + FOLLOWSIM_WRONG_ABI_PLUGIN + "}"));
  EXPECT_NE(msg.find("test.yaml:4:34: key 'tracker.library': plugin library '" + std::string(FOLLOWSIM_WRONG_ABI_PLUGIN) +
                     "': built for plugin ABI version"),
            std::string::npos)
      << msg;
}

TEST(ScenarioSpec, FollowerTypeIsTheDefaultController) {
  const ScenarioSpec s = parseScenario(scenario("{type: oracle}", "{type: follower, follow_distance: 1.2}"), "t.yaml");
  EXPECT_TRUE(s.controller_plugin.library.empty());
  EXPECT_DOUBLE_EQ(s.controller.follow_distance_m, 1.2);
}

}  // namespace
}  // namespace followsim
