#include "tracking/stereo_person_tracker.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>


namespace followsim {

namespace {
cv::Rect2d clipped(const cv::Rect2d& r, const cv::Mat& image) {
  return r & cv::Rect2d(0, 0, image.cols, image.rows);
}
}  // namespace

struct StereoPersonTracker::Impl {
  StereoPersonTrackerParams p;
  StereoCalibration calib;
  StereoRange range;
  GroundKalman kalman;
  AppearanceModel appearance;
  HogPersonDetector hog;
  OtherPeople others;  // everyone near the target who is not the target

  double person_height_m = 1.75;
  double person_width_m = 0.5;
  double apparent_height_m = 1.75;  // the standing height, or less while squatting
  double head_above_shirt_m = 0.3;  // top of the head above the top of the shirt
  double last_stamp_s = 0;
  double last_seen_s = 0;
  double last_range_s = 0;
  Eigen::Vector2d last_seen_O{0, 0};
  std::int64_t frames = 0;
  TrackState state = TrackState::kTracking;
  double last_confidence = 1;
  double reference_brightness = 0;  // the first frame's, for gain control
  cv::Mat head_colours;             // of the first frame's head (skin, hair): for the silhouette
  // When a candidate like the target was last outside the gate: someone else near.
  double other_seen_s = -1e9;

  struct Candidate {
    cv::Rect2d hit_box;  // as the search or the detector found it
    cv::Rect2d box;     // full (unclipped) person box at the measured range
    double u_px = 0;    // centre column
    double z_m = 0;     // range of the person's centre
    double ratio = 0;   // depth ratio R
    double similarity = -1;
    double likelihood = 0;
    double height_m = 0;  // apparent height
    double d2 = 0;      // Mahalanobis distance squared
    Eigen::Vector2d p_O{0, 0};
    Eigen::Matrix2d R_O = Eigen::Matrix2d::Identity();
    PartHistograms parts;
    double score = -std::numeric_limits<double>::infinity();
    cv::Vec2d support{0, -1};  // columns spanned by patches at the person's range (empty: lo > hi)
    bool bearing_only = false;
  };

  Impl(const TrackerContext& c, const StereoPersonTrackerParams& params)
      : p(params),
        calib(c.calibration),
        range(c.calibration, params.stereo),
        kalman(params.kalman),
        appearance(params.appearance),
        hog(params.hog),
        others(params.others) {}

  double fB() const { return calib.intrinsics.fx * calib.baseline_m; }
  double pelvisHeight() const { return p.pelvis_height_frac * person_height_m; }
  // An angle as whole pixels across the image.
  double pixels(double angle_rad) const { return std::round(angle_rad * calib.intrinsics.fx); }

  // The mounted camera's view of a person standing upright on the floor. The person is a
  // vertical line `ahead_m` horizontally ahead of the camera's optical centre; with a level
  // camera, ahead_m is the camera depth z of every point on it. (The products with cos and sin
  // of a zero pitch are exact, so a level camera gets the plain formulas' values.)
  double cosPitch() const { return std::cos(calib.mount.pitch_rad); }
  double sinPitch() const { return std::sin(calib.mount.pitch_rad); }
  // Camera-frame y and z of the line's point height_m above the floor.
  Eigen::Vector2d lineYZ(double ahead_m, double height_m) const {
    const double below = calib.mount.height_m - height_m;
    return {cosPitch() * below - sinPitch() * ahead_m, cosPitch() * ahead_m + sinPitch() * below};
  }
  // The line through the pelvis that the camera sees at depth z_m.
  double aheadOfPelvisAt(double z_m) const {
    return cosPitch() * z_m - sinPitch() * pelvisYAt(z_m);
  }
  // Camera-frame y of the point at pelvis height and depth z_m.
  double pelvisYAt(double z_m) const {
    return (calib.mount.height_m - pelvisHeight() - sinPitch() * z_m) / cosPitch();
  }
  // Height above the floor where the ray through image row v_px meets the line.
  double heightAtRow(double v_px, double ahead_m) const {
    const auto& K = calib.intrinsics;
    const double c = cosPitch(), s = sinPitch();
    return calib.mount.height_m -
           ((v_px - K.cy) * ahead_m / K.fy * c + s * ahead_m) / (c - s * (v_px - K.cy) / K.fy);
  }
  // Height between the points of the line seen at rows top_px and bottom_px.
  double heightBetweenRows(double top_px, double bottom_px, double ahead_m) const {
    const auto& K = calib.intrinsics;
    const double c = cosPitch(), s = sinPitch();
    return (bottom_px - top_px) * ahead_m / K.fy /
           ((c - s * (top_px - K.cy) / K.fy) * (c - s * (bottom_px - K.cy) / K.fy));
  }

