#pragma once
// The closed loop: physics -> stereo render -> ground truth -> tracker -> follower -> wheels,
// once per camera tick. Every output (timeline, metrics, video, snapshots, datasets) is an
// observer of this one loop.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/spec/spec.h"
#include "scenarios/loop/tick_record.h"
#include "tracking/planar_scan.h"
#include "tracking/tracker.h"
#include "tracking/types.h"

namespace followsim {

class World;
class EglContext;

struct RunOptions {
  std::string tracker;                  // overrides the scenario's tracker when not empty
  std::optional<std::uint64_t> seed;    // overrides the scenario's seed
  double stop_at_s = -1;                // end the run early at this time (< 0: full duration)
  // Run the tracker on a thread of its own, beside the masks and labels of the same tick (its
  // results are the same either way; false puts it back in line, for tests and profiling).
  bool tracker_thread = true;
  // Builds the tracker in place of the scenario's type: a tracker from outside (the Python
  // package's). `tracker` then names it in the outputs.
  std::function<std::unique_ptr<Tracker>(const TrackerContext&)> make_tracker;
};

// What a caller decides for one tick in place of the loop's own stages (the Python Env's action).
struct TickOverride {
  // The estimate for this tick's frame (box in its left image, p_CT in its left camera frame) in
  // place of the tracker's: the tracker does not run this tick. Needs RunOptions::tracker_thread
  // false (act() throws std::logic_error otherwise: the tracker would already be at work).
  std::optional<TargetEstimate> estimate;
  // The command in place of the follower's: the follower does not run this tick, and the
  // record's follower_mode reads kExternalCommandMode.
  std::optional<VelocityCommand> command;
};
inline constexpr const char* kExternalCommandMode = "external";

// What observers see at one tick; the references are valid during the call only, but the
// images' buffers are never written again once shown: an observer may keep a cv::Mat of them
// (a reference, not a copy) past the call.
struct TickView {
  const TickRecord& record;
  const StereoFrame& frame;    // rendered this tick (the tracker may be given an older one)
  const cv::Mat& depth_left;   // CV_32F metres, 0 = no return
  const cv::Mat& depth_right;  // likewise; empty unless an observer wants the right mask
  const cv::Mat& mask_left;    // CV_16U person index + 1, 0 = background
  const cv::Mat& mask_right;   // empty unless an observer wants it
  const World& world;
  // The controller's latest obstacle scan (robot.scan) at onTick; null without a scan source, and
  // at onFrame the previous tick's.
  const PlanarScan* scan = nullptr;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void onStart(const ScenarioSpec& /*spec*/, const World& /*world*/) {}
  // As soon as the tick's images and ground truth are made, while the tracker may still be at
  // work on its own thread: the record has no estimate, command or follower mode yet. For
  // observers that need only the scene (the dataset), whose work then overlaps the tracker's.
  virtual void onFrame(const TickView& /*view*/) {}
  // At the end of the tick, with everything in the record.
  virtual void onTick(const TickView& /*view*/) {}
  // Whether this observer reads the right mask; the loop makes it (and reads the right depth
  // for it) only when some observer does.
  virtual bool wantsRightMask() const { return false; }
  // Whether this observer reads the people's amodal boxes (PersonTruth::amodal_left/right); the
  // loop makes them only when some observer does (with a crowd they are most of the labels' cost).
  virtual bool wantsAmodalBoxes() const { return false; }
};

// Wall-clock cost of a run, per stage; never part of the deterministic outputs.
// tracker_ms is the tracker's own time; it runs beside the ground truth (RunOptions::
// tracker_thread), so the loop waits only tracker_wait_ms for it after the labels are done.
struct StageTimes {
  std::vector<double> physics_ms, render_ms, ground_truth_ms, tracker_ms, tracker_wait_ms, controller_ms, tick_ms;
  std::vector<double> scan_ms;  // the obstacle scan (robot.scan), 0 without one
};
struct RunCost {
  StageTimes stages;
  double wall_s = 0;
  double sim_s = 0;
  std::string egl_platform;
  std::string gl_renderer;
};

struct RunResult {
  ScenarioSpec spec;                // as run (with the overrides applied)
  std::vector<TickRecord> ticks;
  RunCost cost;
};

class Runner {
 public:
  // Builds the world, the renderer, the tracker and the controller (the Follower, or the
  // scenario's plugin). Throws std::runtime_error (EglError, MujocoError, std::invalid_argument for
  // an unknown tracker, PluginError for a plugin that cannot be used) naming what failed.
  Runner(const ScenarioSpec& spec, const RunOptions& options);
  ~Runner();

  void addObserver(RunObserver& observer) { observers_.push_back(&observer); }
  // Runs to the end (or options.stop_at_s): start(), sense() and act() for every tick, finish().
  // A failing observer's exception propagates.
  RunResult run();

  // The same loop a tick at a time, for a caller that acts between ticks (the Python Env): start()
  // once, then while sense() is true, view() and act(); finish() at the end. Without overrides the
  // records and outputs are run()'s, byte for byte. After an exception the Runner is spent.
  void start();
  // Advances physics to the next tick, renders it, makes its masks and labels and shows it to the
  // observers (onFrame); false, doing nothing, once every tick has been acted on.
  bool sense();
  // The sensed tick, from sense() to act(): its record holds the ground truth, not yet the
  // estimate, the command or the follower's mode.
  TickView view() const;
  // The tracker and the follower of the sensed tick (or the override's estimate and command), the
  // wheels, and the observers' onTick.
  void act(const TickOverride& override = {});
  // The records of the ticks acted on so far.
  const std::vector<TickRecord>& ticks() const;
  // The run's records and costs; the Runner is spent afterwards.
  RunResult finish();

  const ScenarioSpec& spec() const { return spec_; }

 private:
  struct Impl;
  ScenarioSpec spec_;
  RunOptions options_;
  std::vector<RunObserver*> observers_;
  std::unique_ptr<Impl> impl_;
};

// The spec with a run's overrides applied (tracker type, seed). Another tracker drops the
// scenario's tracker params (a plugin named on the command line gets "{}").
ScenarioSpec applyOverrides(ScenarioSpec spec, const RunOptions& options);

}  // namespace followsim
