"""The simulator's renderer, today's (git BASELINE) against this tree's, side by side (issue 15).

    .venv/bin/python bench/bench_render.py [--frames 30] [--take w_map_1] [--baseline 8b2875f]
                                           [--takes w_map_1 ...]

1. Per stage, ms of CPU per 640x480 frame (time.process_time, one thread for OpenCV and BLAS:
   what one single-process job spends), medians over the take's frames and the three cameras,
   the two renderers interleaved frame by frame (the order alternating), so that load from
   other jobs on the machine hits both alike: face raster, face shading, marker ray casting,
   compositing, pixel truth, sensor noise, and the frame's encode (float -> 8 bit + PNG, and
   JPEG for the demo's format), with the ratio old / new.
2. Agreement: the frames before noise, max / mean absolute difference (0-255 scale); the pixel
   truth (visible-region centroids, areas, visibility, touching pairs) against today's.
3. Determinism: the same seed renders byte-identical frames.
4. With --takes: `simulate_take` of those takes (one camera folder per camera, files written),
   seconds of CPU per take in a fresh interpreter each, today's package (git archive of
   BASELINE, its config: PNG) against this tree's (its config, e.g. JPEG), interleaved.

Today's renderer is read from git (`git show BASELINE:vtukit/sim/render.py`) into a module
of its own; nothing of it is kept in the repository.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy: one core, as a job gets
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import types  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

PROJECT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(PROJECT))

from vtukit.capture import frames  # noqa: E402
from vtukit.core.config import load_config  # noqa: E402
from vtukit.sim import render as new_render  # noqa: E402
from vtukit.sim.articulation import articulate, plan_timing  # noqa: E402
from vtukit.sim.simulate import _subframe_positions, rng_for, session  # noqa: E402
from vtukit.speech.study import take_spec  # noqa: E402

BASELINE = "8b2875f"
STAGES = ("raster", "shade", "markers", "composite", "truth", "noise", "png", "jpg")


def git_module(commit: str, path: str, name: str) -> types.ModuleType:
    """The module at `path` as of `commit`, loaded under `name` (its imports: this tree's)."""
    source = subprocess.run(
        ["git", "-C", str(PROJECT), "show", f"{commit}:{path}"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    module = types.ModuleType(name)
    module.__file__ = f"{commit}:{path}"
    sys.modules[name] = module
    exec(compile(source, module.__file__, "exec"), module.__dict__)
    return module


def take_poses(config: dict, participant: str, take: str, frames_wanted: int) -> np.ndarray:
    """Sub-frame marker poses (frames, s, n, 3) of a demo take, as simulate_take draws them."""
    sim = config["simulate"]
    ses = session(config, participant)
    spec = take_spec(config, take)
    rng = rng_for(sim["seed"], participant, "take", spec.take)
    segments = plan_timing([list(w) for w in spec.words], ses.speaker, rng)
    positions = articulate(
        segments, float(config["fps"]), ses.speaker, rng, sim["neutral_frames"],
        sim["coarticulation"],
    )  # fmt: skip
    poses = _subframe_positions(positions, sim["motion_blur_subframes"])
    step = max(1, len(poses) // frames_wanted)
    return poses[::step][:frames_wanted]


def old_encode(image: np.ndarray, fmt: str) -> bytes:
    """Today's write_frame: clip, round to 8 bits, OpenCV's default PNG (or JPEG 95, 4:2:0)."""
    eight_bit = np.round(np.clip(image, 0.0, 1.0) * 255.0).astype(np.uint8)
    params = [cv2.IMWRITE_JPEG_QUALITY, 95] if fmt == "jpg" else []
    return cv2.imencode(f".{fmt}", eight_bit, params)[1].tobytes()


def new_encode(image: np.ndarray, fmt: str, jpeg_quality: int = 94) -> bytes:
    """This tree's write_frame, to bytes (JPEG: 4:4:4, the demo config's quality)."""
    clipped = np.clip(image, 0.0, 1.0)
    eight_bit = cv2.convertScaleAbs(clipped, alpha=255.0)
    jpeg = [cv2.IMWRITE_JPEG_QUALITY, jpeg_quality]
    jpeg += [cv2.IMWRITE_JPEG_SAMPLING_FACTOR, frames.JPEG_CHROMA["444"]]
    params = jpeg if fmt == "jpg" else frames.PNG_PARAMS
    return cv2.imencode(f".{fmt}", eight_bit, params)[1].tobytes()


def staged_render(module, scene, camera, poses, rng, config, encode) -> tuple[dict, dict]:
    """FaceScene.render taken apart into its stages: CPU seconds per stage, and the results."""
    sim = config["simulate"]
    times, clock = {}, time.process_time
    t = clock()
    displacement = poses - scene.neutral
    raster = scene._rasterise(camera, scene.deformed_vertices(displacement.mean(0)))
    times["raster"], t = clock() - t, clock()
    image = scene._shade_face(camera, raster)
    times["shade"], t = clock() - t, clock()
    caster = module._MarkerCaster(scene, camera, raster, poses, displacement, sim["supersample"])
    times["markers"], t = clock() - t, clock()
    caster.composite(image)
    times["composite"], t = clock() - t, clock()
    visible = caster.area >= module.MIN_VISIBLE_AREA_PX
    touching = caster.touching(visible)
    projected = np.mean([camera.project(p) for p in poses], axis=0)
    times["truth"], t = clock() - t, clock()
    clean = image.copy()
    t = clock()
    module.add_sensor_noise(image, sim["noise_sigma"] / 255.0, rng)
    times["noise"], t = clock() - t, clock()
    png = encode(image, "png")
    times["png"], t = clock() - t, clock()
    encode(image, "jpg")
    times["jpg"] = clock() - t
    result = {
        "clean": clean, "png": png, "visible": visible, "touching": touching,
        "area": caster.area, "centroid": caster.centroid, "projected": projected,
    }  # fmt: skip
    return times, result


def compare(old: dict, new: dict, worst: dict) -> None:
    diff = np.abs(old["clean"].astype(np.float64) - new["clean"]) * 255.0
    worst["pixel_max"] = max(worst["pixel_max"], float(diff.max()))
    worst["pixel_mean"] = max(worst["pixel_mean"], float(diff.mean()))
    same = old["visible"] == new["visible"]
    worst["visibility_differs"] += int((~same).sum())
    both = old["visible"] & new["visible"]
    if both.any():
        shift = np.abs(old["centroid"][both] - new["centroid"][both]).max()
        worst["centroid_max_px"] = max(worst["centroid_max_px"], float(shift))
    worst["area_max_px"] = max(worst["area_max_px"], float(np.abs(old["area"] - new["area"]).max()))
    worst["touching_differs"] += int(old["touching"] != new["touching"])


def bench_stages(args, config: dict, old_module) -> None:
    ses = session(config, args.participant)
    poses = take_poses(config, args.participant, args.take, args.frames)
    scenes = {
        "old": old_module.FaceScene(ses.layout, ses.speaker.neutral_mm, ses.appearance),
        "new": new_render.FaceScene(ses.layout, ses.speaker.neutral_mm, ses.appearance),
    }
    modules = {"old": old_module, "new": new_render}
    encoders = {"old": old_encode, "new": new_encode}
    samples = {k: {s: [] for s in (*STAGES, "total_png", "total_jpg")} for k in modules}
    worst = dict.fromkeys(("pixel_max", "pixel_mean", "centroid_max_px", "area_max_px"), 0.0) | {
        "visibility_differs": 0,
        "touching_differs": 0,
    }
    for camera in ses.cameras.values():  # warm-up: per-camera caches of both
        for key in modules:
            staged_render(modules[key], scenes[key], camera, poses[0], np.random.default_rng(0),
                          config, encoders[key])  # fmt: skip
    for f, pose in enumerate(poses):
        for name, camera in ses.cameras.items():
            order = ("old", "new") if (f + len(name)) % 2 else ("new", "old")
            results = {}
            for key in order:
                rng = np.random.default_rng([f, len(name)])
                times, results[key] = staged_render(
                    modules[key], scenes[key], camera, pose, rng, config, encoders[key]
                )
                for stage, seconds in times.items():
                    samples[key][stage].append(seconds)
                render = sum(times[s] for s in STAGES if s not in ("png", "jpg"))
                samples[key]["total_png"].append(render + times["png"])
                samples[key]["total_jpg"].append(render + times["jpg"])
            compare(results["old"], results["new"], worst)
    n = len(poses) * len(ses.cameras)
    print(f"\n{args.take} ({args.participant}), {n} frames x 2 renderers, CPU ms per frame, median")
    print(f"{'stage':12s} {'today':>8s} {'new':>8s} {'ratio':>7s}")
    for stage in (*STAGES, "total_png", "total_jpg"):
        old_ms = 1000 * float(np.median(samples["old"][stage]))
        new_ms = 1000 * float(np.median(samples["new"][stage]))
        print(f"{stage:12s} {old_ms:8.2f} {new_ms:8.2f} {old_ms / max(new_ms, 1e-9):7.2f}")
    print("(total_png / total_jpg: every stage but the other format's encode; target <= 25 ms)")
    print("agreement before noise (0-255 scale) and pixel truth, worst over the frames:")
    print("  " + ", ".join(f"{k} {v:.4g}" for k, v in worst.items()))
    check_determinism(scenes["new"], ses.cameras, poses[len(poses) // 2], config)


def check_determinism(scene, cameras, pose, config: dict) -> None:
    encoded = []
    for _ in range(2):
        rng = np.random.default_rng(2015)
        out = [scene.render(c, pose, rng, supersample=config["simulate"]["supersample"])
               for c in cameras.values()]  # fmt: skip
        encoded.append([new_encode(r.image, "png") for r in out])
    print(f"determinism: same seed, byte-identical PNGs of 3 cameras: {encoded[0] == encoded[1]}")


SIMULATE_ONE = """
import sys, time
from pathlib import Path
from vtukit.core.config import load_config
from vtukit.sim.simulate import simulate_take
from vtukit.speech.study import take_spec
config = load_config(sys.argv[1])
out = Path(sys.argv[3])
start = time.process_time()
simulate_take(config, "P01", take_spec(config, sys.argv[2]), out / "raw", out / "truth")
print(time.process_time() - start)
"""


def bench_takes(takes: list[str], baseline: str, repeats: int) -> None:
    """simulate_take per take: today's package and config (PNG) vs this tree's, interleaved."""
    with tempfile.TemporaryDirectory() as tmp:
        old_tree = Path(tmp) / "old"
        old_tree.mkdir()
        archive = subprocess.run(
            ["git", "-C", str(PROJECT), "archive", baseline, "vtukit", "config", "schemas"],
            capture_output=True, check=True,
        ).stdout  # fmt: skip
        subprocess.run(["tar", "-x", "-C", str(old_tree)], input=archive, check=True)
        trees = {"old": old_tree, "new": PROJECT}
        seconds: dict[str, list[float]] = {"old": [], "new": []}
        sizes: dict[str, int] = {}
        for r in range(repeats):
            for take in takes:
                for key in ("old", "new") if r % 2 == 0 else ("new", "old"):
                    out = Path(tmp) / f"{key}_{take}_{r}"
                    tree = trees[key]
                    env = {**os.environ, "PYTHONPATH": str(tree)}
                    done = subprocess.run(
                        [sys.executable, "-c", SIMULATE_ONE, str(tree / "config" / "config.yaml"),
                         take, str(out)],
                        capture_output=True, text=True, check=True, cwd=tree, env=env,
                    )  # fmt: skip
                    seconds[key].append(float(done.stdout.split()[-1]))
                    raw = out / "raw"
                    sizes[key] = sum(p.stat().st_size for p in raw.rglob("*") if p.is_file())
        old_s, new_s = (float(np.median(seconds[k])) for k in ("old", "new"))
        old_mb, new_mb = sizes["old"] / 1e6, sizes["new"] / 1e6
        print(
            f"\nsimulate_take {', '.join(takes)}: CPU s per take (median of "
            f"{repeats * len(takes)}): today {old_s:.2f}, new {new_s:.2f}, ratio "
            f"{old_s / new_s:.2f}; raw MB of the last take: today {old_mb:.1f}, new {new_mb:.1f}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=str(PROJECT / "config" / "config.yaml"))
    parser.add_argument("--participant", default="P01")
    parser.add_argument("--take", default="w_map_1")
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--baseline", default=BASELINE)
    parser.add_argument("--takes", nargs="*", default=[])
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    cv2.setNumThreads(1)
    config = load_config(args.config)
    old_module = git_module(args.baseline, "vtukit/sim/render.py", "render_baseline")
    bench_stages(args, config, old_module)
    if args.takes:
        bench_takes(args.takes, args.baseline, args.repeats)


if __name__ == "__main__":
    main()
