#!/usr/bin/env python3
"""Sweep.ResumeAndShards: a sweep that is interrupted and resumed, and the same sweep run as 4
shards, merge to the same table as one uninterrupted process (wall-time columns aside: they
measure the host, not the chip).

With RG1_SWEEP_GRID=full it runs the validation grid of issue 9: 3 pipe counts x 3 AA modes x
2 memory widths on every scene given, at the scenes' own size. The CI default is 2 x 2 x 2 on
the first scene at 96x72, so the suite stays fast.

usage: sweep_resume_shards.py RG1 WORKDIR SCENE...
"""
import csv
import glob
import os
import shutil
import signal
import subprocess
import sys
import time

WALL = ("wall_seconds", "real_time_factor")


def table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f, strict=True))
    keep = [i for i, name in enumerate(rows[0]) if name not in WALL]
    return [[row[i] for i in keep] for row in rows]


def run(cmd, expect=0):
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == expect, f"{' '.join(cmd)}: exit {r.returncode}\n{r.stdout}{r.stderr}"
    return r.stdout


def main():
    rg1, work, scenes = sys.argv[1], sys.argv[2], sys.argv[3:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    full = os.environ.get("RG1_SWEEP_GRID") == "full"
    if full:
        grid = ["--set", "pipes=1,2,4", "--set", "aa=none,quincunx,rotated4", "--set", "memory_bus_bits=64,128"]
    else:
        grid = ["--set", "pipes=1,4", "--set", "aa=none,rotated4", "--set", "memory_bus_bits=64,128",
                "--set", "width=96", "--set", "height=72"]
        scenes = scenes[:1]
    grid += ["--set", "memory_mib=16", "--no-golden"]
    points = 18 if full else 8
    for n, scene in enumerate(scenes):
        base = [rg1, "sweep", scene] + grid
        one = os.path.join(work, f"one_{n}")
        run(base + ["--out-dir", one])
        run([rg1, "sweep-merge", one, "--csv", one + ".csv"])
        want = table(one + ".csv")
        assert len(want) == points + 1, len(want)

        # Interrupted: stop the parallel sweep (SIGINT to its process group, as Ctrl-C does)
        # once a few points are in, then run the same command again.
        cut = os.path.join(work, f"cut_{n}")
        p = subprocess.Popen(base + ["--out-dir", cut, "-j", "2"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, start_new_session=True)
        deadline = time.time() + 60
        while len(glob.glob(os.path.join(cut, "point_*.json"))) < 3 and time.time() < deadline and p.poll() is None:
            time.sleep(0.01)
        try:
            os.killpg(p.pid, signal.SIGINT)
        except ProcessLookupError:
            pass
        p.wait()
        time.sleep(0.5)  # the point processes got the signal too; let them go before counting
        before = {f: os.stat(f).st_mtime_ns for f in glob.glob(os.path.join(cut, "point_*.json"))}
        assert 3 <= len(before) < points, f"{len(before)} points before the interruption (it must stop part way)"
        out = run(base + ["--out-dir", cut])  # resumed in one process: the same files, fewer process starts
        assert f"{len(before)} already done" in out, out
        for f, t in before.items():
            assert os.stat(f).st_mtime_ns == t, f"{f} was run again"
        run([rg1, "sweep-merge", cut, "--csv", cut + ".csv"])
        assert table(cut + ".csv") == want, "interrupted and resumed differs from one run"

        shards = os.path.join(work, f"shards_{n}")
        # The shards at once, as GNU Parallel or a job array would run them.
        procs = [subprocess.Popen(base + ["--out-dir", shards, "--shard", f"{k}/4"], stdout=subprocess.DEVNULL)
                 for k in range(1, 5)]
        assert [p.wait() for p in procs] == [0, 0, 0, 0]
        run([rg1, "sweep-merge", shards, "--csv", shards + ".csv"])
        assert table(shards + ".csv") == want, "4 shards differ from one process"
        print(f"Sweep.ResumeAndShards: {scene}: {points} points; resumed after {len(before)}; 4 shards equal")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
