#!/usr/bin/env bash
# lint.sh BUILD_DIR [--self-test-only]
#
# Static-check gate of the firmware (firmware/core, firmware/locomotion):
#   1. self-test   every gate must report the findings tests/lint/bad.expect
#                  lists on tests/lint/bad.c, and nothing on tests/lint/good.c,
#                  so a tool that is missing or silently finds nothing fails;
#   2. deviations  every inline suppression and every project-wide suppression
#                  names a D-id that firmware/DEVIATIONS.md defines, for the
#                  same rule;
#   3. cppcheck    cppcheck's own checks plus the MISRA C:2012 addon
#                  (firmware/misra/misra.json, rule texts of our own);
#   4. clang-tidy  .clang-tidy at the repo root, with the firmware's -W flags;
#   5. symbols     scripts/check_symbols.sh: no undefined symbol outside the
#                  libm/memcpy/memset allow-list.
# One summary line per gate; exit status 1 on any finding or gate failure.
# Full tool output lands in BUILD_DIR/lint/.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2

B=${1:-build}
SELF_ONLY=0
[ "${2:-}" = "--self-test-only" ] && SELF_ONLY=1
OUT=$B/lint
mkdir -p "$OUT"

FW_INC=(-Ifirmware/include -Ifirmware/core -Ifirmware/locomotion -Ican_db/generated)
WARN_FW=(-Wall -Wextra -pedantic -Wconversion -Wsign-conversion -Wdouble-promotion
         -Wswitch-enum -Wfloat-equal -Wshadow -Wundef)
MISRA_JSON=firmware/misra/misra.json
RULE_TEXTS=firmware/misra/rule-texts.txt
SUPPRESS=firmware/misra/suppressions.txt
DEVIATIONS=firmware/DEVIATIONS.md
# A finding line of either tool: "file:line:col: severity: message [id]".
FINDING_RE='^[^ ]+:-?[0-9]+:[0-9]+: [a-z]+: .*\[[A-Za-z0-9_.,-]+\]$'

status=0
fail() { status=1; }

need_tool() {
  if ! command -v "$1" >/dev/null 2>&1; then
    echo "lint: $1 not found (run make deps)" >&2
    exit 2
  fi
}
need_tool cppcheck
need_tool clang-tidy
need_tool gcc
need_tool nm

# ------------------------------------------------------------------ cppcheck
# The suppression list given to cppcheck: the project-wide deviations, plus
# every MISRA rule for the cantools output (D-GEN). cppcheck 2.10 has no
# wildcard ids, so the generated lines are made from the rule-texts file.
make_suppressions() {
  local dst=$OUT/cppcheck-suppressions.txt
  {
    cat "$SUPPRESS"
    sed -n 's/^Rule \([0-9]*\.[0-9]*\) .*/misra-c2012-\1:can_db\/generated\/*/p' "$RULE_TEXTS"
    # System headers are not given to cppcheck on purpose (its std.cfg
    # models them); that they are "missing" is not a finding.
    echo "missingIncludeSystem"
  } >"$dst"
  echo "$dst"
}

# run_cppcheck LOG FILE... -> findings in LOG, returns cppcheck's status
run_cppcheck() {
  local log=$1; shift
  local supp
  supp=$(make_suppressions)
  # arm32 platform: the essential-type rules must see the Cortex-M4 sizes
  # (32-bit long and size_t), not the host's.
  cppcheck --quiet --std=c11 --language=c --platform=arm32-wchar_t4 \
    --enable=warning,style,performance,portability,information \
    --addon="$MISRA_JSON" --inline-suppr --suppressions-list="$supp" \
    --error-exitcode=1 --max-configs=1 \
    --template='{file}:{line}:{column}: {severity}: {message} [{id}]' \
    "${FW_INC[@]}" "$@" >"$log.raw" 2>&1
  local rc=$?
  # Findings are one line each with the template above; cppcheck also
  # prints the source line and a caret after each, which we drop.
  # The D-GEN lines are file patterns, which cppcheck reports as unmatched
  # whenever a generated header has no MISRA finding of that rule; that is
  # not a stale deviation. SELFTEST=1 ignores all unmatched suppressions
  # (the project-wide list is not written for the fixtures).
  grep -E "$FINDING_RE" "$log.raw" \
    | grep -vE '^can_db/generated/\*:-?[0-9]+:[0-9]+: information: .*\[unmatchedSuppression\]$' \
    | { if [ "${SELFTEST:-0}" = 1 ]; then grep -v '\[unmatchedSuppression\]$'; else cat; fi; } \
    | sort -u >"$log"
  local n
  n=$(grep -c . "$log")
  # cppcheck exits 1 for the filtered lines too: only our count decides.
  if [ "$rc" -eq 1 ] && [ "$n" -eq 0 ]; then rc=0; fi
  return $rc
}

