"""`vtu hsv TAKE_DIR --camera CAMERA`: a suggested marker threshold from a take's frames, and a
picture of the mask it gives (the thesis tuned the HSV range per participant by hand).

The markers are the saturated pixels of a wide blue hue window: Otsu's threshold on the
saturation of the window's pixels splits them from grey background and skin, small specks are
dropped (the blob stage's open and min_area), and the range is the markers' 1st-99th
percentiles of H, S and V widened by a margin (H up to the window's edges, S and V to 255).
The suggestion is checked by counting blobs with the blob stage's own chain in each sampled
frame, against the layout's markers for the camera and the config's current range.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from vtukit.capture.blobs import BlobParams, process_frame
from vtukit.capture.framefiles import camera_source
from vtukit.capture.frames import iter_frames
from vtukit.capture.qc import write_png
from vtukit.capture.threshold import OPEN_KERNEL, HsvRange
from vtukit.capture.tracker import camera_template
from vtukit.core.config import ConfigError, camera_role, resolve
from vtukit.core.layout import load_layout

HUE_WINDOW = (80, 150)  # OpenCV hue (0-180): cyan through violet, the markers' blue inside
MARGIN = (4, 30, 30)  # widening of the percentiles, H S V


@dataclass(frozen=True)
class Suggestion:
    hsv: HsvRange
    frames: list[int]  # the sampled frame indices
    blobs: list[int]  # per sampled frame, with the suggested range
    current: list[int]  # per sampled frame, with the config's range
    expected: int  # markers the layout's camera template holds


def sample_frames(source: Path, count: int) -> list[tuple[int, np.ndarray]]:
    """The neutral frame and up to count - 1 more, spread over the take (readable ones)."""
    frames = [(i, bgr) for i, _, bgr, _ in iter_frames(source) if bgr is not None]
    if not frames:
        raise FileNotFoundError(f"{source}: no readable frame")
    picks = np.unique(np.linspace(0, len(frames) - 1, max(count, 1)).round().astype(int))
    return [frames[k] for k in picks]


def marker_pixels(bgr: np.ndarray, min_area: float) -> np.ndarray:
    """HSV values (n, 3) of the pixels taken for markers in one frame."""
    hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV)
    window = (hsv[..., 0] >= HUE_WINDOW[0]) & (hsv[..., 0] <= HUE_WINDOW[1])
    saturation = hsv[..., 1][window]
    if saturation.size < 2:
        return np.empty((0, 3), np.uint8)
    level, _ = cv2.threshold(saturation.reshape(-1, 1), 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    mask = (window & (hsv[..., 1] > level)).astype(np.uint8) * 255
    mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, OPEN_KERNEL)
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    big = np.flatnonzero(stats[:, cv2.CC_STAT_AREA] >= max(min_area, 1))
    keep = np.isin(labels, big[big > 0])
    return hsv[keep]


def suggest_range(pixels: np.ndarray) -> HsvRange:
    if len(pixels) == 0:
        raise ValueError(f"no saturated pixel of hue {HUE_WINDOW[0]}-{HUE_WINDOW[1]}: no marker?")
    low = np.percentile(pixels, 1, axis=0) - MARGIN
    high = np.percentile(pixels, 99, axis=0) + MARGIN
    low_h, high_h = max(int(low[0]), HUE_WINDOW[0]), min(int(np.ceil(high[0])), HUE_WINDOW[1] + 10)
    return HsvRange(
        (low_h, int(np.clip(low[1], 0, 255)), int(np.clip(low[2], 0, 255))),
        (min(high_h, 180), 255, 255),
    )


def suggest_hsv(
    take_dir: Path, camera: str, config: dict, current: HsvRange, samples: int = 5
) -> tuple[Suggestion, list[tuple[int, np.ndarray]]]:
    params = BlobParams.from_config(config)
    frames = sample_frames(camera_source(Path(take_dir), camera), samples)
    pixels = np.concatenate([marker_pixels(bgr, params.min_area) for _, bgr in frames])
    hsv = suggest_range(pixels)
    layout = load_layout(resolve(config["layout"]))
    role = _role(config, camera)
    expected = camera_template(layout, role).k if role in layout.camera_sees else 0
    suggestion = Suggestion(
        hsv,
        [i for i, _ in frames],
        [len(process_frame(bgr, hsv, None, params)) for _, bgr in frames],
        [len(process_frame(bgr, current, None, params)) for _, bgr in frames],
        expected,
    )
    return suggestion, frames


def _role(config: dict, camera: str) -> str:
    """The role of camera folder `camera` (config cameras: cam1 may be the front camera)."""
    try:
        return camera_role(config, camera)
    except ConfigError:  # a folder the config does not list: its name
        return camera


def mask_picture(bgr: np.ndarray, hsv: HsvRange, params: BlobParams) -> np.ndarray:
    """The frame with the mask painted magenta and each blob's centroid, beside the mask."""
    blobs = process_frame(bgr, hsv, None, params)
    painted = bgr.copy()
    painted[blobs.mask > 0] = (255, 0, 255)
    for x, y in blobs.centroids:
        cv2.drawMarker(painted, (round(x), round(y)), (0, 255, 0), cv2.MARKER_CROSS, 7, 1)
    mask = cv2.cvtColor(blobs.mask, cv2.COLOR_GRAY2BGR)
    picture = np.hstack([painted, mask])
    label = f"{len(blobs)} blobs  H {hsv.low[0]}-{hsv.high[0]} S>={hsv.low[1]} V>={hsv.low[2]}"
    cv2.putText(picture, label, (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 255, 255), 1)
    return picture


def write_mask_picture(path: Path, bgr: np.ndarray, hsv: HsvRange, config: dict) -> Path:
    write_png(Path(path), mask_picture(bgr, hsv, BlobParams.from_config(config)))
    return Path(path)


def report(camera: str, suggestion: Suggestion) -> str:
    low, high = list(suggestion.hsv.low), list(suggestion.hsv.high)
    counts = ", ".join(
        f"frame {f}: {n} (now {c})"
        for f, n, c in zip(suggestion.frames, suggestion.blobs, suggestion.current, strict=True)
    )
    return (
        f"hsv: {{low: {low}, high: {high}}}   # suggested for camera {camera}\n"
        f"# blobs with it (with the config's range): {counts}; the layout's {camera} camera "
        f"sees {suggestion.expected} markers (side cameras: fewer blobs, merged markers)"
    )
