"""The single-rotation fast paths (one Rust call per method) give the same bits, types and
shapes as the general batch path on the equivalent 1-item batch, agree with scipy, and hand
every input they do not take (bad sequences, gimbal lock, out-of-range times, other dtypes)
to the general path, which raises or warns as scipy does."""

import itertools
import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SRS
from scipy.spatial.transform import Slerp as SS

import putar
from putar import Rotation as PR

RNG = np.random.default_rng(71213)
SEQS = ["".join(p) for p in itertools.permutations("xyz")] + [
    a + b + a for a in "xyz" for b in "xyz" if a != b
]
ALL_SEQS = SEQS + [s.upper() for s in SEQS]


def rand_quats(n):
    q = RNG.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def batch_of(r):
    """The same rotation as a 1-item batch (takes the general path)."""
    return PR(r.as_quat()[None, :], normalize=False)


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def same_rotation(qa, qb, atol=1e-12):
    """q and -q are the same rotation."""
    return min(np.abs(qa - qb).max(), np.abs(qa + qb).max()) <= atol


QUATS = rand_quats(200)


def test_conversions_match_the_batch_path_bit_for_bit():
    for q in QUATS:
        r, rb = PR.from_quat(q), batch_of(PR.from_quat(q))
        assert r.single and not rb.single
        assert same_bits(r.as_matrix(), rb.as_matrix()[0])
        assert same_bits(r.inv().as_quat(), rb.inv().as_quat()[0])
        assert r.inv().single
        assert same_bits(r.magnitude(), rb.magnitude()[0])
        assert type(r.magnitude()) is np.float64
        for canonical, scalar_first in itertools.product([False, True], repeat=2):
            got = r.as_quat(canonical=canonical, scalar_first=scalar_first)
            want = rb.as_quat(canonical=canonical, scalar_first=scalar_first)[0]
            assert same_bits(got, want)
        # Truthy non-bool flags behave like True, as in scipy.
        assert same_bits(r.as_quat(1, scalar_first=np.True_), rb.as_quat(True, scalar_first=True)[0])


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_euler_matches_the_batch_path_and_scipy(seq):
    angles = RNG.uniform(-3, 3, size=(40, 3))
    for a in angles:
        for degrees in (False, True):
            x = np.degrees(a) if degrees else a
            r = PR.from_euler(seq, x, degrees=degrees)
            rb = PR.from_euler(seq, x[None, :], degrees=degrees)
            assert r.single
            assert same_bits(r.as_quat(), rb.as_quat()[0])
            s = SR.from_euler(seq, x, degrees=degrees)
            assert np.allclose(np.abs(np.dot(r.as_quat(), s.as_quat())), 1.0, atol=1e-14)
            e = r.as_euler(seq, degrees=degrees)
            eb = rb.as_euler(seq, degrees=degrees)[0]
            assert same_bits(e, eb)
            np.testing.assert_allclose(e, s.as_euler(seq, degrees=degrees), atol=1e-9 if degrees else 1e-11)
    # A list of ints and a tuple of floats are single rotations too.
    assert same_bits(PR.from_euler(seq, [1, 2, 3]).as_quat(), PR.from_euler(seq, np.array([[1.0, 2.0, 3.0]])).as_quat()[0])
    assert same_bits(PR.from_euler(seq, (0.5, -1.0, 2.0), degrees=1).as_quat(),
                     PR.from_euler(seq, [[0.5, -1.0, 2.0]], degrees=True).as_quat()[0])


@pytest.mark.parametrize("seq", ["xyz", "ZXZ", "zyx", "XYX"])
def test_single_gimbal_lock_still_warns_and_matches_scipy(seq):
    mid = 0.0 if seq[0].lower() == seq[2].lower() else np.pi / 2
    r, s = PR.from_euler(seq, [0.3, mid, 0.4]), SR.from_euler(seq, [0.3, mid, 0.4])
    with pytest.warns(UserWarning, match="Gimbal lock"):
        e = r.as_euler(seq)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        np.testing.assert_allclose(e, s.as_euler(seq), atol=1e-7)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r.as_euler(seq, suppress_warnings=True)


