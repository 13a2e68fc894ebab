"""Blob detection and the per-frame chain, against the simulator's pixel truth."""

from __future__ import annotations

import csv
from pathlib import Path

import cv2
import numpy as np
import pytest

from vtukit.capture.blobs import (
    BlobParams,
    FrameChain,
    _opened_blobs,
    detect_blobs,
    pixel_factor,
    process_frame,
)
from vtukit.capture.frames import iter_frames
from vtukit.capture.hsvrange import hsv_range
from vtukit.capture.threshold import (
    OPEN_KERNEL,
    HsvRange,
    Undistorter,
    clip_roi,
    hsv_patch_mask,
)

HSV = HsvRange((89, 90, 40), (160, 255, 255))


def _disc_mask(centres, radii, shape=(60, 80)) -> np.ndarray:
    mask = np.zeros(shape, np.uint8)
    for (x, y), r in zip(centres, radii, strict=True):
        cv2.circle(mask, (x, y), r, 255, -1)
    return mask


def test_area_limits_and_double_detection_rule():
    mask = _disc_mask([(10, 10), (40, 10), (46, 10), (70, 50)], [4, 5, 2, 12])
    mask[50, 5] = 255  # one pixel: below min_area
    mask[:, 43:45] = 0  # keep the close pair apart
    blobs = detect_blobs(mask, min_area=6, max_area=300, min_distance=8.0)
    assert len(blobs) == 2  # the 12 px disc is too large, the small near neighbour is dropped
    assert np.allclose(blobs.centroids[np.argsort(blobs.centroids[:, 0])][:, 1], 10, atol=0.5)
    assert blobs.areas.max() > 60 and blobs.bboxes.shape == (2, 4)
    x, y, w, h = blobs.bboxes[np.argmin(blobs.centroids[:, 0])]
    assert (x, y, w, h) == (6, 6, 9, 9)


def test_weighted_centroid_counts_the_weights():
    mask = _disc_mask([(20, 20)], [5])
    weights = mask.copy()
    weights[15:26, 21:27] = 0  # take weight off the right-hand half
    plain = detect_blobs(mask, 1, 1000, 0)
    weighted = detect_blobs(mask, 1, 1000, 0, gray_or_weights=weights, origin=(100, 200))
    assert np.allclose(plain.centroids, [[20, 20]])
    assert weighted.centroids[0, 0] < 120 - 1.5 and abs(weighted.centroids[0, 1] - 220) < 0.01


def test_empty_mask_has_no_blobs():
    blobs = detect_blobs(np.zeros((10, 10), np.uint8), 1, 100, 2)
    assert len(blobs) == 0 and blobs.centroids.shape == (0, 2)


