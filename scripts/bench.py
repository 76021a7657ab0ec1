#!/usr/bin/env python3
"""bench.py — every figure of `make bench` (bench/README.md): one table on
stdout and bench/results.json (figure, value, unit, goal, met).

    scripts/bench.py [--runs N] [--only sil|vcan|fw|size|bus|campaign] [--out FILE]

Run through scripts/bench.sh (make bench), which sets B (build folder), PY and
ADE_SIL_ROOT. Figures:

  sil     real-time factor of the whole SIL loop (ade-sil run, in-process, one
          process = one core), median of N runs: IVBB M4 on flat ground and the
          ExoMars generic Ackermann on a height field; the share of the loop's
          wall time in plant, firmware, OBC, bus and logging (ADE_SIL_PROFILE,
          median of N runs, measured in the same runs as the plant-in-loop
          figure); the plant alone (bench_plant, default settings, median);
          the soil contact's cost: M4 on dry sand against rigid ground,
          instructions per tick under callgrind (issue 16).
  fw      instructions per ade_step (both ADEs, six axes each) and per
          loco_seq_step over the IVBB M1 run, with callgrind on a replay of the
          recorded inputs (bench/fw_replay.c); exact and repeatable.
  size    Cortex-M4F image text/data/bss, RAM per ADE instance and worst
          stack depth (scripts/cross.sh).
  vcan    the multi-process lockstep over vcan against in-process, from the
          microVM runs of make test-vcan (when present)
  bus     flight-bus load: worst case from the DBC (scripts/busload.py) and
          measured over M1 (the harness's bit-timing model).
  campaign  fault-campaign throughput (ade-sil campaign, the shipped
          fault_tolerance.yaml with one seed: 87 episodes), episodes per
          core-second at --jobs 1 and --jobs 2, and the speed-up of --jobs 2
          over --jobs 1 (goal >= 1.8), medians of N alternated runs.

The multi-process lockstep over vcan (microVM) is reported as not measured
unless the harness offers that transport (see bench/README.md).
"""
import argparse
import datetime
import glob
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.environ.get("ADE_SIL_ROOT") or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
B = os.environ.get("B", "build")
if not os.path.isabs(B):
    B = os.path.join(ROOT, B)
ADE_SIL = os.path.join(B, "bin", "ade-sil")
REC_BIN = os.path.join(B, "bench", "ade-sil-rec")
REPLAY = os.path.join(B, "bench", "fw_replay")
PLANT_BENCH = os.path.join(B, "bench", "bench_plant")
SIL_LOOP = os.path.join(B, "bench", "sil_loop")
WORK = os.path.join(B, "bench", "work")

M1 = "sil/scenarios/validation/ivbb_m1_ackermann.yaml"
M4 = "sil/scenarios/validation/ivbb_m4_straight.yaml"
HF = "sil/scenarios/exomars_generic_ackermann_heightfield.yaml"

# Candidates for the exact per-call maximum of ade_step: the slowest calls of
# a native replay (best of several), then counted one by one under callgrind.
ADE_MAX_CANDIDATES = 5000

figures = []


current_part = None  # the part (sil, vcan, fw, size, bus) whose figures are being measured


def fig(name, value, unit, goal=None, met=None, note=""):
    figures.append({"figure": name, "value": value, "unit": unit, "goal": goal, "met": met, "note": note,
                    "part": current_part})


def merge_kept(path, parts, new_names):
    """A partial run (--only) replaces only its own parts' figures in an existing
    results file; the others are kept, each still stamped with the date and git
    head it was measured at, so the file never loses figures a run did not redo.
    A figure from before figures carried their part is replaced by name."""
    try:
        with open(path) as f:
            old = json.load(f)
    except (OSError, ValueError):
        return []
    old_meta = old.get("machine", {})
    kept = []
    for f in old.get("figures", []):
        if f.get("part") in parts or f.get("figure") in new_names:
            continue  # re-measured now
        f.setdefault("measured", {"date": old_meta.get("date"), "git_head": old_meta.get("git_head")})
        kept.append(f)
    return kept


def log(msg):
    print("bench: " + msg, file=sys.stderr, flush=True)


def run(cmd, env=None, check=True, capture=True):
    e = dict(os.environ)
    e["ADE_SIL_ROOT"] = ROOT
    if env:
        e.update(env)
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, cwd=ROOT, env=e, stdout=subprocess.PIPE if capture else None,
                         stderr=subprocess.PIPE if capture else None, text=True)
    out, err = p.communicate()
    wall = time.monotonic() - t0
    if check and p.returncode != 0:
        raise SystemExit("bench: %s failed (exit %d):\n%s%s" % (" ".join(cmd), p.returncode, out or "", err or ""))
    return p.returncode, out or "", err or "", wall, None


