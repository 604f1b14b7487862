#!/usr/bin/env python3
"""Runs a command and checks how it fails: its exit code and a text its output must contain
(stderr, or stdout where a subcommand reports there: rg1 compare writes its error into its report).

Usage: expect_exit.py CODE TEXT [--absent TEXT2] -- COMMAND [ARGS...]
With --absent, the output must not contain TEXT2 (a step that must not have run before the error).

A sanitizer report anywhere in the output fails the test as well, whatever the exit code, so
these tests hold the error paths of the tool in the ASan + UBSan suite too (docs/robustness.md).
"""
import subprocess
import sys


def main():
    args = sys.argv[1:]
    absent = None
    if len(args) >= 4 and args[2] == "--absent":
        absent = args[3]
        del args[2:4]
    if len(args) < 4 or args[2] != "--":
        print(__doc__, file=sys.stderr)
        return 2
    code, text, cmd = int(args[0]), args[1], args[3:]
    p = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True, errors="replace", timeout=300)
    out = p.stdout + p.stderr
    failures = []
    if p.returncode != code:
        failures.append(f"exit code {p.returncode}, expected {code}")
    if text not in out:
        failures.append(f"the output lacks {text!r}")
    if absent is not None and absent in out:
        failures.append(f"the output has {absent!r}")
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
