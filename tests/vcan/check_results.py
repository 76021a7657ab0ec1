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
           are rejected and counted by ADE-L and the run still passes
  rt       ade-sil --bus vcan --realtime completes, reports late ticks and
           its worst wait, and gives the same logs as in-process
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


def check_pair(name: str, d: Path) -> None:
    sim, vc = read(d / "sim.sha256"), read(d / "vcan.sha256")
    record(f"{name}-in-process-pass", rc(d / "sim.rc") == 0, read(d / "sim.txt").strip().splitlines()[-1:][0]
           if read(d / "sim.txt").strip() else "")
    record(f"{name}-vcan-pass", rc(d / "vcan.rc") == 0, read(d / "vcan.txt").strip().splitlines()[-1:][0]
           if read(d / "vcan.txt").strip() else "")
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


def check_inject(d: Path) -> None:
    record("inject-run-passes", rc(d / "vcan.rc") == 0,
           (read(d / "vcan.txt").strip().splitlines() or [""])[-1][:120])
    a = kv(read(d / "ade_fw_L.log"), "ade-fw L: mode=")
    n = {k: int(a.get(k, 0)) for k in ("crc_errors", "length_errors", "unknown_ids", "counter_repeats",
                                        "counter_jumps")}
    record("inject-bad-crc-counted", n["crc_errors"] > 0, f"crc_errors {n['crc_errors']}")
    record("inject-wrong-length-counted", n["length_errors"] > 0, f"length_errors {n['length_errors']}")
    record("inject-unknown-id-counted", n["unknown_ids"] > 0, f"unknown_ids {n['unknown_ids']}")
    record("inject-stale-counter-counted", n["counter_repeats"] + n["counter_jumps"] > 0,
           f"counter_repeats {n['counter_repeats']} counter_jumps {n['counter_jumps']}, "
           f"{len(read(d / 'replayed.txt').split())} replayed")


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


def main() -> int:
    base = Path(sys.argv[1])
    found = False
    for name, fn in (("errors", check_errors), ("smoke", check_smoke), ("inject", check_inject), ("rt", check_rt),
                     ("ext", check_ext)):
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
