# nao-lab: `make run` and `make test` each set up .venv themselves.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
LEAGUE := $(VENV)/league
LEAGUE_STAMP := $(LEAGUE)/.installed
# the two interpreters install side by side (2 cores), then compile every module's .pyc on all
# cores (pip's own compiling runs on one): where PYTHONDONTWRITEBYTECODE is set (this machine, CI)
# nothing else ever writes them, and every process would compile torch afresh (13 min 24 s so)
PIP := pip install --quiet --no-compile --disable-pip-version-check
COMPILE := -m compileall -q -j 0
MAKEFLAGS += -j2

.PHONY: setup run test bench fidelity clean

$(STAMP): pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found; nao-lab needs Python 3.11 (set PYTHON=...)"; exit 2; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/$(PIP) -e '.[test]'
	$(BIN)/python $(COMPILE) $(VENV)/lib >/dev/null || true  # a few files (torch's 3.12-only helpers) do not compile: skipped, as pip skips them
	@touch $(STAMP)

# the league's 2026 server (rcssservermj) in its own interpreter: its MuJoCo pin is not nao-lab's
$(LEAGUE_STAMP): league/requirements.txt
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found; nao-lab needs Python 3.11 (set PYTHON=...)"; exit 2; }
	$(PYTHON) -m venv $(LEAGUE)
	$(LEAGUE)/bin/$(PIP) -r league/requirements.txt
	$(LEAGUE)/bin/python $(COMPILE) $(LEAGUE)/lib >/dev/null || true
	@touch $(LEAGUE_STAMP)

setup: $(STAMP) $(LEAGUE_STAMP)  ## create .venv (and .venv/league, the league's server) and install nao-lab with its test extras

run: $(STAMP)  ## the main job: the default get-up search, adapting the committed get-up to NAO type 3
	$(BIN)/nao-lab robot=nao3

test: $(STAMP) $(LEAGUE_STAMP)  ## the test suite, two tests at a time, the slowest first (about 10 minutes on 2 cores)
	$(BIN)/python -m pytest -q -rs -n 2 --dist worksteal

bench: $(STAMP)  ## speed benchmarks -> bench/results.json
	$(BIN)/python -m nao_lab.bench

fidelity: $(STAMP)  ## replay the league server's traces -> bench/fidelity.json
	$(BIN)/python -m nao_lab.fidelity

clean:
	rm -rf $(VENV) outputs multirun .pytest_cache
