//! Euler-angle batch kernels: quaternions → angles ([`quats_to_euler`](super::Batch::quats_to_euler))
//! and angles → quaternions ([`euler_to_quats`](super::Batch::euler_to_quats)), both written
//! once over [`Lanes`] with the axis indices of the sequence as constants, so every one of the
//! 12 axis patterns compiles to straight-line register code (no indexing at run time), and
//! with no closures handed to core's generic functions: `array::map` and friends are compiled
//! without the entry point's target features, so AVX2 register methods inside such a closure
//! become out-of-line calls per instruction (the earlier `euler_to_quats` built its factors
//! with `order.map(|k| …)` and ran 10× slower than the scalar loop on AVX2 for that reason).
//!
//! Quaternion → angles follows `euler.rs`'s `decompose` (Bernardes & Viollet) with a vector
//! `atan2` of its own (range reduction to |u| ≤ tan(π/8) and a fitted polynomial): the outer
//! angles' atan2 arguments are formed with the same operations as the scalar code (no fused
//! multiply-adds); the middle angle uses the double-angle form atan2(2√(|ab|²|cd|²),
//! |ab|² − |cd|²) (one square root instead of two); the three atan2 share one division. The
//! results differ from the scalar ones by a few ulp (tests: at most 1 ulp of π seen, 4e-16).
//! Groups where a lane is at or near gimbal lock (16 ulp past the threshold, farther than the
//! two paths' β can differ, so the lock decision is the scalar one), or whose norm is outside
//! the vector range (zero, NaN, infinite, huge or tiny), are computed by the scalar
//! `to_euler`, which is therefore the authority for the lock flag, the third-angle-0
//! convention and NaN handling.
#![allow(unsafe_code)]

use super::lanes::{horner, sin_cos, Lanes, PolyReal};
use super::{scalar, Backend};
use crate::{Axis, EulerSeq, Quaternion, Real, Vector3};

/// Constants of the vector arc tangent per precision.
pub(crate) trait AtanReal: PolyReal {
    /// atan u ≈ u + u·z·P(z), z = u², |u| ≤ tan(π/8); coefficients highest degree first.
    /// Fitted for this crate (Chebyshev fit of (atan √z / √z − 1) / z on [0, tan²(π/8)] in
    /// 50-digit arithmetic): relative error below 1e-17 (f64, degree 10) and 3e-9 (f32,
    /// degree 4) before rounding.
    const ATAN: &'static [Self];
    /// tan(π/8), the split point of the reduction atan t = π/4 + atan((t − 1)/(t + 1)).
    const TAN_PI_8: Self;
    /// π/4, π/2 and π as (rounded value, remainder).
    const PI_4: [Self; 2];
    /// π/2 as (rounded value, remainder).
    const PI_2: [Self; 2];
    /// π as (rounded value, remainder).
    const PI_: [Self; 2];
    /// The range of 2|q|² the vector path takes (others go to the scalar path, which
    /// rescales): narrow enough that the product of the three atan2 denominators (about
    /// (2|q|²)³, down to 1e-8 times that next to the lock band) stays a normal number.
    const VEC_MIN: Self;
    /// Upper end of the vector range (see `VEC_MIN`).
    const VEC_MAX: Self;
}

#[allow(clippy::excessive_precision)]
impl AtanReal for f64 {
    const ATAN: &'static [f64] = &[
        -0.01917688711906226,
        0.03923165829558719,
        -0.0508544973794026,
        0.0585814891280221,
        -0.06664511447381948,
        0.07692183190826087,
        -0.09090904578123903,
        0.11111111015256361,
        -0.14285714284666542,
        0.1999999999999552,
        -0.3333333333333333,
    ];
    const TAN_PI_8: f64 = 0.41421356237309503;
    const PI_4: [f64; 2] = [core::f64::consts::FRAC_PI_4, 3.061616997868383e-17];
    const PI_2: [f64; 2] = [core::f64::consts::FRAC_PI_2, 6.123233995736766e-17];
    const PI_: [f64; 2] = [core::f64::consts::PI, 1.2246467991473532e-16];
    const VEC_MIN: f64 = 1e-80;
    const VEC_MAX: f64 = 1e80;
}

