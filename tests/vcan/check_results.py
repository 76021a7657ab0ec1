#!/usr/bin/env python3
"""check_results.py RESULTS_DIR — checks what the vcan microVM wrote (tests/vcan/vm_tests.sh).

One line per check, "ok"/"FAIL", and a "vcan <check> passed failed" record per
check in $RESULTS (the test summary). Checks, for each test folder present:

  errors   a missing or down interface gives exit 2 and a message that says so
  smoke    ade-fw --realtime L and R and obc-emu --can exchanged frames: the OBC
           decoded both ADEs' telemetry, the ADEs accepted its commands, both
           stopped cleanly on SIGTERM with their counters; the ADE_STATUS frames
           carried overruns and the worst step time (as decoded by the OBC) and
           candump -l of vcan0 decodes with cantools
  short, m4, m2
           in-process and multi-process (vcan) runs: both pass, flight.log,
           io.log and signals.csv byte-identical (sha256), no MOTOR timeouts;
           candump -l of vcan0 decodes and holds exactly the frames of the
           harness's flight.log (same multiset, same order per identifier;
           timestamps and the global interleaving of ADE frames aside)
  inject   cansend frames (bad CRC, wrong length, unknown ID, replayed counter)
           injected into both ADEs' command blocks while the rover moves (the
           10 s straight, or M4 in the full set) are rejected and counted by the
           ADE that owns the identifier, exactly, as its ADE_ERRORS telemetry in
           the run's flight.log says (decoded with cantools; summary.json agrees);
           and the run passes every expectation of the scenario
  rt       ade-sil --bus vcan --realtime completes, reports late ticks and
           its worst wait, and gives the same logs as in-process
  hil      plant-only real time (ade-fw --realtime x2, obc-emu --can --scenario,
           ade-sil --realtime --external-ade --external-obc), M4 for 20 s: the
           summary reports each ADE's overruns and worst step time, equal to the
           last ADE_STATUS in flight.log, plausible against the ade-fw logs, and
           the harness's late ticks; the rover moved forward (+x); the logs
           decode with cantools
  ext      --external-ade: two runs against the same running ade-fw processes
           both give the in-process logs (ade-fw resets on a new run's tick 0)
Exit 1 if any check failed, 2 if nothing was there to check.
"""
from __future__ import annotations

import gzip
import json
import os
import re
import subprocess
import sys
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(os.environ.get("ADE_SIL_ROOT", Path(__file__).resolve().parents[2]))
PY = os.environ.get("PY", str(ROOT / ".venv/bin/python"))
RESULTS = os.environ.get("RESULTS")
FAILS = 0
COUNT = 0


def record(name: str, ok: bool, detail: str = "") -> None:
    global FAILS, COUNT
    COUNT += 1
    FAILS += 0 if ok else 1
    print(f"  {'ok' if ok else 'FAIL':6} vcan       {name}{(': ' + detail) if detail else ''}")
    if RESULTS:
        with open(RESULTS, "a") as f:
            f.write(f"vcan\t{name}\t{1 if ok else 0}\t{0 if ok else 1}\n")


def read(p: Path) -> str:
    try:
        if p.suffix == ".gz":
            return gzip.open(p, "rt").read()
        return p.read_text()
    except OSError:
        return ""


def kv(text: str, prefix: str) -> dict[str, str]:
    """key=value pairs of the first line starting with prefix."""
    for line in text.splitlines():
        if line.startswith(prefix):
            return dict(m.groups() for m in re.finditer(r"(\w+)=(\S+)", line))
    return {}


def rc(p: Path) -> int | None:
    t = read(p).strip()
    return int(t) if t.lstrip("-").isdigit() else None


def frames(text: str) -> list[tuple[str, str]]:
    out = []
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 3 and "#" in parts[2]:
            ident, data = parts[2].split("#", 1)
            out.append((ident.upper(), data.upper()))
    return out


def decode(log_text: str, tmp: Path) -> tuple[bool, str]:
    tmp.write_text(log_text)
    r = subprocess.run([PY, str(ROOT / "sil/tools/decode_check.py"), str(ROOT / "can_db/flight.dbc"), str(tmp)],
                       capture_output=True, text=True)
    tmp.unlink()
    last = (r.stdout.strip().splitlines() or [""])[-1]
    return r.returncode == 0, last


