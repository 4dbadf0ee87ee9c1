#!/usr/bin/env bash
# Fresh machine -> a finished default run: install dependencies, build, run the default case.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
RYUSHI_TARGETS=ryushi "$root/scripts/build.sh" release
case_file="$root/cases/dam_break_2d/case.toml"
out="$root/out/dam_break_2d"
"$root/build/ryushi" run "$case_file" -o "$out" "$@"
