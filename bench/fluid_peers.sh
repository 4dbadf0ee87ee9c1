#!/usr/bin/env bash
# The side-by-side table against the MPS peers and PySPH (bench/fluid_peers.py; README.md
# "Fluid: ryushi against the peers"): builds `ryushi` Release and runs the peers' dam breaks.
#
#   bench/fluid_peers.sh [--repeat 3] [--solver cg_amg] [--only mpsbasic,polymps,pysph]
#
# Environment: BUILD_DIR (default build-bench), OUT_DIR (default BUILD_DIR/fluid-peers).
set -euo pipefail
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-bench}
out=${OUT_DIR:-$build/fluid-peers}
if [ -z "${NO_BUILD:-}" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRYUSHI_SANITIZE=OFF -DRYUSHI_BUILD_BENCH=ON >/dev/null
  cmake --build "$build" --target ryushi -j"${JOBS:-1}" >&2
fi
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" "$root/bench/fluid_peers.py" "$build/ryushi" "$out" "$@" | tee "$out.md"
