#!/usr/bin/env bash
# The plan view end to end (docs/viewer.md): mgs_plan --view pages of a Panda shelf plan, a Ridgeback + UR10e
# plan and a failed plan, opened in headless Chromium (scripts/view_check.py): each loads, raises no
# JavaScript error and draws a canvas that is not blank; a page with broken data says so instead. Also: the
# same plan gives the same bytes, a saved plan views on the meshed Panda and in an empty scene, bad joint names
# in a saved plan are bad input, mgs_benchmark --view writes one page per planner, benchmark_report.py
# --path-figure and scripts/plan_figure.py draw the pages as pictures.
# Without a browser (or with OMPL_MGS_BROWSER=none) the page checks are skipped (exit 77, ctest's
# SKIP_RETURN_CODE) after everything else ran.
# Usage: bash view_browser.sh BUILD_DIR SOURCE_DIR
set -u
BUILD_DIR=$(cd "$1" && pwd)
SOURCE_DIR=$(cd "$2" && pwd)
PLAN="$BUILD_DIR/bin/mgs_plan"
PY=/usr/bin/python3
CHECK="$SOURCE_DIR/scripts/view_check.py"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

PANDA="$SOURCE_DIR/robots/panda"
MM="$SOURCE_DIR/robots/ridgeback_ur10e"
SCENARIOS="$SOURCE_DIR/benchmark_configs/scenarios"
PANDA_ROBOT=(--urdf "$PANDA/panda.urdf" --srdf "$PANDA/panda.srdf" --end-effector panda_hand)
PANDA_QUERY=(--scene "$SCENARIOS/panda_shelf/scene0003.yaml" --request "$SCENARIOS/panda_shelf/request0003.yaml")
MM_ROBOT=(--urdf "$MM/ridgeback_ur10e.urdf" --srdf "$MM/ridgeback_ur10e.srdf" --end-effector tool0)
MM_QUERY=(--scene "$SCENARIOS/mm_deep_shelf/scene0001.yaml" --request "$SCENARIOS/mm_deep_shelf/request0001.yaml")

# plan NAME EXPECTED_EXIT ARGS... : runs mgs_plan and checks its exit code.
plan() {
    local name=$1 expected=$2
    shift 2
    timeout 300 "$PLAN" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err"
    local code=$?
    [ "$code" -eq "$expected" ] || fail "$name: exit $code, expected $expected: $(tail -3 "$WORK/$name.err")"
}

# The benchmark scenarios' settings: 1 cm padding; a generous time limit so that a loaded machine still solves.
plan panda 0 "${PANDA_ROBOT[@]}" "${PANDA_QUERY[@]}" --padding 0.01 --planner MGS --time 60 \
    --json "$WORK/panda.json" --view "$WORK/panda.html"
plan panda_again 0 "${PANDA_ROBOT[@]}" "${PANDA_QUERY[@]}" --padding 0.01 --planner MGS --time 60 \
    --view "$WORK/panda_again.html"
cmp -s "$WORK/panda.html" "$WORK/panda_again.html" || fail "the same plan gave different pages"
plan mobile 0 "${MM_ROBOT[@]}" "${MM_QUERY[@]}" --padding 0.01 --planner MGS --time 60 --view "$WORK/mobile.html"
plan failed 1 "${PANDA_ROBOT[@]}" "${PANDA_QUERY[@]}" --padding 0.01 --planner MGS --param max_nodes=500 \
    --view "$WORK/failed.html"

# A saved plan: on the meshed Panda (its meshes drawn), and in a scene without obstacles.
plan saved_meshes 0 --urdf "$PANDA/panda_mesh.urdf" --srdf "$PANDA/panda.srdf" --package "panda=$PANDA" \
    --end-effector panda_hand "${PANDA_QUERY[@]}" --view-from "$WORK/panda.json" --view "$WORK/meshes.html"
echo "world: {collision_objects: []}" >"$WORK/empty.yaml"
plan saved_empty 0 "${PANDA_ROBOT[@]}" --scene "$WORK/empty.yaml" --request "$SCENARIOS/panda_shelf/request0003.yaml" \
    --view-from "$WORK/panda.json" --view "$WORK/empty.html"
grep -q 'the scene has no obstacles' "$WORK/empty.html" || fail "the empty scene's page does not say so"
# Joint names that are not the robot's: bad input, one line naming the field.
sed 's/"panda_joint3"/"elbow"/' "$WORK/panda.json" >"$WORK/renamed.json"
plan bad_names 2 "${PANDA_ROBOT[@]}" "${PANDA_QUERY[@]}" --view-from "$WORK/renamed.json" --view "$WORK/bad.html"
[ "$(wc -l <"$WORK/bad_names.err")" -eq 1 ] || fail "bad_names: expected one line on stderr: $(cat "$WORK/bad_names.err")"
grep -q "renamed.json: joint_names\[2\]: 'elbow' is not a joint of group 'panda_arm'" "$WORK/bad_names.err" ||
    fail "bad_names: $(cat "$WORK/bad_names.err")"
