"""Atomic outputs: a killed job or a failed check never leaves a half-written file behind."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import yaml


def clear_stale_partials(final: Path) -> None:
    """Remove what a killed earlier attempt at `final` left: its `.<name>.*.partial` siblings.
    Safe because one job at a time writes a given output (Snakemake's guarantee)."""
    for stale in final.parent.glob(f".{final.name}.*.partial"):
        if stale.is_dir() and not stale.is_symlink():
            shutil.rmtree(stale, ignore_errors=True)
        else:
            stale.unlink(missing_ok=True)


def current_umask() -> int:
    """The process's umask (os.umask can only be read by setting it: set it back at once)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _partial_sibling(final: Path) -> dict[str, str | Path]:
    """tempfile.mkstemp / mkdtemp arguments for a fresh temporary next to `final` (same file
    system, so the rename into place is atomic), after clearing a killed attempt's leftovers."""
    final.parent.mkdir(parents=True, exist_ok=True)
    clear_stale_partials(final)
    return {"prefix": f".{final.name}.", "suffix": ".partial", "dir": final.parent}


@contextmanager
def atomic_dir(final: str | Path) -> Iterator[Path]:
    """Yield a temporary sibling directory; on success it replaces `final` in one rename."""
    final = Path(final)
    tmp = Path(tempfile.mkdtemp(**_partial_sibling(final)))
    os.chmod(tmp, 0o777 & ~current_umask())  # mkdtemp makes it 0700 whatever the umask
    try:
        yield tmp
        if final.exists():
            shutil.rmtree(final)
        os.replace(tmp, final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


@contextmanager
def atomic_file(final: str | Path, mode: str = "w") -> Iterator:
    """Open a temporary sibling of `final` for writing; rename it into place on success."""
    fd, tmp = tempfile.mkstemp(**_partial_sibling(Path(final)))
    os.fchmod(fd, 0o666 & ~current_umask())  # mkstemp makes it 0600 whatever the umask
    try:
        with os.fdopen(fd, mode) as handle:
            yield handle
        os.replace(tmp, final)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_yaml(path: str | Path, data) -> None:
    with atomic_file(path) as handle:
        yaml.safe_dump(data, handle, sort_keys=False, default_flow_style=None, width=100)
