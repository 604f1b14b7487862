#!/usr/bin/env python3
"""CliCalibrate.FitsZAndColourToTheRtl: rg1 calibrate on two scenes writes a chip file that
rg1 render --chip loads, whose setup, fog, Z-unit, colour-write and memory busy cycles after the
fit are within 1 % of the RTL on the training scenes (their RTL is a fixed cost per piece or span
plus a sample a clock, and the memory model charges the controller's words and rows), and that
lists its before/after tables under _calibration.

usage: calibrate_fit.py RG1 OUT_DIR TRAIN_SCENE... """
import json
import os
import subprocess
import sys


def main():
    rg1, out_dir, scenes = sys.argv[1], sys.argv[2], sys.argv[3:]
    os.makedirs(out_dir, exist_ok=True)
    chip = os.path.join(out_dir, "calibrated.json")
    subprocess.run([rg1, "calibrate", *scenes, "--out", chip], check=True, capture_output=True)
    c = json.load(open(chip))
    train = c["_calibration"]["train"]
    if sorted(train) != sorted(scenes):
        sys.exit(f"training scenes in the file {sorted(train)} != {sorted(scenes)}")
    for s, units in train.items():
        for u in ("setup", "fog", "zunit", "color", "memory"):
            e = units[u]["after_error_pct"]
            if abs(e) > 1.0:
                sys.exit(f"{s}: {u} after the fit is {e:+.2f} % from the RTL")
    subprocess.run([rg1, "render", scenes[0], "--chip", chip, "--no-golden", "--fidelity", "approx"], check=True,
                   capture_output=True)
    print("calibrate: fitted and loaded")


if __name__ == "__main__":
    main()
