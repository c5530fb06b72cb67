# nao-lab: `make run` and `make test` each set up .venv themselves.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
LEAGUE := $(VENV)/league
LEAGUE_STAMP := $(LEAGUE)/.installed
# the two interpreters install side by side (2 cores). pip compiles every module's .pyc as it
# installs: keep it, where PYTHONDONTWRITEBYTECODE is set (this machine, CI) nothing else ever
# writes them, and every process would compile torch afresh (the suite took 13 min 24 s so;
# compileall -j 0 after pip --no-compile took 37 s longer than pip's own)
PIP := pip install --quiet --disable-pip-version-check
MAKEFLAGS += -j2

.PHONY: setup run test bench fidelity clean

$(STAMP): pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found; nao-lab needs Python 3.11 (set PYTHON=...)"; exit 2; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/$(PIP) -e '.[test]'
	@touch $(STAMP)

# the league's 2026 server (rcssservermj) in its own interpreter: its MuJoCo pin is not nao-lab's
$(LEAGUE_STAMP): league/requirements.txt
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found; nao-lab needs Python 3.11 (set PYTHON=...)"; exit 2; }
	$(PYTHON) -m venv $(LEAGUE)
	$(LEAGUE)/bin/$(PIP) -r league/requirements.txt
	@touch $(LEAGUE_STAMP)

setup: $(STAMP) $(LEAGUE_STAMP)  ## create .venv (and .venv/league, the league's server) and install nao-lab with its test extras

run: $(STAMP)  ## the main job: the default get-up search, adapting the committed get-up to NAO type 3
	$(BIN)/nao-lab robot=nao3

test: $(STAMP) $(LEAGUE_STAMP)  ## the test suite, two tests at a time (about 12 minutes on 2 cores, set-up included)
	$(BIN)/python -m pytest -q -rs -n 2

bench: $(STAMP)  ## speed benchmarks -> bench/results.json
	$(BIN)/python -m nao_lab.bench

fidelity: $(STAMP)  ## replay the league server's traces -> bench/fidelity.json
	$(BIN)/python -m nao_lab.fidelity

clean:
	rm -rf $(VENV) outputs multirun .pytest_cache
