"""Kill and resume: a SIGKILLed run, rerun, ends byte-identical to a clean run and accepts no
half-written file; two clean runs are byte-identical. Tiny study cut to one take for speed."""

from __future__ import annotations

import base64
import csv
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest

from .workflow_runs import (
    differing_files,
    result_digests,
    result_files,
    snakemake,
    snakemake_command,
    tiny_study,
    write_study,
)

pytestmark = [pytest.mark.workflow, pytest.mark.xdist_group("workflow")]

KILL_TIMEOUT_SECONDS = 900
PARTIAL_SUFFIXES = (".partial", ".tmp", ".part")


def study() -> dict:
    config = tiny_study()
    config["takes"] = ["w_map_1"]
    return config


@pytest.fixture(scope="module")
def clean_digests(tmp_path_factory) -> dict[str, str]:
    workdir = write_study(tmp_path_factory.mktemp("clean"), study())
    snakemake(workdir, "--cores", "2")
    return result_digests(workdir)


def first_track_csv(workdir: Path) -> Path | None:
    return next(iter(sorted((workdir / "results").glob("*/tracks/*/*.csv"))), None)


def run_and_kill_at_first_track(workdir: Path) -> None:
    """Start the workflow in its own process group; SIGKILL the whole group the moment the first
    tracks CSV appears (other track jobs are then mid-write or not started)."""
    process = subprocess.Popen(
        snakemake_command(workdir, "--cores", "2"),
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + KILL_TIMEOUT_SECONDS
    try:
        while first_track_csv(workdir) is None:
            assert process.poll() is None, "the workflow ended before any track CSV appeared"
            assert time.monotonic() < deadline, "no track CSV appeared in time"
            time.sleep(0.05)
        assert process.poll() is None, "the workflow finished before it could be killed"
    finally:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()


def incomplete_outputs(workdir: Path) -> set[str]:
    """Outputs Snakemake marked as being written: each marker's path below the markers folder is
    the urlsafe base64 of the output's path, cut into '@'-prefixed chunks for long names."""
    markers = workdir / ".snakemake" / "incomplete"
    if not markers.is_dir():
        return set()
    return {
        base64.urlsafe_b64decode(
            "".join(p.lstrip("@") for p in m.relative_to(markers).parts)
        ).decode()
        for m in markers.rglob("*")
        if m.is_file()
    }


def assert_every_csv_parses_completely(workdir: Path) -> None:
    for path in result_files(workdir):
        if path.suffix != ".csv":
            continue
        text = path.read_text()
        assert text.endswith("\n"), f"{path}: truncated last line"
        rows = list(csv.reader(text.splitlines()))
        assert rows and all(len(row) == len(rows[0]) for row in rows), f"{path}: ragged rows"


def test_killed_run_resumes_to_the_clean_result(clean_digests, tmp_path):
    workdir = write_study(tmp_path / "killed", study())
    run_and_kill_at_first_track(workdir)
    killed_at = time.time_ns()
    interrupted = incomplete_outputs(workdir)
    assert interrupted, "the kill should have left jobs Snakemake knows were incomplete"

    snakemake(workdir, "--unlock")  # a SIGKILLed run cannot release its lock
    snakemake(workdir, "--cores", "2", "--rerun-incomplete")

    assert incomplete_outputs(workdir) == set()
    for output in interrupted:
        path = workdir / output
        assert path.exists() and path.stat().st_mtime_ns > killed_at, f"{output} not redone"
    assert not [p for p in result_files(workdir) if p.name.endswith(PARTIAL_SUFFIXES)]
    assert_every_csv_parses_completely(workdir)
    assert differing_files(result_digests(workdir), clean_digests) == []


def test_two_clean_runs_are_byte_identical(clean_digests, tmp_path):
    workdir = write_study(tmp_path / "again", study())
    snakemake(workdir, "--cores", "2")
    assert any("/tracks/" in key for key in clean_digests)
    assert differing_files(result_digests(workdir), clean_digests) == []
