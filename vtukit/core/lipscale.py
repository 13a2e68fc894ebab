"""Lip-relative, neutral-relative units (ARCHITECTURE.md "Coordinates and units", thesis 4.2.5).

x / neutral lip width (commissure to commissure), y / neutral lip height (top of the upper-lip
markers to the bottom of the lower-lip markers), z / neutral lip depth of the side camera the
marker takes its depth from: the z range at rest of the half-lip that camera sees (config/
markers.yaml `cameras.<c>.sees`: commissure to the centre column), so that a symmetric mouth
has equal left and right depths. (Before issue 10 it was the range of the markers taking their
depth from that camera: the left one's 1-9 held the centre column, the right one's 10-16 not.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vtukit.core.layout import MarkerLayout


@dataclass(frozen=True)
class LipScale:
    width: float
    height: float
    depth: dict[str, float]  # per side camera

    def divisor(self, layout: MarkerLayout) -> np.ndarray:
        """(n, 3) array that turns a neutral-relative displacement into lip-relative units."""
        return np.array([[self.width, self.height, self.depth[c]] for c in layout.depth_from])

    def as_dict(self) -> dict[str, float]:
        """{width, height, depth_<camera>}: the keys the motion XML's scale attributes use."""
        return {
            "width": self.width,
            "height": self.height,
            **{f"depth_{c}": d for c, d in self.depth.items()},
        }


def lip_scale(
    neutral: np.ndarray, layout: MarkerLayout, depth_z: dict[str, np.ndarray] | None = None
) -> LipScale:
    """Scale of the lips from a neutral frame of positions (n, 3), y up, in its own units.

    `depth_z` {camera: (n,) z}: each side camera's own z of the markers (orthogonal mode, where
    a camera's z is its image x); default: neutral's z for every camera. NaN rows (markers
    missing at neutral) are skipped; a scale with fewer than two markers to measure it
    (height: no upper or no lower marker) is NaN."""
    commissures = layout.indices("commissure")
    upper, lower = neutral[layout.indices("upper"), 1], neutral[layout.indices("lower"), 1]
    measurable = np.isfinite(upper).any() and np.isfinite(lower).any()
    height = float(np.nanmax(upper) - np.nanmin(lower)) if measurable else np.nan
    depth_z = depth_z or {}
    depth = {
        camera: _range(depth_z.get(camera, neutral[:, 2])[layout.half_lip_rows(camera)])
        for camera in layout.depth_cameras
    }
    return LipScale(width=_range(neutral[commissures, 0]), height=height, depth=depth)


def _range(values: np.ndarray) -> float:
    values = values[np.isfinite(values)]
    return float(np.ptp(values)) if len(values) >= 2 else np.nan


def to_lip_relative(positions: np.ndarray, layout: MarkerLayout) -> np.ndarray:
    """(frames, n, 3) positions -> lip-relative translations from frame 0 (the neutral template)."""
    neutral = positions[0]
    scale = lip_scale(neutral, layout)
    return (positions - neutral) / scale.divisor(layout)
