#!/usr/bin/python3
"""MGS's overhead from a benchmark database: per planner configuration, expansions per second and the ratio
(time_connect + time_merge + time_bookkeeping) / time_expand, averaged over runs (the paper's appendix figure).

    /usr/bin/python3 scripts/benchmark_overhead.py DB
"""
import sqlite3
import sys


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    db = sqlite3.connect(argv[1])
    columns = {row[1] for row in db.execute("PRAGMA table_info(runs)")}
    needed = {"time_expand", "time_connect", "time_merge", "time_bookkeeping", "expansions", "subgraphs"}
    if not needed <= columns:
        print("%s: no MGS counters in table runs (missing %s)" % (argv[1], ", ".join(sorted(needed - columns))),
              file=sys.stderr)
        return 2
    rows = db.execute(
        "SELECT plannerConfigs.name, COUNT(*), SUM(runs.solved), SUM(expansions), SUM(time_expand), "
        "SUM(time_connect), SUM(time_merge), SUM(time_bookkeeping), AVG(subgraphs), SUM(runs.time) "
        "FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
        "WHERE expansions IS NOT NULL GROUP BY plannerConfigs.name ORDER BY AVG(subgraphs), plannerConfigs.name"
    ).fetchall()
    print("| planner | runs | solved | sub-graphs (mean) | expansions/s (of search time) | overhead ratio |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, runs, solved, expansions, expand, connect, merge, bookkeeping, subgraphs, total in rows:
        search = (expand or 0) + (connect or 0) + (merge or 0) + (bookkeeping or 0)
        rate = expansions / search if search > 0 else float("nan")
        ratio = ((connect or 0) + (merge or 0) + (bookkeeping or 0)) / expand if expand else float("nan")
        print("| %s | %d | %d | %.1f | %.0f | %.3f |" % (name, runs, solved or 0, subgraphs or 0, rate, ratio))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
