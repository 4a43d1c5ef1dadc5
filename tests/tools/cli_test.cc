// The followsim binary as a user meets it: exit codes, messages, deterministic outputs.

#include <gtest/gtest.h>

#include "tests/tools/run_followsim.h"
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using followsim::test::Result;
using followsim::test::runFollowsim;
using followsim::test::readFile;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("followsim_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  fs::path dir_;
};

// A short scenario: the target walks away with oracle noise and dropouts, so the seed matters.
const char* kShortScenario = R"(name: short_follow
seed: 3
duration: 5
world: hall
camera: {width: 320, height: 240, rate_hz: 10}
tracker: {type: oracle, oracle: {box_noise_px: 3, range_noise_frac: 0.02, dropout_prob: 0.05, dropout_frames: 3}}
people:
  - id: target
    target: true
    start: [2.5, 0]
    path:
      - {to: [8, 0], speed: 1.0}
expect:
  safety: {collisions_max: 0}
)";

TEST_F(Cli, SameSeedGivesByteIdenticalMetricsAndTimeline) {
  const fs::path scenario = write("short.yaml", kShortScenario);
  const Result a = runFollowsim("run " + scenario.string() + " --out " + (dir_ / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Result b = runFollowsim("run " + scenario.string() + " --out " + (dir_ / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const Result c = runFollowsim("run " + scenario.string() + " --seed 4 --out " + (dir_ / "c").string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  for (const char* f : {"metrics.json", "timeline.csv"}) {
    const std::string first = readFile(dir_ / "a" / f);
    ASSERT_FALSE(first.empty()) << f;
    EXPECT_EQ(first, readFile(dir_ / "b" / f)) << f << " differs between two runs with the same seed";
  }
  // The oracle's noise comes from the seed: another seed, another timeline.
  EXPECT_NE(readFile(dir_ / "a" / "timeline.csv"), readFile(dir_ / "c" / "timeline.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "a" / "cost.json"));
  EXPECT_EQ(readFile(dir_ / "a" / "metrics.json").find("wall"), std::string::npos)
      << "wall-clock figures belong in cost.json";
}

TEST_F(Cli, FailedExpectationGivesExitStatusOne) {
  std::string text = kShortScenario;
  text.replace(text.find("collisions_max: 0"), 17, "min_person_distance_min: 50");
  const Result r = runFollowsim("run " + write("strict.yaml", text).string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL safety.min_person_distance_min"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "o" / "metrics.json")) << "outputs are kept when an expectation fails";
}

TEST_F(Cli, MalformedYamlNamesFileAndLine) {
  const fs::path p = write("broken.yaml", "name: x\nduration: 5\npeople: [\n  {id: a,\n");
  const Result r = runFollowsim("run " + p.string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("broken.yaml:"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownKeyNamesFileLineAndKey) {
  std::string text = kShortScenario;
  text.replace(text.find("world: hall"), 11, "world: hall\nwolrd_size: 3");
  const Result r = runFollowsim("run " + write("typo.yaml", text).string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("typo.yaml:5:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wolrd_size"), std::string::npos) << r.output;
}

TEST_F(Cli, MissingScenarioFileIsNamed) {
  const Result r = runFollowsim("run " + (dir_ / "nope.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nope.yaml"), std::string::npos) << r.output;
}

TEST_F(Cli, GenerateRefusesAnEndlessSeedRangeBeforeWritingAnything) {
  for (const char* range : {"--seeds 1-1000000000", "--split train --count 99999999"}) {
    const Result r = runFollowsim(std::string("generate --template squatting --world hall ") + range + " --out " +
                                  (dir_ / "gen").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("more than 100000 seeds"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "gen") && !std::filesystem::is_empty(dir_ / "gen")) << range;
  }
}

TEST_F(Cli, MissingWorldIsNamed) {
  std::string text = kShortScenario;
  text.replace(text.find("world: hall"), 11, "world: atlantis");
  const Result r = runFollowsim("run " + write("w.yaml", text).string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("atlantis.xml"), std::string::npos) << r.output;
}

TEST_F(Cli, UnwritableOutputFolderIsNamed) {
  const fs::path scenario = write("short.yaml", kShortScenario);
  write("file_in_the_way", "x");
  const Result r = runFollowsim("run " + scenario.string() + " --out " + (dir_ / "file_in_the_way" / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("file_in_the_way"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownTrackerListsTheKnownOnes) {
  const Result r = runFollowsim("run " + write("s.yaml", kShortScenario).string() + " --tracker nonesuch --out " +
                                (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("oracle"), std::string::npos) << r.output;
}

TEST_F(Cli, EglThatCannotStartSaysWhichPlatformsItTried) {
  // Forcing the GPU device platform fails on a machine without a GPU, as on CI; where a GPU
  // exists the run starts and this test checks nothing beyond a clean exit.
  const Result r = runFollowsim("run " + write("s.yaml", kShortScenario).string() + " --out " + (dir_ / "o").string(),
                                "FOLLOWSIM_EGL_PLATFORM=device");
  if (r.exit_code == 0) return;
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("tried"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("device"), std::string::npos) << r.output;
}

TEST_F(Cli, BenchTrackersTimesEachTrackerOnTheSameFrames) {
  const Result r = runFollowsim("bench-trackers " + write("s.yaml", kShortScenario).string() +
                                " --frames 12 --trackers stereo,mil --json " + (dir_ / "b.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stereo"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mil"), std::string::npos) << r.output;
  const std::string json = readFile(dir_ / "b.json");
  EXPECT_NE(json.find("\"p95_ms\""), std::string::npos) << json;
  const Result bad = runFollowsim("bench-trackers " + write("s2.yaml", kShortScenario).string() +
                                  " --frames 5 --trackers nonesuch");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

TEST_F(Cli, SnapshotWritesImagesLabelsAndCalibration) {
  const Result r = runFollowsim("snapshot " + write("s.yaml", kShortScenario).string() + " --at 2 --out " +
                                (dir_ / "snap").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"left.png", "right.png", "depth.tiff", "depth_mm.png", "mask.png", "labels.json",
                        "calibration.yaml"})
    EXPECT_TRUE(fs::exists(dir_ / "snap" / f)) << f;
  const std::string labels = readFile(dir_ / "snap" / "labels.json");
  EXPECT_NE(labels.find("\"target\": true"), std::string::npos) << labels;
  // The target stands in view: its amodal boxes are there (the loop makes them only on request).
  EXPECT_EQ(labels.find("\"amodal_box_left\": null"), std::string::npos) << labels;
  EXPECT_NE(labels.find("\"amodal_box_left\": ["), std::string::npos) << labels;
  const std::string calib = readFile(dir_ / "snap" / "calibration.yaml");
  for (const char* key : {"fx", "fy", "cx", "cy", "baseline", "width", "height"})
    EXPECT_NE(calib.find(key), std::string::npos) << key;
}

}  // namespace
