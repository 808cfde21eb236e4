#!/usr/bin/python3
"""A plan view as a static picture (PNG or PDF, matplotlib): the data of an mgs_plan --view page.

    /usr/bin/python3 scripts/plan_figure.py PLAN.html [--out PLAN.png] [--poses 2] [--title TEXT]
        [--view ELEV,AZIM] [--no-search]

Left: the scene in 3D with the robot's collision shapes at the start (green), the goal (purple) and --poses
poses along the path (orange, evenly spaced), and the end-effector path (black). Right, seen from above:
the search (end-effector positions of the expanded states, coloured by the sub-graph that expanded them for
MGS, by order for the other planners), the sub-graph roots (stars; hollow once merged), the path, and for
MGS with workspace roots the BFS heuristic field at the goal's height (dark: occupied cells). The page's
notes ("no path: ...", "the scene has no obstacles", ...) are printed under the title.

benchmark_report.py --path-figure draws the views that mgs_benchmark --view wrote with the same code.
The data format is in docs/viewer.md.
"""
import argparse
import base64
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

FORMAT = "ompl_mgs.plan_view"
VERSION = 1
PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22",
           "#17becf", "#393b79", "#ad494a", "#637939", "#8c6d31", "#843c39", "#7b4173"]
COLOURS = {"obstacle": "#8a9bb0", "start": "#2e9d4f", "goal": "#7a3fb8", "path": "#e8742a"}
LIGHT = np.array([0.35, -0.5, 0.8]) / np.linalg.norm([0.35, -0.5, 0.8])


class ViewError(Exception):
    """The file is not a plan view this script reads."""


def load_view(path):
    """The data of a plan view page (or of the JSON alone)."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise ViewError("%s: cannot read it (%s)" % (path, e.strerror))
    match = re.search(r'<script type="application/json" id="plan-data">(.*?)</script>', text, re.S)
    try:
        data = json.loads(match.group(1) if match else text)
    except ValueError as e:
        raise ViewError("%s: no plan view data in it (%s)" % (path, e))
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ViewError("%s: not an ompl_mgs plan view" % path)
    if data.get("version") != VERSION:
        raise ViewError("%s: plan view format version %s, this script reads %d" % (path, data.get("version"), VERSION))
    return data


def array(text, dtype, columns=None):
    values = np.frombuffer(base64.b64decode(text or ""), dtype=np.dtype(dtype).newbyteorder("<"))
    return values.reshape(-1, columns) if columns else values


# --- shapes as triangles --------------------------------------------------------------------------------------

def box_triangles(sx, sy, sz, centre=(0.0, 0.0, 0.0)):
    c = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float) * [sx / 2, sy / 2, sz / 2]
    c += centre
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return np.array([[c[q[0]], c[q[i]], c[q[i + 1]]] for q in quads for i in (1, 2)])


def revolved_triangles(profile, segments=16):
    """A solid of revolution about z from (radius, z) profile points, as triangles."""
    angles = np.linspace(0, 2 * math.pi, segments + 1)
    rings = [np.stack([r * np.cos(angles), r * np.sin(angles), np.full_like(angles, z)], axis=1) for r, z in profile]
    triangles = []
    for a, b in zip(rings[:-1], rings[1:]):
        for i in range(segments):
            triangles.append([a[i], a[i + 1], b[i + 1]])
            triangles.append([a[i], b[i + 1], b[i]])
    return np.array(triangles)


def cap_profile(radius, z0, direction, steps=4):
    """The profile of a hemisphere of radius at z0 bulging in direction (+1 or -1)."""
    return [(radius * math.cos(t), z0 + direction * radius * math.sin(t))
            for t in np.linspace(0, math.pi / 2, steps + 1)]


def shape_triangles(shape):
    """The triangles of a plan view shape in its own frame (None for shapes without a finite form)."""
    kind, s = shape["kind"], shape["size"]
    if kind == "box":
        return box_triangles(*s)
    if kind == "sphere":
        return revolved_triangles(cap_profile(s[0], 0, -1)[::-1] + cap_profile(s[0], 0, 1)[1:])
    if kind == "ellipsoid":
        return revolved_triangles(cap_profile(1, 0, -1)[::-1] + cap_profile(1, 0, 1)[1:]) * np.array(s)
    if kind == "cylinder":
        r, h = s
        return revolved_triangles([(0, -h / 2), (r, -h / 2), (r, h / 2), (0, h / 2)])
    if kind == "capsule":
        r, h = s
        return revolved_triangles(cap_profile(r, -h / 2, -1)[::-1] + cap_profile(r, h / 2, 1))
    if kind == "cone":
        r, h = s
        return revolved_triangles([(0, -h / 2), (r, -h / 2), (0, h / 2)])
    if kind == "mesh":
        vertices = array(shape["vertices"], np.float32, 3).astype(float)
        return vertices[array(shape["triangles"], np.uint32, 3)]
    if kind == "bounds" and all(v is not None for v in s):
        lo, hi = np.array(s[:3]), np.array(s[3:])
        return box_triangles(*(hi - lo), centre=(lo + hi) / 2)
    return None


def rotation(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def placed(triangles, pose):
    return triangles @ rotation(pose[3:7]).T + np.asarray(pose[:3])


def compose(a, b):
    """Pose a * pose b (x y z qx qy qz qw)."""
    r = rotation(a[3:7])
    x1, y1, z1, w1 = a[3:7]
    x2, y2, z2, w2 = b[3:7]
    q = [w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
         w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2]
    return list(np.asarray(a[:3]) + r @ np.asarray(b[:3])) + q


class Geometry:
    """The view's shapes as triangles, made once."""

    def __init__(self, view):
        self.view = view
        self.triangles = [shape_triangles(s) for s in view["shapes"]]

    def obstacles(self):
        parts = [placed(self.triangles[o["shape"]], o["pose"]) for o in self.view["obstacles"]
                 if self.triangles[o["shape"]] is not None]
        return np.concatenate(parts) if parts else np.zeros((0, 3, 3))

    def robot(self, poses, frame):
        """The robot's triangles at one frame of a poses array (links x 7 per frame)."""
        links = self.view["links"]
        at = poses.reshape(-1, len(links), 7)[frame]
        parts = []
        for l, link in enumerate(links):
            for s in link["shapes"]:
                if self.triangles[s["shape"]] is not None:
                    parts.append(placed(self.triangles[s["shape"]], compose(list(at[l]), s["pose"])))
        return np.concatenate(parts) if parts else np.zeros((0, 3, 3))


