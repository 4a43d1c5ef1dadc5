#include "control/follower.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace followsim {
namespace {

constexpr double kDt = 1.0 / 15.0;  // the default camera and control rate
constexpr double kPi = std::numbers::pi;

// A differential-drive base that does exactly what it is told; its pose is the odometry.
struct Unicycle {
  double x = 0, y = 0, yaw = 0;
  VelocityCommand last;

  void apply(const VelocityCommand& c, double dt) {
    x += c.v_mps * std::cos(yaw) * dt;
    y += c.v_mps * std::sin(yaw) * dt;
    yaw += c.omega_radps * dt;
    last = c;
  }
  Odometry odom() const {
    Odometry o;
    o.x_m = x;
    o.y_m = y;
    o.yaw_rad = yaw;
    o.v_mps = last.v_mps;
    o.omega_radps = last.omega_radps;
    return o;
  }
  Eigen::Vector2d position() const { return {x, y}; }
};

// The target as a perfect tracker would report it, given its position in the odometry frame.
TargetInRobot seen(const Eigen::Vector2d& p_OT, const Unicycle& robot) {
  TargetInRobot t;
  t.seen = true;
  t.has_position = true;
  t.state = TrackState::kTracking;
  t.confidence = 1;
  t.p_RT = Eigen::Rotation2Dd(-robot.yaw) * (p_OT - robot.position());
  return t;
}

TargetInRobot unseen() { return {}; }

double bearingTo(const Eigen::Vector2d& p_OT, const Unicycle& robot) {
  const Eigen::Vector2d r = Eigen::Rotation2Dd(-robot.yaw) * (p_OT - robot.position());
  return std::atan2(r.y(), r.x());
}

double wrap(double a) { return std::remainder(a, 2 * kPi); }

// Records every command and checks the limits on each step.
struct LimitChecker {
  FollowerParams p;
  VelocityCommand prev;
  int steps = 0;
  void check(const VelocityCommand& c) {
    constexpr double eps = 1e-9;
    EXPECT_LE(c.v_mps, p.max_speed_mps + eps) << "step " << steps;
    EXPECT_GE(c.v_mps, -p.max_reverse_mps - eps) << "step " << steps;
    EXPECT_LE(std::abs(c.omega_radps), p.max_omega_radps + eps) << "step " << steps;
    EXPECT_LE(std::abs(c.v_mps - prev.v_mps), p.max_accel_mps2 * kDt + eps) << "step " << steps;
    EXPECT_LE(std::abs(c.omega_radps - prev.omega_radps), p.max_alpha_radps2 * kDt + eps)
        << "step " << steps;
    prev = c;
    ++steps;
  }
};

void expectSteadyFollowing(const Eigen::Vector2d& start, double heading) {
  const FollowerParams p;
  Follower follower(p);
  Unicycle robot;
  const Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
  const double speed = 1.0;
  double worst = 0;
  for (int k = 0; k < 30 * 15; ++k) {
    const double t = k * kDt;
    const Eigen::Vector2d target = start + speed * t * dir;
    const auto cmd = follower.step(seen(target, robot), robot.odom(), kDt);
    EXPECT_EQ(follower.mode(), FollowerMode::kFollowing);
    robot.apply(cmd, kDt);
    if (t > 15.0) {
      const double d = (start + speed * (t + kDt) * dir - robot.position()).norm();
      worst = std::max(worst, std::abs(d - p.follow_distance_m));
    }
  }
  EXPECT_LT(worst, 0.15) << "worst distance error over the last 15 s";
}

TEST(Follower, HoldsFollowDistanceBehindTargetWalkingStraight) {
  expectSteadyFollowing({2.0, 0.0}, 0.0);
}

TEST(Follower, HoldsFollowDistanceBehindTargetWalkingAcross) {
  // Starts off to the side and walks at an angle to the robot's heading.
  expectSteadyFollowing({2.0, 1.0}, 0.6);
}

TEST(Follower, NeverExceedsSpeedAccelerationOrTurnRateLimits) {
  const FollowerParams p;
  Follower follower(p);
  LimitChecker limits{p};
  Unicycle robot;
  // A target that walks a wide circle, jumps behind the robot, disappears, and comes back:
  // every step change the controller can see.
  for (int k = 0; k < 60 * 15; ++k) {
    const double t = k * kDt;
    Eigen::Vector2d target = Eigen::Vector2d(3, 0) + 3.0 * Eigen::Vector2d(std::sin(t / 3),
                                                                           1 - std::cos(t / 3));
    TargetInRobot obs = seen(target, robot);
    if (t > 20 && t < 21) obs = seen(robot.position() - Eigen::Vector2d(4, 0), robot);
    if (t > 30 && t < 36) obs = unseen();
    // Keep clear of the safety stop, which deliberately overrides the acceleration limit.
    if (obs.has_position) {
      ASSERT_GT(obs.p_RT.norm(), p.slow_distance_m) << "t = " << t;
    }
    const auto cmd = follower.step(obs, robot.odom(), kDt);
    limits.check(cmd);
    robot.apply(cmd, kDt);
  }
}

TEST(Follower, StopsInsideSafetyDistance) {
  const FollowerParams p;
  Follower follower(p);
  Unicycle robot;
  // Get going at full speed behind a target far ahead.
  VelocityCommand cmd;
  for (int k = 0; k < 45; ++k) {
    cmd = follower.step(seen(robot.position() + Eigen::Vector2d(8, 0), robot), robot.odom(), kDt);
    robot.apply(cmd, kDt);
  }
  ASSERT_NEAR(cmd.v_mps, p.max_speed_mps, 1e-9);
  // The target steps in front of the robot, 0.5 m ahead.
  bool reversed = false;
  for (int k = 0; k < 30; ++k) {
    cmd = follower.step(seen(robot.position() + Eigen::Vector2d(0.5, 0), robot), robot.odom(),
                        kDt);
    EXPECT_LE(cmd.v_mps, 0.0) << "step " << k;
    reversed |= cmd.v_mps < 0;
    robot.apply(cmd, kDt);
  }
  EXPECT_TRUE(reversed) << "it should back away from a target that close";
}

TEST(Follower, SlowsDownBetweenSlowAndSafetyDistance) {
  const FollowerParams p;
  Follower follower(p);
  Unicycle robot;
  VelocityCommand cmd;
  for (int k = 0; k < 45; ++k) {
    cmd = follower.step(seen(robot.position() + Eigen::Vector2d(8, 0), robot), robot.odom(), kDt);
    robot.apply(cmd, kDt);
  }
  // Halfway between safety and slow distance: at most half of max speed.
  const double d = 0.5 * (p.safety_distance_m + p.slow_distance_m);
  cmd = follower.step(seen(robot.position() + Eigen::Vector2d(d, 0), robot), robot.odom(), kDt);
  EXPECT_LE(cmd.v_mps, 0.5 * p.max_speed_mps + 1e-9);
}

TEST(Follower, BrakesInTimeWhenAWalkingTargetStopsDead) {
  // The target walks ahead, then stops dead (to squat, to turn round), at every phase of a
  // range error of up to 0.15 m that comes and goes with its gait, as the stereo tracker's does.
  // The target's speed is then a lagging estimate, so only the distance may say how fast the
  // robot can go. At the default follow distance the robot stops by slow_distance_m; at a
  // longer one, stop_short_m inside it (and so inside the ±0.5 m band).
  for (const double follow_m : {1.5, 1.8}) {
    FollowerParams p;
    p.follow_distance_m = follow_m;
    constexpr double kRangeError = 0.15;
    double nearest = std::numeric_limits<double>::infinity();
    for (const double speed : {0.9, 1.1}) {
      for (double stop_at_s = 10.0; stop_at_s < 11.3; stop_at_s += 0.2) {
        Follower follower(p);
        Unicycle robot;
        for (int k = 0; k < 16 * 15; ++k) {
          const double t = k * kDt;
          const Eigen::Vector2d target(p.follow_distance_m + speed * std::min(t, stop_at_s), 0.0);
          const Eigen::Vector2d reported = target + Eigen::Vector2d(kRangeError * std::sin(2 * kPi * 0.7 * t), 0);
          robot.apply(follower.step(seen(reported, robot), robot.odom(), kDt), kDt);
          if (t >= stop_at_s) nearest = std::min(nearest, (target - robot.position()).norm());
        }
      }
    }
    // Short of where it should stop by no more than the range error and a step's travel.
    // Without the cap (braking allowed for the target walking on) the robot came to 0.81 m at
    // the default follow distance.
    const double stop_at_m = std::max(p.slow_distance_m, follow_m - p.stop_short_m);
    EXPECT_GT(nearest, stop_at_m - kRangeError - p.max_speed_mps * kDt) << "follow distance " << follow_m;
  }
}

TEST(Follower, TurnsLeftBeforeDrivingToTargetAtRightAngle) {
  const FollowerParams p;
  Follower follower(p);
  Unicycle robot;
  const Eigen::Vector2d target(0, 3);  // 90 degrees to the left, 3 m away
  auto cmd = follower.step(seen(target, robot), robot.odom(), kDt);
  EXPECT_GT(cmd.omega_radps, 0.0);
  EXPECT_LT(std::abs(cmd.v_mps), 0.05);
  robot.apply(cmd, kDt);
  for (int k = 0; k < 10 * 15; ++k) {
    const double bearing = bearingTo(target, robot);
    cmd = follower.step(seen(target, robot), robot.odom(), kDt);
    // No more forward speed than the bearing allows (cos of the bearing).
    EXPECT_LE(cmd.v_mps, p.max_speed_mps * std::max(0.0, std::cos(bearing)) + 1e-9) << k;
    EXPECT_GE(cmd.omega_radps, -0.05) << "should never turn right, step " << k;
    robot.apply(cmd, kDt);
  }
  EXPECT_NEAR(bearingTo(target, robot), 0.0, 0.05);
  EXPECT_NEAR((target - robot.position()).norm(), p.follow_distance_m, 0.05);
}

TEST(Follower, LostTargetDrivesToLastSeenThenTurnsToItsHeadingThenStops) {
  const FollowerParams p;
  Follower follower(p);
  LimitChecker limits{p};
  Unicycle robot;
  // The target walks ahead along +x, turns left to walk along +y, then vanishes.
  auto targetAt = [](double t) -> Eigen::Vector2d {
    if (t < 6.0) return {2.0 + t, 0.0};
    return {8.0, t - 6.0};
  };
  const int seen_steps = static_cast<int>(7.2 * 15);
  Eigen::Vector2d last_seen;
  for (int k = 0; k < seen_steps; ++k) {
    last_seen = targetAt(k * kDt);
    const auto cmd = follower.step(seen(last_seen, robot), robot.odom(), kDt);
    limits.check(cmd);
    robot.apply(cmd, kDt);
  }
  ASSERT_EQ(follower.mode(), FollowerMode::kFollowing);
  // Seen from the robot the target was up and to the left, well short of straight left.
  ASSERT_LT(wrap(robot.yaw + bearingTo(last_seen, robot)), kPi / 2 - 0.4);

  const double stop_radius = p.last_seen_stop_m;
  const int timeout_steps = static_cast<int>(std::ceil(p.lost_timeout_s / kDt - 1e-9));
  std::vector<FollowerMode> modes;
  double distance_when_turning = -1;
  double sweep_start_yaw = 100;  // yaw when the turn settles and the slow sweep begins
  double previous_distance = 1e9;
  for (int k = 0; k < timeout_steps + 30; ++k) {
    const auto cmd = follower.step(unseen(), robot.odom(), kDt);
    limits.check(cmd);
    const FollowerMode m = follower.mode();
    if (modes.empty() || modes.back() != m) modes.push_back(m);
    const double distance = (last_seen - robot.position()).norm();
    if (m == FollowerMode::kGoingToLastSeen) {
      EXPECT_LE(distance, previous_distance + 1e-9) << "moving away from the last-seen point";
      previous_distance = distance;
    }
    if (m == FollowerMode::kTurningToHeading) {
      if (distance_when_turning < 0) distance_when_turning = distance;
      if (sweep_start_yaw > 10 &&
          std::abs(std::abs(cmd.omega_radps) - p.search_turn_rate_radps) < 1e-9)
        sweep_start_yaw = robot.yaw;
    }
    // The loss starts on step 0, so step timeout_steps is the first one lost_timeout_s later.
    if (k < timeout_steps) {
      EXPECT_NE(m, FollowerMode::kStopped) << "stopped early, step " << k;
    } else {
      EXPECT_EQ(m, FollowerMode::kStopped) << "step " << k;
    }
    robot.apply(cmd, kDt);
  }
  const std::vector<FollowerMode> expected{FollowerMode::kGoingToLastSeen,
                                           FollowerMode::kTurningToHeading,
                                           FollowerMode::kStopped};
  EXPECT_EQ(modes, expected);
  EXPECT_NEAR(distance_when_turning, stop_radius, 0.1);
  // It faced the way the target was walking (+y) before sweeping, not where it last saw it.
  EXPECT_NEAR(wrap(sweep_start_yaw - kPi / 2), 0.0, 0.2) << "sweep began at yaw " << sweep_start_yaw;
  EXPECT_EQ(robot.last.v_mps, 0.0);
  EXPECT_EQ(robot.last.omega_radps, 0.0);
  // Stopped where it reached, short of the last-seen point.
  EXPECT_NEAR((last_seen - robot.position()).norm(), stop_radius, 0.1);
}

TEST(Follower, LostStandingTargetIsLookedForAlongItsLastBearingThenToAndFroAboutIt) {
  // A target standing still that vanishes is most likely hidden where it stood: the search
  // faces its last bearing, then sweeps either side of it, and does not turn away for good.
  const FollowerParams p;
  Follower follower(p);
  Unicycle robot;
  const Eigen::Vector2d target(4, 2);
  for (int k = 0; k < 10 * 15; ++k)
    robot.apply(follower.step(seen(target, robot), robot.odom(), kDt), kDt);
  const double last_bearing = std::atan2(target.y() - robot.y, target.x() - robot.x);
  double sweep_start_yaw = 100;
  double lowest = 0, highest = 0;
  for (int k = 0; k * kDt < p.lost_timeout_s; ++k) {
    const auto cmd = follower.step(unseen(), robot.odom(), kDt);
    if (sweep_start_yaw > 10 && follower.mode() == FollowerMode::kTurningToHeading &&
        std::abs(std::abs(cmd.omega_radps) - p.search_turn_rate_radps) < 1e-9)
      sweep_start_yaw = robot.yaw;
    robot.apply(cmd, kDt);
    const double off = wrap(robot.yaw - last_bearing);
    lowest = std::min(lowest, off);
    highest = std::max(highest, off);
  }
  EXPECT_NEAR(wrap(sweep_start_yaw - last_bearing), 0.0, 0.15);
  // 0.6 rad either side, and what the turn-rate change limit adds at each reversal.
  EXPECT_LT(highest, 0.7);
  EXPECT_GT(lowest, -0.7);
  EXPECT_GT(highest, 0.5) << "never looked to the left of where it stood";
  EXPECT_LT(lowest, -0.5) << "never looked to the right of where it stood";
}

// A robot that turns too slowly to keep a target walking back past it loses it on one side,
// close up, where the camera sees too little of a person to place it well. These are what the
// stereo tracker reported in the generated leaving_view_hall_2 (train seed 2) in the last 1.4 s
// before the target, passing on the right, was lost: its bearing in the robot frame drifted
// to the middle and its range fell fast, so a prediction from them passes the robot on the
// left. Seen from the odometry frame the bearing still turned right; the search must too.
TEST(Follower, LooksForATargetLostWalkingPastTheWayItWentRoundTheRobot) {
  struct Input {
    bool seen;
    Eigen::Vector2d p_RT;
    Odometry odom;  // x, y, yaw
  };
  const std::vector<Input> inputs{
      {true, {1.6768, -0.7504}, {4.4528, 0.0011, -0.2403}},
      {true, {1.6793, -0.7884}, {4.4699, -0.0032, -0.2587}},
      {true, {1.6808, -0.8196}, {4.4905, -0.0089, -0.2765}},
      {true, {1.6834, -0.8448}, {4.5153, -0.0161, -0.2944}},
      {true, {1.6808, -0.8512}, {4.5450, -0.0255, -0.3128}},
      {true, {1.6681, -0.8413}, {4.5779, -0.0364, -0.3306}},
      {true, {1.6477, -0.8118}, {4.6146, -0.0494, -0.3484}},
      {true, {1.6114, -0.7808}, {4.6565, -0.0650, -0.3667}},
      {true, {1.5689, -0.7553}, {4.7010, -0.0826, -0.3845}},
      {true, {1.5307, -0.7453}, {4.7444, -0.1006, -0.4029}},
      {true, {1.4666, -0.6867}, {4.7852, -0.1184, -0.4214}},
      {true, {1.3766, -0.5922}, {4.8207, -0.1347, -0.4392}},
      {false, {1.3327, -0.5235}, {4.8518, -0.1497, -0.4571}},
      {true, {1.1860, -0.4576}, {4.8854, -0.1666, -0.4755}},
      {true, {1.0941, -0.4139}, {4.9159, -0.1826, -0.4934}},
      {true, {1.0452, -0.4110}, {4.9423, -0.1971, -0.5112}},
      {true, {1.0168, -0.4056}, {4.9654, -0.2103, -0.5296}},
      {true, {1.0033, -0.4013}, {4.9837, -0.2213, -0.5474}},
      {true, {0.9855, -0.3803}, {4.9982, -0.2303, -0.5652}},
      {true, {0.9668, -0.3703}, {5.0091, -0.2373, -0.5835}},
      {true, {0.9284, -0.3112}, {5.0159, -0.2419, -0.6013}},
      {true, {0.8679, -0.2463}, {5.0191, -0.2441, -0.6191}}};
  FollowerParams p;  // as the generated scene's: a slow turn
  p.follow_distance_m = 1.714;
  p.max_omega_radps = 0.3;
  p.search_turn_rate_radps = 0.3;
  Follower follower(p);
  for (const auto& in : inputs) {
    TargetInRobot t;
    t.has_position = true;
    t.seen = in.seen;
    t.state = in.seen ? TrackState::kTracking : TrackState::kOccluded;
    t.p_RT = in.p_RT;
    follower.step(t, in.odom, kDt);
  }
  ASSERT_EQ(follower.mode(), FollowerMode::kFollowing);
  Unicycle robot;
  robot.x = inputs.back().odom.x_m;
  robot.y = inputs.back().odom.y_m;
  robot.yaw = inputs.back().odom.yaw_rad;
  const double yaw_at_loss = robot.yaw;
  double most_left_rad = 0;
  for (int k = 0; k * kDt < p.lost_timeout_s; ++k) {
    robot.apply(follower.step(unseen(), robot.odom(), kDt), kDt);
    most_left_rad = std::max(most_left_rad, robot.yaw - yaw_at_loss);
  }
  EXPECT_LT(most_left_rad, 0.01) << "turned left, the way the target did not go";
  // Right all the way at the slow turn rate, as far round as the target went: in the scene the
  // robot found it again 1.7 rad to the right of where it lost it.
  EXPECT_LT(robot.yaw - yaw_at_loss, -1.5);
}

// A target that steps up to the robot and is lost there (too close to be seen whole) may
// still stand there: the robot does not drive in to look for it.
TEST(Follower, DoesNotDriveIntoATargetLostCloseUp) {
  const FollowerParams p;
  Follower follower(p);
  Unicycle robot;
  Eigen::Vector2d target(3, 0);
  for (int k = 0; k < 10 * 15; ++k) robot.apply(follower.step(seen(target, robot), robot.odom(), kDt), kDt);
  ASSERT_NEAR((target - robot.position()).norm(), p.follow_distance_m, 0.1);
  // It steps 0.5 m towards the robot in 1 s, then is lost where it stands.
  for (int k = 0; k < 15; ++k) {
    target.x() -= 0.5 / 15;
    robot.apply(follower.step(seen(target, robot), robot.odom(), kDt), kDt);
  }
  const double lost_at = (target - robot.position()).norm();
  ASSERT_LT(lost_at, p.follow_distance_m - 0.2);
  double nearest = lost_at;
  for (int k = 0; k < 5 * 15; ++k) {
    robot.apply(follower.step(unseen(), robot.odom(), kDt), kDt);
    nearest = std::min(nearest, (target - robot.position()).norm());
  }
  EXPECT_GT(nearest, lost_at - 0.05) << "lost at " << lost_at << " m";
  EXPECT_GT(nearest, p.last_seen_stop_m + 0.2);
}

// One walking across the view close up is looked for where it went: the robot drives on to
// last_seen_stop_m short of where it last saw it.
TEST(Follower, DrivesOnAfterATargetLostWalkingAcrossCloseUp) {
  const FollowerParams p;
  Follower follower(p);
  Unicycle robot;
  Eigen::Vector2d target(1.1, -1.0);  // lost straight ahead, walking across
  for (int k = 0; k < 15; ++k) {
    target.y() += 1.0 / 15;
    robot.apply(follower.step(seen(target, robot), robot.odom(), kDt), kDt);
  }
  ASSERT_LT((target - robot.position()).norm(), p.follow_distance_m);
  for (int k = 0; k < 5 * 15; ++k) robot.apply(follower.step(unseen(), robot.odom(), kDt), kDt);
  EXPECT_NEAR((target - robot.position()).norm(), p.last_seen_stop_m, 0.1);
}

TEST(Follower, ReturnsToFollowingWhenTargetReappears) {
  Follower follower{FollowerParams{}};
  Unicycle robot;
  const Eigen::Vector2d target(3, 0);
  for (int k = 0; k < 15; ++k) robot.apply(follower.step(seen(target, robot), robot.odom(), kDt), kDt);
  robot.apply(follower.step(unseen(), robot.odom(), kDt), kDt);
  EXPECT_EQ(follower.mode(), FollowerMode::kGoingToLastSeen);
  follower.step(seen(target, robot), robot.odom(), kDt);
  EXPECT_EQ(follower.mode(), FollowerMode::kFollowing);
}

TEST(Follower, TreatsTrackerPredictionAsNotSeen) {
  Follower follower{FollowerParams{}};
  Unicycle robot;
  for (int k = 0; k < 15; ++k)
    robot.apply(follower.step(seen({3, 0}, robot), robot.odom(), kDt), kDt);
  TargetInRobot coasting = seen({3, 1}, robot);
  coasting.seen = false;
  coasting.state = TrackState::kOccluded;
  follower.step(coasting, robot.odom(), kDt);
  EXPECT_EQ(follower.mode(), FollowerMode::kGoingToLastSeen);
}

TEST(Follower, StaysStoppedWhenTargetNeverSeen) {
  Follower follower{FollowerParams{}};
  for (int k = 0; k < 30; ++k) {
    const auto cmd = follower.step(unseen(), {}, kDt);
    EXPECT_EQ(follower.mode(), FollowerMode::kStopped);
    EXPECT_EQ(cmd.v_mps, 0.0);
    EXPECT_EQ(cmd.omega_radps, 0.0);
  }
}

TEST(Follower, RejectsNonPositiveTimeStep) {
  Follower follower{FollowerParams{}};
  EXPECT_THROW(follower.step(unseen(), {}, 0.0), std::invalid_argument);
  EXPECT_THROW(follower.step(unseen(), {}, -0.1), std::invalid_argument);
}

TEST(Follower, ConstructorThrowsOnInvalidParams) {
  FollowerParams p;
  p.max_speed_mps = 0;
  EXPECT_THROW(Follower{p}, std::invalid_argument);
}

TEST(FollowerParams, DefaultsAreValid) { EXPECT_TRUE(FollowerParams{}.validate().empty()); }

TEST(FollowerParams, ValidateReportsEveryProblemAtOnce) {
  FollowerParams p;
  p.max_speed_mps = -1;
  p.max_alpha_radps2 = 0;
  p.safety_distance_m = 2.0;  // beyond follow_distance_m = 1.5
  p.slow_distance_m = 3.0;    // outside [safety, follow]
  // last_seen_stop_m = 0.75 now lies inside the safety distance
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 5u);
  std::string all;
  for (const auto& line : problems) all += line + "\n";
  for (const char* name : {"max_speed_mps", "max_alpha_radps2", "safety_distance_m",
                           "slow_distance_m", "last_seen_stop_m"})
    EXPECT_NE(all.find(name), std::string::npos) << name << " not reported in:\n" << all;
}

TEST(FollowerMode, ToStringNamesEachMode) {
  EXPECT_EQ(toString(FollowerMode::kFollowing), "following");
  EXPECT_EQ(toString(FollowerMode::kGoingToLastSeen), "going_to_last_seen");
  EXPECT_EQ(toString(FollowerMode::kTurningToHeading), "turning_to_heading");
  EXPECT_EQ(toString(FollowerMode::kStopped), "stopped");
}

}  // namespace
}  // namespace followsim
