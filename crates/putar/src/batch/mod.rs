//! Slice kernels: the same rotations applied to many elements at once, with SIMD.
//!
//! Every function takes the users' layout (slices of [`Vector3`], [`Quaternion`],
//! [`Matrix3`], or flat `&[f32]`/`&[f64]` in xyz / xyzw order through [`vec3s_from_flat`] and
//! [`quats_from_flat`]); the SIMD kernels transpose to structure-of-arrays in registers (the
//! AVX2 f32 slerp at one `t` only needs per-quaternion weights, so it keeps the stored order).
//!
//! Backends ([`Backend`]): on x86-64, AVX2 + FMA when the CPU has them (detected at run time),
//! SSE2 otherwise; elsewhere the scalar path, which is also the reference every SIMD path is
//! tested against. [`Batch::new`] picks a backend explicitly; the free functions use
//! [`Batch::best`]. With the `rayon` feature, slices of 65,536 elements or more are split
//! across threads. Outputs of 16 MB or more of the f32 SIMD paths of `rotate_vectors_into`,
//! `rotate_each`, `mul_pairs`, the pair interpolations with one `t`, and `quats_to_mat3` are
//! written with streaming (cache-bypassing) stores, also when the `rayon` split cuts them
//! into smaller pieces (on AVX2 whole 32-byte stores, after a scalar head of up to 7 elements
//! that aligns the rest to 32 bytes).
//!
//! Kernels: rotate vectors by one quaternion ([`rotate_vectors`], [`rotate_vectors_into`]) or
//! each by its own ([`rotate_each`]); products of pairs ([`mul_pairs`]); slerp, nlerp and fast
//! slerp of pairs at one `t` or per-element `t`; one key pair sampled at many parameters
//! ([`slerp_pair_at`]); quaternions to matrices and back ([`quats_to_mat3`],
//! [`mat3_to_quats`]); Euler angles to quaternions and back for any [`EulerSeq`]
//! ([`euler_to_quats`], [`quats_to_euler`], with a vector atan2 and the scalar gimbal rule).
//!
//! Accuracy against the scalar path (tested on random and adversarial inputs): rotations,
//! products and matrix conversions agree within a few ulp (the SIMD paths fuse multiply-adds);
//! slerp uses polynomial sine / arc-cosine (at one `t` inside (0, 1): weights
//! t·S(t²θ²)/S(θ²) with S(z) = sin √z / √z, and for f32 θ² from a polynomial in 1 − cos θ) and
//! agrees within 2e-6 (f32) and 1e-14 (f64) per component; fast slerp within 1e-6 (f32) / 1e-14 (f64); nlerp within 2e-7 (f32) and 1e-15 (f64). Groups with inputs the vector code
//! does not cover (huge interpolation parameters, norms that need rescaling) are computed by the
//! scalar path.
//!
//! Output slices must have the length of the inputs; otherwise [`Error::LengthMismatch`] is
//! returned and nothing is written.
//!
//! ```
//! use putar::{batch, Quat, Vec3};
//! let q = Quat::from_rotation_z(core::f32::consts::FRAC_PI_2);
//! let mut points = vec![Vec3::X; 100];
//! batch::rotate_vectors(q, &mut points);
//! assert!(points.iter().all(|p| p.abs_diff_eq(Vec3::Y, 1e-6)));
//! ```

use crate::{Error, EulerSeq, Matrix3, Quaternion, Real, Vector3};

// The lane-generic kernels are instantiated only by the x86-64 backends; elsewhere the scalar
// path runs and they are compiled but unused.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code, unused_imports, unused_macros))]
mod euler;
mod flat;
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code, unused_imports, unused_macros))]
mod lanes;
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code, unused_imports, unused_macros))]
mod sample;
mod scalar;

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(target_arch = "x86_64")]
mod sse2;
/// The single-quaternion f64 `to_euler` fast path (`euler.rs` calls it).
#[cfg(target_arch = "x86_64")]
pub(crate) use euler::to_euler_one_f64;

pub use flat::{quats_from_flat, quats_from_flat_mut, vec3s_from_flat, vec3s_from_flat_mut};

/// An instruction-set path of the batch kernels.
///
/// ```
/// use putar::batch::Backend;
/// assert!(Backend::Scalar.is_available());
/// assert!(Backend::best().is_available());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Backend {
    /// Plain loops over the core operations: the reference, available everywhere.
    Scalar,
    /// 128-bit SSE2 registers (x86-64 only; part of its baseline).
    Sse2,
    /// 256-bit AVX2 registers with fused multiply-add (x86-64 CPUs that have AVX2 and FMA).
    Avx2,
}

impl Backend {
    /// All backends, slowest first.
    ///
    /// ```
    /// assert_eq!(putar::batch::Backend::ALL.len(), 3);
    /// ```
    pub const ALL: [Backend; 3] = [Backend::Scalar, Backend::Sse2, Backend::Avx2];

    /// True when this CPU can run the backend.
    ///
    /// ```
    /// use putar::batch::Backend;
    /// # #[cfg(target_arch = "x86_64")]
    /// assert!(Backend::Sse2.is_available());
    /// ```
    pub fn is_available(self) -> bool {
        match self {
            Backend::Scalar => true,
            #[cfg(target_arch = "x86_64")]
            Backend::Sse2 => true,
            #[cfg(all(target_arch = "x86_64", feature = "std"))]
            Backend::Avx2 => std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma"),
            #[allow(unreachable_patterns)]
            _ => false,
        }
    }

    /// The fastest backend this CPU can run.
    ///
    /// ```
    /// let b = putar::batch::Backend::best();
    /// assert!(b.is_available());
    /// ```
    pub fn best() -> Backend {
        if Backend::Avx2.is_available() {
            Backend::Avx2
        } else if Backend::Sse2.is_available() {
            Backend::Sse2
        } else {
            Backend::Scalar
        }
    }

    /// Lower-case name: "scalar", "sse2" or "avx2".
    ///
    /// ```
    /// assert_eq!(putar::batch::Backend::Avx2.name(), "avx2");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Backend::Scalar => "scalar",
            Backend::Sse2 => "sse2",
            Backend::Avx2 => "avx2",
        }
    }
}

mod private {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}

    /// The kernel table of one backend and precision. All functions expect slices of equal
    /// length (checked by `Batch`).
    #[allow(clippy::type_complexity)]
    pub struct Kernels<T: 'static> {
        pub rotate_into: fn(crate::Quaternion<T>, &[crate::Vector3<T>], &mut [crate::Vector3<T>]),
        pub rotate_in_place: fn(crate::Quaternion<T>, &mut [crate::Vector3<T>]),
        pub rotate_each: fn(&[crate::Quaternion<T>], &[crate::Vector3<T>], &mut [crate::Vector3<T>]),
        pub mul_pairs: fn(&[crate::Quaternion<T>], &[crate::Quaternion<T>], &mut [crate::Quaternion<T>]),
        pub slerp_pairs: fn(&[crate::Quaternion<T>], &[crate::Quaternion<T>], T, &mut [crate::Quaternion<T>]),
        pub slerp_pairs_each:
            fn(&[crate::Quaternion<T>], &[crate::Quaternion<T>], &[T], &mut [crate::Quaternion<T>]),
        pub nlerp_pairs: fn(&[crate::Quaternion<T>], &[crate::Quaternion<T>], T, &mut [crate::Quaternion<T>]),
        pub nlerp_pairs_each:
            fn(&[crate::Quaternion<T>], &[crate::Quaternion<T>], &[T], &mut [crate::Quaternion<T>]),
        pub slerp_fast_pairs:
            fn(&[crate::Quaternion<T>], &[crate::Quaternion<T>], T, &mut [crate::Quaternion<T>]),
        pub slerp_fast_pairs_each:
            fn(&[crate::Quaternion<T>], &[crate::Quaternion<T>], &[T], &mut [crate::Quaternion<T>]),
        pub to_mat3: fn(&[crate::Quaternion<T>], &mut [crate::Matrix3<T>]),
        pub from_mat3: fn(&[crate::Matrix3<T>], &mut [crate::Quaternion<T>]),
        pub euler_to_quats: fn(crate::EulerSeq, &[[T; 3]], &mut [crate::Quaternion<T>]),
    }
}
use private::Kernels;

