#pragma once
// Whether a scene keeps clear of its world's static geometry (sim/static_geometry.h): the robot's
// start (kRobotRadiusM), every person's start and every straight walk of every path
// (bodyRadiusM(height)) must keep clear of walls, pillars and furniture. Only `to:` steps move a
// person, along the straight segment from where the person stands; wait, wait_until, turn and squat
// happen in place (sim/person_script.h). One check for both users: the generator draws a failing
// scene again, the scenario loader reports it.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "sim/scene_config.h"
#include "sim/static_geometry.h"

namespace followsim {

// The robot's footprint (circumscribes robot.xml's chassis, bumpers and wheels).
inline constexpr double kRobotRadiusM = 0.35;
// A person's body radius for the clearance checks: the physics proxy's (sim/world.h), 0.25 m at
// 1.75 m, scaled by height.
double bodyRadiusM(double height_m);

// One start or walk that runs into static geometry.
struct SceneClearanceViolation {
  enum class Kind { kRobotStart, kPersonStart, kWalk };
  Kind kind = Kind::kRobotStart;
  std::size_t person = 0;  // index into SceneConfig::people (kPersonStart, kWalk)
  std::size_t step = 0;    // index into that person's path (kWalk)
  // The walk's ends (kWalk); for a start, `from` is the start.
  Eigen::Vector2d from{0, 0}, to{0, 0};
  double radius_m = 0;     // the body radius checked
  Clearance clearance;     // the geom met first, where, and the least clearance (< 0)
};

// Every violation of `scene` (robot.start and people; the rest is not read) against `geometry`: the
// robot's start, then per person its start and its walks, in path order. A walk is checked from
// where the previous walk ended (or the start), violating or not. With first_only, at most one.
std::vector<SceneClearanceViolation> sceneClearanceViolations(const StaticGeometry& geometry,
                                                              const SceneConfig& scene,
                                                              bool first_only = false);

// StaticGeometry::fromWorld(world), compiled once per world file and process and kept for the
// process's life (regress and the tests load many scenarios of the same worlds). Safe to call from
// several threads. Throws as fromWorld does; a failure is not kept, so a later call tries again.
const StaticGeometry& worldStaticGeometry(const std::string& world);

}  // namespace followsim
