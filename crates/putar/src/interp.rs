//! Interpolation between rotations: the paper's slerp (section III) with its equivalent forms,
//! nlerp, the long-way slerp, a fast trigonometry-free slerp, Shoemake's squad, C¹
//! interpolation through keys ([`catmull_rom`]), the C² cumulative B-spline of Kim, Kim & Shin
//! ([`cubic_bspline`]) and glTF's cubic Hermite ([`Quaternion::hermite`]).

use crate::{Quaternion, Real, Vector3};

/// a·b summed as (x x' + z z') + (y y' + w w'): one addition shorter than the left-to-right
/// sum, and in the order the vector registers pair the lanes.
#[inline(always)]
fn dot_pairs<T: Real>(a: Quaternion<T>, b: Quaternion<T>) -> T {
    (a.x * b.x + a.z * b.z) + (a.y * b.y + a.w * b.w)
}

impl<T: Real> Quaternion<T> {
    /// Normalized linear interpolation along the shortest path (flips `end` when the dot
    /// product is negative, or −0: the tie where both ways are equally short). Cheap, and the
    /// same curve as slerp with a distorted speed.
    ///
    /// ```
    /// use putar::DQuat;
    /// let m = DQuat::IDENTITY.nlerp(DQuat::from_rotation_z(1.0), 0.5);
    /// assert!(m.abs_diff_eq(DQuat::from_rotation_z(0.5), 1e-15));
    /// ```
    #[inline]
    pub fn nlerp(self, end: Self, t: T) -> Self {
        // The scalar reference is `quat::nlerp_scalar`; f32 on x86-64 runs it in SSE.
        Self::from_array(T::quat_nlerp(self.to_array(), end.to_array(), t))
    }

    /// Spherical linear interpolation along the shortest path (the paper's
    /// SLERP(p, q, β) = w_p p + w_q q with w_p = sin((1−β)θ)/sin θ and w_q = sin(βθ)/sin θ,
    /// cos θ = p·q; erratum 6). Equal to the paper's forms q0 (q0⁻¹ q1)ᵗ = q1 (q1⁻¹ q0)¹⁻ᵗ =
    /// (q0 q1⁻¹)¹⁻ᵗ q1 = (q1 q0⁻¹)ᵗ q0 once `end` is put on the same hemisphere as `self`.
    ///
    /// For 0 < t < 1 the weights come from polynomials evaluated in f64 (θ/sin θ as a function
    /// of sin²(θ/2), and sin φ/φ for both angles; no acos, sine, square root, division or
    /// sign branch), so `f32` results are rounded once, at the end. **Accuracy (measured,
    /// `tests/slerp.rs`):** at most 1.24e-7 rad in `f32` (about one rounding of each component)
    /// and 4.6ε in `f64` against an independent oracle.
    ///
    /// Robust at the edges: `slerp(a, b, 0) == a` and `slerp(a, b, 1) == ±b` exactly; nearly
    /// equal inputs (sin θ → 0) need no special case (the weights tend to 1 − t and t smoothly);
    /// nearly opposite quaternions are the same rotation, so after the sign flip θ ≤ π/2 and
    /// nothing is ill-conditioned. `t` outside [0, 1] extrapolates along the same great circle
    /// (with library sines). When a·b is exactly 0 (two half-turn arcs), `end` is not flipped.
    /// Precondition: unit inputs.
    ///
    /// ```
    /// use putar::DQuat;
    /// let a = DQuat::from_rotation_y(0.2);
    /// let b = DQuat::from_rotation_y(1.4);
    /// assert!(a.slerp(b, 0.25).abs_diff_eq(DQuat::from_rotation_y(0.5), 1e-15));
    /// assert_eq!(a.slerp(b, 0.0), a);
    /// ```
    #[inline]
    pub fn slerp(self, end: Self, t: T) -> Self {
        if t > T::ZERO && t < T::ONE {
            // Interpolation proper (predicted: t is almost always strictly inside): the
            // polynomial kernel. The ends, extrapolation and NaN t take the general path.
            return slerp_short(self, end, t);
        }
        let d = self.dot(end);
        let (end, d) = if d < T::ZERO { (-end, -d) } else { (end, d) };
        self.slerp_unflipped(end, d, t)
    }

