//! Batch kernels: every backend this CPU runs is checked against the scalar reference path,
//! on random and adversarial inputs, for slice lengths 0, 1, 7, 8, 9, 1023 and 1024, each
//! starting at offsets 0–3 into a larger buffer (unaligned starts for the SIMD loads).
//!
//! Tolerances (max |simd − scalar| per component, relative to 1 + the magnitude of the
//! scalar result): 2e-6 (f32) / 1e-14 (f64) for slerp (polynomial sine and arc-cosine), and
//! 1e-6 (f32) / 1e-14 (f64) for the rest (fused multiply-adds change the last bits). A NaN in
//! the scalar result must be a NaN in the SIMD result and vice versa.

use putar::batch::{self, Backend, Batch};
use putar::{Error, EulerSeq, Matrix3, Quaternion, Real, Vector3};

const LENGTHS: [usize; 7] = [0, 1, 7, 8, 9, 1023, 1024];
const OFFSETS: [usize; 4] = [0, 1, 2, 3];

mod common;
use common::Rng;

impl Rng {
    /// Uniform in [−1, 1).
    fn signed_unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn unit_quat<T: Real>(&mut self) -> Quaternion<T> {
        let q = Quaternion::<f64>::from_xyzw(self.normal(), self.normal(), self.normal(), self.normal())
            .normalize();
        q.cast()
    }
    fn vec3<T: Real>(&mut self, scale: f64) -> Vector3<T> {
        Vector3::new(self.signed_unit() * scale, self.signed_unit() * scale, self.signed_unit() * scale)
            .cast()
    }
}

fn backends() -> Vec<Backend> {
    let avail: Vec<Backend> = Backend::ALL.into_iter().filter(|b| b.is_available()).collect();
    println!("batch backends tested on this CPU: {:?}", avail.iter().map(|b| b.name()).collect::<Vec<_>>());
    avail
}

#[test]
fn backend_availability_matches_the_cpu() {
    assert!(Backend::Scalar.is_available());
    #[cfg(target_arch = "x86_64")]
    {
        assert!(Backend::Sse2.is_available(), "SSE2 is the x86-64 baseline");
        let has = std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
        assert_eq!(Backend::Avx2.is_available(), has);
        println!("AVX2+FMA on this CPU: {has}");
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        assert!(!Backend::Sse2.is_available() && !Backend::Avx2.is_available());
    }
    for b in Backend::ALL {
        match Batch::new(b) {
            Ok(batch) => assert_eq!(batch.backend(), b),
            Err(e) => {
                assert!(!b.is_available());
                assert!(matches!(e, Error::OutOfRange { .. }));
                assert!(e.to_string().contains("not supported by this CPU"));
            }
        }
    }
    assert_eq!(Batch::best().backend(), Backend::best());
}

/// Closeness of results made of `k` components each (3 for vectors, 4 for quaternions, 9 for
/// matrices): |scalar − simd| ≤ tol · (1 + largest |component| of that scalar result), with
/// NaN exactly where the scalar result has NaN.
fn close_k<T: Real>(a: &[T], b: &[T], k: usize, tol: f64, what: &str) {
    assert_eq!(a.len(), b.len());
    for (g, (ga, gb)) in a.chunks(k).zip(b.chunks(k)).enumerate() {
        let scale = 1.0 + ga.iter().map(|x| x.to_f64().abs()).filter(|x| x.is_finite()).fold(0.0, f64::max);
        for (i, (&x, &y)) in ga.iter().zip(gb).enumerate() {
            let (x, y) = (x.to_f64(), y.to_f64());
            if x.is_nan() || y.is_nan() {
                assert!(x.is_nan() && y.is_nan(), "{what}: element {g}[{i}]: {x} vs {y} (NaN mismatch)");
                continue;
            }
            if x.is_infinite() || y.is_infinite() {
                assert_eq!(x, y, "{what}: element {g}[{i}]");
                continue;
            }
            let err = (x - y).abs() / scale;
            assert!(err <= tol, "{what}: element {g}[{i}]: {x} (scalar) vs {y}, error {err:e} > {tol:e}");
        }
    }
}

