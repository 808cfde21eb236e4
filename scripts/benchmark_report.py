#!/usr/bin/python3
"""Tables and plots of an mgs_benchmark database (the SQLite file of ompl_benchmark_statistics).

    /usr/bin/python3 scripts/benchmark_report.py DIR/results.db [--out DIR] [--reference MGS]
        [--scenarios REGEX] [--planners A,B,...] [--title TEXT] [--paper manipulation|mobile]
        [--path-figure QUERY[:PLANNER]]...

--scenarios keeps the queries whose scenario matches (e.g. '^panda_' for the manipulation half of a joint
database), --planners sets the column order (default: the order planners first appear in the database),
--paper adds the paper's Table I rows (manipulation or mobile half) under ours, in italics.
--path-figure draws the path (and search) of a query from the plan views `mgs_benchmark --view QUERY` wrote
into DIR/views/QUERY/PLANNER.html (scripts/plan_figure.py; every planner's view unless PLANNER is given), as
path_QUERY_PLANNER.png in the report.

Writes DIR/report.md (Markdown: the paper's Table I for our runs, consistency, per-scenario success) and PNG
plots beside it. Definitions (docs/benchmark.md has the long form):
  success rate        solved runs / runs, over the unperturbed queries
  relative cost       mean over the queries both planners solved (at least once) of
                      mean paper_cost(reference) / mean paper_cost(planner) on that query
  time, successful    mean (and median) planning time of the solved runs
  time, all runs      mean planning time of every run, unsolved ones counted at the experiment's time limit
  CV repeats          per query with >= 2 solved runs: std/mean of paper_cost over its runs; mean over queries
                      (also of the unsimplified solution length: the planner's own path, before shortcutting)
  CV perturbation     per base query with >= 2 solved variants (the query and its perturbed copies): std/mean of
                      the variants' mean paper_cost; mean over base queries
  fine re-check       solved runs whose path is valid at 4x finer resolution / solved runs
std is the population standard deviation (numpy's default), CVs are in percent.
The logs of a query may be split by planner (planners run at different times, into different folders); one
planner's runs of a query in two logs are an error (they would count twice); queries that lack some planner's
runs (not run yet) are left out, with a note. Runs longer than 1.5x their limit
plus 1 s (a suspended or overloaded machine) are named in a warning, on stderr and at the top of report.md.
"""
import argparse
import math
import os
import re
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plan_figure  # noqa: E402

# Table I of the MGS paper (its machine and collision checker, 5 runs of 50-150 queries per scenario), for
# --paper: success [%], pairwise relative cost MGS / planner, planning time [s] of successful and of all runs.
PAPER_PLANNERS = ["MGS", "WAStar", "RRTConnect", "BiTRRT", "PRM", "RRT", "BiEST", "RRTstar"]
PAPER_TABLE_I = {
    "manipulation": {"success": [98.2, 87.5, 86.8, 97.5, 81.4, 65.7, 83.6, 68.2],
                     "relative_cost": [None, 0.98, 0.78, 0.81, 0.74, 0.74, 0.77, 1.11],
                     "time_success_mean": [0.41, 0.26, 0.37, 0.39, 0.23, 0.86, 0.48, 5.0],
                     "time_all_mean": [0.49, 1.18, 1.27, 0.56, 1.62, 2.61, 1.64, 5.0]},
    "mobile": {"success": [100.0, 74.4, 100.0, 100.0, 94.8, 74.5, 97.7, 63.3],
               "relative_cost": [None, 1.07, 0.80, 0.88, 0.77, 0.82, 0.72, 0.90],
               "time_success_mean": [0.20, 0.20, 0.11, 0.21, 0.35, 0.39, 0.24, 5.0],
               "time_all_mean": [0.20, 1.59, 0.11, 0.21, 0.58, 1.48, 0.46, 5.0]},
}

# A run longer than this times its limit (plus 1 s) did not run on its own: the report says which queries.
OVERTIME_FACTOR = 1.5

# Experiment names are scenario_NNNN or scenario_NNNN_pKK (used when the database lacks our columns).
NAME_PATTERN = re.compile(r"^(?P<scenario>.+)_(?P<query>\d+)(?:_p(?P<copy>\d+))?$")


