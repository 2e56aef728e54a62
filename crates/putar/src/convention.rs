//! Engine frames and presets: which way is up, forward and right in Unity, Unreal, Godot,
//! Blender, glTF, Maya, 3ds Max, Source, Bevy and three.js; converting quaternions, vectors and
//! matrices between them; and each engine's own Euler angles, units and rules.
//!
//! The core math is handedness-free: the same four numbers rotate the same way in any frame.
//! What changes between engines is what the axes *mean*. A [`Frame`] records that meaning; a
//! [`FrameChange`] (a signed permutation P) re-expresses data of one frame in another:
//! vectors v' = P v, matrices M' = P M Pᵀ, and quaternions q' = (det P · P v, w). The factor
//! det P is the handedness flip: a reflection turns a rotation's axis into −P axis (a rotation
//! matrix conjugated by a reflection is the rotation about the mirrored axis the other way).
//! Every step is a sign change or a swap, so converting there and back is exact.
//!
//! Presets ([`unity`], [`unreal`], [`godot`], [`blender`], [`threejs`], [`gltf`], [`source`]) are thin
//! wrappers over the core with the engines' units: degrees only where the engine uses degrees.
//!
//! ```
//! use putar::{DQuat, DVec3, Frame};
//! // A rotation of 90° about Unity's up axis, seen in Unreal's frame.
//! let q_unity = DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2);
//! let change = Frame::UNITY.to(Frame::UNREAL);
//! let q_unreal = change.quat(q_unity);
//! // Unity's forward (+Z) turned by q lands where Unreal's forward (+X) turned by q' lands.
//! let v = change.vector(q_unity * DVec3::Z);
//! assert!((q_unreal * change.vector(DVec3::Z)).abs_diff_eq(v, 1e-15));
//! ```

use crate::{Axis, Error, EulerSeq, Matrix3, Quaternion, Real, Vector3};
use alloc::format;
use core::fmt;
use core::str::FromStr;

/// Degrees → radians.
#[inline(always)]
fn rad<T: Real>(deg: T) -> T {
    deg * T::from_f64(core::f64::consts::PI / 180.0)
}

/// Radians → degrees.
#[inline(always)]
fn deg<T: Real>(rad: T) -> T {
    rad * T::from_f64(180.0 / core::f64::consts::PI)
}

/// Left- or right-handed coordinates.
///
/// ```
/// use putar::{Frame, Handedness};
/// assert_eq!(Frame::UNITY.handedness(), Handedness::Left);
/// assert_eq!(Frame::GLTF.handedness(), Handedness::Right);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Handedness {
    /// Left-handed: right × up = forward under the right-hand rule of the numbers
    /// (Unity, Unreal).
    Left,
    /// Right-handed: right × up = −forward (OpenGL, glTF, Blender, Godot, …).
    Right,
}

/// A coordinate axis with a sign, such as −Z.
///
/// ```
/// use putar::{DVec3, SignedAxis};
/// assert_eq!(SignedAxis::NEG_Z.to_vector::<f64>(), DVec3::new(0.0, 0.0, -1.0));
/// assert_eq!(SignedAxis::NEG_Z.to_string(), "-Z");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SignedAxis {
    /// The axis.
    pub axis: Axis,
    /// True for the negative direction.
    pub negative: bool,
}

impl SignedAxis {
    /// +X.
    pub const POS_X: Self = Self { axis: Axis::X, negative: false };
    /// −X.
    pub const NEG_X: Self = Self { axis: Axis::X, negative: true };
    /// +Y.
    pub const POS_Y: Self = Self { axis: Axis::Y, negative: false };
    /// −Y.
    pub const NEG_Y: Self = Self { axis: Axis::Y, negative: true };
    /// +Z.
    pub const POS_Z: Self = Self { axis: Axis::Z, negative: false };
    /// −Z.
    pub const NEG_Z: Self = Self { axis: Axis::Z, negative: true };

    /// The unit vector along this signed axis.
    ///
    /// ```
    /// assert_eq!(putar::SignedAxis::POS_Y.to_vector::<f32>(), putar::Vec3::Y);
    /// ```
    pub fn to_vector<T: Real>(self) -> Vector3<T> {
        let mut v = Vector3::ZERO;
        v[self.axis.index()] = if self.negative { T::NEG_ONE } else { T::ONE };
        v
    }
}

impl fmt::Display for SignedAxis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = if self.negative { '-' } else { '+' };
        let a = ['X', 'Y', 'Z'][self.axis.index()];
        write!(f, "{s}{a}")
    }
}

/// What an engine's axes mean: which signed axis is up, which is the front of a model (the
/// direction an unrotated character faces), which is that model's right hand, and which way an
/// unrotated camera looks.
///
/// Frames are converted by matching meaning: up to up, model front to model front, right to
/// right (the way asset importers do it: glTF's +Z front becomes Unity's +Z front with x
/// negated, Blender's −Y front becomes glTF's +Z). Cameras are *not* remapped specially: where
/// an engine's camera looks along the model's back (glTF, Blender, Godot, three.js, Maya,
/// Bevy, 3ds Max), a camera node needs its own 180° turn, which is the engines' business.
///
/// ```
/// use putar::{Frame, SignedAxis};
/// let f: Frame = "unreal".parse().unwrap();
/// assert_eq!(f, Frame::UNREAL);
/// assert_eq!((f.up, f.forward, f.right), (SignedAxis::POS_Z, SignedAxis::POS_X, SignedAxis::POS_Y));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Frame {
    /// Engine name as the CLI spells it (`"unity"`, `"3dsmax"`, …).
    pub name: &'static str,
    /// Up.
    pub up: SignedAxis,
    /// The front of a model: where an unrotated character faces.
    pub forward: SignedAxis,
    /// The model's right-hand side.
    pub right: SignedAxis,
    /// Where an unrotated camera looks.
    pub camera_forward: SignedAxis,
}

macro_rules! frame {
    ($name:expr, up $u:ident, forward $f:ident, right $r:ident, camera $c:ident) => {
        Frame {
            name: $name,
            up: SignedAxis::$u,
            forward: SignedAxis::$f,
            right: SignedAxis::$r,
            camera_forward: SignedAxis::$c,
        }
    };
}

impl Frame {
    /// Unity: left-handed, +Y up, +Z forward, +X right; cameras look +Z.
    pub const UNITY: Frame = frame!("unity", up POS_Y, forward POS_Z, right POS_X, camera POS_Z);
    /// Unreal: left-handed, +Z up, +X forward, +Y right; cameras look +X.
    pub const UNREAL: Frame = frame!("unreal", up POS_Z, forward POS_X, right POS_Y, camera POS_X);
    /// Godot: right-handed, +Y up, models face +Z (`MODEL_FRONT`, right −X); cameras and
    /// `looking_at` use −Z (`Vector3.FORWARD`).
    pub const GODOT: Frame = frame!("godot", up POS_Y, forward POS_Z, right NEG_X, camera NEG_Z);
    /// Blender: right-handed, +Z up, models face −Y (right −X); the front view looks along +Y.
    pub const BLENDER: Frame = frame!("blender", up POS_Z, forward NEG_Y, right NEG_X, camera POS_Y);
    /// glTF 2.0: right-handed, +Y up, +Z is the model's front (right −X); cameras look −Z.
    pub const GLTF: Frame = frame!("gltf", up POS_Y, forward POS_Z, right NEG_X, camera NEG_Z);
    /// Maya (default Y-up): right-handed, +Y up, models face +Z (right −X); cameras look −Z.
    pub const MAYA: Frame = frame!("maya", up POS_Y, forward POS_Z, right NEG_X, camera NEG_Z);
    /// 3ds Max: right-handed, +Z up, models face −Y (right −X); the front view looks along +Y.
    pub const MAX: Frame = frame!("3dsmax", up POS_Z, forward NEG_Y, right NEG_X, camera POS_Y);
    /// Source: right-handed, +Z up, +X forward, +Y left (so right −Y); cameras look +X.
    pub const SOURCE: Frame = frame!("source", up POS_Z, forward POS_X, right NEG_Y, camera POS_X);
    /// Bevy: right-handed, +Y up, glTF models face +Z (right −X); `Transform::forward` and
    /// cameras are −Z.
    pub const BEVY: Frame = frame!("bevy", up POS_Y, forward POS_Z, right NEG_X, camera NEG_Z);
    /// three.js: right-handed, +Y up, glTF models face +Z (right −X); cameras look −Z.
    pub const THREEJS: Frame = frame!("threejs", up POS_Y, forward POS_Z, right NEG_X, camera NEG_Z);

