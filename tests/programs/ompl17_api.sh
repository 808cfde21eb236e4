#!/usr/bin/env bash
# Our sources that use ompl::geometric::PathSimplifier compile against OMPL 1.7's interface of it (which
# renamed shortcutPath to partialShortcutPath, ompl#1120), without an OMPL 1.7 install: the compile commands of
# this build, with stand-ins for OMPL 1.7's config.h and PathSimplifier.h (ompl17_api/) found first.
# Usage: bash ompl17_api.sh BUILD_DIR SOURCE_DIR
set -u
BUILD_DIR=$(cd "$1" && pwd)
SOURCE_DIR=$(cd "$2" && pwd)
OVERLAY="$SOURCE_DIR/tests/programs/ompl17_api"
[ -f "$BUILD_DIR/compile_commands.json" ] || { echo "FAIL: no $BUILD_DIR/compile_commands.json"; exit 1; }
/usr/bin/python3 - "$BUILD_DIR/compile_commands.json" "$OVERLAY" "$SOURCE_DIR" <<'PY'
import json, shlex, subprocess, sys
commands, overlay, source = sys.argv[1], sys.argv[2], sys.argv[3]
wanted = ["src/path/SeededPathSimplifier.cpp", "src/benchmark/SolutionSimplification.cpp",
          "src/benchmark/ExperimentRunner.cpp", "src/apps/mgs_plan.cpp"]
entries = {e["file"]: e for e in json.load(open(commands))}
failures = 0
for rel in wanted:
    entry = entries.get(source + "/" + rel)
    if entry is None:
        print("FAIL: %s is not in the compile commands" % rel)
        failures += 1
        continue
    args = shlex.split(entry["command"]) if "command" in entry else entry["arguments"]
    # Drop the launcher (ccache) and the output; check syntax and types only, the stand-ins first.
    while args and not args[0].endswith(("c++", "g++", "clang++")):
        args = args[1:]
    out = [a for i, a in enumerate(args) if a != "-o" and (i == 0 or args[i - 1] != "-o")]
    out = [out[0], "-I" + overlay] + out[1:] + ["-fsyntax-only"]
    result = subprocess.run(out, cwd=entry["directory"], capture_output=True, text=True)
    if result.returncode != 0:
        print("FAIL: %s does not compile against OMPL 1.7's PathSimplifier:\n%s" % (rel, result.stderr[-3000:]))
        failures += 1
sys.exit(1 if failures else 0)
PY
status=$?
[ $status -eq 0 ] && echo "OMPL 1.7 PathSimplifier interface: our sources compile"
exit $status