    /// Slerp without the sign flip: follows the great arc of S³ from `self` to `end` as given,
    /// so when `self·end < 0` the rotation goes the long way round (more than 180°). For the
    /// exactly antipodal pair (q, −q) the arc is not unique; the one through a fixed
    /// perpendicular quaternion is taken.
    ///
    /// ```
    /// use putar::DQuat;
    /// let a = DQuat::IDENTITY;
    /// let b = -DQuat::from_rotation_z(0.5); // same rotation as +0.5 about z, other hemisphere
    /// let mid = a.slerp_long(b, 0.5);
    /// assert!(mid.rotation_eq(DQuat::from_rotation_z(0.25 - std::f64::consts::PI), 1e-14));
    /// ```
    pub fn slerp_long(self, end: Self, t: T) -> Self {
        let d = self.dot(end);
        if d > -T::ONE + T::EPSILON {
            return self.slerp_unflipped(end, d, t);
        }
        // Antipodal: go through a quaternion perpendicular to self in R⁴.
        let perp = Self::from_xyzw(-self.y, self.x, -self.w, self.z);
        let (s, c) = (t * T::PI).sin_cos();
        self * c + perp * s
    }

    #[inline(always)]
    fn slerp_unflipped(self, end: Self, d: T, t: T) -> Self {
        // The ends are returned as given, bit for bit (the weights below hit 1 and 0 only to
        // rounding once sin θ comes from d).
        if t == T::ZERO {
            return self;
        }
        if t == T::ONE {
            return end;
        }
        if d > T::ONE - T::EPSILON {
            // θ below √(2ε): sin θ has no digits left, but the chord is within ε/4 of the arc,
            // so plain weights (1 − t, t) are already unit to rounding and hit both ends exactly.
            return self * (T::ONE - t) + end * t;
        }
        let theta = d.acos();
        // sin θ from d directly: (1 − d) is exact for d ≥ ½ (Sterbenz), and any error in d moves
        // θ and sin θ consistently, so the weights stay those of one great arc (one sin saved).
        let inv_s = T::ONE / ((T::ONE - d) * (T::ONE + d)).sqrt();
        let wa = ((T::ONE - t) * theta).sin() * inv_s;
        let wb = (t * theta).sin() * inv_s;
        self * wa + end * wb
    }
}

// ---------------------------------------------------------------------------------------------
// Exact slerp for t in (0, 1): polynomials instead of acos and two sines.
// ---------------------------------------------------------------------------------------------

/// θ/sin θ = 1 + z·P(z) with z = (1 − cos θ)/2 = sin²(θ/2) ∈ [0, ½] (θ ∈ [0, π/2]): a
/// function analytic there (its nearest singularity is z = 1, θ = π), so a polynomial converges
/// geometrically. P is a Chebyshev fit of (θ/sin θ − 1)/z on [0, ½] computed with 60-digit
/// arithmetic (mpmath); relative error of 1 + zP with these f64 coefficients: 6.1e-9 for the
/// f32 set (degree 10), 3.2e-17 for the f64 set (degree 21).
const K_F32: [f64; 10] = [
    0.6666666567427804,
    0.5333372932727949,
    0.45688470323955716,
    0.412806052201031,
    0.2884733566947959,
    0.9136093885236507,
    -2.0862712587837464,
    6.295513868358021,
    -8.062503346079227,
    5.511147739957199,
];
const K_F64: [f64; 21] = [
    0.6666666666666667,
    0.5333333333332864,
    0.45714285715659597,
    0.4063492047563086,
    0.3694084669797175,
    0.3409886917655436,
    0.31835035264092015,
    0.2979467776340002,
    0.3041717465184401,
    0.07384425454861401,
    1.7059859198504694,
    -8.015738877077943,
    37.03818105024594,
    -127.7987182977923,
    346.9766119514734,
    -723.5957606018904,
    1143.1922306113481,
    -1322.3100058405523,
    1060.6704907215349,
    -528.6951190894584,
    124.90557712021847,
];

