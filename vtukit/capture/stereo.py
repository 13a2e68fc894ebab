"""Stereo extrinsics of a camera pair from synchronized chessboard or ChArUco views
(cv2.stereoCalibrate).

Views are the files of <calibration>/extrinsics/<camera>/ with the same name in both cameras'
folders (same name = same instant). A view pair is rejected, with its reason, when either image is
unreadable or either camera does not find the whole board (chessboard), or when the two cameras
share fewer than `min_corners` ChArUco corner ids or only ids on one line (ChArUco: the corners
both cameras found, matched by id, so two partial views of the board still make a pair); and,
after a first fit, when its reprojection error is an outlier (above max(outlier_factor x median,
outlier_floor_px)).

The intrinsics are the per-camera calibrations, held fixed (CALIB_FIX_INTRINSIC). The result maps
camera a's coordinates into camera b's: x_b = R x_a + T (mm).

Corner order (chessboard): for a 9x6 board findChessboardCorners may start at either end (the
board looks the same turned by 180 degrees). Both cameras stand upright, so each camera's corners
are put in the order whose first corner is higher in the image than its last one; the same
physical corner then comes first in both views. ChArUco corners carry their ids: no such rule.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from vtukit.capture.calibrate import (
    DEFAULTS,
    Board,
    CharucoBoard,
    board_description,
    board_not_found,
    calibration_options,
    charuco_problem,
    find_charuco,
    find_corners,
    load_calibration,
    parse_board,
    read_gray,
)
from vtukit.capture.framefiles import FrameError, list_frames, paired_views
from vtukit.core.fsutil import write_yaml
from vtukit.core.yamlio import read_yaml

STEREO_CRITERIA = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-9)


class StereoError(ValueError):
    """No usable synchronized view for a camera pair."""


@dataclass(frozen=True)
class Intrinsics:
    K: np.ndarray
    dist: np.ndarray
    size: tuple[int, int]

    @classmethod
    def load(cls, path: str | Path) -> Intrinsics:
        K, dist, size = load_calibration(path)
        return cls(K, dist, size)


@dataclass
class _Pair:
    view: str
    corners_a: np.ndarray
    corners_b: np.ndarray
    objects: np.ndarray  # board coordinates (mm) of the corners, float32 (n, 3)


def upright_order(corners: np.ndarray) -> np.ndarray:
    """Corners (n, 1, 2) reversed if needed so that the first is above the last in the image."""
    return corners[::-1].copy() if corners[0, 0, 1] > corners[-1, 0, 1] else corners


def _find(
    path: Path, board: Board | CharucoBoard, size: tuple[int, int] | None = None
) -> tuple[Any, str | None]:
    """Chessboard: upright corners; ChArUco: (corners, ids). Or (None, the reason). `size`: the
    camera's calibrated image size, which the view must have (K holds only for it)."""
    try:
        gray = read_gray(path)
    except FrameError as exc:
        return None, f"unreadable ({exc})"
    if size is not None and (gray.shape[1], gray.shape[0]) != tuple(size):
        shape = f"{gray.shape[1]}x{gray.shape[0]}"
        return None, f"{shape} pixels, but the camera was calibrated at {size[0]}x{size[1]}"
    if isinstance(board, CharucoBoard):
        found = find_charuco(gray, board)
        return (None, "board not found") if found is None else (found, None)
    corners = find_corners(gray, board)
    return (None, board_not_found(gray)) if corners is None else (upright_order(corners), None)


def _charuco_pair(view: str, found: list, board: CharucoBoard) -> tuple[_Pair | None, str | None]:
    """The corners both cameras found, matched by id; or the reason there are too few."""
    (corners_a, ids_a), (corners_b, ids_b) = found
    common, in_a, in_b = np.intersect1d(ids_a, ids_b, return_indices=True)
    if reason := charuco_problem(common, board):
        return None, f"both cameras: {reason.replace('ChArUco corners', 'common ChArUco corners')}"
    pair = _Pair(view, corners_a[in_a], corners_b[in_b], board.object_points(common))
    return pair, None


def _frame_path(folder: Path, stem: str) -> Path:
    return next(p for p in list_frames(folder) if p.stem == stem)


def detect_pairs(
    folder_a: Path,
    folder_b: Path,
    names: tuple[str, str],
    board: Board | CharucoBoard,
    sizes: tuple[tuple[int, int] | None, tuple[int, int] | None] = (None, None),
) -> tuple[list[_Pair], list[dict]]:
    views, _ = paired_views(folder_a, folder_b)  # a view in one folder belongs to another pair
    rejected: list[dict] = []
    pairs = []
    for view in views:
        found = []
        for name, folder, size in zip(names, (folder_a, folder_b), sizes, strict=True):
            corners, reason = _find(_frame_path(folder, view), board, size)
            if reason:
                rejected.append({"view": view, "reason": f"{name}: {reason}"})
                break
            found.append(corners)
        else:
            pair, reason = _pair(view, found, board)
            if reason:
                rejected.append({"view": view, "reason": reason})
            else:
                pairs.append(pair)
    return pairs, rejected


def _pair(view: str, found: list, board: Board | CharucoBoard) -> tuple[_Pair | None, str | None]:
    if isinstance(board, CharucoBoard):
        return _charuco_pair(view, found, board)
    return _Pair(view, found[0], found[1], board.object_points()), None


