#include "scenarios/loop/runner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <fmt/format.h>
#include <condition_variable>
#include <functional>
#include <future>
#include <mutex>
#include <thread>
#include <optional>

#include "control/controller_plugin.h"
#include "control/follower.h"
#include "control/path_follower.h"
#include "sim/egl_context.h"
#include "sim/ground_truth.h"
#include "sim/instance_masks.h"
#include "sim/laser_scanner.h"
#include "sim/stereo_renderer.h"
#include "sim/world.h"
#include "tracking/depth_scan.h"
#include "tracking/tracker.h"

namespace followsim {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

constexpr double kInitVisibleFraction = 0.3;

// Planar point from the left camera frame (OpenCV axes) into the robot frame.
Eigen::Vector2d cameraToRobot(const Eigen::Vector3d& p_C, const Eigen::Vector3d& camera_R) {
  return {camera_R.x() + p_C.z(), camera_R.y() - p_C.x()};
}

// A point seen in the robot frame at odometry pose `then`, expressed in the robot frame at `now`.
Eigen::Vector2d moveWithOdometry(const Eigen::Vector2d& p, const Odometry& then, const Odometry& now) {
  const double c0 = std::cos(then.yaw_rad), s0 = std::sin(then.yaw_rad);
  const Eigen::Vector2d p_O(then.x_m + c0 * p.x() - s0 * p.y(), then.y_m + s0 * p.x() + c0 * p.y());
  const double c1 = std::cos(now.yaw_rad), s1 = std::sin(now.yaw_rad);
  const Eigen::Vector2d d = p_O - Eigen::Vector2d(now.x_m, now.y_m);
  return {c1 * d.x() + s1 * d.y(), -s1 * d.x() + c1 * d.y()};
}

#if defined(__SANITIZE_THREAD__)
constexpr bool kThreadSanitizer = true;
#else
constexpr bool kThreadSanitizer = false;
#endif

struct DelayedFrame {
  StereoFrame frame;
  Odometry odom;
  Eigen::Isometry3d X_WC;  // the left camera's pose in the world when the frame was taken
};

// The tracker's own thread, kept for the whole run (a thread per tick would start, and set up
// OpenCV's per-thread state, every tick): one job at a time, its result through a future.
class TrackerThread {
 public:
  TrackerThread() : thread_([this] { serve(); }) {}
  ~TrackerThread() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  std::future<TargetEstimate> run(std::function<TargetEstimate()> job) {
    std::packaged_task<TargetEstimate()> task(std::move(job));
    std::future<TargetEstimate> result = task.get_future();
    {
      std::lock_guard lock(mutex_);
      task_ = std::move(task);
    }
    wake_.notify_one();
    return result;
  }

 private:
  void serve() {
    for (;;) {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || task_.valid(); });
      if (!task_.valid()) return;
      std::packaged_task<TargetEstimate()> task = std::move(task_);
      lock.unlock();
      task();
    }
  }
  std::mutex mutex_;
  std::condition_variable wake_;
  std::packaged_task<TargetEstimate()> task_;
  bool stopping_ = false;
  std::thread thread_;
};

// The Follower, the PathFollower, or the scenario's controller plugin.
std::unique_ptr<Controller> makeController(const ScenarioSpec& spec) {
  if (spec.controller_type == "path_follower") {
    PathFollowerParams params = spec.path_follower;
    params.follower = spec.controller;
    return std::make_unique<PathFollower>(params);
  }
  if (spec.controller_plugin.library.empty()) return std::make_unique<Follower>(spec.controller, spec.path_follower);
  ControllerContext context;
  context.follow_distance_m = spec.controller.follow_distance_m;
  context.max_speed_mps = spec.controller.max_speed_mps;
  context.rate_hz = spec.scene.camera.rate_hz;
  return makePluginController(spec.controller_plugin.library, spec.controller_plugin.params_json, context);
}

}  // namespace

ScenarioSpec applyOverrides(ScenarioSpec spec, const RunOptions& options) {
  if (!options.tracker.empty() && options.tracker != spec.tracker.type) {
    spec.tracker.type = options.tracker;
    spec.tracker.plugin_params_json = "{}";  // the scenario's params are its own tracker's
  }
  if (options.seed) spec.scene.seed = *options.seed;
  return spec;
}

struct Runner::Impl {
  EglContext& egl;
  World world;
  StereoRenderer renderer;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<Tracker> tracker;
  // The obstacle scan (robot.scan): at most one of the two; the latest scan goes to the controller.
  std::unique_ptr<LaserScanner> laser;
  std::unique_ptr<StereoDepthScanner> stereo_scan;
  PlanarScan scan;
  double next_scan_s = 0;
  std::vector<TargetTruth> truth_by_index;  // for the oracle, and to initialize any tracker
  int target = -1;

