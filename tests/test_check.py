"""`vtu check CONFIG`: a damaged copy of the tiny study, every problem listed at once."""

from __future__ import annotations

import shutil
from pathlib import Path

import cv2
import pytest
import yaml

from vtukit.cli import main
from vtukit.intake.check import check_study


@pytest.fixture
def study(tiny_study, tmp_path) -> tuple[dict, Path]:
    """A real-study config (simulate off) over a copy of the tiny study's raw folder."""
    config, root = tiny_study
    raw = tmp_path / "raw"
    shutil.copytree(root / "raw", raw)
    (raw / "T01/participant.yaml").write_text("participant: T01\nfps: 30\n")
    config = {**config, "data_dir": str(raw), "takes": ["w_map_1"]}
    config["simulate"] = {**config["simulate"], "enabled": False}
    return config, raw / "T01"


def problems(config) -> list[str]:
    return [str(p) for p in check_study(config)]


def test_a_clean_study_has_no_problem_and_the_cli_says_so(study, tmp_path, capsys):
    config, _ = study
    assert problems(config) == []
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(config))
    assert main(["check", str(path)]) == 0
    assert "raw study ok" in capsys.readouterr().out


def test_every_problem_is_listed_at_once_with_its_path(study, tmp_path, capsys):
    config, p = study
    take = p / "takes/w_map_1"
    (p / "participant.yaml").write_text("fps: fast\nhvs: {low: [1, 2, 3]}\n")
    for frame in sorted((take / "left").iterdir())[-2:]:  # left: 37 frames, right: 39
        frame.unlink()
    frame = take / "front/000005.png"
    cv2.imwrite(str(frame), cv2.resize(cv2.imread(str(frame)), (256, 192)))
    (take / "front/._000005.png").write_bytes(b"\x00\x05\x16\x07")  # hidden: ignored
    (take / "front/.DS_Store").write_bytes(b"Bud1")
    (take / "right/000007.png").rename(take / "right/7.png")  # mixed-width numbering
    shutil.rmtree(p / "calibration/right")
    (p / "calibration/right").mkdir()
    grid = take / "alignment.TextGrid"
    grid.write_text(grid.read_text().replace("1.2867754516458023", "3.8603263549374067"))
    found = problems(config)
    expected = [
        f"{p}/participant.yaml: invalid participant.yaml",
        f"{p}/calibration/right: 0 chessboard views, calibration.min_views is 5",
        f"{frame}: 256x192 pixels, the other front frames are 320x240",
        f"{take}/right: mixed-width frame numbers ('000000' and '7')",
        f"{take}: cameras have different frame counts (front 39, left 37, right 39)",
        f"{grid}: ends at 3.86 s but the take has 37 frames = 1.23 s at 30 fps",
    ]
    assert len(found) == len(expected)
    for line, start in zip(found, expected, strict=True):
        assert line.startswith(start), (line, start)
    assert "fps: 'fast' is not of type 'number'" in found[0]
    assert "unknown key(s) 'hvs'; allowed: audio_offset, fps, hsv, participant" in found[0]
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(config))
    assert main(["check", str(path)]) == 1
    assert "6 problem(s) in the raw study" in capsys.readouterr().err


def test_missing_and_empty_folders_and_calibration_sizes(study):
    config, p = study
    take = p / "takes/w_map_1"
    shutil.rmtree(take / "left")
    for frame in (take / "right").iterdir():
        frame.unlink()
    for view in (p / "calibration/front").iterdir():
        cv2.imwrite(str(view), cv2.resize(cv2.imread(str(view)), (640, 480)))
    (take / "alignment.TextGrid").unlink()
    config = {**config, "takes": ["w_map_1", "w_map_2"]}
    assert problems(config) == [
        f"{take}/front: frames are 320x240 pixels but the front calibration views are 640x480 "
        "(calibrate from views of the frames' size)",
        f"{take}/left: no frame folder for camera 'left' (nor left.mp4, left.avi, left.mkv)",
        f"{take}/right: no frames (.png, .jpg, .tif, .exr, .dpx; hidden files ignored)",
        f"{take}: no alignment file (alignment.TextGrid or alignment.yaml) and no audio "
        "(audio.wav, audio.flac, audio.ogg, audio.mp3) to align",
        f"{p}/takes/w_map_2: take folder does not exist",
    ]


def test_an_unreadable_neutral_frame_and_missing_extrinsics_are_listed(study):
    config, p = study
    first = p / "takes/w_map_1/left/000000.png"
    first.write_bytes(first.read_bytes()[:200])
    shutil.rmtree(p / "calibration/extrinsics/left")
    config = {**config, "reconstruct": {"mode": "triangulate"}}
    assert problems(config) == [
        f"{p}/calibration/extrinsics/left: extrinsics folder does not exist (triangulate mode)",
        f"{first}: the neutral frame (frame 0) is unreadable: truncated PNG (no IEND chunk at "
        "the end)",
    ]


def test_an_unreadable_alignment_is_listed_with_its_line(study):
    config, p = study
    grid = p / "takes/w_map_1/alignment.TextGrid"
    grid.write_text(grid.read_text().replace('text = "map"', 'text = "map'))  # unclosed string
    [problem] = problems(config)
    assert problem.startswith(f"{grid}:") and not problem.startswith(f"{grid}: :")


def test_a_take_with_audio_and_no_alignment_is_fine(study):
    """Rule align makes its alignment from the audio (issue 16)."""
    config, p = study
    take = p / "takes/w_map_1"
    (take / "alignment.TextGrid").unlink()
    (take / "audio.wav").write_bytes(b"RIFF")
    assert problems(config) == []
    (take / "audio.flac").write_bytes(b"fLaC")
    assert problems(config) == [f"{take}: more than one audio file (audio.wav, audio.flac)"]


