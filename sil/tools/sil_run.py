"""Loading one SIL run folder: signals.csv and summary.json.

A run folder is what `ade-sil run SCENARIO --out DIR` leaves behind:
flight.log and io.log (candump -l), signals.csv (one row per recorded
sample) and summary.json (verdict, expectations, metrics, events).

Everything here raises RunError with a one-line, user-facing message on bad
input, so the command-line tools can print it and exit 1 without a traceback.
Columns are always looked up by name: the harness may add columns later.
"""

from __future__ import annotations

import csv
import json
import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np

WHEELS = ("FL", "FR", "ML", "MR", "RL", "RR")

# Integer values of the seq_state column (locomotion sequencer states).
SEQ_STATES = {0: "INIT", 1: "STOP", 2: "STEER", 3: "MOVE", 4: "BRAKE", 5: "REALIGN", 6: "FDIR"}

SIGNALS_FILE = "signals.csv"
SUMMARY_FILE = "summary.json"

PLOT_FILES = (
    "steering.png",
    "wheel_rates.png",
    "cm_xy_time.png",
    "trajectory.png",
    "heading.png",
    "currents.png",
)


class RunError(Exception):
    """A run folder, or one of its files, cannot be used. str() is the message."""


def wheel_columns(pattern: str) -> list[str]:
    """Column names of one per-wheel quantity, in wheel order ('steer_{}_rad' -> 6 names)."""
    return [pattern.format(w) for w in WHEELS]


@dataclass(frozen=True)
class Signals:
    """The columns of signals.csv as float arrays, all of the same length."""

    path: Path
    columns: Mapping[str, np.ndarray]

    def __len__(self) -> int:
        return len(self.columns["t_s"])

    def __contains__(self, name: object) -> bool:
        return name in self.columns

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.columns[name]
        except KeyError:
            raise RunError(f"{self.path}: no column '{name}'") from None

    def has_all(self, names: Iterable[str]) -> bool:
        return all(n in self.columns for n in names)


def _read_header(path: Path) -> list[str]:
    with path.open(newline="", encoding="utf-8") as f:
        first = f.readline()
    if not first.strip():
        raise RunError(f"{path}: empty file, expected a header row")
    names = [n.strip() for n in next(csv.reader([first]))]
    if any(not n for n in names):
        raise RunError(f"{path}: header row has an empty column name")
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise RunError(f"{path}: duplicate column(s) {', '.join(dupes)}")
    return names


def _first_bad_line(path: Path, names: list[str]) -> str:
    """Where and why the data does not parse. Only run after the fast parser
    failed, because numpy's own messages number rows inconsistently."""
    with path.open(newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        next(reader, None)
        for lineno, row in enumerate(reader, start=2):
            if not row:
                continue
            if len(row) != len(names):
                return f"line {lineno}: {len(row)} values, header has {len(names)} columns"
            for name, text in zip(names, row):
                try:
                    float(text)
                except ValueError:
                    return f"line {lineno}, column {name}: {text.strip()!r} is not a number"
    return "unparseable values"


def _read_values(path: Path, names: list[str]) -> np.ndarray:
    # numpy's C parser reads 30 000 rows x 50 columns in about 0.1 s.
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # "no data": reported below
            data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2, dtype=np.float64,
                              encoding="utf-8", comments=None)
    except ValueError:
        raise RunError(f"{path}: malformed data: {_first_bad_line(path, names)}") from None
    if data.shape[0] == 0:
        raise RunError(f"{path}: header only, no data rows")
    if data.shape[1] != len(names):
        raise RunError(f"{path}: malformed data: {_first_bad_line(path, names)}")
    return data


def load_signals(run_dir: Path | str, required: Iterable[str] = ("t_s",)) -> Signals:
    """Reads DIR/signals.csv. Every name in `required` must be a column.

    t_s must be finite and non-decreasing (samples are in time order).
    Raises RunError naming the file and the problem.
    """
    path = Path(run_dir) / SIGNALS_FILE
    if not path.is_file():
        raise RunError(f"{path}: not found")
    names = _read_header(path)
    missing = [n for n in required if n not in names]
    if "t_s" not in names and "t_s" not in missing:
        missing.insert(0, "t_s")
    if missing:
        raise RunError(f"{path}: missing column(s) {', '.join(missing)}")
    data = _read_values(path, names)
    columns = {n: data[:, i] for i, n in enumerate(names)}
    t = columns["t_s"]
    if not np.all(np.isfinite(t)):
        raise RunError(f"{path}: t_s has non-finite values")
    if len(t) > 1 and np.any(np.diff(t) < 0.0):
        row = int(np.argmax(np.diff(t) < 0.0)) + 3  # 1-based, after the header
        raise RunError(f"{path}: t_s decreases at line {row}")
    return Signals(path=path, columns=columns)


