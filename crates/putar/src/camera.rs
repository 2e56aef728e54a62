//! The paper's application: a third-person camera whose motion from one orientation to the
//! next is a slerp arc (section III, figure 3.1).
//!
//! # Frame conventions (what a renderer needs to know)
//!
//! - World: right-handed, **+Y up**.
//! - Camera: looks down its local **−Z**, local +Y is its up and +X its right (OpenGL / WebGL
//!   / three.js / Godot style). A camera orientation `q` maps camera-local directions to
//!   world directions: forward = q·(−Z), up = q·(+Y), right = q·(+X).
//! - Yaw is about world +Y, pitch about the camera's +X; the orientation is
//!   `q = R_y(yaw) · R_x(pitch)` (no roll). Yaw 0, pitch 0 looks down world −Z; positive yaw
//!   turns left (counter-clockwise seen from above); positive pitch looks up.
//! - The camera orbits its target: position = target − distance · forward = target +
//!   distance · q·(+Z). Looking down (pitch < 0) puts the camera above the target.
//! - [`ThirdPersonCamera::view_matrix`] is the world → camera matrix (the inverse of the
//!   camera's world transform), column-major as [`Matrix4`] stores it, ready for WebGL's
//!   `uniformMatrix4fv(loc, false, m.to_cols_array())`. Combine with any right-handed
//!   perspective matrix that maps −Z forward (for example `gl-matrix`'s `perspective`).
//!
//! # Motion
//!
//! Input (mouse, stick) changes the *desired* yaw and pitch ([`ThirdPersonCamera::rotate`]);
//! pitch is clamped to ±[`ThirdPersonCamera::pitch_limit`] (default 85°, always short of the
//! poles), so the desired orientation never flips over the top. (The smoothed, actual view
//! lags behind; when yaw and pitch change together near the limit it can chase the desired
//! view up to a few tenths of a degree past the limit — 0.31° measured under violent
//! one-radian-per-frame mouse flicks — and never comes near the pole or rolls upside down.) [`ThirdPersonCamera::look_at`]
//! sets the desired orientation so that the camera, still orbiting its target, looks through
//! the target at the given point. Each frame, [`ThirdPersonCamera::update`] turns the actual
//! orientation towards the desired one with [`damp`] (frame-rate independent). While the
//! desired orientation stays put, the actual orientation moves exactly along the slerp arc
//! from [`ThirdPersonCamera::arc_start`] to [`ThirdPersonCamera::arc_end`], and the camera
//! position along the arc of the sphere of radius `distance` around the target that
//! [`ThirdPersonCamera::arc_positions`] (or the free function [`slerp_path`]) returns.
//!
//! ```
//! use putar::camera::ThirdPersonCamera;
//! use putar::Vec3;
//! let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 5.0);
//! cam.look_at(Vec3::new(10.0, 0.0, 0.0)); // swing round to look along +X
//! for _ in 0..180 {
//!     cam.update(1.0 / 60.0); // three seconds at 60 Hz, half-life 0.15 s
//! }
//! assert!(cam.forward().abs_diff_eq(Vec3::X, 1e-4));
//! assert!(cam.position().abs_diff_eq(Vec3::new(-5.0, 0.0, 0.0), 1e-3));
//! ```

use alloc::vec::Vec;

use crate::{Error, Matrix4, Quaternion, Real, Vector3};

pub use crate::motion::damp;

