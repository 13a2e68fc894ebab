"""Frame files: write simulated frames, read them, and stream a take's frames (listing them and
reading their headers: `vtukit.capture.framefiles`).

Reading (`iter_frames`) turns every supported input into 8-bit BGR for the threshold:
- PNG / JPEG through OpenCV (`cv2.imdecode` of the file's bytes, which also lets a truncated file
  be caught: a PNG must end with its IEND chunk, a JPEG with its EOI marker; a JPEG whose scan
  data is damaged - bytes flipped or zeroed in the middle - is caught by libjpeg's warning);
- 16-bit TIFF, EXR and DPX through OpenImageIO, read as float and scaled to 8 bits: integer
  formats map their full range to 0..255 (16-bit: value / 65535 * 255), float EXR is clipped to
  0..1 (scene-linear values above 1 saturate) and then multiplied by 255; RGB(A) becomes BGR,
  one channel is repeated three times;
- a take given as one video per camera (`<camera>.mp4|avi|mkv`) through `cv2.VideoCapture`.
Frames are decoded one at a time, so memory does not grow with the take's length.
"""

from __future__ import annotations

import os
import re
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO

import cv2
import numpy as np

from vtukit.capture.framefiles import IMAGE_SUFFIXES, VIDEO_SUFFIXES, FrameError, take_frames

EXTENSIONS = {"png": ".png", "jpg": ".jpg", "tiff16": ".tif"}
OPENCV_SUFFIXES = (".png", ".jpg", ".jpeg")
PNG_END = b"IEND\xaeB`\x82"
# Huffman coding alone after the "sub" filter: the size of OpenCV's default on a noisy sensor
# frame (deflate's string matching finds nothing in noise), ~1.2x faster (bench/bench_render.py).
PNG_PARAMS = [
    cv2.IMWRITE_PNG_COMPRESSION, 1,
    cv2.IMWRITE_PNG_STRATEGY, cv2.IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY,
    cv2.IMWRITE_PNG_FILTER, cv2.IMWRITE_PNG_FILTER_SUB,
]  # fmt: skip
JPEG_END = b"\xff\xd9"
# JPEG colour resolution: 4:2:0 (OpenCV's default) blurs the markers' hue edges by a pixel; on
# the demo data the side cameras' centroids lose ~0.3 px against 4:4:4 (bench/bench_track.py).
JPEG_CHROMA = {
    "420": cv2.IMWRITE_JPEG_SAMPLING_FACTOR_420,
    "444": cv2.IMWRITE_JPEG_SAMPLING_FACTOR_444,
}

Frame = tuple[int, str, "np.ndarray | None", "str | None"]


def write_frame(
    path: Path, image: np.ndarray, fmt: str, jpeg_quality: int = 95, jpeg_chroma: str = "420"
) -> Path:
    """Write a float BGR image in [0, 1]; `path` is given without a suffix. Returns the file."""
    path = Path(path).with_suffix(EXTENSIONS[fmt])
    clipped = np.clip(image, 0.0, 1.0)
    if fmt == "tiff16":
        _write_tiff16(path, clipped)
        return path
    if clipped.dtype == np.float32:  # the same bytes as below, in one pass
        eight_bit = cv2.convertScaleAbs(clipped, alpha=255.0)
    else:
        eight_bit = np.round(clipped * 255.0).astype(np.uint8)
    params = PNG_PARAMS
    if fmt == "jpg":
        chroma = JPEG_CHROMA[jpeg_chroma]
        params = [cv2.IMWRITE_JPEG_QUALITY, jpeg_quality, cv2.IMWRITE_JPEG_SAMPLING_FACTOR, chroma]
    if not cv2.imwrite(str(path), eight_bit, params):
        raise OSError(f"{path}: could not write frame")
    return path


def _write_tiff16(path: Path, image: np.ndarray) -> None:
    import OpenImageIO as oiio

    rgb = np.ascontiguousarray(image[..., ::-1])
    pixels = np.round(rgb * 65535.0).astype(np.uint16)
    spec = oiio.ImageSpec(pixels.shape[1], pixels.shape[0], 3, oiio.UINT16)
    spec.attribute("compression", "zip")
    out = oiio.ImageOutput.create(str(path))
    if out is None or not out.open(str(path), spec):
        raise OSError(f"{path}: could not write frame ({oiio.geterror()})")
    ok = out.write_image(pixels)
    out.close()
    if not ok:
        raise OSError(f"{path}: could not write frame ({oiio.geterror()})")


def iter_frames(source: Path, listed: list[Path] | None = None) -> Iterator[Frame]:
    """Stream (index, name, bgr uint8 or None, error or None) from a frame folder or a video.
    `listed`: the folder's take_frames, when the caller has them already (not listed again).

    A frame that cannot be read yields None and an error message instead of raising."""
    source = Path(source)
    if source.is_dir():
        yield from _iter_folder(source, listed)
    elif source.suffix.lower() in VIDEO_SUFFIXES and source.is_file():
        yield from _iter_video(source)
    else:
        raise FileNotFoundError(
            f"{source}: not a frame folder or a video ({', '.join(VIDEO_SUFFIXES)})"
        )


def _iter_folder(folder: Path, listed: list[Path] | None) -> Iterator[Frame]:
    for index, path in enumerate(take_frames(folder) if listed is None else listed):
        try:
            yield index, path.stem, read_frame(path), None
        except FrameError as exc:
            yield index, path.stem, None, f"frame {index}: {exc}"


def _iter_video(video: Path) -> Iterator[Frame]:
    capture = cv2.VideoCapture(str(video))
    if not capture.isOpened():
        raise FrameError(f"{video}: cannot open the video")
    try:
        index = 0
        while True:
            ok, image = capture.read()
            if not ok:
                break
            yield index, f"{index:06d}", _to_bgr8(image), None
            index += 1
    finally:
        capture.release()


