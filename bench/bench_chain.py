"""Per-frame chain vs bare decode, side by side over the same frames (issue 3, "Speed").

    .venv/bin/python bench/bench_chain.py TAKE_DIR [--cameras front,left,right] [--repeats 3]
        [--calibration DIR_OR_CAMERAS_YAML] [--config config/config.yaml --participant P01]

TAKE_DIR holds <camera>/ frame folders (or <camera>.mp4|avi|mkv). Prints ms/frame of bare
cv2.imread and of the chain (read + undistort + threshold + blobs + undistorted centroids + the
tracker's identification, a fresh tracker per repeat), their ratio, and the peak RSS.
Each repeat times decode and chain back to back, frame by frame, so both see the same cache state.
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import scipy.optimize  # noqa: F401 - the tracker imports it on first use: not in the timing
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from vtukit.capture.blobs import BlobParams, FrameChain  # noqa: E402
from vtukit.capture.calibrate import load_calibration  # noqa: E402
from vtukit.capture.frames import camera_source, iter_frames, list_frames  # noqa: E402
from vtukit.capture.threshold import Undistorter, hsv_range  # noqa: E402
from vtukit.capture.tracker import Tracker, TrackParams, camera_template  # noqa: E402
from vtukit.core.config import load_config, resolve  # noqa: E402
from vtukit.core.layout import load_layout  # noqa: E402


def undistorter_for(camera: str, calibration: Path | None, config: dict, participant: str):
    if calibration is not None and calibration.is_dir():  # results/<p>/calibration
        return Undistorter(*load_calibration(calibration / f"{camera}.yaml"))
    if calibration is not None:  # the simulator's truth cameras.yaml
        return Undistorter.from_dict(yaml.safe_load(calibration.read_text())[camera])
    from vtukit.sim.simulate import session

    c = session(config, participant).cameras[camera]
    return Undistorter(c.K, c.dist, c.size)


def identify_step(camera: str, config: dict):
    """A fresh tracker's per-frame identification (seeded on the first frame it is given)."""
    template = camera_template(load_layout(resolve(config["layout"])), camera)
    tracker = Tracker(template, TrackParams.from_config(config))
    frame = iter(range(1 << 30))
    return lambda blobs: tracker.step(next(frame), blobs)


def time_camera(
    source: Path, chain: FrameChain, new_identify, repeats: int
) -> tuple[float, float, int]:
    files = list_frames(source) if source.is_dir() else []
    decode = chain_t = 0.0
    for _ in range(repeats):
        chain.lost()
        identify = new_identify()
        t0 = time.perf_counter()
        for path in files:
            cv2.imread(str(path))
        t1 = time.perf_counter()
        for _index, _name, bgr, _error in iter_frames(source):
            if bgr is None:
                chain.lost()
                continue
            blobs = chain(bgr)
            identify(blobs)
        t2 = time.perf_counter()
        decode += t1 - t0
        chain_t += t2 - t1
    n = max(len(files), 1) * repeats
    return decode / n * 1e3, chain_t / n * 1e3, len(files)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("take_dir", type=Path)
    parser.add_argument("--cameras", default="front,left,right")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--calibration", type=Path)
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--participant", default="P01")
    args = parser.parse_args(argv)
    config = load_config(args.config)
    hsv = hsv_range(config, args.participant)
    params = BlobParams.from_config(config)
    cv2.setNumThreads(1)
    print(f"take {args.take_dir}  (cv2 {cv2.__version__}, 1 cv2 thread, {args.repeats} repeats)")
    print(
        f"{'camera':8} {'frames':>6} {'decode ms':>10} {'chain ms':>9} {'ratio':>6}"
        f" {'full-frame':>10}"
    )
    ratios = []
    for camera in args.cameras.split(","):
        source = camera_source(args.take_dir, camera)
        und = undistorter_for(camera, args.calibration, config, args.participant)
        chain = FrameChain(hsv, und, params)
        new_identify = lambda camera=camera: identify_step(camera, config)  # noqa: E731
        decode, full, frames = time_camera(source, chain, new_identify, args.repeats)
        ratios.append(full / decode)
        print(
            f"{camera:8} {frames:6d} {decode:10.3f} {full:9.3f} {full / decode:6.3f} "
            f"{chain.full_frames:10d}"
        )
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"chain / decode (mean over cameras): {np.mean(ratios):.3f}  (target <= 1.3)")
    print(f"peak RSS after iterating the take: {peak_mb:.1f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
