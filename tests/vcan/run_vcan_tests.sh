#!/usr/bin/env bash
# run_vcan_tests.sh BUILD_DIR OUT_DIR [TESTS] — the SocketCAN checks of make
# test-vcan (TESTS=ci, a few minutes) and make test-vcan-full (TESTS=full: also
# the M4 and M2 validation runs, byte-identical in-process and over vcan).
#
#   1. host: the CLIs fail cleanly where there is no CAN (exit 2, one line);
#   2. host with vcan0 and vcan1 up: tests/vcan/vm_tests.sh runs right here;
#   3. the microVM (sil/vm/): image built, booted under qemu TCG, the same
#      vm_tests.sh inside, results copied out; tests/vcan/check_results.py
#      checks them. One record per check goes to $RESULTS.
# When the VM cannot be built or booted on this machine (no package mirror, no
# qemu), that part is SKIPPED: a line says why and a "skip" record with zero
# passed and zero failed is written, so the summary shows it, never as a pass.
set -uo pipefail
B=${1:?build dir}; OUT=${2:?out dir}; TESTS=${3:-ci}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT"
results=${RESULTS:-build/test-results.tsv}
mkdir -p "$(dirname "$results")" "$OUT"
PY=${PY:-$ROOT/.venv/bin/python}
export ADE_SIL_ROOT=$ROOT PY RESULTS=$results
rc=0
rec() { # NAME OK DETAIL
  if [ "$2" = 1 ]; then printf 'vcan\t%s\t1\t0\n' "$1" >>"$results"; printf '  %-6s %-10s %s\n' ok vcan "$1: $3"
  else printf 'vcan\t%s\t0\t1\n' "$1" >>"$results"; printf '  %-6s %-10s %s\n' FAIL vcan "$1: $3"; rc=1; fi
}
skip() { printf 'skip\t%s\t0\t0\n' "$1" >>"$results"; printf '  %-6s %-10s %s\n' SKIP vcan "$1: $2"; }

# ---- 1. host CLI errors (this host may or may not have CAN: either message is clear)
for cmd in "$B/bin/ade-fw --side L --flight adesil_none0 --io adesil_none1 --lockstep" \
           "$B/bin/obc-emu --can adesil_none0 tests/vcan/smoke_script.yaml" \
           "$B/bin/ade-sil run tests/vcan/rt_short.yaml --bus vcan --flight adesil_none0 --out $OUT/host-err --no-report"; do
  msg=$($cmd 2>&1 >/dev/null); st=$?
  name=host-error-$(basename "${cmd%% *}")
  if [ $st -eq 2 ] && echo "$msg" | grep -Eq "no SocketCAN|no such CAN interface"; then rec "$name" 1 "$msg"
  else rec "$name" 0 "exit $st: $msg"; fi
done
# the plant-only real-time mode and obc-emu playing a scenario: the same clear error
M4=sil/scenarios/validation/ivbb_m4_straight.yaml
for pair in "host-error-ade-sil-external-obc|$B/bin/ade-sil run $M4 --bus vcan --realtime --external-ade --external-obc --duration-s 1 --flight adesil_none0 --out $OUT/host-err --no-report" \
            "host-error-obc-emu-scenario|$B/bin/obc-emu --can adesil_none0 $M4 --scenario --duration-s 1"; do
  name=${pair%%|*}; cmd=${pair#*|}
  msg=$($cmd 2>&1 >/dev/null); st=$?
  if [ $st -eq 2 ] && echo "$msg" | grep -Eq "no SocketCAN|no such CAN interface" && [ "$(echo "$msg" | wc -l)" -eq 1 ]; then
    rec "$name" 1 "$msg"
  else rec "$name" 0 "exit $st: $msg"; fi
done
msg=$($B/bin/ade-sil run $M4 --bus vcan --external-obc 2>&1 >/dev/null); st=$?
if [ $st -eq 2 ] && echo "$msg" | grep "needs --realtime and --external-ade" >/dev/null; then rec host-error-external-obc-alone 1 "$msg"
else rec host-error-external-obc-alone 0 "exit $st: $msg"; fi

# ---- 2. a host that has vcan itself
if ip -d link show vcan0 2>/dev/null | grep -w vcan >/dev/null && ip -d link show vcan1 2>/dev/null | grep -w vcan >/dev/null; then
  echo "vcan: this host has vcan0 and vcan1: running the checks here"
  rm -rf "$OUT/host"; mkdir -p "$OUT/host/tmp"
  PATH=$ROOT/$B/bin:$PATH VCAN_TMP=$OUT/host/tmp sh tests/vcan/vm_tests.sh "$TESTS" "$OUT/host" >"$OUT/host/console.txt" 2>&1
  "$PY" tests/vcan/check_results.py "$OUT/host" || rc=1
else
  echo "vcan: no vcan0/vcan1 on this host (its kernel: $(uname -r)); the checks run in the microVM"
fi

# ---- 3. the microVM
t0=$(date +%s)
sil/vm/build_image.sh "$B" "$B/vm" 2>&1 | tee "$OUT/build_image.txt"; brc=${PIPESTATUS[0]}
if [ "$brc" -eq 77 ]; then
  skip vcan-vm "$(grep 'cannot build' "$OUT/build_image.txt" | tail -1)"
  exit $rc
elif [ "$brc" -ne 0 ]; then
  rec vcan-vm-image 0 "sil/vm/build_image.sh failed (exit $brc, see $OUT/build_image.txt)"
  exit 1
fi
sil/vm/run_vm.sh "$B/vm" "$OUT/vm" "$TESTS"; vrc=$?
if [ "$vrc" -eq 77 ]; then
  skip vcan-vm "qemu-system-x86_64 is missing"
  exit $rc
elif [ "$vrc" -ne 0 ]; then
  rec vcan-vm-boot 0 "the VM did not complete (see $OUT/vm/console.txt)"
  exit 1
fi
grep "vm: \[" "$OUT/vm/console.txt" | sed 's/^/    /'
rec vcan-vm-boot 1 "booted, vcan0/vcan1 up, tests ran ($(( $(date +%s) - t0 )) s with the image build)"
"$PY" tests/vcan/check_results.py "$OUT/vm/r" || rc=1
exit $rc
