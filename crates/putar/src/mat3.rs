//! 3×3 and 4×4 matrices, column-major, acting on column vectors (`M * v`).

use crate::{Error, Real, Vector3};
use core::ops::{Add, Mul, Sub};

/// A 3×3 matrix stored as three columns. Use the aliases [`Mat3`](crate::Mat3) and
/// [`DMat3`](crate::DMat3).
///
/// ```
/// use putar::{Mat3, Vec3};
/// let m = Mat3::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
/// assert_eq!(m * Vec3::X, Vec3::Y); // a 90° turn about +Z
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Matrix3<T> {
    /// First column: the image of +X.
    pub x_axis: Vector3<T>,
    /// Second column: the image of +Y.
    pub y_axis: Vector3<T>,
    /// Third column: the image of +Z.
    pub z_axis: Vector3<T>,
}

impl<T: Real> Default for Matrix3<T> {
    /// The identity matrix.
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> Matrix3<T> {
    /// The identity matrix.
    pub const IDENTITY: Self = Self { x_axis: Vector3::X, y_axis: Vector3::Y, z_axis: Vector3::Z };
    /// The zero matrix.
    pub const ZERO: Self = Self { x_axis: Vector3::ZERO, y_axis: Vector3::ZERO, z_axis: Vector3::ZERO };

    /// From three columns.
    ///
    /// ```
    /// use putar::{Mat3, Vec3};
    /// assert_eq!(Mat3::from_cols(Vec3::X, Vec3::Y, Vec3::Z), Mat3::IDENTITY);
    /// ```
    #[inline(always)]
    pub const fn from_cols(x_axis: Vector3<T>, y_axis: Vector3<T>, z_axis: Vector3<T>) -> Self {
        Self { x_axis, y_axis, z_axis }
    }

    /// From rows, as a matrix is written on paper: `rows[r][c]`.
    ///
    /// ```
    /// let m = putar::Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m.x_axis, putar::Vec3::new(1.0, 4.0, 7.0));
    /// ```
    #[inline]
    pub const fn from_rows(rows: [[T; 3]; 3]) -> Self {
        Self {
            x_axis: Vector3::new(rows[0][0], rows[1][0], rows[2][0]),
            y_axis: Vector3::new(rows[0][1], rows[1][1], rows[2][1]),
            z_axis: Vector3::new(rows[0][2], rows[1][2], rows[2][2]),
        }
    }

    /// From 9 numbers in column-major order (glam's and OpenGL's layout).
    ///
    /// ```
    /// let m = putar::Mat3::from_cols_array(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(m, putar::Mat3::IDENTITY);
    /// ```
    #[inline]
    pub const fn from_cols_array(a: &[T; 9]) -> Self {
        Self {
            x_axis: Vector3::new(a[0], a[1], a[2]),
            y_axis: Vector3::new(a[3], a[4], a[5]),
            z_axis: Vector3::new(a[6], a[7], a[8]),
        }
    }

    /// The 9 numbers in column-major order.
    ///
    /// ```
    /// assert_eq!(putar::Mat3::IDENTITY.to_cols_array()[4], 1.0);
    /// ```
    #[inline]
    pub const fn to_cols_array(&self) -> [T; 9] {
        let (a, b, c) = (self.x_axis, self.y_axis, self.z_axis);
        [a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]
    }

    /// Rows as `[[T; 3]; 3]`, `rows[r][c]`.
    ///
    /// ```
    /// let m = putar::Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m.to_rows(), [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// ```
    #[inline]
    pub const fn to_rows(&self) -> [[T; 3]; 3] {
        let (a, b, c) = (self.x_axis, self.y_axis, self.z_axis);
        [[a.x, b.x, c.x], [a.y, b.y, c.y], [a.z, b.z, c.z]]
    }

    /// Entry at row `r`, column `c` (both 0..3; panics otherwise, like indexing).
    ///
    /// ```
    /// let m = putar::Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m.get(0, 2), 3.0);
    /// ```
    #[inline]
    pub fn get(&self, r: usize, c: usize) -> T {
        self.col(c)[r]
    }

    /// Column `c` (0..3).
    ///
    /// ```
    /// assert_eq!(putar::Mat3::IDENTITY.col(2), putar::Vec3::Z);
    /// ```
    #[inline]
    pub fn col(&self, c: usize) -> Vector3<T> {
        match c {
            0 => self.x_axis,
            1 => self.y_axis,
            2 => self.z_axis,
            _ => panic!("Matrix3 column {c} out of range 0..3"),
        }
    }

    /// Row `r` (0..3).
    ///
    /// ```
    /// assert_eq!(putar::Mat3::IDENTITY.row(0), putar::Vec3::X);
    /// ```
    #[inline]
    pub fn row(&self, r: usize) -> Vector3<T> {
        Vector3::new(self.x_axis[r], self.y_axis[r], self.z_axis[r])
    }

    /// Diagonal matrix.
    ///
    /// ```
    /// let m = putar::Mat3::from_diagonal(putar::Vec3::new(1.0, 2.0, 3.0));
    /// assert_eq!(m.determinant(), 6.0);
    /// ```
    #[inline]
    pub fn from_diagonal(d: Vector3<T>) -> Self {
        Self::from_cols(
            Vector3::new(d.x, T::ZERO, T::ZERO),
            Vector3::new(T::ZERO, d.y, T::ZERO),
            Vector3::new(T::ZERO, T::ZERO, d.z),
        )
    }

    /// Transpose; for a rotation matrix, its inverse.
    ///
    /// ```
    /// let m = putar::Mat3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    /// assert_eq!(m.transpose().row(0), putar::Vec3::new(1.0, 4.0, 7.0));
    /// ```
    #[inline]
    pub fn transpose(&self) -> Self {
        Self::from_cols(self.row(0), self.row(1), self.row(2))
    }

    /// Determinant (the triple product of the columns); +1 for rotations.
    ///
    /// ```
    /// assert_eq!(putar::Mat3::IDENTITY.determinant(), 1.0);
    /// ```
    #[inline]
    pub fn determinant(&self) -> T {
        self.x_axis.dot(self.y_axis.cross(self.z_axis))
    }

    /// Trace (sum of the diagonal).
    ///
    /// ```
    /// assert_eq!(putar::Mat3::IDENTITY.trace(), 3.0);
    /// ```
    #[inline]
    pub fn trace(&self) -> T {
        self.x_axis.x + self.y_axis.y + self.z_axis.z
    }

    /// General inverse, or an error for a singular or non-finite matrix.
    ///
    /// ```
    /// use putar::{DMat3, DVec3};
    /// let m = DMat3::from_diagonal(DVec3::new(2.0, 4.0, 8.0));
    /// assert_eq!(m.try_inverse().unwrap() * m, DMat3::IDENTITY);
    /// assert!(DMat3::ZERO.try_inverse().is_err());
    /// ```
    pub fn try_inverse(&self) -> Result<Self, Error> {
        if !self.is_finite() {
            return Err(Error::NonFinite { what: "matrix" });
        }
        let c0 = self.y_axis.cross(self.z_axis);
        let c1 = self.z_axis.cross(self.x_axis);
        let c2 = self.x_axis.cross(self.y_axis);
        let det = self.x_axis.dot(c0);
        if det == T::ZERO || !det.is_finite() {
            return Err(Error::ZeroLength { what: "matrix determinant", length: det.to_f64() });
        }
        let inv = T::ONE / det;
        Ok(Self::from_cols(c0 * inv, c1 * inv, c2 * inv).transpose())
    }

    /// True when all entries are finite.
    ///
    /// ```
    /// assert!(putar::Mat3::IDENTITY.is_finite());
    /// ```
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.x_axis.is_finite() && self.y_axis.is_finite() && self.z_axis.is_finite()
    }

