"""cosim_libcosim.py - a second, independent importer: libcosim (the Open
Simulation Platform's co-simulation library, through libcosimpy) runs
plant.fmu + ADE-L + ADE-R for 10 s and must agree with the fmpy master.

Both runs get the same commands, given once at t = 0 as the inputs of each
ade.fmu: every axis enabled, the OBC active, the drives at a 0.24 rad/s rate
(the ADE's own ramp, AccelLimit 0.4 rad/s^2), the steering held at 0. libcosim
steps every unit at once and then moves outputs to inputs (Jacobi), fmpy's
master in turn (ADEs then plant, fmpy_master.py), so libcosim's plant sees the
motor commands 1 ms later; the figures (distance, mean wheel rates over
[5, 10] s) must agree within 0.5 %.
Usage: cosim_libcosim.py FMU_DIR
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fmpy import read_model_description  # noqa: E402
from fmpy_master import Rover, WHEELS, SIDE_WHEELS, POSITIONS, SENSOR_FIELDS, AXES  # noqa: E402

END_S, SAMPLE_MS, WINDOW = 10.0, 10, (5.0, 10.0)
TOL_PCT = 0.5


def commands():
    c = {"obc_mode": 1}
    for a in AXES:
        c[f"{a}.enable"] = True
    for a in AXES[:3]:
        c.update({f"{a}.cmd_mode": 2, f"{a}.cmd_target": 0.24, f"{a}.cmd_rate_limit": 0.5,
                  f"{a}.cmd_accel_limit": 0.4})
    for a in AXES[3:]:
        c.update({f"{a}.cmd_mode": 1, f"{a}.cmd_target": 0.0, f"{a}.cmd_rate_limit": 0.2,
                  f"{a}.cmd_accel_limit": 0.5})
    return c


def figures(rows):
    dist = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(rows, rows[1:]))
    win = [r for r in rows if WINDOW[0] - 1e-9 <= r[0] <= WINDOW[1] + 1e-9]
    return dist, [sum(r[3][w] for r in win) / len(win) for w in range(6)]


def run_fmpy(d):
    rover = Rover(d)
    for s in (0, 1):
        rover.command(s, commands())
    rows = []
    while True:
        if rover.ms % SAMPLE_MS == 0:
            tr = rover.truth()
            rows.append((rover.t, tr["truth.x"], tr["truth.y"], [tr[f"truth_{w}.wheel_rate"] for w in WHEELS]))
        if rover.ms >= END_S * 1000:
            break
        rover.step(1)
    rover.close()
    return figures(rows)


def vrs(path):
    md = read_model_description(path)
    return {v.name: (v.valueReference, v.type) for v in md.modelVariables}


def connect_int(ex, *args):
    """libcosimpy 0.0.6's connect_integer_variables calls a member it never
    defines (it is stored as __connect_int_variables): call that one."""
    return ex._CosimExecution__connect_int_variables(ex._CosimExecution__ptr, *args)


def wire(ex, ip, ia, pv, av):
    for s in (0, 1):
        for w, pos in zip(SIDE_WHEELS[s], POSITIONS):
            for f in SENSOR_FIELDS:
                connect_int(ex, ip, pv[f"sensors_{w}.{f}"][0], ia[s], av[f"sensors_{pos}.{f}"][0])
        for a, ax in enumerate(AXES):
            w = f"{'drv' if a < 3 else 'str'}_{SIDE_WHEELS[s][a % 3]}"
            ex.connect_real_variables(ia[s], av[f"{ax}.motor_current"][0], ip, pv[f"{w}.current"][0])
            ex.connect_boolean_variables(ia[s], av[f"{ax}.motor_dir_positive"][0], ip, pv[f"{w}.dir_positive"][0])
            ex.connect_boolean_variables(ia[s], av[f"{ax}.motor_enable"][0], ip, pv[f"{w}.enable"][0])


def initial(ex, idx, v, values):
    for k, val in values.items():
        vr, t = v[k]
        {"Real": ex.real_initial_value, "Integer": ex.integer_initial_value,
         "Boolean": ex.boolean_initial_value, "String": ex.string_initial_value}[t](idx, vr, val)


def run_libcosim(d):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    log_output_level(CosimLogLevel.ERROR)
    pv, av = vrs(f"{d}/plant.fmu"), vrs(f"{d}/ade.fmu")
    ex = CosimExecution.from_step_size(step_size=1_000_000)
    ip = ex.add_local_slave(CosimLocalSlave(fmu_path=os.path.abspath(f"{d}/plant.fmu"), instance_name="plant"))
    ia = [ex.add_local_slave(CosimLocalSlave(fmu_path=os.path.abspath(f"{d}/ade.fmu"), instance_name=f"ade{s}"))
          for s in (0, 1)]
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    wire(ex, ip, ia, pv, av)
    initial(ex, ip, pv, {"rover": "ivbb", "seed": 1})
    for s in (0, 1):
        initial(ex, ia[s], av, {"side": s, **commands()})
    names = ["truth.x", "truth.y"] + [f"truth_{w}.wheel_rate" for w in WHEELS]
    refs = [pv[n][0] for n in names]
    rows = []
    for k in range(int(END_S * 1000 / SAMPLE_MS) + 1):
        if k > 0:
            ex.simulate_until(target_time=k * SAMPLE_MS * 1_000_000)
        else:
            ex.step()  # initialises; the observer then holds t = 1 ms
        v = obs.last_real_values(slave_index=ip, variable_references=refs)
        rows.append((k * SAMPLE_MS * 1e-3, v[0], v[1], v[2:]))
    return figures(rows[1:])


def main():
    d = sys.argv[1]
    a, b = run_fmpy(d), run_libcosim(d)
    ok = True
    e = abs(b[0] - a[0]) / a[0] * 100
    print(f"fmu-libcosim: 10 s distance libcosim {b[0]:.5f} m, fmpy {a[0]:.5f} m ({e:.3f} %)")
    ok = e <= TOL_PCT
    worst = e
    for w in range(6):
        e = abs(b[1][w] - a[1][w]) / abs(a[1][w]) * 100
        worst = max(worst, e)
        print(f"fmu-libcosim: rate {WHEELS[w]} libcosim {b[1][w]:.6f}, fmpy {a[1][w]:.6f} rad/s ({e:.3f} %)")
        ok = ok and e <= TOL_PCT
    print(f"fmu-libcosim: worst {worst:.3f} % (limit {TOL_PCT} %) {'ok' if ok else 'FAILED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
