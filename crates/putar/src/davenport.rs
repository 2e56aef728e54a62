//! Davenport angles: rotations about three arbitrary axes with axis 1 ⊥ axis 2 and
//! axis 2 ⊥ axis 3 (Euler angles are the case of coordinate axes). The decomposition is
//! Bernardes & Viollet's (2022) quaternion method, the one scipy's `as_davenport` uses: the
//! quaternion is turned by λ about the middle axis (λ = the angle from axis 1 to axis 3 about
//! axis 2), after which the general problem reduces to the proper-Euler one.

use crate::{Error, Quaternion, Real, Vector3};

/// Middle angles within this distance (radians) of 0 or π count as gimbal lock (scipy's 1e-7).
const GIMBAL_EPS: f64 = 1e-7;

impl<T: Real> Quaternion<T> {
    /// The rotation of successive turns by `angles[i]` about unit `axes[i]` (1 to 3 of them).
    /// Extrinsic (`extrinsic = true`): the turns are about fixed axes, the first applied first
    /// (q = q₃ q₂ q₁); intrinsic: about the moving axes (q = q₁ q₂ q₃). Extra entries of the
    /// longer slice are ignored. Precondition: unit axes (see [`Quaternion::try_from_davenport`]).
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_davenport(&[DVec3::Z, DVec3::X, DVec3::Z], &[0.1, 0.2, 0.3], false);
    /// let e = DQuat::from_rotation_z(0.1) * DQuat::from_rotation_x(0.2) * DQuat::from_rotation_z(0.3);
    /// assert!(q.abs_diff_eq(e, 1e-15));
    /// ```
    pub fn from_davenport(axes: &[Vector3<T>], angles: &[T], extrinsic: bool) -> Self {
        let mut q = Self::IDENTITY;
        for (axis, &angle) in axes.iter().zip(angles) {
            let qi = Self::from_rotation_vector(*axis * angle);
            q = if extrinsic { qi * q } else { q * qi };
        }
        q
    }

    /// Checked [`Quaternion::from_davenport`]: normalizes the axes and rejects 0 or more than 3
    /// axes or a different number of angles ([`Error::LengthMismatch`]), zero or non-finite
    /// axes ([`Error::ZeroLength`], [`Error::NonFinite`]) and consecutive axes that are not
    /// orthogonal (|a·b| > 1e-7 after normalization; [`Error::OutOfRange`]).
    ///
    /// ```
    /// use putar::{DQuat, DVec3, Error};
    /// let bad = DQuat::try_from_davenport(&[DVec3::Z, DVec3::new(0.0, 1.0, 1.0)], &[0.0, 0.0], true);
    /// assert!(matches!(bad, Err(Error::OutOfRange { .. })));
    /// ```
    pub fn try_from_davenport(axes: &[Vector3<T>], angles: &[T], extrinsic: bool) -> Result<Self, Error> {
        if axes.is_empty() || axes.len() > 3 {
            return Err(Error::LengthMismatch {
                what: "Davenport axes (1 to 3)",
                expected: 3,
                found: axes.len(),
            });
        }
        if angles.len() != axes.len() {
            return Err(Error::LengthMismatch {
                what: "Davenport angles",
                expected: axes.len(),
                found: angles.len(),
            });
        }
        let mut unit = [Vector3::ZERO; 3];
        for (u, a) in unit.iter_mut().zip(axes) {
            *u = a.try_normalize()?;
        }
        check_orthogonal(&unit[..axes.len()])?;
        Ok(Self::from_davenport(&unit[..axes.len()], angles, extrinsic))
    }

    /// Davenport angles of the rotation about unit `axes` (axis 1 ⊥ axis 2 ⊥ axis 3), in the
    /// order of the axes, with `true` when gimbal lock was met.
    ///
    /// Ranges (scipy's): first and third angle in [−π, π); the middle one in [λ − π, λ] ∩
    /// [−π, π) wrapped, where λ ∈ [0, π] is the angle from axis 1 to axis 3 (λ = π/2 gives the
    /// Tait–Bryan range [−π/2, π/2]). At gimbal lock the third angle is set to 0 and the first
    /// carries the whole rotation. The rotation is reproduced by [`Quaternion::from_davenport`].
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let axes = [DVec3::X, DVec3::Y, DVec3::new(0.6, 0.0, 0.8)];
    /// let q = DQuat::from_davenport(&axes, &[0.3, -0.4, 1.0], true);
    /// let (a, lock) = q.to_davenport(axes, true);
    /// assert!(!lock);
    /// assert!(DQuat::from_davenport(&axes, &a, true).rotation_eq(q, 1e-12));
    /// ```
    pub fn to_davenport(self, axes: [Vector3<T>; 3], extrinsic: bool) -> ([T; 3], bool) {
        let q = self.cast::<f64>();
        let ax = axes.map(|a| a.cast::<f64>());
        // Work in the extrinsic form: intrinsic a-b-c is extrinsic c-b-a.
        let (n1, mut n2, n3) = if extrinsic { (ax[0], ax[1], ax[2]) } else { (ax[2], ax[1], ax[0]) };
        let mut nc = n1.cross(n2);
        let mut lambda = n3.dot(nc).atan2(n3.dot(n1));
        let flipped = lambda < 0.0;
        if flipped {
            n2 = -n2;
            nc = -nc;
            lambda = -lambda;
        }
        let (s, c) = (lambda * 0.5).sin_cos();
        let qt = Quaternion::from_scalar_vector(c, n2 * s) * q;
        let v = qt.xyz();
        let (a, b, cc, d) = (qt.w, v.dot(n1), v.dot(n2), v.dot(nc));
        let middle = 2.0 * cc.hypot(d).atan2(a.hypot(b));
        let half_sum = b.atan2(a);
        let half_diff = d.atan2(cc);
        let lock_zero = middle.abs() <= GIMBAL_EPS;
        let lock_pi = (middle - core::f64::consts::PI).abs() <= GIMBAL_EPS;
        let mut out = [0.0f64; 3];
        if lock_zero || lock_pi {
            // Only the sum (or difference) of the outer angles is defined: it goes into the
            // first output angle and the third is 0.
            out[0] =
                if lock_zero { 2.0 * half_sum } else { 2.0 * half_diff * if extrinsic { -1.0 } else { 1.0 } };
        } else {
            let (first, third) = if extrinsic { (0, 2) } else { (2, 0) };
            out[first] = half_sum - half_diff;
            out[third] = half_sum + half_diff;
        }
        out[1] = middle - lambda;
        let mut out = out.map(wrap);
        if flipped {
            out[1] = -out[1];
        }
        (out.map(T::from_f64), lock_zero || lock_pi)
    }
}

