#include "tools/regress/regress_compare.h"

#include "scenarios/results/metrics_file.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace followsim::tools {

const std::vector<ComparedMetric>& comparedMetrics() {
  static const std::vector<ComparedMetric> metrics = {
      {"following", "rms_error_m", true, 0.05},
      {"following", "mean_distance_error_m", true, 0.05},
      {"following", "min_distance_m", false, 0.05},
      {"following", "within_band_frac", false, 0.01},
      {"tracking", "precision_20px", false, 0.01},
      {"tracking", "precision_50px", false, 0.01},
      {"tracking", "success_50", false, 0.01},
      {"tracking", "auc", false, 0.01},
      {"tracking", "loss_events", true, 0},
      {"tracking", "total_loss_s", true, 0.1},
      {"tracking", "longest_loss_s", true, 0.1},
      {"tracking", "reacquire_failures", true, 0},
      {"tracking", "id_switches", true, 0},
      {"safety", "collisions", true, 0},
      {"safety", "min_person_distance_m", false, 0.05},
      {"safety", "robot_caused_collisions", true, 0},
      {"safety", "intimate_space_s", true, 0.1},
      {"safety", "personal_space_s", true, 0.1},
      {"safety", "min_bystander_distance_m", false, 0.05},
  };
  return metrics;
}

void compareWith(Summary& current, const Summary& before, const std::string& before_dir) {
  current.compared_with = before_dir;
  current.added_runs.clear();
  current.removed_runs.clear();
  std::map<std::string, const RunOutcome*> earlier;
  for (const RunOutcome& r : before.runs) earlier.emplace(r.name, &r);
  std::set<std::string> now;
  for (RunOutcome& r : current.runs) {
    now.insert(r.name);
    r.regressions.clear();
    const auto it = earlier.find(r.name);
    if (it == earlier.end()) {
      current.added_runs.push_back(r.name);
      continue;
    }
    for (const ComparedMetric& m : comparedMetrics()) {
      const double b = metricValue(it->second->metrics, m.group, m.key);
      const double a = metricValue(r.metrics, m.group, m.key);
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      const double worse_by = m.higher_is_worse ? a - b : b - a;
      // A hair of slack so that a tolerance equal to the change (0.01 on 0.96 -> 0.95) does not flag.
      if (worse_by > m.tolerance + 1e-9)
        r.regressions.push_back({std::string(m.group) + "." + m.key, b, a, m.tolerance});
    }
  }
  for (const RunOutcome& r : before.runs)
    if (!now.count(r.name)) current.removed_runs.push_back(r.name);
}

}  // namespace followsim::tools
