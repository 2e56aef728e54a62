//! Exact slerp for t in (0, 1), which runs on polynomials (θ/sin θ and two sincs, in f64 for
//! either precision): its accuracy against an independent oracle, and its behaviour where the
//! polynomial path meets the general one (the ends, extrapolation, a·b = ±0, equal and
//! opposite inputs).

use putar::{DQuat, DVec3, Quat, Real};
use std::f64::consts::PI;

mod common;
use common::Rng;

impl Rng {
    /// Independent pairs, and pairs 1e-8…1e-1 rad apart with either sign of the second.
    fn pair(&mut self, i: usize) -> (DQuat, DQuat) {
        let a = self.quat();
        let b = if i % 3 == 0 {
            let b = a * DQuat::from_axis_angle(self.unit_vec(), 10f64.powf(self.range(-8.0, -1.0)));
            if self.uniform() < 0.5 {
                -b
            } else {
                b
            }
        } else {
            self.quat()
        };
        (a, b)
    }
}

/// The f64 reference slerp (tests/common), the short way round.
fn oracle(a: DQuat, b: DQuat, t: f64) -> DQuat {
    common::slerp_reference(a, b, t, true)
}

#[test]
fn f32_slerp_is_rounded_once() {
    // Computed in f64 from the f32 inputs and rounded at the end, so the error is about one
    // f32 rounding of each component: measured 1.24e-7 rad max over these inputs (the f32
    // arithmetic it replaced measured 3.0e-7 on random pairs in docs/accuracy.md).
    let mut rng = Rng(41);
    let mut worst = 0f64;
    for i in 0..300_000 {
        let (a, b) = rng.pair(i);
        let (a, b, t) = (a.cast::<f32>(), b.cast::<f32>(), rng.uniform() as f32);
        let ours = a.slerp(b, t).cast::<f64>();
        let e = ours.angle_between(oracle(a.cast(), b.cast(), t as f64));
        worst = worst.max(e);
    }
    println!("f32 slerp max angle error {worst:e} rad");
    assert!(worst <= 1.5e-7, "f32 slerp error {worst:e}");
}

#[test]
fn f64_slerp_is_within_a_few_ulps() {
    // Against the oracle (itself a few roundings off): measured 1.0e-15 rad max (4.6ε), and
    // unit to 2ε.
    let mut rng = Rng(42);
    let (mut worst, mut worst_norm) = (0f64, 0f64);
    for i in 0..300_000 {
        let (a, b) = rng.pair(i);
        let t = rng.uniform();
        let ours = a.slerp(b, t);
        worst = worst.max(ours.angle_between(oracle(a, b, t)));
        worst_norm = worst_norm.max((ours.length() - 1.0).abs());
    }
    println!("f64 slerp max angle error {worst:e} rad, max |norm − 1| {worst_norm:e}");
    assert!(worst <= 8.0 * f64::EPSILON, "f64 slerp error {worst:e}");
    assert!(worst_norm <= 4.0 * f64::EPSILON, "f64 slerp norm error {worst_norm:e}");
}

/// The polynomial path (t strictly inside) and the general path (t at or beyond the ends)
/// describe one curve: just inside and just outside each end agree, and the ends are exact.
fn continuous_at_the_ends<T: Real>() {
    let eps = T::EPSILON.to_f64();
    let mut rng = Rng(43);
    for i in 0..2_000 {
        let (a, b) = rng.pair(i);
        let (a, b) = (a.cast::<T>(), b.cast::<T>());
        let b_short = if a.dot(b) < T::ZERO { -b } else { b };
        let step = T::from_f64(1e-3);
        for (inside, outside, end) in [(step, -step, a), (T::ONE - step, T::ONE + step, b_short)] {
            let p = a.slerp(b, inside).cast::<f64>();
            let q = a.slerp(b, outside).cast::<f64>();
            // Both 1e-3 of the total angle (≤ π/2 rad of S³ arc) from the end, on either side.
            // The arc angle as 2·atan2(|a − b|, |a + b|), accurate for tiny angles too.
            let (a64, b64) = (a.cast::<f64>(), b_short.cast::<f64>());
            let total = 2.0 * (a64 - b64).length().atan2((a64 + b64).length());
            // The chord between the points 1e-3·total of arc either side of the end.
            let chord = 2.0 * (1e-3 * total).sin();
            let gap = (p - q).length();
            assert!((gap - chord).abs() <= 64.0 * eps, "gap {gap} vs {chord} at {a} {b}");
            assert!((p - end.cast::<f64>()).length() <= 1e-3 * total + 16.0 * eps);
        }
        assert_eq!(a.slerp(b, T::ZERO), a);
        assert_eq!(a.slerp(b, T::ONE), b_short);
    }
}