    /// All engine frames.
    ///
    /// ```
    /// assert_eq!(putar::Frame::ALL.len(), 10);
    /// ```
    pub const ALL: [Frame; 10] = [
        Frame::UNITY,
        Frame::UNREAL,
        Frame::GODOT,
        Frame::BLENDER,
        Frame::GLTF,
        Frame::MAYA,
        Frame::MAX,
        Frame::SOURCE,
        Frame::BEVY,
        Frame::THREEJS,
    ];

    /// Left or right, from the sign of det[right, up, forward]: +1 is left-handed (a person's
    /// right, up and forward form a left-handed triple).
    ///
    /// ```
    /// assert_eq!(putar::Frame::SOURCE.handedness(), putar::Handedness::Right);
    /// ```
    pub fn handedness(&self) -> Handedness {
        let m =
            Matrix3::<f64>::from_cols(self.right.to_vector(), self.up.to_vector(), self.forward.to_vector());
        if m.determinant() > 0.0 {
            Handedness::Left
        } else {
            Handedness::Right
        }
    }

    /// The change of basis taking coordinates in `self` to coordinates in `target`.
    ///
    /// ```
    /// use putar::{DVec3, Frame};
    /// let c = Frame::BLENDER.to(Frame::GLTF);
    /// // The Blender exporter's Y-up conversion: (x, y, z) → (x, z, −y).
    /// assert_eq!(c.vector(DVec3::new(1.0, 2.0, 3.0)), DVec3::new(1.0, 3.0, -2.0));
    /// ```
    pub fn to(&self, target: Frame) -> FrameChange {
        let mut perm = [0usize; 3];
        let mut negate = [false; 3];
        for (a, b) in [(self.right, target.right), (self.up, target.up), (self.forward, target.forward)] {
            perm[b.axis.index()] = a.axis.index();
            negate[b.axis.index()] = a.negative != b.negative;
        }
        FrameChange::from_parts(perm, negate)
    }
}

impl fmt::Display for Frame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name)
    }
}

impl FromStr for Frame {
    type Err = Error;

    /// Engine names, case-insensitive: unity, unreal (ue, ue4, ue5), godot, blender, gltf,
    /// maya, 3dsmax (max), source, bevy, threejs (three).
    ///
    /// ```
    /// assert_eq!("Three.js".parse::<putar::Frame>().unwrap(), putar::Frame::THREEJS);
    /// assert!("cryengine".parse::<putar::Frame>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, Error> {
        let key: alloc::string::String = s
            .chars()
            .filter(|c| !matches!(c, '.' | '-' | '_' | ' '))
            .map(|c| c.to_ascii_lowercase())
            .collect();
        Ok(match key.as_str() {
            "unity" => Frame::UNITY,
            "unreal" | "ue" | "ue4" | "ue5" => Frame::UNREAL,
            "godot" => Frame::GODOT,
            "blender" => Frame::BLENDER,
            "gltf" | "glb" => Frame::GLTF,
            "maya" => Frame::MAYA,
            "3dsmax" | "max" | "3ds" => Frame::MAX,
            "source" => Frame::SOURCE,
            "bevy" => Frame::BEVY,
            "threejs" | "three" => Frame::THREEJS,
            _ => {
                return Err(Error::Parse {
                    what: "engine",
                    reason: format!(
                        "unknown engine \"{s}\"; expected one of unity, unreal, godot, blender, gltf, maya, 3dsmax, source, bevy, threejs"
                    ),
                })
            }
        })
    }
}

/// A change of basis between two frames: a signed permutation matrix P (coordinate `r` of the
/// result is ± coordinate `perm[r]` of the input). Exact in both directions.
///
/// ```
/// use putar::{DQuat, Frame};
/// let c = Frame::UNITY.to(Frame::GLTF);
/// assert!(c.is_reflection());
/// let q = DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9).normalize();
/// assert_eq!(c.inverse().quat(c.quat(q)), q); // exact round trip
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FrameChange {
    perm: [usize; 3],
    negate: [bool; 3],
    reflection: bool,
}

impl FrameChange {
    /// The identity change (same frame).
    pub const IDENTITY: Self = Self { perm: [0, 1, 2], negate: [false; 3], reflection: false };

    fn from_parts(perm: [usize; 3], negate: [bool; 3]) -> Self {
        // Parity of the permutation: odd when exactly one element is fixed (a swap).
        let fixed = (0..3).filter(|&i| perm[i] == i).count();
        let odd = fixed == 1;
        let flips = negate.iter().filter(|&&n| n).count() % 2 == 1;
        Self { perm, negate, reflection: odd != flips }
    }

    /// True when the change flips handedness (det P = −1).
    ///
    /// ```
    /// assert!(!putar::Frame::GLTF.to(putar::Frame::BLENDER).is_reflection());
    /// ```
    #[inline]
    pub fn is_reflection(&self) -> bool {
        self.reflection
    }

    /// det P: +1 or −1.
    ///
    /// ```
    /// assert_eq!(putar::Frame::UNITY.to(putar::Frame::GODOT).determinant::<f32>(), -1.0);
    /// ```
    #[inline]
    pub fn determinant<T: Real>(&self) -> T {
        if self.reflection {
            T::NEG_ONE
        } else {
            T::ONE
        }
    }

    /// The inverse change (Pᵀ).
    ///
    /// ```
    /// use putar::Frame;
    /// assert_eq!(Frame::UNITY.to(Frame::UNREAL).inverse(), Frame::UNREAL.to(Frame::UNITY));
    /// ```
    pub fn inverse(&self) -> Self {
        let mut perm = [0usize; 3];
        let mut negate = [false; 3];
        for r in 0..3 {
            perm[self.perm[r]] = r;
            negate[self.perm[r]] = self.negate[r];
        }
        Self { perm, negate, reflection: self.reflection }
    }

    /// `self` followed by `next`.
    ///
    /// ```
    /// use putar::Frame;
    /// let a = Frame::BLENDER.to(Frame::GLTF).then(Frame::GLTF.to(Frame::UNITY));
    /// assert_eq!(a, Frame::BLENDER.to(Frame::UNITY));
    /// ```
    pub fn then(&self, next: FrameChange) -> Self {
        let mut perm = [0usize; 3];
        let mut negate = [false; 3];
        for r in 0..3 {
            perm[r] = self.perm[next.perm[r]];
            negate[r] = next.negate[r] != self.negate[next.perm[r]];
        }
        Self { perm, negate, reflection: self.reflection != next.reflection }
    }

    /// The matrix P (column-major, acting on column vectors).
    ///
    /// ```
    /// use putar::{DMat3, Frame};
    /// let p = Frame::UNITY.to(Frame::UNREAL).matrix::<f64>();
    /// assert_eq!(p.to_rows(), [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
    /// ```
    pub fn matrix<T: Real>(&self) -> Matrix3<T> {
        let mut rows = [[T::ZERO; 3]; 3];
        for (r, row) in rows.iter_mut().enumerate() {
            row[self.perm[r]] = if self.negate[r] { T::NEG_ONE } else { T::ONE };
        }
        Matrix3::from_rows(rows)
    }

    #[inline(always)]
    fn apply<T: Real>(&self, v: [T; 3]) -> [T; 3] {
        let mut out = [T::ZERO; 3];
        for r in 0..3 {
            let x = v[self.perm[r]];
            out[r] = if self.negate[r] { -x } else { x };
        }
        out
    }

    /// A vector or point re-expressed in the target frame: P v.
    ///
    /// ```
    /// use putar::{DVec3, Frame};
    /// // Unity forward (+Z) is Unreal forward (+X).
    /// assert_eq!(Frame::UNITY.to(Frame::UNREAL).vector(DVec3::Z), DVec3::X);
    /// ```
    #[inline]
    pub fn vector<T: Real>(&self, v: Vector3<T>) -> Vector3<T> {
        Vector3::from_array(self.apply(v.to_array()))
    }

    /// A rotation re-expressed in the target frame: (det P · P v, w), the quaternion of
    /// P R Pᵀ. It rotates converted vectors to the converted results.
    ///
    /// ```
    /// use putar::{DQuat, DVec3, Frame};
    /// let c = Frame::GLTF.to(Frame::UNITY);
    /// let q = DQuat::from_rotation_y(0.7);
    /// let v = DVec3::new(0.3, -1.0, 2.0);
    /// assert!((c.quat(q) * c.vector(v)).abs_diff_eq(c.vector(q * v), 1e-15));
    /// ```
    #[inline]
    pub fn quat<T: Real>(&self, q: Quaternion<T>) -> Quaternion<T> {
        let [x, y, z] = self.apply([q.x, q.y, q.z]);
        if self.reflection {
            Quaternion::from_xyzw(-x, -y, -z, q.w)
        } else {
            Quaternion::from_xyzw(x, y, z, q.w)
        }
    }

