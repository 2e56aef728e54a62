//! A tour of the seed paper ("Aplikasi Quaternion pada Rotasi dalam Game Engine"), section by
//! section: each worked example computed by putar and printed next to the number the paper
//! prints, with the paper's mistakes flagged (docs/errata.md), ending with a slerp camera sweep.
//!
//! Run with `make demo` or `cargo run --release -p putar --example tour`.

use putar::camera::ThirdPersonCamera;
use putar::{DMat3, DQuat, DVec3, Quat, Vec3};
use std::f64::consts::FRAC_PI_2;

fn section(title: &str) {
    println!();
    println!("{title}");
    println!("{}", "─".repeat(title.chars().count()));
}

/// One line: what, putar's value, the paper's printed value, and whether they agree.
fn row(what: &str, putar: impl std::fmt::Display, paper: &str, agrees: bool) {
    let mark = if agrees { "ok" } else { "DIFFERS (see erratum)" };
    let putar = putar.to_string(); // Display of a quaternion ignores width; pad the string
    println!("  {what:<27} putar: {putar:<44} paper: {paper:<28} {mark}");
}

fn erratum(n: u32, text: &str) {
    println!("  ⚠ ERRATUM {n}: {text}");
}

fn vec_str(v: DVec3) -> String {
    format!("({:.4}, {:.4}, {:.4})", v.x, v.y, v.z)
}

/// The paper's `MatToQuat` as printed (m in its row-vector layout), with the faulty
/// `q[3] = (m[i][k] − m[k][i]) * s` line, to show what it returns.
fn paper_mat_to_quat_as_printed(m: [[f64; 3]; 3]) -> DQuat {
    let nxt = [1usize, 2, 0];
    let tr = m[0][0] + m[1][1] + m[2][2];
    if tr > 0.0 {
        let s = (tr + 1.0).sqrt();
        let w = s / 2.0;
        let s = 0.5 / s;
        return DQuat::from_xyzw(
            (m[1][2] - m[2][1]) * s,
            (m[2][0] - m[0][2]) * s,
            (m[0][1] - m[1][0]) * s,
            w,
        );
    }
    let mut i = 0;
    if m[1][1] > m[0][0] {
        i = 1;
    }
    if m[2][2] > m[i][i] {
        i = 2;
    }
    let (j, k) = (nxt[i], nxt[nxt[i]]);
    let mut s = ((m[i][i] - (m[j][j] + m[k][k])) + 1.0).sqrt();
    let mut q = [0.0; 4];
    q[i] = s * 0.5;
    if s != 0.0 {
        s = 0.5 / s;
    }
    q[3] = (m[i][k] - m[k][i]) * s; // as printed
    q[j] = (m[i][j] + m[j][i]) * s;
    q[k] = (m[i][k] + m[k][i]) * s;
    DQuat::from_array(q)
}

