"""cosim_m4.py - the FMUs against the in-process SIL (make test-fmu, issue 17).

1. `ade-sil run` of the validation scenario M4 (sil/scenarios/validation/
   ivbb_m4_straight.yaml) in-process: the reference, and its flight.log gives
   the OBC's commands to each ADE (obc_timeline.py).
2. fmpy master (fmpy_master.py): plant.fmu + ADE-L + ADE-R fed those commands,
   at a 1 ms and a 10 ms communication step. Distance (path length of the
   rover origin, 10 ms samples) and the mean wheel rates over [10, 95] s must
   be within 0.5 % (1 ms) and 2 % (10 ms) of the in-process run.
3. Two ade.fmu instances in one process do not share state: ADE-L and ADE-R
   with different commands, stepped interleaved in one process, give the same
   outputs as each alone in a fresh process (twin_check.py).
Prints one line per figure; exit 1 when a check fails.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import obc_timeline  # noqa: E402
from fmpy_master import Rover, WHEELS  # noqa: E402

SCENARIO = "sil/scenarios/validation/ivbb_m4_straight.yaml"
DURATION_S = 110.0
RATE_WINDOW = (10.0, 95.0)


def figures(rows):
    """rows: (t, x, y, rates[6]) every 10 ms -> distance, mean rates in RATE_WINDOW."""
    dist = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(rows, rows[1:]))
    win = [r for r in rows if RATE_WINDOW[0] - 1e-9 <= r[0] <= RATE_WINDOW[1] + 1e-9]
    rates = [sum(r[3][w] for r in win) / len(win) for w in range(6)]
    return dist, rates


def reference(sil, work):
    out = os.path.join(work, "m4-inprocess")
    subprocess.run([sil, "run", SCENARIO, "--out", out, "--no-report", "--quiet"], check=True)
    rows = []
    with open(os.path.join(out, "signals.csv")) as fp:
        for r in csv.DictReader(fp):
            rows.append((float(r["t_s"]), float(r["x_m"]), float(r["y_m"]),
                         [float(r[f"rate_{w}_radps"]) for w in WHEELS]))
    return out, rows


def cosim(fmu_dir, events, step_ms):
    rover = Rover(fmu_dir)
    cursors = [obc_timeline.Cursor(events[s]) for s in (0, 1)]
    rows, n = [], int(round(DURATION_S * 1000 / step_ms))
    for k in range(n + 1):
        if rover.ms % 10 == 0:
            tr = rover.truth()
            rows.append((rover.t, tr["truth.x"], tr["truth.y"], [tr[f"truth_{w}.wheel_rate"] for w in WHEELS]))
        if k == n:
            break
        for s in (0, 1):
            rover.command(s, cursors[s].due(rover.t))
        rover.step(step_ms)
    rover.close()
    return rows


def compare(label, ref, got, tol_pct):
    (d0, r0), (d1, r1) = ref, got
    worst = abs(d1 - d0) / d0 * 100
    print(f"fmu-cosim {label}: distance {d1:.5f} m vs {d0:.5f} m in-process ({worst:.3f} %)")
    ok = worst <= tol_pct
    for w, (a, b) in enumerate(zip(r0, r1)):
        e = abs(b - a) / abs(a) * 100
        print(f"fmu-cosim {label}: rate {WHEELS[w]} {b:.6f} rad/s vs {a:.6f} ({e:.3f} %)")
        ok = ok and e <= tol_pct
        worst = max(worst, e)
    print(f"fmu-cosim {label}: worst {worst:.3f} % (limit {tol_pct} %) {'ok' if ok else 'FAILED'}")
    return ok, worst


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmu", required=True)
    ap.add_argument("--sil", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--dbc", default="can_db/flight.dbc")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    ref_dir, ref_rows = reference(a.sil, a.work)
    ref = figures(ref_rows)
    events = obc_timeline.load(os.path.join(ref_dir, "flight.log"), a.dbc)
    results, ok = {}, True
    for step_ms, tol in ((1, 0.5), (10, 2.0)):
        w0 = time.time()
        got = figures(cosim(a.fmu, events, step_ms))
        good, worst = compare(f"{step_ms} ms", ref, got, tol)
        print(f"fmu-cosim {step_ms} ms: {time.time() - w0:.1f} s wall")
        results[f"{step_ms}ms"] = {"distance_m": got[0], "rates_radps": got[1], "worst_percent": worst,
                                   "limit_percent": tol, "pass": good}
        ok = ok and good
    results["inprocess"] = {"distance_m": ref[0], "rates_radps": ref[1]}
    with open(os.path.join(a.work, "cosim_m4.json"), "w") as fp:
        json.dump(results, fp, indent=2)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