class CpuClock:
    """Children's CPU time (user + sys), as a difference between two reads: the
    machine is shared, so next to the wall-clock figure (the goal's) the CPU
    figure says how much of the wall time was ours."""

    def __init__(self):
        import resource
        self.r = resource
        self.t = self.now()

    def now(self):
        ru = self.r.getrusage(self.r.RUSAGE_CHILDREN)
        return ru.ru_utime + ru.ru_stime

    def lap(self):
        t = self.now()
        d, self.t = t - self.t, t
        return d


PROFILE_RE = re.compile(r"ade-sil: profile: (.*)")


def sil_run(scenario, out_dir, profile=False):
    """One ade-sil run; returns (summary dict, profile dict or None, cpu_s)."""
    shutil.rmtree(out_dir, ignore_errors=True)
    clock = CpuClock()
    env = {"ADE_SIL_PROFILE": "1"} if profile else {"ADE_SIL_PROFILE": "0"}
    # --io-log: the loop measured writes both buses' logs, as the recorded results did (issue 20 made
    # io.log a request).
    rc, out, err, _, _ = run([ADE_SIL, "run", scenario, "--out", out_dir, "--no-report", "--quiet", "--io-log"], env=env,
                             check=False)
    cpu = clock.lap()
    if rc not in (0, 1):
        raise SystemExit("bench: ade-sil run %s failed (exit %d):\n%s" % (scenario, rc, err))
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    prof = None
    m = PROFILE_RE.search(err)
    if m:
        tok = m.group(1).split()
        prof = {tok[i]: float(tok[i + 1]) for i in range(0, len(tok) - 1, 2)}
    return summary, prof, cpu


def bench_sil(n):
    for label, scenario, key, goal in (
            ("SIL in-process whole loop, IVBB M4 flat (one core)", M4, "m4", 100.0),
            ("SIL in-process whole loop, ExoMars generic Ackermann, height field", HF, "hf", None)):
        rtf, rtf_cpu, profs = [], [], []
        for i in range(n):
            # Alternate plain and profiled runs so both see the same machine load.
            s, _, cpu = sil_run(scenario, os.path.join(WORK, "sil", key))
            rtf.append(s["rtf"])
            rtf_cpu.append(s["simulated_s"] / cpu if cpu > 0 else 0.0)
            _, prof, _ = sil_run(scenario, os.path.join(WORK, "sil", key + "-prof"), profile=True)
            if prof:
                prof["sim_s"] = s["simulated_s"]
                profs.append(prof)
            log("%s run %d/%d: %.1fx real time (%.1fx per CPU second)" % (key, i + 1, n, rtf[-1], rtf_cpu[-1]))
        med = statistics.median(rtf)
        fig(label, round(med, 1), "x real time", ">= 100" if goal else None, med >= goal if goal else None,
            "median of %d runs (min %.1f, max %.1f); per CPU second %.1fx" %
            (n, min(rtf), max(rtf), statistics.median(rtf_cpu)))
        if profs:
            shares = {}
            for part in ("plant", "firmware", "obc", "bus", "logging", "other"):
                vals = [p[part + "_s"] / p["loop_wall_s"] * 100.0 for p in profs if p.get("loop_wall_s")]
                shares[part] = statistics.median(vals)
            plant_rtf = statistics.median([p["sim_s"] / p["plant_s"] for p in profs if p.get("plant_s")])
            fig("  share of loop time (%s): plant / firmware / OBC / bus / logging / other" % key,
                "%.1f / %.1f / %.1f / %.1f / %.1f / %.1f" % tuple(
                    shares[k] for k in ("plant", "firmware", "obc", "bus", "logging", "other")), "%",
                None, None, "ADE_SIL_PROFILE timers, median of %d runs" % len(profs))
            non_plant = statistics.median([(p["loop_wall_s"] - p["plant_s"]) / p["sim_s"] * 1e3 for p in profs])
            fig("  plant inside the loop (%s)" % key, round(plant_rtf, 1), "x real time",
                "> whole loop" if key == "m4" else None, (plant_rtf > med) if key == "m4" else None,
                "simulated s per wall s spent in plant_step; the rest of the loop costs %.2f ms per simulated s"
                % non_plant)
    # What the goal would take: the same M4 loop without its logs, and with a
    # cheaper solver (which the plant tests reject: plant_ode/README.md). The
    # variants run in turn, each round once, so they share the machine's load;
    # each is also given as a ratio to the logged run of its round.
    variants = (("  M4 whole loop, sil_loop with logs (reference of the rows below)",
                 ["--out", os.path.join(WORK, "sil", "loop-logs")]),
                ("  M4 whole loop without logging (no candump logs, no signals.csv)", []),
                ("  M4 whole loop, QuickStep 3 iterations (fails the plant tests)", ["--iterations", "3"]),
                ("  M4 whole loop, QuickStep 1 iteration (the solver's fixed cost; not valid)",
                 ["--iterations", "1"]))
    res = {label: ([], [], [], "") for label, _ in variants}
    for i in range(max(1, n)):
        ref_rtf = None
        for label, args in variants:
            clock = CpuClock()
            _, out, _, _, _ = run([SIL_LOOP, M4] + args)
            cpu = clock.lap()
            m = re.search(r"sim_s ([\d.]+) wall_s ([\d.]+) rtf ([\d.]+) status (\d+) failed (\d+)", out)
            r = float(m.group(3))
            ref_rtf = r if ref_rtf is None else ref_rtf
            rtf, cpu_rtf, ratio, _ = res[label]
            rtf.append(r)
            cpu_rtf.append(float(m.group(1)) / cpu if cpu > 0 else 0.0)
            ratio.append(r / ref_rtf)
            status = "expectations all held" if m.group(5) == "0" else "%s expectation(s) of M4 failed" % m.group(5)
            res[label] = (rtf, cpu_rtf, ratio, status)
    for label, _ in variants:
        rtf, cpu_rtf, ratio, status = res[label]
        fig(label, round(statistics.median(rtf), 1), "x real time", None, None,
            "median of %d; per CPU second %.1fx; %.2f times the logged run; %s" %
            (len(rtf), statistics.median(cpu_rtf), statistics.median(ratio), status))
    # The plant alone, outside the harness, at its defaults (bench_plant).
    if os.access(PLANT_BENCH, os.X_OK):
        flat, hf = [], []
        for i in range(max(1, min(n, 3))):
            js = os.path.join(WORK, "plant-%d.json" % i)
            run([PLANT_BENCH, js])
            with open(js) as f:
                d = json.load(f)
            flat.append(d["flat_rtf"])
            hf.append(d["heightfield_rtf"])
            # The sweep of other settings is kept for bench/README.md's "what would meet it".
            shutil.copy(js, os.path.join(WORK, "plant-last.json"))
        fig("plant alone, IVBB flat, defaults (QuickStep 5 it. w 1.0, 1 ms, 2 contacts/wheel merged)",
            round(statistics.median(flat), 1), "x real time", "> whole loop, >= 100", statistics.median(flat) >= 100,
            "bench_plant (six wheels PI-held), median of %d; height field %.1fx" % (len(flat), statistics.median(hf)))
        with open(os.path.join(WORK, "plant-last.json")) as f:
            d = json.load(f)
        for c in d.get("configs", []):
            if c["label"] != "default":
                fig("  plant alone, %s" % c["label"], c["flat_rtf"], "x real time", None, None,
                    "one run; height field %.1fx; not the plant tests' settings" % c["heightfield_rtf"])


