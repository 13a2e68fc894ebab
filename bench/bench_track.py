"""Benchmark of the tracking stage (issue 3) on the demo study's simulated raw data.

    .venv/bin/python bench/bench_track.py [--participant P02] [--workers 2] [--skip-accuracy]

1. Throughput: `track_camera` over every take and camera of one participant, `--workers`
   processes; frames/s of the whole stage (read + undistort + threshold + blobs + identify +
   masks + QC outputs).
2. Memory: peak RSS (resource.getrusage in a child process) of tracking one take vs the same
   take's frames repeated 10 times (symlinks in a temp folder); it must not grow with length.
3. Merged side-view markers (4+6+8, 5+7+9 left; 8+10+12, 9+11+13 right): error of the
   estimated u displacement from neutral against the simulator's projected dome centre
   (truth u_proj minus its frame-0 value, undistorted with P=K), in px and in % of the
   marker's u range of motion over all takes; plus, per camera, swaps, found-% and centroid
   RMSE (against the visible region's centroid, undistorted with P=K) of the separated markers
   (visible, touching no other).

Calibration: the simulator's true K and distortion (truth cameras.yaml), so the numbers are the
tracker's alone. Reads results/demo (read-only); writes only to a temp folder.
"""

from __future__ import annotations

import argparse
import csv
import multiprocessing
import resource
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np
import yaml

PROJECT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(PROJECT))

from vtukit.capture.track import track_camera  # noqa: E402
from vtukit.capture.tracker import camera_template  # noqa: E402
from vtukit.capture.tracks import read_tracks  # noqa: E402
from vtukit.core.config import load_config  # noqa: E402
from vtukit.core.layout import load_layout  # noqa: E402

DEMO = PROJECT / "results" / "demo"
CAMERAS = ("front", "left", "right")
SIDE = ("left", "right")


def calibration_file(participant: str, camera: str, folder: Path) -> Path:
    cams = yaml.safe_load((DEMO / "truth" / participant / "cameras.yaml").read_text())
    cam = cams[camera]
    path = folder / f"{camera}.yaml"
    path.write_text(yaml.safe_dump({"K": cam["K"], "dist": cam["dist"], "image_size": cam["size"]}))
    return path


def track_one(job: tuple[str, Path, str, str, str]) -> tuple[str, str, int, Path]:
    """Track one take and camera into a temp folder; returns (take, camera, frames, tracks)."""
    participant, take_dir, camera, out, merged = job
    config = load_config(PROJECT / "config" / "config.yaml")
    config.setdefault("track", {})["merged"] = merged
    out_dir = Path(out) / take_dir.name / camera
    out_dir.mkdir(parents=True, exist_ok=True)
    cal = calibration_file(participant, camera, out_dir)
    summary = track_camera(
        config, participant, take_dir, camera, cal,
        out_dir / "tracks.csv", out_dir / "masks", out_dir / "qc",
    )  # fmt: skip
    return take_dir.name, camera, summary.frames, out_dir / "tracks.csv"


def takes_of(participant: str) -> list[Path]:
    return sorted(p for p in (DEMO / "raw" / participant / "takes").iterdir() if p.is_dir())


def throughput(participant: str, workers: int, out: Path) -> tuple[float, int, list]:
    jobs = [
        (participant, take, camera, str(out), "estimate")
        for take in takes_of(participant)
        for camera in CAMERAS
    ]
    start = time.perf_counter()
    with multiprocessing.get_context("fork").Pool(workers) as pool:
        done = pool.map(track_one, jobs, chunksize=1)
    seconds = time.perf_counter() - start
    return seconds, sum(d[2] for d in done), done


# ----------------------------------------------------------------------------- memory


def _peak_rss_child(job, queue) -> None:
    track_one(job)
    queue.put(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)  # KiB -> MiB


def peak_rss(job) -> float:
    ctx = multiprocessing.get_context("spawn")  # a fresh interpreter: its own peak
    queue = ctx.Queue()
    child = ctx.Process(target=_peak_rss_child, args=(job, queue))
    child.start()
    value = queue.get()
    child.join()
    return float(value)


