#pragma once
// `followsim regress --compare DIR`: this regression's metrics against an earlier one's
// (DIR/summary.json), run by run (matched by run name).
//
// A metric regressed when it got worse by more than its absolute tolerance:
//   lower is worse  (tolerance): following.within_band_frac (0.01), tracking.precision_20px,
//                   tracking.precision_50px, tracking.success_50, tracking.auc (0.01 each),
//                   following.min_distance_m, safety.min_person_distance_m,
//                   safety.min_bystander_distance_m (0.05 m each);
//   higher is worse (tolerance): following.rms_error_m, following.mean_distance_error_m (0.05 m),
//                   tracking.total_loss_s, tracking.longest_loss_s, safety.intimate_space_s,
//                   safety.personal_space_s (0.1 s: about one camera tick),
//                   tracking.loss_events, tracking.reacquire_failures, tracking.id_switches,
//                   safety.collisions, safety.robot_caused_collisions (0: any increase).
// A metric is compared only when it is a number in both runs (undefined metrics, e.g. no visible
// frames, are skipped); runs without metrics (error, crash, timeout) are not compared, as they
// already fail. Runs only in one of the two are listed as added or removed, not as failures.

#include <string>
#include <vector>

#include "tools/regress/regress_summary.h"

namespace followsim::tools {

struct ComparedMetric {
  const char* group;      // metrics.json group: "following", "tracking", "safety"
  const char* key;        // key in the group
  bool higher_is_worse;   // false: lower is worse
  double tolerance;       // absolute, in the metric's unit
};

// The metrics --compare checks, with their direction and tolerance.
const std::vector<ComparedMetric>& comparedMetrics();

// Fills current.runs[*].regressions, current.added_runs and current.removed_runs from `before`, and
// sets current.compared_with = before_dir.
void compareWith(Summary& current, const Summary& before, const std::string& before_dir);

}  // namespace followsim::tools