  // The person's full box (may extend past the image) centred at column u, range z: from the
  // head's and the feet's rows (the person standing on the floor, height_m tall).
  cv::Rect2d boxAt(double u_px, double z_m) const { return boxAt(u_px, z_m, apparent_height_m); }
  cv::Rect2d boxAt(double u_px, double z_m, double height_m) const {
    const auto& K = calib.intrinsics;
    const double ahead = aheadOfPelvisAt(z_m);
    const Eigen::Vector2d head = lineYZ(ahead, height_m), feet = lineYZ(ahead, 0.0);
    const double top = K.cy + K.fy * head.x() / head.y();
    const double bottom = K.cy + K.fy * feet.x() / feet.y();
    const double w = K.fx * person_width_m / z_m;
    return cv::Rect2d(u_px - 0.5 * w, top, w, bottom - top);
  }
  // Region whose patches measure the person's range: torso and legs, inside the silhouette.
  cv::Rect2d depthRegion(const cv::Rect2d& box) const {
    return cv::Rect2d(box.x + p.depth_region_left_frac * box.width,
                      box.y + p.depth_region_top_frac * box.height,
                      p.depth_region_width_frac * box.width, p.depth_region_height_frac * box.height);
  }
  Eigen::Matrix2d measurementCov(double z_m, const Odometry& odom) const {
    const double sx = z_m * pixels(p.lateral_sigma_rad) / calib.intrinsics.fx;
    const double sz = z_m * z_m * p.disparity_sigma_px / fB() + p.range_sigma_floor_m;
    return cameraCovarianceToOdom(sx, sz, odom, calib.mount);
  }
  // The person's pelvis seen at column u_px and depth z_m, camera frame.
  Eigen::Vector3d cameraPoint(double u_px, double z_m) const {
    const auto& K = calib.intrinsics;
    return {(u_px - K.cx) * z_m / K.fx, pelvisYAt(z_m), z_m};
  }

  // What measureRange() read from a box's patches.
  struct RangeReading {
    bool valid = false;        // a usable range
    double z_m = 0;            // of the person's centre
    double ratio = 0;          // depth ratio R: share of the patches at that range (set when invalid too)
    int samples = 0;           // textured, matched patches
    int inliers = 0;           // of them, at the range
    int closer = 0;            // of them, nearer than the gate: an occluder (with a prediction only)
    double closer_top_px = std::numeric_limits<double>::infinity();  // the topmost one's centre row
    double closer_z_m = 0;     // the range most of them agree on (only with fewer than
                               // min_range_patches at the range: else 0)
    cv::Vec2d support{0, -1};  // columns the patches at the range span (lo > hi: too few of them)
    bool above_occluder = false;  // read from the part of the box above an occluder
  };

  // Range of the person in box: the tightest patch cluster within the gate around expected_z_m
  // (when > 0), or the dominant disparity otherwise. A shorter person or furniture in front may
  // hide the body from some row down: then the range comes from the part of the box above the
  // topmost nearer patch (head and shoulders), when at least above_occluder_min_frac of the box
  // shows there, and its depth ratio counts the hidden patches too (an occluded view: not learned).
  // The occluder must stand nearer than the target could have come since its last range (else
  // the nearer patches may be the target itself, come nearer than its prediction).
  RangeReading measureRange(const StereoFrame& frame, const cv::Rect2d& box, double expected_z_m,
                            double gate_m) {
    const cv::Rect2d region = depthRegion(box);
    const RangeReading out = readRange(frame, region, expected_z_m, gate_m);
    const double reach = gate_m + p.max_target_speed_mps * (frame.stamp_s - last_range_s);
    if (expected_z_m <= 0 || out.valid || out.closer_z_m <= 0 || out.closer_z_m > expected_z_m - reach)
      return out;
    const double cut = out.closer_top_px - 0.5 * region.height / range.params().grid.grid_rows;
    if (cut - box.y < p.above_occluder_min_frac * box.height) return out;
    RangeReading above = readRange(frame, cv::Rect2d(region.x, box.y, region.width, cut - box.y),
                                   expected_z_m, gate_m);
    if (above.inliers < p.min_range_patches) return out;
    above.ratio = static_cast<double>(above.inliers) / (above.samples + out.closer);
    above.closer += out.closer;
    above.above_occluder = true;
    return above;
  }

