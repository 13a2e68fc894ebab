"""Per-frame chain vs bare decode, side by side over the same frames (issue 3, "Speed").

    .venv/bin/python bench/bench_chain.py TAKE_DIR [--cameras front,left,right] [--repeats 3]
        [--calibration DIR_OR_CAMERAS_YAML] [--config config/config.yaml --participant P01]

    .venv/bin/python bench/bench_chain.py --sizes 640x480,1280x960,1920x1080 [--format png,jpeg]
        [--cameras ...] [--repeats 3] [--scratch DIR] [--clock wall|cpu]

TAKE_DIR holds <camera>/ frame folders (or <camera>.mp4|avi|mkv). Prints ms/frame of bare
cv2.imread and of the chain (read + undistort + threshold + blobs + undistorted centroids + the
tracker's identification, a fresh tracker per repeat), their ratio, and the peak RSS.
Each repeat times decode and chain back to back, frame by frame (alternating which goes first),
so both see the same load and cache state. --clock cpu times this process's CPU time instead of
the wall clock (steadier on a machine shared with other jobs).

--sizes: instead of TAKE_DIR, the simulator renders the config's take of "map" (participant
--participant, same field of view: focal length scaled with the height) at each size and in each
--format (png; jpeg = the config's simulate.jpeg_quality and jpeg_chroma) into a scratch folder
(--scratch: kept there and reused by the next run), and the chain / decode ratios are printed side
by side, pixel keys scaled for each width as the track stage scales them (blobs.reference_width).
The repeats go round every size, format and camera in turn (a busy machine slows all alike);
the table gives the medians over the repeats of decode and chain ms per frame and their ratio.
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
from vtukit.capture.framefiles import camera_source, list_frames  # noqa: E402
from vtukit.capture.frames import iter_frames  # noqa: E402
from vtukit.capture.hsvrange import hsv_range  # noqa: E402
from vtukit.capture.threshold import Undistorter  # noqa: E402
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
    source: Path, chain: FrameChain, new_identify, repeats: int, clock=time.perf_counter
) -> tuple[float, float, int]:
    """Mean decode and chain ms per frame over `repeats` and the frame count."""
    runs = np.array([time_once(source, chain, new_identify, clock) for _ in range(repeats)])
    decode, chain_ms, frames = runs.mean(axis=0)
    return float(decode), float(chain_ms), int(frames)


def time_once(
    source: Path, chain: FrameChain, new_identify, clock=time.perf_counter
) -> tuple[float, float, int]:
    """One repeat over the camera's frames, ms per frame of the bare decode and of the chain.
    The two alternate frame by frame (a load burst on a shared machine hits both alike), the
    decode first on even frames and second on odd ones (neither gains from the other having
    just read the file)."""
    files = list_frames(source) if source.is_dir() else []
    chain.lost()
    identify = new_identify()
    frames = iter_frames(source)
    decode = chained = 0.0
    for i, path in enumerate(files):
        if i % 2 == 0:
            decode += timed(clock, cv2.imread, str(path))
        t0 = clock()
        _index, _name, bgr, _error = next(frames)
        if bgr is None:
            chain.lost()
        else:
            identify(chain(bgr))
        chained += clock() - t0
        if i % 2 == 1:
            decode += timed(clock, cv2.imread, str(path))
    n = max(len(files), 1)
    return decode / n * 1e3, chained / n * 1e3, len(files)


def timed(clock, function, *args) -> float:
    t0 = clock()
    function(*args)
    return clock() - t0


# --clock wall, or cpu: this process's CPU time, which a machine shared with other jobs inflates
# far less than the wall clock (cv2 runs on 1 thread, the frames are in the page cache)
CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}


def camera_chain(camera: str, config: dict, participant: str, calibration):
    """The track stage's chain for one camera and a factory of fresh identification steps."""
    und = undistorter_for(camera, calibration, config, participant)
    chain = FrameChain(
        hsv_range(config, participant), und, BlobParams.from_config(config, und.size[0])
    )
    track = TrackParams.from_config(config).scaled(pixel_factor(config, und.size[0]))
    return chain, lambda: identify_step(camera, config, track)


