//! Euler angles in all 24 conventions: parsing, grid and random round trips, gimbal lock,
//! ranges, and a differential test against glam's `EulerRot`.

use putar::{Axis, DQuat, Error, EulerSeq, Quat};
use std::f64::consts::{FRAC_PI_2, PI};

mod common;
use common::Rng;

/// |a − b| modulo 2π.
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}

/// The middle-angle range of a sequence.
fn middle_range(seq: EulerSeq) -> (f64, f64) {
    if seq.is_proper() {
        (0.0, PI)
    } else {
        (-FRAC_PI_2, FRAC_PI_2)
    }
}

/// Distance of the middle angle from gimbal lock (radians).
fn lock_distance(seq: EulerSeq, middle: f64) -> f64 {
    let (lo, hi) = middle_range(seq);
    (middle - lo).abs().min((hi - middle).abs())
}

fn check_ranges(seq: EulerSeq, a: [f64; 3]) {
    let (lo, hi) = middle_range(seq);
    assert!((-PI..=PI).contains(&a[0]), "{seq}: first angle {} out of [-π, π]", a[0]);
    assert!((-PI..=PI).contains(&a[2]), "{seq}: third angle {} out of [-π, π]", a[2]);
    assert!((lo..=hi).contains(&a[1]), "{seq}: middle angle {} out of [{lo}, {hi}]", a[1]);
}

#[test]
fn all_24_sequences_are_distinct_and_display_round_trips() {
    let mut names: Vec<String> = EulerSeq::ALL.iter().map(|s| s.to_string()).collect();
    for (seq, name) in EulerSeq::ALL.iter().zip(&names) {
        assert_eq!(name.parse::<EulerSeq>().unwrap(), *seq);
        assert_eq!(seq.is_intrinsic(), name.chars().all(|c| c.is_ascii_uppercase()));
        assert_eq!(seq.reversed().reversed(), *seq);
    }
    names.sort();
    names.dedup();
    assert_eq!(names.len(), 24);
    assert_eq!(EulerSeq::ALL.iter().filter(|s| s.is_proper()).count(), 12);
    assert_eq!("zxy".parse::<EulerSeq>().unwrap().axes(), [Axis::Z, Axis::X, Axis::Y]);
}

#[test]
fn parse_errors_say_why() {
    let msg = |s: &str| s.parse::<EulerSeq>().unwrap_err().to_string();
    assert_eq!(
        msg("XyZ"),
        "invalid Euler sequence: \"XyZ\" mixes upper case (intrinsic) and lower case (extrinsic) letters; use all upper or all lower case"
    );
    assert_eq!(
        msg("XXY"),
        "invalid Euler sequence: \"XXY\" repeats axis X in adjacent positions 1 and 2; consecutive rotations must be about different axes"
    );
    assert_eq!(
        msg("zyy"),
        "invalid Euler sequence: \"zyy\" repeats axis Y in adjacent positions 2 and 3; consecutive rotations must be about different axes"
    );
    assert_eq!(
        msg("XY"),
        "invalid Euler sequence: \"XY\" has 2 characters; expected exactly 3 axis letters such as \"XYZ\" (intrinsic) or \"xyz\" (extrinsic)"
    );
    assert_eq!(
        msg("XYZX"),
        "invalid Euler sequence: \"XYZX\" has 4 characters; expected exactly 3 axis letters such as \"XYZ\" (intrinsic) or \"xyz\" (extrinsic)"
    );
    assert_eq!(
        msg("XWZ"),
        "invalid Euler sequence: \"XWZ\" contains 'W'; only the axis letters x, y, z (or X, Y, Z) are allowed"
    );
    assert!(matches!("".parse::<EulerSeq>(), Err(Error::Parse { what: "Euler sequence", .. })));
}

#[test]
fn from_euler_is_the_product_of_axis_rotations() {
    let axis_q = |a: Axis, t: f64| match a {
        Axis::X => DQuat::from_rotation_x(t),
        Axis::Y => DQuat::from_rotation_y(t),
        Axis::Z => DQuat::from_rotation_z(t),
    };
    let angles = [0.7, -1.3, 2.2];
    for seq in EulerSeq::ALL {
        let [a, b, c] = seq.axes();
        let expected = if seq.is_intrinsic() {
            axis_q(a, angles[0]) * axis_q(b, angles[1]) * axis_q(c, angles[2])
        } else {
            axis_q(c, angles[2]) * axis_q(b, angles[1]) * axis_q(a, angles[0])
        };
        let q = DQuat::from_euler(seq, angles);
        assert!(q.abs_diff_eq(expected, 1e-15), "{seq}: {q:?} vs {expected:?}");
        assert!((q.length() - 1.0).abs() < 1e-15);
        // Intrinsic ABC (a, b, c) = extrinsic cba (c, b, a).
        let r = DQuat::from_euler(seq.reversed(), [angles[2], angles[1], angles[0]]);
        assert!(q.abs_diff_eq(r, 1e-15), "{seq} vs {}", seq.reversed());
    }
}