    /// A linear map re-expressed in the target frame: P M Pᵀ.
    ///
    /// ```
    /// use putar::{DQuat, Frame};
    /// let c = Frame::BLENDER.to(Frame::UNITY);
    /// let q = DQuat::from_rotation_z(0.4);
    /// assert!(c.mat3(&q.to_mat3()).abs_diff_eq(c.quat(q).to_mat3(), 1e-15));
    /// ```
    pub fn mat3<T: Real>(&self, m: &Matrix3<T>) -> Matrix3<T> {
        let mut rows = [[T::ZERO; 3]; 3];
        for (r, row) in rows.iter_mut().enumerate() {
            for (c, e) in row.iter_mut().enumerate() {
                let x = m.get(self.perm[r], self.perm[c]);
                *e = if self.negate[r] != self.negate[c] { -x } else { x };
            }
        }
        Matrix3::from_rows(rows)
    }
}

/// The six Tait–Bryan axis orders engines name their Euler angles by (the letters only: each
/// engine module says whether they are intrinsic or extrinsic).
///
/// ```
/// use putar::convention::EulerOrder;
/// assert_eq!("zxy".parse::<EulerOrder>().unwrap(), EulerOrder::ZXY);
/// assert_eq!(EulerOrder::default(), EulerOrder::YXZ);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum EulerOrder {
    /// X, Y, Z.
    XYZ,
    /// X, Z, Y.
    XZY,
    /// Y, X, Z (Godot's default, hence `EulerOrder::default()`; three.js and Blender default to
    /// XYZ: see [`threejs::DEFAULT_ORDER`], [`blender::DEFAULT_MODE`]).
    #[default]
    YXZ,
    /// Y, Z, X.
    YZX,
    /// Z, X, Y.
    ZXY,
    /// Z, Y, X.
    ZYX,
}

impl EulerOrder {
    /// All six orders.
    ///
    /// ```
    /// assert_eq!(putar::convention::EulerOrder::ALL.len(), 6);
    /// ```
    pub const ALL: [EulerOrder; 6] = [
        EulerOrder::XYZ,
        EulerOrder::XZY,
        EulerOrder::YXZ,
        EulerOrder::YZX,
        EulerOrder::ZXY,
        EulerOrder::ZYX,
    ];

    /// The three axes in order.
    ///
    /// ```
    /// use putar::{convention::EulerOrder, Axis};
    /// assert_eq!(EulerOrder::ZXY.axes(), [Axis::Z, Axis::X, Axis::Y]);
    /// ```
    pub const fn axes(self) -> [Axis; 3] {
        use Axis::*;
        match self {
            EulerOrder::XYZ => [X, Y, Z],
            EulerOrder::XZY => [X, Z, Y],
            EulerOrder::YXZ => [Y, X, Z],
            EulerOrder::YZX => [Y, Z, X],
            EulerOrder::ZXY => [Z, X, Y],
            EulerOrder::ZYX => [Z, Y, X],
        }
    }

    /// The intrinsic sequence with these letters (`"XYZ"`: q = q_x q_y q_z).
    ///
    /// ```
    /// use putar::{convention::EulerOrder, EulerSeq};
    /// assert_eq!(EulerOrder::XYZ.intrinsic(), EulerSeq::XYZ);
    /// ```
    pub const fn intrinsic(self) -> EulerSeq {
        match self {
            EulerOrder::XYZ => EulerSeq::XYZ,
            EulerOrder::XZY => EulerSeq::XZY,
            EulerOrder::YXZ => EulerSeq::YXZ,
            EulerOrder::YZX => EulerSeq::YZX,
            EulerOrder::ZXY => EulerSeq::ZXY,
            EulerOrder::ZYX => EulerSeq::ZYX,
        }
    }

    /// The extrinsic sequence with these letters (`"xyz"`: x applied first, q = q_z q_y q_x).
    ///
    /// ```
    /// use putar::{convention::EulerOrder, EulerSeq};
    /// assert_eq!(EulerOrder::XYZ.extrinsic(), EulerSeq::XYZ_EXTRINSIC);
    /// ```
    pub const fn extrinsic(self) -> EulerSeq {
        match self {
            EulerOrder::XYZ => EulerSeq::XYZ_EXTRINSIC,
            EulerOrder::XZY => EulerSeq::XZY_EXTRINSIC,
            EulerOrder::YXZ => EulerSeq::YXZ_EXTRINSIC,
            EulerOrder::YZX => EulerSeq::YZX_EXTRINSIC,
            EulerOrder::ZXY => EulerSeq::ZXY_EXTRINSIC,
            EulerOrder::ZYX => EulerSeq::ZYX_EXTRINSIC,
        }
    }

    /// Angles listed per axis (x, y, z) reordered into the order's sequence.
    fn pick<T: Real>(self, v: Vector3<T>) -> [T; 3] {
        let a = self.axes();
        [v[a[0].index()], v[a[1].index()], v[a[2].index()]]
    }

    /// Sequence-ordered angles put back per axis (x, y, z).
    fn place<T: Real>(self, angles: [T; 3]) -> Vector3<T> {
        let a = self.axes();
        let mut v = Vector3::ZERO;
        for (ax, ang) in a.iter().zip(angles) {
            v[ax.index()] = ang;
        }
        v
    }
}

impl fmt::Display for EulerOrder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.intrinsic())
    }
}

impl FromStr for EulerOrder {
    type Err = Error;

    /// `"XYZ"` … `"ZYX"`, case-insensitive.
    ///
    /// ```
    /// assert!("XYX".parse::<putar::convention::EulerOrder>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, Error> {
        let up = s.to_ascii_uppercase();
        EulerOrder::ALL.into_iter().find(|o| alloc::string::ToString::to_string(o) == up).ok_or_else(|| {
            Error::Parse {
                what: "Euler order",
                reason: format!("\"{s}\" is not one of XYZ, XZY, YXZ, YZX, ZXY, ZYX"),
            }
        })
    }
}

/// Euler angles `[a, b, c]` for a generic sequence (helper shared by the presets).
fn euler_deg<T: Real>(seq: EulerSeq, deg_angles: [T; 3]) -> Quaternion<T> {
    Quaternion::from_euler(seq, [rad(deg_angles[0]), rad(deg_angles[1]), rad(deg_angles[2])])
}

/// Unity's `Quaternion` API (degrees where Unity uses degrees). Unity's frame is
/// [`Frame::UNITY`]; its quaternions are putar's numbers unchanged.
pub mod unity {
    use super::{deg, euler_deg, rad};
    use crate::{EulerSeq, Quaternion, Real, Vector3};

    /// `Quaternion.Euler(x, y, z)` in degrees: rotates about z, then x, then y (world axes),
    /// q = q_y q_x q_z (intrinsic YXZ with angles (y, x, z)).
    ///
    /// ```
    /// use putar::{convention::unity, Quat};
    /// let q = unity::euler(90.0f32, 0.0, 0.0);
    /// assert!(q.abs_diff_eq(Quat::from_xyzw(0.7071068, 0.0, 0.0, 0.7071068), 1e-6));
    /// ```
    pub fn euler<T: Real>(x: T, y: T, z: T) -> Quaternion<T> {
        euler_deg(EulerSeq::YXZ, [y, x, z])
    }

    /// `Quaternion.eulerAngles`: the (x, y, z) angles in degrees, each wrapped to [0, 360), such
    /// that [`euler`] rebuilds the rotation. At gimbal lock (x = ±90°) z is 0 and y carries the
    /// rest.
    ///
    /// ```
    /// use putar::convention::unity;
    /// let e = unity::euler_angles(unity::euler(-30.0f64, 200.0, 10.0));
    /// assert!((e.x - 330.0).abs() < 1e-9 && (e.y - 200.0).abs() < 1e-9 && (e.z - 10.0).abs() < 1e-9);
    /// ```
    pub fn euler_angles<T: Real>(q: Quaternion<T>) -> Vector3<T> {
        let ([y, x, z], _) = q.to_euler(EulerSeq::YXZ);
        Vector3::new(wrap360(deg(x)), wrap360(deg(y)), wrap360(deg(z)))
    }

