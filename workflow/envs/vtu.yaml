# The one software environment every rule runs in (the project's pinned Python packages).
# `make` builds it as .venv; with --software-deployment-method conda, Snakemake builds this.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../requirements.txt
      - -e ../..
