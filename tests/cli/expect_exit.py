#!/usr/bin/env python3
"""Runs a command and checks how it fails: its exit code and a text its output must contain
(stderr, or stdout where a subcommand reports there: rg1 compare writes its error into its report).

Usage: expect_exit.py CODE TEXT -- COMMAND [ARGS...]

A sanitizer report anywhere in the output fails the test as well, whatever the exit code, so
these tests hold the error paths of the tool in the ASan + UBSan suite too (docs/robustness.md).
"""
import subprocess
import sys


def main():
    if len(sys.argv) < 5 or sys.argv[3] != "--":
        print(__doc__, file=sys.stderr)
        return 2
    code, text, cmd = int(sys.argv[1]), sys.argv[2], sys.argv[4:]
    p = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True, errors="replace", timeout=300)
    out = p.stdout + p.stderr
    failures = []
    if p.returncode != code:
        failures.append(f"exit code {p.returncode}, expected {code}")
    if text not in out:
        failures.append(f"the output lacks {text!r}")
    for marker in ("AddressSanitizer", "LeakSanitizer", "runtime error:", "terminate called"):
        if marker in out:
            failures.append(f"output has a {marker!r} report")
    if failures:
        print("command:", " ".join(cmd))
        print("--- stdout ---\n" + p.stdout + "--- stderr ---\n" + p.stderr)
        print("FAILED: " + "; ".join(failures))
        return 1
    last = out.strip().splitlines()[-1] if out.strip() else ""
    print(f"ok: exit {p.returncode}: {last}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
