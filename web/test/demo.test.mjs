// Browser tests of the putar camera demo: Debian's Chromium (headless, software WebGL) driven
// by playwright-core against the page served by web/server.mjs.
//
// Run with `make test-web` (builds the wasm module and the native `replay` example first).
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../server.mjs';
import { launch, openDemo } from './browser.mjs';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
const TARGET = process.env.CARGO_TARGET_DIR ? resolve(process.env.CARGO_TARGET_DIR) : join(ROOT, 'target');
const REPLAY = process.env.PUTAR_REPLAY ?? join(TARGET, 'release', 'examples', 'replay');
const SHOT_DIR = join(TARGET, 'web');

// Where drags start: on the canvas, clear of the panel in the top-left corner.
const DRAG_ORIGIN = [900, 480];

let server;
let url;
let browser;
let page;
let errors;

before(async () => {
  assert.ok(existsSync(join(ROOT, 'web', 'pkg', 'putar_wasm.wasm')), 'web/pkg/putar_wasm.wasm missing: run `make wasm`');
  ({ server, url } = await startServer({ port: 0 }));
  browser = await launch();
  ({ page, errors } = await openDemo(browser.context, url));
  await page.evaluate(() => window.__putarTest.pause());
});

after(async () => {
  await browser?.close();
  server?.close();
});

const hook = (fn, arg) => page.evaluate(fn, arg);
const reset = () => hook(() => window.__putarTest.reset());
const step = (dt, n) => hook(([d, k]) => window.__putarTest.step(d, k), [dt, n]);
const pixels = () => hook(() => window.__putarTest.pixels());

/**
 * Rotation angle between two unit quaternions given as [x, y, z, w] (q and −q are equal):
 * 4·atan2(|a − b|, |a + b|) with b put on a's hemisphere (the 4-D angle between a and b is
 * half the rotation angle, and atan2 of the chords gives half of that), accurate when tiny.
 */
function angleBetween(a, b) {
  const s = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  const diff = Math.hypot(...a.map((v, i) => v - s * b[i]));
  const sum = Math.hypot(...a.map((v, i) => v + s * b[i]));
  return 4 * Math.atan2(diff, sum);
}

const maxAbsDiff = (a, b) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));

/** Fraction of the sampled pixels whose colour changed by more than a little. */
function changedFraction(p, q) {
  let changed = 0;
  for (let i = 0; i < p.samples.length; i += 3) {
    const d = Math.abs(p.samples[i] - q.samples[i]) + Math.abs(p.samples[i + 1] - q.samples[i + 1])
      + Math.abs(p.samples[i + 2] - q.samples[i + 2]);
    if (d > 24) changed++;
  }
  return changed / (p.samples.length / 3);
}

/** A real mouse drag on the canvas by (dx, dy) pixels. */
async function drag(dx, dy) {
  const [x, y] = DRAG_ORIGIN;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 7 });
  await page.mouse.up();
}

/**
 * Performs an input script in the page with real input events (drag, wheel, keys, clicks on
 * the button and checkbox) and the hook's deterministic `step`; the same text is what the
 * native `replay` example reads.
 */
