//! The Markley weighted rotation mean: known answers, sign insensitivity, and agreement with a
//! brute-force minimiser of Σ wᵢ ‖R − Rᵢ‖²_F.

use putar::{DMat3, DQuat, DVec3, Error, Quat};
use std::f64::consts::PI;

mod common;
use common::Rng;

impl Rng {
    fn sign(&mut self, q: DQuat) -> DQuat {
        if self.uniform() < 0.5 {
            -q
        } else {
            q
        }
    }
}

fn frob2(a: &DMat3, b: &DMat3) -> f64 {
    let d = *a - *b;
    d.to_cols_array().iter().map(|x| x * x).sum()
}

/// Brute force: pattern search over rotation-vector perturbations from many starts, on the cost
/// Σ wᵢ ‖R − Rᵢ‖²_F evaluated with rotation matrices (no eigenvectors anywhere).
fn brute_force(quats: &[DQuat], weights: &[f64], rng: &mut Rng) -> DQuat {
    let mats: Vec<DMat3> = quats.iter().map(|q| q.to_mat3()).collect();
    let cost = |q: DQuat| {
        let r = q.to_mat3();
        mats.iter().zip(weights).map(|(m, w)| w * frob2(&r, m)).sum::<f64>()
    };
    let mut starts: Vec<DQuat> = quats.to_vec();
    starts.extend((0..20).map(|_| rng.quat()));
    let mut best = (f64::INFINITY, DQuat::IDENTITY);
    for s in starts {
        let mut q = s;
        let mut c = cost(q);
        let mut step = 0.5;
        while step > 1e-10 {
            let mut improved = false;
            for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
                for sgn in [1.0, -1.0] {
                    let cand = (DQuat::from_rotation_vector(axis * (sgn * step)) * q).normalize();
                    let cc = cost(cand);
                    if cc < c {
                        q = cand;
                        c = cc;
                        improved = true;
                    }
                }
            }
            if !improved {
                step *= 0.5;
            }
        }
        if c < best.0 {
            best = (c, q);
        }
    }
    best.1
}

#[test]
fn copies_with_either_sign_average_to_the_rotation() {
    let mut rng = Rng(1);
    for _ in 0..500 {
        let q = rng.quat();
        let n = 1 + (rng.next_u64() % 9) as usize;
        let copies: Vec<DQuat> = (0..n).map(|_| rng.sign(q)).collect();
        let m = DQuat::try_mean(&copies).unwrap();
        assert!(m.rotation_eq(q, 1e-12), "{}", m.angle_between(q));
        assert!((m.length() - 1.0).abs() < 1e-15);
        // The sign follows the (first) heaviest input.
        assert!(m.dot(copies[0]) > 0.0);
    }
}

#[test]
fn mean_of_two_is_the_slerp_midpoint() {
    let mut rng = Rng(2);
    for _ in 0..1000 {
        let (a, b) = (rng.quat(), rng.quat());
        if a.angle_between(b) > PI - 1e-3 {
            continue; // 180° apart: the midpoint is not unique
        }
        let m = DQuat::try_mean(&[rng.sign(a), rng.sign(b)]).unwrap();
        let mid = a.slerp(b, 0.5);
        assert!(m.rotation_eq(mid, 1e-10), "{}", m.angle_between(mid));
    }
}

#[test]
fn weighted_mean_matches_a_brute_force_minimiser() {
    let mut rng = Rng(3);
    for case in 0..40 {
        let n = 2 + (rng.next_u64() % 6) as usize;
        // Clustered for half the cases (the usual use), spread over SO(3) for the rest.
        let centre = rng.quat();
        let quats: Vec<DQuat> = (0..n)
            .map(|_| {
                let q = if case % 2 == 0 {
                    centre
                        * DQuat::from_rotation_vector(DVec3::new(
                            rng.uniform() - 0.5,
                            rng.uniform() - 0.5,
                            rng.uniform() - 0.5,
                        ))
                } else {
                    rng.quat()
                };
                rng.sign(q)
            })
            .collect();
        let weights: Vec<f64> = (0..n).map(|_| 0.1 + 3.0 * rng.uniform()).collect();
        let m = DQuat::try_weighted_mean(&quats, &weights).unwrap();
        let b = brute_force(&quats, &weights, &mut rng);
        assert!(m.rotation_eq(b, 1e-6), "case {case}: {} rad apart", m.angle_between(b));
        // Scaling the weights changes nothing; zero weights drop out.
        let scaled: Vec<f64> = weights.iter().map(|w| w * 1e-3).collect();
        assert!(DQuat::try_weighted_mean(&quats, &scaled).unwrap().rotation_eq(m, 1e-12));
        let mut with_zero = quats.clone();
        with_zero.push(rng.quat());
        let mut w0 = weights.clone();
        w0.push(0.0);
        assert!(DQuat::try_weighted_mean(&with_zero, &w0).unwrap().rotation_eq(m, 1e-12));
    }
}

#[test]
fn weighted_known_answer_about_one_axis() {
    // Rotations about one axis by 0 and θ with weights w0, w1: the chordal mean maximizes
    // w0 cos²(φ/2) + w1 cos²((θ − φ)/2), i.e. tan φ = w1 sin θ / (w0 + w1 cos θ).
    let theta: f64 = 1.2;
    let (w0, w1) = (1.0, 3.0);
    let phi = (w1 * theta.sin()).atan2(w0 + w1 * theta.cos());
    let m = DQuat::try_weighted_mean(&[DQuat::IDENTITY, DQuat::from_rotation_y(theta)], &[w0, w1]).unwrap();
    assert!(m.rotation_eq(DQuat::from_rotation_y(phi), 1e-13), "{m:?} vs {phi}");
    // f32 too.
    let m32 =
        Quat::try_weighted_mean(&[Quat::IDENTITY, Quat::from_rotation_y(theta as f32)], &[1.0, 3.0]).unwrap();
    assert!(m32.rotation_eq(Quat::from_rotation_y(phi as f32), 1e-6));
}

#[test]
fn bad_input_errors() {
    let q = DQuat::IDENTITY;
    assert!(matches!(DQuat::try_mean(&[]), Err(Error::LengthMismatch { expected: 1, found: 0, .. })));
    assert!(matches!(
        DQuat::try_weighted_mean(&[q, q], &[1.0]),
        Err(Error::LengthMismatch { expected: 2, found: 1, .. })
    ));
    let e = DQuat::try_weighted_mean(&[q, q], &[0.0, 0.0]).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { what: "rotation mean total weight", .. }), "{e}");
    assert!(matches!(DQuat::try_weighted_mean(&[q], &[-1.0]), Err(Error::OutOfRange { .. })));
    assert!(matches!(DQuat::try_weighted_mean(&[q], &[f64::NAN]), Err(Error::NonFinite { .. })));
    assert!(matches!(DQuat::try_mean(&[q, DQuat::NAN]), Err(Error::NonFinite { .. })));
    assert!(matches!(DQuat::try_mean(&[DQuat::ZERO]), Err(Error::ZeroLength { .. })));
    // Non-unit inputs are normalized: scale does not act as a weight.
    let (a, b) = (DQuat::from_rotation_x(0.2), DQuat::from_rotation_x(0.8));
    assert!(DQuat::try_mean(&[a * 10.0, b]).unwrap().rotation_eq(DQuat::from_rotation_x(0.5), 1e-13));
}
