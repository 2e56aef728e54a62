//! The camera's orientation as Unity and Unreal would report it for the same camera.
//!
//! The demo's world is three.js's frame ([`Frame::THREEJS`]: right-handed, +Y up, models face
//! +Z) and its camera looks down its local −Z. Unity (left-handed, +Y up, cameras look +Z) and
//! Unreal (left-handed, +Z up, cameras look +X) differ both in the world frame and in which
//! local axis a camera looks along, so the engine rotation of *the same physical camera* is
//! built from where it looks, where its up and its right point, re-expressed with putar's
//! exact frame change and put on the engine's camera axes (what `Quaternion.LookRotation` /
//! `FRotationMatrix::MakeFromXZ` would give). The Euler angles are then the engines' own:
//! [`putar::convention::unity::euler_angles`] and [`putar::convention::unreal::Rotator`].

use std::fmt::Write as _;

use putar::camera::quat_to_yaw_pitch_roll;
use putar::convention::{unity, unreal::Rotator};
use putar::{Frame, Quat, Vec3};

/// The demo's camera's forward, up and right, in the coordinates of `frame`.
fn camera_axes(q: Quat, frame: Frame) -> (Vec3, Vec3, Vec3) {
    let change = Frame::THREEJS.to(frame);
    (change.vector(q * -Vec3::Z), change.vector(q * Vec3::Y), change.vector(q * Vec3::X))
}

/// The rotation a Unity camera (local +Z forward, +Y up, +X right) needs to look the way the
/// demo camera with orientation `q` looks.
///
/// ```
/// use putar::Quat;
/// // The demo camera at rest looks down three.js −Z, which is Unity's −Z too: yaw 180°.
/// let e = putar::convention::unity::euler_angles(putar_wasm::engines::unity_camera(Quat::IDENTITY));
/// assert!((e.y - 180.0).abs() < 1e-4 && e.x.abs() < 1e-4 && e.z.abs() < 1e-4);
/// ```
pub fn unity_camera(q: Quat) -> Quat {
    let (forward, up, right) = camera_axes(q, Frame::UNITY);
    Quat::from_axes(right, up, forward)
}

/// The rotation an Unreal camera (local +X forward, +Y right, +Z up) needs to look the way the
/// demo camera with orientation `q` looks.
///
/// ```
/// use putar::{convention::unreal::Rotator, Quat};
/// let r = Rotator::from_quat(putar_wasm::engines::unreal_camera(Quat::from_rotation_x(0.5)));
/// assert!((r.pitch - 0.5f32.to_degrees()).abs() < 1e-3); // looking up is positive pitch
/// ```
pub fn unreal_camera(q: Quat) -> Quat {
    let (forward, up, right) = camera_axes(q, Frame::UNREAL);
    Quat::from_axes(forward, right, up)
}

/// Panel lines with the Euler angles of the camera orientation `q` (degrees).
pub(crate) fn euler_lines(q: Quat) -> String {
    let mut s = String::new();
    let (yaw, pitch, roll) = quat_to_yaw_pitch_roll(q);
    let _ = writeln!(
        s,
        "putar camera yaw / pitch / roll\n  {:8.3}° {:8.3}° {:8.3}°",
        yaw.to_degrees(),
        pitch.to_degrees(),
        roll.to_degrees()
    );
    let e = unity::euler_angles(unity_camera(q));
    let _ = writeln!(s, "Unity eulerAngles (x, y, z)\n  {:8.3}° {:8.3}° {:8.3}°", e.x, e.y, e.z);
    let r = Rotator::from_quat(unreal_camera(q));
    let _ =
        writeln!(s, "Unreal FRotator (pitch, yaw, roll)\n  {:8.3}° {:8.3}° {:8.3}°", r.pitch, r.yaw, r.roll);
    s
}
