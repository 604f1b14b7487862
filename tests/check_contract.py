#!/usr/bin/env python3
"""Every test a contract document names must exist.

docs/arithmetic.md and docs/stability.md name, in their last column, the tests that hold each
row (`Suite.Name` or a `Suite.*` / `Suite.Prefix*` pattern). This script lists the tests of
the given GoogleTest binaries and fails for each named pattern that matches none, so a row can
not point at a test that was renamed or never written.
Usage: check_contract.py DOC... -- TEST_BINARY...
"""
import fnmatch
import re
import subprocess
import sys


def listed_tests(binary):
    out = subprocess.run([binary, "--gtest_list_tests"], check=True, capture_output=True, text=True).stdout
    tests, suite = [], None
    for line in out.splitlines():
        if not line.strip() or line.startswith("Running main"):
            continue
        if not line.startswith(" "):
            suite = line.split()[0].rstrip(".")
        else:
            tests.append(f"{suite}.{line.split()[0]}")
    return tests


def named_patterns(doc):
    pats = []
    for n, line in enumerate(open(doc, encoding="utf-8"), 1):
        if not line.startswith("|"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        for p in re.findall(r"`([A-Z][A-Za-z0-9]*\.[A-Za-z0-9_*]+)`", cells[-1]):
            pats.append((doc, n, p))
    return pats


def main():
    if "--" not in sys.argv:
        print(__doc__)
        return 2
    i = sys.argv.index("--")
    docs, binaries = sys.argv[1:i], sys.argv[i + 1:]
    tests = [t for b in binaries for t in listed_tests(b)]
    missing = [(d, n, p) for d in docs for (d, n, p) in named_patterns(d) if not fnmatch.filter(tests, p)]
    for d, n, p in missing:
        print(f"{d}:{n}: names test `{p}`, which does not exist")
    print(f"{len(tests)} tests listed; {'all named tests exist' if not missing else f'{len(missing)} missing'}")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
