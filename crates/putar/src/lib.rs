//! # putar — quaternion rotations for game engines and the tools around them
//!
//! putar ("to rotate" in Indonesian) implements quaternion algebra, rotating vectors with
//! p' = q p q⁻¹, concatenation, quaternion ⇄ matrix conversion and slerp, with the edge cases
//! (180° turns, nearly opposite vectors, tiny angles, huge and tiny norms, NaN) handled on
//! purpose and tested.
//!
//! Conventions, fixed once:
//! - Hamilton quaternions (i² = j² = k² = ijk = −1, so ij = k), stored x, y, z, w.
//! - Active rotations of column vectors: `q * v` rotates v; `a * b` applies b first, then a.
//! - Matrices are column-major and act as `M * v`.
//! - Angles are radians; the math is handedness-free (engine frames live in their own module).
//! - q and −q are the same rotation: [`Quaternion::rotation_eq`] and
//!   [`Quaternion::angle_between`] treat them equal; [`Quaternion::canonical`] picks one.
//!
//! ```
//! use putar::{Quat, Vec3};
//! let yaw = Quat::from_rotation_y(0.5);
//! let pitch = Quat::from_rotation_x(-0.2);
//! let camera = yaw * pitch; // pitch first, then yaw
//! let forward = camera * Vec3::Z;
//! assert!((forward.length() - 1.0).abs() < 1e-6);
//! ```
//!
//! Checked constructors (`try_*`) return [`Error`] naming what was wrong; hot-path operations
//! (`*`, `slerp`, …) never panic and document their preconditions, which are
//! `debug_assert!`ed.
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]
#![deny(unsafe_code)]
// `!(a > b)` is how NaN is routed to the safe branch on purpose; keep it readable as such.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

extern crate alloc;

mod axis_angle;
pub mod batch;
pub mod camera;
pub mod compress;
mod construct;
pub mod convention;
mod davenport;
mod decompose;
mod error;
mod euler;
mod fit;
mod groups;
mod homogeneous;
mod interop;
mod interp;
mod mat3;
mod matrix;
mod mean;
pub mod motion;
mod mrp;
mod quat;
mod real;
mod rotation_spline;
mod simd;
mod sym4;
#[cfg(test)]
mod test_util;
pub mod track;
mod vec3;

pub use convention::{Frame, FrameChange, Handedness, SignedAxis};
pub use error::Error;
pub use euler::{Axis, EulerSeq};
pub use fit::{align_vectors, Alignment};
pub use groups::RotationGroup;
pub use interp::{catmull_rom, cubic_bspline};
pub use mat3::{Matrix3, Matrix4};
pub use quat::Quaternion;
pub use real::Real;
pub use rotation_spline::RotationSpline;
pub use vec3::Vector3;

/// Single-precision quaternion.
pub type Quat = Quaternion<f32>;
/// Double-precision quaternion.
pub type DQuat = Quaternion<f64>;
/// Single-precision 3-D vector.
pub type Vec3 = Vector3<f32>;
/// Double-precision 3-D vector.
pub type DVec3 = Vector3<f64>;
/// Single-precision 3×3 matrix.
pub type Mat3 = Matrix3<f32>;
/// Double-precision 3×3 matrix.
pub type DMat3 = Matrix3<f64>;
/// Single-precision 4×4 matrix.
pub type Mat4 = Matrix4<f32>;
/// Double-precision 4×4 matrix.
pub type DMat4 = Matrix4<f64>;
