#!/usr/bin/python3
"""Figures of an `auvnav compare` results folder, as PNG and SVG beside the data:
  success.png     success rate of each controller with its 95 % interval (Wilson)
  clearance.png   minimum clearance per task for every controller (the paper's Fig. 12)
  trajectories.png  3D tracks of every controller through one task's obstacles, and clearance
                  over time (when compare ran with --trajectories K)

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


def save(fig, stem):
    for ext in ("png", "svg"):
        tmp = f"{stem}.tmp.{ext}"
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, f"{stem}.{ext}")
    plt.close(fig)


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


def sphere(ax, c, r, color, alpha):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    ax.plot_surface(c[0] + r * np.cos(u) * np.sin(v), c[1] + r * np.sin(u) * np.sin(v), c[2] + r * np.cos(v),
                    color=color, alpha=alpha, linewidth=0)


def box_corners(b):
    """The 8 corners of a box (centre, half extents, yaw about the vertical) in NED."""
    c, h, yaw = np.array(b["center"]), np.array(b["half_extents"]), b["yaw"]
    rot = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return c + (signs * h) @ rot.T


def clip(points, bounds):
    return np.clip(points, bounds[0], bounds[1]) if bounds else points


def draw_box(ax, ax_plan, b, bounds):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    p = clip(box_corners(b), bounds)
    faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    ax.add_collection3d(Poly3DCollection([p[f] for f in faces], color="tan", alpha=0.25, lw=0.3,
                                         edgecolor="saddlebrown"))
    top = p[[0, 2, 6, 4, 0]]
    ax_plan.fill(top[:, 0], top[:, 1], color="tan", alpha=0.6, ec="saddlebrown", lw=0.5)


def draw_cylinder(ax, ax_plan, c, bounds):
    centre, axis = np.array(c["center"]), np.array(c["axis"]) / np.linalg.norm(c["axis"])
    helper = np.array([1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.array([0, 1.0, 0])
    e1 = np.cross(axis, helper)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    u, s = np.meshgrid(np.linspace(0, 2 * np.pi, 20), np.linspace(-c["half_length"], c["half_length"], 2))
    pts = (centre[:, None, None] + axis[:, None, None] * s
           + c["radius"] * (e1[:, None, None] * np.cos(u) + e2[:, None, None] * np.sin(u)))
    if bounds:
        for k in range(3):
            pts[k] = np.clip(pts[k], bounds[0][k], bounds[1][k])
    ax.plot_surface(pts[0], pts[1], pts[2], color="slategrey", alpha=0.3, linewidth=0)
    ax_plan.fill(pts[0].ravel()[np.r_[0:20, 39:19:-1]], pts[1].ravel()[np.r_[0:20, 39:19:-1]],
                 color="slategrey", alpha=0.6)


def trajectory_figure(folder, out):
    scene = json.load(open(os.path.join(folder, "scene.json")))
    tracks = {}
    for f in sorted(os.listdir(folder)):
        if f.endswith(".csv"):
            with open(os.path.join(folder, f), newline="") as h:
                # The file name is the controller's spec with '/' and '%' percent-encoded.
                tracks[urllib.parse.unquote(f[:-4])] = list(csv.DictReader(h))
    fig = plt.figure(figsize=(18, 5.5))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    plan = fig.add_subplot(1, 3, 2)
    bounds = scene.get("bounds")
    for s in scene["spheres"]:
        sphere(ax, s[:3], s[3], "grey", 0.35)
        plan.add_patch(plt.Circle(s[:2], s[3], color="grey", alpha=0.5))
    for b in scene.get("boxes", []):
        draw_box(ax, plan, b, bounds)
    for c in scene.get("cylinders", []):
        draw_cylinder(ax, plan, c, bounds)
    for m in scene["moving"]:
        sphere(ax, m["start"], m["radius"], "tab:red", 0.15)
        ax.plot([m["a"][0], m["b"][0]], [m["a"][1], m["b"][1]], [m["a"][2], m["b"][2]], "r--", lw=1)
    for name, rows in tracks.items():
        ax.plot([float(r["x_m"]) for r in rows], [float(r["y_m"]) for r in rows], [float(r["z_m"]) for r in rows], label=name)
    st = scene["start"]
    ax.scatter([st[0]], [st[1]], [st[2]], marker="s", color="b", s=40, label="start")
    for t in scene["targets"]:
        ax.scatter([t[0]], [t[1]], [t[2]], marker="^", color="g", s=60)
    ax.set(xlabel="north (m)", ylabel="east (m)", zlabel="depth (m)")
    ax.set_box_aspect([ax.get_xlim3d()[1] - ax.get_xlim3d()[0], ax.get_ylim3d()[1] - ax.get_ylim3d()[0],
                       ax.get_zlim3d()[1] - ax.get_zlim3d()[0]])
    ax.invert_zaxis()
    ax.legend(loc="upper left", fontsize=8)
    # Plan view: the tracks over every obstacle's footprint, moving spheres where they began.
    for m in scene["moving"]:
        plan.add_patch(plt.Circle(m["start"][:2], m["radius"], color="tab:red", alpha=0.25))
        plan.plot([m["a"][0], m["b"][0]], [m["a"][1], m["b"][1]], "r--", lw=1)
    for name, rows in tracks.items():
        plan.plot([float(r["x_m"]) for r in rows], [float(r["y_m"]) for r in rows], label=name)
    plan.scatter([st[0]], [st[1]], marker="s", color="b", s=40)
    for t in scene["targets"]:
        plan.scatter([t[0]], [t[1]], marker="^", color="g", s=60)
    if bounds:
        plan.set_xlim(bounds[0][0], bounds[1][0])
        plan.set_ylim(bounds[0][1], bounds[1][1])
    plan.set_aspect("equal")
    plan.set(xlabel="north (m)", ylabel="east (m)", title="plan view")
    plan.grid(alpha=0.3)
    ax2 = fig.add_subplot(1, 3, 3)
    for name, rows in tracks.items():
        ax2.plot([float(r["time_s"]) for r in rows], [min(float(r["clearance_m"]), 20) for r in rows], label=name)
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
        trajectory_figure(os.path.join(folder, "trajectories"), folder)
        made.append("trajectories")
    print("wrote " + ", ".join(f"{folder}/{m}.png" for m in made) + " (and .svg)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
