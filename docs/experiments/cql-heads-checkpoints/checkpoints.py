#!/usr/bin/env python3
"""Success at each checkpoint of the float32 two-head CQL run, beside sac's
and pid_apf's on the same tasks (grey: the 95 % interval of sac's figure). Left, the 400 tasks of
validation_dynamic.yaml that earlier choices were made on (validation400-*.summary.csv of this
folder and of cql-heads-float32); right, 1000 fresh tasks of the same generator (--seed 777,
fresh1000-*.summary.csv). Writes checkpoints.png and checkpoints.svg here."""
import csv
import pathlib
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
THIRTEEN = HERE.parent / "cql-heads-float32"

# What a controller spec is, by its pattern: (label, regex with the checkpoint in thousands).
SERIES = [
    ("switch between the heads (margin 1)", r"^select:model=runs/f32_(\d+)k$", "-o", "tab:blue"),
    ("the same, learning rates / 5 from 100k", r"^select:model=runs/anneal_(\d+)k$", "-s",
     "tab:cyan"),
    ("CQL's critics over behaviour clones", r"^select:model=runs/f32_(\d+)k:among=.*clone$", "--o",
     "tab:green"),
    ("pid_apf's head alone", r"^policy:model=runs/f32_(\d+)k/head-0$", ":^", "tab:orange"),
    ("sac's head alone", r"^policy:model=runs/f32_(\d+)k/head-1$", ":v", "tab:red"),
]


def rows(pattern, folders):
    for folder in folders:
        for path in sorted(folder.glob(pattern)):
            yield from csv.DictReader(open(path))


def panel(ax, summaries, title):
    points = {label: {} for label, *_ in SERIES}
    sources = {}
    for r in summaries:
        if r["controller"] in ("sac", "pid_apf"):
            sources[r["controller"]] = r
        for label, pattern, *_ in SERIES:
            if m := re.match(pattern, r["controller"]):
                points[label][int(m.group(1))] = 100 * float(r["success_rate"])
    sac = sources["sac"]
    ax.axhspan(100 * float(sac["success_ci_low"]), 100 * float(sac["success_ci_high"]),
               color="grey", alpha=0.15)
    for name, style in (("sac", "--"), ("pid_apf", ":")):
        level = 100 * float(sources[name]["success_rate"])
        ax.axhline(level, color="black", linewidth=0.9, linestyle=style,
                   label=f"{name} ({level:.2f} %)")
    for label, _, style, colour in SERIES:
        xs = sorted(points[label])
        if xs:
            ax.plot(xs, [points[label][x] for x in xs], style, markersize=4, color=colour,
                    label=label)
    ax.set_xlabel("updates (thousands)")
    ax.set_ylim(82, 97)
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7, loc="lower right")


fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.6), sharey=True)
panel(left, rows("validation400-*.summary.csv", (THIRTEEN, HERE)),
      "400 validation tasks (the set earlier choices were made on)")
panel(right, rows("fresh1000-*.summary.csv", (HERE,)), "1000 fresh tasks of the same generator")
left.set_ylabel("success (%)")
fig.suptitle("Two-head CQL (beta 1, float32), checkpoint by checkpoint")
fig.tight_layout()
for ext in ("png", "svg"):
    fig.savefig(HERE / f"checkpoints.{ext}", dpi=120)
