//! Single operations: putar against glam, nalgebra, cgmath and ultraviolet on the same random
//! inputs (4,096 of them per iteration, each input and result black-boxed), f32 and f64.
//! Criterion's time is per 4,096 operations; the report divides by 4,096.
//!
//! Group names are `single_<precision>/<operation>`; function names are the libraries. An
//! operation a peer does not have is absent from its group. Euler rows use each library's own
//! default order (putar and glam: intrinsic XYZ; nalgebra: roll-pitch-yaw; cgmath: its `Euler`;
//! ultraviolet: roll-pitch-yaw planes); the conversion cost does not depend on the order.

use criterion::measurement::WallTime;
use criterion::{Bencher, BenchmarkGroup, Criterion};
// `std::hint::black_box`, not criterion 0.5's `black_box`: without criterion's nightly-only
// `real_blackbox` feature that one is a `read_volatile` of the value, which reloads every result
// with one load per field: one for glam's `__m128`-backed `Quat`, four for the `[f32; 4]`-shaped
// quaternions of putar, nalgebra and cgmath (measured 0.2–0.4 ns of a 1.3–2.5 ns operation).
// The std one forces each input and result through memory the same way for every library.
use putar::{DMat3, DQuat, DVec3};
use putar_benches::Rng;
use std::hint::black_box;
use std::time::Duration;

const N: usize = 4096;

/// Measurement rounds per library: each group measures every library once per round, round
/// after round, so each library is sampled at three moments spread over the group's time. This
/// VM has machine-wide slow spells that last seconds (the same binary measured 11.4 and 16.8 ns
/// for one row in two runs minutes apart); one long measurement per library puts a whole library
/// inside or outside a spell. The report takes the fastest sample over the rounds.
const ROUNDS: usize = 3;

/// The routine criterion calls for one library: its own loop over its own inputs.
type Routine = Box<dyn FnMut(&mut Bencher<'_, WallTime>)>;

/// A benchmark group whose libraries are measured in interleaved rounds (see [`ROUNDS`]):
/// [`run`] registers a library, [`Rounds::finish`] measures them all.
struct Rounds<'a> {
    group: BenchmarkGroup<'a, WallTime>,
    routines: Vec<(String, Routine)>,
}

impl Rounds<'_> {
    /// Round r measures every library in registration order as function `<library>@<r>`.
    fn finish(mut self) {
        for round in 0..ROUNDS {
            for (lib, routine) in &mut self.routines {
                self.group.bench_function(format!("{lib}@{round}"), |b| routine(b));
            }
        }
        self.group.finish();
    }
}

/// Registers one library: an iteration runs the operation on all N inputs (each input and
/// result black-boxed with `std::hint::black_box`, so nothing is hoisted or vectorized across
/// elements); the report divides by N.
fn run<I: 'static, O>(g: &mut Rounds<'_>, lib: &str, inputs: Vec<I>, f: impl Fn(&I) -> O + 'static) {
    assert_eq!(inputs.len(), N);
    g.routines.push((
        lib.to_string(),
        Box::new(move |b: &mut Bencher<'_, WallTime>| {
            b.iter(|| {
                for x in &inputs {
                    black_box(f(black_box(x)));
                }
            })
        }),
    ));
}

/// The shared inputs, in f64; each library gets them converted to its types.
struct Data {
    q: Vec<DQuat>,
    r: Vec<DQuat>,
    v: Vec<DVec3>,
    u: Vec<DVec3>,
    w: Vec<DVec3>,
    t: Vec<f64>,
    ang: Vec<f64>,
    euler: Vec<[f64; 3]>,
    m: Vec<DMat3>,
    nonunit: Vec<DQuat>,
}

