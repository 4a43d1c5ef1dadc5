// The terminal table and the JUnit XML of a regression (tools/regress/regress_summary.h), on a
// summary with every kind of run and logs written by the test.

#include "tools/regress/regress_summary.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/tools/regress/regress_sample.h"
#include "tests/tools/regress/regress_test_dir.h"

namespace {

namespace fs = std::filesystem;
using followsim::test::countOf;
using followsim::test::sampleSummary;
using followsim::test::TestDir;
using followsim::test::writeText;
using followsim::tools::Summary;

// "line 1\n" ... "line n\n".
std::string numberedLines(int n) {
  std::string s;
  for (int i = 1; i <= n; ++i) s += "line " + std::to_string(i) + "\n";
  return s;
}

// The whole line of `text` that starts with `prefix`, or empty.
std::string lineStartingWith(const std::string& text, const std::string& prefix) {
  const std::string t = "\n" + text;
  const size_t at = t.find("\n" + prefix);
  if (at == std::string::npos) return {};
  return t.substr(at + 1, t.find('\n', at + 1) - at - 1);
}

// The sample summary, with logs for two of its broken runs under the test folder (slow has none:
// its tail is empty, not an error).
class RegressOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    writeText(dir_ / "segv" / "log.txt", numberedLines(45));
    writeText(dir_ / "broken" / "log.txt", "$ followsim run suite/broken.yaml\nbroken.yaml:3: a < b & c\x01\n");
  }
  TestDir dir_;
  Summary summary_ = sampleSummary();
};

class RegressTable : public RegressOutput {};

TEST_F(RegressTable, FailedRunListsEachFailedExpectationWithValueAndBound) {
  const std::string t = followsim::tools::formatTable(summary_, dir_.path());
  const std::string row = lineStartingWith(t, "plain_fail ");
  ASSERT_FALSE(row.empty()) << t;
  EXPECT_NE(row.find("FAIL"), std::string::npos) << t;
  const size_t at = t.find(row);
  ASSERT_NE(at, std::string::npos) << t;
  const std::string under = t.substr(at + row.size() + 1);
  EXPECT_TRUE(under.starts_with("    FAIL tracking.precision_50px_min = 0.812, bound >= 0.95\n"
                                "    FAIL following.rms_error_m_max = 0.61, bound <= 0.4\n"))
      << t;
  EXPECT_EQ(countOf(t, "FAIL safety.collisions_max"), 0u) << "a passed expectation is not listed\n" << t;
}

TEST_F(RegressTable, PassedRowShowsItsMetrics) {
  const std::string t = followsim::tools::formatTable(summary_, dir_.path());
  const std::string row = lineStartingWith(t, "plain_pass ");
  ASSERT_FALSE(row.empty()) << t;
  for (const char* cell : {"PASS", "2.10", "0.125", "0.970", "0.800", "0.40"})
    EXPECT_NE(row.find(cell), std::string::npos) << cell << " in: " << row;
  const std::string broken = lineStartingWith(t, "broken ");
  EXPECT_NE(broken.find("ERROR"), std::string::npos) << broken;
  EXPECT_NE(broken.find("n/a"), std::string::npos) << "no metrics\n" << broken;
  EXPECT_NE(lineStartingWith(t, "segv ").find("CRASHED"), std::string::npos) << t;
  EXPECT_NE(lineStartingWith(t, "slow ").find("TIMEOUT"), std::string::npos) << t;
}

TEST_F(RegressTable, SafetyColumnsShowRobotCausedCollisionsNearestBystanderAndPathRatio) {
  summary_.runs[0].metrics["safety"]["robot_caused_collisions"] = 3;
  summary_.runs[0].metrics["safety"]["min_bystander_distance_m"] = 0.734;
  summary_.runs[0].metrics["following"]["path_length_ratio"] = 1.087;
  const std::string t = followsim::tools::formatTable(summary_, dir_.path());
  const std::string header = t.substr(0, t.find('\n'));
  const size_t coll = header.find("coll"), robot = header.find("robot coll"), bystander = header.find("bystander m"),
               path = header.find("path x"), wall = header.find("wall s");
  ASSERT_NE(robot, std::string::npos) << header;
  ASSERT_NE(bystander, std::string::npos) << header;
  ASSERT_NE(path, std::string::npos) << header;
  EXPECT_LT(coll, robot) << header;
  EXPECT_LT(robot, bystander) << header;
  EXPECT_LT(bystander, path) << header;
  EXPECT_LT(path, wall) << header;
  // Right-aligned cells end under the end of their title.
  const std::string row = lineStartingWith(t, "plain_pass ");
  auto endsUnder = [&](const std::string& cell, size_t title_at, const std::string& title) {
    const size_t end = title_at + title.size();
    return end >= cell.size() && row.compare(end - cell.size(), cell.size(), cell) == 0;
  };
  EXPECT_TRUE(endsUnder("3", robot, "robot coll")) << header << "\n" << row;
  EXPECT_TRUE(endsUnder("0.73", bystander, "bystander m")) << header << "\n" << row;
  EXPECT_TRUE(endsUnder("1.09", path, "path x")) << header << "\n" << row;
  // A run without them (an older metrics.json) shows n/a there.
  const std::string fail = lineStartingWith(t, "plain_fail ");
  EXPECT_EQ(fail.compare(path + 6 - 3, 3, "n/a"), 0) << header << "\n" << fail;
}

