#!/usr/bin/env bash
# Tracker quality on the challenge scenarios (scenarios/challenge/): runs every tracker on every
# scenario with `followsim run` and prints one Markdown table per scenario and one averaged over
# the set: precision@50px, success@0.5, AUC, id switches, longest loss, re-acquisition, and the
# tracker's milliseconds per frame (cost.json stages.tracker.mean_ms). The oracle row is ground
# truth, not vision: a reference for the scene and the controller, not a competitor.
#
# Usage: tools/quality_table.sh [FOLLOWSIM_BINARY] [OUTPUT_DIR]
#   FOLLOWSIM_BINARY  default $FOLLOWSIM, else build/tools/followsim
#   OUTPUT_DIR        default $QUALITY_OUT, else runs/quality; one folder per tracker/scenario
# Environment:
#   TRACKERS       trackers to run (default "stereo kcf csrt mil boosting oracle")
#   SCENARIOS_DIR  folder of scenario files (default scenarios/challenge in this repository)
#   JOBS           runs in parallel (default 1; each run renders in its own process)
#   SKIP_RUN=1     do not run anything, only tabulate what OUTPUT_DIR already holds
#   VIDEO=1        also write video.mp4 per run
# Needs bash, awk, grep and sort only. A run whose expect: block fails still counts (the table
# is the point); a run that does not produce metrics.json shows as "error".
# Exit status: 0 when every run produced metrics, 1 otherwise, 2 on bad usage.
set -u -o pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/.." && pwd)"
bin="${1:-${FOLLOWSIM:-$repo/build/tools/followsim}}"
out="${2:-${QUALITY_OUT:-$repo/runs/quality}}"
trackers=(${TRACKERS:-stereo kcf csrt mil boosting oracle})
scen_dir="${SCENARIOS_DIR:-$repo/scenarios/challenge}"
jobs="${JOBS:-1}"

if [[ "${SKIP_RUN:-0}" != 1 && ! -x "$bin" ]]; then
  echo "error: followsim binary '$bin' not found or not executable (argument 1 or \$FOLLOWSIM)" >&2
  exit 2
