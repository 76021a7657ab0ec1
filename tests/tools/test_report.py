"""report.py: one self-contained, escaped HTML page per run."""

import re
import subprocess
import sys

import report
import synth
from sil_run import PLOT_FILES


def run_cli(*args):
    return subprocess.run([sys.executable, report.__file__, *map(str, args)],
                          capture_output=True, text=True, timeout=120)


def test_page_has_the_expectation_rows_metrics_and_all_plots(plotted_run):
    out, err = report.write_report(plotted_run)
    assert err is None
    page = out.read_text(encoding="utf-8")
    assert out.name == "report.html"
    assert "<title>M1 Ackermann" in page
    assert "sil/scenarios/ivbb_m1_ackermann.yaml" in page
    row = re.search(r"<tr[^>]*><td>trajectory radius</td>(.*?)</tr>", page)
    assert row is not None
    cells = re.findall(r"<td[^>]*>(.*?)</td>", row.group(1))
    assert cells[:6] == ["1.003", "1", "0.02", "m", "60–200 s", "pass"]
    assert "seed rover: trajectory diameter equal" in cells[6]
    assert "<td>heading change</td>" in page
    assert "<td>flight_bus_load_percent</td>" in page
    for name in PLOT_FILES:
        assert f'<img src="{name}"' in page
    assert 'class="banner pass"' in page
    for key in ("ade_sil", "ode", "flight_dbc"):
        assert f"<td>{key}</td>" in page


def test_page_is_self_contained_relative_and_script_free(plotted_run):
    out, _ = report.write_report(plotted_run)
    page = out.read_text(encoding="utf-8")
    assert "<script" not in page.lower()
    for target in re.findall(r'(?:src|href)="([^"]*)"', page):
        assert "/" not in target and ":" not in target, target
        assert (plotted_run / target).is_file(), target


def test_text_from_the_run_is_escaped(plotted_run):
    doc = synth.summary()
    doc["name"] = "<script>alert(1)</script>"
    doc["events"] = [{"t_s": 1.0, "what": "A&B", "why": "\"quoted\" <why>"}]
    doc["expectations"][0]["reference"]["seed_rover"] = "<b>bold</b>"
    synth.write_summary(plotted_run, doc)
    out, _ = report.write_report(plotted_run)
    page = out.read_text(encoding="utf-8")
    assert "<script>" not in page
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in page
    assert "A&amp;B" in page and "&quot;quoted&quot; &lt;why&gt;" in page
    assert "&lt;b&gt;bold&lt;/b&gt;" in page


def test_failed_run_gets_a_fail_banner_and_marked_row(plotted_run):
    synth.write_summary(plotted_run, synth.summary(value=1.2, passed=False))
    page = report.write_report(plotted_run)[0].read_text(encoding="utf-8")
    assert 'class="banner fail"' in page and "1 of 2 expectation(s) failed" in page
    assert '<tr class="fail"><td>trajectory radius</td>' in page


def test_run_without_verdict_says_so(plotted_run):
    synth.write_summary(plotted_run, {"name": "bare"})
    page = report.write_report(plotted_run)[0].read_text(encoding="utf-8")
    assert 'class="banner unknown"' in page
    assert "No expectations in this run." in page and "No events." in page


def test_long_event_lists_are_folded_short_ones_are_not(plotted_run):
    short = report.events_section(synth.summary(n_events=report.EVENTS_FOLD_AT))
    long = report.events_section(synth.summary(n_events=report.EVENTS_FOLD_AT + 1))
    assert "<details>" not in short and short.count("<tr>") == report.EVENTS_FOLD_AT + 1
    assert long.startswith("<details><summary>21 events")
    assert long.count("<tr>") == report.EVENTS_FOLD_AT + 2


def test_unknown_reference_keys_are_shown_not_dropped():
    html_text = report._references({"truth": 1.0, "paper_fig": "8.11b"})
    assert html_text == "truth: 1<br>paper_fig: 8.11b"
    assert report._references("plain words") == "plain words"
    assert report._references(None) == "—"
    assert report._references({}) == "—"