/// Yaw, pitch and roll (radians) of `q = R_y(yaw) · R_x(pitch) · R_z(roll)`, pitch in
/// [−π/2, π/2], yaw and roll in (−π, π]. The inverse of [`yaw_pitch_roll_to_quat`].
///
/// ```
/// use putar::camera::{quat_to_yaw_pitch_roll, yaw_pitch_roll_to_quat};
/// let q = yaw_pitch_roll_to_quat(0.3f64, -0.2, 0.1);
/// let (y, p, r) = quat_to_yaw_pitch_roll(q);
/// assert!((y - 0.3).abs() < 1e-14 && (p + 0.2).abs() < 1e-14 && (r - 0.1).abs() < 1e-14);
/// ```
pub fn quat_to_yaw_pitch_roll<T: Real>(q: Quaternion<T>) -> (T, T, T) {
    let m = q.to_mat3();
    // Third column = (cos p sin y, −sin p, cos p cos y); row 1 = (cos p sin r, cos p cos r, −sin p).
    let (m02, m12, m22) = (m.get(0, 2), m.get(1, 2), m.get(2, 2));
    let (m10, m11) = (m.get(1, 0), m.get(1, 1));
    let cp = m02.hypot(m22);
    let pitch = (-m12).atan2(cp);
    if cp > T::EPSILON * T::from_f64(16.0) {
        (m02.atan2(m22), pitch, m10.atan2(m11))
    } else {
        // Gimbal lock (looking straight up or down): roll 0, everything in yaw; the first
        // column of R_y(yaw) R_x(±π/2) is (cos yaw, 0, −sin yaw).
        ((-m.get(2, 0)).atan2(m.get(0, 0)), pitch, T::ZERO)
    }
}

/// `R_y(yaw) · R_x(pitch) · R_z(roll)`: yaw about world +Y, then pitch about the turned +X,
/// then roll about the turned +Z (radians).
///
/// ```
/// use putar::{camera::yaw_pitch_roll_to_quat, Quat};
/// let q = yaw_pitch_roll_to_quat(0.5f32, 0.0, 0.0);
/// assert!(q.abs_diff_eq(Quat::from_rotation_y(0.5), 1e-7));
/// ```
#[inline]
pub fn yaw_pitch_roll_to_quat<T: Real>(yaw: T, pitch: T, roll: T) -> Quaternion<T> {
    Quaternion::from_rotation_y(yaw) * Quaternion::from_rotation_x(pitch) * Quaternion::from_rotation_z(roll)
}

/// The `n` points `slerp(start, end, i/(n−1)) · (+Z)`, i = 0 … n−1: where a camera with
/// orientation sliding along the slerp arc sits on the **unit** sphere around its target
/// (the red line of the paper's figure 3.1). Scale by the distance and add the target for
/// world positions ([`ThirdPersonCamera::arc_positions`] does this). The orientation turns at
/// constant speed about the fixed world axis of `end · start⁻¹` (shortest path), so the points
/// lie on one circular arc about that axis and consecutive points are equal angles (and equal
/// chords) apart.
///
/// `n == 0` gives an empty vector, `n == 1` just the start. Precondition: unit inputs.
///
/// ```
/// use putar::{camera::slerp_path, DQuat, DVec3};
/// let p = slerp_path(DQuat::IDENTITY, DQuat::from_rotation_y(1.0), 5);
/// assert_eq!(p.len(), 5);
/// assert!(p[0].abs_diff_eq(DVec3::Z, 1e-15));
/// assert!((p[1].angle_between(p[2]) - 0.25).abs() < 1e-12);
/// ```
pub fn slerp_path<T: Real>(start: Quaternion<T>, end: Quaternion<T>, n: usize) -> Vec<Vector3<T>> {
    path_fractions(n).map(|t| start.slerp(end, t) * Vector3::Z).collect()
}

/// The comparison curve for [`slerp_path`]: the `n` camera points on the unit sphere when yaw,
/// pitch and roll (as [`quat_to_yaw_pitch_roll`] extracts them) are interpolated linearly and
/// independently, the naive way, instead of slerping. The angles are not unwrapped: going from
/// yaw 170° to yaw −170° takes the long way round through 0°, which is exactly the kind of
/// surprise the paper's slerp avoids. In general the points are neither on a great circle nor
/// equally spaced.
///
/// ```
/// use putar::{camera::{euler_path, slerp_path}, DQuat};
/// let a = DQuat::IDENTITY;
/// let b = DQuat::from_rotation_y(1.0); // a pure yaw: both methods agree
/// let (e, s) = (euler_path(a, b, 4), slerp_path(a, b, 4));
/// assert!(e.iter().zip(&s).all(|(p, q)| p.abs_diff_eq(*q, 1e-12)));
/// ```
pub fn euler_path<T: Real>(start: Quaternion<T>, end: Quaternion<T>, n: usize) -> Vec<Vector3<T>> {
    let (y0, p0, r0) = quat_to_yaw_pitch_roll(start);
    let (y1, p1, r1) = quat_to_yaw_pitch_roll(end);
    let lerp = |a: T, b: T, t: T| a + (b - a) * t;
    path_fractions(n)
        .map(|t| yaw_pitch_roll_to_quat(lerp(y0, y1, t), lerp(p0, p1, t), lerp(r0, r1, t)) * Vector3::Z)
        .collect()
}

