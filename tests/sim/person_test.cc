#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "sim/mujoco_util.h"
#include "sim/person_model.h"
#include "sim/person_script.h"

namespace followsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + u * ab)).norm();
}

double angleDiff(double a, double b) { return std::remainder(a - b, 2 * kPi); }

PersonConfig personWithPath(std::vector<PathStep> path) {
  PersonConfig c;
  c.id = "test";
  c.start = {0, 0};
  c.start_heading_rad = 0;
  c.has_start_heading = true;
  c.path = std::move(path);
  return c;
}

// A walk with a sharp turn (in place), a shallow one (walked through) and changing speeds.
PersonConfig polylinePerson() {
  return personWithPath({WalkTo{{4, 0}, 1.0}, WalkTo{{4, 3}, 1.2}, WalkTo{{7, 4}, 1.0},
                         WalkTo{{10, 4.8}, 0.8}, WalkTo{{8, 2}, 1.4}});
}

TEST(PersonScript, FollowsPolylineWithinFiveCentimetres) {
  const PersonConfig c = polylinePerson();
  const PersonScript script(c);
  std::vector<Eigen::Vector2d> corners{c.start};
  for (const auto& step : c.path) corners.push_back(std::get<WalkTo>(step).to);
  double worst = 0;
  for (double t = 0; t <= script.endTime() + 1; t += 0.002) {
    const Eigen::Vector2d p = script.at(t).position;
    double d = 1e9;
    for (size_t i = 0; i + 1 < corners.size(); ++i)
      d = std::min(d, distanceToSegment(p, corners[i], corners[i + 1]));
    worst = std::max(worst, d);
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_LT((script.at(script.endTime()).position - corners.back()).norm(), 1e-9);
}

TEST(PersonScript, ReachesWaypointsAtExpectedTimes) {
  const PersonConfig c = polylinePerson();
  const PersonScript script(c);
  // Ideal leg time: length / speed, plus an in-place turn at 3 rad/s when sharper than 30 deg.
  Eigen::Vector2d from = c.start;
  double heading = 0, arrived_prev = 0;
  double t = 0;
  for (const auto& step : c.path) {
    const auto& walk = std::get<WalkTo>(step);
    const Eigen::Vector2d d = walk.to - from;
    const double turn = std::abs(angleDiff(std::atan2(d.y(), d.x()), heading));
    const double ideal = d.norm() / walk.speed_mps + (turn > kPi / 6 ? turn / 3.0 : 0);
    while ((script.at(t).position - walk.to).norm() > 0.01 && t < 100) t += 0.002;
    EXPECT_NEAR(t - arrived_prev, ideal, 0.5) << "waypoint " << walk.to.transpose();
    arrived_prev = t;
    from = walk.to;
    heading = std::atan2(d.y(), d.x());
  }
}

TEST(PersonScript, WalksAtCommandedSpeedFacingTheWaypoint) {
  const PersonScript script(personWithPath({WalkTo{{10, 0}, 1.3}}));
  const PersonState mid = script.at(4.0);
  EXPECT_NEAR(mid.speed_mps, 1.3, 1e-9);
  EXPECT_NEAR(mid.heading_rad, 0, 1e-9);
  EXPECT_NEAR((script.at(4.1).position - mid.position).norm(), 0.13, 1e-6);
  EXPECT_NEAR(script.at(0).speed_mps, 0, 1e-9);
  EXPECT_NEAR(script.endTime(), 10 / 1.3 + 0.3, 1e-9);
}

TEST(PersonScript, GaitPhaseAdvancesWithDistanceOverStride) {
  const PersonScript script(personWithPath({WalkTo{{10, 0}, 1.3}}));
  const double stride = strideLength(1.75, 1.3);
  EXPECT_NEAR(stride, 0.82 * 1.75, 1e-9);
  const PersonState a = script.at(2), b = script.at(5);
  EXPECT_NEAR(b.gait_phase - a.gait_phase, (b.position - a.position).norm() / stride, 1e-9);
  // About 109 steps a minute: 0.9 gait cycles a second.
  EXPECT_NEAR((b.gait_phase - a.gait_phase) / 3, 0.906, 0.01);
}

TEST(PersonScript, WaitStandsStillForItsDuration) {
  const PersonScript script(personWithPath({WalkTo{{2, 0}, 1.0}, Wait{3.0}, WalkTo{{4, 0}, 1.0}}));
  const double arrive = 2.3;
  for (double t = arrive + 0.01; t < arrive + 3.0; t += 0.1) {
    const PersonState s = script.at(t);
    EXPECT_NEAR((s.position - Eigen::Vector2d(2, 0)).norm(), 0, 1e-9) << t;
    EXPECT_EQ(s.speed_mps, 0) << t;
  }
  EXPECT_GT(script.at(arrive + 3.2).position.x(), 2.0);
  EXPECT_NEAR(script.endTime(), arrive + 3.0 + 2.3, 1e-9);
}

TEST(PersonScript, WaitUntilStandsUntilAbsoluteTime) {
  const PersonScript script(personWithPath({WaitUntil{4.0}, WalkTo{{2, 0}, 1.0}, WaitUntil{1.0}}));
  EXPECT_EQ(script.at(3.99).position, Eigen::Vector2d(0, 0));
  EXPECT_GT(script.at(4.1).position.x(), 0);
  // A time already past is a no-op.
  EXPECT_NEAR(script.endTime(), 4.0 + 2.3, 1e-9);
}

TEST(PersonScript, TurnRotatesInPlaceAtItsRate) {
  const PersonScript script(personWithPath({Turn{kPi / 2, 1.0}, Turn{-kPi, 2.0}}));
  EXPECT_NEAR(script.at(0.5).heading_rad, 0.5, 1e-9);
  EXPECT_NEAR(script.at(kPi / 2).heading_rad, kPi / 2, 1e-9);
  EXPECT_NEAR(script.endTime(), kPi / 2 + kPi / 2, 1e-9);
  EXPECT_NEAR(angleDiff(script.at(100).heading_rad, -kPi / 2), 0, 1e-9);
  for (double t = 0; t < 4; t += 0.1) {
    EXPECT_EQ(script.at(t).position, Eigen::Vector2d(0, 0));
    EXPECT_EQ(script.at(t).speed_mps, 0);
  }
}

TEST(PersonScript, SharpTurnHappensInPlaceBeforeWalking) {
  const PersonScript script(personWithPath({WalkTo{{0, 3}, 1.0}}));
  const double turn_s = (kPi / 2) / PersonScript::kTurnInPlaceRateRadps;
  EXPECT_EQ(script.at(0.5 * turn_s).position, Eigen::Vector2d(0, 0));
  EXPECT_NEAR(script.at(0.5 * turn_s).heading_rad, kPi / 4, 1e-9);
  EXPECT_NEAR(script.at(turn_s + 0.01).heading_rad, kPi / 2, 1e-9);
}

TEST(PersonScript, SquatGoesDownHoldsAndComesUp) {
  const PersonScript script(personWithPath({Wait{1.0}, Squat{2.0}}));
  EXPECT_EQ(script.at(0.99).squat, 0);
  EXPECT_GT(script.at(1.35).squat, 0.3);
  EXPECT_LT(script.at(1.35).squat, 0.7);
  EXPECT_EQ(script.at(1.0 + 0.35 * 2).squat, 1);
  EXPECT_EQ(script.at(2.0).squat, 1);
  EXPECT_EQ(script.at(1.0 + 0.65 * 2).squat, 1);
  EXPECT_LT(script.at(2.9).squat, 0.1);
  EXPECT_EQ(script.at(3.0).squat, 0);
  EXPECT_NEAR(script.endTime(), 3.0, 1e-9);
}

TEST(PersonScript, StandsStillAfterThePathEnds) {
  const PersonScript script(polylinePerson());
  const PersonState a = script.at(script.endTime()), b = script.at(script.endTime() + 100);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.heading_rad, b.heading_rad);
  EXPECT_EQ(b.speed_mps, 0);
  EXPECT_EQ(a.gait_phase, b.gait_phase);
}

