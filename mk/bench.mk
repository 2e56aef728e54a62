# Benchmarks and accuracy reports against the peers (issue 5). `make bench` runs every
# criterion benchmark of putar-benches, then regenerates docs/benchmarks.md from the results;
# `make accuracy` regenerates docs/accuracy.md.
.PHONY: bench-rust accuracy

BENCH_TARGETS += bench-rust

bench-rust:
	$(CARGO) bench -p putar-benches --bench single --bench batch
	$(CARGO) run --release -p putar-benches --bin report

accuracy:
	$(CARGO) run --release -p putar-benches --bin accuracy