class Run:
    __slots__ = ("experiment", "scenario", "base", "copy", "planner", "solved", "time", "limit", "cost",
                 "valid_fine", "raw_length")

    def __init__(self, **kw):
        for k, v in kw.items():
            setattr(self, k, v)


def columns(cursor, table):
    return {row[1] for row in cursor.execute("PRAGMA table_info(%s)" % table)}


def load_runs(path):
    if not os.path.isfile(path):
        sys.exit("benchmark_report.py: %s: no such database" % path)
    connection = sqlite3.connect(path)
    cursor = connection.cursor()
    try:
        tables = {row[0] for row in cursor.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    except sqlite3.DatabaseError as e:
        sys.exit("benchmark_report.py: %s: not an SQLite database (%s)" % (path, e))
    if not {"runs", "experiments", "plannerConfigs"} <= tables:
        sys.exit("benchmark_report.py: %s: not an OMPL benchmark database" % path)
    exp_cols = columns(cursor, "experiments")
    run_cols = columns(cursor, "runs")
    ours = {"scenario", "base_query", "perturbation"} <= exp_cols
    cost = "runs.paper_cost" if "paper_cost" in run_cols else "NULL"
    fine = "runs.path_valid_fine" if "path_valid_fine" in run_cols else "NULL"
    raw = "runs.solution_length" if "solution_length" in run_cols else "NULL"
    extra = "experiments.scenario, experiments.base_query, experiments.perturbation" if ours else "NULL, NULL, NULL"
    query = ("SELECT experiments.id, experiments.name, %s, plannerConfigs.name, plannerConfigs.id, runs.solved, runs.time, "
             "experiments.timelimit, %s, %s, %s FROM runs JOIN experiments ON runs.experimentid = experiments.id "
             "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id ORDER BY runs.id" % (extra, cost, fine, raw))
    runs = []
    first_seen = {}
    logs_of = {}  # (query, planner) -> the experiment rows (logs) holding its runs
    for (experiment_id, name, scenario, base, copy, planner, planner_id, solved, time, limit, paper_cost,
         valid_fine, raw_length) in cursor.execute(query):
        if scenario is None:
            match = NAME_PATTERN.match(name)
            if match:
                scenario = match.group("scenario")
                base = "%s_%s" % (scenario, match.group("query"))
                copy = int(match.group("copy") or 0)
            else:
                scenario, base, copy = "all", name, 0
        planner = planner[len("geometric_"):] if planner.startswith("geometric_") else planner
        first_seen.setdefault(planner, planner_id)
        logs_of.setdefault((name, planner), set()).add(experiment_id)
        runs.append(Run(experiment=name, scenario=scenario, base=base, copy=int(copy or 0), planner=planner,
                        solved=bool(solved), time=float(time), limit=float(limit),
                        cost=None if paper_cost is None else float(paper_cost),
                        valid_fine=None if valid_fine is None else bool(valid_fine),
                        raw_length=None if raw_length is None else float(raw_length)))
    connection.close()
    if not runs:
        sys.exit("benchmark_report.py: %s: the database holds no runs" % path)
    # Logs of one query may be split by planner (run at different times), but one planner's runs of a query
    # in two logs would be counted twice: the same query was run into two folders.
    twice = sorted(key for key, ids in logs_of.items() if len(ids) > 1)
    if twice:
        sys.exit("benchmark_report.py: %s: %d query/planner pairs are in more than one log (first: query %s, "
                 "planner %s): remove the duplicate logs and rebuild the database" % (
                     path, len(twice), twice[0][0], twice[0][1]))
    planners = sorted(first_seen, key=lambda p: first_seen[p])  # configuration order
    return runs, planners


def cv_percent(values):
    values = np.asarray(values, dtype=float)
    if len(values) < 2 or values.mean() == 0.0:
        return None
    return 100.0 * values.std() / values.mean()


def mean_or_none(values):
    return float(np.mean(values)) if len(values) else None


class Stats:
    """Every number of the report, per planner."""

    def __init__(self, runs, planners, reference, title=None, paper=None):
        self.title = title
        self.paper = paper  # a key of PAPER_TABLE_I, or None
        self.left_out = None  # the note on queries left out for lack of some planner's runs
        self.planners = planners
        self.reference = reference
        self.base_runs = [r for r in runs if r.copy == 0]
        self.scenarios = sorted({r.scenario for r in runs})
        self.rows = {}
        # planner -> experiment -> solved costs (unperturbed queries)
        costs = {p: {} for p in planners}
        for r in self.base_runs:
            if r.solved and r.cost is not None:
                costs[r.planner].setdefault(r.experiment, []).append(r.cost)
        self.costs = costs
        for p in planners:
            mine = [r for r in self.base_runs if r.planner == p]
            solved = [r for r in mine if r.solved]
            row = {"runs": len(mine), "solved": len(solved)}
            row["success"] = 100.0 * len(solved) / len(mine) if mine else None
            row["time_success_mean"] = mean_or_none([r.time for r in solved])
            row["time_success_median"] = float(np.median([r.time for r in solved])) if solved else None
            row["time_all_mean"] = mean_or_none([r.time if r.solved else r.limit for r in mine])
            row["cost_mean"] = mean_or_none([r.cost for r in solved if r.cost is not None])
            checked = [r.valid_fine for r in solved if r.valid_fine is not None]
            row["valid_fine"] = 100.0 * sum(checked) / len(checked) if checked else None
            ratios = []
            if reference in costs and p != reference:
                for experiment, ref_costs in costs[reference].items():
                    other = costs[p].get(experiment)
                    if other:
                        ratios.append(np.mean(ref_costs) / np.mean(other))
            row["relative_cost"] = float(np.mean(ratios)) if ratios else None
            row["relative_cost_queries"] = len(ratios)
            row["ratios"] = ratios
            repeats = [cv_percent(c) for c in costs[p].values()]
            repeats = [c for c in repeats if c is not None]
            # The same over the planner's own (unsimplified) path length: what the planner returned, before
            # the shared shortcutting.
            raw_lengths = {}
            for r in mine:
                if r.solved and r.raw_length is not None:
                    raw_lengths.setdefault(r.experiment, []).append(r.raw_length)
            raw_cvs = [c for c in (cv_percent(v) for v in raw_lengths.values()) if c is not None]
            row["cv_repeats_raw"] = mean_or_none(raw_cvs)
            row["cv_repeats_raw_queries"] = len(raw_cvs)
            row["cv_repeats"] = mean_or_none(repeats)
            row["cv_repeats_queries"] = len(repeats)
            row["cv_repeats_values"] = repeats
            # Perturbation: mean cost of each variant (the query and its copies) of a base query.
            variants = {}
            for r in runs:
                if r.planner == p and r.solved and r.cost is not None:
                    variants.setdefault(r.base, {}).setdefault(r.copy, []).append(r.cost)
            perturbed = [cv_percent([np.mean(v) for v in per_copy.values()])
                         for per_copy in variants.values() if len(per_copy) > 1]
            perturbed = [c for c in perturbed if c is not None]
            row["cv_perturbation"] = mean_or_none(perturbed)
            row["cv_perturbation_queries"] = len(perturbed)
            row["cv_perturbation_values"] = perturbed
            row["scenario_success"] = {}
            for s in self.scenarios:
                here = [r for r in mine if r.scenario == s]
                row["scenario_success"][s] = (100.0 * sum(r.solved for r in here) / len(here)) if here else None
            self.rows[p] = row
        self.has_perturbations = any(r.copy > 0 for r in runs)
        # Runs far past their time limit: the machine was suspended or overloaded while they ran.
        self.overtime = sorted({r.experiment for r in runs if r.time > OVERTIME_FACTOR * r.limit + 1.0})


def fmt(value, digits=2, suffix=""):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    return ("%." + str(digits) + "f%s") % (value, suffix)


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] + ["---:"] * (len(header) - 1)) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def overtime_message(experiments):
    shown = ", ".join(experiments[:10]) + (" and %d more" % (len(experiments) - 10) if len(experiments) > 10 else "")
    return ("**Warning:** %d queries have runs that took more than %.1fx their time limit plus 1 s (the machine "
            "was suspended or overloaded): %s. Rerun them (delete their logs, run again: the benchmark resumes)."
            % (len(experiments), OVERTIME_FACTOR, shown))


