//! Quaternion ⇄ rotation matrix (section II.C.4 of the paper, with errata 3 and 4 fixed).

use crate::sym4::dominant_eigenvector;
use crate::{Error, Matrix3, Matrix4, Quaternion, Real, Vector3};

impl<T: Real> Quaternion<T> {
    /// The rotation matrix of a unit quaternion, for column vectors (`M v == q * v`):
    ///
    /// ```text
    /// | 1−2y²−2z²   2xy−2zw    2xz+2yw  |
    /// | 2xy+2zw     1−2x²−2z²  2yz−2xw  |
    /// | 2xz−2yw     2yz+2xw    1−2x²−2y²|
    /// ```
    ///
    /// The paper's table is the transpose (row vectors, `v M`), and its row 1, column 3 entry
    /// `2x − 2yw` should read `2xz − 2yw` (erratum 3).
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_z(0.3);
    /// let v = DVec3::new(1.0, 2.0, 3.0);
    /// assert!((q.to_mat3() * v).abs_diff_eq(q * v, 1e-15));
    /// ```
    #[inline]
    pub fn to_mat3(self) -> Matrix3<T> {
        if core::mem::size_of::<T>() == 4 {
            // f32: the SSE form of the same formula (`simd::mat3`), same bits.
            let a = self.to_array().map(|v| v.to_f32());
            let m = crate::simd::mat3::to_mat3_f32(a).map(|v| T::from_f64(v as f64));
            return Matrix3::from_cols(
                Vector3::new(m[0], m[1], m[2]),
                Vector3::new(m[3], m[4], m[5]),
                Vector3::new(m[6], m[7], m[8]),
            );
        }
        // f64: the doubled component times the other (x2·y, not x·y2: the same value unless
        // 2x or 2y overflows, |x| or |y| > 2^1023, where the matrix has infinite entries
        // anyway). The compiler pairs this grouping into a faster SSE2 sequence: 2.64 ns
        // against 2.81 per call, same bench binary, three runs; two hand-written SSE2 forms
        // measured 2.92 and 3.4.
        let (x, y, z, w) = (self.x, self.y, self.z, self.w);
        let (x2, y2, z2) = (x + x, y + y, z + z);
        let (xx, xy, xz) = (x2 * x, x2 * y, x2 * z);
        let (yy, yz, zz) = (y2 * y, y2 * z, z2 * z);
        let (wy, wz, wx) = (y2 * w, z2 * w, x2 * w);
        // Diagonal as (1 − a) − b, not 1 − (a + b): same two roundings, but more accurate
        // (f32 max entry error 1.0e-7 instead of 1.5e-7 on random rotations) and scheduled
        // better by the compiler (f64 about 6% faster).
        Matrix3::from_cols(
            Vector3::new(T::ONE - yy - zz, xy + wz, xz - wy),
            Vector3::new(xy - wz, T::ONE - xx - zz, yz + wx),
            Vector3::new(xz + wy, yz - wx, T::ONE - xx - yy),
        )
    }

    /// The 4×4 homogeneous rotation matrix (no translation).
    ///
    /// ```
    /// let m = putar::Quat::IDENTITY.to_mat4();
    /// assert_eq!(m, putar::Mat4::IDENTITY);
    /// ```
    #[inline]
    pub fn to_mat4(self) -> Matrix4<T> {
        Matrix4::from_mat3_translation(self.to_mat3(), Vector3::ZERO)
    }

