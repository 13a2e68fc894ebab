"""`vtu hsv TAKE_DIR --camera C`: the suggested marker range finds the layout's markers."""

from __future__ import annotations

import cv2
import yaml

from vtukit.capture.threshold import HsvRange
from vtukit.cli import main
from vtukit.intake.hsv import suggest_hsv


def test_suggested_range_finds_every_front_marker_from_a_useless_start(tiny_study):
    config, root = tiny_study
    take = root / "raw/T01/takes/w_map_1"
    skin_hue = HsvRange((5, 40, 40), (25, 255, 255))  # a range that finds no marker
    suggestion, frames = suggest_hsv(take, "front", config, skin_hue, samples=4)
    assert suggestion.frames == [0, 13, 25, 38] and suggestion.expected == 17
    assert suggestion.blobs == [17, 17, 17, 17] and suggestion.current == [0, 0, 0, 0]
    low, high = suggestion.hsv.low, suggestion.hsv.high
    assert 95 <= low[0] <= 110 and 120 <= high[0] <= 140  # the markers' blue, OpenCV hue
    assert 40 <= low[1] <= 120  # above grey background, below the markers' shaded edges


def test_cli_prints_the_range_and_writes_the_mask_picture(tiny_study, tmp_path, capsys):
    config, root = tiny_study
    config_file = tmp_path / "config.yaml"
    config_file.write_text(yaml.safe_dump(config))
    take = root / "raw/T01/takes/w_map_1"
    out = tmp_path / "mask.png"
    args = ["hsv", str(take), "--camera", "left", "--config", str(config_file), "--out", str(out)]
    assert main(args) == 0
    printed = capsys.readouterr().out
    suggested = yaml.safe_load(printed.splitlines()[0])["hsv"]
    assert set(suggested) == {"low", "high"} and len(suggested["low"]) == 3
    picture = cv2.imread(str(out))
    assert picture.shape == (240, 640, 3)  # the frame beside its mask


def test_a_camera_folder_named_otherwise_is_held_to_its_role_s_markers(tiny_study, tmp_path):
    """Before, `vtu hsv T --camera cam1` (config cameras {left: cam1}) said the layout's cam1
    camera sees 0 markers."""
    import shutil

    config, root = tiny_study
    take = tmp_path / "w_map_1"
    shutil.copytree(root / "raw/T01/takes/w_map_1/left", take / "cam1")
    named = {**config, "cameras": {"front": "cam0", "left": "cam1", "right": "cam2"}}
    current = HsvRange((89, 90, 40), (160, 255, 255))
    suggestion, _ = suggest_hsv(take, "cam1", named, current, samples=2)
    left, _ = suggest_hsv(root / "raw/T01/takes/w_map_1", "left", config, current, samples=2)
    assert suggestion.expected == left.expected == 10  # the left camera's markers
