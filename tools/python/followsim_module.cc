// The followsim package's extension module (followsim._followsim): the closed loop a tick at a
// time for followsim.Env, followsim.run() over the run command's own runAndRecord(), and a Tracker
// that calls a Python object. followsim/__init__.py holds the Env class and the default reward.
//
// The GIL is released while the loop renders and steps; a Python tracker takes it back for its
// own calls. Images reach Python without a copy: a read-only numpy array holds a reference to the
// loop's buffer, which the loop then never writes again (it renders the next tick into a fresh one).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "scenarios/loop/run_metrics.h"
#include "scenarios/loop/run_outputs.h"
#include "scenarios/loop/runner.h"
#include "scenarios/results/output_files.h"
#include "scenarios/spec/spec.h"
#include "scenarios/spec/sweep.h"
#include "sim/world.h"
#include "tracking/stereo_range.h"
#include "tracking/tracker.h"

namespace py = pybind11;

namespace followsim {
namespace {

// The process has one GL context and the loop is not re-entrant: a Python thread that steps while
// another one does waits here (with the GIL released, so a Python tracker can still be called).
std::mutex& loopMutex() {
  static std::mutex mutex;
  return mutex;
}

// A Python exception raised by a user's tracker, with the exception kept as the cause.
class PythonTrackerError : public std::runtime_error {
 public:
  PythonTrackerError(const std::string& message, std::shared_ptr<py::error_already_set> cause)
      : std::runtime_error(message), cause_(std::move(cause)) {}
  const std::shared_ptr<py::error_already_set>& cause() const { return cause_; }

