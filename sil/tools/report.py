#!/usr/bin/env python3
"""report.py DIR — writes DIR/report.html, one self-contained page for a SIL run.

The page: title, scenario, seed, a pass/fail banner, the plots first
(relative links, so the folder can be moved or archived whole), then the
expectation table, the metrics table and the event list (both folded when
long) and the versions.
No JavaScript; every text from the run is HTML-escaped. Missing PNGs are made
first with plots.py.

Exit 0 when the page is written with all its plots; 1 when summary.json is
missing or malformed (no page), or when the plots could not be made (the page
is still written, saying why).
"""

from __future__ import annotations

import argparse
import html
import importlib.util
import sys
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parent))

# Exit status of a run whose Python lacks the packages the report needs: the
# harness (sil/harness/harness.c) then notes the report as skipped, not failed.
EXIT_MISSING_PACKAGES = 3


def missing_packages() -> list[str]:
    """The packages of the report that this Python cannot import."""
    return [name for name in ("numpy", "matplotlib") if importlib.util.find_spec(name) is None]


# An installed copy may run on the system's python3 without them (README,
# Installing): say what to install instead of a traceback.
if __name__ == "__main__" and missing_packages():
    print(f"report: plots and report.html skipped: {sys.executable} has no "
          f"{' or '.join(missing_packages())} (install python3-numpy and python3-matplotlib, "
          "or a virtual environment as README, Installing, says)", file=sys.stderr)
    sys.exit(EXIT_MISSING_PACKAGES)
from sil_run import (  # noqa: E402
    PLOT_FILES,
    RunError,
    expectations,
    expected_text,
    flatten_metrics,
    fmt_num,
    fmt_pass,
    fmt_window,
    load_summary,
    ref_value,
    run_passed,
    run_title,
)

REPORT_FILE = "report.html"

# Above this many rows a table (events, metrics) is folded into a <details> element.
FOLD_AT = 20
EVENTS_FOLD_AT = FOLD_AT  # the name the tests know

# Files of a run folder the page links to when they exist.
RUN_FILES = ("summary.json", "signals.csv", "obc_events.csv", "flight.log", "io.log")

PLOT_CAPTIONS = {
    "steering.png": "Wheel steering positions (dashed: references)",
    "wheel_rates.png": "Wheel rotational velocities (dashed: references)",
    "cm_xy_time.png": "Rover CM x and y position vs time",
    "trajectory.png": "xy trajectory",
    "heading.png": "Rover heading",
    "currents.png": "Motor currents",
}

REFERENCE_KEYS = (("seed_rover", "seed rover"), ("seed_simulation", "seed simulation"),
                  ("truth", "truth"))

STYLE = """
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1150px; color: #222; }
h1 { margin-bottom: 0.2em; }
table { border-collapse: collapse; margin: 0.5em 0 1.2em; font-size: 0.92em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #eee; }
td.num { text-align: right; font-family: monospace; }
.banner { padding: 0.6em 1em; font-size: 1.3em; font-weight: bold; border-radius: 4px; }
.banner.pass { background: #d8f0d8; color: #145214; }
.banner.fail { background: #f6d5d5; color: #7a1010; }
.banner.unknown { background: #eee; color: #444; }
tr.fail td { background: #fbeaea; }
td.verdict-pass { color: #145214; font-weight: bold; }
td.verdict-fail { color: #7a1010; font-weight: bold; }
figure { margin: 1em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; }
.error { color: #7a1010; font-weight: bold; }
"""


def esc(value: Any) -> str:
    return html.escape(fmt_num(value), quote=True)