  // What the patches of one region read (measureRange() without the part above an occluder).
  RangeReading readRange(const StereoFrame& frame, const cv::Rect2d& region, double expected_z_m,
                         double gate_m) {
    RangeReading out;
    double d_lo, d_hi;
    if (expected_z_m > 0) {
      const double zs = std::max(p.min_surface_range_m, expected_z_m - p.surface_to_centre_m);
      d_lo = fB() / (zs + p.disparity_search_gates * gate_m + p.disparity_search_margin_m);
      d_hi = fB() / std::max(p.min_surface_range_m,
                             zs - p.disparity_search_gates * gate_m - p.disparity_search_margin_m);
    } else {
      d_lo = fB() / p.search_max_range_m;
      d_hi = fB() / p.search_min_range_m;
    }
    d_hi = std::min(d_hi, p.max_disparity_width_frac * frame.left.cols);
    auto samples = range.patches(frame, region, d_lo, d_hi);
    DepthAgreement a;
    if (expected_z_m > 0) {
      const double zs = std::max(p.min_surface_range_m, expected_z_m - p.surface_to_centre_m);
      const double d_ref = fB() / zs;
      const double tol = std::max(p.min_disparity_tolerance_px, d_ref - fB() / (zs + gate_m));
      // The person is the tightest well-supported cluster inside the gate; the median of the
      // whole gate would drift with background or an occluder that falls inside it.
      // A patch whose match at the person's disparity would lie left of the right image (the
      // left image's first d columns) can only match something farther: not a measurement.
      const double edge_margin = pixels(p.patch_edge_margin_rad);
      std::erase_if(samples, [&](const PatchSample& s) { return s.centre.x < d_ref + tol + edge_margin; });
      std::vector<PatchSample> in_gate;
      for (const auto& s : samples)
        if (std::abs(s.disparity_px - d_ref) <= tol) in_gate.push_back(s);
      a = dominantDisparity(in_gate, std::max(p.min_disparity_tolerance_px, p.cluster_fraction * d_ref));
      std::vector<PatchSample> closer;
      for (const auto& s : samples) {
        if (s.disparity_px <= d_ref + tol) continue;
        closer.push_back(s);
        out.closer_top_px = std::min(out.closer_top_px, s.centre.y);
      }
      out.closer = static_cast<int>(closer.size());
      // The occluder's range matters only to a reading without a range (measureRange()), which
      // has fewer than min_range_patches at the range.
      if (a.inliers < p.min_range_patches) {
        const DepthAgreement occluder = dominantDisparity(closer, std::max(p.min_disparity_tolerance_px,
                                                                           p.cluster_fraction * d_ref));
        if (occluder.disparity_px > 0) out.closer_z_m = fB() / occluder.disparity_px + p.surface_to_centre_m;
      }
      a.samples = static_cast<int>(samples.size());
      a.ratio = samples.empty() ? 0 : static_cast<double>(a.inliers) / samples.size();
    } else {
      a = dominantDisparity(samples, p.min_disparity_tolerance_px);
    }
    out.ratio = a.ratio;
    out.samples = a.samples;
    out.inliers = a.inliers;
    if (a.inliers >= p.min_range_patches) {
      const double tol = std::max(p.min_disparity_tolerance_px, p.cluster_fraction * a.disparity_px);
      out.support = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
      for (const auto& s : samples)
        if (std::abs(s.disparity_px - a.disparity_px) <= tol)
          out.support = {std::min(out.support[0], s.centre.x), std::max(out.support[1], s.centre.x)};
    }
    if ((a.inliers >= p.min_range_patches || (a.inliers >= 1 && 2 * a.inliers >= a.samples)) &&
        a.disparity_px > 0) {
      out.valid = true;
      out.z_m = fB() / a.disparity_px + p.surface_to_centre_m;
      return out;
    }
    // No textured patches at all: ask the region matcher, if it has an answer.
    if (samples.size() < static_cast<std::size_t>(p.min_range_patches)) {
      const RegionRange rr = range.measure(frame, region);
      if (rr.valid && rr.depth_m > 0) {
        out.valid = true;
        out.z_m = rr.depth_m + p.surface_to_centre_m;
        out.ratio = rr.confidence;
      }
    }
    return out;
  }

  // Follows the top of the shirt so that the box shrinks while the person squats.
  // Returns the apparent height for a person box at range z_m (the current one when the shirt
  // top is not in view).
  double measureHeight(const cv::Rect2d& box, double z_m) const {
    const cv::Rect2d standing = boxAt(box.x + 0.5 * box.width, z_m, person_height_m);
    const double shirt =
        appearance.shirtTop(standing, standing.y - p.shirt_search_above_frac * standing.height,
                            standing.y + p.shirt_search_below_frac * standing.height);
    if (shirt <= p.shirt_top_border_px) return apparent_height_m;
    const double shirt_height_m = heightAtRow(shirt, aheadOfPelvisAt(z_m));
    const double h = std::clamp(shirt_height_m + head_above_shirt_m,
                                p.min_apparent_height_frac * person_height_m,
                                p.max_apparent_height_frac * person_height_m);
    // Not a squat without the head on the shirt (a shirt washed out by a bright light).
    if (h < p.squat_check_frac * person_height_m &&
        headShareAbove(shirt, box.x + 0.5 * box.width, z_m) < p.squat_head_share)
      return apparent_height_m;
    return apparent_height_m + p.height_smoothing * (h - apparent_height_m);
  }

