//! Views of flat scalar slices (`[x, y, z, x, y, z, …]`, `[x, y, z, w, …]`) as slices of
//! vectors and quaternions, without copying.
#![allow(unsafe_code)]

use crate::{Error, Quaternion, Real, Vector3};

fn check_multiple(what: &'static str, len: usize, k: usize) -> Result<(), Error> {
    if len % k == 0 {
        Ok(())
    } else {
        Err(Error::LengthMismatch { what, expected: len - len % k + k, found: len })
    }
}

/// A flat `[x, y, z, x, y, z, …]` slice as a slice of vectors; [`Error::LengthMismatch`] when
/// the length is not a multiple of 3 (`expected` is the next multiple).
///
/// ```
/// let flat = [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0];
/// let v = putar::batch::vec3s_from_flat(&flat).unwrap();
/// assert_eq!(v[1], putar::Vec3::new(4.0, 5.0, 6.0));
/// assert!(putar::batch::vec3s_from_flat(&flat[..4]).is_err());
/// ```
pub fn vec3s_from_flat<T: Real>(flat: &[T]) -> Result<&[Vector3<T>], Error> {
    check_multiple("flat xyz slice: length must be a multiple of 3", flat.len(), 3)?;
    // SAFETY: Vector3<T> is repr(C) with three T fields, so it has T's alignment and size 3·T
    // with no padding; the length is a multiple of 3 (checked) and the borrow is carried over.
    Ok(unsafe { core::slice::from_raw_parts(flat.as_ptr() as *const Vector3<T>, flat.len() / 3) })
}

/// Mutable form of [`vec3s_from_flat`].
///
/// ```
/// use putar::{batch, Quat};
/// let mut flat = [1.0f32, 0.0, 0.0];
/// batch::rotate_vectors(Quat::from_rotation_z(core::f32::consts::FRAC_PI_2), batch::vec3s_from_flat_mut(&mut flat).unwrap());
/// assert!((flat[1] - 1.0).abs() < 1e-6);
/// ```
pub fn vec3s_from_flat_mut<T: Real>(flat: &mut [T]) -> Result<&mut [Vector3<T>], Error> {
    check_multiple("flat xyz slice: length must be a multiple of 3", flat.len(), 3)?;
    // SAFETY: as in `vec3s_from_flat`; the exclusive borrow is carried over.
    Ok(unsafe { core::slice::from_raw_parts_mut(flat.as_mut_ptr() as *mut Vector3<T>, flat.len() / 3) })
}

/// A flat `[x, y, z, w, …]` slice as a slice of quaternions; [`Error::LengthMismatch`] when
/// the length is not a multiple of 4.
///
/// ```
/// let flat = [0.0f64, 0.0, 0.0, 1.0];
/// assert_eq!(putar::batch::quats_from_flat(&flat).unwrap()[0], putar::DQuat::IDENTITY);
/// ```
pub fn quats_from_flat<T: Real>(flat: &[T]) -> Result<&[Quaternion<T>], Error> {
    check_multiple("flat xyzw slice: length must be a multiple of 4", flat.len(), 4)?;
    // SAFETY: Quaternion<T> is repr(C) with four T fields (x, y, z, w): T's alignment, size 4·T,
    // no padding; the length is a multiple of 4 (checked).
    Ok(unsafe { core::slice::from_raw_parts(flat.as_ptr() as *const Quaternion<T>, flat.len() / 4) })
}

/// Mutable form of [`quats_from_flat`].
///
/// ```
/// let mut flat = [0.0f32; 8];
/// let q = putar::batch::quats_from_flat_mut(&mut flat).unwrap();
/// q[1] = putar::Quat::IDENTITY;
/// assert_eq!(flat[7], 1.0);
/// ```
pub fn quats_from_flat_mut<T: Real>(flat: &mut [T]) -> Result<&mut [Quaternion<T>], Error> {
    check_multiple("flat xyzw slice: length must be a multiple of 4", flat.len(), 4)?;
    // SAFETY: as in `quats_from_flat`; the exclusive borrow is carried over.
    Ok(unsafe { core::slice::from_raw_parts_mut(flat.as_mut_ptr() as *mut Quaternion<T>, flat.len() / 4) })
}

/// `[[x, y, z]; n]` as `[Vector3; n]` (same layout), for the kernels' vector loads.
#[inline(always)]
pub(crate) fn arrays_as_vec3s<T: Real>(a: &[[T; 3]]) -> &[Vector3<T>] {
    // SAFETY: [T; 3] and the repr(C) Vector3<T> have the same size, alignment and field order.
    unsafe { core::slice::from_raw_parts(a.as_ptr() as *const Vector3<T>, a.len()) }
}
