# transom-sph: `make study` runs the whole study (quick config) with figures and report;
# `make test` runs the test suite. Both create the virtual environment on first use.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
CORES ?= 2
CONFIG ?= config/config.yaml

.PHONY: study report verification test test-all test-slurm test-slurm-timelimit bench clean-results

$(BIN)/sphcore: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[dev]'
	touch $@

study: $(BIN)/sphcore
	$(BIN)/snakemake --profile workflow/profiles/default --cores $(CORES) --configfile $(CONFIG)
	$(BIN)/snakemake --profile workflow/profiles/default --cores $(CORES) --configfile $(CONFIG) \
		--report results/report.html

report: $(BIN)/sphcore
	$(BIN)/snakemake --profile workflow/profiles/default --cores $(CORES) --configfile $(CONFIG) \
		--report results/report.html

verification: $(BIN)/sphcore
	$(BIN)/snakemake --profile workflow/profiles/default --cores $(CORES) verification

test: $(BIN)/sphcore
	$(BIN)/pytest -q -m "not slow"

test-all: $(BIN)/sphcore
	$(BIN)/pytest -q

# the smoke study on a one-node SLURM cluster started here (root; installs slurm and munge
# from Debian if missing), compared bitwise with a local run; tests/slurm/run.sh
test-slurm: $(BIN)/sphcore
	tests/slurm/run.sh smoke_slurm.py

# the same cluster: SLURM's own --signal=TERM@300 stops one quick-study case (~6 min)
test-slurm-timelimit: $(BIN)/sphcore
	tests/slurm/run.sh time_limit.py

bench: $(BIN)/sphcore
	$(BIN)/sphcore bench
