"""Camera intrinsics from chessboard or ChArUco views (Zhang's method through OpenCV), with view
rejection.

Two board kinds (config `calibration.board`):
- a chessboard, `9x6` inner corners: cv2.findChessboardCorners needs the whole board, so a view
  where it runs off the image edge is rejected;
- `charuco`: a ChArUco board (`squares` across x down, `square_mm`, `marker_mm`, an OpenCV
  predefined `dictionary`), detected by cv2.aruco.CharucoDetector. Every corner carries its id, so
  a view with the board partly outside the image or partly hidden still counts when at least
  `min_corners` (default 6) corners are found and they do not all lie on one line.

A view is rejected, and listed with its reason, when
- it cannot be read, or its size differs from the first readable view's;
- the board is not found (chessboard: cv2.findChessboardCorners with adaptive threshold +
  normalisation), or, for ChArUco, fewer than `min_corners` corners are found or they all lie on
  one board row, column or diagonal line (no homography then);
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

The distortion model is OpenCV's five coefficients (k1, k2, p1, p2, k3). Every file records one
standard deviation of each intrinsic (`uncertainty`: fx, fy, cx, cy in px and the five
coefficients, from calibrateCameraExtended) and each used view's reprojection error. Output floats
are rounded so that the same views give a byte-identical YAML file.
"""

from __future__ import annotations

import argparse
import functools
import os
import sys
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from vtukit.capture.framefiles import FrameError, list_frames
from vtukit.capture.frames import read_frame
from vtukit.core.config import section_defaults
from vtukit.core.fsutil import write_yaml
from vtukit.core.yamlio import read_yaml

FIND_FLAGS = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE
SUBPIX_CRITERIA = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 50, 1e-4)
SEARCH_MAX_PX = 1280  # the long side chessboards are searched at (find_corners)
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


@dataclass(frozen=True)
class CharucoBoard:
    """A ChArUco board: squares_x x squares_y squares (the top-left one black, OpenCV's layout
    since 4.6), an ArUco marker of marker_mm in every white square."""

    squares_x: int
    squares_y: int
    square_mm: float
    marker_mm: float
    dictionary: str
    min_corners: int = DEFAULTS["min_corners"]

    def __post_init__(self) -> None:
        if self.squares_x < 3 or self.squares_y < 3:
            raise ValueError(f"ChArUco board {self.squares}: needs at least 3x3 squares")
        if not 0 < self.marker_mm < self.square_mm:
            raise ValueError(
                f"ChArUco board: marker_mm {self.marker_mm} must be between 0 and square_mm "
                f"{self.square_mm}"
            )
        if not isinstance(getattr(cv2.aruco, self.dictionary, None), int):
            raise ValueError(f"ChArUco dictionary {self.dictionary!r}: not an OpenCV DICT_ name")
        markers = self.squares_x * self.squares_y // 2
        if markers > _dictionary(self.dictionary).bytesList.shape[0]:
            raise ValueError(
                f"ChArUco board {self.squares}: {markers} markers, more than {self.dictionary} has"
            )

    @property
    def squares(self) -> str:
        return f"{self.squares_x}x{self.squares_y}"

    @property
    def inner(self) -> tuple[int, int]:
        """Inner corners along a row, along a column (as a chessboard's `9x6`)."""
        return (self.squares_x - 1, self.squares_y - 1)

    def opencv(self) -> cv2.aruco.CharucoBoard:
        return _opencv_board(self.squares_x, self.squares_y, self.square_mm, self.marker_mm,
                             self.dictionary)  # fmt: skip

    def object_points(self, ids: np.ndarray) -> np.ndarray:
        """Board coordinates (mm, float32) of the corners with these ids; id k is the inner
        corner (k % inner_x, k // inner_x), at ((k % inner_x + 1) square, (k // inner_x + 1)
        square): the board's outer corner is the origin."""
        return self.opencv().getChessboardCorners()[np.asarray(ids).ravel()].astype(np.float32)


@functools.cache
def _dictionary(name: str) -> cv2.aruco.Dictionary:
    return cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, name))


@functools.cache
def _opencv_board(sx: int, sy: int, square: float, marker: float, name: str):
    return cv2.aruco.CharucoBoard((sx, sy), square, marker, _dictionary(name))


