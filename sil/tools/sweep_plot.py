#!/usr/bin/env python3
"""sweep_plot.py DIR — the family of step responses of a sweep campaign, after
source figures 6.8–6.11 (one curve per swept value, the reference dashed).

Reads DIR/sweep.csv and DIR/sweep_traces.csv (written by `ade-sil campaign`,
sil/campaign/campaign_sweep_report.h) and writes into DIR:
  sweep.png  the axis response (wheel rate or steering angle) vs time, one line
             per sweep point (class), and the motor current below it
  sweep.md   the metrics table (one row per episode) in Markdown
With several manoeuvres or seeds, the first seed of each manoeuvre is drawn.
Exit 0 when both are written; a missing or malformed input: one line on
stderr and exit 1.
"""

from __future__ import annotations

import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: never look for a display

from matplotlib.figure import Figure  # noqa: E402

FIG_SIZE_IN = (10.0, 7.0)
DPI = 110
METRICS = [("rise_s", "rise 10–90 % [s]"), ("overshoot_pct", "overshoot [%]"),
           ("settling_s", "settling 2 % [s]"), ("sse_pct", "steady-state error [%]"),
           ("peak_current_a", "peak current [A]"), ("ripple_a", "current ripple [A]")]


def _read(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def _traces(rows: list[dict[str, str]]) -> tuple[str, dict[tuple[str, str, str], tuple[list[float], ...]]]:
    """The response column's name and per (class, manoeuvre, seed) the t, y and current lists."""
    if not rows:
        raise ValueError("sweep_traces.csv has no samples")
    ycol = "angle_rad" if "angle_rad" in rows[0] else "rate_radps"
    out: dict[tuple[str, str, str], tuple[list[float], ...]] = {}
    for r in rows:
        t, y, i = out.setdefault((r["class"], r["manoeuvre"], r["seed"]), ([], [], []))
        t.append(float(r["t_s"]))
        y.append(float(r[ycol]))
        i.append(float(r["current_a"]))
    return ycol, out


def plot(run_dir: Path, metrics: list[dict[str, str]], ycol: str,
         traces: dict[tuple[str, str, str], tuple[list[float], ...]]) -> Path:
    fig = Figure(figsize=FIG_SIZE_IN, dpi=DPI, layout="constrained")
    ax, ax_i = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [3, 1.4]})
    first_seed: dict[str, str] = {}
    for m in metrics:
        first_seed.setdefault(m["manoeuvre"], m["seed"])
    drawn_ref = set()
    for m in metrics:
        key = (m["class"], m["manoeuvre"], m["seed"])
        if m["seed"] != first_seed[m["manoeuvre"]] or key not in traces:
            continue
        t, y, i = traces[key]
        label = m["class"] if len(first_seed) == 1 else f'{m["class"]} ({m["manoeuvre"]})'
        ax.plot(t, y, linewidth=1.1, label=label)
        ax_i.plot(t, i, linewidth=0.9)
        if m["step_t_s"] and m["manoeuvre"] not in drawn_ref:
            drawn_ref.add(m["manoeuvre"])
            ts, y0, y1 = float(m["step_t_s"]), float(m["step_from"]), float(m["step_to"])
            ax.plot([t[0], ts, ts, t[-1]], [y0, y0, y1, y1], "k--", linewidth=0.9, label="reference")
    axis = metrics[0]["axis"] if metrics else "?"
    ax.set_title(f"Step response of {axis}, one curve per sweep point")
    ax.set_ylabel("steering angle [rad]" if ycol == "angle_rad" else "wheel rate [rad/s]")
    ax_i.set_ylabel("motor current [A]")
    ax_i.set_xlabel("time [s]")
    for a in (ax, ax_i):
        a.grid(True, linewidth=0.4, alpha=0.6)
    ax.legend(loc="best", fontsize="small")
    out = run_dir / "sweep.png"
    fig.savefig(out)
    return out


def _cell(text: str) -> str:
    if text == "":
        return "—"
    v = float(text)
    return "—" if math.isnan(v) else f"{v:.3g}"


def table(run_dir: Path, metrics: list[dict[str, str]]) -> Path:
    lines = ["| point | manoeuvre | seed | " + " | ".join(h for _, h in METRICS) + " |",
             "|---|---|---|" + "---|" * len(METRICS)]
    for m in metrics:
        cells = " | ".join(_cell(m[k]) for k, _ in METRICS)
        lines.append(f'| {m["class"]} | {m["manoeuvre"]} | {m["seed"]} | {cells} |')
    out = run_dir / "sweep.md"
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return out


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: sweep_plot.py DIR", file=sys.stderr)
        return 1
    run_dir = Path(args[0])
    try:
        metrics = _read(run_dir / "sweep.csv")
        ycol, traces = _traces(_read(run_dir / "sweep_traces.csv"))
        plot(run_dir, metrics, ycol, traces)
        table(run_dir, metrics)
    except (OSError, KeyError, ValueError) as e:
        print(f"sweep_plot.py: {run_dir}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
