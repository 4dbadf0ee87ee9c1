#!/usr/bin/env bash
# interrupt.sh SIGNAL CODE RYUSHI CASE OUT: a run sent SIGNAL once it has written its first
# snapshot must exit with CODE, leave summary.json with "status": "interrupted", and a PVD whose
# every snapshot exists.
set -u
signal="$1"; code="$2"; ryushi="$3"; case="$4"; out="$5"
rm -rf "$out"
"$ryushi" run "$case" -q -o "$out" --threads 1 &
pid=$!
for _ in $(seq 1 600); do
  [ -n "$(ls "$out"/snapshots/*.vtu 2>/dev/null)" ] && break
  sleep 0.1
done
sleep 0.5
kill -s "$signal" "$pid"
wait "$pid"; rc=$?
if [ "$rc" -ne "$code" ]; then echo "expected exit code $code after SIG$signal, got $rc"; exit 1; fi
if ! grep -q '"status": "interrupted"' "$out/summary.json"; then echo "summary.json not interrupted:"; cat "$out/summary.json"; exit 1; fi
for f in $(grep -o 'file="[^"]*"' "$out"/*.pvd | sed 's/.*file="//; s/"$//'); do
  [ -s "$out/$f" ] || { echo "the PVD names $f, which is missing"; exit 1; }
done
echo "ok: SIG$signal -> exit $rc, $(grep -c 'file=' "$out"/*.pvd) snapshots, $(grep '"simulated_time"' "$out/summary.json")"
