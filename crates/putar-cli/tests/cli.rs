//! `putar convert` end to end: every input form, `--as`, `--json`, stdin batches, and every
//! error path with its exact message and exit status 2. Expected numbers come from the library.

use assert_cmd::Command;
use predicates::prelude::*;
use putar::convention::{blender, godot, source::QAngle, unity, unreal::Rotator, EulerOrder};
use putar::{DMat3, DQuat, DVec3, EulerSeq, Frame};
use serde_json::Value;

fn putar() -> Command {
    Command::cargo_bin("putar").unwrap()
}

/// Runs `putar convert <args> --json` and parses the one JSON object it prints.
fn json(args: &[&str]) -> Value {
    let out = putar().arg("convert").args(args).arg("--json").output().unwrap();
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

fn quat_of(v: &Value) -> DQuat {
    let a: Vec<f64> = v["quat"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    DQuat::from_xyzw(a[0], a[1], a[2], a[3])
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// Asserts the command fails with exit status 2 and exactly this stderr line.
fn fails_with(args: &[&str], message: &str) {
    putar().arg("convert").args(args).assert().code(2).stdout("").stderr(format!("error: {message}\n"));
}

#[test]
fn help_has_examples() {
    putar()
        .arg("--help")
        .assert()
        .success()
        .stdout(predicate::str::contains("Example:\n  putar convert --unity-euler"));
    putar().args(["convert", "--help"]).assert().success().stdout(predicate::str::contains(
        "Examples:\n  putar convert --unity-euler 30,45,0 --to unreal --as rotator",
    ));
}

#[test]
fn every_input_form_gives_the_library_rotation() {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let cases: Vec<(Vec<&str>, DQuat)> = vec![
        (vec!["--quat", "0,0,2,2"], DQuat::from_xyzw(0.0, 0.0, h, h)),
        (vec!["--wxyz", "0.8,0,0.6,0"], DQuat::from_xyzw(0.0, 0.6, 0.0, 0.8)),
        (
            vec!["--euler", "30,45,60", "--seq", "ZXY", "--degrees"],
            DQuat::from_euler(EulerSeq::ZXY, [30f64.to_radians(), 45f64.to_radians(), 60f64.to_radians()]),
        ),
        (
            vec!["--euler", "0.1,-0.2,0.3", "--seq", "zxz"],
            DQuat::from_euler(EulerSeq::ZXZ_EXTRINSIC, [0.1, -0.2, 0.3]),
        ),
        (vec!["--unity-euler", "90,0,0"], unity::euler(90.0, 0.0, 0.0)),
        (vec!["--unreal-rotator", "-10,-20,30"], Rotator::new(-10.0, -20.0, 30.0).to_quat()),
        (vec!["--source-qangle", "10,-20,30"], QAngle::new(10.0, -20.0, 30.0).to_quat()),
        (vec!["--godot-euler", "0.1,0.2,0.3"], godot::from_euler(DVec3::new(0.1, 0.2, 0.3), EulerOrder::YXZ)),
        (
            vec!["--godot-euler", "0.1,0.2,0.3", "--order", "XZY"],
            godot::from_euler(DVec3::new(0.1, 0.2, 0.3), EulerOrder::XZY),
        ),
        (
            vec!["--blender-euler", "ZYX", "-0.1,0.2,0.3"],
            blender::from_euler(DVec3::new(-0.1, 0.2, 0.3), EulerOrder::ZYX),
        ),
        (vec!["--axis-angle", "0,0,3,90", "--degrees"], DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2)),
        (vec!["--axis-angle", "1,0,0,-0.5"], DQuat::from_rotation_x(-0.5)),
        (vec!["--rotvec", "0,0.5,0"], DQuat::from_rotation_y(0.5)),
        (vec!["--rotvec", "0,0,45", "--degrees"], DQuat::from_rotation_z(std::f64::consts::FRAC_PI_4)),
        (vec!["--matrix", "0,-1,0,1,0,0,0,0,1"], DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2)),
        (
            vec!["--matrix", "0,-2,0,2,0,0,0,0,2", "--nearest"],
            DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2),
        ),
    ];
    for (args, expected) in cases {
        let v = json(&args);
        let q = quat_of(&v);
        assert!(q.rotation_eq(expected, 1e-12), "{args:?}: {q:?} vs {expected:?}");
        assert!(q.w >= 0.0, "output is canonical");
    }
}

