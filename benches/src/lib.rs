//! Benchmarks and accuracy reports of putar against peer libraries (glam, nalgebra, cgmath,
//! ultraviolet): shared input generation and conversions into each library's types, so every
//! library sees the same numbers.
//!
//! The criterion benchmarks live in `benches/benches/`, the report generators in
//! `benches/src/bin/` (`report` writes docs/benchmarks.md, `accuracy` writes docs/accuracy.md).

use putar::{DQuat, DVec3};

/// splitmix64: small, fast, deterministic.
///
/// ```
/// let mut a = putar_benches::Rng::new(7);
/// let mut b = putar_benches::Rng::new(7);
/// assert_eq!(a.next_u64(), b.next_u64());
/// ```
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator with the given seed.
    ///
    /// ```
    /// let _ = putar_benches::Rng::new(1);
    /// ```
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    /// Next 64 random bits.
    ///
    /// ```
    /// assert_ne!(putar_benches::Rng::new(1).next_u64(), putar_benches::Rng::new(2).next_u64());
    /// ```
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    ///
    /// ```
    /// let u = putar_benches::Rng::new(3).unit();
    /// assert!((0.0..1.0).contains(&u));
    /// ```
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    ///
    /// ```
    /// let u = putar_benches::Rng::new(3).range(-2.0, 2.0);
    /// assert!((-2.0..2.0).contains(&u));
    /// ```
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Standard normal (Box–Muller).
    ///
    /// ```
    /// assert!(putar_benches::Rng::new(4).normal().is_finite());
    /// ```
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.unit();
        let u2 = self.unit();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// Uniformly distributed unit quaternion (normalized 4-D Gaussian), w ≥ 0 not enforced.
    ///
    /// ```
    /// let q = putar_benches::Rng::new(5).unit_quat();
    /// assert!((q.length() - 1.0).abs() < 1e-15);
    /// ```
    pub fn unit_quat(&mut self) -> DQuat {
        DQuat::from_xyzw(self.normal(), self.normal(), self.normal(), self.normal()).normalize()
    }

    /// Uniformly distributed unit vector.
    ///
    /// ```
    /// let v = putar_benches::Rng::new(6).unit_vec();
    /// assert!((v.length() - 1.0).abs() < 1e-15);
    /// ```
    pub fn unit_vec(&mut self) -> DVec3 {
        DVec3::new(self.normal(), self.normal(), self.normal()).normalize()
    }

    /// Vector with components uniform in [−s, s).
    ///
    /// ```
    /// let v = putar_benches::Rng::new(6).vec(2.0);
    /// assert!(v.max_abs() <= 2.0);
    /// ```
    pub fn vec(&mut self, s: f64) -> DVec3 {
        DVec3::new(self.range(-s, s), self.range(-s, s), self.range(-s, s))
    }
}

/// Conversions of putar's f64 values into each peer's f32 and f64 types.
pub mod conv {
    use putar::{DMat3, DQuat, DVec3};

