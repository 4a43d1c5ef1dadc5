#pragma once
// A simulated planar laser scanner on the robot: one MuJoCo ray cast per beam into the render
// scene as posed at the camera tick (walls, furniture and every body part of every person: at the
// default 0.27 m a beam meets people's shins, as a real base scanner does, and passes over their
// feet), never the robot's own geoms (geom group 1, models/robot.xml; mj_ray's bodyexclude
// excludes only one body and the robot has three), the floor or the ceiling.
//
// Why not mj_ray per beam: it tests every geom of the model (some 14 per person), 360 beams of a
// crowd some milliseconds. Each scan first keeps the geoms whose bounding sphere reaches the beam
// plane within range (a person's shins, the walls nearby), then per beam tests only those whose
// bounding circle the beam passes, with MuJoCo's own ray-geom intersection (mju_rayGeom, and
// mj_rayMesh for meshes): the same distances as mj_ray, restricted to those groups
// (tests/sim/laser_scanner_test.cc compares them beam by beam).
//
// Range noise: Gaussian with noise_sigma_m, drawn from the scene's seed and the scan's tick (the
// same scene and seed give the same scans); a noisy range beyond range_max_m or below range_min_m
// is no return.

#include <cstdint>
#include <vector>

#include "sim/scene_config.h"
#include "tracking/planar_scan.h"

namespace followsim {

class World;

class LaserScanner {
 public:
  // config.source must be kLaser; throws std::invalid_argument otherwise.
  LaserScanner(const World& world, const ScanConfig& config);

  // The scan of the world as last posed (World::advanceTo), from the robot's true pose, stamped
  // with the world's time and the given odometry; `tick` keys the noise. Reuses `out`'s storage.
  void scan(std::int64_t tick, const Odometry& odom, PlanarScan& out);

 private:
  const World& world_;
  ScanConfig config_;
  std::vector<int> geoms_;       // geoms a beam may hit: obstacles and people
  std::vector<int> candidates_;  // this scan's: those whose bounding sphere meets the beam plane
};

// The key of the laser noise of one scan (splitmix64 of the seed and the tick).
std::uint64_t laserNoiseKey(std::uint64_t seed, std::int64_t tick);

}  // namespace followsim
