//! Accuracy of the quaternion → matrix → quaternion round trip, asserted:
//! f32 `from_mat3(to_mat3(q))` within 1e-6 rad of q over 1,000,000 random q and the adversarial
//! set; f64 within 1e-14 rad.
//!
//! How the error is measured: the rotation angle of the relative quaternion q̄ · back, as
//! 2·atan2(|v|, |w|), computed in f64 from the exact values of the input q and the result
//! (f32 values are exact in f64, so for f32 the measurement adds nothing; for f64 it adds a few
//! 1e-16, far below the 1e-14 bound). atan2 of |v| and |w| is accurate for tiny angles, where
//! 2·acos(w) would be stuck at multiples of √ε. Both quaternions are normalized in f64 first,
//! so the measure is the angle between the rotations they represent.
//!
//! The random quaternions are uniform on S³ (Shoemake's method from a fixed-seed SplitMix64),
//! generated in f64 and rounded to the tested type.

use putar::{Quaternion, Real, Vector3};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

const RANDOM_CASES: usize = 1_000_000;

mod common;
use common::Rng;

/// Angle in radians between the rotations of q and r, measured in f64 (see the module docs).
fn angle_error<T: Real>(q: Quaternion<T>, r: Quaternion<T>) -> f64 {
    let q = q.cast::<f64>().normalize();
    let r = r.cast::<f64>().normalize();
    let rel = q.conjugate() * r;
    2.0 * rel.xyz().length().atan2(rel.w.abs())
}

/// The adversarial set: half turns about axes and diagonals, angles within 1e-12..1e-1 of
/// 0 and of π, the "nice" quaternions with their signed permutations, and rotations placed on
/// the switching surfaces of the Shepperd branch (trace equal to a diagonal entry, two
/// diagonal entries equal).
fn adversarial() -> Vec<Quaternion<f64>> {
    let mut out = Vec::new();
    let h = FRAC_1_SQRT_2;
    let s3 = 1.0 / 3f64.sqrt();
    let axes = [
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.0, 1.0, 0.0),
        Vector3::new(0.0, 0.0, 1.0),
        Vector3::new(h, h, 0.0),
        Vector3::new(h, -h, 0.0),
        Vector3::new(0.0, h, h),
        Vector3::new(h, 0.0, -h),
        Vector3::new(s3, s3, s3),
        Vector3::new(-s3, s3, s3),
        Vector3::new(s3, -s3, s3),
        Vector3::new(s3, s3, -s3),
    ];
    let mut rng = Rng(2024);
    let mut all_axes: Vec<Vector3<f64>> = axes.iter().flat_map(|&a| [a, -a]).collect();
    for _ in 0..40 {
        all_axes.push(rng.unit_vec());
    }
    for &a in &all_axes {
        out.push(Quaternion::pure(a));
        for e in 1..=12 {
            let d = 10f64.powi(-e);
            out.push(Quaternion::from_axis_angle(a, d));
            out.push(Quaternion::from_axis_angle(a, -d));
            out.push(Quaternion::from_axis_angle(a, PI - d));
            out.push(Quaternion::from_axis_angle(a, PI + d));
        }
        for k in 0..=32 {
            out.push(Quaternion::from_axis_angle(a, k as f64 * PI / 16.0));
        }
    }
    let nice = [[1.0, 0.0, 0.0, 0.0], [0.5, 0.5, 0.5, 0.5], [h, h, 0.0, 0.0], [h, 0.0, -h, 0.0]];
    for c in nice {
        for rot in 0..4 {
            for signs in 0..16u32 {
                let mut a = [0.0; 4];
                for i in 0..4 {
                    a[(i + rot) % 4] = if signs & (1 << i) != 0 { -c[i] } else { c[i] };
                }
                out.push(Quaternion::from_array(a));
            }
        }
    }
    // Branch switching surfaces: trace = m00 ⇔ w² = x²; m00 = m11 ⇔ x² = y²; plus tiny offsets.
    for _ in 0..2000 {
        let q = rng.quat();
        let (x, y, z, w) = (q.x, q.y, q.z, q.w);
        let tweak = 1.0 + (rng.uniform() - 0.5) * 1e-12;
        for cand in [
            Quaternion::from_xyzw(x, y, z, x.abs() * tweak),
            Quaternion::from_xyzw(x, x * tweak, z, w),
            Quaternion::from_xyzw(x, y, y * tweak, w),
            Quaternion::from_xyzw(z * tweak, y, z, w),
            Quaternion::from_xyzw(x, y, z, z.abs() * tweak),
        ] {
            out.push(cand.normalize());
        }
    }
    out
}

