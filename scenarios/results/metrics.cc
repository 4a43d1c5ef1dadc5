#include "scenarios/results/metrics.h"

#include <fmt/format.h>

#include <algorithm>

namespace followsim {

double boxIoU(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

double centreErrorPx(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double dx = (a.x + a.width / 2) - (b.x + b.width / 2);
  const double dy = (a.y + a.height / 2) - (b.y + b.height / 2);
  return std::hypot(dx, dy);
}

namespace {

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
  return {centreErrorPx(*predicted, truth), boxIoU(*predicted, truth)};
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
  json switches = json::array();
  for (const auto& e : t.id_switch_events)
    switches.push_back({{"start_s", num(e.start_s)}, {"duration_s", num(e.duration_s)},
                        {"person", e.person}});
  json collisions = json::array();
  for (const auto& c : s.collision_events)
    collisions.push_back({{"start_s", num(c.start_s)}, {"ticks", c.ticks},
                          {"duration_s", num(c.duration_s)},
                          {"cause", c.robot_caused ? "robot" : "person"}, {"people", c.people},
                          {"static_geometry", c.static_geometry},
                          {"robot_approach_mps", num(c.robot_approach_mps)},
                          {"person_approach_mps", num(c.person_approach_mps)}});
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
        {"within_band_frac", num(f.within_band_frac)},
        {"final_distance_m", num(f.final_distance_m)},
        {"followed_to_end", f.followed_to_end},
        {"robot_path_length_m", num(f.robot_path_length_m)},
        {"target_path_length_m", num(f.target_path_length_m)},
        {"path_length_ratio", num(f.path_length_ratio)}}},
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
        {"id_switch_events", switches},
        {"box_id_switches", t.box_id_switches},
        {"precision_20px", num(t.precision_20px)},
        {"precision_50px", num(t.precision_50px)},
        {"success_50", num(t.success_50)},
        {"auc", num(t.auc)},
        {"precision_curve", {{"threshold_px", nums(px)}, {"precision", nums(t.precision_curve)}}},
        {"success_curve", {{"threshold_iou", nums(overlap)}, {"success", nums(t.success_curve)}}}}},
      {"safety",
       {{"collisions", s.collisions},
        {"contact_ticks", s.contact_ticks},
        {"min_person_distance_m", num(s.min_person_distance_m)},
        {"robot_caused_collisions", s.robot_caused_collisions},
        {"person_caused_collisions", s.person_caused_collisions},
        {"collision_events", collisions},
        {"intimate_space_s", num(s.intimate_space_s)},
        {"personal_space_s", num(s.personal_space_s)},
        {"min_bystander_distance_m", num(s.min_bystander_distance_m)}}},
  };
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

}  // namespace followsim