fn data() -> Data {
    let mut rng = Rng::new(0x5eed);
    let q: Vec<DQuat> = (0..N).map(|_| rng.unit_quat()).collect();
    let r = (0..N).map(|_| rng.unit_quat()).collect();
    let v = (0..N).map(|_| rng.vec(10.0)).collect();
    let u = (0..N).map(|_| rng.unit_vec()).collect();
    let w = (0..N).map(|_| rng.unit_vec()).collect();
    let t = (0..N).map(|_| rng.unit()).collect();
    let ang = (0..N).map(|_| rng.range(-3.0, 3.0)).collect();
    let euler = (0..N).map(|_| [rng.range(-3.0, 3.0), rng.range(-1.5, 1.5), rng.range(-3.0, 3.0)]).collect();
    let m = q.iter().map(|q| q.to_mat3()).collect();
    let nonunit = (0..N).map(|_| rng.unit_quat() * rng.range(0.5, 2.0)).collect();
    Data { q, r, v, u, w, t, ang, euler, m, nonunit }
}

/// A group with the short settings that keep `make bench` within its budget: per library and
/// round 0.1 s warm-up and 0.4 s of measurement (1.5 s per library in all, in three pieces).
fn group(c: &mut Criterion, name: String) -> Rounds<'_> {
    let mut g = c.benchmark_group(name);
    g.throughput(criterion::Throughput::Elements(N as u64));
    g.warm_up_time(Duration::from_millis(100)).measurement_time(Duration::from_millis(400)).sample_size(10);
    Rounds { group: g, routines: Vec::new() }
}

fn map<A: Copy, B>(a: &[A], f: impl Fn(A) -> B) -> Vec<B> {
    a.iter().map(|x| f(*x)).collect()
}
fn zip<A: Copy, B: Copy>(a: Vec<A>, b: Vec<B>) -> Vec<(A, B)> {
    a.into_iter().zip(b).collect()
}
fn zip3<A: Copy, B: Copy, C: Copy>(a: Vec<A>, b: Vec<B>, c: Vec<C>) -> Vec<(A, B, C)> {
    a.into_iter().zip(b).zip(c).map(|((a, b), c)| (a, b, c)).collect()
}

