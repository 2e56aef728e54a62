# The command line (crates/putar-cli) and the three.js differential test (tests/threejs/).

.PHONY: deps-threejs test-threejs

## Node and the pinned npm `three` for the differential test.
deps-threejs:
	@command -v node >/dev/null 2>&1 || (apt-get update && apt-get install -y nodejs npm)
	@command -v npm >/dev/null 2>&1 || (apt-get update && apt-get install -y npm)
	cd tests/threejs && npm ci --no-audit --no-fund

## three.js Quaternion (setFromEuler ×6 orders, setFromRotationMatrix, setFromUnitVectors,
## slerp; 10,000 cases each) against putar's three.js preset through `putar convert --json`.
test-threejs:
	$(CARGO) build -p putar-cli --bin putar --example threejs_oracle
	node tests/threejs/diff.mjs target/debug/putar target/debug/examples/threejs_oracle

DEPS_TARGETS += deps-threejs
TEST_TARGETS += test-threejs