/// sin φ/φ = 1 + w·Q(w) with w = φ² ∈ [0, π²/4] (φ ∈ [0, π/2]); Q a Chebyshev fit as for K.
/// Relative error of 1 + wQ: 1.1e-10 (f32 set, degree 5), 3.6e-17 (f64 set, degree 8).
const S_F32: [f64; 5] = [
    -0.16666666663881236,
    0.008333332768753579,
    -0.000198410865614788,
    2.75364635625748e-06,
    -2.4080190432969638e-08,
];
const S_F64: [f64; 8] = [
    -0.16666666666666666,
    0.008333333333333316,
    -0.00019841269841254974,
    2.7557319219163234e-06,
    -2.5052107616996182e-08,
    1.6058977312464087e-10,
    -7.643970296798572e-13,
    2.7314447669863995e-15,
];

/// `c` in lane pairs: ([c₀, c_H], [c₁, c_{H+1}], …), the second half zero-padded, for
/// evaluating the two halves of a polynomial side by side.
const fn halves<const N: usize, const H: usize>(c: &[f64; N]) -> [[f64; 2]; H] {
    let mut out = [[0.0; 2]; H];
    let mut i = 0;
    while i < H {
        out[i][0] = c[i];
        if i + H < N {
            out[i][1] = c[i + H];
        }
        i += 1;
    }
    out
}

/// `c` in both lanes.
const fn both<const N: usize>(c: &[f64; N]) -> [[f64; 2]; N] {
    let mut out = [[0.0; 2]; N];
    let mut i = 0;
    while i < N {
        out[i] = [c[i], c[i]];
        i += 1;
    }
    out
}

const K_F32_HALVES: [[f64; 2]; 5] = halves(&K_F32);
const K_F64_HALVES: [[f64; 2]; 11] = halves(&K_F64);
const S_F32_PAIRS: [[f64; 2]; 5] = both(&S_F32);
const S_F64_PAIRS: [[f64; 2]; 8] = both(&S_F64);

/// Slerp for t ∈ (0, 1), shortest path, evaluated in f64 for either precision (so f32 results
/// are rounded once, at the end). With x = |a·b| = cos θ, θ ∈ [0, π/2]:
/// w_b = sin(tθ)/sin θ = t · (θ/sin θ) · sinc(tθ) and w_a likewise with 1 − t, where
/// θ/sin θ = K(z), z = (1 − x)/2, and θ² = K² sin²θ = 4z(1 − z)K² (sin²θ = 1 − x² exactly),
/// so there is no acos, no sine, no square root and no division: three polynomials, the two
/// sincs independent. Nothing is singular at θ → 0 (K → 1, the weights → 1 − t, t). The
/// shortest-path flip is the sign of w_b (no branch on the coin flip a·b < 0). 1 − x is exact
/// for x ≥ ½ (Sterbenz), so z carries no cancellation error where θ is small.
#[inline(always)]
fn slerp_short<T: Real>(a: Quaternion<T>, b: Quaternion<T>, t: T) -> Quaternion<T> {
    let f32_set = T::EPSILON.to_f64() > 1e-10;
    let (a, b) = (a.cast::<f64>(), b.cast::<f64>());
    // For f32 inputs the products are exact in f64 and the sum nearly so.
    let d = dot_pairs(a, b);
    // Off the unit sphere |a·b| can pass 1 (rounding, or non-unit input against the
    // precondition); clamping keeps the polynomials in range, so the answer stays finite
    // like the batch lanes' (a NaN d stays NaN: the comparison is false).
    let x = if d.abs() > 1.0 { 1.0 } else { d.abs() };
    let z = (1.0 - x) * 0.5;
    // K's polynomial as two halves, one per lane: P = lo + z^H·hi.
    let z2 = z * z;
    let z4 = z2 * z2;
    let p = if f32_set {
        let [lo, hi] = crate::simd::estrin_lanes([z, z], &K_F32_HALVES);
        lo + (z4 * z) * hi
    } else {
        let [lo, hi] = crate::simd::estrin_lanes([z, z], &K_F64_HALVES);
        lo + ((z4 * z4) * (z2 * z)) * hi
    };
    let k = 1.0 + z * p;
    let theta2 = (4.0 * z * (1.0 - z)) * (k * k);
    let t = t.to_f64();
    let u = 1.0 - t;
    // Both sincs in one register: lanes [1 − t, t].
    let w = [u * u * theta2, t * t * theta2];
    let q = if f32_set {
        crate::simd::estrin_lanes(w, &S_F32_PAIRS)
    } else {
        crate::simd::estrin_lanes(w, &S_F64_PAIRS)
    };
    let wa = (u * k) * (1.0 + w[0] * q[0]);
    // d + 0 turns −0 into +0: the flip is for a·b < 0 only (at a·b = 0 the two half-turn arcs
    // are different paths, and the general path does not flip either).
    let wb = ((t * k) * (1.0 + w[1] * q[1])).copysign(d + 0.0);
    (a * wa + b * wb).cast::<T>()
}

