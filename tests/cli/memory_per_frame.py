#!/usr/bin/env python3
"""Memory per frame of `rg1 render`: the peak resident set of two runs that differ only in their
frame count, as the kernel reports it for each child (wait4's ru_maxrss), and the slope between
them in bytes per frame. Fails when the slope is over the bound: rendering holds memory flat over
frames when no per-frame output is asked (docs/robustness.md).

Usage: memory_per_frame.py RG1 SCENE FIDELITY LOW HIGH MAX_BYTES_PER_FRAME [rg1 render options...]
The scene's "frames" is replaced by LOW and HIGH in copies written to a temporary folder.
"""
import json
import os
import subprocess
import sys
import tempfile


def peak_rss_bytes(cmd, env):
    p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    _, status, usage = os.wait4(p.pid, 0)
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise SystemExit(f"{' '.join(cmd)} exited with {code}:\n{err}")
    return usage.ru_maxrss * 1024  # Linux reports KiB


def main():
    if len(sys.argv) < 7:
        print(__doc__, file=sys.stderr)
        return 2
    rg1, scene, fidelity = sys.argv[1], sys.argv[2], sys.argv[3]
    low, high, bound = int(sys.argv[4]), int(sys.argv[5]), float(sys.argv[6])
    extra = sys.argv[7:]
    with open(scene, encoding="utf-8") as f:
        base = json.load(f)
    env = dict(os.environ)
    # ASan holds freed blocks in a quarantine (256 MiB by default), which would look like growth.
    if "ASAN_OPTIONS" in env or os.environ.get("RG1_SANITIZED"):
        env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":quarantine_size_mb=1:thread_local_quarantine_size_kb=64"
    peaks = {}
    with tempfile.TemporaryDirectory() as d:
        for n in (low, high):
            s = dict(base)
            s["frames"] = n
            path = os.path.join(d, f"frames_{n}.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(s, f)
            peaks[n] = peak_rss_bytes([rg1, "render", path, "--fidelity", fidelity, *extra], env)
    slope = (peaks[high] - peaks[low]) / (high - low)
    w, h = base.get("viewport", {}).get("width", 640), base.get("viewport", {}).get("height", 480)
    print(f"{fidelity}, {w}x{h}: peak {peaks[low] / 2**20:.1f} MiB at {low} frames, {peaks[high] / 2**20:.1f} MiB at "
          f"{high} frames: {slope:.0f} bytes per frame (bound {bound:.0f}; a frame is {w * h * 4} bytes)")
    if slope > bound:
        print("FAILED: memory grows with frames")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
