//! The third-person camera: mouse sweeps, the slerp arc, look-at swings, frame-rate
//! independence, view matrix, Euler comparison path.

use putar::camera::{
    euler_path, quat_to_yaw_pitch_roll, slerp_path, yaw_pitch_roll_to_quat, ThirdPersonCamera,
};
use putar::{DQuat, DVec3, Error, Mat4, Quat, Vec3};
use std::f64::consts::PI;

mod common;
use common::Rng;

#[test]
fn full_mouse_sweep_never_nan_never_flips() {
    let mut cam = ThirdPersonCamera::new(Vec3::new(0.0, 1.0, 0.0), 4.0);
    let limit = cam.pitch_limit();
    assert!(limit < std::f32::consts::FRAC_PI_2);
    let mut prev_forward = cam.forward();
    let mut prev_pos = cam.position();
    // Drag up far past the top, round in yaw, down far past the bottom, then violent flicks
    // (a radian of yaw per frame) along both limits, at 60 Hz.
    let mut frames = 0;
    let mut worst_overshoot = 0.0f32;
    for phase in 0..6 {
        for i in 0..600 {
            let (dy, dp) = match phase {
                0 => (0.003, 0.02),
                1 => (0.05, 0.01),
                2 => (-0.02, -0.04),
                3 => (0.07, 0.03),
                4 => (if i % 20 < 10 { 1.0 } else { -1.3 }, 0.05),
                _ => (if i % 7 < 3 { 1.5 } else { -0.9 }, if i % 30 < 15 { 0.5 } else { -0.5 }),
            };
            cam.rotate(dy, dp);
            cam.update(1.0 / 60.0);
            frames += 1;
            let (f, u, p) = (cam.forward(), cam.up(), cam.position());
            assert!(f.is_finite() && u.is_finite() && p.is_finite(), "NaN at frame {frames}");
            assert!(cam.pitch().abs() <= limit, "pitch {} beyond the limit", cam.pitch());
            // Never upside down: the camera's up keeps a positive world-up component, and the
            // view never crosses the pole.
            assert!(u.y > 0.05, "camera flipped at frame {frames}: up = {u:?}");
            // The desired pitch is clamped; the lagging actual view may chase it a hair past
            // the limit when yaw and pitch change together, never anywhere near the pole.
            let elevation = f.y.clamp(-1.0, 1.0).asin().abs();
            worst_overshoot = worst_overshoot.max(elevation - limit);
            assert!(elevation < limit + 0.5f32.to_radians(), "forward {f:?} past the limit");
            // Continuous: one frame never jumps by more than the smoothing allows.
            assert!(f.angle_between(prev_forward) < 0.5, "jump at frame {frames}");
            assert!((p - prev_pos).length() < 2.0, "position jump at frame {frames}");
            assert!(((p - cam.target()).length() - 4.0).abs() < 1e-4);
            prev_forward = f;
            prev_pos = p;
        }
    }
    println!("worst overshoot of the pitch limit: {}°", worst_overshoot.to_degrees());
    // At the clamped top the camera looks up at the limit (it sits below the target).
    let mut top = ThirdPersonCamera::new(DVec3::ZERO, 2.0);
    top.rotate(0.0, 100.0);
    top.snap();
    assert!((top.forward().y - top.pitch_limit().sin()).abs() < 1e-12);
    assert!(top.up().y > 0.0);
    let mut bottom = top;
    bottom.rotate(0.0, -1000.0);
    bottom.snap();
    assert!((bottom.forward().y + bottom.pitch_limit().sin()).abs() < 1e-12);
    assert!(bottom.position().y > 0.0);
}

#[test]
fn non_finite_input_is_ignored() {
    let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 4.0);
    cam.rotate(0.3, 0.1);
    let before = cam;
    cam.rotate(f32::NAN, 0.0);
    cam.rotate(0.0, f32::INFINITY);
    cam.set_yaw_pitch(f32::NAN, 0.1);
    cam.look_at(Vec3::new(f32::NAN, 0.0, 0.0));
    cam.look_at(Vec3::ZERO); // the target itself: no direction
    cam.update(f32::NAN);
    assert_eq!(cam, before);
}

