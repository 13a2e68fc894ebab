"""Synthetic camera images: a deformable face with blue dome markers, and chessboard views.

Face: a height field z(x, y) over the head frame (mm) with lips, chin and a nose, built so that it
passes exactly through the markers' neutral positions; it deforms with the markers through an
interpolating, normalised Gaussian RBF (upper-lip skin follows the upper markers, lower lip and
jaw the lower markers and the chin; the band between the lips stretches into a dark opening).
It is drawn as a triangle mesh (painter's order, one cv2.fillConvexPoly per triangle into a
triangle-id buffer, then per-pixel interpolation of neutral coordinates and shading).

Markers: hemispherical domes (radius layout.radius_mm) centred on the skin, oriented along the
deformed skin normal, ray cast exactly on a supersample x supersample grid per pixel. A sample
shows marker i when its ray's first hit on sphere i lies on the outer half (above the tangent
plane) and is nearer than the face (within DEPTH_MARGIN_MM) and than every other marker.
Pixel colour = coverage-weighted mix of the marker's shaded samples and the face.

Truth: `centroid_uv` is the mean position of the marker's visible samples (distorted pixels,
OpenCV convention: pixel centres at integers); `projected_uv` is cv2.projectPoints of the dome
centre. A marker is `visible` when its visible area is at least MIN_VISIBLE_AREA_PX pixels.
With motion blur (markers_mm of shape (s, n, 3)) the image is the mean of the s sub-frame
images (the face drawn at the mean pose), samples are pooled over the sub-frames (centroid of
the blurred blob), area_px is the mean per sub-frame and projected_uv the mean projection.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np
from scipy.interpolate import PchipInterpolator

from .layout import MarkerLayout
from .optics import Camera

MIN_VISIBLE_AREA_PX = 6.0
DEPTH_MARGIN_MM = 0.35  # skin this close behind a dome sample does not hide it
TOUCH_COVERAGE = 0.25  # pixels at least this covered count when deciding if two blobs touch
BLURRED_VIEW_SIGMA_PX = 9.0  # blur for chessboard views of kind "blurred" (see chessboard_poses)

DEFAULT_APPEARANCE: dict[str, Any] = {
    "skin_bgr": [128, 153, 204],
    "lip_bgr": [97, 84, 168],
    "mouth_bgr": [15, 12, 26],
    "background_bgr": [77, 77, 77],
    "ambient": 0.36,
    "lights": [  # world direction towards the light, intensity
        {"direction": [0.25, 0.55, 1.0], "intensity": 0.55},
        {"direction": [-1.0, 0.3, 0.4], "intensity": 0.25},
        {"direction": [1.0, 0.3, 0.4], "intensity": 0.25},
    ],
    "marker_specular": 0.22,
}

# Midline profile of the face without lips and nose: (y, z) mm.
_PROFILE = np.array(
    [
        (-80, -56), (-70, -52), (-62, -44), (-56, -31), (-50, -18), (-44, -10), (-38, -6.0),
        (-33, -4.6), (-28, -5.6), (-22, -7.0), (-16, -5.8), (-10, -3.6), (0, -3.2), (10, -3.4),
        (16, -4.6), (22, -7.5), (30, -10), (40, -12), (55, -15),
    ],
    dtype=float,
)  # fmt: skip
_HEAD_HALF_WIDTH_MM = 76.0
_LIP_DECAY = 0.55  # lip bulge decay beyond the vermilion border, in units of lip height
_STOMION_LEVEL = 0.15  # lips meet at this fraction of their bulge
_LIP_COLOUR_MARGIN_MM = 0.8  # vermilion colour extends this far beyond the marker line
_MOUTH_BAND_HALF_MM = 0.3  # half height of the dark line between the closed lips
_BAND_ROWS = 5
_RBF_SIGMA_MM = 7.0
_FALLOFF = {"upper": (3.0, 9.0), "lower": (4.0, 16.0)}  # (flat radius, Gaussian sigma) mm
_CAVITY_DEPTH = 0.6  # the stretched band recedes by this fraction of the lip gap


@dataclass
class Rendered:
    image: np.ndarray  # float32 (H, W, 3) BGR in [0, 1], sensor noise included
    projected_uv: np.ndarray  # (n, 2) projection of the dome centres
    centroid_uv: np.ndarray  # (n, 2) centroid of the visible region, NaN when not visible
    visible: np.ndarray  # (n,) bool, visible area >= MIN_VISIBLE_AREA_PX
    area_px: np.ndarray  # (n,) visible area in pixels
    touching: tuple[tuple[int, int], ...] = field(default=())  # index pairs whose blobs touch


# ----------------------------------------------------------------------------- face shape


def _smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


class _FaceShape:
    """The neutral face z(x, y): profile - head curvature + nose + lips + exact marker fix."""

    def __init__(self, layout: MarkerLayout, neutral: np.ndarray) -> None:
        self.profile = PchipInterpolator(_PROFILE[:, 0], _PROFILE[:, 1], extrapolate=True)
        commissures = neutral[layout.indices("commissure")]
        if len(commissures) != 2:
            raise ValueError("the face model needs exactly two commissure markers")
        self.corner_left, self.corner_right = commissures[np.argsort(commissures[:, 0])]
        self.head_depth = self._fit_head_depth(commissures)
        self._fit_lips(neutral[layout.indices("upper")], neutral[layout.indices("lower")])
        self._fit_correction(layout, neutral)

    def _curvature(self, x: np.ndarray) -> np.ndarray:
        ratio = np.clip(np.asarray(x) / _HEAD_HALF_WIDTH_MM, -0.9999, 0.9999)
        return self.head_depth * (1.0 - np.sqrt(1.0 - ratio**2))

    def _fit_head_depth(self, commissures: np.ndarray) -> float:
        unit = 1.0 - np.sqrt(1.0 - (commissures[:, 0] / _HEAD_HALF_WIDTH_MM) ** 2)
        depth = (self.profile(commissures[:, 1]) - commissures[:, 2]) / unit
        return float(np.clip(depth.mean(), 60.0, 400.0))

    @staticmethod
    def nose(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        along = (y - 40.0) / 18.0
        height = np.where(np.abs(along) < 1.0, 22.0 * np.cos(np.pi / 2 * along) ** 2, 0.0)
        width = 6.0 + 5.0 * np.clip((40.0 - y) / 18.0, 0.0, 1.0)
        return height * np.exp(-0.5 * (x / width) ** 2)

    def base(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return self.profile(y) - self._curvature(x) + self.nose(x, y)

    def mouth_line(self, x: np.ndarray) -> np.ndarray:
        (xl, yl, _), (xr, yr, _) = self.corner_left, self.corner_right
        return yl + (yr - yl) * (np.asarray(x) - xl) / (xr - xl)

    def _border_fit(self, markers: np.ndarray) -> tuple[PchipInterpolator, PchipInterpolator]:
        markers = markers[np.argsort(markers[:, 0])]
        xs = np.r_[self.corner_left[0], markers[:, 0], self.corner_right[0]]
        ys = np.r_[self.corner_left[1], markers[:, 1], self.corner_right[1]]
        amplitude = markers[:, 2] - self.base(markers[:, 0], markers[:, 1])
        return PchipInterpolator(xs, ys), PchipInterpolator(xs, np.r_[0.0, amplitude, 0.0])

    def _fit_lips(self, upper: np.ndarray, lower: np.ndarray) -> None:
        self.upper_border, self.upper_amp = self._border_fit(upper)
        self.lower_border, self.lower_amp = self._border_fit(lower)

    def lip_coords(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, ...]:
        """(inside, upper side?, v = distance from the mouth line in lip heights, lip height)."""
        x = np.asarray(x, float)
        y = np.asarray(y, float)
        inside = (x > self.corner_left[0]) & (x < self.corner_right[0])
        xc = np.clip(x, self.corner_left[0], self.corner_right[0])
        line = self.mouth_line(xc)
        is_upper = y >= line
        border = np.where(is_upper, self.upper_border(xc), self.lower_border(xc))
        height = np.maximum(np.abs(border - line), 1e-6)
        v = np.abs(y - line) / height
        return inside, is_upper, v, height

    def lips(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        inside, is_upper, v, _ = self.lip_coords(x, y)
        xc = np.clip(x, self.corner_left[0], self.corner_right[0])
        upper_amp, lower_amp = self.upper_amp(xc), self.lower_amp(xc)
        amp = np.where(is_upper, upper_amp, lower_amp)
        stomion = _STOMION_LEVEL * 0.5 * (upper_amp + lower_amp)
        rising = stomion + (amp - stomion) * np.sin(np.pi / 2 * np.minimum(v, 1.0)) ** 1.5
        decaying = amp * np.exp(-(((v - 1.0) / _LIP_DECAY) ** 2))
        return np.where(inside, np.where(v <= 1.0, rising, decaying), 0.0)

    def _fit_correction(self, layout: MarkerLayout, neutral: np.ndarray) -> None:
        self.fix_points = neutral[:, :2].copy()
        self.fix_sigma = np.where(np.array(layout.roles) == "chin", 6.0, 3.0)
        residual = neutral[:, 2] - self._uncorrected(neutral[:, 0], neutral[:, 1])
        kernel = self._fix_kernel(neutral[:, 0], neutral[:, 1])
        self.fix_weights = np.linalg.solve(kernel, residual)

    def _fix_kernel(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        d2 = (x[..., None] - self.fix_points[:, 0]) ** 2 + (y[..., None] - self.fix_points[:, 1]) ** 2
        return np.exp(-0.5 * d2 / self.fix_sigma**2)

    def _uncorrected(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return self.base(x, y) + self.lips(x, y)

    def height(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        x = np.asarray(x, float)
        y = np.asarray(y, float)
        return self._uncorrected(x, y) + self._fix_kernel(x, y) @ self.fix_weights

    def lipness(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """0 = skin, 1 = vermilion, smooth over ~0.5 mm so the colour edge is anti-aliased."""
        inside, _, v, height = self.lip_coords(x, y)
        beyond_mm = (v - 1.0) * height - _LIP_COLOUR_MARGIN_MM
        return np.where(inside, _smoothstep(0.5 - beyond_mm / 0.5), 0.0)

    def lens_half_height(self, x: np.ndarray) -> np.ndarray:
        """Half height of the dark band between the closed lips (0 beyond the corners)."""
        xl, xr = self.corner_left[0], self.corner_right[0]
        s = (2.0 * np.asarray(x) - xl - xr) / (xr - xl)
        return _MOUTH_BAND_HALF_MM * np.clip(1.0 - s**2, 0.0, None)


# ----------------------------------------------------------------------------- mesh + rig


def _mesh_columns() -> np.ndarray:
    inner = np.arange(-30.0, 30.0 + 1e-9, 1.25)
    t = np.linspace(np.arcsin(30.0 / _HEAD_HALF_WIDTH_MM), np.arcsin(74.0 / _HEAD_HALF_WIDTH_MM), 15)
    outer = _HEAD_HALF_WIDTH_MM * np.sin(t[1:])
    return np.r_[-outer[::-1], inner, outer]


def _mesh_row_offsets() -> tuple[np.ndarray, np.ndarray]:
    """Row offsets from the mouth line (top to bottom) and which rows form the mouth band."""
    upper = np.r_[np.arange(55.0, 12.0, -2.5), np.arange(12.0, 0.5, -1.0)]
    lower = np.r_[np.arange(-1.0, -13.5, -1.0), np.arange(-15.5, -80.5, -2.5)]
    band = np.full(_BAND_ROWS, np.nan)
    offsets = np.r_[upper, band, lower]
    return offsets, np.isnan(offsets)


def _grid_triangles(rows: int, cols: int) -> np.ndarray:
    r, c = np.meshgrid(np.arange(rows - 1), np.arange(cols - 1), indexing="ij")
    a = (r * cols + c).ravel()
    b, d = a + 1, a + cols
    return np.concatenate([np.stack([a, b, d], 1), np.stack([b, d + 1, d], 1)])


def _normalised_rbf(points: np.ndarray, centres: np.ndarray, sigma: float) -> np.ndarray:
    d2 = ((points[..., None, :] - centres) ** 2).sum(-1)
    log_w = -0.5 * d2 / sigma**2
    w = np.exp(log_w - log_w.max(-1, keepdims=True))
    return w / w.sum(-1, keepdims=True)


class _Deformer:
    """Linear map from marker displacements (n, 3) to the displacement of any neutral point."""

    def __init__(self, layout: MarkerLayout, neutral: np.ndarray) -> None:
        roles = np.array(layout.roles)
        self.n = len(neutral)
        self.groups = {
            "upper": np.flatnonzero(np.isin(roles, ["upper", "commissure"])),
            "lower": np.flatnonzero(np.isin(roles, ["lower", "commissure", "chin"])),
        }
        self.centres = {g: neutral[idx] for g, idx in self.groups.items()}
        self.inverse = {
            g: np.linalg.inv(_normalised_rbf(c, c, _RBF_SIGMA_MM)) for g, c in self.centres.items()
        }

    def group_weights(self, points: np.ndarray, group: str) -> np.ndarray:
        """(m, n) rows: displacement of each point = rows @ marker displacements, one group."""
        centres = self.centres[group]
        rows = _normalised_rbf(points, centres, _RBF_SIGMA_MM) @ self.inverse[group]
        nearest = np.sqrt(((points[:, None, :] - centres) ** 2).sum(-1)).min(1)
        flat, sigma = _FALLOFF[group]
        falloff = np.exp(-0.5 * (np.maximum(nearest - flat, 0.0) / sigma) ** 2)
        out = np.zeros((len(points), self.n))
        out[:, self.groups[group]] = rows * falloff[:, None]
        return out

    def weights(self, points: np.ndarray, lower_share: np.ndarray) -> np.ndarray:
        lower_share = np.asarray(lower_share, float)[:, None]
        upper = self.group_weights(points, "upper")
        lower = self.group_weights(points, "lower")
        return (1.0 - lower_share) * upper + lower_share * lower


# ----------------------------------------------------------------------------- sampling


_GRID_CACHE: OrderedDict[tuple, np.ndarray] = OrderedDict()
_GRID_CACHE_SIZE = 8


def _normalised_grid(camera: Camera) -> np.ndarray:
    """Ideal normalised coordinates of every pixel centre from -1 to W (and -1 to H), cached."""
    key = (camera.K.tobytes(), camera.dist.tobytes(), camera.size)
    if key in _GRID_CACHE:
        _GRID_CACHE.move_to_end(key)
        return _GRID_CACHE[key]
    u, v = np.meshgrid(np.arange(-1.0, camera.width + 1), np.arange(-1.0, camera.height + 1))
    ideal = camera.normalised_coords(np.column_stack([u.ravel(), v.ravel()]))
    grid = ideal.reshape(camera.height + 2, camera.width + 2, 2)
    _GRID_CACHE[key] = grid
    while len(_GRID_CACHE) > _GRID_CACHE_SIZE:
        _GRID_CACHE.popitem(last=False)
    return grid


def _subsample_offsets(supersample: int) -> np.ndarray:
    return (np.arange(supersample) + 0.5) / supersample - 0.5


def _interpolate_axis(values: np.ndarray, axis: int, supersample: int) -> np.ndarray:
    """values has one extra pixel at each end of `axis`; returns supersample values per pixel."""
    n = values.shape[axis] - 2
    take = lambda start: np.take(values, np.arange(start, start + n), axis=axis)  # noqa: E731
    before, here, after = take(0), take(1), take(2)
    parts = []
    for delta in _subsample_offsets(supersample):
        neighbour = after if delta >= 0 else before
        parts.append(here * (1.0 - abs(delta)) + neighbour * abs(delta))
    stacked = np.stack(parts, axis=axis + 1)
    shape = list(values.shape)
    shape[axis] = n * supersample
    return stacked.reshape(shape)


def sample_rays(
    camera: Camera, window: tuple[int, int, int, int], supersample: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Sub-pixel samples of pixels [u0, u1) x [v0, v1): (u, v, ideal normalised coords)."""
    u0, u1, v0, v1 = window
    grid = _normalised_grid(camera)[v0 : v1 + 2, u0 : u1 + 2]
    ideal = _interpolate_axis(_interpolate_axis(grid, 1, supersample), 0, supersample)
    offsets = _subsample_offsets(supersample)
    us = (np.arange(u0, u1)[:, None] + offsets).ravel()
    vs = (np.arange(v0, v1)[:, None] + offsets).ravel()
    return us, vs, ideal


