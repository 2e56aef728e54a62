//! Keyframed rotation tracks sampled exactly as glTF 2.0 animation samplers specify.

use alloc::vec::Vec;

use crate::{Error, Quaternion, Real};

/// How a [`RotationTrack`] interpolates between keys (glTF 2.0 `sampler.interpolation`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Interpolation {
    /// `STEP`: the value of the last key at or before the sample time.
    Step,
    /// `LINEAR`: for rotations, spherical linear interpolation along the shortest path.
    Linear,
    /// `CUBICSPLINE`: cubic Hermite with per-key in/out tangents scaled by the key interval,
    /// then normalized ([`Quaternion::hermite`]).
    CubicSpline,
}

/// A rotation animation channel: strictly increasing key times and unit quaternion values,
/// sampled with [`Interpolation::Step`], [`Interpolation::Linear`] or
/// [`Interpolation::CubicSpline`] as glTF 2.0 specifies, clamped to the first / last key
/// outside the key range.
///
/// For `CubicSpline` the values use glTF's layout: three per key, in-tangent aᵢ, value vᵢ,
/// out-tangent bᵢ. Between keys k and k + 1 with Δ = t_{k+1} − t_k and s = (t − t_k)/Δ the
/// sample is normalize((2s³ − 3s² + 1) v_k + Δ(s³ − 2s² + s) b_k + (−2s³ + 3s²) v_{k+1} +
/// Δ(s³ − s²) a_{k+1}).
///
/// ```
/// use putar::{track::{Interpolation, RotationTrack}, DQuat};
/// let track = RotationTrack::try_new(
///     vec![0.0, 1.0, 3.0],
///     vec![DQuat::IDENTITY, DQuat::from_rotation_z(1.0), DQuat::from_rotation_z(2.0)],
///     Interpolation::Linear,
/// ).unwrap();
/// assert!(track.sample(2.0).abs_diff_eq(DQuat::from_rotation_z(1.5), 1e-15));
/// assert_eq!(track.sample(-5.0), DQuat::IDENTITY); // clamped
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RotationTrack<T: Real> {
    times: Vec<T>,
    values: Vec<Quaternion<T>>,
    interpolation: Interpolation,
}

/// How far a key value's norm may be from 1 (glTF data is often stored in f32).
const UNIT_TOLERANCE: f64 = 1e-3;

impl<T: Real> RotationTrack<T> {
    /// Builds a track, checking everything a sampler relies on. Errors:
    /// [`Error::LengthMismatch`] for no keys or a value count other than `times.len()`
    /// (`3 × times.len()` for `CubicSpline`); [`Error::NonFinite`] for a NaN or infinite time,
    /// value or tangent; [`Error::NotIncreasing`] for unsorted or duplicate times (with the
    /// index); [`Error::OutOfRange`] for a key value whose norm is more than 1e-3 from 1.
    /// Values and tangents are stored as given (so sampling at a key time returns the key
    /// exactly).
    ///
    /// ```
    /// use putar::{track::{Interpolation, RotationTrack}, Error, Quat};
    /// let q = Quat::IDENTITY;
    /// let err = RotationTrack::try_new(vec![0.0, 0.0], vec![q, q], Interpolation::Step).unwrap_err();
    /// assert_eq!(err, Error::NotIncreasing { what: "keyframe times", index: 1 });
    /// let err = RotationTrack::try_new(vec![0.0, 1.0], vec![q, q], Interpolation::CubicSpline).unwrap_err();
    /// assert!(matches!(err, Error::LengthMismatch { expected: 6, found: 2, .. }));
    /// ```
    pub fn try_new(
        times: Vec<T>,
        values: Vec<Quaternion<T>>,
        interpolation: Interpolation,
    ) -> Result<Self, Error> {
        if times.is_empty() {
            return Err(Error::LengthMismatch {
                what: "keyframe times (at least one key)",
                expected: 1,
                found: 0,
            });
        }
        let per_key = if interpolation == Interpolation::CubicSpline { 3 } else { 1 };
        let expected = times.len() * per_key;
        if values.len() != expected {
            return Err(Error::LengthMismatch {
                what: if per_key == 3 {
                    "keyframe values (in-tangent, value, out-tangent per key)"
                } else {
                    "keyframe values (one per key)"
                },
                expected,
                found: values.len(),
            });
        }
        for (i, t) in times.iter().enumerate() {
            if !t.is_finite() {
                return Err(Error::NonFinite { what: "keyframe time" });
            }
            if i > 0 && !(*t > times[i - 1]) {
                return Err(Error::NotIncreasing { what: "keyframe times", index: i });
            }
        }
        for (i, q) in values.iter().enumerate() {
            if !q.is_finite() {
                return Err(Error::NonFinite {
                    what: if per_key == 3 && i % 3 != 1 { "keyframe tangent" } else { "keyframe rotation" },
                });
            }
            if per_key == 1 || i % 3 == 1 {
                let n = q.length().to_f64();
                if !((n - 1.0).abs() <= UNIT_TOLERANCE) {
                    return Err(Error::OutOfRange {
                        what: "keyframe rotation norm",
                        value: n,
                        expected: "1 within 1e-3 (a unit quaternion)",
                    });
                }
            }
        }
        Ok(Self { times, values, interpolation })
    }

