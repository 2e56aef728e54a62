"""putar vs scipy vs numpy-quaternion, in one run: 1,000,000-element batches and single calls.

Usage: python bench.py [OUTPUT.md]   (default: print only). `make bench-py` writes
docs/python-benchmarks.md. Timings are the best of several repeats (perf_counter); ratios are
scipy time / putar time (higher is better for putar).
"""

from __future__ import annotations

import os
import platform
import sys
import time

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import Slerp as SS

import putar
from putar import Rotation as PR

try:
    import quaternion as nq  # numpy-quaternion
except ImportError:  # pragma: no cover - optional peer
    nq = None

N = 1_000_000
RNG = np.random.default_rng(7)


def best(f, repeat=5, number=1):
    t0 = time.perf_counter()
    f()  # warm up
    first = (time.perf_counter() - t0) / 1
    if number == 1 and first > 1.0:
        return first  # slow (a peer's pure-Python path): one run is enough
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            f()
        times.append((time.perf_counter() - t0) / number)
    return min(times)


def batch_cases():
    q = RNG.normal(size=(N, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q2 = RNG.normal(size=(N, 4))
    q2 /= np.linalg.norm(q2, axis=1, keepdims=True)
    v = RNG.normal(size=(N, 3))
    ang = RNG.uniform(-3, 3, size=(N, 3))
    rv = RNG.normal(size=(N, 3))
    t = RNG.uniform(0, 1, size=N)
    pa, pb = PR.from_quat(q), PR.from_quat(q2)
    sa, sb = SR.from_quat(q), SR.from_quat(q2)
    mats = sa.as_matrix()
    pslerp = putar.Slerp([0, 1], PR.from_quat(q[:2]))
    sslerp = SS([0, 1], SR.from_quat(q[:2]))
    cases = [
        ("from_quat", lambda: PR.from_quat(q), lambda: SR.from_quat(q)),
        ("as_quat(canonical=True)", lambda: pa.as_quat(canonical=True), lambda: sa.as_quat(canonical=True)),
        ("as_matrix", pa.as_matrix, sa.as_matrix),
        ("from_matrix", lambda: PR.from_matrix(mats), lambda: SR.from_matrix(mats)),
        ("apply", lambda: pa.apply(v), lambda: sa.apply(v)),
        ("apply(inverse=True)", lambda: pa.apply(v, inverse=True), lambda: sa.apply(v, inverse=True)),
        ("compose (p * q)", lambda: pa * pb, lambda: sa * sb),
        ("inv", pa.inv, sa.inv),
        ("magnitude", pa.magnitude, sa.magnitude),
        ("from_rotvec", lambda: PR.from_rotvec(rv), lambda: SR.from_rotvec(rv)),
        ("as_rotvec", pa.as_rotvec, sa.as_rotvec),
        ("from_mrp", lambda: PR.from_mrp(rv), lambda: SR.from_mrp(rv)),
        ("as_mrp", pa.as_mrp, sa.as_mrp),
        ("from_euler('xyz')", lambda: PR.from_euler("xyz", ang), lambda: SR.from_euler("xyz", ang)),
        ("as_euler('xyz')", lambda: pa.as_euler("xyz"), lambda: sa.as_euler("xyz")),
        ("as_euler('ZXZ')", lambda: pa.as_euler("ZXZ"), lambda: sa.as_euler("ZXZ")),
        ("Slerp, 2 keys, 1e6 times", lambda: pslerp(t), lambda: sslerp(t)),
        ("mean", pa.mean, sa.mean),
        ("approx_equal", lambda: pa.approx_equal(pb), lambda: sa.approx_equal(sb)),
        ("align_vectors (1e6 pairs)", lambda: PR.align_vectors(v, rv), lambda: SR.align_vectors(v, rv)),
    ]
    peers = {}
    if nq is not None:
        a = nq.as_quat_array(q[:, [3, 0, 1, 2]])
        b = nq.as_quat_array(q2[:, [3, 0, 1, 2]])
        qa, qb = a[0], a[1]
        peers = {
            "from_quat": lambda: nq.as_quat_array(q[:, [3, 0, 1, 2]]),
            "as_matrix": lambda: nq.as_rotation_matrix(a),
            "from_matrix": lambda: nq.from_rotation_matrix(mats),
            "apply": lambda: _nq_apply(a, v),
            "compose (p * q)": lambda: a * b,
            "inv": lambda: np.conjugate(a),
            "from_rotvec": lambda: nq.from_rotation_vector(rv),
            "as_rotvec": lambda: nq.as_rotation_vector(a),
            "Slerp, 2 keys, 1e6 times": lambda: nq.slerp(qa, qb, 0.0, 1.0, t),
        }
    return cases, peers


def _nq_apply(a, v):
    # numpy-quaternion's elementwise rotation of one vector per quaternion: q v q̄.
    vq = nq.from_vector_part(v)
    return nq.as_vector_part(a * vq * np.conjugate(a))


def single_cases():
    qv = np.array([0.1, 0.2, 0.3, 0.9])
    v = np.array([1.0, 2.0, 3.0])
    m = SR.from_quat(qv).as_matrix()
    pr, sr = PR.from_quat(qv), SR.from_quat(qv)
    ps = putar.Slerp([0, 1], PR.from_quat([qv, [0, 0, 0, 1]]))
    ss = SS([0, 1], SR.from_quat([qv, [0, 0, 0, 1]]))
    cases = [
        ("from_quat", lambda: PR.from_quat(qv), lambda: SR.from_quat(qv)),
        ("apply", lambda: pr.apply(v), lambda: sr.apply(v)),
        ("p * q", lambda: pr * pr, lambda: sr * sr),
        ("as_quat", pr.as_quat, sr.as_quat),
        ("as_matrix", pr.as_matrix, sr.as_matrix),
        ("from_matrix", lambda: PR.from_matrix(m), lambda: SR.from_matrix(m)),
        ("from_euler", lambda: PR.from_euler("xyz", v), lambda: SR.from_euler("xyz", v)),
        ("as_euler", lambda: pr.as_euler("xyz"), lambda: sr.as_euler("xyz")),
        ("from_rotvec", lambda: PR.from_rotvec(v), lambda: SR.from_rotvec(v)),
        ("as_rotvec", pr.as_rotvec, sr.as_rotvec),
        ("inv", pr.inv, sr.inv),
        ("magnitude", pr.magnitude, sr.magnitude),
        ("Slerp(t)", lambda: ps(0.3), lambda: ss(0.3)),
    ]
    peers = {}
    if nq is not None:
        a = nq.quaternion(0.9, 0.1, 0.2, 0.3)
        peers = {"p * q": lambda: a * a, "inv": lambda: a.inverse()}
    return cases, peers


def fmt_t(t):
    if t < 1e-6:
        return f"{t * 1e9:.0f} ns"
    if t < 1e-3:
        return f"{t * 1e6:.2f} µs"
    return f"{t * 1e3:.1f} ms"


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else None
    lines = []
    lines.append("# Python benchmarks: putar vs scipy vs numpy-quaternion\n")
    lines.append(
        "Generated by `make bench-py` (crates/putar-py/bench/bench.py). Timed with "
        "`time.perf_counter`, all three libraries in the same process: batches best of 5 runs "
        "(3 for scipy and numpy-quaternion), single calls best of 25 runs of 2,000 calls (10 "
        "runs of 1,000 for scipy), so a load spike on the shared machine rarely hits every "
        "run. Ratio = scipy time / putar time.\n"
    )
    lines.append(
        f"Machine: {platform.machine()}, {os.cpu_count()} logical CPUs, {platform.platform()}; "
        f"Python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
        f"numpy-quaternion {getattr(nq, '__version__', 'not installed')}.\n"
    )
    lines.append(f"## Batches of {N:,} rotations\n")
    lines.append("| operation | putar | scipy | scipy / putar | numpy-quaternion |")
    lines.append("|---|---:|---:|---:|---:|")
    cases, peers = batch_cases()
    ratios = {}
    for name, fp, fs in cases:
        tp, ts = best(fp, repeat=5), best(fs, repeat=3)
        ratios[name] = ts / tp
        tq = fmt_t(best(peers[name], repeat=3)) if name in peers else "—"
        row = f"| {name} | {fmt_t(tp)} | {fmt_t(ts)} | {ts / tp:.1f}× | {tq} |"
        print(row, flush=True)
        lines.append(row)
    lines.append("\n## Single rotations (one call)\n")
    lines.append("| operation | putar | scipy | scipy / putar | numpy-quaternion |")
    lines.append("|---|---:|---:|---:|---:|")
    cases, peers = single_cases()
    for name, fp, fs in cases:
        # Many short runs: the minimum then misses the other jobs' bursts on the shared cores.
        tp = best(fp, repeat=25, number=2000)
        ts = best(fs, repeat=10, number=1000)
        ratios["single " + name] = tp
        tq = fmt_t(best(peers[name], repeat=25, number=2000)) if name in peers else "—"
        row = f"| {name} | {fmt_t(tp)} | {fmt_t(ts)} | {ts / tp:.1f}× | {tq} |"
        print(row, flush=True)
        lines.append(row)
    lines.append("\n## Against the targets of issue 6\n")
    lines.append("| target | measured | met? |")
    lines.append("|---|---:|:---:|")
    for name, want in [
        ("apply", 10), ("as_euler('xyz')", 10), ("from_matrix", 10),
        ("compose (p * q)", 30), ("from_euler('xyz')", 30), ("Slerp, 2 keys, 1e6 times", 30),
    ]:
        got = ratios[name]
        lines.append(f"| {name}: ≥ {want}× scipy | {got:.1f}× | {'yes' if got >= want else 'no'} |")
    # DESIGN.md's Python target "a single-rotation call under 1 µs", row by row.
    for name, _, _ in single_cases()[0]:
        t = ratios["single " + name]
        lines.append(f"| single {name} < 1 µs | {fmt_t(t)} | {'yes' if t < 1e-6 else 'no'} |")
    lines.append(
        "\nThe ratios depend on the load of the machine (2 cores shared with other jobs while "
        f"this ran; load average {os.getloadavg()[0]:.1f} at the end). magnitude and as_mrp are "
        "dominated by libm's atan2/sqrt in both libraries, and from_quat, as_quat, as_matrix "
        "and inv by memory traffic, so those ratios stay small. as_euler, from_euler and the "
        "2-key Slerp run the core's SIMD batch kernels (vector atan2 / sine-cosine) on every "
        "core. A single-rotation call is one Rust call (the same kernels on one item, no "
        "intermediate numpy arrays, no threads); most of its time is the Python call and "
        "creating the result object.\n"
    )
    text = "\n".join(lines) + "\n"
    if out:
        with open(out, "w", encoding="utf-8") as fh:
            fh.write(text)
        print(f"wrote {out}")


if __name__ == "__main__":
    main()