/// The benchmark body, expanded once per precision with that precision's type aliases and
/// conversion functions in scope.
macro_rules! body {
    ($prec:literal) => {
        pub fn bench(c: &mut Criterion) {
            use cgmath::{InnerSpace, Rotation, Rotation3};
            use ultraviolet::Slerp;
            let d = data();
            fn g<'a>(c: &'a mut Criterion, op: &str) -> Rounds<'a> {
                group(c, format!("single_{}/{}", $prec, op))
            }

            let mut gr = g(c, "product");
            run(&mut gr, "putar", zip(map(&d.q, pq), map(&d.r, pq)), |(a, b)| *a * *b);
            run(&mut gr, "glam", zip(map(&d.q, gq), map(&d.r, gq)), |(a, b)| *a * *b);
            run(&mut gr, "nalgebra", zip(map(&d.q, nq), map(&d.r, nq)), |(a, b)| *a * *b);
            run(&mut gr, "cgmath", zip(map(&d.q, cq), map(&d.r, cq)), |(a, b)| *a * *b);
            run(&mut gr, "ultraviolet", zip(map(&d.q, uq), map(&d.r, uq)), |(a, b)| *a * *b);
            gr.finish();

            let mut gr = g(c, "rotate_vector");
            run(&mut gr, "putar", zip(map(&d.q, pq), map(&d.v, pv)), |(q, v)| *q * *v);
            run(&mut gr, "glam", zip(map(&d.q, gq), map(&d.v, gv)), |(q, v)| *q * *v);
            run(&mut gr, "nalgebra", zip(map(&d.q, nq), map(&d.v, nv)), |(q, v)| *q * *v);
            run(&mut gr, "cgmath", zip(map(&d.q, cq), map(&d.v, cv)), |(q, v)| q.rotate_vector(*v));
            run(&mut gr, "ultraviolet", zip(map(&d.q, uq), map(&d.v, uv)), |(q, v)| *q * *v);
            gr.finish();

            // General (non-unit) inverse: q̄ / |q|². glam's `inverse` is the conjugate (unit
            // inputs only), so glam is timed with conjugate / length².
            let mut gr = g(c, "inverse");
            run(&mut gr, "putar", map(&d.nonunit, pq), |q| q.inverse());
            run(&mut gr, "glam", map(&d.nonunit, gq), |q| q.conjugate() / q.length_squared());
            run(&mut gr, "nalgebra", map(&d.nonunit, |q| nq(q).into_inner()), |q| q.try_inverse());
            run(&mut gr, "cgmath", map(&d.nonunit, cq), |q| q.invert());
            gr.finish();

            let mut gr = g(c, "normalize");
            run(&mut gr, "putar", map(&d.nonunit, pq), |q| q.normalize());
            run(&mut gr, "glam", map(&d.nonunit, gq), |q| q.normalize());
            run(&mut gr, "nalgebra", map(&d.nonunit, |q| nq(q).into_inner()), |q| q.normalize());
            run(&mut gr, "cgmath", map(&d.nonunit, cq), |q| q.normalize());
            run(&mut gr, "ultraviolet", map(&d.nonunit, uq), |q| q.normalized());
            gr.finish();

            let ts: Vec<S> = map(&d.t, |t| t as S);
            let mut gr = g(c, "slerp");
            run(&mut gr, "putar", zip3(map(&d.q, pq), map(&d.r, pq), ts.clone()), |(a, b, t)| {
                a.slerp(*b, *t)
            });
            run(&mut gr, "glam", zip3(map(&d.q, gq), map(&d.r, gq), ts.clone()), |(a, b, t)| a.slerp(*b, *t));
            run(&mut gr, "nalgebra", zip3(map(&d.q, nq), map(&d.r, nq), ts.clone()), |(a, b, t)| {
                a.slerp(b, *t)
            });
            run(&mut gr, "cgmath", zip3(map(&d.q, cq), map(&d.r, cq), ts.clone()), |(a, b, t)| {
                a.slerp(*b, *t)
            });
            run(&mut gr, "ultraviolet", zip3(map(&d.q, uq), map(&d.r, uq), ts.clone()), |(a, b, t)| {
                a.slerp(*b, *t)
            });
            gr.finish();

            // putar's trig-free fast slerp against its exact slerp, same inputs.
            let mut gr = g(c, "fast_slerp");
            run(&mut gr, "putar_exact", zip3(map(&d.q, pq), map(&d.r, pq), ts.clone()), |(a, b, t)| {
                a.slerp(*b, *t)
            });
            run(&mut gr, "putar_fast", zip3(map(&d.q, pq), map(&d.r, pq), ts.clone()), |(a, b, t)| {
                a.slerp_fast(*b, *t)
            });
            gr.finish();

            let mut gr = g(c, "nlerp");
            run(&mut gr, "putar", zip3(map(&d.q, pq), map(&d.r, pq), ts.clone()), |(a, b, t)| {
                a.nlerp(*b, *t)
            });
            run(&mut gr, "glam", zip3(map(&d.q, gq), map(&d.r, gq), ts.clone()), |(a, b, t)| a.lerp(*b, *t));
            run(&mut gr, "nalgebra", zip3(map(&d.q, nq), map(&d.r, nq), ts.clone()), |(a, b, t)| {
                a.nlerp(b, *t)
            });
            run(&mut gr, "cgmath", zip3(map(&d.q, cq), map(&d.r, cq), ts.clone()), |(a, b, t)| {
                a.nlerp(*b, *t)
            });
            gr.finish();

            let mut gr = g(c, "to_mat3");
            run(&mut gr, "putar", map(&d.q, pq), |q| q.to_mat3());
            run(&mut gr, "glam", map(&d.q, gq), |q| GM::from_quat(*q));
            run(&mut gr, "nalgebra", map(&d.q, nq), |q| q.to_rotation_matrix());
            run(&mut gr, "cgmath", map(&d.q, cq), |q| CM::from(*q));
            run(&mut gr, "ultraviolet", map(&d.q, uq), |q| q.into_matrix());
            gr.finish();

            let mut gr = g(c, "from_mat3");
            run(&mut gr, "putar", map(&d.m, pm), |m| putar::Quaternion::from_mat3(m));
            run(&mut gr, "glam", map(&d.m, |m| gm(&m)), |m| GQ::from_mat3(m));
            run(&mut gr, "nalgebra", map(&d.m, |m| nm(&m)), |m| {
                nalgebra::UnitQuaternion::from_rotation_matrix(m)
            });
            run(&mut gr, "cgmath", map(&d.m, |m| cm(&m)), |m| cgmath::Quaternion::from(*m));
            run(&mut gr, "ultraviolet", map(&d.m, |m| um(&m)), |m| m.into_rotor3());
            gr.finish();

            let e: Vec<[S; 3]> = map(&d.euler, |a| a.map(|x| x as S));
            let mut gr = g(c, "from_euler");
            run(&mut gr, "putar", e.clone(), |a| putar::Quaternion::from_euler(putar::EulerSeq::XYZ, *a));
            run(&mut gr, "glam", e.clone(), |a| GQ::from_euler(glam::EulerRot::XYZ, a[0], a[1], a[2]));
            run(&mut gr, "nalgebra", e.clone(), |a| {
                nalgebra::UnitQuaternion::from_euler_angles(a[0], a[1], a[2])
            });
            run(&mut gr, "cgmath", e.clone(), |a| {
                cgmath::Quaternion::from(cgmath::Euler::new(
                    cgmath::Rad(a[0]),
                    cgmath::Rad(a[1]),
                    cgmath::Rad(a[2]),
                ))
            });
            run(&mut gr, "ultraviolet", e.clone(), |a| UR::from_euler_angles(a[0], a[1], a[2]));
            gr.finish();

            let mut gr = g(c, "to_euler");
            run(&mut gr, "putar", map(&d.q, pq), |q| q.to_euler(putar::EulerSeq::XYZ));
            run(&mut gr, "glam", map(&d.q, gq), |q| q.to_euler(glam::EulerRot::XYZ));
            run(&mut gr, "nalgebra", map(&d.q, nq), |q| q.euler_angles());
            run(&mut gr, "cgmath", map(&d.q, cq), |q| cgmath::Euler::from(*q));
            gr.finish();

            let mut gr = g(c, "from_to");
            run(&mut gr, "putar", zip(map(&d.u, pv), map(&d.w, pv)), |(a, b)| {
                putar::Quaternion::from_to_rotation(*a, *b)
            });
            run(&mut gr, "glam", zip(map(&d.u, gv), map(&d.w, gv)), |(a, b)| GQ::from_rotation_arc(*a, *b));
            run(&mut gr, "nalgebra", zip(map(&d.u, nv), map(&d.w, nv)), |(a, b)| {
                nalgebra::UnitQuaternion::rotation_between(a, b)
            });
            run(&mut gr, "cgmath", zip(map(&d.u, cv), map(&d.w, cv)), |(a, b)| {
                cgmath::Quaternion::from_arc(*a, *b, None)
            });
            run(&mut gr, "ultraviolet", zip(map(&d.u, uv), map(&d.w, uv)), |(a, b)| {
                UR::from_rotation_between(*a, *b)
            });
            gr.finish();

            // The unit-vector contract (both inputs unit): glam's `from_rotation_arc` and
            // ultraviolet's `from_rotation_between` require it; putar's `from_unit_vectors`.
            let mut gr = g(c, "from_unit_vectors");
            run(&mut gr, "putar", zip(map(&d.u, pv), map(&d.w, pv)), |(a, b)| {
                putar::Quaternion::from_unit_vectors(*a, *b)
            });
            run(&mut gr, "glam", zip(map(&d.u, gv), map(&d.w, gv)), |(a, b)| GQ::from_rotation_arc(*a, *b));
            run(&mut gr, "ultraviolet", zip(map(&d.u, uv), map(&d.w, uv)), |(a, b)| {
                UR::from_rotation_between(*a, *b)
            });
            gr.finish();

            let angs: Vec<S> = map(&d.ang, |a| a as S);
            let mut gr = g(c, "from_axis_angle");
            run(&mut gr, "putar", zip(map(&d.u, pv), angs.clone()), |(a, t)| {
                putar::Quaternion::from_axis_angle(*a, *t)
            });
            run(&mut gr, "glam", zip(map(&d.u, gv), angs.clone()), |(a, t)| GQ::from_axis_angle(*a, *t));
            run(
                &mut gr,
                "nalgebra",
                zip(map(&d.u, |v| nalgebra::Unit::new_unchecked(nv(v))), angs.clone()),
                |(a, t)| nalgebra::UnitQuaternion::from_axis_angle(a, *t),
            );
            run(&mut gr, "cgmath", zip(map(&d.u, cv), angs.clone()), |(a, t)| {
                cgmath::Quaternion::from_axis_angle(*a, cgmath::Rad(*t))
            });
            run(
                &mut gr,
                "ultraviolet",
                zip(map(&d.u, |v| UB::from_normalized_axis(uv(v))), angs.clone()),
                |(a, t)| UR::from_angle_plane(*t, *a),
            );
            gr.finish();

            let mut gr = g(c, "to_axis_angle");
            run(&mut gr, "putar", map(&d.q, pq), |q| q.to_axis_angle());
            run(&mut gr, "glam", map(&d.q, gq), |q| q.to_axis_angle());
            run(&mut gr, "nalgebra", map(&d.q, nq), |q| q.axis_angle());
            run(&mut gr, "ultraviolet", map(&d.q, uq), |q| q.into_angle_plane());
            gr.finish();
        }
    };
}

