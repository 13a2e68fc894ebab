"""3D reconstruction accuracy on a simulated study, orthogonal vs triangulate, per axis (issue 4).

Usage: .venv/bin/python bench/bench_reconstruct.py [--config config/config.yaml]
       [--results results] [--participant P01 ...] [--take TAKE ...] [--pixels truth]
       [--status seen[,filled]] [--per-marker]
Reads the study's tracks (results/<p>/tracks/<take>/<camera>.csv) and calibrations; stereo files
results/<p>/calibration/stereo_front_<side>.yaml are used if present, else computed here. Truth
from <truth_dir>/<p>/takes/<take>/markers.csv.
--pixels truth: instead of the tracker's output, the simulator's pixel truth (visible-region
centroids, undistorted with the true lens) and the true rig: the geometry's own error, without
tracking or calibration error (needs only the simulated raw + truth, no results).

Metric (issue 4): per take, marker and axis, the RMSE of the lip-relative translation over the
frames whose status is `seen`, as % of that marker-axis's range of motion in the truth (max - min
over the take); reported as the median over all marker-axes of all takes, per axis. Targets:
orthogonal <= 2 %, triangulate <= 1 % (Moore et al. 2022: 2.0 % of ROM median, DLC + Anipose).
--status seen,filled: the same metric over the frames whose status is any of those (the tracker's
`filled` estimates of merged blobs included). --per-marker: the metric per marker and axis (median
over takes), to see which markers and axes carry the error.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import yaml

from vtukit.capture.stereo import (
    Intrinsics,
    load_stereo,
    stereo_calibrate,
    stereo_options,
    write_stereo,
)
from vtukit.core.config import load_config, resolve
from vtukit.core.layout import load_layout
from vtukit.core.lipscale import lip_scale, to_lip_relative
from vtukit.motion3d.camera_tracks import FRONT
from vtukit.motion3d.neutral import divisor
from vtukit.motion3d.reconstruct import load_take, reconstruct
from vtukit.motion3d.triangulate import make_rig
from vtukit.sim.truth import (
    pose_error,
    read_truth,
    rom_rmse_percent,
    tracks_from_truth_pixels,
    true_relative_pose,
)

MODES = ("orthogonal", "triangulate")
TARGET = {"orthogonal": 2.0, "triangulate": 1.0}


def stereo_files(config, results: Path, participant: str, scratch: Path) -> dict[str, Path]:
    """Existing stereo YAMLs, or fresh ones from the raw extrinsic views; prints truth errors."""
    files = {}
    calibration = results / participant / "calibration"
    cameras_yaml = Path(config["truth_dir"]) / participant / "cameras.yaml"
    for side in [c for c in config["cameras"] if c != FRONT]:
        path = calibration / f"stereo_{FRONT}_{side}.yaml"
        if not path.is_file():
            extrinsics = Path(config["data_dir"]) / participant / "calibration" / "extrinsics"
            result = stereo_calibrate(
                extrinsics / FRONT, extrinsics / side,
                Intrinsics.load(calibration / f"{FRONT}.yaml"),
                Intrinsics.load(calibration / f"{side}.yaml"),
                (FRONT, side), **stereo_options(config["calibration"]),
            )  # fmt: skip
            path = scratch / f"{participant}_stereo_{FRONT}_{side}.yaml"
            write_stereo(path, result)
        files[side] = path
        error = pose_error(*load_stereo(path), *true_relative_pose(cameras_yaml, FRONT, side))
        print(
            f"  stereo {FRONT}+{side}: rotation {error['rotation_deg']:.3f} deg, translation "
            f"{error['translation_mm']:.2f} mm ({error['translation_pct']:.2f} % of baseline)"
        )
    return files


def takes_with_tracks(results: Path, participant: str, cameras: list[str]) -> list[str]:
    root = results / participant / "tracks"
    if not root.is_dir():
        return []
    return sorted(
        t.name for t in root.iterdir() if all((t / f"{c}.csv").is_file() for c in cameras)
    )


def truth_pixel_takes(config, participant: str) -> list[str]:
    root = Path(config["truth_dir"]) / participant / "takes"
    return sorted(t.name for t in root.iterdir() if (t / "markers.csv").is_file())


def _truth_inputs(config, layout, participant: str, take: str):
    """Tracks from the pixel truth and the true rig (front camera at the origin)."""
    truth = Path(config["truth_dir"]) / participant
    cameras = yaml.safe_load((truth / "cameras.yaml").read_text())
    tracks = {
        c: tracks_from_truth_pixels(
            truth / "takes" / take / f"pixels_{c}.csv",
            np.array(cameras[c]["K"]),
            np.array(cameras[c]["dist"]),
            layout,
            c,
        )  # fmt: skip
        for c in config["cameras"]
    }
    sides = [c for c in config["cameras"] if c != FRONT]
    poses = {s: true_relative_pose(truth / "cameras.yaml", FRONT, s) for s in sides}
    rig = make_rig({c: np.array(cameras[c]["K"]) for c in config["cameras"]}, poses)
    return tracks, rig


def _take_inputs(config, layout, results, participant, take, stereo, pixels):
    """(tracks, rig) of a take: the tracker's output and calibrations, or the pixel truth."""
    if pixels == "truth":
        return _truth_inputs(config, layout, participant, take)
    cameras = config["cameras"]
    tracks = {c: results / participant / "tracks" / take / f"{c}.csv" for c in cameras}
    calibrations = {c: results / participant / "calibration" / f"{c}.yaml" for c in cameras}
    return load_take(tracks, layout, calibrations, stereo)


