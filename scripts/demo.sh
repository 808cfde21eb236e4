#!/usr/bin/env bash
# Installs what is missing, builds Release, runs the main job and prints where its results are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
mkdir -p build
bash scripts/build.sh build/release -DOMPL_MGS_BUILD_TESTS=OFF
bash scripts/run_demo.sh build/release
