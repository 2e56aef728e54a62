//! Engine frames and presets: frame changes (exactness, handedness, converted rotations
//! rotate converted vectors), hand-written basis changes, and each engine's rules.

use putar::convention::{
    blender, gltf, godot, source::QAngle, threejs, unity, unreal, unreal::Rotator, EulerOrder,
};
use putar::{DMat3, DQuat, DVec3, Error, Frame, Handedness, Quat, SignedAxis};
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

mod common;
use common::Rng;

impl Rng {
    fn vec(&mut self) -> DVec3 {
        DVec3::new(self.range(-2.0, 2.0), self.range(-2.0, 2.0), self.range(-2.0, 2.0))
    }
}

#[test]
fn frames_match_the_design_table() {
    use Handedness::*;
    let table = [
        (Frame::UNITY, Left, SignedAxis::POS_Y, SignedAxis::POS_Z),
        (Frame::UNREAL, Left, SignedAxis::POS_Z, SignedAxis::POS_X),
        (Frame::GODOT, Right, SignedAxis::POS_Y, SignedAxis::NEG_Z),
        (Frame::BLENDER, Right, SignedAxis::POS_Z, SignedAxis::POS_Y),
        (Frame::GLTF, Right, SignedAxis::POS_Y, SignedAxis::NEG_Z),
        (Frame::MAYA, Right, SignedAxis::POS_Y, SignedAxis::NEG_Z),
        (Frame::MAX, Right, SignedAxis::POS_Z, SignedAxis::POS_Y),
        (Frame::SOURCE, Right, SignedAxis::POS_Z, SignedAxis::POS_X),
        (Frame::BEVY, Right, SignedAxis::POS_Y, SignedAxis::NEG_Z),
        (Frame::THREEJS, Right, SignedAxis::POS_Y, SignedAxis::NEG_Z),
    ];
    for (f, hand, up, camera) in table {
        assert_eq!(f.handedness(), hand, "{f}");
        assert_eq!(f.up, up, "{f}");
        assert_eq!(f.camera_forward, camera, "{f}");
        let axes = [f.right.axis, f.up.axis, f.forward.axis];
        assert!(axes[0] != axes[1] && axes[1] != axes[2] && axes[0] != axes[2], "{f}");
        assert_eq!(f.name.parse::<Frame>().unwrap(), f);
    }
    // Model fronts: glTF +Z, Blender −Y, Unreal +X, Source +X with +Y to the left.
    assert_eq!(Frame::GLTF.forward, SignedAxis::POS_Z);
    assert_eq!(Frame::BLENDER.forward, SignedAxis::NEG_Y);
    assert_eq!(Frame::SOURCE.right, SignedAxis::NEG_Y);
    assert_eq!(
        "cryengine".parse::<Frame>().unwrap_err().to_string(),
        "invalid engine: unknown engine \"cryengine\"; expected one of unity, unreal, godot, blender, gltf, maya, 3dsmax, source, bevy, threejs"
    );
}

#[test]
fn frame_changes_are_exact_and_consistent_for_every_pair() {
    let mut rng = Rng(1);
    for a in Frame::ALL {
        for b in Frame::ALL {
            let c = a.to(b);
            let p = c.matrix::<f64>();
            // A signed permutation: orthogonal, det ±1 exactly by handedness.
            assert_eq!(p.transpose() * p, DMat3::IDENTITY);
            assert_eq!(p.determinant(), if a.handedness() == b.handedness() { 1.0 } else { -1.0 }, "{a}→{b}");
            assert_eq!(c.is_reflection(), a.handedness() != b.handedness());
            // Meaning is preserved: up to up, front to front, right to right.
            assert_eq!(c.vector(a.up.to_vector::<f64>()), b.up.to_vector());
            assert_eq!(c.vector(a.forward.to_vector::<f64>()), b.forward.to_vector());
            assert_eq!(c.vector(a.right.to_vector::<f64>()), b.right.to_vector());
            assert_eq!(c.inverse(), b.to(a));
            for _ in 0..200 {
                let q = rng.quat();
                let v = rng.vec();
                let q2 = c.quat(q);
                // The converted rotation rotates converted vectors to converted results.
                assert!((q2 * c.vector(v)).abs_diff_eq(c.vector(q * v), 1e-14), "{a}→{b}");
                assert!(c.mat3(&q.to_mat3()).abs_diff_eq(q2.to_mat3(), 1e-15));
                assert_eq!(c.vector(v), p * v);
                // Round trips are exact (bitwise).
                assert_eq!(c.inverse().quat(q2), q);
                assert_eq!(c.inverse().vector(c.vector(v)), v);
                let m = q.to_mat3();
                assert_eq!(c.inverse().mat3(&c.mat3(&m)), m);
            }
            for mid in Frame::ALL {
                assert_eq!(a.to(mid).then(mid.to(b)), c);
            }
        }
    }
}

