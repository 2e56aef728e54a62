//! putar's answers for the three.js differential test (tests/threejs/diff.mjs): reads one case
//! per line from stdin and prints the quaternion x y z w that putar's three.js preset gives.
//!
//! Lines: `unit fx fy fz tx ty tz` (`setFromUnitVectors`) or
//! `slerp ax ay az aw bx by bz bw t` (`slerp`). Euler angles and matrices go through the
//! `putar convert` CLI itself.
use putar::convention::threejs;
use putar::{DQuat, DVec3};
use std::io::{BufRead, Write};

fn main() {
    let stdin = std::io::stdin();
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    for (n, line) in stdin.lock().lines().enumerate() {
        let line = line.expect("stdin is readable");
        let mut it = line.split_whitespace();
        let kind = it.next().unwrap_or("");
        let v: Vec<f64> = it
            .map(|s| s.parse().unwrap_or_else(|_| panic!("line {}: {s:?} is not a number", n + 1)))
            .collect();
        let q = match (kind, v.len()) {
            ("unit", 6) => {
                threejs::set_from_unit_vectors(DVec3::new(v[0], v[1], v[2]), DVec3::new(v[3], v[4], v[5]))
            }
            ("slerp", 9) => threejs::slerp(
                DQuat::from_xyzw(v[0], v[1], v[2], v[3]),
                DQuat::from_xyzw(v[4], v[5], v[6], v[7]),
                v[8],
            ),
            _ => panic!("line {}: unknown case {line:?}", n + 1),
        };
        writeln!(out, "{} {} {} {}", q.x, q.y, q.z, q.w).expect("stdout is writable");
    }
}
