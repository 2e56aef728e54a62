//! Euler angles in all 24 conventions: the 12 axis sequences (6 Tait–Bryan such as XYZ, 6
//! proper such as ZXZ), each intrinsic (rotating axes) or extrinsic (fixed axes).
//!
//! Naming follows scipy: `"XYZ"` (upper case) is intrinsic — rotate about X, then about the new
//! Y, then about the newer Z, so q = q_x(a) q_y(b) q_z(c); `"xyz"` (lower case) is extrinsic —
//! rotate about the fixed x first, then the fixed y, then the fixed z, so q = q_z(c) q_y(b) q_x(a).
//! Angles are in radians and always listed in the order of the sequence's letters.
//!
//! Quaternion → angles works straight from the quaternion with the method of Bernardes &
//! Viollet (2022, "Quaternion to Euler angles conversion: a direct, general and
//! computationally efficient method"), the one scipy uses: a Tait–Bryan sequence i-j-k is
//! turned into the proper sequence i-j-i by a constant 90° right factor about j, and the proper
//! angles are read off with three `atan2`s, no `asin`/`acos` and no matrix.

use crate::{Error, Quaternion, Real};
use alloc::format;
use core::fmt;
use core::str::FromStr;

/// A coordinate axis of an Euler sequence.
///
/// ```
/// use putar::{Axis, EulerSeq};
/// assert_eq!(EulerSeq::ZXY.axes(), [Axis::Z, Axis::X, Axis::Y]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// 0 for X, 1 for Y, 2 for Z.
    ///
    /// ```
    /// assert_eq!(putar::Axis::Z.index(), 2);
    /// ```
    #[inline]
    pub const fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// The axis with index 0, 1 or 2 (`None` otherwise).
    ///
    /// ```
    /// assert_eq!(putar::Axis::from_index(1), Some(putar::Axis::Y));
    /// assert_eq!(putar::Axis::from_index(3), None);
    /// ```
    #[inline]
    pub const fn from_index(i: usize) -> Option<Self> {
        match i {
            0 => Some(Axis::X),
            1 => Some(Axis::Y),
            2 => Some(Axis::Z),
            _ => None,
        }
    }

    const fn letter(self, upper: bool) -> char {
        match (self, upper) {
            (Axis::X, true) => 'X',
            (Axis::Y, true) => 'Y',
            (Axis::Z, true) => 'Z',
            (Axis::X, false) => 'x',
            (Axis::Y, false) => 'y',
            (Axis::Z, false) => 'z',
        }
    }
}

/// One of the 24 Euler-angle conventions: three axes (no axis repeated in adjacent positions)
/// and whether they rotate with the body (intrinsic) or stay fixed (extrinsic).
///
/// Parse scipy-style strings with [`str::parse`]: `"XYZ"` is intrinsic, `"xyz"` extrinsic.
/// Intrinsic `ABC` with angles (a, b, c) is the same rotation as extrinsic `cba` with angles
/// (c, b, a) (see [`EulerSeq::reversed`]).
///
/// ```
/// use putar::{DQuat, EulerSeq};
/// let seq: EulerSeq = "ZXY".parse().unwrap();
/// assert_eq!(seq, EulerSeq::ZXY);
/// assert!(seq.is_intrinsic() && !seq.is_proper());
/// let q = DQuat::from_euler(seq, [0.1, 0.2, 0.3]);
/// let (angles, gimbal_lock) = q.to_euler(seq);
/// assert!(!gimbal_lock && (angles[2] - 0.3).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerSeq {
    axes: [Axis; 3],
    intrinsic: bool,
}

macro_rules! seq_consts {
    ($($name:ident = $a:ident $b:ident $c:ident, $intr:expr, $doc:expr;)*) => {
        impl EulerSeq {
            $(
                #[doc = $doc]
                pub const $name: EulerSeq = EulerSeq { axes: [Axis::$a, Axis::$b, Axis::$c], intrinsic: $intr };
            )*
            /// All 24 conventions: the 12 intrinsic ones, then the 12 extrinsic ones.
            ///
            /// ```
            /// assert_eq!(putar::EulerSeq::ALL.len(), 24);
            /// ```
            pub const ALL: [EulerSeq; 24] = [$(EulerSeq::$name),*];
        }
    };
}