#[test]
fn f32_continuous_at_the_ends() {
    continuous_at_the_ends::<f32>();
}

#[test]
fn f64_continuous_at_the_ends() {
    continuous_at_the_ends::<f64>();
}

#[test]
fn extrapolation_follows_the_great_circle() {
    // t outside [0, 1] takes the library sines; the rotation a·(a⁻¹b)ᵗ is the reference.
    let a = DQuat::from_rotation_y(0.2);
    let b = DQuat::from_rotation_y(1.4);
    for t in [-0.5, -0.25, 1.25, 2.0] {
        let s = a.slerp(b, t);
        assert!(s.abs_diff_eq(DQuat::from_rotation_y(0.2 + 1.2 * t), 1e-15), "t = {t}: {s}");
    }
}

#[test]
fn zero_dot_does_not_flip_and_signed_zero_does_not_either() {
    // a·b = +0 or −0: the two half-turn arcs are different paths; neither sign of zero flips
    // (as the general path at the ends, where `−0 < 0` is false).
    let a = DQuat::IDENTITY;
    for b in [DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), DQuat::from_xyzw(-1.0, 0.0, 0.0, -0.0)] {
        assert_eq!(a.dot(b), 0.0);
        for t in [0.1, 0.5, 0.9] {
            let expect = a * (t * PI / 2.0).cos() + b * (t * PI / 2.0).sin();
            let s = a.slerp(b, t);
            assert!(s.abs_diff_eq(expect, 2e-16), "t = {t}: {s} vs {expect}");
        }
    }
}

fn equal_and_opposite<T: Real>() {
    let eps = T::EPSILON;
    let axis = DVec3::new(2.0, 3.0, 6.0) / 7.0;
    let q = DQuat::from_axis_angle(axis, 1.1).cast::<T>();
    for t in [1e-30, 0.3, 0.5, 0.999] {
        let t = T::from_f64(t);
        // Same input: stays put, to rounding.
        assert!((q.slerp(q, t) - q).max_abs() <= eps * T::TWO, "slerp(q, q, {t})");
        // The other hemisphere (same rotation): stays on q's side.
        assert!((q.slerp(-q, t) - q).max_abs() <= eps * T::TWO, "slerp(q, -q, {t})");
    }
}

#[test]
fn f32_equal_and_opposite_inputs_stay_put() {
    equal_and_opposite::<f32>();
}

#[test]
fn f64_equal_and_opposite_inputs_stay_put() {
    equal_and_opposite::<f64>();
}

#[test]
fn tiny_angles_keep_their_relative_accuracy() {
    // Pairs 1e-8 rad apart: the midpoint is 5e-9 rad from each end, to relative rounding.
    for tiny in [1e-8, 1e-6] {
        let a = Quat::from_rotation_z(0.3);
        let b = a * Quat::from_rotation_x(tiny as f32);
        let mid = a.slerp(b, 0.5);
        let e = (a.angle_between(mid) as f64 - tiny / 2.0).abs() / (tiny / 2.0);
        assert!(e < 0.05, "f32 {tiny}: {e}");
        let a = DQuat::from_rotation_z(0.3);
        let b = a * DQuat::from_rotation_x(tiny);
        let mid = a.slerp(b, 0.5);
        let e = (a.angle_between(mid) - tiny / 2.0).abs() / (tiny / 2.0);
        assert!(e < 1e-6, "f64 {tiny}: {e}");
    }
}
