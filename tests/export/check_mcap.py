#!/usr/bin/env python3
"""check_mcap.py RUN_DIR FILE.mcap — the MCAP replay read back with the mcap library.

Fails unless: every frame of the rover (rover_scene.BODIES) has exactly one
transform per signals.csv row, 10 ms apart; the scene is there with the rover
and the terrain; /wheels has one message per row; each bus's frame count is
its log's; and the last body transform is the last pose of signals.csv.
"""

from __future__ import annotations

import csv
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

from mcap.reader import make_reader

ROOT = Path(__file__).resolve().parents[2]
sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, str(ROOT / "sil" / "tools"))
import export_can  # noqa: E402
import rover_scene  # noqa: E402


def read(path: Path) -> dict[str, list]:
    """Every message, decoded from JSON, by topic (in log-time order)."""
    out: dict[str, list] = defaultdict(list)
    with open(path, "rb") as fh:
        for _schema, channel, message in make_reader(fh).iter_messages(log_time_order=True):
            out[channel.topic].append((message.log_time, json.loads(message.data)))
    return out


def check_tf(tf: list, times_ns: list[int]) -> list[str]:
    per_child = defaultdict(list)
    for t, m in tf:
        per_child[m["child_frame_id"]].append(t)
    bad = []
    for body in rover_scene.BODIES:
        ts = per_child.get(body, [])
        steps = {b - a for a, b in zip(ts, ts[1:])}
        if ts != times_ns or steps != {10_000_000}:
            bad.append(f"{body}: {len(ts)} transforms for {len(times_ns)} rows, steps {sorted(steps)[:3]} ns")
    print(f"mcap: /tf: {len(rover_scene.BODIES)} frames x {len(times_ns)} rows, one transform each per 10 ms"
          if not bad else "mcap: /tf differs")
    return bad


def check_pose(tf: list, last: dict[str, float]) -> list[str]:
    body = [m for _t, m in tf if m["child_frame_id"] == "body"][-1]
    tr = body["translation"]
    roll, pitch, yaw = rover_scene.rpy_of_quat(body["rotation"])
    got = (tr["x"], tr["y"], tr["z"], roll, pitch, yaw)
    want = tuple(last[k] for k in ("x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "heading_rad"))
    err = max(abs(math.remainder(a - b, 2 * math.pi)) if i >= 3 else abs(a - b)
              for i, (a, b) in enumerate(zip(got, want)))
    print(f"mcap: final pose x {got[0]:.6f} y {got[1]:.6f} z {got[2]:.6f} heading {got[5]:.6f}, "
          f"largest difference to signals.csv {err:.2e}")
    return [] if err < 1e-9 else [f"final pose differs from signals.csv by {err}"]


def main(argv: list[str]) -> int:
    run_dir, path = Path(argv[1]), Path(argv[2])
    with open(run_dir / "signals.csv", newline="", encoding="ascii") as fh:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]
    times_ns = [round(r["t_s"] * 1e9) for r in rows]
    topics = read(path)
    bad = check_tf(topics["/tf"], times_ns) + check_pose(topics["/tf"], rows[-1])
    ids = {e["id"] for _t, m in topics["/scene"] for e in m["entities"]}
    if not {"body", "terrain", "wheel_FL"} <= ids:
        bad.append(f"scene lacks the rover or the terrain: {sorted(ids)}")
    print(f"mcap: /scene: {len(topics['/scene'])} update(s), {len(ids)} entities")
    if len(topics["/wheels"]) != len(rows):
        bad.append(f"/wheels: {len(topics['/wheels'])} messages for {len(rows)} rows")
    for bus, log, _dbc, _chan in export_can.BUSES:
        n = sum(1 for _ in export_can.read_log(export_can.log_path(run_dir, log)))
        print(f"mcap: /can/{bus}: {len(topics[f'/can/{bus}'])} frames, {log}: {n}")
        if n != len(topics[f"/can/{bus}"]):
            bad.append(f"/can/{bus} frame count")
    for b in bad:
        print("mcap: FAIL " + b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
