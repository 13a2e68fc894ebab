"""QC of the tracking: colour-labelled overlays (thesis Figures 4.9-4.11), contact sheets and
the per-take summary.

Colours follow the thesis: "the colour spectrum from red to violet, followed by white and then
black, where red is the first marker label and black is the last". Seen markers are filled
discs, filled (interpolated) ones rings, missing ones a cross at the tracker's estimate.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import cv2
import numpy as np

from vtukit.capture.tracks import FILLED, MISSING, SEEN, FrameResult
from vtukit.core.fsutil import atomic_file, write_yaml

VIOLET_HUE = 140  # OpenCV hue (0-180) of violet; 0 is red


def marker_colours(ids: tuple[int, ...] | list[int]) -> dict[int, tuple[int, int, int]]:
    """BGR per marker id: red..violet for all but the last two, then white, then black."""
    ids = list(ids)
    spectrum = max(len(ids) - 2, 0)
    colours: dict[int, tuple[int, int, int]] = {}
    for n, marker in enumerate(ids[:spectrum]):
        hue = round(VIOLET_HUE * n / max(spectrum - 1, 1))
        bgr = cv2.cvtColor(np.uint8([[[hue, 255, 255]]]), cv2.COLOR_HSV2BGR)[0, 0]
        colours[marker] = tuple(int(c) for c in bgr)
    for marker, colour in zip(
        ids[spectrum:], [(255, 255, 255), (0, 0, 0)][-(len(ids) - spectrum) :], strict=False
    ):
        colours[marker] = colour
    return colours


def draw_overlay(
    image: np.ndarray,
    result: FrameResult,
    ids: tuple[int, ...],
    all_ids: tuple[int, ...] | None = None,
    radius: int = 4,
) -> np.ndarray:
    """A copy of the (undistorted) image with the camera's markers `ids` drawn and labelled;
    colours come from the whole layout's ids (`all_ids`) so a marker has one colour everywhere."""
    out = image.copy()
    colours = marker_colours(all_ids or ids)
    for m, marker in enumerate(ids):
        status = result.status[m]
        point = result.uv[m] if status != MISSING else result.estimate[m]
        if not np.isfinite(point).all():
            continue
        centre = (int(round(point[0])), int(round(point[1])))
        colour = colours[marker]
        outline = (0, 0, 0) if sum(colour) > 300 else (255, 255, 255)
        if status == SEEN:
            cv2.circle(out, centre, radius, colour, -1, cv2.LINE_AA)
            cv2.circle(out, centre, radius, outline, 1, cv2.LINE_AA)
        elif status == FILLED:
            cv2.circle(out, centre, radius, colour, 2, cv2.LINE_AA)
        else:
            cv2.drawMarker(out, centre, colour, cv2.MARKER_TILTED_CROSS, 2 * radius, 1, cv2.LINE_AA)
        label_at = (centre[0] + radius + 1, centre[1] - radius)
        cv2.putText(
            out, str(marker), label_at, cv2.FONT_HERSHEY_PLAIN, 0.8, outline, 2, cv2.LINE_AA
        )
        cv2.putText(out, str(marker), label_at, cv2.FONT_HERSHEY_PLAIN, 0.8, colour, 1, cv2.LINE_AA)
    cv2.putText(
        out, f"frame {result.frame}", (4, 14), cv2.FONT_HERSHEY_PLAIN, 1.0, (255, 255, 255), 1
    )
    return out


