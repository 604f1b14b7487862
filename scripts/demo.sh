#!/bin/sh
# The main job: install what is missing, build, render the demo scene through the driver and
# the chip, compare it with the golden model, print error, work, cycles and wall time.
# Usage: scripts/demo.sh [rg1 render options...], e.g. --fidelity approx
set -eu
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh build
mkdir -p out
exec build/sim/cli/rg1 render scenes/demo.json --out out/demo.png --report out/demo.json "$@"
