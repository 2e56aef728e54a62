//! The panel's engine Euler angles. Engine frames and Euler conventions belong to the core's
//! `convention` module; until it exists the panel shows the Euler angles putar already has
//! (the camera's yaw/pitch/roll and the intrinsic Y-X-Z sequence Unity's `Euler` uses) in
//! putar's own right-handed frame, and says so.

use std::fmt::Write as _;

use putar::camera::quat_to_yaw_pitch_roll;
use putar::{EulerSeq, Quat};

/// Panel lines with the Euler angles of the camera orientation `q` (degrees).
pub(crate) fn euler_lines(q: Quat) -> String {
    let mut s = String::new();
    let (yaw, pitch, roll) = quat_to_yaw_pitch_roll(q);
    let _ = writeln!(
        s,
        "camera yaw / pitch / roll (putar frame)\n  {:8.3}° {:8.3}° {:8.3}°",
        yaw.to_degrees(),
        pitch.to_degrees(),
        roll.to_degrees()
    );
    let (a, lock) = q.to_euler(EulerSeq::YXZ);
    let _ = writeln!(
        s,
        "Euler YXZ (Unity's order, right-handed frame)\n  y {:8.3}°  x {:8.3}°  z {:8.3}°{}",
        a[0].to_degrees(),
        a[1].to_degrees(),
        a[2].to_degrees(),
        if lock { "  (gimbal lock)" } else { "" }
    );
    s.push_str("Unity / Unreal frames: waiting for putar's convention module\n");
    s
}