/// Builds the kernel tables `F32` and `F64` of a SIMD backend module from the generic kernels
/// in `lanes.rs`, instantiated inside `#[target_feature]` functions.
#[cfg(target_arch = "x86_64")]
macro_rules! entry_points {
    ($l32:ty, $l64:ty, $feat:literal) => {
        $crate::batch::entry_points!(@table F32, f32, $l32, $feat);
        $crate::batch::entry_points!(@table F64, f64, $l64, $feat);
    };
    (@table $table:ident, $s:ty, $l:ty, $feat:literal) => {
        #[allow(non_snake_case)]
        mod $table {
            #![allow(unsafe_code)]
            use $crate::batch::lanes;
            use $crate::{Matrix3, Quaternion, Vector3};
            type Q = Quaternion<$s>;
            type V = Vector3<$s>;
            type M = Matrix3<$s>;
            $crate::batch::entry_points!(@fn $feat, $l, rotate_into(q: Q, v: &[V], o: &mut [V]));
            $crate::batch::entry_points!(@fn $feat, $l, rotate_in_place(q: Q, v: &mut [V]));
            $crate::batch::entry_points!(@fn $feat, $l, rotate_each(q: &[Q], v: &[V], o: &mut [V]));
            $crate::batch::entry_points!(@fn $feat, $l, mul_pairs(a: &[Q], b: &[Q], o: &mut [Q]));
            $crate::batch::entry_points!(@fn $feat, $l, slerp_pairs(a: &[Q], b: &[Q], t: $s, o: &mut [Q]));
            $crate::batch::entry_points!(@fn $feat, $l, slerp_pairs_each(a: &[Q], b: &[Q], t: &[$s], o: &mut [Q]));
            $crate::batch::entry_points!(@fn $feat, $l, nlerp_pairs(a: &[Q], b: &[Q], t: $s, o: &mut [Q]));
            $crate::batch::entry_points!(@fn $feat, $l, nlerp_pairs_each(a: &[Q], b: &[Q], t: &[$s], o: &mut [Q]));
            $crate::batch::entry_points!(@fn $feat, $l, slerp_fast_pairs(a: &[Q], b: &[Q], t: $s, o: &mut [Q]));
            $crate::batch::entry_points!(@fn $feat, $l, slerp_fast_pairs_each(a: &[Q], b: &[Q], t: &[$s], o: &mut [Q]));
            $crate::batch::entry_points!(@fn $feat, $l, to_mat3(q: &[Q], o: &mut [M]));
            $crate::batch::entry_points!(@fn $feat, $l, from_mat3(m: &[M], o: &mut [Q]));
            $crate::batch::entry_points!(@fn $feat, $l, euler_to_quats(seq: $crate::EulerSeq, a: &[[$s; 3]], o: &mut [Q]));
            pub(crate) static TABLE: $crate::batch::private::Kernels<$s> = $crate::batch::private::Kernels {
                rotate_into,
                rotate_in_place,
                rotate_each,
                mul_pairs,
                slerp_pairs,
                slerp_pairs_each,
                nlerp_pairs,
                nlerp_pairs_each,
                slerp_fast_pairs,
                slerp_fast_pairs_each,
                to_mat3,
                from_mat3,
                euler_to_quats,
            };
        }
        pub(crate) use $table::TABLE as $table;
    };
    (@fn $feat:literal, $l:ty, $name:ident($($arg:ident: $ty:ty),*)) => {
        pub(super) fn $name($($arg: $ty),*) {
            #[target_feature(enable = $feat)]
            unsafe fn inner($($arg: $ty),*) {
                lanes::$name::<$l>($($arg),*)
            }
            // SAFETY: this function is only reachable through the module's kernel table, which
            // `Batch` hands out only for a backend whose `is_available()` returned true, i.e. on
            // a CPU that has every feature enabled for `inner`.
            unsafe { inner($($arg),*) }
        }
    };
}
#[cfg(target_arch = "x86_64")]
pub(crate) use entry_points;

macro_rules! scalar_table {
    ($t:ty) => {
        Kernels {
            rotate_into: scalar::rotate_into::<$t>,
            rotate_in_place: scalar::rotate_in_place::<$t>,
            rotate_each: scalar::rotate_each::<$t>,
            mul_pairs: scalar::mul_pairs::<$t>,
            slerp_pairs: scalar::slerp_pairs::<$t>,
            slerp_pairs_each: scalar::slerp_pairs_each::<$t>,
            nlerp_pairs: scalar::nlerp_pairs::<$t>,
            nlerp_pairs_each: scalar::nlerp_pairs_each::<$t>,
            slerp_fast_pairs: scalar::slerp_fast_pairs::<$t>,
            slerp_fast_pairs_each: scalar::slerp_fast_pairs_each::<$t>,
            to_mat3: scalar::to_mat3::<$t>,
            from_mat3: scalar::from_mat3::<$t>,
            euler_to_quats: scalar::euler_to_quats::<$t>,
        }
    };
}
static SCALAR_F32: Kernels<f32> = scalar_table!(f32);
static SCALAR_F64: Kernels<f64> = scalar_table!(f64);

/// The precisions the batch kernels exist for: `f32` and `f64` (sealed).
///
/// ```
/// fn rotate_all<T: putar::batch::BatchReal>(q: putar::Quaternion<T>, v: &mut [putar::Vector3<T>]) {
///     putar::batch::rotate_vectors(q, v);
/// }
/// let mut v = [putar::DVec3::X];
/// rotate_all(putar::DQuat::IDENTITY, &mut v);
/// assert_eq!(v[0], putar::DVec3::X);
/// ```
pub trait BatchReal: Real + private::Sealed + euler::EulerKernels + sample::SampleKernels {
    #[doc(hidden)]
    fn kernels(backend: Backend) -> &'static Kernels<Self>;
}

impl BatchReal for f32 {
    #[inline]
    fn kernels(backend: Backend) -> &'static Kernels<f32> {
        match backend {
            #[cfg(target_arch = "x86_64")]
            Backend::Sse2 => &sse2::F32,
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2 => &avx2::F32,
            _ => &SCALAR_F32,
        }
    }
}

impl BatchReal for f64 {
    #[inline]
    fn kernels(backend: Backend) -> &'static Kernels<f64> {
        match backend {
            #[cfg(target_arch = "x86_64")]
            Backend::Sse2 => &sse2::F64,
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2 => &avx2::F64,
            _ => &SCALAR_F64,
        }
    }
}

/// A chosen backend; its methods are the batch kernels. Obtain one with [`Batch::best`] or,
/// to run a particular path (tests, comparisons), [`Batch::new`].
///
/// ```
/// use putar::batch::{Backend, Batch};
/// use putar::{Quat, Vec3};
/// let scalar = Batch::new(Backend::Scalar).unwrap();
/// let fast = Batch::best();
/// let q = Quat::from_rotation_x(0.3);
/// let v: Vec<Vec3> = (0..20).map(|i| Vec3::new(i as f32, 1.0, 2.0)).collect();
/// let (mut a, mut b) = (vec![Vec3::ZERO; 20], vec![Vec3::ZERO; 20]);
/// scalar.rotate_vectors_into(q, &v, &mut a).unwrap();
/// fast.rotate_vectors_into(q, &v, &mut b).unwrap();
/// assert!(a.iter().zip(&b).all(|(x, y)| x.abs_diff_eq(*y, 1e-5)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Batch {
    backend: Backend,
}

/// Slices at least this long are split across threads with the `rayon` feature.
#[cfg(feature = "rayon")]
pub const PARALLEL_MIN_LEN: usize = 1 << 16;
#[cfg(feature = "rayon")]
const PARALLEL_CHUNK: usize = 1 << 14;

#[cfg(feature = "rayon")]
std::thread_local! {
    /// Set while a thread runs one piece of a split call whose whole output is large enough
    /// for streaming stores: the pieces are far smaller than the threshold, but whether the
    /// output fits in cache is a property of the whole call.
    static PIECE_OF_LARGE_OUTPUT: core::cell::Cell<bool> = const { core::cell::Cell::new(false) };
}

/// True inside a piece of a split call whose whole output takes streaming stores.
#[inline(always)]
pub(crate) fn piece_of_large_output() -> bool {
    #[cfg(feature = "rayon")]
    {
        PIECE_OF_LARGE_OUTPUT.with(|c| c.get())
    }
    #[cfg(not(feature = "rayon"))]
    {
        false
    }
}

/// Marks the current thread as running a piece of a large split call until dropped.
#[cfg(feature = "rayon")]
struct LargeOutputPiece;

