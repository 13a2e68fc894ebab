"""What the markers that touch another and are reported `seen` are (bench_presets.py's row).

Usage: .venv/bin/python bench/bench_touching.py [--preset demo --preset realistic]
       [--participant P01] [--take w_map_1 --take w_wash_1] [--root results/bench_presets]
       [--resolution WxH]

Run after bench/bench_presets.py with the same options: it reuses that run's simulated frames,
truth and calibrations (read-only) and tracks each take and camera again, keeping the blobs.
Each marker-frame bench_presets counts as "touching, seen" (visible, its area-equivalent disc
touching another visible one's, in the camera's template, status seen) is put in one case, by
the threshold mask's connected components and the truth's visible discs (a marker belongs to
the component most of its disc lies on):
- own blob, alone on it: the blob holds no other marker (right: the discs touch, the blobs not);
- own blob, merged: the blob also holds other markers, which pull its centroid;
- wrong blob: the marker's own region is on another blob or not detected (an identity error:
  e.g. a member of a merged group placed on a sliver of the other half's marker);
and whether the marker was not `seen` the frame before (reappearing from merged or hidden).
Prints per preset, camera and case: marker-frames, RMSE and p90 (raw px) against the truth's
visible-region centroid, and a few examples (take, frame, marker, markers on its blob, error).
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter, defaultdict
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_presets as presets  # noqa: E402

from vtukit.capture.blobs import BlobParams, FrameChain, pixel_factor  # noqa: E402
from vtukit.capture.calibrate import load_calibration  # noqa: E402
from vtukit.capture.framefiles import camera_source  # noqa: E402
from vtukit.capture.frames import iter_frames  # noqa: E402
from vtukit.capture.hsvrange import hsv_range  # noqa: E402
from vtukit.capture.threshold import Undistorter  # noqa: E402
from vtukit.capture.tracker import Tracker, TrackParams, camera_template  # noqa: E402
from vtukit.core.config import PROJECT_DIR, camera_role, resolve  # noqa: E402
from vtukit.core.layout import load_layout  # noqa: E402


def blob_of_markers(blobs, truth_frame: dict, n: int) -> np.ndarray:
    """Per layout marker: the index of the blob most of its visible disc lies on (-1: none)."""
    _, labels, stats, _ = cv2.connectedComponentsWithStats(blobs.mask, connectivity=8)
    blob_of_label = {}
    for j, (x, y, w, h) in enumerate(blobs.bboxes):
        same = (stats[:, 0] == x) & (stats[:, 1] == y) & (stats[:, 2] == w) & (stats[:, 3] == h)
        for label in np.flatnonzero(same):
            blob_of_label[int(label)] = j
    height, width = labels.shape
    out = np.full(n, -1)
    for i in np.flatnonzero(truth_frame["visible"]):
        (u, v), r = truth_frame["uv"][i], max(np.sqrt(truth_frame["area"][i] / np.pi), 1.5)
        x0, x1 = int(max(u - r, 0)), int(min(u + r + 1, width))
        y0, y1 = int(max(v - r, 0)), int(min(v + r + 1, height))
        yy, xx = np.mgrid[y0:y1, x0:x1]
        patch = labels[y0:y1, x0:x1][((xx - u) ** 2 + (yy - v) ** 2 <= r * r)]
        patch = patch[patch > 0]
        if len(patch):
            label = Counter(patch.tolist()).most_common(1)[0][0]
            out[i] = blob_of_label.get(label, -1)
    return out


def classify(config, participant, take, camera, calibration: Path, errors, examples) -> None:
    layout = load_layout(resolve(config["layout"]))
    K, dist, size = load_calibration(calibration)
    undistorter = Undistorter(K, dist, size)
    raw = Path(config["data_dir"]) / participant
    chain = FrameChain(
        hsv_range(config, participant, raw / "participant.yaml"),
        undistorter,
        BlobParams.from_config(config, undistorter.size[0]),
    )
    template = camera_template(layout, camera_role(config, camera))
    params = TrackParams.from_config(config).scaled(pixel_factor(config, undistorter.size[0]))
    tracker = Tracker(template, params)
    truth_csv = Path(config["truth_dir"]) / participant / "takes" / take / f"pixels_{camera}.csv"
    truth = presets._truth_pixels(truth_csv, layout.n)
    alone = presets._alone(truth)
    rows = [layout.index_of(m) for m in template.ids]
    before = None
    source = camera_source(raw / "takes" / take, camera)
    for f, _, bgr, _ in iter_frames(source):
        blobs = chain(bgr)
        result = tracker.step(f, blobs)
        truth_frame = {key: value[f] for key, value in truth.items()}
        on_blob = blob_of_markers(blobs, truth_frame, layout.n)
        for k, i in enumerate(rows):
            if result.status[k] != "seen" or not truth_frame["visible"][i] or alone[f, i]:
                continue
            j = int(np.flatnonzero((blobs.undistorted == result.uv[k]).all(1))[0])
            error = float(np.linalg.norm(blobs.centroids[j] - truth_frame["uv"][i]))
            holders = [layout.ids[q] for q in np.flatnonzero(on_blob == j)]
            if on_blob[i] == j:
                case = "own blob, alone on it" if len(holders) == 1 else "own blob, merged"
            else:
                case = "wrong blob"
            if before is not None and before[k] != "seen":
                case += f", reappearing (was {before[k]})"
            errors[camera, case].append(error)
            examples[camera, case].append((take, f, template.ids[k], holders, round(error, 1)))
        before = result.status


def report(name: str, errors: dict, examples: dict) -> None:
    for key in sorted(errors):
        e = np.array(errors[key])
        rmse, p90 = np.sqrt(np.mean(e**2)), np.percentile(e, 90)
        print(f"{name:10s} {key[0]:6s} {key[1]:52s} {len(e):5d}  {rmse:6.2f} {p90:6.2f}")
        for example in examples[key][:: max(len(examples[key]) // 3, 1)][:3]:
            print(f"{'':18s}{example}")
    pooled = np.concatenate([np.array(v) for v in errors.values()]) if errors else np.zeros(0)
    if len(pooled):
        rmse = np.sqrt(np.mean(pooled**2))
        print(f"{name:10s} all: {len(pooled)} marker-frames, RMSE {rmse:.3f} px\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", action="append", choices=list(presets.PRESETS))
    parser.add_argument("--participant", default="P01")
    parser.add_argument("--take", action="append")
    parser.add_argument("--root", type=Path, default=PROJECT_DIR / "results" / "bench_presets")
    parser.add_argument("--resolution", help="WxH for the realistic preset, as bench_presets")
    args = parser.parse_args()
    takes = args.take or ["w_map_1", "w_wash_1"]
    names = args.preset or list(presets.PRESETS)
    root = args.root
    if args.resolution and "realistic" in names:
        root = root / f"at_{args.resolution}"
    print(f"{'preset':10s} {'camera':6s} {'case':52s} {'n':>5s}  {'RMSE':>6s} {'p90':>6s} (px)")
    for name in names:
        config = presets.preset_config(name, root, args.participant, args.resolution)
        out = root / name / "results" / args.participant / "calibration"
        errors, examples = defaultdict(list), defaultdict(list)
        for take in takes:
            for camera in config["cameras"]:
                calibration = out / f"{camera}.yaml"
                classify(config, args.participant, take, camera, calibration, errors, examples)
        report(name, errors, examples)


if __name__ == "__main__":
    main()