seq_consts! {
    XYZ = X Y Z, true, "Intrinsic X-Y-Z (scipy `\"XYZ\"`, three.js's default order): q = q_x q_y q_z.";
    XZY = X Z Y, true, "Intrinsic X-Z-Y (scipy `\"XZY\"`).";
    YXZ = Y X Z, true, "Intrinsic Y-X-Z (scipy `\"YXZ\"`; Unity's and Godot's order).";
    YZX = Y Z X, true, "Intrinsic Y-Z-X (scipy `\"YZX\"`).";
    ZXY = Z X Y, true, "Intrinsic Z-X-Y (scipy `\"ZXY\"`).";
    ZYX = Z Y X, true, "Intrinsic Z-Y-X (scipy `\"ZYX\"`; yaw, pitch, roll for Z-up frames).";
    XYX = X Y X, true, "Intrinsic proper X-Y-X (scipy `\"XYX\"`).";
    XZX = X Z X, true, "Intrinsic proper X-Z-X (scipy `\"XZX\"`).";
    YXY = Y X Y, true, "Intrinsic proper Y-X-Y (scipy `\"YXY\"`).";
    YZY = Y Z Y, true, "Intrinsic proper Y-Z-Y (scipy `\"YZY\"`).";
    ZXZ = Z X Z, true, "Intrinsic proper Z-X-Z (scipy `\"ZXZ\"`).";
    ZYZ = Z Y Z, true, "Intrinsic proper Z-Y-Z (scipy `\"ZYZ\"`).";
    XYZ_EXTRINSIC = X Y Z, false, "Extrinsic x-y-z (scipy `\"xyz\"`, Blender's `XYZ` mode): q = q_z q_y q_x.";
    XZY_EXTRINSIC = X Z Y, false, "Extrinsic x-z-y (scipy `\"xzy\"`).";
    YXZ_EXTRINSIC = Y X Z, false, "Extrinsic y-x-z (scipy `\"yxz\"`).";
    YZX_EXTRINSIC = Y Z X, false, "Extrinsic y-z-x (scipy `\"yzx\"`).";
    ZXY_EXTRINSIC = Z X Y, false, "Extrinsic z-x-y (scipy `\"zxy\"`; Unity's `Euler` applies z, then x, then y).";
    ZYX_EXTRINSIC = Z Y X, false, "Extrinsic z-y-x (scipy `\"zyx\"`).";
    XYX_EXTRINSIC = X Y X, false, "Extrinsic proper x-y-x (scipy `\"xyx\"`).";
    XZX_EXTRINSIC = X Z X, false, "Extrinsic proper x-z-x (scipy `\"xzx\"`).";
    YXY_EXTRINSIC = Y X Y, false, "Extrinsic proper y-x-y (scipy `\"yxy\"`).";
    YZY_EXTRINSIC = Y Z Y, false, "Extrinsic proper y-z-y (scipy `\"yzy\"`).";
    ZXZ_EXTRINSIC = Z X Z, false, "Extrinsic proper z-x-z (scipy `\"zxz\"`).";
    ZYZ_EXTRINSIC = Z Y Z, false, "Extrinsic proper z-y-z (scipy `\"zyz\"`).";
}

impl EulerSeq {
    /// Builds a sequence, rejecting an axis repeated in adjacent positions.
    ///
    /// ```
    /// use putar::{Axis, EulerSeq};
    /// assert_eq!(EulerSeq::try_new([Axis::Z, Axis::X, Axis::Z], false).unwrap(), EulerSeq::ZXZ_EXTRINSIC);
    /// assert!(EulerSeq::try_new([Axis::X, Axis::X, Axis::Y], true).is_err());
    /// ```
    pub fn try_new(axes: [Axis; 3], intrinsic: bool) -> Result<Self, Error> {
        let seq = EulerSeq { axes, intrinsic };
        for p in 0..2 {
            if axes[p] == axes[p + 1] {
                return Err(Error::Parse {
                    what: "Euler sequence",
                    reason: format!(
                        "\"{seq}\" repeats axis {} in adjacent positions {} and {}; consecutive rotations must be about different axes",
                        axes[p].letter(true),
                        p + 1,
                        p + 2
                    ),
                });
            }
        }
        Ok(seq)
    }

    /// The three axes in the order of the angles.
    ///
    /// ```
    /// use putar::{Axis, EulerSeq};
    /// assert_eq!(EulerSeq::XYZ_EXTRINSIC.axes(), [Axis::X, Axis::Y, Axis::Z]);
    /// ```
    #[inline]
    pub const fn axes(self) -> [Axis; 3] {
        self.axes
    }

    /// True for intrinsic (rotating-axes, upper-case) sequences.
    ///
    /// ```
    /// assert!(putar::EulerSeq::XYZ.is_intrinsic());
    /// ```
    #[inline]
    pub const fn is_intrinsic(self) -> bool {
        self.intrinsic
    }

