#!/usr/bin/env bash
# run_slurm_tests.sh ADE_SIL OUTDIR — `ade-sil campaign FILE --slurm` end to end (issue 18):
#   without a cluster: --dry-run writes the two scripts and submits nothing; sbatch missing and
#   sbatch failing are one line each (exit 2);
#   on a real single-node cluster started here (slurm_cluster.sh: munged, slurmctld, slurmd on
#   127.0.0.1, generated configuration, stopped by the EXIT trap also when a check fails):
#   the small campaign (tests/sil/campaign/small.yaml) as a 4-task array plus the merge job gives
#   the campaign.csv of the local --jobs 2 run byte for byte; then the same campaign with 12 seeds
#   (72 episodes, 18 a shard: long enough to be caught running) has one array task cancelled with scancel
#   mid-run: Slurm drops the merge, `ade-sil campaign merge` names the cancelled shard's 18 missing
#   episodes, --resume submits only that shard (the others' shard files stay as they were) and a new
#   merge, and the result is again the local run's campaign.csv byte for byte.
# Each check is one test in $RESULTS; the wall time is printed at the end.
set -uo pipefail
bin=$(realpath "$1")
mkdir -p "$2" && out=$(realpath "$2")
here=$(dirname "$0")
small=$here/small.yaml
results=${RESULTS:-build/test-results.tsv}
t_start=$(date +%s)
rm -rf "${out:?}"/*
pass=0; fail=0
check() {  # check NAME COMMAND...
  local name=$1; shift
  if "$@" >"$out/$name.txt" 2>&1; then
    pass=$((pass + 1)); printf '  %-6s %-10s %s\n' ok slurm "$name"
    printf 'campaign-slurm\t%s\t1\t0\n' "$name" >>"$results"
  else
    fail=$((fail + 1)); printf '  %-6s %-10s %s (see %s)\n' FAIL slurm "$name" "$out/$name.txt"
    sed 's/^/         /' "$out/$name.txt" | tail -12
    printf 'campaign-slurm\t%s\t0\t1\n' "$name" >>"$results"
  fi
}

for tool in sbatch squeue scancel scontrol sinfo slurmctld slurmd munged mungekey; do
  command -v "$tool" >/dev/null || { echo "run_slurm_tests: $tool not found (scripts/deps.sh installs slurm-wlm and munge)"; exit 1; }
done
[ "$(id -u)" -eq 0 ] || { echo "run_slurm_tests: the test cluster's slurmd must run as root"; exit 1; }

# shellcheck source=tests/sil/campaign/slurm_cluster.sh
. "$here/slurm_cluster.sh"
SLURM_KEEP_LOGS=$out/cluster-logs
trap cluster_stop EXIT
trap 'exit 130' INT TERM

dry_run() {  # the scripts, no submission: works without sbatch on PATH
  PATH=/nonexistent "$bin" campaign "$small" --slurm --dry-run --tasks 4 --out "$out/dry" || return 1
  grep -q '^#SBATCH --array=1-4$' "$out/dry/slurm/array.sh" && grep -q -- '--shard "$k/4"' "$out/dry/slurm/array.sh" &&
    grep -q "^exec '$bin' campaign merge" "$out/dry/slurm/merge.sh" && grep -q 'seq 1 4' "$out/dry/slurm/merge.sh" &&
    [ -x "$out/dry/slurm/array.sh" ] && [ ! -e "$out/dry/shards" ] && bash -n "$out/dry/slurm/array.sh" &&
    bash -n "$out/dry/slurm/merge.sh"
}
check dry_run_writes_the_scripts_and_submits_nothing dry_run

one_line() {  # one_line TEXT CMD...: exit 2 and exactly one stderr line holding TEXT
  local want=$1; shift
  "$@" >/dev/null 2>"$out/one_line.err"; local rc=$?
  cat "$out/one_line.err"
  [ "$rc" -eq 2 ] && [ "$(wc -l <"$out/one_line.err")" -eq 1 ] && grep -q "$want" "$out/one_line.err"
}
check sbatch_missing_is_one_line \
  one_line "sbatch not found on PATH" env PATH=/nonexistent "$bin" campaign "$small" --slurm --out "$out/nosbatch"
mkdir -p "$out/fake"
printf '#!/bin/sh\necho "sbatch: error: Batch job submission failed: Invalid partition name specified" >&2\nexit 1\n' \
  >"$out/fake/sbatch"; chmod +x "$out/fake/sbatch"
check sbatch_failing_is_one_line \
  one_line "sbatch failed (exit 1): sbatch: error: Batch job submission failed: Invalid partition" \
  env PATH="$out/fake:$PATH" "$bin" campaign "$small" --slurm --partition nope --out "$out/badsbatch"
check slurm_options_need_slurm one_line "go with --slurm" "$bin" campaign "$small" --resume
check output_folder_an_sbatch_line_cannot_hold_is_refused \
  one_line "the output folder .* holds white space" "$bin" campaign "$small" --slurm --dry-run --out "$out/with space"
check more_tasks_than_episodes_is_refused \
  one_line "has 12 episodes, so at most 12 tasks" "$bin" campaign "$small" --slurm --dry-run --tasks 13 --out "$out/t13"

# The local references, before the cluster takes the CPUs.
"$bin" campaign "$small" --jobs 2 --out "$out/local" >"$out/local.txt" 2>&1
"$bin" campaign "$small" --seeds 12 --jobs 2 --out "$out/local12" >"$out/local12.txt" 2>&1

check cluster_starts cluster_start

submitted() {  # submitted LOG: "ARRAY MERGE" from the ids line of ade-sil campaign --slurm
  sed -nE 's/^slurm: array job ([0-9]+) .*merge job ([0-9]+) .*/\1 \2/p' "$1"
}

