//! Fitting a rotation to data: Wahba's problem ("align vectors"), solved with an SVD of the
//! attitude profile matrix (one-sided Jacobi, Kabsch's reflection fix), plus the closed-form
//! covariance ("sensitivity") of the estimate and the primary-vector (infinite weight) variant.
//!
//! Given pairs (aᵢ, bᵢ) and weights wᵢ, [`align_vectors`] finds the rotation C minimising
//! Σ wᵢ |aᵢ − C bᵢ|², i.e. the rotation that carries the b's onto the a's. All arithmetic is
//! done in f64 whatever the input precision.

use crate::{Error, Matrix3, Quaternion, Real, Vector3};

/// The answer of [`align_vectors`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment<T: Real> {
    /// The rotation C carrying the b vectors onto the a vectors (minimising Σ wᵢ |aᵢ − C bᵢ|²).
    pub rotation: Quaternion<T>,
    /// Root of the weighted sum of squared distances, √(Σ wᵢ |aᵢ − C bᵢ|²) (infinitely weighted
    /// pairs, which are matched exactly, contribute zero).
    pub rssd: T,
    /// Covariance of the rotation-vector error of the estimate (Markley's formula
    /// mean(w)·(κ I + B Bᵀ)/ζ), when it exists: `None` for a single pair or an infinite weight.
    pub sensitivity: Option<Matrix3<T>>,
}

/// Solves Wahba's problem: the rotation C minimising Σ wᵢ |aᵢ − C bᵢ|² (weights default to 1).
///
/// - Several pairs, all weights finite: SVD of B = Σ wᵢ aᵢ bᵢᵀ (Kabsch). The result is the proper
///   rotation (reflections are never returned), with [`Alignment::sensitivity`] set.
/// - One pair, or exactly one infinite weight (the "primary" pair): the primary b is turned
///   onto the primary a exactly by the shortest arc (for antiparallel vectors: a half turn
///   about an axis perpendicular to a), then the rotation about that axis that best aligns the
///   remaining ("secondary") pairs is added.
///
/// Errors: [`Error::LengthMismatch`] when the slices differ in length or are empty,
/// [`Error::NonFinite`] for NaN/∞ vectors, [`Error::OutOfRange`] for a negative or NaN weight or
/// more than one infinite weight, [`Error::ZeroLength`] for a zero primary vector.
///
/// ```
/// use putar::{align_vectors, DQuat, DVec3};
/// let truth = DQuat::from_rotation_z(0.7) * DQuat::from_rotation_x(-0.3);
/// let b = [DVec3::X, DVec3::Y, DVec3::new(1.0, 2.0, 3.0)];
/// let a = b.map(|v| truth * v);
/// let fit = align_vectors(&a, &b, None).unwrap();
/// assert!(fit.rotation.rotation_eq(truth, 1e-12));
/// assert!(fit.rssd < 1e-12);
/// ```
pub fn align_vectors<T: Real>(
    a: &[Vector3<T>],
    b: &[Vector3<T>],
    weights: Option<&[T]>,
) -> Result<Alignment<T>, Error> {
    let n = a.len();
    if b.len() != n {
        return Err(Error::LengthMismatch {
            what: "align_vectors: number of b vectors",
            expected: n,
            found: b.len(),
        });
    }
    if n == 0 {
        return Err(Error::LengthMismatch {
            what: "align_vectors: number of vector pairs",
            expected: 1,
            found: 0,
        });
    }
    if let Some(w) = weights {
        if w.len() != n {
            return Err(Error::LengthMismatch {
                what: "align_vectors: number of weights",
                expected: n,
                found: w.len(),
            });
        }
    }
    let weight = |i: usize| weights.map_or(1.0, |w| w[i].to_f64());
    let mut n_inf = 0usize;
    let mut inf_idx = 0usize;
    for i in 0..n {
        let w = weight(i);
        if !(w >= 0.0) {
            return Err(Error::OutOfRange {
                what: "align_vectors weight",
                value: w,
                expected: "a non-negative number",
            });
        }
        if w == f64::INFINITY {
            n_inf += 1;
            inf_idx = i;
        }
        if !a[i].is_finite() || !b[i].is_finite() {
            return Err(Error::NonFinite { what: "align_vectors input vector" });
        }
    }
    if n_inf > 1 {
        return Err(Error::OutOfRange {
            what: "align_vectors: number of infinite weights",
            value: n_inf as f64,
            expected: "at most one infinite weight",
        });
    }
    let a64: alloc::vec::Vec<Vector3<f64>> = a.iter().map(|v| v.cast::<f64>()).collect();
    let b64: alloc::vec::Vec<Vector3<f64>> = b.iter().map(|v| v.cast::<f64>()).collect();
    let w64: alloc::vec::Vec<f64> = (0..n).map(weight).collect();
    let fit = if n == 1 || n_inf == 1 {
        align_primary(&a64, &b64, &w64, inf_idx)?
    } else {
        align_svd(&a64, &b64, &w64)
    };
    Ok(Alignment {
        rotation: fit.rotation.cast::<T>(),
        rssd: T::from_f64(fit.rssd),
        sensitivity: fit.sensitivity.map(|m| m.cast::<T>()),
    })
}

