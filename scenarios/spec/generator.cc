#include "scenarios/spec/generator.h"

#include "scenarios/spec/draws.h"
#include "scenarios/spec/scene_clearance.h"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "sim/person_script.h"
#include "sim/scene_config.h"
#include "sim/static_geometry.h"
#include "tracking/camera_model.h"

namespace followsim {

namespace {

using Vec2 = Eigen::Vector2d;
using G = GeneratorRanges;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180 / kPi;
// Tries per route leg, per placement of an event, per bystander.
constexpr int kLegAttempts = 40;
constexpr int kPlacementAttempts = 30;
// A side walk too long for the space beside the route is shortened by this factor, down to
// kSideShortestM.
constexpr double kShortenFactor = 0.85;
constexpr double kSideShortestM = 0.6;
// Clearance beyond the body radius for people other than the target (they need not be followed).
constexpr double kOtherMarginM = 0.05;
// The timeline is sampled this often to place events and measure occlusions.
constexpr double kTimelineStepS = 0.05;
// PersonScript ramps speed up and down over 0.3 s each: a walk of length L at speed v takes L / v
// plus half of each ramp.
constexpr double kRampDelayS = PersonScript::kSpeedRampS;
// A person counts as walking (an event may be placed on it) above this speed.
constexpr double kWalkingSpeedMps = 0.3;
// Events on the target's route are placed no earlier than this after it sets off.
constexpr double kEventEarliestS = 3.0;
// The first leg of a route turns at most this much (the target walks away from the robot).
constexpr double kFirstLegTurnDeg = 15;
// Robot starts keep this much more than kRobotRadiusM from geoms, so it can turn.
constexpr double kRobotStartMarginM = 0.15;
// Geoms at least this tall block the 2-D line of sight to a person (approximately: the camera
// sees over lower ones).
constexpr double kSightBlockTopM = 1.0;
// A bystander starts at least this far from the robot.
constexpr double kBystanderFromRobotM = 4.0;
constexpr int kMinBystanderLegs = 2, kMaxBystanderLegs = 4;
constexpr double kBystanderSpeedMinMps = 0.8, kBystanderSpeedMaxMps = 1.3;
// A crossing is placed where the walked distance from the robot to the target is at most this
// times the straight distance (the route runs straight there).
constexpr double kStraightRatio = 1.05;
// The follower the generator imagines, to keep other people from walking into the robot.
constexpr double kPursuitSpeedMps = 1.0;
constexpr double kPersonClearOfRobotM = 0.8;  // centre to centre: a body radius, the robot's and a margin
// Rate of scripted turns of occluders in place.
constexpr double kOccluderTurnRateDps = 120;
constexpr double kOccluderSpeedMinMps = 0.8, kOccluderSpeedMaxMps = 1.1;
// Lights come back to about their authored strength.
constexpr double kRestoreMin = 0.9, kRestoreMax = 1.1;
// The target sets off again this long after the occluder leaves.
constexpr double kResumeAfterS = 0.5;
// Camera settings not drawn.
constexpr int kImageWidthPx = 640, kImageHeightPx = 480;
constexpr double kFovyDeg = 60, kCameraRateHz = 15, kRobotMaxSpeedMps = 1.2;
// Squat and turn stops need room on the route behind them: at least this many legs.
constexpr double kMinLegForStopM = 2.0;

struct WorldInfo {
  std::string name;
  // Robot starts are drawn in this rectangle with a yaw in this range (then checked).
  double x_min_m, x_max_m, y_min_m, y_max_m, yaw_min_deg, yaw_max_deg;
  int max_bystanders;
  double walk_min_s, walk_max_s;
  double leg_min_m, turn_max_deg;
  double min_route_m;  // a route shorter than this is drawn again
};

// Start areas: the open parts of each world (models/worlds/*.xml); every start is still checked
// against the geometry.
const std::vector<WorldInfo>& worlds() {
  static const std::vector<WorldInfo> kWorlds = {
      {"hall", -3, 12, -7, 7, -180, 180, G::kMaxBystandersHall, G::kWalkMinS, G::kWalkMaxS, G::kLegMinM,
       G::kTurnMaxDeg, G::kMinRouteM},
      {"hallway", -3, 8, -0.3, 0.3, -8, 8, G::kMaxBystandersHallway, G::kWalkMinS, G::kWalkMaxS, G::kLegMinM,
       G::kTurnMaxDeg, G::kMinRouteM},
      {"room", -1, 4.5, -1.0, 0.5, -180, 180, G::kMaxBystandersRoom, G::kRoomWalkMinS, G::kRoomWalkMaxS,
       G::kRoomLegMinM, G::kRoomTurnMaxDeg, G::kRoomMinRouteM},
  };
  return kWorlds;
}

const WorldInfo& worldInfo(const std::string& name) {
  for (const auto& w : worlds())
    if (w.name == name) return w;
  std::string known;
  for (const auto& w : worlds()) known += (known.empty() ? "" : ", ") + w.name;
  throw std::invalid_argument(fmt::format("unknown world '{}' (known: {})", name, known));
}


// Cells of the floor a person can reach from the world's start area (a flood fill over a grid
// of cell centres clear of the geometry): bystanders start and walk only there, not behind walls.
class FreeSpace {
 public:
  static constexpr double kCellM = 0.25;

  FreeSpace(const StaticGeometry& geometry, const Eigen::Vector2d& seed, double radius_m) {
    lo_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo_;
    for (const auto& fp : geometry.footprints())
      for (const auto& v : fp.hull) {
        lo_ = lo_.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    nx_ = static_cast<int>((hi.x() - lo_.x()) / kCellM) + 1;
    ny_ = static_cast<int>((hi.y() - lo_.y()) / kCellM) + 1;
    reachable_.assign(static_cast<size_t>(nx_) * ny_, 0);
    std::vector<char> seen(reachable_.size(), 0);
    std::vector<std::pair<int, int>> todo{cellOf(seed)};
    while (!todo.empty()) {
      const auto [i, j] = todo.back();
      todo.pop_back();
      if (i < 0 || j < 0 || i >= nx_ || j >= ny_ || seen[index(i, j)]) continue;
      seen[index(i, j)] = 1;
      if (!geometry.pointClearance(centre(i, j), radius_m).ok()) continue;
      reachable_[index(i, j)] = 1;
      todo.insert(todo.end(), {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}});
    }
  }
  bool reachable(const Eigen::Vector2d& p) const {
    const auto [i, j] = cellOf(p);
    return i >= 0 && j >= 0 && i < nx_ && j < ny_ && reachable_[index(i, j)];
  }
  Eigen::Vector2d lo() const { return lo_; }
  Eigen::Vector2d hi() const { return lo_ + kCellM * Eigen::Vector2d(nx_, ny_); }

 private:
  std::pair<int, int> cellOf(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor((p.x() - lo_.x()) / kCellM)), static_cast<int>(std::floor((p.y() - lo_.y()) / kCellM))};
  }
  Eigen::Vector2d centre(int i, int j) const { return lo_ + kCellM * Eigen::Vector2d(i + 0.5, j + 0.5); }
  size_t index(int i, int j) const { return static_cast<size_t>(j) * nx_ + i; }

  Eigen::Vector2d lo_;
  int nx_ = 0, ny_ = 0;
  std::vector<char> reachable_;
};

struct WorldGeometry {
  const StaticGeometry& geometry;  // the loader's too (worldStaticGeometry)
  FreeSpace free_space;
};

// Compiled once per world and process.
const WorldGeometry& geometryOf(const WorldInfo& world) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<WorldGeometry>> cache;
  std::lock_guard lock(mutex);
  auto& g = cache[world.name];
  if (!g) {
    const StaticGeometry& geometry = worldStaticGeometry(world.name);
    const Eigen::Vector2d seed((world.x_min_m + world.x_max_m) / 2, (world.y_min_m + world.y_max_m) / 2);
    FreeSpace free_space(geometry, seed, bodyRadiusM(GeneratorRanges::kHeightMaxM) + kOtherMarginM);
    g = std::make_unique<WorldGeometry>(WorldGeometry{geometry, std::move(free_space)});
  }
  return *g;
}

