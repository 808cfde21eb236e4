#!/usr/bin/env bash
# Records what the lattice planners do on the first query of each of the seven scenarios, so that a change of
# the search code can be checked against it bit for bit (paths with 17 digits, every counter but the timings).
#   scripts/record_search_queries.sh BIN_DIR OUT_FILE [max_expansions]
# An expansion budget (max_expansions, default 4000) instead of a time limit makes the record independent of
# the machine's speed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:?usage: $0 BIN_DIR OUT_FILE [max_expansions]}"
out="${2:?usage: $0 BIN_DIR OUT_FILE [max_expansions]}"
cap="${3:-4000}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
: >"$out"
for scenario in panda_shelf panda_bin panda_cage mm_passage mm_deep_shelf mm_table mm_warehouse; do
    case "$scenario" in
        panda_*) robot=(--urdf "$root/robots/panda/panda.urdf" --srdf "$root/robots/panda/panda.srdf" --end-effector panda_hand) ;;
        *) robot=(--urdf "$root/robots/ridgeback_ur10e/ridgeback_ur10e.urdf" --srdf "$root/robots/ridgeback_ur10e/ridgeback_ur10e.srdf" --end-effector tool0) ;;
    esac
    dir="$root/benchmark_configs/scenarios/$scenario"
    for spec in MGS WAStar:weight=50 FocalSearch MGS:lazy_edges=0 WAStar:lazy_edges=0; do
        planner="${spec%%:*}"
        params=(--param "max_expansions=$cap")
        [ "$spec" != "$planner" ] && params+=(--param "${spec#*:}")
        "$bin/mgs_plan" "${robot[@]}" --scene "$dir/scene0001.yaml" --request "$dir/request0001.yaml" \
            --planner "$planner" --time 600 --padding 0.01 "${params[@]}" --json "$tmp/r.json" >/dev/null 2>&1 || true
        /usr/bin/python3 - "$tmp/r.json" "$scenario" "$spec" >>"$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
counters = {k: v for k, v in d.get("counters", {}).items() if "time" not in k}
print(sys.argv[2], sys.argv[3], d["status"].split(" (")[0], "states", len(d.get("path") or []))
print("  counters", json.dumps(counters, sort_keys=True))
print("  path", json.dumps(d.get("path")))
PY
    done
done
