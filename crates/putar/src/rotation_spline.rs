//! A rotation spline with continuous angular velocity and acceleration, cubic in the rotation
//! vector of each segment (the construction scipy's `RotationSpline` uses).
//!
//! Segment i runs from key i to key i+1; on it the rotation is `key_i * exp(r(τ))` with
//! r(τ) = c₀τ³ + c₁τ² + c₂τ (τ = t − tᵢ), r(0) = 0 and r(Δtᵢ) = the rotation vector of
//! key_i⁻¹ key_{i+1}. The angular rates at the interior keys solve a block-tridiagonal system
//! (iterated a few times for the non-linear term) that makes the angular acceleration
//! continuous; the end rates are the chord rates of the first and last segments.
//!
//! The kinematics used: ω = A⁻¹(r) ṙ and ṙ = A(r) ω with
//! A(r) = I + ½[r]× + k [r]×², k = (1 − (θ/2)cot(θ/2))/θ², and
//! A⁻¹(r) = I − k₁[r]× + k₂[r]×², k₁ = (1 − cos θ)/θ², k₂ = (θ − sin θ)/θ³ (θ = |r|).

use alloc::vec::Vec;

use crate::{Error, Matrix3, Quaternion, Real, Vector3};

/// Below this rotation angle the kinematic coefficients use their Taylor series.
const SMALL: f64 = 1e-4;
const MAX_ITER: usize = 10;
const TOL: f64 = 1e-9;

/// Cubic-in-rotation-vector spline through keyed rotations, C² in orientation.
///
/// ```
/// use putar::{DQuat, RotationSpline};
/// let keys = [DQuat::IDENTITY, DQuat::from_rotation_z(1.0), DQuat::from_rotation_z(1.5)];
/// let s = RotationSpline::try_new(&[0.0, 1.0, 3.0], &keys).unwrap();
/// assert!(s.rotation(1.0).rotation_eq(keys[1], 1e-12));
/// let mid = s.rotation(0.5);
/// assert!(mid.axis().z > 0.99 && mid.angle() > 0.0 && mid.angle() < 1.0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RotationSpline<T: Real> {
    times: Vec<T>,
    keys: Vec<Quaternion<T>>,
    /// Per segment: (c₀, c₁, c₂).
    coeffs: Vec<[Vector3<T>; 3]>,
}

fn skew<T: Real>(r: Vector3<T>) -> Matrix3<T> {
    Matrix3::from_rows([[T::ZERO, -r.z, r.y], [r.z, T::ZERO, -r.x], [-r.y, r.x, T::ZERO]])
}

fn eye<T: Real>() -> Matrix3<T> {
    Matrix3::IDENTITY
}

/// A(r): angular rate → derivative of the rotation vector.
fn rate_to_rotvec_dot<T: Real>(r: Vector3<T>) -> Matrix3<T> {
    let th = r.length();
    let k = if th.to_f64() > SMALL {
        (T::ONE - T::HALF * th / (T::HALF * th).tan()) / (th * th)
    } else {
        T::from_f64(1.0 / 12.0) + th * th / T::from_f64(720.0)
    };
    let s = skew(r);
    eye::<T>() + s * T::HALF + (s * s) * k
}

/// A⁻¹(r): derivative of the rotation vector → angular rate.
fn rotvec_dot_to_rate<T: Real>(r: Vector3<T>) -> Matrix3<T> {
    let th = r.length();
    let (k1, k2) = if th.to_f64() > SMALL {
        let (s, c) = th.sin_cos();
        ((T::ONE - c) / (th * th), (th - s) / (th * th * th))
    } else {
        let t2 = th * th;
        (T::HALF - t2 / T::from_f64(24.0), T::from_f64(1.0 / 6.0) - t2 / T::from_f64(120.0))
    };
    let s = skew(r);
    eye::<T>() - s * k1 + (s * s) * k2
}

/// The part of the angular acceleration that is quadratic in ṙ.
fn accel_nonlinear<T: Real>(r: Vector3<T>, rd: Vector3<T>) -> Vector3<T> {
    let th = r.length();
    let dp = r.dot(rd);
    let cp = r.cross(rd);
    let ccp = r.cross(cp);
    let dccp = rd.cross(cp);
    let (k1, k2, k3) = if th.to_f64() > SMALL {
        let (s, c) = th.sin_cos();
        let t2 = th * th;
        (
            (-th * s - T::TWO * (c - T::ONE)) / (t2 * t2),
            (-T::TWO * th + T::from_f64(3.0) * s - th * c) / (t2 * t2 * th),
            (th - s) / (t2 * th),
        )
    } else {
        let t2 = th * th;
        (
            T::from_f64(1.0 / 12.0) - t2 / T::from_f64(180.0),
            T::from_f64(-1.0 / 60.0) + t2 / T::from_f64(12604.0),
            T::from_f64(1.0 / 6.0) - t2 / T::from_f64(120.0),
        )
    };
    (cp * k1 + ccp * k2) * dp + dccp * k3
}

