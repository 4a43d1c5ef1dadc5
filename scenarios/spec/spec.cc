#include "scenarios/spec/spec.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include "control/controller_plugin.h"
#include "scenarios/spec/scene_clearance.h"
#include "scenarios/spec/sweep.h"
#include "scenarios/spec/yaml_reader.h"
#include "sim/reactive_people.h"
#include "sim/world.h"
#include "tracking/tracker_plugin.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

namespace followsim {

namespace {

using namespace yaml;  // the checking reader: Reader, Range, joinKey, ...

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Trackers named in DESIGN.md; accepted even before their implementation is registered, so a
// scenario file does not depend on how far tracking/ has got. makeTracker() has the last word.
const char* const kDocumentedTrackers[] = {"stereo", "oracle", "kcf", "csrt", "mil", "boosting", "plugin"};

void setIf(double& out, std::optional<double> v) {
  if (v) out = *v;
}

constexpr const char* kRateWhy = "the physics rate: a camera tick needs a physics step";
constexpr const char* kLatencyWhy = "a second behind the scene";

// A camera rate or latency, in the file's camera: or a sweep: list.
std::optional<double> readRate(Reader& r, const YAML::Node& v, const std::string& k) {
  auto x = r.number(v, k, kPositive);
  if (x && !r.atMost(v, k, *x, kMaxCameraRateHz, "Hz", kRateWhy)) return std::nullopt;
  return x;
}
std::optional<double> readLatency(Reader& r, const YAML::Node& v, const std::string& k) {
  auto x = r.number(v, k, kNonNegative);
  if (x && !r.atMost(v, k, *x, kMaxLatencyMs, "ms", kLatencyWhy)) return std::nullopt;
  return x;
}

// A list's length against its bound; reports a longer one (which is then not read).
bool listWithin(Reader& r, const YAML::Node& n, const std::string& key, std::size_t max, const std::string& what,
                const std::string& why) {
  if (n.size() <= max) return true;
  r.report(n, key, fmt::format("lists {} {}; at most {} ({})", n.size(), what, max, why));
  return false;
}

void readCamera(Reader& r, const YAML::Node& n, const std::string& path, CameraConfig& cam) {
  if (!r.isMap(n, path)) return;
  r.checkKeys(n, path, {"width", "height", "fovy_deg", "baseline", "mount_height", "pitch_deg", "rate_hz",
                        "latency_ms", "shadows", "antialias", "lod_px"});
  // Plain variables, not structured bindings: clang 14 (the fuzz build) cannot capture those.
  for (const auto& entry : {std::pair{"width", &cam.width}, std::pair{"height", &cam.height}}) {
    const char* name = entry.first;
    int* side = entry.second;
    optionalKey(n, name, path, [&](auto& v, auto k) {
      auto x = r.integer(v, k, {1, HUGE_VAL});
      if (x && r.atMost(v, k, static_cast<double>(*x), kMaxImageSidePx, "px", "the largest image rendered"))
        *side = static_cast<int>(*x);
    });
  }
  optionalKey(n, "fovy_deg", path,
              [&](auto& v, auto k) { setIf(cam.fovy_deg, r.number(v, k, {0, 180, true, true})); });
  optionalKey(n, "baseline", path,
              [&](auto& v, auto k) { setIf(cam.baseline_m, r.number(v, k, kPositive)); });
  optionalKey(n, "mount_height", path,
              [&](auto& v, auto k) { setIf(cam.mount_height_m, r.number(v, k, kPositive)); });
  optionalKey(n, "pitch_deg", path, [&](auto& v, auto k) {
    if (auto x = r.number(v, k, {-60, 60})) cam.pitch_rad = *x * kDegToRad;
  });
  optionalKey(n, "rate_hz", path, [&](auto& v, auto k) { setIf(cam.rate_hz, readRate(r, v, k)); });
  optionalKey(n, "latency_ms", path, [&](auto& v, auto k) { setIf(cam.latency_ms, readLatency(r, v, k)); });
  optionalKey(n, "shadows", path, [&](auto& v, auto k) {
    if (auto b = r.boolean(v, k)) cam.shadows = *b;
  });
  optionalKey(n, "antialias", path, [&](auto& v, auto k) {
    if (auto x = r.integer(v, k, {0, 16})) cam.antialias_samples = static_cast<int>(*x);
  });
  optionalKey(n, "lod_px", path, [&](auto& v, auto k) { setIf(cam.lod_px, r.number(v, k, {0, 10})); });
}

// robot.scan: where the controller's obstacle scan comes from (sim/scene_config.h ScanConfig).
void readScan(Reader& r, const YAML::Node& n, const std::string& path, ScanConfig& scan) {
  if (!r.isMap(n, path)) return;
  r.checkKeys(n, path, {"source", "beams", "fov_deg", "range_min", "range_max", "rate_hz", "noise_sigma", "height",
                        "forward", "band"});
  requiredKey(r, n, "source", path, [&](auto& v, auto k) {
    if (auto t = r.string(v, k)) {
      if (*t == "laser")
        scan.source = ScanSource::kLaser;
      else if (*t == "stereo")
        scan.source = ScanSource::kStereo;
      else
        r.report(v, k, "unknown scan source '" + *t + "' (known: laser, stereo)");
    }
  });
  // Keys of the laser alone, and of the stereo scan alone.
  const bool laser = scan.source == ScanSource::kLaser, stereo = scan.source == ScanSource::kStereo;
  for (const char* key : {"beams", "fov_deg", "noise_sigma", "height", "forward"})
    if (stereo && n[key].IsDefined()) r.report(n[key], joinKey(path, key), "a setting of the laser (source: laser)");
  if (laser && n["band"].IsDefined())
    r.report(n["band"], joinKey(path, "band"), "a setting of the stereo scan (source: stereo)");
  optionalKey(n, "beams", path, [&](auto& v, auto k) {
    if (auto x = r.integer(v, k, {1, HUGE_VAL});
        x && r.atMost(v, k, static_cast<double>(*x), kMaxScanBeams, "", "a beam every 0.1 degree"))
      scan.beams = static_cast<int>(*x);
  });
  optionalKey(n, "fov_deg", path, [&](auto& v, auto k) {
    if (auto x = r.number(v, k, {0, 360, true, false})) scan.fov_rad = *x * kDegToRad;
  });
  optionalKey(n, "range_min", path, [&](auto& v, auto k) { setIf(scan.range_min_m, r.number(v, k, kNonNegative)); });
  optionalKey(n, "range_max", path, [&](auto& v, auto k) {
    if (auto x = r.number(v, k, kPositive); x && r.atMost(v, k, *x, kMaxScanRangeM, "m", "beyond any indoor scanner"))
      scan.range_max_m = *x;
  });
  optionalKey(n, "rate_hz", path, [&](auto& v, auto k) { setIf(scan.rate_hz, readRate(r, v, k)); });
  optionalKey(n, "noise_sigma", path, [&](auto& v, auto k) {
    if (auto x = r.number(v, k, kNonNegative); x && r.atMost(v, k, *x, kMaxScanNoiseM, "m", "noise beyond a metre is no scan"))
      scan.noise_sigma_m = *x;
  });
  optionalKey(n, "height", path, [&](auto& v, auto k) {
    if (auto x = r.number(v, k, kPositive); x && r.atMost(v, k, *x, kMaxScanHeightM, "m", "a base scanner below the robot's top"))
      scan.height_m = *x;
  });
  optionalKey(n, "forward", path, [&](auto& v, auto k) {
    if (auto x = r.number(v, k, {-kMaxScanHeightM, kMaxScanHeightM})) scan.forward_m = *x;
  });
  optionalKey(n, "band", path, [&](auto& v, auto k) {
    if (auto xs = r.numbers(v, k, 2, "[min, max] m above the floor", {0, kMaxScanHeightM})) {
      if ((*xs)[0] >= (*xs)[1])
        r.report(v, k, fmt::format("min must be below max, got [{}, {}]", (*xs)[0], (*xs)[1]));
      else
        scan.band_min_m = (*xs)[0], scan.band_max_m = (*xs)[1];
    }
  });
  if (scan.range_min_m >= scan.range_max_m) {
    const YAML::Node at = n["range_min"].IsDefined() ? n["range_min"] : n;
    r.report(at, joinKey(path, "range_min"),
             fmt::format("must be below range_max ({} m), got {}", scan.range_max_m, scan.range_min_m));
  }
}

// start_ok: false when a start is given that could not be read.
void readRobot(Reader& r, const YAML::Node& n, const std::string& path, RobotConfig& robot,
               bool& has_max_speed, bool& start_ok) {
  if (!r.isMap(n, path)) {
    start_ok = false;
    return;
  }
  r.checkKeys(n, path, {"start", "max_speed", "scan"});
  optionalKey(n, "scan", path, [&](auto& v, auto k) { readScan(r, v, k, robot.scan); });
  optionalKey(n, "start", path, [&](auto& v, auto k) {
    auto xs = r.numbers(v, k, 3, "[x, y, yaw_deg]");
    start_ok = xs.has_value();
    if (xs) robot.start = {(*xs)[0], (*xs)[1], (*xs)[2] * kDegToRad};
  });
  optionalKey(n, "max_speed", path, [&](auto& v, auto k) {
    if (auto x = r.number(v, k, kPositive)) {
      robot.max_speed_mps = *x;
      has_max_speed = true;
    }
  });
}

// A plugin's params: map as JSON. Plain scalars are numbers, booleans or null where YAML's core
// schema reads them so, else strings; quoted scalars stay strings.
nlohmann::json yamlToJson(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) j[kv.first.Scalar()] = yamlToJson(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& item : n) j.push_back(yamlToJson(item));
    return j;
  }
  if (!n.IsScalar()) return nullptr;
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return s;
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  if (s == "null" || s == "Null" || s == "NULL" || s == "~") return nullptr;
  long long i = 0;
  if (YAML::convert<long long>::decode(n, i)) return i;
  double d = 0;
  if (YAML::convert<double>::decode(n, d) && std::isfinite(d)) return d;
  return s;
}

