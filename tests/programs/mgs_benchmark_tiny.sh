#!/usr/bin/env bash
# mgs_benchmark end to end on benchmark_configs/tiny: the database (one experiment per query, every planner,
# our extra columns filled), the report script, a bad configuration (exit 2, one line), an interrupted run
# resumed without redoing finished queries, and shards.
# Usage: bash mgs_benchmark_tiny.sh BUILD_DIR SOURCE_DIR
set -u
BUILD_DIR=$(cd "$1" && pwd)
SOURCE_DIR=$(cd "$2" && pwd)
BENCH="$BUILD_DIR/bin/mgs_benchmark"
CONFIG="$SOURCE_DIR/benchmark_configs/tiny/tiny.yaml"
PY=/usr/bin/python3
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

[ -x "$BENCH" ] || { echo "FAIL: no $BENCH"; exit 1; }

# 1. Two queries, three planners, one run of one second each.
timeout 600 "$BENCH" "$CONFIG" --out "$WORK/run" --problems 2 --runs 1 --time 1 >"$WORK/run.out" 2>"$WORK/run.err"
code=$?
[ "$code" -eq 0 ] || fail "tiny run: exit $code: $(cat "$WORK/run.err")"
[ -f "$WORK/run/results.db" ] || fail "no results.db"
[ -f "$WORK/run/results.pdf" ] || fail "no results.pdf (ompl_benchmark_statistics -p)"
grep -q "^\[2/2\] shelf_0002" "$WORK/run.err" || fail "no per-query progress line: $(cat "$WORK/run.err")"

$PY - "$WORK/run/results.db" <<'PYEOF' || fail "database checks"
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
errors = []
experiments = db.execute("SELECT id, name, scenario, query_id, perturbation FROM experiments ORDER BY name").fetchall()
if [e[1] for e in experiments] != ["shelf_0001", "shelf_0002"]:
    errors.append("experiments: %s" % experiments)
if [(e[2], e[3], e[4]) for e in experiments] != [("shelf", "0001", 0), ("shelf", "0002", 0)]:
    errors.append("experiment columns: %s" % experiments)
columns = {r[1] for r in db.execute("PRAGMA table_info(runs)")}
extra = {"paper_cost", "path_length_joint", "velocity_sum", "acceleration_sum", "trajectory_duration",
         "path_valid_fine"}
if not extra <= columns:
    errors.append("missing run columns: %s" % (extra - columns))
for eid, name, *_ in experiments:
    planners = sorted(r[0] for r in db.execute(
        "SELECT DISTINCT plannerConfigs.name FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
        "WHERE runs.experimentid = ?", (eid,)))
    if planners != ["geometric_BiTRRT", "geometric_MGS", "geometric_RRTConnect"]:
        errors.append("%s planners: %s" % (name, planners))
    runs = db.execute("SELECT COUNT(*) FROM runs WHERE experimentid = ?", (eid,)).fetchone()[0]
    if runs != 3:
        errors.append("%s: %d runs, expected 3" % (name, runs))
    solved = db.execute("SELECT COUNT(*) FROM runs WHERE experimentid = ? AND solved = 1", (eid,)).fetchone()[0]
    if solved == 0:
        errors.append("%s: no planner solved it" % name)
rows = db.execute("SELECT solved, paper_cost, path_length_joint, velocity_sum, acceleration_sum, "
                  "trajectory_duration, path_valid_fine FROM runs").fetchall()
for solved, cost, length, v, a, duration, fine in rows:
    if solved:
        if None in (cost, length, v, a, duration, fine):
            errors.append("solved run with an empty extra column: %s" % (rows,))
        elif not (length > 0 and duration > 0 and abs(cost - (length + 0.1 * v + 0.01 * a)) < 1e-4 * cost):
            errors.append("cost is not L + 0.1 V + 0.01 A: %s" % ((cost, length, v, a),))
        elif fine not in (0, 1):
            # The re-check's verdict itself is a measurement (lattice paths that graze obstacles between 1-degree
            # samples fail it; docs/benchmark.md); that it catches a missed thin wall is a unit test
            # (tests/benchmark). Here: it was made for every solved run.
            errors.append("path_valid_fine is not 0 or 1: %s" % fine)
    elif cost is not None:
        errors.append("unsolved run with a cost")