    fn wrap360<T: Real>(a: T) -> T {
        let full = T::from_f64(360.0);
        let r = a - full * (a / full).floor();
        if r >= full {
            r - full
        } else {
            r
        }
    }

    /// `Quaternion.Angle(a, b)` in degrees: 0 when Unity's dot rule calls them equal
    /// (|a·b| > 1 − 1e-6), otherwise the angle between them (accurate atan2 form).
    ///
    /// ```
    /// use putar::{convention::unity, DQuat};
    /// let a = DQuat::IDENTITY;
    /// assert!((unity::angle(a, unity::euler(0.0, 30.0, 0.0)) - 30.0).abs() < 1e-12);
    /// assert_eq!(unity::angle(a, -a), 0.0);
    /// ```
    pub fn angle<T: Real>(a: Quaternion<T>, b: Quaternion<T>) -> T {
        if a.dot(b).abs() > T::ONE - T::from_f64(1e-6) {
            return T::ZERO;
        }
        deg(a.angle_between(b))
    }

    /// `Quaternion.AngleAxis(angle, axis)`: `angle` degrees about `axis` (normalized here);
    /// a zero axis gives the identity, as in Unity; a non-finite one gives NaN.
    ///
    /// ```
    /// use putar::{convention::unity, DQuat, DVec3};
    /// let q = unity::angle_axis(90.0, DVec3::new(0.0, 2.0, 0.0));
    /// assert!(q.abs_diff_eq(DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2), 1e-15));
    /// assert_eq!(unity::angle_axis(90.0, DVec3::ZERO), DQuat::IDENTITY);
    /// ```
    pub fn angle_axis<T: Real>(angle: T, axis: Vector3<T>) -> Quaternion<T> {
        match Quaternion::try_from_axis_angle(axis, rad(angle)) {
            Ok(q) => q,
            Err(crate::Error::ZeroLength { .. }) => Quaternion::IDENTITY,
            Err(_) => Quaternion::NAN,
        }
    }

    /// `Quaternion.LookRotation(forward, upwards)`: +Z turned to `forward`, +Y towards `up`.
    /// A zero `forward` gives the identity (Unity logs "Look rotation viewing vector is zero");
    /// `forward` parallel to `up` gives the shortest rotation of +Z onto `forward`.
    ///
    /// ```
    /// use putar::{convention::unity, DQuat, DVec3};
    /// let q = unity::look_rotation(DVec3::X, DVec3::Y);
    /// assert!((q * DVec3::Z).abs_diff_eq(DVec3::X, 1e-15));
    /// assert_eq!(unity::look_rotation(DVec3::ZERO, DVec3::Y), DQuat::IDENTITY);
    /// ```
    pub fn look_rotation<T: Real>(forward: Vector3<T>, up: Vector3<T>) -> Quaternion<T> {
        Quaternion::look_rotation(forward, up)
    }

    /// `Quaternion.FromToRotation(from, to)`.
    ///
    /// ```
    /// use putar::{convention::unity, DVec3};
    /// let q = unity::from_to_rotation(DVec3::Y, DVec3::Z);
    /// assert!((q * DVec3::Y).abs_diff_eq(DVec3::Z, 1e-15));
    /// ```
    pub fn from_to_rotation<T: Real>(from: Vector3<T>, to: Vector3<T>) -> Quaternion<T> {
        Quaternion::from_to_rotation(from, to)
    }

    /// `Quaternion.RotateTowards(from, to, maxDegreesDelta)`: at most `max_degrees` towards
    /// `to`, never past it.
    ///
    /// ```
    /// use putar::{convention::unity, DQuat};
    /// let q = unity::rotate_towards(DQuat::IDENTITY, unity::euler(0.0, 90.0, 0.0), 30.0);
    /// assert!((unity::angle(DQuat::IDENTITY, q) - 30.0).abs() < 1e-12);
    /// ```
    pub fn rotate_towards<T: Real>(from: Quaternion<T>, to: Quaternion<T>, max_degrees: T) -> Quaternion<T> {
        from.rotate_towards(to, rad(max_degrees))
    }

    /// `Quaternion.Slerp(a, b, t)` with t clamped to [0, 1] (shortest path).
    ///
    /// ```
    /// use putar::{convention::unity, DQuat};
    /// let b = unity::euler(0.0, 90.0, 0.0);
    /// assert_eq!(unity::slerp(DQuat::IDENTITY, b, 2.0), unity::slerp(DQuat::IDENTITY, b, 1.0));
    /// ```
    pub fn slerp<T: Real>(a: Quaternion<T>, b: Quaternion<T>, t: T) -> Quaternion<T> {
        a.slerp(b, t.clamp(T::ZERO, T::ONE))
    }

    /// `Quaternion.SlerpUnclamped(a, b, t)`: t outside [0, 1] extrapolates.
    ///
    /// ```
    /// use putar::{convention::unity, DQuat};
    /// let q = unity::slerp_unclamped(DQuat::IDENTITY, unity::euler(0.0, 90.0, 0.0), 2.0);
    /// assert!(q.rotation_eq(unity::euler(0.0, 180.0, 0.0), 1e-12));
    /// ```
    pub fn slerp_unclamped<T: Real>(a: Quaternion<T>, b: Quaternion<T>, t: T) -> Quaternion<T> {
        a.slerp(b, t)
    }

    /// `Quaternion.Lerp(a, b, t)`: normalized linear interpolation (shortest path), t clamped.
    ///
    /// ```
    /// use putar::{convention::unity, DQuat};
    /// let q = unity::lerp(DQuat::IDENTITY, unity::euler(0.0, 90.0, 0.0), 0.5);
    /// assert!(q.rotation_eq(unity::euler(0.0, 45.0, 0.0), 1e-12)); // symmetric midpoint
    /// ```
    pub fn lerp<T: Real>(a: Quaternion<T>, b: Quaternion<T>, t: T) -> Quaternion<T> {
        a.nlerp(b, t.clamp(T::ZERO, T::ONE))
    }

    /// `Quaternion.LerpUnclamped(a, b, t)`.
    ///
    /// ```
    /// use putar::{convention::unity, DQuat};
    /// let q = unity::lerp_unclamped(DQuat::IDENTITY, unity::euler(0.0, 90.0, 0.0), -1.0);
    /// // (2·identity − b) normalized: a turn the other way about y (nlerp, so not −90°).
    /// assert!(q.y < 0.0 && q.x == 0.0 && (q.length() - 1.0).abs() < 1e-15);
    /// ```
    pub fn lerp_unclamped<T: Real>(a: Quaternion<T>, b: Quaternion<T>, t: T) -> Quaternion<T> {
        a.nlerp(b, t)
    }

    /// Unity's `==`: `Dot(a, b) > 1 − 1e-6`. Note that q and −q are *not* equal here.
    ///
    /// ```
    /// use putar::{convention::unity, Quat};
    /// let q = unity::euler(10.0f32, 20.0, 30.0);
    /// assert!(unity::equals(q, q));
    /// assert!(!unity::equals(q, -q));
    /// ```
    pub fn equals<T: Real>(a: Quaternion<T>, b: Quaternion<T>) -> bool {
        a.dot(b) > T::ONE - T::from_f64(1e-6)
    }
}

/// Unreal Engine's `FRotator` and `FQuat` API (degrees in `FRotator`, radians elsewhere, as
/// in Unreal). Unreal's frame is [`Frame::UNREAL`]; its quaternions are putar's numbers.
pub mod unreal {
    use super::{deg, rad};
    use crate::{EulerSeq, Quaternion, Real, Vector3};

    /// Unreal's `FRotator`: pitch (about the right axis, positive noses up), yaw (about up)
    /// and roll (about forward), in degrees.
    ///
    /// ```
    /// use putar::{convention::unreal::Rotator, DVec3};
    /// let q = Rotator::new(0.0f64, 90.0, 0.0).to_quat();
    /// assert!((q * DVec3::X).abs_diff_eq(DVec3::Y, 1e-15)); // yaw 90° turns forward to right
    /// ```
    #[derive(Clone, Copy, Debug, Default, PartialEq)]
    pub struct Rotator<T> {
        /// Pitch, degrees.
        pub pitch: T,
        /// Yaw, degrees.
        pub yaw: T,
        /// Roll, degrees.
        pub roll: T,
    }

    /// The singularity threshold of `FQuat::Rotator()` on Z·X − W·Y.
    pub const SINGULARITY_THRESHOLD: f64 = 0.4999995;

