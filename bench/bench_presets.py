"""The pipeline's accuracy on both simulator presets, side by side (issue 10, point 5).

Usage: .venv/bin/python bench/bench_presets.py [--preset demo --preset realistic]
       [--participant P01] [--take w_map_1 --take w_wash_1] [--root results/bench_presets]
       [--resolution WxH] [--workers 2] [--resimulate]

Per preset (demo = config/config.yaml, realistic = config/presets/realistic.yaml), one
participant and a few takes are simulated into <root>/<preset>/{raw,truth} (kept: a rerun
reuses them, --resimulate renders them again), then run through the library's stages as the
workflow runs them: calibration and stereo calibration from the chessboard views, tracking
with the estimated calibration, reconstruction in both modes. --resolution WxH renders the
realistic preset at another size (focal lengths scaled with the width), e.g. 800x600 where a
tracker cannot take HD frames.

Figures (targets of issue 10 for the realistic preset in brackets):
- 2D: centroid RMSE (raw pixels) of the markers that stand alone (visible, their area-equivalent
  disc 1 px wider touching no other visible one's, as bench_track.py; only the markers of the
  camera's template), against the visible region's centroid [<= 0.30 px]; % of them
  found (`seen`) [>= 99.5 %]; identity swaps (a `seen` marker nearer another marker's truth
  than its own) [0]. Beside them, the markers that touch another visible one and are reported
  `seen`: how many and their RMSE / p90 against the visible region's centroid (no target; a
  marker called seen on a merged blob or on another marker's blob shows here, not in the swaps).
- 3D: lip-relative RMSE per take, marker and axis over its `seen` frames, as % of the truth's
  range of motion; median [<= 2 %] and 90th percentile [<= 5 %] over all marker-axes of all
  takes; % of marker-axis-frames `seen` [>= 90 %] (x, y by `status`, z by `z_status` where the
  reconstruction has one, else by `status` too).
  Marker-axes whose true range of motion is below MIN_ROM (lip-relative: 2 % of the lip's
  width, height or depth, e.g. the x of the midline markers, which a jittered rest shape moves
  by ~0.001) are left out of the % of ROM figures and counted: their % is noise over ~0
  (thousands of %) and would decide the 90th percentile alone; the unfloored p90 is printed too.
"""

from __future__ import annotations

import argparse
import multiprocessing
import shutil
import time
from pathlib import Path

import cv2
import numpy as np

from vtukit.capture.calibrate import (
    calibrate_folder,
    calibration_options,
    load_calibration,
    write_calibration,
)
from vtukit.capture.stereo import Intrinsics, stereo_calibrate, stereo_options, write_stereo
from vtukit.capture.track import track_camera
from vtukit.capture.tracker import camera_template
from vtukit.capture.tracks import read_tracks
from vtukit.core.config import PROJECT_DIR, load_config, resolve, validate_config
from vtukit.core.layout import load_layout
from vtukit.core.lipscale import to_lip_relative
from vtukit.motion3d.camera_tracks import FRONT
from vtukit.motion3d.reconstruct import load_take, reconstruct
from vtukit.sim.simulate import simulate_calibration, simulate_take, write_participant_yaml
from vtukit.sim.truth import read_truth, rom_rmse_percent
from vtukit.speech.study import take_spec

PRESETS = {
    "demo": PROJECT_DIR / "config" / "config.yaml",
    "realistic": PROJECT_DIR / "config" / "presets" / "realistic.yaml",
}
MODES = ("orthogonal", "triangulate")
MIN_ROM = 0.02  # lip-relative units


def preset_config(name: str, root: Path, participant: str, resolution: str | None) -> dict:
    """The preset's config, narrowed to one participant, rooted at <root>/<name>."""
    config = load_config(PRESETS[name])
    config["participants"] = {participant: config["participants"].get(participant, {})}
    config["data_dir"] = str(root / name / "raw")
    config["truth_dir"] = str(root / name / "truth")
    if resolution and name != "demo":
        _rescale(config["simulate"]["rig"], tuple(int(v) for v in resolution.split("x")))
    return validate_config(config, source=str(PRESETS[name]))


