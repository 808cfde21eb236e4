#!/usr/bin/env bash
# mgs_benchmark keeps what it computed and never hangs (docs/bad_input.md): a full disk fails the run and
# leaves no truncated log; resume reruns a query whose log is not complete and the statistics step finishes;
# an incomplete log copied in is left out; the statistics step has a time limit; a second run on the same
# folder is refused; SIGINT during the statistics step stops the Python child too; a read-only output folder
# is refused before any run (and OMPL writes nothing into the working folder); bad input is one line on
# stderr, before anything else is printed.
# Usage: bash mgs_benchmark_safety.sh BUILD_DIR SOURCE_DIR
set -u
BUILD_DIR=$(cd "$1" && pwd)
SOURCE_DIR=$(cd "$2" && pwd)
BENCH="$BUILD_DIR/bin/mgs_benchmark"
PY=/usr/bin/python3
# Seconds a run may take before it counts as hung (a run of two queries takes about ten).
STEP=${MGS_BENCHMARK_STEP_TIMEOUT:-300}
WORK=$(mktemp -d)
background=""
cleanup() {
    [ -n "$background" ] && kill -9 $background 2>/dev/null
    rm -rf "$WORK"
}
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
[ -x "$BENCH" ] || { echo "FAIL: no $BENCH"; exit 1; }

# The tiny shelf queries, RRTConnect only, in a folder of our own (so that a broken copy can be added).
cp -r "$SOURCE_DIR/benchmark_configs/tiny/shelf" "$WORK/shelf"
cat >"$WORK/cfg.yaml" <<YAML
robot: {urdf: $SOURCE_DIR/robots/panda/panda.urdf, srdf: $SOURCE_DIR/robots/panda/panda.srdf, group: panda_arm}
problems: [{name: shelf, folder: shelf}]
planners: [{name: RRTConnect}]
time_limit: 0.5
runs: 1
YAML
CONFIG="$WORK/cfg.yaml"
chmod -R a+rX "$WORK"

# experiments DB : the experiment names in a results database, one line.
experiments() { $PY -c "import sqlite3,sys; print(' '.join(r[0] for r in sqlite3.connect(sys.argv[1]).execute('SELECT name FROM experiments ORDER BY name')))" "$1"; }

# bad NAME PATTERN ARGS... : the program refuses ARGS with one line matching PATTERN (support/bad_input.bash).
source "$SOURCE_DIR/tests/programs/support/bad_input.bash"
# Nothing may come before the line (the banner used to): stdout stays empty too.
bad() {
    expect_bad_input "$BENCH" "$@"
    [ -s "$WORK/$1.out" ] && fail "$1: printed on stdout before the error: $(head -c 300 "$WORK/$1.out")"
}

# 1. A full disk (here a file size limit: the write fails as with ENOSPC) fails the run, leaves no log.
(trap '' XFSZ; ulimit -f 4; exec "$BENCH" "$CONFIG" --out "$WORK/full" --problems 1 --no-statistics) \
    >"$WORK/full.out" 2>"$WORK/full.err"
code=$?
[ "$code" -eq 1 ] || fail "full disk: exit $code, expected 1: $(cat "$WORK/full.err")"
grep -q "cannot write the log of shelf_0001" "$WORK/full.err" || fail "full disk: no message: $(cat "$WORK/full.err")"
ls "$WORK/full/logs/" 2>/dev/null | grep -q . && fail "full disk left files: $(ls "$WORK/full/logs/")"

# 2. Two queries, then one log truncated and one emptied: resume runs both again, the statistics finish.
timeout "$STEP" "$BENCH" "$CONFIG" --out "$WORK/run" --problems 2 >"$WORK/run.out" 2>"$WORK/run.err" \
    || fail "first run: $(cat "$WORK/run.err")"
cp "$WORK/run/logs/shelf_0001.log" "$WORK/complete.log"
head -c $(($(wc -c <"$WORK/complete.log") / 2)) "$WORK/complete.log" >"$WORK/run/logs/shelf_0001.log"
: >"$WORK/run/logs/shelf_0002.log"
timeout "$STEP" "$BENCH" "$CONFIG" --out "$WORK/run" --problems 2 >"$WORK/resume.out" 2>"$WORK/resume.err"
code=$?
[ "$code" -eq 0 ] || fail "resume over incomplete logs: exit $code (124: it hung): $(tail -3 "$WORK/resume.err")"
[ "$(grep -c "its log is not complete" "$WORK/resume.err")" -eq 2 ] || fail "resume: $(cat "$WORK/resume.err")"
[ -s "$WORK/run/logs/shelf_0001.log.invalid" ] || fail "the truncated log was not kept aside"
[ -f "$WORK/run/logs/shelf_0002.log.invalid" ] || fail "the empty log was not kept aside"
[ "$(experiments "$WORK/run/results.db")" = "shelf_0001 shelf_0002" ] || fail "resumed database: $(experiments "$WORK/run/results.db")"

