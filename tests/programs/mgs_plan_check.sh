#!/usr/bin/env bash
# mgs_plan --check: exit codes 0 (all valid), 1 (some state invalid), 2 (bad input, one line on stderr),
# on small files written here, with robots/panda from the source tree.
# Usage: bash mgs_plan_check.sh BUILD_DIR SOURCE_DIR
set -u
BUILD_DIR=$1
SOURCE_DIR=$2
PLAN="$BUILD_DIR/bin/mgs_plan"
PANDA="$SOURCE_DIR/robots/panda"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# run NAME EXPECTED_CODE ARGS... : runs mgs_plan (bounded in time) and checks the exit code.
run() {
    local name=$1 expected=$2
    shift 2
    timeout 120 "$PLAN" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err"
    local code=$?
    if [ "$code" -ne "$expected" ]; then
        fail "$name: exit $code, expected $expected; stdout: $(cat "$WORK/$name.out"); stderr: $(cat "$WORK/$name.err")"
    fi
    if [ "$expected" -eq 2 ]; then
        local lines
        lines=$(wc -l <"$WORK/$name.err")
        [ "$lines" -eq 1 ] || fail "$name: expected one line on stderr, got $lines: $(cat "$WORK/$name.err")"
    fi
}

# expect_line NAME STREAM REGEX : the output has a line matching REGEX.
expect_line() {
    grep -Eq "$3" "$WORK/$1.$2" || fail "$1: no line matching '$3' in $2: $(cat "$WORK/$1.$2")"
}

cat >"$WORK/scene.yaml" <<'YAML'
name: shelf
world:
  collision_objects:
    - id: shelf_top
      header: {frame_id: panda_link0}
      primitives: [{type: box, dimensions: [0.4, 0.8, 0.02]}]
      primitive_poses: [{position: [0.6, 0, 0.6], orientation: [0, 0, 0, 1]}]
YAML

START='[panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]'
cat >"$WORK/valid.yaml" <<YAML
group_name: panda_arm
start_state:
  joint_state:
    name: $START
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 0.3}
YAML
cat >"$WORK/invalid.yaml" <<YAML
group_name: panda_arm
start_state:
  joint_state:
    name: $START
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint2, position: 0.6}
      - {joint_name: panda_joint4, position: -1.5}
  - joint_constraints:
      - {joint_name: panda_joint4, position: 0.5}
YAML

ROBOT=(--urdf "$PANDA/panda.urdf" --srdf "$PANDA/panda.srdf" --package "panda=$PANDA")

run valid 0 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --check
expect_line valid out '^start valid$'
expect_line valid out '^goal 0 valid$'

# Link padding: the same valid states collide once the moving links grow by 0.4 m (the shelf is 0.6 m away);
# a negative padding is bad input naming the option's field.
run padded 1 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --check --padding 0.4
expect_line padded out '^start invalid: panda_[a-z0-9]+ <-> shelf_top$'
run padded_small 0 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --check --padding 0.01
run padded_negative 2 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --check --padding -0.01
expect_line padded_negative err 'padding'

# Checking modes (docs/scene.md): both state checks give the same answers; a plan records the modes it was
# made with; unknown modes are bad input naming the option.
run fcl_check 1 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/invalid.yaml" --check --state-check fcl
expect_line fcl_check out '^goal 0 invalid: panda_[a-z0-9]+ <-> shelf_top$'
run fcl_sampled 0 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --planner RRTConnect \
    --time 5 --state-check fcl --motion-check sampled --json "$WORK/fcl_sampled.json"
expect_line fcl_sampled json '"state_check": "fcl"'
expect_line fcl_sampled json '"motion_check": "sampled"'
run default_modes 0 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --planner RRTConnect \
    --time 5 --json "$WORK/default_modes.json"
expect_line default_modes json '"state_check": "covers"'
expect_line default_modes json '"motion_check": "certified"'
# The checker's counters for the solve: FCL decided every state with --state-check fcl, and (OMPL's own
# motion validator checking the states) no certified motion; by default certified motions and cover decisions.
expect_line fcl_sampled json '^    "by_fcl": [1-9][0-9]*,$'
expect_line fcl_sampled json '^    "cover_free": 0,$'
expect_line fcl_sampled json '^    "certified_segments": 0,$'
expect_line default_modes json '^    "motions": [1-9][0-9]*,$'
expect_line default_modes json '^    "certified_segments": [1-9][0-9]*,$'
expect_line default_modes json '^    "cover_free": [1-9][0-9]*,$'
run state_check_bad 2 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --check --state-check gjk
expect_line state_check_bad err "^--state-check: unknown state check 'gjk' \(covers or fcl\)$"
run motion_check_bad 2 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --check --motion-check all
expect_line motion_check_bad err "^--motion-check: unknown motion check 'all' \(certified or sampled\)$"