    fn fmod360<T: Real>(a: T) -> T {
        // C fmod: the remainder keeps the sign of a.
        let full = T::from_f64(360.0);
        let q = a / full;
        let t = if q >= T::ZERO { q.floor() } else { -(-q).floor() };
        a - full * t
    }

    fn normalize_axis<T: Real>(a: T) -> T {
        let full = T::from_f64(360.0);
        let half = T::from_f64(180.0);
        let mut r = fmod360(a);
        if r < T::ZERO {
            r += full;
        }
        if r > half {
            r -= full;
        }
        r
    }

    impl<T: Real> Rotator<T> {
        /// `FRotator(pitch, yaw, roll)`, degrees.
        ///
        /// ```
        /// let r = putar::convention::unreal::Rotator::new(1.0f32, 2.0, 3.0);
        /// assert_eq!((r.pitch, r.yaw, r.roll), (1.0, 2.0, 3.0));
        /// ```
        pub const fn new(pitch: T, yaw: T, roll: T) -> Self {
            Self { pitch, yaw, roll }
        }

        /// `FRotator::Quaternion()`: the angles wound modulo 360 (C `fmod`, so −450 → −90),
        /// then q = q_z(yaw) q_y(−pitch) q_x(−roll): roll first, then pitch, then yaw. This is
        /// Unreal's closed formula X = CR·SP·SY − SR·CP·CY, … with the same signs.
        ///
        /// ```
        /// use putar::{convention::unreal::Rotator, DQuat};
        /// let q = Rotator::new(0.0, 450.0, 0.0).to_quat();
        /// assert!(q.abs_diff_eq(Rotator::new(0.0, 90.0, 0.0).to_quat(), 1e-15));
        /// ```
        pub fn to_quat(self) -> Quaternion<T> {
            let p = rad(fmod360(self.pitch));
            let y = rad(fmod360(self.yaw));
            let r = rad(fmod360(self.roll));
            Quaternion::from_euler(EulerSeq::ZYX, [y, -p, -r])
        }

        /// `FQuat::Rotator()`: pitch in [−90, 90], yaw and roll in [−180, 180]. Inside
        /// Unreal's singular zone (|Z·X − W·Y| > 0.4999995, pitch within about 0.08° of ±90°)
        /// pitch is pinned to ±90°, yaw is atan2(2(WZ + XY), 1 − 2(Y² + Z²)) and roll takes the
        /// rest, as Unreal does (so there the rotation is reproduced only to about 0.1°).
        /// Elsewhere the angles come from the core's exact decomposition.
        ///
        /// ```
        /// use putar::convention::unreal::Rotator;
        /// let r = Rotator::from_quat(Rotator::new(30.0f64, -120.0, 45.0).to_quat());
        /// assert!((r.pitch - 30.0).abs() < 1e-12 && (r.yaw + 120.0).abs() < 1e-12 && (r.roll - 45.0).abs() < 1e-12);
        /// let pinned = Rotator::from_quat(Rotator::new(89.95f64, 10.0, 0.0).to_quat());
        /// assert_eq!(pinned.pitch, 90.0);
        /// ```
        pub fn from_quat(q: Quaternion<T>) -> Self {
            let st = q.z * q.x - q.w * q.y;
            let thr = T::from_f64(SINGULARITY_THRESHOLD);
            // Compare on the normalized quaternion, as Unreal's inputs are unit.
            let n2 = q.length_squared();
            if st.abs() > thr * n2 {
                let yaw =
                    deg((T::TWO * (q.w * q.z + q.x * q.y)).atan2(n2 - T::TWO * (q.y * q.y + q.z * q.z)));
                let twice_x = deg(T::TWO * q.x.atan2(q.w));
                return if st < T::ZERO {
                    Self { pitch: T::from_f64(-90.0), yaw, roll: normalize_axis(-yaw - twice_x) }
                } else {
                    Self { pitch: T::from_f64(90.0), yaw, roll: normalize_axis(yaw - twice_x) }
                };
            }
            let ([y, p, r], _) = q.to_euler(EulerSeq::ZYX);
            Self { pitch: deg(T::ZERO - p), yaw: deg(y), roll: deg(T::ZERO - r) }
        }

        /// `FRotator::Euler()`: the vector (roll, pitch, yaw).
        ///
        /// ```
        /// use putar::{convention::unreal::Rotator, DVec3};
        /// assert_eq!(Rotator::new(1.0, 2.0, 3.0).euler(), DVec3::new(3.0, 1.0, 2.0));
        /// ```
        pub fn euler(self) -> Vector3<T> {
            Vector3::new(self.roll, self.pitch, self.yaw)
        }

        /// `FRotator::MakeFromEuler(FVector(roll, pitch, yaw))`.
        ///
        /// ```
        /// use putar::{convention::unreal::Rotator, DVec3};
        /// assert_eq!(Rotator::make_from_euler(DVec3::new(3.0, 1.0, 2.0)), Rotator::new(1.0, 2.0, 3.0));
        /// ```
        pub fn make_from_euler(v: Vector3<T>) -> Self {
            Self { pitch: v.y, yaw: v.z, roll: v.x }
        }
    }

    /// `FQuat::MakeFromEuler(FVector(roll, pitch, yaw))` (degrees).
    ///
    /// ```
    /// use putar::{convention::unreal::{self, Rotator}, DVec3};
    /// let q = unreal::make_from_euler(DVec3::new(10.0, 20.0, 30.0));
    /// assert_eq!(q, Rotator::new(20.0, 30.0, 10.0).to_quat());
    /// ```
    pub fn make_from_euler<T: Real>(roll_pitch_yaw: Vector3<T>) -> Quaternion<T> {
        Rotator::make_from_euler(roll_pitch_yaw).to_quat()
    }

    /// `FQuat::Euler()`: (roll, pitch, yaw) in degrees.
    ///
    /// ```
    /// use putar::{convention::unreal, DVec3};
    /// let e = unreal::euler(unreal::make_from_euler(DVec3::new(10.0, 20.0, 30.0)));
    /// assert!(e.abs_diff_eq(DVec3::new(10.0, 20.0, 30.0), 1e-12));
    /// ```
    pub fn euler<T: Real>(q: Quaternion<T>) -> Vector3<T> {
        Rotator::from_quat(q).euler()
    }

    /// `FQuat::FindBetween(a, b)` (also `FindBetweenVectors`/`FindBetweenNormals`).
    ///
    /// ```
    /// use putar::{convention::unreal, DVec3};
    /// let q = unreal::find_between(DVec3::X, DVec3::Z);
    /// assert!((q * DVec3::X).abs_diff_eq(DVec3::Z, 1e-15));
    /// ```
    pub fn find_between<T: Real>(a: Vector3<T>, b: Vector3<T>) -> Quaternion<T> {
        Quaternion::from_to_rotation(a, b)
    }

    /// `FQuat::GetAxisX()` = `GetForwardVector()`: the rotated +X.
    ///
    /// ```
    /// use putar::{convention::unreal::{self, Rotator}, DVec3};
    /// let q = Rotator::new(0.0, 90.0, 0.0).to_quat();
    /// assert!(unreal::get_axis_x(q).abs_diff_eq(DVec3::Y, 1e-15));
    /// ```
    pub fn get_axis_x<T: Real>(q: Quaternion<T>) -> Vector3<T> {
        q.axis_x()
    }

    /// `FQuat::GetAxisY()` = `GetRightVector()`: the rotated +Y.
    ///
    /// ```
    /// use putar::{convention::unreal::{self, Rotator}, DVec3};
    /// let q = Rotator::new(0.0, 90.0, 0.0).to_quat();
    /// assert!(unreal::get_axis_y(q).abs_diff_eq(-DVec3::X, 1e-15));
    /// ```
    pub fn get_axis_y<T: Real>(q: Quaternion<T>) -> Vector3<T> {
        q.axis_y()
    }

    /// `FQuat::GetAxisZ()` = `GetUpVector()`: the rotated +Z.
    ///
    /// ```
    /// use putar::{convention::unreal::{self, Rotator}, DVec3};
    /// let q = Rotator::new(90.0, 0.0, 0.0).to_quat();
    /// assert!(unreal::get_axis_z(q).abs_diff_eq(-DVec3::X, 1e-15)); // nose up: up tips back
    /// ```
    pub fn get_axis_z<T: Real>(q: Quaternion<T>) -> Vector3<T> {
        q.axis_z()
    }

    /// `FQuat::GetForwardVector()` (= +X rotated).
    ///
    /// ```
    /// use putar::{convention::unreal, DQuat, DVec3};
    /// assert_eq!(unreal::get_forward_vector(DQuat::IDENTITY), DVec3::X);
    /// ```
    pub fn get_forward_vector<T: Real>(q: Quaternion<T>) -> Vector3<T> {
        q.axis_x()
    }

