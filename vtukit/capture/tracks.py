"""A camera's tracks: the per-frame identification result and the tracks CSV
(frame, marker, u, v, area, status) that the tracker writes and reconstruction reads."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from vtukit.core.csvio import read_csv

SEEN, MISSING, FILLED = "seen", "missing", "filled"
COLUMNS = ("frame", "marker", "u", "v", "area", "status")
CSV_HEADER = ",".join(COLUMNS)


@dataclass
class FrameResult:
    """One frame's identification: uv NaN where missing; `estimate` is where each marker is
    believed to be (for QC drawings only, never written as a measurement)."""

    frame: int
    uv: np.ndarray
    area: np.ndarray
    status: list[str]
    estimate: np.ndarray
    n_blobs: int
    merged: list[tuple[int, ...]] = field(default_factory=list)
    error: str | None = None


def csv_rows(result: FrameResult, ids: tuple[int, ...]) -> Iterator[list[str]]:
    """The frame's rows of the tracks CSV (COLUMNS); a missing marker has empty u, v, area and a
    filled one an empty area (it was not measured)."""
    for m, marker in enumerate(ids):
        status = result.status[m]
        if status == MISSING:
            yield [str(result.frame), str(marker), "", "", "", status]
            continue
        u, v = result.uv[m]
        area = "" if status == FILLED else f"{result.area[m]:g}"
        yield [str(result.frame), str(marker), f"{u:.4f}", f"{v:.4f}", area, status]


def read_tracks(path: Path) -> dict[str, np.ndarray]:
    """A tracks CSV as arrays: frame, marker (int), u, v, area (NaN when empty), status (str)."""
    header, rows = read_csv(path)
    if tuple(header) != COLUMNS:
        raise ValueError(f"{path}: not a tracks file (header must be {CSV_HEADER!r})")
    cols = list(zip(*rows, strict=False)) or [()] * 6
    number = lambda c: np.array([float(x) if x else np.nan for x in c])  # noqa: E731
    return {
        "frame": np.array(cols[0], int),
        "marker": np.array(cols[1], int),
        "u": number(cols[2]),
        "v": number(cols[3]),
        "area": number(cols[4]),
        "status": np.array(cols[5], str),
    }
