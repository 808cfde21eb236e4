#!/usr/bin/env bash
# mgs_plan on bad, hostile and boundary input (docs/bad_input.md): exit 2 with one line on stderr naming the
# option, file or field, never a hang, a crash or a silent default; and OMPL's planners set up as
# mgs_benchmark sets them up (BiTRRT solves the tiny shelf queries).
# Usage: bash mgs_plan_input.sh BUILD_DIR SOURCE_DIR
set -u
BUILD_DIR=$1
SOURCE_DIR=$2
PLAN="$BUILD_DIR/bin/mgs_plan"
PANDA="$SOURCE_DIR/robots/panda"
SHELF="$SOURCE_DIR/benchmark_configs/tiny/shelf"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

ROBOT=(--urdf "$PANDA/panda.urdf" --srdf "$PANDA/panda.srdf" --package "panda=$PANDA")
QUERY=(--scene "$SHELF/scene0001.yaml" --request "$SHELF/request0001.yaml")

# bad NAME PATTERN ARGS... : the program refuses ARGS with one line matching PATTERN (support/bad_input.bash).
source "$SOURCE_DIR/tests/programs/support/bad_input.bash"
bad() { expect_bad_input "$PLAN" "$@"; }

# Time limits that cannot be meant (they used to time out at once, or -1 silently meant 5 s).
for t in nan inf 1e308 0 -1 86401; do
    bad "time_$t" "^--time: a time limit must be a number of seconds in \(0, 86400\]" "${ROBOT[@]}" "${QUERY[@]}" --time "$t"
done
# Padding that overflows (1.7e308 made every collision vanish) or is a unit mistake.
bad padding_huge "^--padding: padding must be a number of metres in \[0, 1\], got 1.7e\+308" \
    "${ROBOT[@]}" "${QUERY[@]}" --check --padding 1.7e308
bad padding_mm "^--padding: " "${ROBOT[@]}" "${QUERY[@]}" --check --padding 10

# Files that are not files: a folder, an endless device, a huge sparse file.
bad scene_folder "$SHELF: is a folder, not a scene file" --urdf "$PANDA/panda.urdf" --srdf "$PANDA/panda.srdf" \
    --scene "$SHELF" --request "$SHELF/request0001.yaml" --check
bad scene_zero "^/dev/zero: is not a regular file" "${ROBOT[@]}" --scene /dev/zero --request "$SHELF/request0001.yaml" --check
bad request_zero "^/dev/zero: is not a regular file" "${ROBOT[@]}" --scene "$SHELF/scene0001.yaml" --request /dev/zero --check
# A lone ',' made the YAML alias check read empty documents for ever (found by fuzz_request).
printf '# a scene\n,\n' >"$WORK/comma.yaml"
bad scene_comma "comma.yaml" "${ROBOT[@]}" --scene "$WORK/comma.yaml" --request "$SHELF/request0001.yaml" --check
bad request_comma "comma.yaml" "${ROBOT[@]}" --scene "$SHELF/scene0001.yaml" --request "$WORK/comma.yaml" --check
truncate -s 40M "$WORK/huge.yaml"
bad scene_huge "huge.yaml: the scene file has 41943040 bytes, more than the 32 MiB" \
    "${ROBOT[@]}" --scene "$WORK/huge.yaml" --request "$SHELF/request0001.yaml" --check

# --json: an empty name, and a full disk (it used to exit 0 without the JSON).
bad json_empty "^--json: empty file name" "${ROBOT[@]}" "${QUERY[@]}" --planner RRTConnect --time 5 --json ''
bad json_full "^/dev/full: cannot write the --json file in full" "${ROBOT[@]}" "${QUERY[@]}" --planner RRTConnect \
    --time 5 --json /dev/full
bad json_folder "^$WORK/none/plan.json: cannot write the --json file: no folder '$WORK/none'$" "${ROBOT[@]}" \
    "${QUERY[@]}" --planner RRTConnect --time 5 --json "$WORK/none/plan.json"
grep -q "^RRTConnect" "$WORK/json_folder.out" && fail "json_folder: planned before the --json folder was checked"
bad view_folder "^$WORK/none/plan.html: cannot write the plan view \(--view\): no folder '$WORK/none'$" "${ROBOT[@]}" \
    "${QUERY[@]}" --planner RRTConnect --time 5 --view "$WORK/none/plan.html"
