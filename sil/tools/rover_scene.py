"""rover_scene.py — the rover's frame tree and the 3-D scene of a run, for the MCAP replay.

The plant (plant_ode/) is a rocker-bogie rover: a body, two side bogies that
pitch about their pivots, a rear bogie that rolls about its pivot, six
steering legs and six wheels. signals.csv gives the body pose, the three
bogie angles, the six steering angles and the six wheel rates every 10 ms;
this module turns one row into the transforms of every frame, and the rover's
geometry file (sil/rovers/<rover>.yaml) and the scenario's terrain into
Foxglove scene primitives. The shapes are for looking at the run: boxes and
cylinders of the geometry's sizes, not the plant's collision model.

Frames: world -> body -> bogie_L, bogie_R, bogie_rear -> leg_XX -> wheel_XX.
Axes as the rover file: x forward, y left, z up; the body origin is the centre
of the middle axle at wheel-centre height.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Mapping

WHEELS = ("FL", "FR", "ML", "MR", "RL", "RR")
BOGIE_OF = {"FL": "bogie_L", "ML": "bogie_L", "FR": "bogie_R", "MR": "bogie_R",
            "RL": "bogie_rear", "RR": "bogie_rear"}
BODIES = ("body", "bogie_L", "bogie_R", "bogie_rear") + tuple(f"leg_{w}" for w in WHEELS) \
    + tuple(f"wheel_{w}" for w in WHEELS)


def quat_rpy(roll: float, pitch: float, yaw: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of the rotation yaw about z, then pitch about y, then roll about x (ZYX)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def rpy_of_quat(q: Mapping[str, float]) -> tuple[float, float, float]:
    """The inverse of quat_rpy: (roll, pitch, yaw) of a {x, y, z, w} rotation."""
    x, y, z, w = q["x"], q["y"], q["z"], q["w"]
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


class Rover:
    """Where each joint sits, from the geometry block of a rover file."""

    def __init__(self, geometry: Mapping[str, float]):
        g = geometry
        self.g = g
        half = g["track_m"] / 2
        sx, sz = g["side_pivot_x_m"], g["side_pivot_z_m"]
        rx, rz = g["rear_pivot_x_m"], g["rear_pivot_z_m"]
        self.pivot = {"bogie_L": (sx, half, sz), "bogie_R": (sx, -half, sz), "bogie_rear": (rx, 0.0, rz)}
        # Each wheel centre in its bogie's frame (the leg's origin: steering is about the leg's z).
        wx = {"F": g["front_m"], "M": 0.0, "R": -g["rear_m"]}
        self.leg = {}
        for w in WHEELS:
            px, py, pz = self.pivot[BOGIE_OF[w]]
            y = half if w[1] == "L" else -half
            self.leg[w] = (wx[w[0]] - px, y - py, -pz)

    def transforms(self, row: Mapping[str, float], spin: Mapping[str, float]) -> list[tuple]:
        """(parent, child, translation, rotation) of every frame for one signals.csv row;
        spin: each wheel's angle about its axle (the integral of its rate)."""
        out = [("world", "body", (row["x_m"], row["y_m"], row["z_m"]),
                quat_rpy(row["roll_rad"], row["pitch_rad"], row["heading_rad"]))]
        out.append(("body", "bogie_L", self.pivot["bogie_L"], quat_rpy(0, row["bogie_l_rad"], 0)))
        out.append(("body", "bogie_R", self.pivot["bogie_R"], quat_rpy(0, row["bogie_r_rad"], 0)))
        out.append(("body", "bogie_rear", self.pivot["bogie_rear"], quat_rpy(row["bogie_rear_rad"], 0, 0)))
        for w in WHEELS:
            out.append((BOGIE_OF[w], f"leg_{w}", self.leg[w], quat_rpy(0, 0, row[f"steer_{w}_rad"])))
        for w in WHEELS:
            out.append((f"leg_{w}", f"wheel_{w}", (0.0, 0.0, 0.0), quat_rpy(0, spin[w], 0)))
        return out


def _pose(x=0.0, y=0.0, z=0.0, q=(0.0, 0.0, 0.0, 1.0)) -> dict:
    return {"position": {"x": x, "y": y, "z": z},
            "orientation": {"x": q[0], "y": q[1], "z": q[2], "w": q[3]}}


def _color(r, g, b, a=1.0) -> dict:
    return {"r": r, "g": g, "b": b, "a": a}


def _cube(pose: dict, sx: float, sy: float, sz: float, color: dict) -> dict:
    return {"pose": pose, "size": {"x": sx, "y": sy, "z": sz}, "color": color}


def _entity(eid: str, frame: str, **shapes: list) -> dict:
    e = {"timestamp": {"sec": 0, "nsec": 0}, "frame_id": frame, "id": eid,
         "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": True, "metadata": []}
    for kind in ("arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"):
        e[kind] = shapes.get(kind, [])
    return e


