"""Orthogonal mode (the thesis, 4.2.5): x, y from the front camera, z from a side camera."""

from __future__ import annotations

import warnings
from dataclasses import replace

import numpy as np

from vtukit.core.layout import MarkerLayout
from vtukit.core.lipscale import lip_scale
from vtukit.motion3d.camera_tracks import (
    DEPTH_SIGN,
    FRONT,
    CameraTracks,
    Reconstruction,
    ReconstructionError,
    synchronize,
)
from vtukit.motion3d.dome import DOME_PASSES, dome_offset_mm, marker_normals
from vtukit.motion3d.neutral import (
    coordinates,
    drop_unreferenced,
    measure_scale,
    relative_units,
)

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
    positions, depth = _positions(tracks, layout, label, dome_bases)
    sides = {}
    for camera in layout.depth_cameras:  # each side camera's own z of the half-lip it sees
        mine = _depth_layout(layout, camera)
        z = positions if mine == layout else _positions(tracks, mine, label, dome_bases)[0]
        rows = [i for i, c in enumerate(mine.depth_from) if c == camera]
        own = np.full(front.status.shape, np.nan)
        own[:, rows] = z[:, rows, 2]
        seen = np.isfinite(own) & (tracks[camera].status == "seen")
        sides[camera] = (own, seen, seen & tracks[camera].alone())
    coords = coordinates(positions, (front.status == "seen", front.alone()), sides, layout)
    neutral = measure_scale(coords, layout, label)
    relative = relative_units(positions, neutral.scale, layout)
    relative, status, z_status = drop_unreferenced(relative, front.status, depth.status)
    return Reconstruction(
        relative, status, neutral.scale, scale_gaps=neutral.gaps,
        scale_completed=neutral.completed, z_status=z_status, scale_source=neutral.source,
        scale_near_rest=neutral.near_rest,
    )  # fmt: skip


def _positions(
    tracks: dict[str, CameraTracks], layout: MarkerLayout, label: str, dome_bases: bool
) -> tuple[np.ndarray, CameraTracks]:
    """(F, n, 3) orthogonal-mode pixels (front x, y; the `depth_from` camera's x as z), NaN per
    axis where its camera lacks the marker, and the depth cameras' view."""
    front = tracks[FRONT]
    positions = np.full(front.uv.shape[:2] + (3,), np.nan)
    positions[..., 0] = front.uv[..., 0]
    positions[..., 1] = -front.uv[..., 1]
    depth = depth_view(tracks, layout, label)
    sign = np.array([DEPTH_SIGN[c] for c in layout.depth_from])
    positions[..., 2] = sign * depth.uv[..., 0]
    # per axis: x, y are the front camera's, z the side camera's, whatever the other does
    positions[front.status == "missing", :2] = np.nan
    positions[depth.status == "missing", 2] = np.nan
    if dome_bases:
        positions = _orthogonal_dome_bases(positions, tracks, depth, layout)
    return positions, depth


def _depth_layout(layout: MarkerLayout, camera: str) -> MarkerLayout:
    """The layout with the half-lip `camera` sees taking its depth from it (for its lip depth:
    e.g. the right camera's own z of the centre column, whose depth the left camera gives)."""
    half = set(layout.half_lip_rows(camera))
    depth_from = tuple(camera if i in half else c for i, c in enumerate(layout.depth_from))
    return layout if depth_from == layout.depth_from else replace(layout, depth_from=depth_from)


def seen_axes(xy_status: np.ndarray, z_status: np.ndarray) -> np.ndarray:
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
    front = lip_scale(layout.neutral_mm, layout).width / lip_scale(neutral, layout).width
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
    seen = seen_axes(tracks[FRONT].status, depth.status)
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