#[test]
fn grid_round_trip_all_sequences() {
    let step = 15.0f64.to_radians();
    let outer: Vec<f64> = (-12..=12).map(|i| i as f64 * step).collect();
    let mut checked = 0;
    let mut locks = 0;
    for seq in EulerSeq::ALL {
        let (lo, _) = middle_range(seq);
        let middle: Vec<f64> = (0..=12).map(|i| lo + i as f64 * step).collect();
        for &a in &outer {
            for &b in &middle {
                for &c in &outer {
                    let q = DQuat::from_euler(seq, [a, b, c]);
                    let (r, lock) = q.to_euler(seq);
                    check_ranges(seq, r);
                    let at_lock = lock_distance(seq, b) < 1e-9;
                    assert_eq!(lock, at_lock, "{seq} {a} {b} {c}: lock flag {lock}");
                    let back = DQuat::from_euler(seq, r);
                    assert!(back.angle_between(q) < 1e-14, "{seq} {a} {b} {c}: {r:?}");
                    if at_lock {
                        locks += 1;
                        assert_eq!(r[2], 0.0, "{seq}: third angle must be 0 at gimbal lock");
                        assert!((r[1] - b).abs() < 1e-12);
                    } else {
                        assert!(angle_diff(r[0], a) < 1e-12, "{seq} {a} {b} {c}: {r:?}");
                        assert!((r[1] - b).abs() < 1e-12, "{seq} {a} {b} {c}: {r:?}");
                        assert!(angle_diff(r[2], c) < 1e-12, "{seq} {a} {b} {c}: {r:?}");
                    }
                    checked += 1;
                }
            }
        }
    }
    assert_eq!(checked, 24 * 25 * 13 * 25);
    assert_eq!(locks, 24 * 25 * 2 * 25);
}

#[test]
fn random_round_trip_100k_per_sequence() {
    let mut rng = Rng(0x5eed_e1e7);
    let mut worst_far = 0.0f64; // angle error with the middle angle ≥ 1e-3 rad from lock
    let mut worst_rotation = 0.0f64;
    for seq in EulerSeq::ALL {
        let (lo, hi) = middle_range(seq);
        for _ in 0..100_000 {
            let a = [rng.range(-PI, PI), rng.range(lo, hi), rng.range(-PI, PI)];
            let q = DQuat::from_euler(seq, a);
            let (r, lock) = q.to_euler(seq);
            check_ranges(seq, r);
            worst_rotation = worst_rotation.max(DQuat::from_euler(seq, r).angle_between(q));
            if lock_distance(seq, a[1]) > 1e-3 {
                assert!(!lock);
                let e = angle_diff(r[0], a[0]).max((r[1] - a[1]).abs()).max(angle_diff(r[2], a[2]));
                worst_far = worst_far.max(e);
            }
        }
    }
    println!("worst angle error away from lock: {worst_far:e}; worst rotation error: {worst_rotation:e}");
    assert!(worst_far < 1e-12, "{worst_far:e}");
    assert!(worst_rotation < 1e-14, "{worst_rotation:e}");
}

#[test]
fn random_quaternions_decompose_and_recompose() {
    let mut rng = Rng(42);
    for seq in EulerSeq::ALL {
        for _ in 0..20_000 {
            let q = rng.quat();
            let (r, _) = q.to_euler(seq);
            check_ranges(seq, r);
            let back = DQuat::from_euler(seq, r);
            assert!(back.angle_between(q) < 1e-14, "{seq}: {q:?} → {r:?}");
        }
    }
}

