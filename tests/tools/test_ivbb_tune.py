"""ivbb_tune.py: a sweep point's gains in the rover file, the verdict comparison, and the
rank-order choice of the first candidate that keeps every campaign verdict (with a fake ade-sil)."""

import csv
import os
import sys
import textwrap

import pytest

import ivbb_tune as it

SWEEP = """\
name: s
seeds: 1
manoeuvres:
  - {name: m, scenario: m.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: ki_a_per_rad, axes: drv, label: ki, values: [2.5, 15]}
    - {firmware: kp_a_per_radps, axes: str, values: [1.5]}
  metrics: {axis: drv_fr, step_s: 1.0}
"""
ROVER = "name: ivbb\n# overrides\nfirmware: {}\n# after\n"
COLS = ("class", "manoeuvre", "seed", "wheel_travel_m", "wheel_allowed_m", "body_travel_m",
        "body_allowed_m", "drive_current_after_stop_a", "envelope_travel_m", "steer_excess_rad",
        "safe", "clauses", "reason")


def test_a_point_maps_to_rover_file_entries(tmp_path):
    f = tmp_path / "sweep.yaml"
    f.write_text(SWEEP)
    assert it.sweep_overrides(f, "ki=2.5 kp_a_per_radps=1.5") == {
        "drv.ki_a_per_rad": 2.5, "str.kp_a_per_radps": 1.5}
    with pytest.raises(it.ToolError, match="no swept parameter 'kd'"):
        it.sweep_overrides(f, "kd=1")
    f.write_text(SWEEP.replace("{firmware: ki_a_per_rad, axes: drv,", "{rover: drive.efficiency,"))
    with pytest.raises(it.ToolError, match="only firmware parameters"):
        it.sweep_overrides(f, "ki=2.5")


def test_firmware_block_is_set_and_other_entries_kept():
    text = it.set_firmware(ROVER, {"drv.ki_a_per_rad": 2.5, "drv.w_pos_per_s": 1.0})
    assert text == ("name: ivbb\n# overrides\nfirmware:\n  drv.ki_a_per_rad: 2.5\n"
                    "  drv.w_pos_per_s: 1\n# after\n")
    again = it.set_firmware(text, {"drv.ki_a_per_rad": 15.0, "str.ki_a_per_rad": 7.5})
    assert "  drv.ki_a_per_rad: 15\n  drv.w_pos_per_s: 1\n  str.ki_a_per_rad: 7.5\n# after" in again
    assert it.set_firmware(ROVER, {}) == ROVER
    with pytest.raises(it.ToolError, match="no 'firmware:' block"):
        it.set_firmware("name: x\n", {})


def row(key, safe="1", env="0.0100", clauses="", reason=""):
    return dict(zip(COLS, (*key, "0.05", "0.04", "0", "0", "0.001", env, "0.002", safe, clauses, reason)))


def test_only_safe_to_unsafe_changes_reject_and_margins_name_the_tightest_episode():
    k1, k2 = ("io_drop", "point_turn", "15"), ("crc", "crab", "3")
    base = it.Checked("ref", verdicts={"ft": {k1: row(k1), k2: row(k2, "0", clauses="d")}})
    cand = it.Checked("c", verdicts={"ft": {k1: row(k1, "0", "0.0204", "f", "arc"), k2: row(k2)}})
    bad = it.new_unsafe(base, cand)
    assert len(bad) == 1 and "io_drop/point_turn/15: unsafe f (arc)" in bad[0]
    assert "0.0204 m (reference 0.0100 m)" in bad[0]
    lines = it.margin_lines(cand.verdicts["ft"])
    assert "(a) wheel travel in a stop, m: worst 0.0100 of 0.02" in lines[0]
    assert lines[3].endswith("worst 0.0204 of 0.02 (io_drop/point_turn/15)")
    assert it.counts(cand) == "ft: 1 safe, 1 unsafe of 2"
    cand.verdicts["ft"][("new", "m", "1")] = row(("new", "m", "1"))
    with pytest.raises(it.ToolError, match="missing from the reference run"):
        it.new_unsafe(base, cand)


