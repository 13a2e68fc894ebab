# The two commands a new user runs: `make demo` and `make test`. Both bootstrap .venv.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
EXTRAS := $(VENV)/.installed-extras
CORES ?= 2

.PHONY: demo report test test-slurm lint format clean dryrun

$(STAMP): requirements.txt requirements-dev.txt requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt -r requirements-dev.txt -c requirements.lock
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $(STAMP)

# The optional exports (vtu blender, vtu usd): the tests need them, the demo does not.
$(EXTRAS): $(STAMP) requirements-extras.txt
	$(BIN)/python -m pip install --quiet --no-deps -r requirements-extras.txt
	touch $(EXTRAS)

demo: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --configfile config/config.yaml
	$(MAKE) --no-print-directory report

# The self-contained HTML report of the last run (plots, tables, captions): open it in a browser.
report: $(STAMP)
	$(BIN)/snakemake --cores 1 --configfile config/config.yaml --report results/report.html
	@echo "report: $(CURDIR)/results/report.html (summary table: results/reports/summary.md)"
	@$(BIN)/vtu summary

dryrun: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --configfile config/config.yaml -n

test: $(STAMP) $(EXTRAS)
	tests/install_test_tools.sh
	PATH=$(CURDIR)/$(BIN):$$PATH $(BIN)/python -m pytest -n $(CORES) --dist loadgroup -q

# The demo's tiny twin through a real single-node SLURM (root: installs slurmctld, slurmd, munge
# from Debian, starts them, runs tests/test_slurm.py, stops them), compared byte for byte.
test-slurm: $(STAMP)
	PATH=$(CURDIR)/$(BIN):$$PATH tests/slurm/run.sh

lint: $(STAMP)
	$(BIN)/ruff check vtukit scripts tests bench
	$(BIN)/ruff format --check vtukit scripts tests bench
	$(BIN)/snakefmt --check Snakefile workflow/rules
	$(BIN)/snakemake --lint
	$(BIN)/lint-imports

format: $(STAMP)
	$(BIN)/ruff format vtukit scripts tests bench
	$(BIN)/ruff check --fix vtukit scripts tests bench
	$(BIN)/snakefmt Snakefile workflow/rules

clean:
	rm -rf results .snakemake
