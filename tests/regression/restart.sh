#!/usr/bin/env bash
# restart.sh SIGNAL RYUSHI CASE WORK ARGS...: a run stopped by SIGNAL (KILL: a crash; INT: a
# graceful stop) once its first checkpoint is written, then restarted with --restart, must end
# with the same files as the same run uninterrupted: every snapshot, probe CSV and the PVD
# byte for byte, and the same step count.
set -u
signal="$1"; ryushi="$2"; case="$3"; work="$4"; shift 4
rm -rf "$work"; mkdir -p "$work"
"$ryushi" run "$case" -q -o "$work/whole" "$@" || { echo "the uninterrupted run failed"; exit 1; }
"$ryushi" run "$case" -q -o "$work/stopped" "$@" &
pid=$!
for _ in $(seq 1 3000); do
  [ -s "$work/stopped/checkpoint.ryushi" ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.01
done
kill -s "$signal" "$pid" 2>/dev/null
wait "$pid"; rc=$?
if [ "$rc" -eq 0 ]; then echo "the run ended before SIG$signal reached it: make it longer"; exit 1; fi
stopped_at=$(grep -o '"simulated_time": [^,]*' "$work/stopped/summary.json" 2>/dev/null || echo "(killed: no summary)")
"$ryushi" run "$case" -q --restart "$work/stopped" "$@" || { echo "the restarted run failed"; exit 1; }
fail=0
files=0
for f in $(cd "$work/whole" && ls snapshots/*.vtu probes/*.csv 2>/dev/null) $(cd "$work/whole" && ls *.pvd); do
  files=$((files + 1))
  cmp -s "$work/whole/$f" "$work/stopped/$f" || { echo "differs: $f"; fail=1; }
done
[ "$(ls "$work/whole/snapshots" | wc -l)" -eq "$(ls "$work/stopped/snapshots" | wc -l)" ] || { echo "snapshot counts differ"; fail=1; }
steps() { grep -o '"steps": [0-9]*' "$1/summary.json"; }
[ "$(steps "$work/whole")" = "$(steps "$work/stopped")" ] || { echo "steps differ: $(steps "$work/whole") vs $(steps "$work/stopped")"; fail=1; }
[ $fail -eq 0 ] && echo "ok: SIG$signal (exit $rc, $stopped_at), restarted: $files files identical, $(steps "$work/whole")"
exit $fail
