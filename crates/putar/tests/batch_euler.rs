//! The Euler batch kernels (`Batch::quats_to_euler`, `Batch::euler_to_quats`): every backend
//! this CPU runs, forced explicitly, against the scalar path (`to_euler` / `from_euler`) for all
//! 24 sequences, on random and adversarial inputs, for slice lengths 0, 1, 7, 8, 9 and 1023,
//! each starting at offsets 0–3 into a larger buffer (unaligned starts).
//!
//! quats_to_euler: the gimbal-lock count must be equal; elements the scalar path reports in
//! gimbal lock must be bit-identical (the vector path hands such groups to the scalar code);
//! all others agree within 4·π·1e-16 rad (f64) and 4·π·6e-8 rad (f32) — the vector atan2
//! against libm's — with NaN exactly where the scalar result has NaN.

use putar::batch::{Backend, Batch, BatchReal};
use putar::{EulerSeq, Quaternion, Real};

mod common;
use common::Rng;

const LENGTHS: [usize; 6] = [0, 1, 7, 8, 9, 1023];
const OFFSETS: [usize; 4] = [0, 1, 2, 3];

fn simd_backends() -> Vec<Backend> {
    let b: Vec<Backend> =
        Backend::ALL.into_iter().filter(|b| b.is_available() && *b != Backend::Scalar).collect();
    println!("SIMD backends tested: {:?}", b.iter().map(|b| b.name()).collect::<Vec<_>>());
    b
}

/// The middle angles at which `seq` is in gimbal lock.
fn lock_middles(seq: EulerSeq) -> [f64; 2] {
    use std::f64::consts::{FRAC_PI_2, PI};
    if seq.is_proper() {
        [0.0, PI]
    } else {
        [FRAC_PI_2, -FRAC_PI_2]
    }
}

/// Random unit quaternions, then (with `adversarial`) a mix of: exact and near gimbal lock of
/// `seq` (middle angle at the lock value, and within 0.5–2 thresholds of it), ±q, non-unit
/// scales from 1e-200 to 1e200, zero, NaN, infinite, subnormal and axis-aligned quaternions.
fn quats<T: Real>(rng: &mut Rng, seq: EulerSeq, n: usize, adversarial: bool) -> Vec<Quaternion<T>> {
    let eps = EulerSeq::gimbal_threshold::<T>().to_f64();
    (0..n)
        .map(|_| {
            let q = rng.quat();
            if !adversarial {
                return q.cast();
            }
            let pick = rng.next_u64() % 16;
            let angle = |rng: &mut Rng| rng.range(-3.2, 3.2);
            let q: Quaternion<f64> = match pick {
                0 | 1 => {
                    let m = lock_middles(seq)[(rng.next_u64() % 2) as usize];
                    Quaternion::from_euler(seq, [angle(rng), m, angle(rng)])
                }
                2 | 3 => {
                    // Near the threshold on either side.
                    let m = lock_middles(seq)[(rng.next_u64() % 2) as usize];
                    let off = eps * rng.range(0.5, 2.0) * if rng.uniform() < 0.5 { -1.0 } else { 1.0 };
                    Quaternion::from_euler(seq, [angle(rng), m + off, angle(rng)])
                }
                4 => -q,
                5 => q * 10f64.powf(rng.range(-200.0, 200.0)),
                6 => q * rng.range(0.5, 2.0),
                7 => Quaternion::from_xyzw(0.0, 0.0, 0.0, 0.0),
                8 => Quaternion::from_xyzw(f64::NAN, q.y, q.z, q.w),
                9 => Quaternion::from_xyzw(q.x, f64::INFINITY, q.z, q.w),
                10 => Quaternion::from_xyzw(5e-324, 0.0, -5e-324, 5e-324),
                11 => {
                    // Axis-aligned: components 0 or ±1/√2 or ±1.
                    let c = [0.0, 1.0, -1.0, std::f64::consts::FRAC_1_SQRT_2];
                    let mut v = [0.0; 4];
                    for x in &mut v {
                        *x = c[(rng.next_u64() % 4) as usize];
                    }
                    if v == [0.0; 4] {
                        v[3] = 1.0;
                    }
                    Quaternion::from_array(v)
                }
                _ => q,
            };
            q.cast()
        })
        .collect()
}