// ---------------------------------------------------------------------------------------------
// Squad, Catmull-Rom through keys, cumulative B-spline, glTF Hermite.
// ---------------------------------------------------------------------------------------------

/// Rotation vector (axis × angle) of the shortest rotation `a⁻¹ b`, i.e. 2 ln(a⁻¹ b) for the
/// representative with w ≥ 0. Accurate for tiny angles (atan2-based).
#[inline]
fn rel_log2<T: Real>(a: Quaternion<T>, b: Quaternion<T>) -> Vector3<T> {
    (a.conjugate() * b).to_rotation_vector()
}

/// exp of half a rotation vector: the rotation by `rv`.
#[inline]
fn exp_rv<T: Real>(rv: Vector3<T>) -> Quaternion<T> {
    Quaternion::from_rotation_vector(rv)
}

#[inline]
fn align<T: Real>(reference: Quaternion<T>, q: Quaternion<T>) -> Quaternion<T> {
    if reference.dot(q) < T::ZERO {
        -q
    } else {
        q
    }
}

impl<T: Real> Quaternion<T> {
    /// Shoemake's squad control point ("inner quadrangle point") for key `cur` between its
    /// neighbours: s = cur · exp(−(ln(cur⁻¹ next) + ln(cur⁻¹ prev)) / 4). Neighbours are put on
    /// the hemisphere of `cur` first, so ±q inputs give the same tangent. With `prev == cur`
    /// (first key) or `next == cur` (last key) it is the usual end condition.
    ///
    /// ```
    /// use putar::DQuat;
    /// // Keys evenly spaced about one axis: no curvature, the tangent is the key itself.
    /// let s = DQuat::squad_tangent(DQuat::from_rotation_z(0.1), DQuat::from_rotation_z(0.3), DQuat::from_rotation_z(0.5));
    /// assert!(s.abs_diff_eq(DQuat::from_rotation_z(0.3), 1e-15));
    /// ```
    pub fn squad_tangent(prev: Self, cur: Self, next: Self) -> Self {
        let prev = align(cur, prev);
        let next = align(cur, next);
        let quarter = T::HALF * T::HALF;
        let v = (rel_log2(cur, next) + rel_log2(cur, prev)) * (-quarter);
        (cur * exp_rv(v)).normalize()
    }

    /// Shoemake's spherical quadrangle interpolation between keys `q0` and `q1` with their
    /// [`Quaternion::squad_tangent`] control points `s0`, `s1`:
    /// squad = slerp(slerp(q0, q1, h), slerp(s0, s1, h), 2h(1 − h)), h in [0, 1]. It passes
    /// through `q0` at h = 0 and `q1` at h = 1. The slerps here follow the arcs as given (no
    /// hemisphere flips), so pass `q1` on the hemisphere of `q0`; [`catmull_rom`] does all of
    /// this for a key sequence. Precondition: unit inputs.
    ///
    /// ```
    /// use putar::DQuat;
    /// let (a, b) = (DQuat::from_rotation_x(0.2), DQuat::from_rotation_y(0.9));
    /// let (sa, sb) = (DQuat::squad_tangent(a, a, b), DQuat::squad_tangent(a, b, b));
    /// assert!(DQuat::squad(a, sa, sb, b, 0.0).abs_diff_eq(a, 1e-15));
    /// assert!(DQuat::squad(a, sa, sb, b, 1.0).abs_diff_eq(b, 1e-15));
    /// ```
    pub fn squad(q0: Self, s0: Self, s1: Self, q1: Self, h: T) -> Self {
        let outer = q0.slerp_arc(q1, h);
        let inner = s0.slerp_arc(s1, h);
        outer.slerp_arc(inner, T::TWO * h * (T::ONE - h))
    }

