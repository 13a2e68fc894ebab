"""Helpers for tests that run the real workflow in a temporary directory: start snakemake,
read the jobs it ran or plans, and fingerprint the results it wrote."""

from __future__ import annotations

import hashlib
import os
import re
import subprocess
from pathlib import Path

import yaml

from vtukit.config import PROJECT_DIR

from .conftest import TINY, snakemake_bin

# Run bookkeeping, not results: they differ between two runs of the same study by design.
NOT_RESULTS = ("results/logs", "results/benchmarks", ".snakemake", "config.yaml")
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


def jobs_in_log(text: str) -> set[tuple[str, frozenset]]:
    """(rule, wildcards) of every job a run executed or a dry run plans, from snakemake's log."""
    jobs, rule, wildcards = set(), None, frozenset()
    for line in text.splitlines() + [""]:
        header = JOB_HEADER.match(line)
        if header or not line.startswith("    "):
            if rule is not None:
                jobs.add((rule, wildcards))
            rule, wildcards = (header.group(1), frozenset()) if header else (None, frozenset())
        elif rule is not None and line.strip().startswith("wildcards:"):
            pairs = line.split(":", 1)[1].split(",")
            wildcards = frozenset(tuple(p.strip().split("=", 1)) for p in pairs if p.strip())
    return jobs


def participant_of(job: tuple[str, frozenset]) -> str | None:
    return dict(job[1]).get("participant")


def result_files(workdir: Path) -> list[Path]:
    """Every file the workflow wrote that is a result (not a log, benchmark or marker)."""
    files = []
    for path in sorted(workdir.rglob("*")):
        relative = path.relative_to(workdir).as_posix()
        if path.is_file() and not any(
            relative == skip or relative.startswith(skip + "/") for skip in NOT_RESULTS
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
