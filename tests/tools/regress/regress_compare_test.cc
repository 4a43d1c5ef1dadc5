// `regress --compare`: which metric changes count as regressions (tools/regress/regress_compare.h).

#include "tools/regress/regress_compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

namespace {

using followsim::tools::compareWith;
using followsim::tools::Regression;
using followsim::tools::RunOutcome;
using followsim::tools::RunStatus;
using followsim::tools::Summary;
using nlohmann::json;

// metrics.json keeps 6 decimals: the smallest change a real run can show.
constexpr double kSmallestChange = 1e-6;

RunOutcome run(const std::string& name, json metrics) {
  RunOutcome r;
  r.name = name;
  r.status = RunStatus::kPassed;
  r.exit_code = 0;
  r.metrics = std::move(metrics);
  return r;
}

Summary summaryOf(std::vector<RunOutcome> runs) {
  Summary s;
  s.runs = std::move(runs);
  s.total_runs = static_cast<int>(s.runs.size());
  return s;
}

// The regressions of comparing one run's metrics `after` against `before`.
std::vector<Regression> regressionsOf(const json& before, const json& after) {
  Summary now = summaryOf({run("r", after)});
  compareWith(now, summaryOf({run("r", before)}), "earlier");
  return now.runs[0].regressions;
}

TEST(RegressCompare, ComparedMetricsAreTheDocumentedOnesWithDirectionAndTolerance) {
  // The table in regress_compare.h's header comment.
  const std::vector<std::tuple<std::string, std::string, bool, double>> documented = {
      {"following", "rms_error_m", true, 0.05},       {"following", "mean_distance_error_m", true, 0.05},
      {"following", "min_distance_m", false, 0.05},   {"following", "within_band_frac", false, 0.01},
      {"tracking", "precision_20px", false, 0.01},    {"tracking", "precision_50px", false, 0.01},
      {"tracking", "success_50", false, 0.01},        {"tracking", "auc", false, 0.01},
      {"tracking", "loss_events", true, 0},           {"tracking", "total_loss_s", true, 0.1},
      {"tracking", "longest_loss_s", true, 0.1},      {"tracking", "reacquire_failures", true, 0},
      {"tracking", "id_switches", true, 0},           {"safety", "collisions", true, 0},
      {"safety", "min_person_distance_m", false, 0.05}, {"safety", "robot_caused_collisions", true, 0},
      {"safety", "intimate_space_s", true, 0.1},      {"safety", "personal_space_s", true, 0.1},
      {"safety", "min_bystander_distance_m", false, 0.05}};
  const auto& table = followsim::tools::comparedMetrics();
  ASSERT_EQ(table.size(), documented.size());
  for (const auto& [group, key, higher_is_worse, tolerance] : documented) {
    const auto it = std::find_if(table.begin(), table.end(),
                                 [&](const auto& m) { return group == m.group && key == m.key; });
    ASSERT_NE(it, table.end()) << group << "." << key;
    EXPECT_EQ(it->higher_is_worse, higher_is_worse) << group << "." << key;
    EXPECT_DOUBLE_EQ(it->tolerance, tolerance) << group << "." << key;
  }
}

TEST(RegressCompare, LowerIsWorseFlagsOnlyADropBeyondTheTolerance) {
  const json before = {{"tracking", {{"precision_50px", 0.96}}}};
  EXPECT_TRUE(regressionsOf(before, {{"tracking", {{"precision_50px", 0.95}}}}).empty()) << "exactly the tolerance";
  EXPECT_TRUE(regressionsOf(before, {{"tracking", {{"precision_50px", 1.0}}}}).empty()) << "better";
  const auto r = regressionsOf(before, {{"tracking", {{"precision_50px", 0.949}}}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].metric, "tracking.precision_50px");
  EXPECT_DOUBLE_EQ(r[0].before, 0.96);
  EXPECT_DOUBLE_EQ(r[0].after, 0.949);
  EXPECT_DOUBLE_EQ(r[0].tolerance, 0.01);
  EXPECT_EQ(followsim::tools::describeRegression(r[0]), "tracking.precision_50px: 0.96 -> 0.949 (tolerance 0.01)");
}

TEST(RegressCompare, HigherIsWorseFlagsOnlyARiseBeyondTheTolerance) {
  const json before = {{"following", {{"rms_error_m", 0.20}}}, {"safety", {{"collisions", 0}}}};
  EXPECT_TRUE(regressionsOf(before, {{"following", {{"rms_error_m", 0.25}}}, {"safety", {{"collisions", 0}}}}).empty())
      << "exactly the tolerance";
  EXPECT_TRUE(regressionsOf(before, {{"following", {{"rms_error_m", 0.05}}}, {"safety", {{"collisions", 0}}}}).empty())
      << "better";
  const auto r = regressionsOf(before, {{"following", {{"rms_error_m", 0.26}}}, {"safety", {{"collisions", 1}}}});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].metric, "following.rms_error_m");
  EXPECT_DOUBLE_EQ(r[0].after, 0.26);
  EXPECT_EQ(r[1].metric, "safety.collisions");  // tolerance 0: any increase
  EXPECT_DOUBLE_EQ(r[1].before, 0);
  EXPECT_DOUBLE_EQ(r[1].after, 1);
}