/// B = Σ wᵢ aᵢ bᵢᵀ (the attitude profile matrix).
fn profile_matrix(a: &[Vector3<f64>], b: &[Vector3<f64>], w: &[f64]) -> Matrix3<f64> {
    let mut m = [[0.0f64; 3]; 3];
    for ((ai, bi), wi) in a.iter().zip(b).zip(w) {
        let (av, bv) = (ai.to_array(), bi.to_array());
        for r in 0..3 {
            for c in 0..3 {
                m[r][c] += wi * av[r] * bv[c];
            }
        }
    }
    Matrix3::from_rows(m)
}

fn align_svd(a: &[Vector3<f64>], b: &[Vector3<f64>], w: &[f64]) -> Alignment<f64> {
    let bm = profile_matrix(a, b, w);
    // C = U diag(1, 1, d) Vᵀ from the SVD B = U Σ Vᵀ (d = sign det(U Vᵀ): never a reflection).
    // One-sided Jacobi keeps every singular triple to high relative accuracy, which matters
    // when the weights span many decades (1e10 next to 1): an eigen-solver of Davenport's 4×4
    // K would lose ~ε·(w_max/w_min) there.
    let (u, s, v) = svd3(&bm);
    let d = if u.determinant() * v.determinant() < 0.0 { -1.0 } else { 1.0 };
    let u_fixed = Matrix3::from_cols(u.col(0), u.col(1), u.col(2) * d);
    let c = u_fixed * v.transpose();
    let q = Quaternion::from_mat3(&c).normalize();
    let s = [s[0], s[1], s[2] * d];
    // The residual is summed directly rather than as Σw(|a|²+|b|²) − 2 Σs, which cancels
    // catastrophically (to ~1e-8) when the fit is exact.
    let ssd: f64 = a.iter().zip(b).zip(w).map(|((ai, bi), wi)| wi * (*ai - q * *bi).length_squared()).sum();
    let rssd = ssd.sqrt();
    // Markley's covariance: mean(w) (κ I + B Bᵀ) / ζ with the signed singular values,
    // κ = s₀s₁ + s₁s₂ + s₂s₀ and ζ = (s₀ + s₁)(s₁ + s₂)(s₂ + s₀).
    let kappa = s[0] * s[1] + s[1] * s[2] + s[2] * s[0];
    let zeta = (s[0] + s[1]) * (s[1] + s[2]) * (s[2] + s[0]);
    let mean_w = w.iter().sum::<f64>() / w.len() as f64;
    let bbt = bm * bm.transpose();
    let sensitivity = (Matrix3::from_diagonal(Vector3::splat(kappa)) + bbt) * (mean_w / zeta);
    Alignment { rotation: q, rssd, sensitivity: Some(sensitivity) }
}

/// SVD of a 3×3 matrix by one-sided (Hestenes) Jacobi: B = U diag(s) Vᵀ with s₀ ≥ s₁ ≥ s₂ ≥ 0
/// and U, V orthogonal (a zero singular value gets a completing column of U).
fn svd3(b: &Matrix3<f64>) -> (Matrix3<f64>, [f64; 3], Matrix3<f64>) {
    let mut u = [b.col(0), b.col(1), b.col(2)];
    let mut v = [Vector3::X, Vector3::Y, Vector3::Z];
    for _sweep in 0..60 {
        let mut rotated = false;
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            let alpha = u[p].length_squared();
            let beta = u[q].length_squared();
            let gamma = u[p].dot(u[q]);
            if !(gamma.abs() > f64::EPSILON * (alpha * beta).sqrt()) || gamma == 0.0 {
                continue;
            }
            rotated = true;
            let zeta = (beta - alpha) / (2.0 * gamma);
            let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
            let c = 1.0 / (1.0 + t * t).sqrt();
            let s = c * t;
            let (up, uq) = (u[p], u[q]);
            u[p] = up * c - uq * s;
            u[q] = up * s + uq * c;
            let (vp, vq) = (v[p], v[q]);
            v[p] = vp * c - vq * s;
            v[q] = vp * s + vq * c;
        }
        if !rotated {
            break;
        }
    }
    let mut idx = [0usize, 1, 2];
    let norms = [u[0].length(), u[1].length(), u[2].length()];
    idx.sort_by(|&i, &j| norms[j].partial_cmp(&norms[i]).unwrap_or(core::cmp::Ordering::Equal));
    let s = idx.map(|i| norms[i]);
    let vv = idx.map(|i| v[i]);
    let tiny = f64::MIN_POSITIVE.max(s[0] * 1e-300);
    let u0 = if s[0] > tiny { u[idx[0]] / s[0] } else { Vector3::X };
    let u1 = if s[1] > tiny { u[idx[1]] / s[1] } else { u0.any_orthonormal() };
    let u2 = if s[2] > tiny { u[idx[2]] / s[2] } else { u0.cross(u1).normalize() };
    (Matrix3::from_cols(u0, u1, u2), s, Matrix3::from_cols(vv[0], vv[1], vv[2]))
}

