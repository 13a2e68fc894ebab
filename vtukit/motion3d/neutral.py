"""The neutral frame's lip scale (width, height, depth per side camera) and lip-relative units.

Each scale is measured on its own coordinate (width: front x of the commissures; height: front
y of the lip rows; depth of a side camera: that camera's z of the half-lip it sees, commissure
to centre column, core.lipscale), marker by marker (measure_scale):

- neutral: the marker is `seen` on that coordinate in the neutral frame (frame 0);
- near-rest: it is not (missing, or `filled`: the tracker's estimate of a merged blob, which on
  the demo study made the lip depth 6-15 % too large), so it is measured in the frames where it
  is seen alone and the lips are near rest (NEAR_REST), less the displacement its nearest seen
  neighbours have there;
- front-view (triangulate mode, x and y): the marker was not triangulated at neutral, its x, y
  come from the front camera's ray (triangulate.front_rays);
- template: no such frame: predicted from the layout template fitted to the measured markers
  (a per-axis scale and offset; the chin joins the fit only when the lips cannot give one).

A scale's source is the least direct one any of its markers needed; the motion XML says it
(<scale width_from=...>). The translations stay relative to the measured frame 0: only the
divisor is measured this way.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from vtukit.core.layout import MarkerLayout
from vtukit.core.lipscale import lip_scale
from vtukit.motion3d.camera_tracks import ReconstructionError

# A frame is near rest when its front-camera lip shape (translation removed) is within this RMS
# of the neutral frame's, in neutral lip widths; the NEAR_REST_FRAMES nearest such frames count.
NEAR_REST = 0.08
NEAR_REST_MARKER = 0.02  # and the marker itself within this of its neutral place (~1 mm)
NEAR_REST_FRAMES = 5
NEIGHBOURS = 3  # seen markers whose displacement is taken off a near-rest measurement

# A layout fit needs at least this many measured markers spread over this much of the template (mm)
FIT_MARKERS = 2
FIT_SPREAD_MM = 2.0

SOURCES = ("neutral", "front-view", "near-rest", "template")  # from the most direct


@dataclass(frozen=True)
class Coordinate:
    """What one lip scale is measured on: a coordinate of every marker over the take."""

    axis: int  # 0, 1, 2: which template coordinate it corresponds to
    rows: list[int]  # the markers the scale spans
    values: np.ndarray  # (F, n), NaN where unknown
    seen: np.ndarray  # (F, n) bool: a `seen` observation behind the value
    alone: np.ndarray  # (F, n) bool: seen and no other marker near it (CameraTracks.alone)
    front_view: np.ndarray | None = None  # (n,) bool: x, y from the front ray at neutral


@dataclass
class NeutralScale:
    scale: dict[str, float]  # width, height, depth_<camera>
    gaps: dict[str, list[int]] = field(default_factory=dict)  # ids missing at neutral
    near_rest: dict[str, list[int]] = field(default_factory=dict)  # ids measured near rest
    completed: dict[str, list[int]] = field(default_factory=dict)  # ids from the template
    source: dict[str, str] = field(default_factory=dict)  # per scale: one of SOURCES


def coordinates(
    positions: np.ndarray,
    xy: tuple[np.ndarray, np.ndarray],
    depth: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]],
    layout: MarkerLayout,
    front_view: np.ndarray | None = None,
) -> dict[str, Coordinate]:
    """Each scale's Coordinate: x, y of `positions` (F, n, 3), seen and alone where `xy`
    ((F, n) bool, (F, n) bool) says; per side camera its own z, where it is seen and where
    alone, `depth` {camera: ((F, n) z, (F, n) bool, (F, n) bool)}."""
    lips = layout.indices("upper") + layout.indices("lower")
    x, y = positions[..., 0], positions[..., 1]
    out = {
        "width": Coordinate(0, layout.indices("commissure"), x, *xy, front_view),
        "height": Coordinate(1, lips, y, *xy, front_view),
    }
    for camera in layout.depth_cameras:
        out[f"depth_{camera}"] = Coordinate(2, layout.half_lip_rows(camera), *depth[camera])
    return out


def measure_scale(coords: dict[str, Coordinate], layout: MarkerLayout, label: str) -> NeutralScale:
    """The lip scale, each coordinate's markers measured as the module docstring says."""
    rest = rest_distance(coords["width"], coords["height"])
    result = NeutralScale({})
    neutral = np.full((layout.n, 3), np.nan)
    depth_z = {}
    for key, coord in coords.items():
        values, sources = _measure(coord, rest, layout)
        ids = {s: [layout.ids[i] for i in coord.rows if sources[i] == s] for s in SOURCES}
        gaps = [layout.ids[i] for i in coord.rows if not np.isfinite(coord.values[0, i])]
        for name, found in (("gaps", gaps), ("near_rest", ids["near-rest"]),
                            ("completed", ids["template"])):  # fmt: skip
            if found:
                getattr(result, name)[key] = found
        result.source[key] = max((sources[i] for i in coord.rows), key=SOURCES.index)
        if key.startswith("depth_"):
            depth_z[key.removeprefix("depth_")] = values
        else:
            neutral[:, coord.axis] = values
    result.scale = lip_scale(neutral, layout, depth_z).as_dict()
    bad = [k for k, v in result.scale.items() if not (np.isfinite(v) and v > 0)]
    if bad:
        raise ReconstructionError(
            f"{label}: the neutral frame cannot give the lip {', '.join(bad)} (markers missing)"
        )
    return result