// library: and params: of a tracker or controller block with type: plugin. The library is resolved
// against the scenario file's folder and opened and checked by `open`; returns its absolute path,
// or an empty one after reporting why it cannot be used.
std::filesystem::path readPluginKeys(Reader& r, const YAML::Node& n, const std::string& path,
                                     PluginLibrary (*open)(const std::filesystem::path&), std::string& params_json) {
  std::filesystem::path library;
  const YAML::Node lib = n["library"];
  const std::string lib_key = joinKey(path, "library");
  if (!lib.IsDefined()) {
    r.report(n, lib_key, "missing (required with type: plugin)");
  } else if (auto text = r.string(lib, lib_key)) {
    if (text->empty()) {
      r.report(lib, lib_key, "must not be empty");
    } else {
      std::filesystem::path p(*text);
      if (p.is_relative()) p = std::filesystem::path(r.file()).parent_path() / p;
      p = std::filesystem::absolute(p).lexically_normal();
      try {
        open(p);
        library = p;
      } catch (const PluginError& e) {
        r.report(lib, lib_key, e.what());
      }
    }
  }
  optionalKey(n, "params", path, [&](auto& v, auto k) {
    if (!r.isMap(v, k)) return;
    for (const auto& kv : v)
      if (!kv.first.IsScalar()) r.report(kv.first, k, "map keys must be plain names, got " + describe(kv.first));
    params_json = yamlToJson(v).dump();
  });
  return library;
}

// library: and params: in a block whose type is not plugin.
void rejectPluginKeys(Reader& r, const YAML::Node& n, const std::string& path) {
  for (const char* key : {"library", "params"})
    if (n[key].IsDefined()) r.report(n[key], joinKey(path, key), "only with type: plugin");
}

void readTracker(Reader& r, const YAML::Node& n, const std::string& path, TrackerSpec& tracker) {
  if (!r.isMap(n, path)) return;
  r.checkKeys(n, path, {"type", "oracle", "library", "params"});
  bool plugin = false;
  optionalKey(n, "type", path, [&](auto& v, auto k) {
    auto type = r.string(v, k);
    if (!type) return;
    std::vector<std::string> known(std::begin(kDocumentedTrackers), std::end(kDocumentedTrackers));
    for (const auto& name : trackerNames())
      if (std::find(known.begin(), known.end(), name) == known.end()) known.push_back(name);
    if (std::find(known.begin(), known.end(), *type) == known.end())
      r.report(v, k, "unknown tracker '" + *type + "' (known: " + joinList(known) + ")");
    else if (*type == "plugin")
      plugin = true;
    else
      tracker.type = *type;
  });
  if (plugin) {
    const std::filesystem::path library = readPluginKeys(r, n, path, openTrackerPlugin, tracker.plugin_params_json);
    if (!library.empty()) tracker.type = std::string(kPluginTrackerPrefix) + library.string();
  } else {
    rejectPluginKeys(r, n, path);
  }
  optionalKey(n, "oracle", path, [&](auto& o, auto opath) {
    if (!r.isMap(o, opath)) return;
    r.checkKeys(o, opath, {"box_noise_px", "range_noise_frac", "latency_frames", "dropout_prob",
                           "dropout_frames", "min_visible_fraction"});
    OracleParams& p = tracker.oracle;
    optionalKey(o, "box_noise_px", opath,
                [&](auto& v, auto k) { setIf(p.box_noise_px, r.number(v, k, kNonNegative)); });
    optionalKey(o, "range_noise_frac", opath,
                [&](auto& v, auto k) { setIf(p.range_noise_frac, r.number(v, k, kNonNegative)); });
    optionalKey(o, "latency_frames", opath, [&](auto& v, auto k) {
      if (auto x = r.integer(v, k, {0, 1000})) p.latency_frames = static_cast<int>(*x);
    });
    optionalKey(o, "dropout_prob", opath,
                [&](auto& v, auto k) { setIf(p.dropout_prob, r.number(v, k, kUnit)); });
    optionalKey(o, "dropout_frames", opath, [&](auto& v, auto k) {
      if (auto x = r.integer(v, k, {0, 1e6})) p.dropout_frames = static_cast<int>(*x);
    });
    optionalKey(o, "min_visible_fraction", opath,
                [&](auto& v, auto k) { setIf(p.min_visible_fraction, r.number(v, k, kUnit)); });
  });
}

