#!/usr/bin/env bash
# The scenario suite as a Slurm array job: each array task runs one shard of `followsim regress`,
# then a job that depends on the whole array runs `followsim merge` into one summary and report.
#
#   tools/slurm_regress.sh submit SHARDS [PATHS...] [-- REGRESS_OPTIONS...]
#       e.g. tools/slurm_regress.sh submit 8 scenarios/ -- --tracker kcf -j 2
#
# submit runs sbatch twice: an array of SHARDS tasks (this script in "shard" mode) and a merge job
# (this script in "merge" mode) with --dependency=afterany on the array, so the merge runs even
# when a shard's scenarios fail. The merged folder is $FOLLOWSIM_REGRESS_OUT/merged, with
# summary.json, report.html and junit.xml; the merge job's exit status is regress's (0 all passed,
# 1 an expectation failed, 2 a run crashed or timed out, or a shard is missing).
#
# Environment (passed to the jobs by sbatch's default --export=ALL):
#   FOLLOWSIM             the followsim binary (default: build/tools/followsim of this checkout)
#   FOLLOWSIM_REGRESS_OUT output folder on a file system every node sees
#                         (default: runs/slurm-<array job id> in this checkout)
#   SBATCH_PARTITION, SBATCH_TIMELIMIT, ... as sbatch reads them, for site settings.
#
# The shard of a task is (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_COUNT, so
# --array=1-8 works as well as --array=0-7.
#SBATCH --job-name=followsim-regress
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=slurm-followsim-%A_%a.out
set -euo pipefail

# Under sbatch the script runs from a spool copy: find the checkout from the submit directory.
ROOT="${FOLLOWSIM_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
if [[ -n "${SLURM_SUBMIT_DIR:-}" && ! -x "$ROOT/tools/slurm_regress.sh" ]]; then ROOT="$SLURM_SUBMIT_DIR"; fi
FOLLOWSIM="${FOLLOWSIM:-$ROOT/build/tools/followsim}"

mode="${1:-}"
shift || true

case "$mode" in
  submit)
    shards="${1:?usage: slurm_regress.sh submit SHARDS [PATHS...] [-- REGRESS_OPTIONS...]}"
    shift
    [[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "SHARDS must be a positive integer, got '$shards'" >&2; exit 2; }
    [[ -x "$FOLLOWSIM" ]] || { echo "no followsim binary at $FOLLOWSIM (build it, or set FOLLOWSIM)" >&2; exit 2; }
    export FOLLOWSIM FOLLOWSIM_ROOT="$ROOT"
    # The output folder must be known before the array starts: use a time stamp unless given.
    export FOLLOWSIM_REGRESS_OUT="${FOLLOWSIM_REGRESS_OUT:-$ROOT/runs/slurm-$(date +%Y%m%d-%H%M%S)}"
    mkdir -p "$FOLLOWSIM_REGRESS_OUT"
    array_id=$(sbatch --parsable --array="0-$((shards - 1))" "$ROOT/tools/slurm_regress.sh" shard "$@")
    array_id="${array_id%%;*}"
    merge_id=$(sbatch --parsable --dependency="afterany:$array_id" --job-name=followsim-merge \
      --output="slurm-followsim-merge-%j.out" "$ROOT/tools/slurm_regress.sh" merge "$shards")
    echo "array job $array_id ($shards shards), merge job ${merge_id%%;*}; outputs in $FOLLOWSIM_REGRESS_OUT"
    ;;
  shard)
    : "${SLURM_ARRAY_TASK_ID:?shard mode runs inside a Slurm array task}"
    index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
    count="${SLURM_ARRAY_TASK_COUNT:?Slurm did not set SLURM_ARRAY_TASK_COUNT}"
    out="${FOLLOWSIM_REGRESS_OUT:-$ROOT/runs/slurm-${SLURM_ARRAY_JOB_ID}}"
    paths=()
    while [[ $# -gt 0 && "$1" != "--" ]]; do paths+=("$1"); shift; done
    [[ "${1:-}" == "--" ]] && shift
    [[ ${#paths[@]} -gt 0 ]] || paths=("$ROOT/scenarios")
    # One run per allocated core unless the options say otherwise.
    jobs=(-j "${SLURM_CPUS_PER_TASK:-1}")
    for a in "$@"; do [[ "$a" == -j* || "$a" == --jobs* ]] && jobs=(); done
    # Slurm starts the task in the submit directory, so relative PATHS mean what they meant there.
    exec "$FOLLOWSIM" regress "${paths[@]}" --shard "$index/$count" "${jobs[@]}" --out "$out/shard-$index" "$@"
    ;;
  merge)
    shards="${1:?merge mode needs the shard count}"
    out="${FOLLOWSIM_REGRESS_OUT:?merge mode needs FOLLOWSIM_REGRESS_OUT}"
    dirs=()
    for ((i = 0; i < shards; ++i)); do
      # A shard that never wrote its summary is left out; merge reports it as missing.
      [[ -f "$out/shard-$i/summary.json" ]] && dirs+=("$out/shard-$i")
    done
    [[ ${#dirs[@]} -gt 0 ]] || { echo "no shard wrote a summary.json under $out" >&2; exit 2; }
    exec "$FOLLOWSIM" merge "${dirs[@]}" --out "$out/merged" --junit "$out/merged/junit.xml"
    ;;
  *)
    echo "usage: tools/slurm_regress.sh submit SHARDS [PATHS...] [-- REGRESS_OPTIONS...]" >&2
    exit 2
    ;;
esac