    /// The unit quaternion of a rotation matrix (the paper's `MatToQuat`, corrected).
    ///
    /// Each of the four formulas starts from t = 4q² of one component (e.g. 4x² = 1 + m00 −
    /// m11 − m22) and scales the four numerators by 1/(2√t). The case is chosen by two sign
    /// tests (Day's method): m22 < 0 ⇒ x or y (by m00 > m11), else z or w (by m00 + m11 < 0).
    /// Each branch guarantees t ≥ 1 for its component, for any matrix, the same conditioning
    /// as Shepperd's arg-max of the trace and diagonal, so 180° rotations (trace −1) are exact;
    /// but it needs two branches instead of up to five (and branch predictors learn two).
    /// The paper's code computes w in the non-trace branches as `(m[i][k] − m[k][i]) * s`; the
    /// right term is `(m[j][k] − m[k][j]) * s` (erratum 4).
    ///
    /// Sign: the root-taken component is ≥ 0 (w when m22 ≥ 0 and m00 + m11 ≥ 0, so e.g. every
    /// rotation of at most 90° has w > 0); q and −q are the same rotation, and
    /// [`Quaternion::canonical`] picks w ≥ 0. The batch kernels choose the same case per element.
    ///
    /// Precondition: `m` is a rotation matrix (orthonormal, det +1). For unchecked input use
    /// [`Quaternion::try_from_mat3`] or [`Quaternion::from_mat3_nearest`].
    ///
    /// ```
    /// use putar::{DMat3, DQuat, DVec3};
    /// // 180° about +Y: trace −1, the case the paper's code gets wrong.
    /// let m = DMat3::from_diagonal(DVec3::new(-1.0, 1.0, -1.0));
    /// assert_eq!(DQuat::from_mat3(&m), DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0));
    /// ```
    #[inline]
    pub fn from_mat3(m: &Matrix3<T>) -> Self {
        let (m00, m10, m20) = (m.x_axis.x, m.x_axis.y, m.x_axis.z);
        let (m01, m11, m21) = (m.y_axis.x, m.y_axis.y, m.y_axis.z);
        let (m02, m12, m22) = (m.z_axis.x, m.z_axis.y, m.z_axis.z);
        // 4x² = 1 + m00 − m11 − m22 etc.: with m22 < 0, whichever of m00, m11 is larger makes
        // its own 4q² ≥ 1; with m22 ≥ 0, m00 + m11 < 0 makes 4z² > 1 and otherwise 4w² ≥ 1.
        // Each 4q² is summed as two non-negative halves, so its rounding error stays relative.
        let s01 = m00 + m11;
        // The root component is t·s, not √t/2: all four then share the one factor
        // s = 1/(2√t), whose rounding only scales q and so leaves the rotation exact.
        if m22 < T::ZERO {
            let (a, d01) = (T::ONE - m22, m00 - m11);
            if m11 < m00 {
                let t = a + d01;
                let s = T::HALF / t.sqrt();
                Self::from_xyzw(t * s, (m01 + m10) * s, (m02 + m20) * s, (m21 - m12) * s)
            } else {
                let t = a - d01;
                let s = T::HALF / t.sqrt();
                Self::from_xyzw((m01 + m10) * s, t * s, (m12 + m21) * s, (m02 - m20) * s)
            }
        } else if s01 < T::ZERO {
            let t = (T::ONE + m22) - s01;
            let s = T::HALF / t.sqrt();
            Self::from_xyzw((m02 + m20) * s, (m12 + m21) * s, t * s, (m10 - m01) * s)
        } else {
            let t = (T::ONE + m22) + s01;
            let s = T::HALF / t.sqrt();
            Self::from_xyzw((m21 - m12) * s, (m02 - m20) * s, (m10 - m01) * s, t * s)
        }
    }

    /// The unit quaternion of the rotation part (upper-left 3×3) of a 4×4 matrix.
    ///
    /// ```
    /// assert_eq!(putar::Quat::from_mat4(&putar::Mat4::IDENTITY), putar::Quat::IDENTITY);
    /// ```
    #[inline]
    pub fn from_mat4(m: &Matrix4<T>) -> Self {
        Self::from_mat3(&m.to_mat3())
    }

    /// Checked conversion: [`Error::NonFinite`] for NaN/∞ entries and [`Error::NotARotation`]
    /// when det ≤ 0 or max |MᵀM − I| exceeds [`Real::ORTHO_TOLERANCE`] (1e-3 for f32, 1e-6
    /// for f64); the error carries the determinant and the measured deviation. The result is
    /// normalized.
    ///
    /// ```
    /// use putar::{DMat3, DQuat, DVec3, Error};
    /// let mirror = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
    /// let err = DQuat::try_from_mat3(&mirror).unwrap_err();
    /// assert!(matches!(err, Error::NotARotation { determinant, .. } if determinant == -1.0));
    /// ```
    pub fn try_from_mat3(m: &Matrix3<T>) -> Result<Self, Error> {
        Self::try_from_mat3_with_tolerance(m, T::ORTHO_TOLERANCE)
    }

    /// [`Quaternion::try_from_mat3`] with an explicit tolerance on max |MᵀM − I|.
    ///
    /// ```
    /// use putar::{DMat3, DQuat, DVec3};
    /// let squashed = DMat3::from_diagonal(DVec3::new(1.0, 1.0, 1.01));
    /// assert!(DQuat::try_from_mat3_with_tolerance(&squashed, 0.1).is_ok());
    /// assert!(DQuat::try_from_mat3_with_tolerance(&squashed, 1e-3).is_err());
    /// ```
    pub fn try_from_mat3_with_tolerance(m: &Matrix3<T>, tolerance: T) -> Result<Self, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite { what: "rotation matrix" });
        }
        let det = m.determinant();
        let dev = m.orthonormality_error();
        if det <= T::ZERO || !(dev <= tolerance) {
            return Err(Error::NotARotation {
                determinant: det.to_f64(),
                orthonormality_error: dev.to_f64(),
                tolerance: tolerance.to_f64(),
            });
        }
        Ok(Self::from_mat3(m).normalize())
    }

    /// The rotation nearest (in the Frobenius norm) to any matrix with positive determinant:
    /// the orthogonal polar factor's quaternion, found as the dominant eigenvector of
    /// Bar-Itzhack's symmetric 4×4 matrix K(M). For a rotation matrix it equals
    /// [`Quaternion::from_mat3`] (up to sign). Errors: non-finite entries, det ≤ 0.
    ///
    /// ```
    /// use putar::{DMat3, DQuat};
    /// let r = DQuat::from_rotation_x(0.5).to_mat3();
    /// let noisy = r * 1.3; // scaled: not orthonormal
    /// let q = DQuat::from_mat3_nearest(&noisy).unwrap();
    /// assert!(q.rotation_eq(DQuat::from_rotation_x(0.5), 1e-12));
    /// ```
    pub fn from_mat3_nearest(m: &Matrix3<T>) -> Result<Self, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite { what: "matrix" });
        }
        let det = m.determinant();
        if det <= T::ZERO {
            return Err(Error::NotARotation {
                determinant: det.to_f64(),
                orthonormality_error: m.orthonormality_error().to_f64(),
                tolerance: f64::INFINITY,
            });
        }
        // Work in f64 whatever T is: K's eigen-gap can be small for nearly singular inputs.
        let md = m.cast::<f64>();
        let scale = md.x_axis.max_abs().max(md.y_axis.max_abs()).max(md.z_axis.max_abs());
        let a = |r: usize, c: usize| md.get(r, c) / scale;
        let (m00, m01, m02) = (a(0, 0), a(0, 1), a(0, 2));
        let (m10, m11, m12) = (a(1, 0), a(1, 1), a(1, 2));
        let (m20, m21, m22) = (a(2, 0), a(2, 1), a(2, 2));
        // K in the (x, y, z, w) order; its top eigenvector is the quaternion maximising tr(Rᵀ M).
        let k = [
            [m00 - m11 - m22, m01 + m10, m02 + m20, m21 - m12],
            [m01 + m10, m11 - m00 - m22, m12 + m21, m02 - m20],
            [m02 + m20, m12 + m21, m22 - m00 - m11, m10 - m01],
            [m21 - m12, m02 - m20, m10 - m01, m00 + m11 + m22],
        ];
        let v = dominant_eigenvector(k);
        Ok(Quaternion::from_array(v).normalize().cast::<T>())
    }
}

