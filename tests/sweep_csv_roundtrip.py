#!/usr/bin/env python3
"""Sweep.CsvRoundTrip: a sweep with a failing point, merged, read back with Python's csv module.

Every field of the table must equal the value in the point's JSON result: integers exactly,
doubles bit for bit, booleans as true/false, error text with its commas and quotes intact.
The sweep must fail (exit 3) because a point failed, and pass with --keep-going.

usage: sweep_csv_roundtrip.py RG1 SCENE WORKDIR
"""
import csv
import glob
import json
import math
import os
import shutil
import subprocess
import sys


def flatten(j, at, out):
    if isinstance(j, dict):
        for k, v in j.items():
            flatten(v, k if not at else at + "." + k, out)
    elif isinstance(j, list):
        for i, v in enumerate(j):
            flatten(v, f"{at}[{i}]", out)
    else:
        out[at] = j


def same(cell, value):
    if value is None:
        return cell == ""
    if isinstance(value, bool):
        return cell == ("true" if value else "false")
    if isinstance(value, int):
        return cell == str(value)
    if isinstance(value, float):
        return float(cell) == value or (math.isnan(value) and math.isnan(float(cell)))
    return cell == value


def main():
    rg1, scene, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    out = os.path.join(work, "points")
    sweep = [rg1, "sweep", scene, "--set", "memory_mib=1,16", "--set", "pipes=1,2", "--set", "clock_mhz=1000", "--set", "width=640", "--set", "height=480", "--out-dir", out]
    r = subprocess.run(sweep, capture_output=True, text=True)
    assert r.returncode == 3, f"a failed point must fail the sweep, got {r.returncode}\n{r.stdout}{r.stderr}"
    assert "2 failed" in r.stdout, r.stdout
    r = subprocess.run(sweep + ["--keep-going"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    table = os.path.join(work, "table.csv")
    r = subprocess.run([rg1, "sweep-merge", out, "--csv", table], capture_output=True, text=True)
    assert r.returncode == 3, f"the merge of failed points must fail, got {r.returncode}\n{r.stderr}"
    assert "2 points failed" in r.stderr, r.stderr

    points = {}
    for p in glob.glob(os.path.join(out, "point_*.json")):
        with open(p) as f:
            j = json.load(f)
        points[j["index"]] = j
    with open(table, newline="") as f:
        rows = list(csv.reader(f, strict=True))
    header, body = rows[0], rows[1:]
    assert len(body) == len(points) == 4, (len(body), len(points))
    checked = 0
    for row in body:
        assert len(row) == len(header), f"{len(row)} fields under a {len(header)}-column header: {row}"
        cell = dict(zip(header, row))
        j = points[int(cell["index"])]
        assert cell["status"] == j["status"], (cell["status"], j["status"])
        for name, v in j["params"].items():
            assert cell[name] == v, (name, cell[name], v)
        values = {}
        rest = {k: v for k, v in j.items() if k not in ("params", "index", "scene", "points", "error", "status", "config", "version", "scene_crc32")}
        flatten(rest, "", values)
        for name in header[2 + len(j["params"]):-1]:
            v = values.get(name)
            assert same(cell[name], v), f"point {j['index']} {name}: table {cell[name]!r}, result {v!r}"
            checked += v is not None
        assert cell["error"] == j.get("error", ""), (cell["error"], j.get("error"))
    failed = [row for row in body if row[1] == "failed"]
    assert len(failed) == 2 and all("out of video memory" in row[-1] for row in failed), failed
    assert any("," in row[-1] for row in failed), "the test needs error text with a comma to test quoting"
    assert any(isinstance(v, int) and v > 1_000_000 for j in points.values() for v in [j.get("cycles", 0)]), \
        "the test needs a cycle count above a million to test exact integers"
    print(f"Sweep.CsvRoundTrip: {len(body)} rows, {checked} values equal to their JSON results")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
