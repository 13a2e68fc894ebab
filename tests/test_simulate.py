"""The capture simulator against its own ground truth: optics, pixels, blobs, boards, alignment."""

from __future__ import annotations

import csv
import filecmp
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from vtukit.core.layout import load_layout
from vtukit.sim.simulate import MIN_WRITTEN_PHONE_FRAMES, rng_for, simulate_take, simulate_takes
from vtukit.speech.study import planned_takes, take_spec
from vtukit.speech.textgrid import read_textgrid
from vtukit.speech.visemes import load_map

from .conftest import tiny_config


def _rows(path: Path) -> list[dict]:
    with path.open() as handle:
        return list(csv.DictReader(handle))


def _cameras(root: Path) -> dict:
    return yaml.safe_load((root / "truth/T01/cameras.yaml").read_text())


def test_rng_depends_only_on_keys():
    a = rng_for(1, "P01", "take", "x").random(3)
    b = rng_for(1, "P01", "take", "x").random(3)
    c = rng_for(1, "P01", "take", "y").random(3)
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_raw_layout_and_truth_are_apart(tiny_study):
    config, root = tiny_study
    take = root / "raw/T01/takes/w_map_1"
    assert (take / "alignment.TextGrid").is_file()
    for camera in config["cameras"]:
        frames = sorted((take / camera).glob("*.png"))
        assert len(frames) > 20
        assert frames[0].name == "000000.png"
        assert len(list((root / "raw/T01/calibration" / camera).glob("*.png"))) == 10
    assert not list((root / "raw").rglob("*.csv")), "ground truth must not be inside data_dir"
    assert (root / "truth/T01/takes/w_map_1/markers.csv").is_file()


def test_rerun_is_byte_identical(tiny_study, tmp_path):
    config, root = tiny_study
    spec = take_spec(config, "w_map_1")
    simulate_take(config, "T01", spec, tmp_path / "raw", tmp_path / "truth")
    for ours, theirs in (
        (tmp_path / "raw", root / "raw/T01/takes/w_map_1"),
        (tmp_path / "truth", root / "truth/T01/takes/w_map_1"),
    ):
        names = sorted(p.relative_to(ours) for p in ours.rglob("*") if p.is_file())
        assert names == sorted(p.relative_to(theirs) for p in theirs.rglob("*") if p.is_file())
        match, mismatch, errors = filecmp.cmpfiles(
            ours, theirs, [str(n) for n in names], shallow=False
        )
        assert not mismatch and not errors


def _same_tree(ours: Path, theirs: Path) -> None:
    names = sorted(str(p.relative_to(ours)) for p in ours.rglob("*") if p.is_file())
    assert names == sorted(str(p.relative_to(theirs)) for p in theirs.rglob("*") if p.is_file())
    match, mismatch, errors = filecmp.cmpfiles(ours, theirs, names, shallow=False)
    assert names and not mismatch and not errors


def test_a_participants_takes_side_by_side_are_the_takes_rendered_alone(tiny_study, tmp_path):
    """Rule simulate_takes renders a participant's takes in one job, `workers` at a time."""
    config, root = tiny_study
    specs = [take_spec(config, "w_map_1"), replace(take_spec(config, "w_map_1"), take="w_map_2")]
    simulate_takes(config, "T01", specs, tmp_path / "raw", tmp_path / "truth", workers=2)
    assert sorted(p.name for p in (tmp_path / "raw").iterdir()) == ["w_map_1", "w_map_2"]
    _same_tree(tmp_path / "raw/w_map_1", root / "raw/T01/takes/w_map_1")
    _same_tree(tmp_path / "truth/w_map_1", root / "truth/T01/takes/w_map_1")
    simulate_take(config, "T01", specs[1], tmp_path / "alone/raw", tmp_path / "alone/truth")
    _same_tree(tmp_path / "raw/w_map_2", tmp_path / "alone/raw")
    assert not list(tmp_path.glob(".*")), "no temporary folder left behind"


def test_a_failed_render_leaves_no_takes_folder(tiny_study, tmp_path):
    config, _ = tiny_study
    specs = [take_spec(config, "w_map_1"), replace(take_spec(config, "w_map_1"), words=(("QQ",),))]
    with pytest.raises(ValueError, match="QQ"):
        simulate_takes(config, "T01", specs, tmp_path / "raw", tmp_path / "truth", workers=2)
    assert list(tmp_path.iterdir()) == []


