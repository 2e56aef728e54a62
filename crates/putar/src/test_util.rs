//! Helpers shared by the unit tests: one reproducible pseudo-random generator and one bitwise
//! comparison, so each kernel-against-reference test does not carry its own copies.

use crate::real::Real;

/// Advances a xorshift64 state (Marsaglia's 13/7/17 triple) and returns it: cheap,
/// reproducible test inputs from any nonzero seed.
pub(crate) fn xorshift(state: &mut u64) -> u64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    *state
}

/// True when `a` and `b` hold the same bits lane by lane, where any NaN matches any NaN
/// (kernels need not agree on NaN payloads).
pub(crate) fn same_bits<T: Real, const N: usize>(a: [T; N], b: [T; N]) -> bool {
    (0..N).all(|k| a[k].to_bits_u64() == b[k].to_bits_u64() || (a[k].is_nan() && b[k].is_nan()))
}

/// f32 angles at the edges of the f32 sine/cosine paths: the reduction-free range's ends
/// (f32's `PI` is just beyond them), signed zeros and a tiny angle.
pub(crate) const F32_TRIG_EDGES: [f32; 7] = [
    crate::simd::trig::SMALL_ANGLE_F32,
    -crate::simd::trig::SMALL_ANGLE_F32,
    core::f32::consts::PI,
    -core::f32::consts::PI,
    0.0,
    -0.0,
    1e-30,
];

/// A double-double hi + lo (|lo| ≤ ulp(hi)/2): about 106 bits, for the f64 references.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Dd(pub(crate) f64, pub(crate) f64);

/// a + b = s + e exactly (Knuth).
fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let v = s - a;
    Dd(s, (a - (s - v)) + (b - v))
}

impl Dd {
    pub(crate) fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.0, o.0);
        let t = two_sum(self.1, o.1);
        let s = two_sum(s.0, s.1 + t.0);
        two_sum(s.0, s.1 + t.1)
    }
    pub(crate) fn sub(self, o: Dd) -> Dd {
        self.add(o.neg())
    }
    pub(crate) fn mul(self, o: Dd) -> Dd {
        // The product's low part by a fused multiply-add (exact).
        let p = self.0 * o.0;
        let e = self.0.mul_add(o.0, -p) + (self.0 * o.1 + self.1 * o.0);
        two_sum(p, e)
    }
    pub(crate) fn div(self, d: f64) -> Dd {
        let q = self.0 / d;
        let r = self.add(Dd(-q * d, -(q.mul_add(d, -q * d))));
        two_sum(q, (r.0 + r.1) / d)
    }
    pub(crate) fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }
}

/// sin x and cos x as double-doubles, independently of the kernels: k from the library's
/// rounding of x·2/π, x − k·π/2 with π/2 as four doubles (to 3e-66, other constants than the
/// kernels') and exact products, then the Taylor series to 2^-110 (|x| up to about 1e15).
pub(crate) fn sin_cos_dd(x: f64) -> (Dd, Dd) {
    const HALF_PI: [f64; 4] = [
        core::f64::consts::FRAC_PI_2,
        6.123_233_995_736_766e-17,
        -1.497_384_904_859_169_8e-33,
        5.562_271_104_316_826e-50,
    ];
    let k = (x * core::f64::consts::FRAC_2_PI).round();
    let mut r = Dd(x, 0.0);
    for p in HALF_PI {
        let q = k * p;
        r = r.add(Dd(-q, -(k.mul_add(p, -q))));
    }
    let z = r.mul(r);
    let (mut s, mut c) = (r, Dd(1.0, 0.0));
    let (mut ts, mut tc) = (r, Dd(1.0, 0.0));
    for n in 1..16 {
        let n = n as f64;
        ts = ts.mul(z).div(-(2.0 * n) * (2.0 * n + 1.0));
        tc = tc.mul(z).div(-(2.0 * n - 1.0) * (2.0 * n));
        s = s.add(ts);
        c = c.add(tc);
    }
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, s.neg()),
        2 => (s.neg(), c.neg()),
        _ => (c.neg(), s),
    }
}

/// |v − exact| in ulps of the exact value (the spacing of doubles in its binade).
pub(crate) fn ulp_error(v: f64, exact: Dd) -> f64 {
    let ulp = f64::from_bits((exact.0.abs().to_bits() >> 52) << 52) * f64::EPSILON;
    (((v - exact.0) - exact.1) / ulp.max(5e-324)).abs()
}

/// The Hamilton product of two double-double quaternions `[x, y, z, w]`.
pub(crate) fn dd_quat_mul(a: [Dd; 4], b: [Dd; 4]) -> [Dd; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw.mul(bx).add(ax.mul(bw)).add(ay.mul(bz)).sub(az.mul(by)),
        aw.mul(by).sub(ax.mul(bz)).add(ay.mul(bw)).add(az.mul(bx)),
        aw.mul(bz).add(ax.mul(by)).sub(ay.mul(bx)).add(az.mul(bw)),
        aw.mul(bw).sub(ax.mul(bx)).sub(ay.mul(by)).sub(az.mul(bz)),
    ]
}

/// The rotation by `angle` about coordinate axis `i` (0, 1, 2) as a double-double quaternion
/// (sin and cos of angle/2 from [`sin_cos_dd`]; angle/2 is exact).
pub(crate) fn dd_axis_quat(i: usize, angle: f64) -> [Dd; 4] {
    let (s, c) = sin_cos_dd(angle * 0.5);
    let mut q = [Dd(0.0, 0.0), Dd(0.0, 0.0), Dd(0.0, 0.0), c];
    q[i] = s;
    q
}

/// Angles for the f64 constructor tests: uniform in ±π (half), ±2e5 (a quarter), and the
/// adversarial ones in turn (0, −0, ±π, ±π/2, ±2π, near multiples of π, tiny, subnormal).
pub(crate) fn test_angles(seed: u64, n: usize) -> std::vec::Vec<f64> {
    use core::f64::consts::{FRAC_PI_2, PI};
    let special = [
        0.0,
        -0.0,
        PI,
        -PI,
        FRAC_PI_2,
        -FRAC_PI_2,
        2.0 * PI,
        -2.0 * PI,
        29.0 * PI, // (29·π/2)·2: its half is the f64 nearest a multiple of π/2 below 1e6
        91.106_186_954_104,
        1e-10,
        -3e-200,
        5e-324,
        1e5,
    ];
    let mut st = seed;
    (0..n)
        .map(|i| {
            let u = (xorshift(&mut st) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            match i % 4 {
                0 | 1 => u * core::f64::consts::PI,
                2 => u * 2e5,
                _ => special[(i / 4) % special.len()] * if i % 8 == 3 { 1.0 } else { 1.0 + 1e-15 },
            }
        })
        .collect()
}
