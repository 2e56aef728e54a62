//! `Quaternion::from_unit_vectors` (the unit-vector contract of from-to): against an f64
//! reference built from the same input values, against `from_to_rotation`, and on the inputs
//! that break naive formulas: near-antiparallel pairs (π − 1e-k), exactly antiparallel pairs,
//! equal vectors and tiny angles. Every test runs in f32 and f64; the bounds are a few times
//! the worst errors measured (printed with `--nocapture`).

use putar::{Quaternion, Real, Vector3};
use std::f64::consts::PI;

#[macro_use]
mod common;
use common::{axes_and_diagonals, dop, Rng};

fn is_f32<T: Real>() -> bool {
    core::mem::size_of::<T>() == 4
}

fn name<T: Real>() -> &'static str {
    if is_f32::<T>() {
        "f32"
    } else {
        "f64"
    }
}

/// The unit vector in T nearest to the f64 unit vector v (re-normalised in T).
fn unit<T: Real>(v: Vector3<f64>) -> Vector3<T> {
    v.cast::<T>().normalize()
}

/// The shortest-arc rotation between the directions of a and b (T values, computed in f64
/// with a correctly rounded cross product): axis a×b, angle atan2(|a×b|, a·b). `None` when
/// the cross product is exactly zero (parallel or antiparallel as stored).
fn reference<T: Real>(a: Vector3<T>, b: Vector3<T>) -> Option<Quaternion<f64>> {
    let (a, b) = (a.cast::<f64>(), b.cast::<f64>());
    let c = Vector3::new(dop(a.y, b.z, a.z, b.y), dop(a.z, b.x, a.x, b.z), dop(a.x, b.y, a.y, b.x));
    if c.length() == 0.0 {
        return None;
    }
    Some(Quaternion::from_axis_angle(c.normalize(), c.length().atan2(a.dot(b))))
}

/// Rotation angle between q and r (±q alike), measured in f64.
fn angle_f64(q: Quaternion<f64>, r: Quaternion<f64>) -> f64 {
    let rel = q.normalize().conjugate() * r.normalize();
    2.0 * rel.xyz().length().atan2(rel.w.abs())
}

/// Checks q for the pair (a, b) and returns (angle error against the reference, |‖q‖ − 1|).
fn check<T: Real>(a: Vector3<T>, b: Vector3<T>, q: Quaternion<T>) -> (f64, f64) {
    assert!(q.is_finite(), "{}: {a:?} → {b:?} gave {q:?}", name::<T>());
    assert!(q.w >= T::ZERO, "shortest arc has w ≥ 0: {q:?}");
    let norm = (q.cast::<f64>().length() - 1.0).abs();
    match reference(a, b) {
        Some(r) => (angle_f64(q.cast::<f64>(), r), norm),
        None => (0.0, norm),
    }
}

/// Bounds: angle error (rad) and norm error on random pairs and near-antiparallel pairs.
fn bounds<T: Real>() -> (f64, f64) {
    // Measured: f32 9.7e-8 rad and 1.7e-7 (the norm is √((|a|² + |b|²)/2) before rounding,
    // and unit-to-f32 inputs are off by up to about 1.5e-7); f64 9.1e-16 rad and 4.4e-16.
    if is_f32::<T>() {
        (2e-7, 3e-7)
    } else {
        (2e-15, 1e-15)
    }
}

/// 200,000 random unit pairs: close to the reference and to `from_to_rotation`, unit, and
/// taking `from` onto `to`.
fn random_pairs<T: Real>() {
    let mut rng = Rng(0x1234_5678);
    let (mut worst, mut worst_norm, mut worst_vs_from_to, mut worst_image) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..200_000 {
        let (a, b) = (unit::<T>(rng.unit_vec()), unit::<T>(rng.unit_vec()));
        let q = Quaternion::from_unit_vectors(a, b);
        let (err, norm) = check(a, b, q);
        worst = worst.max(err);
        worst_norm = worst_norm.max(norm);
        let ft = Quaternion::from_to_rotation(a, b);
        worst_vs_from_to = worst_vs_from_to.max(angle_f64(q.cast(), ft.cast()));
        let image = (q * a).cast::<f64>();
        worst_image = worst_image.max(image.angle_between(b.cast::<f64>()));
    }
    eprintln!(
        "random ({}): worst {worst:e} rad, |‖q‖−1| {worst_norm:e}, vs from_to {worst_vs_from_to:e}, image {worst_image:e}",
        name::<T>()
    );
    let (angle_bound, norm_bound) = bounds::<T>();
    assert!(worst <= angle_bound, "random pairs: worst angle error {worst:e}");
    assert!(worst_norm <= norm_bound, "random pairs: worst |‖q‖ − 1| {worst_norm:e}");
    assert!(worst_vs_from_to <= 2.0 * angle_bound, "vs from_to_rotation: {worst_vs_from_to:e}");
    // q a is rotated in T arithmetic, which adds its own rounding.
    assert!(worst_image <= 4.0 * angle_bound, "q·from vs to: {worst_image:e}");
}
both!(from_unit_vectors_random_pairs, random_pairs);

