#!/usr/bin/env python3
"""sweep_pick.py DIR [--ref POINT] [--max-overshoot PCT] [--max-sse PCT] [--min-gain PCT]
[--names] — the sweep points a stated criterion admits from a sweep campaign's
DIR/sweep.csv (written by `ade-sil campaign`, sil/campaign/campaign_sweep_report.h),
best first.

Criterion (step response): among the points whose every episode settled (2 %
band), with an overshoot under --max-overshoot (default 5 %), a steady-state
error under --max-sse in magnitude (default 1 %) and, with --ref, a
steady-state current ripple no larger than that of the point --ref (the gains
in use: faster only where the motor current is no noisier), the shortest
settling time (the worst over its episodes) first; ties go to the lower
ripple. With --min-gain and an admissible --ref, a point ranks ahead of the
gains in use only if it settles at least that many per cent sooner (a change
must buy something); the rest are not listed.

This is the first half of the choice: sil/tools/ivbb_tune.py then runs the
ranked points through the IVBB fault campaign and M1-M4 and takes the first
that keeps every campaign verdict (README, "IVBB re-tuning").

Prints the ranking and the first point (or, with --names, only the ranked
point names, one a line); exit 1 when none is admissible, 2 on bad usage.
"""

from __future__ import annotations

import argparse
import csv
import sys
from dataclasses import dataclass
from pathlib import Path

INF = float("inf")


@dataclass(frozen=True)
class Point:
    """One sweep point's worst metrics over its episodes."""
    name: str
    settling_s: float
    ripple_a: float
    overshoot_pct: float
    sse_pct: float


def worst(rows: list[dict[str, str]], key: str, mag: bool = False) -> float:
    """The largest value of key over rows (in magnitude with mag); inf if one is missing."""
    vals = [abs(float(r[key])) if mag else float(r[key]) for r in rows if r[key] != ""]
    return max(vals) if len(vals) == len(rows) else INF


def load_points(sweep_dir: Path) -> dict[str, Point]:
    """The points of sweep_dir/sweep.csv, in file order."""
    with (sweep_dir / "sweep.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    by_class: dict[str, list[dict[str, str]]] = {}
    for r in rows:
        by_class.setdefault(r["class"], []).append(r)
    return {n: Point(n, worst(rs, "settling_s"), worst(rs, "ripple_a"), worst(rs, "overshoot_pct"),
                     worst(rs, "sse_pct", mag=True)) for n, rs in by_class.items()}


def admissible(p: Point, max_os: float, max_sse: float, max_ripple: float) -> bool:
    return p.overshoot_pct < max_os and p.sse_pct < max_sse and p.settling_s != INF \
        and p.ripple_a <= max_ripple


def rank(points: dict[str, Point], ref: str | None, max_os: float = 5.0, max_sse: float = 1.0,
         min_gain: float = 0.0) -> list[Point]:
    """The admissible points, best first (the module docstring's criterion)."""
    max_ripple = points[ref].ripple_a if ref else INF
    ranked = sorted((p for p in points.values() if admissible(p, max_os, max_sse, max_ripple)),
                    key=lambda p: (p.settling_s, p.ripple_a, p.name))
    if ref and min_gain > 0.0 and any(p.name == ref for p in ranked):
        bound = points[ref].settling_s * (1.0 - min_gain / 100.0)
        ranked = [p for p in ranked if p.settling_s <= bound] + [points[ref]]
    return ranked


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", type=Path)
    ap.add_argument("--max-overshoot", type=float, default=5.0)
    ap.add_argument("--max-sse", type=float, default=1.0)
    ap.add_argument("--min-gain", type=float, default=0.0,
                    help="per cent of settling time a point must save to rank ahead of an admissible --ref")
    ap.add_argument("--ref", help="the point (class name) of the gains in use")
    ap.add_argument("--names", action="store_true", help="print only the ranked point names")
    a = ap.parse_args(argv)
    points = load_points(a.dir)
    if a.ref is not None and a.ref not in points:
        print(f"sweep_pick.py: no point '{a.ref}' in {a.dir}/sweep.csv", file=sys.stderr)
        return 2
    ranked = rank(points, a.ref, a.max_overshoot, a.max_sse, a.min_gain)
    if a.names:
        print("\n".join(p.name for p in ranked))
        return 0 if ranked else 1
    ref = f", current ripple <= {points[a.ref].ripple_a:.4f} A ({a.ref})" if a.ref else ""
    gain = f", ahead of {a.ref} only if >= {a.min_gain} % sooner" if a.ref and a.min_gain > 0 else ""
    print(f"criterion: overshoot < {a.max_overshoot} %, |steady-state error| < {a.max_sse} %{ref}, "
          f"then the shortest settling time (2 %){gain}; {len(ranked)} of {len(points)} points ranked")
    for p in ranked[:10]:
        print(f"  {p.name:28s} settling {p.settling_s:.3f} s  overshoot {p.overshoot_pct:.2f} %  "
              f"sse {p.sse_pct:.2f} %  ripple {p.ripple_a:.4f} A")
    if not ranked:
        return 1
    print(f"chosen: {ranked[0].name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
