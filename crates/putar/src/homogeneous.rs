//! The homogeneous (all-quadratic) form of the quaternion → matrix conversion, whose diagonal
//! is w² + x² − y² − z² … instead of 1 − 2(y² + z²) …: quarter turns about coordinate axes give
//! exact zeros on the diagonal (the "1 − 2·½" form leaves 2.2e-16 there), and it is the form
//! scipy uses, so the Python face matches scipy to the last bit on such inputs.

use crate::{Matrix3, Quaternion, Real, Vector3};

impl<T: Real> Quaternion<T> {
    /// Rotation matrix (column vectors, `M v == q * v`) from the homogeneous formula
    ///
    /// ```text
    /// | w²+x²−y²−z²   2(xy−zw)      2(xz+yw)    |
    /// | 2(xy+zw)      w²−x²+y²−z²   2(yz−xw)    |
    /// | 2(xz−yw)      2(yz+xw)      w²−x²−y²+z² |
    /// ```
    ///
    /// For a unit quaternion it equals [`Quaternion::to_mat3`] to rounding; for a non-unit one
    /// it is |q|² times the rotation matrix.
    ///
    /// ```
    /// use putar::DQuat;
    /// let h = std::f64::consts::FRAC_1_SQRT_2;
    /// let m = DQuat::from_xyzw(0.0, 0.0, h, h).to_mat3_homogeneous(); // 90° about z
    /// assert_eq!(m.get(0, 0), 0.0);
    /// assert_eq!(m.get(1, 1), 0.0);
    /// assert!((m.get(1, 0) - 1.0).abs() < 1e-15 && (m.get(2, 2) - 1.0).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn to_mat3_homogeneous(self) -> Matrix3<T> {
        let (x, y, z, w) = (self.x, self.y, self.z, self.w);
        let (xx, yy, zz, ww) = (x * x, y * y, z * z, w * w);
        let (xy, xz, yz) = (x * y, x * z, y * z);
        let (xw, yw, zw) = (x * w, y * w, z * w);
        Matrix3::from_cols(
            Vector3::new(xx - yy - zz + ww, T::TWO * (xy + zw), T::TWO * (xz - yw)),
            Vector3::new(T::TWO * (xy - zw), -xx + yy - zz + ww, T::TWO * (yz + xw)),
            Vector3::new(T::TWO * (xz + yw), T::TWO * (yz - xw), -xx - yy + zz + ww),
        )
    }
}

#[cfg(test)]
mod tests {
    use crate::{DQuat, DVec3};

    #[test]
    fn agrees_with_to_mat3_and_is_exact_on_quarter_turns() {
        let mut s = 3u64;
        let mut r = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for _ in 0..1000 {
            let q = DQuat::from_xyzw(r(), r(), r(), r()).normalize();
            assert!(q.to_mat3_homogeneous().abs_diff_eq(q.to_mat3(), 1e-15));
        }
        let h = core::f64::consts::FRAC_1_SQRT_2;
        for q in [
            DQuat::from_xyzw(h, 0.0, 0.0, h),
            DQuat::from_xyzw(0.0, h, 0.0, h),
            DQuat::from_xyzw(0.0, 0.0, h, h),
        ] {
            let m = q.to_mat3_homogeneous();
            let axis = q.xyz().normalize();
            for k in 0..3 {
                let e =
                    DVec3::from_array([0.0, 1.0, 2.0].map(|i: f64| if i as usize == k { 1.0 } else { 0.0 }));
                if e.dot(axis).abs() < 0.5 {
                    assert_eq!(m.get(k, k), 0.0, "{q:?} diagonal {k}");
                }
            }
        }
        // Non-unit input scales by |q|².
        let q = DQuat::from_rotation_y(0.4) * 2.0;
        assert!(q.to_mat3_homogeneous().abs_diff_eq(DQuat::from_rotation_y(0.4).to_mat3() * 4.0, 1e-14));
    }
}