/// (x + π) mod 2π − π with a floored modulus: the result is in [−π, π).
fn wrap(x: f64) -> f64 {
    let tau = core::f64::consts::TAU;
    let y = x + core::f64::consts::PI;
    let r = y - tau * (y / tau).floor();
    // Rounding in the floor can leave r == τ; fold it to 0.
    let r = if r >= tau { r - tau } else { r };
    r - core::f64::consts::PI
}

fn check_orthogonal<T: Real>(unit: &[Vector3<T>]) -> Result<(), Error> {
    for w in unit.windows(2) {
        let d = w[0].dot(w[1]).to_f64();
        if !(d.abs() <= 1e-7) {
            return Err(Error::OutOfRange {
                what: "dot product of consecutive Davenport axes",
                value: d,
                expected: "0 (consecutive axes must be orthogonal)",
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::{DQuat, DVec3, EulerSeq};

    fn lcg(s: &mut u64) -> f64 {
        *s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((*s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    #[test]
    fn round_trip_for_random_axes_and_rotations() {
        let mut s = 11u64;
        for _ in 0..500 {
            let n1 = DVec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)).normalize();
            let n2 = n1.any_orthonormal();
            let phi = lcg(&mut s) * 3.0;
            // axis 3 ⊥ n2: a combination of n1 and n1 × n2.
            let n3 = n1 * phi.cos() + n1.cross(n2) * phi.sin();
            let q = DQuat::from_xyzw(lcg(&mut s), lcg(&mut s), lcg(&mut s), lcg(&mut s)).normalize();
            for extrinsic in [true, false] {
                let (a, lock) = q.to_davenport([n1, n2, n3], extrinsic);
                assert!(!lock);
                let back = DQuat::from_davenport(&[n1, n2, n3], &a, extrinsic);
                assert!(back.rotation_eq(q, 1e-10), "{q:?} {a:?} {back:?}");
                assert!(a.iter().all(|x| (-core::f64::consts::PI..core::f64::consts::PI).contains(x)));
            }
        }
    }

    #[test]
    fn coordinate_axes_agree_with_euler() {
        let mut s = 5u64;
        for _ in 0..200 {
            let q = DQuat::from_xyzw(lcg(&mut s), lcg(&mut s), lcg(&mut s), lcg(&mut s)).normalize();
            let (d, _) = q.to_davenport([DVec3::X, DVec3::Y, DVec3::Z], true);
            let (e, _) = q.to_euler(
                EulerSeq::try_new([crate::Axis::X, crate::Axis::Y, crate::Axis::Z], false).unwrap(),
            );
            for k in 0..3 {
                assert!((d[k] - e[k]).abs() < 1e-12, "{d:?} vs {e:?}");
            }
        }
    }

    #[test]
    fn gimbal_lock_sets_third_angle_to_zero() {
        let axes = [DVec3::Z, DVec3::X, DVec3::Z];
        let q = DQuat::from_davenport(&axes, &[0.4, 0.0, 0.3], true);
        let (a, lock) = q.to_davenport(axes, true);
        assert!(lock && a[2] == 0.0);
        assert!((a[0] - 0.7).abs() < 1e-12);
        assert!(DQuat::from_davenport(&axes, &a, true).rotation_eq(q, 1e-12));
    }

    #[test]
    fn checked_constructor_rejects_bad_axes() {
        assert!(DQuat::try_from_davenport(&[DVec3::ZERO], &[1.0], true).is_err());
        assert!(DQuat::try_from_davenport(&[DVec3::X, DVec3::Y], &[1.0], true).is_err());
        assert!(DQuat::try_from_davenport(&[], &[], true).is_err());
        let q = DQuat::try_from_davenport(&[DVec3::X * 2.0], &[0.5], true).unwrap();
        assert!(q.abs_diff_eq(DQuat::from_rotation_x(0.5), 1e-15));
    }
}
