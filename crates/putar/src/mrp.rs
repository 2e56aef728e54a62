//! Modified Rodrigues parameters (MRP): p = n̂ tan(θ/4), the stereographic projection of the
//! unit quaternion from −1. scipy's `from_mrp` / `as_mrp` use the same definition.

use crate::{Quaternion, Real, Vector3};

impl<T: Real> Quaternion<T> {
    /// Rotation from modified Rodrigues parameters p = n̂ tan(θ/4):
    /// q = (2p, 1 − |p|²) / (1 + |p|²). Every finite p is valid; |p| > 1 describes an angle
    /// above π (the "shadow" set), which gives the same rotation as p' = −p/|p|².
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let p = DVec3::new(0.0, 0.0, (0.8f64 / 4.0).tan());
    /// assert!(DQuat::from_mrp(p).abs_diff_eq(DQuat::from_rotation_z(0.8), 1e-15));
    /// ```
    #[inline]
    pub fn from_mrp(p: Vector3<T>) -> Self {
        let n2 = p.length_squared();
        let d = T::ONE / (T::ONE + n2);
        Self::from_scalar_vector((T::ONE - n2) * d, p * (T::TWO * d))
    }

    /// Modified Rodrigues parameters of a unit quaternion, |p| ≤ 1 (angle in [0, π]): the
    /// quaternion is put on the w ≥ 0 hemisphere first, then p = xyz / (1 + w). A 180° turn
    /// gives a unit-length p (either of the two equivalent unit p's).
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_x(-2.0);
    /// let p = q.to_mrp();
    /// assert!((p.x + (2.0f64 / 4.0).tan()).abs() < 1e-15);
    /// assert!(DQuat::from_mrp(p).abs_diff_eq(q, 1e-15));
    /// ```
    #[inline]
    pub fn to_mrp(self) -> Vector3<T> {
        let q = if self.w < T::ZERO { -self } else { self };
        q.xyz() / (T::ONE + q.w)
    }
}

#[cfg(test)]
mod tests {
    use crate::{DQuat, DVec3};

    #[test]
    fn round_trip_over_many_rotations() {
        let mut seed = 0x1234_5678_u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for _ in 0..2000 {
            let q = DQuat::from_xyzw(next(), next(), next(), next()).normalize();
            let p = q.to_mrp();
            assert!(p.length() <= 1.0 + 1e-15, "|p| = {}", p.length());
            let back = DQuat::from_mrp(p);
            assert!(back.rotation_eq(q, 1e-12), "{q:?} -> {p:?} -> {back:?}");
            // p = n tan(θ/4)
            assert!((p.length() - (q.angle() / 4.0).tan()).abs() < 1e-13);
        }
    }

    #[test]
    fn shadow_set_is_same_rotation() {
        let p = DVec3::new(0.3, -0.4, 0.5);
        let shadow = -p / p.length_squared();
        assert!(DQuat::from_mrp(p).rotation_eq(DQuat::from_mrp(shadow), 1e-14));
        assert!(shadow.length() > 1.0);
    }

    #[test]
    fn half_turn_has_unit_mrp() {
        let p = DQuat::from_rotation_y(core::f64::consts::PI).to_mrp();
        assert!((p.length() - 1.0).abs() < 1e-15);
        assert!((p.y.abs() - 1.0).abs() < 1e-15);
    }
}
