//! Building rotations from directions (Unity's LookRotation / FromToRotation / RotateTowards,
//! Unreal's FindBetween) and comparing rotations (Quaternion.Angle, ±q equality).

use crate::{Error, Matrix3, Quaternion, Real, Vector3};

/// a·b − c·d with one rounding instead of three (Dekker's two-product in f64), so the cross
/// product of nearly parallel vectors keeps its digits. Only the f64 obtuse from-to path needs
/// it: f32 input takes `from_to_wide`, where f64 products of f32 values are already exact.
#[inline]
fn diff_of_products<T: Real>(a: T, b: T, c: T, d: T) -> T {
    let (p1, e1) = two_product(a.to_f64(), b.to_f64());
    let (p2, e2) = two_product(c.to_f64(), d.to_f64());
    T::from_f64((p1 - p2) + (e1 - e2))
}

/// The exact product a·b as p + e (Dekker/Veltkamp splitting; no FMA needed).
#[inline]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    const SPLIT: f64 = 134_217_729.0; // 2^27 + 1
    let p = a * b;
    let split = |x: f64| {
        let t = SPLIT * x;
        let hi = t - (t - x);
        (hi, x - hi)
    };
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

/// a × b with each component correctly rounded (see [`diff_of_products`]).
#[inline]
fn accurate_cross<T: Real>(a: Vector3<T>, b: Vector3<T>) -> Vector3<T> {
    Vector3::new(
        diff_of_products(a.y, b.z, a.z, b.y),
        diff_of_products(a.z, b.x, a.x, b.z),
        diff_of_products(a.x, b.y, a.y, b.x),
    )
}

/// Multiplies by a power of two so the largest component is near 1: exact, so directions are
/// untouched, and squares can neither overflow nor underflow afterwards.
fn rescale_pow2<T: Real>(v: Vector3<T>) -> Vector3<T> {
    let m = v.max_abs().to_f64();
    if m == 0.0 || !m.is_finite() {
        return v;
    }
    let mut exp = ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let mut w = v.cast::<f64>();
    if exp == -1023 {
        // Subnormal: lift into the normal range first (exact).
        w *= 18_014_398_509_481_984.0; // 2^54
        exp = ((w.max_abs().to_bits() >> 52) & 0x7ff) as i32 - 1023;
    }
    let factor = f64::from_bits(((1023 - exp) as u64) << 52);
    (w * factor).cast::<T>()
}

/// Below this cosine (about 171.9° apart) from-to takes the careful path: the plain formulas
/// lose accuracy there in proportion to 1/sin of the angle.
pub(crate) const FROM_TO_CAREFUL_COS: f64 = -0.99;

/// Bounds of the from-to fast path on |a|² and on |b|² (f64; f32 when the generic form runs
/// in f32): each squared length normal with digits to spare, and the obtuse norm² below,
/// between 0.04 and 4 times (|a|²|b|²)², finite and normal.
pub(crate) const FROM_TO_SQ_RANGE_F64: (f64, f64) = (1e-75, 1e75);
const FROM_TO_SQ_RANGE_F32: (f64, f64) = (1e-9, 1e9);

/// f64 from-to pairs whose squared lengths agree to this relative tolerance (2^-28),
/// ||a|² − |b|²| ≤ tol·(|a|² + |b|²), take the bisector form of [`from_unit_core_ref`] with
/// l = (|a|² + |b|²)/2. With g = (|a|² − |b|²)/(|a|² + |b|²), |a||b| = l·√(1 − g²): l is high by
/// g²/2 ≤ 2^-57 relative, below f64's rounding, and everything the form relies on holds to
/// that order. Unit inputs, or two vectors scaled alike, are the common case.
pub(crate) const FROM_TO_EQUAL_LEN_F64: f64 = 1.0 / 268_435_456.0;
/// The same hand-over for f32 input (computed in f64): 2^-18, so l is high by at most 2^-37
/// relative, far below f32's rounding, while f32 vectors normalised in f32 (|a|² within a few
/// 2^-24 of 1) all qualify.
pub(crate) const FROM_TO_EQUAL_LEN_F32: f64 = 1.0 / 262_144.0;

