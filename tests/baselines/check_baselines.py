#!/usr/bin/env python3
"""Exact timing baselines: every scene in scenes/ through approx and rtl, every deterministic
number of the report compared with the checked-in value.

A cost-model, RTL or scheduling change that moves any cycle count fails here, and the change
becomes a reviewed diff of tests/baselines/timing.json:

    tests/baselines/check_baselines.py --rg1 build/sim/cli/rg1 --update   # rewrite
    tests/baselines/check_baselines.py --rg1 build/sim/cli/rg1            # check (CTest runs this)

Wall-clock figures (wall time, real-time factor, cycles per wall second) are left out: they are
the only numbers of a report that change from run to run.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

# Report keys whose values depend on the host machine, not on the model.
WALL_KEYS = {"wall_seconds", "real_time_factor", "cycles_per_second", "wall_ms", "wall"}
FIDELITIES = ("approx", "rtl")


def flatten(value, prefix, out):
    """Numeric and boolean leaves of a JSON value as {dotted.path: value}, wall keys left out."""
    if isinstance(value, dict):
        for k, v in value.items():
            if k in WALL_KEYS or k.startswith("wall_"):
                continue
            flatten(v, f"{prefix}.{k}" if prefix else k, out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            flatten(v, f"{prefix}[{i}]", out)
    elif isinstance(value, (bool, int, float)):
        out[prefix] = value


def measure(rg1, root, scene, fidelity, tmp):
    report = os.path.join(tmp, "report.json")
    cmd = [rg1, "render", os.path.join(root, scene), "--fidelity", fidelity, "--no-golden",
           "--report", report]
    env = dict(os.environ, SYSTEMC_DISABLE_COPYRIGHT_MESSAGE="1")
    run = subprocess.run(cmd, cwd=root, env=env, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {run.returncode}: {run.stderr.strip()}")
    with open(report) as f:
        data = json.load(f)
    flat = {}
    flatten(data, "", flat)
    return flat


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rg1", required=True, help="the rg1 binary")
    ap.add_argument("--baseline", default=os.path.join(here, "timing.json"))
    ap.add_argument("--update", action="store_true", help="rewrite the baseline file")
    args = ap.parse_args()

    scenes = sorted(f"scenes/{n}" for n in os.listdir(os.path.join(root, "scenes"))
                    if n.endswith(".json"))
    measured = {}
    with tempfile.TemporaryDirectory() as tmp:
        for scene in scenes:
            measured[scene] = {fid: measure(args.rg1, root, scene, fid, tmp) for fid in FIDELITIES}

    if args.update:
        with open(args.baseline, "w") as f:
            json.dump(measured, f, indent=1, sort_keys=True)
            f.write("\n")
        print(f"wrote {args.baseline}: {len(scenes)} scenes x {len(FIDELITIES)} fidelities")
        return 0

    try:
        with open(args.baseline) as f:
            expected = json.load(f)
    except FileNotFoundError:
        print(f"error: no baseline {args.baseline}; write it with --update", file=sys.stderr)
        return 1
    problems = []
    for scene in sorted(set(expected) | set(measured)):
        if scene not in measured:
            problems.append(f"{scene}: in the baseline but not in scenes/")
            continue
        if scene not in expected:
            problems.append(f"{scene}: new scene without a baseline")
            continue
        for fid in FIDELITIES:
            want, got = expected[scene].get(fid, {}), measured[scene][fid]
            for key in sorted(set(want) | set(got)):
                if want.get(key) != got.get(key):
                    problems.append(f"{scene} {fid} {key}: baseline {want.get(key)}, now {got.get(key)}")
    checked = sum(len(v) for s in measured.values() for v in s.values())
    if problems:
        for p in problems:
            print(p)
        print(f"{len(problems)} of {checked} numbers differ from {args.baseline}; if the change is "
              f"intended, rewrite it with: {sys.argv[0]} --rg1 {args.rg1} --update")
        return 1
    print(f"{checked} numbers over {len(scenes)} scenes x {len(FIDELITIES)} fidelities match the baseline")
    return 0


if __name__ == "__main__":
    sys.exit(main())
