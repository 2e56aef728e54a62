//! The lane abstraction the SIMD kernels are written against, and the kernels themselves,
//! written once over it. No `unsafe` here: every register type (in `sse2.rs`, `avx2.rs`) wraps
//! its intrinsics behind these safe, crate-private methods, and the generic kernels below are
//! instantiated inside `#[target_feature]` entry points of those modules.
//!
//! Each kernel processes whole groups of `N` elements with the register type and hands the tail
//! (fewer than `N` elements) to the scalar reference kernel, so every length is handled.

use super::scalar;
use crate::{Matrix3, Quaternion, Real, Vector3};

/// `[e(k₀), e(k₁), …]` written out element by element, `k` a `usize` literal in each: for the
/// register arrays of the kernels instead of array `map` / `from_fn`. Those take a closure and
/// LLVM may leave the call out of line, and then it is compiled without the entry point's
/// target features (a call per group, registers through memory: batch `to_mat3` ran 2–3×
/// slower after an unrelated change tipped that inlining decision).
macro_rules! each {
    ($k:ident in [$($i:literal),* $(,)?] => $e:expr) => {
        [$({
            let $k: usize = $i;
            $e
        }),*]
    };
}
pub(crate) use each;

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
    /// sin r / r ≈ 1 + z·C(z), z = r², r ∈ [0, π/2]; highest degree first. Slerp's weights
    /// are ratios of it.
    const SINC: &'static [Self];
    /// acos(1 − e)² ≈ e·G(e), e ∈ [0, 1] (slerp's θ² from e = 1 − cos θ without a square root
    /// or branch); highest degree first. Empty: θ from `acos_unit`, then squared.
    const ACOS_SQ: &'static [Self];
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
    // Fitted here (weighted least squares iterated towards minimax, relative error of the
    // whole 1 + z·C(z) below 7e-9 on [0, (π/2)²]: under the f32 rounding of its evaluation).
    // Fitted here as SINC: relative error of e·G(e) below 6e-9 on [0, 1] (Horner in f32 adds
    // about 1.2e-7 relative to θ², i.e. 6e-8 to θ: the rounding of an f32 arc cosine).
    const ACOS_SQ: &'static [f32] = &[
        2.928_126_452_631_065e-3,
        -6.613_352_435_116_431e-3,
        1.035_378_694_767_162_4e-2,
        -2.015_510_803_367_244_6e-3,
        1.236_711_798_568_370_2e-2,
        2.811_357_084_794_596_8e-2,
        8.893_583_990_176_718e-2,
        3.333_314_950_530_193_4e-1,
        2.000_000_011_781_79,
    ];
    const SINC: &'static [f32] = &[
        2.605_703_556_688_727_7e-6,
        -1.980_956_981_784_677_8e-4,
        8.333_065_821_274_514e-3,
        -1.666_665_953_504_415_7e-1,
    ];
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
const SINC64: [f64; 10] = sin_taylor::<10>();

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
    // Taylor series of sin r / r to z¹⁰: the first omitted term is below 1e-18 at π/2.
    const SINC: &'static [f64] = &SINC64;
    // A polynomial for f64 accuracy would need about twice the terms: θ via `acos_unit`.
    const ACOS_SQ: &'static [f64] = &[];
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
    /// Lane-wise minimum; where either lane is NaN the lane of `o` (as `minps`), so
    /// `one.min(x)` keeps a NaN `x`.
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Self::select(self.lt(o), self, o)
    }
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
    /// The alignment (bytes) the `stream_*` stores need at the start of their output: 16, or
    /// 32 for backends whose streaming stores are whole 256-bit registers.
    const STREAM_ALIGN: usize = 16;
    /// As `store_vec3` with streaming stores; `out` starts on a `STREAM_ALIGN` boundary.
    fn stream_vec3(r: [Self; 3], out: &mut [Vector3<Self::S>]) {
        Self::store_vec3(r, out)
    }
    /// As `store_quat` with streaming stores; `out` starts on a `STREAM_ALIGN` boundary.
    fn stream_quat(r: [Self; 4], out: &mut [Quaternion<Self::S>]) {
        Self::store_quat(r, out)
    }
    /// As `store_mat3` with streaming stores; `out` starts on a `STREAM_ALIGN` boundary.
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
    /// As `load_quat` (same registers), for the `to_mat3` loop with `store_mat3_aligned`:
    /// backends may load in a way that leaves the cross-lane unit to the stores.
    #[inline(always)]
    fn load_quat_for_mat3(q: &[Quaternion<Self::S>]) -> [Self; 4] {
        Self::load_quat(q)
    }
    /// Whether `to_mat3` runs one group loop per store kind (aligned or not) instead of
    /// choosing per group: f64 AVX2 spilled its split stores' registers in the shared loop
    /// (1.49–1.56 vs 1.40–1.47 ns per element at 1,024), while f32 AVX2 got slower with two
    /// loops (1.13–1.18 → 1.24–1.29), same-process A/B.
    const MAT3_LOOP_PER_STORE: bool = false;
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
    /// As `store_quat_any` with streaming stores; `out` starts on a `STREAM_ALIGN` boundary.
    #[inline(always)]
    fn stream_quat_any(r: [Self; 4], out: &mut [Quaternion<Self::S>]) {
        Self::stream_quat(r, out)
    }
    /// `N` quaternions as they lie in memory, in registers of the backend's choosing (the
    /// "pair-weight" layout): for kernels that only weight and add whole quaternions, which
    /// need no transpose. By default the layout is `load_quat_any`'s x, y, z, w registers.
    #[inline(always)]
    fn load_quat_raw(q: &[Quaternion<Self::S>]) -> [Self; 4] {
        Self::load_quat_any(q)
    }
    /// The `N` dot products of two groups in the raw layout, one per lane, in the lane order
    /// `raw_combine` takes its weights in.
    #[inline(always)]
    fn raw_dot(a: [Self; 4], b: [Self; 4]) -> Self {
        dot4(a, b)
    }
    /// `a · wa + b · wb` per quaternion (one weight per lane, in `raw_dot`'s order), in the raw
    /// layout.
    #[inline(always)]
    fn raw_combine(a: [Self; 4], wa: Self, b: [Self; 4], wb: Self) -> [Self; 4] {
        each!(k in [0, 1, 2, 3] => a[k].mul_add(wa, b[k] * wb))
    }
    /// Stores a group in the raw layout.
    #[inline(always)]
    fn store_quat_raw(r: [Self; 4], out: &mut [Quaternion<Self::S>]) {
        Self::store_quat_any(r, out)
    }
    /// As `store_quat_raw` with streaming stores; `out` starts on a `STREAM_ALIGN` boundary.
    #[inline(always)]
    fn stream_quat_raw(r: [Self; 4], out: &mut [Quaternion<Self::S>]) {
        Self::stream_quat_any(r, out)
    }
    /// `N` matrices as nine registers in memory order (column-major: m00, m10, m20, m01, …).
    fn load_mat3(m: &[Matrix3<Self::S>]) -> [Self; 9];
    /// Stores nine registers in memory order as `N` matrices.
    fn store_mat3(r: [Self; 9], out: &mut [Matrix3<Self::S>]);
    /// The output alignment (bytes) `store_vec3_aligned` wants: 1 (none), or 32 for backends
    /// that then write whole aligned 256-bit registers.
    const VEC3_ALIGN: usize = 1;
    /// As `store_vec3`; `out` starts on a `VEC3_ALIGN` boundary.
    fn store_vec3_aligned(r: [Self; 3], out: &mut [Vector3<Self::S>]) {
        Self::store_vec3(r, out)
    }
    /// The output alignment (bytes) `store_mat3_aligned` wants: 16, or 32 for backends that
    /// then write whole aligned 256-bit registers.
    const MAT3_ALIGN: usize = 16;
    /// As `store_mat3`; `out` starts on a `MAT3_ALIGN` boundary.
    fn store_mat3_aligned(r: [Self; 9], out: &mut [Matrix3<Self::S>]) {
        Self::store_mat3(r, out)
    }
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

