#!/usr/bin/env bash
# bench.sh [bench.py options] — `make bench`: every benchmark figure, one
# table on stdout and bench/results.json. Not a test (never in `make test`):
# the figures depend on the machine and its load. See bench/README.md.
set -euo pipefail
cd "$(dirname "$0")/.." || exit 2
PY=${PY:-.venv/bin/python}
[ -x "$PY" ] || PY=python3
export B=${B:-build} ADE_SIL_ROOT=${ADE_SIL_ROOT:-$PWD}
exec "$PY" scripts/bench.py "$@"
