#pragma once
// The per-frame labels of a dataset sequence, labels/NNNNNN.json (and a snapshot's labels.json):
// written by the loop's dataset and snapshot recorders, read by `track --sequence` (the robot's
// odometry and time per frame) and by anyone training on the dataset. What each field means is
// documented in scenarios/loop/dataset_recorder.h with the rest of the sequence layout.
//
// Boxes are [x, y, w, h] in 0-based pixels, null when there is none; positions metres; angles
// radians.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "tracking/types.h"

namespace followsim {

struct PersonLabel {
  std::string id;
  int mask_id = 0;  // value in the instance masks: index in people + 1
  bool target = false;
  double visible_fraction = 0;
  bool occluded = false;
  bool truncated = false;
  int visible_pixels_left = 0;
  std::optional<cv::Rect2d> box_left, box_right;                // visible boxes, from the masks
  // Full boxes: the pixels the person would cover unhidden, not clipped to the image.
  std::optional<cv::Rect2d> amodal_box_left, amodal_box_right;
  Eigen::Vector3d pelvis_camera_m{0, 0, 0};
  double heading_camera_rad = 0;  // atan2(x, z) of the facing direction in the camera frame
  Eigen::Vector3d pelvis_world_m{0, 0, 0};
  double heading_world_rad = 0;
};

struct FrameLabels {
  int frame = 0;           // 1-based frame number of the sequence
  std::int64_t tick = 0;   // camera tick of the run
  double time_s = 0;
  Eigen::Vector3d robot_world{0, 0, 0};  // x_m, y_m, yaw_rad: the robot's true pose
  Odometry odometry;       // the wheel odometry the tracker got with this frame (stamp_s = time_s)
  std::vector<PersonLabel> people;
};

// The file's text (JSON, one space of indent, keys sorted), with its newline.
std::string labelsText(const FrameLabels& labels);
// Reads a labels file. Files older than the "odometry" key give the true pose as odometry with
// zero velocities. Throws std::runtime_error naming the file and what is missing or malformed.
FrameLabels readLabels(const std::filesystem::path& file);

}  // namespace followsim
