"""Stereo extrinsics from the tiny study's synchronized views, against the simulator's truth."""

from __future__ import annotations

import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from vtukit.capture.calibrate import calibrate_folder, calibration_options, write_calibration
from vtukit.capture.stereo import (
    Intrinsics,
    StereoError,
    load_stereo,
    stereo_calibrate,
    upright_order,
    write_stereo,
)
from vtukit.sim.optics import Camera
from vtukit.sim.truth import pose_error, true_relative_pose


@pytest.fixture(scope="module")
def intrinsics(tiny_study, tmp_path_factory) -> dict[str, Intrinsics]:
    config, root = tiny_study
    out = tmp_path_factory.mktemp("intrinsics")
    result = {}
    for camera in config["cameras"]:
        folder = root / "raw/T01/calibration" / camera
        calib = calibrate_folder(folder, **calibration_options(config["calibration"]))
        write_calibration(out / f"{camera}.yaml", calib)
        result[camera] = Intrinsics.load(out / f"{camera}.yaml")
    return result


def extrinsics(root):
    return root / "raw/T01/calibration/extrinsics"


@pytest.mark.parametrize("side", ["left", "right"])
def test_relative_pose_matches_truth(tiny_study, intrinsics, side, tmp_path):
    config, root = tiny_study
    folder = extrinsics(root)
    result = stereo_calibrate(
        folder / "front", folder / side, intrinsics["front"], intrinsics[side], ("front", side)
    )
    assert result["views_used"] == [f"front_{side}_00", f"front_{side}_01"]
    assert result["views_rejected"] == [] and result["rms"] < 0.3
    R_true, T_true = true_relative_pose(root / "truth/T01/cameras.yaml", "front", side)
    write_stereo(tmp_path / "s.yaml", result)
    R, T = load_stereo(tmp_path / "s.yaml")
    error = pose_error(R, T, R_true, T_true)
    assert error["rotation_deg"] < 1.0, error  # measured 0.38 / 0.33 deg (2 views, 320x240)
    assert error["translation_pct"] < 2.0, error  # measured 0.42 / 0.48 %


def test_true_relative_pose_maps_front_coordinates_into_the_side_camera(tiny_study):
    _, root = tiny_study
    cameras = yaml.safe_load((root / "truth/T01/cameras.yaml").read_text())
    front, left = Camera.from_dict(cameras["front"]), Camera.from_dict(cameras["left"])
    R, T = true_relative_pose(root / "truth/T01/cameras.yaml", "front", "left")
    points = np.random.default_rng(0).normal(0.0, 30.0, (5, 3))
    np.testing.assert_allclose(front.to_camera(points) @ R.T + T, left.to_camera(points), atol=1e-9)


def copy_front_left_views(root: Path, into: Path) -> None:
    for camera in ("front", "left"):
        shutil.copytree(extrinsics(root) / camera, into / camera)


def calibrate_front_left(views: Path, intrinsics) -> dict:
    return stereo_calibrate(
        views / "front", views / "left", intrinsics["front"], intrinsics["left"],
        ("front", "left"),
    )  # fmt: skip


def test_a_view_without_the_board_in_one_camera_is_rejected(tiny_study, intrinsics, tmp_path):
    copy_front_left_views(tiny_study[1], tmp_path)
    blank = np.full((240, 320, 3), 128, np.uint8)
    cv2.imwrite(str(tmp_path / "left" / "front_left_01.png"), blank)
    result = calibrate_front_left(tmp_path, intrinsics)
    assert result["views_used"] == ["front_left_00"]
    assert result["views_rejected"] == [
        {"view": "front_left_01", "reason": "left: board not found"}
    ]


def test_a_view_of_another_size_than_the_calibration_is_rejected(tiny_study, intrinsics, tmp_path):
    """Before, a side camera's synchronized views resized to 640x480 against its 1280x960
    intrinsics gave rms 2.02 px and a 649 mm baseline for 402 mm, found only at segmentation
    (median reprojection 133 px), after every track job."""
    copy_front_left_views(tiny_study[1], tmp_path)
    view = tmp_path / "left" / "front_left_01.png"
    cv2.imwrite(str(view), cv2.resize(cv2.imread(str(view)), (640, 480)))  # the board still in
    result = calibrate_front_left(tmp_path, intrinsics)
    assert result["views_used"] == ["front_left_00"]
    assert result["views_rejected"] == [
        {
            "view": "front_left_01",
            "reason": "left: 640x480 pixels, but the camera was calibrated at 320x240",
        }
    ]
    view = tmp_path / "left" / "front_left_00.png"
    cv2.imwrite(str(view), cv2.resize(cv2.imread(str(view)), (640, 480)))
    with pytest.raises(StereoError, match="2 rejected; front_left_00: left: 640x480 pixels"):
        calibrate_front_left(tmp_path, intrinsics)


def test_no_usable_view_raises_naming_the_folders(intrinsics, tmp_path):
    (tmp_path / "front").mkdir()
    (tmp_path / "left").mkdir()
    with pytest.raises(StereoError, match="no synchronized view"):
        stereo_calibrate(
            tmp_path / "front", tmp_path / "left", intrinsics["front"], intrinsics["left"],
            ("front", "left"),
        )  # fmt: skip


def test_corner_order_is_made_upright():
    corners = np.array([[[10.0, 90.0]], [[20.0, 50.0]], [[30.0, 10.0]]], np.float32)
    upright = upright_order(corners)
    assert upright[0, 0, 1] < upright[-1, 0, 1]
    np.testing.assert_array_equal(upright_order(upright), upright)
