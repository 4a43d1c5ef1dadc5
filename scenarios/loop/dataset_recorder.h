#pragma once
// The observer behind `followsim dataset`: a labelled synthetic stereo sequence from one run.
//
// Layout of one sequence folder (N = 6-digit frame number from 000001; frame N is camera tick
// (N - 1) * every):
//   left/N.png, right/N.png      8-bit BGR stereo pair (rectified: parallel cameras)
//   depth/N.png                  16-bit left depth in millimetres along the optical axis,
//                                0 = no return; depths beyond 65.535 m saturate to 65535
//   disparity/N.png              16-bit KITTI disparity: value = disparity px * 256 (rounded),
//                                disparity = fx * baseline / depth, 0 = invalid (no depth); a
//                                disparity above 255.99 px saturates to 65535
//   mask/N.png, mask_right/N.png 16-bit instance masks of the left and right image: person
//                                index + 1 (the labels' mask_id), 0 = background
//   labels/N.json                frame number, tick, time, the robot's true pose (robot_world) and
//                                wheel odometry (odometry: x, y, yaw, v, omega, as the tracker got
//                                it; `followsim track` replays a sequence with it), and per person
//                                (see below)
//   calibration.yaml             StereoCalibration (OpenCV FileStorage)
//   camera_info_left.yaml, camera_info_right.yaml   ROS camera_info
//   gt/gt.txt, seqinfo.ini       MOTChallenge ground truth (amodal left boxes, as in the labels,
//                                of every person whose amodal box meets the image, with
//                                visibility = visible fraction); frame N is file N, from 1 as
//                                MOTChallenge counts
//   label_02/<sequence>.txt      KITTI tracking labels (<sequence>: this folder's name; KITTI's
//                                training/label_02/<sequence>.txt, so the label_02 folders of a
//                                dataset's sequences copied into one folder are KITTI's layout; the
//                                images stay left/N.png, KITTI frame N - 1): one row per person
//                                whose amodal left box meets the image (the rows of gt/gt.txt), 17
//                                columns (scenarios/datasets/dataset_formats.h, KittiRow): frame
//                                (0-based: KITTI's), track id (the mask id, as gt.txt), type
//                                Pedestrian, truncated 0/1/2 (the share of the amodal left box
//                                outside the image: none, at most 1/2, more), occluded 0/1/2 (the
//                                visible fraction over the share of the amodal box inside the
//                                image: >= 0.9, >= 0.5, less), alpha, the 2-D box (the amodal left
//                                box clipped to the image: left, top, right = x + w, bottom =
//                                y + h), the 3-D box's height, width and length (upright, along the
//                                person's heading, holding every drawn body part:
//                                sim/amodal_box.h personBox3d), its bottom centre x, y, z in the
//                                left camera frame (x right, y down, z forward) and rotation_y
//                                (about the camera's y axis; with a pitched camera the heading is
//                                taken in the camera's x-z plane)
//   groundtruth_rect.txt         OTB: the target's visible left box, 0,0,0,0 when the target's
//                                visible fraction is below kVisibleFraction (scenarios/metrics.h,
//                                as the closed-loop metrics score it); absent.txt: 1 on those lines
//   manifest.json                scenario, file, seed, software version, frames, every, tracker,
//                                complete (false until the run has finished), with
//                                `--randomize` what was drawn ("randomization", randomize.h),
//                                and for a sweep's variant its parameters ("sweep", sweep.h)
//
// Per person in labels/N.json: id, mask_id, target, visible_fraction, occluded, truncated,
// box_left / box_right, amodal_box_left / amodal_box_right, pelvis_camera_m, heading_camera_rad
// (the facing direction in the camera frame, atan2(x, z): 0 = facing away from the camera,
// +pi/2 = facing right), pelvis_world_m, heading_world_rad. Boxes are [x, y, w, h] in pixels,
// pixel (u, v) spanning [u, u + 1) x [v, v + 1), so all four are whole numbers:
//   box_*         visible box: the bounding box of the person's pixels in that image's instance
//                 mask (what shows, after occlusion and the image border); null when none shows.
//   amodal_box_*  full box: the bounding box of the pixels the person's rendering would cover
//                 with nothing in front of it and no image border (sim/amodal_box.h: the drawn
//                 geoms as MuJoCo tessellates them, clipped by the near plane, rasterized at
//                 pixel centres); not clipped to the image; null when the person covers no pixel
//                 centre (behind the camera). It holds the visible box, and is the same box where
//                 nothing hides or cuts the person (tests/scenarios/loop/labels_agree_test.cc).
// visible_fraction: the share of ~45 points on the centre lines of the body's parts whose left
// pixel shows the person (a point outside the image or hidden is not seen); not a pixel ratio.
// occluded: visible_fraction < kOccludedBelow (hidden in part by anything: another person, an
// obstacle or the image border); truncated: the amodal left box reaches past the image border
// (some of the pixels the person would cover lie outside the left image).
//
// Every file is written atomically (scenarios/results/output_files.h); the labels file is
// scenarios/datasets/labels_file.h's. With resume, a frame whose files all exist
// is not written again (the run itself still plays from the start: it is deterministic, so the
// frames would be identical); the per-sequence files are always rewritten at the end.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "scenarios/datasets/dataset_formats.h"
#include "scenarios/datasets/labels_file.h"
#include "scenarios/loop/runner.h"

