# `make`           : set up the pinned environment in .venv/ and rebuild every result (snakemake);
#                    after an interruption it resumes (workflow/scripts/rebuild.py).
# `make test`      : every test; the pipeline is rebuilt ONCE into a scratch clone and the figure
#                    tests read that rebuild (tests/conftest.py).
# `make test-fast` : every test that does not need the rebuild.
# `make test-cluster`: the Slurm scale-out tests (tests/cluster; they skip where Slurm is absent).
# `make lab`       : JupyterLab on notebooks/ with this environment (jupytext sources open as
#                    notebooks); LAB_ARGS="--no-browser --port=8888" passes options through.
PY      ?= python3
# Python's bytecode cache on, whatever the machine sets: otherwise every process (each
# Snakemake job, each test worker) recompiles every import
unexport PYTHONDONTWRITEBYTECODE
VENV    := .venv
BIN     := $(VENV)/bin
UV_VER  := 0.13.14
CORES   ?= all
# extra Snakemake arguments for `make`, e.g. SNAKEFLAGS="--config experimental_dir=PATH"
SNAKEFLAGS ?=
# two workers that steal tests from each other as they finish (balanced; a file's module
# fixtures may then be built on both)
# every test process starts with the machine pins (dipteran.pipeline.machine: the same bytes on
# any CPU); PINNED runs a command that way
PINNED  := $(BIN)/python -m dipteran.pipeline.machine
PYTEST  := $(PINNED) $(BIN)/python -m pytest -n 2 --dist worksteal -ra

.PHONY: all env rebuild test test-fast test-cluster bench lab browser emulator slurm clean-env
all: rebuild

env: $(VENV)/.synced

$(VENV)/.synced: requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check uv==$(UV_VER)
	$(BIN)/uv pip sync --quiet --python $(BIN)/python requirements.lock
	$(BIN)/uv pip install --quiet --python $(BIN)/python --no-deps -e .
	touch $@

rebuild: env
	$(BIN)/python workflow/scripts/rebuild.py --cores $(CORES) $(SNAKEFLAGS)

# Debian's packages the tests drive for real: a browser for the report, Slurm for scale-out.
# Installed where missing and possible (root with apt-get); the tests that need them skip with
# a clear message where they cannot be had.
APT := DEBIAN_FRONTEND=noninteractive apt-get install -y -qq
browser:
	@command -v chromium >/dev/null && command -v chromedriver >/dev/null || \
	  { command -v apt-get >/dev/null && [ "$$(id -u)" = 0 ] && \
	    (apt-get update -qq && $(APT) chromium chromium-driver >/dev/null) || \
	    echo "make browser: chromium could not be installed; the browser tests will skip"; }

# qemu's user-mode emulator: the rebuild under other CPU models (tests/pipeline/test_machines.py)
emulator:
	@command -v qemu-x86_64 >/dev/null || \
	  { command -v apt-get >/dev/null && [ "$$(id -u)" = 0 ] && \
	    (apt-get update -qq && $(APT) qemu-user >/dev/null) || \
	    echo "make emulator: qemu-user could not be installed; the emulated-CPU tests will skip"; }

slurm:
	@command -v slurmctld >/dev/null && command -v munged >/dev/null || \
	  { command -v apt-get >/dev/null && [ "$$(id -u)" = 0 ] && \
	    (apt-get update -qq && $(APT) slurm-wlm munge >/dev/null) || \
	    echo "make slurm: Slurm could not be installed; the cluster tests will skip"; }

test: env browser emulator
	$(PYTEST) -m "not cluster"

test-fast: env
	$(PYTEST) -m "not rebuild and not cluster"

test-cluster: env slurm
	$(PYTEST) -m cluster

LAB_SETTINGS := $(VENV)/share/jupyter/lab/settings
lab: env
	mkdir -p $(LAB_SETTINGS) && cp config/jupyterlab-overrides.json $(LAB_SETTINGS)/overrides.json
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (dipteran .venv)" >/dev/null
	$(BIN)/jupyter lab --ServerApp.root_dir=notebooks $$([ "$$(id -u)" = 0 ] && echo --allow-root) $(LAB_ARGS)

bench: env
	$(PINNED) $(BIN)/python workflow/scripts/bench.py

clean-env:
	rm -rf $(VENV)
