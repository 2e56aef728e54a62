//! The lane abstraction the SIMD kernels are written against, and the kernels themselves,
//! written once over it. No `unsafe` here: every register type (in `sse2.rs`, `avx2.rs`) wraps
//! its intrinsics behind these safe, crate-private methods, and the generic kernels below are
//! instantiated inside `#[target_feature]` entry points of those modules.
//!
//! Each kernel processes whole groups of `N` elements with the register type and hands the tail
//! (fewer than `N` elements) to the scalar reference kernel, so every length is handled.

use super::scalar;
use crate::{Matrix3, Quaternion, Real, Vector3};

// The Euler kernels live in `euler.rs`; re-exported for the backends' kernel tables.
pub(crate) use super::euler::euler_to_quats;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// Polynomial coefficients per precision, for the vector sine and arc sine of slerp.
pub(crate) trait PolyReal: Real {
    /// sin r ≈ r + r·z·P(z), z = r², |r| ≤ π/4; coefficients highest degree first.
    const SIN: &'static [Self];
    /// cos r ≈ 1 − z/2 + z²·Q(z); highest degree first.
    const COS: &'static [Self];
    /// asin x ≈ x + x·z·A(z), z = x², |x| ≤ 1/2; highest degree first.
    const ASIN: &'static [Self];
    /// sin r ≈ r + r·z·S(z), z = r², on the wider |r| ≤ π/2 (no argument reduction needed
    /// for slerp's angles); highest degree first.
    const SIN_HALF_PI: &'static [Self];
    /// π/2 split into three parts for Cody–Waite argument reduction (first parts exact in products).
    const PIO2: [Self; 3];
    /// Beyond this |argument| the vector sine hands the group to the scalar path.
    const SIN_LIMIT: Self;
}

#[allow(clippy::excessive_precision)]
impl PolyReal for f32 {
    // Cephes single-precision minimax coefficients (published constants).
    const SIN: &'static [f32] = &[-1.951_529_6e-4, 8.332_161e-3, -1.666_665_5e-1];
    const COS: &'static [f32] = &[2.443_315_7e-5, -1.388_731_6e-3, 4.166_664_6e-2];
    const ASIN: &'static [f32] =
        &[4.216_32e-2, 2.418_131_1e-2, 4.547_002_6e-2, 7.495_300_3e-2, 1.666_675_2e-1];
    const PIO2: [f32; 3] = [1.570_312_5, 4.837_513e-4, 7.549_79e-8];
    const SIN_LIMIT: f32 = 8192.0;
    // Taylor series to r¹³: the first omitted term is below 7e-10 at π/2.
    const SIN_HALF_PI: &'static [f32] = &to_f32(sin_taylor::<6>());
}

const fn to_f32<const N: usize>(a: [f64; N]) -> [f32; N] {
    let mut out = [0.0f32; N];
    let mut i = 0;
    while i < N {
        out[i] = a[i] as f32;
        i += 1;
    }
    out
}

/// Taylor coefficients (−1)^k / (2k+1)! of sin, k = N..1, highest degree first.
const fn sin_taylor<const N: usize>() -> [f64; N] {
    let mut out = [0.0; N];
    let mut k = 1;
    let mut fact = 1.0; // (2k+1)!
    while k <= N {
        fact *= (2 * k) as f64 * (2 * k + 1) as f64;
        let sign = if k % 2 == 1 { -1.0 } else { 1.0 };
        out[N - k] = sign / fact;
        k += 1;
    }
    out
}

/// Taylor coefficients (−1)^k / (2k)! of cos for k = N+1..2 (the 1 − z/2 part is added apart).
const fn cos_taylor<const N: usize>() -> [f64; N] {
    let mut out = [0.0; N];
    let mut k = 2;
    let mut fact = 2.0; // (2k)!
    while k <= N + 1 {
        fact *= (2 * k - 1) as f64 * (2 * k) as f64;
        let sign = if k % 2 == 1 { -1.0 } else { 1.0 };
        out[N + 1 - k] = sign / fact;
        k += 1;
    }
    out
}

/// Series coefficients of asin x = Σ c_k x^(2k+1), c_k = (2k)! / (4^k (k!)² (2k+1)), k = N..1.
const fn asin_taylor<const N: usize>() -> [f64; N] {
    let mut out = [0.0; N];
    let mut k = 1;
    let mut ratio = 1.0; // (2k)! / (4^k (k!)²) = Π (2j−1)/(2j)
    while k <= N {
        ratio *= (2 * k - 1) as f64 / (2 * k) as f64;
        out[N - k] = ratio / (2 * k + 1) as f64;
        k += 1;
    }
    out
}