#[test]
fn near_gimbal_lock_keeps_the_rotation() {
    // Middle angles 1e-4 … 1e-12 rad from lock: above the threshold (1e-7) the angles are
    // decomposed, below it the lock rule applies; the rotation is kept either way.
    let mut rng = Rng(7);
    for seq in EulerSeq::ALL {
        let (lo, hi) = middle_range(seq);
        for k in [4, 5, 6, 8, 9, 10, 11, 12] {
            let d = 10f64.powi(-k);
            for b in [lo + d, hi - d] {
                let a = [rng.range(-PI, PI), b, rng.range(-PI, PI)];
                let q = DQuat::from_euler(seq, a);
                let (r, lock) = q.to_euler(seq);
                assert_eq!(lock, d < 1e-7, "{seq} d={d:e}");
                check_ranges(seq, r);
                // Locked: error at most about the threshold (the dropped commutator).
                let tol = if lock { 3e-7 } else { 1e-13 };
                assert!(DQuat::from_euler(seq, r).angle_between(q) < tol, "{seq} d={d:e}");
            }
        }
    }
}

#[test]
fn gimbal_lock_first_angle_carries_the_rotation() {
    // Intrinsic ZYZ at β = 0: only α + γ is defined; scipy gives (α + γ, 0, 0).
    let q = DQuat::from_euler(EulerSeq::ZYZ, [0.5, 0.0, 0.25]);
    let (r, lock) = q.to_euler(EulerSeq::ZYZ);
    assert!(lock);
    assert!((r[0] - 0.75).abs() < 1e-15 && r[1] == 0.0 && r[2] == 0.0, "{r:?}");
    // β = π: α − γ is defined.
    let q = DQuat::from_euler(EulerSeq::ZYZ, [0.5, PI, 0.25]);
    let (r, lock) = q.to_euler(EulerSeq::ZYZ);
    assert!(lock && (r[0] - 0.25).abs() < 1e-15 && r[2] == 0.0, "{r:?}");
    // Extrinsic: the third angle is still the one set to 0.
    let q = DQuat::from_euler(EulerSeq::XYZ_EXTRINSIC, [0.3, FRAC_PI_2, 0.4]);
    let (r, lock) = q.to_euler(EulerSeq::XYZ_EXTRINSIC);
    assert!(lock && r[2] == 0.0);
    assert!(DQuat::from_euler(EulerSeq::XYZ_EXTRINSIC, r).angle_between(q) < 1e-15);
    // x then y = 90° then z about world axes: x and z become the same world axis (negated),
    // so x carries x − z.
    assert!((r[0] - (0.3 - 0.4)).abs() < 1e-15, "{r:?}");
}

#[test]
fn scale_invariance_and_nan() {
    let q = DQuat::from_euler(EulerSeq::XZX, [1.0, 2.0, -0.5]);
    let (a, _) = q.to_euler(EulerSeq::XZX);
    let (b, _) = (q * 1e5).to_euler(EulerSeq::XZX);
    let (c, _) = (-q).to_euler(EulerSeq::XZX);
    for i in 0..3 {
        assert!((a[i] - b[i]).abs() < 1e-14 && angle_diff(a[i], c[i]) < 1e-14);
    }
    // Huge and tiny scales (squared norms beyond the range of the type) are rescaled.
    for seq in EulerSeq::ALL {
        let q = DQuat::from_euler(seq, [0.3, if seq.is_proper() { 1.1 } else { -0.4 }, 2.5]);
        let (a, _) = q.to_euler(seq);
        for scale in [1e-200, 1e-160, 1e160, 1e200] {
            let (b, lock) = (q * scale).to_euler(seq);
            assert!(
                !lock && (0..3).all(|i| (a[i] - b[i]).abs() < 1e-14),
                "{seq} × {scale:e}: {b:?} vs {a:?}"
            );
        }
        let q32 = Quat::from_euler(seq, [0.3, if seq.is_proper() { 1.1 } else { -0.4 }, 2.5]);
        let (a32, _) = q32.to_euler(seq);
        for scale in [1e-30f32, 1e-20, 1e20, 1e30] {
            let (b, _) = (q32 * scale).to_euler(seq);
            assert!((0..3).all(|i| (a32[i] - b[i]).abs() < 1e-6), "{seq} × {scale:e}: {b:?} vs {a32:?}");
        }
        for bad in [DQuat::ZERO, DQuat::from_xyzw(f64::INFINITY, 0.0, 0.0, 1.0)] {
            let (n, lock) = bad.to_euler(seq);
            assert!(n.iter().all(|v| v.is_nan()) && !lock, "{seq}: {bad:?} → {n:?}");
        }
    }
    let (n, lock) = DQuat::NAN.to_euler(EulerSeq::XYZ);
    assert!(n.iter().all(|v| v.is_nan()) && !lock);
    assert!(DQuat::from_euler(EulerSeq::XYZ, [f64::NAN, 0.0, 0.0]).is_nan());
}

