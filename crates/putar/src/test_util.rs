//! Helpers shared by the unit tests: one reproducible pseudo-random generator and one bitwise
//! comparison, so each kernel-against-reference test does not carry its own copies.

use crate::real::Real;

/// Advances a xorshift64 state (Marsaglia's 13/7/17 triple) and returns it: cheap,
/// reproducible test inputs from any nonzero seed.
pub(crate) fn xorshift(state: &mut u64) -> u64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    *state
}

/// True when `a` and `b` hold the same bits lane by lane, where any NaN matches any NaN
/// (kernels need not agree on NaN payloads).
pub(crate) fn same_bits<T: Real, const N: usize>(a: [T; N], b: [T; N]) -> bool {
    (0..N).all(|k| a[k].to_bits_u64() == b[k].to_bits_u64() || (a[k].is_nan() && b[k].is_nan()))
}

/// f32 angles at the edges of the f32 sine/cosine paths: the reduction-free range's ends
/// (f32's `PI` is just beyond them), signed zeros and a tiny angle.
pub(crate) const F32_TRIG_EDGES: [f32; 7] = [
    crate::simd::trig::SMALL_ANGLE_F32,
    -crate::simd::trig::SMALL_ANGLE_F32,
    core::f32::consts::PI,
    -core::f32::consts::PI,
    0.0,
    -0.0,
    1e-30,
];
