//! Adversarial inputs on purpose: exact and nearly exact half turns, matrices with trace ≈ −1,
//! vectors 1e-7 rad from antiparallel, angles of 1e-8, quaternions of norm 1e-20 and 1e20,
//! subnormals, NaN and ±Inf into every public function of the core. Nothing may panic; checked
//! constructors must return the right `Error` variant; NaN in must give NaN out.
//!
//! Every test runs in f32 and f64. Tolerances are multiples of the type's ε (f32 1.19e-7,
//! f64 2.22e-16) unless a bound from the issue is tested (those are stated as numbers).

use putar::{Error, Matrix3, Matrix4, Quaternion, Real, Vector3};
use std::f64::consts::PI;

fn v<T: Real>(x: f64, y: f64, z: f64) -> Vector3<T> {
    Vector3::new(T::from_f64(x), T::from_f64(y), T::from_f64(z))
}

fn eps<T: Real>(k: f64) -> T {
    T::from_f64(k * T::EPSILON.to_f64())
}

fn is_f32<T: Real>() -> bool {
    core::mem::size_of::<T>() == 4
}

trait Name {
    const NAME: &'static str;
}
impl<T: Real> Name for T {
    const NAME: &'static str = if core::mem::size_of::<T>() == 4 { "f32" } else { "f64" };
}

/// Rotation angle between q and r (±q alike), measured in f64.
fn angle_f64<T: Real>(q: Quaternion<T>, r: Quaternion<T>) -> f64 {
    let rel = q.cast::<f64>().normalize().conjugate() * r.cast::<f64>().normalize();
    2.0 * rel.xyz().length().atan2(rel.w.abs())
}

#[macro_use]
mod common;
use common::{axes_and_diagonals, Rng};

// ---------------------------------------------------------------------------------------------
// Half turns
// ---------------------------------------------------------------------------------------------

/// 180° about each axis and each diagonal: the matrix round trip is exact. For the coordinate
/// axes every bit comes back; for diagonals (components ±√½, ±√⅓, not representable) w comes
/// back exactly 0 and x, y, z within 2 ulps.
fn half_turns<T: Real>() {
    for axis in axes_and_diagonals::<T>() {
        let q = Quaternion::pure(axis);
        let m = q.to_mat3();
        assert!((m.trace() + T::ONE).abs() <= eps::<T>(16.0), "trace of a half turn is −1");
        let back = Quaternion::from_mat3(&m);
        assert_eq!(back.w, T::ZERO, "w of a half turn about {axis:?} must be exactly 0");
        let d = (back - q).max_abs().min((back + q).max_abs());
        assert!(d <= eps::<T>(2.0), "half turn about {axis:?}: {back} vs ±{q}");
        // And the matrix of the result is the same matrix.
        assert!(back.to_mat3().abs_diff_eq(m, eps::<T>(4.0)));
        // The same through the checked and the nearest-rotation paths.
        let checked = Quaternion::try_from_mat3(&m).unwrap();
        assert!(angle_f64(checked, q) <= 4.0 * eps::<T>(1.0).to_f64());
        let nearest = Quaternion::from_mat3_nearest(&m).unwrap();
        assert!(angle_f64(nearest, q) <= 8.0 * eps::<T>(1.0).to_f64(), "{nearest} vs {q}");
    }
    // The coordinate axes, built directly as the matrices diag(±1): bit-exact.
    let (o, l) = (T::ZERO, T::ONE);
    for (d, expect) in [
        ([l, -l, -l], Quaternion::from_xyzw(l, o, o, o)),
        ([-l, l, -l], Quaternion::from_xyzw(o, l, o, o)),
        ([-l, -l, l], Quaternion::from_xyzw(o, o, l, o)),
    ] {
        let m = Matrix3::from_diagonal(Vector3::new(d[0], d[1], d[2]));
        assert_eq!(Quaternion::from_mat3(&m), expect);
        assert_eq!(expect.to_mat3(), m);
    }
}
both!(half_turn_matrix_round_trip_about_axes_and_diagonals, half_turns);

/// Rotating by an exact half turn about each axis and diagonal: v ↦ 2(u·v)u − v.
fn half_turn_rotation<T: Real>() {
    let p = v::<T>(0.3, -1.7, 2.9);
    for u in axes_and_diagonals::<T>() {
        let got = Quaternion::pure(u) * p;
        let want = u * (T::TWO * u.dot(p)) - p;
        assert!(got.abs_diff_eq(want, eps::<T>(16.0)), "{got:?} vs {want:?}");
        let back = Quaternion::pure(u).to_axis_angle();
        assert!(back.0.abs_diff_eq(u, eps::<T>(2.0)) || back.0.abs_diff_eq(-u, eps::<T>(2.0)));
        assert!((back.1 - T::PI).abs() <= eps::<T>(4.0));
    }
}
both!(half_turn_rotates_vectors_and_reports_pi, half_turn_rotation);

