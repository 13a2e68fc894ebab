"""ChArUco boards: rendered views with known intrinsics, partial views, rejection, stereo, CLI."""

from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from vtukit.capture.calibrate import (
    Board,
    CalibrationError,
    CharucoBoard,
    add_cli,
    calibrate_folder,
    calibration_options,
    charuco_board,
    find_charuco,
    find_corners,
    read_gray,
    write_calibration,
)
from vtukit.capture.framefiles import list_frames
from vtukit.capture.stereo import Intrinsics, StereoError, stereo_calibrate, stereo_options
from vtukit.core.config import ConfigError, load_config, validate_config
from vtukit.sim.render import board_corners_px
from vtukit.sim.simulate import session
from vtukit.sim.truth import pose_error, true_relative_pose

# 10 x 7 squares (9 x 6 = 54 inner corners, as the demo's chessboard) of 10 mm, 7.5 mm markers:
# the demo chessboard's size, which fits the simulated rig's ~150 mm field at the face (the
# synchronized pairs need it whole in two cameras 90 degrees apart; the 7 x 5 board of
# 40 mm squares does not fit there).
BOARD = {"board": "charuco", "squares": [10, 7], "square_mm": 10, "marker_mm": 7.5}
CORNERS = 54
CAMERAS = ("front", "left")
GOOD, CUT_OFF = 12, 6
IMAGE_FORMAT = load_config("config/config.yaml")["simulate"]["image_format"]  # the demo's views


@pytest.fixture(scope="module")
def study(tmp_path_factory) -> tuple[dict, Path]:
    """Demo-resolution (640x480) ChArUco views of two cameras: GOOD whole boards, CUT_OFF with a
    third to a half of the corners outside the image, 4 synchronized pairs (2 partial)."""
    from vtukit.sim.simulate import simulate_calibration

    root = tmp_path_factory.mktemp("charuco")
    config = load_config("config/config.yaml")
    config["cameras"] = list(CAMERAS)
    config["calibration"] = validate_config({**config, "calibration": BOARD})["calibration"]
    config["simulate"]["calibration"].update(
        good_views=GOOD, cut_off_views=CUT_OFF, blurred_views=0, extrinsic_views=4
    )
    simulate_calibration(config, "P01", root / "raw", root / "truth")
    return config, root


@pytest.fixture(scope="module")
def results(study) -> dict[str, dict]:
    config, root = study
    options = calibration_options(config["calibration"])
    return {c: calibrate_folder(root / "raw" / c, **options) for c in CAMERAS}


def _kinds(root: Path, camera: str) -> dict[str, str]:
    views = yaml.safe_load((root / "truth/calibration.yaml").read_text())["views"][camera]
    return {f"{v['view']}.{IMAGE_FORMAT}": v["kind"] for v in views}


def test_the_config_board_is_a_charuco_board(study):
    board = charuco_board(study[0]["calibration"])
    assert board == CharucoBoard(10, 7, 10.0, 7.5, "DICT_5X5_100", 6)
    assert board.inner == (9, 6)


def test_a_charuco_board_without_its_marker_size_is_a_config_error():
    config = load_config("config/config.yaml")
    config["calibration"] = {"board": "charuco", "squares": [10, 7], "square_mm": 10}
    with pytest.raises(ConfigError, match="marker_mm"):
        validate_config(config)


@pytest.mark.parametrize("camera", CAMERAS)
def test_focal_length_within_0_2_percent_using_the_partial_views(study, results, camera):
    _, root = study
    result = results[camera]
    truth = yaml.safe_load((root / "truth/cameras.yaml").read_text())[camera]
    K, Kt = np.array(result["K"]), np.array(truth["K"])
    assert abs(K[0, 0] / Kt[0, 0] - 1) < 0.002 and abs(K[1, 1] / Kt[1, 1] - 1) < 0.002
    # measured: fx +0.074 % / -0.044 %, fy +0.065 % / -0.070 % (front / left), rms 0.08 px
    assert result["rms"] < 0.3
    partial = [v for v, kind in _kinds(root, camera).items() if kind == "cut_off"]
    assert len(partial) == CUT_OFF
    assert set(result["views_used"]) == set(_kinds(root, camera)) and not result["views_rejected"]
    for view in partial:
        assert 6 <= result["corners_per_view"][view] < CORNERS
    assert result["board"] == "charuco" and result["squares"] == [10, 7]
    assert result["marker_mm"] == 7.5 and result["dictionary"] == "DICT_5X5_100"