fi
shopt -s nullglob
scenarios=("$scen_dir"/*.yaml)
if ((${#scenarios[@]} == 0)); then
  echo "error: no scenario files in $scen_dir" >&2
  exit 2
fi
mkdir -p "$out"

# One run: tracker, scenario file. Output in $out/<tracker>/<scenario stem>/, log next to it.
run_one() {
  local tracker="$1" file="$2" stem dir
  stem="$(basename "$file" .yaml)"
  dir="$out/$tracker/$stem"
  local extra=()
  [[ "${VIDEO:-0}" == 1 ]] && extra+=(--video)
  "$bin" run "$file" --tracker "$tracker" --out "$dir" "${extra[@]}" >"$out/$tracker/$stem.log" 2>&1
  local rc=$?
  # 0 passed, 1 expectations failed: both produced metrics.
  if ((rc > 1)); then echo "warning: $tracker on $stem exited $rc (see $out/$tracker/$stem.log)" >&2; fi
}

if [[ "${SKIP_RUN:-0}" != 1 ]]; then
  for t in "${trackers[@]}"; do mkdir -p "$out/$t"; done
  running=0
  for f in "${scenarios[@]}"; do
    for t in "${trackers[@]}"; do
      echo "running $t on $(basename "$f" .yaml)" >&2
      run_one "$t" "$f" &
      running=$((running + 1))
      if ((running >= jobs)); then wait -n; running=$((running - 1)); fi
    done
  done
  wait
fi

# First numeric value (or null) of "key": in a JSON file written with one key per line.
json_num() {
  awk -v k="\"$2\":" '
    index($0, k) { v = substr($0, index($0, k) + length(k)); gsub(/[ ,]/, "", v); print v; exit }' "$1"
}
# Value of "mean_ms" inside the "tracker": { ... } block of cost.json.
tracker_ms() {
  awk '/"tracker": *\{/ { inside = 1 } inside && /"mean_ms":/ { v = $2; gsub(/,/, "", v); print v; exit }' "$1"
}

# One row per run: scenario tracker p50 s50 auc idsw longest reacq ms passed (reacq "never":
# the target came back from a full occlusion and the tracker never found it again)
rows="$(mktemp)"
trap 'rm -f "$rows"' EXIT
status=0
for f in "${scenarios[@]}"; do
  stem="$(basename "$f" .yaml)"
  for t in "${trackers[@]}"; do
    m="$out/$t/$stem/metrics.json" c="$out/$t/$stem/cost.json"
    if [[ ! -s "$m" ]]; then
      echo "$stem $t error error error error error error error error" >>"$rows"
      status=1
      continue
    fi
    ms="$( [[ -s "$c" ]] && tracker_ms "$c" || echo null)"
    reacq="$(json_num "$m" reacquire_max_s)"
    [[ "$(json_num "$m" reacquire_failures)" =~ ^[1-9] ]] && reacq=never
    passed="$(awk '/^  "passed":/ { v = $2; gsub(/,/, "", v); print v }' "$m")"
    echo "$stem $t $(json_num "$m" precision_50px) $(json_num "$m" success_50) $(json_num "$m" auc)" \
      "$(json_num "$m" id_switches) $(json_num "$m" longest_loss_s) $reacq" \
      "${ms:-null} ${passed:-null}" >>"$rows"
  done
done

awk -v ntr="${#trackers[@]}" -v order="${trackers[*]}" '
  function f3(v) { return (v == "null" || v == "error") ? (v == "null" ? "n/a" : v) : sprintf("%.3f", v) }
  function f2(v) { return (v == "null" || v == "error" || v == "never") ? (v == "null" ? "n/a" : v) : sprintf("%.2f", v) }
  function f1(v) { return (v == "null" || v == "error") ? (v == "null" ? "n/a" : v) : sprintf("%.1f", v) }
  function label(t) { return t == "oracle" ? "oracle (ground truth, reference)" : t }
  function header() {
    print "| tracker | precision@50px | success@0.5 | AUC | id switches | longest loss (s) | reacquire max (s) | tracker ms/frame | expect |"
    print "|---|---:|---:|---:|---:|---:|---:|---:|---|"
  }
  BEGIN { split(order, tr, " ") }
  {
    s = $1; t = $2
    if (!(s in seen)) { seen[s] = 1; sc[++ns] = s }
    key = s SUBSEP t
    for (i = 3; i <= 10; i++) v[key, i] = $i
    if ($3 != "error") {
      n[t]++; p[t] += $3; su[t] += $4; au[t] += $5; id[t] += $6
      if ($7 > ll[t]) ll[t] = $7
      if ($9 != "null") { ms[t] += $9; nms[t]++ }
      if ($10 == "true") pass[t]++
      if ($8 == "never") { rq[t] = "never"; hrq[t] = 1 }
      if ($8 != "never" && $8 != "null" && (!(t in hrq) || (rq[t] != "never" && $8 + 0 > rq[t] + 0))) { rq[t] = $8; hrq[t] = 1 }
    } else err[t]++
  }
  END {
    for (k = 1; k <= ns; k++) {
      s = sc[k]
      print "### " s
      print ""
      header()
      for (j = 1; j <= ntr; j++) {
        t = tr[j]; key = s SUBSEP t
        ex = v[key, 10] == "true" ? "pass" : (v[key, 10] == "false" ? "FAIL" : v[key, 10])
        printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", label(t), f3(v[key, 3]), f3(v[key, 4]),
               f3(v[key, 5]), v[key, 6], f2(v[key, 7]), f2(v[key, 8]), f1(v[key, 9]), ex
      }
      print ""
    }
    print "### Average over the " ns " challenge scenarios"
    print ""
    print "(precision, success, AUC, ms: means; id switches: sum; longest loss, reacquire: worst; expect: scenarios passed)"
    print ""
    header()
    for (j = 1; j <= ntr; j++) {
      t = tr[j]
      if (!n[t]) { printf "| %s | error | | | | | | | |\n", label(t); continue }
      printf "| %s | %.3f | %.3f | %.3f | %d | %.2f | %s | %s | %d/%d |\n", label(t), p[t] / n[t], su[t] / n[t],
             au[t] / n[t], id[t], ll[t], (t in hrq) ? (rq[t] == "never" ? "never" : sprintf("%.2f", rq[t])) : "n/a",
             nms[t] ? sprintf("%.1f", ms[t] / nms[t]) : "n/a", pass[t], n[t] + err[t]
    }
  }' "$rows"
exit $status
