"""The tracking stage: one take and camera, frames -> blobs -> identities (vtukit.capture.tracker),
written as the tracks CSV, the compact masks and the QC overlays, contact sheet and summary."""

from __future__ import annotations

import json
import logging
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from vtukit.capture.framefiles import IMAGE_SUFFIXES, camera_source, take_frames
from vtukit.capture.hsvrange import hsv_range
from vtukit.capture.tracker import (
    BlobSet,
    GapFiller,
    Seed,
    Template,
    Tracker,
    TrackError,
    TrackParams,
    camera_template,
    seed_problems,
)
from vtukit.capture.tracks import COLUMNS, FILLED, MISSING, SEEN, FrameResult, csv_rows
from vtukit.core import csvio
from vtukit.core.config import section_defaults, section_settings
from vtukit.core.fsutil import atomic_file

log = logging.getLogger("vtukit.capture.track")

Frame = tuple[int, str, "np.ndarray | None", "str | None"]
FrameHook = Callable[[FrameResult, "np.ndarray | None"], None]


@dataclass
class TrackSummary:
    """Per camera and take: what the QC summary needs (small; lists only problem frames)."""

    camera: str
    markers: tuple[int, ...]
    frames: int = 0
    seen: dict[int, int] = field(default_factory=dict)
    missing: dict[int, int] = field(default_factory=dict)
    filled: dict[int, int] = field(default_factory=dict)
    merged: dict[int, int] = field(default_factory=dict)  # frames a marker shared a blob
    wrong_blob_count: list[dict] = field(default_factory=list)
    unreadable: list[dict] = field(default_factory=list)
    merges: int = 0
    seed: dict = field(default_factory=dict)
    problems: list[str] = field(default_factory=list)  # why the take is bad (quality.*)

    def count(self, result: FrameResult) -> None:
        self.frames += 1
        for marker, status in zip(self.markers, result.status, strict=False):
            table = {SEEN: self.seen, MISSING: self.missing, FILLED: self.filled}[status]
            table[marker] = table.get(marker, 0) + 1
        for group in result.merged:
            for marker in group:
                self.merged[marker] = self.merged.get(marker, 0) + 1

    def to_dict(self) -> dict:
        return {
            "camera": self.camera,
            "markers": list(self.markers),
            "frames": self.frames,
            "seen": self.seen,
            "missing": self.missing,
            "filled": self.filled,
            "merged": self.merged,
            "merged_blobs": self.merges,
            "wrong_blob_count": self.wrong_blob_count,
            "unreadable": self.unreadable,
            "seed": self.seed,
            "problems": self.problems,
        }


def track_stream(
    frames: Iterable[Frame],
    detect: Callable[[np.ndarray], BlobSet],
    template: Template,
    params: TrackParams,
    write_row: Callable[[list[str]], None],
    on_frame: FrameHook | None = None,
    on_final: Callable[[FrameResult], None] | None = None,
    on_seed: Callable[[dict], None] | None = None,
) -> TrackSummary:
    """Run the tracker over a stream of frames; rows go to `write_row` in frame order.
    `on_frame(result, bgr)` sees each frame as it is tracked (QC overlays), `on_final(result)`
    each frame once gap filling has decided its statuses, `on_seed(report)` the seed report
    as soon as the neutral frame is identified (it may raise to stop a bad take early)."""
    tracker = Tracker(template, params)
    filler = GapFiller(template.k, params.fill_gaps)
    summary = TrackSummary(template.camera, template.ids)

    def emit(done: list[FrameResult]) -> None:
        for result in done:
            summary.count(result)
            for row in csv_rows(result, template.ids):
                write_row(row)
            if on_final is not None:
                on_final(result)

    for index, name, bgr, error in frames:
        result = _track_frame(tracker, detect, index, name, bgr, error, params, summary)
        if tracker.seeded and not summary.seed:
            summary.seed = _seed_report(tracker, template, name)
            if tracker.seed_frame:  # the frames before it were unreadable
                before = (
                    "frame 0" if tracker.seed_frame == 1 else f"frames 0-{tracker.seed_frame - 1}"
                )
                note = f"{before} unreadable: seeded on frame {tracker.seed_frame} ({name})"
                log.warning("camera %s: %s", template.camera, note)
                summary.seed["notes"].append(note)
            if on_seed is not None:
                on_seed(summary.seed)
        if on_frame is not None:
            on_frame(result, bgr)
        emit(filler.push(result))
    emit(filler.flush())
    if tracker.seed_info is None:
        raise TrackError(
            f"camera {template.camera}: no readable frame to seed the markers on "
            f"({summary.frames} frames, {len(summary.unreadable)} unreadable)"
        )
    return summary


