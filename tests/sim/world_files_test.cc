// Each model file stands on its own, as a user opening it in mujoco-simulate would load it.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>

#include "sim/mujoco_util.h"
#include "sim/world.h"

namespace followsim {
namespace {

class WorldFile : public ::testing::TestWithParam<std::string> {};

TEST_P(WorldFile, LoadsOnItsOwnWithRobotFloorAndCameras) {
  installMujocoHandlers();
  const auto path = modelsDir() / "worlds" / (GetParam() + ".xml");
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(path.string().c_str(), nullptr, error, sizeof(error)));
  ASSERT_TRUE(m) << path << ": " << error;
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "floor"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "robot_base"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, "left_camera"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, "right_camera"), 0);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
  // Walls and floors carry a texture.
  int textured = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const int mat = m->geom_matid[g];
    if (mat >= 0 && m->mat_texid[mat] >= 0) ++textured;
  }
  EXPECT_GE(textured, 2);
}

INSTANTIATE_TEST_SUITE_P(Models, WorldFile, ::testing::Values("hall", "hallway", "room"));

TEST(ComposedScene, HoldsOneMocapBodyPerBodyPartOfEveryPerson) {
  SceneConfig c;
  c.world = "room";
  for (int i = 0; i < 3; ++i) {
    PersonConfig p;
    p.id = "p" + std::to_string(i);
    p.start = {1.0 + i, 0.0};
    c.people.push_back(p);
  }
  World world(c);
  EXPECT_EQ(world.model()->nmocap, 3 * 13);
  EXPECT_EQ(world.personCount(), 3);
  EXPECT_NEAR(world.personPelvis_W(2).x(), 3.0, 0.05);
}

}  // namespace
}  // namespace followsim
