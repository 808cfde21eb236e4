#!/usr/bin/env bash
# The seven-scenario benchmark of the paper (three Panda, four Ridgeback + UR10e scenarios, joint goals):
# runs benchmark_configs/full.yaml and full_mobile.yaml (one robot per configuration), then joins every log into
# one ompl_benchmark_statistics database and writes the report (Table I, consistency, per-scenario success, plots).
#
#   scripts/full_benchmark.sh OUT [mgs_benchmark options...]      e.g. --problems 50 --runs 2 --shard 0/2
#   scripts/full_benchmark.sh OUT --report-only                    only (re)make OUT/results.db and the report
#
# Several calls with the same OUT (different --planners, or --shard I/N on several cores or machines) fill the
# same log folders; a rerun resumes, and the report always covers every log found. Needs a Release build in
# build/release (scripts/demo.sh or scripts/build.sh build/release); BIN=... overrides its folder.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: $0 OUT [mgs_benchmark options...] | OUT --report-only" >&2; exit 2; }
out="$(mkdir -p "$1" && cd "$1" && pwd)"; shift
bin="${BIN:-$root/build/release/bin}"
py=/usr/bin/python3

if [ "${1:-}" != "--report-only" ]; then
    [ -x "$bin/mgs_benchmark" ] || { echo "$0: no $bin/mgs_benchmark (build Release first)" >&2; exit 2; }
    for part in panda:full.yaml mobile:full_mobile.yaml; do
        name="${part%%:*}"; config="${part#*:}"
        echo "== $name ($config)" >&2
        # Each part's own database is skipped: the joint one below covers both robots.
        "$bin/mgs_benchmark" "$root/benchmark_configs/$config" --out "$out/$name" --no-statistics "$@"
    done
fi

shopt -s nullglob
logs=("$out"/panda/logs/*.log "$out"/mobile/logs/*.log)
[ ${#logs[@]} -gt 0 ] || { echo "$0: no logs under $out/{panda,mobile}/logs" >&2; exit 1; }
rm -f "$out/results.db"
$py /usr/bin/ompl_benchmark_statistics "${logs[@]}" -d "$out/results.db" -p >"$out/statistics.log" 2>&1 ||
    { cat "$out/statistics.log" >&2; exit 1; }
# Columns in the paper's order, whichever of the planners the logs hold (several calls may each add some).
order="$($py - "$out/results.db" <<'PY'
import sqlite3, sys
have = {n[len("geometric_"):] if n.startswith("geometric_") else n
        for (n,) in sqlite3.connect(sys.argv[1]).execute("SELECT DISTINCT name FROM plannerConfigs")}
paper = ["MGS", "WAStar", "RRTConnect", "BiTRRT", "PRM", "RRT", "BiEST", "RRTstar"]
print(",".join([p for p in paper if p in have] + sorted(have - set(paper))))
PY
)"
report() { $py "$root/scripts/benchmark_report.py" "$out/results.db" --planners "$order" "$@" >/dev/null; }
report --out "$out" --title "Seven scenarios (Panda and Ridgeback + UR10e)"
[ -z "$(ls "$out"/panda/logs/*.log 2>/dev/null)" ] ||
    report --out "$out/panda" --scenarios '^panda_' --title "Manipulation: Panda shelf, bin, cage"
[ -z "$(ls "$out"/mobile/logs/*.log 2>/dev/null)" ] ||
    report --out "$out/mobile" --scenarios '^mm_' --title "Mobile manipulation: Ridgeback + UR10e"
echo "database: $out/results.db (OMPL plots: $out/results.pdf); reports: $out/report.md, $out/panda/report.md, $out/mobile/report.md" >&2