#[test]
fn frame_conversion_matches_the_library() {
    let v = json(&["--unity-euler", "30,45,0", "--to", "unreal"]);
    assert_eq!(v["frame"], "unreal");
    let expected = Frame::UNITY.to(Frame::UNREAL).quat(unity::euler(30.0, 45.0, 0.0));
    assert!(quat_of(&v).rotation_eq(expected, 1e-12));
    let r = nums(&v["unreal_rotator"]);
    assert!((r[0] + 30.0).abs() < 1e-9 && (r[1] - 45.0).abs() < 1e-9 && r[2].abs() < 1e-9, "{r:?}");
    // glTF → Blender: (x, y, z, w) → (x, −z, y, w).
    let v = json(&["--quat", "0,0.6,0,0.8", "--from", "gltf", "--to", "blender", "--as", "quat"]);
    let got = nums(&v["quat"]);
    assert!(DQuat::from_xyzw(got[0], got[1], got[2], got[3])
        .abs_diff_eq(DQuat::from_xyzw(0.0, 0.0, 0.6, 0.8), 1e-15));
    assert!(v.get("wxyz").is_none(), "--as prints one representation");
    // Matrix output is P R Pᵀ.
    let v = json(&["--quat", "0.1,0.2,0.3,0.9", "--from", "blender", "--to", "unity", "--as", "matrix"]);
    let rows: Vec<Vec<f64>> = v["matrix"].as_array().unwrap().iter().map(nums).collect();
    let c = Frame::BLENDER.to(Frame::UNITY);
    let m = c.mat3(&DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9).normalize().to_mat3());
    let got = DMat3::from_rows([
        [rows[0][0], rows[0][1], rows[0][2]],
        [rows[1][0], rows[1][1], rows[1][2]],
        [rows[2][0], rows[2][1], rows[2][2]],
    ]);
    assert!(got.abs_diff_eq(m, 1e-15));
}

#[test]
fn every_output_form() {
    let q = Rotator::new(10.0, 20.0, 30.0).to_quat();
    let base = ["--unreal-rotator", "10,20,30"];
    let one = |form: &str, extra: &[&str]| -> Value {
        let mut a: Vec<&str> = base.to_vec();
        a.extend_from_slice(&["--as", form]);
        a.extend_from_slice(extra);
        json(&a)
    };
    // (serde_json's default float parsing may be off by one ulp, hence the tolerances.)
    let w = nums(&one("wxyz", &[])["wxyz"]);
    assert!(DQuat::from_wxyz(w[0], w[1], w[2], w[3]).abs_diff_eq(q.canonical(), 1e-15));
    let aa = nums(&one("axis-angle", &[])["axis_angle"]);
    let (axis, angle) = q.to_axis_angle();
    assert!(DVec3::new(aa[0], aa[1], aa[2]).abs_diff_eq(axis, 1e-15) && (aa[3] - angle).abs() < 1e-15);
    let rv_json = one("rotvec", &["--degrees"]);
    assert_eq!(rv_json["degrees"], true);
    assert_eq!(one("rotvec", &[])["degrees"], false);
    let rv = nums(&rv_json["rotvec"]);
    assert!(DVec3::new(rv[0], rv[1], rv[2])
        .abs_diff_eq(q.to_rotation_vector() * 180.0 / std::f64::consts::PI, 1e-12));
    let e = one("euler", &["--out-seq", "ZYX"]);
    let (angles, lock) = q.to_euler(EulerSeq::ZYX);
    let got = nums(&e["euler"]["angles"]);
    assert!((0..3).all(|i| (got[i] - angles[i]).abs() < 1e-15), "{got:?} vs {angles:?}");
    assert_eq!(e["euler"]["seq"], "ZYX");
    assert_eq!(e["euler"]["gimbal_lock"], lock);
    let r = nums(&one("rotator", &[])["unreal_rotator"]);
    assert!((r[0] - 10.0).abs() < 1e-12 && (r[1] - 20.0).abs() < 1e-12 && (r[2] - 30.0).abs() < 1e-12);
    // Engine Euler outputs need their engine as the output frame.
    let u = json(&["--unreal-rotator", "10,20,30", "--to", "unity", "--as", "unity-euler"]);
    let expected = unity::euler_angles(Frame::UNREAL.to(Frame::UNITY).quat(q));
    assert!(DVec3::new(nums(&u["unity_euler"])[0], nums(&u["unity_euler"])[1], nums(&u["unity_euler"])[2])
        .abs_diff_eq(expected, 1e-9));
    let g = json(&["--quat", "0.1,0.2,0.3,0.9", "--from", "godot", "--as", "godot-euler", "--order", "ZXY"]);
    let ge = godot::to_euler(DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9).normalize(), EulerOrder::ZXY);
    assert!(DVec3::new(
        nums(&g["godot_euler"]["angles"])[0],
        nums(&g["godot_euler"]["angles"])[1],
        nums(&g["godot_euler"]["angles"])[2]
    )
    .abs_diff_eq(ge, 1e-15));
    assert_eq!(g["godot_euler"]["order"], "ZXY");
    let b =
        json(&["--quat", "0.1,0.2,0.3,0.9", "--from", "gltf", "--to", "blender", "--as", "blender-euler"]);
    assert_eq!(b["blender_euler"]["order"], "XYZ");
    let t = json(&["--quat", "0.1,0.2,0.3,0.9", "--from", "threejs", "--as", "threejs-euler"]);
    assert_eq!(t["threejs_euler"]["order"], "XYZ");
}

