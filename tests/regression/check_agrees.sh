#!/usr/bin/env bash
# check_agrees.sh RYUSHI OUT CASE...: for every case, `ryushi check` and `ryushi run` with
# --set simulation.end_time=0 (both: the same input) must agree: both succeed, or both fail with
# the same exit code and the same message (a case that passes check does not fail run for an
# input reason).
set -u
ryushi="$1"; out="$2"; shift 2
fail=0
for case in "$@"; do
  name="$(basename "$case" .toml)"
  check_err="$("$ryushi" check "$case" --set simulation.end_time=0 2>&1 >/dev/null)"; check_rc=$?
  run_err="$("$ryushi" run "$case" -q -o "$out/$name" --set simulation.end_time=0 2>&1 >/dev/null)"; run_rc=$?
  if [ "$check_rc" -ne "$run_rc" ] || [ "$check_err" != "$run_err" ]; then
    echo "DISAGREE $name: check rc $check_rc '$check_err'; run rc $run_rc '$run_err'"
    fail=1
  else
    echo "agree $name: rc $check_rc${check_err:+: $check_err}"
  fi
done
exit $fail
