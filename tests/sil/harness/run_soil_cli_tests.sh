#!/usr/bin/env bash
# run_soil_cli_tests.sh ADE_SIL OUTDIR — end-to-end tests of `ade-sil soil
# wheel` (sil/apps/soil_main.c): a named soil and the same soil as numbers give
# the same JSON; the load is met; DP/W rises with slip; a load the wheel cannot
# carry exits 1; bad usage and a bad soil file exit 2 with one line (the file's
# error with file:line:column). Each check is one test in $RESULTS.
set -uo pipefail
bin=$1
out=$2
py=.venv/bin/python
[ -x "$py" ] || py=python3
results=${RESULTS:-build/test-results.tsv}
rm -rf "$out"; mkdir -p "$out"
pass=0; fail=0
check() {  # check NAME COMMAND...
  local name=$1; shift
  if "$@" >"$out/$name.txt" 2>&1; then
    pass=$((pass + 1)); printf '  %-6s %-10s %s\n' ok soil-cli "$name"
    printf 'soil-cli\t%s\t1\t0\n' "$name" >>"$results"
  else
    fail=$((fail + 1)); printf '  %-6s %-10s %s (see %s)\n' FAIL soil-cli "$name" "$out/$name.txt"
    sed 's/^/         /' "$out/$name.txt" | tail -8
    printf 'soil-cli\t%s\t0\t1\n' "$name" >>"$results"
  fi
}

# The ExoMars-class wheel (sil/rovers/exomars.yaml) at its Mars load per wheel.
wheel=(--radius-m 0.1425 --width-m 0.12 --load-n 191.73)
soil() { "$bin" soil wheel "$@"; }

named_equals_numbers() {
  soil "${wheel[@]}" --slip 0.2 --soil dry_sand_lll >"$out/named.json" || return 1
  soil "${wheel[@]}" --slip 0.2 --n 1.1 --kc 990 --kphi 1528430 --c-pa 1040 --phi-deg 28 --k-m 0.025 \
    >"$out/numbers.json" || return 1
  # Only the soil's name differs.
  diff <(grep -v '"soil"' "$out/named.json") <(grep -v '"soil"' "$out/numbers.json")
}
check named_soil_equals_its_numbers named_equals_numbers

load_met() { soil "${wheel[@]}" --slip 0.2 --soil dry_sand_lll | "$py" -c '
import json, sys
r = json.load(sys.stdin)
print(r)
ok = r["status"] == "ok" and abs(r["load_n"] - 191.73) < 1e-6 and 0 < r["sinkage_m"] < 0.1425
ok = ok and all(k in r for k in ("theta1_rad", "sinkage_m", "drawbar_pull_n", "torque_nm"))
sys.exit(0 if ok else 1)'; }
check json_has_the_fields_and_meets_the_load load_met

dp_rises() {
  local prev=-1e9 s dpw
  for s in 0 0.1 0.2 0.4 0.6; do
    dpw=$(soil "${wheel[@]}" --slip "$s" --soil dry_sand_lll | "$py" -c 'import json,sys; print(json.load(sys.stdin)["dp_over_w"])') || return 1
    echo "s $s DP/W $dpw"
    "$py" -c "import sys; sys.exit(0 if $dpw > $prev else 1)" || return 1
    prev=$dpw
  done
}
check drawbar_pull_rises_with_slip dp_rises

too_heavy() { soil --radius-m 0.1425 --width-m 0.12 --load-n 1e6 --slip 0.2 --soil dry_sand_lll >"$out/heavy.json"
  local rc=$?; cat "$out/heavy.json"
  [ "$rc" -eq 1 ] && grep -q '"status": "load too large"' "$out/heavy.json"; }
check impossible_load_exits_1 too_heavy

usage2() {  # usage2 EXPECTED_TEXT ARGS...: exit 2, one line on stderr naming it
  local want=$1; shift
  "$bin" soil "$@" >"$out/u.out" 2>"$out/u.err"; local rc=$?
  cat "$out/u.err"
  [ "$rc" -eq 2 ] || { echo "exit $rc, expected 2"; return 1; }
  [ "$(wc -l <"$out/u.err")" -eq 1 ] || { echo "expected exactly one error line"; return 1; }
  grep -q -- "$want" "$out/u.err" || { echo "message lacks '$want'"; return 1; }
}
check missing_slip_is_bad_usage usage2 "--slip is required" wheel --radius-m 0.1 --width-m 0.1 --load-n 10 --soil dry_sand_lll
check soil_and_numbers_together_is_bad_usage usage2 "either --soil" wheel "${wheel[@]}" --slip 0.1 --soil dry_sand_lll --n 1
check incomplete_numbers_is_bad_usage usage2 "either --soil" wheel "${wheel[@]}" --slip 0.1 --n 1 --kc 1
check slip_out_of_range_is_bad_usage usage2 "--slip" wheel "${wheel[@]}" --slip 1.5 --soil dry_sand_lll
check phi_of_90_is_bad_usage usage2 "--phi-deg.*\[0, 90)" wheel "${wheel[@]}" --slip 0.1 --n 1.1 --kc 990 --kphi 1e6 --c-pa 0 --phi-deg 90 --k-m 0.02
check unknown_option_is_bad_usage usage2 "unknown option" wheel --frob 1
check unknown_subcommand_is_bad_usage usage2 "sub-command" tyre
check unknown_soil_names_the_file_position usage2 "soils.yaml:[0-9]*:[0-9]*: unknown soil 'quicksand'" wheel "${wheel[@]}" --slip 0.1 --soil quicksand
bad_file() { printf 'soils:\n  mud:\n    source: x\n    n: 1\n    kc_n_per_m_n1: -3\n' >"$out/bad_soils.yaml"
  usage2 "$out/bad_soils.yaml:5:20: .*\[0, 1e+09\]" wheel "${wheel[@]}" --slip 0.1 --soil mud --soils "$out/bad_soils.yaml"; }
check bad_soil_file_names_file_line_column_and_range bad_file
help() { "$bin" soil --help | grep "ade-sil soil wheel" >/dev/null && "$bin" soil wheel --help | grep -- "--k-m" >/dev/null \
  && "$bin" --help | grep "ade-sil soil wheel" >/dev/null; }
check help_is_printed help

echo "soil-cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
