//! Quaternion algebra (the paper's section II.A): sum, Hamilton product, norm, unit, pure,
//! conjugate, inverse, exp/ln/pow, and rotating vectors with p' = q p q⁻¹ (section II.C).

use crate::{Error, Real, Vector3};
use core::fmt;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A quaternion `w + xi + yj + zk` (Hamilton: i² = j² = k² = ijk = −1), stored x, y, z, w.
///
/// Use the aliases [`Quat`](crate::Quat) (f32) and [`DQuat`](crate::DQuat) (f64). As a
/// rotation, `q * v` rotates the vector `v` and `a * b` applies `b` first, then `a`.
///
/// ```
/// use putar::{Quat, Vec3};
/// let q = Quat::from_rotation_y(core::f32::consts::FRAC_PI_2);
/// let v = q * Vec3::Z; // +Z turned 90° about +Y lands on +X
/// assert!(v.abs_diff_eq(Vec3::X, 1e-6));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Quaternion<T> {
    /// i component (first of the vector part).
    pub x: T,
    /// j component.
    pub y: T,
    /// k component.
    pub z: T,
    /// Scalar (real) part.
    pub w: T,
}

impl<T: Real> Default for Quaternion<T> {
    /// The identity rotation.
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> Quaternion<T> {
    /// The identity rotation `1 + 0i + 0j + 0k` (Unity's `Quaternion.identity`).
    pub const IDENTITY: Self = Self { x: T::ZERO, y: T::ZERO, z: T::ZERO, w: T::ONE };
    /// The zero quaternion (not a rotation).
    pub const ZERO: Self = Self { x: T::ZERO, y: T::ZERO, z: T::ZERO, w: T::ZERO };
    /// All components NaN.
    pub const NAN: Self = Self { x: T::NAN, y: T::NAN, z: T::NAN, w: T::NAN };

    /// From components in memory order x, y, z, w (w is the scalar part).
    ///
    /// ```
    /// let q = putar::Quat::from_xyzw(0.0, 0.0, 0.0, 1.0);
    /// assert_eq!(q, putar::Quat::IDENTITY);
    /// ```
    #[inline(always)]
    pub const fn from_xyzw(x: T, y: T, z: T, w: T) -> Self {
        Self { x, y, z, w }
    }

    /// From components scalar first: `w + xi + yj + zk`, the paper's notation.
    ///
    /// ```
    /// let q1 = putar::DQuat::from_wxyz(1.0, 2.0, 3.0, 4.0); // 1 + 2i + 3j + 4k
    /// assert_eq!((q1.w, q1.x), (1.0, 2.0));
    /// ```
    #[inline(always)]
    pub const fn from_wxyz(w: T, x: T, y: T, z: T) -> Self {
        Self { x, y, z, w }
    }

    /// From `[x, y, z, w]`.
    ///
    /// ```
    /// assert_eq!(putar::Quat::from_array([0.0, 0.0, 0.0, 1.0]), putar::Quat::IDENTITY);
    /// ```
    #[inline(always)]
    pub const fn from_array(a: [T; 4]) -> Self {
        Self { x: a[0], y: a[1], z: a[2], w: a[3] }
    }

    /// To `[x, y, z, w]`.
    ///
    /// ```
    /// assert_eq!(putar::Quat::IDENTITY.to_array(), [0.0, 0.0, 0.0, 1.0]);
    /// ```
    #[inline(always)]
    pub const fn to_array(self) -> [T; 4] {
        [self.x, self.y, self.z, self.w]
    }

    /// To `[w, x, y, z]` (scalar first).
    ///
    /// ```
    /// assert_eq!(putar::Quat::IDENTITY.to_wxyz_array(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    #[inline(always)]
    pub const fn to_wxyz_array(self) -> [T; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// Pure quaternion (*quaternion murni*) `0 + xi + yj + zk` from a vector: how the paper
    /// embeds a point p before computing q p q⁻¹.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let p = DQuat::pure(DVec3::new(0.0, 1.0, 1.0));
    /// assert!(p.is_pure());
    /// ```
    #[inline(always)]
    pub const fn pure(v: Vector3<T>) -> Self {
        Self { x: v.x, y: v.y, z: v.z, w: T::ZERO }
    }

    /// From the scalar part s and vector part v: `q = s + v` (the paper's z = s + v).
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_scalar_vector(1.0, DVec3::new(2.0, 3.0, 4.0));
    /// assert_eq!(q, DQuat::from_wxyz(1.0, 2.0, 3.0, 4.0));
    /// ```
    #[inline(always)]
    pub const fn from_scalar_vector(s: T, v: Vector3<T>) -> Self {
        Self { x: v.x, y: v.y, z: v.z, w: s }
    }

    /// The vector part `(x, y, z)`.
    ///
    /// ```
    /// assert_eq!(putar::Quat::IDENTITY.xyz(), putar::Vec3::ZERO);
    /// ```
    #[inline(always)]
    pub const fn xyz(self) -> Vector3<T> {
        Vector3 { x: self.x, y: self.y, z: self.z }
    }

    /// Four-dimensional dot product `a·b = ax bx + ay by + az bz + aw bw`; for unit quaternions
    /// it is cos of half the angle between the rotations (up to sign).
    ///
    /// ```
    /// assert_eq!(putar::Quat::IDENTITY.dot(putar::Quat::IDENTITY), 1.0);
    /// ```
    #[inline(always)]
    pub fn dot(self, rhs: Self) -> T {
        self.x * rhs.x + self.y * rhs.y + self.z * rhs.z + self.w * rhs.w
    }

    /// Squared norm ‖q‖² = s² + x² + y² + z².
    ///
    /// ```
    /// assert_eq!(putar::DQuat::from_wxyz(1.0, 2.0, 3.0, 4.0).length_squared(), 30.0);
    /// ```
    #[inline(always)]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// Norm (*besaran quaternion*) ‖q‖ = √(s² + x² + y² + z²).
    ///
    /// ```
    /// let n = putar::DQuat::from_wxyz(1.0, 2.0, 3.0, 4.0).length();
    /// assert_eq!(n, 30f64.sqrt());
    /// ```
    #[inline(always)]
    pub fn length(self) -> T {
        self.length_squared().sqrt()
    }

    /// Norm computed without overflow or underflow of the squares (slower than
    /// [`Quaternion::length`]).
    ///
    /// ```
    /// let q = putar::Quat::from_xyzw(3e-30, 0.0, 0.0, 4e-30);
    /// assert!((q.length_scaled() / 5e-30 - 1.0).abs() < 1e-6);
    /// ```
    pub fn length_scaled(self) -> T {
        let m = self.max_abs();
        if m == T::ZERO || !m.is_finite() {
            return if self.is_nan() { T::NAN } else { m };
        }
        (self / m).length() * m
    }

    /// Largest absolute component.
    ///
    /// ```
    /// assert_eq!(putar::Quat::from_xyzw(1.0, -3.0, 0.0, 2.0).max_abs(), 3.0);
    /// ```
    #[inline]
    pub fn max_abs(self) -> T {
        self.x.abs().max(self.y.abs()).max(self.z.abs().max(self.w.abs()))
    }

    /// Unit quaternion (*unit quaternion*) q / ‖q‖.
    ///
    /// Accurate for any finite non-zero input, including norms of 1e-20 or 1e20 and subnormal
    /// components (a rarely taken branch rescales before squaring). Zero gives NaN components
    /// and non-finite input gives non-finite output; [`Quaternion::try_normalize`] returns an
    /// error instead.
    ///
    /// ```
    /// let q = putar::Quat::from_xyzw(0.0, 0.0, 0.0, 3e-30).normalize();
    /// assert_eq!(q, putar::Quat::IDENTITY);
    /// ```
    #[inline]
    pub fn normalize(self) -> Self {
        match T::quat_normalize_in_range(self.to_array()) {
            Some(r) => Self::from_array(r),
            None => self.normalize_rescaled(),
        }
    }

    #[cold]
    pub(crate) fn normalize_rescaled(self) -> Self {
        let m = self.max_abs();
        if m == T::ZERO || !m.is_finite() {
            // 0/0 gives NaN, which is the documented result for zero or non-finite input.
            return self * (T::ONE / self.length());
        }
        let s = self / m;
        s * (T::ONE / s.length())
    }

    /// Unit quaternion, or an error naming the problem: [`Error::ZeroLength`] for a zero
    /// quaternion, [`Error::NonFinite`] for NaN or infinite components.
    ///
    /// ```
    /// use putar::{Error, Quat};
    /// assert!(matches!(Quat::ZERO.try_normalize(), Err(Error::ZeroLength { .. })));
    /// assert!(matches!(Quat::NAN.try_normalize(), Err(Error::NonFinite { .. })));
    /// assert_eq!(Quat::from_xyzw(0.0, 0.0, 0.0, 2.0).try_normalize(), Ok(Quat::IDENTITY));
    /// ```
    pub fn try_normalize(self) -> Result<Self, Error> {
        if !self.is_finite() {
            return Err(Error::NonFinite { what: "quaternion" });
        }
        if self.max_abs() == T::ZERO {
            return Err(Error::ZeroLength { what: "quaternion", length: 0.0 });
        }
        Ok(self.normalize())
    }

    /// True when |‖q‖² − 1| ≤ [`Real::NORM_TOLERANCE`] (2e-4 for f32, 1e-10 for f64): the
    /// precondition of the rotation operations.
    ///
    /// ```
    /// assert!(putar::Quat::IDENTITY.is_normalized());
    /// assert!(!putar::Quat::ZERO.is_normalized());
    /// ```
    #[inline]
    pub fn is_normalized(self) -> bool {
        (self.length_squared() - T::ONE).abs() <= T::NORM_TOLERANCE
    }

    /// True when the scalar part is zero (*quaternion murni*).
    ///
    /// ```
    /// assert!(putar::Quat::from_xyzw(1.0, 0.0, 0.0, 0.0).is_pure());
    /// assert!(!putar::Quat::IDENTITY.is_pure());
    /// ```
    #[inline]
    pub fn is_pure(self) -> bool {
        self.w == T::ZERO
    }

    /// True when all components are finite.
    ///
    /// ```
    /// assert!(!putar::Quat::NAN.is_finite());
    /// ```
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite() && self.w.is_finite()
    }

    /// True when any component is NaN.
    ///
    /// ```
    /// assert!(putar::Quat::NAN.is_nan());
    /// ```
    #[inline]
    pub fn is_nan(self) -> bool {
        self.x.is_nan() || self.y.is_nan() || self.z.is_nan() || self.w.is_nan()
    }

    /// Conjugate (*konjugasi*) `s − v`; for a unit quaternion it is the inverse rotation.
    ///
    /// ```
    /// use putar::DQuat;
    /// let q = DQuat::from_wxyz(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(q.conjugate(), DQuat::from_wxyz(1.0, -2.0, -3.0, -4.0));
    /// ```
    #[inline(always)]
    pub fn conjugate(self) -> Self {
        Self { x: -self.x, y: -self.y, z: -self.z, w: self.w }
    }

    /// Inverse (*invers*) q⁻¹ = q̄ / ‖q‖² for any non-zero q, so q q⁻¹ = 1.
    ///
    /// The paper's cos(θ/2) − sin(θ/2) û holds for unit quaternions only (erratum 5); this is the
    /// general form. Zero gives non-finite components; see [`Quaternion::try_inverse`]. For unit
    /// quaternions [`Quaternion::conjugate`] is the same and cheaper.
    ///
    /// ```
    /// use putar::DQuat;
    /// let inv = DQuat::from_wxyz(1.0, 2.0, 3.0, 4.0).inverse();
    /// let expected = DQuat::from_wxyz(1.0, -2.0, -3.0, -4.0) / 30.0;
    /// assert!(inv.abs_diff_eq(expected, 1e-16));
    /// ```
    #[inline]
    pub fn inverse(self) -> Self {
        match T::quat_inverse_in_range(self.to_array()) {
            Some(r) => Self::from_array(r),
            None => self.inverse_rescaled(),
        }
    }

    #[cold]
    pub(crate) fn inverse_rescaled(self) -> Self {
        let m = self.max_abs();
        if m == T::ZERO || !m.is_finite() {
            return self.conjugate() / self.length_squared();
        }
        // q⁻¹ = (q/m)⁻¹ / m, with (q/m) of norm in [1, 2].
        let s = self / m;
        s.conjugate() / s.length_squared() / m
    }

    /// Inverse, or an error for a zero or non-finite quaternion.
    ///
    /// ```
    /// assert!(putar::Quat::ZERO.try_inverse().is_err());
    /// assert_eq!(putar::Quat::IDENTITY.try_inverse(), Ok(putar::Quat::IDENTITY));
    /// ```
    pub fn try_inverse(self) -> Result<Self, Error> {
        if !self.is_finite() {
            return Err(Error::NonFinite { what: "quaternion" });
        }
        if self.max_abs() == T::ZERO {
            return Err(Error::ZeroLength { what: "quaternion", length: 0.0 });
        }
        Ok(self.inverse())
    }

    /// Quaternion exponential e^q = e^s (cos‖v‖ + sin‖v‖ v/‖v‖), exact also for tiny ‖v‖.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let half_turn = DQuat::pure(DVec3::new(0.0, 0.0, std::f64::consts::FRAC_PI_2)).exp();
    /// assert!(half_turn.abs_diff_eq(DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0), 1e-15));
    /// ```
    pub fn exp(self) -> Self {
        let v = self.xyz();
        let theta = v.length();
        let (s, c) = theta.sin_cos();
        let e = self.w.exp();
        Self::from_scalar_vector(e * c, v * (e * sinc(theta, s)))
    }

    /// Quaternion logarithm ln q = ln‖q‖ + atan2(‖v‖, s) v/‖v‖, the inverse of
    /// [`Quaternion::exp`] (angle part in [0, π]). For a negative real q the vector part is
    /// π·i by convention (any unit direction would do).
    ///
    /// ```
    /// use putar::DQuat;
    /// let q = DQuat::from_wxyz(1.0, 2.0, 3.0, 4.0);
    /// assert!(q.ln().exp().abs_diff_eq(q, 1e-14));
    /// ```
    pub fn ln(self) -> Self {
        let v = self.xyz();
        let vn = v.length_scaled();
        let n = self.length_scaled();
        let theta = vn.atan2(self.w);
        if vn == T::ZERO {
            let im = if self.w < T::ZERO { T::PI } else { T::ZERO };
            return Self::from_xyzw(im, T::ZERO, T::ZERO, n.ln());
        }
        Self::from_scalar_vector(n.ln(), v * (theta / vn))
    }

    /// Power q^t = exp(t ln q) (principal branch). For a unit quaternion it is the rotation
    /// about the same axis by t times the angle, the building block of the paper's slerp
    /// forms q0 (q0⁻¹ q1)ᵗ.
    ///
    /// ```
    /// use putar::DQuat;
    /// let q = DQuat::from_rotation_z(1.2);
    /// assert!(q.powf(0.5).abs_diff_eq(DQuat::from_rotation_z(0.6), 1e-15));
    /// ```
    pub fn powf(self, t: T) -> Self {
        let v = self.xyz();
        let vn = v.length_scaled();
        let n = self.length_scaled();
        if vn == T::ZERO {
            if self.w >= T::ZERO || self.w.is_nan() {
                return Self::from_xyzw(T::ZERO, T::ZERO, T::ZERO, n.powf(t));
            }
            // Negative real: the principal log has vector part π·i.
            let (s, c) = (t * T::PI).sin_cos();
            return Self::from_xyzw(s, T::ZERO, T::ZERO, c) * n.powf(t);
        }
        let theta = vn.atan2(self.w);
        let (s, c) = (t * theta).sin_cos();
        let scale = n.powf(t);
        Self::from_scalar_vector(c * scale, v * (s * scale / vn))
    }

    /// Rotates a vector: p' = q p q⁻¹ (section II.C) for unit q, computed as
    /// t = 2 q.xyz × v; v' = v + w t + q.xyz × t (15 multiplications instead of two products).
    ///
    /// Precondition: q is unit (`debug_assert!`ed); a non-unit q also scales.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// // The paper's example, corrected (erratum 2): (0, 1, 1) turned 90° about j is (1, 1, 0).
    /// let q = DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2);
    /// assert!(q.rotate(DVec3::new(0.0, 1.0, 1.0)).abs_diff_eq(DVec3::new(1.0, 1.0, 0.0), 1e-15));
    /// ```
    #[inline(always)]
    pub fn rotate(self, v: Vector3<T>) -> Vector3<T> {
        debug_assert!(self.is_normalized() || !self.is_finite(), "rotate: quaternion {self:?} is not unit");
        // The scalar reference is `rotate_scalar`; f32 on x86-64 runs it in SSE.
        let [x, y, z] = T::quat_rotate(self.to_array(), [v.x, v.y, v.z]);
        Vector3::new(x, y, z)
    }

    /// Rotates by the inverse rotation q⁻¹ p q (unit q).
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let q = Quat::from_rotation_x(0.7);
    /// assert!(q.inverse_rotate(q.rotate(Vec3::Y)).abs_diff_eq(Vec3::Y, 1e-6));
    /// ```
    #[inline(always)]
    pub fn inverse_rotate(self, v: Vector3<T>) -> Vector3<T> {
        self.conjugate().rotate(v)
    }

    /// Rotates a vector with the literal sandwich q p q⁻¹ of two Hamilton products and the
    /// general inverse; works for any non-zero q (the scale cancels). Slower than
    /// [`Quaternion::rotate`]; kept because it is the paper's definition.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2) * 3.0; // not unit
    /// let p = q.sandwich(DVec3::new(0.0, 1.0, 1.0));
    /// assert!(p.abs_diff_eq(DVec3::new(1.0, 1.0, 0.0), 1e-14));
    /// ```
    pub fn sandwich(self, v: Vector3<T>) -> Vector3<T> {
        (self * Self::pure(v) * self.inverse()).xyz()
    }

    /// Image of +X under the rotation (Unreal's `GetAxisX`; the first matrix column).
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let q = Quat::from_rotation_z(core::f32::consts::FRAC_PI_2);
    /// assert!(q.axis_x().abs_diff_eq(Vec3::Y, 1e-6));
    /// ```
    #[inline]
    pub fn axis_x(self) -> Vector3<T> {
        let (x, y, z, w) = (self.x, self.y, self.z, self.w);
        Vector3::new(T::ONE - T::TWO * (y * y + z * z), T::TWO * (x * y + w * z), T::TWO * (x * z - w * y))
    }

    /// Image of +Y under the rotation (Unreal's `GetAxisY`).
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let q = Quat::from_rotation_z(core::f32::consts::FRAC_PI_2);
    /// assert!(q.axis_y().abs_diff_eq(-Vec3::X, 1e-6));
    /// ```
    #[inline]
    pub fn axis_y(self) -> Vector3<T> {
        let (x, y, z, w) = (self.x, self.y, self.z, self.w);
        Vector3::new(T::TWO * (x * y - w * z), T::ONE - T::TWO * (x * x + z * z), T::TWO * (y * z + w * x))
    }

    /// Image of +Z under the rotation (Unreal's `GetAxisZ`; Unity's forward).
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let q = Quat::from_rotation_x(core::f32::consts::FRAC_PI_2);
    /// assert!(q.axis_z().abs_diff_eq(-Vec3::Y, 1e-6));
    /// ```
    #[inline]
    pub fn axis_z(self) -> Vector3<T> {
        let (x, y, z, w) = (self.x, self.y, self.z, self.w);
        Vector3::new(T::TWO * (x * z + w * y), T::TWO * (y * z - w * x), T::ONE - T::TWO * (x * x + y * y))
    }

    /// Componentwise |a − b| ≤ eps (q and −q are *not* equal here; see
    /// [`Quaternion::rotation_eq`]).
    ///
    /// ```
    /// use putar::Quat;
    /// assert!(Quat::IDENTITY.abs_diff_eq(Quat::from_xyzw(1e-7, 0.0, 0.0, 1.0), 1e-6));
    /// assert!(!Quat::IDENTITY.abs_diff_eq(-Quat::IDENTITY, 1e-6));
    /// ```
    #[inline]
    pub fn abs_diff_eq(self, rhs: Self, eps: T) -> bool {
        (self.x - rhs.x).abs() <= eps
            && (self.y - rhs.y).abs() <= eps
            && (self.z - rhs.z).abs() <= eps
            && (self.w - rhs.w).abs() <= eps
    }

    /// The canonical representative of the rotation: w ≥ 0, and when w = 0 the first non-zero
    /// of x, y, z is positive. `q.canonical() == (-q).canonical()`.
    ///
    /// ```
    /// use putar::Quat;
    /// let q = Quat::from_xyzw(0.0, -1.0, 0.0, 0.0);
    /// assert_eq!(q.canonical(), Quat::from_xyzw(0.0, 1.0, 0.0, 0.0));
    /// ```
    #[inline]
    pub fn canonical(self) -> Self {
        let flip = if self.w != T::ZERO {
            self.w < T::ZERO
        } else if self.x != T::ZERO {
            self.x < T::ZERO
        } else if self.y != T::ZERO {
            self.y < T::ZERO
        } else {
            self.z < T::ZERO
        };
        if flip {
            -self
        } else {
            self
        }
    }

    /// Linear interpolation a + (b − a) t of the components, no normalization, no sign flip.
    ///
    /// ```
    /// use putar::Quat;
    /// let m = Quat::IDENTITY.lerp(Quat::from_xyzw(1.0, 0.0, 0.0, 0.0), 0.5);
    /// assert_eq!(m, Quat::from_xyzw(0.5, 0.0, 0.0, 0.5));
    /// ```
    #[inline]
    pub fn lerp(self, rhs: Self, t: T) -> Self {
        self + (rhs - self) * t
    }

    /// Converts the components to another precision.
    ///
    /// ```
    /// let d: putar::DQuat = putar::Quat::IDENTITY.cast();
    /// assert_eq!(d, putar::DQuat::IDENTITY);
    /// ```
    #[inline]
    pub fn cast<U: Real>(self) -> Quaternion<U> {
        Quaternion::from_xyzw(
            U::from_f64(self.x.to_f64()),
            U::from_f64(self.y.to_f64()),
            U::from_f64(self.z.to_f64()),
            U::from_f64(self.w.to_f64()),
        )
    }
}

/// sin(θ)/θ given θ ≥ 0 and s = sin θ, with the series near 0 where the ratio would be 0/0.
#[inline]
pub(crate) fn sinc<T: Real>(theta: T, s: T) -> T {
    if theta < T::SERIES_THRESHOLD {
        let t2 = theta * theta;
        T::ONE - t2 / T::from_f64(6.0) + t2 * t2 / T::from_f64(120.0)
    } else {
        s / theta
    }
}

/// Prints `w + xi + yj + zk`, the paper's notation, honouring width/precision flags.
impl<T: Real> fmt::Display for Quaternion<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let write_num = |f: &mut fmt::Formatter<'_>, v: T| match f.precision() {
            Some(p) => write!(f, "{:.*}", p, v),
            None => write!(f, "{}", v),
        };
        write_num(f, self.w)?;
        for (v, unit) in [(self.x, 'i'), (self.y, 'j'), (self.z, 'k')] {
            if v.is_sign_positive() || v.is_nan() {
                write!(f, " + ")?;
                write_num(f, v)?;
            } else {
                write!(f, " - ")?;
                write_num(f, -v)?;
            }
            write!(f, "{unit}")?;
        }
        Ok(())
    }
}

