#include "scenarios/metrics.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <system_error>

namespace followsim {

namespace {

constexpr int kPrecisionMaxPx = 50;  // precision curve at 0, 1, ..., 50 px
constexpr int kSuccessSteps = 20;    // success curve at IoU 0, 1/20, ..., 1
constexpr double kInf = std::numeric_limits<double>::infinity();

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

double centreError(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double dx = (a.x + a.width / 2) - (b.x + b.width / 2);
  const double dy = (a.y + a.height / 2) - (b.y + b.height / 2);
  return std::hypot(dx, dy);
}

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
    s.centre_error_px = centreError(tick.estimate.box, target->box_left);
    s.iou = iou(tick.estimate.box, target->box_left);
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

int idSwitches(const std::vector<TickRecord>& ticks, const std::vector<TickScore>& scores) {
  int switches = 0, run = 0, run_person = -1;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const TickRecord& tick = ticks[i];
    int best = -1;
    if (scores[i].evaluated && tick.estimate.seen) {
      const double with_target = scores[i].iou;
      double best_iou = kIdSwitchIoU;
      for (std::size_t j = 0; j < tick.people.size(); ++j) {
        const PersonTruth& p = tick.people[j];
        if (static_cast<int>(j) == tick.target || !p.in_left) continue;
        const double o = iou(tick.estimate.box, p.box_left);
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
    if (run == kIdSwitchMinTicks) ++switches;
  }
  return switches;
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
  m.id_switches = idSwitches(ticks, scores);
  visibleOtbScores(scores, m);
  return m;
}

SafetyMetrics safety(const std::vector<TickRecord>& ticks) {
  SafetyMetrics m;
  bool in_contact = false;
  double min = kInf;
  for (const auto& tick : ticks) {
    const bool contact = tick.contacts > 0;
    if (contact) ++m.contact_ticks;
    if (contact && !in_contact) ++m.collisions;
    in_contact = contact;
    if (!tick.people.empty()) min = std::min(min, tick.nearest_person_m);
  }
  if (std::isfinite(min)) m.min_person_distance_m = min;
  return m;
}

// Rounded to 6 decimals so that output does not depend on the last bits; non-finite -> null.
nlohmann::json num(double v) {
  if (!std::isfinite(v)) return nullptr;
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}

nlohmann::json nums(const std::vector<double>& values) {
  nlohmann::json a = nlohmann::json::array();
  for (double v : values) a.push_back(num(v));
  return a;
}

}  // namespace

FrameScore scoreFrame(const std::optional<cv::Rect2d>& predicted, const cv::Rect2d& truth) {
  if (!predicted) return {};
  return {centreError(*predicted, truth), iou(*predicted, truth)};
}

void otbScores(const std::vector<FrameScore>& frames, TrackingMetrics& m) {
  if (frames.empty()) return;
  const double n = static_cast<double>(frames.size());
  m.precision_curve.clear();
  m.success_curve.clear();
  for (int d = 0; d <= kPrecisionMaxPx; ++d) {
    const auto hits = std::count_if(frames.begin(), frames.end(),
                                    [&](const FrameScore& s) { return s.centre_error_px <= d; });
    m.precision_curve.push_back(static_cast<double>(hits) / n);
  }
  double sum = 0;
  for (int k = 0; k <= kSuccessSteps; ++k) {
    const double threshold = static_cast<double>(k) / kSuccessSteps;
    const auto hits = std::count_if(frames.begin(), frames.end(),
                                    [&](const FrameScore& s) { return s.iou > threshold; });
    m.success_curve.push_back(static_cast<double>(hits) / n);
    sum += m.success_curve.back();
  }
  m.precision_20px = m.precision_curve[20];
  m.precision_50px = m.precision_curve[50];
  m.success_50 = m.success_curve[kSuccessSteps / 2];
  m.auc = sum / static_cast<double>(m.success_curve.size());
}

Metrics computeMetrics(const std::vector<TickRecord>& ticks, const ScenarioSpec& spec) {
  Metrics m;
  m.ticks = static_cast<int>(ticks.size());
  const std::vector<double> dt = tickDurations(ticks, spec.scene.camera.rate_hz);
  for (double d : dt) m.duration_s += d;
  m.following = following(ticks, spec);
  m.tracking = tracking(ticks, dt);
  m.safety = safety(ticks);
  return m;
}

nlohmann::json toJson(const Metrics& metrics) {
  using nlohmann::json;
  const auto& f = metrics.following;
  const auto& t = metrics.tracking;
  const auto& s = metrics.safety;
  json losses = json::array();
  for (const auto& e : t.losses)
    losses.push_back({{"start_s", num(e.start_s)}, {"ticks", e.ticks},
                      {"duration_s", num(e.duration_s)}});
  json reacq = json::array();
  for (const auto& r : t.reacquisitions)
    reacq.push_back({{"occluded_s", num(r.occluded_s)}, {"visible_s", num(r.visible_s)},
                     {"reacquired", r.reacquired}, {"reacquire_s", num(r.reacquire_s)}});
  std::vector<double> px, overlap;
  if (!t.precision_curve.empty())
    for (int d = 0; d <= kPrecisionMaxPx; ++d) px.push_back(d);
  if (!t.success_curve.empty())
    for (int k = 0; k <= kSuccessSteps; ++k) overlap.push_back(static_cast<double>(k) / kSuccessSteps);
  return json{
      {"ticks", metrics.ticks},
      {"duration_s", num(metrics.duration_s)},
      {"following",
       {{"ticks", f.ticks},
        {"mean_distance_m", num(f.mean_distance_m)},
        {"rms_error_m", num(f.rms_error_m)},
        {"mean_distance_error_m", num(f.mean_distance_error_m)},
        {"mean_distance_bias_m", num(f.mean_distance_bias_m)},
        {"min_distance_m", num(f.min_distance_m)},
        {"within_band_frac", num(f.within_band_frac)}}},
      {"tracking",
       {{"evaluated_ticks", t.evaluated_ticks},
        {"visible_ticks", t.visible_ticks},
        {"wrong_ticks", t.wrong_ticks},
        {"loss_events", t.loss_events},
        {"total_loss_s", num(t.total_loss_s)},
        {"longest_loss_s", num(t.longest_loss_s)},
        {"losses", losses},
        {"reacquisitions", reacq},
        {"reacquire_failures", t.reacquire_failures},
        {"reacquire_max_s", num(t.reacquire_max_s)},
        {"id_switches", t.id_switches},
        {"precision_20px", num(t.precision_20px)},
        {"precision_50px", num(t.precision_50px)},
        {"success_50", num(t.success_50)},
        {"auc", num(t.auc)},
        {"precision_curve", {{"threshold_px", nums(px)}, {"precision", nums(t.precision_curve)}}},
        {"success_curve", {{"threshold_iou", nums(overlap)}, {"success", nums(t.success_curve)}}}}},
      {"safety",
       {{"collisions", s.collisions},
        {"contact_ticks", s.contact_ticks},
        {"min_person_distance_m", num(s.min_person_distance_m)}}},
  };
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
  return out;
}

std::string describe(const ExpectationResult& r) {
  const bool is_max = r.key.ends_with("_max") || r.key.ends_with("_max_s");
  const std::string value = std::isnan(r.value) ? "undefined" : fmt::format("{:.4g}", r.value);
  std::string line = fmt::format("{} {}: {} {} {:.4g}", r.passed ? "PASS" : "FAIL", r.key, value,
                                 is_max ? "<=" : ">=", r.bound);
  if (!r.note.empty()) line += " (" + r.note + ")";
  return line;
}

nlohmann::json toJson(const std::vector<ExpectationResult>& results) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : results)
    a.push_back({{"key", r.key}, {"value", num(r.value)}, {"bound", num(r.bound)},
                 {"passed", r.passed}, {"note", r.note}});
  return a;
}

