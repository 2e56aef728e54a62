//! Squad, Catmull-Rom through keys (C¹), the cumulative B-spline (C²), glTF Hermite:
//! continuity measured by finite differences, not assumed.

use putar::{catmull_rom, cubic_bspline, DQuat, DVec3};

mod common;
use common::Rng;

impl Rng {
    /// A key sequence whose steps are at most `max_step` radians, with random signs.
    fn keys(&mut self, n: usize, max_step: f64) -> Vec<DQuat> {
        let mut q = self.quat();
        let mut out = Vec::new();
        for _ in 0..n {
            out.push(if self.uniform() < 0.5 { -q } else { q });
            let step = DQuat::from_axis_angle(self.unit_vec(), self.range(0.1, max_step));
            q *= step;
        }
        out
    }
}

/// Body angular velocity estimated over [u, u + h]: rv(q(u)⁻¹ q(u + h)) / h.
fn vel(f: &dyn Fn(f64) -> DQuat, u: f64, h: f64) -> DVec3 {
    (f(u).conjugate() * f(u + h)).to_rotation_vector() / h
}

/// Largest jump of the one-sided angular velocity across the interior keys 1 … n−2.
fn velocity_jump(f: &dyn Fn(f64) -> DQuat, n: usize, h: f64) -> f64 {
    let mut worst = 0.0f64;
    for k in 1..n - 1 {
        let u = k as f64;
        let left = vel(f, u - h, h);
        let right = vel(f, u, h);
        worst = worst.max((left - right).length());
    }
    worst
}

/// Largest jump of the one-sided angular acceleration across the interior knots.
fn acceleration_jump(f: &dyn Fn(f64) -> DQuat, knots: std::ops::Range<usize>, h: f64) -> f64 {
    let mut worst = 0.0f64;
    for k in knots {
        let u = k as f64;
        let left = (vel(f, u - h, h) - vel(f, u - 2.0 * h, h)) / h;
        let right = (vel(f, u + h, h) - vel(f, u, h)) / h;
        worst = worst.max((left - right).length());
    }
    worst
}

fn piecewise_slerp(keys: &[DQuat], u: f64) -> DQuat {
    let i = (u.floor() as usize).min(keys.len() - 2);
    keys[i].slerp(keys[i + 1], u - i as f64)
}

#[test]
fn catmull_rom_passes_through_keys() {
    let mut rng = Rng(1);
    for _ in 0..200 {
        let keys = rng.keys(7, 1.2);
        for (i, k) in keys.iter().enumerate() {
            let q = catmull_rom(&keys, i as f64);
            assert!(q.rotation_eq(*k, 1e-12), "key {i}: {q:?} vs {k:?}");
        }
        // Clamped outside.
        assert!(catmull_rom(&keys, -3.0).rotation_eq(keys[0], 1e-12));
        assert!(catmull_rom(&keys, 99.0).rotation_eq(keys[6], 1e-12));
        // Unit everywhere.
        for j in 0..60 {
            let q = catmull_rom(&keys, j as f64 * 0.1);
            assert!((q.length() - 1.0).abs() < 1e-14);
        }
    }
    assert!(catmull_rom::<f64>(&[], 0.5).is_nan());
    let one = [DQuat::from_rotation_x(0.3)];
    assert_eq!(catmull_rom(&one, 0.7), one[0]);
}

#[test]
fn catmull_rom_is_c1_and_piecewise_slerp_is_not() {
    let mut rng = Rng(2);
    let h = 1e-5;
    let mut worst_cr = 0.0f64;
    let mut least_slerp = f64::INFINITY;
    for _ in 0..100 {
        let keys = rng.keys(6, 1.2);
        let cr = |u: f64| catmull_rom(&keys, u);
        let ps = |u: f64| piecewise_slerp(&keys, u);
        worst_cr = worst_cr.max(velocity_jump(&cr, keys.len(), h));
        least_slerp = least_slerp.min(velocity_jump(&ps, keys.len(), h));
    }
    println!("velocity jump: Catmull-Rom {worst_cr:e}, piecewise slerp at least {least_slerp:e}");
    // Velocities are O(1) rad per unit of u; C¹ leaves only the O(h) difference-quotient error.
    assert!(worst_cr < 1e-3, "Catmull-Rom velocity jump {worst_cr}");
    assert!(least_slerp > 1e-2, "piecewise slerp should jump: {least_slerp}");
}