    /// True for extrinsic (fixed-axes, lower-case) sequences.
    ///
    /// ```
    /// assert!(putar::EulerSeq::XYZ_EXTRINSIC.is_extrinsic());
    /// ```
    #[inline]
    pub const fn is_extrinsic(self) -> bool {
        !self.intrinsic
    }

    /// True for proper Euler sequences (first axis = third axis, like ZXZ); false for
    /// Tait–Bryan sequences (three different axes, like XYZ).
    ///
    /// ```
    /// assert!(putar::EulerSeq::ZXZ.is_proper());
    /// assert!(!putar::EulerSeq::ZXY.is_proper());
    /// ```
    #[inline]
    pub fn is_proper(self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The equivalent sequence of the other kind: intrinsic `ABC` with angles (a, b, c) is
    /// extrinsic `cba` with angles (c, b, a), and vice versa.
    ///
    /// ```
    /// use putar::{DQuat, EulerSeq};
    /// assert_eq!(EulerSeq::YXZ.reversed(), EulerSeq::ZXY_EXTRINSIC);
    /// let a = DQuat::from_euler(EulerSeq::YXZ, [0.1, 0.2, 0.3]);
    /// let b = DQuat::from_euler(EulerSeq::ZXY_EXTRINSIC, [0.3, 0.2, 0.1]);
    /// assert!(a.abs_diff_eq(b, 1e-15));
    /// ```
    #[inline]
    pub const fn reversed(self) -> Self {
        EulerSeq { axes: [self.axes[2], self.axes[1], self.axes[0]], intrinsic: !self.intrinsic }
    }

    /// The rotation threshold (radians) below which the middle angle counts as gimbal lock:
    /// 1e-7 for f64 (scipy's value) and 1e-6 for f32.
    ///
    /// ```
    /// assert_eq!(putar::EulerSeq::gimbal_threshold::<f64>(), 1e-7);
    /// ```
    #[inline]
    pub fn gimbal_threshold<T: Real>() -> T {
        if core::mem::size_of::<T>() == 4 {
            T::from_f64(1e-6)
        } else {
            T::from_f64(1e-7)
        }
    }
}

impl fmt::Display for EulerSeq {
    /// The scipy-style string: upper case for intrinsic, lower case for extrinsic.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for a in self.axes {
            write!(f, "{}", a.letter(self.intrinsic))?;
        }
        Ok(())
    }
}

impl FromStr for EulerSeq {
    type Err = Error;

    /// Parses `"XYZ"`-style (intrinsic) and `"xyz"`-style (extrinsic) strings.
    ///
    /// ```
    /// use putar::EulerSeq;
    /// assert_eq!("zxz".parse::<EulerSeq>().unwrap(), EulerSeq::ZXZ_EXTRINSIC);
    /// let err = "XyZ".parse::<EulerSeq>().unwrap_err();
    /// assert!(err.to_string().contains("mixes"));
    /// ```
    fn from_str(s: &str) -> Result<Self, Error> {
        let err = |reason: alloc::string::String| Error::Parse { what: "Euler sequence", reason };
        let n = s.chars().count();
        if n != 3 {
            return Err(err(format!(
                "\"{s}\" has {n} characters; expected exactly 3 axis letters such as \"XYZ\" (intrinsic) or \"xyz\" (extrinsic)"
            )));
        }
        let mut axes = [Axis::X; 3];
        let (mut upper, mut lower) = (false, false);
        for (slot, c) in axes.iter_mut().zip(s.chars()) {
            *slot = match c {
                'x' | 'X' => Axis::X,
                'y' | 'Y' => Axis::Y,
                'z' | 'Z' => Axis::Z,
                other => {
                    return Err(err(format!(
                        "\"{s}\" contains '{other}'; only the axis letters x, y, z (or X, Y, Z) are allowed"
                    )))
                }
            };
            if c.is_ascii_uppercase() {
                upper = true;
            } else {
                lower = true;
            }
        }
        if upper && lower {
            return Err(err(format!(
                "\"{s}\" mixes upper case (intrinsic) and lower case (extrinsic) letters; use all upper or all lower case"
            )));
        }
        EulerSeq::try_new(axes, upper)
    }
}

/// Levi-Civita symbol of three distinct axis indices: +1 for cyclic (x→y→z) order, −1 otherwise.
#[inline(always)]
fn parity(i: usize, j: usize) -> bool {
    // (i, j) = (0,1), (1,2), (2,0) are the cyclic pairs.
    j == if i == 2 { 0 } else { i + 1 }
}

