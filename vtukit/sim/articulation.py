"""Articulatory motion model of the simulator: phones -> per-frame 3D marker positions (mm).

Pipeline of the model, per take:

1. `plan_timing`: ARPAbet words -> contiguous phone segments (per-phone base durations x speaker
   rate x take rate x a long-word factor x jitter), silence before and after.
2. Articulatory parameters (`PARAMS`): jaw opening at the chin (mm), lip spreading (+) /
   rounding (-) per commissure (mm), protrusion at the lips' centre (mm), upper-lip raise (mm),
   lower-lip tuck for F/V (mm) and bilabial closure effort (0 = none, 1 = full closure).
   Every phone has a target per parameter (`articulatory_targets`); diphthongs have two.
3. Coarticulation after Cohen & Massaro (1993): each gesture's target is weighted by a dominance
   alpha * exp(-(tau / sigma)^c), tau = time outside the middle half of the gesture, sigma
   different before (anticipation) and after (carry-over) and per parameter; the target track of
   a parameter is the dominance-weighted mean of all gestures' targets. Rounding reaches several
   segments ahead; bilabial closure is highly dominant; the jaw is weak for most consonants.
   Silence is a rest target of low dominance. This is the default coarticulation model
   (`dominance`); `ohman` (vtukit/sim/ohman.py, config simulate.coarticulation) replaces this
   step by Öhman's vowel-to-vowel carrier with consonant perturbations.
4. Second-order dynamics per parameter (near-critically damped, 8-15 Hz; the closure is
   under-damped, which gives the release bounce), integrated exactly (zero-order hold) on a
   ~1 kHz grid that contains every frame time.
5. Parameters -> marker displacements with smooth per-marker weights from the layout (role and
   x / half-width), then lip contact: the lips cannot pass through each other; pressing them
   together compresses them a little (bounded) and bulges them forward.

Frames: frame i is at t = i / fps, n_frames = round(total_duration * fps). Frames before
neutral_frames / fps are exactly the speaker's neutral (the pipeline's template): before that
instant the speech gestures have no dominance at all and the dynamics are at rest. The gestures
fade out by SETTLE_S before the end so that the last frames are back at rest (< 0.05 mm).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.linalg import expm

from vtukit.core.layout import MarkerLayout
from vtukit.core.lipscale import lip_scale
from vtukit.sim import ohman

PARAMS = ("jaw", "spread", "protrusion", "upper_raise", "lower_tuck", "closure")
JAW, SPREAD, PROTRUSION, UPPER_RAISE, LOWER_TUCK, CLOSURE = range(len(PARAMS))
LIP_ROLES = ("commissure", "upper", "lower")
ROLES = (*LIP_ROLES, "chin")
COARTICULATION_MODELS = ("dominance", "ohman")

# Dominance shape per parameter: exponent c, reach before (anticipation) and after (carry-over).
_EXPONENT = np.array([1.5, 1.0, 1.0, 1.5, 2.0, 2.0])
_SIGMA_ANT = np.array([0.06, 0.07, 0.07, 0.05, 0.04, 0.025])
_SIGMA_CAR = np.array([0.06, 0.06, 0.06, 0.05, 0.04, 0.028])
# Rounded gestures reach much further ahead on spreading/rounding and protrusion.
_ROUNDED_SIGMA_ANT, _ROUNDED_SIGMA_CAR = 0.14, 0.08
_REST_SIGMA = 0.06

# Dominance magnitude per gesture class and parameter (jaw, spread, protrusion, raise, tuck,
# closure), and whether the class is lip-rounded (long anticipatory reach). The jaw is weak for
# most consonants but constrained (high) for labiodentals and sibilants.
_CLASSES: dict[str, tuple[tuple[float, ...], bool]] = {
    "vowel": ((1.0, 0.8, 0.6, 0.6, 0.3, 1.0), False),
    "rounded_vowel": ((1.0, 1.0, 1.0, 0.6, 0.3, 1.0), True),
    "reduced_vowel": ((0.5, 0.4, 0.4, 0.3, 0.2, 0.6), False),
    "bilabial": ((0.7, 0.15, 0.15, 0.3, 1.0, 8.0), False),
    "labiodental": ((1.5, 0.2, 0.3, 0.8, 3.0, 1.0), False),
    "dental": ((0.5, 0.2, 0.2, 0.4, 0.5, 0.5), False),
    "alveolar": ((0.35, 0.15, 0.15, 0.3, 0.3, 0.4), False),
    "sibilant": ((1.2, 0.3, 0.3, 0.3, 0.3, 0.4), False),
    "postalveolar": ((0.5, 0.8, 0.8, 0.6, 0.3, 0.4), True),
    "velar": ((0.3, 0.1, 0.1, 0.2, 0.3, 0.4), False),
    "lateral": ((0.4, 0.2, 0.2, 0.3, 0.3, 0.4), False),
    "rhotic": ((0.4, 0.8, 0.8, 0.4, 0.3, 0.4), True),
    "glide_round": ((0.5, 1.2, 1.2, 0.5, 0.3, 0.4), True),
    "glide_spread": ((0.4, 0.6, 0.4, 0.3, 0.3, 0.4), False),
    "aspirate": ((0.03,) * 6, False),  # HH takes the shape of its neighbours
    "rest": ((0.25,) * 6, False),
}


@dataclass(frozen=True)
class _Gesture:
    kind: str
    target: tuple[float, float, float, float, float, float]


def _g(
    kind: str,
    jaw: float,
    spread: float,
    protrusion: float = 0.0,
    raise_: float = 0.0,
    tuck: float = 0.0,
    closure: float = 0.0,
) -> _Gesture:
    return _Gesture(kind, (jaw, spread, protrusion, raise_, tuck, closure))


# Targets: jaw mm at the chin, spread mm per commissure (- = rounding), protrusion mm at the
# centre, upper-lip raise mm, lower-lip tuck mm, closure effort. Diphthongs: two gestures.
_PHONES: dict[str, tuple[_Gesture, ...]] = {
    "AA": (_g("vowel", 14.0, 0.5, 0.0, 1.5),),
    "AE": (_g("vowel", 10.0, 2.5, 0.0, 2.0),),
    "AH": (_g("vowel", 8.0, 0.5, 0.0, 1.0),),
    "AO": (_g("rounded_vowel", 11.0, -3.0, 2.0, 1.0),),
    "AX": (_g("reduced_vowel", 5.0, 0.0, 0.0, 0.5),),
    "AXR": (_g("reduced_vowel", 5.0, -2.5, 2.0, 1.0),),
    "EH": (_g("vowel", 8.0, 2.5, 0.0, 1.5),),
    "ER": (_g("rounded_vowel", 5.0, -3.5, 3.0, 1.0),),
    "IH": (_g("vowel", 5.0, 3.0, 0.0, 1.0),),
    "IX": (_g("reduced_vowel", 4.0, 1.5, 0.0, 0.5),),
    "IY": (_g("vowel", 3.0, 4.0, -0.5, 1.0),),
    "UH": (_g("rounded_vowel", 5.0, -4.5, 3.0, 0.5),),
    "UW": (_g("rounded_vowel", 3.0, -7.5, 5.0, 0.5),),
    "AY": (_g("vowel", 12.0, 0.5, 0.0, 1.5), _g("vowel", 4.0, 3.5, 0.0, 1.0)),
    "AW": (_g("vowel", 12.0, 0.0, 0.0, 1.5), _g("rounded_vowel", 4.0, -6.0, 4.5, 0.5)),
    "OY": (_g("rounded_vowel", 9.0, -4.0, 3.0, 1.0), _g("vowel", 4.0, 3.0, 0.0, 1.0)),
    "EY": (_g("vowel", 7.0, 2.5, 0.0, 1.5), _g("vowel", 3.5, 3.5, 0.0, 1.0)),
    "OW": (_g("rounded_vowel", 9.0, -3.5, 2.5, 1.0), _g("rounded_vowel", 4.0, -6.5, 4.5, 0.5)),
    **{p: (_g("bilabial", 2.0, 0.0, 0.5, 0.0, 0.0, 1.0),) for p in ("P", "B", "M")},
    **{p: (_g("labiodental", 2.5, 0.5, 0.0, 1.5, 4.0),) for p in ("F", "V")},
    **{p: (_g("dental", 4.0, 1.0, 0.0, 1.5),) for p in ("TH", "DH")},
    **{p: (_g("alveolar", 3.5, 1.0, 0.0, 0.5),) for p in ("T", "D", "N")},
    **{p: (_g("sibilant", 2.0, 2.0, 0.0, 0.5),) for p in ("S", "Z")},
    **{p: (_g("postalveolar", 3.0, -4.0, 4.5, 2.0),) for p in ("SH", "ZH", "CH", "JH")},
    **{p: (_g("velar", 5.0, 0.5, 0.0, 0.5),) for p in ("K", "G", "NG")},
    "L": (_g("lateral", 5.0, 1.0, 0.0, 1.0),),
    "R": (_g("rhotic", 4.0, -3.5, 3.0, 1.0),),
    "W": (_g("glide_round", 2.5, -8.0, 5.5, 0.5),),
    "Y": (_g("glide_spread", 3.0, 3.5, 0.0, 1.0),),
    "HH": (_g("aspirate", 7.0, 0.0, 0.0, 1.0),),
    "": (_g("rest", 0.0, 0.0),),
}

# Base durations (s) at speaker rate 1: vowels 110-150 ms, reduced vowels shorter, diphthongs
# longer, stops 70-90 ms including the closure, fricatives ~90 ms, sonorants 60-80 ms.
# fmt: off
_BASE_S: dict[str, float] = {
    "AA": 0.150, "AE": 0.150, "AH": 0.110, "AO": 0.150, "AX": 0.070, "AXR": 0.110,
    "EH": 0.120, "ER": 0.140, "IH": 0.100, "IX": 0.070, "IY": 0.130, "UH": 0.110, "UW": 0.140,
    "AY": 0.190, "AW": 0.200, "OY": 0.210, "EY": 0.170, "OW": 0.170,
    "P": 0.085, "B": 0.075, "T": 0.080, "D": 0.070, "K": 0.085, "G": 0.075,
    "CH": 0.110, "JH": 0.100,
    "F": 0.095, "V": 0.080, "TH": 0.095, "DH": 0.070, "S": 0.100, "Z": 0.085,
    "SH": 0.105, "ZH": 0.090, "HH": 0.065,
    "M": 0.075, "N": 0.065, "NG": 0.075, "L": 0.070, "R": 0.070, "W": 0.070, "Y": 0.060,
}
# fmt: on
_VOWELS = frozenset(p for p, g in _PHONES.items() if g[0].kind.endswith("vowel") or len(g) == 2)
_STRESS_FACTOR = {"1": 1.1, "2": 1.0, "0": 0.85, "": 1.0}
_SILENCE_LABELS = frozenset({"", "SIL", "SP"})
_MIN_PHONE_S = 0.03

# Natural frequency (Hz) and damping ratio per parameter, before per-speaker variation.
_NATURAL_HZ = np.array([8.0, 9.0, 8.0, 11.0, 13.0, 12.0])
_DAMPING = np.array([1.0, 1.0, 1.0, 0.9, 0.85, 0.65])
_INTERNAL_HZ = 1000.0

# Onset/offset of the speech gestures relative to the neutral hold and the end of the take.
RAMP_IN_S = 0.10
RAMP_OUT_S = 0.15
SETTLE_S = 0.25

# Lip contact: the virtual closing target lies PRESS_MM past contact; compression saturates at
# COMPRESSION_MM; full compression bulges the lips BULGE_MM forward. The lower lip (carried by
# the jaw) does most of the closing movement.
PRESS_MM = 2.5
COMPRESSION_MM = 0.6
BULGE_MM = 1.0
_UPPER_SHARE, _LOWER_SHARE = 0.35, 0.65
_SMOOTH_MM = 0.5  # width of the smooth split of spread/round at 0


@dataclass(frozen=True)
class Gains:
    """Per-speaker articulation gains (1 = the table's average speaker)."""

    jaw: float = 1.0
    spreading: float = 1.0
    rounding: float = 1.0
    protrusion: float = 1.0
    upper_raise: float = 1.0
    lower_tuck: float = 1.0


@dataclass(frozen=True, eq=False)
class Speaker:
    """Per-speaker anatomy and habits, drawn once per participant (`make_speaker`)."""

    neutral_mm: np.ndarray  # (n, 3) rest positions, head frame
    roles: tuple[str, ...]  # marker roles, as in the layout
    gains: Gains = Gains()
    width_scale: float = 1.0  # this speaker's lip width / the layout's (scales spread, round)
    rate: float = 1.0  # duration multiplier (> 1 = slower speaker)
    natural_hz: np.ndarray = field(default_factory=_NATURAL_HZ.copy)  # (len(PARAMS),)
    damping: np.ndarray = field(default_factory=_DAMPING.copy)  # (len(PARAMS),)
    target_jitter: float = 0.06  # relative sd of a gesture's target between takes
    timing_jitter: float = 0.07  # sd of log phone duration between takes
    take_rate_jitter: float = 0.04  # sd of log pace of a whole take


@dataclass(frozen=True)
class Segment:
    phone: str  # ARPAbet, stress digits allowed; "" = silence
    start: float  # seconds
    end: float


def _clipped_normal(
    rng: np.random.Generator, mean: float, sd: float, size=None, n_sd: float = 2.5
) -> np.ndarray | float:
    return np.clip(rng.normal(mean, sd, size), mean - n_sd * sd, mean + n_sd * sd)


def make_speaker(layout: MarkerLayout, rng: np.random.Generator) -> Speaker:
    """Draw a participant: rest shape scaled from the layout, gains, rate and dynamics."""
    unknown = set(layout.roles) - set(ROLES)
    if unknown:
        raise ValueError(f"marker roles {sorted(unknown)} unknown to the motion model")
    scale = np.array(
        [
            _clipped_normal(rng, 1.0, 0.07),
            _clipped_normal(rng, 1.0, 0.1),
            _clipped_normal(rng, 1.0, 0.1),
        ]
    )
    neutral = layout.neutral_mm * scale + _symmetric_jitter(layout.neutral_mm, rng)
    gains = Gains(*(float(g) for g in _clipped_normal(rng, 1.0, 0.12, 6)))
    natural_hz = _NATURAL_HZ * _clipped_normal(rng, 1.0, 0.08, len(PARAMS))
    damping = np.clip(_DAMPING + rng.normal(0.0, 0.04, len(PARAMS)), 0.5, 1.1)
    return Speaker(
        neutral_mm=neutral,
        roles=tuple(layout.roles),
        gains=gains,
        width_scale=float(scale[0]),
        rate=float(_clipped_normal(rng, 1.0, 0.1)),
        natural_hz=natural_hz,
        damping=damping,
    )


def _symmetric_jitter(
    neutral: np.ndarray, rng: np.random.Generator, limit_mm: float = 0.35
) -> np.ndarray:
    """Per-marker jitter, mirrored left/right (midline markers stay on x = 0) plus a trace."""
    mirrored = neutral * np.array([-1.0, 1.0, 1.0])
    partner = np.argmin(np.linalg.norm(neutral[:, None] - mirrored[None], axis=2), axis=1)
    raw = np.clip(rng.normal(0.0, 0.15, neutral.shape), -0.3, 0.3)
    flip = np.array([-1.0, 1.0, 1.0])
    symmetric = 0.5 * (raw + raw[partner] * flip)
    asymmetric = np.clip(rng.normal(0.0, 0.03, neutral.shape), -0.05, 0.05)
    return np.clip(symmetric + asymmetric, -limit_mm, limit_mm)


@dataclass(frozen=True)
class LipShape:
    """How far a speaker's rest lips depart from the layout's proportions (config
    simulate.speaker; all 0 = the layout scaled, as make_speaker draws it). Each deviation is
    drawn per speaker with a magnitude between half the value and the value, either sign."""

    lip_ratio: float = 0.0  # relative deviation of the lip height / width ratio from the layout's
    asymmetry: float = 0.0  # one half-mouth larger by this fraction, the other smaller
    cupid_bow_mm: float = 0.0  # extra depth of the cupid's bow (peaks up, centre down)

    @property
    def neutral(self) -> bool:
        return self.lip_ratio == 0.0 and self.asymmetry == 0.0 and self.cupid_bow_mm == 0.0


def reshape_lips(
    speaker: Speaker, layout: MarkerLayout, shape: LipShape, rng: np.random.Generator
) -> Speaker:
    """The speaker with rest lips reshaped: a deeper cupid's bow, an asymmetric mouth (one half
    scaled up in x, y and z, the other down, the corners at different heights), then the lip
    markers' y scaled about the mouth line so that the height / width ratio is the layout's
    times (1 + d). The chin and the motion model's gains stay as drawn."""
    if shape.neutral:
        return speaker
    neutral = speaker.neutral_mm.copy()
    roles = np.array(layout.roles)
    lips = np.isin(roles, LIP_ROLES)
    if shape.cupid_bow_mm > 0:
        _deepen_cupid_bow(neutral, roles, draw_magnitude(rng, shape.cupid_bow_mm))
    if shape.asymmetry > 0:
        _make_asymmetric(neutral, roles, lips, draw_signed(rng, shape.asymmetry))
    if shape.lip_ratio > 0:
        template = lip_scale(layout.neutral_mm, layout)
        target = template.height / template.width * (1.0 + draw_signed(rng, shape.lip_ratio))
        now = lip_scale(neutral, layout)
        neutral[lips, 1] *= target / (now.height / now.width)
    return replace(speaker, neutral_mm=neutral)


def draw_magnitude(rng: np.random.Generator, value: float) -> float:
    """A deviation between half the value and the value (the simulator's realistic options)."""
    return float(value * rng.uniform(0.5, 1.0))


def draw_signed(rng: np.random.Generator, value: float) -> float:
    """draw_magnitude with a random sign."""
    return draw_magnitude(rng, value) * (1.0 if rng.random() < 0.5 else -1.0)


def _deepen_cupid_bow(neutral: np.ndarray, roles: np.ndarray, depth_mm: float) -> None:
    """Upper midline marker down by depth / 2, its two upper neighbours (the peaks) up by it."""
    upper = np.flatnonzero(roles == "upper")
    order = upper[np.argsort(np.abs(neutral[upper, 0]))]
    if len(order) < 3 or abs(neutral[order[0], 0]) > 1.0:
        raise ValueError("a cupid's bow needs an upper midline marker and two upper neighbours")
    neutral[order[0], 1] -= 0.5 * depth_mm
    neutral[order[1:3], 1] += 0.5 * depth_mm


def _make_asymmetric(
    neutral: np.ndarray, roles: np.ndarray, lips: np.ndarray, amount: float
) -> None:
    """Lip markers with x > 0 scaled by (1 + amount) in x, y and z, those with x < 0 by
    (1 - amount); the x > 0 corner raised by amount x the lip height / 4, the other lowered."""
    height = np.ptp(neutral[lips, 1])
    side = np.sign(np.round(neutral[:, 0], 6))
    factor = np.where(lips, 1.0 + amount * side, 1.0)
    neutral *= factor[:, None]
    corners = roles == "commissure"
    neutral[corners, 1] += amount * height / 4.0 * side[corners]


def _split_phone(label: str) -> tuple[str, str]:
    """'AH0' -> ('AH', '0'); 'sil' -> ('', ''). Raises ValueError for unknown phones."""
    match = re.fullmatch(r"([A-Za-z]*)([0-2]?)", label.strip())
    if match is None:
        raise ValueError(f"not an ARPAbet phone: {label!r}")
    phone, stress = match.group(1).upper(), match.group(2)
    if phone in _SILENCE_LABELS:
        return "", ""
    if phone not in _PHONES:
        raise ValueError(f"unknown ARPAbet phone: {label!r}")
    return phone, stress


def articulatory_targets(phone: str) -> dict:
    """The model's table entry for a phone (stress digits ignored; '', 'sil', 'sp' = rest).

    Returns {"phone", "class", "targets": tuple of {param: value} (two for diphthongs),
    "dominance": tuple of {param: alpha}, "rounded", "base_duration_s"}.
    """
    name, _ = _split_phone(phone)
    gestures = _PHONES[name]
    return {
        "phone": name,
        "class": "diphthong" if len(gestures) == 2 else gestures[0].kind,
        "targets": tuple(dict(zip(PARAMS, g.target, strict=True)) for g in gestures),
        "dominance": tuple(dict(zip(PARAMS, _CLASSES[g.kind][0], strict=True)) for g in gestures),
        "rounded": tuple(_CLASSES[g.kind][1] for g in gestures),
        "base_duration_s": _BASE_S.get(name, 0.0),
    }


def syllable_count(word: list[str]) -> int:
    return sum(_split_phone(p)[0] in _VOWELS for p in word)


def word_rate_factor(syllables: int) -> float:
    """Per-phone duration factor of a word: 1 up to 2 syllables, 0.7 from 8 syllables on.

    The thesis (5.3) found its long word spoken whole ~1/3 faster than assembled from short words.
    """
    return 1.0 - 0.3 * float(np.clip((syllables - 2) / 6.0, 0.0, 1.0))


def plan_timing(
    words: list[list[str]],
    speaker: Speaker,
    rng: np.random.Generator,
    lead_in: float = 0.5,
    lead_out: float = 0.5,
) -> list[Segment]:
    """Phone segments of one continuous take, tiling [0, total]; silence "" before and after."""
    if not words or not any(words):
        raise ValueError("plan_timing needs at least one phone")
    take_rate = float(np.exp(rng.normal(0.0, speaker.take_rate_jitter)))
    segments = [Segment("", 0.0, lead_in)] if lead_in > 0 else []
    t = lead_in
    for word in words:
        factor = word_rate_factor(syllable_count(word)) * speaker.rate * take_rate
        for label in word:
            phone, stress = _split_phone(label)
            if not phone:
                raise ValueError(f"silence {label!r} inside a word: words are spoken continuously")
            stress_factor = _STRESS_FACTOR[stress] if phone in _VOWELS else 1.0
            jitter = float(np.exp(rng.normal(0.0, speaker.timing_jitter)))
            duration = max(_MIN_PHONE_S, _BASE_S[phone] * stress_factor * factor * jitter)
            segments.append(Segment(label, t, t + duration))
            t += duration
    if lead_out > 0:
        segments.append(Segment("", t, t + lead_out))
    return segments


@dataclass(frozen=True)
class _GestureTrack:
    """Gestures of a take as arrays: one row per gesture (diphthongs give two)."""

    core_start: np.ndarray  # (G,) full dominance from here ...
    core_end: np.ndarray  # (G,) ... to here
    target: np.ndarray  # (G, P)
    alpha: np.ndarray  # (G, P)
    sigma_ant: np.ndarray  # (G, P)
    sigma_car: np.ndarray  # (G, P)
    is_rest: np.ndarray  # (G,) bool
    kind: tuple[str, ...] = ()  # (G,) gesture class (_CLASSES)


def _gestures(segments: list[Segment]) -> _GestureTrack:
    rows = []
    for seg in segments:
        phone, _ = _split_phone(seg.phone)
        gestures = _PHONES[phone]
        span = (seg.end - seg.start) / len(gestures)
        for k, gesture in enumerate(gestures):
            start = seg.start + k * span
            rows.append((start, start + span, gesture, phone == ""))
    core_start, core_end = [], []
    for start, end, _, rest in rows:
        quarter = 0.0 if rest else 0.25 * (end - start)  # silence: flat over its whole interval
        core_start.append(start + quarter)
        core_end.append(end - quarter)
    alpha = np.array([_CLASSES[g.kind][0] for _, _, g, _ in rows])
    rounded = np.array([_CLASSES[g.kind][1] for _, _, g, _ in rows])
    rest = np.array([r for *_, r in rows])
    sigma_ant = np.tile(_SIGMA_ANT, (len(rows), 1))
    sigma_car = np.tile(_SIGMA_CAR, (len(rows), 1))
    lip_shape = [SPREAD, PROTRUSION]
    sigma_ant[np.ix_(rounded, lip_shape)] = _ROUNDED_SIGMA_ANT
    sigma_car[np.ix_(rounded, lip_shape)] = _ROUNDED_SIGMA_CAR
    sigma_ant[rest], sigma_car[rest] = _REST_SIGMA, _REST_SIGMA
    return _GestureTrack(
        core_start=np.array(core_start),
        core_end=np.array(core_end),
        target=np.array([g.target for _, _, g, _ in rows], dtype=float),
        alpha=alpha,
        sigma_ant=sigma_ant,
        sigma_car=sigma_car,
        is_rest=rest,
        kind=tuple(g.kind for _, _, g, _ in rows),
    )


def _speaker_targets(
    track: _GestureTrack, speaker: Speaker, rng: np.random.Generator
) -> np.ndarray:
    """Targets scaled by the speaker's gains and jittered per gesture for this take."""
    g = speaker.gains
    target = track.target.copy()
    target[:, JAW] *= g.jaw
    spread = target[:, SPREAD]
    target[:, SPREAD] = np.where(spread > 0, g.spreading, g.rounding) * spread * speaker.width_scale
    target[:, PROTRUSION] *= g.protrusion
    target[:, UPPER_RAISE] *= g.upper_raise
    target[:, LOWER_TUCK] *= g.lower_tuck
    return target * (1.0 + speaker.target_jitter * rng.standard_normal(target.shape))


def _smootherstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * x * (x * (6.0 * x - 15.0) + 10.0)


def _speech_window(t: np.ndarray, hold_end: float, total: float) -> np.ndarray:
    """0 during the neutral hold and the final settling, 1 in between, C2-smooth ramps."""
    rise = _smootherstep((t - hold_end) / RAMP_IN_S)
    fall_end = total - SETTLE_S
    fall = 1.0 - _smootherstep((t - (fall_end - RAMP_OUT_S)) / RAMP_OUT_S)
    return rise * fall


def _target_tracks(
    t: np.ndarray, track: _GestureTrack, target: np.ndarray, window: np.ndarray
) -> np.ndarray:
    """(T, P) dominance-weighted mean of the gestures' targets (Cohen-Massaro blending)."""
    before = np.maximum(track.core_start[:, None] - t[None, :], 0.0)  # (G, T)
    after = np.maximum(t[None, :] - track.core_end[:, None], 0.0)
    speech_weight = np.where(track.is_rest[:, None], 1.0, window[None, :])
    out = np.empty((t.size, len(PARAMS)))
    for p in range(len(PARAMS)):
        reach = before * (1.0 / track.sigma_ant[:, p, None])
        reach += after * (1.0 / track.sigma_car[:, p, None])
        dominance = np.exp(-_power(reach, _EXPONENT[p]))
        dominance *= speech_weight
        # The tiny constant is an everywhere-present rest (target 0) for takes without silence.
        out[:, p] = (
            (target[:, p] * track.alpha[:, p]) @ dominance / (track.alpha[:, p] @ dominance + 1e-9)
        )
    return out


def _power(x: np.ndarray, exponent: float) -> np.ndarray:
    if exponent == 1.0:
        return x
    if exponent == 2.0:
        return x * x
    if exponent == 1.5:
        return x * np.sqrt(x)
    return x**exponent


def _second_order_response(
    target: np.ndarray, dt: float, hz: np.ndarray, damping: np.ndarray
) -> np.ndarray:
    """x'' = w^2 (target - x) - 2 zeta w x', from rest, exact for piecewise-constant input.
    The exact discrete step is run as a recurrence over time, all parameters at once (the
    same result as a direct-form filter, without importing scipy.signal: 0.5-1 s per job)."""
    steps = [_zoh_second_order(2.0 * np.pi * w, z, dt) for w, z in zip(hz, damping, strict=True)]
    transition = np.stack([a for a, _ in steps])  # (p, 2, 2)
    gain = np.stack([b for _, b in steps])  # (p, 2)
    out = np.empty_like(target)
    state = np.zeros((target.shape[1], 2))
    out[0] = 0.0
    for k in range(1, len(target)):
        state = np.einsum("pij,pj->pi", transition, state) + gain * target[k - 1, :, None]
        out[k] = state[:, 0]
    return out


def _zoh_second_order(w: float, zeta: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact discrete step of the spring, state [x, x'], zero-order hold on the target:
    state' = transition @ state + gain * target."""
    augmented = np.zeros((3, 3))
    augmented[:2, :2] = [[0.0, 1.0], [-w * w, -2.0 * zeta * w]]
    augmented[1, 2] = w * w
    step = expm(augmented * dt)
    return step[:2, :2], step[:2, 2]


def _validate(segments: list[Segment], fps: float, neutral_frames: int) -> None:
    if not segments:
        raise ValueError("articulate needs at least one segment")
    if fps <= 0:
        raise ValueError(f"fps must be positive, got {fps}")
    if abs(segments[0].start) > 1e-9:
        raise ValueError("segments must start at 0")
    for a, b in zip(segments[:-1], segments[1:], strict=True):
        if abs(a.end - b.start) > 1e-6:
            raise ValueError(f"segments must be contiguous: {a} then {b}")
    for s in segments:
        if s.end < s.start:
            raise ValueError(f"segment ends before it starts: {s}")
    speech = [s for s in segments if _split_phone(s.phone)[0]]
    if speech and speech[0].start < neutral_frames / fps:
        raise ValueError("speech starts inside the neutral frames: lengthen the lead-in")


def articulatory_parameters(
    segments: list[Segment],
    fps: float,
    speaker: Speaker,
    rng: np.random.Generator,
    neutral_frames: int = 3,
    coarticulation: str = "dominance",
) -> np.ndarray:
    """(n_frames, len(PARAMS)) articulatory parameter tracks sampled at the frame times."""
    _validate(segments, fps, neutral_frames)
    if coarticulation not in COARTICULATION_MODELS:
        raise ValueError(
            f"unknown coarticulation model {coarticulation!r}: one of {COARTICULATION_MODELS}"
        )
    total = segments[-1].end
    n_frames = int(round(total * fps))
    substeps = int(np.ceil(_INTERNAL_HZ / fps))
    dt = 1.0 / (fps * substeps)
    t = np.arange((n_frames - 1) * substeps + 1) * dt
    track = _gestures(segments)
    target = _speaker_targets(track, speaker, rng)
    window = _speech_window(t, neutral_frames / fps, total)
    if coarticulation == "ohman":
        goal = ohman.target_tracks(t, track.kind, track.core_start, track.core_end, target, window)
    else:
        goal = _target_tracks(t, track, target, window)
    state = _second_order_response(goal, dt, speaker.natural_hz, speaker.damping)
    return state[::substeps]


def _smooth_positive(x: np.ndarray) -> np.ndarray:
    """Smooth max(x, 0) that is exactly 0 at 0 and satisfies f(x) - f(-x) = x."""
    return 0.5 * (x + np.sqrt(x * x + _SMOOTH_MM**2)) - 0.5 * _SMOOTH_MM


@dataclass(frozen=True)
class _MarkerGeometry:
    basis: np.ndarray  # (6 channels, n, 3): jaw, spreading, rounding, protrusion, raise, tuck
    upper: np.ndarray  # (C,) upper marker of each lip column
    lower: np.ndarray  # (C,) lower marker of each column
    commissures: np.ndarray  # (K,) commissure markers
    commissure_column: np.ndarray  # (K,) the column next to each commissure


def _marker_geometry(neutral: np.ndarray, roles: tuple[str, ...]) -> _MarkerGeometry:
    roles_arr = np.array(roles)
    commissures = np.flatnonzero(roles_arr == "commissure")
    half_width = 0.5 * np.ptp(neutral[commissures, 0]) if commissures.size > 1 else 25.0
    u = np.clip(neutral[:, 0] / half_width, -1.0, 1.0)  # -1 .. 1 across the mouth
    centre = 1.0 - u * u  # 1 at the midline, 0 at the commissures
    basis = np.zeros((6, len(roles), 3))
    for i, role in enumerate(roles):
        basis[:, i] = _marker_weights(role, u[i], centre[i])
    upper = np.flatnonzero(roles_arr == "upper")
    lower_all = np.flatnonzero(roles_arr == "lower")
    lower = lower_all[np.argmin(np.abs(neutral[upper, None, 0] - neutral[None, lower_all, 0]), 1)]
    nearest = np.abs(neutral[commissures, None, 0] - neutral[None, upper, 0])
    commissure_column = np.argmin(nearest, 1)
    return _MarkerGeometry(basis, upper, lower, commissures, commissure_column)


def _marker_weights(role: str, u: float, centre: float) -> np.ndarray:
    """(6, 3) displacement of one marker per unit of each linear channel."""
    w = np.zeros((6, 3))
    if role == "chin":
        w[0] = (0.0, -1.0, -0.35)  # the jaw rotates down and back about the TMJ
        return w
    lateral = u * u
    jaw_y = {"upper": -0.05, "commissure": -0.35, "lower": -0.7 * (0.85 + 0.15 * centre)}[role]
    jaw_z = {"upper": -0.02, "commissure": -0.1, "lower": -0.2}[role]
    w[0] = (-0.06 * u if role == "commissure" else 0.0, jaw_y, jaw_z)
    w[1] = (u, 0.15 if role == "commissure" else 0.0, -(0.1 + 0.3 * lateral))  # spreading
    # rounding: in and forward, the corners most; the middle of the lips bunches and everts
    # more than it narrows, which keeps neighbouring domes apart on pursed lips
    w[2] = (-u * (0.6 + 0.4 * abs(u)), 0.0, 0.15 + 0.35 * lateral)
    eversion = {"upper": 0.12, "lower": -0.12, "commissure": 0.0}[role] * centre
    w[3] = (0.0, eversion, 0.4 + 0.6 * centre)  # protrusion
    w[4] = (0.0, {"upper": 0.5 + 0.5 * centre, "commissure": 0.2, "lower": 0.0}[role], 0.0)
    if role == "lower":
        w[5] = (0.0, 0.35 + 0.65 * centre, -0.8 * (0.35 + 0.65 * centre))  # tuck: up, back to teeth
    elif role == "commissure":
        w[5] = (0.0, 0.1, 0.0)
    return w


def _lip_contact(raw: np.ndarray) -> np.ndarray:
    """Aperture after contact: unchanged when open, bounded compression when pressed."""
    pressed = -COMPRESSION_MM * np.tanh(np.minimum(raw, 0.0) / -COMPRESSION_MM)
    return np.where(raw >= 0.0, raw, pressed)


def markers_from_parameters(params: np.ndarray, speaker: Speaker) -> np.ndarray:
    """(F, P) parameter tracks -> (F, n, 3) marker positions in mm."""
    geo = _marker_geometry(speaker.neutral_mm, speaker.roles)
    spread = params[:, SPREAD]
    channels = np.stack(
        [
            params[:, JAW],
            _smooth_positive(spread),
            _smooth_positive(-spread),
            params[:, PROTRUSION],
            params[:, UPPER_RAISE],
            params[:, LOWER_TUCK],
        ],
        1,
    )
    disp = np.einsum("fc,cnk->fnk", channels, geo.basis)
    _close_lips(disp, params[:, CLOSURE], geo)
    return speaker.neutral_mm[None] + disp


def _close_lips(disp: np.ndarray, closure: np.ndarray, geo: _MarkerGeometry) -> None:
    """Bilabial closing towards a target past contact, then contact (in place, y and z)."""
    opening = disp[:, geo.upper, 1] - disp[:, geo.lower, 1]  # aperture change, 0 = rest (closed)
    closing = closure[:, None] * (_smooth_positive(opening) + PRESS_MM)
    raw = opening - closing
    after_contact = _lip_contact(raw)
    moved_together = closing - (after_contact - raw)
    disp[:, geo.upper, 1] -= _UPPER_SHARE * moved_together
    disp[:, geo.lower, 1] += _LOWER_SHARE * moved_together
    squeeze = (np.maximum(-after_contact, 0.0) / COMPRESSION_MM) ** 2
    disp[:, geo.upper, 2] += BULGE_MM * squeeze
    disp[:, geo.lower, 2] += BULGE_MM * squeeze
    column_shift = 0.5 * (_LOWER_SHARE - _UPPER_SHARE) * moved_together
    disp[:, geo.commissures, 1] += column_shift[:, geo.commissure_column]


def articulate(
    segments: list[Segment],
    fps: float,
    speaker: Speaker,
    rng: np.random.Generator,
    neutral_frames: int = 3,
    coarticulation: str = "dominance",
) -> np.ndarray:
    """(n_frames, n, 3) marker positions (mm); n_frames = round(total * fps), frame i at i/fps.
    `coarticulation`: COARTICULATION_MODELS (the targets, timing and dynamics are shared).

    Frames 0..neutral_frames-1 equal speaker.neutral_mm exactly; the last frames are back at
    rest within 0.05 mm when lead-out >= RAMP_OUT_S + SETTLE_S (shorter lead-outs fade the last
    phone early to keep that guarantee).
    """
    params = articulatory_parameters(segments, fps, speaker, rng, neutral_frames, coarticulation)
    positions = markers_from_parameters(params, speaker)
    positions[:neutral_frames] = speaker.neutral_mm  # already exact (zero input); made explicit
    return positions


def lip_aperture(positions: np.ndarray, speaker: Speaker) -> np.ndarray:
    """(F, C) upper-lower marker distance per lip column minus its neutral (closed) distance."""
    geo = _marker_geometry(speaker.neutral_mm, speaker.roles)
    gap = np.linalg.norm(positions[:, geo.upper] - positions[:, geo.lower], axis=-1)
    rest = np.linalg.norm(speaker.neutral_mm[geo.upper] - speaker.neutral_mm[geo.lower], axis=-1)
    return gap - rest