  // The loop, from start() to finish().
  bool started = false;
  double tick_s = 0;
  std::int64_t tick_count = 0;
  std::int64_t delay = 0;  // frames reach the tracker this many ticks late
  std::int64_t next_tick = 0;
  RunResult result;
  std::deque<DelayedFrame> pending;
  StereoFrame frame;
  cv::Mat depth, depth_right, mask_left, mask_right;
  size_t next_event = 0;
  bool want_right_mask = false;
  bool want_amodal_boxes = false;
  std::vector<LightEvent> events;
  bool tracker_started = false;
  Clock::time_point run_start;

  // The sensed tick, from sense() to act().
  bool sensed = false;
  TickRecord rec;
  Odometry odom;
  std::optional<DelayedFrame> delayed;
  double tracker_ms = 0;
  Clock::time_point tick_start;
  std::future<TargetEstimate> tracking;
  // Last, so that it is the first to go: a job in flight reads the members above.
  std::unique_ptr<TrackerThread> tracker_thread;

  Impl(const ScenarioSpec& spec, const RunOptions& options)
      : egl(processEglContext()),
        world(spec.scene),
        renderer(world, spec.scene.camera),
        controller(makeController(spec)),
        spec_rate_hz(spec.scene.robot.scan.rate_hz) {
    for (size_t i = 0; i < spec.scene.people.size(); ++i)
      if (spec.scene.people[i].target) target = static_cast<int>(i);
    if (target < 0) throw std::invalid_argument("scenario " + spec.name + " has no target person");
    TrackerContext context;
    context.calibration = world.calibration();
    context.seed = spec.scene.seed;
    context.oracle = spec.tracker.oracle;
    context.plugin_params_json = spec.tracker.plugin_params_json;
    context.truth = [this](std::int64_t index) {
      return index >= 0 && index < static_cast<std::int64_t>(truth_by_index.size())
                 ? truth_by_index[index]
                 : TargetTruth{};
    };
    tracker = options.make_tracker ? options.make_tracker(context) : makeTracker(spec.tracker.type, context);
    const ScanConfig& scan_config = spec.scene.robot.scan;
    if (scan_config.source == ScanSource::kLaser) laser = std::make_unique<LaserScanner>(world, scan_config);
    if (scan_config.source == ScanSource::kStereo) {
      DepthScanParams p;
      p.band_min_m = scan_config.band_min_m;
      p.band_max_m = scan_config.band_max_m;
      p.range_min_m = scan_config.range_min_m;
      p.range_max_m = scan_config.range_max_m;
      stereo_scan = std::make_unique<StereoDepthScanner>(world.calibration(), p);
    }
  }

  // A new scan when one is due (every tick, or at robot.scan.rate_hz), of this tick's scene.
  void updateScan(std::int64_t tick, double t_s, const Odometry& odom) {
    if (!laser && !stereo_scan) return;
    if (spec_rate_hz > 0) {
      if (t_s < next_scan_s - 1e-9) return;
      while (next_scan_s <= t_s + 1e-9) next_scan_s += 1.0 / spec_rate_hz;
    }
    if (laser) laser->scan(tick, odom, scan);
    if (stereo_scan) stereo_scan->scan(frame, odom, scan);
  }
  double spec_rate_hz = 0;

  TargetEstimate runTracker() {
    const auto t_start = Clock::now();
    TargetEstimate estimate = tracker->update(delayed->frame, delayed->odom);
    tracker_ms = msSince(t_start);
    return estimate;
  }
};

Runner::Runner(const ScenarioSpec& spec, const RunOptions& options)
    : spec_(applyOverrides(spec, options)), options_(options), impl_(std::make_unique<Impl>(spec_, options_)) {}

Runner::~Runner() = default;

RunResult Runner::run() {
  start();
  while (sense()) act();
  return finish();
}

