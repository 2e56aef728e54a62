//! Symmetric 4×4 eigenproblems (cyclic Jacobi), shared by the nearest-rotation fit and the
//! rotation mean. Always in f64: the callers' answers hinge on a possibly small eigen-gap.

#![allow(clippy::needless_range_loop)] // index loops read like the textbook (p, q) sweep

use crate::Real;

/// Eigenvalues and eigenvectors (as columns `vectors[..][i]` for value `i`) of a symmetric
/// 4×4 matrix, by cyclic Jacobi rotations. Converges quadratically; 32 sweeps is far more
/// than any finite input needs, so the loop always ends.
pub(crate) fn symmetric_eigen(mut a: [[f64; 4]; 4]) -> ([f64; 4], [[f64; 4]; 4]) {
    let mut v = [[0.0f64; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _sweep in 0..32 {
        let mut off = 0.0;
        let mut diag = 0.0;
        for i in 0..4 {
            diag += a[i][i] * a[i][i];
            for j in i + 1..4 {
                off += a[i][j] * a[i][j];
            }
        }
        if !(off > 1e-36 * diag) {
            break; // converged, or NaN (which no rotation would fix)
        }
        for p in 0..4 {
            for q in p + 1..4 {
                let apq = a[p][q];
                if apq == 0.0 {
                    continue;
                }
                // Rotation angle that zeroes a[p][q] (Golub & Van Loan, the stable form).
                let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
                let sign = if theta < 0.0 { -1.0 } else { 1.0 };
                let t = sign / (Real::abs(theta) + Real::sqrt(theta * theta + 1.0));
                let c = 1.0 / Real::sqrt(t * t + 1.0);
                let s = t * c;
                for k in 0..4 {
                    let akp = a[k][p];
                    let akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..4 {
                    let apk = a[p][k];
                    let aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in v.iter_mut() {
                    let vkp = row[p];
                    let vkq = row[q];
                    row[p] = c * vkp - s * vkq;
                    row[q] = s * vkp + c * vkq;
                }
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2], a[3][3]], v)
}

/// The unit eigenvector of the largest eigenvalue, as `[x, y, z, w]` in the caller's order.
pub(crate) fn dominant_eigenvector(a: [[f64; 4]; 4]) -> [f64; 4] {
    let (values, vectors) = symmetric_eigen(a);
    let mut best = 0;
    for i in 1..4 {
        if values[i] > values[best] {
            best = i;
        }
    }
    [vectors[0][best], vectors[1][best], vectors[2][best], vectors[3][best]]
}
