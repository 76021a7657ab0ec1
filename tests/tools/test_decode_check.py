"""decode_check.py: strict cantools decode of candump -l logs, and log comparison."""

import re
import subprocess
import sys
from pathlib import Path

import cantools
import pytest

import decode_check as dc
import synth

ROOT = Path(__file__).resolve().parents[2]
SUMMARY_RE = re.compile(r"decoded (\d+) frames, (\d+) unknown IDs, (\d+) errors")


@pytest.fixture
def dbc(tmp_path):
    return synth.write_test_dbc(tmp_path / "test.dbc")


def check(dbc_path, log_path, *extra):
    """Runs main() in-process; returns (exit code, stdout, (N, M, K))."""
    import io
    from contextlib import redirect_stdout

    buf = io.StringIO()
    with redirect_stdout(buf):
        rc = dc.main([str(dbc_path), str(log_path), *map(str, extra)])
    out = buf.getvalue()
    m = SUMMARY_RE.search(out)
    return rc, out, tuple(int(g) for g in m.groups()) if m else None


def test_good_log_with_classic_and_fd_frames_decodes_cleanly(tmp_path, dbc):
    lines = synth.good_log_lines(n_ticks=25)
    log = synth.write_log(tmp_path / "io.log", lines)
    rc, out, counts = check(dbc, log)
    assert rc == 0, out
    assert counts == (len(lines), 0, 0)


def test_blank_lines_are_skipped(tmp_path, dbc):
    lines = synth.good_log_lines(n_ticks=2)
    log = synth.write_log(tmp_path / "io.log", ["", *lines[:2], "   ", *lines[2:], ""])
    rc, _, counts = check(dbc, log)
    assert rc == 0 and counts == (len(lines), 0, 0)


def test_unknown_id_is_counted_once_per_id_and_listed_with_its_first_line(tmp_path, dbc):
    lines = synth.good_log_lines(n_ticks=3)
    lines.insert(2, synth.log_line(0.1, "io", 0x7AB, bytes(8)))
    lines.insert(5, synth.log_line(0.2, "io", 0x7AB, bytes(8)))
    lines.insert(6, synth.log_line(0.2, "io", 0x444, bytes(2)))
    rc, out, counts = check(dbc, synth.write_log(tmp_path / "x.log", lines))
    assert rc == 1
    assert counts == (len(lines) - 3, 2, 0)
    assert "unknown ID 0x7AB: 2 frames, first at line 3" in out
    assert "unknown ID 0x444: 1 frames, first at line 7" in out


def test_extended_identifier_does_not_match_a_standard_message_of_the_same_number(tmp_path, dbc):
    log = synth.write_log(tmp_path / "x.log",
                          [synth.log_line(0.0, "io", 0x100, bytes(8), extended=True)])
    rc, out, counts = check(dbc, log)
    assert rc == 1 and counts == (0, 1, 0)
    assert "unknown ID 0x00000100" in out


@pytest.mark.parametrize("line, reason", [
    (synth.log_line(0.0, "io", 0x100, bytes(7)), "CMD_TEST: 7 bytes, DBC says 8"),
    (synth.log_line(0.0, "io", 0x100, bytes(9)), "classic frame with 9 bytes"),
    (synth.log_line(0.0, "io", 0x020, bytes(32), fd_flags=1), "SENSORS_TEST: 32 bytes, DBC says 48"),
    (synth.log_line(0.0, "io", 0x020, bytes(40), fd_flags=1), "CAN FD frame with 40 bytes, not a valid FD length"),
    (synth.log_line(0.0, "io", 0x020, bytes(8)), "SENSORS_TEST: logged as classic, DBC says CAN FD"),
    (synth.log_line(0.0, "io", 0x100, bytes(8), fd_flags=1), "CMD_TEST: logged as CAN FD, DBC says classic"),
    ("(0000000000.001000) io 100#R", "remote frame 100#R"),
    ("(0000000000.001000) io 100#00112", "not a candump -l frame"),
    ("(0000000000.001000) io 10G#0011", "not a candump -l frame"),
    ("(0000000000.001000) io 1000#0011", "not a candump -l frame"),
    ("0000000000.001000 io 100#0011223344556677", "not a candump -l frame"),
    ("(0000000000.001000) io", "not a candump -l frame"),
    ("(99999999999999.000000) io 100#0011223344556677", "not a candump -l frame"),
    ("garbage", "not a candump -l frame"),
])
def test_bad_frames_are_errors_with_their_line_number(tmp_path, dbc, line, reason):
    good = synth.good_log_lines(n_ticks=2)
    log = synth.write_log(tmp_path / "x.log", [*good[:3], line, *good[3:]])
    rc, out, counts = check(dbc, log)
    assert rc == 1, out
    assert counts == (len(good), 0, 1)
    assert f"line 4: {reason}" in out


def test_error_listing_is_cut_after_the_first_few(tmp_path, dbc):
    bad = [synth.log_line(0.0, "io", 0x100, bytes(3))] * (dc.MAX_LISTED + 4)
    rc, out, counts = check(dbc, synth.write_log(tmp_path / "x.log", bad))
    assert rc == 1 and counts == (0, 0, dc.MAX_LISTED + 4)
    assert out.count("CMD_TEST: 3 bytes") == dc.MAX_LISTED
    assert "... and 4 more errors" in out


def test_expect_ids_from_reports_cyclic_messages_that_never_appear(tmp_path, dbc):
    lines = [ln for ln in synth.good_log_lines(n_ticks=3) if " 300#" not in ln]
    log = synth.write_log(tmp_path / "x.log", lines)
    rc, out, counts = check(dbc, log, "--expect-ids-from", dbc)
    assert counts == (len(lines), 0, 0)
    assert rc == 1
    assert "expected cyclic messages: 1 missing" in out and "missing: STATUS_TEST (0x300)" in out
    full = synth.write_log(tmp_path / "full.log", synth.good_log_lines(n_ticks=3))
    rc, out, _ = check(dbc, full, "--expect-ids-from", dbc)
    assert rc == 0 and "0 missing" in out


