#!/usr/bin/env bash
# coverage.sh COV_BUILD_DIR
#
# Coverage gate over a unit-test run built with --coverage (make coverage
# builds and runs the tests in build/cov, then calls this with build/cov).
# With Debian's gcovr: line and branch coverage of firmware/core and
# firmware/locomotion, reported separately; unreachable branches (those on
# lines gcov marks as non-code, e.g. a closing brace) are excluded. Each part
# (all of firmware/ that is flight code) is gated at >= 95 % lines and >= 90 %
# branches (FW_MIN_LINES / FW_MIN_BRANCHES override). HTML report with per-file
# pages: COV_BUILD_DIR/coverage.html. Exit status 1 when the gate fails or
# there is no coverage data.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2

COV=${1:-build/cov}
FW_MIN_LINES=${FW_MIN_LINES:-95}
FW_MIN_BRANCHES=${FW_MIN_BRANCHES:-90}

command -v gcovr >/dev/null 2>&1 || { echo "coverage: gcovr not found (run make deps)" >&2; exit 2; }
if [ -z "$(find "$COV" -name '*.gcda' 2>/dev/null | head -1)" ]; then
  echo "coverage: no .gcda files under $COV (build and run the tests with --coverage first: make coverage)" >&2
  exit 1
fi

# One gcov pass over the whole run; the per-part numbers and the HTML are
# made from the same data.
DATA=$COV/coverage.json
if ! gcovr --root . --exclude-unreachable-branches \
     --filter 'firmware/core/' --filter 'firmware/locomotion/' \
     --json "$DATA" "$COV" >"$COV/gcovr.log" 2>&1; then
  echo "coverage: gcovr failed:" >&2
  sed 's/^/    /' "$COV/gcovr.log" >&2
  exit 1
fi

# part_summary DIR -> "lines_covered lines_total branches_covered branches_total"
part_summary() {
  gcovr --root . --add-tracefile "$DATA" --filter "$1/" --json-summary "$COV/summary-${1##*/}.json" \
    >/dev/null 2>&1 || return 1
  python3 - "$COV/summary-${1##*/}.json" "$COV/files-${1##*/}.txt" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
def pct(c, t):
    return 100.0 * c / t if t else 100.0
# Per-file table, worst line coverage first, so a failing gate says where.
rows = sorted(s["files"], key=lambda f: (pct(f["line_covered"], f["line_total"]), f["filename"]))
with open(sys.argv[2], "w") as out:
    for f in rows:
        out.write("    %-34s lines %5.1f %% (%d/%d)  branches %5.1f %% (%d/%d)\n" % (
            f["filename"], pct(f["line_covered"], f["line_total"]), f["line_covered"], f["line_total"],
            pct(f["branch_covered"], f["branch_total"]), f["branch_covered"], f["branch_total"]))
print(s["line_covered"], s["line_total"], s["branch_covered"], s["branch_total"])
PY
}

pct() {  # pct COVERED TOTAL -> percentage with one decimal; 100.0 for 0/0
  awk -v c="$1" -v t="$2" 'BEGIN {printf "%.1f", (t > 0) ? 100.0 * c / t : 100.0}'
}

status=0
for part in firmware/core firmware/locomotion; do
  if [ -z "$(ls "$part"/*.c 2>/dev/null)" ]; then
    echo "coverage: $part has no sources (skipped)"
    continue
  fi
  if ! read -r lc lt bc bt < <(part_summary "$part"); then
    echo "coverage: gcovr summary of $part failed" >&2
    status=1
    continue
  fi
  lp=$(pct "$lc" "$lt")
  bp=$(pct "$bc" "$bt")
  verdict=""
  if [ "$lt" -eq 0 ]; then
    verdict=" FAIL (no line of $part was executed by any test)"
    status=1
  # Gate on the exact ratios, not the rounded percentages printed.
  elif awk -v lc="$lc" -v lt="$lt" -v bc="$bc" -v bt="$bt" \
       -v ml="$FW_MIN_LINES" -v mb="$FW_MIN_BRANCHES" \
       'BEGIN {exit !(100 * lc >= ml * lt && 100 * bc >= mb * bt)}'; then
    verdict=" ok (gate: lines >= $FW_MIN_LINES %, branches >= $FW_MIN_BRANCHES %)"
  else
    verdict=" FAIL (gate: lines >= $FW_MIN_LINES %, branches >= $FW_MIN_BRANCHES %)"
    status=1
  fi
  printf 'coverage: %-20s lines %5s %% (%d/%d), branches %5s %% (%d/%d)%s\n' \
    "$part" "$lp" "$lc" "$lt" "$bp" "$bc" "$bt" "$verdict"
done

for part in firmware/core firmware/locomotion; do
  if [ -s "$COV/files-${part##*/}.txt" ]; then
    echo "coverage: $part per file:"
    cat "$COV/files-${part##*/}.txt"
  fi
done

if gcovr --root . --add-tracefile "$DATA" --html-details "$COV/coverage.html" \
     --html-title "ade-sil firmware coverage" >/dev/null 2>&1; then
  echo "coverage: HTML report $COV/coverage.html"
else
  echo "coverage: writing the HTML report failed" >&2
  status=1
fi
exit $status
