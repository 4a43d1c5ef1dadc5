#include "control/path_follower.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "control/follower.h"
#include "control/scan_people.h"

namespace followsim {
namespace {

constexpr double kDt = 1.0 / 15.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A 2-D world of wall segments and round things (people), and a laser in it.
struct Segment {
  Eigen::Vector2d a, b;
};
struct Disc {
  Eigen::Vector2d c;
  double r;
};
struct World2D {
  std::vector<Segment> walls;
  std::vector<Disc> discs;

  double cast(const Eigen::Vector2d& o, const Eigen::Vector2d& d) const {
    double best = kInf;
    for (const auto& w : walls) {
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d ao = w.a - o;
      const double t = (ao.x() * e.y() - ao.y() * e.x()) / den;
      const double u = (ao.x() * d.y() - ao.y() * d.x()) / den;
      if (t >= 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    for (const auto& c : discs) {
      const Eigen::Vector2d oc = c.c - o;
      const double along = oc.dot(d), perp2 = oc.squaredNorm() - along * along;
      if (perp2 > c.r * c.r) continue;
      const double t = along - std::sqrt(c.r * c.r - perp2);
      if (t >= 0) best = std::min(best, t);
    }
    return best;
  }
  // Whether the robot's 0.58 x 0.42 footprint at (x, y, yaw) overlaps anything.
  bool touches(double x, double y, double yaw) const {
    const PathFollowerParams p;
    const Eigen::Rotation2Dd R(-yaw);
    auto inside = [&](const Eigen::Vector2d& q_W) {
      const Eigen::Vector2d q = R * (q_W - Eigen::Vector2d(x, y));
      return std::abs(q.x()) <= p.half_length_m && std::abs(q.y()) <= p.half_width_m;
    };
    for (const auto& w : walls)
      for (int k = 0; k <= 200; ++k)
        if (inside(w.a + (w.b - w.a) * (k / 200.0))) return true;
    for (const auto& c : discs)
      for (int k = 0; k < 36; ++k) {
        const double a = k * std::numbers::pi / 18;
        if (inside(c.c + c.r * Eigen::Vector2d(std::cos(a), std::sin(a))) || inside(c.c)) return true;
      }
    return false;
  }
};

struct Robot {
  double x = 0, y = 0, yaw = 0;
  double t = 0;
  VelocityCommand last;
  void apply(const VelocityCommand& c) {
    x += c.v_mps * std::cos(yaw) * kDt;
    y += c.v_mps * std::sin(yaw) * kDt;
    yaw += c.omega_radps * kDt;
    t += kDt;
    last = c;
  }
  Odometry odom() const {
    Odometry o;
    o.x_m = x;
    o.y_m = y;
    o.yaw_rad = yaw;
    o.v_mps = last.v_mps;
    o.omega_radps = last.omega_radps;
    o.stamp_s = t;
    return o;
  }
  Eigen::Vector2d position() const { return {x, y}; }
};

// A 360-beam scan from 0.2 m ahead of the base (the laser's default mount), no noise.
PlanarScan scanOf(const World2D& world, const Robot& robot) {
  PlanarScan s;
  s.stamp_s = robot.t;
  s.odom = robot.odom();
  s.origin_forward_m = 0.2;
  s.range_min_m = 0.05;
  s.range_max_m = 10;
  s.angle_min_rad = -std::numbers::pi;
  s.angle_step_rad = 2 * std::numbers::pi / 360;
  const Eigen::Vector2d o = robot.position() + Eigen::Rotation2Dd(robot.yaw) * Eigen::Vector2d(0.2, 0);
  for (int i = 0; i < 360; ++i) {
    const double a = robot.yaw + s.angle(i);
    const double r = world.cast(o, {std::cos(a), std::sin(a)});
    s.ranges_m.push_back(r >= s.range_min_m && r <= s.range_max_m ? r : PlanarScan::kNoReturn);
  }
  return s;
}

TargetInRobot seen(const Eigen::Vector2d& p_OT, const Robot& robot) {
  TargetInRobot t;
  t.seen = t.has_position = true;
  t.state = TrackState::kTracking;
  t.confidence = 1;
  t.p_RT = Eigen::Rotation2Dd(-robot.yaw) * (p_OT - robot.position());
  return t;
}

// A target walking a polyline at speed_mps after start_s.
struct Walk {
  std::vector<Eigen::Vector2d> points;
  double speed_mps = 1.0;
  double start_s = 1.0;
  Eigen::Vector2d at(double t) const {
    double s = std::max(0.0, t - start_s) * speed_mps;
    for (std::size_t i = 1; i < points.size(); ++i) {
      const double l = (points[i] - points[i - 1]).norm();
      if (s <= l) return points[i - 1] + (points[i] - points[i - 1]) * (s / l);
      s -= l;
    }
    return points.back();
  }
};

struct Outcome {
  bool touched = false;
  double final_distance_m = 0;
  Robot robot;
};

// Closed loop of controller, robot, laser and a walking target (which the laser sees too).
Outcome follow(Controller& controller, World2D world, const Walk& walk, double duration_s, bool with_scan = true,
               const std::function<void(World2D&, double)>& change = {}) {
  Outcome out;
  Robot& robot = out.robot;
  for (double t = 0; t < duration_s; t += kDt) {
    if (change) change(world, t);
    const Eigen::Vector2d target = walk.at(t);
    World2D seen_world = world;
    seen_world.discs.push_back({target, 0.2});
    const PlanarScan scan = with_scan ? scanOf(seen_world, robot) : PlanarScan{};
    robot.apply(controller.step(seen(target, robot), robot.odom(), scan, kDt));
    if (world.touches(robot.x, robot.y, robot.yaw)) out.touched = true;
    out.final_distance_m = (target - robot.position()).norm();
  }
  return out;
}

// A wall from (-2, 1) to (4.7, 1), open beyond its east end.
World2D wallWithAnEnd() {
  World2D w;
  w.walls.push_back({{-2, 1}, {4.7, 1}});
  return w;
}

TEST(PathFollower, TurnsAlongTheBreadcrumbsRoundAWallWhereTheDirectFollowerHitsIt) {
  // The target walks east past the wall's end, turns and walks back west behind it.
  const Walk walk{{{1.5, 0}, {5.4, 0}, {5.4, 2}, {0.5, 2}}, 1.0, 1.0};
  PathFollower path_follower{PathFollowerParams{}};
  const Outcome ours = follow(path_follower, wallWithAnEnd(), walk, 16);
  EXPECT_FALSE(ours.touched);
  EXPECT_GT(ours.robot.y, 1.3) << "it went round the wall's end";
  EXPECT_LT(ours.robot.x, 3.5) << "and along behind it";
  EXPECT_LT(ours.final_distance_m, 2.2);
  // The straight line to the target runs through the wall: the plain follower drives into it.
  Follower direct{FollowerParams{}};
  const Outcome theirs = follow(direct, wallWithAnEnd(), walk, 16, false);
  EXPECT_TRUE(theirs.touched);
}

TEST(PathFollower, FollowsThroughADoorway) {
  World2D w;
  w.walls.push_back({{-2, -1}, {8, -1}});
  w.walls.push_back({{-2, 1.4}, {3.6, 1.4}});  // a 0.8 m doorway x in [3.6, 4.4]
  w.walls.push_back({{4.4, 1.4}, {8, 1.4}});
  w.walls.push_back({{3.6, 1.4}, {3.6, 1.6}});  // the frame's thickness
  w.walls.push_back({{4.4, 1.4}, {4.4, 1.6}});
  w.walls.push_back({{-2, 1.6}, {3.6, 1.6}});
  w.walls.push_back({{4.4, 1.6}, {8, 1.6}});
  const Walk walk{{{1.5, 0}, {4, 0}, {4, 5}}, 0.9, 1.0};
  PathFollower follower{PathFollowerParams{}};
  const Outcome out = follow(follower, w, walk, 16);
  EXPECT_FALSE(out.touched);
  EXPECT_GT(out.robot.y, 2.0) << "through the doorway";
  EXPECT_LT(out.final_distance_m, 2.0);
}

TEST(PathFollower, StopsShortOfAPersonStandingInThePath) {
  World2D w;
  w.walls.push_back({{-2, -0.7}, {12, -0.7}});  // too narrow to pass a person in the middle
  w.walls.push_back({{-2, 0.7}, {12, 0.7}});
  const Walk walk{{{1.5, 0}, {10, 0}}, 1.0, 0.5};
  PathFollower follower{PathFollowerParams{}};
  // A bystander steps into the corridor behind the target at 3 s and stays.
  const Outcome out = follow(follower, w, walk, 10, true, [](World2D& world, double t) {
    if (t >= 3.0 && world.discs.empty()) world.discs.push_back({{4.5, 0}, 0.25});
  });
  EXPECT_FALSE(out.touched);
  EXPECT_LT(out.robot.x, 4.5 - 0.25 - 0.29) << "it stayed short of the person";
  EXPECT_GT(out.robot.x, 4.5 - 0.25 - 0.29 - 1.0) << "it stopped close to where it had to";
  // Stopped, or creeping out of the freeze (PathFollowerParams::escape_speed_mps) no nearer.
  EXPECT_LE(out.robot.last.v_mps, PathFollowerParams{}.escape_speed_mps + 1e-9);
}

TEST(PathFollower, NeverCommandsMotionIntoAnObstacleWithinTheStopDistance) {
  const PathFollowerParams p;
  const double a = p.follower.max_accel_mps2;
  for (double speed : {0.0, 0.3, 0.6, 0.9, 1.2}) {
    for (double gap = 0.0; gap <= 1.0; gap += 0.05) {
      PathFollower follower{p};
      Robot robot;
      World2D open;
      // Up to speed in open space, the target far ahead.
      for (int k = 0; k < 60 && robot.last.v_mps < speed - 1e-6; ++k) {
        VelocityCommand c = follower.step(seen({robot.x + 6, 0}, robot), robot.odom(), scanOf(open, robot), kDt);
        c.v_mps = std::min(c.v_mps, speed);
        robot.apply(c);
      }
      // A wall across the way, `gap` ahead of the front bumper.
      World2D wall;
      const double x = robot.x + p.half_length_m + gap;
      wall.walls.push_back({{x, -3}, {x, 3}});
      const VelocityCommand c = follower.step(seen({robot.x + 6, 0}, robot), robot.odom(), scanOf(wall, robot), kDt);
      if (c.v_mps > 0) {
        EXPECT_LE(c.v_mps * c.v_mps / (2 * a) + p.stop_margin_m, gap + 1e-9)
            << "speed " << speed << " gap " << gap << ": commanded " << c.v_mps;
      }
    }
  }
}

TEST(PathFollower, YieldsToSomeoneWalkingAcrossItsWay) {
  World2D w;
  const Walk walk{{{2, 0}, {12, 0}}, 0.8, 0.5};
  PathFollower follower{PathFollowerParams{}};
  bool yielded = false;
  Robot robot;
  double resumed_x = -1;
  double cross_x = 0;
  for (double t = 0; t < 12; t += kDt) {
    World2D world = w;
    // A crosser walks south to north across the path 1.6 m ahead of the robot, from 4 s to 7 s.
    if (t < 4) cross_x = robot.x + 1.6;
    if (t >= 4 && t < 7) world.discs.push_back({{cross_x, -1.5 + (t - 4)}, 0.2});
    const Eigen::Vector2d target = walk.at(t);
    World2D seen_world = world;
    seen_world.discs.push_back({target, 0.2});
    const VelocityCommand c = follower.step(seen(target, robot), robot.odom(), scanOf(seen_world, robot), kDt);
    if (follower.modeName() == "yielding") yielded = true;
    robot.apply(c);
    EXPECT_FALSE(world.touches(robot.x, robot.y, robot.yaw)) << "t = " << t;
    if (t > 8 && resumed_x < 0 && c.v_mps > 0.3) resumed_x = robot.x;
  }
  EXPECT_TRUE(yielded);
  EXPECT_GT(resumed_x, 0) << "it went on once the crosser had passed";
}

// A target standing far ahead, and one other person walking a straight line at constant velocity
// (or standing, velocity zero); records the robot's modes and its pose when the person was nearest.
struct Meeting {
  bool touched = false, yielded = false;
  bool drove_into = false;  // touched while driving forward (a standing robot is walked into)
  double nearest_m = kInf;
  Eigen::Vector2d person_R_at_nearest{0, 0};  // the person in the robot frame then
  Robot robot;
};
Meeting meet(PathFollower& follower, const Eigen::Vector2d& target, const Eigen::Vector2d& person_start,
             const Eigen::Vector2d& person_v, double duration_s, const World2D& walls = {}) {
  Meeting m;
  Robot& robot = m.robot;
  for (double t = 0; t < duration_s; t += kDt) {
    World2D world = walls;
    const Eigen::Vector2d person = person_start + person_v * t;
    world.discs.push_back({person, 0.2});
    World2D seen_world = world;
    seen_world.discs.push_back({target, 0.2});
    const VelocityCommand c = follower.step(seen(target, robot), robot.odom(), scanOf(seen_world, robot), kDt);
    if (follower.modeName() == "yielding") m.yielded = true;
    robot.apply(c);
    if (world.touches(robot.x, robot.y, robot.yaw)) {
      m.touched = true;
      if (c.v_mps > 0.05) m.drove_into = true;
    }
    const double d = (person - robot.position()).norm();
    if (d < m.nearest_m) {
      m.nearest_m = d;
      m.person_R_at_nearest = Eigen::Rotation2Dd(-robot.yaw) * (person - robot.position());
    }
  }
  return m;
}

TEST(ScanPeople, TracksSomeoneWalkingWithTheirVelocityAndLeavesAWallOut) {
  ScanPeople people;
  const Eigen::Vector2d v(1.0, 0.5);
  for (int k = 0; k <= 15; ++k) {
    const double t = k * kDt;
    World2D w;
    w.walls.push_back({{-3, 2}, {6, 2}});
    w.discs.push_back({Eigen::Vector2d(1, -1) + v * t, 0.15});  // walking
    w.discs.push_back({{3, -1}, 0.15});                           // standing
    Robot robot;
    robot.t = t;
    const PlanarScan scan = scanOf(w, robot);
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i)
      if (scan.hit(i)) points.push_back(scan.point_R(i));
    people.update(t, points, Eigen::Vector2d::Zero());
  }
  ASSERT_EQ(people.people().size(), 2u) << "the two people and not the wall";
  int walking = 0;
  for (const auto& p : people.people()) {
    if (p.moving) {
      ++walking;
      EXPECT_NEAR(p.v_O.x(), v.x(), 0.1);
      EXPECT_NEAR(p.v_O.y(), v.y(), 0.1);
    } else {
      EXPECT_LT(p.v_O.norm(), 0.1);
    }
  }
  EXPECT_EQ(walking, 1);
}

TEST(TimeToCollision, HeadOnPassingBesideAndWalkingAway) {
  // 4 m apart, closing at 2 m/s, radii summing to 1 m: they touch after 1.5 s.
  EXPECT_NEAR(timeToCollision({0, 0}, {1, 0}, {4, 0}, {-1, 0}, 1.0), 1.5, 1e-12);
  EXPECT_EQ(timeToCollision({0, 0}, {1, 0}, {4, 1.2}, {-1, 0}, 1.0), kInf) << "passing beside";
  EXPECT_EQ(timeToCollision({0, 0}, {1, 0}, {2, 0}, {1.5, 0}, 1.0), kInf) << "walking away";
  EXPECT_EQ(timeToCollision({0, 0}, {0, 0}, {0.5, 0}, {1, 0}, 1.0), kInf) << "overlapping, parting";
  EXPECT_EQ(timeToCollision({0, 0}, {1, 0}, {0.5, 0}, {0, 0}, 1.0), 0.0) << "overlapping, closing";
}

TEST(PathFollower, GoesOnPastSomeoneWalkingBesideOrAwayButYieldsToSomeoneCrossing) {
  // Passing beside, the other way, 0.75 m to the side (its near side 0.55 m off the path: inside
  // the 0.6 m corridor that a rule on moving returns near the path would yield for).
  {
    PathFollower follower{PathFollowerParams{}};
    const Meeting m = meet(follower, {12, 0}, {7, 0.75}, {-1.0, 0}, 8);
    EXPECT_FALSE(m.yielded) << "yielded to someone passing beside";
    EXPECT_FALSE(m.touched);
    EXPECT_GT(m.robot.x, 8.5) << "it went on";
  }
  // Walking away along the path, faster than the robot may drive.
  {
    PathFollower follower{PathFollowerParams{}};
    const Meeting m = meet(follower, {12, 0}, {1.2, 0}, {1.4, 0}, 5);
    EXPECT_FALSE(m.yielded) << "yielded to someone walking away";
    EXPECT_GT(m.robot.x, 3.5);
  }
  // Crossing the path ahead: yields, and lets them pass.
  {
    PathFollower follower{PathFollowerParams{}};
    const Meeting m = meet(follower, {12, 0}, {4, -3}, {0, 1.0}, 10);
    EXPECT_TRUE(m.yielded);
    EXPECT_FALSE(m.touched);
    EXPECT_GT(m.nearest_m, 0.66) << "it kept a body's width more than the footprint";
  }
}

TEST(PathFollower, PassesSomeoneOncomingOnTheRight) {
  // Someone walking straight at the robot, up to 0.1 m to its right: the shorter way round is
  // left, but the convention (and the people's own social force) is to keep right. This one does
  // not step aside (scripted): the robot never drives into them.
  for (const double offset : {-0.1, 0.0, 0.1}) {
    PathFollower follower{PathFollowerParams{}};
    const Meeting m = meet(follower, {14, 0}, {9, offset}, {-0.7, 0}, 12);
    EXPECT_FALSE(m.drove_into) << "offset " << offset;
    EXPECT_GT(m.person_R_at_nearest.y(), 0.1) << "offset " << offset << ": it kept right (the person passed on its left)";
    EXPECT_GT(m.robot.x, 9) << "offset " << offset << ": it went on";
  }
  // Without the convention it takes the shorter way, left.
  PathFollowerParams p;
  p.pass_right_weight = 0;
  PathFollower no_convention{p};
  EXPECT_LT(meet(no_convention, {14, 0}, {9, -0.1}, {-0.7, 0}, 12).person_R_at_nearest.y(), 0);
}

TEST(PathFollower, CreepsRoundSomeoneStandingInItsWayAfterAFreeze) {
  // Someone stands on the path 3 m ahead, the target 3 m beyond them: the planner stops short,
  // wanting to go through; after freeze_s it creeps on, turning to the side with room.
  PathFollowerParams p;
  PathFollower follower{p};
  const Meeting m = meet(follower, {6, 0}, {3, 0}, {0, 0}, 20);
  EXPECT_FALSE(m.touched);
  EXPECT_GT(m.robot.x, 3.5) << "it got round them";
  EXPECT_GT(m.nearest_m, 0.55);
  p.freeze_s = 1e9;  // never escape: it stays stuck in front of them
  PathFollower stuck{p};
  EXPECT_LT(meet(stuck, {6, 0}, {3, 0}, {0, 0}, 20).robot.x, 3.0);
}

TEST(PathFollower, FollowsInTheOpenAsTheFollowerDoes) {
  const Walk walk{{{2, 0}, {14, 0}}, 1.0, 1.0};
  PathFollower ours{PathFollowerParams{}};
  Follower plain{FollowerParams{}};
  Robot a, b;
  double worst = 0;
  for (double t = 0; t < 12; t += kDt) {
    const Eigen::Vector2d target = walk.at(t);
    World2D seen_world;
    seen_world.discs.push_back({target, 0.2});
    a.apply(ours.step(seen(target, a), a.odom(), scanOf(seen_world, a), kDt));
    b.apply(plain.step(seen(target, b), b.odom(), kDt));
    if (t > 4) {
      worst = std::max(worst, std::abs((target - a.position()).norm() - (target - b.position()).norm()));
      EXPECT_NEAR((target - a.position()).norm(), 1.5, 0.5) << "t = " << t;
    }
  }
  EXPECT_LT(worst, 0.1);
  EXPECT_EQ(ours.modeName(), "following");
}

// A tracker's estimates scatter about the target; the crumbs laid at them zigzag, and a path
// through them is longer than the way there: in the open it is not followed, so the robot keeps
// follow distance as the Follower does instead of closing in.
// The Follower with a scan steers with the local planner (control/local_planner.h). In the
// generated hallway scenes the target walks past the hallway's pillar on one side and then on
// across in front of it: the straight line from a robot 1.5 m behind cuts the pillar's corner.
TEST(Follower, WithAScanSteersRoundAPillarCornerItsStraightLineCuts) {
  World2D w;  // a 0.8 m square pillar, x in [3.6, 4.4], y in [-0.4, 0.4]
  w.walls.push_back({{3.6, -0.4}, {4.4, -0.4}});
  w.walls.push_back({{4.4, -0.4}, {4.4, 0.4}});
  w.walls.push_back({{4.4, 0.4}, {3.6, 0.4}});
  w.walls.push_back({{3.6, 0.4}, {3.6, -0.4}});
  const Walk walk{{{1.5, -0.9}, {4.6, -0.9}, {7.5, 1.2}, {10, 1.2}}, 0.9, 1.0};
  Follower blind{FollowerParams{}};
  EXPECT_TRUE(follow(blind, w, walk, 14, false).touched) << "the straight line does not cut the corner";
  Follower with_scan{FollowerParams{}};
  const Outcome out = follow(with_scan, w, walk, 14);
  EXPECT_FALSE(out.touched);
  EXPECT_LT(out.final_distance_m, 2.0) << "it fell behind";
  EXPECT_GT(out.final_distance_m, 1.0);
}

// In the open the scan changes nothing: the same commands as without it.
TEST(Follower, WithAScanInTheOpenCommandsWhatItDoesWithout) {
  const Walk walk{{{1.5, 0}, {6, 0}, {6, 4}}, 1.0, 1.0};
  Follower a{FollowerParams{}}, b{FollowerParams{}};
  const Outcome with_scan = follow(a, World2D{}, walk, 12);
  const Outcome without = follow(b, World2D{}, walk, 12, false);
  EXPECT_NEAR(with_scan.robot.x, without.robot.x, 1e-9);
  EXPECT_NEAR(with_scan.robot.y, without.robot.y, 1e-9);
  EXPECT_NEAR(with_scan.robot.yaw, without.robot.yaw, 1e-9);
}

TEST(PathFollower, KeepsFollowDistanceInTheOpenWhenTheEstimatesScatter) {
  const Walk walk{{{2, 0}, {9, 3}, {16, 0}}, 1.0, 1.0};
  PathFollower ours{PathFollowerParams{}};
  Follower plain{FollowerParams{}};
  Robot a, b;
  double sum_a = 0, sum_b = 0;
  int n = 0, k = 0;
  for (double t = 0; t < 16; t += kDt, ++k) {
    const Eigen::Vector2d target = walk.at(t);
    const Eigen::Vector2d scatter(0.15 * ((k * 7) % 5 - 2) / 2.0, 0.2 * ((k * 3) % 4 - 1.5) / 1.5);
    World2D seen_world;
    seen_world.discs.push_back({target, 0.2});
    a.apply(ours.step(seen(target + scatter, a), a.odom(), scanOf(seen_world, a), kDt));
    b.apply(plain.step(seen(target + scatter, b), b.odom(), kDt));
    if (t > 5) {
      sum_a += (target - a.position()).norm();
      sum_b += (target - b.position()).norm();
      ++n;
    }
  }
  EXPECT_NEAR(sum_a / n, sum_b / n, 0.1) << "path follower " << sum_a / n << " m, follower " << sum_b / n << " m";
}

// The robot waits 1.6 m in front of a pillar while the target, at follow distance, walks across
// 0.8 m behind it: the scan has no straight way to the target, but the target is seen (here
// throughout, as a camera above the pillar's line would) and no farther than follow distance until
// it is past the pillar, so the robot does not drive up to the pillar and keeps facing the target
// instead of turning to the way round.
TEST(PathFollower, FacesASeenTargetCrossingBehindAPillarInsteadOfTheWayRound) {
  World2D w;
  w.discs.push_back({{1.6, 0}, 0.3});
  const Walk walk{{{2.4, 1.4}, {2.4, -2.0}}, 0.7, 1.0};
  PathFollowerParams p;
  p.follower.follow_distance_m = (walk.points[0] - Eigen::Vector2d(0, 0)).norm();
  PathFollower follower{p};
  Robot robot;
  robot.yaw = std::atan2(walk.points[0].y(), walk.points[0].x());
  double worst_off_rad = 0, nearest_pillar_m = kInf;
  for (double t = 0; t < 5.5; t += kDt) {
    const Eigen::Vector2d target = walk.at(t);
    World2D seen_world = w;
    seen_world.discs.push_back({target, 0.2});
    robot.apply(follower.step(seen(target, robot), robot.odom(), scanOf(seen_world, robot), kDt));
    const Eigen::Vector2d r = target - robot.position();
    worst_off_rad = std::max(worst_off_rad, std::abs(std::remainder(std::atan2(r.y(), r.x()) - robot.yaw, 2 * std::numbers::pi)));
    nearest_pillar_m = std::min(nearest_pillar_m, (w.discs[0].c - robot.position()).norm());
  }
  // 0.5 rad: inside a 640 x 480 camera's half field of view at fovy 60 degrees (0.66 rad).
  EXPECT_LT(worst_off_rad, 0.5) << "the target left the view";
  EXPECT_GT(nearest_pillar_m, 1.3) << "the robot drove up to the pillar";
}

// The Follower's search (control/target_search.h): a target lost standing is most likely hidden
// where it stood, so the robot sweeps either side of its last bearing until the timeout. (It
// used to turn to that bearing once and stand: in the generated occlusion_pillar_hall_9, train,
// the target came out from behind the pillar 1 rad to the right and was never seen again.)
TEST(PathFollower, LooksForATargetLostStandingToAndFroAboutItsLastBearing) {
  PathFollowerParams p;
  PathFollower follower{p};
  Robot robot;
  const Eigen::Vector2d target(4, 2);
  for (int k = 0; k < 10 * 15; ++k) robot.apply(follower.step(seen(target, robot), robot.odom(), PlanarScan{}, kDt));
  const double last_bearing = std::atan2(target.y() - robot.y, target.x() - robot.x);
  double lowest = 0, highest = 0;
  for (int k = 0; k * kDt < p.follower.lost_timeout_s; ++k) {
    robot.apply(follower.step(TargetInRobot{}, robot.odom(), PlanarScan{}, kDt));
    const double off = std::remainder(robot.yaw - last_bearing, 2 * std::numbers::pi);
    lowest = std::min(lowest, off);
    highest = std::max(highest, off);
  }
  // 0.6 rad either side, and what the turn-rate change limit adds at each reversal.
  EXPECT_LT(highest, 0.7);
  EXPECT_GT(lowest, -0.7);
  EXPECT_GT(highest, 0.5) << "never looked to the left of where it stood";
  EXPECT_LT(lowest, -0.5) << "never looked to the right of where it stood";
}

TEST(PathFollower, PrunesCrumbsItHasPassed) {
  const Walk walk{{{2, 0}, {10, 0}}, 1.0, 0.5};
  PathFollower follower{PathFollowerParams{}};
  const Outcome out = follow(follower, World2D{}, walk, 10);
  ASSERT_FALSE(follower.crumbs().empty());
  for (const auto& c : follower.crumbs()) EXPECT_GT(c.x(), out.robot.x) << "a crumb behind the robot was kept";
}

TEST(PathFollower, RejectsBadParameters) {
  PathFollowerParams p;
  p.horizon_s = 0;
  p.v_samples = 1;
  try {
    PathFollower f{p};
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("horizon_s"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("v_samples"), std::string::npos);
  }
}

}  // namespace
}  // namespace followsim