def _rescale(rig: dict, size: tuple[int, int]) -> None:
    factor = size[0] / rig["resolution"][0]
    rig["resolution"] = list(size)
    for spec in rig["cameras"].values():
        if "focal_px" in spec:
            spec["focal_px"] = spec["focal_px"] * factor


# ----------------------------------------------------------------------------- simulation


def simulate(config: dict, participant: str, takes: list[str], fresh: bool) -> None:
    raw, truth = Path(config["data_dir"]) / participant, Path(config["truth_dir"]) / participant
    if fresh:
        shutil.rmtree(raw, ignore_errors=True)
        shutil.rmtree(truth, ignore_errors=True)
    if not (truth / "cameras.yaml").is_file():
        _timed(f"simulate calibration {participant}", simulate_calibration,
               config, participant, raw / "calibration", truth)  # fmt: skip
        write_participant_yaml(config, participant, raw / "participant.yaml")
    for take in takes:
        if not (truth / "takes" / take / "phones.yaml").is_file():
            spec = take_spec(config, take)
            out = (raw / "takes" / take, truth / "takes" / take)
            _timed(f"simulate {participant}/{take}", simulate_take, config, participant, spec, *out)


def _timed(label: str, function, *args):
    start = time.perf_counter()
    out = function(*args)
    print(f"  {label}: {time.perf_counter() - start:.1f} s", flush=True)
    return out


# ----------------------------------------------------------------------------- pipeline


def calibrate(config: dict, participant: str, out: Path) -> dict[str, Path]:
    """Intrinsics per camera and stereo per side camera, from the raw views, as the workflow."""
    views = Path(config["data_dir"]) / participant / "calibration"
    files = {}
    for camera in config["cameras"]:
        result = calibrate_folder(
            views / camera, camera=camera, **calibration_options(config["calibration"])
        )
        files[camera] = out / f"{camera}.yaml"
        write_calibration(files[camera], result)
        print(f"  calibrate {camera}: rms {result['rms']} px, {len(result['views_used'])} views")
    for side in [c for c in config["cameras"] if c != FRONT]:
        result = stereo_calibrate(
            views / "extrinsics" / FRONT, views / "extrinsics" / side,
            Intrinsics.load(files[FRONT]), Intrinsics.load(files[side]), (FRONT, side),
            **stereo_options(config["calibration"]),
        )  # fmt: skip
        files[f"stereo_{side}"] = out / f"stereo_{FRONT}_{side}.yaml"
        write_stereo(files[f"stereo_{side}"], result)
    return files


def _track_job(job: tuple) -> tuple[str, str, float]:
    config, participant, take, camera, calibration, out = job
    take_dir = Path(config["data_dir"]) / participant / "takes" / take
    folder = out / take / camera
    start = time.perf_counter()
    track_camera(
        config, participant, take_dir, camera, calibration, folder / "tracks.csv",
        folder / "masks", folder / "qc", take_dir.parent.parent / "participant.yaml",
    )  # fmt: skip
    return take, camera, time.perf_counter() - start


def track(config, participant, takes, calibrations, out: Path, workers: int) -> None:
    jobs = [
        (config, participant, take, camera, calibrations[camera], out)
        for take in takes
        for camera in config["cameras"]
    ]
    with multiprocessing.get_context("fork").Pool(workers) as pool:
        for take, camera, seconds in pool.imap(_track_job, jobs):
            print(f"  track {take}/{camera}: {seconds:.1f} s", flush=True)


# ----------------------------------------------------------------------------- figures


def _grid(rows: dict, columns: tuple[str, ...], frames: int, n: int) -> np.ndarray:
    out = np.full((frames, n, len(columns)), np.nan)
    f, m = rows["frame"], rows["marker"] - 1
    for k, c in enumerate(columns):
        out[f, m, k] = rows[c]
    return out