/// How far ahead (in bytes) the streaming loops prefetch their inputs. On 16M-element
/// rotate_each, mul_pairs, slerp_pairs and to_mat3 split across 2 threads, 2 KB took 1–4% less
/// thread time than 4 KB in interleaved same-process runs (1.5 and 3 KB in between; a small
/// effect, within the noise of separate runs); without the prefetches they are 10–15% slower.
const PREFETCH_BYTES: usize = 2048;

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
/// rest starts on a `L::STREAM_ALIGN` boundary (`None`: use ordinary stores, also when no
/// head of fewer than `N` elements reaches the boundary).
#[inline(always)]
fn stream_head<L: Lanes, E>(out: &[E]) -> Option<usize> {
    let size = core::mem::size_of::<E>();
    let large = out.len().saturating_mul(size) >= STREAM_MIN_BYTES || super::piece_of_large_output();
    if !L::has_stream() || !large {
        return None;
    }
    let addr = out.as_ptr() as usize;
    // Groups of N elements are whole multiples of the alignment (N·size: 96, 128 or 288 bytes
    // for 8 f32 vectors, quaternions, matrices), so an aligned start keeps every group aligned.
    // A piece of a split call can be shorter than that head: then it is all head.
    (0..L::N).find(|k| (addr + k * size) % L::STREAM_ALIGN == 0).map(|h| h.min(out.len()))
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

/// `s` (1 to 8 elements) padded to a whole group of 8 with copies of its first element, so a
/// partial group can run through the lane formulas (the padding lanes are discarded).
#[inline(always)]
fn pad8<E: Copy>(s: &[E]) -> [E; 8] {
    let mut t = [s[0]; 8];
    t[..s.len()].copy_from_slice(s);
    t
}

/// Fewer than `N` elements of `rotate_each` with the lane formulas (the bits of a whole
/// group), through a padded copy.
#[inline(always)]
fn rotate_each_partial<L: Lanes>(q: &[Quaternion<L::S>], v: &[Vector3<L::S>], out: &mut [Vector3<L::S>]) {
    let n = q.len().min(v.len()).min(out.len());
    if n == 0 {
        return;
    }
    assert!(n < L::N && L::N <= 8);
    let mut to = [Vector3::ZERO; 8];
    L::store_vec3(rotate_lanes(L::load_quat(&pad8(&q[..n])), L::load_vec3(&pad8(&v[..n]))), &mut to);
    out[..n].copy_from_slice(&to[..n]);
}

#[inline(always)]
pub(crate) fn rotate_each<L: Lanes>(q: &[Quaternion<L::S>], v: &[Vector3<L::S>], out: &mut [Vector3<L::S>]) {
    #[inline(always)]
    fn body<L: Lanes, const STREAM: bool>(
        q: &[Quaternion<L::S>],
        v: &[Vector3<L::S>],
        out: &mut [Vector3<L::S>],
    ) {
        let n = q.len().min(v.len()).min(out.len());
        // Whole groups from the start take the lane formulas, the rest the scalar ones (as
        // always: the bits do not depend on the store pattern below).
        let groups = n / L::N;
        let (qg, qr) = q[..n].split_at(groups * L::N);
        let (vg, vr) = v[..n].split_at(groups * L::N);
        let (og, or) = out[..n].split_at_mut(groups * L::N);
        if STREAM {
            for ((a, b), o) in qg.chunks_exact(L::N).zip(vg.chunks_exact(L::N)).zip(og.chunks_exact_mut(L::N))
            {
                prefetch_ahead::<L, _>(a);
                prefetch_ahead::<L, _>(b);
                L::stream_vec3(rotate_lanes(L::load_quat(a), L::load_vec3(b)), o)
            }
        } else {
            // The groups proper start on a `VEC3_ALIGN` boundary (whole aligned stores on
            // AVX2); the elements before it and after the last of them take the same lane
            // formulas through a padded group.
            let size = core::mem::size_of::<Vector3<L::S>>();
            let addr = og.as_ptr() as usize;
            let a = (0..L::N).find(|k| (addr + k * size) % L::VEC3_ALIGN == 0);
            let a = a.unwrap_or(0).min(og.len());
            let aligned = (addr + a * size) % L::VEC3_ALIGN == 0;
            let (qp, qg) = qg.split_at(a);
            let (vp, vg) = vg.split_at(a);
            let (op, og) = og.split_at_mut(a);
            rotate_each_partial::<L>(qp, vp, op);
            let store = |r: [L; 3], o: &mut [Vector3<L::S>]| {
                if aligned {
                    L::store_vec3_aligned(r, o)
                } else {
                    L::store_vec3(r, o)
                }
            };
            let groups = og.len() / L::N;
            let (qg, ql) = qg.split_at(groups * L::N);
            let (vg, vl) = vg.split_at(groups * L::N);
            let (og, ol) = og.split_at_mut(groups * L::N);
            if groups > 0 {
                // Group g + 1 is loaded before group g is computed and stored (as in
                // `to_mat3`).
                let (mut lq, mut lv) = (L::load_quat(qg), L::load_vec3(vg));
                let (body, last) = og.split_at_mut((groups - 1) * L::N);
                for (g, o) in body.chunks_exact_mut(L::N).enumerate() {
                    let (cq, cv) = (lq, lv);
                    lq = L::load_quat(&qg[(g + 1) * L::N..]);
                    lv = L::load_vec3(&vg[(g + 1) * L::N..]);
                    store(rotate_lanes(cq, cv), o);
                }
                store(rotate_lanes(lq, lv), last);
            }
            rotate_each_partial::<L>(ql, vl, ol);
        }
        scalar::rotate_each(qr, vr, or);
    }
    with_stream!(L, body, (q, v), out, scalar::rotate_each)
}

#[inline(always)]
fn mul_lanes<L: Lanes>(a: [L; 4], b: [L; 4]) -> [L; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    // One product and three fused steps per component (16 operations per group, not 20):
    // the kernel is bound by its operation count, not by the latency of the chains.
    [
        aw.mul_add(bx, ax.mul_add(bw, ay.mul_sub(bz, az * by))),
        aw.mul_add(by, ay.mul_add(bw, az.mul_sub(bx, ax * bz))),
        aw.mul_add(bz, az.mul_add(bw, ax.mul_sub(by, ay * bx))),
        aw.mul_sub(bw, ax.mul_add(bx, ay.mul_add(by, az * bz))),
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
        // Equal lengths up front, so the loops below carry one bound instead of three.
        let n = a.len().min(b.len()).min(out.len());
        let (a, b, out) = (&a[..n], &b[..n], &mut out[..n]);
        let (a, b, out) = if STREAM {
            (a, b, out)
        } else {
            // In cache: two groups per iteration (half the loop overhead, which competes with
            // the shuffles and arithmetic for the same ports).
            let m = n - n % (2 * L::N);
            let (a2, a) = a.split_at(m);
            let (b2, b) = b.split_at(m);
            let (o2, out) = out.split_at_mut(m);
            let pairs = a2.chunks_exact(2 * L::N).zip(b2.chunks_exact(2 * L::N));
            for ((x, y), o) in pairs.zip(o2.chunks_exact_mut(2 * L::N)) {
                let (x0, x1) = x.split_at(L::N);
                let (y0, y1) = y.split_at(L::N);
                let (o0, o1) = o.split_at_mut(L::N);
                // The output lines ahead for writing: at 1,024 f64 elements inputs and output
                // no longer fit in L1 (≈ 20% faster there; neutral for f32).
                prefetch_write_ahead::<L, _>(o0);
                prefetch_write_ahead::<L, _>(o1);
                let r0 = mul_lanes(L::load_quat_any(x0), L::load_quat_any(y0));
                let r1 = mul_lanes(L::load_quat_any(x1), L::load_quat_any(y1));
                L::store_quat_any(r0, o0);
                L::store_quat_any(r1, o1);
            }
            (a, b, out)
        };
        let mut ca = a.chunks_exact(L::N);
        let mut cb = b.chunks_exact(L::N);
        let mut co = out.chunks_exact_mut(L::N);
        for ((x, y), o) in (&mut ca).zip(&mut cb).zip(&mut co) {
            if STREAM {
                prefetch_ahead::<L, _>(x);
                prefetch_ahead::<L, _>(y);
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

/// sin r / r as a polynomial in z = r², r ∈ [0, π/2].
#[inline(always)]
fn sinc_half_pi<L: Lanes>(z: L) -> L {
    let c = L::S::SINC;
    let one = L::splat(L::S::ONE);
    if c.len() == 4 {
        // Estrin's scheme: the chain is 3 operations deep instead of 5 (slerp's lanes wait on
        // latency more than on issue).
        let hi = z.mul_add(L::splat(c[0]), L::splat(c[1]));
        let lo = z.mul_add(L::splat(c[2]), L::splat(c[3]));
        z.mul_add((z * z).mul_add(hi, lo), one)
    } else {
        z.mul_add(horner(z, c), one)
    }
}

/// Slerp of one group at one t strictly inside (0, 1), with the weights written as
/// sin(tθ)/sin θ = t · S(t²θ²) / S(θ²), S(z) = sin √z / √z: no 0/0 as θ → 0 (S(0) = 1 gives
/// the chord weights 1 − t, t exactly, so no special case for d ≈ 1), no sin θ from a second
/// square root, and a divisor S(θ²) ∈ [2/π, 1]. d is clamped to 1 (rounding of unit inputs),
/// keeping NaN.
#[inline(always)]
fn slerp_inner_lanes<L: Lanes>(a: [L; 4], b: [L; 4], t: L, u: L, t2: L, u2: L) -> [L; 4] {
    // a and b in the raw layout: only the dot products and the weights are per lane.
    let d = L::raw_dot(a, b);
    // Put b on a's hemisphere (−0 is not flipped, as in the scalar code): b's weight takes
    // the sign instead of b.
    let flip = d.lt(L::splat(L::S::ZERO)).and(L::sign_bit());
    let one = L::splat(L::S::ONE);
    let d = one.min(d.abs());
    let z = if L::S::ACOS_SQ.is_empty() {
        let theta = acos_unit(d);
        theta * theta
    } else {
        // 1 − d is exact for d ≥ ½ (Sterbenz), so θ² keeps its relative accuracy as θ → 0.
        let e = one - d;
        // The five high coefficients in parallel with the four low ones (Horner each), joined
        // by e⁴: 5 dependent operations instead of 8 (slerp's lanes wait on latency).
        let (hi, lo) = L::S::ACOS_SQ.split_at(5);
        let e2 = e * e;
        e * (e2 * e2).mul_add(horner(e, hi), horner(e, lo))
    };
    // The numerators wait on z only, so just one product follows the division.
    let inv = L::splat(L::S::ONE) / sinc_half_pi(z);
    let wa = (u * sinc_half_pi(u2 * z)) * inv;
    let wb = (t * sinc_half_pi(t2 * z)) * inv;
    L::raw_combine(a, wa, b, wb.xor(flip))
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

/// Each of `N` f64 constants in a register (a loop, not a closure: see `each!`).
#[inline(always)]
fn splat_all<L: Lanes, const N: usize>(c: [f64; N]) -> [L; N] {
    let mut r = [L::splat(L::S::ZERO); N];
    for i in 0..N {
        r[i] = L::splat(L::S::from_f64(c[i]));
    }
    r
}

/// The weight of `Quaternion::slerp_fast` (interp.rs `fast_weight`, t·Q(t²H)), lane by lane,
/// fused and expanded in powers of H = θ²: (t + t³q₁H) + H²(t⁵q₂ + t⁷q₃H). The tᵏqᵢ do not
/// depend on the dot products (hoisted out of the loop when t is one scalar), so two steps
/// follow H instead of four (1,024 pairs at one t: f64 4.71 → 4.47 ns, f32 2.14 → 1.98–2.16).
/// The scalar form keeps Estrin's form in z = t²H, which measured faster there (f64 12.0 vs
/// 13.3 ns): without FMA the expansion costs more operations than it takes off the chain.
#[inline(always)]
fn fast_weight<L: Lanes>(t: L, theta2: L, theta4: L) -> L {
    let q = splat_all::<L, 3>(crate::interp::FAST_Q);
    let u = t * t;
    let t3 = t * u;
    let t5 = t3 * u;
    let t7 = t5 * u;
    theta4.mul_add((t7 * q[2]).mul_add(theta2, t5 * q[1]), (t3 * q[0]).mul_add(theta2, t))
}

/// The weights of `Quaternion::slerp_fast` per lane from the dot products `d`: a's, b's with
/// the sign of `d`, and 1/|wa a + wb b| (θ² as `interp::fast_theta2`).
#[inline(always)]
fn slerp_fast_weights<L: Lanes>(d: L, t: L) -> (L, L, L) {
    let one = L::splat(L::S::ONE);
    let h = splat_all::<L, 6>(crate::interp::FAST_H);
    let x = d.abs();
    let x2 = x * x;
    let x4 = x2 * x2;
    let theta2 = x4.mul_add(x.mul_add(h[5], h[4]), x2.mul_add(x.mul_add(h[3], h[2]), x.mul_add(h[1], h[0])));
    let theta4 = theta2 * theta2;
    let wa = fast_weight(one - t, theta2, theta4);
    let wb = fast_weight(t, theta2, theta4);
    // copysign(weight, d)
    let wbs = wb.abs().or(d.and(L::sign_bit()));
    let n2 = wa.mul_add(wa, wb.mul_add(wb, (wa * wb) * (x + x)));
    (wa, wbs, one / n2.sqrt())
}

/// `Quaternion::slerp_fast` of one group (never needs the scalar path): the scalar formula
/// lane by lane.
#[inline(always)]
fn slerp_fast_lanes<L: Lanes>(a: [L; 4], b: [L; 4], t: L) -> Option<[L; 4]> {
    let (wa, wbs, inv) = slerp_fast_weights(dot4(a, b), t);
    let q = [
        a[0].mul_add(wa, b[0] * wbs),
        a[1].mul_add(wa, b[1] * wbs),
        a[2].mul_add(wa, b[2] * wbs),
        a[3].mul_add(wa, b[3] * wbs),
    ];
    Some([q[0] * inv, q[1] * inv, q[2] * inv, q[3] * inv])
}

/// `slerp_fast_lanes` at one t in the raw layout: only the dot products and the weights are
/// per lane, so the normalisation folds into the weights and no transpose is needed (as
/// `slerp_inner_lanes`; the transposes were most of the fast kernel's cost, which left it
/// slower than the exact one). A few ulp from the scalar path (the division is a product).
#[inline(always)]
fn slerp_fast_raw<L: Lanes>(a: [L; 4], b: [L; 4], t: L) -> [L; 4] {
    let (wa, wbs, inv) = slerp_fast_weights(L::raw_dot(a, b), t);
    L::raw_combine(a, wa * inv, b, wbs * inv)
}

type Q<L> = Quaternion<<L as Lanes>::S>;
/// A scalar pair kernel at one `t` (the groups the lanes decline, heads and tails).
type PairsScalar<L> = fn(&[Q<L>], &[Q<L>], <L as Lanes>::S, &mut [Q<L>]);

/// The lane kernel of a pair interpolation at one `t`, with its per-call constants. (A trait
/// with `#[inline(always)]` rather than a closure: closures are separate functions without
/// the entry point's target features, and their intrinsics would not inline.)
trait OneT<L: Lanes>: Copy {
    /// True when `lanes` takes and returns the raw layout (`load_quat_raw`), false for x, y,
    /// z, w registers (`load_quat_any`).
    const RAW: bool = false;
    /// Interpolates a group; `None` sends it to the scalar path.
    fn lanes(self, a: [L; 4], b: [L; 4]) -> Option<[L; 4]>;
}

/// Slerp strictly inside (0, 1): t, 1 − t and their squares.
#[derive(Clone, Copy)]
struct SlerpInner<L>(L, L, L, L);
impl<L: Lanes> OneT<L> for SlerpInner<L> {
    const RAW: bool = true;
    #[inline(always)]
    fn lanes(self, a: [L; 4], b: [L; 4]) -> Option<[L; 4]> {
        Some(slerp_inner_lanes(a, b, self.0, self.1, self.2, self.3))
    }
}

/// Slerp at any t (the ends exactly, extrapolation, NaN).
#[derive(Clone, Copy)]
struct SlerpAny<L>(L);
impl<L: Lanes> OneT<L> for SlerpAny<L> {
    #[inline(always)]
    fn lanes(self, a: [L; 4], b: [L; 4]) -> Option<[L; 4]> {
        slerp_lanes(a, b, self.0)
    }
}

#[derive(Clone, Copy)]
struct Nlerp<L>(L);
impl<L: Lanes> OneT<L> for Nlerp<L> {
    #[inline(always)]
    fn lanes(self, a: [L; 4], b: [L; 4]) -> Option<[L; 4]> {
        nlerp_lanes(a, b, self.0)
    }
}

#[derive(Clone, Copy)]
struct SlerpFast<L>(L);
impl<L: Lanes> OneT<L> for SlerpFast<L> {
    const RAW: bool = true;
    #[inline(always)]
    fn lanes(self, a: [L; 4], b: [L; 4]) -> Option<[L; 4]> {
        Some(slerp_fast_raw(a, b, self.0))
    }
}

/// A pair interpolation at one `t` over whole slices: `k` interpolates the groups (the choice
/// of kernel made once per call, so the loop holds no dispatch); groups it declines go to
/// `scalar(a, b, t, out)`, which also takes the tail and, for streaming outputs, the head.
#[inline(always)]
fn pairs_one_t<L: Lanes, K: OneT<L>>(
    k: K,
    scalar: PairsScalar<L>,
    a: &[Q<L>],
    b: &[Q<L>],
    t: L::S,
    out: &mut [Q<L>],
) {
    #[inline(always)]
    fn body<L: Lanes, K: OneT<L>, const STREAM: bool>(
        k: K,
        scalar: PairsScalar<L>,
        a: &[Q<L>],
        b: &[Q<L>],
        t: L::S,
        out: &mut [Q<L>],
    ) {
        let mut ca = a.chunks_exact(L::N);
        let mut cb = b.chunks_exact(L::N);
        let mut co = out.chunks_exact_mut(L::N);
        for ((x, y), o) in (&mut ca).zip(&mut cb).zip(&mut co) {
            if STREAM {
                prefetch_ahead::<L, _>(x);
                prefetch_ahead::<L, _>(y);
            }
            // One t for all lanes, so any lane order of the quaternions will do.
            let (qx, qy) = if K::RAW {
                (L::load_quat_raw(x), L::load_quat_raw(y))
            } else {
                (L::load_quat_any(x), L::load_quat_any(y))
            };
            match k.lanes(qx, qy) {
                Some(r) if STREAM && K::RAW => L::stream_quat_raw(r, o),
                Some(r) if STREAM => L::stream_quat_any(r, o),
                Some(r) if K::RAW => L::store_quat_raw(r, o),
                Some(r) => L::store_quat_any(r, o),
                None => scalar(x, y, t, o),
            }
        }
        scalar(ca.remainder(), cb.remainder(), t, co.into_remainder());
    }
    match stream_head::<L, _>(out) {
        Some(h) => {
            let (head, tail) = out.split_at_mut(h);
            let (a0, a1) = a.split_at(h.min(a.len()));
            let (b0, b1) = b.split_at(h.min(b.len()));
            scalar(a0, b0, t, head);
            body::<L, K, true>(k, scalar, a1, b1, t, tail);
            L::fence();
        }
        None => body::<L, K, false>(k, scalar, a, b, t, out),
    }
}

/// Runs a lane kernel `$lanes(a, b, t)` with one `t` per element over whole groups; the
/// groups it declines and the tail go to `$scalar` (a per-element-`t` scalar kernel).
macro_rules! pairs_each_t {
    ($lanes:ident, $scalar:path, $a:expr, $b:expr, $t:expr, $out:expr) => {{
        let mut ca = $a.chunks_exact(L::N);
        let mut cb = $b.chunks_exact(L::N);
        let mut ct = $t.chunks_exact(L::N);
        let mut co = $out.chunks_exact_mut(L::N);
        for (((x, y), tt), o) in (&mut ca).zip(&mut cb).zip(&mut ct).zip(&mut co) {
            match $lanes(L::load_quat(x), L::load_quat(y), L::load(tt)) {
                Some(r) => L::store_quat(r, o),
                None => $scalar(x, y, tt, o),
            }
        }
        $scalar(ca.remainder(), cb.remainder(), ct.remainder(), co.into_remainder());
    }};
}

#[inline(always)]
pub(crate) fn slerp_pairs<L: Lanes>(a: &[Q<L>], b: &[Q<L>], t: L::S, out: &mut [Q<L>]) {
    let s = scalar::slerp_pairs::<L::S>;
    if L::S::ZERO < t && t < L::S::ONE {
        let u = L::S::ONE - t;
        let k = SlerpInner(L::splat(t), L::splat(u), L::splat(t * t), L::splat(u * u));
        pairs_one_t(k, s, a, b, t, out)
    } else {
        pairs_one_t(SlerpAny(L::splat(t)), s, a, b, t, out)
    }
}

#[inline(always)]
pub(crate) fn slerp_pairs_each<L: Lanes>(a: &[Q<L>], b: &[Q<L>], t: &[L::S], out: &mut [Q<L>]) {
    pairs_each_t!(slerp_lanes, scalar::slerp_pairs_each, a, b, t, out)
}

#[inline(always)]
pub(crate) fn nlerp_pairs<L: Lanes>(a: &[Q<L>], b: &[Q<L>], t: L::S, out: &mut [Q<L>]) {
    pairs_one_t(Nlerp(L::splat(t)), scalar::nlerp_pairs::<L::S>, a, b, t, out)
}

#[inline(always)]
pub(crate) fn nlerp_pairs_each<L: Lanes>(a: &[Q<L>], b: &[Q<L>], t: &[L::S], out: &mut [Q<L>]) {
    pairs_each_t!(nlerp_lanes, scalar::nlerp_pairs_each, a, b, t, out)
}

#[inline(always)]
pub(crate) fn slerp_fast_pairs<L: Lanes>(a: &[Q<L>], b: &[Q<L>], t: L::S, out: &mut [Q<L>]) {
    pairs_one_t(SlerpFast(L::splat(t)), scalar::slerp_fast_pairs::<L::S>, a, b, t, out)
}

#[inline(always)]
pub(crate) fn slerp_fast_pairs_each<L: Lanes>(a: &[Q<L>], b: &[Q<L>], t: &[L::S], out: &mut [Q<L>]) {
    pairs_each_t!(slerp_fast_lanes, scalar::slerp_fast_pairs_each, a, b, t, out)
}

/// `Quaternion::to_mat3`'s formulas with the products fused into the sums (19 operations
/// instead of 24; a few ulp from the scalar path), lane by lane.
#[inline(always)]
fn mat3_lanes<L: Lanes>(q: [L; 4]) -> [L; 9] {
    let [x, y, z, w] = q;
    let one = L::splat(L::S::ONE);
    let (x2, y2, z2) = (x + x, y + y, z + z);
    let (one_yy, one_zz) = (one - y * y2, one - z * z2);
    let (wx, wy, wz) = (w * x2, w * y2, w * z2);
    [
        y.neg_mul_add(y2, one_zz),
        x.mul_add(y2, wz),
        x.mul_sub(z2, wy),
        x.mul_sub(y2, wz),
        x.neg_mul_add(x2, one_zz),
        y.mul_add(z2, wx),
        x.mul_add(z2, wy),
        y.mul_sub(z2, wx),
        x.neg_mul_add(x2, one_yy),
    ]
}

/// Fewer than `N` elements with `mat3_lanes` (the bits of a whole group: every lane is
/// computed alone), through a padded copy.
#[inline(always)]
fn to_mat3_partial<L: Lanes>(q: &[Quaternion<L::S>], out: &mut [Matrix3<L::S>]) {
    let n = q.len().min(out.len());
    if n == 0 {
        return;
    }
    assert!(n < L::N && L::N <= 8);
    let mut tm = [Matrix3::ZERO; 8];
    L::store_mat3(mat3_lanes(L::load_quat(&pad8(&q[..n]))), &mut tm);
    out[..n].copy_from_slice(&tm[..n]);
}

/// `mat3_groups` stores: all with `store_mat3_aligned`, all with `store_mat3`, or chosen per
/// group by its `aligned` argument.
const ALIGNED: u8 = 0;
const UNALIGNED: u8 = 1;
const EITHER: u8 = 2;

/// Whole groups of `to_mat3` (`q.len()` a multiple of `N`, as `out`'s), stored with
/// `store_mat3_aligned` (`aligned`: `out` starts on a `MAT3_ALIGN` boundary) or `store_mat3`,
/// `STORE` fixing the choice at compile time (`ALIGNED`, `UNALIGNED`) or not (`EITHER`).
/// Software-pipelined: group g + 1 is loaded before group g is computed and stored, so the
/// next loads overlap this group's arithmetic, shuffles and stores (the out-of-order window
/// alone does not do it). Computing g + 1 ahead as well was faster in some processes but
/// spilled registers to the stack, whose address then decided the speed: one stage keeps
/// every value in registers.
#[inline(always)]
fn mat3_groups<L: Lanes, const STORE: u8>(qg: &[Quaternion<L::S>], og: &mut [Matrix3<L::S>], aligned: bool) {
    let groups = qg.len() / L::N;
    if groups == 0 {
        return;
    }
    let aligned = match STORE {
        ALIGNED => true,
        UNALIGNED => false,
        _ => aligned,
    };
    let load = |q: &[Quaternion<L::S>]| if aligned { L::load_quat_for_mat3(q) } else { L::load_quat(q) };
    let store = |m: [L; 9], o: &mut [Matrix3<L::S>]| {
        if aligned {
            L::store_mat3_aligned(m, o)
        } else {
            L::store_mat3(m, o)
        }
    };
    let mut ld = load(qg);
    let (body, last) = og.split_at_mut((groups - 1) * L::N);
    for (g, o) in body.chunks_exact_mut(L::N).enumerate() {
        prefetch_write_ahead::<L, _>(o);
        let cur = ld;
        ld = load(&qg[(g + 1) * L::N..]);
        store(mat3_lanes(cur), o);
    }
    store(mat3_lanes(ld), last);
}

#[inline(always)]
pub(crate) fn to_mat3<L: Lanes>(q: &[Quaternion<L::S>], out: &mut [Matrix3<L::S>]) {
    #[inline(always)]
    fn body<L: Lanes, const STREAM: bool>(q: &[Quaternion<L::S>], out: &mut [Matrix3<L::S>]) {
        let size = core::mem::size_of::<Matrix3<L::S>>();
        let n = q.len().min(out.len());
        let (q, out) = (&q[..n], &mut out[..n]);
        // Which elements take the scalar formulas is fixed by the 16-byte rule below (a head
        // of up to 3 elements to a 16-byte boundary, and the tail after whole groups from
        // there), so the results do not change with the store pattern.
        let addr = out.as_ptr() as usize;
        let h = if STREAM { 0 } else { (0..4).find(|k| (addr + k * size) % 16 == 0).unwrap_or(0) };
        let h = h.min(n);
        let t = n - (n - h) % L::N;
        let (out, tail) = out.split_at_mut(t);
        let (q, qt) = q.split_at(t);
        let (head, out) = out.split_at_mut(h);
        let (qh, q) = q.split_at(h);
        scalar::to_mat3(qh, head);
        scalar::to_mat3(qt, tail);
        if STREAM {
            for (i, o) in q.chunks_exact(L::N).zip(out.chunks_exact_mut(L::N)) {
                prefetch_ahead::<L, _>(i);
                L::stream_mat3(mat3_lanes(L::load_quat(i)), o)
            }
            return;
        }
        // The groups proper start on a `MAT3_ALIGN` boundary (whole aligned 256-bit stores on
        // AVX2, which never straddle a cache line and fill lines coming from L2 faster than
        // 16-byte ones); the elements before it and after the last whole group take the same
        // lane formulas through a padded group.
        let addr = out.as_ptr() as usize;
        let a = (0..L::N).find(|k| (addr + k * size) % L::MAT3_ALIGN == 0);
        let a = a.unwrap_or(0).min(out.len());
        let (pre, out) = out.split_at_mut(a);
        let (qp, q) = q.split_at(a);
        to_mat3_partial::<L>(qp, pre);
        let aligned = (addr + a * size) % L::MAT3_ALIGN == 0;
        let groups = q.len() / L::N;
        let (qg, qr) = q.split_at(groups * L::N);
        let (og, or) = out.split_at_mut(groups * L::N);
        match (L::MAT3_LOOP_PER_STORE, aligned) {
            (true, true) => mat3_groups::<L, ALIGNED>(qg, og, true),
            (true, false) => mat3_groups::<L, UNALIGNED>(qg, og, false),
            (false, _) => mat3_groups::<L, EITHER>(qg, og, aligned),
        }
        to_mat3_partial::<L>(qr, or);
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
        // A nested fn rather than a closure (see `each!`).
        #[inline(always)]
        fn pick<L: Lanes>(c: (L, L, L), x: L, y: L, z: L, w: L) -> L {
            L::select(c.0, L::select(c.1, x, y), L::select(c.2, z, w))
        }
        let c = (c_xy, c_x, c_z);
        let (one_m22, one_p22) = (one - m22, one + m22);
        let t = pick(c, one_m22 + d01, one_m22 - d01, one_p22 - s01, one_p22 + s01);
        let s = half / t.sqrt();
        let h = t * s;
        let a = (m21 - m12) * s;
        let b = (m02 - m20) * s;
        let cz = (m10 - m01) * s;
        let d = (m01 + m10) * s;
        let e = (m02 + m20) * s;
        let f = (m12 + m21) * s;
        L::store_quat(
            [pick(c, h, d, e, a), pick(c, d, h, f, b), pick(c, e, f, h, cz), pick(c, a, b, cz, h)],
            o,
        );
    }
    scalar::from_mat3(cm.remainder(), co.into_remainder());
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use alloc::vec;

    /// The streaming head makes the rest of a large output start on the backend's streaming
    /// alignment, is shorter than a group, and is `None` for small outputs. (Only constants of
    /// the register types are used, so this runs on any x86-64 CPU.)
    fn check_head<L: Lanes>() {
        let n = STREAM_MIN_BYTES / core::mem::size_of::<Matrix3<L::S>>() + 16;
        let m = vec![Matrix3::<L::S>::ZERO; n];
        let v = vec![Vector3::<L::S>::ZERO; n * 3];
        let q = vec![Quaternion::<L::S>::ZERO; n * 3];
        let size = core::mem::size_of::<L::S>();
        let mut heads = [false; 8];
        for off in 0..16 {
            let h = stream_head::<L, _>(&m[off..]).expect("large output streams");
            assert!(h < L::N);
            assert_eq!((m[off..].as_ptr() as usize + h * 9 * size) % L::STREAM_ALIGN, 0);
            heads[h] = true;
            let h = stream_head::<L, _>(&v[off..]).expect("large output streams");
            assert!(h < L::N);
            assert_eq!((v[off..].as_ptr() as usize + h * 3 * size) % L::STREAM_ALIGN, 0);
            // A quaternion buffer aligned to min(quaternion size, STREAM_ALIGN) always has a
            // head (f32: 16 bytes, f64: 32); others are written without streaming stores.
            if q.as_ptr() as usize % (4 * size).min(L::STREAM_ALIGN) == 0 {
                let h = stream_head::<L, _>(&q[off..]).expect("large output streams");
                assert!(h < L::N);
                assert_eq!((q[off..].as_ptr() as usize + h * 4 * size) % L::STREAM_ALIGN, 0);
            }
        }
        // 16 consecutive starts of a 36- or 72-byte element reach every head length below N.
        assert!(heads[..L::N].iter().all(|&x| x));
        assert!(stream_head::<L, _>(&m[..1000]).is_none());
    }

    #[test]
    fn streaming_heads_align_the_rest() {
        check_head::<super::super::sse2::F32x4>();
        check_head::<super::super::avx2::F32x8>();
        check_head::<super::super::avx2::F64x4>();
        assert_eq!(<super::super::avx2::F32x8 as Lanes>::STREAM_ALIGN, 32);
        assert_eq!(<super::super::avx2::F64x4 as Lanes>::STREAM_ALIGN, 32);
    }
}