impl<T: Real> Mul for Quaternion<T> {
    type Output = Self;
    /// Hamilton product: q1 q2 = s1 s2 − v1·v2 + s1 v2 + s2 v1 + v1 × v2. As rotations,
    /// `a * b` applies b first (the paper's q_net = q3 q2 q1).
    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        Self::from_array(T::hamilton_product(self.to_array(), b.to_array()))
    }
}

/// Hot path of the inverse in the generic (f64) form: q̄ · (1/‖q‖²), one division; `None`
/// outside the range where ‖q‖² neither overflows nor underflows. (f32 divides each component
/// instead, see `simd.rs`: in SIMD that costs the same.)
#[inline(always)]
pub(crate) fn inverse_in_range_scalar<T: Real>(q: [T; 4]) -> Option<[T; 4]> {
    let q = Quaternion::from_array(q);
    let n2 = q.length_squared();
    if n2 > T::TINY_SQUARED && n2 < T::HUGE_SQUARED {
        Some((q.conjugate() * (T::ONE / n2)).to_array())
    } else {
        None
    }
}

/// Hot path of normalize in the generic (f64) form: q · (1/‖q‖); `None` as for the inverse.
#[inline(always)]
pub(crate) fn normalize_in_range_scalar<T: Real>(q: [T; 4]) -> Option<[T; 4]> {
    let q = Quaternion::from_array(q);
    let n2 = q.length_squared();
    if n2 > T::TINY_SQUARED && n2 < T::HUGE_SQUARED {
        Some((q * (T::ONE / n2.sqrt())).to_array())
    } else {
        None
    }
}

