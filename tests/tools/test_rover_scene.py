"""rover_scene.py: the frame tree and the scene of the MCAP replay (export_mcap.py)."""

import math

import pytest
import rover_scene

GEOMETRY = {"track_m": 1.44, "front_m": 0.65, "rear_m": 0.805, "wheel_radius_m": 0.1425,
            "wheel_width_m": 0.12, "side_pivot_x_m": 0.325, "side_pivot_z_m": 0.30,
            "rear_pivot_x_m": -0.805, "rear_pivot_z_m": 0.30}


def _row(**over):
    row = {"x_m": 1.0, "y_m": -2.0, "z_m": 0.14, "roll_rad": 0.01, "pitch_rad": -0.02, "heading_rad": 2.5,
           "bogie_l_rad": 0.1, "bogie_r_rad": -0.1, "bogie_rear_rad": 0.05}
    row.update({f"steer_{w}_rad": 0.3 for w in rover_scene.WHEELS})
    row.update(over)
    return row


@pytest.mark.parametrize("rpy", [(0.0, 0.0, 0.0), (0.1, -0.2, 3.0), (-0.5, 0.4, -2.0)])
def test_quaternion_round_trips_roll_pitch_yaw(rpy):
    q = dict(zip("xyzw", rover_scene.quat_rpy(*rpy)))
    assert math.isclose(sum(v * v for v in q.values()), 1.0)
    assert rover_scene.rpy_of_quat(q) == pytest.approx(rpy, abs=1e-12)


def test_one_transform_per_frame_with_the_body_pose_of_the_row():
    rover = rover_scene.Rover(GEOMETRY)
    tfs = rover.transforms(_row(), {w: 0.0 for w in rover_scene.WHEELS})
    assert [t[1] for t in tfs] == list(rover_scene.BODIES)
    parent, child, tr, q = tfs[0]
    assert (parent, child, tr) == ("world", "body", (1.0, -2.0, 0.14))
    assert rover_scene.rpy_of_quat(dict(zip("xyzw", q))) == pytest.approx((0.01, -0.02, 2.5))


def test_wheel_centres_sit_at_the_axles_in_the_body_frame():
    rover = rover_scene.Rover(GEOMETRY)
    for w, (x, y) in {"FL": (0.65, 0.72), "MR": (0.0, -0.72), "RL": (-0.805, 0.72)}.items():
        px, py, pz = rover.pivot[rover_scene.BOGIE_OF[w]]
        lx, ly, lz = rover.leg[w]
        assert (px + lx, py + ly, pz + lz) == pytest.approx((x, y, 0.0))


def test_slope_terrain_is_a_tilted_ground_and_boxes_are_cubes(tmp_path):
    ents = rover_scene.terrain_entities({"kind": "slope", "rise_y_deg": 10,
                                         "boxes": [{"x_m": 3, "y_m": 0, "length_m": 3, "width_m": 4,
                                                    "height_m": 0.15}]}, tmp_path)
    ground, box = ents[0]["cubes"]
    roll, _pitch, _yaw = rover_scene.rpy_of_quat(ground["pose"]["orientation"])
    assert roll == pytest.approx(math.radians(10))
    assert box["size"] == {"x": 3.0, "y": 4.0, "z": 0.15} and box["pose"]["position"]["z"] == 0.075


@pytest.mark.parametrize("binary", [False, True])
def test_height_field_is_two_triangles_per_cell(tmp_path, binary):
    vals = [0, 10, 20, 30, 40, 50]
    if binary:
        (tmp_path / "h.pgm").write_bytes(b"P5\n# c\n3 2\n255\n" + bytes(vals))
    else:
        (tmp_path / "h.pgm").write_text("P2\n# c\n3 2\n255\n" + " ".join(map(str, vals)) + "\n")
    ents = rover_scene.terrain_entities({"kind": "heightfield", "file": "h.pgm", "cell_m": 0.5,
                                         "height_scale_m": 0.01, "origin_x_m": -1.0}, tmp_path)
    pts = ents[0]["triangles"][0]["points"]
    assert len(pts) == 2 * 2 * 3  # (3-1) x (2-1) cells
    assert pts[0] == {"x": -1.0, "y": 0.0, "z": 0.0}
    assert max(p["z"] for p in pts) == pytest.approx(0.5)


def test_rover_shapes_are_fixed_to_their_frames():
    ents = rover_scene.rover_entities(rover_scene.Rover(GEOMETRY))
    assert {e["id"] for e in ents} == set(rover_scene.BODIES)
    assert all(e["frame_id"] == e["id"] and e["frame_locked"] for e in ents)
