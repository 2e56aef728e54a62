//! Differential tests against nalgebra 0.34 (dev-dependency) on 100,000 random inputs per
//! operation both libraries have: Hamilton product, rotating vectors, quaternion → matrix,
//! matrix → quaternion, axis-angle → quaternion, quaternion → axis-angle, slerp. Each runs in
//! f32 and f64 and asserts agreement within a tolerance stated (with its reason) next to it.
//! Tolerances are multiples of the type's ε (f32 1.19e-7, f64 2.22e-16).
//!
//! Conventions agree: both are Hamilton, scalar-first constructors aside, `q * v` rotates
//! column vectors, and both slerp along the shorter arc. Where nalgebra cannot answer
//! (its slerp returns `None` when the two quaternions are within ~1e-7 (f32) / 1e-16 (f64)
//! of each other in sine), the test says so and checks putar alone.
//!
//! Inputs: unit quaternions uniform on S³ (Shoemake), unit axes uniform on S², vectors with
//! uniform direction and length in [0.01, 100], angles uniform in [−2π, 2π], t uniform in
//! [0, 1]; a fixed-seed SplitMix64 makes every run identical.

use nalgebra as na;
use putar::{Matrix3, Quaternion, Real, Vector3};
use std::f64::consts::TAU;

const N: usize = 100_000;

mod common;
use common::Rng;

impl Rng {
    fn vector<T: Real>(&mut self) -> Vector3<T> {
        let len = 10f64.powf(4.0 * self.uniform() - 2.0);
        self.unit_vec().cast::<T>() * <T as Real>::from_f64(len)
    }
}

trait Float: Real + na::RealField + Copy {}
impl Float for f32 {}
impl Float for f64 {}

fn to_na<T: Float>(q: Quaternion<T>) -> na::UnitQuaternion<T> {
    na::UnitQuaternion::new_unchecked(na::Quaternion::new(q.w, q.x, q.y, q.z))
}

fn from_na<T: Float>(q: &na::UnitQuaternion<T>) -> Quaternion<T> {
    let c = q.coords; // [i, j, k, w]
    Quaternion::from_xyzw(c[0], c[1], c[2], c[3])
}

fn vec_to_na<T: Float>(v: Vector3<T>) -> na::Vector3<T> {
    na::Vector3::new(v.x, v.y, v.z)
}

fn vec_from_na<T: Float>(v: &na::Vector3<T>) -> Vector3<T> {
    Vector3::new(v[0], v[1], v[2])
}

fn mat_to_na<T: Float>(m: &Matrix3<T>) -> na::Matrix3<T> {
    let r = m.to_rows();
    na::Matrix3::new(r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2])
}

fn eps<T: Real>(k: f64) -> f64 {
    k * T::EPSILON.to_f64()
}

/// Largest componentwise difference, in f64.
fn qdiff<T: Real>(a: Quaternion<T>, b: Quaternion<T>) -> f64 {
    (a.cast::<f64>() - b.cast::<f64>()).max_abs()
}

/// Componentwise difference to the nearer of ±b.
fn qdiff_pm<T: Real>(a: Quaternion<T>, b: Quaternion<T>) -> f64 {
    qdiff(a, b).min(qdiff(a, -b))
}

fn vdiff<T: Real>(a: Vector3<T>, b: Vector3<T>) -> f64 {
    (a.cast::<f64>() - b.cast::<f64>()).max_abs()
}

fn report(name: &str, worst: f64, tol: f64) {
    eprintln!("{name}: worst difference {worst:e} (tolerance {tol:e}) over {N} inputs");
    assert!(worst <= tol, "{name}: putar and nalgebra differ by {worst:e} > {tol:e}");
}

fn name<T: Real>(op: &str) -> String {
    format!("{op} ({})", if core::mem::size_of::<T>() == 4 { "f32" } else { "f64" })
}

/// Hamilton product. Tolerance 4ε per component: both evaluate the same 16 products and
/// 12 sums (components ≤ 1), possibly in a different order, so a few roundings apart.
fn product<T: Float>() {
    let mut rng = Rng(100);
    let mut worst: f64 = 0.0;
    for _ in 0..N {
        let (a, b) = (rng.quat().cast::<T>(), rng.quat().cast::<T>());
        let na_ab = from_na(&(to_na(a) * to_na(b)));
        worst = worst.max(qdiff(a * b, na_ab));
    }
    report(&name::<T>("product"), worst, eps::<T>(4.0));
}

