//! Behaviour of the demo simulation the page runs: camera input, swings and their drawn
//! paths, the naive Euler comparison, walking, matrices, the C exports and input scripts.

use putar::camera::quat_to_yaw_pitch_roll;
use putar::{Quat, Vec3};
use putar_wasm::demo::{frame, Demo, Swing, PATH_POINTS, PATH_SCALE, PIVOT_HEIGHT, WALK_SPEED};
use putar_wasm::{exports, script};

fn points(flat: &[f32]) -> Vec<Vec3> {
    flat.chunks(3).map(|c| Vec3::new(c[0], c[1], c[2])).collect()
}

fn settle(demo: &mut Demo) {
    for _ in 0..600 {
        demo.step(1.0 / 60.0);
    }
}

/// Clip-space → normalized device coordinates of a world point under the frame's matrix.
fn project(demo: &Demo, p: Vec3) -> (f32, f32) {
    let m = &demo.frame()[frame::VIEW_PROJ..frame::VIEW_PROJ + 16];
    let clip: Vec<f32> = (0..4).map(|r| m[r] * p.x + m[4 + r] * p.y + m[8 + r] * p.z + m[12 + r]).collect();
    assert!(clip[3] > 0.0, "point behind the camera");
    (clip[0] / clip[3], clip[1] / clip[3])
}

#[test]
fn the_pivot_is_in_the_middle_of_the_screen_and_the_marker_after_look_at() {
    let mut demo = Demo::new();
    let pivot = Vec3::new(0.0, PIVOT_HEIGHT, 0.0);
    let (x, y) = project(&demo, pivot);
    assert!(x.abs() < 1e-5 && y.abs() < 1e-5, "pivot at ({x}, {y})");
    let (mx, _) = project(&demo, demo.marker_centre());
    assert!(mx > 0.2, "marker starts right of centre, at x = {mx}");
    demo.look_at_marker();
    settle(&mut demo);
    let (mx, my) = project(&demo, demo.marker_centre());
    assert!(mx.abs() < 1e-3 && my.abs() < 1e-3, "marker at ({mx}, {my}) after look at");
}

#[test]
fn drag_right_turns_the_view_right_and_pitch_is_clamped() {
    let mut demo = Demo::new();
    demo.drag(100.0, 0.0);
    settle(&mut demo);
    // Looking down −Z at start; turning right swings the view towards +X.
    assert!(demo.camera_forward().x > 0.4, "{:?}", demo.camera_forward());
    demo.drag(0.0, 1e5); // drag far down: look down, but never past the pitch limit
    settle(&mut demo);
    let limit = 85f32.to_radians();
    assert!((demo.desired_pitch() + limit).abs() < 1e-6, "{}", demo.desired_pitch());
    let down = -demo.camera_forward().y;
    assert!((down - limit.sin()).abs() < 1e-4, "looking down by asin({down})");
    assert!(demo.camera_position().y > PIVOT_HEIGHT + 6.0);
    // Garbage input is ignored instead of poisoning the camera.
    demo.drag(f32::NAN, 3.0);
    demo.step(f32::INFINITY);
    demo.step(-1.0);
    assert!(demo.camera_orientation().is_finite());
    assert!((demo.desired_pitch() + limit).abs() < 1e-6);
}

#[test]
fn the_slerp_arc_runs_from_the_swing_start_to_the_target_with_equal_steps() {
    let mut demo = Demo::new();
    let start = demo.camera_orientation();
    demo.look_at_marker();
    demo.step(0.05);
    let pts = points(demo.path(0));
    assert_eq!(pts.len(), PATH_POINTS);
    let pivot = Vec3::new(0.0, PIVOT_HEIGHT, 0.0);
    let r = demo.distance() * PATH_SCALE;
    for p in &pts {
        assert!(((*p - pivot).length() - r).abs() < 1e-4);
    }
    assert!(pts[0].abs_diff_eq(pivot + start * Vec3::Z * r, 1e-4));
    let end = demo.target_orientation();
    assert!(pts[PATH_POINTS - 1].abs_diff_eq(pivot + end * Vec3::Z * r, 1e-4));
    // Slerp turns at constant speed about one axis: equal chords.
    let chords: Vec<f32> = pts.windows(2).map(|w| (w[1] - w[0]).length()).collect();
    let (lo, hi) = chords.iter().fold((f32::MAX, 0.0f32), |(lo, hi), &c| (lo.min(c), hi.max(c)));
    assert!(hi - lo < 1e-4 * hi.max(1.0), "chords from {lo} to {hi}");
    // The camera itself is on that arc (scaled back to the orbit radius).
    let cam = (demo.camera_position() - pivot) * PATH_SCALE + pivot;
    let nearest = pts.iter().map(|p| (*p - cam).length()).fold(f32::MAX, f32::min);
    assert!(nearest < hi, "camera {nearest} from the arc");
    assert!(demo.path(1).is_empty(), "no Euler path in slerp mode");
    settle(&mut demo);
    assert!(demo.path(0).is_empty(), "arc gone once the swing is over");
}