mgs = db.execute("SELECT expansions FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                 "WHERE plannerConfigs.name = 'geometric_MGS'").fetchall() if "expansions" in columns else []
if not mgs or any(m[0] is None for m in mgs):
    errors.append("MGS's own counters (expansions) missing: %s" % mgs)
for e in errors:
    print("  " + e)
sys.exit(1 if errors else 0)
PYEOF

# 2. The report script on that database.
$PY "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/run/results.db" --out "$WORK/report" >"$WORK/report.out" 2>&1 \
    || fail "benchmark_report.py: $(cat "$WORK/report.out")"
grep -q "^| Success rate \[%\] |" "$WORK/report/report.md" || fail "report.md has no success row"
grep -q "^| Pairwise relative cost \[MGS / planner\] | - |" "$WORK/report/report.md" || fail "report.md: relative cost row"
for png in success_rate planning_time cost relative_cost consistency; do
    [ -s "$WORK/report/$png.png" ] || fail "no $png.png"
done
# Column order, scenario filter and heading; a filter matching nothing and an unknown planner are errors.
$PY "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/run/results.db" --out "$WORK/report2" \
    --planners RRTConnect,MGS --scenarios '^shelf$' --title "Shelf only" >"$WORK/report2.out" 2>&1 \
    || fail "benchmark_report.py --planners/--scenarios: $(cat "$WORK/report2.out")"
grep -q "^# Shelf only$" "$WORK/report2/report.md" || fail "report2: heading"
grep -q "^| Metric | RRTConnect | MGS |$" "$WORK/report2/report.md" || fail "report2: columns not in --planners order"
grep -q "\*paper," "$WORK/report2/report.md" && fail "report2: paper rows without --paper"
$PY "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/run/results.db" --out "$WORK/report6" --planners RRTConnect,MGS \
    --paper manipulation >/dev/null 2>&1 || fail "benchmark_report.py --paper"
grep -q "^| \*paper, manipulation\* | \*86.8\* | \*98.2\* |$" "$WORK/report6/report.md" \
    || fail "report6: the paper's success row (Table I, manipulation) missing or in the wrong columns"
if $PY "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/run/results.db" --out "$WORK/report3" --scenarios '^nothing$' \
    >"$WORK/report3.out" 2>&1; then fail "--scenarios matching nothing: exit 0"; fi
grep -q "matches no scenario" "$WORK/report3.out" || fail "--scenarios error: $(cat "$WORK/report3.out")"
if $PY "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/run/results.db" --out "$WORK/report3" --planners Foo \
    >"$WORK/report3.out" 2>&1; then fail "--planners Foo: exit 0"; fi
grep -q "Foo not in the database" "$WORK/report3.out" || fail "--planners error: $(cat "$WORK/report3.out")"
# A file that is not a database: one line, not a traceback.
$PY "$SOURCE_DIR/scripts/benchmark_report.py" "$CONFIG" --out "$WORK/report_nodb" >"$WORK/report_nodb.out" 2>&1 \
    && fail "benchmark_report.py on a YAML file: exit 0"
[ "$(wc -l <"$WORK/report_nodb.out")" -eq 1 ] && grep -q "not an SQLite database" "$WORK/report_nodb.out" \
    || fail "benchmark_report.py on a YAML file: $(cat "$WORK/report_nodb.out")"
# One planner's runs of a query in two logs (the same query run into two folders) would count twice: an error.
cp -r "$WORK/run/logs" "$WORK/logs_again"
$PY /usr/bin/ompl_benchmark_statistics "$WORK/run/logs/"*.log "$WORK/logs_again/"*.log -d "$WORK/twice.db" \
    >/dev/null 2>&1 || fail "ompl_benchmark_statistics on duplicated logs"
if $PY "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/twice.db" --out "$WORK/report4" >"$WORK/report4.out" 2>&1
then fail "duplicated logs: exit 0"; fi
grep -q "6 query/planner pairs are in more than one log (first: query shelf_0001, planner BiTRRT)" "$WORK/report4.out" \
    || fail "duplicated logs error: $(cat "$WORK/report4.out")"
# A run far past its limit (the machine was suspended) is reported, naming its query.
cp "$WORK/run/results.db" "$WORK/overtime.db"
$PY -c "
import sqlite3
db = sqlite3.connect('$WORK/overtime.db')
db.execute('UPDATE runs SET time = 100 WHERE id = (SELECT MIN(runs.id) FROM runs JOIN experiments ON '
           'runs.experimentid = experiments.id WHERE experiments.name = \\'shelf_0002\\')')
db.commit()"
$PY "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/overtime.db" --out "$WORK/report5" >"$WORK/report5.out" 2>&1 \
    || fail "overtime report: $(cat "$WORK/report5.out")"
grep -q "^\*\*Warning:\*\* 1 queries have runs that took more than 1.5x their time limit plus 1 s.*: shelf_0002\." \
    "$WORK/report5/report.md" || fail "overtime warning missing in report.md"
grep -q "1 queries have runs" "$WORK/report5.out" || fail "overtime warning missing on stderr"
grep -q "Warning" "$WORK/report/report.md" && fail "warning in the report of a normal run"

# 3. A bad configuration: exit 2 and one line naming the file and the field.
# (a copy with absolute paths in the scratch folder, so the source tree stays untouched)
sed -e "s#\.\./\.\./robots#$SOURCE_DIR/robots#g" -e "s#folder: shelf#folder: $SOURCE_DIR/benchmark_configs/tiny/shelf#" \
    -e 's/^runs: 1$/runs: none/' "$CONFIG" >"$WORK/bad.yaml"
"$BENCH" "$WORK/bad.yaml" --out "$WORK/bad" >"$WORK/bad.out" 2>"$WORK/bad.err"
code=$?
[ "$code" -eq 2 ] || fail "bad config: exit $code, expected 2"
[ "$(wc -l <"$WORK/bad.err")" -eq 1 ] || fail "bad config: expected one line: $(cat "$WORK/bad.err")"
grep -q "bad\.yaml: runs" "$WORK/bad.err" || fail "bad config: file and field not named: $(cat "$WORK/bad.err")"
"$BENCH" "$CONFIG" --out "$WORK/bad" --planners NoSuchPlanner >/dev/null 2>"$WORK/bad2.err"
[ $? -eq 2 ] || fail "unknown --planners label: expected exit 2"

# 4. Interrupt after the first log, then resume: finished queries are not run again.
"$BENCH" "$CONFIG" --out "$WORK/resume" --problems 3 --planners MGS,RRTConnect --no-statistics \
    >"$WORK/first.out" 2>"$WORK/first.err" &
pid=$!
for _ in $(seq 1 600); do
    ls "$WORK/resume/logs/"*.log >/dev/null 2>&1 && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.1
done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
done_before=$(ls "$WORK/resume/logs/"*.log 2>/dev/null | wc -l)
if [ "$done_before" -lt 1 ] || [ "$done_before" -ge 3 ]; then
    fail "interrupted run left $done_before logs (expected 1 or 2)"
fi
first_log=$(ls "$WORK/resume/logs/"*.log | head -1)
sum_before=$(md5sum <"$first_log")
timeout 600 "$BENCH" "$CONFIG" --out "$WORK/resume" --problems 3 --planners MGS,RRTConnect \
    >"$WORK/second.out" 2>"$WORK/second.err" || fail "resumed run failed: $(cat "$WORK/second.err")"
[ "$(ls "$WORK/resume/logs/"*.log | wc -l)" -eq 3 ] || fail "resume did not finish the three queries"
[ "$(grep -c "log exists, skipped" "$WORK/second.err")" -eq "$done_before" ] \
    || fail "resume skipped $(grep -c "log exists, skipped" "$WORK/second.err"), expected $done_before"
[ "$(md5sum <"$first_log")" = "$sum_before" ] || fail "resume rewrote a finished log"
ls "$WORK/resume/logs/" | grep -q partial && fail "temporary logs left behind"
$PY -c "
import sqlite3, sys
n = sqlite3.connect('$WORK/resume/results.db').execute('SELECT COUNT(*) FROM experiments').fetchone()[0]
sys.exit(0 if n == 3 else 1)" || fail "resumed database does not hold the three experiments"

# 5. Shards split the queries; --no-resume runs a query again.
"$BENCH" "$CONFIG" --out "$WORK/shard" --problems 3 --planners RRTConnect --time 0.5 --shard 1/2 --no-statistics \
    >/dev/null 2>"$WORK/shard.err" || fail "shard run failed: $(cat "$WORK/shard.err")"
[ "$(ls "$WORK/shard/logs")" = "shelf_0002.log" ] || fail "shard 1/2 of 3 ran: $(ls "$WORK/shard/logs")"
"$BENCH" "$CONFIG" --out "$WORK/shard" --problems 3 --planners RRTConnect --time 0.5 --shard 1/2 --no-statistics \
    --no-resume >/dev/null 2>"$WORK/shard2.err" || fail "--no-resume run failed"
grep -q "skipped" "$WORK/shard2.err" && grep -q "log exists" "$WORK/shard2.err" && fail "--no-resume skipped a query"
"$BENCH" "$CONFIG" --out "$WORK/shard" --shard 2/2 >/dev/null 2>&1
[ $? -eq 2 ] || fail "--shard 2/2 accepted"
# Logs split by planner, some not run yet: the report keeps the queries every planner ran, and says so.
$PY /usr/bin/ompl_benchmark_statistics "$WORK/run/logs/shelf_0001.log" "$WORK/shard/logs/shelf_0002.log" \
    -d "$WORK/split.db" >/dev/null 2>&1 || fail "ompl_benchmark_statistics on split logs"
$PY "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/split.db" --out "$WORK/report7" >"$WORK/report7.out" 2>&1 \
    || fail "split logs report: $(cat "$WORK/report7.out")"
grep -q "^1 queries lack some planner's runs and are left out (first: shelf_0002, without BiTRRT, MGS)\.$" \
    "$WORK/report7/report.md" || fail "split logs: no note on the query left out"
grep -q ": 1 queries, 1 scenarios" "$WORK/report7/report.md" || fail "split logs: the incomplete query was counted"

# 6. Repeated runs of a deterministic planner give the same shortcut path (the shortcutting is seeded by the
# query): MGS twice on the first query, both solved, the same paper cost and length bit for bit.
"$BENCH" "$CONFIG" --out "$WORK/repeat" --problems 1 --runs 2 --time 10 --planners MGS     >/dev/null 2>"$WORK/repeat.err" || fail "repeat run failed: $(cat "$WORK/repeat.err")"
$PY - "$WORK/repeat/results.db" <<'PYEOF' || fail "repeated MGS runs differ"
import sqlite3, sys
rows = sqlite3.connect(sys.argv[1]).execute(
    "SELECT solved, paper_cost, simplified_solution_length FROM runs ORDER BY id").fetchall()
print("  runs: %s" % rows)
sys.exit(0 if len(rows) == 2 and rows[0][0] == 1 and rows[0] == rows[1] else 1)
PYEOF
# The post-run event simplifies (Benchmark's own simplification is off): OMPL's seven columns, filled.
$PY - "$WORK/repeat/results.db" <<'PYEOF' || fail "simplified columns"
import sqlite3, sys
names = ["simplification_time", "simplified_solution_length", "simplified_solution_smoothness",
         "simplified_solution_clearance", "simplified_solution_segments", "simplified_correct_solution",
         "simplified_correct_solution_strict"]
rows = sqlite3.connect(sys.argv[1]).execute("SELECT %s FROM runs WHERE solved = 1" % ", ".join(names)).fetchall()
bad = [r for r in rows if any(v is None for v in r) or r[5] != 1 or r[4] < 1]
print("  simplified: %s" % rows[:1])
sys.exit(0 if rows and not bad else 1)
PYEOF

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "mgs_benchmark tiny: all checks passed"