TEST(PersonScript, FacesFirstWaypointWithoutStartHeading) {
  PersonConfig c = personWithPath({Wait{1.0}, WalkTo{{0, -5}, 1.0}});
  c.has_start_heading = false;
  c.start_heading_rad = 2.0;
  EXPECT_NEAR(PersonScript(c).at(0).heading_rad, -kPi / 2, 1e-9);
  c.path = {Wait{1.0}};
  EXPECT_EQ(PersonScript(c).at(0).heading_rad, 0);
}

TEST(PersonScript, RejectsInvalidSteps) {
  EXPECT_THROW(PersonScript(personWithPath({WalkTo{{1, 0}, 0}})), std::invalid_argument);
  EXPECT_THROW(PersonScript(personWithPath({Wait{-1}})), std::invalid_argument);
  EXPECT_THROW(PersonScript(personWithPath({Turn{1, 0}})), std::invalid_argument);
  EXPECT_THROW(PersonScript(personWithPath({Squat{std::nan("")}})), std::invalid_argument);
}

// Loads MJCF text through a VFS and fails the test on any MuJoCo error.
MjModelPtr loadXml(const std::string& xml) {
  installMujocoHandlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), "x.xml", static_cast<int>(xml.size())), 0);
  std::memcpy(vfs->filedata[0], xml.data(), xml.size());
  char err[1000] = "";
  MjModelPtr m(mj_loadXML("x.xml", vfs.get(), err, sizeof(err)));
  mj_deleteVFS(vfs.get());
  EXPECT_TRUE(m) << err;
  return m;
}

