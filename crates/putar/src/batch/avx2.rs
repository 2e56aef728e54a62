//! AVX2 + FMA kernels: 8 lanes of `f32` (`__m256`) and 4 lanes of `f64` (`__m256d`).
//!
//! Module invariant: the register methods below use AVX/FMA instructions, so they may only run
//! on a CPU that has AVX2 and FMA. They are crate-private and only called from the
//! `#[target_feature(enable = "avx2,fma")]` entry points at the end of this file, which are only
//! reachable through the tables `F32` / `F64`, which `Batch` hands out only after
//! `is_x86_feature_detected!("avx2")` and `("fma")` returned true.
#![allow(unsafe_code)]

use super::lanes::{each, Lanes};
use super::sse2::{deinterleave3_body, interleave3_body, mat3_chunks_body, sh};
use crate::{Matrix3, Quaternion, Vector3};
use core::arch::x86_64::*;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// Runs AVX intrinsics.
macro_rules! avx {
    ($e:expr) => {
        // SAFETY: module invariant above: only executed on CPUs with AVX2 and FMA, from inside
        // the target-feature entry points of this module.
        unsafe { $e }
    };
}

/// Eight `f32` lanes.
#[derive(Clone, Copy)]
pub(crate) struct F32x8(__m256);
/// Four `f64` lanes.
#[derive(Clone, Copy)]
pub(crate) struct F64x4(__m256d);

macro_rules! ops {
    ($t:ident, $add:ident, $sub:ident, $mul:ident, $div:ident, $xor:ident, $splat:ident, $neg0:expr) => {
        impl Add for $t {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                $t(avx!($add(self.0, o.0)))
            }
        }
        impl Sub for $t {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                $t(avx!($sub(self.0, o.0)))
            }
        }
        impl Mul for $t {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                $t(avx!($mul(self.0, o.0)))
            }
        }
        impl Div for $t {
            type Output = Self;
            #[inline(always)]
            fn div(self, o: Self) -> Self {
                $t(avx!($div(self.0, o.0)))
            }
        }
        impl Neg for $t {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                $t(avx!($xor(self.0, $splat($neg0))))
            }
        }
    };
}

ops!(
    F32x8,
    _mm256_add_ps,
    _mm256_sub_ps,
    _mm256_mul_ps,
    _mm256_div_ps,
    _mm256_xor_ps,
    _mm256_set1_ps,
    -0.0f32
);
ops!(
    F64x4,
    _mm256_add_pd,
    _mm256_sub_pd,
    _mm256_mul_pd,
    _mm256_div_pd,
    _mm256_xor_pd,
    _mm256_set1_pd,
    -0.0f64
);

/// One integer unpack (`vpunpck*`) of two registers of f32 bits. Inline assembly, because the
/// compiler rewrites the intrinsics into the floating-point unpacks (same bits): on Intel cores
/// from Ice Lake on the integer forms issue on two ports and the floating-point ones on one,
/// and the quaternion kernels are bound by their shuffles.
macro_rules! int_unpack {
    ($ins:literal, $a:expr, $b:expr) => {{
        let (a, b): (__m256, __m256) = ($a, $b);
        let out: __m256;
        // SAFETY: a register-only AVX2 instruction (no memory, stack or flags); AVX2 per the
        // module invariant.
        unsafe {
            core::arch::asm!(
                concat!($ins, " {o}, {a}, {b}"),
                o = lateout(ymm_reg) out,
                a = in(ymm_reg) a,
                b = in(ymm_reg) b,
                options(pure, nomem, nostack, preserves_flags),
            )
        };
        out
    }};
}

/// Registers `c` whose low halves belong at 16-byte slot k and high halves at slot N + k of
/// the output (the layout `store_halves!` writes) as the N whole 32-byte registers of slots
/// (2j, 2j + 1), for the streaming stores, which want whole aligned registers. `$perm` is
/// `_mm256_permute2f128_ps` or `_pd`.
macro_rules! whole_of_halves {
    ($perm:ident, $c:expr, 3) => {{
        let c = $c;
        [$perm::<0x20>(c[0], c[1]), $perm::<0x30>(c[2], c[0]), $perm::<0x31>(c[1], c[2])]
    }};
    ($perm:ident, $c:expr, 4) => {{
        let c = $c;
        [
            $perm::<0x20>(c[0], c[1]),
            $perm::<0x20>(c[2], c[3]),
            $perm::<0x31>(c[0], c[1]),
            $perm::<0x31>(c[2], c[3]),
        ]
    }};
    ($perm:ident, $c:expr, 9) => {{
        let c = $c;
        [
            $perm::<0x20>(c[0], c[1]),
            $perm::<0x20>(c[2], c[3]),
            $perm::<0x20>(c[4], c[5]),
            $perm::<0x20>(c[6], c[7]),
            $perm::<0x30>(c[8], c[0]),
            $perm::<0x31>(c[1], c[2]),
            $perm::<0x31>(c[3], c[4]),
            $perm::<0x31>(c[5], c[6]),
            $perm::<0x31>(c[7], c[8]),
        ]
    }};
}

/// A 256-bit register type with its two aligned whole-register stores: streaming
/// (`vmovntps` / `vmovntpd`, past the cache) and ordinary (`vmovaps` / `vmovapd`).
trait WholeStore: Copy {
    type Elem;
    /// # Safety
    /// 32 bytes at `p` writable and 32-byte aligned; AVX (module invariant).
    unsafe fn stream_to(self, p: *mut Self::Elem);
    /// # Safety
    /// As [`WholeStore::stream_to`].
    unsafe fn store_to(self, p: *mut Self::Elem);
}
impl WholeStore for __m256 {
    type Elem = f32;
    #[inline(always)]
    unsafe fn stream_to(self, p: *mut f32) {
        // SAFETY: the caller's contract.
        unsafe { _mm256_stream_ps(p, self) }
    }
    #[inline(always)]
    unsafe fn store_to(self, p: *mut f32) {
        // SAFETY: the caller's contract.
        unsafe { _mm256_store_ps(p, self) }
    }
}
impl WholeStore for __m256d {
    type Elem = f64;
    #[inline(always)]
    unsafe fn stream_to(self, p: *mut f64) {
        // SAFETY: the caller's contract.
        unsafe { _mm256_stream_pd(p, self) }
    }
    #[inline(always)]
    unsafe fn store_to(self, p: *mut f64) {
        // SAFETY: the caller's contract.
        unsafe { _mm256_store_pd(p, self) }
    }
}

