"""putar's extras (not in scipy): swing–twist, engine frames, engine Euler presets."""

import numpy as np
import pytest

import putar
from putar import Rotation as R

RNG = np.random.default_rng(99)


def test_swing_twist_recomposes_and_twist_is_about_axis():
    r = R.random(300, rng=1)
    axis = np.array([0.3, -0.5, 0.8])
    swing, twist = putar.swing_twist(r, axis)
    np.testing.assert_allclose((swing * twist).as_matrix(), r.as_matrix(), atol=1e-14)
    u = axis / np.linalg.norm(axis)
    tv = twist.as_rotvec()
    np.testing.assert_allclose(np.cross(tv, u), 0, atol=1e-12)  # twist ∥ axis
    # swing moves the axis without turning about it: its rotation vector is ⊥ axis.
    np.testing.assert_allclose(swing.as_rotvec() @ u, 0, atol=1e-12)
    s1, t1 = putar.swing_twist(r[0], axis)
    assert s1.single and t1.single
    with pytest.raises(ValueError):
        putar.swing_twist(r, [0, 0, 0])
    with pytest.raises(ValueError, match="shape"):
        putar.swing_twist(r, [1, 0])


@pytest.mark.parametrize("src,dst", [("unity", "unreal"), ("blender", "gltf"), ("godot", "unity"), ("unreal", "source")])
def test_frame_conversion_commutes_with_rotation(src, dst):
    r = R.random(200, rng=2)
    v = RNG.normal(size=(200, 3))
    lhs = putar.convert_frame(r, src, dst).apply(putar.convert_vectors(v, src, dst))
    rhs = putar.convert_vectors(r.apply(v), src, dst)
    np.testing.assert_allclose(lhs, rhs, atol=1e-13)
    back = putar.convert_frame(putar.convert_frame(r, src, dst), dst, src)
    np.testing.assert_allclose(back.as_matrix(), r.as_matrix(), atol=1e-15)
    # Blender → glTF is the exporter's Y-up map (x, y, z) → (x, z, −y).
    if (src, dst) == ("blender", "gltf"):
        np.testing.assert_array_equal(putar.convert_vectors([1.0, 2.0, 3.0], src, dst), [1.0, 3.0, -2.0])
    with pytest.raises(ValueError):
        putar.convert_vectors(v, "unity", "nowhere")