def _track_frame(tracker, detect, index, name, bgr, error, params, summary) -> FrameResult:
    if bgr is None:
        message = error or f"frame {index} ({name}): unreadable"
        if params.on_bad_frame == "fail":
            raise TrackError(f"camera {tracker.template.camera}: {message}")
        log.warning("camera %s: %s - all markers missing", tracker.template.camera, message)
        summary.unreadable.append({"frame": int(index), "name": str(name), "error": message})
        return tracker.step(index, None, message)
    result = tracker.step(index, detect(bgr))
    if result.n_blobs != tracker.template.k:
        summary.wrong_blob_count.append(
            {"frame": int(index), "blobs": int(result.n_blobs), "expected": tracker.template.k}
        )
    summary.merges += len(result.merged)
    return result


def _seed_report(tracker: Tracker, template: Template, name: str) -> dict:
    info: Seed = tracker.seed_info
    grouped = {m for _, members in info.groups for m in members}
    return {
        "frame": tracker.seed_frame,
        "name": str(name),
        "method": info.method,
        "blobs": info.n_blobs,
        "expected": template.k,
        "fit_rms_px": round(float(info.rms_px), 3) if np.isfinite(info.rms_px) else None,
        "sort_rule_agrees": info.sort_rule_agrees,
        "unidentified": [
            template.ids[m] for m in np.flatnonzero(info.assignment < 0) if m not in grouped
        ],
        "merged_groups": [[template.ids[m] for m in members] for _, members in info.groups],
        "hidden": [template.ids[m] for m in info.hidden],
        "notes": info.notes,
        "problems": seed_problems(info, template),
    }


def take_problems(summary: TrackSummary, quality: dict) -> list[str]:
    """Why a tracked camera makes its take bad: its neutral frame, or a `quality` limit."""
    problems = [f"frame {summary.seed['frame']}: {p}" for p in summary.seed.get("problems", [])]
    marker_frames = summary.frames * len(summary.markers)
    missing = sum(summary.missing.values()) / marker_frames if marker_frames else 1.0
    if missing > quality["max_missing_fraction"]:
        problems.append(
            f"{missing:.0%} of marker-frames missing (quality.max_missing_fraction "
            f"{quality['max_missing_fraction']})"
        )
    stray = [w["frame"] for w in summary.wrong_blob_count if w["blobs"] > w["expected"]]
    share = len(stray) / summary.frames if summary.frames else 0.0
    if share > quality["max_stray_blob_fraction"]:
        problems.append(
            f"{len(stray)} of {summary.frames} frames have more blobs than markers, first frame "
            f"{stray[0]} (quality.max_stray_blob_fraction {quality['max_stray_blob_fraction']})"
        )
    return problems


def quality_settings(config: dict) -> dict:
    """config `quality` with the schema's defaults."""
    return section_settings(config, "quality")


TRACK_QUALITY = ("on_bad_take", "max_missing_fraction", "max_stray_blob_fraction")


def track_settings(config: dict, participant: str) -> dict:
    """Every config value a track job's outputs depend on: the rule's params, so a change
    reruns exactly the jobs it affects (participant.yaml, the calibration and the marker layout
    file are the rule's inputs)."""
    hsv = hsv_range(config, participant)
    quality = quality_settings(config)
    return {
        "hsv": {"low": list(hsv.low), "high": list(hsv.high)},
        "blobs": dict(config.get("blobs") or {}),
        "track": dict(config.get("track") or {}),
        "quality": {key: quality[key] for key in TRACK_QUALITY},
    }


