#!/usr/bin/env python3
"""Worst-case bus load of a classic-CAN database, stuff bits counted.

Every cyclic message is counted at its GenMsgCycleTime; an event message at
its GenMsgMinInterval (the fastest it may be sent). A message with neither is
an error: its worst case is unbounded. Frame length is the worst case of
Tindell & Burns: 8n + 47 + floor((34 + 8n - 1) / 4) bits for an 11-bit ID
(n data bytes; 47 bits of fixed fields incl. 3 bits interframe space; the
stuffable region is SOF..CRC), 8n + 67 + floor((54 + 8n - 1) / 4) for 29-bit.
"""
import argparse
import sys

import cantools


def frame_bits(n_bytes, extended):
    if extended:
        return 8 * n_bytes + 67 + (54 + 8 * n_bytes - 1) // 4
    return 8 * n_bytes + 47 + (34 + 8 * n_bytes - 1) // 4


def message_period_ms(msg):
    if msg.cycle_time:
        return msg.cycle_time, "cycle"
    attrs = msg.dbc.attributes if msg.dbc else {}
    if "GenMsgMinInterval" in attrs and attrs["GenMsgMinInterval"].value > 0:
        return attrs["GenMsgMinInterval"].value, "min-interval"
    return None, None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dbc")
    ap.add_argument("--bitrate", type=int, default=0, help="bit/s (default: the DBC's Baudrate attribute, else 1000000)")
    ap.add_argument("--max-percent", type=float, default=None, help="exit 1 if the load is above this")
    ap.add_argument("--quiet", action="store_true", help="print only the total")
    args = ap.parse_args()
    db = cantools.database.load_file(args.dbc, strict=True)
    bitrate = args.bitrate
    if not bitrate:
        battr = db.dbc.attributes.get("Baudrate") if db.dbc else None
        bitrate = int(battr.value) if battr else 1000000
    total = 0.0
    rows = []
    for msg in sorted(db.messages, key=lambda m: m.frame_id):
        if msg.is_fd:
            sys.exit(f"busload: {msg.name} is a CAN FD frame; this script is for classic CAN")
        period, why = message_period_ms(msg)
        if period is None:
            sys.exit(f"busload: {args.dbc}: {msg.name} has neither GenMsgCycleTime nor GenMsgMinInterval; its worst case is unbounded")
        bits = frame_bits(msg.length, msg.is_extended_frame)
        bps = bits * 1000.0 / period
        total += bps
        rows.append((msg.frame_id, msg.name, msg.length, bits, period, why, bps))
    pct = 100.0 * total / bitrate
    if not args.quiet:
        print(f"{'id':>5}  {'message':<16} {'dlc':>3} {'bits':>4} {'period_ms':>9} {'basis':<12} {'bit/s':>8}")
        for fid, name, dlc, bits, period, why, bps in rows:
            print(f"0x{fid:03X}  {name:<16} {dlc:>3} {bits:>4} {period:>9} {why:<12} {bps:>8.0f}")
    print(f"busload: {args.dbc}: worst case {total:.0f} bit/s = {pct:.2f} % of {bitrate} bit/s"
          + (f" (limit {args.max_percent:g} %)" if args.max_percent is not None else ""))
    if args.max_percent is not None and pct > args.max_percent:
        print(f"busload: FAIL: {pct:.2f} % > {args.max_percent:g} %")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