/// Matrices with trace within 1e-2..1e-12 of −1 (rotations by π − δ): from_mat3 keeps the
/// rotation within a few ulps (the non-trace Shepperd branch never divides by a small number).
fn trace_near_minus_one<T: Real>() {
    let mut rng = Rng(7);
    let mut worst: f64 = 0.0;
    for i in 0..2000 {
        let axis = rng.unit_vec();
        let delta = 10f64.powf(-2.0 - 10.0 * (i as f64) / 2000.0);
        let q = Quaternion::<f64>::from_axis_angle(axis, PI - delta).cast::<T>().normalize();
        let m = q.to_mat3();
        assert!((m.trace() + T::ONE).abs().to_f64() <= 1e-3 + 8.0 * eps::<T>(1.0).to_f64());
        let back = Quaternion::from_mat3(&m);
        // Compare the reconstructed rotation with q measured in f64.
        worst = worst.max(angle_f64(back, q));
    }
    let bound = if is_f32::<T>() { 1e-6 } else { 1e-14 };
    eprintln!("from_mat3 with trace ≈ −1 ({}): worst {worst:e} rad", T::NAME);
    assert!(worst <= bound, "worst angle error with trace ≈ −1: {worst:e} rad");
}
both!(matrices_with_trace_near_minus_one, trace_near_minus_one);

// ---------------------------------------------------------------------------------------------
// Nearly antiparallel vectors
// ---------------------------------------------------------------------------------------------

/// f64 reference for the from-to rotation of the *same* (possibly f32) input values:
/// axis a × b, angle atan2(|a × b|, a·b), all in f64 (f32 inputs are exact in f64).
fn from_to_reference<T: Real>(a: Vector3<T>, b: Vector3<T>) -> Quaternion<f64> {
    let (a, b) = (a.cast::<f64>(), b.cast::<f64>());
    // a·b − c·d with the rounding errors of both products added back (FMA gives them
    // exactly), so the cross product of nearly antiparallel f64 vectors keeps its digits.
    let dop = |a: f64, b: f64, c: f64, d: f64| {
        let (p1, p2) = (a * b, c * d);
        (p1 - p2) + (a.mul_add(b, -p1) - c.mul_add(d, -p2))
    };
    let c = Vector3::new(dop(a.y, b.z, a.z, b.y), dop(a.z, b.x, a.x, b.z), dop(a.x, b.y, a.y, b.x));
    let angle = c.length().atan2(a.dot(b));
    Quaternion::from_axis_angle(c.normalize(), angle)
}

/// Vectors 1e-7 rad (and 1e-6, 3e-8) from antiparallel: from_to_rotation is within 1e-6 rad
/// of the exact rotation in f32 (1e-14 in f64), the exact one computed in f64 from the same
/// input values.
fn near_antiparallel<T: Real>() {
    let mut rng = Rng(11);
    let mut worst: f64 = 0.0;
    let mut worst_image: f64 = 0.0;
    for i in 0..3000 {
        let a = rng.unit_vec();
        let perp = a.any_orthonormal();
        let spin = Quaternion::from_axis_angle(a, 2.0 * PI * rng.uniform());
        let perp = spin * perp;
        let delta = [1e-7, 1e-6, 3e-8][i % 3];
        let scale = [1.0, 1e-3, 250.0][(i / 3) % 3];
        let b = -(Quaternion::from_axis_angle(perp, delta) * a) * scale;
        let (af, bf) = (a.cast::<T>(), b.cast::<T>());
        let reference = from_to_reference(af, bf);
        if reference.is_nan() {
            continue; // rounding made them exactly antiparallel; covered below
        }
        let q = Quaternion::from_to_rotation(af, bf);
        let err = angle_f64(q.cast::<f64>(), reference);
        worst = worst.max(err);
        // And the image of a lies along b.
        let image = q.cast::<f64>().normalize() * af.cast::<f64>().normalize();
        worst_image = worst_image.max(image.angle_between(bf.cast::<f64>()));
    }
    let bound = if is_f32::<T>() { 1e-6 } else { 1e-14 };
    eprintln!("from_to near antiparallel ({}): worst {worst:e} rad, image {worst_image:e} rad", T::NAME);
    assert!(worst <= bound, "from_to_rotation near antiparallel: worst error {worst:e} rad");
    assert!(worst_image <= bound, "q a vs b near antiparallel: worst {worst_image:e} rad");
    // Exactly antiparallel: a deterministic 180° turn about a perpendicular axis.
    for a in axes_and_diagonals::<T>() {
        let a = a * T::from_f64(3.0);
        let q = Quaternion::from_to_rotation(a, -a);
        assert_eq!(q.w, T::ZERO);
        assert!(q.xyz().dot(a).abs() <= eps::<T>(8.0));
        assert!((q * a).abs_diff_eq(-a, eps::<T>(16.0)));
        assert_eq!(q, Quaternion::from_to_rotation(a, -a), "deterministic");
    }
}
both!(from_to_rotation_1e_7_rad_from_antiparallel, near_antiparallel);