    /// The key times.
    ///
    /// ```
    /// use putar::{track::{Interpolation, RotationTrack}, Quat};
    /// let t = RotationTrack::try_new(vec![0.5f32], vec![Quat::IDENTITY], Interpolation::Step).unwrap();
    /// assert_eq!(t.times(), &[0.5]);
    /// ```
    #[inline]
    pub fn times(&self) -> &[T] {
        &self.times
    }

    /// The stored values (glTF layout: three per key for `CubicSpline`).
    ///
    /// ```
    /// use putar::{track::{Interpolation, RotationTrack}, Quat};
    /// let t = RotationTrack::try_new(vec![0.5f32], vec![Quat::IDENTITY], Interpolation::Step).unwrap();
    /// assert_eq!(t.values(), &[Quat::IDENTITY]);
    /// ```
    #[inline]
    pub fn values(&self) -> &[Quaternion<T>] {
        &self.values
    }

    /// The interpolation mode.
    ///
    /// ```
    /// use putar::{track::{Interpolation, RotationTrack}, Quat};
    /// let t = RotationTrack::try_new(vec![0.5f32], vec![Quat::IDENTITY], Interpolation::Step).unwrap();
    /// assert_eq!(t.interpolation(), Interpolation::Step);
    /// ```
    #[inline]
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    /// Number of keys.
    ///
    /// ```
    /// use putar::{track::{Interpolation, RotationTrack}, Quat};
    /// let t = RotationTrack::try_new(vec![0.5f32], vec![Quat::IDENTITY], Interpolation::Step).unwrap();
    /// assert_eq!(t.len(), 1);
    /// ```
    #[inline]
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Always false: a track has at least one key.
    ///
    /// ```
    /// use putar::{track::{Interpolation, RotationTrack}, Quat};
    /// let t = RotationTrack::try_new(vec![0.5f32], vec![Quat::IDENTITY], Interpolation::Step).unwrap();
    /// assert!(!t.is_empty());
    /// ```
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Value of key `k`.
    #[inline]
    fn key(&self, k: usize) -> Quaternion<T> {
        if self.interpolation == Interpolation::CubicSpline {
            self.values[3 * k + 1]
        } else {
            self.values[k]
        }
    }

    /// The rotation at time `t`: clamped to the first / last key outside the key range,
    /// interpolated inside as the track's [`Interpolation`] says. NaN `t` gives NaN.
    ///
    /// ```
    /// use putar::{track::{Interpolation, RotationTrack}, DQuat};
    /// let keys = vec![DQuat::IDENTITY, DQuat::from_rotation_x(1.0)];
    /// let step = RotationTrack::try_new(vec![0.0, 1.0], keys, Interpolation::Step).unwrap();
    /// assert_eq!(step.sample(0.99), DQuat::IDENTITY);
    /// assert_eq!(step.sample(1.0), DQuat::from_rotation_x(1.0));
    /// ```
    pub fn sample(&self, t: T) -> Quaternion<T> {
        if t.is_nan() {
            return Quaternion::NAN;
        }
        match self.locate(t) {
            Located::Before => self.key(0),
            Located::After => self.key(self.len() - 1),
            Located::In(k) => self.eval(k, t),
        }
    }