#[test]
fn text_output_lists_every_representation() {
    putar()
        .args(["convert", "--unity-euler", "90,0,0"])
        .assert()
        .success()
        .stdout(
            "frame: unity (left-handed, up +Y, forward +Z, right +X)\n\
             quat (x, y, z, w): 0.707107, 0.000000, 0.000000, 0.707107\n\
             wxyz (w, x, y, z): 0.707107, 0.707107, 0.000000, 0.000000\n\
             matrix (row by row):\n  1.000000, 0.000000, 0.000000\n  0.000000, 0.000000, -1.000000\n  0.000000, 1.000000, 0.000000\n\
             axis-angle (x, y, z, angle radians): 1.000000, 0.000000, 0.000000, 1.570796\n\
             rotvec (radians): 1.570796, 0.000000, 0.000000\n\
             euler XYZ (intrinsic, radians): 1.570796, 0.000000, 0.000000\n\
             unity euler (x, y, z degrees): 90.000000, 0.000000, 0.000000\n",
        );
    putar()
        .args(["convert", "--quat", "0,0,0,1", "--as", "matrix", "--precision", "1"])
        .assert()
        .success()
        .stdout("1.0, 0.0, 0.0\n0.0, 1.0, 0.0\n0.0, 0.0, 1.0\n");
}

#[test]
fn stdin_batch_lines_csv_and_json_lines() {
    // One quaternion per line, a CSV header, comments and blank lines.
    let input = "x,y,z,w\n0,0,0,1\n\n# a comment\n0 0.6 0 0.8\n0,0,0.6,0.8\n";
    let out = putar()
        .args(["convert", "--stdin", "--from", "gltf", "--to", "unity", "--as", "quat", "--precision", "3"])
        .write_stdin(input)
        .assert()
        .success();
    out.stdout("0.000,0.000,0.000,1.000\n0.000,-0.600,0.000,0.800\n0.000,0.000,-0.600,0.800\n");
    // `-` works like --stdin; --json gives one object per line.
    let out = putar()
        .args(["convert", "-", "--stdin-as", "unity-euler", "--to", "unreal", "--json", "--as", "rotator"])
        .write_stdin("0,30,0\n-20,0,0\n")
        .output()
        .unwrap();
    assert!(out.status.success());
    let lines: Vec<Value> =
        String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), 2);
    let r0 = nums(&lines[0]["unreal_rotator"]);
    let r1 = nums(&lines[1]["unreal_rotator"]);
    assert!(r0[0].abs() < 1e-12 && (r0[1] - 30.0).abs() < 1e-12, "{r0:?}");
    assert!((r1[0] - 20.0).abs() < 1e-12 && r1[1].abs() < 1e-12, "{r1:?}");
    // Euler lines use --seq; full output blocks are separated by blank lines.
    let out = putar()
        .args(["convert", "--stdin", "--stdin-as", "euler", "--seq", "xyz", "--degrees"])
        .write_stdin("90,0,0\n0,90,0\n")
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.matches("frame: none").count(), 2);
    assert!(text.contains("\n\nframe: none"));
}