def vcan_ratio_pairs():
    """The (in-process, vcan) RTF pairs of make test-vcan's ratio test, or []."""
    path = os.path.join(B, "vcan", "vm", "r", "ratio", "pairs.txt")
    pairs = []
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                w = line.split()
                try:
                    a, b = float(w[1]), float(w[2])
                except (IndexError, ValueError):
                    continue
                if a > 0 and b > 0:
                    pairs.append((a, b))
    return path, pairs


def bench_vcan():
    """The multi-process lockstep over vcan runs only inside the microVM (this
    kernel has no CAN). make bench does not boot it (minutes under TCG); it
    reads what make test-vcan leaves behind: the ratio test's five alternated
    pairs of the 10 s straight (median of the per-pair ratios) when they are
    there, else one pair of runs of one scenario (M4 when that pair exists,
    else the newest), marked as a single pair."""
    name = "SIL multi-process lockstep over vcan (microVM), RTF ratio to in-process"
    path, ratio_pairs = vcan_ratio_pairs()
    if len(ratio_pairs) >= 3:
        ratios = sorted(b / a for a, b in ratio_pairs)
        med = statistics.median(ratios)
        when = datetime.datetime.fromtimestamp(os.path.getmtime(path)).strftime("%Y-%m-%d %H:%M")
        fig(name, round(med, 2), "ratio", ">= 0.25", med >= 0.25,
            "median of %d alternated pairs (make test-vcan ratio test, %s, qemu TCG, 1 vCPU), "
            "tests/vcan/inject_straight.yaml, 10 s: per-pair ratios %s; in-process %s x, vcan %s x real time "
            "(TCG emulation: only the ratio means something); %s" % (
                len(ratios), when, " ".join("%.3f" % r for r in ratios),
                "/".join("%.2f" % a for a, _ in ratio_pairs), "/".join("%.2f" % b for _, b in ratio_pairs),
                os.path.relpath(path, ROOT)))
        return
    pairs = []
    for sim in glob.glob(os.path.join(B, "vcan", "**", "sim.summary.json"), recursive=True):
        vc = os.path.join(os.path.dirname(sim), "vcan.summary.json")
        if os.path.exists(vc):
            is_m4 = os.path.basename(os.path.dirname(sim)) == "m4"
            pairs.append((is_m4, os.path.getmtime(vc), sim, vc))
    if not pairs:
        help_text = "".join(run([ADE_SIL, "--help"], check=False)[1:3])
        fig(name, "not measured", "", ">= 0.25", None,
            "%s; run make test-vcan (microVM) and then make bench to fill this row" %
            ("ade-sil has --bus vcan but no microVM results are in %s/vcan" % os.path.relpath(B, ROOT)
             if "--bus" in help_text else "the vcan transport is not in this version yet"))
        return
    _, _, sim, vc = max(pairs)
    with open(sim) as f:
        a = json.load(f)
    with open(vc) as f:
        b = json.load(f)
    if not (a.get("rtf") and b.get("rtf")):
        fig(name, "not measured", "", ">= 0.25", None, "incomplete microVM results in " + os.path.dirname(sim))
        return
    when = datetime.datetime.fromtimestamp(os.path.getmtime(vc)).strftime("%Y-%m-%d %H:%M")
    ratio = b["rtf"] / a["rtf"]
    fig(name, round(ratio, 2), "ratio", ">= 0.25", ratio >= 0.25,
        "ONE pair from make test-vcan (%s, qemu TCG, 1 vCPU; no ratio test results), %s, %.0f s: in-process "
        "%.2fx, vcan %.2fx real time (TCG emulation: only the ratio means something, and one pair varies by "
        "a third from run to run); %s" % (
            when, os.path.basename(a.get("scenario", "?")), a.get("simulated_s", 0), a["rtf"], b["rtf"],
            os.path.relpath(os.path.dirname(sim), ROOT)))


