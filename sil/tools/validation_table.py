#!/usr/bin/env python3
"""validation_table.py DIR... — the validation table of a suite of SIL runs.

One row per expectation of every run folder: run, metric, ours (with unit),
expected ± tolerance, the seed's real rover, the seed's simulation, the
kinematic truth, pass. Aligned text by default, a Markdown table with
--markdown (for the README). Then the path of each run's report.html.

Exit 0 when every expectation of every run passed; 1 when any failed, any run
says it failed, or a run folder has no readable summary.json.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parent))
from sil_run import (  # noqa: E402
    RunError,
    expectations,
    expected_text,
    fmt_pass,
    load_summary,
    ref_value,
    run_passed,
    run_title,
    with_unit,
)

HEADERS = ("run", "metric", "ours", "expected", "seed rover", "seed simulation",
           "kinematic truth", "pass")


@dataclass(frozen=True)
class Row:
    cells: tuple[str, ...]
    passed: bool | None


@dataclass(frozen=True)
class RunRows:
    run_dir: Path
    title: str
    rows: tuple[Row, ...]
    verdict: bool | None
    error: str | None = None


def expectation_row(title: str, e: Mapping[str, Any]) -> Row:
    unit = str(e.get("unit") or "")
    ref = e.get("reference")
    ref = ref if isinstance(ref, Mapping) else {}
    verdict = e.get("pass") if isinstance(e.get("pass"), bool) else None
    return Row(cells=(
        title,
        str(e.get("name", "—")),
        with_unit(e.get("value"), unit),
        expected_text(e, unit),
        with_unit(ref_value(ref.get("seed_rover")), unit),
        with_unit(ref_value(ref.get("seed_simulation")), unit),
        with_unit(ref_value(ref.get("truth")), unit),
        fmt_pass(verdict),
    ), passed=verdict)


def collect(run_dir: Path) -> RunRows:
    try:
        summary = load_summary(run_dir)
    except RunError as e:
        cells = (run_dir.name, "summary.json", "—", "—", "—", "—", "—", "FAIL")
        return RunRows(run_dir, run_dir.name, (Row(cells, False),), False, str(e))
    title = run_title(summary, run_dir)
    rows = [expectation_row(title, e) for e in expectations(summary)]
    verdict = run_passed(summary)
    if verdict is False and not any(r.passed is False for r in rows):
        # The run failed for a reason that is not an expectation (deadline
        # misses, a crash of a node): it still has to show up as a row.
        rows.append(Row((title, "run verdict", "—", "pass", "—", "—", "—", "FAIL"), False))
    if not rows:
        rows.append(Row((title, "(no expectations)", "—", "—", "—", "—", "—", fmt_pass(verdict)),
                        verdict))
    return RunRows(run_dir, title, tuple(rows), verdict)


def format_text(rows: Sequence[Row]) -> str:
    table = [HEADERS, *(r.cells for r in rows)]
    widths = [max(len(line[i]) for line in table) for i in range(len(HEADERS))]

    def line(cells: Sequence[str]) -> str:
        return "  ".join(c.ljust(w) for c, w in zip(cells, widths)).rstrip()

    rule = "  ".join("-" * w for w in widths)
    return "\n".join([line(HEADERS), rule, *(line(r.cells) for r in rows)])


def _md_cell(text: str) -> str:
    return text.replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ")


def format_markdown(rows: Sequence[Row]) -> str:
    out = ["| " + " | ".join(HEADERS) + " |", "|" + "---|" * len(HEADERS)]
    out += ["| " + " | ".join(_md_cell(c) for c in r.cells) + " |" for r in rows]
    return "\n".join(out)


def suite_failed(runs: Sequence[RunRows]) -> bool:
    return any(r.error or r.verdict is False or any(row.passed is False for row in r.rows)
               for r in runs)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Validation table of SIL run folders.")
    ap.add_argument("run_dirs", metavar="DIR", type=Path, nargs="+", help="run folders")
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = ap.parse_args(argv)

    runs = [collect(d) for d in args.run_dirs]
    rows = [row for r in runs for row in r.rows]
    print(format_markdown(rows) if args.markdown else format_text(rows))
    print()
    for r in runs:
        if r.error:
            print(f"error: {r.error}", file=sys.stderr)
        report = r.run_dir / "report.html"
        note = "" if report.is_file() else " (not written yet)"
        print(f"report: {report}{note}")
    failed = suite_failed(runs)
    n_exp = sum(1 for row in rows if row.passed is not None)
    n_fail = sum(1 for row in rows if row.passed is False)
    print(f"validation: {n_exp - n_fail} of {n_exp} checks passed" + (" — FAILED" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
