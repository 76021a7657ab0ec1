#!/usr/bin/env bash
# candb_check.sh — regenerates the DBC C code and fails on any difference from
# the committed can_db/generated/, then checks the flight-bus worst-case load.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scripts/candb_regen.sh "$tmp"
if ! diff -ru can_db/generated "$tmp" >"$tmp.diff" 2>&1; then
  echo "candb-check: can_db/generated/ differs from what cantools generates from the DBC files:"
  head -40 "$tmp.diff"
  echo "candb-check: run 'make candb' and commit the result"
  rm -f "$tmp.diff"; exit 1
fi
rm -f "$tmp.diff"
.venv/bin/python scripts/busload.py --max-percent 30 can_db/flight.dbc
echo "candb-check: generated code matches the DBC files"
