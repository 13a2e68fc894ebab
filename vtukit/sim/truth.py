"""Ground-truth readers and accuracy measures for the simulator's studies (tests and benches)."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from vtukit.core.layout import MarkerLayout
from vtukit.core.yamlio import read_yaml
from vtukit.motion3d.camera_tracks import CameraTracks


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


def true_relative_pose(cameras_yaml: str | Path, a: str, b: str) -> tuple[np.ndarray, np.ndarray]:
    """Truth (R, T) from the simulator's cameras.yaml (world->camera rvec/tvec per camera)."""
    data = read_yaml(cameras_yaml)
    Ra = cv2.Rodrigues(np.array(data[a]["rvec"], float))[0]
    Rb = cv2.Rodrigues(np.array(data[b]["rvec"], float))[0]
    ta, tb = np.array(data[a]["tvec"], float), np.array(data[b]["tvec"], float)
    R = Rb @ Ra.T
    return R, tb - R @ ta


def pose_error(R: np.ndarray, T: np.ndarray, R_true: np.ndarray, T_true: np.ndarray) -> dict:
    """Rotation error (deg, angle of R R_true^T) and translation error (mm and % of baseline)."""
    cos = (np.trace(R @ R_true.T) - 1.0) / 2.0
    angle = float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))))
    t_err = float(np.linalg.norm(T - T_true))
    return {
        "rotation_deg": angle,
        "translation_mm": t_err,
        "translation_pct": 100.0 * t_err / float(np.linalg.norm(T_true)),
    }
