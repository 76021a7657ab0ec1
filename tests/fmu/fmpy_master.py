"""fmpy_master.py - a co-simulation master (fmpy as the importer) of plant.fmu
and two ade.fmu (ADE-L, ADE-R), wired as the SIL I/O bus wires them:

  at each communication point t: the plant's SENSORS_* outputs -> each ADE's
  sensor inputs, the OBC's command inputs due by t -> each ADE, one ADE step
  of h, its motor outputs -> the plant, one plant step of h.

That is the harness's tick order (sil/harness/harness.h: sensors at t, ADE
step k, MOTOR of tick k applied through the plant step of tick k), so at
h = 1 ms the coupling is the in-process one.
"""
import shutil

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2Boolean, fmi2Integer, fmi2Real, fmi2ValueReference

WHEELS = ["FL", "FR", "ML", "MR", "RL", "RR"]
SIDE_WHEELS = {0: ["FL", "ML", "RL"], 1: ["FR", "MR", "RR"]}
POSITIONS = ["front", "middle", "rear"]
SENSOR_FIELDS = ["drv_encoder", "str_pot", "str_rate", "drv_current_ma", "str_current_ma",
                 "temp_dc", "drv_voltage_mv"]
AXES = ["drv_front", "drv_middle", "drv_rear", "str_front", "str_middle", "str_rear"]


class Unit:
    """One instantiated FMU with its value references by name."""

    def __init__(self, fmu_path, name, unzipdir=None, params=None):
        self.md = read_model_description(fmu_path)
        self.owns_dir = unzipdir is None
        self.unzipdir = unzipdir or extract(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.set(params or {})
        self.fmu.exitInitializationMode()

    def set(self, values):
        by_type = {}
        for k, v in values.items():
            by_type.setdefault(self.types[k], ([], []))
            by_type[self.types[k]][0].append(self.vr[k])
            by_type[self.types[k]][1].append(v)
        for t, (vrs, vals) in by_type.items():
            {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger,
             "Boolean": self.fmu.setBoolean, "String": self.fmu.setString}[t](vrs, vals)

    def vrs(self, names):
        return [self.vr[n] for n in names]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        if self.owns_dir:
            shutil.rmtree(self.unzipdir, ignore_errors=True)


class Link:
    """Output values of one unit to inputs of another through one buffer,
    built once (fmpy's getX/setX build their arrays on every call; a 110 s run
    at 1 ms makes a million of these transfers)."""

    KINDS = {"Real": (fmi2Real, "Real"), "Integer": (fmi2Integer, "Integer"), "Boolean": (fmi2Boolean, "Boolean")}

    def __init__(self, src, src_vrs, dst, dst_vrs, kind):
        ctype, name = self.KINDS[kind]
        n = len(src_vrs)
        self.n, self.src, self.dst = n, src.fmu, dst.fmu
        self.svr = (fmi2ValueReference * n)(*src_vrs)
        self.dvr = (fmi2ValueReference * n)(*dst_vrs)
        self.buf = (ctype * n)()
        self.get = getattr(self.src, f"fmi2Get{name}")
        self.put = getattr(self.dst, f"fmi2Set{name}")

    def move(self):
        self.get(self.src.component, self.svr, self.n, self.buf)
        self.put(self.dst.component, self.dvr, self.n, self.buf)


class Rover:
    """plant.fmu + ADE-L + ADE-R; step(h) advances all three by h."""

    def __init__(self, fmu_dir, rover="ivbb", seed=1):
        self.plant = Unit(f"{fmu_dir}/plant.fmu", "plant", params={"rover": rover, "seed": seed})
        unz = self.ade_dir = extract(f"{fmu_dir}/ade.fmu")
        self.ade = [Unit(f"{fmu_dir}/ade.fmu", f"ade{s}", unzipdir=unz, params={"side": s}) for s in (0, 1)]
        self.ms = 0
        self._wire()

    def _wire(self):
        p = self.plant
        ade_sens = [f"sensors_{pos}.{f}" for pos in POSITIONS for f in SENSOR_FIELDS]
        # Plant inputs of ADE side s, axis a: drv_<wheel> for a < 3, str_<wheel> for a >= 3.
        names = lambda s, f: [f"{'drv' if a < 3 else 'str'}_{SIDE_WHEELS[s][a % 3]}.{f}" for a in range(6)]
        self.sensors, self.motors = [], []
        for s, a in enumerate(self.ade):
            sens = p.vrs([f"sensors_{w}.{f}" for w in SIDE_WHEELS[s] for f in SENSOR_FIELDS])
            self.sensors.append(Link(p, sens, a, a.vrs(ade_sens), "Integer"))
            self.motors.append([
                Link(a, a.vrs([f"{ax}.motor_current" for ax in AXES]), p, p.vrs(names(s, "current")), "Real"),
                Link(a, a.vrs([f"{ax}.motor_dir_positive" for ax in AXES]), p, p.vrs(names(s, "dir_positive")),
                     "Boolean"),
                Link(a, a.vrs([f"{ax}.motor_enable" for ax in AXES]), p, p.vrs(names(s, "enable")), "Boolean")])
        self.truth_names = ["truth.x", "truth.y", "truth.yaw"] + [f"truth_{w}.wheel_rate" for w in WHEELS] + \
            [f"truth_{w}.steer_angle" for w in WHEELS]
        self.truth_vr = p.vrs(self.truth_names)

    def command(self, side, values):
        if values:
            self.ade[side].set(values)

    @property
    def t(self):
        return self.ms * 1e-3

    def step(self, ms):
        h, pf = ms * 1e-3, self.plant.fmu
        for link in self.sensors:
            link.move()
        for s, a in enumerate(self.ade):
            a.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
            for link in self.motors[s]:
                link.move()
        pf.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.ms += ms

    def truth(self):
        return dict(zip(self.truth_names, self.plant.fmu.getReal(self.truth_vr)))

    def close(self):
        for u in [self.plant] + self.ade:
            u.close()
        shutil.rmtree(self.ade_dir, ignore_errors=True)