def cropped(triangles, lo, hi, levels=6):
    """The parts of triangles inside the box [lo, hi]: large ones are split first, so that a table or a wall
    reaching far out keeps its part near the robot (matplotlib does not clip 3D polygons)."""
    size = float(np.max(hi - lo))
    out = []
    todo = triangles
    for level in range(levels + 1):
        if not len(todo):
            break
        edges = np.linalg.norm(todo - np.roll(todo, 1, axis=1), axis=2).max(axis=1)
        centres = todo.mean(axis=1)
        inside = np.all((centres >= lo) & (centres <= hi), axis=1)
        small = edges <= size / 8
        # Far from the box (farther than the triangle is long): gone, split or not.
        distance = np.linalg.norm(np.maximum(np.maximum(lo - centres, centres - hi), 0), axis=1)
        near = distance <= edges
        out.append(todo[inside & (small | (level == levels))])
        split = todo[~small & near & (level < levels)]
        a, b, c = split[:, 0], split[:, 1], split[:, 2]
        ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
        todo = np.concatenate([np.stack(t, axis=1) for t in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])
    return np.concatenate(out) if out else np.zeros((0, 3, 3))


def shaded(triangles, colour, alpha):
    """Face colours lit from one side, so shapes read as solids."""
    normals = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = normals / np.where(length > 0, length, 1)
    light = 0.55 + 0.45 * np.abs(normals @ LIGHT)
    rgb = np.array(matplotlib.colors.to_rgb(colour))
    return np.concatenate([np.clip(light[:, None] * rgb, 0, 1), np.full((len(triangles), 1), alpha)], axis=1)


# --- the figure -----------------------------------------------------------------------------------------------

def path_frames(view, count):
    frames = view["poses"]["frames"]
    if frames < 3 or count <= 0:
        return []
    return [int(round(f)) for f in np.linspace(0, frames - 1, count + 2)[1:-1]]


