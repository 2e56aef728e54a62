//! The sealed scalar trait behind every putar type: implemented for `f32` and `f64` only.

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A floating-point scalar putar computes with: `f32` or `f64`.
///
/// The trait is sealed so the library can rely on IEEE-754 behaviour and add methods freely.
/// Math functions come from `std` by default, or from `libm` in `no_std` builds.
///
/// ```
/// use putar::Real;
/// fn half<T: Real>(x: T) -> T { x * T::HALF }
/// assert_eq!(half(3.0f32), 1.5);
/// ```
pub trait Real:
    sealed::Sealed
    + Copy
    + Clone
    + Default
    + PartialEq
    + PartialOrd
    + Debug
    + Display
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 2.
    const TWO: Self;
    /// −1.
    const NEG_ONE: Self;
    /// 0.5.
    const HALF: Self;
    /// π.
    const PI: Self;
    /// π/2.
    const FRAC_PI_2: Self;
    /// Machine epsilon.
    const EPSILON: Self;
    /// Positive infinity.
    const INFINITY: Self;
    /// Not a number.
    const NAN: Self;
    /// Default tolerance of `is_normalized` on |q|² − 1 (2e-4 for f32, 1e-10 for f64).
    const NORM_TOLERANCE: Self;
    /// Squared norms below this are rescaled before normalizing (1e-30 for f32, 1e-290 for f64).
    const TINY_SQUARED: Self;
    /// Squared norms above this are rescaled before normalizing (1e30 for f32, 1e290 for f64).
    const HUGE_SQUARED: Self;
    /// Below this angle, sin(θ)/θ and friends use their Taylor series.
    const SERIES_THRESHOLD: Self;
    /// Default orthonormality tolerance of `try_from_mat3`: max |MᵀM − I| (1e-3 for f32, 1e-6 for f64).
    const ORTHO_TOLERANCE: Self;

    /// Converts from `f64` (rounding for `f32`).
    fn from_f64(v: f64) -> Self;
    /// Converts to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Sine and cosine.
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// Tangent.
    fn tan(self) -> Self;
    /// Arc cosine (NaN outside [−1, 1]).
    fn acos(self) -> Self;
    /// Arc sine (NaN outside [−1, 1]).
    fn asin(self) -> Self;
    /// Arc tangent.
    fn atan(self) -> Self;
    /// Four-quadrant arc tangent of `self / x`.
    fn atan2(self, x: Self) -> Self;
    /// e^self.
    fn exp(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// self^n.
    fn powf(self, n: Self) -> Self;
    /// Magnitude of `self` with the sign of `sign`.
    fn copysign(self, sign: Self) -> Self;
    /// Largest integer not greater than self.
    fn floor(self) -> Self;
    /// Nearest integer, half away from zero.
    fn round(self) -> Self;
    /// sqrt(self² + other²) without undue overflow or underflow.
    fn hypot(self, other: Self) -> Self;
    /// True unless NaN or infinite.
    fn is_finite(self) -> bool;
    /// True for NaN.
    fn is_nan(self) -> bool;
    /// True when the sign bit is clear (also for +0 and +NaN).
    fn is_sign_positive(self) -> bool;
    /// Larger of the two (NaN-ignoring, as IEEE maxNum).
    fn max(self, other: Self) -> Self;
    /// Smaller of the two (NaN-ignoring, as IEEE minNum).
    fn min(self, other: Self) -> Self;
    /// Clamps into [lo, hi].
    fn clamp(self, lo: Self, hi: Self) -> Self {
        self.max(lo).min(hi)
    }
    /// Converts to `f32`.
    fn to_f32(self) -> f32 {
        self.to_f64() as f32
    }
    /// The Hamilton product of two quaternions in `[x, y, z, w]` order. The scalar formula is
    /// the reference; `f32` on x86-64 uses SSE with the same operations in the same order, so
    /// the result is bit for bit the same.
    #[doc(hidden)]
    #[inline(always)]
    fn hamilton_product(a: [Self; 4], b: [Self; 4]) -> [Self; 4] {
        crate::quat::hamilton_product_scalar(a, b)
    }
    /// Four-quadrant arc tangent for the hot paths (axis–angle, Euler angles): `f32` evaluates
    /// its own polynomial in `f64` (error ≤ 0.5 ulp + 1e-10 relative, no library call); `f64`
    /// is [`Real::atan2`]. Arguments finite or NaN (NaN propagates); ±0 signs as IEEE atan2.
    #[doc(hidden)]
    #[inline(always)]
    fn atan2_fast(self, x: Self) -> Self {
        self.atan2(x)
    }
    /// `if self < y { a } else { b }` without a branch, for comparisons that are coin flips on
    /// random input (on x86-64 an SSE compare mask: the compiler turns scalar selects into
    /// branches).
    #[doc(hidden)]
    #[inline(always)]
    fn select_lt(self, y: Self, a: Self, b: Self) -> Self {
        select(self < y, a, b)
    }
    /// The IEEE bits, zero-extended to 64 (for branch-free selects).
    #[doc(hidden)]
    fn to_bits_u64(self) -> u64;
    /// Inverse of [`Real::to_bits_u64`] (the high bits are ignored for `f32`).
    #[doc(hidden)]
    fn from_bits_u64(bits: u64) -> Self;
    /// The hot path of [`crate::Quaternion::from_to_rotation`] on `[x, y, z]` arrays, giving
    /// `[x, y, z, w]`, or `None` for the careful path.
    #[doc(hidden)]
    #[inline(always)]
    fn from_to_fast(a: [Self; 3], b: [Self; 3]) -> Option<[Self; 4]> {
        crate::construct::from_to_fast_ref(a, b)
    }
    /// The hot path of [`crate::Quaternion::from_unit_vectors`] (same shapes as
    /// [`Real::from_to_fast`]), or `None` for the careful path.
    #[doc(hidden)]
    #[inline(always)]
    fn from_unit_fast(a: [Self; 3], b: [Self; 3]) -> Option<[Self; 4]> {
        crate::construct::from_unit_fast_ref(a, b)
    }
    /// The hot path of [`crate::Quaternion::inverse`]: q̄/‖q‖², or `None` when ‖q‖² is
    /// outside the range where it neither overflows nor underflows (then the caller rescales).
    #[doc(hidden)]
    #[inline(always)]
    fn quat_inverse_in_range(q: [Self; 4]) -> Option<[Self; 4]> {
        crate::quat::inverse_in_range_scalar(q)
    }
    /// The hot path of [`crate::Quaternion::normalize`], `None` as for the inverse.
    #[doc(hidden)]
    #[inline(always)]
    fn quat_normalize_in_range(q: [Self; 4]) -> Option<[Self; 4]> {
        crate::quat::normalize_in_range_scalar(q)
    }
    /// [`crate::Quaternion::nlerp`] on `[x, y, z, w]` arrays.
    #[doc(hidden)]
    #[inline(always)]
    fn quat_nlerp(a: [Self; 4], b: [Self; 4], t: Self) -> [Self; 4] {
        crate::quat::nlerp_scalar(a, b, t)
    }
    /// [`crate::Quaternion::rotate`] on arrays (`[x, y, z, w]`, `[x, y, z]`).
    #[doc(hidden)]
    #[inline(always)]
    fn quat_rotate(q: [Self; 4], v: [Self; 3]) -> [Self; 3] {
        crate::quat::rotate_scalar(q, v)
    }
}