def same_frames(harness: list, wire: list) -> tuple[bool, str]:
    if Counter(harness) != Counter(wire):
        a, b = Counter(harness), Counter(wire)
        only_h = sum((a - b).values())
        only_w = sum((b - a).values())
        return False, f"{only_h} frames only in flight.log, {only_w} only on vcan0"
    ph, pw = defaultdict(list), defaultdict(list)
    for i, d in harness:
        ph[i].append(d)
    for i, d in wire:
        pw[i].append(d)
    for i in ph:
        if ph[i] != pw[i]:
            return False, f"ID {i}: same frames, different order"
    return True, f"{len(harness)} frames, {len(ph)} identifiers"


def check_errors(d: Path) -> None:
    ok = (rc(d / "missing.rc") == 2 and "no such CAN interface" in read(d / "missing.txt")
          and rc(d / "down.rc") == 2 and "interface is down" in read(d / "down.txt")
          and rc(d / "obc_missing.rc") == 2 and "no such CAN interface" in read(d / "obc_missing.txt"))
    record("errors-missing-and-down-interface", ok, read(d / "down.txt").strip()[:100])


def check_smoke(d: Path) -> None:
    obc = kv(read(d / "obc.txt"), "obc-emu: vcan0: frames_sent")
    ok = (rc(d / "obc.rc") == 0 and int(obc.get("telemetry_received", 0)) > 0 and obc.get("ade_l_valid") == "1"
          and obc.get("ade_r_valid") == "1" and int(obc.get("frames_sent", 0)) > 0)
    record("smoke-obc-emu-can-telemetry", ok,
           f"sent {obc.get('frames_sent')} received {obc.get('telemetry_received')}")
    for s in "LR":
        a = kv(read(d / f"ade_fw_{s}.log"), f"ade-fw {s}: mode=")
        ok = rc(d / f"ade_fw_{s}.rc") == 0 and int(a.get("steps", 0)) > 0 and int(a.get("accepted", 0)) > 0
        record(f"smoke-ade-fw-{s}-realtime-sigterm", ok,
               f"steps {a.get('steps')} accepted {a.get('accepted')} overruns {a.get('overruns')} "
               f"worst_step_us {a.get('worst_step_us')}")
    ok = (int(obc.get("ade_l_worst_step_us", 0)) > 0 and int(obc.get("ade_r_worst_step_us", 0)) > 0
          and "ade_l_overruns" in obc)
    record("smoke-status-overruns-worst-step", ok,
           f"ADE_STATUS overruns L {obc.get('ade_l_overruns')} R {obc.get('ade_r_overruns')}, worst step "
           f"L {obc.get('ade_l_worst_step_us')} R {obc.get('ade_r_worst_step_us')} us")
    log = read(d / "candump_vcan0.log")
    ok, msg = decode(log, d / ".decode.log") if log else (False, "no candump log")
    record("smoke-candump-decodes", ok, msg)


def verdict(out: str) -> str:
    """The run's "PASS, n/n expectations held" line (else its last line)."""
    lines = out.strip().splitlines()
    return next((l for l in lines if " expectations held" in l), lines[-1] if lines else "")


def check_pair(name: str, d: Path) -> None:
    sim, vc = read(d / "sim.sha256"), read(d / "vcan.sha256")
    record(f"{name}-in-process-pass", rc(d / "sim.rc") == 0, verdict(read(d / "sim.txt")))
    record(f"{name}-vcan-pass", rc(d / "vcan.rc") == 0, verdict(read(d / "vcan.txt")))
    hs = {l.split()[1]: l.split()[0] for l in sim.splitlines() if len(l.split()) == 2}
    hv = {l.split()[1]: l.split()[0] for l in vc.splitlines() if len(l.split()) == 2}
    for f in ("flight.log", "io.log", "signals.csv"):
        ok = f in hs and hs.get(f) == hv.get(f)
        record(f"{name}-{f}-identical", ok, (hs.get(f) or "missing")[:16])
    st = read(d / "vcan_stats.txt")
    m = re.search(r"motor_timeouts (\d+)", st)
    record(f"{name}-no-motor-timeouts", bool(m) and m.group(1) == "0", m.group(0) if m else "no vcan_stats.txt")
    wire = read(d / "candump_vcan0.log.gz")
    harness = read(d / "flight.log.gz")
    ok, msg = decode(wire, d / ".decode.log") if wire else (False, "no candump log")
    record(f"{name}-candump-decodes", ok, msg)
    ok, msg = same_frames(frames(harness), frames(wire)) if wire and harness else (False, "logs missing")
    record(f"{name}-candump-matches-flight-log", ok, msg)


