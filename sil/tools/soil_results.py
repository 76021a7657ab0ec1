#!/usr/bin/env python3
"""soil_results.py — the numbers of a rover run on soil (issue 16) from its
signals.csv: distance driven, mean slip and sinkage per wheel while moving,
rotation, and the radius of the path (least-squares circle), for the README
table. Reads only what `ade-sil run` wrote; rigid-ground runs (no soil
columns) give distance, rotation and radius only.

    sil/tools/soil_results.py OUT_DIR [OUT_DIR ...]   one JSON line per run
"""
import csv
import json
import math
import os
import sys

WHEELS = ("FL", "FR", "ML", "MR", "RL", "RR")
MOVE = 3  # seq_state of a manoeuvre in progress (signals.h)


def circle_radius(xs, ys):
    """Radius of the least-squares circle through the points (Kasa's fit)."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    u = [x - mx for x in xs]
    v = [y - my for y in ys]
    suu = sum(a * a for a in u)
    svv = sum(b * b for b in v)
    suv = sum(a * b for a, b in zip(u, v))
    suuu = sum(a ** 3 for a in u)
    svvv = sum(b ** 3 for b in v)
    suvv = sum(a * b * b for a, b in zip(u, v))
    svuu = sum(b * a * a for a, b in zip(u, v))
    det = suu * svv - suv * suv
    if abs(det) < 1e-15:
        return float("inf")
    uc = (0.5 * (suuu + suvv) * svv - 0.5 * (svvv + svuu) * suv) / det
    vc = (0.5 * (svvv + svuu) * suu - 0.5 * (suuu + suvv) * suv) / det
    return math.sqrt(uc * uc + vc * vc + (suu + svv) / n)


def summarise(out_dir):
    with open(os.path.join(out_dir, "signals.csv")) as f:
        rows = list(csv.DictReader(f))
    moving = [r for r in rows if int(r["seq_state"]) == MOVE]
    dist = sum(math.hypot(float(b["x_m"]) - float(a["x_m"]), float(b["y_m"]) - float(a["y_m"]))
               for a, b in zip(rows, rows[1:]))
    res = {
        "run": os.path.basename(out_dir.rstrip("/")),
        "distance_m": round(dist, 4),
        "rotation_deg": round(math.degrees(float(rows[-1]["heading_rad"]) - float(rows[0]["heading_rad"])), 2),
        "end_x_m": round(float(rows[-1]["x_m"]), 4),
        "end_y_m": round(float(rows[-1]["y_m"]), 4),
    }
    if len(moving) > 10:
        half = moving[len(moving) // 2:]  # the steady half of the manoeuvre
        res["path_radius_m"] = round(circle_radius([float(r["x_m"]) for r in half],
                                                   [float(r["y_m"]) for r in half]), 3)
    if "slip_FL" in rows[0] and moving:
        for key in ("slip", "sinkage"):
            col = [(key + "_%s" + ("_m" if key == "sinkage" else "")) % w for w in WHEELS]
            res["mean_" + key] = [round(sum(float(r[c]) for r in moving) / len(moving), 4) for c in col]
        res["mean_slip_all"] = round(sum(res["mean_slip"]) / len(WHEELS), 4)
        res["max_current_a"] = round(max(abs(float(r["drv_current_%s_a" % w])) for r in moving for w in WHEELS), 3)
    res["seq_states"] = sorted({int(r["seq_state"]) for r in rows})
    return res


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    for d in argv[1:]:
        print(json.dumps(summarise(d)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
