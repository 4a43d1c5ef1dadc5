#pragma once
// Per-person labels for one camera tick, from the world state and the rendered instance masks.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace followsim {

class World;

struct PersonTruth {
  std::string id;
  bool target = false;
  Eigen::Vector3d p_W_pelvis{0, 0, 0};  // world frame, metres
  Eigen::Vector3d p_C_pelvis{0, 0, 0};  // left camera frame (OpenCV axes), metres
  double heading_rad = 0;               // world frame, counter-clockwise from +x
  bool in_left = false;                 // some pixels visible in the left image
  cv::Rect2d box_left;                  // visible box from the left instance mask, pixels
  bool in_right = false;
  cv::Rect2d box_right;
  int pixels_left = 0;                  // visible pixel count in the left image
  // Amodal boxes (sim/amodal_box.h): the pixels the person would cover with nothing in front and
  // no image border, in the visible boxes' convention; equal to them where nothing hides or cuts
  // the person. nullopt when the person covers no pixel centre (behind the camera), or when
  // labelPeople() was asked for none.
  std::optional<cv::Rect2d> amodal_left, amodal_right;
  double visible_fraction = 0;          // 0..1: share of the body's skeleton points seen in the left image
};

// Labels every person; masks are instanceMaskFromDepth() output of this same state.
// Without a right mask (empty), in_right and box_right stay unset; without amodal_boxes,
// amodal_left and amodal_right (with many people they cost more than the rest of the labels).
std::vector<PersonTruth> labelPeople(const World& world, const cv::Mat& mask_left,
                                     const cv::Mat& mask_right, bool amodal_boxes = true);

}  // namespace followsim