#[allow(clippy::excessive_precision)]
impl AtanReal for f32 {
    const ATAN: &'static [f32] = &[
        -0.06451927870512009,
        0.10743731260299683,
        -0.14263956248760223,
        0.19999539852142334,
        -0.3333333134651184,
    ];
    const TAN_PI_8: f32 = 0.4142135679721832;
    const PI_4: [f32; 2] = [core::f32::consts::FRAC_PI_4, -2.1855695000931213e-08];
    const PI_2: [f32; 2] = [core::f32::consts::FRAC_PI_2, -4.3711390001862426e-08];
    const PI_: [f32; 2] = [core::f32::consts::PI, -8.742278000372485e-08];
    const VEC_MIN: f32 = 1e-6;
    const VEC_MAX: f32 = 1e6;
}

/// P(z), coefficients highest degree first. For the two lengths used (11 for f64, 5 for f32)
/// by Estrin's scheme — pairs, then pairs of pairs with z², z⁴, z⁸ — so the dependency chain
/// is about log₂ of the degree long instead of the degree.
#[inline(always)]
fn poly<L: Lanes>(z: L, c: &[L::S]) -> L {
    // Splats written out, not through a closure: a closure in a #[target_feature] kernel may be
    // compiled out of line without the feature.
    match c.len() {
        11 => {
            let z2 = z * z;
            let z4 = z2 * z2;
            let z8 = z4 * z4;
            // c[10 − j] is the coefficient of z^j.
            let e0 = L::splat(c[9]).mul_add(z, L::splat(c[10]));
            let e1 = L::splat(c[7]).mul_add(z, L::splat(c[8]));
            let e2 = L::splat(c[5]).mul_add(z, L::splat(c[6]));
            let e3 = L::splat(c[3]).mul_add(z, L::splat(c[4]));
            let e4 = L::splat(c[1]).mul_add(z, L::splat(c[2]));
            let f0 = e1.mul_add(z2, e0);
            let f1 = e3.mul_add(z2, e2);
            let f2 = L::splat(c[0]).mul_add(z2, e4);
            let g0 = f1.mul_add(z4, f0);
            f2.mul_add(z8, g0)
        }
        5 => {
            let z2 = z * z;
            let z4 = z2 * z2;
            let e0 = L::splat(c[3]).mul_add(z, L::splat(c[4]));
            let e1 = L::splat(c[1]).mul_add(z, L::splat(c[2]));
            let f0 = e1.mul_add(z2, e0);
            L::splat(c[0]).mul_add(z4, f0)
        }
        _ => horner(z, c),
    }
}

/// The first half of the vector atan2(y, x): the reduction to atan u, |u| ≤ tan(π/8), with
/// u = `num / den`. The division is left to the caller, so several atan2 can share one.
#[derive(Clone, Copy)]
struct Atan2<L> {
    num: L,
    den: L,
    swap: L,
    big: L,
}

/// Reduces atan2(y, x) of finite lanes: t = lo / hi ∈ [0, 1] (|y|, |x| swapped when |y| is
/// larger), and above tan(π/8) u = (t − 1)/(t + 1), both folded into one quotient. `den` is
/// at least max(|x|, |y|), zero only when both are.
#[inline(always)]
fn atan2_reduce<L: Lanes>(y: L, x: L) -> Atan2<L>
where
    L::S: AtanReal,
{
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ax.lt(ay);
    let lo = L::select(swap, ax, ay);
    let hi = L::select(swap, ay, ax);
    let big = (hi * L::splat(L::S::TAN_PI_8)).lt(lo);
    Atan2 { num: L::select(big, lo - hi, lo), den: L::select(big, lo + hi, hi), swap, big }
}

