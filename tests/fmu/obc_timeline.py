"""obc_timeline.py - what the OBC told each ADE in an in-process run, as the
inputs of ade.fmu (fmu/ade_fmu.c): the flight.log of `ade-sil run` decoded with
can_db/flight.dbc into per-side events (time, input values).

Timing: the in-process OBC steps after the ADEs of tick k and its frames reach
the ADEs at a tick after their log time (the bus transmits them), so an event
logged at T s is given to ade.fmu at the first communication point >= T.
"""
import cantools

SIDE_STRIDE = 0x10
AXIS_CMD_BASE = 0x100
NODE_CMD_BASE = 0x0C0
HEARTBEAT = 0x080
AXIS_ALL = 15
AXIS_NAMES = ["drv_front", "drv_middle", "drv_rear", "str_front", "str_middle", "str_rear"]


def _parse_line(line):
    """'(0000000001.000135) flight 100#AA20...' -> (t_s, id, bytes)."""
    stamp, _iface, frame = line.split()
    can_id, data = frame.split("#")
    return float(stamp.strip("()")), int(can_id, 16), bytes.fromhex(data)


def _node_event(msg, side):
    """NODE_CMD ENABLE (1) / DISABLE (2) as the axes' enable inputs."""
    cmd, axis = int(msg["Command"]), int(msg["Axis"])
    if cmd not in (1, 2):
        return {}
    axes = range(6) if axis == AXIS_ALL else [axis]
    return {f"{AXIS_NAMES[a]}.enable": cmd == 1 for a in axes if a < 6}


def _axis_event(msg, axis):
    n = AXIS_NAMES[axis]
    return {f"{n}.cmd_mode": int(msg["Mode"]), f"{n}.cmd_target": float(msg["Target"]),
            f"{n}.cmd_rate_limit": float(msg["RateLimit"]),
            f"{n}.cmd_accel_limit": float(msg["AccelLimit"])}


def load(flight_log, dbc_path):
    """Returns {0: [(t_s, {input: value})...], 1: [...]} in log order."""
    db = cantools.database.load_file(dbc_path)
    events = {0: [], 1: []}
    with open(flight_log) as fp:
        for line in fp:
            t, can_id, data = _parse_line(line)
            if can_id == HEARTBEAT:
                mode = int(db.decode_message(can_id, data, decode_choices=False)["ObcMode"])
                for side in (0, 1):
                    events[side].append((t, {"obc_mode": mode}))
                continue
            for side in (0, 1):
                base = side * SIDE_STRIDE
                if can_id == NODE_CMD_BASE + base:
                    ev = _node_event(db.decode_message(can_id, data, decode_choices=False), side)
                    if ev:
                        events[side].append((t, ev))
                elif AXIS_CMD_BASE + base <= can_id < AXIS_CMD_BASE + base + 6:
                    ev = _axis_event(db.decode_message(can_id, data, decode_choices=False),
                                     can_id - AXIS_CMD_BASE - base)
                    events[side].append((t, ev))
    return events


class Cursor:
    """Walks a side's events: due(t) gives the inputs that changed by time t."""

    def __init__(self, events):
        self.events, self.i, self.state = events, 0, {}

    def due(self, t_s):
        changed = {}
        while self.i < len(self.events) and self.events[self.i][0] <= t_s + 1e-9:
            for k, v in self.events[self.i][1].items():
                if self.state.get(k) != v:
                    self.state[k] = v
                    changed[k] = v
            self.i += 1
        return changed