def time_take(
    take_dir: Path,
    cameras: list[str],
    config: dict,
    participant: str,
    calibration,
    repeats: int,
    clock=time.perf_counter,
) -> dict[str, tuple[float, float, int, int]]:
    """camera -> (decode ms, chain ms, frames, full-frame searches) over a take's frames."""
    out = {}
    for camera in cameras:
        source = camera_source(take_dir, camera)
        chain, new_identify = camera_chain(camera, config, participant, calibration)
        decode, full, frames = time_camera(source, chain, new_identify, repeats, clock)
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


FORMATS = {"png": "png", "jpeg": "jpg", "jpg": "jpg"}  # --format name -> simulate.image_format


def render(args, config: dict, cameras: list[str], sizes, formats, scratch: Path) -> dict:
    """(size, format) -> (take folder, its config): the take of "map" rendered once each."""
    from vtukit.sim.simulate import simulate_take
    from vtukit.speech.study import take_spec

    takes = {}
    for width, height in sizes:
        for fmt in formats:
            sized = sized_config(config, width, height, cameras)
            sized["simulate"]["image_format"] = FORMATS[fmt]
            take = scratch / f"{width}x{height}_{FORMATS[fmt]}"
            if not all((take / c).is_dir() for c in cameras):
                spec = take_spec(sized, "w_map_1")
                simulate_take(sized, args.participant, spec, take, scratch / "truth")
            takes[(width, height), fmt] = take, sized
    return takes


def by_size(args, config: dict, cameras: list[str]) -> int:
    """--sizes: render the take of "map" at each size and format, then time the chain on each,
    the repeats going round all of them in turn."""
    sizes = [tuple(int(v) for v in s.split("x")) for s in args.sizes.split(",")]
    formats = [f.strip().lower() for f in args.format.split(",")]
    unknown = [f for f in formats if f not in FORMATS]
    if unknown:
        raise SystemExit(f"--format: unknown {unknown} (png, jpeg)")
    with tempfile.TemporaryDirectory(prefix="bench_chain_") as tmp:
        scratch = Path(args.scratch) if args.scratch else Path(tmp)
        takes = render(args, config, cameras, sizes, formats, scratch)
        chains = {
            (key, camera): camera_chain(camera, sized, args.participant, None)
            for key, (_take, sized) in takes.items()
            for camera in cameras
        }
        runs: dict = {key: [] for key in chains}
        for _ in range(args.repeats):
            for (key, camera), (chain, new_identify) in chains.items():
                source = camera_source(takes[key][0], camera)
                timing = time_once(source, chain, new_identify, CLOCKS[args.clock])
                runs[key, camera].append(timing[:2])
    print(
        f"take of 'map' per size and format (cv2 {cv2.__version__}, 1 cv2 thread, "
        f"{args.clock} clock, medians of {args.repeats} repeats)"
    )
    print(f"{'format':6} {'camera':8} " + " ".join(f"{f'{w}x{h}':>22}" for w, h in sizes))
    print(f"{'':15} " + " ".join(f"{'decode/chain ms  ratio':>22}" for _ in sizes))
    for fmt in formats:
        ratios = {size: [] for size in sizes}
        for camera in cameras:
            cells = []
            for size in sizes:
                decode, chain_ms = np.median(runs[(size, fmt), camera], axis=0)
                ratios[size].append(chain_ms / decode)
                cells.append(f"{decode:7.2f}/{chain_ms:7.2f} {chain_ms / decode:6.3f}")
            print(f"{fmt:6} {camera:8} " + " ".join(cells))
        means = " ".join(f"{np.mean(ratios[size]):22.3f}" for size in sizes)
        print(f"{fmt:6} {'mean':8} " + means + "  (target <= 1.3)")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("take_dir", type=Path, nargs="?")
    parser.add_argument("--sizes", help="WxH,... : simulate the take at each size instead")
    parser.add_argument("--format", default="png,jpeg", help="with --sizes: png, jpeg or both")
    parser.add_argument("--scratch", help="with --sizes: render into (and reuse) this folder")
    parser.add_argument("--clock", choices=tuple(CLOCKS), default="wall")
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
    print(
        f"take {args.take_dir}  (cv2 {cv2.__version__}, 1 cv2 thread, {args.clock} clock, "
        f"{args.repeats} repeats)"
    )
    print(
        f"{'camera':8} {'frames':>6} {'decode ms':>10} {'chain ms':>9} {'ratio':>6}"
        f" {'full-frame':>10}"
    )
    clock = CLOCKS[args.clock]
    times = time_take(
        args.take_dir, cameras, config, args.participant, args.calibration, args.repeats, clock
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
