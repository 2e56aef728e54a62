"""Bad input gets scipy's exception type and message; nothing crashes, hangs or leaks."""

import os
import warnings

import numpy as np
import pytest
import scipy.spatial.transform as sst

import putar

Q = np.array([[0, 0, 0, 1.0], [1, 0, 0, 0]])
NAN = np.nan
INF = np.inf


def cases(m):
    """(label, callable) pairs; `m` is the module (putar or scipy.spatial.transform)."""
    R, S, RS = m.Rotation, m.Slerp, m.RotationSpline
    r2 = R.from_quat(Q)
    return [
        ("quat wrong shape", lambda: R.from_quat([1, 2, 3])),
        ("quat 2d wrong shape", lambda: R.from_quat(np.ones((2, 5)))),
        ("quat zero norm", lambda: R.from_quat([0, 0, 0, 0])),
        ("quat zero norm in batch", lambda: R.from_quat([[0, 0, 0, 1], [0, 0, 0, 0]])),
        ("quat nan", lambda: R.from_quat([NAN, 0, 0, 1])),
        ("matrix det<0", lambda: R.from_matrix(np.diag([1, 1, -1.0]))),
        ("matrix singular", lambda: R.from_matrix(np.zeros((3, 3)))),
        ("matrix second of batch reflect", lambda: R.from_matrix([np.eye(3), -np.eye(3)])),
        ("matrix nan", lambda: R.from_matrix(np.full((3, 3), NAN))),
        ("rotvec shape", lambda: R.from_rotvec([1, 2])),
        ("mrp shape", lambda: R.from_mrp(np.ones((2, 4)))),
        ("euler bad letters", lambda: R.from_euler("xyw", [1, 2, 3])),
        ("euler mixed case", lambda: R.from_euler("xYz", [1, 2, 3])),
        ("euler repeated", lambda: R.from_euler("xxy", [1, 2, 3])),
        ("euler too long", lambda: R.from_euler("xyzx", [1, 2, 3, 4])),
        ("euler empty", lambda: R.from_euler("", [1])),
        ("euler angle count", lambda: R.from_euler("xyz", [1, 2])),
        ("euler single axis two angles", lambda: R.from_euler("x", [1, 2])),
        ("as_euler 2 axes", lambda: r2.as_euler("xy")),
        ("as_euler bad", lambda: r2.as_euler("abc")),
        ("as_euler repeated", lambda: r2.as_euler("zzx")),
        ("davenport order", lambda: R.from_davenport([[0, 0, 1]], "xyz", [0])),
        ("davenport not orthogonal", lambda: R.from_davenport([[0, 0, 1], [0, 1, 1]], "e", [0, 0])),
        ("davenport angles", lambda: R.from_davenport([[0, 0, 1], [0, 1, 0], [0, 0, 1]], "e", [0, 1])),
        ("davenport axis length", lambda: R.from_davenport([[0, 1]], "e", [0])),
        ("as_davenport 2 axes", lambda: r2.as_davenport([[0, 0, 1], [0, 1, 0]], "e")),
        ("apply shape", lambda: r2.apply([1, 2])),
        ("apply broadcast", lambda: r2.apply(np.ones((3, 3)))),
        ("mul broadcast", lambda: r2 * R.from_quat(np.tile(Q[:1], (3, 1)))),
        ("mul non-rotation", lambda: r2 * 3),
        ("pow modulus", lambda: pow(r2, 2, 3)),
        ("pow array", lambda: r2 ** np.array([1.0, 2.0])),
        ("single len", lambda: len(r2[0])),
        ("single index", lambda: r2[0][0]),
        ("single iter", lambda: list(r2[0])),
        ("setitem type", lambda: r2.__setitem__(0, 5)),
        ("index out of range", lambda: r2[5]),
        ("identity num and shape", lambda: R.identity(2, shape=(2,))),
        ("identity bad shape", lambda: R.identity(shape=2.5)),
        ("random num and shape", lambda: R.random(2, shape=(2,))),
        ("concatenate type", lambda: R.concatenate([r2, 1])),
        ("mean empty", lambda: R.from_quat(np.zeros((0, 4))).mean()),
        ("mean negative weights", lambda: r2.mean([-1, 1])),
        ("mean bad axis", lambda: r2.mean(axis=3)),
        ("mean axis type", lambda: r2.mean(axis=[0])),
        ("mean weights shape", lambda: r2.mean(weights=[1, 2, 3])),
        ("approx_equal broadcast", lambda: r2.approx_equal(R.from_quat(np.tile(Q[:1], (3, 1))))),
        ("align a shape", lambda: R.align_vectors([[1, 2]], [[1, 2, 3]])),
        ("align b shape", lambda: R.align_vectors([[1, 2, 3]], [[1, 2]])),
        ("align mismatch", lambda: R.align_vectors(np.ones((2, 3)), np.ones((3, 3)))),
        ("align 3d", lambda: R.align_vectors(np.ones((2, 2, 3)), np.ones((2, 2, 3)))),
        ("align weights 2d", lambda: R.align_vectors(np.eye(3), np.eye(3), np.ones((3, 1)))),
        ("align weights count", lambda: R.align_vectors(np.eye(3), np.eye(3), [1, 2])),
        ("align negative weight", lambda: R.align_vectors(np.eye(3), np.eye(3), [1, -2, 1])),
        ("align two inf", lambda: R.align_vectors(np.eye(3), np.eye(3), [INF, INF, 1])),
        ("align inf sensitivity", lambda: R.align_vectors(np.eye(3), np.eye(3), [INF, 1, 1], True)),
        ("align zero primary", lambda: R.align_vectors([[0, 0, 0]], [[1, 0, 0]])),
        ("group type", lambda: R.create_group(3)),
        ("group axis", lambda: R.create_group("C3", axis="W")),
        ("group name", lambda: R.create_group("Q")),
        ("group order", lambda: R.create_group("C0")),
        ("slerp not rotation", lambda: S([0, 1], Q)),
        ("slerp single", lambda: S([0], r2[0])),
        ("slerp one", lambda: S([0], r2[:1])),
        ("slerp times 2d", lambda: S([[0, 1]], r2)),
        ("slerp count", lambda: S([0, 1, 2], r2)),
        ("slerp unsorted", lambda: S([1, 0], r2)),
        ("slerp repeated", lambda: S([1, 1], r2)),
        ("slerp out of range", lambda: S([0, 1], r2)([1.5])),
        ("slerp nan time", lambda: S([0, 1], r2)(NAN)),
        ("slerp 2d call", lambda: S([0, 1], r2)(np.ones((2, 2)))),
        ("spline single", lambda: RS([0], r2[0])),
        ("spline one", lambda: RS([0], r2[:1])),
        ("spline times 2d", lambda: RS([[0, 1]], r2)),
        ("spline count", lambda: RS([0, 1, 2], r2)),
        ("spline unsorted", lambda: RS([1, 0], r2)),
        ("spline order", lambda: RS([0, 1], r2)(0.5, 3)),
        ("spline 2d call", lambda: RS([0, 1], r2)(np.ones((2, 2)))),
    ]


