//! Writes docs/accuracy.md: error of f32 results against an f64 reference, per operation and
//! library, on 1,000,000 random inputs and on adversarial sets.
//!
//! `cargo run --release -p putar-benches --bin accuracy [output] [random-count]` (`make accuracy`).
//!
//! Inputs are drawn in f64, rounded to f32 for the library under test, and the reference is
//! computed in f64 from the *rounded* inputs, so only the operation's own error is measured.
//! Metrics: rotations (quaternion results) by the angle of q_ref⁻¹ q (radians, q and −q equal);
//! vectors and quaternion values by |x − x_ref| / |x_ref|; matrices by the largest entry error.
//! Operations without a unique answer are checked by their defining property: from-to by the
//! angle between q·from and to; to-axis-angle and to-Euler by rebuilding the rotation in f64
//! from the f32 output (with the library's own f64 constructor, so each library is judged in
//! its own convention) and comparing with the input.

use putar::{DMat3, DQuat, DVec3, EulerSeq};
use putar_benches::conv::*;
use putar_benches::Rng;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Errors up to this (≈ 4 f32 ulp at 1) are rounding-level.
const ROUNDING: f64 = 5e-7;

const LIBS: [&str; 6] = ["putar", "putar fast slerp", "glam", "nalgebra", "cgmath", "ultraviolet"];

/// Max and 99.9th percentile of a set of errors; NaN counts as infinite (a failure).
#[derive(Clone, Copy, Debug)]
struct Stats {
    max: f64,
    p999: f64,
    failures: usize,
}

fn stats(mut e: Vec<f64>) -> Stats {
    let failures = e.iter().filter(|x| !x.is_finite()).count();
    for x in e.iter_mut() {
        if x.is_nan() {
            *x = f64::INFINITY;
        }
    }
    e.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let n = e.len();
    let idx = ((n as f64) * 0.999).ceil() as usize;
    Stats { max: e[n - 1], p999: e[idx.clamp(1, n) - 1], failures }
}

/// Angle between two rotations (radians); the result is normalized first.
fn qerr(q: DQuat, reference: DQuat) -> f64 {
    if !q.is_finite() {
        return f64::INFINITY;
    }
    (reference.conjugate() * q.normalize()).angle()
}

fn verr(v: DVec3, reference: DVec3) -> f64 {
    let d = (v - reference).length();
    let n = reference.length();
    if n == 0.0 {
        d
    } else {
        d / n
    }
}

fn q4err(q: DQuat, reference: DQuat) -> f64 {
    (q - reference).length() / reference.length()
}

fn merr(m: &DMat3, reference: &DMat3) -> f64 {
    let mut e: f64 = 0.0;
    for c in 0..3 {
        for r in 0..3 {
            e = e.max((m.get(r, c) - reference.get(r, c)).abs());
        }
    }
    e
}

fn r32(q: DQuat) -> DQuat {
    q.cast::<f32>().cast()
}
fn v32(v: DVec3) -> DVec3 {
    v.cast::<f32>().cast()
}
fn f32r(x: f64) -> f64 {
    x as f32 as f64
}

fn from_glam(q: glam::Quat) -> DQuat {
    DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64)
}
fn from_na(q: nalgebra::UnitQuaternion<f32>) -> DQuat {
    DQuat::from_xyzw(q.i as f64, q.j as f64, q.k as f64, q.w as f64)
}
fn from_na_q(q: nalgebra::Quaternion<f32>) -> DQuat {
    DQuat::from_xyzw(q.i as f64, q.j as f64, q.k as f64, q.w as f64)
}
fn from_cg(q: cgmath::Quaternion<f32>) -> DQuat {
    DQuat::from_xyzw(q.v.x as f64, q.v.y as f64, q.v.z as f64, q.s as f64)
}
fn dv(x: f32, y: f32, z: f32) -> DVec3 {
    DVec3::new(x as f64, y as f64, z as f64)
}
fn from_cg_m(m: cgmath::Matrix3<f32>) -> DMat3 {
    DMat3::from_cols(dv(m.x.x, m.x.y, m.x.z), dv(m.y.x, m.y.y, m.y.z), dv(m.z.x, m.z.y, m.z.z))
}

