# Two commands for a fresh machine: `make demo` and `make test`.
PY      ?= python3.11
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed
SYSPKGS := libusb-1.0-0 espeak-ng sox festival festvox-kallpc16k sphinxtrain sphinxbase-utils pocketsphinx chromium chromium-driver
PYTEST_ARGS ?=
TEST_JOBS   ?= auto   # pytest-xdist workers (one per core); test files are kept whole on one worker
# State of `make` runs stays in the checkout (config.yaml, .cache/, tasks.yaml), as the tests' does;
# an installed robot-assistant uses the user's directories instead (robot/paths.py).
export ROBOT_ASSISTANT_HOME ?= $(CURDIR)

.PHONY: demo test test-fast venv models syspkgs bench clean

demo: venv
	MPLBACKEND=Agg $(BIN)/robot-assistant demo --out out/demo

test: venv models
	MPLBACKEND=Agg $(BIN)/python -m pytest -q -n $(TEST_JOBS) --dist loadfile $(PYTEST_ARGS)

# The attribute models the tests and the demo use, trained once before the parallel test workers
# start (each would otherwise train its own copy); a no-op when they are cached.
models: venv
	MPLBACKEND=Agg $(BIN)/python -c "from robot.config import load_config; from perception.attributes import AttributeModels as M; c = load_config(); M.load_or_train(c, quick=True); M.load_or_train(c)"

test-fast: venv       # unit tests only: no pybullet scenarios, no full pipeline
	MPLBACKEND=Agg $(BIN)/python -m pytest -q -m "not slow" $(PYTEST_ARGS)

bench: venv
	MPLBACKEND=Agg $(BIN)/robot-assistant bench --out out/bench

venv: syspkgs $(STAMP)

$(STAMP): pyproject.toml
	@command -v $(PY) >/dev/null 2>&1 || { echo "error: $(PY) not found; install Python 3.11 (e.g. apt-get install python3.11-venv) or run make PY=/path/to/python3.11"; exit 2; }
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[test]'
	touch $(STAMP)

# System packages: installed with apt-get when missing and we are root; named otherwise.
syspkgs:
	@missing=""; for p in $(SYSPKGS); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then \
	    echo "installing system packages:$$missing"; \
	    apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing >/dev/null || { echo "error: apt-get could not install$$missing"; exit 2; }; \
	  else \
	    echo "error: missing system packages:$$missing (Open3D needs libusb-1.0-0; speech tests need espeak-ng and sox; speech profiles need sphinxtrain, sphinxbase-utils and pocketsphinx; the browser test needs chromium and chromium-driver)."; \
	    echo "       install them as root: sudo apt-get install$$missing"; exit 2; \
	  fi; \
	fi

clean:
	rm -rf $(VENV) out .pytest_cache
