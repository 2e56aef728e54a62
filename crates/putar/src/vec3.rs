//! Three-component vectors: the points and directions quaternions rotate.

use crate::{Error, Real};
use core::fmt;
use core::ops::{Add, AddAssign, Div, DivAssign, Index, IndexMut, Mul, MulAssign, Neg, Sub, SubAssign};

/// A 3-D vector `(x, y, z)`. Use the aliases [`Vec3`](crate::Vec3) (f32) and [`DVec3`](crate::DVec3) (f64).
///
/// ```
/// use putar::Vec3;
/// let v = Vec3::new(1.0, 2.0, 2.0);
/// assert_eq!(v.length(), 3.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Vector3<T> {
    /// x component.
    pub x: T,
    /// y component.
    pub y: T,
    /// z component.
    pub z: T,
}

impl<T: Real> Vector3<T> {
    /// (0, 0, 0).
    pub const ZERO: Self = Self { x: T::ZERO, y: T::ZERO, z: T::ZERO };
    /// (1, 1, 1).
    pub const ONE: Self = Self { x: T::ONE, y: T::ONE, z: T::ONE };
    /// +X, (1, 0, 0).
    pub const X: Self = Self { x: T::ONE, y: T::ZERO, z: T::ZERO };
    /// +Y, (0, 1, 0).
    pub const Y: Self = Self { x: T::ZERO, y: T::ONE, z: T::ZERO };
    /// +Z, (0, 0, 1).
    pub const Z: Self = Self { x: T::ZERO, y: T::ZERO, z: T::ONE };
    /// −X.
    pub const NEG_X: Self = Self { x: T::NEG_ONE, y: T::ZERO, z: T::ZERO };
    /// −Y.
    pub const NEG_Y: Self = Self { x: T::ZERO, y: T::NEG_ONE, z: T::ZERO };
    /// −Z.
    pub const NEG_Z: Self = Self { x: T::ZERO, y: T::ZERO, z: T::NEG_ONE };