macro_rules! impl_real {
    ($t:ident, $norm_tol:expr, $tiny:expr, $huge:expr, $series:expr, $ortho:expr) => {
        #[cfg(any(feature = "std", not(feature = "libm")))]
        macro_rules! call {
            ($f:ident, $x:expr) => {
                <$t>::$f($x)
            };
            ($f:ident, $x:expr, $y:expr) => {
                <$t>::$f($x, $y)
            };
        }
        #[cfg(all(not(feature = "std"), feature = "libm"))]
        macro_rules! call {
            ($f:ident, $x:expr) => {
                libm_call!($t, $f, $x)
            };
            ($f:ident, $x:expr, $y:expr) => {
                libm_call!($t, $f, $x, $y)
            };
        }

        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const NEG_ONE: Self = -1.0;
            const HALF: Self = 0.5;
            const PI: Self = core::$t::consts::PI;
            const FRAC_PI_2: Self = core::$t::consts::FRAC_PI_2;
            const EPSILON: Self = <$t>::EPSILON;
            const INFINITY: Self = <$t>::INFINITY;
            const NAN: Self = <$t>::NAN;
            const NORM_TOLERANCE: Self = $norm_tol;
            const TINY_SQUARED: Self = $tiny;
            const HUGE_SQUARED: Self = $huge;
            const SERIES_THRESHOLD: Self = $series;
            const ORTHO_TOLERANCE: Self = $ortho;

            #[inline(always)]
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                call!(sqrt, self)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                <$t>::from_bits(self.to_bits() & !(1 << (<$t>::BITS_MINUS_ONE)))
            }
            #[inline(always)]
            fn sin(self) -> Self {
                call!(sin, self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                call!(cos, self)
            }
            #[inline(always)]
            fn tan(self) -> Self {
                call!(tan, self)
            }
            #[inline(always)]
            fn acos(self) -> Self {
                call!(acos, self)
            }
            #[inline(always)]
            fn asin(self) -> Self {
                call!(asin, self)
            }
            #[inline(always)]
            fn atan(self) -> Self {
                call!(atan, self)
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                call!(atan2, self, x)
            }
            #[inline(always)]
            fn exp(self) -> Self {
                call!(exp, self)
            }
            #[inline(always)]
            fn ln(self) -> Self {
                call!(ln, self)
            }
            #[inline(always)]
            fn powf(self, n: Self) -> Self {
                call!(powf, self, n)
            }
            #[inline(always)]
            fn copysign(self, sign: Self) -> Self {
                <$t>::copysign(self, sign)
            }
            #[inline(always)]
            fn floor(self) -> Self {
                call!(floor, self)
            }
            #[inline(always)]
            fn round(self) -> Self {
                call!(round, self)
            }
            #[inline(always)]
            fn hypot(self, other: Self) -> Self {
                call!(hypot, self, other)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline(always)]
            fn is_nan(self) -> bool {
                <$t>::is_nan(self)
            }
            #[inline(always)]
            fn is_sign_positive(self) -> bool {
                <$t>::is_sign_positive(self)
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                <$t>::max(self, other)
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                <$t>::min(self, other)
            }
            #[inline(always)]
            fn hamilton_product(a: [Self; 4], b: [Self; 4]) -> [Self; 4] {
                <$t as crate::simd::SingleOps>::hamilton_product(a, b)
            }
            #[inline(always)]
            fn atan2_fast(self, x: Self) -> Self {
                atan2_fast_impl!($t, self, x)
            }
            #[inline(always)]
            fn select_lt(self, y: Self, a: Self, b: Self) -> Self {
                <$t as crate::simd::SingleOps>::select_lt(self, y, a, b)
            }
            #[inline(always)]
            fn to_bits_u64(self) -> u64 {
                self.to_bits() as u64
            }
            #[inline(always)]
            fn from_bits_u64(bits: u64) -> Self {
                <$t>::from_bits(bits as _)
            }
            #[inline(always)]
            fn from_to_fast(a: [Self; 3], b: [Self; 3]) -> Option<[Self; 4]> {
                <$t as crate::simd::SingleOps>::from_to_fast(a, b)
            }
            #[inline(always)]
            fn from_unit_fast(a: [Self; 3], b: [Self; 3]) -> Option<[Self; 4]> {
                <$t as crate::simd::SingleOps>::from_unit_fast(a, b)
            }
            #[inline(always)]
            fn quat_inverse_in_range(q: [Self; 4]) -> Option<[Self; 4]> {
                <$t as crate::simd::SingleOps>::inverse_in_range(q)
            }
            #[inline(always)]
            fn quat_normalize_in_range(q: [Self; 4]) -> Option<[Self; 4]> {
                <$t as crate::simd::SingleOps>::normalize_in_range(q)
            }
            #[inline(always)]
            fn quat_nlerp(a: [Self; 4], b: [Self; 4], t: Self) -> [Self; 4] {
                <$t as crate::simd::SingleOps>::nlerp(a, b, t)
            }
            #[inline(always)]
            fn quat_rotate(q: [Self; 4], v: [Self; 3]) -> [Self; 3] {
                <$t as crate::simd::SingleOps>::rotate(q, v)
            }
        }
    };
}

