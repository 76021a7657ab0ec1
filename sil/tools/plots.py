#!/usr/bin/env python3
"""plots.py DIR — the PNG plots of one SIL run, after source figures 8.5–8.17.

Writes into DIR, always under the same names:
  steering.png     six steering angles [deg] vs time, references dashed (fig. 8.5)
  wheel_rates.png  six wheel rates [rad/s] vs time, references dashed (fig. 8.7)
  cm_xy_time.png   rover CM x and y [m] vs time, two panels (fig. 8.6 c–f)
  trajectory.png   xy path, equal axes, start/end marked, fitted circle if any (fig. 8.6 a–b)
  heading.png      heading [deg], unwrapped, vs time (fig. 8.11)
  currents.png     drive and steering motor currents [A] vs time

Reads signals.csv (columns by name) and, if present, summary.json (title,
fitted circle). Exit 0 when all six are written; on a missing or malformed
signals.csv one error line on stderr and exit 1.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any, Mapping

import matplotlib

matplotlib.use("Agg")  # headless: never look for a display

import numpy as np  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parent))
from sil_run import (  # noqa: E402
    SEQ_STATES,
    WHEELS,
    RunError,
    Signals,
    load_signals,
    load_summary,
    run_title,
    wheel_columns,
)

STEER = wheel_columns("steer_{}_rad")
STEER_REF = wheel_columns("steer_ref_{}_rad")
RATE = wheel_columns("rate_{}_radps")
RATE_REF = wheel_columns("rate_ref_{}_radps")
DRV_I = wheel_columns("drv_current_{}_a")
STR_I = wheel_columns("str_current_{}_a")
POSE = ["x_m", "y_m", "heading_rad", "cm_x_m", "cm_y_m"]

REQUIRED_COLUMNS = ["t_s", *POSE, *STEER, *STEER_REF, *RATE, *RATE_REF, *DRV_I, *STR_I]

# One fixed colour per wheel in every figure, so FL is the same colour everywhere.
WHEEL_COLOURS = dict(zip(WHEELS, ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b")))

FIG_SIZE_IN = (10.0, 6.0)
DPI = 110


def _new_figure(rows: int = 1, height_ratios: list[float] | None = None,
                sharex: bool = True) -> tuple[Figure, list[Axes]]:
    # Figure objects, not pyplot: no global state, nothing to close, no leaks
    # when a suite plots hundreds of runs in one process.
    fig = Figure(figsize=FIG_SIZE_IN, dpi=DPI, layout="constrained")
    axes = fig.subplots(rows, 1, sharex=sharex, squeeze=False,
                        gridspec_kw={"height_ratios": height_ratios} if height_ratios else None)
    return fig, [a for a in axes[:, 0]]


def _finish(ax: Axes, ylabel: str) -> None:
    ax.set_ylabel(ylabel)
    ax.grid(True, linewidth=0.4, alpha=0.6)


def _seq_panel(ax: Axes, t: np.ndarray, sig: Signals) -> None:
    """Sequencer state as a step trace: shows steer-first-then-drive at a glance."""
    state = sig["seq_state"]
    ax.step(t, state, where="post", color="0.25", linewidth=1.0)
    ax.set_yticks(list(SEQ_STATES), [SEQ_STATES[k] for k in SEQ_STATES], fontsize=7)
    ax.set_ylim(-0.5, max(SEQ_STATES) + 0.5)
    ax.grid(True, axis="x", linewidth=0.4, alpha=0.6)
    ax.set_ylabel("sequencer", fontsize=8)


def _wheel_figure(sig: Signals, title: str, actual: list[str], ref: list[str],
                  scale: float, ylabel: str) -> Figure:
    has_seq = "seq_state" in sig
    fig, axes = _new_figure(2 if has_seq else 1, [5.0, 1.2] if has_seq else None)
    t = sig["t_s"]
    ax = axes[0]
    for w, a_col, r_col in zip(WHEELS, actual, ref):
        c = WHEEL_COLOURS[w]
        ax.plot(t, sig[a_col] * scale, color=c, linewidth=1.2, label=w)
        ax.plot(t, sig[r_col] * scale, color=c, linewidth=1.0, linestyle="--", alpha=0.8)
    ax.plot([], [], color="0.3", linestyle="--", label="reference")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    _finish(ax, ylabel)
    ax.set_title(title)
    if has_seq:
        _seq_panel(axes[1], t, sig)
    axes[-1].set_xlabel("time [s]")
    return fig


def plot_steering(sig: Signals, title: str) -> Figure:
    return _wheel_figure(sig, f"{title}: wheel steering positions", STEER, STEER_REF,
                         float(np.degrees(1.0)), "steering angle [deg]")


def plot_wheel_rates(sig: Signals, title: str) -> Figure:
    return _wheel_figure(sig, f"{title}: wheel rotational velocities", RATE, RATE_REF,
                         1.0, "wheel rate [rad/s]")


def plot_cm_xy_time(sig: Signals, title: str) -> Figure:
    fig, (ax_x, ax_y) = _new_figure(2)
    t = sig["t_s"]
    ax_x.plot(t, sig["cm_x_m"], color="#1f77b4", linewidth=1.2)
    ax_y.plot(t, sig["cm_y_m"], color="#d62728", linewidth=1.2)
    _finish(ax_x, "CM x [m]")
    _finish(ax_y, "CM y [m]")
    ax_x.set_title(f"{title}: rover CM position")
    ax_y.set_xlabel("time [s]")
    return fig


def fitted_circle(summary: Mapping[str, Any]) -> tuple[float, float, float] | None:
    """(centre x, centre y, radius) in m when the run has a radius expectation
    and its metrics carry the fitted circle; otherwise None."""
    exps = summary.get("expectations") or []
    if not any(isinstance(e, dict) and e.get("kind") == "radius" for e in exps):
        return None
    metrics = summary.get("metrics") or {}
    try:
        cx, cy, r = (float(metrics[k]) for k in ("fit_center_x_m", "fit_center_y_m", "fit_radius_m"))
    except (KeyError, TypeError, ValueError):
        return None
    if not (np.isfinite(cx) and np.isfinite(cy) and np.isfinite(r)) or r <= 0.0:
        return None
    return cx, cy, r


def plot_trajectory(sig: Signals, title: str, circle: tuple[float, float, float] | None) -> Figure:
    fig = Figure(figsize=(10.0, 7.0), dpi=DPI, layout="constrained")
    ax = fig.subplots()
    x, y = sig["x_m"], sig["y_m"]
    ax.plot(x, y, color="#1f77b4", linewidth=1.4, label="rover origin (middle axle)")
    ax.plot(sig["cm_x_m"], sig["cm_y_m"], color="#ff7f0e", linewidth=1.0, alpha=0.8,
            label="rover CM")
    ax.plot(x[0], y[0], marker="o", color="#2ca02c", markersize=8, linestyle="none", label="start")
    ax.plot(x[-1], y[-1], marker="s", color="#d62728", markersize=8, linestyle="none", label="end")
    if circle is not None:
        cx, cy, r = circle
        a = np.linspace(0.0, 2.0 * np.pi, 361)
        ax.plot(cx + r * np.cos(a), cy + r * np.sin(a), color="0.3", linestyle="--", linewidth=1.0,
                label=f"fitted circle R = {r:.4g} m")
        ax.plot(cx, cy, marker="+", color="0.3", markersize=10, linestyle="none")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    _finish(ax, "y [m]")
    # Outside the axes: inside, it would hide the circle's centre or the path.
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.set_title(f"{title}: xy trajectory")
    return fig


def plot_heading(sig: Signals, title: str) -> Figure:
    fig, (ax,) = _new_figure(1)
    t = sig["t_s"]
    # NaN would poison unwrap's running correction; unwrap the finite samples only.
    h = sig["heading_rad"]
    deg = np.full_like(h, np.nan)
    ok = np.isfinite(h)
    deg[ok] = np.degrees(np.unwrap(h[ok]))
    ax.plot(t, deg, color="#1f77b4", linewidth=1.2)
    change = float(deg[ok][-1] - deg[ok][0]) if np.any(ok) else float("nan")
    ax.set_title(f"{title}: rover heading (change {change:.1f}°)")
    _finish(ax, "heading [deg]")
    ax.set_xlabel("time [s]")
    return fig


def plot_currents(sig: Signals, title: str) -> Figure:
    fig, (ax_d, ax_s) = _new_figure(2)
    t = sig["t_s"]
    for w, d_col, s_col in zip(WHEELS, DRV_I, STR_I):
        ax_d.plot(t, sig[d_col], color=WHEEL_COLOURS[w], linewidth=1.0, label=w)
        ax_s.plot(t, sig[s_col], color=WHEEL_COLOURS[w], linewidth=1.0, label=w)
    _finish(ax_d, "drive current [A]")
    _finish(ax_s, "steering current [A]")
    ax_d.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    ax_d.set_title(f"{title}: motor currents")
    ax_s.set_xlabel("time [s]")
    return fig


SOIL_PLOT = "soil.png"  # issue 16: only for runs on soil (signals.csv has the soil columns)


def plot_soil(sig: Signals, title: str) -> Figure:
    """Slip and sinkage of every wheel (the soil columns of signals.csv)."""
    fig, (ax_s, ax_z) = _new_figure(2)
    t = sig["t_s"]
    for w in WHEELS:
        ax_s.plot(t, sig[f"slip_{w}"], color=WHEEL_COLOURS[w], linewidth=1.0, label=w)
        ax_z.plot(t, 1e3 * sig[f"sinkage_{w}_m"], color=WHEEL_COLOURS[w], linewidth=1.0, label=w)
    _finish(ax_s, "slip [-]")
    _finish(ax_z, "sinkage [mm]")
    ax_s.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    ax_s.set_title(f"{title}: slip and sinkage per wheel")
    ax_z.set_xlabel("time [s]")
    return fig


def _summary_or_empty(run_dir: Path) -> dict[str, Any]:
    # The plots need only signals.csv; a broken summary costs the title and
    # the fitted circle, not the plots.
    if not (run_dir / "summary.json").is_file():
        return {}
    try:
        return load_summary(run_dir)
    except RunError as e:
        print(f"plots: warning: {e}", file=sys.stderr)
        return {}


def make_plots(run_dir: Path | str) -> list[Path]:
    """Writes the six PNGs into run_dir and returns their paths (in PLOT_FILES order),
    and soil.png after them for a run on soil.
    Raises RunError if signals.csv is missing or malformed."""
    run_dir = Path(run_dir)
    sig = load_signals(run_dir, REQUIRED_COLUMNS)
    summary = _summary_or_empty(run_dir)
    title = run_title(summary, run_dir)
    figures = (
        ("steering.png", plot_steering(sig, title)),
        ("wheel_rates.png", plot_wheel_rates(sig, title)),
        ("cm_xy_time.png", plot_cm_xy_time(sig, title)),
        ("trajectory.png", plot_trajectory(sig, title, fitted_circle(summary))),
        ("heading.png", plot_heading(sig, title)),
        ("currents.png", plot_currents(sig, title)),
    )
    if f"slip_{WHEELS[0]}" in sig:
        figures += ((SOIL_PLOT, plot_soil(sig, title)),)
    written = []
    for name, fig in figures:
        out = run_dir / name
        # No date in the metadata, so the same run gives the same bytes.
        fig.savefig(out, dpi=DPI, metadata={"Software": None})
        written.append(out)
    return written


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="PNG plots of one SIL run folder.")
    ap.add_argument("run_dir", metavar="DIR", type=Path, help="run folder with signals.csv")
    args = ap.parse_args(argv)
    try:
        written = make_plots(args.run_dir)
    except RunError as e:
        print(f"plots: error: {e}", file=sys.stderr)
        return 1
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
