# glfixed: `make demo` renders the textbook examples to out/, `make test` runs the tests.
# Each target sets itself up on a fresh machine: system packages (as root, via apt),
# then a virtual environment in .venv with the package and its test extras.

PYTHON_BASE ?= python3
VENV        := .venv
PYTHON      := $(VENV)/bin/python
STAMP       := $(VENV)/.glfixed-installed
# Mesa EGL + software renderer (the default backend), OSMesa (optional backend),
# Xvfb (window tests) and libXtst (their pointer), the system GLU/freeglut (oracles for
# glfixed.glu/glut shapes and GLUT programs)
APT_PACKAGES := libegl1 libegl-mesa0 libgl1-mesa-dri libosmesa6 xvfb libxtst6 libglu1-mesa libglut3.12

# the oracles `make test` must find (tests/oracles.py): a missing one fails the run
GLFIXED_REQUIRE ?= all
OLDEST_VENV := .venv-oldest
# the oldest releases lack the lab panel's imgui oracle (moderngl-window 2.4.2 has no
# imgui-bundle integration, and the 3.0 that has it needs Pillow 10): every other oracle is required
OLDEST_REQUIRE ?= egl,osmesa,cpu,legacy,glu,glut,xvfb,window,xtest

# make fuzz: the open-ended state fuzzer (tests/fuzz); FUZZ_SEED replays a batch it printed
FUZZ_SECONDS ?= 600
FUZZ_EXAMPLES ?= 300
FUZZ_SEED ?=

.PHONY: setup system-deps demo test test-oldest bench clean fuzz stress

setup: system-deps $(STAMP)

system-deps:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing system packages:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null; \
	  else \
	    echo "missing system packages:$$missing"; \
	    echo "install them with: sudo apt-get install$$missing"; \
	  fi; \
	fi

$(STAMP): pyproject.toml
	$(PYTHON_BASE) -m venv $(VENV)
	$(PYTHON) -m pip install -q --upgrade pip
	$(PYTHON) -m pip install -q -e ".[test]"
	touch $(STAMP)

demo: setup
	@mkdir -p out
	@for example in examples/ex*.py examples/bump_map.py examples/environment_map.py \
	    examples/cube_environment_map.py examples/accum_antialias.py examples/depth_of_field.py; do \
	  [ -f $$example ] || continue; \
	  echo "rendering $$example"; \
	  GLFIXED_GLUT=headless GLFIXED_GLUT_OUT=out $(PYTHON) $$example || exit 1; \
	done
	@# the lighting lab's screenshots (out/lab_panel.png, out/lab_inspector.png) need a window
	@if [ -n "$$DISPLAY" ]; then \
	  $(PYTHON) examples/lab_screenshots.py --out out || exit 1; \
	elif command -v xvfb-run >/dev/null; then \
	  xvfb-run -a -s "-screen 0 1280x1024x24" $(PYTHON) examples/lab_screenshots.py --out out || exit 1; \
	else \
	  echo "skipping the lab screenshots (out/lab_*.png): no DISPLAY and no Xvfb (apt-get install xvfb)"; \
	fi
	@ls out/*.png

test: setup
	GLFIXED_REQUIRE=$(GLFIXED_REQUIRE) $(PYTHON) -m pytest -q

# the suite on the oldest releases pyproject.toml allows, in a venv of its own
test-oldest: system-deps
	$(PYTHON_BASE) -m venv $(OLDEST_VENV)
	$(OLDEST_VENV)/bin/python -m pip install -q --upgrade pip
	$(OLDEST_VENV)/bin/python -m pip install -q -e ".[test]" -c constraints/oldest.txt
	GLFIXED_REQUIRE=$(OLDEST_REQUIRE) $(OLDEST_VENV)/bin/python -m pytest -q -p no:cacheprovider

bench: setup
	$(PYTHON) -m glfixed.cli.bench
	$(PYTHON) -m glfixed.cli.bench_alone
	$(PYTHON) -m glfixed.cli.bench_render
	$(PYTHON) -m glfixed.cli.bench_viewer

# glfixed against Mesa, call by call, until FUZZ_SECONDS have passed; mismatches go to out/fuzz/
fuzz: setup
	PYTHONPATH=tests $(PYTHON) -m fuzz --seconds $(FUZZ_SECONDS) --examples $(FUZZ_EXAMPLES) \
	  $(if $(FUZZ_SEED),--seed $(FUZZ_SEED)) --out out/fuzz

# the long runs behind the stress tests (1,000 context cycles per backend, the crash fuzz at length)
stress: setup
	GLFIXED_STRESS=full GLFIXED_REQUIRE=$(GLFIXED_REQUIRE) $(PYTHON) -m pytest -q tests/test_stress.py tests/test_bad_input.py

clean:
	rm -rf out build dist *.egg-info .pytest_cache
