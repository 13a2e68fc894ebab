"""Config validation: the schema names the offending key; ids cannot carry path tricks."""

from __future__ import annotations

import copy

import pytest
import yaml

from vtukit.core.config import PROJECT_DIR, ConfigError, load_config, validate_config


@pytest.fixture(scope="module")
def demo() -> dict:
    return yaml.safe_load((PROJECT_DIR / "config" / "config.yaml").read_text())


def test_demo_config_is_valid_and_gets_defaults(demo):
    config = validate_config(demo)
    assert config["simulate"]["rig"]["resolution"] == [640, 480]
    assert config["hsv"]["low"][0] == 89  # the thesis's hue floor, OpenCV 0-180 scale
    assert config["calibration"]["board"] == "9x6"
    assert set(config["simulate"]["rig"]["cameras"]) == {"front", "left", "right"}


def test_full_study_config_is_valid():
    config = load_config(PROJECT_DIR / "config" / "study_full.yaml")
    assert len(config["participants"]) == 5
    assert config["simulate"]["script_takes"] == "all"


def test_unknown_key_is_named(demo):
    bad = copy.deepcopy(demo)
    bad["simulate"]["noise_sigmaa"] = 3
    with pytest.raises(ConfigError, match="noise_sigmaa"):
        validate_config(bad)


def test_wrong_type_names_the_key(demo):
    bad = copy.deepcopy(demo)
    bad["simulate"]["seed"] = "twenty"
    with pytest.raises(ConfigError, match="seed"):
        validate_config(bad)


@pytest.mark.parametrize("bad_id", ["../P01", "P 01", "-P01", "P01/x", ""])
def test_participant_ids_follow_the_id_pattern(demo, bad_id):
    bad = copy.deepcopy(demo)
    bad["participants"][bad_id] = {}
    with pytest.raises(ConfigError):
        validate_config(bad)


def test_take_ids_follow_the_id_pattern(demo):
    bad = copy.deepcopy(demo)
    bad["takes"] = ["ok_take", "../escape"]
    with pytest.raises(ConfigError, match="escape"):
        validate_config(bad)


def test_unreadable_config_names_the_file(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("study: [unclosed\n")
    with pytest.raises(ConfigError, match="broken.yaml"):
        load_config(path)


def test_cameras_are_roles_mapped_to_any_folder_names(demo):
    from vtukit.core.config import camera_folders, camera_role

    listed = validate_config(demo)
    assert camera_folders(listed) == {"front": "front", "left": "left", "right": "right"}
    named = copy.deepcopy(demo)
    named["cameras"] = {"front": "cam0", "left": "cam1", "right": "cam2"}
    named = validate_config(named)
    assert camera_folders(named) == {"front": "cam0", "left": "cam1", "right": "cam2"}
    assert camera_role(named, "cam2") == "right"
    with pytest.raises(ConfigError, match="cam9"):
        camera_role(named, "cam9")
    for bad in ({"top": "cam0"}, {"front": "../x"}):
        with pytest.raises(ConfigError):
            validate_config({**demo, "cameras": bad})
    with pytest.raises(ConfigError, match="share one folder"):
        camera_folders({"cameras": {"front": "cam0", "left": "cam0"}})


def test_config_errors_are_short_and_name_the_key_and_what_is_allowed(demo):
    """Before: a typo printed the ~550-line schema dump."""
    bad = copy.deepcopy(demo)
    bad["simulate"]["supersampel"] = 3
    bad["reconstruct"] = {"mode": "stereo"}
    bad["bank"] = {"length": "longest"}
    with pytest.raises(ConfigError) as info:
        validate_config(bad, "my_study.yaml")
    lines = str(info.value).splitlines()
    assert lines[0] == "my_study.yaml: invalid config" and len(lines) == 4
    assert lines[1].startswith("  bank.length: 'longest' is not allowed; allowed: median; or")
    assert (
        lines[2] == "  reconstruct.mode: 'stereo' is not allowed; allowed: orthogonal, triangulate"
    )
    assert lines[3].startswith("  simulate: unknown key(s) 'supersampel'; allowed: ")
    assert "supersample" in lines[3]


def test_participant_yaml_is_validated_against_its_schema(tmp_path):
    from vtukit.core.config import load_participant

    path = tmp_path / "participant.yaml"
    path.write_text("fps: fast\nhvs: {low: [1, 2, 3]}\n")
    with pytest.raises(ConfigError) as info:
        load_participant(path)
    assert str(info.value).splitlines() == [
        f"{path}: invalid participant.yaml",
        "  unknown key(s) 'hvs'; allowed: audio_offset, fps, hsv, participant",
        "  fps: 'fast' is not of type 'number' - the participant's frame rate (replaces the "
        "study's fps)",
    ]


def test_code_defaults_are_the_schemas(demo):
    """Defaults are written once, in the schema: the parameter objects built without config
    equal those built from a validated config with nothing set."""
    from vtukit.capture.blobs import BlobParams
    from vtukit.capture.calibrate import calibration_options
    from vtukit.capture.stereo import stereo_options
    from vtukit.capture.track import QcParams
    from vtukit.capture.tracker import TrackParams
    from vtukit.vtu.bank import bank_settings

    config = validate_config(demo)
    assert BlobParams() == BlobParams.from_config(config)
    assert TrackParams() == TrackParams.from_config(config)
    assert QcParams() == QcParams.from_config(config)
    assert calibration_options({}) == calibration_options(config["calibration"])
    assert stereo_options({})["outlier_floor_px"] == 0.5  # once drifted to 1.0 in code
    assert bank_settings({}) == bank_settings(config)


def test_participant_yaml_is_validated_naming_file_and_key(tmp_path):
    from vtukit.core.config import load_participant

    path = tmp_path / "participant.yaml"
    path.write_text("fps: 60\nhsv: {low: [95, 80, 40], high: [130, 255, 255]}\n")
    assert load_participant(path)["fps"] == 60
    assert load_participant(tmp_path / "absent.yaml") == {}  # the file is optional
    path.write_text("hvs: {low: [95, 80, 40]}\n")
    with pytest.raises(ConfigError, match=r"(?s)participant\.yaml.*unknown key\(s\) 'hvs'"):
        load_participant(path)
    path.write_text("fps: fast\n")
    with pytest.raises(ConfigError, match=r"(?s)participant\.yaml.*fps: 'fast' is not of type"):
        load_participant(path)
