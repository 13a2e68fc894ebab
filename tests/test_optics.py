"""Cameras and rig: projection round trips, orientation, and what each camera sees."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from vtukit.core.layout import load_layout
from vtukit.sim.optics import AIM_POINT_MM, Camera, build_rig

LAYOUT = Path(__file__).resolve().parents[1] / "config" / "markers.yaml"
STRONG_LENSES = [
    [-0.25, 0.05, 1e-3, -1e-3, 0.0],
    [0.15, -0.05, -1e-3, 1e-3, 0.0],
]


def _image_grid(camera: Camera, step: int = 20) -> np.ndarray:
    """Pixels over the whole image, including the four extreme corners and the edges."""
    us = np.r_[np.arange(0, camera.width, step), camera.width - 1]
    vs = np.r_[np.arange(0, camera.height, step), camera.height - 1]
    u, v = np.meshgrid(us, vs)
    return np.column_stack([u.ravel(), v.ravel()]).astype(float)


def _rigs(n: int) -> list[dict[str, Camera]]:
    return [build_rig({}, np.random.default_rng(seed)) for seed in range(n)]


def _strong_lens_cameras() -> list[Camera]:
    config = {"cameras": {"front": {"dist": STRONG_LENSES[0]}, "left": {"dist": STRONG_LENSES[1]}}}
    return list(build_rig(config, np.random.default_rng(0)).values())


@pytest.mark.parametrize("camera", _strong_lens_cameras() + list(_rigs(2)[1].values()))
def test_pixel_rays_round_trip_whole_image(camera: Camera) -> None:
    pixels = _image_grid(camera)
    origin, directions = camera.pixel_rays(pixels)
    np.testing.assert_allclose(np.linalg.norm(directions, axis=1), 1.0, atol=1e-12)
    for depth in (150.0, 300.0, 600.0):
        back = camera.project(origin + depth * directions)
        assert np.abs(back - pixels).max() < 1e-4
    # the rays leave the camera forwards
    assert (directions @ camera.optical_axis > 0).all()


def test_rig_positions_and_aim() -> None:
    for rig in _rigs(10):
        assert set(rig) == {"front", "left", "right"}
        front, left, right = rig["front"], rig["left"], rig["right"]
        assert front.centre_mm[2] > 290 and abs(front.centre_mm[0]) < 5
        assert left.centre_mm[0] < -290 and abs(left.centre_mm[2]) < 5
        assert right.centre_mm[0] > 290 and abs(right.centre_mm[2]) < 5
        for camera in rig.values():
            to_aim = AIM_POINT_MM - camera.centre_mm
            cosine = camera.optical_axis @ to_aim / np.linalg.norm(to_aim)
            assert np.degrees(np.arccos(min(cosine, 1.0))) < 1.5
            assert np.linalg.norm(camera.project(AIM_POINT_MM[None])[0] - (320, 240)) < 30


def _image_step(camera: Camera, direction: list[float]) -> np.ndarray:
    """Pixel motion of the aim point moved 5 mm along a world direction."""
    a = AIM_POINT_MM[None]
    return camera.project(a + 5.0 * np.array(direction))[0] - camera.project(a)[0]


def test_image_axes_of_each_camera() -> None:
    for rig in _rigs(5):
        for camera in rig.values():
            du, dv = _image_step(camera, [0, 1, 0])
            assert dv < -20 and abs(du) < 2  # image up = world +y
        assert _image_step(rig["front"], [1, 0, 0])[0] > 20  # front: image right = +x
        assert _image_step(rig["left"], [0, 0, 1])[0] > 20  # left: image right = +z
        assert _image_step(rig["right"], [0, 0, 1])[0] < -20  # right: image right = -z


def _marker_envelope() -> np.ndarray:
    """The layout's markers, each widened by 10 mm up, down and sideways and 3 mm in depth."""
    neutral = load_layout(LAYOUT).neutral_mm
    offsets = np.array(np.meshgrid([-10, 0, 10], [-10, 0, 10], [-3, 3])).reshape(3, -1).T
    return (neutral[:, None, :] + offsets).reshape(-1, 3)


def test_every_rig_camera_sees_all_markers_with_room_to_spare() -> None:
    # (the whole lips + chin face region is checked on the rendered face in test_render)
    envelope = _marker_envelope()
    for rig in _rigs(40):
        for name, camera in rig.items():
            assert camera.in_image(camera.project(envelope), margin_px=5).all(), name


def test_to_dict_is_plain_yaml_and_round_trips() -> None:
    camera = _rigs(1)[0]["left"]
    data = yaml.safe_load(yaml.safe_dump(camera.to_dict()))
    assert set(data) >= {"K", "dist", "rvec", "tvec", "R", "size", "position_mm"}
    again = Camera.from_dict(data)
    points = _marker_envelope()
    np.testing.assert_allclose(again.project(points), camera.project(points), atol=1e-9)
    np.testing.assert_allclose(data["R"], camera.R)
    np.testing.assert_allclose(data["position_mm"], camera.centre_mm)


