#!/usr/bin/env bash
# The fluid step's cost vs N (issue 4 item 8): bench_fluid on the 2D dam break at 1e4, 1e5, 1e6
# fluid particles and the 3D dam break (bench/cases/dam_break_3d.toml) at 1e5 (and 1e6 with
# BIG3D=1: ~1.7 M particles, several GiB), for cg_ic and cg_amg, 2 threads, passive OpenMP
# waits. Each line is bench_fluid's CSV (medians over the timed steps after the warm-up).
#
#   bench/fluid_scaling.sh > scaling.csv       (BUILD_DIR default build-bench, THREADS default 2)
set -euo pipefail
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-bench}
threads=${THREADS:-2}
if [ -z "${NO_BUILD:-}" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRYUSHI_SANITIZE=OFF -DRYUSHI_BUILD_BENCH=ON >/dev/null
  cmake --build "$build" --target bench_fluid -j"${JOBS:-1}" >&2
fi
b="$build/bench/bench_fluid"
"$b" 2628 header=1 steps=0 warmup=0 | head -1
for solver in cg_ic cg_amg; do
  for n in 10000 100000; do "$b" $n solver=$solver threads="$threads"; done
  "$b" 1000000 solver=$solver threads="$threads" warmup=2 steps=3
  "$b" 100000 solver=$solver threads="$threads" case="$root/bench/cases/dam_break_3d.toml"
  if [ -n "${BIG3D:-}" ]; then
    "$b" 1000000 solver=$solver threads="$threads" warmup=2 steps=3 case="$root/bench/cases/dam_break_3d.toml"
  fi
done
