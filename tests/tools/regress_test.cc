// `followsim regress` and `followsim merge` as a user meets them: exit status, summary.json,
// JUnit XML, the HTML report, crashes and timeouts, and shards merged back into one summary.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/tools/run_followsim.h"
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using followsim::test::Result;
using followsim::test::runFollowsim;
using followsim::test::readFile;
using nlohmann::json;

json readJson(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in) << p;
  json j;
  if (in) in >> j;
  return j;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + what.size())) ++n;
  return n;
}

// The deterministic part of a summary: per run its name, file, status and metrics; the totals.
json deterministic(const json& summary) {
  json runs = json::array();
  for (const json& r : summary.at("runs"))
    runs.push_back({{"name", r.at("name")},
                    {"scenario_file", r.at("scenario_file")},
                    {"status", r.at("status")},
                    {"metrics", r.at("metrics")},
                    {"expectations", r.at("expectations")}});
  return {{"runs", runs}, {"totals", summary.at("totals")}, {"passed", summary.at("passed")},
          {"total_runs", summary.at("total_runs")}};
}

// A short oracle scenario at 320x240, 10 Hz; `expect` goes under expect:.
std::string scenario(const std::string& name, const std::string& expect, double duration_s = 3) {
  return "name: " + name + "\nseed: 3\nduration: " + std::to_string(duration_s) +
         "\nworld: hall\ncamera: {width: 320, height: 240, rate_hz: 10}\n"
         "tracker: {type: oracle, oracle: {box_noise_px: 3, dropout_prob: 0.05, dropout_frames: 3}}\n"
         "people:\n  - id: target\n    target: true\n    start: [2.5, 0]\n    path:\n"
         "      - {to: [8, 0], speed: 1.0}\nexpect:\n  " + expect + "\n";
}

const std::string kPass = "safety: {collisions_max: 0}";
const std::string kFail = "safety: {min_person_distance_min: 50}";