#[test]
fn rescaled_gimbal_lock_keeps_its_flag() {
    // The rescaling path (squared norm out of range) hands its lock flag back through the
    // angle array: a locked rotation at a huge or tiny scale must still say locked, with the
    // unit quaternion's angles, and an unlocked one must not.
    for seq in EulerSeq::ALL {
        let (lo, _) = middle_range(seq);
        let q = DQuat::from_euler(seq, [0.7, lo, 0.0]);
        let (a, lock) = q.to_euler(seq);
        assert!(lock, "{seq}: {a:?}");
        for scale in [1e-200, 1e-160, 1e160, 1e200] {
            let (b, lock) = (q * scale).to_euler(seq);
            assert!(lock && b[2] == 0.0, "{seq} × {scale:e}: {b:?}");
            assert!((0..3).all(|i| angle_diff(a[i], b[i]) < 1e-14), "{seq} × {scale:e}: {b:?} vs {a:?}");
        }
        let q32 = Quat::from_euler(seq, [0.7, lo as f32, 0.0]);
        let (a32, lock) = q32.to_euler(seq);
        assert!(lock, "{seq}: {a32:?}");
        for scale in [1e-30f32, 1e-25, 1e25, 1e30] {
            let (b, lock) = (q32 * scale).to_euler(seq);
            assert!(lock && b[2] == 0.0, "{seq} × {scale:e}: {b:?}");
            assert!(
                (0..3).all(|i| angle_diff(a32[i] as f64, b[i] as f64) < 1e-6),
                "{seq} × {scale:e}: {b:?}"
            );
        }
    }
}

#[test]
fn f32_round_trip() {
    let mut rng = Rng(99);
    let mut worst = 0.0f64;
    for seq in EulerSeq::ALL {
        let (lo, hi) = middle_range(seq);
        for _ in 0..20_000 {
            let a = [rng.range(-PI, PI) as f32, rng.range(lo, hi) as f32, rng.range(-PI, PI) as f32];
            let q = Quat::from_euler(seq, a);
            let (r, _) = q.to_euler(seq);
            let back = Quat::from_euler(seq, r).cast::<f64>();
            worst = worst.max(back.angle_between(q.cast::<f64>().normalize()));
        }
    }
    println!("f32 worst rotation error: {worst:e}");
    assert!(worst < 2e-6, "{worst:e}");
}

fn glam_rot(seq: EulerSeq) -> glam::EulerRot {
    use glam::EulerRot::*;
    let s = seq.to_string();
    match s.as_str() {
        "XYZ" => XYZ,
        "XZY" => XZY,
        "YXZ" => YXZ,
        "YZX" => YZX,
        "ZXY" => ZXY,
        "ZYX" => ZYX,
        "XYX" => XYX,
        "XZX" => XZX,
        "YXY" => YXY,
        "YZY" => YZY,
        "ZXZ" => ZXZ,
        "ZYZ" => ZYZ,
        "xyz" => XYZEx,
        "xzy" => XZYEx,
        "yxz" => YXZEx,
        "yzx" => YZXEx,
        "zxy" => ZXYEx,
        "zyx" => ZYXEx,
        "xyx" => XYXEx,
        "xzx" => XZXEx,
        "yxy" => YXYEx,
        "yzy" => YZYEx,
        "zxz" => ZXZEx,
        "zyz" => ZYZEx,
        _ => unreachable!("all 24 sequences are listed"),
    }
}

