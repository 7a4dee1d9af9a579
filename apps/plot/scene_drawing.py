"""Drawing a mission's world (scene.json, written by `auvnav run` and `auvnav compare`) under its
tracks, for plot_trajectory.py and plot_compare.py.

Frames: NED, x north, y east, z down (m). The 3-D views keep x, y, z as north, east, depth with
the depth axis inverted (the surface on top); the plan views put east to the right and north up.

    scene = load_scene(path)                          # SceneError naming the file if unreadable
    times = moving_times(end_time)                    # when to show the moving spheres
    draw_scene_3d(ax3d, scene, times)                 # obstacles, start, targets
    ax3d.plot(*track_xyz(rows)) ...                   # the caller's tracks
    finish_3d(ax3d, scene)                            # limits, aspect, depth axis down, labels
    draw_scene_plan(ax, scene, times); plan_plot(ax, x, y); finish_plan(ax, scene)

What is drawn, from scene.json's keys (docs/mission-format.md, "Figures"): "spheres"
[[x, y, z, r]], "boxes" (centre, half extents, yaw about the vertical), "cylinders" (centre, unit
axis, radius, half length), "voxels" [[x, y, z, edge]] (map-file cells as cubes), "moving" (each
sphere at a few times along its sampled "track", faded, with the track's line), "start",
"targets" [[x, y, z, capture radius]], and "seabed" {"x0", "y0", "cell", "depth": [[...]]}
(depth[i][j] at x0 + i cell north, y0 + j cell east; null where there is none) when present.
"""
import json
import os

import numpy as np

OBSTACLE = "grey"
BOX = "tan"
BOX_EDGE = "saddlebrown"
CYLINDER = "slategrey"
MOVING = "tab:red"
TARGET = "tab:green"
START = "tab:blue"
VOXEL_MAP = "copper_r"  # map-file cells by depth: deeper is darker
SEABED_MAP = "terrain_r"


class SceneError(Exception):
    """A scene.json that cannot be read or does not hold a scene; the message names the file."""


def load_scene(path):
    try:
        with open(path) as f:
            scene = json.load(f)
    except OSError as e:
        raise SceneError(f"{path}: cannot be read: {e.strerror}") from e
    except ValueError as e:
        raise SceneError(f"{path}: not JSON ({e})") from e
    if not isinstance(scene, dict) or "start" not in scene or "targets" not in scene:
        raise SceneError(f"{path}: expected a scene (start, targets, obstacles) as auvnav run or "
                         "compare writes it")
    try:
        for key in ("spheres", "boxes", "cylinders", "moving", "voxels"):
            scene.setdefault(key, [])
            if not isinstance(scene[key], list):
                raise ValueError(f"'{key}' is not a list")
        scene["start"] = [float(v) for v in scene["start"][:3]]
        scene["targets"] = [[float(v) for v in t] for t in scene["targets"]]
        if scene["voxels"]:
            v = np.asarray(scene["voxels"], dtype=float)
            if v.ndim != 2 or v.shape[1] != 4:
                raise ValueError("'voxels' is not a list of [x, y, z, size]")
        if scene.get("seabed") is not None:
            s = scene["seabed"]
            d = np.asarray(s["depth"], dtype=float)  # null -> nan
            if d.ndim != 2 or float(s["cell"]) <= 0:
                raise ValueError("'seabed' needs x0, y0, a positive cell and a 2-D depth grid")
    except (KeyError, TypeError, ValueError, IndexError) as e:
        raise SceneError(f"{path}: malformed scene: {e}") from e
    return scene


def scene_beside(path):
    """The scene.json in the folder of `path` (a trajectory.csv), or None when there is none."""
    p = os.path.join(os.path.dirname(os.path.abspath(path)), "scene.json")
    return load_scene(p) if os.path.exists(p) else None


def moving_times(end_time, count=3):
    """`count` times from the start to `end_time` (s), at which the moving spheres are shown."""
    end_time = max(float(end_time), 0.0)
    return list(np.linspace(0.0, end_time, count)) if end_time > 0 else [0.0]


# ---------------------------------------------------------------------------------------------
# Geometry


def _bounds(scene):
    b = scene.get("bounds")
    return (np.asarray(b[0], float), np.asarray(b[1], float)) if b else None


def _clip(points, bounds):
    return np.clip(points, bounds[0], bounds[1]) if bounds is not None else points