fn close<T: Real>(a: &[T], b: &[T], tol: f64, what: &str) {
    let k = if what.contains("mat3") && !what.contains("mat3_to") {
        9
    } else if a.len() % 4 == 0 && !what.contains("rotate") {
        4
    } else {
        3
    };
    close_k(a, b, k, tol, what)
}

fn flat_q<T: Real>(q: &[Quaternion<T>]) -> Vec<T> {
    q.iter().flat_map(|q| q.to_array()).collect()
}
fn flat_v<T: Real>(v: &[Vector3<T>]) -> Vec<T> {
    v.iter().flat_map(|v| [v.x, v.y, v.z]).collect()
}
fn flat_m<T: Real>(m: &[Matrix3<T>]) -> Vec<T> {
    m.iter().flat_map(|m| [m.x_axis, m.y_axis, m.z_axis]).flat_map(|v| [v.x, v.y, v.z]).collect()
}

/// Random unit quaternions mixed with adversarial ones.
fn quats<T: Real>(rng: &mut Rng, n: usize, adversarial: bool) -> Vec<Quaternion<T>> {
    (0..n)
        .map(|i| {
            if !adversarial {
                return rng.unit_quat();
            }
            let h = T::from_f64(std::f64::consts::FRAC_1_SQRT_2);
            match i % 9 {
                0 => Quaternion::IDENTITY,
                1 => Quaternion::from_xyzw(T::ZERO, T::ONE, T::ZERO, T::ZERO), // 180° about y
                2 => Quaternion::from_xyzw(h, T::ZERO, h, T::ZERO),            // 180°, w = 0
                3 => -Quaternion::IDENTITY,
                4 => Quaternion::from_rotation_x(T::from_f64(1e-8)),
                5 => Quaternion::from_rotation_z(T::from_f64(std::f64::consts::PI - 1e-6)),
                6 => -rng.unit_quat::<T>(),
                7 => Quaternion::from_xyzw(
                    T::from_f64(0.5),
                    T::from_f64(-0.5),
                    T::from_f64(0.5),
                    T::from_f64(-0.5),
                ),
                _ => rng.unit_quat(),
            }
        })
        .collect()
}

/// Partners for pairwise kernels: random, or near / equal / antipodal to `a`.
fn partners<T: Real>(rng: &mut Rng, a: &[Quaternion<T>], adversarial: bool) -> Vec<Quaternion<T>> {
    a.iter()
        .enumerate()
        .map(|(i, &q)| {
            if !adversarial {
                return rng.unit_quat();
            }
            match i % 6 {
                0 => q,
                1 => -q,
                2 => (q * Quaternion::from_rotation_y(T::from_f64(1e-4))).normalize(),
                3 => -(q * Quaternion::from_rotation_x(T::from_f64(3e-7))),
                4 => Quaternion::from_xyzw(-q.y, q.x, -q.w, q.z), // perpendicular: dot = 0
                _ => rng.unit_quat(),
            }
        })
        .collect()
}

fn vectors<T: Real>(rng: &mut Rng, n: usize, adversarial: bool) -> Vec<Vector3<T>> {
    (0..n)
        .map(|i| {
            if !adversarial {
                return rng.vec3(10.0);
            }
            match i % 7 {
                0 => Vector3::ZERO,
                1 => rng.vec3(1e-30),
                2 => rng.vec3(1e20),
                3 => Vector3::new(T::ONE, T::NAN, T::ZERO),
                4 => Vector3::new(T::INFINITY, T::ZERO, T::ZERO),
                _ => rng.vec3(1.0),
            }
        })
        .collect()
}

/// Rotation matrices with all four Shepperd branches and exact 180° turns.
fn matrices<T: Real>(rng: &mut Rng, n: usize, adversarial: bool) -> Vec<Matrix3<T>> {
    (0..n)
        .map(|i| {
            if !adversarial {
                return rng.unit_quat::<T>().to_mat3();
            }
            let d = |a: f64, b: f64, c: f64| Matrix3::from_diagonal(Vector3::new(a, b, c).cast::<T>());
            match i % 6 {
                0 => d(-1.0, 1.0, -1.0),
                1 => d(1.0, -1.0, -1.0),
                2 => d(-1.0, -1.0, 1.0),
                3 => Matrix3::IDENTITY,
                4 => Quaternion::<T>::from_axis_angle(
                    rng.vec3::<f64>(1.0).normalize().cast(),
                    T::from_f64(std::f64::consts::PI - 2e-6),
                )
                .to_mat3(),
                _ => rng.unit_quat::<T>().to_mat3(),
            }
        })
        .collect()
}