def test_projection_of_3d_truth_reproduces_pixel_truth(tiny_study):
    config, root = tiny_study
    truth = root / "truth/T01/takes/w_map_1"
    markers = _rows(truth / "markers.csv")
    xyz = np.array([[float(r["x_mm"]), float(r["y_mm"]), float(r["z_mm"])] for r in markers])
    for name, cam in _cameras(root).items():
        uv, _ = cv2.projectPoints(
            xyz,
            np.array(cam["rvec"]),
            np.array(cam["tvec"]),
            np.array(cam["K"]),
            np.array(cam["dist"]),
        )
        pixels = _rows(truth / f"pixels_{name}.csv")
        written = np.array([[float(r["u_proj"]), float(r["v_proj"])] for r in pixels])
        assert np.abs(uv.reshape(-1, 2) - written).max() <= 0.01


def test_plain_threshold_blob_centroids_match_pixel_truth(tiny_study):
    """A plain HSV threshold + connected components on the written PNGs finds the markers where
    the truth says they are (visible-region centroid), to <= 0.3 px RMS."""
    config, root = tiny_study
    take, truth = root / "raw/T01/takes/w_map_1", root / "truth/T01/takes/w_map_1"
    low, high = np.array(config["hsv"]["low"]), np.array(config["hsv"]["high"])
    errors, visible_total, matched = [], 0, 0
    for name in config["cameras"]:
        pixels = _rows(truth / f"pixels_{name}.csv")
        for frame_path in sorted((take / name).glob("*.png"))[::4]:
            frame = int(frame_path.stem)
            mask = cv2.inRange(
                cv2.cvtColor(cv2.imread(str(frame_path)), cv2.COLOR_BGR2HSV), low, high
            )
            n, _, stats, centroids = cv2.connectedComponentsWithStats(mask, connectivity=8)
            blobs = centroids[1:][stats[1:, cv2.CC_STAT_AREA] >= 4]
            truth_uv = np.array(
                [
                    [float(r["u"]), float(r["v"])]
                    for r in pixels
                    if int(r["frame"]) == frame and r["visible"] == "1"
                ]
            )
            visible_total += len(truth_uv)
            for uv in truth_uv:
                d = np.linalg.norm(blobs - uv, axis=1)
                others = np.linalg.norm(truth_uv - uv, axis=1)
                # only markers whose blob stands alone (no other visible marker within 2 domes)
                if d.min() < 2.0 and np.sort(others)[1] > 12.0:
                    errors.append(d.min())
                    matched += 1
    rms = float(np.sqrt(np.mean(np.square(errors))))
    assert matched > 0.6 * visible_total
    assert rms <= 0.3, f"blob centroid RMS {rms:.3f} px over {matched} markers"


def test_a_chessboard_view_is_found(tiny_study):
    config, root = tiny_study
    views = yaml.safe_load((root / "truth/T01/calibration.yaml").read_text())["views"]
    good = next(v for v in views["front"] if v["kind"] == "good")
    image = cv2.imread(
        str(root / "raw/T01/calibration/front" / f"{good['view']}.png"), cv2.IMREAD_GRAYSCALE
    )
    found, corners = cv2.findChessboardCorners(image, (9, 6))
    assert found and len(corners) == 54
    cut = next(v for v in views["front"] if v["kind"] == "cut_off")
    image = cv2.imread(
        str(root / "raw/T01/calibration/front" / f"{cut['view']}.png"), cv2.IMREAD_GRAYSCALE
    )
    assert not cv2.findChessboardCorners(image, (9, 6))[0]


def test_extrinsic_views_share_names_across_cameras(tiny_study):
    _, root = tiny_study
    ext = root / "raw/T01/calibration/extrinsics"
    front = {p.name for p in (ext / "front").iterdir()}
    left = {p.name for p in (ext / "left").iterdir()}
    assert len(left) == 2 and left <= front


def test_textgrid_phones_match_frames_and_map_to_visemes(tiny_study):
    config, root = tiny_study
    tiers = read_textgrid(root / "raw/T01/takes/w_map_1/alignment.TextGrid")
    vmap = load_map(Path("config/visemes/thesis20.yaml").resolve())
    phones = [iv.label for iv in tiers["phones"] if iv.label]
    assert phones == ["M", "AE", "P"]
    assert vmap.sequence(phones) == [19, 1, 19]
    n_frames = len(list((root / "raw/T01/takes/w_map_1/front").glob("*.png")))
    assert tiers["phones"][-1].end == pytest.approx(
        n_frames / config["fps"], abs=1.0 / config["fps"]
    )
    phone_truth = yaml.safe_load((root / "truth/T01/takes/w_map_1/phones.yaml").read_text())
    assert [p["phone"] for p in phone_truth["phones"] if p["phone"]] == phones


