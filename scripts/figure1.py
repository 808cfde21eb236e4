#!/usr/bin/python3
"""Figure 1 of the MGS paper, re-made: MGS vs weighted A* with bound 10 on an 8-connected 2D grid.

Runs BUILD/bin/bench_figure1 (which writes the expanded states of both planners, MGS's with the sub-graph
that expanded them), draws them side by side coloured by sub-graph and prints both expansion counts.

usage: /usr/bin/python3 scripts/figure1.py [--build BUILD_DIR] [--map MAP] [--out PNG] [-- extra program flags]
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read_map(path):
    rows = [line.rstrip("\n") for line in open(path) if line.strip() and not line.startswith(";")]
    grid = np.array([[c == "#" for c in row] for row in rows])
    marks = {"S": [], "G": [], "R": []}
    for y, row in enumerate(rows):
        for x, c in enumerate(row):
            if c in marks:
                marks[c].append((x, y))
    return grid, marks


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.environ.get("OMPL_MGS_BUILD", os.path.join(ROOT, "build-mgs")))
    parser.add_argument("--map", default=os.path.join(ROOT, "benchmark_configs", "figure1", "map.txt"))
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "figure1.png"))
    parser.add_argument("extra", nargs="*", help="flags passed to bench_figure1 (after --)")
    args = parser.parse_args()

    program = os.path.join(args.build, "bin", "bench_figure1")
    if not os.path.exists(program):
        sys.exit("figure1.py: %s not found (build the target bench_figure1, or pass --build)" % program)
    with tempfile.TemporaryDirectory() as tmp:
        run = subprocess.run([program, "--map", args.map, "--out", tmp] + args.extra, capture_output=True, text=True)
        sys.stdout.write(run.stdout)
        if run.returncode != 0:
            sys.stderr.write(run.stderr)
            sys.exit("figure1.py: bench_figure1 failed (status %d)" % run.returncode)
        with open(os.path.join(tmp, "figure1_expansions.csv")) as f:
            expansions = list(csv.DictReader(f))
        with open(os.path.join(tmp, "figure1_paths.csv")) as f:
            paths = list(csv.DictReader(f))

    counts = {}
    for line in run.stdout.splitlines():
        for planner in ("MGS", "WAStar"):
            if line.startswith(planner + " expansions "):
                counts[planner] = int(line.split()[-1])

    grid, marks = read_map(args.map)
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6))
    colours = plt.get_cmap("tab10")
    for ax, planner in zip(axes, ("MGS", "WAStar")):
        ax.imshow(grid, cmap="Greys", origin="upper", interpolation="nearest", vmin=0, vmax=1.4)
        rows = [e for e in expansions if e["planner"] == planner]
        graphs = sorted({int(e["subgraph"]) for e in rows})
        for g in graphs:
            pts = np.array([(float(e["x"]), float(e["y"])) for e in rows if int(e["subgraph"]) == g])
            label = ("anchor" if g == 0 else "sub-graph %d" % g) if planner == "MGS" else "expanded"
            colour = colours(g % 10) if planner == "MGS" else "tab:orange"
            ax.scatter(pts[:, 0], pts[:, 1], s=9, marker="s", color=colour, alpha=0.75, label=label, linewidths=0)
        path = np.array([(float(p["x"]), float(p["y"])) for p in paths if p["planner"] == planner])
        if len(path):
            ax.plot(path[:, 0], path[:, 1], color="black", linewidth=1.6, label="path")
        sx, sy = marks["S"][0]
        gx, gy = marks["G"][0]
        ax.plot(sx, sy, "o", color="limegreen", markersize=9, markeredgecolor="black", label="start")
        ax.plot(gx, gy, "*", color="gold", markersize=14, markeredgecolor="black", label="goal")
        if planner == "MGS" and marks["R"]:
            r = np.array(marks["R"])
            ax.plot(r[:, 0], r[:, 1], "X", color="magenta", markersize=9, markeredgecolor="black", label="roots")
        name = "MGS" if planner == "MGS" else "Weighted A*"
        ax.set_title("%s: %s expansions" % (name, counts.get(planner, "?")))
        ax.set_xticks([])
        ax.set_yticks([])
        ax.legend(loc="lower right", fontsize=7, markerscale=1.2, framealpha=0.85)
    fig.suptitle("8-connected grid, suboptimality bound 10 (re-made Figure 1 of the MGS paper)")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=130)
    print("wrote %s" % args.out)
    print("MGS expansions: %s, WAStar expansions: %s" % (counts.get("MGS"), counts.get("WAStar")))
    if counts.get("MGS", 0) >= counts.get("WAStar", 0):
        sys.exit("figure1.py: MGS did not expand fewer states than WAStar")


if __name__ == "__main__":
    main()