fn params<T: Real>(rng: &mut Rng, n: usize, adversarial: bool) -> Vec<T> {
    (0..n)
        .map(|i| {
            let t = if !adversarial {
                (rng.signed_unit() + 1.0) / 2.0
            } else {
                match (i % 24, i % 8) {
                    // With a random partner (i % 6 == 5 in `partners`) t θ is far beyond the
                    // vector sine's range: the scalar path must take the group.
                    (23, _) => 1e7,
                    (_, 0) => 0.0,
                    (_, 1) => 1.0,
                    (_, 2) => -0.5,
                    (_, 3) => 2.0,
                    (_, 4) => 3.0,
                    (_, 5) => 0.5,
                    _ => (rng.signed_unit() + 1.0) / 2.0,
                }
            };
            T::from_f64(t)
        })
        .collect()
}

/// Runs `check(backend, len, offset, adversarial)` over every case.
fn for_all_cases(mut check: impl FnMut(Batch, usize, usize, bool)) {
    for b in backends() {
        let batch = Batch::new(b).unwrap();
        for &n in &LENGTHS {
            for &off in &OFFSETS {
                for adv in [false, true] {
                    check(batch, n, off, adv);
                }
            }
        }
    }
}

macro_rules! batch_tests {
    ($modname:ident, $t:ty, $tol:expr, $slerp_tol:expr) => {
        mod $modname {
            use super::*;
            type T = $t;
            const TOL: f64 = $tol;
            const SLERP_TOL: f64 = $slerp_tol;

            #[test]
            fn scalar_backend_is_the_core_operation() {
                let mut rng = Rng(1);
                let a = quats::<T>(&mut rng, 50, true);
                let b = partners::<T>(&mut rng, &a, true);
                let v = vectors::<T>(&mut rng, 50, false);
                let t = params::<T>(&mut rng, 50, false);
                let s = Batch::scalar();
                let mut o = vec![Quaternion::ZERO; 50];
                s.mul_pairs(&a, &b, &mut o).unwrap();
                assert!(o.iter().zip(a.iter().zip(&b)).all(|(o, (x, y))| *o == *x * *y));
                s.slerp_pairs_each(&a, &b, &t, &mut o).unwrap();
                for i in 0..50 {
                    assert_eq!(o[i], a[i].slerp(b[i], t[i]));
                }
                s.slerp_fast_pairs_each(&a, &b, &t, &mut o).unwrap();
                for i in 0..50 {
                    assert_eq!(o[i], a[i].slerp_fast(b[i], t[i]));
                }
                let mut ov = vec![Vector3::ZERO; 50];
                s.rotate_each(&a, &v, &mut ov).unwrap();
                for i in 0..50 {
                    assert_eq!(ov[i], a[i] * v[i]);
                }
            }

            #[test]
            fn rotate_vectors_into_and_in_place_match_scalar() {
                let mut rng = Rng(2);
                for_all_cases(|batch, n, off, adv| {
                    let q =
                        if adv { Quaternion::from_xyzw(0.0, 1.0, 0.0, 0.0) } else { rng.unit_quat::<T>() };
                    let buf = vectors::<T>(&mut rng, n + off, adv);
                    let v = &buf[off..];
                    let mut want = vec![Vector3::ZERO; n];
                    Batch::scalar().rotate_vectors_into(q, v, &mut want).unwrap();
                    let mut got_buf = vec![Vector3::ZERO; n + off];
                    batch.rotate_vectors_into(q, v, &mut got_buf[off..]).unwrap();
                    let what = format!("{} rotate_vectors_into n={n} off={off}", batch.backend().name());
                    close(&flat_v(&want), &flat_v(&got_buf[off..]), TOL, &what);
                    let mut inplace = buf.clone();
                    batch.rotate_vectors(q, &mut inplace[off..]);
                    close(&flat_v(&want), &flat_v(&inplace[off..]), TOL, &format!("{what} (in place)"));
                    // Elements before the start are untouched.
                    assert_eq!(flat_v(&inplace[..off]), flat_v(&buf[..off]));
                });
            }

            #[test]
            fn rotate_each_matches_scalar() {
                let mut rng = Rng(3);
                for_all_cases(|batch, n, off, adv| {
                    let qb = quats::<T>(&mut rng, n + off, adv);
                    let vb = vectors::<T>(&mut rng, n + off, adv);
                    let (q, v) = (&qb[off..], &vb[off..]);
                    let mut want = vec![Vector3::ZERO; n];
                    let mut got = vec![Vector3::ZERO; n + off];
                    Batch::scalar().rotate_each(q, v, &mut want).unwrap();
                    batch.rotate_each(q, v, &mut got[off..]).unwrap();
                    let what = format!("{} rotate_each n={n} off={off}", batch.backend().name());
                    close(&flat_v(&want), &flat_v(&got[off..]), TOL, &what);
                });
            }

            #[test]
            fn mul_pairs_matches_scalar() {
                let mut rng = Rng(4);
                for_all_cases(|batch, n, off, adv| {
                    let ab = quats::<T>(&mut rng, n + off, adv);
                    let bb = partners::<T>(&mut rng, &ab, adv);
                    let mut want = vec![Quaternion::ZERO; n];
                    let mut got = vec![Quaternion::ZERO; n + off];
                    Batch::scalar().mul_pairs(&ab[off..], &bb[off..], &mut want).unwrap();
                    batch.mul_pairs(&ab[off..], &bb[off..], &mut got[off..]).unwrap();
                    let what = format!("{} mul_pairs n={n} off={off}", batch.backend().name());
                    close(&flat_q(&want), &flat_q(&got[off..]), TOL, &what);
                });
            }

            #[test]
            fn slerp_and_nlerp_pairs_match_scalar() {
                let mut rng = Rng(5);
                for_all_cases(|batch, n, off, adv| {
                    let ab = quats::<T>(&mut rng, n + off, adv);
                    let bb = partners::<T>(&mut rng, &ab, adv);
                    let tb = params::<T>(&mut rng, n + off, adv);
                    let (a, b, t) = (&ab[off..], &bb[off..], &tb[off..]);
                    let name = batch.backend().name();
                    let s = Batch::scalar();
                    let mut want = vec![Quaternion::ZERO; n];
                    let mut got = vec![Quaternion::ZERO; n + off];
                    for t1 in [0.0, 0.3, 1.0] {
                        let t1 = t1 as T;
                        s.slerp_pairs(a, b, t1, &mut want).unwrap();
                        batch.slerp_pairs(a, b, t1, &mut got[off..]).unwrap();
                        close(
                            &flat_q(&want),
                            &flat_q(&got[off..]),
                            SLERP_TOL,
                            &format!("{name} slerp_pairs t={t1} n={n} off={off}"),
                        );
                        s.nlerp_pairs(a, b, t1, &mut want).unwrap();
                        batch.nlerp_pairs(a, b, t1, &mut got[off..]).unwrap();
                        close(
                            &flat_q(&want),
                            &flat_q(&got[off..]),
                            TOL,
                            &format!("{name} nlerp_pairs t={t1} n={n} off={off}"),
                        );
                    }
                    // Fast slerp is defined for t in [0, 1].
                    let tc: Vec<T> = t.iter().map(|x| x.clamp(0.0, 1.0)).collect();
                    for t1 in [0.0, 0.3, 1.0] {
                        let t1 = t1 as T;
                        s.slerp_fast_pairs(a, b, t1, &mut want).unwrap();
                        batch.slerp_fast_pairs(a, b, t1, &mut got[off..]).unwrap();
                        close(
                            &flat_q(&want),
                            &flat_q(&got[off..]),
                            TOL,
                            &format!("{name} slerp_fast_pairs t={t1} n={n} off={off}"),
                        );
                    }
                    s.slerp_fast_pairs_each(a, b, &tc, &mut want).unwrap();
                    batch.slerp_fast_pairs_each(a, b, &tc, &mut got[off..]).unwrap();
                    close(
                        &flat_q(&want),
                        &flat_q(&got[off..]),
                        TOL,
                        &format!("{name} slerp_fast_pairs_each n={n} off={off}"),
                    );
                    s.slerp_pairs_each(a, b, t, &mut want).unwrap();
                    batch.slerp_pairs_each(a, b, t, &mut got[off..]).unwrap();
                    close(
                        &flat_q(&want),
                        &flat_q(&got[off..]),
                        SLERP_TOL,
                        &format!("{name} slerp_pairs_each n={n} off={off}"),
                    );
                    s.nlerp_pairs_each(a, b, t, &mut want).unwrap();
                    batch.nlerp_pairs_each(a, b, t, &mut got[off..]).unwrap();
                    close(
                        &flat_q(&want),
                        &flat_q(&got[off..]),
                        TOL,
                        &format!("{name} nlerp_pairs_each n={n} off={off}"),
                    );
                });
            }

            /// Slerp at one t inside (0, 1) (the SIMD paths' own kernel there, which clamps the
            /// cosine and has no near-parallel special case) on inputs off the unit sphere:
            /// NaN and infinite components, norms 1 ± 1e-6 (cosines just above 1), zero, huge
            /// and tiny, and equal or opposite pairs. The SIMD result must follow the scalar one,
            /// NaN for NaN.
            #[test]
            fn slerp_pairs_inside_follows_scalar_off_the_unit_sphere() {
                let mut rng = Rng(11);
                let n = 72;
                let a: Vec<Quaternion<T>> = (0..n)
                    .map(|i| {
                        let q = rng.unit_quat::<T>();
                        match i % 8 {
                            0 => Quaternion::from_xyzw(T::NAN, q.y, q.z, q.w),
                            1 => Quaternion::from_xyzw(q.x, T::INFINITY, q.z, q.w),
                            2 => q * (1.0 + 1e-6) as T,
                            3 => q * (1.0 - 1e-6) as T,
                            4 => Quaternion::ZERO,
                            5 => q * (1e15 as T),
                            6 => q * (1e-15 as T),
                            _ => q,
                        }
                    })
                    .collect();
                let b: Vec<Quaternion<T>> = a
                    .iter()
                    .enumerate()
                    .map(|(i, &q)| match i % 3 {
                        0 => q,
                        1 => -q * (1.0 + 1e-6) as T,
                        _ => rng.unit_quat::<T>(),
                    })
                    .collect();
                let s = Batch::scalar();
                for batch in backends().into_iter().map(|b| Batch::new(b).unwrap()) {
                    for t in [0.3 as T, 0.7 as T, 1e-3 as T] {
                        let mut want = vec![Quaternion::ZERO; n];
                        let mut got = vec![Quaternion::ZERO; n];
                        s.slerp_pairs(&a, &b, t, &mut want).unwrap();
                        batch.slerp_pairs(&a, &b, t, &mut got).unwrap();
                        let what = format!("{} slerp_pairs off the sphere t={t}", batch.backend().name());
                        close(&flat_q(&want), &flat_q(&got), SLERP_TOL, &what);
                    }
                }
            }

            #[test]
            fn slerp_endpoints_stay_exact_enough_and_nlerp_rescues_tiny_norms() {
                for b in backends() {
                    let batch = Batch::new(b).unwrap();
                    let mut rng = Rng(6);
                    let a = quats::<T>(&mut rng, 64, false);
                    let c = partners::<T>(&mut rng, &a, false);
                    let mut out = vec![Quaternion::ZERO; 64];
                    batch.slerp_pairs(&a, &c, 0.0, &mut out).unwrap();
                    for i in 0..64 {
                        assert!(
                            out[i].abs_diff_eq(a[i], 4.0 * T::EPSILON),
                            "{} slerp t=0: {:?} vs {:?}",
                            b.name(),
                            out[i],
                            a[i]
                        );
                    }
                    // Tiny inputs need the rescaling branch of normalize: groups fall back to scalar.
                    let tiny: Vec<Quaternion<T>> = a.iter().map(|q| *q * (1e-25 as T)).collect();
                    batch.nlerp_pairs(&tiny, &tiny, 0.5, &mut out).unwrap();
                    for i in 0..64 {
                        assert!(
                            out[i].abs_diff_eq(a[i], 1e-5),
                            "{} nlerp of tiny quaternions: {:?}",
                            b.name(),
                            out[i]
                        );
                    }
                }
            }

            #[test]
            fn matrix_conversions_match_scalar() {
                let mut rng = Rng(7);
                for_all_cases(|batch, n, off, adv| {
                    let name = batch.backend().name();
                    let qb = quats::<T>(&mut rng, n + off, adv);
                    let mut want = vec![Matrix3::ZERO; n];
                    let mut got = vec![Matrix3::ZERO; n + off];
                    Batch::scalar().quats_to_mat3(&qb[off..], &mut want).unwrap();
                    batch.quats_to_mat3(&qb[off..], &mut got[off..]).unwrap();
                    close(
                        &flat_m(&want),
                        &flat_m(&got[off..]),
                        TOL,
                        &format!("{name} quats_to_mat3 n={n} off={off}"),
                    );

                    let mb = matrices::<T>(&mut rng, n + off, adv);
                    let mut wq = vec![Quaternion::ZERO; n];
                    let mut gq = vec![Quaternion::ZERO; n + off];
                    Batch::scalar().mat3_to_quats(&mb[off..], &mut wq).unwrap();
                    batch.mat3_to_quats(&mb[off..], &mut gq[off..]).unwrap();
                    close(
                        &flat_q(&wq),
                        &flat_q(&gq[off..]),
                        TOL,
                        &format!("{name} mat3_to_quats n={n} off={off}"),
                    );
                    // And the result is the rotation of the matrix.
                    for (m, q) in mb[off..].iter().zip(&gq[off..]) {
                        assert!(q.to_mat3().abs_diff_eq(*m, 1e-5 as T), "{name}: {m:?} → {q:?}");
                    }
                });
            }

            #[test]
            fn euler_to_quats_matches_scalar_for_every_sequence() {
                let mut rng = Rng(8);
                for b in backends() {
                    let batch = Batch::new(b).unwrap();
                    for seq in EulerSeq::ALL {
                        for &n in &[0usize, 1, 7, 8, 9, 100] {
                            let off = n % 4;
                            let angles: Vec<[T; 3]> = (0..n + off)
                                .map(|i| {
                                    if i % 5 == 0 {
                                        // Gimbal lock of the Tait–Bryan sequences; 0 and π of proper ones.
                                        [rng.signed_unit() as T * 3.0, std::f64::consts::FRAC_PI_2 as T, 0.0]
                                    } else {
                                        [
                                            rng.signed_unit() as T * 7.0,
                                            rng.signed_unit() as T * 4.0,
                                            rng.signed_unit() as T * 7.0,
                                        ]
                                    }
                                })
                                .collect();
                            let mut want = vec![Quaternion::ZERO; n];
                            let mut got = vec![Quaternion::ZERO; n + off];
                            Batch::scalar().euler_to_quats(seq, &angles[off..], &mut want).unwrap();
                            batch.euler_to_quats(seq, &angles[off..], &mut got[off..]).unwrap();
                            for (w, a) in want.iter().zip(&angles[off..]) {
                                assert_eq!(*w, Quaternion::from_euler(seq, *a));
                            }
                            close(
                                &flat_q(&want),
                                &flat_q(&got[off..]),
                                TOL * 4.0,
                                &format!("{} euler {seq:?} n={n}", b.name()),
                            );
                        }
                    }
                }
            }

            #[test]
            fn length_mismatch_is_an_error_and_writes_nothing() {
                for b in backends() {
                    let batch = Batch::new(b).unwrap();
                    let q = vec![Quaternion::<T>::IDENTITY; 9];
                    let v = vec![Vector3::<T>::X; 9];
                    let m = vec![Matrix3::<T>::IDENTITY; 9];
                    let t = vec![0.5 as T; 8];
                    let mut oq = vec![Quaternion::<T>::ZERO; 8];
                    let mut ov = vec![Vector3::<T>::ZERO; 8];
                    let mut om = vec![Matrix3::<T>::ZERO; 8];
                    let errs = [
                        batch.rotate_vectors_into(q[0], &v, &mut ov),
                        batch.rotate_each(&q, &v, &mut ov),
                        batch.rotate_each(&q[..8], &v, &mut ov),
                        batch.mul_pairs(&q, &q, &mut oq),
                        batch.mul_pairs(&q, &q[..8], &mut oq),
                        batch.slerp_pairs(&q, &q, 0.5, &mut oq),
                        batch.slerp_pairs_each(&q, &q, &t, &mut oq[..]),
                        batch.nlerp_pairs(&q, &q, 0.5, &mut oq),
                        batch.nlerp_pairs_each(&q[..8], &q[..8], &t[..7], &mut oq),
                        batch.slerp_fast_pairs(&q, &q, 0.5, &mut oq),
                        batch.slerp_fast_pairs_each(&q[..8], &q[..8], &t[..7], &mut oq),
                        batch.quats_to_mat3(&q, &mut om),
                        batch.mat3_to_quats(&m, &mut oq),
                        batch.euler_to_quats(EulerSeq::XYZ, &[[0.0; 3]; 9], &mut oq),
                    ];
                    for e in errs {
                        match e {
                            Err(Error::LengthMismatch { expected, found, what }) => {
                                assert!(expected != found, "{what}");
                                assert!(!what.is_empty());
                            }
                            other => panic!("expected LengthMismatch, got {other:?}"),
                        }
                    }
                    assert!(oq.iter().all(|q| *q == Quaternion::ZERO));
                    assert!(ov.iter().all(|v| *v == Vector3::ZERO));
                    assert!(om.iter().all(|m| *m == Matrix3::ZERO));
                }
            }

            #[test]
            fn flat_views_round_trip_and_reject_ragged_lengths() {
                let mut flat: Vec<T> = (0..30).map(|i| i as T).collect();
                let v = batch::vec3s_from_flat(&flat).unwrap();
                assert_eq!(v.len(), 10);
                assert_eq!(v[3], Vector3::new(9.0, 10.0, 11.0));
                let q = batch::quats_from_flat(&flat[..28]).unwrap();
                assert_eq!(q[6].to_array(), [24.0, 25.0, 26.0, 27.0]);
                match batch::vec3s_from_flat(&flat[..29]) {
                    Err(Error::LengthMismatch { expected: 30, found: 29, .. }) => {}
                    other => panic!("{other:?}"),
                }
                assert!(batch::quats_from_flat(&flat[..30]).is_err());
                // Rotating a flat buffer in place equals rotating the vectors one by one.
                let r = Quaternion::<T>::from_rotation_y(0.7);
                let before: Vec<Vector3<T>> = batch::vec3s_from_flat(&flat).unwrap().to_vec();
                batch::rotate_vectors(r, batch::vec3s_from_flat_mut(&mut flat).unwrap());
                for (i, p) in before.iter().enumerate() {
                    let w = r * *p;
                    close(&[w.x, w.y, w.z], &flat[3 * i..3 * i + 3], TOL, "flat rotate");
                }
                let qm = batch::quats_from_flat_mut(&mut flat[..4]).unwrap();
                qm[0] = Quaternion::IDENTITY;
                assert_eq!(&flat[..4], &[0.0, 0.0, 0.0, 1.0]);
            }

            #[cfg(feature = "rayon")]
            #[test]
            fn parallel_split_matches_scalar_on_long_slices() {
                let n = batch::PARALLEL_MIN_LEN * 2 + 5;
                let mut rng = Rng(9);
                let q = quats::<T>(&mut rng, n, false);
                let v = vectors::<T>(&mut rng, n, false);
                let mut want = vec![Vector3::ZERO; n];
                let mut got = vec![Vector3::ZERO; n];
                Batch::scalar().rotate_each(&q, &v, &mut want).unwrap();
                Batch::best().rotate_each(&q, &v, &mut got).unwrap();
                close(&flat_v(&want), &flat_v(&got), TOL, "parallel rotate_each");
                let mut wq = vec![Quaternion::ZERO; n];
                let mut gq = vec![Quaternion::ZERO; n];
                Batch::scalar().mul_pairs(&q, &q, &mut wq).unwrap();
                Batch::best().mul_pairs(&q, &q, &mut gq).unwrap();
                close(&flat_q(&wq), &flat_q(&gq), TOL, "parallel mul_pairs");
            }

            /// Outputs of 16 MB or more split across threads: every piece takes the streaming
            /// stores (decided for the whole call, not per piece). Starts 0–3 elements into the
            /// buffers move the piece boundaries against 16-byte lines; the length leaves a
            /// short last piece. Each kernel is checked element by element against the scalar
            /// path, so a piece written twice, skipped or shifted fails.
            #[cfg(feature = "rayon")]
            #[test]
            fn parallel_split_of_large_outputs_matches_scalar() {
                let n = (16 << 20) / std::mem::size_of::<Vector3<T>>() + 1001;
                let mut rng = Rng(10);
                let qb = quats::<T>(&mut rng, n + 3, true);
                let rb = partners::<T>(&mut rng, &qb, true);
                let vb = vectors::<T>(&mut rng, n + 3, true);
                let s = Batch::scalar();
                let best = Batch::best();
                for off in [0usize, 1, 3] {
                    let (q, r, v) = (&qb[off..off + n], &rb[off..off + n], &vb[off..off + n]);
                    let mut wv = vec![Vector3::ZERO; n];
                    let mut gv = vec![Vector3::ZERO; n + off];
                    s.rotate_vectors_into(q[7], v, &mut wv).unwrap();
                    best.rotate_vectors_into(q[7], v, &mut gv[off..]).unwrap();
                    close(&flat_v(&wv), &flat_v(&gv[off..]), TOL, &format!("parallel rotate_into off={off}"));
                    s.rotate_each(q, v, &mut wv).unwrap();
                    best.rotate_each(q, v, &mut gv[off..]).unwrap();
                    close(&flat_v(&wv), &flat_v(&gv[off..]), TOL, &format!("parallel rotate_each off={off}"));
                    assert!(gv[..off].iter().all(|x| *x == Vector3::ZERO));
                    let mut wq = vec![Quaternion::ZERO; n];
                    let mut gq = vec![Quaternion::ZERO; n + off];
                    s.mul_pairs(q, r, &mut wq).unwrap();
                    best.mul_pairs(q, r, &mut gq[off..]).unwrap();
                    close(&flat_q(&wq), &flat_q(&gq[off..]), TOL, &format!("parallel mul_pairs off={off}"));
                    s.slerp_pairs(q, r, 0.3, &mut wq).unwrap();
                    best.slerp_pairs(q, r, 0.3, &mut gq[off..]).unwrap();
                    close(&flat_q(&wq), &flat_q(&gq[off..]), SLERP_TOL, &format!("parallel slerp off={off}"));
                    s.nlerp_pairs(q, r, 0.6, &mut wq).unwrap();
                    best.nlerp_pairs(q, r, 0.6, &mut gq[off..]).unwrap();
                    close(&flat_q(&wq), &flat_q(&gq[off..]), TOL, &format!("parallel nlerp off={off}"));
                    s.slerp_fast_pairs(q, r, 0.8, &mut wq).unwrap();
                    best.slerp_fast_pairs(q, r, 0.8, &mut gq[off..]).unwrap();
                    close(&flat_q(&wq), &flat_q(&gq[off..]), TOL, &format!("parallel slerp_fast off={off}"));
                    assert!(gq[..off].iter().all(|x| *x == Quaternion::ZERO));
                    let mut wm = vec![Matrix3::ZERO; n];
                    let mut gm = vec![Matrix3::ZERO; n + off];
                    s.quats_to_mat3(q, &mut wm).unwrap();
                    best.quats_to_mat3(q, &mut gm[off..]).unwrap();
                    close(
                        &flat_m(&wm),
                        &flat_m(&gm[off..]),
                        TOL,
                        &format!("parallel quats_to_mat3 off={off}"),
                    );
                    assert!(gm[..off].iter().all(|x| *x == Matrix3::ZERO));
                }
            }
        }
    };
}

batch_tests!(f32_kernels, f32, 1e-6, 2e-6);
batch_tests!(f64_kernels, f64, 1e-14, 1e-14);
