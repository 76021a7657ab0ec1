#!/usr/bin/env bash
# run_export_tests.sh ADE_SIL OUTDIR — the checks of `make test-export` (issue 20):
# a short real run (the height-field scenario, 4 s simulated, with its report)
# exported as MF4, BLF and MCAP and each read back by its own library
# (check_mf4.py, check_blf.py, check_mcap.py); the CLI's usage errors; and
# report.html and a small campaign's campaign.html loaded in headless Chromium
# (check_page_browser.py), screenshots kept in OUTDIR/*.png. One "check NAME"
# record per check in $RESULTS (scripts/run_check.sh).
set -uo pipefail
bin=$1; out=$2
here=$(cd "$(dirname "$0")" && pwd)
root=${ADE_SIL_ROOT:-.}
py=$root/.venv/bin/python
check() { "$root/scripts/run_check.sh" "$@"; }
rm -rf "$out"; mkdir -p "$out"
rc=0
# run_check.sh runs each check in its own bash: it sees these exported.
export bin out here py run=$out/run bad=$out/bad-page

"$bin" run "$root/sil/scenarios/exomars_generic_ackermann_heightfield.yaml" --duration-s 4 --quiet --io-log \
  --out "$run" >"$out/run.txt" 2>&1
[ -f "$run/report.html" ] || { echo "export: the run wrote no report.html:"; cat "$out/run.txt"; rc=1; }

# The command's own errors: no format (2, argparse), a folder that is no run (1).
cli_errors() {
  "$bin" export "$run" >/dev/null 2>&1; a=$?
  "$bin" export "$out/no-such-run" --blf >/dev/null 2>&1; b=$?
  echo "export-cli: no format -> $a (want 2), not a run folder -> $b (want 1)"
  [ "$a" -eq 2 ] && [ "$b" -eq 1 ]
}
export -f cli_errors
check export-cli cli_errors || rc=1

for f in mf4 blf mcap; do
  export_and_check() {
    "$bin" export "$run" --"$1" --out "$out/run.$1" && "$py" "$here/check_$1.py" "$run" "$out/run.$1"
  }
  export -f export_and_check
  check "export-$f" export_and_check "$f" || rc=1
done

camp=$out/campaign
"$bin" campaign "$root/sil/campaigns/fault_tolerance.yaml" --seeds 1 --only cmd_loss_all,hb_loss \
  --out "$camp" >"$out/campaign.txt" 2>&1 || { echo "export: campaign failed:"; tail "$out/campaign.txt"; rc=1; }
check browser-report "$py" "$here/check_page_browser.py" "$run/report.html" "$out/report.png" || rc=1
check browser-campaign "$py" "$here/check_page_browser.py" "$camp/campaign.html" "$out/campaign.png" || rc=1

# The browser check must catch what it is there for: a page with an image from
# outside its folder and a script error fails.
mkdir -p "$bad"
printf '%s\n' '<!DOCTYPE html><html><body><img src="../outside.png">' \
  '<script>console.error("deliberate")</script></body></html>' >"$bad/index.html"
browser_rejects() {
  if "$py" "$here/check_page_browser.py" "$bad/index.html" "$bad/shot.png"; then
    echo "browser check passed a bad page"; return 1
  fi
  echo "browser check rejected the bad page (as it must)"
}
export -f browser_rejects
check browser-rejects-bad-page browser_rejects || rc=1
exit $rc
