#!/bin/sh
# Installs what RG-1 needs from Debian 12's packages, compiler and CMake included.
# Idempotent: packages already installed are left alone, and with nothing missing it changes
# nothing and needs no network. Runs apt-get as root (directly, or through sudo if present).
# libjs-chart.js is the HTML report's charting library (compiled into rg1, cmake/chartjs.cmake);
# chromium runs the report's browser test (tests/html); libplplot-dev draws the Pareto plot
# (rg1 sweep-merge --pareto, sim/render/pareto_plot.h).
set -eu

PACKAGES="build-essential cmake ninja-build pkg-config python3 git
  verilator libsystemc-dev libglm-dev googletest libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libpng-dev libfmt-dev libosmesa6-dev
  libjs-chart.js chromium libplplot-dev"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
[ -z "$missing" ] && exit 0

echo "setup: installing$missing"
if [ "$(id -u)" -eq 0 ]; then
  SUDO=""
elif command -v sudo >/dev/null 2>&1; then
  SUDO="sudo"
else
  echo "setup: these packages are missing and I am not root (no sudo either):$missing" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