/// Writes the registers to consecutive 32-byte blocks from `p`, streamed past the cache
/// (`STREAM`) or stored into it.
///
/// # Safety
/// 32·N bytes at `p` writable and `p` 32-byte aligned; AVX (module invariant).
#[inline(always)]
unsafe fn write_whole<const STREAM: bool, R: WholeStore, const N: usize>(p: *mut R::Elem, s: [R; N]) {
    let step = 32 / core::mem::size_of::<R::Elem>();
    for (k, x) in s.iter().enumerate() {
        // SAFETY: block k lies inside the caller's 32·N bytes and stays 32-byte aligned.
        unsafe {
            if STREAM {
                x.stream_to(p.add(step * k))
            } else {
                x.store_to(p.add(step * k))
            }
        }
    }
}

/// The start of `out` as a pointer for whole aligned stores, after checking that `out` holds
/// at least `n` elements and starts on a 32-byte boundary.
#[inline(always)]
fn aligned_start<E, S>(out: &mut [E], n: usize) -> *mut S {
    assert!(out.len() >= n);
    let p = out.as_mut_ptr() as *mut S;
    assert!(p as usize % 32 == 0, "whole aligned stores need a 32-byte aligned start");
    p
}

/// 4×4 transpose within each 128-bit half (its own inverse).
#[inline(always)]
fn transpose4(r0: __m256, r1: __m256, r2: __m256, r3: __m256) -> [__m256; 4] {
    avx!({
        let t0 = _mm256_unpacklo_ps(r0, r1);
        let t1 = _mm256_unpacklo_ps(r2, r3);
        let t2 = _mm256_unpackhi_ps(r0, r1);
        let t3 = _mm256_unpackhi_ps(r2, r3);
        [
            _mm256_shuffle_ps::<{ sh(0, 1, 0, 1) }>(t0, t1),
            _mm256_shuffle_ps::<{ sh(2, 3, 2, 3) }>(t0, t1),
            _mm256_shuffle_ps::<{ sh(0, 1, 0, 1) }>(t2, t3),
            _mm256_shuffle_ps::<{ sh(2, 3, 2, 3) }>(t2, t3),
        ]
    })
}

/// As `transpose4` with the integer unpacks, for the throughput-bound `*_quat_any` paths
/// (`mul_pairs` at 1,024 f32: ≈ 1.1 → 0.7 ns per element). `load_quat` and the rest keep the
/// floating-point unpacks: for `rotate_each` the integer form looked slower (within the noise
/// of the measuring machine; the integer/float domain crossing adds latency), not yet settled.
#[inline(always)]
fn transpose4_int(r0: __m256, r1: __m256, r2: __m256, r3: __m256) -> [__m256; 4] {
    avx!(transpose4_int_avx2(r0, r1, r2, r3))
}

/// `transpose4_int` proper (the assembly operands need the target feature on the function).
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn transpose4_int_avx2(r0: __m256, r1: __m256, r2: __m256, r3: __m256) -> [__m256; 4] {
    let t0 = int_unpack!("vpunpckldq", r0, r1);
    let t1 = int_unpack!("vpunpckldq", r2, r3);
    let t2 = int_unpack!("vpunpckhdq", r0, r1);
    let t3 = int_unpack!("vpunpckhdq", r2, r3);
    [
        int_unpack!("vpunpcklqdq", t0, t1),
        int_unpack!("vpunpckhqdq", t0, t1),
        int_unpack!("vpunpcklqdq", t2, t3),
        int_unpack!("vpunpckhqdq", t2, t3),
    ]
}