// A number as the file will hold it (num() below writes this value): millimetres and milliseconds
// are plenty.
double asWritten(double v) {
  const double r = std::round(v * 1000) / 1000;
  return r == 0 ? 0 : r;  // no "-0.000"
}


Vec2 dir(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }
Vec2 left(const Vec2& d) { return {-d.y(), d.x()}; }
double angleOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }
double wrap(double a_rad) { return std::atan2(std::sin(a_rad), std::cos(a_rad)); }

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double segmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const auto orient = [](const Vec2& o, const Vec2& p, const Vec2& q) {
    return (p - o).x() * (q - o).y() - (p - o).y() * (q - o).x();
  };
  const double d1 = orient(a, b, c), d2 = orient(a, b, d), d3 = orient(c, d, a), d4 = orient(c, d, b);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d),
                   pointSegmentDistance(c, a, b), pointSegmentDistance(d, a, b)});
}

double polylineDistance(const Vec2& a, const Vec2& b, const std::vector<Vec2>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.size(); ++i) best = std::min(best, segmentDistance(a, b, line[i], line[i + 1]));
  if (line.size() == 1) best = pointSegmentDistance(line[0], a, b);
  return best;
}

// A person being drawn: the scenario's PersonConfig and how its clothes are written.
struct Person {
  PersonConfig config;
  bool same_as_target = false;
};

// The target's route: straight walks, with stops (squats, turns, waits) after some waypoints.
struct Route {
  Vec2 start{0, 0};
  double start_wait_s = 0;
  double speed_mps = 1;
  std::vector<Vec2> points;
  std::vector<double> speeds_mps;            // per point: the walk to it (0: speed_mps)
  std::vector<std::vector<PathStep>> after;  // per point: steps once it is reached
  size_t keep_legs = 0;                      // legs an event relies on (never trimmed)

  std::vector<PathStep> steps(size_t up_to_point = std::string::npos, bool with_last_after = true) const {
    std::vector<PathStep> path;
    if (start_wait_s > 0) path.push_back(Wait{start_wait_s});
    const size_t n = std::min(points.size(), up_to_point == std::string::npos ? points.size() : up_to_point + 1);
    for (size_t k = 0; k < n; ++k) {
      path.push_back(WalkTo{points[k], speeds_mps[k] > 0 ? speeds_mps[k] : speed_mps});
      if (k + 1 < n || with_last_after) path.insert(path.end(), after[k].begin(), after[k].end());
    }
    return path;
  }
  std::vector<Vec2> polyline() const {
    std::vector<Vec2> line{start};
    line.insert(line.end(), points.begin(), points.end());
    return line;
  }
  void push(const Vec2& p, double speed = 0) {
    points.push_back(p);
    speeds_mps.push_back(speed);
    after.emplace_back();
  }
  void pop() {
    points.pop_back();
    speeds_mps.pop_back();
    after.pop_back();
  }
};

// The target's motion sampled in time, with the distance walked.
struct Timeline {
  std::vector<double> t_s, arc_m;
  std::vector<PersonState> state;
  double end_s = 0;

  explicit Timeline(const PersonConfig& config) {
    const PersonScript script(config);
    end_s = script.endTime();
    double arc = 0;
    for (double t = 0; t <= end_s + kTimelineStepS; t += kTimelineStepS) {
      const PersonState s = script.at(t);
      if (!state.empty()) arc += (s.position - state.back().position).norm();
      t_s.push_back(t);
      arc_m.push_back(arc);
      state.push_back(s);
    }
  }
  size_t indexAt(double t) const {
    return std::min(state.size() - 1, static_cast<size_t>(std::max(0.0, t) / kTimelineStepS + 0.5));
  }
};

// Point and direction at a distance walked along a polyline (clamped to its ends).
std::pair<Vec2, Vec2> alongPolyline(const std::vector<Vec2>& line, double s_m) {
  double walked = 0;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 seg = line[i + 1] - line[i];
    const double len = seg.norm();
    if (len <= 0) continue;
    if (walked + len >= s_m || i + 2 == line.size()) {
      const double u = std::clamp((s_m - walked) / len, 0.0, 1.0);
      return {line[i] + u * seg, seg / len};
    }
    walked += len;
  }
  return {line.back(), Vec2(1, 0)};
}

struct Scene {
  Eigen::Vector3d robot{0, 0, 0};  // x_m, y_m, yaw_rad
  double mount_height_m = G::kFixedMountHeightM, baseline_m = G::kFixedBaselineM;
  double follow_distance_m = 1.5;
  std::optional<double> max_omega_radps, search_turn_rate_radps, last_seen_stop_m;
  Route route;
  Person target;
  std::vector<Person> others;
  std::vector<LightEvent> lights;
  std::map<std::string, double> params;
  std::vector<std::string> story;  // sentences of the description
  double duration_s = 0;
  double min_duration_s = 0;  // events that must still happen

  PersonConfig targetConfig() const {
    PersonConfig c = target.config;
    c.start = route.start;
    c.path = route.steps();
    return c;
  }
};

// What a template needs while it draws.
struct Context {
  const WorldInfo& world;
  const StaticGeometry& geometry;
  const FreeSpace& free_space;
  SeededDraws& draws;

  bool clear(const Vec2& a, const Vec2& b, double radius_m) const {
    return geometry.segmentClearance(a, b, radius_m).ok();
  }
  bool clearAt(const Vec2& p, double radius_m) const { return geometry.pointClearance(p, radius_m).ok(); }
  // No tall geom between a and b.
  bool inSight(const Vec2& a, const Vec2& b) const {
    for (size_t i = 0; i < geometry.footprints().size(); ++i)
      if (geometry.footprints()[i].z_max_m >= kSightBlockTopM && geometry.blocks(static_cast<int>(i), a, b))
        return false;
    return true;
  }
};

Eigen::Vector3d shirtColour(SeededDraws& d, double hue_deg) {
  const double s = d.uniform(G::kShirtSaturationMin, 1.0);
  const double v = d.uniform(G::kShirtValueMin, G::kShirtValueMax);
  return hsvToRgb(hue_deg / 360, s, v);
}
Eigen::Vector3d pantsColour(SeededDraws& d) {
  const double h = d.uniform(0, 360);
  const double s = d.uniform(0, G::kPantsSaturationMax);
  const double v = d.uniform(G::kPantsValueMin, G::kPantsValueMax);
  return hsvToRgb(h / 360, s, v);
}

double targetHueDeg(const Scene& scene) { return scene.params.at("target_shirt_hue_deg"); }

// Clothes unlike the target's: a shirt hue at least kOtherHueMinDeg away.
Clothes otherClothes(Context& ctx, const Scene& scene) {
  Clothes c;
  const double offset = ctx.draws.uniform(G::kOtherHueMinDeg, 360 - G::kOtherHueMinDeg);
  c.shirt = shirtColour(ctx.draws, targetHueDeg(scene) + offset);
  c.pants = pantsColour(ctx.draws);
  return c;
}

// Appends legs to the route until the target has walked walk_s or no leg fits; the first new leg
// turns within [first_turn_min, first_turn_max] of heading_rad and keeps first_margin_m, later
// ones turn within +-kTurnMaxDeg and keep kWallMarginM.
double routeLength(const Route& route) {
  double len = 0;
  const auto line = route.polyline();
  for (size_t i = 0; i + 1 < line.size(); ++i) len += (line[i + 1] - line[i]).norm();
  return len;
}

void extendRoute(Context& ctx, Route& route, double heading_rad, double walk_s, double first_turn_min_deg,
                 double first_turn_max_deg, double first_margin_m = kWallMarginM) {
  // Checked for the tallest adult, so the route holds whoever walks it.
  const double radius_m = bodyRadiusM(G::kHeightMaxM);
  double walked_s = routeLength(route) / route.speed_mps;
  Vec2 p = route.points.empty() ? route.start : route.points.back();
  double heading = heading_rad;
  bool first = true;
  while (walked_s < walk_s && static_cast<int>(route.points.size()) < G::kMaxRouteLegs) {
    bool placed = false;
    for (int a = 0; a < kLegAttempts && !placed; ++a) {
      const double lo = first ? first_turn_min_deg : -ctx.world.turn_max_deg;
      const double hi = first ? first_turn_max_deg : ctx.world.turn_max_deg;
      const double turn_deg = ctx.draws.uniform(lo, hi);
      const double length = ctx.draws.uniform(ctx.world.leg_min_m, G::kLegMaxM);
      const double h = heading + turn_deg / kDegPerRad;
      const Vec2 q = p + length * dir(h);
      const double margin = first ? first_margin_m : kWallMarginM;
      if (!ctx.clear(p, q, radius_m + margin)) continue;
      // The route never comes back near where it has been (the robot following it is there).
      const auto line = route.polyline();
      if (line.size() >= 3 &&
          polylineDistance(p, q, std::vector<Vec2>(line.begin(), line.end() - 1)) < G::kRouteSelfClearM)
        continue;
      route.push(q);
      walked_s += length / route.speed_mps;
      p = q;
      heading = h;
      placed = true;
    }
    if (!placed) break;
    first = false;
  }
}