#[inline(always)]
fn wrap_pi<T: Real>(a: T) -> T {
    if a > T::PI {
        a - T::TWO * T::PI
    } else if a < -T::PI {
        a + T::TWO * T::PI
    } else {
        a
    }
}

impl<T: Real> Quaternion<T> {
    /// The rotation given by Euler angles (radians) in the convention `seq`; `angles` are in
    /// the order of the sequence's letters. Intrinsic `"XYZ"` gives q_x(a) q_y(b) q_z(c);
    /// extrinsic `"xyz"` gives q_z(c) q_y(b) q_x(a). The result is unit for finite input.
    ///
    /// ```
    /// use putar::{DQuat, EulerSeq};
    /// let q = DQuat::from_euler(EulerSeq::XYZ, [0.3, -0.2, 1.1]);
    /// let expected = DQuat::from_rotation_x(0.3) * DQuat::from_rotation_y(-0.2) * DQuat::from_rotation_z(1.1);
    /// assert!(q.abs_diff_eq(expected, 1e-15));
    /// ```
    #[inline]
    pub fn from_euler(seq: EulerSeq, angles: [T; 3]) -> Self {
        // Factors left to right: intrinsic a b c; extrinsic c b a.
        let (f0, f1, f2) = if seq.intrinsic {
            ((seq.axes[0], angles[0]), (seq.axes[1], angles[1]), (seq.axes[2], angles[2]))
        } else {
            ((seq.axes[2], angles[2]), (seq.axes[1], angles[1]), (seq.axes[0], angles[0]))
        };
        let axes = (f0.0, f1.0, f2.0);
        if core::mem::size_of::<T>() == 4 {
            // f32: the three half-angle sines and cosines in f64 (`simd::trig`: two lanes and
            // one, no library call; the library's f64 ones beyond its range, for NaN and ±∞),
            // the product in f64, one rounding per component. The trig forms take the whole
            // angles and return 2·sin, 2·cos for the first two factors and sin/4, cos/4 for the
            // third: exact power-of-two scalings that cancel in the product, so the halving is
            // off the dependency chain and the bits are those of the unscaled values.
            use crate::simd::trig::{half_sin_cos1_scaled, half_sin_cos2_x2, LIMIT, SMALL};
            let a = [f0.1.to_f64(), f1.1.to_f64(), f2.1.to_f64()];
            let (small, limit) = (2.0 * SMALL, 2.0 * LIMIT);
            // `&`, not `&&`: one test of three compares (false for NaN and ±∞). Angles within
            // ±π, the usual range, skip the reduction (same bits, a shorter dependency chain);
            // the branch goes the same way for a caller's angles most of the time.
            let hs = if (a[0].abs() <= small) & (a[1].abs() <= small) & (a[2].abs() <= small) {
                let (s, c) = half_sin_cos2_x2::<false>([a[0], a[1]]);
                [(s[0], c[0]), (s[1], c[1]), half_sin_cos1_scaled::<false, true>(a[2])]
            } else if (a[0].abs() <= limit) & (a[1].abs() <= limit) & (a[2].abs() <= limit) {
                let (s, c) = half_sin_cos2_x2::<true>([a[0], a[1]]);
                [(s[0], c[0]), (s[1], c[1]), half_sin_cos1_scaled::<true, true>(a[2])]
            } else {
                a.map(|v| Real::sin_cos(v * 0.5))
            };
            let q = compose_axes::<f64>(axes, hs);
            return Self::from_xyzw(T::from_f64(q.x), T::from_f64(q.y), T::from_f64(q.z), T::from_f64(q.w));
        }
        // f64: the half-angle sines and cosines from `simd::trig64` (within 1 ulp of the exact
        // values; two lanes and one, no library call; the library's beyond its range, for NaN
        // and ±∞), then the product.
        let h = [f0.1.to_f64() * 0.5, f1.1.to_f64() * 0.5, f2.1.to_f64() * 0.5];
        use crate::simd::trig64::{sin_cos, sin_cos1, sin_cos2, LIMIT};
        // `&`, not `&&`: one test of three compares (false for NaN and ±∞).
        let hs = if (h[0].abs() <= LIMIT) & (h[1].abs() <= LIMIT) & (h[2].abs() <= LIMIT) {
            let (s, c) = sin_cos2([h[0], h[1]]);
            let (s2, c2) = sin_cos1(h[2]);
            [(s[0], c[0]), (s[1], c[1]), (s2, c2)]
        } else {
            h.map(sin_cos)
        };
        let q = compose_axes::<f64>(axes, hs);
        Self::from_xyzw(T::from_f64(q.x), T::from_f64(q.y), T::from_f64(q.z), T::from_f64(q.w))
    }