/// Rotating a vector. Tolerance 16ε·|v|: putar uses v + w t + u × t with t = 2 u × v, nalgebra
/// its own arrangement of the same sandwich; each is ~6 roundings of terms up to 2|v|.
fn rotation<T: Float>() {
    let mut rng = Rng(101);
    let mut worst: f64 = 0.0;
    for _ in 0..N {
        let (q, v) = (rng.quat().cast::<T>(), rng.vector::<T>());
        let theirs = vec_from_na(&(to_na(q) * vec_to_na(v)));
        worst = worst.max(vdiff(q * v, theirs) / v.cast::<f64>().length());
    }
    report(&name::<T>("rotate vector (relative)"), worst, eps::<T>(16.0));
}

/// Quaternion → matrix. Tolerance 8ε per entry: the same quadratic formulas, entries ≤ 1.
fn to_matrix<T: Float>() {
    let mut rng = Rng(102);
    let mut worst: f64 = 0.0;
    for _ in 0..N {
        let q = rng.quat().cast::<T>();
        let theirs = to_na(q).to_rotation_matrix().into_inner();
        let ours = mat_to_na(&q.to_mat3());
        for (a, b) in ours.iter().zip(theirs.iter()) {
            worst = worst.max((Real::to_f64(*a) - Real::to_f64(*b)).abs());
        }
    }
    report(&name::<T>("to_mat3"), worst, eps::<T>(8.0));
}

/// Matrix → quaternion (nalgebra's `from_rotation_matrix`). Tolerance 8ε per component after
/// aligning signs (q and −q are the same rotation; the libraries may pick different ones):
/// both are branch-on-the-diagonal methods whose square root argument is ≥ 1.
fn from_matrix<T: Float>() {
    let mut rng = Rng(103);
    let mut worst: f64 = 0.0;
    for _ in 0..N {
        let m = rng.quat().cast::<T>().to_mat3();
        let theirs =
            na::UnitQuaternion::from_rotation_matrix(&na::Rotation3::from_matrix_unchecked(mat_to_na(&m)));
        worst = worst.max(qdiff_pm(Quaternion::from_mat3(&m), from_na(&theirs)));
    }
    report(&name::<T>("from_mat3"), worst, eps::<T>(8.0));
}

/// Axis-angle → quaternion. Tolerance 2ε: the same cos(θ/2), sin(θ/2)·û.
fn from_axis_angle<T: Float>() {
    let mut rng = Rng(104);
    let mut worst: f64 = 0.0;
    for _ in 0..N {
        let axis = rng.unit_vec().cast::<T>().normalize();
        let angle = <T as Real>::from_f64(2.0 * TAU * rng.uniform() - TAU);
        let ours = Quaternion::from_axis_angle(axis, angle);
        let theirs = na::UnitQuaternion::from_axis_angle(&na::Unit::new_unchecked(vec_to_na(axis)), angle);
        worst = worst.max(qdiff(ours, from_na(&theirs)));
    }
    report(&name::<T>("from_axis_angle"), worst, eps::<T>(2.0));
}

/// Quaternion → axis-angle, compared as the rotation vector axis·angle (continuous where the
/// axis alone is not). Both take w ≥ 0 and angle = 2 atan2(|v|, |w|) in [0, π]. Tolerance
/// 8ε·(1 + π): the angle is a few ulps of π at most and the axis a few ulps of 1.
fn to_axis_angle<T: Float>() {
    let mut rng = Rng(105);
    let (mut worst, mut worst_angle): (f64, f64) = (0.0, 0.0);
    for _ in 0..N {
        let q = rng.quat().cast::<T>();
        let (axis, angle) = q.to_axis_angle();
        let (na_axis, na_angle) = to_na(q).axis_angle().expect("random q is not the identity");
        worst = worst.max(vdiff(axis * angle, vec_from_na(&na_axis.into_inner()) * na_angle));
        worst = worst.max(vdiff(q.to_rotation_vector(), vec_from_na(&to_na(q).scaled_axis())));
        worst_angle = worst_angle.max((Real::to_f64(q.angle()) - Real::to_f64(to_na(q).angle())).abs());
    }
    report(
        &name::<T>("to_axis_angle / to_rotation_vector"),
        worst,
        eps::<T>(8.0 * (1.0 + std::f64::consts::PI)),
    );
    report(&name::<T>("angle"), worst_angle, eps::<T>(8.0));
}

