//! Smallest-three quaternion compression into 32, 48 and 64 bits.
//!
//! A unit quaternion has one component of magnitude at least ½; storing which one (2 bits)
//! and the other three, each in [−1/√2, 1/√2], lets the largest be rebuilt as
//! √(1 − a² − b² − c²) (it is made non-negative first, which is free since q and −q are the
//! same rotation). Each small component is quantized uniformly to one of 2M + 1 levels
//! k·(1/√2)/M, k = −M … M, so 0 and the identity are exact and a non-zero decoded component
//! always has the sign of the original.
//!
//! | format | layout | levels M | max rotation error (measured, 10⁶ random + edge cases) |
//! |---|---|---|---|
//! | 32 bit | index 2 + 3 × 10 | 511 | 0.152° (2.65e-3 rad) |
//! | 48 bit | index 2 + 3 × 15 (+ 1 spare) | 16383 | 0.0047° (8.2e-5 rad) |
//! | 64 bit | index 2 + 3 × 20 (+ 2 spare) | 524287 | 0.000147° (2.56e-6 rad) |
//!
//! `tests/compress.rs` asserts 2.8e-3, 8.7e-5 and 2.8e-6 rad. The encoder picks, among the
//! two nearest levels of each small component, the combination that decodes closest to the
//! input (plain rounding gives 0.24°, 0.0080° and 0.00023°). Unpacking accepts any bit pattern and
//! always returns a unit quaternion; the `try_unpack*` forms reject patterns no packer
//! produces (three components whose squares sum past 1, or spare bits set).

use crate::{Error, Quaternion, Real};

const RANGE: f64 = core::f64::consts::FRAC_1_SQRT_2;

/// Index of the largest component, and the other three (in x, y, z, w order without it)
/// quantized to `bits` bits each, of the unit quaternion `q` with its largest made positive.
///
/// Rounding each component to its nearest level is not the best encoding: the rebuilt largest
/// component absorbs all three rounding errors. So the encoder tries both neighbouring levels
/// of each component (8 candidates) and keeps the one whose decoding is closest to `q`.
fn encode<T: Real>(q: Quaternion<T>, bits: u32) -> (u64, [u64; 3]) {
    let a = q.cast::<f64>().to_array();
    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]).sqrt();
    let mut largest = 0;
    for (i, c) in a.iter().enumerate().skip(1) {
        if c.abs() > a[largest].abs() {
            largest = i;
        }
    }
    let scale = if a[largest] < 0.0 { -1.0 / n } else { 1.0 / n };
    let unit = [a[0] * scale, a[1] * scale, a[2] * scale, a[3] * scale];
    let m = ((1u64 << (bits - 1)) - 1) as f64;
    let mut lo = [0.0f64; 3];
    let mut j = 0;
    for (i, &c) in unit.iter().enumerate() {
        if i != largest {
            lo[j] = (c / RANGE * m).floor().clamp(-m, m);
            j += 1;
        }
    }
    let mut best = (f64::NEG_INFINITY, [0u64; 3]);
    for choice in 0..8u32 {
        let mut k = [0u64; 3];
        for (t, kk) in k.iter_mut().enumerate() {
            let level = (lo[t] + ((choice >> t) & 1) as f64).min(m);
            // NaN input: `as` saturates to 0, never panics.
            *kk = (level + m) as u64;
        }
        let (d, _) = decode::<f64>(largest as u64, k, bits);
        let dot = d.to_array().iter().zip(&unit).map(|(x, y)| x * y).sum::<f64>();
        if dot > best.0 {
            best = (dot, k);
        }
    }
    (largest as u64, best.1)
}

/// Rebuilds the quaternion; the flag says whether the encoding was one a packer produces.
fn decode<T: Real>(largest: u64, k: [u64; 3], bits: u32) -> (Quaternion<T>, bool) {
    let m = ((1u64 << (bits - 1)) - 1) as f64;
    let mut small = [0.0f64; 3];
    let mut valid = true;
    let top = 2 * m as u64;
    for (s, &kk) in small.iter_mut().zip(&k) {
        valid &= kk <= top; // the all-ones pattern is not a level
        *s = (kk.min(top) as f64 - m) / m * RANGE;
    }
    let sum = small[0] * small[0] + small[1] * small[1] + small[2] * small[2];
    // A packer's three small components satisfy Σ ≤ 1 − ¼ (the largest is at least ½), up to
    // quantization.
    valid &= sum <= 0.75 + 3.0 * RANGE / m;
    let big = (1.0 - sum).max(0.0).sqrt();
    let mut a = [0.0f64; 4];
    let mut j = 0;
    for (i, v) in a.iter_mut().enumerate() {
        if i as u64 == largest {
            *v = big;
        } else {
            *v = small[j];
            j += 1;
        }
    }
    let q = Quaternion::from_array(a).normalize();
    (q.cast::<T>(), valid)
}

fn invalid(what: &'static str) -> Error {
    Error::OutOfRange {
        what,
        value: f64::NAN,
        expected: "a bit pattern produced by the matching pack function",
    }
}

impl<T: Real> Quaternion<T> {
    /// Packs into 32 bits: bits 31–30 the index of the largest component (0 = x … 3 = w),
    /// then three 10-bit fields (the other components in x, y, z, w order, most significant
    /// first). Max rotation error 0.152° (see the [module table](crate::compress)).
    /// Precondition: unit and finite (a non-unit input is normalized; NaN gives garbage bits,
    /// never a panic).
    ///
    /// ```
    /// use putar::Quat;
    /// let q = Quat::from_rotation_y(1.0);
    /// let back = Quat::unpack32(q.pack32());
    /// assert!(back.angle_between(q) < 2.8e-3);
    /// assert_eq!(Quat::unpack32(Quat::IDENTITY.pack32()), Quat::IDENTITY);
    /// ```
    pub fn pack32(self) -> u32 {
        let (i, k) = encode(self, 10);
        ((i << 30) | (k[0] << 20) | (k[1] << 10) | k[2]) as u32
    }

