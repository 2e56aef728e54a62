# The browser face: putar compiled to WebAssembly (crates/putar-wasm) and the third-person
# camera demo page (web/), tested in Debian's headless Chromium with Playwright.

WASM_TARGET := wasm32-unknown-unknown
WASM_OUT := target/$(WASM_TARGET)/release/putar_wasm.wasm
WEB_PORT ?= 8080

.PHONY: deps-web wasm demo-web test-web web-screenshot

DEPS_TARGETS += deps-web
TEST_TARGETS += test-web
DEMO_TARGET := demo-web

## Rust wasm target, Chromium (only if missing) and the page's npm packages.
deps-web:
	rustup target add $(WASM_TARGET)
	@if ! command -v chromium >/dev/null 2>&1 && [ ! -x /usr/bin/chromium ]; then \
		SUDO=$$( [ "$$(id -u)" -eq 0 ] || echo sudo ); \
		$$SUDO apt-get update && $$SUDO apt-get install -y chromium; \
	fi
	cd web && npm ci --no-audit --no-fund

## Build putar for the browser and put the module where the page loads it (web/pkg/).
wasm:
	$(CARGO) build --release -p putar-wasm --target $(WASM_TARGET)
	mkdir -p web/pkg
	cp $(WASM_OUT) web/pkg/putar_wasm.wasm

## Build and serve the demo on 127.0.0.1 (prints the URL; WEB_PORT=0 picks a free port).
demo-web: wasm
	node web/server.mjs --port $(WEB_PORT)

## Browser test: page, wasm, input, rendering, native replay comparison, screenshot.
test-web: wasm
	$(CARGO) build --release -p putar-wasm --example replay
	cd web && node --test test/*.test.mjs

## Refresh the README's screenshot (docs/demo.png) from the browser test's capture.
web-screenshot: test-web
	mkdir -p docs
	cp target/web/screenshot.png docs/demo.png