def rover_entities(rover: Rover) -> list[dict]:
    """Body box, bogie beams, legs and wheel cylinders, each fixed to its own frame."""
    g = rover.g
    grey, dark, gold = _color(0.75, 0.75, 0.78), _color(0.3, 0.3, 0.32), _color(0.85, 0.65, 0.2)
    length = g["front_m"] + g["rear_m"]
    body_z = g["side_pivot_z_m"] + 0.2
    ents = [_entity("body", "body", cubes=[_cube(_pose((g["front_m"] - g["rear_m"]) / 2, 0, body_z),
                                                   length, g["track_m"] * 0.7, 0.4, gold)])]
    side_len = g["front_m"] + 0.1
    for b in ("bogie_L", "bogie_R"):
        cx = (g["front_m"] / 2) - rover.pivot[b][0]
        ents.append(_entity(b, b, cubes=[_cube(_pose(cx, 0, -0.05), side_len, 0.05, 0.05, grey)]))
    ents.append(_entity("bogie_rear", "bogie_rear",
                        cubes=[_cube(_pose(0, 0, -0.05), 0.05, g["track_m"], 0.05, grey)]))
    r, width = g["wheel_radius_m"], g["wheel_width_m"]
    axle_y = quat_rpy(math.pi / 2, 0, 0)  # a Foxglove cylinder's axis is z; a wheel's is y
    for w in WHEELS:
        leg_h = -rover.leg[w][2]
        ents.append(_entity(f"leg_{w}", f"leg_{w}", cubes=[_cube(_pose(0, 0, leg_h / 2), 0.04, 0.04, leg_h, grey)]))
        cyl = {"pose": _pose(q=axle_y), "size": {"x": 2 * r, "y": 2 * r, "z": width},
               "bottom_scale": 1.0, "top_scale": 1.0, "color": dark}
        spoke = _cube(_pose(), 2 * r * 0.9, width * 1.05, 0.02, grey)  # shows the wheel turning
        ents.append(_entity(f"wheel_{w}", f"wheel_{w}", cylinders=[cyl], cubes=[spoke]))
    return ents


def _read_pgm(path: Path) -> tuple[int, int, list[int]]:
    """cols, rows and the values of a plain (P2) or binary (P5) PGM, '#' comments skipped."""
    raw = path.read_bytes()
    if raw[:2] == b"P5":
        head, pos, fields = raw, 2, []
        while len(fields) < 3:
            while head[pos:pos + 1].isspace():
                pos += 1
            if head[pos:pos + 1] == b"#":
                pos = head.index(b"\n", pos) + 1
                continue
            end = pos
            while not head[end:end + 1].isspace():
                end += 1
            fields.append(int(head[pos:end]))
            pos = end
        cols, rows, maxv = fields
        data = raw[pos + 1:]
        step = 2 if maxv > 255 else 1
        vals = [int.from_bytes(data[i:i + step], "big") for i in range(0, cols * rows * step, step)]
        return cols, rows, vals
    words = [w for line in raw.decode("ascii").splitlines() for w in line.split("#")[0].split()]
    cols, rows = int(words[1]), int(words[2])
    return cols, rows, [int(v) for v in words[4:4 + cols * rows]]


def _heightfield(t: Mapping[str, Any], scenario_dir: Path) -> dict:
    """The height field as a triangle list, heights[j][i] at (origin + i*cell, origin + j*cell)."""
    cols, rows, vals = _read_pgm(scenario_dir / t["file"])
    cell, scale = float(t["cell_m"]), float(t.get("height_scale_m", 1.0))
    ox, oy = float(t.get("origin_x_m", 0.0)), float(t.get("origin_y_m", 0.0))

    def p(i, j):
        return {"x": ox + i * cell, "y": oy + j * cell, "z": vals[j * cols + i] * scale}

    pts = []
    for j in range(rows - 1):
        for i in range(cols - 1):
            a, b, c, d = p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)
            pts += [a, b, c, a, c, d]
    return {"pose": _pose(), "points": pts, "color": _color(0.72, 0.45, 0.3), "colors": [], "indices": []}


def terrain_entities(terrain: Mapping[str, Any], scenario_dir: Path) -> list[dict]:
    """The ground (flat, slope or height field) and its boxes, in the world frame."""
    ground = _color(0.72, 0.45, 0.3)
    kind = terrain.get("kind", "flat")
    shapes: dict[str, list] = {"cubes": [], "triangles": []}
    if kind == "heightfield":
        shapes["triangles"].append(_heightfield(terrain, scenario_dir))
    else:
        # The plant's slope: the flat ground turned by rise_x about -y and rise_y about x.
        ax = -math.radians(float(terrain.get("rise_x_deg", 0.0)))
        ay = math.radians(float(terrain.get("rise_y_deg", 0.0)))
        q = quat_rpy(ay, ax, 0.0)
        shapes["cubes"].append(_cube(_pose(0, 0, -0.01, q), 60.0, 60.0, 0.02, ground))
    for b in terrain.get("boxes", []) or []:
        h = float(b["height_m"])
        shapes["cubes"].append(_cube(_pose(float(b["x_m"]), float(b["y_m"]), h / 2),
                                     float(b["length_m"]), float(b["width_m"]), h, _color(0.6, 0.38, 0.25)))
    return [_entity("terrain", "world", **shapes)]
