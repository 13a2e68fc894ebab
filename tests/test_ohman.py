"""The simulator's second coarticulation model (Öhman): targets reached, vowel-to-vowel
anticipation across consonants (which the dominance model lacks), determinism, and a take
simulated with it that the pipeline tracks and reconstructs."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from vtukit.core.config import validate_config
from vtukit.sim import ohman
from vtukit.sim.articulation import (
    PARAMS,
    Speaker,
    articulate,
    articulatory_parameters,
    articulatory_targets,
    lip_aperture,
    plan_timing,
)

from .conftest import TINY, tiny_config
from .test_articulation import CENTRE_COLUMN, LAYOUT, in_segment, speaker

JAW, SPREAD, CLOSURE, TUCK = (PARAMS.index(p) for p in ("jaw", "spread", "closure", "lower_tuck"))
MODELS = ("dominance", "ohman")


def exact_speaker() -> Speaker:
    """The table's average speaker, no target jitter: the goal targets are the table's."""
    return Speaker(neutral_mm=LAYOUT.neutral_mm, roles=tuple(LAYOUT.roles), target_jitter=0.0)


def parameters(words, model, spk=None, fps=1000.0, seed=3):
    spk = spk or exact_speaker()
    rng = np.random.default_rng(seed)
    segments = plan_timing(words, spk, rng)
    return segments, articulatory_parameters(segments, fps, spk, rng, coarticulation=model)


def at(segment, fps, params, fraction=0.5):
    return params[int((segment.start + fraction * (segment.end - segment.start)) * fps)]


def table(phone: str, param: int) -> float:
    return articulatory_targets(phone)["targets"][0][PARAMS[param]]


# ----------------------------------------------------------------------------- the goal tracks


def test_carrier_holds_vowel_targets_and_joins_them_monotonically():
    t = np.linspace(0.0, 1.0, 1001)
    starts, ends = np.array([0.1, 0.7]), np.array([0.3, 0.9])
    targets = np.array([[2.0] * 6, [10.0] * 6])
    v = ohman.carrier(t, starts, ends, targets)
    assert np.all(v[t <= 0.3] == 2.0) and np.all(v[t >= 0.7] == 10.0)
    between = (t > 0.3) & (t < 0.7)
    assert np.all(np.diff(v[between, 0]) > 0)
    assert v[500, 0] == pytest.approx(6.0)  # halfway in time, halfway in value


def test_a_consonant_pulls_each_parameter_by_its_coarticulation_weight():
    t = np.linspace(0.0, 1.0, 1001)
    kinds = ("vowel", "bilabial", "vowel")
    starts, ends = np.array([0.1, 0.45, 0.7]), np.array([0.3, 0.55, 0.9])
    targets = np.zeros((3, 6))
    targets[[0, 2]] = 4.0
    targets[:, CLOSURE] = (0.0, 1.0, 0.0)
    goal = ohman.target_tracks(t, kinds, starts, ends, targets, np.ones_like(t))
    core = (t >= 0.45) & (t <= 0.55)
    k = np.array(ohman.COARTICULATION["bilabial"])
    np.testing.assert_allclose(goal[core, CLOSURE], 1.0)  # k = 1: the consonant's own target
    np.testing.assert_allclose(goal[core, JAW], 4.0 * (1 - k[JAW]))  # partly
    far = (t < 0.45 - ohman.ONSET_S.max()) | (t > 0.55 + ohman.OFFSET_S.max())
    np.testing.assert_allclose(goal[far, JAW], 4.0)  # local: outside its ramps, vowels only
    assert np.all(goal[:, CLOSURE] >= 0) and np.all(goal[:, CLOSURE] <= 1.0)


def test_a_take_without_vowel_or_silence_is_refused():
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ValueError, match="vowel or a silence"):
        ohman.target_tracks(t, ("bilabial",), np.array([0.2]), np.array([0.4]),
                            np.zeros((1, 6)), np.ones_like(t))  # fmt: skip


# ----------------------------------------------------------------------------- the parameters


def test_trajectories_pass_through_their_targets():
    segments, p = parameters([["B", "AA1", "B"]], "ohman")
    aa = segments[2]
    assert at(aa, 1000.0, p, 0.75)[JAW] == pytest.approx(table("AA", JAW), rel=0.1)
    for b in (segments[1], segments[3]):
        assert at(b, 1000.0, p, 0.75)[CLOSURE] > 0.9
    segments, p = parameters([["AA1", "F", "AA1"]], "ohman")
    assert at(segments[2], 1000.0, p, 0.75)[TUCK] == pytest.approx(table("F", TUCK), rel=0.15)


def test_vowel_to_vowel_anticipation_runs_across_a_consonant_cluster():
    """IY N T K + AA or IY: the jaw at T, two consonants before the second vowel, already
    moves towards AA under Öhman; under the dominance model AA's dominance has died out."""
    effect = {}
    for model in MODELS:
        jaw_at_t = []
        for vowel in ("AA1", "IY1"):
            segments, p = parameters([["IY1", "N", "T", "K", vowel]], model)
            jaw_at_t.append(at(segments[3], 1000.0, p)[JAW])
        effect[model] = jaw_at_t[0] - jaw_at_t[1]
    # measured: Öhman 1.6 mm, dominance 0.03 mm (AA - IY jaw targets: 11 mm)
    assert effect["ohman"] > 1.0
    assert abs(effect["dominance"]) < 0.1


