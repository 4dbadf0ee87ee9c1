#!/usr/bin/env bash
# Fresh machine -> the test suite: install dependencies, build, run every CTest test
# (unit, regression, quick validation) in Release, then the unit and regression tests again
# under AddressSanitizer + UndefinedBehaviorSanitizer.
#   scripts/test.sh [--no-sanitize]
set -euo pipefail
# OpenMP threads sleep while they wait (libgomp's default spins): on a 2-core machine shared
# with other processes (ctest -j, a compile) spinning threads cost 10x (issue 4: the dam break
# 602 s spinning vs 42.5 s passive). libgomp reads this at start-up only, hence here.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sanitize=1
for a in "$@"; do
  case "$a" in
    --no-sanitize) sanitize=0 ;;
    *) echo "test.sh: unknown option '$a'" >&2; exit 2 ;;
  esac
done
jobs="${RYUSHI_JOBS:-$(nproc)}"
"$root/scripts/install-deps.sh"

echo "== Release build and tests"
"$root/scripts/build.sh" release
ctest --test-dir "$root/build" --output-on-failure -j "$jobs"

if [ "$sanitize" = 1 ]; then
  echo "== ASan + UBSan build and tests (unit, regression)"
  "$root/scripts/build.sh" asan
  # Without the five convergence studies that take 1-3 minutes each under the sanitizers (10 of
  # the 30 CPU minutes), whose code runs in their smaller twins, and the diverging notched column
  # (60 load steps, 10 s in Release, over 10 min under the sanitizers): all run in Release above.
  slow='^(TwoMaterials\.(Series|Parallel).*3D|SurfaceRows\.(SmoothFieldConvergesAtSecondOrder|UniaxialTensionWithUndeclaredFreeFaces|CantileverConvergesAtSecondOrder)|Viscoplastic\.ADivergingStepIsAnErrorNamingTheParticle)$'
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$root/build-asan" --output-on-failure -j "$jobs" -L "unit|regression" -E "$slow"
fi
