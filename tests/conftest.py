"""Shared fixtures: a tiny simulated study rendered once per test session."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import yaml

from vtukit.core.config import PROJECT_DIR, validate_config

TINY = PROJECT_DIR / "tests" / "data" / "tiny.yaml"


def tiny_config(**simulate) -> dict:
    config = yaml.safe_load(TINY.read_text())
    config["simulate"].update(simulate)
    return validate_config(config, source=str(TINY))


@pytest.fixture(scope="session")
def tiny_study(tmp_path_factory) -> tuple[dict, Path]:
    """The tiny study's calibration and its direct take of "map", simulated with the library."""
    from vtukit.sim.simulate import simulate_calibration, simulate_take
    from vtukit.speech.study import take_spec

    root = tmp_path_factory.mktemp("tiny")
    config = tiny_config()
    config["data_dir"], config["truth_dir"] = str(root / "raw"), str(root / "truth")
    simulate_calibration(config, "T01", root / "raw/T01/calibration", root / "truth/T01")
    spec = take_spec(config, "w_map_1")
    simulate_take(
        config, "T01", spec, root / "raw/T01/takes/w_map_1", root / "truth/T01/takes/w_map_1"
    )
    return config, root


# HD takes of the tiny study: resolution -> the cameras rendered (the side views' merged groups
# at 720p; 1080p keeps to the front camera to stay fast).
HD_CAMERAS = {(1280, 720): ("front", "left", "right"), (1920, 1080): ("front",)}


def hd_config(width: int, height: int) -> dict:
    """The tiny study at width x height with the same field of view (focal scaled with height)."""
    config = tiny_config(supersample=1)
    config["simulate"]["rig"]["resolution"] = [width, height]
    for camera in config["simulate"]["rig"]["cameras"].values():
        camera["focal_px"] = camera["focal_px"] * height / 240
    config["cameras"] = list(HD_CAMERAS[(width, height)])
    return config


@pytest.fixture(scope="session")
def hd_take(tmp_path_factory):
    """(width, height) -> (config, take dir, truth dir, true cameras) of the tiny study's take of
    "map" rendered at that resolution, once per test session."""
    from vtukit.sim.simulate import session, simulate_take
    from vtukit.speech.study import take_spec

    made: dict[tuple[int, int], tuple] = {}

    def make(width: int, height: int) -> tuple[dict, Path, Path, dict]:
        if (width, height) not in made:
            root = tmp_path_factory.mktemp(f"hd{height}")
            config = hd_config(width, height)
            spec = take_spec(config, "w_map_1")
            simulate_take(config, "T01", spec, root / "raw", root / "truth")
            made[width, height] = (
                config,
                root / "raw",
                root / "truth",
                session(config, "T01").cameras,
            )
        return made[width, height]

    return make


@pytest.fixture(scope="session")
def espeak() -> None:
    """Real speech for the audio tests: espeak-ng, which make test installs as root."""
    from vtukit.sim.speech import espeak_available

    if espeak_available():
        return
    if os.geteuid() == 0:
        pytest.fail("espeak-ng is missing: run tests/install_test_tools.sh (make test does)")
    pytest.skip("espeak-ng is not installed and we are not root (tests/install_test_tools.sh)")


def snakemake_bin() -> str:
    venv = PROJECT_DIR / ".venv" / "bin" / "snakemake"
    return str(venv) if venv.exists() else "snakemake"


os.environ.setdefault("OPENCV_LOG_LEVEL", "ERROR")