namespace followsim {

// Below this visible fraction a person is labelled occluded.
inline constexpr double kOccludedBelow = 0.9;

struct DatasetOptions {
  int every = 1;             // write every K-th camera tick (>= 1)
  bool resume = false;       // keep frames whose files all exist
  std::string software_version;  // for the manifest
  std::string tracker;       // the tracker that drove the robot, for the manifest
  // Threads that encode and write frames while the run goes on (0: write in onFrame itself).
  // At most `writer_threads` * 2 frames wait in memory; a write error surfaces at the next
  // onFrame() or in finish(). onFrame() then only computes the labels and hands the writers
  // references to the frame's images (the loop never writes them again); depth in mm,
  // disparity, the labels' text and all encoding happen on the writers. Two suit a 2-core
  // machine: one keeps up with the renderer (by perf on hallway_corner_follow, a 640x480 frame
  // takes the writers about 7 ms of CPU, rendering and labelling it about 30), the second
  // absorbs bursts.
  int writer_threads = 2;
  // What domain randomization drew (scenarios/randomize.h), recorded in the manifest as
  // "randomization"; null (the default) for a scene as the scenario describes it.
  nlohmann::json randomization;
  // The sweep variant's parameters (scenarios/sweep.h), recorded in the manifest as "sweep";
  // null for a scenario file without sweep:.
  nlohmann::json sweep;
};

// The labels of the tick `view` shows, as frame number `frame` of a sequence (the dataset's
// labels/N.json; a snapshot's labels.json).
FrameLabels frameLabels(const TickView& view, int frame);

class DatasetRecorder : public RunObserver {
 public:
  // `dir` is the sequence folder; it and its subfolders are made in onStart(). Throws
  // std::invalid_argument for every < 1.
  DatasetRecorder(const std::filesystem::path& dir, const DatasetOptions& options);
  // Waits for the frames still being written (their errors are dropped: call finish() to see them).
  ~DatasetRecorder() override;
  DatasetRecorder(const DatasetRecorder&) = delete;
  DatasetRecorder& operator=(const DatasetRecorder&) = delete;

  void onStart(const ScenarioSpec& spec, const World& world) override;
  // Writes the frame's files (unless resumed), beside the tracker's work on this tick. Throws
  // OutputError naming the file it could not write.
  void onFrame(const TickView& view) override;
  bool wantsRightMask() const override { return true; }
  bool wantsAmodalBoxes() const override { return true; }

  // Waits for the frames being written, then writes the per-sequence files (MOT, OTB, seqinfo,
  // the completed manifest). Call after the run. Throws OutputError as onFrame() does.
  void finish();

  int framesWritten() const { return written_; }
  int framesSkipped() const { return skipped_; }  // resumed: all their files existed
  int frames() const { return static_cast<int>(otb_.size()); }
  // label_02/<the sequence folder's name>.txt in the sequence folder.
  std::filesystem::path kittiLabelFile() const;

 private:
  struct Writers;  // the writer threads and their queue
  void writeManifest(bool complete) const;
  std::vector<std::filesystem::path> frameFiles(int frame) const;

  std::filesystem::path dir_;
  DatasetOptions options_;
  nlohmann::json manifest_;
  StereoCalibration calibration_;
  std::string name_;
  double rate_hz_ = 15;
  int written_ = 0, skipped_ = 0;
  std::vector<MotRow> mot_;
  std::vector<KittiRow> kitti_;
  std::vector<std::optional<cv::Rect2d>> otb_;
  std::unique_ptr<Writers> writers_;
};

}  // namespace followsim
