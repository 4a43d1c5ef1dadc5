// Every size a scenario file sets is bounded (the constants in scenarios/spec/spec.h): past a
// bound the loader reports the key at its file, line and column before anything is allocated.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scenarios/spec/spec.h"
#include "sim/world.h"

namespace followsim {
namespace {

std::string problemsOf(const std::string& yaml) {
  try {
    parseScenarioAsWritten(yaml, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return "";
}

// A valid file with `duration` and `camera` lines (line 2 and 4) and `extra` appended.
std::string scenario(const std::string& duration, const std::string& camera, const std::string& extra = "") {
  return "name: t\nduration: " + duration + "\nworld: hall\ncamera: " + camera +
         "\npeople:\n  - id: target\n    target: true\n    start: [2, 0]\n" + extra;
}

// `count` people in a row along the hall's free strip (people may overlap each other).
std::string people(std::size_t count) {
  std::string out = "people:\n";
  for (std::size_t i = 0; i < count; ++i)
    out += fmt::format("  - {{id: p{}, {}start: [{}, 0]}}\n", i, i == 0 ? "target: true, " : "", -3 + 0.125 * i);
  return out;
}

TEST(ScenarioBounds, DurationPastAnHourIsAnErrorNotAnAllocation) {
  // The duration: 1e9 ended in std::bad_alloc naming nothing.
  EXPECT_NE(problemsOf(scenario("1e9", "{}"))
                .find("test.yaml:2:11: key 'duration': must be at most 3600 s (an hour of simulated time), got 1e9"),
            std::string::npos)
      << problemsOf(scenario("1e9", "{}"));
  EXPECT_NO_THROW(parseScenario(scenario(fmt::format("{}", kMaxDurationS), "{}"), "ok.yaml"));
}

TEST(ScenarioBounds, CameraRatePastThePhysicsRateIsAnError) {
  static_assert(kMaxCameraRateHz == World::kPhysicsRateHz);
  const std::string msg = problemsOf(scenario("10", "{rate_hz: 100000}"));
  EXPECT_NE(msg.find("test.yaml:4:19: key 'camera.rate_hz': must be at most 500 Hz (the physics rate"),
            std::string::npos)
      << msg;
  EXPECT_NO_THROW(parseScenario(scenario("10", "{rate_hz: 500}"), "ok.yaml"));
}

TEST(ScenarioBounds, ImageSidesPast4096AreErrors) {
  const std::string msg = problemsOf(scenario("10", "{width: 4097, height: 100000}"));
  EXPECT_NE(msg.find("test.yaml:4:17: key 'camera.width': must be at most 4096 px (the largest image rendered), "
                     "got 4097"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("test.yaml:4:31: key 'camera.height': must be at most 4096 px"), std::string::npos) << msg;
  EXPECT_NO_THROW(parseScenario(scenario("10", "{width: 4096, height: 4096}"), "ok.yaml"));
}

TEST(ScenarioBounds, LatencyPastASecondIsAnError) {
  const std::string msg = problemsOf(scenario("10", "{latency_ms: 1e7}"));
  EXPECT_NE(msg.find("test.yaml:4:22: key 'camera.latency_ms': must be at most 1000 ms"), std::string::npos) << msg;
  EXPECT_NO_THROW(parseScenario(scenario("10", "{latency_ms: 1000}"), "ok.yaml"));
}

TEST(ScenarioBounds, CameraTicksPastAnHourAt60HzAreAnErrorAtTheDuration) {
  ASSERT_EQ(cameraTickCount(kMaxDurationS, 60), kMaxCameraTicks);
  EXPECT_NO_THROW(parseScenario(scenario("3600", "{rate_hz: 60}"), "ok.yaml"));
  const std::string msg = problemsOf(scenario("3600", "{rate_hz: 61}"));
  EXPECT_NE(msg.find("test.yaml:2:11: key 'duration': 3600 s at camera.rate_hz 61 Hz is 219601 camera ticks; a run "
                     "records at most 216001"),
            std::string::npos)
      << msg;
  // A swept rate counts as the file's own.
  const std::string swept = problemsOf(scenario("3600", "{rate_hz: 15}", "sweep: {camera_rate_hz: [15, 100]}\n"));
  EXPECT_NE(swept.find("key 'duration': 3600 s at sweep.camera_rate_hz[1] 100 Hz is 360001 camera ticks"),
            std::string::npos)
      << swept;
  EXPECT_NE(problemsOf(scenario("10", "{}", "sweep: {camera_rate_hz: [15, 1000]}\n"))
                .find("test.yaml:9:30: key 'sweep.camera_rate_hz[1]': must be at most 500 Hz"),
            std::string::npos);
}

TEST(ScenarioBounds, PeoplePast100AreAnError) {
  const std::string base = "name: t\nduration: 10\nworld: hall\n";
  EXPECT_NE(problemsOf(base + people(kMaxPeople + 1))
                .find("test.yaml:5:3: key 'people': lists 101 people; at most 100 (MuJoCo's stack overflows near 130)"),
            std::string::npos)
      << problemsOf(base + people(kMaxPeople + 1));
  EXPECT_NO_THROW(parseScenario(base + people(kMaxPeople), "ok.yaml"));
}

TEST(ScenarioBounds, PersonTicksPastTenMillionAreAnErrorAtThePeople) {
  // 100 people for an hour at 30 Hz: 108001 ticks each.
  const std::string base = "name: t\nduration: 3600\nworld: hall\ncamera: {rate_hz: 30}\n";
  const std::string msg = problemsOf(base + people(kMaxPeople));
  EXPECT_NE(msg.find("test.yaml:6:3: key 'people': 100 people over 108001 camera ticks are 10800100 person-ticks; a "
                     "run records at most 10000000"),
            std::string::npos)
      << msg;
  EXPECT_NO_THROW(parseScenario(base + people(92), "ok.yaml"));  // 9936092 person-ticks
}

TEST(ScenarioBounds, PathStepsPast1000AreAnError) {
  const auto path = [](std::size_t steps) {
    std::string out = "    path:\n";
    for (std::size_t i = 0; i < steps; ++i) out += "      - {wait: 0.01}\n";
    return out;
  };
  EXPECT_NE(problemsOf(scenario("20", "{}", path(kMaxPathSteps + 1)))
                .find("test.yaml:10:7: key 'people[0].path': lists 1001 steps; at most 1000 (per person)"),
            std::string::npos);
  EXPECT_NO_THROW(parseScenario(scenario("20", "{}", path(kMaxPathSteps)), "ok.yaml"));
}

TEST(ScenarioBounds, LightEventsPast1000AreAnError) {
  const auto events = [](std::size_t count) {
    std::string out = "events:\n";
    for (std::size_t i = 0; i < count; ++i) out += "  - {at: 1, lights: {intensity: 0.5}}\n";
    return out;
  };
  EXPECT_NE(problemsOf(scenario("20", "{}", events(kMaxLightEvents + 1)))
                .find("test.yaml:10:3: key 'events': lists 1001 events; at most 1000"),
            std::string::npos);
  EXPECT_NO_THROW(parseScenario(scenario("20", "{}", events(kMaxLightEvents)), "ok.yaml"));
}

TEST(ScenarioBounds, LatencyThatHoldsMoreThan4GiBOfImagesIsAnError) {
  // 50 pairs of 4096 x 4096 (96 MiB each) wait for the tracker at 500 Hz and 100 ms.
  const std::string msg = problemsOf(scenario("10", "{width: 4096, height: 4096, rate_hz: 500, latency_ms: 100}"));
  EXPECT_NE(msg.find("test.yaml:4:63: key 'camera.latency_ms': 100 ms at 500 Hz holds 50 stereo pairs of 4096x4096 "
                     "back from the tracker (4.7 GiB); at most 4 GiB"),
            std::string::npos)
      << msg;
  EXPECT_NO_THROW(parseScenario(scenario("10", "{width: 4096, height: 4096, rate_hz: 500, latency_ms: 80}"), "ok.yaml"));
  // A swept latency counts as the file's own.
  EXPECT_NE(problemsOf(scenario("10", "{width: 4096, height: 4096, rate_hz: 500}", "sweep: {latency_ms: [0, 100]}\n"))
                .find("key 'sweep.latency_ms[1]': 100 ms at 500 Hz holds 50 stereo pairs"),
            std::string::npos);
}

TEST(ScenarioBounds, ASweepListPastTheRunBoundIsAnErrorBeforeItsValuesAreCompared) {
  std::string seeds;
  for (std::size_t i = 0; i <= kMaxSweepRuns; ++i) seeds += (i ? ", " : "") + std::to_string(i);
  EXPECT_NE(problemsOf(scenario("10", "{}", "sweep: {seed: [" + seeds + "]}\n"))
                .find("test.yaml:9:15: key 'sweep.seed': lists 257 values; at most 256"),
            std::string::npos);
}

TEST(ScenarioBounds, ASweepWhoseRunCountWouldOverflowIsAnError) {
  // Eight lists of 256 values: 2^64 runs, which a 64-bit product wraps to 0.
  std::string values, colours;
  for (std::size_t i = 0; i < kMaxSweepRuns; ++i) {
    values += fmt::format("{}{}", i ? ", " : "", 1 + 0.001 * i);
    colours += fmt::format("{}[0.5, 0.5, {}]", i ? ", " : "", 0.001 * i);
  }
  const std::string sweep = "sweep:\n  speed_scale: [" + values + "]\n  lights: [" + values + "]\n  camera_rate_hz: [" +
                            values + "]\n  latency_ms: [" + values + "]\n  clothes:\n    - {person: target, shirt: [" +
                            colours + "], pants: [" + colours + "]}\n    - {person: other, shirt: [" + colours +
                            "], pants: [" + colours + "]}\n";
  const std::string text = scenario("10", "{}", "  - {id: other, start: [4, 0]}\n" + sweep);
  EXPECT_NE(problemsOf(text).find("key 'sweep': expands into"), std::string::npos) << problemsOf(text).substr(0, 500);
}

TEST(ScenarioBounds, AFilePast16MiBIsRefusedBeforeItIsRead) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "huge.yaml";
  {
    std::ofstream out(file);
    out << scenario("10", "{}");
    const std::string comment = "# " + std::string(1022, 'x') + "\n";
    for (std::uintmax_t written = 0; written <= kMaxScenarioFileBytes; written += comment.size()) out << comment;
  }
  try {
    loadScenario(file);
    ADD_FAILURE() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bytes; a scenario file is at most 16 MiB"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

TEST(ScenarioBounds, DatasetFramesCountEveryKthTick) {
  const ScenarioSpec spec = parseScenario(scenario("3600", "{rate_hz: 15}"), "ok.yaml");
  EXPECT_EQ(datasetFrameCount(spec, 1), kMaxDatasetFrames);  // an hour at 15 Hz is the bound
  EXPECT_EQ(datasetFrameCount(spec, 2), 27001);
  EXPECT_EQ(datasetFrameCount(spec, 54000), 2);
}

}  // namespace
}  // namespace followsim
