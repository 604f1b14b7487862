#!/bin/sh
# The driver kit as a user gets it: install the build to a temporary prefix, build examples/
# as a separate CMake project against it (find_package(RG1)), and through pkg-config, then run
# both examples, check that the functional and approx chips saved the same last frame, and judge
# that frame against the golden model by the error bound of docs/arithmetic.md
# (Examples.TheKitBuiltExampleIsWithinTheBoundOfTheGoldenModel in rg1_unit_tests).
# Usage: scripts/examples.sh [BUILD_DIR]   (default build/, configured and built if needed)
set -eu
cd "$(dirname "$0")/.."
build="${1:-build}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
[ -f "$build/build.ninja" ] || cmake -S . -B "$build" -G Ninja -DRG1_BENCH=OFF
cmake --build "$build" --target rg1_driver rg1_functional rg1_approx rg1_unit_tests
units="$(cd "$build" && pwd)/tests/rg1_unit_tests"
cmake --install "$build" --prefix "$tmp/kit" >/dev/null

cmake -S examples -B "$tmp/build" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/kit" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$tmp/build"
# pkg-config finds the same kit: the functional example, compiled by hand.
c++ examples/spinning_cube.cpp \
  $(PKG_CONFIG_PATH="$tmp/kit/lib/pkgconfig" pkg-config --cflags --libs rg1) -o "$tmp/spinning_cube_pc"

cd "$tmp"
./build/spinning_cube 30 functional.ppm
./spinning_cube_pc 30 functional_pc.ppm >/dev/null
./build/spinning_cube_approx 30 approx.ppm trace.json
cmp functional.ppm functional_pc.ppm
cmp functional.ppm approx.ppm
test -s trace.json
RG1_EXAMPLE_PPM="$tmp/functional.ppm" "$units" --gtest_filter='Examples.TheKitBuiltExample*' --gtest_brief=1
echo "examples: built against the installed kit; functional and approx saved the same last frame, within the golden model's bound"