def _truth_pixels(path: Path, n: int) -> dict[str, np.ndarray]:
    data = np.genfromtxt(path, delimiter=",", names=True)
    frames = int(data["frame"].max()) + 1
    rows = {k: data[k] for k in data.dtype.names}
    rows["frame"], rows["marker"] = data["frame"].astype(int), data["marker"].astype(int)
    return {
        "uv": _grid(rows, ("u", "v"), frames, n),
        "area": _grid(rows, ("area",), frames, n)[..., 0],
        "visible": _grid(rows, ("visible",), frames, n)[..., 0] > 0,
    }


def _raw_pixels(uv: np.ndarray, calibration: Path) -> np.ndarray:
    """Undistorted tracker pixels (new matrix K) back to raw pixels, with the same lens."""
    K, dist, _ = load_calibration(calibration)
    flat = uv.reshape(-1, 2)
    ok = np.isfinite(flat[:, 0])
    rays = np.column_stack([flat[ok], np.ones(ok.sum())]) @ np.linalg.inv(K).T
    out = np.full_like(flat, np.nan)
    if ok.any():
        out[ok] = cv2.projectPoints(rays, np.zeros(3), np.zeros(3), K, dist)[0].reshape(-1, 2)
    return out.reshape(uv.shape)


def _alone(truth: dict[str, np.ndarray]) -> np.ndarray:
    """Visible markers whose discs (area-equivalent radius + 1 px) touch no other visible one."""
    uv, radius = truth["uv"], np.sqrt(np.nan_to_num(truth["area"]) / np.pi)
    gap = np.linalg.norm(uv[:, :, None] - uv[:, None], axis=-1)
    touching = gap < radius[:, :, None] + radius[:, None] + 1.0
    n = uv.shape[1]
    touching[:, np.arange(n), np.arange(n)] = False
    return truth["visible"] & ~np.nan_to_num(touching).astype(bool).any(-1)


def figures_2d(config, participant, takes, calibrations, out: Path, layout) -> dict:
    """Markers that stand alone among those of the camera's template (the tracker looks for
    no others), pooled over takes; per camera too."""
    truth_root = Path(config["truth_dir"]) / participant / "takes"
    per_camera, touching_all = {}, []
    for camera in config["cameras"]:
        template = np.isin(layout.ids, camera_template(layout, camera).ids)
        errors, found, wanted, swaps, touching = [], 0, 0, 0, []
        for take in takes:
            truth = _truth_pixels(truth_root / take / f"pixels_{camera}.csv", layout.n)
            tracks = read_tracks(out / take / camera / "tracks.csv")
            frames = len(truth["uv"])
            uv = _grid(tracks, ("u", "v"), frames, layout.n)
            status = np.full((frames, layout.n), "", dtype=object)
            status[tracks["frame"], tracks["marker"] - 1] = tracks["status"]
            raw = _raw_pixels(uv, calibrations[camera])
            alone = _alone(truth) & template
            seen = (status == "seen") & alone
            wanted += int(alone.sum())
            found += int(seen.sum())
            errors.append(np.linalg.norm(raw[seen] - truth["uv"][seen], axis=1))
            crowded = (status == "seen") & truth["visible"] & template & ~alone
            touching.append(np.linalg.norm(raw[crowded] - truth["uv"][crowded], axis=1))
            for f, i in zip(*np.nonzero(seen), strict=True):
                nearest = np.nanargmin(np.linalg.norm(truth["uv"][f] - raw[f, i], axis=1))
                swaps += int(nearest != i)
        per_camera[camera] = (np.concatenate(errors), found, wanted, swaps)
        touching_all.append(np.concatenate(touching))
    error = np.concatenate([e for e, *_ in per_camera.values()])
    found, wanted, swaps = (sum(v[k] for v in per_camera.values()) for k in (1, 2, 3))
    touched = np.concatenate(touching_all)
    return {
        "touching_rmse_px": float(np.sqrt(np.mean(touched**2))) if len(touched) else np.nan,
        "touching_p90_px": float(np.percentile(touched, 90)) if len(touched) else np.nan,
        "touching_seen": len(touched),
        "rmse_px": float(np.sqrt(np.mean(error**2))),
        "found_pct": 100.0 * found / max(wanted, 1),
        "alone": wanted,
        "swaps": swaps,
        "cameras": {
            c: (float(np.sqrt(np.mean(e**2))), 100.0 * f / max(w, 1))
            for c, (e, f, w, _) in per_camera.items()
        },
    }