@functools.cache
def _charuco_detector(board: CharucoBoard) -> cv2.aruco.CharucoDetector:
    return cv2.aruco.CharucoDetector(board.opencv())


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
    """Sub-pixel inner corners (n, 1, 2) float32, or None when the board is not found. A view
    whose long side exceeds SEARCH_MAX_PX is searched shrunk by a whole factor and the corners
    are refined on the full view: findChessboardCorners takes ~4 s on a 1920x1080 view without
    the whole board and ~150 s at 3840x2160 (~0.5 s at 1280 px); a board it finds comes out the
    same (within 0.001 px at 3840x2160)."""
    step = _search_step(gray)
    found, corners = cv2.findChessboardCorners(_shrunk(gray, step), board.pattern, FIND_FLAGS)
    if not found:
        return None
    if step > 1:  # a shrunk pixel's centre in the full view's pixels
        corners = ((corners + 0.5) * step - 0.5).astype(np.float32)
    half = _subpix_half_window(corners, board)
    return cv2.cornerSubPix(gray, corners, (half, half), (-1, -1), SUBPIX_CRITERIA)


def _search_step(gray: np.ndarray) -> int:
    """The whole factor find_corners shrinks the view by (1: none)."""
    return -(-max(gray.shape) // SEARCH_MAX_PX)


def board_not_found(gray: np.ndarray) -> str:
    """A chessboard view's rejection reason when find_corners finds no board."""
    step = _search_step(gray)
    return "board not found" if step == 1 else f"board not found (searched at 1/{step} size)"


def _shrunk(gray: np.ndarray, step: int) -> np.ndarray:
    """`gray` averaged over step x step blocks (the rows and columns past the last whole block
    dropped, so every shrunk pixel covers exactly its block)."""
    if step == 1:
        return gray
    h, w = (gray.shape[0] // step) * step, (gray.shape[1] // step) * step
    return cv2.resize(gray[:h, :w], (w // step, h // step), interpolation=cv2.INTER_AREA)


def _square_px(corners: np.ndarray, board: Board) -> float:
    """The smallest distance between neighbouring corners along a board row."""
    grid = corners.reshape(board.rows, board.cols, 2)
    return float(np.linalg.norm(np.diff(grid, axis=1), axis=2).min())


def _subpix_half_window(corners: np.ndarray, board: Board) -> int:
    # The search window must stay inside the corner's own four squares.
    return int(np.clip(0.4 * _square_px(corners, board), 2, 11))


def find_charuco(gray: np.ndarray, board: CharucoBoard) -> tuple[np.ndarray, np.ndarray] | None:
    """(corners (n, 1, 2) float32, ids (n,) int) of the ChArUco corners found, ids ascending;
    None when no corner is found. The detector refines the corners with cornerSubPix itself."""
    with _single_thread():
        corners, ids, _, _ = _charuco_detector(board).detectBoard(gray)
    if ids is None or len(ids) == 0:
        return None
    ids = ids.ravel().astype(int)
    order = np.argsort(ids, kind="stable")
    return corners[order].astype(np.float32), ids[order]


def charuco_square_px(corners: np.ndarray, ids: np.ndarray, board: CharucoBoard) -> float:
    """The smallest distance between corners that are neighbours along a board row (the nearest
    two corners when no two row neighbours were found)."""
    uv = corners.reshape(-1, 2)
    inner_x = board.inner[0]
    at = {int(k): i for i, k in enumerate(ids)}
    steps = [
        float(np.linalg.norm(uv[at[k + 1]] - uv[i]))
        for k, i in at.items()
        if k % inner_x != inner_x - 1 and k + 1 in at
    ]
    if steps:
        return min(steps)
    gaps = np.linalg.norm(uv[:, None] - uv[None], axis=2) + np.diag(np.full(len(uv), np.inf))
    return float(gaps.min()) if len(uv) > 1 else float("inf")


def charuco_problem(ids: np.ndarray | None, board: CharucoBoard) -> str | None:
    """Why these detected corners cannot calibrate (too few, or all on one line), or None."""
    count = 0 if ids is None else len(ids)
    if count < board.min_corners:
        return f"too few ChArUco corners ({count} found, at least {board.min_corners} needed)"
    points = board.object_points(ids)[:, :2].astype(float)
    if np.linalg.matrix_rank(points - points.mean(0), tol=1e-6 * board.square_mm) < 2:
        return f"ChArUco corners all on one line ({count} found)"
    return None


def edge_blur_px(gray: np.ndarray, corners: np.ndarray, board: Board) -> float:
    """Median over corners of the Gaussian sigma that explains contrast vs steepest gradient."""
    return _edge_blur(gray, corners, _square_px(corners, board))


def _edge_blur(gray: np.ndarray, corners: np.ndarray, square_px: float) -> float:
    half = max(2, int(round(0.35 * square_px)))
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
    objects: np.ndarray  # board coordinates (mm) of the corners, float32 (n, 3)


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
    charuco: CharucoBoard | None = None,
) -> dict[str, Any]:
    """Calibrate one camera from its chessboard views, or its ChArUco views when `charuco` is
    given (then `board` and `square_mm` are not used); see the module docstring for rejection.

    Raises CalibrationError (naming the folder) when no view shows the board or fewer than
    `min_views` views survive rejection."""
    paths = sorted(Path(p) for p in image_paths)
    source = _source_label(paths)
    if not paths:
        raise CalibrationError(f"{source}: no calibration images")
    if charuco is None:
        board = board or parse_board(DEFAULTS["board"])
        spec: Board | CharucoBoard = Board(int(board[0]), int(board[1]), float(square_mm))
    else:
        spec = charuco
    views, rejected, size = _detect_all(paths, spec, max_blur_px)
    if not views:
        raise CalibrationError(
            f"{source}: no {_board_label(spec)} found in any of {len(paths)} images"
        )
    _require(views, rejected, min_views, source)
    fit = _fit(views, size)
    while outliers := _outliers(fit["errors"], outlier_factor, outlier_floor_px):
        for i in sorted(outliers, reverse=True):
            limit = _outlier_limit(fit["errors"], outlier_factor, outlier_floor_px)
            reason = f"reprojection error {fit['errors'][i]:.3f} px > {limit:.3f} px"
            rejected.append({"view": views[i].name, "reason": reason})
            del views[i]
        _require(views, rejected, min_views, source)
        fit = _fit(views, size)
    name = camera if camera is not None else (paths[0].parent.name or "camera")
    return _result(name, size, spec, fit, views, rejected, paths)


def _board_label(board: Board | CharucoBoard) -> str:
    if isinstance(board, CharucoBoard):
        return f"{board.squares} ChArUco board ({board.dictionary})"
    return f"{board.cols}x{board.rows} chessboard"


def _source_label(paths: Sequence[Path]) -> str:
    """The folder the views came from (their common parent), for error messages."""
    parents = sorted({str(p.parent.resolve()) for p in paths})
    if not parents:
        return "(no images given)"
    return parents[0] if len(parents) == 1 else os.path.commonpath(parents)


def _detect_all(
    paths: Sequence[Path], board: Board | CharucoBoard, max_blur_px: float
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
        if here != size:
            reason = f"image size {here[0]}x{here[1]} differs from {size[0]}x{size[1]}"
            rejected.append({"view": path.name, "reason": reason})
            continue
        judge = _judge_charuco if isinstance(board, CharucoBoard) else _judge
        reason, view = judge(path.name, gray, board, max_blur_px)
        if reason:
            rejected.append({"view": path.name, "reason": reason})
        else:
            views.append(view)
    return views, rejected, size


def _blur_reason(blur: float, max_blur_px: float) -> str | None:
    return (
        f"blurred (edge blur {blur:.2f} px > {max_blur_px:.2f} px)" if blur > max_blur_px else None
    )


def _judge(name, gray, board: Board, max_blur_px) -> tuple[str | None, _View | None]:
    corners = find_corners(gray, board)
    if corners is None:
        return board_not_found(gray), None
    reason = _blur_reason(edge_blur_px(gray, corners, board), max_blur_px)
    return (reason, None) if reason else (None, _View(name, corners, board.object_points()))


def _judge_charuco(name, gray, board: CharucoBoard, max_blur_px) -> tuple[str | None, _View | None]:
    found = find_charuco(gray, board)
    if found is None:
        return "board not found", None
    corners, ids = found
    if reason := charuco_problem(ids, board):
        return reason, None
    blur = _edge_blur(gray, corners, charuco_square_px(corners, ids, board))
    if reason := _blur_reason(blur, max_blur_px):
        return reason, None
    return None, _View(name, corners, board.object_points(ids))


def _require(views: list[_View], rejected: list[dict], min_views: int, source: str) -> None:
    if len(views) >= min_views:
        return
    reasons = sorted({r["reason"].split(" (")[0] for r in rejected})
    raise CalibrationError(
        f"{source}: {len(views)} usable calibration views, at least {min_views} needed "
        f"({len(rejected)} rejected: {'; '.join(reasons) or 'none'})"
    )


def _fit(views: list[_View], size: tuple[int, int]) -> dict[str, Any]:
    objects = [v.objects for v in views]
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


UNCERTAINTY_NAMES = ("fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3")


def _uncertainty(std: np.ndarray) -> dict[str, float]:
    """One standard deviation of each intrinsic by name (px for fx..cy), as the fit gives it."""
    digits = [4] * 4 + [8] * 5
    return {
        name: round(float(s), d) for name, s, d in zip(UNCERTAINTY_NAMES, std, digits, strict=True)
    }


def _result(name, size, board, fit, views, rejected, paths) -> dict[str, Any]:
    order = {p.name: i for i, p in enumerate(paths)}
    result = {
        "camera": name,
        "image_size": [int(size[0]), int(size[1])],
        "K": _round(fit["K"], 4),
        "dist": _round(fit["dist"], 8),
        "rms": round(fit["rms"], 4),
        # one standard deviation of fx, fy, cx, cy and of the five coefficients, from the fit
        "std": {"fx_fy_cx_cy": _round(fit["std"][:4], 4), "dist": _round(fit["std"][4:9], 8)},
        "uncertainty": _uncertainty(fit["std"]),
        "per_view_errors": {v.name: round(e, 4) for v, e in zip(views, fit["errors"], strict=True)},
        "views_used": [v.name for v in views],
        "views_rejected": sorted(rejected, key=lambda r: order[r["view"]]),
        **board_description(board),
        "model": "opencv k1 k2 p1 p2 k3",
    }
    if isinstance(board, CharucoBoard):
        result["corners_per_view"] = {v.name: len(v.objects) for v in views}
    return result


def board_description(board: Board | CharucoBoard) -> dict[str, Any]:
    """How the board is recorded in calibration and stereo files."""
    if isinstance(board, Board):
        return {"board": f"{board.cols}x{board.rows}", "square_mm": board.square_mm}
    return {
        "board": "charuco",
        "squares": [board.squares_x, board.squares_y],
        "square_mm": board.square_mm,
        "marker_mm": board.marker_mm,
        "dictionary": board.dictionary,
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


def _cli_charuco(args: argparse.Namespace) -> CharucoBoard | None:
    if args.charuco is None:
        return None
    if args.marker is None:
        raise ValueError("--charuco needs --marker (the marker side, mm)")
    try:
        squares_x, squares_y = (int(n) for n in args.charuco.lower().split("x"))
    except ValueError:
        raise ValueError(f"--charuco {args.charuco!r}: expected XxY squares, e.g. 7x5") from None
    return CharucoBoard(
        squares_x, squares_y, args.square, args.marker, args.dictionary, args.min_corners
    )


def _run_cli(args: argparse.Namespace) -> int:
    try:
        result = calibrate_views(
            _expand_images(args.images),
            board=parse_board(args.board),
            square_mm=args.square,
            min_views=args.min_views,
            camera=args.camera,
            max_blur_px=args.max_blur,
            charuco=_cli_charuco(args),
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
    """Register `calibrate --board 9x6 --square S IMAGE... --out FILE [--min-views N]` and its
    ChArUco form `calibrate --charuco 7x5 --square 40 --marker 30 --dictionary D IMAGE...`."""
    cal = subparsers.add_parser(
        "calibrate", help="camera intrinsics from chessboard or ChArUco images"
    )
    cal.add_argument("images", nargs="+", type=Path, metavar="IMAGE", help="images or folders")
    board, views = DEFAULTS["board"], DEFAULTS["min_views"]
    cal.add_argument("--board", default=board, help=f"inner corners COLSxROWS (default {board})")
    cal.add_argument(
        "--charuco", metavar="XxY", help="a ChArUco board of X x Y squares instead of --board"
    )
    cal.add_argument("--marker", type=float, help="ChArUco marker side, mm")
    cal.add_argument(
        "--dictionary",
        default=DEFAULTS["dictionary"],
        help=f"ChArUco OpenCV dictionary (default {DEFAULTS['dictionary']})",
    )
    cal.add_argument(
        "--min-corners",
        type=int,
        default=DEFAULTS["min_corners"],
        help=f"ChArUco corners a view needs (default {DEFAULTS['min_corners']})",
    )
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


def charuco_board(section: dict[str, Any]) -> CharucoBoard | None:
    """The ChArUco board of config["calibration"], or None for a chessboard."""
    section = {**DEFAULTS, **section}
    if section["board"] != "charuco":
        return None
    try:
        squares_x, squares_y = (int(n) for n in section["squares"])
        return CharucoBoard(
            squares_x, squares_y, float(section["square_mm"]), float(section["marker_mm"]),
            str(section["dictionary"]), int(section["min_corners"]),
        )  # fmt: skip
    except KeyError as exc:
        raise ValueError(f"calibration: board charuco needs the key {exc.args[0]!r}") from None


def calibration_options(section: dict[str, Any]) -> dict[str, Any]:
    """calibrate_views keyword arguments from config["calibration"] (defaults for absent keys)."""
    section = {**DEFAULTS, **section}
    common = {
        "min_views": int(section["min_views"]),
        "max_blur_px": float(section["max_blur_px"]),
        "outlier_factor": float(section["outlier_factor"]),
        "outlier_floor_px": float(section["outlier_floor_px"]),
    }
    if (charuco := charuco_board(section)) is not None:
        return {"charuco": charuco, **common}
    board = {"board": parse_board(str(section["board"])), "square_mm": float(section["square_mm"])}
    return {**board, **common}
