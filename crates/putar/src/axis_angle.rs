//! Axis–angle and rotation-vector forms: q = cos(θ/2) + sin(θ/2) û (section II.C).

use crate::{Error, Quaternion, Real, Vector3};

/// atan2(n, w) for n > 0 and w ≥ 0 (or NaN): the half angle of a quaternion with w ≥ 0.
/// f32 uses its own `atan2_fast`. f64 takes the library's atan of the smaller over the larger
/// (π/2 − atan of w/n when w < n, selected without a branch: it is a coin flip), which is
/// about twice as fast here as the library's full four-quadrant atan2; the angle measured
/// within 1 ulp of 2·atan2 over 3M random, tiny and near-π rotations. NaN in w gives NaN
/// (the ratio is then n/NaN).
#[inline(always)]
fn half_angle<T: Real>(n: T, w: T) -> T {
    if core::mem::size_of::<T>() == 4 {
        return n.atan2_fast(w);
    }
    let t = w.select_lt(n, w, n) / w.select_lt(n, n, w);
    let a = t.atan();
    w.select_lt(n, T::FRAC_PI_2 - a, a)
}

/// sin and cos of angle/2 in f64 for `f32` (`None` for `f64`, and for |angle/2| beyond the
/// polynomial's range, NaN or ±∞: then the library's `sin_cos`), from `simd::trig`: no
/// library call, and rounded to f32 within 1 ulp of the library's (equal but for rare ties)
/// wherever the value is above 1e-6, within 5e-15 absolute below.
#[inline(always)]
pub(crate) fn half_sin_cos_f32<T: Real>(angle: T) -> Option<(f64, f64)> {
    if core::mem::size_of::<T>() != 4 {
        return None;
    }
    let h = angle.to_f64() * 0.5; // exact
    if !(h.abs() <= crate::simd::trig::LIMIT) {
        return None;
    }
    Some(crate::simd::trig::sin_cos1(h))
}

/// (sin(angle/2), cos(angle/2)) for the axis rotations: [`half_sin_cos_f32`] rounded, or the
/// library's.
#[inline(always)]
fn half_sin_cos<T: Real>(angle: T) -> (T, T) {
    match half_sin_cos_f32(angle) {
        Some((s, c)) => (T::from_f64(s), T::from_f64(c)),
        None => (angle * T::HALF).sin_cos(),
    }
}

impl<T: Real> Quaternion<T> {
    /// The rotation by `angle` radians about the unit axis û: q = cos(θ/2) + sin(θ/2) û
    /// (the paper's rotation quaternion). Counter-clockwise looking down the axis in a
    /// right-handed frame.
    ///
    /// Precondition: `axis` is unit (`debug_assert!`ed); use
    /// [`Quaternion::try_from_axis_angle`] for any non-zero axis.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_axis_angle(DVec3::Y, std::f64::consts::FRAC_PI_2);
    /// let h = std::f64::consts::FRAC_1_SQRT_2;
    /// // sin(π/4) and √½ may differ by an ulp.
    /// assert!(q.abs_diff_eq(DQuat::from_wxyz(h, 0.0, h, 0.0), 4e-16));
    /// ```
    #[inline]
    pub fn from_axis_angle(axis: Vector3<T>, angle: T) -> Self {
        debug_assert!(
            axis.is_normalized() || !axis.is_finite(),
            "from_axis_angle: axis {axis:?} is not unit"
        );
        // f32: sine and cosine in f64 (`simd::trig`), each component rounded once from the f64
        // product instead of rounding the sine first. (|angle| ≤ 2·LIMIT is false for NaN, ±∞.)
        if core::mem::size_of::<T>() == 4 && angle.abs() <= T::from_f64(2.0 * crate::simd::trig::LIMIT) {
            let a = [axis.x.to_f32(), axis.y.to_f32(), axis.z.to_f32()];
            let q = crate::simd::trig::axis_angle_f32(a, angle.to_f32());
            return Self::from_array(q.map(|v| T::from_f64(v as f64)));
        }
        let (s, c) = (angle * T::HALF).sin_cos();
        Self::from_scalar_vector(c, axis * s)
    }

    /// The rotation by `angle` about any non-zero finite axis (normalized here), or an error
    /// naming the problem: zero axis, non-finite axis or non-finite angle.
    ///
    /// ```
    /// use putar::{Error, Quat, Vec3};
    /// let q = Quat::try_from_axis_angle(Vec3::new(0.0, 0.0, 5.0), 1.0).unwrap();
    /// assert!(q.abs_diff_eq(Quat::from_rotation_z(1.0), 1e-7));
    /// assert!(matches!(Quat::try_from_axis_angle(Vec3::ZERO, 1.0), Err(Error::ZeroLength { .. })));
    /// ```
    pub fn try_from_axis_angle(axis: Vector3<T>, angle: T) -> Result<Self, Error> {
        if !angle.is_finite() {
            return Err(Error::NonFinite { what: "rotation angle" });
        }
        let axis = axis.try_normalize_named("rotation axis")?;
        Ok(Self::from_axis_angle(axis, angle))
    }

    /// Rotation about +X by `angle` radians.
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let v = Quat::from_rotation_x(core::f32::consts::FRAC_PI_2) * Vec3::Y;
    /// assert!(v.abs_diff_eq(Vec3::Z, 1e-6));
    /// ```
    #[inline]
    pub fn from_rotation_x(angle: T) -> Self {
        let (s, c) = half_sin_cos(angle);
        Self::from_xyzw(s, T::ZERO, T::ZERO, c)
    }