const SIN64: [f64; 8] = sin_taylor::<8>();
const COS64: [f64; 8] = cos_taylor::<8>();
const ASIN64: [f64; 26] = asin_taylor::<26>();
const SIN64_HALF_PI: [f64; 11] = sin_taylor::<11>();

impl PolyReal for f64 {
    // Taylor series: on |r| ≤ π/4 the first omitted terms are below 1e-19; the arc-sine series
    // on |x| ≤ 1/2 is truncated after x⁵³ (remainder below 2e-17).
    const SIN: &'static [f64] = &SIN64;
    const COS: &'static [f64] = &COS64;
    const ASIN: &'static [f64] = &ASIN64;
    const PIO2: [f64; 3] = [1.570_796_326_734_125_6, 6.077_100_506_506_192e-11, 2.022_266_248_795_950_6e-21];
    const SIN_LIMIT: f64 = 1.0e6;
    // Taylor series to r²³: the first omitted term is below 6e-21 at π/2.
    const SIN_HALF_PI: &'static [f64] = &SIN64_HALF_PI;
}

/// A register of `N` lanes of `S`, with the arithmetic the kernels need.
pub(crate) trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// The scalar type of a lane.
    type S: PolyReal;
    /// Number of lanes.
    const N: usize;
    fn splat(x: Self::S) -> Self;
    /// self · b + c, fused where the backend has FMA.
    fn mul_add(self, b: Self, c: Self) -> Self;
    /// self · b − c, fused where the backend has FMA.
    #[inline(always)]
    fn mul_sub(self, b: Self, c: Self) -> Self {
        self * b - c
    }
    /// c − self · b, fused where the backend has FMA.
    #[inline(always)]
    fn neg_mul_add(self, b: Self, c: Self) -> Self {
        c - self * b
    }
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    /// Lane masks are registers with all bits set (true) or clear (false).
    fn lt(self, o: Self) -> Self;
    fn le(self, o: Self) -> Self;
    fn eq(self, o: Self) -> Self;
    fn and(self, o: Self) -> Self;
    fn or(self, o: Self) -> Self;
    fn xor(self, o: Self) -> Self;
    /// `mask ? a : b` per lane.
    fn select(mask: Self, a: Self, b: Self) -> Self;
    /// True when any lane of the mask is set.
    fn any(mask: Self) -> bool;
    /// Nearest integer (ties to even) of lanes with |x| < 2³⁰.
    fn round(self) -> Self;
    /// The sign bit alone, in every lane.
    fn sign_bit() -> Self {
        Self::splat(-Self::S::ZERO)
    }
    /// Loads `N` scalars (`s.len() >= N`).
    fn load(s: &[Self::S]) -> Self;
    /// `N` vectors (`v.len() >= N`) as x, y, z registers.
    fn load_vec3(v: &[Vector3<Self::S>]) -> [Self; 3];
    /// Stores x, y, z registers as `N` vectors (`out.len() >= N`).
    fn store_vec3(r: [Self; 3], out: &mut [Vector3<Self::S>]);
    /// True when the backend has streaming (non-temporal) stores for vectors and quaternions.
    fn has_stream() -> bool {
        false
    }
    /// As `store_vec3` with streaming stores; `out` starts on a 16-byte boundary.
    fn stream_vec3(r: [Self; 3], out: &mut [Vector3<Self::S>]) {
        Self::store_vec3(r, out)
    }
    /// As `store_quat` with streaming stores; `out` starts on a 16-byte boundary.
    fn stream_quat(r: [Self; 4], out: &mut [Quaternion<Self::S>]) {
        Self::store_quat(r, out)
    }
    /// As `store_mat3` with streaming stores; `out` starts on a 16-byte boundary.
    fn stream_mat3(r: [Self; 9], out: &mut [Matrix3<Self::S>]) {
        Self::store_mat3(r, out)
    }
    /// Orders streaming stores before later stores (`sfence`).
    fn fence() {}
    /// Hints that the cache line at `p` will be read soon (never faults; any address is fine).
    #[inline(always)]
    fn prefetch<E>(_p: *const E) {}
    /// Hints that the cache line at `p` will be written soon (never faults; any address).
    #[inline(always)]
    fn prefetch_write<E>(_p: *const E) {}
    /// `N` quaternions as x, y, z, w registers.
    fn load_quat(q: &[Quaternion<Self::S>]) -> [Self; 4];
    /// Stores x, y, z, w registers as `N` quaternions.
    fn store_quat(r: [Self; 4], out: &mut [Quaternion<Self::S>]);
    /// As `load_quat`, with the quaternions in a lane order of the backend's choosing (the
    /// cheapest to transpose). Only for kernels whose lanes are independent and whose results
    /// go back through `store_quat_any` / `stream_quat_any`, which undo the same order.
    #[inline(always)]
    fn load_quat_any(q: &[Quaternion<Self::S>]) -> [Self; 4] {
        Self::load_quat(q)
    }
    /// Inverse of `load_quat_any`.
    #[inline(always)]
    fn store_quat_any(r: [Self; 4], out: &mut [Quaternion<Self::S>]) {
        Self::store_quat(r, out)
    }
    /// As `store_quat_any` with streaming stores; `out` starts on a 16-byte boundary.
    #[inline(always)]
    fn stream_quat_any(r: [Self; 4], out: &mut [Quaternion<Self::S>]) {
        Self::stream_quat(r, out)
    }
    /// `N` matrices as nine registers in memory order (column-major: m00, m10, m20, m01, …).
    fn load_mat3(m: &[Matrix3<Self::S>]) -> [Self; 9];
    /// Stores nine registers in memory order as `N` matrices.
    fn store_mat3(r: [Self; 9], out: &mut [Matrix3<Self::S>]);
}