#[test]
fn naive_euler_goes_the_long_way_round_across_the_yaw_seam() {
    let run = |swing| {
        let mut demo = Demo::new();
        demo.set_swing(swing);
        demo.drag(-600.0, 0.0); // yaw +3.0 rad
        settle(&mut demo);
        demo.drag(-130.0, 0.0); // yaw 3.65 rad, wrapped to −2.63
        let mut swept = 0.0;
        let mut prev = demo.camera_orientation();
        let mut paths = None;
        for i in 0..300 {
            demo.step(1.0 / 60.0);
            swept += prev.angle_between(demo.camera_orientation());
            prev = demo.camera_orientation();
            if i == 2 {
                paths = Some((points(demo.path(0)), points(demo.path(1))));
            }
        }
        (demo, swept, paths.unwrap())
    };
    let (slerp, slerp_swept, (slerp_arc, none)) = run(Swing::Slerp);
    let (naive, naive_swept, (arc, euler)) = run(Swing::NaiveEuler);
    assert!((slerp_swept - 0.65).abs() < 1e-3, "slerp swept {slerp_swept}");
    assert!((naive_swept - (std::f32::consts::TAU - 0.65)).abs() < 2e-2, "naive swept {naive_swept}");
    assert!(none.is_empty());
    assert_eq!(euler.len(), PATH_POINTS);
    // Same end points, very different curves.
    assert!(
        euler[0].abs_diff_eq(arc[0], 1e-4) && euler[PATH_POINTS - 1].abs_diff_eq(arc[PATH_POINTS - 1], 1e-4)
    );
    let gap = euler.iter().zip(&arc).map(|(a, b)| (*a - *b).length()).fold(0.0, f32::max);
    assert!(gap > 2.0, "Euler path only {gap} from the arc");
    assert!(slerp_arc[0].abs_diff_eq(arc[0], 1e-4));
    // Both arrive at the same place.
    assert!(slerp.camera_orientation().angle_between(naive.camera_orientation()) < 1e-3);
}

#[test]
fn switching_modes_keeps_the_orientation_up_to_the_roll_the_camera_cannot_hold() {
    let mut demo = Demo::new();
    demo.drag(200.0, 80.0);
    demo.step(0.1);
    let before = demo.camera_orientation();
    // Mid-way along a slerp arc between two roll-free orientations there is some roll.
    let (_, _, roll) = quat_to_yaw_pitch_roll(before);
    assert!(roll.abs() > 1e-3, "roll {roll}");
    demo.set_swing(Swing::NaiveEuler);
    assert!(demo.camera_orientation().angle_between(before) < 1e-5);
    demo.step(0.1);
    let mid = demo.camera_orientation();
    let (_, _, roll_left) = quat_to_yaw_pitch_roll(mid);
    assert!(roll_left.abs() < roll.abs(), "naive mode damps roll towards 0 too");
    // putar's camera is roll-free: going back drops the roll that is left, and nothing else.
    demo.set_swing(Swing::Slerp);
    let jump = demo.camera_orientation().angle_between(mid);
    assert!((jump - roll_left.abs()).abs() < 1e-5, "jump {jump} vs roll {roll_left}");
    settle(&mut demo);
    assert!(demo.swing_angle() < 1e-4);
    // At rest there is no roll, and switching is seamless both ways.
    let rest = demo.camera_orientation();
    demo.set_swing(Swing::NaiveEuler);
    assert!(demo.camera_orientation().angle_between(rest) < 1e-6);
    demo.set_swing(Swing::Slerp);
    assert!(demo.camera_orientation().angle_between(rest) < 1e-6);
}

