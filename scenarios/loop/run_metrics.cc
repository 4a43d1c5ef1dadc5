#include "scenarios/loop/run_metrics.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <optional>

namespace followsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Time from each tick to the next; the last repeats the one before.
std::vector<double> tickDurations(const std::vector<TickRecord>& ticks, double rate_hz) {
  const double nominal = rate_hz > 0 ? 1.0 / rate_hz : 0.0;
  std::vector<double> dt(ticks.size(), nominal);
  for (std::size_t i = 0; i + 1 < ticks.size(); ++i) {
    const double d = ticks[i + 1].t_s - ticks[i].t_s;
    dt[i] = d > 0 ? d : nominal;
  }
  if (ticks.size() >= 2) dt.back() = dt[ticks.size() - 2];
  return dt;
}

const PersonTruth* targetOf(const TickRecord& tick) {
  if (tick.target < 0 || static_cast<std::size_t>(tick.target) >= tick.people.size())
    return nullptr;
  return &tick.people[static_cast<std::size_t>(tick.target)];
}

// How the tracker did at one tick.
struct TickScore {
  bool evaluated = false;
  bool visible = false;
  bool correct = false;
  double centre_error_px = kInf;
  double iou = 0;
};

TickScore score(const TickRecord& tick) {
  TickScore s;
  const PersonTruth* target = targetOf(tick);
  if (!tick.tracker_ran || target == nullptr) return s;
  s.evaluated = true;
  s.visible = target->visible_fraction >= kVisibleFraction;
  if (tick.estimate.seen && target->in_left) {
    s.centre_error_px = centreErrorPx(tick.estimate.box, target->box_left);
    s.iou = boxIoU(tick.estimate.box, target->box_left);
  }
  s.correct = s.visible && s.centre_error_px <= kCorrectCentrePx;
  return s;
}

FollowingMetrics following(const std::vector<TickRecord>& ticks, const ScenarioSpec& spec) {
  FollowingMetrics m;
  const double goal = spec.controller.follow_distance_m;
  double sum = 0, sum_err = 0, sum_abs = 0, sum_sq = 0, min = kInf;
  int within = 0;
  for (const auto& tick : ticks) {
    if (tick.t_s < spec.settle_s || targetOf(tick) == nullptr) continue;
    const double d = tick.target_distance_m, e = d - goal;
    ++m.ticks;
    sum += d;
    sum_err += e;
    sum_abs += std::abs(e);
    sum_sq += e * e;
    min = std::min(min, d);
    if (std::abs(e) <= kBandM) ++within;
    m.final_distance_m = d;
  }
  if (m.ticks == 0) return m;
  const double n = m.ticks;
  m.mean_distance_m = sum / n;
  m.rms_error_m = std::sqrt(sum_sq / n);
  m.mean_distance_error_m = sum_abs / n;
  m.mean_distance_bias_m = sum_err / n;
  m.min_distance_m = min;
  m.within_band_frac = within / n;
  return m;
}

void lossEvents(const std::vector<TickRecord>& ticks, const std::vector<TickScore>& scores,
                const std::vector<double>& dt, TrackingMetrics& m) {
  std::optional<LossEvent> current;
  auto close = [&] {
    if (current) m.losses.push_back(*current);
    current.reset();
  };
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const TickScore& s = scores[i];
    if (!s.visible) continue;
    if (s.correct) {
      close();
      continue;
    }
    ++m.wrong_ticks;
    if (!current) current = LossEvent{ticks[i].t_s, 0, 0};
    ++current->ticks;
    current->duration_s += dt[i];
  }
  close();
  m.loss_events = static_cast<int>(m.losses.size());
  m.total_loss_s = 0;
  m.longest_loss_s = 0;
  for (const auto& e : m.losses) {
    m.total_loss_s += e.duration_s;
    m.longest_loss_s = std::max(m.longest_loss_s, e.duration_s);
  }
}