def bench_take(
    config, layout, results, participant, take, stereo, pixels, use=("seen",)
) -> dict[str, dict]:
    _, truth_mm = read_truth(
        Path(config["truth_dir"]) / participant / "takes" / take / "markers.csv", layout
    )
    # the truth's lip-relative units under this tree's lip scale definition (core.lipscale), so
    # truth simulated before a change of definition still compares like with like
    truth_rel = to_lip_relative(truth_mm, layout)
    tracks, rig = _take_inputs(config, layout, results, participant, take, stereo, pixels)
    out = {}
    for mode in MODES:
        start = time.perf_counter()
        result = reconstruct(tracks, layout, mode, rig, take)
        seconds = time.perf_counter() - start
        out[mode] = {
            "percent": per_axis_percent(result, truth_rel, use),
            "seen": float((result.status == "seen").mean()),
            "filled": float((result.status == "filled").mean()),
            "z_seen": float((_z_status(result) == "seen").mean()),
            "z_filled": float((_z_status(result) == "filled").mean()),
            "seconds": seconds,
            "reproj": result.extra.get("reproj_px"),
            "mm_error": _mm_error(result, truth_mm),
            "scale_gaps": result.scale_gaps,
            "scale_completed": result.scale_completed,
            "scale_source": getattr(result, "scale_source", {}),
        }
        centroids = reconstruct(tracks, layout, mode, rig, take, dome_bases=False)
        out[mode]["centroids"] = per_axis_percent(centroids, truth_rel, use)
    out["triangulate"]["true_scale"] = _true_scale_percent(
        config, layout, participant, result, truth_rel, use
    )
    return out


def _z_status(result) -> np.ndarray:
    """z's own status (issue 10), or the marker's where the tree has none."""
    return (
        getattr(result, "z_status", None)
        if getattr(result, "z_status", None) is not None
        else result.status
    )


def per_axis_percent(result, truth_rel: np.ndarray, use) -> np.ndarray:
    """(n, 3) rom_rmse_percent with x, y over their status's frames and z over z's."""
    xy = rom_rmse_percent(result.relative, result.status, truth_rel, use)
    z = rom_rmse_percent(result.relative, _z_status(result), truth_rel, use)
    return np.concatenate([xy[:, :2], z[:, 2:]], axis=1)


