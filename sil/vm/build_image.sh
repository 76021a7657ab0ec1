#!/usr/bin/env bash
# build_image.sh BUILD_DIR VM_DIR — the microVM of the vcan test: Debian's own
# kernel (linux-image-*-amd64, fetched with apt-get download and cached in
# VM_DIR/cache) and an initramfs with busybox, the can, can-raw, can-dev and
# vcan modules (plus virtio-blk for the results disk), can-utils' candump and
# cansend, iproute2's ip, and ade-fw, ade-sil, obc-emu with their shared libraries.
#
# Writes VM_DIR/vmlinuz and VM_DIR/initrd.gz. Exit 0 built, 77 when the image
# cannot be built on this machine (no apt/network, no busybox-static, ...:
# the reason is printed), 1 on any other error.
set -euo pipefail
B=${1:?build dir}; VM=${2:?vm dir}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT"
mkdir -p "$VM/cache"
skip() { echo "vm: cannot build the microVM image here: $*" >&2; exit 77; }

for t in cpio gzip ldd dpkg-deb; do command -v "$t" >/dev/null || skip "'$t' is missing (make deps)"; done
BUSYBOX=/bin/busybox
bb_help=$("$BUSYBOX" --help 2>&1 || true)
case $bb_help in *BusyBox*) ;; *) skip "busybox-static is not installed (make deps)" ;; esac
file_out=$(ldd "$BUSYBOX" 2>&1 || true)
echo "$file_out" | grep -q "not a dynamic executable" || skip "$BUSYBOX is not the static busybox (install busybox-static)"
for t in candump cansend; do command -v "$t" >/dev/null || skip "'$t' is missing (install can-utils)"; done
# busybox's ip cannot create links of a type: iproute2's ip makes the vcan interfaces.
IPROUTE=$(command -v ip || true)
ip_v=$([ -n "$IPROUTE" ] && "$IPROUTE" -V 2>&1 || true)
case $ip_v in *iproute2*) ;; *) skip "iproute2's ip is missing (install iproute2)" ;; esac

# ---- kernel: the version linux-image-amd64 points to, downloaded once.
deb=$(ls "$VM"/cache/linux-image-6*-amd64_*_amd64.deb 2>/dev/null | sort -V | tail -1 || true)
if [ -z "$deb" ]; then
  command -v apt-get >/dev/null || skip "no apt-get to fetch Debian's kernel package"
  pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/{print $2; exit}')
  if [ -z "$pkg" ]; then
    apt-get update -qq >/dev/null 2>&1 || true
    pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/{print $2; exit}')
  fi
  [ -n "$pkg" ] || skip "apt knows no linux-image-amd64 (not a Debian package mirror?)"
  echo "vm: downloading $pkg"
  (cd "$VM/cache" && apt-get download -q "$pkg" >/dev/null 2>&1) || skip "apt-get download $pkg failed (no network to the mirror?)"
  deb=$(ls "$VM"/cache/"$pkg"_*_amd64.deb 2>/dev/null | tail -1)
  [ -n "$deb" ] || skip "apt-get download $pkg gave no file"
fi
kx=$VM/kernel
if [ ! -f "$kx/.from" ] || [ "$(cat "$kx/.from")" != "$deb" ]; then
  rm -rf "$kx"; mkdir -p "$kx"
  dpkg-deb -x "$deb" "$kx"
  echo "$deb" >"$kx/.from"
fi
kver=$(ls "$kx/lib/modules" | head -1)
cp "$kx/boot/vmlinuz-$kver" "$VM/vmlinuz"
moddir=$kx/lib/modules/$kver

# ---- the initramfs tree
R=$VM/root
rm -rf "$R"
mkdir -p "$R"/{bin,sbin,proc,sys,dev,tmp,results,lib/modules,usr/local/bin,ade}
cp "$BUSYBOX" "$R/bin/busybox"

# Modules in load order: each after what it depends on (modinfo's depends field).
declare -A seen=()
order=()
add_mod() {
  local name=$1 f deps d
  [ -n "${seen[$name]:-}" ] && return 0
  seen[$name]=1
  f=$(find "$moddir" -name "$name.ko" -o -name "${name//_/-}.ko" -o -name "${name//-/_}.ko" | head -1)
  [ -n "$f" ] || { echo "vm: module $name not in $kver" >&2; exit 1; }
  deps=$(/sbin/modinfo -F depends "$f" 2>/dev/null || modinfo -F depends "$f")
  for d in ${deps//,/ }; do add_mod "$d"; done
  cp "$f" "$R/lib/modules/"
  order+=("$(basename "$f")")
}
for m in virtio_pci virtio_blk can can-raw can-dev vcan; do add_mod "$m"; done
printf '%s\n' "${order[@]}" >"$R/lib/modules/order"

# Executables and every shared library they load (and the dynamic loader).
copy_bin() {
  local exe=$1
  cp "$exe" "$R/usr/local/bin/"
  ldd "$exe" 2>/dev/null | awk '/=> \//{print $3} /^\s*\/lib/{print $1}' | while read -r lib; do
    mkdir -p "$R$(dirname "$lib")"
    cp -L "$lib" "$R$lib"
  done
}
for exe in "$B/bin/ade-fw" "$B/bin/ade-sil" "$B/bin/obc-emu" "$(command -v candump)" "$(command -v cansend)" "$IPROUTE"; do
  [ -x "$exe" ] || { echo "vm: $exe missing (make all)" >&2; exit 1; }
  copy_bin "$exe"
done
mkdir -p "$R/lib64"
[ -e "$R/lib64/ld-linux-x86-64.so.2" ] || cp -L /lib64/ld-linux-x86-64.so.2 "$R/lib64/"

# The project files a run reads: rovers, the scenarios, the VM's test script.
mkdir -p "$R/ade/sil" "$R/ade/tests"
cp -r sil/rovers "$R/ade/sil/"
mkdir -p "$R/ade/sil/scenarios"
cp -r sil/scenarios/validation "$R/ade/sil/scenarios/"
cp -r tests/vcan "$R/ade/tests/"
cp sil/vm/init "$R/init"
chmod +x "$R/init"

(cd "$R" && find . | LC_ALL=C sort | cpio -o -H newc --quiet | gzip -1) >"$VM/initrd.gz"
echo "vm: image: kernel $kver, $(du -h "$VM/initrd.gz" | cut -f1) initramfs, modules: ${order[*]}"
