#!/usr/bin/env python3
"""Opens rg1's HTML reports in headless Chromium and fails unless every chart and image rendered.

Usage: browser_check.py OUT_DIR NAME:CHARTS:IMAGES[:REGIONS]...
Each OUT_DIR/NAME.html (written by `rg1 ... --html`) is loaded, all of them at once in one
Chromium run (`chromium --headless --dump-dom` on an index page that holds each in an iframe:
Chromium's start-up is most of the time). The test fails on any console message of a page
(Chromium logs them as CONSOLE lines with --enable-logging=stderr), and unless each page's own
check (sim/report/html_report.h) reported "ok" (every chart has points and ink on its canvas,
every image decoded, every region's bar and timeline marks drawn, no script error) with CHARTS
charts and IMAGES images, and at least REGIONS regions (draws, clears, resolves, swaps) marked on
the timeline, each wider than 3 px found in its colour on every timeline chart. Exits 77 (ctest:
skipped) when no Chromium is installed; scripts/setup.sh installs Debian's `chromium`. Set
RG1_CHROMIUM to use another binary.
"""
import html
import json
import os
import re
import shutil
import subprocess
import sys
import time

INDEX = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>rg1 HTML report check</title></head><body>
<pre id="verdict" data-done="no"></pre>
{frames}
<script>
var names = {names}, got = {{}};
window.addEventListener('message', function (e) {{
  var frames = document.querySelectorAll('iframe');
  for (var i = 0; i < frames.length; i++)
    if (frames[i].contentWindow === e.source && e.data && e.data.rg1Check) got[names[i]] = e.data;
  var v = document.getElementById('verdict');
  v.textContent = JSON.stringify(got);
  if (Object.keys(got).length === names.length) v.setAttribute('data-done', 'yes');
}});
</script>
</body></html>
"""


def find_chromium():
    for name in [os.environ.get("RG1_CHROMIUM", ""), "chromium", "chromium-browser", "google-chrome"]:
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def main():
    out_dir = os.path.abspath(sys.argv[1])
    pages = []
    for spec in sys.argv[2:]:
        name, charts, images, *regions = spec.split(":")
        pages.append((name, int(charts), int(images), int(regions[0]) if regions else 0))
    browser = find_chromium()
    if not browser:
        print("SKIP: no Chromium found (install Debian's chromium: scripts/setup.sh), so the HTML reports "
              "were not checked in a browser", flush=True)
        return 77
    failed = False
    for name, *_ in pages:
        path = os.path.join(out_dir, name + ".html")
        if not os.path.exists(path):
            print(f"FAIL: {path} was not written")
            return 1
        print(f"{name}.html: {os.path.getsize(path)} bytes")
    frames = "\n".join(f'<iframe src="{html.escape(n)}.html" width="1400" height="900"></iframe>' for n, *_ in pages)
    index = os.path.join(out_dir, "check_index.html")
    with open(index, "w") as f:
        f.write(INDEX.format(frames=frames, names=json.dumps([n for n, *_ in pages])))
    # A profile of its own, no GPU or sandbox (CI runs as root in a container), and a virtual-time
    # budget so every page's load handler has run before the DOM is dumped.
    profile = os.path.join(out_dir, "chromium-profile")
    shutil.rmtree(profile, ignore_errors=True)
    cmd = [browser, "--headless", "--disable-gpu", "--no-sandbox", "--no-first-run", "--disable-extensions",
           "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0", "--window-size=1400,1000",
           "--virtual-time-budget=5000", "--dump-dom", "file://" + index]
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    print(f"chromium: {time.monotonic() - t0:.2f} s for {len(pages)} pages")
    shutil.rmtree(profile, ignore_errors=True)
    if p.returncode != 0:
        print(f"FAIL: chromium exited with {p.returncode}:\n{p.stderr[-3000:]}")
        failed = True
    for line in p.stderr.splitlines():
        if ":CONSOLE" in line:
            print("FAIL: console message: " + line)
            failed = True
    m = re.search(r'<pre id="verdict" data-done="(\w+)">(.*?)</pre>', p.stdout, re.S)
    if not m:
        print("FAIL: no verdict in the DOM chromium dumped")
        return 1
    got = json.loads(html.unescape(m.group(2)) or "{}")
    for name, charts, images, regions in pages:
        v = got.get(name)
        if not v:
            print(f"FAIL: {name}.html never reported its check (a script did not run)")
            failed = True
            continue
        print(f"{name}.html: {v['text']}")
        if v["rg1Check"] != "ok":
            failed = True
        if v["charts"] != charts or v["images"] != images:
            print(f"FAIL: {name}.html has {v['charts']} charts and {v['images']} images, expected {charts} and {images}")
            failed = True
        if v["regions"] < regions or (regions and not v["marks"]):
            print(f"FAIL: {name}.html marked {v['regions']} regions ({v['marks']} sampled), expected at least {regions}")
            failed = True
    print("FAILED" if failed else "ok: every page rendered every chart, image and region mark, no console message")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
