//! Swing–twist decomposition: splitting a rotation into a twist about an axis and the swing
//! that moves the axis (Unreal's `ToSwingTwist`).

use crate::{Quaternion, Real, Vector3};

impl<T: Real> Quaternion<T> {
    /// Splits a unit quaternion into `(swing, twist)` with `swing * twist == q`: `twist` is a
    /// rotation about the unit `axis` (applied first) and `swing` a rotation about an axis
    /// perpendicular to it. When q turns `axis` by exactly 180° the twist is undefined and the
    /// identity is returned (swing = q).
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_x(0.4) * DQuat::from_rotation_z(1.1);
    /// let (swing, twist) = q.swing_twist(DVec3::Z);
    /// assert!(twist.abs_diff_eq(DQuat::from_rotation_z(1.1), 1e-15));
    /// assert!((swing * twist).abs_diff_eq(q, 1e-15));
    /// ```
    pub fn swing_twist(self, axis: Vector3<T>) -> (Self, Self) {
        debug_assert!(axis.is_normalized() || !axis.is_finite(), "swing_twist: axis {axis:?} is not unit");
        let projected = axis * self.xyz().dot(axis);
        let twist = Self::from_scalar_vector(self.w, projected);
        let n2 = twist.length_squared();
        if !(n2 > T::TINY_SQUARED) {
            return (self, Self::IDENTITY);
        }
        let twist = twist * (T::ONE / n2.sqrt());
        (self * twist.conjugate(), twist)
    }

    /// The signed twist angle about the unit `axis` in (−π, π] (Unreal's `GetTwistAngle`).
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_y(0.3) * DQuat::from_rotation_x(-0.7);
    /// assert!((q.twist_angle(DVec3::X) + 0.7).abs() < 1e-15);
    /// ```
    pub fn twist_angle(self, axis: Vector3<T>) -> T {
        let (_, twist) = self.swing_twist(axis);
        let s = twist.xyz().dot(axis);
        let a = T::TWO * s.atan2(twist.w);
        // Keep the result in (−π, π]: atan2 of a negative w gives |a| > π.
        if a > T::PI {
            a - T::TWO * T::PI
        } else if a <= -T::PI {
            a + T::TWO * T::PI
        } else {
            a
        }
    }
}