// Every compared metric, one run each, changed by `change` tolerances plus `extra` in the worse
// direction (negative: better).
Summary everyMetricChanged(double change, double extra) {
  std::vector<RunOutcome> runs;
  for (const auto& m : followsim::tools::comparedMetrics()) {
    const double worse = change * m.tolerance + extra;
    const double value = 0.5 + (m.higher_is_worse ? worse : -worse);
    runs.push_back(run(std::string(m.group) + "." + m.key, {{m.group, {{m.key, value}}}}));
  }
  return summaryOf(runs);
}

TEST(RegressCompare, EveryMetricIsNotFlaggedAtItsToleranceAndFlaggedJustBeyond) {
  const Summary before = everyMetricChanged(0, 0);
  Summary at = everyMetricChanged(1, 0);
  compareWith(at, before, "earlier");
  EXPECT_EQ(at.regressedCount(), 0);
  for (const auto& r : at.runs) EXPECT_TRUE(r.regressions.empty()) << r.name;

  Summary beyond = everyMetricChanged(1, kSmallestChange);
  compareWith(beyond, before, "earlier");
  for (const auto& r : beyond.runs) {
    ASSERT_EQ(r.regressions.size(), 1u) << r.name;
    EXPECT_EQ(r.regressions[0].metric, r.name);
    EXPECT_DOUBLE_EQ(r.regressions[0].before, 0.5) << r.name;
  }

  Summary better = everyMetricChanged(0, -1);
  compareWith(better, before, "earlier");
  EXPECT_EQ(better.regressedCount(), 0);
}

TEST(RegressCompare, NullOrMissingMetricsAreSkipped) {
  const json worse = {{"tracking", {{"precision_50px", 0.1}}}};
  EXPECT_TRUE(regressionsOf({{"tracking", {{"precision_50px", nullptr}}}}, worse).empty());
  EXPECT_TRUE(regressionsOf({{"tracking", json::object()}}, worse).empty());
  EXPECT_TRUE(regressionsOf({{"tracking", {{"precision_50px", 0.9}}}}, {{"tracking", {{"precision_50px", nullptr}}}})
                  .empty());
  // A broken run has no metrics at all; it is not compared (it already fails) nor called added.
  Summary now = summaryOf({run("r", nullptr)});
  now.runs[0].status = RunStatus::kCrashed;
  compareWith(now, summaryOf({run("r", {{"tracking", {{"precision_50px", 0.9}}}})}), "earlier");
  EXPECT_TRUE(now.runs[0].regressions.empty());
  EXPECT_TRUE(now.added_runs.empty());
  EXPECT_TRUE(now.removed_runs.empty());
}

TEST(RegressCompare, RunsOnOneSideOnlyAreListedAddedOrRemovedInTheirOrder) {
  const json m = {{"safety", {{"collisions", 0}}}};
  Summary now = summaryOf({run("a", m), run("c", m), run("d", {{"safety", {{"collisions", 5}}}})});
  // Left from an earlier comparison: replaced, not added to.
  now.added_runs = {"stale"};
  now.runs[0].regressions.push_back({"stale.metric", 1, 2, 0});
  const Summary before = summaryOf({run("b", m), run("a", m), run("e", m)});
  compareWith(now, before, "/runs/yesterday");
  EXPECT_EQ(now.compared_with, "/runs/yesterday");
  EXPECT_EQ(now.added_runs, (std::vector<std::string>{"c", "d"}));
  EXPECT_EQ(now.removed_runs, (std::vector<std::string>{"b", "e"}));
  EXPECT_TRUE(now.runs[0].regressions.empty());
  EXPECT_TRUE(now.runs[2].regressions.empty()) << "an added run has nothing to regress from";
  EXPECT_EQ(followsim::tools::exitStatus(now), 0) << "added and removed runs are not failures";
}

}  // namespace