/// The second half: atan2(y, x) in [−π, π] from the reduction and u = num / den, with libm's
/// signs (atan2(±0, x > 0) = ±0, atan2(±0, x < 0) = ±π).
#[inline(always)]
fn atan2_finish<L: Lanes>(r: Atan2<L>, u: L, y: L, x: L) -> L
where
    L::S: AtanReal,
{
    let z = u * u;
    let p = (u * z).mul_add(poly(z, L::S::ATAN), u);
    let [q4h, q4l] = L::S::PI_4;
    let a = L::select(r.big, (p + L::splat(q4l)) + L::splat(q4h), p);
    let [q2h, q2l] = L::S::PI_2;
    let a = L::select(r.swap, (L::splat(q2h) - a) + L::splat(q2l), a);
    let [ph, pl] = L::S::PI_;
    let a = L::select(x.lt(L::splat(L::S::ZERO)), (L::splat(ph) - a) + L::splat(pl), a);
    // a ≥ 0: give it y's sign.
    a.or(y.and(L::sign_bit()))
}

/// Levi-Civita parity of the axis pair (i, j): true for the cyclic pairs (0,1), (1,2), (2,0).
#[inline(always)]
const fn parity(i: usize, j: usize) -> bool {
    j == if i == 2 { 0 } else { i + 1 }
}

/// The lock band of the vector path: lanes whose middle angle β (before the Tait–Bryan shift)
/// is at most `lo` or at least `hi` go to the scalar path. The band reaches a few ulp past
/// the scalar thresholds (β ≤ ε, β ≥ π − ε), farther than the vector and libm atan2 can
/// disagree, so both paths always take the same lock decision.
#[inline(always)]
fn lock_band<T: Real>() -> (T, T) {
    let eps = EulerSeq::gimbal_threshold::<T>();
    let slack = T::from_f64(16.0) * T::EPSILON;
    (eps * (T::ONE + slack), (T::PI - eps) - T::PI * slack)
}

/// Intrinsic i-j-k angles of `N` quaternions (as `euler.rs`'s `decompose`), in the order the
/// caller's sequence lists them, and the mask of lanes that need the scalar path.
#[inline(always)]
fn decompose_lanes<L: Lanes, const I: usize, const J: usize, const K: usize>(
    q: [L; 4],
    intrinsic: bool,
    band: (L, L),
) -> ([L; 3], L)
where
    L::S: AtanReal,
{
    let proper = I == K;
    let k3 = 3 - I - J;
    let even = parity(I, J);
    let zero = L::splat(L::S::ZERO);
    let [x, y, z, w] = q;
    let v = [x, y, z];
    let (qi, qj) = (v[I], v[J]);
    let qk = if even { v[k3] } else { -v[k3] };
    // Same operations as the scalar code, unfused, so the outer atan2 arguments are
    // bit-identical to the scalar ones.
    let (a, b, c, d) = if proper { (w, qi, qj, qk) } else { (w - qj, qi - qk, qj + w, qi + qk) };
    let nab = a * a + b * b;
    let ncd = c * c + d * d;
    let n2 = nab + ncd;
    let in_range = L::splat(L::S::VEC_MIN).le(n2).and(n2.le(L::splat(L::S::VEC_MAX)));
    // β = 2 atan2(√ncd, √nab) (the scalar form) = atan2(2 √(nab ncd), nab − ncd): the double
    // angle needs one square root instead of two.
    let yb = L::splat(L::S::TWO) * (nab * ncd).sqrt();
    let xb = nab - ncd;
    let (y1, x1) = (a * d + b * c, a * c - b * d);
    let (y3, x3) = (b * c - a * d, a * c + b * d);
    let (rb, r1, r3) = (atan2_reduce(yb, xb), atan2_reduce(y1, x1), atan2_reduce(y3, x3));
    // One division for the three quotients: every denominator is at least n2 · 1e-8 or so
    // outside the lock band, so their product stays a normal number for n2 in the vector
    // range.
    let d13 = r1.den * r3.den;
    let inv = L::splat(L::S::ONE) / (rb.den * d13);
    let ub = rb.num * d13 * inv;
    let rbd = rb.den * inv;
    let u1 = r1.num * r3.den * rbd;
    let u3 = r3.num * r1.den * rbd;
    let beta = atan2_finish(rb, ub, yb, xb);
    // The vector result stands when β is strictly inside the band, the norm in range and the
    // outer denominators non-zero (at exact lock both arguments of an outer atan2 can be zero,
    // making the shared quotients NaN). Written as "all good" so NaN anywhere fails it.
    let good = band.0.lt(beta).and(beta.lt(band.1)).and(in_range).and(zero.lt(d13));
    let scalar = good.xor(zero.eq(zero));
    let first = atan2_finish(r1, u1, y1, x1);
    let third = atan2_finish(r3, u3, y3, x3);
    let (middle, third) = if proper {
        (beta, third)
    } else {
        (beta - L::splat(L::S::FRAC_PI_2), if even { zero - third } else { third })
    };
    let out = if intrinsic { [first, middle, third] } else { [third, middle, first] };
    (out, scalar)
}

