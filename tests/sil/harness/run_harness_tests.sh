#!/usr/bin/env bash
# run_harness_tests.sh ADE_SIL OUTDIR — end-to-end tests of `ade-sil run`:
# determinism (byte-identical logs and signals, also when slowed down), bad
# scenarios rejected with file:line:column, a failing expectation exits 1 with
# complete logs, every flight-bus frame decodes with cantools, bus load < 30 %.
# Each check is one test in $RESULTS.
set -uo pipefail
bin=$1
out=$2
here=$(dirname "$0")
py=.venv/bin/python
results=${RESULTS:-build/test-results.tsv}
rm -rf "$out"; mkdir -p "$out"
pass=0; fail=0
check() {  # check NAME COMMAND...
  local name=$1; shift
  if "$@" >"$out/$name.txt" 2>&1; then
    pass=$((pass + 1)); printf '  %-6s %-10s %s\n' ok harness "$name"
    printf 'harness\t%s\t1\t0\n' "$name" >>"$results"
  else
    fail=$((fail + 1)); printf '  %-6s %-10s %s (see %s)\n' FAIL harness "$name" "$out/$name.txt"
    sed 's/^/         /' "$out/$name.txt" | tail -8
    printf 'harness\t%s\t0\t1\n' "$name" >>"$results"
  fi
}

# --io-log: these checks compare and decode both buses' logs.
run() { "$bin" run "$@" --no-report --quiet --io-log; }

run "$here/short_straight.yaml" --out "$out/a" >"$out/a.txt" 2>&1
rc_a=$?
run "$here/short_straight.yaml" --out "$out/b" >"$out/b.txt" 2>&1
run "$here/short_straight.yaml" --out "$out/slow" --slow-us 200 >"$out/slow.txt" 2>&1

check run_passes test "$rc_a" -eq 0
same() { for f in flight.log io.log signals.csv; do cmp "$1/$f" "$2/$f" || return 1; done; }
check same_run_twice_is_byte_identical same "$out/a" "$out/b"
check slowed_down_run_is_byte_identical same "$out/a" "$out/slow"
other_seed() { run "$here/short_straight.yaml" --out "$out/seed2" --seed 2 && ! cmp -s "$out/a/io.log" "$out/seed2/io.log"; }
check another_seed_changes_the_sensor_noise other_seed
check every_flight_frame_decodes "$py" sil/tools/decode_check.py can_db/flight.dbc "$out/a/flight.log"
check every_io_frame_decodes "$py" sil/tools/decode_check.py can_db/sil_io.dbc "$out/a/io.log"
load_ok() { "$py" - "$out/a/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
load = s["metrics"]["flight_bus_load_percent"]
print("flight bus load", load)
sys.exit(0 if 0 < load < 30 and s["pass"] else 1)
PY
}
check flight_bus_load_under_30_percent load_ok
columns_ok() { head -1 "$out/a/signals.csv" | tr ',' '\n' >"$out/cols.txt"
  for c in t_s x_m y_m z_m heading_rad roll_rad pitch_rad; do grep -qx "$c" "$out/cols.txt" || return 1; done
  for w in FL FR ML MR RL RR; do
    for c in steer_${w}_rad steer_ref_${w}_rad rate_${w}_radps rate_ref_${w}_radps drv_current_${w}_a; do
      grep -qx "$c" "$out/cols.txt" || { echo "missing $c"; return 1; }
    done
  done; }
check signals_csv_has_every_required_column columns_ok

failing() { run "$here/failing_expectation.yaml" --out "$out/fail"; local rc=$?
  [ "$rc" -eq 1 ] || { echo "exit $rc, expected 1"; return 1; }
  [ -s "$out/fail/flight.log" ] && [ -s "$out/fail/io.log" ] && [ -s "$out/fail/summary.json" ] || return 1
  # complete: 3 s of 1 ms ticks, 5 I/O frames each
  [ "$(wc -l <"$out/fail/io.log")" -eq 15000 ] || { echo "io.log has $(wc -l <"$out/fail/io.log") lines"; return 1; }
  [ "$(tail -1 "$out/fail/signals.csv" | cut -d, -f1)" = "3.000000" ]; }
check failing_expectation_exits_1_with_complete_logs failing
# Smaller default logs (issue 20): io.log, the harness's own bus, only with --io-log.
no_io_log() { "$bin" run "$here/short_straight.yaml" --out "$out/noio" --no-report --quiet &&
  [ -s "$out/noio/flight.log" ] && [ ! -e "$out/noio/io.log" ] && cmp "$out/a/flight.log" "$out/noio/flight.log"; }
check io_log_is_written_only_on_request no_io_log

interrupted() { "$bin" run "$here/short_straight.yaml" --out "$out/int" --no-report --quiet --slow-us 1000 & local pid=$!
  sleep 1; kill -INT "$pid"; wait "$pid"; local rc=$?
  [ "$rc" -eq 130 ] || { echo "exit $rc, expected 130"; return 1; }
  grep -q '"interrupted"' "$out/int/summary.json" && "$py" sil/tools/decode_check.py can_db/flight.dbc "$out/int/flight.log"; }
check interrupted_run_leaves_complete_decodable_logs interrupted

bad() {  # bad FILE EXPECTED_TEXT: one line, file:line:column, exit 2
  local f=$here/bad/$1
  "$bin" run "$f" --out "$out/bad_$1" --no-report --quiet >"$out/bad.out" 2>"$out/bad.err"; local rc=$?
  cat "$out/bad.err"
  [ "$rc" -eq 2 ] || { echo "exit $rc, expected 2"; return 1; }
  [ "$(wc -l <"$out/bad.err")" -eq 1 ] || { echo "expected exactly one error line"; return 1; }
  grep -Eq "^$f:[0-9]+:[0-9]+: " "$out/bad.err" || { echo "no file:line:column"; return 1; }
  grep -qi -- "$2" "$out/bad.err" || { echo "message lacks '$2'"; return 1; }
}
check bad_syntax_is_rejected_with_its_position bad syntax.yaml "."
check unknown_key_is_rejected_with_its_position bad unknown_key.yaml "speed_of_light"
check unknown_rover_is_rejected_with_its_position bad unknown_rover.yaml "perseverance"
check negative_duration_is_rejected_with_its_position bad negative_duration.yaml "duration_s"
check command_after_the_end_is_rejected_with_its_position bad command_after_end.yaml "7.5"
check unknown_manoeuvre_is_rejected_with_its_position bad unknown_manoeuvre.yaml "moonwalk"
check unknown_expectation_kind_is_rejected_with_its_position bad unknown_expectation.yaml "happiness"
check plant_step_not_dividing_1ms_nor_2ms_is_rejected bad plant_step_1_5ms.yaml "or be 2"
# The help text read whole (grep -q would stop reading early: SIGPIPE under pipefail).
usage() { "$bin" --help >"$out/help.txt" && grep -q "ade-sil run" "$out/help.txt" && ! "$bin" frobnicate 2>/dev/null; }
check help_and_unknown_command usage

echo "harness: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
