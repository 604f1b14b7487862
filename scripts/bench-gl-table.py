#!/usr/bin/env python3
"""The chip against Mesa's two software rasterizers, one table row per scene (docs/benchmarks.md).

For each scene, rg1_bench's `ratio/chip_vs_<driver>` benchmark runs twice: once against llvmpipe
(LP_NUM_THREADS as --lp-threads, default 1) and once against softpipe. Each benchmark draws one
chip frame and one GL frame per iteration, back to back, so both sides of a ratio see the same
machine load. OSMesa makes one Gallium screen per process, so the two drivers are two processes,
run one after the other for each scene; the chip is timed in both (two columns). Prints the
medians of --repetitions runs (wall and process CPU, ms per frame) as a Markdown table.

Usage: scripts/bench-gl-table.py BUILD_DIR|RG1_BENCH [--repetitions N] [--lp-threads N]
                                 [--min-time S] [SCENE...]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = ["scenes/demo.json", "scenes/lights.json", "scenes/fog.json", "sim/bench/scenes/bunny_teapot.json"]


def medians(bench, scene, driver, reps, lp_threads, min_time):
    cmd = [bench, "--scene=" + scene, "--gl-driver=" + driver, "--lp-threads=%d" % lp_threads,
           "--benchmark_filter=^ratio/chip_vs_%s/" % driver, "--benchmark_repetitions=%d" % reps,
           "--benchmark_report_aggregates_only=true", "--benchmark_min_time=%g" % min_time]
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        subprocess.run(cmd + ["--benchmark_out=" + f.name, "--benchmark_out_format=json"], check=True,
                       stdout=subprocess.DEVNULL, env=dict(os.environ, SYSTEMC_DISABLE_COPYRIGHT_MESSAGE="1"))
        rows = [b for b in json.load(f)["benchmarks"] if b.get("aggregate_name") == "median"]
    if len(rows) != 1:
        sys.exit("bench-gl-table: no median for %s on %s" % (driver, scene))
    return rows[0], cmd


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench")
    ap.add_argument("scenes", nargs="*")
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--lp-threads", type=int, default=1)
    ap.add_argument("--min-time", type=float, default=0.5)
    a = ap.parse_args()
    bench = a.bench
    if os.path.isdir(bench):
        bench = os.path.join(bench, "sim", "bench", "rg1_bench")
    scenes = a.scenes or [os.path.join(ROOT, s) for s in SCENES]
    print("| scene | chip ms, wall / CPU | llvmpipe (LP_NUM_THREADS=%d) ms, wall / CPU | chip / llvmpipe, wall (CPU) "
          "| chip ms, wall / CPU | softpipe ms, wall / CPU | chip / softpipe, wall (CPU) |" % a.lp_threads)
    print("|---|---|---|---|---|---|---|")
    commands = []
    for s in scenes:
        lp, c1 = medians(bench, s, "llvmpipe", a.repetitions, a.lp_threads, a.min_time)
        sp, c2 = medians(bench, s, "softpipe", a.repetitions, a.lp_threads, a.min_time)
        commands += [c1, c2]
        print("| %s | %.2f / %.2f | %.2f / %.2f | %.2f× (%.2f×) | %.2f / %.2f | %.2f / %.2f | %.3f× (%.3f×) |" % (
            os.path.relpath(s, ROOT), lp["chip_ms"], lp["chip_cpu_ms"], lp["llvmpipe_ms"], lp["llvmpipe_cpu_ms"],
            lp["ratio"], lp["cpu_ratio"], sp["chip_ms"], sp["chip_cpu_ms"], sp["softpipe_ms"], sp["softpipe_cpu_ms"],
            sp["ratio"], sp["cpu_ratio"]))
        sys.stdout.flush()
    print()
    for c in commands:
        print("    " + " ".join(c))


if __name__ == "__main__":
    main()