// is_plugin: set for type: plugin (whose FollowerParams are then not validated as the Follower's).
void readController(Reader& r, const YAML::Node& n, const std::string& path, FollowerParams& c,
                    ControllerPluginSpec& plugin, std::string& type_out, PathFollowerParams& planner,
                    bool& has_max_speed, bool& is_plugin) {
  if (!r.isMap(n, path)) return;
  // The planner keys: the local planner's (control/local_planner.h, both followers') and the path
  // follower's own (control/path_follower.h); ranges are their validate()'s.
  struct PlannerField {
    std::string_view name;
    double PathFollowerParams::*member;
    bool path_follower_only;
  };
  const PlannerField planner_fields[] = {
      {"clearance", &PathFollowerParams::clearance_m, false},
      {"stop_margin", &PathFollowerParams::stop_margin_m, false},
      {"horizon", &PathFollowerParams::horizon_s, false},
      {"lookahead", &PathFollowerParams::lookahead_m, true},
      {"crumb_spacing", &PathFollowerParams::crumb_spacing_m, true},
      {"yield_distance", &PathFollowerParams::yield_distance_m, true},  // the Follower yields to nobody
  };
  // YAML key -> FollowerParams field; ranges beyond "a number" are FollowerParams::validate()'s.
  const std::pair<std::string_view, double FollowerParams::*> fields[] = {
      {"follow_distance", &FollowerParams::follow_distance_m},
      {"max_speed", &FollowerParams::max_speed_mps},
      {"max_reverse", &FollowerParams::max_reverse_mps},
      {"max_accel", &FollowerParams::max_accel_mps2},
      {"max_omega", &FollowerParams::max_omega_radps},
      {"max_alpha", &FollowerParams::max_alpha_radps2},
      {"safety_distance", &FollowerParams::safety_distance_m},
      {"slow_distance", &FollowerParams::slow_distance_m},
      {"stop_short", &FollowerParams::stop_short_m},
      {"distance_gain", &FollowerParams::distance_gain},
      {"heading_gain", &FollowerParams::heading_gain},
      {"lost_timeout", &FollowerParams::lost_timeout_s},
      {"search_turn_rate", &FollowerParams::search_turn_rate_radps},
      {"last_seen_stop", &FollowerParams::last_seen_stop_m},
  };
  r.checkKeys(n, path, {"type", "library", "params", "follow_distance", "max_speed", "max_reverse", "max_accel",
                        "max_omega", "max_alpha", "safety_distance", "slow_distance", "stop_short", "distance_gain",
                        "heading_gain", "lost_timeout", "search_turn_rate", "last_seen_stop", "clearance",
                        "stop_margin", "horizon", "lookahead", "crumb_spacing", "yield_distance"});
  optionalKey(n, "type", path, [&](auto& v, auto k) {
    if (auto type = r.string(v, k)) {
      if (*type == "plugin")
        is_plugin = true;
      else if (*type == "follower" || *type == "path_follower")
        type_out = *type;
      else
        r.report(v, k, "unknown controller '" + *type + "' (known: follower, path_follower, plugin)");
    }
  });
  for (const auto& field : planner_fields) {
    optionalKey(n, field.name, path, [&](auto& v, auto k) {
      if (field.path_follower_only && (is_plugin || type_out != "path_follower"))
        r.report(v, k, "a setting of the path follower (type: path_follower)");
      else if (is_plugin)
        r.report(v, k, "a setting of the follower's and the path follower's planner, not a plugin's");
      else if (auto x = r.number(v, k))
        planner.*field.member = *x;
    });
  }
  if (is_plugin)
    plugin.library = readPluginKeys(r, n, path, openControllerPlugin, plugin.params_json);
  else
    rejectPluginKeys(r, n, path);
  for (const auto& field : fields) {  // no structured bindings: clang 14 cannot capture them
    const auto& name = field.first;
    const auto member = field.second;
    if (is_plugin && name != "follow_distance" && name != "max_speed") {
      if (const YAML::Node v = n[std::string(name)]; v.IsDefined())
        r.report(v, joinKey(path, name),
                 "a setting of the built-in follower; with type: plugin only follow_distance and max_speed "
                 "are read here, the plugin's own settings go under params:");
      continue;
    }
    optionalKey(n, name, path, [&](auto& v, auto k) {
      if (auto x = r.number(v, k)) {
        c.*member = *x;
        if (name == "max_speed") has_max_speed = true;
      }
    });
  }
}

void readClothes(Reader& r, const YAML::Node& n, const std::string& path, Clothes& clothes) {
  const std::pair<std::string_view, Eigen::Vector3d Clothes::*> parts[] = {
      {"shirt", &Clothes::shirt}, {"pants", &Clothes::pants}, {"skin", &Clothes::skin},
      {"hair", &Clothes::hair},   {"shoes", &Clothes::shoes},
  };
  r.checkKeys(n, path, {"shirt", "pants", "skin", "hair", "shoes"});
  for (const auto& part : parts) {  // no structured bindings: clang 14 cannot capture them
    const std::string_view name = part.first;
    const auto member = part.second;
    optionalKey(n, name, path, [&](auto& v, auto k) {
      if (auto rgb = r.numbers(v, k, 3, "[r, g, b] with each in 0..1", kUnit))
        clothes.*member = {(*rgb)[0], (*rgb)[1], (*rgb)[2]};
    });
  }
}

// One path step: exactly one of the step keys, plus that step's options. clips: a walk's `clips:`.
void readPathStep(Reader& r, const YAML::Node& n, const std::string& path,
                  std::vector<PathStep>& steps, std::string& clips) {
  if (!r.isMap(n, path)) return;
  static const char* const kKinds[] = {"to", "wait", "wait_until", "turn", "squat"};
  std::vector<std::string> present;
  for (const char* kind : kKinds)
    if (n[kind].IsDefined()) present.emplace_back(kind);
  if (present.size() != 1) {
    r.checkKeys(n, path, {"to", "speed", "clips", "wait", "wait_until", "turn", "rate_dps", "squat"});
    r.report(n, path,
             present.empty()
                 ? "a path step needs one of to, wait, wait_until, turn, squat"
                 : "a path step has exactly one of to, wait, wait_until, turn, squat; got " +
                       joinList(present));
    return;
  }
  const std::string& kind = present.front();
  if (kind == "to") {
    r.checkKeys(n, path, {"to", "speed", "clips"});
    WalkTo step;
    bool ok = true;
    optionalKey(n, "to", path, [&](auto& v, auto k) {
      auto xy = r.numbers(v, k, 2, "[x, y]");
      ok = xy.has_value();
      if (xy) step.to = {(*xy)[0], (*xy)[1]};
    });
    optionalKey(n, "speed", path, [&](auto& v, auto k) {
      auto s = r.number(v, k, kPositive);
      ok = ok && s.has_value();
      setIf(step.speed_mps, s);
    });
    // A walk known to run into that geom, in a file written before walks were checked.
    optionalKey(n, "clips", path, [&](auto& v, auto k) {
      auto geom = r.string(v, k);
      ok = ok && geom.has_value();
      if (geom && geom->empty()) {
        r.report(v, k, "must name a static geom");
        ok = false;
      } else if (geom) {
        clips = *geom;
      }
    });
    if (ok) steps.emplace_back(step);
  } else if (kind == "wait") {
    r.checkKeys(n, path, {"wait"});
    if (auto s = r.number(n["wait"], joinKey(path, "wait"), kNonNegative))
      steps.emplace_back(Wait{*s});
  } else if (kind == "wait_until") {
    r.checkKeys(n, path, {"wait_until"});
    if (auto s = r.number(n["wait_until"], joinKey(path, "wait_until"), kNonNegative))
      steps.emplace_back(WaitUntil{*s});
  } else if (kind == "turn") {
    r.checkKeys(n, path, {"turn", "rate_dps"});
    Turn step;
    auto angle = r.number(n["turn"], joinKey(path, "turn"));
    bool ok = angle.has_value();
    if (angle) step.angle_rad = *angle * kDegToRad;
    optionalKey(n, "rate_dps", path, [&](auto& v, auto k) {
      auto rate = r.number(v, k, kPositive);
      ok = ok && rate.has_value();
      if (rate) step.rate_radps = *rate * kDegToRad;
    });
    if (ok) steps.emplace_back(step);
  } else {
    r.checkKeys(n, path, {"squat"});
    if (auto s = r.number(n["squat"], joinKey(path, "squat"), kPositive))
      steps.emplace_back(Squat{*s});
  }
}

