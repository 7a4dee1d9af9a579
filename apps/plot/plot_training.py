#!/usr/bin/python3
"""Training curves of auvnav train-sac or train-cql: DIR/train.csv and DIR/eval.csv -> DIR/training.png."""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_training.py RUN_DIR (with train.csv, eval.csv)")
    run = Path(sys.argv[1])
    try:
        train = read(run / "train.csv")
        evals = read(run / "eval.csv") if (run / "eval.csv").exists() else {}
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"plot_training: {run}: expected train.csv of auvnav train-sac or train-cql ({e})")
    x = "env_steps" if "env_steps" in train else "updates"
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8))
    if "success_mean100" in train:
        axes[0].plot(train[x], train["success_mean100"], label="training episodes (last 100)")
    if evals:
        axes[0].plot(evals[x], [s / n for s, n in zip(evals["successes"], evals["episodes"])],
                     "o-", label="validation (greedy)")
        axes[0].plot(evals[x], [c / n for c, n in zip(evals["collisions"], evals["episodes"])],
                     "x--", label="validation collisions")
    axes[0].set_ylabel("rate")
    axes[0].set_ylim(-0.02, 1.02)
    axes[0].legend(fontsize=8)
    # IQL's runs (train-cql with an iql section) log the value's loss and no temperature.
    iql = "value_loss" in train and any(v != 0 for v in train["value_loss"])
    if "return_mean100" in train:
        axes[1].plot(train[x], train["return_mean100"])
        axes[1].set_ylabel("return (last 100 episodes)")
    else:
        axes[1].plot(train[x], train["q_mean"])
        axes[1].set_ylabel("mean Q of the logged actions" if iql else "mean Q of the policy's actions")
    if iql:  # no temperature and no penalty: the value's expectile loss instead
        axes[2].plot(train[x], train["value_loss"], label="value (expectile) loss")
    else:
        axes[2].plot(train[x], train["alpha"], label="alpha")
    if "cql_gap" in train and not iql:
        axes[2].plot(train[x], train["cql_gap"], label="CQL gap")
    axes[2].set_yscale("symlog", linthresh=1e-2)
    axes[2].legend(fontsize=8)
    for a in axes:
        a.set_xlabel(x.replace("_", " "))
        a.grid(alpha=0.3)
    fig.suptitle(str(run))
    fig.tight_layout()
    for ext in ("png", "svg"):  # written whole, then renamed into place
        tmp = run / f"training.tmp.{ext}"
        fig.savefig(tmp, dpi=110)
        tmp.replace(run / f"training.{ext}")
    print(f"wrote {run / 'training.png'}")


if __name__ == "__main__":
    main()