/// One table row: an operation on one input set, with each library's statistics.
struct Row {
    op: String,
    set: &'static str,
    metric: &'static str,
    libs: Vec<(&'static str, Option<Stats>)>,
}

/// Collects per-library errors over the inputs.
fn measure<I>(inputs: &[I], f: &dyn Fn(&str, &I) -> Option<f64>) -> Vec<(&'static str, Option<Stats>)> {
    LIBS.iter()
        .map(|&lib| {
            if lib == "putar fast slerp" && inputs.first().and_then(|x| f(lib, x)).is_none() {
                return (lib, None);
            }
            let e: Vec<f64> = inputs.iter().filter_map(|x| f(lib, x)).collect();
            (lib, if e.is_empty() { None } else { Some(stats(e)) })
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = args.get(1).map(PathBuf::from).unwrap_or_else(|| root.join("docs/accuracy.md"));
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1_000_000);
    let mut rng = Rng::new(0xacc);
    let mut rows: Vec<Row> = Vec::new();

    // ---------------- input sets ----------------
    let qa: Vec<DQuat> = (0..n).map(|_| r32(rng.unit_quat())).collect();
    let qb: Vec<DQuat> = (0..n).map(|_| r32(rng.unit_quat())).collect();
    let vs: Vec<DVec3> = (0..n).map(|_| v32(rng.vec(10.0))).collect();
    let ts: Vec<f64> = (0..n).map(|_| f32r(rng.unit())).collect();
    let m = 20_000;
    // Tiny angles and 180° turns.
    let tiny: Vec<DQuat> = (0..m)
        .map(|i| r32(DQuat::from_axis_angle(rng.unit_vec(), 1e-8 * (1.0 + (i % 100) as f64))))
        .collect();
    let half_turns: Vec<DQuat> = (0..m).map(|_| r32(DQuat::pure(rng.unit_vec()))).collect();
    let near_half: Vec<DQuat> = (0..m)
        .map(|i| {
            r32(DQuat::from_axis_angle(rng.unit_vec(), std::f64::consts::PI - 1e-6 * (1 + i % 1000) as f64))
        })
        .collect();
    let close_pairs: Vec<(DQuat, DQuat)> = (0..m)
        .map(|i| {
            let a = rng.unit_quat();
            let b = a * DQuat::from_axis_angle(rng.unit_vec(), 1e-7 * (1 + i % 1000) as f64);
            let b = if i % 2 == 0 { -b } else { b };
            (r32(a), r32(b))
        })
        .collect();

    // ---------------- product ----------------
    let prod = |lib: &str, &(a, b): &(DQuat, DQuat)| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let reference = a * b;
        let r = match lib {
            "putar" => (a.cast::<f32>() * b.cast::<f32>()).cast(),
            "glam" => from_glam(glam_q(a) * glam_q(b)),
            "nalgebra" => from_na(na_q(a) * na_q(b)),
            "cgmath" => from_cg(cg_q(a) * cg_q(b)),
            _ => from_uv_r(uv_r(a) * uv_r(b)),
        };
        Some(qerr(r, reference))
    };
    let pairs: Vec<(DQuat, DQuat)> = qa.iter().copied().zip(qb.iter().copied()).collect();
    rows.push(Row {
        op: "product".into(),
        set: "random",
        metric: "angle (rad)",
        libs: measure(&pairs, &prod),
    });
    let adv: Vec<(DQuat, DQuat)> = tiny
        .iter()
        .zip(half_turns.iter())
        .map(|(a, b)| (*a, *b))
        .chain(close_pairs.iter().copied())
        .collect();
    rows.push(Row {
        op: "product".into(),
        set: "tiny angles × 180°, near-inverse pairs",
        metric: "angle (rad)",
        libs: measure(&adv, &prod),
    });

    // ---------------- rotate vector ----------------
    let rot = |lib: &str, &(q, v): &(DQuat, DVec3)| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let reference = q * v;
        let r = match lib {
            "putar" => (q.cast::<f32>() * v.cast::<f32>()).cast(),
            "glam" => {
                let x = glam_q(q) * glam_v(v);
                dv(x.x, x.y, x.z)
            }
            "nalgebra" => {
                let x = na_q(q) * na_v(v);
                dv(x.x, x.y, x.z)
            }
            "cgmath" => {
                use cgmath::Rotation;
                let x = cg_q(q).rotate_vector(cg_v(v));
                dv(x.x, x.y, x.z)
            }
            _ => {
                let x = uv_r(q) * uv_v(v);
                dv(x.x, x.y, x.z)
            }
        };
        Some(verr(r, reference))
    };
    let qv: Vec<(DQuat, DVec3)> = qa.iter().copied().zip(vs.iter().copied()).collect();
    rows.push(Row {
        op: "rotate vector".into(),
        set: "random",
        metric: "relative",
        libs: measure(&qv, &rot),
    });
    let adv: Vec<(DQuat, DVec3)> = tiny
        .iter()
        .chain(half_turns.iter())
        .chain(near_half.iter())
        .map(|q| (*q, v32(rng.vec(1.0) * 1e20_f64.powf(rng.range(-1.0, 1.0)))))
        .collect();
    rows.push(Row {
        op: "rotate vector".into(),
        set: "tiny/180°/near-180° rotations, ‖v‖ 1e-20…1e20",
        metric: "relative",
        libs: measure(&adv, &rot),
    });