def _axis_status(result) -> np.ndarray:
    """(F, n, 3) status per axis: x and y take `status`, z its own `z_status` where the
    reconstruction has one (per-axis status, issue 10 point 4), else `status` too."""
    status = np.asarray(result.status)
    z = getattr(result, "z_status", None)
    return np.stack([status, status, status if z is None else np.asarray(z)], axis=-1)


def figures_3d(config, participant, takes, calibrations, out: Path, layout) -> dict:
    cameras = config["cameras"]
    stereo = {s: calibrations[f"stereo_{s}"] for s in cameras if s != FRONT}
    percent: dict[str, list] = {m: [] for m in MODES}
    unfloored: dict[str, list] = {m: [] for m in MODES}
    seen: dict[str, list] = {m: [] for m in MODES}
    for take in takes:
        _, truth_mm = read_truth(
            Path(config["truth_dir"]) / participant / "takes" / take / "markers.csv", layout
        )
        # the truth's units under this tree's lip scale definition (a study simulated before a
        # change of the definition stays usable)
        truth_rel = to_lip_relative(truth_mm, layout)
        tracks = {c: out / take / c / "tracks.csv" for c in cameras}
        inputs, rig = load_take(tracks, layout, {c: calibrations[c] for c in cameras}, stereo)
        for mode in MODES:
            result = reconstruct(inputs, layout, mode, rig, take)
            axis_status = _axis_status(result)
            n = min(len(result.relative), len(truth_rel))
            counted = np.isin(axis_status[:n], ("seen",))
            error = np.where(counted, result.relative[:n] - truth_rel[:n], 0.0)
            with np.errstate(invalid="ignore", divide="ignore"):
                rmse = np.sqrt((error**2).sum(0) / counted.sum(0))
                rom = np.nanmax(truth_rel, 0) - np.nanmin(truth_rel, 0)
                pct = 100.0 * rmse / rom
            pct[(counted.sum(0) == 0) | ~(rom > 0)] = np.nan
            if getattr(result, "z_status", None) is None:
                # one status for all axes: the library's own measure, as a check of the above
                assert np.allclose(
                    pct, rom_rmse_percent(result.relative, result.status, truth_rel), equal_nan=True
                )
            unfloored[mode].append(pct.ravel())
            percent[mode].append(np.where(rom >= MIN_ROM, pct, np.nan).ravel())
            seen[mode].append(counted.ravel())
    return {
        mode: {
            "median_pct": float(np.nanmedian(np.concatenate(percent[mode]))),
            "p90_pct": float(np.nanpercentile(np.concatenate(percent[mode]), 90)),
            "p90_unfloored": float(np.nanpercentile(np.concatenate(unfloored[mode]), 90)),
            "marker_axes": int(np.isfinite(np.concatenate(percent[mode])).sum()),
            "axis_median": np.nanmedian(np.stack(percent[mode]).reshape(-1, 3), axis=0),
            "seen_pct": 100.0 * float(np.concatenate(seen[mode]).mean()),
        }
        for mode in MODES
    }


# ----------------------------------------------------------------------------- main


