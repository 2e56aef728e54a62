//! Conversions to and from other crates' types, each behind its optional feature.

#[cfg(feature = "mint")]
mod mint_impl {
    use crate::{Matrix3, Quaternion, Real, Vector3};
    impl<T: Real> From<mint::Quaternion<T>> for Quaternion<T> {
        fn from(q: mint::Quaternion<T>) -> Self {
            Self::from_scalar_vector(q.s, Vector3::new(q.v.x, q.v.y, q.v.z))
        }
    }
    impl<T: Real> From<Quaternion<T>> for mint::Quaternion<T> {
        fn from(q: Quaternion<T>) -> Self {
            mint::Quaternion { s: q.w, v: mint::Vector3 { x: q.x, y: q.y, z: q.z } }
        }
    }
    impl<T: Real> From<mint::Vector3<T>> for Vector3<T> {
        fn from(v: mint::Vector3<T>) -> Self {
            Self::new(v.x, v.y, v.z)
        }
    }
    impl<T: Real> From<Vector3<T>> for mint::Vector3<T> {
        fn from(v: Vector3<T>) -> Self {
            mint::Vector3 { x: v.x, y: v.y, z: v.z }
        }
    }
    impl<T: Real> From<mint::ColumnMatrix3<T>> for Matrix3<T> {
        fn from(m: mint::ColumnMatrix3<T>) -> Self {
            Self::from_cols(m.x.into(), m.y.into(), m.z.into())
        }
    }
    impl<T: Real> From<Matrix3<T>> for mint::ColumnMatrix3<T> {
        fn from(m: Matrix3<T>) -> Self {
            mint::ColumnMatrix3 { x: m.x_axis.into(), y: m.y_axis.into(), z: m.z_axis.into() }
        }
    }
}

#[cfg(feature = "bytemuck")]
mod bytemuck_impl {
    // Safe: every type is #[repr(C)] of one float type with no padding, and any bit pattern of
    // floats is valid. The derive cannot see through the generic, so these are spelled out.
    #[allow(unsafe_code)]
    mod pod {
        use crate::{Matrix3, Matrix4, Quaternion, Vector3};
        macro_rules! pod {
            ($($t:ty),*) => {$(
                // SAFETY: repr(C), all fields the same float type, no padding, no invalid bits.
                unsafe impl bytemuck::Zeroable for $t {}
                // SAFETY: as above; the type is Copy and 'static.
                unsafe impl bytemuck::Pod for $t {}
            )*};
        }
        pod!(Quaternion<f32>, Quaternion<f64>, Vector3<f32>, Vector3<f64>);
        pod!(Matrix3<f32>, Matrix3<f64>, Matrix4<f32>, Matrix4<f64>);
    }
}

#[cfg(feature = "approx")]
mod approx_impl {
    use crate::{Quaternion, Real, Vector3};
    impl<T: Real> approx::AbsDiffEq for Quaternion<T> {
        type Epsilon = T;
        fn default_epsilon() -> T {
            T::EPSILON
        }
        fn abs_diff_eq(&self, other: &Self, eps: T) -> bool {
            Quaternion::abs_diff_eq(*self, *other, eps)
        }
    }
    impl<T: Real> approx::AbsDiffEq for Vector3<T> {
        type Epsilon = T;
        fn default_epsilon() -> T {
            T::EPSILON
        }
        fn abs_diff_eq(&self, other: &Self, eps: T) -> bool {
            Vector3::abs_diff_eq(*self, *other, eps)
        }
    }
}

#[cfg(feature = "glam")]
mod glam_impl {
    use crate::{Matrix3, Quaternion, Vector3};
    macro_rules! glam_conv {
        ($t:ty, $gq:ty, $gv:ty, $gm:ty) => {
            impl From<$gq> for Quaternion<$t> {
                fn from(q: $gq) -> Self {
                    Self::from_xyzw(q.x, q.y, q.z, q.w)
                }
            }
            impl From<Quaternion<$t>> for $gq {
                fn from(q: Quaternion<$t>) -> Self {
                    <$gq>::from_xyzw(q.x, q.y, q.z, q.w)
                }
            }
            impl From<$gv> for Vector3<$t> {
                fn from(v: $gv) -> Self {
                    Self::new(v.x, v.y, v.z)
                }
            }
            impl From<Vector3<$t>> for $gv {
                fn from(v: Vector3<$t>) -> Self {
                    <$gv>::new(v.x, v.y, v.z)
                }
            }
            impl From<$gm> for Matrix3<$t> {
                fn from(m: $gm) -> Self {
                    Self::from_cols_array(&m.to_cols_array())
                }
            }
            impl From<Matrix3<$t>> for $gm {
                fn from(m: Matrix3<$t>) -> Self {
                    <$gm>::from_cols_array(&m.to_cols_array())
                }
            }
        };
    }
    glam_conv!(f32, glam::Quat, glam::Vec3, glam::Mat3);
    glam_conv!(f64, glam::DQuat, glam::DVec3, glam::DMat3);
}

#[cfg(feature = "nalgebra")]
mod nalgebra_impl {
    use crate::{Matrix3, Quaternion, Real, Vector3};
    impl<T: Real + nalgebra::RealField> From<nalgebra::UnitQuaternion<T>> for Quaternion<T> {
        fn from(q: nalgebra::UnitQuaternion<T>) -> Self {
            let c = q.coords;
            Self::from_xyzw(c[0], c[1], c[2], c[3])
        }
    }
    impl<T: Real + nalgebra::RealField> From<Quaternion<T>> for nalgebra::UnitQuaternion<T> {
        /// Assumes `q` is unit (no renormalization).
        fn from(q: Quaternion<T>) -> Self {
            nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z))
        }
    }
    impl<T: Real + nalgebra::RealField> From<nalgebra::Quaternion<T>> for Quaternion<T> {
        fn from(q: nalgebra::Quaternion<T>) -> Self {
            Self::from_xyzw(q.coords[0], q.coords[1], q.coords[2], q.coords[3])
        }
    }
    impl<T: Real + nalgebra::RealField> From<Quaternion<T>> for nalgebra::Quaternion<T> {
        fn from(q: Quaternion<T>) -> Self {
            nalgebra::Quaternion::new(q.w, q.x, q.y, q.z)
        }
    }
    impl<T: Real + nalgebra::Scalar> From<nalgebra::Vector3<T>> for Vector3<T> {
        fn from(v: nalgebra::Vector3<T>) -> Self {
            Self::new(v[0], v[1], v[2])
        }
    }
    impl<T: Real + nalgebra::Scalar> From<Vector3<T>> for nalgebra::Vector3<T> {
        fn from(v: Vector3<T>) -> Self {
            nalgebra::Vector3::new(v.x, v.y, v.z)
        }
    }
    impl<T: Real + nalgebra::Scalar> From<nalgebra::Matrix3<T>> for Matrix3<T> {
        fn from(m: nalgebra::Matrix3<T>) -> Self {
            let mut a = [T::ZERO; 9];
            a.copy_from_slice(m.as_slice());
            Self::from_cols_array(&a)
        }
    }
    impl<T: Real + nalgebra::Scalar> From<Matrix3<T>> for nalgebra::Matrix3<T> {
        fn from(m: Matrix3<T>) -> Self {
            nalgebra::Matrix3::from_column_slice(&m.to_cols_array())
        }
    }
}