// Camera, follow distance and the target's looks and pace: drawn first by every template, in the
// same order, so a template's own draws never shift them.
void drawBasics(Context& ctx, Scene& scene, const GeneratorOptions& options) {
  SeededDraws& d = ctx.draws;
  const double mount = d.uniform(G::kMountHeightMinM, G::kMountHeightMaxM);
  const double baseline = d.uniform(G::kBaselineMinM, G::kBaselineMaxM);
  scene.mount_height_m = options.fixed_camera ? G::kFixedMountHeightM : mount;
  scene.baseline_m = options.fixed_camera ? G::kFixedBaselineM : baseline;
  scene.params["camera_mount_height_m"] = scene.mount_height_m;
  scene.params["camera_baseline_m"] = scene.baseline_m;
  scene.params["camera_fixed"] = options.fixed_camera ? 1 : 0;
  scene.follow_distance_m = d.uniform(G::kFollowDistanceMinM, G::kFollowDistanceMaxM);
  Person& t = scene.target;
  t.config.id = "target";
  t.config.target = true;
  t.config.height_m = d.uniform(G::kHeightMinM, G::kHeightMaxM);
  const double hue = d.uniform(0, 360);
  t.config.clothes.shirt = shirtColour(d, hue);
  t.config.clothes.pants = pantsColour(d);
  scene.route.speed_mps = d.uniform(G::kSpeedMinMps, G::kSpeedMaxMps);
  scene.route.start_wait_s = d.uniform(G::kStartWaitMinS, G::kStartWaitMaxS);
  scene.params["target_height_m"] = t.config.height_m;
  scene.params["target_shirt_hue_deg"] = hue;
  scene.params["target_speed_mps"] = scene.route.speed_mps;
  scene.params["target_start_wait_s"] = scene.route.start_wait_s;
}

// The robot's start in the world's start area and the target ahead of it in sight, facing away.
bool drawStart(Context& ctx, Scene& scene, double ahead_min_m = G::kTargetAheadMinM,
               double ahead_max_m = G::kTargetAheadMaxM) {
  SeededDraws& d = ctx.draws;
  const WorldInfo& w = ctx.world;
  for (int a = 0; a < kPlacementAttempts; ++a) {
    const double x = d.uniform(w.x_min_m, w.x_max_m);
    const double y = d.uniform(w.y_min_m, w.y_max_m);
    const double yaw = d.uniform(w.yaw_min_deg, w.yaw_max_deg) / kDegPerRad;
    const double ahead = d.uniform(ahead_min_m, ahead_max_m);
    const Vec2 robot(x, y);
    const Vec2 target = robot + ahead * dir(yaw);
    if (!ctx.clearAt(robot, kRobotRadiusM + kRobotStartMarginM)) continue;
    if (!ctx.clear(robot, target, bodyRadiusM(G::kHeightMaxM) + kWallMarginM)) continue;
    scene.robot = {x, y, yaw};
    scene.route.start = target;
    scene.target.config.start_heading_rad = yaw;
    scene.target.config.has_start_heading = true;
    scene.params["target_ahead_m"] = ahead;
    return true;
  }
  return false;
}

double drawWalkS(Context& ctx) { return ctx.draws.uniform(ctx.world.walk_min_s, ctx.world.walk_max_s); }

bool drawRoute(Context& ctx, Scene& scene) {
  const double walk_s = drawWalkS(ctx);
  extendRoute(ctx, scene.route, scene.robot.z(), walk_s, -kFirstLegTurnDeg, kFirstLegTurnDeg);
  scene.params["route_legs"] = static_cast<double>(scene.route.points.size());
  return routeLength(scene.route) >= ctx.world.min_route_m;
}

double arrivalS(const Scene& scene, size_t point) {
  PersonConfig c = scene.target.config;
  c.start = scene.route.start;
  c.path = scene.route.steps(point, false);
  return PersonScript(c).endTime();
}

// Waypoints (not the last) reached at least kEventEarliestS after setting off, after a leg of
// at least min_leg_m: where a stop can happen with the robot behind the target.
std::vector<size_t> stopCandidates(const Scene& scene, double min_leg_m) {
  std::vector<size_t> out;
  const auto line = scene.route.polyline();
  for (size_t k = 0; k + 1 < scene.route.points.size(); ++k) {
    if ((line[k + 1] - line[k]).norm() < min_leg_m) continue;
    if (arrivalS(scene, k) < scene.route.start_wait_s + kEventEarliestS) continue;
    if (!scene.route.after[k].empty()) continue;
    out.push_back(k);
  }
  return out;
}

// Drops legs past the protected ones until the target's script fits kMaxDurationS.
bool fitDuration(Scene& scene) {
  for (;;) {
    const double end = PersonScript(scene.targetConfig()).endTime();
    if (end + G::kTailS <= G::kMaxDurationS) return true;
    if (scene.route.points.size() <= std::max<size_t>(1, scene.route.keep_legs)) return false;
    scene.route.pop();
  }
}

void addSquats(Context& ctx, Scene& scene, int count) {
  for (int i = 0; i < count; ++i) {
    const auto candidates = stopCandidates(scene, kMinLegForStopM);
    if (candidates.empty()) return;
    const size_t k = candidates[ctx.draws.integer(0, static_cast<int>(candidates.size()) - 1)];
    const double before = ctx.draws.uniform(SquatRanges::kPauseMinS, SquatRanges::kPauseMaxS);
    const double down = ctx.draws.uniform(SquatRanges::kDownMinS, SquatRanges::kDownMaxS);
    const double after = ctx.draws.uniform(SquatRanges::kPauseMinS, SquatRanges::kPauseMaxS);
    scene.route.after[k] = {Wait{before}, Squat{down}, Wait{after}};
    scene.route.keep_legs = std::max(scene.route.keep_legs, k + 2);
    const std::string key = fmt::format("squat{}_", i + 1);
    scene.params[key + "at_s"] = arrivalS(scene, k) + before;
    scene.params[key + "down_s"] = down;
    scene.story.push_back(fmt::format("At {:.1f} s it stops and squats for {:.1f} s, then walks on.",
                                      arrivalS(scene, k) + before, down));
  }
}

void addTurn(Context& ctx, Scene& scene) {
  const auto candidates = stopCandidates(scene, kMinLegForStopM);
  if (candidates.empty()) return;
  const size_t k = candidates[ctx.draws.integer(0, static_cast<int>(candidates.size()) - 1)];
  const int kind = ctx.draws.integer(0, 2);
  const double angle_deg = kind == 0 ? 90 : kind == 1 ? -90 : 180;
  const double rate = ctx.draws.uniform(TurnRanges::kRateMinDps, TurnRanges::kRateMaxDps);
  const double stand = ctx.draws.uniform(TurnRanges::kStandMinS, TurnRanges::kStandMaxS);
  scene.route.after[k] = {Turn{angle_deg / kDegPerRad, rate / kDegPerRad}, Wait{stand},
                          Turn{-angle_deg / kDegPerRad, rate / kDegPerRad}};
  scene.route.keep_legs = std::max(scene.route.keep_legs, k + 2);
  scene.params["turn_at_s"] = arrivalS(scene, k);
  scene.params["turn_deg"] = angle_deg;
  scene.params["turn_stand_s"] = stand;
  scene.story.push_back(fmt::format(
      "At {:.1f} s it stops and turns {} ({:.0f} degrees), stands {:.1f} s, turns back and walks on.",
      arrivalS(scene, k), kind == 2 ? "to face the robot" : "side-on to the robot", angle_deg, stand));
}