 private:
  std::shared_ptr<py::error_already_set> cause_;
};

// A Python object held from C++ objects that are copied and destroyed without the GIL (a
// RunOptions, a Runner's tracker): the reference is dropped with the GIL taken.
using SharedPyObject = std::shared_ptr<py::object>;
SharedPyObject sharePyObject(py::object object) {
  return SharedPyObject(new py::object(std::move(object)), [](py::object* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
}

py::array imageArray(const cv::Mat& image) {
  auto* keep = new cv::Mat(image);  // a reference to the buffer, not a copy
  py::capsule owner(keep, [](void* p) { delete static_cast<cv::Mat*>(p); });
  std::vector<py::ssize_t> shape{image.rows, image.cols};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(image.step[0]), static_cast<py::ssize_t>(image.elemSize())};
  if (image.channels() > 1) {
    shape.push_back(image.channels());
    strides.push_back(static_cast<py::ssize_t>(image.elemSize1()));
  }
  const py::dtype type = image.depth() == CV_32F ? py::dtype::of<float>() : py::dtype::of<std::uint8_t>();
  py::array array(type, shape, strides, keep->data, owner);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

py::tuple boxTuple(const cv::Rect2d& box) { return py::make_tuple(box.x, box.y, box.width, box.height); }
py::tuple vectorTuple(const Eigen::Vector3d& p) { return py::make_tuple(p.x(), p.y(), p.z()); }

py::dict odometryDict(const Odometry& odom) {
  py::dict d;
  d["x"] = odom.x_m;
  d["y"] = odom.y_m;
  d["yaw"] = odom.yaw_rad;
  d["v"] = odom.v_mps;
  d["omega"] = odom.omega_radps;
  return d;
}

py::dict frameDict(const StereoFrame& frame) {
  py::dict d;
  d["left"] = imageArray(frame.left);
  d["right"] = imageArray(frame.right);
  d["time"] = frame.stamp_s;
  d["index"] = frame.index;
  return d;
}

py::object estimateDict(const TickRecord& r) {
  if (!r.tracker_ran) return py::none();
  const TargetEstimate& e = r.estimate;
  py::dict d;
  d["seen"] = e.seen;
  d["box"] = boxTuple(e.box);
  d["position"] = e.has_position ? py::object(vectorTuple(e.p_CT)) : py::object(py::none());
  d["confidence"] = e.confidence;
  d["state"] = std::string(toString(e.state));
  return d;
}

// An estimate from Python: None, a dict or an object with the attributes seen, box, position,
// confidence and state (every one optional; see followsim.Estimate). Throws std::invalid_argument
// starting with `where`.
struct ParsedEstimate {
  TargetEstimate estimate;
  bool wants_range = false;  // seen with a box and no position: the loop measures its range
};

std::vector<double> numbers(const py::handle& value, size_t count, const std::string& what) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) || py::len(value) != count)
    throw std::invalid_argument(what + " must be " + std::to_string(count) + " numbers, got " +
                                std::string(py::repr(value)));
  std::vector<double> out;
  const auto sequence = py::reinterpret_borrow<py::sequence>(value);
  for (size_t i = 0; i < count; ++i) {
    const py::object item = sequence[i];
    double v = 0;
    try {
      v = py::cast<double>(item);
    } catch (const py::cast_error&) {
      throw std::invalid_argument(what + " must be " + std::to_string(count) + " numbers, got " +
                                  std::string(py::repr(value)));
    }
    if (!std::isfinite(v)) throw std::invalid_argument(what + " must be finite, got " + std::string(py::repr(value)));
    out.push_back(v);
  }
  return out;
}

ParsedEstimate parseEstimate(const py::handle& value, const std::string& where) {
  static const char* const kFields[] = {"seen", "box", "position", "confidence", "state"};
  ParsedEstimate parsed;
  TargetEstimate& e = parsed.estimate;
  if (value.is_none()) return parsed;
  const bool is_dict = py::isinstance<py::dict>(value);
  if (is_dict) {
    for (const auto item : py::reinterpret_borrow<py::dict>(value)) {
      const std::string key = py::str(item.first);
      if (std::find(std::begin(kFields), std::end(kFields), key) == std::end(kFields))
        throw std::invalid_argument(where + ": unknown estimate key '" + key +
                                    "' (known: seen, box, position, confidence, state)");
    }
  } else if (!py::hasattr(value, "seen") && !py::hasattr(value, "box")) {
    throw std::invalid_argument(where + ": an estimate must be None, a dict or an object with seen/box/position/"
                                "confidence/state (followsim.Estimate), got " + std::string(py::repr(value)));
  }
  auto field = [&](const char* name) -> py::object {
    if (is_dict) {
      const auto d = py::reinterpret_borrow<py::dict>(value);
      return d.contains(name) ? py::object(d[name]) : py::object(py::none());
    }
    return py::getattr(value, name, py::none());
  };
  const py::object box = field("box"), seen = field("seen"), position = field("position");
  const py::object confidence = field("confidence"), state = field("state");
  if (!box.is_none()) {
    const auto b = numbers(box, 4, where + ": box (x, y, w, h)");
    if (b[2] <= 0 || b[3] <= 0) throw std::invalid_argument(where + ": box needs a positive width and height, got " + std::string(py::repr(box)));
    e.box = cv::Rect2d(b[0], b[1], b[2], b[3]);
  }
  e.seen = seen.is_none() ? !box.is_none() : py::cast<bool>(py::bool_(seen));
  if (e.seen && box.is_none()) throw std::invalid_argument(where + ": seen without a box");
  if (!position.is_none()) {
    const auto p = numbers(position, 3, where + ": position (x, y, z, left camera frame, metres)");
    e.p_CT = Eigen::Vector3d(p[0], p[1], p[2]);
    e.has_position = true;
  }
  parsed.wants_range = e.seen && !e.has_position;
  e.confidence = e.seen ? 1.0 : 0.0;
  if (!confidence.is_none()) {
    e.confidence = numbers(py::make_tuple(confidence), 1, where + ": confidence")[0];
    if (e.confidence < 0 || e.confidence > 1)
      throw std::invalid_argument(where + ": confidence must be in [0, 1], got " + std::string(py::repr(confidence)));
  }
  e.state = e.seen ? TrackState::kTracking : TrackState::kLost;
  if (!state.is_none()) {
    const std::string s = py::isinstance<py::str>(state) ? std::string(py::str(state)) : std::string();
    if (s == "tracking") e.state = TrackState::kTracking;
    else if (s == "occluded") e.state = TrackState::kOccluded;
    else if (s == "lost") e.state = TrackState::kLost;
    else
      throw std::invalid_argument(where + ": state must be 'tracking', 'occluded' or 'lost', got " +
                                  std::string(py::repr(state)));
  }
  return parsed;
}

// A box-only estimate's range, from the same region stereo as the OpenCV baseline trackers'.
void measureRange(ParsedEstimate& parsed, const StereoRange& range, const StereoFrame& frame) {
  if (!parsed.wants_range) return;
  const RegionRange r = range.measure(frame, parsed.estimate.box);
  if (!r.valid) return;
  parsed.estimate.has_position = true;
  parsed.estimate.p_CT = r.p_C;
}

// A tracker written in Python: an object with init(frame, box, odometry) and update(frame,
// odometry) -> estimate. Its exceptions become PythonTrackerError naming the call and the frame.
class PythonTracker : public Tracker {
 public:
  PythonTracker(SharedPyObject object, std::string class_name, const TrackerContext& context)
      : object_(std::move(object)),
        class_name_(std::move(class_name)),
        name_("python:" + class_name_),
        range_(context.calibration) {}