// A person posed in MuJoCo: min and max world z over its geoms, feet only or all.
struct Extent {
  double feet_min_z = 1e9, min_z = 1e9, max_z = -1e9;
};

class PosedPerson {
 public:
  explicit PosedPerson(const PersonConfig& c)
      : model_(loadXml("<mujoco><worldbody>" + personMjcf(c, "p") + "</worldbody></mujoco>")),
        data_(mj_makeData(model_.get())) {}

  Extent extent(const PersonPose& pose) {
    const mjModel* m = model_.get();
    for (int p = 0; p < kPartCount; ++p) {
      const int body = mj_name2id(m, mjOBJ_BODY,
                                  ("p_" + std::string(partName(static_cast<PersonPart>(p)))).c_str());
      const int k = m->body_mocapid[body];
      for (int j = 0; j < 3; ++j) data_->mocap_pos[3 * k + j] = pose[p].pos[j];
      data_->mocap_quat[4 * k + 0] = pose[p].quat.w();
      data_->mocap_quat[4 * k + 1] = pose[p].quat.x();
      data_->mocap_quat[4 * k + 2] = pose[p].quat.y();
      data_->mocap_quat[4 * k + 3] = pose[p].quat.z();
    }
    mj_forward(m, data_.get());
    Extent e;
    for (int g = 0; g < m->ngeom; ++g) {
      const double* R = data_->geom_xmat + 9 * g;  // row-major; row 2 is world z
      const double* s = m->geom_size + 3 * g;
      double half = 0;
      switch (m->geom_type[g]) {
        case mjGEOM_SPHERE: half = s[0]; break;
        case mjGEOM_CAPSULE: half = s[0] + s[1] * std::abs(R[8]); break;
        case mjGEOM_ELLIPSOID:
          half = std::sqrt(std::pow(R[6] * s[0], 2) + std::pow(R[7] * s[1], 2) +
                           std::pow(R[8] * s[2], 2));
          break;
        case mjGEOM_BOX:
          half = std::abs(R[6]) * s[0] + std::abs(R[7]) * s[1] + std::abs(R[8]) * s[2];
          break;
        default: ADD_FAILURE() << "unexpected geom type " << m->geom_type[g];
      }
      const double z = data_->geom_xpos[3 * g + 2];
      e.min_z = std::min(e.min_z, z - half);
      e.max_z = std::max(e.max_z, z + half);
      const std::string name = mj_id2name(m, mjOBJ_GEOM, g);
      if (name.find("foot") != std::string::npos) e.feet_min_z = std::min(e.feet_min_z, z - half);
    }
    return e;
  }
  const mjModel* model() const { return model_.get(); }

 private:
  MjModelPtr model_;
  MjDataPtr data_;
};

PersonState walking(double phase, double speed = 1.3, double heading = 0.7) {
  PersonState s;
  s.position = {1.5, -2.0};
  s.heading_rad = heading;
  s.speed_mps = speed;
  s.gait_phase = phase;
  return s;
}

// Forward angle (rad) of a limb part's long axis from straight down, in the person's frame.
double limbForwardAngle(const PartPose& part, double heading) {
  const Eigen::Vector3d d =
      Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()) * (part.quat * Eigen::Vector3d(0, 0, -1));
  return std::atan2(d.x(), -d.z());
}