macro_rules! atan2_fast_impl {
    (f32, $y:expr, $x:expr) => {
        crate::simd::atan2_f32($y, $x)
    };
    (f64, $y:expr, $x:expr) => {
        <f64 as Real>::atan2($y, $x)
    };
}

/// `if cond { a } else { b }` without a branch, for conditions that are coin flips on random
/// input (a mispredicted branch costs more than computing both sides).
#[inline(always)]
pub(crate) fn select<T: Real>(cond: bool, a: T, b: T) -> T {
    let mask = (cond as u64).wrapping_neg();
    T::from_bits_u64((a.to_bits_u64() & mask) | (b.to_bits_u64() & !mask))
}

/// `if c { a } else { b }` on f64 bits (the conditions below are coin flips for random input).
#[inline(always)]
fn sel64(c: bool, a: f64, b: f64) -> f64 {
    let m = (c as u64).wrapping_neg();
    f64::from_bits((a.to_bits() & m) | (b.to_bits() & !m))
}

/// Coefficients of atan t ≈ t·P(t²) on |t| ≤ tan(π/8), fitted here (weighted least squares on
/// Chebyshev nodes, reweighted toward equal ripple) to atan t / t: relative error below 7.5e-13.
pub(crate) const ATAN_C: [f64; 8] = [
    0.999_999_999_999_295_2,
    -0.333_333_332_798_079_2,
    0.199_999_933_216_226_06,
    -0.142_853_959_010_689_9,
    0.111_036_122_095_887_31,
    -0.089_938_780_017_920_2,
    0.069_798_059_294_129_77,
    -0.037_748_377_221_885_974,
];