void addLights(Context& ctx, Scene& scene) {
  SeededDraws& d = ctx.draws;
  const double at = d.uniform(LightRanges::kChangeAtMinS, LightRanges::kChangeAtMaxS);
  const bool bright = d.chance(LightRanges::kBrightChance);
  const double level = bright ? d.uniform(LightRanges::kBrightMin, LightRanges::kBrightMax)
                              : d.uniform(LightRanges::kDimMin, LightRanges::kDimMax);
  const double hold = d.uniform(LightRanges::kHoldMinS, LightRanges::kHoldMaxS);
  const double restore = d.uniform(kRestoreMin, kRestoreMax);
  scene.lights.push_back({at, level});
  scene.lights.push_back({at + hold, restore});
  scene.min_duration_s = std::max(scene.min_duration_s, at + hold + G::kTailS);
  scene.params["light_at_s"] = at;
  scene.params["light_intensity"] = level;
  scene.params["light_hold_s"] = hold;
  scene.story.push_back(fmt::format("At {:.1f} s the lights {} to {:.0f} %; {:.1f} s later they return to {:.0f} %.",
                                    at, bright ? "brighten" : "drop", 100 * level, hold, 100 * restore));
}

// A person crossing between robot and target: placed on the target's final timeline.
bool addCrossers(Context& ctx, Scene& scene, int count, bool same_clothes) {
  using C = CrossingRanges;
  SeededDraws& d = ctx.draws;
  const Timeline timeline(scene.targetConfig());
  const auto line = scene.route.polyline();
  double earliest = scene.route.start_wait_s + C::kFirstS;
  for (int i = 0; i < count; ++i) {
    bool placed = false;
    for (int a = 0; a < kPlacementAttempts && !placed; ++a) {
      const double latest = timeline.end_s - C::kEndMarginS;
      if (latest <= earliest) return i > 0;
      const double at = d.uniform(earliest, latest);
      const double behind = d.uniform(C::kBehindTargetMinM, C::kBehindTargetMaxM);
      const double side = d.sign();
      double near_m = d.uniform(C::kSideMinM, C::kSideMaxM);
      double far_m = d.uniform(C::kSideMinM, C::kSideMaxM);
      const double speed = d.uniform(C::kSpeedMinMps, C::kSpeedMaxMps);
      const double height = same_clothes
                                ? scene.target.config.height_m + d.uniform(-C::kSameHeightJitterM, C::kSameHeightJitterM)
                                : d.uniform(G::kHeightMinM, G::kHeightMaxM);
      const size_t idx = timeline.indexAt(at);
      if (timeline.state[idx].speed_mps < kWalkingSpeedMps) continue;
      const auto [cross, heading] = alongPolyline(line, timeline.arc_m[idx] - behind);
      const Vec2 n = side * left(heading);
      const double r = bodyRadiusM(height) + kOtherMarginM;
      // Where the robot will be: on the route, follow_distance (in a straight line) behind the target.
      const Vec2 target_at = timeline.state[idx].position;
      double back_m = timeline.arc_m[idx];
      while (back_m > 0 && (alongPolyline(line, back_m).first - target_at).norm() < scene.follow_distance_m)
        back_m -= kTimelineStepS;
      const Vec2 robot_at = alongPolyline(line, std::max(0.0, back_m)).first;
      // Only where the route has run straight for a while, so the robot is really behind the target.
      if (timeline.arc_m[idx] - back_m > kStraightRatio * scene.follow_distance_m) continue;
      while (near_m >= kSideShortestM && !ctx.clear(cross, cross + near_m * n, r)) near_m *= kShortenFactor;
      while (far_m >= kSideShortestM && !ctx.clear(cross, cross - far_m * n, r)) far_m *= kShortenFactor;
      if (near_m < kSideShortestM || far_m < kSideShortestM) continue;
      if (pointSegmentDistance(robot_at, cross + near_m * n, cross - far_m * n) < C::kClearOfRobotM) continue;
      // Where the crosser ends up standing stays clear of the target's route from here on.
      std::vector<Vec2> ahead{cross};
      for (size_t k = 0; k + 1 < line.size(); ++k)
        if ((line[k + 1] - cross).dot(heading) > 0) ahead.push_back(line[k + 1]);
      if (polylineDistance(cross - far_m * n, cross - far_m * n, ahead) < C::kEndClearOfRouteM) continue;
      const double start_s = at - near_m / speed - kRampDelayS / 2;
      if (start_s < 0) continue;
      Person p;
      p.config.id = fmt::format("crosser{}", i + 1);
      p.config.height_m = height;
      p.same_as_target = same_clothes;
      if (!same_clothes) p.config.clothes = otherClothes(ctx, scene);
      p.config.start = cross + near_m * n;
      p.config.start_heading_rad = angleOf(-n);
      p.config.has_start_heading = true;
      p.config.path = {WaitUntil{start_s}, WalkTo{cross - far_m * n, speed}};
      scene.others.push_back(p);
      const std::string key = fmt::format("crosser{}_", i + 1);
      scene.params[key + "at_s"] = at;
      scene.params[key + "behind_target_m"] = behind;
      scene.params[key + "speed_mps"] = speed;
      scene.params[key + "from_side_m"] = near_m;
      scene.params[key + "height_m"] = height;
      scene.story.push_back(fmt::format(
          "{} ({}) crosses from the target's {} {:.2f} m behind it, between robot and target, at {:.1f} s.",
          p.config.id, same_clothes ? "dressed like the target" : "in other clothes",
          side > 0 ? "left" : "right", behind, at));
      earliest = at + C::kSpacingS;
      placed = true;
    }
    if (!placed) return i > 0;
  }
  return true;
}

// A child (partial) or an adult (full) walks in and stands between the robot and the target,
// which waits at its start (where the robot's line of sight to it is known exactly), then both
// walk on.
bool addPersonOccluder(Context& ctx, Scene& scene, bool child) {
  using O = PersonOcclusionRanges;
  SeededDraws& d = ctx.draws;
  scene.follow_distance_m = d.uniform(O::kFollowDistanceMinM, O::kFollowDistanceMaxM);
  scene.params["follow_distance_m"] = scene.follow_distance_m;
  // While the target is hidden the robot holds its place rather than drive to where it was last
  // seen, through the occluder.
  scene.last_seen_stop_m = scene.follow_distance_m;
  const Vec2 robot(scene.robot.x(), scene.robot.y());
  const Vec2 stop = scene.route.start;
  const Vec2 heading = (stop - robot).normalized();
  const double height = child ? d.uniform(O::kChildHeightMinM, O::kChildHeightMaxM)
                              : d.uniform(O::kAdultHeightMinM, O::kAdultHeightMaxM);
  const double gap = d.uniform(O::kGapMinM, O::kGapMaxM);
  const double stand = child ? d.uniform(O::kStandMinS, O::kStandMaxS) : d.uniform(O::kFullStandMinS, O::kFullStandMaxS);
  const double arrive_after = d.uniform(O::kArriveAfterMinS, O::kArriveAfterMaxS);
  const double speed = d.uniform(kOccluderSpeedMinMps, kOccluderSpeedMaxMps);
  const double side = d.sign();
  double near_m = d.uniform(O::kSideMinM, O::kSideMaxM);
  double far_m = d.uniform(O::kSideMinM, O::kSideMaxM);
  const Vec2 spot = stop - gap * heading;
  const Vec2 n = side * left(heading);
  const double r = bodyRadiusM(height) + kOtherMarginM;
  while (near_m >= kSideShortestM && !ctx.clear(spot, spot + near_m * n, r)) near_m *= kShortenFactor;
  while (far_m >= kSideShortestM && !ctx.clear(spot, spot - far_m * n, r)) far_m *= kShortenFactor;
  if (near_m < kSideShortestM || far_m < kSideShortestM) return false;
  // It sets off at arrive_after and reaches the spot after its walk and the speed ramps.
  const double start_s = arrive_after;
  const double arrive_s = start_s + near_m / speed + kRampDelayS;
  // Arrives walking along -n, turns to face the robot (-heading), stands, walks on along -n.
  const double face = wrap(angleOf(-heading) - angleOf(-n));
  const double turn_s = std::abs(face) * kDegPerRad / kOccluderTurnRateDps;
  Person p;
  p.config.id = child ? "child" : "occluder";
  p.config.height_m = height;
  p.config.clothes = otherClothes(ctx, scene);
  p.config.start = spot + near_m * n;
  p.config.start_heading_rad = angleOf(-n);
  p.config.has_start_heading = true;
  // The child turns to face the robot for its long stand; the adult pauses in passing, side-on.
  if (child)
    p.config.path = {Wait{start_s}, WalkTo{spot, speed}, Turn{face, kOccluderTurnRateDps / kDegPerRad},
                     Wait{stand}, Turn{-face, kOccluderTurnRateDps / kDegPerRad}, WalkTo{spot - far_m * n, speed}};
  else
    p.config.path = {Wait{start_s}, WalkTo{spot, speed}, Wait{stand}, WalkTo{spot - far_m * n, speed}};
  const double leave_s = arrive_s + (child ? 2 * turn_s : 0) + stand;
  scene.route.start_wait_s = leave_s + kResumeAfterS;
  scene.others.push_back(p);
  scene.params["occluder_height_m"] = height;
  scene.params["occluder_gap_m"] = gap;
  scene.params["occluder_stand_s"] = stand;
  scene.params["occluder_arrive_s"] = arrive_s;
  scene.params["target_start_wait_s"] = scene.route.start_wait_s;
  scene.story.push_back(fmt::format(
      "The target waits; at {:.1f} s {} ({:.2f} m tall, other clothes) walks in from its {} and stands "
      "{:.2f} m in front of it{} for {:.1f} s ({} occlusion), then walks on; at {:.1f} s the "
      "target walks off along its route.",
      arrive_s, child ? "a child" : "an adult", height, side > 0 ? "left" : "right", gap,
      child ? ", facing the robot," : ", side-on,", stand,
      child ? "partial" : "full", scene.route.start_wait_s));
  return true;
}