  // Share of the head's colours (histogram intersection) in a central strip as tall as the
  // head just above row_px; 0 when the strip has no pixels in the frame's region, 1 when the
  // first frame showed no head to learn from.
  double headShareAbove(double row_px, double u_px, double z_m) const {
    if (cv::sum(head_colours)[0] <= 0) return 1;
    const auto& K = calib.intrinsics;
    const double head_px = K.fy * head_above_shirt_m / z_m, half = 0.5 * K.fx * p.core_width_m / z_m;
    const cv::Mat above = appearance.colours(cv::Rect2d(u_px - half, row_px - head_px, 2 * half, head_px));
    if (cv::sum(above)[0] <= 0) return 0;
    cv::Mat both;
    cv::min(above, head_colours, both);
    return cv::sum(both)[0];
  }

  // Undoes a global change of illumination (lights dimmed or brightened), as a camera's
  // automatic exposure would: the brightness of the whole frame against the first one's.
  double gain(const cv::Mat& img) const {
    const double now = AppearanceModel::meanBrightness(img);
    if (reference_brightness <= 0 || now <= 0) return 1.0;
    return std::clamp(reference_brightness / now, 1.0 / p.max_gain, p.max_gain);
  }

  // The box narrowed or widened to the person's silhouette in this frame (a side view is
  // narrower than the first view, a stride or a swinging arm wider); the box as given when the
  // frame has nothing to measure there.
  // support: columns spanned by patches at the person's range; the silhouette reaches at most
  // depth_support_margin_m beyond them (a neighbour in similar colours is not the person).
  cv::Rect2d visibleWidth(const cv::Rect2d& box, double u_px, double z_m, cv::Vec2d support) const {
    const double fx = calib.intrinsics.fx;
    double left = 0, right = 0;
    if (!appearance.silhouetteExtent(u_px, box.y, box.br().y, 0.5 * fx * p.core_width_m / z_m,
                                     0.5 * fx * p.max_width_m / z_m, &left, &right, head_colours,
                                     static_cast<int>(pixels(p.silhouette_gap_rad))))
      return box;
    if (support[0] <= support[1]) {
      const double margin = fx * p.depth_support_margin_m / z_m;
      left = std::max(left, support[0] - margin);
      right = std::min(right, support[1] + margin);
    }
    const double min_w = fx * p.min_width_m / z_m;
    if (right - left < min_w) {
      const double mid = 0.5 * (left + right);
      left = mid - 0.5 * min_w;
      right = mid + 0.5 * min_w;
    }
    return cv::Rect2d(left, box.y, right - left, box.height);
  }

  void init(const StereoFrame& frame, const cv::Rect2d& box, const Odometry& odom) {
    const auto& K = calib.intrinsics;
    const RangeReading r = measureRange(frame, box, 0, 0);
    // Without stereo, the range from the box height, assuming a default person.
    const double z = r.valid ? r.z_m : K.fy * p.default_person_height_m / std::max(1.0, box.height);
    const double u = box.x + 0.5 * box.width;
    // The box's top row is the head's: its height on the person's line, found through the
    // default person's pelvis (this one's is not known yet; a level camera's line does not
    // depend on it).
    const bool cut_off = box.y <= p.box_cut_off_border_px;
    person_height_m = p.default_person_height_m;
    if (!cut_off) person_height_m = heightAtRow(box.y, aheadOfPelvisAt(z));
    person_height_m = std::clamp(person_height_m, p.min_person_height_m, p.max_person_height_m);
    person_width_m = std::clamp(box.width * z / K.fx, p.min_person_width_m, p.max_person_width_m);
    apparent_height_m = person_height_m;
    head_above_shirt_m = p.head_above_shirt_frac * person_height_m;
    kalman = GroundKalman(p.kalman);
    kalman.init(cameraToOdom(cameraPoint(u, z), odom, calib.mount), measurementCov(z, odom));
    const cv::Rect2d full = boxAt(u, z);
    appearance = AppearanceModel(p.appearance);
    reference_brightness = AppearanceModel::meanBrightness(frame.left);
    appearance.setFrame(frame.left, cv::Rect(clipped(full | box, frame.left)));
    appearance.init(appearance.describe(full));
    // Close up the head is out of view, and the arms' skin would be in no strip of clothes.
    head_colours = appearance.colours(cv::Rect2d(box.x + p.head_strip_left_frac * box.width, box.y,
                                                 p.head_strip_width_frac * box.width,
                                                 p.head_strip_height_frac * box.height));
    other_seen_s = -1e9;
    others.clear();
    others.predict(frame.stamp_s);
    appearance.search(full, 0, 1);
    const double shirt =
        appearance.shirtTop(full, full.y - p.shirt_search_above_frac * full.height,
                            full.y + p.shirt_search_below_init_frac * full.height);
    if (!cut_off && shirt > box.y)
      head_above_shirt_m = std::clamp(heightBetweenRows(box.y, shirt, aheadOfPelvisAt(z)),
                                      p.min_head_above_shirt_m, p.max_head_above_shirt_m);
    last_stamp_s = last_seen_s = last_range_s = frame.stamp_s;
    last_seen_O = kalman.position();
    frames = 0;
    state = TrackState::kTracking;
    last_confidence = 1;
  }

