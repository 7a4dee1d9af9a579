#!/usr/bin/python3
"""Plots a trajectory.csv written by `auvnav trial` (or any auvnav run): the track in plan view
and in depth, and the actuator commands over time. Writes PNG and SVG beside the CSV.

usage: apps/plot/plot_trajectory.py OUT_DIR/trajectory.csv
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"plot_trajectory: cannot read {path}: {e.strerror}")
    if not rows or "x_m" not in rows[0]:
        sys.exit(f"plot_trajectory: {path}: expected a trajectory CSV with columns time_s, x_m, ...")
    col = {k: [float(r[k]) for r in rows] for k in rows[0]}
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    ax[0].plot(col["y_m"], col["x_m"])
    ax[0].set(xlabel="east (m)", ylabel="north (m)", title="track, plan view", aspect="equal")
    ax[1].plot(col["time_s"], col["z_m"])
    ax[1].invert_yaxis()
    ax[1].set(xlabel="time (s)", ylabel="depth (m)", title="depth")
    ax[2].plot(col["time_s"], [57.2958 * v for v in col["rudder_rad"]], label="rudder (deg)")
    ax[2].plot(col["time_s"], [57.2958 * v for v in col["stern_plane_rad"]], label="stern plane (deg)")
    ax[2].plot(col["time_s"], col["thrust_N"], label="thrust (N)")
    ax[2].set(xlabel="time (s)", title="actuators")
    ax[2].legend()
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    stem = os.path.splitext(path)[0]
    for ext in ("png", "svg"):
        tmp = f"{stem}.tmp.{ext}"
        fig.savefig(tmp)
        os.replace(tmp, f"{stem}.{ext}")
    print(f"wrote {stem}.png and {stem}.svg")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
