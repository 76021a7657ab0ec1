"""rover_validation.py - rover.fmu run by fmpy's simulate_fmu for the
validation manoeuvres M1, M2 and M4 gives the figures of the harness's
validation table (heading change, radius, distance; summary.json of the
in-process `ade-sil run`) within 0.1 %.

fmpy's simulate_fmu steps a Co-Simulation FMU at its output interval, here
10 ms (the rover inside still ticks at 1 ms; the commands fall on that grid).
The scenario's commands become the FMU's input signal (step changes at the
commands' times, degrees to radians as the script parser converts them); the
figures are computed from the FMU's 10 ms outputs as sil/scenario/expect.c
computes them from the run's rows (path length, unwrapped heading
difference, algebraic least-squares circle of the window). The run's logs
(log_dir: flight.log, io.log, signals.csv) must also be byte-identical to the
in-process run's.
Usage: rover_validation.py FMU_DIR ADE_SIL WORK
"""
import json
import math
import os
import subprocess
import sys

import numpy as np
import yaml
from fmpy import simulate_fmu

SCENARIOS = ["ivbb_m1_ackermann", "ivbb_m2_point_turn", "ivbb_m4_straight"]
KINDS = ("distance", "heading_change", "radius")
TOL_PCT = 0.1
KIND_NUMBER = {"stop": 0, "straight": 1, "ackermann": 2, "generic-ackermann": 3, "point-turn": 4,
               "generic-point-turn": 5, "crab": 6}
DEG = math.pi / 180.0
PARAM = {"speed_mps": ("speed", 1.0), "heading_deg": ("heading", DEG), "rate_degps": ("yaw_rate", DEG),
         "angle_deg": ("crab_angle", DEG), "rotation_deg": ("rotation", DEG), "distance_m": ("distance", 1.0),
         "icr_x_m": ("icr_x", 1.0), "icr_y_m": ("icr_y", 1.0), "control_x_m": ("control_x", 1.0),
         "control_y_m": ("control_y", 1.0)}
INPUTS = ["enable", "manoeuvre"] + sorted({v[0] for v in PARAM.values()})


def input_signal(commands, end_s):
    """Scenario commands -> a structured array of step changes (two rows at each change)."""
    state = {n: 0 for n in INPUTS}
    state["enable"] = False
    rows = [(0.0, dict(state))]
    for c in commands:
        new = dict(rows[-1][1])
        if c.get("enable") == "all":
            new["enable"] = True
        elif "manoeuvre" in c:
            for n in INPUTS[2:]:
                new[n] = 0.0
            new["manoeuvre"] = KIND_NUMBER[c["manoeuvre"]]
            for k, v in c.items():
                if k in PARAM:
                    new[PARAM[k][0]] = float(v) * PARAM[k][1]
        else:
            raise ValueError(f"command not translated: {c}")
        t = float(c["at"])
        if t == 0.0:  # a command at 0 is the initial input, not a step at 0
            rows[-1] = (0.0, new)
            continue
        if t > rows[-1][0]:
            rows.append((t, dict(rows[-1][1])))
        rows.append((t, new))
    rows.append((end_s, dict(rows[-1][1])))
    dt = [("time", float), ("enable", bool), ("manoeuvre", np.int32)] + [(n, float) for n in INPUTS[2:]]
    return np.array([tuple([t] + [r[n] for n in INPUTS]) for t, r in rows], dtype=dt)


def fit_circle(x, y):
    mx, my = np.mean(x), np.mean(y)
    u, v = x - mx, y - my
    a = np.array([[np.sum(u * u), np.sum(u * v), np.sum(u)], [np.sum(u * v), np.sum(v * v), np.sum(v)],
                  [np.sum(u), np.sum(v), len(u)]])
    b = -np.array([np.sum(u * (u * u + v * v)), np.sum(v * (u * u + v * v)), np.sum(u * u + v * v)])
    s = np.linalg.solve(a, b)
    cx, cy = -s[0] / 2, -s[1] / 2
    return math.sqrt(cx * cx + cy * cy - s[2])


def figure(kind, t, x, y, heading, window):
    i0 = int(np.searchsorted(t, window[0] - 1e-9))
    i1 = int(np.searchsorted(t, window[1] + 1e-9)) - 1
    if kind == "distance":
        return float(np.sum(np.hypot(np.diff(x[i0:i1 + 1]), np.diff(y[i0:i1 + 1]))))
    if kind == "heading_change":
        return float((heading[i1] - heading[i0]) / DEG)
    return fit_circle(x[i0:i1 + 1], y[i0:i1 + 1])


def same_logs(name, a, b):
    """rover.fmu's log_dir against the in-process run's outputs, byte for byte."""
    ok = True
    for f in ("flight.log", "io.log", "signals.csv"):
        with open(os.path.join(a, f), "rb") as fa, open(os.path.join(b, f), "rb") as fb:
            same = fa.read() == fb.read()
        print(f"fmu-rover: {name}: {f} {'byte-identical to' if same else 'DIFFERS from'} the in-process run's")
        ok = ok and same
    return ok


def check(name, fmu_dir, sil, work):
    path = f"sil/scenarios/validation/{name}.yaml"
    with open(path) as fp:
        sc = yaml.safe_load(fp)
    out = os.path.join(work, f"{name}-inprocess")
    subprocess.run([sil, "run", path, "--out", out, "--no-report", "--quiet", "--io-log"], check=True)
    with open(os.path.join(out, "summary.json")) as fp:
        summary = json.load(fp)
    end = float(sc["duration_s"])
    logs = os.path.join(work, f"{name}-rover-fmu")
    r = simulate_fmu(os.path.join(fmu_dir, "rover.fmu"), stop_time=end, step_size=0.001, output_interval=0.01,
                     input=input_signal(sc["commands"], end),
                     start_values={"rover": sc["rover"], "seed": sc["seed"], "log_dir": logs},
                     output=["x", "y", "heading_unwrapped"])
    ok = same_logs(summary["name"], out, logs)
    for e in summary["expectations"]:
        if e["kind"] not in KINDS:
            continue
        got = figure(e["kind"], r["time"], r["x"], r["y"], r["heading_unwrapped"], e["window_s"])
        err = abs(got - e["value"]) / abs(e["value"]) * 100
        good = err <= TOL_PCT
        ok = ok and good
        print(f"fmu-rover: {summary['name']}: {e['kind']} {got:.6g} {e['unit']} rover.fmu vs {e['value']:.6g} "
              f"in-process ({err:.4f} %, limit {TOL_PCT} %) {'ok' if good else 'FAILED'}")
    return ok


def main():
    fmu_dir, sil, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    ok = all([check(n, fmu_dir, sil, work) for n in SCENARIOS])
    print(f"fmu-rover: {'ok' if ok else 'FAILED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