/// a⁻¹ b for unit a, grouped as (w_a v_b − w_b v_a) + v_b × v_a so that equal keys give exactly
/// the identity (the plain Hamilton product leaves ~1e-17 there, which a constant-attitude
/// spline would turn into a spurious angular rate).
fn relative<T: Real>(a: Quaternion<T>, b: Quaternion<T>) -> Quaternion<T> {
    let (va, vb) = (a.xyz(), b.xyz());
    let v = (vb * a.w - va * b.w) + vb.cross(va);
    Quaternion::from_scalar_vector(a.w * b.w + va.dot(vb), v)
}

fn inv3<T: Real>(m: &Matrix3<T>) -> Matrix3<T> {
    m.try_inverse().unwrap_or(Matrix3::from_cols(
        Vector3::splat(T::NAN),
        Vector3::splat(T::NAN),
        Vector3::splat(T::NAN),
    ))
}

impl<T: Real> RotationSpline<T> {
    /// Builds the spline through `keys` at strictly increasing `times`.
    ///
    /// Errors: [`Error::LengthMismatch`] for fewer than 2 keys or a different number of times,
    /// [`Error::NonFinite`] for NaN/∞ times or keys, [`Error::NotIncreasing`] when the times are
    /// not strictly increasing.
    ///
    /// ```
    /// use putar::{DQuat, Error, RotationSpline};
    /// let k = [DQuat::IDENTITY, DQuat::IDENTITY];
    /// assert!(matches!(RotationSpline::try_new(&[1.0, 1.0], &k), Err(Error::NotIncreasing { .. })));
    /// ```
    pub fn try_new(times: &[T], keys: &[Quaternion<T>]) -> Result<Self, Error> {
        let n = keys.len();
        if n < 2 {
            return Err(Error::LengthMismatch {
                what: "rotation spline: number of keys (at least 2)",
                expected: 2,
                found: n,
            });
        }
        if times.len() != n {
            return Err(Error::LengthMismatch {
                what: "rotation spline: number of times",
                expected: n,
                found: times.len(),
            });
        }
        if times.iter().any(|t| !t.is_finite()) || keys.iter().any(|q| !q.is_finite()) {
            return Err(Error::NonFinite { what: "rotation spline times or keys" });
        }
        for i in 1..n {
            if !(times[i] > times[i - 1]) {
                return Err(Error::NotIncreasing { what: "rotation spline times", index: i });
            }
        }
        let keys: Vec<Quaternion<T>> = keys.iter().map(|q| q.normalize()).collect();
        let dt: Vec<T> = (1..n).map(|i| times[i] - times[i - 1]).collect();
        let rv: Vec<Vector3<T>> =
            (0..n - 1).map(|i| relative(keys[i], keys[i + 1]).to_rotation_vector()).collect();
        // rates[i]: angular rate at key i. Key 0 takes the first chord rate, key i ≥ 1 starts
        // from the chord rate of the segment ending there (the last key keeps it).
        let mut rates: Vec<Vector3<T>> = alloc::vec![rv[0] / dt[0]];
        rates.extend((0..n - 1).map(|i| rv[i] / dt[i]));
        if n > 2 {
            Self::solve_rates(&dt, &rv, &mut rates);
        }
        let coeffs = (0..n - 1)
            .map(|i| {
                let h = dt[i];
                let w0 = rates[i];
                let rd1 = rate_to_rotvec_dot(rv[i]) * rates[i + 1];
                let r = rv[i];
                let c0 = (r * -T::TWO + w0 * h + rd1 * h) / (h * h * h);
                let c1 = (r * T::from_f64(3.0) - w0 * (T::TWO * h) - rd1 * h) / (h * h);
                [c0, c1, w0]
            })
            .collect();
        Ok(Self { times: times.to_vec(), keys, coeffs })
    }

