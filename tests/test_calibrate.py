"""Calibration against the simulator's ground truth, view rejection, errors, determinism, CLI."""

from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from vtukit.capture.calibrate import (
    CalibrationError,
    add_cli,
    calibrate_folder,
    calibrate_views,
    load_calibration,
    read_gray,
    write_calibration,
)
from vtukit.capture.framefiles import list_frames
from vtukit.capture.frames import write_frame

CAMERAS = ("front", "left", "right")


def _truth(root: Path, name: str) -> dict:
    return yaml.safe_load((root / "truth" / "T01" / name).read_text())


@pytest.fixture(scope="module")
def results(tiny_study) -> dict[str, dict]:
    config, root = tiny_study
    section = config["calibration"]
    return {
        cam: calibrate_folder(
            root / "raw/T01/calibration" / cam, square_mm=section["square_mm"], min_views=5
        )
        for cam in CAMERAS
    }


def _relative_errors(result: dict, truth_k: list) -> np.ndarray:
    K, Kt = np.array(result["K"]), np.array(truth_k)
    picks = [(0, 0), (1, 1), (0, 2), (1, 2)]
    return np.array([(K[i, j] - Kt[i, j]) / Kt[i, j] for i, j in picks])


@pytest.mark.parametrize("camera", CAMERAS)
def test_intrinsics_agree_with_truth_within_the_fits_own_uncertainty(tiny_study, results, camera):
    _, root = tiny_study
    result, truth = results[camera], _truth(root, "cameras.yaml")[camera]
    assert result["rms"] < 0.3
    assert result["image_size"] == truth["size"]
    K, Kt = np.array(result["K"]), np.array(truth["K"])
    estimate = np.array([K[0, 0], K[1, 1], K[0, 2], K[1, 2]])
    expected = np.array([Kt[0, 0], Kt[1, 1], Kt[0, 2], Kt[1, 2]])
    std = np.array(result["std"]["fx_fy_cx_cy"])
    assert np.all(np.abs(estimate - expected) <= 3.0 * std + 1e-9)
    assert np.all(np.abs(_relative_errors(result, truth["K"])[:2]) < 0.01)


@pytest.fixture(scope="module")
def demo_resolution(tmp_path_factory):
    """A demo participant's (640x480) front and left chessboard views, calibrated."""
    from vtukit.core.config import load_config
    from vtukit.sim.simulate import simulate_calibration

    root = tmp_path_factory.mktemp("calib640")
    config = load_config("config/config.yaml")
    config["cameras"] = ["front", "left"]
    config["simulate"]["calibration"].update(cut_off_views=0, blurred_views=0, extrinsic_views=0)
    simulate_calibration(config, "P01", root / "raw", root / "truth")
    results = {c: calibrate_folder(root / "raw" / c, min_views=8) for c in config["cameras"]}
    return results, yaml.safe_load((root / "truth" / "cameras.yaml").read_text())


def test_intrinsics_within_half_a_percent_of_truth(demo_resolution):
    """The issue's contract, at the demo resolution: fx, fy, cx, cy within 0.5 %, RMS < 0.3 px."""
    results, truth = demo_resolution
    for camera, result in results.items():
        assert result["rms"] < 0.3
        assert np.abs(_relative_errors(result, truth[camera]["K"])).max() <= 0.005, camera


@pytest.mark.parametrize("camera", CAMERAS)
def test_the_cut_off_and_blurred_views_are_the_rejected_ones(tiny_study, results, camera):
    _, root = tiny_study
    kinds = {v["view"]: v["kind"] for v in _truth(root, "calibration.yaml")["views"][camera]}
    result = results[camera]
    rejected = {Path(r["view"]).stem: r["reason"] for r in result["views_rejected"]}
    assert set(rejected) == {v for v, k in kinds.items() if k != "good"}
    used = {Path(v).stem for v in result["views_used"]}
    assert used == {v for v, k in kinds.items() if k == "good"}
    for view, reason in rejected.items():
        if kinds[view] == "cut_off":
            assert reason == "board not found"
        else:
            assert reason.startswith("blurred (edge blur") or reason == "board not found"


def _wavy(image: np.ndarray, amplitude_px: float) -> np.ndarray:
    """A non-projective warp: no pinhole camera can reproduce these corners."""
    h, w = image.shape[:2]
    v, u = np.mgrid[0:h, 0:w].astype(np.float32)
    map_u = u + amplitude_px * np.sin(v / 6.0)
    return cv2.remap(image, map_u, v, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)


def test_a_view_with_an_outlying_reprojection_error_is_dropped(tiny_study, tmp_path):
    _, root = tiny_study
    good = list_frames(root / "raw/T01/calibration/front")[:8]
    bent = tmp_path / "bent.png"
    cv2.imwrite(str(bent), _wavy(cv2.imread(str(good[0])), 1.5))
    result = calibrate_views([*good[1:], bent], min_views=5)
    reasons = {r["view"]: r["reason"] for r in result["views_rejected"]}
    assert list(reasons) == ["bent.png"]
    assert reasons["bent.png"].startswith("reprojection error")
    assert "bent.png" not in result["views_used"]
    assert result["rms"] < 0.3


def test_too_few_usable_views_is_an_error_naming_the_folder(tiny_study):
    _, root = tiny_study
    folder = root / "raw/T01/calibration/left"
    with pytest.raises(CalibrationError, match="at least 20 needed") as caught:
        calibrate_folder(folder, min_views=20)
    assert str(folder.resolve()) in str(caught.value)
    assert isinstance(caught.value, ValueError)