def test_hh_takes_its_neighbours_shape():
    segments, p = parameters([["IY1", "HH", "IY1"]], "ohman")
    mid = at(segments[2], 1000.0, p)
    assert mid[SPREAD] == pytest.approx(table("IY", SPREAD), rel=0.05)


# ----------------------------------------------------------------------------- the markers


def test_same_seeds_same_take_and_the_models_differ():
    spk = speaker(2)
    segments = plan_timing([["W", "AA1", "SH"]], spk, np.random.default_rng(0))
    a, b, c = (
        articulate(segments, 30.0, spk, np.random.default_rng(1), coarticulation=model)
        for model in ("ohman", "ohman", "dominance")
    )
    assert np.array_equal(a, b)
    assert np.abs(a - c).max() > 0.5


@pytest.mark.parametrize("seed", (0, 1, 2))
def test_rest_at_both_ends_closure_at_each_b_and_smooth_motion(seed):
    spk = speaker(seed)
    rng = np.random.default_rng(seed)
    words = [["W", "UW1", "B", "IY1"], ["CH", "AA1", "F", "OY1"], ["B", "AA1", "B"]]
    segments = plan_timing(words, spk, rng)
    positions = articulate(segments, 120.0, spk, rng, coarticulation="ohman")
    for k in range(3):
        assert np.array_equal(positions[k], spk.neutral_mm)
    assert np.abs(positions[-3:] - spk.neutral_mm).max() < 0.05
    aperture = lip_aperture(positions, spk)[:, CENTRE_COLUMN]
    for b in (s for s in segments if s.phone == "B"):
        assert aperture[in_segment(b, 120.0, len(positions))].min() <= 0.3
    speed = np.linalg.norm(np.diff(positions, axis=0), axis=2) * 120.0
    assert speed.max() < 300.0
    gaps = np.linalg.norm(positions[:, :, None] - positions[:, None], axis=3)
    gaps[:, np.arange(LAYOUT.n), np.arange(LAYOUT.n)] = np.inf
    assert gaps.min() >= 2 * LAYOUT.radius_mm


def test_unknown_model_is_refused_and_the_default_is_dominance():
    spk = speaker()
    rng = np.random.default_rng(0)
    segments = plan_timing([["M", "AA1"]], spk, rng)
    with pytest.raises(ValueError, match="coarticulation model 'cohen'"):
        articulate(segments, 30.0, spk, rng, coarticulation="cohen")
    config = yaml.safe_load(TINY.read_text())
    assert validate_config(config)["simulate"]["coarticulation"] == "dominance"
    config["simulate"]["coarticulation"] = "cohen"
    with pytest.raises(Exception, match="cohen"):
        validate_config(config)


# ----------------------------------------------------------------------------- the pipeline


def test_a_take_simulated_with_it_tracks_and_reconstructs(tmp_path):
    from vtukit.capture.track import track_camera
    from vtukit.motion3d.reconstruct import reconstruct_take
    from vtukit.sim.simulate import session, simulate_take
    from vtukit.sim.truth import read_truth, rom_rmse_percent
    from vtukit.speech.study import take_spec

    config = tiny_config(coarticulation="ohman")
    spec = take_spec(config, "w_map_1")
    raw, truth = tmp_path / "raw", tmp_path / "truth"
    simulate_take(config, "T01", spec, raw, truth)
    tracks, calibrations = {}, {}
    for name, camera in session(config, "T01").cameras.items():
        cam = camera.to_dict()
        calibrations[name] = tmp_path / f"{name}.yaml"
        calibrations[name].write_text(
            yaml.safe_dump({"K": cam["K"], "dist": cam["dist"], "image_size": cam["size"]})
        )
        tracks[name] = tmp_path / f"{name}.csv"
        track_camera(config, "T01", raw, name, calibrations[name], tracks[name],
                     tmp_path / "masks" / name, tmp_path / "qc" / name)  # fmt: skip
    result = reconstruct_take(tracks, LAYOUT, "orthogonal")
    truth_rel, _ = read_truth(truth / "markers.csv", LAYOUT)
    assert (result.status == "seen").mean() > 0.4
    percent = rom_rmse_percent(result.relative, result.status, truth_rel)
    # marker-axes that barely move (the midline's x) give % of ~0: left out, as bench_presets
    percent[np.ptp(truth_rel, axis=0) < 0.02] = np.nan
    error = np.nanmedian(percent, axis=0)
    assert np.all(error < 5.0), error  # orthogonal mode, the tracker's centroids
    assert np.ptp(truth_rel[:, LAYOUT.index_of(17), 1]) > 0.1  # and the jaw did move
