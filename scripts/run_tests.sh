#!/usr/bin/env bash
# run_tests.sh SUITE BIN...  — runs CMocka test binaries one by one, keeps each
# one's full output in build/test-logs/, prints one line per binary and
# appends "suite binary passed failed" to $RESULTS. Exit 1 if any failed.
set -uo pipefail
suite=$1; shift
results=${RESULTS:-build/test-results.tsv}
logdir=$(dirname "$results")/test-logs/$suite
mkdir -p "$logdir"
rc=0
for bin in "$@"; do
  name=$(basename "$bin")
  log=$logdir/$name.log
  "$bin" >"$log" 2>&1
  brc=$?
  passed=$(grep -Eo '\[  PASSED  \] [0-9]+' "$log" | awk '{s+=$NF} END {print s+0}')
  failed=$(grep -Eo '\[  FAILED  \] [0-9]+ test' "$log" | awk '{s+=$3} END {print s+0}')
  if [ "$brc" -ne 0 ] && [ "$failed" -eq 0 ]; then failed=1; fi   # crash or sanitizer abort
  printf '%s\t%s\t%s\t%s\n' "$suite" "$name" "$passed" "$failed" >>"$results"
  if [ "$brc" -eq 0 ]; then
    printf '  %-6s %-10s %-32s %3d passed\n' "ok" "$suite" "$name" "$passed"
  else
    printf '  %-6s %-10s %-32s %3d passed, %d failed (log: %s)\n' "FAIL" "$suite" "$name" "$passed" "$failed" "$log"
    grep -E '^\[  (FAILED|ERROR) \]|error|Error|ERROR|runtime error' "$log" | head -20 | sed 's/^/         /'
    rc=1
  fi
done
exit $rc
