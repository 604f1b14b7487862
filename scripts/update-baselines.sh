#!/bin/sh
# Rewrites the exact timing baselines (tests/baselines/timing.json) from the current build, so a
# cost-model or RTL change is followed by a reviewed diff of the expected cycles.
# Usage: scripts/update-baselines.sh [BUILD_DIR]
set -eu
cd "$(dirname "$0")/.."
dir="${1:-build}"
cmake --build "$dir" --target rg1
exec python3 tests/baselines/check_baselines.py --rg1 "$dir/sim/cli/rg1" --update
