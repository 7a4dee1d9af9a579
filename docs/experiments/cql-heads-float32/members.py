#!/usr/bin/env python3
"""How often each member of a `select` controller flew, from compare's episodes.csv.

Reads the controller_note column (`member=decisions ... switches=N`) and prints, per controller
that wrote one, each member's share of the decisions over all episodes, over the successes and
over the failures, and the switches per episode.

    members.py DIR/episodes.csv [DIR2/episodes.csv ...]
"""
import csv
import statistics
import sys
from collections import defaultdict


def parse(note):
    counts = {}
    for token in note.split():
        name, _, value = token.rpartition("=")
        if not name:
            raise ValueError(f"expected member=count, got '{token}'")
        counts[name] = int(value)
    return counts


def main(files):
    rows = defaultdict(list)
    for path in files:
        with open(path, newline="") as f:
            for n, row in enumerate(csv.DictReader(f), start=2):
                note = row.get("controller_note") or ""
                if not note:
                    continue
                try:
                    rows[row["controller"]].append((row["status"] == "success", parse(note)))
                except ValueError as e:
                    sys.exit(f"members.py: {path}:{n}: {e}")
    if not rows:
        sys.exit("members.py: no episode has a controller_note (flown by select?)")
    for controller, episodes in rows.items():
        members = [m for m in episodes[0][1] if m != "switches"]
        print(f"{controller}: {len(episodes)} episodes, "
              f"{sum(ok for ok, _ in episodes)} successes")
        for label, keep in (("all", lambda ok: True), ("successes", bool),
                            ("failures", lambda ok: not ok)):
            chosen = [c for ok, c in episodes if keep(ok)]
            total = sum(sum(c[m] for m in members) for c in chosen)
            if not total:
                continue
            shares = "  ".join(f"{m} {100 * sum(c[m] for c in chosen) / total:5.1f} %"
                               for m in members)
            switches = statistics.median(c["switches"] for c in chosen)
            print(f"  {label:10s} ({len(chosen):3d}): {shares}  median switches {switches:g}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
