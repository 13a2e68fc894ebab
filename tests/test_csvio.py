"""The one CSV dialect: header first, "\n" line ends, quoting only where a field needs it."""

from __future__ import annotations

from vtukit.core.csvio import read_csv, write_csv


def test_write_then_read_round_trips_and_bytes_are_the_dialect(tmp_path):
    path = tmp_path / "sub" / "t.csv"
    write_csv(path, ("frame", "marker", "note"), [[0, 1, ""], [1, 17, "a, b"]])
    assert path.read_bytes() == b'frame,marker,note\n0,1,\n1,17,"a, b"\n'
    assert read_csv(path) == (["frame", "marker", "note"], [["0", "1", ""], ["1", "17", "a, b"]])
    assert not list(path.parent.glob("*.partial*"))  # written atomically


def test_empty_file_has_no_header(tmp_path):
    (tmp_path / "e.csv").write_text("")
    assert read_csv(tmp_path / "e.csv") == ([], [])