    /// `FQuat::GetRightVector()` (= +Y rotated).
    ///
    /// ```
    /// use putar::{convention::unreal, DQuat, DVec3};
    /// assert_eq!(unreal::get_right_vector(DQuat::IDENTITY), DVec3::Y);
    /// ```
    pub fn get_right_vector<T: Real>(q: Quaternion<T>) -> Vector3<T> {
        q.axis_y()
    }

    /// `FQuat::GetUpVector()` (= +Z rotated).
    ///
    /// ```
    /// use putar::{convention::unreal, DQuat, DVec3};
    /// assert_eq!(unreal::get_up_vector(DQuat::IDENTITY), DVec3::Z);
    /// ```
    pub fn get_up_vector<T: Real>(q: Quaternion<T>) -> Vector3<T> {
        q.axis_z()
    }

    /// `FQuat::RotateVector(v)`.
    ///
    /// ```
    /// use putar::{convention::unreal::{self, Rotator}, DVec3};
    /// let q = Rotator::new(0.0, 90.0, 0.0).to_quat();
    /// assert!(unreal::rotate_vector(q, DVec3::X).abs_diff_eq(DVec3::Y, 1e-15));
    /// ```
    pub fn rotate_vector<T: Real>(q: Quaternion<T>, v: Vector3<T>) -> Vector3<T> {
        q.rotate(v)
    }

    /// `FQuat::UnrotateVector(v)`: the inverse rotation.
    ///
    /// ```
    /// use putar::{convention::unreal::{self, Rotator}, DVec3};
    /// let q = Rotator::new(0.0, 90.0, 0.0).to_quat();
    /// assert!(unreal::unrotate_vector(q, DVec3::Y).abs_diff_eq(DVec3::X, 1e-15));
    /// ```
    pub fn unrotate_vector<T: Real>(q: Quaternion<T>, v: Vector3<T>) -> Vector3<T> {
        q.inverse_rotate(v)
    }

    /// `FQuat::AngularDistance(b)`: the angle in radians between the rotations (±q alike),
    /// computed with the accurate atan2 form rather than Unreal's acos(2(a·b)² − 1).
    ///
    /// ```
    /// use putar::{convention::unreal::{self, Rotator}, DQuat};
    /// let d = unreal::angular_distance(DQuat::IDENTITY, Rotator::new(0.0, 90.0, 0.0).to_quat());
    /// assert!((d - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    pub fn angular_distance<T: Real>(a: Quaternion<T>, b: Quaternion<T>) -> T {
        a.angle_between(b)
    }

    /// `FQuat::Equals(b, tolerance)`: every component within `tolerance` of b's, or of −b's
    /// (Unreal's default tolerance is 1e-4, `KINDA_SMALL_NUMBER`).
    ///
    /// ```
    /// use putar::{convention::unreal, DQuat};
    /// let q = DQuat::from_rotation_x(1.0);
    /// assert!(unreal::equals(q, -q, 1e-4));
    /// assert!(!unreal::equals(q, DQuat::from_rotation_x(1.01), 1e-4));
    /// ```
    pub fn equals<T: Real>(a: Quaternion<T>, b: Quaternion<T>, tolerance: T) -> bool {
        a.abs_diff_eq(b, tolerance) || a.abs_diff_eq(-b, tolerance)
    }

    /// `FQuat::IsIdentity(tolerance)`: `equals(q, identity, tolerance)` (Unreal's default
    /// tolerance is 1e-8, `SMALL_NUMBER`).
    ///
    /// ```
    /// use putar::{convention::unreal, DQuat};
    /// assert!(unreal::is_identity(-DQuat::IDENTITY, 1e-8));
    /// ```
    pub fn is_identity<T: Real>(q: Quaternion<T>, tolerance: T) -> bool {
        equals(q, Quaternion::IDENTITY, tolerance)
    }

    /// `FQuat::ToSwingTwist(axis, swing, twist)`: q = swing · twist, twist about the unit `axis`.
    ///
    /// ```
    /// use putar::{convention::unreal, DQuat, DVec3};
    /// let q = DQuat::from_rotation_y(0.3) * DQuat::from_rotation_z(0.8);
    /// let (swing, twist) = unreal::to_swing_twist(q, DVec3::Z);
    /// assert!((swing * twist).abs_diff_eq(q, 1e-15) && twist.abs_diff_eq(DQuat::from_rotation_z(0.8), 1e-15));
    /// ```
    pub fn to_swing_twist<T: Real>(q: Quaternion<T>, axis: Vector3<T>) -> (Quaternion<T>, Quaternion<T>) {
        q.swing_twist(axis)
    }

    /// `FQuat::GetTwistAngle(axis)`: the signed twist about the unit `axis`, radians in (−π, π].
    ///
    /// ```
    /// use putar::{convention::unreal, DQuat, DVec3};
    /// assert!((unreal::get_twist_angle(DQuat::from_rotation_z(-0.5), DVec3::Z) + 0.5).abs() < 1e-15);
    /// ```
    pub fn get_twist_angle<T: Real>(q: Quaternion<T>, axis: Vector3<T>) -> T {
        q.twist_angle(axis)
    }

    /// `FQuat::EnforceShortestArcWith(other)`: q negated when q·other < 0, so interpolating
    /// between them takes the short way.
    ///
    /// ```
    /// use putar::{convention::unreal, DQuat};
    /// let q = DQuat::from_rotation_x(1.0);
    /// assert_eq!(unreal::enforce_shortest_arc_with(-q, q), q);
    /// ```
    pub fn enforce_shortest_arc_with<T: Real>(q: Quaternion<T>, other: Quaternion<T>) -> Quaternion<T> {
        if q.dot(other) < T::ZERO {
            -q
        } else {
            q
        }
    }
}

/// Godot's rotations (radians, as Godot): `Basis.from_euler`/`get_euler` with an
/// [`EulerOrder`] (default YXZ; order `ABC` means basis =
/// A·B·C, i.e. intrinsic) and `looking_at`. Godot's frame is [`Frame::GODOT`].
pub mod godot {
    use super::EulerOrder;
    use crate::{Error, Quaternion, Real, Vector3};

    /// Godot's default Euler order (`EULER_ORDER_YXZ`).
    pub const DEFAULT_ORDER: EulerOrder = EulerOrder::YXZ;

    /// `Basis.from_euler(euler, order)` as a quaternion: angles per axis (x, y, z) in radians,
    /// composed as the order says (YXZ: q = q_y q_x q_z).
    ///
    /// ```
    /// use putar::{convention::{godot, EulerOrder}, DQuat, DVec3};
    /// let q = godot::from_euler(DVec3::new(0.1, 0.2, 0.3), EulerOrder::YXZ);
    /// let e = DQuat::from_rotation_y(0.2) * DQuat::from_rotation_x(0.1) * DQuat::from_rotation_z(0.3);
    /// assert!(q.abs_diff_eq(e, 1e-15));
    /// ```
    pub fn from_euler<T: Real>(euler: Vector3<T>, order: EulerOrder) -> Quaternion<T> {
        Quaternion::from_euler(order.intrinsic(), order.pick(euler))
    }

    /// `Basis.get_euler(order)`: angles per axis (x, y, z), radians. At gimbal lock the last
    /// axis of the order gets 0.
    ///
    /// ```
    /// use putar::{convention::{godot, EulerOrder}, DVec3};
    /// let v = DVec3::new(0.1, -0.2, 0.3);
    /// let e = godot::to_euler(godot::from_euler(v, EulerOrder::ZXY), EulerOrder::ZXY);
    /// assert!(e.abs_diff_eq(v, 1e-15));
    /// ```
    pub fn to_euler<T: Real>(q: Quaternion<T>, order: EulerOrder) -> Vector3<T> {
        order.place(q.to_euler(order.intrinsic()).0)
    }