    /// max over entries of |MᵀM − I|: how far the matrix is from orthonormal (0 for a rotation
    /// or reflection).
    ///
    /// ```
    /// use putar::{DMat3, DVec3};
    /// assert_eq!(DMat3::IDENTITY.orthonormality_error(), 0.0);
    /// assert_eq!(DMat3::from_diagonal(DVec3::new(1.0, 1.0, 2.0)).orthonormality_error(), 3.0);
    /// ```
    pub fn orthonormality_error(&self) -> T {
        let c = [self.x_axis, self.y_axis, self.z_axis];
        let mut worst = T::ZERO;
        for i in 0..3 {
            for j in i..3 {
                let target = if i == j { T::ONE } else { T::ZERO };
                let e = (c[i].dot(c[j]) - target).abs();
                // NaN must not hide: treat it as the worst.
                if e.is_nan() {
                    return T::NAN;
                }
                worst = worst.max(e);
            }
        }
        worst
    }

    /// Componentwise |a − b| ≤ eps.
    ///
    /// ```
    /// use putar::Mat3;
    /// assert!(Mat3::IDENTITY.abs_diff_eq(Mat3::IDENTITY, 0.0));
    /// ```
    pub fn abs_diff_eq(&self, rhs: Self, eps: T) -> bool {
        self.x_axis.abs_diff_eq(rhs.x_axis, eps)
            && self.y_axis.abs_diff_eq(rhs.y_axis, eps)
            && self.z_axis.abs_diff_eq(rhs.z_axis, eps)
    }

    /// Converts the entries to another precision.
    ///
    /// ```
    /// let d: putar::DMat3 = putar::Mat3::IDENTITY.cast();
    /// assert_eq!(d, putar::DMat3::IDENTITY);
    /// ```
    pub fn cast<U: Real>(&self) -> Matrix3<U> {
        Matrix3::from_cols(self.x_axis.cast(), self.y_axis.cast(), self.z_axis.cast())
    }
}