def test_truth_units_are_lip_relative(tiny_study):
    config, root = tiny_study
    rows = _rows(root / "truth/T01/takes/w_map_1/markers.csv")
    first = [r for r in rows if r["frame"] == "0"]
    assert all(float(r[k]) == 0.0 for r in first for k in ("rel_x", "rel_y", "rel_z"))
    layout = load_layout("config/markers.yaml")
    speaker = yaml.safe_load((root / "truth/T01/speaker.yaml").read_text())
    chin = layout.index_of(17) + 1
    dy_mm = [float(r["y_mm"]) - float(first[chin - 1]["y_mm"]) for r in rows if r["marker"] == "17"]
    rel = [float(r["rel_y"]) for r in rows if r["marker"] == "17"]
    assert np.allclose(np.array(dy_mm) / speaker["lip_height_mm"], rel, atol=1e-6)
    assert min(rel) < -0.1, "the jaw opens for AE in 'map'"


def test_demo_plan_covers_the_direct_words():
    from vtukit.core.config import load_config

    config = load_config("config/config.yaml")
    specs = planned_takes(config)
    ids = [s.take for s in specs]
    assert len(ids) == len(set(ids))
    assert ids.count("w_antidisestablishmentarianism_1") == 1
    assert "w_antidisestablishmentarianism_2" in ids
    assert sum(s.kind == "script" for s in specs) >= 4


def test_other_image_formats_are_written(tmp_path):
    config = tiny_config(image_format="tiff16")
    spec = take_spec(config, "w_map_1")
    short = type(spec)(spec.take, spec.text, (("M",),), spec.kind)
    simulate_take(config, "T01", short, tmp_path / "raw", tmp_path / "truth")
    import OpenImageIO as oiio

    first = sorted((tmp_path / "raw/front").glob("*.tif"))[0]
    image = oiio.ImageBuf(str(first))
    assert image.spec().format == oiio.UINT16 and image.spec().nchannels == 3


def test_png_frames_are_lossless_and_no_bigger_than_opencv_default(tiny_study, tmp_path):
    """The faster PNG settings (Huffman only after the sub filter) lose nothing and cost no
    size on a noisy frame; JPEG has the colour resolution asked for (the demo's: 4:4:4) and
    keeps the picture but not all its noise."""
    from vtukit.capture.frames import write_frame

    config, root = tiny_study
    first = sorted((root / "raw/T01/takes/w_map_1/front").glob("*.png"))[0]
    image = cv2.imread(str(first)).astype(np.float32) / 255.0
    written = write_frame(tmp_path / "frame", image, "png")
    np.testing.assert_array_equal(cv2.imread(str(written)), cv2.imread(str(first)))
    default = cv2.imencode(".png", cv2.imread(str(first)))[1]
    assert written.stat().st_size <= 1.01 * len(default)
    for chroma, luma_sampling in (("444", b"\x11"), ("420", b"\x22")):
        jpeg_file = write_frame(tmp_path / "frame", image, "jpg", 95, chroma)
        data = jpeg_file.read_bytes()
        sof = data.index(b"\xff\xc0")  # baseline frame header: 3 components, their sampling
        components = data[sof + 10 : sof + 19]
        assert data[sof + 9] == 3 and components[1::3] == luma_sampling + b"\x11\x11"
    jpeg = cv2.imread(str(write_frame(tmp_path / "frame", image, "jpg", 95, "444"))).astype(float)
    png = cv2.imread(str(first)).astype(float)
    assert np.abs(jpeg - png).mean() < 2.5  # it drops part of the sensor noise (sd 2 levels)
    blur = (cv2.GaussianBlur(x, (0, 0), 1.5) for x in (jpeg, png))
    assert np.abs(np.subtract(*blur)).mean() < 0.5  # and keeps the picture


REALISTIC = Path(__file__).resolve().parents[1] / "config" / "presets" / "realistic.yaml"