def read_frame(path: Path) -> np.ndarray:
    """One frame file as 8-bit BGR; FrameError when it is unreadable or truncated."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in OPENCV_SUFFIXES:
        return _read_opencv(path, suffix)
    if suffix in IMAGE_SUFFIXES:
        return _read_oiio(path)
    raise FrameError(f"{path}: unsupported frame format {suffix!r}")


def _read_opencv(path: Path, suffix: str) -> np.ndarray:
    try:
        data = np.frombuffer(path.read_bytes(), dtype=np.uint8)
    except OSError as exc:
        raise FrameError(f"{path}: {exc.strerror or exc}") from exc
    _check_complete(path, suffix, data)
    if suffix == ".png":
        image = cv2.imdecode(data, cv2.IMREAD_COLOR)
    else:
        with _stderr_text() as warning:
            image = cv2.imdecode(data, cv2.IMREAD_COLOR)
        _check_jpeg_warning(path, warning[0])
    if image is None:
        raise FrameError(f"{path}: cannot decode the image")
    return image


# libjpeg decodes a damaged scan anyway (the rest of the image grey or shifted: markers "seen"
# tens of pixels off) and says so only on stderr, which cv2.imdecode does not return. Junk
# between the complete scan and the end marker (0xd9), which some webcams write, loses nothing.
_JPEG_DAMAGED = re.compile(r"Corrupt JPEG data|Premature end|Huffman", re.I)
_JPEG_HARMLESS = re.compile(r"Corrupt JPEG data: \d+ extraneous bytes before marker 0xd9", re.I)


def _check_jpeg_warning(path: Path, warning: str) -> None:
    lines = [line for line in warning.splitlines() if line.strip()]
    damaged = [line for line in lines if _JPEG_DAMAGED.search(line)]
    if any(not _JPEG_HARMLESS.search(line) for line in damaged):
        raise FrameError(f"{path}: damaged JPEG data ({'; '.join(damaged)})")
    if lines:  # libjpeg's other warnings, passed on as it printed them
        os.write(2, warning.encode())


@contextmanager
def _stderr_text() -> Iterator[list[str]]:
    """What C code writes on file descriptor 2 inside the block (libjpeg's warnings), as
    [text] once the block ends; fd 2 is restored."""
    sys.stderr.flush()
    captured: list[str] = [""]
    try:
        saved = os.dup(2)
    except OSError:  # no fd 2 (a daemon's): nothing to capture, libjpeg's warnings are lost
        yield captured
        return
    sink = _stderr_sink()
    try:
        os.dup2(sink, 2)
        try:
            yield captured
        finally:
            os.dup2(saved, 2)
    finally:
        os.close(saved)
    if os.lseek(sink, 0, os.SEEK_END):  # rarely: most frames print nothing
        os.lseek(sink, 0, os.SEEK_SET)
        captured[0] = os.read(sink, 1 << 20).decode("utf-8", "replace")
        os.ftruncate(sink, 0)
        os.lseek(sink, 0, os.SEEK_SET)


_SINK: dict[int, IO[bytes]] = {}  # process id -> its temporary file (a forked child makes its own)


def _stderr_sink() -> int:
    """The file descriptor of this process's one temporary file for _stderr_text: making a
    file per frame cost ~40-130 us, reusing one ~10."""
    pid = os.getpid()
    if pid not in _SINK:
        _SINK.clear()
        _SINK[pid] = tempfile.TemporaryFile()  # noqa: SIM115 - open for the process's life
    return _SINK[pid].fileno()


def _check_complete(path: Path, suffix: str, data: np.ndarray) -> None:
    """libjpeg pads a cut-off JPEG with grey instead of failing, so check the end marker."""
    tail = data[-16:].tobytes()
    if suffix == ".png" and not tail.endswith(PNG_END):
        raise FrameError(f"{path}: truncated PNG (no IEND chunk at the end)")
    if suffix in (".jpg", ".jpeg") and JPEG_END not in tail:
        raise FrameError(f"{path}: truncated JPEG (no end-of-image marker)")


def _read_oiio(path: Path) -> np.ndarray:
    import OpenImageIO as oiio

    image = oiio.ImageInput.open(str(path))
    if image is None:
        raise FrameError(f"{path}: cannot open ({oiio.geterror().strip()})")
    try:
        pixels = image.read_image(oiio.FLOAT)
        error = image.geterror() if pixels is None or image.has_error else ""
    finally:
        image.close()
    if pixels is None or error:
        raise FrameError(f"{path}: cannot read ({error.strip() or 'no pixels'})")
    return _float_to_bgr8(np.asarray(pixels, dtype=np.float32))


def _float_to_bgr8(pixels: np.ndarray) -> np.ndarray:
    """Float pixels (H, W[, C]), RGB order, in 0..1 -> 8-bit BGR; values outside are clipped."""
    if pixels.ndim == 2:
        pixels = pixels[..., None]
    scaled = np.clip(pixels, 0.0, 1.0) * 255.0 + 0.5
    eight_bit = scaled.astype(np.uint8)
    channels = eight_bit.shape[2]
    if channels == 1:
        return cv2.cvtColor(eight_bit, cv2.COLOR_GRAY2BGR)
    return np.ascontiguousarray(eight_bit[..., 2::-1])


def _to_bgr8(image: np.ndarray) -> np.ndarray:
    if image.ndim == 2:
        return cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
    if image.dtype != np.uint8:
        return (image.astype(np.float32) * (255.0 / np.iinfo(image.dtype).max) + 0.5).astype(
            np.uint8
        )
    return image