    /// Euler angles (radians) of the rotation in the convention `seq`, in the order of the
    /// sequence's letters, with `true` when gimbal lock was met.
    ///
    /// Ranges are scipy's: first and third angle in [−π, π]; the middle one in [−π/2, π/2]
    /// for Tait–Bryan and [0, π] for proper sequences. At gimbal lock (middle angle within
    /// [`EulerSeq::gimbal_threshold`] of ±π/2, resp. 0 or π) only the sum or difference of
    /// the outer angles is defined: the third angle is set to 0 and the first carries the whole
    /// rotation, as scipy does. The rotation is always reproduced by
    /// [`Quaternion::from_euler`]. `self` need not be unit: any non-zero finite scale works
    /// (huge and tiny ones are rescaled first); zero, NaN or infinite components give NaN.
    ///
    /// Computed straight from the quaternion with Bernardes & Viollet's method (three `atan2`,
    /// two `sqrt`): accurate in every range, including the middle angle near ±π/2. The `atan2`
    /// are the crate's own polynomial ones where it has them (f32; f64 on x86-64 away from
    /// gimbal lock, within 1.5 ulp of π of libm's in `tests/euler.rs`), libm's otherwise.
    ///
    /// ```
    /// use putar::{DQuat, EulerSeq};
    /// let q = DQuat::from_euler(EulerSeq::ZXZ, [0.4, 1.2, -2.0]);
    /// let (a, lock) = q.to_euler(EulerSeq::ZXZ);
    /// assert!(!lock);
    /// assert!((a[0] - 0.4).abs() < 1e-15 && (a[1] - 1.2).abs() < 1e-15 && (a[2] + 2.0).abs() < 1e-15);
    /// // Gimbal lock: pitch +90° in YXZ; the third angle becomes 0, the rotation is kept.
    /// let locked = DQuat::from_euler(EulerSeq::YXZ, [0.3, std::f64::consts::FRAC_PI_2, 0.5]);
    /// let (b, lock) = locked.to_euler(EulerSeq::YXZ);
    /// assert!(lock && b[2] == 0.0);
    /// assert!(DQuat::from_euler(EulerSeq::YXZ, b).rotation_eq(locked, 1e-12));
    /// ```
    #[inline]
    pub fn to_euler(self, seq: EulerSeq) -> ([T; 3], bool) {
        // Extrinsic a-b-c is intrinsic c-b-a with the angles reversed.
        let (i, j, k) = if seq.intrinsic {
            (seq.axes[0], seq.axes[1], seq.axes[2])
        } else {
            (seq.axes[2], seq.axes[1], seq.axes[0])
        };
        macro_rules! dispatch {
            ($($a:ident $b:ident $c:ident => $i:literal $j:literal $k:literal),*) => {
                match (i, j, k) {
                    $((Axis::$a, Axis::$b, Axis::$c) => decompose::<T, $i, $j, $k>(self, seq.intrinsic),)*
                    // Unreachable: an EulerSeq never repeats adjacent axes.
                    _ => ([T::NAN; 3], false),
                }
            };
        }
        dispatch!(
            X Y Z => 0 1 2, X Z Y => 0 2 1, Y X Z => 1 0 2, Y Z X => 1 2 0, Z X Y => 2 0 1, Z Y X => 2 1 0,
            X Y X => 0 1 0, X Z X => 0 2 0, Y X Y => 1 0 1, Y Z Y => 1 2 1, Z X Z => 2 0 2, Z Y Z => 2 1 2
        )
    }
}

/// [`compose`] for the axes of the factors, left to right.
#[inline(always)]
fn compose_axes<T: Real>(axes: (Axis, Axis, Axis), h: [(T, T); 3]) -> Quaternion<T> {
    macro_rules! dispatch {
        ($($a:ident $b:ident $c:ident => $u:literal $v:literal $t:literal),*) => {
            match axes {
                $((Axis::$a, Axis::$b, Axis::$c) => compose::<T, $u, $v, $t>(h),)*
                // Unreachable: an EulerSeq never repeats adjacent axes.
                _ => Quaternion::NAN,
            }
        };
    }
    dispatch!(
        X Y Z => 0 1 2, X Z Y => 0 2 1, Y X Z => 1 0 2, Y Z X => 1 2 0, Z X Y => 2 0 1, Z Y X => 2 1 0,
        X Y X => 0 1 0, X Z X => 0 2 0, Y X Y => 1 0 1, Y Z Y => 1 2 1, Z X Z => 2 0 2, Z Y Z => 2 1 2
    )
}

