#include "scenarios/loop/render_bench.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "sim/egl_context.h"
#include "sim/reactive_people.h"
#include "sim/static_geometry.h"
#include "sim/stereo_renderer.h"
#include "sim/world.h"

namespace followsim {

double renderOnlyPairsPerSecond(const ScenarioSpec& spec, int frames) {
  using Clock = std::chrono::steady_clock;
  processEglContext();
  World world(spec.scene);
  StereoRenderer renderer(world, spec.scene.camera);
  cv::Mat left, right;
  const double tick = 1.0 / spec.scene.camera.rate_hz;
  renderer.renderColour(left, right, nullptr);  // warm-up: first use compiles shaders, uploads textures
  double render_s = 0;
  for (int k = 1; k <= frames; ++k) {
    world.advanceTo(k * tick);
    const auto t0 = Clock::now();
    renderer.renderColour(left, right, nullptr);
    render_s += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return frames / render_s;
}

ScenarioSpec withPeopleCount(const ScenarioSpec& spec, int count) {
  const int listed = static_cast<int>(spec.scene.people.size());
  const int available = listed + spec.scene.crowd.count;
  if (count < 1 || count > available)
    throw std::invalid_argument(fmt::format("{} people asked of {}, which has {} (listed people and crowd walkers)",
                                            count, spec.name, available));
  ScenarioSpec out = spec;
  if (count <= listed) {
    out.scene.people.resize(count);
    out.scene.crowd.count = 0;
  } else {
    out.scene.crowd.count = count - listed;
  }
  return out;
}

double socialForceMsPerTick(const ScenarioSpec& spec, int frames) {
  using Clock = std::chrono::steady_clock;
  const StaticGeometry geometry = StaticGeometry::fromWorld(spec.scene.world);
  SceneConfig scene = withCrowd(spec.scene, geometry);
  for (PersonConfig& p : scene.people) p.reactive = true;
  ReactivePeople people(scene.people, geometry);
  const std::vector<SocialDisc> scripted(scene.people.size());  // none: every person is reactive
  SocialDisc robot;
  robot.position = scene.robot.start.head<2>();
  robot.radius_m = ReactivePeople::kRobotRadiusM;
  const double duration_s = frames / scene.camera.rate_hz;
  const auto steps = static_cast<long>(std::ceil(duration_s / ReactivePeople::kStepS));
  const auto t0 = Clock::now();
  for (long i = 0; i < steps; ++i) people.step(i * ReactivePeople::kStepS, scripted, robot);
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / frames;
}

double meanOf(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}

}  // namespace followsim
