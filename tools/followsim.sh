#!/usr/bin/env bash
# Runs followsim (installing missing packages and building first when needed), e.g.
#   tools/followsim.sh run scenarios/hall_straight_follow.yaml
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
exec "$FOLLOWSIM_ROOT/build/tools/followsim" "$@"