grep -q "^RRTConnect" "$WORK/view_folder.out" && fail "view_folder: planned before the --view folder was checked"

# Planner parameters: parsed against the declared type and range, one line naming planner, parameter, value.
bad param_negative "^--param max_nodes=-5: MGS parameter 'max_nodes' takes a whole number >= 0.*got '-5'$" \
    "${ROBOT[@]}" "${QUERY[@]}" --param epsilon=50 --param max_nodes=-5
bad param_fraction "^--param max_subgraphs=1.5: MGS parameter 'max_subgraphs' takes a whole number" \
    "${ROBOT[@]}" "${QUERY[@]}" --param max_subgraphs=1.5
bad param_text "^--param max_subgraphs=abc: MGS parameter 'max_subgraphs' .*got 'abc'$" \
    "${ROBOT[@]}" "${QUERY[@]}" --param max_subgraphs=abc
bad param_range "^--param connect_radius=-5: MGS parameter 'connect_radius' takes values in \[-1, 1000\]" \
    "${ROBOT[@]}" "${QUERY[@]}" --param connect_radius=-5
bad param_ompl "^--param range=-2: RRTConnect parameter 'range' takes values in \[0, 10000\]" \
    "${ROBOT[@]}" "${QUERY[@]}" --planner RRTConnect --param range=-2
bad segment_factor "^--valid-segment-count-factor: must be a whole number in \[1, 1000\], got 0" \
    "${ROBOT[@]}" "${QUERY[@]}" --check --valid-segment-count-factor 0

# A goal that constrains one joint twice (the second used to win).
cat >"$WORK/twice.yaml" <<'YAML'
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 0.3}
      - {joint_name: panda_joint2, position: 0.1}
      - {joint_name: panda_joint1, position: 0.4}
YAML
bad goal_twice "twice.yaml: goal_constraints\[0\]\.joint_constraints\[2\]\.joint_name: joint 'panda_joint1' is constrained twice" \
    "${ROBOT[@]}" --scene "$SHELF/scene0001.yaml" --request "$WORK/twice.yaml" --check

# A mesh path that climbs out of its package.
cat >"$WORK/escape.urdf" <<'URDF'
<robot name="escape">
  <link name="base"/>
  <link name="arm"><collision><geometry><mesh filename="package://panda/../../../etc/hostname"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
URDF
bad package_escape "escape.urdf: link 'arm' collision 0 <mesh> filename: 'package://panda/../../../etc/hostname' leaves the folder of package 'panda'" \
    --urdf "$WORK/escape.urdf" --package "panda=$PANDA" --group arm --check

# The same set-up as mgs_benchmark: with 1-degree segments BiTRRT rarely connects its trees; with the shared
# default K = 8 it solves these queries in milliseconds. The factor the state space ended up with is in --json.
for q in 0001 0002 0003; do
    timeout 60 "$PLAN" "${ROBOT[@]}" --scene "$SHELF/scene$q.yaml" --request "$SHELF/request$q.yaml" --planner BiTRRT \
        --time 10 --json "$WORK/bitrrt$q.json" >"$WORK/bitrrt.out" 2>&1 || fail "BiTRRT on tiny shelf $q: $(cat "$WORK/bitrrt.out")"
    grep -q "^BiTRRT: Exact solution" "$WORK/bitrrt.out" || fail "BiTRRT on $q: $(cat "$WORK/bitrrt.out")"
    grep -q '"valid_segment_count_factor": 8,' "$WORK/bitrrt$q.json" || fail "default factor not 8: $(cat "$WORK/bitrrt$q.json")"
done
# K = 1 reaches the space, and (sampling is random, one run may get lucky) at least one of five 1 s runs times out.
timeouts=0
for run in 1 2 3 4 5; do
    timeout 60 "$PLAN" "${ROBOT[@]}" "${QUERY[@]}" --planner BiTRRT --time 1 --valid-segment-count-factor 1 \
        --json "$WORK/bitrrt1.json" >"$WORK/bitrrt1.out" 2>&1
    [ $? -eq 1 ] && timeouts=$((timeouts + 1))
    grep -q '"valid_segment_count_factor": 1,' "$WORK/bitrrt1.json" || fail "--valid-segment-count-factor 1 not applied"
done
[ "$timeouts" -ge 1 ] || fail "BiTRRT with 1-degree segments solved the query 5 times of 5: the factor test shows nothing"

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "mgs_plan bad input: all cases passed"
