//! Finite rotation groups (the symmetry groups of the Platonic solids, prisms and pyramids) and
//! reduction of a rotation by a group to its smallest equivalent, as scipy's
//! `Rotation.create_group` / `Rotation.reduce` provide.
//!
//! Elements are unit quaternions, one per rotation (of q and −q only one is listed).

use alloc::vec::Vec;

use crate::{Error, Quaternion, Real, Vector3};

/// The finite subgroups of SO(3) up to conjugacy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RotationGroup {
    /// Icosahedral group I (60 rotations).
    Icosahedral,
    /// Octahedral group O (24 rotations).
    Octahedral,
    /// Tetrahedral group T (12 rotations).
    Tetrahedral,
    /// Dihedral group Dn (2n rotations): n turns about the axis and n half turns about
    /// perpendicular axes.
    Dihedral(usize),
    /// Cyclic group Cn (n rotations) about the axis.
    Cyclic(usize),
}

impl RotationGroup {
    /// Parses scipy's group names "I", "O", "T", "Dn", "Cn" (n ≥ 1).
    ///
    /// ```
    /// use putar::RotationGroup;
    /// assert_eq!(RotationGroup::parse("D6").unwrap(), RotationGroup::Dihedral(6));
    /// assert!(RotationGroup::parse("C0").is_err() && RotationGroup::parse("Q").is_err());
    /// ```
    pub fn parse(name: &str) -> Result<Self, Error> {
        let bad = |reason: &str| Error::Parse {
            what: "rotation group",
            reason: alloc::format!("{name:?}: {reason}"),
        };
        match name {
            "I" => return Ok(Self::Icosahedral),
            "O" => return Ok(Self::Octahedral),
            "T" => return Ok(Self::Tetrahedral),
            _ => {}
        }
        let (sym, digits) = name.split_at(name.len().min(1));
        if !(sym == "C" || sym == "D") || digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return Err(bad("must be one of 'I', 'O', 'T', 'Dn', 'Cn'"));
        }
        let n: usize = digits.parse().map_err(|_| bad("order too large"))?;
        if n < 1 {
            return Err(bad("group order must be positive"));
        }
        Ok(if sym == "C" { Self::Cyclic(n) } else { Self::Dihedral(n) })
    }

    /// Number of rotations in the group.
    ///
    /// ```
    /// assert_eq!(putar::RotationGroup::Icosahedral.order(), 60);
    /// ```
    pub fn order(self) -> usize {
        match self {
            Self::Icosahedral => 60,
            Self::Octahedral => 24,
            Self::Tetrahedral => 12,
            Self::Dihedral(n) => 2 * n,
            Self::Cyclic(n) => n,
        }
    }

    /// The group's rotations. `axis` (0 = x, 1 = y, 2 = z) is the main axis of Cn and Dn; the
    /// polyhedral groups have their 2-fold (T, I) or 4-fold (O) axes along x, y, z.
    ///
    /// ```
    /// use putar::{DQuat, RotationGroup};
    /// let g: Vec<DQuat> = RotationGroup::Cyclic(4).elements(2);
    /// assert!(g[1].rotation_eq(DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2), 1e-15));
    /// ```
    pub fn elements<T: Real>(self, axis: usize) -> Vec<Quaternion<T>> {
        let axis = axis.min(2);
        let about = |theta: f64, base: [f64; 3]| {
            // base is expressed with the main axis first: (main, next, next-next), rotated into
            // place so that the main axis lands on `axis`.
            let mut v = [0.0; 3];
            for k in 0..3 {
                v[(k + axis) % 3] = base[k];
            }
            Quaternion::from_rotation_vector(Vector3::from_array(v.map(T::from_f64)) * T::from_f64(theta))
        };
        match self {
            Self::Cyclic(n) => {
                (0..n).map(|k| about(core::f64::consts::TAU * k as f64 / n as f64, [1.0, 0.0, 0.0])).collect()
            }
            Self::Dihedral(n) => {
                let mut g = Self::Cyclic(n).elements(axis);
                for k in 0..n {
                    let t = core::f64::consts::PI * k as f64 / n as f64;
                    g.push(about(core::f64::consts::PI, [0.0, t.cos(), t.sin()]));
                }
                g
            }
            Self::Tetrahedral => tetrahedral(),
            Self::Octahedral => {
                let mut g = tetrahedral();
                let c = core::f64::consts::FRAC_1_SQRT_2;
                // c·(e_i ± e_j) for the 6 pairs of quaternion components, i < j.
                for i in 0..4 {
                    for j in i + 1..4 {
                        for s in [1.0, -1.0] {
                            let mut q = [0.0; 4];
                            q[i] = c;
                            q[j] = s * c;
                            g.push(Quaternion::from_array(q.map(T::from_f64)));
                        }
                    }
                }
                g
            }
            Self::Icosahedral => {
                let mut g = tetrahedral();
                let phi = (1.0 + 5.0f64.sqrt()) / 2.0;
                let base = [0.5, 0.5 / phi, phi / 2.0, 0.0];
                // Even permutations of (a, b, c, 0) in x, y, z, w order, all signs of the
                // non-zero entries, one of each ±q pair (first non-zero entry positive).
                for p in permutations4().into_iter().filter(is_even) {
                    for signs in 0..8u32 {
                        let mut q = [0.0; 4];
                        let mut bit = 0;
                        for (k, &src) in p.iter().enumerate() {
                            let v = base[src];
                            if v != 0.0 {
                                q[k] = if signs & (1 << bit) != 0 { -v } else { v };
                                bit += 1;
                            }
                        }
                        let first = q.iter().copied().find(|v| *v != 0.0).unwrap_or(1.0);
                        if first > 0.0 {
                            g.push(Quaternion::from_array(q.map(T::from_f64)));
                        }
                    }
                }
                g
            }
        }
    }
}

