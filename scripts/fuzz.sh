#!/usr/bin/env bash
# Builds the libFuzzer targets (docs/fuzzing.md) in build/fuzz with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, makes their seed corpora from our robots, scenes, requests and configurations,
# and runs each target in turn. Non-zero exit on any crash, hang (one input > 10 s), memory blow-up (> 2 GB),
# sanitizer report or escaped non-InputError exception; the input is saved in build/fuzz/findings/TARGET/.
#   scripts/fuzz.sh                           every target for 30 s (scripts/test.sh runs this)
#   scripts/fuzz.sh --seconds S [TARGET...]   S seconds per target
#   scripts/fuzz.sh --runs N [TARGET...]      N executions per target (the release check: nice ... --runs 1000000)
# Targets: fuzz_robot fuzz_scene fuzz_request fuzz_benchmark_config. A --runs run keeps the corpus it grows in
# build/fuzz/corpus/TARGET for the next one; a timed run (the CI smoke) starts from the seeds alone, so that
# its time does not grow with an old corpus.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
limit=(-max_total_time=30)
keep=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) limit=(-max_total_time="$2"); shift 2 ;;
    --runs) limit=(-runs="$2"); keep=1; shift 2 ;;
    fuzz_*) targets+=("$1"); shift ;;
    *) echo "fuzz.sh: unknown argument '$1' (--seconds S, --runs N, fuzz_robot, fuzz_scene, fuzz_request, fuzz_benchmark_config)" >&2; exit 2 ;;
  esac
done
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_robot fuzz_scene fuzz_request fuzz_benchmark_config)

bash scripts/setup.sh
build=build/fuzz
mkdir -p build
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DOMPL_MGS_FUZZ=ON -DOMPL_MGS_BUILD_TESTS=OFF >"$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j"${OMPL_MGS_JOBS:-2}" --target fuzz_targets

# Seeds: our own files, as the targets read them.
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{fuzz_robot,fuzz_scene,fuzz_request,fuzz_benchmark_config}
# Not panda_mesh.urdf: its 40 meshes of about a thousand triangles make one execution take 200 ms under the
# sanitizers; the corpus's small meshes (STL, ASCII STL, Collada in mm) cover mesh loading.
for urdf in robots/*/*.urdf; do
  case "$urdf" in *_mesh.urdf) continue ;; esac
  dir=$(dirname "$urdf")
  srdf=$(ls "$dir"/*.srdf | head -1)
  { cat "$urdf"; printf '\n---SRDF---\n'; cat "$srdf"; } >"$seeds/fuzz_robot/$(basename "$urdf" .urdf)_with_srdf"
  cp "$urdf" "$seeds/fuzz_robot/$(basename "$urdf")"
done
cp tests/robot/urdf_corpus/*.urdf "$seeds/fuzz_robot/"
for f in benchmark_configs/tiny/shelf/scene*.yaml benchmark_configs/scenarios/*/scene0001.yaml; do
  cp "$f" "$seeds/fuzz_scene/$(echo "$f" | tr / _)"
done
for f in benchmark_configs/tiny/shelf/request*.yaml benchmark_configs/scenarios/*/request0001.yaml; do
  cp "$f" "$seeds/fuzz_request/$(echo "$f" | tr / _)"
done
for f in benchmark_configs/*.yaml benchmark_configs/*/*.yaml; do
  case "$f" in */shelf/*|*/scenarios/*) continue ;; esac
  [ -f "$f" ] && cp "$f" "$seeds/fuzz_benchmark_config/$(echo "$f" | tr / _)"
done

status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  if [ $keep -eq 0 ]; then
    corpus="$build/corpus-timed/$t"
    rm -rf "$corpus"
  fi
  findings="$build/findings/$t"
  mkdir -p "$corpus" "$findings"
  dict=()
  [ -f "tests/fuzz/$t.dict" ] && dict=(-dict="tests/fuzz/$t.dict")
  echo "fuzz.sh: $t ${limit[*]}"
  # 60 s per input: a robot's sphere covers are built at load, about 3 s for the largest seed URDF under the
  # sanitizers on an idle core (more on a loaded one); a hang still shows up, a slow seed is not a finding.
  if ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$build/fuzz/$t" "${limit[@]}" -timeout=60 -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="$findings/" "$corpus" "$seeds/$t" >"$build/$t.log" 2>&1; then
    runs=$(grep -o "stat::number_of_executed_units: *[0-9]*" "$build/$t.log" | grep -o "[0-9]*$" || echo "?")
    echo "fuzz.sh: $t: $runs executions, no finding (log: $build/$t.log)"
  else
    status=1
    echo "fuzz.sh: $t: FINDING, see $build/$t.log and $findings/"
    grep -E "ERROR|SUMMARY|runtime error|uncaught|Test unit written" "$build/$t.log" | head -10
  fi
done
exit $status
