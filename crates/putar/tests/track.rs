//! RotationTrack: glTF 2.0 STEP / LINEAR / CUBICSPLINE sampling against hand computations,
//! clamping, validation, batch sampling.

use putar::track::{Interpolation, RotationTrack};
use putar::{DQuat, DVec3, Error, Quat};

mod common;
use common::Rng;

impl Rng {
    fn times(&mut self, n: usize) -> Vec<f64> {
        let mut t = self.uniform() * 2.0 - 1.0;
        (0..n)
            .map(|_| {
                t += 0.05 + self.uniform();
                t
            })
            .collect()
    }
}

#[test]
fn linear_hits_every_key_exactly_and_clamps() {
    let mut rng = Rng(1);
    for _ in 0..100 {
        let n = 2 + (rng.next_u64() % 10) as usize;
        let times = rng.times(n);
        let keys: Vec<DQuat> = (0..n).map(|_| rng.quat()).collect();
        let track = RotationTrack::try_new(times.clone(), keys.clone(), Interpolation::Linear).unwrap();
        for (t, k) in times.iter().zip(&keys) {
            let q = track.sample(*t);
            assert!(q == *k || q == -*k, "at key time {t}: {q:?} vs {k:?}");
        }
        assert_eq!(track.sample(times[0] - 10.0), keys[0]);
        assert_eq!(track.sample(times[n - 1] + 10.0), keys[n - 1]);
        assert_eq!(track.sample(f64::NEG_INFINITY), keys[0]);
        assert!(track.sample(f64::NAN).is_nan());
    }
}

#[test]
fn linear_is_the_shortest_slerp_by_hand() {
    // Keys about z at 0.4 and 1.2 rad, 2 s apart, the second stored with the other sign:
    // at 3/4 of the interval the angle is 0.4 + 0.75 · 0.8 = 1.0.
    let times = vec![1.0, 3.0];
    let keys = vec![DQuat::from_rotation_z(0.4), -DQuat::from_rotation_z(1.2)];
    let track = RotationTrack::try_new(times, keys, Interpolation::Linear).unwrap();
    let q = track.sample(2.5);
    let half = 0.5f64;
    let expected = DQuat::from_xyzw(0.0, 0.0, half.sin(), half.cos());
    assert!(q.abs_diff_eq(expected, 1e-15), "{q:?}");
    // A 300° step about x (long way as stored) is taken as the 60° short way.
    let track = RotationTrack::try_new(
        vec![0.0, 1.0],
        vec![DQuat::IDENTITY, DQuat::from_rotation_x(300f64.to_radians())],
        Interpolation::Linear,
    )
    .unwrap();
    assert!(track.sample(0.5).rotation_eq(DQuat::from_rotation_x(-30f64.to_radians()), 1e-14));
}

#[test]
fn step_holds_the_previous_key() {
    let keys = vec![DQuat::from_rotation_x(0.1), DQuat::from_rotation_y(0.2), DQuat::from_rotation_z(0.3)];
    let track = RotationTrack::try_new(vec![0.0, 1.0, 2.0], keys.clone(), Interpolation::Step).unwrap();
    assert_eq!(track.sample(0.0), keys[0]);
    assert_eq!(track.sample(0.999), keys[0]);
    assert_eq!(track.sample(1.0), keys[1]);
    assert_eq!(track.sample(1.5), keys[1]);
    assert_eq!(track.sample(2.0), keys[2]);
    assert_eq!(track.sample(7.0), keys[2]);
}

#[test]
fn cubicspline_matches_the_gltf_formula_by_hand() {
    // Two keys at t = 1 and t = 3 (Δ = 2); sampled at t = 1.5, s = 0.25, where the Hermite
    // basis is h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = −0.046875 (typed by hand).
    let a0 = DQuat::from_xyzw(9.0, 9.0, 9.0, 9.0); // in-tangent of key 0: unused by the formula
    let v0 = DQuat::from_xyzw(0.0, 0.0, 0.0, 1.0);
    let b0 = DQuat::from_xyzw(0.0, 0.1, 0.2, 0.0);
    let a1 = DQuat::from_xyzw(0.05, 0.0, 0.3, -0.1);
    let v1 = DQuat::from_xyzw(0.0, 0.0, 0.6, 0.8);
    let b1 = DQuat::from_xyzw(-9.0, 9.0, -9.0, 9.0); // out-tangent of the last key: unused
    let track =
        RotationTrack::try_new(vec![1.0, 3.0], vec![a0, v0, b0, a1, v1, b1], Interpolation::CubicSpline)
            .unwrap();
    let raw = [
        2.0 * -0.046875 * 0.05,
        2.0 * 0.140625 * 0.1,
        2.0 * 0.140625 * 0.2 + 0.15625 * 0.6 + 2.0 * -0.046875 * 0.3,
        0.84375 + 0.15625 * 0.8 + 2.0 * -0.046875 * -0.1,
    ];
    let n = raw.iter().map(|x| x * x).sum::<f64>().sqrt();
    let expected = DQuat::from_xyzw(raw[0] / n, raw[1] / n, raw[2] / n, raw[3] / n);
    let q = track.sample(1.5);
    assert!(q.abs_diff_eq(expected, 1e-15), "{q:?} vs {expected:?}");
    // Keys are hit, and outside the range it clamps to the values (not the tangents).
    assert!(track.sample(1.0).abs_diff_eq(v0, 1e-15));
    assert!(track.sample(3.0).abs_diff_eq(v1, 1e-15));
    assert!(track.sample(-1.0).abs_diff_eq(v0, 1e-15));
    assert!(track.sample(4.0).abs_diff_eq(v1, 1e-15));
    // Tangents are scaled by the interval: doubling Δ with halved tangents is the same curve.
    let half = |q: DQuat| q * 0.5;
    let track2 = RotationTrack::try_new(
        vec![1.0, 5.0],
        vec![a0, v0, half(b0), half(a1), v1, b1],
        Interpolation::CubicSpline,
    )
    .unwrap();
    assert!(track2.sample(2.0).abs_diff_eq(expected, 1e-15));
}

