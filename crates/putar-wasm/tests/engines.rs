//! The panel's Unity and Unreal angles describe the same physical camera as putar's.

use putar::convention::{unity, unreal::Rotator};
use putar::{Frame, Vec3};
use putar_wasm::demo::Demo;
use putar_wasm::engines::{unity_camera, unreal_camera};

/// Angles (degrees) equal modulo 360.
fn same_angle(a: f32, b: f32, tol: f32) -> bool {
    let d = (a - b).rem_euclid(360.0);
    d < tol || 360.0 - d < tol
}

#[test]
fn start_camera_in_unity_and_unreal() {
    // At start the demo camera looks down three.js −Z, 20.05° (0.35 rad) below the horizon.
    let demo = Demo::new();
    let q = demo.camera_orientation();
    let down = 0.35f32.to_degrees();
    let e = unity::euler_angles(unity_camera(q));
    // Unity: looking along −Z is yaw 180°; positive x tilts a camera down.
    assert!(
        same_angle(e.x, down, 1e-3) && same_angle(e.y, 180.0, 1e-3) && same_angle(e.z, 0.0, 1e-3),
        "{e:?}"
    );
    let r = Rotator::from_quat(unreal_camera(q));
    // Unreal: three.js −Z is Unreal −X, yaw ±180°; looking down is negative pitch.
    assert!((r.pitch + down).abs() < 1e-3 && same_angle(r.yaw, 180.0, 1e-3) && r.roll.abs() < 1e-3, "{r:?}");
    let text = demo.text();
    assert!(text.contains("Unity eulerAngles") && text.contains("Unreal FRotator"), "{text}");
}

#[test]
fn turning_right_increases_unity_and_unreal_yaw() {
    let mut demo = Demo::new();
    demo.drag(100.0 * std::f32::consts::FRAC_PI_2 / 0.5, 0.0); // 90° to the right
    for _ in 0..600 {
        demo.step(1.0 / 60.0);
    }
    let q = demo.camera_orientation();
    let e = unity::euler_angles(unity_camera(q));
    assert!(same_angle(e.y, 270.0, 1e-2), "{e:?}"); // Unity yaw is clockwise seen from above
    let r = Rotator::from_quat(unreal_camera(q));
    assert!(same_angle(r.yaw, 270.0, 1e-2), "{r:?}");
}

#[test]
fn engine_cameras_look_where_the_demo_camera_looks() {
    // Over a spread of yaw/pitch/roll, the engine camera's local forward/up, rotated by the
    // engine rotation, are the demo camera's forward/up re-expressed in the engine's frame.
    let to_unity = Frame::THREEJS.to(Frame::UNITY);
    let to_unreal = Frame::THREEJS.to(Frame::UNREAL);
    for i in 0..200 {
        let t = i as f32;
        let q = putar::camera::yaw_pitch_roll_to_quat(
            t * 0.37 - 3.0,
            (t * 0.13).sin() * 1.4,
            (t * 0.71).cos() * 0.5,
        );
        let (f, u) = (q * -Vec3::Z, q * Vec3::Y);
        let qu = unity_camera(q);
        assert!(qu.is_normalized());
        assert!((qu * Vec3::Z).abs_diff_eq(to_unity.vector(f), 1e-5));
        assert!((qu * Vec3::Y).abs_diff_eq(to_unity.vector(u), 1e-5));
        // Unity's own Euler round trip reproduces it.
        let e = unity::euler_angles(qu);
        assert!(unity::euler(e.x, e.y, e.z).rotation_eq(qu, 1e-4));
        let qe = unreal_camera(q);
        assert!((qe * Vec3::X).abs_diff_eq(to_unreal.vector(f), 1e-5));
        assert!((qe * Vec3::Z).abs_diff_eq(to_unreal.vector(u), 1e-5));
        let r = Rotator::from_quat(qe);
        assert!(r.to_quat().rotation_eq(qe, 2e-3), "{r:?}"); // Unreal pins pitch near ±90°
    }
}