/// P(z) by Horner's rule, coefficients highest degree first.
#[inline(always)]
pub(crate) fn horner<L: Lanes>(z: L, c: &[L::S]) -> L {
    let mut acc = L::splat(c[0]);
    for &k in &c[1..] {
        acc = acc.mul_add(z, L::splat(k));
    }
    acc
}

/// sin and cos of |r| ≤ π/4.
#[inline(always)]
fn sin_cos_reduced<L: Lanes>(r: L) -> (L, L) {
    let z = r * r;
    let s = (r * z).mul_add(horner(z, L::S::SIN), r);
    let c = (z * z).mul_add(horner(z, L::S::COS), L::splat(L::S::ONE) - z * L::splat(L::S::HALF));
    (s, c)
}

/// Vector sine and cosine, and a mask of lanes whose argument is too large for the reduction.
#[inline(always)]
pub(crate) fn sin_cos<L: Lanes>(x: L) -> (L, L, L) {
    let [p1, p2, p3] = L::S::PIO2;
    let j = (x * L::splat(L::S::TWO / L::S::PI)).round();
    let r = x - j * L::splat(p1) - j * L::splat(p2) - j * L::splat(p3);
    let (s, c) = sin_cos_reduced(r);
    // Quadrant j mod 4: sin is s, c, −s, −c and cos is c, −s, −c, s.
    let four = L::splat(L::S::from_f64(4.0));
    let q = j - (j * L::splat(L::S::from_f64(0.25))).round_down() * four;
    let one = L::splat(L::S::ONE);
    let two = L::splat(L::S::TWO);
    let odd = q.eq(one).or(q.eq(L::splat(L::S::from_f64(3.0))));
    let neg_sin = two.le(q);
    let neg_cos = q.eq(one).or(q.eq(two));
    let sin = L::select(odd, c, s).xor(neg_sin.and(L::sign_bit()));
    let cos = L::select(odd, s, c).xor(neg_cos.and(L::sign_bit()));
    let too_big = L::splat(L::S::SIN_LIMIT).lt(x.abs());
    (sin, cos, too_big)
}

/// Vector sine, and a mask of lanes whose argument is too large for the reduction.
#[inline(always)]
pub(crate) fn sin<L: Lanes>(x: L) -> (L, L) {
    let (s, _, big) = sin_cos(x);
    (s, big)
}

trait RoundDown {
    fn round_down(self) -> Self;
}
impl<L: Lanes> RoundDown for L {
    /// floor for exact multiples of 1/4 (j/4 with integer j): round, then step down if above.
    #[inline(always)]
    fn round_down(self) -> Self {
        let r = self.round();
        r - L::select(self.lt(r), L::splat(L::S::ONE), L::splat(L::S::ZERO))
    }
}

/// asin of |x| ≤ 1/2.
#[inline(always)]
fn asin_small<L: Lanes>(x: L) -> L {
    let z = x * x;
    (x * z).mul_add(horner(z, L::S::ASIN), x)
}

/// sin of |r| ≤ π/2 (no reduction; slightly beyond, the error grows smoothly).
#[inline(always)]
fn sin_half_pi<L: Lanes>(r: L) -> L {
    let z = r * r;
    (r * z).mul_add(horner(z, L::S::SIN_HALF_PI), r)
}

