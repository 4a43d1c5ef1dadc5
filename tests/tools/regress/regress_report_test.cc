// The HTML report (tools/regress/regress_report.h) over run folders written by the test through the
// timeline.csv owner (scenarios/results/timeline_file.h), and base64 against RFC 4648.

#include "tools/regress/regress_report.h"

#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenarios/results/timeline_file.h"
#include "tests/tools/regress/regress_test_dir.h"

namespace {

namespace fs = std::filesystem;
using followsim::test::countOf;
using followsim::test::readText;
using followsim::test::TestDir;
using followsim::test::writeText;
using followsim::tools::RunOutcome;
using followsim::tools::RunStatus;
using followsim::tools::Summary;
using nlohmann::json;

// Eight ticks at 10 Hz of a robot 2 m behind a target walking along x; the target is fully
// occluded on the last two.
void writeTimeline(const fs::path& run_dir) {
  std::string csv = followsim::timelineHeader();
  for (int i = 0; i < 8; ++i) {
    followsim::TimelineRow row;
    row.t_s = 0.1 * i;
    row.robot_x_m = 0.2 * i;
    row.target_x_m = 2 + 0.2 * i;
    row.target_y_m = 0.5;
    row.target_distance_m = 2 + 0.01 * i;
    row.target_visible = i >= 6 ? 0 : 1;
    row.tracker_ran = true;
    row.est_seen = i < 6;
    row.est_state = "tracking";
    row.follower_mode = "follow";
    csv += followsim::timelineLine(row);
  }
  writeText(run_dir / "timeline.csv", csv);
}

RunOutcome outcome(const std::string& name, RunStatus status, const std::string& file = "") {
  RunOutcome r;
  r.name = name;
  r.scenario_file = file.empty() ? "suite/" + name + ".yaml" : file;
  r.status = status;
  r.exit_code = status == RunStatus::kPassed ? 0 : status == RunStatus::kFailed ? 1 : -1;
  r.follow_distance_m = 2.0;
  r.settle_s = 0.2;
  r.metrics = {{"following", {{"mean_distance_m", 2.03}}}, {"tracking", {{"losses", json::array()}}}};
  return r;
}

// The text of run `name`'s section of the report, or empty.
std::string section(const std::string& html, const std::string& name) {
  const size_t begin = html.find("<section id=\"" + name + "\">");
  if (begin == std::string::npos) return {};
  return html.substr(begin, html.find("</section>", begin) - begin);
}

// The attribute values of every `attribute="..."` in `html`.
std::vector<std::string> attributeValues(const std::string& html, const std::string& attribute) {
  std::vector<std::string> out;
  const std::string key = " " + attribute + "=\"";
  for (size_t pos = html.find(key); pos != std::string::npos; pos = html.find(key, pos + 1)) {
    const size_t from = pos + key.size();
    out.push_back(html.substr(from, html.find('"', from) - from));
  }
  return out;
}

class RegressReport : public ::testing::Test {
 protected:
  // alpha passed (a loss, an occlusion, a precision curve and a thumbnail); beta failed; the two
  // runs of a sweep; gamma passed without timeline.csv; delta crashed without one; epsilon has a
  // timeline.csv that is not one.
  void SetUp() override {
    RunOutcome alpha = outcome("alpha", RunStatus::kPassed);
    alpha.metrics["tracking"]["losses"] = json::array({{{"start_s", 0.2}, {"ticks", 3}, {"duration_s", 0.2}}});
    writeTimeline(dir_ / "alpha");
    writeText(dir_ / "alpha" / "precision.png", "foobar");
    writeText(dir_ / "alpha" / "thumbs" / "00002_lost.jpg", "fo");
    alpha.metrics["safety"] = {
        {"collisions", 2}, {"robot_caused_collisions", 1}, {"person_caused_collisions", 1},
        {"min_person_distance_m", 0.41}, {"min_bystander_distance_m", 0.52}, {"intimate_space_s", 0.3},
        {"personal_space_s", 2.5},
        {"collision_events",
         json::array({{{"start_s", 1.5}, {"duration_s", 0.2}, {"cause", "robot"}, {"people", json::array()},
                       {"static_geometry", true}, {"robot_approach_mps", nullptr}, {"person_approach_mps", nullptr}},
                      {{"start_s", 4.25}, {"duration_s", 0.1}, {"cause", "person"}, {"people", {"walker <b>"}},
                       {"static_geometry", false}, {"robot_approach_mps", -0.05}, {"person_approach_mps", 1.2}}})}};
    alpha.metrics["following"]["robot_path_length_m"] = 12.5;
    alpha.metrics["following"]["target_path_length_m"] = 10.0;
    alpha.metrics["following"]["path_length_ratio"] = 1.25;

    RunOutcome beta = outcome("beta", RunStatus::kFailed);
    beta.expectations = json::array(
        {{{"key", "tracking.precision_50px_min"}, {"value", 0.812}, {"bound", 0.95}, {"passed", false}, {"note", ""}}});
    writeTimeline(dir_ / "beta");

    RunOutcome v1 = outcome("grid@seed=1,speed_scale=1.2", RunStatus::kPassed, "suite/grid.yaml");
    v1.variant = "seed=1,speed_scale=1.2";
    v1.sweep = {{"seed", 1}, {"speed_scale", 1.2}};
    RunOutcome v2 = outcome("grid@seed=2,speed_scale=1.2", RunStatus::kFailed, "suite/grid.yaml");
    v2.variant = "seed=2,speed_scale=1.2";
    v2.sweep = {{"seed", 2}, {"speed_scale", 1.2}};
    writeTimeline(dir_ / v1.name);
    writeTimeline(dir_ / v2.name);

    RunOutcome gamma = outcome("gamma", RunStatus::kPassed);
    fs::create_directories(dir_ / "gamma");

    RunOutcome delta = outcome("delta", RunStatus::kCrashed);
    delta.metrics = nullptr;
    delta.signal = SIGSEGV;
    delta.message = "crashed: signal 11 (Segmentation fault)";
    writeText(dir_ / "delta" / "log.txt", "starting\nboom <here> & there\n");

    RunOutcome epsilon = outcome("epsilon", RunStatus::kPassed);
    writeText(dir_ / "epsilon" / "timeline.csv", "time,x\n0,1\n");

    summary_.runs = {alpha, beta, v1, v2, gamma, delta, epsilon};
    for (size_t i = 0; i < summary_.runs.size(); ++i) summary_.runs[i].index = static_cast<int>(i);
    summary_.total_runs = static_cast<int>(summary_.runs.size());
    followsim::tools::writeReport(summary_, dir_.path());
    ASSERT_TRUE(fs::is_regular_file(dir_ / "report.html"));
    html_ = readText(dir_ / "report.html");
  }