def _blank_folder(folder: Path, n: int = 4) -> Path:
    folder.mkdir(parents=True)
    for k in range(n):
        cv2.imwrite(str(folder / f"blank{k}.png"), np.full((120, 160), 90 + k, np.uint8))
    return folder


def test_no_board_in_any_view_is_an_error_naming_the_folder(tmp_path):
    folder = _blank_folder(tmp_path / "cam")
    with pytest.raises(CalibrationError, match="no 9x6 chessboard found in any of 4 images"):
        calibrate_folder(folder, min_views=3)
    with pytest.raises(CalibrationError, match=str(folder.resolve())):
        calibrate_folder(folder, min_views=3)


def test_a_missing_folder_is_an_error_naming_it(tmp_path):
    with pytest.raises(CalibrationError, match="does not exist"):
        calibrate_folder(tmp_path / "nowhere")


def test_rerun_writes_a_byte_identical_file_that_loads_back(tiny_study, results, tmp_path):
    _, root = tiny_study
    write_calibration(tmp_path / "a.yaml", results["right"])
    again = calibrate_folder(root / "raw/T01/calibration/right", min_views=5)
    write_calibration(tmp_path / "b.yaml", again)
    assert (tmp_path / "a.yaml").read_bytes() == (tmp_path / "b.yaml").read_bytes()
    K, dist, size = load_calibration(tmp_path / "a.yaml")
    assert K.shape == (3, 3) and dist.shape == (5,) and size == (320, 240)
    assert np.allclose(K, results["right"]["K"])


def _cli(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="vtu")
    add_cli(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    return args.func(args)


def test_cli_calibrates_a_folder(tiny_study, tmp_path):
    _, root = tiny_study
    out = tmp_path / "front.yaml"
    folder = root / "raw/T01/calibration/front"
    code = _cli(
        [
            "calibrate",
            "--board",
            "9x6",
            "--square",
            "10",
            str(folder),
            "--out",
            str(out),
            "--min-views",
            "5",
        ]
    )
    assert code == 0
    data = yaml.safe_load(out.read_text())
    assert data["camera"] == "front" and data["board"] == "9x6" and data["square_mm"] == 10.0
    assert len(data["views_used"]) == 8 and len(data["dist"]) == 5


def test_cli_reports_a_calibration_error_in_one_line_with_exit_code_2(tmp_path, capsys):
    folder = _blank_folder(tmp_path / "blank")
    code = _cli(["calibrate", "--square", "10", str(folder), "--out", str(tmp_path / "x.yaml")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("vtu calibrate: error:") and str(folder) in err
    assert not (tmp_path / "x.yaml").exists()


def test_a_16_bit_tiff_reads_as_the_same_grey_as_the_png(tmp_path):
    rng = np.random.default_rng(3)
    image = rng.uniform(0.0, 1.0, (24, 32, 3))
    png = read_gray(write_frame(tmp_path / "f", image, "png"))
    tif = read_gray(write_frame(tmp_path / "f", image, "tiff16"))
    assert tif.dtype == np.uint8 and tif.shape == png.shape
    assert np.abs(tif.astype(int) - png.astype(int)).max() <= 1


def test_hidden_files_in_a_calibration_folder_are_not_views(tiny_study, results, tmp_path):
    """macOS `._*` resource forks and `.DS_Store` were read as views (and rejected as such)."""
    import shutil

    _, root = tiny_study
    folder = tmp_path / "right"
    shutil.copytree(root / "raw/T01/calibration/right", folder)
    (folder / "._view_00.png").write_bytes(b"\x00\x05\x16\x07 resource fork")
    (folder / ".DS_Store").write_bytes(b"Bud1")
    again = calibrate_folder(folder, min_views=5)
    assert again["views_used"] == results["right"]["views_used"]
    assert again["views_rejected"] == results["right"]["views_rejected"]


def test_a_4k_view_is_searched_shrunk_and_its_corners_refined_on_the_full_view():
    """Above SEARCH_MAX_PX the board is searched on a shrunk copy (a view without the whole
    board took ~150 s at 3840x2160); the corners still come from the full view."""
    from vtukit.capture.calibrate import SEARCH_MAX_PX, Board, board_not_found, find_corners
    from vtukit.sim.optics import build_rig
    from vtukit.sim.render import board_corners_px, chessboard_poses, render_chessboard

    size = (2 * SEARCH_MAX_PX + 200, 1500)  # shrunk by 3
    rig = {"resolution": list(size), "cameras": {"front": {"azimuth_deg": 0, "focal_px": 4000}}}
    camera = build_rig(rig, np.random.default_rng(2))["front"]
    poses = chessboard_poses(camera, 1, 1, np.random.default_rng(4), 9, 6, 10.0, n_cut_off=1)
    assert [kind for *_, kind in poses] == ["good", "cut_off"]
    for (rvec, tvec, kind), seed in zip(poses, (5, 6), strict=True):
        image = render_chessboard(camera, 9, 6, 10.0, (rvec, tvec), np.random.default_rng(seed))
        gray = cv2.cvtColor((image * 255 + 0.5).astype(np.uint8), cv2.COLOR_BGR2GRAY)
        corners = find_corners(gray, Board(9, 6, 10.0))
        if kind == "cut_off":
            assert corners is None
            assert board_not_found(gray) == "board not found (searched at 1/3 size)"
            continue
        truth = board_corners_px(camera, (rvec, tvec), 9, 6, 10.0)
        found = corners.reshape(-1, 2)
        error = min(np.linalg.norm(c - truth, axis=1).max() for c in (found, found[::-1]))
        assert error < 0.15