/// acos of d ∈ [0, 1]: 2 asin √((1 − d)/2) above ½, π/2 − asin d below; the one polynomial
/// is evaluated once, on the argument each lane needs.
#[inline(always)]
pub(crate) fn acos_unit<L: Lanes>(d: L) -> L {
    let half = L::splat(L::S::HALF);
    let big = half.lt(d);
    let s = ((L::splat(L::S::ONE) - d) * half).sqrt();
    let a = asin_small(L::select(big, s, d));
    L::select(big, a * L::splat(L::S::TWO), L::splat(L::S::FRAC_PI_2) - a)
}

/// Outputs of at least this many bytes are written with streaming stores (they bypass the
/// caches, so the output is not read first): far beyond the last-level cache of today's CPUs.
pub(crate) const STREAM_MIN_BYTES: usize = 16 << 20;

/// How far ahead (in bytes) the streaming loops prefetch their inputs.
const PREFETCH_BYTES: usize = 4096;

/// How far ahead (in bytes) `to_mat3` and `mul_pairs` prefetch their output lines for writing
/// when the output is cached: at 1,024 elements their inputs and outputs no longer fit in L1
/// together, and the stores wait on lines coming from L2 (≈ 8% faster there with the hint).
const PREFETCH_WRITE_BYTES: usize = 1152;

/// Prefetches for writing the lines `PREFETCH_WRITE_BYTES` beyond this group of outputs.
#[inline(always)]
fn prefetch_write_ahead<L: Lanes, E>(group: &[E]) {
    let bytes = core::mem::size_of_val(group);
    let p = (group.as_ptr() as *const u8).wrapping_add(PREFETCH_WRITE_BYTES);
    let mut off = 0;
    while off < bytes {
        L::prefetch_write(p.wrapping_add(off));
        off += 64;
    }
}

/// Prefetches the cache lines `PREFETCH_BYTES` beyond the start of this group of inputs,
/// as many lines as the group spans (a hint: never faults, any address is fine).
#[inline(always)]
fn prefetch_ahead<L: Lanes, E>(group: &[E]) {
    let bytes = core::mem::size_of_val(group);
    let p = (group.as_ptr() as *const u8).wrapping_add(PREFETCH_BYTES);
    let mut off = 0;
    while off < bytes {
        L::prefetch(p.wrapping_add(off));
        off += 64;
    }
}

/// For a large output: how many leading elements to write with the scalar path so that the
/// rest starts on a 16-byte boundary (`None`: use ordinary stores).
#[inline(always)]
fn stream_head<L: Lanes, E>(out: &[E]) -> Option<usize> {
    let size = core::mem::size_of::<E>();
    let large = out.len().saturating_mul(size) >= STREAM_MIN_BYTES || super::piece_of_large_output();
    if !L::has_stream() || !large {
        return None;
    }
    let addr = out.as_ptr() as usize;
    (0..4).find(|k| (addr + k * size) % 16 == 0)
}

/// Runs a kernel over `(inputs, out)`, splitting off an unaligned head for streaming stores
/// when the output is large. `$body::<STREAM>(inputs.., out)` is the kernel proper.
macro_rules! with_stream {
    ($L:ty, $body:ident, ($($inp:ident),*), $out:ident, $scalar:expr) => {{
        match stream_head::<$L, _>($out) {
            Some(h) => {
                let (head, tail) = $out.split_at_mut(h);
                $(let $inp = $inp.split_at(h.min($inp.len()));)*
                $scalar($($inp.0,)* head);
                $body::<$L, true>($($inp.1,)* tail);
                <$L>::fence();
            }
            None => $body::<$L, false>($($inp,)* $out),
        }
    }};
}

#[inline(always)]
fn rotate_lanes<L: Lanes>(q: [L; 4], v: [L; 3]) -> [L; 3] {
    let [qx, qy, qz, qw] = q;
    let [vx, vy, vz] = v;
    let two = L::splat(L::S::TWO);
    // t = 2 (u × v); v' = v + w t + u × t (as `Quaternion::rotate`).
    let tx = qy.mul_add(vz, -(qz * vy)) * two;
    let ty = qz.mul_add(vx, -(qx * vz)) * two;
    let tz = qx.mul_add(vy, -(qy * vx)) * two;
    let cx = qy.mul_add(tz, -(qz * ty));
    let cy = qz.mul_add(tx, -(qx * tz));
    let cz = qx.mul_add(ty, -(qy * tx));
    [qw.mul_add(tx, vx) + cx, qw.mul_add(ty, vy) + cy, qw.mul_add(tz, vz) + cz]
}

#[inline(always)]
fn splat_quat<L: Lanes>(q: Quaternion<L::S>) -> [L; 4] {
    [L::splat(q.x), L::splat(q.y), L::splat(q.z), L::splat(q.w)]
}

