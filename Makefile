# habi-zoo: `make demo` and `make test` set everything up on a fresh machine.
VENV      ?= .venv
PY        := $(VENV)/bin/python
STAMP     := $(VENV)/.installed
SYSTEM_PACKAGES := libegl1 libgl1-mesa-dri
export MUJOCO_GL ?= egl
export OMP_NUM_THREADS ?= 1

.PHONY: install system-deps test lint demo notebooks clean

install: system-deps $(STAMP)

# Debian packages for headless MuJoCo rendering (EGL), installed only when missing.
system-deps:
	@if ! dpkg -s $(SYSTEM_PACKAGES) >/dev/null 2>&1; then \
		SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
		echo "installing $(SYSTEM_PACKAGES)"; \
		$$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $(SYSTEM_PACKAGES); \
	fi

# Re-runs only when pyproject.toml changes; torch==2.13.0 is pinned so pip takes the CPU build.
$(STAMP): pyproject.toml
	@test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e ".[dev,ray]"
	@touch $(STAMP)

test: install
	$(PY) -m pytest

# Re-execute the notebooks in place, saving their outputs and notebooks/figures/.
notebooks: install
	$(PY) notebooks/run.py

lint: install
	$(PY) -m ruff check habi_zoo tests benchmarks notebooks
	$(PY) -m ruff format --check habi_zoo tests benchmarks notebooks
	$(PY) -m mypy
	$(VENV)/bin/lint-imports

# The main job on the bundled checkpoints: the habit beside its diffusion teacher, same episodes.
DEMO_EPISODES ?= 10
demo: install
	$(VENV)/bin/habi-zoo eval hi-maze2d-umaze dv-maze2d-umaze --episodes $(DEMO_EPISODES) \
		--n-envs $(DEMO_EPISODES) --json demo-eval.json --no-progress

clean:
	rm -rf $(VENV) demo-eval.json .pytest_cache .mypy_cache .ruff_cache