def draw_scene(ax, view, geometry, poses_along):
    """The 3D panel: obstacles, robot at start, goal and along the path, the end-effector path."""
    poses = view["poses"]
    start = array(poses["start"], np.float32)
    goal = array(poses["goal"], np.float32) if poses["goal"] else None
    path = array(poses["path"], np.float32)
    robots = [(geometry.robot(start, 0), COLOURS["start"], 0.55)]
    if goal is not None:
        robots.append((geometry.robot(goal, 0), COLOURS["goal"], 0.55))
    for f in path_frames(view, poses_along):
        robots.append((geometry.robot(path, f), COLOURS["path"], 0.8))
    trace = array(poses["end_effector"], np.float32, 3)
    # The box drawn: the robot, its path and what the search reached, with a margin; obstacles cropped to it.
    points = [r[0].reshape(-1, 3) for r in robots] + [trace, start.reshape(-1, 7)[:, :3]]
    if view["search"]["count"]:
        points.append(array(view["search"]["positions"], np.float32, 3))
    points = np.concatenate([p for p in points if len(p)])
    lo, hi = points.min(axis=0) - 0.25, points.max(axis=0) + 0.25
    obstacles = geometry.obstacles()
    if len(obstacles):
        lo[2] = min(lo[2], max(obstacles[:, :, 2].min(), lo[2] - 0.5))  # down to the floor or table
    obstacles = cropped(obstacles, lo, hi)
    hi[2] = max(hi[2], lo[2] + 0.3 * max(hi[0] - lo[0], hi[1] - lo[1]))  # room for the z axis's labels
    parts = [(obstacles, COLOURS["obstacle"], 0.35)] + robots
    triangles = np.concatenate([p[0] for p in parts])
    colours = np.concatenate([shaded(*p) for p in parts]) if len(triangles) else np.zeros((0, 4))
    # One collection: matplotlib sorts faces by depth only within a collection.
    ax.add_collection3d(Poly3DCollection(triangles, facecolors=colours, edgecolors="none"))
    if len(trace) > 1:
        ax.plot(trace[:, 0], trace[:, 1], trace[:, 2], color="black", lw=1.5, zorder=10)
    if view.get("goal_target"):
        ax.scatter(*view["goal_target"], color=COLOURS["goal"], s=40, marker="X")
    skeleton(ax, view, start)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(hi - lo))  # metres the same along every axis
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")


def skeleton(ax, view, start):
    """Link origins joined parent to child, for robots without collision shapes."""
    if any(link["shapes"] for link in view["links"]):
        return
    at = start.reshape(-1, 7)
    for l, link in enumerate(view["links"]):
        if link["parent"] >= 0:
            p, c = at[link["parent"], :3], at[l, :3]
            ax.plot([p[0], c[0]], [p[1], c[1]], [p[2], c[2]], color=COLOURS["start"], lw=2)


def search_colours(search):
    """Per state: its colour and the legend's (label, colour) entries."""
    n = search["count"]
    tags = array(search["tags"], np.uint16)
    by = array(search["expanded_by"], np.uint16) if search.get("expanded_by") else None
    if search["colour_by"] == "subgraph":
        groups = np.where(by != 0xFFFF, by, tags) if by is not None else tags
        colours = np.array([PALETTE[g % len(PALETTE)] for g in groups]) if n else np.array([])
        kinds = {r["id"]: r["kind"] for r in search["roots"]}
        legend = [("sub-graph %d%s" % (g, " (anchor)" if kinds.get(int(g)) == "start" else ""),
                   PALETTE[g % len(PALETTE)]) for g in sorted(set(groups.tolist()))]
        return colours, legend
    if search["colour_by"] == "tag":
        colours = np.array([PALETTE[t % len(PALETTE)] for t in tags]) if n else np.array([])
        return colours, [("tag %d" % t, PALETTE[t % len(PALETTE)]) for t in sorted(set(tags.tolist()))]
    order = array(search["order"], np.uint32).astype(float)
    return plt.cm.viridis(order / max(order.max(), 1.0)) if n else np.array([]), [("created first to last", None)]