@pytest.mark.parametrize("camera", CAMERAS)
def test_the_chessboard_finder_cannot_use_the_partial_views(study, camera):
    _, root = study
    chessboard = Board(9, 6, 10.0)
    for view, kind in _kinds(root, camera).items():
        if kind == "cut_off":
            assert find_corners(read_gray(root / "raw" / camera / view), chessboard) is None


@pytest.mark.parametrize("camera", CAMERAS)
def test_each_intrinsic_has_its_standard_deviation_and_each_view_its_error(study, results, camera):
    _, root = study
    result = results[camera]
    sigma = result["uncertainty"]
    assert list(sigma) == ["fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"]
    assert all(s > 0 for s in sigma.values())
    K = np.array(result["K"])
    Kt = np.array(yaml.safe_load((root / "truth/cameras.yaml").read_text())[camera]["K"])
    estimate = {"fx": K[0, 0], "fy": K[1, 1], "cx": K[0, 2], "cy": K[1, 2]}
    expected = {"fx": Kt[0, 0], "fy": Kt[1, 1], "cx": Kt[0, 2], "cy": Kt[1, 2]}
    for name in estimate:
        assert abs(estimate[name] - expected[name]) <= 4 * sigma[name], name
    assert list(result["per_view_errors"]) == result["views_used"]
    assert all(0 < e < 0.3 for e in result["per_view_errors"].values())


def test_the_rendered_corners_are_where_the_camera_projects_them(study):
    config, root = study
    camera = session(config, "P01").cameras["front"]
    board = charuco_board(config["calibration"])
    view = yaml.safe_load((root / "truth/calibration.yaml").read_text())["views"]["front"][0]
    pose = (np.array(view["rvec"]), np.array(view["tvec_mm"]))
    corners, ids = find_charuco(read_gray(root / f"raw/front/view00.{IMAGE_FORMAT}"), board)
    truth = board_corners_px(camera, pose, *board.inner, board.square_mm)
    error = np.linalg.norm(corners.reshape(-1, 2) - truth[ids], axis=1)
    assert len(ids) == CORNERS and np.median(error) < 0.15 and error.max() < 0.5


def test_a_view_with_too_few_corners_is_rejected_with_its_reason(study, tmp_path):
    config, root = study
    folder = tmp_path / "front"
    folder.mkdir()
    for path in list_frames(root / "raw/front"):
        (folder / path.name).write_bytes(path.read_bytes())
    cv2.imwrite(str(folder / "blank.png"), np.full((480, 640), 120, np.uint8))
    # a partial view shows fewer than all 54 corners: with 54 required, only whole boards pass
    strict = {**config["calibration"], "min_corners": CORNERS}
    result = calibrate_folder(folder, **calibration_options(strict))
    reasons = {r["view"]: r["reason"] for r in result["views_rejected"]}
    assert reasons.pop("blank.png") == "board not found"
    partial = {v for v, kind in _kinds(root, "front").items() if kind == "cut_off"}
    assert set(reasons) == partial
    for view, reason in reasons.items():
        found = results_corners(root, view)
        assert reason == f"too few ChArUco corners ({found} found, at least {CORNERS} needed)"


def results_corners(root: Path, view: str) -> int:
    board = CharucoBoard(10, 7, 10.0, 7.5, "DICT_5X5_100")
    return len(find_charuco(read_gray(root / "raw/front" / view), board)[1])


def test_too_few_charuco_views_is_an_error_naming_the_folder(study):
    config, root = study
    options = {**calibration_options(config["calibration"]), "min_views": 40}
    with pytest.raises(CalibrationError, match="at least 40 needed") as caught:
        calibrate_folder(root / "raw/front", **options)
    assert str((root / "raw/front").resolve()) in str(caught.value)


@pytest.fixture(scope="module")
def intrinsics(study, results, tmp_path_factory) -> dict[str, Intrinsics]:
    out = tmp_path_factory.mktemp("charuco_intrinsics")
    for camera, result in results.items():
        write_calibration(out / f"{camera}.yaml", result)
    return {camera: Intrinsics.load(out / f"{camera}.yaml") for camera in results}