    /// Unpacks [`Quaternion::pack32`]. Any bit pattern gives a unit quaternion.
    ///
    /// ```
    /// let q = putar::DQuat::unpack32(0xC000_0000 | (511 << 20) | (511 << 10) | 511);
    /// assert_eq!(q, putar::DQuat::IDENTITY);
    /// ```
    pub fn unpack32(bits: u32) -> Self {
        Self::decode32(bits).0
    }

    /// Checked [`Quaternion::unpack32`]: errors for patterns no packer produces.
    ///
    /// ```
    /// use putar::Quat;
    /// assert!(Quat::try_unpack32(Quat::from_rotation_x(0.4).pack32()).is_ok());
    /// assert!(Quat::try_unpack32(u32::MAX).is_err());
    /// ```
    pub fn try_unpack32(bits: u32) -> Result<Self, Error> {
        match Self::decode32(bits) {
            (q, true) => Ok(q),
            _ => Err(invalid("packed 32-bit quaternion")),
        }
    }

    fn decode32(bits: u32) -> (Self, bool) {
        let b = bits as u64;
        let f = |s: u32| (b >> s) & 0x3FF;
        decode(b >> 30, [f(20), f(10), f(0)], 10)
    }

    /// Packs into 48 bits as three `u16` (little end first: `[bits 0–15, 16–31, 32–47]` of
    /// the 48-bit value): bits 46–45 the index of the largest component, then three 15-bit
    /// fields, bit 47 zero. Max rotation error 0.0047°.
    ///
    /// ```
    /// use putar::DQuat;
    /// let q = DQuat::from_rotation_z(2.0);
    /// assert!(DQuat::unpack48(q.pack48()).angle_between(q) < 8.7e-5);
    /// ```
    pub fn pack48(self) -> [u16; 3] {
        let (i, k) = encode(self, 15);
        let v = (i << 45) | (k[0] << 30) | (k[1] << 15) | k[2];
        [v as u16, (v >> 16) as u16, (v >> 32) as u16]
    }

    /// Unpacks [`Quaternion::pack48`]. Any bit pattern gives a unit quaternion.
    ///
    /// ```
    /// use putar::Quat;
    /// assert_eq!(Quat::unpack48(Quat::IDENTITY.pack48()), Quat::IDENTITY);
    /// ```
    pub fn unpack48(words: [u16; 3]) -> Self {
        Self::decode48(words).0
    }

    /// Checked [`Quaternion::unpack48`]: errors for patterns no packer produces (including a
    /// set spare bit 47).
    ///
    /// ```
    /// use putar::Quat;
    /// assert!(Quat::try_unpack48(Quat::from_rotation_x(0.4).pack48()).is_ok());
    /// assert!(Quat::try_unpack48([0, 0, 0x8000]).is_err());
    /// ```
    pub fn try_unpack48(words: [u16; 3]) -> Result<Self, Error> {
        match Self::decode48(words) {
            (q, true) if words[2] & 0x8000 == 0 => Ok(q),
            _ => Err(invalid("packed 48-bit quaternion")),
        }
    }

    fn decode48(words: [u16; 3]) -> (Self, bool) {
        let v = words[0] as u64 | (words[1] as u64) << 16 | (words[2] as u64) << 32;
        let f = |s: u32| (v >> s) & 0x7FFF;
        decode((v >> 45) & 3, [f(30), f(15), f(0)], 15)
    }

    /// Packs into 64 bits: bits 61–60 the index of the largest component, then three 20-bit
    /// fields, bits 63–62 zero. Max rotation error 0.000147°.
    ///
    /// ```
    /// use putar::DQuat;
    /// let q = DQuat::from_rotation_x(-2.5);
    /// assert!(DQuat::unpack64(q.pack64()).angle_between(q) < 2.8e-6);
    /// ```
    pub fn pack64(self) -> u64 {
        let (i, k) = encode(self, 20);
        (i << 60) | (k[0] << 40) | (k[1] << 20) | k[2]
    }

    /// Unpacks [`Quaternion::pack64`]. Any bit pattern gives a unit quaternion.
    ///
    /// ```
    /// use putar::DQuat;
    /// assert_eq!(DQuat::unpack64(DQuat::IDENTITY.pack64()), DQuat::IDENTITY);
    /// ```
    pub fn unpack64(bits: u64) -> Self {
        Self::decode64(bits).0
    }

    /// Checked [`Quaternion::unpack64`]: errors for patterns no packer produces (including set
    /// spare bits 63–62).
    ///
    /// ```
    /// use putar::DQuat;
    /// assert!(DQuat::try_unpack64(DQuat::from_rotation_x(0.4).pack64()).is_ok());
    /// assert!(DQuat::try_unpack64(1 << 63).is_err());
    /// ```
    pub fn try_unpack64(bits: u64) -> Result<Self, Error> {
        match Self::decode64(bits) {
            (q, true) if bits >> 62 == 0 => Ok(q),
            _ => Err(invalid("packed 64-bit quaternion")),
        }
    }

    fn decode64(bits: u64) -> (Self, bool) {
        let f = |s: u32| (bits >> s) & 0xF_FFFF;
        decode((bits >> 60) & 3, [f(40), f(20), f(0)], 20)
    }
}