/// Nearly parallel vectors (1e-7 rad apart) and huge/tiny magnitudes, through both the plain
/// and the checked constructor.
fn from_to_magnitudes<T: Real>() {
    let a = v::<T>(0.6, -0.8, 0.0);
    let b = v::<T>(0.0, 0.6, 0.8);
    let want = from_to_reference(a, b);
    let scales = if is_f32::<T>() { [1e-30, 1e-12, 1e12, 1e30] } else { [1e-300, 1e-150, 1e150, 1e300] };
    for &sa in &scales {
        for &sb in &scales {
            let (aa, bb) = (a * T::from_f64(sa), b * T::from_f64(sb));
            for q in [Quaternion::from_to_rotation(aa, bb), Quaternion::try_from_to_rotation(aa, bb).unwrap()]
            {
                assert!(angle_f64(q.cast::<f64>(), want) <= 16.0 * T::EPSILON.to_f64(), "{sa} {sb}: {q}");
            }
        }
    }
    let near = Quaternion::<f64>::from_axis_angle(Vector3::Z, 1e-7) * a.cast::<f64>();
    let q = Quaternion::from_to_rotation(a, near.cast::<T>());
    let reference = from_to_reference(a, near.cast::<T>());
    assert!(angle_f64(q.cast::<f64>(), reference) <= 8.0 * T::EPSILON.to_f64());
}
both!(from_to_rotation_any_magnitude_and_nearly_parallel, from_to_magnitudes);

/// Acute, obtuse and nearly opposite pairs with |a|, |b| each scaled by every power of two
/// 2^-k…2^k that keeps the vectors normal (f32: k = 120, f64: k = 1000): the result is unit
/// and within 16ε (2e-6 rad for the nearly opposite f32 pair) of the f64 reference. (The f64
/// fast path once let |a|²|b|² up to 1e290 through, where its norm² ~ (|a||b|)⁴ overflows:
/// obtuse pairs of length ~1e70 came out as the zero quaternion, ~1e-70 as NaN.)
fn from_to_every_magnitude<T: Real>() {
    let k = if is_f32::<T>() { 120 } else { 1000 };
    let pairs = [
        (v::<T>(1.0, 0.0, 0.0), v::<T>(-0.5, 0.866, 0.0)),
        (v::<T>(0.6, -0.8, 0.0), v::<T>(0.0, 0.6, 0.8)),
        (v::<T>(0.0, 0.0, 1.0), v::<T>(0.3, 0.1, 0.9)),
        (v::<T>(1.0, 2.0, 3.0), v::<T>(-1.0, -2.0, -2.9)),
    ];
    for (i, &(a, b)) in pairs.iter().enumerate() {
        let want = from_to_reference(a, b);
        let tol = if i == 3 && is_f32::<T>() { 2e-6 } else { 16.0 * T::EPSILON.to_f64() };
        for ea in (-k..=k).step_by(7) {
            for eb in [-k, -k / 2, -1, 0, 3, k / 2, k] {
                let (sa, sb) = (T::from_f64(2f64.powi(ea)), T::from_f64(2f64.powi(eb)));
                let q = Quaternion::from_to_rotation(a * sa, b * sb);
                let err = angle_f64(q.cast::<f64>(), want);
                let len = q.cast::<f64>().length();
                assert!(
                    err <= tol && (len - 1.0).abs() <= 8.0 * T::EPSILON.to_f64(),
                    "pair {i}, 2^{ea}, 2^{eb}: {q}"
                );
            }
        }
    }
}
both!(from_to_rotation_unit_and_accurate_at_every_magnitude, from_to_every_magnitude);

// ---------------------------------------------------------------------------------------------
// Tiny angles
// ---------------------------------------------------------------------------------------------

/// Rotations by 1e-8 rad keep their angle and axis to full relative precision.
fn tiny_angles<T: Real>() {
    let tiny = T::from_f64(1e-8);
    let rel = eps::<T>(8.0);
    for axis in axes_and_diagonals::<T>() {
        let q = Quaternion::from_axis_angle(axis, tiny);
        assert!(((q.angle() - tiny) / tiny).abs() <= rel, "angle {} of a 1e-8 turn", q.angle());
        let (ax, an) = q.to_axis_angle();
        assert!(ax.abs_diff_eq(axis, eps::<T>(4.0)) && ((an - tiny) / tiny).abs() <= rel);
        let rv = q.to_rotation_vector();
        assert!((rv - axis * tiny).length() <= tiny * rel);
        let back = Quaternion::from_rotation_vector(axis * tiny);
        assert!(back.abs_diff_eq(q, eps::<T>(2.0)) && (back.xyz() - q.xyz()).length() <= tiny * rel);
        // ln gives θ/2 · û exactly enough; exp brings it back.
        let l = q.ln();
        assert!((l.xyz() - axis * (tiny * T::HALF)).length() <= tiny * rel);
        assert!(l.exp().abs_diff_eq(q, eps::<T>(2.0)));
        // Matrix round trip keeps the tiny angle (off-diagonal entries carry it).
        let m = q.to_mat3();
        let from_m = Quaternion::from_mat3(&m);
        assert!(((from_m.angle() - tiny) / tiny).abs() <= eps::<T>(16.0), "{}", from_m.angle());
        // Comparisons at that scale.
        assert!(((Quaternion::IDENTITY.angle_between(q) - tiny) / tiny).abs() <= rel);
        assert!(q.is_near_identity(tiny * T::from_f64(1.01)));
        assert!(!q.is_near_identity(tiny * T::from_f64(0.99)));
        assert!(q.rotation_eq(Quaternion::IDENTITY, tiny * T::from_f64(1.01)));
        // Slerp between the identity and the tiny turn: half way is a 5e-9 turn.
        let mid = Quaternion::IDENTITY.slerp(q, T::HALF);
        assert!(((mid.angle() - tiny * T::HALF) / (tiny * T::HALF)).abs() <= rel);
        // powf on the tiny turn.
        let p = q.powf(T::from_f64(3.0));
        assert!(((p.angle() - tiny * T::from_f64(3.0)) / (tiny * T::from_f64(3.0))).abs() <= rel);
        // Swing–twist about the rotation axis itself: all twist.
        let (swing, twist) = q.swing_twist(axis);
        assert!(swing.angle() <= tiny * rel && ((twist.angle() - tiny) / tiny).abs() <= rel);
        // Composing two 1e-8 turns about the same axis gives a 2e-8 turn.
        let two = T::from_f64(2e-8);
        assert!((((q * q).angle() - two) / two).abs() <= rel);
    }
    // From-to of vectors 1e-8 rad apart.
    let a = v::<T>(1.0, 0.0, 0.0);
    let b = v::<T>(1.0, 1e-8, 0.0);
    let q = Quaternion::from_to_rotation(a, b);
    assert!(((q.angle() - T::from_f64(1e-8)) / T::from_f64(1e-8)).abs() <= rel);
}
both!(angles_of_1e_8, tiny_angles);

