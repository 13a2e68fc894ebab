"""Atomic outputs: no half-written file under a final name, no litter from a killed attempt."""

from __future__ import annotations

import pytest

from vtukit.core.fsutil import atomic_dir, atomic_file


def test_a_failed_write_leaves_neither_the_file_nor_its_temporary(tmp_path):
    final = tmp_path / "tracks.csv"
    with pytest.raises(RuntimeError), atomic_file(final) as handle:
        handle.write("frame,marker\n0,1")
        raise RuntimeError("killed mid-write")
    assert list(tmp_path.iterdir()) == []


def test_a_killed_attempts_partials_are_cleared_by_the_next_write(tmp_path):
    final = tmp_path / "tracks.csv"
    (tmp_path / ".tracks.csv.abc123.partial").write_text("frame,mar")  # SIGKILL: no cleanup ran
    (tmp_path / ".masks.xyz.partial").mkdir()
    (tmp_path / ".masks.xyz.partial" / "0.npy").write_bytes(b"\x93NUMPY")
    (tmp_path / ".other.csv.q.partial").write_text("another output's: left alone")
    with atomic_file(final) as handle:
        handle.write("frame,marker\n")
    with atomic_dir(tmp_path / "masks") as folder:
        (folder / "masks.npz").write_bytes(b"PK")
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == [".other.csv.q.partial", "masks", "tracks.csv"]
    assert final.read_text() == "frame,marker\n"
