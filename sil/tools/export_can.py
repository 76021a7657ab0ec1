"""export_can.py — a run's two candump logs as ASAM MDF 4 and as Vector BLF.

The run writes its buses as candump `-l` text (flight.log: the classic-CAN
flight bus; io.log: the harness's CAN FD I/O bus). Engineers open bus logs in
CANape, the asammdf GUI, MATLAB (MF4) or CANalyzer/CANoe (BLF), so this
module converts them with the field's own libraries: python-can reads the
candump text and writes BLF, asammdf writes MDF 4.10. Nothing here encodes a
file format by hand.

Channel mapping (the same in both files, stated in the README):
  flight bus (flight.log, classic CAN)                 -> CAN 1
  SIL I/O bus (io.log, CAN FD; ade-sil run --io-log)   -> CAN 2
A run without io.log (the default since issue 20) exports the flight bus only.
BLF channels are 1-based; python-can's are 0-based, so messages carry 0 and 1.
"""

from __future__ import annotations

import csv
import gzip
from datetime import datetime, timezone
from pathlib import Path
from typing import Iterator

import can
import numpy as np

# (bus name in the candump log, log file, DBC under can_db/, 1-based channel)
BUSES = (
    ("flight", "flight.log", "flight.dbc", 1),
    ("io", "io.log", "sil_io.dbc", 2),
)

# The run's time zero (candump timestamps are simulated seconds from 0): the
# files' start time is the epoch so that times read back equal the logs'.
T0 = datetime(1970, 1, 1, tzinfo=timezone.utc)


def log_path(run_dir: Path, name: str) -> Path | None:
    """The candump log name of run_dir, plain or gzip-compressed; None if neither exists."""
    for p in (run_dir / name, run_dir / (name + ".gz")):
        if p.is_file():
            return p
    return None


def read_log(path: Path) -> Iterator[can.Message]:
    """Every frame of a candump -l log (plain or .gz) as python-can messages."""
    if path.suffix == ".gz":
        with gzip.open(path, "rt", encoding="ascii") as fh:
            yield from can.CanutilsLogReader(fh)
    else:
        yield from can.CanutilsLogReader(str(path))


def run_frames(run_dir: Path) -> list[tuple[str, int, list[can.Message]]]:
    """(bus, 1-based channel, frames) for each bus whose log the run holds."""
    out = []
    for bus, log, _dbc, chan in BUSES:
        p = log_path(run_dir, log)
        if p is not None:
            out.append((bus, chan, list(read_log(p))))
    return out


# ------------------------------------------------------------------ BLF


def write_blf(run_dir: Path, out: Path) -> int:
    """Both buses into one BLF, in time order; returns the frame count."""
    frames = []
    for _bus, chan, msgs in run_frames(run_dir):
        for m in msgs:
            m.channel = chan - 1  # python-can 0-based, BLF 1-based
            frames.append(m)
    frames.sort(key=lambda m: m.timestamp)  # stable: same-time frames keep bus order
    with can.BLFWriter(str(out)) as w:
        for m in frames:
            w.on_message_received(m)
    return len(frames)


# ------------------------------------------------------------------ MF4


def _bus_samples(msgs: list[can.Message], chan: int) -> tuple[np.ndarray, np.ndarray]:
    """The CAN_DataFrame records of one bus (python-can's MF4 layout, so its MF4Reader reads them)."""
    from can.io.mf4 import STD_DTYPE
    from can.util import len2dlc

    rec = np.zeros(len(msgs), dtype=STD_DTYPE)
    ts = np.empty(len(msgs), dtype="<f8")
    for i, m in enumerate(msgs):
        r = rec[i]
        ts[i] = m.timestamp
        r["CAN_DataFrame.BusChannel"] = chan
        r["CAN_DataFrame.ID"] = m.arbitration_id
        r["CAN_DataFrame.IDE"] = int(m.is_extended_id)
        r["CAN_DataFrame.DataLength"] = len(m.data)
        r["CAN_DataFrame.DataBytes"][: len(m.data)] = np.frombuffer(bytes(m.data), dtype=np.uint8)
        r["CAN_DataFrame.Dir"] = 1  # every frame is one the SIL sent (Tx)
        r["CAN_DataFrame.DLC"] = len2dlc(len(m.data)) if m.is_fd else len(m.data)
        r["CAN_DataFrame.EDL"] = int(m.is_fd)
        r["CAN_DataFrame.BRS"] = int(m.is_fd and m.bitrate_switch)
    return rec, ts