def test_rig_config_overrides_and_determinism() -> None:
    config = {
        "resolution": [800, 600],
        "jitter": False,
        "cameras": {"front": {"distance_mm": 400, "focal_px": 1500, "dist": [0, 0, 0, 0, 0]}},
    }
    front = build_rig(config, np.random.default_rng(3))["front"]
    assert front.size == (800, 600)
    np.testing.assert_allclose(front.K, [[1500, 0, 399.5], [0, 1500, 299.5], [0, 0, 1]])
    np.testing.assert_allclose(front.centre_mm, AIM_POINT_MM + [0, 0, 400], atol=1e-9)
    a = build_rig({}, np.random.default_rng(7))
    b = build_rig({}, np.random.default_rng(7))
    c = build_rig({}, np.random.default_rng(8))
    for name in a:
        np.testing.assert_array_equal(a[name].K, b[name].K)
        np.testing.assert_array_equal(a[name].dist, b[name].dist)
        np.testing.assert_array_equal(a[name].tvec, b[name].tvec)
    assert not np.allclose(a["front"].dist, c["front"].dist)
    k1 = [cam.dist[0] for rig in _rigs(20) for cam in rig.values()]
    assert min(k1) >= -0.25 and max(k1) <= 0.15


def test_unknown_camera_needs_an_azimuth() -> None:
    with pytest.raises(ValueError, match="azimuth_deg"):
        build_rig({"cameras": {"top": {}}}, np.random.default_rng(0))
    rig = build_rig({"cameras": {"top": {"azimuth_deg": 45}}}, np.random.default_rng(0))
    assert rig["top"].centre_mm[0] > 150 and rig["top"].centre_mm[2] > 150


def _preset_rig() -> dict:
    preset = Path(__file__).resolve().parents[1] / "config" / "presets" / "realistic.yaml"
    return yaml.safe_load(preset.read_text())["simulate"]["rig"]


def test_elevation_and_roll_are_the_configured_tilt() -> None:
    spec = {"azimuth_deg": -84.0, "elevation_deg": 8.0, "roll_deg": 3.0}
    rig = {"jitter": False, "cameras": {"left": spec, "level": {"azimuth_deg": -84.0}}}
    cameras = build_rig(rig, np.random.default_rng(0))
    left, level = cameras["left"], cameras["level"]
    to_camera = left.centre_mm - AIM_POINT_MM
    elevation = np.degrees(np.arcsin(to_camera[1] / np.linalg.norm(to_camera)))
    assert elevation == pytest.approx(8.0, abs=1e-9)
    azimuth = np.degrees(np.arctan2(to_camera[0], to_camera[2]))
    assert azimuth == pytest.approx(-84.0, abs=1e-9)
    # roll: the image x axis leaves the plane of world up and the optical axis by 3 degrees
    level_x = np.cross(left.optical_axis, [0.0, 1.0, 0.0])  # image x of the unrolled camera
    level_x /= np.linalg.norm(level_x)
    level_y = np.cross(level_x, left.optical_axis)
    assert abs(np.degrees(np.arcsin(left.R[0] @ level_y))) == pytest.approx(3.0, abs=1e-6)
    assert level.centre_mm[1] == pytest.approx(AIM_POINT_MM[1], abs=1e-9)


def test_elevation_zero_is_the_level_rig_bit_for_bit() -> None:
    plain = {"cameras": {"left": {"azimuth_deg": -90}}}
    explicit = {"cameras": {"left": {"azimuth_deg": -90, "elevation_deg": 0, "roll_deg": 0}}}
    a = build_rig(plain, np.random.default_rng(5))["left"]
    b = build_rig(explicit, np.random.default_rng(5))["left"]
    for name in ("K", "dist", "rvec", "tvec"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))


def test_realistic_preset_side_cameras_are_80_to_87_deg_off_and_see_every_marker() -> None:
    envelope = _marker_envelope()
    for seed in range(20):
        rig = build_rig(_preset_rig(), np.random.default_rng(seed))
        front = rig["front"].optical_axis
        assert rig["front"].size == (1280, 960)
        for name in ("left", "right"):
            camera = rig[name]
            off_axis = np.degrees(np.arccos(camera.optical_axis @ front))
            assert 80.0 <= off_axis <= 87.0, (seed, name, off_axis)
            elevation = np.degrees(np.arcsin(abs(camera.optical_axis[1])))
            assert elevation > 3.0  # tilted, not level
        for name, camera in rig.items():
            assert camera.in_image(camera.project(envelope), margin_px=5).all(), (seed, name)
