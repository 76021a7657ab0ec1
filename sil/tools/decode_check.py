#!/usr/bin/env python3
"""decode_check.py DBC LOG — decodes every frame of a candump -l log with cantools.

    decode_check.py can_db/flight.dbc out/m1/flight.log
    decode_check.py can_db/sil_io.dbc out/m1/io.log --compare out/m1-vcan/io.log
    decode_check.py can_db/flight.dbc out/m1/flight.log --expect-ids-from can_db/flight.dbc

Every line must be a candump -l frame, classic (`ID#DATA`) or CAN FD
(`ID##<flags>DATA`), parsed by cantools.logreader and decoded with
db.decode_message. Strict: the payload length must equal the DBC length of
the message, an FD message must be logged as FD and a classic one as classic,
and a 29-bit (8-digit) identifier only matches an extended message. Prints

    decoded N frames, M unknown IDs, K errors

and exits 1 if M or K is not zero, listing the first offenders by line.

--expect-ids-from DBC2: every cyclic message of DBC2 (GenMsgCycleTime > 0)
must appear in the log at least once; a missing one is an error.
--compare OTHER_LOG: the two logs must hold the same frames in the same order
(identifier, FD-ness and flags, payload); timestamps and interface names are
ignored. Prints the first difference.

Blank lines are skipped; anything else that is not a frame is an error.
"""

from __future__ import annotations

import argparse
import re
import sys
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, TextIO

import cantools
from cantools.logreader import CandumpDefaultLogPattern, Parser

# Offenders listed per kind before the listing is cut short.
MAX_LISTED = 5

# Payload lengths a CAN FD frame can have (DLC 0..15).
FD_LENGTHS = frozenset((0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64))

# Our own reading of a line, for what cantools' DataFrame drops (the FD marker
# and its flags); --compare uses it alone, so it needs no DBC.
LINE_RE = re.compile(
    r"^\s*\((?P<ts>[0-9]+\.[0-9]+)\)\s+(?P<ifname>\S+)\s+"
    r"(?P<id>[0-9A-Fa-f]{3}|[0-9A-Fa-f]{8})#(?:#(?P<flags>[0-9A-Fa-f]))?"
    r"(?P<data>(?:[0-9A-Fa-f]{2})*|R[0-9]?)\s*$")


class CheckError(Exception):
    """A file cannot be read at all (missing, not a DBC). str() is the message."""


@dataclass(frozen=True)
class LogFrame:
    """What identifies a frame on the bus: no time, no interface."""

    frame_id: int
    extended: bool
    fd_flags: int | None  # None for classic frames
    data: bytes
    remote: bool

    def describe(self) -> str:
        ident = f"{self.frame_id:08X}" if self.extended else f"{self.frame_id:03X}"
        if self.remote:
            return f"{ident}#R"
        sep = "#" if self.fd_flags is None else f"##{self.fd_flags:X}"
        return f"{ident}{sep}{self.data.hex().upper()}"


def _id_key(frame_id: int, extended: bool) -> int:
    """One integer per (identifier, format): bit 31 marks 29-bit identifiers, as in cantools."""
    return frame_id | 0x80000000 if extended else frame_id


def _id_text(key: int) -> str:
    return f"0x{key & 0x1FFFFFFF:08X}" if key & 0x80000000 else f"0x{key:03X}"


def parse_frame_line(line: str) -> LogFrame | None:
    """One candump -l line as a LogFrame, None if it is not a well-formed frame."""
    m = LINE_RE.match(line)
    if m is None:
        return None
    raw = m.group("data")
    remote = raw.startswith("R")
    flags = m.group("flags")
    return LogFrame(frame_id=int(m.group("id"), 16), extended=len(m.group("id")) == 8,
                    fd_flags=int(flags, 16) if flags is not None else None,
                    data=b"" if remote else bytes.fromhex(raw), remote=remote)