// Where a person's start and path steps are in the file, for the clearance check.
struct PersonSource {
  bool start_read = false;
  YAML::Node start;
  // path[k]'s node for the steps before the first that could not be read (so person.path[k]
  // came from path[k]); after it, where the person stands is unknown.
  std::vector<YAML::Node> steps;
  std::vector<std::string> clips;  // per step: the geom its `clips:` names, or ""
};

// A `clothes: same_as <id>` waiting for every person to be read.
struct SameAs {
  std::size_t person;
  std::string other_id;
  YAML::Mark mark;
  std::string key;
};

void readPerson(Reader& r, const YAML::Node& n, const std::string& path, PersonConfig& person,
                std::size_t index, std::vector<SameAs>& same_as, PersonSource& source) {
  r.checkKeys(n, path, {"id", "target", "height", "clothes", "start", "heading_deg", "path", "reactive"});
  requiredKey(r, n, "id", path, [&](auto& v, auto k) {
    if (auto id = r.string(v, k)) {
      if (id->empty())
        r.report(v, k, "must not be empty");
      else
        person.id = *id;
    }
  });
  optionalKey(n, "target", path, [&](auto& v, auto k) {
    if (auto b = r.boolean(v, k)) person.target = *b;
  });
  optionalKey(n, "reactive", path, [&](auto& v, auto k) {
    if (auto b = r.boolean(v, k)) person.reactive = *b;
  });
  optionalKey(n, "height", path,
              [&](auto& v, auto k) { setIf(person.height_m, r.number(v, k, {0.5, 2.5})); });
  optionalKey(n, "clothes", path, [&](auto& v, auto k) {
    if (v.IsMap()) {
      readClothes(r, v, k, person.clothes);
      return;
    }
    if (v.IsScalar() && v.Scalar().starts_with("same_as")) {
      std::istringstream words(v.Scalar());
      std::string keyword, other, extra;
      words >> keyword >> other >> extra;
      if (keyword == "same_as" && !other.empty() && extra.empty()) {
        same_as.push_back({index, other, v.Mark(), k});
        return;
      }
    }
    r.report(v, k, "expected a map of colours or 'same_as <id>', got " + describe(v));
  });
  requiredKey(r, n, "start", path, [&](auto& v, auto k) {
    if (auto xy = r.numbers(v, k, 2, "[x, y]")) {
      person.start = {(*xy)[0], (*xy)[1]};
      source.start_read = true;
      source.start = v;
    }
  });
  optionalKey(n, "heading_deg", path, [&](auto& v, auto k) {
    if (auto h = r.number(v, k)) {
      person.start_heading_rad = *h * kDegToRad;
      person.has_start_heading = true;
    }
  });
  optionalKey(n, "path", path, [&](auto& v, auto k) {
    if (!r.isSequence(v, k) || !listWithin(r, v, k, kMaxPathSteps, "steps", "per person")) return;
    bool all_read = true;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::size_t before = person.path.size();
      std::string clips;
      readPathStep(r, v[i], indexKey(k, i), person.path, clips);
      all_read = all_read && person.path.size() > before;
      if (all_read) {
        source.steps.push_back(v[i]);
        source.clips.push_back(clips);
      }
    }
  });
}

void readPeople(Reader& r, const YAML::Node& n, const std::string& path,
                std::vector<PersonConfig>& people, std::vector<PersonSource>& sources) {
  if (!r.isSequence(n, path)) return;
  if (n.size() == 0) {
    r.report(n, path, "needs at least one person (the target)");
    return;
  }
  if (!listWithin(r, n, path, kMaxPeople, "people", "MuJoCo's stack overflows near 130")) return;
  std::vector<SameAs> same_as;
  std::map<std::string, std::size_t> by_id;
  std::vector<std::string> targets;
  people.resize(n.size());
  sources.resize(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = indexKey(path, i);
    if (!r.isMap(n[i], key)) continue;
    readPerson(r, n[i], key, people[i], i, same_as, sources[i]);
    const std::string& id = people[i].id;
    if (people[i].target) targets.push_back(id.empty() ? key : "'" + id + "'");
    if (id.empty()) continue;
    if (!by_id.emplace(id, i).second)
      r.report(n[i]["id"], joinKey(key, "id"), "person id '" + id + "' is used twice");
  }
  if (targets.empty())
    r.report(n, path, "no person has 'target: true'; exactly one must");
  else if (targets.size() > 1)
    r.report(n, path, "people " + joinList(targets) + " all have 'target: true'; exactly one may");

  // Resolve same_as in dependency order so chains (c same_as b same_as a) work.
  std::vector<bool> pending(people.size(), false);
  for (const auto& s : same_as) pending[s.person] = true;
  std::vector<const SameAs*> todo;
  for (const auto& s : same_as) {
    const auto it = by_id.find(s.other_id);
    if (it == by_id.end()) {
      std::vector<std::string> known;
      for (const auto& [id, idx] : by_id) known.push_back(id);
      r.report(s.mark, s.key, "same_as names unknown person '" + s.other_id +
                                  "' (known: " + joinList(known) + ")");
      pending[s.person] = false;
    } else if (it->second == s.person) {
      r.report(s.mark, s.key, "a person cannot wear the same clothes as itself");
      pending[s.person] = false;
    } else {
      todo.push_back(&s);
    }
  }
  for (bool progress = true; progress && !todo.empty();) {
    progress = false;
    for (auto it = todo.begin(); it != todo.end();) {
      const std::size_t from = by_id.at((*it)->other_id);
      if (pending[from]) {
        ++it;
        continue;
      }
      people[(*it)->person].clothes = people[from].clothes;
      pending[(*it)->person] = false;
      it = todo.erase(it);
      progress = true;
    }
  }
  for (const SameAs* s : todo)
    r.report(s->mark, s->key, "same_as chain loops back on itself ('" + s->other_id + "')");
}

void readEvents(Reader& r, const YAML::Node& n, const std::string& path, double duration_s,
                std::vector<LightEvent>& events) {
  if (!r.isSequence(n, path) || !listWithin(r, n, path, kMaxLightEvents, "events", "per file")) return;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = indexKey(path, i);
    const YAML::Node e = n[i];
    if (!r.isMap(e, key)) continue;
    r.checkKeys(e, key, {"at", "lights"});
    LightEvent event;
    bool ok = true;
    requiredKey(r, e, "at", key, [&](auto& v, auto k) {
      auto at = r.number(v, k, kNonNegative);
      ok = ok && at.has_value();
      if (!at) return;
      if (duration_s > 0 && *at > duration_s) {
        r.report(v, k, "the event at " + v.Scalar() + " s comes after the end of the run");
        ok = false;
      }
      event.at_s = *at;
    });
    requiredKey(r, e, "lights", key, [&](auto& v, auto k) {
      if (!r.isMap(v, k)) {
        ok = false;
        return;
      }
      r.checkKeys(v, k, {"intensity"});
      requiredKey(r, v, "intensity", k, [&](auto& iv, auto ik) {
        auto x = r.number(iv, ik, kNonNegative);
        ok = ok && x.has_value();
        setIf(event.intensity, x);
      });
    });
    if (ok) events.push_back(event);
  }
}

