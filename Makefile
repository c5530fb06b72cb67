# nao-lab: `make run` and `make test` each set up .venv themselves.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
LEAGUE := $(VENV)/league
LEAGUE_STAMP := $(LEAGUE)/.installed
# the two interpreters install side by side (2 cores), by uv (pinned, from the registry): it
# fetches and unpacks in parallel (about 60 s for both against pip's 139 s here) and compiles every
# module's .pyc. Keep the compiling: where PYTHONDONTWRITEBYTECODE is set (this machine, CI)
# nothing else ever writes them, and every process would compile torch afresh (the suite took
# 13 min 24 s so). uv reads no pip configuration: the machine's own wheel directory (pip's
# PIP_FIND_LINKS, where the CPU-only torch lies) is handed to it.
UV_VERSION := 0.13.15
FIND_LINKS := $(foreach d,$(PIP_FIND_LINKS),--find-links $(d))
UV_INSTALL = $(1)/bin/uv pip install --quiet --python $(1)/bin/python --compile-bytecode $(FIND_LINKS)
MAKEFLAGS += -j2

SHARED ?= ../shared
SIMSPARK := $(VENV)/simspark

.PHONY: setup run test bench fidelity simspark clean

$(STAMP): pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found; nao-lab needs Python 3.11 (set PYTHON=...)"; exit 2; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --disable-pip-version-check uv==$(UV_VERSION)
	$(call UV_INSTALL,$(VENV)) -e '.[test]'
	@touch $(STAMP)

# the league's 2026 server (rcssservermj) in its own interpreter: its MuJoCo pin is not nao-lab's
$(LEAGUE_STAMP): league/requirements.txt
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found; nao-lab needs Python 3.11 (set PYTHON=...)"; exit 2; }
	$(PYTHON) -m venv $(LEAGUE)
	$(LEAGUE)/bin/pip install --quiet --disable-pip-version-check uv==$(UV_VERSION)
	$(call UV_INSTALL,$(LEAGUE)) -r league/requirements.txt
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

# the NAO's league server, rcssserver3d 0.7.3, built from $(SHARED)/simspark (apt packages, so as root on
# Debian; about 10 min on 2 cores): what sim=simspark plays on. Not part of test: its tests skip without it.
simspark: $(SIMSPARK)/install/bin/rcssserver3d  ## build the NAO's league server into .venv/simspark (sim=simspark)

$(SIMSPARK)/install/bin/rcssserver3d:
	@test -f $(SHARED)/simspark/build.sh || { echo "error: $(SHARED)/simspark/build.sh not found (set SHARED=...)"; exit 2; }
	ROOT=$(abspath $(SIMSPARK)) bash $(SHARED)/simspark/build.sh

clean:
	rm -rf $(VENV) outputs multirun .pytest_cache
