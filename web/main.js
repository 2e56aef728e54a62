// The putar camera demo page. The camera, the character's motion, every matrix, the swing
// paths, the Euler angles and the panel text come from putar compiled to WebAssembly
// (crates/putar-wasm); this file only forwards input, draws, and prints what the module says.
import { Renderer } from './render.js';

// Layout of the frame record `putar_demo_frame()` returns (f32 offsets); mirrors
// crates/putar-wasm/src/demo.rs `frame` and is checked by `putar_demo_frame_len()`.
export const F = {
  VIEW_PROJ: 0, // 16, column-major
  CHARACTER: 16, // 16, character model matrix
  MARKER: 32, // 16, marker model matrix
  CAMERA_QUAT: 48, // 4, x y z w
  CAMERA_POS: 52, // 3
  CHARACTER_POS: 55, // 3
  TARGET_QUAT: 58, // 4, where the camera is swinging to
  SWING_ANGLE: 62, // rad between current and target orientation
  DISTANCE: 63,
  EULER_MODE: 64,
  TIME: 65,
  YAW: 66,
  PITCH: 67,
  LEN: 68,
};

const status = document.getElementById('status');
const readout = document.getElementById('readout');
const canvas = document.getElementById('view');
const eulerBox = document.getElementById('euler');

async function loadWasm() {
  const url = new URL('pkg/putar_wasm.wasm', import.meta.url);
  const res = await fetch(url);
  if (!res.ok) throw new Error(`could not fetch ${url} (HTTP ${res.status}); run \`make wasm\` first`);
  const { instance } = await WebAssembly.instantiate(await res.arrayBuffer(), {});
  return instance.exports;
}

let wasm;
let renderer;
try {
  wasm = await loadWasm();
  renderer = new Renderer(canvas);
} catch (err) {
  status.textContent = String(err.message ?? err);
  throw err;
}
if (wasm.putar_demo_frame_len() !== F.LEN) {
  throw new Error(`frame layout mismatch: wasm says ${wasm.putar_demo_frame_len()}, page expects ${F.LEN}`);
}

const f32 = (ptr, len) => new Float32Array(wasm.memory.buffer, ptr, len);
const frame = () => f32(wasm.putar_demo_frame(), F.LEN);
const path = (kind) => f32(wasm.putar_demo_path(kind), wasm.putar_demo_path_len(kind));
const text = () => new TextDecoder().decode(
  new Uint8Array(wasm.memory.buffer, wasm.putar_demo_text(), wasm.putar_demo_text_len()));

// ---- input -------------------------------------------------------------------------------
const held = new Set();
const MOVE_KEYS = {
  forward: ['KeyW', 'ArrowUp'],
  back: ['KeyS', 'ArrowDown'],
  left: ['KeyA', 'ArrowLeft'],
  right: ['KeyD', 'ArrowRight'],
};
const isHeld = (codes) => (codes.some((c) => held.has(c)) ? 1 : 0);
function pushMoveAxes() {
  const forward = isHeld(MOVE_KEYS.forward) - isHeld(MOVE_KEYS.back);
  const right = isHeld(MOVE_KEYS.right) - isHeld(MOVE_KEYS.left);
  wasm.putar_demo_set_move(forward, right);
}
const ALL_MOVE = new Set(Object.values(MOVE_KEYS).flat());
window.addEventListener('keydown', (e) => {
  if (ALL_MOVE.has(e.code)) {
    held.add(e.code);
    e.preventDefault();
  } else if (e.code === 'KeyL' && !e.repeat) {
    wasm.putar_demo_look_at_marker();
  } else if (e.code === 'KeyE' && !e.repeat) {
    setEulerMode(!eulerBox.checked);
  }
  pushMoveAxes();
});
window.addEventListener('keyup', (e) => {
  held.delete(e.code);
  pushMoveAxes();
});
window.addEventListener('blur', () => {
  held.clear();
  pushMoveAxes();
});

