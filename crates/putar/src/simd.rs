//! Single-operation SIMD kernels: one quaternion at a time in one register, for the operators
//! themselves (the slice kernels live in `batch/`). Every kernel reproduces the scalar formula
//! operation for operation, so results are bit-identical to the reference.
#![allow(unsafe_code)]

/// Per-precision single-operation kernels behind [`crate::Real`]'s hidden hooks.
pub(crate) trait SingleOps: Sized {
    fn hamilton_product(a: [Self; 4], b: [Self; 4]) -> [Self; 4];
}

impl SingleOps for f64 {
    #[inline(always)]
    fn hamilton_product(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        crate::quat::hamilton_product_scalar(a, b)
    }
}

#[cfg(not(target_arch = "x86_64"))]
impl SingleOps for f32 {
    #[inline(always)]
    fn hamilton_product(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        crate::quat::hamilton_product_scalar(a, b)
    }
}

#[cfg(target_arch = "x86_64")]
impl SingleOps for f32 {
    /// r = aw·b + ax·(bw, −bz, by, −bx) + ay·(bz, bw, −bx, −by) + az·(−by, bx, bw, −bz), summed
    /// left to right exactly as the scalar formula does (x·(−y) = −(x·y) in IEEE arithmetic).
    #[inline(always)]
    fn hamilton_product(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
        // SAFETY: SSE is part of the x86-64 baseline, so every intrinsic here is available on
        // any CPU this code runs on; `out` is 16 writable bytes and the store is unaligned.
        unsafe {
            use core::arch::x86_64::*;
            let va = _mm_set_ps(a[3], a[2], a[1], a[0]);
            let vb = _mm_set_ps(b[3], b[2], b[1], b[0]);
            let aw = _mm_shuffle_ps::<0xFF>(va, va);
            let ax = _mm_shuffle_ps::<0x00>(va, va);
            let ay = _mm_shuffle_ps::<0x55>(va, va);
            let az = _mm_shuffle_ps::<0xAA>(va, va);
            // Lane order of _MM_SHUFFLE(d, c, b, a): result = (v[a], v[b], v[c], v[d]).
            let b1 = _mm_shuffle_ps::<0b00_01_10_11>(vb, vb); // (bw, bz, by, bx)
            let b2 = _mm_shuffle_ps::<0b01_00_11_10>(vb, vb); // (bz, bw, bx, by)
            let b3 = _mm_shuffle_ps::<0b10_11_00_01>(vb, vb); // (by, bx, bw, bz)
            let sign = |x: f32, y: f32, z: f32, w: f32| _mm_set_ps(w, z, y, x);
            let s1 = sign(0.0, -0.0, 0.0, -0.0);
            let s2 = sign(0.0, 0.0, -0.0, -0.0);
            let s3 = sign(-0.0, 0.0, 0.0, -0.0);
            let t0 = _mm_mul_ps(aw, vb);
            let t1 = _mm_xor_ps(_mm_mul_ps(ax, b1), s1);
            let t2 = _mm_xor_ps(_mm_mul_ps(ay, b2), s2);
            let t3 = _mm_xor_ps(_mm_mul_ps(az, b3), s3);
            let r = _mm_add_ps(_mm_add_ps(_mm_add_ps(t0, t1), t2), t3);
            let mut out = [0.0f32; 4];
            _mm_storeu_ps(out.as_mut_ptr(), r);
            out
        }
    }
}

#[cfg(test)]
mod tests {
    use super::SingleOps;
    use crate::quat::hamilton_product_scalar;

    /// The SIMD product equals the scalar reference bit for bit, specials included.
    #[test]
    fn product_matches_scalar_bitwise() {
        let specials = [0.0f32, -0.0, 1.0, -1.0, 0.5, 1e-40, -3e38, f32::INFINITY, f32::NAN, 7.25e-3];
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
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
            for k in 0..4 {
                let same =
                    simd[k].to_bits() == scalar[k].to_bits() || (simd[k].is_nan() && scalar[k].is_nan());
                assert!(same, "lane {k}: {a:?} * {b:?} gave {simd:?}, scalar {scalar:?}");
            }
        }
    }
}
