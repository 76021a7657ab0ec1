#!/usr/bin/env python3
"""check_blf.py RUN_DIR FILE.blf — the BLF export read back with python-can.

Fails unless every frame of flight.log (BLF channel 1) and io.log (channel 2)
is in the BLF, in the same order per bus, with the same ID, data, FD flags and
timestamp to 1 us, and the BLF holds nothing else.
"""

from __future__ import annotations

import sys
from pathlib import Path

import can

ROOT = Path(__file__).resolve().parents[2]
sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, str(ROOT / "sil" / "tools"))
import export_can  # noqa: E402


def same(a: can.Message, b: can.Message) -> bool:
    return (a.arbitration_id == b.arbitration_id and bytes(a.data) == bytes(b.data)
            and a.is_fd == b.is_fd and a.is_extended_id == b.is_extended_id
            and abs(a.timestamp - b.timestamp) <= 1e-6)


def main(argv: list[str]) -> int:
    run_dir, path = Path(argv[1]), Path(argv[2])
    per_chan: dict[int, list[can.Message]] = {}
    for m in can.BLFReader(str(path)):
        per_chan.setdefault(m.channel + 1, []).append(m)  # python-can 0-based, BLF 1-based
    bad = 0
    for bus, log, _dbc, chan in export_can.BUSES:
        want = list(export_can.read_log(export_can.log_path(run_dir, log)))
        got = per_chan.pop(chan, [])
        diff = sum(1 for a, b in zip(want, got) if not same(a, b)) + abs(len(want) - len(got))
        print(f"blf: channel {chan} ({bus}): {len(got)} frames, {log}: {len(want)}, {diff} differ")
        bad += diff
    for chan, msgs in per_chan.items():
        print(f"blf: FAIL unexpected channel {chan}: {len(msgs)} frames")
        bad += len(msgs)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
