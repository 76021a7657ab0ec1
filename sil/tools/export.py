#!/usr/bin/env python3
"""export.py RUN_DIR --mf4|--blf|--mcap [--out FILE] — a run folder in the formats of the field's tools.

`ade-sil export` runs this (sil/apps/export_main.c), as the harness runs
report.py. The run folder is what `ade-sil run` wrote: flight.log and io.log
(candump -l, io.log may be io.log.gz), signals.csv and summary.json.
  --mf4   ASAM MDF 4.10 (asammdf): both buses as CAN bus logging, their signals
          decoded with can_db/flight.dbc and can_db/sil_io.dbc, and signals.csv
          with units. Default file RUN_DIR/run.mf4.
  --blf   Vector BLF (python-can): both buses, flight = CAN 1, I/O = CAN 2.
          Default RUN_DIR/run.blf.
  --mcap  MCAP (mcap) for Foxglove: transforms, scene, wheel states and CAN
          frames (export_mcap.py lists the topics). Default RUN_DIR/run.mcap.
Exit 0 written; 1 the run folder lacks a file the export needs; 2 bad usage.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parent))

import export_can  # noqa: E402
import export_mcap  # noqa: E402

ROOT = Path(os.environ.get("ADE_SIL_ROOT") or Path(__file__).resolve().parents[2])
# The data folders, as `ade-sil export` found them (hostlib/config/data_dir.h:
# a source tree or an installed copy); the source-tree layout when run by hand.
DBC_DIR = Path(os.environ.get("ADE_SIL_DBC_DIR") or ROOT / "can_db")
ROVERS_DIR = Path(os.environ.get("ADE_SIL_ROVERS_DIR") or ROOT / "sil" / "rovers")


def _needs(run_dir: Path, fmt: str) -> str | None:
    """The first input of the export that run_dir lacks, or None."""
    if export_can.log_path(run_dir, "flight.log") is None:
        return "flight.log"
    need = ["signals.csv"] + (["summary.json"] if fmt == "mcap" else [])
    for n in need:
        if not (run_dir / n).is_file():
            return n
    return None


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="ade-sil export", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=Path)
    fmt = ap.add_mutually_exclusive_group(required=True)
    for f in ("mf4", "blf", "mcap"):
        fmt.add_argument(f"--{f}", dest="fmt", action="store_const", const=f)
    ap.add_argument("--out", type=Path, help="output file (default RUN_DIR/run.<format>)")
    args = ap.parse_args(argv)
    missing = _needs(args.run_dir, args.fmt)
    if missing:
        print(f"ade-sil export: {args.run_dir}: no {missing} (a folder written by ade-sil run?)",
              file=sys.stderr)
        return 1
    out = args.out or args.run_dir / f"run.{args.fmt}"
    if args.fmt == "mf4":
        n = export_can.write_mf4(args.run_dir, out, DBC_DIR)
        what = f"{n} CAN frames, decoded signals and signals.csv"
    elif args.fmt == "blf":
        n = export_can.write_blf(args.run_dir, out)
        what = f"{n} CAN frames (flight = CAN 1, io = CAN 2)"
    else:
        n = export_mcap.write_mcap(args.run_dir, out, ROOT, ROVERS_DIR)
        what = f"{n} messages"
    print(f"ade-sil export: {out}: {what}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
