#!/usr/bin/env bash
# Configure and build ryushi.  Usage: scripts/build.sh [release|asan] [extra cmake args...]
#   release -> build/       (-O3, OpenMP; the default)
#   asan    -> build-asan/  (Debug, AddressSanitizer + UndefinedBehaviorSanitizer; without hypre:
#                            OpenMPI's start-up leaks from components it has unloaded, which
#                            LeakSanitizer can neither attribute nor suppress)
# RYUSHI_TARGETS="ryushi ..." builds only those targets; RYUSHI_JOBS sets the parallel jobs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
config="${1:-release}"
shift || true
jobs="${RYUSHI_JOBS:-$(nproc)}"
case "$config" in
  release) dir="$root/build"; args=(-DCMAKE_BUILD_TYPE=Release) ;;
  asan)    dir="$root/build-asan"; args=(-DCMAKE_BUILD_TYPE=Debug -DRYUSHI_SANITIZE=ON -DRYUSHI_BUILD_BENCH=OFF -DRYUSHI_WITH_HYPRE=OFF) ;;
  *) echo "build.sh: unknown configuration '$config' (release|asan)" >&2; exit 2 ;;
esac
generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
if [ ! -f "$dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$dir" "${generator[@]}" "${args[@]}" "$@"
else
  cmake -S "$root" -B "$dir" "${args[@]}" "$@" >/dev/null
fi
targets=()
for t in ${RYUSHI_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$dir" -j "$jobs" "${targets[@]}"