fn main() {
    println!("putar — a tour of “Aplikasi Quaternion pada Rotasi dalam Game Engine”");
    println!("Every number below is computed by putar; “paper” is what the paper prints.");

    let q1 = DQuat::from_wxyz(1.0, 2.0, 3.0, 4.0);
    let q2 = DQuat::from_wxyz(2.0, -1.0, 5.0, -2.0);
    let (one, i, j, k) = (
        DQuat::IDENTITY,
        DQuat::from_wxyz(0.0, 1.0, 0.0, 0.0),
        DQuat::from_wxyz(0.0, 0.0, 1.0, 0.0),
        DQuat::from_wxyz(0.0, 0.0, 0.0, 1.0),
    );

    section("II.A.1  Definition: Hamilton's rules");
    row("i² = j² = k²", i * i, "-1", i * i == -one && j * j == -one && k * k == -one);
    row("ijk", i * j * k, "(−1, implied)", i * j * k == -one);
    row("ij", i * j, "-k", i * j == -k);
    row("ji", j * i, "-k", j * i == -k);
    row("jk, ki", format!("{} ; {}", j * k, k * i), "i ; j", j * k == i && k * i == j);
    erratum(
        1,
        "the paper lists ij = −k; Hamilton's rule is ij = k (ji = −k). Its worked products below are right.",
    );

    section("II.A.2  Sum");
    let sum = q1 + q2;
    row("q1 + q2", sum, "3 + i + 8j + 2k", sum == DQuat::from_wxyz(3.0, 1.0, 8.0, 2.0));

    section("II.A.3  Product (not commutative)");
    let p12 = q1 * q2;
    let p21 = q2 * q1;
    row("q1 q2", p12, "-3 - 23i + 11j + 19k", p12 == DQuat::from_wxyz(-3.0, -23.0, 11.0, 19.0));
    row("q2 q1", p21, "-3 + 29i + 11j - 7k", p21 == DQuat::from_wxyz(-3.0, 29.0, 11.0, -7.0));
    row("q1 q2 ≠ q2 q1", p12 != p21, "true", p12 != p21);
    println!("  note: the paper's q2q1 formula repeats v1 × v2; the cross term of q2q1 is v2 × v1.");

    section("II.A.4–5  Norm and unit quaternion");
    row("‖q1‖", format!("{:.15}", q1.length()), "√30 = 5.477225575051661", q1.length() == 30f64.sqrt());
    let u = q1.normalize();
    row("q1 / ‖q1‖", format!("{u:.4}"), "(1 + 2i + 3j + 4k)/√30", (u.length() - 1.0).abs() < 1e-15);

    section("II.A.6  Pure quaternions");
    let pp = DQuat::pure(q1.xyz()) * DQuat::pure(q2.xyz());
    row("(2i+3j+4k)(−i+5j−2k)", pp, "not pure", !pp.is_pure());

    section("II.A.7  Conjugate and inverse");
    row(
        "conj(q1)",
        q1.conjugate(),
        "1 - 2i - 3j - 4k",
        q1.conjugate() == DQuat::from_wxyz(1.0, -2.0, -3.0, -4.0),
    );
    let inv = q1.inverse();
    let paper_inv = DQuat::from_wxyz(1.0, -2.0, -3.0, -4.0) / 30.0;
    row("q1⁻¹", format!("{inv:.5}"), "(1 - 2i - 3j - 4k)/30", inv.abs_diff_eq(paper_inv, 1e-16));
    row("q1 q1⁻¹", format!("{:.3}", q1 * inv), "1", (q1 * inv).abs_diff_eq(DQuat::IDENTITY, 1e-15));
    row("q1 conj(q1)  (not 1!)", q1 * q1.conjugate(), "—", true);
    erratum(5, "q⁻¹ = cos(θ/2) − sin(θ/2)û holds for unit q only; in general q⁻¹ = q̄/‖q‖² (as in II.A.7).");

    section("II.B  Figure 2.1: rotation matrices about x, y, z");
    let a = 0.7;
    let (s, c) = f64::sin_cos(a);
    let ax_paper = DMat3::from_rows([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]]);
    let ax_putar = DQuat::from_rotation_x(a).to_mat3();
    row("A_X(0.7) vs to_mat3ᵀ", ax_putar.transpose().abs_diff_eq(ax_paper, 1e-15), "A_X", true);
    println!("  note: the figure's matrices act on row vectors (v A); putar's act on column vectors (M v) and are their transposes.");

    section("II.C.1  Rotating a point: p' = q p q⁻¹, 90° about j");
    let rot = DQuat::from_axis_angle(DVec3::Y, FRAC_PI_2);
    let h = 0.5f64.sqrt();
    row("q", format!("{rot:.4}"), "√2/2 (1 + j)", rot.abs_diff_eq(DQuat::from_wxyz(h, 0.0, h, 0.0), 1e-15));
    let p = DQuat::pure(DVec3::new(0.0, 1.0, 1.0));
    let qp = rot * p;
    row(
        "q p (paper calls it pq)",
        format!("{qp:.4}"),
        "√2/2 (−1 + i + j + k)",
        qp.abs_diff_eq(DQuat::from_wxyz(-h, h, h, h), 1e-15),
    );
    let pr = qp * rot.inverse();
    row(
        "(q p) q⁻¹",
        format!("{pr:.4}"),
        "0 + i + j + 0k",
        pr.abs_diff_eq(DQuat::from_wxyz(0.0, 1.0, 1.0, 0.0), 1e-15),
    );
    let r011 = rot * DVec3::new(0.0, 1.0, 1.0);
    row("rotate (0, 1, 1)", vec_str(r011), "(1, 1, 0)", r011.abs_diff_eq(DVec3::new(1.0, 1.0, 0.0), 1e-15));
    let r001 = rot * DVec3::new(0.0, 0.0, 1.0);
    row("rotate P(0, 0, 1)", vec_str(r001), "(1, 1, 0)", r001.abs_diff_eq(DVec3::new(1.0, 1.0, 0.0), 1e-15));
    erratum(2, "the example states P = (0,0,1) but computes with p = j + k, i.e. (0,1,1). (0,1,1) → (1,1,0) as printed; (0,0,1) → (1,0,0).");

    section("II.C.3  Concatenation: q_net = q3 q2 q1");
    let (r1, r2, r3) =
        (DQuat::from_rotation_x(0.4), DQuat::from_rotation_y(1.1), DQuat::from_rotation_z(-2.2));
    let v = DVec3::new(0.3, -1.2, 2.5);
    let net = r3 * r2 * r1;
    let step = r3 * (r2 * (r1 * v));
    row("q_net v", vec_str(net * v), "= q3(q2(q1 v))", (net * v).abs_diff_eq(step, 1e-14));
    row(
        "q_net⁻¹",
        format!("{:.4}", net.inverse()),
        "= q1⁻¹ q2⁻¹ q3⁻¹",
        net.inverse().abs_diff_eq(r1.inverse() * r2.inverse() * r3.inverse(), 1e-15),
    );
    println!("  putar: `a * b` applies b first, exactly the paper's order.");

    section("II.C.4a  Quaternion → matrix");
    let q = DQuat::from_axis_angle(DVec3::new(2.0, 3.0, 6.0) / 7.0, 0.9);
    let (w, x, y, z) = (q.w, q.x, q.y, q.z);
    let m = q.to_mat3();
    let printed_13 = 2.0 * x - 2.0 * y * w;
    let right_13 = 2.0 * x * z - 2.0 * y * w;
    row("table row 1, col 3", format!("{right_13:.6}"), &format!("2x − 2yw = {printed_13:.6}"), false);
    row("corrected entry = M[2][0]", (m.get(2, 0) - right_13).abs() < 1e-16, "(table is Mᵀ)", true);
    erratum(3, "the entry 2x − 2yw should read 2xz − 2yw; the table is the transpose (row vectors, v M) of putar's M v matrix.");
    let v = DVec3::new(0.3, -1.2, 2.5);
    row("M v == q v", (m * v).abs_diff_eq(q * v, 1e-15), "—", true);

    section("II.C.4b  Matrix → quaternion (MatToQuat)");
    let big = DQuat::from_axis_angle(DVec3::new(2.0, 3.0, 6.0) / 7.0, 2.5);
    let mb = big.to_mat3();
    let back = DQuat::from_mat3(&mb);
    let printed = paper_mat_to_quat_as_printed(mb.transpose().to_rows());
    println!("  a 2.5 rad turn, trace = {:.4} ≤ 0, so the code takes its diagonal branch:", mb.trace());
    row("q", format!("{big:.5}"), "—", true);
    row("from_mat3 (corrected)", format!("{back:.5}"), "—", back.rotation_eq(big, 1e-14));
    row(
        "MatToQuat as printed",
        format!("{printed:.5}"),
        "(the paper's code)",
        printed.rotation_eq(big, 1e-3),
    );
    erratum(4, "q[3] = (m[i][k] − m[k][i])·s must be (m[j][k] − m[k][j])·s; as printed w is wrong whenever the trace is ≤ 0.");
    let half = DMat3::from_diagonal(DVec3::new(-1.0, 1.0, -1.0));
    row(
        "180° about y (trace −1)",
        DQuat::from_mat3(&half),
        "j",
        DQuat::from_mat3(&half) == DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0),
    );

    section("III.A–B  Slerp");
    let qa = DQuat::from_axis_angle(DVec3::new(2.0, 3.0, 6.0) / 7.0, 0.9);
    let qb = DQuat::from_axis_angle(DVec3::new(-1.0, 4.0, 8.0) / 9.0, -1.7);
    let qb = if qa.dot(qb) < 0.0 { -qb } else { qb };
    let theta = qa.dot(qb).acos();
    println!(
        "  SLERP(p, q, β) = w_p p + w_q q with w_p = sin((1−β)θ)/sin θ, w_q = sin(βθ)/sin θ, cos θ = p·q"
    );
    erratum(6, "the paper never gives w_p and w_q; the weights above are the standard ones (Shoemake).");
    for beta in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let s = qa.slerp(qb, beta);
        let wp = ((1.0 - beta) * theta).sin() / theta.sin();
        let wq = (beta * theta).sin() / theta.sin();
        let forms = [
            qa * (qa.inverse() * qb).powf(beta),
            qb * (qb.inverse() * qa).powf(1.0 - beta),
            (qa * qb.inverse()).powf(1.0 - beta) * qb,
            (qb * qa.inverse()).powf(beta) * qa,
        ];
        let worst = forms.iter().map(|f| (*f - s).max_abs()).fold(0.0, f64::max);
        let weights = (qa * wp + qb * wq - s).max_abs();
        row(
            &format!("β = {beta:.2}"),
            format!("{s:.4}"),
            &format!("4 forms Δ {worst:.0e}, w Δ {weights:.0e}"),
            worst < 1e-14 && weights < 1e-15,
        );
    }
    println!("  the forms q0(q0⁻¹q1)ᵗ = q1(q1⁻¹q0)¹⁻ᵗ = (q0q1⁻¹)¹⁻ᵗq1 = (q1q0⁻¹)ᵗq0 all equal slerp once q1 is on q0's hemisphere.");

    section("III.C  Game-engine functions (Unity, Unreal)");
    let look = Quat::look_rotation(Vec3::new(1.0, 0.0, 1.0), Vec3::Y);
    println!(
        "  Quaternion.LookRotation((1,0,1), up)   = {look:.4}  (forward {})",
        vec_str((look * Vec3::Z).cast())
    );
    let ft = Quat::from_to_rotation(Vec3::X, Vec3::Y);
    println!("  Quaternion.FromToRotation(x, y)        = {ft:.4}");
    println!(
        "  Quaternion.Angle(identity, that)       = {:.4}°",
        Quat::IDENTITY.angle_between(ft).to_degrees()
    );
    println!(
        "  FQuat::GetAxisX / GetAxisY             = {} / {}",
        vec_str(ft.axis_x().cast()),
        vec_str(ft.axis_y().cast())
    );
    println!("  Quaternion.identity                    = {}", Quat::IDENTITY);

    section("Slerp camera sweep (the paper's third-person camera, figure 3.1's red line)");
    // putar::camera::ThirdPersonCamera orbits the character at a fixed distance and swings,
    // frame-rate independently, along the slerp arc to look at one marker, then another.
    let character = DVec3::new(0.0, 1.0, 0.0);
    let distance = 5.0;
    let markers = [("marker A", DVec3::new(6.0, 0.0, -4.0)), ("marker B", DVec3::new(-5.0, 3.0, 2.0))];
    let mut camera = ThirdPersonCamera::new(character, distance);
    camera.set_yaw_pitch(0.0, -0.35);
    camera.snap();
    println!(
        "  character at {}, orbit distance {distance}, half-life {} s, stepped at 60 Hz",
        vec_str(character),
        camera.half_life()
    );
    let mut svg_arcs = Vec::new();
    for (name, point) in markers {
        camera.look_at(point);
        let total = camera.orientation().angle_between(camera.desired_orientation());
        println!("  look at {name} {}: swing of {:.2}°", vec_str(point), total.to_degrees());
        println!(
            "  {:>6}  {:>32}  {:>28}  {:>8}  {:>10}",
            "time s", "orientation", "camera position", "|p−c|", "to go °"
        );
        let arc = camera.arc_positions(48);
        let naive = camera.euler_arc_positions(48);
        let mut trail = vec![camera.position()];
        for frame in 0..=60 {
            if frame % 6 == 0 {
                let q = camera.orientation();
                let pos = camera.position();
                println!(
                    "  {:>6.2}  {:>32}  {:>28}  {:>8.4}  {:>10.3}",
                    frame as f64 / 60.0,
                    format!("{q:.4}"),
                    vec_str(pos),
                    (pos - character).length(),
                    q.angle_between(camera.desired_orientation()).to_degrees()
                );
            }
            camera.update(1.0 / 60.0);
            trail.push(camera.position());
        }
        svg_arcs.push((name, point, arc, naive, trail));
    }
    println!(
        "  the camera stays on the sphere of radius {distance} (|p−c| column) and follows the slerp arc;"
    );
    let svg_path = write_camera_svg(character, &svg_arcs);
    match svg_path {
        Ok(path) => {
            println!("  the arcs are drawn in {path} (top view: red slerp arc, cyan naive Euler path)")
        }
        Err(e) => println!("  could not write the SVG picture: {e}"),
    }
    println!();
    println!("Errata: docs/errata.md. Tests: crates/putar/tests/paper.rs asserts every line above.");
}

