//! Property tests (proptest, 10,000 cases per property, f32 and f64) for the algebraic and
//! geometric laws of the core: rotations are isometries, composition is associative and agrees
//! with matrices, the conversions invert each other, exp/ln/pow agree with slerp, from-to and
//! swing–twist do what they say, and slerp is unit, uniform in angle and exact at both ends.
//!
//! Inputs: unit quaternions uniform on S³ (Shoemake's subgroup algorithm) mixed with
//! adversarial ones (exact 180° turns about axes and diagonals, angles within 1e-8..1e-2 of 0
//! and of π, signed permutations of the "nice" quaternions (1,0,0,0), (½,½,½,½), (√½,√½,0,0)).
//! They are generated in f64; the f32 properties use the same values rounded to f32, so both
//! precisions see the same geometry.
//!
//! Tolerances are written as multiples of the type's machine epsilon ε (f32: 1.19e-7, f64:
//! 2.22e-16); each says why it is that large.

use proptest::prelude::*;
use putar::{DQuat, DVec3, Quaternion, Real, Vector3};
use std::f64::consts::{FRAC_1_SQRT_2, PI, TAU};

const CASES: u32 = 10_000;

/// 10,000 cases per property; `PUTAR_PROPTEST_CASES=<n>` raises it for a stress run (never
/// below 10,000).
fn config() -> ProptestConfig {
    let cases = std::env::var("PUTAR_PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(CASES);
    ProptestConfig { failure_persistence: None, ..ProptestConfig::with_cases(cases.max(CASES)) }
}

// ---------------------------------------------------------------------------------------------
// Strategies
// ---------------------------------------------------------------------------------------------

/// Shoemake's uniform random rotation from three uniforms in [0, 1).
fn shoemake(u1: f64, u2: f64, u3: f64) -> DQuat {
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let (s2, c2) = (TAU * u2).sin_cos();
    let (s3, c3) = (TAU * u3).sin_cos();
    DQuat::from_xyzw(a * s2, a * c2, b * s3, b * c3)
}

fn uniform_quat() -> BoxedStrategy<DQuat> {
    (0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64).prop_map(|(a, b, c)| shoemake(a, b, c)).boxed()
}

/// A uniformly distributed unit vector (from a uniform quaternion's image of +Z would be
/// biased by nothing, but this is simpler: z uniform in [−1, 1], longitude uniform).
fn unit_vec() -> BoxedStrategy<DVec3> {
    (-1.0..=1.0f64, 0.0..TAU)
        .prop_map(|(z, phi)| {
            let r = (1.0 - z * z).max(0.0).sqrt();
            DVec3::new(r * phi.cos(), r * phi.sin(), z)
        })
        .boxed()
}

fn signed_axis() -> BoxedStrategy<DVec3> {
    let h = FRAC_1_SQRT_2;
    let s = 1.0 / 3f64.sqrt();
    prop_oneof![
        Just(DVec3::X),
        Just(DVec3::Y),
        Just(DVec3::Z),
        Just(DVec3::new(h, h, 0.0)),
        Just(DVec3::new(0.0, h, -h)),
        Just(DVec3::new(-h, 0.0, h)),
        Just(DVec3::new(s, s, s)),
        Just(DVec3::new(-s, s, s)),
    ]
    .prop_flat_map(|a| prop_oneof![Just(a), Just(-a)])
    .boxed()
}

/// Adversarial unit quaternions: exact half turns, tiny and near-π angles, the "nice" ones.
fn adversarial_quat() -> BoxedStrategy<DQuat> {
    let h = FRAC_1_SQRT_2;
    let axis = prop_oneof![signed_axis(), unit_vec()];
    prop_oneof![
        // Exact 180° turns: w = 0.
        signed_axis().prop_map(DQuat::pure),
        // Within 1e-8..1e-2 rad of the identity.
        (axis.clone(), -8.0..-2.0f64, any::<bool>())
            .prop_map(|(a, e, neg)| DQuat::from_axis_angle(a, if neg { -1.0 } else { 1.0 } * 10f64.powf(e))),
        // Within 1e-8..1e-2 rad of a half turn.
        (axis, -8.0..-2.0f64).prop_map(|(a, e)| DQuat::from_axis_angle(a, PI - 10f64.powf(e))),
        // Signed permutations of the nice quaternions.
        (
            prop_oneof![
                Just([1.0, 0.0, 0.0, 0.0]),
                Just([0.5, 0.5, 0.5, 0.5]),
                Just([h, h, 0.0, 0.0]),
                Just([h, 0.0, -h, 0.0])
            ],
            0usize..4,
            any::<[bool; 4]>()
        )
            .prop_map(|(c, rot, signs)| {
                let mut a = [0.0; 4];
                for i in 0..4 {
                    a[(i + rot) % 4] = if signs[i] { -c[i] } else { c[i] };
                }
                DQuat::from_array(a)
            }),
    ]
    .boxed()
}

/// Unit quaternions: mostly uniform on S³, one in four adversarial.
fn unit_quat() -> BoxedStrategy<DQuat> {
    prop_oneof![3 => uniform_quat(), 1 => adversarial_quat()].boxed()
}

/// Vectors with a uniform direction and a length from 1e-15 to 1e15 (log-uniform), plus the
/// basis vectors. The range keeps every square finite and normal in f32.
fn vector() -> BoxedStrategy<DVec3> {
    prop_oneof![
        4 => (unit_vec(), -15.0..15.0f64).prop_map(|(u, e)| u * 10f64.powf(e)),
        1 => (unit_vec(), 0.1..10.0f64).prop_map(|(u, s)| u * s),
        1 => signed_axis(),
    ]
    .boxed()
}

fn param() -> BoxedStrategy<f64> {
    prop_oneof![4 => 0.0..=1.0f64, 1 => Just(0.0), 1 => Just(1.0), 1 => Just(0.5)].boxed()
}

fn cq<T: Real>(q: DQuat) -> Quaternion<T> {
    q.cast()
}

fn cv<T: Real>(v: DVec3) -> Vector3<T> {
    v.cast()
}

fn eps<T: Real>(k: f64) -> f64 {
    k * T::EPSILON.to_f64()
}

/// Componentwise distance between q and the nearer of ±r, in f64.
fn dist_pm<T: Real>(q: Quaternion<T>, r: Quaternion<T>) -> f64 {
    let (q, r) = (q.cast::<f64>(), r.cast::<f64>());
    let d = |a: DQuat, b: DQuat| (a - b).max_abs();
    d(q, r).min(d(q, -r))
}

/// Rotation angle between q and r measured in f64 (2 atan2(|v|, |w|) of q̄ r).
fn angle_f64<T: Real>(q: Quaternion<T>, r: Quaternion<T>) -> f64 {
    let rel = q.cast::<f64>().conjugate() * r.cast::<f64>();
    2.0 * rel.xyz().length().atan2(rel.w.abs())
}

// ---------------------------------------------------------------------------------------------
// Properties, generic over the precision
// ---------------------------------------------------------------------------------------------

/// |q a| = |a| and (q a)·(q b) = a·b. Tolerance 16ε relative to |a| (|a||b| for the dot):
/// the 15-multiply rotation formula rounds about 6 times per component, and the input
/// quaternion is unit only to 1 ulp.
fn rotation_is_isometry<T: Real>(q: DQuat, a: DVec3, b: DVec3) -> Result<(), TestCaseError> {
    let (q, a, b) = (cq::<T>(q), cv::<T>(a), cv::<T>(b));
    let (ra, rb) = (q * a, q * b);
    let (la, lra) = (a.cast::<f64>().length(), ra.cast::<f64>().length());
    prop_assert!((lra - la).abs() <= eps::<T>(16.0) * la, "|q a| = {lra}, |a| = {la}");
    let lb = b.cast::<f64>().length();
    let d0 = a.cast::<f64>().dot(b.cast::<f64>());
    let d1 = ra.cast::<f64>().dot(rb.cast::<f64>());
    prop_assert!((d1 - d0).abs() <= eps::<T>(16.0) * la * lb, "dot {d1} vs {d0}");
    Ok(())
}

/// (a b) v = a (b v). Tolerance 32ε |v|: two rotations and a product, each a few roundings.
fn composition_is_associative<T: Real>(a: DQuat, b: DQuat, v: DVec3) -> Result<(), TestCaseError> {
    let (a, b, v) = (cq::<T>(a), cq::<T>(b), cv::<T>(v));
    let lhs = ((a * b) * v).cast::<f64>();
    let rhs = (a * (b * v)).cast::<f64>();
    let len = v.cast::<f64>().length();
    prop_assert!((lhs - rhs).length() <= eps::<T>(32.0) * len, "{lhs:?} vs {rhs:?}");
    Ok(())
}

/// M(a b) = M(a) M(b). Tolerance 16ε per entry: entries are at most 1, each side a few roundings.
fn matrix_is_homomorphism<T: Real>(a: DQuat, b: DQuat) -> Result<(), TestCaseError> {
    let (a, b) = (cq::<T>(a), cq::<T>(b));
    let lhs = (a * b).to_mat3();
    let rhs = a.to_mat3() * b.to_mat3();
    prop_assert!(lhs.abs_diff_eq(rhs, T::from_f64(eps::<T>(16.0))), "{lhs:?} vs {rhs:?}");
    Ok(())
}

/// from_mat3(to_mat3(q)) = ±q. Tolerance 8ε per component: Shepperd's branch takes the root
/// of a number ≥ 1, so the result is as good as the matrix entries (few ulps).
fn matrix_round_trip<T: Real>(q: DQuat) -> Result<(), TestCaseError> {
    let q = cq::<T>(q);
    let back = Quaternion::from_mat3(&q.to_mat3());
    prop_assert!(dist_pm(back, q) <= eps::<T>(8.0), "{back} vs ±{q}");
    Ok(())
}

/// exp(ln q) = q, for unit q and for q scaled by 1e-3..1e3. Tolerance 16ε relative to |q|:
/// ln and exp of the norm and the angle each contribute a few ulps.
fn exp_inverts_ln<T: Real>(q: DQuat, scale_exp: f64) -> Result<(), TestCaseError> {
    let q = cq::<T>(q) * T::from_f64(10f64.powf(scale_exp));
    let back = q.ln().exp();
    let n = q.cast::<f64>().length();
    let err = (back.cast::<f64>() - q.cast::<f64>()).length();
    prop_assert!(err <= eps::<T>(16.0) * n, "exp(ln {q}) = {back}, error {err:e}");
    Ok(())
}

/// q^t = slerp(1, q, t) on q's own hemisphere, and q^t = slerp_long(1, q, t) always (the
/// principal power follows the arc q is on). Tolerance 16ε: both are unit and a few roundings
/// from the exact arc point.
fn powf_is_slerp_from_identity<T: Real>(q: DQuat, t: f64) -> Result<(), TestCaseError> {
    let (q, t) = (cq::<T>(q), T::from_f64(t));
    // slerp flips b when a·b < 0; with a = 1 that is w < 0 (w = 0 is not flipped, and the
    // two half-turn arcs through ±q are then genuinely different paths).
    let short = if q.w < T::ZERO { -q } else { q }.powf(t);
    let via_slerp = Quaternion::IDENTITY.slerp(q, t);
    prop_assert!(
        (short.cast::<f64>() - via_slerp.cast::<f64>()).max_abs() <= eps::<T>(16.0),
        "q^t (hemisphere of 1) = {short}, slerp = {via_slerp}"
    );
    if q.w.to_f64() > -0.999 {
        // Going the long way to a nearly antipodal q, the great circle through 1 and q is
        // ill-determined: its condition number is 1/sin θ (cos θ = w), so the tolerance is
        // 16ε/sin θ (sin θ ≥ 0.045 here).
        let long = q.powf(t);
        let via_long = Quaternion::IDENTITY.slerp_long(q, t);
        let sin_theta = (1.0 - q.w.to_f64().powi(2)).sqrt();
        prop_assert!(
            (long.cast::<f64>() - via_long.cast::<f64>()).max_abs() <= eps::<T>(16.0) / sin_theta,
            "q^t = {long}, slerp_long = {via_long}"
        );
    }
    Ok(())
}

/// from_to_rotation(a, b) is unit and takes the direction of a onto the direction of b.
/// Tolerance on the angle between q â and b̂ (both measured in f64 from the T values): 16ε rad.
/// from_to itself is accurate to a few ulps even for antiparallel inputs; applying it to â in
/// T adds the rotation's few roundings.
fn from_to_maps_a_onto_b<T: Real>(a: DVec3, b: DVec3) -> Result<(), TestCaseError> {
    let (a, b) = (cv::<T>(a), cv::<T>(b));
    let q = Quaternion::from_to_rotation(a, b);
    prop_assert!((q.cast::<f64>().length() - 1.0).abs() <= eps::<T>(4.0), "|q| = {}", q.length());
    let image = (q * a.normalize()).cast::<f64>();
    let angle = image.angle_between(b.cast::<f64>());
    prop_assert!(angle <= eps::<T>(16.0), "angle between q a and b is {angle:e} (q = {q})");
    // Shortest arc: the rotation angle equals the angle between the vectors.
    let want = a.cast::<f64>().angle_between(b.cast::<f64>());
    let got = 2.0 * q.cast::<f64>().xyz().length().atan2(q.cast::<f64>().w.abs());
    prop_assert!((got - want).abs() <= eps::<T>(16.0), "rotation angle {got} vs vector angle {want}");
    Ok(())
}

/// b is a, or −a, or a turned by a small angle (the near-parallel and near-antiparallel cases).
fn from_to_pair() -> BoxedStrategy<(DVec3, DVec3)> {
    prop_oneof![
        2 => (vector(), vector()),
        1 => (vector(), 0.01..100.0f64).prop_map(|(a, s)| (a, a * s)),
        1 => (vector(), 0.01..100.0f64).prop_map(|(a, s)| (a, a * -s)),
        2 => (vector(), unit_vec(), -7.0..-1.0f64, any::<bool>()).prop_map(|(a, axis, e, anti)| {
            // Turn a by 10^e rad about an axis perpendicular to it; flip for antiparallel.
            let perp = axis.cross(a);
            let perp = if perp.length() > 0.0 { perp.normalize() } else { a.any_orthonormal() };
            let b = DQuat::from_axis_angle(perp, 10f64.powf(e)) * a;
            (a, if anti { -b } else { b })
        }),
    ]
    .boxed()
}

/// swing * twist = q; twist is about the axis; swing is about an axis perpendicular to it.
/// Tolerances: 16ε for the product. The twist direction is ill-conditioned when q turns the
/// axis by nearly 180° (the projection (w, v·a) that is normalized is tiny), so the
/// perpendicularity checks are allowed 16ε / |(w, v·a)|: the condition number of that
/// normalization.
fn swing_twist_recomposes<T: Real>(q: DQuat, axis: DVec3) -> Result<(), TestCaseError> {
    let (q, axis) = (cq::<T>(q), cv::<T>(axis).normalize());
    let (swing, twist) = q.swing_twist(axis);
    let back = swing * twist;
    prop_assert!(
        (back.cast::<f64>() - q.cast::<f64>()).max_abs() <= eps::<T>(16.0),
        "swing * twist = {back}, q = {q}"
    );
    let (qd, ad) = (q.cast::<f64>(), axis.cast::<f64>());
    let raw = (qd.w * qd.w + qd.xyz().dot(ad).powi(2)).sqrt();
    let cond = 1.0 + 1.0 / raw.max(1e-300);
    let (sd, td) = (swing.cast::<f64>(), twist.cast::<f64>());
    prop_assert!((td.length() - 1.0).abs() <= eps::<T>(8.0), "twist not unit: {twist}");
    prop_assert!(td.xyz().cross(ad).length() <= eps::<T>(16.0) * cond, "twist {twist} not about {axis:?}");
    prop_assert!(sd.xyz().dot(ad).abs() <= eps::<T>(16.0) * cond, "swing {swing} has a twist part");
    Ok(())
}

/// slerp stays unit (tolerance 8ε), moves at constant angular speed (the angle between two
/// samples is |t₁ − t₂| times the total angle, within 64ε rad: each sample is a few ulps off
/// the arc, and measuring an angle through q̄₁q₂ adds a few more), and hits both ends
/// exactly: slerp(a, b, 0) == a and slerp(a, b, 1) == ±b (every component `==`).
fn slerp_laws<T: Real>(a: DQuat, b: DQuat, t1: f64, t2: f64) -> Result<(), TestCaseError> {
    let (a, b) = (cq::<T>(a), cq::<T>(b));
    let (s1, s2) = (a.slerp(b, T::from_f64(t1)), a.slerp(b, T::from_f64(t2)));
    for s in [s1, s2] {
        prop_assert!((s.cast::<f64>().length() - 1.0).abs() <= eps::<T>(8.0), "|slerp| = {}", s.length());
    }
    let total = angle_f64(a, b);
    let part = angle_f64(s1, s2);
    // t values as rounded to T, so the expected fraction matches what slerp was given.
    let dt = (T::from_f64(t1).to_f64() - T::from_f64(t2).to_f64()).abs();
    prop_assert!((part - dt * total).abs() <= eps::<T>(64.0), "angle {part} vs {dt} × {total}");
    // Exact ends (IEEE equality: a zero component may come back as the other signed zero,
    // e.g. 0·a + 1·(−0) = +0, which is the same number).
    let start = a.slerp(b, T::ZERO);
    prop_assert!(start == a, "slerp(a, b, 0) = {start}, a = {a}");
    let end = a.slerp(b, T::ONE);
    prop_assert!(end == b || end == -b, "slerp(a, b, 1) = {end}, b = {b}");
    Ok(())
}

/// Pairs for slerp: independent, nearly equal (within 1e-9..1e-2 rad) and nearly opposite
/// quaternions (the same rotations on the other hemisphere).
fn slerp_pair() -> BoxedStrategy<(DQuat, DQuat)> {
    prop_oneof![
        2 => (unit_quat(), unit_quat()),
        1 => (unit_quat(), unit_vec(), -9.0..-2.0f64, any::<bool>()).prop_map(|(a, axis, e, neg)| {
            let b = a * DQuat::from_axis_angle(axis, 10f64.powf(e));
            (a, if neg { -b } else { b })
        }),
    ]
    .boxed()
}

// ---------------------------------------------------------------------------------------------
// The proptest entry points: every property in f32 and in f64
// ---------------------------------------------------------------------------------------------

macro_rules! both_precisions {
    ($($name:ident => $prop:ident ( $($arg:ident in $strat:expr),* );)*) => {
        mod f32_props {
            use super::*;
            proptest! {
                #![proptest_config(config())]
                $(#[test] fn $name($($arg in $strat),*) { $prop::<f32>($($arg),*)?; })*
            }
        }
        mod f64_props {
            use super::*;
            proptest! {
                #![proptest_config(config())]
                $(#[test] fn $name($($arg in $strat),*) { $prop::<f64>($($arg),*)?; })*
            }
        }
    };
}

both_precisions! {
    rotation_preserves_length_and_dot => rotation_is_isometry(q in unit_quat(), a in vector(), b in vector());
    product_then_rotate_equals_rotate_twice => composition_is_associative(a in unit_quat(), b in unit_quat(), v in vector());
    matrix_of_product_is_product_of_matrices => matrix_is_homomorphism(a in unit_quat(), b in unit_quat());
    from_mat3_of_to_mat3_is_plus_minus_q => matrix_round_trip(q in unit_quat());
    exp_of_ln_is_identity => exp_inverts_ln(q in unit_quat(), scale_exp in prop_oneof![Just(0.0), -3.0..3.0f64]);
    powf_matches_slerp_from_identity => powf_is_slerp_from_identity(q in unit_quat(), t in param());
    swing_times_twist_is_q => swing_twist_recomposes(q in unit_quat(), axis in prop_oneof![unit_vec(), signed_axis()]);
}

// from_to and the paired slerp take tuple strategies, so they get their own entry points.
macro_rules! pair_props {
    ($($name:ident => $prop:ident ( $strat:expr ) $(, $extra:ident in $es:expr)*;)*) => {
        mod pair_f32 {
            use super::*;
            proptest! {
                #![proptest_config(config())]
                $(#[test] fn $name(pair in $strat $(, $extra in $es)*) { $prop::<f32>(pair.0, pair.1 $(, $extra)*)?; })*
            }
        }
        mod pair_f64 {
            use super::*;
            proptest! {
                #![proptest_config(config())]
                $(#[test] fn $name(pair in $strat $(, $extra in $es)*) { $prop::<f64>(pair.0, pair.1 $(, $extra)*)?; })*
            }
        }
    };
}

pair_props! {
    from_to_rotation_maps_a_parallel_to_b => from_to_maps_a_onto_b(from_to_pair());
    slerp_pairs_unit_constant_speed_exact_ends => slerp_laws(slerp_pair()), t1 in param(), t2 in param();
}

/// The generator is uniform on S³: over 200,000 draws each component has mean 0 and mean
/// square 1/4, and |w| has mean 4/(3π) (density ∝ √(1 − w²) on [−1, 1]); the rotation angle
/// θ = 2 acos|w| has mean π/2 + 2/π (density (1 − cos θ)/π on [0, π]). Tolerances are ~5
/// standard errors.
#[test]
fn uniform_generator_is_uniform_on_s3() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let strategy = uniform_quat();
    let n = 200_000;
    let (mut mean, mut sq, mut abs_w, mut angle) = ([0.0f64; 4], [0.0f64; 4], 0.0, 0.0);
    for _ in 0..n {
        let q = strategy.new_tree(&mut runner).unwrap().current();
        assert!((q.length() - 1.0).abs() < 1e-15);
        for (i, c) in q.to_array().into_iter().enumerate() {
            mean[i] += c / n as f64;
            sq[i] += c * c / n as f64;
        }
        abs_w += q.w.abs() / n as f64;
        angle += q.angle() / n as f64;
    }
    for i in 0..4 {
        assert!(mean[i].abs() < 0.006, "component {i} mean {}", mean[i]);
        assert!((sq[i] - 0.25).abs() < 0.003, "component {i} mean square {}", sq[i]);
    }
    assert!((abs_w - 4.0 / (3.0 * PI)).abs() < 0.003, "E|w| = {abs_w}");
    assert!((angle - (PI / 2.0 + 2.0 / PI)).abs() < 0.01, "E θ = {angle}");
}