TEST_F(RegressTable, CrashedRunShowsWhyAndTheLastFiveLinesOfItsLog) {
  const std::string t = followsim::tools::formatTable(summary_, dir_.path());
  const std::string log = (dir_ / "segv" / "log.txt").string();
  const std::string expected = "    crashed: signal 11 (Segmentation fault); log: " + log + "\n"
                               "    | line 41\n    | line 42\n    | line 43\n    | line 44\n    | line 45\n";
  EXPECT_NE(t.find(expected), std::string::npos) << t;
  EXPECT_EQ(countOf(t, "| line 40"), 0u) << t;
  EXPECT_NE(t.find("    timed out: ran past its 1 s limit and was killed; log: " + (dir_ / "slow" / "log.txt").string() +
                   "\n"),
            std::string::npos)
      << t;
}

TEST_F(RegressTable, SweepRunsComeUnderAHeaderWithTheirPassCount) {
  const std::string t = followsim::tools::formatTable(summary_, dir_.path());
  const size_t header = t.find("\nsuite/grid.yaml (sweep): 1 of 2 passed\n");
  ASSERT_NE(header, std::string::npos) << t;
  EXPECT_EQ(countOf(t, "(sweep)"), 1u) << t;
  const size_t v1 = t.find("\n  seed=1,speed_scale=1.2 ");
  const size_t v2 = t.find("\n  seed=2,speed_scale=1.2 ");
  EXPECT_LT(t.find("\nplain_fail "), header) << t;
  EXPECT_LT(header, v1) << t;
  EXPECT_LT(v1, v2) << t;
  EXPECT_LT(v2, t.find("\nbroken ")) << t;
  EXPECT_EQ(countOf(t.substr(0, t.find("\nadded: ")), "grid@"), 0u) << "variant rows are named by their parameters\n" << t;
}

TEST_F(RegressTable, CompareAddsTheRegressedColumnAndListsRegressionsAddedAndRemoved) {
  const std::string t = followsim::tools::formatTable(summary_, dir_.path());
  EXPECT_NE(t.substr(0, t.find('\n')).find("regressed"), std::string::npos) << t;
  EXPECT_NE(t.find("\n    REGRESSED tracking.auc: 0.71 -> 0.65 (tolerance 0.01)\n"), std::string::npos) << t;
  EXPECT_NE(t.find("\nadded: grid@seed=2,speed_scale=1.2 (not in /tmp/earlier)\n"), std::string::npos) << t;
  EXPECT_NE(t.find("\nremoved: old_run (in /tmp/earlier, not run now)\n"), std::string::npos) << t;
  EXPECT_NE(t.find("\ncompared with /tmp/earlier: 1 runs regressed, 1 added, 1 removed\n"), std::string::npos) << t;
  EXPECT_NE(t.find("\nproblem: shard 2/3 is missing\n"), std::string::npos) << t;
  EXPECT_TRUE(t.ends_with("\n7 runs: 2 passed, 2 failed an expectation, 3 did not finish (error, crash or timeout)\n"))
      << t;

  Summary plain = summary_;
  plain.compared_with.clear();
  const std::string u = followsim::tools::formatTable(plain, dir_.path());
  EXPECT_EQ(countOf(u, "regressed"), 0u) << "no column or totals without --compare\n" << u;
  EXPECT_EQ(countOf(u, "added:"), 0u) << u;
}

TEST(RegressLogTail, KeepsTheLastLinesAndTheLastStateOfAProgressLine) {
  const TestDir dir;
  writeText(dir / "log.txt", "one\ntwo\n[##..] 10%\r[####] 100%\nfour\n");
  EXPECT_EQ(followsim::tools::logTail(dir / "log.txt", 2), "[####] 100%\nfour\n");
  EXPECT_EQ(followsim::tools::logTail(dir / "log.txt", 10), "one\ntwo\n[####] 100%\nfour\n");
  EXPECT_EQ(followsim::tools::logTail(dir / "missing.txt", 5), "");
}

