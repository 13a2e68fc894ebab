"""Pinhole cameras with OpenCV lens distortion, and the simulated three-camera rig.

World = the head frame of config/markers.yaml (mm, y up, z towards the front camera). A camera's
(rvec, tvec) map world points into OpenCV camera coordinates (x right, y down, z forward), and
pixels follow OpenCV's convention (the centre of the top-left pixel is (0, 0)).

Rig config (build_rig): `resolution: [640, 480]`, `jitter: true` (default for every camera) and
`cameras: {name: {azimuth_deg, elevation_deg, roll_deg, distance_mm, focal_px, dist, jitter}}`
(default: front 0, left -90, right 90). A camera sits `distance_mm` from AIM_POINT_MM at its
azimuth (0 = on +z looking along -z; -90 = at x < 0, the front camera's image-left side, looking
along +x; +90 = at x > 0) and elevation (degrees above the horizontal plane of the aim point,
default 0: level), aims at AIM_POINT_MM with image up = world +y, turned by `roll_deg` about its
optical axis (default 0). `dist` (k1 k2 p1 p2 k3) defaults to a random lens (random_distortion);
`jitter` moves position, aim, roll and principal point a little.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

DEFAULT_RESOLUTION = (640, 480)
DEFAULT_CAMERAS = {
    "front": {"azimuth_deg": 0.0},
    "left": {"azimuth_deg": -90.0},
    "right": {"azimuth_deg": 90.0},
}
DEFAULT_DISTANCE_MM = 300.0
# A 50 mm mouth spans ~217 px at 300 mm. Not more: a side camera sees the near cheek of the
# lips + chin region (x in [-45, 45], y in [-55, 30] mm) from ~255 mm, where its 85 mm height
# fills the 480 px frame with 5 px to spare under the worst-case jitter below.
DEFAULT_FOCAL_PX = 1300.0
AIM_POINT_MM = np.array([0.0, -12.0, 0.0])  # centre of the lips + chin region
UNDISTORT_CRITERIA = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 40, 1e-12)

# Per-participant set-up variation (standard deviations, clipped at 2 sigma).
JITTER_POSITION_MM = 1.5
JITTER_AIM_MM = 2.0  # moves the aim point: ~0.4 deg at 300 mm, at most ~0.8 deg
JITTER_ROLL_DEG = 0.3
JITTER_PRINCIPAL_PX = 2.5


@dataclass(frozen=True, eq=False)
class Camera:
    name: str
    K: np.ndarray  # (3, 3)
    dist: np.ndarray  # (5,) k1 k2 p1 p2 k3
    rvec: np.ndarray  # (3,) world -> camera
    tvec: np.ndarray  # (3,)
    size: tuple[int, int]  # (width, height)
    R: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        for name, shape in (("K", (3, 3)), ("dist", (5,)), ("rvec", (3,)), ("tvec", (3,))):
            value = np.array(getattr(self, name), dtype=float).reshape(shape)
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "size", (int(self.size[0]), int(self.size[1])))
        rotation = cv2.Rodrigues(self.rvec)[0]
        rotation.setflags(write=False)
        object.__setattr__(self, "R", rotation)

    @property
    def width(self) -> int:
        return self.size[0]

    @property
    def height(self) -> int:
        return self.size[1]

    @property
    def centre_mm(self) -> np.ndarray:
        """Centre of projection in world coordinates."""
        return -self.R.T @ self.tvec

    @property
    def optical_axis(self) -> np.ndarray:
        """Unit viewing direction (camera +z) in world coordinates."""
        return self.R[2].copy()

    def to_camera(self, points_mm: np.ndarray) -> np.ndarray:
        """(n, 3) world points -> (n, 3) camera coordinates."""
        return np.asarray(points_mm, dtype=float) @ self.R.T + self.tvec

    def project(self, points_mm: np.ndarray) -> np.ndarray:
        """(n, 3) world points -> (n, 2) distorted pixel coordinates (cv2.projectPoints)."""
        points = np.asarray(points_mm, dtype=float).reshape(-1, 1, 3)
        if len(points) == 0:
            return np.zeros((0, 2))
        pixels, _ = cv2.projectPoints(points, self.rvec, self.tvec, self.K, self.dist)
        return pixels.reshape(-1, 2)

    def normalised_coords(self, pixels: np.ndarray) -> np.ndarray:
        """(m, 2) distorted pixels -> (m, 2) ideal normalised image coordinates (x/z, y/z)."""
        pixels = np.asarray(pixels, dtype=np.float64).reshape(-1, 1, 2)
        if len(pixels) == 0:
            return np.zeros((0, 2))
        ideal = cv2.undistortPointsIter(pixels, self.K, self.dist, None, None, UNDISTORT_CRITERIA)
        return ideal.reshape(-1, 2)

    def pixel_rays(self, pixels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(m, 2) pixels -> (origin (3,), unit directions (m, 3)) in world coordinates."""
        ideal = self.normalised_coords(pixels)
        directions = np.column_stack([ideal, np.ones(len(ideal))]) @ self.R
        directions /= np.linalg.norm(directions, axis=1, keepdims=True)
        return self.centre_mm, directions

    def in_image(self, pixels: np.ndarray, margin_px: float = 0.0) -> np.ndarray:
        """(m,) bool: pixel inside the image with `margin_px` to spare."""
        pixels = np.asarray(pixels, dtype=float).reshape(-1, 2)
        lo = -0.5 + margin_px
        return (
            (pixels[:, 0] >= lo)
            & (pixels[:, 1] >= lo)
            & (pixels[:, 0] <= self.width - 0.5 - margin_px)
            & (pixels[:, 1] <= self.height - 0.5 - margin_px)
        )

    def to_dict(self) -> dict[str, Any]:
        """Plain lists and numbers, for YAML."""
        return {
            "name": self.name,
            "size": [self.width, self.height],
            "K": self.K.tolist(),
            "dist": self.dist.tolist(),
            "rvec": self.rvec.tolist(),
            "tvec": self.tvec.tolist(),
            "R": self.R.tolist(),
            "position_mm": self.centre_mm.tolist(),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Camera:
        return cls(
            name=str(data["name"]),
            K=np.array(data["K"], dtype=float),
            dist=np.array(data["dist"], dtype=float),
            rvec=np.array(data["rvec"], dtype=float),
            tvec=np.array(data["tvec"], dtype=float),
            size=tuple(data["size"]),
        )


def look_at_rotation(position: np.ndarray, target: np.ndarray, roll_deg: float = 0.0) -> np.ndarray:
    """World->camera rotation of a camera at `position` aimed at `target`, image up = world +y."""
    forward = np.asarray(target, float) - np.asarray(position, float)
    forward /= np.linalg.norm(forward)
    down = np.array([0.0, -1.0, 0.0])
    down -= forward * (down @ forward)
    down /= np.linalg.norm(down)
    right = np.cross(down, forward)
    rotation = np.vstack([right, down, forward])
    roll = np.deg2rad(roll_deg)
    about_axis = np.array(
        [[np.cos(roll), -np.sin(roll), 0.0], [np.sin(roll), np.cos(roll), 0.0], [0.0, 0.0, 1.0]]
    )
    return about_axis @ rotation


def azimuth_direction(azimuth_deg: float) -> np.ndarray:
    """Unit vector from the aim point to a camera at this azimuth (0: +z, -90: -x, +90: +x)."""
    a = np.deg2rad(azimuth_deg)
    return np.array([np.sin(a), 0.0, np.cos(a)])


def camera_direction(azimuth_deg: float, elevation_deg: float = 0.0) -> np.ndarray:
    """Unit vector from the aim point to a camera at this azimuth and elevation."""
    if elevation_deg == 0.0:
        return azimuth_direction(azimuth_deg)  # the level rig, bit for bit as before
    a, e = np.deg2rad(azimuth_deg), np.deg2rad(elevation_deg)
    return np.array([np.sin(a) * np.cos(e), np.sin(e), np.cos(a) * np.cos(e)])


def _clipped_normal(rng: np.random.Generator, sigma: float, size: int | None = None) -> np.ndarray:
    return np.clip(rng.normal(0.0, 1.0, size), -2.0, 2.0) * sigma


def random_distortion(rng: np.random.Generator) -> np.ndarray:
    """A plausible small-lens distortion: k1 in [-0.25, 0.15], small k2, p1, p2 ~ 1e-3, k3 = 0."""
    k1 = rng.uniform(-0.25, 0.15)
    k2 = rng.uniform(-0.05, 0.05)
    p1, p2 = rng.uniform(-1e-3, 1e-3, 2)
    return np.array([k1, k2, p1, p2, 0.0])


def build_camera(
    name: str, spec: dict[str, Any], resolution: tuple[int, int], rng: np.random.Generator
) -> Camera:
    width, height = resolution
    distance = float(spec.get("distance_mm", DEFAULT_DISTANCE_MM))
    focal = float(spec.get("focal_px", DEFAULT_FOCAL_PX))
    jitter = bool(spec.get("jitter", True))
    dist = spec.get("dist")
    dist = random_distortion(rng) if dist is None else np.array(dist, dtype=float).reshape(5)
    direction = camera_direction(float(spec["azimuth_deg"]), float(spec.get("elevation_deg", 0.0)))
    position = AIM_POINT_MM + distance * direction
    target, roll, principal = AIM_POINT_MM.copy(), float(spec.get("roll_deg", 0.0)), np.zeros(2)
    if jitter:
        position = position + _clipped_normal(rng, JITTER_POSITION_MM, 3)
        target = target + _clipped_normal(rng, JITTER_AIM_MM, 3)
        roll = roll + float(_clipped_normal(rng, JITTER_ROLL_DEG))
        principal = _clipped_normal(rng, JITTER_PRINCIPAL_PX, 2)
    rotation = look_at_rotation(position, target, roll)
    K = np.array(
        [
            [focal, 0.0, (width - 1) / 2 + principal[0]],
            [0.0, focal, (height - 1) / 2 + principal[1]],
            [0.0, 0.0, 1.0],
        ]
    )
    rvec = cv2.Rodrigues(rotation)[0].ravel()
    return Camera(name, K, dist, rvec, -rotation @ position, (width, height))


def build_rig(rig: dict[str, Any], rng: np.random.Generator) -> dict[str, Camera]:
    """Cameras of one participant's set-up from the rig config (see module docstring for keys)."""
    rig = rig or {}
    resolution = tuple(int(v) for v in rig.get("resolution", DEFAULT_RESOLUTION))
    cameras = rig.get("cameras") or DEFAULT_CAMERAS
    out = {}
    for name, spec in cameras.items():
        spec = dict(spec or {})
        if "azimuth_deg" not in spec:
            if name not in DEFAULT_CAMERAS:
                raise ValueError(f"rig camera {name!r} needs azimuth_deg")
            spec["azimuth_deg"] = DEFAULT_CAMERAS[name]["azimuth_deg"]
        if "jitter" not in spec and "jitter" in rig:
            spec["jitter"] = rig["jitter"]
        out[name] = build_camera(name, spec, resolution, rng)
    return out
