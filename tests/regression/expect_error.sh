#!/usr/bin/env bash
# expect_error.sh PATTERN CMD...: CMD must exit with code 1 and print exactly one line on
# stderr that matches the extended regex PATTERN (a clear error, not a crash).
set -u
pattern="$1"; shift
err="$(mktemp)"
"$@" >/dev/null 2>"$err"
rc=$?
lines=$(wc -l < "$err")
msg="$(cat "$err")"; rm -f "$err"
if [ "$rc" -ne 1 ]; then echo "expected exit code 1, got $rc; stderr: $msg"; exit 1; fi
if [ "$lines" -ne 1 ]; then echo "expected one line on stderr, got $lines: $msg"; exit 1; fi
if ! grep -Eq -- "$pattern" <<<"$msg"; then echo "stderr does not match /$pattern/: $msg"; exit 1; fi
echo "ok: $msg"