def test_a_frame_dropped_in_every_camera_is_found(study):
    """Before, equal counts checked clean and every frame after the gap was tracked a frame
    early against the alignment (exit 0)."""
    config, p = study
    take = p / "takes/w_map_1"
    for camera in ("front", "left", "right"):
        (take / camera / "000020.png").unlink()
    found = problems(config)
    assert len(found) == 3, found
    for line, camera in zip(found, ("front", "left", "right"), strict=True):
        assert line.startswith(f"{take}/{camera}: frame numbers jump from 19 to 21"), line
        assert "dropped frame" in line


def test_phones_the_map_lacks_or_another_text_s_are_found_before_any_job(study):
    """Before, both passed the check and stopped (unknown phone) or silently fed the bank
    (another word's alignment) only after every track job."""
    config, p = study
    grid = p / "takes/w_map_1/alignment.TextGrid"
    text = grid.read_text()
    grid.write_text(text.replace('"AE"', '"æ"'))  # MFA's IPA model
    [found] = problems(config)
    assert found.startswith(f"{grid}:") and "phone 'Æ' is not in viseme map 'thesis20'" in found
    for ours, theirs in (('"M"', '"W"'), ('"AE"', '"AA"'), ('"P"', '"SH"')):
        text = text.replace(ours, theirs)
    grid.write_text(text)  # the take of "map" (a direct word) with the alignment of "wash"
    [found] = problems(config)
    assert found.startswith(f"{grid}: has the phones W AA SH but the take's text 'map' is M AE P")


def test_a_video_at_another_rate_than_the_study_s_is_found(study):
    """Before, a 25 fps video in a 30 fps study checked clean when the take's alignment span
    fitted both rates (1.3 s takes at 50 or 60 fps), and was cut at the wrong frames."""
    config, p = study
    take = p / "takes/w_map_1"
    for camera, rate in (("front", 25), ("left", 29.97)):  # 29.97: the camera's 30
        writer = cv2.VideoWriter(
            str(take / f"{camera}.avi"), cv2.VideoWriter_fourcc(*"MJPG"), rate, (320, 240)
        )
        for frame in sorted((take / camera).glob("*.png")):
            writer.write(cv2.imread(str(frame)))
        writer.release()
        shutil.rmtree(take / camera)
    found = problems(config)
    assert found == [
        f"{take}/front.avi: the video is 25 fps but the participant's fps is 30 (config fps, "
        "or fps in participant.yaml): set the rate the camera recorded at"
    ]


def test_an_hsv_range_that_finds_no_marker_is_found_before_any_job(study):
    """Before, the study checked clean; each track job stopped at its frame 0, after every
    camera's calibration."""
    config, p = study
    take = p / "takes/w_map_1"
    config = {**config, "hsv": {"low": [5, 40, 40], "high": [25, 255, 255]}}  # skin, not blue
    found = problems(config)
    assert [line.split(": ", 1)[0] for line in found] == [
        f"{take}/{camera}/000000.png" for camera in ("front", "left", "right")
    ]
    assert "no marker in the HSV range (low [5, 40, 40], high [25, 255, 255]" in found[0]
    assert f"`vtu hsv {take} --camera front` suggests one" in found[0]


def test_an_audio_offset_for_a_take_with_its_own_alignment_is_found(study):
    """Before, the offset was ignored in silence: a TextGrid timed by audio that started 0.35 s
    before frame 0 was cut 0.35 s late (its span still within the tolerance)."""
    config, p = study
    (p / "participant.yaml").write_text("fps: 30\naudio_offset: {w_map_1: 0.35, w_other: 1}\n")
    [found] = problems(config)
    grid = p / "takes/w_map_1/alignment.TextGrid"
    assert found.startswith(f"{p}/participant.yaml: audio_offset w_map_1: 0.35 s has no effect")
    assert f"{grid} is read as timed from frame 0 of the video" in found


def test_extrinsic_views_of_another_size_than_the_calibration_are_found(study):
    config, p = study
    config = {**config, "reconstruct": {"mode": "triangulate"}}
    assert problems(config) == []
    folder = p / "calibration/extrinsics/left"
    for view in folder.glob("*.png"):
        cv2.imwrite(str(view), cv2.resize(cv2.imread(str(view)), (640, 480)))
    assert problems(config) == [
        f"{folder}: views are 640x480 pixels but the left calibration views are 320x240 "
        "(take both at the frames' size)"
    ]


def test_a_participant_fps_its_takes_disagree_with_is_found(study):
    """Before, 39 frames recorded at 30 fps checked clean in a study set to 25 fps: each take's
    alignment (1.29 s) fitted its span at 25 fps too (1.56 s, within alignment_tolerance_s),
    and every unit was cut frames off. Frames over TextGrid length give the recorded rate."""
    config, p = study
    shutil.copytree(p / "takes/w_map_1", p / "takes/w_map_2")
    config = {**config, "takes": ["w_map_1", "w_map_2"]}
    assert problems(config) == []  # 39 frames / 1.29 s: 30.3 fps, the participant's 30
    (p / "participant.yaml").write_text("participant: T01\nfps: 25\n")
    assert problems(config) == [
        f"{p}: the takes' frames look recorded at 30.3 fps (frames / TextGrid length, median "
        "over 2 takes) but the participant's fps is 25 (config fps, or fps in participant.yaml): "
        "set the rate the cameras recorded at"
    ]