#[test]
fn validation_errors_name_the_problem() {
    let q = DQuat::IDENTITY;
    let e = RotationTrack::try_new(vec![0.0, 2.0, 1.0], vec![q; 3], Interpolation::Linear).unwrap_err();
    assert_eq!(e, Error::NotIncreasing { what: "keyframe times", index: 2 });
    assert!(e.to_string().contains("strictly increasing"));
    let e = RotationTrack::try_new(vec![0.0, 1.0, 1.0], vec![q; 3], Interpolation::Linear).unwrap_err();
    assert_eq!(e, Error::NotIncreasing { what: "keyframe times", index: 2 });
    let e = RotationTrack::try_new(vec![0.0, 1.0], vec![q; 3], Interpolation::Linear).unwrap_err();
    assert!(matches!(e, Error::LengthMismatch { expected: 2, found: 3, .. }));
    let e = RotationTrack::try_new(vec![0.0, 1.0], vec![q; 5], Interpolation::CubicSpline).unwrap_err();
    assert!(matches!(e, Error::LengthMismatch { expected: 6, found: 5, .. }));
    let e = RotationTrack::<f64>::try_new(vec![], vec![], Interpolation::Step).unwrap_err();
    assert!(matches!(e, Error::LengthMismatch { expected: 1, found: 0, .. }));
    let e = RotationTrack::try_new(vec![0.0, f64::NAN], vec![q; 2], Interpolation::Step).unwrap_err();
    assert_eq!(e, Error::NonFinite { what: "keyframe time" });
    let e = RotationTrack::try_new(vec![0.0, 1.0], vec![q, DQuat::NAN], Interpolation::Step).unwrap_err();
    assert_eq!(e, Error::NonFinite { what: "keyframe rotation" });
    let bad_tangent = DQuat::from_xyzw(f64::INFINITY, 0.0, 0.0, 0.0);
    let e =
        RotationTrack::try_new(vec![0.0], vec![bad_tangent, q, q], Interpolation::CubicSpline).unwrap_err();
    assert_eq!(e, Error::NonFinite { what: "keyframe tangent" });
    let e = RotationTrack::try_new(vec![0.0], vec![q * 1.1], Interpolation::Step).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { what: "keyframe rotation norm", .. }), "{e}");
    // Tangents need not be unit; slightly off-unit f32 values are accepted as they are.
    let t = RotationTrack::try_new(
        vec![0.0f32],
        vec![Quat::ZERO, Quat::IDENTITY * 1.0004, Quat::ZERO],
        Interpolation::CubicSpline,
    )
    .unwrap();
    assert_eq!(t.sample(0.0), Quat::IDENTITY * 1.0004);
}

#[test]
fn batch_sampling_equals_single_sampling() {
    let mut rng = Rng(4);
    for mode in [Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline] {
        for _ in 0..20 {
            let n = 1 + (rng.next_u64() % 40) as usize;
            let times = rng.times(n);
            let per = if mode == Interpolation::CubicSpline { 3 } else { 1 };
            let values: Vec<DQuat> = (0..n * per)
                .map(|i| if per == 3 && i % 3 != 1 { rng.quat() * 0.3 } else { rng.quat() })
                .collect();
            let track = RotationTrack::try_new(times.clone(), values, mode).unwrap();
            let (lo, hi) = (times[0] - 1.0, times[n - 1] + 1.0);
            // Sorted dense times, then random order, then some repeats and NaN.
            let mut sorted: Vec<f64> = (0..500).map(|i| lo + (hi - lo) * i as f64 / 499.0).collect();
            sorted.extend(times.iter().copied());
            sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
            let random: Vec<f64> = (0..300).map(|_| lo + (hi - lo) * rng.uniform()).collect();
            let mut odd = vec![times[0], times[0], f64::NAN, hi, lo, times[n - 1]];
            odd.extend(random.iter().take(5));
            for ts in [sorted, random, odd] {
                let many = track.sample_many(&ts);
                for (t, q) in ts.iter().zip(&many) {
                    let single = track.sample(*t);
                    assert!(q == &single || (q.is_nan() && single.is_nan()), "{mode:?} at {t}");
                }
            }
        }
    }
    let track = RotationTrack::try_new(vec![0.0], vec![DQuat::IDENTITY], Interpolation::Linear).unwrap();
    let mut out = [DQuat::IDENTITY; 2];
    assert!(matches!(track.sample_into(&[0.0], &mut out), Err(Error::LengthMismatch { .. })));
    let _ = DVec3::ZERO;
}