    /// Slerp along the arc as given (no flip), via the accurate relative logarithm.
    #[inline]
    fn slerp_arc(self, end: Self, t: T) -> Self {
        if t == T::ZERO {
            return self;
        }
        let d = self.conjugate() * end;
        // ln of d on its own hemisphere (no shortest-path flip): angle in [0, 2π).
        let v = d.xyz();
        let n = v.length_scaled();
        if n == T::ZERO {
            return self;
        }
        let half = n.atan2(d.w);
        let (s, c) = (half * t).sin_cos();
        (self * Quaternion::from_scalar_vector(c, v * (s / n))).normalize()
    }

    /// Hermite interpolation as glTF 2.0's CUBICSPLINE defines it, then normalized:
    /// p(s) = (2s³ − 3s² + 1) v0 + Δ (s³ − 2s² + s) b0 + (−2s³ + 3s²) v1 + Δ (s³ − s²) a1,
    /// where `out0` = b0 is the out-tangent of the first key, `in1` = a1 the in-tangent of the
    /// second, `dt` = Δ the time between the keys and s in [0, 1]. Componentwise on the four
    /// numbers, as the specification says (no hemisphere flip).
    ///
    /// ```
    /// use putar::DQuat;
    /// let (v0, v1) = (DQuat::IDENTITY, DQuat::from_rotation_z(0.5));
    /// let zero = DQuat::ZERO;
    /// assert!(DQuat::hermite(v0, zero, v1, zero, 0.0, 2.0).abs_diff_eq(v0, 1e-15));
    /// assert!(DQuat::hermite(v0, zero, v1, zero, 1.0, 2.0).abs_diff_eq(v1, 1e-15));
    /// ```
    pub fn hermite(v0: Self, out0: Self, v1: Self, in1: Self, s: T, dt: T) -> Self {
        let s2 = s * s;
        let s3 = s2 * s;
        let two = T::TWO;
        let three = T::from_f64(3.0);
        let h00 = two * s3 - three * s2 + T::ONE;
        let h10 = (s3 - two * s2 + s) * dt;
        let h01 = three * s2 - two * s3;
        let h11 = (s3 - s2) * dt;
        (v0 * h00 + out0 * h10 + v1 * h01 + in1 * h11).normalize()
    }
}

/// C¹ interpolation through a sequence of keys at uniform spacing, built on squad (Shoemake):
/// key `i` is reached at `u = i`, segment `i` (for `u` in [i, i + 1]) is
/// [`Quaternion::squad`] between keys i and i + 1 with [`Quaternion::squad_tangent`] control
/// points from their neighbours (the end keys use themselves as the missing neighbour).
/// The angular velocity is continuous across keys (Catmull-Rom-like: at key i it is the average
/// of the log-differences to both neighbours). Keys may come with any signs: each is put on
/// the hemisphere of its predecessor. `u` is clamped to [0, n − 1]; an empty slice gives NaN.
///
/// ```
/// use putar::{catmull_rom, DQuat};
/// let keys = [DQuat::IDENTITY, DQuat::from_rotation_x(0.5), -DQuat::from_rotation_y(0.8)];
/// assert!(catmull_rom(&keys, 1.0).rotation_eq(keys[1], 1e-14));
/// assert!(catmull_rom(&keys, 2.0).rotation_eq(keys[2], 1e-14));
/// let mid = catmull_rom(&keys, 1.5);
/// assert!(mid.is_normalized());
/// ```
pub fn catmull_rom<T: Real>(keys: &[Quaternion<T>], u: T) -> Quaternion<T> {
    let n = keys.len();
    if n == 0 || u.is_nan() {
        return Quaternion::NAN;
    }
    if n == 1 {
        return keys[0];
    }
    let (i, h) = segment(n - 1, u);
    let k1 = keys[i];
    let k2 = align(k1, keys[i + 1]);
    let k0 = if i == 0 { k1 } else { align(k1, keys[i - 1]) };
    let k3 = if i + 2 >= n { k2 } else { align(k2, keys[i + 2]) };
    let s1 = Quaternion::squad_tangent(k0, k1, k2);
    let s2 = Quaternion::squad_tangent(k1, k2, k3);
    Quaternion::squad(k1, s1, s2, k2, h)
}

