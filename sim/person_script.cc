#include "sim/person_script.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace followsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

}  // namespace

double strideLength(double height_m, double speed_mps) {
  const double v = std::clamp(speed_mps, 0.2, 2.2);
  return 0.82 * height_m * std::sqrt(v / 1.3);
}

PersonScript::PersonScript(const PersonConfig& config) {
  const auto fail = [&](size_t step, const std::string& what) {
    throw std::invalid_argument("person '" + config.id + "' path step " + std::to_string(step + 1) +
                                ": " + what);
  };
  if (!(config.height_m > 0) || !std::isfinite(config.height_m))
    throw std::invalid_argument("person '" + config.id + "': height must be positive");
  if (!config.start.allFinite() || !std::isfinite(config.start_heading_rad))
    throw std::invalid_argument("person '" + config.id + "': start must be finite");

  Eigen::Vector2d p = config.start;
  double heading = config.start_heading_rad;
  if (!config.has_start_heading) {
    heading = 0;
    for (const auto& step : config.path) {
      if (const auto* walk = std::get_if<WalkTo>(&step);
          walk && (walk->to - config.start).norm() > 1e-9) {
        const Eigen::Vector2d d = walk->to - config.start;
        heading = std::atan2(d.y(), d.x());
        break;
      }
    }
  }
  double t = 0;
  double phase = 0;
  bool moving = false;  // the previous segment ended at walking speed

  const auto stand = [&](double duration_s) {
    Segment s;
    s.kind = Segment::Kind::kStand;
    s.t0_s = t;
    s.t1_s = t + duration_s;
    s.p0 = s.p1 = p;
    s.heading0_rad = s.heading1_rad = heading;
    s.phase0 = phase;
    segments_.push_back(s);
    t = s.t1_s;
  };
  const auto turn = [&](double angle_rad, double rate_radps) {
    Segment s;
    s.kind = Segment::Kind::kTurn;
    s.t0_s = t;
    s.t1_s = t + std::abs(angle_rad) / rate_radps;
    s.p0 = s.p1 = p;
    s.heading0_rad = heading;
    s.heading1_rad = heading + angle_rad;
    s.phase0 = phase;
    segments_.push_back(s);
    t = s.t1_s;
    heading = wrapAngle(s.heading1_rad);
  };

  for (size_t i = 0; i < config.path.size(); ++i) {
    std::visit(
        [&](const auto& step) {
          using T = std::decay_t<decltype(step)>;
          if constexpr (std::is_same_v<T, WalkTo>) {
            if (!step.to.allFinite()) fail(i, "walk target must be finite");
            if (!(step.speed_mps > 0) || !std::isfinite(step.speed_mps))
              fail(i, "walking speed must be positive");
            const Eigen::Vector2d d = step.to - p;
            const double length = d.norm();
            if (length < 1e-9) return;
            double dh = wrapAngle(std::atan2(d.y(), d.x()) - heading);
            if (std::abs(dh) > kTurnInPlaceAboveRad) {
              turn(dh, kTurnInPlaceRateRadps);
              dh = 0;
              moving = false;
            }
            // Walk on through the waypoint, without stopping, when the next step is a walk that
            // turns no more than kTurnInPlaceAboveRad and both segments are long enough to ramp.
            const bool long_enough = length >= step.speed_mps * kSpeedRampS;
            bool carry_on = false;
            if (i + 1 < config.path.size()) {
              if (const auto* next = std::get_if<WalkTo>(&config.path[i + 1])) {
                const Eigen::Vector2d dn = next->to - step.to;
                const double turn_next =
                    wrapAngle(std::atan2(dn.y(), dn.x()) - std::atan2(d.y(), d.x()));
                carry_on = long_enough && next->speed_mps > 0 &&
                           dn.norm() >= next->speed_mps * kSpeedRampS &&
                           std::abs(turn_next) <= kTurnInPlaceAboveRad;
              }
            }
            if (!long_enough) moving = false;
            // Trapezoidal speed profile; a triangle when the segment is too short to reach speed.
            const double accel = step.speed_mps / kSpeedRampS;
            Segment s;
            s.kind = Segment::Kind::kWalk;
            s.p0 = p;
            s.p1 = step.to;
            s.heading0_rad = heading;
            s.heading1_rad = heading + dh;
            s.phase0 = phase;
            s.length_m = length;
            s.stride_m = strideLength(config.height_m, step.speed_mps);
            if (long_enough) {
              s.peak_speed_mps = step.speed_mps;
              s.ramp_in_s = moving ? 0 : kSpeedRampS;
              s.ramp_out_s = carry_on ? 0 : kSpeedRampS;
            } else {
              s.peak_speed_mps = std::sqrt(length * accel);
              s.ramp_in_s = s.ramp_out_s = s.peak_speed_mps / accel;
            }
            const double cruise_m =
                length - 0.5 * s.peak_speed_mps * (s.ramp_in_s + s.ramp_out_s);
            s.t0_s = t;
            s.t1_s = t + s.ramp_in_s + s.ramp_out_s + cruise_m / s.peak_speed_mps;
            segments_.push_back(s);
            t = s.t1_s;
            p = step.to;
            heading = wrapAngle(s.heading1_rad);
            phase += length / s.stride_m;
            moving = carry_on;
          } else if constexpr (std::is_same_v<T, Wait>) {
            if (!(step.duration_s >= 0) || !std::isfinite(step.duration_s))
              fail(i, "wait duration must be non-negative");
            stand(step.duration_s);
          } else if constexpr (std::is_same_v<T, WaitUntil>) {
            if (!std::isfinite(step.time_s)) fail(i, "wait_until time must be finite");
            stand(std::max(0.0, step.time_s - t));
          } else if constexpr (std::is_same_v<T, Turn>) {
            if (!std::isfinite(step.angle_rad)) fail(i, "turn angle must be finite");
            if (!(step.rate_radps > 0) || !std::isfinite(step.rate_radps))
              fail(i, "turn rate must be positive");
            turn(step.angle_rad, step.rate_radps);
          } else if constexpr (std::is_same_v<T, Squat>) {
            if (!(step.duration_s >= 0) || !std::isfinite(step.duration_s))
              fail(i, "squat duration must be non-negative");
            stand(step.duration_s);
            segments_.back().kind = Segment::Kind::kSquat;
          }
        },
        config.path[i]);
  }
  final_.position = p;
  final_.heading_rad = heading;
  final_.gait_phase = phase;
}

