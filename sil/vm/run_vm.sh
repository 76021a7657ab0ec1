#!/usr/bin/env bash
# run_vm.sh VM_DIR RESULTS_DIR [TESTS] — boots the vcan microVM (built by
# build_image.sh) with qemu under TCG (no KVM: -enable-kvm hangs on these
# machines), runs TESTS inside (tests/vcan/vm_tests.sh; default all), and
# unpacks the results disk into RESULTS_DIR. The console goes to
# RESULTS_DIR/console.txt. Exit 0 when the VM ran and wrote its results, 1
# otherwise, 77 when qemu is missing.
set -euo pipefail
VM=${1:?vm dir}; OUT=${2:?results dir}; TESTS=${3:-all}
QEMU=$(command -v qemu-system-x86_64 || true)
[ -n "$QEMU" ] || { echo "vm: qemu-system-x86_64 is missing (install qemu-system-x86)" >&2; exit 77; }
rm -rf "$OUT"; mkdir -p "$OUT"
disk=$OUT/results.img
truncate -s 256M "$disk"
timeout_s=${VCAN_VM_TIMEOUT_S:-600}
# One vCPU: the lockstep hands the CPU from process to process, and under TCG a
# wake-up on another vCPU costs milliseconds (2.6 ms per tick with -smp 2 against
# 1.1 ms here). qemu64: no AVX/FMA for TCG to emulate (10-15 % faster than max);
# both runs of a comparison happen inside the VM, so the CPU model is the same.
set +e
timeout --foreground -k 5 "$timeout_s" "$QEMU" \
  -machine q35 -accel tcg,thread=multi -cpu ${VCAN_VM_CPU:-qemu64} -smp ${VCAN_VM_SMP:-1} -m 2048 \
  -nographic -no-reboot -nodefaults -serial file:"$OUT/console.txt" \
  -kernel "$VM/vmlinuz" -initrd "$VM/initrd.gz" \
  -append "console=ttyS0 quiet panic=-1 vcan_tests=$TESTS" \
  -drive file="$disk",format=raw,if=virtio,cache=unsafe
rc=$?
set -e
if [ $rc -eq 124 ]; then echo "vm: timed out after $timeout_s s (see $OUT/console.txt)" >&2; exit 1; fi
mkdir -p "$OUT/r"
if ! tar -xf "$disk" -C "$OUT/r" 2>/dev/null; then
  echo "vm: no results on the results disk (qemu exit $rc; see $OUT/console.txt)" >&2
  tail -20 "$OUT/console.txt" >&2 || true
  exit 1
fi
rm -f "$disk"
echo "vm: ran (qemu exit $rc), results in $OUT/r"