/// Rotation of `v` by the unit quaternion `q` on arrays, the reference of the SIMD form:
/// t = 2 q.xyz × v; v' = (v + w t) + q.xyz × t.
#[inline(always)]
pub(crate) fn rotate_scalar<T: Real>(q: [T; 4], v: [T; 3]) -> [T; 3] {
    let (u, v) = (Vector3::new(q[0], q[1], q[2]), Vector3::new(v[0], v[1], v[2]));
    let t = u.cross(v) * T::TWO;
    let r = v + t * q[3] + u.cross(t);
    [r.x, r.y, r.z]
}

/// nlerp on `[x, y, z, w]` arrays, the reference of the SIMD form: `end` flipped when the dot
/// product's sign bit is set (negative, or the −0 tie, where both ways are equally short),
/// then a + (b − a)·t per component, then [`Quaternion::normalize`]. A branch, not a ±1
/// multiplier: predicted on coherent inputs, where the multiplier measured ~15% slower for
/// lengthening the dependency chain.
#[inline(always)]
pub(crate) fn nlerp_scalar<T: Real>(a: [T; 4], b: [T; 4], t: T) -> [T; 4] {
    let (a, b) = (Quaternion::from_array(a), Quaternion::from_array(b));
    let b = if !a.dot(b).is_sign_positive() { -b } else { b };
    a.lerp(b, t).normalize().to_array()
}

