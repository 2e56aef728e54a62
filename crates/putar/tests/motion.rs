//! Angular velocity, exponential-map integration, damp and smooth_damp: exactness and
//! frame-rate independence.

use putar::motion::{damp, damp_factor, smooth_damp};
use putar::{DQuat, DVec3, Quat, Vec3};
use std::f64::consts::PI;

mod common;
use common::Rng;

impl Rng {
    fn vec(&mut self, r: f64) -> DVec3 {
        DVec3::new(self.range(-r, r), self.range(-r, r), self.range(-r, r))
    }
    /// Step sizes in [1 ms, 50 ms] summing to exactly `total`.
    fn dts(&mut self, total: f64) -> Vec<f64> {
        let mut out = Vec::new();
        let mut sum = 0.0;
        loop {
            let dt = self.range(0.001, 0.05);
            if sum + dt >= total {
                out.push(total - sum);
                return out;
            }
            sum += dt;
            out.push(dt);
        }
    }
}

fn schedules(rng: &mut Rng) -> Vec<Vec<f64>> {
    vec![
        vec![1.0],
        vec![1.0 / 30.0; 30],
        vec![1.0 / 60.0; 60],
        vec![1.0 / 144.0; 144],
        rng.dts(1.0),
        rng.dts(1.0),
    ]
}

#[test]
fn derivative_and_angular_velocity_are_inverse_and_match_finite_differences() {
    let mut rng = Rng(1);
    for _ in 0..1000 {
        let q = rng.quat();
        let w = rng.vec(5.0);
        let qdot = q.derivative(w);
        assert!(q.angular_velocity_from_derivative(qdot).abs_diff_eq(w, 1e-13));
        // Central difference of the exact motion exp(½ω t) q.
        let h = 1e-6;
        let fd = (q.integrate(w, h) - q.integrate(w, -h)) * (0.5 / h);
        assert!(fd.abs_diff_eq(qdot, 1e-8), "{fd:?} vs {qdot:?}");
        // Body frame: ω_b = q̄ ω q gives the same derivative.
        let wb = q.conjugate() * w;
        assert!(q.derivative_local(wb).abs_diff_eq(qdot, 1e-14));
        // A unit-preserving derivative is tangent: q·q̇ = 0.
        assert!(q.dot(qdot).abs() < 1e-14);
    }
}

