//! Every worked example of the seed paper ("Aplikasi Quaternion pada Rotasi dalam Game Engine"),
//! computed by putar and asserted against the paper's printed numbers where they are right and
//! against the corrected numbers where they are not (errata 1–6 in docs/errata.md).
//!
//! Each test runs in f32 and f64 (generic over `putar::Real`). The paper's numbers are small
//! integers, so sums, products, conjugates and norms are exact in both precisions and are
//! compared with `==`; only results involving √2/2, division by 30 or trigonometry use a
//! tolerance of a few ulps.

use putar::{Matrix3, Quaternion, Real, Vector3};

fn q<T: Real>(w: f64, x: f64, y: f64, z: f64) -> Quaternion<T> {
    Quaternion::from_wxyz(T::from_f64(w), T::from_f64(x), T::from_f64(y), T::from_f64(z))
}

fn v<T: Real>(x: f64, y: f64, z: f64) -> Vector3<T> {
    Vector3::new(T::from_f64(x), T::from_f64(y), T::from_f64(z))
}

/// The paper's q1 = 1 + i2 + j3 + k4.
fn q1<T: Real>() -> Quaternion<T> {
    q(1.0, 2.0, 3.0, 4.0)
}

/// The paper's q2 = 2 − i + j5 − k2.
fn q2<T: Real>() -> Quaternion<T> {
    q(2.0, -1.0, 5.0, -2.0)
}

/// A few ulps of T, for results that are not exactly representable.
fn eps<T: Real>() -> T {
    T::EPSILON * T::from_f64(8.0)
}

fn both(f32_test: fn(), f64_test: fn()) {
    f32_test();
    f64_test();
}

// ---------------------------------------------------------------------------------------------
// II.A.1 — definition and Hamilton's rules (erratum 1)
// ---------------------------------------------------------------------------------------------

fn hamilton_units<T: Real>() {
    let one = q::<T>(1.0, 0.0, 0.0, 0.0);
    let i = q::<T>(0.0, 1.0, 0.0, 0.0);
    let j = q::<T>(0.0, 0.0, 1.0, 0.0);
    let k = q::<T>(0.0, 0.0, 0.0, 1.0);
    // i² = j² = k² = ijk = −1.
    assert_eq!(i * i, -one);
    assert_eq!(j * j, -one);
    assert_eq!(k * k, -one);
    assert_eq!(i * j * k, -one);
    // Erratum 1: the paper lists ij = −k; Hamilton's rule is ij = k and ji = −k.
    assert_eq!(i * j, k);
    assert_ne!(i * j, -k, "ij = −k as printed in the paper would contradict ijk = −1");
    assert_eq!(j * i, -k);
    // The other rules the paper lists are right.
    assert_eq!(j * k, i);
    assert_eq!(k * i, j);
    assert_eq!(k * j, -i);
    assert_eq!(i * k, -j);
}

#[test]
fn erratum_1_hamilton_rule_ij_is_k() {
    both(hamilton_units::<f32>, hamilton_units::<f64>);
}

/// The paper's expanded product of z = a + ib + jc + kd (the equation after Hamilton's rules),
/// written out term by term, is the Hamilton product putar computes.
fn expanded_product<T: Real>() {
    let (a, b) = (q1::<T>(), q2::<T>());
    let (a1, b1, c1, d1) = (a.w, a.x, a.y, a.z);
    let (a2, b2, c2, d2) = (b.w, b.x, b.y, b.z);
    let scalar = a1 * a2 - (b1 * b2 + c1 * c2 + d1 * d2);
    let i = a1 * b2 + a2 * b1 + (c1 * d2 - d1 * c2);
    let j = a1 * c2 + a2 * c1 + (d1 * b2 - b1 * d2);
    let k = a1 * d2 + a2 * d1 + (b1 * c2 - c1 * b2);
    assert_eq!(a * b, Quaternion::from_wxyz(scalar, i, j, k));
}

#[test]
fn paper_ii_a1_expanded_product_formula() {
    both(expanded_product::<f32>, expanded_product::<f64>);
}

/// z1 z2 = s1 s2 − v1·v2 + s1 v2 + s2 v1 + v1 × v2 (the scalar–vector form).
fn scalar_vector_form<T: Real>() {
    for (a, b) in [(q1::<T>(), q2::<T>()), (q2::<T>(), q1::<T>())] {
        let (s1, v1, s2, v2) = (a.w, a.xyz(), b.w, b.xyz());
        let expected = Quaternion::from_scalar_vector(s1 * s2 - v1.dot(v2), v2 * s1 + v1 * s2 + v1.cross(v2));
        assert_eq!(a * b, expected);
    }
}

