//! Interpolation between rotations: the paper's slerp (section III) with its equivalent forms,
//! plus nlerp and the long-way slerp.

use crate::{Quaternion, Real};

impl<T: Real> Quaternion<T> {
    /// Normalized linear interpolation along the shortest path (flips `end` when the dot
    /// product is negative). Cheap, and the same curve as slerp with a distorted speed.
    ///
    /// ```
    /// use putar::DQuat;
    /// let m = DQuat::IDENTITY.nlerp(DQuat::from_rotation_z(1.0), 0.5);
    /// assert!(m.abs_diff_eq(DQuat::from_rotation_z(0.5), 1e-15));
    /// ```
    #[inline]
    pub fn nlerp(self, end: Self, t: T) -> Self {
        let end = if self.dot(end) < T::ZERO { -end } else { end };
        self.lerp(end, t).normalize()
    }

    /// Spherical linear interpolation along the shortest path (the paper's
    /// SLERP(p, q, β) = w_p p + w_q q with w_p = sin((1−β)θ)/sin θ and w_q = sin(βθ)/sin θ,
    /// cos θ = p·q; erratum 6). Equal to the paper's forms q0 (q0⁻¹ q1)ᵗ = q1 (q1⁻¹ q0)¹⁻ᵗ =
    /// (q0 q1⁻¹)¹⁻ᵗ q1 = (q1 q0⁻¹)ᵗ q0 once `end` is put on the same hemisphere as `self`.
    ///
    /// Robust at the edges: `slerp(a, b, 0) == a` and `slerp(a, b, 1) == ±b` exactly; nearly
    /// equal inputs (sin θ → 0) fall back to normalized lerp, which there agrees to rounding;
    /// nearly opposite quaternions are the same rotation, so after the sign flip θ ≤ π/2 and
    /// nothing is ill-conditioned. `t` outside [0, 1] extrapolates along the same great circle.
    /// Precondition: unit inputs.
    ///
    /// ```
    /// use putar::DQuat;
    /// let a = DQuat::from_rotation_y(0.2);
    /// let b = DQuat::from_rotation_y(1.4);
    /// assert!(a.slerp(b, 0.25).abs_diff_eq(DQuat::from_rotation_y(0.5), 1e-15));
    /// assert_eq!(a.slerp(b, 0.0), a);
    /// ```
    #[inline]
    pub fn slerp(self, end: Self, t: T) -> Self {
        let d = self.dot(end);
        let (end, d) = if d < T::ZERO { (-end, -d) } else { (end, d) };
        self.slerp_unflipped(end, d, t)
    }

    /// Slerp without the sign flip: follows the great arc of S³ from `self` to `end` as given,
    /// so when `self·end < 0` the rotation goes the long way round (more than 180°). For the
    /// exactly antipodal pair (q, −q) the arc is not unique; the one through a fixed
    /// perpendicular quaternion is taken.
    ///
    /// ```
    /// use putar::DQuat;
    /// let a = DQuat::IDENTITY;
    /// let b = -DQuat::from_rotation_z(0.5); // same rotation as +0.5 about z, other hemisphere
    /// let mid = a.slerp_long(b, 0.5);
    /// assert!(mid.rotation_eq(DQuat::from_rotation_z(0.25 - std::f64::consts::PI), 1e-14));
    /// ```
    pub fn slerp_long(self, end: Self, t: T) -> Self {
        let d = self.dot(end);
        if d > -T::ONE + T::EPSILON {
            return self.slerp_unflipped(end, d, t);
        }
        // Antipodal: go through a quaternion perpendicular to self in R⁴.
        let perp = Self::from_xyzw(-self.y, self.x, -self.w, self.z);
        let (s, c) = (t * T::PI).sin_cos();
        self * c + perp * s
    }

    #[inline(always)]
    fn slerp_unflipped(self, end: Self, d: T, t: T) -> Self {
        if d > T::ONE - T::EPSILON {
            // θ below √(2ε): sin θ has no digits left, but the chord is within ε/4 of the arc,
            // so plain weights (1 − t, t) are already unit to rounding and hit both ends exactly.
            return self * (T::ONE - t) + end * t;
        }
        let theta = d.acos();
        let s = theta.sin();
        let wa = ((T::ONE - t) * theta).sin() / s;
        let wb = (t * theta).sin() / s;
        self * wa + end * wb
    }
}
