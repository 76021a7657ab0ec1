#!/usr/bin/env bash
# check_symbols.sh BUILD_DIR [--group NAME SRC...]
#
# Link-dependency gate of the firmware (DESIGN.md §2): compiles the firmware
# with the host gcc and the firmware flags into BUILD_DIR/lint/symbols/ and
# checks that every undefined symbol an object references is either defined
# by the objects of its own group or listed in firmware/misra/symbol-allowlist.txt
# (libm single-precision functions, memcpy, memset). Each offender is printed
# with its object; the exit status is 1 if there is any, 2 if a file does not
# compile or there is nothing to check.
#
# Groups checked by default:
#   core        firmware/core/*.c and the cantools code it links
#               (can_db/generated/*.c): the ADE image.
#   locomotion  firmware/locomotion/*.c, which may also use the generated
#               CAN code but not the ADE core (it runs on the OBC).
# --group NAME SRC... checks one ad-hoc group instead (used by the lint
# self-test on tests/lint/bad.c).
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2

B=${1:-build}
shift || true
OUT=$B/lint/symbols
ALLOW=firmware/misra/symbol-allowlist.txt
CC=${CC:-gcc}

WARN_FW="-Wall -Wextra -Werror -pedantic -Wconversion -Wsign-conversion \
-Wdouble-promotion -Wswitch-enum -Wfloat-equal -Wshadow -Wundef"
FW_INC="-Ifirmware/include -Ifirmware/core -Ifirmware/locomotion -Ican_db/generated"
# The stack protector is a host-toolchain default on some distributions; it
# would add __stack_chk_fail, which the Cortex-M build never references.
FW_FLAGS="-std=c11 -O2 -fno-stack-protector $WARN_FW $FW_INC"
# cantools output: compiled with -Werror but not with the firmware's extra
# warnings (DEVIATIONS.md D-GEN), exactly as the Makefile does.
GEN_FLAGS="-std=c11 -O2 -fno-stack-protector -Wall -Wextra -Werror -Ican_db/generated"

mkdir -p "$OUT"

# compile SRC -> prints the object path; returns non-zero on a compile error.
compile() {
  local src=$1 obj flags
  obj=$OUT/obj/${src%.c}.o
  mkdir -p "$(dirname "$obj")"
  case $src in
    can_db/generated/*) flags=$GEN_FLAGS ;;
    *) flags=$FW_FLAGS ;;
  esac
  # shellcheck disable=SC2086
  if ! $CC $flags -c "$src" -o "$obj" 2>"$obj.log"; then
    echo "check_symbols: $src does not compile:" >&2
    sed 's/^/    /' "$obj.log" >&2
    return 1
  fi
  echo "$obj"
}

allowed_list() {
  sed -e 's/#.*//' -e 's/[[:space:]]//g' "$ALLOW" | grep -v '^$' | sort -u
}

# check_group NAME "CHECKED_SRCS" "PROVIDER_SRCS"
#   CHECKED_SRCS have their undefined references checked; PROVIDER_SRCS only
#   contribute definitions (code the group legitimately links).
check_group() {
  local name=$1 checked=$2 providers=$3
  local objs=() pobjs=() src obj bad=0 nobj=0
  for src in $checked; do
    obj=$(compile "$src") || return 2
    objs+=("$obj")
  done
  for src in $providers; do
    obj=$(compile "$src") || return 2
    pobjs+=("$obj")
  done
  nobj=${#objs[@]}
  if [ "$nobj" -eq 0 ]; then
    echo "check_symbols: $name: no source files" >&2
    return 2
  fi
  local defs=$OUT/$name.defined allow=$OUT/$name.allowed refs=$OUT/$name.refs
  nm -g --defined-only --format=posix "${objs[@]}" ${pobjs[@]+"${pobjs[@]}"} 2>/dev/null \
    | awk 'NF >= 2 && $2 != "U" && $1 !~ /:$/ {print $1}' | sort -u >"$defs"
  sort -u "$defs" <(allowed_list) >"$allow"
  : >"$refs"
  for obj in "${objs[@]}"; do
    nm -u --format=posix "$obj" | awk '{print $1}' | sort -u | while read -r sym; do
      printf '%s\t%s\n' "$sym" "$obj"
    done >>"$refs"
  done
  while IFS=$'\t' read -r sym obj; do
    if ! grep -qxF -- "$sym" "$allow"; then
      echo "check_symbols: $obj references undefined symbol '$sym' (not in $ALLOW)"
      bad=$((bad + 1))
    fi
  done <"$refs"
  local nref
  nref=$(cut -f1 "$refs" | sort -u | grep -vxF -f "$defs" | grep -c . || true)
  printf 'check_symbols: %-10s %2d objects, %2d external references (%s), %d outside the allow-list\n' \
    "$name" "$nobj" "$nref" \
    "$(cut -f1 "$refs" | sort -u | grep -vxF -f "$defs" | paste -sd, - | sed 's/^$/none/')" "$bad"
  [ "$bad" -eq 0 ]
}

if [ "${1:-}" = "--group" ]; then
  name=${2:?group name}
  shift 2
  check_group "$name" "$*" ""
  exit $?
fi

rc=0
core_src=$(ls firmware/core/*.c 2>/dev/null)
gen_src=$(ls can_db/generated/*.c 2>/dev/null)
loco_src=$(ls firmware/locomotion/*.c 2>/dev/null)
if [ -z "$core_src" ] && [ -z "$loco_src" ]; then
  echo "check_symbols: no firmware sources found" >&2
  exit 2
fi
if [ -n "$core_src" ]; then
  check_group core "$core_src $gen_src" "" || { r=$?; [ "$r" -gt "$rc" ] && rc=$r; }
else
  echo "check_symbols: core       no firmware/core/*.c yet (skipped)"
fi
if [ -n "$loco_src" ]; then
  check_group locomotion "$loco_src" "$gen_src" || { r=$?; [ "$r" -gt "$rc" ] && rc=$r; }
else
  echo "check_symbols: locomotion no firmware/locomotion/*.c yet (skipped)"
fi
exit "$rc"
