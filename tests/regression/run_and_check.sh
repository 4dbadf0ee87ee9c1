#!/usr/bin/env bash
# run_and_check.sh EXPECTED.csv OUT_DIR RYUSHI ARGS...: runs `RYUSHI run ARGS... -o OUT_DIR`, then
# compares its probe values with EXPECTED.csv (probe_values.py check: each within the tolerance
# the file gives, with its reason).
set -euo pipefail
expected="$1"; out="$2"; shift 2
ryushi="$1"; shift
rm -rf "$out"
"$ryushi" run "$@" -o "$out" --quiet
exec /usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/probe_values.py" check "$out" "$expected"
