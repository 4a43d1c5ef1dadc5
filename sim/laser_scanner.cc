#include "sim/laser_scanner.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/splitmix64.h"
#include "sim/world.h"

namespace followsim {

namespace {


// A standard normal draw by Box-Muller from two splitmix64 draws: the same numbers on any machine
// (std::normal_distribution's are the library's own).
double gaussian(std::uint64_t& state) {
  const double u1 = (static_cast<double>(splitmix64(state) >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

}  // namespace

std::uint64_t laserNoiseKey(std::uint64_t seed, std::int64_t tick) {
  std::uint64_t state = seed ^ 0x4C41534552ull;  // "LASER": apart from the seed's other uses
  std::uint64_t key = splitmix64(state) ^ static_cast<std::uint64_t>(tick);
  return splitmix64(key);
}

LaserScanner::LaserScanner(const World& world, const ScanConfig& config) : world_(world), config_(config) {
  if (config.source != ScanSource::kLaser) throw std::invalid_argument("LaserScanner: the scan source is not a laser");
  const mjModel* m = world.model();
  for (int g = 0; g < m->ngeom; ++g) {
    const GeomOwner o = world.ownerOfGeom(g);
    if (o == GeomOwner::kObstacle || o == GeomOwner::kPerson) geoms_.push_back(g);
  }
}

void LaserScanner::scan(std::int64_t tick, const Odometry& odom, PlanarScan& out) {
  const mjModel* m = world_.model();
  const mjData* d = world_.data();
  const Pose2 pose = world_.robotPose();
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const double h = config_.height_m, range = config_.range_max_m;
  const mjtNum origin[3] = {pose.x_m + c * config_.forward_m, pose.y_m + s * config_.forward_m, h};

  candidates_.clear();
  for (int g : geoms_) {
    const mjtNum* p = d->geom_xpos + 3 * g;
    const double rb = m->geom_rbound[g];
    if (rb <= 0) {  // MuJoCo gives planes (and only them) no bound
      candidates_.push_back(g);
      continue;
    }
    if (std::abs(p[2] - h) > rb) continue;
    if (std::hypot(p[0] - origin[0], p[1] - origin[1]) > range + rb) continue;
    candidates_.push_back(g);
  }

  const int n = config_.beams;
  out.stamp_s = d->time;
  out.odom = odom;
  out.origin_forward_m = config_.forward_m;
  out.origin_left_m = 0;
  out.height_m = h;
  out.range_min_m = config_.range_min_m;
  out.range_max_m = range;
  // A full circle has no beam on its end (it would repeat the first); a sector has one on each edge.
  const bool full = config_.fov_rad >= 2 * std::numbers::pi - 1e-9;
  out.angle_step_rad = n > 1 ? config_.fov_rad / (full ? n : n - 1) : 0;
  out.angle_min_rad = n > 1 ? -config_.fov_rad / 2 : 0;
  out.ranges_m.assign(n, PlanarScan::kNoReturn);
  std::uint64_t noise = laserNoiseKey(world_.config().seed, tick);
  for (int i = 0; i < n; ++i) {
    const double a = pose.yaw_rad + out.angle(i);
    const mjtNum dir[3] = {std::cos(a), std::sin(a), 0};
    double best = -1;
    for (int g : candidates_) {
      const mjtNum* p = d->geom_xpos + 3 * g;
      const double rb = m->geom_rbound[g];
      if (rb > 0) {
        // The beam's distance to the geom's centre, in the plane, against its bound.
        const double dx = p[0] - origin[0], dy = p[1] - origin[1];
        const double along = dx * dir[0] + dy * dir[1];
        if (along < -rb || along - rb > range) continue;
        if (std::abs(dx * dir[1] - dy * dir[0]) > rb) continue;
        if (best >= 0 && along - rb > best) continue;
      }
      const double x = m->geom_type[g] == mjGEOM_MESH
                           ? mj_rayMesh(m, d, g, origin, dir)
                           : m->geom_type[g] == mjGEOM_HFIELD
                                 ? mj_rayHfield(m, d, g, origin, dir)
                                 : mju_rayGeom(p, d->geom_xmat + 9 * g, m->geom_size + 3 * g, origin, dir,
                                               m->geom_type[g]);
      if (x >= 0 && (best < 0 || x < best)) best = x;
    }
    // One draw per beam, hit or not, so a beam's noise does not depend on the others' returns.
    const double e = config_.noise_sigma_m > 0 ? config_.noise_sigma_m * gaussian(noise) : 0;
    if (best < 0) continue;
    const double r = best + e;
    if (r >= config_.range_min_m && r <= range) out.ranges_m[i] = r;
  }
}

}  // namespace followsim
