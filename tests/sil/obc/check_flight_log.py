#!/usr/bin/env python3
"""Checks an obc-emu flight.log (candump -l) with cantools.

usage: check_flight_log.py DBC LOG IK_JSON [--tol-rad T] [--rate-tol FRACTION]

1. every line of the log parses and decodes with the DBC (no unknown ID):
   prints "decoded N frames, 0 failed" and fails on any failure;
2. steer-then-drive in the logged telemetry: no |TM_DRV_* Rate| above
   RATE_EPS before every TM_STR_* Position is within --tol-rad of the
   steering target of IK_JSON (the obc-emu ik output for the same manoeuvre);
3. afterwards every wheel drives at its IK rate within --rate-tol (median of
   the samples above half the target, so the ramps do not count).
"""
import json
import sys

import cantools
from cantools import logreader

WHEELS = ["FL", "FR", "ML", "MR", "RL", "RR"]
RATE_EPS = 0.01  # rad/s: a wheel rolling slower than this is not driving


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    dbc, log, ik_path = argv[1:4]
    tol_rad, rate_tol = 0.0175, 0.03
    rest = argv[4:]
    for i in range(0, len(rest) - 1, 2):
        if rest[i] == "--tol-rad":
            tol_rad = float(rest[i + 1])
        elif rest[i] == "--rate-tol":
            rate_tol = float(rest[i + 1])
    db = cantools.database.load_file(dbc)
    with open(ik_path) as f:
        ik = json.load(f)
    parser = logreader.Parser()
    decoded, failed = 0, 0
    frames = []
    with open(log) as f:
        for line in f:
            entry = parser.parse(line.strip())
            if entry is None:
                failed += 1
                continue
            try:
                msg = db.get_message_by_frame_id(entry.frame_id)
                sig = msg.decode(entry.data, decode_choices=False)
            except Exception:  # unknown ID or bad payload: count it
                failed += 1
                continue
            decoded += 1
            ts = entry.timestamp
            # candump -l timestamps come back as datetimes: seconds since the epoch = sim time
            frames.append((ts.timestamp() if hasattr(ts, "timestamp") else float(ts), msg.name, sig))
    print(f"decoded {decoded} frames, {failed} failed")
    if failed or decoded == 0:
        return 1
    steer = {w: None for w in WHEELS}
    rate = {w: 0.0 for w in WHEELS}
    aligned_at = None
    moving = {w: [] for w in WHEELS}
    for t, name, sig in frames:
        if not name.startswith("TM_"):
            continue
        kind, wheel = name[3:6], name[7:]
        if kind == "STR":
            steer[wheel] = sig["Position"]
        else:
            rate[wheel] = sig["Rate"]
        all_aligned = all(steer[w] is not None and
                          abs(steer[w] - ik["steer_rad"][i]) <= tol_rad
                          for i, w in enumerate(WHEELS))
        if aligned_at is None:
            if all_aligned:
                aligned_at = t
            elif kind == "DRV" and abs(rate[wheel]) > RATE_EPS:
                print(f"FAIL: {wheel} drives at {rate[wheel]:.4f} rad/s at t = {t:.3f} s "
                      "before every wheel is steered", file=sys.stderr)
                return 1
        elif kind == "DRV":
            moving[wheel].append(abs(rate[wheel]))
    if aligned_at is None:
        print("FAIL: the wheels never reached their steering targets", file=sys.stderr)
        return 1
    print(f"steering within {tol_rad} rad of the IK targets at t = {aligned_at:.3f} s")
    ok = True
    for i, w in enumerate(WHEELS):
        want = abs(ik["rate_radps"][i])
        # the driving phase: samples above half the target (ramps excluded)
        run = sorted(r for r in moving[w] if r > 0.5 * want)
        got = run[len(run) // 2] if run else 0.0
        err = abs(got - want) / want
        print(f"  {w}: median driving rate {got:.4f} rad/s over {len(run)} frames, "
              f"IK {want:.4f} rad/s, error {100 * err:.2f} %")
        ok = ok and err <= rate_tol
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