def test_jittered_alignment_moves_boundaries_1_to_2_frames_and_the_truth_stays(
    tiny_study, tmp_path
):
    config, root = tiny_study
    jittered = tiny_config(alignment_jitter_frames=2.0)
    simulate_take(
        jittered, "T01", take_spec(jittered, "w_map_1"), tmp_path / "raw", tmp_path / "truth"
    )
    fps = config["fps"]
    truth = yaml.safe_load((tmp_path / "truth/phones.yaml").read_text())["phones"]
    written = read_textgrid(tmp_path / "raw/alignment.TextGrid")["phones"]
    assert [iv.label for iv in written] == [p["phone"] for p in truth]
    true_bounds = np.array([p["start_s"] for p in truth] + [truth[-1]["end_s"]])
    bounds = np.array([iv.start for iv in written] + [written[-1].end])
    offset = (bounds - true_bounds) * fps
    assert offset[0] == 0 and abs(offset[-1]) < 1e-4  # the take's start and end stay
    inner = np.abs(offset[1:-1])
    assert np.all(inner <= 2.0 + 1e-4), offset
    # 1-2 frames, unless held MIN_WRITTEN_PHONE_FRAMES from a neighbour (a short phone)
    held = np.isclose(np.diff(bounds) * fps, MIN_WRITTEN_PHONE_FRAMES, atol=1e-4)
    assert np.all((inner >= 1.0 - 1e-4) | held[:-1] | held[1:]), offset
    assert (inner >= 1.0 - 1e-4).sum() >= 2
    assert np.all(np.diff(bounds) * fps >= MIN_WRITTEN_PHONE_FRAMES - 1e-4)
    # the truth (phone times, motion, pixels) and the frames are those of the run without jitter
    same = ["phones.yaml", "markers.csv", *(f"pixels_{c}.csv" for c in config["cameras"])]
    _, mismatch, errors = filecmp.cmpfiles(
        tmp_path / "truth", root / "truth/T01/takes/w_map_1", same, shallow=False
    )
    assert not mismatch and not errors
    frames = [f"{c}/000020.png" for c in config["cameras"]]
    _, mismatch, errors = filecmp.cmpfiles(
        tmp_path / "raw", root / "raw/T01/takes/w_map_1", frames, shallow=False
    )
    assert not mismatch and not errors


def test_marker_hue_is_drawn_per_participant_within_the_range():
    from vtukit.sim.simulate import session

    config = tiny_config(marker_hue=[100, 125], lighting={"unevenness": 0.6})
    hues = {p: session(config, p).marker_hue for p in ("P01", "P02", "P03", "P04")}
    assert all(100 <= h <= 125 for h in hues.values()) and len(set(hues.values())) == 4
    assert session(config, "P01").marker_hue == hues["P01"]  # deterministic
    appearance = session(config, "P01").appearance
    colour = np.uint8([[np.round(appearance["marker_bgr"])]])
    assert abs(int(cv2.cvtColor(colour, cv2.COLOR_BGR2HSV)[0, 0, 0]) - hues["P01"]) <= 1
    assert session(tiny_config(), "P01").appearance is None


def test_realistic_preset_is_a_valid_study_of_a_different_rig():
    from vtukit.core.config import load_config
    from vtukit.sim.simulate import session

    config = load_config(REALISTIC)
    sim = config["simulate"]
    assert sim["rig"]["resolution"] in ([1280, 960], [1920, 1080]) and config["fps"] == 60
    assert sim["image_format"] == "jpg" and sim["alignment_jitter_frames"] == 2
    assert sim["marker_hue"] == [100, 125] and sim["lighting"]["unevenness"] > 0
    assert sim["speaker"] == {"lip_ratio": 0.25, "asymmetry": 0.12, "cupid_bow_mm": 2.0}
    ses = session(config, "P01")
    assert 100 <= ses.marker_hue <= 125
    assert ses.cameras["front"].size == (1280, 960)