#[test]
fn differential_against_glam_euler_rot() {
    // glam 0.30 supports all 24 conventions with the same meaning (upper = intrinsic,
    // `Ex` = extrinsic).
    let mut rng = Rng(2024);
    let mut worst_angles = 0.0f64;
    for seq in EulerSeq::ALL {
        let rot = glam_rot(seq);
        let (lo, hi) = middle_range(seq);
        for _ in 0..10_000 {
            let a = [rng.range(-PI, PI), rng.range(lo, hi), rng.range(-PI, PI)];
            let ours = DQuat::from_euler(seq, a);
            let g = glam::DQuat::from_euler(rot, a[0], a[1], a[2]);
            let theirs = DQuat::from_xyzw(g.x, g.y, g.z, g.w);
            assert!(ours.abs_diff_eq(theirs, 1e-15), "{seq} {a:?}: {ours:?} vs {theirs:?}");
            // Decomposition: same angles away from gimbal lock (glam uses the same ranges).
            let (r, _) = ours.to_euler(seq);
            let (mut g0, mut g1, mut g2) = g.to_euler(rot);
            if seq.is_proper() && g1 < 0.0 {
                // glam returns proper sequences with the middle angle in [−π, 0) too; the
                // equivalent triple (α + π, −β, γ + π) is in scipy's range [0, π].
                (g0, g1, g2) = (g0 + PI, -g1, g2 + PI);
            }
            let back = DQuat::from_euler(seq, [g0, g1, g2]);
            assert!(back.angle_between(ours) < 1e-9, "{seq}: glam's angles do not rebuild the rotation");
            if lock_distance(seq, a[1]) > 1e-3 {
                let e = angle_diff(r[0], g0).max((r[1] - g1).abs()).max(angle_diff(r[2], g2));
                worst_angles = worst_angles.max(e);
                assert!(e < 1e-9, "{seq} {a:?}: ours {r:?} glam ({g0}, {g1}, {g2})");
            }
        }
    }
    println!("worst angle difference putar vs glam (away from lock): {worst_angles:e}");
}

#[test]
fn f32_accuracy_against_f64_and_glam() {
    // The same f32 quaternion decomposed in f32 (putar, glam) and in f64 (reference). The
    // middle angle near ±90° is where an asin-based formula would lose digits (its slope
    // 1/cos β amplifies rounding); putar's atan2 form stays within a few ulps.
    let mut rng = Rng(31337);
    let (mut ours_mid, mut glam_mid, mut ours_all) = (0.0f64, 0.0f64, 0.0f64);
    for seq in [EulerSeq::XYZ, EulerSeq::YXZ, EulerSeq::ZYX, EulerSeq::ZXY_EXTRINSIC] {
        let rot = glam_rot(seq);
        for i in 0..20_000 {
            // Half the cases with the middle angle within 1° of +90°, but at least 1e-3 rad from it.
            let b = if i % 2 == 0 {
                FRAC_PI_2 - rng.range(1e-3, 1f64.to_radians())
            } else {
                rng.range(-1.5, 1.5)
            };
            let a = [rng.range(-PI, PI), b, rng.range(-PI, PI)];
            let q32 = Quat::from_euler(seq, [a[0] as f32, a[1] as f32, a[2] as f32]);
            let (reference, _) = q32.cast::<f64>().to_euler(seq);
            let (ours, _) = q32.to_euler(seq);
            let g = glam::Quat::from_xyzw(q32.x, q32.y, q32.z, q32.w).to_euler(rot);
            ours_mid = ours_mid.max((ours[1] as f64 - reference[1]).abs());
            glam_mid = glam_mid.max((g.1 as f64 - reference[1]).abs());
            if i % 2 == 1 {
                for k in 0..3 {
                    ours_all = ours_all.max(angle_diff(ours[k] as f64, reference[k]));
                }
            }
        }
    }
    println!("f32 middle-angle error near 90°: putar {ours_mid:e} rad, glam {glam_mid:e} rad; putar all angles (|β| < 1.5) {ours_all:e}");
    assert!(ours_mid < 5e-7, "{ours_mid:e}");
    assert!(ours_all < 2e-6, "{ours_all:e}");
    // glam (0.30) is only reported beside it (both stay within a few f32 ulps here).
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]

    /// Parsing never panics, and accepts exactly the 24 valid spellings.
    #[test]
    fn parse_accepts_exactly_the_valid_sequences(s in "[xyzXYZaW ]{0,4}") {
        let valid = EulerSeq::ALL.iter().any(|q| q.to_string() == s);
        match s.parse::<EulerSeq>() {
            Ok(seq) => {
                proptest::prop_assert!(valid, "accepted {s:?}");
                proptest::prop_assert_eq!(seq.to_string(), s);
            }
            Err(Error::Parse { what, reason }) => {
                proptest::prop_assert!(!valid, "rejected {s:?}: {reason}");
                proptest::prop_assert_eq!(what, "Euler sequence");
                let quoted = format!("\"{s}\"");
                proptest::prop_assert!(reason.contains(&quoted));
            }
            Err(other) => proptest::prop_assert!(false, "unexpected error {other:?}"),
        }
    }

    /// from_euler then to_euler is the identity on rotations for any finite angles.
    #[test]
    fn any_angles_round_trip_as_rotations(i in 0usize..24, a in -10.0f64..10.0, b in -10.0f64..10.0, c in -10.0f64..10.0) {
        let seq = EulerSeq::ALL[i];
        let q = DQuat::from_euler(seq, [a, b, c]);
        let (r, _) = q.to_euler(seq);
        check_ranges(seq, r);
        proptest::prop_assert!(DQuat::from_euler(seq, r).angle_between(q) < 1e-14);
    }
}

