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


def snakemake_bin() -> str:
    venv = PROJECT_DIR / ".venv" / "bin" / "snakemake"
    return str(venv) if venv.exists() else "snakemake"


os.environ.setdefault("OPENCV_LOG_LEVEL", "ERROR")