/// One f64 quaternion's intrinsic i-j-k angles (as `decompose_lanes`, in the caller's order)
/// with the vector path's polynomial atan2 instead of three libm calls: the two outer angles'
/// atan2 side by side in the two SSE2 lanes, the middle angle's in a second register, one
/// division each. `None` when the scalar path must answer (at or near gimbal lock, norm outside
/// the vector range, NaN or infinite input), with the same band and range as a lane of
/// `quats_to_euler`; a `Some` result is never locked.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) fn to_euler_one_f64<const I: usize, const J: usize, const K: usize>(
    q: Quaternion<f64>,
    intrinsic: bool,
) -> Option<[f64; 3]> {
    use super::sse2::F64x2;
    let proper = I == K;
    let k3 = 3 - I - J;
    let even = parity(I, J);
    let v = [q.x, q.y, q.z];
    let (w, qi, qj) = (q.w, v[I], v[J]);
    let qk = if even { v[k3] } else { -v[k3] };
    // The scalar code's operations, so the outer atan2 arguments are bit-identical to its.
    let (a, b, c, d) = if proper { (w, qi, qj, qk) } else { (w - qj, qi - qk, qj + w, qi + qk) };
    let nab = a * a + b * b;
    let ncd = c * c + d * d;
    let n2 = nab + ncd;
    // Written as "in range" so NaN fails it.
    if !(f64::VEC_MIN..=f64::VEC_MAX).contains(&n2) {
        return None;
    }
    // β = atan2(2 √(nab ncd), nab − ncd), as the vector path. (2 atan2(√ncd, √nab) from one
    // `sqrtpd` of both norms starts the chain earlier, but doubling the arc tangent doubles
    // its error: 8.9e-16 rad from libm's angles instead of 4.4e-16.)
    let (yb, xb) = (F64x2::splat(2.0 * (nab * ncd).sqrt()), F64x2::splat(nab - ncd));
    let rb = atan2_reduce(yb, xb);
    let beta = atan2_finish(rb, rb.num / rb.den, yb, xb).to_array()[0];
    let (lo, hi) = lock_band::<f64>();
    let y = F64x2::new(a * d + b * c, b * c - a * d);
    let x = F64x2::new(a * c - b * d, a * c + b * d);
    let r = atan2_reduce(y, x);
    let [den1, den3] = r.den.to_array();
    // Outside the band the outer denominators are non-zero (checked anyway: at exact lock
    // both arguments of an outer atan2 can vanish).
    if !(lo < beta && beta < hi && den1 > 0.0 && den3 > 0.0) {
        return None;
    }
    let [first, third] = atan2_finish(r, r.num / r.den, y, x).to_array();
    let (middle, third) = if proper {
        (beta, third)
    } else {
        (beta - core::f64::consts::FRAC_PI_2, if even { 0.0 - third } else { third })
    };
    Some(if intrinsic { [first, middle, third] } else { [third, middle, first] })
}

