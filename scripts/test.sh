#!/bin/sh
# Install what is missing, build, and run the whole test suite.
# Usage: scripts/test.sh            plain build in build/
#        scripts/test.sh --sanitize ASan + UBSan (+ float-cast-overflow) build in build-asan/
set -eu
cd "$(dirname "$0")/.."
scripts/setup.sh
jobs="$(nproc 2>/dev/null || echo 2)"
if [ "${1:-}" = "--sanitize" ]; then
  scripts/build.sh build-asan -DRG1_SANITIZE=ON -DRG1_BENCH=OFF -DCMAKE_BUILD_TYPE=Debug
  # LeakSanitizer trips over SystemC's coroutine stacks (docs/build.md); UBSan findings stop
  # the test that hit them. The sanitizer run looks for memory errors and UB on the code paths,
  # which 250 of the interpolator's random triangles walk; the plain run checks all 1000 bit for
  # bit (at 1000 that one test takes 100 s under ASan). Likewise 300 of the 10 000 random huge
  # triangles (HugeTriangles.RandomFromRandomEyesMatchGolden), 200 and 100 of the approx and
  # rtl ones' 2000 and 1000, and 20 frames of each spinning scene (CliCheck.Spin600_*: the
  # sphere's 60 rtl frames took 90 s under ASan).
  RG1_RTL_RASTER_TRIANGLES="${RG1_RTL_RASTER_TRIANGLES:-250}" \
  RG1_HUGE_TRIANGLES="${RG1_HUGE_TRIANGLES:-300}" \
  RG1_HUGE_TRIANGLES_APPROX="${RG1_HUGE_TRIANGLES_APPROX:-200}" \
  RG1_HUGE_TRIANGLES_RTL="${RG1_HUGE_TRIANGLES_RTL:-100}" \
  RG1_SPIN_FRAMES="${RG1_SPIN_FRAMES:-20}" \
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions="$PWD/tests/ubsan.supp" \
    ctest --test-dir build-asan --output-on-failure -j "$jobs"
else
  scripts/build.sh build
  ctest --test-dir build --output-on-failure -j "$jobs"
fi
