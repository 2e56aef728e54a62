//! Smallest-three compression: error bounds over 10⁶ random rotations (release test builds)
//! plus edge cases, exact
//! round trip of the index and of the signs, validation of bit patterns.

use putar::{DQuat, Quat};
use std::f64::consts::FRAC_1_SQRT_2;

mod common;
use common::Rng;

/// Edge cases: identity, axis half-turns, ties between the largest components, all equal,
/// components at exactly ±1/√2, tiny components, with every sign pattern.
fn edge_cases() -> Vec<DQuat> {
    let h = 0.5;
    let r = FRAC_1_SQRT_2;
    let base = [
        [0.0, 0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [h, h, h, h],
        [r, r, 0.0, 0.0],
        [0.0, r, 0.0, r],
        [r, 0.0, r, 0.0],
        [1e-9, 2e-9, 1.0, 3e-9],
        [0.6, 0.6, 0.4, 0.34641016151377546],
        [0.57735026, 0.57735026, 0.57735026, 1e-4],
    ];
    let mut out = Vec::new();
    for b in base {
        for signs in 0..16 {
            let mut a = b;
            for (i, x) in a.iter_mut().enumerate() {
                if signs >> i & 1 == 1 {
                    *x = -*x;
                }
            }
            out.push(DQuat::from_array(a).normalize());
        }
    }
    out
}

/// 10⁶ random rotations in optimized test builds (`cargo test --release`); 2·10⁵ in debug
/// builds, where the encoder search is slow.
const N_RANDOM: usize = if cfg!(debug_assertions) { 200_000 } else { 1_000_000 };

fn max_errors(quats: &[DQuat]) -> [f64; 3] {
    let mut e = [0.0f64; 3];
    for &q in quats {
        e[0] = e[0].max(DQuat::unpack32(q.pack32()).angle_between(q));
        e[1] = e[1].max(DQuat::unpack48(q.pack48()).angle_between(q));
        e[2] = e[2].max(DQuat::unpack64(q.pack64()).angle_between(q));
    }
    e
}

#[test]
fn error_bounds_over_a_million_random_rotations() {
    let mut rng = Rng(1);
    let mut quats: Vec<DQuat> = (0..N_RANDOM).map(|_| rng.quat()).collect();
    quats.extend(edge_cases());
    let e = max_errors(&quats);
    println!(
        "smallest-three max rotation error: 32 bit {:.3e} rad ({:.4}°), 48 bit {:.3e} rad ({:.6}°), 64 bit {:.3e} rad ({:.7}°)",
        e[0],
        e[0].to_degrees(),
        e[1],
        e[1].to_degrees(),
        e[2],
        e[2].to_degrees()
    );
    // The documented bounds (module table), and the targets.
    assert!(e[0] <= 2.8e-3 && e[0].to_degrees() < 0.25, "32-bit {}", e[0]);
    assert!(e[1] <= 8.7e-5 && e[1].to_degrees() < 0.008, "48-bit {}", e[1]);
    assert!(e[2] <= 2.8e-6 && e[2].to_degrees() < 0.0003, "64-bit {}", e[2]);
    // Each format is markedly better than the last (a real quantization, not a pass-through).
    assert!(e[0] > 20.0 * e[1] && e[1] > 20.0 * e[2] && e[2] > 1e-8);
    // f32 inputs and outputs stay within the same bounds plus f32 rounding.
    let mut w = [0.0f64; 3];
    for q in quats.iter().step_by(20) {
        let q32: Quat = q.cast();
        let q64 = q32.cast::<f64>();
        w[0] = w[0].max(Quat::unpack32(q32.pack32()).cast::<f64>().angle_between(q64));
        w[1] = w[1].max(Quat::unpack48(q32.pack48()).cast::<f64>().angle_between(q64));
        w[2] = w[2].max(Quat::unpack64(q32.pack64()).cast::<f64>().angle_between(q64));
    }
    assert!(w[0] <= 2.8e-3 && w[1] <= 8.8e-5 && w[2] <= 3.5e-6, "{w:?}");
}

#[test]
fn index_and_signs_round_trip_exactly() {
    let mut rng = Rng(2);
    let mut quats: Vec<DQuat> = (0..N_RANDOM / 10).map(|_| rng.quat()).collect();
    quats.extend(edge_cases());
    for q in quats {
        let a = q.to_array();
        let mut largest = 0;
        for i in 1..4 {
            if a[i].abs() > a[largest].abs() {
                largest = i;
            }
        }
        let s = if a[largest] < 0.0 { -1.0 } else { 1.0 };
        // The stored index is the largest component.
        assert_eq!((q.pack32() >> 30) as usize, largest);
        assert_eq!((q.pack64() >> 60) as usize, largest);
        assert_eq!(((q.pack48()[2] >> 13) & 3) as usize, largest);
        for (bits, step) in [(10u32, 1.0 / 511.0), (15, 1.0 / 16383.0), (20, 1.0 / 524287.0)] {
            let d = match bits {
                10 => DQuat::unpack32(q.pack32()),
                15 => DQuat::unpack48(q.pack48()),
                _ => DQuat::unpack64(q.pack64()),
            }
            .to_array();
            assert!(d[largest] > 0.0);
            for i in 0..4 {
                let orig = a[i] * s;
                if d[i] != 0.0 {
                    assert_eq!(d[i] > 0.0, orig > 0.0, "sign of component {i} of {q:?} ({bits} bits)");
                }
                if orig.abs() > step * FRAC_1_SQRT_2 {
                    assert!(d[i] != 0.0, "component {i} of {q:?} lost ({bits} bits)");
                }
            }
        }
        // q and −q are the same rotation and pack identically.
        assert_eq!(q.pack32(), (-q).pack32());
        assert_eq!(q.pack64(), (-q).pack64());
    }
    // Exactly representable rotations come back exactly.
    for q in [DQuat::IDENTITY, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), DQuat::from_xyzw(0.0, 0.0, -1.0, 0.0)] {
        let c = if q.to_array().iter().sum::<f64>() < 0.0 { -q } else { q };
        assert_eq!(DQuat::unpack32(q.pack32()), c);
        assert_eq!(DQuat::unpack48(q.pack48()), c);
        assert_eq!(DQuat::unpack64(q.pack64()), c);
    }
}

