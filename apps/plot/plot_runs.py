#!/usr/bin/python3
"""Validation curves of several training runs in one figure:
    plot_runs.py OUT_STEM LABEL=RUN/eval.csv [LABEL=RUN/eval.csv ...]
writes OUT_STEM.png and OUT_STEM.svg (success solid, collisions dashed, against updates or
environment steps)."""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError("no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit("usage: plot_runs.py OUT_STEM LABEL=RUN/eval.csv [LABEL=RUN/eval.csv ...]")
    out = Path(sys.argv[1])
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for arg in sys.argv[2:]:
        label, path = arg.split("=", 1)
        try:
            e = read(path)
            x = "env_steps" if "env_steps" in e else "updates"
            success = [s / n for s, n in zip(e["successes"], e["episodes"])]
            collisions = [c / n for c, n in zip(e["collisions"], e["episodes"])]
        except (OSError, ValueError, KeyError) as err:
            sys.exit(f"plot_runs: {path}: expected eval.csv of auvnav train-sac or train-cql ({err})")
        line, = ax.plot(e[x], success, "o-", ms=3, label=f"{label} success")
        ax.plot(e[x], collisions, "x--", ms=3, color=line.get_color(), alpha=0.6)
    ax.set_xlabel(x.replace("_", " "))
    ax.set_ylabel("validation rate (dashed: collisions)")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    for ext in ("png", "svg"):  # written whole, then renamed into place
        tmp = out.with_name(out.name + f".tmp.{ext}")
        fig.savefig(tmp, dpi=110)
        tmp.replace(out.with_name(out.name + f".{ext}"))
    print(f"wrote {out}.png, {out}.svg")


if __name__ == "__main__":
    main()