double PersonScript::endTime() const { return segments_.empty() ? 0 : segments_.back().t1_s; }

PersonState PersonScript::at(double t_s) const {
  if (segments_.empty() || !(t_s < segments_.back().t1_s)) return final_;
  t_s = std::max(t_s, 0.0);
  // First segment that ends after t_s; zero-length segments are skipped by the strict compare.
  const auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                                   [](double t, const Segment& s) { return t < s.t1_s; });
  const Segment& s = *it;
  const double tau = t_s - s.t0_s;
  const double duration = s.t1_s - s.t0_s;

  PersonState out;
  out.position = s.p0;
  out.heading_rad = s.heading0_rad;
  out.gait_phase = s.phase0;
  switch (s.kind) {
    case Segment::Kind::kStand:
      break;
    case Segment::Kind::kSquat: {
      // Down over the first 35 % of the time, hold, up over the last 35 %.
      const double u = tau / duration;
      out.squat = u < 0.35 ? smoothstep(u / 0.35) : u < 0.65 ? 1.0 : smoothstep((1 - u) / 0.35);
      break;
    }
    case Segment::Kind::kTurn:
      out.heading_rad = s.heading0_rad + (s.heading1_rad - s.heading0_rad) * (tau / duration);
      break;
    case Segment::Kind::kWalk: {
      const double v = s.peak_speed_mps;
      double dist, speed;
      if (tau < s.ramp_in_s) {
        speed = v * tau / s.ramp_in_s;
        dist = 0.5 * speed * tau;
      } else if (tau < duration - s.ramp_out_s) {
        speed = v;
        dist = 0.5 * v * s.ramp_in_s + v * (tau - s.ramp_in_s);
      } else {
        const double left = std::max(0.0, duration - tau);
        speed = v * left / s.ramp_out_s;
        dist = s.length_m - 0.5 * speed * left;
      }
      dist = std::clamp(dist, 0.0, s.length_m);
      out.position = s.p0 + (s.p1 - s.p0) * (dist / s.length_m);
      out.speed_mps = speed;
      out.gait_phase = s.phase0 + dist / s.stride_m;
      out.heading_rad = s.heading0_rad +
                        (s.heading1_rad - s.heading0_rad) * smoothstep(tau / kHeadingBlendS);
      break;
    }
  }
  out.heading_rad = wrapAngle(out.heading_rad);
  return out;
}

}  // namespace followsim