    /// `Basis.looking_at(target, up, use_model_front)` as a quaternion: −Z (or +Z, the model
    /// front, with `use_model_front`) turned to `target`, +Y towards `up`. Errors like Godot's
    /// for a zero target, a zero up or target parallel to up.
    ///
    /// ```
    /// use putar::{convention::godot, DVec3};
    /// let q = godot::try_looking_at(DVec3::X, DVec3::Y, false).unwrap();
    /// assert!((q * -DVec3::Z).abs_diff_eq(DVec3::X, 1e-15));
    /// let m = godot::try_looking_at(DVec3::X, DVec3::Y, true).unwrap();
    /// assert!((m * DVec3::Z).abs_diff_eq(DVec3::X, 1e-15));
    /// assert!(godot::try_looking_at(DVec3::Y, DVec3::Y, false).is_err());
    /// ```
    pub fn try_looking_at<T: Real>(
        target: Vector3<T>,
        up: Vector3<T>,
        use_model_front: bool,
    ) -> Result<Quaternion<T>, Error> {
        let t = target.try_normalize_named("target vector")?;
        let u = up.try_normalize_named("up vector")?;
        let forward = if use_model_front { t } else { -t };
        if u.cross(forward).length_squared() <= T::EPSILON * T::EPSILON {
            return Err(Error::Parallel { what: "target vector and up vector" });
        }
        Ok(Quaternion::look_rotation(forward, u))
    }

    /// [`try_looking_at`] returning the identity on bad input, as Godot does (after printing
    /// its error).
    ///
    /// ```
    /// use putar::{convention::godot, DQuat, DVec3};
    /// assert_eq!(godot::looking_at(DVec3::ZERO, DVec3::Y, false), DQuat::IDENTITY);
    /// ```
    pub fn looking_at<T: Real>(target: Vector3<T>, up: Vector3<T>, use_model_front: bool) -> Quaternion<T> {
        try_looking_at(target, up, use_model_front).unwrap_or(Quaternion::IDENTITY)
    }
}

/// Blender's Euler rotation modes (radians, as Blender's Python API): mode `XYZ` applies x
/// first, then y, then z about the fixed axes (extrinsic; matrix = Rz·Ry·Rx). Blender's frame
/// is [`Frame::BLENDER`].
pub mod blender {
    use super::EulerOrder;
    use crate::{Quaternion, Real, Vector3};

    /// Blender's default rotation mode for objects (`XYZ` Euler).
    pub const DEFAULT_MODE: EulerOrder = EulerOrder::XYZ;

    /// `Euler((x, y, z), mode).to_quaternion()`.
    ///
    /// ```
    /// use putar::{convention::{blender, EulerOrder}, DQuat, DVec3};
    /// let q = blender::from_euler(DVec3::new(0.1, 0.2, 0.3), EulerOrder::XYZ);
    /// let e = DQuat::from_rotation_z(0.3) * DQuat::from_rotation_y(0.2) * DQuat::from_rotation_x(0.1);
    /// assert!(q.abs_diff_eq(e, 1e-15));
    /// ```
    pub fn from_euler<T: Real>(euler: Vector3<T>, mode: EulerOrder) -> Quaternion<T> {
        Quaternion::from_euler(mode.extrinsic(), mode.pick(euler))
    }

    /// `Quaternion.to_euler(mode)`: angles per axis (x, y, z), radians.
    ///
    /// ```
    /// use putar::{convention::{blender, EulerOrder}, DVec3};
    /// let v = DVec3::new(0.4, 0.5, -0.6);
    /// assert!(blender::to_euler(blender::from_euler(v, EulerOrder::ZYX), EulerOrder::ZYX).abs_diff_eq(v, 1e-15));
    /// ```
    pub fn to_euler<T: Real>(q: Quaternion<T>, mode: EulerOrder) -> Vector3<T> {
        mode.place(q.to_euler(mode.extrinsic()).0)
    }
}

/// three.js's `Quaternion` and `Euler` (radians; orders are intrinsic, default XYZ, so
/// `setFromEuler` with order XYZ gives q = q_x q_y q_z). three.js's frame is
/// [`Frame::THREEJS`].
pub mod threejs {
    use super::EulerOrder;
    use crate::{Matrix3, Quaternion, Real, Vector3};

    /// three.js's default `Euler` order (`'XYZ'`).
    pub const DEFAULT_ORDER: EulerOrder = EulerOrder::XYZ;

    /// `Quaternion.setFromEuler(new Euler(x, y, z, order))`.
    ///
    /// ```
    /// use putar::{convention::{threejs, EulerOrder}, DQuat, DVec3};
    /// let q = threejs::set_from_euler(DVec3::new(0.1, 0.2, 0.3), EulerOrder::XYZ);
    /// let e = DQuat::from_rotation_x(0.1) * DQuat::from_rotation_y(0.2) * DQuat::from_rotation_z(0.3);
    /// assert!(q.abs_diff_eq(e, 1e-15));
    /// ```
    pub fn set_from_euler<T: Real>(euler: Vector3<T>, order: EulerOrder) -> Quaternion<T> {
        Quaternion::from_euler(order.intrinsic(), order.pick(euler))
    }

    /// `Euler.setFromQuaternion(q, order)`: angles per axis (x, y, z), radians.
    ///
    /// ```
    /// use putar::{convention::{threejs, EulerOrder}, DVec3};
    /// let v = DVec3::new(0.4, 0.5, -0.6);
    /// assert!(threejs::euler_from_quaternion(threejs::set_from_euler(v, EulerOrder::YZX), EulerOrder::YZX).abs_diff_eq(v, 1e-15));
    /// ```
    pub fn euler_from_quaternion<T: Real>(q: Quaternion<T>, order: EulerOrder) -> Vector3<T> {
        order.place(q.to_euler(order.intrinsic()).0)
    }

    /// `Quaternion.setFromRotationMatrix(m)`: the upper 3×3 must be a pure rotation.
    ///
    /// ```
    /// use putar::{convention::threejs, DQuat};
    /// let q = DQuat::from_rotation_y(0.5);
    /// assert!(threejs::set_from_rotation_matrix(&q.to_mat3()).rotation_eq(q, 1e-15));
    /// ```
    pub fn set_from_rotation_matrix<T: Real>(m: &Matrix3<T>) -> Quaternion<T> {
        Quaternion::from_mat3(m)
    }

    /// `Quaternion.setFromUnitVectors(from, to)`: three.js's contract is unit vectors, so this
    /// is [`Quaternion::from_unit_vectors`] (same precondition, `debug_assert!`ed).
    ///
    /// ```
    /// use putar::{convention::threejs, DVec3};
    /// let q = threejs::set_from_unit_vectors(DVec3::X, DVec3::Y);
    /// assert!((q * DVec3::X).abs_diff_eq(DVec3::Y, 1e-15));
    /// ```
    pub fn set_from_unit_vectors<T: Real>(from: Vector3<T>, to: Vector3<T>) -> Quaternion<T> {
        Quaternion::from_unit_vectors(from, to)
    }

    /// `Quaternion.slerp(b, t)` (shortest path; t is not clamped).
    ///
    /// ```
    /// use putar::{convention::threejs, DQuat};
    /// let q = threejs::slerp(DQuat::IDENTITY, DQuat::from_rotation_z(1.0), 0.5);
    /// assert!(q.abs_diff_eq(DQuat::from_rotation_z(0.5), 1e-15));
    /// ```
    pub fn slerp<T: Real>(a: Quaternion<T>, b: Quaternion<T>, t: T) -> Quaternion<T> {
        a.slerp(b, t)
    }

    /// `Vector3.applyQuaternion(q)`.
    ///
    /// ```
    /// use putar::{convention::threejs, DQuat, DVec3};
    /// let v = threejs::apply_quaternion(DVec3::X, DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2));
    /// assert!(v.abs_diff_eq(DVec3::Y, 1e-15));
    /// ```
    pub fn apply_quaternion<T: Real>(v: Vector3<T>, q: Quaternion<T>) -> Vector3<T> {
        q.rotate(v)
    }
}

/// An engine's Euler-angle convention chosen at run time (by name, as a command line or a
/// scripting layer gets it): one place that maps the name and optional order onto the presets
/// [`unity`], [`unreal`], [`godot`], [`blender`] and [`threejs`]. Units are the engines': Unity
/// (x, y, z) and Unreal (roll, pitch, yaw) in degrees, the others radians per axis (x, y, z).
///
/// ```
/// use putar::{convention::{godot, EngineEuler}, DVec3};
/// let e = EngineEuler::parse("godot", None).unwrap();
/// let v = DVec3::new(0.1, 0.2, 0.3);
/// assert_eq!(e.from_euler(v), godot::from_euler(v, godot::DEFAULT_ORDER));
/// assert!(e.to_euler(e.from_euler(v)).abs_diff_eq(v, 1e-15));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EngineEuler {
    /// [`unity::euler`] / [`unity::euler_angles`] (degrees).
    Unity,
    /// [`unreal::make_from_euler`] / [`unreal::euler`] (roll, pitch, yaw in degrees).
    Unreal,
    /// [`godot::from_euler`] / [`godot::to_euler`] in the given order.
    Godot(EulerOrder),
    /// [`blender::from_euler`] / [`blender::to_euler`] in the given rotation mode.
    Blender(EulerOrder),
    /// [`threejs::set_from_euler`] / [`threejs::euler_from_quaternion`] in the given order.
    ThreeJs(EulerOrder),
}

