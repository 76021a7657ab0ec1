#!/usr/bin/env bash
# run_pil_full.sh ADE_SIL IMAGE OUTDIR — the full-length PIL comparison (make
# test-pil-full; about 25 minutes on 2 cores, so not in make test): IVBB M4,
# IVBB M2 and every fault scenario (sil/scenarios/faults/) run in-process and
# under --ade pil; each must give the same verdict (exit status) and
# byte-identical flight.log, io.log and signals.csv. One line per scenario.
set -uo pipefail
bin=$1; img=$2; out=$3
results=${RESULTS:-build/test-results.tsv}
rm -rf "$out"; mkdir -p "$out"
fails=0
for sc in sil/scenarios/validation/ivbb_m4_straight.yaml sil/scenarios/validation/ivbb_m2_point_turn.yaml \
          sil/scenarios/faults/*.yaml; do
  n=$(basename "$sc" .yaml)
  "$bin" run "$sc" --out "$out/host_$n" --no-report --quiet --io-log >"$out/host_$n.txt" 2>&1
  hrc=$?
  t0=$(date +%s)
  "$bin" run "$sc" --ade pil --pil-image "$img" --out "$out/pil_$n" --no-report --quiet --io-log >"$out/pil_$n.txt" 2>&1
  prc=$?
  wall=$(( $(date +%s) - t0 ))
  diff=""
  for f in flight.log io.log signals.csv; do
    cmp -s "$out/host_$n/$f" "$out/pil_$n/$f" || diff="$diff $f"
  done
  if [ "$hrc" -eq "$prc" ] && [ -z "$diff" ]; then
    printf 'pil-full\t%s\t1\t0\n' "$n" >>"$results"
    printf '  %-6s %-10s %s (exit %d both, logs byte-identical, %d s wall)\n' ok pil-full "$n" "$prc" "$wall"
  else
    printf 'pil-full\t%s\t0\t1\n' "$n" >>"$results"
    printf '  %-6s %-10s %s (exit %d in-process, %d pil; differ:%s)\n' FAIL pil-full "$n" "$hrc" "$prc" "${diff:- none}"
    fails=$((fails + 1))
  fi
done
[ "$fails" -eq 0 ]
