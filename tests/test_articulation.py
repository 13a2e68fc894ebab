"""The simulator's articulatory motion model: timing, coarticulation, dynamics, marker geometry."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from vtukit.core.layout import load_layout
from vtukit.core.lipscale import lip_scale
from vtukit.sim.articulation import (
    COMPRESSION_MM,
    PARAMS,
    LipShape,
    Segment,
    Speaker,
    _second_order_response,
    _zoh_second_order,
    articulate,
    articulatory_parameters,
    articulatory_targets,
    lip_aperture,
    make_speaker,
    plan_timing,
    reshape_lips,
    syllable_count,
    word_rate_factor,
)

LAYOUT = load_layout(Path(__file__).resolve().parents[1] / "config" / "markers.yaml")
LEFT, RIGHT = LAYOUT.index_of(1), LAYOUT.index_of(16)
UPPER_CENTRE, LOWER_CENTRE, CHIN = LAYOUT.index_of(8), LAYOUT.index_of(9), LAYOUT.index_of(17)
CENTRE_COLUMN = 3  # lip_aperture columns run left to right; the fourth is markers 8/9
# fmt: off
CMU_PHONES = [
    "AA", "AE", "AH", "AO", "AW", "AY", "B", "CH", "D", "DH", "EH", "ER", "EY", "F", "G", "HH",
    "IH", "IY", "JH", "K", "L", "M", "N", "NG", "OW", "OY", "P", "R", "S", "SH", "T", "TH", "UH",
    "UW", "V", "W", "Y", "Z", "ZH",
]
LONG_WORD = [  # antidisestablishmentarianism, CMUdict
    "AE2", "N", "T", "IY0", "D", "IH0", "S", "IH0", "S", "T", "AE1", "B", "L", "IH0", "SH", "M",
    "AH0", "N", "T", "EH1", "R", "IY0", "AH0", "N", "IH2", "Z", "AH0", "M",
]
# fmt: on
SPEAKER_SEEDS = (0, 1, 2, 3)


def speaker(seed: int = 0) -> Speaker:
    return make_speaker(LAYOUT, np.random.default_rng(seed))


def take(words: list[list[str]], spk: Speaker, fps: float = 100.0, seed: int = 7):
    rng = np.random.default_rng(seed)
    segments = plan_timing(words, spk, rng)
    return segments, articulate(segments, fps, spk, rng)


def in_segment(segment: Segment, fps: float, n_frames: int) -> np.ndarray:
    t = np.arange(n_frames) / fps
    return (t >= segment.start) & (t < segment.end)


def width(positions: np.ndarray) -> np.ndarray:
    return positions[:, RIGHT, 0] - positions[:, LEFT, 0]


def speech_duration(segments: list[Segment]) -> float:
    return sum(s.end - s.start for s in segments if s.phone)


def test_same_seeds_give_the_same_take_and_other_seeds_another():
    a = take([["B", "AA1", "B"]], speaker(5), seed=3)[1]
    b = take([["B", "AA1", "B"]], speaker(5), seed=3)[1]
    c = take([["B", "AA1", "B"]], speaker(5), seed=4)[1]
    assert np.array_equal(a, b)
    assert a.shape != c.shape or not np.allclose(a, c)
    assert not np.allclose(speaker(5).neutral_mm, speaker(6).neutral_mm)


def test_segments_tile_the_take_with_silence_only_at_the_ends():
    segments = plan_timing([["HH", "AH0"], ["L", "OW1"]], speaker(), np.random.default_rng(0))
    assert segments[0] == Segment("", 0.0, 0.5)
    assert segments[-1].phone == "" and segments[-1].end - segments[-1].start == pytest.approx(0.5)
    assert [s.phone for s in segments[1:-1]] == ["HH", "AH0", "L", "OW1"]
    for a, b in zip(segments[:-1], segments[1:], strict=True):
        assert a.end == b.start and b.end > b.start
    for s in segments[1:-1]:
        assert 0.03 <= s.end - s.start <= 0.35


@pytest.mark.parametrize("fps", [30.0, 29.97, 120.0])
def test_first_frames_are_exactly_neutral_and_the_last_back_at_rest(fps):
    spk = speaker(1)
    segments, positions = take([["W", "AA1", "B"]], spk, fps=fps)
    assert positions.shape == (round(segments[-1].end * fps), LAYOUT.n, 3)
    for k in range(3):
        assert np.array_equal(positions[k], spk.neutral_mm)
    assert np.abs(positions[3:5] - spk.neutral_mm).max() < 0.1  # the onset is gradual
    assert np.abs(positions[-3:] - spk.neutral_mm).max() < 0.05
    assert np.abs(positions - spk.neutral_mm).max() > 5.0  # and it did move in between


def test_more_neutral_frames_are_also_exact():
    spk = speaker(2)
    rng = np.random.default_rng(0)
    positions = articulate(plan_timing([["M", "AA"]], spk, rng), 30.0, spk, rng, neutral_frames=10)
    assert all(np.array_equal(frame, spk.neutral_mm) for frame in positions[:10])


@pytest.mark.parametrize("seed", SPEAKER_SEEDS)
def test_bilabial_closure_reaches_zero_aperture_at_each_b(seed):
    spk = speaker(seed)
    segments, positions = take([["B", "AA1", "B"]], spk, fps=30.0)
    aperture = lip_aperture(positions, spk)
    for b in (segments[1], segments[3]):
        at_b = aperture[in_segment(b, 30.0, len(positions))]
        assert at_b.size > 0
        closest = at_b[np.argmin(at_b[:, CENTRE_COLUMN])]
        # every column closed, compressed by at most the contact's bound, never overlapping
        assert np.all(closest <= 0.3) and np.all(closest >= -COMPRESSION_MM - 0.2)
    at_aa = aperture[in_segment(segments[2], 30.0, len(positions)), CENTRE_COLUMN]
    assert at_aa.max() > 5.0


def test_lips_bulge_forward_while_pressed_and_bounce_on_release():
    spk = speaker(0)
    rng = np.random.default_rng(1)
    segments = plan_timing([["AA1", "B", "AA1"]], spk, rng)
    params = articulatory_parameters(segments, 200.0, spk, np.random.default_rng(2))
    positions = articulate(segments, 200.0, spk, np.random.default_rng(2))
    closure = params[:, PARAMS.index("closure")]
    b = segments[2]
    after = np.arange(len(params)) / 200.0 > b.end
    assert closure.max() > 0.9
    assert -0.2 < closure[after].min() < -0.01  # under-damped release overshoot, small
    at_b = in_segment(b, 200.0, len(positions))
    pressed = lip_aperture(positions, spk)[:, CENTRE_COLUMN] < -0.3
    assert np.any(pressed & at_b)
    # centre lips forward when pressed, relative to the instant just before contact
    first_pressed = np.flatnonzero(pressed)[0]
    z = positions[:, UPPER_CENTRE, 2]
    assert z[first_pressed + 4] - z[first_pressed - 2] > 0.2


@pytest.mark.parametrize("seed", SPEAKER_SEEDS)
def test_aa_opens_the_jaw_more_than_iy(seed):
    spk = speaker(seed)
    drop = {}
    for vowel in ("AA1", "IY1"):
        segments, positions = take([["B", vowel, "T"]], spk)
        chin = positions[in_segment(segments[2], 100.0, len(positions)), CHIN, 1]
        drop[vowel] = spk.neutral_mm[CHIN, 1] - chin.min()
    assert 6.0 < drop["AA1"] < 17.0
    assert drop["AA1"] > drop["IY1"] + 5.0


@pytest.mark.parametrize("seed", SPEAKER_SEEDS)
def test_uw_narrows_and_protrudes_where_iy_spreads(seed):
    spk = speaker(seed)
    rest_width = width(spk.neutral_mm[None])[0]
    shape = {}
    for vowel in ("UW1", "IY1"):
        segments, positions = take([["B", vowel, "T"]], spk)
        at = in_segment(segments[2], 100.0, len(positions))
        forward = positions[at, UPPER_CENTRE, 2] - spk.neutral_mm[UPPER_CENTRE, 2]
        shape[vowel] = (width(positions[at]) - rest_width, forward)
    uw_width, uw_forward = shape["UW1"]
    iy_width, iy_forward = shape["IY1"]
    assert iy_width.max() > 3.0 and iy_width.max() < 2 * 6.0  # spread up to ~4 mm per corner
    assert uw_width.min() < -8.0 and uw_width.min() > -2 * 11.0  # rounding up to ~8 per corner
    assert uw_width.mean() < iy_width.mean() - 10.0
    assert 3.5 < uw_forward.max() < 8.0
    assert uw_forward.mean() > iy_forward.mean() + 3.0


@pytest.mark.parametrize("seed", SPEAKER_SEEDS)
def test_rounding_is_anticipated_several_segments_ahead(seed):
    spk = speaker(seed)
    during_s = {}
    for vowel in ("UW1", "IY1"):
        segments, positions = take([["S", "T", "R", vowel]], spk)
        at_s = in_segment(segments[1], 100.0, len(positions))
        during_s[vowel] = width(positions[at_s]).mean()
    # the vowel is three segments after S, yet the lips are already narrower for UW
    assert during_s["UW1"] < during_s["IY1"] - 1.0


def test_f_tucks_the_lower_lip_up_and_back():
    spk = speaker(3)
    segments, positions = take([["AA1", "F", "AA1"]], spk)
    lower = positions[:, LOWER_CENTRE] - spk.neutral_mm[LOWER_CENTRE]
    at_f = in_segment(segments[2], 100.0, len(positions))
    at_aa = in_segment(segments[1], 100.0, len(positions))
    assert lower[at_f, 2].min() < -2.5  # back, against the upper teeth
    assert lower[at_f, 1].max() > lower[at_aa, 1].min() + 4.0  # up from the open vowel
    assert lip_aperture(positions, spk)[at_f, CENTRE_COLUMN].min() < 2.5


def test_repeated_takes_differ_but_by_little():
    spk = speaker(4)
    segments = plan_timing([["B", "AA1", "B"]], spk, np.random.default_rng(0))
    takes = [articulate(segments, 30.0, spk, np.random.default_rng(s)) for s in range(4)]
    motion_range = np.ptp(takes[0], axis=0).max()
    for other in takes[1:]:
        difference = np.abs(other - takes[0])
        assert difference.max() > 0.05
        assert difference.mean() < 0.05 * motion_range
        assert difference.max() < 0.3 * motion_range
    durations = [
        speech_duration(plan_timing([LONG_WORD], spk, np.random.default_rng(s))) for s in range(6)
    ]
    assert np.ptp(durations) > 0.0
    assert np.ptp(durations) < 0.2 * np.mean(durations)


def test_speakers_differ_in_gains_and_rate():
    speakers = [speaker(s) for s in range(8)]
    jaw = [s.gains.jaw for s in speakers]
    assert np.std(jaw) > 0.04 and min(jaw) >= 0.7 and max(jaw) <= 1.3
    assert np.std([s.rate for s in speakers]) > 0.03
    chin_drop = []
    for spk in speakers[:3]:
        segments, positions = take([["B", "AA1", "T"]], spk, seed=0)
        chin_drop.append(spk.neutral_mm[CHIN, 1] - positions[:, CHIN, 1].min())
    assert np.ptp(chin_drop) > 0.5


def test_a_long_word_spoken_whole_is_faster_than_in_short_words():
    short_words, word = [], []
    for phone in LONG_WORD:
        if syllable_count([phone]) and syllable_count(word) == 2:
            short_words.append(word)
            word = []
        word.append(phone)
    short_words.append(word)
    assert syllable_count(LONG_WORD) == 12 and max(map(syllable_count, short_words)) == 2
    for seed in SPEAKER_SEEDS:
        spk = speaker(seed)
        whole = speech_duration(plan_timing([LONG_WORD], spk, np.random.default_rng(seed)))
        split = speech_duration(plan_timing(short_words, spk, np.random.default_rng(seed)))
        assert 0.20 <= 1.0 - whole / split <= 0.35


def test_word_rate_factor_falls_with_syllables():
    factors = [word_rate_factor(n) for n in range(1, 12)]
    assert factors[0] == factors[1] == 1.0
    assert factors[7] == pytest.approx(0.7) and factors[-1] == pytest.approx(0.7)
    assert all(a >= b for a, b in zip(factors[:-1], factors[1:], strict=True))


@pytest.mark.parametrize("seed", SPEAKER_SEEDS)
def test_motion_is_smooth_and_markers_never_collide(seed):
    spk = speaker(seed)
    words = [["W", "UW1", "B", "IY1"], ["CH", "AA1", "F", "OY1"], ["SH", "UW1", "M", "AE1", "P"]]
    segments, positions = take(words, spk, fps=120.0)
    speed = np.linalg.norm(np.diff(positions, axis=0), axis=2) * 120.0
    assert speed.max() < 300.0  # mm/s: lips and jaw peak at ~100-250 mm/s in speech
    acceleration = np.linalg.norm(np.diff(positions, 2, axis=0), axis=2) * 120.0**2
    assert acceleration.max() < 40000.0  # mm/s^2; the peak is at a bilabial release
    gaps = np.linalg.norm(positions[:, :, None] - positions[:, None], axis=3)
    gaps[:, np.arange(LAYOUT.n), np.arange(LAYOUT.n)] = np.inf
    assert gaps.min() >= 2 * LAYOUT.radius_mm  # the domes may touch, never overlap


def test_speaker_rest_shape_is_the_layout_scaled_with_small_symmetric_jitter():
    layout = LAYOUT.neutral_mm
    mirror = layout * [-1.0, 1.0, 1.0]
    partner = np.argmin(np.linalg.norm(layout[:, None] - mirror[None], axis=2), axis=1)
    scales = []
    for seed in range(12):
        neutral = speaker(seed).neutral_mm
        scale = (neutral * layout).sum(0) / (layout * layout).sum(0)  # least squares per axis
        assert np.abs(neutral - layout * scale).max() < 0.45
        assert np.abs(neutral[:, 0] + neutral[partner, 0]).max() < 0.15  # left ~ right
        assert np.abs(neutral[:, 1:] - neutral[partner, 1:]).max() < 0.15
        scales.append(scale)
    spread = np.std(scales, axis=0)
    assert 0.02 < spread[0] < 0.12 and 0.03 < spread[1] < 0.17 and 0.03 < spread[2] < 0.17


def test_target_table_covers_every_phone_with_sensible_shapes():
    for phone in [*CMU_PHONES, "AX", "IX", "AXR", "", "sil", "sp"]:
        entry = articulatory_targets(phone)
        assert set(entry["targets"][0]) == set(PARAMS)
    assert articulatory_targets("AA1") == articulatory_targets("AA")
    for diphthong in ("AY", "AW", "OY", "EY", "OW"):
        first, second = articulatory_targets(diphthong)["targets"]
        assert first != second
    vowels = [p for p in CMU_PHONES if articulatory_targets(p)["class"].endswith("vowel")]
    jaw = {p: articulatory_targets(p)["targets"][0]["jaw"] for p in vowels}
    assert max(jaw, key=jaw.get) == "AA"
    target = {p: articulatory_targets(p)["targets"][0] for p in ("IY", "UW", "W", "ER", "B", "F")}
    assert target["IY"]["spread"] > 3 and target["UW"]["spread"] < -6
    assert target["UW"]["protrusion"] > 4 and target["W"]["protrusion"] > 4
    assert target["ER"]["spread"] < 0 and target["B"]["closure"] == 1.0
    assert target["F"]["lower_tuck"] > 3
    assert all(v == 0.0 for v in articulatory_targets("")["targets"][0].values())
    assert articulatory_targets("UW")["rounded"] == (True,)
    with pytest.raises(ValueError):
        articulatory_targets("QX")


def test_bad_input_is_refused():
    spk = speaker()
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError):
        plan_timing([], spk, rng)
    with pytest.raises(ValueError):
        plan_timing([["B", "QQ"]], spk, rng)
    gap = [Segment("", 0.0, 0.5), Segment("B", 0.6, 0.7), Segment("", 0.7, 1.2)]
    with pytest.raises(ValueError):
        articulate(gap, 30.0, spk, rng)
    early = [Segment("", 0.0, 0.05), Segment("B", 0.05, 0.15), Segment("", 0.15, 0.9)]
    with pytest.raises(ValueError):
        articulate(early, 30.0, spk, rng)


def test_the_long_word_spoken_whole_takes_about_three_seconds():
    segments = plan_timing([LONG_WORD], speaker(), np.random.default_rng(0))
    assert 2.5 < segments[-1].end < 3.6


def test_the_spring_recurrence_is_the_exact_discrete_filter():
    """The state recurrence equals the spring's z-domain transfer function run by lfilter."""
    from scipy.signal import lfilter

    rng = np.random.default_rng(3)
    target = np.repeat(rng.normal(size=(40, 4)), 12, axis=0)  # piecewise constant
    hz, damping, dt = rng.uniform(3.0, 9.0, 4), rng.uniform(0.6, 1.3, 4), 1.0 / 240
    response = _second_order_response(target, dt, hz, damping)
    for p in range(4):
        transition, (b1, b2) = _zoh_second_order(2 * np.pi * hz[p], damping[p], dt)
        (a11, a12), (a21, a22) = transition
        num = [0.0, b1, a12 * b2 - a22 * b1]
        den = [1.0, -(a11 + a22), a11 * a22 - a12 * a21]
        np.testing.assert_allclose(response[:, p], lfilter(num, den, target[:, p]), atol=1e-12)
    # and it settles on a held target: unit DC gain
    held = _second_order_response(np.ones((2000, 1)), dt, hz[:1], damping[:1])
    assert abs(held[-1, 0] - 1.0) < 1e-9 and held[0, 0] == 0.0