#[test]
fn gltf_node_rotation_to_blender_and_unity_matches_hand_written_matrices() {
    // glTF (x, y, z) in Blender is (x, −z, y): the inverse of the exporter's (x, z, −y).
    let gltf_to_blender = DMat3::from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]);
    // glTF (x, y, z) in Unity is (−x, y, z): importers mirror x.
    let gltf_to_unity = DMat3::from_rows([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let node = gltf::node_rotation([0.259, 0.0, 0.0, 0.966]).unwrap(); // ≈ 30° about x
    let r = node.to_mat3();
    for (target, p) in [(Frame::BLENDER, gltf_to_blender), (Frame::UNITY, gltf_to_unity)] {
        let q = Frame::GLTF.to(target).quat(node);
        let expected = p * r * p.transpose();
        assert!(q.to_mat3().abs_diff_eq(expected, 1e-15), "{target}");
        assert_eq!(Frame::GLTF.to(target).matrix::<f64>(), p);
    }
    // The well-known component forms: Unity (x, −y, −z, w), Blender (x, −z, y, w).
    let u = Frame::GLTF.to(Frame::UNITY).quat(node);
    assert_eq!(u.to_array(), [node.x, -node.y, -node.z, node.w]);
    let q = DQuat::from_xyzw(0.1, 0.2, 0.3, 0.927).normalize();
    let b = Frame::GLTF.to(Frame::BLENDER).quat(q);
    assert_eq!(b.to_array(), [q.x, -q.z, q.y, q.w]);
}

#[test]
fn gltf_node_rotations_are_checked_and_normalized() {
    let q = gltf::node_rotation([0.0, 3.0, 0.0, 4.0f64]).unwrap();
    assert!(q.abs_diff_eq(DQuat::from_xyzw(0.0, 0.6, 0.0, 0.8), 2e-16));
    assert_eq!(
        gltf::node_rotation([0.0f64; 4]).unwrap_err(),
        Error::ZeroLength { what: "glTF node rotation", length: 0.0 }
    );
    assert_eq!(
        gltf::node_rotation([f64::NAN, 0.0, 0.0, 1.0]).unwrap_err(),
        Error::NonFinite { what: "glTF node rotation" }
    );
    assert_eq!(gltf::to_node_rotation(DQuat::from_xyzw(0.0, 0.0, 2.0, 0.0)), [0.0, 0.0, 1.0, 0.0]);
}

// ---------------------------------------------------------------- Unity

#[test]
// 0.7071068 is the value Unity prints, not an approximation of a constant we mean to use.
#[allow(clippy::approx_constant)]
fn unity_euler_known_values() {
    let q = unity::euler(90.0f32, 0.0, 0.0);
    assert!(q.abs_diff_eq(Quat::from_xyzw(0.7071068, 0.0, 0.0, 0.7071068), 1e-7), "{q:?}");
    let h = FRAC_1_SQRT_2;
    assert!(unity::euler(0.0, 90.0, 0.0).abs_diff_eq(DQuat::from_xyzw(0.0, h, 0.0, h), 2e-16));
    assert!(unity::euler(0.0, 0.0, 90.0).abs_diff_eq(DQuat::from_xyzw(0.0, 0.0, h, h), 2e-16));
    // z, then x, then y about the world axes: q = AngleAxis(y, up) · AngleAxis(x, right) · AngleAxis(z, fwd).
    let mut rng = Rng(3);
    for _ in 0..1000 {
        let (x, y, z) = (rng.range(-400.0, 400.0), rng.range(-400.0, 400.0), rng.range(-400.0, 400.0));
        let e =
            unity::angle_axis(y, DVec3::Y) * unity::angle_axis(x, DVec3::X) * unity::angle_axis(z, DVec3::Z);
        assert!(unity::euler(x, y, z).abs_diff_eq(e, 1e-15));
    }
}

#[test]
fn unity_euler_angles_wrap_and_round_trip() {
    let mut rng = Rng(4);
    for _ in 0..20_000 {
        let (x, y, z) = (rng.range(-89.0, 89.0), rng.range(-720.0, 720.0), rng.range(-720.0, 720.0));
        let q = unity::euler(x, y, z);
        let e = unity::euler_angles(q);
        for c in [e.x, e.y, e.z] {
            assert!((0.0..360.0).contains(&c), "{e:?}");
        }
        assert!((e.x - x.rem_euclid(360.0)).abs() < 1e-9 || (e.x - x.rem_euclid(360.0)).abs() > 359.999);
        assert!(unity::euler(e.x, e.y, e.z).rotation_eq(q, 1e-13));
    }
    // Gimbal lock (x = 90°): z becomes 0 and y carries y − z.
    let e = unity::euler_angles(unity::euler(90.0f64, 30.0, 20.0));
    assert!((e.x - 90.0).abs() < 1e-9 && e.z == 0.0 && (e.y - 10.0).abs() < 1e-9, "{e:?}");
}

#[test]
fn unity_helpers() {
    let a = unity::euler(10.0f64, 20.0, 30.0);
    let b = unity::euler(10.0f64, 80.0, 30.0);
    assert!((unity::angle(a, b) - a.angle_between(b).to_degrees()).abs() < 1e-12);
    assert!((unity::angle(DQuat::IDENTITY, unity::euler(0.0, 60.0, 0.0)) - 60.0).abs() < 1e-12);
    // Unity's rule: |dot| > 1 − 1e-6 counts as equal, so tiny angles are 0.
    let tiny = DQuat::from_rotation_x(1e-3_f64.to_radians());
    assert!(tiny.w > 1.0 - 1e-6);
    assert_eq!(unity::angle(DQuat::IDENTITY, tiny), 0.0);
    assert!(unity::angle(DQuat::IDENTITY, DQuat::from_rotation_x(0.5f64.to_radians())) > 0.49);

    assert!(unity::angle_axis(45.0, DVec3::new(0.0, 0.0, 3.0))
        .abs_diff_eq(DQuat::from_rotation_z(PI / 4.0), 1e-16));
    assert_eq!(unity::angle_axis(45.0, DVec3::ZERO), DQuat::IDENTITY);
    assert!(unity::angle_axis(45.0, DVec3::new(f64::NAN, 0.0, 1.0)).is_nan());

    // LookRotation: zero forward → identity; forward parallel to up → +Z onto forward.
    assert_eq!(unity::look_rotation(DVec3::ZERO, DVec3::Y), DQuat::IDENTITY);
    let q = unity::look_rotation(DVec3::new(0.0, 5.0, 0.0), DVec3::Y);
    assert!((q * DVec3::Z).abs_diff_eq(DVec3::Y, 1e-15));
    let q = unity::look_rotation(DVec3::new(1.0, 0.0, 1.0), DVec3::Y);
    assert!((q * DVec3::Z).abs_diff_eq(DVec3::new(FRAC_1_SQRT_2, 0.0, FRAC_1_SQRT_2), 1e-15));
    assert!((q * DVec3::Y).abs_diff_eq(DVec3::Y, 1e-15));

    let q = unity::from_to_rotation(DVec3::X, DVec3::new(0.0, 0.0, -2.0));
    assert!((q * DVec3::X).abs_diff_eq(-DVec3::Z, 1e-15));

    let to = unity::euler(0.0, 90.0, 0.0);
    let step = unity::rotate_towards(DQuat::IDENTITY, to, 30.0);
    assert!(step.abs_diff_eq(unity::euler(0.0, 30.0, 0.0), 1e-15));
    assert_eq!(unity::rotate_towards(DQuat::IDENTITY, to, 200.0), to);

    assert_eq!(unity::slerp(DQuat::IDENTITY, to, 1.5), unity::slerp(DQuat::IDENTITY, to, 1.0));
    assert_eq!(unity::slerp(DQuat::IDENTITY, to, -0.5), DQuat::IDENTITY);
    assert!(unity::slerp(DQuat::IDENTITY, to, 0.5).abs_diff_eq(unity::euler(0.0, 45.0, 0.0), 1e-15));
    assert!(
        unity::slerp_unclamped(DQuat::IDENTITY, to, 1.5).abs_diff_eq(unity::euler(0.0, 135.0, 0.0), 1e-15)
    );
    assert_eq!(unity::lerp(DQuat::IDENTITY, to, 3.0), unity::lerp(DQuat::IDENTITY, to, 1.0));
    let l = unity::lerp_unclamped(DQuat::IDENTITY, to, 2.0);
    let expected = (to * 2.0 - DQuat::IDENTITY).normalize();
    assert!(l.abs_diff_eq(expected, 1e-15));

    // == is Unity's dot rule: q ≠ −q; a 0.05° difference (dot ≈ 1 − 9.5e-8) is equal.
    assert!(unity::equals(a, a));
    assert!(!unity::equals(a, -a));
    assert!(unity::equals(a, a * DQuat::from_rotation_x(0.05f64.to_radians())));
    assert!(!unity::equals(a, a * DQuat::from_rotation_x(0.2f64.to_radians())));
}

// ---------------------------------------------------------------- Unreal

/// DESIGN.md's FRotator → FQuat formula, written out literally.
fn unreal_formula(pitch: f64, yaw: f64, roll: f64) -> DQuat {
    let h = |a: f64| (a % 360.0).to_radians() / 2.0;
    let (sp, cp) = h(pitch).sin_cos();
    let (sy, cy) = h(yaw).sin_cos();
    let (sr, cr) = h(roll).sin_cos();
    DQuat::from_xyzw(
        cr * sp * sy - sr * cp * cy,
        -cr * sp * cy - sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )
}

#[test]
fn unreal_rotator_to_quat_matches_the_formula() {
    let h = FRAC_1_SQRT_2;
    let known = [
        ((0.0, 90.0, 0.0), DQuat::from_xyzw(0.0, 0.0, h, h)),
        ((90.0, 0.0, 0.0), DQuat::from_xyzw(0.0, -h, 0.0, h)),
        ((0.0, 0.0, 90.0), DQuat::from_xyzw(-h, 0.0, 0.0, h)),
        ((0.0, 270.0, 0.0), DQuat::from_xyzw(0.0, 0.0, h, -h)),
    ];
    for ((p, y, r), expected) in known {
        let q = Rotator::new(p, y, r).to_quat();
        assert!(q.abs_diff_eq(expected, 1e-15), "({p}, {y}, {r}): {q:?}");
        assert!(unreal_formula(p, y, r).abs_diff_eq(expected, 1e-15));
    }
    let mut rng = Rng(5);
    for _ in 0..20_000 {
        let (p, y, r) = (rng.range(-800.0, 800.0), rng.range(-800.0, 800.0), rng.range(-800.0, 800.0));
        let q = Rotator::new(p, y, r).to_quat();
        // Same numbers, same sign (winding included) as Unreal's formula.
        assert!(q.abs_diff_eq(unreal_formula(p, y, r), 1e-14), "({p}, {y}, {r})");
        // And the meaning: roll about forward first, then pitch (nose up), then yaw.
        let e = DQuat::from_rotation_z(y.to_radians())
            * DQuat::from_rotation_y(-p.to_radians())
            * DQuat::from_rotation_x(-r.to_radians());
        assert!(q.rotation_eq(e, 1e-13));
    }
    // Winding is C fmod: −450 → −90 and 450 → 90 give the same numbers.
    assert!(Rotator::new(0.0, -450.0, 0.0)
        .to_quat()
        .abs_diff_eq(Rotator::new(0.0, -90.0, 0.0).to_quat(), 1e-15));
    assert!(Rotator::new(0.0, 450.0, 0.0)
        .to_quat()
        .abs_diff_eq(Rotator::new(0.0, 90.0, 0.0).to_quat(), 1e-15));
    // Directions: yaw 90° turns forward to right; pitch 90° turns forward up.
    let yaw = Rotator::new(0.0, 90.0, 0.0).to_quat();
    assert!(unreal::get_forward_vector(yaw).abs_diff_eq(DVec3::Y, 1e-15));
    assert!(unreal::get_right_vector(yaw).abs_diff_eq(-DVec3::X, 1e-15));
    assert!(unreal::get_up_vector(yaw).abs_diff_eq(DVec3::Z, 1e-15));
    let pitch = Rotator::new(90.0, 0.0, 0.0).to_quat();
    assert!(unreal::get_axis_x(pitch).abs_diff_eq(DVec3::Z, 1e-15));
    assert!(unreal::get_axis_y(pitch).abs_diff_eq(DVec3::Y, 1e-15));
    assert!(unreal::get_axis_z(pitch).abs_diff_eq(-DVec3::X, 1e-15));
}

#[test]
fn unreal_from_quat_round_trip_and_singularity() {
    let mut rng = Rng(6);
    for _ in 0..20_000 {
        let r = Rotator::new(rng.range(-89.0, 89.0), rng.range(-179.0, 179.0), rng.range(-179.0, 179.0));
        let back = Rotator::from_quat(r.to_quat());
        assert!(
            (back.pitch - r.pitch).abs() < 1e-10
                && (back.yaw - r.yaw).abs() < 1e-10
                && (back.roll - r.roll).abs() < 1e-10,
            "{r:?} → {back:?}"
        );
    }
    // Inside the singular zone (|Z·X − W·Y| > 0.4999995) pitch is pinned to ±90°.
    for (p, sign) in [(89.95f64, 1.0), (90.0, 1.0), (-89.95, -1.0), (-90.0, -1.0)] {
        let q = Rotator::new(p, 40.0, 25.0).to_quat();
        assert!((q.z * q.x - q.w * q.y).abs() > 0.4999995);
        let r = Rotator::from_quat(q);
        assert_eq!(r.pitch, 90.0 * sign);
        assert!((-180.0..=180.0).contains(&r.roll));
        // The pinned rotator keeps yaw exact and is off by about the pinned pitch difference.
        if p.abs() < 90.0 {
            assert!((r.yaw - 40.0).abs() < 1e-9, "{p}: {r:?}");
        }
        let err = r.to_quat().angle_between(q).to_degrees();
        println!("pitch {p}: pinned rotator off by {err:e} degrees");
        assert!(err <= 2.0 * (90.0 - p.abs()) + 1e-9, "{p}: {r:?} off by {err}°");
    }
    // Just outside the zone, the exact decomposition is used.
    let r = Rotator::from_quat(Rotator::new(89.8f64, 40.0, 25.0).to_quat());
    assert!(
        (r.pitch - 89.8).abs() < 1e-9 && (r.yaw - 40.0).abs() < 1e-7 && (r.roll - 25.0).abs() < 1e-7,
        "{r:?}"
    );
    // Euler() and MakeFromEuler use (roll, pitch, yaw).
    let v = DVec3::new(10.0, 20.0, 30.0);
    assert!(unreal::euler(unreal::make_from_euler(v)).abs_diff_eq(v, 1e-12));
    assert_eq!(Rotator::new(20.0, 30.0, 10.0).euler(), v);
}

#[test]
fn unity_to_unreal_and_back_is_the_same_rotation() {
    let mut rng = Rng(8);
    let to_ue = Frame::UNITY.to(Frame::UNREAL);
    for _ in 0..20_000 {
        let q = unity::euler(rng.range(-85.0, 85.0), rng.range(-180.0, 180.0), rng.range(-180.0, 180.0));
        let ue = to_ue.quat(q);
        let rot = Rotator::from_quat(ue);
        let back = to_ue.inverse().quat(rot.to_quat());
        assert!(back.rotation_eq(q, 1e-12));
        assert_eq!(to_ue.inverse().quat(ue), q);
    }
    // Unity yaw (about +Y up) is Unreal yaw (about +Z up) with the same sign and degrees: both
    // engines are left-handed and positive yaw turns forward towards right.
    let r = Rotator::from_quat(to_ue.quat(unity::euler(0.0f64, 30.0, 0.0)));
    assert!(r.pitch.abs() < 1e-12 && (r.yaw - 30.0).abs() < 1e-12 && r.roll.abs() < 1e-12, "{r:?}");
    // Unity pitch down (+x) is Unreal pitch down (negative pitch).
    let r = Rotator::from_quat(to_ue.quat(unity::euler(20.0f64, 0.0, 0.0)));
    assert!((r.pitch + 20.0).abs() < 1e-12, "{r:?}");
}

#[test]
fn unreal_helpers() {
    let q = Rotator::new(10.0, 20.0, 30.0).to_quat();
    let v = DVec3::new(1.0, -2.0, 0.5);
    assert!(unreal::unrotate_vector(q, unreal::rotate_vector(q, v)).abs_diff_eq(v, 1e-15));
    let f = unreal::find_between(DVec3::X, DVec3::new(0.0, 1.0, 1.0));
    assert!((f * DVec3::X).abs_diff_eq(DVec3::new(0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2), 1e-15));
    // AngularDistance equals Unreal's acos(2(a·b)² − 1) (away from 0 where acos is inaccurate).
    let b = Rotator::new(-40.0, 100.0, 5.0).to_quat();
    let d = q.dot(b);
    assert!((unreal::angular_distance(q, b) - (2.0 * d * d - 1.0).acos()).abs() < 1e-12);
    assert!(unreal::angular_distance(q, -q) == 0.0);
    assert!(unreal::equals(q, -q, 1e-4));
    assert!(unreal::equals(q, q * DQuat::from_rotation_x(1e-4), 1e-4));
    assert!(!unreal::equals(q, q * DQuat::from_rotation_x(1e-3), 1e-4));
    assert!(unreal::is_identity(DQuat::from_xyzw(1e-9, 0.0, 0.0, 1.0), 1e-8));
    assert!(!unreal::is_identity(DQuat::from_xyzw(1e-7, 0.0, 0.0, 1.0).normalize(), 1e-8));
    let (swing, twist) = unreal::to_swing_twist(q, DVec3::X);
    assert!((swing * twist).abs_diff_eq(q, 1e-15));
    assert!(twist.xyz().cross(DVec3::X).length() < 1e-15);
    let roll_only = Rotator::new(0.0, 0.0, 50.0).to_quat();
    assert!((unreal::get_twist_angle(roll_only, DVec3::X) + 50f64.to_radians()).abs() < 1e-15);
    assert_eq!(unreal::enforce_shortest_arc_with(-q, q), q);
    assert_eq!(unreal::enforce_shortest_arc_with(q, q), q);
}

// ---------------------------------------------------------------- Godot, Blender, three.js

#[test]
fn godot_euler_orders_and_looking_at() {
    let v = DVec3::new(0.3, -0.7, 1.1);
    let (qx, qy, qz) =
        (DQuat::from_rotation_x(v.x), DQuat::from_rotation_y(v.y), DQuat::from_rotation_z(v.z));
    let expected = [
        (EulerOrder::XYZ, qx * qy * qz),
        (EulerOrder::XZY, qx * qz * qy),
        (EulerOrder::YXZ, qy * qx * qz),
        (EulerOrder::YZX, qy * qz * qx),
        (EulerOrder::ZXY, qz * qx * qy),
        (EulerOrder::ZYX, qz * qy * qx),
    ];
    for (order, e) in expected {
        assert!(godot::from_euler(v, order).abs_diff_eq(e, 1e-15), "{order}");
        assert!(godot::to_euler(e, order).abs_diff_eq(v, 1e-14), "{order}");
        // three.js uses the same intrinsic reading.
        assert!(threejs::set_from_euler(v, order).abs_diff_eq(e, 1e-15), "{order}");
        assert!(threejs::euler_from_quaternion(e, order).abs_diff_eq(v, 1e-14));
    }
    assert_eq!(EulerOrder::default(), EulerOrder::YXZ);

    let target = DVec3::new(1.0, 0.0, -1.0);
    let q = godot::looking_at(target, DVec3::Y, false);
    assert!((q * -DVec3::Z).abs_diff_eq(target.normalize(), 1e-15));
    assert!((q * DVec3::Y).abs_diff_eq(DVec3::Y, 1e-15));
    let m = godot::looking_at(target, DVec3::Y, true);
    assert!((m * DVec3::Z).abs_diff_eq(target.normalize(), 1e-15));
    assert_eq!(
        godot::try_looking_at(DVec3::ZERO, DVec3::Y, false).unwrap_err(),
        Error::ZeroLength { what: "target vector", length: 0.0 }
    );
    assert_eq!(
        godot::try_looking_at(DVec3::X, DVec3::ZERO, false).unwrap_err(),
        Error::ZeroLength { what: "up vector", length: 0.0 }
    );
    assert_eq!(
        godot::try_looking_at(DVec3::new(0.0, -3.0, 0.0), DVec3::Y, false).unwrap_err().to_string(),
        "target vector and up vector are parallel; no unique rotation exists"
    );
    assert_eq!(godot::looking_at(DVec3::Y, DVec3::Y, true), DQuat::IDENTITY);
}

#[test]
fn blender_modes_apply_the_first_letter_first() {
    let v = DVec3::new(0.3, -0.7, 1.1);
    let (mx, my, mz) = (
        DQuat::from_rotation_x(v.x).to_mat3(),
        DQuat::from_rotation_y(v.y).to_mat3(),
        DQuat::from_rotation_z(v.z).to_mat3(),
    );
    let expected = [
        (EulerOrder::XYZ, mz * my * mx),
        (EulerOrder::XZY, my * mz * mx),
        (EulerOrder::YXZ, mz * mx * my),
        (EulerOrder::YZX, mx * mz * my),
        (EulerOrder::ZXY, my * mx * mz),
        (EulerOrder::ZYX, mx * my * mz),
    ];
    for (mode, m) in expected {
        let q = blender::from_euler(v, mode);
        assert!(q.to_mat3().abs_diff_eq(m, 1e-15), "{mode}");
        assert!(blender::to_euler(q, mode).abs_diff_eq(v, 1e-14), "{mode}");
    }
}

#[test]
fn threejs_closed_forms() {
    // three.js's documented setFromEuler for order XYZ (half-angle products).
    let (x, y, z) = (0.4f64, -1.2f64, 2.0f64);
    let (s1, c1) = (x / 2.0).sin_cos();
    let (s2, c2) = (y / 2.0).sin_cos();
    let (s3, c3) = (z / 2.0).sin_cos();
    let expected = DQuat::from_xyzw(
        s1 * c2 * c3 + c1 * s2 * s3,
        c1 * s2 * c3 - s1 * c2 * s3,
        c1 * c2 * s3 + s1 * s2 * c3,
        c1 * c2 * c3 - s1 * s2 * s3,
    );
    assert!(threejs::set_from_euler(DVec3::new(x, y, z), EulerOrder::XYZ).abs_diff_eq(expected, 1e-15));
    let q = DQuat::from_rotation_y(FRAC_PI_2);
    assert!(threejs::apply_quaternion(DVec3::Z, q).abs_diff_eq(DVec3::X, 1e-15));
    assert!(threejs::set_from_rotation_matrix(&q.to_mat3()).rotation_eq(q, 1e-15));
    assert!(threejs::slerp(DQuat::IDENTITY, q, 0.5).abs_diff_eq(DQuat::from_rotation_y(PI / 4.0), 1e-15));
    let u = threejs::set_from_unit_vectors(DVec3::Y, -DVec3::Y);
    assert!((u * DVec3::Y).abs_diff_eq(-DVec3::Y, 1e-15));
}

#[test]
fn source_qangle_and_unreal_rotator_describe_the_same_motions() {
    // Source's AngleMatrix: forward = (cp·cy, cp·sy, −sp), left = (sr·sp·cy − cr·sy, sr·sp·sy + cr·cy, sr·cp).
    let mut rng = Rng(11);
    for _ in 0..5000 {
        let (p, y, r) = (rng.range(-89.0, 89.0), rng.range(-179.0, 179.0), rng.range(-179.0, 179.0));
        let q = QAngle::new(p, y, r).to_quat();
        let (sp, cp) = p.to_radians().sin_cos();
        let (sy, cy) = y.to_radians().sin_cos();
        let (sr, cr) = r.to_radians().sin_cos();
        assert!((q * DVec3::X).abs_diff_eq(DVec3::new(cp * cy, cp * sy, -sp), 1e-15));
        assert!((q * DVec3::Y)
            .abs_diff_eq(DVec3::new(sr * sp * cy - cr * sy, sr * sp * sy + cr * cy, sr * cp), 1e-15));
        let back = QAngle::from_quat(q);
        assert!(
            (back.pitch - p).abs() < 1e-10 && (back.yaw - y).abs() < 1e-10 && (back.roll - r).abs() < 1e-10
        );
        // Unreal (left-handed, +Y right) and Source (right-handed, +Y left) are one mirror apart:
        // Unreal's nose-up pitch and right turn are Source's negative pitch and yaw; both
        // engines' positive roll lowers the right side.
        let ue = Rotator::new(p, y, r).to_quat();
        let a = QAngle::from_quat(Frame::UNREAL.to(Frame::SOURCE).quat(ue));
        assert!(
            (a.pitch + p).abs() < 1e-10 && (a.yaw + y).abs() < 1e-10 && (a.roll - r).abs() < 1e-10,
            "{a:?} vs ({p}, {y}, {r})"
        );
    }
}
