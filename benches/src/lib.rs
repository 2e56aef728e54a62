//! Benchmarks and accuracy reports of putar against peer libraries (being built: see issue 5).