struct Stats {
    max: f64,
    sum: f64,
    n: usize,
    worst: String,
}

fn round_trip_stats<T: Real>(inputs: impl Iterator<Item = Quaternion<f64>>) -> Stats {
    let mut st = Stats { max: 0.0, sum: 0.0, n: 0, worst: String::new() };
    for q64 in inputs {
        let q = q64.cast::<T>();
        let back = Quaternion::from_mat3(&q.to_mat3());
        let e = angle_error(q, back);
        assert!(!e.is_nan(), "NaN from {q:?}");
        if e > st.max {
            st.max = e;
            st.worst = format!("{q:?}");
        }
        st.sum += e;
        st.n += 1;
    }
    st
}

fn check(name: &str, bound: f64, st: Stats) {
    eprintln!(
        "{name}: n = {}, max {:e} rad, mean {:e} rad (bound {bound:e}); worst input {}",
        st.n,
        st.max,
        st.sum / st.n as f64,
        st.worst
    );
    assert!(st.max <= bound, "{name}: max error {:e} rad exceeds {bound:e} at {}", st.max, st.worst);
}

#[test]
fn f32_matrix_round_trip_within_1e_6_rad_over_a_million_random() {
    let mut rng = Rng(1);
    let st = round_trip_stats::<f32>((0..RANDOM_CASES).map(|_| rng.quat()));
    assert_eq!(st.n, RANDOM_CASES);
    check("f32 random", 1e-6, st);
}

#[test]
fn f32_matrix_round_trip_within_1e_6_rad_on_adversarial_set() {
    let set = adversarial();
    assert!(set.len() > 10_000);
    check("f32 adversarial", 1e-6, round_trip_stats::<f32>(set.into_iter()));
}

#[test]
fn f64_matrix_round_trip_within_1e_14_rad_over_a_million_random() {
    let mut rng = Rng(2);
    let st = round_trip_stats::<f64>((0..RANDOM_CASES).map(|_| rng.quat()));
    assert_eq!(st.n, RANDOM_CASES);
    check("f64 random", 1e-14, st);
}

#[test]
fn f64_matrix_round_trip_within_1e_14_rad_on_adversarial_set() {
    check("f64 adversarial", 1e-14, round_trip_stats::<f64>(adversarial().into_iter()));
}

/// The checked and nearest-rotation paths meet the same bounds on a sample (they are slower,
/// so 20,000 cases each).
#[test]
fn checked_and_nearest_paths_meet_the_same_bounds() {
    let mut rng = Rng(3);
    let (mut w32, mut w64, mut n32, mut n64) = (0f64, 0f64, 0f64, 0f64);
    for _ in 0..20_000 {
        let q = rng.quat();
        let (qf, qd) = (q.cast::<f32>(), q);
        w32 = w32.max(angle_error(qf, Quaternion::try_from_mat3(&qf.to_mat3()).unwrap()));
        w64 = w64.max(angle_error(qd, Quaternion::try_from_mat3(&qd.to_mat3()).unwrap()));
        n32 = n32.max(angle_error(qf, Quaternion::from_mat3_nearest(&qf.to_mat3()).unwrap()));
        n64 = n64.max(angle_error(qd, Quaternion::from_mat3_nearest(&qd.to_mat3()).unwrap()));
    }
    eprintln!("try_from_mat3: f32 {w32:e}, f64 {w64:e}; from_mat3_nearest: f32 {n32:e}, f64 {n64:e} rad");
    assert!(w32 <= 1e-6 && n32 <= 1e-6, "f32: {w32:e} {n32:e}");
    assert!(w64 <= 1e-14 && n64 <= 1e-14, "f64: {w64:e} {n64:e}");
}