def test_from_matrix_matches_the_batch_path_and_scipy_sign():
    mats = SR.from_quat(QUATS).as_matrix()
    # Not orthogonal: the nearest rotation, with scipy's sign (largest component positive).
    noisy = mats + RNG.normal(scale=1e-3, size=mats.shape)
    for m in np.concatenate([mats, noisy]):
        r, rb = PR.from_matrix(m), PR.from_matrix(m[None])
        assert r.single
        assert same_bits(r.as_quat(), rb.as_quat()[0])
        np.testing.assert_allclose(r.as_quat(), SR.from_matrix(m).as_quat(), atol=1e-12)
        assert same_bits(PR.from_matrix(m, assume_valid=True).as_quat(),
                         PR.from_matrix(m[None], assume_valid=True).as_quat()[0])
    # Fortran-ordered and integer matrices take the general path and still give the answer.
    m = mats[0]
    assert same_bits(PR.from_matrix(np.asfortranarray(m)).as_quat(), PR.from_matrix(m).as_quat())
    np.testing.assert_array_equal(PR.from_matrix(np.eye(3, dtype=int)).as_quat(), [0, 0, 0, 1.0])
    with pytest.raises(ValueError, match="Non-positive determinant"):
        PR.from_matrix(np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(np.linalg.LinAlgError):
        PR.from_matrix(np.full((3, 3), np.inf))


@pytest.mark.parametrize("times", [[0.0, 1.0], [2.0, 5.5], [0.0, 0.5, 1.5, 4.0]])
def test_slerp_scalar_time_matches_the_array_path_and_scipy(times):
    keys = QUATS[: len(times)]
    ps, ss = putar.Slerp(times, PR.from_quat(keys)), SS(times, SR.from_quat(keys))
    ts = np.concatenate([RNG.uniform(times[0], times[-1], 100), times])
    for t in ts:
        for tt in (float(t), np.float64(t)):
            r = ps(tt)
            assert r.single
            assert same_bits(r.as_quat(), ps(np.array([t])).as_quat()[0])
            np.testing.assert_allclose(np.abs(np.dot(r.as_quat(), ss(t).as_quat())), 1.0, atol=1e-13)
    # Out-of-range and NaN times raise scipy's error.
    for bad in (times[0] - 1e-9, times[-1] + 1.0, np.nan):
        with pytest.raises(ValueError, match="Interpolation times must be within the range"):
            ps(bad)


def test_slerp_int_time_is_a_single_rotation():
    ps = putar.Slerp([0, 2], PR.from_quat(QUATS[:2]))
    r = ps(1)
    assert r.single
    assert same_bits(r.as_quat(), ps(np.array([1.0])).as_quat()[0])


def test_single_euler_rejects_what_scipy_rejects():
    r = PR.from_quat(QUATS[0])
    for f, g in [
        (lambda R: R.from_euler("xyw", [1, 2, 3]), None),
        (lambda R: R.from_euler("xYz", [1.0, 2.0, 3.0]), None),
        (lambda R: R.from_euler("xxy", np.array([1.0, 2.0, 3.0])), None),
        (lambda R: R.from_euler("xyz", np.array([1.0, 2.0])), None),
    ]:
        for R in (PR, SR):
            with pytest.raises((ValueError, TypeError)) as ei:
                f(R)
            if R is PR:
                ours = (ei.type, str(ei.value))
            else:
                assert (ei.type, str(ei.value)) == ours
    for seq in ("xy", "abc", "zzx", "xyzx"):
        with pytest.raises(ValueError) as ours:
            r.as_euler(seq)
        with pytest.raises(ValueError) as theirs:
            SR.from_quat(QUATS[0]).as_euler(seq)
        assert str(ours.value) == str(theirs.value)


def test_non_finite_single_inputs_give_nan_like_the_batch_path():
    r = PR.from_euler("xyz", [np.nan, 0.0, 1.0])
    assert same_bits(r.as_quat(), PR.from_euler("xyz", [[np.nan, 0.0, 1.0]]).as_quat()[0])
    assert np.all(np.isnan(r.as_quat()))
    q = PR.from_quat([np.inf, 0, 0, 1])
    assert np.all(np.isnan(q.as_matrix())) and np.isnan(q.magnitude())
    assert same_bits(q.inv().as_quat(), batch_of(q).inv().as_quat()[0])


def test_rotvec_and_mrp_match_the_batch_path_and_scipy():
    vecs = np.concatenate([RNG.normal(size=(100, 3)), [[0.0, 0.0, 0.0], [np.pi, 0, 0], [1e-9, 0, 0]]])
    for v in vecs:
        for degrees in (False, True):
            x = np.degrees(v) if degrees else v
            r, rb = PR.from_rotvec(x, degrees=degrees), PR.from_rotvec(x[None], degrees=degrees)
            assert r.single
            assert same_bits(r.as_quat(), rb.as_quat()[0])
            np.testing.assert_allclose(r.as_quat(), SR.from_rotvec(x, degrees=degrees).as_quat(), atol=1e-15)
            assert same_bits(r.as_rotvec(degrees=degrees), rb.as_rotvec(degrees=degrees)[0])
        m, mb = PR.from_mrp(v), PR.from_mrp(v[None])
        assert same_bits(m.as_quat(), mb.as_quat()[0])
        np.testing.assert_allclose(m.as_quat(), SR.from_mrp(v).as_quat(), atol=1e-15)
        assert same_bits(m.as_mrp(), mb.as_mrp()[0])
        np.testing.assert_allclose(m.as_mrp(), SR.from_mrp(v).as_mrp(), atol=1e-12)
    # Lists are single inputs; a wrong length still gets scipy's message.
    assert same_bits(PR.from_rotvec([1, 2, 3]).as_quat(), PR.from_rotvec(np.array([[1.0, 2.0, 3.0]])).as_quat()[0])
    for R in (PR, SR):
        with pytest.raises(ValueError, match=r"Expected `rot_vec` to have shape \(3,\) or \(N, 3\), got \(2,\)"):
            R.from_rotvec([1.0, 2.0])


@pytest.mark.parametrize("seq", ["x", "y", "Z", "xy", "zx", "YZ", "XZ", "yx"])
def test_short_sequences_match_the_batch_path_and_scipy(seq):
    n = len(seq)
    for a in RNG.uniform(-3, 3, size=(30, n)):
        inputs = [a, list(a)] + ([float(a[0]), np.float64(a[0])] if n == 1 else [])
        want = PR.from_euler(seq, a[None, :]).as_quat()[0]
        for x in inputs:
            r = PR.from_euler(seq, x)
            assert r.single
            assert same_bits(r.as_quat(), want)
            np.testing.assert_allclose(np.abs(np.dot(r.as_quat(), SR.from_euler(seq, x).as_quat())), 1.0, atol=1e-14)
        assert same_bits(PR.from_euler(seq, np.degrees(a), degrees=True).as_quat(),
                         PR.from_euler(seq, np.degrees(a)[None, :], degrees=True).as_quat()[0])
    # Wrong angle counts and repeated axes still get scipy's messages.
    for bad_seq, bad_angles in [(seq, [0.1] * (n + 1)), (seq[0] + seq[0], [0.1, 0.2])]:
        with pytest.raises(ValueError) as ours:
            PR.from_euler(bad_seq, bad_angles)
        with pytest.raises(ValueError) as theirs:
            SR.from_euler(bad_seq, bad_angles)
        assert str(ours.value) == str(theirs.value)


def test_approx_equal_pow_identity_match_the_batch_path_and_scipy():
    for qa, qb in zip(QUATS[:50], QUATS[50:100]):
        a, b = PR.from_quat(qa), PR.from_quat(qb)
        near = PR.from_rotvec(RNG.normal(size=3) * 1e-9) * a
        sa, sb, snear = SR.from_quat(qa), SR.from_quat(qb), SR.from_quat(near.as_quat())
        for x, sx in ((b, sb), (near, snear), (a, sa)):
            for atol, degrees in ((None, False), (1e-6, False), (1e-4, True)):
                got = a.approx_equal(x, atol=atol, degrees=degrees)
                assert type(got) is np.bool_
                assert got == batch_of(a).approx_equal(batch_of(x), atol=atol, degrees=degrees)[0]
                assert got == sa.approx_equal(sx, atol=atol, degrees=degrees)
        for n in (0, 1, -1, 2, 0.5, -2.5, 3):
            p = a ** n
            assert p.single
            assert same_bits(p.as_quat(), (batch_of(a) ** n).as_quat()[0])
            assert same_rotation(p.as_quat(), (sa ** n).as_quat())
    i = PR.identity()
    assert i.single and same_bits(i.as_quat(), np.array([0.0, 0.0, 0.0, 1.0]))
    assert not PR.identity(1).single


def test_constructor_and_nested_list_matrices():
    for q in QUATS[:50]:
        raw = q * 3.0
        for normalize, copy, scalar_first in itertools.product([True, False], repeat=3):
            r = PR(raw, normalize=normalize, copy=copy, scalar_first=scalar_first)
            rb = PR(raw[None, :], normalize=normalize, copy=copy, scalar_first=scalar_first)
            assert r.single and same_bits(r.as_quat(), rb.as_quat()[0])
        m = SR.from_quat(q).as_matrix()
        for form in (m.tolist(), tuple(map(tuple, m.tolist())), list(m)):
            assert same_bits(PR.from_matrix(form).as_quat(), PR.from_matrix(m).as_quat())
    # normalize=False, copy=False keeps the caller's array, as the general path always did.
    raw = np.array([0.0, 0.0, 0.6, 0.8])
    r = PR(raw, normalize=False, copy=False)
    raw[2], raw[3] = 0.8, 0.6
    assert same_bits(r.as_quat(), np.array([0.0, 0.0, 0.8, 0.6]))
    for R in (PR, SR):
        with pytest.raises(ValueError, match="Found zero norm quaternions in `quat`."):
            R([0.0, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="Non-positive determinant"):
        PR.from_matrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]])