impl Lanes for F32x8 {
    type S = f32;
    const N: usize = 8;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        F32x8(avx!(_mm256_set1_ps(x)))
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        F32x8(avx!(_mm256_fmadd_ps(self.0, b.0, c.0)))
    }
    #[inline(always)]
    fn mul_sub(self, b: Self, c: Self) -> Self {
        F32x8(avx!(_mm256_fmsub_ps(self.0, b.0, c.0)))
    }
    #[inline(always)]
    fn neg_mul_add(self, b: Self, c: Self) -> Self {
        F32x8(avx!(_mm256_fnmadd_ps(self.0, b.0, c.0)))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F32x8(avx!(_mm256_sqrt_ps(self.0)))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F32x8(avx!(_mm256_andnot_ps(_mm256_set1_ps(-0.0), self.0)))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F32x8(avx!(_mm256_min_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> Self {
        F32x8(avx!(_mm256_cmp_ps::<_CMP_LT_OQ>(self.0, o.0)))
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self {
        F32x8(avx!(_mm256_cmp_ps::<_CMP_LE_OQ>(self.0, o.0)))
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self {
        F32x8(avx!(_mm256_cmp_ps::<_CMP_EQ_OQ>(self.0, o.0)))
    }
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        F32x8(avx!(_mm256_and_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        F32x8(avx!(_mm256_or_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn xor(self, o: Self) -> Self {
        F32x8(avx!(_mm256_xor_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn select(m: Self, a: Self, b: Self) -> Self {
        F32x8(avx!(_mm256_blendv_ps(b.0, a.0, m.0)))
    }
    #[inline(always)]
    fn any(m: Self) -> bool {
        avx!(_mm256_movemask_ps(m.0)) != 0
    }
    #[inline(always)]
    fn round(self) -> Self {
        F32x8(avx!(_mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(self.0)))
    }
    #[inline(always)]
    fn load(s: &[f32]) -> Self {
        assert!(s.len() >= 8);
        // SAFETY: eight f32 in bounds (asserted); unaligned load; AVX per the module invariant.
        F32x8(unsafe { _mm256_loadu_ps(s.as_ptr()) })
    }
    #[inline(always)]
    fn load_vec3(v: &[Vector3<f32>]) -> [Self; 3] {
        assert!(v.len() >= 8);
        let p = v.as_ptr() as *const f32;
        // SAFETY: 8 repr(C) vectors are 24 contiguous f32 in bounds (asserted). Low halves get
        // vectors 0–3 (f32 0..12), high halves vectors 4–7 (f32 12..24). AVX per the invariant.
        unsafe {
            let a = _mm256_loadu2_m128(p.add(12), p);
            let b = _mm256_loadu2_m128(p.add(16), p.add(4));
            let c = _mm256_loadu2_m128(p.add(20), p.add(8));
            let [x, y, z] = deinterleave3_body!(_mm256_shuffle_ps, a, b, c);
            [F32x8(x), F32x8(y), F32x8(z)]
        }
    }
    #[inline(always)]
    fn store_vec3(r: [Self; 3], out: &mut [Vector3<f32>]) {
        assert!(out.len() >= 8);
        let [a, b, c] = avx!(interleave3_body!(_mm256_shuffle_ps, r[0].0, r[1].0, r[2].0));
        let c = avx!([_mm256_castps_pd(a), _mm256_castps_pd(b), _mm256_castps_pd(c)]);
        // SAFETY: 24 f32 (96 bytes) in bounds of the exclusive slice (asserted); register k's
        // halves go to f32 4k and 12 + 4k.
        unsafe { store_halves_6(out.as_mut_ptr() as *mut u8, c) }
    }
    const VEC3_ALIGN: usize = 32;
    #[inline(always)]
    fn store_vec3_aligned(r: [Self; 3], out: &mut [Vector3<f32>]) {
        let p = aligned_start(out, 8);
        // SAFETY: 24 f32 (8 vectors, asserted) in bounds of the exclusive slice; every store
        // 32-byte aligned (start asserted, offsets multiples of 8 f32). AVX per the invariant.
        unsafe { write_whole::<false, _, 3>(p, vec3_wholes_f32(r)) }
    }
    #[inline(always)]
    fn has_stream() -> bool {
        true
    }
    const STREAM_ALIGN: usize = 32;
    #[inline(always)]
    fn stream_vec3(r: [Self; 3], out: &mut [Vector3<f32>]) {
        let p = aligned_start(out, 8);
        // SAFETY: as in `store_vec3_aligned`.
        unsafe { write_whole::<true, _, 3>(p, vec3_wholes_f32(r)) }
    }
    #[inline(always)]
    fn stream_quat(r: [Self; 4], out: &mut [Quaternion<f32>]) {
        let p = aligned_start(out, 8);
        let [r0, r1, r2, r3] = transpose4(r[0].0, r[1].0, r[2].0, r[3].0);
        // Row k holds quaternion k (low half) and k + 4 (high half): pair the halves of
        // neighbouring rows into whole 32-byte stores of quaternions 2j, 2j + 1.
        let s = avx!(whole_of_halves!(_mm256_permute2f128_ps, [r0, r1, r2, r3], 4));
        // SAFETY: 32 f32 in bounds (asserted), each store 32-byte aligned. AVX per the
        // invariant.
        unsafe { write_whole::<true, _, 4>(p, s) }
    }
    #[inline(always)]
    fn stream_mat3(r: [Self; 9], out: &mut [Matrix3<f32>]) {
        let p = aligned_start(out, 8);
        // SAFETY: 72 f32 (8 matrices, asserted) in bounds of the exclusive slice; every store
        // 32-byte aligned (start asserted, offsets multiples of 8 f32). AVX per the invariant.
        unsafe { write_whole::<true, _, 9>(p, mat3_wholes_f32(r)) }
    }
    #[inline(always)]
    fn prefetch<E>(p: *const E) {
        // SAFETY: a prefetch is only a hint: it never faults and has no architectural effect,
        // whatever the address.
        unsafe { _mm_prefetch::<_MM_HINT_T0>(p as *const i8) }
    }
    #[inline(always)]
    fn prefetch_write<E>(p: *const E) {
        // SAFETY: a prefetch is only a hint: it never faults and has no architectural effect,
        // whatever the address. (Without the PRFCHW target feature this is a read prefetch,
        // which also brings the line into L1 ahead of the stores.)
        unsafe { _mm_prefetch::<_MM_HINT_ET0>(p as *const i8) }
    }
    #[inline(always)]
    fn fence() {
        avx!(_mm_sfence())
    }
    #[inline(always)]
    fn load_quat(q: &[Quaternion<f32>]) -> [Self; 4] {
        assert!(q.len() >= 8);
        let p = q.as_ptr() as *const f32;
        // SAFETY: 8 repr(C) quaternions are 32 contiguous f32 in bounds (asserted); row k holds
        // quaternion k (low half) and k + 4 (high half). AVX per the invariant.
        let r = unsafe { each!(k in [0, 1, 2, 3] => _mm256_loadu2_m128(p.add(4 * k + 16), p.add(4 * k))) };
        let t = transpose4(r[0], r[1], r[2], r[3]);
        each!(k in [0, 1, 2, 3] => F32x8(t[k]))
    }
    #[inline(always)]
    fn store_quat(r: [Self; 4], out: &mut [Quaternion<f32>]) {
        assert!(out.len() >= 8);
        let rows = transpose4(r[0].0, r[1].0, r[2].0, r[3].0);
        let c = avx!(each!(k in [0, 1, 2, 3] => _mm256_castps_pd(rows[k])));
        // SAFETY: 32 f32 (128 bytes) in bounds of the exclusive slice (asserted); row k's
        // halves go to f32 4k and 16 + 4k.
        unsafe { store_halves_8(out.as_mut_ptr() as *mut u8, c) }
    }
    #[inline(always)]
    fn load_quat_any(q: &[Quaternion<f32>]) -> [Self; 4] {
        assert!(q.len() >= 8);
        let p = q.as_ptr() as *const f32;
        // SAFETY: 32 contiguous f32 in bounds (asserted); row k holds quaternions 2k and 2k+1,
        // so after the in-lane transpose the low halves hold quaternions 0, 2, 4, 6 and the
        // high halves 1, 3, 5, 7 (whole 256-bit loads, no inserts). AVX per the invariant.
        let r = unsafe { each!(k in [0, 1, 2, 3] => _mm256_loadu_ps(p.add(8 * k))) };
        let t = transpose4_int(r[0], r[1], r[2], r[3]);
        each!(k in [0, 1, 2, 3] => F32x8(t[k]))
    }
    #[inline(always)]
    fn store_quat_any(r: [Self; 4], out: &mut [Quaternion<f32>]) {
        assert!(out.len() >= 8);
        let rows = transpose4_int(r[0].0, r[1].0, r[2].0, r[3].0);
        let p = out.as_mut_ptr() as *mut f32;
        // SAFETY: 32 f32 in bounds of the exclusive slice (asserted); row k is quaternions 2k,
        // 2k+1 (the order of `load_quat_any`). AVX per the invariant.
        unsafe {
            for (k, row) in rows.iter().enumerate() {
                _mm256_storeu_ps(p.add(8 * k), *row);
            }
        }
    }
    #[inline(always)]
    fn stream_quat_any(r: [Self; 4], out: &mut [Quaternion<f32>]) {
        assert!(out.len() >= 8);
        let p = out.as_mut_ptr() as *mut f32;
        assert!(p as usize % 32 == 0, "streaming stores need a 32-byte aligned start");
        let rows = transpose4_int(r[0].0, r[1].0, r[2].0, r[3].0);
        // SAFETY: 32 f32 in bounds (asserted); row k (quaternions 2k, 2k+1) goes whole to the
        // 32-byte aligned f32 8k. AVX per the invariant.
        unsafe {
            for (k, row) in rows.iter().enumerate() {
                _mm256_stream_ps(p.add(8 * k), *row);
            }
        }
    }
    #[inline(always)]
    fn load_quat_raw(q: &[Quaternion<f32>]) -> [Self; 4] {
        assert!(q.len() >= 8);
        let p = q.as_ptr() as *const f32;
        // SAFETY: 32 contiguous f32 in bounds (asserted); register k holds quaternions 2k
        // (low half) and 2k+1 (high half) as stored. AVX per the invariant.
        unsafe { each!(k in [0, 1, 2, 3] => F32x8(_mm256_loadu_ps(p.add(8 * k)))) }
    }
    #[inline(always)]
    fn raw_dot(a: [Self; 4], b: [Self; 4]) -> Self {
        // Three horizontal adds leave the dot of quaternion 2k in lane k of the low half and
        // of 2k+1 in lane k of the high half: 9 operations instead of two transposes.
        avx!({
            let p = each!(k in [0, 1, 2, 3] => _mm256_mul_ps(a[k].0, b[k].0));
            F32x8(_mm256_hadd_ps(_mm256_hadd_ps(p[0], p[1]), _mm256_hadd_ps(p[2], p[3])))
        })
    }
    #[inline(always)]
    fn raw_combine(a: [Self; 4], wa: Self, b: [Self; 4], wb: Self) -> [Self; 4] {
        // Register k needs the weights of lane k of each half, broadcast over its half.
        avx!({
            let (wa, wb) = (wa.0, wb.0);
            let w = [
                (_mm256_permute_ps::<0x00>(wa), _mm256_permute_ps::<0x00>(wb)),
                (_mm256_permute_ps::<0x55>(wa), _mm256_permute_ps::<0x55>(wb)),
                (_mm256_permute_ps::<0xAA>(wa), _mm256_permute_ps::<0xAA>(wb)),
                (_mm256_permute_ps::<0xFF>(wa), _mm256_permute_ps::<0xFF>(wb)),
            ];
            each!(k in [0, 1, 2, 3] => F32x8(_mm256_fmadd_ps(a[k].0, w[k].0, _mm256_mul_ps(b[k].0, w[k].1))))
        })
    }
    #[inline(always)]
    fn store_quat_raw(r: [Self; 4], out: &mut [Quaternion<f32>]) {
        assert!(out.len() >= 8);
        let p = out.as_mut_ptr() as *mut f32;
        // SAFETY: 32 f32 in bounds of the exclusive slice (asserted); register k is
        // quaternions 2k, 2k+1 (the order of `load_quat_raw`). AVX per the invariant.
        unsafe {
            for (k, x) in r.iter().enumerate() {
                _mm256_storeu_ps(p.add(8 * k), x.0);
            }
        }
    }
    #[inline(always)]
    fn stream_quat_raw(r: [Self; 4], out: &mut [Quaternion<f32>]) {
        assert!(out.len() >= 8);
        let p = out.as_mut_ptr() as *mut f32;
        assert!(p as usize % 32 == 0, "streaming stores need a 32-byte aligned start");
        // SAFETY: 32 f32 in bounds (asserted); each register goes whole to the 32-byte aligned
        // f32 8k. AVX per the invariant.
        unsafe {
            for (k, x) in r.iter().enumerate() {
                _mm256_stream_ps(p.add(8 * k), x.0);
            }
        }
    }
    #[inline(always)]
    fn load_mat3(m: &[Matrix3<f32>]) -> [Self; 9] {
        assert!(m.len() >= 8);
        let p = m.as_ptr() as *const f32;
        // SAFETY: matrix k spans f32 9k..9k+9, k < 8, all in bounds (asserted); each 4-wide
        // load stays inside one matrix. AVX per the invariant.
        let (lo, hi, c) = unsafe {
            let lo = each!(k in [0, 1, 2, 3] => _mm256_loadu2_m128(p.add(9 * (k + 4)), p.add(9 * k)));
            let hi = each!(k in [0, 1, 2, 3] => _mm256_loadu2_m128(p.add(9 * (k + 4) + 4), p.add(9 * k + 4)));
            let l = each!(k in [0, 1, 2, 3, 4, 5, 6, 7] => *p.add(9 * k + 8));
            let c = _mm256_set_ps(l[7], l[6], l[5], l[4], l[3], l[2], l[1], l[0]);
            (lo, hi, c)
        };
        let a = transpose4(lo[0], lo[1], lo[2], lo[3]);
        let b = transpose4(hi[0], hi[1], hi[2], hi[3]);
        let r = [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], c];
        each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => F32x8(r[k]))
    }
    #[inline(always)]
    fn store_mat3(r: [Self; 9], out: &mut [Matrix3<f32>]) {
        assert!(out.len() >= 8);
        // Low halves hold matrices 0–3 (f32 0..36), high halves matrices 4–7 (f32 36..72),
        // so chunk h goes to 4h and 36 + 4h: in-lane shuffles only.
        let c = avx!(mat3_chunks_body!(_mm256_shuffle_ps, each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => r[k].0)));
        let c = avx!(each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => _mm256_castps_pd(c[k])));
        // SAFETY: 8 repr(C) matrices are 72 contiguous f32 (288 bytes) of the exclusive slice
        // (asserted); chunk h goes to f32 4h and 36 + 4h, i.e. bytes 16h and 144 + 16h.
        unsafe { store_halves_18(out.as_mut_ptr() as *mut u8, c) }
    }
    const MAT3_ALIGN: usize = 32;
    #[inline(always)]
    fn store_mat3_aligned(r: [Self; 9], out: &mut [Matrix3<f32>]) {
        let p = aligned_start(out, 8);
        // SAFETY: as in `stream_mat3`.
        unsafe { write_whole::<false, _, 9>(p, mat3_wholes_f32(r)) }
    }
}

/// Eight vectors (f32, structure of arrays) as the three whole 32-byte blocks of their memory
/// order: `store_vec3`'s halves (f32 0 a.lo, 4 b.lo, 8 c.lo, 12 a.hi, 16 b.hi, 20 c.hi) paired,
/// which fill a cache line or write-combining buffer in half the stores of 16-byte ones.
#[inline(always)]
fn vec3_wholes_f32(r: [F32x8; 3]) -> [__m256; 3] {
    let [a, b, c] = avx!(interleave3_body!(_mm256_shuffle_ps, r[0].0, r[1].0, r[2].0));
    avx!(whole_of_halves!(_mm256_permute2f128_ps, [a, b, c], 3))
}

/// Eight matrices (f32) as the nine whole 32-byte blocks of their memory order: chunk h's low
/// half goes to f32 4h, its high half to 36 + 4h, paired (f32 8j..8j+8), the middle block
/// straddling the two halves.
#[inline(always)]
fn mat3_wholes_f32(r: [F32x8; 9]) -> [__m256; 9] {
    let c = avx!(mat3_chunks_body!(_mm256_shuffle_ps, each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => r[k].0)));
    avx!(whole_of_halves!(_mm256_permute2f128_ps, c, 9))
}

impl Lanes for F64x4 {
    type S = f64;
    const N: usize = 4;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        F64x4(avx!(_mm256_set1_pd(x)))
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        F64x4(avx!(_mm256_fmadd_pd(self.0, b.0, c.0)))
    }
    #[inline(always)]
    fn mul_sub(self, b: Self, c: Self) -> Self {
        F64x4(avx!(_mm256_fmsub_pd(self.0, b.0, c.0)))
    }
    #[inline(always)]
    fn neg_mul_add(self, b: Self, c: Self) -> Self {
        F64x4(avx!(_mm256_fnmadd_pd(self.0, b.0, c.0)))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F64x4(avx!(_mm256_sqrt_pd(self.0)))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F64x4(avx!(_mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0)))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F64x4(avx!(_mm256_min_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> Self {
        F64x4(avx!(_mm256_cmp_pd::<_CMP_LT_OQ>(self.0, o.0)))
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self {
        F64x4(avx!(_mm256_cmp_pd::<_CMP_LE_OQ>(self.0, o.0)))
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self {
        F64x4(avx!(_mm256_cmp_pd::<_CMP_EQ_OQ>(self.0, o.0)))
    }
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        F64x4(avx!(_mm256_and_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        F64x4(avx!(_mm256_or_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn xor(self, o: Self) -> Self {
        F64x4(avx!(_mm256_xor_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn select(m: Self, a: Self, b: Self) -> Self {
        F64x4(avx!(_mm256_blendv_pd(b.0, a.0, m.0)))
    }
    #[inline(always)]
    fn any(m: Self) -> bool {
        avx!(_mm256_movemask_pd(m.0)) != 0
    }
    #[inline(always)]
    fn round(self) -> Self {
        F64x4(avx!(_mm256_round_pd::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(self.0)))
    }
    #[inline(always)]
    fn prefetch<E>(p: *const E) {
        // SAFETY: a prefetch is only a hint: it never faults and has no architectural effect,
        // whatever the address.
        unsafe { _mm_prefetch::<_MM_HINT_T0>(p as *const i8) }
    }
    #[inline(always)]
    fn prefetch_write<E>(p: *const E) {
        // SAFETY: as `prefetch` (a read prefetch without the PRFCHW target feature).
        unsafe { _mm_prefetch::<_MM_HINT_ET0>(p as *const i8) }
    }
    #[inline(always)]
    fn load(s: &[f64]) -> Self {
        assert!(s.len() >= 4);
        // SAFETY: four f64 in bounds (asserted); AVX per the module invariant.
        F64x4(unsafe { _mm256_loadu_pd(s.as_ptr()) })
    }
    #[inline(always)]
    fn load_vec3(v: &[Vector3<f64>]) -> [Self; 3] {
        assert!(v.len() >= 4);
        let p = v.as_ptr() as *const f64;
        // SAFETY: 4 repr(C) vectors are 12 contiguous f64 in bounds (asserted); low halves get
        // vectors 0–1, high halves vectors 2–3. AVX per the invariant.
        unsafe {
            let a = _mm256_loadu2_m128d(p.add(6), p);
            let b = _mm256_loadu2_m128d(p.add(8), p.add(2));
            let c = _mm256_loadu2_m128d(p.add(10), p.add(4));
            [
                F64x4(_mm256_shuffle_pd::<0b1010>(a, b)),
                F64x4(_mm256_shuffle_pd::<0b0101>(a, c)),
                F64x4(_mm256_shuffle_pd::<0b1010>(b, c)),
            ]
        }
    }
    #[inline(always)]
    fn store_vec3(r: [Self; 3], out: &mut [Vector3<f64>]) {
        assert!(out.len() >= 4);
        let [x, y, z] = [r[0].0, r[1].0, r[2].0];
        let c = avx!([
            _mm256_shuffle_pd::<0b0000>(x, y),
            _mm256_shuffle_pd::<0b1010>(z, x),
            _mm256_shuffle_pd::<0b1111>(y, z)
        ]);
        // SAFETY: 12 f64 (96 bytes) in bounds of the exclusive slice (asserted); c[k]'s halves
        // go to f64 2k and 6 + 2k.
        unsafe { store_halves_6(out.as_mut_ptr() as *mut u8, c) }
    }
    const VEC3_ALIGN: usize = 32;
    #[inline(always)]
    fn store_vec3_aligned(r: [Self; 3], out: &mut [Vector3<f64>]) {
        let p = aligned_start(out, 4);
        // SAFETY: 12 f64 (4 vectors, asserted) in bounds of the exclusive slice; every store
        // 32-byte aligned (start asserted, offsets multiples of 4 f64). AVX per the invariant.
        unsafe { write_whole::<false, _, 3>(p, vec3_wholes_f64(r)) }
    }
    #[inline(always)]
    fn has_stream() -> bool {
        true
    }
    const STREAM_ALIGN: usize = 32;
    #[inline(always)]
    fn stream_vec3(r: [Self; 3], out: &mut [Vector3<f64>]) {
        let p = aligned_start(out, 4);
        // SAFETY: as in `store_vec3_aligned`.
        unsafe { write_whole::<true, _, 3>(p, vec3_wholes_f64(r)) }
    }
    #[inline(always)]
    fn stream_quat(r: [Self; 4], out: &mut [Quaternion<f64>]) {
        let p = aligned_start(out, 4);
        let [x, y, z, w] = [r[0].0, r[1].0, r[2].0, r[3].0];
        // store_quat's unpacks hold quaternion k's (x, y) and (z, w) in the low halves of
        // c0, c1 (k = 0) and high halves (k = 2), c2, c3 for k = 1, 3: pair them whole.
        let c = avx!([
            _mm256_unpacklo_pd(x, y),
            _mm256_unpacklo_pd(z, w),
            _mm256_unpackhi_pd(x, y),
            _mm256_unpackhi_pd(z, w),
        ]);
        let s = avx!(whole_of_halves!(_mm256_permute2f128_pd, c, 4));
        // SAFETY: 16 f64 in bounds (asserted), each store 32-byte aligned. AVX per the
        // invariant.
        unsafe { write_whole::<true, _, 4>(p, s) }
    }
    #[inline(always)]
    fn load_quat(q: &[Quaternion<f64>]) -> [Self; 4] {
        assert!(q.len() >= 4);
        let p = q.as_ptr() as *const f64;
        // SAFETY: 4 repr(C) quaternions are 16 contiguous f64 in bounds (asserted); low halves
        // hold quaternions 0–1, high halves 2–3. AVX per the invariant.
        unsafe {
            let a0 = _mm256_loadu2_m128d(p.add(8), p);
            let a1 = _mm256_loadu2_m128d(p.add(10), p.add(2));
            let b0 = _mm256_loadu2_m128d(p.add(12), p.add(4));
            let b1 = _mm256_loadu2_m128d(p.add(14), p.add(6));
            [
                F64x4(_mm256_unpacklo_pd(a0, b0)),
                F64x4(_mm256_unpackhi_pd(a0, b0)),
                F64x4(_mm256_unpacklo_pd(a1, b1)),
                F64x4(_mm256_unpackhi_pd(a1, b1)),
            ]
        }
    }
    const MAT3_LOOP_PER_STORE: bool = true;
    #[inline(always)]
    fn load_quat_for_mat3(q: &[Quaternion<f64>]) -> [Self; 4] {
        assert!(q.len() >= 4);
        // SAFETY: 4 repr(C) quaternions are 16 contiguous f64 (128 bytes) in bounds
        // (asserted); AVX per the invariant.
        let [x, y, z, w] = unsafe { load_quat_blend_f64(q.as_ptr() as *const f64) };
        [F64x4(x), F64x4(y), F64x4(z), F64x4(w)]
    }
    #[inline(always)]
    fn store_quat(r: [Self; 4], out: &mut [Quaternion<f64>]) {
        assert!(out.len() >= 4);
        let [x, y, z, w] = [r[0].0, r[1].0, r[2].0, r[3].0];
        let c = avx!([
            _mm256_unpacklo_pd(x, y),
            _mm256_unpacklo_pd(z, w),
            _mm256_unpackhi_pd(x, y),
            _mm256_unpackhi_pd(z, w),
        ]);
        // SAFETY: 16 f64 (128 bytes) in bounds of the exclusive slice (asserted); c[k]'s
        // halves go to f64 2k and 8 + 2k.
        unsafe { store_halves_8(out.as_mut_ptr() as *mut u8, c) }
    }
    #[inline(always)]
    fn stream_mat3(r: [Self; 9], out: &mut [Matrix3<f64>]) {
        let p = aligned_start(out, 4);
        // SAFETY: 36 f64 (4 matrices, asserted) in bounds of the exclusive slice; every store
        // 32-byte aligned (start asserted, offsets multiples of 4 f64). AVX per the invariant.
        unsafe { write_whole::<true, _, 9>(p, mat3_wholes_f64(r)) }
    }
    #[inline(always)]
    fn load_mat3(m: &[Matrix3<f64>]) -> [Self; 9] {
        assert!(m.len() >= 4);
        let e = each!(k in [0, 1, 2, 3] => m[k].to_cols_flat());
        each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => F64x4(avx!(_mm256_set_pd(e[3][k], e[2][k], e[1][k], e[0][k]))))
    }
    #[inline(always)]
    fn store_mat3(r: [Self; 9], out: &mut [Matrix3<f64>]) {
        assert!(out.len() >= 4);
        let pairs = mat3_pairs_f64(r);
        // Pair h's low half goes to f64 2h, its high half to f64 18 + 2h.
        // SAFETY: 4 repr(C) matrices are 36 contiguous f64 of the exclusive slice (asserted).
        unsafe { store_halves_18(out.as_mut_ptr() as *mut u8, pairs) }
    }
    const MAT3_ALIGN: usize = 32;
    #[inline(always)]
    fn store_mat3_aligned(r: [Self; 9], out: &mut [Matrix3<f64>]) {
        let p = aligned_start(out, 4);
        // SAFETY: 36 f64 (4 matrices, asserted) in bounds of the exclusive slice, starting
        // on a 32-byte boundary (asserted). AVX per the invariant.
        unsafe { store_mat3_split_f64(p, mat3_pairs_f64(r)) }
    }
}

/// The x, y, z, w registers of 4 quaternions at `p`, as `load_quat` (same registers), with
/// the pairs `(q0.xy | q2.xy)`, … that `load_quat` builds with `vinsertf128` from memory
/// each built from a 16-byte load, a 16-byte broadcast load and a blend instead. On Zen 3
/// `vinsertf128` issues at one per cycle on the cross-lane unit that `to_mat3`'s stores
/// need, while a broadcast load is a plain load and a blend runs on any FP pipe. Assembly,
/// because the compiler folds the broadcast and blend back into `vinsertf128`, and (unpacks
/// included) so that the loop carries the 4 transposed registers, not the 4 loaded ones (it
/// sank the unpacks into the next iteration and spilled).
///
/// # Safety
/// 128 bytes at `p` readable; AVX (module invariant).
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn load_quat_blend_f64(p: *const f64) -> [__m256d; 4] {
    let (x, y, z, w): (__m256d, __m256d, __m256d, __m256d);
    // SAFETY: the caller's contract: reads 16-byte pieces of the 128 bytes at p.
    unsafe {
        // Six registers: the pairs are built in y, z (q0/q2 and q1/q3 .xy) and w, u (.zw),
        // then unpacked in place.
        core::arch::asm!(
            "vmovupd {y:x}, [{p}]",
            "vbroadcastf128 {t}, [{p} + 64]",
            "vblendpd {y}, {y}, {t}, 12",
            "vmovupd {z:x}, [{p} + 32]",
            "vbroadcastf128 {t}, [{p} + 96]",
            "vblendpd {z}, {z}, {t}, 12",
            "vmovupd {w:x}, [{p} + 16]",
            "vbroadcastf128 {t}, [{p} + 80]",
            "vblendpd {w}, {w}, {t}, 12",
            "vmovupd {u:x}, [{p} + 48]",
            "vbroadcastf128 {t}, [{p} + 112]",
            "vblendpd {u}, {u}, {t}, 12",
            "vunpcklpd {x}, {y}, {z}",
            "vunpckhpd {y}, {y}, {z}",
            "vunpcklpd {z}, {w}, {u}",
            "vunpckhpd {w}, {w}, {u}",
            p = in(reg) p,
            x = out(ymm_reg) x,
            y = out(ymm_reg) y,
            z = out(ymm_reg) z,
            w = out(ymm_reg) w,
            t = out(ymm_reg) _,
            u = out(ymm_reg) _,
            options(pure, readonly, nostack, preserves_flags),
        )
    };
    [x, y, z, w]
}

/// Writes the pairs of `mat3_pairs_f64` (4 matrices, f64) to their 288 bytes at `p`: the
/// first 128 bytes (pairs 0–7, all in low halves) as eight 16-byte stores of the low halves,
/// which need no shuffle, the rest as five whole 32-byte blocks (one blend, four
/// `vperm2f128`). `mat3_wholes_f64` spends nine cross-lane shuffles (`vinsertf128`,
/// `vperm2f128`: one per cycle on Zen 3) where this spends four, for four more stores: f64
/// `to_mat3` is bound by its FP pipes, not its stores. Assembly because the compiler pairs
/// the 16-byte stores back into 32-byte ones, with the shuffles. With `load_quat_blend_f64`,
/// 1,024-element f64 `to_mat3` went from 1.64–1.69 to 1.40–1.46 ns per element
/// (same-process A/B on Zen 3).
///
/// # Safety
/// 288 bytes at `p` writable, `p` 32-byte aligned; AVX (module invariant).
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn store_mat3_split_f64(p: *mut f64, c: [__m256d; 9]) {
    let mid = _mm256_blend_pd::<0b1100>(c[8], c[0]);
    // SAFETY: the caller's contract: 288 writable bytes at p, 32-byte aligned (so every
    // 16-byte offset is 16-byte aligned and every 32-byte one 32-byte aligned).
    unsafe {
        core::arch::asm!(
            "vmovapd [{p}], {c0:x}",
            "vmovapd [{p} + 16], {c1:x}",
            "vmovapd [{p} + 32], {c2:x}",
            "vmovapd [{p} + 48], {c3:x}",
            "vmovapd [{p} + 64], {c4:x}",
            "vmovapd [{p} + 80], {c5:x}",
            "vmovapd [{p} + 96], {c6:x}",
            "vmovapd [{p} + 112], {c7:x}",
            "vmovapd [{p} + 128], {mid}",
            p = in(reg) p,
            c0 = in(ymm_reg) c[0],
            c1 = in(ymm_reg) c[1],
            c2 = in(ymm_reg) c[2],
            c3 = in(ymm_reg) c[3],
            c4 = in(ymm_reg) c[4],
            c5 = in(ymm_reg) c[5],
            c6 = in(ymm_reg) c[6],
            c7 = in(ymm_reg) c[7],
            mid = in(ymm_reg) mid,
            options(nostack, preserves_flags),
        );
        // The high halves: whole blocks of two (c[0]'s went into `mid`).
        _mm256_store_pd(p.add(20), _mm256_permute2f128_pd::<0x31>(c[1], c[2]));
        _mm256_store_pd(p.add(24), _mm256_permute2f128_pd::<0x31>(c[3], c[4]));
        _mm256_store_pd(p.add(28), _mm256_permute2f128_pd::<0x31>(c[5], c[6]));
        _mm256_store_pd(p.add(32), _mm256_permute2f128_pd::<0x31>(c[7], c[8]));
    }
}

/// Four vectors (f64, structure of arrays) as the three whole 32-byte blocks of their memory
/// order: `store_vec3`'s halves (low to f64 2k, high to 6 + 2k) paired, f64 0..4 = c0.lo c1.lo,
/// 4..8 = c2.lo c0.hi, 8..12 = c1.hi c2.hi.
#[inline(always)]
fn vec3_wholes_f64(r: [F64x4; 3]) -> [__m256d; 3] {
    let [x, y, z] = [r[0].0, r[1].0, r[2].0];
    let c = avx!([
        _mm256_shuffle_pd::<0b0000>(x, y),
        _mm256_shuffle_pd::<0b1010>(z, x),
        _mm256_shuffle_pd::<0b1111>(y, z),
    ]);
    avx!(whole_of_halves!(_mm256_permute2f128_pd, c, 3))
}

/// Four matrices (f64) as the nine whole 32-byte blocks of their memory order: pair h's low
/// half goes to f64 2h, its high half to 18 + 2h (as in `store_mat3`), paired (f64 4j..4j+4),
/// the middle block straddling the two halves.
#[inline(always)]
fn mat3_wholes_f64(r: [F64x4; 9]) -> [__m256d; 9] {
    avx!(whole_of_halves!(_mm256_permute2f128_pd, mat3_pairs_f64(r), 9))
}

/// Nine registers of 4 matrices in memory order (f64) as the pairs of `store_mat3`: low
/// halves hold matrices 0–1 (f64 0..18), high halves matrices 2–3 (f64 18..36). Pair h (f64
/// 2h, 2h+1) of the first two matrices is entries (c, c+1) of matrix 0 or 1 (one unpack), or
/// (8, 0) across the boundary: one in-lane shuffle per pair.
#[inline(always)]
fn mat3_pairs_f64(r: [F64x4; 9]) -> [__m256d; 9] {
    let r = each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => r[k].0);
    avx!([
        _mm256_unpacklo_pd(r[0], r[1]),
        _mm256_unpacklo_pd(r[2], r[3]),
        _mm256_unpacklo_pd(r[4], r[5]),
        _mm256_unpacklo_pd(r[6], r[7]),
        _mm256_shuffle_pd::<0b1010>(r[8], r[0]),
        _mm256_unpackhi_pd(r[1], r[2]),
        _mm256_unpackhi_pd(r[3], r[4]),
        _mm256_unpackhi_pd(r[5], r[6]),
        _mm256_unpackhi_pd(r[7], r[8]),
    ])
}

/// Defines `unsafe fn $name(p: *mut u8, c: [__m256d; N])`, which stores the low half of
/// `c[k]` at byte `p + 16k` and its high half at `p + 16(N + k)`, k < N, as 2N separate
/// 16-byte stores: the layout of the `_mm256_storeu2_m128*` stores of `store_mat3` (N = 9),
/// `store_vec3` (3) and `store_quat` (4) alike. Assembly because the compiler pairs
/// neighbouring halves into 32-byte stores, each with a cross-lane shuffle (`vinsertf128`,
/// `vperm2f128`) on the one port that also does every other shuffle, and many of them
/// straddling cache lines, while a 16-byte store of a high half (`vextractf128` to memory)
/// needs no shuffle. f64 `to_mat3` at 1,024 elements is bound by writing its 72 KiB (as long
/// as a plain fill of them): 2.06 → 1.87 ns per element with this (same-process A/B).
macro_rules! store_halves {
    ($name:ident, $n:literal, $($k:literal),*) => {
        /// See `store_halves!`.
        ///
        /// # Safety
        /// `32 N` bytes at `p` must be valid for writes (any alignment); AVX (module
        /// invariant).
        #[inline]
        #[target_feature(enable = "avx2")]
        unsafe fn $name(p: *mut u8, c: [__m256d; $n]) {
            // SAFETY: the caller's contract: 32 N writable bytes at p; registers otherwise.
            unsafe {
                core::arch::asm!(
                    $(concat!("vmovupd [{p} + 16 * ", $k, "], {", $k, ":x}"),)*
                    $(concat!("vextractf128 [{p} + 16 * (", $n, " + ", $k, ")], {", $k, "}, 1"),)*
                    $(in(ymm_reg) c[$k],)*
                    p = in(reg) p,
                    options(nostack, preserves_flags),
                )
            }
        }
    };
}
store_halves!(store_halves_18, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8);
store_halves!(store_halves_6, 3, 0, 1, 2);
store_halves!(store_halves_8, 4, 0, 1, 2, 3);

super::entry_points!(super::F32x8, super::F64x4, "avx2,fma");
