"""export_mcap.py — a run as an MCAP file for a 3-D replay in Foxglove.

Written with the mcap library (its Writer); messages are JSON, so every
topic can be read without generated code. Topics:
  /tf            foxglove.FrameTransform, one per frame per signals.csv row
                 (every 10 ms): body, the three bogies, six legs, six wheels
                 (rover_scene.py has the frame tree)
  /scene         foxglove.SceneUpdate at t = 0: the rover's shapes, each fixed
                 to its frame, and the terrain (flat, slope, height field, boxes)
  /wheels        ade_sil.WheelStates every 10 ms: each wheel's commanded and
                 actual steering angle and rate, and its motor currents
  /can/flight    ade_sil.CanFrame, every frame of flight.log
  /can/io        ade_sil.CanFrame, every frame of io.log (CAN FD)
The JSON schemas below are ours, shaped as Foxglove's JSON schemas for the
two foxglove.* topics so that its 3D panel shows them.
"""

from __future__ import annotations

import csv
import heapq
import json
from pathlib import Path
from typing import Any, Iterator

import yaml
from mcap.writer import Writer

import export_can
import rover_scene

_TIME = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
_VEC = {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}}
_QUAT = {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}}

SCHEMAS = {
    "foxglove.FrameTransform": {
        "title": "foxglove.FrameTransform", "type": "object",
        "properties": {"timestamp": _TIME, "parent_frame_id": {"type": "string"},
                       "child_frame_id": {"type": "string"}, "translation": _VEC, "rotation": _QUAT},
    },
    "foxglove.SceneUpdate": {
        "title": "foxglove.SceneUpdate", "type": "object",
        "properties": {"deletions": {"type": "array"}, "entities": {"type": "array"}},
    },
    "ade_sil.WheelStates": {
        "title": "ade_sil.WheelStates", "type": "object",
        "properties": {"timestamp": _TIME, "wheels": {"type": "array", "items": {"type": "object"}}},
    },
    "ade_sil.CanFrame": {
        "title": "ade_sil.CanFrame", "type": "object",
        "properties": {"timestamp": _TIME, "bus": {"type": "string"}, "id": {"type": "integer"},
                       "extended": {"type": "boolean"}, "fd": {"type": "boolean"},
                       "brs": {"type": "boolean"}, "data_hex": {"type": "string"}},
    },
}

TOPICS = (("/tf", "foxglove.FrameTransform"), ("/scene", "foxglove.SceneUpdate"),
          ("/wheels", "ade_sil.WheelStates"), ("/can/flight", "ade_sil.CanFrame"),
          ("/can/io", "ade_sil.CanFrame"))


def _stamp(ns: int) -> dict:
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def _rows(run_dir: Path) -> list[dict[str, float]]:
    with open(run_dir / "signals.csv", newline="", encoding="ascii") as fh:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]


def _scenario(run_dir: Path, root: Path, rovers: Path) -> tuple[dict, dict]:
    """The rover geometry (rovers/<name>.yaml) and the scenario's terrain, found
    from summary.json; a relative scenario path is taken from root."""
    summary = json.loads((run_dir / "summary.json").read_text(encoding="utf-8"))
    sc_path = Path(summary["scenario"])
    if not sc_path.is_absolute():
        sc_path = root / sc_path
    sc = yaml.safe_load(sc_path.read_text(encoding="utf-8"))
    rover = yaml.safe_load((rovers / f"{sc['rover']}.yaml").read_text(encoding="utf-8"))
    terrain = sc.get("terrain") or {"kind": "flat"}
    terrain["_dir"] = str(sc_path.parent)
    return rover["geometry"], terrain


def _wheel_states(row: dict[str, float], ns: int) -> dict:
    wheels = []
    for w in rover_scene.WHEELS:
        wheels.append({"name": w, "steer_rad": row[f"steer_{w}_rad"], "steer_ref_rad": row[f"steer_ref_{w}_rad"],
                       "rate_radps": row[f"rate_{w}_radps"], "rate_ref_radps": row[f"rate_ref_{w}_radps"],
                       "drv_current_a": row[f"drv_current_{w}_a"],
                       "str_current_a": row[f"str_current_{w}_a"]})
    return {"timestamp": _stamp(ns), "wheels": wheels}


def _plant_messages(run_dir: Path, rover: rover_scene.Rover) -> Iterator[tuple[int, str, Any]]:
    """(time ns, topic, message) of /tf and /wheels, one set per signals.csv row, in time order."""
    spin = {w: 0.0 for w in rover_scene.WHEELS}
    prev_t = None
    for row in _rows(run_dir):
        if prev_t is not None:
            for w in rover_scene.WHEELS:  # the wheel angle is not logged: integrate its rate
                spin[w] += row[f"rate_{w}_radps"] * (row["t_s"] - prev_t)
        prev_t = row["t_s"]
        ns = round(row["t_s"] * 1e9)
        for parent, child, tr, q in rover.transforms(row, spin):
            yield (ns, "/tf", {"timestamp": _stamp(ns), "parent_frame_id": parent, "child_frame_id": child,
                               "translation": dict(zip("xyz", tr)), "rotation": dict(zip("xyzw", q))})
        yield (ns, "/wheels", _wheel_states(row, ns))


def _can_messages(path: Path, bus: str) -> Iterator[tuple[int, str, Any]]:
    """(time ns, topic, message) of every frame of one candump log, in its (time) order."""
    for m in export_can.read_log(path):
        ns = round(m.timestamp * 1e9)
        yield (ns, f"/can/{bus}", {"timestamp": _stamp(ns), "bus": bus, "id": m.arbitration_id,
                                    "extended": m.is_extended_id, "fd": m.is_fd,
                                    "brs": bool(m.bitrate_switch), "data_hex": bytes(m.data).hex()})


def write_mcap(run_dir: Path, out: Path, root: Path, rovers: Path | None = None) -> int:
    """The whole replay into out; returns the number of messages written."""
    geometry, terrain = _scenario(run_dir, root, rovers or root / "sil" / "rovers")
    rover = rover_scene.Rover(geometry)
    scene = {"deletions": [], "entities": rover_scene.rover_entities(rover)
             + rover_scene.terrain_entities(terrain, Path(terrain["_dir"]))}
    # Every source is in time order already: merged as streams, so a long run is not held in memory
    # (ties keep the sources' order: the scene, a row's transforms in tree order, then the buses).
    sources = [iter([(0, "/scene", scene)]), _plant_messages(run_dir, rover)]
    for bus, log, _dbc, _chan in export_can.BUSES:
        p = export_can.log_path(run_dir, log)
        if p is not None:
            sources.append(_can_messages(p, bus))
    msgs = heapq.merge(*sources, key=lambda m: m[0])
    with open(out, "wb") as fh:
        w = Writer(fh)
        w.start(profile="", library="ade-sil export")
        ids = {}
        for name, schema in SCHEMAS.items():
            ids[name] = w.register_schema(name=name, encoding="jsonschema",
                                          data=json.dumps(schema).encode())
        chans = {t: w.register_channel(topic=t, message_encoding="json", schema_id=ids[s]) for t, s in TOPICS}
        seq = 0
        for ns, topic, msg in msgs:
            w.add_message(channel_id=chans[topic], log_time=ns, publish_time=ns, sequence=seq,
                          data=json.dumps(msg, separators=(",", ":")).encode())
            seq += 1
        w.finish()
    return seq
