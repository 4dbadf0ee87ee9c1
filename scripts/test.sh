#!/usr/bin/env bash
# Fresh machine -> the test suite: install dependencies, build, run every CTest test
# (unit, regression, quick validation) in Release, then the unit and regression tests again
# under AddressSanitizer + UndefinedBehaviorSanitizer.
#   scripts/test.sh [--no-sanitize]
set -euo pipefail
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
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$root/build-asan" --output-on-failure -j "$jobs" -L "unit|regression"
fi
