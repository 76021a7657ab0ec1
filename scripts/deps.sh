#!/usr/bin/env bash
# Installs what ade-sil needs on a Debian/Ubuntu machine: Debian packages that
# are missing, then the pinned Python tools in .venv. Idempotent: a second run
# installs nothing and takes about a second.
set -euo pipefail
cd "$(dirname "$0")/.."

DEB_PACKAGES=(
  build-essential pkg-config make
  libode-dev libcmocka-dev libyaml-dev libssl-dev
  clang clang-tidy clang-format llvm libclang-rt-14-dev cppcheck universal-ctags
  gcc-arm-none-eabi libnewlib-arm-none-eabi
  gcovr valgrind can-utils
  qemu-system-x86 busybox-static cpio iproute2 kmod
  # processor in the loop (issue 15): the emulated MPS2 AN386 board of --ade pil
  qemu-system-arm
  python3 python3-venv
  # issue 21, installable: make deb (dpkg-shlibdeps, dpkg-deb, fakeroot, lintian), make test-install (strace)
  dpkg-dev fakeroot lintian strace
  # campaigns on Slurm (make test-slurm starts a single-node cluster of its own)
  slurm-wlm munge
  # reports checked in a real browser (issue 20): headless Chromium, make test-export
  chromium
  # issue 19, make prove: Frama-C with the Eva plug-in (absence of runtime errors)
  frama-c-base
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${DEB_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "deps: installing Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Python virtual environment with pinned versions; rebuilt when requirements.txt changes.
stamp=.venv/.requirements.stamp
if [ ! -x .venv/bin/python ] || ! cmp -s requirements.txt "$stamp"; then
  echo "deps: creating .venv from requirements.txt"
  python3 -m venv .venv
  .venv/bin/pip install -q --disable-pip-version-check -r requirements.txt
  cp requirements.txt "$stamp"
fi

# The plant's ODE, built from its source package with the solver's debug checks
# and threading layer off (falls back to the packaged libode-dev on failure).
scripts/ode_build.sh
