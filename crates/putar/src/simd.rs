//! Single-operation SIMD kernels: one quaternion at a time in one register, for the operators
//! themselves (the slice kernels live in `batch/`). Every kernel reproduces the scalar formula
//! operation for operation, so results are bit-identical to the reference.
#![allow(unsafe_code)]

#[cfg(target_arch = "x86_64")]
use crate::Real;

/// Per-precision single-operation kernels behind [`crate::Real`]'s hidden hooks.
pub(crate) trait SingleOps: Sized {
    fn hamilton_product(a: [Self; 4], b: [Self; 4]) -> [Self; 4];
    /// q̄ / ‖q‖², or `None` when ‖q‖² is outside (TINY_SQUARED, HUGE_SQUARED) or NaN (the
    /// caller then takes its rescaling cold path). A kernel may also handle the whole range
    /// itself and always return `Some` (the x86-64 f32 one does).
    fn inverse_in_range(q: [Self; 4]) -> Option<[Self; 4]>;
    /// q / ‖q‖, or `None` as for [`SingleOps::inverse_in_range`].
    fn normalize_in_range(q: [Self; 4]) -> Option<[Self; 4]>;
    /// nlerp (see `quat::nlerp_scalar`, the reference).
    fn nlerp(a: [Self; 4], b: [Self; 4], t: Self) -> [Self; 4];
    /// Vector rotation (see `quat::rotate_scalar`, the reference).
    fn rotate(q: [Self; 4], v: [Self; 3]) -> [Self; 3];
    /// The from-to fast path (see `construct::from_to_fast_ref`), `None` for the careful path.
    fn from_to_fast(a: [Self; 3], b: [Self; 3]) -> Option<[Self; 4]>;
    /// The unit-vector from-to fast path (see `construct::from_unit_fast_ref`), `None` for the
    /// careful path.
    fn from_unit_fast(a: [Self; 3], b: [Self; 3]) -> Option<[Self; 4]>;
    /// `if x < y { a } else { b }`, branch-free.
    fn select_lt(x: Self, y: Self, a: Self, b: Self) -> Self;
}

/// f32 from-to: `construct::from_to_fast_f32_ref` (all arithmetic in f64, where f32 products
/// are exact; about 1e-7 rad, the same formula in f32 arithmetic measured 4e-7 rad).
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn from_to_fast_f32(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 4]> {
    crate::construct::from_to_fast_f32_ref(a, b)
}

/// The SSE2 form of `construct::from_to_fast_f32_ref`: the same f64 operations in the same
/// order, two lanes at a time, so the bits are the same. Written out because the compiler's
/// own vectorisation of the reference spends more shuffles and conversions than the math.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn from_to_fast_f32(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 4]> {
    // SAFETY: SSE2 is x86-64 baseline; the loads read 8 bytes at a[0..2] / b[0..2] and 4 at
    // a[2] / b[2], all inside the arrays; the store writes the 16 bytes of `out`; all unaligned.
    unsafe {
        use core::arch::x86_64::*;
        let a01 = _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd(a.as_ptr() as *const f64)));
        let b01 = _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd(b.as_ptr() as *const f64)));
        let a2 = _mm_cvtps_pd(_mm_load_ss(&a[2]));
        let b2 = _mm_cvtps_pd(_mm_load_ss(&b[2]));
        let (cxy, cz) = cross_pd(a01, a2, b01, b2);
        // |a|², |b|² and a·b, each as (x0·y0 + x2·y2) + x1·y1 in the low lane (one shuffle
        // each: the kernel is bound by the shuffle port).
        let (aa, bb, d) = (dot3_sd(a01, a2, a01, a2), dot3_sd(b01, b2, b01, b2), dot3_sd(a01, a2, b01, b2));
        let sum = _mm_add_sd(aa, bb);
        let diff = _mm_andnot_pd(_mm_set_sd(-0.0), _mm_sub_sd(aa, bb));
        if _mm_cvtsd_f64(diff) <= _mm_cvtsd_f64(sum) * crate::construct::FROM_TO_EQUAL_LEN_F32 {
            let [lo, hi] = from_unit_core_f64(a01, a2, _mm_add_pd(a01, b01), _mm_add_sd(a2, b2), sum)?;
            let mut out = [0.0f32; 4];
            _mm_storeu_ps(out.as_mut_ptr(), _mm_movelh_ps(_mm_cvtpd_ps(lo), _mm_cvtpd_ps(hi)));
            return Some(out);
        }
        let nn = _mm_sqrt_sd(aa, _mm_mul_sd(aa, bb));
        if !(_mm_cvtsd_f64(d) >= _mm_cvtsd_f64(nn) * crate::construct::FROM_TO_CAREFUL_COS) {
            return None;
        }
        let w = _mm_add_sd(nn, d);
        let n = _mm_sqrt_sd(w, _mm_mul_sd(_mm_add_sd(nn, nn), w));
        let inv = _mm_div_sd(_mm_set_sd(1.0), n);
        let inv = _mm_unpacklo_pd(inv, inv);
        let lo = _mm_cvtpd_ps(_mm_mul_pd(cxy, inv));
        let hi = _mm_cvtpd_ps(_mm_mul_pd(_mm_unpacklo_pd(cz, w), inv));
        let mut out = [0.0f32; 4];
        _mm_storeu_ps(out.as_mut_ptr(), _mm_movelh_ps(lo, hi));
        Some(out)
    }
}

/// f64 from-to: `construct::from_to_fast_ref`.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn from_to_fast_f64(a: [f64; 3], b: [f64; 3]) -> Option<[f64; 4]> {
    crate::construct::from_to_fast_ref(a, b)
}

/// The SSE2 form of `construct::from_to_fast_ref` for f64: the same operations in the same
/// order (the selects are the same compare masks as `Real::select_lt`), so the same bits.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn from_to_fast_f64(a: [f64; 3], b: [f64; 3]) -> Option<[f64; 4]> {
    // SAFETY: SSE2 is x86-64 baseline; the loads read a[0..2], a[2], b[0..2], b[2], inside the
    // arrays; the stores write out[0..2] and out[2..4]; all unaligned.
    unsafe {
        use core::arch::x86_64::*;
        let a01 = _mm_loadu_pd(a.as_ptr());
        let b01 = _mm_loadu_pd(b.as_ptr());
        let a2 = _mm_load_sd(&a[2]);
        let b2 = _mm_load_sd(&b[2]);
        // |a|² and |b|² as (x0² + x2²) + x1², in low lanes (one shuffle each).
        let (aa, bb) = (dot3_sd(a01, a2, a01, a2), dot3_sd(b01, b2, b01, b2));
        let (lo, hi) = crate::construct::FROM_TO_SQ_RANGE_F64;
        let sum = _mm_add_sd(aa, bb);
        let diff = _mm_andnot_pd(_mm_set_sd(-0.0), _mm_sub_sd(aa, bb));
        let mut out = [0.0f64; 4];
        if _mm_cvtsd_f64(diff) <= _mm_cvtsd_f64(sum) * crate::construct::FROM_TO_EQUAL_LEN_F64 {
            // sum > 2·lo && sum < 2·hi as one unsigned compare of the bits: sum is a sum of
            // squares, so +0, positive or +inf here (NaN failed the comparison above).
            let bits = _mm_cvtsd_f64(sum).to_bits();
            let (lo2, hi2) = ((lo + lo).to_bits() + 1, (hi + hi).to_bits());
            if bits.wrapping_sub(lo2) >= hi2 - lo2 {
                return None;
            }
            let [lo, hi] = from_unit_core_f64(a01, a2, _mm_add_pd(a01, b01), _mm_add_sd(a2, b2), sum)?;
            _mm_storeu_pd(out.as_mut_ptr(), lo);
            _mm_storeu_pd(out.as_mut_ptr().add(2), hi);
            return Some(out);
        }
        // Both squared lengths in range, one packed compare pair (NaN fails both).
        let sq = _mm_unpacklo_pd(aa, bb);
        let ok = _mm_and_pd(_mm_cmpgt_pd(sq, _mm_set1_pd(lo)), _mm_cmplt_pd(sq, _mm_set1_pd(hi)));
        if _mm_movemask_pd(ok) != 0b11 {
            return None;
        }
        let (cxy, cz) = cross_pd(a01, a2, b01, b2);
        // a·b and |c|², each as (x0·y0 + x2·y2) + x1·y1.
        let ab = _mm_mul_pd(a01, b01);
        let d = _mm_add_sd(_mm_add_sd(ab, _mm_mul_sd(a2, b2)), _mm_unpackhi_pd(ab, ab));
        let cc = _mm_mul_pd(cxy, cxy);
        let k2 = _mm_add_sd(_mm_add_sd(cc, _mm_mul_sd(cz, cz)), _mm_unpackhi_pd(cc, cc));
        let p = _mm_mul_sd(aa, bb);
        let nn = _mm_sqrt_sd(p, p);
        if _mm_cvtsd_f64(d) < _mm_cvtsd_f64(nn) * crate::construct::FROM_TO_CAREFUL_COS {
            return None;
        }
        let m = _mm_add_sd(nn, _mm_andnot_pd(_mm_set_sd(-0.0), d));
        let one = _mm_set_sd(1.0);
        let obtuse = _mm_cmplt_sd(d, _mm_setzero_pd());
        let sel = |a: __m128d, b: __m128d| _mm_or_pd(_mm_and_pd(obtuse, a), _mm_andnot_pd(obtuse, b));
        let (g, h, s) = (sel(m, one), sel(k2, m), sel(k2, one));
        let n = _mm_sqrt_sd(m, _mm_mul_sd(_mm_mul_sd(_mm_add_sd(nn, nn), s), m));
        let inv = _mm_div_sd(one, n);
        let inv = _mm_unpacklo_pd(inv, inv);
        let lo = _mm_mul_pd(_mm_mul_pd(cxy, _mm_unpacklo_pd(g, g)), inv);
        let hi = _mm_mul_pd(_mm_unpacklo_pd(_mm_mul_sd(cz, g), h), inv);
        _mm_storeu_pd(out.as_mut_ptr(), lo);
        _mm_storeu_pd(out.as_mut_ptr().add(2), hi);
        Some(out)
    }
}

/// a × b for a = (ax, ay) ‖ (az, ·) and b likewise: ((cx, cy), (cz, ·)) with
/// (cx, cy) = (ay, az)·(bz, bx) − (az, ax)·(by, bz) and cz = ax·by − ay·bx (the from-to and
/// unit-vector kernels' operation order).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn cross_pd(
    a01: core::arch::x86_64::__m128d,
    a2: core::arch::x86_64::__m128d,
    b01: core::arch::x86_64::__m128d,
    b2: core::arch::x86_64::__m128d,
) -> (core::arch::x86_64::__m128d, core::arch::x86_64::__m128d) {
    // SAFETY: SSE2 is x86-64 baseline; these intrinsics only touch registers.
    unsafe {
        use core::arch::x86_64::*;
        let cxy = _mm_sub_pd(
            _mm_mul_pd(_mm_shuffle_pd::<0b01>(a01, a2), _mm_shuffle_pd::<0b00>(b2, b01)),
            _mm_mul_pd(_mm_shuffle_pd::<0b00>(a2, a01), _mm_shuffle_pd::<0b01>(b01, b2)),
        );
        let t = _mm_mul_pd(a01, _mm_shuffle_pd::<0b01>(b01, b01));
        (cxy, _mm_sub_sd(t, _mm_unpackhi_pd(t, t)))
    }
}

/// x·y in the low lane for x = (x0, x1) ‖ (x2, ·) and y likewise, summed as
/// (x0·y0 + x2·y2) + x1·y1 (the order of the from-to references).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn dot3_sd(
    x01: core::arch::x86_64::__m128d,
    x2: core::arch::x86_64::__m128d,
    y01: core::arch::x86_64::__m128d,
    y2: core::arch::x86_64::__m128d,
) -> core::arch::x86_64::__m128d {
    // SAFETY: SSE2 is x86-64 baseline; these intrinsics only touch registers.
    unsafe {
        use core::arch::x86_64::*;
        let t = _mm_mul_pd(x01, y01);
        _mm_add_sd(_mm_add_sd(t, _mm_mul_sd(x2, y2)), _mm_unpackhi_pd(t, t))
    }
}

/// The bisector form of the equal-length branch of the f32 and f64 from-to kernels
/// (`construct::from_unit_core_ref` with l = sum/2, sum = |a|² + |b|²): with h = a + b,
/// q = (a×h, |h|²/2) / √(l·|h|²); `None` when |h|² < 2(1 + cos)·l at the careful cosine, or
/// NaN. Returns (x, y) and (z, w). The halving is moved, not changed: l·|h|² is computed as
/// sum·(|h|²/2), and (2(1 + cos))·l as (1 + cos)·sum, the same exact products (halving a
/// normal number, or 0 or ∞, is exact: sum is never subnormal here, f32 squares in f64 or
/// range-checked f64; |h|² below the careful bound gives `None` before it is used), so the
/// same roundings and the same bits. |h|²/2 is the scalar part anyway, so the halving of sum
/// leaves the dependency chain into the square root (one multiply fewer on it, and in all).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn from_unit_core_f64(
    a01: core::arch::x86_64::__m128d,
    a2: core::arch::x86_64::__m128d,
    h01: core::arch::x86_64::__m128d,
    h2: core::arch::x86_64::__m128d,
    sum: core::arch::x86_64::__m128d,
) -> Option<[core::arch::x86_64::__m128d; 2]> {
    // SAFETY: SSE2 is x86-64 baseline; these intrinsics only touch registers.
    unsafe {
        use core::arch::x86_64::*;
        // |h|² as (h0² + h2²) + h1².
        let t = _mm_mul_pd(h01, h01);
        let hh = _mm_add_sd(_mm_add_sd(t, _mm_mul_sd(h2, h2)), _mm_unpackhi_pd(t, t));
        const HALF_CAREFUL_HH: f64 = 0.5 * crate::construct::FROM_UNIT_CAREFUL_HH;
        if !(_mm_cvtsd_f64(hh) >= HALF_CAREFUL_HH * _mm_cvtsd_f64(sum)) {
            return None;
        }
        let (cxy, cz) = cross_pd(a01, a2, h01, h2);
        let half_hh = _mm_mul_sd(_mm_set_sd(0.5), hh);
        let lhh = _mm_mul_sd(sum, half_hh);
        let n = _mm_sqrt_sd(lhh, lhh);
        let inv = _mm_div_sd(_mm_set_sd(1.0), n);
        let inv = _mm_unpacklo_pd(inv, inv);
        let lo = _mm_mul_pd(cxy, inv);
        let hi = _mm_mul_pd(_mm_unpacklo_pd(cz, half_hh), inv);
        Some([lo, hi])
    }
}

/// The SSE2 form of `construct::from_unit_fast_ref` (f32 input, f64 arithmetic): the same
/// operations in the same order, so the same bits. The result is stored as whole registers
/// (a scalar store pattern makes the caller's 16-byte reload miss store forwarding).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn from_unit_fast_f32(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 4]> {
    // SAFETY: SSE2 is x86-64 baseline; the loads read 8 bytes at a[0..2] / b[0..2] and 4 at
    // a[2] / b[2], all inside the arrays; the store writes the 16 bytes of `out`; all unaligned.
    unsafe {
        use core::arch::x86_64::*;
        let a01 = _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd(a.as_ptr() as *const f64)));
        let b01 = _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd(b.as_ptr() as *const f64)));
        let a2 = _mm_cvtps_pd(_mm_load_ss(&a[2]));
        let b2 = _mm_cvtps_pd(_mm_load_ss(&b[2]));
        let (h01, h2) = (_mm_add_pd(a01, b01), _mm_add_sd(a2, b2));
        // |h|² as (h0² + h2²) + h1².
        let t = _mm_mul_pd(h01, h01);
        let hh = _mm_add_sd(_mm_add_sd(t, _mm_mul_sd(h2, h2)), _mm_unpackhi_pd(t, t));
        if !(_mm_cvtsd_f64(hh) >= crate::construct::FROM_UNIT_CAREFUL_HH) {
            return None;
        }
        let (cxy, cz) = cross_pd(a01, a2, h01, h2);
        let n = _mm_sqrt_sd(hh, hh);
        let inv = _mm_div_sd(_mm_set_sd(1.0), n);
        let inv = _mm_unpacklo_pd(inv, inv);
        let lo = _mm_cvtpd_ps(_mm_mul_pd(cxy, inv));
        let hi = _mm_cvtpd_ps(_mm_mul_pd(_mm_unpacklo_pd(cz, _mm_mul_sd(_mm_set_sd(0.5), hh)), inv));
        let mut out = [0.0f32; 4];
        _mm_storeu_ps(out.as_mut_ptr(), _mm_movelh_ps(lo, hi));
        Some(out)
    }
}

/// The SSE2 form of `construct::from_unit_fast_ref` for f64: the
/// same operations in the same order, so the same bits, with the result stored as two whole
/// registers (see `from_unit_fast_f32`).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn from_unit_fast_f64(a: [f64; 3], b: [f64; 3]) -> Option<[f64; 4]> {
    // SAFETY: SSE2 is x86-64 baseline; the loads read a[0..2], a[2], b[0..2], b[2], inside the
    // arrays; the stores write out[0..2] and out[2..4]; all unaligned.
    unsafe {
        use core::arch::x86_64::*;
        let a01 = _mm_loadu_pd(a.as_ptr());
        let a2 = _mm_load_sd(&a[2]);
        let h01 = _mm_add_pd(a01, _mm_loadu_pd(b.as_ptr()));
        let h2 = _mm_add_sd(a2, _mm_load_sd(&b[2]));
        // |h|² as (h0² + h2²) + h1².
        let t = _mm_mul_pd(h01, h01);
        let hh = _mm_add_sd(_mm_add_sd(t, _mm_mul_sd(h2, h2)), _mm_unpackhi_pd(t, t));
        if !(_mm_cvtsd_f64(hh) >= crate::construct::FROM_UNIT_CAREFUL_HH) {
            return None;
        }
        let (cxy, cz) = cross_pd(a01, a2, h01, h2);
        let n = _mm_sqrt_sd(hh, hh);
        let inv = _mm_div_sd(_mm_set_sd(1.0), n);
        let inv = _mm_unpacklo_pd(inv, inv);
        let lo = _mm_mul_pd(cxy, inv);
        let hi = _mm_mul_pd(_mm_unpacklo_pd(cz, _mm_mul_sd(_mm_set_sd(0.5), hh)), inv);
        let mut out = [0.0f64; 4];
        _mm_storeu_pd(out.as_mut_ptr(), lo);
        _mm_storeu_pd(out.as_mut_ptr().add(2), hi);
        Some(out)
    }
}

