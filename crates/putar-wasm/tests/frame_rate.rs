//! The same input sequence replayed at different frame rates (and with jittery frame times)
//! ends in the same camera orientation within 1e-4 rad: the demo's camera is putar's
//! frame-rate-independent damped slerp, and the naive Euler mode damps with the same factor.

use putar::Quat;
use putar_wasm::demo::{Demo, Swing};

/// What happens at the start of each chunk of time, and how long the chunk lasts (seconds).
#[derive(Clone, Copy)]
enum Input {
    Drag(f32, f32),
    Move(f32, f32),
    Zoom(f32),
    LookAt,
    Mode(Swing),
    Nothing,
}

const SCENARIO: &[(Input, f64)] = &[
    (Input::Drag(250.0, -60.0), 0.5),
    (Input::Move(1.0, 0.0), 0.5),
    (Input::Zoom(200.0), 1.0 / 6.0),
    (Input::Move(1.0, -1.0), 1.0 / 3.0),
    (Input::Move(0.0, 0.0), 1.0 / 6.0),
    (Input::LookAt, 1.0 / 3.0), // mid-swing when the next input arrives
    (Input::Drag(-180.0, 90.0), 0.5),
    (Input::Mode(Swing::NaiveEuler), 1.0 / 6.0),
    (Input::Drag(300.0, -40.0), 1.0 / 3.0),
    (Input::Mode(Swing::Slerp), 1.0 / 6.0),
    (Input::Nothing, 1.0 / 6.0),
];

fn apply(demo: &mut Demo, input: Input) {
    match input {
        Input::Drag(dx, dy) => demo.drag(dx, dy),
        Input::Move(f, r) => demo.set_move(f, r),
        Input::Zoom(z) => demo.zoom(z),
        Input::LookAt => demo.look_at_marker(),
        Input::Mode(m) => demo.set_swing(m),
        Input::Nothing => {}
    }
}

/// Runs the scenario with each chunk cut into frames by `frames(chunk_seconds)`.
fn run(frames: &mut dyn FnMut(f64) -> Vec<f32>) -> Vec<(Quat, putar::Vec3, f32)> {
    let mut demo = Demo::new();
    let mut checkpoints = Vec::new();
    for &(input, seconds) in SCENARIO {
        apply(&mut demo, input);
        for dt in frames(seconds) {
            demo.step(dt);
        }
        checkpoints.push((demo.camera_orientation(), demo.character_position(), demo.swing_angle()));
    }
    checkpoints
}

fn fixed(fps: u32) -> impl FnMut(f64) -> Vec<f32> {
    move |seconds| {
        let n = (seconds * fps as f64).round() as usize;
        assert!(
            (n as f64 - seconds * fps as f64).abs() < 1e-9,
            "{seconds} s is not whole frames at {fps} fps"
        );
        vec![1.0 / fps as f32; n]
    }
}

fn compare(reference: &[(Quat, putar::Vec3, f32)], other: &[(Quat, putar::Vec3, f32)], label: &str) -> f32 {
    let mut worst = 0.0f32;
    for (i, (a, b)) in reference.iter().zip(other).enumerate() {
        let angle = a.0.angle_between(b.0);
        worst = worst.max(angle);
        assert!(angle < 1e-4, "{label}: checkpoint {i}: orientations differ by {angle} rad");
        let walk = (a.1 - b.1).length();
        assert!(walk < 1e-3, "{label}: checkpoint {i}: character positions differ by {walk} m");
    }
    worst
}

#[test]
fn fixed_frame_rates_agree() {
    let reference = run(&mut fixed(60));
    // The scenario really swings: several checkpoints are mid-swing, where a frame-rate
    // dependent smoothing would show its error.
    let mid_swing = reference.iter().filter(|c| c.2 > 0.05).count();
    assert!(mid_swing >= 4, "only {mid_swing} checkpoints are mid-swing");
    for fps in [24, 30, 120, 144, 240] {
        let other = run(&mut fixed(fps));
        let worst = compare(&reference, &other, &format!("{fps} fps"));
        eprintln!("{fps} fps vs 60 fps: max orientation difference {worst:.2e} rad");
    }
}

#[test]
fn jittery_frame_times_agree() {
    let reference = run(&mut fixed(60));
    // Frame times between 2 ms and 50 ms from a fixed linear congruential sequence, the last
    // frame of each chunk shortened so the chunk's total is exact.
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut jitter = move |seconds: f64| {
        let mut out = Vec::new();
        let mut left = seconds;
        while left > 1e-12 {
            state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            let dt = (0.002 + 0.048 * u).min(left);
            out.push(dt as f32);
            left -= dt;
        }
        out
    };
    let other = run(&mut jitter);
    let worst = compare(&reference, &other, "jittery frames");
    eprintln!("jittery frames vs 60 fps: max orientation difference {worst:.2e} rad");
}

#[test]
fn one_big_step_equals_many_small_ones_mid_swing() {
    let mut a = Demo::new();
    a.look_at_marker();
    let mut b = a.clone();
    a.step(0.2);
    for _ in 0..200 {
        b.step(0.001);
    }
    let angle = a.camera_orientation().angle_between(b.camera_orientation());
    assert!(angle < 1e-4, "{angle}");
    // Not at rest yet: the comparison is meaningful.
    assert!(a.swing_angle() > 0.1);
}
