"""Static-viseme baselines on the same timing as the VTU method: linear, cosine, Cohen-Massaro.

Static visemes come from the bank itself: a viseme's pose is the NaN-aware mean, per marker
and axis, of every unit pose at that viseme's centre (the last frame of each unit a->v and the
first frame of each unit v->b). Each viseme's target sits at its centre frame.

- linear: straight lines between consecutive targets.
- cosine: the same with the ease-in/ease-out weight (1 - cos(pi u)) / 2 (Parke 1972).
- cohen-massaro: every target k pulls with dominance D_k(t) = alpha * exp(-theta * |t - t_k|^c)
  (Cohen & Massaro 1993, the published shape), the track is sum(D_k T_k) / sum(D_k). alpha = 1
  for every viseme; theta (1/s^c) and c are FITTED per bank, by least squares over the bank's
  own units (each unit a->b predicted from the targets of a and b at its two ends), on a grid of
  theta 0.5 ... 500 (48 log steps) and c in {0.5, 1, 1.5, 2}. No parameter comes from the
  simulator's articulation model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

METHODS = ("vtu", "linear", "cosine", "cohen-massaro")
_THETAS = np.geomspace(0.5, 500.0, 48)
_EXPONENTS = (0.5, 1.0, 1.5, 2.0)


@dataclass(frozen=True)
class Dominance:
    theta: float  # 1 / s^c
    c: float
    alpha: float
    rms: float  # fit residual over the bank's units (lip-relative units)
    samples: int  # marker-axis values the fit used
    fitted: bool = True  # False: the bank chain has no unit to fit on


def static_poses(units) -> dict[int, np.ndarray]:
    """viseme -> (n, 3) mean pose at its centre over the units (NaN where no unit has it)."""
    sums: dict[int, list[np.ndarray]] = {}
    for (a, b), unit in units.items():
        sums.setdefault(a, []).append(unit.frames[0])
        sums.setdefault(b, []).append(unit.frames[-1])
    poses = {}
    for viseme, stack in sums.items():
        values = np.stack(stack)
        present = np.isfinite(values)
        count = present.sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            poses[viseme] = np.where(present, values, 0.0).sum(axis=0) / count
        poses[viseme][count == 0] = np.nan
    return poses


def interpolate(start: np.ndarray, end: np.ndarray, length: int, curve: str) -> np.ndarray:
    """(length, n, 3) from `start` to `end` (both included) along a linear or cosine weight."""
    u = np.linspace(0.0, 1.0, length)
    if curve == "cosine":
        u = (1.0 - np.cos(np.pi * u)) / 2.0
    return start[None] + u[:, None, None] * (end - start)[None]


def piecewise(targets: np.ndarray, centres: np.ndarray, curve: str) -> np.ndarray:
    """(F, n, 3) through targets (K, n, 3) at integer frames `centres` (K,), F = centres[-1]+1."""
    frames = np.arange(int(centres[-1]) + 1)
    k = np.minimum(np.searchsorted(centres, frames, side="right") - 1, len(centres) - 2)
    u = (frames - centres[k]) / (centres[k + 1] - centres[k])
    if curve == "cosine":
        u = (1.0 - np.cos(np.pi * u)) / 2.0
    return targets[k] + u[:, None, None] * (targets[k + 1] - targets[k])


def dominance_weights(times: np.ndarray, centres: np.ndarray, dom: Dominance) -> np.ndarray:
    """(K, F) D_k(t) for frame times (F,) and target times (K,), seconds."""
    distance = np.abs(times[None, :] - centres[:, None])
    return dom.alpha * np.exp(-dom.theta * distance**dom.c)


def cohen_massaro(
    targets: np.ndarray, centres_s: np.ndarray, times: np.ndarray, dom: Dominance
) -> np.ndarray:
    """(F, n, 3): sum_k D_k(t) T_k / sum_k D_k(t); a target without a marker does not pull it."""
    weights = dominance_weights(times, centres_s, dom)  # (K, F)
    present = np.isfinite(targets)  # (K, n, 3)
    values = np.where(present, targets, 0.0)
    num = np.einsum("kf,kna->fna", weights, values)
    den = np.einsum("kf,kna->fna", weights, present.astype(float))
    with np.errstate(invalid="ignore", divide="ignore"):
        out = num / den
    out[den == 0] = np.nan
    return out


def fit_dominance(units, poses: dict[int, np.ndarray], fps: float) -> Dominance:
    """theta and c of the two-target Cohen-Massaro curve that best fits the bank's units."""
    times, spans, observed, starts, ends = [], [], [], [], []
    for (a, b), unit in sorted(units.items()):
        length = len(unit.frames)
        values = unit.frames.reshape(length, -1)
        times.append(np.arange(length) / fps)
        spans.append(np.full(length, (length - 1) / fps))
        observed.append(values)
        starts.append(np.broadcast_to(poses[a].reshape(1, -1), values.shape))
        ends.append(np.broadcast_to(poses[b].reshape(1, -1), values.shape))
    if not observed:
        raise ValueError("a Cohen-Massaro fit needs at least one unit in the bank")
    t, d = np.concatenate(times), np.concatenate(spans)
    obs, t_a, t_b = (np.concatenate(x) for x in (observed, starts, ends))
    valid = np.isfinite(obs) & np.isfinite(t_a) & np.isfinite(t_b)
    obs, t_a, t_b = (np.where(valid, x, 0.0) for x in (obs, t_a, t_b))
    best = (np.inf, 1.0, 1.0)
    for c in _EXPONENTS:
        gap = (t**c - np.abs(d - t) ** c)[:, None]  # |t - 0|^c - |t - d|^c
        for theta in _THETAS:
            with np.errstate(over="ignore"):
                weight = 1.0 / (1.0 + np.exp(-theta * gap))
            residual = np.where(valid, t_a + weight * (t_b - t_a) - obs, 0.0)
            sse = float(np.sum(residual * residual))
            if sse < best[0] - 1e-12:
                best = (sse, float(theta), float(c))
    samples = int(valid.sum())
    return Dominance(best[1], best[2], 1.0, float(np.sqrt(best[0] / max(samples, 1))), samples)