def _raw_mdf(run_dir: Path):
    """An MDF 4.10 holding one CAN bus-logging channel group per bus, named after the bus."""
    from asammdf import MDF, Signal
    from asammdf.blocks.v4_blocks import SourceInformation
    from asammdf.blocks.v4_constants import BUS_TYPE_CAN, SOURCE_BUS

    mdf = MDF(version="4.10")
    mdf.header.start_time = T0
    for bus, chan, msgs in run_frames(run_dir):
        rec, ts = _bus_samples(msgs, chan)
        src = SourceInformation(source_type=SOURCE_BUS, bus_type=BUS_TYPE_CAN)
        src.name = f"CAN{chan} {bus}"
        src.path = bus
        mdf.append(
            Signal(name="CAN_DataFrame", samples=rec, timestamps=ts, source=src),
            acq_name=f"CAN{chan} {bus} bus",
            comment=f"{bus} bus frames (CAN {chan})",
        )
    return mdf


def _signals_csv(run_dir: Path) -> list:
    """signals.csv as asammdf signals, with the unit its column name ends in (_m, _rad, ...)."""
    from asammdf import Signal

    units = {"m": "m", "rad": "rad", "radps": "rad/s", "a": "A", "s": "s"}
    with open(run_dir / "signals.csv", newline="", encoding="ascii") as fh:
        rows = list(csv.reader(fh))
    head, body = rows[0], np.array(rows[1:], dtype=np.float64)
    t = body[:, 0]
    sigs = []
    for k, name in enumerate(head[1:], start=1):
        unit = units.get(name.rsplit("_", 1)[-1], "") if "_" in name else ""
        sigs.append(Signal(samples=body[:, k], timestamps=t, name=name, unit=unit,
                           comment="plant truth (signals.csv)"))
    return sigs


def _name_groups(mdf, n_raw: int) -> None:
    """Names the channel groups after their bus (stacking renames them "CAN" and "stacked from ...")."""
    dbc = {chan: name for _b, _l, name, chan in BUSES}
    for i, g in enumerate(mdf.groups):
        cg = g.channel_group
        src = cg.acq_source.name if cg.acq_source else ""
        if i < n_raw:
            cg.acq_name = f"{src} bus"
            cg.comment = f"every frame of the {src.split()[-1]} bus (CAN bus logging)"
        elif src.startswith("CAN") and src[3:4].isdigit():
            cg.comment = f"{src}, decoded with can_db/{dbc.get(int(src[3]), '?')}"


def write_mf4(run_dir: Path, out: Path, can_db: Path) -> int:
    """Bus logging of both buses, their DBC-decoded signals and signals.csv; returns the frame count."""
    from asammdf import MDF

    raw = _raw_mdf(run_dir)
    dbs = {"CAN": [(str(can_db / dbc), chan) for _b, _l, dbc, chan in BUSES]}
    decoded = raw.extract_bus_logging(dbs)
    decoded.header.start_time = T0
    merged = MDF.stack([raw, decoded])
    merged.header.start_time = T0
    _name_groups(merged, len(raw.groups))
    merged.append(_signals_csv(run_dir), acq_name="plant truth",
                  comment="signals.csv: the plant's truth every 10 ms")
    merged.save(str(out), overwrite=True, compression=2)
    return sum(int(g.channel_group.cycles_nr) for g in raw.groups)