// ---------------------------------------------------------------------------------------------
// Huge, tiny and subnormal magnitudes
// ---------------------------------------------------------------------------------------------

fn extreme_norms<T: Real>() {
    let base = Quaternion::<f64>::from_axis_angle(Vector3::new(2.0, 3.0, 6.0) / 7.0, 1.3);
    for scale in [1e-20, 1e20, 1e-30, 1e30] {
        let q = (base * scale).cast::<T>();
        let rel = eps::<T>(8.0);
        let n = q.length_scaled();
        assert!(((n.to_f64() - scale) / scale).abs() <= rel.to_f64(), "length_scaled {n} for {scale}");
        let u = q.normalize();
        assert!(u.cast::<f64>().abs_diff_eq(base, 4.0 * rel.to_f64()), "normalize at {scale}: {u}");
        assert_eq!(q.try_normalize().unwrap(), u);
        let inv = q.inverse();
        assert!(inv.is_finite(), "inverse of norm {scale} is {inv}");
        let one = (q.cast::<f64>() * inv.cast::<f64>()).normalize();
        assert!((q.cast::<f64>() * inv.cast::<f64>()).abs_diff_eq(Quaternion::IDENTITY, 4.0 * rel.to_f64()));
        assert!(one.abs_diff_eq(Quaternion::IDENTITY, 4.0 * rel.to_f64()));
        assert_eq!(q.try_inverse().unwrap(), inv);
        // Scale-free operations.
        let (axis, angle) = q.to_axis_angle();
        assert!((angle.to_f64() - 1.3).abs() <= 4.0 * rel.to_f64());
        assert!(axis.cast::<f64>().abs_diff_eq(Vector3::new(2.0, 3.0, 6.0) / 7.0, 4.0 * rel.to_f64()));
        let p = v::<T>(0.5, -1.0, 2.0);
        let s = q.sandwich(p);
        assert!(
            s.cast::<f64>().abs_diff_eq(base * p.cast::<f64>(), 16.0 * rel.to_f64()),
            "sandwich at {scale}"
        );
        let l = q.ln();
        assert!(((l.w.to_f64() - scale.ln()) / scale.ln()).abs() <= rel.to_f64(), "ln at {scale}: {l}");
        // Normalizing first makes every rotation operation work.
        assert!(u.rotation_eq(base.cast(), eps::<T>(8.0)));
    }
}
both!(quaternions_of_norm_1e_minus_20_and_1e20, extreme_norms);