#[test]
fn walking_is_relative_to_the_aim_and_the_character_turns_to_face_it() {
    let mut demo = Demo::new();
    demo.drag(-100.0 * std::f32::consts::FRAC_PI_2 / 0.5, 0.0); // aim 90° left: towards −X
    demo.set_move(1.0, 1.0); // diagonal: no faster than straight
    for _ in 0..60 {
        demo.step(1.0 / 60.0);
    }
    let p = demo.character_position();
    assert!((p.length() - WALK_SPEED).abs() < 1e-3, "walked {} m in 1 s", p.length());
    let dir = p.normalize();
    // Forward is −X, right is −Z: half way between.
    assert!(dir.abs_diff_eq(Vec3::new(-1.0, 0.0, -1.0).normalize(), 1e-5), "{dir:?}");
    // After a second of turning (half-life 0.08 s) the character faces where it walks.
    let m = &demo.frame()[frame::CHARACTER..frame::CHARACTER + 16];
    let facing = Vec3::new(m[8], m[9], m[10]); // model +Z column
    assert!(facing.abs_diff_eq(dir, 1e-3), "{facing:?}");
    assert!(Vec3::new(m[12], m[13], m[14]).abs_diff_eq(p, 1e-6));
    // The camera follows.
    assert!(((demo.camera_position() - p).length() - (PIVOT_HEIGHT.hypot(demo.distance()))).abs() < 0.5);
}

#[test]
fn the_frame_record_matches_the_accessors() {
    let mut demo = Demo::new();
    demo.drag(30.0, -10.0);
    demo.step(0.07);
    let f = demo.frame();
    let q = Quat::from_array([f[48], f[49], f[50], f[51]]);
    assert_eq!(q, demo.camera_orientation());
    assert_eq!(Vec3::new(f[52], f[53], f[54]), demo.camera_position());
    assert_eq!(f[frame::SWING_ANGLE], demo.swing_angle());
    assert_eq!(f[frame::DISTANCE], demo.distance());
    assert_eq!(f[frame::YAW], demo.desired_yaw());
    assert_eq!(f[frame::PITCH], demo.desired_pitch());
    let t = Quat::from_array([f[58], f[59], f[60], f[61]]);
    assert_eq!(t, demo.target_orientation());
    // The panel prints the same quaternion and its matrix.
    let text = demo.text();
    assert!(text.contains(&format!("{q:.4}")), "{text}");
    let m = q.to_mat3();
    assert!(
        text.contains(&format!("[{:8.4} {:8.4} {:8.4} ]", m.get(1, 0), m.get(1, 1), m.get(1, 2))),
        "{text}"
    );
}

#[test]
fn exports_drive_the_same_demo() {
    exports::putar_demo_reset();
    assert_eq!(exports::putar_demo_frame_len() as usize, frame::LEN);
    let mut native = Demo::new();
    exports::putar_demo_drag(120.0, -40.0);
    native.drag(120.0, -40.0);
    exports::putar_demo_set_move(1.0, 0.0);
    native.set_move(1.0, 0.0);
    exports::putar_demo_zoom(-300.0);
    native.zoom(-300.0);
    exports::putar_demo_set_euler_mode(1);
    native.set_swing(Swing::NaiveEuler);
    for _ in 0..20 {
        exports::putar_demo_step(0.02);
        native.step(0.02);
    }
    // SAFETY: the export returns a pointer to `frame::LEN` floats that stay valid until the
    // next call that changes the demo; none happens while the slice is alive.
    let f = unsafe { std::slice::from_raw_parts(exports::putar_demo_frame(), frame::LEN) };
    assert_eq!(f, native.frame().as_slice());
    assert_eq!(exports::putar_demo_path_len(1) as usize, native.path(1).len());
    assert!(exports::putar_demo_path_len(1) > 0);
    assert_eq!(exports::putar_demo_path_len(7), 0);
    assert_eq!(exports::putar_demo_set_viewport(f32::NAN, 1.0), 0);
}

#[test]
fn scripts_parse_and_reject_bad_lines_by_number() {
    let cmds = script::parse(
        "# a comment\n\nviewport 800 600\ndrag 10 -5\nmove 1 0 # walk\nstep 0.5 2\neuler 1\nlookat\nzoom 3\n",
    )
    .unwrap();
    assert_eq!(cmds.len(), 7);
    let demo = script::run(&cmds);
    assert_eq!(demo.viewport(), (800.0, 600.0));
    assert_eq!(demo.swing(), Swing::NaiveEuler);
    assert!((demo.character_position().length() - 2.0 * WALK_SPEED * 0.5 * 2.0 / 2.0).abs() < 1e-4);
    for (bad, needle) in [
        ("drag 1", "line 1: missing number"),
        ("step 0.1 2\nstep x 1", "line 2: \"x\" is not a number"),
        ("step 0 3", "dt > 0"),
        ("step 0.1 2.5", "whole count"),
        ("zoom inf", "not finite"),
        ("euler 2", "euler takes 0 or 1"),
        ("lookat now", "too many arguments"),
        ("fly 1 2", "unknown command \"fly\""),
    ] {
        let err = script::parse(bad).unwrap_err().to_string();
        assert!(err.contains(needle), "{bad:?}: {err}");
    }
}
