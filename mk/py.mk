# Python face: crates/putar-py (PyO3 + maturin + numpy), installed into ./.venv.
PY_VENV := .venv
PY := $(PY_VENV)/bin/python
PY_TARGET_DIR := $(CURDIR)/crates/putar-py/target

.PHONY: deps-py py-build test-py bench-py

## Create the virtualenv with the build and test tools, then build putar into it.
deps-py:
	@command -v python3 >/dev/null || (apt-get update && apt-get install -y python3 python3-venv python3-pip)
	@python3 -c 'import venv, ensurepip' 2>/dev/null || (apt-get update && apt-get install -y python3-venv)
	test -x $(PY) || python3 -m venv $(PY_VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q maturin numpy scipy pytest numpy-quaternion
	$(MAKE) py-build

## (Re)build the extension in release mode and install it into the venv.
py-build:
	cd crates/putar-py && CARGO_TARGET_DIR=$(PY_TARGET_DIR) VIRTUAL_ENV=$(CURDIR)/$(PY_VENV) \
		PATH=$(CURDIR)/$(PY_VENV)/bin:$$PATH maturin develop --release -q

## pytest on crates/putar-py/tests, then scipy's own test files against putar.
test-py: py-build
	$(PY) -m pytest -q -p no:cacheprovider crates/putar-py/tests
	$(PY) crates/putar-py/tests/run_scipy_suite.py

## putar vs scipy vs numpy-quaternion; writes docs/python-benchmarks.md.
bench-py: py-build
	$(PY) crates/putar-py/bench/bench.py docs/python-benchmarks.md

DEPS_TARGETS += deps-py
TEST_TARGETS += test-py
BENCH_TARGETS += bench-py