#[inline(always)]
pub(crate) fn rotate_into<L: Lanes>(q: Quaternion<L::S>, v: &[Vector3<L::S>], out: &mut [Vector3<L::S>]) {
    #[inline(always)]
    fn body<L: Lanes, const STREAM: bool>(
        q: Quaternion<L::S>,
        v: &[Vector3<L::S>],
        out: &mut [Vector3<L::S>],
    ) {
        let qs = splat_quat::<L>(q);
        let mut ci = v.chunks_exact(L::N);
        let mut co = out.chunks_exact_mut(L::N);
        for (i, o) in (&mut ci).zip(&mut co) {
            if STREAM {
                prefetch_ahead::<L, _>(i);
            }
            let r = rotate_lanes(qs, L::load_vec3(i));
            if STREAM {
                L::stream_vec3(r, o)
            } else {
                L::store_vec3(r, o)
            }
        }
        scalar::rotate_into(q, ci.remainder(), co.into_remainder());
    }
    let body_q = |v: &[Vector3<L::S>], o: &mut [Vector3<L::S>]| scalar::rotate_into(q, v, o);
    match stream_head::<L, _>(out) {
        Some(h) => {
            let (head, tail) = out.split_at_mut(h);
            let (v0, v1) = v.split_at(h.min(v.len()));
            body_q(v0, head);
            body::<L, true>(q, v1, tail);
            L::fence();
        }
        None => body::<L, false>(q, v, out),
    }
}

#[inline(always)]
pub(crate) fn rotate_in_place<L: Lanes>(q: Quaternion<L::S>, v: &mut [Vector3<L::S>]) {
    let qs = splat_quat::<L>(q);
    let mut c = v.chunks_exact_mut(L::N);
    for o in &mut c {
        let r = rotate_lanes(qs, L::load_vec3(o));
        L::store_vec3(r, o);
    }
    scalar::rotate_in_place(q, c.into_remainder());
}

#[inline(always)]
pub(crate) fn rotate_each<L: Lanes>(q: &[Quaternion<L::S>], v: &[Vector3<L::S>], out: &mut [Vector3<L::S>]) {
    #[inline(always)]
    fn body<L: Lanes, const STREAM: bool>(
        q: &[Quaternion<L::S>],
        v: &[Vector3<L::S>],
        out: &mut [Vector3<L::S>],
    ) {
        let mut cq = q.chunks_exact(L::N);
        let mut cv = v.chunks_exact(L::N);
        let mut co = out.chunks_exact_mut(L::N);
        for ((a, b), o) in (&mut cq).zip(&mut cv).zip(&mut co) {
            if STREAM {
                prefetch_ahead::<L, _>(a);
                prefetch_ahead::<L, _>(b);
            }
            let r = rotate_lanes(L::load_quat(a), L::load_vec3(b));
            if STREAM {
                L::stream_vec3(r, o)
            } else {
                L::store_vec3(r, o)
            }
        }
        scalar::rotate_each(cq.remainder(), cv.remainder(), co.into_remainder());
    }
    with_stream!(L, body, (q, v), out, scalar::rotate_each)
}

#[inline(always)]
fn mul_lanes<L: Lanes>(a: [L; 4], b: [L; 4]) -> [L; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw.mul_add(bx, ax * bw) + ay.mul_add(bz, -(az * by)),
        aw.mul_add(by, -(ax * bz)) + ay.mul_add(bw, az * bx),
        aw.mul_add(bz, ax * by) - ay.mul_add(bx, -(az * bw)),
        aw.mul_add(bw, -(ax * bx)) - ay.mul_add(by, az * bz),
    ]
}

#[inline(always)]
pub(crate) fn mul_pairs<L: Lanes>(
    a: &[Quaternion<L::S>],
    b: &[Quaternion<L::S>],
    out: &mut [Quaternion<L::S>],
) {
    #[inline(always)]
    fn body<L: Lanes, const STREAM: bool>(
        a: &[Quaternion<L::S>],
        b: &[Quaternion<L::S>],
        out: &mut [Quaternion<L::S>],
    ) {
        let mut ca = a.chunks_exact(L::N);
        let mut cb = b.chunks_exact(L::N);
        let mut co = out.chunks_exact_mut(L::N);
        for ((x, y), o) in (&mut ca).zip(&mut cb).zip(&mut co) {
            if STREAM {
                prefetch_ahead::<L, _>(x);
                prefetch_ahead::<L, _>(y);
            } else {
                prefetch_write_ahead::<L, _>(o);
            }
            let r = mul_lanes(L::load_quat_any(x), L::load_quat_any(y));
            if STREAM {
                L::stream_quat_any(r, o)
            } else {
                L::store_quat_any(r, o)
            }
        }
        scalar::mul_pairs(ca.remainder(), cb.remainder(), co.into_remainder());
    }
    with_stream!(L, body, (a, b), out, scalar::mul_pairs)
}