impl<T: Real> Mul<Vector3<T>> for Matrix3<T> {
    type Output = Vector3<T>;
    /// `M v` (column vector).
    #[inline(always)]
    fn mul(self, v: Vector3<T>) -> Vector3<T> {
        self.x_axis * v.x + self.y_axis * v.y + self.z_axis * v.z
    }
}
impl<T: Real> Mul for Matrix3<T> {
    type Output = Self;
    /// Matrix product; `(A * B) v = A (B v)`.
    #[inline]
    fn mul(self, b: Self) -> Self {
        Self::from_cols(self * b.x_axis, self * b.y_axis, self * b.z_axis)
    }
}
impl<T: Real> Mul<T> for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::from_cols(self.x_axis * s, self.y_axis * s, self.z_axis * s)
    }
}
impl<T: Real> Add for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn add(self, b: Self) -> Self {
        Self::from_cols(self.x_axis + b.x_axis, self.y_axis + b.y_axis, self.z_axis + b.z_axis)
    }
}
impl<T: Real> Sub for Matrix3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, b: Self) -> Self {
        Self::from_cols(self.x_axis - b.x_axis, self.y_axis - b.y_axis, self.z_axis - b.z_axis)
    }
}

/// A 4×4 matrix stored as four columns of `[T; 4]` (column-major, `M v`). Use the aliases
/// [`Mat4`](crate::Mat4) and [`DMat4`](crate::DMat4).
///
/// ```
/// use putar::{Mat4, Quat, Vec3};
/// let m = Mat4::from_rotation_translation(Quat::IDENTITY, Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(m.transform_point3(Vec3::ZERO), Vec3::new(1.0, 2.0, 3.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Matrix4<T> {
    /// The four columns.
    pub cols: [[T; 4]; 4],
}

