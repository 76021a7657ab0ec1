#!/usr/bin/env bash
# run_campaign_tests.sh ADE_SIL OUTDIR — end-to-end tests of `ade-sil campaign`:
# bad campaign files exit 2 with one file:line:column line, --jobs 1 and
# --jobs 2 write byte-identical CSV, four shards merged give the same outputs
# (and a missing, killed or foreign shard fails the merge), and the shipped campaign
# (sil/campaigns/fault_tolerance.yaml; CAMPAIGN_TEST_SEEDS=N for fewer seeds)
# has every episode safe, 100 % of its 1- and 2-bit corruptions rejected and
# every command-loss stop at rest within the timeout plus the deceleration
# time. Each check is one test in $RESULTS.
set -uo pipefail
bin=$1
out=$2
here=$(dirname "$0")
py=.venv/bin/python
[ -x "$py" ] || py=python3
results=${RESULTS:-build/test-results.tsv}
seeds=${CAMPAIGN_TEST_SEEDS:-}
rm -rf "$out"; mkdir -p "$out"
pass=0; fail=0
check() {  # check NAME COMMAND...
  local name=$1; shift
  if "$@" >"$out/$name.txt" 2>&1; then
    pass=$((pass + 1)); printf '  %-6s %-10s %s\n' ok campaign "$name"
    printf 'campaign-cli\t%s\t1\t0\n' "$name" >>"$results"
  else
    fail=$((fail + 1)); printf '  %-6s %-10s %s (see %s)\n' FAIL campaign "$name" "$out/$name.txt"
    sed 's/^/         /' "$out/$name.txt" | tail -8
    printf 'campaign-cli\t%s\t0\t1\n' "$name" >>"$results"
  fi
}

bad() {  # bad FILE EXPECTED_TEXT: one line, file:line:column, exit 2
  local f=$here/bad/$1
  "$bin" campaign "$f" --out "$out/bad" >"$out/bad.out" 2>"$out/bad.err"; local rc=$?
  cat "$out/bad.err"
  [ "$rc" -eq 2 ] || { echo "exit $rc, expected 2"; return 1; }
  [ "$(wc -l <"$out/bad.err")" -eq 1 ] || { echo "expected exactly one error line"; return 1; }
  grep -Eq "^[^:]+:[0-9]+:[0-9]+: " "$out/bad.err" || { echo "no file:line:column"; return 1; }
  grep -q "$2" "$out/bad.err" || { echo "missing '$2'"; return 1; }
}
check bad_unknown_key_is_named_with_its_position bad unknown_key.yaml "unknown_key.yaml:3:1: .*jobs"
check bad_fault_key_uses_the_scenario_fault_schema bad fault_key.yaml "fault_key.yaml:8:35: .*when"
check bad_fault_window_needs_two_numbers bad window.yaml "window.yaml:4:"
check missing_manoeuvre_scenario_is_reported bad no_scenario.yaml "no_such_scenario.yaml"
usage() { "$bin" campaign --help | grep -- "--jobs N" >/dev/null && ! "$bin" campaign 2>/dev/null && ! "$bin" campaign x.yaml --jobs 0 2>/dev/null; }
check help_and_bad_usage usage

"$bin" campaign "$here/small.yaml" --jobs 1 --out "$out/j1" >"$out/j1.txt" 2>&1; rc1=$?
"$bin" campaign "$here/small.yaml" --jobs 2 --out "$out/j2" >"$out/j2.txt" 2>&1; rc2=$?
check small_campaign_is_safe test "$rc1" -eq 0 -a "$rc2" -eq 0
check jobs_1_and_jobs_2_give_identical_csv cmp "$out/j1/campaign.csv" "$out/j2/campaign.csv"
rows() { [ "$(wc -l <"$out/j1/campaign.csv")" -eq 13 ] && grep -q "<h2>Rule</h2>" "$out/j1/campaign.html" &&
         "$py" -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d['episodes_total']==12 else 1)" "$out/j1/campaign.json"; }
