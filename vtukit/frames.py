"""Frame files: write simulated frames (PNG, JPEG, 16-bit TIFF) and list a camera's frames."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

EXTENSIONS = {"png": ".png", "jpg": ".jpg", "tiff16": ".tif"}
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".exr", ".dpx")


def write_frame(path: Path, image: np.ndarray, fmt: str, jpeg_quality: int = 95) -> Path:
    """Write a float BGR image in [0, 1]; `path` is given without a suffix. Returns the file."""
    path = Path(path).with_suffix(EXTENSIONS[fmt])
    clipped = np.clip(image, 0.0, 1.0)
    if fmt == "tiff16":
        _write_tiff16(path, clipped)
        return path
    eight_bit = np.round(clipped * 255.0).astype(np.uint8)
    params = [cv2.IMWRITE_JPEG_QUALITY, jpeg_quality] if fmt == "jpg" else []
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


def list_frames(folder: Path) -> list[Path]:
    """A camera's frame files in file-name order."""
    return sorted(p for p in Path(folder).iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