def _fit(pairs: list[_Pair], a: Intrinsics, b: Intrinsics) -> dict[str, Any]:
    objects = [p.objects for p in pairs]
    rms, _, _, _, _, R, T, _, _, _, _, errors = cv2.stereoCalibrateExtended(
        objects,
        [p.corners_a for p in pairs],
        [p.corners_b for p in pairs],
        a.K.copy(), a.dist.copy(), b.K.copy(), b.dist.copy(), a.size,
        np.eye(3), np.zeros((3, 1)),
        flags=cv2.CALIB_FIX_INTRINSIC, criteria=STEREO_CRITERIA,
    )  # fmt: skip
    per_view = np.sqrt(np.mean(np.asarray(errors).reshape(len(pairs), 2) ** 2, axis=1))
    return {"rms": float(rms), "R": R, "T": T.ravel(), "errors": per_view.tolist()}


def _outliers(errors: list[float], factor: float, floor: float) -> tuple[list[int], float]:
    limit = max(factor * float(np.median(errors)), floor)
    return [i for i, e in enumerate(errors) if e > limit], limit


def stereo_calibrate(
    folder_a: str | Path,
    folder_b: str | Path,
    intrinsics_a: Intrinsics,
    intrinsics_b: Intrinsics,
    names: tuple[str, str],
    board: tuple[int, int] | None = None,
    square_mm: float = DEFAULTS["square_mm"],
    outlier_factor: float = DEFAULTS["outlier_factor"],
    outlier_floor_px: float = DEFAULTS["outlier_floor_px"],
    charuco: CharucoBoard | None = None,
) -> dict[str, Any]:
    """R, T (x_b = R x_a + T), rms and the views used/rejected for cameras a, b, from chessboard
    views, or ChArUco views when `charuco` is given (then `board` and `square_mm` are unused)."""
    folder_a, folder_b = Path(folder_a), Path(folder_b)
    if charuco is None:
        board = board or parse_board(DEFAULTS["board"])
        spec: Board | CharucoBoard = Board(int(board[0]), int(board[1]), float(square_mm))
    else:
        spec = charuco
    sizes = (intrinsics_a.size, intrinsics_b.size)
    pairs, rejected = detect_pairs(folder_a, folder_b, names, spec, sizes)
    if not pairs:
        first = f"; {rejected[0]['view']}: {rejected[0]['reason']}" if rejected else ""
        raise StereoError(
            f"{folder_a} + {folder_b}: {_no_pair(spec)} ({len(rejected)} rejected{first})"
        )
    previous = cv2.getNumThreads()
    cv2.setNumThreads(1)  # deterministic sums
    try:
        fit = _fit(pairs, intrinsics_a, intrinsics_b)
        while (
            len(pairs) > 1
            and (found := _outliers(fit["errors"], outlier_factor, outlier_floor_px))[0]
        ):
            bad, limit = found
            for i in sorted(bad, reverse=True):
                reason = f"reprojection error {fit['errors'][i]:.3f} px > {limit:.3f} px"
                rejected.append({"view": pairs[i].view, "reason": reason})
                del pairs[i]
            fit = _fit(pairs, intrinsics_a, intrinsics_b)
    finally:
        cv2.setNumThreads(previous)
    return _result(names, fit, pairs, rejected, spec)


def _no_pair(board: Board | CharucoBoard) -> str:
    if isinstance(board, CharucoBoard):
        return (
            f"no synchronized view shows {board.min_corners} common corners of the "
            f"{board.squares} ChArUco board in both cameras"
        )
    return f"no synchronized view shows the whole {board.cols}x{board.rows} board in both cameras"


def _result(names, fit, pairs, rejected, board: Board | CharucoBoard) -> dict[str, Any]:
    rvec = cv2.Rodrigues(fit["R"])[0].ravel()
    result = {
        "cameras": list(names),
        "convention": f"x_{names[1]} = R x_{names[0]} + T (mm)",
        "R": np.round(fit["R"], 9).tolist(),
        "rvec": np.round(rvec, 9).tolist(),
        "T_mm": np.round(fit["T"], 6).tolist(),
        "baseline_mm": round(float(np.linalg.norm(fit["T"])), 6),
        "rms": round(fit["rms"], 4),
        "per_view_errors": {p.view: round(e, 4) for p, e in zip(pairs, fit["errors"], strict=True)},
        "views_used": [p.view for p in pairs],
        "views_rejected": sorted(rejected, key=lambda r: r["view"]),
        **board_description(board),
        "intrinsics": "fixed (CALIB_FIX_INTRINSIC)",
    }
    if isinstance(board, CharucoBoard):
        result["corners_per_view"] = {p.view: len(p.objects) for p in pairs}
    return result


def write_stereo(path: str | Path, result: dict[str, Any]) -> None:
    write_yaml(path, result)


def load_stereo(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """(R 3x3, T (3,)) of a stereo YAML: x_b = R x_a + T."""
    data = read_yaml(path)
    try:
        return np.array(data["R"], float).reshape(3, 3), np.array(data["T_mm"], float).reshape(3)
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: not a stereo calibration file ({exc!r})") from exc


def stereo_options(section: dict[str, Any]) -> dict[str, Any]:
    """stereo_calibrate keyword arguments from config["calibration"] (the board and outlier
    settings that calibration uses too: board + square_mm, or charuco)."""
    options = calibration_options(section)
    keys = ("board", "square_mm", "charuco", "outlier_factor", "outlier_floor_px")
    return {k: options[k] for k in keys if k in options}