/// Off x86-64 both precisions run the reference.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn from_unit_fast_f32(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 4]> {
    crate::construct::from_unit_fast_ref(a, b)
}
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn from_unit_fast_f64(a: [f64; 3], b: [f64; 3]) -> Option<[f64; 4]> {
    crate::construct::from_unit_fast_ref(a, b)
}

/// The SSE2 unit-vector from-to kernels equal their scalar reference bit for bit.
#[cfg(all(test, target_arch = "x86_64"))]
mod from_unit_tests {
    use crate::test_util::xorshift as next;

    /// A unit vector (to rounding) from three uniform components, normalised in f64.
    fn unit(state: &mut u64) -> [f64; 3] {
        let mut v = || (next(state) >> 11) as f64 / (1u64 << 52) as f64 - 1.0;
        let a = [v(), v(), v()];
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        a.map(|x| x / n)
    }

    /// Random pairs, opposite and nearly opposite pairs (both sides of the hand-over), equal
    /// pairs, and NaN/infinite components: same bits, or the same `None`.
    fn pairs(seed: u64) -> Vec<([f64; 3], [f64; 3])> {
        let mut state = seed;
        let specials = [f64::NAN, f64::INFINITY, -f64::INFINITY, 0.0];
        (0..200_000)
            .map(|i| {
                let a = unit(&mut state);
                let mut b = unit(&mut state);
                match i % 5 {
                    0 => b = a.map(|x| -x),
                    1 => {
                        let t = 0.9 + 0.2 * ((next(&mut state) >> 11) as f64 / (1u64 << 53) as f64);
                        b = [-a[0] * t + 0.1 * b[0], -a[1] * t + 0.1 * b[1], -a[2] * t + 0.1 * b[2]];
                        let n = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
                        b = b.map(|x| x / n);
                    }
                    2 if i % 10 == 2 => b = a,
                    2 => b[(next(&mut state) % 3) as usize] = specials[(next(&mut state) % 4) as usize],
                    _ => {}
                }
                (a, b)
            })
            .collect()
    }

    /// 1 when both took the careful path (`None`), 0 when both gave the same bits.
    fn same<T: crate::real::Real + core::fmt::Debug>(got: Option<[T; 4]>, want: Option<[T; 4]>) -> u32 {
        match (got, want) {
            (Some(g), Some(w)) => {
                assert!(crate::test_util::same_bits(g, w), "SSE2 {g:?}, reference {w:?}");
                0
            }
            (None, None) => 1,
            _ => panic!("SSE2 {got:?}, reference {want:?}"),
        }
    }

    #[test]
    fn from_unit_f32_matches_reference_bitwise() {
        let mut careful = 0;
        for (a, b) in pairs(0x3c6e_f372_fe94_f82b) {
            let (a, b) = (a.map(|x| x as f32), b.map(|x| x as f32));
            let got = super::from_unit_fast_f32(a, b);
            let want = crate::construct::from_unit_fast_ref(a, b);
            careful += same(got, want);
        }
        assert!(careful > 40_000 && careful < 150_000, "careful {careful}");
    }

    #[test]
    fn from_unit_f64_matches_reference_bitwise() {
        let mut careful = 0;
        for (a, b) in pairs(0xa54f_f53a_5f1d_36f1) {
            let got = super::from_unit_fast_f64(a, b);
            let want = crate::construct::from_unit_fast_ref(a, b);
            careful += same(got, want);
        }
        assert!(careful > 40_000 && careful < 150_000, "careful {careful}");
    }
}

/// The SSE2 f32 from-to equals its scalar reference bit for bit.
#[cfg(all(test, target_arch = "x86_64"))]
mod from_to_tests {
    use crate::test_util::{same_bits, xorshift};

    /// `a` turned in the plane of `a` and `w` to the cosine −0.99 + k·step (k from −32 to 32,
    /// from `r`), keeping its length: pairs on both sides of the careful threshold.
    fn at_careful_angle(a: [f64; 3], w: [f64; 3], step: f64, r: u64) -> [f64; 3] {
        let dot = |x: [f64; 3], y: [f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
        let t = dot(w, a) / dot(a, a);
        let p = [w[0] - t * a[0], w[1] - t * a[1], w[2] - t * a[2]];
        let k = (dot(a, a) / dot(p, p)).sqrt();
        let c = crate::construct::FROM_TO_CAREFUL_COS + ((r % 65) as f64 - 32.0) * step;
        let s = (1.0 - c * c).sqrt() * k;
        [a[0] * c + p[0] * s, a[1] * c + p[1] * s, a[2] * c + p[2] * s]
    }

    /// Random directions and lengths 2^-60 … 2^60 (so the squares span f32's range), exact
    /// and near (anti)parallel pairs, zeros, infinities and NaN: same bits (or both NaN), and
    /// the same `None` for the careful path.
    #[test]
    fn from_to_f32_matches_reference_bitwise() {
        let mut state = 0x6a09_e667_f3bc_c909u64;
        let mut next = || xorshift(&mut state);
        let specials = [0.0f32, -0.0, 1.0, -1.0, 1e-40, 3e38, f32::INFINITY, f32::NAN];
        let (mut fast, mut careful, mut equal) = (0, 0, 0);
        let mut threshold = [0u32; 2]; // [None, Some] of the careful-angle pairs
        for i in 0..300_000 {
            let mut v = || {
                let r = next();
                let m = ((r >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0;
                m * f32::from_bits((((r >> 8) % 121) as u32 + 67) << 23)
            };
            let a = [v(), v(), v()];
            let mut b = [v(), v(), v()];
            let norm = |v: [f32; 3]| {
                let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                v.map(|x| x / n)
            };
            let mut a = a;
            match i % 8 {
                0 => b = a.map(|x| -x * 3.0),
                1 => b = [a[0] * 2.0, a[1] * 2.0, a[2] * 2.0 + 1e-7 * a[0]],
                2 => b[(next() % 3) as usize] = specials[(next() % 8) as usize],
                // Equal lengths (the bisector branch): a permutation with sign changes, exactly
                // opposite, unit vectors normalised in f32; then lengths either side of the
                // 2^-18 tolerance.
                3 => b = [a[1], -a[2], a[0]],
                4 => b = a.map(|x| -x),
                5 => (a, b) = (norm(a), norm(b)),
                6 => b = [a[1], -a[2], a[0] * (1.0 + (next() % 64) as f32 * 2f32.powi(-22))],
                // Equal lengths at the careful angle: a turned by acos(−0.99 + k·2^-20) in a
                // random plane (computed in f64), so the bisector's `None` is crossed both ways.
                _ => {
                    let a64 = a.map(f64::from);
                    b = at_careful_angle(a64, [v(), v(), v()].map(f64::from), 2f64.powi(-20), next())
                        .map(|x| x as f32);
                }
            }
            let got = super::from_to_fast_f32(a, b);
            let want = crate::construct::from_to_fast_f32_ref(a, b);
            match (got, want) {
                (Some(g), Some(w)) => {
                    let same = same_bits(g, w);
                    assert!(same, "{a:?} → {b:?}: SSE2 {g:?}, reference {w:?}");
                    fast += 1;
                    let sq = |v: [f32; 3]| v.iter().map(|&x| x as f64 * x as f64).sum::<f64>();
                    let (aa, bb) = (sq(a), sq(b));
                    equal += ((aa - bb).abs() <= (aa + bb) * crate::construct::FROM_TO_EQUAL_LEN_F32) as u32;
                }
                (None, None) => careful += 1,
                _ => panic!("{a:?} → {b:?}: SSE2 {got:?}, reference {want:?}"),
            }
            if i % 8 == 7 {
                threshold[got.is_some() as usize] += 1;
            }
        }
        assert!(threshold[0] > 5_000 && threshold[1] > 5_000, "at the careful angle: {threshold:?}");
        assert!(
            fast > 100_000 && careful > 40_000 && equal > 40_000 && fast - equal > 40_000,
            "fast {fast} (equal lengths {equal}), careful {careful}"
        );
    }

    /// The same for the SSE2 f64 kernel, lengths 2^-150 … 2^150 so both range bounds are
    /// crossed, obtuse and acute pairs alike.
    #[test]
    fn from_to_f64_matches_reference_bitwise() {
        let mut state = 0xbb67_ae85_84ca_a73bu64;
        let mut next = || xorshift(&mut state);
        let specials = [0.0f64, -0.0, 1.0, -1.0, 1e-310, 1e300, f64::INFINITY, f64::NAN];
        let (mut fast, mut careful, mut obtuse, mut equal) = (0, 0, 0, 0);
        let mut threshold = [0u32; 2]; // [None, Some] of the careful-angle pairs
        for i in 0..300_000 {
            let mut v = || {
                let r = next();
                let m = ((r >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0;
                m * f64::from_bits(((r % 301) + 873) << 52)
            };
            let a = [v(), v(), v()];
            let mut b = [v(), v(), v()];
            let norm = |v: [f64; 3]| {
                let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                v.map(|x| x / n)
            };
            let mut a = a;
            match i % 8 {
                0 => b = a.map(|x| -x * 3.0),
                1 => b = [a[0] * 2.0, a[1] * 2.0, a[2] * 2.0 + 1e-9 * a[0]],
                2 => b[(next() % 3) as usize] = specials[(next() % 8) as usize],
                // Equal lengths (the bisector branch): a permutation with sign changes, exactly
                // opposite, unit vectors; then lengths either side of the 2^-28 tolerance.
                3 => b = [a[1], -a[2], a[0]],
                4 => b = a.map(|x| -x),
                5 => (a, b) = (norm(a), norm(b)),
                6 => b = [a[1], -a[2], a[0] * (1.0 + (next() % 64) as f64 * 2f64.powi(-32))],
                // Equal lengths at the careful angle (as in the f32 test).
                _ => b = at_careful_angle(a, [v(), v(), v()], 2f64.powi(-45), next()),
            }
            let got = super::from_to_fast_f64(a, b);
            let want = crate::construct::from_to_fast_ref(a, b);
            match (got, want) {
                (Some(g), Some(w)) => {
                    let same = same_bits(g, w);
                    assert!(same, "{a:?} → {b:?}: SSE2 {g:?}, reference {w:?}");
                    fast += 1;
                    obtuse += (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 0.0) as u32;
                    let sq = |v: [f64; 3]| v.iter().map(|&x| x * x).sum::<f64>();
                    let (aa, bb) = (sq(a), sq(b));
                    equal += ((aa - bb).abs() <= (aa + bb) * crate::construct::FROM_TO_EQUAL_LEN_F64) as u32;
                }
                (None, None) => careful += 1,
                _ => panic!("{a:?} → {b:?}: SSE2 {got:?}, reference {want:?}"),
            }
            if i % 8 == 7 {
                threshold[got.is_some() as usize] += 1;
            }
        }
        assert!(threshold[0] > 5_000 && threshold[1] > 5_000, "at the careful angle: {threshold:?}");
        assert!(
            fast > 50_000 && careful > 40_000 && obtuse > 20_000 && equal > 30_000 && fast - equal > 30_000,
            "fast {fast} (equal lengths {equal}), careful {careful}, obtuse {obtuse}"
        );
    }
}

/// `if x < y { a } else { b }` through an SSE compare mask, which the compiler keeps as a
/// mask (a scalar select, even written with bit operations, becomes a branch).
#[cfg(target_arch = "x86_64")]
macro_rules! select_lt_sse {
    ($x:expr, $y:expr, $a:expr, $b:expr, $set:ident, $cmp:ident, $and:ident, $andnot:ident, $or:ident, $get:ident) => {{
        // SAFETY: SSE2 is x86-64 baseline; these intrinsics only touch registers.
        unsafe {
            use core::arch::x86_64::*;
            let m = $cmp($set($x), $set($y));
            $get($or($and(m, $set($a)), $andnot(m, $set($b))))
        }
    }};
}

impl SingleOps for f64 {
    #[inline(always)]
    fn hamilton_product(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        #[cfg(target_arch = "x86_64")]
        {
            hamilton_product_f64_sse2(a, b)
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            crate::quat::hamilton_product_scalar(a, b)
        }
    }
    #[inline(always)]
    fn inverse_in_range(q: [f64; 4]) -> Option<[f64; 4]> {
        Some(quat_inverse_f64(q))
    }
    #[inline(always)]
    fn normalize_in_range(q: [f64; 4]) -> Option<[f64; 4]> {
        Some(quat_normalize_f64(q))
    }
    /// See `nlerp64::nlerp_f64` (branch-free hemisphere choice).
    #[inline(always)]
    fn nlerp(a: [f64; 4], b: [f64; 4], t: f64) -> [f64; 4] {
        nlerp64::nlerp_f64(a, b, t)
    }
    #[inline(always)]
    fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
        crate::quat::rotate_scalar(q, v)
    }
    #[inline(always)]
    fn from_to_fast(a: [f64; 3], b: [f64; 3]) -> Option<[f64; 4]> {
        from_to_fast_f64(a, b)
    }
    #[inline(always)]
    fn from_unit_fast(a: [f64; 3], b: [f64; 3]) -> Option<[f64; 4]> {
        from_unit_fast_f64(a, b)
    }
    #[inline(always)]
    fn select_lt(x: f64, y: f64, a: f64, b: f64) -> f64 {
        #[cfg(target_arch = "x86_64")]
        {
            select_lt_sse!(
                x,
                y,
                a,
                b,
                _mm_set_sd,
                _mm_cmplt_sd,
                _mm_and_pd,
                _mm_andnot_pd,
                _mm_or_pd,
                _mm_cvtsd_f64
            )
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            crate::real::select(x < y, a, b)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// f64 normalize: the whole operation, hot path inline and rescaling cold path out of line
// (single-operation kernels for the quat.rs hot paths; separate from the kernels above).
// ---------------------------------------------------------------------------------------------

/// The whole f64 normalize: the reference `quat::normalize_in_range_scalar` where ‖q‖² is in
/// range, `normalize_rescaled` elsewhere. Returning the array itself (not an `Option` the
/// caller matches on) lets the compiler keep the hot result in registers: with the `Option`
/// it went through two stack copies before the caller's store (measured in the bench loop).
/// The range test is one unsigned compare of the bits, as for f32.
#[inline(always)]
fn quat_normalize_f64(q: [f64; 4]) -> [f64; 4] {
    let [x, y, z, w] = q;
    let n2 = x * x + y * y + z * z + w * w;
    if in_range_f64(n2) {
        let inv = 1.0 / crate::Real::sqrt(n2);
        [x * inv, y * inv, z * inv, w * inv]
    } else {
        normalize_cold_f64(x, y, z, w).to_array()
    }
}

/// The whole f64 inverse, laid out as [`quat_normalize_f64`]: `quat::inverse_in_range_scalar`
/// (q̄ · (1/‖q‖²)) in range, `inverse_rescaled` elsewhere.
#[inline(always)]
fn quat_inverse_f64(q: [f64; 4]) -> [f64; 4] {
    let [x, y, z, w] = q;
    let n2 = x * x + y * y + z * z + w * w;
    if in_range_f64(n2) {
        let inv = 1.0 / n2;
        [-x * inv, -y * inv, -z * inv, w * inv]
    } else {
        inverse_cold_f64(x, y, z, w).to_array()
    }
}

/// As `normalize_cold_f64`.
#[cold]
#[inline(never)]
extern "C" fn inverse_cold_f64(x: f64, y: f64, z: f64, w: f64) -> crate::DQuat {
    crate::Quaternion::from_xyzw(x, y, z, w).inverse_rescaled()
}

/// n2 in (TINY_SQUARED, HUGE_SQUARED) = (1e-290, 1e290) for f64: negative and NaN bit
/// patterns are above 1e290's, so they fail too.
#[inline(always)]
fn in_range_f64(n2: f64) -> bool {
    let (lo, hi) =
        (<f64 as crate::Real>::TINY_SQUARED.to_bits() + 1, <f64 as crate::Real>::HUGE_SQUARED.to_bits());
    n2.to_bits().wrapping_sub(lo) < hi - lo
}

/// The components travel in xmm0–xmm3 (C ABI), so the hot path does not copy its input to
/// the stack for this rare call.
#[cold]
#[inline(never)]
extern "C" fn normalize_cold_f64(x: f64, y: f64, z: f64, w: f64) -> crate::DQuat {
    crate::Quaternion::from_xyzw(x, y, z, w).normalize_rescaled()
}

/// The f64 Hamilton product in two SSE2 registers per quaternion, lo = (x, y), hi = (z, w):
/// r.lo = ((aw·b.lo + (ax, −ax)·(bw, bz)) + ay·b.hi) − (az, −az)·(by, bx) and
/// r.hi = ((aw·b.hi + (ax, −ax)·(by, bx)) − ay·b.lo) + (az, −az)·(bw, bz), which is the scalar
/// formula's terms in its order with its signs (x − (−y) = x + y exactly), so the result is bit
/// for bit the reference's, in 22 vector operations (the compiler's vectorization of the scalar
/// form takes about 35).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn hamilton_product_f64_sse2(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    // SAFETY: SSE2 is x86-64 baseline; `a`, `b` and `out` are 32 bytes each, the loads and
    // stores are unaligned.
    unsafe {
        use core::arch::x86_64::*;
        let (alo, ahi) = (_mm_loadu_pd(a.as_ptr()), _mm_loadu_pd(a.as_ptr().add(2)));
        let (blo, bhi) = (_mm_loadu_pd(b.as_ptr()), _mm_loadu_pd(b.as_ptr().add(2)));
        let sign = _mm_set_pd(-0.0, 0.0); // (+0, −0): flips the high lane
        let ax = _mm_xor_pd(_mm_unpacklo_pd(alo, alo), sign);
        let ay = _mm_unpackhi_pd(alo, alo);
        let az = _mm_xor_pd(_mm_unpacklo_pd(ahi, ahi), sign);
        let aw = _mm_unpackhi_pd(ahi, ahi);
        let swlo = _mm_shuffle_pd::<0b01>(blo, blo); // (by, bx)
        let swhi = _mm_shuffle_pd::<0b01>(bhi, bhi); // (bw, bz)
        let lo = _mm_add_pd(_mm_mul_pd(aw, blo), _mm_mul_pd(ax, swhi));
        let lo = _mm_sub_pd(_mm_add_pd(lo, _mm_mul_pd(ay, bhi)), _mm_mul_pd(az, swlo));
        let hi = _mm_add_pd(_mm_mul_pd(aw, bhi), _mm_mul_pd(ax, swlo));
        let hi = _mm_add_pd(_mm_sub_pd(hi, _mm_mul_pd(ay, blo)), _mm_mul_pd(az, swhi));
        let mut out = [0.0f64; 4];
        _mm_storeu_pd(out.as_mut_ptr(), lo);
        _mm_storeu_pd(out.as_mut_ptr().add(2), hi);
        out
    }
}

/// atan2 of f32 arguments through f64 (see `real::atan2_f32_scalar`, the reference): on
/// x86-64 the quadrant selects are SSE2 bit masks, which the compiler keeps as masks (written
/// as scalar selects it turns them into branches, and random angles mispredict half of them).
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
pub(crate) fn atan2_f32(y: f32, x: f32) -> f32 {
    crate::real::atan2_f32_scalar(y, x)
}

/// See the non-x86-64 `atan2_f32`.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) fn atan2_f32(y: f32, x: f32) -> f32 {
    if y.is_nan() || x.is_nan() {
        return y + x;
    }
    // SAFETY: SSE2 is x86-64 baseline; these intrinsics only touch registers.
    unsafe {
        use core::arch::x86_64::*;
        use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
        let sel = |m: __m128d, a: __m128d, b: __m128d| _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b));
        let abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(i64::MAX));
        let ax = _mm_and_pd(_mm_set_sd(x as f64), abs_mask);
        let ay = _mm_and_pd(_mm_set_sd(y as f64), abs_mask);
        let (mn, mx) = (_mm_min_sd(ax, ay), _mm_max_sd(ax, ay));
        let big = _mm_cmpgt_sd(mn, _mm_mul_sd(_mm_set_sd(0.414_213_562_373_095_05), mx));
        let num = sel(big, _mm_sub_sd(mn, mx), mn);
        let mx0 = _mm_cmpeq_sd(mx, _mm_setzero_pd());
        let den = sel(big, _mm_add_sd(mn, mx), sel(mx0, _mm_set_sd(1.0), mx));
        let t = _mm_div_sd(num, den);
        let tp = _mm_mul_sd(t, _mm_set_sd(crate::real::atan_poly(_mm_cvtsd_f64(_mm_mul_sd(t, t)))));
        // The quadrant offset and sign, off the critical path (see the scalar form).
        let swap = _mm_cmpgt_sd(ay, ax);
        let xneg = _mm_castsi128_pd(_mm_set1_epi64x(((x.to_bits() as i32) >> 31) as i64));
        let flip = _mm_xor_pd(swap, xneg);
        let b = _mm_and_pd(big, _mm_set_sd(FRAC_PI_4));
        let base = _mm_and_pd(swap, _mm_set_sd(FRAC_PI_2));
        let base = sel(xneg, _mm_sub_sd(_mm_set_sd(PI), base), base);
        let k = sel(flip, _mm_sub_sd(base, b), _mm_add_sd(base, b));
        let sign = _mm_and_pd(flip, _mm_castsi128_pd(_mm_set1_epi64x(i64::MIN)));
        let r = _mm_add_sd(k, _mm_xor_pd(tp, sign));
        Real::copysign(_mm_cvtsd_f64(r) as f32, y)
    }
}

/// `atan2_f32(y, x)` for y > 0 (finite) and x ≥ 0 or NaN — the half angle of
/// `to_axis_angle` after its sign flip — with the same operations on that quadrant, so the
/// same bits (tested): the negative-x offset, the final sign and the NaN test of y drop out.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
pub(crate) fn atan2_first_quadrant_f32(y: f32, x: f32) -> f32 {
    crate::real::atan2_f32_scalar(y, x)
}

/// See the non-x86-64 `atan2_first_quadrant_f32`.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) fn atan2_first_quadrant_f32(y: f32, x: f32) -> f32 {
    if x.is_nan() {
        return x;
    }
    // SAFETY: SSE2 is x86-64 baseline; these intrinsics only touch registers.
    unsafe {
        use core::arch::x86_64::*;
        use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};
        let sel = |m: __m128d, a: __m128d, b: __m128d| _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b));
        // x may be −0: its magnitude, as atan2_f32 takes it.
        let ax = _mm_and_pd(_mm_set_sd(x as f64), _mm_castsi128_pd(_mm_set1_epi64x(i64::MAX)));
        let ay = _mm_set_sd(y as f64);
        let (mn, mx) = (_mm_min_sd(ax, ay), _mm_max_sd(ax, ay));
        let big = _mm_cmpgt_sd(mn, _mm_mul_sd(_mm_set_sd(0.414_213_562_373_095_05), mx));
        let num = sel(big, _mm_sub_sd(mn, mx), mn);
        // mx ≥ y > 0: no zero denominator.
        let den = sel(big, _mm_add_sd(mn, mx), mx);
        let t = _mm_div_sd(num, den);
        let tp = _mm_mul_sd(t, _mm_set_sd(crate::real::atan_poly(_mm_cvtsd_f64(_mm_mul_sd(t, t)))));
        let swap = _mm_cmpgt_sd(ay, ax);
        let b = _mm_and_pd(big, _mm_set_sd(FRAC_PI_4));
        let base = _mm_and_pd(swap, _mm_set_sd(FRAC_PI_2));
        let k = sel(swap, _mm_sub_sd(base, b), _mm_add_sd(base, b));
        let sign = _mm_and_pd(swap, _mm_castsi128_pd(_mm_set1_epi64x(i64::MIN)));
        _mm_cvtsd_f64(_mm_add_sd(k, _mm_xor_pd(tp, sign))) as f32
    }
}

