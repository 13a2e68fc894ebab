"""Participants come and go: adding one plans only its chain (plus merged outputs), removing one
leaves the others' results alone. Tiny study cut to one take per participant for speed."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from .workflow_runs import (
    Job,
    jobs_in_log,
    participant_of,
    result_files,
    snakemake,
    tiny_study,
    write_study,
)

pytestmark = [pytest.mark.workflow, pytest.mark.xdist_group("workflow")]

FIRST, SECOND = "T01", "T02"


def study(*participants: str) -> dict:
    config = tiny_study()
    config["takes"] = ["w_map_1"]
    config["participants"] = {p: {} for p in participants}
    return config


def as_participant(job: Job, participant: str) -> tuple[str, frozenset]:
    """The job's rule and wildcards with the participant swapped for another."""
    swapped = ((k, participant if k == "participant" else v) for k, v in job.wildcards)
    return job.rule, frozenset(swapped)


def owner(job: Job) -> str | None:
    return participant_of(job, {FIRST, SECOND})


@pytest.fixture(scope="module")
def first_run(tmp_path_factory) -> tuple[Path, set[Job]]:
    """The study with its first participant, run for real; and the jobs that run executed."""
    workdir = write_study(tmp_path_factory.mktemp("incremental"), study(FIRST))
    result = snakemake(workdir, "--cores", "2")
    jobs = jobs_in_log(result.stdout + result.stderr)
    assert any(owner(job) == FIRST for job in jobs)
    return workdir, jobs


def test_adding_a_participant_plans_only_its_chain_and_merged_outputs(first_run):
    workdir, first_jobs = first_run
    write_study(workdir, study(FIRST, SECOND))
    dry_run = snakemake(workdir, "--cores", "2", "-n")
    planned = jobs_in_log(dry_run.stdout + dry_run.stderr)
    write_study(workdir, study(FIRST))

    assert not [job for job in planned if owner(job) == FIRST]
    expected = {as_participant(job, SECOND) for job in first_jobs if owner(job)}
    assert {(job.rule, job.wildcards) for job in planned if owner(job) == SECOND} == expected
    # the rest merge across participants (rule all, the study's banks); none of them is a rule
    # that writes a participant's own results
    per_participant_rules = {job.rule for job in first_jobs if owner(job)}
    assert not {job.rule for job in planned if owner(job) is None} & per_participant_rules


def test_removing_a_participant_leaves_the_others_results_untouched(first_run, tmp_path):
    workdir = tmp_path / "study"
    shutil.copytree(first_run[0], workdir)  # copy2 keeps mtimes, so Snakemake sees no change
    snakemake(write_study(workdir, study(FIRST, SECOND)), "--cores", "2")
    kept = participant_files(workdir, SECOND)
    before = {path: (path.stat().st_mtime_ns, path.read_bytes()) for path in kept}
    assert kept

    result = snakemake(write_study(workdir, study(SECOND)), "--cores", "2")
    assert not [job for job in jobs_in_log(result.stdout + result.stderr) if owner(job)]
    after = {path: (path.stat().st_mtime_ns, path.read_bytes()) for path in kept}
    assert after == before
    assert participant_files(workdir, FIRST), "removing a participant must not delete its results"


def participant_files(workdir: Path, participant: str) -> list[Path]:
    return [path for path in result_files(workdir) if participant in path.parts]
