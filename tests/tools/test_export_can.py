"""export_can.py: reading the run's candump logs (plain or gzip) for the MF4 and BLF exports."""

import gzip

import export_can

LOG = ("(0000000000.000135) flight 080#3510000000000000\n"
       "(0000000000.000270) flight 0C0#F440001B00004040\n")
IO = "(0000000000.000136) io 010##100000000E8030000\n"


def test_plain_log_is_read_frame_by_frame(tmp_path):
    (tmp_path / "flight.log").write_text(LOG)
    frames = list(export_can.read_log(export_can.log_path(tmp_path, "flight.log")))
    assert [(f.arbitration_id, bytes(f.data).hex(), f.timestamp) for f in frames] == [
        (0x80, "3510000000000000", 0.000135), (0xC0, "f440001b00004040", 0.00027)]


def test_gzip_log_is_found_and_read_as_the_plain_one(tmp_path):
    with gzip.open(tmp_path / "io.log.gz", "wt") as fh:
        fh.write(IO)
    p = export_can.log_path(tmp_path, "io.log")
    assert p.name == "io.log.gz"
    (f,) = export_can.read_log(p)
    assert f.is_fd and f.bitrate_switch and f.arbitration_id == 0x10 and len(f.data) == 8


def test_a_run_without_io_log_has_the_flight_bus_only(tmp_path):
    (tmp_path / "flight.log").write_text(LOG)
    assert [(b, c, len(m)) for b, c, m in export_can.run_frames(tmp_path)] == [("flight", 1, 2)]
    assert export_can.log_path(tmp_path, "io.log") is None


def test_blf_of_a_flight_only_run_is_written(tmp_path):
    (tmp_path / "flight.log").write_text(LOG)
    assert export_can.write_blf(tmp_path, tmp_path / "run.blf") == 2
    assert (tmp_path / "run.blf").stat().st_size > 0