/// i/(n−1) for i in 0..n (just 0 for n = 1), with the last one exactly 1.
fn path_fractions<T: Real>(n: usize) -> impl Iterator<Item = T> {
    let denom = if n > 1 { T::from_f64((n - 1) as f64) } else { T::ONE };
    (0..n).map(move |i| if i + 1 == n && n > 1 { T::ONE } else { T::from_f64(i as f64) / denom })
}

/// A third-person camera orbiting a target point, driven by yaw/pitch input, turning smoothly
/// (and frame-rate independently) towards where it is told to look. See the
/// [module documentation](self) for the frame conventions.
///
/// ```
/// use putar::{camera::ThirdPersonCamera, Vec3};
/// let mut cam = ThirdPersonCamera::new(Vec3::new(0.0, 1.0, 0.0), 4.0);
/// cam.rotate(0.0, -0.5); // mouse: look down a little
/// cam.snap();            // jump there without smoothing
/// assert!(cam.position().y > 1.0); // looking down means the camera is above the target
/// let view = cam.view_matrix();
/// // The target is straight ahead of the camera, 4 units down its −Z.
/// assert!(view.transform_point3(cam.target()).abs_diff_eq(Vec3::new(0.0, 0.0, -4.0), 1e-5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThirdPersonCamera<T: Real> {
    target: Vector3<T>,
    distance: T,
    yaw: T,
    pitch: T,
    pitch_limit: T,
    half_life: T,
    orientation: Quaternion<T>,
    arc_start: Quaternion<T>,
}

impl<T: Real> ThirdPersonCamera<T> {
    /// Default pitch limit: 85° (in radians), well short of the poles.
    pub const DEFAULT_PITCH_LIMIT_DEGREES: f64 = 85.0;
    /// Default turning half-life: 0.15 s.
    pub const DEFAULT_HALF_LIFE: f64 = 0.15;

    /// A camera orbiting `target` at `distance`, at yaw 0 and pitch 0 (looking down −Z, so it
    /// sits at `target + distance · Z`), at rest, with pitch limit 85° and half-life 0.15 s.
    /// Precondition: `distance` positive and finite (see [`ThirdPersonCamera::try_new`]).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let cam = ThirdPersonCamera::new(Vec3::ZERO, 3.0);
    /// assert_eq!(cam.position(), Vec3::new(0.0, 0.0, 3.0));
    /// ```
    pub fn new(target: Vector3<T>, distance: T) -> Self {
        debug_assert!(
            distance > T::ZERO && distance.is_finite(),
            "camera distance must be positive and finite"
        );
        Self {
            target,
            distance,
            yaw: T::ZERO,
            pitch: T::ZERO,
            pitch_limit: T::from_f64(Self::DEFAULT_PITCH_LIMIT_DEGREES.to_radians()),
            half_life: T::from_f64(Self::DEFAULT_HALF_LIFE),
            orientation: Quaternion::IDENTITY,
            arc_start: Quaternion::IDENTITY,
        }
    }

    /// Checked [`ThirdPersonCamera::new`]: errors for a non-finite target or a distance that is
    /// not positive and finite.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Error, Vec3};
    /// assert!(matches!(ThirdPersonCamera::try_new(Vec3::ZERO, 0.0), Err(Error::OutOfRange { .. })));
    /// assert!(ThirdPersonCamera::try_new(Vec3::ZERO, 2.0).is_ok());
    /// ```
    pub fn try_new(target: Vector3<T>, distance: T) -> Result<Self, Error> {
        if !target.is_finite() {
            return Err(Error::NonFinite { what: "camera target" });
        }
        check_distance(distance)?;
        Ok(Self::new(target, distance))
    }

