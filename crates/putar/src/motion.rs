//! Rotations in motion: frame-rate-independent smoothing ([`damp`], [`smooth_damp`]), angular
//! velocity (quaternion derivative, exponential-map integration, velocity between two
//! orientations).
//!
//! Angular velocities are rotation vectors per second (axis × rad/s). Unless a function says
//! otherwise they are *world-frame* (spatial) angular velocities ω, for which
//! q̇ = ½ ω q (Hamilton product, ω as a pure quaternion); the *body-frame* velocity is
//! ω_b = q̄ ω q and q̇ = ½ q ω_b.

use crate::{Quaternion, Real, Vector3};

/// The fraction 1 − 2^(−dt/half_life) of the remaining way that [`damp`] covers in `dt`.
///
/// `half_life ≤ 0` gives 1 (snap), `dt ≤ 0` gives 0 (no motion). Two steps of `dt/2` cover
/// exactly the same fraction as one step of `dt`: (1 − f(dt/2))² = 1 − f(dt).
///
/// ```
/// let f = putar::motion::damp_factor(0.5f64, 0.5);
/// assert!((f - 0.5).abs() < 1e-15); // one half-life: halfway
/// ```
#[inline]
pub fn damp_factor<T: Real>(half_life: T, dt: T) -> T {
    if !(half_life > T::ZERO) {
        // Zero or negative half-life: snap. NaN: NaN.
        return if half_life.is_nan() || dt.is_nan() { T::NAN } else { T::ONE };
    }
    if !(dt > T::ZERO) {
        return if dt.is_nan() { T::NAN } else { T::ZERO };
    }
    let ln2 = T::from_f64(core::f64::consts::LN_2);
    T::ONE - (-(dt / half_life) * ln2).exp()
}

/// Frame-rate-independent exponential smoothing of a rotation towards `target`: slerp along the
/// shortest arc with t = 1 − 2^(−dt/half_life), so that after `half_life` seconds half of the
/// remaining angle is left, and stepping 1 × dt or n × dt/n lands on the same orientation
/// (while `target` stays put).
///
/// The step is computed as `current · exp(t · log(current⁻¹ target))` with an `atan2`-based
/// logarithm, which keeps small remaining angles accurate even in `f32` (an `acos`-based slerp
/// loses about half the digits there). `half_life ≤ 0` snaps to `target`; `dt ≤ 0` returns
/// `current`. The result is the representative nearest to `current` (it may be −target when
/// snapping). Precondition: unit inputs.
///
/// ```
/// use putar::{DQuat, motion::damp};
/// let target = DQuat::from_rotation_y(1.0);
/// let once = damp(DQuat::IDENTITY, target, 0.25, 0.5);
/// let mut twice = DQuat::IDENTITY;
/// for _ in 0..2 {
///     twice = damp(twice, target, 0.25, 0.25);
/// }
/// assert!(once.rotation_eq(twice, 1e-12));
/// // Two half-lives: a quarter of the angle is left.
/// assert!((once.angle_between(target) - 0.25).abs() < 1e-12);
/// ```
#[inline]
pub fn damp<T: Real>(current: Quaternion<T>, target: Quaternion<T>, half_life: T, dt: T) -> Quaternion<T> {
    let t = damp_factor(half_life, dt);
    toward(current, target, t)
}

/// `current · exp(t · log(current⁻¹ target))` on the shortest arc, accurate for small angles.
#[inline]
pub(crate) fn toward<T: Real>(current: Quaternion<T>, target: Quaternion<T>, t: T) -> Quaternion<T> {
    if t == T::ZERO {
        return current;
    }
    let delta = current.conjugate() * target;
    if t == T::ONE {
        return if delta.w < T::ZERO { -target } else { target };
    }
    let rv = delta.to_rotation_vector();
    (current * Quaternion::from_rotation_vector(rv * t)).normalize()
}

impl<T: Real> Quaternion<T> {
    /// Method form of [`damp`]: `self` smoothed towards `target` over `dt` seconds.
    ///
    /// ```
    /// use putar::DQuat;
    /// let q = DQuat::IDENTITY.damp(DQuat::from_rotation_z(1.0), 1.0, 1.0);
    /// assert!((q.angle_between(DQuat::from_rotation_z(1.0)) - 0.5).abs() < 1e-12);
    /// ```
    #[inline]
    pub fn damp(self, target: Self, half_life: T, dt: T) -> Self {
        damp(self, target, half_life, dt)
    }
}

