"""Camera intrinsics from chessboard views (Zhang's method through OpenCV), with view rejection.

A view is rejected, and listed with its reason, when
- it cannot be read, or its size differs from the first readable view's;
- the board is not found (cv2.findChessboardCorners with adaptive threshold + normalisation);
- it is blurred: the estimated edge blur (below) exceeds `max_blur_px`;
- its reprojection error is an outlier: above max(outlier_factor x median, outlier_floor_px)
  over the views in use; such views are dropped and the camera recalibrated without them.

Edge blur: in a window around every detected corner, sigma = contrast / (sqrt(2 pi) x steepest
gradient), which is the standard deviation of a Gaussian that blurs a step of that contrast to that
slope. The median over corners is the view's blur. A sharp, well-focused 8-bit view measures about
0.8 px (the 3x3 Sobel itself spreads an ideal step); the default threshold of 1.5 px is reached
when such a view is further blurred by a Gaussian of sigma ~1.3 px (measured on simulated 320x240
and 640x480 boards). The window is 0.35 of a square wide on each side, so strong blur saturates
the measure near 2.6 px - still well above the threshold.

Images are read by vtukit.capture.frames.read_frame (PNG/JPEG through OpenCV; TIFF, EXR and DPX
through OpenImageIO, scaled to 8 bits as documented there), then cv2.COLOR_BGR2GRAY.

The distortion model is OpenCV's five coefficients (k1, k2, p1, p2, k3). Output floats are rounded
so that the same views give a byte-identical YAML file.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from vtukit.capture.frames import FrameError, list_frames, read_frame
from vtukit.core.config import section_defaults
from vtukit.core.fsutil import write_yaml
from vtukit.core.yamlio import read_yaml

FIND_FLAGS = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE
SUBPIX_CRITERIA = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 50, 1e-4)
DEFAULTS = section_defaults("calibration")  # schemas/config.schema.yaml


class CalibrationError(ValueError):
    """Too few usable views (or none with a board) to calibrate a camera."""


@dataclass(frozen=True)
class Board:
    cols: int  # inner corners per row
    rows: int  # inner corners per column
    square_mm: float

    @property
    def pattern(self) -> tuple[int, int]:
        return (self.cols, self.rows)

    def object_points(self) -> np.ndarray:
        grid = np.mgrid[0 : self.cols, 0 : self.rows].T.reshape(-1, 2)
        points = np.zeros((self.cols * self.rows, 3), np.float32)
        points[:, :2] = grid * self.square_mm
        return points


def parse_board(text: str) -> tuple[int, int]:
    """'9x6' -> (9, 6): inner corners along a row, along a column."""
    try:
        cols, rows = (int(n) for n in text.lower().split("x"))
    except ValueError as exc:
        raise ValueError(f"board {text!r}: expected COLSxROWS inner corners, e.g. 9x6") from exc
    if cols < 2 or rows < 2:
        raise ValueError(f"board {text!r}: needs at least 2x2 inner corners")
    return cols, rows


# ----------------------------------------------------------------------------- image input


def read_gray(path: str | Path) -> np.ndarray:
    """An image file as 8-bit grey, through frames.read_frame; FrameError if unreadable."""
    return cv2.cvtColor(read_frame(Path(path)), cv2.COLOR_BGR2GRAY)


# ----------------------------------------------------------------------------- one view


def find_corners(gray: np.ndarray, board: Board) -> np.ndarray | None:
    """Sub-pixel inner corners (n, 1, 2) float32, or None when the board is not found."""
    found, corners = cv2.findChessboardCorners(gray, board.pattern, FIND_FLAGS)
    if not found:
        return None
    half = _subpix_half_window(corners, board)
    return cv2.cornerSubPix(gray, corners, (half, half), (-1, -1), SUBPIX_CRITERIA)


def _square_px(corners: np.ndarray, board: Board) -> float:
    """The smallest distance between neighbouring corners along a board row."""
    grid = corners.reshape(board.rows, board.cols, 2)
    return float(np.linalg.norm(np.diff(grid, axis=1), axis=2).min())


def _subpix_half_window(corners: np.ndarray, board: Board) -> int:
    # The search window must stay inside the corner's own four squares.
    return int(np.clip(0.4 * _square_px(corners, board), 2, 11))


def edge_blur_px(gray: np.ndarray, corners: np.ndarray, board: Board) -> float:
    """Median over corners of the Gaussian sigma that explains contrast vs steepest gradient."""
    half = max(2, int(round(0.35 * _square_px(corners, board))))
    image = gray.astype(np.float32)
    gx = cv2.Sobel(image, cv2.CV_32F, 1, 0, ksize=3) / 8.0
    gy = cv2.Sobel(image, cv2.CV_32F, 0, 1, ksize=3) / 8.0
    slope = np.hypot(gx, gy)
    h, w = gray.shape
    sigmas = []
    for u, v in np.round(corners.reshape(-1, 2)).astype(int):
        rows = slice(max(v - half, 0), min(v + half + 1, h))
        cols = slice(max(u - half, 0), min(u + half + 1, w))
        low, high = np.percentile(image[rows, cols], [5, 95])
        steepest = float(slope[rows, cols].max())
        if steepest > 0 and high > low:
            sigmas.append((high - low) / (np.sqrt(2 * np.pi) * steepest))
    return float(np.median(sigmas)) if sigmas else float("inf")


@dataclass
class _View:
    name: str
    corners: np.ndarray


# ----------------------------------------------------------------------------- calibration


def calibrate_views(
    image_paths: Sequence[str | Path],
    board: tuple[int, int] | None = None,
    square_mm: float = DEFAULTS["square_mm"],
    min_views: int = DEFAULTS["min_views"],
    camera: str | None = None,
    max_blur_px: float = DEFAULTS["max_blur_px"],
    outlier_factor: float = DEFAULTS["outlier_factor"],
    outlier_floor_px: float = DEFAULTS["outlier_floor_px"],
) -> dict[str, Any]:
    """Calibrate one camera from its chessboard views; see the module docstring for rejection.

    Raises CalibrationError (naming the folder) when no view shows the board or fewer than
    `min_views` views survive rejection."""
    paths = sorted(Path(p) for p in image_paths)
    source = _source_label(paths)
    if not paths:
        raise CalibrationError(f"{source}: no calibration images")
    board = board or parse_board(DEFAULTS["board"])
    spec = Board(int(board[0]), int(board[1]), float(square_mm))
    views, rejected, size = _detect_all(paths, spec, max_blur_px)
    if not views:
        raise CalibrationError(
            f"{source}: no {spec.cols}x{spec.rows} chessboard found in any of {len(paths)} images"
        )
    _require(views, rejected, min_views, source)
    fit = _fit(views, spec, size)
    while outliers := _outliers(fit["errors"], outlier_factor, outlier_floor_px):
        for i in sorted(outliers, reverse=True):
            limit = _outlier_limit(fit["errors"], outlier_factor, outlier_floor_px)
            reason = f"reprojection error {fit['errors'][i]:.3f} px > {limit:.3f} px"
            rejected.append({"view": views[i].name, "reason": reason})
            del views[i]
        _require(views, rejected, min_views, source)
        fit = _fit(views, spec, size)
    name = camera if camera is not None else (paths[0].parent.name or "camera")
    return _result(name, size, spec, fit, views, rejected, paths)


def _source_label(paths: Sequence[Path]) -> str:
    """The folder the views came from (their common parent), for error messages."""
    parents = sorted({str(p.parent.resolve()) for p in paths})
    if not parents:
        return "(no images given)"
    return parents[0] if len(parents) == 1 else os.path.commonpath(parents)


def _detect_all(
    paths: Sequence[Path], board: Board, max_blur_px: float
) -> tuple[list[_View], list[dict], tuple[int, int] | None]:
    views: list[_View] = []
    rejected: list[dict] = []
    size: tuple[int, int] | None = None
    for path in paths:
        try:
            gray = read_gray(path)
        except FrameError as exc:
            rejected.append({"view": path.name, "reason": f"unreadable ({exc})"})
            continue
        here = (gray.shape[1], gray.shape[0])
        size = size or here
        reason, corners = _judge(gray, here, size, board, max_blur_px)
        if reason:
            rejected.append({"view": path.name, "reason": reason})
        else:
            views.append(_View(path.name, corners))
    return views, rejected, size


def _judge(gray, here, size, board, max_blur_px) -> tuple[str | None, np.ndarray | None]:
    if here != size:
        return f"image size {here[0]}x{here[1]} differs from {size[0]}x{size[1]}", None
    corners = find_corners(gray, board)
    if corners is None:
        return "board not found", None
    blur = edge_blur_px(gray, corners, board)
    if blur > max_blur_px:
        return f"blurred (edge blur {blur:.2f} px > {max_blur_px:.2f} px)", None
    return None, corners


def _require(views: list[_View], rejected: list[dict], min_views: int, source: str) -> None:
    if len(views) >= min_views:
        return
    reasons = sorted({r["reason"].split(" (")[0] for r in rejected})
    raise CalibrationError(
        f"{source}: {len(views)} usable chessboard views, at least {min_views} needed "
        f"({len(rejected)} rejected: {'; '.join(reasons) or 'none'})"
    )


def _fit(views: list[_View], board: Board, size: tuple[int, int]) -> dict[str, Any]:
    objects = [board.object_points() for _ in views]
    images = [v.corners for v in views]
    with _single_thread():
        rms, K, dist, _, _, std, _, errors = cv2.calibrateCameraExtended(
            objects, images, size, None, None, flags=0
        )
    return {
        "rms": float(rms),
        "K": K,
        "dist": dist.ravel()[:5],
        "std": std.ravel()[:9],
        "errors": errors.ravel().tolist(),
    }


@contextmanager
def _single_thread() -> Iterator[None]:
    # calibrateCamera's parallel sums differ in their last bits from run to run with >1 thread.
    before = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        yield
    finally:
        cv2.setNumThreads(before)


def _outlier_limit(errors: list[float], factor: float, floor: float) -> float:
    return max(factor * float(np.median(errors)), floor)


def _outliers(errors: list[float], factor: float, floor: float) -> list[int]:
    limit = _outlier_limit(errors, factor, floor)
    return [i for i, e in enumerate(errors) if e > limit]


def _round(values, digits: int) -> list:
    return np.round(np.asarray(values, dtype=float), digits).tolist()


def _result(name, size, board, fit, views, rejected, paths) -> dict[str, Any]:
    order = {p.name: i for i, p in enumerate(paths)}
    return {
        "camera": name,
        "image_size": [int(size[0]), int(size[1])],
        "K": _round(fit["K"], 4),
        "dist": _round(fit["dist"], 8),
        "rms": round(fit["rms"], 4),
        # one standard deviation of fx, fy, cx, cy and of the five coefficients, from the fit
        "std": {"fx_fy_cx_cy": _round(fit["std"][:4], 4), "dist": _round(fit["std"][4:9], 8)},
        "per_view_errors": {v.name: round(e, 4) for v, e in zip(views, fit["errors"], strict=True)},
        "views_used": [v.name for v in views],
        "views_rejected": sorted(rejected, key=lambda r: order[r["view"]]),
        "board": f"{board.cols}x{board.rows}",
        "square_mm": board.square_mm,
        "model": "opencv k1 k2 p1 p2 k3",
    }


def calibrate_folder(folder: str | Path, **kwargs: Any) -> dict[str, Any]:
    """calibrate_views on every image in `folder` (camera name = folder name by default)."""
    folder = Path(folder)
    if not folder.is_dir():
        raise CalibrationError(f"{folder}: calibration folder does not exist")
    paths = list_frames(folder)
    if not paths:
        raise CalibrationError(f"{folder}: no calibration images")
    kwargs.setdefault("camera", folder.name)
    return calibrate_views(paths, **kwargs)


def write_calibration(path: str | Path, result: dict[str, Any]) -> None:
    write_yaml(path, result)


def load_calibration(path: str | Path) -> tuple[np.ndarray, np.ndarray, tuple[int, int]]:
    """(K 3x3, dist (5,), (width, height)) from a file written by write_calibration."""
    data = read_yaml(path)
    try:
        K = np.array(data["K"], dtype=float).reshape(3, 3)
        dist = np.array(data["dist"], dtype=float).reshape(5)
        w, h = (int(n) for n in data["image_size"])
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: not a calibration file ({exc!r})") from exc
    return K, dist, (w, h)


# ----------------------------------------------------------------------------- command line


def _expand_images(items: Sequence[Path]) -> list[Path]:
    paths: list[Path] = []
    for item in items:
        if item.is_dir():
            paths += list_frames(item)
        elif item.exists():
            paths.append(item)
        else:
            raise CalibrationError(f"{item}: no such file or folder")
    return paths


def _run_cli(args: argparse.Namespace) -> int:
    try:
        result = calibrate_views(
            _expand_images(args.images),
            board=parse_board(args.board),
            square_mm=args.square,
            min_views=args.min_views,
            camera=args.camera,
            max_blur_px=args.max_blur,
        )
    except (CalibrationError, ValueError) as exc:
        print(f"vtu calibrate: error: {exc}", file=sys.stderr)
        return 2
    write_calibration(args.out, result)
    print(
        f"{result['camera']}: {len(result['views_used'])} views used, "
        f"{len(result['views_rejected'])} rejected, rms {result['rms']} px -> {args.out}",
        file=sys.stderr,
    )
    return 0


def add_cli(subparsers: argparse._SubParsersAction) -> None:
    """Register `calibrate --board 9x6 --square S IMAGE... --out FILE [--min-views N]`."""
    cal = subparsers.add_parser("calibrate", help="camera intrinsics from chessboard images")
    cal.add_argument("images", nargs="+", type=Path, metavar="IMAGE", help="images or folders")
    board, views = DEFAULTS["board"], DEFAULTS["min_views"]
    cal.add_argument("--board", default=board, help=f"inner corners COLSxROWS (default {board})")
    cal.add_argument("--square", type=float, required=True, help="square size, mm")
    cal.add_argument("--out", type=Path, required=True, help="calibration YAML to write")
    cal.add_argument(
        "--min-views", type=int, default=views, help=f"usable views needed (default {views})"
    )
    cal.add_argument("--camera", help="camera name in the output (default: the folder's name)")
    cal.add_argument(
        "--max-blur",
        type=float,
        default=DEFAULTS["max_blur_px"],
        help=f"reject views with edge blur above this, px (default {DEFAULTS['max_blur_px']})",
    )
    cal.set_defaults(func=_run_cli)


def calibration_options(section: dict[str, Any]) -> dict[str, Any]:
    """calibrate_views keyword arguments from config["calibration"] (defaults for absent keys)."""
    section = {**DEFAULTS, **section}
    return {
        "board": parse_board(str(section["board"])),
        "square_mm": float(section["square_mm"]),
        "min_views": int(section["min_views"]),
        "max_blur_px": float(section["max_blur_px"]),
        "outlier_factor": float(section["outlier_factor"]),
        "outlier_floor_px": float(section["outlier_floor_px"]),
    }
