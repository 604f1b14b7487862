#!/usr/bin/env python3
"""Replay.TrimRange_<fidelity>: a capture trimmed to a range that starts mid-capture
(`rg1 replay --trim OUT --trim-from A --stop-at B`) replays to the image the whole capture shows
at B, on the fidelity it was made on; its header says it is trimmed and its replay runs untimed.

usage: replay_trim_range.py RG1 SCENE WORKDIR FIDELITY FROM TO
"""
import os
import shutil
import subprocess
import sys


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, f"{' '.join(cmd)}: exit {r.returncode}\n{r.stdout}{r.stderr}"
    return r.stdout + r.stderr


def main():
    rg1, scene, work, fidelity, start, stop = sys.argv[1:7]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    cap, mid = os.path.join(work, "run.rg1cap"), os.path.join(work, "mid.rg1cap")
    run([rg1, "render", scene, "--fidelity", fidelity, "--no-golden", "--capture", cap])
    out = run([rg1, "replay", cap, "--trim", mid, "--trim-from", start, "--stop-at", stop])
    assert "records that set up the chip's state there" in out, out
    whole_png, mid_png = os.path.join(work, "whole.png"), os.path.join(work, "mid.png")
    run([rg1, "replay", cap, "--stop-at", stop, "--out", whole_png])
    out = run([rg1, "replay", mid, "--out", mid_png])
    assert "it replays untimed" in out, out
    with open(whole_png, "rb") as a, open(mid_png, "rb") as b:
        assert a.read() == b.read(), f"{mid_png} differs from {whole_png}"
    dump = run([rg1, "dump", mid])
    assert "<-- validator" not in dump, [l for l in dump.splitlines() if "<-- validator" in l][:3]
    print(f"ok: {fidelity}: {os.path.getsize(mid)} bytes trimmed from {start} to {stop} replay to the same image")
    return 0


if __name__ == "__main__":
    sys.exit(main())
