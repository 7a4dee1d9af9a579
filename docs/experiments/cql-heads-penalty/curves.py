#!/usr/bin/env python3
"""Validation curves of CQL with two heads: successes of the first 100 validation_dynamic tasks during
training, flown by the switching policy (the head the critics value most) of CQL with two heads,
one for pid_apf's flights and one for sac's, beside models/cql (one actor, sac's flights) and
the one-actor CQL on the same mixed data (noisy-flights). Writes curves.png and curves.svg here."""
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
ELEVEN = HERE.parent / "noisy-flights"
MODELS = HERE.parent.parent.parent / "models"


def curve(path):
    rows = list(csv.DictReader(open(path)))
    return [int(r["updates"]) / 1000 for r in rows], [int(r["successes"]) for r in rows]


fig, ax = plt.subplots(figsize=(7.5, 4.2))
ax.plot(*curve(MODELS / "cql" / "eval.csv"), "-", color="grey",
        label="models/cql (one actor, sac's flights)")
ax.plot(*curve(ELEVEN / "cql-mix-noisy-stopped45k.eval.csv"), "-o", markersize=3,
        color="tab:brown", label="one actor, mixed flights")
for name, label, style, colour in [
    ("heads-beta5-bc20k", "two heads, beta 5, warm start 20k", "-o", "tab:blue"),
    ("heads-beta5", "two heads, beta 5", "--o", "tab:orange"),
    ("heads-beta1", "two heads, beta 1 (to 120k)", "-s", "tab:green"),
    ("heads-beta1-seed2", "two heads, beta 1, seed 2", "--s", "tab:red"),
    ("heads-beta2", "two heads, beta 2", "-d", "tab:purple"),
    ("heads-beta025", "two heads, beta 0.25", "-^", "tab:olive"),
]:
    path = HERE / f"{name}.eval.csv"
    if path.exists():
        ax.plot(*curve(path), style, markersize=3, color=colour, label=label)
for level, name, style in [(94, "pid_apf", ":"), (96, "sac", "--")]:
    ax.axhline(level, color="black", linewidth=0.8, linestyle=style,
               label=f"{name} on the same tasks ({level})")
ax.set_xlabel("updates (thousands)")
ax.set_ylabel("successes of 100 validation tasks")
ax.set_ylim(0, 100)
ax.set_title("CQL with a switching actor of two heads (pid_apf's, sac's)")
ax.legend(fontsize=7.5, loc="lower right")
fig.tight_layout()
for ext in ("png", "svg"):
    fig.savefig(HERE / f"curves.{ext}", dpi=120)