/// The from-to fast path for f64 (and the generic fallback of [`Real::from_to_fast`]): `None`
/// for the careful path (d < −0.99 |a||b|, or |a|² or |b|² outside [`FROM_TO_SQ_RANGE_F64`],
/// which also catches zero, non-finite and subnormal-squared input). The reference for the
/// SSE2 f64 kernel in `simd.rs` (same operations in the same order).
///
/// With d = a·b, c = a×b, n = |a||b| = √(|a|²|b|²) and m = n + |d|: q ∝ (c, m) for d ≥ 0; for
/// d < 0 the same rotation scaled by m, (c·m, |c|²), whose scalar part has no cancellation
/// (Lagrange: |c|² = (n − d)(n + d)). The choice is branch-free (random pairs are obtuse half
/// the time), and the norm comes from the identity |q|² = 2·n·m·s (s = |c|² for d < 0, else 1)
/// rather than from q's components, which shortens the dependency chain (the kernel is
/// latency-bound): 2n·s and m are both one step after n. When |a| and |b| agree (see
/// [`FROM_TO_EQUAL_LEN_F64`]) the bisector form of [`from_unit_core_ref`] replaces all this:
/// one square root instead of two, no selects (a branch, predictable: inputs are normalised,
/// or not, consistently from one call to the next).
#[inline(always)]
pub(crate) fn from_to_fast_ref<T: Real>(a: [T; 3], b: [T; 3]) -> Option<[T; 4]> {
    let (lo, hi) = if core::mem::size_of::<T>() == 4 { FROM_TO_SQ_RANGE_F32 } else { FROM_TO_SQ_RANGE_F64 };
    let (lo, hi) = (T::from_f64(lo), T::from_f64(hi));
    let tol = T::from_f64(FROM_TO_EQUAL_LEN_F64);
    let dot = |x: [T; 3], y: [T; 3]| (x[0] * y[0] + x[2] * y[2]) + x[1] * y[1];
    let (aa, bb) = (dot(a, a), dot(b, b));
    let sum = aa + bb;
    if (aa - bb).abs() <= sum * tol {
        // |a|² ≈ |b|² ≈ sum/2: the range check is on the sum (inf, zero and subnormal-squared
        // sums fail it; NaN failed the comparison above).
        if !(sum > lo + lo && sum < hi + hi) {
            return None;
        }
        return from_unit_core_ref(a, b, T::HALF * sum);
    }
    if !(aa > lo && aa < hi && bb > lo && bb < hi) {
        return None;
    }
    let c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let (d, k2) = (dot(a, b), dot(c, c));
    let nn = (aa * bb).sqrt();
    if d < nn * T::from_f64(FROM_TO_CAREFUL_COS) {
        return None;
    }
    let m = nn + d.abs();
    // d ≥ 0: (c, m); d < 0: the same rotation scaled by m, (c·m, |c|²), no division.
    let (g, h, s) =
        (d.select_lt(T::ZERO, m, T::ONE), d.select_lt(T::ZERO, k2, m), d.select_lt(T::ZERO, k2, T::ONE));
    // |q|² = 2·n·m·s (|c|² + m² = 2nm; |c|²m² + |c|⁴ = 2nm|c|²).
    let inv = T::ONE / ((nn + nn) * s * m).sqrt();
    Some([c[0] * g * inv, c[1] * g * inv, c[2] * g * inv, h * inv])
}

