"""Per-participant appearance of a simulated session: marker hue and uneven lighting.

Both are off by default (config simulate.marker_hue: null, simulate.lighting.unevenness: 0), and
then the scene is exactly render.DEFAULT_APPEARANCE with the layout's marker colour.

- Marker hue: the participant's markers get a hue drawn uniformly from [low, high] (OpenCV scale,
  H 0-180), with the saturation and value of the layout's colour_bgr (a different paint batch
  or white balance per session). Shading scales all channels alike and the specular highlight
  adds to all alike, so the rendered hue stays the drawn one except where a marker's edge
  mixes with the skin.
- Uneven lighting, amount u in [0, 1]: the key light turns sideways by u x KEY_TURN_DEG, the two
  fill lights become unequal by +-u x FILL_IMBALANCE, and each camera's frame gets a linear
  brightness ramp in a random direction, reaching +-u x RAMP_AT_EDGE at the frame's border
  (light falling off across the frame). Each magnitude is drawn between half and all of that,
  either sign; the ramp is 1 at the frame centre.
"""

from __future__ import annotations

import colorsys
import copy
from typing import Any

import numpy as np

from vtukit.sim.articulation import draw_magnitude, draw_signed
from vtukit.sim.optics import Camera
from vtukit.sim.render import DEFAULT_APPEARANCE

KEY_TURN_DEG = 40.0
FILL_IMBALANCE = 0.8
RAMP_AT_EDGE = 0.5


def with_hue(colour_bgr: tuple[float, float, float], hue: float) -> list[float]:
    """The colour (0-255 BGR) with its hue replaced (OpenCV H, 0-180), saturation and value kept."""
    b, g, r = (c / 255.0 for c in colour_bgr)
    _, s, v = colorsys.rgb_to_hsv(r, g, b)
    r, g, b = colorsys.hsv_to_rgb(hue / 180.0, s, v)
    return [255.0 * b, 255.0 * g, 255.0 * r]


def marker_hue(hue_range: list[float] | None, rng: np.random.Generator) -> float | None:
    """The participant's marker hue, or None (the layout's colour) without a range."""
    if not hue_range:
        return None
    low, high = (float(h) for h in hue_range)
    if not 0.0 <= low <= high <= 180.0:
        raise ValueError(f"simulate.marker_hue must be [low, high] within 0-180, got {hue_range}")
    return float(rng.uniform(low, high))


def session_appearance(
    colour_bgr: tuple[int, int, int],
    hue: float | None,
    unevenness: float,
    rng: np.random.Generator,
) -> dict[str, Any] | None:
    """The FaceScene appearance of one session, or None (the defaults) when nothing varies."""
    if hue is None and unevenness == 0:
        return None
    appearance = copy.deepcopy(DEFAULT_APPEARANCE)
    if hue is not None:
        appearance["marker_bgr"] = with_hue(colour_bgr, hue)
    if unevenness > 0:
        key, left, right = appearance["lights"]
        key["direction"] = _turned(key["direction"], draw_signed(rng, unevenness * KEY_TURN_DEG))
        imbalance = draw_signed(rng, unevenness * FILL_IMBALANCE)
        left["intensity"] *= 1.0 + imbalance
        right["intensity"] *= 1.0 - imbalance
    return appearance


def _turned(direction: list[float], degrees: float) -> list[float]:
    """A direction turned about the world y axis (up)."""
    a = np.deg2rad(degrees)
    x, y, z = direction
    return [float(np.cos(a) * x + np.sin(a) * z), float(y), float(-np.sin(a) * x + np.cos(a) * z)]


def light_ramp(camera: Camera, unevenness: float, rng: np.random.Generator) -> np.ndarray | None:
    """(H, W) float32 brightness gain of one camera's frames: 1 at the centre, linear across the
    frame to 1 +- the drawn amount at the border; None without unevenness."""
    if unevenness == 0:
        return None
    amount = draw_magnitude(rng, unevenness * RAMP_AT_EDGE)
    angle = rng.uniform(0.0, 2.0 * np.pi)
    w, h = camera.size
    u = (np.arange(w, dtype=np.float32) - (w - 1) / 2) / ((w - 1) / 2)
    v = (np.arange(h, dtype=np.float32) - (h - 1) / 2) / ((h - 1) / 2)
    c, s = np.float32(np.cos(angle)), np.float32(np.sin(angle))
    along = c * u[None, :] + s * v[:, None]  # -1 .. 1 at the border along the ramp's direction
    along /= np.abs(along).max()
    return (1.0 + np.float32(amount) * along).astype(np.float32)