    // ---------------- inverse (non-unit) ----------------
    let inv = |lib: &str, q: &DQuat| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let reference = q.inverse();
        let r = match lib {
            "putar" => q.cast::<f32>().inverse().cast(),
            "glam" => {
                let g = glam_q(*q);
                from_glam(g.conjugate() / g.length_squared())
            }
            "nalgebra" => from_na_q(na_q(*q).into_inner().try_inverse()?),
            "cgmath" => {
                use cgmath::InnerSpace;
                let c = cg_q(*q);
                from_cg(c.conjugate() / c.magnitude2())
            }
            _ => return None,
        };
        Some(q4err(r, reference))
    };
    let nonunit: Vec<DQuat> = qa.iter().map(|q| r32(*q * rng.range(0.1, 10.0))).collect();
    rows.push(Row {
        op: "inverse".into(),
        set: "random, ‖q‖ 0.1…10",
        metric: "relative",
        libs: measure(&nonunit, &inv),
    });
    let extreme: Vec<DQuat> =
        (0..m).map(|_| r32(rng.unit_quat() * 1e15_f64.powf(rng.range(-1.0, 1.0)))).collect();
    rows.push(Row {
        op: "inverse".into(),
        set: "‖q‖ 1e-15…1e15",
        metric: "relative",
        libs: measure(&extreme, &inv),
    });

    // ---------------- normalize ----------------
    let nrm = |lib: &str, q: &DQuat| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let reference = q.normalize();
        let r = match lib {
            "putar" => q.cast::<f32>().normalize().cast(),
            "glam" => from_glam(glam_q(*q).normalize()),
            "nalgebra" => from_na_q(na_q(*q).into_inner().normalize()),
            "cgmath" => {
                use cgmath::InnerSpace;
                from_cg(cg_q(*q).normalize())
            }
            _ => from_uv_r(uv_r(*q).normalized()),
        };
        Some(q4err(r, reference))
    };
    rows.push(Row {
        op: "normalize".into(),
        set: "random, ‖q‖ 0.1…10",
        metric: "relative",
        libs: measure(&nonunit, &nrm),
    });
    rows.push(Row {
        op: "normalize".into(),
        set: "‖q‖ 1e-15…1e15",
        metric: "relative",
        libs: measure(&extreme, &nrm),
    });

    // ---------------- slerp / nlerp ----------------
    let slerp = |lib: &str, &(a, b, t): &(DQuat, DQuat, f64)| -> Option<f64> {
        let reference = a.slerp(b, t);
        let tf = t as f32;
        let r = match lib {
            "putar" => a.cast::<f32>().slerp(b.cast::<f32>(), tf).cast(),
            "putar fast slerp" => a.cast::<f32>().slerp_fast(b.cast::<f32>(), tf).cast(),
            "glam" => from_glam(glam_q(a).slerp(glam_q(b), tf)),
            "nalgebra" => match na_q(a).try_slerp(&na_q(b), tf, 1e-6) {
                Some(q) => from_na(q),
                None => DQuat::NAN,
            },
            "cgmath" => from_cg(cg_q(a).slerp(cg_q(b), tf)),
            _ => {
                use ultraviolet::Slerp;
                from_uv_r(uv_r(a).slerp(uv_r(b), tf))
            }
        };
        Some(qerr(r, reference))
    };
    let trip: Vec<(DQuat, DQuat, f64)> = (0..n).map(|i| (qa[i], qb[i], ts[i])).collect();
    rows.push(Row { op: "slerp".into(), set: "random", metric: "angle (rad)", libs: measure(&trip, &slerp) });
    let adv: Vec<(DQuat, DQuat, f64)> = close_pairs.iter().map(|&(a, b)| (a, b, f32r(rng.unit()))).collect();
    rows.push(Row {
        op: "slerp".into(),
        set: "pairs 1e-7…1e-4 rad apart, both signs",
        metric: "angle (rad)",
        libs: measure(&adv, &slerp),
    });
    let nlerp = |lib: &str, &(a, b, t): &(DQuat, DQuat, f64)| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let tf = t as f32;
        // nalgebra's nlerp does not take the shortest path: its reference is the unflipped nlerp.
        let reference = if lib == "nalgebra" { a.lerp(b, t).normalize() } else { a.nlerp(b, t) };
        let r = match lib {
            "putar" => a.cast::<f32>().nlerp(b.cast::<f32>(), tf).cast(),
            "glam" => from_glam(glam_q(a).lerp(glam_q(b), tf)),
            "nalgebra" => from_na(na_q(a).nlerp(&na_q(b), tf)),
            "cgmath" => from_cg(cg_q(a).nlerp(cg_q(b), tf)),
            _ => return None,
        };
        Some(qerr(r, reference))
    };
    rows.push(Row { op: "nlerp".into(), set: "random", metric: "angle (rad)", libs: measure(&trip, &nlerp) });

    // ---------------- matrices ----------------
    let to_m = |lib: &str, q: &DQuat| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let reference = q.to_mat3();
        let r = match lib {
            "putar" => q.cast::<f32>().to_mat3().cast(),
            "glam" => {
                let g = glam::Mat3::from_quat(glam_q(*q));
                DMat3::from_cols(
                    dv(g.x_axis.x, g.x_axis.y, g.x_axis.z),
                    dv(g.y_axis.x, g.y_axis.y, g.y_axis.z),
                    dv(g.z_axis.x, g.z_axis.y, g.z_axis.z),
                )
            }
            "nalgebra" => {
                let r = na_q(*q).to_rotation_matrix();
                let mm = r.matrix();
                DMat3::from_cols(
                    dv(mm[(0, 0)], mm[(1, 0)], mm[(2, 0)]),
                    dv(mm[(0, 1)], mm[(1, 1)], mm[(2, 1)]),
                    dv(mm[(0, 2)], mm[(1, 2)], mm[(2, 2)]),
                )
            }
            "cgmath" => from_cg_m(cgmath::Matrix3::from(cg_q(*q))),
            _ => {
                let u = uv_r(*q).into_matrix();
                let c = u.cols;
                DMat3::from_cols(
                    dv(c[0].x, c[0].y, c[0].z),
                    dv(c[1].x, c[1].y, c[1].z),
                    dv(c[2].x, c[2].y, c[2].z),
                )
            }
        };
        Some(merr(&r, &reference))
    };
    rows.push(Row {
        op: "to 3×3 matrix".into(),
        set: "random",
        metric: "max entry",
        libs: measure(&qa, &to_m),
    });
    let from_m = |lib: &str, mm: &DMat3| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        // The f32-rounded matrices are a little off orthonormal, so each library's formula
        // lands on a slightly different rotation; the nearest rotation (polar factor) is the
        // one reference that favours no library's case choice.
        let reference = DQuat::from_mat3_nearest(mm).ok()?;
        let r = match lib {
            "putar" => putar::Quat::from_mat3(&mm.cast()).cast(),
            "glam" => from_glam(glam::Quat::from_mat3(&glam_m(mm))),
            "nalgebra" => from_na(nalgebra::UnitQuaternion::from_rotation_matrix(&na_m(mm))),
            "cgmath" => from_cg(cgmath::Quaternion::from(cg_m(mm))),
            _ => from_uv_r(uv_m(mm).into_rotor3()),
        };
        Some(qerr(r, reference))
    };
    // Matrices are rounded to f32 entrywise; the reference uses the same rounded entries.
    let mats: Vec<DMat3> = qa.iter().map(|q| q.to_mat3().cast::<f32>().cast()).collect();
    rows.push(Row {
        op: "from 3×3 matrix".into(),
        set: "random",
        metric: "angle (rad)",
        libs: measure(&mats, &from_m),
    });
    let adv: Vec<DMat3> =
        half_turns.iter().chain(near_half.iter()).map(|q| q.to_mat3().cast::<f32>().cast()).collect();
    rows.push(Row {
        op: "from 3×3 matrix".into(),
        set: "180° and near-180° (trace ≈ −1)",
        metric: "angle (rad)",
        libs: measure(&adv, &from_m),
    });

    // ---------------- Euler ----------------
    // Each library in its own default order; reference: the library's own f64 constructor.
    let from_e = |lib: &str, a: &[f64; 3]| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let f = a.map(|x| x as f32);
        let (r, reference) = match lib {
            "putar" => {
                (putar::Quat::from_euler(EulerSeq::XYZ, f).cast(), DQuat::from_euler(EulerSeq::XYZ, *a))
            }
            "glam" => (
                from_glam(glam::Quat::from_euler(glam::EulerRot::XYZ, f[0], f[1], f[2])),
                DQuat::from_euler(EulerSeq::XYZ, *a), // glam's XYZ is intrinsic XYZ, as putar's
            ),
            "nalgebra" => {
                let d = nalgebra::UnitQuaternion::from_euler_angles(a[0], a[1], a[2]);
                (
                    from_na(nalgebra::UnitQuaternion::from_euler_angles(f[0], f[1], f[2])),
                    DQuat::from_xyzw(d.i, d.j, d.k, d.w),
                )
            }
            "cgmath" => {
                let d = cgmath::Quaternion::from(cgmath::Euler::new(
                    cgmath::Rad(a[0]),
                    cgmath::Rad(a[1]),
                    cgmath::Rad(a[2]),
                ));
                (
                    from_cg(cgmath::Quaternion::from(cgmath::Euler::new(
                        cgmath::Rad(f[0]),
                        cgmath::Rad(f[1]),
                        cgmath::Rad(f[2]),
                    ))),
                    DQuat::from_xyzw(d.v.x, d.v.y, d.v.z, d.s),
                )
            }
            _ => {
                let d = ultraviolet::DRotor3::from_euler_angles(a[0], a[1], a[2]).into_quaternion_array();
                (from_uv_r(ultraviolet::Rotor3::from_euler_angles(f[0], f[1], f[2])), DQuat::from_array(d))
            }
        };
        Some(qerr(r, reference))
    };
    let eul: Vec<[f64; 3]> = (0..n)
        .map(|_| [f32r(rng.range(-3.1, 3.1)), f32r(rng.range(-1.55, 1.55)), f32r(rng.range(-3.1, 3.1))])
        .collect();
    rows.push(Row {
        op: "from Euler".into(),
        set: "random",
        metric: "angle (rad)",
        libs: measure(&eul, &from_e),
    });

    let to_e = |lib: &str, q: &DQuat| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let rebuilt = match lib {
            "putar" => {
                let (a, _) = q.cast::<f32>().to_euler(EulerSeq::XYZ);
                DQuat::from_euler(EulerSeq::XYZ, a.map(|x| x as f64))
            }
            "glam" => {
                let (a, b, c) = glam_q(*q).to_euler(glam::EulerRot::XYZ);
                DQuat::from_euler(EulerSeq::XYZ, [a as f64, b as f64, c as f64])
            }
            "nalgebra" => {
                let (a, b, c) = na_q(*q).euler_angles();
                let d = nalgebra::UnitQuaternion::from_euler_angles(a as f64, b as f64, c as f64);
                DQuat::from_xyzw(d.i, d.j, d.k, d.w)
            }
            "cgmath" => {
                let e = cgmath::Euler::from(cg_q(*q));
                let d = cgmath::Quaternion::from(cgmath::Euler::new(
                    cgmath::Rad(e.x.0 as f64),
                    cgmath::Rad(e.y.0 as f64),
                    cgmath::Rad(e.z.0 as f64),
                ));
                DQuat::from_xyzw(d.v.x, d.v.y, d.v.z, d.s)
            }
            _ => return None,
        };
        Some(qerr(rebuilt, *q))
    };
    rows.push(Row { op: "to Euler".into(), set: "random", metric: "angle (rad)", libs: measure(&qa, &to_e) });
    // Gimbal lock: middle angle ±90° (Tait–Bryan), exactly and within 1e-7…1e-3, in each
    // library's own convention (built with its own f64 constructor, then rounded to f32).
    let lock_angles: Vec<[f64; 3]> = (0..m)
        .map(|i| {
            let off = [0.0, 1e-7, 1e-5, 1e-3][i % 4] * if i % 8 < 4 { 1.0 } else { -1.0 };
            let s = if i % 3 == 0 { -1.0 } else { 1.0 };
            [rng.range(-3.0, 3.0), s * (std::f64::consts::FRAC_PI_2 - off), rng.range(-3.0, 3.0)]
        })
        .collect();
    let to_e_lock = |lib: &str, a: &[f64; 3]| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let q = match lib {
            "putar" | "glam" => DQuat::from_euler(EulerSeq::XYZ, *a),
            "nalgebra" => {
                let d = nalgebra::UnitQuaternion::from_euler_angles(a[0], a[1], a[2]);
                DQuat::from_xyzw(d.i, d.j, d.k, d.w)
            }
            "cgmath" => {
                let d = cgmath::Quaternion::from(cgmath::Euler::new(
                    cgmath::Rad(a[0]),
                    cgmath::Rad(a[1]),
                    cgmath::Rad(a[2]),
                ));
                DQuat::from_xyzw(d.v.x, d.v.y, d.v.z, d.s)
            }
            _ => return None,
        };
        to_e(lib, &r32(q))
    };
    rows.push(Row {
        op: "to Euler".into(),
        set: "gimbal lock: middle angle ±90°, 0…1e-3 off",
        metric: "angle (rad)",
        libs: measure(&lock_angles, &to_e_lock),
    });

    // ---------------- from-to ----------------
    let from_to = |lib: &str, &(a, b): &(DVec3, DVec3)| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let r = match lib {
            "putar" => putar::Quat::from_to_rotation(a.cast(), b.cast()).cast(),
            "glam" => from_glam(glam::Quat::from_rotation_arc(glam_v(a), glam_v(b))),
            "nalgebra" => match nalgebra::UnitQuaternion::rotation_between(&na_v(a), &na_v(b)) {
                Some(q) => from_na(q),
                None => DQuat::NAN,
            },
            "cgmath" => from_cg(cgmath::Quaternion::from_arc(cg_v(a), cg_v(b), None)),
            _ => from_uv_r(ultraviolet::Rotor3::from_rotation_between(uv_v(a), uv_v(b))),
        };
        if !r.is_finite() {
            return Some(f64::INFINITY);
        }
        let mapped = r.normalize() * a.normalize();
        Some(mapped.angle_between(b.normalize()))
    };
    // Unit inputs (glam and ultraviolet require them).
    let ft: Vec<(DVec3, DVec3)> = (0..n).map(|_| (v32(rng.unit_vec()), v32(rng.unit_vec()))).collect();
    rows.push(Row {
        op: "from-to rotation".into(),
        set: "random unit vectors",
        metric: "angle of q·a to b (rad)",
        libs: measure(&ft, &from_to),
    });
    let adv: Vec<(DVec3, DVec3)> = (0..m)
        .map(|i| {
            let a = rng.unit_vec();
            let p = a.any_orthonormal();
            let eps = 1e-7 * (1 + i % 100) as f64;
            let b = -(a * eps.cos() + p * eps.sin());
            (v32(a), v32(b))
        })
        .collect();
    rows.push(Row {
        op: "from-to rotation".into(),
        set: "near-antiparallel (1e-7…1e-5 rad)",
        metric: "angle of q·a to b (rad)",
        libs: measure(&adv, &from_to),
    });

    // ---------------- from unit vectors (the unit-vector contract) ----------------
    // putar's `from_unit_vectors` against the peers whose from-to requires unit input.
    let from_unit = |lib: &str, pair: &(DVec3, DVec3)| -> Option<f64> {
        match lib {
            "putar" => {
                let (a, b) = *pair;
                let r: DQuat = putar::Quat::from_unit_vectors(a.cast(), b.cast()).cast();
                if !r.is_finite() {
                    return Some(f64::INFINITY);
                }
                Some((r.normalize() * a.normalize()).angle_between(b.normalize()))
            }
            "glam" | "ultraviolet" => from_to(lib, pair),
            _ => None,
        }
    };
    rows.push(Row {
        op: "from unit vectors".into(),
        set: "random unit vectors",
        metric: "angle of q·a to b (rad)",
        libs: measure(&ft, &from_unit),
    });
    rows.push(Row {
        op: "from unit vectors".into(),
        set: "near-antiparallel (1e-7…1e-5 rad)",
        metric: "angle of q·a to b (rad)",
        libs: measure(&adv, &from_unit),
    });

    // ---------------- axis-angle ----------------
    let from_aa = |lib: &str, &(ax, an): &(DVec3, f64)| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let reference = DQuat::from_axis_angle(ax, an);
        let af = an as f32;
        let r = match lib {
            "putar" => putar::Quat::from_axis_angle(ax.cast(), af).cast(),
            "glam" => from_glam(glam::Quat::from_axis_angle(glam_v(ax), af)),
            "nalgebra" => from_na(nalgebra::UnitQuaternion::from_axis_angle(
                &nalgebra::Unit::new_unchecked(na_v(ax)),
                af,
            )),
            "cgmath" => {
                use cgmath::Rotation3;
                from_cg(cgmath::Quaternion::from_axis_angle(cg_v(ax), cgmath::Rad(af)))
            }
            _ => {
                // ultraviolet rotates by `angle` in the plane dual to the axis.
                from_uv_r(ultraviolet::Rotor3::from_angle_plane(
                    af,
                    ultraviolet::Bivec3::from_normalized_axis(uv_v(ax)),
                ))
            }
        };
        Some(qerr(r, reference))
    };
    // Axes rounded to f32 (unit within 1e-7); the reference uses the same rounded axis.
    let aa: Vec<(DVec3, f64)> = (0..n)
        .map(|_| {
            let a = v32(rng.unit_vec());
            (a, f32r(rng.range(-3.1, 3.1)))
        })
        .collect();
    rows.push(Row {
        op: "from axis-angle".into(),
        set: "random",
        metric: "angle (rad)",
        libs: measure(&aa, &from_aa),
    });
    let to_aa = |lib: &str, q: &DQuat| -> Option<f64> {
        if lib == "putar fast slerp" {
            return None;
        }
        let rebuilt = match lib {
            "putar" => {
                let (a, t) = q.cast::<f32>().to_axis_angle();
                DQuat::from_axis_angle(a.cast::<f64>().normalize(), t as f64)
            }
            "glam" => {
                let (a, t) = glam_q(*q).to_axis_angle();
                DQuat::from_axis_angle(dv(a.x, a.y, a.z).normalize(), t as f64)
            }
            "nalgebra" => match na_q(*q).axis_angle() {
                Some((a, t)) => DQuat::from_axis_angle(dv(a.x, a.y, a.z).normalize(), t as f64),
                None => DQuat::IDENTITY,
            },
            "ultraviolet" => {
                let (t, p) = uv_r(*q).into_angle_plane();
                DQuat::from_array(
                    ultraviolet::DRotor3::from_angle_plane(
                        t as f64,
                        ultraviolet::DBivec3::new(p.xy as f64, p.xz as f64, p.yz as f64).normalized(),
                    )
                    .into_quaternion_array(),
                )
            }
            _ => return None,
        };
        Some(qerr(rebuilt, *q))
    };
    rows.push(Row {
        op: "to axis-angle".into(),
        set: "random",
        metric: "angle (rad)",
        libs: measure(&qa, &to_aa),
    });
    let adv: Vec<DQuat> = tiny.iter().chain(near_half.iter()).copied().collect();
    rows.push(Row {
        op: "to axis-angle".into(),
        set: "tiny (1e-8…1e-6 rad) and near-180°",
        metric: "angle (rad)",
        libs: measure(&adv, &to_aa),
    });

    // ---------------- write ----------------
    let mut md = String::new();
    let _ = writeln!(md, "# Accuracy: putar against glam, nalgebra, cgmath and ultraviolet (f32)\n");
    let _ = writeln!(
        md,
        "Generated by `make accuracy` (`cargo run --release -p putar-benches --bin accuracy`); do not edit by hand.\n"
    );
    let _ = writeln!(
        md,
        "Every f32 result is compared with an f64 reference computed from the same (f32-rounded) inputs, \
         over {n} random inputs per row marked *random* and {m}–{} adversarial inputs otherwise. \
         Rotations are compared by angle (radians; q and −q are the same rotation), vectors and \
         quaternion values by relative error, matrices by the largest entry error. From-to is judged by \
         how far q·a lands from b; to-axis-angle and to-Euler by rebuilding the rotation from the f32 \
         output in f64 with the library's own constructor. Each library's Euler functions are measured \
         in its own default order (putar and glam: intrinsic XYZ; nalgebra: roll–pitch–yaw; cgmath: \
         `Euler`; ultraviolet: roll–pitch–yaw planes), with the library's own f64 version as reference. \
         nalgebra's `nlerp` does not flip to the shortest path, so its reference is the unflipped \
         nlerp. \"—\" means the library has no such operation; \"fail\" counts non-finite results \
         (or `None`).\n",
        3 * m
    );
    let _ = writeln!(
        md,
        "Each cell: max / 99.9th percentile. \"putar fast slerp\" is `Quaternion::slerp_fast` (trig-free, \
         documented bound 7.3e-7 rad in f32), shown on the slerp rows only; putar's most-accurate comparisons \
         below use exact putar.\n"
    );
    let _ = writeln!(md, "| operation | inputs | metric | {} |", LIBS.join(" | "));
    let _ = writeln!(md, "|---|---|---|{}", "---|".repeat(LIBS.len()));
    let mut notes: Vec<String> = Vec::new();
    let mut ties: Vec<String> = Vec::new();
    for r in &rows {
        let mut line = format!("| {} | {} | {} |", r.op, r.set, r.metric);
        for (_, s) in &r.libs {
            match s {
                Some(s) => {
                    let fail = if s.failures > 0 { format!(" ({} fail)", s.failures) } else { String::new() };
                    let _ = write!(line, " {:.1e} / {:.1e}{fail} |", s.max, s.p999);
                }
                None => line.push_str(" — |"),
            }
        }
        let _ = writeln!(md, "{line}");
        let putar = r.libs[0].1.expect("putar has every operation");
        let mut better: Vec<String> = Vec::new();
        let mut significant = false;
        for (lib, s) in &r.libs[2..] {
            if let Some(s) = s {
                if s.max < putar.max {
                    better.push(format!("{lib} max {:.2e}", s.max));
                    significant |= putar.max > ROUNDING && s.max * 1.25 < putar.max;
                } else if s.p999 < putar.p999 {
                    better.push(format!("{lib} 99.9th percentile {:.2e}", s.p999));
                    significant |= putar.p999 > ROUNDING && s.p999 * 1.25 < putar.p999;
                }
            }
        }
        if !better.is_empty() {
            let note = format!(
                "- **{}, {}**: putar (max {:.2e}, 99.9% {:.2e}) is not the most accurate: {}.",
                r.op,
                r.set,
                putar.max,
                putar.p999,
                better.join("; ")
            );
            if significant {
                notes.push(note);
            } else {
                ties.push(note);
            }
        }
    }
    let _ = writeln!(md, "\n## Rows where putar is not the most accurate\n");
    let _ =
        writeln!(md, "Clearly behind (putar's error above {ROUNDING:.0e} and more than 1.25× a peer's):\n");
    if notes.is_empty() {
        let _ = writeln!(md, "None in this run.");
    }
    for n in &notes {
        let _ = writeln!(md, "{n}");
    }
    let _ = writeln!(
        md,
        "\nBehind at the rounding level only (every error within a few f32 ulp; a different but equally \
         valid rounding order, e.g. a division instead of a multiplication by a reciprocal):\n"
    );
    if ties.is_empty() {
        let _ = writeln!(md, "None in this run.");
    }
    for n in &ties {
        let _ = writeln!(md, "{n}");
    }
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).expect("create docs dir");
    }
    std::fs::write(&out, md).expect("write accuracy report");
    println!("wrote {} ({} rows)", out.display(), rows.len());
}