def draw_search(ax, view, geometry):
    """The top view: the heuristic field at the goal's height, obstacles, searched states, roots, the path."""
    search = view["search"]
    field = search.get("field")
    if field:
        nx, ny, nz = (int(v) for v in field["size"])
        cells = array(field["cells"], np.uint16).reshape(nz, ny, nx)
        k = int(np.clip(round((field["goal"][2] - field["lower"][2]) / field["resolution"] - 0.5), 0, nz - 1))
        layer = cells[k].astype(float)
        occupied = layer >= 0x8000
        depth = np.ma.masked_array(np.where(occupied, 0, layer), mask=occupied)
        lo, r = field["lower"], field["resolution"]
        extent = (lo[0], lo[0] + nx * r, lo[1], lo[1] + ny * r)
        cmap = plt.cm.viridis_r.copy()
        cmap.set_bad("#2a2a30")
        image = ax.imshow(depth, origin="lower", extent=extent, cmap=cmap, alpha=0.55, interpolation="nearest")
        plt.colorbar(image, ax=ax, fraction=0.04, pad=0.02,
                     label="BFS depth at z = %.2f m (cells)" % (lo[2] + (k + 0.5) * r))
    obstacles = geometry.obstacles()
    if len(obstacles):
        from matplotlib.collections import PolyCollection
        ax.add_collection(PolyCollection(obstacles[:, :, :2], facecolors=COLOURS["obstacle"], edgecolors="none",
                                         alpha=0.25))
    n = search["count"]
    legend = []
    if n:
        positions = array(search["positions"], np.float32, 3)
        colours, legend = search_colours(search)
        keep = np.ones(n, bool)
        if search.get("expanded"):
            keep = array(search["expanded"], np.uint8) > 0
        size = float(np.clip(4000.0 / max(keep.sum(), 1), 3, 16))  # few states: bigger dots
        ax.scatter(positions[keep, 0], positions[keep, 1], c=colours[keep], s=size, linewidths=0)
        points = [positions[keep, :2]]
    else:
        points = []
    for r in search["roots"]:
        colour = PALETTE[r["id"] % len(PALETTE)]
        ax.scatter(r["position"][0], r["position"][1], s=110, marker="*", edgecolors=colour, linewidths=1.2,
                   facecolors=colour if r["active"] else "none", zorder=5)
    trace = array(view["poses"]["end_effector"], np.float32, 3)
    if len(trace) > 1:
        ax.plot(trace[:, 0], trace[:, 1], color="black", lw=1.4, zorder=6)
        ax.scatter(trace[0, 0], trace[0, 1], color=COLOURS["start"], s=50, zorder=7, edgecolors="black")
        ax.scatter(trace[-1, 0], trace[-1, 1], color=COLOURS["goal"], s=50, zorder=7, edgecolors="black")
    points += [trace[:, :2]] + [np.array([r["position"][:2]]) for r in search["roots"]]
    points = np.concatenate([p for p in points if len(p)]) if any(len(p) for p in points) else np.zeros((1, 2))
    lo, hi = points.min(axis=0) - 0.3, points.max(axis=0) + 0.3
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    handles = [plt.Line2D([], [], ls="", marker="o", color=c, label=l) for l, c in legend[:10] if c]
    if search["roots"]:
        handles.append(plt.Line2D([], [], ls="", marker="*", markersize=10, color="#444", label="roots (hollow: merged)"))
    if handles:
        ax.legend(handles=handles, fontsize=7, loc="best", framealpha=0.85)
    what = "expanded states" if search.get("expanded") else "states of the planner's graph"
    ax.set_title("search seen from above: %s of %s" % (what, view["query"]["end_effector"]), fontsize=9)


def draw_plan(view, out, poses_along=2, title=None, angles=None, search=True):
    """Writes the picture of view (plan view data) to out (.png or .pdf)."""
    geometry = Geometry(view)
    has_search = search and view["search"]["count"] > 0
    fig = plt.figure(figsize=(12.5, 6.2) if has_search else (7.5, 6.2))
    grid = fig.add_gridspec(1, 2 if has_search else 1, width_ratios=(1.3, 1) if has_search else None)
    ax = fig.add_subplot(grid[0], projection="3d")
    draw_scene(ax, view, geometry, poses_along)
    elev, azim = angles or (28, -55)
    ax.view_init(elev=elev, azim=azim)
    q = view["query"]
    heading = title or "%s on %s (%s)" % (q["planner"], os.path.basename(q["scene"] or "(no scene)"), q["robot"])
    status = ("path found: " if q["solved"] else "no path: ") + q["status"]
    notes = [n for n in view["notes"] + view["search"]["notes"] if n != status]
    counters = view.get("counters", {})
    facts = ", ".join("%s %s" % (k, counters[k]) for k in ("expansions", "merges", "nodes") if k in counters)
    fig.suptitle(heading + "\n" + status + (" - " + facts if facts else ""), fontsize=11)
    ax.set_title("start (green), goal (purple), %s" % ("path poses (orange)" if view["poses"]["frames"] else "no path"),
                 fontsize=9)
    if has_search:
        draw_search(fig.add_subplot(grid[1]), view, geometry)
    if notes:
        fig.text(0.01, 0.01, "\n".join(notes[:4]), fontsize=7.5, va="bottom", color="#6a4a00")
    fig.tight_layout(rect=(0, 0.06 if notes else 0, 1, 0.93))
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("view", help="a plan view page (mgs_plan --view) or its JSON data")
    parser.add_argument("--out", help="the picture (default: the page's name with .png)")
    parser.add_argument("--poses", type=int, default=2, help="robot poses drawn along the path (default 2)")
    parser.add_argument("--title", help="the heading (default: planner, scene and robot)")
    parser.add_argument("--view", dest="angles", help="ELEV,AZIM of the 3D panel in degrees (default 28,-55)")
    parser.add_argument("--no-search", action="store_true", help="the 3D panel alone")
    args = parser.parse_args()
    angles = None
    if args.angles:
        try:
            angles = tuple(float(v) for v in args.angles.split(","))
            assert len(angles) == 2
        except (ValueError, AssertionError):
            sys.exit("plan_figure.py: --view: expected ELEV,AZIM in degrees, got '%s'" % args.angles)
    try:
        view = load_view(args.view)
    except ViewError as e:
        sys.exit("plan_figure.py: %s" % e)
    out = args.out or os.path.splitext(args.view)[0] + ".png"
    print("figure: %s" % draw_plan(view, out, args.poses, args.title, angles, not args.no_search))


if __name__ == "__main__":
    main()