# ---------------------------------------------------------------- clang-tidy
run_clang_tidy() {
  local log=$1; shift
  clang-tidy --quiet "$@" -- -std=c11 "${WARN_FW[@]}" "${FW_INC[@]}" >"$log.raw" 2>&1
  local rc=$?
  sed -e "s|^$PWD/||" "$log.raw" | grep -E "$FINDING_RE" \
    | sed -e 's/,-warnings-as-errors\]$/]/' | sort -u >"$log"
  return $rc
}

# count_ids LOG -> "id: n, id: n"
count_ids() {
  sed -E 's/.*\[([^]]+)\]$/\1/' "$1" | sort | uniq -c | sort -rn \
    | awk '{printf "%s%s x%d", (NR > 1 ? ", " : ""), $2, $1}'
}

# ----------------------------------------------------------------- self-test
self_test() {
  local st=$OUT/selftest ok=1
  mkdir -p "$st"
  SELFTEST=1 run_cppcheck "$st/cppcheck-bad.txt" tests/lint/bad.c
  run_clang_tidy "$st/clang-tidy-bad.txt" tests/lint/bad.c
  scripts/check_symbols.sh "$st" --group selftest tests/lint/bad.c >"$st/symbols-bad.txt" 2>&1
  local tool id file found=0 missing=()
  while read -r tool id; do
    case $tool in
      ''|'#'*) continue ;;
      cppcheck) file=$st/cppcheck-bad.txt ;;
      clang-tidy) file=$st/clang-tidy-bad.txt ;;
      symbols) file=$st/symbols-bad.txt ;;
      *) echo "lint: self-test: unknown tool '$tool' in tests/lint/bad.expect" >&2; ok=0; continue ;;
    esac
    if [ "$tool" = symbols ]; then
      grep -q "undefined symbol '$id'" "$file" && found=$((found + 1)) || missing+=("$tool:$id")
    else
      grep -qF "[$id]" "$file" && found=$((found + 1)) || missing+=("$tool:$id")
    fi
  done <tests/lint/bad.expect
  # The addon without its rule texts prints a generic message for every
  # rule: that is a broken configuration, not a working gate.
  if grep -q 'misra violation' "$st/cppcheck-bad.txt"; then
    echo "lint: self-test: misra addon did not load $RULE_TEXTS" >&2
    ok=0
  fi
  # The clean fixture must stay clean: a gate that flags everything is as
  # useless as one that flags nothing.
  SELFTEST=1 run_cppcheck "$st/cppcheck-good.txt" tests/lint/good.c
  local rc_c=$?
  run_clang_tidy "$st/clang-tidy-good.txt" tests/lint/good.c
  local rc_t=$?
  scripts/check_symbols.sh "$st" --group selftest-good tests/lint/good.c >"$st/symbols-good.txt" 2>&1
  local rc_s=$?
  local clean_findings
  clean_findings=$(cat "$st/cppcheck-good.txt" "$st/clang-tidy-good.txt" | grep -c . || true)
  if [ "$rc_c" -ne 0 ] || [ "$rc_t" -ne 0 ] || [ "$rc_s" -ne 0 ] || [ "$clean_findings" -ne 0 ]; then
    echo "lint: self-test: clean fixture tests/lint/good.c was flagged:" >&2
    cat "$st/cppcheck-good.txt" "$st/clang-tidy-good.txt" >&2
    grep -v '^check_symbols: selftest-good .* 0 outside' "$st/symbols-good.txt" >&2
    ok=0
  fi
  local total
  total=$(grep -cvE '^(#|$)' tests/lint/bad.expect)
  if [ "${#missing[@]}" -gt 0 ]; then
    echo "lint: self-test: expected findings not reported: ${missing[*]}" >&2
    ok=0
  fi
  printf 'lint self-test:   %d/%d expected findings on tests/lint/bad.c, clean fixture %s -> %s\n' \
    "$found" "$total" "$([ "$clean_findings" -eq 0 ] && echo clean || echo FLAGGED)" \
    "$([ "$ok" -eq 1 ] && echo ok || echo FAIL)"
  [ "$ok" -eq 1 ]
}

# ---------------------------------------------------------------- deviations
# D-ids and their rules from the table in DEVIATIONS.md:
#   | D-003 | misra-c2012-15.5 | project | reason |
deviation_table() {
  grep -E '^\| *D-[A-Z0-9]+ *\|' "$DEVIATIONS" \
    | awk -F'|' '{gsub(/ /, "", $2); gsub(/ /, "", $3); gsub(/ /, "", $4); print $2, $3, $4}'
}

