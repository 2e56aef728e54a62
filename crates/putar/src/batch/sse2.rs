//! SSE2 kernels (x86-64 baseline): 4 lanes of `f32` (`__m128`) and 2 lanes of `f64` (`__m128d`).
//!
//! SSE2 is part of the x86-64 baseline, so these paths are always available there. Loads and
//! stores go through raw pointers into slices whose lengths are asserted first; each `unsafe`
//! block says why it is in bounds.
#![allow(unsafe_code)]

use super::lanes::{each, Lanes};
use crate::{Matrix3, Quaternion, Vector3};
use core::arch::x86_64::*;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// Runs SSE2 intrinsics.
macro_rules! sse {
    ($e:expr) => {
        // SAFETY: SSE2 is part of the x86-64 baseline, so every x86-64 CPU runs these
        // instructions; the intrinsics here only compute on registers (no memory access).
        unsafe { $e }
    };
}

/// Four `f32` lanes.
#[derive(Clone, Copy)]
pub(crate) struct F32x4(__m128);
/// Two `f64` lanes.
#[derive(Clone, Copy)]
pub(crate) struct F64x2(__m128d);

impl F64x2 {
    /// Lanes [a, b].
    #[inline(always)]
    pub(crate) fn new(a: f64, b: f64) -> Self {
        F64x2(sse!(_mm_set_pd(b, a)))
    }
    /// The lanes as an array.
    #[inline(always)]
    pub(crate) fn to_array(self) -> [f64; 2] {
        [sse!(_mm_cvtsd_f64(self.0)), sse!(_mm_cvtsd_f64(_mm_unpackhi_pd(self.0, self.0)))]
    }
}

/// `_mm_shuffle_ps` immediate: lanes i0, i1 from the first operand, i2, i3 from the second.
pub(crate) const fn sh(i0: i32, i1: i32, i2: i32, i3: i32) -> i32 {
    i0 | (i1 << 2) | (i2 << 4) | (i3 << 6)
}

macro_rules! ops {
    ($t:ident, $add:ident, $sub:ident, $mul:ident, $div:ident, $xor:ident, $splat:ident, $neg0:expr) => {
        impl Add for $t {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                $t(sse!($add(self.0, o.0)))
            }
        }
        impl Sub for $t {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                $t(sse!($sub(self.0, o.0)))
            }
        }
        impl Mul for $t {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                $t(sse!($mul(self.0, o.0)))
            }
        }
        impl Div for $t {
            type Output = Self;
            #[inline(always)]
            fn div(self, o: Self) -> Self {
                $t(sse!($div(self.0, o.0)))
            }
        }
        impl Neg for $t {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                $t(sse!($xor(self.0, $splat($neg0))))
            }
        }
    };
}

ops!(F32x4, _mm_add_ps, _mm_sub_ps, _mm_mul_ps, _mm_div_ps, _mm_xor_ps, _mm_set1_ps, -0.0f32);
ops!(F64x2, _mm_add_pd, _mm_sub_pd, _mm_mul_pd, _mm_div_pd, _mm_xor_pd, _mm_set1_pd, -0.0f64);

/// The 4×4 transpose used for quaternions and matrix rows (its own inverse).
#[inline(always)]
fn transpose4(r0: __m128, r1: __m128, r2: __m128, r3: __m128) -> [__m128; 4] {
    sse!({
        let t0 = _mm_unpacklo_ps(r0, r1);
        let t1 = _mm_unpacklo_ps(r2, r3);
        let t2 = _mm_unpackhi_ps(r0, r1);
        let t3 = _mm_unpackhi_ps(r2, r3);
        [
            _mm_shuffle_ps::<{ sh(0, 1, 0, 1) }>(t0, t1),
            _mm_shuffle_ps::<{ sh(2, 3, 2, 3) }>(t0, t1),
            _mm_shuffle_ps::<{ sh(0, 1, 0, 1) }>(t2, t3),
            _mm_shuffle_ps::<{ sh(2, 3, 2, 3) }>(t2, t3),
        ]
    })
}

