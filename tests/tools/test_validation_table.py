"""validation_table.py: one row per expectation, aligned text or Markdown, exit code."""

import json

import synth
import validation_table as vt


def runs(tmp_path):
    good = synth.make_run(tmp_path / "m1", name="M1 Ackermann")
    bad = synth.make_run(tmp_path / "m2", name="M2 point turn", value=1.2, passed=False)
    return good, bad


def test_all_passing_suite_exits_0_with_one_row_per_expectation(tmp_path, capsys):
    good, _ = runs(tmp_path)
    assert vt.main([str(good)]) == 0
    out = capsys.readouterr().out.splitlines()
    rows = [line for line in out if line.startswith("M1 Ackermann")]
    assert len(rows) == 2
    assert rows[0].split() == ["M1", "Ackermann", "trajectory", "radius", "1.003", "m", "1", "±",
                               "0.02", "m", "trajectory", "diameter", "equal", "same", "1", "m",
                               "pass"]
    assert f"report: {good / 'report.html'} (not written yet)" in out
    assert out[-1] == "validation: 2 of 2 checks passed"


def test_columns_are_aligned(tmp_path, capsys):
    good, bad = runs(tmp_path)
    vt.main([str(good), str(bad)])
    lines = capsys.readouterr().out.split("\n\n")[0].splitlines()
    header, rule, body = lines[0], lines[1], lines[2:]
    starts = [i for i, ch in enumerate(rule) if ch == "-" and (i == 0 or rule[i - 1] == " ")]
    assert len(starts) == len(vt.HEADERS)
    for line in [header, *body]:
        for s in starts[1:]:
            assert line[s - 1] == " " and line[s] != " ", (line, s)


def test_a_failed_expectation_fails_the_suite(tmp_path, capsys):
    good, bad = runs(tmp_path)
    assert vt.main([str(good), str(bad)]) == 1
    out = capsys.readouterr().out
    assert "M2 point turn  trajectory radius  1.2 m" in out
    assert out.rstrip().endswith("validation: 3 of 4 checks passed — FAILED")


def test_run_that_failed_outside_its_expectations_gets_a_verdict_row(tmp_path, capsys):
    doc = synth.summary()
    doc["pass"] = False
    synth.write_signals(tmp_path)
    synth.write_summary(tmp_path, doc)
    assert vt.main([str(tmp_path)]) == 1
    assert any(line.split()[-1] == "FAIL" and "run verdict" in line
               for line in capsys.readouterr().out.splitlines())


def test_missing_summary_is_a_failing_row_and_an_error(tmp_path, capsys):
    good, _ = runs(tmp_path)
    assert vt.main([str(good), str(tmp_path / "absent")]) == 1
    captured = capsys.readouterr()
    row = [line.split() for line in captured.out.splitlines() if line.startswith("absent")]
    assert row == [["absent", "summary.json", "—", "—", "—", "—", "—", "FAIL"]]
    assert "summary.json: not found" in captured.err


def test_run_without_expectations_is_listed_and_does_not_fail(tmp_path, capsys):
    (tmp_path / "summary.json").write_text(json.dumps({"name": "idle", "pass": True}))
    (tmp_path / "report.html").write_text("<html></html>")
    assert vt.main([str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "idle  (no expectations)" in out
    assert f"report: {tmp_path / 'report.html'}\n" in out


def test_markdown_table_escapes_pipes_and_has_one_row_per_expectation(tmp_path, capsys):
    doc = synth.summary()
    doc["expectations"][0]["reference"]["seed_rover"] = "a | b"
    synth.write_signals(tmp_path)
    synth.write_summary(tmp_path, doc)
    assert vt.main(["--markdown", str(tmp_path)]) == 0
    table = capsys.readouterr().out.split("\n\n")[0].splitlines()
    assert table[0] == "| " + " | ".join(vt.HEADERS) + " |"
    assert table[1] == "|" + "---|" * len(vt.HEADERS)
    assert len(table) == 4
    assert "a \\| b" in table[2]
    assert all(line.count(" | ") == len(vt.HEADERS) - 1 for line in (table[0], table[2]))


def test_units_follow_numbers_only():
    row = vt.expectation_row("r", {"name": "d", "value": 2.9, "unit": "m", "expected": 3.0,
                                   "tolerance": 0.1, "pass": True,
                                   "reference": {"seed_rover": 2.44,
                                                 "seed_simulation": "similar"}})
    assert row.cells == ("r", "d", "2.9 m", "3 ± 0.1 m", "2.44 m", "similar", "—", "pass")
    bare = vt.expectation_row("r", {"name": "x"})
    assert bare.cells == ("r", "x", "—", "—", "—", "—", "—", "—") and bare.passed is None
    no_tol = vt.expectation_row("r", {"name": "x", "expected": 5, "unit": "s"})
    assert no_tol.cells[3] == "5 s"


def test_bounds_and_text_references_in_harness_style_summaries(tmp_path, capsys):
    doc = synth.summary()
    doc["expectations"] = [
        {"name": "heading change", "value": 285.45, "expected": 300, "tolerance": 3,
         "unit": "deg", "pass": False,
         "reference": {"seed_rover": "246", "seed_simulation": "297.18", "truth": "300"}},
        {"name": "flight-bus load", "value": 12.0, "max": 30, "unit": "%", "pass": True},
    ]
    synth.write_signals(tmp_path)
    synth.write_summary(tmp_path, doc)
    assert vt.main(["--markdown", str(tmp_path)]) == 1
    table = capsys.readouterr().out.split("\n\n")[0].splitlines()
    assert table[2] == ("| M1 Ackermann | heading change | 285.45 deg | 300 ± 3 deg | 246 deg | "
                        "297.18 deg | 300 deg | FAIL |")
    assert table[3] == "| M1 Ackermann | flight-bus load | 12 % | ≤ 30 % | — | — | — | pass |"