// The target walks across behind a tall, narrow static geom while the robot waits in front of it.
bool drawPillarOcclusion(Context& ctx, Scene& scene) {
  using P = PillarOcclusionRanges;
  SeededDraws& d = ctx.draws;
  const auto& fps = ctx.geometry.footprints();
  std::vector<int> occluders;
  for (size_t i = 0; i < fps.size(); ++i) {
    double width = 0;
    for (const auto& a : fps[i].hull)
      for (const auto& b : fps[i].hull) width = std::max(width, (a - b).norm());
    width += 2 * fps[i].radius_m;
    if (fps[i].z_max_m >= P::kMinTopM && width <= P::kMaxWidthM) occluders.push_back(static_cast<int>(i));
  }
  if (occluders.empty()) return false;
  const double r = bodyRadiusM(scene.target.config.height_m);
  for (int a = 0; a < kPlacementAttempts; ++a) {
    const int o = occluders[d.integer(0, static_cast<int>(occluders.size()) - 1)];
    const double bearing = d.uniform(-kPi, kPi);
    const double robot_m = d.uniform(P::kRobotMinM, P::kRobotMaxM);
    const double behind_m = d.uniform(P::kBehindMinM, P::kBehindMaxM);
    const double side = d.sign();
    const double from_m = d.uniform(P::kSideMinM, P::kSideMaxM);
    const double to_m = d.uniform(P::kSideMinM, P::kSideMaxM);
    const double speed = d.uniform(P::kSpeedMinMps, P::kSpeedMaxMps);
    Vec2 centre = Vec2::Zero();
    for (const auto& v : fps[o].hull) centre += v;
    centre /= static_cast<double>(fps[o].hull.size());
    const Vec2 u = dir(bearing);
    const Vec2 v = side * left(u);
    const Vec2 robot = centre + robot_m * u;
    const Vec2 line_mid = centre - behind_m * u;
    const Vec2 from = line_mid + from_m * v, to = line_mid - to_m * v;
    if (!ctx.clearAt(robot, kRobotRadiusM + kRobotStartMarginM)) continue;
    if (!ctx.clear(from, to, r + kOtherMarginM)) continue;
    if (!ctx.inSight(robot, from)) continue;
    Scene trial = scene;
    trial.robot = {robot.x(), robot.y(), angleOf(from - robot)};
    trial.route.start = from;
    trial.route.speed_mps = speed;
    trial.target.config.start_heading_rad = angleOf(to - from);
    trial.route.push(to);
    trial.route.keep_legs = 1;
    extendRoute(ctx, trial.route, angleOf(to - from), drawWalkS(ctx) / 2, -G::kTurnMaxDeg, G::kTurnMaxDeg,
                kOtherMarginM);
    // How long the occluder hides the target's centre from the robot's start.
    const Timeline timeline(trial.targetConfig());
    int hidden = 0;
    double hidden_from_s = 0;
    for (size_t k = 0; k < timeline.state.size(); ++k)
      if (ctx.geometry.blocks(o, robot, timeline.state[k].position) && hidden++ == 0) hidden_from_s = timeline.t_s[k];
    const double hidden_s = hidden * kTimelineStepS;
    if (hidden_s < P::kMinHiddenS) continue;
    scene = trial;
    scene.follow_distance_m = (line_mid - robot).norm();
    scene.last_seen_stop_m = P::kLastSeenStopM;
    scene.params["follow_distance_m"] = scene.follow_distance_m;
    scene.params["target_speed_mps"] = speed;
    scene.params["occluder_top_m"] = fps[o].z_max_m;
    scene.params["robot_from_occluder_m"] = robot_m;
    scene.params["target_behind_occluder_m"] = behind_m;
    scene.params["hidden_s"] = hidden_s;
    scene.params["hidden_from_s"] = hidden_from_s;
    const bool full = fps[o].z_max_m >= scene.target.config.height_m;
    scene.story.push_back(fmt::format(
        "The robot waits {:.2f} m in front of {} ({:.2f} m tall); the target walks across {:.2f} m behind it, "
        "its centre hidden from the robot's start for about {:.1f} s from {:.1f} s ({} occlusion), then walks on and the "
        "robot follows.",
        robot_m, fps[o].name, fps[o].z_max_m, behind_m, hidden_s, hidden_from_s, full ? "full" : "partial: it is lower than the target"));
    return true;
  }
  return false;
}

// The target and a look-alike walk side by side, then part.
bool drawSideBySide(Context& ctx, Scene& scene) {
  using S = SideBySideRanges;
  SeededDraws& d = ctx.draws;
  const double apart = d.uniform(S::kApartMinM, S::kApartMaxM);
  const bool room = ctx.world.name == "room";
  const double together = room ? d.uniform(S::kRoomTogetherMinM, S::kRoomTogetherMaxM)
                               : d.uniform(S::kTogetherMinM, S::kTogetherMaxM);
  const double side = d.sign();
  const double part_deg = d.uniform(S::kPartTurnMinDeg, S::kPartTurnMaxDeg);
  const double part_leg = d.uniform(S::kPartLegMinM, S::kPartLegMaxM);
  const double height = scene.target.config.height_m +
                        d.uniform(-CrossingRanges::kSameHeightJitterM, CrossingRanges::kSameHeightJitterM);
  const Vec2 heading = dir(scene.robot.z());
  const Vec2 n = side * left(heading);
  const double r = bodyRadiusM(G::kHeightMaxM);
  // The pair is centred on the robot's line of sight: the target half a gap to one side.
  const Vec2 centre = scene.route.start;
  const Vec2 target_start = centre - apart / 2 * n, twin_start = centre + apart / 2 * n;
  const Vec2 target_end = target_start + together * heading, twin_end = twin_start + together * heading;
  if (!ctx.clear(target_start, target_end, r + kWallMarginM) || !ctx.clear(twin_start, twin_end, r + kOtherMarginM))
    return false;
  const Vec2 twin_part = twin_end + part_leg * dir(angleOf(heading) + side * part_deg / kDegPerRad);
  const bool bears_off = ctx.clear(twin_end, twin_part, r + kOtherMarginM);
  scene.route.start = target_start;
  scene.route.push(target_end);
  scene.route.keep_legs = 1;
  // The target goes straight on or bears away from the look-alike's side.
  const double away_lo = side > 0 ? -G::kTurnMaxDeg : 0, away_hi = side > 0 ? 0 : G::kTurnMaxDeg;
  extendRoute(ctx, scene.route, angleOf(heading), drawWalkS(ctx), away_lo, away_hi);
  Person twin;
  twin.config.id = "lookalike";
  twin.config.height_m = height;
  twin.same_as_target = true;
  twin.config.start = twin_start;
  twin.config.start_heading_rad = angleOf(heading);
  twin.config.has_start_heading = true;
  twin.config.path = {Wait{scene.route.start_wait_s}, WalkTo{twin_end, scene.route.speed_mps}};
  if (bears_off) twin.config.path.push_back(WalkTo{twin_part, scene.route.speed_mps});
  scene.others.push_back(twin);
  scene.params["lookalike_apart_m"] = apart;
  scene.params["together_m"] = together;
  scene.params["lookalike_part_deg"] = bears_off ? side * part_deg : 0;
  scene.params["lookalike_height_m"] = height;
  scene.story.push_back(fmt::format(
      "A look-alike in the target's clothes walks {:.2f} m to its {} for {:.1f} m; then {}.", apart,
      side > 0 ? "left" : "right", together,
      bears_off ? fmt::format("it bears off {:.0f} degrees to its side and the target walks on", part_deg)
                : std::string("it stops while the target walks on")));
  return true;
}

