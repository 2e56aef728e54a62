// The wasm module on its own (no browser): instantiated in Node, driven through its exports
// with a script, compared with the native `replay` of the same script.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
const TARGET = process.env.CARGO_TARGET_DIR ? resolve(process.env.CARGO_TARGET_DIR) : join(ROOT, 'target');
const REPLAY = process.env.PUTAR_REPLAY ?? join(TARGET, 'release', 'examples', 'replay');
const WASM = join(ROOT, 'web', 'pkg', 'putar_wasm.wasm');

async function instantiate() {
  assert.ok(existsSync(WASM), `${WASM} missing: run \`make wasm\``);
  const { instance } = await WebAssembly.instantiate(readFileSync(WASM), {});
  return instance.exports;
}

/** Runs a replay script through the wasm exports (what the page's input handlers call). */
function runInWasm(w, script) {
  w.putar_demo_reset();
  for (const raw of script.split('\n')) {
    const [cmd, ...a] = raw.trim().split(/\s+/);
    const n = a.map(Number);
    if (cmd === 'drag') w.putar_demo_drag(n[0], n[1]);
    else if (cmd === 'zoom') w.putar_demo_zoom(n[0]);
    else if (cmd === 'move') w.putar_demo_set_move(n[0], n[1]);
    else if (cmd === 'euler') w.putar_demo_set_euler_mode(n[0]);
    else if (cmd === 'lookat') w.putar_demo_look_at_marker();
    else if (cmd === 'viewport') assert.equal(w.putar_demo_set_viewport(n[0], n[1]), 1);
    else if (cmd === 'step') for (let i = 0; i < n[1]; i++) w.putar_demo_step(n[0]);
    else if (cmd) throw new Error(`unknown command ${cmd}`);
  }
  const f = new Float32Array(w.memory.buffer, w.putar_demo_frame(), w.putar_demo_frame_len());
  return { quat: Array.from(f.subarray(48, 52)), position: Array.from(f.subarray(52, 55)), character: Array.from(f.subarray(55, 58)) };
}

const maxAbsDiff = (a, b) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));

test('the module needs no imports and exports the demo API', async () => {
  const mod = new WebAssembly.Module(readFileSync(WASM));
  assert.deepEqual(WebAssembly.Module.imports(mod), []);
  const names = WebAssembly.Module.exports(mod).map((e) => e.name);
  for (const n of ['memory', 'putar_demo_step', 'putar_demo_drag', 'putar_demo_frame', 'putar_demo_path', 'putar_demo_text']) {
    assert.ok(names.includes(n), `missing export ${n}`);
  }
});

test('wasm and native putar agree on long scripts within 1e-5', async (t) => {
  const w = await instantiate();
  assert.ok(existsSync(REPLAY), `${REPLAY} missing`);
  // Deterministic pseudo-random scripts: drags, walking, zoom, look-at, mode switches, and
  // frame times from 2 ms to 50 ms.
  let seed = 12345;
  const rnd = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
  let worst = 0;
  for (let k = 0; k < 5; k++) {
    const lines = ['viewport 1280 720'];
    for (let i = 0; i < 40; i++) {
      const r = rnd();
      if (r < 0.35) lines.push(`drag ${Math.round(rnd() * 600 - 300)} ${Math.round(rnd() * 300 - 150)}`);
      else if (r < 0.5) lines.push(`move ${Math.round(rnd() * 2 - 1)} ${Math.round(rnd() * 2 - 1)}`);
      else if (r < 0.6) lines.push(`zoom ${Math.round(rnd() * 400 - 200)}`);
      else if (r < 0.68) lines.push('lookat');
      else if (r < 0.76) lines.push(`euler ${rnd() < 0.5 ? 1 : 0}`);
      lines.push(`step ${(0.002 + rnd() * 0.048).toFixed(4)} ${1 + Math.floor(rnd() * 20)}`);
    }
    const script = lines.join('\n');
    const web = runInWasm(w, script);
    const native = JSON.parse(execFileSync(REPLAY, ['-'], { input: script, encoding: 'utf8' }));
    const d = maxAbsDiff(web.quat, native.quat);
    worst = Math.max(worst, d);
    assert.ok(d <= 1e-5, `script ${k}: quaternion differs by ${d}`);
    assert.ok(maxAbsDiff(web.character, native.character) <= 1e-4);
    assert.ok(maxAbsDiff(web.position, native.position) <= 1e-4);
  }
  t.diagnostic(`max |wasm − native| over the quaternion components: ${worst.toExponential(2)}`);
});