    /// Builder: sets the turning half-life in seconds (time to cover half of the remaining
    /// angle). 0 means no smoothing (snap every update). Errors for negative or non-finite values.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let cam = ThirdPersonCamera::new(Vec3::ZERO, 3.0).with_half_life(0.3).unwrap();
    /// assert_eq!(cam.half_life(), 0.3);
    /// assert!(ThirdPersonCamera::new(Vec3::ZERO, 3.0).with_half_life(-1.0).is_err());
    /// ```
    pub fn with_half_life(mut self, half_life: T) -> Result<Self, Error> {
        self.set_half_life(half_life)?;
        Ok(self)
    }

    /// Sets the turning half-life in seconds; see [`ThirdPersonCamera::with_half_life`].
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 3.0);
    /// cam.set_half_life(0.0).unwrap();
    /// assert_eq!(cam.half_life(), 0.0);
    /// ```
    pub fn set_half_life(&mut self, half_life: T) -> Result<(), Error> {
        if !(half_life >= T::ZERO) || !half_life.is_finite() {
            return Err(Error::OutOfRange {
                what: "camera half-life",
                value: half_life.to_f64(),
                expected: "a finite number of seconds ≥ 0",
            });
        }
        self.half_life = half_life;
        Ok(())
    }

    /// Sets the pitch limit in radians: desired pitch stays in [−limit, limit]. Errors unless
    /// 0 ≤ limit < π/2 − 1e-3 (strictly short of the poles, so yaw stays meaningful). The
    /// current desired pitch is clamped to the new limit.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 3.0);
    /// cam.set_pitch_limit(1.0).unwrap();
    /// cam.rotate(0.0, 5.0);
    /// assert_eq!(cam.pitch(), 1.0);
    /// assert!(cam.set_pitch_limit(1.6).is_err());
    /// ```
    pub fn set_pitch_limit(&mut self, limit: T) -> Result<(), Error> {
        let max = T::FRAC_PI_2 - T::from_f64(1e-3);
        if !(limit >= T::ZERO && limit < max) {
            return Err(Error::OutOfRange {
                what: "camera pitch limit",
                value: limit.to_f64(),
                expected: "radians in [0, π/2 − 0.001)",
            });
        }
        self.pitch_limit = limit;
        self.set_yaw_pitch(self.yaw, self.pitch);
        Ok(())
    }

    /// Moves the orbit centre (the camera keeps its orientation and distance, so it translates
    /// with the target, as when following a character). Non-finite input gives NaN positions.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.set_target(Vec3::X);
    /// assert_eq!(cam.position(), Vec3::new(1.0, 0.0, 2.0));
    /// ```
    #[inline]
    pub fn set_target(&mut self, target: Vector3<T>) {
        self.target = target;
    }

    /// Sets the orbit distance. Errors unless positive and finite.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.set_distance(6.0).unwrap();
    /// assert_eq!(cam.position(), Vec3::new(0.0, 0.0, 6.0));
    /// assert!(cam.set_distance(f32::NAN).is_err());
    /// ```
    pub fn set_distance(&mut self, distance: T) -> Result<(), Error> {
        check_distance(distance)?;
        self.distance = distance;
        Ok(())
    }

    /// Adds input to the desired yaw and pitch (radians; e.g. mouse delta × sensitivity).
    /// Pitch is clamped to ±[`ThirdPersonCamera::pitch_limit`], yaw wrapped into (−π, π].
    /// The camera then turns from where it is now: the new arc starts at the current
    /// orientation. Non-finite input is ignored (so a bad input frame cannot poison the camera).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.rotate(0.25, 10.0);
    /// assert_eq!(cam.yaw(), 0.25);
    /// assert_eq!(cam.pitch(), cam.pitch_limit());
    /// ```
    pub fn rotate(&mut self, d_yaw: T, d_pitch: T) {
        if !(d_yaw.is_finite() && d_pitch.is_finite()) {
            return;
        }
        self.set_yaw_pitch(self.yaw + d_yaw, self.pitch + d_pitch);
    }

    /// Sets the desired yaw and pitch directly (radians; pitch clamped, yaw wrapped, non-finite
    /// input ignored); the arc starts at the current orientation.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.set_yaw_pitch(4.0, -0.1);
    /// assert!((cam.yaw() - (4.0 - std::f32::consts::TAU)).abs() < 1e-6);
    /// ```
    pub fn set_yaw_pitch(&mut self, yaw: T, pitch: T) {
        if !(yaw.is_finite() && pitch.is_finite()) {
            return;
        }
        self.yaw = wrap_angle(yaw);
        self.pitch = pitch.clamp(-self.pitch_limit, self.pitch_limit);
        self.arc_start = self.orientation;
    }

    /// Tells the camera to look at `point`: it keeps orbiting its target at the same distance
    /// and swings (along the slerp arc, smoothed by [`ThirdPersonCamera::update`]) to the place
    /// on the sphere from which the line of sight passes through the target and hits `point`
    /// (over the character's shoulder at what it faces). Once there, `forward()` points at
    /// `point` exactly, unless that needs a pitch beyond the limit (then pitch is clamped).
    /// A `point` equal to the target or non-finite is ignored.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.look_at(Vec3::new(0.0, -1.0, -1.0));
    /// cam.snap();
    /// let to_point = (Vec3::new(0.0, -1.0, -1.0) - cam.position()).normalize();
    /// assert!(cam.forward().abs_diff_eq(to_point, 1e-6));
    /// ```
    pub fn look_at(&mut self, point: Vector3<T>) {
        let Ok(f) = (point - self.target).try_normalize() else {
            return;
        };
        // forward = (−cos p sin y, sin p, −cos p cos y).
        let yaw = (-f.x).atan2(-f.z);
        let pitch = f.y.atan2(f.x.hypot(f.z));
        self.set_yaw_pitch(yaw, pitch);
    }

    /// Advances the camera by `dt` seconds: the orientation turns towards the desired one with
    /// [`damp`] (shortest arc, t = 1 − 2^(−dt/half_life)). Frame-rate independent: one call with
    /// `dt` and n calls with `dt/n` give the same orientation (to rounding). `dt ≤ 0` does
    /// nothing; non-finite `dt` is ignored.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, DVec3};
    /// let mut a = ThirdPersonCamera::new(DVec3::ZERO, 2.0);
    /// a.rotate(1.0, 0.3);
    /// let mut b = a;
    /// a.update(0.2);
    /// for _ in 0..10 {
    ///     b.update(0.02);
    /// }
    /// assert!(a.orientation().rotation_eq(b.orientation(), 1e-12));
    /// ```
    pub fn update(&mut self, dt: T) {
        if !dt.is_finite() {
            return;
        }
        let target = self.desired_orientation();
        self.orientation = damp(self.orientation, target, self.half_life, dt);
    }

    /// Jumps to the desired orientation at once (and ends the current arc there).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.rotate(1.0, 0.0);
    /// cam.snap();
    /// assert_eq!(cam.orientation(), cam.desired_orientation());
    /// ```
    pub fn snap(&mut self) {
        self.orientation = self.desired_orientation();
        self.arc_start = self.orientation;
    }

    /// The orbit centre.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// assert_eq!(ThirdPersonCamera::new(Vec3::Y, 2.0).target(), Vec3::Y);
    /// ```
    #[inline]
    pub fn target(&self) -> Vector3<T> {
        self.target
    }

    /// The orbit radius.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// assert_eq!(ThirdPersonCamera::new(Vec3::Y, 2.0).distance(), 2.0);
    /// ```
    #[inline]
    pub fn distance(&self) -> T {
        self.distance
    }

    /// Desired yaw (radians, in (−π, π]).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// assert_eq!(ThirdPersonCamera::new(Vec3::Y, 2.0).yaw(), 0.0);
    /// ```
    #[inline]
    pub fn yaw(&self) -> T {
        self.yaw
    }

    /// Desired pitch (radians, within ±pitch limit).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// assert_eq!(ThirdPersonCamera::new(Vec3::Y, 2.0).pitch(), 0.0);
    /// ```
    #[inline]
    pub fn pitch(&self) -> T {
        self.pitch
    }

    /// The pitch limit (radians).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let cam = ThirdPersonCamera::new(putar::DVec3::Y, 2.0f64);
    /// assert!((cam.pitch_limit() - 85f64.to_radians()).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn pitch_limit(&self) -> T {
        self.pitch_limit
    }

    /// The turning half-life (seconds).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// assert!((ThirdPersonCamera::new(Vec3::Y, 2.0).half_life() - 0.15).abs() < 1e-7);
    /// ```
    #[inline]
    pub fn half_life(&self) -> T {
        self.half_life
    }

    /// The current orientation (camera-local → world).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Quat, Vec3};
    /// assert_eq!(ThirdPersonCamera::new(Vec3::Y, 2.0).orientation(), Quat::IDENTITY);
    /// ```
    #[inline]
    pub fn orientation(&self) -> Quaternion<T> {
        self.orientation
    }

    /// The orientation the camera is turning towards: `R_y(yaw) · R_x(pitch)`.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Quat, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::Y, 2.0);
    /// cam.rotate(0.5, 0.0);
    /// assert!(cam.desired_orientation().abs_diff_eq(Quat::from_rotation_y(0.5), 1e-7));
    /// ```
    #[inline]
    pub fn desired_orientation(&self) -> Quaternion<T> {
        Quaternion::from_rotation_y(self.yaw) * Quaternion::from_rotation_x(self.pitch)
    }

    /// Where the current arc started: the orientation at the last change of the desired
    /// orientation (or the last [`ThirdPersonCamera::snap`]).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Quat, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.look_at(Vec3::X);
    /// assert_eq!(cam.arc_start(), Quat::IDENTITY);
    /// ```
    #[inline]
    pub fn arc_start(&self) -> Quaternion<T> {
        self.arc_start
    }

    /// Where the current arc ends: the desired orientation.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.look_at(Vec3::X);
    /// assert_eq!(cam.arc_end(), cam.desired_orientation());
    /// ```
    #[inline]
    pub fn arc_end(&self) -> Quaternion<T> {
        self.desired_orientation()
    }

    /// How far along the current arc the camera is, in [0, 1] (1 when the arc is empty):
    /// 1 − angle(now, end) / angle(start, end).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, DVec3};
    /// let mut cam = ThirdPersonCamera::new(DVec3::ZERO, 2.0);
    /// cam.look_at(DVec3::X);
    /// cam.update(cam.half_life()); // one half-life: halfway
    /// assert!((cam.arc_progress() - 0.5).abs() < 1e-12);
    /// ```
    pub fn arc_progress(&self) -> T {
        let total = self.arc_start.angle_between(self.arc_end());
        if !(total > T::ZERO) {
            return T::ONE;
        }
        let left = self.orientation.angle_between(self.arc_end());
        (T::ONE - left / total).clamp(T::ZERO, T::ONE)
    }

    /// `n` world positions along the current arc, from [`ThirdPersonCamera::arc_start`] to
    /// [`ThirdPersonCamera::arc_end`]: [`slerp_path`] scaled by the distance around the target.
    /// Draw them as a polyline to show the path the camera takes.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.look_at(Vec3::X);
    /// let path = cam.arc_positions(16);
    /// assert!(path[0].abs_diff_eq(Vec3::new(0.0, 0.0, 2.0), 1e-6));
    /// assert!(path[15].abs_diff_eq(Vec3::new(-2.0, 0.0, 0.0), 1e-6));
    /// ```
    pub fn arc_positions(&self, n: usize) -> Vec<Vector3<T>> {
        self.world_points(slerp_path(self.arc_start, self.arc_end(), n))
    }

    /// `n` world positions of the naive Euler-angle interpolation between the same two
    /// orientations ([`euler_path`]), for a side-by-side comparison with
    /// [`ThirdPersonCamera::arc_positions`].
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// cam.look_at(Vec3::X);
    /// assert_eq!(cam.euler_arc_positions(8).len(), 8);
    /// ```
    pub fn euler_arc_positions(&self, n: usize) -> Vec<Vector3<T>> {
        self.world_points(euler_path(self.arc_start, self.arc_end(), n))
    }

    fn world_points(&self, mut unit: Vec<Vector3<T>>) -> Vec<Vector3<T>> {
        for p in unit.iter_mut() {
            *p = self.target + *p * self.distance;
        }
        unit
    }

    /// The camera position: `target + distance · orientation·(+Z)`.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let cam = ThirdPersonCamera::new(Vec3::X, 2.0);
    /// assert_eq!(cam.position(), Vec3::new(1.0, 0.0, 2.0));
    /// ```
    #[inline]
    pub fn position(&self) -> Vector3<T> {
        self.target + self.orientation.rotate(Vector3::Z) * self.distance
    }

    /// Unit view direction, `orientation·(−Z)` (points from the camera at the target).
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// assert_eq!(ThirdPersonCamera::new(Vec3::X, 2.0).forward(), -Vec3::Z);
    /// ```
    #[inline]
    pub fn forward(&self) -> Vector3<T> {
        self.orientation.rotate(Vector3::NEG_Z)
    }

    /// The camera's unit up direction, `orientation·(+Y)`.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// assert_eq!(ThirdPersonCamera::new(Vec3::X, 2.0).up(), Vec3::Y);
    /// ```
    #[inline]
    pub fn up(&self) -> Vector3<T> {
        self.orientation.rotate(Vector3::Y)
    }

    /// The camera's unit right direction, `orientation·(+X)`.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// assert_eq!(ThirdPersonCamera::new(Vec3::X, 2.0).right(), Vec3::X);
    /// ```
    #[inline]
    pub fn right(&self) -> Vector3<T> {
        self.orientation.rotate(Vector3::X)
    }

    /// The camera's world transform (camera-local → world): rotation by the orientation, then
    /// translation to the position. Column-major.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Vec3};
    /// let cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// assert_eq!(cam.world_matrix().transform_point3(Vec3::ZERO), cam.position());
    /// ```
    pub fn world_matrix(&self) -> Matrix4<T> {
        Matrix4::from_rotation_translation(self.orientation, self.position())
    }

    /// The view matrix (world → camera), the inverse of [`ThirdPersonCamera::world_matrix`]:
    /// `[Rᵀ | −Rᵀ p]`. Column-major (`view.to_cols_array()` is what WebGL takes); right-handed,
    /// the camera looks down −Z in view space.
    ///
    /// ```
    /// use putar::{camera::ThirdPersonCamera, Mat4, Vec3};
    /// let cam = ThirdPersonCamera::new(Vec3::ZERO, 2.0);
    /// let v = cam.view_matrix();
    /// assert_eq!(v.transform_point3(Vec3::ZERO), Vec3::new(0.0, 0.0, -2.0));
    /// assert_eq!(v * cam.world_matrix(), Mat4::IDENTITY);
    /// ```
    pub fn view_matrix(&self) -> Matrix4<T> {
        let inv = self.orientation.conjugate();
        let t = -inv.rotate(self.position());
        Matrix4::from_mat3_translation(inv.to_mat3(), t)
    }
}

fn check_distance<T: Real>(distance: T) -> Result<(), Error> {
    if !(distance > T::ZERO) || !distance.is_finite() {
        return Err(Error::OutOfRange {
            what: "camera distance",
            value: distance.to_f64(),
            expected: "a positive finite number",
        });
    }
    Ok(())
}

/// Wraps an angle into (−π, π].
fn wrap_angle<T: Real>(a: T) -> T {
    let tau = T::TWO * T::PI;
    let mut w = a - tau * ((a + T::PI) / tau).floor();
    // floor puts exact odd multiples of π at −π; move them to +π.
    if w <= -T::PI {
        w += tau;
    }
    if w > T::PI {
        w -= tau;
    }
    w
}
