// The page does no rotation math: its scripts contain no trigonometry or square roots (every
// angle, quaternion and matrix comes from the wasm module).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const WEB = resolve(fileURLToPath(new URL('..', import.meta.url)));

test('the page scripts contain no trigonometry, square roots, exp or log', () => {
  const scripts = readdirSync(WEB).filter((f) => f.endsWith('.js'));
  assert.deepEqual(scripts.sort(), ['main.js', 'render.js']);
  const forbidden = /Math\.(sin|cos|tan|asin|acos|atan2?|sqrt|hypot|exp|log|pow)\b/;
  for (const f of scripts) {
    const lines = readFileSync(join(WEB, f), 'utf8').split('\n');
    lines.forEach((line, i) => {
      assert.ok(!forbidden.test(line), `${f}:${i + 1} does math the module should do: ${line.trim()}`);
    });
  }
});