// Seconds the target is out of the image of a robot standing at robot_at, first facing the
// target's first point and then turning towards it at most turn_radps (the horizontal field of
// view of the camera the file writes, widened by the body's radius).
double outOfViewS(const PersonConfig& target, double from_s, double to_s, const Vec2& robot_at, double turn_radps) {
  const PersonScript script(target);
  const CameraIntrinsics k = CameraIntrinsics::fromFovy(kImageWidthPx, kImageHeightPx, kFovyDeg);
  const double half_fov = std::atan2(0.5 * k.width, k.fx);
  const Vec2 first = script.at(from_s).position - robot_at;
  double yaw = angleOf(first), out_s = 0;
  for (double t = from_s; t <= to_s; t += kTimelineStepS) {
    const Vec2 v = script.at(t).position - robot_at;
    const double off = wrap(angleOf(v) - yaw);
    yaw += std::clamp(off, -turn_radps * kTimelineStepS, turn_radps * kTimelineStepS);
    if (std::abs(wrap(angleOf(v) - yaw)) > half_fov + std::atan2(bodyRadiusM(target.height_m), v.norm()))
      out_s += kTimelineStepS;
  }
  return out_s;
}

// The target walks away, steps aside, hurries back past the robot, out of its view, and stands
// behind it until the robot has turned round.
bool drawLeaveView(Context& ctx, Scene& scene) {
  using L = LeaveViewRanges;
  SeededDraws& d = ctx.draws;
  const bool room = ctx.world.name == "room";
  const double away = room ? d.uniform(L::kRoomAwayMinM, L::kRoomAwayMaxM) : d.uniform(L::kAwayMinM, L::kAwayMaxM);
  double aside = d.uniform(L::kSideMinM, L::kSideMaxM);
  const double pass_mps = d.uniform(L::kPassMinMps, L::kPassMaxMps);
  const double behind = d.uniform(L::kBehindMinM, L::kBehindMaxM);
  const double wait_s = d.uniform(L::kWaitMinS, L::kWaitMaxS);
  double on = room ? d.uniform(L::kRoomOnMinM, L::kRoomOnMaxM) : d.uniform(L::kOnMinM, L::kOnMaxM);
  const double side = d.sign();
  const Vec2 heading = dir(scene.robot.z());
  const Vec2 n = side * left(heading);
  const Vec2 p1 = scene.route.start + away * heading;
  // Where the robot stands when the target turns: the follow distance behind it.
  const Vec2 robot_at = p1 - scene.follow_distance_m * heading;
  const double r = bodyRadiusM(G::kHeightMaxM) + kOtherMarginM;
  if (!ctx.clear(scene.route.start, p1, r)) return false;
  // Stepping aside as far as drawn, or less where walls or pillars are nearer.
  const double back = scene.follow_distance_m + behind;
  const auto fits = [&](double a) {
    return ctx.clear(p1, p1 + a * n, r) && ctx.clear(p1 + a * n, p1 + a * n - back * heading, r);
  };
  while (aside >= L::kSideShortestM && !fits(aside)) aside *= kShortenFactor;
  if (aside < L::kSideShortestM) return false;
  const Vec2 p2 = p1 + aside * n;
  const Vec2 p3 = p2 - back * heading;
  while (on >= L::kOnShortestM && !ctx.clear(p3, p3 - on * heading, r)) on *= kShortenFactor;
  if (on < L::kOnShortestM) return false;
  Scene trial = scene;
  trial.route.push(p1);
  trial.route.push(p2);
  trial.route.push(p3, pass_mps);
  trial.route.after.back() = {Wait{wait_s}};
  trial.route.push(p3 - on * heading);
  // From the step aside (p2) to the end of the stand behind the robot.
  const double out_s = outOfViewS(trial.targetConfig(), arrivalS(trial, 1), arrivalS(trial, 2) + wait_s, robot_at,
                                  L::kRobotTurnRadps);
  if (out_s < L::kMinOutOfViewS) return false;
  scene.route = trial.route;
  scene.route.keep_legs = 4;
  scene.max_omega_radps = L::kRobotTurnRadps;
  scene.search_turn_rate_radps = L::kRobotTurnRadps;
  scene.params["away_m"] = away;
  scene.params["aside_m"] = aside;
  scene.params["pass_speed_mps"] = pass_mps;
  scene.params["behind_m"] = behind;
  scene.params["wait_s"] = wait_s;
  scene.params["on_m"] = on;
  scene.params["out_of_view_s"] = out_s;
  scene.story.push_back(fmt::format(
      "The target walks {:.1f} m away, steps {:.2f} m to its {}, hurries back past the robot at {:.1f} m/s and "
      "stops {:.1f} m behind it; the robot turns at most {:.1f} rad/s, so the target leaves the image (for "
      "about {:.1f} s) and must be found again. It stands {:.1f} s, then walks on {:.1f} m the way it came.",
      away, aside, side > 0 ? "left" : "right", pass_mps, behind, L::kRobotTurnRadps, out_s, wait_s, on));
  return true;
}

// People walking routes of their own, well away from the target's route and the robot.
void addBystanders(Context& ctx, Scene& scene) {
  SeededDraws& d = ctx.draws;
  const int count = d.integer(0, ctx.world.max_bystanders);
  std::vector<Vec2> avoid{Vec2(scene.robot.x(), scene.robot.y())};
  const auto line = scene.route.polyline();
  avoid.insert(avoid.end(), line.begin(), line.end());
  const Eigen::Vector2d lo = ctx.free_space.lo(), hi = ctx.free_space.hi();
  int placed = 0;
  for (int i = 0; i < count; ++i) {
    for (int a = 0; a < kPlacementAttempts; ++a) {
      const double x = d.uniform(lo.x(), hi.x());
      const double y = d.uniform(lo.y(), hi.y());
      const double speed = d.uniform(kBystanderSpeedMinMps, kBystanderSpeedMaxMps);
      const double height = d.uniform(G::kHeightMinM, G::kHeightMaxM);
      const double heading = d.uniform(-kPi, kPi);
      const int legs = d.integer(kMinBystanderLegs, kMaxBystanderLegs);
      const Vec2 start(x, y);
      const double r = bodyRadiusM(height) + kOtherMarginM;
      if ((start - avoid.front()).norm() < kBystanderFromRobotM || !ctx.free_space.reachable(start) ||
          !ctx.clearAt(start, r) ||
          polylineDistance(start, start, avoid) < G::kBystanderClearOfTargetM)
        continue;
      Person p;
      p.config.id = fmt::format("bystander{}", placed + 1);
      p.config.height_m = height;
      p.config.clothes = otherClothes(ctx, scene);
      p.config.start = start;
      Vec2 at = start;
      double h = heading;
      for (int leg = 0; leg < legs; ++leg) {
        for (int t = 0; t < kLegAttempts; ++t) {
          const double turn_deg = d.uniform(-G::kTurnMaxDeg, G::kTurnMaxDeg);
          const double length = d.uniform(G::kLegMinM, G::kLegMaxM);
          const Vec2 q = at + length * dir(h + turn_deg / kDegPerRad);
          if (!ctx.clear(at, q, r) || polylineDistance(at, q, avoid) < G::kBystanderClearOfTargetM) continue;
          p.config.path.push_back(WalkTo{q, speed});
          h += turn_deg / kDegPerRad;
          at = q;
          break;
        }
      }
      if (p.config.path.empty()) continue;
      scene.others.push_back(p);
      ++placed;
      break;
    }
  }
  scene.params["bystanders"] = placed;
  if (placed > 0)
    scene.story.push_back(fmt::format("{} bystander{} in other clothes walk{} elsewhere.", placed,
                                      placed > 1 ? "s" : "", placed > 1 ? "" : "s"));
}

