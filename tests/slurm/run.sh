#!/usr/bin/env bash
# Self-contained SLURM check: start a single-node cluster, run tests/test_slurm.py against it,
# stop every daemon it started (also when the test fails). Needs root. Extra args go to pytest.
# Usage: tests/slurm/run.sh [-x ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
state=$(mktemp -d /tmp/vtu-slurm.XXXXXX)
trap 'tests/slurm/stop.sh "$state"' EXIT
started=$SECONDS
tests/slurm/start.sh "$state"
echo "slurm: setup took $((SECONDS - started)) s"
VTU_SLURM_TEST=1 .venv/bin/python -m pytest tests/test_slurm.py -q -rA "$@"