/// The f32 reference of the inverse and normalize kernels: ‖q‖² summed pairwise as
/// (x² + y²) + (z² + w²) (the order of a two-step horizontal add), then one division per
/// component, which rounds once (more accurate than multiplying by a rounded reciprocal, and
/// as fast in SIMD, where four divisions cost one).
#[inline(always)]
fn norm2_pairwise_f32(q: [f32; 4]) -> f32 {
    let [x, y, z, w] = q;
    (x * x + y * y) + (z * z + w * w)
}

/// n2 in (1e-30, 1e30): one unsigned compare of the bits (negative and NaN bit patterns are
/// above 1e30's, so they fail too).
#[inline(always)]
fn in_range_f32(n2: f32) -> bool {
    const LO: u32 = 0x0da2_4260 + 1; // 1e-30f32.to_bits() (a literal: const to_bits needs 1.83)
    const HI: u32 = 0x7149_f2ca; // 1e30f32.to_bits()
    n2.to_bits().wrapping_sub(LO) < HI - LO
}

#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
#[inline(always)]
fn inverse_in_range_f32_ref(q: [f32; 4]) -> Option<[f32; 4]> {
    let n2 = norm2_pairwise_f32(q);
    if !in_range_f32(n2) {
        return None;
    }
    Some([-q[0] / n2, -q[1] / n2, -q[2] / n2, q[3] / n2])
}

#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
#[inline(always)]
fn normalize_in_range_f32_ref(q: [f32; 4]) -> Option<[f32; 4]> {
    let n2 = norm2_pairwise_f32(q);
    if !in_range_f32(n2) {
        return None;
    }
    let n = crate::Real::sqrt(n2);
    Some([q[0] / n, q[1] / n, q[2] / n, q[3] / n])
}

#[cfg(not(target_arch = "x86_64"))]
impl SingleOps for f32 {
    #[inline(always)]
    fn hamilton_product(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        crate::quat::hamilton_product_scalar(a, b)
    }
    #[inline(always)]
    fn inverse_in_range(q: [f32; 4]) -> Option<[f32; 4]> {
        inverse_in_range_f32_ref(q)
    }
    #[inline(always)]
    fn normalize_in_range(q: [f32; 4]) -> Option<[f32; 4]> {
        normalize_in_range_f32_ref(q)
    }
    #[inline(always)]
    fn nlerp(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
        crate::quat::nlerp_scalar(a, b, t)
    }
    #[inline(always)]
    fn rotate(q: [f32; 4], v: [f32; 3]) -> [f32; 3] {
        crate::quat::rotate_scalar(q, v)
    }
    #[inline(always)]
    fn from_to_fast(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 4]> {
        from_to_fast_f32(a, b)
    }
    #[inline(always)]
    fn from_unit_fast(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 4]> {
        from_unit_fast_f32(a, b)
    }
    #[inline(always)]
    fn select_lt(x: f32, y: f32, a: f32, b: f32) -> f32 {
        crate::real::select(x < y, a, b)
    }
}

/// `pshufd` of an f32 register with the literal immediate `$imm` (lane i of the result is
/// lane `($imm >> 2i) & 3` of the input), as inline assembly. The intrinsic form
/// (`_mm_shuffle_epi32` between casts) is turned back into `shufps` by LLVM, and SSE2's
/// `shufps` overwrites its input, so a shuffle of a value still needed afterwards costs a
/// register copy first; `pshufd` writes a fresh register.
#[cfg(target_arch = "x86_64")]
macro_rules! pshufd {
    ($imm:literal, $v:expr) => {{
        let v: core::arch::x86_64::__m128 = $v;
        let out: core::arch::x86_64::__m128;
        // SAFETY: pshufd is SSE2, part of the x86-64 baseline; it reads and writes registers
        // only (no memory, stack or flags).
        unsafe {
            core::arch::asm!(
                concat!("pshufd {o}, {i}, ", $imm),
                o = lateout(xmm_reg) out,
                i = in(xmm_reg) v,
                options(pure, nomem, nostack, preserves_flags),
            )
        };
        out
    }};
}

/// ‖q‖² of the loaded quaternion in all four lanes, summed as in [`norm2_pairwise_f32`].
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn norm2_splat(v: core::arch::x86_64::__m128) -> core::arch::x86_64::__m128 {
    // SAFETY: SSE is part of the x86-64 baseline; these intrinsics only touch registers.
    unsafe {
        use core::arch::x86_64::*;
        let sq = _mm_mul_ps(v, v);
        // (x² + y², y² + x², z² + w², w² + z²): the two halves are each summed in all lanes.
        let t = _mm_add_ps(sq, _mm_shuffle_ps::<0b10_11_00_01>(sq, sq));
        // Swap the halves and add: every lane is (x² + y²) + (z² + w²) (addition commutes).
        _mm_add_ps(t, _mm_shuffle_ps::<0b01_00_11_10>(t, t))
    }
}

/// [`norm2_splat`] with its two shuffles as `pshufd`: the same lanes and additions, so the
/// same bits, two register copies fewer. For the inverse, whose loop is bound by the front
/// end (divps issues every 3 cycles on Zen 3, the loop was 21 instructions: objdump, llvm-mca
/// znver3), measured 3.7 → 3.5 cycles. Normalize and nlerp keep `shufps`: they wait on the
/// divider and on their dependency chain, measured no faster with `pshufd`, and on cores with
/// an integer/floating-point bypass delay `pshufd` may add latency to that chain.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn norm2_splat_pshufd(v: core::arch::x86_64::__m128) -> core::arch::x86_64::__m128 {
    use core::arch::x86_64::{_mm_add_ps, _mm_mul_ps};
    // SAFETY: SSE is part of the x86-64 baseline; the product only touches registers.
    let sq = unsafe { _mm_mul_ps(v, v) };
    let pairs = pshufd!("0xb1", sq);
    // SAFETY: as above.
    let t = unsafe { _mm_add_ps(sq, pairs) };
    let halves = pshufd!("0x4e", t);
    // SAFETY: as above.
    unsafe { _mm_add_ps(t, halves) }
}

#[cfg(target_arch = "x86_64")]
impl SingleOps for f32 {
    /// r = aw·b + ax·(bw, −bz, by, −bx) + ay·(bz, bw, −bx, −by) + az·(−by, bx, bw, −bz), summed
    /// left to right exactly as the scalar formula does (x·(−y) = −(x·y) in IEEE arithmetic).
    /// The signs come from two flipped inputs, ā = (−ax, −ay, −az, aw) and
    /// b' = (bx, −by, −bz, bw), picked up by the shuffles: ax·(bw, −bz, by, −bx) is
    /// (ax, ax, −ax, −ax)·(bw, −bz, −by, bx), and so on. Two sign flips instead of three
    /// (16 vector operations, not 17: the kernel is bound by them).
    #[inline(always)]
    fn hamilton_product(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        // SAFETY: SSE is part of the x86-64 baseline, so every intrinsic here is available on
        // any CPU this code runs on; `a`, `b` and `out` are 16 bytes each and the loads and
        // the store are unaligned.
        unsafe {
            use core::arch::x86_64::*;
            let va = _mm_loadu_ps(a.as_ptr());
            let vb = _mm_loadu_ps(b.as_ptr());
            let ca = _mm_xor_ps(va, _mm_set_ps(0.0, -0.0, -0.0, -0.0)); // ā
            let bs = _mm_xor_ps(vb, _mm_set_ps(0.0, -0.0, -0.0, 0.0)); // b'
                                                                       // Lane order of _MM_SHUFFLE(d, c, b, a): result = (x[a], x[b], y[c], y[d]).
            let aw = _mm_shuffle_ps::<0xFF>(va, va);
            let ax = _mm_shuffle_ps::<0x00>(va, ca); // (ax, ax, −ax, −ax)
            let ay = _mm_shuffle_ps::<0x55>(va, ca); // (ay, ay, −ay, −ay)
            let az = _mm_shuffle_ps::<0xAA>(va, va);
            let b1 = _mm_shuffle_ps::<0b00_01_10_11>(bs, bs); // (bw, −bz, −by, bx)
            let b2 = _mm_shuffle_ps::<0b01_00_11_10>(vb, vb); // (bz, bw, bx, by)
            let b3 = _mm_shuffle_ps::<0b10_11_00_01>(bs, bs); // (−by, bx, bw, −bz)
            let t0 = _mm_mul_ps(aw, vb);
            let t1 = _mm_mul_ps(ax, b1);
            let t2 = _mm_mul_ps(ay, b2);
            let t3 = _mm_mul_ps(az, b3);
            let r = _mm_add_ps(_mm_add_ps(_mm_add_ps(t0, t1), t2), t3);
            let mut out = [0.0f32; 4];
            _mm_storeu_ps(out.as_mut_ptr(), r);
            out
        }
    }

    #[inline(always)]
    fn inverse_in_range(q: [f32; 4]) -> Option<[f32; 4]> {
        Some(quat_inverse_sse(q))
    }

    #[inline(always)]
    fn normalize_in_range(q: [f32; 4]) -> Option<[f32; 4]> {
        Some(quat_normalize_sse(q))
    }

    /// The reference's operations lane for lane, with the flip as the dot product's sign bit
    /// xored into `b` instead of a branch (the benchmark's random pairs flip half the time),
    /// and the dot summed pairwise, (x x' + y y') + (z z' + w w'), which only decides the
    /// flip: the two orders can disagree on the sign only when the dot is within rounding of
    /// zero, where both hemispheres are equally short.
    #[inline(always)]
    fn nlerp(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
        // SAFETY: SSE is x86-64 baseline; `a`, `b` and `out` are 16 bytes each, the loads and
        // the store are unaligned.
        unsafe {
            use core::arch::x86_64::*;
            let va = _mm_loadu_ps(a.as_ptr());
            let vb = _mm_loadu_ps(b.as_ptr());
            let p = _mm_mul_ps(va, vb);
            let s = _mm_add_ps(p, _mm_shuffle_ps::<0b10_11_00_01>(p, p));
            let d = _mm_add_ps(s, _mm_shuffle_ps::<0b01_00_11_10>(s, s));
            // The sign bit of d in every lane: −b where d has its sign bit set.
            let e = _mm_xor_ps(vb, _mm_and_ps(d, _mm_set1_ps(-0.0)));
            let l = _mm_add_ps(va, _mm_mul_ps(_mm_sub_ps(e, va), _mm_set1_ps(t)));
            let mut out = [0.0f32; 4];
            _mm_storeu_ps(out.as_mut_ptr(), normalize_m128(l));
            out
        }
    }