fn subnormals<T: Real>() {
    // The smallest positive subnormal and one a bit larger.
    let tiny =
        if is_f32::<T>() { T::from_f64(f32::from_bits(1) as f64) } else { T::from_f64(f64::from_bits(1)) };
    let sub = tiny * T::from_f64(1000.0);
    assert!(sub.to_f64() < if is_f32::<T>() { f32::MIN_POSITIVE as f64 } else { f64::MIN_POSITIVE });
    let o = T::ZERO;
    for q in [
        Quaternion::from_xyzw(sub, o, o, o),
        Quaternion::from_xyzw(o, o, o, tiny),
        Quaternion::from_xyzw(sub, sub, o, sub),
        Quaternion::from_xyzw(o, -sub, o, o),
    ] {
        let u = q.normalize();
        assert!(u.is_finite() && (u.length() - T::ONE).abs() <= eps::<T>(4.0), "normalize {q:?} = {u:?}");
        assert_eq!(q.try_normalize().unwrap(), u);
        // Direction preserved: each component of u is the matching component of q over its norm.
        for (a, b) in q.to_array().into_iter().zip(u.to_array()) {
            assert_eq!(a == o, b == o);
            assert_eq!(a < o, b < o);
        }
        let inv = q.inverse();
        assert!(!inv.is_nan(), "inverse of subnormal {q:?} = {inv:?}");
        assert!(q.try_inverse().is_ok());
        let (axis, _) = q.to_axis_angle();
        assert!(axis.is_finite() && (axis.length() - T::ONE).abs() <= eps::<T>(4.0));
    }
    // Subnormal vectors.
    let vs = Vector3::new(sub, o, -sub);
    let n = vs.try_normalize().unwrap();
    assert!(n.abs_diff_eq(v(0.5f64.sqrt(), 0.0, -(0.5f64.sqrt())), eps::<T>(2.0)));
    let q = Quaternion::from_to_rotation(vs, Vector3::new(o, sub, o));
    let want = from_to_reference(n, Vector3::Y);
    assert!(angle_f64(q.cast::<f64>(), want) <= 16.0 * T::EPSILON.to_f64(), "{q}");
    let q2 = Quaternion::try_from_to_rotation(Vector3::new(tiny, o, o), Vector3::new(o, o, tiny)).unwrap();
    assert!((q2 * Vector3::X).abs_diff_eq(Vector3::Z, eps::<T>(8.0)));
    let q3 = Quaternion::try_from_axis_angle(Vector3::new(o, tiny, o), T::ONE).unwrap();
    assert!(q3.abs_diff_eq(Quaternion::from_rotation_y(T::ONE), eps::<T>(2.0)));
    let q4 = Quaternion::try_look_rotation(Vector3::new(tiny, o, o), Vector3::new(o, sub, o)).unwrap();
    assert!((q4 * Vector3::Z).abs_diff_eq(Vector3::X, eps::<T>(8.0)));
    // Subnormal rotation angles.
    let q5 = Quaternion::from_axis_angle(Vector3::Z, sub);
    assert!(q5.is_normalized() && q5.z > o);
    let r = Quaternion::from_rotation_vector(Vector3::new(o, o, sub));
    assert_eq!(r.w, T::ONE);
    assert!(r.z > o);
    // Rotating a subnormal vector does not blow up.
    let rotated = Quaternion::from_rotation_x(T::ONE) * vs;
    assert!(rotated.is_finite() && rotated.max_abs() <= sub * T::TWO);
}
both!(subnormal_inputs, subnormals);

// ---------------------------------------------------------------------------------------------
// NaN and ±Inf into every public function
// ---------------------------------------------------------------------------------------------

