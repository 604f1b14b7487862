#!/bin/sh
# Builds the libFuzzer harnesses of tests/fuzz with clang (build-fuzz/) and runs each on a copy
# of its seed corpus (docs/robustness.md).
# Usage: scripts/fuzz.sh [--seconds N] [--runs N] [HARNESS...]
#   scripts/fuzz.sh --seconds 5                  what CI runs: every harness for 5 s
#   scripts/fuzz.sh --runs 1000000 fuzz_obj      the campaign for one harness
#   scripts/fuzz.sh --runs 1000000 --seconds 900 whichever comes first, harness after harness
# A crash, leak, timeout or sanitizer finding stops with a non-zero exit and leaves the input in
# build-fuzz/findings/HARNESS/; turn it into a regression test (docs/robustness.md).
set -eu
cd "$(dirname "$0")/.."
seconds_flag=""
runs_flag=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds_flag="-max_total_time=$2"; shift 2 ;;
    --runs) runs_flag="-runs=$2"; shift 2 ;;
    *) break ;;
  esac
done
[ -n "$seconds_flag$runs_flag" ] || seconds_flag="-max_total_time=5"
harnesses="${*:-fuzz_scene_json fuzz_obj fuzz_capture fuzz_regstream fuzz_driver}"

scripts/setup.sh
for p in clang libclang-rt-14-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    echo "fuzz: installing $p"
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "$p"
  fi
done

jobs="$(nproc 2>/dev/null || echo 2)"
# Warnings are the gcc build's business (-Werror there); clang's own set differs.
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DRG1_FUZZ=ON -DRG1_BENCH=OFF -DRG1_WERROR=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" >/dev/null
# shellcheck disable=SC2086
cmake --build build-fuzz -j "$jobs" --target $harnesses

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
status=0
for h in $harnesses; do
  work="build-fuzz/corpus/$h"
  findings="build-fuzz/findings/$h"
  mkdir -p "$work" "$findings"
  # New inputs go to the working copy; the seeds in the repo stay as they are.
  # -rss_limit_mb bounds memory like the readers' limits do; -timeout flags a hang.
  # shellcheck disable=SC2086
  if ! "build-fuzz/tests/fuzz/$h" $seconds_flag $runs_flag -timeout=25 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$findings/" -print_final_stats=1 "$work" "tests/fuzz/corpus/$h" \
      >"build-fuzz/$h.log" 2>&1; then
    echo "fuzz: $h FAILED (log build-fuzz/$h.log, input in $findings/)"
    tail -40 "build-fuzz/$h.log"
    status=1
    continue
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "build-fuzz/$h.log" | tail -1)
  secs=$(sed -n 's/^stat::.*time.*: *//p' "build-fuzz/$h.log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "build-fuzz/$h.log" | tail -1)
  echo "fuzz: $h ok: ${runs:-?} executions, ${rate:-?}/s, corpus $(ls "$work" | wc -l) files"
done
exit $status