class RegressJunit : public RegressOutput {};

TEST_F(RegressJunit, CountsTestsFailuresAndErrorsIncludingMissingShards) {
  const std::string x = followsim::tools::junitXml(summary_, dir_.path());
  EXPECT_TRUE(x.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")) << x;
  // 7 runs + 1 problem; 2 failed; 3 broken + 1 problem.
  EXPECT_NE(x.find("<testsuites name=\"followsim regress\" tests=\"8\" failures=\"2\" errors=\"4\""),
            std::string::npos)
      << x;
  EXPECT_EQ(countOf(x, "<testcase "), 8u) << x;
  EXPECT_EQ(countOf(x, "<failure "), 2u) << x;
  EXPECT_EQ(countOf(x, "<error "), 4u) << x;
  EXPECT_EQ(countOf(x, "</testcase>"), 6u) << "the two passed runs are self-closed\n" << x;
  EXPECT_NE(x.find("<testcase classname=\"followsim.regress\" name=\"plain_pass\" file=\"suite/plain_pass.yaml\" "
                   "time=\"3.250\"/>"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<testcase classname=\"followsim.regress\" name=\"merge\">\n"
                   "      <error type=\"missing\" message=\"shard 2/3 is missing\"/>"),
            std::string::npos)
      << x;
}

TEST_F(RegressJunit, SweepRunsAreClassedByTheirFileStem) {
  const std::string x = followsim::tools::junitXml(summary_, dir_.path());
  EXPECT_NE(x.find("<testcase classname=\"followsim.regress.grid\" name=\"grid@seed=1,speed_scale=1.2\""),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<testcase classname=\"followsim.regress.grid\" name=\"grid@seed=2,speed_scale=1.2\""),
            std::string::npos)
      << x;
  EXPECT_EQ(countOf(x, "classname=\"followsim.regress.grid\""), 2u) << x;
  EXPECT_EQ(countOf(x, "classname=\"followsim.regress\""), 6u) << x;
}

TEST_F(RegressJunit, FailedExpectationIsAFailureListingEveryFailedOneEscaped) {
  const std::string x = followsim::tools::junitXml(summary_, dir_.path());
  const std::string failure =
      "<failure type=\"expectation\" message=\"tracking.precision_50px_min = 0.812, bound &gt;= 0.95; "
      "following.rms_error_m_max = 0.61, bound &lt;= 0.4\">tracking.precision_50px_min = 0.812, bound &gt;= 0.95\n"
      "following.rms_error_m_max = 0.61, bound &lt;= 0.4\n</failure>";
  const size_t at = x.find("name=\"plain_fail\"");
  ASSERT_NE(at, std::string::npos) << x;
  EXPECT_EQ(x.find(failure, at), x.find("<failure", at)) << x;
  EXPECT_NE(x.find(failure), std::string::npos) << x;
  EXPECT_EQ(countOf(x, "safety.collisions_max"), 0u) << "a passed expectation is not a failure\n" << x;
}

TEST_F(RegressJunit, BrokenRunIsAnErrorWithItsEscapedMessageAndLogTail) {
  const std::string x = followsim::tools::junitXml(summary_, dir_.path());
  EXPECT_NE(x.find("<error type=\"error\" message=\"bad &lt;input&gt; &amp; &quot;quotes&quot;\">"
                   "$ followsim run suite/broken.yaml\nbroken.yaml:3: a &lt; b &amp; c?\n</error>"),
            std::string::npos)
      << x;
  EXPECT_EQ(countOf(x, "<input>"), 0u) << x;
  EXPECT_EQ(countOf(x, "\x01"), 0u) << "no control characters in XML 1.0";

  // The crash's error holds the last 40 lines of segv/log.txt.
  const size_t begin = x.find("<error type=\"crashed\" message=\"crashed: signal 11 (Segmentation fault)\">");
  ASSERT_NE(begin, std::string::npos) << x;
  const std::string body = x.substr(begin, x.find("</error>", begin) - begin);
  EXPECT_NE(body.find(">line 6\nline 7\n"), std::string::npos) << body;
  EXPECT_TRUE(body.ends_with("line 44\nline 45\n")) << body;
  EXPECT_EQ(countOf(body, ">line 5\n") + countOf(body, "\nline 5\n"), 0u) << body;
  EXPECT_NE(x.find("<error type=\"timeout\" message=\"timed out: ran past its 1 s limit and was killed\"></error>"),
            std::string::npos)
      << x;
}

}  // namespace
