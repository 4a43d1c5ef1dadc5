// Issue 3's quality targets for our stereo person tracker, on the whole challenge set
// (scenarios/challenge/), run as a user runs it: `followsim regress scenarios/challenge -j 2
// --tracker stereo`. Averaged over the set, precision at 50 px >= 0.99 and success at IoU 0.5
// >= 0.93; no identity switch; every re-acquisition within 1 s; and the scenarios whose whole
// expect: block the tracker meets today keep meeting it. tools/quality_table.sh prints the same
// figures per scenario.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/tools/run_followsim.h"

namespace followsim {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runFollowsim;

TEST(ChallengeSet, StereoTrackerMeetsTheIssueTargetsOnAverage) {
  const fs::path out = fs::temp_directory_path() / ("followsim_challenge_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const fs::path set = fs::path(FOLLOWSIM_SOURCE_DIR) / "scenarios" / "challenge";
  const auto r = runFollowsim("regress " + set.string() + " -j 2 --tracker stereo --out " + out.string());
  // 0: all pass, 1: an expectation failed; anything else is a crash or bad input.
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.output;

  const std::set<std::string> must_pass = {"full_occlusion_pillar", "illumination_drop",
                                           "out_of_view", "partial_occlusion_child",
                                           "side_by_side_same_clothes"};
  double precision = 0, success = 0;
  int runs = 0;
  for (const auto& entry : fs::directory_iterator(set)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    const fs::path metrics = out / name / "metrics.json";
    ASSERT_TRUE(fs::exists(metrics)) << name << "\n" << r.output;
    const auto m = nlohmann::json::parse(readFile(metrics));
    const auto& t = m["metrics"]["tracking"];
    precision += t["precision_50px"].get<double>();
    success += t["success_50"].get<double>();
    ++runs;
    EXPECT_EQ(t["id_switches"].get<int>(), 0) << name;
    if (!t["reacquire_max_s"].is_null()) {
      EXPECT_LE(t["reacquire_max_s"].get<double>(), 1.0) << name;
    }
    if (must_pass.count(name)) {
      EXPECT_TRUE(m["passed"].get<bool>()) << name << " no longer passes";
    }
  }
  ASSERT_EQ(runs, 9);
  EXPECT_GE(precision / runs, 0.99);
  EXPECT_GE(success / runs, 0.93);
  fs::remove_all(out);
}

}  // namespace
}  // namespace followsim