REALISTIC_LIPS = LipShape(lip_ratio=0.25, asymmetry=0.12, cupid_bow_mm=2.0)


def reshaped(seed: int, shape: LipShape = REALISTIC_LIPS) -> Speaker:
    return reshape_lips(speaker(seed), LAYOUT, shape, np.random.default_rng(100 + seed))


def _ratio(neutral: np.ndarray) -> float:
    scale = lip_scale(neutral, LAYOUT)
    return scale.height / scale.width


def test_no_lip_shape_leaves_the_speaker_as_drawn():
    spk = speaker(0)
    assert reshape_lips(spk, LAYOUT, LipShape(), np.random.default_rng(0)) is spk


def test_lip_ratio_departs_from_the_template_by_half_to_all_of_the_setting():
    template = _ratio(LAYOUT.neutral_mm)
    deviations = np.array([_ratio(reshaped(s).neutral_mm) / template - 1 for s in range(16)])
    assert np.all(np.abs(deviations) >= 0.125 - 1e-9) and np.all(np.abs(deviations) <= 0.25 + 1e-9)
    assert (deviations > 0).any() and (deviations < 0).any()
    width = [lip_scale(reshaped(s).neutral_mm, LAYOUT).width for s in range(4)]
    before = [lip_scale(speaker(s).neutral_mm, LAYOUT).width for s in range(4)]
    np.testing.assert_allclose(width, before, rtol=1e-3)  # (asymmetry moves a jittered corner)