#[test]
fn bad_input_names_the_argument() {
    fails_with(&["--quat", "0,0,x,1"], "--quat: \"x\" is not a number");
    fails_with(&["--quat", "0,0,1"], "--quat expects 4 numbers (x,y,z,w), got 3");
    fails_with(&["--wxyz", "1,0,0,0,0"], "--wxyz expects 4 numbers (w,x,y,z), got 5");
    fails_with(&["--quat", "0,0,inf,1"], "--quat: \"inf\" is not a finite number");
    fails_with(
        &["--quat", "0,0,0,0"],
        "--quat: the quaternion is zero; a rotation needs a non-zero quaternion",
    );
    fails_with(
        &["--euler", "1,2,3"],
        "--euler needs --seq (for example --seq ZXY for intrinsic or --seq zxy for extrinsic)",
    );
    fails_with(
        &["--euler", "1,2,3", "--seq", "XXZ"],
        "--seq: \"XXZ\" repeats axis X in adjacent positions 1 and 2; consecutive rotations must be about different axes",
    );
    fails_with(
        &["--euler", "1,2,3", "--seq", "XyZ"],
        "--seq: \"XyZ\" mixes upper case (intrinsic) and lower case (extrinsic) letters; use all upper or all lower case",
    );
    fails_with(&["--unity-euler", "1,2"], "--unity-euler expects 3 numbers (x,y,z degrees), got 2");
    fails_with(&["--unreal-rotator", "a,b,c"], "--unreal-rotator: \"a\" is not a number");
    fails_with(
        &["--blender-euler", "XYX", "1,2,3"],
        "--blender-euler: \"XYX\" is not one of XYZ, XZY, YXZ, YZX, ZXY, ZYX",
    );
    fails_with(
        &["--godot-euler", "1,2,3", "--order", "abc"],
        "--order: \"abc\" is not one of XYZ, XZY, YXZ, YZX, ZXY, ZYX",
    );
    fails_with(
        &["--axis-angle", "0,0,0,1"],
        "--axis-angle: the axis is zero; a rotation axis must be non-zero",
    );
    fails_with(&["--rotvec", "1,2,3,4"], "--rotvec expects 3 numbers (x,y,z), got 4");
    fails_with(&["--matrix", "1,0,0,0,1,0,0,0"], "--matrix expects 9 numbers (9 entries row by row), got 8");
    fails_with(
        &["--matrix", "1,0,0,0,1,0,0,0,1.2"],
        "--matrix is not a rotation matrix: it is 4.400e-1 away from orthonormal (max |MᵀM − I|, tolerance 1e-3); pass --nearest to use the nearest rotation",
    );
    fails_with(
        &["--matrix", "1,0,0,0,1,0,0,0,-1"],
        "--matrix is not a rotation matrix: determinant -1 is not positive (a reflection or singular matrix)",
    );
    fails_with(
        &["--matrix", "1,0,0,0,1,0,0,0,-1", "--nearest"],
        "--matrix is not a rotation matrix: determinant -1 is not positive (a reflection or singular matrix)",
    );
    fails_with(
        &["--quat", "0,0,0,1", "--from", "cryengine"],
        "--from: unknown engine \"cryengine\"; expected one of unity, unreal, godot, blender, gltf, maya, 3dsmax, source, bevy, threejs",
    );
    fails_with(
        &["--quat", "0,0,0,1", "--from", "unity", "--to", "x"],
        "--to: unknown engine \"x\"; expected one of unity, unreal, godot, blender, gltf, maya, 3dsmax, source, bevy, threejs",
    );
    fails_with(
        &["--quat", "0,0,0,1", "--to", "unreal"],
        "--to unreal needs --from <engine>: a --quat input has no frame of its own",
    );
    fails_with(
        &["--unity-euler", "0,0,0", "--from", "godot"],
        "--unity-euler is in unity's frame; it conflicts with --from godot",
    );
    fails_with(
        &["--quat", "0,0,0,1", "--from", "unity", "--as", "rotator"],
        "--as rotator gives unreal's angles; the output frame is unity (use --to unreal)",
    );
    fails_with(
        &[],
        "convert needs a rotation: one of --quat, --wxyz, --euler, --unity-euler, --unreal-rotator, --source-qangle, --godot-euler, --blender-euler, --axis-angle, --rotvec, --matrix, or --stdin",
    );
    fails_with(
        &["--quat", "0,0,0,1", "extra"],
        "unexpected argument \"extra\"; use - (or --stdin) to read rotations from stdin",
    );
}

#[test]
fn bad_stdin_lines_name_the_line() {
    putar()
        .args(["convert", "--stdin", "--as", "quat"])
        .write_stdin("0,0,0,1\n0,0,1\n")
        .assert()
        .code(2)
        .stdout("0.000000,0.000000,0.000000,1.000000\n")
        .stderr("error: stdin line 2 expects 4 numbers (x,y,z,w), got 3\n");
    putar()
        .args(["convert", "-", "--stdin-as", "matrix"])
        .write_stdin("1,0,0,0,1,0,0,0,2\n")
        .assert()
        .code(2)
        .stderr("error: stdin line 1 is not a rotation matrix: it is 3.000e0 away from orthonormal (max |MᵀM − I|, tolerance 1e-3); pass --nearest to use the nearest rotation\n");
    putar()
        .args(["convert", "--stdin", "--stdin-as", "unity-euler", "--from", "unreal"])
        .write_stdin("1,2,3\n")
        .assert()
        .code(2)
        .stderr("error: --stdin-as unity-euler is in unity's frame; it conflicts with --from unreal\n");
}

#[test]
fn usage_errors_exit_2() {
    putar().args(["convert", "--quat", "0,0,0,1", "--wxyz", "1,0,0,0"]).assert().code(2).stderr(
        predicate::str::contains(
            "error: the argument '--quat <X,Y,Z,W>' cannot be used with '--wxyz <W,X,Y,Z>'",
        ),
    );
    putar()
        .args(["convert", "--quat", "0,0,0,1", "--as", "banana"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("invalid value 'banana' for '--as <FORM>'"));
    putar().args(["convert", "--quat", "0,0,0,1", "--stdin"]).assert().code(2);
}