@dataclass
class DecodeResult:
    decoded: int = 0
    errors: list[str] = field(default_factory=list)
    n_errors: int = 0
    unknown: Counter = field(default_factory=Counter)  # _id_key -> frames
    unknown_first_line: dict[int, int] = field(default_factory=dict)
    seen_ids: set[int] = field(default_factory=set)

    def error(self, lineno: int, text: str) -> None:
        self.n_errors += 1
        if len(self.errors) < MAX_LISTED:
            self.errors.append(f"line {lineno}: {text}")


def load_dbc(path: Path) -> cantools.database.can.Database:
    try:
        db = cantools.database.load_file(str(path), database_format="dbc", strict=True)
    except FileNotFoundError:
        raise CheckError(f"{path}: not found") from None
    except Exception as e:  # cantools raises many kinds on a bad file
        raise CheckError(f"{path}: cannot load DBC: {e}") from None
    return db


def _open_log(path: Path) -> TextIO:
    try:
        return path.open(encoding="ascii", errors="replace", newline="")
    except FileNotFoundError:
        raise CheckError(f"{path}: not found") from None
    except OSError as e:
        raise CheckError(f"{path}: {e.strerror}") from None


# cantools guesses the log format from the first line it can read; our logs
# are candump -l only, so the pattern is fixed and a stray first line cannot
# switch the parser to another format. tz=None: timestamps are simulated
# time and never shown, so skip the time-zone conversion.
_LOGREADER = Parser(None, tz=None)
_LOGREADER.pattern = CandumpDefaultLogPattern(None)


def _check_frame(db: cantools.database.can.Database, lineno: int, line: str,
                 res: DecodeResult) -> None:
    ours = parse_frame_line(line)
    try:
        parser_frame = _LOGREADER.parse(line)
    except (ValueError, OverflowError, OSError):  # e.g. a timestamp past year 9999
        parser_frame = None
    if ours is None or parser_frame is None:
        res.error(lineno, f"not a candump -l frame: {line.strip()[:80]!r}")
        return
    if ours.remote or parser_frame.is_remote_frame:
        res.error(lineno, f"remote frame {ours.describe()}: not used on these buses")
        return
    n_bytes = len(parser_frame.data)
    if ours.fd_flags is None and n_bytes > 8:
        res.error(lineno, f"classic frame with {n_bytes} bytes")
        return
    if ours.fd_flags is not None and n_bytes not in FD_LENGTHS:
        res.error(lineno, f"CAN FD frame with {n_bytes} bytes, not a valid FD length")
        return
    ext = parser_frame.is_extended_frame
    key = _id_key(parser_frame.frame_id, ext)
    try:
        # An 8-digit identifier is a 29-bit one even when its value is small:
        # it must not match a standard-format message of the same number.
        msg = db.get_message_by_frame_id(parser_frame.frame_id, force_extended_id=ext)
    except KeyError:
        res.unknown[key] += 1
        res.unknown_first_line.setdefault(key, lineno)
        return
    res.seen_ids.add(key)
    if msg.is_fd != (ours.fd_flags is not None):
        want, got = ("CAN FD", "classic") if msg.is_fd else ("classic", "CAN FD")
        res.error(lineno, f"{msg.name}: logged as {got}, DBC says {want}")
        return
    if n_bytes != msg.length:
        res.error(lineno, f"{msg.name}: {n_bytes} bytes, DBC says {msg.length}")
        return
    try:
        db.decode_message(parser_frame.frame_id, parser_frame.data, decode_choices=False,
                          allow_truncated=False, force_extended_id=ext)
    except Exception as e:  # a decode failure of any kind is this frame's error
        res.error(lineno, f"{msg.name}: decode failed: {e}")
        return
    res.decoded += 1


def decode_log(db: cantools.database.can.Database, log_path: Path) -> DecodeResult:
    res = DecodeResult()
    with _open_log(log_path) as f:
        for lineno, line in enumerate(f, start=1):
            line = line.rstrip("\r\n")
            if not line.strip():
                continue
            _check_frame(db, lineno, line, res)
    return res


