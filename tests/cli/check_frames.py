#!/usr/bin/env python3
"""`rg1 render SCENE --check` on the first FRAMES frames of a scene: exit 0 (every frame within the
contract's bound of the golden model) and the worst frame's verdict printed.

Usage: check_frames.py RG1 SCENE FRAMES [rg1 render options...]
The scene's "frames" becomes FRAMES in a copy in a temporary folder (an OBJ path relative to the
scene would not resolve there; the spin scenes' meshes are built in), or the scene itself runs
when FRAMES is its own count. RG1_SPIN_FRAMES, when set, caps FRAMES:
the ASan + UBSan suite runs fewer frames (scripts/test.sh --sanitize), the plain suite all of them.
"""
import json
import os
import subprocess
import sys
import tempfile


def main():
    if len(sys.argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    rg1, scene, frames = sys.argv[1], sys.argv[2], int(sys.argv[3])
    extra = sys.argv[4:]
    cap = os.environ.get("RG1_SPIN_FRAMES")
    if cap:
        frames = min(frames, int(cap))
    with open(scene, encoding="utf-8") as f:
        s = json.load(f)
    with tempfile.TemporaryDirectory() as d:
        path = scene
        if s.get("frames", 1) != frames:
            s["frames"] = frames
            path = os.path.join(d, os.path.basename(scene))
            with open(path, "w", encoding="utf-8") as f:
                json.dump(s, f)
        cmd = [rg1, "render", path, "--check", *extra]
        p = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True, errors="replace", timeout=1800)
    verdict = [line.strip() for line in p.stdout.splitlines() if "bound" in line]
    print(f"{os.path.basename(scene)}, {frames} frames, {' '.join(extra)}: exit {p.returncode}")
    print("\n".join(verdict))
    if p.returncode != 0:
        print("command:", " ".join(cmd))
        print("--- stdout ---\n" + p.stdout + "--- stderr ---\n" + p.stderr)
        print("FAILED: a frame is out of the bound" if p.returncode == 2 else "FAILED")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