def box_corners(b):
    """The 8 corners of a box (centre, half extents, yaw about the vertical) in NED."""
    c, h, yaw = np.array(b["center"], float), np.array(b["half_extents"], float), b.get("yaw", 0.0)
    rot = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return c + (signs * h) @ rot.T


def cylinder_rings(c, n=24):
    """Points (3, 2, n) of a cylinder's two end circles, for any axis."""
    centre = np.array(c["center"], float)
    axis = np.array(c["axis"], float)
    axis /= np.linalg.norm(axis)
    helper = np.array([1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.array([0, 1.0, 0])
    e1 = np.cross(axis, helper)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    u, s = np.meshgrid(np.linspace(0, 2 * np.pi, n), np.array([-1.0, 1.0]) * c["half_length"])
    return (centre[:, None, None] + axis[:, None, None] * s
            + c["radius"] * (e1[:, None, None] * np.cos(u) + e2[:, None, None] * np.sin(u)))


def convex_hull(points):
    """The convex hull of 2-D points (Andrew's monotone chain), counter-clockwise."""
    pts = sorted(set(map(tuple, np.round(np.asarray(points, float), 9))))
    if len(pts) <= 2:
        return np.array(pts)

    def half(seq):
        out = []
        for p in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(reversed(pts))
    return np.array(lower[:-1] + upper[:-1])


def moving_position(m, t):
    """A moving sphere's centre at time t (s), from its sampled track (else where it starts)."""
    tr = m.get("track")
    if not tr or not tr.get("t"):
        return np.array(m["start"], float)
    ts, xyz = np.asarray(tr["t"], float), np.asarray(tr["xyz"], float)
    return np.array([np.interp(t, ts, xyz[:, k]) for k in range(3)])


def moving_path(m):
    """The line a moving sphere travels: its sampled track, else its end points a and b."""
    tr = m.get("track")
    if tr and tr.get("xyz"):
        return np.asarray(tr["xyz"], float)
    if "a" in m and "b" in m:
        return np.array([m["a"], m["b"]], float)
    return np.array([m["start"]], float)


def _times_of(m, times):
    """The times a moving sphere is shown at: only where it starts without a sampled track."""
    return list(times) if m.get("track") and m["track"].get("t") else [0.0]


def _fades(n):
    """Opacities of n copies of a moving sphere, the latest the strongest."""
    return [0.12 + 0.28 * k / max(n - 1, 1) for k in range(n)]


def _visible_voxels(scene):
    """The voxels inside the workspace that are not hidden on all six sides by cells of their size
    (the inside of a solid block): (N, 4) x, y, z, edge."""
    v = np.asarray(scene.get("voxels") or [], float).reshape(-1, 4)
    if not len(v):
        return v
    b = _bounds(scene)
    if b is not None:
        half = v[:, 3:4] / 2
        inside = np.all((v[:, :3] + half >= b[0]) & (v[:, :3] - half <= b[1]), axis=1)
        v = v[inside]
    idx = np.floor(v[:, :3] / v[:, 3:4]).astype(np.int64)
    cells = {(s, *k) for s, k in zip(v[:, 3], map(tuple, idx))}
    keep = np.ones(len(v), bool)
    steps = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    for i, (s, k) in enumerate(zip(v[:, 3], idx)):
        keep[i] = not all((s, k[0] + d[0], k[1] + d[1], k[2] + d[2]) in cells for d in steps)
    return v[keep]


def _seabed_grid(scene):
    s = scene.get("seabed")
    if s is None:
        return None
    d = np.asarray(s["depth"], dtype=float)
    x = float(s["x0"]) + float(s["cell"]) * np.arange(d.shape[0])
    y = float(s["y0"]) + float(s["cell"]) * np.arange(d.shape[1])
    north, east = np.meshgrid(x, y, indexing="ij")
    return north, east, np.ma.masked_invalid(d)


# ---------------------------------------------------------------------------------------------
# 3-D view: x north, y east, z depth (inverted by finish_3d)


def _sphere_3d(ax, c, r, color, alpha):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    ax.plot_surface(c[0] + r * np.cos(u) * np.sin(v), c[1] + r * np.sin(u) * np.sin(v),
                    c[2] + r * np.cos(v), color=color, alpha=alpha, linewidth=0)


def draw_scene_3d(ax, scene, times=(0.0,)):
    """Everything of the scene in a 3-D axes: seabed, voxels, shapes, moving spheres at `times`,
    start and targets. Call finish_3d after the tracks."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    bounds = _bounds(scene)
    grid = _seabed_grid(scene)
    if grid is not None:
        ax.plot_surface(*grid, cmap=SEABED_MAP, alpha=0.55, linewidth=0, rstride=1, cstride=1)
    v = _visible_voxels(scene)
    if len(v):
        sc = ax.scatter(v[:, 0], v[:, 1], v[:, 2], marker="s", s=4, c=v[:, 2], cmap=VOXEL_MAP,
                        alpha=0.6, linewidths=0, depthshade=True, rasterized=True)
        ax._scene_voxels = (sc, v[:, 3])  # sized to the final scale by finish_3d
    for s in scene["spheres"]:
        _sphere_3d(ax, s[:3], s[3], OBSTACLE, 0.35)
    faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    for b in scene["boxes"]:
        p = _clip(box_corners(b), bounds)
        ax.add_collection3d(Poly3DCollection([p[f] for f in faces], facecolor=BOX, alpha=0.25,
                                             lw=0.3, edgecolor=BOX_EDGE))
        ax.auto_scale_xyz(p[:, 0], p[:, 1], p[:, 2], had_data=True)  # collections do not
    for c in scene["cylinders"]:
        pts = cylinder_rings(c)
        if bounds is not None:
            for k in range(3):
                pts[k] = np.clip(pts[k], bounds[0][k], bounds[1][k])
        ax.plot_surface(pts[0], pts[1], pts[2], color=CYLINDER, alpha=0.3, linewidth=0)
    for m in scene["moving"]:
        path = moving_path(m)
        ax.plot(path[:, 0], path[:, 1], path[:, 2], "--", color=MOVING, lw=1)
        shown = _times_of(m, times)
        for t, alpha in zip(shown, _fades(len(shown))):
            _sphere_3d(ax, moving_position(m, t), m["radius"], MOVING, alpha)
    st = scene["start"]
    ax.scatter([st[0]], [st[1]], [st[2]], marker="s", color=START, s=40, label="start")
    u = np.linspace(0, 2 * np.pi, 40)
    for k, t in enumerate(scene["targets"]):
        ax.scatter([t[0]], [t[1]], [t[2]], marker="^", color=TARGET, s=60,
                   label="targets" if k == 0 else None)
        if len(t) > 3:  # the capture radius, as a horizontal circle
            ax.plot(t[0] + t[3] * np.cos(u), t[1] + t[3] * np.sin(u), np.full_like(u, t[2]),
                    color=TARGET, lw=0.8)


def finish_3d(ax, scene):
    """Limits (what is drawn, within the workspace), equal scale on all axes, depth axis down,
    labels, and the voxels' markers sized to their cells at that scale."""
    lims = [list(ax.get_xlim3d()), list(ax.get_ylim3d()), list(ax.get_zlim3d())]
    bounds = _bounds(scene)
    if bounds is not None:
        for k in range(3):
            lims[k] = [max(min(lims[k]), bounds[0][k]), min(max(lims[k]), bounds[1][k])]
            if lims[k][1] <= lims[k][0]:
                lims[k] = [bounds[0][k], bounds[1][k]]
    ax.set_xlim3d(*lims[0])
    ax.set_ylim3d(*lims[1])
    ax.set_zlim3d(*lims[2])
    spans = [hi - lo for lo, hi in lims]
    ax.set_box_aspect(spans)
    ax.invert_zaxis()
    ax.set(xlabel="north (m)", ylabel="east (m)", zlabel="depth (m)")
    if hasattr(ax, "_scene_voxels"):
        sc, edge = ax._scene_voxels
        # Points per metre: the longest axis spans about 0.68 of the axes' width in the default
        # view.
        fig = ax.get_figure()
        width_pt = ax.get_position().width * fig.get_figwidth() * 72
        per_m = 0.68 * width_pt / max(spans)
        sc.set_sizes(np.maximum(edge * per_m, 0.8) ** 2)


# ---------------------------------------------------------------------------------------------
# Plan view: east to the right, north up


def plan_plot(ax, north, east, *args, **kwargs):
    """ax.plot of a track given in NED x (north) and y (east), in the plan view's frame."""
    return ax.plot(east, north, *args, **kwargs)


def draw_scene_plan(ax, scene, times=(0.0,)):
    """Footprints of the scene in a plan view (east right, north up): seabed depth, voxels by the
    depth of their shallowest cell, shapes, moving spheres at `times` with their tracks, start and
    numbered targets with their capture radius. Call finish_plan after the tracks."""
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection
    grid = _seabed_grid(scene)
    if grid is not None:
        north, east, depth = grid
        if depth.count() > 1 and np.ptp(depth.compressed()) > 0:
            filled = ax.contourf(east, north, depth, levels=12, cmap=SEABED_MAP, alpha=0.45)
            lines = ax.contour(east, north, depth, levels=filled.levels[::2], colors="k",
                               linewidths=0.4, alpha=0.6)
            ax.clabel(lines, fontsize=6, fmt="%g m")
        else:
            ax.pcolormesh(east, north, depth, cmap=SEABED_MAP, alpha=0.45, shading="nearest")
    v = np.asarray(scene.get("voxels") or [], float).reshape(-1, 4)
    if len(v):
        # One square per column of cells, coloured by the depth of its top (the shallowest cell).
        tops = {}
        for x, y, z, s in v:
            k = (s, np.floor(x / s), np.floor(y / s))
            tops[k] = min(tops.get(k, np.inf), z - s / 2)
        squares, depth = [], []
        for (s, i, j), top in tops.items():
            x0, y0 = i * s, j * s
            squares.append([(y0, x0), (y0 + s, x0), (y0 + s, x0 + s), (y0, x0 + s)])
            depth.append(top)
        pc = PolyCollection(squares, array=np.asarray(depth), cmap=VOXEL_MAP, alpha=0.7,
                            linewidths=0, rasterized=True)
        ax.add_collection(pc)
        ax.autoscale_view()
        bar = ax.get_figure().colorbar(pc, ax=ax, shrink=0.7, pad=0.02)
        bar.set_label("map cells: depth of the top (m)", fontsize=8)
        bar.ax.invert_yaxis()
    for s in scene["spheres"]:
        ax.add_patch(plt.Circle((s[1], s[0]), s[3], color=OBSTACLE, alpha=0.5))
    for b in scene["boxes"]:  # whole footprints: the axes crop them to the workspace
        hull = convex_hull(box_corners(b)[:, :2])
        ax.fill(hull[:, 1], hull[:, 0], color=BOX, alpha=0.6, ec=BOX_EDGE, lw=0.5)
    for c in scene["cylinders"]:
        pts = cylinder_rings(c)
        flat = np.stack([pts[0].ravel(), pts[1].ravel(), pts[2].ravel()], axis=1)
        hull = convex_hull(flat[:, :2])
        ax.fill(hull[:, 1], hull[:, 0], color=CYLINDER, alpha=0.6)
    for m in scene["moving"]:
        path = moving_path(m)
        ax.plot(path[:, 1], path[:, 0], "--", color=MOVING, lw=1)
        shown = _times_of(m, times)
        for t, alpha in zip(shown, _fades(len(shown))):
            p = moving_position(m, t)
            ax.add_patch(plt.Circle((p[1], p[0]), m["radius"], color=MOVING, alpha=alpha))
            if len(shown) > 1:
                ax.annotate(f"{t:.0f} s", (p[1], p[0]), fontsize=6, color=MOVING, ha="center",
                            va="center")
    st = scene["start"]
    ax.scatter([st[1]], [st[0]], marker="s", color=START, s=40, zorder=5)
    for k, t in enumerate(scene["targets"]):
        ax.scatter([t[1]], [t[0]], marker="^", color=TARGET, s=60, zorder=5)
        if len(t) > 3:
            ax.add_patch(plt.Circle((t[1], t[0]), t[3], fill=False, ls=":", color=TARGET))
        if len(scene["targets"]) > 1:
            ax.annotate(str(k + 1), (t[1], t[0]), xytext=(4, 4), textcoords="offset points",
                        fontsize=7, color="darkgreen")


def finish_plan(ax, scene=None, title="plan view"):
    """The workspace's limits when the scene has them, equal scale, labels, grid."""
    bounds = _bounds(scene) if scene else None
    if bounds is not None:
        ax.set_xlim(bounds[0][1], bounds[1][1])
        ax.set_ylim(bounds[0][0], bounds[1][0])
    ax.set_aspect("equal")
    ax.set(xlabel="east (m)", ylabel="north (m)", title=title)
    ax.grid(alpha=0.3)


def save(fig, stem, dpi=110):
    """PNG and SVG at `stem`, each written to a temporary file and renamed over the old one."""
    import matplotlib.pyplot as plt
    for ext in ("png", "svg"):
        tmp = f"{stem}.tmp.{ext}"
        fig.savefig(tmp, dpi=dpi)
        os.replace(tmp, f"{stem}.{ext}")
    plt.close(fig)