#[test]
fn paper_ii_a1_scalar_vector_product_form() {
    both(scalar_vector_form::<f32>, scalar_vector_form::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.A.2 — sum and difference
// ---------------------------------------------------------------------------------------------

fn sum<T: Real>() {
    // q1 + q2 = (1+2) + i(2−1) + j(3+5) + k(4−2) = 3 + i + 8j + 2k.
    assert_eq!(q1::<T>() + q2::<T>(), q(3.0, 1.0, 8.0, 2.0));
    // q1 − q2 = −1 + 3i − 2j + 6k (the ± form of the same section).
    assert_eq!(q1::<T>() - q2::<T>(), q(-1.0, 3.0, -2.0, 6.0));
}

#[test]
fn paper_ii_a2_sum_q1_plus_q2() {
    both(sum::<f32>, sum::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.A.3 — product, not commutative
// ---------------------------------------------------------------------------------------------

fn products<T: Real>() {
    let p12 = q1::<T>() * q2::<T>();
    let p21 = q2::<T>() * q1::<T>();
    assert_eq!(p12, q(-3.0, -23.0, 11.0, 19.0), "q1q2 = −3 − 23i + 11j + 19k");
    assert_eq!(p21, q(-3.0, 29.0, 11.0, -7.0), "q2q1 = −3 + 29i + 11j − 7k");
    assert_ne!(p12, p21, "the paper's point: q1q2 ≠ q2q1");
    // The difference is exactly 2 v1 × v2 (the only non-commuting term).
    let c = q1::<T>().xyz().cross(q2::<T>().xyz());
    assert_eq!(p12 - p21, Quaternion::pure(c * T::TWO));
}

#[test]
fn paper_ii_a3_product_q1q2_and_q2q1() {
    both(products::<f32>, products::<f64>);
}

/// The paper's intermediate line q1q2 = −3 + i3 + j11 + k6 − i26 + k13: the s1v2 + s2v1 part
/// and the cross-product part separately.
fn product_intermediate<T: Real>() {
    let (a, b) = (q1::<T>(), q2::<T>());
    let linear = b.xyz() * a.w + a.xyz() * b.w;
    assert_eq!(linear, v(3.0, 11.0, 6.0));
    assert_eq!(a.xyz().cross(b.xyz()), v(-26.0, 0.0, 13.0));
    assert_eq!(a.w * b.w - a.xyz().dot(b.xyz()), T::from_f64(-3.0));
}

#[test]
fn paper_ii_a3_product_intermediate_terms() {
    both(product_intermediate::<f32>, product_intermediate::<f64>);
}

/// The paper writes the q2q1 formula with v1 × v2 again (a typo): the cross term of q2q1 is
/// v2 × v1 = −(v1 × v2).
fn q2q1_formula<T: Real>() {
    let (a, b) = (q1::<T>(), q2::<T>());
    let (s1, v1, s2, v2) = (a.w, a.xyz(), b.w, b.xyz());
    let printed = Quaternion::from_scalar_vector(s1 * s2 - v1.dot(v2), v2 * s1 + v1 * s2 + v1.cross(v2));
    let corrected = Quaternion::from_scalar_vector(s1 * s2 - v1.dot(v2), v2 * s1 + v1 * s2 + v2.cross(v1));
    assert_eq!(b * a, corrected);
    assert_ne!(b * a, printed);
}

#[test]
fn paper_ii_a3_q2q1_uses_v2_cross_v1() {
    both(q2q1_formula::<f32>, q2q1_formula::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.A.4–5 — norm and unit quaternion
// ---------------------------------------------------------------------------------------------

fn norm<T: Real>() {
    let n = q1::<T>().length();
    assert_eq!(q1::<T>().length_squared(), T::from_f64(30.0));
    // sqrt is correctly rounded, so ‖q‖ is exactly the T nearest √30.
    assert_eq!(n, T::from_f64(30.0).sqrt());
    assert!((n.to_f64() - 30f64.sqrt()).abs() <= 30f64.sqrt() * T::EPSILON.to_f64());
}

#[test]
fn paper_ii_a4_norm_is_sqrt_30() {
    both(norm::<f32>, norm::<f64>);
}

fn unit<T: Real>() {
    let u = q1::<T>().normalize();
    let r = T::ONE / T::from_f64(30.0).sqrt();
    assert!(u.abs_diff_eq(q1::<T>() * r, eps::<T>()));
    assert!((u.length() - T::ONE).abs() <= eps::<T>());
    assert!(u.is_normalized());
    assert!(!q1::<T>().is_normalized());
}

#[test]
fn paper_ii_a5_unit_quaternion() {
    both(unit::<f32>, unit::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.A.6 — pure quaternions
// ---------------------------------------------------------------------------------------------

fn pure_product<T: Real>() {
    let (a, b) = (v::<T>(2.0, 3.0, 4.0), v::<T>(-1.0, 5.0, -2.0));
    let (pa, pb) = (Quaternion::pure(a), Quaternion::pure(b));
    assert!(pa.is_pure() && pb.is_pure());
    let p = pa * pb;
    // q1q2 = −(x1x2 + y1y2 + z1z2) + i(y1z2 − y2z1) + j(z1x2 − z2x1) + k(x1y2 − x2y1).
    let expected = Quaternion::from_wxyz(
        -(a.x * b.x + a.y * b.y + a.z * b.z),
        a.y * b.z - b.y * a.z,
        a.z * b.x - b.z * a.x,
        a.x * b.y - b.x * a.y,
    );
    assert_eq!(p, expected);
    assert_eq!(p, q(-5.0, -26.0, 0.0, 13.0));
    // "the product of pure quaternions is not pure".
    assert!(!p.is_pure());
}

#[test]
fn paper_ii_a6_pure_quaternion_product_is_not_pure() {
    both(pure_product::<f32>, pure_product::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.A.7 — conjugate and inverse (erratum 5)
// ---------------------------------------------------------------------------------------------

fn conjugate<T: Real>() {
    assert_eq!(q1::<T>().conjugate(), q(1.0, -2.0, -3.0, -4.0));
    // q q̄ = ‖q‖² (real).
    assert_eq!(q1::<T>() * q1::<T>().conjugate(), q(30.0, 0.0, 0.0, 0.0));
}

#[test]
fn paper_ii_a7_conjugate() {
    both(conjugate::<f32>, conjugate::<f64>);
}

fn inverse<T: Real>() {
    let inv = q1::<T>().inverse();
    let expected = q::<T>(1.0, -2.0, -3.0, -4.0) / T::from_f64(30.0);
    assert!(inv.abs_diff_eq(expected, eps::<T>()), "q⁻¹ = (1 − 2i − 3j − 4k)/30, got {inv}");
    assert!((q1::<T>() * inv).abs_diff_eq(Quaternion::IDENTITY, eps::<T>()));
    assert!((inv * q1::<T>()).abs_diff_eq(Quaternion::IDENTITY, eps::<T>()));
    assert_eq!(q1::<T>().try_inverse().unwrap(), inv);
}

#[test]
fn paper_ii_a7_inverse_is_conjugate_over_30() {
    both(inverse::<f32>, inverse::<f64>);
}

/// Erratum 5: the paper's q⁻¹ = cos(θ/2) − sin(θ/2) û holds for unit quaternions only.
fn inverse_non_unit<T: Real>() {
    let q = q1::<T>();
    // The "unit" formula, i.e. the conjugate, is not the inverse of the non-unit q1…
    let unit_formula = q.conjugate();
    assert!(!(q * unit_formula).abs_diff_eq(Quaternion::IDENTITY, T::from_f64(1.0)));
    assert_eq!((q * unit_formula).w, T::from_f64(30.0));
    // …while the general q̄/‖q‖² is.
    assert!((q * q.inverse()).abs_diff_eq(Quaternion::IDENTITY, eps::<T>()));
    // For a unit quaternion built as cos(θ/2) + sin(θ/2)û, the paper's formula is right.
    let axis = v::<T>(2.0, 3.0, 4.0).normalize();
    let theta = T::from_f64(1.3);
    let r = Quaternion::from_axis_angle(axis, theta);
    let (s, c) = (theta * T::HALF).sin_cos();
    let paper_inverse = Quaternion::from_scalar_vector(c, -(axis * s));
    assert!(r.inverse().abs_diff_eq(paper_inverse, eps::<T>()));
    assert!((r * paper_inverse).abs_diff_eq(Quaternion::IDENTITY, eps::<T>()));
}

#[test]
fn erratum_5_inverse_of_non_unit_quaternion() {
    both(inverse_non_unit::<f32>, inverse_non_unit::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.B — figure 2.1, rotation matrices about x, y, z
// ---------------------------------------------------------------------------------------------

/// Figure 2.1 prints A_X, A_Y, A_Z with +sin above the diagonal in A_X: the row-vector (v A)
/// form. They are the transposes of putar's column-vector matrices of the same angle.
fn figure_2_1<T: Real>() {
    let a = T::from_f64(0.7);
    let (s, c) = a.sin_cos();
    let (o, l) = (T::ZERO, T::ONE);
    let ax = Matrix3::from_rows([[l, o, o], [o, c, s], [o, -s, c]]);
    let ay = Matrix3::from_rows([[c, o, -s], [o, l, o], [s, o, c]]);
    let az = Matrix3::from_rows([[c, s, o], [-s, c, o], [o, o, l]]);
    let tol = eps::<T>();
    assert!(Quaternion::from_rotation_x(a).to_mat3().abs_diff_eq(ax.transpose(), tol));
    assert!(Quaternion::from_rotation_y(a).to_mat3().abs_diff_eq(ay.transpose(), tol));
    assert!(Quaternion::from_rotation_z(a).to_mat3().abs_diff_eq(az.transpose(), tol));
    // And as printed (not transposed) they are the opposite rotation for column vectors.
    assert!(Quaternion::from_rotation_x(-a).to_mat3().abs_diff_eq(ax, tol));
    assert!(Quaternion::from_rotation_y(-a).to_mat3().abs_diff_eq(ay, tol));
    assert!(Quaternion::from_rotation_z(-a).to_mat3().abs_diff_eq(az, tol));
}

#[test]
fn paper_figure_2_1_axis_matrices_are_row_vector_form() {
    both(figure_2_1::<f32>, figure_2_1::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.C.1 — rotating (0, 1, 1) by 90° about j (erratum 2)
// ---------------------------------------------------------------------------------------------

fn rotation_example<T: Real>() {
    let h = T::from_f64(0.5).sqrt(); // √2/2
    let tol = eps::<T>();
    let rot = Quaternion::from_axis_angle(Vector3::Y, T::FRAC_PI_2);
    // q = cos 45° + sin 45° j = √2/2 (1 + j).
    assert!(rot.abs_diff_eq(Quaternion::from_wxyz(h, T::ZERO, h, T::ZERO), tol));
    assert!(rot.inverse().abs_diff_eq(Quaternion::from_wxyz(h, T::ZERO, -h, T::ZERO), tol));
    // p = 0 + 0i + j + k: the paper computes with (0, 1, 1) although it says P(0, 0, 1).
    let p = Quaternion::pure(v::<T>(0.0, 1.0, 1.0));
    // The paper's first step (it is q p, though labelled "pq"): √2/2 (−1 + i + j + k).
    let qp = rot * p;
    assert!(qp.abs_diff_eq(q::<T>(-1.0, 1.0, 1.0, 1.0) * h, tol));
    // (q p) q⁻¹ = 0 + i + j + 0k.
    let p_rot = qp * rot.inverse();
    assert!(p_rot.abs_diff_eq(q(0.0, 1.0, 1.0, 0.0), tol), "got {p_rot}");
    // The same through every rotation path putar has.
    let expected = v::<T>(1.0, 1.0, 0.0);
    assert!(rot.rotate(v(0.0, 1.0, 1.0)).abs_diff_eq(expected, tol));
    assert!((rot * v::<T>(0.0, 1.0, 1.0)).abs_diff_eq(expected, tol));
    assert!(rot.sandwich(v(0.0, 1.0, 1.0)).abs_diff_eq(expected, tol));
    assert!((rot.to_mat3() * v::<T>(0.0, 1.0, 1.0)).abs_diff_eq(expected, tol));
    // Erratum 2: the stated P = (0, 0, 1) lands on (1, 0, 0), not (1, 1, 0).
    let stated = rot * v::<T>(0.0, 0.0, 1.0);
    assert!(stated.abs_diff_eq(v(1.0, 0.0, 0.0), tol), "got {stated:?}");
    assert!(!stated.abs_diff_eq(v(1.0, 1.0, 0.0), T::from_f64(0.5)));
    assert!(rot.sandwich(v(0.0, 0.0, 1.0)).abs_diff_eq(v(1.0, 0.0, 0.0), tol));
}

#[test]
fn erratum_2_paper_ii_c1_rotation_90_about_j() {
    both(rotation_example::<f32>, rotation_example::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.C.3 — concatenation q_net = q3 q2 q1
// ---------------------------------------------------------------------------------------------

fn concatenation<T: Real>() {
    let r1 = Quaternion::<T>::from_rotation_x(T::from_f64(0.4));
    let r2 = Quaternion::<T>::from_axis_angle(v::<T>(1.0, 2.0, 2.0) / T::from_f64(3.0), T::from_f64(1.1));
    let r3 = Quaternion::<T>::from_rotation_z(T::from_f64(-2.2));
    let p = v::<T>(0.3, -1.2, 2.5);
    let net = r3 * r2 * r1;
    let tol = eps::<T>() * T::from_f64(4.0);
    // v' = q3 q2 q1 v q1⁻¹ q2⁻¹ q3⁻¹ = q_net v q_net⁻¹: q1 is applied first.
    let step_by_step = r3 * (r2 * (r1 * p));
    assert!((net * p).abs_diff_eq(step_by_step, tol));
    let sandwiches = r3.sandwich(r2.sandwich(r1.sandwich(p)));
    assert!((net * p).abs_diff_eq(sandwiches, tol));
    // q_net⁻¹ = q1⁻¹ q2⁻¹ q3⁻¹.
    let inv = r1.inverse() * r2.inverse() * r3.inverse();
    assert!(net.inverse().abs_diff_eq(inv, tol));
    // The order matters: q1 q2 q3 is a different rotation here.
    assert!(!(r1 * r2 * r3).rotation_eq(net, T::from_f64(1e-3)));
    // Matrices concatenate the same way.
    let m = r3.to_mat3() * r2.to_mat3() * r1.to_mat3();
    assert!(m.abs_diff_eq(net.to_mat3(), tol));
}

#[test]
fn paper_ii_c3_concatenation_q3_q2_q1() {
    both(concatenation::<f32>, concatenation::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.C.4a — quaternion → matrix table (erratum 3)
// ---------------------------------------------------------------------------------------------

/// The paper's table, rows as printed, with row 1 column 3 either as printed (`2x − 2yw`) or
/// corrected (`2xz − 2yw`).
fn paper_table<T: Real>(q: Quaternion<T>, corrected: bool) -> [[T; 3]; 3] {
    let (w, x, y, z) = (q.w, q.x, q.y, q.z);
    let two = T::TWO;
    let e13 = if corrected { two * x * z - two * y * w } else { two * x - two * y * w };
    [
        [T::ONE - two * y * y - two * z * z, two * x * y + two * z * w, e13],
        [two * x * y - two * z * w, T::ONE - two * x * x - two * z * z, two * y * z + two * x * w],
        [two * x * z + two * y * w, two * y * z - two * x * w, T::ONE - two * x * x - two * y * y],
    ]
}

fn table_rotations<T: Real>() -> Vec<Quaternion<T>> {
    vec![
        Quaternion::from_axis_angle(v::<T>(2.0, 3.0, 6.0) / T::from_f64(7.0), T::from_f64(0.9)),
        Quaternion::from_axis_angle(Vector3::Y, T::FRAC_PI_2),
        q::<T>(0.5, -0.5, 0.5, 0.5),
        q1::<T>().normalize(),
        q2::<T>().normalize(),
    ]
}

fn matrix_table<T: Real>() {
    let tol = eps::<T>();
    for r in table_rotations::<T>() {
        let table = Matrix3::from_rows(paper_table(r, true));
        // The corrected table is the transpose of the column-vector matrix…
        assert!(table.abs_diff_eq(r.to_mat3().transpose(), tol), "{r}");
        // …so a row vector times the table rotates like q p q⁻¹.
        let p = v::<T>(0.3, -1.2, 2.5);
        let row_times_table = table.transpose() * p; // (p M)ᵀ = Mᵀ pᵀ
        assert!(row_times_table.abs_diff_eq(r * p, tol * T::from_f64(4.0)));
        // Used directly as a column-vector matrix it is the inverse rotation.
        assert!((table * p).abs_diff_eq(r.inverse_rotate(p), tol * T::from_f64(4.0)));
    }
    // Erratum 3: the printed entry 2x − 2yw is wrong whenever x(1 − z) ≠ 0.
    let r = table_rotations::<T>()[0];
    let printed = paper_table(r, false)[0][2];
    let right = r.to_mat3().get(2, 0); // row 1 col 3 of the transpose
    assert!((printed - right).abs() > T::from_f64(0.1), "printed {printed} vs {right}");
    let printed_m = Matrix3::from_rows(paper_table(r, false));
    assert!(printed_m.orthonormality_error() > T::from_f64(0.1), "the printed table is not a rotation");
}

#[test]
fn erratum_3_paper_ii_c4a_quaternion_to_matrix_table() {
    both(matrix_table::<f32>, matrix_table::<f64>);
}

/// Both directions on the 90° example: q → matrix → q.
fn matrix_both_ways<T: Real>() {
    let rot = Quaternion::<T>::from_axis_angle(Vector3::Y, T::FRAC_PI_2);
    let m = rot.to_mat3();
    let tol = eps::<T>();
    let (o, l) = (T::ZERO, T::ONE);
    let expected = Matrix3::from_rows([[o, o, l], [o, l, o], [-l, o, o]]);
    assert!(m.abs_diff_eq(expected, tol));
    assert!(Quaternion::from_mat3(&m).abs_diff_eq(rot, tol));
    assert!(Quaternion::from_mat3(&expected).abs_diff_eq(rot, tol));
    for r in table_rotations::<T>() {
        let back = Quaternion::from_mat3(&r.to_mat3());
        assert!(back.rotation_eq(r, T::from_f64(16.0).sqrt() * T::EPSILON.sqrt()));
        assert!(back.abs_diff_eq(r, tol) || back.abs_diff_eq(-r, tol));
    }
}

#[test]
fn paper_ii_c4_matrix_conversion_both_ways() {
    both(matrix_both_ways::<f32>, matrix_both_ways::<f64>);
}

// ---------------------------------------------------------------------------------------------
// II.C.4b — MatToQuat (erratum 4)
// ---------------------------------------------------------------------------------------------

/// The paper's `MatToQuat`, transcribed: `m` is in the paper's row-vector layout (the table,
/// i.e. m[i][j] is row i column j of the transpose of putar's matrix). `printed` selects the
/// paper's w line `q[3] = (m[i][k] − m[k][i]) * s` instead of the correct
/// `q[3] = (m[j][k] − m[k][j]) * s`.
fn mat_to_quat_paper<T: Real>(m: [[T; 3]; 3], printed: bool) -> Quaternion<T> {
    let nxt = [1usize, 2, 0];
    let tr = m[0][0] + m[1][1] + m[2][2];
    if tr > T::ZERO {
        let s = (tr + T::ONE).sqrt();
        let w = s / T::TWO;
        let s = T::HALF / s;
        Quaternion::from_xyzw((m[1][2] - m[2][1]) * s, (m[2][0] - m[0][2]) * s, (m[0][1] - m[1][0]) * s, w)
    } else {
        let mut i = 0;
        if m[1][1] > m[0][0] {
            i = 1;
        }
        if m[2][2] > m[i][i] {
            i = 2;
        }
        let j = nxt[i];
        let k = nxt[j];
        let mut s = ((m[i][i] - (m[j][j] + m[k][k])) + T::ONE).sqrt();
        let mut qv = [T::ZERO; 4];
        qv[i] = s * T::HALF;
        if s != T::ZERO {
            s = T::HALF / s;
        }
        qv[3] = if printed { (m[i][k] - m[k][i]) * s } else { (m[j][k] - m[k][j]) * s };
        qv[j] = (m[i][j] + m[j][i]) * s;
        qv[k] = (m[i][k] + m[k][i]) * s;
        Quaternion::from_array(qv)
    }
}

fn paper_layout<T: Real>(r: Quaternion<T>) -> [[T; 3]; 3] {
    r.to_mat3().transpose().to_rows()
}

fn erratum_4<T: Real>() {
    let tol = eps::<T>() * T::from_f64(4.0);
    // Trace > 0: both versions agree with putar (the faulty line is not reached).
    let small = Quaternion::from_axis_angle(v::<T>(2.0, 3.0, 6.0) / T::from_f64(7.0), T::from_f64(0.9));
    for printed in [false, true] {
        let back = mat_to_quat_paper(paper_layout(small), printed);
        assert!(back.abs_diff_eq(small, tol));
    }
    // Trace ≤ 0 (a 2.5 rad turn: trace = 1 + 2 cos 2.5 < 0): the corrected line gives the
    // right quaternion, the printed one a wrong w.
    let big = Quaternion::from_axis_angle(v::<T>(2.0, 3.0, 6.0) / T::from_f64(7.0), T::from_f64(2.5));
    assert!(big.to_mat3().trace() <= T::ZERO);
    let fixed = mat_to_quat_paper(paper_layout(big), false);
    assert!(fixed.rotation_eq(big, T::from_f64(1e-5)), "corrected MatToQuat gave {fixed}, want ±{big}");
    let from_mat3 = Quaternion::from_mat3(&big.to_mat3());
    assert!(fixed.abs_diff_eq(from_mat3, tol) || fixed.abs_diff_eq(-from_mat3, tol));
    let wrong = mat_to_quat_paper(paper_layout(big), true);
    assert!((wrong.w.abs() - big.w.abs()).abs() > T::from_f64(0.05), "printed w {} vs {}", wrong.w, big.w);
    assert!(!wrong.rotation_eq(big, T::from_f64(0.01)));
    // Over a sweep of trace ≤ 0 rotations the corrected version is always right and the
    // printed one almost never is (it is right only where the two w terms happen to agree).
    let mut n = 0;
    let mut printed_wrong = 0;
    for a in 0..40 {
        for b in 0..12 {
            let angle = T::from_f64(2.2 + 0.94 * (a as f64) / 39.0); // 2.2 .. 3.14
            let phi = T::from_f64(b as f64 * 0.5);
            let axis = v::<T>(phi.cos().to_f64() * 0.8, phi.sin().to_f64() * 0.8, 0.6);
            let r = Quaternion::from_axis_angle(axis.normalize(), angle);
            if r.to_mat3().trace() > T::ZERO {
                continue;
            }
            n += 1;
            let fixed = mat_to_quat_paper(paper_layout(r), false);
            assert!(fixed.rotation_eq(r, T::from_f64(1e-4)), "{r}: corrected gave {fixed}");
            if !mat_to_quat_paper(paper_layout(r), true).rotation_eq(r, T::from_f64(1e-3)) {
                printed_wrong += 1;
            }
        }
    }
    assert!(n > 300);
    assert!(printed_wrong * 10 > n * 9, "printed MatToQuat wrong in only {printed_wrong} of {n}");
    // The exact 180° turns: putar's Shepperd branch returns them exactly.
    for (axis, expect) in [
        (Vector3::X, q::<T>(0.0, 1.0, 0.0, 0.0)),
        (Vector3::Y, q::<T>(0.0, 0.0, 1.0, 0.0)),
        (Vector3::Z, q::<T>(0.0, 0.0, 0.0, 1.0)),
    ] {
        let m = Matrix3::from_diagonal(axis * T::TWO - Vector3::ONE);
        assert_eq!(Quaternion::from_mat3(&m), expect);
        assert_eq!(mat_to_quat_paper(m.transpose().to_rows(), false), expect);
    }
}

#[test]
fn erratum_4_mat_to_quat_w_term() {
    both(erratum_4::<f32>, erratum_4::<f64>);
}

// ---------------------------------------------------------------------------------------------
// III — slerp (erratum 6) and its equivalent forms
// ---------------------------------------------------------------------------------------------

/// The paper's SLERP(p, q, β) = w_p p + w_q q with the weights it leaves out (erratum 6):
/// w_p = sin((1−β)θ)/sin θ, w_q = sin(βθ)/sin θ, cos θ = p·q.
fn paper_slerp<T: Real>(p: Quaternion<T>, q: Quaternion<T>, beta: T) -> Quaternion<T> {
    let theta = p.dot(q).acos();
    let wp = ((T::ONE - beta) * theta).sin() / theta.sin();
    let wq = (beta * theta).sin() / theta.sin();
    p * wp + q * wq
}

fn slerp_pairs<T: Real>() -> Vec<(Quaternion<T>, Quaternion<T>)> {
    let a = Quaternion::from_axis_angle(v::<T>(2.0, 3.0, 6.0) / T::from_f64(7.0), T::from_f64(0.9));
    let b = Quaternion::from_axis_angle(v::<T>(-1.0, 4.0, 8.0) / T::from_f64(9.0), T::from_f64(-1.7));
    let c = q1::<T>().normalize();
    let d = q2::<T>().normalize();
    vec![(a, b), (c, d), (Quaternion::IDENTITY, a), (b, c)]
}

fn erratum_6<T: Real>() {
    let tol = eps::<T>() * T::from_f64(16.0);
    for (p, q) in slerp_pairs::<T>() {
        // Put q on p's hemisphere: the paper's formula assumes θ is the short arc.
        let q = if p.dot(q) < T::ZERO { -q } else { q };
        for i in 0..=8 {
            let beta = T::from_f64(i as f64 / 8.0);
            let s = p.slerp(q, beta);
            assert!(s.abs_diff_eq(paper_slerp(p, q, beta), tol), "β = {beta}");
            // The weights keep the result unit, which (1 − β, β) would not.
            assert!((s.length() - T::ONE).abs() <= tol);
        }
        let mid_lerp = p.lerp(q, T::HALF);
        assert!((mid_lerp.length() - T::ONE).abs() > T::from_f64(1e-3));
    }
}

#[test]
fn erratum_6_slerp_weights() {
    both(erratum_6::<f32>, erratum_6::<f64>);
}

/// Slerp(q0, q1, t) = q0 (q0⁻¹ q1)ᵗ = q1 (q1⁻¹ q0)¹⁻ᵗ = (q0 q1⁻¹)¹⁻ᵗ q1 = (q1 q0⁻¹)ᵗ q0.
fn slerp_forms<T: Real>() {
    let tol = T::from_f64(if core::mem::size_of::<T>() == 4 { 2e-6 } else { 1e-14 });
    for (q0, q1) in slerp_pairs::<T>() {
        // The forms follow the arc q1 is on: with q0·q1 < 0 they go the long way, which is
        // slerp_long; on the same hemisphere they are slerp.
        for (q1, long) in [(q1, q0.dot(q1) < T::ZERO), (if q0.dot(q1) < T::ZERO { -q1 } else { q1 }, false)] {
            for i in 0..=10 {
                let t = T::from_f64(i as f64 / 10.0);
                let reference = if long { q0.slerp_long(q1, t) } else { q0.slerp(q1, t) };
                let one_t = T::ONE - t;
                let forms = [
                    q0 * (q0.inverse() * q1).powf(t),
                    q1 * (q1.inverse() * q0).powf(one_t),
                    (q0 * q1.inverse()).powf(one_t) * q1,
                    (q1 * q0.inverse()).powf(t) * q0,
                ];
                for (n, f) in forms.iter().enumerate() {
                    assert!(
                        f.abs_diff_eq(reference, tol),
                        "form {n} at t = {t}: {f} vs {reference} (long = {long})"
                    );
                }
            }
        }
    }
}

#[test]
fn paper_iii_b_equivalent_slerp_forms() {
    both(slerp_forms::<f32>, slerp_forms::<f64>);
}

/// Slerp's endpoints: β = 0 gives p and β = 1 gives q (as the paper's 0 ≤ β ≤ 1 implies).
fn slerp_ends<T: Real>() {
    for (p, q) in slerp_pairs::<T>() {
        assert_eq!(p.slerp(q, T::ZERO), p);
        let end = p.slerp(q, T::ONE);
        assert!(end == q || end == -q, "{end} vs ±{q}");
    }
}

#[test]
fn paper_iii_a_slerp_endpoints() {
    both(slerp_ends::<f32>, slerp_ends::<f64>);
}

// ---------------------------------------------------------------------------------------------
// Notation — Display prints the paper's `w + xi + yj + zk`
// ---------------------------------------------------------------------------------------------

#[test]
fn display_uses_paper_notation() {
    assert_eq!(format!("{}", q1::<f64>() * q2::<f64>()), "-3 - 23i + 11j + 19k");
    assert_eq!(format!("{}", q2::<f32>() * q1::<f32>()), "-3 + 29i + 11j - 7k");
    assert_eq!(format!("{}", q1::<f64>() + q2::<f64>()), "3 + 1i + 8j + 2k");
    assert_eq!(format!("{}", q1::<f32>().conjugate()), "1 - 2i - 3j - 4k");
    assert_eq!(format!("{:.3}", q1::<f64>().inverse()), "0.033 - 0.067i - 0.100j - 0.133k");
    assert_eq!(format!("{}", putar::Quat::IDENTITY), "1 + 0i + 0j + 0k");
}

// ---------------------------------------------------------------------------------------------
// III.C — the game-engine functions the paper lists (Unity's Quaternion, Unreal's FQuat)
// ---------------------------------------------------------------------------------------------

fn engine_functions<T: Real>() {
    let tol = eps::<T>() * T::from_f64(4.0);
    let q = Quaternion::<T>::from_axis_angle(v::<T>(2.0, 3.0, 6.0) / T::from_f64(7.0), T::from_f64(0.9));
    let p = v::<T>(0.3, -1.2, 2.5);
    // Quaternion.identity leaves every vector alone.
    assert_eq!(Quaternion::<T>::IDENTITY * p, p);
    // FQuat::GetAxisX/Y/Z are the images of the unit axes: the matrix columns.
    let m = q.to_mat3();
    assert!(q.axis_x().abs_diff_eq(m.col(0), tol) && q.axis_x().abs_diff_eq(q * Vector3::X, tol));
    assert!(q.axis_y().abs_diff_eq(m.col(1), tol) && q.axis_y().abs_diff_eq(q * Vector3::Y, tol));
    assert!(q.axis_z().abs_diff_eq(m.col(2), tol) && q.axis_z().abs_diff_eq(q * Vector3::Z, tol));
    // FQuat::Inverse of a unit quaternion is its conjugate; Normalized is q/‖q‖.
    assert!(q.inverse().abs_diff_eq(q.conjugate(), tol));
    assert!((q1::<T>() * T::from_f64(3.0)).normalize().abs_diff_eq(q1::<T>().normalize(), tol));
    // Quaternion.Angle: the angle of the rotation between them (±q alike).
    let a = Quaternion::<T>::from_rotation_y(T::from_f64(0.25));
    let b = Quaternion::<T>::from_rotation_y(T::from_f64(1.0));
    assert!((a.angle_between(b) - T::from_f64(0.75)).abs() <= tol);
    assert!((a.angle_between(-b) - T::from_f64(0.75)).abs() <= tol);
    // Quaternion.FromToRotation turns the first direction onto the second.
    let (from, to) = (v::<T>(1.0, 2.0, -1.0), v::<T>(-3.0, 0.5, 2.0));
    let ft = Quaternion::from_to_rotation(from, to);
    assert!((ft * from.normalize()).abs_diff_eq(to.normalize(), tol));
    // Quaternion.LookRotation: +Z onto forward, +Y towards up.
    let (forward, up) = (v::<T>(1.0, 0.0, 1.0), Vector3::Y);
    let look = Quaternion::look_rotation(forward, up);
    assert!((look * Vector3::Z).abs_diff_eq(forward.normalize(), tol));
    let new_up = look * Vector3::Y;
    assert!(new_up.dot(forward).abs() <= tol && new_up.dot(up) > T::from_f64(0.99));
    // Quaternion.Slerp / FQuat::Slerp: half way between a and b is the mean angle.
    assert!(a.slerp(b, T::HALF).abs_diff_eq(Quaternion::from_rotation_y(T::from_f64(0.625)), tol));
}

#[test]
fn paper_iii_c_game_engine_functions() {
    both(engine_functions::<f32>, engine_functions::<f64>);
}