/// Scalar reference: `to_euler` of each quaternion; returns how many were in gimbal lock.
#[inline]
pub(crate) fn quats_to_euler_scalar<T: Real>(
    seq: EulerSeq,
    q: &[Quaternion<T>],
    out: &mut [Vector3<T>],
) -> usize {
    let mut locked = 0;
    for (o, q) in out.iter_mut().zip(q) {
        let (a, lock) = q.to_euler(seq);
        locked += lock as usize;
        *o = Vector3::new(a[0], a[1], a[2]);
    }
    locked
}

#[inline(always)]
fn to_euler_body<L: Lanes, const I: usize, const J: usize, const K: usize>(
    seq: EulerSeq,
    q: &[Quaternion<L::S>],
    out: &mut [Vector3<L::S>],
) -> usize
where
    L::S: AtanReal,
{
    let intrinsic = seq.is_intrinsic();
    let (lo, hi) = lock_band::<L::S>();
    let band = (L::splat(lo), L::splat(hi));
    let mut locked = 0;
    let mut cq = q.chunks_exact(L::N);
    let mut co = out.chunks_exact_mut(L::N);
    for (i, o) in (&mut cq).zip(&mut co) {
        let (r, scalar) = decompose_lanes::<L, I, J, K>(L::load_quat(i), intrinsic, band);
        if L::any(scalar) {
            locked += quats_to_euler_scalar(seq, i, o);
        } else {
            L::store_vec3(r, o);
        }
    }
    locked + quats_to_euler_scalar(seq, cq.remainder(), co.into_remainder())
}

/// Vector `to_euler` over a slice; returns how many quaternions were in gimbal lock.
#[inline(always)]
pub(crate) fn quats_to_euler<L: Lanes>(
    seq: EulerSeq,
    q: &[Quaternion<L::S>],
    out: &mut [Vector3<L::S>],
) -> usize
where
    L::S: AtanReal,
{
    let [a0, a1, a2] = seq.axes();
    // Extrinsic a-b-c is intrinsic c-b-a with the angles reversed (as `to_euler`).
    let (i, j, k) = if seq.is_intrinsic() { (a0, a1, a2) } else { (a2, a1, a0) };
    macro_rules! dispatch {
        ($($a:ident $b:ident $c:ident => $i:literal $j:literal $k:literal),*) => {
            match (i, j, k) {
                $((Axis::$a, Axis::$b, Axis::$c) => to_euler_body::<L, $i, $j, $k>(seq, q, out),)*
                // Unreachable: an EulerSeq never repeats adjacent axes.
                _ => quats_to_euler_scalar(seq, q, out),
            }
        };
    }
    dispatch!(
        X Y Z => 0 1 2, X Z Y => 0 2 1, Y X Z => 1 0 2, Y Z X => 1 2 0, Z X Y => 2 0 1, Z Y X => 2 1 0,
        X Y X => 0 1 0, X Z X => 0 2 0, Y X Y => 1 0 1, Y Z Y => 1 2 1, Z X Z => 2 0 2, Z Y Z => 2 1 2
    )
}

