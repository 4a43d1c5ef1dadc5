#include "scenarios/spec/scene_clearance.h"

#include <map>
#include <memory>
#include <mutex>
#include <variant>

#include "sim/world.h"

namespace followsim {

double bodyRadiusM(double height_m) { return 0.25 * height_m / 1.75; }

std::vector<SceneClearanceViolation> sceneClearanceViolations(const StaticGeometry& geometry,
                                                              const SceneConfig& scene, bool first_only) {
  using Kind = SceneClearanceViolation::Kind;
  std::vector<SceneClearanceViolation> out;
  const auto found = [&](SceneClearanceViolation v) {
    out.push_back(std::move(v));
    return first_only;
  };
  const Eigen::Vector2d robot = scene.robot.start.head<2>();
  if (const Clearance c = geometry.pointClearance(robot, kRobotRadiusM); !c.ok())
    if (found({Kind::kRobotStart, 0, 0, robot, robot, kRobotRadiusM, c})) return out;
  for (std::size_t i = 0; i < scene.people.size(); ++i) {
    const PersonConfig& p = scene.people[i];
    const double r = bodyRadiusM(p.height_m);
    if (const Clearance c = geometry.pointClearance(p.start, r); !c.ok())
      if (found({Kind::kPersonStart, i, 0, p.start, p.start, r, c})) return out;
    Eigen::Vector2d at = p.start;
    for (std::size_t k = 0; k < p.path.size(); ++k) {
      const auto* walk = std::get_if<WalkTo>(&p.path[k]);
      if (walk == nullptr) continue;  // in place
      if (const Clearance c = geometry.segmentClearance(at, walk->to, r); !c.ok())
        if (found({Kind::kWalk, i, k, at, walk->to, r, c})) return out;
      at = walk->to;
    }
  }
  return out;
}

const StaticGeometry& worldStaticGeometry(const std::string& world) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<const StaticGeometry>> cache;
  // Keyed by the file, so a change of FOLLOWSIM_MODELS_DIR does not return another world's.
  const std::string file = (modelsDir() / "worlds" / (world + ".xml")).string();
  std::lock_guard lock(mutex);
  auto& g = cache[file];
  if (!g) {
    try {
      g = std::make_unique<const StaticGeometry>(StaticGeometry::fromWorld(world));
    } catch (...) {
      cache.erase(file);
      throw;
    }
  }
  return *g;
}

}  // namespace followsim