/// Classical RK4 on q̇ = ½ ω q, an independent integrator.
fn rk4(q: DQuat, w: DVec3, dt: f64, steps: usize) -> DQuat {
    let h = dt / steps as f64;
    let f = |q: DQuat| q.derivative(w);
    let mut q = q;
    for _ in 0..steps {
        let k1 = f(q);
        let k2 = f(q + k1 * (h / 2.0));
        let k3 = f(q + k2 * (h / 2.0));
        let k4 = f(q + k3 * h);
        q += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    q
}

#[test]
fn integration_is_exact_for_constant_angular_velocity() {
    let mut rng = Rng(2);
    for _ in 0..200 {
        let q0 = rng.quat();
        let w = rng.vec(4.0);
        let total = rng.range(0.1, 3.0);
        let once = q0.integrate(w, total);
        // Against the closed form: rotation about ω̂ by |ω| t, applied after q0.
        let closed = DQuat::from_axis_angle(w.normalize(), w.length() * total) * q0;
        assert!(once.rotation_eq(closed, 1e-13));
        // Many small steps give the same (exact composition, no drift).
        let mut q = q0;
        for _ in 0..1000 {
            q = q.integrate(w, total / 1000.0);
        }
        assert!(q.rotation_eq(once, 1e-12), "{}", q.angle_between(once));
        assert!((q.length() - 1.0).abs() < 1e-14);
        // And an independent RK4 solution of q̇ = ½ωq agrees.
        assert!(rk4(q0, w, total, 2000).rotation_eq(once, 1e-10));
        // Body-frame integration with ω_b = q̄0 ω q0 is the same motion.
        let wb = q0.conjugate() * w;
        assert!(q0.integrate_local(wb, total).rotation_eq(once, 1e-13));
    }
}

#[test]
fn angular_velocity_between_orientations_inverts_integration() {
    let mut rng = Rng(3);
    for _ in 0..1000 {
        let (a, b) = (rng.quat(), rng.quat());
        let dt = rng.range(0.01, 2.0);
        let w = a.angular_velocity_to(b, dt);
        assert!(a.integrate(w, dt).rotation_eq(b, 1e-12));
        // Shortest path: the turn is at most π, and −b gives the same velocity.
        assert!(w.length() * dt <= PI + 1e-12);
        assert!(a.angular_velocity_to(-b, dt).abs_diff_eq(w, 1e-12));
        // Constant-velocity round trip.
        let w0 = rng.vec(1.0);
        assert!(a.angular_velocity_to(a.integrate(w0, dt), dt).abs_diff_eq(w0, 1e-12));
    }
}

#[test]
fn damp_is_frame_rate_independent() {
    let mut rng = Rng(4);
    for _ in 0..50 {
        let (start, target) = (rng.quat(), rng.quat());
        let half_life = rng.range(0.05, 0.5);
        let mut results = Vec::new();
        for dts in schedules(&mut rng) {
            let mut q = start;
            for dt in &dts {
                q = damp(q, target, half_life, *dt);
            }
            results.push(q);
        }
        for q in &results[1..] {
            assert!(q.angle_between(results[0]) < 1e-6, "{}", q.angle_between(results[0]));
        }
        // The remaining angle is 2^(−1/half_life) of the initial one.
        let expected = start.angle_between(target) * (-1.0 / half_life).exp2();
        assert!((results[0].angle_between(target) - expected).abs() < 1e-12);
        // f32: within the 1e-4 rad.
        let (s32, t32) = (start.cast::<f32>(), target.cast::<f32>());
        let one = damp(s32, t32, half_life as f32, 1.0);
        for n in [30, 60, 144] {
            let mut q = s32;
            for _ in 0..n {
                q = damp(q, t32, half_life as f32, 1.0 / n as f32);
            }
            assert!(q.angle_between(one) < 1e-4);
        }
    }
    assert_eq!(damp_factor(0.0f64, 0.1), 1.0);
    assert_eq!(damp_factor(0.3f64, 0.0), 0.0);
    assert!(damp_factor(f64::NAN, 0.1).is_nan());
    // Snap and shortest path.
    let t = DQuat::from_rotation_z(2.0);
    assert!(damp(DQuat::IDENTITY, t, 0.0, 0.016).rotation_eq(t, 0.0));
    assert!(damp(DQuat::IDENTITY, -t, 0.2, 0.1).rotation_eq(damp(DQuat::IDENTITY, t, 0.2, 0.1), 1e-15));
}

#[test]
fn smooth_damp_is_frame_rate_independent_and_critically_damped() {
    let mut rng = Rng(5);
    for _ in 0..50 {
        let (start, target) = (rng.quat(), rng.quat());
        let v0 = rng.vec(1.0);
        let smooth_time = rng.range(0.1, 0.6);
        let mut results = Vec::new();
        for dts in schedules(&mut rng) {
            let (mut q, mut v) = (start, v0);
            for dt in &dts {
                q = smooth_damp(q, target, &mut v, smooth_time, *dt);
                assert!(q.is_finite() && v.is_finite());
            }
            results.push((q, v));
        }
        for (q, v) in &results[1..] {
            assert!(q.angle_between(results[0].0) < 1e-6, "{}", q.angle_between(results[0].0));
            assert!((*v - results[0].1).length() < 1e-5);
        }
    }
    // f32: the 30 / 60 / 144 Hz runs agree within the 1e-4 rad.
    let (s32, t32) = (Quat::from_rotation_x(0.4), Quat::from_axis_angle(Vec3::new(0.0, 0.6, 0.8), 2.5));
    let run = |n: usize| {
        let (mut q, mut v) = (s32, Vec3::ZERO);
        for _ in 0..n {
            q = smooth_damp(q, t32, &mut v, 0.3, 1.0 / n as f32);
        }
        q
    };
    let one = run(1);
    for n in [30, 60, 144] {
        assert!(run(n).angle_between(one) < 1e-4, "{n} Hz: {}", run(n).angle_between(one));
    }
    // From rest: no overshoot, and the angle follows θ0 (1 + ω0 t) e^(−ω0 t) exactly.
    let target = DQuat::from_axis_angle(DVec3::new(1.0, 1.0, 0.0).normalize(), 2.0);
    let (mut q, mut v) = (DQuat::IDENTITY, DVec3::ZERO);
    let omega0 = 2.0 / 0.3;
    let mut last = f64::INFINITY;
    for i in 1..=120 {
        q = smooth_damp(q, target, &mut v, 0.3, 1.0 / 120.0);
        let t = i as f64 / 120.0;
        let left = q.angle_between(target);
        assert!(left < last, "overshoot or stall at {t}");
        last = left;
        let expected = 2.0 * (1.0 + omega0 * t) * (-omega0 * t).exp();
        assert!((left - expected).abs() < 1e-12, "{left} vs {expected}");
    }
    // Shortest path: a 300° target is approached the 60° way.
    let far = DQuat::from_rotation_y(300f64.to_radians());
    let (mut q, mut v) = (DQuat::IDENTITY, DVec3::ZERO);
    q = smooth_damp(q, far, &mut v, 0.2, 0.05);
    assert!(v.y < 0.0, "went the long way: {v:?}");
    assert!(q.angle_between(DQuat::IDENTITY) < q.angle_between(far) + PI / 3.0);
    // Snap and no-op cases.
    let mut v = Vec3::new(1.0, 2.0, 3.0);
    let t32 = Quat::from_rotation_x(1.0);
    assert_eq!(smooth_damp(Quat::IDENTITY, t32, &mut v, 0.0, 0.1), t32);
    assert_eq!(v, Vec3::ZERO);
    let mut v = Vec3::X;
    assert_eq!(smooth_damp(Quat::IDENTITY, t32, &mut v, 0.3, 0.0), Quat::IDENTITY);
    assert_eq!(v, Vec3::X);
}
