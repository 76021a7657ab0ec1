"""validate_fmus.py - every FMU of build/fmu/ passes fmpy's validation, and
fails cleanly (a logged message, an error status, the host process alive) on a
bad resource folder or a bad parameter (issue 17, Build item 4).
Usage: validate_fmus.py FMU_DIR
"""
import os
import shutil
import sys
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, \
    fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, calloc, free
from fmpy.validation import validate_fmu

MODELS = ["plant", "ade", "rover"]
messages = []
unzipped = []


def unzip(path):
    unzipped.append(extract(path))
    return unzipped[-1]


def _logger(env, name, status, category, message):
    messages.append(message.decode(errors="replace"))


def callbacks():
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(_logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    return cb


def slave(path, unzipdir):
    md = read_model_description(path)
    return FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                     instanceName="check"), md


def bad_resources(path):
    unz = unzip(path)
    shutil.rmtree(os.path.join(unz, "resources"))
    s, _ = slave(path, unz)
    n = len(messages)
    try:
        s.instantiate(callbacks=CB)
        return False, "instantiated without resources"
    except Exception:
        return len(messages) > n, messages[-1] if len(messages) > n else "no message"


def bad_parameter(path, name, value):
    s, md = slave(path, unzip(path))
    vr = {v.name: (v.valueReference, v.type) for v in md.modelVariables}[name]
    s.instantiate(callbacks=CB)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    {"String": s.setString, "Integer": s.setInteger}[vr[1]]([vr[0]], [value])
    n = len(messages)
    try:
        s.exitInitializationMode()
        return False, "accepted"
    except Exception:
        return len(messages) > n, messages[-1] if len(messages) > n else "no message"
    finally:
        s.freeInstance()


def terrain_from_scenario(path, scenario):
    """plant.fmu on a scenario file's terrain (a side slope): the rover settles tilted
    and the slope's pull shows in the lateral contact forces."""
    s, md = slave(path, unzip(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.instantiate(callbacks=CB)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setString([vr["rover"], vr["terrain"]], ["exomars", scenario])
    try:
        s.exitInitializationMode()
        t = 0.0
        while t < 2.0 - 1e-9:
            s.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
            t += 0.01
        roll, pitch = s.getReal([vr["truth.roll"], vr["truth.pitch"]])
        lat = s.getReal([vr[f"truth_{w}.lat_force"] for w in ("FL", "ML", "RL", "FR", "MR", "RR")])
        tilt = max(abs(roll), abs(pitch))
        good = tilt > 0.05 and max(abs(f) for f in lat) > 1.0
        return good, f"tilt {tilt:.3f} rad, largest lateral force {max(abs(f) for f in lat):.1f} N"
    except Exception as e:
        return False, f"refused: {e} {messages[-1] if messages else ''}"
    finally:
        s.freeInstance()


CB = callbacks()


def main():
    d = sys.argv[1]
    ok = True
    for m in MODELS:
        problems = validate_fmu(os.path.join(d, f"{m}.fmu"))
        print(f"fmu-validate: {m}.fmu: {len(problems)} problems" + "".join(f"\n  {p}" for p in problems))
        ok = ok and not problems
    checks = [("plant.fmu without resources/", bad_resources(os.path.join(d, "plant.fmu"))),
              ("ade.fmu without resources/", bad_resources(os.path.join(d, "ade.fmu"))),
              ("plant.fmu rover=nosuch", bad_parameter(os.path.join(d, "plant.fmu"), "rover", "nosuch")),
              ("plant.fmu terrain=mars", bad_parameter(os.path.join(d, "plant.fmu"), "terrain", "mars")),
              ("ade.fmu side=7", bad_parameter(os.path.join(d, "ade.fmu"), "side", 7)),
              ("rover.fmu without resources/", bad_resources(os.path.join(d, "rover.fmu"))),
              ("rover.fmu rover=nosuch", bad_parameter(os.path.join(d, "rover.fmu"), "rover", "nosuch"))]
    checks.append(("plant.fmu terrain=/nonexistent.yaml",
                   bad_parameter(os.path.join(d, "plant.fmu"), "terrain", "/nonexistent/terrain.yaml")))
    slope = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "sil", "scenarios",
                         "exomars_crab_side_slope.yaml")
    good, msg = terrain_from_scenario(os.path.join(d, "plant.fmu"), os.path.abspath(slope))
    print(f"fmu-validate: plant.fmu terrain from a scenario (side slope): {'ok' if good else 'FAILED'}: {msg}")
    ok = ok and good
    for what, (good, msg) in checks:
        print(f"fmu-validate: {what}: {'refused, logged' if good else 'NOT refused'}: {msg}")
        ok = ok and good
    for u in unzipped:
        shutil.rmtree(u, ignore_errors=True)
    print(f"fmu-validate: {'ok' if ok else 'FAILED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
