#pragma once
// What a closed-loop run scored: the metrics, their definitions and their JSON (the "metrics"
// and "expectations" of metrics.json, scenarios/results/metrics_file.h), and the OTB scores that
// `followsim eval` also gives a recorded sequence. The loop computes them from its ticks
// (scenarios/loop/run_metrics.h); nothing here needs the simulator.
//
// Definitions (DESIGN.md, "Metrics"), per camera tick:
// - following: planar distance robot base -> target pelvis, on ticks with t_s >= settle_s.
// - evaluated tick: the tracker ran (tracker_ran) and the scenario has a target. Ticks held back
//   by camera latency before the tracker's first frame are not scored.
// - visible tick: evaluated and the target's visible_fraction >= kVisibleFraction.
// - wrong tick: visible, and the estimate is not seen or its box centre is more than
//   kCorrectCentrePx from the target's visible box centre (a correct tick is the opposite).
// - loss event: a run of wrong ticks. Only a correct visible tick ends a run; ticks where the
//   target is not visible neither end a run nor add to its duration. An event lasts the summed
//   durations of its wrong ticks.
// - full occlusion: kOcclusionMinTicks or more consecutive ticks with visible_fraction <
//   kOccludedFraction, after which the target becomes visible again; its re-acquisition time is
//   from the first visible tick after it to the first correct tick (0 when that same tick is
//   correct). An occlusion the target never re-emerges from is not counted.
// - on someone else (a tick): evaluated, the estimate is seen and has a position, and its ground-
//   plane position (world frame, TickRecord::estimate_xy_W) is nearer some other person's pelvis
//   than the target's by more than kIdSwitchMarginM (planar distances; people where they are at
//   this tick, so camera latency counts against the tracker, as it does for the box scores).
// - identity switch (tracking.id_switches): an episode of ticks on someone else lasting at least
//   kIdSwitchMinS (the summed durations of its on-someone-else ticks). An episode ends at an
//   evaluated seen tick whose estimate is no nearer another person than the target; ticks where
//   the estimate is not seen, has no position, or is within the margin (ambiguous) neither end an
//   episode nor add to its duration. The person may change within an episode (still one switch:
//   the robot never came back to its target). Judged on the ground plane, not in the image: a
//   person crossing in front of a correctly tracked target covers it, and the crosser's box then
//   overlaps the estimate's more than the target's visible sliver does.
// - box identity switch (tracking.box_id_switches; the image-overlap figure, kept apart):
//   kBoxIdSwitchMinTicks or more consecutive ticks where the seen estimate box has IoU >
//   kBoxIdSwitchIoU with the same other person's visible box, and more than with the target's.
// - OTB scores over visible ticks: precision(d) = share with centre error <= d pixels; success(o)
//   = share with IoU > o (the OTB convention, so a perfect tracker's AUC is 20/21, not 1); a tick
//   without a seen estimate has infinite centre error and IoU 0.
// - collisions: contact episodes, i.e. runs of ticks with contacts > 0 (the robot against people
//   or static geometry: walls, pillars, furniture; never the floor).
// - who caused a collision (safety.robot_caused_collisions + safety.person_caused_collisions =
//   safety.collisions): decided once, at the episode's first tick i, from what the robot touched
//   there (TickRecord::contact_people, contact_static). Static geometry does not move, so an
//   episode that touches it at tick i is robot-caused. Otherwise, for each person j touched at
//   tick i, with robot base r and person pelvis p as planar world positions at ticks i-1 and i,
//   dt = t_i - t_(i-1) and u the unit vector from r(i-1) to p(i-1) (centre to centre, before the
//   contact): the robot's approach speed is (r(i) - r(i-1)).u / dt and the person's approach
//   speed (p(i-1) - p(i)).u / dt, i.e. each one's velocity component towards the other, averaged
//   over the tick in which they touched (not the speed after the touch, when the bodies already
//   push each other). The robot moved into j when its approach speed is at least j's (a tie is
//   the robot's). The episode is robot-caused when the robot moved into any person touched at
//   tick i, person-caused when every one of them moved into the robot faster than it moved
//   towards them. A contact that joins an episode already under way is not judged again. At the
//   run's first tick (no tick before it), and when contacts > 0 names nobody and nothing, both
//   speeds are 0 and the episode is the robot's. Each episode is listed in
//   safety.collision_events (start, duration, cause, whom it touched at its first tick, the two
//   approach speeds of the person that decided it).
// - bystanders: every person but the target (every person when the scenario has none).
//   Distances to them are planar, centre to centre, robot base origin to pelvis, as
//   following.min_distance_m and safety.min_person_distance_m are (not between body surfaces:
//   the robot's footprint reaches 0.2 m to its sides and 0.29 m ahead, and a person's body some
//   0.25 m from the pelvis, so the bodies touch at about 0.45-0.55 m between centres).
// - intimate and personal space (safety.intimate_space_s, safety.personal_space_s): the summed
//   durations of the ticks at which the nearest bystander is nearer than kIntimateSpaceM
//   (personal: kPersonalSpaceM) to the robot; every tick of the run counts. Personal space
//   includes intimate space (a tick nearer than 0.45 m counts in both). 0 without bystanders.
// - safety.min_bystander_distance_m: the smallest distance to any bystander over every tick of
//   the run; NaN without bystanders.
// - path lengths (following.robot_path_length_m, target_path_length_m): the summed planar
//   distances between consecutive ticks' positions over the whole run (settling included): the
//   robot base's (TickRecord::robot_W) and the target's pelvis (PersonTruth::p_W_pelvis), each
//   sampled at the camera ticks (chords of the walked curve). following.path_length_ratio =
//   robot / target: about 1 for a robot that walks the target's route; NaN when the target
//   walked less than kPathRatioMinTargetM (a ratio over a target that hardly moved says nothing)
//   or there is no target.
// - followed to the end (following.followed_to_end), per run, after EVT-Bench's success (an
//   episode succeeds when the agent ends within 1-3 m of its target, facing it, without having
//   collided; its tracking rate is the share of steps it tracked): no identity switch, no
//   collision (robot against people or walls, whoever caused it: DESIGN.md asks only for no
//   robot-caused one; the stricter rule is kept so the figure means what it meant), the following
//   distance within ±kBandM of follow_distance on at least kFollowedInBandFrac of the ticks after
//   settling, and at the last tick within kFollowedEndToleranceM of follow_distance (EVT-Bench's
//   1-3 m around 2 m). False when there are no ticks after settling.
// - tick duration: the time to the next tick (t_s difference); the last tick repeats the one
//   before it, and a single tick lasts 1 / camera.rate_hz.
// A metric that has nothing to be computed on (no visible ticks, no ticks after settling) is NaN.

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