def _rss_bytes():
    import os

    with open(f"/proc/{os.getpid()}/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_fast_paths_do_not_leak():
    q = np.array([0.1, 0.2, 0.3, 0.9])
    v = np.array([1.0, 2.0, 3.0])
    m = SR.from_quat(q).as_matrix()
    r = PR.from_quat(q)
    s = putar.Slerp([0, 1], PR.from_quat([q, [0, 0, 0, 1]]))
    sp = putar.RotationSpline([0, 1, 2], PR.from_quat(QUATS[:3]))
    ax = np.eye(3)

    def loop(k):
        for _ in range(k):
            PR.from_matrix(m)
            PR.from_euler("xyz", v)
            PR.from_euler("z", 0.3)
            PR.from_rotvec(v)
            PR(q)
            r.as_euler("xyz")
            r.as_quat(canonical=True)
            r.as_matrix()
            r.as_rotvec()
            r.inv()
            r.magnitude()
            r.approx_equal(r)
            r ** 0.5
            s(0.25)
            PR.identity()
            PR.from_davenport(ax, "e", v)
            r.as_davenport(ax, "e")
            sp(0.5)

    loop(5_000)  # warm up allocator and caches
    before = _rss_bytes()
    loop(55_000)  # 18 calls each: about 1,000,000 calls
    growth = _rss_bytes() - before
    assert growth < 16 * 1024 * 1024, f"RSS grew by {growth / 1e6:.1f} MB over 1e6 calls"


def _orthogonal_axes(rng):
    a = rng.normal(size=3)
    b = np.cross(a, rng.normal(size=3))
    return a * 2.0, b * 0.5, np.cross(b, a) * 3.0  # not unit: the paths normalize


@pytest.mark.parametrize("order", ["e", "extrinsic", "i", "intrinsic"])
def test_davenport_matches_the_batch_path_and_scipy(order):
    rng = np.random.default_rng(5)
    for _ in range(40):
        a0, a1, a2 = _orthogonal_axes(rng)
        for axes in ([a0], [a0, a1], [a0, a1, a2]):
            n = len(axes)
            ang = rng.uniform(-3, 3, size=n)
            for degrees in (False, True):
                x = np.degrees(ang) if degrees else ang
                forms = [np.array(axes), [list(v) for v in axes]] + ([axes[0]] if n == 1 else [])
                want = PR.from_davenport(np.array(axes)[None], order, x[None], degrees=degrees).as_quat()[0]
                for f in forms:
                    r = PR.from_davenport(f, order, x, degrees=degrees)
                    assert r.single
                    assert same_bits(r.as_quat(), want)
                    assert same_rotation(r.as_quat(), SR.from_davenport(np.array(axes), order, x, degrees=degrees).as_quat())
        ax3 = np.array([a0, a1, a2])
        r = PR.from_quat(rand_quats(1)[0])
        for degrees in (False, True):
            e = r.as_davenport(ax3, order, degrees=degrees)
            eb = batch_of(r).as_davenport(ax3, order, degrees=degrees)[0]
            assert same_bits(e, eb)
            np.testing.assert_allclose(e, SR.from_quat(r.as_quat()).as_davenport(ax3, order, degrees=degrees), atol=1e-9)
    # Non-orthogonal axes and bad orders still get scipy's errors.
    for R in (PR, SR):
        with pytest.raises(ValueError, match="Consecutive axes must be orthogonal."):
            R.from_davenport([[0, 0, 1.0], [0, 1.0, 1.0]], "e", [0.1, 0.2])
        with pytest.raises(ValueError, match="Consecutive axes must be orthogonal."):
            R.from_quat([0, 0, 0, 1.0]).as_davenport([[1.0, 0, 0], [1.0, 1.0, 0], [0, 0, 1.0]], "e")
        with pytest.raises(ValueError, match="order should be"):
            R.from_davenport(np.eye(3), "xyz", [0.1, 0.2, 0.3])


def test_davenport_gimbal_lock_still_warns():
    ax = np.eye(3)
    r = PR.from_davenport(ax, "e", [0.3, np.pi / 2, 0.2])
    with pytest.warns(UserWarning, match="Gimbal lock"):
        r.as_davenport(ax, "e")


def test_spline_scalar_time_matches_the_array_path_and_scipy():
    keys = PR.from_quat(QUATS[:5])
    times = [0.0, 1.0, 2.5, 3.0, 4.5]
    ps = putar.RotationSpline(times, keys)
    ss = SRS(times, SR.from_quat(QUATS[:5]))
    for t in list(RNG.uniform(-1, 5.5, 40)) + times + [1, 3]:
        for order in (0, 1, 2):
            got = ps(t, order)
            want = ps(np.array([float(t)]), order)
            if order == 0:
                assert got.single and same_bits(got.as_quat(), want.as_quat()[0])
                assert same_rotation(got.as_quat(), ss(t).as_quat(), atol=1e-10)
            else:
                assert same_bits(got, want[0])
                np.testing.assert_allclose(got, ss(t, order), atol=1e-9)