async function perform(script) {
  const held = new Map([['1 0', ['KeyW']], ['-1 0', ['KeyS']], ['0 1', ['KeyD']], ['0 -1', ['KeyA']],
    ['1 1', ['KeyW', 'KeyD']], ['1 -1', ['ArrowUp', 'ArrowLeft']], ['0 0', []]]);
  let down = [];
  for (const raw of script.split('\n')) {
    const [cmd, ...args] = raw.split('#')[0].trim().split(/\s+/);
    if (!cmd) continue;
    if (cmd === 'drag') await drag(Number(args[0]), Number(args[1]));
    else if (cmd === 'zoom') {
      const before = (await hook(() => window.__putarTest.state())).distance;
      await page.mouse.move(...DRAG_ORIGIN);
      await page.mouse.wheel(0, Number(args[0]));
      // Wheel events are delivered asynchronously; wait until the page has seen this one
      // (the scripts only zoom by amounts that change the distance).
      await page.waitForFunction((d) => window.__putarTest.state().distance !== d, before, { timeout: 10000 });
    } else if (cmd === 'move') {
      const keys = held.get(args.join(' '));
      assert.ok(keys, `no key combination for move ${args.join(' ')}`);
      for (const k of down) await page.keyboard.up(k);
      for (const k of keys) await page.keyboard.down(k);
      down = keys;
    } else if (cmd === 'euler') {
      const box = page.locator('#euler');
      if ((await box.isChecked()) !== (args[0] === '1')) await box.click();
    } else if (cmd === 'lookat') await page.locator('#lookat').click();
    else if (cmd === 'step') await step(Number(args[0]), Number(args[1]));
    else if (cmd === 'viewport') continue; // the canvas size is the browser's; it only affects drawing
    else throw new Error(`unknown script command ${cmd}`);
  }
  for (const k of down) await page.keyboard.up(k);
  return hook(() => window.__putarTest.state());
}

function replayNatively(script) {
  assert.ok(existsSync(REPLAY), `${REPLAY} missing: run \`cargo build --release -p putar-wasm --example replay\``);
  const out = execFileSync(REPLAY, ['-'], { input: script, encoding: 'utf8' });
  return JSON.parse(out);
}