M4_SEGMENT = """# make bench: the first 6 s of IVBB M4 (enable, then straight at 3 cm/s), for
# an instruction-exact profile of the whole loop under callgrind.
name: M4 straight, first 6 s
rover: ivbb
seed: 1
duration_s: 6
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
"""


def bench_loop_instructions():
    """Instruction shares of the loop (callgrind, exact, machine-independent)."""
    if not shutil.which("valgrind"):
        return
    os.makedirs(WORK, exist_ok=True)
    sc = os.path.join(WORK, "m4_segment.yaml")
    with open(sc, "w") as f:
        f.write(M4_SEGMENT)
    out_file = os.path.join(WORK, "cg.loop")
    log("callgrind: the whole loop over the first 6 s of M4")
    run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out_file, ADE_SIL, "run", sc, "--out",
         os.path.join(WORK, "m4-segment"), "--no-report", "--quiet", "--io-log"])  # as recorded: both logs
    _, out, _, _, _ = run(["callgrind_annotate", "--inclusive=yes", "--auto=no", "--threshold=100", out_file])
    incl = {}
    for line in out.splitlines():
        m = re.match(r"\s*([\d,]+) \([^)]*\)\s+\S*?:(\w+)[ .\[]", line)
        if m and m.group(2) not in incl:
            incl[m.group(2)] = int(m.group(1).replace(",", ""))
    total = incl.get("harness_run")
    if not total:
        return
    ode = incl.get("dWorldQuickStep", 0)
    plant = incl.get("plant_step", 0)
    fw = incl.get("ade_step", 0)
    obc = incl.get("obc_emu_step", 0)
    logging = incl.get("canlog_write", 0) + incl.get("sig_append", 0)
    other = total - plant - fw - obc - logging
    fig("  instruction share of the loop (M4, 6 s): ODE solver / rest of plant / firmware / OBC / logging / "
        "bus+harness", "%.1f / %.1f / %.1f / %.1f / %.1f / %.1f" % tuple(
            100.0 * x / total for x in (ode, plant - ode, fw, obc, logging, other)), "%", None, None,
        "callgrind, user-space instructions (the kernel's copy of the logs is not counted); %.0f k instructions "
        "per 1 ms tick, %.0f k of them in dWorldQuickStep" % (total / 6000 / 1e3, ode / 6000 / 1e3))


# issue 16 (deformable soil): the same M4 segment on Wong's dry sand against
# rigid ground, whole-loop instructions per tick under callgrind (exact).
def loop_instructions_per_tick(text, name):
    sc = os.path.join(WORK, name + ".yaml")
    with open(sc, "w") as f:
        f.write(text)
    out_file = os.path.join(WORK, "cg." + name)
    run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out_file, ADE_SIL, "run", sc, "--out",
         os.path.join(WORK, name), "--no-report", "--quiet"])
    _, out, _, _, _ = run(["callgrind_annotate", "--inclusive=yes", "--auto=no", "--threshold=100", out_file])
    for line in out.splitlines():
        m = re.match(r"\s*([\d,]+) \([^)]*\)\s+\S*?:harness_run[ .\[]", line)
        if m:
            return int(m.group(1).replace(",", "")) / 6000.0
    return None