#[test]
fn any_bit_pattern_unpacks_to_a_unit_quaternion_and_try_rejects_impossible_ones() {
    let mut rng = Rng(3);
    let mut invalid = 0;
    for _ in 0..100_000 {
        let b = rng.next_u64();
        let qs = [
            DQuat::unpack32(b as u32),
            DQuat::unpack48([b as u16, (b >> 16) as u16, (b >> 32) as u16]),
            DQuat::unpack64(b),
        ];
        for q in qs {
            assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-15, "{b:x}: {q:?}");
        }
        invalid += DQuat::try_unpack32(b as u32).is_err() as usize;
    }
    // Random words often have three "small" components too large to come from a packer.
    assert!(invalid > 10_000, "{invalid}");
    for _ in 0..N_RANDOM / 20 {
        let q = rng.quat();
        assert_eq!(DQuat::try_unpack32(q.pack32()).unwrap(), DQuat::unpack32(q.pack32()));
        assert!(DQuat::try_unpack48(q.pack48()).is_ok());
        assert!(DQuat::try_unpack64(q.pack64()).is_ok());
    }
    for q in edge_cases() {
        assert!(DQuat::try_unpack32(q.pack32()).is_ok() && DQuat::try_unpack64(q.pack64()).is_ok());
    }
    assert!(DQuat::try_unpack64(1 << 62).is_err());
    assert!(DQuat::try_unpack48([0, 0, 0x8000]).is_err());
    let e = DQuat::try_unpack32(u32::MAX).unwrap_err();
    assert!(e.to_string().contains("32-bit"), "{e}");
    // NaN does not panic.
    let _ = DQuat::NAN.pack32();
}