def test_missing_plots_are_made_first(tmp_path):
    synth.make_run(tmp_path)
    out, err = report.write_report(tmp_path)
    assert err is None
    for name in PLOT_FILES:
        assert (tmp_path / name).stat().st_size > 0


def test_cli_without_summary_writes_nothing_and_exits_1(tmp_path):
    synth.write_signals(tmp_path)
    r = run_cli(tmp_path)
    assert r.returncode == 1
    assert r.stderr.strip().startswith("report: error:") and "summary.json" in r.stderr
    assert not (tmp_path / "report.html").exists()


def test_cli_with_unplottable_run_still_writes_the_page_and_exits_1(tmp_path):
    synth.write_summary(tmp_path)
    r = run_cli(tmp_path)
    assert r.returncode == 1
    page = (tmp_path / "report.html").read_text(encoding="utf-8")
    assert "Plots could not be made" in page and "signals.csv: not found" in page
    assert "<td>trajectory radius</td>" in page


def test_cli_exits_0_and_prints_the_page_path(plotted_run):
    r = run_cli(plotted_run)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().endswith("report.html")


def harness_style_summary():
    """The shape the C harness writes today: bound expectations, nested
    metrics, events with source/detail, references as text."""
    doc = synth.summary()
    doc["status"] = "fail"
    doc["pass"] = False
    doc["expectations"].append({"name": "flight-bus load", "kind": "flight_bus_load",
                                "value": 12.0, "max": 30, "unit": "%", "pass": True})
    doc["expectations"][0]["reference"] = {"seed_rover": "246", "seed_simulation": "",
                                           "truth": "300"}
    doc["metrics"]["ade_l"] = {"crc_errors": 0, "accepted": 16251}
    doc["events"] = [{"t_s": 0, "source": "seq", "what": "state", "detail": "init -> stop"},
                     {"t_s": 0.05, "source": "script", "what": "enable", "extra": 1}]
    return doc


def test_harness_style_summary_renders_bounds_nested_metrics_and_event_keys(plotted_run):
    synth.write_summary(plotted_run, harness_style_summary())
    page = report.write_report(plotted_run)[0].read_text(encoding="utf-8")
    assert '<td>flight-bus load</td><td class="num">12</td><td class="num">≤ 30</td>' in page
    assert "<td>ade_l.crc_errors</td>" in page and "<td>ade_l.accepted</td>" in page
    assert "<tr><th>t [s]</th><th>source</th><th>what</th><th>detail</th><th>extra</th></tr>" in page
    assert "init -&gt; stop" in page
    assert "seed rover: 246<br>truth: 300</td>" in page  # the empty reference is left out
    assert "<td>status</td><td>fail</td>" in page
    assert 'class="banner fail"' in page


def test_missing_packages_names_what_this_python_lacks(monkeypatch):
    real = report.importlib.util.find_spec
    monkeypatch.setattr(report.importlib.util, "find_spec",
                        lambda name, *a: None if name == "matplotlib" else real(name, *a))
    assert report.missing_packages() == ["matplotlib"]


def test_cli_without_numpy_says_what_to_install_and_exits_3(tmp_path):
    # The system python3 of an installed copy may lack numpy: hide it, run the CLI.
    hide = ("import importlib.util, runpy, sys; real = importlib.util.find_spec; "
            "importlib.util.find_spec = lambda n, *a: None if n == 'numpy' else real(n, *a); "
            f"sys.argv = ['report.py', {str(tmp_path)!r}]; "
            f"runpy.run_path({report.__file__!r}, run_name='__main__')")
    r = subprocess.run([sys.executable, "-c", hide], capture_output=True, text=True, timeout=120)
    assert r.returncode == report.EXIT_MISSING_PACKAGES == 3
    assert "has no numpy" in r.stderr and "python3-numpy" in r.stderr
    assert not (tmp_path / "report.html").exists()