[ ! -e "$WORK/bad.html" ] || fail "bad_names: a page was written"
plan no_view 2 "${PANDA_ROBOT[@]}" "${PANDA_QUERY[@]}" --view-from "$WORK/panda.json"

# mgs_benchmark --view: each planner's first run on the chosen query; benchmark_report.py draws its path.
timeout 300 "$BUILD_DIR/bin/mgs_benchmark" "$SOURCE_DIR/benchmark_configs/tiny/tiny.yaml" --out "$WORK/bench" \
    --problems 1 --view shelf_0001 >"$WORK/bench.out" 2>"$WORK/bench.err" ||
    fail "mgs_benchmark --view: $(tail -3 "$WORK/bench.err")"
for p in MGS RRTConnect BiTRRT; do
    [ -s "$WORK/bench/views/shelf_0001/$p.html" ] || fail "mgs_benchmark --view wrote no $p.html"
done
"$PY" "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/bench/results.db" --out "$WORK/report" \
    --path-figure shelf_0001:MGS >"$WORK/report.out" 2>&1 || fail "benchmark_report.py --path-figure: $(cat "$WORK/report.out")"
grep -q '!\[path of shelf_0001, MGS\](path_shelf_0001_MGS.png)' "$WORK/report/report.md" ||
    fail "report.md shows no path figure"
if "$PY" "$SOURCE_DIR/scripts/benchmark_report.py" "$WORK/bench/results.db" --out "$WORK/report" \
    --path-figure shelf_0002 >"$WORK/report2.out" 2>&1; then
    fail "benchmark_report.py --path-figure of a query without views succeeded"
fi
grep -q "no plan view in .*shelf_0002" "$WORK/report2.out" || fail "benchmark_report.py: $(cat "$WORK/report2.out")"

# The static pictures (scripts/plan_figure.py) of a plan, a failed plan and a robot in an empty scene: drawn,
# not blank; a page without plan data is refused with a message.
for page in panda failed empty; do
    "$PY" "$SOURCE_DIR/scripts/plan_figure.py" "$WORK/$page.html" --out "$WORK/$page.figure.png" >"$WORK/$page.figure.out" 2>&1 ||
        fail "plan_figure.py $page.html: $(cat "$WORK/$page.figure.out")"
done
"$PY" - "$WORK/panda.figure.png" "$WORK/failed.figure.png" "$WORK/empty.figure.png" "$WORK/report/path_shelf_0001_MGS.png" <<'PYEOF' || fail "a picture is blank"
import sys
import matplotlib.image as mpimg
for name in sys.argv[1:]:
    image = mpimg.imread(name)[..., :3]
    drawn = (abs(image - 1.0).max(axis=2) > 0.1).mean()  # not the white background
    if image.shape[0] < 300 or drawn < 0.05 or image.std() < 0.05:
        sys.exit("%s: %dx%d, %.1f%% drawn, std %.3f" % (name, image.shape[1], image.shape[0], 100 * drawn, image.std()))
PYEOF
echo '<html>no data</html>' >"$WORK/nodata.html"
if "$PY" "$SOURCE_DIR/scripts/plan_figure.py" "$WORK/nodata.html" >"$WORK/nodata.out" 2>&1; then
    fail "plan_figure.py drew a page without plan data"
fi
grep -q "nodata.html: no plan view data in it" "$WORK/nodata.out" || fail "plan_figure.py: $(cat "$WORK/nodata.out")"

# A page whose data are broken must say so, not stay blank.
sed 's/"format":"ompl_mgs.plan_view"/"format":"something else"/' "$WORK/panda.html" >"$WORK/broken.html"

# browse PAGE EXPECT [view_check options...]
skipped=""
browse() {
    local page=$1 expect=$2
    shift 2
    "$PY" "$CHECK" "$WORK/$page.html" --screenshot "$WORK/$page.png" --expect "$expect" "$@" >"$WORK/$page.check" 2>&1
    local code=$?
    if [ "$code" -eq 77 ]; then
        skipped=$(cat "$WORK/$page.check")
    elif [ "$code" -ne 0 ]; then
        fail "$page.html in the browser: $(cat "$WORK/$page.check")"
    fi
}
browse panda ready --expect-status '^path found'
browse mobile ready --expect-status '^path found'
browse failed ready --expect-status '^no path'
browse meshes ready --expect-status '^path found'
browse empty ready
browse broken failed
cp "$WORK/bench/views/shelf_0001/MGS.html" "$WORK/bench_mgs.html" && browse bench_mgs ready
# OMPL_MGS_VIEW_SCREENSHOTS=DIR keeps the screenshots, to look at them.
[ -n "${OMPL_MGS_VIEW_SCREENSHOTS:-}" ] && mkdir -p "$OMPL_MGS_VIEW_SCREENSHOTS" && cp "$WORK"/*.png "$OMPL_MGS_VIEW_SCREENSHOTS/" 2>/dev/null

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
if [ -n "$skipped" ]; then
    echo "$skipped"
    echo "plan view: pages written and checked as files; the browser checks were skipped"
    exit 77
fi
echo "plan view: all cases passed (pages loaded in $(basename "$(command -v chromium || echo browser)"), canvases drawn)"
