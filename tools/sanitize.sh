#!/usr/bin/env bash
# Builds and runs the tests under a sanitizer (README, "Sanitizers"):
#
#   tools/sanitize.sh asan [CTEST_ARGS...]   AddressSanitizer + UndefinedBehaviorSanitizer
#                                            (cmake --preset asan, build-asan/): the release suite
#                                            but for the tests in ASAN_EXCLUDE below
#   tools/sanitize.sh tsan [CTEST_ARGS...]   ThreadSanitizer (cmake --preset tsan, build-tsan/):
#                                            the tests that run the tracker thread and the dataset
#                                            writer threads (TSAN_TESTS below)
#
# Extra arguments go to ctest (e.g. -R Runner). Every instrumented process, the test executables
# and the followsim they start, writes its reports to build-<s>/sanitizer-logs/: a report fails
# the run even where the process's exit status was one a test expected (a CLI test that wants
# exit 2). Suppressions (tools/sanitizers/) name third-party libraries only.
# Exit status 0 when every test passed and nothing was reported, 1 otherwise, 2 on bad usage.
# Needs the packages of tools/setup.sh (gcc's sanitizer runtimes come with g++).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
kind="${1:-}"
[[ "$kind" == asan || "$kind" == tsan ]] || { echo "usage: tools/sanitize.sh asan|tsan [CTEST_ARGS...]" >&2; exit 2; }
shift
build="build-$kind"
supp="$root/tools/sanitizers"
logs="$root/$build/sanitizer-logs"

# Not run under ASan: the local Slurm cluster test (it starts slurmctld and slurmd as root and
# times a regress array; what it runs, regress and merge, the suite runs itself).
ASAN_EXCLUDE='^Slurm\.'
# The code with threads of its own: the Runner's tracker thread (every run with a tracker that
# does not read the ground truth: the Runner tests, `run` and `dataset` through the command
# line) and the dataset recorder's writer threads (Dataset, DatasetCommand, DiskFaults).
TSAN_TESTS='^(Runner|Dataset|DatasetRandomized|DatasetCommand|DiskFaults|TrackCommandOnADataset)\.|^Cli\.SameSeedGivesByteIdenticalMetricsAndTimeline$'

[ -f "$build/build.ninja" ] || cmake --preset "$kind" >&2
if [[ "$kind" == asan ]]; then
  cmake --build --preset asan >&2
else
  # Only what the TSan tests run: a full build would double the step's time for tests it skips.
  cmake --build --preset tsan --target followsim loop_tests tools_tests >&2
fi

rm -rf "$logs"
mkdir -p "$logs"
# exitcode=86: no test expects it (the command line's 1 and 2 are expected by some).
common="log_path=$logs/$kind:exitcode=86:print_stacktrace=1"
# Leak checking is off: Mesa's DRI driver is unloaded before exit, and what it leaks (112 bytes
# in loop_tests) then has a stack no one can name or suppress. FOLLOWSIM_LSAN=1 turns it on.
export ASAN_OPTIONS="$common:detect_leaks=${FOLLOWSIM_LSAN:-0}:check_initialization_order=1:strict_init_order=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="$common:halt_on_error=1:suppressions=$supp/ubsan.supp"
export TSAN_OPTIONS="$common:halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"

status=0
if [[ "$kind" == asan ]]; then
  ctest --test-dir "$build" -j2 --output-on-failure -E "$ASAN_EXCLUDE" "$@" || status=1
else
  # Linux with more address-space randomization than this gcc's TSan knows gives "unexpected
  # memory mapping"; without randomization it always runs (where the machine lets us turn it off).
  run=()
  setarch "$(uname -m)" -R true 2> /dev/null && run=(setarch "$(uname -m)" -R)
  "${run[@]}" ctest --test-dir "$build" -j2 --output-on-failure -R "$TSAN_TESTS" "$@" || status=1
fi

reports=("$logs"/*)
if [[ -e "${reports[0]}" ]]; then
  echo "sanitize $kind: ${#reports[@]} report(s) in $logs:" >&2
  for r in "${reports[@]}"; do
    echo "--- $r" >&2
    head -60 "$r" >&2
  done
  status=1
fi
[[ $status -eq 0 ]] && echo "sanitize $kind: clean" >&2
exit $status