check outputs_hold_every_episode_and_the_rule rows
# Sharding: small.yaml as 4 shards (--jobs 1 each) merged gives the --jobs 2 run's outputs: the CSV byte for
# byte, the JSON and HTML up to the wall times and worker counts (a merge's are the largest shard's and the
# sum of the shards'; each episode's wall_s is its own).
for k in 1 2 3 4; do
  "$bin" campaign "$here/small.yaml" --jobs 1 --shard "$k/4" --out "$out/shard$k" >"$out/shard$k.txt" 2>&1
done
wallmask() { sed -E 's/"(wall_s|jobs)": [-0-9.e+]+/"\1": -/; s/[0-9.]+ s wall time on [0-9]+ workers/- s wall time on - workers/' "$1"; }
sharded() {
  "$bin" campaign merge "$out/shard1" "$out/shard2" "$out/shard3" "$out/shard4" --out "$out/merged" || return 1
  cmp "$out/j2/campaign.csv" "$out/merged/campaign.csv" || return 1
  for f in campaign.json campaign.html; do
    diff <(wallmask "$out/j2/$f") <(wallmask "$out/merged/$f") || return 1
  done
}
check four_shards_merged_equal_the_single_run sharded
missing() {  # shard 3 left out: its three episodes are named, nothing is written, exit 2
  "$bin" campaign merge "$out/shard1" "$out/shard2" "$out/shard4" --out "$out/missing" 2>"$out/missing.err"; local rc=$?
  cat "$out/missing.err"
  [ "$rc" -eq 2 ] && [ "$(grep -c '^ade-sil: merge: missing episode .*, seed [0-9]* (shard 3/4)$' "$out/missing.err")" -eq 3 ] &&
    [ ! -e "$out/missing/campaign.csv" ]
}
check merge_lists_the_episodes_of_a_missing_shard missing
killed() {  # shard 3 without its last (status) line: listed as incomplete, its episodes missing
  mkdir -p "$out/killed3" && head -n -1 "$out/shard3/shard.txt" >"$out/killed3/shard.txt"
  "$bin" campaign merge "$out/shard1" "$out/shard2" "$out/killed3" "$out/shard4" --out "$out/killed" 2>"$out/killed.err"; local rc=$?
  cat "$out/killed.err"
  [ "$rc" -eq 2 ] && grep -q "killed3: shard 3/4 is incomplete (no status line" "$out/killed.err" &&
    [ "$(grep -c 'missing episode' "$out/killed.err")" -eq 3 ] && [ ! -e "$out/killed/campaign.csv" ]
}
check merge_names_a_killed_shard_incomplete killed
foreign() {  # a shard of another campaign file: refused, one line naming its folder
  "$bin" campaign sil/campaigns/fault_tolerance.yaml --seeds 1 --only cmd_loss_all,hb_loss --jobs 1 --shard 3/4 \
    --out "$out/foreign3" >/dev/null 2>&1 || return 1
  "$bin" campaign merge "$out/shard1" "$out/shard2" "$out/foreign3" "$out/shard4" --out "$out/foreign" 2>"$out/foreign.err"; local rc=$?
  cat "$out/foreign.err"
  [ "$rc" -eq 2 ] && [ "$(wc -l <"$out/foreign.err")" -eq 1 ] &&
    grep -q "^ade-sil: merge: $out/foreign3: a shard of another campaign file" "$out/foreign.err"
}
check merge_refuses_a_shard_of_another_campaign_file foreign
shard_usage() {
  "$bin" campaign --help | grep -- "--shard K/N" >/dev/null && "$bin" campaign merge --help | grep "merge DIR" >/dev/null &&
    ! "$bin" campaign "$here/small.yaml" --shard 0/4 2>/dev/null && ! "$bin" campaign "$here/small.yaml" --shard 2 2>/dev/null &&
    ! "$bin" campaign merge 2>/dev/null &&
    ! "$bin" campaign "$here/small.yaml" --shard 13/13 --out "$out/shard13" 2>"$out/shard13.err" &&
    grep -q "has 12 episodes, so N can be at most 12" "$out/shard13.err"
}
check shard_and_merge_usage shard_usage
only() { "$bin" campaign "$here/small.yaml" --jobs 2 --seeds 1 --only corrupt_2bit --out "$out/only" &&
         [ "$(wc -l <"$out/only/campaign.csv")" -eq 4 ] && ! "$bin" campaign "$here/small.yaml" --only nope --out "$out/nope"; }
