#!/usr/bin/env bash
# run_pytest.sh PYTHON TESTDIR — runs the pytest suite of the Python tools and
# records its counts in $RESULTS as "tools pytest passed failed", the way
# scripts/run_tests.sh does for CMocka binaries. Full output is kept in
# build/test-logs/tools/pytest.log. Exit 1 if any test failed or none ran.
set -uo pipefail
py=$1; dir=$2
results=${RESULTS:-build/test-results.tsv}
logdir=$(dirname "$results")/test-logs/tools
mkdir -p "$logdir"
log=$logdir/pytest.log
if ! "$py" -c 'import pytest, matplotlib, cantools' 2>"$log"; then
  printf '%s\t%s\t0\t1\n' tools pytest >>"$results"
  printf '  %-6s %-10s %-32s python tools missing, run make deps (log: %s)\n' FAIL tools pytest "$log"
  exit 1
fi
# No .pytest_cache or __pycache__ in the source tree.
PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg "$py" -m pytest -q -p no:cacheprovider "$dir" >"$log" 2>&1
rc=$?
last=$(grep -E '^[=[:space:]]*[0-9]+ (passed|failed|error|errors|skipped)' "$log" | tail -1)
passed=$(grep -Eo '[0-9]+ passed' <<<"$last" | awk '{s+=$1} END {print s+0}')
failed=$(grep -Eo '[0-9]+ (failed|errors?)' <<<"$last" | awk '{s+=$1} END {print s+0}')
# Collection errors, "no tests ran" (exit 5) or a crash still count as a failure.
if [ "$rc" -ne 0 ] && [ "$failed" -eq 0 ]; then failed=1; fi
printf '%s\t%s\t%s\t%s\n' tools pytest "$passed" "$failed" >>"$results"
if [ "$rc" -eq 0 ]; then
  printf '  %-6s %-10s %-32s %3d passed\n' ok tools pytest "$passed"
else
  printf '  %-6s %-10s %-32s %3d passed, %d failed (log: %s)\n' FAIL tools pytest "$passed" "$failed" "$log"
  grep -E '^(FAILED|ERROR)|Error' "$log" | head -20 | sed 's/^/         /'
  rc=1
fi
exit $rc