const PartPose& part(const PersonPose& pose, PersonPart p) { return pose[static_cast<int>(p)]; }

TEST(PersonModel, MjcfLoadsWithThirteenMocapBodies) {
  PersonConfig c;
  c.id = "a";
  PosedPerson person(c);
  const mjModel* m = person.model();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nmocap, kPartCount);
  for (int p = 0; p < kPartCount; ++p) {
    const std::string name = "p_" + std::string(partName(static_cast<PersonPart>(p)));
    const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    ASSERT_GE(body, 0) << name;
    EXPECT_GE(m->body_mocapid[body], 0) << name;
    EXPECT_GE(m->body_geomnum[body], 1) << name;
  }
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 2);
    EXPECT_EQ(m->geom_group[g], 2);
    EXPECT_EQ(std::string(mj_id2name(m, mjOBJ_GEOM, g)).rfind("p_", 0), 0u);
  }
}

// Every geom is a draw call in each colour and mask render (about 45 us apiece on llvmpipe):
// one geom per part, plus the hair.
TEST(PersonModel, AtMostFourteenGeomsPerPerson) {
  PersonConfig c;
  c.id = "a";
  PosedPerson person(c);
  const mjModel* m = person.model();
  ASSERT_TRUE(m);
  EXPECT_LE(m->ngeom, kPartCount + 1);
  const int head = mj_name2id(m, mjOBJ_BODY, "p_head");
  for (int b = 1; b < m->nbody; ++b)
    EXPECT_EQ(m->body_geomnum[b], b == head ? 2 : 1) << mj_id2name(m, mjOBJ_BODY, b);
}

TEST(PersonModel, StandingHeightMatchesConfiguredHeight) {
  for (const double h : {1.5, 1.75, 1.95}) {
    PersonConfig c;
    c.height_m = h;
    PosedPerson person(c);
    const Extent e = person.extent(posePerson(PersonShape::fromHeight(h), PersonState{}));
    EXPECT_NEAR(e.max_z, h, 0.03) << h;
    EXPECT_NEAR(e.min_z, 0, 0.005) << h;
  }
}

TEST(PersonModel, StanceFootStaysOnTheFloorWhileWalking) {
  PosedPerson person(PersonConfig{});
  const PersonShape shape = PersonShape::fromHeight(1.75);
  for (const double speed : {0.5, 1.0, 1.3, 1.8}) {
    for (double phase = 0; phase < 2; phase += 0.02) {
      const Extent e = person.extent(posePerson(shape, walking(phase, speed)));
      EXPECT_NEAR(e.feet_min_z, 0, 0.03) << speed << " " << phase;
      EXPECT_GT(e.min_z, -0.03) << speed << " " << phase;
      EXPECT_GT(e.max_z, 1.6) << speed << " " << phase;
    }
  }
}

TEST(PersonModel, LegsAlternateAndArmsSwingOppositeToLegs) {
  const PersonShape shape = PersonShape::fromHeight(1.75);
  for (const double phase : {0.0, 0.5, 3.0, 7.5}) {
    const PersonPose pose = posePerson(shape, walking(phase));
    const double left_hip = limbForwardAngle(part(pose, PersonPart::kThighL), 0.7);
    const double right_hip = limbForwardAngle(part(pose, PersonPart::kThighR), 0.7);
    const double left_arm = limbForwardAngle(part(pose, PersonPart::kUpperArmL), 0.7);
    const double right_arm = limbForwardAngle(part(pose, PersonPart::kUpperArmR), 0.7);
    const bool left_forward = std::fmod(phase, 1.0) < 0.25;
    EXPECT_LT(left_hip * right_hip, 0) << phase;
    EXPECT_EQ(left_hip > 0, left_forward) << phase;
    EXPECT_GT(std::abs(left_hip - right_hip), 25 * kPi / 180) << phase;
    EXPECT_LT(left_arm * left_hip, 0) << phase;
    EXPECT_LT(right_arm * right_hip, 0) << phase;
    EXPECT_NEAR(std::abs(left_arm), 25 * kPi / 180, 5 * kPi / 180) << phase;
  }
}

