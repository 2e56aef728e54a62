//! The fast trigonometry-free slerp: its error bound, swept densely over the input angle and t,
//! against an exact f64 slerp.

use putar::{DQuat, Quat};
use std::f64::consts::PI;

mod common;
use common::Rng;

/// The f64 reference slerp (tests/common), the short way round.
fn exact(a: DQuat, b: DQuat, t: f64) -> DQuat {
    common::slerp_reference(a, b, t, true)
}

/// Angle error of `q` against the exact slerp of (a, b) at t. Where a and b are within rounding
/// of a half-turn apart (a·b ≈ 0), both ways round are shortest and f32 and f64 may round the
/// dot to opposite signs, so the error is against the nearer of the two.
fn error_vs_exact(q: DQuat, a: DQuat, b: DQuat, t: f64) -> f64 {
    let e = q.angle_between(exact(a, b, t));
    if a.dot(b).abs() < 1e-6 {
        e.min(q.angle_between(common::slerp_reference(a, b, t, false)))
    } else {
        e
    }
}

/// Sweeps the rotation angle between the inputs over [0, π] (n_angle steps, plus the ends and
/// tiny angles), t over [0, 1] (n_t steps), random orientations and signs; returns the max
/// rotation-angle error and the max |norm − 1| of f64 and f32 fast slerp.
fn sweep(n_angle: usize, n_t: usize, seed: u64) -> (f64, f64, f64, f64) {
    let mut rng = Rng(seed);
    let (mut e64, mut n64, mut e32, mut n32) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut angles: Vec<f64> = (0..=n_angle).map(|i| PI * i as f64 / n_angle as f64).collect();
    angles.extend([1e-8, 1e-4, PI - 1e-8, PI - 1e-4]);
    for &angle in &angles {
        let a = rng.quat();
        let b = a * DQuat::from_axis_angle(rng.unit_vec(), angle);
        let b = if rng.uniform() < 0.5 { -b } else { b };
        let (a32, b32) = (a.cast::<f32>(), b.cast::<f32>());
        let (a3, b3) = (a32.cast::<f64>(), b32.cast::<f64>());
        for j in 0..=n_t {
            let t = j as f64 / n_t as f64;
            let q = a.slerp_fast(b, t);
            e64 = e64.max(error_vs_exact(q, a, b, t));
            n64 = n64.max((q.length() - 1.0).abs());
            let q32 = a32.slerp_fast(b32, t as f32).cast::<f64>();
            e32 = e32.max(error_vs_exact(q32, a3, b3, t));
            n32 = n32.max((q32.length() - 1.0).abs());
        }
    }
    (e64, n64, e32, n32)
}

#[test]
fn error_bound_dense_sweep() {
    let (e64, n64, e32, n32) = sweep(5_000, 100, 1);
    println!("fast slerp max angle error: f64 {e64:e} rad, f32 {e32:e} rad; |norm-1|: {n64:e}, {n32:e}");
    // Measured 4.79e-7 (f64) and 7.27e-7 (f32: the fit's error plus f32 rounding).
    assert!(e64 <= 6e-7, "f64 error {e64}");
    assert!(e32 <= 1e-6, "f32 error {e32}");
    assert!(n64 <= 1e-15 && n32 <= 3e-7, "not unit: {n64} {n32}");
    // The target, with room.
    assert!(e64.max(e32) < 1e-5);
}

#[test]
fn error_bound_dense_in_t_where_the_error_peaks() {
    // The minimax fit's error equioscillates over input angles from about 0.3π to π (smaller
    // angles are far more accurate): refine t there.
    let mut rng = Rng(2);
    let (mut e64, mut e32) = (0.0f64, 0.0f64);
    for i in 0..=400 {
        let angle = PI * (0.25 + 0.75 * i as f64 / 400.0);
        let a = rng.quat();
        let b = a * DQuat::from_axis_angle(rng.unit_vec(), angle);
        let (a32, b32) = (a.cast::<f32>(), b.cast::<f32>());
        let (a3, b3) = (a32.cast::<f64>(), b32.cast::<f64>());
        for j in 0..=1000 {
            let t = j as f64 / 1000.0;
            e64 = e64.max(error_vs_exact(a.slerp_fast(b, t), a, b, t));
            let q32 = a32.slerp_fast(b32, t as f32).cast::<f64>();
            e32 = e32.max(error_vs_exact(q32, a3, b3, t));
        }
    }
    println!("where the error peaks: f64 {e64:e} rad, f32 {e32:e} rad");
    assert!(e64 <= 6e-7 && e32 <= 1e-6, "{e64} {e32}");
}

#[test]
fn agrees_with_library_slerp_and_takes_the_short_way() {
    let mut rng = Rng(3);
    for _ in 0..10_000 {
        let (a, b, t) = (rng.quat(), rng.quat(), rng.uniform());
        assert!(a.slerp_fast(b, t).angle_between(a.slerp(b, t)) < 6e-7);
        // Shortest path: the same result for −b (up to sign).
        assert!(a.slerp_fast(-b, t).angle_between(a.slerp_fast(b, t)) < 1e-12);
    }
    // Identical inputs, f32: stays put.
    let q = Quat::from_rotation_y(0.7);
    assert!(q.slerp_fast(q, 0.37).angle_between(q) < 1e-6);
    // NaN in, NaN out.
    assert!(Quat::NAN.slerp_fast(q, 0.5).is_nan());
}
