//! Helpers shared by the integration tests (each test file includes this with `mod common;`).

// Each test crate uses a different subset of these.
#![allow(dead_code)]

use putar::{DQuat, DVec3, Real, Vector3};
use std::f64::consts::TAU;

/// SplitMix64: a small deterministic generator, so every random test is reproducible and no
/// test needs an extra dependency. Test files add their own samplers in `impl Rng` blocks.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = ((self.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64;
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
    }

    /// Uniform random unit quaternion (Shoemake's method).
    pub fn quat(&mut self) -> DQuat {
        let (u1, u2, u3) = (self.uniform(), self.uniform(), self.uniform());
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        let (s2, c2) = (TAU * u2).sin_cos();
        let (s3, c3) = (TAU * u3).sin_cos();
        DQuat::from_xyzw(a * s2, a * c2, b * s3, b * c3)
    }

    /// Uniform on the unit sphere: z uniform in [−1, 1], longitude uniform.
    pub fn unit_vec(&mut self) -> DVec3 {
        let z = 2.0 * self.uniform() - 1.0;
        let phi = TAU * self.uniform();
        let r = (1.0 - z * z).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    }
}

/// The coordinate axes, face and body diagonals and one skew direction, each with its
/// negation, as unit vectors in `T` (normalised in f64, then again in `T`): the directions
/// where half turns and antiparallel pairs are most likely to hit an exact zero.
pub fn axes_and_diagonals<T: Real>() -> Vec<Vector3<T>> {
    let mut out = Vec::new();
    for (x, y, z) in [
        (1.0, 0.0, 0.0),
        (0.0, 1.0, 0.0),
        (0.0, 0.0, 1.0),
        (1.0, 1.0, 0.0),
        (1.0, -1.0, 0.0),
        (0.0, 1.0, 1.0),
        (0.0, 1.0, -1.0),
        (1.0, 0.0, 1.0),
        (-1.0, 0.0, 1.0),
        (1.0, 0.0, -1.0),
        (1.0, 1.0, 1.0),
        (-1.0, 1.0, 1.0),
        (1.0, -1.0, 1.0),
        (1.0, 1.0, -1.0),
        (-1.0, 2.0, -3.0),
    ] {
        let v = Vector3::<f64>::new(x, y, z).normalize();
        out.push(v.cast::<T>().normalize());
        out.push((-v).cast::<T>().normalize());
    }
    out
}

/// a·b − c·d with one rounding (Kahan's algorithm with fused multiply-adds).
pub fn dop(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let p = c * d;
    let e = c.mul_add(d, -p);
    a.mul_add(b, -p) - e
}

/// Shortest-path slerp in f64 written without the library's slerp: a·(a⁻¹b)ᵗ through the
/// relative rotation's atan2 half angle (accurate for nearly equal inputs too), the short way
/// round (`short`) or the long way.
pub fn slerp_reference(a: DQuat, b: DQuat, t: f64, short: bool) -> DQuat {
    let r = a.conjugate() * b;
    let r = if (r.w < 0.0) == short { -r } else { r };
    let v = r.xyz();
    let n = v.length();
    if n == 0.0 {
        return a;
    }
    let half = n.atan2(r.w) * t;
    a * DQuat::from_scalar_vector(half.cos(), v * (half.sin() / n))
}

/// `both!(test_name, body)`: a test running the generic `body::<f32>()` and `body::<f64>()`.
#[allow(unused_macros)]
macro_rules! both {
    ($name:ident, $body:ident) => {
        #[test]
        fn $name() {
            $body::<f32>();
            $body::<f64>();
        }
    };
}