#[inline(always)]
fn dot4<L: Lanes>(a: [L; 4], b: [L; 4]) -> L {
    a[0].mul_add(b[0], a[1] * b[1]) + a[2].mul_add(b[2], a[3] * b[3])
}

/// Slerp of one group; `None` when a lane needs the scalar path (argument out of range).
#[inline(always)]
fn slerp_lanes<L: Lanes>(a: [L; 4], b: [L; 4], t: L) -> Option<[L; 4]> {
    let zero = L::splat(L::S::ZERO);
    let one = L::splat(L::S::ONE);
    let d = dot4(a, b);
    // Put b on a's hemisphere (−0 is not flipped, as in the scalar code).
    let flip = d.lt(zero).and(L::sign_bit());
    let b = [b[0].xor(flip), b[1].xor(flip), b[2].xor(flip), b[3].xor(flip)];
    let d = d.xor(flip);
    let linear = (one - L::splat(L::S::EPSILON)).lt(d);
    let theta = acos_unit(d);
    // sin θ from d, as the scalar path: (1 − d) is exact for d ≥ ½.
    let inv_s = one / ((one - d) * (one + d)).sqrt();
    let (ta, tb) = ((one - t) * theta, t * theta);
    let (sa, sb) = if L::any(t.lt(zero).or(one.lt(t))) {
        // Extrapolation: angles beyond [0, π/2] need the reduced sine.
        let (sa, big_a) = sin(ta);
        let (sb, big_b) = sin(tb);
        if L::any(big_a.or(big_b)) {
            return None;
        }
        (sa, sb)
    } else {
        // t ∈ [0, 1] and θ ∈ [0, π/2]: both angles are in [0, π/2].
        (sin_half_pi(ta), sin_half_pi(tb))
    };
    // The ends exactly, as the scalar path returns them.
    let (t0, t1) = (t.eq(zero), t.eq(one));
    let wa = L::select(t0, one, L::select(t1, zero, L::select(linear, one - t, sa * inv_s)));
    let wb = L::select(t0, zero, L::select(t1, one, L::select(linear, t, sb * inv_s)));
    Some([
        a[0].mul_add(wa, b[0] * wb),
        a[1].mul_add(wa, b[1] * wb),
        a[2].mul_add(wa, b[2] * wb),
        a[3].mul_add(wa, b[3] * wb),
    ])
}

/// Nlerp of one group; `None` when a lane's norm needs the rescaling scalar path.
#[inline(always)]
fn nlerp_lanes<L: Lanes>(a: [L; 4], b: [L; 4], t: L) -> Option<[L; 4]> {
    let zero = L::splat(L::S::ZERO);
    let d = dot4(a, b);
    let flip = d.lt(zero).and(L::sign_bit());
    let b = [b[0].xor(flip), b[1].xor(flip), b[2].xor(flip), b[3].xor(flip)];
    let l = [
        (b[0] - a[0]).mul_add(t, a[0]),
        (b[1] - a[1]).mul_add(t, a[1]),
        (b[2] - a[2]).mul_add(t, a[2]),
        (b[3] - a[3]).mul_add(t, a[3]),
    ];
    let n2 = dot4(l, l);
    let ok = L::splat(L::S::TINY_SQUARED).lt(n2).and(n2.lt(L::splat(L::S::HUGE_SQUARED)));
    // A NaN norm fails `ok` too; the scalar path gives NaN for it as well.
    if L::any(ok.xor(L::eq(zero, zero))) {
        return None;
    }
    let inv = L::splat(L::S::ONE) / n2.sqrt();
    Some([l[0] * inv, l[1] * inv, l[2] * inv, l[3] * inv])
}

/// The weight of `Quaternion::slerp_fast` (interp.rs), lane by lane, with its coefficients.
#[inline(always)]
fn fast_weight<L: Lanes>(t: L, theta2: L) -> L {
    let q = |i: usize| L::splat(L::S::from_f64(crate::interp::FAST_Q[i]));
    let z = t * t * theta2;
    let z2 = z * z;
    t * z2.mul_add(z.mul_add(q(2), q(1)), z.mul_add(q(0), L::splat(L::S::ONE)))
}

