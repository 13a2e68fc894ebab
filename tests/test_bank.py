"""Speaker, merged and leave-one-speaker-out banks: representative, QC, coverage, XML."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from vtukit.core.config import PROJECT_DIR
from vtukit.core.motionxml import Motion, XsdError, write_motion
from vtukit.speech.capture_script import script_transitions
from vtukit.speech.study import script_entries, viseme_map
from vtukit.vtu.bank import (
    LOST_TO_QC,
    NOT_IN_SCRIPT,
    NOT_RECORDED,
    VOWEL_TO_VOWEL,
    Bank,
    bank_targets,
    build_speaker_bank,
    coverage,
    dtw_distance,
    map_transitions,
    merge_banks,
    read_bank,
    resample,
    speaker_banks,
    write_bank,
)

from .conftest import TINY, snakemake_bin, tiny_config

N_MARKERS = 17


@pytest.fixture(scope="module")
def config():
    return tiny_config()


def curve(n_frames: int, offset: float = 0.0) -> np.ndarray:
    """A smooth open-close gesture sampled at n_frames (same shape at any length)."""
    t = np.linspace(0.0, 1.0, n_frames)
    gesture = np.sin(np.pi * t)[:, None, None] * np.linspace(0.5, 1.5, N_MARKERS)[None, :, None]
    return np.repeat(gesture, 3, axis=2) + offset


def vtu(frames: np.ndarray, take: str, a: int, b: int, participant: str = "T01") -> Motion:
    status = np.where(np.isfinite(frames).all(axis=2), "seen", "missing").astype("<U7")
    attrs = {
        "kind": "vtu", "participant": participant, "take": take, "fps": "30",
        "units": "lip-relative", "mode": "orthogonal", "map": "thesis20", "study": "tiny",
        "from": str(a), "to": str(b), "source_start": "10",
        "source_end": str(10 + len(frames) - 1),
    }  # fmt: skip
    return Motion(attrs, tuple(range(1, 18)), frames, status, np.arange(10, 10 + len(frames)))


def write_vtus(root, units: dict[tuple[int, int], list[tuple[str, np.ndarray]]]):
    for (a, b), items in units.items():
        for take, frames in items:
            write_motion(root / f"{a}-{b}" / f"{take}_1.xml", vtu(frames, take, a, b))
    return root


def test_dtw_ignores_timing_and_measures_shape():
    stretched, shifted = dtw_distance(curve(10), curve(16)), dtw_distance(curve(10), curve(10, 0.3))
    assert stretched < 0.3 * shifted  # the same gesture at another speed: sampling error only
    still, moved = np.zeros((10, N_MARKERS, 3)), np.full((10, N_MARKERS, 3), 0.3)
    assert dtw_distance(still, moved) == pytest.approx(0.3 * 10 / 20)  # diagonal path / (La+Lb)
    assert dtw_distance(curve(10), curve(10)) == 0.0


def test_speaker_bank_representative_is_the_dtw_medoid_at_median_length(tmp_path, config):
    vtu_dir = write_vtus(
        tmp_path / "vtu",
        {(0, 19): [("a", curve(10, 0.1)), ("b", curve(16)), ("c", curve(12, -0.1))]},
    )
    bank = build_speaker_bank(vtu_dir, config, "T01")
    unit = bank.units[0, 19]
    assert unit.method == "dtw-medoid" and unit.representative == "b_1"
    expected, _, _ = resample(curve(16), np.full((16, N_MARKERS), "seen"), 12)  # median of 10/16/12
    assert unit.frames.shape == (12, N_MARKERS, 3)
    assert np.allclose(unit.frames, expected)
    assert [i.take for i in unit.instances] == ["a", "b", "c"] and all(
        i.used for i in unit.instances
    )
    costs = {i.take: i.cost for i in unit.instances}
    assert costs["b"] < min(costs["a"], costs["c"])


def test_mean_representative_averages_the_time_normalised_instances(tmp_path, config):
    vtu_dir = write_vtus(tmp_path / "vtu", {(0, 19): [("a", curve(10, 0.2)), ("b", curve(14))]})
    bank = build_speaker_bank(vtu_dir, {**config, "bank": {"representative": "mean"}}, "T01")
    unit = bank.units[0, 19]
    assert unit.method == "mean" and len(unit.frames) == 12
    assert np.allclose(unit.frames, curve(12, 0.1), atol=0.02)


def test_instances_with_too_many_missing_markers_are_kept_as_provenance_only(tmp_path, config):
    holey = curve(10)
    holey[:, :5] = np.nan  # 5 of 17 markers missing throughout: 71 % seen < 80 %
    partly = curve(12, 0.05)
    partly[2, 3] = np.nan
    vtu_dir = write_vtus(
        tmp_path / "vtu",
        {(0, 19): [("a", holey), ("b", partly)], (19, 0): [("a", holey.copy())]},
    )
    bank = build_speaker_bank(vtu_dir, config, "T01")
    used = {i.take: i.used for i in bank.units[0, 19].instances}
    assert used == {"a": False, "b": True} and bank.units[0, 19].representative == "b_1"
    assert (19, 0) not in bank.units and bank.coverage[19, 0] == LOST_TO_QC
    unit = bank.units[0, 19]  # a missing marker stays missing, never a zero
    assert len(unit.frames) == 12 and unit.status[2, 3] == "missing"
    assert np.isnan(unit.frames[2, 3]).all()


def test_coverage_gives_every_missing_transition_of_the_map_its_reason(config):
    vmap = viseme_map(config)
    in_script = script_transitions(script_entries(config), vmap)
    consonant_vowel = next(t for t in sorted(in_script) if not vmap.is_vowel(t[0]))
    not_scripted = next(
        t for t in map_transitions(vmap)
        if t not in in_script and not (vmap.is_vowel(t[0]) and vmap.is_vowel(t[1]))
    )  # fmt: skip
    have, lost = {(0, 19)}, (19, 0)
    reasons = coverage(vmap, have, have | {lost}, in_script)
    assert len(reasons) == len(vmap.ids) * (len(vmap.ids) - 1) - 1
    assert (0, 19) not in reasons and reasons[lost] == LOST_TO_QC
    assert reasons[1, 2] == VOWEL_TO_VOWEL
    assert reasons[not_scripted] == NOT_IN_SCRIPT
    assert reasons[consonant_vowel] == NOT_RECORDED
    assert not any(a == b for a, b in reasons)


def test_bank_xml_round_trips_and_validates(tmp_path, config):
    holey = curve(11)
    holey[4, 7] = np.nan
    vtu_dir = write_vtus(tmp_path / "vtu", {(0, 19): [("a", holey)], (19, 1): [("a", curve(9))]})
    bank = build_speaker_bank(vtu_dir, config, "T01")
    write_bank(tmp_path / "bank.xml", bank)
    again = read_bank(tmp_path / "bank.xml")  # read_bank validates against bank.xsd
    assert again.attrs["kind"] == "speaker" and again.attrs["participant"] == "T01"
    assert set(again.units) == {(0, 19), (19, 1)} and again.coverage == bank.coverage
    unit = again.units[0, 19]
    assert unit.status[4, 7] == "missing" and np.isnan(unit.frames[4, 7]).all()
    assert np.allclose(unit.frames, bank.units[0, 19].frames, atol=1e-6, equal_nan=True)
    assert unit.instances[0].source_start == 10 and unit.instances[0].source_end == 20


def z_hidden_vtu(frames: np.ndarray, hidden: slice, marker: int) -> Motion:
    """A VTU whose marker keeps x, y (front camera) while its z is unknown over `hidden`."""
    motion = vtu(frames, "a", 0, 19)
    motion.frames[hidden, marker, 2] = np.nan
    motion.z_status = motion.status.copy()
    motion.z_status[hidden, marker] = "missing"
    return motion


def test_a_marker_without_z_keeps_its_x_y_in_the_bank(tmp_path, config):
    frames = curve(12)
    write_motion(tmp_path / "vtu/0-19/a_1.xml", z_hidden_vtu(frames.copy(), slice(3, 6), 7))
    bank = build_speaker_bank(tmp_path / "vtu", config, "T01")
    write_bank(tmp_path / "bank.xml", bank)
    unit = read_bank(tmp_path / "bank.xml").units[0, 19]
    assert set(unit.status[:, 7]) == {"seen"}  # x, y survive wherever the front camera saw them
    assert np.allclose(unit.frames[:, 7, :2], frames[:, 7, :2], atol=1e-6)
    assert list(unit.z_status[:, 7]) == ["seen"] * 3 + ["missing"] * 3 + ["seen"] * 6
    assert np.isnan(unit.frames[3:6, 7, 2]).all() and np.isfinite(unit.frames[6:, 7, 2]).all()
    assert (unit.z_status[:, :7] == "seen").all()


def test_resampling_gives_z_its_own_status():
    frames = curve(5)
    frames[2, 0, 2] = np.nan
    status = np.full((5, N_MARKERS), "seen", dtype="<U7")
    z_status = status.copy()
    z_status[1, 0], z_status[2, 0] = "filled", "missing"
    out, xy, z = resample(frames, status, 9, z_status)  # frames at 0, 0.5, 1, ... 4
    assert (xy[:, 0] == "seen").all() and np.isfinite(out[:, 0, :2]).all()
    assert (
        list(z[:, 0])
        == ["seen", "filled", "filled", "missing", "missing", "missing"] + ["seen"] * 3
    )
    assert np.isnan(out[3:6, 0, 2]).all()
    _, xy_only, z_same = resample(curve(5), status, 9)  # no z_status: z shares x/y's status
    assert np.array_equal(xy_only, z_same)


def test_a_bank_without_z_status_reads_with_z_sharing_the_status(tmp_path, config):
    vtu_dir = write_vtus(tmp_path / "vtu", {(0, 19): [("a", curve(9))]})
    write_bank(tmp_path / "bank.xml", build_speaker_bank(vtu_dir, config, "T01"))
    assert ' z_status="' not in (tmp_path / "bank.xml").read_text()  # as in files before it
    unit = read_bank(tmp_path / "bank.xml").units[0, 19]
    assert np.array_equal(unit.z_statuses(), unit.status)


def test_a_bank_that_fails_its_schema_is_not_left_behind(tmp_path, config):
    bank = build_speaker_bank(
        write_vtus(tmp_path / "vtu", {(0, 19): [("a", curve(9))]}), config, "T01"
    )
    path = tmp_path / "bank.xml"
    write_bank(path, bank)
    bank.coverage[1, 2] = "forgotten"  # not a reason the schema knows
    with pytest.raises(XsdError, match="bank.xsd"):
        write_bank(path, bank)
    assert not path.exists() and not list(tmp_path.glob(".bank.xml*"))


def speaker(tmp_path, config, participant: str, frames: np.ndarray) -> Bank:
    vtu_dir = write_vtus(tmp_path / participant, {(0, 19): [("a", frames)]})
    return build_speaker_bank(vtu_dir, config, participant)


def test_merged_bank_averages_time_normalised_units_with_spread(tmp_path, config):
    one = speaker(tmp_path, config, "P1", np.full((10, N_MARKERS, 3), 1.0))
    three = speaker(tmp_path, config, "P2", np.full((14, N_MARKERS, 3), 3.0))
    three.units[0, 19].frames[:, 2] = np.nan
    three.units[0, 19].status[:, 2] = "missing"
    merged = merge_banks([one, three], config)
    unit = merged.units[0, 19]
    assert merged.attrs["kind"] == "merged" and merged.attrs["participants"] == "P1 P2"
    assert unit.frames.shape == (12, N_MARKERS, 3)
    assert np.allclose(unit.frames[:, 0], 2.0) and np.allclose(unit.spread[:, 0], 1.0)
    # only P1 has marker 3: its value, no spread, and it is not "seen" by every speaker
    assert np.allclose(unit.frames[:, 2], 1.0) and np.allclose(unit.spread[:, 2], 0.0)
    assert set(unit.status[:, 2]) == {"filled"} and set(unit.status[:, 0]) == {"seen"}
    assert [(i.participant, i.file) for i in unit.instances] == [
        ("P1", "results/P1/bank.xml"), ("P2", "results/P2/bank.xml"),
    ]  # fmt: skip
    write_bank(tmp_path / "merged.xml", merged)
    assert np.allclose(read_bank(tmp_path / "merged.xml").units[0, 19].spread, unit.spread)


def test_leave_one_out_bank_uses_only_the_other_speakers(tmp_path, config):
    three = speaker(tmp_path, config, "P2", np.full((10, N_MARKERS, 3), 3.0))
    loso = merge_banks([three], config, "loso", held_out="P1")
    assert loso.attrs["kind"] == "loso" and loso.attrs["participant"] == "P1"
    assert np.allclose(loso.units[0, 19].frames, 3.0)
    empty = merge_banks([], config, "loso", held_out="P1")
    assert not empty.units and empty.coverage[0, 19] == NOT_RECORDED
    write_bank(tmp_path / "empty.xml", empty)
    assert read_bank(tmp_path / "empty.xml").coverage == empty.coverage


def test_bank_targets_and_inputs_follow_the_participants():
    config = {"participants": {"P1": {}, "P2": {}}}
    assert bank_targets(config) == [
        "results/P1/bank.xml", "results/P2/bank.xml", "results/bank/merged.xml",
        "results/bank/loso/P1.xml", "results/bank/loso/P2.xml",
    ]  # fmt: skip
    assert speaker_banks(config, exclude="P1") == ["results/P2/bank.xml"]


# ---------------------------------------------------------------- workflow: adding a participant


def run_snakemake(snakefile: Path, workdir: Path, *args: str) -> str:
    cmd = [
        snakemake_bin(), "-s", str(snakefile), "--directory", str(workdir),
        "--configfile", str(workdir / "config.yaml"), *args,
    ]  # fmt: skip
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    output = result.stdout + result.stderr
    assert result.returncode == 0, f"snakemake failed:\n{output[-6000:]}"
    return output


def planned_jobs(dry_run_output: str) -> set[tuple[str, str]]:
    """(rule, participant wildcard or "") of every job a dry run lists."""
    jobs, rule = set(), None
    for line in dry_run_output.splitlines():
        header = re.match(r"^(?:local)?rule (\w+):$", line.strip())
        if header:
            if rule is not None:
                jobs.add((rule, ""))
            rule = header.group(1)
            continue
        wildcards = re.match(r"^wildcards: (.*)$", line.strip())
        if wildcards and rule is not None:
            values = dict(item.split("=", 1) for item in wildcards.group(1).split(", "))
            jobs.add((rule, values.get("participant", "")))
            rule = None
    if rule is not None:
        jobs.add((rule, ""))
    return jobs


@pytest.mark.workflow
@pytest.mark.xdist_group("workflow")
def test_adding_a_participant_reruns_only_its_chain_and_the_merged_banks(tmp_path):
    config = yaml.safe_load(TINY.read_text())
    config["takes"] = ["w_map_1"]  # one take and a lighter render keep the real run short
    config["simulate"]["supersample"] = 1
    config["simulate"]["calibration"].update(good_views=6, cut_off_views=0, blurred_views=0)
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    snakefile = PROJECT_DIR / "Snakefile"
    run_snakemake(snakefile, tmp_path, "--cores", "2")
    first = read_bank(tmp_path / "results/T01/bank.xml")  # validated against bank.xsd
    assert first.attrs["participant"] == "T01"
    # "map" = M AE P: each transition is a unit, or lost to QC (the tiny rig's side cameras
    # lose many markers); never silently absent
    lost = {t for t, reason in first.coverage.items() if reason == LOST_TO_QC}
    assert set(first.units) | lost == {(0, 19), (19, 1), (1, 19), (19, 0)}
    assert read_bank(tmp_path / "results/bank/merged.xml").attrs["participants"] == "T01"
    assert not read_bank(tmp_path / "results/bank/loso/T01.xml").units  # nobody else yet

    config["participants"]["T02"] = {}
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    jobs = planned_jobs(run_snakemake(snakefile, tmp_path, "-n", "--cores", "1"))
    shared = {("merged_bank", ""), ("loso_bank", "T01"), ("loso_bank", "T02"), ("all", "")}
    shared.add(("synth", ""))  # synthesis: every bank chain depends on the merged banks
    shared |= {("evaluate", ""), ("word_plots", "")}  # and the evaluation of it
    assert shared <= jobs
    assert {("segment", "T02"), ("speaker_bank", "T02"), ("track", "T02")} <= jobs
    assert all(participant == "T02" for _, participant in jobs - shared), sorted(jobs)


def test_excluded_takes_are_in_the_provenance_of_speaker_and_merged_banks(tmp_path, config):
    from vtukit.core.fsutil import write_yaml

    vtu_dir = write_vtus(tmp_path / "vtu", {(0, 19): [("a", curve(9))]})
    write_yaml(vtu_dir / "excluded.yaml", [{"take": "b", "problems": ["camera front: x", "y"]}])
    bank = build_speaker_bank(vtu_dir, config, "T01")
    assert bank.excluded == [{"participant": "T01", "take": "b", "reason": "camera front: x; y"}]
    write_bank(tmp_path / "bank.xml", bank)
    again = read_bank(tmp_path / "bank.xml")  # validates against bank.xsd
    assert again.excluded == bank.excluded
    merged = merge_banks([again, speaker(tmp_path, config, "P2", curve(9))], config)
    write_bank(tmp_path / "merged.xml", merged)
    assert read_bank(tmp_path / "merged.xml").excluded == bank.excluded


def test_speakers_recorded_at_different_frame_rates_keep_their_durations(tmp_path, config):
    """participant.yaml fps per speaker: before, the merged unit took the median frame count of
    a 60 fps unit (31 frames, 0.5 s) and a 30 fps one (16 frames, 0.5 s) - 24 frames labelled
    with the first bank's rate: 0.38 s at 60 fps, or 0.77 s at 30."""
    slow = speaker(tmp_path, config, "P1", curve(16))  # vtu() writes fps 30
    fast = speaker(tmp_path, config, "P2", curve(31))
    fast.attrs["fps"] = "60"
    for banks in ([slow, fast], [fast, slow]):
        merged = merge_banks(banks, config)
        assert merged.attrs["fps"] == "60"
        unit = merged.units[0, 19]
        assert len(unit.frames) == 31  # 0.5 s at 60 fps, as both speakers' units
        assert np.allclose(unit.frames, curve(31), atol=0.01)  # the same gesture, averaged
        write_bank(tmp_path / "merged.xml", merged)
        assert read_bank(tmp_path / "merged.xml").attrs["fps"] == "60"