type SwingPicture = (&'static str, DVec3, Vec<DVec3>, Vec<DVec3>, Vec<DVec3>);

/// Draws the swings seen from above (x right, z down the page), like the paper's figure 3.1:
/// the slerp arc in red, the naive Euler path in cyan, the frames the camera actually took as
/// dots. Returns the file written under the Cargo target directory.
fn write_camera_svg(character: DVec3, swings: &[SwingPicture]) -> std::io::Result<String> {
    use std::fmt::Write as _;
    let (size, scale) = (560.0, 30.0);
    let to_px =
        |p: DVec3| (size / 2.0 + (p.x - character.x) * scale, size / 2.0 + (p.z - character.z) * scale);
    let polyline = |pts: &[DVec3]| {
        pts.iter().map(|&p| to_px(p)).map(|(x, y)| format!("{x:.1},{y:.1}")).collect::<Vec<_>>().join(" ")
    };
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{size}" viewBox="0 0 {size} {size}">"#
    );
    let _ = writeln!(svg, r##"<rect width="100%" height="100%" fill="#1b1e24"/>"##);
    let _ = writeln!(
        svg,
        r##"<text x="10" y="20" fill="#ddd" font-family="monospace" font-size="13">top view: slerp arc (red), naive Euler (cyan), frames (dots)</text>"##
    );
    let (cx, cy) = to_px(character);
    let _ = writeln!(
        svg,
        r##"<circle cx="{cx:.1}" cy="{cy:.1}" r="{:.1}" fill="none" stroke="#444"/>"##,
        5.0 * scale
    );
    let _ = writeln!(
        svg,
        r##"<rect x="{:.1}" y="{:.1}" width="10" height="10" fill="#5a9"/>"##,
        cx - 5.0,
        cy - 5.0
    );
    for (name, point, arc, naive, trail) in swings {
        let _ = writeln!(
            svg,
            r##"<polyline points="{}" fill="none" stroke="#36c5f0" stroke-width="2" stroke-dasharray="5 4"/>"##,
            polyline(naive)
        );
        let _ = writeln!(
            svg,
            r##"<polyline points="{}" fill="none" stroke="#e33" stroke-width="2.5"/>"##,
            polyline(arc)
        );
        for &p in trail.iter().step_by(3) {
            let (x, y) = to_px(p);
            let _ = writeln!(svg, r##"<circle cx="{x:.1}" cy="{y:.1}" r="2" fill="#fff"/>"##);
        }
        let (mx, my) = to_px(*point);
        let _ = writeln!(svg, r##"<path d="M{mx:.1},{:.1} l7,7 l-7,7 l-7,-7 z" fill="#f90"/>"##, my - 7.0);
        let _ = writeln!(
            svg,
            r##"<text x="{:.1}" y="{my:.1}" fill="#f90" font-family="monospace" font-size="12">{name}</text>"##,
            mx + 10.0
        );
    }
    svg.push_str("</svg>\n");
    let dir = std::path::PathBuf::from(std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into()))
        .join("tour");
    std::fs::create_dir_all(&dir)?;
    let path = dir.join("camera-arc.svg");
    std::fs::write(&path, svg)?;
    Ok(path.display().to_string())
}