#[test]
fn squad_tangent_ignores_signs_and_squad_of_coaxial_keys_is_slerp() {
    let mut rng = Rng(3);
    for _ in 0..500 {
        let (a, b, c) = (rng.quat(), rng.quat(), rng.quat());
        let s = DQuat::squad_tangent(a, b, c);
        assert!(DQuat::squad_tangent(-a, b, -c).abs_diff_eq(s, 1e-14));
        assert!(DQuat::squad_tangent(a, -b, c).abs_diff_eq(-s, 1e-14));
    }
    // Equally spaced keys about one axis: squad is the constant-speed slerp.
    let axis = DVec3::new(1.0, 2.0, -2.0).normalize();
    let keys: Vec<DQuat> = (0..5).map(|i| DQuat::from_axis_angle(axis, 0.7 * i as f64)).collect();
    for j in 0..=40 {
        let u = j as f64 * 0.1;
        let expected = DQuat::from_axis_angle(axis, 0.7 * u);
        // Interior segments only (the ends use one-sided tangents).
        if (1.0..=3.0).contains(&u) {
            assert!(catmull_rom(&keys, u).rotation_eq(expected, 1e-13), "u = {u}");
        }
    }
}

#[test]
fn squad_derivative_at_a_key_matches_the_tangent_formula() {
    // Shoemake: at key i the body angular velocity (per unit u) is
    // (log(q_i⁻¹ q_{i+1}) − log(q_i⁻¹ q_{i−1})) / 2 in rotation-vector terms.
    let mut rng = Rng(4);
    for _ in 0..100 {
        let keys = rng.keys(5, 1.0);
        let cr = |u: f64| catmull_rom(&keys, u);
        let h = 1e-6;
        let measured = (vel(&cr, 2.0, h) + vel(&cr, 2.0 - h, h)) * 0.5;
        let k = keys[2];
        let rv = |x: DQuat| (k.conjugate() * x).to_rotation_vector();
        let expected = (rv(keys[3]) - rv(keys[1])) * 0.5;
        assert!((measured - expected).length() < 1e-6, "{measured:?} vs {expected:?}");
    }
}

#[test]
fn bspline_is_c2() {
    let mut rng = Rng(5);
    let h = 1e-4;
    let mut worst_b = 0.0f64;
    let mut least_cr = f64::INFINITY;
    let mut worst_b_vel = 0.0f64;
    for _ in 0..100 {
        let c = rng.keys(7, 1.0);
        let b = |u: f64| cubic_bspline(&c, u);
        let cr = |u: f64| catmull_rom(&c, u);
        // Interior knots of the B-spline: u = 1 … n − 4.
        worst_b = worst_b.max(acceleration_jump(&b, 1..c.len() - 3, h));
        worst_b_vel = worst_b_vel.max(velocity_jump(&b, c.len() - 3, 1e-5));
        least_cr = least_cr.min(acceleration_jump(&cr, 1..c.len() - 1, h));
    }
    println!("B-spline: velocity jump {worst_b_vel:e}, acceleration jump {worst_b:e}; squad acceleration jump at least {least_cr:e}");
    assert!(worst_b_vel < 1e-3, "B-spline velocity jump {worst_b_vel}");
    // Accelerations are O(1); C² leaves the O(h) error of the differences.
    assert!(worst_b < 1e-2, "B-spline acceleration jump {worst_b}");
    // Squad is only C¹: its acceleration jumps, so the measurement can tell them apart.
    assert!(least_cr > 1e-1, "squad acceleration unexpectedly continuous: {least_cr}");
}