FAKE = """\
#!{py}
# A stand-in for ade-sil: 'suite' passes; 'campaign' writes one episode that is
# unsafe when the rover file holds drive ki 2.5 with steering kp 1.5 (the first candidate).
import csv, os, sys
a = sys.argv[1:]
out = a[a.index("--out") + 1]
os.makedirs(out, exist_ok=True)
rover = open(os.environ["ADE_SIL_ROOT"] + "/sil/rovers/ivbb.yaml").read()
if a[0] == "campaign":
    bad = "drv.ki_a_per_rad: 2.5" in rover and "str.kp_a_per_radps: 1.5" in rover
    with open(out + "/campaign.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow({cols})
        w.writerow(["c", "m", "1", 0, 0, 0, 0, 0, 0.03 if bad else 0.01, 0, 0 if bad else 1,
                    "f" if bad else "", ""])
sys.exit(0)
"""


def fake_repo(tmp_path):
    repo = tmp_path / "repo"
    (repo / "sil/rovers").mkdir(parents=True)
    (repo / "sil/rovers/ivbb.yaml").write_text(ROVER)
    (repo / "sweep.yaml").write_text(SWEEP.replace("values: [1.5]", "values: [1.5, 3]"))
    sweep = repo / "sweep_out"
    sweep.mkdir()
    with (sweep / "sweep.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(("class", "overshoot_pct", "settling_s", "sse_pct", "ripple_a"))
        w.writerows([("ki=2.5 kp_a_per_radps=1.5", "2", "0.3", "0", "0.004"),
                     ("ki=2.5 kp_a_per_radps=3", "2", "0.4", "0", "0.004"),
                     ("ki=15 kp_a_per_radps=1.5", "10", "0.3", "0", "0.004"),
                     ("ki=15 kp_a_per_radps=3", "3", "0.5", "0", "0.004")])
    fake = repo / "ade-sil"
    fake.write_text(FAKE.format(py=sys.executable, cols=repr(COLS)))
    fake.chmod(0o755)
    return repo


def test_the_first_candidate_keeping_every_verdict_is_chosen(tmp_path, capsys, monkeypatch):
    repo = fake_repo(tmp_path)
    monkeypatch.setenv("ADE_SIL_ROOT", str(repo))
    out = tmp_path / "out"
    args = ["--sweep", str(repo / "sweep.yaml"), "--sweep-dir", str(repo / "sweep_out"),
            "--ref", "ki=15 kp_a_per_radps=1.5", "--campaign", str(repo / "ft.yaml"),
            "--validation", str(repo), "--bin", str(repo / "ade-sil"), "--out", str(out)]
    assert it.main(args) == 0
    text = capsys.readouterr().out
    assert "candidate ki=2.5 kp_a_per_radps=1.5: rejected" in text
    assert "newly unsafe: ft c/m/1: unsafe f" in text
    assert "candidate ki=2.5 kp_a_per_radps=3: ADMISSIBLE" in text
    assert "chosen: ki=2.5 kp_a_per_radps=3" in text
    assert textwrap.dedent("""\
        rover file block:
          firmware:
            drv.ki_a_per_rad: 2.5
            str.kp_a_per_radps: 3""") in text
    assert (out / "tune.md").read_text().strip() == text.strip()
    assert (repo / "sil/rovers/ivbb.yaml").read_text() == ROVER  # the repository is untouched
    assert not any(p.name.startswith("root-") for p in out.iterdir())
    os.remove(repo / "ade-sil")
    assert it.main(args) == 2


def test_reference_verdicts_can_come_from_runs_already_made(tmp_path, capsys, monkeypatch):
    repo = fake_repo(tmp_path)
    monkeypatch.setenv("ADE_SIL_ROOT", str(repo))
    ref = tmp_path / "ref"
    (ref / "ft").mkdir(parents=True)
    args = ["--sweep", str(repo / "sweep.yaml"), "--sweep-dir", str(repo / "sweep_out"),
            "--ref", "ki=15 kp_a_per_radps=1.5", "--campaign", str(repo / "ft.yaml"), "--ref-dir", str(ref),
            "--validation", str(repo), "--bin", str(repo / "ade-sil"), "--out", str(tmp_path / "out")]
    assert it.main(args) == 2
    assert "--ref-dir: no " in capsys.readouterr().err
    with (ref / "ft/campaign.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLS)
        w.writerow(["c", "m", "1", 0, 0, 0, 0, 0, 0.01, 0, 1, "", ""])
    assert it.main(args) == 0
    text = capsys.readouterr().out
    assert f"reference outputs of {ref}" in text and "chosen: ki=2.5 kp_a_per_radps=3" in text
    assert not (tmp_path / "out" / it.slug("ki=15 kp_a_per_radps=1.5")).exists()  # not run