fn tetrahedral<T: Real>() -> Vec<Quaternion<T>> {
    let mut g: Vec<Quaternion<T>> = (0..4)
        .map(|i| {
            let mut q = [T::ZERO; 4];
            q[i] = T::ONE;
            Quaternion::from_array(q)
        })
        .collect();
    for s in 0..8u32 {
        let sign = |b: u32| if s & (1 << b) != 0 { -T::HALF } else { T::HALF };
        g.push(Quaternion::from_xyzw(T::HALF, sign(0), sign(1), sign(2)));
    }
    g
}

fn permutations4() -> Vec<[usize; 4]> {
    let mut out = Vec::new();
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..4 {
                for d in 0..4 {
                    let p = [a, b, c, d];
                    if a != b && a != c && a != d && b != c && b != d && c != d {
                        out.push(p);
                    }
                }
            }
        }
    }
    out
}

fn is_even(p: &[usize; 4]) -> bool {
    let mut inversions = 0;
    for i in 0..4 {
        for j in i + 1..4 {
            if p[i] > p[j] {
                inversions += 1;
            }
        }
    }
    inversions % 2 == 0
}

impl<T: Real> Quaternion<T> {
    /// Reduces the rotation by symmetry groups: among all l·self·r with l from `left` and r
    /// from `right` (an empty slice stands for the identity alone), returns the one with the
    /// largest |w| (the smallest rotation angle) and the indices of the l and r used (0 for an
    /// empty side). Ties go to the first pair in (l, r) order.
    ///
    /// ```
    /// use putar::{DQuat, RotationGroup};
    /// let g: Vec<DQuat> = RotationGroup::Octahedral.elements(2);
    /// let q = DQuat::from_rotation_z(1.6); // 90° + 0.0292 rad
    /// let (r, _, _) = q.reduce_by(&g, &[]);
    /// assert!((r.angle() - (1.6 - std::f64::consts::FRAC_PI_2)).abs() < 1e-12);
    /// ```
    pub fn reduce_by(self, left: &[Self], right: &[Self]) -> (Self, usize, usize) {
        let id = [Self::IDENTITY];
        let l = if left.is_empty() { &id[..] } else { left };
        let r = if right.is_empty() { &id[..] } else { right };
        let mut best = (T::NEG_ONE, 0usize, 0usize);
        for (i, li) in l.iter().enumerate() {
            let lp = *li * self;
            for (j, rj) in r.iter().enumerate() {
                // Scalar part of (l p) r only.
                let w = (lp.w * rj.w - lp.x * rj.x - lp.y * rj.y - lp.z * rj.z).abs();
                if w > best.0 {
                    best = (w, i, j);
                }
            }
        }
        let (_, i, j) = best;
        (l[i] * (self * r[j]), i, j)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DQuat;

    fn contains(g: &[DQuat], q: DQuat) -> bool {
        g.iter().any(|e| e.rotation_eq(q, 1e-9))
    }

    #[test]
    fn groups_have_right_size_are_closed_and_unit() {
        let mut all =
            alloc::vec![RotationGroup::Icosahedral, RotationGroup::Octahedral, RotationGroup::Tetrahedral];
        for n in 1..=7 {
            all.push(RotationGroup::Cyclic(n));
            all.push(RotationGroup::Dihedral(n));
        }
        for grp in all {
            for axis in 0..3 {
                let g: Vec<DQuat> = grp.elements(axis);
                assert_eq!(g.len(), grp.order(), "{grp:?}");
                for (i, a) in g.iter().enumerate() {
                    assert!((a.length() - 1.0).abs() < 1e-15);
                    for b in &g[i + 1..] {
                        assert!(!a.rotation_eq(*b, 1e-6), "{grp:?}: duplicate");
                    }
                    for b in &g {
                        assert!(contains(&g, *a * *b), "{grp:?} not closed");
                    }
                }
            }
        }
    }

    #[test]
    fn reduction_maps_group_elements_to_identity() {
        let g: Vec<DQuat> = RotationGroup::Icosahedral.elements(2);
        for q in &g {
            let (r, i, _) = q.reduce_by(&g, &[]);
            assert!(r.angle() < 1e-12);
            assert!((g[i] * *q).angle() < 1e-12);
        }
        let (r, i, j) = DQuat::from_rotation_x(0.3).reduce_by(&[], &[]);
        assert!(r.rotation_eq(DQuat::from_rotation_x(0.3), 1e-15) && i == 0 && j == 0);
    }

    #[test]
    fn parse_errors() {
        for bad in ["", "X", "C", "Cx", "D-1", "C0", "I2"] {
            assert!(RotationGroup::parse(bad).is_err(), "{bad}");
        }
        assert_eq!(RotationGroup::parse("C12").unwrap(), RotationGroup::Cyclic(12));
    }
}
