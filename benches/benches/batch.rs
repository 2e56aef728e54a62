//! Batch kernels on 1,024 elements (in cache) and 16,777,216 elements (far beyond cache):
//! putar's `batch` functions (best backend of this CPU, and the scalar path for reference)
//! against plain loops over each peer's own types, and ultraviolet's wide types (`Rotor3x8`,
//! `Vec3x8`, structure-of-arrays by construction).
//!
//! Groups are `batch_<n>/<kernel>` (f32) and `batch_f64_1024/<kernel>` (f64, in cache only).
//! putar is built with its `rayon` feature, so the 16M slices are split across rayon's threads
//! (the peers' loops run on one). Each 16M group also times two copies of half the bytes the
//! kernel reads plus writes (so copy and kernel move the same traffic): `copy`, a
//! `copy_from_slice` on one thread, and `copy_<N>threads`, the same split into N equal pieces
//! on rayon's N threads. The report judges the bandwidth target against the copy on as many
//! threads as putar used and shows both.

use criterion::measurement::WallTime;
use criterion::{black_box, BenchmarkGroup, Criterion, Throughput};
use putar::batch::{self, Batch};
use putar::{Mat3, Quat, Vec3};
use putar_benches::{conv, Rng};
use std::time::Duration;
use ultraviolet::{f32x8, f64x4, Bivec3x8, DBivec3x4, DRotor3x4, DVec3x4, Rotor3x8, Slerp, Vec3x8};

const T: f32 = 0.3;

struct Inputs {
    q: Vec<Quat>,
    r: Vec<Quat>,
    v: Vec<Vec3>,
}

fn inputs(n: usize) -> Inputs {
    let mut rng = Rng::new(0xba7c4 + n as u64);
    let q = (0..n).map(|_| rng.unit_quat().cast()).collect();
    let r = (0..n).map(|_| rng.unit_quat().cast()).collect();
    let v = (0..n).map(|_| rng.vec(10.0).cast()).collect();
    Inputs { q, r, v }
}

fn group<'a>(c: &'a mut Criterion, name: String, n: usize) -> BenchmarkGroup<'a, WallTime> {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(n as u64));
    // One of ROUNDS rounds.
    if n > 1 << 20 {
        g.warm_up_time(Duration::from_millis(100))
            .measurement_time(Duration::from_millis(500))
            .sample_size(10);
    } else {
        g.warm_up_time(Duration::from_millis(100))
            .measurement_time(Duration::from_millis(300))
            .sample_size(10);
    }
    g
}

/// Rounds: all the 1,024-element groups (f32, then f64) are measured, then all of them again,
/// and likewise the 16M groups, so each library's loop (and each copy reference) is sampled
/// at three moments minutes apart. This VM has machine-wide slow spells lasting seconds (a
/// memset of the same 72 KB slows from 0.84 to 1.2 ns per element with them; the memory
/// bandwidth a 16M copy gets varies as much), and one measurement per library can put a whole
/// library inside one. The report takes the fastest sample over the rounds.
const ROUNDS: usize = 3;

