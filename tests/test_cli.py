"""`vtu stereo | reconstruct | segment | bank` write byte for byte what their rules' library calls
write (scripts/stereo.py, reconstruct.py, segment.py, bank.py), on the tiny study."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from vtukit.capture.calibrate import calibrate_folder, calibration_options, write_calibration
from vtukit.capture.stereo import Intrinsics, stereo_calibrate, stereo_options, write_stereo
from vtukit.capture.tracks import CSV_HEADER
from vtukit.cli import main
from vtukit.core.config import resolve
from vtukit.core.layout import load_layout
from vtukit.motion3d.reconstruct import write_take
from vtukit.sim.truth import tracks_from_truth_pixels
from vtukit.speech.study import viseme_map
from vtukit.vtu.bank import build_speaker_bank, merge_banks, read_bank, write_bank
from vtukit.vtu.segment import segment_participant

TAKE = "w_map_1"
SIDES = ("left", "right")


def _tree(folder: Path) -> dict[str, bytes]:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*.xml")}


@pytest.fixture(scope="module")
def chain(tiny_study, tmp_path_factory) -> dict:
    """The rules' outputs, by the rules' library calls: calibrations, stereo pairs, one take's
    motion (triangulated, from the simulator's pixel truth as tracks), its VTUs, banks."""
    config, root = tiny_study
    config = {**config, "reconstruct": {"mode": "triangulate"}}
    out = tmp_path_factory.mktemp("rules")
    (out / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    views = root / "raw/T01/calibration"
    calib = out / "calibration"
    for camera in config["cameras"]:
        result = calibrate_folder(
            views / camera, camera=camera, **calibration_options(config["calibration"])
        )
        write_calibration(calib / f"{camera}.yaml", result)
    for side in SIDES:
        result = stereo_calibrate(
            views / "extrinsics/front", views / f"extrinsics/{side}",
            Intrinsics.load(calib / "front.yaml"), Intrinsics.load(calib / f"{side}.yaml"),
            ("front", side), **stereo_options(config["calibration"]),
        )  # fmt: skip
        write_stereo(calib / f"stereo_front_{side}.yaml", result)
    tracks = out / "tracks" / TAKE
    _truth_tracks_csv(config, root, tracks)
    motion = out / "motion" / f"{TAKE}.xml"
    write_take(
        config, "T01", TAKE,
        [tracks / f"{c}.csv" for c in config["cameras"]],
        [calib / f"{c}.yaml" for c in config["cameras"]],
        [calib / f"stereo_front_{s}.yaml" for s in SIDES], motion,
    )  # fmt: skip
    vtu = out / "T01" / "vtu"
    segment_participant([motion], [root / "raw/T01/takes" / TAKE], viseme_map(config), vtu)
    write_bank(out / "bank.xml", build_speaker_bank(vtu, config, "T01"))
    speaker = read_bank(out / "bank.xml")
    write_bank(out / "merged.xml", merge_banks([speaker], config, "merged", ""))
    write_bank(out / "loso.xml", merge_banks([speaker], config, "loso", "T02"))
    return {"config": config, "root": root, "out": out}


def _truth_tracks_csv(config: dict, root: Path, folder: Path) -> None:
    """The simulator's pixel truth written as tracks CSVs (what rule track would write)."""
    layout = load_layout(resolve(config["layout"]))
    cameras = yaml.safe_load((root / "truth/T01/cameras.yaml").read_text())
    folder.mkdir(parents=True)
    for camera in config["cameras"]:
        K, dist = np.array(cameras[camera]["K"]), np.array(cameras[camera]["dist"])
        pixels = root / f"truth/T01/takes/{TAKE}/pixels_{camera}.csv"
        tracks = tracks_from_truth_pixels(pixels, K, dist, layout, camera)
        rows = [CSV_HEADER]
        for f, (uv, status) in enumerate(zip(tracks.uv, tracks.status, strict=True)):
            for marker, (u, v), s in zip(layout.ids, uv, status, strict=True):
                rows.append(
                    f"{f},{marker},,,,{s}"
                    if s == "missing"
                    else f"{f},{marker},{u:.4f},{v:.4f},20,{s}"
                )
        (folder / f"{camera}.csv").write_text("\n".join(rows) + "\n")


def _vtu(chain: dict, *argv: str) -> None:
    assert main([*argv, "--config", str(chain["out"] / "config.yaml")]) == 0


def test_vtu_stereo_writes_the_rules_file(chain, tmp_path):
    out, views = chain["out"], chain["root"] / "raw/T01/calibration"
    for side in SIDES:
        cli = tmp_path / f"stereo_front_{side}.yaml"
        _vtu(chain, "stereo", str(views), "--cameras", "front", side, "--intrinsics",
             str(out / "calibration/front.yaml"), str(out / f"calibration/{side}.yaml"),
             "--out", str(cli))  # fmt: skip
        assert cli.read_bytes() == (out / f"calibration/stereo_front_{side}.yaml").read_bytes()


def test_vtu_reconstruct_writes_the_rules_file(chain, tmp_path):
    out = chain["out"]
    cli = tmp_path / f"{TAKE}.xml"
    _vtu(chain, "reconstruct", "--participant", "T01", "--take", TAKE,
         "--tracks", str(out / "tracks" / TAKE), "--calibration", str(out / "calibration"),
         "--out", str(cli))  # fmt: skip
    assert cli.read_bytes() == (out / "motion" / f"{TAKE}.xml").read_bytes()
    assert b'mode="triangulate"' in cli.read_bytes()


def test_vtu_segment_writes_the_rules_folder(chain, tmp_path):
    out = chain["out"]
    takes = chain["root"] / "raw/T01/takes"
    motion = out / "motion" / f"{TAKE}.xml"
    _vtu(chain, "segment", str(motion), "--takes", str(takes), "--out", str(tmp_path / "vtu"))
    rule = _tree(out / "T01" / "vtu")
    assert rule and _tree(tmp_path / "vtu") == rule


def test_vtu_bank_writes_the_rules_speaker_merged_and_loso_banks(chain, tmp_path):
    out = chain["out"]
    # the participant defaults to the VTU folder's parent (results/<participant>/vtu)
    _vtu(chain, "bank", str(out / "T01" / "vtu"), "--out", str(tmp_path / "bank.xml"))
    _vtu(chain, "bank", str(out / "bank.xml"), "--out", str(tmp_path / "merged.xml"))
    _vtu(chain, "bank", str(out / "bank.xml"), "--held-out", "T02",
         "--out", str(tmp_path / "loso.xml"))  # fmt: skip
    for name in ("bank.xml", "merged.xml", "loso.xml"):
        assert (tmp_path / name).read_bytes() == (out / name).read_bytes(), name


def test_a_missing_input_is_an_error_naming_it(chain, tmp_path, capsys):
    config = str(chain["out"] / "config.yaml")
    missing = tmp_path / "nowhere.xml"
    assert main(["bank", str(missing), "--out", str(tmp_path / "b.xml"), "--config", config]) == 2
    assert str(missing) in capsys.readouterr().err and not (tmp_path / "b.xml").exists()


def test_the_default_config_is_found_from_any_working_directory(tmp_path):
    """Before, `vtu track` / `vtu plan` / `vtu segment` ... run outside the project stopped at
    'config/config.yaml: cannot read' (only `vtu hsv` looked in the project)."""
    import os
    import subprocess
    import sys

    from vtukit.core.config import PROJECT_DIR

    result = subprocess.run(
        [sys.executable, "-m", "vtukit.cli", "plan"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(PROJECT_DIR)},
        check=False,
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("P01\tv01_back\tback\tB AE K")
