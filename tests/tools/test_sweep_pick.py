"""sweep_pick.py: the step-response criterion's ranking, the hold of admissible gains in use, exit codes."""

import csv

import sweep_pick as sp

FIELDS = ("class", "overshoot_pct", "settling_s", "sse_pct", "ripple_a")


def sweep_dir(tmp_path, rows):
    with (tmp_path / "sweep.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(FIELDS)
        w.writerows(rows)
    return tmp_path


ROWS = [
    ("ref", "10.6", "0.34", "0.0", "0.0041"),      # overshoot too large: not admissible
    ("fast", "2.3", "0.36", "0.04", "0.0040"),
    ("slow", "4.0", "0.71", "0.02", "0.0024"),
    ("noisy", "1.0", "0.20", "0.01", "0.0050"),    # ripple above the reference's
    ("offset", "1.0", "0.30", "-1.5", "0.0030"),   # steady-state error too large
    ("unsettled", "1.0", "", "0.1", "0.0030"),
]


def test_admissible_points_rank_by_settling_time(tmp_path):
    points = sp.load_points(sweep_dir(tmp_path, ROWS))
    assert [p.name for p in sp.rank(points, "ref")] == ["fast", "slow"]
    assert [p.name for p in sp.rank(points, None)] == ["noisy", "fast", "slow"]


def test_worst_episode_of_a_point_counts(tmp_path):
    rows = ROWS + [("fast", "6.0", "0.30", "0.0", "0.0030")]
    points = sp.load_points(sweep_dir(tmp_path, rows))
    assert points["fast"].overshoot_pct == 6.0 and points["fast"].settling_s == 0.36
    assert [p.name for p in sp.rank(points, "ref")] == ["slow"]


def test_admissible_gains_in_use_are_kept_unless_a_point_is_min_gain_faster(tmp_path):
    rows = [("ref", "0.05", "2.366", "0.05", "0.0062"), ("a", "0.2", "2.350", "0.2", "0.0043"),
            ("b", "0.2", "2.000", "0.2", "0.0043")]
    points = sp.load_points(sweep_dir(tmp_path, rows))
    assert [p.name for p in sp.rank(points, "ref")] == ["b", "a", "ref"]
    assert [p.name for p in sp.rank(points, "ref", min_gain=5.0)] == ["b", "ref"]
    assert [p.name for p in sp.rank(points, "ref", min_gain=20.0)] == ["ref"]


def test_names_lists_the_ranking_and_exit_codes(tmp_path, capsys):
    d = sweep_dir(tmp_path, ROWS)
    assert sp.main([str(d), "--ref", "ref", "--names"]) == 0
    assert capsys.readouterr().out.splitlines() == ["fast", "slow"]
    assert sp.main([str(d), "--ref", "ref"]) == 0
    out = capsys.readouterr().out
    assert "2 of 6 points ranked" in out and out.splitlines()[-1] == "chosen: fast"
    assert sp.main([str(d), "--ref", "nope"]) == 2
    assert "no point 'nope'" in capsys.readouterr().err
    assert sp.main([str(d), "--ref", "ref", "--max-overshoot", "0.5"]) == 1
