"""Per-frame chain vs bare decode, side by side over the same frames (issue 3, "Speed").

    .venv/bin/python bench/bench_chain.py TAKE_DIR [--cameras front,left,right] [--repeats 3]
        [--calibration DIR_OR_CAMERAS_YAML] [--config config/config.yaml --participant P01]

    .venv/bin/python bench/bench_chain.py --sizes 640x480,1280x960,1920x1080 [--cameras ...]

TAKE_DIR holds <camera>/ frame folders (or <camera>.mp4|avi|mkv). Prints ms/frame of bare
cv2.imread and of the chain (read + undistort + threshold + blobs + undistorted centroids + the
tracker's identification, a fresh tracker per repeat), their ratio, and the peak RSS.
Each repeat times decode and chain back to back, frame by frame, so both see the same cache state.

--sizes: instead of TAKE_DIR, the simulator renders the config's take of "map" (participant
--participant, same field of view: focal length scaled with the height) at each size into a
scratch folder, and the chain / decode ratios are printed side by side, pixel keys scaled for
each width as the track stage scales them (blobs.reference_width).
"""

from __future__ import annotations

import argparse
import copy
import resource
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np
import scipy.optimize  # noqa: F401 - the tracker imports it on first use: not in the timing
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from vtukit.capture.blobs import BlobParams, FrameChain, pixel_factor  # noqa: E402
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


def identify_step(camera: str, config: dict, params: TrackParams):
    """A fresh tracker's per-frame identification (seeded on the first frame it is given)."""
    template = camera_template(load_layout(resolve(config["layout"])), camera)
    tracker = Tracker(template, params)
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


def time_take(
    take_dir: Path, cameras: list[str], config: dict, participant: str, calibration, repeats: int
) -> dict[str, tuple[float, float, int, int]]:
    """camera -> (decode ms, chain ms, frames, full-frame searches) over a take's frames."""
    hsv = hsv_range(config, participant)
    out = {}
    for camera in cameras:
        source = camera_source(take_dir, camera)
        und = undistorter_for(camera, calibration, config, participant)
        chain = FrameChain(hsv, und, BlobParams.from_config(config, und.size[0]))
        track = TrackParams.from_config(config).scaled(pixel_factor(config, und.size[0]))
        new_identify = lambda camera=camera, track=track: identify_step(camera, config, track)  # noqa: E731
        decode, full, frames = time_camera(source, chain, new_identify, repeats)
        out[camera] = (decode, full, frames, chain.full_frames)
    return out


def sized_config(config: dict, width: int, height: int, cameras: list[str]) -> dict:
    """The config with its simulated rig at width x height, the demo's field of view."""
    from vtukit.sim.optics import DEFAULT_CAMERAS, DEFAULT_FOCAL_PX, DEFAULT_RESOLUTION

    config = copy.deepcopy(config)
    rig = config["simulate"]["rig"]
    focal = DEFAULT_FOCAL_PX * height / DEFAULT_RESOLUTION[1]
    rig["resolution"] = [width, height]
    rig["cameras"] = {
        c: {**DEFAULT_CAMERAS[c], **(rig.get("cameras") or {}).get(c, {}), "focal_px": focal}
        for c in cameras
    }
    config["cameras"] = cameras
    config["simulate"]["supersample"] = 1  # rendering time, not the chain's, grows with it
    return config


def by_size(args, config: dict, cameras: list[str]) -> int:
    """--sizes: render the take of "map" at each size, then time the chain on each."""
    from vtukit.sim.simulate import simulate_take
    from vtukit.speech.study import take_spec

    sizes = [tuple(int(v) for v in s.split("x")) for s in args.sizes.split(",")]
    rows = {}
    with tempfile.TemporaryDirectory(prefix="bench_chain_") as scratch:
        for width, height in sizes:
            sized = sized_config(config, width, height, cameras)
            take = Path(scratch) / f"{width}x{height}"
            spec = take_spec(sized, "w_map_1")
            simulate_take(sized, args.participant, spec, take, Path(scratch) / "truth")
            rows[width, height] = time_take(
                take, cameras, sized, args.participant, None, args.repeats
            )
    print(f"take of 'map' per size (cv2 {cv2.__version__}, 1 cv2 thread, {args.repeats} repeats)")
    print(f"{'camera':8} " + " ".join(f"{f'{w}x{h}':>22}" for w, h in sizes))
    print(f"{'':8} " + " ".join(f"{'decode/chain ms  ratio':>22}" for _ in sizes))
    for camera in cameras:
        cells = [rows[s][camera] for s in sizes]
        print(f"{camera:8} " + " ".join(f"{d:7.2f}/{c:7.2f} {c / d:6.3f}" for d, c, _, _ in cells))
    means = [np.mean([c / d for d, c, _, _ in rows[s].values()]) for s in sizes]
    print(f"{'mean':8} " + " ".join(f"{m:22.3f}" for m in means) + "  (target <= 1.3)")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("take_dir", type=Path, nargs="?")
    parser.add_argument("--sizes", help="WxH,... : simulate the take at each size instead")
    parser.add_argument("--cameras", default="front,left,right")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--calibration", type=Path)
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--participant", default="P01")
    args = parser.parse_args(argv)
    if (args.take_dir is None) == (args.sizes is None):
        parser.error("give TAKE_DIR or --sizes")
    config = load_config(args.config)
    cameras = args.cameras.split(",")
    cv2.setNumThreads(1)
    if args.sizes:
        return by_size(args, config, cameras)
    print(f"take {args.take_dir}  (cv2 {cv2.__version__}, 1 cv2 thread, {args.repeats} repeats)")
    print(
        f"{'camera':8} {'frames':>6} {'decode ms':>10} {'chain ms':>9} {'ratio':>6}"
        f" {'full-frame':>10}"
    )
    times = time_take(
        args.take_dir, cameras, config, args.participant, args.calibration, args.repeats
    )
    for camera, (decode, full, frames, full_frames) in times.items():
        print(
            f"{camera:8} {frames:6d} {decode:10.3f} {full:9.3f} {full / decode:6.3f} "
            f"{full_frames:10d}"
        )
    ratios = [full / decode for decode, full, _, _ in times.values()]
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"chain / decode (mean over cameras): {np.mean(ratios):.3f}  (target <= 1.3)")
    print(f"peak RSS after iterating the take: {peak_mb:.1f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