/// b at π − δ from a for δ = 1e-1 … 1e-8 (about random perpendicular axes): the fast path
/// hands over to the careful one below a·b = −0.99 (δ ≈ 0.14), and accuracy holds on both
/// sides and at the threshold itself.
fn near_antiparallel<T: Real>() {
    let mut rng = Rng(77);
    let mut worst_by_k = [0.0f64; 9];
    for i in 0..9_000 {
        let k = i % 9;
        // k = 0: just around the hand-over (δ from 0.13 to 0.15 rad, a·b ≈ −0.9916 … −0.9888).
        let delta = if k == 0 { 0.13 + 0.02 * rng.uniform() } else { 10f64.powi(-(k as i32)) };
        let a = rng.unit_vec();
        let perp = Quaternion::from_axis_angle(a, 2.0 * PI * rng.uniform()) * a.any_orthonormal();
        let b = Quaternion::from_axis_angle(perp, PI - delta) * a;
        let (af, bf) = (unit::<T>(a), unit::<T>(b));
        let q = Quaternion::from_unit_vectors(af, bf);
        let (err, norm) = check(af, bf, q);
        let (angle_bound, norm_bound) = bounds::<T>();
        assert!(norm <= norm_bound, "δ = {delta:e}: |‖q‖ − 1| = {norm:e}");
        assert!(err <= angle_bound, "δ = {delta:e}: angle error {err:e} for {af:?} → {bf:?}");
        worst_by_k[k] = worst_by_k[k].max(err);
    }
    eprintln!(
        "near antiparallel ({}): worst by δ = [~0.14, 1e-1 … 1e-8]: {:?}",
        name::<T>(),
        worst_by_k.map(|e| format!("{e:.1e}"))
    );
}
both!(from_unit_vectors_near_antiparallel, near_antiparallel);

/// Exactly opposite vectors: a half turn (w = 0) about an axis perpendicular to `from`, the
/// same one `from_to_rotation` picks, that maps `from` to `to`.
fn exactly_antiparallel<T: Real>() {
    let mut rng = Rng(5);
    let mut vs = axes_and_diagonals::<T>();
    vs.extend((0..1000).map(|_| unit::<T>(rng.unit_vec())));
    let mut worst_perp = 0.0f64;
    let mut worst_image = 0.0f64;
    for a in vs {
        let q = Quaternion::from_unit_vectors(a, -a);
        assert!(q.is_finite(), "{a:?}: {q:?}");
        assert_eq!(q.w, T::ZERO, "{a:?}: {q:?} is not a half turn");
        assert_eq!(q, Quaternion::from_to_rotation(a, -a), "the same axis as from_to_rotation");
        let qd = q.cast::<f64>();
        assert!((qd.length() - 1.0).abs() <= bounds::<T>().1, "{q:?} is not unit");
        worst_perp = worst_perp.max(qd.xyz().dot(a.cast::<f64>()).abs());
        worst_image = worst_image.max((qd * a.cast::<f64>()).angle_between(-a.cast::<f64>()));
    }
    eprintln!("exactly antiparallel ({}): |axis·from| {worst_perp:e}, image {worst_image:e}", name::<T>());
    let bound = if is_f32::<T>() { 3e-7 } else { 1e-15 };
    assert!(worst_perp <= bound, "axis·from = {worst_perp:e}");
    assert!(worst_image <= 2.0 * bound, "q·from vs −from: {worst_image:e}");
}
both!(from_unit_vectors_exactly_antiparallel, exactly_antiparallel);

/// Equal vectors give the identity (exactly along the axes; to rounding for others).
fn equal<T: Real>() {
    for a in axes_and_diagonals::<T>().into_iter().take(6) {
        assert_eq!(Quaternion::from_unit_vectors(a, a), Quaternion::IDENTITY, "{a:?}");
    }
    let mut rng = Rng(9);
    let mut worst = 0.0f64;
    for _ in 0..10_000 {
        let a = unit::<T>(rng.unit_vec());
        let q = Quaternion::from_unit_vectors(a, a);
        assert_eq!(q.xyz(), Vector3::ZERO, "{a:?}: {q:?}");
        worst = worst.max((q.w.to_f64() - 1.0).abs());
    }
    eprintln!("equal ({}): |w − 1| {worst:e}", name::<T>());
    assert!(worst <= 4.0 * T::EPSILON.to_f64(), "equal vectors: |w − 1| = {worst:e}");
}
both!(from_unit_vectors_equal, equal);

/// Angles of 1e-1 … 1e-12 rad, against the reference. f32: the rotation angle is right in
/// relative terms too (the cross product of f32 inputs is exact in f64). f64: the plain cross
/// product has an absolute error of about 1e-16, so only the absolute error is bounded.
fn tiny_angles<T: Real>() {
    let mut rng = Rng(31);
    let mut worst = 0.0f64;
    let mut worst_rel = 0.0f64;
    for i in 0..6_000i32 {
        let theta = 10f64.powi(-(i % 12 + 1));
        let a = rng.unit_vec();
        let perp = Quaternion::from_axis_angle(a, 2.0 * PI * rng.uniform()) * a.any_orthonormal();
        let b = Quaternion::from_axis_angle(perp, theta) * a;
        let (af, bf) = (unit::<T>(a), unit::<T>(b));
        let q = Quaternion::from_unit_vectors(af, bf);
        let (err, _) = check(af, bf, q);
        worst = worst.max(err);
        if let Some(r) = reference(af, bf) {
            // The angle itself (2·atan2(|v|, w)) relative to the reference angle.
            let got = 2.0 * q.cast::<f64>().xyz().length().atan2(q.w.to_f64());
            let want = 2.0 * r.xyz().length().atan2(r.w);
            if want > 0.0 {
                worst_rel = worst_rel.max((got - want).abs() / want);
            }
        }
    }
    eprintln!("tiny angles ({}): worst {worst:e} rad, relative angle error {worst_rel:e}", name::<T>());
    if is_f32::<T>() {
        assert!(worst <= 3e-8, "tiny angles: {worst:e}");
        assert!(worst_rel <= 2e-7, "tiny angles: relative error {worst_rel:e}");
    } else {
        assert!(worst <= 8e-16, "tiny angles: {worst:e}"); // measured 3.1e-16
    }
}
both!(from_unit_vectors_tiny_angles, tiny_angles);