  void evaluate(const StereoFrame& frame, const Odometry& odom, Candidate& c, double z_pred,
                double gate_m, bool lost, double t_unseen) {
    const RangeReading r = measureRange(frame, c.box, lost ? 0 : z_pred, gate_m);
    bool stale_bearing_only = false;
    c.support = r.support;
    double z = r.z_m;
    const double ratio = r.ratio;
    bool bearing_only = false;
    if (!r.valid) {
      // Too little texture for a range (smooth clothes close up): a bearing-only measurement at
      // the predicted range, only while the track is fresh and when nothing nearer stands in
      // the box (an occluder). Close up, where smooth clothes fill every patch, the range may
      // stay unmeasurable for long: there it counts for as long as it looks clearly like the
      // target, nothing nearer stands in it at all and the image's side does not cut it (a
      // target leaving the view must not be held there).
      const int occluders = std::max(1, static_cast<int>(p.max_occluder_frac * r.samples));
      const bool fresh = frame.stamp_s - last_range_s <= p.bearing_only_after_s;
      const bool inside = c.box.x >= 0 && c.box.br().x <= frame.left.cols;
      const bool close_up = z_pred <= p.close_up_range_m && r.closer == 0 && inside;
      if (lost || !(fresh || close_up) || r.closer > occluders) return;
      stale_bearing_only = !fresh;
      // A person that close fills the box: patches that match far behind it are what it would
      // hide (the target itself, farther off than a look-alike dragged the prediction, or a
      // background in its colours).
      if (stale_bearing_only) {
        const auto behind = range.patches(frame, depthRegion(c.box), fB() / p.search_max_range_m,
                                          fB() / (z_pred + p.close_up_background_m));
        if (static_cast<int>(behind.size()) >= p.min_range_patches) return;
      }
      bearing_only = true;
      c.bearing_only = true;
      z = z_pred;
    }
    if (!lost && std::abs(z - z_pred) > gate_m) return;
    if (!lost && !bearing_only && ratio < p.min_depth_ratio) return;
    if (lost && ratio < p.reacquire_depth_ratio) return;
    // Above an occluder the box's colours are mostly the occluder's: the bearing is that of
    // the patches at the target's range (its head and shoulders).
    if (r.above_occluder) c.u_px = 0.5 * (r.support[0] + r.support[1]);
    c.z_m = z;
    c.ratio = ratio;
    c.height_m = measureHeight(c.box, z);
    c.box = boxAt(c.u_px, z, c.height_m);
    c.p_O = cameraToOdom(cameraPoint(c.u_px, z), odom, calib.mount);
    c.R_O = measurementCov(z, odom);
    if (bearing_only) {
      const double sx = z * pixels(p.lateral_sigma_rad) / calib.intrinsics.fx;
      c.R_O = cameraCovarianceToOdom(sx, p.bearing_only_range_sigma_m, odom, calib.mount);
      c.ratio = 0;  // never learn from it
    }
    if (lost) {
      if ((c.p_O - last_seen_O).norm() > p.reacquire_reach_slack_m + p.max_target_speed_mps * t_unseen)
        return;
    } else {
      c.d2 = kalman.mahalanobis2(c.p_O, c.R_O);
    }
    c.parts = appearance.describe(c.box);
    c.similarity = appearance.similarity(c.parts);
    // Outside the gate it is not the target; whether it looks like it tells someone else at the
    // target's range from a textured background.
    if (!lost && c.d2 > p.gate_chi2) return;
    // Close up one body part may be out of the image, and the other's colours alone are weak
    // evidence (a wall can share a shirt's colours): enough only for a track that is held,
    // with a range measured at the prediction.
    if (!c.parts.valid() && (lost || bearing_only)) return;
    // Unseen for a while, the target's gates have grown to hold other people and things: the
    // candidate must look like the target as a re-acquisition must.
    const bool strict = lost || stale_bearing_only || t_unseen > p.strict_after_unseen_s;
    if (c.similarity < (strict ? p.reacquire_similarity : p.min_similarity)) return;
    c.likelihood = appearance.likelihood(c.box);
    if (lost) {
      // A person at this range stands on the floor at the box's bottom: when what lies below
      // has the colours of the target's lower body as much as the box's own lower body, the
      // box holds part of a nearer person (one stepping out from behind an occluder, matched
      // at a smaller size), not a whole one farther away. (Histograms, not the search's
      // likelihood, whose weights hold only for the rows it searched: below them a floor can
      // score as high as the person.)
      const cv::Rect2d below(c.box.x, c.box.br().y + p.below_feet_gap_frac * c.box.height, c.box.width,
                             p.below_feet_height_frac * c.box.height);
      const cv::Mat& pants = appearance.model().lower;
      if (below.br().y <= frame.left.rows &&
          AppearanceModel::ncc(pants, appearance.colours(below)) >
              p.reacquire_below_similarity * AppearanceModel::ncc(pants, c.parts.lower))
        return;
    }
    c.score = c.likelihood + p.score_similarity_weight * c.similarity +
              p.score_depth_ratio_weight * ratio - p.score_mahalanobis_weight * c.d2;
  }