/// q_u(α) q_v(β) q_t(γ) from the half-angle sines and cosines, for constant axis indices (so
/// the indexing below compiles to straight-line code).
#[inline(always)]
fn compose<T: Real, const U: usize, const V: usize, const W: usize>(h: [(T, T); 3]) -> Quaternion<T> {
    let [(s1, c1), (s2, c2), (s3, c3)] = h;
    let k = 3 - U - V;
    // (c1 + s1 e_u)(c2 + s2 e_v) with u ≠ v: e_u × e_v = ±e_k.
    let mut p = [T::ZERO; 3];
    p[U] = s1 * c2;
    p[V] = c1 * s2;
    p[k] = if parity(U, V) { s1 * s2 } else { -(s1 * s2) };
    let pw = c1 * c2;
    // Times (c3 + s3 e_t): w = pw c3 − s3 p_t; v = c3 p + s3 pw e_t + s3 (p × e_t).
    let (a, b) = match W {
        0 => (1, 2),
        1 => (2, 0),
        _ => (0, 1),
    };
    // p × e_t has p_b at a and −p_a at b (t, a, b cyclic).
    let mut r = [T::ZERO; 3];
    r[W] = c3 * p[W] + s3 * pw;
    r[a] = c3 * p[a] + s3 * p[b];
    r[b] = c3 * p[b] - s3 * p[a];
    let w = pw * c3 - s3 * p[W];
    Quaternion::from_xyzw(r[0], r[1], r[2], w)
}

/// Intrinsic i-j-k angles of `q` (constant axis indices), returned in the order of the
/// sequence the caller asked for (`intrinsic`, or reversed for the extrinsic k-j-i).
#[inline(always)]
fn decompose<T: Real, const I: usize, const J: usize, const K: usize>(
    q: Quaternion<T>,
    intrinsic: bool,
) -> ([T; 3], bool) {
    #[cfg(target_arch = "x86_64")]
    if T::EPSILON.to_f64() < 1e-10 {
        // f64 (the condition is a constant): the vector path's polynomial atan2, unless the
        // quaternion is at or near gimbal lock or out of its range (then the code below).
        if let Some(a) = crate::batch::to_euler_one_f64::<I, J, K>(q.cast::<f64>(), intrinsic) {
            return (a.map(T::from_f64), false);
        }
    }
    let (i, j, k) = (I, J, K);
    let proper = i == k;
    let k3 = 3 - i - j;
    let even = parity(i, j);
    let v = [q.x, q.y, q.z];
    let (w, qi, qj) = (q.w, v[i], v[j]);
    let qk = if even { v[k3] } else { -v[k3] };
    // Proper i-j-i, q = q_i(α) q_j(β) q_i(γ), gives
    //   w = cos(β/2) cos((α+γ)/2),  q_i = cos(β/2) sin((α+γ)/2),
    //   q_j = sin(β/2) cos((α−γ)/2), ε q_k = sin(β/2) sin((α−γ)/2).
    // Tait–Bryan i-j-k: q · q_j(π/2) is proper i-j-i with angles (α, β + π/2, −ε γ).
    let (a, b, c, d) = if proper { (w, qi, qj, qk) } else { (w - qj, qi - qk, qj + w, qi + qk) };
    let nab = a * a + b * b;
    let ncd = c * c + d * d;
    let n2 = nab + ncd; // 2|q|²
    if !(n2 >= T::TINY_SQUARED && n2 <= T::HUGE_SQUARED) {
        // Unpacked here so the result is merged in registers (see `decompose_rescaled`).
        let [a0, a1, a2, lock] = decompose_rescaled::<T, I, J, K>(q.x, q.y, q.z, q.w, intrinsic);
        return ([a0, a1, a2], lock != T::ZERO);
    }
    // β = 2 atan2(|(c, d)|, |(a, b)|) ∈ [0, π]: accurate everywhere, unlike acos/asin.
    let beta = T::TWO * ncd.sqrt().atan2_fast(nab.sqrt());
    let eps = EulerSeq::gimbal_threshold::<T>();
    let lock_zero = beta <= eps;
    let lock_pi = beta >= T::PI - eps;
    let (first, third) = if !(lock_zero || lock_pi) {
        // α = hs + hd and γ' = hs − hd with hs = arg(a + ib), hd = arg(c + id): the
        // arguments of (a + ib)(c ± id), already in (−π, π].
        ((a * d + b * c).atan2_fast(a * c - b * d), (b * c - a * d).atan2_fast(a * c + b * d))
    } else {
        let half_sum = b.atan2_fast(a);
        let half_diff = d.atan2_fast(c);
        if intrinsic {
            // Output third angle (γ) is 0: α carries α ± γ.
            (wrap_pi(T::TWO * if lock_zero { half_sum } else { half_diff }), T::ZERO)
        } else {
            // Output third angle is the intrinsic first (α): γ carries it.
            (T::ZERO, wrap_pi(T::TWO * if lock_zero { half_sum } else { -half_diff }))
        }
    };
    let (middle, third) = if proper {
        (beta, third)
    } else {
        // γ = −ε γ' (ε = +1 for even i-j-k).
        (beta - T::FRAC_PI_2, if even { T::ZERO - third } else { third })
    };
    let out = if intrinsic { [first, middle, third] } else { [third, middle, first] };
    (out, lock_zero || lock_pi)
}