#[test]
fn bspline_at_knots_matches_the_euclidean_rule_on_one_axis() {
    // About a fixed axis rotations add, so the spline is the ordinary cubic B-spline of the
    // angles: at knot i it is (a_i + 4 a_{i+1} + a_{i+2}) / 6.
    let mut rng = Rng(6);
    let axis = rng.unit_vec();
    let angles: Vec<f64> = (0..8).map(|i| 0.5 * i as f64 + rng.range(-0.4, 0.4)).collect();
    let c: Vec<DQuat> = angles.iter().map(|&a| DQuat::from_axis_angle(axis, a)).collect();
    for i in 0..=5 {
        let expected = (angles[i] + 4.0 * angles[i + 1] + angles[i + 2]) / 6.0;
        let q = cubic_bspline(&c, i as f64);
        assert!(q.rotation_eq(DQuat::from_axis_angle(axis, expected), 1e-13), "knot {i}");
    }
    // Mid-segment: (a0 + 23 a1 + 23 a2 + a3) / 48 at t = 1/2.
    let expected = (angles[2] + 23.0 * angles[3] + 23.0 * angles[4] + angles[5]) / 48.0;
    assert!(cubic_bspline(&c, 2.5).rotation_eq(DQuat::from_axis_angle(axis, expected), 1e-13));
    // Sign of the controls does not matter.
    let flipped: Vec<DQuat> = c.iter().enumerate().map(|(i, q)| if i % 2 == 1 { -*q } else { *q }).collect();
    assert!(cubic_bspline(&flipped, 3.3).rotation_eq(cubic_bspline(&c, 3.3), 1e-13));
    // Short inputs are padded, empty is NaN.
    assert_eq!(cubic_bspline(&c[..1], 0.4), c[0]);
    assert!(cubic_bspline::<f64>(&[], 0.4).is_nan());
}

#[test]
fn hermite_hand_computed() {
    // glTF CUBICSPLINE between two keys Δ = 2 s apart, at s = 1/4, with the basis weights typed
    // in by hand: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = −0.046875.
    let v0 = DQuat::from_xyzw(0.0, 0.0, 0.0, 1.0);
    let v1 = DQuat::from_xyzw(0.0, 0.0, 0.6, 0.8);
    let b0 = DQuat::from_xyzw(0.0, 0.1, 0.2, 0.0);
    let a1 = DQuat::from_xyzw(0.05, 0.0, 0.3, -0.1);
    let raw = [
        0.84375 * 0.0 + 2.0 * 0.140625 * 0.0 + 0.15625 * 0.0 + 2.0 * -0.046875 * 0.05,
        0.84375 * 0.0 + 2.0 * 0.140625 * 0.1 + 0.15625 * 0.0 + 2.0 * -0.046875 * 0.0,
        0.84375 * 0.0 + 2.0 * 0.140625 * 0.2 + 0.15625 * 0.6 + 2.0 * -0.046875 * 0.3,
        0.84375 * 1.0 + 2.0 * 0.140625 * 0.0 + 0.15625 * 0.8 + 2.0 * -0.046875 * -0.1,
    ];
    let n = raw.iter().map(|x| x * x).sum::<f64>().sqrt();
    let expected = DQuat::from_xyzw(raw[0] / n, raw[1] / n, raw[2] / n, raw[3] / n);
    let q = DQuat::hermite(v0, b0, v1, a1, 0.25, 2.0);
    assert!(q.abs_diff_eq(expected, 1e-15), "{q:?} vs {expected:?}");
    assert!(DQuat::hermite(v0, b0, v1, a1, 0.0, 2.0).abs_diff_eq(v0, 1e-15));
    assert!(DQuat::hermite(v0, b0, v1, a1, 1.0, 2.0).abs_diff_eq(v1, 1e-15));
}
