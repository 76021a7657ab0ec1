#!/usr/bin/env bash
# Builds the plant's physics engine, ODE 0.16.2, from the distribution's own
# source package into .deps/ode (a static library and its headers), for the
# single-threaded lockstep loop:
#   --disable-asserts         no debug checks inside the solver (dNODEBUG)
#   --disable-threading-intf  no job lists and atomics around each solver stage
#   -O3 -fno-math-errno       sqrt inlined; no -ffast-math, no -march: the
#                             results stay bit-identical to the packaged libode
#                             (compared when it was introduced: the logs of
#                             M1-M4, the height field, the step climb and the
#                             side slope, byte for byte)
# The packaged libode (Debian's libode-dev: asserts on, threading interface on,
# a shared library) stays installed as the fallback: if the source cannot be
# fetched or built, this script says why and exits 0, and the Makefile links
# the packaged one (the plant is then about 12 % slower, with the same results).
#
# The source comes through apt ("apt-get source", deb-src entries derived from
# the machine's own apt sources, in a private apt state directory, so the
# system's apt configuration is not changed), and its upstream tarball is
# checked against the pinned SHA-256 below.
#
# Idempotent: a second run finds .deps/ode/.stamp and does nothing.
set -euo pipefail
cd "$(dirname "$0")/.."

ODE_VERSION=0.16.2
ODE_ORIG_SHA256=b26aebdcb015e2d89720ef48e0cb2e8a3ca77915f89d853893e7cc861f810f22
ODE_CONFIGURE=(--enable-double-precision --disable-threading-intf --disable-asserts
               --disable-shared --enable-static --enable-libccd --with-libccd=internal
               --with-drawstuff=none --disable-demos)
ODE_FLAGS="-O3 -fno-math-errno -fPIE"

PREFIX="$PWD/.deps/ode"
STAMP="$PREFIX/.stamp"
WANT="ode $ODE_VERSION $ODE_ORIG_SHA256 ${ODE_CONFIGURE[*]} $ODE_FLAGS"

if [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$WANT" ] && [ -f "$PREFIX/lib/libode.a" ]; then
  exit 0
fi

fallback() {
  echo "deps: ODE $ODE_VERSION not built from source ($1); the plant links the packaged libode" >&2
  rm -rf "$PREFIX"
  exit 0
}

work=$(mktemp -d "${TMPDIR:-/tmp}/ade-sil-ode.XXXXXX")
trap 'rm -rf "$work"' EXIT
log="$work/build.log"

# A private apt: the machine's own source entries, as deb-src.
mkdir -p "$work/apt/sources.list.d" "$work/apt/lists/partial" "$work/apt/cache/archives/partial" "$work/src"
: > "$work/apt/sources.list"
if [ -f /etc/apt/sources.list ]; then
  sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' /etc/apt/sources.list >> "$work/apt/sources.list"
fi
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  sed 's/^Types:.*/Types: deb-src/' "$f" > "$work/apt/sources.list.d/$(basename "$f")"
done
for f in /etc/apt/sources.list.d/*.list; do
  [ -f "$f" ] || continue
  sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' "$f" > "$work/apt/sources.list.d/$(basename "$f")"
done
APT=(apt-get -q -o "Dir::Etc::SourceList=$work/apt/sources.list"
     -o "Dir::Etc::SourceParts=$work/apt/sources.list.d"
     -o "Dir::State::Lists=$work/apt/lists" -o "Dir::Cache=$work/apt/cache"
     -o "APT::Sandbox::User=root")

echo "deps: building ODE $ODE_VERSION from its source package into .deps/ode (a minute or two, once)"
"${APT[@]}" update > "$log" 2>&1 || fallback "apt-get update of the source index failed, see: $(tail -1 "$log")"
(cd "$work/src" && "${APT[@]}" source --download-only "ode" >> "$log" 2>&1) \
  || fallback "apt-get source ode failed: $(tail -1 "$log")"
orig="$work/src/ode_${ODE_VERSION}.orig.tar.gz"
[ -f "$orig" ] || fallback "the source package is not ODE $ODE_VERSION: $(ls "$work/src" | tr '\n' ' ')"
echo "$ODE_ORIG_SHA256  $orig" | sha256sum -c --quiet - >> "$log" 2>&1 \
  || fallback "ode_${ODE_VERSION}.orig.tar.gz does not match the pinned SHA-256"

tar -xzf "$orig" -C "$work/src"
cd "$work/src/ode-$ODE_VERSION"
./configure --prefix="$PREFIX" "${ODE_CONFIGURE[@]}" CFLAGS="$ODE_FLAGS" CXXFLAGS="$ODE_FLAGS" \
  >> "$log" 2>&1 || fallback "configure failed: $(tail -1 "$log")"
make -j"$(nproc)" >> "$log" 2>&1 || fallback "make failed: $(tail -1 "$log")"
rm -rf "$PREFIX"
make install >> "$log" 2>&1 || fallback "make install failed: $(tail -1 "$log")"
echo "$WANT" > "$STAMP"
echo "deps: ODE $ODE_VERSION built into .deps/ode ($(du -sh "$PREFIX/lib/libode.a" | cut -f1) static library)"