// Other people keep clear of the robot: where a direct follower would be (closing on the target
// down to the follow distance at kPursuitSpeedMps), sampled over the whole run.
bool peopleClearOfRobot(const Scene& scene) {
  const PersonScript target(scene.targetConfig());
  std::vector<PersonScript> others;
  for (const auto& p : scene.others) others.emplace_back(p.config);
  const double end_s = target.endTime() + G::kTailS;
  Vec2 robot(scene.robot.x(), scene.robot.y());
  for (double t = 0; t <= end_s; t += kTimelineStepS) {
    const Vec2 to_target = target.at(t).position - robot;
    const double dist = to_target.norm();
    if (dist > 0)
      robot += std::clamp(dist - scene.follow_distance_m, 0.0, kPursuitSpeedMps * kTimelineStepS) / dist * to_target;
    for (const auto& o : others)
      if ((o.at(t).position - robot).norm() < kPersonClearOfRobotM) return false;
  }
  return true;
}

// Every start and every walk of every person, and the robot's start, keep clear of the geometry:
// the loader's check (scenarios/spec/scene_clearance.h), on the numbers as the file will hold them, so
// that every file written loads.
bool sceneIsClear(const Context& ctx, const Scene& scene) {
  SceneConfig written;
  written.robot.start = {asWritten(scene.robot.x()), asWritten(scene.robot.y()), scene.robot.z()};
  written.people.push_back(scene.targetConfig());
  for (const auto& p : scene.others) written.people.push_back(p.config);
  for (auto& p : written.people) {
    p.height_m = asWritten(p.height_m);
    p.start = {asWritten(p.start.x()), asWritten(p.start.y())};
    for (auto& step : p.path)
      if (auto* w = std::get_if<WalkTo>(&step)) w->to = {asWritten(w->to.x()), asWritten(w->to.y())};
  }
  return sceneClearanceViolations(ctx.geometry, written, true).empty();
}

using TemplateFn = std::function<bool(Context&, Scene&)>;

bool routeThen(Context& ctx, Scene& scene) { return drawStart(ctx, scene) && drawRoute(ctx, scene); }
// The target further ahead, so an occluder in front of it stands clear of the robot.
bool occluderRoute(Context& ctx, Scene& scene) {
  return drawStart(ctx, scene, PersonOcclusionRanges::kTargetAheadMinM, PersonOcclusionRanges::kTargetAheadMaxM) &&
         drawRoute(ctx, scene);
}

const std::vector<std::pair<std::string, TemplateFn>>& templates() {
  static const std::vector<std::pair<std::string, TemplateFn>> kTemplates = {
      {"crossing_other",
       [](Context& c, Scene& s) {
         if (!routeThen(c, s) || !fitDuration(s)) return false;
         s.story.insert(s.story.begin(), "Crossing, other clothes: the robot follows the target along its route.");
         return addCrossers(c, s, c.draws.integer(CrossingRanges::kMinCrossers, CrossingRanges::kMaxCrossers), false);
       }},
      {"crossing_same",
       [](Context& c, Scene& s) {
         if (!routeThen(c, s) || !fitDuration(s)) return false;
         s.story.insert(s.story.begin(), "Crossing, same clothes: the robot follows the target along its route.");
         return addCrossers(c, s, c.draws.integer(CrossingRanges::kMinCrossers, CrossingRanges::kMaxCrossers), true);
       }},
      {"occlusion_person_partial",
       [](Context& c, Scene& s) {
         if (!occluderRoute(c, s) || !addPersonOccluder(c, s, true) || !fitDuration(s)) return false;
         s.story.insert(s.story.begin(), "Partial occlusion by a person: the robot follows the target along its route.");
         return true;
       }},
      {"occlusion_person_full",
       [](Context& c, Scene& s) {
         if (!occluderRoute(c, s) || !addPersonOccluder(c, s, false) || !fitDuration(s)) return false;
         s.story.insert(s.story.begin(), "Full occlusion by a person: the robot follows the target along its route.");
         return true;
       }},
      {"occlusion_pillar",
       [](Context& c, Scene& s) {
         if (!drawPillarOcclusion(c, s) || !fitDuration(s)) return false;
         s.story.insert(s.story.begin(), "Occlusion by static geometry.");
         return true;
       }},
      {"side_by_side_same",
       [](Context& c, Scene& s) {
         // The pair needs a long straight walk: the start is drawn again until one fits.
         bool placed = false;
         for (int a = 0; a < kPlacementAttempts && !placed; ++a) placed = drawStart(c, s) && drawSideBySide(c, s);
         if (!placed || !fitDuration(s)) return false;
         s.story.insert(s.story.begin(), "Look-alikes side by side, then parting.");
         return routeLength(s.route) >= c.world.min_route_m;
       }},
      {"squatting",
       [](Context& c, Scene& s) {
         if (!routeThen(c, s)) return false;
         s.story.insert(s.story.begin(), "Squatting: the robot follows the target along its route.");
         addSquats(c, s, c.draws.integer(SquatRanges::kMinSquats, SquatRanges::kMaxSquats));
         return fitDuration(s) && s.params.count("squat1_at_s");
       }},
      {"turning_sideways",
       [](Context& c, Scene& s) {
         if (!routeThen(c, s)) return false;
         s.story.insert(s.story.begin(), "Turning: the robot follows the target along its route.");
         addTurn(c, s);
         return fitDuration(s) && s.params.count("turn_at_s");
       }},
      {"illumination",
       [](Context& c, Scene& s) {
         if (!routeThen(c, s) || !fitDuration(s)) return false;
         s.story.insert(s.story.begin(), "Illumination change: the robot follows the target along its route.");
         addLights(c, s);
         return true;
       }},
      {"leaving_view",
       [](Context& c, Scene& s) {
         bool placed = false;
         for (int a = 0; a < kPlacementAttempts && !placed; ++a) placed = drawStart(c, s) && drawLeaveView(c, s);
         if (!placed || !fitDuration(s)) return false;
         s.story.insert(s.story.begin(), "Leaving the view.");
         return true;
       }},
      {"mixture",
       [](Context& c, Scene& s) {
         if (!routeThen(c, s)) return false;
         s.story.insert(s.story.begin(), "Mixture: the robot follows the target along its route.");
         const bool squat = c.draws.chance(MixtureRanges::kSquatChance);
         const bool turn = c.draws.chance(MixtureRanges::kTurnChance);
         const bool light = c.draws.chance(MixtureRanges::kLightChance);
         const bool same = c.draws.chance(0.5);
         if (squat) addSquats(c, s, 1);
         if (turn) addTurn(c, s);
         if (!fitDuration(s)) return false;
         if (light) addLights(c, s);
         // Where no crossing fits (a cramped room), any other event drawn makes the mixture.
         const bool crossed = addCrossers(c, s, 1, same);
         return crossed || s.params.count("squat1_at_s") || s.params.count("turn_at_s") || light;
       }},
  };
  return kTemplates;
}

// As asWritten() rounds; whole numbers print without decimals.
std::string num(double v) {
  const double r = asWritten(v);
  if (r == std::round(r) && std::abs(r) < 1e15) return fmt::format("{}", static_cast<long long>(r));
  return fmt::format("{:.3f}", r);
}
std::string rgb(const Eigen::Vector3d& c) { return fmt::format("[{}, {}, {}]", num(c[0]), num(c[1]), num(c[2])); }