impl<T: Real> Default for Matrix4<T> {
    /// The identity matrix.
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> Matrix4<T> {
    /// The identity matrix.
    pub const IDENTITY: Self = Self {
        cols: [
            [T::ONE, T::ZERO, T::ZERO, T::ZERO],
            [T::ZERO, T::ONE, T::ZERO, T::ZERO],
            [T::ZERO, T::ZERO, T::ONE, T::ZERO],
            [T::ZERO, T::ZERO, T::ZERO, T::ONE],
        ],
    };

    /// From four columns.
    ///
    /// ```
    /// let m = putar::Mat4::from_cols([1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(m, putar::Mat4::IDENTITY);
    /// ```
    #[inline]
    pub const fn from_cols(x: [T; 4], y: [T; 4], z: [T; 4], w: [T; 4]) -> Self {
        Self { cols: [x, y, z, w] }
    }

    /// From rows `rows[r][c]`.
    ///
    /// ```
    /// let m = putar::Mat4::from_rows([[1.0, 0.0, 0.0, 5.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]);
    /// assert_eq!(m.cols[3][0], 5.0);
    /// ```
    #[inline]
    pub fn from_rows(rows: [[T; 4]; 4]) -> Self {
        let mut cols = [[T::ZERO; 4]; 4];
        for (r, row) in rows.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                cols[c][r] = *v;
            }
        }
        Self { cols }
    }

    /// The 16 numbers in column-major order (what WebGL's `uniformMatrix4fv` takes).
    ///
    /// ```
    /// assert_eq!(putar::Mat4::IDENTITY.to_cols_array()[15], 1.0);
    /// ```
    #[inline]
    pub fn to_cols_array(&self) -> [T; 16] {
        let mut out = [T::ZERO; 16];
        for c in 0..4 {
            out[c * 4..c * 4 + 4].copy_from_slice(&self.cols[c]);
        }
        out
    }

    /// From 16 numbers in column-major order.
    ///
    /// ```
    /// let m = putar::Mat4::IDENTITY;
    /// assert_eq!(putar::Mat4::from_cols_array(&m.to_cols_array()), m);
    /// ```
    #[inline]
    pub fn from_cols_array(a: &[T; 16]) -> Self {
        let mut cols = [[T::ZERO; 4]; 4];
        for (c, col) in cols.iter_mut().enumerate() {
            col.copy_from_slice(&a[c * 4..c * 4 + 4]);
        }
        Self { cols }
    }

    /// Entry at row `r`, column `c`.
    ///
    /// ```
    /// assert_eq!(putar::Mat4::IDENTITY.get(3, 3), 1.0);
    /// ```
    #[inline]
    pub fn get(&self, r: usize, c: usize) -> T {
        self.cols[c][r]
    }

    /// Transpose.
    ///
    /// ```
    /// let m = putar::Mat4::from_rows([[1.0, 2.0, 3.0, 4.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]);
    /// assert_eq!(m.transpose().get(3, 0), 4.0);
    /// ```
    pub fn transpose(&self) -> Self {
        let mut cols = [[T::ZERO; 4]; 4];
        for (c, col) in cols.iter_mut().enumerate() {
            for (r, v) in col.iter_mut().enumerate() {
                *v = self.cols[r][c];
            }
        }
        Self { cols }
    }

    /// Determinant (cofactor expansion along 2×2 minors).
    ///
    /// ```
    /// assert_eq!(putar::Mat4::IDENTITY.determinant(), 1.0);
    /// ```
    pub fn determinant(&self) -> T {
        let m = |r: usize, c: usize| self.cols[c][r];
        let s0 = m(0, 0) * m(1, 1) - m(1, 0) * m(0, 1);
        let s1 = m(0, 0) * m(1, 2) - m(1, 0) * m(0, 2);
        let s2 = m(0, 0) * m(1, 3) - m(1, 0) * m(0, 3);
        let s3 = m(0, 1) * m(1, 2) - m(1, 1) * m(0, 2);
        let s4 = m(0, 1) * m(1, 3) - m(1, 1) * m(0, 3);
        let s5 = m(0, 2) * m(1, 3) - m(1, 2) * m(0, 3);
        let c5 = m(2, 2) * m(3, 3) - m(3, 2) * m(2, 3);
        let c4 = m(2, 1) * m(3, 3) - m(3, 1) * m(2, 3);
        let c3 = m(2, 1) * m(3, 2) - m(3, 1) * m(2, 2);
        let c2 = m(2, 0) * m(3, 3) - m(3, 0) * m(2, 3);
        let c1 = m(2, 0) * m(3, 2) - m(3, 0) * m(2, 2);
        let c0 = m(2, 0) * m(3, 1) - m(3, 0) * m(2, 1);
        s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0
    }

    /// The upper-left 3×3 block.
    ///
    /// ```
    /// assert_eq!(putar::Mat4::IDENTITY.to_mat3(), putar::Mat3::IDENTITY);
    /// ```
    #[inline]
    pub fn to_mat3(&self) -> Matrix3<T> {
        let c = |i: usize| Vector3::new(self.cols[i][0], self.cols[i][1], self.cols[i][2]);
        Matrix3::from_cols(c(0), c(1), c(2))
    }

    /// Embeds a 3×3 matrix with translation `t` (last column) and bottom row (0, 0, 0, 1).
    ///
    /// ```
    /// use putar::{Mat3, Mat4, Vec3};
    /// let m = Mat4::from_mat3_translation(Mat3::IDENTITY, Vec3::X);
    /// assert_eq!(m.get(0, 3), 1.0);
    /// ```
    #[inline]
    pub fn from_mat3_translation(m: Matrix3<T>, t: Vector3<T>) -> Self {
        let (a, b, c) = (m.x_axis, m.y_axis, m.z_axis);
        Self::from_cols(
            [a.x, a.y, a.z, T::ZERO],
            [b.x, b.y, b.z, T::ZERO],
            [c.x, c.y, c.z, T::ZERO],
            [t.x, t.y, t.z, T::ONE],
        )
    }

    /// Transforms a point (w = 1; no perspective divide).
    ///
    /// ```
    /// use putar::{Mat4, Mat3, Vec3};
    /// let m = Mat4::from_mat3_translation(Mat3::IDENTITY, Vec3::Y);
    /// assert_eq!(m.transform_point3(Vec3::X), Vec3::new(1.0, 1.0, 0.0));
    /// ```
    #[inline]
    pub fn transform_point3(&self, p: Vector3<T>) -> Vector3<T> {
        self.transform_vector3(p) + Vector3::new(self.cols[3][0], self.cols[3][1], self.cols[3][2])
    }

    /// Transforms a direction (w = 0: translation ignored).
    ///
    /// ```
    /// use putar::{Mat4, Mat3, Vec3};
    /// let m = Mat4::from_mat3_translation(Mat3::IDENTITY, Vec3::Y);
    /// assert_eq!(m.transform_vector3(Vec3::X), Vec3::X);
    /// ```
    #[inline]
    pub fn transform_vector3(&self, v: Vector3<T>) -> Vector3<T> {
        self.to_mat3() * v
    }
}

impl<T: Real> Mul for Matrix4<T> {
    type Output = Self;
    /// Matrix product; `(A * B) v = A (B v)`.
    fn mul(self, b: Self) -> Self {
        let mut cols = [[T::ZERO; 4]; 4];
        for (c, col) in cols.iter_mut().enumerate() {
            for (r, out) in col.iter_mut().enumerate() {
                let mut s = T::ZERO;
                for k in 0..4 {
                    s += self.cols[k][r] * b.cols[c][k];
                }
                *out = s;
            }
        }
        Self { cols }
    }
}
