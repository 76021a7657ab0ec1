#!/usr/bin/env bash
# pil.sh BUILD_DIR
#
# The processor-in-the-loop image (issue 15): the core and cantools archives
# of `make cross` (BUILD_DIR/cross/libade_core.a, libcandb.a), unmodified,
# linked with the SIL port (firmware/port/sil, as the in-process harness runs
# it) and the MPS2 AN386 board port (firmware/port/mps2) into
# BUILD_DIR/pil/ade_pil.elf. Same compiler flags as the cross build
# (scripts/cross_flags.sh). ade_step is wrapped at link time (--wrap) so the
# image can time it without a change to the core.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2

B=${1:-build}
OUT=$B/pil
# shellcheck source=scripts/cross_flags.sh
. scripts/cross_flags.sh
command -v "$XCC" >/dev/null 2>&1 || { echo "pil: $XCC not found (run make deps)" >&2; exit 2; }
for lib in "$B/cross/libade_core.a" "$B/cross/libcandb.a"; do
  [ -f "$lib" ] || { echo "pil: $lib missing (make cross builds it)" >&2; exit 1; }
done

BOARD=firmware/port/mps2
FLAGS=("${FW_FLAGS[@]}" -I"$BOARD" -Ifirmware/port/sil)
# The image is replaced at the end (mv), never missing while runs use it.
rm -rf "$OUT/obj"
mkdir -p "$OUT/obj"
objs=()
for src in firmware/port/sil/ade_port_sil.c "$BOARD"/*.c; do
  obj=$OUT/obj/$(basename "${src%.c}").o
  if ! $XCC "${FLAGS[@]}" -c "$src" -o "$obj" 2>"$obj.log"; then
    echo "pil: $src does not compile for Cortex-M4F:" >&2
    sed 's/^/    /' "$obj.log" >&2
    exit 1
  fi
  objs+=("$obj")
done

IMG=$OUT/ade_pil.elf
if ! $XCC "${ARCH[@]}" -nostartfiles --specs=nano.specs -T "$BOARD/mps2.ld" \
     -Wl,--gc-sections -Wl,--no-undefined -Wl,--fatal-warnings -Wl,--wrap=ade_step \
     -Wl,-Map="$OUT/ade_pil.map" -o "$IMG.new" "${objs[@]}" \
     -Wl,--start-group "$B/cross/libade_core.a" "$B/cross/libcandb.a" -lm -lc -Wl,--end-group \
     >"$OUT/link.log" 2>&1; then
  echo "pil: linking the PIL image failed:" >&2
  sed 's/^/    /' "$OUT/link.log" >&2
  exit 1
fi
mv -f "$IMG.new" "$IMG"
arm-none-eabi-size "$IMG" | tail -1 | awk '{printf "pil: linked %s (text %d, data %d, bss %d bytes)\n", "'"$IMG"'", $1, $2, $3}'
