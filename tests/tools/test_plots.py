"""plots.py: six PNGs per run folder, headless, deterministic, fast."""

import subprocess
import sys

import numpy as np
import pytest

import plots
import synth
from sil_run import PLOT_FILES, load_signals

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
PLOTS_PY = plots.__file__


def run_cli(*args):
    return subprocess.run([sys.executable, PLOTS_PY, *map(str, args)], capture_output=True,
                          text=True, timeout=120)


def test_every_plot_is_written_as_a_non_empty_png(plotted_run_master):
    for name in PLOT_FILES:
        p = plotted_run_master / name
        data = p.read_bytes()
        assert data.startswith(PNG_MAGIC), p.name
        assert len(data) > 10_000, p.name  # a blank canvas compresses to far less


def test_same_run_gives_byte_identical_plots(plotted_run_master, tmp_path):
    again = synth.make_run(tmp_path / "again")
    written = plots.make_plots(again)
    assert [p.name for p in written] == list(PLOT_FILES)
    for name in PLOT_FILES:
        assert (again / name).read_bytes() == (plotted_run_master / name).read_bytes(), name


def test_plots_need_no_summary(tmp_path):
    synth.write_signals(tmp_path)
    assert all(p.stat().st_size > 0 for p in plots.make_plots(tmp_path))


def test_a_broken_summary_costs_only_title_and_circle_with_a_warning(tmp_path, capsys):
    (tmp_path / "summary.json").write_text("{not json")
    assert plots._summary_or_empty(tmp_path) == {}
    assert "warning" in capsys.readouterr().err
    synth.write_summary(tmp_path)
    assert plots._summary_or_empty(tmp_path)["name"] == "M1 Ackermann"


def test_cli_exits_0_and_lists_the_files(tmp_path):
    synth.make_run(tmp_path)
    r = run_cli(tmp_path)
    assert r.returncode == 0, r.stderr
    assert [line.rsplit("/", 1)[-1] for line in r.stdout.split()] == list(PLOT_FILES)


@pytest.mark.parametrize("content", [None, "", "t_s,x_m\n0,1\n", "garbage\n1,2,3\n"])
def test_cli_prints_one_error_line_and_exits_1_on_missing_or_malformed_csv(tmp_path, content):
    if content is not None:
        (tmp_path / "signals.csv").write_text(content)
    r = run_cli(tmp_path)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("plots: error:") and "signals.csv" in lines[0]
    assert not list(tmp_path.glob("*.png"))


def test_fitted_circle_needs_a_radius_expectation_and_the_fit_metrics():
    doc = synth.summary(value=1.02)
    assert plots.fitted_circle(doc) == (0.0, -1.0, 1.02)
    no_radius = dict(doc, expectations=[e for e in doc["expectations"] if e["kind"] != "radius"])
    assert plots.fitted_circle(no_radius) is None
    no_fit = dict(doc, metrics={"distance_m": 1.0})
    assert plots.fitted_circle(no_fit) is None
    bad_fit = dict(doc, metrics=dict(doc["metrics"], fit_radius_m="n/a"))
    assert plots.fitted_circle(bad_fit) is None
    negative = dict(doc, metrics=dict(doc["metrics"], fit_radius_m=-1.0))
    assert plots.fitted_circle(negative) is None
    assert plots.fitted_circle({}) is None


def test_trajectory_draws_the_fitted_circle_at_its_radius(tmp_path):
    synth.write_signals(tmp_path)
    sig = load_signals(tmp_path, plots.REQUIRED_COLUMNS)
    fig = plots.plot_trajectory(sig, "t", (0.5, -1.0, 2.0))
    (ax,) = fig.axes
    circle = [ln for ln in ax.lines if ln.get_label().startswith("fitted circle")]
    assert len(circle) == 1
    r = np.hypot(circle[0].get_xdata() - 0.5, circle[0].get_ydata() + 1.0)
    np.testing.assert_allclose(r, 2.0)
    assert ax.get_aspect() == 1.0
    without = plots.plot_trajectory(sig, "t", None)
    assert not [ln for ln in without.axes[0].lines if "circle" in ln.get_label()]


def test_heading_is_unwrapped_past_plus_minus_180_degrees(tmp_path):
    cols = synth.signal_columns(duration_s=300.0, rate_hz=10.0, steer_time_s=1.0)
    synth.write_signals(tmp_path, cols)
    sig = load_signals(tmp_path, plots.REQUIRED_COLUMNS)
    fig = plots.plot_heading(sig, "t")
    y = fig.axes[0].lines[0].get_ydata()
    assert y.min() < -360.0  # wrapped data never leaves [-180, 180]
    assert np.all(np.diff(y) <= 1e-6)  # clockwise turn: heading only decreases
    assert "change -" in fig.axes[0].get_title()


def test_steering_plot_has_six_wheels_and_six_dashed_references(tmp_path):
    synth.write_signals(tmp_path)
    sig = load_signals(tmp_path, plots.REQUIRED_COLUMNS)
    fig = plots.plot_steering(sig, "t")
    main_ax = fig.axes[0]
    solid = [ln for ln in main_ax.lines if ln.get_linestyle() == "-" and len(ln.get_xdata())]
    dashed = [ln for ln in main_ax.lines if ln.get_linestyle() == "--" and len(ln.get_xdata())]
    assert len(solid) == 6 and len(dashed) == 6
    # The reference of FR is -60.27 deg in the synthetic run: degrees, not radians.
    assert min(ln.get_ydata().min() for ln in dashed) == pytest.approx(-60.27, abs=1e-3)
    assert len(fig.axes) == 2  # seq_state panel


def test_plots_of_a_300_s_run_at_100_hz_are_all_written(tmp_path):
    # A long, densely sampled run: every plot is still made (no time bound here:
    # wall-clock limits in tests fail on a loaded machine; speed is for make bench).
    cols = synth.signal_columns(duration_s=300.0, rate_hz=100.0)
    names = synth.column_names()
    np.savetxt(tmp_path / "signals.csv", np.column_stack([cols[n] for n in names]),
               delimiter=",", header=",".join(names), comments="", fmt="%.6f")
    synth.write_summary(tmp_path)
    written = plots.make_plots(tmp_path)
    assert len(load_signals(tmp_path)) == 30_000
    assert [p.name for p in written] == ["steering.png", "wheel_rates.png", "cm_xy_time.png",
                                         "trajectory.png", "heading.png", "currents.png"]
    assert all(p.stat().st_size > 10_000 for p in written)