/// Segment index and local parameter for `u` clamped to [0, segments].
#[inline]
fn segment<T: Real>(segments: usize, u: T) -> (usize, T) {
    let max = T::from_f64(segments as f64);
    let u = u.clamp(T::ZERO, max);
    let f = u.floor();
    let mut i = f.to_f64() as usize;
    if i >= segments {
        i = segments - 1;
    }
    (i, u - T::from_f64(i as f64))
}

/// The C² cumulative cubic B-spline on rotations of Kim, Kim & Shin (SIGGRAPH 1995), uniform
/// knots. For control rotations c₀ … c_{n−1}, segment i (u in [i, i + 1], i = 0 … n − 4) is
/// q(t) = c_i · exp(B̃₁(t) ω_{i+1}) · exp(B̃₂(t) ω_{i+2}) · exp(B̃₃(t) ω_{i+3}) with
/// ω_k = log(c_{k−1}⁻¹ c_k) (shortest) and the cumulative basis
/// B̃₁ = (5 + 3t − 3t² + t³)/6, B̃₂ = (1 + 3t + 3t² − 2t³)/6, B̃₃ = t³/6.
/// Like every cubic B-spline it approximates its control points rather than passing through
/// them, and its angular velocity *and* angular acceleration are continuous.
///
/// `u` is clamped to [0, n − 3]. With fewer than four controls the last one is repeated
/// (one control gives exactly that rotation at every u); an empty slice gives NaN.
///
/// ```
/// use putar::{cubic_bspline, DQuat};
/// // Controls evenly spaced about one axis: the curve runs along that axis at constant speed.
/// let c: Vec<DQuat> = (0..6).map(|i| DQuat::from_rotation_y(0.2 * i as f64)).collect();
/// assert!(cubic_bspline(&c, 0.0).abs_diff_eq(DQuat::from_rotation_y(0.2), 1e-14));
/// assert!(cubic_bspline(&c, 1.5).abs_diff_eq(DQuat::from_rotation_y(0.5), 1e-14));
/// ```
pub fn cubic_bspline<T: Real>(controls: &[Quaternion<T>], u: T) -> Quaternion<T> {
    let n = controls.len();
    if n == 0 || u.is_nan() {
        return Quaternion::NAN;
    }
    if n == 1 {
        // Exactly the control: the general path would add rounding from log(c₀⁻¹c₀) ≈ 0.
        return controls[0];
    }
    let segments = if n > 3 { n - 3 } else { 1 };
    let (i, t) = segment(segments, u);
    let c = |k: usize| controls[(i + k).min(n - 1)];
    let six = T::from_f64(6.0);
    let three = T::from_f64(3.0);
    let t2 = t * t;
    let t3 = t2 * t;
    let b1 = (T::from_f64(5.0) + three * t - three * t2 + t3) / six;
    let b2 = (T::ONE + three * t + three * t2 - T::TWO * t3) / six;
    let b3 = t3 / six;
    let c0 = c(0);
    let mut q = c0;
    let mut prev = c0;
    for (k, b) in [(1usize, b1), (2, b2), (3, b3)] {
        let ck = align(prev, c(k));
        q *= exp_rv(rel_log2(prev, ck) * b);
        prev = ck;
    }
    q.normalize()
}

// ---------------------------------------------------------------------------------------------
// Fast slerp without trigonometry.
// ---------------------------------------------------------------------------------------------

/// Coefficients of the fast slerp's two fitted polynomials (see [`Quaternion::slerp_fast`]):
/// H(x) = h₀ + h₁x + … + h₅x⁵ ≈ θ² = acos² x for x = cos θ ∈ [0, 1], and
/// Q(z) = 1 + q₁z + q₂z² + q₃z³ ≈ sin(√z)/√z. The pair has one redundant scale (H → λH with
/// q_k → q_k/λᵏ gives the same slerp), fixed by q₁ = −1/6. Fitted together by iteratively
/// reweighted least squares (a minimax fit) of the rotation-angle error over t ∈ [0, 1],
/// cos θ ∈ [0, 1], starting from a plain least-squares fit of θ² and the Taylor coefficients of
/// sin φ/φ (1/120, −1/5040, which q₂, q₃ stay close to); H was fitted in powers of 1 − x and
/// expanded. (h₀ ≈ π²/4: θ = π/2 at x = 0.)
pub(crate) const FAST_H: [f64; 6] = [
    2.4671922273599614,
    -3.140707186199319,
    0.9911255875354098,
    -0.4748773665978888,
    0.20436007027062406,
    -0.04709333236878751,
];
pub(crate) const FAST_Q: [f64; 3] = [-1.0 / 6.0, 0.008312922453695082, -0.00018562377331940463];

