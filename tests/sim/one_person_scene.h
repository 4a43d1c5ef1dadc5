#pragma once
// The scene most rendering tests need: the hall with one standing person, the target.

#include <cmath>

#include "sim/scene_config.h"

namespace followsim::test {

// The person stands distance_m ahead of the robot's start, lateral_m to its left, facing
// heading_rad (pi: towards the robot).
inline SceneConfig oneStandingPerson(double distance_m, double lateral_m = 0,
                                     double heading_rad = M_PI) {
  SceneConfig c;
  c.world = "hall";
  PersonConfig p;
  p.id = "target";
  p.target = true;
  p.start = {distance_m, lateral_m};
  p.start_heading_rad = heading_rad;
  p.has_start_heading = true;
  c.people.push_back(p);
  return c;
}

}  // namespace followsim::test
