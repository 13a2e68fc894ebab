"""Öhman's coarticulation model (Öhman 1966, 1967), the simulator's second model
(config simulate.coarticulation: ohman; the default `dominance` is articulation.py's).

Structurally unlike the dominance model, where every gesture's target enters a weighted mean
whose weights fall off exponentially with distance in time:

1. A slow vowel-to-vowel carrier per articulatory parameter: the vowels' (and silences')
   targets, held over each vowel's core, joined by a raised-cosine transition that runs from
   one vowel's core to the next across however many consonants lie between them. The next
   vowel is anticipated from the end of the previous one, whatever the consonants' duration.
2. Consonant gestures superimposed as local perturbations, weighted by a coarticulation
   function k (Öhman's "degree of freedom"): per consonant class and parameter, how far the
   consonant pulls that parameter to its own target (1: fully, e.g. the lips' closure for P B
   M; 0: not at all, e.g. lip rounding for K, so the vowels' rounding runs through it):

       goal(t) = v(t) + sum_c k_c w_c(t) (target_c - v(t)) / max(1, sum_c k_c w_c(t))

   w_c(t) is the consonant's activation in time: 1 over its core (the middle half of the
   phone), raised-cosine ramps of ONSET_S before and OFFSET_S after.

The speech window (neutral hold, final settling), the speaker's targets and the second-order
dynamics after it are articulation.py's, shared by both models.
"""

from __future__ import annotations

import numpy as np

# Parameter order: articulation.PARAMS (jaw, spread, protrusion, upper_raise, lower_tuck,
# closure). Coarticulation function k per consonant class; a class not listed has k = 0.
# fmt: off
COARTICULATION: dict[str, tuple[float, float, float, float, float, float]] = {
    "bilabial":     (0.6, 0.1, 0.1, 0.3, 0.5, 1.0),
    "labiodental":  (0.9, 0.2, 0.3, 0.7, 1.0, 1.0),
    "dental":       (0.5, 0.2, 0.2, 0.4, 0.5, 0.5),
    "alveolar":     (0.3, 0.1, 0.1, 0.2, 0.3, 0.5),
    "sibilant":     (0.8, 0.3, 0.3, 0.3, 0.3, 0.5),
    "postalveolar": (0.5, 0.8, 0.8, 0.5, 0.3, 0.5),
    "velar":        (0.25, 0.05, 0.05, 0.2, 0.3, 0.5),
    "lateral":      (0.35, 0.2, 0.2, 0.3, 0.3, 0.5),
    "rhotic":       (0.35, 0.7, 0.7, 0.4, 0.3, 0.5),
    "glide_round":  (0.4, 0.9, 0.9, 0.4, 0.3, 0.5),
    "glide_spread": (0.3, 0.6, 0.4, 0.3, 0.3, 0.5),
    "aspirate":     (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),  # HH: the vowels' carrier alone
}
# fmt: on
N_PARAMS = 6
# Consonant activation ramps (s) per parameter: before the core (anticipation), after it.
ONSET_S = np.array([0.07, 0.06, 0.06, 0.05, 0.05, 0.04])
OFFSET_S = np.array([0.07, 0.06, 0.06, 0.05, 0.05, 0.045])


def is_carrier(kind: str) -> bool:
    """Vowels and silence carry the slow vowel-to-vowel track; everything else perturbs it."""
    return kind.endswith("vowel") or kind == "rest"


def carrier(
    t: np.ndarray, core_start: np.ndarray, core_end: np.ndarray, target: np.ndarray
) -> np.ndarray:
    """(T, P) the anchors' targets held over their cores, raised-cosine transitions between
    consecutive anchors, held before the first and after the last. Anchors in time order."""
    out = np.empty((t.size, target.shape[1]))
    out[:] = target[0]
    for k in range(len(target)):
        out[t >= core_start[k]] = target[k]
        if k + 1 < len(target):
            start, end = core_end[k], core_start[k + 1]
            between = (t > start) & (t < end)
            fraction = (t[between] - start) / max(end - start, 1e-12)
            blend = 0.5 - 0.5 * np.cos(np.pi * fraction)
            out[between] = target[k] + blend[:, None] * (target[k + 1] - target[k])
    return out


def activation(
    t: np.ndarray, core_start: float, core_end: float, onset: np.ndarray, offset: np.ndarray
) -> np.ndarray:
    """(T, P) 1 over [core_start, core_end], raised-cosine ramps of onset / offset seconds."""
    before = np.clip((core_start - t[:, None]) / onset[None, :], 0.0, 1.0)
    after = np.clip((t[:, None] - core_end) / offset[None, :], 0.0, 1.0)
    return 0.5 + 0.5 * np.cos(np.pi * np.maximum(before, after))


def target_tracks(
    t: np.ndarray,
    kinds: tuple[str, ...],
    core_start: np.ndarray,
    core_end: np.ndarray,
    target: np.ndarray,
    window: np.ndarray,
) -> np.ndarray:
    """(T, P) Öhman goal tracks of a take's gestures (in time order), times the speech window
    (0 = rest, the speaker's neutral)."""
    anchors = np.array([is_carrier(kind) for kind in kinds])
    if not anchors.any():
        raise ValueError("the Öhman model needs a vowel or a silence in the take")
    vowel = carrier(t, core_start[anchors], core_end[anchors], target[anchors])
    pull = np.zeros_like(vowel)
    weight = np.zeros_like(vowel)
    for g in np.flatnonzero(~anchors):
        k = np.asarray(COARTICULATION.get(kinds[g], (0.0,) * N_PARAMS))
        if not k.any():
            continue
        w = k[None, :] * activation(t, core_start[g], core_end[g], ONSET_S, OFFSET_S)
        pull += w * (target[g][None, :] - vowel)
        weight += w
    return window[:, None] * (vowel + pull / np.maximum(weight, 1.0))
