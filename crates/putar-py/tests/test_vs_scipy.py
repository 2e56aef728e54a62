"""Differential tests: putar.Rotation / Slerp / RotationSpline against scipy on random and
adversarial inputs, method by method (scipy's results are the oracle)."""

import copy
import itertools
import pickle
import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SRS
from scipy.spatial.transform import Slerp as SS

import putar
from putar import Rotation as PR

RNG = np.random.default_rng(20261213)
N = 500
SEQS = ["".join(p) for p in itertools.permutations("xyz")] + [
    a + b + a for a in "xyz" for b in "xyz" if a != b
]
ALL_SEQS = SEQS + [s.upper() for s in SEQS]
assert len(ALL_SEQS) == 24


def rand_quat(n=N, rng=RNG):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def same_rotation(qa, qb, atol=1e-12):
    """Quaternions equal up to sign, elementwise over the leading axes."""
    qa, qb = np.asarray(qa), np.asarray(qb)
    d = np.minimum(np.abs(qa - qb).max(axis=-1), np.abs(qa + qb).max(axis=-1))
    return np.all(d <= atol), d.max() if d.size else 0.0


def adversarial_quats():
    h = np.sqrt(0.5)
    base = [
        [0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [h, 0, 0, h], [0, h, 0, h],
        [0, 0, h, h], [h, h, 0, 0], [0.5, 0.5, 0.5, 0.5], [1e-9, 0, 0, 1], [1, 1e-9, 0, 0],
        [-0.5, 0.5, -0.5, -0.5],
    ]
    near_half = np.concatenate([rand_quat(50)[:, :3], np.full((50, 1), 1e-9)], axis=1)
    return np.concatenate([np.array(base, dtype=float), near_half])


# ---------------------------------------------------------------- quaternion / matrix


def test_tiny_and_huge_norms_are_normalized_where_scipy_fails():
    # scipy squares the components: 1e-300 underflows to a "zero norm" error and 3e200 overflows
    # to a silent [0, 0, 0, 0]. putar rescales first and returns the right unit quaternion.
    with pytest.raises(ValueError, match="zero norm"):
        SR.from_quat([1e-300, 0, 0, 1e-300])
    assert np.all(SR.from_quat([3e200, 1e200, 0, 2e200]).as_quat() == 0)
    np.testing.assert_allclose(PR.from_quat([1e-300, 0, 0, 1e-300]).as_quat(), [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=1e-16)
    np.testing.assert_allclose(PR.from_quat([3e200, 1e200, 0, 2e200]).as_quat(), np.array([3, 1, 0, 2]) / np.sqrt(14), atol=1e-16)
    np.testing.assert_allclose(PR.from_quat([5e-324, 0, 0, 0]).as_quat(), [1, 0, 0, 0])


@pytest.mark.parametrize("scalar_first", [False, True])
@pytest.mark.parametrize("canonical", [False, True])
def test_quat_round_trip(scalar_first, canonical):
    q = np.concatenate([rand_quat() * 3.7, adversarial_quats()])
    a = PR.from_quat(q, scalar_first=scalar_first).as_quat(canonical=canonical, scalar_first=scalar_first)
    b = SR.from_quat(q, scalar_first=scalar_first).as_quat(canonical=canonical, scalar_first=scalar_first)
    np.testing.assert_allclose(a, b, atol=1e-15, rtol=0)


def test_as_matrix_random_and_adversarial():
    q = np.concatenate([rand_quat(), adversarial_quats()])
    np.testing.assert_allclose(PR.from_quat(q).as_matrix(), SR.from_quat(q).as_matrix(), atol=2e-16 * 4, rtol=0)


def test_from_matrix_random_near_180_and_non_orthogonal():
    mats = SR.from_quat(rand_quat()).as_matrix()
    # Near-180° rotations: trace ≈ −1 (the case naive conversions get wrong).
    axes = RNG.normal(size=(200, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.pi - np.logspace(-12, -1, 200)
    near180 = SR.from_rotvec(axes * angles[:, None]).as_matrix()
    exact180 = SR.from_rotvec(axes * np.pi).as_matrix()
    noisy = mats[:100] + RNG.normal(scale=1e-3, size=(100, 3, 3))
    scaled = mats[100:150] * 2.5
    for m in [mats, near180, exact180, noisy, scaled]:
        ok, err = same_rotation(PR.from_matrix(m).as_quat(), SR.from_matrix(m).as_quat(), atol=1e-12)
        assert ok, err
    ok, err = same_rotation(
        PR.from_matrix(mats, assume_valid=True).as_quat(), SR.from_matrix(mats, assume_valid=True).as_quat()
    )
    assert ok, err


def test_from_matrix_same_sign_as_scipy():
    # Not just the same rotation: the same quaternion, sign included (scipy's Shepperd rule),
    # for random, near-180° and exact 180° rotation matrices, checked and assume_valid.
    # Its own generator: drawing from the shared RNG would change the later tests' inputs.
    rng = np.random.default_rng(20261213)
    axes = rng.normal(size=(300, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    near180 = SR.from_rotvec(axes * (np.pi - np.logspace(-12, -1, 300))[:, None]).as_matrix()
    mats = np.concatenate([SR.from_quat(rand_quat(rng=rng)).as_matrix(), near180, SR.from_rotvec(axes * np.pi).as_matrix()])
    for assume_valid in [False, True]:
        got = PR.from_matrix(mats, assume_valid=assume_valid).as_quat()
        want = SR.from_matrix(mats, assume_valid=assume_valid).as_quat()
        np.testing.assert_allclose(got, want, atol=1e-12, rtol=0)


def test_rotvec_mrp():
    rv = np.concatenate([
        RNG.normal(size=(N, 3)),
        RNG.normal(size=(50, 3)) * 1e-9,
        np.array([[np.pi, 0, 0], [0, -np.pi, 0], [0, 0, 0], [1e-300, 0, 0]]),
        RNG.normal(size=(50, 3)) * 20,
    ])
    for deg in [False, True]:
        a = PR.from_rotvec(rv, degrees=deg)
        b = SR.from_rotvec(rv, degrees=deg)
        assert same_rotation(a.as_quat(), b.as_quat(), 1e-14)[0]
        np.testing.assert_allclose(a.as_rotvec(degrees=deg), b.as_rotvec(degrees=deg), atol=1e-12, rtol=1e-13)
    q = np.concatenate([rand_quat(), adversarial_quats()])
    np.testing.assert_allclose(PR.from_quat(q).as_mrp(), SR.from_quat(q).as_mrp(), atol=1e-15, rtol=1e-13)
    p = RNG.normal(size=(N, 3)) * 2
    assert same_rotation(PR.from_mrp(p).as_quat(), SR.from_mrp(p).as_quat(), 1e-15)[0]


# ---------------------------------------------------------------- Euler / Davenport


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_euler_all_sequences(seq):
    angles = RNG.uniform(-np.pi, np.pi, size=(N, 3))
    a = PR.from_euler(seq, angles)
    b = SR.from_euler(seq, angles)
    assert same_rotation(a.as_quat(), b.as_quat(), 1e-15)[0]
    q = rand_quat()
    np.testing.assert_allclose(PR.from_quat(q).as_euler(seq), SR.from_quat(q).as_euler(seq), atol=1e-12, rtol=0)
    np.testing.assert_allclose(
        PR.from_quat(q).as_euler(seq, degrees=True), SR.from_quat(q).as_euler(seq, degrees=True), atol=1e-10
    )


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_euler_gimbal_lock(seq):
    proper = seq[0].lower() == seq[2].lower()
    mids = [0.0, np.pi, 1e-9, np.pi - 1e-9] if proper else [np.pi / 2, -np.pi / 2, np.pi / 2 - 1e-9]
    angles = np.array([[0.3, m, -1.1] for m in mids])
    q = SR.from_euler(seq, angles).as_quat()
    with warnings.catch_warnings(record=True) as wp:
        warnings.simplefilter("always")
        a = PR.from_quat(q).as_euler(seq)
    with warnings.catch_warnings(record=True) as ws:
        warnings.simplefilter("always")
        b = SR.from_quat(q).as_euler(seq)
    assert [str(w.message) for w in wp] == [str(w.message) for w in ws]
    assert len(wp) == 1 and "Gimbal lock" in str(wp[0].message)
    np.testing.assert_allclose(a, b, atol=1e-7)
    # Reconstruction is exact either way.
    assert same_rotation(PR.from_euler(seq, a).as_quat(), q, 1e-7)[0]


@pytest.mark.parametrize("seq", ["x", "Y", "xy", "ZX"])
def test_euler_short_sequences(seq):
    angles = RNG.uniform(-3, 3, size=(20, len(seq)))
    assert same_rotation(PR.from_euler(seq, angles).as_quat(), SR.from_euler(seq, angles).as_quat(), 1e-15)[0]
    assert same_rotation(PR.from_euler(seq, angles[0]).as_quat(), SR.from_euler(seq, angles[0]).as_quat())[0]


@pytest.mark.parametrize("order", ["e", "i"])
def test_davenport_random_axes(order):
    q = rand_quat(200)
    for _ in range(10):
        n1 = RNG.normal(size=3)
        n1 /= np.linalg.norm(n1)
        n2 = np.cross(n1, RNG.normal(size=3))
        n2 /= np.linalg.norm(n2)
        t = RNG.uniform(-3, 3)
        n3 = np.cos(t) * n1 + np.sin(t) * np.cross(n1, n2)
        axes = np.array([n1, n2, n3])
        a = PR.from_quat(q).as_davenport(axes, order)
        b = SR.from_quat(q).as_davenport(axes, order)
        np.testing.assert_allclose(a, b, atol=1e-10)
        ang = RNG.uniform(-3, 3, size=(200, 3))
        assert same_rotation(
            PR.from_davenport(axes, order, ang).as_quat(), SR.from_davenport(axes, order, ang).as_quat(), 1e-14
        )[0]


# ---------------------------------------------------------------- operations


def test_apply_compose_inv_pow_magnitude():
    qa, qb = rand_quat(), rand_quat()
    v = RNG.normal(size=(N, 3)) * 10
    pa, pb, sa, sb = PR.from_quat(qa), PR.from_quat(qb), SR.from_quat(qa), SR.from_quat(qb)
    for inverse in [False, True]:
        np.testing.assert_allclose(pa.apply(v, inverse), sa.apply(v, inverse), atol=1e-13)
        np.testing.assert_allclose(pa.apply(v[0], inverse), sa.apply(v[0], inverse), atol=1e-13)
        np.testing.assert_allclose(pa[0].apply(v, inverse), sa[0].apply(v, inverse), atol=1e-13)
    assert same_rotation((pa * pb).as_quat(), (sa * sb).as_quat(), 1e-15)[0]
    assert same_rotation((pa[3] * pb).as_quat(), (sa[3] * sb).as_quat(), 1e-15)[0]
    assert same_rotation(pa.inv().as_quat(), sa.inv().as_quat(), 0)[0]
    np.testing.assert_allclose(pa.magnitude(), sa.magnitude(), atol=1e-15)
    for n in [0, 1, -1, 2, 0.5, -2.5, 7.3]:
        assert same_rotation((pa**n).as_quat(), (sa**n).as_quat(), 1e-13)[0], n
    np.testing.assert_array_equal(pa.approx_equal(pb), sa.approx_equal(sb))
    close = PR.from_rotvec(pa.as_rotvec() + 1e-9)
    np.testing.assert_array_equal(pa.approx_equal(close, atol=1e-6), sa.approx_equal(SR.from_quat(close.as_quat()), atol=1e-6))


def test_nd_shapes_and_broadcasting():
    q = rand_quat(24).reshape(2, 3, 4, 4)
    v = RNG.normal(size=(3, 4, 3))
    p, s = PR.from_quat(q), SR.from_quat(q)
    assert p.shape == s.shape == (2, 3, 4)
    np.testing.assert_allclose(p.apply(v), s.apply(v), atol=1e-13)
    np.testing.assert_allclose(p.as_matrix(), s.as_matrix(), atol=1e-15)
    np.testing.assert_allclose(p.as_euler("zyx"), s.as_euler("zyx"), atol=1e-12)
    other = rand_quat(4)
    assert same_rotation((p * PR.from_quat(other)).as_quat(), (s * SR.from_quat(other)).as_quat(), 1e-15)[0]
    assert p[1][2].shape == s[1][2].shape == (4,)
    assert p[[1, 0]].shape == s[[1, 0]].shape == (2, 3, 4)
    assert p[0][0][0].single and s[0][0][0].single
    assert p[0, 0, 0].shape == s[0, 0, 0].shape == (3, 3, 4)
    for axis in [None, 0, 1, (0, 2), -1]:
        a = p.mean(axis=axis).as_matrix()
        b = s.mean(axis=axis).as_matrix()
        np.testing.assert_allclose(a, b, atol=1e-12)
    w = RNG.uniform(0.1, 2, size=(2, 3, 4))
    np.testing.assert_allclose(p.mean(weights=w).as_matrix(), s.mean(weights=w).as_matrix(), atol=1e-12)


def test_float32_and_integer_inputs():
    q32 = rand_quat().astype(np.float32)
    a, b = PR.from_quat(q32), SR.from_quat(q32)
    assert a.as_quat().dtype == b.as_quat().dtype == np.float64
    np.testing.assert_allclose(a.as_quat(), b.as_quat(), atol=1e-15)
    v32 = RNG.normal(size=(N, 3)).astype(np.float32)
    np.testing.assert_allclose(a.apply(v32), b.apply(v32), atol=1e-12)
    m32 = b.as_matrix().astype(np.float32)
    assert same_rotation(PR.from_matrix(m32).as_quat(), SR.from_matrix(m32).as_quat(), 1e-12)[0]
    e32 = RNG.uniform(-3, 3, size=(N, 3)).astype(np.float32)
    assert same_rotation(PR.from_euler("xyz", e32).as_quat(), SR.from_euler("xyz", e32).as_quat(), 1e-15)[0]
    assert same_rotation(PR.from_quat([0, 0, 1, 1]).as_quat(), SR.from_quat([0, 0, 1, 1]).as_quat(), 0)[0]


def test_empty_arrays():
    e = np.zeros((0, 4))
    p, s = PR.from_quat(e), SR.from_quat(e)
    assert len(p) == len(s) == 0
    assert p.as_matrix().shape == s.as_matrix().shape == (0, 3, 3)
    assert p.as_euler("xyz").shape == s.as_euler("xyz").shape == (0, 3)
    assert p.as_rotvec().shape == (0, 3) and p.magnitude().shape == (0,)
    assert (p * PR.identity()).shape == (s * SR.identity()).shape == (0,)
    assert p.apply(np.zeros((0, 3))).shape == s.apply(np.zeros((0, 3))).shape
    assert PR.from_matrix(np.zeros((0, 3, 3))).shape == (0,)
    assert PR.from_euler("xyz", np.zeros((0, 3))).shape == (0,)
    assert PR.concatenate([p, PR.from_quat(rand_quat(2))]).shape == (2,)


def test_align_vectors_random_weighted_antiparallel():
    for k in range(20):
        truth = SR.random(rng=k)
        b = RNG.normal(size=(6, 3))
        a = truth.apply(b) + RNG.normal(scale=0.01, size=(6, 3))
        w = RNG.uniform(0.1, 3, size=6)
        pa = PR.align_vectors(a, b, w, return_sensitivity=True)
        sa = SR.align_vectors(a, b, w, return_sensitivity=True)
        assert same_rotation(pa[0].as_quat(), sa[0].as_quat(), 1e-12)[0]
        assert abs(pa[1] - sa[1]) < 1e-10
        np.testing.assert_allclose(pa[2], sa[2], rtol=1e-9, atol=1e-12)
    # Single pair, antiparallel and nearly antiparallel.
    for b in [[-1, 0, 0], [-1, 1e-9, 0], [0, 0, -2], [0.6, -0.8, 1e-12]]:
        a = [1.0, 0.0, 0.0] if b[0] != 0.6 else [-0.6, 0.8, 0.0]
        rp, _ = PR.align_vectors([a], [b])
        rs, _ = SR.align_vectors([a], [b])
        unit_a = np.asarray(a) / np.linalg.norm(a)
        np.testing.assert_allclose(rp.apply(b) / np.linalg.norm(b), unit_a, atol=1e-9)
        np.testing.assert_allclose(rs.apply(b) / np.linalg.norm(b), unit_a, atol=1e-9)
    # Primary (infinite weight) plus secondary.
    a = [[0, 0, 1], [1, 0.01, 0]]
    b = [[1, 0, 0], [0, 1, 0]]
    rp, ep = PR.align_vectors(a, b, [np.inf, 1])
    rs, es = SR.align_vectors(a, b, [np.inf, 1])
    assert same_rotation(rp.as_quat(), rs.as_quat(), 1e-12)[0] and abs(ep - es) < 1e-12


def test_slerp_and_spline():
    times = np.sort(RNG.uniform(0, 10, size=8))
    times[0], times[-1] = 0.0, 10.0
    q = rand_quat(8)
    t = np.concatenate([RNG.uniform(0, 10, size=1000), times])
    a = putar.Slerp(times, PR.from_quat(q))(t)
    b = SS(times, SR.from_quat(q))(t)
    assert same_rotation(a.as_quat(), b.as_quat(), 1e-12)[0]
    assert putar.Slerp(times, PR.from_quat(q))(5.0).single
    np.testing.assert_array_equal(putar.Slerp(times, PR.from_quat(q)).times, times)
    sp = putar.RotationSpline(times, PR.from_quat(q))
    ss = SRS(times, SR.from_quat(q))
    t2 = np.concatenate([t, [-1.0, 11.0]])
    assert same_rotation(sp(t2).as_quat(), ss(t2).as_quat(), 1e-9)[0]
    np.testing.assert_allclose(sp(t2, 1), ss(t2, 1), atol=1e-8)
    np.testing.assert_allclose(sp(t2, 2), ss(t2, 2), atol=1e-6)


def test_random_stream_identity_groups():
    for seed in [0, 1, 12345]:
        np.testing.assert_array_equal(PR.random(7, rng=seed).as_quat(), SR.random(7, rng=seed).as_quat())
        np.testing.assert_array_equal(
            PR.random(rng=np.random.default_rng(seed)).as_quat(), SR.random(rng=np.random.default_rng(seed)).as_quat()
        )
    assert PR.identity(shape=(2, 3)).shape == (2, 3)
    for g in ["I", "O", "T", "D5", "C7"]:
        a, b = PR.create_group(g), SR.create_group(g)
        assert len(a) == len(b)
        # Same set of rotations (order may differ).
        d = np.abs(a.as_quat(canonical=True)[:, None, :] - b.as_quat(canonical=True)[None, :, :]).max(axis=2)
        assert np.all(d.min(axis=1) < 1e-12)
    g = PR.create_group("O")
    r = PR.from_quat(rand_quat(50))
    np.testing.assert_allclose(
        r.reduce(g).magnitude(), SR.from_quat(r.as_quat()).reduce(SR.create_group("O")).magnitude(), atol=1e-12
    )


def test_container_protocol_pickle_repr():
    q = rand_quat(5)
    p, s = PR.from_quat(q), SR.from_quat(q)
    assert repr(p) == repr(s)
    assert repr(p[0]) == repr(s[0])
    for r in [p, p[2]]:
        back = pickle.loads(pickle.dumps(r))
        np.testing.assert_array_equal(back.as_quat(), r.as_quat())
        assert back.single == r.single
        np.testing.assert_array_equal(copy.deepcopy(r).as_quat(), r.as_quat())
    assert [x.as_quat().tolist() for x in p] == [x.as_quat().tolist() for x in s]
    p2 = PR.from_quat(q)
    p2[1:3] = PR.identity(2)
    s2 = SR.from_quat(q)
    s2[1:3] = SR.identity(2)
    np.testing.assert_array_equal(p2.as_quat(), s2.as_quat())
    mask = np.array([True, False, True, False, True])
    np.testing.assert_array_equal(p[mask].as_quat(), s[mask].as_quat())
    np.testing.assert_array_equal(p[[4, 0]].as_quat(), s[[4, 0]].as_quat())
