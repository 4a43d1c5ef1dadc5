#!/usr/bin/env bash
# Runs the whole test suite (installing missing packages and building first when needed).
# Extra arguments go to ctest, e.g. tools/run_tests.sh -R Follower
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$FOLLOWSIM_ROOT"
ctest --preset release -j2 "$@"