void Runner::start() {
  Impl& s = *impl_;
  if (s.started) throw std::logic_error("Runner::start() called twice");
  s.started = true;
  const CameraConfig& camera = spec_.scene.camera;
  s.tick_s = 1.0 / camera.rate_hz;
  const double end_s = options_.stop_at_s >= 0 ? std::min(options_.stop_at_s, spec_.duration_s)
                                               : spec_.duration_s;
  s.tick_count = cameraTickCount(end_s, camera.rate_hz);
  s.delay = static_cast<std::int64_t>(std::ceil(camera.latency_ms * 1e-3 * camera.rate_hz - 1e-9));

  s.result.cost.egl_platform = s.egl.platform();
  s.result.cost.gl_renderer = s.egl.renderer();
  s.result.ticks.reserve(s.tick_count);
  for (auto* o : observers_) o->onStart(spec_, s.world);

  for (auto* o : observers_) {
    s.want_right_mask = s.want_right_mask || o->wantsRightMask();
    s.want_amodal_boxes = s.want_amodal_boxes || o->wantsAmodalBoxes();
  }
  s.events = spec_.scene.light_events;
  std::sort(s.events.begin(), s.events.end(), [](auto& a, auto& b) { return a.at_s < b.at_s; });
  s.run_start = Clock::now();
}

bool Runner::sense() {
  Impl& s = *impl_;
  if (!s.started) throw std::logic_error("Runner::sense() before start()");
  if (s.sensed) throw std::logic_error("Runner::sense() twice without act()");
  if (s.next_tick >= s.tick_count) return false;
  World& world = s.world;
  StageTimes& times = s.result.cost.stages;
  const std::int64_t k = s.next_tick++;
  s.tick_start = Clock::now();
  const double t = k * s.tick_s;
  s.rec = TickRecord{};
  TickRecord& rec = s.rec;
  rec.index = k;
  rec.t_s = t;

  auto t0 = Clock::now();
  rec.contacts = world.advanceTo(t);
  rec.contact_people = world.lastContacts().people;
  rec.contact_static = world.lastContacts().obstacle;
  while (s.next_event < s.events.size() && s.events[s.next_event].at_s <= t + 1e-9)
    world.setLightIntensity(s.events[s.next_event++].intensity);
  times.physics_ms.push_back(msSince(t0));

  t0 = Clock::now();
  // Render into fresh buffers where someone still holds last tick's (the delay queue, a
  // dataset's writers): observers may keep the images they are shown without copying them.
  // A writer thread drops its copy with an atomic decrement: read the count with acquire, so
  // that the writer's reads of the buffer come before this thread renders into it again.
  // ThreadSanitizer cannot see that decrement (OpenCV is not instrumented) and would report
  // the reuse, so a TSan build always takes fresh buffers.
  for (cv::Mat* image : {&s.frame.left, &s.frame.right, &s.depth, &s.depth_right, &s.mask_left, &s.mask_right})
    if (image->u != nullptr &&
        (kThreadSanitizer || std::atomic_ref<int>(image->u->refcount).load(std::memory_order_acquire) > 1))
      *image = cv::Mat();
  s.frame.index = k;
  s.frame.stamp_s = t;
  s.renderer.renderColour(s.frame.left, s.frame.right, &s.depth, s.want_right_mask ? &s.depth_right : nullptr);
  times.render_ms.push_back(msSince(t0));

  // The tracker sees the frame of `delay` ticks ago, with the odometry of that moment. Once it
  // has started it needs nothing of this tick's labels (but the oracle, which reads them), so
  // it then runs on its own thread while this one makes the masks and labels.
  s.odom = world.odometry();
  s.pending.push_back({s.frame, s.odom, world.cameraPose_W(0)});
  s.delayed.reset();
  if (static_cast<std::int64_t>(s.pending.size()) > s.delay) {
    s.delayed = std::move(s.pending.front());
    s.pending.pop_front();
  }
  s.tracker_ms = 0;
  if (s.delayed && s.tracker_started && options_.tracker_thread && !s.tracker->readsGroundTruth()) {
    if (!s.tracker_thread) s.tracker_thread = std::make_unique<TrackerThread>();
    s.tracking = s.tracker_thread->run([&s] { return s.runTracker(); });
  }

  try {
    t0 = Clock::now();
    instanceMaskFromDepth(world, 0, s.depth, s.mask_left);
    if (s.want_right_mask) instanceMaskFromDepth(world, 1, s.depth_right, s.mask_right);
    rec.people = labelPeople(world, s.mask_left, s.mask_right, s.want_amodal_boxes);
    rec.target = s.target;
    const PersonTruth& target = rec.people[s.target];
    TargetTruth truth;
    truth.in_view = target.in_left;
    truth.box = target.box_left;
    truth.p_CT = target.p_C_pelvis;
    truth.visible_fraction = target.visible_fraction;
    s.truth_by_index.push_back(truth);
    times.ground_truth_ms.push_back(msSince(t0));

    const Pose2 pose = world.robotPose();
    rec.robot_W = {pose.x_m, pose.y_m, pose.yaw_rad};
    rec.odom = s.odom;
    const Eigen::Vector2d robot_xy(pose.x_m, pose.y_m);
    rec.target_distance_m = (target.p_W_pelvis.head<2>() - robot_xy).norm();
    rec.nearest_person_m = std::numeric_limits<double>::infinity();
    for (const auto& p : rec.people)
      rec.nearest_person_m = std::min(rec.nearest_person_m, (p.p_W_pelvis.head<2>() - robot_xy).norm());
    const TickView view = this->view();
    for (auto* o : observers_) o->onFrame(view);
  } catch (...) {
    // The tracker's job reads this tick's state: let it end before anyone else sees that state.
    if (s.tracking.valid()) s.tracking.wait();
    throw;
  }
  s.sensed = true;
  return true;
}