/// Calls every public function that takes quaternions, vectors, matrices or scalars with the
/// given (possibly non-finite) inputs. Returns the outputs of the value-producing operations
/// that must propagate NaN, so the caller can check them.
fn call_everything<T: Real>(q: Quaternion<T>, r: Quaternion<T>, p: Vector3<T>, s: T) -> Vec<Quaternion<T>> {
    let m = Matrix3::from_cols(p, Vector3::Y, Vector3::Z);
    let m4 = Matrix4::from_mat3_translation(m, p);
    let mut must_be_nan = Vec::new();
    // Algebra.
    let _ = (q + r, q - r, -q, q * s, q / s, q * r, q.dot(r), q.length(), q.length_squared());
    let _ = (q.length_scaled(), q.max_abs(), q.is_normalized(), q.is_pure(), q.is_finite(), q.is_nan());
    let _ = (q.try_normalize(), q.try_inverse(), q.conjugate(), q.xyz(), q.to_array(), q.to_wxyz_array());
    must_be_nan.extend([q * r, q.normalize(), q.inverse(), q.exp(), q.ln(), q.powf(T::HALF), r.powf(s)]);
    let _ = (q.canonical(), q.cast::<f32>(), q.cast::<f64>(), q.abs_diff_eq(r, s), format!("{q} {q:?}"));
    let mut a = q;
    a += r;
    a -= r;
    a *= r;
    a *= s;
    a /= s;
    let _ = (a, <[T; 4]>::from(q), Quaternion::from(q.to_array()), Quaternion::<T>::default());
    // Rotation.
    let _ = (q * p, q.rotate(p), q.inverse_rotate(p), q.sandwich(p), q.axis_x(), q.axis_y(), q.axis_z());
    must_be_nan.push(Quaternion::pure(q * Vector3::X));
    must_be_nan.push(Quaternion::pure(q.sandwich(Vector3::X)));
    // Axis–angle.
    let _ = (
        Quaternion::from_axis_angle(p.normalize(), s),
        Quaternion::try_from_axis_angle(p, s),
        q.angle(),
        q.axis(),
    );
    let _ = (q.to_axis_angle(), q.to_rotation_vector(), Quaternion::from_rotation_vector(p));
    let _ = (
        Quaternion::<T>::from_rotation_x(s),
        Quaternion::<T>::from_rotation_y(s),
        Quaternion::<T>::from_rotation_z(s),
    );
    must_be_nan.push(Quaternion::from_scalar_vector(q.angle(), q.axis()));
    must_be_nan.push(Quaternion::pure(q.to_rotation_vector()));
    // Matrices.
    let _ = (q.to_mat3(), q.to_mat4(), Matrix3::from_quat(q), Matrix4::from_quat(q));
    let _ = (Quaternion::from_mat3(&m), Quaternion::from_mat4(&m4), Quaternion::try_from_mat3(&m));
    let _ = (Quaternion::try_from_mat3_with_tolerance(&m, s), Quaternion::from_mat3_nearest(&m));
    let _ = (
        Matrix4::from_rotation_translation(q, p),
        m.transpose(),
        m.determinant(),
        m.trace(),
        m.try_inverse(),
    );
    let _ =
        (m.is_finite(), m.orthonormality_error(), m.abs_diff_eq(m, s), m.cast::<f32>(), m * p, m * m, m * s);
    let _ = (
        m + m,
        m - Matrix3::IDENTITY,
        m.row(0),
        m.col(1),
        m.get(2, 0),
        m.to_rows(),
        m.to_cols_array(),
        Matrix3::from_diagonal(p),
    );
    let _ = (Matrix3::from_cols_array(&m.to_cols_array()), Matrix3::from_rows(m.to_rows()));
    let _ = (m4.transpose(), m4.determinant(), m4.to_mat3(), m4.transform_point3(p), m4.transform_vector3(p));
    let _ = (m4 * m4, m4.get(0, 3), m4.to_cols_array(), Matrix4::from_cols_array(&m4.to_cols_array()));
    must_be_nan.push(Quaternion::from_mat3(&q.to_mat3()));
    // Construction helpers.
    let _ = (Quaternion::from_axes(p, Vector3::Y, Vector3::Z), Quaternion::look_rotation(p, Vector3::Y));
    let _ = (Quaternion::try_look_rotation(p, Vector3::Y), Quaternion::try_look_rotation(Vector3::Z, p));
    let _ = (Quaternion::from_to_rotation(p, Vector3::Y), Quaternion::from_to_rotation(Vector3::Y, p));
    let _ =
        (Quaternion::try_from_to_rotation(p, Vector3::Y), Quaternion::try_from_to_rotation(Vector3::Y, p));
    let _ = (q.angle_between(r), q.is_near_identity(s), q.rotation_eq(r, s), q.rotate_towards(r, s));
    must_be_nan.push(q.rotate_towards(r, T::HALF));
    must_be_nan.push(Quaternion::IDENTITY.rotate_towards(q, T::HALF));
    must_be_nan.push(Quaternion::from_scalar_vector(q.angle_between(r), Vector3::ZERO));
    // Decomposition and interpolation.
    let _ = (
        q.swing_twist(Vector3::Z),
        q.swing_twist(p.normalize()),
        q.twist_angle(Vector3::X),
        q.twist_angle(p.normalize()),
    );
    let (swing, twist) = q.swing_twist(Vector3::Z);
    must_be_nan.push(swing * twist);
    let _ = (q.lerp(r, s), q.nlerp(r, s), q.slerp(r, s), q.slerp_long(r, s));
    must_be_nan.extend([
        q.nlerp(r, T::HALF),
        q.slerp(r, T::HALF),
        q.slerp_long(r, T::HALF),
        q.lerp(r, T::HALF),
    ]);
    // Vectors.
    let _ = (
        p + p,
        p - Vector3::X,
        -p,
        p * s,
        p / s,
        p.dot(p),
        p.cross(p),
        p.length(),
        p.length_squared(),
        p.length_scaled(),
    );
    let _ = (p.max_abs(), p.normalize(), p.try_normalize(), p.is_normalized(), p.is_finite(), p.is_nan());
    let _ = (
        p.lerp(p, s),
        p.abs_diff_eq(p, s),
        p.angle_between(Vector3::X),
        p.any_orthonormal(),
        p.min(p),
        p.max(p),
    );
    let _ = (
        p.cast::<f32>(),
        p.to_array(),
        Vector3::from_array(p.to_array()),
        Vector3::splat(s),
        p[0],
        format!("{p}"),
    );
    must_be_nan.push(Quaternion::pure(p.normalize()));
    must_be_nan
}

fn specials<T: Real>() -> [T; 3] {
    [T::NAN, T::INFINITY, -T::INFINITY]
}

/// No function panics on NaN or ±Inf anywhere in its input (the call itself is the check: a
/// panic fails the test), and NaN input comes out as NaN, never as a silent identity.
fn non_finite_everywhere<T: Real>() {
    let good = Quaternion::from_axis_angle(v::<T>(2.0, 3.0, 6.0) / T::from_f64(7.0), T::from_f64(0.9));
    let p = v::<T>(0.5, -1.0, 2.0);
    for bad in specials::<T>() {
        for slot in 0..4 {
            let mut a = good.to_array();
            a[slot] = bad;
            let qb = Quaternion::from_array(a);
            let mut pv = p.to_array();
            pv[slot % 3] = bad;
            let pb = Vector3::from_array(pv);
            let all_bad = Quaternion::from_xyzw(bad, bad, bad, bad);
            for (q, r, pp, s) in [
                (qb, good, p, T::HALF),
                (good, qb, p, T::HALF),
                (good, good, pb, T::HALF),
                (good, good, p, bad),
                (all_bad, all_bad, Vector3::splat(bad), bad),
                (qb, qb, pb, bad),
            ] {
                let outs = call_everything(q, r, pp, s);
                // Propagation: only NaN is required to propagate (±Inf may legitimately give
                // NaN or Inf); check the ones whose NaN input reaches them.
                if bad.is_nan() && q.is_nan() && r.is_nan() {
                    for (n, o) in outs.iter().enumerate() {
                        if n == 6 && !s.is_nan() {
                            continue; // r.powf(s) with finite s: r is NaN so it is NaN, checked anyway below
                        }
                        assert!(o.is_nan(), "output #{n} is {o:?} for NaN input");
                    }
                }
            }
        }
    }
}
both!(nan_and_inf_into_every_public_function, non_finite_everywhere);

