"""3D marker motion of a take from its three tracks (thesis 4.2.5), in lip-relative units.

Two modes (config `reconstruct: {mode: orthogonal | triangulate}`, default orthogonal):

orthogonal (the thesis): x, y from the front camera's undistorted pixels (image y flipped to
    y-up); z of each marker from the image x of the side camera named by its `depth_from` in the
    layout. The left camera looks along +x, so its image right is +z; the right camera looks along
    -x, its image right is -z. Each axis is taken relative to the neutral (first) frame and divided
    by the neutral lip width / height / depth measured in the same camera's pixels.

triangulate: the front camera at the origin, each side camera placed by its stereo extrinsics
    (results/<p>/calibration/stereo_front_<side>.yaml); cv2.triangulatePoints on undistorted
    normalised points for every marker seen by the front and a side camera. A marker seen by both
    side cameras is the mean of its two pair estimates. Reprojection error (px, RMS over the views
    used) per marker and frame. The head frame's axes are the front camera's image right, image
    up and towards-camera; the same lip-relative units come from the triangulated neutral frame,
    and the neutral-relative translation is written in millimetres too.

Either way a marker is missing in a frame when a camera it needs is missing there, and filled when
any input it uses was filled by the tracker. Missing stays NaN, never zero.

Neutral lip scale with markers missing (both modes; complete_neutral): the side cameras see
markers 4+6+8 and 5+7+9 (left; 8+10+12, 9+11+13 right) along their line of sight, merged into one
blob, so in the neutral frame some of a depth set are missing or filled (the tracker's estimate of
the merged blob: on the demo study it made the lip depth ~6 % too large, up to 15 %). The z
range over what is there is biased. For the scale only, each scale's markers
without a `seen` coordinate on its axis are predicted from the layout template fitted to the
seen lip markers by a per-axis scale and offset (z: those of the same side camera in orthogonal
mode, every lip marker in triangulated mm); the chin joins the fit only when the lips cannot give
one. Reconstruction.scale_gaps still lists the markers missing at neutral, scale_completed those
predicted (missing and filled), and the summary says so; a gap no fit could fill stays a WARNING.
The motion's missing markers stay missing: only the divisor changes.

Dome bases (both modes, on by default; `dome_bases=False` takes the centroids as the markers): the
tracker (and the simulator's pixel truth) gives each dome's visible-region centroid, but the marker
is the skin point the dome sits on (its base, what the truth and the lip scale are defined on). A
hemisphere of radius r seen at an angle t from its axis images as a half disc plus a half ellipse,
whose centroid lies 4r/(3 pi) (1 - cos t) from the base's image towards the axis's image: 0 face on,
0.85 mm edge on for r = 2 mm. The side cameras see the centre markers edge-on and the commissures
nearly face on, so the triangulated centroids' neutral lip depth came out ~5 % too large, and every
z with it. Each view's seen centroid (never the tracker's filled estimates) is moved back by
that offset, with the skin normal estimated from the neighbouring markers of the lip row
(marker_normals) and r from the layout, then the markers are reconstructed again (DOME_PASSES
rounds). Orthogonal mode does the same with its nominal lines of sight (SIGHT) and approximate mm
per px (mm_per_px). Not modelled: a dome partly hidden by a neighbour or the lip, and the
lip's vertical curvature (the rows give only the along-row tangent).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from .layout import MarkerLayout
from .track import read_tracks
from .xmlio import Motion

MODES = ("orthogonal", "triangulate")
FRONT = "front"
# Sign of a side camera's image x as head-frame z (see the module docstring).
DEPTH_SIGN = {"left": 1.0, "right": -1.0}


class ReconstructionError(ValueError):
    """Tracks that cannot give a 3D take (no neutral lip scale, unsynchronized cameras...)."""


@dataclass(frozen=True)
class CameraTracks:
    uv: np.ndarray  # (F, n, 2) undistorted px (K as the new matrix), NaN where missing
    status: np.ndarray  # (F, n) seen | missing | filled


@dataclass
class Reconstruction:
    relative: np.ndarray  # (F, n, 3) lip-relative, neutral-relative, NaN where missing
    status: np.ndarray  # (F, n)
    scale: dict[str, float]  # width, height, depth_<camera>; px (orthogonal) or mm
    extra: dict[str, np.ndarray] = field(default_factory=dict)  # x_mm, y_mm, z_mm, reproj_px
    scale_gaps: dict[str, list[int]] = field(default_factory=dict)  # see scale_gaps()
    scale_completed: dict[str, list[int]] = field(default_factory=dict)  # see complete_neutral()


def reconstruct_options(config: dict[str, Any]) -> dict[str, Any]:
    """The `reconstruct` config section with defaults (mode orthogonal)."""
    section = config.get("reconstruct") or {}
    mode = str(section.get("mode", "orthogonal"))
    if mode not in MODES:
        raise ValueError(f"reconstruct.mode: {mode!r} is not one of {', '.join(MODES)}")
    return {"mode": mode}


# ----------------------------------------------------------------------------- input


def load_tracks(path: str | Path, layout: MarkerLayout) -> CameraTracks:
    """A tracks CSV as (F, n) arrays in layout order; markers absent from the file are missing."""
    data = read_tracks(Path(path))
    n_frames = int(data["frame"].max()) + 1 if len(data["frame"]) else 0
    uv = np.full((n_frames, layout.n, 2), np.nan)
    status = np.full((n_frames, layout.n), "missing", dtype="<U7")
    column = {marker: j for j, marker in enumerate(layout.ids)}
    for f, marker, u, v, s in zip(
        data["frame"], data["marker"], data["u"], data["v"], data["status"], strict=True
    ):
        j = column.get(int(marker))
        if j is None:
            raise ReconstructionError(f"{path}: marker {marker} is not in the layout")
        status[f, j] = s
        if s != "missing":
            uv[f, j] = (u, v)
    bad = (status != "missing") & ~np.isfinite(uv).all(axis=2)
    if bad.any():
        raise ReconstructionError(f"{path}: a {status[bad][0]} marker without u, v")
    return CameraTracks(uv, status)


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


# ----------------------------------------------------------------------------- units


def lip_scale_nan(neutral: np.ndarray, layout: MarkerLayout) -> dict[str, float]:
    """vtukit.units.lip_scale over the markers present (NaN rows skipped); y up.

    Keys: width, height, depth_<camera>. Raises when a scale has no markers to measure it."""
    commissures, upper, lower = (layout.indices(r) for r in ("commissure", "upper", "lower"))
    scale = {
        "width": _ptp(neutral[commissures, 0]),
        "height": float(np.nanmax(neutral[upper, 1]) - np.nanmin(neutral[lower, 1]))
        if np.isfinite(neutral[upper, 1]).any() and np.isfinite(neutral[lower, 1]).any()
        else np.nan,
    }
    for camera in layout.depth_cameras:
        scale[f"depth_{camera}"] = _ptp(neutral[layout.depth_rows(camera, lips_only=True), 2])
    return scale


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


def _ptp(values: np.ndarray) -> float:
    values = values[np.isfinite(values)]
    return float(np.ptp(values)) if len(values) >= 2 else np.nan


# A layout fit needs at least this many trusted markers spread over this much of the template (mm)
FIT_MARKERS = 2
FIT_SPREAD_MM = 2.0


def _scale_rows(layout: MarkerLayout) -> dict[str, tuple[int, list[int]]]:
    """Each lip scale's (axis, marker rows), as vtukit.units.lip_scale measures it."""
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
    scale = lip_scale_nan(neutral, layout)
    bad = [k for k, v in scale.items() if not (np.isfinite(v) and v > 0)]
    if bad:
        raise ReconstructionError(
            f"{label}: the neutral frame cannot give the lip {', '.join(bad)} (markers missing)"
        )
    return (positions - positions[0]) / divisor(scale, layout), scale


