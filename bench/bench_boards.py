"""The simulator's calibration-board views: a git revision's renderer against this tree's, side
by side (every pixel sampled 4x4 there, only the pixels near a printed edge here).

    .venv/bin/python bench/bench_boards.py [--sizes 640x480,1920x1080,3840x2160]
        [--baseline a0ad372] [--views 4] [--board chessboard|charuco]

Per size, a front and a left camera (focal length scaled with the height) and `--views` poses
of each (good ones, then a cut-off one), rendered by both renderers one after the other in
alternating order: median CPU seconds per view (time.process_time, one thread), peak traced
memory of a view (tracemalloc, numpy's arrays included; the baseline's ray cache counts when it
is built), and whether the two views are byte-identical. The baseline's render.py is read from
git into a module of its own (its imports: this tree's).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy: one core, as a job gets

import argparse  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench_render import git_module  # noqa: E402

from vtukit.capture.calibrate import charuco_board  # noqa: E402
from vtukit.sim import render  # noqa: E402
from vtukit.sim.optics import build_rig  # noqa: E402

BASELINE = "a0ad372"  # the last revision that sampled every pixel
CHARUCO = {"board": "charuco", "square_mm": 10.0, "squares": [10, 7], "marker_mm": 7.0}


def draw(module, kind: str, camera, pose, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    if kind == "charuco":
        return module.render_charuco(camera, charuco_board(CHARUCO), pose, rng)
    return module.render_chessboard(camera, 9, 6, 10.0, pose, rng)


def measured(module, kind: str, camera, pose, seed: int) -> tuple[np.ndarray, float, float]:
    """(view, CPU s, peak traced MB) of one view."""
    tracemalloc.start()
    start = time.process_time()
    image = draw(module, kind, camera, pose, seed)
    seconds = time.process_time() - start
    peak = tracemalloc.get_traced_memory()[1] / 2**20
    tracemalloc.stop()
    return image, seconds, peak


def bench_size(old, size: tuple[int, int], kind: str, views: int) -> None:
    focal = 1300.0 * size[1] / 480
    front, left = {"azimuth_deg": 0, "focal_px": focal}, {"azimuth_deg": -90, "focal_px": focal}
    rig = {"resolution": list(size), "cameras": {"front": front, "left": left}}
    cameras = build_rig(rig, np.random.default_rng(1))
    times = {"baseline": [], "this tree": []}
    peaks = {"baseline": [], "this tree": []}
    identical = 0
    for c, camera in enumerate(cameras.values()):
        poses = render.chessboard_poses(
            camera, views - 1, 1, np.random.default_rng(c), 9, 6, 10.0, n_cut_off=1
        )
        for k, (rvec, tvec, _) in enumerate(poses):
            order = [("baseline", old), ("this tree", render)]
            images = {}
            for name, module in order if k % 2 == 0 else order[::-1]:
                images[name], seconds, peak = measured(module, kind, camera, (rvec, tvec), k)
                times[name].append(seconds)
                peaks[name].append(peak)
            identical += np.array_equal(images["baseline"], images["this tree"])
    n = len(times["baseline"])
    old_s, new_s = np.median(times["baseline"]), np.median(times["this tree"])
    print(
        f"{kind} {size[0]}x{size[1]}: baseline {old_s:.2f} s, {max(peaks['baseline']):.0f} MB; "
        f"this tree {new_s:.2f} s, {max(peaks['this tree']):.0f} MB a view "
        f"({old_s / new_s:.1f}x faster); byte-identical {identical} of {n}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="640x480,1920x1080")
    parser.add_argument("--baseline", default=BASELINE)
    parser.add_argument("--views", type=int, default=4)
    parser.add_argument("--board", choices=("chessboard", "charuco"), default="chessboard")
    args = parser.parse_args()
    cv2.setNumThreads(1)
    old = git_module(args.baseline, "vtukit/sim/render.py", "baseline_render")
    for size in args.sizes.split(","):
        bench_size(old, tuple(int(v) for v in size.split("x")), args.board, args.views)


if __name__ == "__main__":
    main()