def _pair_kinds(root: Path) -> dict[str, str]:
    views = yaml.safe_load((root / "truth/calibration.yaml").read_text())["views"]["extrinsics"]
    return {v["view"]: v["kind"] for v in views}


def _stereo_error(root: Path, result: dict) -> dict:
    R_true, T_true = true_relative_pose(root / "truth/cameras.yaml", "front", "left")
    return pose_error(np.array(result["R"]), np.array(result["T_mm"]), R_true, T_true)


def test_stereo_from_whole_and_partial_charuco_pairs_matches_truth(study, intrinsics):
    config, root = study
    folder = root / "raw/extrinsics"
    result = stereo_calibrate(
        folder / "front", folder / "left", intrinsics["front"], intrinsics["left"],
        ("front", "left"), **stereo_options(config["calibration"]),
    )  # fmt: skip
    kinds = _pair_kinds(root)
    assert sorted(kinds.values()) == ["pair:front+left"] * 2 + ["partial_pair:front+left"] * 2
    assert result["views_used"] == sorted(kinds) and result["rms"] < 0.3
    assert result["board"] == "charuco"
    for view, kind in kinds.items():
        corners = result["corners_per_view"][view]
        assert corners > 40 if kind.startswith("pair") else 8 <= corners < 40, (view, corners)
    error = _stereo_error(root, result)
    assert error["rotation_deg"] < 1.0 and error["translation_pct"] < 2.0, error


def test_stereo_from_partial_view_pairs_alone(study, intrinsics, tmp_path):
    """Pairs whose board runs off the side camera's image: matched ids make them usable."""
    config, root = study
    partial = [v for v, kind in _pair_kinds(root).items() if kind.startswith("partial")]
    for camera in CAMERAS:
        (tmp_path / camera).mkdir()
        for view in partial:
            source = root / "raw/extrinsics" / camera / f"{view}.{IMAGE_FORMAT}"
            (tmp_path / camera / source.name).write_bytes(source.read_bytes())
    for view in partial:
        assert (
            find_corners(read_gray(tmp_path / "left" / f"{view}.{IMAGE_FORMAT}"), Board(9, 6, 10.0))
            is None
        )
    result = stereo_calibrate(
        tmp_path / "front", tmp_path / "left", intrinsics["front"], intrinsics["left"],
        ("front", "left"), **stereo_options(config["calibration"]),
    )  # fmt: skip
    assert result["views_used"] == partial and result["rms"] < 0.3
    error = _stereo_error(root, result)
    assert error["rotation_deg"] < 1.0 and error["translation_pct"] < 2.0, error


def test_pairs_sharing_too_few_corners_are_rejected_naming_the_minimum(study, intrinsics):
    config, root = study
    folder = root / "raw/extrinsics"
    strict = stereo_options({**config["calibration"], "min_corners": 60})
    with pytest.raises(StereoError, match="no synchronized view shows 60 common corners"):
        stereo_calibrate(
            folder / "front", folder / "left", intrinsics["front"], intrinsics["left"],
            ("front", "left"), **strict,
        )  # fmt: skip


def _cli(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="vtu")
    add_cli(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    return args.func(args)


def test_cli_charuco_calibration_is_byte_identical_to_the_rules(study, results, tmp_path):
    _, root = study
    write_calibration(tmp_path / "rule.yaml", results["front"])
    argv = ["calibrate", "--charuco", "10x7", "--square", "10", "--marker", "7.5",
            "--dictionary", "DICT_5X5_100", *map(str, list_frames(root / "raw/front")),
            "--out", str(tmp_path / "cli.yaml"), "--camera", "front"]  # fmt: skip
    assert _cli(argv) == 0
    assert (tmp_path / "cli.yaml").read_bytes() == (tmp_path / "rule.yaml").read_bytes()


def test_cli_charuco_needs_the_marker_size(study, tmp_path, capsys):
    _, root = study
    argv = ["calibrate", "--charuco", "10x7", "--square", "10", str(root / "raw/front"),
            "--out", str(tmp_path / "x.yaml")]  # fmt: skip
    assert _cli(argv) == 2
    assert "--marker" in capsys.readouterr().err and not (tmp_path / "x.yaml").exists()
