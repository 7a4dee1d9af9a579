#!/usr/bin/python3
"""Figures of an `auvnav compare` results folder, as PNG and SVG beside the data:
  success.png     success rate of each controller with its 95 % interval (Wilson)
  clearance.png   minimum clearance per task for every controller (the paper's Fig. 12)
  trajectories.png  the tracks of every controller through one task's world (trajectories/
                  scene.json, drawn by scene_drawing.py) in 3-D and in plan view, and clearance
                  over time (when compare ran with --trajectories K or --plots)

usage: apps/plot/plot_compare.py RESULTS_DIR
"""
import csv
import json
import os
import sys
import urllib.parse

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_drawing import (SceneError, draw_scene_3d, draw_scene_plan, finish_3d,  # noqa: E402
                           finish_plan, load_scene, moving_times, plan_plot, save)


def success_figure(summary, out):
    cs = summary["controllers"]
    names = [c["controller"] for c in cs]
    rate = [100 * c["success_rate"] for c in cs]
    lo = [max(0.0, 100 * (c["success_rate"] - c["success_ci95"][0])) for c in cs]
    hi = [max(0.0, 100 * (c["success_ci95"][1] - c["success_rate"])) for c in cs]
    # Many or long names (controller parameters) would overlap: widen and slant them.
    crowded = sum(len(n) for n in names) > 60
    fig, ax = plt.subplots(figsize=(max(6, 0.6 * len(names) + 2), 5.5 if crowded else 4))
    ax.bar(range(len(names)), rate, yerr=[lo, hi], capsize=6, color="#4c72b0")
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels(names, rotation=30 if crowded else 0, ha="right" if crowded else "center", fontsize=8 if crowded else 10)
    ax.set(ylabel="success (%)", ylim=(0, 100), title=f"{os.path.basename(summary['suite'])}: {summary['episodes']} tasks, 95 % intervals")
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    save(fig, os.path.join(out, "success"))


def clearance_figure(episodes, out):
    by = {}
    for r in episodes:
        by.setdefault(r["controller"], []).append((int(r["task"]), float(r["min_clearance_m"])))
    fig, ax = plt.subplots(figsize=(9, 4))
    for name, pts in by.items():
        pts.sort()
        ax.plot([p[0] for p in pts], [max(min(p[1], 20), -2) for p in pts], "o", ms=4, alpha=0.8, label=name)
    ax.axhline(0, color="k", lw=1)
    ax.set(xlabel="task", ylabel="minimum clearance (m)", title="minimum hull clearance per task (below 0: contact)")
    ax.legend()
    ax.grid(alpha=0.3)
    save(fig, os.path.join(out, "clearance"))


def trajectory_figure(folder, out):
    scene = load_scene(os.path.join(folder, "scene.json"))
    tracks = {}
    for f in sorted(os.listdir(folder)):
        if f.endswith(".csv"):
            path = os.path.join(folder, f)
            try:
                with open(path, newline="") as h:
                    # The file name is the controller's spec with '/' and '%' percent-encoded.
                    rows = list(csv.DictReader(h))
                track = {k: np.array([float(r[k]) for r in rows])
                         for k in ("time_s", "x_m", "y_m", "z_m", "clearance_m")}
            except (OSError, KeyError, ValueError) as e:
                sys.exit(f"plot_compare: {path}: expected a trajectory CSV with columns time_s, "
                         f"x_m, y_m, z_m, clearance_m ({e})")
            tracks[urllib.parse.unquote(f[:-4])] = track
    end = max((t["time_s"][-1] for t in tracks.values() if len(t["time_s"])), default=0.0)
    times = moving_times(end)
    fig = plt.figure(figsize=(18, 5.5))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    plan = fig.add_subplot(1, 3, 2)
    draw_scene_3d(ax, scene, times)
    draw_scene_plan(plan, scene, times)
    for name, t in tracks.items():
        ax.plot(t["x_m"], t["y_m"], t["z_m"], label=name)
        plan_plot(plan, t["x_m"], t["y_m"], label=name)
    finish_3d(ax, scene)
    ax.legend(loc="upper left", fontsize=8)
    finish_plan(plan, scene, "plan view" + (f", moving spheres at {', '.join(f'{t:.0f}' for t in times)} s"
                                            if scene["moving"] else ""))
    ax2 = fig.add_subplot(1, 3, 3)
    for name, t in tracks.items():
        ax2.plot(t["time_s"], np.minimum(t["clearance_m"], 20), label=name)
    ax2.axhline(0, color="k", lw=1)
    ax2.set(xlabel="time (s)", ylabel="clearance (m)", title="hull clearance over time")
    ax2.grid(alpha=0.3)
    ax2.legend()
    fig.tight_layout()
    save(fig, os.path.join(out, "trajectories"))


def main(folder):
    try:
        summary = json.load(open(os.path.join(folder, "summary.json")))
        with open(os.path.join(folder, "episodes.csv"), newline="") as h:
            episodes = list(csv.DictReader(h))
    except (OSError, ValueError) as e:
        sys.exit(f"plot_compare: {folder}: expected the results of auvnav compare ({e})")
    success_figure(summary, folder)
    clearance_figure(episodes, folder)
    made = ["success", "clearance"]
    if os.path.isdir(os.path.join(folder, "trajectories")):
        try:
            trajectory_figure(os.path.join(folder, "trajectories"), folder)
        except SceneError as e:
            sys.exit(f"plot_compare: {e}")
        made.append("trajectories")
    print("wrote " + ", ".join(f"{folder}/{m}.png" for m in made) + " (and .svg)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
