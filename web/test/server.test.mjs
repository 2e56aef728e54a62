// The demo's static server: serves web/ with the right types, nothing outside it.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { request } from 'node:http';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { resolveRequest, startServer } from '../server.mjs';

const WEB = resolve(fileURLToPath(new URL('..', import.meta.url)));
let server;
let url;

before(async () => {
  ({ server, url } = await startServer({ port: 0 }));
});
after(() => server.close());

/** A raw request (the path is sent exactly as given, no client-side normalization). */
function raw(method, path) {
  const { hostname, port } = new URL(url);
  return new Promise((ok, fail) => {
    const req = request({ hostname, port, method, path }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => ok({ status: res.statusCode, type: res.headers['content-type'], body: Buffer.concat(chunks) }));
    });
    req.on('error', fail);
    req.end();
  });
}

test('it listens on 127.0.0.1 and prints a usable URL', () => {
  assert.match(url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
});

test('index, scripts and the wasm module are served with their types', async () => {
  const index = await raw('GET', '/');
  assert.equal(index.status, 200);
  assert.equal(index.type, 'text/html; charset=utf-8');
  assert.ok(index.body.toString().includes('<canvas id="view"'));
  const js = await raw('GET', '/main.js?v=1');
  assert.equal(js.status, 200);
  assert.equal(js.type, 'text/javascript; charset=utf-8');
  const wasm = await raw('GET', '/pkg/putar_wasm.wasm');
  assert.equal(wasm.status, 200, 'run `make wasm` first');
  assert.equal(wasm.type, 'application/wasm');
  assert.deepEqual([...wasm.body.subarray(0, 4)], [0x00, 0x61, 0x73, 0x6d]); // "\0asm"
  const head = await raw('HEAD', '/index.html');
  assert.equal(head.status, 200);
  assert.equal(head.body.length, 0);
});

test('nothing outside web/, no node_modules or dotfiles, only GET and HEAD', async () => {
  for (const path of ['/../Cargo.toml', '/%2e%2e/Cargo.toml', '/..%2fCargo.toml', '/node_modules/playwright-core/package.json',
    '/.gitignore', '/nope.html', '/%E0%A4%A', '/pkg']) {
    const res = await raw('GET', path);
    assert.equal(res.status, 404, `${path} gave ${res.status}`);
  }
  assert.equal((await raw('POST', '/')).status, 405);
  assert.equal((await raw('DELETE', '/index.html')).status, 405);
});

test('resolveRequest maps paths into the root and refuses escapes', () => {
  assert.equal(resolveRequest(WEB, '/'), resolve(WEB, 'index.html'));
  assert.equal(resolveRequest(WEB, '/pkg/putar_wasm.wasm#x'), resolve(WEB, 'pkg', 'putar_wasm.wasm'));
  assert.equal(resolveRequest(WEB, '/a/../../etc/passwd'), null);
  assert.equal(resolveRequest(WEB, '/x\0y'), null);
});

test('bad command lines and a busy port give one clear line and exit 1', async () => {
  const { spawnSync } = await import('node:child_process');
  const script = resolve(WEB, 'server.mjs');
  const busy = new URL(url).port;
  for (const [args, needle] of [
    [['--port', 'x'], '--port must be an integer in 0..65535, got "x"'],
    [['--port', '70000'], 'got "70000"'],
    [['--bogus'], 'unknown argument --bogus'],
    [['--port', busy], 'port in use'],
  ]) {
    const r = spawnSync(process.execPath, [script, ...args], { encoding: 'utf8', timeout: 10000 });
    assert.equal(r.status, 1, `${args.join(' ')}: exit ${r.status}`);
    assert.ok(r.stderr.includes(needle), `${args.join(' ')}: ${r.stderr}`);
    assert.equal(r.stderr.trim().split('\n').length, 1, r.stderr);
  }
});