def run_preset(name: str, args) -> dict:
    config = preset_config(name, args.root, args.participant, args.resolution)
    size = "x".join(str(v) for v in config["simulate"]["rig"]["resolution"])
    image_format = config["simulate"]["image_format"]
    print(f"{name}: {size}, {config['fps']:g} fps, {image_format}", flush=True)
    layout = load_layout(resolve(config["layout"]))
    simulate(config, args.participant, args.take, args.resimulate)
    out = args.root / name / "results" / args.participant
    shutil.rmtree(out, ignore_errors=True)
    calibrations = _timed("calibration", calibrate, config, args.participant, out / "calibration")
    _timed("tracking", track, config, args.participant, args.take, calibrations,
           out / "tracks", args.workers)  # fmt: skip
    return {
        "size": size,
        "2d": figures_2d(config, args.participant, args.take, calibrations, out / "tracks", layout),
        "3d": figures_3d(config, args.participant, args.take, calibrations, out / "tracks", layout),
    }


def _cell(mode: str, key: str, digits: int):
    return lambda result: f"{result['3d'][mode][key]:.{digits}f}"


def report(results: dict[str, dict]) -> None:
    names = list(results)
    rows = [
        ("frame size", lambda r: r["size"], ""),
        ("2D centroid RMSE, markers alone (px)", lambda r: f"{r['2d']['rmse_px']:.3f}", "<= 0.30"),
        ("2D markers alone found (%)", lambda r: f"{r['2d']['found_pct']:.2f}", ">= 99.5"),
        ("2D markers alone (marker-frames)", lambda r: str(r["2d"]["alone"]), ""),
        ("2D identity swaps", lambda r: str(r["2d"]["swaps"]), "0"),
        ("2D touching markers seen (marker-frames)", lambda r: str(r["2d"]["touching_seen"]), ""),
        ("2D their RMSE (px)", lambda r: f"{r['2d']['touching_rmse_px']:.3f}", ""),
        ("2D their p90 (px)", lambda r: f"{r['2d']['touching_p90_px']:.3f}", ""),
    ]
    for mode in MODES:
        rows += [
            (f"3D {mode}: {label}", _cell(mode, key, digits), target)
            for label, key, digits, target in (
                ("median % of ROM", "median_pct", 2, "<= 2"),
                ("p90 % of ROM", "p90_pct", 2, "<= 5"),
                ("p90, ROM floor off", "p90_unfloored", 2, ""),
                ("marker-axes measured", "marker_axes", 0, ""),
                ("marker-axis-frames seen (%)", "seen_pct", 1, ">= 90"),
            )
        ]
    print("\n" + f"{'':42s}" + "".join(f"{n:>14s}" for n in names) + "   target (realistic)")
    for label, cell, target in rows:
        print(f"{label:42s}" + "".join(f"{cell(results[n]):>14s}" for n in names) + f"   {target}")
    for name in names:
        cells = ", ".join(
            f"{c} {rmse:.3f} px / {found:.2f} %"
            for c, (rmse, found) in results[name]["2d"]["cameras"].items()
        )
        print(f"2D per camera, {name}: {cells}")
    for name in names:
        for mode in MODES:
            x, y, z = results[name]["3d"][mode]["axis_median"]
            print(f"3D {mode} median % of ROM per axis, {name}: x {x:.2f}, y {y:.2f}, z {z:.2f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", action="append", choices=list(PRESETS))
    parser.add_argument("--participant", default="P01")
    parser.add_argument("--take", action="append")
    parser.add_argument("--root", type=Path, default=PROJECT_DIR / "results" / "bench_presets")
    parser.add_argument("--resolution", help="WxH for the realistic preset (focal scaled)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--resimulate", action="store_true")
    parser.add_argument("--simulate-only", action="store_true")
    args = parser.parse_args()
    args.take = args.take or ["w_map_1", "w_wash_1"]
    presets = args.preset or list(PRESETS)
    if args.resolution and "realistic" in presets:
        args.root = args.root / f"at_{args.resolution}"
    if args.simulate_only:
        for name in presets:
            config = preset_config(name, args.root, args.participant, args.resolution)
            simulate(config, args.participant, args.take, args.resimulate)
        return
    report({name: run_preset(name, args) for name in presets})


if __name__ == "__main__":
    main()
