#!/usr/bin/env python3
"""Validation curves (successes of the first 100 validation_dynamic tasks during
training). Left: behaviour clones of pid_apf from its clean flights (select-learned-members) and from its
clean and noisy flights. Right: CQL on sac's flights (models/cql) beside CQL on pid_apf's clean
and noisy flights with sac's. Writes curves.png and curves.svg beside this file."""
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
TEN = HERE.parent / "select-learned-members"
MODELS = HERE.parent.parent.parent / "models"


def curve(path, last=None):
    rows = [r for r in csv.DictReader(open(path)) if last is None or int(r["updates"]) <= last]
    return [int(r["updates"]) / 1000 for r in rows], [int(r["successes"]) for r in rows]


fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
left.plot(*curve(TEN / "bc-pid-300k.eval.csv", 100000), "-o", markersize=3,
          label="clone of pid_apf's clean flights")
left.plot(*curve(HERE / "bc-pid-noisy2-100k.eval.csv"), "-o", markersize=3,
          label="clone of pid_apf's flights, clean and noisy")
left.plot(*curve(HERE / "bc-pid-noisy2-seed2-100k.eval.csv"), "--o", markersize=3,
          color="tab:orange", label="the same, seed 2")
left.set_title("behaviour cloning of pid_apf")
right.plot(*curve(MODELS / "cql" / "eval.csv"), "-o", markersize=3,
           label="CQL, sac's flights (models/cql)")
right.plot(*curve(HERE / "cql-mix-noisy-stopped45k.eval.csv"), "-o", markersize=3,
           label="CQL, + pid_apf's clean and noisy flights")
right.plot(*curve(HERE / "cql-mix-noisy-sac-clone.eval.csv"), "-o", markersize=3,
           label="the same, cloning sac's rows only")
right.plot(*curve(HERE / "cql-sac-noisy.eval.csv"), "-o", markersize=3,
           label="CQL, sac's flights + sac's noisy flights")
right.set_title("CQL (models/cql's recipe)")
for ax in (left, right):
    for level, name, style in [(94, "pid_apf", ":"), (96, "sac", "--")]:
        ax.axhline(level, color="grey", linewidth=0.8, linestyle=style,
                   label=f"{name} on the same tasks ({level})")
    ax.set_xlabel("updates (thousands)")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=8, loc="lower right")
left.set_ylabel("successes of 100 validation tasks")
fig.tight_layout()
for ext in ("png", "svg"):
    fig.savefig(HERE / f"curves.{ext}", dpi=120)