#[test]
fn slerp_path_on_sphere_with_equal_steps() {
    let mut rng = Rng(7);
    for _ in 0..200 {
        let target = DVec3::new(rng.range(-5.0, 5.0), rng.range(-5.0, 5.0), rng.range(-5.0, 5.0));
        let distance = rng.range(0.5, 20.0);
        let mut cam = ThirdPersonCamera::new(target, distance);
        cam.set_yaw_pitch(rng.range(-PI, PI), rng.range(-1.4, 1.4));
        cam.snap();
        cam.look_at(target + DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)));
        let n = 33;
        let path = cam.arc_positions(n);
        assert_eq!(path.len(), n);
        let (a, b) = (cam.arc_start(), cam.arc_end());
        // Ends: the start and end camera positions.
        assert!(path[0].abs_diff_eq(target + a * DVec3::Z * distance, 1e-12));
        assert!(path[n - 1].abs_diff_eq(target + b * DVec3::Z * distance, 1e-12));
        // Independent construction: the world-frame relative rotation b a⁻¹ as axis-angle,
        // turned by fractions of its angle, applied to the start offset.
        let (axis, angle) = (b * a.conjugate()).to_axis_angle();
        let start = path[0] - target;
        let chord = (path[1] - path[0]).length();
        for (i, p) in path.iter().enumerate() {
            let off = *p - target;
            assert!((off.length() - distance).abs() < 1e-12 * distance, "off the sphere");
            let expected = DQuat::from_axis_angle(axis, angle * i as f64 / (n - 1) as f64) * start;
            assert!(off.abs_diff_eq(expected, 1e-11 * distance), "point {i}: {off:?} vs {expected:?}");
            if i > 0 {
                let c = (*p - path[i - 1]).length();
                assert!((c - chord).abs() < 1e-11 * distance, "unequal step {i}: {c} vs {chord}");
            }
        }
    }
    // Degenerate counts.
    assert!(slerp_path(DQuat::IDENTITY, DQuat::from_rotation_x(1.0), 0).is_empty());
    assert_eq!(slerp_path(DQuat::IDENTITY, DQuat::from_rotation_x(1.0), 1), vec![DVec3::Z]);
}

#[test]
fn look_at_swing_follows_the_slerp_arc_and_ends_on_the_point() {
    let mut rng = Rng(11);
    for _ in 0..50 {
        let target = DVec3::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
        let mut cam = ThirdPersonCamera::new(target, rng.range(1.0, 10.0));
        cam.set_yaw_pitch(rng.range(-PI, PI), rng.range(-1.0, 1.0));
        cam.snap();
        // A point the pitch limit can reach.
        let dir = DVec3::new(rng.range(-1.0, 1.0), rng.range(-0.8, 0.8), rng.range(-1.0, 1.0)).normalize();
        let point = target + dir * rng.range(0.5, 50.0);
        cam.look_at(point);
        let (a, b) = (cam.arc_start(), cam.arc_end());
        let mut last_progress = 0.0;
        for _ in 0..400 {
            cam.update(1.0 / 60.0);
            let s = cam.arc_progress();
            assert!(s >= last_progress - 1e-12, "the swing went backwards");
            last_progress = s;
            // On the arc: the orientation is the slerp at its progress.
            assert!(cam.orientation().rotation_eq(a.slerp(b, s), 1e-9), "left the slerp arc");
        }
        assert!(last_progress > 1.0 - 1e-9);
        cam.snap();
        let to_point = (point - cam.position()).normalize();
        assert!(cam.forward().abs_diff_eq(to_point, 1e-12), "does not look at the point");
        // The target stays centred on the line of sight.
        let in_view = cam.view_matrix().transform_point3(target);
        assert!(in_view.x.abs() < 1e-12 && in_view.y.abs() < 1e-12 && in_view.z < 0.0);
        // And the up vector has no roll.
        assert!(cam.right().y.abs() < 1e-12);
    }
}

fn run_camera(dts: &[f64]) -> DQuat {
    let mut cam = ThirdPersonCamera::new(DVec3::ZERO, 3.0).with_half_life(0.2).unwrap();
    cam.look_at(DVec3::new(1.0, -0.5, 2.0));
    for &dt in dts {
        cam.update(dt);
    }
    cam.orientation()
}