def last_decoded(log_text: str, names: tuple[str, ...]) -> dict[str, dict]:
    """The last frame of each named flight.dbc message in a candump -l log, decoded with cantools."""
    import cantools  # the project's venv (make deps)
    db = cantools.database.load_file(str(ROOT / "can_db/flight.dbc"))
    want = {db.get_message_by_name(n).frame_id: n for n in names}
    last: dict[str, dict] = {}
    for ident, data in frames(log_text):
        if "#" in data:
            continue  # CAN FD: not a flight-bus frame
        fid = int(ident, 16)
        if fid in want:
            last[want[fid]] = db.decode_message(fid, bytes.fromhex(data), decode_choices=False)
    return last


ERROR_SIGNALS = {"crc": "CrcErrors", "length": "LengthErrors", "unknown": "UnknownIds"}
SUMMARY_KEYS = {"CrcErrors": "crc_errors", "LengthErrors": "length_errors", "UnknownIds": "unknown_ids",
                "CounterRepeats": "counter_repeats", "CounterJumps": "counter_jumps",
                "Overruns": "overruns", "WorstStepUs": "worst_step_us"}


def summary_json(p: Path) -> dict:
    try:
        return json.loads(read(p) or "{}")
    except json.JSONDecodeError:
        return {}


def check_inject(d: Path) -> None:
    scen, lo, hi = (read(d / "scenario.txt").split() + ["?", "0", "0"])[:3]
    scen = Path(scen).stem
    out = read(d / "vcan.txt").strip().splitlines()
    verdict = next((l for l in out if " expectations held" in l), "")
    m = re.search(r": PASS, (\d+)/(\d+) expectations held", verdict)
    record(f"inject-{scen}-run-passes", rc(d / "vcan.rc") == 0 and bool(m) and m.group(1) == m.group(2),
           (verdict or (out or [""])[-1])[:160])
    injected = [l.split() for l in read(d / "injected.txt").splitlines() if len(l.split()) == 4]
    n = Counter((side, kind) for _, side, kind, _ in injected)
    ticks = [int(t) for t, *_ in injected]
    during = bool(ticks) and min(ticks) >= int(lo) and max(ticks) < int(hi)
    record(f"inject-{scen}-during-motion", during and all(n[(s, k)] > 0 for s in "LR"
                                                           for k in ("crc", "length", "unknown", "stale")),
           f"{len(injected)} frames at ticks {min(ticks, default=0)}..{max(ticks, default=0)} "
           f"(moving {lo}..{hi}): " + ", ".join(f"{s} {k} {n[(s, k)]}" for s in "LR"
                                                for k in ("crc", "length", "unknown", "stale")))
    tm = last_decoded(read(d / "flight.log.gz"), ("ADE_ERRORS_L", "ADE_ERRORS_R"))
    summ = summary_json(d / "summary.json").get("metrics", {})
    for s in "LR":
        e = tm.get(f"ADE_ERRORS_{s}")
        if e is None:
            record(f"inject-{scen}-ade-{s}-counts", False, f"no ADE_ERRORS_{s} in flight.log")
            continue
        for kind, sig in ERROR_SIGNALS.items():
            record(f"inject-{scen}-ade-{s}-{kind}-counted", int(e[sig]) == n[(s, kind)],
                   f"ADE_ERRORS_{s}.{sig} {int(e[sig])}, injected {n[(s, kind)]}")
        # Every replayed frame is counted once: as a repeat when it reaches the ADE before
        # the next frame of its ID, as a jump after it. A rejected replay does not move the
        # receiver's counter (e2e.h), so the genuine frames after it are not counted.
        stale = int(e["CounterRepeats"]) + int(e["CounterJumps"])
        replayed = n[(s, "stale")]
        record(f"inject-{scen}-ade-{s}-stale-counter-counted", 0 < replayed == stale,
               f"ADE_ERRORS_{s}.CounterRepeats {int(e['CounterRepeats'])} + CounterJumps "
               f"{int(e['CounterJumps'])}, replayed {replayed}")
        side = summ.get(f"ade_{s.lower()}", {})
        same = all(side.get(SUMMARY_KEYS[sig]) == int(e[sig]) for sig in
                   ("CrcErrors", "LengthErrors", "UnknownIds", "CounterRepeats", "CounterJumps"))
        record(f"inject-{scen}-ade-{s}-summary-from-telemetry", same and side.get("errors_frames", 0) > 0,
               f"summary.json ade_{s.lower()}: crc {side.get('crc_errors')} length {side.get('length_errors')} "
               f"unknown {side.get('unknown_ids')} ({side.get('errors_frames')} ADE_ERRORS frames)")
    a = kv(read(d / "ade_fw_L.log"), "ade-fw L: mode=")
    record(f"inject-{scen}-ade-fw-log-agrees", int(a.get("crc_errors", -1)) == n[("L", "crc")],
           f"ade_fw_L.log crc_errors {a.get('crc_errors')} (stderr counters, not the telemetry)")


