"""Real snakemake runs on the tiny simulated study (tests/data/tiny.yaml)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from .conftest import TINY
from .workflow_runs import snakemake

pytestmark = [pytest.mark.workflow, pytest.mark.xdist_group("workflow")]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("wf")
    shutil.copy(TINY, root / "config.yaml")
    snakemake(root, "--cores", "2")
    return root


def test_simulated_study_has_the_raw_layout(workdir):
    config = yaml.safe_load((workdir / "config.yaml").read_text())
    participant = workdir / "raw" / "T01"
    assert (participant / "participant.yaml").is_file()
    takes = sorted(p.name for p in (participant / "takes").iterdir())
    assert "w_map_1" in takes and len(takes) >= 2
    for take in takes:
        for camera in config["cameras"]:
            assert list((participant / "takes" / take / camera).glob("*.png"))
    assert (workdir / "truth/T01/cameras.yaml").is_file()


def test_every_job_wrote_its_log_and_benchmark(workdir):
    logs = list((workdir / "results/logs").rglob("*.log"))
    benchmarks = list((workdir / "results/benchmarks").rglob("*.tsv"))
    assert logs and len(logs) == len(benchmarks)


def test_second_run_has_nothing_to_do(workdir):
    result = snakemake(workdir, "--cores", "1", "-n")
    assert "Nothing to be done" in result.stdout + result.stderr


def test_bad_config_key_stops_the_run_and_names_the_key(tmp_path):
    config = yaml.safe_load(TINY.read_text())
    config["simulate"]["rig"]["resolutoin"] = [10, 10]
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    result = snakemake(tmp_path, "--cores", "1", "-n", check=False)
    assert result.returncode != 0
    assert "resolutoin" in result.stdout + result.stderr


def test_tracks_agree_with_the_simulator_truth(workdir):
    """End to end through snakemake: calibration, threshold, blobs, identities -> tracks CSV."""
    tracks_agree_with_the_truth(workdir)


@pytest.fixture(scope="module")
def hd_workdir(tmp_path_factory) -> Path:
    """The tiny study at 1280x720 (same field of view, supersample 1), the whole workflow."""
    root = tmp_path_factory.mktemp("wf_hd")
    config = yaml.safe_load(TINY.read_text())
    config["simulate"]["supersample"] = 1
    config["simulate"]["rig"]["resolution"] = [1280, 720]
    for camera in config["simulate"]["rig"]["cameras"].values():
        camera["focal_px"] *= 3
    (root / "config.yaml").write_text(yaml.safe_dump(config))
    snakemake(root, "--cores", "2")
    return root


def test_the_whole_workflow_runs_at_720p(hd_workdir):
    """Issue 10, point 1: every camera of 720p or more crashed in its first track job."""
    import numpy as np

    from vtukit.core.motionxml import read_motion

    # p99 unchecked: with supersample 1 (to keep this fast) a thin sliver of a hidden marker is
    # rendered aliased, and the left camera takes the 7+9 blob of w_map_1 for 7 alone (2.8 px
    # off; 9 at 7.7 px); the tiny study shows the same at 320x240 with supersample 1, not with
    # 2 or 3. Accuracy at HD: tests/test_track.py::test_hd_tracking_accuracy.
    tracks_agree_with_the_truth(hd_workdir, p99_px=None)
    calib = yaml.safe_load((hd_workdir / "results/T01/calibration/front.yaml").read_text())
    assert calib["image_size"] == [1280, 720]
    motion = read_motion(hd_workdir / "results/T01/motion/w_map_1.xml")
    assert (motion.status == "seen").all()  # x, y: the front camera sees every marker
    assert 0.5 < np.mean(motion.z_statuses() == "seen") < 1.0
    assert (hd_workdir / "results/bank/merged.xml").is_file()


def tracks_agree_with_the_truth(workdir: Path, p99_px: float | None = 1.5) -> None:
    import csv

    import cv2
    import numpy as np

    cameras = yaml.safe_load((workdir / "truth/T01/cameras.yaml").read_text())
    for name, cam in cameras.items():
        calib = yaml.safe_load((workdir / f"results/T01/calibration/{name}.yaml").read_text())
        fx_true, fx = cam["K"][0][0], calib["K"][0][0]
        assert abs(fx - fx_true) / fx_true < 0.01
        with (workdir / f"truth/T01/takes/w_map_1/pixels_{name}.csv").open() as handle:
            truth = {(r["frame"], r["marker"]): r for r in csv.DictReader(handle)}
        with (workdir / f"results/T01/tracks/w_map_1/{name}.csv").open() as handle:
            rows = [r for r in csv.DictReader(handle) if r["status"] == "seen"]
        assert rows
        K, dist = np.array(cam["K"]), np.array(cam["dist"])
        truth_uv = np.array(
            [
                [
                    float(truth[r["frame"], r["marker"]]["u"] or "nan"),
                    float(truth[r["frame"], r["marker"]]["v"] or "nan"),
                ]
                for r in rows
            ]
        )
        assert not np.isnan(truth_uv).any(), "a marker reported seen that the truth says is hidden"
        expected = cv2.undistortPoints(truth_uv.reshape(-1, 1, 2), K, dist, P=K).reshape(-1, 2)
        tracked = np.array([[float(r["u"]), float(r["v"])] for r in rows])
        error = np.linalg.norm(tracked - expected, axis=1)
        # a swapped identity would put a seen marker several pixels from its own truth
        assert np.median(error) < 0.3, name
        assert p99_px is None or np.percentile(error, 99) < p99_px, name
    summary = yaml.safe_load((workdir / "results/T01/qc/w_map_1/summary.yaml").read_text())
    assert summary


def test_missing_take_folder_is_an_error_at_dag_construction(workdir, tmp_path):
    config = yaml.safe_load(TINY.read_text())
    config["simulate"]["enabled"] = False
    config["data_dir"] = str(workdir / "raw")
    config["takes"] = ["w_map_1", "no_such_take"]
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    result = snakemake(tmp_path, "--cores", "1", "-n", check=False)
    assert result.returncode != 0
    assert "no_such_take" in result.stdout + result.stderr


def test_cameras_named_otherwise_give_the_same_motion(workdir, tmp_path):
    """Issue 10, point 6: the tiny study's raw folders renamed (front -> cam0, left -> cam1,
    right -> cam2) and `cameras: {front: cam0, ...}`: the same motion XML, byte for byte."""
    names = {"front": "cam0", "left": "cam1", "right": "cam2"}
    raw = tmp_path / "raw/T01"
    source = workdir / "raw/T01"
    take = source / "takes/w_map_1"
    for role, name in names.items():
        for here, there in (
            (take, raw / "takes/w_map_1"),
            (source / "calibration", raw / "calibration"),
        ):
            there.mkdir(parents=True, exist_ok=True)
            (there / name).symlink_to(here / role, target_is_directory=True)
        (raw / "calibration/extrinsics").mkdir(exist_ok=True)
        (raw / "calibration/extrinsics" / name).symlink_to(
            source / "calibration/extrinsics" / role, target_is_directory=True
        )
    shutil.copy(source / "participant.yaml", raw / "participant.yaml")
    config = yaml.safe_load(TINY.read_text())
    config.update({"cameras": names, "data_dir": str(tmp_path / "raw"), "takes": ["w_map_1"]})
    config["simulate"]["enabled"] = False
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config))
    motion = "results/T01/motion/w_map_1.xml"
    snakemake(tmp_path, "--cores", "2", motion)
    assert (tmp_path / motion).read_bytes() == (workdir / motion).read_bytes()
    assert (tmp_path / "results/T01/tracks/w_map_1/cam1.csv").read_bytes() == (
        workdir / "results/T01/tracks/w_map_1/left.csv"
    ).read_bytes()


def test_evaluation_compares_every_method_with_the_recording(workdir):
    """Rule evaluate: one row per bank role x method for the direct take, numbers in range."""
    import csv

    with (workdir / "results/reports/accuracy.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    methods = {"vtu", "linear", "cosine", "cohen-massaro"}
    assert {(r["role"], r["method"]) for r in rows} == {
        (role, m) for role in ("own", "merged") for m in methods
    }  # one participant: no leave-one-out bank, one recording: no noise floor
    for row in rows:
        assert row["participant"] == "T01" and row["recording"] == "w_map_1"
        assert float(row["rom"]) > 0 and 0 <= float(row["thesis_error_pct"]) < 100
        assert float(row["accuracy_pct"]) == pytest.approx(100 - float(row["thesis_error_pct"]))
        assert float(row["dtw_error_pct"]) <= float(row["thesis_error_pct"]) + 1e-9
    summary = (workdir / "results/reports/summary.md").read_text()
    assert "| map | own | vtu |" in summary
    for name in ("T01/qc.png", "T01/units.png", "words/T01_map.png"):
        assert (workdir / "results/reports/plots" / name).stat().st_size > 10_000


def test_html_report_builds_and_shows_the_summary(workdir):
    """snakemake --report: a self-contained HTML file holding every report() output; opened in
    headless Chromium (when installed) the way a person would, its page lists the summary."""
    import shutil
    import subprocess

    report = workdir / "results/report.html"
    snakemake(workdir, "--cores", "1", "--report", str(report))
    html = report.read_text()
    assert "summary.csv" in html and "accuracy.csv" in html and "qc.png" in html
    chromium = shutil.which("chromium")
    if chromium is None:
        pytest.skip("chromium is not installed (tests/install_test_tools.sh installs it as root)")
    dom = subprocess.run(
        [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", f"--user-data-dir={workdir / 'chromium'}",
         "--virtual-time-budget=15000", "--dump-dom", report.as_uri()],
        capture_output=True, text=True, timeout=120, check=True,
    ).stdout  # fmt: skip
    # the front page renders the overview table (cells exist only once the page has run)
    assert dom.count("<td") >= html.count("<td") + 2 * 7  # 2 rows (own, merged) x 7 cells
    assert "VTU acc. %" in dom and "<td>map</td>" in dom