  // A candidate that passed the target's gates but that another person's track explains better
  // (nearer its prediction than the target's): that person, whatever its clothes. A lost
  // target's prediction explains nothing: a candidate where another person's track stands (in
  // its gate and near it) is that person.
  void rejectIfClaimed(Candidate& c, bool lost) const {
    if (c.score == -std::numeric_limits<double>::infinity() || others.tracks().empty()) return;
    const bool claimed = lost ? others.claimsOutright({c.p_O, c.R_O})
                              : others.claims({c.p_O, c.R_O}, kalman.mahalanobis2(c.p_O, c.R_O));
    if (claimed) c.score = -std::numeric_limits<double>::infinity();
  }

  // This frame's detections of people other than the target, for their tracks: every candidate
  // but the target's and its duplicates (other placements on the target: within merge_m of its
  // fix), at the range the target's gates measured or else at its own.
  std::vector<PersonMeasurement> otherDetections(const StereoFrame& frame, const Odometry& odom,
                                                 const std::vector<Candidate>& candidates,
                                                 const Candidate* target) {
    std::vector<PersonMeasurement> out;
    auto add = [&](const PersonMeasurement& m) {
      if (!target || (m.p_O - target->p_O).norm() >= p.others.merge_m) out.push_back(m);
    };
    for (const auto& c : candidates) {
      if (&c == target) continue;
      if (c.z_m > 0 && !c.bearing_only) {
        add({c.p_O, c.R_O});
        continue;
      }
      const RangeReading r = measureRange(frame, c.hit_box, 0, 0);
      if (!r.valid || r.ratio < p.other_min_depth_ratio) continue;
      add({cameraToOdom(cameraPoint(c.u_px, r.z_m), odom, calib.mount), measurementCov(r.z_m, odom)});
    }
    return out;
  }

