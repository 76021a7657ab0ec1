#!/usr/bin/env bash
# run_pil_tests.sh ADE_SIL IMAGE OUTDIR — the processor-in-the-loop checks
# (issue 15), one "ok"/"FAIL" line each and a "pil NAME passed failed" record
# in $RESULTS:
#   calibration  the image alone: HELLO, the cost counter against loops of
#                known length (tests/pil/pil_calib.py), STATS;
#   identical    M4 and M2 for PIL_TEST_S simulated seconds (default 10) under
#                --ade pil: flight.log, io.log, signals.csv byte-identical to
#                the in-process run of the same length;
#   campaign     a 2-episode campaign (campaign_pil.yaml) under --ade pil:
#                campaign.csv byte-identical to the in-process one;
#   errors       QEMU missing, image missing, no HELLO answer, a board that
#                stops answering mid-run (SIGSTOP), a board killed mid-run
#                (SIGKILL), a corrupted link frame: each ends the run with exit
#                2, one line naming the side and the cause, and the logs
#                complete up to that tick (every line ends in a newline).
# The full-length runs (M4, M2, the fault scenarios) are make test-pil-full.
set -uo pipefail
bin=$1; img=$2; out=$3
here=$(cd "$(dirname "$0")" && pwd)
results=${RESULTS:-build/test-results.tsv}
secs=${PIL_TEST_S:-10}
rm -rf "$out"; mkdir -p "$out"
fails=0

record() {  # record NAME RC
  if [ "$2" -eq 0 ]; then
    printf 'pil\t%s\t1\t0\n' "$1" >>"$results"; printf '  %-6s %-10s %s\n' ok pil "$1"
  else
    printf 'pil\t%s\t0\t1\n' "$1" >>"$results"; printf '  %-6s %-10s %s\n' FAIL pil "$1"; fails=$((fails + 1))
  fi
}

# Logs complete: each file there and ending in a newline.
logs_complete() {
  local d=$1 f
  for f in flight.log io.log signals.csv; do
    [ -s "$d/$f" ] && [ "$(tail -c1 "$d/$f" | od -An -c | tr -d ' ')" = '\n' ] || return 1
  done
}

# expect_error NAME PATTERN ARGS... — exit 2, exactly one stderr line matching PATTERN.
expect_error() {
  local name=$1 pat=$2; shift 2
  "$bin" run sil/scenarios/validation/ivbb_m4_straight.yaml --out "$out/$name" --no-report --quiet --io-log "$@" \
    >"$out/$name.out" 2>"$out/$name.err"
  local rc=$?
  local lines; lines=$(grep -c . "$out/$name.err")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -qE "$pat" "$out/$name.err"; then
    return 0
  fi
  echo "    $name: exit $rc, stderr:" && sed 's/^/      /' "$out/$name.err"
  return 1
}

python3 "$here/pil_calib.py" "$img" | sed 's/^/    /'
record calibration "${PIPESTATUS[0]}"

for m in ivbb_m4_straight ivbb_m2_point_turn; do
  sc=sil/scenarios/validation/$m.yaml
  "$bin" run "$sc" --duration-s "$secs" --out "$out/host_$m" --no-report --quiet --io-log >/dev/null 2>&1
  "$bin" run "$sc" --duration-s "$secs" --ade pil --pil-image "$img" --out "$out/pil_$m" --no-report --quiet --io-log \
    >"$out/pil_$m.txt" 2>&1
  rc=0
  for f in flight.log io.log signals.csv; do
    cmp -s "$out/host_$m/$f" "$out/pil_$m/$f" || { echo "    $m: $f differs"; rc=1; }
  done
  [ "$rc" -eq 0 ] && echo "    $m ($secs s): flight.log io.log signals.csv byte-identical; $(head -1 "$out/pil_$m/pil.txt")"
  record "identical-$m" "$rc"
done

# A campaign (2 episodes, tests/pil/campaign_pil.yaml) in-process and under --ade pil: the same campaign.csv.
camp=$here/campaign_pil.yaml
"$bin" campaign "$camp" --jobs 2 --out "$out/camp_host" >"$out/camp_host.txt" 2>&1
"$bin" campaign "$camp" --jobs 2 --ade pil --pil-image "$img" --out "$out/camp_pil" >"$out/camp_pil.txt" 2>&1
rc=$?
if [ "$rc" -eq 0 ] && cmp -s "$out/camp_host/campaign.csv" "$out/camp_pil/campaign.csv"; then
  echo "    campaign (2 episodes): campaign.csv byte-identical under --ade pil"
else
  echo "    campaign: exit $rc, campaign.csv differs or missing"; tail -3 "$out/camp_pil.txt" | sed 's/^/      /'; rc=1
fi
record campaign-identical "$rc"

expect_error no-qemu 'ADE-L \(PIL\): /nonexistent/qemu-system-arm not found' --ade pil --qemu /nonexistent/qemu-system-arm
record error-qemu-missing $?
expect_error no-image 'ADE-L \(PIL\): PIL image .*missing' --ade pil --pil-image "$out/none.elf"
record error-image-missing $?
expect_error no-hello 'ADE-L \(PIL\): the board did not answer HELLO' --ade pil --qemu "$here/qemu_silent.sh" \
  --pil-timeout-ms 200
record error-no-answer-at-start $?

# A board that stops (SIGSTOP) or dies (SIGKILL) mid-run: the PID of ADE-L's QEMU from the pidfile.
mid_run() {  # mid_run NAME SIGNAL PATTERN
  local name=$1 sig=$2 pat=$3 pidfile=$out/$1.pids
  rm -f "$pidfile"
  PIL_PIDFILE=$pidfile expect_error "$name" "$pat" --ade pil --pil-image "$img" --qemu "$here/qemu_pidfile.sh" \
    --pil-timeout-ms 500 &
  local runner=$! k=0
  while [ "$(grep -c . "$pidfile" 2>/dev/null)" != 2 ] && [ $k -lt 100 ]; do sleep 0.1; k=$((k + 1)); done
  sleep 1
  kill "-$sig" "$(head -1 "$pidfile")" 2>/dev/null
  wait "$runner"
  local rc=$?
  [ "$rc" -eq 0 ] && logs_complete "$out/$name" || rc=1
  return $rc
}
mid_run stopped STOP 'ADE-L \(PIL\) at tick [0-9]+: no answer within 500 ms'
record error-no-answer-mid-run $?
mid_run killed KILL 'ADE-L \(PIL\) at tick [0-9]+: QEMU was killed \(signal 9\)'
record error-qemu-killed $?
ADE_SIL_PIL_CORRUPT_RX=300 expect_error corrupted 'ADE-L \(PIL\) at tick 298: link frame with a bad CRC' \
  --ade pil --pil-image "$img" && logs_complete "$out/corrupted"
record error-corrupted-frame $?
for n in no-hello stopped killed corrupted; do sed 's/^/    /' "$out/$n.err"; done
[ "$fails" -eq 0 ]