namespace {

// Axes of a curve plot: data x in [0, x_max], y in [0, 1].
struct Plot {
  cv::Mat img;
  cv::Rect area;  // the data area in pixels
  double x_max = 1;

  cv::Point at(double x, double y) const {
    return {area.x + static_cast<int>(std::lround(x / x_max * area.width)),
            area.y + area.height - static_cast<int>(std::lround(y * area.height))};
  }
};

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kCurve(180, 90, 20), kMark(40, 40, 200);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// Hershey fonts draw ASCII only.
std::string ascii(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return out;
}

void text(cv::Mat& img, const std::string& s, cv::Point org, double scale, int align_x = 0,
          int align_y = 0, const cv::Scalar& colour = kInk) {
  int base = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &base);
  // align: -1 left/top, 0 centre, 1 right/bottom edge at org.
  org.x -= align_x == 0 ? size.width / 2 : (align_x > 0 ? size.width : 0);
  org.y += align_y == 0 ? size.height / 2 : (align_y < 0 ? size.height : 0);
  cv::putText(img, s, org, kFont, scale, colour, 1, cv::LINE_AA);
}

Plot axes(const std::string& title, const std::string& x_label, const std::string& y_label,
          double x_max, double x_step, int x_decimals) {
  Plot p;
  p.img = cv::Mat(480, 640, CV_8UC3, cv::Scalar(255, 255, 255));
  p.area = cv::Rect(80, 50, 530, 350);
  p.x_max = x_max;
  const int x_ticks = static_cast<int>(std::lround(x_max / x_step));
  for (int i = 0; i <= x_ticks; ++i) {
    const double x = i * x_step;
    cv::line(p.img, p.at(x, 0), p.at(x, 1), kGrid, 1);
    text(p.img, fmt::format("{:.{}f}", x, x_decimals), p.at(x, 0) + cv::Point(0, 8), 0.45, 0, -1);
  }
  for (int i = 0; i <= 10; ++i) {
    const double y = i / 10.0;
    cv::line(p.img, p.at(0, y), p.at(x_max, y), kGrid, 1);
    text(p.img, fmt::format("{:.1f}", y), p.at(0, y) - cv::Point(8, 0), 0.45, 1, 0);
  }
  cv::rectangle(p.img, p.area, kInk, 1);
  text(p.img, ascii(title), {p.img.cols / 2, 22}, 0.6, 0, 0);
  text(p.img, x_label, {p.area.x + p.area.width / 2, p.area.y + p.area.height + 45}, 0.5, 0, 0);
  // Vertical y label: draw horizontally, then rotate into place.
  int base = 0;
  const cv::Size size = cv::getTextSize(y_label, kFont, 0.5, 1, &base);
  cv::Mat label(size.height + base + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(label, y_label, {2, size.height + 2}, kFont, 0.5, kInk, 1, cv::LINE_AA);
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Point y_org(12, p.area.y + p.area.height / 2 - label.rows / 2);
  label.copyTo(p.img(cv::Rect(y_org, label.size())));
  return p;
}

// Draws the curve; returns its points in pixels.
std::vector<cv::Point> curve(Plot& p, const std::vector<double>& values, double x_step) {
  std::vector<cv::Point> points;
  for (std::size_t i = 0; i < values.size(); ++i)
    points.push_back(p.at(static_cast<double>(i) * x_step, values[i]));
  cv::polylines(p.img, points, false, kCurve, 2, cv::LINE_AA);
  return points;
}

// The value at a threshold: a dashed vertical line and a dot on the curve.
void marker(Plot& p, double x, double y) {
  for (double v = 0; v < 1; v += 0.04)
    cv::line(p.img, p.at(x, v), p.at(x, std::min(1.0, v + 0.02)), kMark, 1, cv::LINE_AA);
  cv::circle(p.img, p.at(x, y), 5, kMark, cv::FILLED, cv::LINE_AA);
}

// In the first corner (bottom right, bottom left, top left, top right; `left_first` swaps the
// bottom two) that the curve does not cross, else the one it crosses least.
void legend(Plot& p, const std::vector<cv::Point>& curve_px, const std::vector<std::string>& lines,
            bool left_first) {
  int width = 0, height = 0, base = 0;
  for (const auto& l : lines) {
    const cv::Size s = cv::getTextSize(l, kFont, 0.5, 1, &base);
    width = std::max(width, s.width);
    height = std::max(height, s.height + base);
  }
  const int line_h = height + 6;
  const cv::Size box(width + 50, line_h * static_cast<int>(lines.size()) + 10);
  const int left = p.area.x + 10, right = p.area.x + p.area.width - box.width - 10;
  const int top = p.area.y + 10, bottom = p.area.y + p.area.height - box.height - 10;
  std::vector<cv::Point> corners = {{right, bottom}, {left, bottom}, {left, top}, {right, top}};
  if (left_first) std::swap(corners[0], corners[1]);
  // Sample the polyline densely: the segments between curve points cross boxes too.
  std::vector<cv::Point> samples;
  for (std::size_t i = 0; i + 1 < curve_px.size(); ++i)
    for (int k = 0; k < 8; ++k)
      samples.push_back(curve_px[i] + (curve_px[i + 1] - curve_px[i]) * k / 8);
  cv::Point org = corners[0];
  std::size_t fewest = std::numeric_limits<std::size_t>::max();
  for (const auto& c : corners) {
    const cv::Rect r(c - cv::Point(4, 4), box + cv::Size(8, 8));
    const auto hits = static_cast<std::size_t>(
        std::count_if(samples.begin(), samples.end(), [&](const cv::Point& q) { return r.contains(q); }));
    if (hits < fewest) {
      fewest = hits;
      org = c;
    }
    if (hits == 0) break;
  }
  cv::rectangle(p.img, cv::Rect(org, box), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(p.img, cv::Rect(org, box), kInk, 1);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int y = org.y + 5 + line_h * static_cast<int>(i) + line_h / 2;
    if (i == 0) cv::line(p.img, {org.x + 8, y}, {org.x + 38, y}, kCurve, 2, cv::LINE_AA);
    text(p.img, lines[i], {org.x + 44, y}, 0.5, -1, 0);
  }
}

void noData(Plot& p) {
  text(p.img, "no ticks with the target visible",
       {p.area.x + p.area.width / 2, p.area.y + p.area.height / 2}, 0.6, 0, 0, kMark);
}

void save(const Plot& p, const std::filesystem::path& file) {
  bool ok = false;
  try {
    ok = cv::imwrite(file.string(), p.img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + file.string() + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

void writeCurvePlots(const Metrics& metrics, const std::filesystem::path& dir,
                     const std::string& label) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  const auto& t = metrics.tracking;
  const std::string name = ascii(label);

  Plot precision = axes("Precision plot - " + name, "location error threshold (px)", "precision",
                        kPrecisionMaxPx, 5, 0);
  if (t.precision_curve.empty()) {
    noData(precision);
  } else {
    const auto points = curve(precision, t.precision_curve, 1.0);
    marker(precision, 20, t.precision_20px);
    legend(precision, points,
           {fmt::format("{} [{:.3f}]", name, t.precision_20px),
            fmt::format("precision at 20 px: {:.3f}", t.precision_20px),
            fmt::format("precision at 50 px: {:.3f}", t.precision_50px),
            fmt::format("{} visible ticks", t.visible_ticks)},
           false);
  }
  save(precision, dir / "precision.png");

  Plot success = axes("Success plot - " + name, "overlap threshold (IoU)", "success rate", 1.0, 0.1,
                      1);
  if (t.success_curve.empty()) {
    noData(success);
  } else {
    const auto points = curve(success, t.success_curve, 1.0 / kSuccessSteps);
    marker(success, 0.5, t.success_50);
    legend(success, points,
           {fmt::format("{} [AUC {:.3f}]", name, t.auc),
            fmt::format("success at IoU 0.5: {:.3f}", t.success_50),
            fmt::format("{} visible ticks", t.visible_ticks)},
           true);
  }
  save(success, dir / "success.png");
}

}  // namespace followsim
