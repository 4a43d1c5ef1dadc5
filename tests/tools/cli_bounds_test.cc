// Sizes set on the command line or in a scenario are bounded: past a bound the binary says which
// option or key and exits 2 before it renders, allocates or writes anything. Every command runs
// under `timeout`, so a bound that is missing fails the test instead of hanging it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/tools/run_followsim.h"

namespace {

namespace fs = std::filesystem;
using followsim::test::Result;
using followsim::test::runFollowsim;

class CliBounds : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("followsim_bounds_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A scenario with `duration` and `camera` (lines 2 and 4).
  fs::path write(const std::string& name, const std::string& duration, const std::string& camera) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << "name: " << fs::path(name).stem().string() << "\nduration: " << duration
                     << "\nworld: hall\ncamera: " << camera
                     << "\ntracker: {type: oracle}\npeople:\n  - {id: target, target: true, start: [2.5, 0]}\n";
    return p;
  }
  // followsim ARGS, killed after 60 s (exit status 124).
  Result run(const std::string& args) { return runFollowsim(args, "timeout 60"); }

  fs::path dir_;
};

TEST_F(CliBounds, RunOfAnHourLongScenarioNamesTheDurationInsteadOfBadAlloc) {
  const Result r = run("run " + write("long.yaml", "1e9", "{}").string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("long.yaml:2:11: key 'duration': must be at most 3600 s"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
}

TEST_F(CliBounds, RunWithACameraFasterThanPhysicsIsRefused) {
  const Result r = run("run " + write("fast.yaml", "2", "{rate_hz: 100000}").string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("fast.yaml:4:19: key 'camera.rate_hz': must be at most 500 Hz"), std::string::npos) << r.output;
}

TEST_F(CliBounds, BenchFramesAndRepeatsAreBounded) {
  const std::string scenario = write("s.yaml", "5", "{width: 64, height: 48}").string();
  for (const char* option : {"--frames 10001", "--repeats 101"}) {
    const Result r = run("bench " + scenario + " " + option);
    EXPECT_EQ(r.exit_code, 2) << option << "\n" << r.output;
    EXPECT_NE(r.output.find(std::string(option).substr(0, std::string(option).find(' '))), std::string::npos)
        << r.output;
  }
}

TEST_F(CliBounds, BenchPeopleBeyondTheScenariosIsNamed) {
  const std::string scenario = write("one.yaml", "5", "{width: 64, height: 48}").string();
  const Result r = run("bench " + scenario + " --people 1,5 --frames 1 --repeats 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("5 people asked of one, which has 1"), std::string::npos) << r.output;
}

TEST_F(CliBounds, BenchTrackersRefusesToHoldMoreImagesThanTheBound) {
  // 300 pairs of 4096 x 4096 are 28 GiB.
  const std::string scenario = write("big.yaml", "30", "{width: 4096, height: 4096, rate_hz: 15}").string();
  const Result r = run("bench-trackers " + scenario + " --frames 300 --trackers stereo");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--frames 300: 300 stereo pairs of 4096x4096 would hold 28."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("GiB in memory; at most 4 GiB"), std::string::npos) << r.output;
  EXPECT_EQ(run("bench-trackers " + scenario + " --frames 10001").exit_code, 2);
}

TEST_F(CliBounds, DatasetRefusesASequencePastTheFrameBoundBeforeWritingAnything) {
  // An hour at 20 Hz is 72001 frames.
  const std::string scenario = write("hour.yaml", "3600", "{width: 64, height: 48, rate_hz: 20}").string();
  const Result r = run("dataset " + scenario + " --out " + (dir_ / "ds").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("hour.yaml: 72001 frames (3600 s at 20 Hz, --every 1); a sequence holds at most 54001"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "ds")) << "nothing is written";
  EXPECT_EQ(run("dataset " + scenario + " --every 216002 --out " + (dir_ / "ds").string()).exit_code, 2);
}

TEST_F(CliBounds, RegressJobsAreBounded) {
  const std::string scenario = write("s.yaml", "5", "{}").string();
  const Result r = run("regress " + scenario + " -j 257 --list");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--jobs"), std::string::npos) << r.output;
  EXPECT_EQ(run("regress " + scenario + " -j 256 --list").exit_code, 0);
}

TEST_F(CliBounds, GenerateTakesTheLargestSeedAndRefusesAFirstPastTheSplit) {
  // The seed loop once wrapped at the largest seed and never ended.
  const Result r = run("generate --template squatting --world hall --seeds 18446744073709551615 --out " +
                       (dir_ / "gen").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "gen" / "squatting_hall_18446744073709551615.yaml")) << r.output;
  const Result past = run("generate --template squatting --world hall --split train --count 2 --first "
                          "18446744073709551615 --out " + (dir_ / "gen2").string());
  EXPECT_EQ(past.exit_code, 2) << past.output;
  EXPECT_NE(past.output.find("--first 18446744073709551615 --count 2 runs past its end"), std::string::npos)
      << past.output;
}

}  // namespace