/// P(s) of [`ATAN_C`] by Estrin's scheme (a shorter dependency chain than Horner's).
#[inline(always)]
pub(crate) fn atan_poly(s: f64) -> f64 {
    let c = ATAN_C;
    let s2 = s * s;
    let s4 = s2 * s2;
    ((c[0] + c[1] * s) + s2 * (c[2] + c[3] * s)) + s4 * ((c[4] + c[5] * s) + s2 * (c[6] + c[7] * s))
}

/// atan2 for f32 arguments, evaluated in f64 without branches on the quadrant: with
/// t = min(|y|,|x|) / max(|y|,|x|) ∈ [0, 1], atan t = π/4 + atan((t − 1)/(t + 1)) above
/// tan(π/8), so the polynomial only sees |t| ≤ tan(π/8). The quadrant folds into one offset
/// and one sign: |y| > |x| gives π/2 − atan t, negative x (sign bit, so atan2(0, −0) = π)
/// gives π − that; so the result is K ± t·P(t²) with K from {0, π/4} and {0, π/2, π}, and
/// finally the sign of y. The reference for the SSE form in `simd.rs` (same operations).
#[inline(always)]
#[cfg_attr(target_arch = "x86_64", allow(dead_code))] // x86-64 runs the SSE form in simd.rs
pub(crate) fn atan2_f32_scalar(y: f32, x: f32) -> f32 {
    use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    if y.is_nan() || x.is_nan() {
        return y + x;
    }
    let (ax, ay) = (Real::abs(x as f64), Real::abs(y as f64));
    let (mn, mx) = (Real::min(ax, ay), Real::max(ax, ay));
    let big = mn > 0.414_213_562_373_095_05 * mx; // t > tan(π/8)
    let num = sel64(big, mn - mx, mn);
    // mx = 0 only for atan2(±0, ±0): 0/1 keeps t = 0 there.
    let den = sel64(big, mn + mx, sel64(mx == 0.0, 1.0, mx));
    let t = num / den;
    let tp = t * atan_poly(t * t);
    let (swap, xneg) = (ay > ax, x.is_sign_negative());
    // r = b + tp, then optionally π/2 − r, then optionally π − r: K + (±tp).
    let b = sel64(big, FRAC_PI_4, 0.0);
    let flip = swap != xneg;
    let base = sel64(swap, FRAC_PI_2, 0.0);
    let base = sel64(xneg, PI - base, base);
    let k = sel64(flip, base - b, base + b);
    let r = k + sel64(flip, -tp, tp);
    Real::copysign(r as f32, y)
}