  TestDir dir_;
  Summary summary_;
  std::string html_;
};

TEST_F(RegressReport, HasASectionPerRunAndPlotsForEachTimeline) {
  EXPECT_TRUE(html_.starts_with("<!DOCTYPE html>")) << html_.substr(0, 200);
  EXPECT_TRUE(html_.ends_with("</body></html>\n"));
  for (const RunOutcome& r : summary_.runs) {
    EXPECT_FALSE(section(html_, r.name).empty()) << r.name;
    EXPECT_NE(html_.find("<a href=\"#" + r.name + "\">"), std::string::npos) << "overview row for " << r.name;
  }
  // A distance plot and a map for each of the four runs with a timeline; none for the others.
  EXPECT_EQ(countOf(html_, "<svg"), 8u);
  for (const char* name : {"alpha", "beta", "grid@seed=1,speed_scale=1.2", "grid@seed=2,speed_scale=1.2"})
    EXPECT_EQ(countOf(section(html_, name), "<svg"), 2u) << name;
  for (const char* name : {"gamma", "delta", "epsilon"}) EXPECT_EQ(countOf(section(html_, name), "<svg"), 0u) << name;
}

TEST_F(RegressReport, NeedsNothingFromTheNetwork) {
  EXPECT_EQ(countOf(html_, "https://"), 0u);
  // The only http:// is the SVG namespace name, which is never fetched.
  EXPECT_EQ(countOf(html_, "http://"), countOf(html_, "xmlns=\"http://www.w3.org/2000/svg\""));
  const std::vector<std::string> src = attributeValues(html_, "src");
  EXPECT_EQ(src.size(), 2u) << "the precision curve and the thumbnail";
  for (const std::string& v : src) EXPECT_TRUE(v.starts_with("data:")) << v;
  for (const std::string& v : attributeValues(html_, "href")) {
    EXPECT_FALSE(v.starts_with("http") || v.starts_with("//")) << v;
    EXPECT_FALSE(v.empty());
  }
  EXPECT_EQ(countOf(html_, "<script"), 0u);
  EXPECT_EQ(countOf(html_, "<link"), 0u);
}

TEST_F(RegressReport, EmbedsTheRunsImagesAsBase64) {
  const std::string alpha = section(html_, "alpha");
  EXPECT_NE(alpha.find("src=\"data:image/png;base64,Zm9vYmFy\""), std::string::npos) << alpha;  // "foobar"
  EXPECT_NE(alpha.find("no success.png"), std::string::npos) << alpha;
  // thumbs/00002_lost.jpg ("fo"), captioned by its reason and the time of tick 2.
  EXPECT_NE(alpha.find("src=\"data:image/jpeg;base64,Zm8=\"/><figcaption>lost, 0.2 s</figcaption>"),
            std::string::npos)
      << alpha;
}

TEST_F(RegressReport, MarksLossAndOcclusionTicksOnTheMap) {
  const std::string alpha = section(html_, "alpha");
  // The loss 0.2 .. 0.4 s covers ticks 0.2, 0.3 and 0.4; the occlusion the last two, 0.6 and 0.7.
  EXPECT_EQ(countOf(alpha, "r=\"2.5\" fill=\"#e33\""), 3u) << alpha;
  EXPECT_EQ(countOf(alpha, "r=\"2.5\" fill=\"#777\""), 2u) << alpha;
  EXPECT_EQ(countOf(alpha, "fill=\"#e33\" opacity=\"0.25\""), 1u) << "the loss on the distance plot\n" << alpha;
  EXPECT_EQ(countOf(alpha, "fill=\"#bbb\" opacity=\"0.5\""), 1u) << "the occlusion on the distance plot\n" << alpha;
  EXPECT_EQ(countOf(section(html_, "beta"), "r=\"2.5\" fill=\"#e33\""), 0u);
}

TEST_F(RegressReport, RunWithoutAReadableTimelineGetsANote) {
  EXPECT_NE(section(html_, "gamma").find("<p class=\"note\">no timeline.csv</p>"), std::string::npos);
  EXPECT_NE(section(html_, "epsilon").find("<p class=\"note\">no timeline.csv</p>"), std::string::npos);
  EXPECT_EQ(countOf(html_, "no timeline.csv"), 2u) << "a crashed run shows its log instead";
  const std::string delta = section(html_, "delta");
  EXPECT_NE(delta.find("<p class=\"fail\">crashed: signal 11 (Segmentation fault)</p>"), std::string::npos) << delta;
  EXPECT_NE(delta.find("<pre>starting\nboom &lt;here&gt; &amp; there\n</pre>"), std::string::npos) << delta;
}

TEST_F(RegressReport, ListsFailedExpectationsAndGroupsTheSweep) {
  EXPECT_NE(section(html_, "beta").find("<li class=\"fail\">tracking.precision_50px_min = 0.812, bound &gt;= 0.95</li>"),
            std::string::npos)
      << section(html_, "beta");
  EXPECT_NE(html_.find("<tr class=\"group\"><td colspan=\"14\">suite/grid.yaml (sweep): <span class=\"fail\">1 of 2 "
                       "passed</span></td></tr>"),
            std::string::npos)
      << html_;
  EXPECT_EQ(countOf(html_, "(sweep)"), 1u);
  EXPECT_NE(section(html_, "grid@seed=2,speed_scale=1.2").find("<p>sweep parameters: seed = 2, speed_scale = 1.2</p>"),
            std::string::npos);
  EXPECT_NE(html_.find("<p>7 runs (all runs): <span class=\"pass\">4 passed</span>, <span class=\"fail\">2 "
                       "failed</span>, 1 did not finish.</p>"),
            std::string::npos)
      << html_.substr(0, 3000);
}

TEST_F(RegressReport, ShowsSafetyFiguresAndEachCollisionWithItsCause) {
  // The overview: a header per column, and alpha's safety cells after its collisions.
  for (const char* title : {"<th>robot-caused</th>", "<th>nearest bystander m</th>", "<th>intimate space s</th>",
                            "<th>personal space s</th>", "<th>path ratio</th>"})
    EXPECT_EQ(countOf(html_, title), 1u) << title;
  EXPECT_NE(html_.find("<td>2</td><td>1</td><td>0.52</td><td>0.30</td><td>2.50</td><td>1.25</td></tr>"),
            std::string::npos)
      << html_.substr(0, 6000);
  const std::string alpha = section(html_, "alpha");
  EXPECT_NE(alpha.find("Safety: 2 collisions (1 robot-caused, 1 person-caused); nearest person 0.41 m, nearest "
                       "bystander 0.52 m; 0.30 s in a bystander's intimate space (&lt; 0.45 m), 2.50 s in personal "
                       "space (&lt; 1.2 m). Path: robot 12.50 m, target 10.00 m, ratio 1.25."),
            std::string::npos)
      << alpha;
  EXPECT_NE(alpha.find("<li class=\"fail\">1.50 s, for 0.20 s: robot-caused, with static geometry</li>"),
            std::string::npos)
      << alpha;
  EXPECT_NE(alpha.find("<li class=\"note\">4.25 s, for 0.10 s: person-caused, with walker &lt;b&gt; (approach: "
                       "robot -0.05 m/s, person 1.20 m/s)</li>"),
            std::string::npos)
      << alpha;
  // A run without a safety group (an older metrics.json) gets no safety paragraph; only alpha has
  // collisions to list.
  const std::string gamma = section(html_, "gamma");
  EXPECT_EQ(gamma.find("Safety:"), std::string::npos) << gamma;
  EXPECT_EQ(countOf(html_, "class=\"collisions\""), 1u);
}

TEST(RegressReportWrite, UnwritableFolderThrowsNamingTheFile) {
  const TestDir dir;
  const fs::path missing = dir / "no_such_folder";
  try {
    followsim::tools::writeReport(Summary{}, missing);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((missing / "report.html").string()), std::string::npos) << e.what();
  }
}

TEST(RegressBase64, MatchesTheTestVectorsOfRfc4648) {
  // RFC 4648, section 10.
  EXPECT_EQ(followsim::tools::base64(""), "");
  EXPECT_EQ(followsim::tools::base64("f"), "Zg==");
  EXPECT_EQ(followsim::tools::base64("fo"), "Zm8=");
  EXPECT_EQ(followsim::tools::base64("foo"), "Zm9v");
  EXPECT_EQ(followsim::tools::base64("foob"), "Zm9vYg==");
  EXPECT_EQ(followsim::tools::base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(followsim::tools::base64("foobar"), "Zm9vYmFy");
}

TEST(RegressBase64, EncodesHighAndZeroBytesWithTheLastTwoLetters) {
  // 0xFF 0xFE 0x00 = 111111 111111 111000 000000; 0xFB 0xFF = 111110 111111 1111(00).
  EXPECT_EQ(followsim::tools::base64(std::string("\xff\xfe\x00", 3)), "//4A");
  EXPECT_EQ(followsim::tools::base64("\xfb\xff"), "+/8=");
  EXPECT_EQ(followsim::tools::base64(std::string(3, '\0')), "AAAA");
}

}  // namespace