#[test]
fn update_is_frame_rate_independent() {
    let mut rng = Rng(3);
    let mut random = Vec::new();
    let mut total = 0.0;
    loop {
        let dt = rng.range(0.001, 0.05);
        if total + dt >= 1.0 {
            random.push(1.0 - total);
            break;
        }
        total += dt;
        random.push(dt);
    }
    let reference = run_camera(&[1.0]);
    for dts in [vec![1.0 / 30.0; 30], vec![1.0 / 60.0; 60], vec![1.0 / 144.0; 144], random] {
        let q = run_camera(&dts);
        let err = q.angle_between(reference);
        assert!(err < 1e-12, "{} steps: {err}", dts.len());
    }
    // Not trivially at rest: after one second (five half-lives) 1/32 of the swing remains.
    let start = DQuat::IDENTITY;
    let mut cam = ThirdPersonCamera::new(DVec3::ZERO, 3.0);
    cam.look_at(DVec3::new(1.0, -0.5, 2.0));
    let total_angle = start.angle_between(cam.desired_orientation());
    assert!((reference.angle_between(cam.desired_orientation()) - total_angle / 32.0).abs() < 1e-12);

    // f32 too, within the 1e-4 rad.
    let run32 = |n: usize| {
        let mut cam = ThirdPersonCamera::new(Vec3::ZERO, 3.0);
        cam.look_at(Vec3::new(-1.0, 0.3, 2.0));
        for _ in 0..n {
            cam.update(1.0 / n as f32);
        }
        cam.orientation()
    };
    let r = run32(1);
    for n in [30, 60, 144] {
        assert!(run32(n).angle_between(r) < 1e-4);
    }
}

#[test]
fn view_matrix_is_the_inverse_rigid_transform() {
    let mut rng = Rng(5);
    for _ in 0..100 {
        let target = DVec3::new(rng.range(-9.0, 9.0), rng.range(-9.0, 9.0), rng.range(-9.0, 9.0));
        let mut cam = ThirdPersonCamera::new(target, rng.range(0.1, 30.0));
        cam.rotate(rng.range(-4.0, 4.0), rng.range(-4.0, 4.0));
        cam.update(rng.range(0.0, 0.2));
        let v = cam.view_matrix();
        let prod = v * cam.world_matrix();
        for c in 0..4 {
            for r in 0..4 {
                let e = if r == c { 1.0 } else { 0.0 };
                assert!((prod.get(r, c) - e).abs() < 1e-12);
            }
        }
        assert!((v.determinant() - 1.0).abs() < 1e-12, "not a proper rotation");
        assert_eq!(v.get(3, 0), 0.0);
        assert_eq!(v.get(3, 3), 1.0);
        // Camera at the origin of view space, target straight down −Z at the distance.
        assert!(v.transform_point3(cam.position()).abs_diff_eq(DVec3::ZERO, 1e-11));
        let t = v.transform_point3(target);
        assert!(t.abs_diff_eq(DVec3::new(0.0, 0.0, -cam.distance()), 1e-11));
        // Right-handed: camera right maps to +X, up to +Y.
        assert!(v.transform_vector3(cam.right()).abs_diff_eq(DVec3::X, 1e-12));
        assert!(v.transform_vector3(cam.up()).abs_diff_eq(DVec3::Y, 1e-12));
    }
    let cam = ThirdPersonCamera::new(Vec3::ZERO, 1.0);
    assert_eq!(cam.view_matrix() * cam.world_matrix(), Mat4::IDENTITY);
}

#[test]
fn yaw_pitch_roll_round_trip_and_conventions() {
    let mut rng = Rng(9);
    for _ in 0..2000 {
        let (y, p, r) = (rng.range(-3.1, 3.1), rng.range(-1.55, 1.55), rng.range(-3.1, 3.1));
        let q = yaw_pitch_roll_to_quat(y, p, r);
        let (y2, p2, r2) = quat_to_yaw_pitch_roll(q);
        assert!((y - y2).abs() < 1e-9 && (p - p2).abs() < 1e-12 && (r - r2).abs() < 1e-9);
        // Any rotation round-trips as a rotation.
        let g = rng.quat();
        let (a, b, c) = quat_to_yaw_pitch_roll(g);
        assert!(yaw_pitch_roll_to_quat(a, b, c).rotation_eq(g, 1e-9));
    }
    // Gimbal lock: straight up keeps the rotation.
    let q = yaw_pitch_roll_to_quat(0.7, PI / 2.0, 0.2);
    let (a, b, c) = quat_to_yaw_pitch_roll(q);
    assert_eq!(c, 0.0);
    assert!(yaw_pitch_roll_to_quat(a, b, c).rotation_eq(q, 1e-7));
    // Convention: positive yaw turns forward (−Z) towards −X (left), positive pitch up.
    let f = yaw_pitch_roll_to_quat(0.5f64, 0.0, 0.0) * DVec3::NEG_Z;
    assert!(f.abs_diff_eq(DVec3::new(-(0.5f64).sin(), 0.0, -(0.5f64).cos()), 1e-15));
    let f = yaw_pitch_roll_to_quat(0.0, 0.5f64, 0.0) * DVec3::NEG_Z;
    assert!(f.abs_diff_eq(DVec3::new(0.0, (0.5f64).sin(), -(0.5f64).cos()), 1e-15));
}

