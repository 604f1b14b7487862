#!/usr/bin/env python3
"""Tunables.DocsUpToDate: the table of tunables in docs/exploration.md equals what the registry
(sim/render/tunables.cpp) prints with `rg1 chip --markdown`.

usage: check_tunables_doc.py RG1 DOC [--update]   (--update rewrites the table in DOC)
"""
import subprocess
import sys

BEGIN = "<!-- tunables: begin (generated from sim/render/tunables.cpp by tests/check_tunables_doc.py --update; do not edit) -->"
END = "<!-- tunables: end -->"


def main():
    rg1, doc = sys.argv[1:3]
    update = "--update" in sys.argv[3:]
    table = subprocess.run([rg1, "chip", "--markdown"], check=True, capture_output=True, text=True).stdout
    with open(doc) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        sys.exit(f"{doc}: the markers {BEGIN!r} and {END!r} are missing")
    head, rest = text.split(BEGIN, 1)
    body, tail = rest.split(END, 1)
    want = "\n" + table.strip("\n") + "\n\n"
    if body == want:
        return
    if update:
        with open(doc, "w") as f:
            f.write(head + BEGIN + want + END + tail)
        print(f"{doc}: table of tunables updated")
        return
    sys.exit(f"{doc}: the table of tunables is out of date; regenerate with\n"
             f"  python3 tests/check_tunables_doc.py {rg1} {doc} --update")


if __name__ == "__main__":
    main()