def _true_scale_percent(config, layout, participant, result, truth_rel, use) -> np.ndarray:
    """% of ROM of the triangulated mm translation divided by the truth's neutral lip scale:
    what is left when the scale measured on the (dome-centroid) neutral frame is not used."""
    speaker = yaml.safe_load((Path(config["truth_dir"]) / participant / "speaker.yaml").read_text())
    # the speaker's neutral under this tree's lip scale definition (as truth_rel in bench_take)
    neutral = np.array([speaker["neutral_mm"][i] for i in layout.ids], dtype=float)
    scale = lip_scale(neutral, layout).as_dict()
    mm = np.stack([result.extra[k] for k in ("x_mm", "y_mm", "z_mm")], axis=-1)
    relative = mm / divisor(scale, layout)
    return per_axis_percent(replace(result, relative=relative), truth_rel, use)


def _mm_error(result, truth_mm: np.ndarray) -> np.ndarray | None:
    """(3,) RMSE in mm of the neutral-relative translation (triangulate), head-frame truth."""
    if "x_mm" not in result.extra:
        return None
    estimate = np.stack([result.extra[k] for k in ("x_mm", "y_mm", "z_mm")], axis=-1)
    n = min(len(estimate), len(truth_mm))
    seen = (result.status[:n] == "seen")[..., None]
    error = np.where(seen, estimate[:n] - (truth_mm[:n] - truth_mm[0]), np.nan)
    return np.sqrt(np.nanmean(error**2, axis=(0, 1)))


def report_per_marker(rows: dict[str, list[dict]], layout) -> None:
    """Per marker and axis: median over takes of the % of ROM, both modes side by side."""
    print("\nper marker: % of ROM (median over takes), orthogonal x y z | triangulate x y z")
    stacks = {m: np.stack([r["percent"] for r in rows[m]]) for m in MODES}  # (takes, n, 3)
    with np.errstate(all="ignore"):
        medians = {m: np.nanmedian(stacks[m], axis=0) for m in MODES}
    for j, (marker, name) in enumerate(zip(layout.ids, layout.names, strict=True)):
        cells = " | ".join(" ".join(f"{v:6.2f}" for v in medians[m][j]) for m in MODES)
        print(f"{marker:3d} {name:24s} {layout.depth_from[j]:5s} {cells}")


