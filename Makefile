# `make`      : set up the pinned environment in .venv/ and rebuild every result (snakemake).
# `make test` : set up the same environment and run every test.
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
UV_VER  := 0.13.14
CORES   ?= all

.PHONY: all env rebuild test bench clean-env
all: rebuild

env: $(VENV)/.synced

$(VENV)/.synced: requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check uv==$(UV_VER)
	$(BIN)/uv pip sync --quiet --python $(BIN)/python requirements.lock
	$(BIN)/uv pip install --quiet --python $(BIN)/python --no-deps -e .
	touch $@

rebuild: env
	$(BIN)/snakemake --cores $(CORES)

test: env
	$(BIN)/python -m pytest -n 2 --dist loadfile -ra

bench: env
	$(BIN)/python workflow/scripts/bench.py

clean-env:
	rm -rf $(VENV)
