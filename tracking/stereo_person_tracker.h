#pragma once
// Our stereo person tracker, built as STEVI's feedback loop: predict (constant-velocity Kalman
// filter on the ground plane, in the odometry frame) -> track (local appearance search around the
// prediction, HOG detections in a region around it every few frames) -> gate (patch stereo range
// against the predicted range, Mahalanobis gate, H-S histogram NCC) -> update (filter, and the
// appearance model only when the depth ratio R >= gamma). Without an acceptable candidate it
// coasts on the prediction (occluded). While it coasts with nothing inside the range gate, a
// candidate near the predicted bearing may restart the filter at its own range, as a lost track
// would re-acquire, since the predicted range may be one a person passing in front pulled away
// (never nearer than the gate, and with someone else about never nearer than the prediction).
// After lost_timeout_s it is lost and searches the whole frame, re-identifying the target by
// appearance, a clean range and plausible position.

#include <memory>
#include <string>

#include "tracking/appearance_model.h"
#include "tracking/ground_kalman.h"
#include "tracking/hog_person_detector.h"
#include "tracking/patch_disparity.h"
#include "tracking/tracker.h"

namespace followsim {

struct StereoPersonTrackerParams {
  CameraMount mount;               // left camera on the robot (ground plane)
  double camera_height_m = 1.0;    // left camera above the floor
  double default_person_height_m = 1.75;  // when the first box is cut off at the top
  double surface_to_centre_m = 0.0;  // added to the patch range (0: patch edges already read ~0.04 m deep)
  GroundKalmanParams kalman{3.0};  // people stop, start and sway: 3 m/s^2 white acceleration
  AppearanceParams appearance;
  PatchDisparityParams patches;
  HogDetectorParams hog;
  double min_width_m = 0.25;       // the output box's width follows the silhouette within these
  double max_width_m = 1.1;        // bounds (side views, strides, swinging arms), measured against
  double core_width_m = 0.16;      // the colours of a central strip this wide, and reaching at
  double depth_support_margin_m = 0.3;   // most this beyond the patches at the person's range
  double max_gain = 4;             // gain control undoes brightness changes up to this factor
  double lateral_sigma_px = 6;     // measurement noise of the box centre
  double disparity_sigma_px = 0.5; // measurement noise of the region disparity
  double range_sigma_floor_m = 0.1; // ... plus this in range: which part of the body the patches
                                   // see (chest, hip, a swinging arm) moves by about that
  double depth_gate_min_m = 0.3;   // candidates outside predicted range +- max(min, frac * range)
  double depth_gate_frac = 0.10;
  double depth_gate_growth_mps = 0.5;  // the gate widens by this per second unseen
  double cluster_fraction = 0.08;  // the range is the patch cluster within +- this share of disparity
  double bearing_only_after_s = 0.15;  // a candidate without a range counts only this soon after a fix
  double min_depth_ratio = 0.15;   // a candidate needs this share of patches at the gated depth
  double reacquire_depth_ratio = 0.5;  // ... and one that re-acquires a lost target, at its range
                                   // (a sliver beside an occluder mixes ranges: no fix to restart from)
  double reacquire_below_likelihood = 0.9;  // ... and below its feet nothing this target-like
                                   // (relative to the candidate: part of a nearer person)
  double gate_chi2 = 13.8;         // Mahalanobis gate (99.9 % for 2 degrees of freedom)
  double min_similarity = 0.4;     // appearance NCC a tracked candidate needs
  double reacquire_similarity = 0.75;  // ... and a candidate that re-acquires a lost target
  double max_target_speed_mps = 2.0;   // re-acquisition: reach from the last seen position
  double restart_nearer_m = 0.1;   // coasting re-acquisition within other_person_memory_s of a
  double other_person_memory_s = 1.0;  // candidate outside the gate (someone else at the target's
                                   // range): not nearer than the prediction by more than this
                                   // (nearer is that person passing in front)
  int hog_every_frames = 3;        // HOG around the prediction every n-th frame while tracking
  double search_margin_px = 24;    // local search: +- this plus 3 sigma of the prediction
  double lost_timeout_s = 1.5;     // occluded longer than this: lost
  double confidence_decay_s = 1.0; // confidence e-folding time while coasting
};

class StereoPersonTracker : public Tracker {
 public:
  explicit StereoPersonTracker(const TrackerContext& context,
                               const StereoPersonTrackerParams& params = {});
  ~StereoPersonTracker() override;
  std::string name() const override { return "stereo"; }

 protected:
  void doInit(const StereoFrame& frame, const cv::Rect2d& initial_box,
              const Odometry& odom) override;
  TargetEstimate doUpdate(const StereoFrame& frame, const Odometry& odom) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace followsim
