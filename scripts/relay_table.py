#!/usr/bin/env python3
"""Pivot the runs.csv of `antsar sweep relay-rules` into the README's table:
one row per maze, wall model and team size, one column per relay_rule x
relay_motion pair; each cell "closed/runs: mean Phase II ticks (mean ticks
per step of the S-T maze path)" over the chains that closed.

Usage: scripts/relay_table.py sweep-relay-rules/runs.csv
"""
import csv
import sys
from collections import defaultdict

PAIRS = [("home", "recruit"), ("paper", "recruit"), ("strict", "recruit"),
         ("home", "model"), ("paper", "model"), ("strict", "model")]


def main(path):
    cells = defaultdict(lambda: [0, 0, 0.0, 0.0])
    keys = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            row = (r["preset"], r["walls"], int(r["agents"]))
            if row not in keys:
                keys.append(row)
            c = cells[row + (r["relay_rule"], r["relay_motion"])]
            c[0] += 1
            if r["phase2.closed"] == "1":
                c[1] += 1
                c[2] += float(r["phase2.ticks"])
                c[3] += float(r["phase2.ticks_per_path"])
    head = ["maze", "walls", "agents"] + [f"{a} / {b}" for a, b in PAIRS]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * 3 + "---:|" * len(PAIRS))
    for row in sorted(keys, key=lambda k: (k[0], k[1], k[2])):
        out = [row[0], row[1], str(row[2])]
        for a, b in PAIRS:
            n, closed, ticks, ratio = cells[row + (a, b)]
            if n == 0:
                out.append("-")
            elif closed == 0:
                out.append(f"0/{n}")
            else:
                out.append(f"{closed}/{n}: {ticks / closed:.0f} ({ratio / closed:.1f})")
        print("| " + " | ".join(out) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