def bench_soil_instructions():
    """Soil contact against rigid ground on M4 (goal: at most +25 % per tick)."""
    if not shutil.which("valgrind"):
        return
    log("callgrind: M4 segment on rigid ground and on dry sand")
    rigid = loop_instructions_per_tick(M4_SEGMENT, "m4_rigid")
    soil = loop_instructions_per_tick(M4_SEGMENT.replace("seed: 1\n", "seed: 1\nterrain: {kind: flat, soil: dry_sand_lll}\n"),
                                      "m4_soil")
    if not rigid or not soil:
        return
    extra = 100.0 * (soil / rigid - 1.0)
    fig("soil contact cost on M4 (dry sand vs rigid ground, 6 s)", round(extra, 1), "% instructions per tick",
        "<= +25", extra <= 25.0,
        "callgrind, whole loop: %.0f k vs %.0f k instructions per 1 ms tick" % (soil / 1e3, rigid / 1e3))


def callgrind(args, out_file, extra=()):
    cmd = ["valgrind", "--tool=callgrind", "--collect-atstart=no", "--dump-instr=no", "--dump-line=no",
           "--callgrind-out-file=" + out_file] + list(extra) + [REPLAY] + list(args)
    rc, out, err, _, _ = run(cmd, check=False)
    if rc != 0:
        raise SystemExit("bench: %s failed (exit %d):\n%s%s" % (" ".join(cmd), rc, out, err))
    return out


def cg_summary(path):
    with open(path) as f:
        for line in f:
            if line.startswith("summary:") or line.startswith("totals:"):
                return int(line.split()[1])
    raise SystemExit("bench: no summary in " + path)