/// The f32 from-to fast path, in f64: the reference for the SSE2 kernel in `simd.rs` (same
/// operations in the same order, so the same bits). f32 inputs make the products in the
/// cross and dot products exact, and their squares cannot overflow or underflow in f64 (so no
/// range check: zero gives NaN, like the careful path). So q = (c, |a||b| + a·b) needs no
/// cancellation guard for a·b ≥ −0.99 |a||b|: 1/(1 + cos) ≤ 100 amplifies f64 rounding to
/// 1e-14, far below f32's. Below that cosine, or for NaN, `None` (the careful path).
/// Equal lengths (see [`FROM_TO_EQUAL_LEN_F32`]) take the bisector form of
/// [`from_unit_core_ref`] instead, which needs one square root and fewer operations.
#[inline(always)]
#[cfg_attr(target_arch = "x86_64", allow(dead_code))] // x86-64 runs the SSE2 form in simd.rs
pub(crate) fn from_to_fast_f32_ref(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 4]> {
    let (a, b) = (a.map(f64::from), b.map(f64::from));
    let c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let dot = |x: [f64; 3], y: [f64; 3]| (x[0] * y[0] + x[2] * y[2]) + x[1] * y[1];
    let (aa, bb, d) = (dot(a, a), dot(b, b), dot(a, b));
    let sum = aa + bb;
    if Real::abs(aa - bb) <= sum * FROM_TO_EQUAL_LEN_F32 {
        // Zero input gives NaN here too (0/0); infinite input NaN or ±0 components.
        return from_unit_core_ref(a, b, 0.5 * sum).map(|q| q.map(|x| x as f32));
    }
    let nn = Real::sqrt(aa * bb);
    if !(d >= nn * FROM_TO_CAREFUL_COS) {
        return None;
    }
    let w = nn + d;
    // |(c, w)|² = |c|² + w² = 2·|a||b|·w (Lagrange), known without summing q's squares.
    let inv = 1.0 / Real::sqrt((nn + nn) * w);
    Some([c[0] * inv, c[1] * inv, c[2] * inv, w * inv].map(|x| x as f32))
}

/// The hot path of [`Quaternion::from_unit_vectors`]; `None` below a·b = −0.99 (about
/// 171.9° apart) or for NaN: the careful from-to path. For unit a, b the rotation is
/// (a×b, 1 + a·b) / √(2(1 + a·b)), computed from the half-way vector h = a + b as
/// q = (a×h, |h|²/2) / |h|: a×h = a×b, and |h|²/2 = (|a|² + |b|²)/2 + a·b, which for unit
/// vectors is 1 + a·b and |q|² = |h|². Each rounding of h and |h|² is relative to its result
/// and a×h has no cancellation near opposite vectors, so nothing is amplified there (unlike
/// 1 + a·b from a rounded a·b, or from a·b of inputs that are unit only to rounding: that
/// measured 3e-6 rad in f32 near a·b = −0.99). One square root, one division. f32 input is
/// computed in f64, where h and the products are exact; the result's norm is then
/// √((|a|² + |b|²)/2), within the inputs' deviation from unit length.
#[inline(always)]
#[cfg_attr(target_arch = "x86_64", allow(dead_code))] // x86-64 runs the SSE2 forms in simd.rs
pub(crate) fn from_unit_fast_ref<T: Real>(a: [T; 3], b: [T; 3]) -> Option<[T; 4]> {
    let (a, b) = (a.map(T::to_f64), b.map(T::to_f64));
    let dot = |x: [f64; 3], y: [f64; 3]| (x[0] * y[0] + x[2] * y[2]) + x[1] * y[1];
    let cross = |x: [f64; 3], y: [f64; 3]| {
        [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]
    };
    let h = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
    let hh = dot(h, h);
    if !(hh >= FROM_UNIT_CAREFUL_HH) {
        return None;
    }
    let c = cross(a, h);
    let inv = 1.0 / Real::sqrt(hh);
    Some([c[0] * inv, c[1] * inv, c[2] * inv, (0.5 * hh) * inv].map(T::from_f64))
}

/// The bisector form for |a|² ≈ |b|² ≈ l (the equal-length branch of [`from_to_fast_ref`]):
/// with h = a + b, q = (a×h, |h|²/2) / √(l·|h|²). Exact identities for |a| = |b| = √l:
/// a×h = a×b, |h|²/2 = l + a·b = |a||b| + a·b, and |q|² = |a×h|² + (a·h)² = l·|h|² (Lagrange).
/// As in [`from_unit_fast_ref`], no rounding is amplified near opposite vectors. `None` (the
/// careful path) below |h|² = 2(1 + cos)·l at the careful cosine, or for NaN. The reference
/// of the SSE2 `from_unit_core_f64` in `simd.rs`.
#[inline(always)]
fn from_unit_core_ref<T: Real>(a: [T; 3], b: [T; 3], l: T) -> Option<[T; 4]> {
    let dot = |x: [T; 3], y: [T; 3]| (x[0] * y[0] + x[2] * y[2]) + x[1] * y[1];
    let h = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
    let hh = dot(h, h);
    if !(hh >= T::from_f64(FROM_UNIT_CAREFUL_HH) * l) {
        return None;
    }
    let c = [a[1] * h[2] - a[2] * h[1], a[2] * h[0] - a[0] * h[2], a[0] * h[1] - a[1] * h[0]];
    let inv = T::ONE / (l * hh).sqrt();
    Some([c[0] * inv, c[1] * inv, c[2] * inv, (T::HALF * hh) * inv])
}

