//! The scalar reference kernels: plain loops over the core operations. Every SIMD path is
//! tested against these, and they handle the tails the SIMD paths leave over.
//!
//! Callers pass slices of equal length (checked once in `batch/mod.rs`); with unequal slices
//! the loops stop at the shortest, never reading or writing out of bounds.

use crate::{EulerSeq, Matrix3, Quaternion, Real, Vector3};

#[inline]
pub(crate) fn rotate_into<T: Real>(q: Quaternion<T>, v: &[Vector3<T>], out: &mut [Vector3<T>]) {
    for (o, &p) in out.iter_mut().zip(v) {
        *o = q.rotate(p);
    }
}

#[inline]
pub(crate) fn rotate_in_place<T: Real>(q: Quaternion<T>, v: &mut [Vector3<T>]) {
    for p in v {
        *p = q.rotate(*p);
    }
}

#[inline]
pub(crate) fn rotate_each<T: Real>(q: &[Quaternion<T>], v: &[Vector3<T>], out: &mut [Vector3<T>]) {
    for ((o, &p), &r) in out.iter_mut().zip(v).zip(q) {
        *o = r.rotate(p);
    }
}

#[inline]
pub(crate) fn mul_pairs<T: Real>(a: &[Quaternion<T>], b: &[Quaternion<T>], out: &mut [Quaternion<T>]) {
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = x * y;
    }
}

#[inline]
pub(crate) fn slerp_pairs<T: Real>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: T,
    out: &mut [Quaternion<T>],
) {
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = x.slerp(y, t);
    }
}

#[inline]
pub(crate) fn slerp_pairs_each<T: Real>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: &[T],
    out: &mut [Quaternion<T>],
) {
    for (((o, &x), &y), &s) in out.iter_mut().zip(a).zip(b).zip(t) {
        *o = x.slerp(y, s);
    }
}

#[inline]
pub(crate) fn nlerp_pairs<T: Real>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: T,
    out: &mut [Quaternion<T>],
) {
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = x.nlerp(y, t);
    }
}

#[inline]
pub(crate) fn nlerp_pairs_each<T: Real>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: &[T],
    out: &mut [Quaternion<T>],
) {
    for (((o, &x), &y), &s) in out.iter_mut().zip(a).zip(b).zip(t) {
        *o = x.nlerp(y, s);
    }
}

#[inline]
pub(crate) fn to_mat3<T: Real>(q: &[Quaternion<T>], out: &mut [Matrix3<T>]) {
    for (o, &r) in out.iter_mut().zip(q) {
        *o = r.to_mat3();
    }
}

#[inline]
pub(crate) fn from_mat3<T: Real>(m: &[Matrix3<T>], out: &mut [Quaternion<T>]) {
    for (o, r) in out.iter_mut().zip(m) {
        *o = Quaternion::from_mat3(r);
    }
}

#[inline]
pub(crate) fn euler_to_quats<T: Real>(seq: EulerSeq, angles: &[[T; 3]], out: &mut [Quaternion<T>]) {
    for (o, &a) in out.iter_mut().zip(angles) {
        *o = Quaternion::from_euler(seq, a);
    }
}

#[inline]
pub(crate) fn slerp_fast_pairs<T: Real>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: T,
    out: &mut [Quaternion<T>],
) {
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = x.slerp_fast(y, t);
    }
}

#[inline]
pub(crate) fn slerp_fast_pairs_each<T: Real>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: &[T],
    out: &mut [Quaternion<T>],
) {
    for (((o, &x), &y), &s) in out.iter_mut().zip(a).zip(b).zip(t) {
        *o = x.slerp_fast(y, s);
    }
}