def _drop_unreferenced(relative: np.ndarray, status: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A marker with no neutral (frame 0) reference has no relative translation: missing."""
    status = status.copy()
    status[~np.isfinite(relative).all(axis=2)] = "missing"
    relative = relative.copy()
    relative[status == "missing"] = np.nan
    return relative, status


# ----------------------------------------------------------------------------- orthogonal


# Line of sight (camera to marker) of each camera in the head frame, as orthogonal mode assumes.
SIGHT = {FRONT: (0.0, 0.0, -1.0), "left": (1.0, 0.0, 0.0), "right": (-1.0, 0.0, 0.0)}


def orthogonal(
    tracks: dict[str, CameraTracks],
    layout: MarkerLayout,
    label: str = "take",
    dome_bases: bool = True,
) -> Reconstruction:
    """The thesis's reconstruction: front x, y and a side camera's x as z (pixels).

    dome_bases: each camera's visible-region centroid moved back to its dome's base, as in
    triangulate mode but with orthographic views along SIGHT (see _orthogonal_dome_bases)."""
    tracks = synchronize(tracks, label)
    front = tracks[FRONT]
    positions = np.full(front.uv.shape[:2] + (3,), np.nan)
    positions[..., 0] = front.uv[..., 0]
    positions[..., 1] = -front.uv[..., 1]
    depth = depth_view(tracks, layout, label)
    sign = np.array([DEPTH_SIGN[c] for c in layout.depth_from])
    positions[..., 2] = sign * depth.uv[..., 0]
    status = combine_status(front.status, depth.status)
    if dome_bases:
        positions = _orthogonal_dome_bases(positions, tracks, depth, layout)
    # each axis's scale from its own camera, before a marker is dropped for another camera
    trusted = _seen_axes(front.status[0], depth.status[0])
    neutral, completed = complete_neutral(positions[0], trusted, layout, shared_depth=False)
    relative, scale = relative_units(positions, layout, label, neutral=neutral)
    gaps = scale_gaps(positions[0], layout)
    return Reconstruction(
        *_drop_unreferenced(relative, status), scale, scale_gaps=gaps, scale_completed=completed
    )


def _seen_axes(xy_status: np.ndarray, z_status: np.ndarray) -> np.ndarray:
    """(..., n, 3) bool: a `seen` observation behind each axis (x, y from the front camera's
    status, z from `z_status`), i.e. not missing and not the tracker's filled estimate."""
    return np.stack([xy_status == "seen"] * 2 + [z_status == "seen"], axis=-1)


def depth_view(tracks: dict[str, CameraTracks], layout: MarkerLayout, label: str) -> CameraTracks:
    """Each marker's track in the side camera its depth comes from (layout `depth_from`)."""
    for j, camera in enumerate(layout.depth_from):
        if camera not in tracks:
            raise ReconstructionError(f"{label}: marker {layout.ids[j]} needs camera {camera!r}")
    sources = list(enumerate(layout.depth_from))
    return CameraTracks(
        np.stack([tracks[c].uv[:, j] for j, c in sources], axis=1),
        np.stack([tracks[c].status[:, j] for j, c in sources], axis=1),
    )


def mm_per_px(positions: np.ndarray, side_y: np.ndarray, layout: MarkerLayout) -> np.ndarray:
    """(n, 3) approximate mm per pixel of each marker's axes in orthogonal mode (NaN if unknown).

    Front camera: the layout template's lip width over the neutral commissure distance in px
    (the speaker's true width differs by a few %, so this is only good for small corrections).
    Side camera: the front's scale times the ratio of the lip height of that camera's markers
    in the front image to the same markers' height in the side image."""
    neutral, neutral_side_y = positions[0], side_y[0]
    template = lip_scale_nan(layout.neutral_mm, layout)["width"]
    front = template / lip_scale_nan(neutral, layout)["width"]
    out = np.full((layout.n, 3), np.nan)
    out[:, :2] = front
    upper, lower = set(layout.indices("upper")), set(layout.indices("lower"))
    for camera in layout.depth_cameras:
        mine = layout.depth_rows(camera)
        top, bottom = [i for i in mine if i in upper], [i for i in mine if i in lower]
        if not top or not bottom:
            continue
        with np.errstate(invalid="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            front_h = np.nanmax(neutral[top, 1]) - np.nanmin(neutral[bottom, 1])
            side_h = np.nanmax(neutral_side_y[top]) - np.nanmin(neutral_side_y[bottom])
        out[mine, 2] = front * front_h / side_h if side_h > 0 else np.nan
    return out


def _orthogonal_dome_bases(
    positions: np.ndarray,
    tracks: dict[str, CameraTracks],
    depth: CameraTracks,
    layout: MarkerLayout,
) -> np.ndarray:
    """(F, n, 3) orthogonal-mode pixels (x, y front; z side) of the visible-region centroids ->
    those of the dome bases: skin normals from the neighbouring markers in approximate mm
    (mm_per_px, side cameras' z put on a common origin by _depth_origins), the centroid's
    offset for each camera's nominal line of sight (SIGHT), moved back in that camera's pixels.
    Only `seen` observations are moved: a `filled` one is the tracker's estimate of a merged
    blob, not a visible-region centroid. Axes whose px scale is unknown are left as they are."""
    scale = mm_per_px(positions, -depth.uv[..., 1], layout)
    if not np.isfinite(scale).any():
        return positions
    origin = _depth_origins(tracks, layout, scale[:, 2])
    seen = _seen_axes(tracks[FRONT].status, depth.status)
    sight = {c: np.array(v) for c, v in SIGHT.items()}
    depth_sight = np.array([sight[c] for c in layout.depth_from])  # (n, 3)
    corrected = positions
    for _ in range(DOME_PASSES):
        mm = corrected * scale
        mm[..., 2] -= origin
        normals = marker_normals(mm, layout)
        front = dome_offset_mm(normals, np.broadcast_to(sight[FRONT], normals.shape), 1.0)
        side = dome_offset_mm(normals, np.broadcast_to(depth_sight, normals.shape), 1.0)
        offset = np.concatenate([front[..., :2], side[..., 2:]], axis=-1) * layout.radius_mm
        corrected = positions - np.nan_to_num(offset / scale) * seen
    return corrected


def _depth_origins(
    tracks: dict[str, CameraTracks], layout: MarkerLayout, z_scale: np.ndarray
) -> np.ndarray:
    """(n,) mm to subtract from each marker's side-camera z (px x mm_per_px) so that all side
    cameras share one origin, that of the first: from the neutral frame's markers seen by both
    cameras (e.g. the centre markers), else from the layout template's neutral z."""
    cameras = layout.depth_cameras
    mine = {c: layout.depth_rows(c) for c in cameras}
    origin = dict.fromkeys(cameras, 0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        # every marker's neutral z (mm) as each side camera sees it, at that camera's scale
        z_mm = {
            c: DEPTH_SIGN[c] * tracks[c].uv[0, :, 0] * np.nanmean(z_scale[mine[c]]) for c in cameras
        }
        reference = cameras[0]
        for camera in cameras[1:]:
            both = [
                j
                for j in range(layout.n)
                if "missing" not in (tracks[camera].status[0, j], tracks[reference].status[0, j])
            ]
            shift = np.nanmean(z_mm[camera][both] - z_mm[reference][both]) if both else np.nan
            if not np.isfinite(shift):  # no shared marker: align both on the template
                shift = 0.0
                for c, sign in ((camera, 1.0), (reference, -1.0)):
                    shift += sign * np.nanmean(z_mm[c][mine[c]] - layout.neutral_mm[mine[c], 2])
            origin[camera] = float(np.nan_to_num(shift))
    return np.array([origin[c] for c in layout.depth_from])


# ----------------------------------------------------------------------------- triangulate


@dataclass(frozen=True)
class Rig:
    """Cameras in the front camera's frame: K (undistorted pixels) and [R | T] per camera."""

    K: dict[str, np.ndarray]
    pose: dict[str, tuple[np.ndarray, np.ndarray]]  # x_cam = R x_front + T

    def projection(self, camera: str) -> np.ndarray:
        R, T = self.pose[camera]
        return np.hstack([R, T.reshape(3, 1)])


def make_rig(K: dict[str, np.ndarray], stereo: dict[str, tuple[np.ndarray, np.ndarray]]) -> Rig:
    pose = {FRONT: (np.eye(3), np.zeros(3))}
    pose.update(
        {side: (np.asarray(R, float), np.asarray(T, float)) for side, (R, T) in stereo.items()}
    )
    return Rig({c: np.asarray(k, float) for c, k in K.items()}, pose)


def normalised(uv: np.ndarray, K: np.ndarray) -> np.ndarray:
    """(m, 2) undistorted pixels -> (m, 2) normalised image coordinates."""
    return (uv - K[:2, 2]) / np.array([K[0, 0], K[1, 1]]) if len(uv) else uv


def project(points: np.ndarray, rig: Rig, camera: str) -> np.ndarray:
    """(m, 3) front-camera points -> (m, 2) undistorted pixels of `camera`."""
    R, T = rig.pose[camera]
    cam = points @ R.T + T
    ideal = cam[:, :2] / cam[:, 2:3]
    K = rig.K[camera]
    return ideal * np.array([K[0, 0], K[1, 1]]) + K[:2, 2]


def triangulate_pair(uv_front: np.ndarray, uv_side: np.ndarray, rig: Rig, side: str) -> np.ndarray:
    """(m, 2) + (m, 2) pixels -> (m, 3) points in the front camera's frame (mm)."""
    if not len(uv_front):
        return np.zeros((0, 3))
    a = normalised(uv_front, rig.K[FRONT]).T
    b = normalised(uv_side, rig.K[side]).T
    homogeneous = cv2.triangulatePoints(rig.projection(FRONT), rig.projection(side), a, b)
    return (homogeneous[:3] / homogeneous[3]).T


def _pair_estimates(
    tracks: dict[str, CameraTracks], rig: Rig
) -> tuple[np.ndarray, np.ndarray, list[tuple[str, np.ndarray]]]:
    """Per side camera triangulations summed: (sum of points, count, usable mask per side)."""
    front = tracks[FRONT]
    shape = front.status.shape
    total, count, used = np.zeros(shape + (3,)), np.zeros(shape), []
    for side in rig.pose:
        if side == FRONT or side not in tracks:
            continue
        ok = (front.status != "missing") & (tracks[side].status != "missing")
        points = triangulate_pair(front.uv[ok], tracks[side].uv[ok], rig, side)
        total[ok] += points
        count[ok] += 1
        used.append((side, ok))
    return total, count, used


def _reprojection(
    points: np.ndarray, tracks: dict[str, CameraTracks], rig: Rig, used
) -> np.ndarray:
    """RMS pixel distance between each point's projections and its observations, per view used."""
    sq, views = np.zeros(points.shape[:2]), np.zeros(points.shape[:2])
    front_ok = np.any([ok for _, ok in used], axis=0) if used else np.zeros(sq.shape, bool)
    for camera, ok in [(FRONT, front_ok), *used]:
        sq[ok] += np.sum((project(points[ok], rig, camera) - tracks[camera].uv[ok]) ** 2, axis=1)
        views[ok] += 1
    out = np.full(sq.shape, np.nan)
    out[views > 0] = np.sqrt(sq[views > 0] / views[views > 0])
    return out


def _triangulated_status(tracks: dict[str, CameraTracks], used) -> np.ndarray:
    status = np.full(tracks[FRONT].status.shape, "missing", dtype="<U7")
    for side, ok in used:
        pair = combine_status(tracks[FRONT].status, tracks[side].status)
        better = ok & ((status == "missing") | (pair == "filled"))
        status[better] = pair[better]
    return status


def head_frame(points_front: np.ndarray) -> np.ndarray:
    """Front camera axes (x right, y down, z forward) -> head axes (x right, y up, z to camera)."""
    return points_front * np.array([1.0, -1.0, -1.0])


def scale_neutral(neutral: np.ndarray, uv_front: np.ndarray, K_front: np.ndarray) -> np.ndarray:
    """The neutral frame for the lip width and height: a marker that was not triangulated but is
    seen by the front camera is put on its front ray at the mean depth of the triangulated ones
    (an error of ~depth spread x ray angle, < 0.1 mm at 300 mm). Its z stays unknown."""
    out = neutral.copy()
    known = np.isfinite(neutral).all(axis=1)
    rays = np.isfinite(uv_front).all(axis=1) & ~known
    if not known.any() or not rays.any():
        return out
    depth = -float(neutral[known, 2].mean())  # head z = -camera z
    xy = normalised(uv_front[rays], K_front) * depth
    out[rays, 0], out[rays, 1], out[rays, 2] = xy[:, 0], -xy[:, 1], np.nan
    return out


# ----------------------------------------------------------------------------- dome bases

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


def dome_shift_px(
    points: np.ndarray, normals: np.ndarray, rig: Rig, camera: str, radius: float
) -> np.ndarray:
    """(m, 3) dome bases and (m, 3) skin normals (front camera frame) -> (m, 2) pixels from the
    base's projection to the dome's visible-region centroid in `camera`.

    A hemisphere of radius r whose axis makes an angle t with the line of sight shows a half
    disc (radius r) joined to a half ellipse (semi-axes r, r cos t): its centroid lies
    4r / (3 pi) (1 - cos t) from the base's image along the axis's image (orthographic; 0 face
    on, 0.85 r edge on)."""
    R, T = rig.pose[camera]
    sight = points - (-R.T @ T)
    sight /= np.linalg.norm(sight, axis=1, keepdims=True)
    offset = dome_offset_mm(normals, sight, radius)
    return project(points + offset, rig, camera) - project(points, rig, camera)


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


def _triangulate_points(tracks: dict[str, CameraTracks], rig: Rig):
    total, count, used = _pair_estimates(tracks, rig)
    with np.errstate(invalid="ignore", divide="ignore"):
        points = total / count[..., None]
    points[count == 0] = np.nan
    return points, used


def _dome_bases(
    tracks: dict[str, CameraTracks], layout: MarkerLayout, rig: Rig, points: np.ndarray
) -> tuple[dict[str, CameraTracks], np.ndarray]:
    """Each view's visible-region centroid moved back to its dome's base (dome_shift_px, skin
    normals from the neighbouring markers), then triangulated again; DOME_PASSES rounds. Only
    `seen` observations are moved: a `filled` one is the tracker's estimate of a merged blob
    (measured several px from both the centroid and the base), not a visible-region centroid."""
    flip = np.array([1.0, -1.0, -1.0])  # head <-> front camera axes
    corrected = tracks
    for _ in range(DOME_PASSES):
        normals = marker_normals(head_frame(points), layout) * flip
        ok = np.isfinite(points).all(axis=-1)
        corrected = {}
        for camera, t in tracks.items():
            uv = t.uv.copy()
            if camera in rig.pose:
                here = ok & (t.status == "seen")
                uv[here] -= dome_shift_px(
                    points[here], normals[here], rig, camera, layout.radius_mm
                )
            corrected[camera] = CameraTracks(uv, t.status)
        points, _ = _triangulate_points(corrected, rig)
    return corrected, points


def triangulate(
    tracks: dict[str, CameraTracks],
    layout: MarkerLayout,
    rig: Rig,
    label: str = "take",
    dome_bases: bool = True,
) -> Reconstruction:
    """See the module docstring. dome_bases: triangulate each dome's base (the skin point it
    sits on) instead of its visible-region centroid (see _dome_bases)."""
    tracks = synchronize(tracks, label)
    points, used = _triangulate_points(tracks, rig)
    if dome_bases:
        tracks, points = _dome_bases(tracks, layout, rig, points)
    reproj = _reprojection(points, tracks, rig, used)
    status = _triangulated_status(tracks, used)
    positions = head_frame(points)
    neutral = scale_neutral(positions[0], tracks[FRONT].uv[0], rig.K[FRONT])
    # trusted: z triangulated from seen views only; x, y where the front camera saw the marker
    trusted = _seen_axes(tracks[FRONT].status[0], status[0])
    completed_neutral, completed = complete_neutral(neutral, trusted, layout, shared_depth=True)
    relative, scale = relative_units(positions, layout, label, neutral=completed_neutral)
    mm = positions - positions[0]
    extra = {"x_mm": mm[..., 0], "y_mm": mm[..., 1], "z_mm": mm[..., 2], "reproj_px": reproj}
    gaps = scale_gaps(neutral, layout)
    return Reconstruction(*_drop_unreferenced(relative, status), scale, extra, gaps, completed)


# ----------------------------------------------------------------------------- output


def to_motion(
    result: Reconstruction,
    layout: MarkerLayout,
    attrs: dict[str, str],
    mode: str,
) -> Motion:
    """The take's Motion (schemas/vtu.xsd); mm scale only in triangulate mode."""
    n_frames = len(result.status)
    scale = {}
    if mode == "triangulate":
        scale = {"width_mm": result.scale["width"], "height_mm": result.scale["height"]}
        scale.update({f"{k}_mm": v for k, v in result.scale.items() if k.startswith("depth_")})
    frames = np.where((result.status == "missing")[..., None], np.nan, result.relative)
    return Motion(
        attrs={**attrs, "kind": "take", "mode": mode, "units": "lip-relative"},
        ids=layout.ids,
        frames=frames,
        status=result.status.copy(),
        source=np.arange(n_frames),
        extra={k: np.where(result.status == "missing", np.nan, v) for k, v in result.extra.items()},
        scale=scale,
    )


def load_take(
    track_paths: dict[str, str | Path],
    layout: MarkerLayout,
    calibrations: dict[str, str | Path] | None = None,
    stereo_paths: dict[str, str | Path] | None = None,
) -> tuple[dict[str, CameraTracks], Rig | None]:
    """The take's tracks, and the rig when calibrations and stereo files are given."""
    from .calibrate import load_calibration
    from .stereo import load_stereo

    tracks = {name: load_tracks(path, layout) for name, path in track_paths.items()}
    if not calibrations or not stereo_paths:
        return tracks, None
    K = {name: load_calibration(path)[0] for name, path in calibrations.items()}
    return tracks, make_rig(K, {side: load_stereo(path) for side, path in stereo_paths.items()})


def reconstruct(
    tracks: dict[str, CameraTracks],
    layout: MarkerLayout,
    mode: str,
    rig: Rig | None = None,
    label: str = "take",
    dome_bases: bool = True,
) -> Reconstruction:
    """Reconstruct loaded tracks in `mode` (triangulate needs the rig)."""
    if mode == "orthogonal":
        return orthogonal(tracks, layout, label, dome_bases)
    if rig is None:
        raise ReconstructionError(f"{label}: triangulate mode needs calibrations and stereo files")
    return triangulate(tracks, layout, rig, label, dome_bases)


def reconstruct_take(
    track_paths: dict[str, str | Path],
    layout: MarkerLayout,
    mode: str,
    calibrations: dict[str, str | Path] | None = None,
    stereo_paths: dict[str, str | Path] | None = None,
    label: str = "take",
    dome_bases: bool = True,
) -> Reconstruction:
    """Load the take's tracks (and, to triangulate, the calibrations and stereo files) and
    reconstruct it in `mode` (dome_bases: see orthogonal and triangulate)."""
    if mode == "orthogonal":
        calibrations = stereo_paths = None  # not read: orthogonal mode needs none
    tracks, rig = load_take(track_paths, layout, calibrations, stereo_paths)
    return reconstruct(tracks, layout, mode, rig, label, dome_bases)


def write_take(
    config: dict[str, Any],
    participant: str,
    take: str,
    track_paths: list[str | Path],
    calibration_paths: list[str | Path],
    stereo_paths: list[str | Path],
    out: str | Path,
    participant_yaml: str | Path | None = None,
) -> str:
    """The rule's job: reconstruct a take and write results/<p>/motion/<take>.xml. Files are
    matched to cameras by name (<camera>.csv, <camera>.yaml, stereo_front_<side>.yaml)."""
    from .config import resolve
    from .layout import load_layout
    from .study import viseme_map
    from .xmlio import write_motion

    mode = reconstruct_options(config)["mode"]
    layout = load_layout(resolve(config["layout"]))
    label = f"{participant}/{take}"
    result = reconstruct_take(
        {Path(p).stem: p for p in track_paths}, layout, mode,
        {Path(p).stem: p for p in calibration_paths},
        {Path(p).stem.split("_")[-1]: p for p in stereo_paths}, label,
    )  # fmt: skip
    attrs = {
        "participant": participant, "take": take, "fps": f"{take_fps(config, participant_yaml):g}",
        "map": viseme_map(config).name, "study": str(config.get("study", "")),
    }  # fmt: skip
    write_motion(out, to_motion(result, layout, attrs, mode))
    return summary(result, label, mode)


def take_fps(config: dict[str, Any], participant_yaml: str | Path | None) -> float:
    """fps from the participant's participant.yaml if it states one, else the study's."""
    import yaml

    if participant_yaml and Path(participant_yaml).is_file():
        data = yaml.safe_load(Path(participant_yaml).read_text()) or {}
        if "fps" in data:
            return float(data["fps"])
    return float(config["fps"])


def summary(result: Reconstruction, label: str, mode: str) -> str:
    counts = {s: int((result.status == s).sum()) for s in ("seen", "filled", "missing")}
    text = f"{label}: {mode}, {len(result.status)} frames, marker-frames {counts}"
    if "reproj_px" in result.extra and np.isfinite(result.extra["reproj_px"]).any():
        reproj = result.extra["reproj_px"]
        text += f", reprojection median {np.nanmedian(reproj):.3f} px, max {np.nanmax(reproj):.3f}"
    for key, missing in result.scale_gaps.items():
        if set(missing) <= set(result.scale_completed.get(key, ())):
            continue  # reported with the completion below
        text += (
            f"\nWARNING lip {key} measured without markers {missing} (missing in the neutral"
            " frame): that axis's lip-relative values are biased"
        )
    for key, ids in result.scale_completed.items():
        missing = result.scale_gaps.get(key, [])
        filled = [m for m in ids if m not in missing]
        parts = [f"missing {missing}"] * bool(missing) + [f"filled {filled}"] * bool(filled)
        text += (
            f"\nNOTE lip {key}: neutral-frame markers {', '.join(parts)}; their position for"
            " the scale predicted from the layout fitted to the seen markers"
        )
    return text


def stereo_inputs(config: dict[str, Any], participant: str, results: str = "results") -> list[str]:
    """The stereo files a take's reconstruction needs (none in orthogonal mode)."""
    if reconstruct_options(config)["mode"] != "triangulate":
        return []
    sides = [c for c in config["cameras"] if c != FRONT]
    return [f"{results}/{participant}/calibration/stereo_{FRONT}_{s}.yaml" for s in sides]


def motion_targets(
    config: dict[str, Any],
    participants: list[str],
    takes: dict[str, list[str]],
    results: str = "results",
) -> list[str]:
    """For rule all: every take's motion XML, and the stereo files where they can be made (in
    orthogonal mode too, as the rig's calibration record, if the participant has extrinsic
    views: simulated ones, or a calibration/extrinsics folder in data_dir)."""
    sides = [c for c in config["cameras"] if c != FRONT]
    outputs = []
    for p in participants:
        if _has_extrinsics(config, p):
            outputs += [f"{results}/{p}/calibration/stereo_{FRONT}_{s}.yaml" for s in sides]
        outputs += [f"{results}/{p}/motion/{t}.xml" for t in takes[p]]
    return outputs


def _has_extrinsics(config: dict[str, Any], participant: str) -> bool:
    if reconstruct_options(config)["mode"] == "triangulate":
        return True  # needed: a missing folder must fail the DAG, naming it
    simulate = config.get("simulate") or {}
    if simulate.get("enabled"):
        return int((simulate.get("calibration") or {}).get("extrinsic_views", 1)) > 0
    folder = Path(config.get("data_dir", "")) / participant / "calibration" / "extrinsics"
    return folder.is_dir()


# ----------------------------------------------------------------------------- accuracy


def read_truth(path: str | Path, layout: MarkerLayout) -> tuple[np.ndarray, np.ndarray]:
    """The simulator's markers.csv -> (lip-relative (F, n, 3), head-frame mm (F, n, 3))."""
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    n_frames = int(data[:, 0].max()) + 1
    column = {marker: j for j, marker in enumerate(layout.ids)}
    rel, mm = np.full((n_frames, layout.n, 3), np.nan), np.full((n_frames, layout.n, 3), np.nan)
    for row in data:
        f, j = int(row[0]), column[int(row[1])]
        mm[f, j], rel[f, j] = row[2:5], row[5:8]
    return rel, mm


def rom_rmse_percent(
    estimate: np.ndarray, status: np.ndarray, truth: np.ndarray, use: tuple[str, ...] = ("seen",)
) -> np.ndarray:
    """(n, 3) RMSE over the frames whose status is in `use`, as % of the truth's range of motion
    (max - min over the take) per marker and axis; NaN where no frame counts or ROM is 0."""
    n_frames = min(len(estimate), len(truth))
    estimate, status, truth = estimate[:n_frames], status[:n_frames], truth[:n_frames]
    counted = np.isin(status, use)[..., None] & np.isfinite(estimate)
    error = np.where(counted, estimate - truth, 0.0)
    frames = counted.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        rmse = np.sqrt((error**2).sum(axis=0) / frames)
        rom = np.nanmax(truth, axis=0) - np.nanmin(truth, axis=0)
        percent = 100.0 * rmse / rom
    percent[(frames == 0) | ~(rom > 0)] = np.nan
    return percent


def tracks_from_truth_pixels(
    path: str | Path,
    K: np.ndarray,
    dist: np.ndarray,
    layout: MarkerLayout,
    camera: str,
    columns: tuple[str, str] = ("u", "v"),
) -> CameraTracks:
    """The simulator's pixels_<camera>.csv as tracks (undistorted with the true lens): the
    geometry without the tracker. A side camera keeps its template's markers, as the tracker."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    n_frames = int(data["frame"].max()) + 1
    uv = np.full((n_frames, layout.n, 2), np.nan)
    status = np.full((n_frames, layout.n), "missing", dtype="<U7")
    pixels = np.stack([data[columns[0]], data[columns[1]]], axis=1).reshape(-1, 1, 2)
    criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 40, 1e-12)
    ideal = cv2.undistortPointsIter(pixels, K, dist, None, K, criteria).reshape(-1, 2)
    sees = layout.camera_sees.get(camera, layout.ids)
    for row, point in zip(data, ideal, strict=True):
        marker = int(row["marker"])
        if row["visible"] > 0 and marker in sees:
            f, j = int(row["frame"]), layout.index_of(marker)
            uv[f, j], status[f, j] = point, "seen"
    return CameraTracks(uv, status)
