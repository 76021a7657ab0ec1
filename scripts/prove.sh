#!/usr/bin/env bash
# prove.sh TARGET OUTDIR — one Frama-C Eva analysis of `make prove` (mk/prove.mk)
# and its gate.
#
#   TARGET  core      tests/prove/prove_core.c + firmware/core + the generated
#                     CAN codecs the core calls (can_db/generated/flight.c)
#           loco      tests/prove/prove_loco.c + firmware/locomotion, with the
#                     libm models of tests/prove/libm_models.c
#           selftest  tests/prove/selftest/broken_rx.c alone: a broken copy of
#                     a receive function; the gate must FAIL on it
#
# Writes OUTDIR/TARGET.log (Eva's output), TARGET.csv (every property and its
# status, Report plug-in) and TARGET.cover (Metrics' Eva coverage), then runs
# scripts/prove_check.py on them: every alarm must be listed in
# tests/prove/justified-alarms.txt, the driver's loop must be reached and every
# function the library defines must have been analysed.
#
# The options are the proof's assumptions (firmware/DEVIATIONS.md "Absence of
# runtime errors"): the 32-bit machine model (x86_32: ILP32, little endian,
# IEEE-754 binary32 floats, the closest to the Cortex-M4 this Frama-C has),
# every NaN or infinity an alarm where it is produced or read
# (-warn-special-float non-finite). Eva 25 cannot take a NaN out of a value
# by a comparison, so a NaN input is an alarm where the firmware first reads
# it, which is its finiteness check; Eva goes on with the finite values. Each
# such alarm is in the justified-alarms file with the unit test that feeds
# that check a NaN and an infinity. The drivers assert, besides, that every
# float output is finite;
# signed overflow an alarm, unsigned wrap-around not (the firmware's tick
# counters wrap by design; docs/design.md §2), nor a signed downcast (gcc
# defines it as modulo 2^N; the generated unpackers use it), and Eva's own float model:
# each operation rounded on its own, no FMA contraction (gcc -std=c11 does
# not contract either).
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2
target=${1:?usage: prove.sh core|loco|selftest OUTDIR}
out=${2:?usage: prove.sh core|loco|selftest OUTDIR}
FRAMAC=${FRAMAC:-frama-c}
command -v "$FRAMAC" >/dev/null || { echo "prove: $FRAMAC not found (make deps: frama-c-base)" >&2; exit 2; }
mkdir -p "$out"

case $target in
  core)
    src=(tests/prove/prove_core.c firmware/core/*.c can_db/generated/flight.c)
    inc=(-Ifirmware/include -Ifirmware/core -Ican_db/generated)
    lib=(firmware/core/*.c) ;;
  loco)
    src=(tests/prove/prove_loco.c tests/prove/libm_models.c firmware/locomotion/*.c)
    inc=(-Ifirmware/locomotion)
    lib=(firmware/locomotion/*.c) ;;
  selftest)
    src=(tests/prove/selftest/broken_rx.c)
    inc=(-Ifirmware/include -Ifirmware/core -Ican_db/generated)
    lib=(tests/prove/selftest/broken_rx.c) ;;
  *) echo "prove: unknown target '$target'" >&2; exit 2 ;;
esac

PRECISION=${PROVE_PRECISION:-1}
EVA_OPTS=(-c11 -machdep x86_32 -warn-special-float non-finite -warn-signed-overflow
          -no-warn-unsigned-overflow -eva -eva-precision "$PRECISION"
          -eva-split-return auto -eva-no-show-progress)

start=$(date +%s)
"$FRAMAC" -cpp-extra-args="${inc[*]}" "${src[@]}" "${EVA_OPTS[@]}" \
  -then -report-csv "$out/$target.csv" \
  -then -metrics -metrics-eva-cover >"$out/$target.log" 2>&1
rc=$?
secs=$(( $(date +%s) - start ))
if [ "$rc" -ne 0 ]; then
  echo "prove $target: frama-c failed (exit $rc), see $out/$target.log" >&2
  tail -20 "$out/$target.log" >&2
  exit 2
fi
python3 scripts/prove_check.py --target "$target" --csv "$out/$target.csv" --log "$out/$target.log" \
  --justified tests/prove/justified-alarms.txt --seconds "$secs" "${lib[@]}"