  std::string name() const override { return name_; }

 protected:
  void doInit(const StereoFrame& frame, const cv::Rect2d& box, const Odometry& odom) override {
    py::gil_scoped_acquire gil;
    call("init", frame, [&] { return object_->attr("init")(frameDict(frame), boxTuple(box), odometryDict(odom)); });
  }

  TargetEstimate doUpdate(const StereoFrame& frame, const Odometry& odom) override {
    ParsedEstimate parsed;
    {
      py::gil_scoped_acquire gil;
      const py::object result =
          call("update", frame, [&] { return object_->attr("update")(frameDict(frame), odometryDict(odom)); });
      try {
        parsed = parseEstimate(result, where("update", frame) + " returned a bad estimate");
      } catch (const std::invalid_argument& e) {
        throw PythonTrackerError(e.what(), nullptr);
      }
    }
    measureRange(parsed, range_, frame);
    return parsed.estimate;
  }

 private:
  std::string where(const char* method, const StereoFrame& frame) const {
    char time[32];
    std::snprintf(time, sizeof time, "%.3f", frame.stamp_s);
    return "the Python tracker " + class_name_ + "." + method + "() at frame " + std::to_string(frame.index) +
           " (t = " + time + " s)";
  }
  template <class Call>
  py::object call(const char* method, const StereoFrame& frame, const Call& body) {
    try {
      return body();
    } catch (py::error_already_set& e) {
      const std::string message = where(method, frame) + " raised " + e.what();
      throw PythonTrackerError(message, std::make_shared<py::error_already_set>(std::move(e)));
    }
  }

  SharedPyObject object_;
  std::string class_name_;
  std::string name_;
  StereoRange range_;
};

// Env's and run()'s tracker argument: None (the scenario's), a tracker name, or a Python object.
void setTracker(RunOptions& options, const py::object& tracker) {
  if (tracker.is_none()) return;
  if (py::isinstance<py::str>(tracker)) {
    options.tracker = tracker.cast<std::string>();
    return;
  }
  if (!py::hasattr(tracker, "init") || !py::hasattr(tracker, "update"))
    throw py::type_error("tracker must be None, a tracker name ('stereo', 'oracle', 'kcf', ...) or an object with "
                         "init(frame, box, odometry) and update(frame, odometry) methods, got " +
                         std::string(py::repr(tracker)));
  const std::string class_name = py::str(tracker.get_type().attr("__name__"));
  options.tracker = "python:" + class_name;
  SharedPyObject object = sharePyObject(tracker);
  options.make_tracker = [object, class_name](const TrackerContext& context) {
    return std::make_unique<PythonTracker>(object, class_name, context);
  };
}

ScenarioSpec loadSpec(const std::string& scenario, const std::optional<std::string>& variant) {
  return loadScenarioVariant(scenario, variant.value_or(""));
}

py::object jsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

// The loop a tick at a time: what followsim.Env steps.
class Loop {
 public:
  Loop(const std::string& scenario, const py::object& tracker, std::optional<std::uint64_t> seed, bool depth,
       const std::optional<std::string>& variant)
      : spec_(loadSpec(scenario, variant)), seed_(seed), depth_(depth) {
    setTracker(options_, tracker);
    // The tracker runs in line, so that a tick's action can stand in for it.
    options_.tracker_thread = false;
    spec_ = applyOverrides(spec_, options_);
  }

  py::tuple reset(std::optional<std::uint64_t> seed) {
    if (seed) seed_ = seed;
    RunOptions options = options_;
    options.seed = seed_;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(loopMutex());
      runner_.reset();
      range_.reset();
      runner_ = std::make_unique<Runner>(spec_, options);
      runner_->addObserver(amodal_);
      runner_->start();
      runner_->sense();
      calibration_ = runner_->view().world.calibration();
      range_ = std::make_unique<StereoRange>(calibration_);
    }
    ended_ = false;
    obs_ = observation();
    return py::make_tuple(obs_, info(runner_->view().record, nullptr));
  }

