"""Frame files without decoding them: which files are a camera's frames and in what order, a
camera's source in a take, image sizes from headers, a video's metadata, the views two
calibration folders share.

Nothing here imports OpenCV at module level: the workflow imports this at DAG time in every
Snakemake process (a cluster job re-reads the Snakefile), where OpenCV costs ~0.14 s and ~19 MB
(`vtukit.capture.frames` decodes).
"""

from __future__ import annotations

import os
import re
from collections import Counter
from pathlib import Path

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".exr", ".dpx")
VIDEO_SUFFIXES = (".mp4", ".avi", ".mkv")


class FrameError(Exception):
    """An unreadable or truncated frame; the message names the file (and the frame index)."""


def natural_key(name: str) -> tuple:
    """Sort key reading digit runs as numbers: frame_2 before frame_10."""
    parts = re.split(r"(\d+)", name)
    return (*(int(p) if i % 2 else p for i, p in enumerate(parts)), name)


def is_hidden(path: Path) -> bool:
    """Dotfiles: macOS `._frame_0001.png` resource forks, `.DS_Store`, editors' temporaries."""
    return path.name.startswith(".")


def list_frames(folder: Path) -> list[Path]:
    """A folder's image files (hidden files left out) in natural order (frame_2 before
    frame_10); see `take_frames` for the checks a take's frames get on top."""
    with os.scandir(folder) as entries:  # the entries know whether they are files: no stat
        files = [Path(entry.path) for entry in entries if entry.is_file()]
    images = [p for p in files if p.suffix.lower() in IMAGE_SUFFIXES and not is_hidden(p)]
    return sorted(images, key=lambda p: natural_key(p.name))


def take_frames(folder: Path) -> list[Path]:
    """A camera's frames of a take in natural order; FrameError when the names do not give
    one order (mixed name patterns, the same number twice, padded and unpadded numbers)."""
    frames = list_frames(folder)
    problem = numbering_problem([p.stem for p in frames])
    if problem:
        raise FrameError(f"{folder}: {problem}")
    return frames


_DIGITS = re.compile(r"(\d+)")
RENAME = "rename the frames to one zero-padded pattern"


def numbering_problem(stems: list[str]) -> str | None:
    """Why these frame names do not give one frame order, or skip a frame, and what to do
    (None when they are fine)."""
    problem = _order_problem(stems)
    return f"{problem}; {RENAME}" if problem else _gap_problem(stems)


def frame_numbers(stems: list[str]) -> list[tuple[str, str | None]]:
    """(pattern, digits) per name: the frame number is the first digit run that differs
    between the names when they share one shape (`0001_cam2`, `frame7_2026`: the order
    natural_key sorts by), else the last; the pattern is the name with it as "#"."""
    splits = [_DIGITS.split(s) for s in stems]
    run = -2  # the last digit run of a split, whose last part is text
    if len({len(parts) for parts in splits}) == 1:
        varying = [i for i in range(1, len(splits[0]), 2) if len({p[i] for p in splits}) > 1]
        run = varying[0] if varying else run
    numbered = []
    for parts in splits:
        if len(parts) < 3:
            numbered.append(("".join(parts), None))
            continue
        digits, parts = parts[run], list(parts)
        parts[run] = "#"
        numbered.append(("".join(parts), digits))
    return numbered


def _order_problem(stems: list[str]) -> str | None:
    if len(stems) < 2:
        return None
    numbered = frame_numbers(stems)
    digits = [d for _, d in numbered]
    if None in digits:
        unnumbered = stems[digits.index(None)]
        return f"frame name {unnumbered!r} carries no frame number"
    patterns = sorted({pattern for pattern, _ in numbered})
    if len(patterns) > 1:
        return f"frame names follow {len(patterns)} patterns ({', '.join(patterns[:3])})"
    by_value: dict[int, list[str]] = {}
    for stem, d in zip(stems, digits, strict=True):
        by_value.setdefault(int(d), []).append(stem)
    twice = next((names for names in by_value.values() if len(names) > 1), None)
    if twice:
        return f"frames {' and '.join(twice)} carry the same number"
    padded = sorted((d for d in digits if len(d) > 1 and d.startswith("0")), key=len)
    width = len(padded[-1]) if padded else 0
    short = [d for d in digits if d not in padded and len(d) < width]
    if len({len(d) for d in padded}) > 1 or short:
        example, other = padded[0], short[0] if short else padded[-1]
        return f"mixed-width frame numbers ({example!r} and {other!r})"
    return None