def write_markdown(stats, path, database, images):
    p = stats.planners
    rows = stats.rows
    ref = stats.reference
    queries = len({r.experiment for r in stats.base_runs})
    limit = sorted({r.limit for r in stats.base_runs})
    out = ["# " + (stats.title or "Benchmark report"), "",
           "Database `%s`: %d queries, %d scenarios, planners %s; time limit %s s." % (
               database, queries, len(stats.scenarios), ", ".join(p), "/".join(fmt(x, 3).rstrip("0").rstrip(".")
                                                                                for x in limit)), "",
           "## Table I (as in the paper, for our runs)", ""]
    if stats.overtime:
        out[-2:-2] = [overtime_message(stats.overtime), ""]
    if stats.left_out:
        out[-2:-2] = [stats.left_out[0].upper() + stats.left_out[1:] + ".", ""]
    def paper(key, digits):
        # The paper's row under ours, in italics; "-" for planners the paper does not have.
        # The paper's relative costs divide by MGS: shown only when the reference is MGS too.
        if not stats.paper or (key == "relative_cost" and ref != "MGS"):
            return []
        values = PAPER_TABLE_I[stats.paper][key]
        cells = []
        for x in p:
            v = values[PAPER_PLANNERS.index(x)] if x in PAPER_PLANNERS else None
            cells.append("*-*" if v is None else "*%s*" % fmt(v, digits))
        return [["*paper, %s*" % stats.paper] + cells]

    table = [["Success rate [%]"] + [fmt(rows[x]["success"], 1) for x in p]] + paper("success", 1) + [
        ["Pairwise relative cost [%s / planner]" % ref] + [
            "-" if x == ref else "%s (%d)" % (fmt(rows[x]["relative_cost"]), rows[x]["relative_cost_queries"])
            for x in p]] + paper("relative_cost", 2) + [
        ["Planning time [s], successful runs (mean)"] + [fmt(rows[x]["time_success_mean"], 3) for x in p]] + \
        paper("time_success_mean", 2) + [
        ["Planning time [s], successful runs (median)"] + [fmt(rows[x]["time_success_median"], 3) for x in p],
        ["Planning time [s], all runs (failures at the limit)"] + [fmt(rows[x]["time_all_mean"], 3) for x in p]] + \
        paper("time_all_mean", 2) + [
        ["Mean paper cost, solved runs"] + [fmt(rows[x]["cost_mean"]) for x in p],
        ["Valid at 4x finer resolution [%]"] + [fmt(rows[x]["valid_fine"], 1) for x in p],
        ["Runs (solved / all)"] + ["%d / %d" % (rows[x]["solved"], rows[x]["runs"]) for x in p],
    ]
    out += [markdown_table(["Metric"] + p, table), "",
            "Relative cost: in brackets the number of queries both solved; below 1 means %s's paths cost less." % ref,
            "", "## Consistency (coefficient of variation of the paper cost, of the path length where said; %)", ""]
    consistency = [
        ["Over repeated runs of a query"] + [
            "%s (%d)" % (fmt(rows[x]["cv_repeats"], 1), rows[x]["cv_repeats_queries"]) for x in p],
        ["Over repeated runs, the planner's own path length (before shortcutting)"] + [
            "%s (%d)" % (fmt(rows[x]["cv_repeats_raw"], 1), rows[x]["cv_repeats_raw_queries"]) for x in p],
        ["Over perturbed copies of a query"] + [
            "%s (%d)" % (fmt(rows[x]["cv_perturbation"], 1), rows[x]["cv_perturbation_queries"]) for x in p],
    ]
    out += [markdown_table(["CV [%]"] + p, consistency), "",
            "In brackets the number of queries the mean is over (those with at least two solved runs/variants)."]
    if not stats.has_perturbations:
        out += ["No perturbed copies in this database (perturbation.count in the configuration)."]
    out += ["", "## Success rate per scenario [%]", ""]
    out += [markdown_table(["Scenario"] + p, [[s] + [fmt(rows[x]["scenario_success"][s], 1) for x in p]
                                              for s in stats.scenarios]), "", "## Plots", ""]
    out += ["![%s](%s)" % (title, os.path.basename(image)) for title, image in images]
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def bar_labels(ax, bars, values, digits):
    for bar, value in zip(bars, values):
        if value is not None:
            ax.annotate(fmt(value, digits), (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                        ha="center", va="bottom", fontsize=8)


def plot_all(stats, out_dir):
    p = stats.planners
    rows = stats.rows
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    color = {x: colors[i % len(colors)] for i, x in enumerate(p)}
    images = []

    # Success per scenario: grouped bars.
    fig, ax = plt.subplots(figsize=(max(6, 1.2 * len(stats.scenarios) * len(p) * 0.5 + 2), 4))
    width = 0.8 / len(p)
    x = np.arange(len(stats.scenarios))
    for i, planner in enumerate(p):
        values = [rows[planner]["scenario_success"][s] for s in stats.scenarios]
        bars = ax.bar(x + i * width - 0.4 + width / 2, [v or 0.0 for v in values], width, label=planner,
                      color=color[planner])
        bar_labels(ax, bars, values, 0)
    ax.set_xticks(x)
    ax.set_xticklabels(stats.scenarios)
    ax.set_ylim(0, 128)  # room above the bars for the legend
    ax.set_yticks(range(0, 101, 20))
    ax.set_ylabel("success rate [%]")
    ax.set_title("Success rate per scenario")
    ax.legend(fontsize=8, ncol=min(len(p), 6), loc="upper center")
    images.append(("success rate per scenario", save(fig, out_dir, "success_rate.png")))

    # Planning time: box plots, all runs with failures at the limit.
    fig, ax = plt.subplots(figsize=(max(6, 1.1 * len(p)), 4))
    data = [[r.time if r.solved else r.limit for r in stats.base_runs if r.planner == x] for x in p]
    ax.boxplot(data, labels=p, showfliers=True)
    ax.set_yscale("log")
    ax.set_ylabel("planning time [s] (log)")
    ax.set_title("Planning time, all runs (failures at the time limit)")
    images.append(("planning time", save(fig, out_dir, "planning_time.png")))

    # Cost of solved runs.
    fig, ax = plt.subplots(figsize=(max(6, 1.1 * len(p)), 4))
    data = [[r.cost for r in stats.base_runs if r.planner == x and r.solved and r.cost is not None] or [np.nan]
            for x in p]
    ax.boxplot(data, labels=p)
    ax.set_ylabel("paper cost L + 0.1 V + 0.01 A")
    ax.set_title("Path cost of solved runs")
    images.append(("path cost", save(fig, out_dir, "cost.png")))

    # Pairwise relative cost.
    others = [x for x in p if x != stats.reference]
    if others:
        fig, ax = plt.subplots(figsize=(max(6, 1.1 * len(others)), 4))
        values = [rows[x]["relative_cost"] for x in others]
        bars = ax.bar(others, [v or 0.0 for v in values], color=[color[x] for x in others])
        bar_labels(ax, bars, values, 2)
        ax.axhline(1.0, color="black", linewidth=0.8, linestyle="--")
        ax.set_ylabel("%s cost / planner cost" % stats.reference)
        ax.set_title("Pairwise relative cost (queries both solved)")
        images.append(("pairwise relative cost", save(fig, out_dir, "relative_cost.png")))

    # Consistency.
    fig, ax = plt.subplots(figsize=(max(6, 1.3 * len(p)), 4))
    x = np.arange(len(p))
    repeats = [rows[y]["cv_repeats"] for y in p]
    perturbed = [rows[y]["cv_perturbation"] for y in p]
    bars = ax.bar(x - 0.2, [v or 0.0 for v in repeats], 0.4, label="repeated runs")
    bar_labels(ax, bars, repeats, 1)
    bars = ax.bar(x + 0.2, [v or 0.0 for v in perturbed], 0.4, label="perturbed copies")
    bar_labels(ax, bars, perturbed, 1)
    ax.set_xticks(x)
    ax.set_xticklabels(p)
    ax.set_ylabel("CV of path cost [%]")
    ax.set_title("Consistency (lower is more consistent)")
    ax.legend(fontsize=8)
    images.append(("consistency", save(fig, out_dir, "consistency.png")))
    return images


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def path_figures(specs, database, out_dir):
    """The pictures of --path-figure QUERY[:PLANNER] from the plan views beside the database."""
    images = []
    views = os.path.join(os.path.dirname(os.path.abspath(database)), "views")
    for spec in specs:
        query, _, planner = spec.partition(":")
        folder = os.path.join(views, query)
        pages = sorted(f for f in os.listdir(folder) if f.endswith(".html")) if os.path.isdir(folder) else []
        if planner:
            pages = [p for p in pages if p == planner + ".html"]
        if not pages:
            sys.exit("benchmark_report.py: --path-figure %s: no plan view in %s (run mgs_benchmark ... --view %s)"
                     % (spec, os.path.join(folder, (planner or "*") + ".html"), query))
        for page in pages:
            label = page[:-len(".html")]
            image = os.path.join(out_dir, "path_%s_%s.png" % (query, label))
            if any(image == done for _, done in images):
                continue
            try:
                view = plan_figure.load_view(os.path.join(folder, page))
            except plan_figure.ViewError as e:
                sys.exit("benchmark_report.py: --path-figure %s: %s" % (spec, e))
            plan_figure.draw_plan(view, image, title="%s on %s" % (label, query))
            images.append(("path of %s, %s" % (query, label), image))
    return images


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("database")
    parser.add_argument("--out", help="output folder (default: the database's folder)")
    parser.add_argument("--reference", default="MGS", help="planner label the relative cost divides by")
    parser.add_argument("--scenarios", help="only scenarios matching this regular expression")
    parser.add_argument("--planners", help="comma-separated planner labels: the columns, in this order")
    parser.add_argument("--title", help="the report's heading")
    parser.add_argument("--paper", choices=sorted(PAPER_TABLE_I),
                        help="add the paper's Table I rows (its manipulation or mobile half) in italics")
    parser.add_argument("--path-figure", action="append", default=[], metavar="QUERY[:PLANNER]",
                        help="draw a query's path from its plan views (mgs_benchmark --view QUERY); repeatable")
    args = parser.parse_args()
    runs, planners = load_runs(args.database)
    if args.scenarios:
        try:
            pattern = re.compile(args.scenarios)
        except re.error as e:
            sys.exit("benchmark_report.py: --scenarios '%s': %s" % (args.scenarios, e))
        runs = [r for r in runs if pattern.search(r.scenario)]
        if not runs:
            sys.exit("benchmark_report.py: --scenarios '%s' matches no scenario of %s" % (args.scenarios,
                                                                                       args.database))
        planners = [p for p in planners if any(r.planner == p for r in runs)]
    if args.planners:
        wanted = [p.strip() for p in args.planners.split(",") if p.strip()]
        unknown = [p for p in wanted if p not in planners]
        if unknown:
            sys.exit("benchmark_report.py: --planners: %s not in the database (it has %s)" % (
                ", ".join(unknown), ", ".join(planners)))
        planners = wanted
        runs = [r for r in runs if r.planner in wanted]
    # Success rates and costs compare planners on the same queries: with logs split by planner (some not run
    # yet), keep the queries every planner ran.
    have = {}
    for r in runs:
        have.setdefault(r.experiment, set()).add(r.planner)
    incomplete = sorted(e for e, ps in have.items() if not set(planners) <= ps)
    if len(incomplete) == len(have):
        sys.exit("benchmark_report.py: %s: no query has runs of every planner (%s)" % (args.database,
                                                                                    ", ".join(planners)))
    left_out = None
    if incomplete:
        missing = sorted(set(planners) - have[incomplete[0]])
        left_out = "%d queries lack some planner's runs and are left out (first: %s, without %s)" % (
            len(incomplete), incomplete[0], ", ".join(missing))
        print("benchmark_report.py: " + left_out, file=sys.stderr)
        runs = [r for r in runs if r.experiment not in set(incomplete)]
    reference = args.reference
    if reference not in planners:
        candidates = [p for p in planners if reference.lower() in p.lower()]
        reference = candidates[0] if candidates else planners[0]
        print("benchmark_report.py: no planner '%s'; relative costs against %s" % (args.reference, reference),
              file=sys.stderr)
    out_dir = args.out or os.path.dirname(os.path.abspath(args.database))
    os.makedirs(out_dir, exist_ok=True)
    stats = Stats(runs, planners, reference, args.title, args.paper)
    stats.left_out = left_out
    if stats.overtime:
        print("benchmark_report.py: " + overtime_message(stats.overtime).replace("**Warning:** ", ""),
              file=sys.stderr)
    paths = path_figures(args.path_figure, args.database, out_dir)  # first: a wrong query stops before any plot
    images = plot_all(stats, out_dir) + paths
    report = os.path.join(out_dir, "report.md")
    write_markdown(stats, report, args.database, images)
    print("report: %s" % report)
    for _, image in images:
        print("plot: %s" % image)


if __name__ == "__main__":
    main()
