// Reactive people in a world's static geometry: nearest surface points of footprints, a reactive
// person keeping to its waypoints with a gait that follows its motion, going round a pillar of the
// world, and crowd walkers spawned clear of everything from a seed.

#include "sim/reactive_people.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <limits>

#include "sim/mujoco_util.h"
#include "sim/world.h"
#include "tests/instrumented_build.h"

namespace followsim {
namespace {

using Vec2 = Eigen::Vector2d;

MjModelPtr compile(const std::string& xml) {
  const auto path = (modelsDir() / "worlds" / "reactive_people_test.xml").string();
  return loadModelFromXml(xml, path);
}

// A 10 m x 10 m room (walls 0.2 m thick), a round pillar at (0, 0) and a box at (3, -3).
constexpr const char* kRoom = R"(
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1"/>
    <geom name="wall_n" type="box" pos="0 5.1 1" size="5.2 0.1 1"/>
    <geom name="wall_s" type="box" pos="0 -5.1 1" size="5.2 0.1 1"/>
    <geom name="wall_e" type="box" pos="5.1 0 1" size="0.1 5.2 1"/>
    <geom name="wall_w" type="box" pos="-5.1 0 1" size="0.1 5.2 1"/>
    <geom name="pillar" type="cylinder" pos="0 0 1" size="0.3 1"/>
    <geom name="crate" type="box" pos="3 -3 0.5" size="0.5 0.5 0.5"/>
  </worldbody>
</mujoco>)";

class ReactivePeopleRoom : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = compile(kRoom);
    geometry_ = StaticGeometry::fromModel(model_.get());
  }
  // Steps `people` (index 0.. in `scene`) for seconds_s; calls check(t) after each step.
  template <class F>
  void run(ReactivePeople& people, std::size_t count, double seconds_s, F&& check) {
    const std::vector<SocialDisc> scripted(count);
    const SocialDisc robot{{-4, 4}, {0, 0}, ReactivePeople::kRobotRadiusM};
    for (double t = 0; t < seconds_s; t += ReactivePeople::kStepS) {
      people.step(t, scripted, robot);
      check(t);
    }
  }
  MjModelPtr model_;
  StaticGeometry geometry_;
};

TEST_F(ReactivePeopleRoom, NearestSurfaceOfABoxFromOutsideAndInside) {
  const int crate = geometry_.find("crate");
  ASSERT_GE(crate, 0);
  const SurfacePoint out = geometry_.nearestSurface({4, -3.2}, crate);
  EXPECT_NEAR(out.point.x(), 3.5, 1e-9);
  EXPECT_NEAR(out.point.y(), -3.2, 1e-9);
  EXPECT_NEAR(out.normal.x(), 1, 1e-9);
  const SurfacePoint corner = geometry_.nearestSurface({4, -2}, crate);
  EXPECT_NEAR((corner.point - Vec2(3.5, -2.5)).norm(), 0, 1e-9);
  EXPECT_NEAR((corner.normal - Vec2(1, 1).normalized()).norm(), 0, 1e-9);
  // Inside, nearer the north face: pushed out north.
  const SurfacePoint in = geometry_.nearestSurface({3.1, -2.6}, crate);
  EXPECT_NEAR(in.point.y(), -2.5, 1e-9);
  EXPECT_NEAR(in.normal.y(), 1, 1e-9);
  const SurfacePoint pillar = geometry_.nearestSurface({1, 0}, geometry_.find("pillar"));
  EXPECT_NEAR(pillar.point.x(), 0.3, 1e-9);
  std::vector<SurfacePoint> near;
  geometry_.nearestSurfaces({1, 0}, 1.0, near);
  EXPECT_EQ(near.size(), 1u);  // the pillar; the walls and the crate are farther
}

TEST_F(ReactivePeopleRoom, AReactivePersonKeepsToItsWaypointsAndItsGaitFollowsItsMotion) {
  PersonConfig p;
  p.id = "walker";
  p.reactive = true;
  p.start = {-3, 2};
  p.path = {WalkTo{{2, 2}, 1.2}, Wait{1.0}, WalkTo{{2, 4}, 0.8}};
  const std::vector<PersonConfig> people = {p};
  ReactivePeople reactive(people, geometry_);
  Vec2 last = p.start;
  double last_phase = 0;
  int checked = 0;
  run(reactive, 1, 14, [&](double) {
    const PersonState& s = reactive.state(0);
    const Vec2 moved = s.position - last;
    EXPECT_NEAR(s.speed_mps, moved.norm() / ReactivePeople::kStepS, 1e-9);
    if (s.speed_mps > 0.8) {  // walking steadily: facing where it goes, the gait at its pace
      EXPECT_LT(std::abs(std::remainder(s.heading_rad - std::atan2(moved.y(), moved.x()), 2 * M_PI)), 0.3);
      EXPECT_NEAR(s.gait_phase - last_phase, moved.norm() / strideLength(p.height_m, s.speed_mps), 1e-9);
      ++checked;
    }
    last = s.position;
    last_phase = s.gait_phase;
  });
  EXPECT_GT(checked, 100);
  EXPECT_LT((reactive.state(0).position - Vec2(2, 4)).norm(), ReactivePeople::kStopRadiusM + 0.02);
  EXPECT_LT(reactive.state(0).speed_mps, 0.05);
}