TickView Runner::view() const {
  const Impl& s = *impl_;
  const PlanarScan* scan = s.laser || s.stereo_scan ? &s.scan : nullptr;
  return TickView{s.rec, s.frame, s.depth, s.depth_right, s.mask_left, s.mask_right, s.world, scan};
}

void Runner::act(const TickOverride& override) {
  Impl& s = *impl_;
  if (!s.sensed) throw std::logic_error("Runner::act() without a sensed tick");
  if (override.estimate && s.tracking.valid())
    throw std::logic_error("Runner::act(): an estimate override needs RunOptions::tracker_thread false");
  World& world = s.world;
  StageTimes& times = s.result.cost.stages;
  TickRecord& rec = s.rec;
  s.sensed = false;

  auto t0 = Clock::now();
  TargetInRobot target_R;
  auto take = [&](const TargetEstimate& estimate) {
    target_R.seen = estimate.seen;
    target_R.has_position = estimate.has_position;
    target_R.confidence = estimate.confidence;
    target_R.state = estimate.state;
  };
  if (override.estimate) {
    // Of this tick's frame: placed with this tick's camera, no odometry to make up.
    rec.tracker_ran = true;
    rec.estimate = *override.estimate;
    take(rec.estimate);
    if (rec.estimate.has_position) {
      rec.estimate_xy_W = (world.cameraPose_W(0) * rec.estimate.p_CT).head<2>();
      target_R.p_RT = cameraToRobot(rec.estimate.p_CT, world.leftCamera_R());
    }
  } else if (s.delayed) {
    const TargetTruth& seen_truth = s.truth_by_index[s.delayed->frame.index];
    if (!s.tracker_started && seen_truth.in_view && seen_truth.visible_fraction >= kInitVisibleFraction) {
      s.tracker->init(s.delayed->frame, seen_truth.box, s.delayed->odom);
      s.tracker_started = true;
    }
    if (s.tracker_started) {
      rec.tracker_ran = true;
      rec.estimate = s.tracking.valid() ? s.tracking.get() : s.runTracker();
      take(rec.estimate);
      if (rec.estimate.has_position)
        rec.estimate_xy_W = (s.delayed->X_WC * rec.estimate.p_CT).head<2>();
      if (rec.estimate.has_position)
        target_R.p_RT = moveWithOdometry(cameraToRobot(rec.estimate.p_CT, world.leftCamera_R()),
                                         s.delayed->odom, s.odom);
    }
  }
  times.tracker_ms.push_back(s.tracker_ms);
  times.tracker_wait_ms.push_back(msSince(t0));

  t0 = Clock::now();
  s.updateScan(rec.index, rec.t_s, s.odom);
  times.scan_ms.push_back(msSince(t0));

  t0 = Clock::now();
  VelocityCommand command;
  if (override.command) {
    command = *override.command;
    rec.follower_mode = kExternalCommandMode;
  } else {
    command = s.controller->step(target_R, s.odom, s.scan, s.tick_s);
    rec.follower_mode = s.controller->modeName();
  }
  world.setCommand(command.v_mps, command.omega_radps);
  rec.command = command;
  times.controller_ms.push_back(msSince(t0));

  const TickView view = this->view();
  for (auto* o : observers_) o->onTick(view);
  s.result.ticks.push_back(std::move(rec));
  // Let go of the tracker's frame, so that the next render may reuse its buffers.
  s.delayed.reset();
  times.tick_ms.push_back(msSince(s.tick_start));
}

const std::vector<TickRecord>& Runner::ticks() const { return impl_->result.ticks; }

RunResult Runner::finish() {
  Impl& s = *impl_;
  RunResult result = std::move(s.result);
  result.cost.wall_s = std::chrono::duration<double>(Clock::now() - s.run_start).count();
  result.cost.sim_s = (s.tick_count - 1) * s.tick_s;
  result.spec = spec_;
  return result;
}

}  // namespace followsim