def _block_sum(values: np.ndarray, supersample: int) -> np.ndarray:
    h, w = values.shape[0] // supersample, values.shape[1] // supersample
    return values.reshape(h, supersample, w, supersample, *values.shape[2:]).sum((1, 3))


# ----------------------------------------------------------------------------- the scene


@dataclass
class _Raster:
    ids: np.ndarray  # (H, W) int32 triangle index, -1 = background
    vertices: np.ndarray  # (nv, 3) world, mean pose
    uv: np.ndarray  # (nv, 2) their distorted pixels


def _lights_in(camera: Camera, appearance: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    directions = np.array([light["direction"] for light in appearance["lights"]], float)
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    intensity = np.array([light["intensity"] for light in appearance["lights"]], float)
    return directions @ camera.R.T, intensity


class FaceScene:
    """A participant's face carrying the markers; render(camera, markers) -> Rendered."""

    def __init__(
        self, layout: MarkerLayout, neutral_mm: np.ndarray, appearance: dict | None = None
    ) -> None:
        self.layout = layout
        self.neutral = np.asarray(neutral_mm, dtype=float).reshape(layout.n, 3)
        self.radius = float(layout.radius_mm)
        self.appearance = {**DEFAULT_APPEARANCE, **(appearance or {})}
        self.shape = _FaceShape(layout, self.neutral)
        self.deformer = _Deformer(layout, self.neutral)
        self._build_mesh()
        self._build_marker_frames()

    # -- construction

    def _build_mesh(self) -> None:
        xs = _mesh_columns()
        offsets, band = _mesh_row_offsets()
        rows, cols = len(offsets), len(xs)
        x = np.broadcast_to(xs, (rows, cols))
        line = self.shape.mouth_line(x)
        k = np.cumsum(band) - 1  # band row index 0.._BAND_ROWS-1
        band_t = np.where(band, k / (_BAND_ROWS - 1), 0.0)[:, None]
        lens = self.shape.lens_half_height(x)
        regular = offsets[:, None] + line * np.clip(1.0 - np.abs(offsets[:, None]) / 20.0, 0, 1)
        y = np.where(band[:, None], line + lens * (1.0 - 2.0 * band_t), np.nan_to_num(regular))
        lower_share = np.where(band[:, None], band_t, (offsets[:, None] < 0).astype(float))
        lower_share = np.broadcast_to(lower_share, (rows, cols))
        self.grid_shape = (rows, cols)
        self.p0 = np.stack([x, y, self.shape.height(x, y)], -1).reshape(-1, 3)
        self.neutral_xy = self.p0[:, :2].astype(np.float32)
        self.weights = self.deformer.weights(self.p0, lower_share.ravel())
        self.triangles = _grid_triangles(rows, cols)
        self._build_mouth(band, lens, lower_share)
        self.neutral_normals = self._surface_normals(self.p0)

    def _build_mouth(self, band: np.ndarray, lens: np.ndarray, lower_share: np.ndarray) -> None:
        rows, cols = self.grid_shape
        in_band = np.broadcast_to(band[:, None], (rows, cols)).ravel()
        in_lens = (lens > 0).ravel()
        self.interior_tri = (in_band[self.triangles].all(1)) & (in_lens[self.triangles].any(1))
        cavity = np.flatnonzero(in_band & in_lens)
        self.cavity_vertices = cavity
        points = self.p0[cavity]
        self.cavity_gap_weights = self.deformer.group_weights(
            points, "upper"
        ) - self.deformer.group_weights(points, "lower")
        t = lower_share.ravel()[cavity]
        self.cavity_profile = _CAVITY_DEPTH * np.sin(np.pi * t) * (lens.ravel()[cavity] > 0)

    def _build_marker_frames(self) -> None:
        """Weights of 4 neutral surface points around each marker, for the deformed normal."""
        h = 0.25
        roles = np.array(self.layout.roles)
        offsets = np.array([[-h, 0.0], [h, 0.0], [0.0, -h], [0.0, h]])
        xy = self.neutral[:, None, :2] + offsets  # (n, 4, 2)
        points = np.concatenate([xy, self.shape.height(xy[..., 0], xy[..., 1])[..., None]], -1)
        flat = points.reshape(-1, 3)
        upper = self.deformer.group_weights(flat, "upper")
        lower = self.deformer.group_weights(flat, "lower")
        share = np.repeat(np.select([roles == "upper", roles == "commissure"], [0.0, 0.5], 1.0), 4)
        self.frame_points = points
        self.frame_weights = ((1 - share[:, None]) * upper + share[:, None] * lower).reshape(
            self.layout.n, 4, self.layout.n
        )

    def _surface_normals(self, vertices: np.ndarray) -> np.ndarray:
        grid = vertices.reshape(*self.grid_shape, 3)
        along_x = np.gradient(grid, axis=1)
        along_down = np.gradient(grid, axis=0)
        normal = np.cross(along_x, -along_down).reshape(-1, 3)
        norm = np.linalg.norm(normal, axis=1, keepdims=True)
        fallback = self.neutral_normals if hasattr(self, "neutral_normals") else None
        degenerate = norm[:, 0] < 1e-9
        normal = normal / np.maximum(norm, 1e-12)
        if fallback is not None:
            normal[degenerate] = fallback[degenerate]
        else:
            normal[degenerate] = (0.0, 0.0, 1.0)
        return normal

    # -- deformation

    def deformed_vertices(self, displacement: np.ndarray) -> np.ndarray:
        vertices = self.p0 + self.weights @ displacement
        gap = (self.cavity_gap_weights @ displacement)[:, 1]
        vertices[self.cavity_vertices, 2] -= self.cavity_profile * np.maximum(gap, 0.0)
        return vertices

    def marker_normals(self, displacement: np.ndarray) -> np.ndarray:
        moved = self.frame_points + self.frame_weights @ displacement  # (n, 4, 3)
        normal = np.cross(moved[:, 1] - moved[:, 0], moved[:, 3] - moved[:, 2])
        return normal / np.linalg.norm(normal, axis=1, keepdims=True)

    # -- rendering

    def render(
        self,
        camera: Camera,
        markers_mm: np.ndarray,
        rng: np.random.Generator,
        noise_sigma: float = 2.0 / 255,
        supersample: int = 4,
    ) -> Rendered:
        poses = np.asarray(markers_mm, dtype=float)
        poses = poses[None] if poses.ndim == 2 else poses
        displacement = poses - self.neutral
        raster = self._rasterise(camera, self.deformed_vertices(displacement.mean(0)))
        face = self._shade_face(camera, raster)
        caster = _MarkerCaster(self, camera, raster, poses, displacement, supersample)
        image = face * (1.0 - caster.coverage[..., None]) + caster.colour
        if noise_sigma > 0:
            image += rng.standard_normal(image.shape, dtype=np.float32) * np.float32(noise_sigma)
        projected = np.mean([camera.project(p) for p in poses], axis=0)
        visible = caster.area >= MIN_VISIBLE_AREA_PX
        centroid = np.where(visible[:, None], caster.centroid, np.nan)
        return Rendered(
            image=np.clip(image, 0.0, 1.0).astype(np.float32),
            projected_uv=projected,
            centroid_uv=centroid,
            visible=visible,
            area_px=caster.area,
            touching=caster.touching(visible),
        )

    def _rasterise(self, camera: Camera, vertices: np.ndarray) -> _Raster:
        cam = camera.to_camera(vertices)
        uv = camera.project(vertices)
        ok_vertex = (cam[:, 2] > 1.0) & (np.abs(cam[:, :2]).max(1) < 0.8 * cam[:, 2])
        tri = self.triangles
        corners = uv[tri]  # (t, 3, 2)
        edge1, edge2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
        area2 = edge1[:, 0] * edge2[:, 1] - edge1[:, 1] * edge2[:, 0]
        lo, hi = corners.min(1), corners.max(1)
        on_image = (hi[:, 0] > -1) & (hi[:, 1] > -1)
        on_image &= (lo[:, 0] < camera.width) & (lo[:, 1] < camera.height)
        keep = np.flatnonzero(ok_vertex[tri].all(1) & (area2 > 1e-4) & on_image)
        keep = keep[np.argsort(-cam[tri[keep], 2].mean(1), kind="stable")]
        fixed = np.round(corners[keep] * 16.0).astype(np.int32)
        ids = np.full((camera.height, camera.width), -1, np.int32)
        for index, polygon in zip(keep.tolist(), fixed, strict=True):
            cv2.fillConvexPoly(ids, polygon, index, cv2.LINE_8, 4)
        return _Raster(ids=ids, vertices=vertices, uv=uv)

    def _vertex_shading(self, camera: Camera, vertices: np.ndarray) -> np.ndarray:
        normals = self._surface_normals(vertices) @ camera.R.T
        lights, intensity = _lights_in(camera, self.appearance)
        lambert = np.maximum(normals @ lights.T, 0.0) @ intensity
        return self.appearance["ambient"] + lambert

    def _shade_face(self, camera: Camera, raster: _Raster) -> np.ndarray:
        app = self.appearance
        background = np.array(app["background_bgr"], np.float32) / 255.0
        image = np.empty((camera.height, camera.width, 3), np.float32)
        image[:] = background
        ids = raster.ids
        pixels = np.flatnonzero(ids.ravel() >= 0)
        if len(pixels) == 0:
            return image
        tri = ids.ravel()[pixels]
        shade = self._vertex_shading(camera, raster.vertices).astype(np.float32)
        attributes = np.column_stack([self.neutral_xy, shade])  # (nv, 3)
        coefficients = self._attribute_planes(raster.uv, attributes)
        v, u = np.divmod(pixels, camera.width)
        c = coefficients[tri]  # (N, 3, 3): rows u, v, 1
        values = u[:, None] * c[:, 0] + v[:, None] * c[:, 1] + c[:, 2]
        colour = self._surface_colour(values[:, 0], values[:, 1], self.interior_tri[tri])
        image.reshape(-1, 3)[pixels] = colour * values[:, 2:3]
        return image

    def _attribute_planes(self, uv: np.ndarray, attributes: np.ndarray) -> np.ndarray:
        """Per triangle, (3, k) coefficients so that attribute = u*c[0] + v*c[1] + c[2]."""
        tri = self.triangles
        m = np.concatenate([uv[tri], np.ones((len(tri), 3, 1))], -1)  # (t, 3, 3)
        det = np.linalg.det(m)
        safe = np.abs(det) > 1e-9
        m[~safe] = np.eye(3)
        inverse = np.linalg.inv(m)
        coefficients = inverse @ attributes[tri]
        coefficients[~safe] = 0.0
        coefficients[~safe, 2] = attributes[tri[~safe]].mean(1)
        return coefficients.astype(np.float32)

    def _surface_colour(self, x0: np.ndarray, y0: np.ndarray, interior: np.ndarray) -> np.ndarray:
        app = self.appearance
        skin = np.array(app["skin_bgr"], np.float32) / 255.0
        lip = np.array(app["lip_bgr"], np.float32) / 255.0
        mouth = np.array(app["mouth_bgr"], np.float32) / 255.0
        colour = np.empty((len(x0), 3), np.float32)
        colour[:] = skin
        near = np.flatnonzero((np.abs(y0) < 25.0) & (np.abs(x0) < 40.0))
        lipness = self.shape.lipness(x0[near], y0[near]).astype(np.float32)[:, None]
        colour[near] = skin * (1.0 - lipness) + lip * lipness
        colour[interior] = mouth
        return colour


# ----------------------------------------------------------------------------- markers


class _MarkerCaster:
    """Ray casts every dome in its bounding box, resolving face and marker-marker occlusion."""

    def __init__(
        self,
        scene: FaceScene,
        camera: Camera,
        raster: _Raster,
        poses: np.ndarray,
        displacement: np.ndarray,
        supersample: int,
    ) -> None:
        self.scene, self.camera, self.raster, self.ss = scene, camera, raster, supersample
        n = scene.layout.n
        self.centres = np.stack([camera.to_camera(p) for p in poses])  # (s, n, 3)
        self.normals = np.stack([scene.marker_normals(d) for d in displacement]) @ camera.R.T
        self.planes = [self._face_planes(scene, camera, d) for d in displacement]
        self.windows = self._windows(poses)
        self.coverage = np.zeros(camera.size[::-1], np.float32)
        self.colour = np.zeros((*camera.size[::-1], 3), np.float32)
        self.area = np.zeros(n)
        self.centroid = np.full((n, 2), np.nan)
        self.pixel_coverage: dict[int, np.ndarray] = {}
        self.lights, self.intensity = _lights_in(camera, scene.appearance)
        base = np.array(scene.layout.colour_bgr, float) / 255.0
        self.base_colour = base
        for i in range(n):
            if self.windows[i] is not None:
                self._cast(i)

    @staticmethod
    def _face_planes(scene: FaceScene, camera: Camera, displacement: np.ndarray) -> tuple:
        cam = camera.to_camera(scene.deformed_vertices(displacement))
        corners = cam[scene.triangles]  # (t, 3, 3)
        normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        offset = (normal * corners[:, 0]).sum(1)
        tol = 0.5
        return normal, offset, corners.min(1) - tol, corners.max(1) + tol

    def _windows(self, poses: np.ndarray) -> list[tuple[int, int, int, int] | None]:
        cam = self.camera
        fx = cam.K[0, 0]
        windows: list[tuple[int, int, int, int] | None] = []
        uv = np.stack([cam.project(p) for p in poses])  # (s, n, 2)
        depth = self.centres[..., 2]
        for i in range(poses.shape[1]):
            if (depth[:, i] <= self.scene.radius * 2).any():
                windows.append(None)
                continue
            reach = fx * self.scene.radius / (depth[:, i] - self.scene.radius) * 1.2 + 2.0
            lo = np.floor((uv[:, i] - reach[:, None]).min(0)).astype(int)
            hi = np.ceil((uv[:, i] + reach[:, None]).max(0)).astype(int) + 1
            u0, v0 = np.maximum(lo, 0)
            u1, v1 = min(hi[0], cam.width), min(hi[1], cam.height)
            windows.append((u0, u1, v0, v1) if u1 > u0 and v1 > v0 else None)
        return windows

    def _overlapping(self, i: int) -> list[int]:
        u0, u1, v0, v1 = self.windows[i]
        out = []
        for j, w in enumerate(self.windows):
            if j != i and w is not None and w[0] < u1 and u0 < w[1] and w[2] < v1 and v0 < w[3]:
                out.append(j)
        return out

    def _sphere_hit(self, ideal: np.ndarray, s: int, j: int) -> np.ndarray:
        """Ray parameter (= camera z) of the first hit on dome j, inf when the dome is missed."""
        c, n, r = self.centres[s, j], self.normals[s, j], self.scene.radius
        x, y = ideal[..., 0], ideal[..., 1]
        a = x * x + y * y + 1.0
        b = x * c[0] + y * c[1] + c[2]
        disc = b * b - a * (c @ c - r * r)
        with np.errstate(invalid="ignore"):
            t = (b - np.sqrt(disc)) / a
        above = (x * t - c[0]) * n[0] + (y * t - c[1]) * n[1] + (t - c[2]) * n[2] >= 0.0
        return np.where((disc > 0) & above & (t > 0), t, np.inf)

    def _face_depth(self, ideal: np.ndarray, tri: np.ndarray, s: int) -> np.ndarray:
        normal, offset, lo, hi = self.planes[s]
        has_face = tri >= 0
        t_index = np.where(has_face, tri, 0)
        nrm = normal[t_index]
        denom = nrm[..., 0] * ideal[..., 0] + nrm[..., 1] * ideal[..., 1] + nrm[..., 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = offset[t_index] / denom
        point = np.stack([ideal[..., 0] * t, ideal[..., 1] * t, t], -1)
        inside = ((point >= lo[t_index]) & (point <= hi[t_index])).all(-1)
        return np.where(has_face & inside & (t > 0), t, np.inf)

    def _shade(self, ideal: np.ndarray, t: np.ndarray, s: int, i: int) -> np.ndarray:
        point = np.column_stack([ideal * t[:, None], t])
        normal = (point - self.centres[s, i]) / self.scene.radius
        lambert = np.maximum(normal @ self.lights.T, 0.0) @ self.intensity
        view = -point / np.linalg.norm(point, axis=1, keepdims=True)
        half = self.lights[0] + view
        half /= np.linalg.norm(half, axis=1, keepdims=True)
        specular = np.maximum((normal * half).sum(1), 0.0) ** 30
        diffuse = self.scene.appearance["ambient"] + lambert
        spec = self.scene.appearance["marker_specular"] * specular
        return self.base_colour * diffuse[:, None] + spec[:, None]

    def _cast(self, i: int) -> None:
        window = self.windows[i]
        u0, u1, v0, v1 = window
        us, vs, ideal = sample_rays(self.camera, window, self.ss)
        tri = np.repeat(np.repeat(self.raster.ids[v0:v1, u0:u1], self.ss, 0), self.ss, 1)
        others = self._overlapping(i)
        shape = ideal.shape[:2]
        count = np.zeros(shape)
        colour = np.zeros((*shape, 3))
        for s in range(self.centres.shape[0]):
            t = self._sphere_hit(ideal, s, i)
            shown = np.isfinite(t) & (t <= self._face_depth(ideal, tri, s) + DEPTH_MARGIN_MM)
            for j in others:
                shown &= t <= self._sphere_hit(ideal, s, j)
            count += shown
            colour[shown] += self._shade(ideal[shown], t[shown], s, i)
        subframes = self.centres.shape[0]
        total = count.sum()
        self.area[i] = total / (self.ss**2 * subframes)
        if total > 0:
            self.centroid[i] = ((count.sum(0) * us).sum() / total, (count.sum(1) * vs).sum() / total)
        scale = 1.0 / (self.ss**2 * subframes)
        pixel = _block_sum(count, self.ss) * scale
        self.pixel_coverage[i] = pixel
        self.coverage[v0:v1, u0:u1] += pixel.astype(np.float32)
        self.colour[v0:v1, u0:u1] += (_block_sum(colour, self.ss) * scale).astype(np.float32)

    def touching(self, visible: np.ndarray) -> tuple[tuple[int, int], ...]:
        """Visible marker pairs whose well-covered pixels are 8-connected (one blob to a detector)."""
        pairs = []
        kernel = np.ones((3, 3), np.uint8)
        for i in np.flatnonzero(visible):
            for j in self._overlapping(int(i)):
                if j <= i or not visible[j]:
                    continue
                if self._pair_touches(int(i), j, kernel):
                    pairs.append((int(i), int(j)))
        return tuple(pairs)

    def _pair_touches(self, i: int, j: int, kernel: np.ndarray) -> bool:
        wi, wj = self.windows[i], self.windows[j]
        u0, u1, v0, v1 = min(wi[0], wj[0]), max(wi[1], wj[1]), min(wi[2], wj[2]), max(wi[3], wj[3])
        masks = []
        for k, w in ((i, wi), (j, wj)):
            mask = np.zeros((v1 - v0, u1 - u0), np.uint8)
            part = self.pixel_coverage[k] >= TOUCH_COVERAGE
            mask[w[2] - v0 : w[3] - v0, w[0] - u0 : w[1] - u0] = part
            masks.append(mask)
        return bool((cv2.dilate(masks[0], kernel) & masks[1]).any())


# ----------------------------------------------------------------------------- chessboards


def board_object_points(cols: int, rows: int, square_mm: float) -> np.ndarray:
    """OpenCV's inner-corner object points (i * square, j * square, 0), i fastest."""
    grid = np.mgrid[0:cols, 0:rows].T.reshape(-1, 2) * square_mm
    return np.column_stack([grid, np.zeros(len(grid))])


def _board_to_camera(camera: Camera, pose: tuple) -> tuple[np.ndarray, np.ndarray]:
    rvec, tvec = pose[0], pose[1]
    rotation = cv2.Rodrigues(np.asarray(rvec, float).reshape(3))[0]
    return camera.R @ rotation, camera.R @ np.asarray(tvec, float).reshape(3) + camera.tvec


def board_corners_px(
    camera: Camera, pose: tuple, cols: int = 9, rows: int = 6, square_mm: float = 10.0
) -> np.ndarray:
    """True distorted pixel positions of the (cols * rows) inner corners, OpenCV order."""
    rotation = cv2.Rodrigues(np.asarray(pose[0], float).reshape(3))[0]
    world = board_object_points(cols, rows, square_mm) @ rotation.T + np.asarray(pose[1], float)
    return camera.project(world)


def render_chessboard(
    camera: Camera,
    cols: int = 9,
    rows: int = 6,
    square_mm: float = 10.0,
    pose: tuple | None = None,
    rng: np.random.Generator | None = None,
    blur_sigma: float = 0.0,
    noise_sigma: float = 2.0 / 255,
    supersample: int = 3,
) -> np.ndarray:
    """A chessboard view: float32 (H, W, 3). The board has (cols+1) x (rows+1) squares inside a
    white margin one square wide, on a grey background."""
    if pose is None or rng is None:
        raise ValueError("render_chessboard needs a pose and a random generator")
    rotation, translation = _board_to_camera(camera, pose)
    to_board = np.linalg.inv(np.column_stack([rotation[:, 0], rotation[:, 1], translation]))
    _, _, ideal = sample_rays(camera, (0, camera.width, 0, camera.height), supersample)
    h = ideal[..., 0, None] * to_board[:, 0] + ideal[..., 1, None] * to_board[:, 1] + to_board[:, 2]
    in_front = h[..., 2] > 0  # h = (X, Y, 1) / depth
    bx, by = h[..., 0] / h[..., 2], h[..., 1] / h[..., 2]
    values = _board_value(bx, by, cols, rows, square_mm)
    values = np.where(in_front, values, _BOARD_BACKGROUND)
    image = _block_sum(values, supersample) / supersample**2
    if blur_sigma > 0:
        image = cv2.GaussianBlur(image, (0, 0), blur_sigma)
    image = np.repeat(image[..., None], 3, axis=2).astype(np.float32)
    image *= np.array([0.97, 1.0, 1.02], np.float32)  # a faint colour cast
    if noise_sigma > 0:
        image += rng.standard_normal(image.shape, dtype=np.float32) * np.float32(noise_sigma)
    return np.clip(image, 0.0, 1.0)


_BOARD_BLACK, _BOARD_WHITE, _BOARD_BACKGROUND = 0.08, 0.86, 0.42


def _board_value(bx: np.ndarray, by: np.ndarray, cols: int, rows: int, square: float) -> np.ndarray:
    ix, iy = np.floor(bx / square), np.floor(by / square)
    squares = (ix >= -1) & (ix <= cols - 1) & (iy >= -1) & (iy <= rows - 1)
    paper = (bx >= -2 * square) & (bx < (cols + 1) * square)
    paper &= (by >= -2 * square) & (by < (rows + 1) * square)
    dark = ((ix + iy) % 2 == 0) & squares
    return np.where(dark, _BOARD_BLACK, np.where(paper, _BOARD_WHITE, _BOARD_BACKGROUND))


def _board_extent(cols: int, rows: int, square: float, margin: float) -> np.ndarray:
    lo_x, hi_x = -square - margin, cols * square + margin
    lo_y, hi_y = -square - margin, rows * square + margin
    edge = np.linspace(0.0, 1.0, 9)
    xs = np.r_[lo_x + (hi_x - lo_x) * edge, np.full(9, hi_x), hi_x - (hi_x - lo_x) * edge, np.full(9, lo_x)]
    ys = np.r_[np.full(9, lo_y), lo_y + (hi_y - lo_y) * edge, np.full(9, hi_y), hi_y - (hi_y - lo_y) * edge]
    return np.column_stack([xs, ys, np.zeros_like(xs)])


def _random_rotation(rng: np.random.Generator, max_tilt_deg: float) -> np.ndarray:
    """Board->camera rotation: board x ~ image right, y ~ image down, tilted and spun a little."""
    spin = np.deg2rad(rng.uniform(-20.0, 20.0))
    axis_angle = rng.uniform(0.0, 2.0 * np.pi)
    tilt = np.deg2rad(rng.uniform(0.3, 1.0) * max_tilt_deg)
    axis = np.array([np.cos(axis_angle), np.sin(axis_angle), 0.0])
    tilt_rotation = cv2.Rodrigues(axis * tilt)[0]
    spin_rotation = cv2.Rodrigues(np.array([0.0, 0.0, spin]))[0]
    return tilt_rotation @ spin_rotation


def _pose_from_camera(camera: Camera, rotation_bc: np.ndarray, t_bc: np.ndarray) -> tuple:
    rotation_bw = camera.R.T @ rotation_bc
    t_bw = camera.R.T @ (t_bc - camera.tvec)
    return cv2.Rodrigues(rotation_bw)[0].ravel(), t_bw


def _propose_pose(
    camera: Camera, rng: np.random.Generator, target_px: np.ndarray, cols: int, rows: int, square: float
) -> tuple:
    rotation = _random_rotation(rng, 35.0)
    board_width = (cols + 1) * square
    depth = camera.K[0, 0] * board_width / (camera.width * rng.uniform(0.38, 0.6))
    ray = camera.normalised_coords(target_px[None])[0]
    centre_cam = np.r_[ray, 1.0] * depth
    centre_board = np.array([(cols - 1) * square / 2, (rows - 1) * square / 2, 0.0])
    return _pose_from_camera(camera, rotation, centre_cam - rotation @ centre_board)


def _fraction_inside(camera: Camera, pose: tuple, points: np.ndarray, margin: float) -> float:
    rotation = cv2.Rodrigues(np.asarray(pose[0], float))[0]
    pixels = camera.project(points @ rotation.T + pose[1])
    return float(camera.in_image(pixels, margin).mean())


def chessboard_poses(
    camera: Camera,
    n_good: int,
    n_bad: int,
    rng: np.random.Generator,
    cols: int = 9,
    rows: int = 6,
    square_mm: float = 10.0,
) -> list[tuple[np.ndarray, np.ndarray, str]]:
    """Board->world poses in front of `camera`: n_good fully visible views spread over the image
    (tilts up to 35 deg), then n_bad alternating "cut_off" (a third to a half of the corners
    outside the image) and "blurred" (fully visible; render with blur_sigma=BLURRED_VIEW_SIGMA_PX,
    which defeats the corner detector)."""
    whole = _board_extent(cols, rows, square_mm, 0.5 * square_mm)
    corners = board_object_points(cols, rows, square_mm)
    targets = _spread_targets(camera, n_good, rng)
    poses = [(*_good_pose(camera, rng, t, whole, cols, rows, square_mm), "good") for t in targets]
    for k in range(n_bad):
        if k % 2 == 0:
            poses.append((*_cut_off_pose(camera, rng, corners, cols, rows, square_mm), "cut_off"))
        else:
            target = np.array(camera.size, float) / 2 + rng.uniform(-60, 60, 2)
            poses.append((*_good_pose(camera, rng, target, whole, cols, rows, square_mm), "blurred"))
    return poses


def _spread_targets(camera: Camera, n: int, rng: np.random.Generator) -> list[np.ndarray]:
    """Board centres cycling over a 3 x 3 grid of the image, so corners and edges get covered."""
    fractions = [(fx, fy) for fy in (0.3, 0.5, 0.7) for fx in (0.28, 0.5, 0.72)]
    order = [4, 0, 8, 2, 6, 1, 7, 3, 5]
    size = np.array(camera.size, float)
    return [
        np.array(fractions[order[k % 9]]) * size + rng.uniform(-20, 20, 2) for k in range(n)
    ]


def _good_pose(
    camera: Camera, rng: np.random.Generator, target: np.ndarray, whole: np.ndarray,
    cols: int, rows: int, square: float,
) -> tuple:
    centre = np.array(camera.size, float) / 2
    for attempt in range(200):
        pull = min(attempt / 100.0, 1.0)  # drift towards the image centre if it does not fit
        aim = target + (centre - target) * pull
        pose = _propose_pose(camera, rng, aim, cols, rows, square)
        if _fraction_inside(camera, pose, whole, 4.0) == 1.0:
            return pose
    raise RuntimeError("could not place a fully visible chessboard")


def _cut_off_pose(
    camera: Camera, rng: np.random.Generator, corners: np.ndarray, cols: int, rows: int, square: float
) -> tuple:
    size = np.array(camera.size, float)
    for _ in range(500):
        side = rng.integers(4)
        along = rng.uniform(0.3, 0.7)
        edge = [(0.0, along), (1.0, along), (along, 0.0), (along, 1.0)][side]
        target = np.array(edge) * size + rng.normal(0, 25, 2)
        pose = _propose_pose(camera, rng, target, cols, rows, square)
        if 0.5 <= _fraction_inside(camera, pose, corners, 0.0) <= 0.67:
            return pose
    raise RuntimeError("could not place a cut-off chessboard")