/// q_u(α) q_v(β) q_w(γ) of `N` angle triples from their half-angle sines and cosines (as
/// `euler.rs`'s `compose`), for constant axis indices.
#[inline(always)]
fn compose_lanes<L: Lanes, const U: usize, const V: usize, const W: usize>(h: [(L, L); 3]) -> [L; 4] {
    let [(s1, c1), (s2, c2), (s3, c3)] = h;
    let zero = L::splat(L::S::ZERO);
    let k = 3 - U - V;
    let mut p = [zero; 3];
    p[U] = s1 * c2;
    p[V] = c1 * s2;
    p[k] = if parity(U, V) { s1 * s2 } else { -(s1 * s2) };
    let pw = c1 * c2;
    let (a, b) = match W {
        0 => (1, 2),
        1 => (2, 0),
        _ => (0, 1),
    };
    let mut r = [zero; 3];
    r[W] = c3.mul_add(p[W], s3 * pw);
    r[a] = c3.mul_add(p[a], s3 * p[b]);
    r[b] = c3.mul_add(p[b], -(s3 * p[a]));
    let w = pw.mul_add(c3, -(s3 * p[W]));
    [r[0], r[1], r[2], w]
}

#[inline(always)]
fn from_euler_body<L: Lanes, const U: usize, const V: usize, const W: usize>(
    seq: EulerSeq,
    angles: &[[L::S; 3]],
    out: &mut [Quaternion<L::S>],
) {
    let half = L::splat(L::S::HALF);
    // Factors left to right: intrinsic a b c; extrinsic c b a.
    let order = if seq.is_intrinsic() { [0, 1, 2] } else { [2, 1, 0] };
    let v = super::flat::arrays_as_vec3s(angles);
    let mut ca = v.chunks_exact(L::N);
    let mut cr = angles.chunks_exact(L::N);
    let mut co = out.chunks_exact_mut(L::N);
    for ((i, raw), o) in (&mut ca).zip(&mut cr).zip(&mut co) {
        let a = L::load_vec3(i);
        let (s0, c0, b0) = sin_cos(a[order[0]] * half);
        let (s1, c1, b1) = sin_cos(a[1] * half);
        let (s2, c2, b2) = sin_cos(a[order[2]] * half);
        if L::any(b0.or(b1).or(b2)) {
            // Angles beyond the vector reduction's range.
            scalar::euler_to_quats(seq, raw, o);
            continue;
        }
        L::store_quat(compose_lanes::<L, U, V, W>([(s0, c0), (s1, c1), (s2, c2)]), o);
    }
    scalar::euler_to_quats(seq, cr.remainder(), co.into_remainder());
}

/// Vector `from_euler` over a slice.
#[inline(always)]
pub(crate) fn euler_to_quats<L: Lanes>(seq: EulerSeq, angles: &[[L::S; 3]], out: &mut [Quaternion<L::S>]) {
    let [a0, a1, a2] = seq.axes();
    let (f0, f1, f2) = if seq.is_intrinsic() { (a0, a1, a2) } else { (a2, a1, a0) };
    macro_rules! dispatch {
        ($($a:ident $b:ident $c:ident => $u:literal $v:literal $w:literal),*) => {
            match (f0, f1, f2) {
                $((Axis::$a, Axis::$b, Axis::$c) => from_euler_body::<L, $u, $v, $w>(seq, angles, out),)*
                // Unreachable: an EulerSeq never repeats adjacent axes.
                _ => scalar::euler_to_quats(seq, angles, out),
            }
        };
    }
    dispatch!(
        X Y Z => 0 1 2, X Z Y => 0 2 1, Y X Z => 1 0 2, Y Z X => 1 2 0, Z X Y => 2 0 1, Z Y X => 2 1 0,
        X Y X => 0 1 0, X Z X => 0 2 0, Y X Y => 1 0 1, Y Z Y => 1 2 1, Z X Z => 2 0 2, Z Y Z => 2 1 2
    )
}

/// `[[x, y, z]; n]` as `[Vector3; n]`, exclusive (same layout), for the kernels' stores.
#[inline(always)]
pub(crate) fn arrays_as_vec3s_mut<T: Real>(a: &mut [[T; 3]]) -> &mut [Vector3<T>] {
    // SAFETY: [T; 3] and the repr(C) Vector3<T> have the same size, alignment and field order;
    // the exclusive borrow is carried over.
    unsafe { core::slice::from_raw_parts_mut(a.as_mut_ptr() as *mut Vector3<T>, a.len()) }
}