@pytest.mark.parametrize("shape", [(120, 160), (800, 800)])
def test_opened_blobs_equal_the_weighted_detection_bit_for_bit(shape):
    """process_frame's blobs (the open and labelling on the thresholded box, stats on lists)
    are detect_blobs(opened, weights=raw) exactly: noisy discs, touching pairs, speckle, blobs
    on the image border, 16- and 32-bit labels."""
    rng = np.random.default_rng(5)
    h, w = shape
    for _ in range(20):
        n = int(rng.integers(1, 25))
        centres = [(int(x), int(y)) for x, y in rng.uniform((0, 0), (w, h), (n, 2))]
        raw = _disc_mask(centres, rng.integers(2, 9, n).tolist(), shape=shape)
        raw[rng.random(shape) < 0.02] = 255  # speckle and ragged edges
        opened = cv2.morphologyEx(raw, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
        a = detect_blobs(opened, 6, 5000, 4, raw, origin=(7, 3))
        params = BlobParams(min_area=6, max_area=5000, min_distance=4, open_px=1)
        b = _opened_blobs(raw, params, (7, 3))[0]
        for key in ("centroids", "areas", "bboxes", "undistorted"):
            assert getattr(a, key).tobytes() == getattr(b, key).tobytes(), key


@pytest.mark.parametrize("open_px", [1, 2, 3])
def test_the_open_on_the_thresholded_box_changes_no_blob(open_px):
    """process_frame opens and labels only the box of the thresholded pixels: the same blobs,
    bit for bit, as detect_blobs(weights=raw) on the open of the whole region of interest, for
    blobs and speckle on the frame's and the region's borders."""
    rng = np.random.default_rng(open_px)
    params = BlobParams(min_area=1, open_px=open_px)
    for trial in range(60):
        h, w = (int(v) for v in rng.integers(8, 120, 2))
        bgr = np.zeros((h, w, 3), np.uint8)
        for _ in range(int(rng.integers(0, 12))):
            centre = tuple(int(v) for v in rng.uniform((-3, -3), (w + 3, h + 3)))
            cv2.circle(bgr, centre, int(rng.integers(1, 8)), (255, 40, 20), -1)
        bgr[rng.random((h, w)) < 0.03] = (255, 40, 20)
        roi = None if trial % 3 == 0 else (
            int(rng.integers(-4, w // 2)), int(rng.integers(-4, h // 2)),
            int(rng.integers(w // 2 + 1, w + 4)), int(rng.integers(h // 2 + 1, h + 4)),
        )  # fmt: skip
        x0, y0, x1, y1 = clip_roi(roi, w, h)
        raw = hsv_patch_mask(bgr[y0:y1, x0:x1], HSV)
        opened = cv2.morphologyEx(raw, cv2.MORPH_OPEN, OPEN_KERNEL, iterations=open_px)
        whole = detect_blobs(opened, 1, params.max_area, 4, raw, origin=(x0, y0))
        found = process_frame(bgr, HSV, None, params, roi)
        for key in ("centroids", "areas", "bboxes", "undistorted"):
            assert getattr(found, key).tobytes() == getattr(whole, key).tobytes(), (trial, key)
        full = np.zeros((h, w), np.uint8)
        full[y0:y1, x0:x1] = opened
        assert np.array_equal(found.mask, full)


def test_double_detection_keeps_the_first_by_position_whatever_the_labelling():
    """Of two close blobs of equal area the one whose centroid comes first (by row, then
    column) stays, whatever their label numbers: those follow the labelling's 2x2 blocks (and,
    with several threads, its stripes), so they depend on the crop."""
    mask = np.zeros((40, 40), np.uint8)
    mask[10:21, 20] = 255  # a bar labelled first (it starts higher), centroid (20, 15)
    mask[14, 23:34] = 255  # the same area, centroid (28, 14): higher, 8.06 px away
    for dx, dy in [(0, 0), (1, 0), (0, 1), (1, 1), (3, 5)]:
        blobs = detect_blobs(mask[dy:, dx:], 1, 100, 9.0, origin=(dx, dy))
        assert blobs.centroids.tolist() == [[28.0, 14.0]]


def _truth(path: Path) -> dict[int, np.ndarray]:
    by_frame: dict[int, list] = {}
    with path.open() as handle:
        for row in csv.DictReader(handle):
            if row["visible"] == "1":
                by_frame.setdefault(int(row["frame"]), []).append(
                    (float(row["u"]), float(row["v"]), float(row["area"]))
                )
    return {k: np.array(v) for k, v in by_frame.items()}


def _isolated(truth: np.ndarray) -> np.ndarray:
    """Markers whose nearest other visible marker is more than 2 dome diameters away."""
    diameter = 2.0 * np.sqrt(truth[:, 2] / np.pi)
    gaps = np.linalg.norm(truth[:, None, :2] - truth[None, :, :2], axis=2)
    np.fill_diagonal(gaps, np.inf)
    return gaps.min(axis=1) > 2.0 * np.maximum(diameter, diameter[gaps.argmin(axis=1)])


@pytest.mark.parametrize("shape", [(720, 1280), (1080, 1920), (2160, 3840)])
def test_hd_masks_give_the_centroids_of_their_crops(shape):
    """Above 9 x 65535 px the labels are CV_32S (OpenCV morphology refuses them): the weighted
    centroids of a 720p to 4K mask equal those of a crop small enough for 16-bit labels."""
    rng = np.random.default_rng(3)
    centres = [(int(x), int(y)) for x, y in rng.uniform((900, 400), (1300, 700), (30, 2))]
    mask = _disc_mask(centres, [6] * len(centres), shape=shape)
    weights = cv2.GaussianBlur(mask, (5, 5), 1.0)  # the raw mask: wider than the opened one
    mask = cv2.erode(mask, np.ones((3, 3), np.uint8))
    whole = detect_blobs(mask, 6, 5000, 4, weights)
    x0, y0 = 850, 350
    crop = (slice(y0, y0 + 400), slice(x0, x0 + 500))
    assert mask[crop].size < 9 * 65535 <= mask.size
    part = detect_blobs(mask[crop], 6, 5000, 4, weights[crop], origin=(x0, y0))
    assert len(whole) == len(part) > 20
    assert np.allclose(whole.centroids, part.centroids, atol=1e-9)
    assert np.array_equal(whole.bboxes, part.bboxes)


def test_pixel_keys_scale_with_the_frame_width():
    config = {"blobs": {"reference_width": 640}}
    assert pixel_factor(config, 320) == 1.0 and pixel_factor(config, 640) == 1.0
    assert (
        pixel_factor(config, 1920) == 3.0
        and pixel_factor({"blobs": {"reference_width": 0}}, 1920) == 1.0
    )
    wide = BlobParams.from_config(config, 1920)
    base = BlobParams()
    assert wide.max_area == 9 * base.max_area and wide.min_area == 9 * base.min_area
    assert wide.min_distance == 3 * base.min_distance and wide.roi_margin == 3 * base.roi_margin
    assert wide.open_px == base.open_px
    assert BlobParams.from_config(config, 640) == base


def _score(
    frames_dir: Path,
    truth_csv: Path,
    und: Undistorter,
    hsv: HsvRange,
    params: BlobParams | None = None,
):
    """(errors (n, 2) of the isolated markers found, how many isolated markers there were)."""
    truth = _truth(truth_csv)
    chain = FrameChain(hsv, und, params or BlobParams())
    errors, total = [], 0
    for index, _name, bgr, error in iter_frames(frames_dir):
        assert error is None
        blobs = chain(bgr)
        t = truth[index]
        expected = und.points(t[:, :2])
        for j in np.flatnonzero(_isolated(t)):
            total += 1
            if len(blobs):
                gaps = np.linalg.norm(blobs.undistorted - expected[j], axis=1)
                if gaps.min() < np.sqrt(t[j, 2] / np.pi):
                    errors.append(expected[j] - blobs.undistorted[gaps.argmin()])
    return np.array(errors), total


def _check(errors: np.ndarray, total: int, tolerance_px: float = 0.25) -> None:
    assert total > 20
    assert len(errors) >= 0.995 * total
    rmse = float(np.sqrt((errors**2).sum(axis=1).mean()))
    assert rmse <= tolerance_px, (rmse, len(errors), total)


@pytest.fixture(scope="module")
def tiny_take(tmp_path_factory):
    """The tiny study's (320x240) take of "map", all cameras; the take alone, no calibration."""
    from vtukit.sim.simulate import session, simulate_take
    from vtukit.speech.study import take_spec

    from .conftest import tiny_config

    root = tmp_path_factory.mktemp("tiny_blobs")
    config = tiny_config()
    simulate_take(config, "T01", take_spec(config, "w_map_1"), root / "raw", root / "truth")
    return config, root, session(config, "T01").cameras


def test_tiny_study_centroids_match_truth(tiny_take):
    config, root, cameras = tiny_take
    for camera in config["cameras"]:
        c = cameras[camera]
        und = Undistorter(c.K, c.dist, c.size)
        truth = root / f"truth/pixels_{camera}.csv"
        # The 0.25 px contract is for the demo resolution (test below); at half the resolution
        # the side views' domes are ~4 px across and the edge-coverage bias is ~0.28 px.
        errors, total = _score(root / "raw" / camera, truth, und, hsv_range(config, "T01"))
        _check(errors, total, tolerance_px=0.32)


@pytest.fixture(scope="module")
def demo_take(tmp_path_factory):
    """A short take at the demo resolution (640x480), front and left cameras."""
    from vtukit.core.config import load_config
    from vtukit.sim.simulate import session, simulate_take
    from vtukit.speech.study import take_spec

    root = tmp_path_factory.mktemp("demo640")
    config = load_config("config/config.yaml")
    config["cameras"] = ["front", "left"]
    config["simulate"]["neutral_frames"] = 3
    spec = take_spec(config, "w_map_1")
    simulate_take(config, "P01", spec, root / "raw", root / "truth")
    return config, root, session(config, "P01").cameras


def test_demo_resolution_centroids_match_truth(demo_take):
    config, root, cameras = demo_take
    for camera in config["cameras"]:
        c = cameras[camera]
        und = Undistorter(c.K, c.dist, c.size)
        assert c.size == (640, 480)
        _check(*_score(root / "raw" / camera, root / f"truth/pixels_{camera}.csv", und, HSV))


@pytest.mark.parametrize("size", [(1280, 720), (1920, 1080)])
def test_hd_centroids_match_truth(hd_take, size):
    config, raw, truth, cameras = hd_take(*size)
    params = BlobParams.from_config(config, size[0])
    for camera in config["cameras"]:
        c = cameras[camera]
        assert c.size == size
        und = Undistorter(c.K, c.dist, c.size)
        hsv = hsv_range(config, "T01")
        _check(*_score(raw / camera, truth / f"pixels_{camera}.csv", und, hsv, params))


def test_region_of_interest_changes_no_centroid(demo_take):
    config, root, cameras = demo_take
    c = cameras["front"]
    und = Undistorter(c.K, c.dist, c.size)
    chain = FrameChain(HSV, und, BlobParams())
    for _index, _name, bgr, _error in iter_frames(root / "raw/front"):
        tracked = chain(bgr)
        whole = process_frame(bgr, HSV, und, BlobParams())
        assert np.allclose(tracked.centroids, whole.centroids, atol=1e-9)
        assert np.array_equal(tracked.mask, whole.mask)
    assert chain.full_frames < 5  # the region of interest was used


class _WideOnlyChain(FrameChain):
    """FrameChain without its tighter first window (the roi_margin window, then the frame)."""

    def _next_windows(self, extent, width, height):
        super()._next_windows(extent, width, height)
        self._near = None


def test_the_tighter_window_changes_no_blob(monkeypatch):
    """Markers resting, moving fast and jumping past the tighter window, speckle all over: the
    chain finds the same blobs, bit for bit (and the same mask), as with the roi_margin window
    alone; the tighter window served most frames and the jumps fell back to the wider one.
    (Markers apart: a removed pixel touching two blobs goes to the larger label, whose number
    can follow the crop, which speckle between the windows widens.)"""
    import vtukit.capture.blobs as blobs_module

    windows = []
    search = blobs_module._frame_blobs

    def spy(bgr, hsv, undistorter, params, roi, wider=None):
        windows.append(roi)
        return search(bgr, hsv, undistorter, params, roi, wider)

    monkeypatch.setattr(blobs_module, "_frame_blobs", spy)
    rng = np.random.default_rng(3)
    tight, wide = FrameChain(HSV, None, BlobParams()), _WideOnlyChain(HSV, None, BlobParams())
    grid = np.stack(np.meshgrid(np.arange(4) * 50.0, np.arange(3) * 50.0), -1).reshape(-1, 2)
    shift = np.array([240.0, 170.0])
    served = fell_back = 0
    for frame in range(120):
        speed = 30.0 if frame % 40 == 17 else 8.0 if frame % 40 > 30 else 1.5
        shift += rng.normal(0, speed, 2)
        centres = grid + shift + rng.uniform(-3, 3, grid.shape)
        bgr = np.zeros((480, 640, 3), np.uint8)
        for x, y in centres:
            cv2.circle(bgr, (int(round(x)), int(round(y))), 7, (255, 40, 20), -1)
        bgr[rng.random((480, 640)) < 0.002] = (255, 40, 20)  # speckle the open removes
        near = tight._near
        windows.clear()
        a = tight(bgr)
        served += near is not None and windows == [near]
        fell_back += near is not None and len(windows) > 1
        b = wide(bgr)
        for key in ("centroids", "areas", "bboxes"):
            assert getattr(a, key).tobytes() == getattr(b, key).tobytes(), (frame, key)
        assert np.array_equal(a.mask, b.mask), frame
    assert served > 60 and fell_back >= 2


def test_chain_recovers_after_an_unreadable_frame(tiny_take):
    _config, root, _cameras = tiny_take
    frames = list(iter_frames(root / "raw/front"))[:3]
    chain = FrameChain(HSV, None, BlobParams())
    first = chain(frames[0][2])
    chain.lost()
    again = chain(frames[0][2])
    assert chain.full_frames == 2 and np.allclose(first.centroids, again.centroids)
    assert np.array_equal(first.undistorted, first.centroids)  # no undistorter given
