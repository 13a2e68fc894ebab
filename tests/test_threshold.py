"""Undistortion of points and images, HSV ranges and thresholds, compact mask storage."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from vtukit.capture.hsvrange import hsv_range
from vtukit.capture.threshold import (
    HsvRange,
    MaskWriter,
    Undistorter,
    mask_images,
    parse_mask_mode,
    read_masks,
    threshold,
)

K = np.array([[600.0, 0.0, 322.0], [0.0, 605.0, 238.0], [0.0, 0.0, 1.0]])
DIST = np.array([-0.28, 0.12, 0.001, -0.0008, -0.02])


def _distort(uv_undistorted: np.ndarray) -> np.ndarray:
    """Raw pixels of undistorted pixels (new matrix K), via projectPoints."""
    rays = cv2.undistortPoints(uv_undistorted.reshape(-1, 1, 2), K, None).reshape(-1, 2)
    points = np.column_stack([rays, np.ones(len(rays))])
    raw, _ = cv2.projectPoints(points, np.zeros(3), np.zeros(3), K, DIST)
    return raw.reshape(-1, 2)


def test_points_invert_the_distortion_to_a_micro_pixel():
    rng = np.random.default_rng(0)
    truth = rng.uniform([0, 0], [640, 480], (200, 2))
    recovered = Undistorter(K, DIST, (640, 480)).points(_distort(truth))
    assert np.abs(recovered - truth).max() < 1e-6
    assert Undistorter(K, DIST, (640, 480)).points(np.empty((0, 2))).shape == (0, 2)


def test_image_remap_moves_a_dot_to_its_undistorted_place():
    und = Undistorter(K, DIST, (640, 480))
    target = np.array([[80.0, 60.0]])
    raw = np.rint(_distort(target)[0]).astype(int)
    mask = np.zeros((480, 640), np.uint8)
    cv2.circle(mask, tuple(int(v) for v in raw), 4, 255, -1)
    out = und.image(mask, nearest=True)
    assert set(np.unique(out)) <= {0, 255}
    moments = cv2.moments(out, binaryImage=True)
    centre = np.array([moments["m10"], moments["m01"]]) / moments["m00"]
    assert np.linalg.norm(centre - und.points(raw[None].astype(float))[0]) < 1.0


def test_hsv_range_layers_last_wins(tmp_path):
    config = {
        "hsv": {"low": [89, 90, 40], "high": [160, 255, 255]},
        "participants": {"P01": {"hsv": {"low": [92, 80, 30], "high": [158, 255, 255]}}, "P02": {}},
    }
    assert hsv_range(config, "P02") == HsvRange((89, 90, 40), (160, 255, 255))
    assert hsv_range(config, "P01") == HsvRange((92, 80, 30), (158, 255, 255))
    yaml_file = tmp_path / "participant.yaml"
    yaml_file.write_text("hsv: {high: [170, 255, 250]}\n")
    assert hsv_range(config, "P01", yaml_file) == HsvRange((92, 80, 30), (170, 255, 250))
    assert hsv_range(config, "P01", tmp_path / "absent.yaml").low == (92, 80, 30)
    with pytest.raises(ValueError, match="H 0-180"):
        hsv_range({"hsv": {"low": [200, 0, 0], "high": [10, 255, 255]}}, "P01")


def _hue_image(hues: list[int]) -> np.ndarray:
    """One 8x8 tile per hue (S 200, V 200), side by side, as BGR."""
    tiles = [np.full((8, 8, 3), (h, 200, 200), np.uint8) for h in hues]
    return cv2.cvtColor(np.hstack(tiles), cv2.COLOR_HSV2BGR)


def test_threshold_selects_the_hue_band():
    image = _hue_image([20, 100, 120, 170])
    mask = threshold(image, HsvRange((89, 90, 40), (160, 255, 255)), open_px=0)
    assert mask.dtype == np.uint8 and set(np.unique(mask)) == {0, 255}
    assert [int(mask[4, 8 * k + 4]) for k in range(4)] == [0, 255, 255, 0]


def test_threshold_wrapping_hue_range_goes_through_red():
    image = _hue_image([5, 90, 175])
    mask = threshold(image, HsvRange((170, 90, 40), (10, 255, 255)), open_px=0)
    assert [int(mask[4, 8 * k + 4]) for k in range(3)] == [255, 0, 255]


def test_open_removes_speckle_and_roi_limits_the_work():
    image = np.full((40, 40, 3), 60, np.uint8)
    blue = (200, 60, 20)
    cv2.circle(image, (12, 12), 5, blue, -1)
    cv2.circle(image, (30, 30), 5, blue, -1)
    image[2, 36] = blue  # one-pixel speckle
    hsv = HsvRange((89, 90, 40), (160, 255, 255))
    assert threshold(image, hsv, open_px=0)[2, 36] == 255
    opened = threshold(image, hsv, open_px=1)
    assert opened[2, 36] == 0 and opened[12, 12] == 255
    cropped = threshold(image, hsv, roi=(0, 0, 20, 20))
    assert cropped[12, 12] == 255 and cropped[20:, :].max() == 0 and cropped[:, 20:].max() == 0


def test_mask_mode_parsing():
    assert [parse_mask_mode(m) for m in ("all", "every:5", "none")] == [1, 5, 0]
    with pytest.raises(ValueError, match="every:N"):
        parse_mask_mode("every:0")


def _masks(n: int, rng: np.random.Generator) -> list[np.ndarray]:
    return [np.where(rng.random((30, 50)) < 0.2, 255, 0).astype(np.uint8) for _ in range(n)]


def test_mask_writer_keeps_every_nth_frame_exactly(tmp_path):
    masks = _masks(7, np.random.default_rng(1))
    with MaskWriter(tmp_path / "masks" / "front", "every:3") as writer:
        for k, mask in enumerate(masks):
            writer.add(k, mask)
    path = tmp_path / "masks" / "front.npz"
    read = list(read_masks(path))
    assert [k for k, _ in read] == [0, 3, 6]
    for k, mask in read:
        assert np.array_equal(mask, masks[k])
    assert path.stat().st_size < sum(m.size for m in masks) / 8  # packed and compressed
    assert not list((tmp_path / "masks").glob("*.partial"))


def test_mask_writer_none_writes_nothing_and_failure_leaves_nothing(tmp_path):
    with MaskWriter(tmp_path / "a", "none") as writer:
        writer.add(0, np.zeros((4, 4), np.uint8))
    assert not (tmp_path / "a.npz").exists()
    with pytest.raises(RuntimeError), MaskWriter(tmp_path / "b", "all") as writer:
        writer.add(0, np.zeros((4, 4), np.uint8))
        raise RuntimeError("job failed")
    assert list(tmp_path.iterdir()) == []


def test_mask_images_are_viewable_pngs(tmp_path):
    masks = _masks(2, np.random.default_rng(2))
    with MaskWriter(tmp_path / "m", "all") as writer:
        for k, mask in enumerate(masks):
            writer.add(k, mask)
    files = mask_images(tmp_path / "m.npz", tmp_path / "png")
    assert [f.name for f in files] == ["000000.png", "000001.png"]
    for f, mask in zip(files, masks, strict=True):
        assert np.array_equal(cv2.imread(str(f), cv2.IMREAD_GRAYSCALE), mask)
