"""A take's per-camera tracks as arrays, and the result of reconstructing them."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from vtukit.capture.tracks import read_tracks
from vtukit.core.layout import MarkerLayout

FRONT = "front"


# Sign of a side camera's image x as head-frame z (see the module docstring).
DEPTH_SIGN = {"left": 1.0, "right": -1.0}


class ReconstructionError(ValueError):
    """Tracks that cannot give a 3D take (no neutral lip scale, unsynchronized cameras...)."""


@dataclass(frozen=True)
class CameraTracks:
    uv: np.ndarray  # (F, n, 2) undistorted px (K as the new matrix), NaN where missing
    status: np.ndarray  # (F, n) seen | missing | filled
    area: np.ndarray | None = None  # (F, n) blob px of seen markers (NaN else); None: unknown

    def alone(self) -> np.ndarray:
        """(F, n) bool: seen, with no other marker of this view within ALONE_DIAMETERS blob
        diameters (the median seen blob's): its dome neither merged nor partly hidden. All
        seen markers count as alone when the blob areas are unknown."""
        seen = self.status == "seen"
        if self.area is None or not np.isfinite(self.area[seen]).any():
            return seen
        diameter = 2.0 * np.sqrt(np.nanmedian(self.area[seen]) / np.pi)
        gaps = np.linalg.norm(self.uv[:, :, None] - self.uv[:, None], axis=-1)
        n = gaps.shape[1]
        gaps[:, np.arange(n), np.arange(n)] = np.inf
        nearest = np.nanmin(np.where(np.isnan(gaps), np.inf, gaps), axis=2)
        return seen & (nearest >= ALONE_DIAMETERS * diameter)


# How far (in blob diameters) a marker must be from every other in a view to count as alone.
ALONE_DIAMETERS = 2.0


@dataclass
class Reconstruction:
    relative: np.ndarray  # (F, n, 3) lip-relative, neutral-relative, NaN where missing
    status: np.ndarray  # (F, n) of x and y (the front camera's)
    scale: dict[str, float]  # width, height, depth_<camera>; px (orthogonal) or mm
    extra: dict[str, np.ndarray] = field(default_factory=dict)  # x_mm, y_mm, z_mm, reproj_px
    scale_gaps: dict[str, list[int]] = field(default_factory=dict)  # missing at neutral
    scale_completed: dict[str, list[int]] = field(default_factory=dict)  # from the template
    z_status: np.ndarray | None = None  # (F, n) of z on its own (None: that of x and y)
    scale_source: dict[str, str] = field(default_factory=dict)  # see neutral.measure_scale
    scale_near_rest: dict[str, list[int]] = field(default_factory=dict)  # measured near rest

    def z_statuses(self) -> np.ndarray:
        return self.status if self.z_status is None else self.z_status


def load_tracks(path: str | Path, layout: MarkerLayout) -> CameraTracks:
    """A tracks CSV as (F, n) arrays in layout order; markers absent from the file are missing."""
    data = read_tracks(Path(path))
    n_frames = int(data["frame"].max()) + 1 if len(data["frame"]) else 0
    uv = np.full((n_frames, layout.n, 2), np.nan)
    area = np.full((n_frames, layout.n), np.nan)
    status = np.full((n_frames, layout.n), "missing", dtype="<U7")
    column = {marker: j for j, marker in enumerate(layout.ids)}
    for f, marker, u, v, a, s in zip(
        data["frame"], data["marker"], data["u"], data["v"], data["area"], data["status"],
        strict=True,
    ):  # fmt: skip
        j = column.get(int(marker))
        if j is None:
            raise ReconstructionError(f"{path}: marker {marker} is not in the layout")
        status[f, j] = s
        if s != "missing":
            uv[f, j] = (u, v)
            area[f, j] = a
    bad = (status != "missing") & ~np.isfinite(uv).all(axis=2)
    if bad.any():
        raise ReconstructionError(f"{path}: a {status[bad][0]} marker without u, v")
    return CameraTracks(uv, status, area)


def synchronize(tracks: dict[str, CameraTracks], label: str) -> dict[str, CameraTracks]:
    lengths = {name: len(t.status) for name, t in tracks.items()}
    if len(set(lengths.values())) != 1:
        raise ReconstructionError(f"{label}: cameras have different frame counts {lengths}")
    if not next(iter(lengths.values())):
        raise ReconstructionError(f"{label}: the tracks have no frames")
    return tracks


def combine_status(*statuses: np.ndarray) -> np.ndarray:
    """missing if any input is missing, else filled if any is filled, else seen."""
    stack = np.stack(statuses)
    out = np.full(stack.shape[1:], "seen", dtype="<U7")
    out[(stack == "filled").any(axis=0)] = "filled"
    out[(stack == "missing").any(axis=0)] = "missing"
    return out