def outcome(f):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            f()
        except Exception as e:  # noqa: BLE001 - the point is to compare any exception
            return type(e), str(e)
    return None, None


PUTAR_CASES = cases(putar)
SCIPY_CASES = dict(cases(sst))


@pytest.mark.parametrize("label,f", PUTAR_CASES, ids=[c[0] for c in PUTAR_CASES])
def test_same_exception_and_message_as_scipy(label, f):
    ours = outcome(f)
    theirs = outcome(SCIPY_CASES[label])
    assert theirs[0] is not None, f"scipy accepts {label}: case is not a bad input"
    assert ours[0] is theirs[0], f"{label}: {ours} vs scipy {theirs}"
    assert ours[1] == theirs[1], f"{label}: {ours[1]!r} vs scipy {theirs[1]!r}"


def test_non_finite_values_give_nan_not_crash():
    # scipy's behaviour for NaN/∞ that is not a zero norm: NaN results, no exception.
    for m in (putar, sst):
        r = m.Rotation.from_quat([INF, 0, 0, 1])
        assert np.all(np.isnan(r.as_matrix()))
        v = m.Rotation.from_rotvec([NAN, 0, 0])
        assert np.all(np.isnan(v.as_quat()))
        out = m.Rotation.from_quat([0, 0, 0, 1]).apply([NAN, INF, 1])
        assert np.isnan(out[0])
    # Identity in a Tait–Bryan sequence is not gimbal lock: no warning, zero angles.
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        e = putar.Rotation.from_quat([0, 0, 0, 1]).as_euler("xyz")
    assert len(w) == 0 and np.all(e == 0)


def _rss_bytes():
    with open(f"/proc/{os.getpid()}/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_one_million_calls_memory_stays_flat():
    R = putar.Rotation
    q = np.array([0.1, 0.2, 0.3, 0.9])
    v = np.array([1.0, 2.0, 3.0])
    a = R.from_quat(q)
    bad = np.zeros(4)

    def batch(k):
        for _ in range(k):
            r = R.from_quat(q)
            r.apply(v)
            _ = r * a
        for _ in range(k // 10):
            try:
                R.from_quat(bad)
            except ValueError:
                pass

    batch(20_000)  # warm up allocator and caches
    before = _rss_bytes()
    batch(315_000)  # 3 × 315,000 + 31,500 error calls ≈ 1,000,000 calls
    after = _rss_bytes()
    growth = after - before
    assert growth < 16 * 1024 * 1024, f"RSS grew by {growth / 1e6:.1f} MB over 1e6 calls"