std::string stepYaml(const PathStep& step) {
  if (const auto* w = std::get_if<WalkTo>(&step))
    return fmt::format("{{to: [{}, {}], speed: {}}}", num(w->to.x()), num(w->to.y()), num(w->speed_mps));
  if (const auto* w = std::get_if<Wait>(&step)) return fmt::format("{{wait: {}}}", num(w->duration_s));
  if (const auto* w = std::get_if<WaitUntil>(&step)) return fmt::format("{{wait_until: {}}}", num(w->time_s));
  if (const auto* t = std::get_if<Turn>(&step))
    return fmt::format("{{turn: {}, rate_dps: {}}}", num(t->angle_rad * kDegPerRad), num(t->rate_radps * kDegPerRad));
  const auto& s = std::get<Squat>(step);
  return fmt::format("{{squat: {}}}", num(s.duration_s));
}

std::string personYaml(const Person& p) {
  std::ostringstream out;
  const PersonConfig& c = p.config;
  out << "  - id: " << c.id << "\n";
  if (c.target) out << "    target: true\n";
  out << "    height: " << num(c.height_m) << "\n";
  if (p.same_as_target)
    out << "    clothes: same_as target\n";
  else
    out << "    clothes: {shirt: " << rgb(c.clothes.shirt) << ", pants: " << rgb(c.clothes.pants) << "}\n";
  out << "    start: [" << num(c.start.x()) << ", " << num(c.start.y()) << "]\n";
  if (c.has_start_heading) out << "    heading_deg: " << num(c.start_heading_rad * kDegPerRad) << "\n";
  if (!c.path.empty()) {
    out << "    path:\n";
    for (const auto& s : c.path) out << "      - " << stepYaml(s) << "\n";
  }
  return out.str();
}

std::string yamlQuoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string sceneYaml(const Scene& scene, const std::string& template_name, const std::string& world,
                      std::uint64_t seed) {
  std::ostringstream out;
  std::string description;
  for (const auto& s : scene.story) description += (description.empty() ? "" : " ") + s;
  out << "# Generated by `followsim generate --template " << template_name << " --world " << world
      << " --seeds " << seed << (scene.params.at("camera_fixed") != 0 ? " --fixed-camera" : "")
      << "`; edit the generator, not this file.\n";
  out << "name: " << generatedName(template_name, world, seed) << "\n";
  out << "description: " << yamlQuoted(description) << "\n";
  out << "seed: " << seed << "\n";
  out << "duration: " << num(scene.duration_s) << "\n";
  out << "world: " << world << "\n";
  out << fmt::format("camera: {{width: {}, height: {}, fovy_deg: {}, baseline: {}, mount_height: {}, rate_hz: {}}}\n",
                     kImageWidthPx, kImageHeightPx, num(kFovyDeg), num(scene.baseline_m), num(scene.mount_height_m),
                     num(kCameraRateHz));
  // A laser (its defaults: 360 beams all round at 0.27 m), so that the Follower steers round the
  // pillars and furniture it cannot see (control/follower.h); the camera alone is the tracker's.
  out << fmt::format("robot: {{start: [{}, {}, {}], max_speed: {}, scan: {{source: laser}}}}\n", num(scene.robot.x()),
                     num(scene.robot.y()), num(scene.robot.z() * kDegPerRad), num(kRobotMaxSpeedMps));
  out << "tracker: {type: stereo}\n";
  out << "controller: {follow_distance: " << num(scene.follow_distance_m);
  if (scene.max_omega_radps) out << ", max_omega: " << num(*scene.max_omega_radps);
  if (scene.search_turn_rate_radps) out << ", search_turn_rate: " << num(*scene.search_turn_rate_radps);
  if (scene.last_seen_stop_m) out << ", last_seen_stop: " << num(*scene.last_seen_stop_m);
  out << "}\n";
  out << "people:\n";
  Person target = scene.target;
  target.config = scene.targetConfig();
  out << personYaml(target);
  for (const auto& p : scene.others) out << personYaml(p);
  if (!scene.lights.empty()) {
    out << "events:\n";
    for (const auto& e : scene.lights)
      out << "  - {at: " << num(e.at_s) << ", lights: {intensity: " << num(e.intensity) << "}}\n";
  }
  out << "expect:\n";
  out << "  following: {min_distance_min: " << num(kExpectMinDistanceM) << "}\n";
  out << "  tracking: {id_switches_max: 0}\n";
  out << "  safety: {collisions_max: 0}\n";
  out << "generated:\n";
  out << "  template: " << template_name << "\n";
  out << "  seed: " << seed << "\n";
  out << "  split: " << splitOfSeed(seed) << "\n";
  out << "  params:\n";
  for (const auto& [k, v] : scene.params) out << "    " << k << ": " << num(v) << "\n";
  return out.str();
}

}  // namespace

std::string splitOfSeed(std::uint64_t seed) {
  if (seed >= SeedSplit::kTrainFirst && seed <= SeedSplit::kTrainLast) return "train";
  if (seed >= SeedSplit::kTestFirst && seed <= SeedSplit::kTestLast) return "test";
  return "other";
}

std::uint64_t splitSize(const std::string& split) {
  if (split == "train") return SeedSplit::kTrainLast - SeedSplit::kTrainFirst + 1;
  if (split == "test") return SeedSplit::kTestLast - SeedSplit::kTestFirst + 1;
  throw std::invalid_argument(fmt::format("unknown split '{}' (train or test)", split));
}

std::uint64_t splitSeed(const std::string& split, std::uint64_t index) {
  const std::uint64_t size = splitSize(split);
  if (index >= size)
    throw std::invalid_argument(fmt::format("split '{}' holds {} seeds; index {} is past its end", split, size, index));
  return (split == "train" ? SeedSplit::kTrainFirst : SeedSplit::kTestFirst) + index;
}

const std::vector<std::string>& generatorTemplates() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const auto& t : templates()) names.push_back(t.first);
    return names;
  }();
  return kNames;
}

const std::vector<std::string>& generatorWorlds() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const auto& w : worlds()) names.push_back(w.name);
    return names;
  }();
  return kNames;
}

bool templateAvailable(const std::string& template_name, const std::string& world) {
  return !(template_name == "occlusion_pillar" && world == "room");
}

std::string generatedName(const std::string& template_name, const std::string& world, std::uint64_t seed) {
  return fmt::format("{}_{}_{}", template_name, world, seed);
}

std::string generateScenario(const std::string& template_name, const std::string& world, std::uint64_t seed,
                             const GeneratorOptions& options) {
  const TemplateFn* fn = nullptr;
  for (const auto& t : templates())
    if (t.first == template_name) fn = &t.second;
  if (!fn) {
    std::string known;
    for (const auto& t : generatorTemplates()) known += (known.empty() ? "" : ", ") + t;
    throw std::invalid_argument(fmt::format("unknown template '{}' (known: {})", template_name, known));
  }
  const WorldInfo& info = worldInfo(world);
  if (!templateAvailable(template_name, world))
    throw std::invalid_argument(fmt::format("template '{}' is not available in world '{}' (no tall, narrow static "
                                            "geom with room to walk behind it)", template_name, world));
  SeededDraws draws(seed);
  const WorldGeometry& world_geometry = geometryOf(info);
  Context ctx{info, world_geometry.geometry, world_geometry.free_space, draws};
  for (int attempt = 0; attempt < kSceneAttempts; ++attempt) {
    Scene scene;
    drawBasics(ctx, scene, options);
    if (!(*fn)(ctx, scene)) continue;
    addBystanders(ctx, scene);
    if (!sceneIsClear(ctx, scene) || !peopleClearOfRobot(scene)) continue;
    const double end = PersonScript(scene.targetConfig()).endTime();
    scene.duration_s = std::clamp(std::max(end + G::kTailS, scene.min_duration_s), G::kMinDurationS, G::kMaxDurationS);
    scene.params["attempt"] = attempt;
    return sceneYaml(scene, template_name, world, seed);
  }
  throw std::runtime_error(fmt::format("template '{}' in world '{}': no valid scene in {} draws from seed {}",
                                       template_name, world, kSceneAttempts, seed));
}

}  // namespace followsim