impl Lanes for F32x4 {
    type S = f32;
    const N: usize = 4;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        F32x4(sse!(_mm_set1_ps(x)))
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        self * b + c
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F32x4(sse!(_mm_sqrt_ps(self.0)))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F32x4(sse!(_mm_andnot_ps(_mm_set1_ps(-0.0), self.0)))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F32x4(sse!(_mm_min_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> Self {
        F32x4(sse!(_mm_cmplt_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self {
        F32x4(sse!(_mm_cmple_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self {
        F32x4(sse!(_mm_cmpeq_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        F32x4(sse!(_mm_and_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        F32x4(sse!(_mm_or_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn xor(self, o: Self) -> Self {
        F32x4(sse!(_mm_xor_ps(self.0, o.0)))
    }
    #[inline(always)]
    fn select(m: Self, a: Self, b: Self) -> Self {
        F32x4(sse!(_mm_or_ps(_mm_and_ps(m.0, a.0), _mm_andnot_ps(m.0, b.0))))
    }
    #[inline(always)]
    fn any(m: Self) -> bool {
        sse!(_mm_movemask_ps(m.0)) != 0
    }
    #[inline(always)]
    fn round(self) -> Self {
        // cvtps2dq rounds with the MXCSR mode, which is round-to-nearest-even in Rust programs.
        F32x4(sse!(_mm_cvtepi32_ps(_mm_cvtps_epi32(self.0))))
    }
    #[inline(always)]
    fn load(s: &[f32]) -> Self {
        assert!(s.len() >= 4);
        // SAFETY: four f32 are in bounds (asserted); loadu has no alignment requirement.
        F32x4(unsafe { _mm_loadu_ps(s.as_ptr()) })
    }
    #[inline(always)]
    fn load_vec3(v: &[Vector3<f32>]) -> [Self; 3] {
        assert!(v.len() >= 4);
        let p = v.as_ptr() as *const f32;
        // SAFETY: Vector3<f32> is repr(C) of three f32, so 4 vectors are 12 contiguous f32 in
        // bounds (asserted); unaligned loads.
        let (a, b, c) = unsafe { (_mm_loadu_ps(p), _mm_loadu_ps(p.add(4)), _mm_loadu_ps(p.add(8))) };
        let [x, y, z] = sse!(deinterleave3_body!(_mm_shuffle_ps, a, b, c));
        [F32x4(x), F32x4(y), F32x4(z)]
    }
    #[inline(always)]
    fn store_vec3(r: [Self; 3], out: &mut [Vector3<f32>]) {
        assert!(out.len() >= 4);
        let [a, b, c] = sse!(interleave3_body!(_mm_shuffle_ps, r[0].0, r[1].0, r[2].0));
        let p = out.as_mut_ptr() as *mut f32;
        // SAFETY: 12 f32 in bounds of the exclusively borrowed slice (asserted); unaligned stores.
        unsafe {
            _mm_storeu_ps(p, a);
            _mm_storeu_ps(p.add(4), b);
            _mm_storeu_ps(p.add(8), c);
        }
    }
    #[inline(always)]
    fn has_stream() -> bool {
        true
    }
    #[inline(always)]
    fn stream_vec3(r: [Self; 3], out: &mut [Vector3<f32>]) {
        assert!(out.len() >= 4);
        let p = out.as_mut_ptr() as *mut f32;
        assert!(p as usize % 16 == 0, "streaming stores need a 16-byte aligned start");
        let [a, b, c] = sse!(interleave3_body!(_mm_shuffle_ps, r[0].0, r[1].0, r[2].0));
        // SAFETY: 12 f32 in bounds of the exclusive slice (asserted), 16-byte aligned (asserted;
        // 4 vectors are 48 bytes, so every store is aligned).
        unsafe {
            _mm_stream_ps(p, a);
            _mm_stream_ps(p.add(4), b);
            _mm_stream_ps(p.add(8), c);
        }
    }
    #[inline(always)]
    fn stream_quat(r: [Self; 4], out: &mut [Quaternion<f32>]) {
        assert!(out.len() >= 4);
        let p = out.as_mut_ptr() as *mut f32;
        assert!(p as usize % 16 == 0, "streaming stores need a 16-byte aligned start");
        let rows = transpose4(r[0].0, r[1].0, r[2].0, r[3].0);
        // SAFETY: 16 f32 in bounds of the exclusive slice (asserted), 16-byte aligned (asserted).
        unsafe {
            for (k, row) in rows.iter().enumerate() {
                _mm_stream_ps(p.add(4 * k), *row);
            }
        }
    }
    #[inline(always)]
    fn stream_mat3(r: [Self; 9], out: &mut [Matrix3<f32>]) {
        assert!(out.len() >= 4);
        let p = out.as_mut_ptr() as *mut f32;
        assert!(p as usize % 16 == 0, "streaming stores need a 16-byte aligned start");
        let chunks =
            sse!(mat3_chunks_body!(_mm_shuffle_ps, each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => r[k].0)));
        // SAFETY: 36 f32 in bounds of the exclusive slice (asserted); each chunk goes to a
        // 16-byte aligned address (start asserted, offsets multiples of 4 f32).
        unsafe {
            for (h, c) in chunks.iter().enumerate() {
                _mm_stream_ps(p.add(4 * h), *c);
            }
        }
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
        sse!(_mm_sfence())
    }
    #[inline(always)]
    fn load_quat(q: &[Quaternion<f32>]) -> [Self; 4] {
        assert!(q.len() >= 4);
        let p = q.as_ptr() as *const f32;
        // SAFETY: Quaternion<f32> is repr(C) of four f32; 16 f32 in bounds (asserted).
        let r = unsafe {
            [_mm_loadu_ps(p), _mm_loadu_ps(p.add(4)), _mm_loadu_ps(p.add(8)), _mm_loadu_ps(p.add(12))]
        };
        let t = transpose4(r[0], r[1], r[2], r[3]);
        each!(k in [0, 1, 2, 3] => F32x4(t[k]))
    }
    #[inline(always)]
    fn store_quat(r: [Self; 4], out: &mut [Quaternion<f32>]) {
        assert!(out.len() >= 4);
        let rows = transpose4(r[0].0, r[1].0, r[2].0, r[3].0);
        let p = out.as_mut_ptr() as *mut f32;
        // SAFETY: 16 f32 in bounds of the exclusive slice (asserted).
        unsafe {
            for (k, row) in rows.iter().enumerate() {
                _mm_storeu_ps(p.add(4 * k), *row);
            }
        }
    }
    #[inline(always)]
    fn load_mat3(m: &[Matrix3<f32>]) -> [Self; 9] {
        assert!(m.len() >= 4);
        let p = m.as_ptr() as *const f32;
        // SAFETY: Matrix3<f32> is repr(C) of nine f32; matrix k spans f32 9k..9k+9, k < 4, all
        // in bounds (asserted). Each load reads 4 f32 inside one matrix.
        let (lo, hi, last) = unsafe {
            let lo = each!(k in [0, 1, 2, 3] => _mm_loadu_ps(p.add(9 * k)));
            let hi = each!(k in [0, 1, 2, 3] => _mm_loadu_ps(p.add(9 * k + 4)));
            let last = each!(k in [0, 1, 2, 3] => *p.add(9 * k + 8));
            (lo, hi, last)
        };
        let a = transpose4(lo[0], lo[1], lo[2], lo[3]);
        let b = transpose4(hi[0], hi[1], hi[2], hi[3]);
        let c = sse!(_mm_set_ps(last[3], last[2], last[1], last[0]));
        let r = [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], c];
        each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => F32x4(r[k]))
    }
    #[inline(always)]
    fn store_mat3(r: [Self; 9], out: &mut [Matrix3<f32>]) {
        assert!(out.len() >= 4);
        let chunks =
            sse!(mat3_chunks_body!(_mm_shuffle_ps, each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => r[k].0)));
        let p = out.as_mut_ptr() as *mut f32;
        // SAFETY: 4 repr(C) matrices are 36 contiguous f32 of the exclusive slice (asserted);
        // chunk h covers f32 4h..4h+4, h < 9.
        unsafe {
            for (h, c) in chunks.iter().enumerate() {
                _mm_storeu_ps(p.add(4 * h), *c);
            }
        }
    }
}

/// Three registers holding 4 xyz vectors (x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3) → x, y, z.
/// Works per 128-bit lane, so the AVX path reuses the same shuffle pattern.
macro_rules! deinterleave3_body {
    ($shuf:ident, $a:expr, $b:expr, $c:expr) => {{
        let (a, b, c) = ($a, $b, $c);
        let t1 = $shuf::<{ sh(2, 2, 1, 1) }>(b, c);
        let x = $shuf::<{ sh(0, 3, 0, 2) }>(a, t1);
        let ya = $shuf::<{ sh(1, 1, 0, 0) }>(a, b);
        let yb = $shuf::<{ sh(3, 3, 2, 2) }>(b, c);
        let y = $shuf::<{ sh(0, 2, 0, 2) }>(ya, yb);
        let za = $shuf::<{ sh(2, 2, 1, 1) }>(a, b);
        let z = $shuf::<{ sh(0, 2, 0, 3) }>(za, c);
        [x, y, z]
    }};
}
/// Inverse of `deinterleave3_body`.
macro_rules! interleave3_body {
    ($shuf:ident, $x:expr, $y:expr, $z:expr) => {{
        let (x, y, z) = ($x, $y, $z);
        let a =
            $shuf::<{ sh(0, 2, 0, 2) }>($shuf::<{ sh(0, 0, 0, 0) }>(x, y), $shuf::<{ sh(0, 0, 1, 1) }>(z, x));
        let b =
            $shuf::<{ sh(0, 2, 0, 2) }>($shuf::<{ sh(1, 1, 1, 1) }>(y, z), $shuf::<{ sh(2, 2, 2, 2) }>(x, y));
        let c =
            $shuf::<{ sh(0, 2, 0, 2) }>($shuf::<{ sh(2, 2, 3, 3) }>(z, x), $shuf::<{ sh(3, 3, 3, 3) }>(y, z));
        [a, b, c]
    }};
}
/// Nine registers of 4 matrices' entries in memory order (r[c] lane m = entry c of matrix m)
/// → the 36 floats of the 4 matrices, as 9 registers of 4 consecutive floats (chunk h holds
/// floats 4h..4h+4). Works per 128-bit lane, so the AVX path reuses it for 2 × 4 matrices.
///
/// 18 two-input shuffles, 2 per chunk: because 9 is odd, matrices m and m + 2 need the same
/// pairs of entries at even float offsets, so each first-stage shuffle gathers one pair for
/// both (lanes 0, 2 → matrix 0 or 1, lanes 1, 3 → matrix 2 or 3); the second stage takes two
/// pairs per chunk. (The plain 4×4 transposes plus a scalar 9th entry cost more shuffles.)
macro_rules! mat3_chunks_body {
    ($shuf:ident, $r:expr) => {{
        let r = $r;
        const EV: i32 = sh(0, 2, 0, 2);
        const OD: i32 = sh(1, 3, 1, 3);
        const MIX: i32 = sh(0, 2, 1, 3);
        // Entries (c, c+1) of matrices 0 and 2 (even c), of 1 and 3 (odd c); and (8, 0) of
        // matrices (0, 1) and (2, 3), which straddle a matrix boundary.
        let (s01, s23, s45, s67) = (
            $shuf::<EV>(r[0], r[1]),
            $shuf::<EV>(r[2], r[3]),
            $shuf::<EV>(r[4], r[5]),
            $shuf::<EV>(r[6], r[7]),
        );
        let (s12, s34, s56, s78) = (
            $shuf::<OD>(r[1], r[2]),
            $shuf::<OD>(r[3], r[4]),
            $shuf::<OD>(r[5], r[6]),
            $shuf::<OD>(r[7], r[8]),
        );
        let s80 = $shuf::<MIX>(r[8], r[0]);
        [
            $shuf::<EV>(s01, s23),
            $shuf::<EV>(s45, s67),
            $shuf::<EV>(s80, s12),
            $shuf::<EV>(s34, s56),
            $shuf::<MIX>(s78, s01),
            $shuf::<OD>(s23, s45),
            $shuf::<OD>(s67, s80),
            $shuf::<OD>(s12, s34),
            $shuf::<OD>(s56, s78),
        ]
    }};
}
pub(crate) use {deinterleave3_body, interleave3_body, mat3_chunks_body};

impl Lanes for F64x2 {
    type S = f64;
    const N: usize = 2;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        F64x2(sse!(_mm_set1_pd(x)))
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        self * b + c
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F64x2(sse!(_mm_sqrt_pd(self.0)))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F64x2(sse!(_mm_andnot_pd(_mm_set1_pd(-0.0), self.0)))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F64x2(sse!(_mm_min_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> Self {
        F64x2(sse!(_mm_cmplt_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self {
        F64x2(sse!(_mm_cmple_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self {
        F64x2(sse!(_mm_cmpeq_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        F64x2(sse!(_mm_and_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        F64x2(sse!(_mm_or_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn xor(self, o: Self) -> Self {
        F64x2(sse!(_mm_xor_pd(self.0, o.0)))
    }
    #[inline(always)]
    fn select(m: Self, a: Self, b: Self) -> Self {
        F64x2(sse!(_mm_or_pd(_mm_and_pd(m.0, a.0), _mm_andnot_pd(m.0, b.0))))
    }
    #[inline(always)]
    fn any(m: Self) -> bool {
        sse!(_mm_movemask_pd(m.0)) != 0
    }
    #[inline(always)]
    fn round(self) -> Self {
        F64x2(sse!(_mm_cvtepi32_pd(_mm_cvtpd_epi32(self.0))))
    }
    #[inline(always)]
    fn load(s: &[f64]) -> Self {
        assert!(s.len() >= 2);
        // SAFETY: two f64 in bounds (asserted); unaligned load.
        F64x2(unsafe { _mm_loadu_pd(s.as_ptr()) })
    }
    #[inline(always)]
    fn load_vec3(v: &[Vector3<f64>]) -> [Self; 3] {
        assert!(v.len() >= 2);
        let p = v.as_ptr() as *const f64;
        // SAFETY: 2 repr(C) vectors are 6 contiguous f64 in bounds (asserted).
        let (a, b, c) = unsafe { (_mm_loadu_pd(p), _mm_loadu_pd(p.add(2)), _mm_loadu_pd(p.add(4))) };
        [
            F64x2(sse!(_mm_shuffle_pd::<0b10>(a, b))),
            F64x2(sse!(_mm_shuffle_pd::<0b01>(a, c))),
            F64x2(sse!(_mm_shuffle_pd::<0b10>(b, c))),
        ]
    }
    #[inline(always)]
    fn store_vec3(r: [Self; 3], out: &mut [Vector3<f64>]) {
        assert!(out.len() >= 2);
        let [x, y, z] = [r[0].0, r[1].0, r[2].0];
        let p = out.as_mut_ptr() as *mut f64;
        // SAFETY: 6 f64 in bounds of the exclusive slice (asserted).
        unsafe {
            _mm_storeu_pd(p, _mm_shuffle_pd::<0b00>(x, y));
            _mm_storeu_pd(p.add(2), _mm_shuffle_pd::<0b10>(z, x));
            _mm_storeu_pd(p.add(4), _mm_shuffle_pd::<0b11>(y, z));
        }
    }
    #[inline(always)]
    fn load_quat(q: &[Quaternion<f64>]) -> [Self; 4] {
        assert!(q.len() >= 2);
        let p = q.as_ptr() as *const f64;
        // SAFETY: 2 repr(C) quaternions are 8 contiguous f64 in bounds (asserted).
        let (a0, a1, b0, b1) = unsafe {
            (_mm_loadu_pd(p), _mm_loadu_pd(p.add(2)), _mm_loadu_pd(p.add(4)), _mm_loadu_pd(p.add(6)))
        };
        [
            F64x2(sse!(_mm_unpacklo_pd(a0, b0))),
            F64x2(sse!(_mm_unpackhi_pd(a0, b0))),
            F64x2(sse!(_mm_unpacklo_pd(a1, b1))),
            F64x2(sse!(_mm_unpackhi_pd(a1, b1))),
        ]
    }
    #[inline(always)]
    fn store_quat(r: [Self; 4], out: &mut [Quaternion<f64>]) {
        assert!(out.len() >= 2);
        let [x, y, z, w] = [r[0].0, r[1].0, r[2].0, r[3].0];
        let p = out.as_mut_ptr() as *mut f64;
        // SAFETY: 8 f64 in bounds of the exclusive slice (asserted).
        unsafe {
            _mm_storeu_pd(p, _mm_unpacklo_pd(x, y));
            _mm_storeu_pd(p.add(2), _mm_unpacklo_pd(z, w));
            _mm_storeu_pd(p.add(4), _mm_unpackhi_pd(x, y));
            _mm_storeu_pd(p.add(6), _mm_unpackhi_pd(z, w));
        }
    }
    #[inline(always)]
    fn load_mat3(m: &[Matrix3<f64>]) -> [Self; 9] {
        assert!(m.len() >= 2);
        let a = m[0].to_cols_flat();
        let b = m[1].to_cols_flat();
        each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => F64x2(sse!(_mm_set_pd(b[k], a[k]))))
    }
    #[inline(always)]
    fn store_mat3(r: [Self; 9], out: &mut [Matrix3<f64>]) {
        assert!(out.len() >= 2);
        let r = each!(k in [0, 1, 2, 3, 4, 5, 6, 7, 8] => r[k].0);
        // Pair h (f64 2h, 2h+1) of the two matrices is entries (c, c+1) of matrix 0 or 1 (one
        // unpack), or (8, 0) across the boundary.
        let pairs = sse!([
            _mm_unpacklo_pd(r[0], r[1]),
            _mm_unpacklo_pd(r[2], r[3]),
            _mm_unpacklo_pd(r[4], r[5]),
            _mm_unpacklo_pd(r[6], r[7]),
            _mm_shuffle_pd::<0b10>(r[8], r[0]),
            _mm_unpackhi_pd(r[1], r[2]),
            _mm_unpackhi_pd(r[3], r[4]),
            _mm_unpackhi_pd(r[5], r[6]),
            _mm_unpackhi_pd(r[7], r[8]),
        ]);
        let p = out.as_mut_ptr() as *mut f64;
        // SAFETY: 2 repr(C) matrices are 18 contiguous f64 of the exclusive slice (asserted);
        // pair h covers f64 2h..2h+2, h < 9.
        unsafe {
            for (h, x) in pairs.iter().enumerate() {
                _mm_storeu_pd(p.add(2 * h), *x);
            }
        }
    }
}

impl<T: crate::Real> Matrix3<T> {
    /// The nine entries in memory (column-major) order.
    #[inline(always)]
    pub(crate) fn to_cols_flat(self) -> [T; 9] {
        let (a, b, c) = (self.x_axis, self.y_axis, self.z_axis);
        [a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]
    }
}

super::entry_points!(super::F32x4, super::F64x2, "sse2");