void reacquisitions(const std::vector<TickRecord>& ticks, const std::vector<TickScore>& scores,
                    TrackingMetrics& m) {
  int occluded_run = 0;
  double run_start = 0;
  bool occluded = false;  // a full occlusion ended and the target has not been visible since
  double occluded_since = 0;
  std::optional<Reacquisition> pending;  // visible again, not yet tracked correctly
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const PersonTruth* target = targetOf(ticks[i]);
    if (target == nullptr) continue;
    const double t = ticks[i].t_s;
    if (target->visible_fraction < kOccludedFraction) {
      if (occluded_run++ == 0) run_start = t;
      if (occluded_run == kOcclusionMinTicks) {
        // A new full occlusion closes a re-acquisition still waiting for its correct tick.
        if (pending) m.reacquisitions.push_back(*pending);
        pending.reset();
        if (!occluded) occluded_since = run_start;
        occluded = true;
      }
    } else {
      occluded_run = 0;
    }
    if (occluded && target->visible_fraction >= kVisibleFraction) {
      pending = Reacquisition{occluded_since, t, false, NAN};
      occluded = false;
    }
    if (pending && scores[i].correct) {
      pending->reacquired = true;
      pending->reacquire_s = t - pending->visible_s;
      m.reacquisitions.push_back(*pending);
      pending.reset();
    }
  }
  if (pending) m.reacquisitions.push_back(*pending);
  if (m.reacquisitions.empty()) return;
  m.reacquire_max_s = 0;
  for (const auto& r : m.reacquisitions) {
    if (!r.reacquired) ++m.reacquire_failures;
    m.reacquire_max_s = std::max(m.reacquire_max_s, r.reacquired ? r.reacquire_s : kInf);
  }
}

// Image-overlap identity switches (tracking.box_id_switches).
int boxIdSwitches(const std::vector<TickRecord>& ticks, const std::vector<TickScore>& scores) {
  int switches = 0, run = 0, run_person = -1;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const TickRecord& tick = ticks[i];
    int best = -1;
    if (scores[i].evaluated && tick.estimate.seen) {
      const double with_target = scores[i].iou;
      double best_iou = kBoxIdSwitchIoU;
      for (std::size_t j = 0; j < tick.people.size(); ++j) {
        const PersonTruth& p = tick.people[j];
        if (static_cast<int>(j) == tick.target || !p.in_left) continue;
        const double o = boxIoU(tick.estimate.box, p.box_left);
        if (o > best_iou && o > with_target) {
          best_iou = o;
          best = static_cast<int>(j);
        }
      }
    }
    if (best >= 0 && best == run_person) {
      ++run;
    } else {
      run_person = best;
      run = best >= 0 ? 1 : 0;
    }
    if (run == kBoxIdSwitchMinTicks) ++switches;
  }
  return switches;
}

// Whose the estimate is at one tick, judged on the ground plane.
enum class OnWhom { kUnknown, kTarget, kAmbiguous, kSomeoneElse };

// kSomeoneElse with `other` the nearest other person when the estimate is nearer them than the
// target by more than the margin; kTarget when no other person is nearer than the target.
OnWhom onWhom(const TickRecord& tick, const TickScore& score, int& other) {
  other = -1;
  if (!score.evaluated || !tick.estimate.seen || !tick.estimate_xy_W) return OnWhom::kUnknown;
  const Eigen::Vector2d& p = *tick.estimate_xy_W;
  const double to_target = (targetOf(tick)->p_W_pelvis.head<2>() - p).norm();
  double nearest = kInf;
  for (std::size_t j = 0; j < tick.people.size(); ++j) {
    if (static_cast<int>(j) == tick.target) continue;
    const double d = (tick.people[j].p_W_pelvis.head<2>() - p).norm();
    if (d < nearest) {
      nearest = d;
      other = static_cast<int>(j);
    }
  }
  if (nearest < to_target - kIdSwitchMarginM) return OnWhom::kSomeoneElse;
  return nearest < to_target ? OnWhom::kAmbiguous : OnWhom::kTarget;
}

