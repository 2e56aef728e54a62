//! `Quaternion::from_to_rotation` on pairs of equal and nearly equal length: f64 pairs whose
//! squared lengths agree to 2^-28 take a bisector branch (one square root), the others the
//! general one. Both sides of that hand-over, at many magnitudes, acute, obtuse and close to
//! the careful-path threshold (a·b ≈ −0.99 |a||b|), against an f64 reference with a correctly
//! rounded cross product. Runs in f32 and f64 (f32 has no such branch; the same bounds apply).
//! The bounds are a few times the worst errors measured (printed with `--nocapture`).

use putar::{Quaternion, Real, Vector3};
use std::f64::consts::PI;

mod common;
use common::{dop, Rng};

fn is_f32<T: Real>() -> bool {
    core::mem::size_of::<T>() == 4
}

/// The shortest-arc rotation between the directions of the stored a and b, in f64: axis a×b,
/// angle atan2(|a×b|, a·b).
fn reference<T: Real>(a: Vector3<T>, b: Vector3<T>) -> Quaternion<f64> {
    let (a, b) = (a.cast::<f64>(), b.cast::<f64>());
    let c = Vector3::new(dop(a.y, b.z, a.z, b.y), dop(a.z, b.x, a.x, b.z), dop(a.x, b.y, a.y, b.x));
    Quaternion::from_axis_angle(c.normalize(), c.length().atan2(a.dot(b)))
}

fn angle_f64(q: Quaternion<f64>, r: Quaternion<f64>) -> f64 {
    let rel = q.normalize().conjugate() * r.normalize();
    2.0 * rel.xyz().length().atan2(rel.w.abs())
}

/// Scales of the pair (both vectors multiplied by the same s, then b by 1 + rel).
const SCALES: [f64; 7] = [7.9e-31, 1.0e-9, 0.37, 1.0, 3.7, 2.5e12, 1.3e30];
/// Relative length differences: exactly equal, far below, just below and just above the
/// 2^-28 hand-over (on |a|², so about half that on |a|), and clearly unequal.
const RELS: [f64; 6] = [0.0, 1e-15, 1e-9, 2.5e-9, 5e-9, 1e-3];

fn pairs_of_equal_length<T: Real>() {
    let mut rng = Rng(0x5151_2026);
    let (mut worst, mut worst_norm) = (0.0f64, 0.0f64);
    let mut count = 0;
    for i in 0..6_000 {
        let a = rng.unit_vec();
        // Random pairs, and pairs around the careful threshold (π − 0.13 … π − 0.15 rad).
        let b = if i % 2 == 0 {
            rng.unit_vec()
        } else {
            let perp = Quaternion::from_axis_angle(a, 2.0 * PI * rng.uniform()) * a.any_orthonormal();
            Quaternion::from_axis_angle(perp, PI - 0.13 - 0.02 * rng.uniform()) * a
        };
        for &s in &SCALES {
            if is_f32::<T>() && !(1e-18..1e18).contains(&s) {
                continue; // f32's range
            }
            for &rel in &RELS {
                let (af, bf) = ((a * s).cast::<T>(), (b * (s * (1.0 + rel))).cast::<T>());
                let q = Quaternion::from_to_rotation(af, bf);
                assert!(q.is_finite(), "{af:?} → {bf:?} gave {q:?}");
                worst = worst.max(angle_f64(q.cast(), reference(af, bf)));
                worst_norm = worst_norm.max((q.cast::<f64>().length() - 1.0).abs());
                count += 1;
            }
        }
    }
    eprintln!("equal-length pairs ({count}): worst {worst:e} rad, |‖q‖ − 1| {worst_norm:e}");
    let (angle, norm) = if is_f32::<T>() { (3e-7, 3e-7) } else { (2e-15, 1e-15) };
    assert!(worst <= angle, "worst angle error {worst:e}");
    assert!(worst_norm <= norm, "worst |‖q‖ − 1| {worst_norm:e}");
}

#[test]
fn from_to_rotation_equal_and_nearly_equal_lengths() {
    pairs_of_equal_length::<f32>();
    pairs_of_equal_length::<f64>();
}

/// Exactly opposite and equal vectors of equal length: a half turn about a perpendicular
/// axis, and the identity.
#[test]
fn from_to_rotation_equal_length_special_pairs() {
    for s in [1e-30, 0.5, 1.0, 3.0, 1e30] {
        let a = Vector3::<f64>::new(0.6, -0.8, 0.0) * s;
        let flip = Quaternion::from_to_rotation(a, -a);
        assert!((flip * a).abs_diff_eq(-a, 1e-15 * s), "{s}: {flip:?}");
        assert!(flip.w.abs() < 1e-15 && (flip.length() - 1.0).abs() < 1e-15, "{s}: {flip:?}");
        let same = Quaternion::from_to_rotation(a, a);
        assert!(same.abs_diff_eq(Quaternion::IDENTITY, 1e-16), "{s}: {same:?}");
    }
}