    /// Interior angular rates: block-tridiagonal solve (block Thomas; the system is block
    /// diagonally dominant for rotation vectors of angle ≤ π), iterated on the non-linear term.
    fn solve_rates(dt: &[T], rv: &[Vector3<T>], rates: &mut [Vector3<T>]) {
        let n = rates.len();
        let m = n - 2; // unknowns: rates[1..n-1]
        let a: Vec<Matrix3<T>> = rv.iter().map(|&r| rate_to_rotvec_dot(r)).collect();
        let ai: Vec<Matrix3<T>> = rv.iter().map(|&r| rotvec_dot_to_rate(r)).collect();
        let two = T::TWO;
        let six = T::from_f64(6.0);
        let four = T::from_f64(4.0);
        // Row j (0-based, for key j+1): lower 2A⁻¹(r_j)/dt_j · ω_j, diagonal 4(1/dt_j + 1/dt_{j+1}),
        // upper 2A(r_{j+1})/dt_{j+1} · ω_{j+2}; right side 6(r_j/dt_j² + r_{j+1}/dt_{j+1}²).
        let lower: Vec<Matrix3<T>> = (0..m).map(|j| ai[j] * (two / dt[j])).collect();
        let upper: Vec<Matrix3<T>> = (0..m).map(|j| a[j + 1] * (two / dt[j + 1])).collect();
        let diag: Vec<T> = (0..m).map(|j| four * (T::ONE / dt[j] + T::ONE / dt[j + 1])).collect();
        let mut b0: Vec<Vector3<T>> =
            (0..m).map(|j| (rv[j] / (dt[j] * dt[j]) + rv[j + 1] / (dt[j + 1] * dt[j + 1])) * six).collect();
        b0[0] -= lower[0] * rates[0];
        b0[m - 1] -= upper[m - 1] * rates[n - 1];
        for _ in 0..MAX_ITER {
            let rhs: Vec<Vector3<T>> =
                (0..m).map(|j| b0[j] - accel_nonlinear(rv[j], a[j] * rates[j + 1])).collect();
            // Block Thomas.
            let mut cp: Vec<Matrix3<T>> = Vec::with_capacity(m);
            let mut dp: Vec<Vector3<T>> = Vec::with_capacity(m);
            for j in 0..m {
                let d = Matrix3::from_diagonal(Vector3::splat(diag[j]));
                let (s, r) = if j == 0 {
                    (d, rhs[0])
                } else {
                    (d - lower[j] * cp[j - 1], rhs[j] - lower[j] * dp[j - 1])
                };
                let si = inv3(&s);
                cp.push(si * upper[j]);
                dp.push(si * r);
            }
            let mut x = alloc::vec![Vector3::ZERO; m];
            x[m - 1] = dp[m - 1];
            for j in (0..m - 1).rev() {
                x[j] = dp[j] - cp[j] * x[j + 1];
            }
            let mut converged = true;
            for j in 0..m {
                let old = rates[j + 1];
                let new = x[j];
                for k in 0..3 {
                    let delta = (new[k] - old[k]).abs().to_f64();
                    if !(delta < TOL * (1.0 + new[k].abs().to_f64())) {
                        converged = false;
                    }
                }
                rates[j + 1] = new;
            }
            if converged {
                break;
            }
        }
    }

    /// Segment index of `t` (times outside the range use the first or last segment, which
    /// then extrapolates) and the local time τ.
    fn locate(&self, t: T) -> (usize, T) {
        let n_seg = self.coeffs.len();
        let p = self.times.partition_point(|&x| x <= t);
        let i = p.saturating_sub(1).min(n_seg - 1);
        (i, t - self.times[i])
    }

    fn poly(&self, i: usize, tau: T) -> (Vector3<T>, Vector3<T>, Vector3<T>) {
        let [c0, c1, c2] = self.coeffs[i];
        let r = ((c0 * tau + c1) * tau + c2) * tau;
        let rd = (c0 * (T::from_f64(3.0) * tau) + c1 * T::TWO) * tau + c2;
        let rdd = c0 * (T::from_f64(6.0) * tau) + c1 * T::TWO;
        (r, rd, rdd)
    }

    /// The key times.
    ///
    /// ```
    /// use putar::{DQuat, RotationSpline};
    /// let s = RotationSpline::try_new(&[0.0, 2.0], &[DQuat::IDENTITY; 2]).unwrap();
    /// assert_eq!(s.times(), &[0.0, 2.0]);
    /// ```
    pub fn times(&self) -> &[T] {
        &self.times
    }

    /// The rotation at time `t` (outside the key range the end segments extrapolate).
    ///
    /// ```
    /// use putar::{DQuat, RotationSpline};
    /// let k = [DQuat::IDENTITY, DQuat::from_rotation_x(1.0)];
    /// let s = RotationSpline::try_new(&[0.0, 1.0], &k).unwrap();
    /// assert!(s.rotation(0.5).rotation_eq(DQuat::from_rotation_x(0.5), 1e-12));
    /// ```
    pub fn rotation(&self, t: T) -> Quaternion<T> {
        let (i, tau) = self.locate(t);
        let (r, _, _) = self.poly(i, tau);
        (self.keys[i] * Quaternion::from_rotation_vector(r)).normalize()
    }