void readExpectations(Reader& r, const YAML::Node& n, const std::string& path, Expectations& ex) {
  if (!r.isMap(n, path)) return;
  r.checkKeys(n, path, {"following", "tracking", "safety"});
  using Bound = std::pair<std::string_view, std::optional<double>*>;
  auto group = [&](std::string_view name, std::initializer_list<std::string_view> keys,
                   const std::vector<Bound>& bounds) {
    optionalKey(n, name, path, [&](auto& g, auto gpath) {
      if (!r.isMap(g, gpath)) return;
      r.checkKeys(g, gpath, keys);
      for (const auto& bound : bounds) {  // no structured bindings: clang 14 cannot capture them
        const auto& key = bound.first;
        const auto slot = bound.second;
        // Fractions are bounded by 1; everything else is a count, a time or a distance.
        const bool fraction = key.starts_with("precision") || key.starts_with("success") ||
                              key.starts_with("auc") || key.starts_with("within");
        optionalKey(g, key, gpath, [&](auto& v, auto k) {
          if (auto x = r.number(v, k, fraction ? kUnit : kNonNegative)) *slot = *x;
        });
      }
    });
  };
  auto& f = ex.following;
  group("following",
        {"distance_rms_error_max", "mean_distance_error_max", "min_distance_min",
         "within_band_min", "path_length_ratio_max"},
        {{"distance_rms_error_max", &f.distance_rms_error_max},
         {"mean_distance_error_max", &f.mean_distance_error_max},
         {"min_distance_min", &f.min_distance_min},
         {"within_band_min", &f.within_band_min},
         {"path_length_ratio_max", &f.path_length_ratio_max}});
  auto& t = ex.tracking;
  group("tracking",
        {"precision_20px_min", "precision_50px_min", "success_50_min", "auc_min",
         "id_switches_max", "longest_loss_max_s", "loss_events_max", "reacquire_max_s"},
        {{"precision_20px_min", &t.precision_20px_min},
         {"precision_50px_min", &t.precision_50px_min},
         {"success_50_min", &t.success_50_min},
         {"auc_min", &t.auc_min},
         {"id_switches_max", &t.id_switches_max},
         {"longest_loss_max_s", &t.longest_loss_max_s},
         {"loss_events_max", &t.loss_events_max},
         {"reacquire_max_s", &t.reacquire_max_s}});
  auto& s = ex.safety;
  group("safety",
        {"collisions_max", "min_person_distance_min", "robot_caused_collisions_max",
         "person_caused_collisions_max", "intimate_space_s_max", "personal_space_s_max",
         "min_bystander_distance_min"},
        {{"collisions_max", &s.collisions_max},
         {"min_person_distance_min", &s.min_person_distance_min},
         {"robot_caused_collisions_max", &s.robot_caused_collisions_max},
         {"person_caused_collisions_max", &s.person_caused_collisions_max},
         {"intimate_space_s_max", &s.intimate_space_s_max},
         {"personal_space_s_max", &s.personal_space_s_max},
         {"min_bystander_distance_min", &s.min_bystander_distance_min}});
}

// A sweep value list: non-empty; read(item, key) returns false for an item it reported.
template <class F>
bool readSweepList(Reader& r, const YAML::Node& n, const std::string& path, F&& read) {
  if (!n.IsSequence()) {
    r.report(n, path, "expected a list of values to sweep over, got " + describe(n));
    return false;
  }
  if (n.size() == 0) {
    r.report(n, path, "needs at least one value");
    return false;
  }
  // Before the values are compared with each other (quadratic in the list's length).
  if (!listWithin(r, n, path, kMaxSweepRuns, "values", "a file expands into at most that many runs")) return false;
  bool ok = true;
  for (std::size_t i = 0; i < n.size(); ++i) ok = read(n[i], indexKey(path, i)) && ok;
  return ok;
}

// Reports the second of two equal values: they would give two runs of the same name.
template <class T>
bool distinct(Reader& r, const YAML::Node& list, const std::string& path, const std::vector<T>& values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (values[i] == values[j]) {
        r.report(list[i], indexKey(path, i), "the same value as " + indexKey(path, j) + "; each run needs its own");
        return false;
      }
  return true;
}

void readSweepClothes(Reader& r, const YAML::Node& n, const std::string& path,
                      const std::vector<PersonConfig>& people, std::vector<SweepAxis>& axes) {
  if (!r.isMap(n, path)) return;
  r.checkKeys(n, path, {"person", "shirt", "pants"});
  std::string person;
  requiredKey(r, n, "person", path, [&](auto& v, auto k) {
    auto id = r.string(v, k);
    if (!id) return;
    std::vector<std::string> known;
    for (const auto& p : people) known.push_back(p.id);
    if (std::find(known.begin(), known.end(), *id) == known.end())
      r.report(v, k, "no person '" + *id + "' in people (known: " + joinList(known) + ")");
    else
      person = *id;
  });
  if (!n["shirt"].IsDefined() && !n["pants"].IsDefined()) {
    r.report(n, path, "needs shirt or pants (a list of [r, g, b] colours)");
    return;
  }
  for (const char* part : {"shirt", "pants"}) {
    optionalKey(n, part, path, [&](auto& v, auto k) {
      SweepAxis axis{part, person, {}, {}};
      const bool ok = readSweepList(r, v, k, [&](const YAML::Node& item, const std::string& ik) {
        auto rgb = r.numbers(item, ik, 3, "[r, g, b] with each in 0..1", kUnit);
        if (rgb) axis.colours.emplace_back((*rgb)[0], (*rgb)[1], (*rgb)[2]);
        return rgb.has_value();
      });
      if (!ok || !distinct(r, v, k, axis.colours) || person.empty()) return;
      for (const auto& a : axes)
        if (a.param == axis.param && a.person == person) {
          r.report(v, k, "sweeps the " + axis.param + " of '" + person + "' a second time");
          return;
        }
      axes.push_back(std::move(axis));
    });
  }
}

