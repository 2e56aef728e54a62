//! The one error type of the library: every checked constructor says what was wrong, with the value.

use alloc::string::String;
use core::fmt;

/// What a checked constructor or parser rejected, with the offending values.
///
/// Values are stored as `f64` whatever the precision of the input, so one error type serves both.
///
/// ```
/// use putar::{Error, Quat};
/// let err = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0).try_normalize().unwrap_err();
/// assert!(matches!(err, Error::ZeroLength { .. }));
/// assert!(err.to_string().contains("zero"));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A vector or quaternion that must be non-zero has (near) zero length.
    ZeroLength {
        /// What the value was (for example "rotation axis").
        what: &'static str,
        /// The length that was found.
        length: f64,
    },
    /// A component is NaN or infinite.
    NonFinite {
        /// What the value was.
        what: &'static str,
    },
    /// A matrix is not a rotation: its determinant is not positive, or it is far from orthonormal.
    NotARotation {
        /// The determinant of the matrix.
        determinant: f64,
        /// max |MᵀM − I| over the entries.
        orthonormality_error: f64,
        /// The tolerance the deviation was compared with.
        tolerance: f64,
    },
    /// Two vectors that must not be parallel are (for example look direction and up).
    Parallel {
        /// What the vectors were.
        what: &'static str,
    },
    /// A value is outside the range the operation accepts.
    OutOfRange {
        /// What the value was.
        what: &'static str,
        /// The value.
        value: f64,
        /// The accepted range, in words.
        expected: &'static str,
    },
    /// A string or argument could not be parsed.
    Parse {
        /// What was being parsed.
        what: &'static str,
        /// Why it failed.
        reason: String,
    },
    /// Inputs whose lengths must agree do not.
    LengthMismatch {
        /// What was being compared.
        what: &'static str,
        /// The expected length.
        expected: usize,
        /// The length found.
        found: usize,
    },
    /// A sequence that must be strictly increasing is not.
    NotIncreasing {
        /// What the sequence was.
        what: &'static str,
        /// Index of the first element not greater than its predecessor.
        index: usize,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::ZeroLength { what, length } => {
                write!(f, "{what} has zero length (|v| = {length:e}); a non-zero value is required")
            }
            Error::NonFinite { what } => write!(f, "{what} contains NaN or infinite components"),
            Error::NotARotation { determinant, orthonormality_error, tolerance } => {
                if *determinant <= 0.0 {
                    write!(
                        f,
                        "matrix is not a rotation: determinant {determinant} is not positive \
                         (a reflection or singular matrix)"
                    )
                } else {
                    write!(
                        f,
                        "matrix is not a rotation: max |MᵀM − I| = {orthonormality_error:e} exceeds \
                         tolerance {tolerance:e} (determinant {determinant}); use the nearest rotation instead"
                    )
                }
            }
            Error::Parallel { what } => write!(f, "{what} are parallel; no unique rotation exists"),
            Error::OutOfRange { what, value, expected } => {
                write!(f, "{what} = {value} is out of range; expected {expected}")
            }
            Error::Parse { what, reason } => write!(f, "invalid {what}: {reason}"),
            Error::LengthMismatch { what, expected, found } => {
                write!(f, "{what}: expected length {expected}, found {found}")
            }
            Error::NotIncreasing { what, index } => write!(
                f,
                "{what} must be strictly increasing, but element {index} is not greater than element {}",
                index.saturating_sub(1)
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Error {}
