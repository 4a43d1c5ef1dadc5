// `followsim track` on a recorded stereo sequence written to disk: outputs, layouts and errors.

#include <gtest/gtest.h>

#include "tests/tools/run_followsim.h"
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tracking/camera_model.h"

namespace {

namespace fs = std::filesystem;
using followsim::test::Result;
using followsim::test::runFollowsim;
using followsim::test::readFile;

std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kTargetDisp = 16;  // px
constexpr int kWallDisp = 4;     // px

// A textured rectangle moving 2 px per frame to the right over a textured wall; the right image
// is the left one shifted by each surface's disparity.
class TrackCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("followsim_track_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cv::RNG rng(11);
    cv::Mat noise(kHeight, kWidth + 64, CV_8UC3);
    rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar(60, 60, 60), cv::Scalar(160, 160, 160));
    cv::GaussianBlur(noise, wall_, cv::Size(0, 0), 2.0);
    cv::Mat blocks(12, 5, CV_8UC3);
    rng.fill(blocks, cv::RNG::UNIFORM, cv::Scalar(0, 0, 0), cv::Scalar(255, 255, 255));
    cv::resize(blocks, target_, cv::Size(40, 96), 0, 0, cv::INTER_NEAREST);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static cv::Rect box(int i) { return {60 + 2 * i, 70, 40, 96}; }

  void pair(int i, cv::Mat& left, cv::Mat& right) const {
    left = wall_(cv::Rect(32, 0, kWidth, kHeight)).clone();
    right = wall_(cv::Rect(32 + kWallDisp, 0, kWidth, kHeight)).clone();
    target_.copyTo(left(box(i)));
    target_.copyTo(right(box(i) - cv::Point(kTargetDisp, 0)));
  }

  // n frames as DIR/left/NNNNNN.png and DIR/right/NNNNNN.png, plus DIR/calibration.yaml.
  void writeSequence(int n) {
    fs::create_directories(dir_ / "left");
    fs::create_directories(dir_ / "right");
    for (int i = 0; i < n; ++i) {
      cv::Mat l, r;
      pair(i, l, r);
      // Numbers that sort differently as text and as numbers: 8, 9, 10, 11 ...
      const std::string name = fmt::format("frame_{}.png", i + 8);
      ASSERT_TRUE(cv::imwrite((dir_ / "left" / name).string(), l));
      ASSERT_TRUE(cv::imwrite((dir_ / "right" / name).string(), r));
    }
    writeCalibration(dir_ / "calibration.yaml");
  }

  static void writeCalibration(const fs::path& file, int width = kWidth) {
    followsim::StereoCalibration c;
    c.intrinsics = followsim::CameraIntrinsics::fromFovy(width, kHeight, 60.0);
    c.baseline_m = 0.12;
    c.save(file);
  }

  std::string sequenceArgs() const {
    return "--left " + (dir_ / "left").string() + " --right " + (dir_ / "right").string() + " --calib " +
           (dir_ / "calibration.yaml").string();
  }
  static std::string initArg(int i = 0) {
    const cv::Rect b = box(i);
    return fmt::format(" --init {},{},{},{}", b.x, b.y, b.width, b.height);
  }

  fs::path dir_;
  cv::Mat wall_, target_;
};

TEST_F(TrackCommand, KcfFollowsTheRectangleOneRowPerFrame) {
  writeSequence(12);
  const fs::path out = dir_ / "track.csv";
  const Result r = runFollowsim("track " + sequenceArgs() + initArg() + " --tracker kcf --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = readCsv(out);
  ASSERT_EQ(rows.size(), 13u) << "a header and one row per frame";
  const std::vector<std::string> header = {"frame", "file", "seen", "state", "confidence", "x", "y",
                                           "w",     "h",    "range_m", "px", "py", "pz"};
  EXPECT_EQ(rows[0], header);
  for (int i = 0; i < 12; ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), header.size()) << i;
    EXPECT_EQ(row[0], std::to_string(i));
    EXPECT_EQ(row[1], fmt::format("frame_{}.png", i + 8)) << "frames are taken in numeric order";
    EXPECT_EQ(row[2], "1") << i;
    EXPECT_EQ(row[3], "tracking") << i;
    const double cx = std::stod(row[5]) + std::stod(row[7]) / 2, cy = std::stod(row[6]) + std::stod(row[8]) / 2;
    const cv::Rect t = box(i);
    EXPECT_LT(std::hypot(cx - (t.x + t.width / 2.0), cy - (t.y + t.height / 2.0)), 10.0) << "frame " << i;
    // Range columns are either all empty (no valid stereo range) or all filled.
    EXPECT_EQ(row[9].empty(), row[12].empty());
  }
}