  TargetEstimate update(const StereoFrame& frame, const Odometry& odom) {
    const auto& K = calib.intrinsics;
    const cv::Mat& img = frame.left;
    kalman.predict(frame.stamp_s - last_stamp_s);
    others.predict(frame.stamp_s);
    last_stamp_s = frame.stamp_s;
    ++frames;
    const double t_unseen = frame.stamp_s - last_seen_s;
    const bool lost = state == TrackState::kLost;

    Eigen::Vector3d p_pred_C = odomToCamera(kalman.position(), pelvisHeight(), odom, calib.mount);
    const double z_pred = std::max(p.min_predicted_range_m, p_pred_C.z());
    const double u_pred = K.cx + K.fx * p_pred_C.x() / z_pred;
    const cv::Rect2d pred_box = boxAt(u_pred, z_pred);
    const double gate_m = std::max(p.depth_gate_min_m, p.depth_gate_frac * z_pred) +
                          p.depth_gate_growth_mps * std::max(0.0, t_unseen);

    // Search region: the prediction widened by its uncertainty; the whole width when lost.
    const Eigen::Matrix2d P = kalman.positionCovariance();
    const double sigma_m = std::sqrt(std::max(0.0, P.eigenvalues().real().maxCoeff()));
    const int shift =
        lost ? img.cols
             : static_cast<int>(std::clamp(std::max(pixels(p.search_margin_rad) + 3 * K.fx * sigma_m / z_pred,
                                                    p.min_search_shift_box_frac * pred_box.width),
                                           pixels(p.min_search_shift_rad),
                                           p.max_search_shift_width_frac * img.cols));
    const cv::Rect2d pred_clip = clipped(pred_box, img);
    const double roi_top = std::min(pred_box.y, boxAt(u_pred, z_pred, person_height_m).y) -
                           p.roi_above_frac * pred_box.height;
    // Wide enough for the background strips of visibleWidth() beside any candidate.
    const double half =
        std::max(0.5 * pred_box.width, p.roi_half_width_frac * K.fx * p.max_width_m / z_pred) + shift;
    cv::Rect roi(cv::Rect2d(u_pred - half, roi_top, 2 * half, pred_box.br().y - roi_top));
    if (lost) roi = cv::Rect(0, 0, img.cols, img.rows);
    // The whole width of the rows, for the scan for look-alikes below (the local search and the
    // silhouette look only at their own columns, all inside the region as it was).
    if (p.scan_hits > 0) roi = cv::Rect(0, roi.y, img.cols, roi.height);
    roi &= cv::Rect(0, 0, img.cols, img.rows);
    appearance.setFrame(img, roi, gain(img));

    std::vector<Candidate> candidates;
    const cv::Rect2d search_box = pred_clip.area() > 0 ? pred_box : boxAt(K.cx, z_pred);
    auto add_hits = [&](const cv::Rect2d& box, int hits) {
      for (const auto& hit : appearance.search(box, shift, hits)) {
        Candidate c;
        c.u_px = hit.box.x + 0.5 * hit.box.width;
        c.box = c.hit_box = hit.box;
        candidates.push_back(c);
      }
    };
    if (lost) {
      // The prediction says little about the range by now: look for people of every size.
      for (const double z : p.lost_search_ranges_m)
        add_hits(boxAt(K.cx, z, person_height_m), p.lost_hits_per_range);
    } else {
      add_hits(search_box, p.search_hits);
    }
    // HOG where the whole person should be in view; every frame while the target is missing.
    const bool fits = pred_box.y >= 0 && pred_box.br().y <= img.rows;
    const bool hog_now = state != TrackState::kTracking || frames % p.hog_every_frames == 0;
    if (hog_now && (fits || lost)) {
      const double margin = pixels(p.hog_roi_margin_rad);
      cv::Rect hog_roi(cv::Rect2d(pred_box.x - shift - margin, pred_box.y - p.hog_roi_above_frac * pred_box.height,
                                  pred_box.width + 2 * shift + 2 * margin, p.hog_roi_height_frac * pred_box.height));
      if (lost) hog_roi = cv::Rect(0, 0, img.cols, img.rows);
      // When lost, cycle the expected size through near, middle and far people (whole pixels).
      double expected_h = pred_box.height;
      if (lost && !p.lost_hog_ranges_m.empty()) {
        const auto n = static_cast<std::int64_t>(p.lost_hog_ranges_m.size());
        expected_h = std::round(K.fy * p.default_person_height_m /
                                p.lost_hog_ranges_m[static_cast<std::size_t>(frames % n)]);
      }
      for (const auto& d : hog.detect(img, hog_roi, expected_h)) {
        Candidate c;
        c.u_px = d.box.x + 0.5 * d.box.width;
        c.box = c.hit_box = cv::Rect2d(c.u_px - 0.5 * search_box.width, d.box.y, search_box.width, d.box.height);
        bool duplicate = false;
        for (const auto& o : candidates)
          duplicate = duplicate || std::abs(o.u_px - c.u_px) < p.duplicate_frac * d.box.width;
        if (!duplicate) candidates.push_back(c);
      }
    }

    // People in the target's clothes anywhere across the image, away from the target: never
    // candidates for the target (the local search and HOG are), but detections for the other
    // people's tracks, so that a look-alike is tracked before it reaches the target.
    std::vector<Candidate> look_alikes;
    if (!lost && p.scan_hits > 0) {
      for (const auto& hit : appearance.search(boxAt(K.cx, z_pred), img.cols, p.scan_hits)) {
        Candidate c;
        c.u_px = hit.box.x + 0.5 * hit.box.width;
        c.box = c.hit_box = hit.box;
        if (std::abs(c.u_px - u_pred) < pred_box.width + shift) continue;  // the local search's
        bool duplicate = false;
        for (const auto& o : look_alikes)
          duplicate = duplicate || std::abs(o.u_px - c.u_px) < 0.5 * pred_box.width;
        if (duplicate || appearance.similarity(appearance.describe(hit.box)) < p.scan_min_similarity) continue;
        look_alikes.push_back(c);
      }
    }

    Candidate* best = nullptr;
    for (auto& c : candidates) {
      evaluate(frame, odom, c, z_pred, gate_m, lost, t_unseen);
      rejectIfClaimed(c, lost);
      if (!lost && c.d2 > p.gate_chi2 && c.similarity >= p.min_similarity) other_seen_s = frame.stamp_s;
      if (c.score > -std::numeric_limits<double>::infinity() && (!best || c.score > best->score))
        best = &c;
    }
    // No candidate passes the gates: the predicted range may be a stale one (a person who
    // passed in front took it). Near the predicted bearing, re-acquire as a lost track would:
    // by the candidate's own range, its appearance and the reach from where it was last seen.
    bool restart = false;
    if (!best && !lost) {
      // With someone else about, not nearer than the prediction by more than restart_nearer_m
      // (that person passing in front); with another person's track near the candidate, not
      // nearer than the gate (that person may hide the target); else as much nearer as the
      // target could have walked since it was seen: the prediction walked on while the target
      // stopped or turned back.
      const bool someone_seen = frame.stamp_s - other_seen_s < p.other_person_memory_s;
      for (auto& c : candidates) {
        Candidate again = c;
        evaluate(frame, odom, again, z_pred, gate_m, true, t_unseen);
        rejectIfClaimed(again, false);
        double nearer = gate_m + p.max_target_speed_mps * t_unseen;
        if (someone_seen) nearer = p.restart_nearer_m;
        else if (others.anyWithin(again.p_O, p.restart_clear_m)) nearer = gate_m;
        if (again.score > -std::numeric_limits<double>::infinity() && again.z_m >= z_pred - nearer &&
            (!best || again.score > best->score)) {
          c = again;
          best = &c;
        }
      }
      restart = best != nullptr;
    }

    TargetEstimate e;
    // The other people: this frame's other detections; new tracks only beside a target seen at
    // its own range this frame (not one re-acquired or bearing-only, which may be someone else).
    const bool target_fixed = best && !lost && !restart && !best->bearing_only;
    std::optional<Eigen::Vector2d> target_p_O;
    if (target_fixed) target_p_O = best->p_O;
    // Without a track to feed or a fix to start one beside, the other detections' ranges would
    // be measured for nothing.
    if (target_p_O || !others.tracks().empty()) {
      std::vector<PersonMeasurement> detections = otherDetections(frame, odom, candidates, best);
      for (const auto& m : otherDetections(frame, odom, look_alikes, nullptr)) detections.push_back(m);
      others.update(detections, frame.stamp_s, target_p_O, kalman);
    }
    if (best) {
      if (lost || restart) kalman.init(best->p_O, best->R_O);
      else kalman.update(best->p_O, best->R_O);
      appearance.update(best->parts, best->ratio);
      apparent_height_m = best->height_m;
      last_seen_s = frame.stamp_s;
      if (!best->bearing_only) last_range_s = frame.stamp_s;
      last_seen_O = kalman.position();
      state = TrackState::kTracking;
      const Eigen::Vector3d p_C = odomToCamera(kalman.position(), pelvisHeight(), odom, calib.mount);
      e.seen = true;
      e.box = clipped(visibleWidth(best->box, best->u_px, best->z_m, best->support), img);
      e.p_CT = p_C;
      e.has_position = true;
      last_confidence = std::clamp(p.confidence_similarity_weight * best->similarity +
                                       (1 - p.confidence_similarity_weight) * best->ratio,
                                   0.0, 1.0);
      e.confidence = last_confidence;
    } else {
      state = t_unseen > p.lost_timeout_s ? TrackState::kLost : TrackState::kOccluded;
      e.seen = false;
      e.box = pred_clip;
      e.p_CT = p_pred_C;
      e.p_CT.z() = z_pred;
      e.has_position = state == TrackState::kOccluded;
      e.confidence = last_confidence * std::exp(-t_unseen / p.confidence_decay_s);
      if (state == TrackState::kLost) e.confidence = 0;
    }
    e.state = state;
    return e;
  }
};

StereoPersonTracker::StereoPersonTracker(const TrackerContext& context,
                                         const StereoPersonTrackerParams& params)
    : impl_(std::make_unique<Impl>(context, params)) {}

StereoPersonTracker::~StereoPersonTracker() = default;

void StereoPersonTracker::doInit(const StereoFrame& frame, const cv::Rect2d& initial_box,
                                 const Odometry& odom) {
  impl_->init(frame, initial_box, odom);
}

TargetEstimate StereoPersonTracker::doUpdate(const StereoFrame& frame, const Odometry& odom) {
  return impl_->update(frame, odom);
}

}  // namespace followsim