fn check_to_euler<T: BatchReal>(tol: f64, seed: u64) {
    let mut rng = Rng(seed);
    let scalar = Batch::scalar();
    let mut max_err = 0.0f64;
    let mut locks = 0usize;
    for backend in simd_backends() {
        let fast = Batch::new(backend).unwrap();
        for seq in EulerSeq::ALL {
            for adversarial in [false, true] {
                for n in LENGTHS {
                    for off in OFFSETS {
                        let q = quats::<T>(&mut rng, seq, n + off, adversarial);
                        let q = &q[off..];
                        let mut want = vec![[T::ZERO; 3]; n];
                        let mut got = vec![[T::ZERO; 3]; n + off];
                        let lw = scalar.quats_to_euler(seq, q, &mut want).unwrap();
                        let lg = fast.quats_to_euler(seq, q, &mut got[off..]).unwrap();
                        let what =
                            format!("{} {seq} n={n} off={off} adversarial={adversarial}", backend.name());
                        assert_eq!(lw, lg, "{what}: gimbal-lock counts differ");
                        locks += lw;
                        for (i, ((w, g), qi)) in want.iter().zip(&got[off..]).zip(q).enumerate() {
                            let (_, lock) = qi.to_euler(seq);
                            if lock {
                                assert_eq!(w, g, "{what}: element {i} ({qi:?}) in gimbal lock");
                                continue;
                            }
                            for c in 0..3 {
                                let (x, y) = (w[c].to_f64(), g[c].to_f64());
                                if x.is_nan() || y.is_nan() {
                                    assert!(x.is_nan() && y.is_nan(), "{what}: element {i}[{c}] {x} vs {y}");
                                    continue;
                                }
                                let err = (x - y).abs();
                                max_err = max_err.max(err);
                                assert!(
                                    err <= tol,
                                    "{what}: element {i}[{c}] of {qi:?}: {x} (scalar) vs {y}, error {err:e}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
    println!("{}: max |simd − scalar| = {max_err:e} rad; {locks} gimbal locks", core::any::type_name::<T>());
    assert!(locks > 0 || simd_backends().is_empty(), "the adversarial sets must contain gimbal lock");
}

#[test]
fn quats_to_euler_f64_matches_scalar() {
    check_to_euler::<f64>(4.0 * std::f64::consts::PI * 1e-16, 0xE0_1E5);
}

#[test]
fn quats_to_euler_f32_matches_scalar() {
    check_to_euler::<f32>(4.0 * std::f64::consts::PI * 6e-8, 0xF3_2E0);
}

/// The lock flag and the angles at exact gimbal lock, for every sequence and backend: the
/// count equals the number of locked inputs, the third angle is 0 (for extrinsic sequences as
/// for intrinsic ones, as scipy does), and the angles reproduce the rotation.
#[test]
fn quats_to_euler_gimbal_lock_for_every_sequence() {
    let mut rng = Rng(77);
    for backend in Backend::ALL.into_iter().filter(|b| b.is_available()) {
        let batch = Batch::new(backend).unwrap();
        for seq in EulerSeq::ALL {
            let q: Vec<Quaternion<f64>> = (0..37)
                .map(|i| {
                    let m = lock_middles(seq)[i % 2];
                    Quaternion::from_euler(seq, [rng.range(-3.0, 3.0), m, rng.range(-3.0, 3.0)])
                })
                .collect();
            let mut out = vec![[0.0; 3]; q.len()];
            let locked = batch.quats_to_euler(seq, &q, &mut out).unwrap();
            assert_eq!(locked, q.len(), "{} {seq}", backend.name());
            for (a, q) in out.iter().zip(&q) {
                assert_eq!(a[2], 0.0, "{} {seq}: {a:?}", backend.name());
                assert!(Quaternion::from_euler(seq, *a).rotation_eq(*q, 1e-12), "{} {seq}", backend.name());
            }
        }
    }
}

/// Round trip on random angles inside scipy's ranges: the angles come back.
#[test]
fn quats_to_euler_round_trip() {
    let mut rng = Rng(5);
    let fast = Batch::best();
    for seq in EulerSeq::ALL {
        let angles: Vec<[f64; 3]> = (0..1000)
            .map(|_| {
                let mid = if seq.is_proper() { rng.range(0.01, 3.1) } else { rng.range(-1.56, 1.56) };
                [rng.range(-3.1, 3.1), mid, rng.range(-3.1, 3.1)]
            })
            .collect();
        let q: Vec<Quaternion<f64>> = angles.iter().map(|a| Quaternion::from_euler(seq, *a)).collect();
        let mut back = vec![[0.0; 3]; q.len()];
        assert_eq!(fast.quats_to_euler(seq, &q, &mut back).unwrap(), 0);
        for (a, b) in angles.iter().zip(&back) {
            for c in 0..3 {
                assert!((a[c] - b[c]).abs() < 1e-12, "{seq}: {a:?} vs {b:?}");
            }
        }
    }
}

#[test]
fn quats_to_euler_rejects_length_mismatch() {
    let q = [Quaternion::<f64>::IDENTITY; 3];
    let mut out = [[0.0; 3]; 2];
    for backend in Backend::ALL.into_iter().filter(|b| b.is_available()) {
        let err = Batch::new(backend).unwrap().quats_to_euler(EulerSeq::XYZ, &q, &mut out).unwrap_err();
        assert!(err.to_string().contains("quats_to_euler"), "{err}");
    }
}

fn check_from_euler<T: BatchReal>(tol: f64) {
    let mut rng = Rng(0xA11);
    let scalar = Batch::scalar();
    let mut max_err = 0.0f64;
    for backend in simd_backends() {
        let fast = Batch::new(backend).unwrap();
        for seq in EulerSeq::ALL {
            for n in LENGTHS {
                for off in OFFSETS {
                    let angles: Vec<[T; 3]> = (0..n + off)
                        .map(|_| {
                            let mut a = [0.0; 3];
                            for x in &mut a {
                                *x = match rng.next_u64() % 12 {
                                    0 => rng.range(-1e7, 1e7), // beyond the vector reduction of f32
                                    1 => f64::NAN,
                                    2 => 0.0,
                                    3 => std::f64::consts::FRAC_PI_2,
                                    _ => rng.range(-10.0, 10.0),
                                };
                            }
                            a.map(T::from_f64)
                        })
                        .collect();
                    let a = &angles[off..];
                    let mut want = vec![Quaternion::<T>::IDENTITY; n];
                    let mut got = vec![Quaternion::<T>::IDENTITY; n + off];
                    scalar.euler_to_quats(seq, a, &mut want).unwrap();
                    fast.euler_to_quats(seq, a, &mut got[off..]).unwrap();
                    for (i, (w, g)) in want.iter().zip(&got[off..]).enumerate() {
                        let (w, g) = (w.to_array(), g.to_array());
                        for c in 0..4 {
                            let (x, y) = (w[c].to_f64(), g[c].to_f64());
                            if x.is_nan() || y.is_nan() {
                                assert!(x.is_nan() && y.is_nan(), "{} {seq} {i}: {x} vs {y}", backend.name());
                                continue;
                            }
                            let err = (x - y).abs();
                            max_err = max_err.max(err);
                            assert!(
                                err <= tol,
                                "{} {seq} n={n} off={off} {i}[{c}]: {x} vs {y}",
                                backend.name()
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
fn euler_to_quats_f64_matches_scalar() {
    check_from_euler::<f64>(4e-15);
}

#[test]
fn euler_to_quats_f32_matches_scalar() {
    check_from_euler::<f32>(1e-6);
}