def _table(headers: Sequence[str], rows: Iterable[tuple[Sequence[tuple[str, str]], str]]) -> str:
    """rows: ((cell html, css class), ...) with a row css class. Cells are already escaped."""
    out = ["<table>", "<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in headers) + "</tr>"]
    for cells, row_class in rows:
        tr = f'<tr class="{row_class}">' if row_class else "<tr>"
        tds = "".join(f'<td class="{c}">{v}</td>' if c else f"<td>{v}</td>" for v, c in cells)
        out.append(tr + tds + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def _references(ref: Any) -> str:
    if ref is None:
        return "—"
    if not isinstance(ref, Mapping):
        return esc(ref)
    known = dict(REFERENCE_KEYS)
    # Keys we do not know yet are still shown rather than dropped; empty ones are not.
    items = [(known[k], ref[k]) for k in known if k in ref]
    items += [(str(k), v) for k, v in ref.items() if k not in known]
    parts = [f"{html.escape(label)}: {esc(ref_value(v))}" for label, v in items
             if ref_value(v) is not None]
    return "<br>".join(parts) if parts else "—"


def expectation_table(summary: Mapping[str, Any]) -> str:
    exps = expectations(summary)
    if not exps:
        return "<p>No expectations in this run.</p>"
    headers = ("name", "value", "expected", "tolerance", "unit", "window", "pass", "references")
    rows = []
    for e in exps:
        verdict = e.get("pass")
        cls = "verdict-pass" if verdict is True else ("verdict-fail" if verdict is False else "")
        rows.append(((
            (esc(e.get("name", "—")), ""),
            (esc(e.get("value")), "num"),
            (esc(e.get("expected")) if "expected" in e else esc(expected_text(e)), "num"),
            (esc(e.get("tolerance")), "num"),
            (esc(e.get("unit", "")), ""),
            (esc(fmt_window(e.get("window_s"))), ""),
            (esc(fmt_pass(verdict)), cls),
            (_references(e.get("reference")), ""),
        ), "fail" if verdict is False else ""))
    return _table(headers, rows)


def folded(table: str, n_rows: int, what: str) -> str:
    """table as it is when short; in a <details> element (closed) above FOLD_AT rows, so that the
    plots and the verdict stay near the top of the page. The campaign page folds the same way."""
    if n_rows <= FOLD_AT:
        return table
    return f"<details><summary>{n_rows} {html.escape(what)} (click to show)</summary>\n{table}\n</details>"


def metrics_table(summary: Mapping[str, Any]) -> str:
    metrics = summary.get("metrics") or {}
    if not metrics:
        return "<p>No metrics in this run.</p>"
    rows = [(((esc(k), ""), (esc(v), "num")), "") for k, v in flatten_metrics(metrics)]
    return folded(_table(("metric", "value"), rows), len(rows), "metrics")


def versions_table(summary: Mapping[str, Any]) -> str:
    versions = summary.get("versions") or {}
    if not versions:
        return "<p>No versions recorded.</p>"
    rows = [(((esc(str(k)), ""), (esc(v), "")), "") for k, v in versions.items()]
    return _table(("component", "version"), rows)


def event_columns(events: Sequence[Mapping[str, Any]]) -> list[str]:
    """t_s first, then every other key in the order it first appears: the
    harness decides what an event carries (what/why, source/detail, ...)."""
    cols = ["t_s"]
    for e in events:
        cols += [str(k) for k in e if str(k) not in cols]
    return cols


def events_section(summary: Mapping[str, Any]) -> str:
    events = [e for e in summary.get("events") or [] if isinstance(e, Mapping)]
    if not events:
        return "<p>No events.</p>"
    cols = event_columns(events)
    headers = ["t [s]" if c == "t_s" else c for c in cols]
    rows = [(tuple((esc(e.get(c, "")), "num" if c == "t_s" else "") for c in cols), "")
            for e in events]
    return folded(_table(headers, rows), len(events), "events")


def banner(summary: Mapping[str, Any]) -> str:
    verdict = run_passed(summary)
    exps = expectations(summary)
    failed = sum(1 for e in exps if e.get("pass") is False)
    if verdict is True:
        return f'<div class="banner pass">PASS — {len(exps)} expectation(s) met</div>'
    if verdict is False:
        return (f'<div class="banner fail">FAIL — {failed} of {len(exps)} expectation(s) failed'
                "</div>")
    return '<div class="banner unknown">NO VERDICT — the run states no pass/fail</div>'


def header_table(summary: Mapping[str, Any]) -> str:
    fields = (("scenario", "scenario"), ("rover", "rover"), ("seed", "seed"),
              ("status", "status"), ("interrupted", "interrupted"),
              ("duration_s", "duration [s]"), ("simulated_s", "simulated time [s]"),
              ("wall_s", "wall time [s]"), ("rtf", "real-time factor"))
    rows = [(((html.escape(label), ""), (esc(summary[key]), "")), "")
            for key, label in fields if key in summary]
    return _table(("run", "value"), rows) if rows else ""


def plots_section(run_dir: Path, plot_error: str | None) -> str:
    parts = []
    if plot_error:
        parts.append(f'<p class="error">Plots could not be made: {html.escape(plot_error)}</p>')
    for name in PLOT_FILES + ("soil.png",):  # soil.png: runs on soil only (plots.py)
        if (run_dir / name).is_file():
            caption = html.escape(PLOT_CAPTIONS.get(name, name))
            parts.append(f'<figure><img src="{html.escape(name)}" alt="{caption}">'
                         f"<figcaption>{caption}</figcaption></figure>")
    return "\n".join(parts) if parts else "<p>No plots.</p>"


def files_section(run_dir: Path) -> str:
    links = [f'<a href="{html.escape(n)}">{html.escape(n)}</a>' for n in RUN_FILES
             if (run_dir / n).is_file()]
    return "<p>Files: " + " · ".join(links) + "</p>" if links else ""


def render(run_dir: Path, summary: Mapping[str, Any], plot_error: str | None = None) -> str:
    title = run_title(summary, run_dir)
    description = summary.get("description")
    body = [
        "<!DOCTYPE html>",
        '<html lang="en">',
        '<head><meta charset="utf-8">',
        f"<title>{html.escape(title)} — ade-sil run report</title>",
        f"<style>{STYLE}</style></head>",
        "<body>",
        f"<h1>{html.escape(title)}</h1>",
        f"<p>{esc(description)}</p>" if description else "",
        banner(summary),
        header_table(summary),
        files_section(run_dir),
        "<h2>Plots</h2>", plots_section(run_dir, plot_error),
        "<h2>Expectations</h2>", expectation_table(summary),
        "<h2>Metrics</h2>", metrics_table(summary),
        "<h2>Events</h2>", events_section(summary),
        "<h2>Versions</h2>", versions_table(summary),
        "</body></html>",
    ]
    return "\n".join(b for b in body if b) + "\n"


def _ensure_plots(run_dir: Path) -> str | None:
    """Makes the plots if any is missing; returns the error text, or None."""
    if all((run_dir / n).is_file() for n in PLOT_FILES):
        return None
    import plots  # only when needed: matplotlib takes a while to import

    try:
        plots.make_plots(run_dir)
    except RunError as e:
        return str(e)
    return None


def write_report(run_dir: Path | str) -> tuple[Path, str | None]:
    """Writes run_dir/report.html. Returns (its path, plot error or None).
    Raises RunError if summary.json is missing or malformed."""
    run_dir = Path(run_dir)
    summary = load_summary(run_dir)
    plot_error = _ensure_plots(run_dir)
    out = run_dir / REPORT_FILE
    out.write_text(render(run_dir, summary, plot_error), encoding="utf-8")
    return out, plot_error


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="HTML report page of one SIL run folder.")
    ap.add_argument("run_dir", metavar="DIR", type=Path, help="run folder with summary.json")
    args = ap.parse_args(argv)
    try:
        out, plot_error = write_report(args.run_dir)
    except RunError as e:
        print(f"report: error: {e}", file=sys.stderr)
        return 1
    print(out)
    if plot_error:
        print(f"report: error: plots: {plot_error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
