"""Synthetic SIL run folders for the tool tests: no C harness needed.

The run is an M1-like Ackermann circle (radius R about (0, -R)) after a
steering phase, sampled at a chosen rate, with seeded noise on the currents.
The numbers only need to look like a run; the tests check the tools, not the
physics.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

import numpy as np

WHEELS = ("FL", "FR", "ML", "MR", "RL", "RR")

BASE_COLUMNS = ["t_s", "x_m", "y_m", "z_m", "heading_rad", "roll_rad", "pitch_rad",
                "cm_x_m", "cm_y_m", "bogie_l_rad", "bogie_r_rad", "bogie_rear_rad"]
WHEEL_QUANTITIES = ["steer_{}_rad", "steer_ref_{}_rad", "rate_{}_radps", "rate_ref_{}_radps",
                    "drv_current_{}_a", "str_current_{}_a"]


def column_names() -> list[str]:
    names = list(BASE_COLUMNS)
    for w in WHEELS:
        names += [q.format(w) for q in WHEEL_QUANTITIES]
    names.append("seq_state")
    return names


def signal_columns(duration_s: float = 20.0, rate_hz: float = 50.0, radius_m: float = 1.0,
                   steer_time_s: float = 4.0, seed: int = 1) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration_s, 1.0 / rate_hz)
    moving = t >= steer_time_s
    yaw_rate = -0.0246  # rad/s, M1's -1.408 deg/s
    phi = np.where(moving, yaw_rate * (t - steer_time_s), 0.0)
    # Clockwise circle about (0, -R) starting at the origin heading +x.
    x = radius_m * np.sin(-phi)
    y = -radius_m + radius_m * np.cos(phi)
    cols: dict[str, np.ndarray] = {
        "t_s": t, "x_m": x, "y_m": y, "z_m": np.full_like(t, 0.3),
        "heading_rad": np.arctan2(np.sin(phi), np.cos(phi)),
        "roll_rad": np.zeros_like(t), "pitch_rad": np.zeros_like(t),
        "cm_x_m": x + 0.01, "cm_y_m": y,
        "bogie_l_rad": np.zeros_like(t), "bogie_r_rad": np.zeros_like(t),
        "bogie_rear_rad": np.zeros_like(t),
    }
    steer_targets = np.radians([-23.63, -60.27, 0.0, 0.0, 23.63, 60.27])
    rate_targets = [0.3434, 0.1585, 0.3146, 0.0786, 0.3434, 0.1585]
    ramp = np.clip(t / steer_time_s, 0.0, 1.0)
    for w, s_ref, r_ref in zip(WHEELS, steer_targets, rate_targets):
        cols[f"steer_{w}_rad"] = s_ref * ramp
        cols[f"steer_ref_{w}_rad"] = np.full_like(t, s_ref)
        cols[f"rate_{w}_radps"] = np.where(moving, r_ref, 0.0)
        cols[f"rate_ref_{w}_radps"] = np.where(moving, r_ref, 0.0)
        cols[f"drv_current_{w}_a"] = np.where(moving, 0.4, 0.0) + rng.normal(0.0, 0.02, t.size)
        cols[f"str_current_{w}_a"] = np.where(moving, 0.0, 0.3) + rng.normal(0.0, 0.02, t.size)
    cols["seq_state"] = np.where(moving, 3.0, 2.0)
    return cols


def write_signals(run_dir: Path, columns: dict[str, np.ndarray] | None = None,
                  names: list[str] | None = None) -> Path:
    columns = columns if columns is not None else signal_columns()
    names = names if names is not None else column_names()
    path = run_dir / "signals.csv"
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(names)
        n = len(columns["t_s"])
        table = np.column_stack([columns[c] for c in names])
        for i in range(n):
            w.writerow(["%d" % v if c == "seq_state" else "%.6f" % v
                        for c, v in zip(names, table[i])])
    return path


def summary(name: str = "M1 Ackermann", value: float = 1.003, passed: bool = True,
            n_events: int = 3) -> dict[str, Any]:
    return {
        "scenario": "sil/scenarios/ivbb_m1_ackermann.yaml", "name": name,
        "description": "Ackermann 3 cm/s, phi = -35 deg <check escaping>",
        "rover": "ivbb", "seed": 1, "pass": passed, "duration_s": 200.0, "wall_s": 1.9,
        "rtf": 105.3,
        "versions": {"ade_sil": "0.1.0", "firmware": "0.1", "ode": "0.16.2",
                     "flight_dbc": "abc123", "sil_io_dbc": "def456"},
        "expectations": [
            {"name": "trajectory radius", "kind": "radius", "value": value, "expected": 1.0,
             "tolerance": 0.02, "unit": "m", "pass": passed, "window_s": [60.0, 200.0],
             "reference": {"seed_rover": "trajectory diameter equal", "seed_simulation": "same",
                           "truth": 1.0}},
            {"name": "heading change", "kind": "heading_change", "value": -170.2,
             "expected": -169.0, "tolerance": 5.0, "unit": "deg", "pass": True},
        ],
        "metrics": {"flight_bus_load_percent": 12.1, "io_bus_load_percent": 40.2,
                    "distance_m": 2.9, "heading_change_deg": -170.2, "deadline_misses": 0,
                    "fit_center_x_m": 0.0, "fit_center_y_m": -1.0, "fit_radius_m": value},
        "events": [{"t_s": 0.05 + i, "what": "STEER" if i % 2 == 0 else "MOVE",
                    "why": "NEW_MANOEUVRE"} for i in range(n_events)],
    }


def write_summary(run_dir: Path, doc: dict[str, Any] | None = None) -> Path:
    path = run_dir / "summary.json"
    path.write_text(json.dumps(doc if doc is not None else summary(), indent=2), encoding="utf-8")
    return path


def make_run(run_dir: Path, **summary_kw: Any) -> Path:
    run_dir.mkdir(parents=True, exist_ok=True)
    write_signals(run_dir)
    write_summary(run_dir, summary(**summary_kw))
    return run_dir


# ---------------------------------------------------------------- CAN logs

# A two-message database of our own, so the decode tests do not move when the
# project's DBCs grow: one classic 8-byte message, one CAN FD 48-byte message.
TEST_DBC = '''VERSION "tools test"

NS_ :
	BA_DEF_
	BA_
	BA_DEF_DEF_

BS_:

BU_: A B

BO_ 256 CMD_TEST: 8 A
 SG_ Target : 0|16@1- (0.001,0) [-32.768|32.767] "rad" B
 SG_ Alive : 16|4@1+ (1,0) [0|15] "" B

BO_ 32 SENSORS_TEST: 48 B
 SG_ Tick : 0|32@1+ (1,0) [0|4294967295] "" A
 SG_ Pot : 32|16@1+ (1,0) [0|4095] "counts" A

BO_ 768 STATUS_TEST: 8 B
 SG_ State : 0|8@1+ (1,0) [0|255] "" A

BA_DEF_ BO_ "GenMsgCycleTime" INT 0 65535;
BA_DEF_ BO_ "VFrameFormat" ENUM "StandardCAN","ExtendedCAN","reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved","StandardCAN_FD","ExtendedCAN_FD";
BA_DEF_DEF_ "GenMsgCycleTime" 0;
BA_DEF_DEF_ "VFrameFormat" "StandardCAN";
BA_ "GenMsgCycleTime" BO_ 256 50;
BA_ "GenMsgCycleTime" BO_ 32 1;
BA_ "VFrameFormat" BO_ 32 14;
BA_ "GenMsgCycleTime" BO_ 768 100;
'''


def write_test_dbc(path: Path) -> Path:
    path.write_text(TEST_DBC, encoding="ascii")
    return path


def log_line(t_s: float, ifname: str, frame_id: int, data: bytes, fd_flags: int | None = None,
             extended: bool = False) -> str:
    ident = f"{frame_id:08X}" if extended else f"{frame_id:03X}"
    sep = "#" if fd_flags is None else f"##{fd_flags:X}"
    return f"({t_s:017.6f}) {ifname} {ident}{sep}{data.hex().upper()}"


def good_log_lines(n_ticks: int = 10, ifname: str = "io", seed: int = 1) -> list[str]:
    """Valid frames for TEST_DBC: per tick one FD sensor frame and one classic command."""
    rng = np.random.default_rng(seed)
    lines = []
    for tick in range(n_ticks):
        t = 0.001 * tick
        sensors = tick.to_bytes(4, "little") + int(rng.integers(0, 4096)).to_bytes(2, "little")
        lines.append(log_line(t, ifname, 0x020, sensors + bytes(42), fd_flags=1))
        cmd = int(rng.integers(-30000, 30000)).to_bytes(2, "little", signed=True)
        lines.append(log_line(t + 0.00012, ifname, 0x100, cmd + bytes([tick % 16]) + bytes(5)))
    lines.append(log_line(0.5, ifname, 0x300, bytes(8)))
    return lines


def write_log(path: Path, lines: list[str]) -> Path:
    path.write_text("".join(line + "\n" for line in lines), encoding="ascii")
    return path
