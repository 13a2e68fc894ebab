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


@pytest.mark.parametrize(
    ("umask", "file_mode", "dir_mode"), [(0o022, 0o644, 0o755), (0o027, 0o640, 0o750)]
)
def test_outputs_honour_the_umask(tmp_path, umask, file_mode, dir_mode):
    """Before: every result was 0600 and every folder 0700 (tempfile's modes), whatever the
    umask, so colleagues on a shared cluster could not read them."""
    import os

    before = os.umask(umask)
    try:
        with atomic_file(tmp_path / "tracks.csv") as handle:
            handle.write("frame\n")
        with atomic_dir(tmp_path / "vtu") as folder:
            (folder / "0-19").mkdir()
    finally:
        os.umask(before)
    assert (tmp_path / "tracks.csv").stat().st_mode & 0o777 == file_mode
    assert (tmp_path / "vtu").stat().st_mode & 0o777 == dir_mode
    assert (tmp_path / "vtu/0-19").stat().st_mode & 0o777 == dir_mode