def repeated_take(take_dir: Path, camera: str, times: int, folder: Path) -> Path:
    """A take folder whose camera frames are the original's `times` times over (symlinks)."""
    frames = sorted((take_dir / camera).iterdir())
    target = folder / f"{take_dir.name}_x{times}" / camera
    target.mkdir(parents=True)
    for n in range(times * len(frames)):
        src = frames[n % len(frames)]
        (target / f"{n:06d}{src.suffix}").symlink_to(src)
    return target.parent


def memory(participant: str, take: str, camera: str, out: Path) -> list[tuple[str, int, float]]:
    take_dir = DEMO / "raw" / participant / "takes" / take
    long_dir = repeated_take(take_dir, camera, 10, out / "long")
    rows = []
    for label, folder in (("short", take_dir), ("10x", long_dir)):
        n = len(list((folder / camera).iterdir()))
        rss = peak_rss((participant, folder, camera, str(out / "rss" / label), "estimate"))
        rows.append((label, n, rss))
    return rows


# ----------------------------------------------------------------------------- accuracy


def truth_uv(participant: str, take: str, camera: str, columns: tuple[str, str]) -> np.ndarray:
    """(frames, 17, 2) truth pixels undistorted with P=K (NaN where the column is empty)."""
    cams = yaml.safe_load((DEMO / "truth" / participant / "cameras.yaml").read_text())
    path = DEMO / "truth" / participant / "takes" / take / f"pixels_{camera}.csv"
    rows = list(csv.DictReader(path.open()))
    uv = np.full((max(int(r["frame"]) for r in rows) + 1, 17, 2), np.nan)
    for r in rows:
        if r[columns[0]]:
            uv[int(r["frame"]), int(r["marker"]) - 1] = float(r[columns[0]]), float(r[columns[1]])
    flat = uv.reshape(-1, 1, 2)
    ok = ~np.isnan(flat[:, 0, 0])
    K, dist = np.array(cams[camera]["K"]), np.array(cams[camera]["dist"])
    flat[ok] = cv2.undistortPoints(flat[ok], K, dist, P=K)
    return flat.reshape(uv.shape)


def track_grid(tracks: dict, ids: tuple[int, ...], frames: int) -> tuple[np.ndarray, np.ndarray]:
    uv = np.full((frames, 17, 2), np.nan)
    status = np.full((frames, 17), "", dtype=object)
    for f, m, u, v, s in zip(tracks["frame"], tracks["marker"], tracks["u"], tracks["v"],
                             tracks["status"], strict=True):  # fmt: skip
        uv[f, m - 1], status[f, m - 1] = (u, v), s
    return uv, status


def separated(vis: np.ndarray, area: np.ndarray) -> np.ndarray:
    """Visible markers whose discs touch no other visible one (as tests/test_track.py)."""
    radius = np.sqrt(area / np.pi)
    d = np.linalg.norm(vis[:, :, None] - vis[:, None], axis=-1)
    touching = d < radius[:, :, None] + radius[:, None] + 1.0
    touching[:, np.arange(17), np.arange(17)] = False
    return ~np.isnan(vis[..., 0]) & ~np.nan_to_num(touching).any(-1)


def truth_area(participant: str, take: str, camera: str) -> np.ndarray:
    path = DEMO / "truth" / participant / "takes" / take / f"pixels_{camera}.csv"
    rows = list(csv.DictReader(path.open()))
    area = np.zeros((max(int(r["frame"]) for r in rows) + 1, 17))
    for r in rows:
        area[int(r["frame"]), int(r["marker"]) - 1] = float(r["area"] or 0)
    return area


