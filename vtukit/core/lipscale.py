"""Lip-relative, neutral-relative units (ARCHITECTURE.md "Coordinates and units", thesis 4.2.5).

x / neutral lip width (commissure to commissure), y / neutral lip height (top of the upper-lip
markers to the bottom of the lower-lip markers), z / neutral lip depth of the side camera the
marker takes its depth from (the z range of that camera's lip markers at rest).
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


def lip_scale(neutral: np.ndarray, layout: MarkerLayout) -> LipScale:
    """Scale of the lips from a neutral frame of 3D positions (n, 3), same units as `neutral`."""
    commissures = layout.indices("commissure")
    upper, lower = layout.indices("upper"), layout.indices("lower")
    width = float(np.ptp(neutral[commissures, 0]))
    height = float(neutral[upper, 1].max() - neutral[lower, 1].min())
    depth = {
        camera: float(np.ptp(neutral[layout.depth_rows(camera, lips_only=True), 2]))
        for camera in layout.depth_cameras
    }
    return LipScale(width=width, height=height, depth=depth)


def to_lip_relative(positions: np.ndarray, layout: MarkerLayout) -> np.ndarray:
    """(frames, n, 3) positions -> lip-relative translations from frame 0 (the neutral template)."""
    neutral = positions[0]
    scale = lip_scale(neutral, layout)
    return (positions - neutral) / scale.divisor(layout)