/// |a + b|² = 2(1 + a·b) at the careful threshold a·b = [`FROM_TO_CAREFUL_COS`].
pub(crate) const FROM_UNIT_CAREFUL_HH: f64 = 2.0 * (1.0 + FROM_TO_CAREFUL_COS);

/// The careful from-to, out of line. The six components travel in xmm registers (a vector
/// argument would make the inlined fast path keep a stack copy of its input). An f32
/// quaternion comes back in xmm0 and xmm1 (C ABI); an f64 one, returned by value, would
/// come back through memory the caller provides, the result's own place, so the fast path
/// stored its result there too and copied it out (two extra stores and loads per call):
/// f64 writes into a local of the caller's cold arm instead ([`from_to_careful_into`]).
#[inline(always)]
fn from_to_cold<T: Real>(from: Vector3<T>, to: Vector3<T>) -> Quaternion<T> {
    if core::mem::size_of::<T>() == 4 {
        return from_to_careful_c(from.x, from.y, from.z, to.x, to.y, to.z);
    }
    let mut q = [T::ZERO; 4];
    from_to_careful_into(&mut q, from.x, from.y, from.z, to.x, to.y, to.z);
    Quaternion::from_array(q)
}

/// The careful from-to returning in registers (for f32, see [`from_to_cold`]).
#[cold]
#[inline(never)]
extern "C" fn from_to_careful_c<T: Real>(ax: T, ay: T, az: T, bx: T, by: T, bz: T) -> Quaternion<T> {
    Quaternion::from_to_careful(Vector3::new(ax, ay, az), Vector3::new(bx, by, bz))
}

/// The careful from-to writing into `out` (for f64, see [`from_to_cold`]).
#[cold]
#[inline(never)]
fn from_to_careful_into<T: Real>(out: &mut [T; 4], ax: T, ay: T, az: T, bx: T, by: T, bz: T) {
    *out = Quaternion::from_to_careful(Vector3::new(ax, ay, az), Vector3::new(bx, by, bz)).to_array();
}

impl<T: Real> Quaternion<T> {
    /// The rotation whose matrix has the given columns: it maps +X, +Y, +Z to `x`, `y`, `z`.
    /// Precondition: the three form a right-handed orthonormal basis.
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let q = Quat::from_axes(Vec3::Y, -Vec3::X, Vec3::Z);
    /// assert!(q.abs_diff_eq(Quat::from_rotation_z(core::f32::consts::FRAC_PI_2), 1e-6));
    /// ```
    #[inline]
    pub fn from_axes(x: Vector3<T>, y: Vector3<T>, z: Vector3<T>) -> Self {
        Self::from_mat3(&Matrix3::from_cols(x, y, z))
    }

    /// The rotation that turns +Z to `forward` and +Y towards `up` (Unity's
    /// `Quaternion.LookRotation`; the same numbers in any handedness). Neither vector needs to
    /// be unit.
    ///
    /// Degenerate input does not panic: a zero `forward` gives the identity (what Unity does),
    /// and `up` parallel to `forward` gives the from-to rotation of +Z onto `forward`.
    /// [`Quaternion::try_look_rotation`] reports a zero or non-finite `forward` as an error.
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let q = Quat::look_rotation(Vec3::X, Vec3::Y);
    /// assert!((q * Vec3::Z).abs_diff_eq(Vec3::X, 1e-6));
    /// assert!((q * Vec3::Y).abs_diff_eq(Vec3::Y, 1e-6));
    /// ```
    pub fn look_rotation(forward: Vector3<T>, up: Vector3<T>) -> Self {
        match Self::try_look_rotation(forward, up) {
            Ok(q) => q,
            Err(Error::NonFinite { .. }) => Self::NAN,
            Err(_) => Self::IDENTITY,
        }
    }

