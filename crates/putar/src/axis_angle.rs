//! Axis–angle and rotation-vector forms: q = cos(θ/2) + sin(θ/2) û (section II.C).

use crate::{Error, Quaternion, Real, Vector3};

/// atan2(n, w) for n > 0 and w ≥ 0 (or NaN): the half angle of a quaternion with w ≥ 0.
/// f32 uses its own first-quadrant atan2 (`simd::atan2_first_quadrant_f32`). f64 takes the
/// library's atan of the smaller over the larger (π/2 − atan of w/n when w < n, selected
/// without a branch: it is a coin flip), which is
/// about twice as fast here as the library's full four-quadrant atan2; the angle measured
/// within 1 ulp of 2·atan2 over 3M random, tiny and near-π rotations. NaN in w gives NaN
/// (the ratio is then n/NaN).
#[inline(always)]
fn half_angle<T: Real>(n: T, w: T) -> T {
    if core::mem::size_of::<T>() == 4 {
        return T::from_f64(
            crate::simd::atan2_first_quadrant_f32(n.to_f64() as f32, w.to_f64() as f32) as f64
        );
    }
    let t = w.select_lt(n, w, n) / w.select_lt(n, n, w);
    let a = t.atan();
    w.select_lt(n, T::FRAC_PI_2 - a, a)
}

/// The rare inputs of [`Quaternion::to_axis_angle`] (|v|² outside the safe range: tiny, huge,
/// zero or non-finite quaternions): axis and angle do not depend on the norm, so the largest
/// component is scaled to 1 and all digits are kept. Components in, axis and angle out as one
/// array: a quaternion argument travels through memory, and a `(Vector3, T)` result was
/// written straight into the caller's, so the hot path stored its result there field by field
/// and the caller's wider copy of it missed store forwarding on every call.
#[cold]
#[inline(never)]
fn to_axis_angle_rescaled<T: Real>(x: T, y: T, z: T, w: T) -> [T; 4] {
    // The angle of −q is that of q: take the w ≥ 0 representative.
    let q = Quaternion::from_xyzw(x, y, z, w) * w.select_lt(T::ZERO, T::NEG_ONE, T::ONE);
    let m = q.max_abs();
    let q = if m > T::ZERO && m.is_finite() { q / m } else { q };
    let v = q.xyz();
    let n = v.length_scaled();
    if n == T::ZERO {
        return [T::ONE, T::ZERO, T::ZERO, T::ZERO];
    }
    let angle = T::TWO * n.atan2(q.w);
    let a = v / n;
    [a.x, a.y, a.z, angle]
}