let dragFrom = null;
canvas.addEventListener('pointerdown', (e) => {
  dragFrom = [e.clientX, e.clientY];
  canvas.setPointerCapture(e.pointerId);
  canvas.focus();
});
canvas.addEventListener('pointermove', (e) => {
  if (!dragFrom) return;
  wasm.putar_demo_drag(e.clientX - dragFrom[0], e.clientY - dragFrom[1]);
  dragFrom = [e.clientX, e.clientY];
});
const endDrag = () => { dragFrom = null; };
canvas.addEventListener('pointerup', endDrag);
canvas.addEventListener('pointercancel', endDrag);
canvas.addEventListener('wheel', (e) => {
  e.preventDefault();
  const scale = e.deltaMode === 1 ? 40 : e.deltaMode === 2 ? 800 : 1; // lines / pages → pixels
  wasm.putar_demo_zoom(e.deltaY * scale);
}, { passive: false });

function setEulerMode(on) {
  eulerBox.checked = on;
  wasm.putar_demo_set_euler_mode(on ? 1 : 0);
}
eulerBox.addEventListener('change', () => setEulerMode(eulerBox.checked));
document.getElementById('lookat').addEventListener('click', () => wasm.putar_demo_look_at_marker());

// ---- frame -------------------------------------------------------------------------------
function renderNow() {
  const [w, h] = renderer.resize();
  wasm.putar_demo_set_viewport(w, h);
  const fr = frame();
  renderer.setPath(renderer.slerpPath, path(0));
  renderer.setPath(renderer.eulerPath, path(1));
  renderer.render({
    viewProj: fr.subarray(F.VIEW_PROJ, F.VIEW_PROJ + 16),
    character: fr.subarray(F.CHARACTER, F.CHARACTER + 16),
    marker: fr.subarray(F.MARKER, F.MARKER + 16),
  });
  readout.textContent = text();
}

function step(dt) {
  pushMoveAxes();
  wasm.putar_demo_step(dt);
}

let paused = false;
let last = null;
function loop(now) {
  if (!paused && last !== null) step(Math.min((now - last) / 1000, 0.1));
  last = now;
  renderNow();
  requestAnimationFrame(loop);
}
requestAnimationFrame(loop);

// ---- test hook ---------------------------------------------------------------------------
function state() {
  const fr = frame();
  const arr = (o, n) => Array.from(fr.subarray(o, o + n));
  return {
    quat: arr(F.CAMERA_QUAT, 4),
    target: arr(F.TARGET_QUAT, 4),
    position: arr(F.CAMERA_POS, 3),
    character: arr(F.CHARACTER_POS, 3),
    swing: fr[F.SWING_ANGLE],
    distance: fr[F.DISTANCE],
    eulerMode: fr[F.EULER_MODE] !== 0,
    time: fr[F.TIME],
    yaw: fr[F.YAW],
    pitch: fr[F.PITCH],
    slerpPath: Array.from(path(0)),
    eulerPath: Array.from(path(1)),
    text: text(),
  };
}

/** Read the canvas back: colour counts plus a coarse grid of samples for diffing frames. */
function pixels(grid = 64) {
  // Draw and read back in the same task: the drawing buffer is not preserved between frames.
  renderNow();
  const gl = renderer.gl;
  const { width, height } = canvas;
  const data = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
  let red = 0;
  let cyan = 0;
  for (let i = 0; i < data.length; i += 4) {
    const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
    if (r > 200 && g < 70 && b < 70) red++;
    if (r < 80 && g > 150 && b > 200) cyan++;
  }
  const samples = [];
  for (let gy = 0; gy < grid; gy++) {
    for (let gx = 0; gx < grid; gx++) {
      const x = Math.floor(((gx + 0.5) * width) / grid);
      const y = Math.floor(((gy + 0.5) * height) / grid);
      const i = (y * width + x) * 4;
      samples.push(data[i], data[i + 1], data[i + 2]);
    }
  }
  return { width, height, red, cyan, samples };
}

window.__putarTest = {
  /** Stop the real-time clock: from now on only `step` advances the simulation. */
  pause() { paused = true; },
  resume() { paused = false; last = null; },
  reset() { wasm.putar_demo_reset(); setEulerMode(false); renderNow(); return state(); },
  /** Advance `n` frames of `dt` seconds each (keys held and drags so far apply), then draw. */
  step(dt, n = 1) {
    for (let i = 0; i < n; i++) step(dt);
    renderNow();
    return state();
  },
  state,
  pixels,
  setEulerMode(on) { setEulerMode(on); renderNow(); },
  lookAt() { wasm.putar_demo_look_at_marker(); },
  frameLayout: F,
};
status.textContent = '';
document.body.dataset.ready = '1';
