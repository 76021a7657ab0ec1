#!/usr/bin/env bash
# run_fuzz.sh LOG FUZZER [LIBFUZZER ARGS...] — runs one libFuzzer binary with
# its whole output in LOG, then prints one line: executions, exec/s, peak RSS,
# and the last status line's coverage (cov, ft) and corpus (inputs/size).
# On a crash, leak, timeout or sanitizer report (non-zero exit) it shows the
# report's head and exits with the fuzzer's status.
set -uo pipefail
log=$1; shift
bin=$1; shift
mkdir -p "$(dirname "$log")"
"$bin" -print_final_stats=1 "$@" >"$log" 2>&1
rc=$?
stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -1; }
last=$(grep -E '^#[0-9]+[[:space:]]' "$log" | tail -1)
field() { sed -n "s/.* $1: \([^ ]*\).*/\1/p" <<<"$last"; }
printf '    %-18s %10s execs  %7s exec/s  %5s MB  cov %s ft %s corp %s  (log %s)\n' "$(basename "$bin")" \
  "$(stat number_of_executed_units)" "$(stat average_exec_per_sec)" "$(stat peak_rss_mb)" \
  "$(field cov)" "$(field ft)" "$(field corp)" "$log"
if [ "$rc" -ne 0 ]; then
  grep -E -m1 -A25 'ERROR: |runtime error|fuzz invariant|==[0-9]+==' "$log" | head -40 | sed 's/^/      /'
fi
exit $rc
