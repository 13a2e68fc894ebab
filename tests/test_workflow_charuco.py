"""A ChArUco board in config drives the workflow end to end: the simulator renders it, rule
calibrate and rule stereo use it (partial views included), the triangulated take is banked."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from vtukit.core.motionxml import read_motion

from .workflow_runs import snakemake, tiny_study, write_study

pytestmark = [pytest.mark.workflow, pytest.mark.xdist_group("workflow")]

# 7 x 5 squares of 14 mm (the tiny study's 320 x 240 frames need markers this large)
BOARD = {"board": "charuco", "squares": [7, 5], "square_mm": 14, "marker_mm": 10.5,
         "dictionary": "DICT_4X4_50"}  # fmt: skip


@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    config = tiny_study()
    config["takes"] = ["w_map_1"]
    config["calibration"].update(BOARD)
    config["simulate"]["calibration"] = {"good_views": 12, "cut_off_views": 2, "blurred_views": 0,
                                         "extrinsic_views": 2}  # fmt: skip
    config["reconstruct"] = {"mode": "triangulate"}
    root = write_study(tmp_path_factory.mktemp("wf_charuco"), config)
    snakemake(root, "--cores", "2")
    return root


def _yaml(path: Path) -> dict:
    return yaml.safe_load(path.read_text())


def test_calibration_uses_the_charuco_board_and_its_partial_views(workdir):
    cameras = _yaml(workdir / "truth/T01/cameras.yaml")
    views = _yaml(workdir / "truth/T01/calibration.yaml")
    assert views["board"]["board"] == "charuco" and views["board"]["squares"] == [7, 5]
    partial_used = 0
    for name, truth in cameras.items():
        calib = _yaml(workdir / f"results/T01/calibration/{name}.yaml")
        assert calib["board"] == "charuco" and calib["dictionary"] == "DICT_4X4_50"
        # 320 x 240 with 24 corners a view: measured 0.3 - 1.3 %; 640 x 480 in test_charuco.py
        assert abs(calib["K"][0][0] / truth["K"][0][0] - 1) < 0.02, name
        assert set(calib["uncertainty"]) >= {"fx", "fy", "cx", "cy"}
        cut_off = {f"{v['view']}.png" for v in views["views"][name] if v["kind"] == "cut_off"}
        partial_used += len(cut_off & set(calib["views_used"]))
    assert partial_used >= 3  # of 6 views with a third to a half of the board off the image


def test_stereo_and_the_triangulated_take_follow(workdir):
    for side in ("left", "right"):
        stereo = _yaml(workdir / f"results/T01/calibration/stereo_front_{side}.yaml")
        assert stereo["board"] == "charuco" and len(stereo["views_used"]) == 2
        assert stereo["rms"] < 0.5 and min(stereo["corners_per_view"].values()) >= 6
    motion = read_motion(workdir / "results/T01/motion/w_map_1.xml")
    assert motion.attrs["mode"] == "triangulate"
    assert np.isfinite(motion.frames[motion.status == "seen"][:, :2]).all()  # x, y: front camera
    assert np.isfinite(motion.frames[..., 2][motion.z_statuses() == "seen"]).all()
    assert (motion.z_statuses() == "seen").mean() > 0.4  # side views merge 4+6+8, 5+7+9, ...
    assert (workdir / "results/T01/bank.xml").is_file()
    assert (workdir / "results/bank/merged.xml").is_file()