class Regress : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("followsim_regress_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "suite");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / "suite" / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

  std::string suite() const { return (dir_ / "suite").string(); }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(Regress, PassingAndFailingScenarioGiveExitOneSummaryJunitAndReport) {
  write("a_pass.yaml", scenario("a_pass", kPass));
  write("b_fail.yaml", scenario("b_fail", kFail));
  const fs::path junit = dir_ / "junit.xml";
  const Result r = runFollowsim("regress " + suite() + " -j 2 --out " + out("o") + " --junit " + junit.string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  // The table names both, and the failed expectation with its value and bound.
  EXPECT_NE(r.output.find("a_pass"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("FAIL safety.min_person_distance_min"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bound >= 50"), std::string::npos) << r.output;

  const json s = readJson(dir_ / "o" / "summary.json");
  ASSERT_EQ(s.at("runs").size(), 2u) << s.dump(2);
  EXPECT_EQ(s["runs"][0]["name"], "a_pass");
  EXPECT_EQ(s["runs"][0]["status"], "passed");
  EXPECT_EQ(s["runs"][1]["name"], "b_fail");
  EXPECT_EQ(s["runs"][1]["status"], "failed");
  EXPECT_FALSE(s["passed"].get<bool>());
  EXPECT_TRUE(s["runs"][0]["metrics"]["following"].contains("mean_distance_m"));
  for (const char* f : {"metrics.json", "timeline.csv", "log.txt", "precision.png"}) {
    EXPECT_TRUE(fs::exists(dir_ / "o" / "a_pass" / f)) << f;
    EXPECT_TRUE(fs::exists(dir_ / "o" / "b_fail" / f)) << f;
  }

  const std::string xml = readFile(junit);
  EXPECT_EQ(count(xml, "<testcase "), 2u) << xml;
  EXPECT_EQ(count(xml, "<failure "), 1u) << xml;
  EXPECT_EQ(count(xml, "<error "), 0u) << xml;
  EXPECT_NE(xml.find("tests=\"2\" failures=\"1\" errors=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("safety.min_person_distance_min"), std::string::npos) << xml;

  const std::string report = readFile(dir_ / "o" / "report.html");
  EXPECT_EQ(count(report, "<section id="), 2u);
  EXPECT_GE(count(report, "<svg"), 4u) << "a distance plot and a map per run";
  EXPECT_GE(count(report, "data:image/png;base64,"), 4u) << "precision and success curves per run";
  EXPECT_EQ(report.find("http://"), report.find("http://www.w3.org/2000/svg"))
      << "the report must not load anything from the network";
  EXPECT_EQ(report.find("https://"), std::string::npos);
}

TEST_F(Regress, MalformedScenarioIsAnErrorAndTheOtherStillCompletes) {
  write("good.yaml", scenario("good", kPass));
  write("nested/broken.yaml", "name: broken\nduration: 5\npeople: [\n  {id: a,\n");
  const fs::path junit = dir_ / "junit.xml";
  const Result r = runFollowsim("regress " + suite() + " -j 2 --out " + out("o") + " --junit " + junit.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("broken.yaml:"), std::string::npos) << "the table shows the log's tail\n" << r.output;

  const json s = readJson(dir_ / "o" / "summary.json");
  ASSERT_EQ(s.at("runs").size(), 2u) << s.dump(2);
  EXPECT_EQ(s["runs"][0]["name"], "good");
  EXPECT_EQ(s["runs"][0]["status"], "passed");
  EXPECT_EQ(s["runs"][1]["name"], "broken");
  EXPECT_EQ(s["runs"][1]["status"], "error");
  EXPECT_EQ(s["runs"][1]["exit_code"], 2);
  EXPECT_TRUE(fs::exists(dir_ / "o" / "good" / "metrics.json"));
  EXPECT_NE(readFile(dir_ / "o" / "broken" / "log.txt").find("broken.yaml:"), std::string::npos);

  const std::string xml = readFile(junit);
  EXPECT_EQ(count(xml, "<testcase "), 2u) << xml;
  EXPECT_EQ(count(xml, "<error "), 1u) << xml;
  EXPECT_EQ(count(xml, "<failure "), 0u) << xml;
}

TEST_F(Regress, ShardsMergedGiveTheSameSummaryAsOneRun) {
  write("s1.yaml", scenario("s1", kPass));
  write("s2.yaml", scenario("s2", kFail));
  write("sub/s3.yaml", scenario("s3", kPass));
  const Result whole = runFollowsim("regress " + suite() + " -j 2 --out " + out("whole"));
  ASSERT_EQ(whole.exit_code, 1) << whole.output;
  const Result a = runFollowsim("regress " + suite() + " --shard 0/2 --out " + out("shard0"));
  ASSERT_EQ(a.exit_code, 0) << a.output;  // run list s1, s2, sub/s3: shard 0/2 holds s1 and s3
  const Result b = runFollowsim("regress " + suite() + " --shard 1/2 --out " + out("shard1"));
  ASSERT_EQ(b.exit_code, 1) << b.output;
  EXPECT_EQ(readJson(dir_ / "shard0" / "summary.json")["runs"].size() +
                readJson(dir_ / "shard1" / "summary.json")["runs"].size(),
            3u);

  const Result m = runFollowsim("merge " + out("shard1") + " " + out("shard0") + " --out " + out("merged"));
  ASSERT_EQ(m.exit_code, 1) << m.output;
  const json merged = readJson(dir_ / "merged" / "summary.json");
  EXPECT_EQ(deterministic(merged), deterministic(readJson(dir_ / "whole" / "summary.json")));
  EXPECT_TRUE(merged["problems"].empty()) << merged["problems"].dump();
  for (const char* run : {"s1", "s2", "s3"}) EXPECT_TRUE(fs::exists(dir_ / "merged" / run / "timeline.csv")) << run;
  EXPECT_TRUE(fs::exists(dir_ / "merged" / "report.html"));

  // A shard left out is reported, not silently dropped.
  const Result partial = runFollowsim("merge " + out("shard1") + " --out " + out("partial"));
  EXPECT_EQ(partial.exit_code, 2) << partial.output;
  EXPECT_NE(partial.output.find("shard 0/2 is missing"), std::string::npos) << partial.output;
}

TEST_F(Regress, CompareFlagsAWorseMetricAndListsAddedAndRemovedRuns) {
  write("a.yaml", scenario("a", kPass));
  write("gone.yaml", scenario("gone", kPass));
  const Result first = runFollowsim("regress " + suite() + " -j 2 --out " + out("o1"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_EQ(first.output.find("regressed"), std::string::npos) << "no column without --compare\n" << first.output;

  // An unedited copy of the first run, and one where a's following distance never came as close.
  fs::create_directories(dir_ / "o1_same");
  fs::copy_file(dir_ / "o1" / "summary.json", dir_ / "o1_same" / "summary.json");
  json s1 = readJson(dir_ / "o1" / "summary.json");
  ASSERT_EQ(s1["runs"][0]["name"], "a");
  json& min_distance = s1["runs"][0]["metrics"]["following"]["min_distance_m"];
  ASSERT_TRUE(min_distance.is_number()) << s1.dump(2);
  const double after = min_distance.get<double>();
  min_distance = after + 0.5;
  std::ofstream(dir_ / "o1" / "summary.json") << s1.dump(2);

  fs::remove(dir_ / "suite" / "gone.yaml");
  write("new.yaml", scenario("new", kPass));
  const Result second = runFollowsim("regress " + suite() + " -j 2 --out " + out("o2") + " --compare " + out("o1"));
  ASSERT_EQ(second.exit_code, 1) << second.output;
  EXPECT_NE(second.output.find("REGRESSED following.min_distance_m"), std::string::npos) << second.output;
  EXPECT_EQ(count(second.output, "REGRESSED "), 1u) << second.output;
  EXPECT_NE(second.output.find("REGRESSED: summary.json"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("added: new"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("removed: gone"), std::string::npos) << second.output;

  const json s2 = readJson(dir_ / "o2" / "summary.json");
  ASSERT_EQ(s2.at("runs").size(), 2u) << s2.dump(2);
  EXPECT_EQ(s2["runs"][0]["name"], "a");
  EXPECT_EQ(s2["runs"][0]["status"], "passed") << "a regression is not an expectation failure";
  ASSERT_EQ(s2["runs"][0]["regressions"].size(), 1u) << s2.dump(2);
  const json& g = s2["runs"][0]["regressions"][0];
  EXPECT_EQ(g["metric"], "following.min_distance_m");
  EXPECT_DOUBLE_EQ(g["before"].get<double>(), after + 0.5);
  EXPECT_DOUBLE_EQ(g["after"].get<double>(), after);
  EXPECT_DOUBLE_EQ(g["tolerance"].get<double>(), 0.05);
  EXPECT_TRUE(s2["runs"][1]["regressions"].empty()) << "new has nothing to compare with";
  EXPECT_EQ(s2["compare"]["added"], json::array({"new"}));
  EXPECT_EQ(s2["compare"]["removed"], json::array({"gone"}));
  EXPECT_EQ(s2["compare"]["regressed_runs"], 1);
  EXPECT_NE(readFile(dir_ / "o2" / "report.html").find("regressed following.min_distance_m"), std::string::npos);

  // The same metrics: nothing regressed; a run added or removed is not a failure.
  const Result same = runFollowsim("regress " + suite() + " --out " + out("o3") + " --compare " + out("o2"));
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_EQ(same.output.find("REGRESSED"), std::string::npos) << same.output;
  const Result moved = runFollowsim("regress " + suite() + " --out " + out("o4") + " --compare " + out("o1_same"));
  EXPECT_EQ(moved.exit_code, 0) << moved.output;
  EXPECT_NE(moved.output.find("removed: gone"), std::string::npos) << moved.output;

  // No summary.json to compare with is bad input.
  const Result missing = runFollowsim("regress " + suite() + " --out " + out("o5") + " --compare " + out("nope"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("--compare"), std::string::npos) << missing.output;
}

TEST_F(Regress, TimeoutKillsTheRunAndReportsIt) {
  write("long.yaml", scenario("long", kPass, 600));
  const fs::path junit = dir_ / "junit.xml";
  const Result r = runFollowsim("regress " + suite() + " --timeout 1 --out " + out("o") + " --junit " + junit.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const json s = readJson(dir_ / "o" / "summary.json");
  ASSERT_EQ(s.at("runs").size(), 1u);
  EXPECT_EQ(s["runs"][0]["status"], "timeout");
  EXPECT_LT(s["runs"][0]["wall_s"].get<double>(), 30) << "the run was not killed on time";
  EXPECT_NE(readFile(junit).find("<error type=\"timeout\""), std::string::npos) << readFile(junit);
}

TEST_F(Regress, ListShowsTheShardOfTheSortedRunList) {
  for (const char* f : {"b.yaml", "a.yaml", "sub/c.yaml", "sub/notes.txt", "d.yml"}) write(f, "name: x\n");
  const Result all = runFollowsim("regress " + suite() + " --list");
  ASSERT_EQ(all.exit_code, 0) << all.output;
  const std::string s = suite();
  EXPECT_EQ(all.output, "0 a " + s + "/a.yaml\n1 b " + s + "/b.yaml\n2 d " + s + "/d.yml\n3 c " + s + "/sub/c.yaml\n");
  const Result shard = runFollowsim("regress " + suite() + " --list --shard 1/3");
  ASSERT_EQ(shard.exit_code, 0) << shard.output;
  EXPECT_EQ(shard.output, "1 b " + s + "/b.yaml\n");
}

TEST_F(Regress, BadShardAndMissingPathAreBadInput) {
  write("a.yaml", "name: a\n");
  for (const char* shard : {"2/2", "1", "-1/3", "0/0", "a/b"}) {
    const Result r = runFollowsim("regress " + suite() + " --list --shard " + shard);
    EXPECT_EQ(r.exit_code, 2) << shard << "\n" << r.output;
    EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  }
  const Result r = runFollowsim("regress " + (dir_ / "nope").string() + " --list");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nope"), std::string::npos) << r.output;
}

// The short oracle scenario swept over 2 seeds x 2 walking speeds: four runs from one file.
std::string sweepScenario(const std::string& name) {
  return scenario(name, kPass) + "sweep:\n  seed: [1, 2]\n  speed_scale: [0.5, 1.5]\n";
}

const char* const kWalkVariants[] = {"walk@seed=1,speed_scale=0.5", "walk@seed=1,speed_scale=1.5",
                                     "walk@seed=2,speed_scale=0.5", "walk@seed=2,speed_scale=1.5"};

class RegressSweep : public Regress {};

TEST_F(RegressSweep, SweepFileGivesOneRunPerVariantWithItsParameters) {
  write("a.yaml", scenario("a", kPass));
  write("walk.yaml", sweepScenario("walk"));
  const fs::path junit = dir_ / "junit.xml";
  const Result r = runFollowsim("regress " + suite() + " -j 2 --out " + out("o") + " --junit " + junit.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(count(readFile(junit), "<testcase classname=\"followsim.regress.walk\" name=\"walk@"), 4u) << readFile(junit);
  const json s = readJson(dir_ / "o" / "summary.json");
  ASSERT_EQ(s.at("runs").size(), 5u) << s.dump(2);
  EXPECT_EQ(s["total_runs"], 5);
  EXPECT_EQ(s["runs"][0]["name"], "a");
  EXPECT_TRUE(s["runs"][0]["sweep"].is_null());
  for (int i = 0; i < 4; ++i) {
    const json& run = s["runs"][i + 1];
    EXPECT_EQ(run["name"], kWalkVariants[i]);
    EXPECT_EQ(run["status"], "passed");
    EXPECT_EQ(run["variant"], std::string(kWalkVariants[i]).substr(5));
    EXPECT_EQ(run["sweep"], json({{"seed", i < 2 ? 1 : 2}, {"speed_scale", i % 2 ? 1.5 : 0.5}})) << run.dump(2);
    // The child run got the variant: its own metrics.json says which, under the run's own folder.
    const json m = readJson(dir_ / "o" / kWalkVariants[i] / "metrics.json");
    EXPECT_EQ(m["scenario"], kWalkVariants[i]);
    EXPECT_EQ(m["seed"], i < 2 ? 1 : 2);
    EXPECT_EQ(m["sweep"], run["sweep"]);
  }
  // The target walking three times as fast leaves the robot further behind.
  EXPECT_GT(s["runs"][2]["metrics"]["following"]["mean_distance_m"].get<double>(),
            s["runs"][1]["metrics"]["following"]["mean_distance_m"].get<double>() + 0.1);
  // Grouped in the table and the report, with a pass count per sweep and the values per row.
  EXPECT_NE(r.output.find("walk.yaml (sweep): 4 of 4 passed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\n  seed=2,speed_scale=0.5 "), std::string::npos) << r.output;
  const std::string report = readFile(dir_ / "o" / "report.html");
  EXPECT_EQ(count(report, "<tr class=\"group\">"), 1u);
  EXPECT_NE(report.find("4 of 4 passed"), std::string::npos);
  EXPECT_NE(report.find("sweep parameters: seed = 2, speed_scale = 1.5"), std::string::npos);
  EXPECT_NE(report.find("<span class=\"variant\">seed=1,speed_scale=0.5</span>"), std::string::npos);
  EXPECT_EQ(count(report, "<section id="), 5u);
}

TEST_F(RegressSweep, ShardsOverASweepFileHoldEveryVariantOnce) {
  write("a.yaml", scenario("a", kPass));
  write("walk.yaml", sweepScenario("walk"));
  write("z.yaml", scenario("z", kPass));
  const Result all = runFollowsim("regress " + suite() + " --list");
  ASSERT_EQ(all.exit_code, 0) << all.output;
  const std::string s = suite();
  std::string expected = "0 a " + s + "/a.yaml\n";
  for (int i = 0; i < 4; ++i) expected += std::to_string(i + 1) + " " + kWalkVariants[i] + " " + s + "/walk.yaml\n";
  expected += "5 z " + s + "/z.yaml\n";
  EXPECT_EQ(all.output, expected);
  std::multiset<std::string> seen;
  for (int shard = 0; shard < 4; ++shard) {
    const Result r = runFollowsim("regress " + suite() + " --list --shard " + std::to_string(shard) + "/4");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::istringstream lines(r.output);
    for (std::string line; std::getline(lines, line);) seen.insert(line);
  }
  std::multiset<std::string> want;
  std::istringstream lines(expected);
  for (std::string line; std::getline(lines, line);) want.insert(line);
  EXPECT_EQ(seen, want) << "every run of the expanded list in exactly one shard";
}

TEST_F(RegressSweep, RunOnASweepFileRunsTheVariantAsked) {
  const fs::path file = write("walk.yaml", sweepScenario("walk"));
  const Result list = runFollowsim("run " + file.string() + " --list-variants");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  std::string expected;
  for (int i = 0; i < 4; ++i) expected += std::to_string(i) + " " + kWalkVariants[i] + "\n";
  EXPECT_EQ(list.output, expected);

  const Result picked = runFollowsim("run " + file.string() + " --variant seed=2,speed_scale=0.5 --out " + out("o"));
  ASSERT_EQ(picked.exit_code, 0) << picked.output;
  EXPECT_EQ(picked.output.find("note:"), std::string::npos) << picked.output;
  const json m = readJson(dir_ / "o" / "metrics.json");
  EXPECT_EQ(m["scenario"], "walk@seed=2,speed_scale=0.5");
  EXPECT_EQ(m["seed"], 2);
  EXPECT_EQ(m["sweep"], json({{"seed", 2}, {"speed_scale", 0.5}}));

  // By full name and by index too; a name that is not there lists those that are.
  const Result by_index = runFollowsim("run " + file.string() + " --variant 3 --out " + out("o3"));
  ASSERT_EQ(by_index.exit_code, 0) << by_index.output;
  EXPECT_EQ(readJson(dir_ / "o3" / "metrics.json")["scenario"], kWalkVariants[3]);
  const Result bad = runFollowsim("run " + file.string() + " --variant seed=9 --out " + out("o4"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("no variant 'seed=9'"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("1 seed=1,speed_scale=1.5"), std::string::npos) << bad.output;

  // Without --variant: the first, and a note saying so.
  const Result first = runFollowsim("run " + file.string() + " --out " + out("o1"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("is a sweep of 4 runs; running the first, walk@seed=1,speed_scale=0.5"),
            std::string::npos)
      << first.output;
  EXPECT_EQ(readJson(dir_ / "o1" / "metrics.json")["scenario"], kWalkVariants[0]);
}

TEST_F(RegressSweep, SnapshotTakesTheVariantAsked) {
  const fs::path file = write("walk.yaml", sweepScenario("walk"));
  // seed=1 at speed 0.5 and 1.5: the target is further along its path in the faster one.
  ASSERT_EQ(runFollowsim("snapshot " + file.string() + " --at 1.5 --out " + out("slow")).exit_code, 0);
  const Result fast = runFollowsim("snapshot " + file.string() + " --at 1.5 --variant 1 --out " + out("fast"));
  ASSERT_EQ(fast.exit_code, 0) << fast.output;
  EXPECT_NE(fast.output.find(kWalkVariants[1]), std::string::npos) << fast.output;
  const auto from_origin = [&](const char* which) {
    const json labels = readJson(dir_ / which / "labels.json");
    const json& p = labels["people"][0]["pelvis_world_m"];
    return std::hypot(p[0].get<double>(), p[1].get<double>());
  };
  EXPECT_GT(std::abs(from_origin("fast") - from_origin("slow")), 0.5);
  const Result bad = runFollowsim("snapshot " + file.string() + " --at 1.5 --variant 9 --out " + out("bad"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("no variant '9'"), std::string::npos) << bad.output;
}

class RegressThumbnails : public Regress {};

// The oracle loses the target while the pillar hides it: the report shows that moment, and the
// reacquisition, as embedded JPEG thumbnails next to the start and the closest approach.
TEST_F(RegressThumbnails, ReportShowsTheTargetLostBehindThePillar) {
  const fs::path pillar = fs::path(FOLLOWSIM_SOURCE_DIR) / "scenarios" / "hall_pillar_occlusion.yaml";
  const Result r = runFollowsim("regress " + pillar.string() + " --out " + out("o"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> thumbs;
  for (const auto& e : fs::directory_iterator(dir_ / "o" / "hall_pillar_occlusion" / "thumbs"))
    thumbs.push_back(e.path().filename().string());
  std::sort(thumbs.begin(), thumbs.end());
  auto with = [&](const std::string& reason) {
    return std::count_if(thumbs.begin(), thumbs.end(),
                         [&](const std::string& f) { return f.ends_with("_" + reason + ".jpg"); });
  };
  ASSERT_FALSE(thumbs.empty());
  EXPECT_EQ(with("start"), 1) << ::testing::PrintToString(thumbs);
  EXPECT_EQ(with("lost"), 1) << ::testing::PrintToString(thumbs);
  EXPECT_EQ(with("reacquired"), 1) << ::testing::PrintToString(thumbs);
  EXPECT_EQ(with("closest"), 1) << ::testing::PrintToString(thumbs);
  EXPECT_LE(thumbs.size(), 8u);
  EXPECT_TRUE(thumbs.front().ends_with("_start.jpg")) << "names sort in time order";

  const std::string report = readFile(dir_ / "o" / "report.html");
  EXPECT_EQ(count(report, "src=\"data:image/jpeg;base64,"), thumbs.size());
  EXPECT_EQ(count(report, "<figcaption>lost, "), 1u) << "one thumbnail of the loss, captioned with its time";
}

}  // namespace