/// The Hamilton product on `[x, y, z, w]` arrays: the reference every SIMD form reproduces.
#[inline(always)]
pub(crate) fn hamilton_product_scalar<T: Real>(a: [T; 4], b: [T; 4]) -> [T; 4] {
    let ([ax, ay, az, aw], [bx, by, bz, bw]) = (a, b);
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}
impl<T: Real> MulAssign for Quaternion<T> {
    #[inline(always)]
    fn mul_assign(&mut self, rhs: Self) {
        *self = *self * rhs;
    }
}
impl<T: Real> Mul<Vector3<T>> for Quaternion<T> {
    type Output = Vector3<T>;
    /// Rotates the vector (see [`Quaternion::rotate`]).
    #[inline(always)]
    fn mul(self, v: Vector3<T>) -> Vector3<T> {
        self.rotate(v)
    }
}
impl<T: Real> Add for Quaternion<T> {
    type Output = Self;
    /// Sum (*penjumlahan*), componentwise.
    #[inline(always)]
    fn add(self, r: Self) -> Self {
        Self::from_xyzw(self.x + r.x, self.y + r.y, self.z + r.z, self.w + r.w)
    }
}
impl<T: Real> Sub for Quaternion<T> {
    type Output = Self;
    /// Difference (*pengurangan*), componentwise.
    #[inline(always)]
    fn sub(self, r: Self) -> Self {
        Self::from_xyzw(self.x - r.x, self.y - r.y, self.z - r.z, self.w - r.w)
    }
}
impl<T: Real> Neg for Quaternion<T> {
    type Output = Self;
    /// −q: the same rotation, the other sign.
    #[inline(always)]
    fn neg(self) -> Self {
        Self::from_xyzw(-self.x, -self.y, -self.z, -self.w)
    }
}
impl<T: Real> Mul<T> for Quaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: T) -> Self {
        Self::from_xyzw(self.x * s, self.y * s, self.z * s, self.w * s)
    }
}
impl<T: Real> Div<T> for Quaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn div(self, s: T) -> Self {
        Self::from_xyzw(self.x / s, self.y / s, self.z / s, self.w / s)
    }
}
impl Mul<Quaternion<f32>> for f32 {
    type Output = Quaternion<f32>;
    #[inline(always)]
    fn mul(self, q: Quaternion<f32>) -> Quaternion<f32> {
        q * self
    }
}
impl Mul<Quaternion<f64>> for f64 {
    type Output = Quaternion<f64>;
    #[inline(always)]
    fn mul(self, q: Quaternion<f64>) -> Quaternion<f64> {
        q * self
    }
}
impl<T: Real> AddAssign for Quaternion<T> {
    #[inline(always)]
    fn add_assign(&mut self, r: Self) {
        *self = *self + r;
    }
}
impl<T: Real> SubAssign for Quaternion<T> {
    #[inline(always)]
    fn sub_assign(&mut self, r: Self) {
        *self = *self - r;
    }
}
impl<T: Real> MulAssign<T> for Quaternion<T> {
    #[inline(always)]
    fn mul_assign(&mut self, s: T) {
        *self = *self * s;
    }
}
impl<T: Real> DivAssign<T> for Quaternion<T> {
    #[inline(always)]
    fn div_assign(&mut self, s: T) {
        *self = *self / s;
    }
}
impl<T: Real> From<[T; 4]> for Quaternion<T> {
    /// From `[x, y, z, w]`.
    fn from(a: [T; 4]) -> Self {
        Self::from_array(a)
    }
}
impl<T: Real> From<Quaternion<T>> for [T; 4] {
    /// To `[x, y, z, w]`.
    fn from(q: Quaternion<T>) -> Self {
        q.to_array()
    }
}