impl<T: Real> Matrix3<T> {
    /// The rotation matrix of a unit quaternion; same as [`Quaternion::to_mat3`].
    ///
    /// ```
    /// use putar::{Mat3, Quat};
    /// assert_eq!(Mat3::from_quat(Quat::IDENTITY), Mat3::IDENTITY);
    /// ```
    #[inline]
    pub fn from_quat(q: Quaternion<T>) -> Self {
        q.to_mat3()
    }
}

impl<T: Real> Matrix4<T> {
    /// Rotation matrix of a unit quaternion, 4×4.
    ///
    /// ```
    /// use putar::{Mat4, Quat};
    /// assert_eq!(Mat4::from_quat(Quat::IDENTITY), Mat4::IDENTITY);
    /// ```
    #[inline]
    pub fn from_quat(q: Quaternion<T>) -> Self {
        q.to_mat4()
    }

    /// Rigid transform: rotate by q, then translate by t.
    ///
    /// ```
    /// use putar::{Mat4, Quat, Vec3};
    /// let m = Mat4::from_rotation_translation(Quat::from_rotation_z(core::f32::consts::FRAC_PI_2), Vec3::Z);
    /// assert!(m.transform_point3(Vec3::X).abs_diff_eq(Vec3::new(0.0, 1.0, 1.0), 1e-6));
    /// ```
    #[inline]
    pub fn from_rotation_translation(q: Quaternion<T>, t: Vector3<T>) -> Self {
        Self::from_mat3_translation(q.to_mat3(), t)
    }
}

#[cfg(test)]
mod tests {
    use crate::test_util::{same_bits, xorshift};
    use crate::DQuat;

    fn entries(q: DQuat) -> [f64; 9] {
        let m = q.to_mat3();
        let [a, b, c] = [m.x_axis, m.y_axis, m.z_axis];
        [a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]
    }

    /// f64 `to_mat3` (products as x2·y) equals the reference formula (x·y2) bit for bit:
    /// unit and non-unit quaternions, signed zeros, subnormal, tiny and large components up to
    /// 4e307, NaN and ±∞; and differs, as documented, only where a doubled component overflows.
    #[test]
    fn to_mat3_f64_matches_reference_bitwise() {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            5e-324,
            -2e-310,
            1e-300,
            -3e-160,
            1e154,
            4e307,
            -4e307,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let mut st = 0x9e37_79b9_7f4a_7c15u64;
        for i in 0..300_000 {
            let mut u = || (xorshift(&mut st) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            let mut q = [u(), u(), u(), u()];
            if i % 3 == 0 {
                let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
                q = q.map(|x| x / n);
            }
            if i % 7 == 0 {
                let k = xorshift(&mut st) as usize;
                q[k % 4] = specials[(k >> 8) % specials.len()];
                q[(k >> 4) % 4] = specials[(k >> 16) % specials.len()];
            }
            let (got, want) = (entries(DQuat::from_array(q)), crate::simd::mat3::to_mat3_ref(q));
            assert!(same_bits(got, want), "{q:?}: {got:?}, reference {want:?}");
        }
        // 2x overflows: x2·y = ∞·1e-308 = ∞, the reference's x·2y ≈ 2 (m1 = xy + wz).
        let q = [1e308, 1e-308, 0.0, 0.0];
        assert_eq!(entries(DQuat::from_array(q))[1], f64::INFINITY);
        assert_eq!(crate::simd::mat3::to_mat3_ref(q)[1], 1e308 * (1e-308 + 1e-308));
    }
}