def check_hil(d: Path) -> None:
    summ = summary_json(d / "summary.json")
    met = summ.get("metrics", {})
    sil = read(d / "sil.txt").strip().splitlines()
    ok = rc(d / "sil.rc") in (0, 1) and summ.get("transport") == "vcan-realtime-plant-only" \
        and abs(float(summ.get("simulated_s", 0)) - 20.0) < 1e-6
    record("hil-plant-only-run-completes", ok,
           f"exit {rc(d / 'sil.rc')}, {summ.get('simulated_s')} s simulated in {summ.get('wall_s')} s wall; "
           + (sil[0][:100] if sil else read(d / "sil.err").strip()[-160:]))
    obc = kv(read(d / "obc.txt"), "obc-emu: vcan0: frames_sent")
    record("hil-obc-emu-played-the-scenario", rc(d / "obc.rc") in (0, 130) and int(obc.get("frames_sent", 0)) > 0
           and int(obc.get("telemetry_received", 0)) > 0,
           f"obc-emu --scenario (stopped when the plant was done, exit {rc(d / 'obc.rc')}): sent "
           f"{obc.get('frames_sent')} received {obc.get('telemetry_received')} late_steps {obc.get('late_steps')}")
    tm = last_decoded(read(d / "flight.log.gz"), ("ADE_STATUS_L", "ADE_STATUS_R"))
    ticks = int(summ.get("simulated_s", 0) * 1000)
    for s in "LR":
        side = met.get(f"ade_{s.lower()}", {})
        st = tm.get(f"ADE_STATUS_{s}")
        log = kv(read(d / f"ade_fw_{s}.log"), f"ade-fw {s}: mode=")
        have = st is not None and side.get("status_frames", 0) > 0 and "overruns" in side and "worst_step_us" in side
        same = have and side["overruns"] == int(st["Overruns"]) and side["worst_step_us"] == int(st["WorstStepUs"])
        # The ade-fw log's counters are final (the frame is up to a period older) and not saturated.
        plaus = have and 0 < side["worst_step_us"] <= 65535 and side["worst_step_us"] <= int(
            log.get("worst_step_us", 0)) and side["overruns"] <= min(int(log.get("overruns", 0)), 65535) \
            and side["worst_step_saturated"] == (side["worst_step_us"] == 65535)
        worst = ">= 65.5 ms (saturated)" if have and side["worst_step_saturated"] else f"{side.get('worst_step_us')} us"
        record(f"hil-ade-{s}-overruns-and-worst-step-reported", same and plaus,
               f"ADE_STATUS_{s}: overruns {side.get('overruns')}, worst step {worst} "
               f"({side.get('status_frames')} frames; ade_fw_{s}.log at exit: steps {log.get('steps')} "
               f"overruns {log.get('overruns')} worst_step_us {log.get('worst_step_us')})")
    late = summ.get("vcan_late_ticks")
    record("hil-harness-late-ticks-reported", isinstance(late, int) and 0 <= late <= ticks
           and "vcan_worst_lag_us" in summ and any("late ticks" in l for l in sil),
           f"late ticks {late} of {ticks}, worst lag {float(summ.get('vcan_worst_lag_us', 0)) * 1e-3:.1f} ms, "
           f"MOTOR frames L {summ.get('vcan_motor_frames_l')} R {summ.get('vcan_motor_frames_r')}, "
           f"bridges-off ticks L {summ.get('vcan_motor_timeout_ticks_l')} R {summ.get('vcan_motor_timeout_ticks_r')}")
    x, y, dist = (float(met.get(k, 0)) for k in ("final_x_m", "final_y_m", "distance_m"))
    record("hil-rover-moved-forward", dist > 0.01 and x > 0.01 and abs(y) < 0.2 * x,
           f"distance {dist:.3f} m, final x {x:.3f} m y {y:.4f} m (M4: straight along +x)")
    flight = read(d / "flight.log.gz")
    ok, msg = decode(flight, d / ".decode.log") if flight else (False, "no flight.log")
    record("hil-flight-log-decodes", ok, msg)
    io = read(d / "io.log.gz")
    ids = Counter(i for i, _ in frames(io))
    ts = [float(l.split()[0].strip("()")) for l in io.splitlines() if l.startswith("(")]
    back = sum(1 for a, b in zip(ts, ts[1:]) if b < a)  # reported: the kernel stamps, the harness reads in turn
    record("hil-io-log-has-sensors-and-motor", all(ids[i] > 0 for i in ("020", "021", "030", "031"))
           and bool(ts) and ts[-1] > 0,
           f"SENSORS_L {ids['020']} SENSORS_R {ids['021']} MOTOR_L {ids['030']} MOTOR_R {ids['031']}, "
           f"kernel timestamps over {ts[-1] if ts else 0:.1f} s ({back} steps back)")