fn align_primary(
    a: &[Vector3<f64>],
    b: &[Vector3<f64>],
    w: &[f64],
    primary: usize,
) -> Result<Alignment<f64>, Error> {
    let (ap, bp) = (a[primary], b[primary]);
    let (la, lb) = (ap.length(), bp.length());
    if la == 0.0 || lb == 0.0 {
        return Err(Error::ZeroLength { what: "primary vector", length: if la == 0.0 { la } else { lb } });
    }
    let (ap, bp) = (ap / la, bp / lb);
    let q_pri = shortest_arc(bp, ap);
    let mut q = q_pri;
    if a.len() > 1 {
        // Best twist φ about the primary axis for the secondary pairs, projected on the plane ⊥ a.
        let (mut s, mut c) = (0.0f64, 0.0f64);
        for i in (0..a.len()).filter(|&i| i != primary) {
            let ci = q_pri * b[i];
            s += w[i] * ci.cross(a[i]).dot(ap);
            c += w[i] * (ci.dot(a[i]) - ci.dot(ap) * a[i].dot(ap));
        }
        let phi = s.atan2(c);
        q = (Quaternion::from_rotation_vector(ap * phi) * q_pri).normalize();
    }
    // Squared residuals; the primary pair is matched exactly when its weight is infinite (or,
    // for a single pair, counted with its own weight).
    let mut ssd = 0.0;
    for i in 0..a.len() {
        let wi = if a.len() > 1 && i == primary || w[i] == f64::INFINITY { 0.0 } else { w[i] };
        ssd += wi * (a[i] - q * b[i]).length_squared();
    }
    Ok(Alignment { rotation: q, rssd: ssd.sqrt(), sensitivity: None })
}