def rest_distance(x: Coordinate, y: Coordinate) -> tuple[np.ndarray, np.ndarray]:
    """How far each frame's front-view lip shape is from the neutral frame's, in neutral lip
    widths, the mean displacement of the markers seen in both taken off: (F,) the RMS over
    those markers, (F, n) each marker's own (inf where unknown)."""
    xy = np.stack([x.values, y.values], axis=-1)
    both = x.seen & x.seen[:1]
    at_rest = x.values[0][x.seen[0]]
    width = np.ptp(at_rest) if len(at_rest) >= 2 else np.nan  # ~ the lip width
    move = np.where(both[..., None], xy - xy[:1], np.nan)
    with np.errstate(invalid="ignore", divide="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        move = move - np.nanmean(move, axis=1, keepdims=True)
        own = np.sqrt(np.sum(move**2, axis=-1)) / width
        rms = np.sqrt(np.nanmean(own**2, axis=1))
    rms[~(both.sum(axis=1) >= 3)] = np.inf
    return np.where(np.isfinite(rms), rms, np.inf), np.where(np.isfinite(own), own, np.inf)


def _measure(coord: Coordinate, rest, layout: MarkerLayout):
    """(n,) the coordinate's neutral values for the scale, (n,) how each row was obtained."""
    values = np.where(coord.seen[0], coord.values[0], np.nan)
    sources = np.full(layout.n, "neutral", dtype=object)
    if coord.front_view is not None:
        sources[coord.front_view & coord.seen[0]] = "front-view"
    todo = [i for i in coord.rows if not coord.seen[0, i]]
    for i in todo:
        values[i] = _near_rest(coord, rest, layout, i)
        if np.isfinite(values[i]):
            sources[i] = "near-rest"
    left = [i for i in todo if not np.isfinite(values[i])]
    predicted = _template_fit(values, left, coord.axis, layout)
    for i in left:
        if np.isfinite(predicted[i]):
            values[i], sources[i] = predicted[i], "template"
        else:  # nothing better: what the frame has (a gap stays a WARNING in the summary)
            values[i] = coord.values[0, i]
    return values, sources


def _near_rest(coord: Coordinate, rest, layout: MarkerLayout, i: int) -> float:
    """Marker row i's neutral value from frames near rest where it is seen alone (no other
    marker near it in that view: a dome partly hidden by a neighbour has a biased centroid),
    NaN if none: the lips near rest (NEAR_REST) and the marker itself, in the front view,
    within NEAR_REST_MARKER of its neutral place."""
    lips, own = rest
    near = coord.alone[:, i] & (lips <= NEAR_REST) & (own[:, i] <= NEAR_REST_MARKER)
    frames = np.flatnonzero(near)
    frames = frames[np.argsort(own[frames, i], kind="stable")][:NEAR_REST_FRAMES]
    distance = np.linalg.norm(layout.neutral_mm - layout.neutral_mm[i], axis=1)
    estimates = []
    for f in frames:
        refs = np.flatnonzero(coord.seen[0] & coord.seen[f])
        refs = refs[refs != i]
        if not len(refs):
            continue
        refs = refs[np.argsort(distance[refs], kind="stable")][:NEIGHBOURS]
        shift = np.mean(coord.values[f, refs] - coord.values[0, refs])
        estimates.append(coord.values[f, i] - shift)
    return float(np.median(estimates)) if estimates else np.nan


def _template_fit(values: np.ndarray, todo: list[int], axis: int, layout: MarkerLayout):
    """(n,) the layout template's coordinate fitted (c = a c_layout + b) to the measured values
    of the lip markers (the chin too only if they cannot), NaN without FIT_MARKERS measured
    markers spread over FIT_SPREAD_MM of the template."""
    out = np.full(layout.n, np.nan)
    if not todo:
        return out
    template = layout.neutral_mm[:, axis]
    lips = [i for i, r in enumerate(layout.roles) if r != "chin"]
    for group in (lips, list(range(layout.n))):
        fit = [i for i in group if np.isfinite(values[i])]
        if len(fit) >= FIT_MARKERS and np.ptp(template[fit]) >= FIT_SPREAD_MM:
            a, b = np.polyfit(template[fit], values[fit], 1)
            out[todo] = a * template[todo] + b
            return out
    return out


def divisor(scale: dict[str, float], layout: MarkerLayout) -> np.ndarray:
    return np.array(
        [[scale["width"], scale["height"], scale[f"depth_{c}"]] for c in layout.depth_from]
    )


def relative_units(positions: np.ndarray, scale: dict[str, float], layout: MarkerLayout):
    """(F, n, 3) y-up positions -> lip-relative translations from frame 0."""
    return (positions - positions[0]) / divisor(scale, layout)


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
