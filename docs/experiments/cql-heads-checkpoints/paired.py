#!/usr/bin/env python3
"""Paired comparison of compare's episodes tables: for every controller, the tasks it succeeds on
where REFERENCE fails (won) and the reverse (lost), with the exact two-sided McNemar p-value.
Usage: paired.py REFERENCE EPISODES.csv[.gz] [MORE.csv[.gz] ...] (tables over the same tasks)."""
import csv
import gzip
import math
import sys


def rows(path):
    with (gzip.open(path, "rt") if path.endswith(".gz") else open(path)) as f:
        yield from csv.DictReader(f)


reference, paths = sys.argv[1], sys.argv[2:]
success = {}
for path in paths:
    for r in rows(path):
        success.setdefault(r["controller"], {})[r["task"]] = r["status"] == "success"
ref = success[reference]
for name, tasks in success.items():
    if name == reference:
        continue
    won = sum(ok and not ref[t] for t, ok in tasks.items())
    lost = sum(not ok and ref[t] for t, ok in tasks.items())
    n = won + lost
    p = min(1.0, 2 * sum(math.comb(n, i) for i in range(min(won, lost) + 1)) / 2**n) if n else 1.0
    print(f"{name}: {sum(tasks.values())}/{len(tasks)}; against {reference}: won {won}, "
          f"lost {lost}, p = {p:.3f}")