BAD_TAKE_ADVICE = (
    "What to do: look at the take's first frame (the neutral template: every marker visible and "
    "apart), check the HSV range (`vtu hsv TAKE_DIR --camera CAMERA`) and that config `cameras` "
    "gives this folder its camera's role (front, left, right), or set quality.on_bad_take: skip "
    "to leave this take out of the bank."
)


def bad_take_error(take_dir: Path, camera: str, problems: list[str]) -> TrackError:
    listed = "\n  ".join(problems)
    return TrackError(f"take {take_dir}, camera {camera}: bad take\n  {listed}\n{BAD_TAKE_ADVICE}")


def write_summary_json(path: Path, summary: TrackSummary) -> None:
    with atomic_file(path) as handle:
        json.dump(summary.to_dict(), handle, indent=1, sort_keys=False)
        handle.write("\n")


# ----------------------------------------------------------------------------- the job

TRACK_DEFAULTS = section_defaults("track")


@dataclass(frozen=True)
class QcParams:
    every: int = TRACK_DEFAULTS["qc_every"]  # an overlay every Nth frame (0 = none)
    masks: str = TRACK_DEFAULTS["masks"]  # threshold masks kept: all, every:N, none

    @classmethod
    def from_config(cls, config: dict) -> QcParams:
        track = config.get("track") or {}
        return cls(
            every=int(track.get("qc_every", cls.every)), masks=str(track.get("masks", cls.masks))
        )


