// The dataset file formats read back as written: OTB, predictions (OTB and the track CSV),
// labels, the atomic writes; and the sequence reader behind `track` and `eval`.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/datasets/dataset_formats.h"
#include "scenarios/datasets/labels_file.h"
#include "scenarios/datasets/sequence.h"

namespace followsim {
namespace {

namespace fs = std::filesystem;

TEST(DatasetFormats, AtomicWriteIntoAMissingFolderNamesTheFile) {
  const fs::path file = fs::temp_directory_path() / "followsim_no_such_folder_xyz" / "a.txt";
  try {
    writeFileAtomic(file, "x");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(DatasetFormats, OtbAndPredictionFilesReadBack) {
  const fs::path dir = fs::temp_directory_path() / ("followsim_formats_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<std::optional<cv::Rect2d>> boxes{cv::Rect2d(1, 2, 3, 4), std::nullopt,
                                                     cv::Rect2d(10.5, 20.25, 30, 40)};
  writeFileAtomic(dir / "gt.txt", otbText(boxes));
  EXPECT_EQ(readOtb(dir / "gt.txt"), boxes);
  std::ofstream(dir / "tabs.txt") << "1\t2\t3\t4\nNaN,NaN,NaN,NaN\n10.5 20.25 30 40\n";
  EXPECT_EQ(readPredictions(dir / "tabs.txt"), boxes);
  std::ofstream(dir / "track.csv") << "frame,file,seen,state,confidence,x,y,w,h,range_m,px,py,pz\n"
                                      "0,000001.png,1,tracking,0.900,1.00,2.00,3.00,4.00,2.0,0.1,0.2,2.0\n"
                                      "1,000002.png,0,lost,0.000,,,,,,,,\n"
                                      "2,\"a,b.png\",1,tracking,0.800,10.50,20.25,30.00,40.00,,,,\n";
  EXPECT_EQ(readPredictions(dir / "track.csv"), boxes);
  std::ofstream(dir / "bad.txt") << "1,2,3,4\n1,2,x,4\n";
  EXPECT_THROW(readOtb(dir / "bad.txt"), std::runtime_error);
  fs::remove_all(dir);
}

TEST(DatasetFormats, TrackCsvReadsBackAsPredictions) {
  const fs::path file = fs::temp_directory_path() / ("followsim_track_csv_" + std::to_string(::getpid()) + ".csv");
  TargetEstimate seen;
  seen.seen = true;
  seen.state = TrackState::kTracking;
  seen.box = cv::Rect2d(10.25, 20, 30, 40);
  seen.has_position = true;
  seen.p_CT = {0.1, 0.2, 2.5};
  TargetEstimate lost;  // not seen, lost: no box
  TargetEstimate coasting;
  coasting.state = TrackState::kOccluded;
  coasting.box = cv::Rect2d(1, 2, 3, 4);
  std::ofstream(file) << trackCsvHeader() << trackCsvLine(0, "a,b.png", seen) << trackCsvLine(1, "2.png", lost)
                      << trackCsvLine(2, "3.png", coasting);
  const auto boxes = readPredictions(file);
  ASSERT_EQ(boxes.size(), 3u);
  ASSERT_TRUE(boxes[0]);
  EXPECT_DOUBLE_EQ(boxes[0]->x, 10.25);
  EXPECT_DOUBLE_EQ(boxes[0]->height, 40);
  EXPECT_FALSE(boxes[1]);
  EXPECT_FALSE(boxes[2]) << "a coasting box is a prediction, not a detection";
  fs::remove(file);
}

class Sequence : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("followsim_sequence_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    for (const char* sub : {"left", "right", "labels"}) fs::create_directories(dir_ / "seq" / sub);
    StereoCalibration calib;
    calib.intrinsics = CameraIntrinsics::fromFovy(64, 48, 60);
    calib.save(dir_ / "seq" / "calibration.yaml");
    for (int f = 1; f <= 3; ++f) writeFrame(f, 0.1 * f);
    std::ofstream(dir_ / "seq" / kGroundTruthFile) << otbText({cv::Rect2d(1, 2, 3, 4), std::nullopt, std::nullopt});
  }
  void TearDown() override { fs::remove_all(dir_); }
  void writeFrame(int f, double t) {
    const std::string stem = fmt::format("{:06d}", f);
    const cv::Mat image(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
    cv::imwrite((dir_ / "seq" / "left" / (stem + ".png")).string(), image);
    cv::imwrite((dir_ / "seq" / "right" / (stem + ".png")).string(), image);
    FrameLabels l;
    l.frame = f;
    l.time_s = t;
    l.odometry.x_m = 0.5 * f;
    l.odometry.v_mps = 0.5;
    std::ofstream(dir_ / "seq" / "labels" / (stem + ".json")) << labelsText(l);
  }
  fs::path dir_;
};

TEST_F(Sequence, ADatasetSequenceGivesFramesOdometryAndGroundTruth) {
  const StereoSequence s = openSequence({dir_ / "seq", {}, {}, {}});
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_EQ(s.frames[2].right.filename(), "000003.png");
  EXPECT_EQ(s.calibration.intrinsics.width, 64);
  ASSERT_EQ(s.odometry.size(), 3u);
  EXPECT_DOUBLE_EQ(s.odometry[1].x_m, 1.0);
  EXPECT_DOUBLE_EQ(s.odometry[1].stamp_s, 0.2);
  ASSERT_EQ(s.ground_truth.size(), 3u);
  EXPECT_EQ(s.ground_truth[0], cv::Rect2d(1, 2, 3, 4));
  EXPECT_FALSE(s.ground_truth[1]);
  EXPECT_EQ(readSequenceImage(s, s.frames[0].left).cols, 64);
}

TEST_F(Sequence, LabelsOutOfTimeOrderOrMissingAreNamed) {
  writeFrame(3, 0.15);
  try {
    openSequence({dir_ / "seq", {}, {}, {}});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("000003.json"), std::string::npos) << e.what();
  }
  fs::remove(dir_ / "seq" / "labels" / "000002.json");
  try {
    openSequence({dir_ / "seq", {}, {}, {}});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no 000002.json"), std::string::npos) << e.what();
  }
}

TEST_F(Sequence, AnImageOfAnotherSizeThanTheCalibrationIsNamed) {
  cv::imwrite((dir_ / "seq" / "left" / "000002.png").string(), cv::Mat(40, 64, CV_8UC3, cv::Scalar::all(0)));
  const StereoSequence s = openSequence({dir_ / "seq", {}, {}, {}});
  try {
    readSequenceImage(s, s.frames[1].left);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("64x40"), std::string::npos) << e.what();
  }
}

TEST_F(Sequence, FindsTheOneSequenceOfADatasetOrAsksForItsName) {
  EXPECT_EQ(findDatasetSequence(dir_, ""), dir_ / "seq");
  EXPECT_EQ(findDatasetSequence(dir_ / "seq", ""), dir_ / "seq");
  fs::create_directories(dir_ / "other");
  std::ofstream(dir_ / "other" / kGroundTruthFile) << "1,2,3,4\n";
  EXPECT_EQ(findDatasetSequence(dir_, "other"), dir_ / "other");
  try {
    findDatasetSequence(dir_, "");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 sequences"), std::string::npos) << e.what();
  }
  EXPECT_THROW(findDatasetSequence(dir_, "none"), std::invalid_argument);
}

TEST(LabelsFile, ReadsBackWhatWasWritten) {
  const fs::path file = fs::temp_directory_path() / ("followsim_labels_" + std::to_string(::getpid()) + ".json");
  FrameLabels l;
  l.frame = 4;
  l.tick = 3;
  l.time_s = 0.2;
  l.robot_world = {1, 2, 0.5};
  l.odometry.x_m = 0.9;
  l.odometry.omega_radps = 0.1;
  PersonLabel p;
  p.id = "target";
  p.mask_id = 1;
  p.target = true;
  p.visible_fraction = 0.75;
  p.box_left = cv::Rect2d(10, 20, 30, 40);
  p.amodal_box_left = cv::Rect2d(9, 19, 32, 60);
  p.pelvis_camera_m = {0.1, 0.2, 2.0};
  p.pelvis_world_m = {3, 2, 0.9};
  p.heading_world_rad = 1.5;
  l.people = {p};
  std::ofstream(file) << labelsText(l);
  const FrameLabels back = readLabels(file);
  EXPECT_EQ(back.frame, 4);
  EXPECT_EQ(back.tick, 3);
  EXPECT_DOUBLE_EQ(back.odometry.x_m, 0.9);
  EXPECT_DOUBLE_EQ(back.odometry.omega_radps, 0.1);
  EXPECT_DOUBLE_EQ(back.odometry.stamp_s, 0.2);
  EXPECT_DOUBLE_EQ(back.robot_world.z(), 0.5);
  ASSERT_EQ(back.people.size(), 1u);
  EXPECT_EQ(back.people[0].id, "target");
  EXPECT_EQ(back.people[0].box_left, p.box_left);
  EXPECT_FALSE(back.people[0].box_right);
  EXPECT_EQ(back.people[0].amodal_box_left, p.amodal_box_left);
  EXPECT_DOUBLE_EQ(back.people[0].pelvis_world_m.x(), 3);
  EXPECT_EQ(labelsText(back), labelsText(l));
  // Labels from before the odometry key: the true pose stands in.
  std::ofstream(file) << R"({"frame": 1, "time_s": 0.5, "robot_world": {"x_m": 2, "y_m": 1, "yaw_rad": 0.25}})";
  const FrameLabels old = readLabels(file);
  EXPECT_DOUBLE_EQ(old.odometry.x_m, 2);
  EXPECT_DOUBLE_EQ(old.odometry.yaw_rad, 0.25);
  EXPECT_DOUBLE_EQ(old.odometry.v_mps, 0);
  std::ofstream(file) << R"({"frame": 1})";
  try {
    readLabels(file);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  fs::remove(file);
}

// Integer fields must be integers that fit: a float there was converted unchecked (undefined
// behaviour out of int's range; fuzz_sequence's input is kept in tests/fuzz/corpus/sequence/).
TEST(LabelsFile, AnIntegerFieldThatIsAFloatOrTooLargeIsNamed) {
  const fs::path file = fs::temp_directory_path() / ("followsim_labels_int_" + std::to_string(::getpid()) + ".json");
  const std::string person =
      R"("id": "target", "target": true, "visible_fraction": 1, "pelvis_camera_m": [0, 0, 2], "pelvis_world_m": [2, 0, 1])";
  const std::string head = R"({"frame": 1, "time_s": 0.5, "robot_world": {"x_m": 0, "y_m": 0, "yaw_rad": 0}, )";
  const std::vector<std::pair<std::string, std::string>> bad{
      {"visible_pixels_left", head + R"("people": [{)" + person + R"(, "mask_id": 1, "visible_pixels_left": 3.4e129}]})"},
      {"visible_pixels_left", head + R"("people": [{)" + person + R"(, "mask_id": 1, "visible_pixels_left": 12.5}]})"},
      {"mask_id", head + R"("people": [{)" + person + R"(, "mask_id": 4294967296}]})"},
      {"tick", R"({"frame": 1, "tick": 1e19, "time_s": 0.5, "robot_world": {"x_m": 0, "y_m": 0, "yaw_rad": 0}})"},
      {"frame", R"({"frame": -3000000000, "time_s": 0.5, "robot_world": {"x_m": 0, "y_m": 0, "yaw_rad": 0}})"}};
  for (const auto& [key, text] : bad) {
    std::ofstream(file) << text;
    try {
      readLabels(file);
      ADD_FAILURE() << "no error for " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  }
  std::ofstream(file) << head + R"("people": [{)" + person + R"(, "mask_id": 2, "visible_pixels_left": 2147483647}]})";
  const FrameLabels good = readLabels(file);
  ASSERT_EQ(good.people.size(), 1u);
  EXPECT_EQ(good.people[0].mask_id, 2);
  EXPECT_EQ(good.people[0].visible_pixels_left, 2147483647);
  fs::remove(file);
}

}  // namespace
}  // namespace followsim

namespace followsim {
namespace {

PersonLabel labelled(int mask_id, const cv::Rect2d& amodal, double visible_fraction) {
  PersonLabel p;
  p.id = "p" + std::to_string(mask_id);
  p.mask_id = mask_id;
  p.amodal_box_left = amodal;
  p.visible_fraction = visible_fraction;
  return p;
}

PersonBox3d box3d(const Eigen::Vector3d& bottom_C, const Eigen::Vector3d& forward_C, double h, double w, double l) {
  PersonBox3d b;
  b.bottom_centre_C = bottom_C;
  b.forward_C = forward_C;
  b.height_m = h;
  b.width_m = w;
  b.length_m = l;
  return b;
}

// Two poses checked by hand in a 640 x 480 image:
// 1. Cut by the right border: amodal [600, 100, 60, 200], so 1/3 of it lies outside (truncated 1)
//    and the 2-D box is [600, 100] - [640, 300]; visible fraction 0.5 over 2/3 inside = 0.75
//    (occluded 1). Bottom centre (1, 1, 4) m, walking away (forward +z): rotation_y =
//    atan2(-1, 0) = -pi/2 = -1.57; alpha = -pi/2 - atan2(1, 4) = -1.5708 - 0.2450 = -1.82.
// 2. Whole and unhidden: [100, 50, 40, 120], visible 1 (0, 0). At (-2, 1, 2), facing the camera
//    (forward -z): rotation_y = atan2(1, 0) = pi/2 = 1.57; alpha = pi/2 - atan2(-2, 2) = 3 pi/4 = 2.36.
TEST(KittiLabels, HandCheckedRowsOfKnownPoses) {
  const KittiRow a = kittiRow(labelled(2, cv::Rect2d(600, 100, 60, 200), 0.5),
                              box3d({1, 1, 4}, {0, 0, 1}, 1.75, 0.5, 0.3), 4, 640, 480);
  const KittiRow b = kittiRow(labelled(1, cv::Rect2d(100, 50, 40, 120), 1.0),
                              box3d({-2, 1, 2}, {0, 0, -1}, 1.6, 0.45, 0.25), 0, 640, 480);
  EXPECT_EQ(kittiText({a, b}),
            "4 2 Pedestrian 1 1 -1.82 600.00 100.00 640.00 300.00 1.75 0.50 0.30 1.00 1.00 4.00 -1.57\n"
            "0 1 Pedestrian 0 0 2.36 100.00 50.00 140.00 170.00 1.60 0.45 0.25 -2.00 1.00 2.00 1.57\n");
  // Facing right is rotation_y 0; angles wrap into [-pi, pi].
  EXPECT_NEAR(kittiRow(labelled(1, cv::Rect2d(0, 0, 1, 1), 1), box3d({0, 1, 3}, {1, 0, 0}, 1, 1, 1), 0, 640, 480)
                  .rotation_y_rad, 0, 1e-12);
  const KittiRow w = kittiRow(labelled(1, cv::Rect2d(0, 0, 1, 1), 1), box3d({2, 1, 2}, {-1, 0, 1e-4}, 1, 1, 1), 0,
                              640, 480);
  EXPECT_NEAR(w.rotation_y_rad, -M_PI + 1e-4, 1e-6);
  EXPECT_NEAR(w.alpha_rad, -M_PI + 1e-4 - M_PI / 4 + 2 * M_PI, 1e-6);
}

TEST(KittiLabels, TruncationAndOcclusionLevels) {
  EXPECT_EQ(kittiTruncation(cv::Rect2d(0, 0, 640, 480), 640, 480), 0);
  EXPECT_EQ(kittiTruncation(cv::Rect2d(-1, 0, 100, 100), 640, 480), 1);
  EXPECT_EQ(kittiTruncation(cv::Rect2d(-50, 0, 100, 100), 640, 480), 1);   // half outside: not more
  EXPECT_EQ(kittiTruncation(cv::Rect2d(-51, 0, 100, 100), 640, 480), 2);
  // The border is truncation, not occlusion: half the box inside and half the points seen is
  // fully visible.
  EXPECT_EQ(kittiOcclusion(0.5, cv::Rect2d(-50, 0, 100, 100), 640, 480), 0);
  EXPECT_EQ(kittiOcclusion(0.9, cv::Rect2d(0, 0, 100, 100), 640, 480), 0);
  EXPECT_EQ(kittiOcclusion(0.89, cv::Rect2d(0, 0, 100, 100), 640, 480), 1);
  EXPECT_EQ(kittiOcclusion(0.5, cv::Rect2d(0, 0, 100, 100), 640, 480), 1);
  EXPECT_EQ(kittiOcclusion(0.49, cv::Rect2d(0, 0, 100, 100), 640, 480), 2);
  EXPECT_EQ(kittiOcclusion(0, cv::Rect2d(0, 0, 100, 100), 640, 480), 2);
  EXPECT_EQ(kittiOcclusion(0, cv::Rect2d(700, 0, 100, 100), 640, 480), 3);
}

TEST(KittiLabels, ReadBackAsWritten) {
  const fs::path file = fs::temp_directory_path() / ("followsim_kitti_" + std::to_string(::getpid()) + ".txt");
  std::vector<KittiRow> rows{
      kittiRow(labelled(3, cv::Rect2d(-20, 10, 60, 200), 0.3),
               box3d({-1.25, 0.98, 3.5}, {0.3, 0.1, -1}, 1.7, 0.55, 0.35), 7, 320, 240),
      kittiRow(labelled(1, cv::Rect2d(10, 10, 30, 90), 1), box3d({0.5, 1, 6}, {1, 0, 1}, 1.8, 0.6, 0.3), 8, 320, 240)};
  writeFileAtomic(file, kittiText(rows));
  const auto back = readKitti(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].frame, 7);
  EXPECT_EQ(back[0].track_id, 3);
  EXPECT_EQ(back[0].type, "Pedestrian");
  EXPECT_EQ(back[0].truncated, rows[0].truncated);
  EXPECT_EQ(back[0].occluded, rows[0].occluded);
  EXPECT_NEAR(back[0].location_C.x(), -1.25, 0.005);
  EXPECT_NEAR(back[0].rotation_y_rad, rows[0].rotation_y_rad, 0.005);
  EXPECT_NEAR(back[1].right, 40, 0.005);
  EXPECT_NEAR(back[1].height_m, 1.8, 0.005);
  // Written again from what was read, the text is the same.
  EXPECT_EQ(kittiText(back), kittiText(rows));
  std::ofstream(file) << kittiText(rows) << "9 1 Pedestrian 0 0 0.1 1 2 3 4 1.7 0.5 0.3 1 1\n";
  try {
    readKitti(file);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":3: 15 fields, a KITTI tracking row has 17");
  }
  fs::remove(file);
}

}  // namespace
}  // namespace followsim
