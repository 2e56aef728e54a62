//! Averaging rotations: the weighted quaternion mean of Markley, Cheng, Crassidis & Oshman
//! (2007), the dominant eigenvector of M = Σ wᵢ qᵢ qᵢᵀ.

#![allow(clippy::needless_range_loop)] // the (r, c) loops read like the matrix formula

use crate::{Error, Quaternion, Real};

impl<T: Real> Quaternion<T> {
    /// The mean rotation of `quats` with equal weights; see [`Quaternion::try_weighted_mean`].
    ///
    /// ```
    /// use putar::DQuat;
    /// let q = DQuat::from_rotation_x(0.7);
    /// let m = DQuat::try_mean(&[q, -q, q]).unwrap(); // signs do not matter
    /// assert!(m.rotation_eq(q, 1e-14));
    /// ```
    pub fn try_mean(quats: &[Self]) -> Result<Self, Error> {
        Self::mean_impl(quats, None)
    }

    /// The weighted mean rotation (Markley et al. 2007): the unit quaternion q maximizing
    /// Σ wᵢ (q·qᵢ)², i.e. the eigenvector of the largest eigenvalue of M = Σ wᵢ qᵢ qᵢᵀ. It
    /// minimizes Σ wᵢ ‖R(q) − R(qᵢ)‖²_F (the chordal L2 mean of the rotation matrices) and is
    /// insensitive to the signs of the inputs, since qᵢqᵢᵀ = (−qᵢ)(−qᵢ)ᵀ. The mean of two
    /// rotations is their slerp midpoint.
    ///
    /// Inputs are normalized first (computed in f64, solved with a cyclic Jacobi eigen
    /// decomposition). The sign of the result is chosen to agree with the input of largest
    /// weight. When the mean is not unique (say two rotations 180° apart, equally weighted) one
    /// of the candidates is returned.
    ///
    /// Errors: [`Error::LengthMismatch`] for no rotations or a weight count that differs;
    /// [`Error::NonFinite`] for NaN/infinite rotations or weights; [`Error::ZeroLength`] for a
    /// zero quaternion; [`Error::OutOfRange`] for a negative weight or a total weight that is
    /// not positive.
    ///
    /// ```
    /// use putar::DQuat;
    /// let (a, b) = (DQuat::from_rotation_z(0.0), DQuat::from_rotation_z(1.0));
    /// let m = DQuat::try_weighted_mean(&[a, b], &[1.0, 1.0]).unwrap();
    /// assert!(m.rotation_eq(DQuat::from_rotation_z(0.5), 1e-14));
    /// assert!(DQuat::try_weighted_mean(&[a, b], &[0.0, 0.0]).is_err());
    /// ```
    pub fn try_weighted_mean(quats: &[Self], weights: &[T]) -> Result<Self, Error> {
        if weights.len() != quats.len() {
            return Err(Error::LengthMismatch {
                what: "rotation mean: weights (one per rotation)",
                expected: quats.len(),
                found: weights.len(),
            });
        }
        Self::mean_impl(quats, Some(weights))
    }

    fn mean_impl(quats: &[Self], weights: Option<&[T]>) -> Result<Self, Error> {
        if quats.is_empty() {
            return Err(Error::LengthMismatch {
                what: "rotation mean: rotations (at least one)",
                expected: 1,
                found: 0,
            });
        }
        let mut m = [[0.0f64; 4]; 4];
        let mut total = 0.0f64;
        let mut heaviest = (0usize, f64::NEG_INFINITY);
        for (i, q) in quats.iter().enumerate() {
            let w = match weights {
                Some(ws) => ws[i].to_f64(),
                None => 1.0,
            };
            if !w.is_finite() {
                return Err(Error::NonFinite { what: "rotation mean weight" });
            }
            if w < 0.0 {
                return Err(Error::OutOfRange {
                    what: "rotation mean weight",
                    value: w,
                    expected: "a non-negative number",
                });
            }
            let q = q.cast::<f64>().try_normalize().map_err(|e| match e {
                Error::NonFinite { .. } => Error::NonFinite { what: "rotation mean input quaternion" },
                Error::ZeroLength { length, .. } => {
                    Error::ZeroLength { what: "rotation mean input quaternion", length }
                }
                other => other,
            })?;
            if w > heaviest.1 {
                heaviest = (i, w);
            }
            total += w;
            let v = q.to_array();
            for r in 0..4 {
                for c in r..4 {
                    m[r][c] += w * v[r] * v[c];
                }
            }
        }
        if !(total > 0.0) || !total.is_finite() {
            return Err(Error::OutOfRange {
                what: "rotation mean total weight",
                value: total,
                expected: "a positive finite number",
            });
        }
        // Symmetrize and scale to unit trace (conditioning only; eigenvectors are unchanged).
        for r in 0..4 {
            for c in r..4 {
                m[r][c] /= total;
                m[c][r] = m[r][c];
            }
        }
        let v = crate::sym4::dominant_eigenvector(m);
        let mut q = Quaternion::<f64>::from_array(v).normalize();
        if q.dot(quats[heaviest.0].cast::<f64>()) < 0.0 {
            q = -q;
        }
        Ok(q.cast::<T>())
    }
}
