"""Undistortion and HSV thresholds (thesis 4.2.2-4.2.3), plus compact storage of the masks.

Hue is on OpenCV's scale, H 0-180 (degrees / 2), S and V 0-255. The thesis's hue range (low 89,
high 155-170) is on that same scale. A range whose low hue is above its high hue wraps through
red (H 180 == H 0).

The threshold runs on the raw (distorted) image and only the blob centroids are undistorted
(`Undistorter.points`): exact for the centroids and far cheaper than remapping every frame.
`Undistorter.image` remaps a mask or an image for the stored masks and the QC views.
"""

from __future__ import annotations

import os
import re
import tempfile
import zipfile
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from vtukit.capture.hsvrange import HsvRange
from vtukit.core.fsutil import atomic_file, current_umask

OPEN_KERNEL = cv2.getStructuringElement(cv2.MORPH_RECT, (3, 3))
# undistortPoints' default stops after 5 iterations, which leaves up to ~0.1 px with the
# distortion of a wide lens near the corners; 50 iterations converge to 1e-10.
UNDISTORT_CRITERIA = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 50, 1e-10)

Roi = tuple[int, int, int, int]  # x0, y0, x1, y1 (exclusive), pixels


@dataclass
class Undistorter:
    """Undistortion of one camera (K, dist, size = (width, height)), new camera matrix = K."""

    K: np.ndarray
    dist: np.ndarray
    size: tuple[int, int]
    map1: np.ndarray = field(init=False, repr=False)
    map2: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.K = np.asarray(self.K, dtype=np.float64).reshape(3, 3)
        self.dist = np.asarray(self.dist, dtype=np.float64).ravel()
        self.size = (int(self.size[0]), int(self.size[1]))
        self.map1, self.map2 = cv2.initUndistortRectifyMap(
            self.K, self.dist, None, self.K, self.size, cv2.CV_16SC2
        )

    @classmethod
    def from_dict(cls, data: dict) -> Undistorter:
        """From a calibration or truth record with K, dist and size."""
        return cls(np.array(data["K"]), np.array(data["dist"]), tuple(data["size"]))

    def points(self, uv_raw: np.ndarray) -> np.ndarray:
        """(m, 2) raw (distorted) pixels -> pixels of the undistorted image (new matrix K)."""
        uv = np.asarray(uv_raw, dtype=np.float64).reshape(-1, 1, 2)
        if len(uv) == 0:
            return np.empty((0, 2))
        out = cv2.undistortPointsIter(uv, self.K, self.dist, None, self.K, UNDISTORT_CRITERIA)
        return out.reshape(-1, 2)

    def image(self, img: np.ndarray, nearest: bool = False) -> np.ndarray:
        """The undistorted image (new matrix K); nearest=True keeps a mask binary."""
        interpolation = cv2.INTER_NEAREST if nearest else cv2.INTER_LINEAR
        return cv2.remap(img, self.map1, self.map2, interpolation)


def threshold(
    bgr: np.ndarray, hsv: HsvRange, open_px: int = 1, roi: Roi | None = None
) -> np.ndarray:
    """Mask (uint8 0/255, the image's size) of the pixels inside the HSV range; pixels outside
    `roi` are 0. A 3x3 morphological open, `open_px` times, removes single-pixel speckle."""
    h, w = bgr.shape[:2]
    x0, y0, x1, y1 = clip_roi(roi, w, h)
    mask = np.zeros((h, w), np.uint8)
    if x1 <= x0 or y1 <= y0:
        return mask
    patch = hsv_patch_mask(bgr[y0:y1, x0:x1], hsv)
    if open_px > 0:
        patch = cv2.morphologyEx(patch, cv2.MORPH_OPEN, OPEN_KERNEL, iterations=open_px)
    mask[y0:y1, x0:x1] = patch
    return mask


def hsv_patch_mask(bgr: np.ndarray, hsv: HsvRange) -> np.ndarray:
    """inRange of the whole patch (no open), 0/255."""
    image = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV)
    if hsv.wraps:
        upper = cv2.inRange(image, hsv.low, (180, *hsv.high[1:]))
        lower = cv2.inRange(image, (0, *hsv.low[1:]), hsv.high)
        patch = cv2.bitwise_or(upper, lower)
    else:
        patch = cv2.inRange(image, hsv.low, hsv.high)
    return patch


def clip_roi(roi: Roi | None, width: int, height: int) -> Roi:
    if roi is None:
        return 0, 0, width, height
    x0, y0, x1, y1 = (int(v) for v in roi)
    return max(x0, 0), max(y0, 0), min(x1, width), min(y1, height)