/// Critically damped spring towards `target` (frame-rate independent, shortest path), with the
/// angular velocity kept in `velocity` between calls (start it at zero). `smooth_time` is the
/// spring's time scale in seconds (natural frequency ω₀ = 2 / smooth_time, as in Unity's
/// `SmoothDamp`; it reaches the target in roughly that time).
///
/// The state is the rotation vector x of `current · target⁻¹` (world frame, |x| ≤ π, so the
/// spring always takes the shorter way) and its rate `velocity` = ẋ; each call advances the
/// exact solution of ẍ = −2ω₀ẋ − ω₀²x over `dt`:
/// x(dt) = (x + (v + ω₀x) dt) e^(−ω₀ dt), v(dt) = (v − ω₀ (v + ω₀x) dt) e^(−ω₀ dt).
/// Being the exact solution (not Unity's Padé approximation), n steps of dt/n give the same
/// result as one of dt while `target` stays put. `velocity` is the world angular velocity when
/// the motion stays about one axis (always true from rest), and close to it otherwise.
/// `smooth_time ≤ 0` snaps (velocity zeroed); `dt ≤ 0` changes nothing.
/// Precondition: unit `current` and `target`.
///
/// ```
/// use putar::{motion::smooth_damp, DQuat, DVec3};
/// let target = DQuat::from_rotation_y(1.0);
/// let (mut q, mut v) = (DQuat::IDENTITY, DVec3::ZERO);
/// for _ in 0..60 {
///     q = smooth_damp(q, target, &mut v, 0.25, 1.0 / 60.0);
/// }
/// // From rest, the angle left after time t is θ₀ (1 + ω₀t) e^(−ω₀t), ω₀ = 8/s here.
/// let left = 1.0 * (1.0 + 8.0) * (-8.0f64).exp();
/// assert!((q.angle_between(target) - left).abs() < 1e-12);
/// ```
pub fn smooth_damp<T: Real>(
    current: Quaternion<T>,
    target: Quaternion<T>,
    velocity: &mut Vector3<T>,
    smooth_time: T,
    dt: T,
) -> Quaternion<T> {
    if !(dt > T::ZERO) {
        return current;
    }
    if !(smooth_time > T::ZERO) {
        *velocity = Vector3::ZERO;
        return if current.dot(target) < T::ZERO { -target } else { target };
    }
    let omega = T::TWO / smooth_time;
    let x = (current * target.conjugate()).to_rotation_vector();
    let e = (-omega * dt).exp();
    let tmp = (*velocity + x * omega) * dt;
    let x1 = (x + tmp) * e;
    *velocity = (*velocity - tmp * omega) * e;
    let q = (Quaternion::from_rotation_vector(x1) * target).normalize();
    // Keep the representative near `current`, so callers see a continuous quaternion.
    if q.dot(current) < T::ZERO {
        -q
    } else {
        q
    }
}

impl<T: Real> Quaternion<T> {
    /// Time derivative q̇ = ½ ω q of this orientation under the world-frame angular velocity
    /// `omega` (rad/s, axis × rate). Precondition: unit `self`.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_x(0.3);
    /// let omega = DVec3::new(0.0, 0.0, 2.0);
    /// assert!(q.angular_velocity_from_derivative(q.derivative(omega)).abs_diff_eq(omega, 1e-15));
    /// ```
    #[inline]
    pub fn derivative(self, omega: Vector3<T>) -> Self {
        Quaternion::pure(omega) * self * T::HALF
    }

    /// Time derivative q̇ = ½ q ω_b under the body-frame (local) angular velocity `omega_body`.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_x(0.3);
    /// let w_body = DVec3::new(0.0, 1.0, 0.0);
    /// assert!(q.derivative_local(w_body).abs_diff_eq(q.derivative(q * w_body), 1e-15));
    /// ```
    #[inline]
    pub fn derivative_local(self, omega_body: Vector3<T>) -> Self {
        self * Quaternion::pure(omega_body) * T::HALF
    }

    /// The world-frame angular velocity ω = 2 q̇ q̄ (vector part) of a motion passing through
    /// `self` with derivative `qdot`; the inverse of [`Quaternion::derivative`]. Precondition:
    /// unit `self` (the scalar part of 2 q̇ q̄, zero for a unit-preserving motion, is dropped).
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::IDENTITY;
    /// let qdot = DQuat::from_xyzw(0.5, 0.0, 0.0, 0.0); // d/dt of (sin(t/2), 0, 0, cos(t/2)) at 0
    /// assert!(q.angular_velocity_from_derivative(qdot).abs_diff_eq(DVec3::X, 1e-15));
    /// ```
    #[inline]
    pub fn angular_velocity_from_derivative(self, qdot: Self) -> Vector3<T> {
        (qdot * self.conjugate()).xyz() * T::TWO
    }

    /// Advances the orientation by a constant world-frame angular velocity `omega` for `dt`
    /// seconds with the exponential map: exp(½ ω dt) q, the exact solution of q̇ = ½ ω q
    /// (no drift, no renormalization error growth beyond rounding). Precondition: unit `self`.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::IDENTITY.integrate(DVec3::new(0.0, 0.5, 0.0), 2.0);
    /// assert!(q.abs_diff_eq(DQuat::from_rotation_y(1.0), 1e-15));
    /// ```
    #[inline]
    pub fn integrate(self, omega: Vector3<T>, dt: T) -> Self {
        (Quaternion::from_rotation_vector(omega * dt) * self).normalize()
    }

    /// [`Quaternion::integrate`] with a body-frame (local) angular velocity: q exp(½ ω_b dt).
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let q = DQuat::from_rotation_x(1.0);
    /// let w = DVec3::new(0.0, 0.3, 0.0);
    /// assert!(q.integrate_local(w, 1.5).abs_diff_eq(q.integrate(q * w, 1.5), 1e-15));
    /// ```
    #[inline]
    pub fn integrate_local(self, omega_body: Vector3<T>, dt: T) -> Self {
        (self * Quaternion::from_rotation_vector(omega_body * dt)).normalize()
    }

    /// The constant world-frame angular velocity that turns `self` into `target` in `dt`
    /// seconds along the shortest path: rotation vector of `target · self⁻¹`, divided by `dt`.
    /// `self.integrate(self.angular_velocity_to(target, dt), dt)` is `target` (up to sign).
    /// Precondition: unit inputs, `dt ≠ 0`.
    ///
    /// ```
    /// use putar::{DQuat, DVec3};
    /// let w = DQuat::IDENTITY.angular_velocity_to(DQuat::from_rotation_z(0.5), 0.25);
    /// assert!(w.abs_diff_eq(DVec3::new(0.0, 0.0, 2.0), 1e-15));
    /// ```
    #[inline]
    pub fn angular_velocity_to(self, target: Self, dt: T) -> Vector3<T> {
        (target * self.conjugate()).to_rotation_vector() / dt
    }
}