def check_rt(d: Path) -> None:
    st = read(d / "vcan_stats.txt")
    m = re.search(r"late_ticks (\d+) worst_wait_us (\d+)", st)
    record("rt-realtime-run-completes", rc(d / "vcan.rc") == 0 and bool(m),
           (f"late ticks {m.group(1)}, worst MOTOR wait {m.group(2)} us" if m else "no statistics") +
           f"; {read(d / 'times.txt').strip()}")
    hs, hv = read(d / "sim.sha256"), read(d / "vcan.sha256")
    record("rt-logs-identical-to-in-process", bool(hs) and hs == hv, "flight.log io.log signals.csv")


def check_ext(d: Path) -> None:
    hs = read(d / "sim.sha256")
    for run in (1, 2):
        ok = rc(d / f"vcan{run}.rc") == 0 and bool(hs) and read(d / f"vcan{run}.sha256") == hs
        record(f"ext-external-ade-run{run}-identical", ok, "the same ade-fw processes, logs as in-process")
    resets = [kv(read(d / f"ade_fw_{s}.log"), f"ade-fw {s}: mode=").get("resets") for s in "LR"]
    record("ext-ade-fw-reset-on-new-run", resets == ["1", "1"], f"resets L {resets[0]} R {resets[1]}")


def ratio_pairs(d: Path) -> list[tuple[float, float]]:
    """(in-process RTF, vcan RTF) of each pair of the ratio test; make bench reads this too."""
    pairs = []
    for line in read(d / "pairs.txt").splitlines():
        f = line.split()
        try:
            pairs.append((float(f[1]), float(f[2])))
        except (IndexError, ValueError):
            pass
    return pairs


def check_ratio(d: Path) -> None:
    # Only that the measurement is there and whole: its value is make bench's, not a test's.
    pairs = ratio_pairs(d)
    ok = len(pairs) == 5 and all(a > 0 and b > 0 for a, b in pairs)
    ratios = sorted(b / a for a, b in pairs if a > 0)
    record("ratio-five-pairs-measured", ok,
           f"vcan / in-process per pair: {', '.join(f'{r:.3f}' for r in ratios)}"
           + (f"; median {ratios[len(ratios) // 2]:.3f}" if ratios else ""))


def main() -> int:
    base = Path(sys.argv[1])
    found = False
    for name, fn in (("errors", check_errors), ("smoke", check_smoke), ("inject", check_inject), ("rt", check_rt),
                     ("hil", check_hil), ("ext", check_ext), ("ratio", check_ratio)):
        if (base / name).is_dir():
            found = True
            fn(base / name)
    for name in ("short", "m4", "m2"):
        if (base / name).is_dir():
            found = True
            check_pair(name, base / name)
    if not found:
        print(f"vcan: nothing to check in {base}")
        return 2
    print(f"vcan: {COUNT - FAILS} of {COUNT} checks passed")
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main())