    /// The reference's operations lane for lane: a × b as (a·b.yzx − a.yzx·b).yzx (the same
    /// products and differences per lane as the scalar cross product, 3 shuffles instead of
    /// 4), ×2 as t + t (exact either way), then (v + w·t) + u × t. Lane 3 is don't-care.
    #[inline(always)]
    fn rotate(q: [f32; 4], v: [f32; 3]) -> [f32; 3] {
        // SAFETY: SSE is x86-64 baseline; `q` and `out` are 16 bytes, the load and the store
        // are unaligned.
        unsafe {
            use core::arch::x86_64::*;
            const YZX: i32 = 0b11_00_10_01;
            let u = _mm_loadu_ps(q.as_ptr());
            let vv = _mm_set_ps(0.0, v[2], v[1], v[0]);
            let u_yzx = _mm_shuffle_ps::<YZX>(u, u);
            let c = _mm_sub_ps(_mm_mul_ps(u, _mm_shuffle_ps::<YZX>(vv, vv)), _mm_mul_ps(u_yzx, vv));
            let c = _mm_shuffle_ps::<YZX>(c, c);
            let t = _mm_add_ps(c, c);
            let w = _mm_shuffle_ps::<0xFF>(u, u);
            let d = _mm_sub_ps(_mm_mul_ps(u, _mm_shuffle_ps::<YZX>(t, t)), _mm_mul_ps(u_yzx, t));
            let d = _mm_shuffle_ps::<YZX>(d, d);
            let r = _mm_add_ps(_mm_add_ps(vv, _mm_mul_ps(t, w)), d);
            let mut out = [0.0f32; 4];
            _mm_storeu_ps(out.as_mut_ptr(), r);
            [out[0], out[1], out[2]]
        }
    }

    #[inline(always)]
    fn select_lt(x: f32, y: f32, a: f32, b: f32) -> f32 {
        select_lt_sse!(
            x,
            y,
            a,
            b,
            _mm_set_ss,
            _mm_cmplt_ss,
            _mm_and_ps,
            _mm_andnot_ps,
            _mm_or_ps,
            _mm_cvtss_f32
        )
    }

    #[inline(always)]
    fn from_to_fast(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 4]> {
        from_to_fast_f32(a, b)
    }
    #[inline(always)]
    fn from_unit_fast(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 4]> {
        from_unit_fast_f32(a, b)
    }
}

/// The whole f32 inverse (hot path inline, rescaling cold path out of line). The cold path
/// takes and returns `__m128` through the C ABI, where it travels in xmm0: so the two paths
/// meet in a register and the hot path does not round-trip the result through the stack.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn quat_inverse_sse(q: [f32; 4]) -> [f32; 4] {
    // SAFETY: SSE is x86-64 baseline; `q` and `out` are 16 readable/writable bytes and the
    // load and store are unaligned.
    unsafe {
        use core::arch::x86_64::*;
        let v = _mm_loadu_ps(q.as_ptr());
        let n2 = norm2_splat_pshufd(v);
        let r = if in_range_f32(_mm_cvtss_f32(n2)) {
            _mm_div_ps(_mm_xor_ps(v, _mm_set_ps(0.0, -0.0, -0.0, -0.0)), n2)
        } else {
            inverse_cold(v)
        };
        let mut out = [0.0f32; 4];
        _mm_storeu_ps(out.as_mut_ptr(), r);
        out
    }
}

/// The whole f32 normalize, laid out as [`quat_inverse_sse`].
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn quat_normalize_sse(q: [f32; 4]) -> [f32; 4] {
    // SAFETY: as in `quat_inverse_sse`.
    unsafe {
        use core::arch::x86_64::*;
        let mut out = [0.0f32; 4];
        _mm_storeu_ps(out.as_mut_ptr(), normalize_m128(_mm_loadu_ps(q.as_ptr())));
        out
    }
}

/// [`quat_normalize_sse`] on a register.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn normalize_m128(v: core::arch::x86_64::__m128) -> core::arch::x86_64::__m128 {
    // SAFETY: SSE is x86-64 baseline; these intrinsics only touch registers.
    unsafe {
        use core::arch::x86_64::*;
        let n2 = norm2_splat(v);
        if in_range_f32(_mm_cvtss_f32(n2)) {
            _mm_div_ps(v, _mm_sqrt_ps(n2))
        } else {
            normalize_cold(v)
        }
    }
}

#[cfg(target_arch = "x86_64")]
fn m128_to_array(v: core::arch::x86_64::__m128) -> [f32; 4] {
    let mut out = [0.0f32; 4];
    // SAFETY: SSE is x86-64 baseline; `out` is 16 writable bytes, the store is unaligned.
    unsafe { core::arch::x86_64::_mm_storeu_ps(out.as_mut_ptr(), v) };
    out
}

#[cfg(target_arch = "x86_64")]
fn array_to_m128(a: [f32; 4]) -> core::arch::x86_64::__m128 {
    // SAFETY: SSE is x86-64 baseline; `a` is 16 readable bytes, the load is unaligned.
    unsafe { core::arch::x86_64::_mm_loadu_ps(a.as_ptr()) }
}

#[cfg(target_arch = "x86_64")]
#[cold]
#[inline(never)]
#[allow(improper_ctypes_definitions)] // only called from Rust, for the xmm0 calling convention
extern "C" fn inverse_cold(v: core::arch::x86_64::__m128) -> core::arch::x86_64::__m128 {
    array_to_m128(crate::Quaternion::from_array(m128_to_array(v)).inverse_rescaled().to_array())
}

#[cfg(target_arch = "x86_64")]
#[cold]
#[inline(never)]
#[allow(improper_ctypes_definitions)] // only called from Rust, for the xmm0 calling convention
extern "C" fn normalize_cold(v: core::arch::x86_64::__m128) -> core::arch::x86_64::__m128 {
    array_to_m128(crate::Quaternion::from_array(m128_to_array(v)).normalize_rescaled().to_array())
}

/// c₀ + c₁w + … in each of two lanes at once, lane j with its own argument w[j] and its own
/// coefficients c[i][j] (Estrin's scheme: pairs combined with w, then w², w⁴, …, a dependency chain log₂ N multiply-adds long). Slerp uses it for its two sincs
/// (for 1 − t and t) and for the two halves of its θ/sin θ polynomial. SSE2 on x86-64, scalar
/// elsewhere; the same operations in the same order either way, so each lane is bit-identical
/// to a scalar evaluation.
#[inline(always)]
pub(crate) fn estrin_lanes<const N: usize>(w: [f64; 2], c: &[[f64; 2]; N]) -> [f64; 2] {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE2 is x86-64 baseline; these intrinsics only touch registers, and the store
    // writes the 16 bytes of `out` (unaligned).
    unsafe {
        use core::arch::x86_64::*;
        let mut v = c.map(|ci| _mm_set_pd(ci[1], ci[0]));
        let (mut n, mut p) = (N, _mm_set_pd(w[1], w[0]));
        while n > 1 {
            let half = n / 2;
            for i in 0..half {
                v[i] = _mm_add_pd(v[2 * i], _mm_mul_pd(p, v[2 * i + 1]));
            }
            if n % 2 == 1 {
                v[half] = v[n - 1];
            }
            n = half + n % 2;
            p = _mm_mul_pd(p, p);
        }
        let mut out = [0.0f64; 2];
        _mm_storeu_pd(out.as_mut_ptr(), v[0]);
        out
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        [0, 1].map(|j| {
            let mut v = c.map(|ci| ci[j]);
            let (mut n, mut p) = (N, w[j]);
            while n > 1 {
                let half = n / 2;
                for i in 0..half {
                    v[i] = v[2 * i] + p * v[2 * i + 1];
                }
                if n % 2 == 1 {
                    v[half] = v[n - 1];
                }
                n = half + n % 2;
                p = p * p;
            }
            v[0]
        })
    }
}

#[cfg(test)]
mod tests {
    use super::{inverse_in_range_f32_ref, normalize_in_range_f32_ref, SingleOps};
    use crate::quat::hamilton_product_scalar;
    use crate::test_util::{same_bits, xorshift};
    use crate::Quat;

    /// Asserts that `Quat::inverse` and `Quat::normalize` of `q` equal the reference bit for
    /// bit: its hot formula where ‖q‖² is in range, the rescaling path elsewhere.
    fn assert_inverse_normalize_bitwise(q: [f32; 4]) {
        let quat = Quat::from_array(q);
        let inv_ref = inverse_in_range_f32_ref(q).unwrap_or_else(|| quat.inverse_rescaled().to_array());
        let norm_ref = normalize_in_range_f32_ref(q).unwrap_or_else(|| quat.normalize_rescaled().to_array());
        let (inv, norm) = (quat.inverse().to_array(), quat.normalize().to_array());
        assert!(same_bits(inv, inv_ref), "inverse of {q:?}: {inv:?}, reference {inv_ref:?}");
        assert!(same_bits(norm, norm_ref), "normalize of {q:?}: {norm:?}, reference {norm_ref:?}");
    }