// Ground-plane identity switches (tracking.id_switches), as metrics.h defines them.
std::vector<IdSwitch> idSwitches(const std::vector<TickRecord>& ticks,
                                 const std::vector<TickScore>& scores,
                                 const std::vector<double>& dt) {
  // A duration summed from tick lengths may miss kIdSwitchMinS by rounding alone.
  constexpr double kSumToleranceS = 1e-9;
  std::vector<IdSwitch> out;
  IdSwitch current;
  bool open = false;  // an episode is under way in `current`
  auto close = [&] {
    if (open && current.duration_s >= kIdSwitchMinS - kSumToleranceS) out.push_back(current);
    open = false;
  };
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    int other = -1;
    const OnWhom on = onWhom(ticks[i], scores[i], other);
    if (on == OnWhom::kTarget) {
      close();
    } else if (on == OnWhom::kSomeoneElse) {
      if (!open) {
        current = IdSwitch{ticks[i].t_s, 0, ticks[i].people[static_cast<std::size_t>(other)].id};
        open = true;
      }
      current.duration_s += dt[i];
    }
  }
  close();
  return out;
}

void visibleOtbScores(const std::vector<TickScore>& scores, TrackingMetrics& m) {
  std::vector<FrameScore> visible;
  for (const auto& s : scores)
    if (s.visible) visible.push_back({s.centre_error_px, s.iou});
  otbScores(visible, m);
}

TrackingMetrics tracking(const std::vector<TickRecord>& ticks, const std::vector<double>& dt) {
  TrackingMetrics m;
  std::vector<TickScore> scores;
  scores.reserve(ticks.size());
  for (const auto& tick : ticks) {
    scores.push_back(score(tick));
    m.evaluated_ticks += scores.back().evaluated;
    m.visible_ticks += scores.back().visible;
  }
  if (m.visible_ticks > 0) lossEvents(ticks, scores, dt, m);
  reacquisitions(ticks, scores, m);
  m.id_switch_events = idSwitches(ticks, scores, dt);
  m.id_switches = static_cast<int>(m.id_switch_events.size());
  m.box_id_switches = boxIdSwitches(ticks, scores);
  visibleOtbScores(scores, m);
  return m;
}

// Planar position of the robot base, world frame.
Eigen::Vector2d robotXy(const TickRecord& tick) { return tick.robot_W.head<2>(); }

// Planar distance, centre to centre, from the robot base to the nearest bystander (anyone but
// the target); +inf without bystanders.
double nearestBystanderM(const TickRecord& tick) {
  double nearest = kInf;
  for (std::size_t j = 0; j < tick.people.size(); ++j)
    if (static_cast<int>(j) != tick.target)
      nearest = std::min(nearest, (tick.people[j].p_W_pelvis.head<2>() - robotXy(tick)).norm());
  return nearest;
}

// Who moved into whom at the first tick `i` of a contact episode, as metrics.h defines it.
Collision classifyCollision(const std::vector<TickRecord>& ticks, std::size_t i) {
  const TickRecord& now = ticks[i];
  Collision c;
  c.start_s = now.t_s;
  c.static_geometry = now.contact_static;
  std::vector<std::size_t> touched;
  for (int j : now.contact_people)
    if (j >= 0 && static_cast<std::size_t>(j) < now.people.size()) {
      touched.push_back(static_cast<std::size_t>(j));
      c.people.push_back(now.people[touched.back()].id);
    }
  if (now.contact_static || touched.empty()) return c;  // robot-caused
  const TickRecord* before = i > 0 ? &ticks[i - 1] : nullptr;
  const double dt = before != nullptr ? now.t_s - before->t_s : 0;
  for (std::size_t k = 0; k < touched.size(); ++k) {
    const std::size_t j = touched[k];
    double robot = 0, person = 0;  // approach speeds, m/s
    if (before != nullptr && dt > 0 && j < before->people.size()) {
      const Eigen::Vector2d r0 = robotXy(*before), r1 = robotXy(now);
      const Eigen::Vector2d p0 = before->people[j].p_W_pelvis.head<2>();
      const Eigen::Vector2d p1 = now.people[j].p_W_pelvis.head<2>();
      if (const double gap = (p0 - r0).norm(); gap > 0) {
        const Eigen::Vector2d u = (p0 - r0) / gap;
        robot = (r1 - r0).dot(u) / dt;
        person = (p0 - p1).dot(u) / dt;
      }
    }
    const bool robot_moved_in = robot >= person;
    if (k == 0 || robot_moved_in) {
      c.robot_approach_mps = robot;
      c.person_approach_mps = person;
    }
    if (robot_moved_in) return c;
  }
  c.robot_caused = false;
  return c;
}

