#!/usr/bin/env bash
# run_scenarios.sh ADE_SIL OUTDIR SCENARIO... — runs every shipped scenario as a
# test (each must pass all its expectations); one line per scenario and one
# "scenarios NAME passed failed" record in $RESULTS. Plots are skipped.
set -uo pipefail
bin=$1; out=$2; shift 2
results=${RESULTS:-build/test-results.tsv}
rm -rf "$out"; mkdir -p "$out"
rc=0
for f in "$@"; do
  name=$(basename "$f" .yaml)
  # --io-log: the sums cover io.log too (ade-sil run writes it on request only).
  if "$bin" run "$f" --out "$out/$name" --no-report --quiet --io-log >"$out/$name.txt" 2>&1; then
    printf 'scenarios\t%s\t1\t0\n' "$name" >>"$results"
    printf '  %-6s %-10s %s\n' ok scenario "$name"
  else
    printf 'scenarios\t%s\t0\t1\n' "$name" >>"$results"
    printf '  %-6s %-10s %s\n' FAIL scenario "$name"
    sed 's/^/         /' "$out/$name.txt" | grep -v '^ *ok ' | tail -8
    rc=1
  fi
done
exit $rc