    /// Rotation about +Y by `angle` radians.
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let v = Quat::from_rotation_y(core::f32::consts::FRAC_PI_2) * Vec3::Z;
    /// assert!(v.abs_diff_eq(Vec3::X, 1e-6));
    /// ```
    #[inline]
    pub fn from_rotation_y(angle: T) -> Self {
        let (s, c) = half_sin_cos(angle);
        Self::from_xyzw(T::ZERO, s, T::ZERO, c)
    }

    /// Rotation about +Z by `angle` radians.
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let v = Quat::from_rotation_z(core::f32::consts::FRAC_PI_2) * Vec3::X;
    /// assert!(v.abs_diff_eq(Vec3::Y, 1e-6));
    /// ```
    #[inline]
    pub fn from_rotation_z(angle: T) -> Self {
        let (s, c) = half_sin_cos(angle);
        Self::from_xyzw(T::ZERO, T::ZERO, s, c)
    }

    /// Rotation angle in [0, π] (q and −q give the same angle), computed as
    /// 2 atan2(‖v‖, |w|) so it stays accurate for tiny angles and near π, where the usual
    /// 2 acos(w) loses half the digits.
    ///
    /// ```
    /// use putar::DQuat;
    /// assert!((DQuat::from_rotation_x(1e-8).angle() - 1e-8).abs() < 1e-22);
    /// assert!((DQuat::from_rotation_x(-2.0).angle() - 2.0).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn angle(self) -> T {
        T::TWO * self.xyz().length().atan2_fast(self.w.abs())
    }

    /// Unit rotation axis, oriented so the angle is in [0, π]; +X for the identity
    /// (any axis would do; this one is documented and stable).
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// assert_eq!(Quat::IDENTITY.axis(), Vec3::X);
    /// assert!(Quat::from_rotation_y(-1.0).axis().abs_diff_eq(-Vec3::Y, 1e-6));
    /// ```
    #[inline]
    pub fn axis(self) -> Vector3<T> {
        self.to_axis_angle().0
    }

    /// Axis and angle, angle in [0, π], axis unit; the identity gives (+X, 0).
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let (axis, angle) = DQuat::from_axis_angle(DVec3::Z, 3.0).to_axis_angle();
    /// assert!(axis.abs_diff_eq(DVec3::Z, 1e-15) && (angle - 3.0).abs() < 1e-15);
    /// // 4 rad about +Z is 2π − 4 rad about −Z.
    /// let (axis, angle) = DQuat::from_axis_angle(DVec3::Z, 4.0).to_axis_angle();
    /// assert!(axis.abs_diff_eq(-DVec3::Z, 1e-15) && (angle - (std::f64::consts::TAU - 4.0)).abs() < 1e-14);
    /// ```
    #[inline]
    pub fn to_axis_angle(self) -> (Vector3<T>, T) {
        // The sign of w is a coin flip for random input: flip by multiplying, not branching.
        let q = self * self.w.select_lt(T::ZERO, T::NEG_ONE, T::ONE);
        let v = q.xyz();
        let n2 = v.length_squared();
        if n2 > T::TINY_SQUARED && n2 < T::HUGE_SQUARED {
            let n = n2.sqrt();
            return (v * (T::ONE / n), T::TWO * half_angle(n, q.w));
        }
        Self::to_axis_angle_rescaled(q)
    }

    /// Axis and angle do not depend on the norm: scale the largest component to 1 so that
    /// subnormal or huge quaternions keep all their digits (rare path).
    #[cold]
    fn to_axis_angle_rescaled(q: Self) -> (Vector3<T>, T) {
        let m = q.max_abs();
        let q = if m > T::ZERO && m.is_finite() { q / m } else { q };
        let v = q.xyz();
        let n = v.length_scaled();
        if n == T::ZERO {
            return (Vector3::X, T::ZERO);
        }
        let angle = T::TWO * n.atan2(q.w);
        (v / n, angle)
    }

    /// Rotation from a rotation vector (axis × angle, radians; scipy's `rotvec`, the exponential
    /// map). Exact for tiny vectors: a Taylor series replaces sin(θ/2)/θ near zero.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_vector(DVec3::new(0.0, 0.0, 1e-9));
    /// assert!(q.abs_diff_eq(DQuat::from_rotation_z(1e-9), 1e-24));
    /// ```
    pub fn from_rotation_vector(v: Vector3<T>) -> Self {
        let t2 = v.length_squared();
        let theta = t2.sqrt();
        if theta < T::SERIES_THRESHOLD {
            // sin(θ/2)/θ = 1/2 − θ²/48 + θ⁴/3840; cos(θ/2) = 1 − θ²/8 + θ⁴/384.
            let k = T::HALF - t2 / T::from_f64(48.0) + t2 * t2 / T::from_f64(3840.0);
            let c = T::ONE - t2 / T::from_f64(8.0) + t2 * t2 / T::from_f64(384.0);
            return Self::from_scalar_vector(c, v * k);
        }
        let (s, c) = (theta * T::HALF).sin_cos();
        Self::from_scalar_vector(c, v * (s / theta))
    }

    /// Rotation vector (unit axis × angle, angle in [0, π]); accurate for tiny angles.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let r = DQuat::from_rotation_x(1e-10).to_rotation_vector();
    /// assert!((r.x - 1e-10).abs() < 1e-25 && r.y == 0.0);
    /// ```
    pub fn to_rotation_vector(self) -> Vector3<T> {
        let q = if self.w < T::ZERO { -self } else { self };
        let v = q.xyz();
        let n = v.length_scaled();
        if n == T::ZERO {
            return Vector3::ZERO;
        }
        // atan2 is accurate for tiny n, so θ/n = 2 atan2(n, w)/n is too.
        v * (T::TWO * n.atan2(q.w) / n)
    }
}
