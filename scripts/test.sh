#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test through ctest. Exits non-zero on any failure.
#   scripts/test.sh              Release build of the library, programs and tests in build/test, then every
#                                libFuzzer target for 30 s (scripts/fuzz.sh, build/fuzz)
#   scripts/test.sh --sanitize   the unit tests under AddressSanitizer + UndefinedBehaviorSanitizer in build/asan
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
mkdir -p build

if [ "${1:-}" = "--sanitize" ]; then
  bash scripts/build.sh build/asan -DOMPL_MGS_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest --test-dir build/asan -L unit --output-on-failure -j2
  exit 0
fi

bash scripts/build.sh build/test
ctest --test-dir build/test --output-on-failure -j2
bash scripts/fuzz.sh --seconds "${OMPL_MGS_FUZZ_SECONDS:-30}"