# 3. An incomplete log copied in from elsewhere is set aside and left out of the database: exit 1, said once.
head -c 3000 "$WORK/complete.log" >"$WORK/run/logs/other_0009.log"
timeout "$STEP" "$BENCH" "$CONFIG" --out "$WORK/run" --problems 2 >"$WORK/foreign.out" 2>"$WORK/foreign.err"
code=$?
[ "$code" -eq 1 ] || fail "incomplete foreign log: exit $code, expected 1 (124: it hung)"
grep -q "other_0009.log is not complete" "$WORK/foreign.err" || fail "foreign log: $(cat "$WORK/foreign.err")"
[ -f "$WORK/run/logs/other_0009.log.invalid" ] || fail "the foreign log was not set aside"
[ "$(experiments "$WORK/run/results.db")" = "shelf_0001 shelf_0002" ] || fail "database with a foreign log"

# 4. The statistics step has a time limit, and says so when it is reached; the database is not replaced.
before=$(md5sum <"$WORK/run/results.db")
timeout 120 "$BENCH" "$CONFIG" --out "$WORK/run" --problems 2 --statistics-time-limit 0.01 \
    >"$WORK/limit.out" 2>"$WORK/limit.err"
code=$?
[ "$code" -eq 1 ] || fail "statistics time limit: exit $code, expected 1: $(cat "$WORK/limit.err")"
grep -q "ompl_benchmark_statistics did not finish in 0.01 s and was stopped" "$WORK/limit.err" \
    || fail "statistics time limit: $(cat "$WORK/limit.err")"
[ "$(md5sum <"$WORK/run/results.db")" = "$before" ] || fail "a stopped statistics step replaced the database"
ls "$WORK/run" | grep -q partial && fail "partial database left: $(ls "$WORK/run")"

# 5. A second benchmark on a folder in use is refused with one line; the first finishes untouched. The first
# runs RRT*, which optimises until its time is up (RRTConnect solves these queries in milliseconds, so the
# first run could end before the second starts).
sed 's/planners: \[{name: RRTConnect}\]/planners: [{name: RRTstar}]/' "$CONFIG" >"$WORK/slow.yaml"
grep -q "name: RRTstar" "$WORK/slow.yaml" || fail "slow.yaml: the planner was not replaced"
"$BENCH" "$WORK/slow.yaml" --out "$WORK/locked" --problems 3 --time 1 --no-statistics >"$WORK/first.out" 2>"$WORK/first.err" &
background=$!
for _ in $(seq 1 600); do
    grep -q "queries x" "$WORK/first.err" 2>/dev/null && break
    sleep 0.05
done
bad second_run "$WORK/locked: another mgs_benchmark \(pid $background\) is writing into this folder" \
    "$CONFIG" --out "$WORK/locked" --problems 3 --time 1 --no-statistics
wait $background || fail "the first run failed: $(cat "$WORK/first.err")"
background=""
[ "$(ls "$WORK/locked/logs/"*.log | wc -l)" -eq 3 ] || fail "the first run did not log its three queries"

# 6. SIGINT while ompl_benchmark_statistics runs: the Python child stops too, nothing half-written remains.
mkdir -p "$WORK/sigint/logs"
for i in $(seq 10 49); do
    sed "s/^Experiment shelf_0001$/Experiment copy_00$i/" "$WORK/complete.log" >"$WORK/sigint/logs/copy_00$i.log"
done
# A background job of a script starts with SIGINT ignored (and mgs_benchmark leaves it so): start it with
# SIGINT at its default, as a command in a terminal has it.
$PY -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execv(sys.argv[1], sys.argv[1:])' \
    "$BENCH" "$CONFIG" --out "$WORK/sigint" --problems 1 >"$WORK/sigint.out" 2>"$WORK/sigint.err" &
background=$!
child=""
for _ in $(seq 1 1200); do
    child=$(pgrep -P $background -f ompl_benchmark_statistics)
    [ -n "$child" ] && break
    sleep 0.05
done
if [ -z "$child" ]; then
    fail "SIGINT: never saw ompl_benchmark_statistics run: $(cat "$WORK/sigint.err")"
else
    sleep 0.3
    kill -INT $background
    wait $background
    code=$?
    background=""
    [ "$code" -eq 130 ] || fail "SIGINT: exit $code, expected 130: $(tail -2 "$WORK/sigint.err")"
    for _ in $(seq 1 100); do kill -0 "$child" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$child" 2>/dev/null && { fail "SIGINT: ompl_benchmark_statistics still runs"; kill -9 "$child"; }
    grep -q "interrupted (signal 2) while ompl_benchmark_statistics ran" "$WORK/sigint.err" \
        || fail "SIGINT: no message: $(tail -2 "$WORK/sigint.err")"
    ls "$WORK/sigint" | grep -Eq "results(\.partial)?\.db" && fail "SIGINT: a database was left: $(ls "$WORK/sigint")"