thread_local! {
    /// The round being measured (the `@<round>` of every function id).
    static ROUND: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// A function id in the current round: `<name>@<round>` (the report merges the rounds).
fn rid(name: impl std::fmt::Display) -> String {
    format!("{name}@{}", ROUND.with(|r| r.get()))
}

fn pd(q: &Quat) -> putar::DQuat {
    q.cast()
}
fn vd(v: &Vec3) -> putar::DVec3 {
    v.cast()
}

/// ultraviolet wide rotors from 8 quaternions at a time.
fn uv_wide_rotors(q: &[Quat]) -> Vec<Rotor3x8> {
    q.chunks_exact(8)
        .map(|c| {
            let r: Vec<ultraviolet::Rotor3> = c.iter().map(|q| conv::uv_r(pd(q))).collect();
            let lane = |f: &dyn Fn(&ultraviolet::Rotor3) -> f32| {
                f32x8::from([f(&r[0]), f(&r[1]), f(&r[2]), f(&r[3]), f(&r[4]), f(&r[5]), f(&r[6]), f(&r[7])])
            };
            Rotor3x8::new(
                lane(&|r| r.s),
                Bivec3x8::new(lane(&|r| r.bv.xy), lane(&|r| r.bv.xz), lane(&|r| r.bv.yz)),
            )
        })
        .collect()
}

fn uv_wide_vecs(v: &[Vec3]) -> Vec<Vec3x8> {
    v.chunks_exact(8)
        .map(|c| {
            let a: [ultraviolet::Vec3; 8] = core::array::from_fn(|i| conv::uv_v(vd(&c[i])));
            Vec3x8::from(a)
        })
        .collect()
}

/// Times a copy of `bytes` bytes (the reference for the large arrays), twice: `copy` on one
/// thread (`copy_from_slice`), and `copy_<N>threads` split into N equal pieces copied in
/// parallel on rayon's pool, the pool putar's `rayon` feature splits its kernels across.
fn copy_ref(g: &mut BenchmarkGroup<'_, WallTime>, bytes: usize) {
    use rayon::prelude::*;
    let src = vec![1u8; bytes];
    let mut dst = vec![0u8; bytes];
    // Touch every page of the destination before timing (as the kernels' outputs are).
    dst.fill(2);
    g.bench_function(rid("copy"), |b| {
        b.iter(|| {
            dst.copy_from_slice(black_box(&src));
            black_box(&mut dst);
        })
    });
    let threads = rayon::current_num_threads();
    let piece = bytes.div_ceil(threads).next_multiple_of(64);
    g.bench_function(rid(format!("copy_{threads}threads")), |b| {
        b.iter(|| {
            dst.par_chunks_mut(piece)
                .zip(black_box(&src).par_chunks(piece))
                .for_each(|(d, s)| d.copy_from_slice(s));
            black_box(&mut dst);
        })
    });
}

/// Runs a loop-over-elements benchmark: `f(i)` writes element i's output.
macro_rules! bench_loop {
    ($g:expr, $name:expr, $out:expr, |$o:ident, $i:ident| $body:expr) => {{
        let out = &mut $out;
        $g.bench_function(rid($name), |b| {
            b.iter(|| {
                for ($i, $o) in out.iter_mut().enumerate() {
                    *$o = $body;
                }
                black_box(&mut *out);
            })
        });
    }};
}

fn bench_size(c: &mut Criterion, n: usize, label: &str) {
    let d = inputs(n);
    let big = n > 1 << 20;
    let best = Batch::best();
    let scalar = Batch::scalar();
    println!(
        "putar batch backend: {}, rayon threads: {}",
        best.backend().name(),
        rayon::current_num_threads()
    );

    // --- one rotation × many vectors -------------------------------------------------------
    let mut g = group(c, format!("batch_{label}/rotate_one"), n);
    let q0 = d.q[0];
    {
        let mut out = vec![Vec3::ZERO; n];
        g.bench_function(rid("putar"), |b| {
            b.iter(|| best.rotate_vectors_into(black_box(q0), &d.v, &mut out).unwrap())
        });
        if !big {
            g.bench_function(rid("putar_scalar"), |b| {
                b.iter(|| scalar.rotate_vectors_into(black_box(q0), &d.v, &mut out).unwrap())
            });
        }
    }
    {
        let v: Vec<glam::Vec3> = d.v.iter().map(|v| conv::glam_v(vd(v))).collect();
        let q = black_box(conv::glam_q(pd(&q0)));
        let mut out = vec![glam::Vec3::ZERO; n];
        bench_loop!(g, "glam", out, |o, i| q * v[i]);
    }
    {
        let v: Vec<nalgebra::Vector3<f32>> = d.v.iter().map(|v| conv::na_v(vd(v))).collect();
        let q = black_box(conv::na_q(pd(&q0)));
        let mut out = vec![nalgebra::Vector3::zeros(); n];
        bench_loop!(g, "nalgebra", out, |o, i| q * v[i]);
    }
    {
        use cgmath::Rotation;
        let v: Vec<cgmath::Vector3<f32>> = d.v.iter().map(|v| conv::cg_v(vd(v))).collect();
        let q = black_box(conv::cg_q(pd(&q0)));
        let mut out = vec![cgmath::Vector3::new(0.0, 0.0, 0.0); n];
        bench_loop!(g, "cgmath", out, |o, i| q.rotate_vector(v[i]));
    }
    {
        let v: Vec<ultraviolet::Vec3> = d.v.iter().map(|v| conv::uv_v(vd(v))).collect();
        let q = black_box(conv::uv_r(pd(&q0)));
        let mut out = vec![ultraviolet::Vec3::zero(); n];
        bench_loop!(g, "ultraviolet", out, |o, i| q * v[i]);
    }
    {
        let v = uv_wide_vecs(&d.v);
        let q = black_box(uv_wide_rotors(&[q0; 8])[0]);
        let mut out = vec![Vec3x8::zero(); n / 8];
        bench_loop!(g, "ultraviolet_x8", out, |o, i| q * v[i]);
    }
    if big {
        copy_ref(&mut g, n * 12);
    }
    g.finish();

    // --- many rotations × many vectors -----------------------------------------------------
    let mut g = group(c, format!("batch_{label}/rotate_each"), n);
    {
        let mut out = vec![Vec3::ZERO; n];
        g.bench_function(rid("putar"), |b| b.iter(|| best.rotate_each(&d.q, &d.v, &mut out).unwrap()));
        if !big {
            g.bench_function(rid("putar_scalar"), |b| {
                b.iter(|| scalar.rotate_each(&d.q, &d.v, &mut out).unwrap())
            });
        }
    }
    {
        let q: Vec<glam::Quat> = d.q.iter().map(|q| conv::glam_q(pd(q))).collect();
        let v: Vec<glam::Vec3> = d.v.iter().map(|v| conv::glam_v(vd(v))).collect();
        let mut out = vec![glam::Vec3::ZERO; n];
        bench_loop!(g, "glam", out, |o, i| q[i] * v[i]);
    }
    {
        let q: Vec<nalgebra::UnitQuaternion<f32>> = d.q.iter().map(|q| conv::na_q(pd(q))).collect();
        let v: Vec<nalgebra::Vector3<f32>> = d.v.iter().map(|v| conv::na_v(vd(v))).collect();
        let mut out = vec![nalgebra::Vector3::zeros(); n];
        bench_loop!(g, "nalgebra", out, |o, i| q[i] * v[i]);
    }
    {
        use cgmath::Rotation;
        let q: Vec<cgmath::Quaternion<f32>> = d.q.iter().map(|q| conv::cg_q(pd(q))).collect();
        let v: Vec<cgmath::Vector3<f32>> = d.v.iter().map(|v| conv::cg_v(vd(v))).collect();
        let mut out = vec![cgmath::Vector3::new(0.0, 0.0, 0.0); n];
        bench_loop!(g, "cgmath", out, |o, i| q[i].rotate_vector(v[i]));
    }
    {
        let q: Vec<ultraviolet::Rotor3> = d.q.iter().map(|q| conv::uv_r(pd(q))).collect();
        let v: Vec<ultraviolet::Vec3> = d.v.iter().map(|v| conv::uv_v(vd(v))).collect();
        let mut out = vec![ultraviolet::Vec3::zero(); n];
        bench_loop!(g, "ultraviolet", out, |o, i| q[i] * v[i]);
    }
    {
        let q = uv_wide_rotors(&d.q);
        let v = uv_wide_vecs(&d.v);
        let mut out = vec![Vec3x8::zero(); n / 8];
        bench_loop!(g, "ultraviolet_x8", out, |o, i| q[i] * v[i]);
    }
    if big {
        copy_ref(&mut g, n * (16 + 12 + 12) / 2);
    }
    g.finish();

    // --- products of pairs, slerp of pairs ---------------------------------------------------
    for op in ["mul_pairs", "slerp_pairs"] {
        let slerp = op == "slerp_pairs";
        let t = black_box(T);
        let mut g = group(c, format!("batch_{label}/{op}"), n);
        {
            let mut out = vec![Quat::IDENTITY; n];
            if slerp {
                g.bench_function(rid("putar"), |b| {
                    b.iter(|| best.slerp_pairs(&d.q, &d.r, t, &mut out).unwrap())
                });
                g.bench_function(rid("putar_fast"), |b| {
                    b.iter(|| best.slerp_fast_pairs(&d.q, &d.r, t, &mut out).unwrap())
                });
            } else {
                g.bench_function(rid("putar"), |b| b.iter(|| best.mul_pairs(&d.q, &d.r, &mut out).unwrap()));
            }
            if !big {
                if slerp {
                    g.bench_function(rid("putar_scalar"), |b| {
                        b.iter(|| scalar.slerp_pairs(&d.q, &d.r, t, &mut out).unwrap())
                    });
                } else {
                    g.bench_function(rid("putar_scalar"), |b| {
                        b.iter(|| scalar.mul_pairs(&d.q, &d.r, &mut out).unwrap())
                    });
                }
            }
        }
        {
            let a: Vec<glam::Quat> = d.q.iter().map(|q| conv::glam_q(pd(q))).collect();
            let bq: Vec<glam::Quat> = d.r.iter().map(|q| conv::glam_q(pd(q))).collect();
            let mut out = vec![glam::Quat::IDENTITY; n];
            if slerp {
                bench_loop!(g, "glam", out, |o, i| a[i].slerp(bq[i], t));
            } else {
                bench_loop!(g, "glam", out, |o, i| a[i] * bq[i]);
            }
        }
        {
            let a: Vec<nalgebra::UnitQuaternion<f32>> = d.q.iter().map(|q| conv::na_q(pd(q))).collect();
            let bq: Vec<nalgebra::UnitQuaternion<f32>> = d.r.iter().map(|q| conv::na_q(pd(q))).collect();
            let mut out = vec![nalgebra::UnitQuaternion::identity(); n];
            if slerp {
                bench_loop!(g, "nalgebra", out, |o, i| a[i].slerp(&bq[i], t));
            } else {
                bench_loop!(g, "nalgebra", out, |o, i| a[i] * bq[i]);
            }
        }
        {
            let a: Vec<cgmath::Quaternion<f32>> = d.q.iter().map(|q| conv::cg_q(pd(q))).collect();
            let bq: Vec<cgmath::Quaternion<f32>> = d.r.iter().map(|q| conv::cg_q(pd(q))).collect();
            let mut out = vec![cgmath::Quaternion::new(1.0, 0.0, 0.0, 0.0); n];
            if slerp {
                bench_loop!(g, "cgmath", out, |o, i| a[i].slerp(bq[i], t));
            } else {
                bench_loop!(g, "cgmath", out, |o, i| a[i] * bq[i]);
            }
        }
        {
            let a: Vec<ultraviolet::Rotor3> = d.q.iter().map(|q| conv::uv_r(pd(q))).collect();
            let bq: Vec<ultraviolet::Rotor3> = d.r.iter().map(|q| conv::uv_r(pd(q))).collect();
            let mut out = vec![ultraviolet::Rotor3::identity(); n];
            if slerp {
                bench_loop!(g, "ultraviolet", out, |o, i| a[i].slerp(bq[i], t));
            } else {
                bench_loop!(g, "ultraviolet", out, |o, i| a[i] * bq[i]);
            }
        }
        {
            let a = uv_wide_rotors(&d.q);
            let bq = uv_wide_rotors(&d.r);
            let mut out = vec![Rotor3x8::identity(); n / 8];
            let tw = f32x8::splat(t);
            if slerp {
                bench_loop!(g, "ultraviolet_x8", out, |o, i| a[i].slerp(bq[i], tw));
            } else {
                bench_loop!(g, "ultraviolet_x8", out, |o, i| a[i] * bq[i]);
            }
        }
        if big {
            copy_ref(&mut g, n * 48 / 2);
        }
        g.finish();
    }

    // --- quaternions to matrices ---------------------------------------------------------------
    let mut g = group(c, format!("batch_{label}/to_mat3"), n);
    {
        let mut out = vec![Mat3::ZERO; n];
        g.bench_function(rid("putar"), |b| b.iter(|| best.quats_to_mat3(&d.q, &mut out).unwrap()));
        if !big {
            g.bench_function(rid("putar_scalar"), |b| {
                b.iter(|| scalar.quats_to_mat3(&d.q, &mut out).unwrap())
            });
        }
    }
    {
        let q: Vec<glam::Quat> = d.q.iter().map(|q| conv::glam_q(pd(q))).collect();
        let mut out = vec![glam::Mat3::ZERO; n];
        bench_loop!(g, "glam", out, |o, i| glam::Mat3::from_quat(q[i]));
    }
    {
        let q: Vec<nalgebra::UnitQuaternion<f32>> = d.q.iter().map(|q| conv::na_q(pd(q))).collect();
        let mut out = vec![nalgebra::Rotation3::identity(); n];
        bench_loop!(g, "nalgebra", out, |o, i| q[i].to_rotation_matrix());
    }
    {
        use cgmath::SquareMatrix;
        let q: Vec<cgmath::Quaternion<f32>> = d.q.iter().map(|q| conv::cg_q(pd(q))).collect();
        let mut out = vec![cgmath::Matrix3::identity(); n];
        bench_loop!(g, "cgmath", out, |o, i| cgmath::Matrix3::from(q[i]));
    }
    {
        let q: Vec<ultraviolet::Rotor3> = d.q.iter().map(|q| conv::uv_r(pd(q))).collect();
        let mut out = vec![ultraviolet::Mat3::identity(); n];
        bench_loop!(g, "ultraviolet", out, |o, i| q[i].into_matrix());
    }
    {
        let q = uv_wide_rotors(&d.q);
        let mut out = vec![ultraviolet::Mat3x8::identity(); n / 8];
        bench_loop!(g, "ultraviolet_x8", out, |o, i| q[i].into_matrix());
    }
    if big {
        copy_ref(&mut g, n * (16 + 36) / 2);
    }
    g.finish();
    let _ = batch::Backend::best();
}

/// ultraviolet f64 wide rotors (`DRotor3x4`) from 4 quaternions at a time.
fn uv_wide_drotors(q: &[putar::DQuat]) -> Vec<DRotor3x4> {
    q.chunks_exact(4)
        .map(|c| {
            let r: Vec<ultraviolet::DRotor3> = c.iter().map(|q| conv::uv_dr(*q)).collect();
            let lane = |f: &dyn Fn(&ultraviolet::DRotor3) -> f64| {
                f64x4::from([f(&r[0]), f(&r[1]), f(&r[2]), f(&r[3])])
            };
            DRotor3x4::new(
                lane(&|r| r.s),
                DBivec3x4::new(lane(&|r| r.bv.xy), lane(&|r| r.bv.xz), lane(&|r| r.bv.yz)),
            )
        })
        .collect()
}

/// The f64 rows at 1,024 elements (in cache): groups `batch_f64_1024/<kernel>`, the same
/// kernels and inputs (widened) as f32; ultraviolet's wide f64 type has 4 lanes
/// (`ultraviolet_x4`).
fn bench_f64(c: &mut Criterion) {
    use putar::{DMat3, DQuat, DVec3};
    let n = 1024;
    let d = inputs(n);
    let q: Vec<DQuat> = d.q.iter().map(pd).collect();
    let r: Vec<DQuat> = d.r.iter().map(pd).collect();
    let v: Vec<DVec3> = d.v.iter().map(vd).collect();
    let best = Batch::best();
    let scalar = Batch::scalar();
    let t = black_box(T as f64);

    let mut g = group(c, "batch_f64_1024/rotate_one".into(), n);
    let q0 = q[0];
    {
        let mut out = vec![DVec3::ZERO; n];
        g.bench_function(rid("putar"), |b| {
            b.iter(|| best.rotate_vectors_into(black_box(q0), &v, &mut out).unwrap())
        });
        g.bench_function(rid("putar_scalar"), |b| {
            b.iter(|| scalar.rotate_vectors_into(black_box(q0), &v, &mut out).unwrap())
        });
    }
    {
        let vv: Vec<glam::DVec3> = v.iter().map(|v| conv::glam_dv(*v)).collect();
        let qq = black_box(conv::glam_dq(q0));
        let mut out = vec![glam::DVec3::ZERO; n];
        bench_loop!(g, "glam", out, |o, i| qq * vv[i]);
    }
    {
        let vv: Vec<nalgebra::Vector3<f64>> = v.iter().map(|v| conv::na_dv(*v)).collect();
        let qq = black_box(conv::na_dq(q0));
        let mut out = vec![nalgebra::Vector3::zeros(); n];
        bench_loop!(g, "nalgebra", out, |o, i| qq * vv[i]);
    }
    {
        use cgmath::Rotation;
        let vv: Vec<cgmath::Vector3<f64>> = v.iter().map(|v| conv::cg_dv(*v)).collect();
        let qq = black_box(conv::cg_dq(q0));
        let mut out = vec![cgmath::Vector3::new(0.0, 0.0, 0.0); n];
        bench_loop!(g, "cgmath", out, |o, i| qq.rotate_vector(vv[i]));
    }
    {
        let vv: Vec<ultraviolet::DVec3> = v.iter().map(|v| conv::uv_dv(*v)).collect();
        let qq = black_box(conv::uv_dr(q0));
        let mut out = vec![ultraviolet::DVec3::zero(); n];
        bench_loop!(g, "ultraviolet", out, |o, i| qq * vv[i]);
    }
    {
        let vv: Vec<DVec3x4> =
            v.chunks_exact(4).map(|c| DVec3x4::from([0, 1, 2, 3].map(|k| conv::uv_dv(c[k])))).collect();
        let qq = black_box(uv_wide_drotors(&[q0; 4])[0]);
        let mut out = vec![DVec3x4::zero(); n / 4];
        bench_loop!(g, "ultraviolet_x4", out, |o, i| qq * vv[i]);
    }
    g.finish();

    let mut g = group(c, "batch_f64_1024/rotate_each".into(), n);
    {
        let mut out = vec![DVec3::ZERO; n];
        g.bench_function(rid("putar"), |b| b.iter(|| best.rotate_each(&q, &v, &mut out).unwrap()));
        g.bench_function(rid("putar_scalar"), |b| b.iter(|| scalar.rotate_each(&q, &v, &mut out).unwrap()));
    }
    {
        let qq: Vec<glam::DQuat> = q.iter().map(|q| conv::glam_dq(*q)).collect();
        let vv: Vec<glam::DVec3> = v.iter().map(|v| conv::glam_dv(*v)).collect();
        let mut out = vec![glam::DVec3::ZERO; n];
        bench_loop!(g, "glam", out, |o, i| qq[i] * vv[i]);
    }
    {
        let qq: Vec<nalgebra::UnitQuaternion<f64>> = q.iter().map(|q| conv::na_dq(*q)).collect();
        let vv: Vec<nalgebra::Vector3<f64>> = v.iter().map(|v| conv::na_dv(*v)).collect();
        let mut out = vec![nalgebra::Vector3::zeros(); n];
        bench_loop!(g, "nalgebra", out, |o, i| qq[i] * vv[i]);
    }
    {
        use cgmath::Rotation;
        let qq: Vec<cgmath::Quaternion<f64>> = q.iter().map(|q| conv::cg_dq(*q)).collect();
        let vv: Vec<cgmath::Vector3<f64>> = v.iter().map(|v| conv::cg_dv(*v)).collect();
        let mut out = vec![cgmath::Vector3::new(0.0, 0.0, 0.0); n];
        bench_loop!(g, "cgmath", out, |o, i| qq[i].rotate_vector(vv[i]));
    }
    {
        let qq: Vec<ultraviolet::DRotor3> = q.iter().map(|q| conv::uv_dr(*q)).collect();
        let vv: Vec<ultraviolet::DVec3> = v.iter().map(|v| conv::uv_dv(*v)).collect();
        let mut out = vec![ultraviolet::DVec3::zero(); n];
        bench_loop!(g, "ultraviolet", out, |o, i| qq[i] * vv[i]);
    }
    {
        let qq = uv_wide_drotors(&q);
        let vv: Vec<DVec3x4> =
            v.chunks_exact(4).map(|c| DVec3x4::from([0, 1, 2, 3].map(|k| conv::uv_dv(c[k])))).collect();
        let mut out = vec![DVec3x4::zero(); n / 4];
        bench_loop!(g, "ultraviolet_x4", out, |o, i| qq[i] * vv[i]);
    }
    g.finish();

    for op in ["mul_pairs", "slerp_pairs"] {
        let slerp = op == "slerp_pairs";
        let mut g = group(c, format!("batch_f64_1024/{op}"), n);
        {
            let mut out = vec![DQuat::IDENTITY; n];
            if slerp {
                g.bench_function(rid("putar"), |b| b.iter(|| best.slerp_pairs(&q, &r, t, &mut out).unwrap()));
                g.bench_function(rid("putar_fast"), |b| {
                    b.iter(|| best.slerp_fast_pairs(&q, &r, t, &mut out).unwrap())
                });
                g.bench_function(rid("putar_scalar"), |b| {
                    b.iter(|| scalar.slerp_pairs(&q, &r, t, &mut out).unwrap())
                });
            } else {
                g.bench_function(rid("putar"), |b| b.iter(|| best.mul_pairs(&q, &r, &mut out).unwrap()));
                g.bench_function(rid("putar_scalar"), |b| {
                    b.iter(|| scalar.mul_pairs(&q, &r, &mut out).unwrap())
                });
            }
        }
        {
            let a: Vec<glam::DQuat> = q.iter().map(|q| conv::glam_dq(*q)).collect();
            let bq: Vec<glam::DQuat> = r.iter().map(|q| conv::glam_dq(*q)).collect();
            let mut out = vec![glam::DQuat::IDENTITY; n];
            if slerp {
                bench_loop!(g, "glam", out, |o, i| a[i].slerp(bq[i], t));
            } else {
                bench_loop!(g, "glam", out, |o, i| a[i] * bq[i]);
            }
        }
        {
            let a: Vec<nalgebra::UnitQuaternion<f64>> = q.iter().map(|q| conv::na_dq(*q)).collect();
            let bq: Vec<nalgebra::UnitQuaternion<f64>> = r.iter().map(|q| conv::na_dq(*q)).collect();
            let mut out = vec![nalgebra::UnitQuaternion::identity(); n];
            if slerp {
                bench_loop!(g, "nalgebra", out, |o, i| a[i].slerp(&bq[i], t));
            } else {
                bench_loop!(g, "nalgebra", out, |o, i| a[i] * bq[i]);
            }
        }
        {
            let a: Vec<cgmath::Quaternion<f64>> = q.iter().map(|q| conv::cg_dq(*q)).collect();
            let bq: Vec<cgmath::Quaternion<f64>> = r.iter().map(|q| conv::cg_dq(*q)).collect();
            let mut out = vec![cgmath::Quaternion::new(1.0, 0.0, 0.0, 0.0); n];
            if slerp {
                bench_loop!(g, "cgmath", out, |o, i| a[i].slerp(bq[i], t));
            } else {
                bench_loop!(g, "cgmath", out, |o, i| a[i] * bq[i]);
            }
        }
        {
            let a: Vec<ultraviolet::DRotor3> = q.iter().map(|q| conv::uv_dr(*q)).collect();
            let bq: Vec<ultraviolet::DRotor3> = r.iter().map(|q| conv::uv_dr(*q)).collect();
            let mut out = vec![ultraviolet::DRotor3::identity(); n];
            if slerp {
                bench_loop!(g, "ultraviolet", out, |o, i| a[i].slerp(bq[i], t));
            } else {
                bench_loop!(g, "ultraviolet", out, |o, i| a[i] * bq[i]);
            }
        }
        {
            let a = uv_wide_drotors(&q);
            let bq = uv_wide_drotors(&r);
            let mut out = vec![DRotor3x4::identity(); n / 4];
            let tw = f64x4::splat(t);
            if slerp {
                bench_loop!(g, "ultraviolet_x4", out, |o, i| a[i].slerp(bq[i], tw));
            } else {
                bench_loop!(g, "ultraviolet_x4", out, |o, i| a[i] * bq[i]);
            }
        }
        g.finish();
    }

    let mut g = group(c, "batch_f64_1024/to_mat3".into(), n);
    {
        let mut out = vec![DMat3::ZERO; n];
        g.bench_function(rid("putar"), |b| b.iter(|| best.quats_to_mat3(&q, &mut out).unwrap()));
        g.bench_function(rid("putar_scalar"), |b| b.iter(|| scalar.quats_to_mat3(&q, &mut out).unwrap()));
    }
    {
        let qq: Vec<glam::DQuat> = q.iter().map(|q| conv::glam_dq(*q)).collect();
        let mut out = vec![glam::DMat3::ZERO; n];
        bench_loop!(g, "glam", out, |o, i| glam::DMat3::from_quat(qq[i]));
    }
    {
        let qq: Vec<nalgebra::UnitQuaternion<f64>> = q.iter().map(|q| conv::na_dq(*q)).collect();
        let mut out = vec![nalgebra::Rotation3::identity(); n];
        bench_loop!(g, "nalgebra", out, |o, i| qq[i].to_rotation_matrix());
    }
    {
        use cgmath::SquareMatrix;
        let qq: Vec<cgmath::Quaternion<f64>> = q.iter().map(|q| conv::cg_dq(*q)).collect();
        let mut out = vec![cgmath::Matrix3::identity(); n];
        bench_loop!(g, "cgmath", out, |o, i| cgmath::Matrix3::from(qq[i]));
    }
    {
        let qq: Vec<ultraviolet::DRotor3> = q.iter().map(|q| conv::uv_dr(*q)).collect();
        let mut out = vec![ultraviolet::DMat3::identity(); n];
        bench_loop!(g, "ultraviolet", out, |o, i| qq[i].into_matrix());
    }
    {
        let qq = uv_wide_drotors(&q);
        let mut out = vec![ultraviolet::DMat3x4::identity(); n / 4];
        bench_loop!(g, "ultraviolet_x4", out, |o, i| qq[i].into_matrix());
    }
    g.finish();
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    for round in 0..ROUNDS {
        ROUND.with(|r| r.set(round));
        bench_size(&mut c, 1024, "1024");
        bench_f64(&mut c);
    }
    for round in 0..ROUNDS {
        ROUND.with(|r| r.set(round));
        bench_size(&mut c, 1 << 24, "16M");
    }
    c.final_summary();
}
