#!/usr/bin/env bash
# The seven-scenario benchmark of the paper (three Panda, four Ridgeback + UR10e scenarios, joint goals):
# runs benchmark_configs/full.yaml and full_mobile.yaml (one robot per configuration), then joins every log into
# one ompl_benchmark_statistics database and writes the report (Table I, consistency, per-scenario success, plots).
#
#   scripts/full_benchmark.sh OUT [mgs_benchmark options...]      e.g. --problems 50 --runs 2 --shard 0/2
#   scripts/full_benchmark.sh OUT --report-only                    only (re)make OUT/results.db and the report
#
# Calls with the same OUT and other --shard I/N fill the same log folders; a rerun resumes. Logs are per query:
# planners run at another time go to a sub-folder (e.g. OUT/extra); the report covers every log under OUT.
# Needs a Release build in build/release (scripts/demo.sh makes one); BIN=DIR overrides that path.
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

# Every log under OUT: its own panda/ and mobile/ folders and those of runs made into sub-folders of OUT
# (e.g. OUT/sampling with some planners, OUT/search with others, at different times).
mapfile -t logs < <(find "$out" -path '*/logs/*.log' -type f | LC_ALL=C sort)
[ ${#logs[@]} -gt 0 ] || { echo "$0: no logs under $out" >&2; exit 1; }
rm -f "$out/results.db"
$py /usr/bin/ompl_benchmark_statistics "${logs[@]}" -d "$out/results.db" -p >"$out/statistics.log" 2>&1 ||
    { cat "$out/statistics.log" >&2; exit 1; }
# Columns in the paper's order, whichever of the planners the logs hold; which robots' scenarios are there.
read -r order robots < <($py - "$out/results.db" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
have = {n[len("geometric_"):] if n.startswith("geometric_") else n
        for (n,) in db.execute("SELECT DISTINCT name FROM plannerConfigs")}
paper = ["MGS", "WAStar", "RRTConnect", "BiTRRT", "PRM", "RRT", "BiEST", "RRTstar"]
names = [n for (n,) in db.execute("SELECT DISTINCT name FROM experiments")]
robots = [r for r, prefix in (("panda", "panda_"), ("mobile", "mm_")) if any(n.startswith(prefix) for n in names)]
print(",".join([p for p in paper if p in have] + sorted(have - set(paper))), ",".join(robots) or "-")
PY
)
report() { $py "$root/scripts/benchmark_report.py" "$out/results.db" --planners "$order" "$@" >/dev/null; }
report --out "$out" --title "Seven scenarios (Panda and Ridgeback + UR10e)"
reports="$out/report.md"
case ",$robots," in *,panda,*)
    report --out "$out/panda" --scenarios '^panda_' --title "Manipulation: Panda shelf, bin, cage" --paper manipulation
    reports="$reports, $out/panda/report.md";; esac
case ",$robots," in *,mobile,*)
    report --out "$out/mobile" --scenarios '^mm_' --title "Mobile manipulation: Ridgeback + UR10e" --paper mobile
    reports="$reports, $out/mobile/report.md";; esac
echo "database: $out/results.db (OMPL plots: $out/results.pdf); reports: $reports" >&2