/// (sin(angle/2), cos(angle/2)) for the axis rotations. f32: in f64 from `simd::trig` (no
/// library call; the scaled form gives 2·sin and 2·cos, halved exactly here, so the bits are
/// the reference's), rounded to f32 within 1 ulp of the library's (equal but for rare ties)
/// wherever the value is above 1e-6, within 5e-15 absolute below. f64, and f32 angles beyond
/// the polynomial's range, NaN or ±∞: the library's `sin_cos`.
#[inline(always)]
fn half_sin_cos<T: Real>(angle: T) -> (T, T) {
    if core::mem::size_of::<T>() == 4 {
        use crate::simd::trig::{half_sin_cos1_scaled, LIMIT, SMALL};
        let a = angle.to_f64();
        let scaled = if a.abs() <= 2.0 * SMALL {
            Some(half_sin_cos1_scaled::<false, false>(a))
        } else if a.abs() <= 2.0 * LIMIT {
            Some(half_sin_cos1_scaled::<true, false>(a))
        } else {
            None
        };
        if let Some((s2, c2)) = scaled {
            return (T::from_f64(0.5 * s2), T::from_f64(0.5 * c2));
        }
    }
    (angle * T::HALF).sin_cos()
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
        // product instead of rounding the sine first; angles within ±π without the reduction
        // (same bits, a shorter chain). (|angle| ≤ 2·LIMIT is false for NaN, ±∞.)
        // The usual range is tested first: one comparison on its path.
        if core::mem::size_of::<T>() == 4 {
            use crate::simd::trig::{axis_angle_f32, axis_angle_f32_small, LIMIT, SMALL_ANGLE_F32};
            let (a, t) = ([axis.x.to_f32(), axis.y.to_f32(), axis.z.to_f32()], angle.to_f32());
            // 0 < |t| ≤ SMALL_ANGLE_F32 as one unsigned comparison of the bits (0 wraps to the
            // top, NaN is above).
            let q = if (t.to_bits() & 0x7fff_ffff).wrapping_sub(1) < SMALL_ANGLE_F32.to_bits() {
                Some(axis_angle_f32_small(a, t))
            } else if t.abs() <= 2.0 * LIMIT as f32 {
                Some(axis_angle_f32(a, t))
            } else {
                None
            };
            if let Some(q) = q {
                return Self::from_array(q.map(|v| T::from_f64(v as f64)));
            }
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
        let v = self.xyz();
        let n2 = v.length_squared();
        if n2 > T::TINY_SQUARED && n2 < T::HUGE_SQUARED {
            let n = n2.sqrt();
            // The angle of −q is that of q: for w < 0 take (−v, −w), i.e. the axis scaled by
            // −1/n and the angle of |w| (the sign of w is a coin flip for random input: a
            // select, not a branch).
            let inv = T::ONE / n;
            let s = self.w.select_lt(T::ZERO, -inv, inv);
            return (v * s, T::TWO * half_angle(n, self.w.abs()));
        }
        let [x, y, z, angle] = to_axis_angle_rescaled(self.x, self.y, self.z, self.w);
        (Vector3::new(x, y, z), angle)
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

#[cfg(test)]
mod tests {
    use crate::simd::trig::sin_cos_ref;
    use crate::test_util::xorshift;
    use crate::{DQuat, DVec3, Quat, Vec3};

    /// Unit f32 axes and angles in every range the f32 path treats differently: within ±π (no
    /// reduction), beyond (reduction, up to 2·LIMIT), the edges of the reduction-free range,
    /// f32's `PI` (just beyond it), signed zeros and tiny angles.
    fn cases(seed: u64, n: usize) -> Vec<(Vec3, f32)> {
        let mut st = seed;
        let mut u = move || (xorshift(&mut st) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
        let edges = crate::test_util::F32_TRIG_EDGES;
        (0..n)
            .map(|i| {
                let axis = DVec3::new(u(), u(), u()).normalize().cast::<f32>();
                let angle = match i % 5 {
                    0 | 1 => (u() * core::f64::consts::PI) as f32,
                    2 => (u() * 10.0) as f32,
                    3 => (u() * 2.0e5) as f32,
                    _ => edges[i / 5 % edges.len()],
                };
                (axis, angle)
            })
            .collect()
    }

    /// The f32 path equals its definition bit for bit: the reference sine and cosine of the
    /// half angle in f64, times the axis in f64, one rounding per component.
    #[test]
    fn f32_from_axis_angle_matches_f64_reference_bitwise() {
        for (axis, angle) in cases(0x5851_f42d_4c95_7f2d, 200_000) {
            let (s, c) = sin_cos_ref(angle as f64 * 0.5);
            let a = axis.cast::<f64>();
            let want = [a.x * s, a.y * s, a.z * s, c].map(|v| v as f32);
            let got = Quat::from_axis_angle(axis, angle).to_array();
            assert_eq!(got.map(f32::to_bits), want.map(f32::to_bits), "{axis:?} {angle:e}");
        }
    }

    /// The f32 kernel at the edges of its inputs, bit for bit: subnormal, tiny and signed-zero
    /// angles (the sine keeps the sign of −0), the ends of the reduction-free range and of the
    /// polynomial's (2·LIMIT is the last angle on the kernel; the next f32 and NaN, ±∞ go to
    /// the library), and axes with subnormal, signed-zero and ±1 components.
    #[test]
    fn f32_from_axis_angle_edges_bitwise() {
        let up = |x: f32| f32::from_bits(x.to_bits() + 1);
        let down = |x: f32| f32::from_bits(x.to_bits() - 1);
        let top = crate::simd::trig::SMALL_ANGLE_F32;
        let limit = 2.0 * crate::simd::trig::LIMIT as f32;
        let mut angles =
            vec![1e-45, -1e-45, 3e-39, f32::MIN_POSITIVE, 1e-20, 0.0, -0.0, top, down(top), up(top)];
        angles.extend([
            limit,
            down(limit),
            1.0,
            2.0,
            core::f32::consts::FRAC_PI_2,
            3.0 * core::f32::consts::FRAC_PI_2,
            1000.5,
        ]);
        let angles: Vec<f32> = angles.iter().flat_map(|&a| [a, -a]).collect();
        let h = core::f32::consts::FRAC_1_SQRT_2;
        let axes = [
            Vec3::X,
            -Vec3::Y,
            Vec3::new(-0.0, 0.0, -1.0),
            Vec3::new(1.0, 1e-40, -1e-45),
            Vec3::new(h, -h, 1e-38),
            Vec3::new(0.48, -0.6, 0.64),
        ];
        for &angle in &angles {
            let (s, c) = sin_cos_ref(angle as f64 * 0.5);
            for axis in axes {
                let a = axis.cast::<f64>();
                let want = [a.x * s, a.y * s, a.z * s, c].map(|v| v as f32);
                let got = Quat::from_axis_angle(axis, angle).to_array();
                assert_eq!(got.map(f32::to_bits), want.map(f32::to_bits), "{axis:?} {angle:e}");
            }
        }
        // The reference is not the library's sine: these go to the library.
        for angle in [up(limit), -up(limit), 1e30, f32::INFINITY, f32::NEG_INFINITY] {
            let axis = Vec3::new(0.48, -0.6, 0.64);
            let (s, c) = (angle * 0.5).sin_cos();
            let want = [axis.x * s, axis.y * s, axis.z * s, c].map(f32::to_bits);
            assert_eq!(Quat::from_axis_angle(axis, angle).to_array().map(f32::to_bits), want, "{angle:e}");
        }
        assert!(Quat::from_axis_angle(Vec3::Z, f32::NAN).to_array().iter().all(|v| v.is_nan()));
        // −0: the sine is −0, so every axis product is −0 (+0·−0 too), the cosine 1.
        let nz = (-0.0f32).to_bits();
        let q = Quat::from_axis_angle(Vec3::X, -0.0);
        assert_eq!(q.to_array().map(f32::to_bits), [nz, nz, nz, 1.0f32.to_bits()]);
    }

    /// The f32 axis rotations are the reference sine and cosine of the half angle rounded
    /// once, bit for bit, across the reduction-free range, beyond it and at its edges; angles
    /// beyond the polynomial's range, NaN and ±∞ go to the library.
    #[test]
    fn f32_axis_rotations_match_reference_bitwise() {
        for (_, angle) in cases(0x3c6e_f372_fe94_f82b, 200_000) {
            let (s, c) = sin_cos_ref(angle as f64 * 0.5);
            let want = [s as f32, c as f32].map(f32::to_bits);
            let x = Quat::from_rotation_x(angle);
            let y = Quat::from_rotation_y(angle);
            let z = Quat::from_rotation_z(angle);
            for (got, what) in [([x.x, x.w], "x"), ([y.y, y.w], "y"), ([z.z, z.w], "z")] {
                assert_eq!(got.map(f32::to_bits), want, "from_rotation_{what}({angle:e})");
            }
        }
        for angle in [3.0e5f32, -1.0e30, f32::INFINITY] {
            let (s, c) = (angle * 0.5).sin_cos();
            assert_eq!(
                Quat::from_rotation_x(angle).to_array().map(f32::to_bits),
                [s, 0.0, 0.0, c].map(f32::to_bits)
            );
        }
        assert!(Quat::from_rotation_z(f32::NAN).w.is_nan());
    }

    /// Against the f64 rotation of the same f32 inputs: the error stays at the f32 rounding
    /// of the result, max measured 9.9e-8 rad here over 200,000 (docs/accuracy.md: 9.8e-8 over 1M random).
    #[test]
    fn f32_from_axis_angle_accuracy() {
        let mut worst = 0.0f64;
        for (axis, angle) in cases(0x1405_7b7e_f767_814f, 200_000) {
            let reference = DQuat::from_axis_angle(axis.cast::<f64>(), angle as f64);
            worst = worst.max(Quat::from_axis_angle(axis, angle).cast::<f64>().angle_between(reference));
        }
        assert!(worst <= 1.1e-7, "{worst:e}");
    }

    /// The rescaling path (|v|² outside the safe range: huge, tiny, subnormal, zero and
    /// non-finite quaternions), which takes the components as arguments and returns one array:
    /// q and −q give the same bits for w ≠ 0 (the w ≥ 0 representative is taken inside), the result is
    /// the definition (that representative divided by its largest component, axis v/|v|, angle
    /// 2·atan2(|v|, w)) component for component, the same rotation at unit norm agrees to
    /// rounding (not for subnormals, which have lost digits), and a zero vector part or a NaN
    /// gives the documented (+X, 0) or a NaN angle.
    fn rescaled_to_axis_angle<T: crate::Real>(scales: [f64; 3]) {
        use crate::{Quaternion, Vector3};
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut c = || (xorshift(&mut state) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
        let eps = T::EPSILON.to_f64();
        let definition = |q: Quaternion<T>| {
            let f = if q.w < T::ZERO { -q } else { q };
            let g = f / f.max_abs();
            let n = g.xyz().length_scaled();
            (g.xyz() / n, T::TWO * n.atan2(g.w))
        };
        let bits = |(a, t): (Vector3<T>, T)| {
            [a.x.to_f64(), a.y.to_f64(), a.z.to_f64(), t.to_f64()].map(f64::to_bits)
        };
        for i in 0..30_000 {
            let scale = scales[i % 3];
            let unit = Quaternion::<f64>::from_xyzw(c(), c(), c(), c()).normalize();
            let q = (unit * scale).cast::<T>();
            let n2 = q.xyz().length_squared();
            assert!(!(n2 > T::TINY_SQUARED && n2 < T::HUGE_SQUARED), "{q:?} is not a rescaling case");
            let got = q.to_axis_angle();
            if q.w != T::ZERO {
                // (At w = ±0, a half turn, both signs of the axis are right: no flip.)
                assert_eq!(bits(got), bits((-q).to_axis_angle()), "±{q:?}");
            }
            assert_eq!(bits(got), bits(definition(q)), "{q:?}");
            if i % 3 != 2 {
                let (axis, angle) = unit.to_axis_angle();
                assert!((got.1.to_f64() - angle).abs() <= 8.0 * eps, "{q:?}: {} vs {angle}", got.1);
                assert!(got.0.cast::<f64>().abs_diff_eq(axis, 8.0 * eps / (angle * 0.5).sin()), "{q:?}");
            }
        }
        let big = T::from_f64(scales[1]);
        assert_eq!(
            Quaternion::from_xyzw(T::ZERO, T::ZERO, T::ZERO, -big).to_axis_angle(),
            (Vector3::X, T::ZERO)
        );
        assert_eq!(
            Quaternion::<T>::from_xyzw(T::ZERO, T::ZERO, T::ZERO, T::ZERO).to_axis_angle(),
            (Vector3::X, T::ZERO)
        );
        assert!(Quaternion::from_xyzw(T::NAN, big, T::ZERO, T::ONE).to_axis_angle().1.is_nan());
    }

    #[test]
    fn to_axis_angle_rescaled_f32() {
        rescaled_to_axis_angle::<f32>([2f64.powi(-70), 2f64.powi(70), 2f64.powi(-140)]);
    }

    #[test]
    fn to_axis_angle_rescaled_f64() {
        rescaled_to_axis_angle::<f64>([2f64.powi(-600), 2f64.powi(600), 2f64.powi(-1060)]);
    }

    /// The f32 fast path (axis scaled by ±1/n, first-quadrant half angle of |w|) gives the
    /// same bits as flipping q to w ≥ 0 first and taking the full atan2: random quaternions of
    /// both signs of w, w = ±0, tiny and large vectors parts, and NaN w.
    #[test]
    fn to_axis_angle_f32_is_the_flipped_full_atan2() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || crate::test_util::xorshift(&mut state);
        let mut c = |scale: f32| ((next() >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0) * scale;
        for i in 0..300_000 {
            let s = [1.0, 1e-12, 1e12][i % 3];
            let w = match i % 50 {
                0 => 0.0,
                1 => -0.0,
                2 => f32::NAN,
                _ => c(1.0),
            };
            let q = Quat::from_xyzw(c(s), c(s), c(s), w);
            let (axis, angle) = q.to_axis_angle();
            let f = if q.w < 0.0 { -q } else { q };
            let v = Vec3::new(f.x, f.y, f.z);
            let n = v.length();
            let (want_axis, want_angle) = (v * (1.0 / n), 2.0 * crate::simd::atan2_f32(n, f.w));
            let bits = |a: Vec3| [a.x.to_bits(), a.y.to_bits(), a.z.to_bits()];
            assert_eq!(bits(axis), bits(want_axis), "{q:?}");
            assert!(
                angle.to_bits() == want_angle.to_bits() || (angle.is_nan() && want_angle.is_nan()),
                "{q:?}: {angle} vs {want_angle}"
            );
        }
    }
}