# ----------------------------------------------------------------------------- mask storage


def parse_mask_mode(mode: str) -> int:
    """ "all" -> 1, "every:N" -> N, "none" -> 0 (keep every Nth frame; 0 keeps none)."""
    mode = str(mode).strip()
    if mode == "all":
        return 1
    if mode == "none":
        return 0
    match = re.fullmatch(r"every:([1-9][0-9]*)", mode)
    if not match:
        raise ValueError(f"mask mode must be 'all', 'every:N' or 'none', got {mode!r}")
    return int(match.group(1))


class MaskWriter:
    """A take's masks for one camera in one .npz (a zip of .npy members): each kept frame is
    member "frame_<index>", its mask bit-packed (np.packbits, 1 bit a pixel) and deflated;
    member "shape" is (height, width). Frames are streamed to a temporary sibling file, so memory
    does not grow with the take, and renamed into place by close(). Mode "none" writes nothing."""

    def __init__(self, path: Path, mode: str = "every:10") -> None:
        self.path = Path(path).with_suffix(".npz")
        self.every = parse_mask_mode(mode)
        self._shape: tuple[int, int] | None = None
        self._tmp: Path | None = None
        self._zip: zipfile.ZipFile | None = None

    def wants(self, index: int) -> bool:
        return self.every > 0 and index % self.every == 0

    def add(self, index: int, mask: np.ndarray) -> None:
        """Keep frame `index`'s mask if the mode samples it (other frames are ignored)."""
        if not self.wants(index):
            return
        if self._shape is None:
            self._shape = (int(mask.shape[0]), int(mask.shape[1]))
        elif mask.shape[:2] != self._shape:
            raise ValueError(f"{self.path}: frame {index} mask is {mask.shape}, not {self._shape}")
        self._member(f"frame_{int(index):06d}", np.packbits(mask > 0, axis=None))

    def _member(self, name: str, array: np.ndarray) -> None:
        if self._zip is None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(
                prefix=f".{self.path.name}.", suffix=".partial", dir=self.path.parent
            )
            os.fchmod(fd, 0o666 & ~current_umask())  # mkstemp's 0600 would ignore the umask
            os.close(fd)
            self._tmp = Path(tmp)
            self._zip = zipfile.ZipFile(self._tmp, "w", compression=zipfile.ZIP_DEFLATED)
        with self._zip.open(f"{name}.npy", "w") as handle:
            np.lib.format.write_array(handle, np.ascontiguousarray(array))

    def close(self) -> Path | None:
        """Finish the file and rename it into place; None when the mode keeps no frame."""
        if self.every == 0:
            return None
        self._member("shape", np.array(self._shape or (0, 0), np.int64))
        assert self._zip is not None and self._tmp is not None
        self._zip.close()
        os.replace(self._tmp, self.path)
        self._zip = None
        return self.path

    def abort(self) -> None:
        """Drop what was written (a failed job leaves no partial file)."""
        if self._zip is not None:
            self._zip.close()
        if self._tmp is not None:
            self._tmp.unlink(missing_ok=True)
        self._zip = self._tmp = None

    def __enter__(self) -> MaskWriter:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
        else:
            self.abort()


def read_masks(path: Path) -> Iterator[tuple[int, np.ndarray]]:
    """(frame index, mask uint8 0/255) of every frame a MaskWriter file holds, in frame order."""
    with np.load(Path(path)) as data:
        height, width = (int(v) for v in data["shape"])
        for name in sorted(k for k in data.files if k.startswith("frame_")):
            bits = np.unpackbits(data[name], count=height * width)
            yield int(name.removeprefix("frame_")), bits.reshape(height, width) * np.uint8(255)


def mask_images(path: Path, out_dir: Path, undistorter: Undistorter | None = None) -> list[Path]:
    """Write the stored masks as viewable PNGs (<out_dir>/<frame>.png); with an undistorter,
    as masks of the undistorted image. Returns the files written."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for index, mask in read_masks(path):
        if undistorter is not None:
            mask = undistorter.image(mask, nearest=True)
        target = out_dir / f"{int(index):06d}.png"
        ok, encoded = cv2.imencode(".png", mask, [cv2.IMWRITE_PNG_BILEVEL, 1])
        if not ok:
            raise OSError(f"{target}: could not encode mask")
        with atomic_file(target, "wb") as handle:
            handle.write(encoded.tobytes())
        written.append(target)
    return written
