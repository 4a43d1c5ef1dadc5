#pragma once
// The scenario file: a YAML description of one closed-loop run (scene, tracker, controller and
// what the run is expected to achieve), read and validated before anything runs.
//
// Schema (every key is checked; an unknown key is an error). Units are SI unless a key says
// otherwise; angles in the file are in degrees where the key says so (`yaw_deg` as the third
// element of robot.start, `heading_deg`, `turn`, `rate_dps`, `pitch_deg`) and stored here in radians.
//
//   name: str (required)        description: str          seed: uint (0)
//   duration: s in (0, 3600] (required)  settle: s in [0, duration) (3)   world: str (required)
//   camera: {width, height: int px in [1, 4096]; fovy_deg in (0, 180); baseline, mount_height: m > 0;
//            pitch_deg in [-60, 60] (optical axis below the horizontal; 0);
//            rate_hz in (0, 500]; latency_ms in [0, 1000]; shadows: bool; antialias: int samples in [0, 16];
//            lod_px: px in [0, 10] (level of detail for distant people, sim/person_lod.h; 0 = off)}
//   robot: {start: [x, y, yaw_deg], max_speed: m/s > 0,
//           scan: {source: laser|stereo (required), range_min: m >= 0 (0.05), range_max: m in (0, 100] (10),
//                  rate_hz: in (0, 500] (every camera tick; at most the camera's rate counts),
//                  laser only: beams: int in [1, 3600] (360), fov_deg: in (0, 360] (360),
//                              noise_sigma: m in [0, 1] (0.01), height: m in (0, 3] (0.27), forward: m (0.2),
//                  stereo only: band: [min, max] m above the floor in [0, 3] ([0.1, 1.8])}}
//     Optional; no scan by default. The controller's obstacle scan (tracking/planar_scan.h): a
//     planar laser on the robot (sim/laser_scanner.h), or the stereo depth per image column
//     (tracking/depth_scan.h). range_min must be below range_max.
//   tracker: {type: stereo|oracle|kcf|csrt|mil|boosting|plugin (or any registered tracker),
//             oracle: {box_noise_px, range_noise_frac, latency_frames, dropout_prob,
//                      dropout_frames, min_visible_fraction},
//             library: path (required with, and only with, type: plugin), params: {map}}
//   controller: {type: follower|path_follower|plugin (follower),
//                follow_distance, max_speed, max_reverse, max_accel, max_omega (rad/s),
//                max_alpha (rad/s^2), safety_distance, slow_distance, stop_short, distance_gain,
//                heading_gain, lost_timeout, search_turn_rate (rad/s), last_seen_stop}
//                -> FollowerParams; also clearance, stop_margin (m), horizon (s)
//                -> LocalPlannerParams (control/local_planner.h: how either follower steers with a
//                scan), and with type: path_follower yield_distance, lookahead, crumb_spacing (m)
//                -> PathFollowerParams (control/path_follower.h)
//               | {type: plugin, library: path (required), params: {map}, follow_distance, max_speed}
//     Plugins (tracking/tracker_plugin.h, control/controller_plugin.h): a relative library path is
//     relative to the scenario file's folder; the library is opened and checked at load (missing,
//     not loadable, another ABI version, a function missing: an error at tracker.library or
//     controller.library). params: goes to the plugin as JSON (plain scalars: numbers, booleans and
//     null where YAML reads them so, else strings). A plugin tracker's type becomes
//     "plugin:<absolute path>". A plugin controller's follow_distance is what the metrics judge against.
//   people (required, 1 to 100, exactly one `target: true`):
//     - {id: str (required, unique), target: bool, height: m in [0.5, 2.5],
//        clothes: {shirt, pants, skin, hair, shoes: [r, g, b] in 0..1} | "same_as <id>",
//        start: [x, y] (required), heading_deg, reactive: bool (false; true: the social force
//        model steers it round people, static geometry and the robot on its way between waypoints),
//        path (at most 1000 steps):
//              [{to: [x, y], speed: m/s > 0 (1.0), clips: <geom>} | {wait: s} | {wait_until: s} |
//               {turn: deg, rate_dps: > 0} | {squat: s > 0}]}
//   crowd: {count: int >= 1 (people + count at most 100, required), region: [x0, y0, x1, y1]
//           (required; x0 < x1, y0 < y1, inside the world's geometry), speed: [min, max] m/s in
//           (0, 2.5] (min <= max; [0.8, 1.4]), seed: uint (the scenario's seed)}
//     Optional: count reactive walkers "crowd0".. at random clear starts in region, each walking
//     at a speed drawn from `speed` to random goals in the region, a new one at each arrival
//     (sim/reactive_people.h). Spawned when the world is built, so a run's --seed draws a crowd of
//     its own unless crowd.seed is given; the loader spawns it once with the file's seed to check
//     that it fits.
//   events (at most 1000): [{at: s in [0, duration], lights: {intensity: >= 0}}]
//   expect: {following: {distance_rms_error_max, mean_distance_error_max (m), min_distance_min (m),
//                        within_band_min (0..1), path_length_ratio_max (robot / target path length)},
//            tracking: {precision_20px_min, precision_50px_min, success_50_min, auc_min (0..1),
//                       id_switches_max, loss_events_max (counts), longest_loss_max_s,
//                       reacquire_max_s (s)},
//            safety: {collisions_max, robot_caused_collisions_max, person_caused_collisions_max
//                     (contact episodes), min_person_distance_min (m, to anyone),
//                     min_bystander_distance_min (m, to anyone but the target),
//                     intimate_space_s_max, personal_space_s_max (s with a bystander nearer
//                     than 0.45 m / 1.2 m)}}
//     Every bound is a number >= 0 (fractions at most 1): `_max` passes when metric <= bound,
//     `_min` when metric >= bound, and an undefined metric fails. The metrics are defined in
//     scenarios/results/metrics.h (distances planar, centre to centre).
//   generated: {template: str (required), seed: uint (required), split: train|test|other (required),
//               params: {name: number, ...}}
//     Optional: where `followsim generate` drew the file from (the parameters it drew); it does
//     not change the run, and is carried into metrics.json so results group by template.
//   sweep: {seed: [uint, ...], speed_scale: [> 0, ...], lights: [>= 0, ...],
//           camera_rate_hz: [> 0, ...], latency_ms: [>= 0, ...],
//           clothes: {person: <id>, shirt: [[r, g, b], ...], pants: [[r, g, b], ...]}
//                    (or a list of such maps, one per person)}
//     Optional. Each key lists the values one parameter takes (non-empty, no value twice); the
//     file expands into the cartesian product of the lists, one run each (scenarios/sweep.h), at
//     most 256 runs. Swept camera rates and latencies keep the camera's bounds.
//     speed_scale multiplies the speed of every `to:` step of every person (and crowd.speed); lights adds a light
//     event at t = 0 with that intensity; shirt/pants recolour that one person only (people
//     wearing `same_as` it keep the file's colours).
//
// robot.max_speed is also the controller's max_speed unless controller.max_speed is given.
//
// Bounds (the constants below): every size a file sets is bounded, so that a typo is an error
// naming its key before anything is allocated, and a run's memory and time stay predictable. Beyond
// the ranges above: a file of at most 16 MiB; at most 216001 camera ticks (duration x rate_hz + 1:
// an hour at 60 Hz) and 10 million person-ticks (people x ticks); the stereo pairs that latency_ms
// holds back at most 4 GiB (6 bytes a pixel). A dataset sequence holds at most 54001 frames
// (ticks / --every: an hour at 15 Hz). Swept values count: the fastest swept rate, the longest
// swept latency.
//
// Checked against the world (scenarios/spec/scene_clearance.h, the generator's own check): the
// robot's start (kRobotRadiusM) and every person's start and straight walk (`to:` steps, from where
// the previous walk ended; wait, wait_until, turn and squat are in place) must keep the body's
// radius (bodyRadiusM(height)) clear of the world's static geoms. A violation names the person,
// the step, the geom and the point. `clips: <geom>` on a walk accepts that it runs into that geom
// (kept for files written before the check); the walk must then meet that geom first, and a
// `clips:` on a walk that keeps clear is an error.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/follower.h"
#include "control/path_follower.h"
#include "sim/scene_config.h"
#include "tracking/tracker.h"