def bench_fw():
    if not shutil.which("valgrind"):
        for f in ("ade_step", "loco_seq_step"):
            fig("instructions per %s" % f, "not measured", "", None, None, "valgrind not installed")
        return None
    os.makedirs(WORK, exist_ok=True)
    rec = os.path.join(WORK, "m1.rec")
    m1_out = os.path.join(WORK, "m1")
    shutil.rmtree(m1_out, ignore_errors=True)
    log("recording the firmware inputs of %s" % M1)
    run([REC_BIN, "run", M1, "--out", m1_out, "--no-report", "--quiet"], env={"ADE_BENCH_REC": rec})
    log("native replay (digest check, ranking of the slowest ade_step calls)")
    times = os.path.join(WORK, "ade_times.txt")
    _, out, _, _, _ = run([REPLAY, rec, "--times", times, "--repeat", "5"])
    m = re.search(r"ade_step calls (\d+), loco_seq_step calls (\d+), digest mismatches (\d+)", out)
    n_ade, n_loco = int(m.group(1)), int(m.group(2))
    with open(times) as f:
        t = [float(x) for x in f]
    order = sorted(range(len(t)), key=lambda k: -t[k])[:ADE_MAX_CANDIDATES]
    cand = os.path.join(WORK, "ade_candidates.txt")
    with open(cand, "w") as f:
        f.write("\n".join(str(k) for k in sorted(order)) + "\n")

    log("callgrind: every ade_step of M1 (%d calls)" % n_ade)
    total_file = os.path.join(WORK, "cg.ade.total")
    callgrind([rec, "--only", "ade"], total_file)
    ade_total = cg_summary(total_file)
    ade_mean = ade_total / n_ade

    log("callgrind: ade_step calls of the steady Ackermann (t >= 20 s)")
    steady_file = os.path.join(WORK, "cg.ade.steady")
    out = callgrind([rec, "--only", "ade", "--ticks", "20000", "4294967295"], steady_file)
    n_steady = int(re.search(r"ade_step calls measured (\d+)", out).group(1))
    steady_mean = cg_summary(steady_file) / n_steady

    log("callgrind: the %d slowest ade_step calls, one dump each" % len(order))
    dump_dir = os.path.join(WORK, "cg-ade-dumps")
    shutil.rmtree(dump_dir, ignore_errors=True)
    os.makedirs(dump_dir)
    callgrind([rec, "--only", "ade", "--dump-list", cand], os.path.join(dump_dir, "cg"))
    per = {}
    for p in glob.glob(os.path.join(dump_dir, "cg.*")):
        m = re.search(r"\.(\d+)$", p)
        if m:
            per[int(m.group(1))] = cg_summary(p)
    cand_sorted = sorted(order)
    # Dump k (1-based) is candidate k-1 in ascending call order.
    worst_part = max(per, key=lambda k: per[k])
    ade_max, worst_call = per[worst_part], cand_sorted[worst_part - 1]
    shutil.rmtree(dump_dir, ignore_errors=True)
    fig("instructions per ade_step, six axes, mean over M1", round(ade_mean), "instructions", "<= 4000",
        ade_mean <= 4000, "callgrind, host x86-64 -O2 build, %d calls (both ADEs)" % n_ade)
    fig("instructions per ade_step, six axes, mean over steady Ackermann (M1, t >= 20 s)", round(steady_mean),
        "instructions", "<= 4000", steady_mean <= 4000, "callgrind, %d calls" % n_steady)
    fig("instructions per ade_step, maximum over M1", ade_max, "instructions", "(<= 4000)", ade_max <= 4000,
        "call %d (ADE-%s tick %d); exact count of each of the %d slowest calls of a native replay (top %.1f %%)" %
        (worst_call, "LR"[worst_call % 2], worst_call // 2, len(order), 100.0 * len(order) / n_ade))

    log("callgrind: every loco_seq_step of M1 (%d calls), one dump each" % n_loco)
    dump_dir = os.path.join(WORK, "cg-loco-dumps")
    shutil.rmtree(dump_dir, ignore_errors=True)
    os.makedirs(dump_dir)
    callgrind([rec, "--only", "loco", "--dump-each"], os.path.join(dump_dir, "cg"))
    per = [cg_summary(p) for p in glob.glob(os.path.join(dump_dir, "cg.*"))
           if re.search(r"\.\d+$", p)]
    shutil.rmtree(dump_dir, ignore_errors=True)
    fig("instructions per loco_seq_step, mean over M1", round(sum(per) / len(per)), "instructions", None, None,
        "callgrind, every call (%d, one per OBC period)" % len(per))
    fig("instructions per loco_seq_step, maximum over M1", max(per), "instructions", None, None,
        "callgrind, exact, every call")
    return m1_out


def bench_size():
    rc, out, err, _, _ = run(["scripts/cross.sh", os.path.join(WORK, "cross")], check=False)
    text = out + err
    m = re.search(r"ade_cortexm\.elf \(image\)\s+(\d+)\s+(\d+)\s+(\d+)", text)
    inst = re.search(r"RAM per ADE instance \(s_ade, sizeof the ADE state\): (\d+) bytes", text)
    stack = re.search(r"worst call path, core, from Reset_Handler: (\d+) bytes", text)
    stack_step = re.search(r"worst call path, core, from ade_step: (\d+) bytes", text)
    loco_stack = re.search(r"worst call path, locomotion, from loco_seq_step: (\d+) bytes", text)
    if rc != 0 or not m:
        fig("Cortex-M4F image", "not measured", "", None, None, "scripts/cross.sh failed")
        return
    tx, da, bs = (int(x) for x in m.groups())
    fig("Cortex-M4F image (one ADE) text / data / bss", "%d / %d / %d" % (tx, da, bs), "bytes", None, None,
        "arm-none-eabi-gcc -O2, --gc-sections, newlib nano")
    fig("data + bss per ADE instance (image)", da + bs, "bytes", "<= 8192", da + bs <= 8192,
        "the image holds one instance; sizeof(ade_t) = %s bytes" % (inst.group(1) if inst else "?"))
    if stack:
        fig("worst stack depth, ADE (Reset_Handler -> ade_step path)", int(stack.group(1)), "bytes", "<= 1024",
            int(stack.group(1)) <= 1024, "static call graph (-fstack-usage); ade_step alone %s bytes"
            % (stack_step.group(1) if stack_step else "?"))
    if loco_stack:
        fig("worst stack depth, loco_seq_step", int(loco_stack.group(1)), "bytes", None, None,
            "static call graph, runs on the OBC")


def bench_bus(m1_out):
    py = os.environ.get("PY") or sys.executable
    _, out, err, _, _ = run([py, "scripts/busload.py", "can_db/flight.dbc"])
    m = re.search(r"worst case (\d+) bit/s = ([\d.]+) %", out + err)
    if m:
        v = float(m.group(2))
        fig("flight-bus load, worst case from the DBC", v, "% of 1 Mbit/s", "<= 30", v <= 30,
            "every cyclic message at its cycle time, every on-request message at its minimum interval, "
            "stuff bits worst case")
    if not m1_out or not os.path.exists(os.path.join(m1_out, "summary.json")):
        m1_out = os.path.join(WORK, "m1-bus")
        sil_run(M1, m1_out)
    with open(os.path.join(m1_out, "summary.json")) as f:
        s = json.load(f)
    v = s["metrics"]["flight_bus_load_percent"]
    fig("flight-bus load measured over M1", round(v, 2), "% of 1 Mbit/s", "<= 30", v <= 30,
        "bit-timing model of the in-process bus, %d frames in %.0f s" % (s["metrics"]["flight_frames"],
                                                                        s["simulated_s"]))


CAMPAIGN = "sil/campaigns/fault_tolerance.yaml"


def campaign_run(jobs):
    """One ade-sil campaign run of CAMPAIGN with one seed; (episodes, wall_s, cpu_s)."""
    out = os.path.join(WORK, "campaign-j%d" % jobs)
    shutil.rmtree(out, ignore_errors=True)
    clock = CpuClock()
    rc, _, err, wall, _ = run([ADE_SIL, "campaign", CAMPAIGN, "--seeds", "1", "--jobs", str(jobs), "--out", out],
                              check=False)
    cpu = clock.lap()
    if rc not in (0, 1):
        raise SystemExit("bench: ade-sil campaign --jobs %d failed (exit %d):\n%s" % (jobs, rc, err))
    with open(os.path.join(out, "campaign.json")) as f:
        episodes = json.load(f)["episodes_total"]
    return episodes, wall, cpu


def bench_campaign(n):
    """Campaign throughput and the parallel speed-up; --jobs 1 and --jobs 2 runs alternate so that both
    see the same machine load."""
    walls = {1: [], 2: []}
    cpus = {1: [], 2: []}
    episodes = 0
    for i in range(n):
        for jobs in (1, 2):
            episodes, wall, cpu = campaign_run(jobs)
            walls[jobs].append(wall)
            cpus[jobs].append(cpu)
            log("campaign run %d/%d --jobs %d: %d episodes in %.2f s wall, %.2f s CPU" % (
                i + 1, n, jobs, episodes, wall, cpu))
    w1, w2 = statistics.median(walls[1]), statistics.median(walls[2])
    c1 = statistics.median(cpus[1])
    note = "%s --seeds 1, median of %d; wall %.2f s (--jobs 1), %.2f s (--jobs 2)" % (CAMPAIGN, n, w1, w2)
    fig("campaign throughput, --jobs 1 (episodes per core-second of wall time)", round(episodes / w1, 2),
        "episodes/core-s", note=note)
    fig("campaign throughput, --jobs 2 (episodes per core-second of wall time)", round(episodes / (2 * w2), 2),
        "episodes/core-s", note=note)
    fig("campaign episodes per CPU-second (--jobs 1)", round(episodes / c1, 2), "episodes/CPU-s",
        note="user + sys time of the run")
    speedup = w1 / w2
    fig("campaign speed-up, --jobs 2 over --jobs 1", round(speedup, 2), "x", goal=">= 1.8", met=speedup >= 1.8,
        note=note + "; load avg %.1f at the end" % os.getloadavg()[0])


def machine():
    cpu = ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    osname = ""
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    osname = line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout
    return {"cpu": cpu, "cores": os.cpu_count(), "os": osname, "kernel": platform.release(),
            "load_avg_1min_at_start": os.getloadavg()[0], "git_head": rev.strip(),
            "date": datetime.date.today().isoformat()}


# ---------------------------------------------------------------- pil (issue 15)
PIL_IMG = os.path.join(B, "pil", "ade_pil.elf")
PIL_RE = re.compile(r"pil (ADE-[LR]) steps (\d+) ade_step_instr_mean ([\d.]+) ade_step_instr_max (\d+) "
                    r"resolution_instr ([\d.]+) stack_used_bytes (\d+) stack_bytes (\d+)")
PIL_CLOCK_MHZ, PIL_CPI = 168.0, 1.25  # the projection's assumptions (a 168 MHz Cortex-M4F, cycles/instruction)


def pil_run(scenario, name):
    """One --ade pil run; returns ({side: figures}, summary, wall_s)."""
    out = os.path.join(WORK, name)
    shutil.rmtree(out, ignore_errors=True)
    _, _, _, wall, _ = run([ADE_SIL, "run", scenario, "--ade", "pil", "--pil-image", PIL_IMG, "--out", out,
                            "--no-report", "--quiet"])
    with open(os.path.join(out, "pil.txt")) as f:
        sides = {m.group(1): m.groups()[1:] for m in PIL_RE.finditer(f.read())}
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return sides, summary, wall


def host_figure(name):
    """A host figure of bench/results.json (callgrind, make cross), for the note beside the PIL one."""
    try:
        with open(os.path.join(ROOT, "bench", "results.json")) as f:
            for x in json.load(f)["figures"]:
                if x["figure"] == name:
                    return x["value"]
    except (OSError, ValueError, KeyError):
        pass
    return "?"


def bench_pil():
    if not shutil.which("qemu-system-arm") or not os.path.exists(PIL_IMG):
        fig("PIL ade_step instructions", "not measured", "", None, None, "qemu-system-arm or make pil missing")
        return
    log("PIL: M1 under --ade pil (the cost of ade_step on the Cortex-M4F, both ADEs)")
    sides, _, _ = pil_run(M1, "pil-m1")
    steps = sum(int(v[0]) for v in sides.values())
    mean = sum(float(v[1]) * int(v[0]) for v in sides.values()) / max(steps, 1)
    mx = max(int(v[2]) for v in sides.values())
    res = max(float(v[3]) for v in sides.values())
    stack = max(int(v[4]) for v in sides.values())
    note = "QEMU mps2-an386 -icount shift=6, SysTick 25 MHz: %.3g instructions a count, %d steps (both ADEs)" % (
        res, steps)
    fig("PIL instructions per ade_step, Cortex-M4F, mean over M1", round(mean), "instructions", None, None,
        note + "; host callgrind mean %s" % host_figure("instructions per ade_step, six axes, mean over M1"))
    fig("PIL instructions per ade_step, Cortex-M4F, maximum over M1", mx, "instructions", "< 4000", mx < 4000,
        note + "; host callgrind maximum %s" % host_figure("instructions per ade_step, maximum over M1"))
    fig("PIL stack high-water mark (painted stack), ADE image", stack, "bytes", None, None,
        "whole image (reset, link, SIL port, ade_step); static estimate of make cross (Reset_Handler -> "
        "ade_step) %s bytes, libm frames not included" %
        host_figure("worst stack depth, ADE (Reset_Handler -> ade_step path)"))
    load = 100.0 * mx * PIL_CPI / (PIL_CLOCK_MHZ * 1000.0)
    fig("projected CPU load of ade_step at 1 kHz, worst step", round(load, 2), "%", None, None,
        "maximum over M1 x %.2f cycles/instruction (assumed) on a %.0f MHz Cortex-M4F" % (PIL_CPI, PIL_CLOCK_MHZ))
    log("PIL: M4 under --ade pil (speed with two emulated ADEs)")
    cpu = CpuClock()
    _, summary, wall = pil_run(M4, "pil-m4")
    cpu_s = cpu.lap()  # ade-sil and both QEMUs (ade-sil waits for them, so their time is its children's)
    sim = float(summary.get("simulated_s", 110.0))
    rtf = sim / wall if wall > 0 else 0.0
    fig("PIL speed, IVBB M4, two emulated ADEs", round(rtf, 2), "x real time", ">= 5", rtf >= 5,
        "simulated s per wall s, %.1f s in %.1f s wall, load %.1f; %.2f CPU-s per simulated s (ade-sil and both "
        "QEMUs; on 2 cores the ceiling is %.1fx) (QEMU TCG, one doorbell byte per request)" % (
            sim, wall, os.getloadavg()[0], cpu_s / sim if sim > 0 else 0.0,
            2.0 * sim / cpu_s if cpu_s > 0 else 0.0))


def print_table(meta):
    print("\nmake bench — %s, %d cores, %s, %s (git %s, load %.1f at start)" % (
        meta["cpu"], meta["cores"], meta["os"], meta["date"], meta["git_head"], meta["load_avg_1min_at_start"]))
    w = max(len(f["figure"]) for f in figures)
    print("%-*s  %-30s %-12s %s" % (w, "figure", "value", "goal", "met"))
    for f in figures:
        v = "%s %s" % (f["value"], f["unit"]) if f["unit"] else str(f["value"])
        met = "" if f["met"] is None else ("yes" if f["met"] else "NO")
        print("%-*s  %-30s %-12s %s" % (w, f["figure"], v, f["goal"] or "", met))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5, help="repeats of each timed run (median)")
    ap.add_argument("--only", choices=("sil", "vcan", "fw", "size", "bus", "campaign", "pil"), action="append")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "results.json"))
    a = ap.parse_args()
    parts = a.only or ["sil", "vcan", "fw", "size", "bus", "campaign", "pil"]
    os.makedirs(WORK, exist_ok=True)
    meta = machine()
    m1_out = None
    global current_part
    for part in parts:
        current_part = part
        if part == "sil":
            bench_sil(a.runs)
            bench_loop_instructions()
            bench_soil_instructions()  # issue 16
        elif part == "vcan":
            bench_vcan()
        elif part == "fw":
            m1_out = bench_fw()
        elif part == "size":
            bench_size()
        elif part == "bus":
            bench_bus(m1_out)
        elif part == "campaign":
            bench_campaign(a.runs)
        elif part == "pil":
            bench_pil()
    print_table(meta)
    for f in figures:
        f["measured"] = {"date": meta["date"], "git_head": meta["git_head"]}
    kept = merge_kept(a.out, parts, {f["figure"] for f in figures}) if a.only else []
    with open(a.out, "w") as f:
        json.dump({"machine": meta, "parts": parts, "runs": a.runs, "figures": figures + kept}, f, indent=1)
        f.write("\n")
    print("\nbench: wrote %s" % os.path.relpath(a.out, ROOT))


if __name__ == "__main__":
    main()