def test_a_take_with_every_realistic_option_keeps_its_truth_exact(tmp_path):
    from vtukit.sim.simulate import session

    preset = yaml.safe_load(REALISTIC.read_text())["simulate"]
    options = {k: preset[k] for k in ("marker_hue", "lighting", "speaker", "image_format")}
    config = tiny_config(**options, alignment_jitter_frames=2.0)
    for camera, spec in preset["rig"]["cameras"].items():  # tilted cameras, tiny frames
        config["simulate"]["rig"]["cameras"][camera].update(
            {k: spec[k] for k in ("azimuth_deg", "elevation_deg", "roll_deg") if k in spec}
        )
    spec = take_spec(config, "w_map_1")
    short = type(spec)(spec.take, spec.text, (("M", "AA1"),), spec.kind)
    simulate_take(config, "T01", short, tmp_path / "raw", tmp_path / "truth")
    ses = session(config, "T01")
    markers = _rows(tmp_path / "truth/markers.csv")
    xyz = np.array([[float(r[k]) for k in ("x_mm", "y_mm", "z_mm")] for r in markers])
    np.testing.assert_allclose(xyz[: ses.layout.n], ses.speaker.neutral_mm, atol=1e-6)
    for name, camera in ses.cameras.items():
        pixels = _rows(tmp_path / f"truth/pixels_{name}.csv")
        projected = np.array([[float(r["u_proj"]), float(r["v_proj"])] for r in pixels])
        np.testing.assert_allclose(projected, camera.project(xyz), atol=1e-4)
    front = sorted((tmp_path / "raw/front").glob("*.jpg"))
    assert front and not list((tmp_path / "raw").rglob("*.png"))
    hsv = cv2.cvtColor(cv2.imread(str(front[0])), cv2.COLOR_BGR2HSV)
    rows = _rows(tmp_path / "truth/pixels_front.csv")
    seen = [r for r in rows if r["frame"] == "0" and r["visible"] == "1"]
    hues = [int(hsv[round(float(r["v"])), round(float(r["u"])), 0]) for r in seen]
    assert len(hues) == ses.layout.n and abs(np.median(hues) - ses.marker_hue) <= 3


def test_a_mapped_study_simulates_into_its_folders_and_tracks(tiny_study, tmp_path):
    """config `cameras: {front: cam0, left: cam1, right: cam2}`: the raw layout uses the mapped
    folders (calibration views, extrinsics, takes), the images are the role-named study's, and
    the folder cam1 tracks as the left camera; the truth keeps the roles' names."""
    from vtukit.capture.track import track_camera
    from vtukit.sim.simulate import simulate_calibration

    config, root = tiny_study
    folders = {"front": "cam0", "left": "cam1", "right": "cam2"}
    mapped = {**tiny_config(calibration={"good_views": 3, "cut_off_views": 0,
                                         "blurred_views": 0, "extrinsic_views": 1}),
              "cameras": folders}  # fmt: skip
    raw, truth = tmp_path / "raw/T01", tmp_path / "truth/T01"
    simulate_calibration(mapped, "T01", raw / "calibration", truth)
    assert sorted(p.name for p in (raw / "calibration").iterdir()) == [
        "cam0", "cam1", "cam2", "extrinsics"
    ]  # fmt: skip
    extrinsics = sorted(p.name for p in (raw / "calibration/extrinsics").iterdir())
    assert extrinsics == ["cam0", "cam1", "cam2"]
    assert sorted(_cameras(tmp_path)) == ["front", "left", "right"]
    take = raw / "takes/w_map_1"
    simulate_take(mapped, "T01", take_spec(mapped, "w_map_1"), take, truth / "takes/w_map_1")
    assert sorted(p.name for p in take.iterdir()) == ["alignment.TextGrid", "cam0", "cam1", "cam2"]
    role_take = root / "raw/T01/takes/w_map_1"
    for role, folder in folders.items():
        names = sorted(p.name for p in (take / folder).iterdir())
        assert names == sorted(p.name for p in (role_take / role).iterdir())
        assert filecmp.cmpfiles(take / folder, role_take / role, names, shallow=False)[0] == names
    assert (truth / "takes/w_map_1/pixels_left.csv").is_file()

    calibration = tmp_path / "left.yaml"
    cam = _cameras(root)["left"]
    calibration.write_text(
        yaml.safe_dump({"K": cam["K"], "dist": cam["dist"], "image_size": cam["size"]})
    )
    out = {}
    for label, study, where, folder in (
        ("mapped", mapped, take, "cam1"),
        ("role", config, role_take, "left"),
    ):
        out[label] = tmp_path / f"{label}.csv"
        track_camera(
            study, "T01", where, folder, calibration, out[label],
            tmp_path / label / "masks", tmp_path / label / "qc",
        )  # fmt: skip
    assert out["mapped"].read_bytes() == out["role"].read_bytes()
    rows = _rows(out["mapped"])
    assert {r["marker"] for r in rows} == {str(m) for m in (1, 2, 3, 4, 5, 6, 7, 8, 9, 17)}
    alone = [r for r in rows if r["marker"] in ("1", "2", "3", "17")]  # never merged at -90 deg
    assert all(r["status"] == "seen" for r in alone)
