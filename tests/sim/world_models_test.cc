// The World steps a small physics model and poses the full render model from it.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "sim/person_script.h"
#include "sim/world.h"

namespace followsim {
namespace {

SceneConfig hallWithWalkers(int n) {
  SceneConfig c;
  c.world = "hall";
  for (int i = 0; i < n; ++i) {
    PersonConfig p;
    p.id = "p" + std::to_string(i);
    p.start = {2.0 + i, 1.0 - i};
    p.path.push_back(WalkTo{{2.0 + i, 3.0}, 1.0});
    c.people.push_back(p);
  }
  return c;
}

TEST(WorldModels, PhysicsHoldsOneProxyPerPersonAndTheSameJoints) {
  World world(hallWithWalkers(3));
  const mjModel* pm = world.physicsModel();
  EXPECT_EQ(pm->nmocap, 3);
  EXPECT_EQ(pm->nq, world.model()->nq);
  EXPECT_EQ(pm->nv, world.model()->nv);
  for (int i = 0; i < 3; ++i) {
    const int g = mj_name2id(pm, mjOBJ_GEOM, ("person" + std::to_string(i) + "_proxy").c_str());
    ASSERT_GE(g, 0);
    EXPECT_EQ(pm->geom_contype[g], 0);
    EXPECT_EQ(pm->geom_conaffinity[g], 2);
    EXPECT_EQ(pm->geom_type[g], mjGEOM_CAPSULE);
  }
}

TEST(WorldModels, RenderSceneShowsThePhysicsStateAfterEachTick) {
  SceneConfig c = hallWithWalkers(2);
  World world(c);
  world.setCommand(0.8, 0.3);
  world.advanceTo(2.0);
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const mjData* pd = world.physicsData();
  EXPECT_DOUBLE_EQ(d->time, pd->time);
  for (int k = 0; k < m->nq; ++k) EXPECT_DOUBLE_EQ(d->qpos[k], pd->qpos[k]) << "qpos " << k;
  for (int k = 0; k < m->nv; ++k) EXPECT_DOUBLE_EQ(d->qvel[k], pd->qvel[k]) << "qvel " << k;
  // Positions are brought up to the copied state: the robot base and the camera ride along.
  const int base = mj_name2id(m, mjOBJ_BODY, "robot_base");
  const Pose2 pose = world.robotPose();
  EXPECT_NEAR(d->xpos[3 * base + 0], pose.x_m, 1e-9);
  EXPECT_NEAR(d->xpos[3 * base + 1], pose.y_m, 1e-9);
  EXPECT_GT(std::hypot(pose.x_m, pose.y_m), 0.5);
  // People: render pelvis over the script's ground position; physics proxy at it.
  for (int i = 0; i < 2; ++i) {
    const PersonState st = PersonScript(c.people[i]).at(2.0);
    EXPECT_NEAR(world.personPelvis_W(i).x(), st.position.x(), 0.05);
    EXPECT_NEAR(world.personPelvis_W(i).y(), st.position.y(), 0.05);
    EXPECT_NEAR(world.personHeading(i), st.heading_rad, 1e-12);
    const double* proxy = pd->mocap_pos + 3 * i;
    EXPECT_NEAR(proxy[0], st.position.x(), 1e-12);
    EXPECT_NEAR(proxy[1], st.position.y(), 1e-12);
  }
}

TEST(WorldModels, GeomLabelsFollowTheRenderModel) {
  World world(hallWithWalkers(2));
  const mjModel* m = world.model();
  int person_geoms[2] = {0, 0};
  for (int g = 0; g < m->ngeom; ++g) {
    const int p = world.personOfGeom(g);
    if (p >= 0) {
      ASSERT_LT(p, 2);
      ++person_geoms[p];
      EXPECT_EQ(world.ownerOfGeom(g), GeomOwner::kPerson);
    }
  }
  EXPECT_GE(person_geoms[0], 13);  // at least one geom per body part
  EXPECT_EQ(person_geoms[0], person_geoms[1]);
}

TEST(WorldModels, RobotDoesNotTouchADistantPerson) {
  SceneConfig c;
  c.world = "hall";
  PersonConfig p;
  p.id = "bystander";
  p.start = {3.0, 2.0};
  c.people.push_back(p);
  World world(c);
  world.setCommand(0.5, 0);
  int contacts = 0;
  for (double t = 0.1; t <= 2.0; t += 0.1) contacts = std::max(contacts, world.advanceTo(t));
  EXPECT_EQ(contacts, 0);
}

}  // namespace
}  // namespace followsim
