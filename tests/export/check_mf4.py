#!/usr/bin/env python3
"""check_mf4.py RUN_DIR FILE.mf4 — the MF4 export read back with asammdf.

Fails unless: each bus's CAN_DataFrame group holds as many frames as its
candump log has lines; the DBC-decoded signals of TM_DRV_FL (flight bus) and
MOTOR_L (I/O bus, CAN FD) equal what cantools decodes from the same frames of
the logs; and signals.csv is there with its units.
"""

from __future__ import annotations

import sys
from pathlib import Path

import cantools
import numpy as np
from asammdf import MDF

ROOT = Path(__file__).resolve().parents[2]
sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, str(ROOT / "sil" / "tools"))
import export_can  # noqa: E402

# (message, DBC, bus) whose decoded values are compared
CHOSEN = (("TM_DRV_FL", "flight.dbc", "flight"), ("MOTOR_L", "sil_io.dbc", "io"))


def frame_counts(mdf: MDF) -> dict[int, int]:
    """Frames per bus channel (1 flight, 2 io) in the bus-logging groups."""
    out: dict[int, int] = {}
    for i, g in enumerate(mdf.groups):
        names = [c.name for c in g.channels]
        if "CAN_DataFrame.BusChannel" in names:
            ch = mdf.get("CAN_DataFrame.BusChannel", group=i).samples
            for c in np.unique(ch):
                out[int(c)] = out.get(int(c), 0) + int(np.count_nonzero(ch == c))
    return out


def check_decoded(mdf: MDF, run_dir: Path, msg_name: str, dbc: str, bus: str) -> list[str]:
    db = cantools.database.load_file(str(ROOT / "can_db" / dbc))
    msg = db.get_message_by_name(msg_name)
    frames = [m for m in export_can.read_log(export_can.log_path(run_dir, f"{bus}.log"))
              if m.arbitration_id == msg.frame_id]
    bad = []
    for sig in msg.signals:
        want = np.array([float(msg.decode(bytes(f.data), decode_choices=False)[sig.name]) for f in frames])
        got = mdf.get(f"{msg_name}.{sig.name}")
        if got.samples.dtype.kind in "SUO":  # a value table (enum): compare its numbers
            got = mdf.get(f"{msg_name}.{sig.name}", raw=True)
        gv = np.asarray(got.samples, dtype=float)
        if len(gv) != len(want) or not np.allclose(gv, want, rtol=0, atol=1e-9):
            bad.append(f"{msg_name}.{sig.name}: {len(gv)} values, cantools {len(want)}, differ")
        if not np.allclose(got.timestamps, [f.timestamp for f in frames], rtol=0, atol=1e-6):
            bad.append(f"{msg_name}.{sig.name}: timestamps differ")
    print(f"mf4: {msg_name}: {len(frames)} frames x {len(msg.signals)} signals equal to cantools decode"
          if not bad else f"mf4: {msg_name}: differs")
    return bad


def main(argv: list[str]) -> int:
    run_dir, path = Path(argv[1]), Path(argv[2])
    mdf = MDF(str(path))
    bad = []
    counts = frame_counts(mdf)
    for bus, log, _dbc, chan in export_can.BUSES:
        lines = sum(1 for _ in export_can.read_log(export_can.log_path(run_dir, log)))
        print(f"mf4: CAN {chan} ({bus}): {counts.get(chan, 0)} frames, {log}: {lines}")
        if counts.get(chan, 0) != lines:
            bad.append(f"CAN {chan} frame count {counts.get(chan, 0)} != {lines}")
    for name, dbc, bus in CHOSEN:
        bad += check_decoded(mdf, run_dir, name, dbc, bus)
    x = mdf.get("x_m")
    if x.unit != "m" or mdf.get("rate_FL_radps").unit != "rad/s":
        bad.append("signals.csv units missing")
    print(f"mf4: signals.csv: x_m in {x.unit}, {len(x.samples)} samples")
    mdf.close()
    for b in bad:
        print("mf4: FAIL " + b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