def track_camera(
    config: dict,
    participant: str,
    take_dir: Path,
    camera: str,
    calibration: Path,
    tracks_csv: Path,
    masks_dir: Path,
    qc_dir: Path,
    participant_yaml: Path | None = None,
) -> TrackSummary:
    """The per-frame chain of one take and camera (`camera`: its folder, config `cameras`
    gives its role): frames -> blobs -> identities; writes the tracks CSV, the compact masks
    (masks_dir/masks.npz), the QC overlays, contact sheet, frames.csv and track.json (qc_dir)."""
    from vtukit.capture.blobs import BlobParams, FrameChain, pixel_factor
    from vtukit.capture.calibrate import load_calibration
    from vtukit.capture.frames import iter_frames
    from vtukit.capture.qc import ContactSheet, FrameLog, draw_overlay, write_png
    from vtukit.capture.threshold import MaskWriter, Undistorter
    from vtukit.core.config import camera_role, resolve
    from vtukit.core.layout import load_layout

    K, dist, image_size = load_calibration(calibration)
    undistorter = Undistorter(K, dist, image_size)
    width = undistorter.size[0]  # the pixel keys are scaled for the camera's frame width
    quality = quality_settings(config)
    chain = FrameChain(
        hsv_range(config, participant, participant_yaml),
        undistorter,
        BlobParams.from_config(config, width),
    )
    layout = load_layout(resolve(config["layout"]))
    template = camera_template(layout, camera_role(config, camera))
    params = TrackParams.from_config(config).scaled(pixel_factor(config, width))
    qc = QcParams.from_config(config)
    source = camera_source(Path(take_dir), camera)
    listed = take_frames(source) if source.is_dir() else None
    if listed == []:
        raise TrackError(f"{source}: no frames ({', '.join(IMAGE_SUFFIXES)})")
    masks_dir, qc_dir = Path(masks_dir), Path(qc_dir)
    masks_dir.mkdir(parents=True, exist_ok=True)
    (qc_dir / "overlays").mkdir(parents=True, exist_ok=True)
    sheet = ContactSheet()

    def detect(bgr: np.ndarray) -> BlobSet:
        blobs = chain(bgr)
        if writer.wants(frame_index[0]):  # the full-size mask is made only for frames kept
            writer.add(frame_index[0], blobs.mask)
        return blobs

    total = len(listed or [])
    progress_every = max(total // 4, 1) if total else 100  # a video: every 100 frames

    def on_frame(result: FrameResult, bgr: np.ndarray | None) -> None:
        if (result.frame + 1) % progress_every == 0:
            done = f"{result.frame + 1} of {total}" if total else f"{result.frame + 1}"
            log.info("%s %s: %s frames tracked", take_dir, camera, done)
        if bgr is None:
            chain.lost()
        if bgr is None or qc.every <= 0 or result.frame % qc.every:
            return
        overlay = draw_overlay(undistorter.image(bgr), result, template.ids, layout.ids)
        write_png(qc_dir / "overlays" / f"{result.frame:06d}.png", overlay)
        sheet.offer(overlay)

    def numbered(stream):
        for item in stream:
            frame_index[0] = item[0]
            check_frame_size(item, image_size, source, calibration)
            yield item

    def on_seed(report: dict) -> None:
        if report["problems"] and quality["on_bad_take"] == "fail":
            problems = [
                f"frame {report['frame']} ({report['name']}): {p}" for p in report["problems"]
            ]
            raise bad_take_error(Path(take_dir), camera, problems)

    frame_index = [0]
    with (
        MaskWriter(masks_dir / "masks.npz", qc.masks) as writer,
        atomic_file(tracks_csv) as out,
        atomic_file(qc_dir / "frames.csv") as frame_csv,
    ):
        rows = csvio.writer(out)
        rows.writerow(COLUMNS)
        frame_log = FrameLog(frame_csv, template.ids)
        summary = track_stream(
            numbered(iter_frames(source, listed)),
            detect,
            template,
            params,
            rows.writerow,
            on_frame,
            frame_log.add,
            on_seed,
        )
        summary.problems = take_problems(summary, quality)
        if summary.problems and quality["on_bad_take"] == "fail":
            raise bad_take_error(Path(take_dir), camera, summary.problems)
    for problem in summary.problems:
        log.warning(
            "%s %s: bad take, skipped (quality.on_bad_take: skip): %s", take_dir, camera, problem
        )
    contact = sheet.image()
    if contact is not None:
        write_png(qc_dir / "contact_sheet.png", contact)
    write_summary_json(qc_dir / "track.json", summary)
    log.info(
        "%s %s: %d frames, %d unreadable, %d with a wrong blob count",
        take_dir,
        camera,
        summary.frames,
        len(summary.unreadable),
        len(summary.wrong_blob_count),
    )
    return summary


def check_frame_size(frame: Frame, size: tuple[int, int], source: Path, calibration: Path) -> None:
    """Every frame must have the size the camera was calibrated at (K, the distortion and the
    undistortion maps hold only for it)."""
    index, name, bgr, _ = frame
    if bgr is None or (bgr.shape[1], bgr.shape[0]) == tuple(size):
        return
    raise TrackError(
        f"{Path(source) / name}: frame {index} is {bgr.shape[1]}x{bgr.shape[0]} pixels, but the "
        f"camera's calibration {calibration} was made at {size[0]}x{size[1]}: every frame "
        "of a camera must have its calibration views' size (re-export the frames, or "
        "calibrate from views of this size)"
    )


@dataclass(frozen=True)
class CameraJob:
    """One camera of a take: its folder name, calibration and the three outputs it writes."""

    camera: str
    calibration: Path
    tracks_csv: Path
    masks_dir: Path
    qc_dir: Path


def track_take(
    config: dict,
    participant: str,
    take_dir: Path,
    cameras: Iterable[CameraJob],
    participant_yaml: Path | None = None,
) -> dict[str, TrackSummary]:
    """Every camera of a take, one after the other (rule track is one job per take: a job per
    camera was seconds of work for a scheduler slot and three DAG nodes); the outputs are
    those of track_camera, camera by camera, whose log lines name the camera."""
    return {
        job.camera: track_camera(
            config,
            participant,
            take_dir,
            job.camera,
            job.calibration,
            job.tracks_csv,
            job.masks_dir,
            job.qc_dir,
            participant_yaml,
        )
        for job in cameras
    }
