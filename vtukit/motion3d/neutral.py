"""The neutral frame's lip scale (width, height, depth per side camera) and lip-relative units.

See vtukit.motion3d.reconstruct for how markers missing or merged at neutral are completed."""

from __future__ import annotations

import numpy as np

from vtukit.core.layout import MarkerLayout
from vtukit.core.lipscale import lip_scale
from vtukit.motion3d.camera_tracks import ReconstructionError


def scale_gaps(neutral: np.ndarray, layout: MarkerLayout) -> dict[str, list[int]]:
    """Marker ids each lip scale should be measured on but the neutral frame lacks. A gap makes
    that scale (and every translation divided by it) biased unless complete_neutral predicted
    the marker from the layout: reported, not hidden."""
    gaps = {}
    for key, (axis, rows) in _scale_rows(layout).items():
        missing = [layout.ids[i] for i in rows if not np.isfinite(neutral[i, axis])]
        if missing:
            gaps[key] = missing
    return gaps


# A layout fit needs at least this many trusted markers spread over this much of the template (mm)
FIT_MARKERS = 2


FIT_SPREAD_MM = 2.0


def _scale_rows(layout: MarkerLayout) -> dict[str, tuple[int, list[int]]]:
    """Each lip scale's (axis, marker rows), as core.lipscale.lip_scale measures it."""
    rows = {
        "width": (0, layout.indices("commissure")),
        "height": (1, layout.indices("upper") + layout.indices("lower")),
    }
    for camera in layout.depth_cameras:
        rows[f"depth_{camera}"] = (2, layout.depth_rows(camera, lips_only=True))
    return rows


def complete_neutral(
    neutral: np.ndarray, trusted: np.ndarray, layout: MarkerLayout, shared_depth: bool
) -> tuple[np.ndarray, dict[str, list[int]]]:
    """The neutral frame the lip scale is measured on, with each scale's untrusted markers
    (missing, or filled: the tracker's estimate of a merged blob) predicted from the layout.

    neutral (n, 3) y-up positions, trusted (n, 3) bool (a `seen` observation behind that
    coordinate). Per scale and axis, the layout template's neutral coordinate is fitted to the
    trusted lip markers (the chin too only if they cannot) by a scale and an offset,
    c = a c_layout + b (the speaker's lips are the template scaled per axis, plus a few tenths
    of a mm), and the untrusted markers of that scale get the fit's prediction. The fit uses
    markers in the same units: for x, y all lip markers (front camera); for z those of the same
    depth camera, or every lip marker if `shared_depth` (triangulated mm). Without FIT_MARKERS
    trusted markers spread over FIT_SPREAD_MM of the template, a scale keeps what the frame has.
    Only for the divisor: the translations stay relative to the measured frame 0.

    Returns the completed frame and, per scale, the marker ids whose coordinate was predicted."""
    out = neutral.copy()
    trusted = trusted & np.isfinite(neutral)
    lips = [i for i, r in enumerate(layout.roles) if r != "chin"]
    predicted: dict[str, list[int]] = {}
    for key, (axis, rows) in _scale_rows(layout).items():
        todo = [i for i in rows if not trusted[i, axis]]
        if not todo:
            continue
        groups = [lips, list(range(layout.n))]  # the chin only if the lips cannot fit
        if axis == 2 and not shared_depth:
            camera = key.removeprefix("depth_")
            mine = set(layout.depth_rows(camera))
            groups = [[i for i in g if i in mine] for g in groups]
        template = layout.neutral_mm[:, axis]
        for group in groups:
            fit = [i for i in group if trusted[i, axis]]
            if len(fit) >= FIT_MARKERS and np.ptp(template[fit]) >= FIT_SPREAD_MM:
                break
        else:
            continue
        a, b = np.polyfit(template[fit], neutral[fit, axis], 1)
        out[todo, axis] = a * template[todo] + b
        predicted[key] = [layout.ids[i] for i in todo]
    return out, predicted


def divisor(scale: dict[str, float], layout: MarkerLayout) -> np.ndarray:
    return np.array(
        [[scale["width"], scale["height"], scale[f"depth_{c}"]] for c in layout.depth_from]
    )


def relative_units(
    positions: np.ndarray, layout: MarkerLayout, label: str, neutral: np.ndarray | None = None
) -> tuple[np.ndarray, dict[str, float]]:
    """(F, n, 3) y-up positions -> (lip-relative translations from frame 0, the scale).

    `neutral` (n, 3), if given, is what the scale is measured on (default: frame 0); it may hold
    markers that frame 0 lacks for some axis, e.g. the front camera's x, y of a marker that no
    side camera sees."""
    neutral = positions[0] if neutral is None else neutral
    scale = lip_scale(neutral, layout).as_dict()
    bad = [k for k, v in scale.items() if not (np.isfinite(v) and v > 0)]
    if bad:
        raise ReconstructionError(
            f"{label}: the neutral frame cannot give the lip {', '.join(bad)} (markers missing)"
        )
    return (positions - positions[0]) / divisor(scale, layout), scale


def drop_unreferenced(
    relative: np.ndarray, status: np.ndarray, z_status: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per axis: x, y (z) with no neutral (frame 0) reference have no relative translation:
    missing. Returns (relative, status of x and y, status of z)."""
    status, z_status, relative = status.copy(), z_status.copy(), relative.copy()
    status[~np.isfinite(relative[..., :2]).all(axis=2)] = "missing"
    z_status[~np.isfinite(relative[..., 2])] = "missing"
    relative[status == "missing", :2] = np.nan
    relative[z_status == "missing", 2] = np.nan
    return relative, status, z_status