    /// Checked [`Quaternion::look_rotation`]: errors for a zero or non-finite `forward` or a
    /// non-finite `up`; `up` zero or parallel to `forward` falls back to the from-to rotation
    /// of +Z onto `forward` (documented, not an error).
    ///
    /// ```
    /// use putar::{Error, Quat, Vec3};
    /// assert!(matches!(Quat::try_look_rotation(Vec3::ZERO, Vec3::Y), Err(Error::ZeroLength { .. })));
    /// let q = Quat::try_look_rotation(Vec3::Y, Vec3::Y).unwrap();
    /// assert!((q * Vec3::Z).abs_diff_eq(Vec3::Y, 1e-6));
    /// ```
    pub fn try_look_rotation(forward: Vector3<T>, up: Vector3<T>) -> Result<Self, Error> {
        if !up.is_finite() {
            return Err(Error::NonFinite { what: "up vector" });
        }
        let z = forward.try_normalize_named("forward vector")?;
        let right = up.cross(z);
        match right.try_normalize_named("up × forward") {
            Ok(x) => {
                let y = z.cross(x);
                Ok(Self::from_axes(x, y, z).normalize())
            }
            Err(_) => Ok(Self::from_to_rotation(Vector3::Z, z)),
        }
    }

    /// The shortest rotation taking the direction of `from` to the direction of `to` (Unity's
    /// `FromToRotation`, Unreal's `FindBetween`). Neither vector needs to be unit, and any
    /// finite magnitude works (huge or tiny inputs are rescaled by powers of two on a cold path).
    ///
    /// Exact for parallel vectors (identity); for exactly opposite vectors a 180° turn about
    /// `from.any_orthonormal()`. The common case is q ∝ (a×b, |a||b| + a·b): f32 input is
    /// computed in f64, where that sum loses nothing that f32 would keep; for f64 the scalar
    /// part is written as |a×b|²/(|a||b| − a·b) when a·b < 0 (no cancellation), chosen without
    /// a branch. Vectors of equal length (unit, or scaled alike: squared lengths within 2^-28
    /// relative in f64, 2^-18 in f32) take the bisector form of
    /// [`Quaternion::from_unit_vectors`] with (|a|² + |b|²)/2 for |a||b|, which is exact to
    /// below rounding there and needs one square root instead of two (a predictable branch).
    /// Vectors more than about 172° apart take a careful path: the cross product with
    /// one rounding (f32 inputs in f64; Dekker products for f64), so near-opposite vectors stay
    /// accurate (within 1e-6 rad in f32 for vectors 1e-7 rad from antiparallel).
    /// Precondition: both non-zero and finite (see [`Quaternion::try_from_to_rotation`]).
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let q = Quat::from_to_rotation(Vec3::X, Vec3::new(0.0, 2.0, 0.0));
    /// assert!((q * Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
    /// let flip = Quat::from_to_rotation(Vec3::X, -Vec3::X);
    /// assert!((flip * Vec3::X).abs_diff_eq(-Vec3::X, 1e-6));
    /// ```
    #[inline]
    pub fn from_to_rotation(from: Vector3<T>, to: Vector3<T>) -> Self {
        match T::from_to_fast(from.to_array(), to.to_array()) {
            Some(q) => Self::from_array(q),
            None => from_to_cold(from, to),
        }
    }

    /// The shortest rotation taking the unit vector `from` to the unit vector `to` (three.js's
    /// `setFromUnitVectors`; the contract of glam's `from_rotation_arc`): the fast form of
    /// [`Quaternion::from_to_rotation`] for directions that are already normalised.
    ///
    /// Precondition: both vectors unit length (checked by `debug_assert!` only). The result is
    /// then unit to within the inputs' deviation from unit length. Equal vectors give the
    /// identity; exactly opposite vectors a 180° turn about `from.any_orthonormal()`. The common
    /// case is q = (a×h, |h|²/2) / |h| with the half-way vector h = a + b, which is
    /// (a×b, 1 + a·b) / √(2(1 + a·b)) without the cancellation in 1 + a·b (one square root, one
    /// division; f32 input is computed in f64): measured within 1e-7 rad in f32 and 1e-15 in
    /// f64. Vectors more than about 172° apart take the careful path of
    /// [`Quaternion::from_to_rotation`], so near-opposite vectors keep their accuracy.
    ///
    /// ```
    /// use putar::{Quat, Vec3};
    /// let q = Quat::from_unit_vectors(Vec3::X, Vec3::Y);
    /// assert!((q * Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
    /// assert!((q.angle() - core::f32::consts::FRAC_PI_2).abs() < 1e-6);
    /// assert_eq!(Quat::from_unit_vectors(Vec3::Z, Vec3::Z), Quat::IDENTITY);
    /// let flip = Quat::from_unit_vectors(Vec3::X, -Vec3::X);
    /// assert!((flip * Vec3::X).abs_diff_eq(-Vec3::X, 1e-6));
    /// ```
    #[inline]
    pub fn from_unit_vectors(from: Vector3<T>, to: Vector3<T>) -> Self {
        debug_assert!(
            (from.is_normalized() && to.is_normalized()) || !(from.is_finite() && to.is_finite()),
            "from_unit_vectors: {from:?} or {to:?} is not unit"
        );
        match T::from_unit_fast(from.to_array(), to.to_array()) {
            Some(q) => Self::from_array(q),
            None => from_to_cold(from, to),
        }
    }