/// H(x) ≈ θ² = acos² x, x = |a·b| ∈ [0, 1] (shared by both weights), in Estrin's form
/// (h₀ + h₁x) + x²(h₂ + h₃x) + x⁴(h₄ + h₅x): a short dependency chain. Near x = 1 the sum
/// cancels to a few ulps of 3 rather than to 0, which moves the weights by far less than the
/// fit's error (Q depends on θ² through z/6).
#[inline(always)]
fn fast_theta2<T: Real>(x: T) -> T {
    let h = |i: usize| T::from_f64(FAST_H[i]);
    let x2 = x * x;
    let x4 = x2 * x2;
    ((h(0) + h(1) * x) + x2 * (h(2) + h(3) * x)) + x4 * (h(4) + h(5) * x)
}

/// t·Q(t²θ²) ≈ sin(tθ)/θ, proportional to slerp's weight sin(tθ)/sin θ (the common factor
/// θ/sin θ drops out when normalizing). Q in Estrin's form: (1 + q₁z) + z²(q₂ + q₃z).
#[inline(always)]
fn fast_weight<T: Real>(t: T, theta2: T) -> T {
    let q = |i: usize| T::from_f64(FAST_Q[i]);
    let z = t * t * theta2;
    let z2 = z * z;
    t * ((T::ONE + q(0) * z) + z2 * (q(1) + q(2) * z))
}

impl<T: Real> Quaternion<T> {
    /// Slerp without trigonometry: slerp's weights sin((1−t)θ)/sin θ and sin(tθ)/sin θ up to a
    /// common factor, as t·Q(t²H(cos θ)) with two small fitted polynomials (H ≈ θ², degree 5;
    /// Q ≈ sin φ/φ in φ², degree 3; about 30 multiplications and additions in all, the two weights
    /// independent), then one scalar square root and a division to normalize. No branches; the
    /// shortest-path sign is a `copysign`. The weights fix where on the arc the result lies, the
    /// normalization its length. Shortest path like [`Quaternion::slerp`].
    ///
    /// **Accuracy (measured):** the rotation-angle error against an exact f64 slerp is at most
    /// **4.8e-7 rad in f64 and 7.3e-7 rad in f32** over all pairs of unit quaternions and all
    /// t in [0, 1], the input rotation angle swept densely over [0, π] (test
    /// `tests/fast_slerp.rs` asserts ≤ 6e-7 and ≤ 1e-6 rad). The result is unit to
    /// rounding. t = 0 and t = 1 are not reproduced bit-exactly (within the same bound). Outside
    /// [0, 1] it is not an extrapolation; clamp `t` first. Precondition: unit inputs (the
    /// normalization assumes them).
    ///
    /// Speed: `make bench` compares it with [`Quaternion::slerp`] on the same inputs
    /// (`single_f32/fast_slerp`, `single_f64/fast_slerp`).
    ///
    /// ```
    /// use putar::DQuat;
    /// let (a, b) = (DQuat::from_rotation_x(0.3), DQuat::from_rotation_y(2.5));
    /// let exact = a.slerp(b, 0.3);
    /// assert!(a.slerp_fast(b, 0.3).angle_between(exact) < 1e-6);
    /// ```
    #[inline]
    pub fn slerp_fast(self, end: Self, t: T) -> Self {
        let d = dot_pairs(self, end);
        let x = d.abs();
        let theta2 = fast_theta2(x);
        let wa = fast_weight(T::ONE - t, theta2);
        let wb = fast_weight(t, theta2);
        // The combination and its length are computed side by side: |wa a + wb b|² =
        // wa² + wb² + 2 wa wb |a·b| for unit a, b.
        let q = self * wa + end * wb.copysign(d);
        let n2 = (wa * wa + wb * wb) + (wa * wb) * (x + x);
        q / n2.sqrt()
    }
}