TEST_F(ReactivePeopleRoom, AReactivePersonGoesRoundAPillarOfTheWorld) {
  PersonConfig p;
  p.id = "walker";
  p.reactive = true;
  p.start = {-4, 0};
  p.path = {WalkTo{{4, 0}, 1.3}};
  const std::vector<PersonConfig> people = {p};
  ReactivePeople reactive(people, geometry_);
  double min_clearance = std::numeric_limits<double>::infinity();
  run(reactive, 1, 12, [&](double) {
    min_clearance = std::min(min_clearance, geometry_.pointClearance(reactive.state(0).position, 0.25).clearance_m);
  });
  EXPECT_GT(min_clearance, 0);
  EXPECT_LT((reactive.state(0).position - Vec2(4, 0)).norm(), ReactivePeople::kStopRadiusM + 0.02);
}

TEST_F(ReactivePeopleRoom, ACrowdSpawnsClearOfEverythingAndWandersWithoutContactFromItsSeed) {
  SceneConfig scene;
  scene.robot.start = {-4, 4, 0};
  PersonConfig target;
  target.id = "target";
  target.start = {-3, -3};
  scene.people = {target};
  scene.crowd.count = 20;
  scene.crowd.region = {-4.5, -4.5, 4.5, 4.5};
  const std::vector<PersonConfig> a = spawnCrowd(scene, geometry_, 3);
  const std::vector<PersonConfig> b = spawnCrowd(scene, geometry_, 3);
  const std::vector<PersonConfig> c = spawnCrowd(scene, geometry_, 4);
  ASSERT_EQ(a.size(), 20u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, "crowd" + std::to_string(i));
    EXPECT_TRUE(a[i].reactive && a[i].wanders);
    EXPECT_EQ(a[i].start, b[i].start);
    EXPECT_EQ(a[i].clothes.shirt, b[i].clothes.shirt);
    EXPECT_TRUE(geometry_.pointClearance(a[i].start, 0.25 * a[i].height_m / 1.75).ok()) << a[i].id;
    EXPECT_GE((a[i].start - Vec2(-4, 4)).norm(), ReactivePeople::kRobotRadiusM + 0.25);
    EXPECT_GE(a[i].wander_speed_mps, 0.8);
    EXPECT_LE(a[i].wander_speed_mps, 1.4);
  }
  EXPECT_NE(a[0].start, c[0].start);

  const SceneConfig populated = withCrowd(scene, geometry_);
  ASSERT_EQ(populated.people.size(), 21u);
  EXPECT_EQ(populated.crowd.count, 0);
  ReactivePeople crowd(populated.people, geometry_);
  ReactivePeople again(populated.people, geometry_);
  std::vector<Vec2> start;
  for (int i = 1; i <= 20; ++i) start.push_back(crowd.state(i).position);
  double min_gap = std::numeric_limits<double>::infinity(), min_wall = min_gap;
  run(crowd, populated.people.size(), 30, [&](double) {
    for (int i = 1; i <= 20; ++i) {
      const PersonState& s = crowd.state(i);
      const double r = 0.25 * populated.people[i].height_m / 1.75;
      min_wall = std::min(min_wall, geometry_.pointClearance(s.position, r).clearance_m);
      for (int j = i + 1; j <= 20; ++j)
        min_gap = std::min(min_gap, (s.position - crowd.state(j).position).norm() - r -
                                        0.25 * populated.people[j].height_m / 1.75);
    }
  });
  run(again, populated.people.size(), 30, [](double) {});
  EXPECT_GT(min_gap, 0) << "two walkers overlapped";
  EXPECT_GT(min_wall, -1e-9) << "a walker went into static geometry";
  double walked = 0;
  for (int i = 1; i <= 20; ++i) {
    walked += (crowd.state(i).position - start[i - 1]).norm();
    EXPECT_EQ(crowd.state(i).position, again.state(i).position) << "not deterministic";
  }
  EXPECT_GT(walked / 20, 1.0) << "the crowd hardly moved";
  EXPECT_FALSE(crowd.isReactive(0));
}

// Issue 14 asks for social force and scan together within 1 ms per camera tick with 40 people; the
// model's share, in CPU time (the machine may be shared), at 15 Hz (3.3 model steps a tick).
TEST(ReactivePeopleCost, FortyWalkersInTheHallTakeWellUnderAMillisecondPerCameraTick) {
  const StaticGeometry& hall = StaticGeometry::fromWorld("hall");
  SceneConfig scene;
  PersonConfig target;
  target.id = "target";
  target.start = {2, 0};
  scene.people = {target};
  scene.crowd.count = 40;
  scene.crowd.region = {-3, -8.5, 23, 8.5};
  const SceneConfig populated = withCrowd(scene, hall);
  ReactivePeople crowd(populated.people, hall);
  const std::vector<SocialDisc> scripted(populated.people.size());
  const SocialDisc robot{{0, 0}, {0, 0}, ReactivePeople::kRobotRadiusM};
  double t = 0;
  for (int k = 0; k < 250; ++k, t += ReactivePeople::kStepS) crowd.step(t, scripted, robot);  // mingled
  constexpr int kSteps = 1000;
  const std::clock_t start = std::clock();
  for (int k = 0; k < kSteps; ++k, t += ReactivePeople::kStepS) crowd.step(t, scripted, robot);
  const double step_ms = 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / kSteps;
  const double tick_ms = step_ms / (15 * ReactivePeople::kStepS);
  std::printf("40 walkers in the hall: %.3f ms CPU per model step, %.3f ms per 15 Hz camera tick\n", step_ms, tick_ms);
  if (test::kInstrumentedBuild) GTEST_SKIP() << test::kNoBudgetWhenInstrumented;
  EXPECT_LT(tick_ms, 0.5);
}

}  // namespace
}  // namespace followsim
