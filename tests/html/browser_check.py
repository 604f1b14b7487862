#!/usr/bin/env python3
"""Opens rg1's HTML reports in headless Chromium and fails unless every chart and image rendered.

Usage: browser_check.py RG1 OUT_DIR NAME CHARTS IMAGES -- RG1_ARGS...
Runs `RG1 RG1_ARGS... --html OUT_DIR/NAME.html` (the arguments name the subcommand and its
input), then loads the page with `chromium --headless --dump-dom`. It fails on any console
message of the page (Chromium logs them as CONSOLE lines with --enable-logging=stderr), and
unless the page's own check (sim/report/html_report.h) wrote data-status="ok" into #rg1-check:
every chart has points and ink on its canvas, every image decoded, no script error; and unless
the page holds CHARTS charts and IMAGES images (what the test expects of it). Exits 77
(ctest: skipped) when no Chromium is installed; scripts/setup.sh installs Debian's `chromium`.
Set RG1_CHROMIUM to use another binary.
"""
import os
import re
import shutil
import subprocess
import sys
import time


def find_chromium():
    for name in [os.environ.get("RG1_CHROMIUM", ""), "chromium", "chromium-browser", "google-chrome"]:
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def main():
    sep = sys.argv.index("--")
    rg1, out_dir, name, want_charts, want_images = sys.argv[1:sep]
    want_charts, want_images = int(want_charts), int(want_images)
    args = sys.argv[sep + 1:]
    browser = find_chromium()
    if not browser:
        print("SKIP: no Chromium found (install Debian's chromium: scripts/setup.sh), so the HTML report "
              "was not checked in a browser", flush=True)
        return 77
    os.makedirs(out_dir, exist_ok=True)
    page = os.path.abspath(os.path.join(out_dir, name + ".html"))
    if os.path.exists(page):
        os.remove(page)
    t0 = time.monotonic()
    subprocess.run([rg1, *args, "--html", page], check=True, stdout=subprocess.DEVNULL)
    t1 = time.monotonic()
    # A profile of its own per page, so parallel tests do not share one; no GPU or sandbox on CI
    # machines (root in a container), and a virtual-time budget so the page's load handler has
    # run before the DOM is dumped.
    profile = os.path.join(out_dir, name + ".profile")
    shutil.rmtree(profile, ignore_errors=True)
    cmd = [browser, "--headless", "--disable-gpu", "--no-sandbox", "--no-first-run", "--disable-extensions",
           "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0", "--window-size=1400,1000",
           "--virtual-time-budget=10000", "--dump-dom", "file://" + page]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    t2 = time.monotonic()
    shutil.rmtree(profile, ignore_errors=True)
    console = [l for l in p.stderr.splitlines() if ":CONSOLE" in l]
    m = re.search(r'<p id="rg1-check"([^>]*)>(.*?)</p>', p.stdout, re.S)
    size = os.path.getsize(page)
    print(f"{name}: {page}, {size} bytes; rg1 {t1 - t0:.2f} s, chromium {t2 - t1:.2f} s")
    failed = False
    if p.returncode != 0:
        print(f"FAIL: chromium exited with {p.returncode}:\n{p.stderr[-3000:]}")
        failed = True
    for line in console:
        print("FAIL: console message: " + line)
        failed = True
    if not m:
        print("FAIL: the page has no #rg1-check element in the DOM chromium dumped")
        return 1
    status = re.search(r'data-status="(\w+)"', m.group(1))
    print("page check: " + m.group(2).strip())
    if not status or status.group(1) != "ok":
        print(f"FAIL: page check status {status.group(1) if status else '?'}")
        failed = True
    charts = re.search(r'data-charts="(\d+)"', m.group(1))
    images = re.search(r'data-images="(\d+)"', m.group(1))
    if not charts or int(charts.group(1)) != want_charts:
        print(f"FAIL: expected {want_charts} charts on the page")
        failed = True
    if not images or int(images.group(1)) != want_images:
        print(f"FAIL: expected {want_images} images on the page")
        failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