    /// Builds a vector from its components.
    ///
    /// ```
    /// let v = putar::DVec3::new(1.0, 2.0, 3.0);
    /// assert_eq!(v.y, 2.0);
    /// ```
    #[inline(always)]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Self { x, y, z }
    }

    /// All three components equal to `v`.
    ///
    /// ```
    /// assert_eq!(putar::Vec3::splat(2.0), putar::Vec3::new(2.0, 2.0, 2.0));
    /// ```
    #[inline(always)]
    pub const fn splat(v: T) -> Self {
        Self { x: v, y: v, z: v }
    }

    /// From `[x, y, z]`.
    ///
    /// ```
    /// assert_eq!(putar::Vec3::from_array([1.0, 2.0, 3.0]).z, 3.0);
    /// ```
    #[inline(always)]
    pub const fn from_array(a: [T; 3]) -> Self {
        Self { x: a[0], y: a[1], z: a[2] }
    }

    /// To `[x, y, z]`.
    ///
    /// ```
    /// assert_eq!(putar::Vec3::X.to_array(), [1.0, 0.0, 0.0]);
    /// ```
    #[inline(always)]
    pub const fn to_array(self) -> [T; 3] {
        [self.x, self.y, self.z]
    }

    /// Dot product `a · b`.
    ///
    /// ```
    /// use putar::Vec3;
    /// assert_eq!(Vec3::new(1.0, 2.0, 3.0).dot(Vec3::new(4.0, 5.0, 6.0)), 32.0);
    /// ```
    #[inline(always)]
    pub fn dot(self, rhs: Self) -> T {
        self.x * rhs.x + self.y * rhs.y + self.z * rhs.z
    }

    /// Cross product `a × b` (right-hand rule on the numbers: X × Y = Z).
    ///
    /// ```
    /// use putar::Vec3;
    /// assert_eq!(Vec3::X.cross(Vec3::Y), Vec3::Z);
    /// ```
    #[inline(always)]
    pub fn cross(self, rhs: Self) -> Self {
        Self {
            x: self.y * rhs.z - self.z * rhs.y,
            y: self.z * rhs.x - self.x * rhs.z,
            z: self.x * rhs.y - self.y * rhs.x,
        }
    }

    /// Squared Euclidean length.
    ///
    /// ```
    /// assert_eq!(putar::Vec3::new(1.0, 2.0, 2.0).length_squared(), 9.0);
    /// ```
    #[inline(always)]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// Euclidean length. Overflows to infinity only when the true length does not fit; for huge
    /// or tiny inputs use [`Vector3::length_scaled`].
    ///
    /// ```
    /// assert_eq!(putar::Vec3::new(0.0, 3.0, 4.0).length(), 5.0);
    /// ```
    #[inline(always)]
    pub fn length(self) -> T {
        self.length_squared().sqrt()
    }

    /// Euclidean length computed without overflow or underflow of the squares (slower).
    ///
    /// ```
    /// let v = putar::Vec3::new(3e30, 4e30, 0.0);
    /// assert!((v.length_scaled() / 5e30 - 1.0).abs() < 1e-6);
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
    /// assert_eq!(putar::Vec3::new(1.0, -5.0, 2.0).max_abs(), 5.0);
    /// ```
    #[inline]
    pub fn max_abs(self) -> T {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// Unit vector in the same direction. Zero or non-finite input gives NaN or infinite
    /// components; use [`Vector3::try_normalize`] to get an error instead.
    ///
    /// ```
    /// let n = putar::Vec3::new(0.0, 0.0, 2.0).normalize();
    /// assert_eq!(n, putar::Vec3::Z);
    /// ```
    #[inline]
    pub fn normalize(self) -> Self {
        self * (T::ONE / self.length())
    }

    /// Unit vector in the same direction, or an error for zero length or non-finite components.
    /// Huge and tiny (even subnormal) vectors normalize accurately.
    ///
    /// ```
    /// use putar::Vec3;
    /// assert!(Vec3::ZERO.try_normalize().is_err());
    /// let tiny = Vec3::new(1e-42, 0.0, 0.0).try_normalize().unwrap();
    /// assert_eq!(tiny, Vec3::X);
    /// ```
    pub fn try_normalize(self) -> Result<Self, Error> {
        self.try_normalize_named("vector")
    }

    pub(crate) fn try_normalize_named(self, what: &'static str) -> Result<Self, Error> {
        if !self.is_finite() {
            return Err(Error::NonFinite { what });
        }
        let m = self.max_abs();
        if m == T::ZERO {
            return Err(Error::ZeroLength { what, length: 0.0 });
        }
        // Pre-scaling by the largest component keeps the squares representable.
        let s = self / m;
        Ok(s / s.length())
    }

    /// True when |len² − 1| ≤ [`Real::NORM_TOLERANCE`] (2e-4 for f32, 1e-10 for f64).
    ///
    /// ```
    /// assert!(putar::Vec3::X.is_normalized());
    /// assert!(!putar::Vec3::ONE.is_normalized());
    /// ```
    #[inline]
    pub fn is_normalized(self) -> bool {
        (self.length_squared() - T::ONE).abs() <= T::NORM_TOLERANCE
    }

    /// True when every component is finite.
    ///
    /// ```
    /// assert!(!putar::Vec3::new(f32::NAN, 0.0, 0.0).is_finite());
    /// ```
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// True when any component is NaN.
    ///
    /// ```
    /// assert!(putar::Vec3::new(0.0, f32::NAN, 0.0).is_nan());
    /// ```
    #[inline]
    pub fn is_nan(self) -> bool {
        self.x.is_nan() || self.y.is_nan() || self.z.is_nan()
    }

    /// Linear interpolation `a + (b − a) t`.
    ///
    /// ```
    /// use putar::Vec3;
    /// assert_eq!(Vec3::ZERO.lerp(Vec3::X, 0.25), Vec3::new(0.25, 0.0, 0.0));
    /// ```
    #[inline]
    pub fn lerp(self, rhs: Self, t: T) -> Self {
        self + (rhs - self) * t
    }

    /// Componentwise |a − b| ≤ eps.
    ///
    /// ```
    /// use putar::Vec3;
    /// assert!(Vec3::X.abs_diff_eq(Vec3::new(1.0, 1e-7, 0.0), 1e-6));
    /// ```
    #[inline]
    pub fn abs_diff_eq(self, rhs: Self, eps: T) -> bool {
        (self.x - rhs.x).abs() <= eps && (self.y - rhs.y).abs() <= eps && (self.z - rhs.z).abs() <= eps
    }

    /// Angle between two non-zero vectors in [0, π], accurate also for nearly parallel and
    /// nearly opposite vectors (atan2 of |a × b| and a · b, not acos).
    ///
    /// ```
    /// use putar::DVec3;
    /// let a = DVec3::X.angle_between(DVec3::Y);
    /// assert!((a - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn angle_between(self, rhs: Self) -> T {
        self.cross(rhs).length().atan2(self.dot(rhs))
    }

    /// A unit vector perpendicular to this non-zero vector, chosen deterministically and
    /// continuously within each octant (the branch on the smallest component keeps it
    /// well-conditioned).
    ///
    /// ```
    /// use putar::Vec3;
    /// let v = Vec3::new(0.3, -2.0, 0.5);
    /// assert!(v.any_orthonormal().dot(v).abs() < 1e-6);
    /// ```
    pub fn any_orthonormal(self) -> Self {
        let ax = self.x.abs();
        let ay = self.y.abs();
        let az = self.z.abs();
        // Cross with the basis axis least aligned with self.
        let other = if ax <= ay && ax <= az {
            Self::X
        } else if ay <= az {
            Self::Y
        } else {
            Self::Z
        };
        let p = self.cross(other);
        let m = p.max_abs();
        let p = p / m;
        p / p.length()
    }

    /// Componentwise minimum.
    ///
    /// ```
    /// use putar::Vec3;
    /// assert_eq!(Vec3::new(1.0, 5.0, 0.0).min(Vec3::splat(2.0)), Vec3::new(1.0, 2.0, 0.0));
    /// ```
    #[inline]
    pub fn min(self, rhs: Self) -> Self {
        Self::new(self.x.min(rhs.x), self.y.min(rhs.y), self.z.min(rhs.z))
    }

    /// Componentwise maximum.
    ///
    /// ```
    /// use putar::Vec3;
    /// assert_eq!(Vec3::new(1.0, 5.0, 0.0).max(Vec3::splat(2.0)), Vec3::new(2.0, 5.0, 2.0));
    /// ```
    #[inline]
    pub fn max(self, rhs: Self) -> Self {
        Self::new(self.x.max(rhs.x), self.y.max(rhs.y), self.z.max(rhs.z))
    }

    /// Converts the components to another precision.
    ///
    /// ```
    /// let d: putar::DVec3 = putar::Vec3::X.cast();
    /// assert_eq!(d, putar::DVec3::X);
    /// ```
    #[inline]
    pub fn cast<U: Real>(self) -> Vector3<U> {
        Vector3::new(U::from_f64(self.x.to_f64()), U::from_f64(self.y.to_f64()), U::from_f64(self.z.to_f64()))
    }
}