def test_compare_ignores_timestamps_and_interface_names(tmp_path, dbc):
    a = synth.write_log(tmp_path / "a.log", synth.good_log_lines(n_ticks=5, ifname="io"))
    shifted = [re.sub(r"^\((\d+\.\d+)\) io", lambda m: f"({float(m.group(1)) + 7.5:017.6f}) vcan1", ln)
               for ln in synth.good_log_lines(n_ticks=5)]
    b = synth.write_log(tmp_path / "b.log", shifted)
    assert a.read_text() != b.read_text()
    rc, out, _ = check(dbc, a, "--compare", b)
    assert rc == 0, out
    assert "compare: 11 frames, identical" in out


def test_compare_prints_the_first_differing_frame(tmp_path, dbc):
    lines = synth.good_log_lines(n_ticks=5)
    other = list(lines)
    other[4] = synth.log_line(0.002, "io", 0x020, bytes(48), fd_flags=1)
    other[7] = synth.log_line(0.003, "io", 0x020, bytes(48), fd_flags=1)
    a = synth.write_log(tmp_path / "a.log", lines)
    b = synth.write_log(tmp_path / "b.log", other)
    rc, out, _ = check(dbc, a, "--compare", b)
    assert rc == 1
    assert re.search(r"compare: frame 5 differs: \S+a\.log line 5: 020##1\w+ vs \S+b\.log line 5: "
                     r"020##1" + "00" * 48, out)
    assert "line 8" not in out


def test_compare_tells_fd_flags_apart(tmp_path):
    a = synth.write_log(tmp_path / "a.log", [synth.log_line(0, "io", 0x20, bytes(8), fd_flags=1)])
    b = synth.write_log(tmp_path / "b.log", [synth.log_line(0, "io", 0x20, bytes(8), fd_flags=0)])
    c = synth.write_log(tmp_path / "c.log", [synth.log_line(0, "io", 0x20, bytes(8))])
    assert dc.compare_logs(a, b)[1] is not None
    assert dc.compare_logs(b, c)[1] is not None
    assert dc.compare_logs(a, a) == (1, None)


def test_compare_reports_the_shorter_log(tmp_path, dbc):
    lines = synth.good_log_lines(n_ticks=3)
    a = synth.write_log(tmp_path / "a.log", lines)
    b = synth.write_log(tmp_path / "b.log", lines[:-2])
    n, diff = dc.compare_logs(a, b)
    assert n == len(lines) - 2
    assert f"b.log ends after {n} frames" in diff and f"a.log goes on at line {n + 1}" in diff
    n, diff = dc.compare_logs(b, a)
    assert f"b.log ends after {n} frames" in diff


def test_compare_reports_a_malformed_line(tmp_path):
    a = synth.write_log(tmp_path / "a.log", [synth.log_line(0, "io", 0x100, bytes(8)), "junk"])
    b = synth.write_log(tmp_path / "b.log", [synth.log_line(0, "io", 0x100, bytes(8)), "junk"])
    n, diff = dc.compare_logs(a, b)
    assert n == 1 and "a.log line 2: not a candump -l frame" in diff


def test_missing_files_give_one_error_line_and_exit_1(tmp_path, dbc):
    log = synth.write_log(tmp_path / "x.log", synth.good_log_lines(n_ticks=1))
    for args in ([tmp_path / "no.dbc", log], [dbc, tmp_path / "no.log"],
                 [dbc, log, "--compare", tmp_path / "no.log"]):
        r = subprocess.run([sys.executable, dc.__file__, *map(str, args)], capture_output=True,
                           text=True, timeout=60)
        assert r.returncode == 1
        assert r.stderr.strip().count("\n") == 0 and "not found" in r.stderr


def test_a_file_that_is_not_a_dbc_is_refused(tmp_path):
    bad = tmp_path / "bad.dbc"
    bad.write_text("BO_ this is not a database\n")
    with pytest.raises(dc.CheckError, match="cannot load DBC"):
        dc.load_dbc(bad)


@pytest.mark.parametrize("dbc_name, ifname", [("flight.dbc", "flight"), ("sil_io.dbc", "io")])
def test_every_message_of_the_project_dbcs_decodes_at_its_length(tmp_path, dbc_name, ifname):
    path = ROOT / "can_db" / dbc_name
    db = cantools.database.load_file(str(path))
    lines = [synth.log_line(0.001 * i, ifname, m.frame_id, bytes(m.length),
                            fd_flags=1 if m.is_fd else None, extended=m.is_extended_frame)
             for i, m in enumerate(db.messages)]
    log = synth.write_log(tmp_path / f"{ifname}.log", lines)
    rc, out, counts = check(path, log, "--expect-ids-from", path)
    assert rc == 0, out
    assert counts == (len(db.messages), 0, 0)


def test_a_decode_failure_is_counted_as_an_error_of_that_line(tmp_path, dbc, monkeypatch):
    db = dc.load_dbc(dbc)

    def refuse(*args, **kwargs):
        raise cantools.database.DecodeError("synthetic refusal")

    monkeypatch.setattr(db, "decode_message", refuse)
    log = synth.write_log(tmp_path / "x.log", synth.good_log_lines(n_ticks=1)[:1])
    res = dc.decode_log(db, log)
    assert (res.decoded, res.n_errors) == (0, 1)
    assert res.errors == ["line 1: SENSORS_TEST: decode failed: synthetic refusal"]