check only_and_seeds_select_episodes only

# Sweeps (sil/campaign/campaign_sweep.h): a bad value is one file:line:column line; two gains of the drive P
# sweep give identical outputs at --jobs 1 and 2, their metrics columns, the plot and its table, and the
# metrics go the way the source 6.5.1 found (a larger kp: faster, less overshoot).
check bad_sweep_value_is_named_with_its_position bad sweep_range.yaml "sweep_range.yaml:8:59: .*out of the range"
"$bin" campaign "$here/sweep_small.yaml" --jobs 1 --out "$out/sw1" >"$out/sw1.txt" 2>&1; rs1=$?
"$bin" campaign "$here/sweep_small.yaml" --jobs 2 --out "$out/sw2" >"$out/sw2.txt" 2>&1; rs2=$?
sweep_jobs() {
  [ "$rs1" -eq 0 ] && [ "$rs2" -eq 0 ] || return 1
  for f in campaign.csv sweep.csv sweep_traces.csv; do cmp "$out/sw1/$f" "$out/sw2/$f" || return 1; done
}
check sweep_jobs_1_and_jobs_2_give_identical_outputs sweep_jobs
sweep_outputs() {
  head -1 "$out/sw1/campaign.csv" | grep ',reason,step_t_s,.*,peak_current_a,ripple_a$' >/dev/null || return 1
  head -1 "$out/j1/campaign.csv" | grep ',reason$' >/dev/null || { echo "a fault campaign got sweep columns"; return 1; }
  [ -s "$out/sw1/sweep.png" ] && [ "$(grep -c '^| kp=' "$out/sw1/sweep.md")" -eq 2 ] &&
    grep -q '<h2>Sweep: step response of drv_fr</h2>' "$out/sw1/campaign.html" &&
    grep -q 'img src="sweep.png"' "$out/sw1/campaign.html" || return 1
  "$py" - "$out/sw1/campaign.json" <<'PY'
import json, sys
e = [x["sweep"] for x in json.load(open(sys.argv[1]))["episodes"]]
lo, hi = e
print("kp 1.5:", lo, "\nkp 15:", hi)
assert lo["values"]["kp_a_per_radps"] == 1.5 and hi["values"]["kp_a_per_radps"] == 15
assert lo["step_seen"] and hi["step_seen"] and abs(lo["step_to"] - 0.2105) < 1e-4
assert hi["rise_s"] < lo["rise_s"] and hi["overshoot_pct"] < lo["overshoot_pct"]
assert 0.05 < hi["rise_s"] < 0.5 and 0 < hi["peak_current_a"] <= 1.5
PY
}
check sweep_outputs_hold_metrics_plot_and_table sweep_outputs
sweep_shards() {  # two shards of the sweep merged: the same outputs as the single run (wall times apart)
  for k in 1 2; do "$bin" campaign "$here/sweep_small.yaml" --jobs 1 --shard "$k/2" --out "$out/swshard$k" >/dev/null || return 1; done
  "$bin" campaign merge "$out/swshard1" "$out/swshard2" --out "$out/swmerged" >/dev/null || return 1
  for f in campaign.csv sweep.csv sweep_traces.csv sweep.md; do cmp "$out/sw2/$f" "$out/swmerged/$f" || return 1; done
  diff <(wallmask "$out/sw2/campaign.json") <(wallmask "$out/swmerged/campaign.json")
}
check sweep_shards_merged_equal_the_single_run sweep_shards
shipped() {
  local args=(campaign sil/campaigns/fault_tolerance.yaml --out "$out/shipped")
  [ -n "$seeds" ] && args+=(--seeds "$seeds")
  "$bin" "${args[@]}" || return 1
  "$py" - "$out/shipped/campaign.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cls = {c["class"]: c for c in d["classes"]}
ok = True
def need(cond, what):
    global ok
    if not cond:
        print("FAIL:", what); ok = False
need(len(cls) >= 16, "at least 16 classes, got %d" % len(cls))
need(len(d["classes"][0]["per_manoeuvre"]) >= 3, "at least 3 manoeuvres")
need(d["unsafe_total"] == 0, "unsafe episodes: %d" % d["unsafe_total"])
for k in ("corrupt_1bit", "corrupt_2bit"):
    c = cls[k]
    need(c["frames_corrupted"] > 0 and c["rejected_crc"] == c["frames_corrupted"],
         "%s: %d corrupted, %d rejected by the CRC" % (k, c["frames_corrupted"], c["rejected_crc"]))
# Command loss: every wheel at rest (below 0.005 rad/s) within the timeout plus the
# deceleration time: 0.3 s heartbeat timeout (the command timeout, 0.2 s, is shorter)
# + 0.24 rad/s / 0.5 rad/s^2 = 0.78 s for the straight drive and the crab; the point
# turn's fastest wheels turn at 0.386 rad/s: 0.3 + 0.77 = 1.07 s. Allowance for the
# drive controller's lag behind its ramp: 50 ms on the straight and the crab, 230 ms in
# the point turn, where the wheels also brake the rover's rotation. Measured with the
# IVBB's own drive gains (ki 2.5, w_pos 2.5; README "IVBB re-tuning"): 0.748 s, 0.753 s
# and 1.275 s, the point turn's 205 ms after its ramp ends (with the firmware defaults,
# ki 15 and w_pos 5: 0.760, 0.765 and 1.136 s, 66 ms; presumably the weaker integral
# term holds the wheels against the turning rover's inertia more slowly). The stop's travel is
# the rule's clause (a), which every episode meets.
bound = {"straight": 0.83, "crab": 0.83, "point_turn": 1.30}
for k in ("cmd_loss_all", "hb_loss"):
    for m in cls[k]["per_manoeuvre"]:
        r = m["rest_after_fault_max_s"]
        need(r is not None and r <= bound[m["manoeuvre"]], "%s %s: at rest after %s s" % (k, m["manoeuvre"], r))
print("classes", len(cls), "episodes", d["episodes_total"], "unsafe", d["unsafe_total"], "wall_s", d["wall_s"])
sys.exit(0 if ok else 1)
PY
}
check shipped_campaign_every_episode_safe shipped

crc() {  # the 3-8 bit measurement: a rate near 100 %, and every unsafe episode an accepted frame (d)
  "$bin" campaign sil/campaigns/crc_escape.yaml --seeds 3 --out "$out/crc"; local rc=$?
  [ "$rc" -le 1 ] || return 1
  "$py" - "$out/crc/campaign.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
ok = True
for c in d["classes"]:
    rate = c["rejected_crc"] / c["frames_corrupted"]
    print("%s: %d corrupted, %d rejected by the CRC (%.3f %%)" % (c["class"], c["frames_corrupted"], c["rejected_crc"], 100 * rate))
    ok = ok and c["frames_corrupted"] > 1000 and 0.98 <= rate <= 1.0
for e in d["episodes"]:
    if not e["safe"] and not e["reason"].startswith("(d)"):
        print("unexpected unsafe episode:", e["class"], e["manoeuvre"], e["seed"], e["reason"]); ok = False
sys.exit(0 if ok else 1)
PY
}
check crc_escape_measures_3_to_8_bit_rejection crc

echo "  campaign CLI: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
