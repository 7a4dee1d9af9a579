#!/usr/bin/python3
"""The two-head CQL recipe with two seeds. Left: success over the 1000 fresh validation tasks
(validation_dynamic.yaml --seed 777) at each flown checkpoint of seed 1 (runs/f32_*, then the
lower-rate branch runs/anneal_*; cql-heads-checkpoints and this folder) and of seed 2
(runs/seed2_16_*, then runs/seed2_anneal_*), beside sac and pid_apf (grey: sac's 95 % interval).
Right: each seed's route end (110k, models/cql_heads and models/cql_heads_seed2) on the four task
sets, beside the two sources. Reads the summary tables of this folder, cql-heads-checkpoints and
cql-failures-mixed-data, and for the paper's 100 tasks the episodes table of

    auvnav compare --suite examples/suites/dynamic100.yaml --episodes 1000 --threads 2 \
        --controllers sac,pid_apf,select:model=models/cql_heads_seed2,select:model=models/cql_heads --out DIR

    seeds.py DIR/episodes.csv

Writes seeds.png and seeds.svg here."""
import csv
import gzip
import pathlib
import re
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "seeds"  # the same ids each run, so the SVG is reproducible
import matplotlib.pyplot as plt  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
FIFTEEN = HERE.parent / "cql-heads-checkpoints"
SEVEN = HERE.parent / "cql-failures-mixed-data"

SEED_ROUTES = {  # label: (main-run pattern, lower-rate pattern), checkpoint in thousands
    "seed 1": (r"^select:model=runs/f32_(\d+)k$", r"^select:model=runs/anneal_(\d+)k$"),
    "seed 2": (r"^select:model=runs/seed2_16_(\d+)k$", r"^select:model=runs/seed2_anneal_(\d+)k$"),
}
END = {"seed 1": "select:model=models/cql_heads",
       "seed 2": "select:model=runs/seed2_anneal_110k"}


def summaries(*paths):
    out = {}
    for path in paths:
        for r in csv.DictReader(open(path)):
            out[r["controller"]] = r
    return out


def percent(row):
    return 100 * float(row["success_rate"])


def route_points(rows, main, lower):
    """A seed's route: the main run up to 100k, the lower-rate branch after it."""
    points = {}
    for name, r in rows.items():
        if (m := re.match(main, name)) and int(m.group(1)) <= 100:
            points[int(m.group(1))] = percent(r)
        elif (m := re.match(lower, name)) and int(m.group(1)) > 100:
            points[int(m.group(1))] = percent(r)
    return dict(sorted(points.items()))


def first_tasks(episodes, n):
    wins, seen = {}, {}
    opener = gzip.open if str(episodes).endswith(".gz") else open
    with opener(episodes, "rt") as f:
        for r in csv.DictReader(f):
            if int(r["task"]) < n:
                seen[r["controller"]] = seen.get(r["controller"], 0) + 1
                wins[r["controller"]] = wins.get(r["controller"], 0) + (r["status"] == "success")
    out = {c: 100 * wins[c] / seen[c] for c in seen}
    if "select:model=models/cql_heads_seed2" in out:  # the shipped folder of seed 2's route end
        out[END["seed 2"]] = out["select:model=models/cql_heads_seed2"]
    return out


def curves(ax):
    fresh = summaries(*sorted(FIFTEEN.glob("fresh1000-*.summary.csv")),
                      *sorted(HERE.glob("fresh1000-*.summary.csv")))
    sac = fresh["sac"]
    ax.axhspan(100 * float(sac["success_ci_low"]), 100 * float(sac["success_ci_high"]),
               color="grey", alpha=0.15)
    for name, style in (("sac", "--"), ("pid_apf", ":")):
        level = percent(fresh[name])
        ax.axhline(level, color="black", linewidth=0.9, linestyle=style,
                   label=f"{name} ({level:.1f} %)")
    for (label, (main, lower)), colour in zip(SEED_ROUTES.items(), ("tab:blue", "tab:red")):
        points = route_points(fresh, main, lower)
        ax.plot(list(points), list(points.values()), "-o", markersize=4, color=colour, label=label)
    ax.axvline(100, color="grey", linewidth=0.6)
    ax.text(101, 96.5, "learning rates / 5", fontsize=7, color="grey")
    ax.set_xlabel("updates (thousands)")
    ax.set_ylabel("success (%)")
    ax.set_ylim(88, 97)
    ax.set_title("1000 fresh validation tasks, checkpoint by checkpoint", fontsize=10)
    ax.legend(fontsize=7, loc="upper left")


def ends(ax):
    dynamic = summaries(HERE / "dynamic1000-seed2.summary.csv")
    first100 = first_tasks(EPISODES, 100)
    fresh = summaries(FIFTEEN / "fresh1000-a.summary.csv",
                      FIFTEEN / "fresh1000-anneal_110k.summary.csv",
                      HERE / "fresh1000-seed2_anneal_110k.summary.csv")
    valid = summaries(SEVEN / "validation400-sources.summary.csv",
                      FIFTEEN / "validation400-anneal_110k.summary.csv",
                      HERE / "validation400-seed2_anneal_110k.summary.csv")
    names = {"sac": ("sac",) * 4, "pid_apf": ("pid_apf",) * 4,
             "seed 1": (END["seed 1"], END["seed 1"], "select:model=runs/anneal_110k",
                        "select:model=runs/anneal_110k"),
             "seed 2": (END["seed 2"],) * 4}
    sets = ("dynamic100.yaml,\nthe paper's 100", "dynamic100.yaml,\ntasks 0-999",
            "1000 fresh\nvalidation", "400 validation")
    tables = (first100, {k: percent(v) for k, v in dynamic.items()},
              {k: percent(v) for k, v in fresh.items()}, {k: percent(v) for k, v in valid.items()})
    width = 0.2
    colours = {"sac": "dimgrey", "pid_apf": "silver", "seed 1": "tab:blue", "seed 2": "tab:red"}
    for i, (label, keys) in enumerate(names.items()):
        values = [table[key] for table, key in zip(tables, keys)]
        xs = [s + (i - 1.5) * width for s in range(len(sets))]
        ax.bar(xs, values, width, label=label, color=colours[label])
        for x, v in zip(xs, values):
            ax.text(x, v + 0.15, f"{v:.1f}", ha="center", fontsize=6, rotation=90)
    ax.axhline(95, color="black", linewidth=0.7, linestyle="--")
    ax.set_xticks(range(len(sets)), sets, fontsize=8)
    ax.set_ylim(85, 102)
    ax.set_title("each seed's route end (110k) beside the two sources", fontsize=10)
    ax.legend(fontsize=7, loc="upper center", ncol=4)


if len(sys.argv) != 2:
    sys.exit(__doc__)
EPISODES = sys.argv[1]
fig, (left, right) = plt.subplots(1, 2, figsize=(13, 4.6))
curves(left)
ends(right)
fig.suptitle("Two-head CQL (beta 1, float32), the same recipe with two seeds")
fig.tight_layout()
for ext in ("png", "svg"):
    fig.savefig(HERE / f"seeds.{ext}", dpi=120, metadata={"Date": None} if ext == "svg" else {})