/// Number of bits below the sign bit, used by the branch-free `abs`.
trait SignBit {
    const BITS_MINUS_ONE: u32;
}
impl SignBit for f32 {
    const BITS_MINUS_ONE: u32 = 31;
}
impl SignBit for f64 {
    const BITS_MINUS_ONE: u32 = 63;
}

#[cfg(all(not(feature = "std"), feature = "libm"))]
macro_rules! libm_call {
    (f32, ln, $x:expr) => {
        libm::logf($x)
    };
    (f64, ln, $x:expr) => {
        libm::log($x)
    };
    (f32, powf, $x:expr, $y:expr) => {
        libm::powf($x, $y)
    };
    (f64, powf, $x:expr, $y:expr) => {
        libm::pow($x, $y)
    };
    (f32, $f:ident, $x:expr) => {
        libm::Libm::<f32>::$f($x)
    };
    (f64, $f:ident, $x:expr) => {
        libm::Libm::<f64>::$f($x)
    };
    (f32, $f:ident, $x:expr, $y:expr) => {
        libm::Libm::<f32>::$f($x, $y)
    };
    (f64, $f:ident, $x:expr, $y:expr) => {
        libm::Libm::<f64>::$f($x, $y)
    };
}

#[cfg(all(not(feature = "std"), not(feature = "libm")))]
compile_error!("putar needs either the `std` feature (default) or the `libm` feature for its math functions");

impl_real!(f32, 2e-4, 1e-30, 1e30, 1e-2, 1e-3);
impl_real!(f64, 1e-10, 1e-290, 1e290, 1e-3, 1e-6);

#[cfg(test)]
mod tests {
    use crate::simd::atan2_f32;

    /// The f32 atan2 is within 1 ulp of the f64 library atan2 rounded to f32 (and equal to it
    /// for nearly all inputs), across all quadrants, magnitudes from 1e-30 to 1e30, and the
    /// signed zeros; NaN propagates.
    #[test]
    fn atan2_f32_matches_library() {
        let mut state = 0x853c_49e6_748f_ea9bu64;
        let mut next = || crate::test_util::xorshift(&mut state);
        let (mut differ, n) = (0, 1_000_000);
        for i in 0..n {
            let r = next();
            let m = |s: u64| ((s >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0;
            let (mut y, x) = (m(r), m(r << 20));
            if i % 4 == 0 {
                // Magnitudes apart by up to 1e±30.
                y *= 10f32.powi((r % 61) as i32 - 30);
            }
            let want = (y as f64).atan2(x as f64) as f32;
            let got = atan2_f32(y, x);
            assert_eq!(got.to_bits(), super::atan2_f32_scalar(y, x).to_bits(), "SIMD vs scalar form");
            let ulps = (got.to_bits() as i64 - want.to_bits() as i64).abs();
            assert!(ulps <= 1, "atan2({y:e}, {x:e}) = {got:e}, library {want:e}");
            differ += (ulps != 0) as u32;
        }
        assert!(differ < n / 1000, "{differ} of {n} differ by an ulp");
        for (y, x) in [
            (0.0f32, 0.0f32),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
            (1.0, 0.0),
            (1.0, -0.0),
            (-1.0, -0.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 1.0),
            (-1.0, -1.0),
        ] {
            let (got, want) = (atan2_f32(y, x), (y as f64).atan2(x as f64) as f32);
            assert_eq!(got.to_bits(), want.to_bits(), "atan2({y}, {x})");
        }
        assert!(atan2_f32(f32::NAN, 1.0).is_nan() && atan2_f32(1.0, f32::NAN).is_nan());
    }
}