/// A `quats_to_euler` kernel of one backend and precision.
pub(crate) type ToEulerFn<T> = fn(EulerSeq, &[Quaternion<T>], &mut [Vector3<T>]) -> usize;

/// The precisions the Euler kernels exist for (sealed, through [`super::BatchReal`]).
pub trait EulerKernels: Real {
    /// The `quats_to_euler` kernel of `backend` (which must be available on this CPU).
    #[doc(hidden)]
    fn to_euler_kernel(backend: Backend) -> ToEulerFn<Self>;
}

/// Target-feature entry points of one SIMD backend.
#[cfg(target_arch = "x86_64")]
macro_rules! to_euler_entry {
    ($name:ident, $l:ty, $s:ty, $feat:literal) => {
        fn $name(seq: EulerSeq, q: &[Quaternion<$s>], out: &mut [Vector3<$s>]) -> usize {
            #[target_feature(enable = $feat)]
            unsafe fn inner(seq: EulerSeq, q: &[Quaternion<$s>], out: &mut [Vector3<$s>]) -> usize {
                quats_to_euler::<$l>(seq, q, out)
            }
            // SAFETY: only reachable through `to_euler_kernel`, which hands this function out
            // only for a backend whose `is_available()` is true (checked by `Batch::new`), i.e.
            // on a CPU that has every feature enabled for `inner`.
            unsafe { inner(seq, q, out) }
        }
    };
}

#[cfg(target_arch = "x86_64")]
to_euler_entry!(to_euler_sse2_f32, super::sse2::F32x4, f32, "sse2");
#[cfg(target_arch = "x86_64")]
to_euler_entry!(to_euler_sse2_f64, super::sse2::F64x2, f64, "sse2");
#[cfg(target_arch = "x86_64")]
to_euler_entry!(to_euler_avx2_f32, super::avx2::F32x8, f32, "avx2,fma");
#[cfg(target_arch = "x86_64")]
to_euler_entry!(to_euler_avx2_f64, super::avx2::F64x4, f64, "avx2,fma");

impl EulerKernels for f32 {
    fn to_euler_kernel(backend: Backend) -> ToEulerFn<f32> {
        match backend {
            #[cfg(target_arch = "x86_64")]
            Backend::Sse2 => to_euler_sse2_f32,
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2 => to_euler_avx2_f32,
            _ => quats_to_euler_scalar::<f32>,
        }
    }
}

impl EulerKernels for f64 {
    fn to_euler_kernel(backend: Backend) -> ToEulerFn<f64> {
        match backend {
            #[cfg(target_arch = "x86_64")]
            Backend::Sse2 => to_euler_sse2_f64,
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2 => to_euler_avx2_f64,
            _ => quats_to_euler_scalar::<f64>,
        }
    }
}

/// `quats_to_euler` on `backend`, split over threads with `rayon` for long slices; returns the
/// number of quaternions in gimbal lock.
pub(crate) fn run_quats_to_euler<T: super::BatchReal>(
    backend: Backend,
    seq: EulerSeq,
    q: &[Quaternion<T>],
    out: &mut [[T; 3]],
) -> usize {
    let k = T::to_euler_kernel(backend);
    let out = arrays_as_vec3s_mut(out);
    #[cfg(feature = "rayon")]
    {
        if out.len() >= super::PARALLEL_MIN_LEN {
            use rayon::prelude::*;
            return out
                .par_chunks_mut(super::PARALLEL_CHUNK)
                .zip(q.par_chunks(super::PARALLEL_CHUNK))
                .map(|(o, q)| k(seq, q, o))
                .sum();
        }
    }
    k(seq, q, out)
}
