#!/usr/bin/env bash
# make_deb.sh OUT VERSION — the Debian package of ade-sil from OUT/debian/ade-sil,
# a staged `make install DESTDIR=OUT/debian/ade-sil PREFIX=/usr` (mk/install.mk:
# make deb), into OUT. The folders are debhelper's: OUT/debian/control, the
# package's tree in OUT/debian/ade-sil.
#
# With the distribution's own tools: dpkg-shlibdeps declares the libraries the
# programs link (libyaml-0-2, libssl3 or libode8 when linked, libc6, ...),
# dpkg-deb builds the archive under fakeroot (every file owned by root).
# Adds what Debian policy asks of every package: stripped programs, the
# copyright and changelog under /usr/share/doc/ade-sil, md5sums. Prints the
# path of the .deb.
set -euo pipefail
out=$1 version=$2
root=$out/debian/ade-sil
[ -d "$root/usr/bin" ] || { echo "make_deb: $root holds no usr/bin (run make install first)" >&2; exit 2; }
[ -n "$version" ] || { echo "make_deb: no version" >&2; exit 2; }
top=$(cd "$(dirname "$0")/.." && pwd)
root=$(cd "$root" && pwd)
out=$(cd "$out" && pwd)
arch=$(dpkg --print-architecture)
deb="$out/ade-sil_${version}_${arch}.deb"
# The maintainer of the package: DEB_MAINTAINER, else the author of the checkout's last commit.
maint=${DEB_MAINTAINER:-$(git -C "$top" log -1 --format='%an <%ae>' 2>/dev/null || true)}
[ -n "$maint" ] || { echo "make_deb: set DEB_MAINTAINER='Name <address>'" >&2; exit 2; }
# The date of the changelog entry: the last commit's, so that a rebuild gives the same text.
when=$(git -C "$top" log -1 --format='%cD' 2>/dev/null || date -R)

# Programs stripped as dh_strip does (the debug symbols stay in the build tree).
for p in "$root"/usr/bin/*; do
  strip --remove-section=.comment --remove-section=.note --strip-unneeded "$p"
done

# Manual pages compressed, as Debian policy asks.
for m in "$root"/usr/share/man/man1/*.1; do
  [ -f "$m" ] && gzip -9nf "$m"
done

doc="$root/usr/share/doc/ade-sil"
install -d -m 755 "$doc"
cat >"$doc/copyright" <<EOF
ade-sil: ADE firmware, locomotion control, ODE rover plant and SIL harness.

Files: *
Copyright: 2026 the ade-sil authors
License: not yet stated by the authors; the source tree says under which
 terms it may be used. The numbers it reproduces are cited from their sources
 in /usr/share/ade-sil (rovers/, soils.yaml) and in the source tree's docs.
EOF
chmod 644 "$doc/copyright"
cat >"$out/debian/changelog" <<EOF
ade-sil ($version) unstable; urgency=medium

  * Package of ade-sil $version: ade-sil, obc-emu and ade-fw in /usr/bin,
    the rover files, soils, DBCs, shipped scenarios, campaigns, scripts and
    Python tools in /usr/share/ade-sil.

 -- $maint  $when
EOF
gzip -9n <"$out/debian/changelog" >"$doc/changelog.gz"
chmod 644 "$doc/changelog.gz"

# dpkg-shlibdeps reads debian/control of its current folder (a minimal one) and
# knows a package's tree by its DEBIAN folder.
install -d -m 755 "$root/DEBIAN"
printf 'Source: ade-sil\n\nPackage: ade-sil\nArchitecture: any\n' >"$out/debian/control"
shlibs=$(cd "$out" && dpkg-shlibdeps -O $(for p in debian/ade-sil/usr/bin/*; do printf -- '-e%s ' "$p"; done) |
         sed -n 's/^shlibs:Depends=//p')
[ -n "$shlibs" ] || { echo "make_deb: dpkg-shlibdeps found no libraries" >&2; exit 1; }

# The PIL image is Cortex-M4F code for qemu-system-arm, the same on every host,
# so it is package data; lintian takes any ELF in /usr/share for a host binary.
if [ -f "$root/usr/share/ade-sil/pil/ade_pil.elf" ]; then
  install -d -m 755 "$root/usr/share/lintian/overrides"
  cat >"$root/usr/share/lintian/overrides/ade-sil" <<'OVR'
# Cortex-M4F firmware image run by qemu-system-arm (--ade pil), not a host program.
ade-sil: arch-dependent-file-in-usr-share [usr/share/ade-sil/pil/ade_pil.elf]
ade-sil: binary-from-other-architecture [usr/share/ade-sil/pil/ade_pil.elf]
ade-sil: unstripped-binary-or-object [usr/share/ade-sil/pil/ade_pil.elf]
ade-sil: statically-linked-binary [usr/share/ade-sil/pil/ade_pil.elf]
OVR
  chmod 644 "$root/usr/share/lintian/overrides/ade-sil"
fi

size=$(du -sk --exclude=DEBIAN "$root" | cut -f1)
cat >"$root/DEBIAN/control" <<EOF
Package: ade-sil
Version: $version
Architecture: $arch
Maintainer: $maint
Installed-Size: $size
Depends: $shlibs, python3
Recommends: python3-numpy, python3-matplotlib, qemu-system-arm, libode8
Section: science
Priority: optional
Description: software-in-the-loop simulator of an ExoMars-class rover
 Runs the flight-style ADE locomotion firmware, unmodified, against an ODE
 multibody rover plant over two simulated CAN buses in deterministic lockstep,
 with an OBC emulator that plays CAN command scripts, and checks each
 scenario's expectations. Includes ade-sil (scenarios, suites, campaigns),
 obc-emu (the OBC emulator) and ade-fw (one ADE on SocketCAN), with the rover
 files, DBCs and shipped scenarios. The HTML report and plots need python3
 with numpy and matplotlib; --ade pil runs the packaged Cortex-M4F image
 under qemu-system-arm; the FMUs load the system's libode.
EOF
(cd "$root" && find usr -type f -print0 | sort -z | xargs -0 md5sum) >"$root/DEBIAN/md5sums"
chmod 644 "$root/DEBIAN/control" "$root/DEBIAN/md5sums"

rm -f "$deb"
fakeroot dpkg-deb -Zxz --build "$root" "$deb" >/dev/null
echo "$deb"