TEST(PersonModel, StandingPersonStandsStraight) {
  const PersonShape shape = PersonShape::fromHeight(1.75);
  const PersonPose pose = posePerson(shape, walking(0.37, 0.0, 0.0));
  for (const auto p : {PersonPart::kThighL, PersonPart::kThighR, PersonPart::kShinL,
                       PersonPart::kShinR})
    EXPECT_NEAR(limbForwardAngle(part(pose, p), 0), 0, 1e-9) << partName(p);
  EXPECT_NEAR(pelvisPosition(pose).z(), shape.hip_height_m, 1e-3);
  EXPECT_NEAR((pelvisPosition(pose).head<2>() - Eigen::Vector2d(1.5, -2.0)).norm(), 0, 1e-9);
}

TEST(PersonModel, SquatLowersThePelvisWithFeetFlatOnTheFloor) {
  PosedPerson person(PersonConfig{});
  const PersonShape shape = PersonShape::fromHeight(1.75);
  PersonState s = walking(0, 0, 0);
  const PersonPose standing = posePerson(shape, s);
  s.squat = 1;
  const PersonPose down = posePerson(shape, s);
  const Extent e = person.extent(down);
  EXPECT_NEAR(e.feet_min_z, 0, 0.01);
  EXPECT_GT(e.min_z, -0.01);
  EXPECT_LT(e.max_z, 0.8 * 1.75);
  EXPECT_LT(pelvisPosition(down).z(), 0.6 * pelvisPosition(standing).z());
  // Feet stay where they stood, flat.
  for (const auto p : {PersonPart::kFootL, PersonPart::kFootR}) {
    EXPECT_NEAR((part(down, p).pos - part(standing, p).pos).head<2>().norm(), 0, 0.06);
    EXPECT_NEAR((part(down, p).quat * Eigen::Vector3d::UnitZ()).z(), 1, 1e-6);
  }
}

TEST(PersonModel, SkeletonSamplePointsSpanTheBody) {
  const PersonShape shape = PersonShape::fromHeight(1.75);
  const auto points = skeletonSamplePoints(shape, posePerson(shape, walking(0.2)));
  EXPECT_GE(points.size(), 40u);
  EXPECT_LE(points.size(), 50u);
  double lo = 1e9, hi = -1e9;
  for (const auto& p : points) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
    EXPECT_LT((p.head<2>() - Eigen::Vector2d(1.5, -2.0)).norm(), 0.8);
  }
  EXPECT_LT(lo, 0.1);
  EXPECT_GT(hi, 1.6);
}

// models/person.xml is this document; regenerate it with
//   FOLLOWSIM_UPDATE_PERSON_XML=1 build/tests/sim_tests --gtest_filter=PersonModel.CommittedPersonXmlIsUpToDate
std::string standalonePersonXml() {
  PersonConfig c;
  c.id = "person";
  c.height_m = 1.75;
  c.has_start_heading = true;
  c.start_heading_rad = 0;
  return R"(<!-- One 1.75 m person standing on a floor, for looking at the body model:
       mujoco-simulate models/person.xml
     GENERATED from sim/person_model.cc (personMjcf) by tests/sim/person_test.cc; do not edit.
     Regenerate: FOLLOWSIM_UPDATE_PERSON_XML=1 build/tests/sim_tests \
                   --gtest_filter=PersonModel.CommittedPersonXmlIsUpToDate -->
<mujoco model="person">
  <visual>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.5 0.5 0.5"/>
  </visual>
  <asset>
    <texture name="checker" type="2d" builtin="checker" rgb1="0.45 0.45 0.42" rgb2="0.6 0.6 0.57"
             width="256" height="256"/>
    <material name="floor" texture="checker" texrepeat="5 5"/>
  </asset>
  <worldbody>
    <light directional="true" pos="0 0 5" dir="0.3 0.5 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="floor"/>
    <camera name="front" pos="4 0 1" xyaxes="0 1 0 0 0 1" fovy="60"/>
)" + personMjcf(c, "person") +
         "  </worldbody>\n</mujoco>\n";
}

TEST(PersonModel, CommittedPersonXmlIsUpToDate) {
  const std::string path = std::string(FOLLOWSIM_SOURCE_DIR) + "/models/person.xml";
  const std::string expected = standalonePersonXml();
  if (std::getenv("FOLLOWSIM_UPDATE_PERSON_XML")) {
    std::ofstream(path) << expected;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), expected) << path << " is stale; regenerate it (see its header)";
  EXPECT_TRUE(loadXml(expected));
}

}  // namespace
}  // namespace followsim