/// Shortest-arc rotation from unit `from` to unit `to`, computed from the rotation vector
/// (axis × angle) so that it is accurate near 0 and near π; for exactly antiparallel vectors the
/// axis is the cross product of `to` with the coordinate axis it is least aligned with.
fn shortest_arc(from: Vector3<f64>, to: Vector3<f64>) -> Quaternion<f64> {
    let cross = from.cross(to);
    let sin = cross.length();
    let theta = sin.atan2(from.dot(to));
    if sin == 0.0 {
        if theta == 0.0 {
            return Quaternion::IDENTITY;
        }
        let t = to.to_array();
        let mut i = 0;
        for k in 1..3 {
            if t[k].abs() < t[i].abs() {
                i = k;
            }
        }
        let mut e = [0.0; 3];
        e[i] = 1.0;
        let axis = to.cross(Vector3::from_array(e)).normalize();
        return Quaternion::from_rotation_vector(axis * core::f64::consts::PI);
    }
    Quaternion::from_rotation_vector(cross * (theta / sin))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{DQuat, DVec3};

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    #[test]
    fn recovers_exact_rotation_and_zero_rssd() {
        let mut s = 7u64;
        for _ in 0..200 {
            let truth = DQuat::from_xyzw(lcg(&mut s), lcg(&mut s), lcg(&mut s), lcg(&mut s)).normalize();
            let b: Vec<DVec3> = (0..5).map(|_| DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s))).collect();
            let a: Vec<DVec3> = b.iter().map(|&v| truth * v).collect();
            let fit = align_vectors(&a, &b, None).unwrap();
            assert!(fit.rotation.rotation_eq(truth, 1e-10), "{:?} vs {truth:?}", fit.rotation);
            assert!(fit.rssd < 1e-7, "rssd {}", fit.rssd);
            assert!(fit.sensitivity.is_some());
        }
    }

    #[test]
    fn rssd_matches_residuals_for_noisy_data() {
        let mut s = 99u64;
        let truth = DQuat::from_rotation_y(1.1);
        let b: Vec<DVec3> = (0..8).map(|_| DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s))).collect();
        let a: Vec<DVec3> =
            b.iter().map(|&v| truth * v + DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)) * 0.05).collect();
        let w: Vec<f64> = (0..8).map(|i| 1.0 + i as f64).collect();
        let fit = align_vectors(&a, &b, Some(&w)).unwrap();
        let direct: f64 = a
            .iter()
            .zip(&b)
            .zip(&w)
            .map(|((ai, bi), wi)| wi * (*ai - fit.rotation * *bi).length_squared())
            .sum();
        assert!((fit.rssd - direct.sqrt()).abs() < 1e-9, "{} vs {}", fit.rssd, direct.sqrt());
        // Optimality: nudging the rotation never lowers the cost.
        for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
            for eps in [1e-3, -1e-3] {
                let q = DQuat::from_rotation_vector(axis * eps) * fit.rotation;
                let c: f64 = a
                    .iter()
                    .zip(&b)
                    .zip(&w)
                    .map(|((ai, bi), wi)| wi * (*ai - q * *bi).length_squared())
                    .sum();
                assert!(c >= direct - 1e-12);
            }
        }
    }

    #[test]
    fn single_pair_and_antiparallel() {
        let fit = align_vectors(&[DVec3::X], &[-DVec3::X], None).unwrap();
        assert!((fit.rotation * -DVec3::X).abs_diff_eq(DVec3::X, 1e-15));
        assert!(fit.rssd < 1e-15 && fit.sensitivity.is_none());
        let a = DVec3::new(0.0, 0.6, 0.8);
        let fit = align_vectors(&[a], &[DVec3::new(0.0, -1.2, -1.6)], None).unwrap();
        assert!((fit.rotation * -a).abs_diff_eq(a, 1e-15));
    }

    #[test]
    fn primary_pair_is_matched_exactly() {
        let truth = DQuat::from_rotation_x(0.4) * DQuat::from_rotation_z(2.0);
        let b = [DVec3::new(1.0, 2.0, 2.0), DVec3::Y, DVec3::Z];
        let mut a = b.map(|v| truth * v);
        a[1] += DVec3::new(0.01, 0.0, 0.0);
        let fit = align_vectors(&a, &b, Some(&[f64::INFINITY, 1.0, 1.0])).unwrap();
        assert!((fit.rotation * b[0]).abs_diff_eq(a[0], 1e-12));
        assert!(fit.rotation.rotation_eq(truth, 1e-2));
    }

    #[test]
    fn errors_name_the_problem() {
        assert!(matches!(align_vectors(&[DVec3::ZERO], &[DVec3::X], None), Err(Error::ZeroLength { .. })));
        assert!(matches!(align_vectors::<f64>(&[], &[], None), Err(Error::LengthMismatch { .. })));
        let two = [DVec3::X, DVec3::Y];
        assert!(matches!(align_vectors(&two, &two, Some(&[-1.0, 1.0])), Err(Error::OutOfRange { .. })));
        let inf = f64::INFINITY;
        assert!(matches!(align_vectors(&two, &two, Some(&[inf, inf])), Err(Error::OutOfRange { .. })));
        assert!(matches!(
            align_vectors(&[DVec3::new(f64::NAN, 0.0, 0.0)], &[DVec3::X], None),
            Err(Error::NonFinite { .. })
        ));
    }
}

#[cfg(test)]
mod svd_tests {
    use super::*;
    use crate::{DQuat, DVec3};

    #[test]
    fn svd_reconstructs_and_is_orthogonal() {
        let mut seed = 17u64;
        let mut r = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for k in 0..300 {
            let mut m = Matrix3::from_rows([[r(), r(), r()], [r(), r(), r()], [r(), r(), r()]]);
            if k % 3 == 0 {
                // rank 2
                m = Matrix3::from_cols(m.col(0), m.col(1), m.col(0) * 2.0 - m.col(1));
            }
            let (u, s, v) = svd3(&m);
            assert!(s[0] >= s[1] && s[1] >= s[2] && s[2] >= 0.0);
            let rec = u * Matrix3::from_diagonal(DVec3::from_array(s)) * v.transpose();
            assert!(rec.abs_diff_eq(m, 1e-13), "{rec:?} vs {m:?}");
            assert!((u.transpose() * u).abs_diff_eq(Matrix3::IDENTITY, 1e-13));
            assert!((v.transpose() * v).abs_diff_eq(Matrix3::IDENTITY, 1e-13));
        }
    }

    #[test]
    fn huge_weight_matches_primary_alignment() {
        // Weights 1e10 and 1 must agree with the exact primary-vector answer to ~1e-12.
        let d = DQuat::from_rotation_vector(DVec3::new(3e-5, -7e-5, 2e-5));
        let a = [d * DVec3::X, DVec3::Y];
        let b = [-DVec3::X, DVec3::Y];
        let exact = align_vectors(&a, &b, Some(&[f64::INFINITY, 1.0])).unwrap().rotation;
        let heavy = align_vectors(&a, &b, Some(&[1e10, 1.0])).unwrap().rotation;
        assert!(exact.to_mat3().abs_diff_eq(heavy.to_mat3(), 1e-12), "{exact:?} vs {heavy:?}");
    }
}