    /// Samples at many times into `out` (same length, else [`Error::LengthMismatch`]). One
    /// binary search, then a forward walk over the keys while the times increase (a new search
    /// only when a time goes backwards or jumps far), so sorted times cost O(keys + samples).
    ///
    /// ```
    /// use putar::{track::{Interpolation, RotationTrack}, DQuat};
    /// let keys = vec![DQuat::IDENTITY, DQuat::from_rotation_x(1.0), DQuat::from_rotation_x(3.0)];
    /// let track = RotationTrack::try_new(vec![0.0, 1.0, 2.0], keys, Interpolation::Linear).unwrap();
    /// let times = [0.25, 0.5, 1.5, 9.0];
    /// let mut out = [DQuat::IDENTITY; 4];
    /// track.sample_into(&times, &mut out).unwrap();
    /// for (t, q) in times.iter().zip(&out) {
    ///     assert_eq!(*q, track.sample(*t));
    /// }
    /// ```
    pub fn sample_into(&self, times: &[T], out: &mut [Quaternion<T>]) -> Result<(), Error> {
        if times.len() != out.len() {
            return Err(Error::LengthMismatch {
                what: "sample output",
                expected: times.len(),
                found: out.len(),
            });
        }
        let n = self.len();
        let mut k: Option<usize> = None;
        for (t, o) in times.iter().zip(out.iter_mut()) {
            let t = *t;
            if t.is_nan() {
                *o = Quaternion::NAN;
                continue;
            }
            // Try walking from the last segment.
            let mut found = None;
            if let Some(mut j) = k {
                if t >= self.times[j] {
                    let mut steps = 0;
                    while j + 2 < n && t >= self.times[j + 1] && steps < 8 {
                        j += 1;
                        steps += 1;
                    }
                    if t < self.times[j + 1] {
                        found = Some(Located::In(j));
                    }
                }
            }
            let loc = match found {
                Some(l) => l,
                None => self.locate(t),
            };
            *o = match loc {
                Located::Before => self.key(0),
                Located::After => self.key(n - 1),
                Located::In(j) => {
                    k = Some(j);
                    self.eval(j, t)
                }
            };
        }
        Ok(())
    }

    /// [`RotationTrack::sample_into`] into a new vector.
    ///
    /// ```
    /// use putar::{track::{Interpolation, RotationTrack}, Quat};
    /// let t = RotationTrack::try_new(vec![0.0f32, 1.0], vec![Quat::IDENTITY; 2], Interpolation::Linear).unwrap();
    /// assert_eq!(t.sample_many(&[0.0, 0.5, 1.0]).len(), 3);
    /// ```
    pub fn sample_many(&self, times: &[T]) -> Vec<Quaternion<T>> {
        let mut out = alloc::vec![Quaternion::IDENTITY; times.len()];
        // Same lengths by construction.
        let _ = self.sample_into(times, &mut out);
        out
    }

    fn locate(&self, t: T) -> Located {
        let n = self.len();
        if !(t > self.times[0]) {
            return Located::Before;
        }
        if !(t < self.times[n - 1]) {
            return Located::After;
        }
        // times[0] < t < times[n−1]: the segment k with times[k] ≤ t < times[k+1].
        let k = self.times.partition_point(|x| *x <= t) - 1;
        Located::In(k)
    }

    #[inline]
    fn eval(&self, k: usize, t: T) -> Quaternion<T> {
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let dt = t1 - t0;
        let s = (t - t0) / dt;
        match self.interpolation {
            Interpolation::Step => self.values[k],
            Interpolation::Linear => self.values[k].slerp(self.values[k + 1], s),
            Interpolation::CubicSpline => {
                let v = &self.values;
                Quaternion::hermite(v[3 * k + 1], v[3 * k + 2], v[3 * k + 4], v[3 * k + 3], s, dt)
            }
        }
    }
}

#[derive(Clone, Copy)]
enum Located {
    Before,
    After,
    In(usize),
}