  // (obs, info, terminated, truncated); the reward is the Python side's.
  py::tuple step(const py::object& action) {
    if (!runner_) throw std::logic_error("step() before reset()");
    if (ended_) throw std::logic_error("step() after the episode ended (truncated); call reset()");
    TickOverride override;
    ParsedEstimate parsed;
    bool has_estimate = false;
    if (!action.is_none()) {
      if (py::isinstance<py::dict>(action) || py::hasattr(action, "seen") || py::hasattr(action, "box")) {
        parsed = parseEstimate(action, "step(action)");
        has_estimate = true;
      } else {
        const auto c = numbers(action, 2, "step(action): wheel commands (v, omega)");
        override.command = VelocityCommand{c[0], c[1]};
      }
    }
    bool more = false;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(loopMutex());
      if (has_estimate) {
        measureRange(parsed, *range_, runner_->view().frame);
        override.estimate = parsed.estimate;
      }
      try {
        runner_->act(override);
        more = runner_->sense();
      } catch (...) {
        runner_.reset();  // spent: the next call must reset()
        throw;
      }
    }
    const TickRecord& acted = runner_->ticks().back();
    if (!more) {
      ended_ = true;
      return py::make_tuple(obs_, info(acted, &acted), false, true);
    }
    obs_ = observation();
    return py::make_tuple(obs_, info(runner_->view().record, &acted), false, false);
  }

  py::object metrics() const {
    if (!runner_) throw std::logic_error("metrics() before reset() (or after close())");
    const Metrics m = computeMetrics(runner_->ticks(), runner_->spec());
    return jsonToPython(makeMetricsFile(m, evaluate(m, runner_->spec().expect)).metrics);
  }

  void close() {
    py::gil_scoped_release release;
    std::lock_guard lock(loopMutex());
    runner_.reset();
  }

  const ScenarioSpec& spec() const { return spec_; }
  py::dict calibration() const {
    if (!range_) throw std::logic_error("calibration before reset()");
    const StereoCalibration& c = calibration_;
    py::dict d;
    d["fx"] = c.intrinsics.fx;
    d["fy"] = c.intrinsics.fy;
    d["cx"] = c.intrinsics.cx;
    d["cy"] = c.intrinsics.cy;
    d["width"] = c.intrinsics.width;
    d["height"] = c.intrinsics.height;
    d["baseline"] = c.baseline_m;
    d["mount_height"] = c.mount.height_m;
    d["mount_forward"] = c.mount.forward_m;
    d["mount_left"] = c.mount.left_m;
    d["mount_pitch"] = c.mount.pitch_rad;
    return d;
  }
  std::int64_t tickCount() const { return cameraTickCount(spec_.duration_s, spec_.scene.camera.rate_hz); }

 private:
  py::dict observation() const {
    const TickView view = runner_->view();
    py::dict obs;
    obs["left"] = imageArray(view.frame.left);
    obs["right"] = imageArray(view.frame.right);
    if (depth_) obs["depth"] = imageArray(view.depth_left);
    obs["odometry"] = odometryDict(view.record.odom);
    obs["time"] = view.record.t_s;
    return obs;
  }

  // The truth of tick `r`, and what drove the robot at tick `acted` (none at reset).
  py::dict info(const TickRecord& r, const TickRecord* acted) const {
    py::dict truth;
    truth["robot"] = py::dict(py::arg("x") = r.robot_W.x(), py::arg("y") = r.robot_W.y(), py::arg("yaw") = r.robot_W.z());
    const PersonTruth& target = r.people[r.target];
    truth["target"] = r.target;
    truth["target_id"] = target.id;
    truth["target_distance"] = r.target_distance_m;
    truth["target_visible_fraction"] = target.visible_fraction;
    truth["target_box"] = target.in_left ? py::object(boxTuple(target.box_left)) : py::object(py::none());
    truth["nearest_person_distance"] = r.nearest_person_m;
    truth["contacts"] = r.contacts;
    py::list touched;
    for (int i : r.contact_people) touched.append(r.people[i].id);
    truth["contact_people"] = touched;
    truth["contact_static"] = r.contact_static;
    py::list people;
    for (const PersonTruth& p : r.people) {
      py::dict d;
      d["id"] = p.id;
      d["is_target"] = p.target;
      d["position"] = vectorTuple(p.p_W_pelvis);
      d["position_camera"] = vectorTuple(p.p_C_pelvis);
      d["heading"] = p.heading_rad;
      d["visible_fraction"] = p.visible_fraction;
      d["box"] = p.in_left ? py::object(boxTuple(p.box_left)) : py::object(py::none());
      d["amodal_box"] = p.amodal_left ? py::object(boxTuple(*p.amodal_left)) : py::object(py::none());
      people.append(d);
    }
    truth["people"] = people;

    py::dict info;
    info["tick"] = r.index;
    info["time"] = r.t_s;
    info["follow_distance"] = spec_.controller.follow_distance_m;
    info["truth"] = truth;
    if (acted) {
      info["command"] = py::make_tuple(acted->command.v_mps, acted->command.omega_radps);
      info["estimate"] = estimateDict(*acted);
      info["follower_mode"] = acted->follower_mode;
    }
    return info;
  }

  ScenarioSpec spec_;
  RunOptions options_;
  std::optional<std::uint64_t> seed_;
  bool depth_;
  // info()'s people carry their amodal boxes.
  struct WantsAmodalBoxes : RunObserver {
    bool wantsAmodalBoxes() const override { return true; }
  } amodal_;
  std::unique_ptr<Runner> runner_;
  StereoCalibration calibration_;
  std::unique_ptr<StereoRange> range_;  // for estimate actions without a position
  bool ended_ = false;
  py::object obs_;
};