fi

# 7. A read-only output folder is refused before any run, and OMPL writes no log into the working folder.
mkdir -p "$WORK/readonly/logs" "$WORK/cwd"
chmod 555 "$WORK/readonly/logs" "$WORK/readonly"
chmod 777 "$WORK/cwd"
AS=()
[ "$(id -u)" -eq 0 ] && AS=(setpriv --reuid=65534 --regid=65534 --clear-groups)
(cd "$WORK/cwd" && "${AS[@]}" timeout 120 "$BENCH" "$CONFIG" --out "$WORK/readonly" --problems 1 --no-statistics) \
    >"$WORK/readonly.out" 2>"$WORK/readonly.err"
code=$?
[ "$code" -eq 2 ] || fail "read-only folder: exit $code, expected 2: $(cat "$WORK/readonly.err")"
[ "$(wc -l <"$WORK/readonly.err")" -eq 1 ] || fail "read-only folder: not one line: $(cat "$WORK/readonly.err")"
grep -q "^mgs_benchmark: $WORK/readonly: cannot write into '$WORK/readonly'" "$WORK/readonly.err" \
    || fail "read-only folder: $(cat "$WORK/readonly.err")"
ls "$WORK/cwd" | grep -q . && fail "files written into the working folder: $(ls "$WORK/cwd")"

# 8. Bad input: one line, exit 2, nothing printed before it.
bad problems_zero "^mgs_benchmark: --problems: must be at least 1" "$CONFIG" --out "$WORK/b" --problems 0
bad planners_comma "^mgs_benchmark: --planners: empty planner label in ','" "$CONFIG" --out "$WORK/b" --planners ,
bad planners_trailing "^mgs_benchmark: --planners: empty planner label" "$CONFIG" --out "$WORK/b" --planners RRTConnect,
bad out_empty "^mgs_benchmark: --out: empty folder name" "$CONFIG" --out ''
for t in inf nan 1e308 0 -1; do
    bad "time_$t" "^mgs_benchmark: --time: a time limit must be a number of seconds in \(0, 86400\]" \
        "$CONFIG" --out "$WORK/b" --time "$t"
done
bad no_config "^mgs_benchmark: CONFIG is required"
# Both mistakes at once: the unknown option is named (it used to be hidden behind "CONFIG is required").
bad unknown_option_no_config "^mgs_benchmark: The following argument was not expected: --bogus" --bogus
bad config_folder "^mgs_benchmark: $WORK/shelf: is a folder, not a benchmark configuration" "$WORK/shelf"
bad config_zero "^mgs_benchmark: /dev/zero: is not a regular file" /dev/zero
sed 's/group: panda_arm/group: tentacle/' "$CONFIG" >"$WORK/group.yaml"
bad robot_group "^mgs_benchmark: $WORK/group.yaml: robot.group: unknown group 'tentacle'" "$WORK/group.yaml" --out "$WORK/b"
sed 's/time_limit: 0.5/time_limit: 1e308/' "$CONFIG" >"$WORK/time.yaml"
bad config_time "^mgs_benchmark: $WORK/time.yaml: time_limit \(line [0-9]+\): a time limit must be" "$WORK/time.yaml" --out "$WORK/b"
sed 's/planners: \[{name: RRTConnect}\]/planners: [{name: RRTConnect, params: {range: -1}}, {name: MGS, params: {max_nodes: -5}}]/' \
    "$CONFIG" >"$WORK/params.yaml"
bad config_param "^mgs_benchmark: $WORK/params.yaml: planners\[0\]\.params\.range: RRTConnect parameter 'range' takes values in \[0, 10000\].*got '-1'$" \
    "$WORK/params.yaml" --out "$WORK/b"
sed -e 's/range: -1/range: 1/' "$WORK/params.yaml" >"$WORK/params2.yaml"
bad config_param_mgs "^mgs_benchmark: $WORK/params2.yaml: planners\[1\]\.params\.max_nodes: MGS parameter 'max_nodes' takes a whole number >= 0.*got '-5'$" \
    "$WORK/params2.yaml" --out "$WORK/b"
# A request that names a joint the robot does not have, in the last query: found before the first run.
sed 's/panda_joint3/panda_joint9/' "$WORK/shelf/request0005.yaml" >"$WORK/bad5.yaml" && mv "$WORK/bad5.yaml" "$WORK/shelf/request0005.yaml"
bad bad_request "^mgs_benchmark: $WORK/shelf/request0005.yaml: .*unknown joint 'panda_joint9'" "$CONFIG" --out "$WORK/b"
[ -d "$WORK/b/logs" ] && fail "bad input: the output folder was made before the input was checked"

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "mgs_benchmark safety: all checks passed"