impl EngineEuler {
    /// The engine names [`EngineEuler::parse`] accepts.
    pub const NAMES: [&'static str; 5] = ["unity", "unreal", "godot", "blender", "threejs"];

    /// From an engine name (one of [`EngineEuler::NAMES`]) and an optional order (`"XYZ"` …,
    /// for Godot, Blender and three.js; the engine's default when `None`, ignored for Unity and
    /// Unreal, whose order is fixed). [`Error::Parse`] names an unknown engine or order.
    ///
    /// ```
    /// use putar::convention::{EngineEuler, EulerOrder};
    /// assert_eq!(EngineEuler::parse("threejs", Some("ZYX")), Ok(EngineEuler::ThreeJs(EulerOrder::ZYX)));
    /// let err = EngineEuler::parse("cryengine", None).unwrap_err();
    /// assert!(err.to_string().contains("\"cryengine\" is not one of unity, unreal"));
    /// assert!(EngineEuler::parse("godot", Some("XYX")).is_err());
    /// ```
    pub fn parse(engine: &str, order: Option<&str>) -> Result<Self, Error> {
        let order_or = |default: EulerOrder| order.map_or(Ok(default), str::parse);
        Ok(match engine {
            "unity" => EngineEuler::Unity,
            "unreal" => EngineEuler::Unreal,
            "godot" => EngineEuler::Godot(order_or(godot::DEFAULT_ORDER)?),
            "blender" => EngineEuler::Blender(order_or(blender::DEFAULT_MODE)?),
            "threejs" => EngineEuler::ThreeJs(order_or(threejs::DEFAULT_ORDER)?),
            other => {
                return Err(Error::Parse {
                    what: "engine",
                    reason: format!("\"{other}\" is not one of {}", Self::NAMES.join(", ")),
                })
            }
        })
    }

    /// The rotation of the engine's Euler angles.
    ///
    /// ```
    /// use putar::{convention::{unity, EngineEuler}, DVec3};
    /// let q = EngineEuler::Unity.from_euler(DVec3::new(30.0, 45.0, 60.0));
    /// assert_eq!(q, unity::euler(30.0, 45.0, 60.0));
    /// ```
    pub fn from_euler<T: Real>(self, angles: Vector3<T>) -> Quaternion<T> {
        match self {
            EngineEuler::Unity => unity::euler(angles.x, angles.y, angles.z),
            EngineEuler::Unreal => unreal::make_from_euler(angles),
            EngineEuler::Godot(order) => godot::from_euler(angles, order),
            EngineEuler::Blender(mode) => blender::from_euler(angles, mode),
            EngineEuler::ThreeJs(order) => threejs::set_from_euler(angles, order),
        }
    }

    /// The engine's Euler angles of a rotation (the inverse of [`EngineEuler::from_euler`]).
    ///
    /// ```
    /// use putar::{convention::{unreal, EngineEuler}, DQuat};
    /// let q = DQuat::from_rotation_z(0.5);
    /// assert_eq!(EngineEuler::Unreal.to_euler(q), unreal::euler(q));
    /// ```
    pub fn to_euler<T: Real>(self, q: Quaternion<T>) -> Vector3<T> {
        match self {
            EngineEuler::Unity => unity::euler_angles(q),
            EngineEuler::Unreal => unreal::euler(q),
            EngineEuler::Godot(order) => godot::to_euler(q, order),
            EngineEuler::Blender(mode) => blender::to_euler(q, mode),
            EngineEuler::ThreeJs(order) => threejs::euler_from_quaternion(q, order),
        }
    }
}

/// Source engine `QAngle` (degrees). Source's frame is [`Frame::SOURCE`]: +X forward, +Y left,
/// +Z up, right-handed.
pub mod source {
    use super::{deg, rad};
    use crate::{EulerSeq, Quaternion, Real};

    /// `QAngle(pitch, yaw, roll)` in degrees: positive pitch looks down, positive yaw turns
    /// left, positive roll lifts the left side; applied roll, then pitch, then yaw:
    /// q = q_z(yaw) q_y(pitch) q_x(roll) (Source's `AngleMatrix`).
    ///
    /// ```
    /// use putar::{convention::source::QAngle, DVec3};
    /// let q = QAngle::new(0.0f64, 90.0, 0.0).to_quat();
    /// assert!((q * DVec3::X).abs_diff_eq(DVec3::Y, 1e-15)); // yaw 90° faces +Y (left)
    /// ```
    #[derive(Clone, Copy, Debug, Default, PartialEq)]
    pub struct QAngle<T> {
        /// Pitch, degrees (positive looks down).
        pub pitch: T,
        /// Yaw, degrees (positive turns left).
        pub yaw: T,
        /// Roll, degrees.
        pub roll: T,
    }

    impl<T: Real> QAngle<T> {
        /// `QAngle(pitch, yaw, roll)`.
        ///
        /// ```
        /// let a = putar::convention::source::QAngle::new(1.0f32, 2.0, 3.0);
        /// assert_eq!((a.pitch, a.yaw, a.roll), (1.0, 2.0, 3.0));
        /// ```
        pub const fn new(pitch: T, yaw: T, roll: T) -> Self {
            Self { pitch, yaw, roll }
        }

        /// `AngleQuaternion`: q = q_z(yaw) q_y(pitch) q_x(roll).
        ///
        /// ```
        /// use putar::{convention::source::QAngle, DVec3};
        /// let q = QAngle::new(30.0f64, 0.0, 0.0).to_quat();
        /// assert!((q * DVec3::X).z < 0.0); // positive pitch looks down
        /// ```
        pub fn to_quat(self) -> Quaternion<T> {
            Quaternion::from_euler(EulerSeq::ZYX, [rad(self.yaw), rad(self.pitch), rad(self.roll)])
        }

        /// The angles of a rotation: pitch in [−90, 90], yaw and roll in [−180, 180]; at
        /// pitch ±90 roll is 0 and yaw carries the rest.
        ///
        /// ```
        /// use putar::convention::source::QAngle;
        /// let a = QAngle::from_quat(QAngle::new(10.0f64, -20.0, 30.0).to_quat());
        /// assert!((a.pitch - 10.0).abs() < 1e-12 && (a.yaw + 20.0).abs() < 1e-12 && (a.roll - 30.0).abs() < 1e-12);
        /// ```
        pub fn from_quat(q: Quaternion<T>) -> Self {
            let ([y, p, r], _) = q.to_euler(EulerSeq::ZYX);
            Self { pitch: deg(p), yaw: deg(y), roll: deg(r) }
        }
    }
}

/// glTF 2.0 node rotations: a unit quaternion stored `[x, y, z, w]`. glTF's frame is
/// [`Frame::GLTF`].
pub mod gltf {
    use crate::{Error, Quaternion, Real};

    /// Reads a node's `rotation` array: non-finite or zero values are an error; anything
    /// else is normalized (the spec requires unit quaternions; exporters round).
    ///
    /// ```
    /// use putar::{convention::gltf, DQuat};
    /// let q = gltf::node_rotation([0.0, 0.0, 0.0, 2.0f64]).unwrap();
    /// assert_eq!(q, DQuat::IDENTITY);
    /// assert!(gltf::node_rotation([0.0f64; 4]).is_err());
    /// ```
    pub fn node_rotation<T: Real>(xyzw: [T; 4]) -> Result<Quaternion<T>, Error> {
        let q = Quaternion::from_array(xyzw);
        if !q.is_finite() {
            return Err(Error::NonFinite { what: "glTF node rotation" });
        }
        if q.length_squared() == T::ZERO {
            return Err(Error::ZeroLength { what: "glTF node rotation", length: 0.0 });
        }
        Ok(q.normalize())
    }

    /// Writes a rotation as a node's `rotation` array (normalized, `[x, y, z, w]`).
    ///
    /// ```
    /// use putar::{convention::gltf, DQuat};
    /// assert_eq!(gltf::to_node_rotation(DQuat::IDENTITY * 3.0), [0.0, 0.0, 0.0, 1.0]);
    /// ```
    pub fn to_node_rotation<T: Real>(q: Quaternion<T>) -> [T; 4] {
        q.normalize().to_array()
    }
}
