#!/usr/bin/env python3
"""Sweep.ParetoPlot: `rg1 sweep-merge --pareto P` writes P.svg, a plot PLplot drew, that is
well-formed XML and shows every measured point of P.csv: one filled circle per point (PLplot
draws a filled arc as a filled polyline), the front's in the front colour, opaque, the dominated
ones in the dominated colour, faded (sim/render/pareto_plot.h).

usage: sweep_pareto_plot.py RG1 WORKDIR SCENE
"""
import csv
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

FRONT, DOMINATED = "#1F5FBF", "#888888"


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, f"{' '.join(cmd)}: exit {r.returncode}\n{r.stdout}{r.stderr}"
    return r.stdout


def main():
    rg1, work, scene = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    sweep = os.path.join(work, "sweep")
    # 2 AA modes x 2 clocks: the faster clock of each AA mode is on the front, the slower one not.
    run([rg1, "sweep", scene, "--set", "aa=none,quincunx", "--set", "clock_mhz=50,100", "--set", "width=64",
         "--set", "height=48", "--ideal", "2", "-j", "2", "--out-dir", sweep])
    prefix = os.path.join(work, "front")
    out = run([rg1, "sweep-merge", sweep, "--csv", os.path.join(work, "t.csv"), "--pareto", prefix])
    assert prefix + ".svg" in out, out
    with open(prefix + ".csv", newline="") as f:
        rows = list(csv.DictReader(f, strict=True))
    on = sum(r["front_frame_time"] == "true" for r in rows)
    assert len(rows) == 4 and 0 < on < 4, rows

    root = ET.parse(prefix + ".svg").getroot()  # raises on malformed XML
    assert root.tag.endswith("svg"), root.tag
    ns = "{http://www.w3.org/2000/svg}"
    filled = [e for e in root.iter(ns + "polyline") if e.get("fill") not in (None, "none")]
    front = [e for e in filled if e.get("fill").upper() == FRONT]
    faded = [e for e in filled if e.get("fill").upper() == DOMINATED]
    assert len(front) == on, f"{len(front)} front circles, the CSV has {on} front points"
    assert len(faded) == len(rows) - on, f"{len(faded)} faded circles, the CSV has {len(rows) - on} dominated points"
    assert all(float(e.get("fill-opacity")) == 1.0 for e in front)
    assert all(float(e.get("fill-opacity")) < 0.5 for e in faded)
    text = "".join("".join(t.itertext()) for t in root.iter(ns + "text"))
    assert "simulated frame time" in text and "Pareto front" in text, text[:200]
    print(f"ok: {prefix}.svg is valid SVG with {len(front)} front and {len(faded)} faded points, as {prefix}.csv says")
    return 0


if __name__ == "__main__":
    sys.exit(main())