    /// To glam's f32 quaternion.
    ///
    /// ```
    /// let q = putar_benches::conv::glam_q(putar::DQuat::IDENTITY);
    /// assert_eq!(q, glam::Quat::IDENTITY);
    /// ```
    pub fn glam_q(q: DQuat) -> glam::Quat {
        glam::Quat::from_xyzw(q.x as f32, q.y as f32, q.z as f32, q.w as f32)
    }
    /// To glam's f64 quaternion.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::glam_dq(putar::DQuat::IDENTITY), glam::DQuat::IDENTITY);
    /// ```
    pub fn glam_dq(q: DQuat) -> glam::DQuat {
        glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w)
    }
    /// To glam's f32 vector.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::glam_v(putar::DVec3::X), glam::Vec3::X);
    /// ```
    pub fn glam_v(v: DVec3) -> glam::Vec3 {
        glam::Vec3::new(v.x as f32, v.y as f32, v.z as f32)
    }
    /// To glam's f64 vector.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::glam_dv(putar::DVec3::X), glam::DVec3::X);
    /// ```
    pub fn glam_dv(v: DVec3) -> glam::DVec3 {
        glam::DVec3::new(v.x, v.y, v.z)
    }
    /// To nalgebra's f32 unit quaternion (taken as unit without renormalizing).
    ///
    /// ```
    /// let q = putar_benches::conv::na_q(putar::DQuat::IDENTITY);
    /// assert_eq!(q.w, 1.0);
    /// ```
    pub fn na_q(q: DQuat) -> nalgebra::UnitQuaternion<f32> {
        nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(
            q.w as f32, q.x as f32, q.y as f32, q.z as f32,
        ))
    }
    /// To nalgebra's f64 unit quaternion.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::na_dq(putar::DQuat::IDENTITY).w, 1.0);
    /// ```
    pub fn na_dq(q: DQuat) -> nalgebra::UnitQuaternion<f64> {
        nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z))
    }
    /// To nalgebra's f32 vector.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::na_v(putar::DVec3::X).x, 1.0);
    /// ```
    pub fn na_v(v: DVec3) -> nalgebra::Vector3<f32> {
        nalgebra::Vector3::new(v.x as f32, v.y as f32, v.z as f32)
    }
    /// To nalgebra's f64 vector.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::na_dv(putar::DVec3::X).x, 1.0);
    /// ```
    pub fn na_dv(v: DVec3) -> nalgebra::Vector3<f64> {
        nalgebra::Vector3::new(v.x, v.y, v.z)
    }
    /// To cgmath's f32 quaternion.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::cg_q(putar::DQuat::IDENTITY).s, 1.0);
    /// ```
    pub fn cg_q(q: DQuat) -> cgmath::Quaternion<f32> {
        cgmath::Quaternion::new(q.w as f32, q.x as f32, q.y as f32, q.z as f32)
    }
    /// To cgmath's f64 quaternion.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::cg_dq(putar::DQuat::IDENTITY).s, 1.0);
    /// ```
    pub fn cg_dq(q: DQuat) -> cgmath::Quaternion<f64> {
        cgmath::Quaternion::new(q.w, q.x, q.y, q.z)
    }
    /// To cgmath's f32 vector.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::cg_v(putar::DVec3::X).x, 1.0);
    /// ```
    pub fn cg_v(v: DVec3) -> cgmath::Vector3<f32> {
        cgmath::Vector3::new(v.x as f32, v.y as f32, v.z as f32)
    }
    /// To cgmath's f64 vector.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::cg_dv(putar::DVec3::X).x, 1.0);
    /// ```
    pub fn cg_dv(v: DVec3) -> cgmath::Vector3<f64> {
        cgmath::Vector3::new(v.x, v.y, v.z)
    }
    /// To ultraviolet's f32 rotor (its quaternion-array correspondence).
    ///
    /// ```
    /// let r = putar_benches::conv::uv_r(putar::DQuat::IDENTITY);
    /// assert_eq!(r.s, 1.0);
    /// ```
    pub fn uv_r(q: DQuat) -> ultraviolet::Rotor3 {
        ultraviolet::Rotor3::from_quaternion_array([q.x as f32, q.y as f32, q.z as f32, q.w as f32])
    }
    /// To ultraviolet's f64 rotor.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::uv_dr(putar::DQuat::IDENTITY).s, 1.0);
    /// ```
    pub fn uv_dr(q: DQuat) -> ultraviolet::DRotor3 {
        ultraviolet::DRotor3::from_quaternion_array([q.x, q.y, q.z, q.w])
    }
    /// ultraviolet f32 rotor back to a putar quaternion (f64).
    ///
    /// ```
    /// let q = putar_benches::conv::from_uv_r(ultraviolet::Rotor3::identity());
    /// assert_eq!(q, putar::DQuat::IDENTITY);
    /// ```
    pub fn from_uv_r(r: ultraviolet::Rotor3) -> DQuat {
        let a = r.into_quaternion_array();
        DQuat::from_xyzw(a[0] as f64, a[1] as f64, a[2] as f64, a[3] as f64)
    }
    /// To ultraviolet's f32 vector.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::uv_v(putar::DVec3::X).x, 1.0);
    /// ```
    pub fn uv_v(v: DVec3) -> ultraviolet::Vec3 {
        ultraviolet::Vec3::new(v.x as f32, v.y as f32, v.z as f32)
    }
    /// To ultraviolet's f64 vector.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::uv_dv(putar::DVec3::X).x, 1.0);
    /// ```
    pub fn uv_dv(v: DVec3) -> ultraviolet::DVec3 {
        ultraviolet::DVec3::new(v.x, v.y, v.z)
    }
    /// A putar f64 matrix as glam's f32 matrix.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::glam_m(&putar::DMat3::IDENTITY), glam::Mat3::IDENTITY);
    /// ```
    pub fn glam_m(m: &DMat3) -> glam::Mat3 {
        glam::Mat3::from_cols(glam_v(m.x_axis), glam_v(m.y_axis), glam_v(m.z_axis))
    }
    /// A putar f64 matrix as glam's f64 matrix.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::glam_dm(&putar::DMat3::IDENTITY), glam::DMat3::IDENTITY);
    /// ```
    pub fn glam_dm(m: &DMat3) -> glam::DMat3 {
        glam::DMat3::from_cols(glam_dv(m.x_axis), glam_dv(m.y_axis), glam_dv(m.z_axis))
    }
    /// As nalgebra's f32 rotation matrix (taken as a rotation without checks).
    ///
    /// ```
    /// let r = putar_benches::conv::na_m(&putar::DMat3::IDENTITY);
    /// assert_eq!(r.matrix()[(0, 0)], 1.0);
    /// ```
    pub fn na_m(m: &DMat3) -> nalgebra::Rotation3<f32> {
        nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_columns(&[
            na_v(m.x_axis),
            na_v(m.y_axis),
            na_v(m.z_axis),
        ]))
    }
    /// As nalgebra's f64 rotation matrix.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::na_dm(&putar::DMat3::IDENTITY).matrix()[(1, 1)], 1.0);
    /// ```
    pub fn na_dm(m: &DMat3) -> nalgebra::Rotation3<f64> {
        nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_columns(&[
            na_dv(m.x_axis),
            na_dv(m.y_axis),
            na_dv(m.z_axis),
        ]))
    }
    /// As cgmath's f32 matrix.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::cg_m(&putar::DMat3::IDENTITY).x.x, 1.0);
    /// ```
    pub fn cg_m(m: &DMat3) -> cgmath::Matrix3<f32> {
        cgmath::Matrix3::from_cols(cg_v(m.x_axis), cg_v(m.y_axis), cg_v(m.z_axis))
    }
    /// As cgmath's f64 matrix.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::cg_dm(&putar::DMat3::IDENTITY).y.y, 1.0);
    /// ```
    pub fn cg_dm(m: &DMat3) -> cgmath::Matrix3<f64> {
        cgmath::Matrix3::from_cols(cg_dv(m.x_axis), cg_dv(m.y_axis), cg_dv(m.z_axis))
    }
    /// As ultraviolet's f32 matrix.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::uv_m(&putar::DMat3::IDENTITY).cols[0].x, 1.0);
    /// ```
    pub fn uv_m(m: &DMat3) -> ultraviolet::Mat3 {
        ultraviolet::Mat3::new(uv_v(m.x_axis), uv_v(m.y_axis), uv_v(m.z_axis))
    }
    /// As ultraviolet's f64 matrix.
    ///
    /// ```
    /// assert_eq!(putar_benches::conv::uv_dm(&putar::DMat3::IDENTITY).cols[2].z, 1.0);
    /// ```
    pub fn uv_dm(m: &DMat3) -> ultraviolet::DMat3 {
        ultraviolet::DMat3::new(uv_dv(m.x_axis), uv_dv(m.y_axis), uv_dv(m.z_axis))
    }
}