def _gap_problem(stems: list[str]) -> str | None:
    """A frame counter that skips a number (stems in one pattern, numbered 1 apart but here):
    frames are timed by their order, so every frame after a dropped one would be a frame early.
    Names that are not a counter (timestamps: 16, 17, 17 ms apart) are left as they are."""
    numbered = sorted((int(d), s) for s, (_, d) in zip(stems, frame_numbers(stems), strict=True))
    steps = [b[0] - a[0] for a, b in zip(numbered[:-1], numbered[1:], strict=True)]
    if len(steps) < 2 or Counter(steps).most_common(1)[0][0] != 1 or max(steps) == 1:
        return None
    k = next(i for i, step in enumerate(steps) if step > 1)
    (a, name_a), (b, name_b) = numbered[k], numbered[k + 1]
    return (
        f"frame numbers jump from {a} to {b} ({name_a}, {name_b}): a dropped frame? Frames are "
        "timed by their order, so the frames after it would be early against the alignment and "
        "the other cameras; restore the missing frame(s), or renumber the files if none is missing"
    )


def camera_source(take_dir: Path, camera: str) -> Path:
    """A camera's frames in a take: its folder of frames, else its video file."""
    take_dir = Path(take_dir)
    folder = take_dir / camera
    if folder.is_dir():
        return folder
    for suffix in VIDEO_SUFFIXES:
        video = take_dir / f"{camera}{suffix}"
        if video.is_file():
            return video
    tried = ", ".join(f"{camera}{s}" for s in VIDEO_SUFFIXES)
    raise FileNotFoundError(f"{folder}: no frame folder for camera {camera!r} (nor {tried})")


def image_size(path: Path) -> tuple[int, int]:
    """(width, height) of an image file from its header (PNG, JPEG; others through
    OpenImageIO), without decoding the pixels; FrameError when the header cannot be read."""
    path = Path(path)
    suffix = path.suffix.lower()
    try:
        with path.open("rb") as handle:
            head = handle.read(65536)
    except OSError as exc:
        raise FrameError(f"{path}: {exc.strerror or exc}") from exc
    if suffix == ".png":
        if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
            raise FrameError(f"{path}: not a PNG file")
        return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    if suffix in (".jpg", ".jpeg"):
        return _jpeg_size(path, head)
    return _oiio_size(path)


def _jpeg_size(path: Path, head: bytes) -> tuple[int, int]:
    """Walk the JPEG markers to the first start-of-frame (SOF0-SOF15 but DHT, JPG, DAC)."""
    at = 2
    while head[:2] == b"\xff\xd8" and at + 9 < len(head):
        if head[at] != 0xFF:
            break
        marker = head[at + 1]
        length = int.from_bytes(head[at + 2 : at + 4], "big")
        if 0xC0 <= marker <= 0xCF and marker not in (0xC4, 0xC8, 0xCC):
            height = int.from_bytes(head[at + 5 : at + 7], "big")
            return int.from_bytes(head[at + 7 : at + 9], "big"), height
        at += 2 + length
    from vtukit.capture.frames import read_frame

    image = read_frame(path)  # a frame header past the first 64 KiB, or a damaged one
    return image.shape[1], image.shape[0]


def _oiio_size(path: Path) -> tuple[int, int]:
    import OpenImageIO as oiio

    image = oiio.ImageInput.open(str(path))
    if image is None:
        raise FrameError(f"{path}: cannot open ({oiio.geterror().strip()})")
    try:
        return image.spec().width, image.spec().height
    finally:
        image.close()


def video_info(video: Path) -> tuple[int, float, tuple[int, int]]:
    """(frame count, frame rate, (width, height)) from a video's metadata."""
    import cv2

    capture = cv2.VideoCapture(str(video))
    if not capture.isOpened():
        raise FrameError(f"{video}: cannot open the video")
    try:
        count = int(capture.get(cv2.CAP_PROP_FRAME_COUNT))
        fps = float(capture.get(cv2.CAP_PROP_FPS))
        size = (
            int(capture.get(cv2.CAP_PROP_FRAME_WIDTH)),
            int(capture.get(cv2.CAP_PROP_FRAME_HEIGHT)),
        )
    finally:
        capture.release()
    return count, fps, size


def paired_views(folder_a: Path, folder_b: Path) -> tuple[list[str], list[str]]:
    """(views in both folders, views in only one) by file stem."""
    stems_a = {p.stem: p for p in list_frames(folder_a)} if folder_a.is_dir() else {}
    stems_b = {p.stem: p for p in list_frames(folder_b)} if folder_b.is_dir() else {}
    return sorted(stems_a.keys() & stems_b.keys()), sorted(stems_a.keys() ^ stems_b.keys())