def test_engine_euler_presets():
    # Unity: Quaternion.Euler(90, 0, 0) is +90° about x.
    q = putar.from_engine_euler("unity", [90.0, 0.0, 0.0]).as_quat()
    np.testing.assert_allclose(q, [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=1e-15)
    # Unity composes z first, then x, then y (q = qy qx qz) in degrees.
    e = np.array([20.0, -35.0, 70.0])
    expected = R.from_euler("YXZ", e[[1, 0, 2]], degrees=True)
    np.testing.assert_allclose(putar.from_engine_euler("unity", e).as_matrix(), expected.as_matrix(), atol=1e-14)
    for engine, scale in [("unity", 60.0), ("unreal", 60.0), ("godot", 1.0), ("blender", 1.0), ("threejs", 1.0)]:
        a = RNG.uniform(-1, 1, size=(100, 3)) * scale
        r = putar.from_engine_euler(engine, a)
        back = putar.from_engine_euler(engine, putar.as_engine_euler(r, engine))
        np.testing.assert_allclose(back.as_matrix(), r.as_matrix(), atol=1e-12, err_msg=engine)
    # Orders for the radian engines.
    a = RNG.uniform(-1, 1, size=(10, 3))
    for order in ["XYZ", "ZYX", "YXZ"]:
        r = putar.from_engine_euler("godot", a, order=order)
        np.testing.assert_allclose(
            putar.from_engine_euler("godot", putar.as_engine_euler(r, "godot", order=order), order=order).as_matrix(),
            r.as_matrix(), atol=1e-12,
        )
    with pytest.raises(ValueError, match="engine"):
        putar.from_engine_euler("quake", [0, 0, 0])
    with pytest.raises(ValueError):
        putar.from_engine_euler("godot", [0, 0, 0], order="XXY")


def test_pairwise_slerp_exact_and_fast():
    a, b = R.random(500, rng=5), R.random(500, rng=6)
    t = RNG.uniform(0, 1, size=500)
    exact = putar.slerp(a, b, t)
    # Reference: a * (a⁻¹ b)^t along the shortest path (scipy-style via rotation vectors).
    rel = a.inv() * b
    ref = a * R.from_rotvec(rel.as_rotvec() * t[:, None])
    np.testing.assert_allclose(exact.as_matrix(), ref.as_matrix(), atol=1e-12)
    fast = putar.slerp(a, b, t, fast=True)
    err = (fast.inv() * exact).magnitude()
    assert err.max() < 2e-6, err.max()
    one = putar.slerp(a[0], b[0], 0.25)
    assert one.single
    np.testing.assert_allclose(one.as_matrix(), putar.slerp(a[:1], b[:1], [0.25])[0].as_matrix(), atol=1e-15)


def test_squad_and_bspline_curves():
    keys = R.random(6, rng=7)
    for i in range(6):
        assert (putar.squad(keys, float(i)).inv() * keys[i]).magnitude() < 1e-12
    u = np.linspace(0, 5, 2001)
    c = putar.squad(keys, u)
    steps = (c[:-1].inv() * c[1:]).magnitude()
    assert steps.max() < 20 * np.median(steps)  # no jumps
    b = putar.bspline(keys, np.linspace(0, 3, 1001))
    bs = (b[:-1].inv() * b[1:]).magnitude()
    assert np.all(np.isfinite(bs)) and bs.max() < 20 * np.median(bs)
    with pytest.raises(ValueError):
        putar.squad(keys[0], 0.5)


def test_rotation_track_gltf():
    times = np.array([0.0, 1.0, 3.0])
    vals = R.from_rotvec([[0, 0, 0], [0, 0, 1.0], [0, 0, 2.0]])
    tr = putar.RotationTrack(times, vals, "LINEAR")
    np.testing.assert_allclose(tr(2.0).as_rotvec(), [0, 0, 1.5], atol=1e-15)
    np.testing.assert_allclose(tr([-1.0, 5.0]).as_rotvec(), [[0, 0, 0], [0, 0, 2.0]], atol=1e-15)
    st = putar.RotationTrack(times, vals, "STEP")
    np.testing.assert_allclose(st(2.9).as_rotvec(), [0, 0, 1.0], atol=1e-15)
    with pytest.raises(ValueError, match="increasing"):
        putar.RotationTrack([0.0, 0.0, 1.0], vals)
    with pytest.raises(ValueError, match="interpolation"):
        putar.RotationTrack(times, vals, "BEZIER")


@pytest.mark.parametrize("bits,max_deg", [(32, 0.152), (48, 0.0047), (64, 0.000147)])
def test_smallest_three_compression(bits, max_deg):
    r = R.random(20000, rng=bits)
    packed = putar.compress(r, bits)
    assert packed.dtype == {32: np.uint32, 48: np.uint16, 64: np.uint64}[bits]
    back = putar.decompress(packed, bits)
    err = np.degrees((back.inv() * r).magnitude())
    assert err.max() <= max_deg * 1.0001, err.max()
    assert err.max() > max_deg / 20  # the quantisation is really there
    one = putar.decompress(putar.compress(r[3], bits), bits)
    assert one.single and np.degrees((one.inv() * r[3]).magnitude()) <= max_deg
    nd = putar.compress(R.random(shape=(2, 5), rng=1), bits)
    assert putar.decompress(nd, bits).shape == (2, 5)
    with pytest.raises(ValueError, match="bits"):
        putar.compress(r, 16)


def test_decompress_rejects_invalid_patterns():
    with pytest.raises(ValueError, match="item 1"):
        putar.decompress(np.array([putar.compress(R.identity()), 0xFFFFFFFF], dtype=np.uint32), 32)
