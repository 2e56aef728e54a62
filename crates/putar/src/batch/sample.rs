//! One key pair sampled at many parameters ([`slerp_pair_at`](super::Batch::slerp_pair_at)):
//! the relative rotation of the pair is taken apart once (axis n, angle θ), and each sample is
//! then one vector sine/cosine and four multiply-adds,
//! a (cos(tθ/2) + sin(tθ/2) n) = cos(tθ/2) a + sin(tθ/2) (a n).
#![allow(unsafe_code)]

use super::lanes::{sin_cos, Lanes};
use super::Backend;
use crate::{Quaternion, Real, Vector3};

/// The pair, prepared: start `a`, the pure-quaternion product `a n`, and θ/2.
#[derive(Clone, Copy)]
pub(crate) struct Pair<T> {
    a: Quaternion<T>,
    an: Quaternion<T>,
    axis: Vector3<T>,
    angle: T,
}

impl<T: Real> Pair<T> {
    #[inline]
    pub(crate) fn new(a: Quaternion<T>, b: Quaternion<T>) -> Self {
        let (axis, angle) = (a.conjugate() * b).to_axis_angle();
        let an = a * Quaternion::from_xyzw(axis.x, axis.y, axis.z, T::ZERO);
        Pair { a, an, axis, angle }
    }
}

/// Scalar reference: `a * from_axis_angle(n, t θ)`, normalized.
#[inline]
pub(crate) fn slerp_pair_scalar<T: Real>(p: &Pair<T>, t: &[T], out: &mut [Quaternion<T>]) {
    for (o, &t) in out.iter_mut().zip(t) {
        *o = (p.a * Quaternion::from_axis_angle(p.axis, p.angle * t)).normalize();
    }
}

#[inline(always)]
pub(crate) fn slerp_pair<L: Lanes>(p: &Pair<L::S>, t: &[L::S], out: &mut [Quaternion<L::S>]) {
    let a = [L::splat(p.a.x), L::splat(p.a.y), L::splat(p.a.z), L::splat(p.a.w)];
    let an = [L::splat(p.an.x), L::splat(p.an.y), L::splat(p.an.z), L::splat(p.an.w)];
    let h = L::splat(p.angle * L::S::HALF);
    let one = L::splat(L::S::ONE);
    let mut ct = t.chunks_exact(L::N);
    let mut co = out.chunks_exact_mut(L::N);
    for (tt, o) in (&mut ct).zip(&mut co) {
        let (s, c, big) = sin_cos(L::load(tt) * h);
        if L::any(big) {
            slerp_pair_scalar(p, tt, o);
            continue;
        }
        let q = [
            a[0].mul_add(c, an[0] * s),
            a[1].mul_add(c, an[1] * s),
            a[2].mul_add(c, an[2] * s),
            a[3].mul_add(c, an[3] * s),
        ];
        // Unit up to rounding (a ⟂ a n, both unit); normalized like the scalar path.
        let n2 = q[0].mul_add(q[0], q[1] * q[1]) + q[2].mul_add(q[2], q[3] * q[3]);
        let inv = one / n2.sqrt();
        L::store_quat([q[0] * inv, q[1] * inv, q[2] * inv, q[3] * inv], o);
    }
    slerp_pair_scalar(p, ct.remainder(), co.into_remainder());
}

/// A `slerp_pair` kernel of one backend and precision.
pub(crate) type PairFn<T> = fn(&Pair<T>, &[T], &mut [Quaternion<T>]);

/// The precisions the pair-sampling kernels exist for (sealed, through [`super::BatchReal`]).
pub trait SampleKernels: Real {
    /// The kernel of `backend` (which must be available on this CPU).
    #[doc(hidden)]
    #[allow(private_interfaces)]
    fn slerp_pair_kernel(backend: Backend) -> PairFn<Self>;
}

#[cfg(target_arch = "x86_64")]
macro_rules! pair_entry {
    ($name:ident, $l:ty, $s:ty, $feat:literal) => {
        fn $name(p: &Pair<$s>, t: &[$s], out: &mut [Quaternion<$s>]) {
            #[target_feature(enable = $feat)]
            unsafe fn inner(p: &Pair<$s>, t: &[$s], out: &mut [Quaternion<$s>]) {
                slerp_pair::<$l>(p, t, out)
            }
            // SAFETY: only reachable through `slerp_pair_kernel`, which hands this function out
            // only for a backend whose `is_available()` is true (checked by `Batch::new`), i.e.
            // on a CPU that has every feature enabled for `inner`.
            unsafe { inner(p, t, out) }
        }
    };
}

#[cfg(target_arch = "x86_64")]
pair_entry!(pair_sse2_f32, super::sse2::F32x4, f32, "sse2");
#[cfg(target_arch = "x86_64")]
pair_entry!(pair_sse2_f64, super::sse2::F64x2, f64, "sse2");
#[cfg(target_arch = "x86_64")]
pair_entry!(pair_avx2_f32, super::avx2::F32x8, f32, "avx2,fma");
#[cfg(target_arch = "x86_64")]
pair_entry!(pair_avx2_f64, super::avx2::F64x4, f64, "avx2,fma");

impl SampleKernels for f32 {
    #[allow(private_interfaces)]
    fn slerp_pair_kernel(backend: Backend) -> PairFn<f32> {
        match backend {
            #[cfg(target_arch = "x86_64")]
            Backend::Sse2 => pair_sse2_f32,
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2 => pair_avx2_f32,
            _ => slerp_pair_scalar::<f32>,
        }
    }
}

impl SampleKernels for f64 {
    #[allow(private_interfaces)]
    fn slerp_pair_kernel(backend: Backend) -> PairFn<f64> {
        match backend {
            #[cfg(target_arch = "x86_64")]
            Backend::Sse2 => pair_sse2_f64,
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2 => pair_avx2_f64,
            _ => slerp_pair_scalar::<f64>,
        }
    }
}

/// `slerp_pair` on `backend`, split over threads with `rayon` for long slices.
pub(crate) fn run_slerp_pair<T: super::BatchReal>(
    backend: Backend,
    a: Quaternion<T>,
    b: Quaternion<T>,
    t: &[T],
    out: &mut [Quaternion<T>],
) {
    let k = T::slerp_pair_kernel(backend);
    let p = Pair::new(a, b);
    #[cfg(feature = "rayon")]
    {
        if out.len() >= super::PARALLEL_MIN_LEN {
            use rayon::prelude::*;
            out.par_chunks_mut(super::PARALLEL_CHUNK)
                .zip(t.par_chunks(super::PARALLEL_CHUNK))
                .for_each(|(o, t)| k(&p, t, o));
            return;
        }
    }
    k(&p, t, out)
}