#[cfg(feature = "rayon")]
impl LargeOutputPiece {
    fn enter(large: bool) -> Option<Self> {
        large.then(|| {
            PIECE_OF_LARGE_OUTPUT.with(|c| c.set(true));
            LargeOutputPiece
        })
    }
}

#[cfg(feature = "rayon")]
impl Drop for LargeOutputPiece {
    fn drop(&mut self) {
        PIECE_OF_LARGE_OUTPUT.with(|c| c.set(false));
    }
}

fn check_len(what: &'static str, expected: usize, found: usize) -> Result<(), Error> {
    if expected == found {
        Ok(())
    } else {
        Err(Error::LengthMismatch { what, expected, found })
    }
}

/// Runs `f` on the slices, or with `rayon` on matching pieces of long slices in parallel.
macro_rules! split_run {
    ($f:expr, [$($inp:expr),*], $out:expr) => {{
        let f = $f;
        let out = $out;
        #[cfg(feature = "rayon")]
        {
            if out.len() >= PARALLEL_MIN_LEN {
                use rayon::prelude::*;
                let large = core::mem::size_of_val(&*out) >= lanes::STREAM_MIN_BYTES;
                out.par_chunks_mut(PARALLEL_CHUNK).enumerate().for_each(|(i, o)| {
                    let _piece = LargeOutputPiece::enter(large);
                    let lo = i * PARALLEL_CHUNK;
                    #[allow(unused_variables)]
                    let hi = lo + o.len();
                    f($(&$inp[lo..hi],)* o)
                });
            } else {
                f($($inp,)* out)
            }
        }
        #[cfg(not(feature = "rayon"))]
        {
            f($($inp,)* out)
        }
    }};
}

impl Batch {
    /// The given backend, or [`Error::OutOfRange`] when this CPU cannot run it.
    ///
    /// ```
    /// use putar::batch::{Backend, Batch};
    /// assert!(Batch::new(Backend::Scalar).is_ok());
    /// for b in Backend::ALL {
    ///     assert_eq!(Batch::new(b).is_ok(), b.is_available());
    /// }
    /// ```
    pub fn new(backend: Backend) -> Result<Self, Error> {
        if backend.is_available() {
            Ok(Self { backend })
        } else {
            Err(Error::OutOfRange {
                what: "batch backend (index into Backend::ALL) not supported by this CPU",
                value: Backend::ALL.iter().position(|&b| b == backend).unwrap_or(0) as f64,
                expected: "a backend whose is_available() is true",
            })
        }
    }

    /// The fastest backend of this CPU.
    ///
    /// ```
    /// assert_eq!(putar::batch::Batch::best().backend(), putar::batch::Backend::best());
    /// ```
    pub fn best() -> Self {
        Self { backend: Backend::best() }
    }

    /// The scalar reference path.
    ///
    /// ```
    /// assert_eq!(putar::batch::Batch::scalar().backend(), putar::batch::Backend::Scalar);
    /// ```
    pub fn scalar() -> Self {
        Self { backend: Backend::Scalar }
    }

    /// The backend this value runs.
    ///
    /// ```
    /// use putar::batch::{Backend, Batch};
    /// assert_eq!(Batch::new(Backend::Scalar).unwrap().backend(), Backend::Scalar);
    /// ```
    pub fn backend(self) -> Backend {
        self.backend
    }

    /// Rotates every vector by `q` in place (unit `q`).
    ///
    /// ```
    /// use putar::{batch::Batch, Quat, Vec3};
    /// let mut v = [Vec3::X; 9];
    /// Batch::best().rotate_vectors(Quat::from_rotation_z(core::f32::consts::PI), &mut v);
    /// assert!(v.iter().all(|p| p.abs_diff_eq(-Vec3::X, 1e-6)));
    /// ```
    pub fn rotate_vectors<T: BatchReal>(self, q: Quaternion<T>, v: &mut [Vector3<T>]) {
        let k = T::kernels(self.backend);
        split_run!(|o: &mut [Vector3<T>]| (k.rotate_in_place)(q, o), [], v)
    }

