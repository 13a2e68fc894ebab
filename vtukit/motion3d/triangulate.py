"""Triangulated mode: the front camera at the origin, the side cameras placed by their stereo
extrinsics, cv2.triangulatePoints on undistorted normalised points."""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from vtukit.core.layout import MarkerLayout
from vtukit.motion3d.camera_tracks import (
    FRONT,
    CameraTracks,
    Reconstruction,
    combine_status,
    synchronize,
)
from vtukit.motion3d.dome import DOME_PASSES, dome_offset_mm, marker_normals
from vtukit.motion3d.neutral import coordinates, drop_unreferenced, measure_scale, relative_units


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
    import cv2  # here, not at the top: the workflow imports this module at DAG time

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


def front_rays(
    points: np.ndarray, z_status: np.ndarray, front: CameraTracks, K_front: np.ndarray
) -> np.ndarray:
    """(F, n, 3) front-camera points with x, y from the front camera wherever it has the marker
    and the triangulation is not made of seen views alone: on the front ray at the triangulated
    depth, or, where the marker was not triangulated, at an estimated depth (_ray_depths) with
    z left unknown (NaN). A filled side view (the tracker's estimate of a merged blob) or a
    missing one thus no longer moves or drops the front camera's x, y. The depth's error moves
    x, y by ~error x ray angle (< 0.1 mm per mm of depth at 300 mm)."""
    out = points.copy()
    rays = (front.status != "missing") & (z_status != "seen")
    if not rays.any():
        return out
    depth = np.where(np.isfinite(points[..., 2]), points[..., 2], _ray_depths(points, z_status))
    uv = front.uv[rays]
    xy = normalised(uv, K_front) * depth[rays][:, None]
    out[rays, 0], out[rays, 1] = xy[:, 0], xy[:, 1]
    out[(z_status == "missing"), 2] = np.nan
    return out


def _ray_depths(points: np.ndarray, z_status: np.ndarray) -> np.ndarray:
    """(F, n) camera-frame depth of each marker estimated from the triangulated ones: its own
    neutral (frame 0) depth plus the frame's mean depth change, else the frame's mean depth,
    else the take's."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        z = np.where(z_status == "seen", points[..., 2], np.nan)
        change = np.nanmean(z - z[0], axis=1, keepdims=True)  # (F, 1)
        frame_mean = np.nanmean(z, axis=1, keepdims=True)
        estimate = np.where(np.isfinite(z[0]), z[0] + change, frame_mean)
        return np.where(np.isfinite(estimate), estimate, np.nanmean(z))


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
            corrected[camera] = CameraTracks(uv, t.status, t.area)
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
    z_status = _triangulated_status(tracks, used)
    front = tracks[FRONT]
    positions = head_frame(front_rays(points, z_status, front, rig.K[FRONT]))
    # seen: z triangulated from seen views only; x, y where the front camera saw the marker
    z_seen = (z_status == "seen") & np.isfinite(positions[..., 2])
    alone = z_seen.copy()  # near rest: alone in every side view that has the marker
    for camera, t in tracks.items():
        if camera != FRONT:
            alone &= (t.status == "missing") | t.alone()
    depth = {c: (positions[..., 2], z_seen, alone) for c in layout.depth_cameras}
    front_view = (z_status[0] != "seen") & (front.status[0] == "seen")
    xy = (front.status == "seen", front.alone())
    coords = coordinates(positions, xy, depth, layout, front_view)
    neutral = measure_scale(coords, layout, label)
    relative = relative_units(positions, neutral.scale, layout)
    mm = positions - positions[0]
    extra = {"x_mm": mm[..., 0], "y_mm": mm[..., 1], "z_mm": mm[..., 2], "reproj_px": reproj}
    relative, status, z_status = drop_unreferenced(relative, front.status, z_status)
    return Reconstruction(
        relative, status, neutral.scale, extra, neutral.gaps, neutral.completed,
        z_status=z_status, scale_source=neutral.source, scale_near_rest=neutral.near_rest,
    )  # fmt: skip
