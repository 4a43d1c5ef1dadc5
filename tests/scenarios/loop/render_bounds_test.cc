// The scenario bounds (scenarios/spec/spec.h) fit what the simulator holds: the most people a
// scenario may list compile in every world (MuJoCo 2.2.2's stack overflows near 130) and fit the
// render scene, with the robot.

#include <gtest/gtest.h>

#include "scenarios/spec/spec.h"
#include "sim/stereo_renderer.h"
#include "sim/world.h"

namespace followsim {
namespace {

TEST(RenderBounds, TheMostPeopleFitTheRenderSceneInEveryWorld) {
  for (const char* world : {"hall", "hallway", "room"}) {
    SceneConfig scene;
    scene.world = world;
    scene.people.resize(kMaxPeople);
    for (std::size_t i = 0; i < kMaxPeople; ++i) {
      scene.people[i].id = std::to_string(i);
      scene.people[i].start = {0.05 * static_cast<double>(i), 0};
    }
    const World w(scene);
    EXPECT_LE(w.model()->ngeom, StereoRenderer::kMaxSceneGeoms) << world;
  }
}

}  // namespace
}  // namespace followsim