void readSweep(Reader& r, const YAML::Node& n, const std::string& path,
               const std::vector<PersonConfig>& people, std::vector<SweepAxis>& axes) {
  if (!r.isMap(n, path)) return;
  if (n.size() == 0) {
    r.report(n, path, "names no parameter to sweep over");
    return;
  }
  r.checkKeys(n, path, {"seed", "speed_scale", "lights", "camera_rate_hz", "latency_ms", "clothes"});
  // The axes in file order: the first key varies slowest in the expansion.
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) continue;
    const std::string name = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    const std::string k = joinKey(path, name);
    if (name == "clothes") {
      if (v.IsSequence()) {
        for (std::size_t i = 0; i < v.size(); ++i) readSweepClothes(r, v[i], indexKey(k, i), people, axes);
      } else {
        readSweepClothes(r, v, k, people, axes);
      }
      continue;
    }
    const Range* range = name == "speed_scale" || name == "camera_rate_hz" ? &kPositive
                         : name == "lights" || name == "latency_ms"     ? &kNonNegative
                         : name == "seed"                               ? &kAny
                                                                        : nullptr;
    if (range == nullptr) continue;  // unknown: checkKeys reported it
    SweepAxis axis{name, "", {}, {}};
    const bool ok = readSweepList(r, v, k, [&](const YAML::Node& item, const std::string& ik) {
      if (name == "seed") {
        auto s = r.unsignedInteger(item, ik);
        // Axis values are doubles: keep seeds where every integer is exact.
        if (s && *s > (std::uint64_t{1} << 53)) {
          r.report(item, ik, "a swept seed must be at most 2^53, got " + item.Scalar());
          return false;
        }
        if (s) axis.values.push_back(static_cast<double>(*s));
        return s.has_value();
      }
      auto x = name == "camera_rate_hz" ? readRate(r, item, ik)
                : name == "latency_ms"   ? readLatency(r, item, ik)
                                         : r.number(item, ik, *range);
      if (x) axis.values.push_back(*x);
      return x.has_value();
    });
    if (ok && distinct(r, v, k, axis.values)) axes.push_back(std::move(axis));
  }
  // Each list holds at most kMaxSweepRuns values, so a product past the bound stops before it
  // can overflow.
  std::size_t runs = 1;
  for (const auto& a : axes) runs = runs > kMaxSweepRuns ? runs : runs * a.size();
  if (runs > kMaxSweepRuns)
    r.report(n, path, "expands into " + std::to_string(runs) + " runs; at most " +
                          std::to_string(kMaxSweepRuns) + " are allowed from one file");
}

void readGenerated(Reader& r, const YAML::Node& n, const std::string& path, GeneratedFrom& g) {
  if (!r.isMap(n, path)) return;
  r.checkKeys(n, path, {"template", "seed", "split", "params"});
  requiredKey(r, n, "template", path, [&](auto& v, auto k) {
    if (auto s = r.string(v, k)) {
      if (s->empty())
        r.report(v, k, "must not be empty");
      else
        g.template_name = *s;
    }
  });
  requiredKey(r, n, "seed", path, [&](auto& v, auto k) {
    if (auto s = r.unsignedInteger(v, k)) g.seed = *s;
  });
  requiredKey(r, n, "split", path, [&](auto& v, auto k) {
    if (auto s = r.string(v, k)) {
      if (*s == "train" || *s == "test" || *s == "other")
        g.split = *s;
      else
        r.report(v, k, "must be train, test or other, got '" + *s + "'");
    }
  });
  optionalKey(n, "params", path, [&](auto& v, auto k) {
    if (!r.isMap(v, k)) return;
    for (const auto& kv : v) {
      if (!kv.first.IsScalar()) continue;
      const std::string name = kv.first.Scalar();
      if (auto x = r.number(kv.second, joinKey(k, name))) g.params[name] = *x;
    }
  });
}

// What a run of the file holds at once over all its variants: camera ticks (at the fastest swept
// rate), labels of every person at every tick, and the stereo pairs latency holds back (at the
// fastest rate and the longest latency: the sweep's product holds that pair).
void checkRunSize(Reader& r, const YAML::Node& root, const ScenarioSpec& spec) {
  if (spec.duration_s <= 0) return;  // not read
  const CameraConfig& camera = spec.scene.camera;
  struct Value {
    double value;
    std::string key;
    YAML::Mark mark;
  };
  const auto fileValue = [&](double v, const char* name) {
    // IsDefined first: a missing key's node throws on anything else.
    const YAML::Node c = root["camera"];
    const bool given = c.IsDefined() && c.IsMap() && c[name].IsDefined();
    return Value{v, std::string("camera.") + name, given ? c[name].Mark() : root.Mark()};
  };
  Value rate = fileValue(camera.rate_hz, "rate_hz"), latency = fileValue(camera.latency_ms, "latency_ms");
  for (const SweepAxis& axis : spec.sweep) {
    if (axis.param != "camera_rate_hz" && axis.param != "latency_ms") continue;
    const YAML::Node list = root["sweep"][axis.param];
    Value& worst = axis.param == "camera_rate_hz" ? rate : latency;
    worst.value = -1;
    for (std::size_t i = 0; i < axis.values.size(); ++i)
      if (axis.values[i] > worst.value)
        worst = {axis.values[i], indexKey(joinKey("sweep", axis.param), i), list[i].Mark()};
  }
  const std::int64_t ticks = cameraTickCount(spec.duration_s, rate.value);
  const std::size_t people = spec.scene.people.size() + static_cast<std::size_t>(spec.scene.crowd.count);
  if (ticks > kMaxCameraTicks) {
    r.report(root["duration"], "duration",
             fmt::format("{} s at {} {} Hz is {} camera ticks; a run records at most {} (an hour at 60 Hz): "
                         "shorten it or lower the rate",
                         root["duration"].Scalar(), rate.key, rate.value, ticks, kMaxCameraTicks));
  } else if (static_cast<std::int64_t>(people) * ticks > kMaxPersonTicks) {
    r.report(root["people"], "people",
             fmt::format("{} people over {} camera ticks are {} person-ticks; a run records at most {} (every "
                         "person's labels at every tick)",
                         people, ticks, static_cast<std::int64_t>(people) * ticks, kMaxPersonTicks));
  }
  // The Runner's delay: ceil(latency x rate) ticks.
  const double held = std::ceil(latency.value * 1e-3 * rate.value - 1e-9);
  const double bytes = held * stereoPairBytes(camera);
  if (bytes > kMaxHeldImageBytes)
    r.report(latency.mark, latency.key,
             fmt::format("{} ms at {} Hz holds {} stereo pairs of {}x{} back from the tracker ({:.1f} GiB); "
                         "at most {:.0f} GiB",
                         latency.value, rate.value, held, camera.width, camera.height, bytes / (1 << 30),
                         kMaxHeldImageBytes / (1 << 30)));
}

std::string xy(const Eigen::Vector2d& p) { return fmt::format("({:.2f}, {:.2f})", p.x(), p.y()); }

// crowd: {count, region: [x0, y0, x1, y1], speed: [min, max], seed}. Read after people:, so the
// count is bounded by what is left of kMaxPeople and the walkers' ids are free.
void readCrowd(Reader& r, const YAML::Node& n, const std::string& path, const std::vector<PersonConfig>& people,
               CrowdConfig& crowd) {
  if (!r.isMap(n, path)) return;
  r.checkKeys(n, path, {"count", "region", "speed", "seed"});
  CrowdConfig c;
  bool ok = true;
  const std::size_t room = people.size() < kMaxPeople ? kMaxPeople - people.size() : 0;
  requiredKey(r, n, "count", path, [&](auto& v, auto k) {
    auto x = r.integer(v, k, {1, HUGE_VAL});
    ok = ok && x.has_value();
    if (!x) return;
    if (static_cast<std::size_t>(*x) > room) {
      r.report(v, k, fmt::format("must be at most {} ({} people listed; a scene holds at most {} with the "
                                 "crowd: MuJoCo's stack overflows near 130), got {}",
                                 room, people.size(), kMaxPeople, v.Scalar()));
      ok = false;
      return;
    }
    c.count = static_cast<int>(*x);
  });
  requiredKey(r, n, "region", path, [&](auto& v, auto k) {
    auto xs = r.numbers(v, k, 4, "[x0, y0, x1, y1]");
    ok = ok && xs.has_value();
    if (!xs) return;
    if (!((*xs)[0] < (*xs)[2] && (*xs)[1] < (*xs)[3])) {
      r.report(v, k, "needs x0 < x1 and y0 < y1");
      ok = false;
      return;
    }
    c.region = {(*xs)[0], (*xs)[1], (*xs)[2], (*xs)[3]};
  });
  optionalKey(n, "speed", path, [&](auto& v, auto k) {
    auto xs = r.numbers(v, k, 2, "[min, max] in m/s", {0, kMaxCrowdSpeedMps, true, false});
    ok = ok && xs.has_value();
    if (!xs) return;
    if ((*xs)[0] > (*xs)[1]) {
      r.report(v, k, "needs min <= max");
      ok = false;
      return;
    }
    c.speed_min_mps = (*xs)[0];
    c.speed_max_mps = (*xs)[1];
  });
  optionalKey(n, "seed", path, [&](auto& v, auto k) {
    auto x = r.unsignedInteger(v, k);
    ok = ok && x.has_value();
    if (x) c.seed = *x;
  });
  if (!ok) return;
  for (std::size_t i = 0; i < people.size(); ++i)
    for (int k = 0; k < c.count; ++k)
      if (people[i].id == fmt::format("crowd{}", k))
        r.report(n["count"], joinKey(path, "count"),
                 fmt::format("the crowd's walkers are named crowd0 .. crowd{}, and people[{}] is already '{}'",
                             c.count - 1, i, people[i].id));
  crowd = c;
}