/// `Quaternion::slerp_fast` of one group (never needs the scalar path): the scalar formula
/// lane by lane, θ² as `interp::fast_theta2`.
#[inline(always)]
fn slerp_fast_lanes<L: Lanes>(a: [L; 4], b: [L; 4], t: L) -> Option<[L; 4]> {
    let one = L::splat(L::S::ONE);
    let h = |i: usize| L::splat(L::S::from_f64(crate::interp::FAST_H[i]));
    let d = dot4(a, b);
    let x = d.abs();
    let x2 = x * x;
    let x4 = x2 * x2;
    let theta2 = x4.mul_add(x.mul_add(h(5), h(4)), x2.mul_add(x.mul_add(h(3), h(2)), x.mul_add(h(1), h(0))));
    let wa = fast_weight(one - t, theta2);
    let wb = fast_weight(t, theta2);
    // copysign(weight, d)
    let wbs = wb.abs().or(d.and(L::sign_bit()));
    let n2 = wa.mul_add(wa, wb.mul_add(wb, (wa * wb) * (x + x)));
    let inv = one / n2.sqrt();
    let q = [
        a[0].mul_add(wa, b[0] * wbs),
        a[1].mul_add(wa, b[1] * wbs),
        a[2].mul_add(wa, b[2] * wbs),
        a[3].mul_add(wa, b[3] * wbs),
    ];
    Some([q[0] * inv, q[1] * inv, q[2] * inv, q[3] * inv])
}

macro_rules! pairs_kernel {
    ($name:ident, $each:ident, $lanes:ident, $scalar:ident, $scalar_each:ident) => {
        #[inline(always)]
        pub(crate) fn $name<L: Lanes>(
            a: &[Quaternion<L::S>],
            b: &[Quaternion<L::S>],
            t: L::S,
            out: &mut [Quaternion<L::S>],
        ) {
            #[inline(always)]
            fn body<L: Lanes, const STREAM: bool>(
                t: L::S,
                a: &[Quaternion<L::S>],
                b: &[Quaternion<L::S>],
                out: &mut [Quaternion<L::S>],
            ) {
                let tv = L::splat(t);
                let mut ca = a.chunks_exact(L::N);
                let mut cb = b.chunks_exact(L::N);
                let mut co = out.chunks_exact_mut(L::N);
                for ((x, y), o) in (&mut ca).zip(&mut cb).zip(&mut co) {
                    if STREAM {
                        prefetch_ahead::<L, _>(x);
                        prefetch_ahead::<L, _>(y);
                    }
                    // One t for all lanes, so any lane order of the quaternions will do.
                    match $lanes(L::load_quat_any(x), L::load_quat_any(y), tv) {
                        Some(r) if STREAM => L::stream_quat_any(r, o),
                        Some(r) => L::store_quat_any(r, o),
                        None => scalar::$scalar(x, y, t, o),
                    }
                }
                scalar::$scalar(ca.remainder(), cb.remainder(), t, co.into_remainder());
            }
            let body_t = |a: &[Quaternion<L::S>], b: &[Quaternion<L::S>], o: &mut [Quaternion<L::S>]| {
                body::<L, true>(t, a, b, o)
            };
            let body_f = |a: &[Quaternion<L::S>], b: &[Quaternion<L::S>], o: &mut [Quaternion<L::S>]| {
                body::<L, false>(t, a, b, o)
            };
            match stream_head::<L, _>(out) {
                Some(h) => {
                    let (head, tail) = out.split_at_mut(h);
                    let (a0, a1) = a.split_at(h.min(a.len()));
                    let (b0, b1) = b.split_at(h.min(b.len()));
                    scalar::$scalar(a0, b0, t, head);
                    body_t(a1, b1, tail);
                    L::fence();
                }
                None => body_f(a, b, out),
            }
        }

        #[inline(always)]
        pub(crate) fn $each<L: Lanes>(
            a: &[Quaternion<L::S>],
            b: &[Quaternion<L::S>],
            t: &[L::S],
            out: &mut [Quaternion<L::S>],
        ) {
            let mut ca = a.chunks_exact(L::N);
            let mut cb = b.chunks_exact(L::N);
            let mut ct = t.chunks_exact(L::N);
            let mut co = out.chunks_exact_mut(L::N);
            for (((x, y), tt), o) in (&mut ca).zip(&mut cb).zip(&mut ct).zip(&mut co) {
                match $lanes(L::load_quat(x), L::load_quat(y), L::load(tt)) {
                    Some(r) => L::store_quat(r, o),
                    None => scalar::$scalar_each(x, y, tt, o),
                }
            }
            scalar::$scalar_each(ca.remainder(), cb.remainder(), ct.remainder(), co.into_remainder());
        }
    };
}

pairs_kernel!(slerp_pairs, slerp_pairs_each, slerp_lanes, slerp_pairs, slerp_pairs_each);
pairs_kernel!(nlerp_pairs, nlerp_pairs_each, nlerp_lanes, nlerp_pairs, nlerp_pairs_each);
pairs_kernel!(
    slerp_fast_pairs,
    slerp_fast_pairs_each,
    slerp_fast_lanes,
    slerp_fast_pairs,
    slerp_fast_pairs_each
);