mod f32s {
    use super::*;
    type S = f32;
    type GQ = glam::Quat;
    type GM = glam::Mat3;
    type CM = cgmath::Matrix3<f32>;
    type UR = ultraviolet::Rotor3;
    type UB = ultraviolet::Bivec3;
    use putar_benches::conv::{
        cg_m as cm, cg_q as cq, cg_v as cv, glam_m as gm, glam_q as gq, glam_v as gv, na_m as nm, na_q as nq,
        na_v as nv, uv_m as um, uv_r as uq, uv_v as uv,
    };
    fn pq(q: DQuat) -> putar::Quat {
        q.cast()
    }
    fn pv(v: DVec3) -> putar::Vec3 {
        v.cast()
    }
    fn pm(m: DMat3) -> putar::Mat3 {
        m.cast()
    }
    body!("f32");
}

mod f64s {
    use super::*;
    type S = f64;
    type GQ = glam::DQuat;
    type GM = glam::DMat3;
    type CM = cgmath::Matrix3<f64>;
    type UR = ultraviolet::DRotor3;
    type UB = ultraviolet::DBivec3;
    use putar_benches::conv::{
        cg_dm as cm, cg_dq as cq, cg_dv as cv, glam_dm as gm, glam_dq as gq, glam_dv as gv, na_dm as nm,
        na_dq as nq, na_dv as nv, uv_dm as um, uv_dr as uq, uv_dv as uv,
    };
    fn pq(q: DQuat) -> putar::DQuat {
        q
    }
    fn pv(v: DVec3) -> putar::DVec3 {
        v
    }
    fn pm(m: DMat3) -> putar::DMat3 {
        m
    }
    body!("f64");
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    f32s::bench(&mut c);
    f64s::bench(&mut c);
    c.final_summary();
}