#[test]
fn f32_exact_gimbal_lock_is_detected() {
    // f32 inputs with the middle angle exactly at its limit: the 1e-6 threshold catches the
    // rounding noise, the third angle is 0, and the rotation is kept.
    let mut n = 0;
    for seq in EulerSeq::ALL {
        let (lo, hi) = middle_range(seq);
        for i in -12..=12 {
            for k in -12..=12 {
                for b in [lo as f32, hi as f32] {
                    let a = [i as f32 * 0.26, b, k as f32 * 0.26];
                    let q = Quat::from_euler(seq, a);
                    let (r, lock) = q.to_euler(seq);
                    assert!(lock && r[2] == 0.0, "{seq} {a:?} → {r:?}");
                    assert!((r[1] - b).abs() < 5e-7);
                    let back = Quat::from_euler(seq, r).cast::<f64>();
                    assert!(back.angle_between(q.cast::<f64>()) < 2e-6, "{seq} {a:?}");
                    n += 1;
                }
            }
        }
    }
    assert_eq!(n, 24 * 25 * 25 * 2);
}

/// Bernardes & Viollet with libm's atan2, written here independently of the library: the
/// reference for f64 `to_euler`, whose x86-64 path uses the crate's polynomial atan2.
fn libm_angles(q: DQuat, seq: EulerSeq) -> [f64; 3] {
    let [a0, a1, a2] = seq.axes().map(|a| a.index());
    let (i, j, k) = if seq.is_intrinsic() { (a0, a1, a2) } else { (a2, a1, a0) };
    let (proper, k3, even) = (i == k, 3 - i - j, j == (i + 1) % 3);
    let v = [q.x, q.y, q.z];
    let qk = if even { v[k3] } else { -v[k3] };
    let (a, b, c, d) =
        if proper { (q.w, v[i], v[j], qk) } else { (q.w - v[j], v[i] - qk, v[j] + q.w, v[i] + qk) };
    let beta = 2.0 * c.hypot(d).atan2(a.hypot(b));
    let first = (a * d + b * c).atan2(a * c - b * d);
    let third = (b * c - a * d).atan2(a * c + b * d);
    let (middle, third) =
        if proper { (beta, third) } else { (beta - FRAC_PI_2, if even { -third } else { third }) };
    if seq.is_intrinsic() {
        [first, middle, third]
    } else {
        [third, middle, first]
    }
}

#[test]
fn f64_angles_agree_with_libm_atan2() {
    // Random rotations and rotations 1e-6…1e-2 rad from gimbal lock (outside the lock band):
    // every angle within 1.5 ulp of π (ulp(π) = 2ε) of the libm computation (measured
    // 4.4e-16, 1 ulp; the half-angle form of β, 2 atan2(√ncd, √nab) with the polynomial,
    // measured 8.9e-16 here).
    let mut rng = Rng(77);
    let mut worst = 0f64;
    for seq in EulerSeq::ALL {
        let (lo, hi) = middle_range(seq);
        for n in 0..40_000 {
            let q = if n % 2 == 0 {
                rng.quat()
            } else {
                let off = 10f64.powf(rng.range(-6.0, -2.0));
                let middle = if n % 4 == 1 { lo + off } else { hi - off };
                DQuat::from_euler(seq, [rng.range(-PI, PI), middle, rng.range(-PI, PI)])
            };
            let (ours, lock) = q.to_euler(seq);
            assert!(!lock);
            let reference = libm_angles(q, seq);
            for (o, r) in ours.iter().zip(reference) {
                worst = worst.max(angle_diff(*o, r));
            }
        }
    }
    println!("f64 to_euler vs libm atan2: max difference {worst:e} rad");
    assert!(worst <= 3.0 * f64::EPSILON, "{worst:e}");
}
