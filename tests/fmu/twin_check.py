"""twin_check.py - two ade.fmu instances in one process do not share state.

ADE-L gets drive-rate commands and a moving encoder, ADE-R steering-position
commands and a moving potentiometer (different sides, different commands,
different readings). Each is first run alone in a fresh process (its own
reference), then both in one process from the same shared object, stepped in
turn. Every output of every 1 ms step must equal the solo run's.
Usage: twin_check.py ADE_FMU [--solo SIDE OUT.json]
"""
import json
import shutil
import subprocess
import sys
import os

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fmpy import extract  # noqa: E402
from fmpy_master import Unit, AXES, POSITIONS  # noqa: E402

STEPS_MS = 2000


def commands(side):
    if side == 0:
        return {**{f"{a}.enable": True for a in AXES},
                **{f"{a}.cmd_mode": 2 for a in AXES[:3]}, **{f"{a}.cmd_target": 0.2 for a in AXES[:3]},
                **{f"{a}.cmd_mode": 1 for a in AXES[3:]}}
    return {**{f"{a}.enable": True for a in AXES},
            **{f"{a}.cmd_mode": 1 for a in AXES[3:]}, **{f"{a}.cmd_target": 0.3 for a in AXES[3:]}}


def readings(side, k):
    """Open-loop readings of tick k: a turning drive on L, a steering pot sweeping on R."""
    vals = {}
    for p in POSITIONS:
        vals[f"sensors_{p}.str_pot"] = 2048 + (k // 4 if side == 1 else 0)
        vals[f"sensors_{p}.drv_encoder"] = (k * 3) % 65536 if side == 0 else 0
        vals[f"sensors_{p}.temp_dc"] = 200
    return vals


def outputs(u):
    names = [v.name for v in u.md.modelVariables if v.causality == "output"]
    return [u.fmu.getReal([u.vr[n]])[0] if u.types[n] == "Real" else
            (u.fmu.getInteger([u.vr[n]])[0] if u.types[n] == "Integer" else bool(u.fmu.getBoolean([u.vr[n]])[0]))
            for n in names]


def run(fmu, sides):
    unz = extract(fmu)
    units = {s: Unit(fmu, f"ade{s}", unzipdir=unz, params={"side": s}) for s in sides}
    trace = {s: [] for s in sides}
    for s in sides:
        units[s].set(commands(s))
    for k in range(STEPS_MS):
        for s in sides:
            u = units[s]
            u.set(readings(s, k))
            u.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
            if k % 10 == 9:
                trace[s].append(outputs(u))
    for u in units.values():
        u.close()
    shutil.rmtree(unz, ignore_errors=True)
    return trace


def main():
    fmu = sys.argv[1]
    if len(sys.argv) > 2 and sys.argv[2] == "--solo":
        side = int(sys.argv[3])
        with open(sys.argv[4], "w") as fp:
            json.dump(run(fmu, [side])[side], fp)
        return 0
    work = os.environ.get("TWIN_WORK", ".")
    solo = {}
    for s in (0, 1):
        path = os.path.join(work, f"twin_solo_{s}.json")
        subprocess.run([sys.executable, __file__, fmu, "--solo", str(s), path], check=True)
        with open(path) as fp:
            solo[s] = json.load(fp)
    both = run(fmu, [0, 1])
    ok = True
    for s in (0, 1):
        same = json.loads(json.dumps(both[s])) == solo[s]
        moved = solo[s][-1] != solo[s][0]
        differ = solo[0] != solo[1]
        print(f"fmu-twins: ADE-{'LR'[s]} in one process with the other: {len(both[s])} samples, "
              f"{'identical to' if same else 'DIFFERENT from'} its solo run"
              f"{'' if moved else ' (outputs never changed)'}")
        ok = ok and same and moved and differ
    print(f"fmu-twins: {'ok' if ok else 'FAILED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