// The crowd's region against the world (inside the bounding box of its static geometry, which for
// every repository world is its outer walls) and its walkers' starts (spawnCrowd with the file's
// seed: the same draws a run makes).
void checkCrowd(Reader& r, const YAML::Node& root, const SceneConfig& scene) {
  const StaticGeometry* geometry = nullptr;
  try {
    geometry = &worldStaticGeometry(scene.world);
  } catch (const std::exception&) {
    return;  // checkClearance reports the world
  }
  const YAML::Node crowd = root["crowd"];
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(HUGE_VAL), hi = Eigen::Vector2d::Constant(-HUGE_VAL);
  for (const StaticFootprint& fp : geometry->footprints())
    for (const Eigen::Vector2d& p : fp.hull) {
      lo = lo.cwiseMin(p - Eigen::Vector2d::Constant(fp.radius_m));
      hi = hi.cwiseMax(p + Eigen::Vector2d::Constant(fp.radius_m));
    }
  const Eigen::Vector4d& g = scene.crowd.region;
  if (lo.x() <= hi.x() && (g[0] < lo.x() || g[1] < lo.y() || g[2] > hi.x() || g[3] > hi.y())) {
    r.report(crowd["region"], "crowd.region",
             fmt::format("[{}, {}, {}, {}] reaches outside world '{}' (its geometry spans x {:.2f} .. {:.2f}, "
                         "y {:.2f} .. {:.2f})",
                         g[0], g[1], g[2], g[3], scene.world, lo.x(), hi.x(), lo.y(), hi.y()));
    return;
  }
  try {
    spawnCrowd(scene, *geometry, scene.crowd.seed.value_or(scene.seed));
  } catch (const std::invalid_argument& e) {
    r.report(crowd["region"], "crowd.region", e.what());
  }
}

// The robot's start, every person's start and every walk against the world's static geometry
// (scenarios/spec/scene_clearance.h, the generator's check), each violation reported at the key
// that places it. Starts and steps that could not be read are left out.
void checkClearance(Reader& r, const YAML::Node& root, const SceneConfig& scene, bool robot_start_ok,
                    const std::vector<PersonSource>& sources) {
  const StaticGeometry* geometry = nullptr;
  try {
    geometry = &worldStaticGeometry(scene.world);
  } catch (const std::exception& e) {
    r.report(root["world"], "world", e.what());
    return;
  }
  SceneConfig checked;
  checked.robot = scene.robot;
  std::vector<std::size_t> index_in_file;  // of checked.people[i]
  for (std::size_t i = 0; i < sources.size() && i < scene.people.size(); ++i) {
    if (!sources[i].start_read) continue;
    PersonConfig p = scene.people[i];
    p.path.resize(sources[i].steps.size());
    checked.people.push_back(std::move(p));
    index_in_file.push_back(i);
  }
  using Kind = SceneClearanceViolation::Kind;
  std::set<std::pair<std::size_t, std::size_t>> clipped;  // (person in file, step) that ran into something
  for (const SceneClearanceViolation& v : sceneClearanceViolations(*geometry, checked)) {
    const Clearance& c = v.clearance;
    const std::string overlap = fmt::format("{:.2f} m", -c.clearance_m);
    if (v.kind == Kind::kRobotStart) {
      if (!robot_start_ok) continue;
      const YAML::Node robot = root["robot"];
      const bool given = robot.IsDefined() && robot.IsMap() && robot["start"].IsDefined();
      r.report(given ? robot["start"].Mark() : root.Mark(), "robot.start",
               fmt::format("the robot's start {}{} runs into static geom '{}': the robot's footprint "
                           "(radius {:.2f} m) overlaps it by {}",
                           xy(v.from), given ? "" : " (the default)", c.geom_name, v.radius_m, overlap));
      continue;
    }
    const std::size_t i = index_in_file[v.person];
    const PersonSource& source = sources[i];
    const std::string key = indexKey("people", i);
    const std::string person = scene.people[i].id.empty() ? key : "person '" + scene.people[i].id + "'";
    if (v.kind == Kind::kPersonStart) {
      r.report(source.start, joinKey(key, "start"),
               fmt::format("{} starts at {} in static geom '{}': its body (radius {:.2f} m) overlaps it by {}",
                           person, xy(v.from), c.geom_name, v.radius_m, overlap));
    } else {
      const YAML::Node step = source.steps[v.step];
      const std::string& waived = source.clips[v.step];
      clipped.emplace(i, v.step);
      if (!waived.empty() && waived == c.geom_name) continue;
      if (!waived.empty()) {
        r.report(step["clips"], joinKey(indexKey(joinKey(key, "path"), v.step), "clips"),
                 fmt::format("{} step {} runs into static geom '{}' at {} first, not '{}'", person, v.step,
                             c.geom_name, xy(c.point), waived));
        continue;
      }
      r.report(step["to"], joinKey(indexKey(joinKey(key, "path"), v.step), "to"),
               fmt::format("{} step {} (the walk from {} to {}) runs into static geom '{}' at {}: its body "
                           "(radius {:.2f} m) overlaps it by up to {}",
                           person, v.step, xy(v.from), xy(v.to), c.geom_name, xy(c.point), v.radius_m, overlap));
    }
  }
  // A waiver that no longer waives anything goes, so none lingers after a path is mended.
  for (std::size_t i = 0; i < sources.size(); ++i) {
    if (!sources[i].start_read) continue;
    for (std::size_t k = 0; k < sources[i].clips.size(); ++k)
      if (!sources[i].clips[k].empty() && !clipped.count({i, k}))
        r.report(sources[i].steps[k]["clips"], joinKey(indexKey(joinKey(indexKey("people", i), "path"), k), "clips"),
                 "the walk keeps clear of static geometry; remove clips: '" + sources[i].clips[k] + "'");
  }
}