    /// The rare inputs the fast path leaves out: nearly opposite directions, magnitudes whose
    /// squares would overflow or underflow, zero or non-finite vectors.
    #[inline(always)]
    fn from_to_careful(from: Vector3<T>, to: Vector3<T>) -> Self {
        if core::mem::size_of::<T>() == 4 {
            // f32 input squared twice still fits f64's range: no rescaling needed.
            return Self::from_to_wide(from, to);
        }
        let (aa, bb) = (from.length_squared(), to.length_squared());
        let nn2 = aa * bb;
        let in_range = |x: T| x > T::TINY_SQUARED && x < T::HUGE_SQUARED;
        if !(in_range(aa) && in_range(bb) && in_range(nn2)) {
            // A squared length or their product overflows or underflows (or loses digits as
            // a subnormal; or zero/NaN input): rescale by powers of two, which leaves the
            // directions exact.
            return Self::from_to_rescaled(from, to);
        }
        Self::from_to_scaled(from, to, nn2.sqrt())
    }

    #[cold]
    fn from_to_rescaled(from: Vector3<T>, to: Vector3<T>) -> Self {
        let (from, to) = (rescale_pow2(from), rescale_pow2(to));
        Self::from_to_scaled(from, to, (from.length_squared() * to.length_squared()).sqrt())
    }

    #[inline(always)]
    fn from_to_scaled(from: Vector3<T>, to: Vector3<T>, nn: T) -> Self {
        let d = from.dot(to);
        if d >= T::ZERO {
            Self::from_scalar_vector(nn + d, from.cross(to)).normalize()
        } else {
            Self::from_to_obtuse(from, to, d, nn)
        }
    }

    /// f32: everything in f64, where the cross product of f32 inputs is exact to one rounding.
    /// Both scalar-part formulas are computed and one is selected, so random inputs cost no
    /// branch mispredictions.
    #[inline(always)]
    fn from_to_wide(from: Vector3<T>, to: Vector3<T>) -> Self {
        let (a, b) = (from.cast::<f64>(), to.cast::<f64>());
        let c = a.cross(b);
        let d = a.dot(b);
        let c2 = c.length_squared();
        let nn = (a.length_squared() * b.length_squared()).sqrt();
        // Lagrange: |a|²|b|² − (a·b)² = |a×b|², so |a||b| + a·b = |a×b|² / (|a||b| − a·b).
        let w = if d >= 0.0 { nn + d } else { c2 / (nn - d) };
        if c2 == 0.0 && d < 0.0 {
            return Self::half_turn_about_perpendicular(from);
        }
        let inv = 1.0 / (c2 + w * w).sqrt();
        Quaternion::from_scalar_vector(w * inv, c * inv).cast::<T>()
    }

    /// Exactly opposite vectors: any perpendicular axis works; this one is deterministic.
    #[cold]
    fn half_turn_about_perpendicular(from: Vector3<T>) -> Self {
        Self::pure(from.any_orthonormal())
    }

    #[inline(never)]
    fn from_to_obtuse(from: Vector3<T>, to: Vector3<T>, d: T, nn: T) -> Self {
        let c = accurate_cross(from, to);
        let c2 = c.length_squared();
        if c2 == T::ZERO {
            return Self::half_turn_about_perpendicular(from);
        }
        // Lagrange: |a|²|b|² − (a·b)² = |a×b|², so |a||b| + a·b = |a×b|² / (|a||b| − a·b).
        Self::from_scalar_vector(c2 / (nn - d), c).normalize()
    }

