//! `Batch::slerp_pair_at` (one key pair sampled at many parameters): every backend this CPU
//! runs, forced explicitly, against the scalar path, for slice lengths 0, 1, 7, 8, 9 and 1023
//! at offsets 0–3, on random and adversarial pairs (equal, opposite sign, 180° apart, 1e-9
//! apart) and parameters (0, 1, outside [0, 1], huge, NaN); and the scalar path against
//! `Quaternion::slerp`. Tolerance per component: 1e-15 (f64) / 1e-6 (f32) times (1 + |t|).

use putar::batch::{Backend, Batch, BatchReal};
use putar::Quaternion;

mod common;
use common::Rng;

const LENGTHS: [usize; 6] = [0, 1, 7, 8, 9, 1023];
const OFFSETS: [usize; 4] = [0, 1, 2, 3];

fn pairs(rng: &mut Rng) -> Vec<(Quaternion<f64>, Quaternion<f64>)> {
    let mut v = Vec::new();
    for _ in 0..6 {
        let a = rng.quat();
        let b = rng.quat();
        let tiny = (a * Quaternion::from_rotation_y(1e-9)).normalize();
        let half_turn = (a * Quaternion::from_rotation_x(std::f64::consts::PI)).normalize();
        let near_half = (a * Quaternion::from_rotation_z(std::f64::consts::PI - 1e-7)).normalize();
        v.extend([(a, b), (a, -b), (a, a), (a, -a), (a, tiny), (a, half_turn), (a, near_half)]);
    }
    v
}

fn params(rng: &mut Rng, n: usize, huge: f64) -> Vec<f64> {
    (0..n)
        .map(|_| match rng.next_u64() % 16 {
            0 => 0.0,
            1 => 1.0,
            2 => rng.range(-3.0, 4.0),
            3 => rng.range(-huge, huge),
            4 => f64::NAN,
            _ => rng.uniform(),
        })
        .collect()
}

fn check<T: BatchReal>(tol: f64, huge: f64) {
    let mut rng = Rng(0x5A3);
    let scalar = Batch::scalar();
    let mut max_err = 0.0f64;
    let backends: Vec<Backend> =
        Backend::ALL.into_iter().filter(|b| b.is_available() && *b != Backend::Scalar).collect();
    println!("SIMD backends tested: {:?}", backends.iter().map(|b| b.name()).collect::<Vec<_>>());
    for backend in backends {
        let fast = Batch::new(backend).unwrap();
        for (a, b) in pairs(&mut rng) {
            let (a, b) = (a.cast::<T>(), b.cast::<T>());
            for n in LENGTHS {
                for off in OFFSETS {
                    let t: Vec<T> = params(&mut rng, n + off, huge).into_iter().map(T::from_f64).collect();
                    let t = &t[off..];
                    let mut want = vec![Quaternion::<T>::IDENTITY; n];
                    let mut got = vec![Quaternion::<T>::IDENTITY; n + off];
                    scalar.slerp_pair_at(a, b, t, &mut want).unwrap();
                    fast.slerp_pair_at(a, b, t, &mut got[off..]).unwrap();
                    for (i, (w, g)) in want.iter().zip(&got[off..]).enumerate() {
                        for (c, (x, y)) in w.to_array().iter().zip(g.to_array()).enumerate() {
                            let (x, y) = (x.to_f64(), y.to_f64());
                            if x.is_nan() || y.is_nan() {
                                assert!(
                                    x.is_nan() && y.is_nan(),
                                    "{} t={:?}: {x} vs {y}",
                                    backend.name(),
                                    t[i]
                                );
                                continue;
                            }
                            // Large parameters: the argument t θ / 2 itself is rounded differently.
                            let err = (x - y).abs() / (1.0 + t[i].to_f64().abs());
                            max_err = max_err.max(err);
                            assert!(
                                err <= tol,
                                "{} {a:?}→{b:?} t={:?} [{c}]: {x} (scalar) vs {y}, error {err:e}",
                                backend.name(),
                                t[i]
                            );
                        }
                    }
                }
            }
        }
    }
    println!("{}: max |simd − scalar| = {max_err:e}", core::any::type_name::<T>());
}

#[test]
fn slerp_pair_at_f64_matches_scalar() {
    check::<f64>(1e-15, 1e7);
}

#[test]
fn slerp_pair_at_f32_matches_scalar() {
    check::<f32>(1e-6, 1e5);
}

/// The kernel is the shortest-path slerp: it matches `Quaternion::slerp` as a rotation.
#[test]
fn slerp_pair_at_is_slerp() {
    let mut rng = Rng(9);
    for backend in Backend::ALL.into_iter().filter(|b| b.is_available()) {
        let batch = Batch::new(backend).unwrap();
        for _ in 0..50 {
            let (a, b) = (rng.quat(), rng.quat());
            let t: Vec<f64> = (0..33).map(|_| rng.uniform()).collect();
            let mut out = vec![Quaternion::IDENTITY; t.len()];
            batch.slerp_pair_at(a, b, &t, &mut out).unwrap();
            for (q, &t) in out.iter().zip(&t) {
                let want = a.slerp(b, t);
                assert!(q.rotation_eq(want, 1e-14), "{}: t={t}: {q:?} vs {want:?}", backend.name());
                assert!((q.length() - 1.0).abs() < 1e-15);
            }
        }
    }
}

#[test]
fn slerp_pair_at_rejects_length_mismatch() {
    let mut out = [Quaternion::<f32>::IDENTITY; 2];
    let err = Batch::best()
        .slerp_pair_at(Quaternion::IDENTITY, Quaternion::IDENTITY, &[0.5; 3], &mut out)
        .unwrap_err();
    assert!(err.to_string().contains("slerp_pair_at"), "{err}");
}