/// NaN in → NaN out for the operations one at a time, each with just one NaN component.
fn nan_propagates<T: Real>() {
    let good = Quaternion::from_axis_angle(v::<T>(2.0, 3.0, 6.0) / T::from_f64(7.0), T::from_f64(0.9));
    let nan = T::NAN;
    for slot in 0..4 {
        let mut a = good.to_array();
        a[slot] = nan;
        let q = Quaternion::from_array(a);
        let checks: [(&str, Quaternion<T>); 14] = [
            ("product", q * good),
            ("normalize", q.normalize()),
            ("inverse", q.inverse()),
            ("exp", q.exp()),
            ("ln", q.ln()),
            ("powf", q.powf(T::HALF)),
            ("rotate", Quaternion::pure(q * Vector3::X)),
            ("from_mat3(to_mat3)", Quaternion::from_mat3(&q.to_mat3())),
            ("slerp from", q.slerp(good, T::HALF)),
            ("slerp to", good.slerp(q, T::HALF)),
            ("nlerp", good.nlerp(q, T::HALF)),
            ("rotate_towards from", q.rotate_towards(good, T::from_f64(0.1))),
            ("rotate_towards to", good.rotate_towards(q, T::from_f64(0.1))),
            ("rotate_towards by NaN", good.rotate_towards(Quaternion::IDENTITY, nan)),
        ];
        for (name, out) in checks {
            assert!(out.is_nan(), "{name}: NaN in component {slot} gave {out}");
        }
        assert!(q.angle().is_nan() && q.angle_between(good).is_nan());
        assert!(!q.rotation_eq(good, T::ONE) && !q.is_near_identity(T::PI));
        assert!(good.slerp(good, nan).is_nan(), "slerp with t = NaN");
        let (swing, _) = q.swing_twist(Vector3::Z);
        assert!(swing.is_nan());
    }
    let nanv = v::<T>(0.0, f64::NAN, 1.0);
    assert!(Quaternion::from_to_rotation(nanv, Vector3::X).is_nan());
    assert!(Quaternion::from_to_rotation(Vector3::X, nanv).is_nan());
    assert!(Quaternion::look_rotation(nanv, Vector3::Y).is_nan());
    assert!(Quaternion::from_axis_angle(Vector3::X, nan).is_nan());
    assert!(Quaternion::from_rotation_vector(nanv).is_nan());
}
both!(nan_in_gives_nan_out, nan_propagates);

