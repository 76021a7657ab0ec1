#!/usr/bin/env python3
"""gen_seeds.py — (re)makes the seed corpora of tests/fuzz/corpus/ from the
project's own files: rover, scenario and script YAML as they are, and the
binary targets' records from a candump -l flight log of a real run (make run
writes out/validation/*/flight.log). Run from the repository root:

    python3 tests/fuzz/gen_seeds.py [FLIGHT_LOG...]

Inputs found by fuzzing are added by hand (named after what they found) and
are never overwritten: this script only writes files named seed-*.
"""
import glob
import os
import re
import shutil
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CORPUS = os.path.join(ROOT, "tests", "fuzz", "corpus")
LINE = re.compile(r"^\((\d+\.\d+)\)\s+\S+\s+([0-9A-Fa-f]+)#([0-9A-Fa-f]*)\s*$")


def out(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "seed-" + name), "wb") as f:
        f.write(data)


def read_log(path):
    frames = []
    with open(path) as f:
        for line in f:
            m = LINE.match(line)
            if m:
                frames.append((float(m.group(1)), int(m.group(2), 16), bytes.fromhex(m.group(3))))
    return frames


def ade_rx_seed(frames, side, start, count):
    """OBC->ADE frames in time order; the last frame of each millisecond ends the tick."""
    obc = [f for f in frames if f[1] == 0x080 or 0x0C0 <= f[1] <= 0x0DF or 0x100 <= f[1] <= 0x11F]
    obc = obc[start:start + count]
    flags = side | (7 << 2)
    rec = bytearray([flags])
    for i, (t, cid, data) in enumerate(obc):
        ctl = len(data)
        last = i + 1 == len(obc) or int(obc[i + 1][0] * 1000) != int(t * 1000)
        if last:
            ctl |= 0x40
        rec += bytes([cid & 0xFF, cid >> 8, ctl]) + data.ljust(8, b"\0")[:8]
    return bytes(rec)


def obc_tm_seed(frames, start, count):
    ade = [f for f in frames if 0x200 <= f[1] <= 0x31F][start:start + count]
    rec = bytearray()
    prev = ade[0][0] if ade else 0.0
    for t, cid, data in ade:
        dt = min(255, int(round((t - prev) * 1000)))
        prev = t
        rec += bytes([cid & 0xFF, cid >> 8, len(data), dt]) + data.ljust(8, b"\0")[:8]
    return bytes(rec)


def main(logs):
    for p in glob.glob(os.path.join(ROOT, "sil", "rovers", "*.yaml")):
        out("rover", os.path.basename(p), open(p, "rb").read())
    for p in sorted(glob.glob(os.path.join(ROOT, "sil", "scenarios", "**", "*.yaml"), recursive=True)
                    + glob.glob(os.path.join(ROOT, "tests", "sil", "harness", "**", "*.yaml"), recursive=True)):
        out("scenario", os.path.basename(p), open(p, "rb").read())
    for p in sorted(glob.glob(os.path.join(ROOT, "sil", "scripts", "*.yaml"))
                    + glob.glob(os.path.join(ROOT, "tests", "sil", "obc", "*.yaml"))):
        out("obc_script", os.path.basename(p), open(p, "rb").read())
    if not logs:
        logs = sorted(glob.glob(os.path.join(ROOT, "out", "validation", "*", "flight.log")))
    seen = {}
    for path in logs:
        frames = read_log(path)
        run = os.path.basename(os.path.dirname(path)) or "log"
        for side in (0, 1):
            out("ade_rx", "%s-%s-start" % (run, "LR"[side]), ade_rx_seed(frames, side, 0, 100))
            out("ade_rx", "%s-%s-mid" % (run, "LR"[side]), ade_rx_seed(frames, side, 2000, 100))
        out("obc_tm", run + "-start", obc_tm_seed(frames, 0, 96))
        out("obc_tm", run + "-mid", obc_tm_seed(frames, 5000, 96))
        for _, cid, data in frames:
            seen.setdefault(cid, data)
    # dbc: byte 0 picks the message in the order of fuzz_dbc.c (flight, then
    # sil_io, header order); zeros, ones and one real payload where the log has it.
    order = re.findall(r"#define FLIGHT_([A-Z0-9_]+)_FRAME_ID \((0x[0-9a-f]+)u\)",
                       open(os.path.join(ROOT, "can_db", "generated", "flight.h")).read())
    order += re.findall(r"#define SIL_IO_([A-Z0-9_]+)_FRAME_ID \((0x[0-9a-f]+)u\)",
                        open(os.path.join(ROOT, "can_db", "generated", "sil_io.h")).read())
    for i, (name, cid) in enumerate(order):
        out("dbc", name.lower() + "-zero", bytes([i]) + bytes(64))
        out("dbc", name.lower() + "-ones", bytes([i]) + b"\xff" * 64)
        if int(cid, 16) in seen and i < 33:
            out("dbc", name.lower() + "-log", bytes([i]) + seen[int(cid, 16)])


if __name__ == "__main__":
    main(sys.argv[1:])
