#!/usr/bin/env bash
# test_summary.sh RESULTS — adds up every stage's counts and prints the closing
# line "N passed, N failed". Exit 1 if anything failed or nothing ran.
set -uo pipefail
f=$1
if [ ! -s "$f" ]; then echo "tests: no test ran"; echo "0 passed, 1 failed"; exit 1; fi
awk -F'\t' '
  { p[$1]+=$3; q[$1]+=$4; P+=$3; Q+=$4; if ($4>0) bad[$1"/"$2]=1 }
  END {
    print ""; print "suite        passed  failed"
    for (s in p) printf "%-12s %6d  %6d\n", s, p[s], q[s]
    for (b in bad) print "failed: " b
    printf "%d passed, %d failed\n", P, Q
    exit (Q>0 || P==0)
  }' "$f"
