"""Calibration accuracy and time per camera against the simulator's truth (issue 3, stage 1).

Usage: .venv/bin/python bench/bench_calibrate.py [--config config/config.yaml] [--participant P01]
       [--root DIR]   (DIR/raw and DIR/truth instead of the config's data_dir / truth_dir)
Simulates the participant's calibration views first when they are absent.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import yaml

from vtukit.capture.calibrate import calibrate_folder, calibration_options
from vtukit.core.config import load_config
from vtukit.sim.simulate import simulate_calibration


def _paths(config: dict, participant: str, root: Path | None) -> tuple[Path, Path]:
    raw = (root / "raw" if root else Path(config["data_dir"])) / participant / "calibration"
    truth = (root / "truth" if root else Path(config["truth_dir"])) / participant
    return raw, truth


def _report(camera: str, result: dict, truth: dict, kinds: dict, seconds: float) -> None:
    K, Kt = np.array(result["K"]), np.array(truth["K"])
    picks = {"fx": (0, 0), "fy": (1, 1), "cx": (0, 2), "cy": (1, 2)}
    std = dict(zip(picks, result["std"]["fx_fy_cx_cy"], strict=True))
    errors = "  ".join(
        f"{k} {100 * (K[i, j] - Kt[i, j]) / Kt[i, j]:+.3f}% (1sd {100 * std[k] / Kt[i, j]:.2f}%)"
        for k, (i, j) in picks.items()
    )
    expected = sorted(v for v, kind in kinds.items() if kind != "good")
    rejected = sorted(Path(r["view"]).stem for r in result["views_rejected"])
    print(f"{camera:6s} rms {result['rms']:.4f} px  {errors}  {seconds:.2f} s")
    print(
        f"       rejected {rejected} (truth cut_off/blurred: {expected}) "
        f"{'OK' if rejected == expected else 'MISMATCH'}"
    )
    for r in result["views_rejected"]:
        print(f"         {r['view']}: {r['reason']}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--config", type=Path, default=Path("config/config.yaml"))
    parser.add_argument("--participant", default="P01")
    parser.add_argument("--root", type=Path)
    args = parser.parse_args()
    config = load_config(args.config)
    raw, truth_dir = _paths(config, args.participant, args.root)
    if not (truth_dir / "cameras.yaml").exists():
        print(f"simulating {args.participant}'s calibration views into {raw}")
        simulate_calibration(config, args.participant, raw, truth_dir)
    cameras = yaml.safe_load((truth_dir / "cameras.yaml").read_text())
    views = yaml.safe_load((truth_dir / "calibration.yaml").read_text())["views"]
    options = calibration_options(config["calibration"])
    options["min_views"] = 3
    for camera in config["cameras"]:
        start = time.perf_counter()
        result = calibrate_folder(raw / camera, **options)
        seconds = time.perf_counter() - start
        kinds = {v["view"]: v["kind"] for v in views[camera]}
        _report(camera, result, cameras[camera], kinds, seconds)


if __name__ == "__main__":
    main()