TEST_F(TrackCommand, SnapshotFolderIsAOneFrameSequence) {
  cv::Mat l, r;
  pair(0, l, r);
  ASSERT_TRUE(cv::imwrite((dir_ / "left.png").string(), l));
  ASSERT_TRUE(cv::imwrite((dir_ / "right.png").string(), r));
  ASSERT_TRUE(cv::imwrite((dir_ / "mask.png").string(), cv::Mat::zeros(kHeight, kWidth, CV_8UC1)));
  writeCalibration(dir_ / "calibration.yaml");
  const fs::path out = dir_ / "a.csv";
  Result res = runFollowsim("track --sequence " + dir_.string() + initArg() + " --tracker csrt --out " + out.string());
  ASSERT_EQ(res.exit_code, 0) << res.output;
  EXPECT_EQ(readCsv(out).size(), 2u);
  const fs::path out2 = dir_ / "b.csv";
  res = runFollowsim("track --left " + dir_.string() + " --right " + dir_.string() + " --calib " +
                     (dir_ / "calibration.yaml").string() + initArg() + " --tracker mil --out " + out2.string());
  ASSERT_EQ(res.exit_code, 0) << res.output;
  const auto rows = readCsv(out2);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][1], "left.png");
}

TEST_F(TrackCommand, MissingFolderIsNamed) {
  writeSequence(2);
  const fs::path missing = dir_ / "no_such_left";
  const Result r = runFollowsim("track --left " + missing.string() + " --right " + (dir_ / "right").string() +
                                " --calib " + (dir_ / "calibration.yaml").string() + initArg() + " --out " +
                                (dir_ / "o.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(missing.string()), std::string::npos) << r.output;
}

TEST_F(TrackCommand, FrameCountMismatchNamesTheFolders) {
  writeSequence(4);
  fs::remove(dir_ / "right" / "frame_10.png");
  const Result r = runFollowsim("track " + sequenceArgs() + initArg() + " --out " + (dir_ / "o.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir_ / "right").string()), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "o.csv"));
}

TEST_F(TrackCommand, UnpairedFrameNumberNamesTheFolderThatLacksIt) {
  writeSequence(3);
  fs::rename(dir_ / "right" / "frame_9.png", dir_ / "right" / "frame_99.png");
  const Result r = runFollowsim("track " + sequenceArgs() + initArg() + " --out " + (dir_ / "o.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no frame 9"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((dir_ / "right").string()), std::string::npos) << r.output;
}

TEST_F(TrackCommand, MalformedInitIsRejected) {
  writeSequence(2);
  for (const char* init : {"1,2,3", "a,b,c,d", "10,10,0,20", "10,10,20,20,5"}) {
    const Result r = runFollowsim("track " + sequenceArgs() + " --init " + init + " --out " + (dir_ / "o.csv").string());
    EXPECT_EQ(r.exit_code, 2) << init << ": " << r.output;
    EXPECT_NE(r.output.find("--init"), std::string::npos) << init << ": " << r.output;
  }
}

TEST_F(TrackCommand, InitBoxOutsideTheImageIsRejected) {
  writeSequence(2);
  const Result r = runFollowsim("track " + sequenceArgs() + " --init 300,200,40,96 --out " + (dir_ / "o.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("320x240"), std::string::npos) << r.output;
}

TEST_F(TrackCommand, ImageSizeNotMatchingTheCalibrationIsNamed) {
  writeSequence(2);
  writeCalibration(dir_ / "calibration.yaml", 640);
  const Result r = runFollowsim("track " + sequenceArgs() + initArg() + " --out " + (dir_ / "o.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("frame_8.png"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("calibration.yaml"), std::string::npos) << r.output;
}

TEST_F(TrackCommand, UnreadableImageIsNamedAndLeavesNoOutput) {
  writeSequence(3);
  std::ofstream(dir_ / "left" / "frame_9.png") << "not a png";
  const Result r = runFollowsim("track " + sequenceArgs() + initArg() + " --out " + (dir_ / "o.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir_ / "left" / "frame_9.png").string()), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "o.csv")) << "no half-written CSV";
}

TEST_F(TrackCommand, OracleIsRefusedBecauseThereIsNoGroundTruth) {
  writeSequence(2);
  const Result r =
      runFollowsim("track " + sequenceArgs() + initArg() + " --tracker oracle --out " + (dir_ / "o.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ground truth"), std::string::npos) << r.output;
}

TEST_F(TrackCommand, UnknownTrackerListsTheKnownOnes) {
  writeSequence(2);
  const Result r =
      runFollowsim("track " + sequenceArgs() + initArg() + " --tracker nonesuch --out " + (dir_ / "o.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("kcf"), std::string::npos) << r.output;
}

TEST_F(TrackCommand, MissingCalibrationIsNamed) {
  writeSequence(2);
  const fs::path calib = dir_ / "nope.yaml";
  const Result r = runFollowsim("track --left " + (dir_ / "left").string() + " --right " + (dir_ / "right").string() +
                                " --calib " + calib.string() + initArg() + " --out " + (dir_ / "o.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(calib.string()), std::string::npos) << r.output;
}

// A sequence that `followsim dataset` wrote carries the robot's odometry and the frames' times, so
// the stereo tracker replayed on it gives, frame by frame, the estimates it gave in the loop that
// recorded it (the robot drives in this scenario, so zero odometry would not).
TEST(TrackCommandOnADataset, ReplayGivesTheLoopsEstimatesFrameByFrame) {
  const fs::path dir = fs::temp_directory_path() / ("followsim_track_replay_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string yaml = readFile(fs::path(FOLLOWSIM_SOURCE_DIR) / "scenarios" / "hall_straight_follow.yaml");
  const auto at = yaml.find("duration: 30");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 12, "duration: 3");
  const fs::path scenario = dir / "short.yaml";
  std::ofstream(scenario) << yaml;

  Result r = runFollowsim("run " + scenario.string() + " --tracker stereo --no-thumbnails --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = runFollowsim("dataset " + scenario.string() + " --tracker stereo --out " + (dir / "data").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path sequence = dir / "data" / "hall_straight_follow";
  ASSERT_TRUE(fs::is_directory(sequence / "labels")) << r.output;
  const fs::path replay = dir / "replay.csv";
  r = runFollowsim("track --sequence " + sequence.string() + " --tracker stereo --out " + replay.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("odometry from the sequence's labels"), std::string::npos) << r.output;

  const auto loop = readCsv(dir / "run" / "timeline.csv");
  const auto rows = readCsv(replay);
  ASSERT_EQ(loop.size(), rows.size()) << "a header and one row per tick";
  auto column = [](const std::vector<std::string>& header, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t seen = column(loop[0], "est_seen"), x = column(loop[0], "est_x"), w = column(loop[0], "est_w"),
                    v = column(loop[0], "cmd_v");
  ASSERT_LT(std::max({seen, x, w, v}), loop[0].size()) << "the timeline's columns";
  double worst = 0;
  int moving = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i][2], loop[i][seen]) << "frame " << i - 1;
    if (rows[i][2] != "1") continue;
    // The timeline keeps one decimal.
    worst = std::max({worst, std::abs(std::stod(rows[i][5]) - std::stod(loop[i][x])),
                      std::abs(std::stod(rows[i][7]) - std::stod(loop[i][w]))});
  }
  EXPECT_LT(worst, 0.06) << "pixels between the replayed and the loop's boxes";
  for (std::size_t i = 1; i < loop.size(); ++i) moving += std::stod(loop[i][v]) > 0.1;
  EXPECT_GT(moving, 10) << "the robot should drive in this scenario, or the odometry is not put to the test";

  // Without the labels the same images replay as from a robot standing still: other boxes.
  fs::rename(sequence / "labels", sequence / "labels_hidden");
  const fs::path still = dir / "still.csv";
  r = runFollowsim("track --sequence " + sequence.string() + " --tracker stereo --out " + still.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto still_rows = readCsv(still);
  double differ = 0;
  for (std::size_t i = 1; i < still_rows.size() && i < rows.size(); ++i)
    if (still_rows[i][2] == "1" && rows[i][2] == "1")
      differ = std::max(differ, std::abs(std::stod(still_rows[i][5]) - std::stod(rows[i][5])));
  EXPECT_GT(differ, 0.5);
  fs::remove_all(dir);
}

TEST_F(TrackCommand, WithoutInitASequenceWithoutGroundTruthIsRefused) {
  writeSequence(2);
  const fs::path out = dir_ / "t.csv";
  const Result r = runFollowsim("track --sequence " + dir_.string() + " --tracker kcf --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--init"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(TrackCommand, WithoutInitAGroundTruthThatIsNoBoxIsNamed) {
  writeSequence(2);
  std::ofstream(dir_ / "groundtruth_rect.txt") << "0.00,0.00,0.00,0.00\n62.00,70.00,40.00,96.00\n";
  const fs::path out = dir_ / "t.csv";
  const Result r = runFollowsim("track --sequence " + dir_.string() + " --tracker kcf --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("groundtruth_rect.txt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--init"), std::string::npos) << r.output;
  // Its first line is used when it is a box.
  std::ofstream(dir_ / "groundtruth_rect.txt") << "60.00,70.00,40.00,96.00\n62.00,70.00,40.00,96.00\n";
  const Result ok = runFollowsim("track --sequence " + dir_.string() + " --tracker kcf --out " + out.string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(fs::exists(out));
}

}  // namespace
