"""Two revisions' per-frame chains side by side in one process (bench_chain.py --sizes, A/B).

    .venv/bin/python bench/bench_chain_ab.py [--against main] [--sizes 640x480,1280x960,1920x1080]
        [--format png,jpeg] [--repeats 5] [--clock wall|cpu] [--scratch DIR]

The revision --against (any git revision; its vtukit exported with `git archive` into a temporary
folder) and this tree are loaded side by side, each with its own modules, and timed on the same
frames as bench_chain.py --sizes renders them (its scratch folder, --scratch, is reused): every
repeat goes round every size, format and camera, timing the two chains one after the other in
alternating order (bench_chain.time_once: decode and chain frame by frame). Prints per size the
medians over the repeats of chain / decode (mean over cameras) and of the chain's own ms per
frame (chain minus decode), for both.
"""

from __future__ import annotations

import argparse
import importlib
import subprocess
import sys
import tarfile
import tempfile
from io import BytesIO
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

import bench_chain  # noqa: E402

MODULES = (
    "vtukit.capture.blobs",
    "vtukit.capture.tracker",
    "vtukit.capture.threshold",
    "vtukit.core.config",
    "vtukit.core.layout",
)


def load_tree(tree: Path) -> dict:
    """The MODULES of the vtukit in `tree`, kept apart from any other vtukit loaded."""
    for name in [k for k in sys.modules if k == "vtukit" or k.startswith("vtukit.")]:
        del sys.modules[name]
    sys.path.insert(0, str(tree))
    try:
        return {name: importlib.import_module(name) for name in MODULES}
    finally:
        sys.path.remove(str(tree))


def export(revision: str, into: Path) -> Path:
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", revision, "vtukit", "config", "schemas"],
        check=True,
        capture_output=True,
    ).stdout
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(into, filter="data")
    return into


def chain_factory(modules: dict, camera: str, config: dict, width: int):
    """A FrameChain and a factory of fresh identification steps, of one tree's modules."""
    blobs, tracker = modules["vtukit.capture.blobs"], modules["vtukit.capture.tracker"]
    threshold, layout = modules["vtukit.capture.threshold"], modules["vtukit.core.layout"]
    c = bench_chain.undistorter_for(camera, None, config, "P01")
    und = threshold.Undistorter(c.K, c.dist, c.size)
    hsv = bench_chain.hsv_range(config, "P01")  # config logic, the same for both trees
    chain = blobs.FrameChain(hsv, und, blobs.BlobParams.from_config(config, width))
    params = tracker.TrackParams.from_config(config).scaled(blobs.pixel_factor(config, width))
    path = modules["vtukit.core.config"].resolve(config["layout"])
    template = tracker.camera_template(layout.load_layout(path), camera)

    def new_identify():
        step, frame = tracker.Tracker(template, params), iter(range(1 << 30))
        return lambda found: step.step(next(frame), found)

    return chain, new_identify


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", default="main")
    parser.add_argument("--sizes", default="640x480,1280x960,1920x1080")
    parser.add_argument("--format", default="png,jpeg")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--clock", choices=tuple(bench_chain.CLOCKS), default="wall")
    parser.add_argument("--scratch", help="bench_chain.py's scratch folder (rendered if empty)")
    parser.add_argument("--config", default=str(ROOT / "config/config.yaml"))
    args = parser.parse_args(argv)
    cv2.setNumThreads(1)
    sizes = [tuple(int(v) for v in s.split("x")) for s in args.sizes.split(",")]
    formats = [f.strip().lower() for f in args.format.split(",")]
    cameras = ["front", "left", "right"]
    with tempfile.TemporaryDirectory(prefix="bench_chain_ab_") as tmp:
        config = bench_chain.load_config(args.config)
        scratch = Path(args.scratch) if args.scratch else Path(tmp) / "scratch"
        render_args = argparse.Namespace(participant="P01")
        takes = bench_chain.render(render_args, config, cameras, sizes, formats, scratch)
        trees = {
            args.against: load_tree(export(args.against, Path(tmp) / "against")),
            "this tree": load_tree(ROOT),
        }
        jobs = {
            (key, camera): {
                name: chain_factory(modules, camera, sized, key[0][0])
                for name, modules in trees.items()
            }
            for key, (_take, sized) in takes.items()
            for camera in cameras
        }
        runs: dict = {}
        for repeat in range(args.repeats):
            for (key, camera), sides in jobs.items():
                source = bench_chain.camera_source(takes[key][0], camera)
                names = list(sides) if repeat % 2 == 0 else list(sides)[::-1]
                for name in names:
                    chain, new_identify = sides[name]
                    clock = bench_chain.CLOCKS[args.clock]
                    decode, chained, _ = bench_chain.time_once(source, chain, new_identify, clock)
                    runs.setdefault((key, camera, name), []).append((decode, chained))
    print(
        f"chain / decode, {args.clock} clock, medians of {args.repeats} repeats, mean over "
        f"cameras (the chain's own ms per frame); cv2 {cv2.__version__}, 1 thread"
    )
    for fmt in formats:
        for name in trees:
            cells = []
            for size in sizes:
                timings = [np.array(runs[(size, fmt), camera, name]) for camera in cameras]
                ratio = np.mean([np.median(t[:, 1] / t[:, 0]) for t in timings])
                own = np.mean([np.median(t[:, 1] - t[:, 0]) for t in timings])
                cells.append(f"{size[0]}x{size[1]} {ratio:.3f} ({own:.2f} ms)")
            print(f"{fmt:5} {name:>10}: " + "   ".join(cells))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
