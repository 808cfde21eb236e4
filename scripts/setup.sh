#!/usr/bin/env bash
# Installs, from Debian 12's archive, every package ompl_mgs needs to build, test, benchmark and plot.
# Idempotent and quiet: when everything is installed it prints nothing and changes nothing.
set -euo pipefail

packages=(
  build-essential cmake ccache pkg-config
  clang libclang-rt-14-dev         # the libFuzzer targets (scripts/fuzz.sh)
  libompl-dev ompl-demos           # the planning library; ompl-demos ships ompl_benchmark_statistics
  libeigen3-dev                    # kinematics and linear algebra
  libfcl-dev                       # collision checking and distance
  liburdfdom-dev liburdfdom-headers-dev   # URDF parsing
  libassimp-dev                    # mesh loading (STL, DAE, OBJ)
  libboost-dev libboost-filesystem-dev libboost-system-dev libboost-serialization-dev
  libyaml-cpp-dev                  # MoveIt scene/request YAML and benchmark configs
  libnanoflann-dev                 # nearest-neighbour index over frontier states
  libcli11-dev                     # command-line flags of mgs_plan / mgs_benchmark
  catch2                           # unit tests
  python3 python3-numpy python3-matplotlib sqlite3   # database -> tables and plots
  chromium                         # headless browser: the plan view's page test (tests/programs/view_browser.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
