"""Dome bases: a dome marker's visible centroid moved back to the skin point it sits on."""

from __future__ import annotations

import numpy as np

from vtukit.core.layout import MarkerLayout

# Centroid of a half disc from its diameter, in radii: the image of a dome seen edge-on.
HALF_DISC_CENTROID = 4.0 / (3.0 * np.pi)


DOME_PASSES = 2


def _rows(layout: MarkerLayout) -> list[list[int]]:
    """The upper and lower lip rows, commissure to commissure, in the layout's x order."""
    rows = []
    for role in ("upper", "lower"):
        row = layout.indices("commissure") + layout.indices(role)
        rows.append(sorted(row, key=lambda i: layout.neutral_mm[i, 0]))
    return [r for r in rows if len(r) >= 3]


def _row_normals(positions: np.ndarray, layout: MarkerLayout) -> np.ndarray:
    """(..., n, 3) head-frame positions -> unit skin normals (NaN where not estimable).

    The tangent along the lip row comes from the marker's neighbours in the row (a central
    difference; at the commissures a one-sided second-order one, averaged over both rows); the
    tangent across the lip is taken as the head's y (the rows give no second direction). The
    normal is their cross product, towards +z (the front camera). The chin has no row: NaN."""
    tangent = np.zeros(positions.shape)
    for row in _rows(layout):
        p = positions[..., row, :]
        t = np.empty(p.shape)
        t[..., 1:-1, :] = p[..., 2:, :] - p[..., :-2, :]
        t[..., 0, :] = -1.5 * p[..., 0, :] + 2.0 * p[..., 1, :] - 0.5 * p[..., 2, :]
        t[..., -1, :] = 1.5 * p[..., -1, :] - 2.0 * p[..., -2, :] + 0.5 * p[..., -3, :]
        with np.errstate(invalid="ignore", divide="ignore"):
            t /= np.linalg.norm(t, axis=-1, keepdims=True)
        tangent[..., row, :] += t
    normal = np.cross(tangent, np.array([0.0, 1.0, 0.0]))
    with np.errstate(invalid="ignore", divide="ignore"):
        normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    normal[~(np.linalg.norm(normal, axis=-1) > 0.5)] = np.nan
    return normal


def marker_normals(positions: np.ndarray, layout: MarkerLayout) -> np.ndarray:
    """(F, n, 3) head-frame positions -> (F, n, 3) unit skin normals under each marker.

    Per frame from the neighbouring markers (_row_normals); where a neighbour is missing, the
    neutral frame's normal, else the layout template's, else +z (the chin)."""
    normal = _row_normals(positions, layout)
    fallbacks = (
        _row_normals(positions[0], layout),
        _row_normals(layout.neutral_mm, layout),
        np.array([0.0, 0.0, 1.0]),
    )
    for fallback in fallbacks:
        gap = ~np.isfinite(normal).all(axis=-1)
        normal[gap] = np.broadcast_to(fallback, normal.shape)[gap]
    return normal


def dome_offset_mm(normals: np.ndarray, sight: np.ndarray, radius: float) -> np.ndarray:
    """(..., 3) unit skin normals and lines of sight (camera to marker) -> (..., 3) the 3D
    offset, across the line of sight, whose image is the visible centroid's shift from the
    dome base's image (see dome_shift_px)."""
    along = np.sum(normals * sight, axis=-1, keepdims=True)
    cos = np.clip(-along, 0.0, 1.0)
    across = normals - along * sight
    length = np.linalg.norm(across, axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        offset = radius * HALF_DISC_CENTROID * (1.0 - cos) * across / length
    offset[~(length[..., 0] > 1e-6)] = 0.0
    return offset