four_tasks() {
  "$bin" campaign "$small" --slurm --tasks 4 --partition test --time 10 --out "$out/array" | tee "$out/array.log" || return 1
  read -r array merge < <(submitted "$out/array.log")
  [ -n "${merge:-}" ] || return 1
  grep -q "watch: squeue -j $array,$merge" "$out/array.log" || return 1
  cluster_wait_gone "$merge" 120 || return 1
  echo "merge job $merge: $(cluster_job_state "$merge")"
  [ "$(cluster_job_state "$merge")" = COMPLETED ] && cmp "$out/local/campaign.csv" "$out/array/campaign.csv"
}
check four_task_array_and_merge_equal_local_jobs_2 four_tasks

cancelled() {  # shard 1 of 4 cancelled once it runs; the merge by hand names its 18 episodes
  "$bin" campaign "$small" --seeds 12 --slurm --tasks 4 --out "$out/cancel" | tee "$out/cancel.log" || return 1
  read -r array merge < <(submitted "$out/cancel.log")
  [ -n "${merge:-}" ] || return 1
  local i
  for i in $(seq 1 240); do  # shard.txt exists from the shard's start, its status line comes at its end
    [ -s "$out/cancel/shards/1/shard.txt" ] && break
    sleep 0.25
  done
  grep -q '^status' "$out/cancel/shards/1/shard.txt" && { echo "shard 1 ended before it could be cancelled"; return 1; }
  scancel "${array}_1" || return 1
  echo "cancelled ${array}_1 while running"
  cluster_wait_gone "$array" 180 || return 1
  cluster_wait_gone "$merge" 30 || return 1  # --kill-on-invalid-dep: dropped, not left pending
  echo "merge job $merge: $(cluster_job_state "$merge")"
  [ ! -e "$out/cancel/campaign.csv" ] || { echo "a merge ran"; return 1; }
  "$bin" campaign merge "$out"/cancel/shards/{1,2,3,4} --out "$out/cancel-merge" 2>"$out/cancel-merge.err"; local rc=$?
  cat "$out/cancel-merge.err"
  [ "$rc" -eq 2 ] && [ "$(grep -c 'missing episode .* (shard 1/4)$' "$out/cancel-merge.err")" -eq 18 ] &&
    [ "$(grep -c 'missing episode' "$out/cancel-merge.err")" -eq 18 ]
}
check cancelled_task_merge_names_its_missing_episodes cancelled

resumed() {  # --resume: only shard 1 again, the others untouched, then the local run's CSV
  sha256sum "$out"/cancel/shards/{2,3,4}/shard.txt >"$out/others.sha256"
  "$bin" campaign "$small" --seeds 12 --slurm --tasks 4 --resume --out "$out/cancel" | tee "$out/resume.log" || return 1
  grep -q '^slurm: array job [0-9]* (shards 1 of 4)' "$out/resume.log" || return 1
  read -r array merge < <(submitted "$out/resume.log")
  cluster_wait_gone "$merge" 120 || return 1
  echo "merge job $merge: $(cluster_job_state "$merge")"
  sha256sum -c --quiet "$out/others.sha256" && cmp "$out/local12/campaign.csv" "$out/cancel/campaign.csv"
}
check resume_reruns_only_that_shard_and_equals_local resumed

nothing_left() {  # with every shard complete, --resume --dry-run has no shard to run
  "$bin" campaign "$small" --seeds 12 --slurm --tasks 4 --resume --dry-run --out "$out/cancel" | grep "every shard complete" >/dev/null
}
check resume_of_a_complete_campaign_runs_no_shard nothing_left

stopped() {  # the daemons of the cluster are gone after cluster_stop
  local tmp=$SLURM_TMP pids
  pids=$(cat "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid" 2>/dev/null)
  cluster_stop
  echo "daemons: $pids"
  for p in $pids; do kill -0 "$p" 2>/dev/null && { echo "pid $p still alive"; return 1; }; done
  [ ! -e "$tmp" ]
}
check cluster_stops stopped

echo "  campaign on Slurm: $pass passed, $fail failed ($(($(date +%s) - t_start)) s wall)"
[ "$fail" -eq 0 ]