namespace followsim {

// Bounds on what a scenario file sets; far beyond any real scenario, near enough to keep a run's
// memory and time predictable.
inline constexpr double kMaxDurationS = 3600;  // an hour of simulated time
// The physics rate (World::kPhysicsRateHz): a camera tick needs a physics step to advance.
inline constexpr double kMaxCameraRateHz = 500;
inline constexpr int kMaxImageSidePx = 4096;    // camera.width, camera.height
inline constexpr double kMaxLatencyMs = 1000;   // camera.latency_ms
// A run keeps a record of every camera tick (duration x rate_hz + 1): an hour at 60 Hz.
inline constexpr std::int64_t kMaxCameraTicks = 3600 * 60 + 1;
// A scene of some 130 people overflows MuJoCo's stack as it compiles (tests/scenarios/loop/
// render_bounds_test.cc); the render scene holds 4000 geoms (StereoRenderer::kMaxSceneGeoms), 14 a
// person.
inline constexpr std::size_t kMaxPeople = 100;  // people: and crowd.count together
// crowd.speed: a brisk walk is 2 m/s; the gait's stride stops growing at 2.2 (sim/person_script.h).
inline constexpr double kMaxCrowdSpeedMps = 2.5;
// Every tick records each person's labels (about 200 bytes): 2 GB at most.
inline constexpr std::int64_t kMaxPersonTicks = 10'000'000;
inline constexpr std::size_t kMaxPathSteps = 1000;    // per person
inline constexpr std::size_t kMaxLightEvents = 1000;  // events:
// Stereo pairs held in memory at once (two BGR images, 6 bytes a pixel): the frames that
// camera.latency_ms holds back from the tracker, the frames bench-trackers records.
inline constexpr double kMaxHeldImageBytes = 4.0 * (1 << 30);
// A sweep: more runs than this from one file is almost certainly a typo (a product of long lists).
inline constexpr std::size_t kMaxSweepRuns = 256;
// Frames of one dataset sequence (camera ticks / --every; some 2 MB each at 640x480): an hour at
// 15 Hz.
inline constexpr std::int64_t kMaxDatasetFrames = 3600 * 15 + 1;
inline constexpr std::uintmax_t kMaxScenarioFileBytes = 16 << 20;
// robot.scan: at most a beam every 0.1 degree all round; ranges, noise and mount heights within an
// indoor scene (the laser casts every beam at every scan: beams are its cost).
inline constexpr double kMaxScanBeams = 3600;
inline constexpr double kMaxScanRangeM = 100;
inline constexpr double kMaxScanNoiseM = 1;
inline constexpr double kMaxScanHeightM = 3;  // the worlds' ceilings

// Camera ticks of a run of duration_s at rate_hz (the Runner's count: t = 0, 1/rate, ...).
std::int64_t cameraTickCount(double duration_s, double rate_hz);
// Bytes of one stereo pair (two BGR images) of a camera.
double stereoPairBytes(const CameraConfig& camera);

// Which tracker the run uses, and the oracle's degradation when it is the oracle.
struct TrackerSpec {
  std::string type = "stereo";  // a name makeTracker() knows ("plugin:PATH" for a plugin)
  OracleParams oracle;          // only read by the oracle
  std::string plugin_params_json = "{}";  // only read by a plugin: its params, a JSON object
};

// A controller from a shared library (`controller: {type: plugin}`).
struct ControllerPluginSpec {
  std::filesystem::path library;   // absolute; empty: the Follower drives
  std::string params_json = "{}";  // its params, a JSON object
};

// Optional pass/fail bounds on the run's metrics (scenarios/metrics.h). An absent bound is not
// checked. `_max` bounds pass when metric <= bound, `_min` bounds when metric >= bound.
struct FollowingExpectations {
  std::optional<double> distance_rms_error_max;   // m
  std::optional<double> mean_distance_error_max;  // m, mean |distance - follow_distance|
  std::optional<double> min_distance_min;         // m
  std::optional<double> within_band_min;          // fraction 0..1 of ticks within ±0.5 m
  std::optional<double> path_length_ratio_max;    // robot's path length / the target's, >= 0
};
struct TrackingExpectations {
  std::optional<double> precision_20px_min;  // fraction 0..1
  std::optional<double> precision_50px_min;  // fraction 0..1
  std::optional<double> success_50_min;      // fraction 0..1
  std::optional<double> auc_min;             // 0..1
  std::optional<double> id_switches_max;     // count of ground-plane identity switches
  std::optional<double> longest_loss_max_s;  // s
  std::optional<double> loss_events_max;     // count
  std::optional<double> reacquire_max_s;     // s
};
struct SafetyExpectations {
  std::optional<double> collisions_max;           // contact episodes
  std::optional<double> min_person_distance_min;  // m
  std::optional<double> robot_caused_collisions_max;   // contact episodes the robot caused
  std::optional<double> person_caused_collisions_max;  // contact episodes a person caused
  std::optional<double> intimate_space_s_max;     // s with a bystander nearer than 0.45 m
  std::optional<double> personal_space_s_max;     // s with a bystander nearer than 1.2 m
  std::optional<double> min_bystander_distance_min;  // m, to anyone but the target
};
struct Expectations {
  FollowingExpectations following;
  TrackingExpectations tracking;
  SafetyExpectations safety;
};

// One key of a `sweep:` block and the values it takes, in file order. shirt and pants are one
// axis each (so they combine as a cartesian product too).
struct SweepAxis {
  std::string param;     // seed | speed_scale | lights | camera_rate_hz | latency_ms | shirt | pants
  std::string person;    // shirt, pants: whose clothes
  std::vector<double> values;            // the numeric parameters
  std::vector<Eigen::Vector3d> colours;  // shirt, pants
  std::size_t size() const { return param == "shirt" || param == "pants" ? colours.size() : values.size(); }
};

// One scenario as read from its file.
// Where a generated scenario came from (`generated:`); template empty for a hand-written file.
struct GeneratedFrom {
  std::string template_name;
  std::uint64_t seed = 0;
  std::string split;                      // "train", "test" or "other"
  std::map<std::string, double> params;   // what was drawn, by name (units in the names)
};

struct ScenarioSpec {
  std::string name;
  std::string description;
  std::filesystem::path file;  // where it was read from (or the name given to parseScenario)
  double duration_s = 0;       // simulated time
  double settle_s = 3;         // following metrics ignore the ticks before this time
  SceneConfig scene;
  TrackerSpec tracker;
  // The Follower's settings; with a plugin controller only follow_distance_m (the metrics' goal)
  // and max_speed_mps count, and are told to the plugin.
  FollowerParams controller;
  ControllerPluginSpec controller_plugin;
  // controller.type: "follower" (the default) or "path_follower" (a plugin: controller_plugin).
  std::string controller_type = "follower";
  // The planner settings: the path follower's; the Follower reads their LocalPlannerParams part.
  // Its `follower` part is `controller` above (the Runner copies it in).
  PathFollowerParams path_follower;
  Expectations expect;
  GeneratedFrom generated;
  // The file's sweep: block, empty without one. Kept in every expanded variant too, so a tool
  // holding one variant can still list the others.
  std::vector<SweepAxis> sweep;
  // Which variant of a sweep this spec is: the run-name part after '@' ("seed=2,speed_scale=1.2");
  // empty for a file without sweep: and for a sweep file's base (loadScenarioAsWritten).
  std::string variant;
};

// Frames a dataset export of `spec` writes with --every `every` (>= 1): ticks 0, every, 2 x every...
std::int64_t datasetFrameCount(const ScenarioSpec& spec, int every);

// Every problem found in a scenario file, one per line, each "file:line:column: key 'k': what".
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Reads and validates a scenario file. Throws ScenarioError listing every problem, or naming the
// path when the file cannot be read. For a sweep file this is its first variant (so every tool that
// takes one scenario works on it); scenarios/sweep.h gives all of them.
ScenarioSpec loadScenario(const std::filesystem::path& file);
// Same, from YAML text; file_name_for_messages prefixes every message and becomes spec.file.
ScenarioSpec parseScenario(const std::string& yaml_text, const std::string& file_name_for_messages);
// The file as written: a sweep file's values outside sweep:, with spec.sweep holding the axes, not
// applied. This is what expandSweep() expands.
ScenarioSpec loadScenarioAsWritten(const std::filesystem::path& file);
ScenarioSpec parseScenarioAsWritten(const std::string& yaml_text,
                                    const std::string& file_name_for_messages);

// The folder holding the repository's scenario files: $FOLLOWSIM_SCENARIOS_DIR when set and not
// empty, else the source tree's scenarios/ folder as configured at build time.
std::string scenariosDir();

}  // namespace followsim