def accuracy(participant: str, done: list) -> dict:
    layout = load_layout(PROJECT / "config" / "markers.yaml")
    per_marker: dict[tuple[str, int], list] = {}
    ranges: dict[tuple[str, int], list] = {}
    swaps = {c: 0 for c in CAMERAS}
    found, wanted = dict(swaps), dict(swaps)
    centroid_errors: dict[str, list] = {c: [] for c in CAMERAS}
    for take, camera, _, tracks_csv in done:
        ids = camera_template(layout, camera).ids
        proj = truth_uv(participant, take, camera, ("u_proj", "v_proj"))
        vis = truth_uv(participant, take, camera, ("u", "v"))
        sep = separated(vis, truth_area(participant, take, camera))
        uv, status = track_grid(read_tracks(tracks_csv), ids, len(proj))
        for m in ids:
            i = m - 1
            true_du = proj[:, i, 0] - proj[0, i, 0]
            ranges.setdefault((camera, m), []).append(true_du)
            est = (status[:, i] == "filled") & (camera in SIDE)
            located = np.flatnonzero(np.isfinite(uv[:, i, 0]))
            if est.any() and len(located):
                # displacement from the first frame that locates the marker (frame 0, unless
                # the marker is missing there)
                ref = located[0]
                est_du = uv[:, i, 0] - uv[ref, i, 0]
                ref_du = proj[:, i, 0] - proj[ref, i, 0]
                per_marker.setdefault((camera, m), []).append(est_du[est] - ref_du[est])
            seen = status[:, i] == "seen"
            wanted[camera] += int(sep[:, i].sum())
            found[camera] += int((seen & sep[:, i]).sum())
            for f in np.flatnonzero(seen & sep[:, i]):
                swaps[camera] += int(np.nanargmin(np.linalg.norm(vis[f] - uv[f, i], axis=1)) != i)
            ok = seen & sep[:, i]
            centroid_errors[camera].append(np.linalg.norm(uv[ok, i] - vis[ok, i], axis=1))
    table = {}
    for key, errors in sorted(per_marker.items()):
        err = np.concatenate(errors)
        motion = float(np.ptp(np.concatenate(ranges[key])))
        rmse = float(np.sqrt(np.mean(err**2)))
        table[key] = (len(err), rmse, float(np.max(np.abs(err))), motion, 100 * rmse / motion)
    rmse = {c: float(np.sqrt(np.mean(np.concatenate(e) ** 2))) for c, e in centroid_errors.items()}
    return {"table": table, "swaps": swaps, "found": found, "wanted": wanted, "rmse": rmse}


# ----------------------------------------------------------------------------- main


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--participant", default="P02")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--rss-take", default="w_map_1")
    parser.add_argument("--rss-camera", default="left")
    parser.add_argument("--skip-accuracy", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench_track_") as tmp:
        out = Path(tmp)
        seconds, frames, done = throughput(args.participant, args.workers, out / "all")
        rate = frames / seconds
        print(f"tracking stage, {args.participant}: {len(done)} take-cameras, {frames} frames, "
              f"{args.workers} workers: {seconds:.1f} s = {rate:.1f} frames/s")  # fmt: skip
        print(f"\npeak RSS ({args.rss_take}/{args.rss_camera})\n  take    frames  peak RSS MiB")
        for label, n, rss in memory(args.participant, args.rss_take, args.rss_camera, out):
            print(f"  {label:6s} {n:7d}  {rss:12.1f}")
        if args.skip_accuracy:
            return
        result = accuracy(args.participant, done)
        print("\nmerged side-view markers: estimated u displacement from neutral vs truth")
        print("  camera marker frames  RMSE px  max px  u range px  RMSE % of range")
        for (camera, m), (n, rmse, worst, motion, pct) in result["table"].items():
            print(f"  {camera:6s} {m:6d} {n:6d} {rmse:8.2f} {worst:7.2f} {motion:11.1f} {pct:9.1f}")
        for camera in CAMERAS:
            found, wanted = result["found"][camera], max(result["wanted"][camera], 1)
            print(f"  separated markers, {camera}: {result['swaps'][camera]} swaps, "
                  f"{100 * found / wanted:.2f} % found ({found}/{wanted}), centroid RMSE "
                  f"{result['rmse'][camera]:.3f} px")  # fmt: skip


if __name__ == "__main__":
    main()
