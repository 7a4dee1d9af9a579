#!/usr/bin/env python3
"""Validation curves of the max-Q runs cloning sac's rows only beside those of
iql-single-policies (cloning every row), resumed from models/iql's run at 300k: successes of 400 tasks every 5k.
Writes curves.png and curves.svg beside this file."""
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
NINE = HERE.parent / "iql-single-policies"


def curve(path):
    rows = list(csv.DictReader(open(path)))
    return [int(r["updates"]) / 1000 for r in rows], [int(r["successes"]) / 4 for r in rows]


fig, ax = plt.subplots(figsize=(7, 4))
for bc, colour in [("0.05", "tab:blue"), ("0.1", "tab:orange")]:
    ax.plot(*curve(NINE / f"maxq-bc{bc}.eval.csv"), "--", color=colour,
            label=f"bc {bc}, every row")
    ax.plot(*curve(HERE / f"sacanchor-bc{bc}.eval.csv"), "-o", color=colour, markersize=3,
            label=f"bc {bc}, sac's rows only")
for bc, colour in [("0.2", "tab:green"), ("0.4", "tab:red")]:
    ax.plot(*curve(HERE / f"sacanchor-bc{bc}.eval.csv"), "-o", color=colour, markersize=3,
            label=f"bc {bc}, sac's rows only")
for level, name in [(93.75, "sac"), (90.75, "pid_apf"), (95.5, "select")]:
    ax.axhline(level, color="grey", linewidth=0.8, linestyle=":")
    ax.text(340.4, level - 0.15, name, color="grey", fontsize=8)
ax.set_xlabel("updates (thousands), resumed from models/iql's run at 300k")
ax.set_ylabel("success over 400 validation tasks (%)")
ax.set_ylim(88, 97)
ax.set_xlim(304, 343.5)
ax.legend(fontsize=7, ncol=2, loc="lower right")
fig.tight_layout()
for ext in ("png", "svg"):
    fig.savefig(HERE / f"curves.{ext}", dpi=120)