namespace followsim {

inline constexpr double kVisibleFraction = 0.3;    // target counts as visible from here
inline constexpr double kOccludedFraction = 0.05;  // below this the target is fully occluded
inline constexpr int kOcclusionMinTicks = 3;       // shortest full occlusion, ticks
inline constexpr double kCorrectCentrePx = 50;     // largest centre error of a correct tick
inline constexpr double kIdSwitchMarginM = 0.3;    // nearer another person than the target by, m
inline constexpr double kIdSwitchMinS = 0.5;       // shortest identity switch, s of ticks
inline constexpr double kBoxIdSwitchIoU = 0.5;     // box switch: IoU with another person that counts
inline constexpr int kBoxIdSwitchMinTicks = 3;     // shortest box identity switch, ticks
inline constexpr double kBandM = 0.5;              // ± band around follow_distance, metres
inline constexpr double kFollowedInBandFrac = 0.8;  // followed to the end: share of settled ticks in the band
inline constexpr double kFollowedEndToleranceM = 1.0;  // followed to the end: |last distance - goal|, m
inline constexpr double kIntimateSpaceM = 0.45;    // Hall's intimate space, centre to centre, m
inline constexpr double kPersonalSpaceM = 1.2;     // Hall's personal space, centre to centre, m
inline constexpr double kPathRatioMinTargetM = 0.5;  // path_length_ratio needs the target to walk this, m
inline constexpr int kPrecisionMaxPx = 50;         // precision curve at 0, 1, ..., 50 px
inline constexpr int kSuccessSteps = 20;           // success curve at IoU 0, 1/20, ..., 1

// Intersection over union of two boxes (0 when both are empty).
double boxIoU(const cv::Rect2d& a, const cv::Rect2d& b);
// Distance between the boxes' centres, pixels.
double centreErrorPx(const cv::Rect2d& a, const cv::Rect2d& b);

struct FollowingMetrics {
  int ticks = 0;                     // ticks after settling with a target
  double mean_distance_m = NAN;      // mean planar distance to the target
  double rms_error_m = NAN;          // RMS of (distance - follow_distance)
  double mean_distance_error_m = NAN;  // mean |distance - follow_distance|
  double mean_distance_bias_m = NAN;   // mean (distance - follow_distance); > 0: lagging behind
  double min_distance_m = NAN;       // smallest distance to the target after settling
  double within_band_frac = NAN;     // share of ticks with |distance - follow_distance| <= kBandM
  double final_distance_m = NAN;     // distance at the last tick after settling
  bool followed_to_end = false;      // as defined above (needs the tracking and safety metrics)
  // Over the whole run, as defined above (not only after settling).
  double robot_path_length_m = 0;    // robot base, summed over consecutive ticks
  double target_path_length_m = 0;   // target pelvis, likewise; 0 without a target
  double path_length_ratio = NAN;    // robot / target; NaN as defined above
};

struct LossEvent {
  double start_s = 0;     // time of its first wrong tick
  int ticks = 0;          // wrong ticks in it
  double duration_s = 0;  // their summed durations
};

struct Reacquisition {
  double occluded_s = 0;     // first tick of the full occlusion
  double visible_s = 0;      // first visible tick after it
  bool reacquired = false;   // a correct tick followed before the run ended
  double reacquire_s = NAN;  // first correct tick - visible_s; NaN when never reacquired
};

// One identity switch on the ground plane.
struct IdSwitch {
  double start_s = 0;     // its first tick on someone else
  double duration_s = 0;  // summed durations of its ticks on someone else
  std::string person;     // who the estimate was nearest at its first tick (PersonTruth::id)
};

struct TrackingMetrics {
  int evaluated_ticks = 0;  // ticks the tracker ran on
  int visible_ticks = 0;    // of those, with the target visible
  int wrong_ticks = 0;      // of those, where the tracker was wrong
  int loss_events = 0;
  double total_loss_s = NAN;    // NaN without visible ticks
  double longest_loss_s = NAN;  // 0 when no loss; NaN without visible ticks
  std::vector<LossEvent> losses;
  std::vector<Reacquisition> reacquisitions;
  int reacquire_failures = 0;     // occlusions after which the tracker never got the target back
  double reacquire_max_s = NAN;   // longest reacquisition; +inf when one failed; NaN when none
  int id_switches = 0;            // identity switches on the ground plane (defined above)
  std::vector<IdSwitch> id_switch_events;  // one per switch, in time order
  int box_id_switches = 0;        // image-overlap identity switches (defined above)
  double precision_20px = NAN;    // share of visible ticks with centre error <= 20 px
  double precision_50px = NAN;
  double success_50 = NAN;        // share of visible ticks with IoU > 0.5
  double auc = NAN;               // mean of success_curve
  std::vector<double> precision_curve;  // at 0, 1, ..., 50 px; empty without visible ticks
  std::vector<double> success_curve;    // at IoU 0, 0.05, ..., 1.0; empty without visible ticks
};

// One frame scored against the ground truth: the centre error (pixels) and IoU of the predicted
// box with the true one. A frame without a prediction has infinite centre error and IoU 0.
struct FrameScore {
  double centre_error_px = INFINITY;
  double iou = 0;
};
FrameScore scoreFrame(const std::optional<cv::Rect2d>& predicted, const cv::Rect2d& truth);

// The OTB fields of `metrics` (precision_curve, success_curve, precision_20px, precision_50px,
// success_50, auc) over the scored frames, as defined above; untouched when `frames` is empty.
// computeMetrics uses it on the visible ticks; `followsim eval` on a dataset's frames.
void otbScores(const std::vector<FrameScore>& frames, TrackingMetrics& metrics);

// One contact episode (a collision) and who caused it, as defined above.
struct Collision {
  double start_s = 0;          // its first tick
  int ticks = 0;               // ticks with contacts in it
  double duration_s = 0;       // their summed durations
  bool robot_caused = true;
  std::vector<std::string> people;  // whom the robot touched at its first tick (PersonTruth::id)
  bool static_geometry = false;     // it touched static geometry at its first tick
  // The approach speeds (m/s, > 0 towards each other) of the robot and of the person that decided
  // the cause; NaN when no person did (static geometry, nobody named).
  double robot_approach_mps = NAN;
  double person_approach_mps = NAN;
};

struct SafetyMetrics {
  int collisions = 0;                 // contact episodes
  int contact_ticks = 0;              // ticks with contacts > 0
  double min_person_distance_m = NAN; // smallest robot-to-any-pelvis distance over the run
  int robot_caused_collisions = 0;    // of collisions: the robot moved into it (defined above)
  int person_caused_collisions = 0;   // of collisions: a person moved into the robot
  std::vector<Collision> collision_events;  // one per collision, in time order
  double intimate_space_s = 0;        // s with a bystander nearer than kIntimateSpaceM
  double personal_space_s = 0;        // s with a bystander nearer than kPersonalSpaceM
  double min_bystander_distance_m = NAN;  // smallest robot-to-bystander distance; NaN without any
};

struct Metrics {
  int ticks = 0;
  double duration_s = 0;  // summed tick durations
  FollowingMetrics following;
  TrackingMetrics tracking;
  SafetyMetrics safety;
};

// Metrics as JSON: keys sorted, numbers rounded to 6 decimals, NaN and infinity as null, so
// identical metrics give byte-identical text.
nlohmann::json toJson(const Metrics& metrics);

// One checked expectation, named as in the scenario file ("tracking.precision_50px_min").
struct ExpectationResult {
  std::string key;
  double value = NAN;  // the metric; NaN when it is undefined for this run
  double bound = NAN;  // from the scenario file
  bool passed = false; // an undefined metric never passes
  std::string note;    // why an undefined metric failed, or empty
};

// One line per result, e.g. "PASS tracking.precision_50px_min: 0.97 >= 0.95".
std::string describe(const ExpectationResult& result);
nlohmann::json toJson(const std::vector<ExpectationResult>& results);

}  // namespace followsim