/// [`decompose`] for quaternions whose squared norm would overflow or underflow (and for zero,
/// NaN or infinite ones, which have no angles: NaN out). The components come as separate
/// arguments, which travel in registers: a quaternion argument is passed through memory, and
/// that copy made the hot path reload its input from the stack (a store-forwarding stall).
/// The result is the three angles and the lock flag as 0 or 1 in one array: returned as
/// `([T; 3], bool)` it was written straight into the caller's result, so the hot path stored
/// its angles there too, one by one, and a caller copying the tuple with wider loads stalled.
#[cold]
#[inline(never)]
fn decompose_rescaled<T: Real, const I: usize, const J: usize, const K: usize>(
    x: T,
    y: T,
    z: T,
    w: T,
    intrinsic: bool,
) -> [T; 4] {
    let q = Quaternion::from_xyzw(x, y, z, w);
    let m = q.max_abs();
    if !(m > T::ZERO) || !m.is_finite() || q.is_nan() {
        return [T::NAN, T::NAN, T::NAN, T::ZERO];
    }
    // Dividing by the largest component brings 2|q|² into [2, 8]: no second rescale.
    let ([a0, a1, a2], lock) = decompose::<T, I, J, K>(q / m, intrinsic);
    [a0, a1, a2, if lock { T::ONE } else { T::ZERO }]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::trig::sin_cos_ref;
    use crate::test_util::xorshift;
    use crate::{DQuat, Quat};

    /// f32 angles in every range the f32 path treats differently: within ±π (no reduction),
    /// beyond it (reduction), near 2·LIMIT, mixed triples, the edges of the reduction-free
    /// range (f32's `PI` is just beyond it), signed zeros and tiny values.
    fn angle_triples(seed: u64, n: usize) -> Vec<[f32; 3]> {
        let mut st = seed;
        let edges = crate::test_util::F32_TRIG_EDGES;
        (0..n)
            .map(|i| {
                let mut a = [0.0f32; 3];
                for (j, v) in a.iter_mut().enumerate() {
                    let u = (xorshift(&mut st) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                    *v = match (i + j) % 5 {
                        0 | 1 => (u * core::f64::consts::PI) as f32,
                        2 => (u * 10.0) as f32,
                        3 => (u * 2.0e5) as f32,
                        _ => edges[(xorshift(&mut st) % edges.len() as u64) as usize],
                    };
                }
                a
            })
            .collect()
    }

    /// The f32 path equals its definition bit for bit in every sequence: the reference sine
    /// and cosine of each half angle in f64, the f64 product, one rounding per component.
    #[test]
    fn f32_from_euler_matches_f64_reference_bitwise() {
        for (s, seq) in EulerSeq::ALL.into_iter().enumerate() {
            for a in angle_triples(0x9e37_79b9_7f4a_7c15 ^ s as u64, 20_000) {
                let (f0, f1, f2) = if seq.intrinsic { (0, 1, 2) } else { (2, 1, 0) };
                let axes = (seq.axes[f0], seq.axes[f1], seq.axes[f2]);
                let h = [f0, f1, f2].map(|k| sin_cos_ref(a[k] as f64 * 0.5));
                let q = compose_axes::<f64>(axes, h).to_array().map(|v| v as f32);
                let got = Quat::from_euler(seq, a).to_array();
                assert_eq!(got.map(f32::to_bits), q.map(f32::to_bits), "{seq} {a:?}");
            }
        }
    }

    /// Against the f64 rotation of the same f32 angles: the rotation error stays at the f32
    /// rounding of the result, max measured 9.6e-8 rad here (docs/accuracy.md: 9.9e-8 over 1M)
    /// with angles in every range above.
    #[test]
    fn f32_from_euler_accuracy() {
        let mut worst = 0.0f64;
        for (s, seq) in EulerSeq::ALL.into_iter().enumerate() {
            for a in angle_triples(0x2545_f491_4f6c_dd1d ^ s as u64, 20_000) {
                let reference = DQuat::from_euler(seq, a.map(|v| v as f64));
                worst = worst.max(Quat::from_euler(seq, a).cast::<f64>().angle_between(reference));
            }
        }
        assert!(worst <= 1.1e-7, "{worst:e}");
    }

    use crate::test_util::{dd_axis_quat, dd_quat_mul, test_angles};

    /// The f64 `from_euler` (half-angle sines and cosines from `simd::trig64`) in all 24
    /// conventions against the library-sine composition it replaced and against a
    /// double-double product of the three axis rotations, over 20,000 angle triples per
    /// convention (typical, huge up to ±2e5 and adversarial angles): components within
    /// 1.5·2^-52 of the exact quaternion (measured 1.27·2^-52, the same as with the library
    /// sines: the composition's roundings dominate; mean error 0.1343·2^-52 against 0.1341)
    /// and within 2·2^-52 of the old results (measured 1·2^-52).
    #[test]
    fn f64_from_euler_against_library_sines_and_exact() {
        let eps = f64::EPSILON;
        let (mut new_err, mut old_err, mut diff) = (0.0f64, 0.0f64, 0.0f64);
        let (mut new_sum, mut old_sum, mut count) = (0.0f64, 0.0f64, 0usize);
        for (n, seq) in EulerSeq::ALL.into_iter().enumerate() {
            let a = test_angles(0x51_7cc1_b727_220a + n as u64, 60_000);
            for angles in a.chunks_exact(3) {
                let angles = [angles[0], angles[1], angles[2]];
                let q = Quaternion::<f64>::from_euler(seq, angles);
                // The factors left to right, as from_euler takes them.
                let order = if seq.intrinsic { [0, 1, 2] } else { [2, 1, 0] };
                let axes = order.map(|i| seq.axes[i]);
                let h = order.map(|i| Real::sin_cos(angles[i] * 0.5));
                let old = compose_axes::<f64>((axes[0], axes[1], axes[2]), h);
                let mut exact = dd_axis_quat(axes[0].index(), angles[order[0]]);
                for j in 1..3 {
                    exact = dd_quat_mul(exact, dd_axis_quat(axes[j].index(), angles[order[j]]));
                }
                let (qa, oa) = (q.to_array(), old.to_array());
                for k in 0..4 {
                    let ne = ((qa[k] - exact[k].0) - exact[k].1).abs() / eps;
                    let oe = ((oa[k] - exact[k].0) - exact[k].1).abs() / eps;
                    assert!(ne <= 1.5, "{seq} {angles:?}: component {k} {} is {ne}·2^-52 from exact", qa[k]);
                    assert!(
                        (qa[k] - oa[k]).abs() <= 2.0 * eps,
                        "{seq} {angles:?}: {q:?}, library sines {old:?}"
                    );
                    new_err = new_err.max(ne);
                    old_err = old_err.max(oe);
                    diff = diff.max((qa[k] - oa[k]).abs() / eps);
                    (new_sum, old_sum, count) = (new_sum + ne, old_sum + oe, count + 1);
                }
            }
        }
        let (new_mean, old_mean) = (new_sum / count as f64, old_sum / count as f64);
        std::println!(
            "error (units of 2^-52): max {new_err}, mean {new_mean}; library sines max {old_err}, mean {old_mean}; max difference {diff}"
        );
        // Measured 0.1343 against 0.1341: glibc's sines are a little closer to exact.
        assert!(new_mean <= 1.01 * old_mean, "mean error {new_mean} against the library sines' {old_mean}");
        // Beyond the kernel's range, NaN and ±∞: the library's values, bit for bit.
        for angles in [[3e6, 0.1, -0.2], [0.1, f64::INFINITY, 0.2], [f64::NAN, 0.0, 0.0], [-4e6, 5e6, 7e6]] {
            let q = Quaternion::<f64>::from_euler(EulerSeq::ZYX, angles);
            let h = angles.map(|x| crate::simd::trig64::sin_cos(x * 0.5));
            let want = compose_axes::<f64>((Axis::Z, Axis::Y, Axis::X), h);
            assert!(
                crate::test_util::same_bits(q.to_array(), want.to_array()),
                "{angles:?}: {q:?} vs {want:?}"
            );
        }
    }
}
