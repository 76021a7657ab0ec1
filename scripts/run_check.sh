#!/usr/bin/env bash
# run_check.sh NAME CMD [ARGS...] — runs a whole-tree check (lint, cross, ...)
# as one test: its output is shown, and "check NAME 1 0" or "check NAME 0 1"
# is appended to $RESULTS.
set -uo pipefail
name=$1; shift
results=${RESULTS:-build/test-results.tsv}
mkdir -p "$(dirname "$results")"
"$@"
rc=$?
if [ "$rc" -eq 0 ]; then
  printf 'check\t%s\t1\t0\n' "$name" >>"$results"
  printf '  %-6s %-10s %s\n' ok check "$name"
else
  printf 'check\t%s\t0\t1\n' "$name" >>"$results"
  printf '  %-6s %-10s %s (exit %d)\n' FAIL check "$name" "$rc"
fi
exit $rc