def missing_cyclic_ids(expect_db: cantools.database.can.Database, seen: set[int]) -> list[str]:
    return [f"{m.name} ({_id_text(_id_key(m.frame_id, m.is_extended_frame))})"
            for m in expect_db.messages
            if m.cycle_time and _id_key(m.frame_id, m.is_extended_frame) not in seen]


def _frames(path: Path) -> Iterator[tuple[int, LogFrame | None, str]]:
    with _open_log(path) as f:
        for lineno, line in enumerate(f, start=1):
            line = line.rstrip("\r\n")
            if line.strip():
                yield lineno, parse_frame_line(line), line


def compare_logs(a_path: Path, b_path: Path) -> tuple[int, str | None]:
    """(frames compared, first difference or None). Time and interface are ignored."""
    a_iter, b_iter = _frames(a_path), _frames(b_path)
    n = 0
    while True:
        a, b = next(a_iter, None), next(b_iter, None)
        if a is None and b is None:
            return n, None
        if a is None or b is None:
            longer, (lineno, _frame, text) = (b_path, b) if a is None else (a_path, a)
            shorter = a_path if a is None else b_path
            return n, (f"{shorter} ends after {n} frames; {longer} goes on at line {lineno}: "
                       f"{text.strip()}")
        (la, fa, ta), (lb, fb, tb) = a, b
        if fa is None or fb is None:
            bad_path, bad_line, bad_text = (a_path, la, ta) if fa is None else (b_path, lb, tb)
            return n, f"{bad_path} line {bad_line}: not a candump -l frame: {bad_text.strip()[:80]!r}"
        if fa != fb:
            return n, (f"frame {n + 1} differs: {a_path} line {la}: {fa.describe()} vs "
                       f"{b_path} line {lb}: {fb.describe()}")
        n += 1


def report_decode(res: DecodeResult, log_path: Path) -> None:
    print(f"{log_path}: decoded {res.decoded} frames, {len(res.unknown)} unknown IDs, "
          f"{res.n_errors} errors")
    for fid in list(res.unknown)[:MAX_LISTED]:
        print(f"  unknown ID {_id_text(fid)}: {res.unknown[fid]} frames, first at line "
              f"{res.unknown_first_line[fid]}")
    if len(res.unknown) > MAX_LISTED:
        print(f"  ... and {len(res.unknown) - MAX_LISTED} more unknown IDs")
    for text in res.errors:
        print(f"  {text}")
    if res.n_errors > len(res.errors):
        print(f"  ... and {res.n_errors - len(res.errors)} more errors")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Strict cantools decode of a candump -l log.")
    ap.add_argument("dbc", metavar="DBC", type=Path, help="database to decode with")
    ap.add_argument("log", metavar="LOG", type=Path, help="candump -l log")
    ap.add_argument("--expect-ids-from", metavar="DBC", type=Path, dest="expect_dbc",
                    help="every cyclic message of this DBC must appear in LOG")
    ap.add_argument("--compare", metavar="OTHER_LOG", type=Path,
                    help="LOG and OTHER_LOG must hold the same frames in the same order")
    args = ap.parse_args(argv)

    try:
        db = load_dbc(args.dbc)
        expect_db = load_dbc(args.expect_dbc) if args.expect_dbc else None
        res = decode_log(db, args.log)
        report_decode(res, args.log)
        ok = not res.unknown and res.n_errors == 0
        if expect_db is not None:
            missing = missing_cyclic_ids(expect_db, res.seen_ids)
            print(f"expected cyclic messages: {len(missing)} missing")
            for name in missing[:MAX_LISTED * 4]:
                print(f"  missing: {name}")
            ok = ok and not missing
        if args.compare is not None:
            n, diff = compare_logs(args.log, args.compare)
            if diff is None:
                print(f"compare: {n} frames, identical")
            else:
                print(f"compare: {diff}")
                ok = False
    except CheckError as e:
        print(f"decode_check: error: {e}", file=sys.stderr)
        return 1
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
