# putar — top-level tasks. Each face adds its own targets in mk/*.mk and appends to the
# lists below, so `make test` always means every test of every face.
SHELL := /bin/bash
CARGO ?= cargo

# Filled by the fragments in mk/.
DEPS_TARGETS :=
TEST_TARGETS := test-rust
BENCH_TARGETS :=
DEMO_TARGET := demo-tour

.PHONY: all demo test bench doc lint deps test-rust demo-tour fmt accuracy

all: test

include $(sort $(wildcard mk/*.mk))

## Install what a fresh machine lacks (Rust targets, Python venv, npm packages, chromium).
deps: $(DEPS_TARGETS)

## The main job: the third-person camera demo (or the paper tour until the web demo exists).
demo: deps $(DEMO_TARGET)

demo-tour:
	$(CARGO) run --release -p putar --example tour

## Every test: Rust, Python, browser.
test: deps $(TEST_TARGETS)

test-rust:
	$(CARGO) test --workspace --all-features --release
	$(CARGO) build -p putar --no-default-features --features libm

## Benchmarks against the peers; regenerates docs/benchmarks.md.
bench: $(BENCH_TARGETS)

doc:
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --workspace --no-deps --all-features

lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets --all-features -- -D warnings

fmt:
	$(CARGO) fmt --all