impl<T: Real> fmt::Display for Vector3<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "(")?;
        fmt::Display::fmt(&self.x, f)?;
        write!(f, ", ")?;
        fmt::Display::fmt(&self.y, f)?;
        write!(f, ", ")?;
        fmt::Display::fmt(&self.z, f)?;
        write!(f, ")")
    }
}

impl<T: Real> Add for Vector3<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, r: Self) -> Self {
        Self::new(self.x + r.x, self.y + r.y, self.z + r.z)
    }
}
impl<T: Real> Sub for Vector3<T> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, r: Self) -> Self {
        Self::new(self.x - r.x, self.y - r.y, self.z - r.z)
    }
}
impl<T: Real> Neg for Vector3<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}
impl<T: Real> Mul<T> for Vector3<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}
impl<T: Real> Div<T> for Vector3<T> {
    type Output = Self;
    #[inline(always)]
    fn div(self, s: T) -> Self {
        Self::new(self.x / s, self.y / s, self.z / s)
    }
}
impl Mul<Vector3<f32>> for f32 {
    type Output = Vector3<f32>;
    #[inline(always)]
    fn mul(self, v: Vector3<f32>) -> Vector3<f32> {
        v * self
    }
}
impl Mul<Vector3<f64>> for f64 {
    type Output = Vector3<f64>;
    #[inline(always)]
    fn mul(self, v: Vector3<f64>) -> Vector3<f64> {
        v * self
    }
}
impl<T: Real> AddAssign for Vector3<T> {
    #[inline(always)]
    fn add_assign(&mut self, r: Self) {
        *self = *self + r;
    }
}
impl<T: Real> SubAssign for Vector3<T> {
    #[inline(always)]
    fn sub_assign(&mut self, r: Self) {
        *self = *self - r;
    }
}
impl<T: Real> MulAssign<T> for Vector3<T> {
    #[inline(always)]
    fn mul_assign(&mut self, s: T) {
        *self = *self * s;
    }
}
impl<T: Real> DivAssign<T> for Vector3<T> {
    #[inline(always)]
    fn div_assign(&mut self, s: T) {
        *self = *self / s;
    }
}
impl<T> Index<usize> for Vector3<T> {
    type Output = T;
    /// Components by index 0, 1, 2; panics on any other index, like a slice.
    fn index(&self, i: usize) -> &T {
        match i {
            0 => &self.x,
            1 => &self.y,
            2 => &self.z,
            _ => panic!("Vector3 index {i} out of range 0..3"),
        }
    }
}
impl<T> IndexMut<usize> for Vector3<T> {
    fn index_mut(&mut self, i: usize) -> &mut T {
        match i {
            0 => &mut self.x,
            1 => &mut self.y,
            2 => &mut self.z,
            _ => panic!("Vector3 index {i} out of range 0..3"),
        }
    }
}
impl<T: Real> From<[T; 3]> for Vector3<T> {
    fn from(a: [T; 3]) -> Self {
        Self::from_array(a)
    }
}
impl<T: Real> From<Vector3<T>> for [T; 3] {
    fn from(v: Vector3<T>) -> Self {
        v.to_array()
    }
}