    /// The angular velocity at time `t` in the body frame of the interpolated rotation
    /// (q(t)⁻¹ q(t + h) ≈ exp(ω h); scipy's convention ω = A⁻¹(r) ṙ).
    ///
    /// ```
    /// use putar::{DQuat, RotationSpline};
    /// let k = [DQuat::IDENTITY, DQuat::from_rotation_x(1.0)];
    /// let s = RotationSpline::try_new(&[0.0, 2.0], &k).unwrap();
    /// assert!((s.angular_rate(0.7).x - 0.5).abs() < 1e-12);
    /// ```
    pub fn angular_rate(&self, t: T) -> Vector3<T> {
        let (i, tau) = self.locate(t);
        let (r, rd, _) = self.poly(i, tau);
        rotvec_dot_to_rate(r) * rd
    }

    /// The angular acceleration at time `t` (A⁻¹(r) r̈ plus the term quadratic in ṙ).
    ///
    /// ```
    /// use putar::{DQuat, RotationSpline};
    /// let k = [DQuat::IDENTITY, DQuat::from_rotation_x(1.0)];
    /// let s = RotationSpline::try_new(&[0.0, 2.0], &k).unwrap();
    /// assert!(s.angular_acceleration(0.3).length() < 1e-12); // two keys: constant rate
    /// ```
    pub fn angular_acceleration(&self, t: T) -> Vector3<T> {
        let (i, tau) = self.locate(t);
        let (r, rd, rdd) = self.poly(i, tau);
        rotvec_dot_to_rate(r) * rdd + accel_nonlinear(r, rd)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{DQuat, DVec3};

    fn keys() -> (Vec<f64>, Vec<DQuat>) {
        let times = alloc::vec![0.0, 0.7, 1.5, 2.0, 3.2, 4.0];
        let mut s = 21u64;
        let mut r = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let keys = times.iter().map(|_| DQuat::from_xyzw(r(), r(), r(), r()).normalize()).collect();
        (times, keys)
    }

    #[test]
    fn interpolates_keys_and_is_c2() {
        let (times, keys) = keys();
        let s = RotationSpline::try_new(&times, &keys).unwrap();
        for (t, k) in times.iter().zip(&keys) {
            assert!(s.rotation(*t).rotation_eq(*k, 1e-10), "key at {t}");
        }
        let h = 1e-7;
        for &t in &times[1..times.len() - 1] {
            let (w0, w1) = (s.angular_rate(t - h), s.angular_rate(t + h));
            assert!((w0 - w1).length() < 1e-5, "rate jump at {t}: {w0:?} {w1:?}");
            let (a0, a1) = (s.angular_acceleration(t - h), s.angular_acceleration(t + h));
            assert!((a0 - a1).length() < 1e-4, "acceleration jump at {t}: {a0:?} {a1:?}");
        }
    }

    #[test]
    fn angular_rate_matches_finite_differences() {
        let (times, keys) = keys();
        let s = RotationSpline::try_new(&times, &keys).unwrap();
        let h = 1e-6;
        for &t in &[0.3, 1.1, 2.6, 3.9] {
            // ω = A⁻¹(r) ṙ is the body-frame rate: q(t)⁻¹ q(t + h) ≈ exp(ω h).
            let (i, tau) = s.locate(t);
            let (r0, _, _) = s.poly(i, tau);
            let (r1, _, _) = s.poly(i, tau + h);
            let d = (DQuat::from_rotation_vector(r0).conjugate() * DQuat::from_rotation_vector(r1))
                .to_rotation_vector()
                / h;
            assert!((d - s.angular_rate(t)).length() < 1e-5, "{d:?} vs {:?}", s.angular_rate(t));
        }
    }

    #[test]
    fn constant_attitude_and_errors() {
        let q = DQuat::from_rotation_y(0.3);
        let s = RotationSpline::try_new(&[0.0, 1.0, 2.0, 5.0], &[q; 4]).unwrap();
        assert!(s.rotation(3.3).rotation_eq(q, 1e-14));
        assert_eq!(s.angular_rate(3.3), DVec3::ZERO);
        assert_eq!(s.angular_acceleration(-1.0), DVec3::ZERO);
        let a = DQuat::from_rotation_vector(DVec3::ONE);
        assert_eq!(relative(a, a).xyz(), DVec3::ZERO);
        assert!(relative(a, q).rotation_eq(a.conjugate() * q, 1e-15));
        assert!(RotationSpline::try_new(&[0.0], &[q]).is_err());
        assert!(RotationSpline::try_new(&[0.0, 1.0], &[q; 3]).is_err());
        assert!(RotationSpline::try_new(&[0.0, f64::NAN], &[q; 2]).is_err());
        assert!(RotationSpline::try_new(&[1.0, 0.0], &[q; 2]).is_err());
    }
}