describe('putar camera demo in Chromium', () => {
  test('the page loads, renders with WebGL2 and logs no errors', async () => {
    const s = await reset();
    await step(1 / 60, 3);
    const renderer = await hook(() => {
      const gl = document.getElementById('view').getContext('webgl2');
      return gl.getParameter(gl.RENDERER);
    });
    assert.ok(renderer.length > 0);
    const p = await pixels();
    // The ground grid and the character are drawn: the frame is not a flat clear colour.
    const distinct = new Set();
    for (let i = 0; i < p.samples.length; i += 3) distinct.add(p.samples.slice(i, i + 3).join(','));
    assert.ok(distinct.size > 8, `only ${distinct.size} distinct colours in the frame`);
    assert.ok(s.text.startsWith('camera quaternion'), s.text);
    assert.deepEqual(errors.filter((e) => !e.startsWith('warning')), []);
  });

  test('the panel prints the live quaternion as w + xi + yj + zk and its matrix', async () => {
    await reset();
    await drag(-90, 40);
    const s = await step(1 / 60, 7);
    const line = s.text.split('\n')[1].trim();
    const m = line.match(/^(-?[\d.]+) ([+-]) ([\d.]+)i ([+-]) ([\d.]+)j ([+-]) ([\d.]+)k$/);
    assert.ok(m, `quaternion line not in w + xi + yj + zk form: ${line}`);
    const sign = (c) => (c === '-' ? -1 : 1);
    const printed = [sign(m[2]) * Number(m[3]), sign(m[4]) * Number(m[5]), sign(m[6]) * Number(m[7]), Number(m[1])];
    assert.ok(maxAbsDiff(printed, s.quat) <= 5.1e-5, `printed ${printed} vs state ${s.quat}`);
    assert.ok(Math.abs(s.quat[1]) > 0.05, 'the drag turned the camera about y');
    // Third row of the printed rotation matrix equals the camera's world z axis q·(0,0,1),
    // whose y component is the camera height factor: check it against the position.
    const rows = s.text.split('\n').filter((l) => l.trim().startsWith('['));
    assert.equal(rows.length, 3);
    const col2 = rows.map((r) => Number(r.replace(/[[\]]/g, '').trim().split(/\s+/)[2]));
    const pivot = [s.character[0], s.character[1] + 1.5, s.character[2]];
    const expected = s.position.map((v, i) => (v - pivot[i]) / s.distance);
    assert.ok(maxAbsDiff(col2, expected) < 2e-4, `matrix column 2 ${col2} vs ${expected}`);
  });

  test('the page runs putar: the camera matches a native replay of the same inputs within 1e-5', async (t) => {
    const script = [
      'viewport 1280 720',
      'drag 140 -35',
      'step 0.016666668 20',
      'move 1 0',
      'step 0.016666668 45',
      'zoom 240',
      'move 1 1',
      'drag -60 25',
      'step 0.016666668 30',
      'move 0 0',
      'lookat',
      'step 0.016666668 12',
      'euler 1',
      'drag 210 60',
      'step 0.016666668 25',
      'euler 0',
      'step 0.016666668 10',
    ].join('\n');
    await reset();
    const web = await perform(script);
    const native = replayNatively(script);
    const diff = maxAbsDiff(web.quat, native.quat);
    assert.ok(diff <= 1e-5, `camera quaternion web ${web.quat} vs native ${native.quat} (max diff ${diff})`);
    t.diagnostic(`max |page − native| over the quaternion components: ${diff.toExponential(2)}`);
    assert.ok(maxAbsDiff(web.target, native.target) <= 1e-5);
    assert.ok(maxAbsDiff(web.character, native.character) <= 1e-4, `${web.character} vs ${native.character}`);
    assert.ok(maxAbsDiff(web.position, native.position) <= 1e-4, `${web.position} vs ${native.position}`);
    assert.ok(Math.abs(web.distance - native.distance) <= 1e-5, `${web.distance} vs ${native.distance}`);
    // The panel's Unity and Unreal Euler angles are the module's, to the printed 3 decimals.
    const panelAngles = (title) => {
      const lines = web.text.split('\n');
      const i = lines.findIndex((l) => l.startsWith(title));
      assert.ok(i >= 0, `no ${title} in the panel:\n${web.text}`);
      return lines[i + 1].trim().split(/°\s*/).filter(Boolean).map(Number);
    };
    const close360 = (a, b) => { const d = Math.abs(a - b) % 360; return Math.min(d, 360 - d) < 2e-3; };
    const unity = panelAngles('Unity eulerAngles');
    const unreal = panelAngles('Unreal FRotator');
    assert.ok(unity.every((v, i) => close360(v, native.unity[i])), `Unity ${unity} vs ${native.unity}`);
    assert.ok(unreal.every((v, i) => close360(v, native.unreal[i])), `Unreal ${unreal} vs ${native.unreal}`);
    // The inputs did something: the character walked and the camera turned and zoomed.
    assert.ok(Math.hypot(web.character[0], web.character[2]) > 3, `character at ${web.character}`);
    assert.ok(angleBetween(web.quat, [0, 0, 0, 1]) > 0.3);
    assert.ok(web.distance > 7.5);
  });

  test('a drag and key presses move the camera and the character and change the pixels', async () => {
    await reset();
    const s0 = await step(1 / 60, 2);
    const p0 = await pixels();
    await drag(160, -30);
    const s1 = await step(1 / 60, 40);
    const p1 = await pixels();
    assert.ok(angleBetween(s0.quat, s1.quat) > 0.5, `camera turned only ${angleBetween(s0.quat, s1.quat)} rad`);
    assert.deepEqual(s1.character, s0.character);
    assert.ok(changedFraction(p0, p1) > 0.05, `drag changed ${changedFraction(p0, p1)} of the pixels`);

    await page.keyboard.down('KeyW');
    const s2 = await step(1 / 60, 60);
    await page.keyboard.up('KeyW');
    await page.keyboard.down('ArrowRight');
    const s3 = await step(1 / 60, 30);
    await page.keyboard.up('ArrowRight');
    const p3 = await pixels();
    const walked = Math.hypot(s2.character[0] - s1.character[0], s2.character[2] - s1.character[2]);
    assert.ok(Math.abs(walked - 4) < 1e-3, `W for 1 s walked ${walked} m, expected 4 (speed 4 m/s)`);
    const strafed = Math.hypot(s3.character[0] - s2.character[0], s3.character[2] - s2.character[2]);
    assert.ok(Math.abs(strafed - 2) < 1e-3, `→ for 0.5 s walked ${strafed} m`);
    // The camera follows the character.
    assert.ok(maxAbsDiff(s3.position, s1.position) > 3);
    assert.ok(changedFraction(p1, p3) > 0.05, `walking changed ${changedFraction(p1, p3)} of the pixels`);
    // Scroll zooms out.
    await page.mouse.move(...DRAG_ORIGIN);
    await page.mouse.wheel(0, 300);
    await page.waitForFunction((d) => window.__putarTest.state().distance > d + 1, s3.distance);
  });

  test('the red slerp arc appears while the camera swings, and goes when it arrives', async () => {
    await reset();
    const rest = await step(1 / 60, 2);
    assert.equal(rest.slerpPath.length, 0);
    assert.equal((await pixels()).red, 0);
    await page.locator('#lookat').click();
    const s = await step(1 / 60, 4);
    assert.ok(s.swing > 0.1, `swing ${s.swing}`);
    assert.ok(s.slerpPath.length >= 3 * 16);
    const p = await pixels();
    assert.ok(p.red > 300, `only ${p.red} red pixels during the swing`);
    assert.equal(p.cyan, 0, 'no Euler path in slerp mode');
    // The arc is drawn at half the orbit radius around the pivot; its last point is where the
    // camera will be when the swing ends: along the target orientation's +Z.
    const n = s.slerpPath.length;
    const end = s.slerpPath.slice(n - 3);
    const pivot = [s.character[0], 1.5, s.character[2]];
    const r = end.map((v, i) => v - pivot[i]);
    assert.ok(Math.abs(Math.hypot(...r) - 0.5 * s.distance) < 1e-3);
    const settled = await step(1 / 60, 240);
    assert.ok(settled.swing < 1e-3, `still ${settled.swing} rad to go after 4 s`);
    assert.equal(settled.slerpPath.length, 0);
    assert.equal((await pixels()).red, 0);
    // And it really looks at the marked object (centre at (8, 1.2, −10)).
    const fwd = settled.position.map((v, i) => settled.position[i] - pivot[i]).map((v) => -v / settled.distance);
    const toMarker = [8 - settled.position[0], 1.2 - settled.position[1], -10 - settled.position[2]];
    const len = Math.hypot(...toMarker);
    assert.ok(maxAbsDiff(fwd, toMarker.map((v) => v / len)) < 2e-3, `${fwd} vs ${toMarker}`);
  });

  test('the Euler toggle swaps in naive interpolation: a different path, the long way round', async () => {
    // Put the aim at yaw 3.0 rad, then drag across the ±π seam to yaw 3.65 ≡ −2.63 rad: slerp
    // turns 0.65 rad; naive Euler lerps yaw from 3.0 to −2.63, 5.63 rad the long way round.
    const trajectory = async (euler) => {
      await reset();
      if (euler) await page.locator('#euler').click();
      await drag(-600, 0);
      await step(1 / 60, 300);
      await drag(-130, 0);
      const out = [];
      for (let i = 0; i < 40; i++) out.push(await step(1 / 60, 1));
      return out;
    };
    const slerp = await trajectory(false);
    const pSlerp = await pixels();
    const naive = await trajectory(true);
    assert.ok(naive[0].eulerMode && !slerp[0].eulerMode);
    // The two cameras start and aim the same, but travel differently.
    assert.ok(angleBetween(slerp[0].target, naive[0].target) < 1e-5);
    const gap = Math.max(...slerp.map((s, i) => Math.hypot(...s.position.map((v, k) => v - naive[i].position[k]))));
    assert.ok(gap > 3, `trajectories differ by at most ${gap} m`);
    // The slerp camera turned by about 0.65 rad in total; the naive one swept yaw the long way.
    const yawSwept = (traj) => traj.reduce((acc, s, i) => (i ? acc + angleBetween(traj[i - 1].quat, s.quat) : 0), 0);
    assert.ok(yawSwept(slerp) < 0.7, `slerp swept ${yawSwept(slerp)}`);
    assert.ok(yawSwept(naive) > 3, `naive swept ${yawSwept(naive)}`);
    // Euler mode draws its own (cyan) path next to the red slerp arc, and it differs.
    const mid = naive[3];
    assert.ok(mid.eulerPath.length === mid.slerpPath.length && mid.eulerPath.length > 0);
    const pathGap = Math.max(...mid.eulerPath.map((v, i) => Math.abs(v - mid.slerpPath[i])));
    assert.ok(pathGap > 1, `Euler path and slerp arc differ by ${pathGap}`);
    const pNaive = await pixels();
    assert.ok(pNaive.cyan > 100, `only ${pNaive.cyan} cyan pixels`);
    assert.equal(pSlerp.cyan, 0);
  });

  test('the same inputs at 30, 60 and 144 frames per second end in the same orientation (1e-4 rad)', async (t) => {
    const run = async (fps) => {
      await reset();
      await drag(220, 70);
      await step(1 / fps, fps / 2); // 0.5 s
      await page.keyboard.down('KeyW');
      await step(1 / fps, fps / 2);
      await page.keyboard.up('KeyW');
      await page.locator('#lookat').click();
      return step(1 / fps, fps / 3 * 1); // 1/3 s, mid-swing
    };
    const results = [];
    for (const fps of [30, 60, 144]) results.push(await run(fps));
    assert.ok(results[0].swing > 0.05, 'compared mid-swing, not at rest');
    for (const [i, r] of results.slice(1).entries()) {
      const a = angleBetween(results[0].quat, r.quat);
      t.diagnostic(`${[60, 144][i]} fps vs 30 fps: ${a.toExponential(2)} rad`);
      assert.ok(a < 1e-4, `orientation differs by ${a} rad`);
      assert.ok(maxAbsDiff(results[0].character, r.character) < 1e-3);
    }
  });

  test('a screenshot of a swing is saved under target/web/', async () => {
    // Look steeply down, walk, then press "look at" in naive Euler mode: the red slerp arc and
    // the cyan Euler path between the same two orientations are both on screen.
    await reset();
    await drag(-200, 150);
    await step(1 / 60, 200);
    await page.keyboard.down('KeyW');
    await step(1 / 60, 50);
    await page.keyboard.up('KeyW');
    await page.locator('#euler').click();
    await page.locator('#lookat').click();
    const s = await step(1 / 60, 6);
    assert.ok(s.eulerMode && s.swing > 0.5, `swing ${s.swing}`);
    const p = await pixels();
    assert.ok(p.red > 300 && p.cyan > 300, `red ${p.red}, cyan ${p.cyan}`);
    mkdirSync(SHOT_DIR, { recursive: true });
    const file = join(SHOT_DIR, 'screenshot.png');
    const png = await page.screenshot({ path: file });
    assert.ok(png.length > 10000 && existsSync(file));
    writeFileSync(join(SHOT_DIR, 'screenshot-state.json'), JSON.stringify(await hook(() => window.__putarTest.state()), null, 1));
    // After the whole session: no errors, and no warnings except the driver's note that
    // reading the WebGL canvas back stalls the GPU (with --disable-gpu, Chromium's software
    // compositor reads the canvas back every frame; the tests' pixel checks do too).
    assert.deepEqual(errors.filter((e) => !e.startsWith('warning')), []);
    const warnings = errors.filter((e) => e.startsWith('warning') && !/GPU stall due to ReadPixels/.test(e));
    assert.deepEqual(warnings, []);
  });
});
