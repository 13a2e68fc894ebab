#!/usr/bin/env bash
# espeak-ng (Debian) for the alignment tests: they align speech it synthesizes. Installs it when
# it is missing and we are root (as tests/slurm/start.sh installs SLURM); otherwise says why not,
# and tests/test_align.py skips its speech tests. `make test` runs this first.
set -euo pipefail
if command -v espeak-ng >/dev/null; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "espeak-ng missing and not root: the speech alignment tests will be skipped" >&2
  exit 0
fi
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends espeak-ng >/dev/null
command -v espeak-ng >/dev/null
