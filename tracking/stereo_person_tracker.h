#pragma once
// Our stereo person tracker, built as STEVI's feedback loop: predict (constant-velocity Kalman
// filter on the ground plane, in the odometry frame) -> track (local appearance search around the
// prediction, HOG detections in a region around it every few frames) -> gate (patch stereo range
// against the predicted range, Mahalanobis gate, H-S histogram NCC) -> update (filter, and the
// appearance model only when the depth ratio R >= gamma). Without an acceptable candidate it
// coasts on the prediction (occluded). While it coasts with nothing inside the range gate, a
// candidate near the predicted bearing may restart the filter at its own range, as a lost track
// would re-acquire, since the predicted range may be one a person passing in front pulled away
// or the target stopped while the prediction walked on (never nearer than the target could have
// come since it was seen, and with someone else about never nearer than the prediction).
// After lost_timeout_s it is lost and searches the whole frame, re-identifying the target by
// appearance, a clean range and plausible position.

#include <memory>
#include <string>
#include <vector>

#include "tracking/appearance_model.h"
#include "tracking/ground_kalman.h"
#include "tracking/hog_person_detector.h"
#include "tracking/other_people.h"
#include "tracking/stereo_range.h"
#include "tracking/tracker.h"

namespace followsim {

// The camera's pose on the robot comes from the calibration (StereoCalibration::mount). Sizes in
// the image are derived from the intrinsics: lengths in metres at the person's range, shares of a
// box, or angles (radians; pixels = fx * angle, rounded to whole pixels), so that any resolution
// works. The defaults' pixel figures quoted are those at 640x480 with a 60 degree field of view
// (fx = fy = 415.7 px).
struct StereoPersonTrackerParams {
  double default_person_height_m = 1.75;  // when the first box is cut off at the top
  double min_person_height_m = 1.0;       // the person's height measured at init is clamped to
  double max_person_height_m = 2.2;       // these
  double min_person_width_m = 0.3;        // ... and the person's width
  double max_person_width_m = 1.0;
  double pelvis_height_frac = 0.53;       // the tracked point (pelvis): share of the height above the floor
  double head_above_shirt_frac = 0.17;    // head top above the shirt top, share of the height (until measured)
  double min_head_above_shirt_m = 0.1;    // ... measured at init, clamped to these
  double max_head_above_shirt_m = 0.5;
  double box_cut_off_border_px = 1;       // a first box whose top is within this of row 0 is cut off
  double surface_to_centre_m = 0.0;  // added to the patch range (0: patch edges already read ~0.04 m deep)
  GroundKalmanParams kalman{3.0};  // people stop, start and sway: 3 m/s^2 white acceleration
  AppearanceParams appearance;
  StereoRangeParams stereo;        // the patch grid and the region range (the fallback)
  HogDetectorParams hog;
  OtherPeopleParams others;        // tracks of the other people near the target
  int scan_hits = 4;               // look-alikes looked for across the image each frame
  double scan_min_similarity = 0.6;  // ... and how much like the target they must look
  double other_min_depth_ratio = 0.5;  // a detection of someone else needs this share of its
                                   // patches at its range (a compact person, not a mix of ranges)
  double min_width_m = 0.25;       // the output box's width follows the silhouette within these
  double max_width_m = 1.1;        // bounds (side views, strides, swinging arms), measured against
  double core_width_m = 0.16;      // the colours of a central strip this wide, and reaching at
  double depth_support_margin_m = 0.3;   // most this beyond the patches at the person's range
  double silhouette_gap_rad = 0.0072;    // a wider run of columns without person colours ends the
                                   // silhouette (3 px; the gap beside a swinging arm does not)
  double max_gain = 4;             // gain control undoes brightness changes up to this factor
  double lateral_sigma_rad = 0.0144;  // measurement noise of the box centre (6 px)
  double disparity_sigma_px = 0.5; // measurement noise of the region disparity (the matcher's
                                   // sub-pixel precision: pixels at any resolution)
  double range_sigma_floor_m = 0.1; // ... plus this in range: which part of the body the patches
                                   // see (chest, hip, a swinging arm) moves by about that
  double bearing_only_range_sigma_m = 1.0;  // range noise of a bearing-only measurement

  // The region whose patches measure the range (torso and legs, inside the silhouette), shares
  // of the person's box: left edge, top edge, width, height.
  double depth_region_left_frac = 0.2;
  double depth_region_top_frac = 0.15;
  double depth_region_width_frac = 0.6;
  double depth_region_height_frac = 0.75;
  double min_surface_range_m = 0.3;      // nearest range the patches are searched at
  double disparity_search_gates = 2;     // with a prediction, patches are searched within this many
  double disparity_search_margin_m = 0.5;  // gates plus this of the predicted range
  double search_min_range_m = 0.5;       // without a prediction, in [min, max]
  double search_max_range_m = 15.0;
  double max_disparity_width_frac = 0.6; // never disparities above this share of the image width
  double patch_edge_margin_rad = 0.019;  // a patch this near the left image's first d columns has
                                   // no match at the person's disparity d (8 px; about half a patch)
  double min_disparity_tolerance_px = 1.0;  // disparity tolerances are at least this (the
                                   // matcher's sub-pixel precision, a pixel size at any resolution)
  int min_range_patches = 3;       // patches a range needs (or a majority of the few textured ones)
  double above_occluder_min_frac = 0.2;  // ... or, hidden below by something nearer, this share
                                   // of the box above it with min_range_patches at the range
  double max_occluder_frac = 0.25; // bearing-only only while at most this share of the patches
                                   // (at least one) is nearer than the gate

