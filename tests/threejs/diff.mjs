// Differential test: three.js's Quaternion against putar's three.js preset.
//
//   node tests/threejs/diff.mjs [path/to/putar] [path/to/threejs_oracle]
//
// Inputs are generated here (seeded, reproducible). Euler angles and rotation matrices go
// through the `putar convert --stdin ... --json` batch mode; setFromUnitVectors and slerp go
// through the small `threejs_oracle` example binary. Quaternions are compared up to sign
// (q and −q are the same rotation; putar's CLI prints the canonical w ≥ 0 one).
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import path from 'node:path';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '..', '..');
const PUTAR = process.argv[2] ?? path.join(root, 'target', 'debug', 'putar');
const ORACLE = process.argv[3] ?? path.join(root, 'target', 'debug', 'examples', 'threejs_oracle');
const N = 10000;

// mulberry32: small seeded generator.
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const rand = rng(20261213);
const uniform = (lo, hi) => lo + (hi - lo) * rand();
function randomQuat() {
  for (;;) {
    const q = new Quaternion(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const n = q.lengthSq();
    if (n > 1e-3 && n <= 1) return q.normalize();
  }
}
function randomUnit() {
  for (;;) {
    const v = new Vector3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const n = v.lengthSq();
    if (n > 1e-3 && n <= 1) return v.normalize();
  }
}

function run(cmd, args, input) {
  const r = spawnSync(cmd, args, { input, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.error) throw new Error(`cannot run ${cmd}: ${r.error.message}`);
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed (${r.status}): ${r.stderr}`);
  return r.stdout.trim().split('\n');
}

// Distance between quaternions up to sign: max-norm of the smaller of q − p and q + p.
function qdist(q, p) {
  let dm = 0;
  let dp = 0;
  for (const k of ['x', 'y', 'z', 'w']) {
    dm = Math.max(dm, Math.abs(q[k] - p[k]));
    dp = Math.max(dp, Math.abs(q[k] + p[k]));
  }
  return Math.min(dm, dp);
}

const results = [];
let failed = false;
function report(name, worst, tol, extra = '') {
  const ok = worst <= tol;
  if (!ok) failed = true;
  results.push(`${ok ? 'ok  ' : 'FAIL'} ${name}: ${N} cases, max |Δq| = ${worst.toExponential(2)} (tolerance ${tol.toExponential(0)})${extra}`);
}

// 1. setFromEuler, all six orders, through `putar convert --stdin-as threejs-euler`.
for (const order of ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY']) {
  const cases = [];
  for (let i = 0; i < N; i++) cases.push([uniform(-7, 7), uniform(-7, 7), uniform(-7, 7)]);
  const input = cases.map((c) => c.join(',')).join('\n') + '\n';
  const lines = run(PUTAR, ['convert', '--stdin', '--stdin-as', 'threejs-euler', '--order', order, '--as', 'quat', '--json'], input);
  let worst = 0;
  lines.forEach((line, i) => {
    const [x, y, z, w] = JSON.parse(line).quat;
    const t = new Quaternion().setFromEuler(new Euler(cases[i][0], cases[i][1], cases[i][2], order));
    worst = Math.max(worst, qdist(t, { x, y, z, w }));
  });
  if (lines.length !== N) throw new Error(`expected ${N} results, got ${lines.length}`);
  report(`setFromEuler ${order}`, worst, 1e-15);
}

// 1b. Euler.setFromQuaternion (the inverse), all six orders, through
// `putar convert --stdin-as quat --as threejs-euler`. three.js goes through a matrix and asin;
// angles are compared where the middle angle is more than 0.1° from ±90° (at gimbal lock the
// two libraries split the angles differently), and both answers must rebuild the quaternion.
for (const order of ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY']) {
  const qs = [];
  for (let i = 0; i < N; i++) {
    if (i % 100 === 0) {
      // Every 100th case sits exactly at gimbal lock (middle angle ±90°).
      const e = { x: uniform(-3, 3), y: uniform(-3, 3), z: uniform(-3, 3) };
      e[order[1].toLowerCase()] = (i % 200 === 0 ? 1 : -1) * Math.PI / 2;
      qs.push(new Quaternion().setFromEuler(new Euler(e.x, e.y, e.z, order)));
    } else qs.push(randomQuat());
  }
  const input = qs.map((q) => `${q.x},${q.y},${q.z},${q.w}`).join('\n') + '\n';
  const lines = run(PUTAR, ['convert', '--stdin', '--from', 'threejs', '--as', 'threejs-euler', '--order', order, '--json'], input);
  let worst = 0;
  let worstRebuild = 0;
  let compared = 0;
  lines.forEach((line, i) => {
    const out = JSON.parse(line).threejs_euler;
    const [x, y, z] = out.angles;
    const t = new Euler().setFromQuaternion(qs[i], order);
    const ours = new Quaternion().setFromEuler(new Euler(x, y, z, order));
    const theirs = new Quaternion().setFromEuler(t);
    worstRebuild = Math.max(worstRebuild, qdist(ours, qs[i]));
    const middle = { X: t.x, Y: t.y, Z: t.z }[order[1]];
    if (Math.abs(Math.abs(middle) - Math.PI / 2) > 0.1 * Math.PI / 180) {
      compared++;
      const d = (a, b) => {
        const r = Math.abs(a - b) % (2 * Math.PI);
        return Math.min(r, 2 * Math.PI - r);
      };
      worst = Math.max(worst, d(x, t.x), d(y, t.y), d(z, t.z));
    }
    if (qdist(theirs, qs[i]) > 1e-6) throw new Error(`three.js angles do not rebuild case ${i}`);
  });
  const ok = worst <= 1e-12 && worstRebuild <= 1e-15;
  if (!ok) failed = true;
  results.push(`${ok ? 'ok  ' : 'FAIL'} Euler.setFromQuaternion ${order}: ${N} cases, max angle difference ${worst.toExponential(2)} rad over ${compared} cases away from lock (tolerance 1e-12); putar's angles rebuild q to ${worstRebuild.toExponential(2)}`);
}

// 2. setFromRotationMatrix through `putar convert --stdin-as matrix` (row by row).
{
  const mats = [];
  for (let i = 0; i < N; i++) mats.push(new Matrix4().makeRotationFromQuaternion(randomQuat()));
  const rows = (m) => {
    const e = m.elements; // column-major
    return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
  };
  const input = mats.map((m) => rows(m).join(',')).join('\n') + '\n';
  const lines = run(PUTAR, ['convert', '--stdin', '--stdin-as', 'matrix', '--from', 'threejs', '--as', 'quat', '--json'], input);
  let worst = 0;
  lines.forEach((line, i) => {
    const [x, y, z, w] = JSON.parse(line).quat;
    const t = new Quaternion().setFromRotationMatrix(mats[i]);
    worst = Math.max(worst, qdist(t, { x, y, z, w }));
  });
  report('setFromRotationMatrix', worst, 4e-15);
}

// 3. setFromUnitVectors through the oracle binary.
{
  const cases = [];
  for (let i = 0; i < N; i++) cases.push([randomUnit(), randomUnit()]);
  const input = cases.map(([a, b]) => `unit ${a.x} ${a.y} ${a.z} ${b.x} ${b.y} ${b.z}`).join('\n') + '\n';
  const lines = run(ORACLE, [], input);
  let worst = 0; // agreement where the pair is not close to opposite (1 + a·b > 1e-3)
  let worstPutar = 0; // |q a − b| of putar's answer, every case
  let worstThree = 0; // the same residual for three.js
  let nearOpposite = 0;
  lines.forEach((line, i) => {
    const [x, y, z, w] = line.split(' ').map(Number);
    const [a, b] = cases[i];
    const t = new Quaternion().setFromUnitVectors(a, b);
    const p = new Quaternion(x, y, z, w);
    worstPutar = Math.max(worstPutar, a.clone().applyQuaternion(p).distanceTo(b));
    worstThree = Math.max(worstThree, a.clone().applyQuaternion(t).distanceTo(b));
    if (1 + a.dot(b) > 1e-3) worst = Math.max(worst, qdist(t, p));
    else nearOpposite++;
  });
  // Near-opposite pairs: three.js computes w = 1 + a·b, which cancels; putar uses
  // |a×b|²/(1 − a·b) instead, so there only the residual |q a − b| is compared.
  report('setFromUnitVectors', worst, 1e-14, `; ${nearOpposite} near-opposite pairs checked by residual: putar ${worstPutar.toExponential(2)}, three.js ${worstThree.toExponential(2)}`);
  if (worstPutar > 1e-14) {
    failed = true;
    results.push(`FAIL setFromUnitVectors residual ${worstPutar}`);
  }
}

// 4. slerp through the oracle binary.
{
  const cases = [];
  for (let i = 0; i < N; i++) cases.push([randomQuat(), randomQuat(), rand()]);
  const q4 = (q) => `${q.x} ${q.y} ${q.z} ${q.w}`;
  const input = cases.map(([a, b, t]) => `slerp ${q4(a)} ${q4(b)} ${t}`).join('\n') + '\n';
  const lines = run(ORACLE, [], input);
  let worst = 0;
  lines.forEach((line, i) => {
    const [x, y, z, w] = line.split(' ').map(Number);
    const [a, b, t] = cases[i];
    const three = a.clone().slerp(b, t);
    worst = Math.max(worst, qdist(three, { x, y, z, w }));
  });
  report('slerp', worst, 1e-14);
}

console.log(results.join('\n'));
if (failed) {
  console.error('three.js differential test FAILED');
  process.exit(1);
}
console.log('three.js differential test passed');