    /// Checked [`Quaternion::from_to_rotation`]: errors for zero or non-finite vectors. Any
    /// magnitude works (inputs are rescaled by powers of two, which is exact).
    ///
    /// ```
    /// use putar::{Error, Quat, Vec3};
    /// assert!(matches!(Quat::try_from_to_rotation(Vec3::ZERO, Vec3::X), Err(Error::ZeroLength { .. })));
    /// let q = Quat::try_from_to_rotation(Vec3::new(1e30, 0.0, 0.0), Vec3::new(0.0, 1e-30, 0.0)).unwrap();
    /// assert!((q * Vec3::X).abs_diff_eq(Vec3::Y, 1e-6));
    /// ```
    pub fn try_from_to_rotation(from: Vector3<T>, to: Vector3<T>) -> Result<Self, Error> {
        for (v, what) in [(from, "from vector"), (to, "to vector")] {
            if !v.is_finite() {
                return Err(Error::NonFinite { what });
            }
            if v.max_abs() == T::ZERO {
                return Err(Error::ZeroLength { what, length: 0.0 });
            }
        }
        Ok(Self::from_to_rotation(rescale_pow2(from), rescale_pow2(to)))
    }

    /// The angle in [0, π] of the rotation taking `self` to `other` (Unity's
    /// `Quaternion.Angle` in radians). q and −q are the same rotation: the angle between them is 0.
    /// Computed as 2 atan2(|v|, |w|) of q̄₁q₂, accurate for tiny and near-π angles.
    ///
    /// ```
    /// use putar::DQuat;
    /// let a = DQuat::from_rotation_x(0.25);
    /// assert!((a.angle_between(DQuat::from_rotation_x(1.0)) - 0.75).abs() < 1e-15);
    /// assert_eq!(a.angle_between(-a), 0.0);
    /// ```
    #[inline]
    pub fn angle_between(self, other: Self) -> T {
        (self.conjugate() * other).angle()
    }

    /// Rotates `self` towards `target` by at most `max_angle` radians along the shortest arc,
    /// without overshooting (Unity's `RotateTowards`). A negative `max_angle` moves away, up to
    /// the rotation opposite to `target`.
    ///
    /// ```
    /// use putar::DQuat;
    /// let q = DQuat::IDENTITY.rotate_towards(DQuat::from_rotation_y(1.0), 0.25);
    /// assert!(q.abs_diff_eq(DQuat::from_rotation_y(0.25), 1e-15));
    /// let done = DQuat::IDENTITY.rotate_towards(DQuat::from_rotation_y(1.0), 5.0);
    /// assert!(done.abs_diff_eq(DQuat::from_rotation_y(1.0), 1e-15));
    /// ```
    pub fn rotate_towards(self, target: Self, max_angle: T) -> Self {
        let angle = self.angle_between(target);
        if angle == T::ZERO {
            return target;
        }
        let t = max_angle / angle;
        if t.is_nan() {
            // NaN in self, target or max_angle: min/max below would drop it and return target.
            return Self::NAN;
        }
        let t = t.min(T::ONE).max((angle - T::PI) / angle);
        if t == T::ONE {
            return target;
        }
        self.slerp(target, t)
    }

    /// True when the rotation angle is at most `tolerance` radians (±q alike).
    ///
    /// ```
    /// use putar::Quat;
    /// assert!(Quat::from_rotation_z(1e-5).is_near_identity(1e-4));
    /// assert!((-Quat::IDENTITY).is_near_identity(0.0));
    /// ```
    #[inline]
    pub fn is_near_identity(self, tolerance: T) -> bool {
        self.angle() <= tolerance
    }

    /// True when `self` and `other` are the same rotation within `angle_tolerance` radians
    /// (q and −q are equal here, unlike `==`).
    ///
    /// ```
    /// use putar::DQuat;
    /// let q = DQuat::from_rotation_x(2.0);
    /// assert!(q.rotation_eq(-q, 1e-12));
    /// assert!(!q.rotation_eq(DQuat::from_rotation_x(2.001), 1e-4));
    /// ```
    #[inline]
    pub fn rotation_eq(self, other: Self, angle_tolerance: T) -> bool {
        self.angle_between(other) <= angle_tolerance
    }
}