  double depth_gate_min_m = 0.3;   // candidates outside predicted range +- max(min, frac * range)
  double depth_gate_frac = 0.10;
  double depth_gate_growth_mps = 0.5;  // the gate widens by this per second unseen
  double cluster_fraction = 0.08;  // the range is the patch cluster within +- this share of disparity
  double bearing_only_after_s = 0.15;  // a candidate without a range counts only this soon after a fix,
  double close_up_range_m = 1.5;   // ... or, predicted this near, while it looks like the target
                                   // as a re-acquisition must and nothing nearer is in it
  double close_up_background_m = 1.0;  // ... and fewer than min_range_patches of its patches match
                                   // this much farther than the prediction (what lies behind
                                   // shows through: no person stands that close)
  double min_depth_ratio = 0.15;   // a candidate needs this share of patches at the gated depth
  double reacquire_depth_ratio = 0.5;  // ... and one that re-acquires a lost target, at its range
                                   // (a sliver beside an occluder mixes ranges: no fix to restart from)
  double reacquire_below_similarity = 0.9;  // ... and below its feet nothing this like the
                                   // target's lower body (relative to the candidate's own: part
                                   // of a nearer person)
  double below_feet_gap_frac = 0.02;     // the band below the feet starts this share of the box
  double below_feet_height_frac = 0.2;   // height below the box and is this share of it high
  double gate_chi2 = 13.8;         // Mahalanobis gate (99.9 % for 2 degrees of freedom)
  double min_similarity = 0.4;     // appearance NCC a tracked candidate needs
  double reacquire_similarity = 0.75;  // ... and a candidate that re-acquires a lost target, or
  double strict_after_unseen_s = 0.3;  // one after the target was unseen longer than this
  double max_target_speed_mps = 2.0;   // re-acquisition: reach from the last seen position
  double reacquire_reach_slack_m = 0.5;  // ... plus this
  // A coasting track's restart (re-acquisition at the candidate's own range): within
  // other_person_memory_s of a candidate outside the gate that looks like the target (someone
  // else at the target's range), not nearer than the prediction by more than restart_nearer_m
  // (nearer is that person passing in front); else, with another person's track within
  // restart_clear_m of the candidate, not nearer than the gate (that person may hide the
  // target); with nobody about, nearer than the gate by as much as max_target_speed_mps walks
  // in the time unseen (the prediction walked on while the target stopped or turned back).
  double restart_nearer_m = 0.1;
  double other_person_memory_s = 1.0;
  double restart_clear_m = 1.0;
  // Candidate score: likelihood + w_sim * similarity + w_ratio * depth ratio - w_d2 * Mahalanobis^2.
  double score_similarity_weight = 0.25;
  double score_depth_ratio_weight = 0.1;
  double score_mahalanobis_weight = 0.005;
  double confidence_similarity_weight = 0.5;  // confidence: this * similarity + the rest * depth ratio

  // Apparent height (squatting): from the shirt's top row, searched from this share of the
  // standing box above its top to this share below (at init: init's share).
  double shirt_search_above_frac = 0.1;
  double shirt_search_below_frac = 0.65;
  double shirt_search_below_init_frac = 0.6;
  double shirt_top_border_px = 2;  // a shirt top within this of row 0 is out of view
  double min_apparent_height_frac = 0.5;   // apparent height within these shares of the height
  double max_apparent_height_frac = 1.05;
  double height_smoothing = 0.6;   // share of a new apparent height taken per frame
  // A shirt top below this share of the height is a squat only when the head's colours cover
  // at least squat_head_share of a central strip (core_width_m) as tall as the head just above
  // it: a squatting person's head sits on the shirt, while a shirt washed out by a bright
  // light leaves the shirt colours low on the body with no head above them.
  double squat_check_frac = 0.9;
  double squat_head_share = 0.05;
  // The head's colours (for the silhouette): a strip of the first box, shares of it.
  double head_strip_left_frac = 0.3;
  double head_strip_width_frac = 0.4;
  double head_strip_height_frac = 0.1;

  double min_predicted_range_m = 0.4;  // the prediction is never nearer than this
  int search_hits = 3;             // appearance placements per frame while tracking
  int lost_hits_per_range = 2;     // ... and per range of lost_search_ranges_m when lost
  // When lost, the appearance search looks for people at these ranges, HOG for people of the
  // default height at these (one per frame, in turn; near, middle, far).
  std::vector<double> lost_search_ranges_m{1.5, 2.5, 4.0, 6.5, 10.0};
  std::vector<double> lost_hog_ranges_m{2.205, 3.3, 5.2};  // 330, 220, 140 px tall
  int hog_every_frames = 3;        // HOG around the prediction every n-th frame while tracking
  double search_margin_rad = 0.058;  // local search: +- this (24 px) plus 3 sigma of the prediction,
  double min_search_shift_rad = 0.024;     // at least this (10 px) and this share of the box width,
  double min_search_shift_box_frac = 0.3;
  double max_search_shift_width_frac = 0.5;  // at most this share of the image width
  double roi_above_frac = 0.1;     // the colour region reaches this share of the box above it
  double roi_half_width_frac = 0.8;  // ... and this share of max_width_m either side (beyond the
                                   // shift): room for visibleWidth()'s background strips
  double hog_roi_margin_rad = 0.0385;  // HOG region: the search region plus this (16 px) either side,
  double hog_roi_above_frac = 0.15;    // from this share of the box above it,
  double hog_roi_height_frac = 1.3;    // this share of the box high
  double duplicate_frac = 0.15;    // a HOG hit this near (share of its width) an appearance hit is one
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