#[test]
fn euler_path_differs_from_slerp_across_the_yaw_seam() {
    // Yaw 170° to −170°, slightly pitched: slerp turns 20° through 180°; the naive Euler path
    // runs the long way through yaw 0.
    let a = yaw_pitch_roll_to_quat(170f64.to_radians(), -0.3, 0.0);
    let b = yaw_pitch_roll_to_quat(-170f64.to_radians(), -0.3, 0.0);
    let s = slerp_path(a, b, 21);
    let e = euler_path(a, b, 21);
    assert!(s[0].abs_diff_eq(e[0], 1e-12) && s[20].abs_diff_eq(e[20], 1e-12));
    // Midpoints: slerp behind (+Z offset is −Z forward... camera offset at yaw 180° is −Z).
    let yaw_of = |v: DVec3| v.x.atan2(v.z); // offset q·Z = (cos p sin y, −sin p, cos p cos y)
    assert!((yaw_of(s[10]).abs() - PI).abs() < 1e-12);
    assert!(yaw_of(e[10]).abs() < 1e-12);
    // Total path length: slerp's is the short arc, Euler's about 17× longer.
    let len = |p: &[DVec3]| p.windows(2).map(|w| (w[1] - w[0]).length()).sum::<f64>();
    assert!(len(&e) > 15.0 * len(&s), "{} vs {}", len(&e), len(&s));
    // A pitch-and-yaw change: the Euler path is not equally spaced, slerp is.
    let a = yaw_pitch_roll_to_quat(0.0, -1.2, 0.0);
    let b = yaw_pitch_roll_to_quat(2.5, 0.6, 0.0);
    let (s, e) = (slerp_path(a, b, 9), euler_path(a, b, 9));
    let steps = |p: &[DVec3]| p.windows(2).map(|w| (w[1] - w[0]).length()).collect::<Vec<_>>();
    let (ss, es) = (steps(&s), steps(&e));
    let spread = |v: &[f64]| v.iter().cloned().fold(0.0, f64::max) - v.iter().cloned().fold(9.0, f64::min);
    assert!(spread(&ss) < 1e-12);
    assert!(spread(&es) > 1e-2);
}

#[test]
fn checked_construction_and_setters() {
    assert!(matches!(ThirdPersonCamera::try_new(Vec3::ZERO, -1.0), Err(Error::OutOfRange { .. })));
    assert!(matches!(ThirdPersonCamera::try_new(Vec3::ZERO, f32::INFINITY), Err(Error::OutOfRange { .. })));
    assert!(matches!(
        ThirdPersonCamera::try_new(Vec3::new(f32::NAN, 0.0, 0.0), 1.0),
        Err(Error::NonFinite { .. })
    ));
    let err = ThirdPersonCamera::try_new(Vec3::ZERO, 0.0).unwrap_err();
    assert!(err.to_string().contains("camera distance"), "{err}");
    let mut cam = ThirdPersonCamera::try_new(DVec3::ZERO, 2.0).unwrap();
    assert!(cam.set_half_life(f64::NAN).is_err());
    assert!(cam.set_pitch_limit(-0.1).is_err());
    assert!(cam.set_pitch_limit(PI / 2.0).is_err());
    assert!(cam.set_distance(0.0).is_err());
    cam.rotate(0.0, 1.4);
    cam.set_pitch_limit(0.5).unwrap();
    assert_eq!(cam.pitch(), 0.5);
    // Zero half-life: every update snaps.
    cam.set_half_life(0.0).unwrap();
    cam.rotate(2.0, 0.0);
    cam.update(1e-3);
    assert!(cam.orientation().rotation_eq(cam.desired_orientation(), 1e-15));
    // Yaw wraps, and the wrapped yaw describes the same orientation.
    let mut c = ThirdPersonCamera::new(DVec3::ZERO, 1.0);
    c.rotate(7.0, 0.2);
    assert!(c.yaw() > -PI && c.yaw() <= PI);
    assert!(c.desired_orientation().rotation_eq(yaw_pitch_roll_to_quat(7.0, 0.2, 0.0), 1e-12));
    let _ = Quat::IDENTITY;
}