SafetyMetrics safety(const std::vector<TickRecord>& ticks, const std::vector<double>& dt) {
  SafetyMetrics m;
  bool in_contact = false;
  double min = kInf, min_bystander = kInf;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const TickRecord& tick = ticks[i];
    const bool contact = tick.contacts > 0;
    if (contact) ++m.contact_ticks;
    if (contact && !in_contact) {
      ++m.collisions;
      m.collision_events.push_back(classifyCollision(ticks, i));
      ++(m.collision_events.back().robot_caused ? m.robot_caused_collisions
                                                : m.person_caused_collisions);
    }
    if (contact) {
      ++m.collision_events.back().ticks;
      m.collision_events.back().duration_s += dt[i];
    }
    in_contact = contact;
    if (!tick.people.empty()) min = std::min(min, tick.nearest_person_m);
    const double bystander = nearestBystanderM(tick);
    min_bystander = std::min(min_bystander, bystander);
    if (bystander < kIntimateSpaceM) m.intimate_space_s += dt[i];
    if (bystander < kPersonalSpaceM) m.personal_space_s += dt[i];
  }
  if (std::isfinite(min)) m.min_person_distance_m = min;
  if (std::isfinite(min_bystander)) m.min_bystander_distance_m = min_bystander;
  return m;
}

// The path lengths and their ratio (FollowingMetrics), over every tick.
void pathLengths(const std::vector<TickRecord>& ticks, FollowingMetrics& m) {
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    m.robot_path_length_m += (robotXy(ticks[i]) - robotXy(ticks[i - 1])).norm();
    const PersonTruth* now = targetOf(ticks[i]);
    const PersonTruth* before = targetOf(ticks[i - 1]);
    if (now != nullptr && before != nullptr)
      m.target_path_length_m += (now->p_W_pelvis.head<2>() - before->p_W_pelvis.head<2>()).norm();
  }
  if (m.target_path_length_m >= kPathRatioMinTargetM)
    m.path_length_ratio = m.robot_path_length_m / m.target_path_length_m;
}

}  // namespace

Metrics computeMetrics(const std::vector<TickRecord>& ticks, const ScenarioSpec& spec) {
  Metrics m;
  m.ticks = static_cast<int>(ticks.size());
  const std::vector<double> dt = tickDurations(ticks, spec.scene.camera.rate_hz);
  for (double d : dt) m.duration_s += d;
  m.following = following(ticks, spec);
  pathLengths(ticks, m.following);
  m.tracking = tracking(ticks, dt);
  m.safety = safety(ticks, dt);
  const FollowingMetrics& f = m.following;
  const double goal = spec.controller.follow_distance_m;
  m.following.followed_to_end = f.ticks > 0 && m.tracking.id_switches == 0 &&
                                m.safety.collisions == 0 &&
                                f.within_band_frac >= kFollowedInBandFrac &&
                                std::abs(f.final_distance_m - goal) <= kFollowedEndToleranceM;
  return m;
}

