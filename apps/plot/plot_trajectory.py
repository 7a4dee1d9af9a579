#!/usr/bin/python3
"""Plots a trajectory.csv written by `auvnav run` or `auvnav trial`: the track in 3-D and in plan
view, its depth and the actuators over time. With the scene.json that `auvnav run` writes beside
the CSV, the 3-D and plan views show the mission's world under the track (obstacles, map-file
cells, moving spheres at the start, middle and end of the flight, start, targets with their
capture radius; scene_drawing.py). Writes PNG and SVG beside the CSV (trajectory.png, .svg).

usage: apps/plot/plot_trajectory.py OUT_DIR/trajectory.csv
"""
import csv
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_drawing import (SceneError, draw_scene_3d, draw_scene_plan, finish_3d,  # noqa: E402
                           finish_plan, moving_times, plan_plot, save, scene_beside)


def main(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"plot_trajectory: cannot read {path}: {e.strerror}")
    needed = ("time_s", "x_m", "y_m", "z_m", "rudder_rad", "stern_plane_rad", "thrust_N")
    if not rows or any(k not in rows[0] for k in needed):
        sys.exit(f"plot_trajectory: {path}: expected a trajectory CSV with columns "
                 f"{', '.join(needed)}, ...")
    try:
        col = {k: np.array([float(r[k]) for r in rows]) for k in needed}
    except (TypeError, ValueError) as e:
        sys.exit(f"plot_trajectory: {path}: not a number in the trajectory ({e})")
    try:
        scene = scene_beside(path)
    except SceneError as e:
        sys.exit(f"plot_trajectory: {e}")
    times = moving_times(col["time_s"][-1])

    fig = plt.figure(figsize=(14, 10))
    ax3d = fig.add_subplot(2, 2, 1, projection="3d")
    plan = fig.add_subplot(2, 2, 2)
    depth = fig.add_subplot(2, 2, 3)
    act = fig.add_subplot(2, 2, 4)
    if scene:
        draw_scene_3d(ax3d, scene, times)
        draw_scene_plan(plan, scene, times)
    ax3d.plot(col["x_m"], col["y_m"], col["z_m"], color="tab:blue", label="track")
    ax3d.scatter([col["x_m"][-1]], [col["y_m"][-1]], [col["z_m"][-1]], marker="o", color="k",
                 s=20, label="end")
    finish_3d(ax3d, scene or {})
    ax3d.set_title("track, 3-D")
    ax3d.legend(loc="upper left", fontsize=8)
    plan_plot(plan, col["x_m"], col["y_m"], color="tab:blue")
    plan.scatter([col["y_m"][-1]], [col["x_m"][-1]], marker="o", color="k", s=20, zorder=6)
    title = "track, plan view"
    if scene and scene["moving"]:
        title += ", moving spheres at " + ", ".join(f"{t:.0f}" for t in times) + " s"
    finish_plan(plan, scene, title)

    depth.plot(col["time_s"], col["z_m"])
    depth.invert_yaxis()
    depth.set(xlabel="time (s)", ylabel="depth (m)", title="depth")
    act.plot(col["time_s"], np.degrees(col["rudder_rad"]), label="rudder (deg)")
    act.plot(col["time_s"], np.degrees(col["stern_plane_rad"]), label="stern plane (deg)")
    act.plot(col["time_s"], col["thrust_N"], label="thrust (N)")
    act.set(xlabel="time (s)", title="actuators")
    act.legend()
    for a in (depth, act):
        a.grid(alpha=0.3)
    fig.tight_layout()
    stem = os.path.splitext(path)[0]
    save(fig, stem, dpi=100)
    print(f"wrote {stem}.png and {stem}.svg")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
