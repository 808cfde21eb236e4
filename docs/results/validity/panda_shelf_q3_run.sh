#!/bin/bash
# usage: run.sh PLANNER N  -> lines: variant wall user
cd /work/wt/i16b
Q="--urdf robots/panda/panda.urdf --srdf robots/panda/panda.srdf --end-effector panda_hand --scene benchmark_configs/scenarios/panda_shelf/scene0003.yaml --request benchmark_configs/scenarios/panda_shelf/request0003.yaml --padding 0.01 --time 5"
P=$1; N=$2
for i in $(seq $N); do
  for v in ${VARIANTS:-new fclsampled base}; do
    case $v in
      new) cmd="build/test/bin/mgs_plan $Q";;
      fclsampled) cmd="build/test/bin/mgs_plan $Q --state-check fcl --motion-check sampled";;
      main) cmd="/work/main/build/test/bin/mgs_plan $Q";;
      base) cmd="/work/wt/base1b/build/bin/mgs_plan $Q";;
    esac
    out=$( { /usr/bin/time -f "USER %U" nice $cmd --planner $P 2>&1; } 2>&1 | grep -E "^$P:|^USER" | tr '\n' ' ')
    echo "$v $out"
  done
done