#[inline(always)]
pub(crate) fn to_mat3<L: Lanes>(q: &[Quaternion<L::S>], out: &mut [Matrix3<L::S>]) {
    #[inline(always)]
    fn body<L: Lanes, const STREAM: bool>(q: &[Quaternion<L::S>], out: &mut [Matrix3<L::S>]) {
        // Matrices are 36 (f32) or 72 (f64) bytes: with the output on a 16-byte boundary the
        // 16-byte stores never straddle a cache line, which is measurably faster (≈ 10% in
        // cache). So a scalar head of up to 3 elements first (streaming outputs are aligned
        // already).
        let addr = out.as_ptr() as usize;
        let size = core::mem::size_of::<Matrix3<L::S>>();
        let h = if STREAM { 0 } else { (0..4).find(|k| (addr + k * size) % 16 == 0).unwrap_or(0) };
        let (head, out) = out.split_at_mut(h.min(out.len()));
        let (qh, q) = q.split_at(h.min(q.len()));
        scalar::to_mat3(qh, head);
        let one = L::splat(L::S::ONE);
        let mut cq = q.chunks_exact(L::N);
        let mut co = out.chunks_exact_mut(L::N);
        for (i, o) in (&mut cq).zip(&mut co) {
            if STREAM {
                prefetch_ahead::<L, _>(i);
            } else {
                prefetch_write_ahead::<L, _>(o);
                let ahead = (i.as_ptr() as *const u8).wrapping_add(PREFETCH_WRITE_BYTES / 2);
                L::prefetch(ahead);
                L::prefetch(ahead.wrapping_add(64));
            }
            let [x, y, z, w] = L::load_quat(i);
            // `Quaternion::to_mat3`'s formulas with the products fused into the sums (19
            // operations instead of 24; a few ulp from the scalar path).
            let (x2, y2, z2) = (x + x, y + y, z + z);
            let (one_yy, one_zz) = (one - y * y2, one - z * z2);
            let (wx, wy, wz) = (w * x2, w * y2, w * z2);
            let m = [
                y.neg_mul_add(y2, one_zz),
                x.mul_add(y2, wz),
                x.mul_sub(z2, wy),
                x.mul_sub(y2, wz),
                x.neg_mul_add(x2, one_zz),
                y.mul_add(z2, wx),
                x.mul_add(z2, wy),
                y.mul_sub(z2, wx),
                x.neg_mul_add(x2, one_yy),
            ];
            if STREAM {
                L::stream_mat3(m, o)
            } else {
                L::store_mat3(m, o)
            }
        }
        scalar::to_mat3(cq.remainder(), co.into_remainder());
    }
    with_stream!(L, body, (q), out, scalar::to_mat3)
}

#[inline(always)]
pub(crate) fn from_mat3<L: Lanes>(m: &[Matrix3<L::S>], out: &mut [Quaternion<L::S>]) {
    let one = L::splat(L::S::ONE);
    let half = L::splat(L::S::HALF);
    let mut cm = m.chunks_exact(L::N);
    let mut co = out.chunks_exact_mut(L::N);
    for (i, o) in (&mut cm).zip(&mut co) {
        let [m00, m10, m20, m01, m11, m21, m02, m12, m22] = L::load_mat3(i);
        // The two sign tests of `Quaternion::from_mat3`, per lane with masks; the same
        // expressions, so each lane picks the scalar's case (and sign) exactly.
        let zero = L::splat(L::S::ZERO);
        let (s01, d01) = (m00 + m11, m00 - m11);
        let (c_xy, c_x, c_z) = (m22.lt(zero), m11.lt(m00), s01.lt(zero));
        let pick = |x: L, y: L, z: L, w: L| L::select(c_xy, L::select(c_x, x, y), L::select(c_z, z, w));
        let (one_m22, one_p22) = (one - m22, one + m22);
        let t = pick(one_m22 + d01, one_m22 - d01, one_p22 - s01, one_p22 + s01);
        let s = half / t.sqrt();
        let h = t * s;
        let a = (m21 - m12) * s;
        let b = (m02 - m20) * s;
        let c = (m10 - m01) * s;
        let d = (m01 + m10) * s;
        let e = (m02 + m20) * s;
        let f = (m12 + m21) * s;
        L::store_quat([pick(h, d, e, a), pick(d, h, f, b), pick(e, f, h, c), pick(a, b, c, h)], o);
    }
    scalar::from_mat3(cm.remainder(), co.into_remainder());
}