def report(rows: dict[str, list[dict]], use: tuple[str, ...] = ("seen",)) -> None:
    frames = "+".join(use)
    print(
        f"\nlip-relative RMSE as % of ROM, median over marker-axes of all takes ({frames} frames)"
    )
    print(f"{'axis':6s}" + "".join(f"{m:>14s}" for m in MODES) + "   targets")
    for a, axis in enumerate("xyz"):
        cells = []
        for mode in MODES:
            values = np.concatenate([r["percent"][:, a] for r in rows[mode]])
            cells.append(f"{np.nanmedian(values):13.2f}%")
        targets = " / ".join(f"{TARGET[m]:.0f} %" for m in MODES)
        print(f"{axis:6s}" + " ".join(cells) + f"   {targets}")
    every = {m: np.concatenate([r["percent"].ravel() for r in rows[m]]) for m in MODES}
    print(f"{'all':6s}" + " ".join(f"{np.nanmedian(every[m]):13.2f}%" for m in MODES))
    print(
        "p90   " + " ".join(f"{np.nanpercentile(every[m], 90):13.2f}%" for m in MODES)
        + "   (90th percentile over all marker-axes)"
    )  # fmt: skip
    print("without the dome-base correction (visible-region centroids taken as the markers):")
    for mode in MODES:
        values = np.nanmedian(np.concatenate([r["centroids"] for r in rows[mode]]), axis=0)
        print(
            f"  {mode:12s}" + " ".join(f"{a} {v:.2f}%" for a, v in zip("xyz", values, strict=True))
        )
    true_scale = np.concatenate([r["true_scale"] for r in rows["triangulate"]])
    print(
        "triangulate with the truth's neutral lip scale instead of the measured one: "
        + " ".join(f"{a} {v:.2f}%" for a, v in zip("xyz", np.nanmedian(true_scale, 0), strict=True))
    )
    for mode in MODES:
        gaps: dict[str, int] = {}
        completed: dict[str, int] = {}
        uncompleted: dict[str, int] = {}
        for r in rows[mode]:
            for key, missing in r["scale_gaps"].items():
                gaps[key] = gaps.get(key, 0) + 1
                if not set(missing) <= set(r["scale_completed"].get(key, ())):
                    uncompleted[key] = uncompleted.get(key, 0) + 1
            for key in r["scale_completed"]:
                completed[key] = completed.get(key, 0) + 1
        for text, counts in (
            ("lip scale's neutral-frame markers missing", gaps),
            (
                "lip scale completed from the layout fit (missing or filled neutral markers)",
                completed,
            ),
            ("lip scale measured without missing markers (no layout fit)", uncompleted),
        ):
            if counts:
                listed = ", ".join(f"{k} in {v}" for k, v in sorted(counts.items()))
                print(f"{mode}: {text}: {listed} takes")
    for mode in MODES:
        sources: dict[str, dict[str, int]] = {}
        for r in rows[mode]:
            for key, source in r["scale_source"].items():
                sources.setdefault(key, {}).setdefault(source, 0)
                sources[key][source] += 1
        if sources:
            listed = "; ".join(
                f"{k} " + ", ".join(f"{s} {n}" for s, n in sorted(v.items()))
                for k, v in sorted(sources.items())
            )
            print(f"{mode}: lip scale obtained from (takes): {listed}")
    for mode in MODES:
        seen = np.mean([r["seen"] for r in rows[mode]])
        filled = np.mean([r["filled"] for r in rows[mode]])
        z_seen = np.mean([r["z_seen"] for r in rows[mode]])
        z_filled = np.mean([r["z_filled"] for r in rows[mode]])
        seconds = np.sum([r["seconds"] for r in rows[mode]])
        print(
            f"{mode}: marker-frames x, y {100 * seen:.1f} % seen, {100 * filled:.1f} % filled; "
            f"z {100 * z_seen:.1f} % seen, {100 * z_filled:.1f} % filled; "
            f"marker-axis-frames seen {100 * (2 * seen + z_seen) / 3:.1f} %; "
            f"{seconds:.2f} s to reconstruct all takes (loading aside)"
        )
    reproj = np.concatenate([r["reproj"].ravel() for r in rows["triangulate"]])
    mm = np.array([r["mm_error"] for r in rows["triangulate"]])
    print(
        f"triangulate: reprojection median {np.nanmedian(reproj):.3f} px, p99 "
        f"{np.nanpercentile(reproj, 99):.3f} px; translation RMSE mm (median over takes) "
        + " ".join(f"{axis} {v:.3f}" for axis, v in zip("xyz", np.median(mm, axis=0), strict=True))
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--results", default="results", type=Path)
    parser.add_argument("--participant", action="append")
    parser.add_argument("--take", action="append")
    parser.add_argument("--pixels", choices=("tracks", "truth"), default="tracks")
    parser.add_argument("--status", default="seen", help="statuses counted, e.g. seen,filled")
    parser.add_argument("--per-marker", action="store_true")
    args = parser.parse_args()
    use = tuple(s.strip() for s in args.status.split(",") if s.strip())
    if not use or set(use) - {"seen", "filled"}:
        parser.error("--status: a comma-separated list of seen, filled")
    config = load_config(args.config)
    layout = load_layout(resolve(config["layout"]))
    rows: dict[str, list[dict]] = {m: [] for m in MODES}
    with tempfile.TemporaryDirectory() as scratch:
        for participant in args.participant or list(config["participants"]):
            if args.pixels == "truth":
                takes = args.take or truth_pixel_takes(config, participant)
            else:
                takes = args.take or takes_with_tracks(args.results, participant, config["cameras"])
            if not takes:
                print(f"{participant}: no tracks under {args.results}, skipped")
                continue
            print(f"{participant}: {len(takes)} takes ({args.pixels} pixels)")
            stereo = {}
            if args.pixels == "tracks":
                stereo = stereo_files(config, args.results, participant, Path(scratch))
            for take in takes:
                result = bench_take(
                    config, layout, args.results, participant, take, stereo, args.pixels, use
                )
                for mode in MODES:
                    rows[mode].append(result[mode])
    if not rows["orthogonal"]:
        raise SystemExit("no takes with tracks: run the workflow first")
    if args.per_marker:
        report_per_marker(rows, layout)
    report(rows, use)


if __name__ == "__main__":
    main()
