# Benchmarks and accuracy reports against the peers (issue 5). `make bench` runs every
# criterion benchmark of putar-benches, then regenerates docs/benchmarks.md from the results;
# `make accuracy` regenerates docs/accuracy.md.
.PHONY: bench-rust accuracy

BENCH_TARGETS += bench-rust

# glibc copies pieces below its non-temporal threshold (~120 MB here) through the cache; at
# 64 MiB every 16M row's copy reference is the same streaming copy (see report.rs).
BENCH_GLIBC_TUNABLES := glibc.cpu.x86_non_temporal_threshold=0x4000000

# Old results go first: the report reads every result under target/criterion, and a library
# measured in an earlier run (or under an older benchmark name) must not stand in for this run.
bench-rust:
	rm -rf target/criterion
	GLIBC_TUNABLES=$(BENCH_GLIBC_TUNABLES) $(CARGO) bench -p putar-benches --bench single --bench batch
	GLIBC_TUNABLES=$(BENCH_GLIBC_TUNABLES) $(CARGO) run --release -p putar-benches --bin report

accuracy:
	$(CARGO) run --release -p putar-benches --bin accuracy