class ContactSheet:
    """Thumbnails of a take's overlays in a grid. Memory stays bounded: past `max_tiles` the
    kept thumbnails are halved (every other one) and the sampling stride doubles."""

    def __init__(self, thumb_width: int = 160, max_tiles: int = 36, columns: int = 6) -> None:
        self.thumb_width, self.max_tiles, self.columns = thumb_width, max_tiles, columns
        self.tiles: list[np.ndarray] = []
        self.stride = 1
        self._offered = 0

    def offer(self, image: np.ndarray) -> None:
        if self._offered % self.stride == 0:
            scale = self.thumb_width / image.shape[1]
            self.tiles.append(
                cv2.resize(image, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
            )
            if len(self.tiles) > self.max_tiles:
                self.tiles = self.tiles[::2]
                self.stride *= 2
        self._offered += 1

    def image(self) -> np.ndarray | None:
        if not self.tiles:
            return None
        h, w = self.tiles[0].shape[:2]
        rows = -(-len(self.tiles) // self.columns)
        sheet = np.zeros((rows * h, min(len(self.tiles), self.columns) * w, 3), np.uint8)
        for n, tile in enumerate(self.tiles):
            r, c = divmod(n, self.columns)
            sheet[r * h : (r + 1) * h, c * w : (c + 1) * w] = tile[:h, :w]
        return sheet


def write_png(path: Path, image: np.ndarray) -> None:
    ok, encoded = cv2.imencode(".png", image)
    if not ok:
        raise OSError(f"{path}: could not encode image")
    with atomic_file(path, "wb") as handle:
        handle.write(encoded.tobytes())


class FrameLog:
    """Streams one QC row per frame (after gap filling) to <qc dir>/frames.csv."""

    HEADER = ["frame", "blobs", "expected", "missing", "filled", "unreadable"]

    def __init__(self, handle, ids: tuple[int, ...]) -> None:
        self.ids = ids
        self.writer = csv.writer(handle, lineterminator="\n")
        self.writer.writerow(self.HEADER)

    def add(self, result: FrameResult) -> None:
        missing = " ".join(
            str(m) for m, s in zip(self.ids, result.status, strict=False) if s == MISSING
        )
        filled = " ".join(
            str(m) for m, s in zip(self.ids, result.status, strict=False) if s == FILLED
        )
        self.writer.writerow(
            [
                result.frame,
                result.n_blobs,
                len(self.ids),
                missing,
                filled,
                int(result.error is not None),
            ]
        )


def summarise_take(qc_dirs: dict[str, Path], out_yaml: Path, out_csv: Path) -> dict:
    """Aggregate the cameras' QC (track.json + frames.csv in each dir) into the take's summary."""
    cameras, rows = {}, []
    for camera, qc_dir in qc_dirs.items():
        stats = json.loads((Path(qc_dir) / "track.json").read_text())
        cameras[camera] = _camera_summary(stats)
        with (Path(qc_dir) / "frames.csv").open() as handle:
            rows += [{"camera": camera, **row} for row in csv.DictReader(handle)]
    problems = [f"camera {c}: {p}" for c, stats in cameras.items() for p in stats["problems"]]
    # a bad take (quality.on_bad_take: skip) is listed here and left out of the bank
    summary = {"status": "bad" if problems else "ok", "problems": problems, "cameras": cameras}
    write_yaml(out_yaml, summary)
    with atomic_file(out_csv) as handle:
        writer = csv.DictWriter(handle, ["camera", *FrameLog.HEADER], lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    return summary


def _camera_summary(stats: dict) -> dict:
    frames = stats["frames"]
    total = frames * len(stats["markers"])
    missing = sum(stats["missing"].values())
    return {
        "frames": frames,
        "markers": stats["markers"],
        "seen_fraction": round(sum(stats["seen"].values()) / total, 4) if total else 0.0,
        "missing_total": missing,
        "missing_per_marker": {int(k): v for k, v in stats["missing"].items()},
        "filled_total": sum(stats["filled"].values()),
        "filled_per_marker": {int(k): v for k, v in stats["filled"].items()},
        "merged_blobs": stats["merged_blobs"],
        "frames_with_wrong_blob_count": len(stats["wrong_blob_count"]),
        "wrong_blob_count": stats["wrong_blob_count"],
        "unreadable_frames": stats["unreadable"],
        "seed": stats["seed"],
        "problems": stats.get("problems", []),
    }