    /// Writes `q * v[i]` to `out[i]`; `out` must be as long as `v`.
    ///
    /// ```
    /// use putar::{batch::Batch, Error, Quat, Vec3};
    /// let v = [Vec3::Y; 3];
    /// let mut out = [Vec3::ZERO; 3];
    /// Batch::best().rotate_vectors_into(Quat::IDENTITY, &v, &mut out).unwrap();
    /// assert_eq!(out, v);
    /// let mut short = [Vec3::ZERO; 2];
    /// let err = Batch::best().rotate_vectors_into(Quat::IDENTITY, &v, &mut short).unwrap_err();
    /// assert!(matches!(err, Error::LengthMismatch { expected: 3, found: 2, .. }));
    /// ```
    pub fn rotate_vectors_into<T: BatchReal>(
        self,
        q: Quaternion<T>,
        v: &[Vector3<T>],
        out: &mut [Vector3<T>],
    ) -> Result<(), Error> {
        check_len("rotate_vectors_into: output slice vs input vectors", v.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(|v: &[Vector3<T>], o: &mut [Vector3<T>]| (k.rotate_into)(q, v, o), [v], out);
        Ok(())
    }

    /// Writes `q[i] * v[i]` to `out[i]`: each vector rotated by its own (unit) quaternion.
    ///
    /// ```
    /// use putar::{batch::Batch, Quat, Vec3};
    /// let q = [Quat::IDENTITY, Quat::from_rotation_z(core::f32::consts::FRAC_PI_2)];
    /// let v = [Vec3::X, Vec3::X];
    /// let mut out = [Vec3::ZERO; 2];
    /// Batch::best().rotate_each(&q, &v, &mut out).unwrap();
    /// assert!(out[1].abs_diff_eq(Vec3::Y, 1e-6));
    /// ```
    pub fn rotate_each<T: BatchReal>(
        self,
        q: &[Quaternion<T>],
        v: &[Vector3<T>],
        out: &mut [Vector3<T>],
    ) -> Result<(), Error> {
        check_len("rotate_each: vectors vs quaternions", q.len(), v.len())?;
        check_len("rotate_each: output slice vs inputs", q.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(
            |q: &[Quaternion<T>], v: &[Vector3<T>], o: &mut [Vector3<T>]| (k.rotate_each)(q, v, o),
            [q, v],
            out
        );
        Ok(())
    }

    /// Writes the Hamilton products `a[i] * b[i]` to `out[i]`.
    ///
    /// ```
    /// use putar::{batch::Batch, Quat};
    /// let a = [Quat::from_rotation_x(0.25); 5];
    /// let mut out = [Quat::IDENTITY; 5];
    /// Batch::best().mul_pairs(&a, &a, &mut out).unwrap();
    /// assert!(out[4].abs_diff_eq(Quat::from_rotation_x(0.5), 1e-6));
    /// ```
    pub fn mul_pairs<T: BatchReal>(
        self,
        a: &[Quaternion<T>],
        b: &[Quaternion<T>],
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("mul_pairs: right factors vs left factors", a.len(), b.len())?;
        check_len("mul_pairs: output slice vs inputs", a.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(
            |a: &[Quaternion<T>], b: &[Quaternion<T>], o: &mut [Quaternion<T>]| (k.mul_pairs)(a, b, o),
            [a, b],
            out
        );
        Ok(())
    }

    /// Writes `a[i].slerp(b[i], t)` to `out[i]` (shortest path, unit inputs).
    ///
    /// ```
    /// use putar::{batch::Batch, Quat};
    /// let a = [Quat::IDENTITY; 9];
    /// let b = [Quat::from_rotation_y(1.0); 9];
    /// let mut out = [Quat::IDENTITY; 9];
    /// Batch::best().slerp_pairs(&a, &b, 0.5, &mut out).unwrap();
    /// assert!(out[8].abs_diff_eq(Quat::from_rotation_y(0.5), 1e-6));
    /// ```
    pub fn slerp_pairs<T: BatchReal>(
        self,
        a: &[Quaternion<T>],
        b: &[Quaternion<T>],
        t: T,
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("slerp_pairs: end quaternions vs start quaternions", a.len(), b.len())?;
        check_len("slerp_pairs: output slice vs inputs", a.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(
            |a: &[Quaternion<T>], b: &[Quaternion<T>], o: &mut [Quaternion<T>]| (k.slerp_pairs)(a, b, t, o),
            [a, b],
            out
        );
        Ok(())
    }

    /// Writes `a[i].slerp(b[i], t[i])` to `out[i]`: one parameter per pair.
    ///
    /// ```
    /// use putar::{batch::Batch, Quat};
    /// let a = [Quat::IDENTITY; 2];
    /// let b = [Quat::from_rotation_y(1.0); 2];
    /// let mut out = [Quat::IDENTITY; 2];
    /// Batch::best().slerp_pairs_each(&a, &b, &[0.0, 1.0], &mut out).unwrap();
    /// assert!(out[0].abs_diff_eq(a[0], 1e-7) && out[1].abs_diff_eq(b[1], 1e-6));
    /// ```
    pub fn slerp_pairs_each<T: BatchReal>(
        self,
        a: &[Quaternion<T>],
        b: &[Quaternion<T>],
        t: &[T],
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("slerp_pairs_each: end quaternions vs start quaternions", a.len(), b.len())?;
        check_len("slerp_pairs_each: parameters vs pairs", a.len(), t.len())?;
        check_len("slerp_pairs_each: output slice vs inputs", a.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(
            |a: &[Quaternion<T>], b: &[Quaternion<T>], t: &[T], o: &mut [Quaternion<T>]| (k.slerp_pairs_each)(
                a, b, t, o
            ),
            [a, b, t],
            out
        );
        Ok(())
    }

    /// Writes `a[i].nlerp(b[i], t)` to `out[i]`.
    ///
    /// ```
    /// use putar::{batch::Batch, Quat};
    /// let a = [Quat::IDENTITY; 3];
    /// let b = [Quat::from_rotation_z(1.0); 3];
    /// let mut out = [Quat::IDENTITY; 3];
    /// Batch::best().nlerp_pairs(&a, &b, 0.5, &mut out).unwrap();
    /// assert!(out[2].abs_diff_eq(Quat::from_rotation_z(0.5), 1e-6));
    /// ```
    pub fn nlerp_pairs<T: BatchReal>(
        self,
        a: &[Quaternion<T>],
        b: &[Quaternion<T>],
        t: T,
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("nlerp_pairs: end quaternions vs start quaternions", a.len(), b.len())?;
        check_len("nlerp_pairs: output slice vs inputs", a.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(
            |a: &[Quaternion<T>], b: &[Quaternion<T>], o: &mut [Quaternion<T>]| (k.nlerp_pairs)(a, b, t, o),
            [a, b],
            out
        );
        Ok(())
    }

    /// Writes `a[i].nlerp(b[i], t[i])` to `out[i]`.
    ///
    /// ```
    /// use putar::{batch::Batch, Quat};
    /// let a = [Quat::IDENTITY; 2];
    /// let b = [Quat::from_rotation_z(1.0); 2];
    /// let mut out = [Quat::IDENTITY; 2];
    /// Batch::best().nlerp_pairs_each(&a, &b, &[0.0, 1.0], &mut out).unwrap();
    /// assert!(out[1].abs_diff_eq(b[1], 1e-6));
    /// ```
    pub fn nlerp_pairs_each<T: BatchReal>(
        self,
        a: &[Quaternion<T>],
        b: &[Quaternion<T>],
        t: &[T],
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("nlerp_pairs_each: end quaternions vs start quaternions", a.len(), b.len())?;
        check_len("nlerp_pairs_each: parameters vs pairs", a.len(), t.len())?;
        check_len("nlerp_pairs_each: output slice vs inputs", a.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(
            |a: &[Quaternion<T>], b: &[Quaternion<T>], t: &[T], o: &mut [Quaternion<T>]| (k.nlerp_pairs_each)(
                a, b, t, o
            ),
            [a, b, t],
            out
        );
        Ok(())
    }

    /// Writes `a[i].slerp_fast(b[i], t)` to `out[i]`: the trig-free slerp (see
    /// [`Quaternion::slerp_fast`] for its error bound), t in [0, 1].
    ///
    /// ```
    /// use putar::{batch::Batch, Quat};
    /// let a = [Quat::IDENTITY; 9];
    /// let b = [Quat::from_rotation_y(1.0); 9];
    /// let mut out = [Quat::IDENTITY; 9];
    /// Batch::best().slerp_fast_pairs(&a, &b, 0.5, &mut out).unwrap();
    /// assert!(out[8].angle_between(Quat::from_rotation_y(0.5)) < 2e-6);
    /// ```
    pub fn slerp_fast_pairs<T: BatchReal>(
        self,
        a: &[Quaternion<T>],
        b: &[Quaternion<T>],
        t: T,
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("slerp_fast_pairs: end quaternions vs start quaternions", a.len(), b.len())?;
        check_len("slerp_fast_pairs: output slice vs inputs", a.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(
            |a: &[Quaternion<T>], b: &[Quaternion<T>], o: &mut [Quaternion<T>]| (k.slerp_fast_pairs)(
                a, b, t, o
            ),
            [a, b],
            out
        );
        Ok(())
    }

    /// Writes `a[i].slerp_fast(b[i], t[i])` to `out[i]`.
    ///
    /// ```
    /// use putar::{batch::Batch, Quat};
    /// let a = [Quat::IDENTITY; 2];
    /// let b = [Quat::from_rotation_y(1.0); 2];
    /// let mut out = [Quat::IDENTITY; 2];
    /// Batch::best().slerp_fast_pairs_each(&a, &b, &[0.25, 0.75], &mut out).unwrap();
    /// assert!(out[1].angle_between(Quat::from_rotation_y(0.75)) < 2e-6);
    /// ```
    pub fn slerp_fast_pairs_each<T: BatchReal>(
        self,
        a: &[Quaternion<T>],
        b: &[Quaternion<T>],
        t: &[T],
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("slerp_fast_pairs_each: end quaternions vs start quaternions", a.len(), b.len())?;
        check_len("slerp_fast_pairs_each: parameters vs pairs", a.len(), t.len())?;
        check_len("slerp_fast_pairs_each: output slice vs inputs", a.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(
            |a: &[Quaternion<T>], b: &[Quaternion<T>], t: &[T], o: &mut [Quaternion<T>]| {
                (k.slerp_fast_pairs_each)(a, b, t, o)
            },
            [a, b, t],
            out
        );
        Ok(())
    }

    /// Writes the rotation matrix of each (unit) quaternion, as [`Quaternion::to_mat3`].
    ///
    /// ```
    /// use putar::{batch::Batch, Mat3, Quat};
    /// let q = [Quat::IDENTITY; 4];
    /// let mut m = [Mat3::ZERO; 4];
    /// Batch::best().quats_to_mat3(&q, &mut m).unwrap();
    /// assert_eq!(m[3], Mat3::IDENTITY);
    /// ```
    pub fn quats_to_mat3<T: BatchReal>(
        self,
        q: &[Quaternion<T>],
        out: &mut [Matrix3<T>],
    ) -> Result<(), Error> {
        check_len("quats_to_mat3: output matrices vs quaternions", q.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(|q: &[Quaternion<T>], o: &mut [Matrix3<T>]| (k.to_mat3)(q, o), [q], out);
        Ok(())
    }

    /// Writes the unit quaternion of each rotation matrix, as [`Quaternion::from_mat3`]
    /// (Shepperd's method; precondition: rotation matrices).
    ///
    /// ```
    /// use putar::{batch::Batch, Mat3, Quat};
    /// let m = [Quat::from_rotation_x(2.0).to_mat3(); 3];
    /// let mut q = [Quat::IDENTITY; 3];
    /// Batch::best().mat3_to_quats(&m, &mut q).unwrap();
    /// assert!(q[2].rotation_eq(Quat::from_rotation_x(2.0), 1e-5));
    /// ```
    pub fn mat3_to_quats<T: BatchReal>(
        self,
        m: &[Matrix3<T>],
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("mat3_to_quats: output quaternions vs matrices", m.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(|m: &[Matrix3<T>], o: &mut [Quaternion<T>]| (k.from_mat3)(m, o), [m], out);
        Ok(())
    }

    /// Writes `Quaternion::from_euler(seq, angles[i])` to `out[i]`: Euler angles (radians, in
    /// the order of the sequence's letters) to quaternions.
    ///
    /// ```
    /// use putar::{batch::Batch, EulerSeq, Quat};
    /// let angles = [[0.1f32, 0.2, 0.3]; 10];
    /// let mut q = [Quat::IDENTITY; 10];
    /// Batch::best().euler_to_quats(EulerSeq::XYZ, &angles, &mut q).unwrap();
    /// assert!(q[9].abs_diff_eq(Quat::from_euler(EulerSeq::XYZ, [0.1, 0.2, 0.3]), 1e-6));
    /// ```
    pub fn euler_to_quats<T: BatchReal>(
        self,
        seq: EulerSeq,
        angles: &[[T; 3]],
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("euler_to_quats: output quaternions vs angle triples", angles.len(), out.len())?;
        let k = T::kernels(self.backend);
        split_run!(|a: &[[T; 3]], o: &mut [Quaternion<T>]| (k.euler_to_quats)(seq, a, o), [angles], out);
        Ok(())
    }

    /// Writes `q[i].to_euler(seq).0` to `out[i]` and returns how many of the quaternions were
    /// in gimbal lock (`to_euler(seq).1`): quaternions to Euler angles (radians, in the order
    /// of the sequence's letters), with [`Quaternion::to_euler`]'s ranges, lock convention
    /// (third angle 0) and NaN handling. The SIMD paths agree with the scalar one within
    /// 4·π·1e-16 rad (f64) / 4·π·6e-8 rad (f32) (a few ulp of π), take the same lock decisions
    /// and give bit-identical angles for the quaternions in gimbal lock.
    ///
    /// ```
    /// use putar::{batch::Batch, DQuat, EulerSeq};
    /// let q = [DQuat::from_euler(EulerSeq::ZXZ, [0.4, 1.2, -2.0]); 9];
    /// let mut angles = [[0.0; 3]; 9];
    /// let locked = Batch::best().quats_to_euler(EulerSeq::ZXZ, &q, &mut angles).unwrap();
    /// assert_eq!(locked, 0);
    /// assert!((angles[8][0] - 0.4).abs() < 1e-15 && (angles[8][2] + 2.0).abs() < 1e-15);
    /// ```
    pub fn quats_to_euler<T: BatchReal>(
        self,
        seq: EulerSeq,
        q: &[Quaternion<T>],
        out: &mut [[T; 3]],
    ) -> Result<usize, Error> {
        check_len("quats_to_euler: output angle triples vs quaternions", q.len(), out.len())?;
        Ok(euler::run_quats_to_euler(self.backend, seq, q, out))
    }

    /// Writes the slerp from `a` to `b` at parameter `t[i]` to `out[i]` (unit `a`, `b`; shortest
    /// path): `a * from_axis_angle(n, t[i] θ)`, normalized, where (n, θ ∈ [0, π]) is the axis
    /// and angle of `a⁻¹ b` — scipy's `Slerp` on one segment. One key pair sampled at many
    /// times; the SIMD paths agree with the scalar one within 1e-15 (f64) / 1e-6 (f32) times
    /// (1 + |t|) per component (for |t θ / 2| beyond 1e6 (f64) / 8192 (f32) the scalar path is used).
    ///
    /// ```
    /// use putar::{batch::Batch, DQuat};
    /// let (a, b) = (DQuat::IDENTITY, DQuat::from_rotation_z(1.0));
    /// let t = [0.0, 0.25, 0.5, 0.75, 1.0];
    /// let mut out = [DQuat::IDENTITY; 5];
    /// Batch::best().slerp_pair_at(a, b, &t, &mut out).unwrap();
    /// assert!(out[2].abs_diff_eq(DQuat::from_rotation_z(0.5), 1e-15));
    /// assert!(out[4].abs_diff_eq(b, 1e-15));
    /// ```
    pub fn slerp_pair_at<T: BatchReal>(
        self,
        a: Quaternion<T>,
        b: Quaternion<T>,
        t: &[T],
        out: &mut [Quaternion<T>],
    ) -> Result<(), Error> {
        check_len("slerp_pair_at: output quaternions vs parameters", t.len(), out.len())?;
        sample::run_slerp_pair(self.backend, a, b, t, out);
        Ok(())
    }
}

/// [`Batch::rotate_vectors`] on the best backend.
///
/// ```
/// use putar::{batch, Quat, Vec3};
/// let mut v = [Vec3::Z; 10];
/// batch::rotate_vectors(Quat::IDENTITY, &mut v);
/// assert_eq!(v[9], Vec3::Z);
/// ```
pub fn rotate_vectors<T: BatchReal>(q: Quaternion<T>, v: &mut [Vector3<T>]) {
    Batch::best().rotate_vectors(q, v)
}

/// [`Batch::rotate_vectors_into`] on the best backend.
///
/// ```
/// use putar::{batch, Quat, Vec3};
/// let mut out = [Vec3::ZERO; 2];
/// batch::rotate_vectors_into(Quat::IDENTITY, &[Vec3::X, Vec3::Y], &mut out).unwrap();
/// assert_eq!(out, [Vec3::X, Vec3::Y]);
/// ```
pub fn rotate_vectors_into<T: BatchReal>(
    q: Quaternion<T>,
    v: &[Vector3<T>],
    out: &mut [Vector3<T>],
) -> Result<(), Error> {
    Batch::best().rotate_vectors_into(q, v, out)
}

/// [`Batch::rotate_each`] on the best backend.
///
/// ```
/// use putar::{batch, Quat, Vec3};
/// let mut out = [Vec3::ZERO; 1];
/// batch::rotate_each(&[Quat::IDENTITY], &[Vec3::X], &mut out).unwrap();
/// assert_eq!(out[0], Vec3::X);
/// ```
pub fn rotate_each<T: BatchReal>(
    q: &[Quaternion<T>],
    v: &[Vector3<T>],
    out: &mut [Vector3<T>],
) -> Result<(), Error> {
    Batch::best().rotate_each(q, v, out)
}

/// [`Batch::mul_pairs`] on the best backend.
///
/// ```
/// use putar::{batch, Quat};
/// let mut out = [Quat::ZERO; 1];
/// batch::mul_pairs(&[Quat::IDENTITY], &[Quat::IDENTITY], &mut out).unwrap();
/// assert_eq!(out[0], Quat::IDENTITY);
/// ```
pub fn mul_pairs<T: BatchReal>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    out: &mut [Quaternion<T>],
) -> Result<(), Error> {
    Batch::best().mul_pairs(a, b, out)
}

/// [`Batch::slerp_pairs`] on the best backend.
///
/// ```
/// use putar::{batch, Quat};
/// let mut out = [Quat::ZERO; 1];
/// batch::slerp_pairs(&[Quat::IDENTITY], &[Quat::IDENTITY], 0.3, &mut out).unwrap();
/// assert!(out[0].abs_diff_eq(Quat::IDENTITY, 1e-7));
/// ```
pub fn slerp_pairs<T: BatchReal>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: T,
    out: &mut [Quaternion<T>],
) -> Result<(), Error> {
    Batch::best().slerp_pairs(a, b, t, out)
}

/// [`Batch::slerp_pairs_each`] on the best backend.
///
/// ```
/// use putar::{batch, Quat};
/// let mut out = [Quat::ZERO; 1];
/// batch::slerp_pairs_each(&[Quat::IDENTITY], &[Quat::IDENTITY], &[0.3], &mut out).unwrap();
/// assert!(out[0].abs_diff_eq(Quat::IDENTITY, 1e-7));
/// ```
pub fn slerp_pairs_each<T: BatchReal>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: &[T],
    out: &mut [Quaternion<T>],
) -> Result<(), Error> {
    Batch::best().slerp_pairs_each(a, b, t, out)
}

/// [`Batch::nlerp_pairs`] on the best backend.
///
/// ```
/// use putar::{batch, Quat};
/// let mut out = [Quat::ZERO; 1];
/// batch::nlerp_pairs(&[Quat::IDENTITY], &[Quat::IDENTITY], 0.3, &mut out).unwrap();
/// assert!(out[0].abs_diff_eq(Quat::IDENTITY, 1e-7));
/// ```
pub fn nlerp_pairs<T: BatchReal>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: T,
    out: &mut [Quaternion<T>],
) -> Result<(), Error> {
    Batch::best().nlerp_pairs(a, b, t, out)
}

/// [`Batch::nlerp_pairs_each`] on the best backend.
///
/// ```
/// use putar::{batch, Quat};
/// let mut out = [Quat::ZERO; 1];
/// batch::nlerp_pairs_each(&[Quat::IDENTITY], &[Quat::IDENTITY], &[0.3], &mut out).unwrap();
/// assert!(out[0].abs_diff_eq(Quat::IDENTITY, 1e-7));
/// ```
pub fn nlerp_pairs_each<T: BatchReal>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: &[T],
    out: &mut [Quaternion<T>],
) -> Result<(), Error> {
    Batch::best().nlerp_pairs_each(a, b, t, out)
}

/// [`Batch::slerp_fast_pairs`] on the best backend.
///
/// ```
/// use putar::{batch, Quat};
/// let mut out = [Quat::ZERO; 1];
/// batch::slerp_fast_pairs(&[Quat::IDENTITY], &[Quat::IDENTITY], 0.3, &mut out).unwrap();
/// assert!(out[0].abs_diff_eq(Quat::IDENTITY, 1e-6));
/// ```
pub fn slerp_fast_pairs<T: BatchReal>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: T,
    out: &mut [Quaternion<T>],
) -> Result<(), Error> {
    Batch::best().slerp_fast_pairs(a, b, t, out)
}

/// [`Batch::slerp_fast_pairs_each`] on the best backend.
///
/// ```
/// use putar::{batch, Quat};
/// let mut out = [Quat::ZERO; 1];
/// batch::slerp_fast_pairs_each(&[Quat::IDENTITY], &[Quat::IDENTITY], &[0.3], &mut out).unwrap();
/// assert!(out[0].abs_diff_eq(Quat::IDENTITY, 1e-6));
/// ```
pub fn slerp_fast_pairs_each<T: BatchReal>(
    a: &[Quaternion<T>],
    b: &[Quaternion<T>],
    t: &[T],
    out: &mut [Quaternion<T>],
) -> Result<(), Error> {
    Batch::best().slerp_fast_pairs_each(a, b, t, out)
}

/// [`Batch::quats_to_mat3`] on the best backend.
///
/// ```
/// use putar::{batch, Mat3, Quat};
/// let mut m = [Mat3::ZERO; 1];
/// batch::quats_to_mat3(&[Quat::IDENTITY], &mut m).unwrap();
/// assert_eq!(m[0], Mat3::IDENTITY);
/// ```
pub fn quats_to_mat3<T: BatchReal>(q: &[Quaternion<T>], out: &mut [Matrix3<T>]) -> Result<(), Error> {
    Batch::best().quats_to_mat3(q, out)
}

/// [`Batch::mat3_to_quats`] on the best backend.
///
/// ```
/// use putar::{batch, Mat3, Quat};
/// let mut q = [Quat::ZERO; 1];
/// batch::mat3_to_quats(&[Mat3::IDENTITY], &mut q).unwrap();
/// assert_eq!(q[0], Quat::IDENTITY);
/// ```
pub fn mat3_to_quats<T: BatchReal>(m: &[Matrix3<T>], out: &mut [Quaternion<T>]) -> Result<(), Error> {
    Batch::best().mat3_to_quats(m, out)
}

/// [`Batch::euler_to_quats`] on the best backend.
///
/// ```
/// use putar::{batch, EulerSeq, Quat};
/// let mut q = [Quat::ZERO; 1];
/// batch::euler_to_quats(EulerSeq::ZYX, &[[0.0f32; 3]], &mut q).unwrap();
/// assert!(q[0].abs_diff_eq(Quat::IDENTITY, 1e-7));
/// ```
pub fn euler_to_quats<T: BatchReal>(
    seq: EulerSeq,
    angles: &[[T; 3]],
    out: &mut [Quaternion<T>],
) -> Result<(), Error> {
    Batch::best().euler_to_quats(seq, angles, out)
}

/// [`Batch::quats_to_euler`] on the best backend.
///
/// ```
/// use putar::{batch, EulerSeq, Quat};
/// let mut angles = [[1.0f32; 3]; 1];
/// assert_eq!(batch::quats_to_euler(EulerSeq::XYZ, &[Quat::IDENTITY], &mut angles).unwrap(), 0);
/// assert_eq!(angles[0], [0.0; 3]);
/// ```
pub fn quats_to_euler<T: BatchReal>(
    seq: EulerSeq,
    q: &[Quaternion<T>],
    out: &mut [[T; 3]],
) -> Result<usize, Error> {
    Batch::best().quats_to_euler(seq, q, out)
}

/// [`Batch::slerp_pair_at`] on the best backend.
///
/// ```
/// use putar::{batch, Quat};
/// let mut out = [Quat::IDENTITY; 1];
/// batch::slerp_pair_at(Quat::IDENTITY, Quat::from_rotation_x(1.0), &[0.5], &mut out).unwrap();
/// assert!(out[0].abs_diff_eq(Quat::from_rotation_x(0.5), 1e-6));
/// ```
pub fn slerp_pair_at<T: BatchReal>(
    a: Quaternion<T>,
    b: Quaternion<T>,
    t: &[T],
    out: &mut [Quaternion<T>],
) -> Result<(), Error> {
    Batch::best().slerp_pair_at(a, b, t, out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Quat, Vec3};
    use alloc::vec;
    use alloc::vec::Vec;

    /// Uniform numbers in [−1, 1) from a xorshift state (the bitwise kernel tests' inputs).
    fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || (crate::test_util::xorshift(&mut s) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }

    /// A unit quaternion (x, y, z, w) from four of `r`'s numbers, normalized in f64.
    fn random_unit(r: &mut impl FnMut() -> f64) -> [f64; 4] {
        let v = [r(), r(), r(), r()];
        let l = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        v.map(|x| x / l)
    }

    /// Elements per register of backend `b` for scalars of `size` bytes (0 for the scalar
    /// backend, which has no lane formulas).
    fn lanes_per_register(b: Backend, size: usize) -> usize {
        match b {
            Backend::Scalar => 0,
            Backend::Sse2 => 16 / size,
            Backend::Avx2 => 32 / size,
        }
    }

    /// True when `buf` still holds `fill` everywhere outside the output `off..off + n`.
    fn untouched<E: PartialEq>(buf: &[E], off: usize, n: usize, fill: &E) -> bool {
        buf[..off].iter().chain(&buf[off + n..]).all(|e| e == fill)
    }

    /// The streaming flag of a split call is set only while its pieces run: afterwards no
    /// thread of the pool (nor the caller) still has it, so later small calls keep ordinary
    /// stores; during a large call every piece sees it, during a small split call none does.
    #[cfg(feature = "rayon")]
    #[test]
    fn large_output_flag_is_scoped_to_the_split_call() {
        use core::sync::atomic::{AtomicUsize, Ordering};
        let flags = |large: bool| {
            let (seen, pieces) = (AtomicUsize::new(0), AtomicUsize::new(0));
            let n = if large {
                lanes::STREAM_MIN_BYTES / core::mem::size_of::<Vec3>() + 5
            } else {
                PARALLEL_MIN_LEN + 5
            };
            let v = vec![Vec3::X; n];
            let mut out = vec![Vec3::ZERO; n];
            let f = |_: &[Vec3], _: &mut [Vec3]| {
                pieces.fetch_add(1, Ordering::Relaxed);
                if piece_of_large_output() {
                    seen.fetch_add(1, Ordering::Relaxed);
                }
            };
            split_run!(f, [&v[..]], &mut out[..]);
            (seen.into_inner(), pieces.into_inner())
        };
        let (seen, pieces) = flags(true);
        assert!(pieces > 1);
        assert_eq!(seen, pieces);
        assert_eq!(flags(false).0, 0);
        assert!(!piece_of_large_output());
        assert!(rayon::broadcast(|_| piece_of_large_output()).iter().all(|f| !f));
    }

    /// A large split call whose last piece is shorter than the aligning scalar head: 3
    /// elements after whole chunks, at every start offset of the buffers (so every head length
    /// is needed somewhere). The short piece must be written by the scalar path, not split
    /// past its end.
    #[cfg(feature = "rayon")]
    #[test]
    fn large_split_with_a_tiny_last_piece_matches_scalar() {
        let chunks = (lanes::STREAM_MIN_BYTES / core::mem::size_of::<Vec3>()).div_ceil(PARALLEL_CHUNK);
        let n = chunks * PARALLEL_CHUNK + 3;
        let mut s = 0x9e37_79b9_u64;
        let mut next = move || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((s >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
        };
        let q: Vec<Quat> =
            (0..n + 16).map(|_| Quat::from_xyzw(next(), next(), next(), next()).normalize()).collect();
        let v: Vec<Vec3> = (0..n + 16).map(|_| Vec3::new(next(), next(), next())).collect();
        let scalar = Batch::scalar();
        let best = Batch::best();
        let mut want = vec![Vec3::ZERO; n];
        let mut got = vec![Vec3::ZERO; n + 16];
        let mut wq = vec![Quat::ZERO; n];
        let mut gq = vec![Quat::ZERO; n + 16];
        for off in 0..16 {
            let (qs, vs) = (&q[off..n + off], &v[off..n + off]);
            scalar.rotate_each(qs, vs, &mut want).unwrap();
            best.rotate_each(qs, vs, &mut got[off..n + off]).unwrap();
            assert!(
                want.iter().zip(&got[off..]).all(|(a, b)| a.abs_diff_eq(*b, 2e-6)),
                "rotate_each off={off}"
            );
            scalar.mul_pairs(qs, &q[..n], &mut wq).unwrap();
            best.mul_pairs(qs, &q[..n], &mut gq[off..n + off]).unwrap();
            assert!(wq.iter().zip(&gq[off..]).all(|(a, b)| a.abs_diff_eq(*b, 2e-6)), "mul_pairs off={off}");
        }
    }

    /// Outputs over 16 MB take the streaming-store path (after a scalar head that aligns the
    /// output to 32 bytes on AVX2, 16 on SSE2). The kernel tables are called directly, so the
    /// `rayon` split (which would cut the output into small pieces) does not hide the path.
    /// Starts 1 to 8 elements into the buffers give every head length (0 to 7 elements for
    /// vectors and matrices, whose sizes are 4 mod 8 bytes).
    #[test]
    fn large_outputs_with_streaming_stores_match_scalar() {
        let n = lanes::STREAM_MIN_BYTES / core::mem::size_of::<Vec3>() + 9;
        let mut s = 0x1234_5678_u64;
        let mut next = move || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((s >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
        };
        let q: Vec<Quat> =
            (0..n + 8).map(|_| Quat::from_xyzw(next(), next(), next(), next()).normalize()).collect();
        let r: Vec<Quat> =
            (0..n + 8).map(|_| Quat::from_xyzw(next(), next(), next(), next()).normalize()).collect();
        let v: Vec<Vec3> = (0..n + 8).map(|_| Vec3::new(next(), next(), next()) * 10.0).collect();
        let close_v = |a: &[Vec3], b: &[Vec3]| a.iter().zip(b).all(|(x, y)| x.abs_diff_eq(*y, 2e-5));
        let close_q = |a: &[Quat], b: &[Quat], e: f32| a.iter().zip(b).all(|(x, y)| x.abs_diff_eq(*y, e));
        let reference = f32::kernels(Backend::Scalar);
        for b in Backend::ALL.into_iter().filter(|b| b.is_available() && *b != Backend::Scalar) {
            let k = f32::kernels(b);
            for off in 1usize..=8 {
                let (qs, rs, vs) = (&q[off..n + off], &r[off..n + off], &v[off..n + off]);
                let mut want = vec![Vec3::ZERO; n];
                let mut got = vec![Vec3::ZERO; n + off];
                (reference.rotate_into)(q[0], vs, &mut want);
                (k.rotate_into)(q[0], vs, &mut got[off..]);
                assert!(close_v(&want, &got[off..]), "{} rotate_into off={off}", b.name());
                (reference.rotate_each)(qs, vs, &mut want);
                (k.rotate_each)(qs, vs, &mut got[off..]);
                assert!(close_v(&want, &got[off..]), "{} rotate_each off={off}", b.name());
                let mut wq = vec![Quat::ZERO; n];
                let mut gq = vec![Quat::ZERO; n + off];
                (reference.mul_pairs)(qs, rs, &mut wq);
                (k.mul_pairs)(qs, rs, &mut gq[off..]);
                assert!(close_q(&wq, &gq[off..], 2e-6), "{} mul_pairs off={off}", b.name());
                (reference.slerp_pairs)(qs, rs, 0.3, &mut wq);
                (k.slerp_pairs)(qs, rs, 0.3, &mut gq[off..]);
                assert!(close_q(&wq, &gq[off..], 4e-6), "{} slerp_pairs off={off}", b.name());
                (reference.nlerp_pairs)(qs, rs, 0.7, &mut wq);
                (k.nlerp_pairs)(qs, rs, 0.7, &mut gq[off..]);
                assert!(close_q(&wq, &gq[off..], 2e-6), "{} nlerp_pairs off={off}", b.name());
                // The element before the start is untouched.
                assert_eq!(gq[off - 1], Quat::ZERO);
                let mut wm = vec![crate::Mat3::ZERO; n];
                let mut gm = vec![crate::Mat3::ZERO; n + off];
                (reference.to_mat3)(qs, &mut wm);
                (k.to_mat3)(qs, &mut gm[off..]);
                assert!(
                    wm.iter().zip(&gm[off..]).all(|(x, y)| x.abs_diff_eq(*y, 2e-6)),
                    "{} to_mat3 off={off}",
                    b.name()
                );
                assert_eq!(gm[off - 1], crate::Mat3::ZERO);
            }
        }
    }

    /// `quats_to_mat3` on every backend gives, bit for bit, the scalar formulas for the
    /// elements the kernels have always given to the scalar path (a head up to the first
    /// 16-byte boundary of the output, and the tail after the last whole group from there)
    /// and the fused lane formulas for all others, whatever the start's alignment, so the
    /// 32-byte alignment of the stores and the pipelining change no bit. Lengths around the
    /// group sizes, every start phase of a 36- or 72-byte element, and edge inputs.
    #[cfg(feature = "std")]
    #[test]
    fn to_mat3_bits_follow_the_fixed_scalar_split() {
        macro_rules! check {
            ($t:ty) => {{
                type Q = crate::Quaternion<$t>;
                type M = crate::Matrix3<$t>;
                let flat = |m: &M| {
                    let (a, b, c) = (m.x_axis, m.y_axis, m.z_axis);
                    [a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]
                };
                // The lane formulas: fused on AVX2; SSE2 has no FMA, so its `mul_add` family
                // rounds the product first.
                let lanes = |q: &Q, fma: bool| -> [$t; 9] {
                    let ma = |a: $t, b: $t, c: $t| if fma { a.mul_add(b, c) } else { a * b + c };
                    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
                    let (x2, y2, z2) = (x + x, y + y, z + z);
                    let (one_yy, one_zz) = (1.0 - y * y2, 1.0 - z * z2);
                    let (wx, wy, wz) = (w * x2, w * y2, w * z2);
                    [
                        ma(-y, y2, one_zz),
                        ma(x, y2, wz),
                        ma(x, z2, -wy),
                        ma(x, y2, -wz),
                        ma(-x, x2, one_zz),
                        ma(y, z2, wx),
                        ma(x, z2, wy),
                        ma(y, z2, -wx),
                        ma(-x, x2, one_yy),
                    ]
                };
                let same = |a: $t, b: $t| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
                let mut r = uniform(0x9e37_79b9_7f4a_7c15);
                let edge: [$t; 8] = [
                    0.0,
                    -0.0,
                    <$t>::MIN_POSITIVE / 8.0,
                    1e30,
                    -1e30,
                    <$t>::NAN,
                    <$t>::INFINITY,
                    <$t>::NEG_INFINITY,
                ];
                let size = core::mem::size_of::<M>();
                for b in Backend::ALL.into_iter().filter(|b| b.is_available()) {
                    let n_lanes = lanes_per_register(b, core::mem::size_of::<$t>());
                    let k = <$t as BatchReal>::kernels(b);
                    for n in [0usize, 1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 1023, 1024] {
                        for off in 0..9 {
                            let q: Vec<Q> = (0..n)
                                .map(|i| {
                                    if i % 13 == 5 {
                                        let e = edge[(i / 13) % edge.len()];
                                        Q { x: e, y: 0.5, z: -0.5, w: 0.5 }
                                    } else {
                                        Q::from_array(random_unit(&mut r).map(|x| x as $t))
                                    }
                                })
                                .collect();
                            let fill = M::from_cols(crate::Vector3::X, crate::Vector3::X, crate::Vector3::X);
                            let mut buf = vec![fill; n + off + 1];
                            let out = &mut buf[off..off + n];
                            let addr = out.as_ptr() as usize;
                            (k.to_mat3)(&q, out);
                            let h = (0..4).find(|j| (addr + j * size) % 16 == 0).unwrap_or(0).min(n);
                            let t = if n_lanes == 0 { 0 } else { n - (n - h) % n_lanes };
                            for (i, (qi, mi)) in q.iter().zip(out.iter()).enumerate() {
                                let want = if n_lanes == 0 || i < h || i >= t {
                                    flat(&qi.to_mat3())
                                } else {
                                    lanes(qi, b == Backend::Avx2)
                                };
                                let got = flat(mi);
                                assert!(
                                    want.iter().zip(&got).all(|(a, b)| same(*a, *b)),
                                    "{} {} n={n} off={off} i={i}: {want:?} vs {got:?}",
                                    b.name(),
                                    stringify!($t)
                                );
                            }
                            assert!(untouched(&buf, off, n, &fill), "{} wrote outside", b.name());
                        }
                    }
                }
            }};
        }
        check!(f32);
        check!(f64);
    }

    /// `to_mat3`'s results do not depend on where the input starts: the f64 AVX2 loop loads
    /// its quaternions as 16-byte pieces (a load, a broadcast load and a blend), so every
    /// 8-byte phase of the input against 32 bytes is tried, against every phase of the
    /// output, bit for bit against the same call on a copy of the input at phase 0, and the
    /// values against the scalar matrices (within 4 ulp-ish: 1e-15 on unit quaternions).
    #[cfg(feature = "std")]
    #[test]
    fn to_mat3_results_do_not_depend_on_the_input_start() {
        type Q = crate::Quaternion<f64>;
        type M = crate::Matrix3<f64>;
        /// Quaternions after `P` f64 of padding in a 32-byte aligned block: the slice starts
        /// at byte 8·P mod 32.
        #[repr(C, align(32))]
        struct Placed<const P: usize> {
            _pad: [f64; P],
            q: [Q; 1100],
        }
        fn run<const P: usize>(src: &[Q], n: usize, out_off: usize, b: Backend) -> (usize, Vec<M>) {
            let mut placed = alloc::boxed::Box::new(Placed::<P> { _pad: [0.0; P], q: [Q::IDENTITY; 1100] });
            placed.q[..n].copy_from_slice(&src[..n]);
            let q = &placed.q[..n];
            let fill = M::from_cols(crate::Vector3::X, crate::Vector3::X, crate::Vector3::X);
            let mut buf = vec![fill; n + out_off + 1];
            (<f64 as BatchReal>::kernels(b).to_mat3)(q, &mut buf[out_off..out_off + n]);
            assert!(untouched(&buf, out_off, n, &fill), "{} wrote outside", b.name());
            (q.as_ptr() as usize % 32, buf[out_off..out_off + n].to_vec())
        }
        let bits = |m: &[M]| -> Vec<u64> {
            m.iter()
                .flat_map(|m| {
                    let (a, b, c) = (m.x_axis, m.y_axis, m.z_axis);
                    [a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z].map(f64::to_bits)
                })
                .collect()
        };
        let mut r = uniform(0x2545_f491_4f6c_dd1d);
        let src: Vec<Q> = (0..1100).map(|_| Q::from_array(random_unit(&mut r))).collect();
        for b in Backend::ALL.into_iter().filter(|b| b.is_available()) {
            for n in [0usize, 1, 7, 8, 9, 15, 16, 17, 1023, 1024] {
                for out_off in 0..4 {
                    let (p0, want) = run::<0>(&src, n, out_off, b);
                    assert_eq!(p0, 0);
                    for (i, (q, m)) in src.iter().zip(&want).enumerate() {
                        let e = q.to_mat3();
                        let d = (m.x_axis - e.x_axis).length()
                            + (m.y_axis - e.y_axis).length()
                            + (m.z_axis - e.z_axis).length();
                        assert!(d < 1e-15, "{} n={n} out_off={out_off} i={i}: off by {d}", b.name());
                    }
                    let others = [
                        run::<1>(&src, n, out_off, b),
                        run::<2>(&src, n, out_off, b),
                        run::<3>(&src, n, out_off, b),
                    ];
                    for (k, (p, got)) in others.iter().enumerate() {
                        assert_eq!(*p, 8 * (k + 1), "input phase");
                        assert!(
                            bits(got) == bits(&want),
                            "{} n={n} out_off={out_off}: input at phase {p} changed bits",
                            b.name()
                        );
                    }
                }
            }
        }
    }

    /// `rotate_each` on every backend gives, bit for bit, the lane formulas (fused on AVX2,
    /// unfused on SSE2) for the whole groups from the start and the scalar formulas for the
    /// rest, whatever the output's alignment (the aligned head and leftover go through padded
    /// groups, the same lane formulas), and writes nothing outside the output. Lengths around
    /// the group sizes, every start phase of a 12- or 24-byte vector, edge inputs.
    #[cfg(feature = "std")]
    #[test]
    fn rotate_each_bits_follow_the_whole_groups() {
        macro_rules! check {
            ($t:ty) => {{
                type Q = crate::Quaternion<$t>;
                type V = crate::Vector3<$t>;
                let lanes = |q: &Q, v: &V, fma: bool| -> [$t; 3] {
                    let ma = |a: $t, b: $t, c: $t| if fma { a.mul_add(b, c) } else { a * b + c };
                    let (qx, qy, qz, qw) = (q.x, q.y, q.z, q.w);
                    let (vx, vy, vz) = (v.x, v.y, v.z);
                    let tx = ma(qy, vz, -(qz * vy)) * 2.0;
                    let ty = ma(qz, vx, -(qx * vz)) * 2.0;
                    let tz = ma(qx, vy, -(qy * vx)) * 2.0;
                    let cx = ma(qy, tz, -(qz * ty));
                    let cy = ma(qz, tx, -(qx * tz));
                    let cz = ma(qx, ty, -(qy * tx));
                    [ma(qw, tx, vx) + cx, ma(qw, ty, vy) + cy, ma(qw, tz, vz) + cz]
                };
                let same = |a: $t, b: $t| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
                let mut r = uniform(0x2545_f491_4f6c_dd1d);
                let edge: [$t; 8] = [
                    0.0,
                    -0.0,
                    <$t>::MIN_POSITIVE / 8.0,
                    1e30,
                    -1e30,
                    <$t>::NAN,
                    <$t>::INFINITY,
                    <$t>::NEG_INFINITY,
                ];
                let reference = <$t as BatchReal>::kernels(Backend::Scalar);
                for b in Backend::ALL.into_iter().filter(|b| b.is_available()) {
                    let n_lanes = lanes_per_register(b, core::mem::size_of::<$t>());
                    let k = <$t as BatchReal>::kernels(b);
                    for n in [0usize, 1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 1023, 1024] {
                        for off in 0..9 {
                            let q: Vec<Q> =
                                (0..n).map(|_| Q::from_array(random_unit(&mut r).map(|x| x as $t))).collect();
                            let v: Vec<V> = (0..n)
                                .map(|i| {
                                    let e = edge[(i / 11) % edge.len()];
                                    let x = if i % 11 == 3 { e } else { (r() * 10.0) as $t };
                                    V::new(x, (r() * 10.0) as $t, (r() * 10.0) as $t)
                                })
                                .collect();
                            let fill = V::new(7.0, 7.0, 7.0);
                            let mut buf = vec![fill; n + off + 1];
                            (k.rotate_each)(&q, &v, &mut buf[off..off + n]);
                            let t = if n_lanes == 0 { 0 } else { n - n % n_lanes };
                            for i in 0..n {
                                let want = if i < t {
                                    lanes(&q[i], &v[i], b == Backend::Avx2)
                                } else {
                                    let mut w = [V::ZERO];
                                    (reference.rotate_each)(&q[i..i + 1], &v[i..i + 1], &mut w);
                                    [w[0].x, w[0].y, w[0].z]
                                };
                                let g = buf[off + i];
                                let got = [g.x, g.y, g.z];
                                assert!(
                                    want.iter().zip(&got).all(|(a, b)| same(*a, *b)),
                                    "{} {} n={n} off={off} i={i}: {want:?} vs {got:?}",
                                    b.name(),
                                    stringify!($t)
                                );
                            }
                            assert!(untouched(&buf, off, n, &fill), "{} wrote outside", b.name());
                        }
                    }
                }
            }};
        }
        check!(f32);
        check!(f64);
    }
}