py::object runScenario(const std::string& scenario, const py::object& tracker, const std::optional<std::string>& out,
                       std::optional<std::uint64_t> seed, const std::optional<std::string>& variant, bool thumbnails) {
  const std::vector<SweepVariant> variants = loadScenarioRuns(scenario);
  const SweepVariant& chosen = variant ? findVariant(variants, *variant) : variants.front();
  RunOptions options;
  setTracker(options, tracker);
  options.seed = seed;
  const std::filesystem::path dir = out ? std::filesystem::path(*out) : std::filesystem::path("runs") / chosen.spec.name;
  RecordOptions record;
  record.thumbnails = thumbnails;
  nlohmann::json file;
  {
    py::gil_scoped_release release;
    std::lock_guard lock(loopMutex());
    file = toJson(runAndRecord(chosen, options, dir, record).file);
  }
  return jsonToPython(file);
}

}  // namespace
}  // namespace followsim

PYBIND11_MODULE(_followsim, m) {
  using namespace followsim;
  m.doc() = "followsim's closed loop for Python; use the followsim package (followsim.Env, followsim.run).";

  static py::exception<ScenarioError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  static py::exception<OutputError> output_error(m, "OutputError", PyExc_OSError);
  static py::exception<PythonTrackerError> tracker_error(m, "TrackerError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const PythonTrackerError& e) {
      if (e.cause()) {
        py::raise_from(*e.cause(), tracker_error.ptr(), e.what());
      } else {
        PyErr_SetString(tracker_error.ptr(), e.what());
      }
    } catch (const ScenarioError& e) {
      PyErr_SetString(scenario_error.ptr(), e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(output_error.ptr(), e.what());
    }
  });

  m.attr("VISIBLE_FRACTION") = kVisibleFraction;

  py::class_<Loop>(m, "Loop", "The closed loop a tick at a time (followsim.Env's engine).")
      .def(py::init<const std::string&, const py::object&, std::optional<std::uint64_t>, bool,
                    const std::optional<std::string>&>(),
           py::arg("scenario"), py::arg("tracker") = py::none(), py::arg("seed") = py::none(),
           py::arg("depth") = false, py::arg("variant") = py::none())
      .def("reset", &Loop::reset, py::arg("seed") = py::none())
      .def("step", &Loop::step, py::arg("action"))
      .def("metrics", &Loop::metrics)
      .def("close", &Loop::close)
      .def_property_readonly("name", [](const Loop& l) { return l.spec().name; })
      .def_property_readonly("tracker", [](const Loop& l) { return l.spec().tracker.type; })
      .def_property_readonly("follow_distance", [](const Loop& l) { return l.spec().controller.follow_distance_m; })
      .def_property_readonly("duration", [](const Loop& l) { return l.spec().duration_s; })
      .def_property_readonly("rate_hz", [](const Loop& l) { return l.spec().scene.camera.rate_hz; })
      .def_property_readonly("tick_count", &Loop::tickCount)
      .def_property_readonly("calibration", &Loop::calibration)
      .def_property_readonly("image_size", [](const Loop& l) {
        return py::make_tuple(l.spec().scene.camera.width, l.spec().scene.camera.height);
      });

  m.def("run", &runScenario, py::arg("scenario"), py::arg("tracker") = py::none(), py::arg("out") = py::none(),
        py::arg("seed") = py::none(), py::arg("variant") = py::none(), py::arg("thumbnails") = true);
}