/// Slerp, against nalgebra and against an oracle.
///
/// The oracle is a (a⁻¹ b)ᵗ in f64 (b on a's hemisphere), with the power taken through
/// atan2 of the relative quaternion, which stays accurate for nearly equal inputs. putar must
/// be within 32ε of it: slerp's weights sin((1−t)θ)/sin θ are insensitive to rounding in θ,
/// so the result is a few roundings from the exact arc point whatever θ is.
///
/// nalgebra computes sin θ as √(1 − cos²θ), which loses digits when θ is small: a rounding of
/// cos θ is amplified by 1/sin²θ. The agreement tolerance is therefore 16ε·(1 + 1/sin²θ), and
/// for pairs closer than ~1e-4 rad in f64 the difference is nalgebra's error (the oracle shows
/// putar is the accurate one; see the worst-case figures printed). Where nalgebra declines
/// (sin θ below its ε) putar is checked against the oracle alone.
fn slerp<T: Float>() {
    let mut rng = Rng(106);
    let (mut worst_na, mut worst_oracle, mut worst_na_vs_oracle, mut declined) = (0f64, 0f64, 0f64, 0usize);
    for i in 0..N {
        let a = rng.quat().cast::<T>();
        // One in ten pairs is close (within 1e-4..1e-1 rad), to exercise small θ.
        let b = if i % 10 == 0 {
            let small = <T as Real>::from_f64(10f64.powf(-4.0 + 3.0 * rng.uniform()));
            a * Quaternion::from_axis_angle(rng.unit_vec().cast::<T>().normalize(), small)
        } else {
            rng.quat().cast::<T>()
        };
        let t = <T as Real>::from_f64(rng.uniform());
        let ours = a.slerp(b, t);
        // Oracle in f64.
        let (ad, bd, td) = (a.cast::<f64>(), b.cast::<f64>(), Real::to_f64(t));
        let bd = if ad.dot(bd) < 0.0 { -bd } else { bd };
        let oracle = ad * (ad.conjugate() * bd).powf(td);
        let e_oracle = qdiff(ours.cast::<f64>(), oracle);
        assert!(e_oracle <= eps::<T>(32.0), "slerp({a}, {b}, {t}) = {ours}, oracle {oracle} ({e_oracle:e})");
        worst_oracle = worst_oracle.max(e_oracle);
        let d = Real::to_f64(a.dot(b)).abs().min(1.0);
        let sin2 = 1.0 - d * d;
        match to_na(a).try_slerp(&to_na(b), t, <T as na::ComplexField>::RealField::default_epsilon()) {
            Some(theirs) => {
                let theirs = from_na(&theirs);
                let tol = eps::<T>(16.0) * (1.0 + 1.0 / sin2);
                let diff = qdiff(ours, theirs);
                assert!(
                    diff <= tol,
                    "slerp({a}, {b}, {t}): putar {ours}, nalgebra {theirs} ({diff:e} > {tol:e})"
                );
                worst_na = worst_na.max(diff);
                worst_na_vs_oracle = worst_na_vs_oracle.max(qdiff(theirs.cast::<f64>(), oracle));
            }
            None => declined += 1,
        }
    }
    let n = name::<T>("slerp");
    eprintln!(
        "{n}: putar vs oracle worst {worst_oracle:e}; nalgebra vs oracle worst {worst_na_vs_oracle:e}; \
         putar vs nalgebra worst {worst_na:e}; nalgebra declined {declined} of {N} pairs"
    );
    assert!(declined < N / 100, "nalgebra declined {declined} pairs");
}

macro_rules! both {
    ($($name:ident => $f:ident;)*) => {
        $(
            #[test]
            fn $name() {
                $f::<f32>();
                $f::<f64>();
            }
        )*
    };
}

both! {
    product_agrees_with_nalgebra => product;
    vector_rotation_agrees_with_nalgebra => rotation;
    to_mat3_agrees_with_nalgebra => to_matrix;
    from_mat3_agrees_with_nalgebra => from_matrix;
    from_axis_angle_agrees_with_nalgebra => from_axis_angle;
    to_axis_angle_agrees_with_nalgebra => to_axis_angle;
    slerp_agrees_with_nalgebra => slerp;
}
