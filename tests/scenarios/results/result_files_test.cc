// The files a run's results live in, read back as written: timeline.csv, metrics.json, and the
// atomic writes every output goes through.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenarios/results/metrics_file.h"
#include "scenarios/results/output_files.h"
#include "scenarios/results/timeline_file.h"

namespace followsim {
namespace {

namespace fs = std::filesystem;

class ResultFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("followsim_results_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  fs::path dir_;
};

TimelineRow sampleRow(double t) {
  TimelineRow r;
  r.t_s = t;
  r.robot_x_m = 1.25;
  r.robot_y_m = -0.5;
  r.robot_yaw_rad = 0.1;
  r.target_x_m = 3.0;
  r.target_y_m = 0.25;
  r.target_distance_m = 1.75;
  r.target_visible = 0.812;
  r.tracker_ran = true;
  r.est_seen = t > 0;
  r.est_state = t > 0 ? "tracking" : "occluded";
  r.est_confidence = 0.9;
  r.est_box = cv::Rect2d(100.5, 20.26, 80, 300);
  r.est_px_m = -0.125;
  r.est_py_m = 0.3;
  r.est_pz_m = 1.6;
  r.cmd_v_mps = 0.5;
  r.cmd_omega_radps = -0.25;
  r.follower_mode = "follow";
  r.odom_x_m = 1.0;
  r.odom_y_m = 0.0;
  r.odom_yaw_rad = 0.0;
  r.nearest_person_m = 1.7;
  r.contacts = 2;
  r.target_in_left = true;
  r.target_box = cv::Rect2d(101, 21, 79, 298);
  return r;
}

TEST_F(ResultFiles, TimelineReadsBackWhatWasWritten) {
  const fs::path file = dir_ / "timeline.csv";
  std::ofstream(file) << timelineHeader() << timelineLine(sampleRow(0)) << timelineLine(sampleRow(0.0667));
  const std::vector<TimelineRow> rows = readTimeline(file);
  ASSERT_EQ(rows.size(), 2u);
  const TimelineRow& r = rows[1];
  EXPECT_DOUBLE_EQ(r.t_s, 0.0667);
  EXPECT_DOUBLE_EQ(r.robot_y_m, -0.5);
  EXPECT_DOUBLE_EQ(r.target_visible, 0.812);
  EXPECT_TRUE(r.est_seen);
  EXPECT_FALSE(rows[0].est_seen);
  EXPECT_EQ(rows[0].est_state, "occluded");
  EXPECT_EQ(r.follower_mode, "follow");
  EXPECT_EQ(r.contacts, 2);
  // The box keeps one decimal.
  EXPECT_DOUBLE_EQ(r.est_box.x, 100.5);
  EXPECT_DOUBLE_EQ(r.est_box.y, 20.3);
  EXPECT_DOUBLE_EQ(r.target_box.height, 298);
  EXPECT_DOUBLE_EQ(r.est_px_m, -0.125);
  // Written again, the rows give the same text.
  EXPECT_EQ(timelineLine(rows[1]), timelineLine(sampleRow(0.0667)));
}

TEST_F(ResultFiles, TimelineProblemsNameFileAndLine) {
  const fs::path file = dir_ / "timeline.csv";
  std::ofstream(file) << timelineHeader() << timelineLine(sampleRow(0)) << "0.1,2,3\n";
  try {
    readTimeline(file);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":3:"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "time,x\n";
  EXPECT_THROW(readTimeline(file), std::runtime_error);
  EXPECT_THROW(readTimeline(dir_ / "missing.csv"), std::runtime_error);
}

TEST_F(ResultFiles, MetricsFileReadsBackWhatWasWritten) {
  Metrics m;
  m.ticks = 30;
  m.tracking.visible_ticks = 20;
  m.tracking.precision_50px = 0.95;
  m.following.rms_error_m = NAN;  // undefined: null in the file, NaN back
  ExpectationResult passed{"tracking.precision_50px_min", 0.95, 0.9, true, ""};
  ExpectationResult failed{"following.distance_rms_error_max", NAN, 0.4, false, "metric undefined: no ticks"};
  MetricsFile f = makeMetricsFile(m, {passed, failed});
  EXPECT_FALSE(f.passed);
  f.scenario = "walk";
  f.tracker = "oracle";
  f.seed = 7;
  f.variant = "seed=7";
  f.sweep = {{"seed", 7}};
  f.generated = {{"template", "crossing_same"}, {"seed", 7}, {"split", "train"}};
  writeMetricsFile(f, dir_ / "metrics.json");
  const MetricsFile back = readMetricsFile(dir_ / "metrics.json");
  EXPECT_EQ(back.scenario, "walk");
  EXPECT_EQ(back.tracker, "oracle");
  EXPECT_EQ(back.seed, 7u);
  EXPECT_EQ(back.variant, "seed=7");
  EXPECT_EQ(back.sweep["seed"], 7);
  EXPECT_FALSE(back.passed);
  EXPECT_EQ(back.generated["template"], "crossing_same");
  ASSERT_EQ(back.expectations.size(), 2u);
  EXPECT_EQ(back.expectations[1]["key"], "following.distance_rms_error_max");
  EXPECT_TRUE(back.expectations[1]["value"].is_null());
  EXPECT_DOUBLE_EQ(metricValue(back.metrics, "tracking", "precision_50px"), 0.95);
  EXPECT_TRUE(std::isnan(metricValue(back.metrics, "following", "rms_error_m")));
  EXPECT_TRUE(std::isnan(metricValue(back.metrics, "tracking", "no_such_key")));
  EXPECT_TRUE(std::isnan(metricValue(back.metrics, "no_such_group", "auc")));
  // A plain, hand-written file's run has neither variant, sweep nor generated.
  f.variant.clear();
  f.generated = nullptr;
  writeMetricsFile(f, dir_ / "plain.json");
  EXPECT_EQ(read(dir_ / "plain.json").find("variant"), std::string::npos);
  EXPECT_EQ(read(dir_ / "plain.json").find("generated"), std::string::npos);
  EXPECT_TRUE(readMetricsFile(dir_ / "plain.json").generated.is_null());
  // Same contents, same bytes.
  writeMetricsFile(f, dir_ / "again.json");
  EXPECT_EQ(read(dir_ / "plain.json"), read(dir_ / "again.json"));
}

TEST_F(ResultFiles, SafetyAndPathMetricsReadBackFromTheMetricsFile) {
  Metrics m;
  m.ticks = 100;
  m.safety.collisions = 2;
  m.safety.robot_caused_collisions = 1;
  m.safety.person_caused_collisions = 1;
  m.safety.intimate_space_s = 0.4;
  m.safety.personal_space_s = 2.0 / 3.0;
  m.safety.min_bystander_distance_m = 0.3875;
  Collision by_robot;
  by_robot.start_s = 1.5;
  by_robot.ticks = 3;
  by_robot.duration_s = 0.2;
  by_robot.static_geometry = true;
  Collision by_person;
  by_person.start_s = 4.25;
  by_person.ticks = 2;
  by_person.duration_s = 0.1;
  by_person.robot_caused = false;
  by_person.people = {"walker", "runner"};
  by_person.robot_approach_mps = -0.05;
  by_person.person_approach_mps = 1.2;
  m.safety.collision_events = {by_robot, by_person};
  m.following.robot_path_length_m = 12.5;
  m.following.target_path_length_m = 10;
  m.following.path_length_ratio = 1.25;
  ExpectationResult check{"safety.robot_caused_collisions_max", 1, 0, false, ""};
  writeMetricsFile(makeMetricsFile(m, {check}), dir_ / "metrics.json");
  const MetricsFile back = readMetricsFile(dir_ / "metrics.json");
  const auto& j = back.metrics;
  EXPECT_DOUBLE_EQ(metricValue(j, "safety", "collisions"), 2);
  EXPECT_DOUBLE_EQ(metricValue(j, "safety", "robot_caused_collisions"), 1);
  EXPECT_DOUBLE_EQ(metricValue(j, "safety", "person_caused_collisions"), 1);
  EXPECT_DOUBLE_EQ(metricValue(j, "safety", "intimate_space_s"), 0.4);
  EXPECT_DOUBLE_EQ(metricValue(j, "safety", "personal_space_s"), 0.666667);  // 6 decimals
  EXPECT_DOUBLE_EQ(metricValue(j, "safety", "min_bystander_distance_m"), 0.3875);
  EXPECT_DOUBLE_EQ(metricValue(j, "following", "robot_path_length_m"), 12.5);
  EXPECT_DOUBLE_EQ(metricValue(j, "following", "target_path_length_m"), 10);
  EXPECT_DOUBLE_EQ(metricValue(j, "following", "path_length_ratio"), 1.25);
  const auto& events = j["safety"]["collision_events"];
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0]["cause"], "robot");
  EXPECT_EQ(events[0]["static_geometry"], true);
  EXPECT_TRUE(events[0]["people"].empty());
  EXPECT_TRUE(events[0]["robot_approach_mps"].is_null()) << "NaN: no person decided it";
  EXPECT_EQ(events[1]["cause"], "person");
  EXPECT_EQ(events[1]["people"], nlohmann::json::array({"walker", "runner"}));
  EXPECT_EQ(events[1]["start_s"].get<double>(), 4.25);
  EXPECT_EQ(events[1]["ticks"], 2);
  EXPECT_EQ(events[1]["robot_approach_mps"].get<double>(), -0.05);
  EXPECT_EQ(events[1]["person_approach_mps"].get<double>(), 1.2);
  ASSERT_EQ(back.expectations.size(), 1u);
  EXPECT_EQ(back.expectations[0]["key"], "safety.robot_caused_collisions_max");
  EXPECT_FALSE(back.passed);
  // An undefined minimum (no bystanders) and ratio are null in the file, NaN back.
  m.safety.min_bystander_distance_m = NAN;
  m.following.path_length_ratio = NAN;
  writeMetricsFile(makeMetricsFile(m, {}), dir_ / "undefined.json");
  const MetricsFile undefined = readMetricsFile(dir_ / "undefined.json");
  EXPECT_TRUE(undefined.metrics["safety"]["min_bystander_distance_m"].is_null());
  EXPECT_TRUE(std::isnan(metricValue(undefined.metrics, "safety", "min_bystander_distance_m")));
  EXPECT_TRUE(std::isnan(metricValue(undefined.metrics, "following", "path_length_ratio")));
}

TEST_F(ResultFiles, MetricsFileProblemsNameTheFile) {
  for (const char* text : {"not json", "{\"scenario\": \"x\"}", "{\"metrics\": 3}"}) {
    std::ofstream(dir_ / "metrics.json") << text;
    try {
      readMetricsFile(dir_ / "metrics.json");
      FAIL() << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("metrics.json"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(readMetricsFile(dir_ / "missing.json"), std::runtime_error);
}

TEST_F(ResultFiles, AtomicWritesLeaveNoTemporaryAndReplaceTheFile) {
  writeFileAtomic(dir_ / "a.txt", "first");
  writeFileAtomic(dir_ / "a.txt", "second");
  EXPECT_EQ(read(dir_ / "a.txt"), "second");
  std::ofstream(dir_ / (".b.txt" + std::string(kTempSuffix))) << "half";
  removeStrayTemporaries(dir_);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"a.txt"});
}

TEST_F(ResultFiles, AnOutputFolderInTheWayOfAFileIsNamed) {
  std::ofstream(dir_ / "file_in_the_way") << "x";
  try {
    prepareOutputDir(dir_ / "file_in_the_way" / "out");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("file_in_the_way"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace followsim