ScenarioSpec readScenario(Reader& r, const YAML::Node& root) {
  ScenarioSpec spec;
  spec.file = r.file();
  if (!root.IsDefined() || root.IsNull()) {
    r.report(YAML::Mark::null_mark(), "", "the scenario file is empty");
    return spec;
  }
  if (!r.isMap(root, "")) return spec;
  r.checkKeys(root, "", {"name", "description", "seed", "duration", "settle", "world", "camera",
                         "robot", "tracker", "controller", "people", "crowd", "events", "expect",
                         "generated", "sweep"});

  requiredKey(r, root, "name", "", [&](auto& v, auto k) {
    if (auto s = r.string(v, k)) {
      if (s->empty())
        r.report(v, k, "must not be empty");
      else
        spec.name = *s;
    }
  });
  optionalKey(root, "description", "", [&](auto& v, auto k) {
    if (auto s = r.string(v, k)) spec.description = *s;
  });
  optionalKey(root, "seed", "", [&](auto& v, auto k) {
    if (auto s = r.unsignedInteger(v, k)) spec.scene.seed = *s;
  });
  requiredKey(r, root, "duration", "", [&](auto& v, auto k) {
    auto d = r.number(v, k, kPositive);
    if (d && r.atMost(v, k, *d, kMaxDurationS, "s", "an hour of simulated time")) spec.duration_s = *d;
  });
  optionalKey(root, "settle", "", [&](auto& v, auto k) {
    auto s = r.number(v, k, kNonNegative);
    if (!s) return;
    if (spec.duration_s > 0 && *s >= spec.duration_s)
      r.report(v, k, "must be less than the duration (" + root["duration"].Scalar() + " s)");
    spec.settle_s = *s;
  });
  requiredKey(r, root, "world", "", [&](auto& v, auto k) {
    if (auto s = r.string(v, k)) {
      if (s->empty())
        r.report(v, k, "must not be empty");
      else
        spec.scene.world = *s;
    }
  });
  optionalKey(root, "camera", "",
              [&](auto& v, auto k) { readCamera(r, v, k, spec.scene.camera); });
  bool robot_max_speed = false, controller_max_speed = false, robot_start_ok = true, controller_plugin = false;
  optionalKey(root, "robot", "", [&](auto& v, auto k) {
    readRobot(r, v, k, spec.scene.robot, robot_max_speed, robot_start_ok);
  });
  optionalKey(root, "tracker", "", [&](auto& v, auto k) { readTracker(r, v, k, spec.tracker); });
  optionalKey(root, "controller", "", [&](auto& v, auto k) {
    readController(r, v, k, spec.controller, spec.controller_plugin, spec.controller_type, spec.path_follower,
                   controller_max_speed, controller_plugin);
  });
  if (robot_max_speed && !controller_max_speed)
    spec.controller.max_speed_mps = spec.scene.robot.max_speed_mps;
  {
    const YAML::Node c = root["controller"];
    const bool has = c.IsDefined();
    std::vector<std::string> problems;
    if (spec.controller_type == "path_follower") {
      PathFollowerParams p = spec.path_follower;
      p.follower = spec.controller;
      problems = p.validate();
    } else if (!controller_plugin) {
      problems = spec.controller.validate();
      spec.path_follower.LocalPlannerParams::validate(problems);
    } else {
      // What a plugin is told; the rest of FollowerParams is the Follower's alone.
      if (!(spec.controller.follow_distance_m > 0))
        problems.push_back(fmt::format("follow_distance must be positive (got {})", spec.controller.follow_distance_m));
      if (!(spec.controller.max_speed_mps > 0))
        problems.push_back(fmt::format("max_speed must be positive (got {})", spec.controller.max_speed_mps));
    }
    for (const auto& problem : problems) r.report(has ? c.Mark() : root.Mark(), "controller", problem);
  }
  std::vector<PersonSource> sources;
  requiredKey(r, root, "people", "",
              [&](auto& v, auto k) { readPeople(r, v, k, spec.scene.people, sources); });
  optionalKey(root, "crowd", "",
              [&](auto& v, auto k) { readCrowd(r, v, k, spec.scene.people, spec.scene.crowd); });
  optionalKey(root, "events", "", [&](auto& v, auto k) {
    readEvents(r, v, k, spec.duration_s, spec.scene.light_events);
  });
  optionalKey(root, "expect", "", [&](auto& v, auto k) { readExpectations(r, v, k, spec.expect); });
  optionalKey(root, "generated", "", [&](auto& v, auto k) { readGenerated(r, v, k, spec.generated); });
  optionalKey(root, "sweep", "", [&](auto& v, auto k) { readSweep(r, v, k, spec.scene.people, spec.sweep); });
  checkRunSize(r, root, spec);
  // Sweeps move nobody (speed_scale changes speeds, not waypoints): the file as written is checked.
  if (!spec.scene.world.empty()) checkClearance(r, root, spec.scene, robot_start_ok, sources);
  if (!spec.scene.world.empty() && spec.scene.crowd.count > 0 && r.ok()) checkCrowd(r, root, spec.scene);
  return spec;
}

}  // namespace

static_assert(kMaxCameraRateHz == World::kPhysicsRateHz);

std::int64_t cameraTickCount(double duration_s, double rate_hz) {
  return static_cast<std::int64_t>(std::floor(duration_s * rate_hz + 1e-9)) + 1;
}

double stereoPairBytes(const CameraConfig& camera) {
  return 2.0 * 3.0 * camera.width * camera.height;
}

std::int64_t datasetFrameCount(const ScenarioSpec& spec, int every) {
  return (cameraTickCount(spec.duration_s, spec.scene.camera.rate_hz) - 1) / every + 1;
}

ScenarioError::ScenarioError(std::vector<std::string> problems)
    : std::runtime_error([&] {
        std::string text;
        for (const auto& p : problems) text += (text.empty() ? "" : "\n") + p;
        return text;
      }()),
      problems_(std::move(problems)) {}

ScenarioSpec parseScenarioAsWritten(const std::string& yaml_text,
                                    const std::string& file_name_for_messages) {
  Reader r(file_name_for_messages);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    r.report(e.mark, "", "malformed YAML: " + e.msg);
    throw ScenarioError(r.problems());
  }
  ScenarioSpec spec;
  try {
    spec = readScenario(r, root);
  } catch (const YAML::Exception& e) {
    // A shape the checks above did not foresee; still say where.
    r.report(e.mark, "", "cannot read: " + e.msg);
  }
  if (!r.ok()) throw ScenarioError(r.problems());
  return spec;
}

ScenarioSpec parseScenario(const std::string& yaml_text,
                           const std::string& file_name_for_messages) {
  return firstVariant(parseScenarioAsWritten(yaml_text, file_name_for_messages));
}

ScenarioSpec loadScenario(const std::filesystem::path& file) {
  return firstVariant(loadScenarioAsWritten(file));
}

ScenarioSpec loadScenarioAsWritten(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw ScenarioError({file.string() + ": cannot open scenario file (" +
                         (std::filesystem::exists(file) ? "not readable" : "no such file") + ")"});
  // Before it is read into memory (a video or a log given by mistake).
  std::error_code size_error;
  const std::uintmax_t bytes = std::filesystem::file_size(file, size_error);
  if (!size_error && bytes > kMaxScenarioFileBytes)
    throw ScenarioError({fmt::format("{}: {} bytes; a scenario file is at most {} MiB", file.string(), bytes,
                                     kMaxScenarioFileBytes >> 20)});
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError({file.string() + ": cannot read scenario file"});
  ScenarioSpec spec = parseScenarioAsWritten(text.str(), file.string());
  spec.file = file;
  return spec;
}

std::string scenariosDir() {
  if (const char* env = std::getenv("FOLLOWSIM_SCENARIOS_DIR"); env != nullptr && *env != '\0')
    return env;
  return FOLLOWSIM_DEFAULT_SCENARIOS_DIR;
}

}  // namespace followsim