run invalid 1 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/invalid.yaml" --check
expect_line invalid out '^start valid$'
expect_line invalid out '^goal 0 invalid: panda_[a-z0-9]+ <-> shelf_top$'
expect_line invalid out '^goal 1 invalid: joint panda_joint4 out of limits$'

# The meshed Panda reads too (meshes through package://panda).
run meshed 1 --urdf "$PANDA/panda_mesh.urdf" --srdf "$PANDA/panda.srdf" --package "panda=$PANDA" \
    --scene "$WORK/scene.yaml" --request "$WORK/invalid.yaml" --check
expect_line meshed out '^goal 0 invalid: panda_[a-z0-9]+ <-> shelf_top$'

# Bad input: exit 2, one line on stderr that names the file (and field).
run missing_scene 2 "${ROBOT[@]}" --scene "$WORK/nope.yaml" --request "$WORK/valid.yaml" --check
expect_line missing_scene err 'nope.yaml'

printf 'world: {collision_objects: [\n' >"$WORK/malformed.yaml"
run malformed 2 "${ROBOT[@]}" --scene "$WORK/malformed.yaml" --request "$WORK/valid.yaml" --check
expect_line malformed err 'malformed.yaml: malformed YAML'

head -c 3000 /dev/urandom >"$WORK/garbage.yaml"
timeout 120 "$PLAN" "${ROBOT[@]}" --scene "$WORK/garbage.yaml" --request "$WORK/valid.yaml" --check \
    >/dev/null 2>"$WORK/garbage.err"
code=$?
[ "$code" -eq 2 ] || fail "garbage scene: exit $code, expected 2"

sed 's/dimensions: \[0.4, 0.8, 0.02\]/dimensions: [0.4, .nan, 0.02]/' "$WORK/scene.yaml" >"$WORK/nan.yaml"
run nan 2 "${ROBOT[@]}" --scene "$WORK/nan.yaml" --request "$WORK/valid.yaml" --check
expect_line nan err 'nan.yaml: world.collision_objects\[0\].primitives\[0\].dimensions\[1\]'

sed 's/type: box/type: pyramid/' "$WORK/scene.yaml" >"$WORK/pyramid.yaml"
run pyramid 2 "${ROBOT[@]}" --scene "$WORK/pyramid.yaml" --request "$WORK/valid.yaml" --check
expect_line pyramid err "unknown primitive type 'pyramid'"

sed 's/group_name: panda_arm/group_name: tentacle/' "$WORK/valid.yaml" >"$WORK/group.yaml"
run unknown_group 2 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/group.yaml" --check
expect_line unknown_group err "group.yaml: group_name: unknown group 'tentacle'"
run unknown_group_flag 2 "${ROBOT[@]}" --group tentacle --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --check
expect_line unknown_group_flag err "^--group: unknown group 'tentacle'"

sed 's/joint_name: panda_joint1/joint_name: panda_joint9/' "$WORK/valid.yaml" >"$WORK/joint.yaml"
run unknown_joint 2 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/joint.yaml" --check
expect_line unknown_joint err "joint.yaml: goal_constraints\[0\].joint_constraints\[0\].joint_name: unknown joint 'panda_joint9'"

cat >"$WORK/mesh_scene.yaml" <<'YAML'
world:
  collision_objects:
    - id: statue
      meshes: [{resource: meshes/missing.stl}]
      mesh_poses: [{position: [1, 0, 0], orientation: [0, 0, 0, 1]}]
YAML
run bad_mesh 2 "${ROBOT[@]}" --scene "$WORK/mesh_scene.yaml" --request "$WORK/valid.yaml" --check
expect_line bad_mesh err 'mesh_scene.yaml: world.collision_objects\[0\].meshes\[0\]'

# Planning stopped by the node cap: exit 1 and the status by name (OMPL 1.5 has none for ABORT).
run node_cap 1 "${ROBOT[@]}" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --planner WAStar --time 10 \
    --param max_nodes=5
expect_line node_cap out '^WAStar: Aborted \(the node cap'

run bad_package 2 "${ROBOT[@]}" --package nodir --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --check
run missing_urdf 2 --urdf "$WORK/none.urdf" --scene "$WORK/scene.yaml" --request "$WORK/valid.yaml" --check
run no_urdf_flag 2 --scene "$WORK/scene.yaml" --check
run unknown_flag 2 "${ROBOT[@]}" --check --frobnicate

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "mgs_plan --check: all cases passed"
