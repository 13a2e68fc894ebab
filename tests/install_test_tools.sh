#!/usr/bin/env bash
# Debian tools some tests drive for real: espeak-ng (the alignment tests align speech it
# synthesizes) and chromium (the HTML report is opened headless, as a person would). Installs
# what is missing when we are root (as tests/slurm/start.sh installs SLURM); otherwise says why
# not, and those tests skip with the reason. `make test` runs this first.
set -euo pipefail
missing=()
command -v espeak-ng >/dev/null || missing+=(espeak-ng)
command -v chromium >/dev/null || missing+=(chromium)
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "not root, cannot install ${missing[*]}: the tests that need them will be skipped" >&2
  exit 0
fi
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
for tool in "${missing[@]}"; do
  command -v "$tool" >/dev/null
done
