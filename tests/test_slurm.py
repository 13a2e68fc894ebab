"""The study through a real single-node SLURM (config/profiles/slurm) gives the same bytes as a
local run. Runs only with VTU_SLURM_TEST=1 (set by .ci/run). It uses the cluster that
tests/slurm/start.sh started if `sinfo` shows an idle node, else starts one itself (as root;
start.sh installs the Debian packages when missing) and stops it afterwards."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import pytest
import yaml

from vtukit.core.config import PROJECT_DIR

from .workflow_runs import (
    differing_files,
    jobs_in_log,
    result_digests,
    snakemake,
    tiny_study,
    write_study,
)

pytestmark = [
    pytest.mark.workflow,
    pytest.mark.xdist_group("workflow"),
    pytest.mark.skipif(os.environ.get("VTU_SLURM_TEST") != "1", reason="needs VTU_SLURM_TEST=1"),
]

SLURM_SCRIPTS = PROJECT_DIR / "tests" / "slurm"
PROFILE = PROJECT_DIR / "config" / "profiles" / "slurm"
SUBMISSION = re.compile(r"has been submitted with SLURM jobid \d+ \(log: ([^)]+)\)")


def idle_node() -> bool:
    if shutil.which("sinfo") is None:
        return False
    result = subprocess.run(
        ["sinfo", "--noheader", "--states=idle", "--format=%n"], capture_output=True, text=True
    )
    return result.returncode == 0 and bool(result.stdout.strip())


@pytest.fixture(scope="module")
def cluster():
    """A SLURM cluster with an idle node for the duration of the module."""
    if idle_node():
        yield "already running"
        return
    if os.geteuid() != 0:
        pytest.fail("VTU_SLURM_TEST=1 but no SLURM node is idle and only root can start one")
    # not under pytest's basetemp: another pytest session may prune that while daemons run
    state = Path(tempfile.mkdtemp(prefix="vtu-slurm."))
    started = time.monotonic()
    try:  # stop.sh also when start.sh fails half-way: it stops whatever did start
        subprocess.run([str(SLURM_SCRIPTS / "start.sh"), str(state)], check=True, timeout=900)
        print(f"slurm setup: {time.monotonic() - started:.1f} s")
        yield state
    finally:
        subprocess.run([str(SLURM_SCRIPTS / "stop.sh"), str(state)], check=True, timeout=120)
        shutil.rmtree(state, ignore_errors=True)


def timed_run(workdir: Path, *args: str) -> tuple[float, str]:
    started = time.monotonic()
    result = snakemake(workdir, *args)
    return time.monotonic() - started, result.stdout + result.stderr


def submitted_log_paths(output: str) -> list[str]:
    """The SLURM log path of every sbatch submission the run reports."""
    return SUBMISSION.findall(output)


def test_slurm_run_matches_local_run_byte_for_byte(cluster, tmp_path):
    config = tiny_study()
    on_slurm, local = (
        write_study(tmp_path / "slurm", config),
        write_study(tmp_path / "local", config),
    )
    slurm_seconds, slurm_output = timed_run(
        on_slurm,
        "--executor",
        "slurm",
        "--profile",
        str(PROFILE),
        "--cores",
        str(os.cpu_count()),  # a group job may not ask for more CPUs than the node has
        "--max-threads",
        str(os.cpu_count()),  # nor a job (simulate_takes asks for 4)
        "--slurm-init-seconds-before-status-checks",
        "1",
        "--seconds-between-status-checks",
        "2",
        "--slurm-keep-successful-logs",
    )
    local_seconds, local_output = timed_run(local, "--cores", str(os.cpu_count()))
    print(f"tiny study: slurm {slurm_seconds:.1f} s, local {local_seconds:.1f} s")

    slurm_results, local_results = result_digests(on_slurm), result_digests(local)
    assert any(key.endswith(".csv") and "/tracks/" in key for key in local_results)
    assert differing_files(slurm_results, local_results) == []
    # grouping: the participant's setup and its batch of takes go to SLURM as group jobs
    submissions = submitted_log_paths(slurm_output)
    grouped_rules = yaml.safe_load((PROFILE / "config.yaml").read_text())["groups"]
    assert not [path for path in submissions if any(f"/rule_{r}/" in path for r in grouped_rules)]
    assert sum("/group_take_chain_" in path for path in submissions) == 1
    assert len(submissions) < len(jobs_in_log(local_output)) / 3
