#!/usr/bin/env python3
"""sweep_pick.py DIR [--ref POINT] [--max-overshoot PCT] [--max-sse PCT] — the
sweep point a stated criterion chooses from a sweep campaign's DIR/sweep.csv
(written by `ade-sil campaign`, sil/campaign/campaign_sweep_report.h).

Criterion: among the points whose every episode settled (2 % band), with an
overshoot under --max-overshoot (default 5 %), a steady-state error under
--max-sse in magnitude (default 1 %) and, with --ref, a steady-state current
ripple no larger than that of the point --ref (the gains in use: faster only
where the motor current is no noisier), the one with the shortest settling
time (the worst over its episodes); ties go to the lower ripple. Prints the
ranking of the admissible points and the choice; exit 1 when none is admissible.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path


def worst(rows: list[dict[str, str]], key: str) -> float:
    vals = [float(r[key]) for r in rows if r[key] != ""]
    return max(vals) if len(vals) == len(rows) else float("inf")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", type=Path)
    ap.add_argument("--max-overshoot", type=float, default=5.0)
    ap.add_argument("--max-sse", type=float, default=1.0)
    ap.add_argument("--ref", help="the point (class name) whose current ripple bounds the others'")
    a = ap.parse_args(argv)
    with (a.dir / "sweep.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    points: dict[str, list[dict[str, str]]] = {}
    for r in rows:
        points.setdefault(r["class"], []).append(r)
    if a.ref is not None and a.ref not in points:
        print(f"sweep_pick.py: no point '{a.ref}' in {a.dir}/sweep.csv", file=sys.stderr)
        return 2
    max_ripple = worst(points[a.ref], "ripple_a") if a.ref else float("inf")
    ranked = []
    for name, rs in points.items():
        os_, st, rip = worst(rs, "overshoot_pct"), worst(rs, "settling_s"), worst(rs, "ripple_a")
        sse = max(abs(float(r["sse_pct"])) if r["sse_pct"] else float("inf") for r in rs)
        if os_ < a.max_overshoot and sse < a.max_sse and st != float("inf") and rip <= max_ripple:
            ranked.append((st, rip, name, os_, sse))
    ranked.sort()
    ref = f", current ripple <= {max_ripple:.4f} A ({a.ref})" if a.ref else ""
    print(f"criterion: overshoot < {a.max_overshoot} %, |steady-state error| < {a.max_sse} %{ref}, "
          f"then the shortest settling time (2 %); {len(ranked)} of {len(points)} points admissible")
    for st, rip, name, os_, sse in ranked[:10]:
        print(f"  {name:28s} settling {st:.3f} s  overshoot {os_:.2f} %  sse {sse:.2f} %  ripple {rip:.4f} A")
    if not ranked:
        return 1
    print(f"chosen: {ranked[0][2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