def test_cupids_bow_deepens_by_half_to_all_of_the_setting():
    peaks = [LAYOUT.names.index("cupid_bow_left"), LAYOUT.names.index("cupid_bow_right")]
    centre = LAYOUT.names.index("upper_centre")
    for seed in range(8):
        before = speaker(seed).neutral_mm
        after = reshaped(seed, LipShape(cupid_bow_mm=2.0)).neutral_mm
        deeper = (after[peaks, 1] - after[centre, 1]) - (before[peaks, 1] - before[centre, 1])
        assert np.all(deeper >= 1.0 - 1e-9) and np.all(deeper <= 2.0 + 1e-9)
        np.testing.assert_allclose(deeper[0], deeper[1])


def test_asymmetric_mouth_has_a_larger_and_a_smaller_half():
    lips = np.isin(LAYOUT.roles, ("commissure", "upper", "lower"))
    for seed in range(8):
        before = speaker(seed).neutral_mm
        after = reshaped(seed, LipShape(asymmetry=0.12)).neutral_mm
        off_midline = lips & (np.abs(before[:, 0]) > 1.0)
        factor = after[off_midline, 0] / before[off_midline, 0]
        a = np.abs(factor - 1.0)
        assert np.all((a >= 0.06 - 1e-9) & (a <= 0.12 + 1e-9))
        right = before[off_midline, 0] > 0
        assert np.ptp(factor[right]) < 1e-9 and np.ptp(factor[~right]) < 1e-9
        np.testing.assert_allclose(factor[right] - 1.0, 1.0 - factor[~right])
        depth = lip_scale(after, LAYOUT).depth
        assert abs(depth["left"] - depth["right"]) > 0.5  # mm: the two half-lips differ
        assert abs(after[RIGHT, 1] - after[LEFT, 1]) > 0.2  # corners at two heights
        np.testing.assert_array_equal(after[CHIN], before[CHIN])


@pytest.mark.parametrize("seed", SPEAKER_SEEDS)
def test_reshaped_speakers_move_without_collisions(seed):
    spk = reshaped(seed)
    words = [["W", "UW1", "B", "IY1"], ["M", "AA1", "P"], ["SH", "UW1", "M", "AE1", "P"]]
    _, positions = take(words, spk, fps=120.0)
    np.testing.assert_array_equal(positions[0], spk.neutral_mm)
    gaps = np.linalg.norm(positions[:, :, None] - positions[:, None], axis=3)
    gaps[:, np.arange(LAYOUT.n), np.arange(LAYOUT.n)] = np.inf
    assert gaps.min() >= 2 * LAYOUT.radius_mm
