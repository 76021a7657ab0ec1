#!/usr/bin/env bash
# run_install_tests.sh OUTDIR DEBDIR — ade-sil installed like a Unix tool
# (mk/install.mk, issue 21), as a new user would use it:
#   - make install DESTDIR=<tmp> PREFIX=/usr, outside the source tree;
#   - from another current folder, with a cleared environment (env -i), the
#     installed ade-sil runs M4 and a fault scenario with their expectations
#     holding and logs equal to the recorded sums, obc-emu check validates the
#     shipped script, and strace -f -e trace=%file shows no file opened (or
#     looked for) under the source tree, nor the decoy rover files put in the
#     current folder;
#   - make deb: the package unpacked into a clean root (dpkg -x) and installed
#     into another with dpkg --root holds nothing outside /usr, finds its data
#     there and is removed without a trace; lintian reports no error;
#   - make uninstall DESTDIR=<tmp> PREFIX=/usr leaves the folder empty.
# Each check is one test in $RESULTS. The temporary folders are removed on
# any exit (trap); OUTDIR keeps the outputs and traces.
set -uo pipefail
out=$1
debdir=$2
top=$(cd "$(dirname "$0")/../.." && pwd)
results=${RESULTS:-$top/build/test-results.tsv}
make=${MAKE:-make}
rm -rf "$out"; mkdir -p "$out"
out=$(cd "$out" && pwd)
tmp=$(mktemp -d /tmp/ade-sil-install.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
dest=$tmp/dest run=$tmp/run clean=$tmp/clean
mkdir -p "$dest" "$run" "$clean"
# Decoys in the current folder: an installed copy that read them would fail.
for d in sil/rovers rovers; do
  mkdir -p "$run/$d"
  for f in ivbb.yaml soils.yaml; do echo "not: [a rover" >"$run/$d/$f"; done
done
# The tree as written and as the kernel names it (a symlinked checkout or .deps).
tree_paths=("$top" "$(cd "$top" && pwd -P)")
[ -L "$top/.deps" ] && tree_paths+=("$(readlink -f "$top/.deps")")
pass=0; fail=0
check() {  # check NAME COMMAND...
  local name=$1; shift
  if "$@" >"$out/$name.txt" 2>&1; then
    pass=$((pass + 1)); printf '  %-6s %-10s %s\n' ok install "$name"
    printf 'install\t%s\t1\t0\n' "$name" >>"$results"
  else
    fail=$((fail + 1)); printf '  %-6s %-10s %s (see %s)\n' FAIL install "$name" "$out/$name.txt"
    sed 's/^/         /' "$out/$name.txt" | tail -8
    printf 'install\t%s\t0\t1\n' "$name" >>"$results"
  fi
}

bin=$dest/usr/bin
share=$dest/usr/share/ade-sil
strace_bin=$(command -v strace)
# Runs an installed program from $run with nothing of this shell's
# environment, its file calls traced into $out/<trace>.trace.
traced() {  # traced TRACE PROGRAM ARGS...
  local trace=$1; shift
  (cd "$run" && env -i "$strace_bin" -f -e trace=%file -o "$out/$trace.trace" "$@")
}

installs() {
  "$make" --no-print-directory -C "$top" install DESTDIR="$dest" PREFIX=/usr &&
    for p in ade-sil obc-emu ade-fw; do test -x "$bin/$p" || return 1; done &&
    test -f "$share/rovers/ivbb.yaml" && test -f "$share/can_db/flight.dbc"
}
check make_install_destdir_prefix_usr installs

version_names_the_installed_data() {
  (cd "$run" && env -i "$bin/ade-sil" --version) | tee /dev/stderr |
    grep -qxF "data folder: $share (installed, next to the program)"
}
check version_names_the_installed_data version_names_the_installed_data
datadir_overrides() {
  (cd "$run" && env -i ADE_SIL_DATADIR=/srv/ade "$bin/ade-sil" --version) | grep -xF \
    "data folder: /srv/ade (ADE_SIL_DATADIR)" >/dev/null
}
check datadir_variable_overrides datadir_overrides

# A run passes (exit 0, "PASS") and its logs have the sums the build tree's had.
runs_and_matches() {  # runs_and_matches NAME SCENARIO
  local name=$1 scenario=$2
  traced "$name" "$bin/ade-sil" run "$share/scenarios/$scenario" --out "$name" --io-log | tee /dev/stderr |
    grep ": PASS, " >/dev/null || return 1
  (cd "$run" && grep " $name/" "$top/tests/sil/output_sums.sha256" | sha256sum -c -)
}
check installed_m4_passes_with_the_recorded_logs runs_and_matches ivbb_m4_straight validation/ivbb_m4_straight.yaml
check installed_fault_scenario_passes_with_the_recorded_logs runs_and_matches heartbeat_loss_straight \
  faults/heartbeat_loss_straight.yaml
check installed_obc_emu_check_validates_the_script traced obc_check "$bin/obc-emu" check \
  "$share/scripts/example.yaml"

# --ade pil of an installed copy takes the installed image (<pkgdatadir>/pil): 3 s of
# M4 on two emulated boards end as a run does (0 or 1: expectations of the full
# length may miss), not as a link failure (2). QEMU by path: env -i has no PATH.
installed_pil_runs() {
  local qemu; qemu=$(command -v qemu-system-arm) || { echo "qemu-system-arm missing (make deps)"; return 1; }
  test -f "$share/pil/ade_pil.elf" && test -f "$share/fmu/rover.fmu" || { echo "no image or FMUs installed"; return 1; }
  traced pil_m4 "$bin/ade-sil" run "$share/scenarios/validation/ivbb_m4_straight.yaml" --ade pil \
    --qemu "$qemu" --duration-s 3 --out pil_m4 --no-report --quiet
  local rc=$?
  [ "$rc" -le 1 ] && grep -q "$share/pil/ade_pil.elf" "$out/pil_m4.trace" && test -s "$run/pil_m4/flight.log"
}
check installed_pil_run_takes_the_installed_image installed_pil_runs

# The traces name the installed data (strace did trace) and nothing of the tree.
nothing_from_the_source_tree() {
  local t
  for t in ivbb_m4_straight heartbeat_loss_straight obc_check pil_m4; do
    grep -q "$share/rovers/ivbb.yaml" "$out/$t.trace" || { echo "$t: the rover file is not in the trace"; return 1; }
    for p in "${tree_paths[@]}"; do
      if grep -F "$p" "$out/$t.trace"; then echo "$t: a file under $p"; return 1; fi
    done
    if grep -E '"(\./)?(sil/)?rovers/' "$out/$t.trace"; then echo "$t: a rover file of the current folder"; return 1; fi
  done
}
check strace_shows_no_file_under_the_source_tree nothing_from_the_source_tree

deb=""
builds_deb() {
  "$make" --no-print-directory -C "$top" deb || return 1
  deb=$(ls "$top/$debdir"/ade-sil_*.deb) && test -f "$deb"
}
check make_deb_builds_a_package builds_deb
deb_only_under_usr() {
  dpkg-deb -c "$deb" | awk '{print $6}' | tee "$out/deb_listing.txt" | grep -v '^\./$' | grep -v '^\./usr/' &&
    return 1
  dpkg -x "$deb" "$clean" && (cd "$clean" && find . -mindepth 1 -maxdepth 1) | grep -vx './usr' && return 1
  (cd "$run" && env -i "$clean/usr/bin/ade-sil" --version) |
    grep -qxF "data folder: $clean/usr/share/ade-sil (installed, next to the program)"
}
check deb_in_a_clean_root_holds_only_usr deb_only_under_usr
# dpkg itself, into an empty root of its own (only its database besides /usr).
dpkg_root_installs() {
  local r=$tmp/dpkgroot
  mkdir -p "$r/var/lib/dpkg/info" "$r/var/lib/dpkg/updates" && : >"$r/var/lib/dpkg/status" &&
    dpkg --root="$r" --force-depends --force-script-chrootless -i "$deb" || return 1
  dpkg --root="$r" -L ade-sil | tee "$out/dpkg_root_listing.txt" | grep -vx '/\.' | grep -vE '^/usr(/|$)' &&
    return 1
  (cd "$run" && env -i "$r/usr/bin/ade-sil" --version) |
    grep -xF "data folder: $r/usr/share/ade-sil (installed, next to the program)" >/dev/null || return 1
  dpkg --root="$r" -r ade-sil && test ! -e "$r/usr"
}
check deb_installs_and_removes_with_dpkg_root dpkg_root_installs
lintian_no_error() {
  lintian "$deb" 2>/dev/null | tee "$out/lintian.txt"
  ! grep -q '^E:' "$out/lintian.txt"
}
check lintian_reports_no_error lintian_no_error

uninstall_empties() {
  "$make" --no-print-directory -C "$top" uninstall DESTDIR="$dest" PREFIX=/usr &&
    find "$dest" -mindepth 1 | (! grep .)
}
check make_uninstall_leaves_the_folder_empty uninstall_empties

echo "install: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