    /// The SIMD inverse and normalize (hot path and cold path) equal the scalar reference bit
    /// for bit: its hot formula where ‖q‖² is in range, the rescaling path elsewhere (zero,
    /// subnormal, huge, NaN and infinite norms).
    #[test]
    fn inverse_and_normalize_match_reference_bitwise() {
        let specials = [0.0f32, -0.0, 1.0, -1.0, 0.5, 1e-40, 1e-16, 3e15, -3e38, f32::INFINITY, f32::NAN];
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            xorshift(&mut state);
            if state % 7 == 0 {
                specials[(state >> 8) as usize % specials.len()]
            } else {
                // Magnitudes 2^-20 … 2^20 so both range bounds are crossed.
                let m = ((state >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0;
                m * f32::from_bits((((state >> 8) % 41) as u32 + 107) << 23)
            }
        };
        let (mut hot, mut cold) = (0, 0);
        for _ in 0..200_000 {
            let q = [next(), next(), next(), next()];
            assert_inverse_normalize_bitwise(q);
            if inverse_in_range_f32_ref(q).is_some() {
                hot += 1;
            } else {
                cold += 1;
            }
        }
        assert!(hot > 10_000 && cold > 10_000, "hot {hot}, cold {cold}: both paths must be exercised");
    }

    /// The SIMD nlerp equals the scalar reference bit for bit (flipped and unflipped pairs,
    /// tiny and huge norms that take the cold path, NaN), except where the two dot-product
    /// orders disagree on the sign, which the test requires to be within rounding of zero.
    #[test]
    fn nlerp_matches_reference_bitwise() {
        use crate::quat::nlerp_scalar;
        let mut state = 0x1234_5678_9abc_def1u64;
        let mut next = || xorshift(&mut state);
        let (mut flipped, mut cold, mut disagree) = (0, 0, 0);
        for i in 0..200_000 {
            let mut unit = || ((next() >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0;
            let scale = match i % 10 {
                0 => 1e-20,
                1 => 3e18,
                _ => 1.0,
            };
            let mut a = [unit(), unit(), unit(), unit()].map(|x| x * scale);
            let b = [unit(), unit(), unit(), unit()].map(|x| x * scale);
            if i % 997 == 0 {
                a[2] = f32::NAN;
            }
            let t = unit() * 0.75 + 0.5;
            let want = nlerp_scalar(a, b, t);
            let got = <f32 as SingleOps>::nlerp(a, b, t);
            let d_seq = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
            let d_pair = (a[0] * b[0] + a[1] * b[1]) + (a[2] * b[2] + a[3] * b[3]);
            if d_seq.is_sign_negative() != d_pair.is_sign_negative() {
                let m: f32 = (0..4).map(|k| (a[k] * b[k]).abs()).sum();
                assert!(d_seq.abs() <= 4.0 * f32::EPSILON * m, "{a:?} {b:?}: dots {d_seq} {d_pair}");
                disagree += 1;
                continue;
            }
            assert!(same_bits(got, want), "nlerp({a:?}, {b:?}, {t}): {got:?}, reference {want:?}");
            flipped += d_seq.is_sign_negative() as u32;
            let l: [f32; 4] = core::array::from_fn(|k| a[k] + (b[k] - a[k]) * t);
            cold += !super::in_range_f32(norm2(l)) as u32;
        }
        assert!(flipped > 50_000 && cold > 20_000, "flipped {flipped}, cold {cold}: paths not exercised");
        assert!(disagree < 100, "{disagree} sign disagreements");
    }

    fn norm2(q: [f32; 4]) -> f32 {
        super::norm2_pairwise_f32(q)
    }

    /// Component values at the edges of the f32 inverse / normalize / nlerp paths: signed
    /// zeros, units, a subnormal, values whose squares leave the (1e-30, 1e30) range, the
    /// largest finite, infinities and NaNs of both signs.
    const EDGE_F32: [f32; 14] = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.5,
        1e-40,
        -1e-16,
        1e-15,
        2e15,
        -3e38,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
        -f32::NAN,
    ];

    /// Inverse and normalize against the reference (hot formula in range, rescaling path
    /// outside), bit for bit, on every quaternion with components from [`EDGE_F32`] (14⁴).
    #[test]
    fn inverse_and_normalize_edge_grid_bitwise() {
        let (mut hot, mut cold) = (0, 0);
        for i in 0..EDGE_F32.len().pow(4) {
            let q: [f32; 4] =
                core::array::from_fn(|k| EDGE_F32[i / EDGE_F32.len().pow(k as u32) % EDGE_F32.len()]);
            assert_inverse_normalize_bitwise(q);
            if super::in_range_f32(norm2(q)) {
                hot += 1;
            } else {
                cold += 1;
            }
        }
        assert!(hot > 1_000 && cold > 10_000, "hot {hot}, cold {cold}");
    }

    /// Inverse and normalize across both ends of the hot range: single-component and
    /// two-component quaternions whose ‖q‖² falls within a few ulps of 1e-30 and of 1e30, on
    /// both sides of each bound (each side must be hit), bit for bit against the reference.
    #[test]
    fn inverse_and_normalize_range_bounds_bitwise() {
        let lo = 1e-30f32.to_bits();
        let hi = 1e30f32.to_bits();
        let mut seen = [[0u32; 2]; 2]; // [bound][inside]
        for (bi, bound) in [lo, hi].into_iter().enumerate() {
            let root = f32::from_bits(bound).sqrt().to_bits();
            for dx in 0..64u32 {
                let x = f32::from_bits(root - 32 + dx);
                for (lane, y) in [(0usize, 0.0f32), (3, 0.0), (1, x * 1e-4), (2, -x * 0.5)] {
                    let mut q = [0.0f32; 4];
                    q[lane] = -x;
                    q[(lane + 1) % 4] = y;
                    let n2 = norm2(q).to_bits();
                    if n2.abs_diff(bound) > 40 {
                        continue;
                    }
                    let inside = super::in_range_f32(norm2(q));
                    assert_eq!(inside, if bi == 0 { n2 > lo } else { n2 < hi }, "{q:?}: n2 bits {n2:#x}");
                    seen[bi][inside as usize] += 1;
                    assert_inverse_normalize_bitwise(q);
                }
            }
        }
        assert!(seen.iter().flatten().all(|&n| n >= 4), "bound sides hit: {seen:?}");
    }

    /// nlerp against the reference bit for bit on edge inputs: components from [`EDGE_F32`]
    /// (random picks, plus every pair of the signed-zero / unit patterns, which includes
    /// a component −0 against +0 and exactly orthogonal pairs whose dot is ±0), t at 0, −0, 1,
    /// ½, outside [0, 1], subnormal, ±∞ and NaN. Where the two dot orders disagree on the sign
    /// (dot within rounding of zero) the flip may differ and the pair is skipped.
    #[test]
    fn nlerp_edges_bitwise() {
        use crate::quat::nlerp_scalar;
        let ts =
            [0.0f32, -0.0, 1.0, 0.5, 0.3, -0.25, 1.75, 1e-40, f32::INFINITY, f32::NEG_INFINITY, f32::NAN];
        let small = [0.0f32, -0.0, 1.0, -1.0];
        let mut cases: Vec<([f32; 4], [f32; 4])> = Vec::new();
        let pick = |i: usize| -> [f32; 4] { core::array::from_fn(|k| small[i >> (2 * k) & 3]) };
        for i in 0..256 {
            for j in 0..256 {
                cases.push((pick(i), pick(j)));
            }
        }
        let mut state = 0x0dd1_5ea5_e5a1_7eedu64;
        for _ in 0..100_000 {
            let mut q = || -> [f32; 4] {
                core::array::from_fn(|_| {
                    let r = xorshift(&mut state);
                    if r % 3 == 0 {
                        EDGE_F32[(r >> 8) as usize % EDGE_F32.len()]
                    } else {
                        ((r >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
                    }
                })
            };
            cases.push((q(), q()));
        }
        let (mut checked, mut flipped, mut skipped) = (0u32, 0u32, 0u32);
        for (n, &(a, b)) in cases.iter().enumerate() {
            let d_seq = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
            let d_pair = (a[0] * b[0] + a[1] * b[1]) + (a[2] * b[2] + a[3] * b[3]);
            if d_seq.is_sign_negative() != d_pair.is_sign_negative() {
                skipped += 1;
                continue;
            }
            for (m, &t) in ts.iter().enumerate() {
                if (n + m) % 3 != 0 && n >= 65_536 {
                    continue; // a third of the t values on the random pairs
                }
                let (got, want) = (<f32 as SingleOps>::nlerp(a, b, t), nlerp_scalar(a, b, t));
                assert!(same_bits(got, want), "nlerp({a:?}, {b:?}, {t}): {got:?}, reference {want:?}");
                checked += 1;
            }
            flipped += d_pair.is_sign_negative() as u32;
        }
        assert!(checked > 1_000_000 && flipped > 20_000, "checked {checked}, flipped {flipped}");
        // Sign disagreements need a NaN or a dot within rounding of zero (±0 sums here).
        assert!(skipped < 1_000, "{skipped} pairs skipped");
    }

    /// The SIMD vector rotation equals the scalar reference bit for bit (unit, non-unit and
    /// non-finite quaternions, vectors of magnitudes 1e-20 … 1e20, signed zeros).
    #[test]
    fn rotate_matches_reference_bitwise() {
        use crate::quat::rotate_scalar;
        let specials = [0.0f32, -0.0, 1.0, -1.0, 1e-40, f32::INFINITY, f32::NAN];
        let mut state = 0x3c6e_f372_fe94_f82bu64;
        let mut next = || xorshift(&mut state);
        for i in 0..200_000 {
            let mut unit = || ((next() >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0;
            let mut q = [unit(), unit(), unit(), unit()];
            let n = q.iter().map(|x| x * x).sum::<f32>().sqrt();
            if i % 3 != 0 {
                q = q.map(|x| x / n);
            }
            let s = f32::from_bits((((i as u32 * 2_654_435_761) >> 8) % 133 + 60) << 23); // 2^-67…2^65
            let mut v = [unit() * s, unit() * s, unit() * s];
            if i % 101 == 0 {
                let k = next() as usize;
                v[k % 3] = specials[(k >> 8) % specials.len()];
                q[(k >> 4) % 4] = specials[(k >> 12) % specials.len()];
            }
            let (got, want) = (<f32 as SingleOps>::rotate(q, v), rotate_scalar(q, v));
            assert!(same_bits(got, want), "rotate({q:?}, {v:?}): {got:?}, reference {want:?}");
        }
    }

    /// The f64 normalize and inverse kernels equal the generic reference bit for bit: its hot
    /// formula where ‖q‖² is in range, the rescaling path elsewhere (zero, subnormal, huge,
    /// NaN and infinite norms, and norms² just either side of both range bounds).
    #[test]
    fn normalize_and_inverse_f64_match_reference_bitwise() {
        use crate::{DQuat, Real};
        let specials = [0.0f64, -0.0, 1.0, -1.0, 1e-310, 1e-150, 3e150, -1e300, f64::INFINITY, f64::NAN];
        let mut state = 0x243f_6a88_85a3_08d3u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let (mut hot, mut cold) = (0, 0);
        for i in 0..200_000 {
            let r = next();
            let mut q = [0.0f64; 4];
            for (k, c) in q.iter_mut().enumerate() {
                let u = ((next() >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0;
                // Magnitudes 2^-160 … 2^160, so ‖q‖² crosses 1e-290 and 1e290.
                *c = u * f64::from_bits((((r >> (8 * k)) % 321) + 863) << 52);
            }
            if i % 7 == 0 {
                q[(r % 4) as usize] = specials[(r >> 40) as usize % specials.len()];
            }
            if i % 11 == 0 {
                // ‖q‖² within a few ulps of a range bound.
                let bound = if i % 2 == 0 { f64::TINY_SQUARED } else { f64::HUGE_SQUARED };
                let t = f64::from_bits(bound.to_bits() + (r % 5) - 2);
                q = [t.sqrt(), 0.0, 0.0, 0.0];
            }
            let quat = DQuat::from_array(q);
            let want = crate::quat::normalize_in_range_scalar(q)
                .unwrap_or_else(|| quat.normalize_rescaled().to_array());
            let got = super::quat_normalize_f64(q);
            let same = (0..4)
                .all(|k| got[k].to_bits() == want[k].to_bits() || (got[k].is_nan() && want[k].is_nan()));
            assert!(same, "normalize({q:?}): {got:?}, reference {want:?}");
            assert_eq!(
                quat.normalize().to_array().map(f64::to_bits),
                got.map(f64::to_bits),
                "via Quaternion"
            );
            let want =
                crate::quat::inverse_in_range_scalar(q).unwrap_or_else(|| quat.inverse_rescaled().to_array());
            let got = super::quat_inverse_f64(q);
            let same = (0..4)
                .all(|k| got[k].to_bits() == want[k].to_bits() || (got[k].is_nan() && want[k].is_nan()));
            assert!(same, "inverse({q:?}): {got:?}, reference {want:?}");
            assert_eq!(quat.inverse().to_array().map(f64::to_bits), got.map(f64::to_bits), "via Quaternion");
            if crate::quat::normalize_in_range_scalar(q).is_some() {
                hot += 1;
            } else {
                cold += 1;
            }
        }
        assert!(hot > 50_000 && cold > 20_000, "hot {hot}, cold {cold}");
    }

    /// The f64 SIMD product equals the scalar reference bit for bit, specials included.
    #[test]
    fn product_f64_matches_scalar_bitwise() {
        let specials = [0.0f64, -0.0, 1.0, -1.0, 0.5, 1e-310, -3e307, f64::INFINITY, f64::NAN, 7.25e-3];
        let mut state = 0x6a09_e667_f3bc_c908u64;
        let mut next = || {
            xorshift(&mut state);
            if state % 5 == 0 {
                specials[(state >> 8) as usize % specials.len()]
            } else {
                ((state >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
            }
        };
        for _ in 0..200_000 {
            let a = [next(), next(), next(), next()];
            let b = [next(), next(), next(), next()];
            let simd = <f64 as SingleOps>::hamilton_product(a, b);
            let scalar = hamilton_product_scalar(a, b);
            assert!(same_bits(simd, scalar), "{a:?} * {b:?} gave {simd:?}, scalar {scalar:?}");
        }
    }

    /// The SIMD product equals the scalar reference bit for bit, specials included.
    #[test]
    fn product_matches_scalar_bitwise() {
        let specials = [0.0f32, -0.0, 1.0, -1.0, 0.5, 1e-40, -3e38, f32::INFINITY, f32::NAN, 7.25e-3];
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            xorshift(&mut state);
            if state % 5 == 0 {
                specials[(state >> 8) as usize % specials.len()]
            } else {
                ((state >> 40) as f32 / (1u64 << 24) as f32) * 4.0 - 2.0
            }
        };
        for _ in 0..200_000 {
            let a = [next(), next(), next(), next()];
            let b = [next(), next(), next(), next()];
            let simd = <f32 as SingleOps>::hamilton_product(a, b);
            let scalar = hamilton_product_scalar(a, b);
            assert!(same_bits(simd, scalar), "{a:?} * {b:?} gave {simd:?}, scalar {scalar:?}");
        }
    }
}

/// Sine and cosine for the f32 single-rotation constructors (`from_axis_angle`,
/// `from_rotation_x/y/z`, `from_euler`), evaluated in f64 and meant to be rounded to f32: one
/// Cody–Waite reduction by π (sin and cos of x − kπ are (−1)^k times those of x, so the
/// quadrant is one sign, no lane swap) and fitted polynomials on [−π/2, π/2] by Estrin's
/// scheme, two lanes at a time on x86-64 (SSE2) and the same operations in scalar code
/// elsewhere, so the results are the same bits everywhere. A separate block: the kernels above
/// are not touched.
pub(crate) mod trig {
    /// Beyond this |x| (and for NaN or ±∞) callers use the library's sine and cosine: the
    /// two-part reduction keeps r accurate to about 1e-16 absolute up to here.
    pub(crate) const LIMIT: f64 = 1.0e5;
    /// 1/π.
    const FRAC_1_PI: f64 = core::f64::consts::FRAC_1_PI;
    /// π = HI + LO to about 2e-27: HI has 33 significant bits, so k·HI is exact for
    /// |k| < 2^20 (twice the fdlibm split of π/2; published constants).
    const PI_HI: f64 = 2.0 * 1.570_796_326_734_125_6;
    const PI_LO: f64 = 2.0 * 6.077_100_506_506_192e-11;
    /// 1.5·2^52: x/π + MAGIC rounds to an integer k (ties to even) held in the low mantissa
    /// bits (bit 0 of the pattern is k's parity), for |x/π| < 2^51.
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    /// Up to this |x| (π/2 rounded down), x/π rounds to at most ½ and the tie goes to even,
    /// so the reference's k is +0, r = x − (+0) − (+0) = x (also for −0) and nothing is
    /// negated: the `_small` forms skip those five dependent operations, same bits. Euler and
    /// axis angles within ±π, the usual range, have their halves here.
    pub(crate) const SMALL: f64 = core::f64::consts::FRAC_PI_2;
    /// The largest f32 angle whose half is within [`SMALL`] (π rounded down to f32; f32's
    /// `PI` is above π).
    pub(crate) const SMALL_ANGLE_F32: f32 = 3.141_592_5;

    /// Terms per polynomial.
    const N: usize = 6;
    /// sin r = r + r·z·S(z), z = r², |r| ≤ π/2: S fitted here (least squares reweighted toward
    /// equal ripple), relative error of the sine below 7e-14; highest degree first.
    const SIN: [f64; N] = [
        1.540_952_687_904_159_2e-10,
        -2.503_019_684_398_484_2e-8,
        2.755_695_311_178_471_7e-6,
        -1.984_126_672_973_145_4e-4,
        8.333_333_321_087_46e-3,
        -0.166_666_666_665_046_5,
    ];
    /// cos r = (1 − z/2) + z²·C(z): C fitted the same way to the absolute error (the cosine
    /// goes to 0 at π/2), below 5e-15. For f32 results that is below 0.05 ulp wherever the
    /// cosine is above 1e-6; below, only the absolute bound holds, which as a rotation error
    /// is under 1e-14 rad.
    const COS: [f64; N] = [
        -1.102_877_805_864_236_9e-11,
        2.086_023_950_689_825_4e-9,
        -2.755_700_577_072_640_6e-7,
        2.480_158_416_238_257_8e-5,
        -1.388_888_887_345_301_2e-3,
        4.166_666_666_638_355e-2,
    ];

    /// c[N−1] + c[N−2]·z + … (coefficients highest degree first) by Estrin's scheme: pairs
    /// joined with z, then z², …, fewer dependent steps than Horner's. One operation order
    /// for the scalar reference and the SIMD forms.
    #[inline(always)]
    fn estrin<V: Copy>(z: V, c: [V; N], add: impl Fn(V, V) -> V, mul: impl Fn(V, V) -> V) -> V {
        let mut v: [V; N] = core::array::from_fn(|i| c[N - 1 - i]);
        let (mut n, mut p) = (N, z);
        while n > 1 {
            let half = n / 2;
            for i in 0..half {
                v[i] = add(v[2 * i], mul(p, v[2 * i + 1]));
            }
            if n % 2 == 1 {
                v[half] = v[n - 1];
            }
            n = half + n % 2;
            p = mul(p, p);
        }
        v[0]
    }

    /// The scalar reference: (sin x, cos x) for |x| ≤ [`LIMIT`]. k = round(x/π),
    /// r = (x − k·HI) − k·LO (the first step exact), s = r + r·z·S(z) with the sign of r (also
    /// for −0), c = (1 − z/2) + z²·C(z), both negated for odd k.
    #[cfg_attr(target_arch = "x86_64", allow(dead_code))]
    #[inline(always)]
    pub(crate) fn sin_cos_ref(x: f64) -> (f64, f64) {
        let t = x * FRAC_1_PI + MAGIC;
        let k = t - MAGIC;
        let r = (x - k * PI_HI) - k * PI_LO;
        let z = r * r;
        let ps = estrin(z, SIN, |a, b| a + b, |a, b| a * b);
        let pc = estrin(z, COS, |a, b| a + b, |a, b| a * b);
        let sign = 1u64 << 63;
        let s = f64::from_bits((r + (r * z) * ps).to_bits() | (r.to_bits() & sign));
        let c = (1.0 - 0.5 * z) + (z * z) * pc;
        let flip = t.to_bits() << 63;
        (f64::from_bits(s.to_bits() ^ flip), f64::from_bits(c.to_bits() ^ flip))
    }

    /// `c` (highest degree first) for the argument 4z instead of z, times `f`: c_j·f/4^j.
    /// Powers of two only: evaluated at 4z, every step of the Estrin evaluation is the
    /// reference's step at z scaled exactly (for f32-derived arguments every product that is
    /// not absorbed by a larger term stays above f64's subnormal range).
    #[cfg(target_arch = "x86_64")]
    macro_rules! scaled {
        ($c:expr, $f:expr) => {
            [
                $c[0] * ($f / 1024.0),
                $c[1] * ($f / 256.0),
                $c[2] * ($f / 64.0),
                $c[3] * ($f / 16.0),
                $c[4] * ($f / 4.0),
                $c[5] * $f,
            ]
        };
    }

    // The forms below take whole angles a = 2x, so no halving sits at the head of the chain:
    // with R = 2r and Z = R² = 4z (both exact), F·sin x = (F/2)·R + (R·Z)·(F/8)·S(Z/4) and
    // F·cos x = (F − (F/8)·Z) + Z²·(F/16)·C(Z/4): the reference's operations scaled by powers
    // of two, so F times the reference's bits. F = 2 for the two-lane form and the axis
    // rotations, F = ¼ for the third Euler factor (2·2·¼ leaves the product unscaled), F = 1 for
    // the axis–angle kernel.
    #[cfg(target_arch = "x86_64")]
    const SIN_X2: [f64; N] = scaled!(SIN, 0.25);
    #[cfg(target_arch = "x86_64")]
    const COS_X2: [f64; N] = scaled!(COS, 0.125);
    #[cfg(target_arch = "x86_64")]
    const SIN_Q: [f64; N] = scaled!(SIN, 1.0 / 32.0);
    #[cfg(target_arch = "x86_64")]
    const COS_Q: [f64; N] = scaled!(COS, 1.0 / 64.0);
    #[cfg(target_arch = "x86_64")]
    const SIN_X1: [f64; N] = scaled!(SIN, 0.125);
    #[cfg(target_arch = "x86_64")]
    const COS_X1: [f64; N] = scaled!(COS, 0.0625);

    /// (2·sin(a/2), 2·cos(a/2)) of two f32 angles (as f64) at once, each |a| ≤ 2·[`LIMIT`]
    /// (≤ 2·[`SMALL`] without `REDUCE`): twice the reference's bits for a/2, lane for lane.
    #[inline(always)]
    pub(crate) fn half_sin_cos2_x2<const REDUCE: bool>(a: [f64; 2]) -> ([f64; 2], [f64; 2]) {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: SSE2 is x86-64 baseline; the intrinsics only touch registers, the load reads
        // the 16 bytes of `a` and the two stores write the 16 bytes of `s` and of `c`.
        unsafe {
            use core::arch::x86_64::*;
            let a = _mm_loadu_pd(a.as_ptr());
            let (r, flip) = if REDUCE {
                // The reference's reduction of a/2, doubled: k = round(a/2π), R = 2r.
                let magic = _mm_set1_pd(MAGIC);
                let t = _mm_add_pd(_mm_mul_pd(a, _mm_set1_pd(0.5 * FRAC_1_PI)), magic);
                let k = _mm_sub_pd(t, magic);
                let r = _mm_sub_pd(
                    _mm_sub_pd(a, _mm_mul_pd(k, _mm_set1_pd(2.0 * PI_HI))),
                    _mm_mul_pd(k, _mm_set1_pd(2.0 * PI_LO)),
                );
                // Odd k: bit 0 of t's pattern, moved to the sign bit.
                (r, _mm_castsi128_pd(_mm_slli_epi64::<63>(_mm_castpd_si128(t))))
            } else {
                (a, _mm_setzero_pd())
            };
            let z = _mm_mul_pd(r, r);
            let add = |a, b| _mm_add_pd(a, b);
            let mul = |a, b| _mm_mul_pd(a, b);
            let ps = estrin(z, SIN_X2.map(|c| _mm_set1_pd(c)), add, mul);
            let pc = estrin(z, COS_X2.map(|c| _mm_set1_pd(c)), add, mul);
            // The sine has the sign of R, also for R = −0 (where the sum alone gives +0).
            let sign = _mm_and_pd(r, _mm_set1_pd(-0.0));
            let sv = _mm_or_pd(_mm_add_pd(r, _mm_mul_pd(_mm_mul_pd(r, z), ps)), sign);
            let cv = _mm_add_pd(
                _mm_sub_pd(_mm_set1_pd(2.0), _mm_mul_pd(_mm_set1_pd(0.25), z)),
                _mm_mul_pd(_mm_mul_pd(z, z), pc),
            );
            let (mut s, mut c) = ([0.0; 2], [0.0; 2]);
            if REDUCE {
                _mm_storeu_pd(s.as_mut_ptr(), _mm_xor_pd(sv, flip));
                _mm_storeu_pd(c.as_mut_ptr(), _mm_xor_pd(cv, flip));
            } else {
                _mm_storeu_pd(s.as_mut_ptr(), sv);
                _mm_storeu_pd(c.as_mut_ptr(), cv);
            }
            (s, c)
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let (p, q) = (sin_cos_ref(a[0] * 0.5), sin_cos_ref(a[1] * 0.5));
            ([2.0 * p.0, 2.0 * q.0], [2.0 * p.1, 2.0 * q.1])
        }
    }

    /// (F·sin(a/2), F·cos(a/2)) of one f32 angle (as f64), F = ¼ when `QUARTER`, else 2;
    /// |a| ≤ 2·[`LIMIT`] (≤ 2·[`SMALL`] without `REDUCE`): F times the reference's bits.
    #[inline(always)]
    pub(crate) fn half_sin_cos1_scaled<const REDUCE: bool, const QUARTER: bool>(a: f64) -> (f64, f64) {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: SSE2 is x86-64 baseline; the intrinsics only touch registers and the store
        // writes the 16 bytes of `out` (unaligned).
        unsafe {
            use core::arch::x86_64::*;
            let mut out = [0.0; 2];
            _mm_storeu_pd(out.as_mut_ptr(), half_sin_cos1_pd::<REDUCE, QUARTER>(a));
            (out[0], out[1])
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let f = if QUARTER { 0.25 } else { 2.0 };
            let (s, c) = sin_cos_ref(a * 0.5);
            (f * s, f * c)
        }
    }

    /// [`half_sin_cos1_scaled`] in the two lanes of one register: `sin_cos1_pd_in` scaled.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn half_sin_cos1_pd<const REDUCE: bool, const QUARTER: bool>(a: f64) -> core::arch::x86_64::__m128d {
        // SAFETY: SSE2 is x86-64 baseline; these intrinsics only touch registers.
        unsafe {
            use core::arch::x86_64::*;
            let x = _mm_set_sd(a);
            let (r, t) = if REDUCE {
                let magic = _mm_set_sd(MAGIC);
                let t = _mm_add_sd(_mm_mul_sd(x, _mm_set_sd(0.5 * FRAC_1_PI)), magic);
                let k = _mm_sub_sd(t, magic);
                let r = _mm_sub_sd(
                    _mm_sub_sd(x, _mm_mul_sd(k, _mm_set_sd(2.0 * PI_HI))),
                    _mm_mul_sd(k, _mm_set_sd(2.0 * PI_LO)),
                );
                (r, t)
            } else {
                (x, x)
            };
            let z = _mm_mul_sd(r, r);
            let zz = _mm_unpacklo_pd(z, z);
            // (F/2·R, F − F/8·Z) + (R·Z, Z·Z)·(F/8·S(Z/4), F/16·C(Z/4)).
            let lead = if QUARTER {
                let c = _mm_sub_sd(_mm_set_sd(0.25), _mm_mul_sd(_mm_set_sd(1.0 / 32.0), z));
                _mm_unpacklo_pd(_mm_mul_sd(r, _mm_set_sd(0.125)), c)
            } else {
                _mm_unpacklo_pd(r, _mm_sub_sd(_mm_set_sd(2.0), _mm_mul_sd(_mm_set_sd(0.25), z)))
            };
            let b = _mm_mul_pd(_mm_unpacklo_pd(r, z), zz);
            let pairs: [__m128d; N] = if QUARTER {
                core::array::from_fn(|i| _mm_set_pd(COS_Q[i], SIN_Q[i]))
            } else {
                core::array::from_fn(|i| _mm_set_pd(COS_X2[i], SIN_X2[i]))
            };
            let p = estrin(zz, pairs, |a, b| _mm_add_pd(a, b), |a, b| _mm_mul_pd(a, b));
            let v = _mm_add_pd(lead, _mm_mul_pd(b, p));
            // The sine takes the sign of R (also −0); lane 1 of the mask is clear.
            let v = _mm_or_pd(v, _mm_and_pd(lead, _mm_set_pd(0.0, -0.0)));
            if !REDUCE {
                return v;
            }
            // Odd k negates both: bit 0 of t's pattern, moved to the sign bit of both lanes.
            let flip = _mm_slli_epi64::<63>(_mm_castpd_si128(_mm_unpacklo_pd(t, t)));
            _mm_xor_pd(v, _mm_castsi128_pd(flip))
        }
    }

    /// The f32 axis–angle quaternion (a·sin h, cos h), h = angle/2, for |h| ≤ [`LIMIT`],
    /// every component rounded once from f64 (the f32 axis times the f64 sine is exact before
    /// that rounding but for one f64 rounding).
    #[inline(always)]
    pub(crate) fn axis_angle_f32(a: [f32; 3], angle: f32) -> [f32; 4] {
        axis_angle_f32_in::<true>(a, angle)
    }

    /// [`axis_angle_f32`] for 0 < |angle| ≤ [`SMALL_ANGLE_F32`] (|h| ≤ [`SMALL`]): the same
    /// bits without the reduction. Not at ±0: without the sign fix (one operation on the chain)
    /// the sine of −0 comes out +0; callers send ±0 to [`axis_angle_f32`].
    #[inline(always)]
    pub(crate) fn axis_angle_f32_small(a: [f32; 3], angle: f32) -> [f32; 4] {
        axis_angle_f32_in::<false>(a, angle)
    }

    /// [`axis_angle_f32`] (`REDUCE`) or [`axis_angle_f32_small`]. Its own evaluation of the
    /// reference's operations with F = 1 (so the sine and cosine come out unscaled and the
    /// axis needs no halving): the angle in both lanes from the start, so z, z² and z⁴ are
    /// whole-register products with no broadcast on the chain, and the lead (½·R, 1 − ⅛·Z) is
    /// one multiply-add of (R, Z). Same bits as `half_sin_cos1_pd` halved, fewer operations.
    #[inline(always)]
    fn axis_angle_f32_in<const REDUCE: bool>(a: [f32; 3], angle: f32) -> [f32; 4] {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: SSE2 is x86-64 baseline; the loads read the 8 bytes of a[0..2] and the 4 of
        // a[2], the store writes the 16 bytes of `out` (all unaligned); the inline mulpd reads
        // and writes one register only.
        unsafe {
            use core::arch::x86_64::*;
            // (a_z, angle) converted as one whole-register cvtps2pd (a cvtss2sd of the angle
            // would merge into its destination register: a false dependency).
            let za = _mm_cvtps_pd(_mm_unpacklo_ps(_mm_load_ss(&a[2]), _mm_set_ss(angle)));
            let x = _mm_unpackhi_pd(za, za);
            let (r, flip) = if REDUCE {
                // The reference's reduction of a/2, doubled: k = round(a/2π), R = 2r.
                let magic = _mm_set1_pd(MAGIC);
                let t = _mm_add_pd(_mm_mul_pd(x, _mm_set1_pd(0.5 * FRAC_1_PI)), magic);
                let k = _mm_sub_pd(t, magic);
                let r = _mm_sub_pd(
                    _mm_sub_pd(x, _mm_mul_pd(k, _mm_set1_pd(2.0 * PI_HI))),
                    _mm_mul_pd(k, _mm_set1_pd(2.0 * PI_LO)),
                );
                // Odd k: bit 0 of t's pattern, moved to the sign bit.
                (r, _mm_castsi128_pd(_mm_slli_epi64::<63>(_mm_castpd_si128(t))))
            } else {
                (x, _mm_setzero_pd())
            };
            // z = r·r as an opaque mulpd: the compiler otherwise multiplies the lanes before
            // broadcasting (z, z², z⁴ each a product then a shuffle, all on the chain).
            // The VEX form when the build has AVX: a legacy-SSE instruction among VEX ones costs
            // a state transition on older Intel cores.
            let z: __m128d;
            #[cfg(target_feature = "avx")]
            core::arch::asm!(
                "vmulpd {0}, {0}, {0}",
                inout(xmm_reg) r => z,
                options(pure, nomem, nostack, preserves_flags),
            );
            #[cfg(not(target_feature = "avx"))]
            core::arch::asm!(
                "mulpd {0}, {0}",
                inout(xmm_reg) r => z,
                options(pure, nomem, nostack, preserves_flags),
            );
            let pairs: [__m128d; N] = core::array::from_fn(|i| _mm_set_pd(COS_X1[i], SIN_X1[i]));
            let p = estrin(z, pairs, |a, b| _mm_add_pd(a, b), |a, b| _mm_mul_pd(a, b));
            // (½·R, 1 − ⅛·Z) + (R·Z, Z·Z)·(⅛·S(Z/4), 1/16·C(Z/4)) (1 + (−⅛·Z) is 1 − ⅛·Z
            // exactly); the sum loses the sign of R = −0, which only the reducing form sees.
            let rz = _mm_move_sd(z, r);
            let lead = _mm_add_pd(_mm_mul_pd(rz, _mm_set_pd(-0.125, 0.5)), _mm_set_pd(1.0, 0.0));
            let v = _mm_add_pd(lead, _mm_mul_pd(_mm_mul_pd(rz, z), p));
            let v = if REDUCE {
                // The sine takes the sign of R (also −0: only this form sees zero angles); lane
                // 1 of the mask is clear. Odd k negates both.
                _mm_xor_pd(_mm_or_pd(v, _mm_and_pd(rz, _mm_set_pd(0.0, -0.0))), flip)
            } else {
                v
            };
            let lo = _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd(a.as_ptr() as *const f64)));
            let lo = _mm_mul_pd(lo, _mm_unpacklo_pd(v, v));
            // (a_z, 1)·(sin, cos).
            let hi = _mm_mul_pd(_mm_move_sd(_mm_set1_pd(1.0), za), v);
            let mut out = [0.0f32; 4];
            _mm_storeu_ps(out.as_mut_ptr(), _mm_movelh_ps(_mm_cvtpd_ps(lo), _mm_cvtpd_ps(hi)));
            out
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let (s, c) = sin_cos_ref(angle as f64 * 0.5);
            [(a[0] as f64 * s) as f32, (a[1] as f64 * s) as f32, (a[2] as f64 * s) as f32, c as f32]
        }
    }

    #[cfg(test)]
    mod tests {
        use super::*;

        fn next(state: &mut u64) -> u64 {
            *state ^= *state << 13;
            *state ^= *state >> 7;
            *state ^= *state << 17;
            *state
        }

        /// Arguments across the fast range: uniform in ±4, ±100 and ±LIMIT, near multiples of
        /// π/4 (where k changes and where the cosine or sine vanishes), tiny and signed zeros.
        fn args(seed: u64, n: usize) -> Vec<f64> {
            let mut st = seed;
            (0..n)
                .map(|i| {
                    let u = (next(&mut st) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                    match i % 6 {
                        0 => u * 4.0,
                        1 => u * 100.0,
                        2 => u * LIMIT,
                        3 => {
                            let m = (next(&mut st) % 64) as f64;
                            m * core::f64::consts::FRAC_PI_4 - 8.0 * core::f64::consts::PI + u * 1e-9
                        }
                        4 => u * 1e-8,
                        _ => [0.0, -0.0, 1.0, -1.0][i / 6 % 4],
                    }
                })
                .collect()
        }

        /// Bits of (sin, cos).
        fn bits((s, c): (f64, f64)) -> (u64, u64) {
            (s.to_bits(), c.to_bits())
        }

        /// The scaled forms at the whole angle 2x against F times the reference at x, F = 2
        /// and ¼ (exact scalings, so the reference's bits scaled).
        fn check_scaled<const REDUCE: bool>(p: [f64; 2]) {
            let (s, c) = half_sin_cos2_x2::<REDUCE>([2.0 * p[0], 2.0 * p[1]]);
            for j in 0..2 {
                let (rs, rc) = sin_cos_ref(p[j]);
                assert_eq!(bits((s[j], c[j])), bits((2.0 * rs, 2.0 * rc)), "x = {:e}", p[j]);
                let two = half_sin_cos1_scaled::<REDUCE, false>(2.0 * p[j]);
                assert_eq!(bits(two), bits((2.0 * rs, 2.0 * rc)), "x = {:e}", p[j]);
                let quarter = half_sin_cos1_scaled::<REDUCE, true>(2.0 * p[j]);
                assert_eq!(bits(quarter), bits((0.25 * rs, 0.25 * rc)), "x = {:e}", p[j]);
            }
        }

        /// The SIMD forms equal the scalar reference bit for bit (the scaled ones scaled), and
        /// so does the f32 axis–angle kernel.
        #[test]
        fn simd_forms_match_reference_bitwise() {
            let a = args(0x9e37_79b9_7f4a_7c15, 200_000);
            for p in a.chunks_exact(2) {
                check_scaled::<true>([p[0], p[1]]);
                let axis = [p[1] as f32 * 0.25, -0.5, 0.75];
                let angle = p[0] as f32;
                let got = axis_angle_f32(axis, angle);
                let (rs, rc) = sin_cos_ref(angle as f64 * 0.5);
                let want =
                    [axis[0] as f64 * rs, axis[1] as f64 * rs, axis[2] as f64 * rs, rc].map(|v| v as f32);
                assert_eq!(got.map(f32::to_bits), want.map(f32::to_bits), "x = {:e}", p[0]);
            }
        }

        /// The reduction-free forms equal the reference bit for bit over the whole of
        /// |x| ≤ SMALL: uniform, the ends ±SMALL and the doubles just inside them, near ±π/4,
        /// tiny, subnormal and signed zeros; so do the f32 axis–angle forms up to
        /// ±SMALL_ANGLE_F32, which is the largest f32 whose half is within SMALL (except at ±0,
        /// which their caller sends to the reducing form).
        #[test]
        fn small_forms_match_reference_bitwise() {
            let below = |x: f64| f64::from_bits(x.to_bits() - 1);
            let mut xs = vec![SMALL, -SMALL, below(SMALL), -below(SMALL), 0.0, -0.0, 5e-324, -1e-300];
            xs.extend((1..=64).map(|i| core::f64::consts::FRAC_PI_4 + (i as f64 - 32.0) * 1e-12));
            let mut st = 0x6a09_e667_f3bc_c909u64;
            for i in 0..300_000 {
                let u = (next(&mut st) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                xs.push(if i % 3 == 0 {
                    u * SMALL
                } else if i % 3 == 1 {
                    u * 1e-6
                } else {
                    SMALL - u.abs() * 1e-9
                });
            }
            // The promise the forms rely on: k = 0, no sign flip, r = x.
            for &x in &xs {
                assert!(x.abs() <= SMALL);
                let t = x * FRAC_1_PI + MAGIC;
                assert_eq!(t.to_bits(), MAGIC.to_bits(), "x = {x:e}");
            }
            // The scaled forms promise f32-derived whole angles: no subnormal halves.
            let f32_like: Vec<f64> = xs.iter().copied().filter(|x| *x == 0.0 || x.abs() >= 1e-45).collect();
            for p in f32_like.chunks_exact(2) {
                check_scaled::<false>([p[0], p[1]]);
            }
            let top = SMALL_ANGLE_F32;
            assert!(top as f64 * 0.5 <= SMALL && f32::from_bits(top.to_bits() + 1) as f64 * 0.5 > SMALL);
            let mut angles: Vec<f32> =
                vec![top, -top, f32::from_bits(top.to_bits() - 1), 1e-45, -1e-45, -1e-30];
            angles.extend(xs.iter().map(|&x| (2.0 * x) as f32).filter(|a| a.abs() <= top && *a != 0.0));
            for (i, &angle) in angles.iter().enumerate() {
                let axis = [0.6 - (i % 7) as f32 * 0.1, -0.48, 0.64];
                let (rs, rc) = sin_cos_ref(angle as f64 * 0.5);
                let want =
                    [axis[0] as f64 * rs, axis[1] as f64 * rs, axis[2] as f64 * rs, rc].map(|v| v as f32);
                let got = axis_angle_f32_small(axis, angle);
                assert_eq!(got.map(f32::to_bits), want.map(f32::to_bits), "angle = {angle:e}");
            }
        }

        /// Against the library's f64 sine and cosine: within 1e-13 absolute; the sine within
        /// 2e-13 relative everywhere, the cosine where it is above 0.05 (near its zeros, at
        /// arguments near odd multiples of π/2, only the absolute bound holds: the rotation is
        /// then still within 1e-14 rad). Rounded to f32, results above 1e-6 are at most 1 ulp
        /// from the library's value rounded to f32, and that rarely (a tie decided by either
        /// error).
        #[test]
        fn sin_cos_match_library() {
            let a = args(0x2545_f491_4f6c_dd1d, 600_000);
            let mut differ = 0;
            for &x in &a {
                let (s, c) = sin_cos_ref(x);
                for (k, got, want) in [(0, s, x.sin()), (1, c, x.cos())] {
                    let err = (got - want).abs();
                    assert!(err <= 1e-13, "x = {x:e}: {got:e}, library {want:e}");
                    if k == 0 || want.abs() > 0.05 {
                        // The floor: the reduction's own error, about 1e-25·|k| (f64 arguments
                        // can lie closer to a multiple of π than f32 ones).
                        assert!(err <= 2e-13 * want.abs() + 1e-20, "x = {x:e}: {got:e}, library {want:e}");
                    }
                    if want.abs() > 1e-6 {
                        let ulps = ((got as f32).to_bits() as i64 - (want as f32).to_bits() as i64).abs();
                        assert!(ulps <= 1, "x = {x:e}: {got:e}, library {want:e}");
                        differ += (ulps != 0) as u32;
                    }
                }
            }
            assert!(differ < 100, "{differ} results differ from the library's by an f32 ulp");
            assert_eq!(sin_cos_ref(-0.0).0.to_bits(), (-0.0f64).to_bits());
            assert_eq!(half_sin_cos1_scaled::<true, false>(-0.0).0.to_bits(), (-0.0f64).to_bits());
            assert_eq!(half_sin_cos1_scaled::<false, false>(-0.0).0.to_bits(), (-0.0f64).to_bits());
        }
    }
}

/// Full-precision f64 sine and cosine for the f64 `from_euler` (its three half angles: two
/// lanes and one): within 0.69 ulp of the correctly rounded result for
/// |x| ≤ [`LIMIT`](trig64::LIMIT), without a library call. x = k·π/2 + r, |r| ≤ π/4, with π/2
/// in four parts (three of at most 33 significant bits, so k times each is exact for
/// |k| < 2^20, and a 53-bit tail): r comes with a correction lo, together good to about 2^-135
/// absolute, enough for the arguments nearest a multiple of π/2. Then sin and cos of r − lo by
/// the classic degree-13 and degree-14 minimax kernels (published fdlibm coefficients,
/// polynomial error below 2^-57), with the leading term and the rounding of r² compensated,
/// and the quadrant (k mod 4) by a lane swap and two sign flips, selected with masks, no
/// branches. Two arguments per SSE2 register on x86-64, or one argument with its sine and
/// cosine in the two lanes; the scalar reference does the same operations in the same order,
/// so every form gives the same bits. A separate block from `trig` (the f32 kernels' reduction
/// by π and 7e-14 polynomials stay as they are). The single-angle constructors
/// (`from_axis_angle`, `from_rotation_x/y/z`, …) keep the library's `sin_cos`: one argument
/// per call measured no faster than glibc's (criterion 0.99–1.23× of it; f64
/// `from_axis_angle` with sine and cosine in the two lanes 13.6 ns against glibc's 12.5, the
/// scalar form 13.3, same process, best of 30) and glibc's is the more accurate (0.52 ulp).
pub(crate) mod trig64 {
    /// Beyond this |x| (and for NaN or ±∞) callers use the library's sine and cosine: below
    /// it |k| < 2^20, where the reduction's products are exact.
    pub(crate) const LIMIT: f64 = 1.0e6;
    /// 2/π.
    const FRAC_2_PI: f64 = core::f64::consts::FRAC_2_PI;
    /// 1.5·2^52: x·2/π + MAGIC rounds to an integer k (ties to even) held in the low
    /// mantissa bits (the low two bits of the pattern are k mod 4), for |x·2/π| < 2^51.
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    /// π/2 = P1 + P2 + P3 + P3T to about 7e-49: P1, P2, P3 are the leading 33 bits of what is
    /// left at each step (31, 32 and 28 significant bits), P3T the rounded rest (published
    /// fdlibm constants, checked with 400-bit arithmetic).
    const P1: f64 = 1.570_796_326_734_125_6;
    const P2: f64 = 6.077_100_506_303_966e-11;
    const P3: f64 = 2.022_266_248_711_166_5e-21;
    const P3T: f64 = 8.478_427_660_368_9e-32;
    /// sin r = r + r³·S(r²) on |r| ≤ π/4, S lowest degree first (fdlibm's `__kernel_sin`
    /// coefficients; relative error of the polynomial 3.9e-18 ≈ 2^-57.9, measured with
    /// 200-bit arithmetic).
    const SIN: [f64; 6] = [
        -1.666_666_666_666_663_2e-1,
        8.333_333_333_322_49e-3,
        -1.984_126_982_985_795e-4,
        2.755_731_370_707_006_8e-6,
        -2.505_076_025_340_686_3e-8,
        1.589_690_995_211_55e-10,
    ];
    /// cos r = 1 − r²/2 + r⁴·C(r²) on |r| ≤ π/4 (fdlibm's `__kernel_cos` coefficients;
    /// relative error 1.4e-18 ≈ 2^-59.3).
    const COS: [f64; 6] = [
        4.166_666_666_666_66e-2,
        -1.388_888_888_887_411e-3,
        2.480_158_728_947_673e-5,
        -2.755_731_435_139_066_3e-7,
        2.087_572_321_298_175e-9,
        -1.135_964_755_778_819_5e-11,
    ];

    /// The arithmetic the reference and the SSE2 forms share: one generic body for both is
    /// one operation order, hence the same bits.
    trait Ops: Copy {
        fn splat(c: f64) -> Self;
        fn add(self, b: Self) -> Self;
        fn sub(self, b: Self) -> Self;
        fn mul(self, b: Self) -> Self;
    }

    impl Ops for f64 {
        #[inline(always)]
        fn splat(c: f64) -> Self {
            c
        }
        #[inline(always)]
        fn add(self, b: Self) -> Self {
            self + b
        }
        #[inline(always)]
        fn sub(self, b: Self) -> Self {
            self - b
        }
        #[inline(always)]
        fn mul(self, b: Self) -> Self {
            self * b
        }
    }

    #[cfg(target_arch = "x86_64")]
    impl Ops for core::arch::x86_64::__m128d {
        #[inline(always)]
        fn splat(c: f64) -> Self {
            // SAFETY: SSE2 is x86-64 baseline; register-only intrinsic.
            unsafe { core::arch::x86_64::_mm_set1_pd(c) }
        }
        #[inline(always)]
        fn add(self, b: Self) -> Self {
            // SAFETY: as above.
            unsafe { core::arch::x86_64::_mm_add_pd(self, b) }
        }
        #[inline(always)]
        fn sub(self, b: Self) -> Self {
            // SAFETY: as above.
            unsafe { core::arch::x86_64::_mm_sub_pd(self, b) }
        }
        #[inline(always)]
        fn mul(self, b: Self) -> Self {
            // SAFETY: as above.
            unsafe { core::arch::x86_64::_mm_mul_pd(self, b) }
        }
    }

    /// x = k·π/2 + (r − lo): returns (t, r, lo) with t = k + MAGIC (k mod 4 in its low
    /// bits). x − k·P1 is exact (Sterbenz, |k| < 2^20), so are k·P2 and k·P3. Their sum bc
    /// and its error ebc (exact: |k·P2| ≥ |k·P3|) depend on k only, off the critical path;
    /// a − bc is an error-free two-sum (r, e1); the errors and the tail k·P3T are gathered in
    /// `lo` (|lo| < 2^-53, so the kernels need no renormalised pair: the terms they drop are
    /// of order lo², and at the argument nearest a multiple of π/2 below LIMIT, x = 29·π/2
    /// rounded, |r| = 6.2e-19, the rounding of `lo` is 2e-23 of r). Written as subtractions
    /// so that x = −0 keeps r = −0 (every partial is +0 there).
    #[inline(always)]
    fn reduce<V: Ops>(x: V) -> (V, V, V) {
        let magic = V::splat(MAGIC);
        let t = x.mul(V::splat(FRAC_2_PI)).add(magic);
        let k = t.sub(magic);
        let a = x.sub(k.mul(V::splat(P1)));
        let (b, c) = (k.mul(V::splat(P2)), k.mul(V::splat(P3)));
        let bc = b.add(c);
        let ebc = b.sub(bc).add(c);
        // r + e1 = a − bc exactly (Knuth's two-sum: no condition on the magnitudes, which go
        // either way when x is near a multiple of π/2).
        let r = a.sub(bc);
        let d = r.sub(a);
        let e1 = a.sub(r.sub(d)).sub(bc.add(d));
        // r + e1 − ebc − k·P3T = x − k·π/2 (to 2^-157·|k|).
        let lo = k.mul(V::splat(P3T)).add(ebc).sub(e1);
        (t, r, lo)
    }

    /// c[1] + c[2]·z + … + c[5]·z⁴ by Estrin's scheme (two independent pairs, then z² and
    /// z⁴: a shorter chain than Horner's); `z2` is z·z, which the callers have anyway. c[0]
    /// is left to [`finish`].
    #[inline(always)]
    fn poly<V: Ops>(z: V, z2: V, c: [V; 6]) -> V {
        let p12 = c[1].add(c[2].mul(z));
        let p34 = c[3].add(c[4].mul(z));
        p12.add(z2.mul(p34)).add(z2.mul(z2).mul(c[5]))
    }

    /// The pieces of sin(r − lo) = A_s + (B_s·S(z) − F_s) and cos(r − lo) = A_c + (B_c·C(z)
    /// − F_c), z = r² rounded, zl = r² − z (exact, Dekker's split of r into 26-bit halves):
    /// A_s = r, B_s = r·z, F_s = lo·w − r·zl·S[0] (lo·cos r to first order, and the rounding
    /// of z in the leading term); A_c = w = 1 − z/2, B_c = z², F_c = (z/2 − (1 − w)) − r·lo +
    /// zl/2 (minus the rounding error of w, exact, lo·sin r and the rounding of z). Returned
    /// as (z, z², [A_s, B_s, F_s], [A_c, B_c, F_c]).
    #[inline(always)]
    fn pieces<V: Ops>(r: V, lo: V) -> (V, V, [V; 3], [V; 3]) {
        let z = r.mul(r);
        let z2 = z.mul(z);
        let half = V::splat(0.5);
        let hz = half.mul(z);
        let one = V::splat(1.0);
        let w = one.sub(hz);
        let rs = r.mul(V::splat(134_217_729.0)); // 2^27 + 1
        let rh = rs.sub(rs.sub(r));
        let rl = r.sub(rh);
        let zl = rh.mul(rh).sub(z).add(rh.add(rh).mul(rl)).add(rl.mul(rl));
        let fs = lo.mul(w).sub(r.mul(zl).mul(V::splat(SIN[0])));
        let fc = hz.sub(one.sub(w)).sub(r.mul(lo)).add(half.mul(zl));
        (z, z2, [r, r.mul(z), fs], [w, z2, fc])
    }

    /// A + (B·c0 + ((B·z)·P − F)), P from [`poly`]: the leading term B·c0 on its own, so
    /// the rounding errors of the polynomial's sums fall on terms below a tenth of it.
    #[inline(always)]
    fn finish<V: Ops>(abf: [V; 3], z: V, c0: V, p: V) -> V {
        let [a, b, f] = abf;
        a.add(b.mul(c0).add(b.mul(z).mul(p).sub(f)))
    }

    const SIGN: u64 = 1 << 63;

    /// The scalar reference: (sin x, cos x) for |x| ≤ [`LIMIT`]. With q = k mod 4, sin x is
    /// (sin r, cos r, −sin r, −cos r) and cos x is (cos r, −sin r, −cos r, sin r): odd k
    /// swaps, bit 1 of q negates the sine, bit 1 of q + 1 the cosine. sin r takes the sign of
    /// r (so sin −0 = −0; elsewhere it has it already).
    #[cfg_attr(target_arch = "x86_64", allow(dead_code))]
    #[inline(always)]
    pub(crate) fn sin_cos_ref(x: f64) -> (f64, f64) {
        let (t, r, lo) = reduce(x);
        let (z, z2, ps, pc) = pieces(r, lo);
        let s = finish(ps, z, SIN[0], poly(z, z2, SIN));
        let c = finish(pc, z, COS[0], poly(z, z2, COS));
        let s = f64::from_bits(s.to_bits() | (r.to_bits() & SIGN));
        let q = t.to_bits();
        let odd = (q & 1).wrapping_neg();
        let (s, c) = (s.to_bits(), c.to_bits());
        let (sx, cx) = ((c & odd) | (s & !odd), (s & odd) | (c & !odd));
        (f64::from_bits(sx ^ ((q << 62) & SIGN)), f64::from_bits(cx ^ ((q.wrapping_add(1) << 62) & SIGN)))
    }

    /// (sin, cos) of two arguments at once, each |x| ≤ [`LIMIT`]: the reference's operations
    /// lane for lane.
    #[inline(always)]
    pub(crate) fn sin_cos2(x: [f64; 2]) -> ([f64; 2], [f64; 2]) {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: SSE2 is x86-64 baseline; the intrinsics only touch registers, the load reads
        // the 16 bytes of `x` and the two stores write the 16 bytes of `s` and of `c`.
        unsafe {
            use core::arch::x86_64::*;
            let (t, r, lo) = reduce(_mm_loadu_pd(x.as_ptr()));
            let (z, z2, ps, pc) = pieces(r, lo);
            let sv = finish(ps, z, _mm_set1_pd(SIN[0]), poly(z, z2, SIN.map(|c| _mm_set1_pd(c))));
            let cv = finish(pc, z, _mm_set1_pd(COS[0]), poly(z, z2, COS.map(|c| _mm_set1_pd(c))));
            let sign = _mm_set1_pd(-0.0);
            let sv = _mm_or_pd(sv, _mm_and_pd(r, sign));
            let q = _mm_castpd_si128(t);
            let odd =
                _mm_castsi128_pd(_mm_sub_epi64(_mm_setzero_si128(), _mm_and_si128(q, _mm_set1_epi64x(1))));
            let sx = _mm_or_pd(_mm_and_pd(odd, cv), _mm_andnot_pd(odd, sv));
            let cx = _mm_or_pd(_mm_and_pd(odd, sv), _mm_andnot_pd(odd, cv));
            let fs = _mm_and_pd(_mm_castsi128_pd(_mm_slli_epi64::<62>(q)), sign);
            let q1 = _mm_add_epi64(q, _mm_set1_epi64x(1));
            let fc = _mm_and_pd(_mm_castsi128_pd(_mm_slli_epi64::<62>(q1)), sign);
            let (mut s, mut c) = ([0.0; 2], [0.0; 2]);
            _mm_storeu_pd(s.as_mut_ptr(), _mm_xor_pd(sx, fs));
            _mm_storeu_pd(c.as_mut_ptr(), _mm_xor_pd(cx, fc));
            (s, c)
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let (a, b) = (sin_cos_ref(x[0]), sin_cos_ref(x[1]));
            ([a.0, b.0], [a.1, b.1])
        }
    }

    /// (sin x, cos x) of one argument, |x| ≤ [`LIMIT`]: the same bits as the reference.
    #[inline(always)]
    pub(crate) fn sin_cos1(x: f64) -> (f64, f64) {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: SSE2 is x86-64 baseline; the intrinsics only touch registers and the store
        // writes the 16 bytes of `out` (unaligned).
        unsafe {
            use core::arch::x86_64::*;
            let mut out = [0.0; 2];
            _mm_storeu_pd(out.as_mut_ptr(), sin_cos1_pd(x));
            (out[0], out[1])
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            sin_cos_ref(x)
        }
    }

    /// (sin x, cos x) in the two lanes of one register: the reduction with x in both lanes,
    /// then (A_s, A_c) + ((B_s, B_c)·(S, C) − (F_s, F_c)) as one evaluation on coefficient
    /// pairs, then the quadrant as a conditional lane swap and one sign per lane. The
    /// reference's operations lane for lane.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(crate) fn sin_cos1_pd(x: f64) -> core::arch::x86_64::__m128d {
        // SAFETY: SSE2 is x86-64 baseline; these intrinsics only touch registers.
        unsafe {
            use core::arch::x86_64::*;
            let (t, r, lo) = reduce(_mm_set1_pd(x));
            let (z, z2, ps, pc) = pieces(r, lo);
            let abf =
                [_mm_unpacklo_pd(ps[0], pc[0]), _mm_unpacklo_pd(ps[1], pc[1]), _mm_unpacklo_pd(ps[2], pc[2])];
            let pairs = [
                _mm_set_pd(COS[0], SIN[0]),
                _mm_set_pd(COS[1], SIN[1]),
                _mm_set_pd(COS[2], SIN[2]),
                _mm_set_pd(COS[3], SIN[3]),
                _mm_set_pd(COS[4], SIN[4]),
                _mm_set_pd(COS[5], SIN[5]),
            ];
            let v = finish(abf, z, pairs[0], poly(z, z2, pairs));
            // The sine (lane 0) takes the sign of r.
            let v = _mm_or_pd(v, _mm_and_pd(r, _mm_set_pd(0.0, -0.0)));
            // t is the same in both lanes: odd k swaps them; (q, q + 1) bit 1 gives the signs.
            let q = _mm_castpd_si128(t);
            let odd =
                _mm_castsi128_pd(_mm_sub_epi64(_mm_setzero_si128(), _mm_and_si128(q, _mm_set1_epi64x(1))));
            let v = _mm_or_pd(_mm_and_pd(odd, _mm_shuffle_pd::<1>(v, v)), _mm_andnot_pd(odd, v));
            let q = _mm_add_epi64(q, _mm_set_epi64x(1, 0));
            let flip = _mm_and_pd(_mm_castsi128_pd(_mm_slli_epi64::<62>(q)), _mm_set1_pd(-0.0));
            _mm_xor_pd(v, flip)
        }
    }

    /// (sin x, cos x) for any x: the kernel for |x| ≤ [`LIMIT`], the library beyond it and
    /// for NaN and ±∞ (false in the test).
    #[inline(always)]
    pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
        if Real::abs(x) <= LIMIT {
            sin_cos1(x)
        } else {
            sin_cos_library(x)
        }
    }

    /// The library's (sin x, cos x), out of line: the rare arguments beyond [`LIMIT`].
    #[cold]
    #[inline(never)]
    pub(crate) fn sin_cos_library(x: f64) -> (f64, f64) {
        Real::sin_cos(x)
    }

    use crate::Real;

    #[cfg(test)]
    mod tests {
        use super::*;
        use crate::test_util::{sin_cos_dd, ulp_error, xorshift};

        /// An f64 mapped to an integer that counts ulps monotonically across zero (±0 both 0).
        fn ordinal(v: f64) -> i64 {
            let b = v.to_bits() as i64;
            if b < 0 {
                -(b & i64::MAX)
            } else {
                b
            }
        }

        /// Distance in ulps between two results (NaN only matches NaN).
        fn ulps(a: f64, b: f64) -> u64 {
            if a.is_nan() || b.is_nan() {
                return if a.is_nan() && b.is_nan() { 0 } else { u64::MAX };
            }
            ordinal(a).abs_diff(ordinal(b))
        }

        /// The doubles nearest to k·π/2 for every k up to LIMIT·2/π (and two ulps either
        /// side), where the reduced argument is smallest and every bit of the reduction
        /// counts; the same near the odd multiples of π/4, where k switches; and the signed
        /// zeros, tiny and subnormal arguments, where sin x = x.
        fn adversarial() -> Vec<f64> {
            let mut v = vec![0.0, -0.0, 5e-324, -5e-324, 2.2e-308, -1e-300, 1e-20, -1.5e-8, 1e-8, 3e-5];
            let kmax = (LIMIT * FRAC_2_PI) as i64;
            for k in 1..=kmax {
                let kf = k as f64;
                // k·P1 and k·P2 are exact: the sum is within an ulp of k·π/2.
                let near = kf * P1 + (kf * P2 + kf * P3);
                let quarter = (kf + 0.5) * P1 + (kf + 0.5) * P2;
                for x in [near, quarter] {
                    for d in -2i64..=2 {
                        let y = f64::from_bits((x.to_bits() as i64 + d) as u64);
                        if y <= LIMIT {
                            v.push(y);
                            v.push(-y);
                        }
                    }
                }
            }
            v
        }

        /// Uniform arguments in ±1e5 (half of them), ±4, ±1e-3 and ±LIMIT.
        fn random(seed: u64, n: usize) -> Vec<f64> {
            let mut st = seed;
            (0..n)
                .map(|i| {
                    let u = (xorshift(&mut st) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                    u * [1e5, 4.0, 1e5, 1e-3, 1e5, LIMIT][i % 6]
                })
                .collect()
        }

        /// The SSE2 forms equal the scalar reference bit for bit on random and adversarial
        /// arguments.
        #[test]
        fn simd_forms_match_reference_bitwise() {
            let mut a = random(0x9e37_79b9_7f4a_7c15, 400_000);
            a.extend(adversarial().iter().step_by(7));
            for p in a.chunks_exact(2) {
                let (s, c) = sin_cos2([p[0], p[1]]);
                for j in 0..2 {
                    let want = sin_cos_ref(p[j]);
                    let want = (want.0.to_bits(), want.1.to_bits());
                    assert_eq!((s[j].to_bits(), c[j].to_bits()), want, "x = {:e}", p[j]);
                    let (s1, c1) = sin_cos1(p[j]);
                    assert_eq!((s1.to_bits(), c1.to_bits()), want, "x = {:e}", p[j]);
                }
            }
        }

        /// Against glibc's sine and cosine (`std`, within about 0.55 ulp of the exact value):
        /// at most 1 ulp apart over 10M random arguments in ±1e5 (1M in debug builds) and
        /// all the adversarial ones, and apart for 1.5% of the random results (2.3% of the
        /// adversarial ones, half of them near odd multiples of π/4); sin ±0 = ±0, sin x = x
        /// for tiny and subnormal x, cos = 1 there.
        #[test]
        fn sin_cos_within_an_ulp_of_library() {
            let n = if cfg!(debug_assertions) { 1_000_000 } else { 10_000_000 };
            // [max ulps, results that differ, results].
            fn check(x: f64, stats: &mut [u64; 3]) {
                let (s, c) = sin_cos1(x);
                let (ds, dc) = (ulps(s, x.sin()), ulps(c, x.cos()));
                assert!(
                    ds <= 1 && dc <= 1,
                    "x = {x:e}: ({s:e}, {c:e}), library ({:e}, {:e})",
                    x.sin(),
                    x.cos()
                );
                stats[0] = stats[0].max(ds).max(dc);
                stats[1] += (ds != 0) as u64 + (dc != 0) as u64;
                stats[2] += 2;
            }
            let mut st = 0x2545_f491_4f6c_dd1du64;
            let (mut rand, mut adv) = ([0u64; 3], [0u64; 3]);
            for _ in 0..n {
                check(((xorshift(&mut st) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * 1e5, &mut rand);
            }
            for x in adversarial().into_iter().step_by(if cfg!(debug_assertions) { 10 } else { 1 }) {
                check(x, &mut adv);
            }
            std::println!("random [max ulp, differ, results]: {rand:?}; adversarial: {adv:?}");
            // Measured: 1.52% of the random results and 2.3% of the adversarial ones.
            assert!(rand[1] * 60 < rand[2], "{} of {} results differ from the library's", rand[1], rand[2]);
            assert!(adv[1] * 40 < adv[2], "{} of {} results differ from the library's", adv[1], adv[2]);
            for x in [0.0f64, -0.0, 5e-324, -5e-324, 1e-300, -1e-9] {
                let (s, c) = sin_cos1(x);
                assert_eq!((s.to_bits(), c), (x.to_bits(), 1.0), "x = {x:e}");
            }
        }

        /// Against a double-double reference (about 2^-104 relative; `test_util`): the
        /// kernel's error is at most 0.7 ulp (measured 0.684, for the sine kernel near
        /// |r| = π/4, where the leading term's roundings are largest), over 1M random arguments
        /// in ±1e5 (200k in debug builds) and the adversarial ones; glibc's is measured
        /// alongside (0.515) for the record. About 2.1% of the kernel's results are not the
        /// correctly rounded ones (glibc: 0.1%).
        #[test]
        fn sin_cos_within_07_ulp_of_exact() {
            let n = if cfg!(debug_assertions) { 200_000 } else { 1_000_000 };
            let mut st = 0x6c07_8965_4f2a_11d3u64;
            let mut xs: Vec<f64> = (0..n)
                .map(|_| ((xorshift(&mut st) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * 1e5)
                .collect();
            xs.extend(adversarial().iter().step_by(if cfg!(debug_assertions) { 50 } else { 5 }));
            let (mut mine, mut lib, mut not_cr) = (0.0f64, 0.0f64, 0usize);
            for &x in &xs {
                let (s, c) = sin_cos1(x);
                let (es, ec) = sin_cos_dd(x);
                for (v, l, e) in [(s, x.sin(), es), (c, x.cos(), ec)] {
                    let err = ulp_error(v, e);
                    assert!(err <= 0.7, "x = {x:e}: {v:e} is {err} ulp from {:e} + {:e}", e.0, e.1);
                    mine = mine.max(err);
                    lib = lib.max(ulp_error(l, e));
                    not_cr += (err > 0.5) as usize;
                }
            }
            std::println!(
                "max error {mine} ulp (glibc {lib}); {not_cr} of {} not correctly rounded",
                2 * xs.len()
            );
            assert!(not_cr * 40 < 2 * xs.len(), "{not_cr} of {} not correctly rounded", 2 * xs.len());
        }

        /// NaN, ±∞ and arguments beyond LIMIT take the library's values.
        #[test]
        fn outside_the_range_is_the_library() {
            for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1.000_000_1e6, -3e9, 1e300] {
                let (s, c) = sin_cos(x);
                let (ws, wc) = Real::sin_cos(x);
                assert_eq!((ulps(s, ws), ulps(c, wc)), (0, 0), "x = {x:e}");
            }
            assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
        }
    }
}

/// Quaternion → rotation matrix for the single operation (`Quaternion::to_mat3`). A separate
/// block, like `trig`.
pub(crate) mod mat3 {
    /// The nine entries of the f32 matrix in memory order (column-major) by the reference
    /// formula of `matrix.rs`, same operations, same bits: with q2 = q + q, xx = x·2x, …,
    /// xy = x·2y, …, wz = w·2z, the diagonal (1 − a) − b and the rest sums of two products.
    ///
    /// In SSE: entries 0–3 and 4–7 are each (C + P) + Q, where C = (1, −0, −0, −0) and P, Q are
    /// products of one shuffle of q and one of q2, signs applied by xor (−0 + p = p exactly,
    /// and the two terms of an off-diagonal sum may go either way); entry 8, (1 − xx) − yy,
    /// reuses lane 0 of the 4–7 sum and of P for 0–3. 7 shuffles, 4 multiplications, 5
    /// additions and 4 sign flips, against ~50 instructions of the compiler's vectorisation
    /// of the scalar formula.
    #[inline(always)]
    pub(crate) fn to_mat3_f32(q: [f32; 4]) -> [f32; 9] {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: SSE is x86-64 baseline; the load reads the 16 bytes of `q`, the stores write
        // out[0..4], out[4..8] and out[8] (unaligned).
        unsafe {
            use core::arch::x86_64::*;
            // _MM_SHUFFLE(d, c, b, a) picks lanes (a, b, c, d).
            const fn sh(a: i32, b: i32, c: i32, d: i32) -> i32 {
                a | (b << 2) | (c << 4) | (d << 6)
            }
            const X: i32 = 0;
            const Y: i32 = 1;
            const Z: i32 = 2;
            const W: i32 = 3;
            let v = _mm_loadu_ps(q.as_ptr());
            let v2 = _mm_add_ps(v, v);
            let c = _mm_set_ps(-0.0, -0.0, -0.0, 1.0);
            // Lanes (f·2g) with their signs: P0 = (−yy, xy, xz, xy), Q0 = (−zz, wz, −wy, −wz),
            // P1 = (−xx, yz, xz, yz), Q1 = (−zz, wx, wy, −wx).
            let neg0 = _mm_set_ps(0.0, 0.0, 0.0, -0.0);
            let fq = _mm_shuffle_ps::<{ sh(Z, W, W, W) }>(v, v);
            let p0 = _mm_mul_ps(
                _mm_shuffle_ps::<{ sh(Y, X, X, X) }>(v, v),
                _mm_shuffle_ps::<{ sh(Y, Y, Z, Y) }>(v2, v2),
            );
            let p0 = _mm_xor_ps(p0, neg0);
            let q0 = _mm_mul_ps(fq, _mm_shuffle_ps::<{ sh(Z, Z, Y, Z) }>(v2, v2));
            let q0 = _mm_xor_ps(q0, _mm_set_ps(-0.0, -0.0, 0.0, -0.0));
            let p1 = _mm_mul_ps(
                _mm_shuffle_ps::<{ sh(X, Y, X, Y) }>(v, v),
                _mm_shuffle_ps::<{ sh(X, Z, Z, Z) }>(v2, v2),
            );
            let p1 = _mm_xor_ps(p1, neg0);
            let q1 = _mm_mul_ps(fq, _mm_shuffle_ps::<{ sh(Z, X, Y, X) }>(v2, v2));
            let q1 = _mm_xor_ps(q1, _mm_set_ps(-0.0, 0.0, 0.0, -0.0));
            let a1 = _mm_add_ps(c, p1);
            let mut out = [0.0f32; 9];
            _mm_storeu_ps(out.as_mut_ptr(), _mm_add_ps(_mm_add_ps(c, p0), q0));
            _mm_storeu_ps(out.as_mut_ptr().add(4), _mm_add_ps(a1, q1));
            _mm_store_ss(out.as_mut_ptr().add(8), _mm_add_ss(a1, p0));
            out
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            to_mat3_ref(q)
        }
    }

    /// The reference formula on arrays, products as x·y2 (the f64 `to_mat3` forms x2·y: the
    /// same bits unless a doubled component overflows).
    #[cfg_attr(target_arch = "x86_64", allow(dead_code))]
    #[inline(always)]
    pub(crate) fn to_mat3_ref<T: crate::Real>(q: [T; 4]) -> [T; 9] {
        let [x, y, z, w] = q;
        let (x2, y2, z2) = (x + x, y + y, z + z);
        let (xx, yy, zz) = (x * x2, y * y2, z * z2);
        let (xy, xz, yz) = (x * y2, x * z2, y * z2);
        let (wx, wy, wz) = (w * x2, w * y2, w * z2);
        let one = T::ONE;
        [one - yy - zz, xy + wz, xz - wy, xy - wz, one - xx - zz, yz + wx, xz + wy, yz - wx, one - xx - yy]
    }

    #[cfg(test)]
    mod tests {
        /// The SSE kernel equals the reference bit for bit: unit and non-unit quaternions,
        /// signed zeros, tiny, subnormal and large components (not so large that 2x
        /// overflows, where the two products' orders could differ), NaN and ±∞.
        #[test]
        fn to_mat3_f32_matches_reference_bitwise() {
            let specials = [0.0f32, -0.0, 1.0, -1.0, 0.5, 1e-40, -1e-20, 3e18, f32::INFINITY, f32::NAN];
            let mut state = 0x6a09_e667_f3bc_c908u64;
            let mut next = || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                state
            };
            for i in 0..300_000 {
                let mut u = || ((next() >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0;
                let mut q = [u(), u(), u(), u()];
                if i % 3 == 0 {
                    let n = q.iter().map(|x| x * x).sum::<f32>().sqrt();
                    q = q.map(|x| x / n);
                }
                if i % 17 == 0 {
                    let k = next() as usize;
                    q[k % 4] = specials[(k >> 8) % specials.len()];
                }
                let (got, want) = (super::to_mat3_f32(q), super::to_mat3_ref(q));
                for k in 0..9 {
                    let same = got[k].to_bits() == want[k].to_bits() || (got[k].is_nan() && want[k].is_nan());
                    assert!(same, "{q:?}: entry {k}: {got:?}, reference {want:?}");
                }
            }
        }
    }
}

/// nlerp for f64 (`Quaternion::nlerp`) without a branch on the hemisphere: random pairs flip
/// half the time, and the scalar form's branch then mispredicts. A separate block, like `trig`.
pub(crate) mod nlerp64 {
    /// ‖l‖² in (1e-290, 1e290): one unsigned compare of the bits (negative and NaN patterns
    /// are above 1e290's).
    #[inline(always)]
    fn in_range(n: f64) -> bool {
        let (lo, hi) = ((1e-290f64).to_bits() + 1, (1e290f64).to_bits());
        n.to_bits().wrapping_sub(lo) < hi - lo
    }

    /// The reference: d = (x x' + z z') + (y y' + w w'); `b` negated when d's sign bit is set
    /// (negative, or the −0 tie, where both ways are equally short); l = a + (b − a)·t;
    /// n = (l_x² + l_z²) + (l_y² + l_w²); l·(1/√n) in range, the rescaling `normalize`
    /// otherwise (zero, tiny, huge or NaN norms).
    #[cfg_attr(target_arch = "x86_64", allow(dead_code))]
    #[inline(always)]
    pub(crate) fn nlerp_f64_ref(a: [f64; 4], b: [f64; 4], t: f64) -> [f64; 4] {
        let d = (a[0] * b[0] + a[2] * b[2]) + (a[1] * b[1] + a[3] * b[3]);
        let b = if d.is_sign_negative() { b.map(|v| -v) } else { b };
        let l: [f64; 4] = core::array::from_fn(|k| a[k] + (b[k] - a[k]) * t);
        let n = (l[0] * l[0] + l[2] * l[2]) + (l[1] * l[1] + l[3] * l[3]);
        if in_range(n) {
            let inv = 1.0 / crate::Real::sqrt(n);
            l.map(|v| v * inv)
        } else {
            crate::Quaternion::from_array(l).normalize_rescaled().to_array()
        }
    }

    /// The SSE2 form of [`nlerp_f64_ref`] (lo = (x, y), hi = (z, w)), the same operations lane
    /// for lane, the flip as d's sign bit xored into `b`.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(crate) fn nlerp_f64(a: [f64; 4], b: [f64; 4], t: f64) -> [f64; 4] {
        // SAFETY: SSE2 is x86-64 baseline; the loads read the 32 bytes of `a` and `b`, the
        // stores write the 32 bytes of `out` (all unaligned); the rest touches registers only.
        unsafe {
            use core::arch::x86_64::*;
            let (alo, ahi) = (_mm_loadu_pd(a.as_ptr()), _mm_loadu_pd(a.as_ptr().add(2)));
            let (blo, bhi) = (_mm_loadu_pd(b.as_ptr()), _mm_loadu_pd(b.as_ptr().add(2)));
            // (x x' + z z', y y' + w w'), then the two halves added (in both lanes).
            let p = _mm_add_pd(_mm_mul_pd(alo, blo), _mm_mul_pd(ahi, bhi));
            let d = _mm_add_pd(p, _mm_shuffle_pd::<0b01>(p, p));
            let flip = _mm_and_pd(d, _mm_set1_pd(-0.0));
            let vt = _mm_set1_pd(t);
            let llo = _mm_add_pd(alo, _mm_mul_pd(_mm_sub_pd(_mm_xor_pd(blo, flip), alo), vt));
            let lhi = _mm_add_pd(ahi, _mm_mul_pd(_mm_sub_pd(_mm_xor_pd(bhi, flip), ahi), vt));
            let s = _mm_add_pd(_mm_mul_pd(llo, llo), _mm_mul_pd(lhi, lhi));
            let n = _mm_add_sd(s, _mm_unpackhi_pd(s, s));
            let mut out = [0.0f64; 4];
            if in_range(_mm_cvtsd_f64(n)) {
                let inv = _mm_div_sd(_mm_set_sd(1.0), _mm_sqrt_sd(n, n));
                let inv = _mm_unpacklo_pd(inv, inv);
                _mm_storeu_pd(out.as_mut_ptr(), _mm_mul_pd(llo, inv));
                _mm_storeu_pd(out.as_mut_ptr().add(2), _mm_mul_pd(lhi, inv));
            } else {
                _mm_storeu_pd(out.as_mut_ptr(), llo);
                _mm_storeu_pd(out.as_mut_ptr().add(2), lhi);
                out = crate::Quaternion::from_array(out).normalize_rescaled().to_array();
            }
            out
        }
    }

    /// Off x86-64: the reference.
    #[cfg(not(target_arch = "x86_64"))]
    #[inline(always)]
    pub(crate) fn nlerp_f64(a: [f64; 4], b: [f64; 4], t: f64) -> [f64; 4] {
        nlerp_f64_ref(a, b, t)
    }

    #[cfg(test)]
    mod tests {
        /// The SSE2 kernel equals the reference bit for bit: flipped and unflipped pairs, ±0
        /// dot products, tiny and huge norms (the cold path), NaN.
        #[test]
        fn nlerp_f64_matches_reference_bitwise() {
            let mut state = 0x1234_5678_9abc_def1u64;
            let mut next = || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                state
            };
            let (mut flipped, mut cold) = (0, 0);
            for i in 0..200_000 {
                let mut unit = || ((next() >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0;
                let scale = match i % 10 {
                    0 => 1e-160,
                    1 => 3e150,
                    _ => 1.0,
                };
                let mut a = [unit(), unit(), unit(), unit()].map(|x| x * scale);
                let mut b = [unit(), unit(), unit(), unit()].map(|x| x * scale);
                if i % 997 == 0 {
                    a[1] = f64::NAN;
                }
                if i % 499 == 0 {
                    a = [0.5; 4];
                    b = [if i % 2 == 0 { -0.0 } else { 0.0 }; 4];
                }
                let t = unit() * 0.75 + 0.5;
                let (got, want) = (super::nlerp_f64(a, b, t), super::nlerp_f64_ref(a, b, t));
                let same = (0..4)
                    .all(|k| got[k].to_bits() == want[k].to_bits() || (got[k].is_nan() && want[k].is_nan()));
                assert!(same, "nlerp({a:?}, {b:?}, {t}): {got:?}, reference {want:?}");
                let d = (a[0] * b[0] + a[2] * b[2]) + (a[1] * b[1] + a[3] * b[3]);
                flipped += d.is_sign_negative() as u32;
                let e = if d.is_sign_negative() { b.map(|v| -v) } else { b };
                let l: [f64; 4] = core::array::from_fn(|k| a[k] + (e[k] - a[k]) * t);
                cold += !super::in_range(l.iter().map(|v| v * v).sum()) as u32;
            }
            assert!(flipped > 50_000 && cold > 20_000, "flipped {flipped}, cold {cold}: paths not exercised");
        }
    }
}