std::vector<ExpectationResult> evaluate(const Metrics& m, const Expectations& expect) {
  std::vector<ExpectationResult> out;
  // value, and why it is undefined when it is NaN.
  auto check = [&](const std::string& key, const std::optional<double>& bound, double value,
                   bool is_max, const std::string& undefined_note) {
    if (!bound) return;
    ExpectationResult r;
    r.key = key;
    r.value = value;
    r.bound = *bound;
    r.passed = is_max ? value <= *bound : value >= *bound;  // false for NaN
    if (std::isnan(value)) r.note = "metric undefined: " + undefined_note;
    out.push_back(r);
  };
  const std::string no_settled = "no ticks with a target after the settling time";
  const std::string no_visible = "no ticks with the target visible";
  const std::string no_ticks = "no ticks";
  const auto& t = m.tracking;
  const bool visible = t.visible_ticks > 0;
  auto ifVisible = [&](double v) { return visible ? v : NAN; };

  const auto& fe = expect.following;
  const auto& f = m.following;
  check("following.distance_rms_error_max", fe.distance_rms_error_max, f.rms_error_m, true,
        no_settled);
  check("following.mean_distance_error_max", fe.mean_distance_error_max, f.mean_distance_error_m,
        true, no_settled);
  check("following.min_distance_min", fe.min_distance_min, f.min_distance_m, false, no_settled);
  check("following.within_band_min", fe.within_band_min, f.within_band_frac, false, no_settled);
  check("following.path_length_ratio_max", fe.path_length_ratio_max, f.path_length_ratio, true,
        fmt::format("the target walked {:.2f} m, less than the {} m the ratio needs",
                    f.target_path_length_m, kPathRatioMinTargetM));

  const auto& te = expect.tracking;
  check("tracking.precision_20px_min", te.precision_20px_min, t.precision_20px, false, no_visible);
  check("tracking.precision_50px_min", te.precision_50px_min, t.precision_50px, false, no_visible);
  check("tracking.success_50_min", te.success_50_min, t.success_50, false, no_visible);
  check("tracking.auc_min", te.auc_min, t.auc, false, no_visible);
  check("tracking.id_switches_max", te.id_switches_max,
        t.evaluated_ticks > 0 ? t.id_switches : NAN, true, "the tracker never ran");
  check("tracking.longest_loss_max_s", te.longest_loss_max_s, ifVisible(t.longest_loss_s), true,
        no_visible);
  check("tracking.loss_events_max", te.loss_events_max, ifVisible(t.loss_events), true,
        no_visible);
  check("tracking.reacquire_max_s", te.reacquire_max_s, t.reacquire_max_s, true,
        "the target was never fully occluded and seen again");
  if (!out.empty() && out.back().key == "tracking.reacquire_max_s" && t.reacquire_failures > 0)
    out.back().note = fmt::format("the tracker never reacquired the target after {} of {} "
                                  "occlusions",
                                  t.reacquire_failures, t.reacquisitions.size());

  const auto& se = expect.safety;
  check("safety.collisions_max", se.collisions_max, m.ticks > 0 ? m.safety.collisions : NAN, true,
        no_ticks);
  check("safety.min_person_distance_min", se.min_person_distance_min,
        m.safety.min_person_distance_m, false, "no people in the run");
  auto ifTicks = [&](double v) { return m.ticks > 0 ? v : NAN; };
  check("safety.robot_caused_collisions_max", se.robot_caused_collisions_max,
        ifTicks(m.safety.robot_caused_collisions), true, no_ticks);
  check("safety.person_caused_collisions_max", se.person_caused_collisions_max,
        ifTicks(m.safety.person_caused_collisions), true, no_ticks);
  check("safety.intimate_space_s_max", se.intimate_space_s_max, ifTicks(m.safety.intimate_space_s),
        true, no_ticks);
  check("safety.personal_space_s_max", se.personal_space_s_max, ifTicks(m.safety.personal_space_s),
        true, no_ticks);
  check("safety.min_bystander_distance_min", se.min_bystander_distance_min,
        m.safety.min_bystander_distance_m, false, "no bystanders (people other than the target)");
  return out;
}

}  // namespace followsim
