#pragma once
// A person's scripted motion as a pure function of time: where the person stands, which way it
// faces, how fast it walks and where it is in its gait cycle. No MuJoCo here; sim/person_model.h
// turns a PersonState into body-part poses.

#include <Eigen/Core>
#include <vector>

#include "sim/scene_config.h"

namespace followsim {

// What the body model needs to pose a person at one instant.
struct PersonState {
  // World x, y (metres) of the pelvis projected on the floor. During a squat the feet stay here
  // and the pelvis moves back over the heels (see posePerson).
  Eigen::Vector2d position{0, 0};
  double heading_rad = 0;  // facing direction, world frame, counter-clockwise from +x
  double speed_mps = 0;    // current walking speed along the path (0 when turning in place)
  // Gait cycle count (one cycle = one stride = a left and a right step); advances with the distance
  // walked divided by strideLength(). The left heel strikes at whole numbers.
  double gait_phase = 0;
  double squat = 0;  // 0 standing upright .. 1 fully down
};

// Stride length (metres per gait cycle) of a person of height_m walking at speed_mps: 0.82 of the
// height at 1.3 m/s (a step of 0.41 height, about 109 steps/min for 1.75 m), scaling with the
// square root of speed, as cadence and step length both grow with speed.
double strideLength(double height_m, double speed_mps);

// Executes a PersonConfig's path. Segments are precomputed at construction, so at() is cheap and
// depends on t_s only. WalkTo turns in place first (at kTurnInPlaceRateRadps) when the heading
// change exceeds kTurnInPlaceAboveRad, else turns while walking (heading blended over
// kHeadingBlendS). The position runs along the straight segment; speed ramps linearly from and to
// rest over kSpeedRampS, and a person walks through a waypoint without stopping when the next step
// is a walk turning by no more than kTurnInPlaceAboveRad. After the path the person stands still.
class PersonScript {
 public:
  static constexpr double kTurnInPlaceRateRadps = 3.0;
  static constexpr double kTurnInPlaceAboveRad = 0.5236;  // 30 degrees
  static constexpr double kHeadingBlendS = 0.3;  // heading blend at the start of a walk
  static constexpr double kSpeedRampS = 0.3;     // accelerating from and decelerating to rest

  // Throws std::invalid_argument (naming the person and step) for a non-positive walking speed or
  // turn rate, a negative duration, a non-positive height, or a non-finite value.
  explicit PersonScript(const PersonConfig& config);

  // The state at simulation time t_s; before 0 the start state, after endTime() the final one.
  PersonState at(double t_s) const;
  // Time (s) at which the last path step ends; 0 for an empty path.
  double endTime() const;

 private:
  struct Segment {
    enum class Kind { kStand, kTurn, kWalk, kSquat } kind = Kind::kStand;
    double t0_s = 0, t1_s = 0;
    Eigen::Vector2d p0{0, 0}, p1{0, 0};
    double heading0_rad = 0, heading1_rad = 0;
    double phase0 = 0;
    double length_m = 0, peak_speed_mps = 0, stride_m = 1;
    double ramp_in_s = 0, ramp_out_s = 0;  // 0 where the walk carries on at speed
  };

  std::vector<Segment> segments_;
  PersonState final_;
};

}  // namespace followsim
