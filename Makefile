# `make`           : set up the pinned environment in .venv/ and rebuild every result (snakemake);
#                    after an interruption it resumes (workflow/scripts/rebuild.py).
# `make test`      : every test; the pipeline is rebuilt ONCE into a scratch clone and the figure
#                    tests read that rebuild (tests/conftest.py).
# `make test-fast` : every test that does not need the rebuild.
# `make test-cluster`: the Slurm scale-out tests (tests/cluster; they skip where Slurm is absent).
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
UV_VER  := 0.13.14
CORES   ?= all
PYTEST  := $(BIN)/python -m pytest -n 2 --dist loadfile -ra

.PHONY: all env rebuild test test-fast test-cluster bench clean-env
all: rebuild

env: $(VENV)/.synced

$(VENV)/.synced: requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check uv==$(UV_VER)
	$(BIN)/uv pip sync --quiet --python $(BIN)/python requirements.lock
	$(BIN)/uv pip install --quiet --python $(BIN)/python --no-deps -e .
	touch $@

rebuild: env
	$(BIN)/python workflow/scripts/rebuild.py --cores $(CORES)

test: env
	$(PYTEST) -m "not cluster"

test-fast: env
	$(PYTEST) -m "not rebuild and not cluster"

test-cluster: env
	$(PYTEST) -m cluster

bench: env
	$(BIN)/python workflow/scripts/bench.py

clean-env:
	rm -rf $(VENV)