/// Checked constructors return the right variant, naming the input.
fn checked_errors<T: Real>() {
    let good_v = v::<T>(1.0, 2.0, 3.0);
    let rot = Quaternion::<T>::from_rotation_x(T::from_f64(0.4)).to_mat3();
    for bad in specials::<T>() {
        let q = Quaternion::from_xyzw(T::ZERO, bad, T::ZERO, T::ONE);
        assert_eq!(q.try_normalize(), Err(Error::NonFinite { what: "quaternion" }));
        assert_eq!(q.try_inverse(), Err(Error::NonFinite { what: "quaternion" }));
        let bv = Vector3::new(T::ZERO, T::ONE, bad);
        assert_eq!(bv.try_normalize(), Err(Error::NonFinite { what: "vector" }));
        assert_eq!(
            Quaternion::try_from_axis_angle(good_v, bad),
            Err(Error::NonFinite { what: "rotation angle" })
        );
        assert_eq!(
            Quaternion::try_from_axis_angle(bv, T::ONE),
            Err(Error::NonFinite { what: "rotation axis" })
        );
        assert_eq!(
            Quaternion::try_from_to_rotation(bv, good_v),
            Err(Error::NonFinite { what: "from vector" })
        );
        assert_eq!(Quaternion::try_from_to_rotation(good_v, bv), Err(Error::NonFinite { what: "to vector" }));
        assert_eq!(
            Quaternion::try_look_rotation(bv, good_v),
            Err(Error::NonFinite { what: "forward vector" })
        );
        assert_eq!(Quaternion::try_look_rotation(good_v, bv), Err(Error::NonFinite { what: "up vector" }));
        let mut bm = rot;
        bm.y_axis.z = bad;
        assert_eq!(Quaternion::try_from_mat3(&bm), Err(Error::NonFinite { what: "rotation matrix" }));
        assert!(matches!(Quaternion::from_mat3_nearest(&bm), Err(Error::NonFinite { .. })));
        assert!(matches!(bm.try_inverse(), Err(Error::NonFinite { .. })));
        // A NaN tolerance rejects (nothing is within NaN).
        if bad.is_nan() {
            assert!(matches!(
                Quaternion::try_from_mat3_with_tolerance(&rot, bad),
                Err(Error::NotARotation { .. })
            ));
        }
    }
    // Zero inputs.
    assert!(matches!(
        Quaternion::<T>::ZERO.try_normalize(),
        Err(Error::ZeroLength { what: "quaternion", .. })
    ));
    assert!(matches!(Quaternion::<T>::ZERO.try_inverse(), Err(Error::ZeroLength { what: "quaternion", .. })));
    assert!(matches!(Vector3::<T>::ZERO.try_normalize(), Err(Error::ZeroLength { what: "vector", .. })));
    let z = Vector3::<T>::ZERO;
    assert!(matches!(
        Quaternion::try_from_axis_angle(z, T::ONE),
        Err(Error::ZeroLength { what: "rotation axis", .. })
    ));
    assert!(matches!(
        Quaternion::try_from_to_rotation(z, good_v),
        Err(Error::ZeroLength { what: "from vector", .. })
    ));
    assert!(matches!(
        Quaternion::try_from_to_rotation(good_v, z),
        Err(Error::ZeroLength { what: "to vector", .. })
    ));
    assert!(matches!(
        Quaternion::try_look_rotation(z, good_v),
        Err(Error::ZeroLength { what: "forward vector", .. })
    ));
    assert!(matches!(Matrix3::<T>::ZERO.try_inverse(), Err(Error::ZeroLength { .. })));
    // Not rotations: a reflection, a singular matrix, a scaled rotation; with their numbers.
    let mirror = Matrix3::from_diagonal(v::<T>(1.0, -1.0, 1.0));
    match Quaternion::try_from_mat3(&mirror) {
        Err(Error::NotARotation { determinant, .. }) => assert_eq!(determinant, -1.0),
        other => panic!("reflection accepted: {other:?}"),
    }
    assert!(matches!(Quaternion::from_mat3_nearest(&mirror), Err(Error::NotARotation { .. })));
    let singular = Matrix3::<T>::from_cols(Vector3::X, Vector3::X, Vector3::Z);
    assert!(
        matches!(Quaternion::<T>::try_from_mat3(&singular), Err(Error::NotARotation { determinant, .. }) if determinant == 0.0)
    );
    let scaled = rot * T::from_f64(1.1);
    match Quaternion::try_from_mat3(&scaled) {
        Err(Error::NotARotation { orthonormality_error, tolerance, determinant }) => {
            assert!((orthonormality_error - 0.21).abs() < 1e-5, "measured deviation {orthonormality_error}");
            assert_eq!(tolerance, T::ORTHO_TOLERANCE.to_f64());
            assert!((determinant - 1.331).abs() < 1e-5);
        }
        other => panic!("scaled rotation accepted: {other:?}"),
    }
    // The nearest rotation accepts the scaled matrix and finds the rotation.
    let q = Quaternion::from_mat3_nearest(&scaled).unwrap();
    assert!(q.rotation_eq(Quaternion::from_rotation_x(T::from_f64(0.4)), eps::<T>(16.0)));
    // Errors print what was wrong.
    let msg = Quaternion::try_from_mat3(&mirror).unwrap_err().to_string();
    assert!(msg.contains("determinant") && msg.contains("-1"), "{msg}");
    let msg = Quaternion::try_from_axis_angle(z, T::ONE).unwrap_err().to_string();
    assert!(msg.contains("rotation axis") && msg.contains("zero"), "{msg}");
}
both!(checked_constructors_return_the_right_error, checked_errors);

/// Degenerate but finite inputs to the unchecked helpers behave as documented.
fn documented_degenerate<T: Real>() {
    // Zero forward: Unity's identity. Parallel up: from-to of +Z.
    assert_eq!(Quaternion::look_rotation(Vector3::<T>::ZERO, Vector3::Y), Quaternion::IDENTITY);
    let q = Quaternion::look_rotation(Vector3::<T>::Y, Vector3::Y);
    assert!((q * Vector3::Z).abs_diff_eq(Vector3::Y, eps::<T>(8.0)));
    assert!(q.abs_diff_eq(Quaternion::from_to_rotation(Vector3::Z, Vector3::Y), eps::<T>(2.0)));
    // Identity axis is +X.
    assert_eq!(Quaternion::<T>::IDENTITY.to_axis_angle(), (Vector3::X, T::ZERO));
    // Swing–twist of a half turn about an axis perpendicular to the twist axis.
    let half = Quaternion::<T>::from_rotation_x(T::PI);
    let (swing, twist) = half.swing_twist(Vector3::Z);
    assert!((swing * twist).abs_diff_eq(half, eps::<T>(4.0)));
    assert!(twist.angle() <= eps::<T>(4.0));
    // Slerp between q and −q (same rotation): stays at q.
    let a = Quaternion::<T>::from_rotation_y(T::from_f64(0.7));
    for t in [0.0, 0.3, 1.0] {
        assert!(a.slerp(-a, T::from_f64(t)).rotation_eq(a, eps::<T>(8.0)));
    }
    // slerp_long between q and −q: a full-turn path, unit all the way.
    for t in [0.25, 0.5, 0.75] {
        let s = a.slerp_long(-a, T::from_f64(t));
        assert!((s.length() - T::ONE).abs() <= eps::<T>(4.0));
    }
    // rotate_towards with a huge step lands exactly on the target; negative steps go away.
    let b = Quaternion::<T>::from_rotation_y(T::from_f64(1.7));
    assert_eq!(a.rotate_towards(b, T::INFINITY), b);
    let away = a.rotate_towards(b, T::from_f64(-0.1));
    assert!((away.angle_between(b) - (a.angle_between(b) + T::from_f64(0.1))).abs() <= eps::<T>(64.0));
}
both!(degenerate_finite_inputs_behave_as_documented, documented_degenerate);