def load_summary(run_dir: Path | str) -> dict[str, Any]:
    """Reads DIR/summary.json; it must be a JSON object. Raises RunError."""
    path = Path(run_dir) / SUMMARY_FILE
    if not path.is_file():
        raise RunError(f"{path}: not found")
    try:
        with path.open(encoding="utf-8") as f:
            doc = json.load(f)
    except json.JSONDecodeError as e:
        raise RunError(f"{path}: invalid JSON at line {e.lineno} column {e.colno}: {e.msg}") from None
    if not isinstance(doc, dict):
        raise RunError(f"{path}: top level must be a JSON object")
    for key, kind in (("expectations", list), ("metrics", dict), ("events", list),
                      ("versions", dict)):
        if key in doc and not isinstance(doc[key], kind):
            raise RunError(f"{path}: '{key}' must be a JSON {kind.__name__}")
    return doc


def expectations(summary: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The expectation objects of a summary (non-objects are skipped)."""
    return [e for e in summary.get("expectations", []) if isinstance(e, dict)]


def run_passed(summary: Mapping[str, Any]) -> bool | None:
    """The run's verdict: its 'pass' field, else whether every expectation
    passed; None when neither says anything."""
    verdict = summary.get("pass")
    if isinstance(verdict, bool):
        return verdict
    exps = expectations(summary)
    if not exps:
        return None
    return all(e.get("pass") is True for e in exps)


def run_title(summary: Mapping[str, Any], run_dir: Path | str) -> str:
    name = summary.get("name")
    return str(name) if name not in (None, "") else Path(run_dir).name


def fmt_num(value: Any, digits: int = 6) -> str:
    """A number in short form (6 significant digits), anything else as text, None as '—'."""
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value) or math.isinf(value):
            return str(value)
        return f"{value:.{digits}g}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(fmt_num(v, digits) for v in value) + "]"
    if isinstance(value, dict):
        return json.dumps(value, sort_keys=True)
    return str(value)


def fmt_window(window: Any) -> str:
    """'60–200 s' for a [start, end] window, '—' when absent."""
    if isinstance(window, (list, tuple)) and len(window) == 2:
        return f"{fmt_num(window[0])}–{fmt_num(window[1])} s"
    if window is None:
        return "—"
    return fmt_num(window)


def fmt_pass(value: Any) -> str:
    if value is True:
        return "pass"
    if value is False:
        return "FAIL"
    return "—"


def ref_value(value: Any) -> Any:
    """A seed reference as given, with '' read as absent and a number written
    as text ("246") read as the number, so it gets its unit like any other."""
    if value is None or (isinstance(value, str) and not value.strip()):
        return None
    if isinstance(value, str):
        try:
            number = float(value)
        except ValueError:
            return value
        return number if math.isfinite(number) else value
    return value


def with_unit(value: Any, unit: str) -> str:
    """fmt_num(value) followed by the unit, but only after a number: words stay as written."""
    text = fmt_num(value)
    if unit and isinstance(value, (int, float)) and not isinstance(value, bool):
        return f"{text} {unit}"
    return text


def expected_text(e: Mapping[str, Any], unit: str = "") -> str:
    """What an expectation asks for: 'x ± tol', '≤ max', '≥ min', 'min … max', or '—'."""
    if "expected" in e:
        tol = e.get("tolerance")
        if tol is None:
            return with_unit(e["expected"], unit)
        return f"{fmt_num(e['expected'])} ± {with_unit(tol, unit)}"
    lo, hi = e.get("min"), e.get("max")
    if lo is not None and hi is not None:
        return f"{fmt_num(lo)} … {with_unit(hi, unit)}"
    if hi is not None:
        return f"≤ {with_unit(hi, unit)}"
    if lo is not None:
        return f"≥ {with_unit(lo, unit)}"
    return "—"


def flatten_metrics(metrics: Mapping[str, Any], prefix: str = "") -> list[tuple[str, Any]]:
    """Nested metric objects as dotted names ('ade_l.crc_errors'), in file order.
    The nesting depth of a summary is small and fixed by the harness."""
    out: list[tuple[str, Any]] = []
    for key, value in metrics.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping) and value:
            out.extend(flatten_metrics(value, name + "."))
        else:
            out.append((name, value))
    return out