check_deviations() {
  local bad=0 ntag=0 line file did rule scope rules
  local table=$OUT/deviations.table
  deviation_table >"$table"
  # Project-wide suppressions: every id line carries "# D-xxx" or "// D-xxx".
  while IFS= read -r line; do
    case $line in ''|'#'*|'//'*) continue ;; esac
    rule=${line%%[ :]*}
    did=$(grep -oE 'D-[A-Z0-9]+' <<<"$line" | head -1)
    if [ -z "$did" ]; then
      echo "lint: $SUPPRESS: '$rule' has no D-id" ; bad=$((bad + 1)); continue
    fi
    if ! awk -v d="$did" -v r="$rule" '$1 == d && index("," $2 ",", "," r ",") {f = 1} END {exit !f}' "$table"; then
      echo "lint: $SUPPRESS: $did does not deviate '$rule' in $DEVIATIONS"; bad=$((bad + 1))
    fi
  done <"$SUPPRESS"
  # Inline tags in the firmware: cppcheck-suppress and NOLINT with a D-id
  # of the same rule on the same line.
  while IFS= read -r line; do
    file=${line%%:*}
    ntag=$((ntag + 1))
    did=$(grep -oE 'D-[A-Z0-9]+' <<<"$line" | head -1)
    rules=$(grep -oE 'cppcheck-suppress(-[a-z]+)? +[A-Za-z0-9_.-]+|NOLINT(NEXTLINE)?\([^)]*\)' <<<"$line" \
      | sed -E 's/cppcheck-suppress(-[a-z]+)? +//; s/NOLINT(NEXTLINE)?\(//; s/\)$//' | tr ',' ' ')
    if [ -z "$did" ]; then
      echo "lint: $file: suppression without a D-id: ${line#*:}"; bad=$((bad + 1)); continue
    fi
    if [ -z "$rules" ]; then
      echo "lint: $file: a bare NOLINT suppresses every check; name the check: ${line#*:}"; bad=$((bad + 1)); continue
    fi
    for rule in $rules; do
      if ! awk -v d="$did" -v r="$rule" '$1 == d && index("," $2 ",", "," r ",") {f = 1} END {exit !f}' "$table"; then
        echo "lint: $file: $did does not deviate '$rule' in $DEVIATIONS"; bad=$((bad + 1))
      fi
    done
  done < <(grep -rnE 'cppcheck-suppress|NOLINT' firmware/core firmware/locomotion firmware/include 2>/dev/null \
             | sed -E 's/^([^:]+):([0-9]+):/\1:\2:/')
  local ndev
  ndev=$(grep -c . "$table" || true)
  printf 'lint deviations:  %d deviations in %s, %d inline tags, %d problems\n' \
    "$ndev" "$DEVIATIONS" "$ntag" "$bad"
  [ "$bad" -eq 0 ]
}

# -------------------------------------------------------------------- main
self_test || fail
if [ "$SELF_ONLY" -eq 1 ]; then
  exit $status
fi

check_deviations || fail

mapfile -t SRCS < <(ls firmware/core/*.c firmware/locomotion/*.c 2>/dev/null)
if [ "${#SRCS[@]}" -eq 0 ]; then
  echo "lint: no firmware sources in firmware/core or firmware/locomotion" >&2
  exit 1
fi

run_cppcheck "$OUT/cppcheck.txt" "${SRCS[@]}"
rc=$?
n=$(grep -c . "$OUT/cppcheck.txt" || true)
if [ "$n" -gt 0 ]; then sed 's/^/  /' "$OUT/cppcheck.txt"; fi
if [ "$rc" -ne 0 ] && [ "$n" -eq 0 ]; then
  echo "lint: cppcheck failed without a finding (tool error):" >&2
  tail -20 "$OUT/cppcheck.txt.raw" >&2
  n=1
fi
printf 'lint cppcheck:    %d files, %d findings%s\n' "${#SRCS[@]}" "$n" \
  "$([ "$n" -gt 0 ] && echo " ($(count_ids "$OUT/cppcheck.txt"))")"
[ "$n" -eq 0 ] || fail

run_clang_tidy "$OUT/clang-tidy.txt" "${SRCS[@]}"
rc=$?
n=$(grep -c . "$OUT/clang-tidy.txt" || true)
if [ "$n" -gt 0 ]; then sed 's/^/  /' "$OUT/clang-tidy.txt"; fi
if [ "$rc" -ne 0 ] && [ "$n" -eq 0 ]; then
  echo "lint: clang-tidy failed without a finding (tool error):" >&2
  tail -20 "$OUT/clang-tidy.txt.raw" >&2
  n=1
fi
printf 'lint clang-tidy:  %d files, %d findings%s\n' "${#SRCS[@]}" "$n" \
  "$([ "$n" -gt 0 ] && echo " ($(count_ids "$OUT/clang-tidy.txt"))")"
[ "$n" -eq 0 ] || fail

scripts/check_symbols.sh "$B" >"$OUT/symbols.txt" 2>&1
rc=$?
sed 's/^/  /' "$OUT/symbols.txt"
n=$(grep -c "references undefined symbol" "$OUT/symbols.txt" || true)
printf 'lint symbols:     %d undefined references outside the allow-list%s\n' "$n" \
  "$([ "$rc" -ne 0 ] && [ "$n" -eq 0 ] && echo " (but the check failed: see above)")"
[ "$rc" -eq 0 ] || fail

exit $status
