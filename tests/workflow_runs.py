"""Helpers for tests that run the real workflow in a temporary directory: start snakemake,
read the jobs it ran or plans, and fingerprint the results it wrote."""

from __future__ import annotations

import hashlib
import os
import re
import subprocess
from pathlib import Path
from typing import NamedTuple

import yaml

from vtukit.core.config import PROJECT_DIR

from .conftest import TINY, snakemake_bin

# Run bookkeeping, not results: they differ between two runs of the same study by design.
NOT_RESULTS = ("results/logs", "results/benchmarks", ".snakemake", "config.yaml")
DIRECTORY_MARKER = ".snakemake_timestamp"  # Snakemake's empty stamp in directory() outputs
JOB_HEADER = re.compile(r"^(?:local)?(?:rule|checkpoint) (\w+):$")


def snakemake_command(workdir: Path, *args: str) -> list[str]:
    return [
        snakemake_bin(),
        "-s",
        str(PROJECT_DIR / "Snakefile"),
        "--directory",
        str(workdir),
        "--configfile",
        str(workdir / "config.yaml"),
        *args,
    ]


def snakemake(
    workdir: Path, *args: str, check: bool = True, env: dict | None = None, timeout: int = 1200
) -> subprocess.CompletedProcess:
    result = subprocess.run(
        snakemake_command(workdir, *args),
        capture_output=True,
        text=True,
        timeout=timeout,
        env={**os.environ, **(env or {})},
    )
    if check and result.returncode != 0:
        raise AssertionError(f"snakemake failed:\n{result.stdout[-3000:]}\n{result.stderr[-5000:]}")
    return result


def tiny_study() -> dict:
    return yaml.safe_load(TINY.read_text())


def write_study(workdir: Path, config: dict) -> Path:
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    return workdir


class Job(NamedTuple):
    rule: str
    wildcards: frozenset
    outputs: tuple[str, ...]


def jobs_in_log(text: str) -> set[Job]:
    """Every job a run executed or a dry run plans, read from snakemake's log."""
    jobs, current = set(), None
    for line in text.splitlines() + [""]:
        header = JOB_HEADER.match(line)
        if header or not line.startswith("    "):
            if current is not None:
                jobs.add(Job(current["rule"], current["wildcards"], current["outputs"]))
            current = None
            if header:
                current = {"rule": header.group(1), "wildcards": frozenset(), "outputs": ()}
        elif current is not None:
            key, _, value = line.strip().partition(": ")
            items = tuple(item.strip() for item in value.split(",") if item.strip())
            if key == "wildcards":
                current["wildcards"] = frozenset(tuple(i.split("=", 1)) for i in items)
            elif key == "output":
                current["outputs"] = items
    return jobs


def participant_of(job: Job, participants: set[str]) -> str | None:
    """The participant whose own folders the job writes into; None for merged outputs (study-wide
    banks, leave-one-out banks named after a participant, rule all)."""
    for output in job.outputs:
        folders = set(Path(output).parts[:-1])
        if folders & participants:
            return (folders & participants).pop()
    return None


def result_files(workdir: Path) -> list[Path]:
    """Every file the workflow wrote that is a result (not a log, benchmark or marker)."""
    files = []
    for path in sorted(workdir.rglob("*")):
        relative = path.relative_to(workdir).as_posix()
        if (
            path.is_file()
            and path.name != DIRECTORY_MARKER
            and not any(relative == skip or relative.startswith(skip + "/") for skip in NOT_RESULTS)
        ):
            files.append(path)
    return files


def result_digests(workdir: Path) -> dict[str, str]:
    """sha256 of every result file, keyed by its path relative to the run directory."""
    return {
        path.relative_to(workdir).as_posix(): hashlib.sha256(path.read_bytes()).hexdigest()
        for path in result_files(workdir)
    }


def differing_files(first: dict[str, str], second: dict[str, str]) -> list[str]:
    return sorted(key for key in first.keys() | second.keys() if first.get(key) != second.get(key))
