//! Rotations in motion: frame-rate-independent smoothing ([`damp`], [`smooth_damp`]), angular
//! velocity (quaternion derivative, exponential-map integration, velocity between two
//! orientations).
//!
//! Angular velocities are rotation vectors per second (axis × rad/s). Unless a function says
//! otherwise they are *world-frame* (spatial) angular velocities ω, for which
//! q̇ = ½ ω q (Hamilton product, ω as a pure quaternion); the *body-frame* velocity is
//! ω_b = q̄ ω q and q̇ = ½ q ω_b.

use crate::{Quaternion, Real};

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
