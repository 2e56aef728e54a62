"""putar: quaternion rotations for game engines and the tools around them.

``putar.Rotation`` is a drop-in replacement for ``scipy.spatial.transform.Rotation``
(scipy 1.17 API and semantics, N-d shapes, same exceptions and messages), computed by the
Rust core crate ``putar`` with the GIL released. ``putar.Slerp`` and ``putar.RotationSpline``
follow scipy's classes of the same names.

Conventions: quaternions are stored x, y, z, w (scalar last) unless ``scalar_first=True``;
rotations are active and act on column vectors; ``p * q`` applies ``q`` first; angles are
radians unless ``degrees=True``.
"""

from __future__ import annotations

import itertools
import math
import operator
import re
import warnings

import numpy as np

from . import _putar
from ._putar import fast_apply as _fast_apply
from ._putar import fast_approx_equal as _fast_approx_equal
from ._putar import fast_as_davenport as _fast_as_davenport
from ._putar import fast_as_euler as _fast_as_euler
from ._putar import fast_as_matrix as _fast_as_matrix
from ._putar import fast_as_mrp as _fast_as_mrp
from ._putar import fast_as_quat as _fast_as_quat
from ._putar import fast_from_davenport as _fast_from_davenport
from ._putar import fast_as_rotvec as _fast_as_rotvec
from ._putar import fast_from_euler as _fast_from_euler
from ._putar import fast_from_matrix as _fast_from_matrix
from ._putar import fast_from_mrp as _fast_from_mrp
from ._putar import fast_from_quat as _fast_from_quat
from ._putar import fast_from_rotvec as _fast_from_rotvec
from ._putar import fast_identity as _fast_identity
from ._putar import fast_init as _fast_init
from ._putar import fast_inv as _fast_inv
from ._putar import fast_magnitude as _fast_magnitude
from ._putar import fast_mul as _fast_mul
from ._putar import fast_pow as _fast_pow
from ._putar import fast_slerp as _fast_slerp

__all__ = [
    "Rotation",
    "Slerp",
    "RotationSpline",
    "swing_twist",
    "convert_frame",
    "convert_vectors",
    "from_engine_euler",
    "as_engine_euler",
    "slerp",
    "squad",
    "bspline",
    "RotationTrack",
    "compress",
    "decompress",
]

_SEQ_AXES_MSG = "Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', 'Z'], got {}"
_GIMBAL_MSG = (
    "Gimbal lock detected. Setting third angle to zero since it is not possible "
    "to uniquely determine all angles."
)


def _f64(x):
    """float64 view or copy of array-like `x` (scipy promotes every numpy input to float64)."""
    a = np.asarray(x)
    if a.dtype != np.float64:
        if a.dtype.kind not in "biuf":
            a = np.asarray(x, dtype=np.float64)
        else:
            a = a.astype(np.float64)
    return a


def _c(a):
    return np.ascontiguousarray(a, dtype=np.float64)


def _broadcastable(s1, s2):
    try:
        np.broadcast_shapes(s1, s2)
        return True
    except ValueError:
        return False


def _check_seq(seq, max_len=3, exact=False, upto=False):
    if not isinstance(seq, str):
        raise TypeError(f"Expected `seq` to be a string, got {type(seq).__name__}")
    n = len(seq)
    if exact:
        if n != 3:
            raise ValueError(f"Expected 3 axes, got {seq}.")
    elif n < 1 or n > max_len:
        raise ValueError(
            f"Expected axis specification to be a non-empty string of {'upto' if upto else 'up to'} 3 characters, "
            f"got {seq}"
        )
    intrinsic = re.match(r"^[XYZ]{1,3}$", seq) is not None
    extrinsic = re.match(r"^[xyz]{1,3}$", seq) is not None
    if not (intrinsic or extrinsic):
        raise ValueError(_SEQ_AXES_MSG.format(seq))
    if any(seq[i] == seq[i + 1] for i in range(n - 1)):
        raise ValueError(f"Expected consecutive axes to be different, got {seq}")
    return intrinsic


# The 24 valid 3-letter sequences: a set lookup instead of the full check for the common case.
_SEQ3 = frozenset(
    "".join(t)
    for c in ("xyz", "XYZ")
    for t in itertools.product(c, repeat=3)
    if t[0] != t[1] and t[1] != t[2]
)


def _pad_seq(seq):
    """Extend a 1- or 2-letter sequence to 3 letters (the extra axes get angle 0)."""
    s = seq
    for c in "xyz" if seq.islower() else "XYZ":
        if len(s) == 3:
            break
        if c != s[-1]:
            s = s + c
    return s


def _check_order(order):
    if order in ("e", "extrinsic"):
        return True
    if order in ("i", "intrinsic"):
        return False
    raise ValueError(
        "order should be 'e'/'extrinsic' for extrinsic sequences or 'i'/'intrinsic' "
        f"for intrinsic sequences, got {order}"
    )


def _check_shape(shape):
    if shape is None:
        return ()
    if isinstance(shape, (int, np.integer)) and not isinstance(shape, bool):
        return (int(shape),)
    if isinstance(shape, tuple) and all(
        isinstance(x, (int, np.integer)) and not isinstance(x, bool) for x in shape
    ):
        return tuple(int(x) for x in shape)
    raise ValueError("`shape` must be an int or a tuple of ints or None.")


def _as_rng(rng):
    if isinstance(rng, (np.random.Generator, np.random.RandomState)):
        return rng
    return np.random.default_rng(rng)


class Rotation:
    """Rotations in 3 dimensions, scipy-compatible (``scipy.spatial.transform.Rotation``).

    A ``Rotation`` holds one rotation (``single`` is True, ``shape == ()``) or an N-d array of
    rotations (``shape`` is the leading shape of the stored ``(..., 4)`` quaternion array).
    Construct it with the ``from_*`` class methods; read it with the ``as_*`` methods.
    """

    __slots__ = ("_quat", "_single", "__weakref__")

    def __init__(self, quat, normalize=True, copy=True, scalar_first=False):
        if _fast_init(self, quat, normalize, copy, scalar_first):
            return
        q = _f64(quat)
        if q.ndim == 0 or q.shape[-1] != 4:
            raise ValueError(f"Expected `quat` to have shape (..., 4), got {q.shape}.")
        self._single = q.ndim == 1
        if self._single:
            q = q[None, :]
        if normalize or scalar_first:
            q = _putar.from_quat(_c(q), scalar_first, normalize)
        elif copy:
            q = np.array(q, dtype=np.float64, copy=True)
        self._quat = q

    @staticmethod
    def _raw(quat, single=None):
        r = object.__new__(Rotation)
        if single is None:
            single = quat.ndim == 1
        if quat.ndim == 1:
            quat = quat[None, :]
        r._quat = quat
        r._single = single
        return r

    def _out(self, arr):
        return arr[0] if self._single else arr

    # ----------------------------------------------------------------- constructors
    @staticmethod
    def from_quat(quat, *, scalar_first=False):
        """Initialize from quaternions (x, y, z, w; or w, x, y, z with ``scalar_first``),
        normalized. Shape ``(4,)`` gives a single rotation, ``(..., 4)`` an array of them.
        Raises ValueError for zero-norm (or NaN-norm) quaternions."""
        r = _fast_from_quat(Rotation, quat, scalar_first)
        if r is not None:
            return r
        return Rotation(quat, normalize=True, scalar_first=scalar_first)

    @staticmethod
    def from_matrix(matrix, *, assume_valid=False):
        """Initialize from rotation matrices ``(3, 3)`` or ``(..., 3, 3)``. Matrices that are
        not orthogonal are replaced by the nearest rotation (orthogonal polar factor); a
        non-positive determinant raises ValueError. ``assume_valid=True`` skips the checks."""
        r = _fast_from_matrix(Rotation, matrix, assume_valid)
        if r is not None:
            return r
        m = _f64(matrix)
        if m.ndim < 2 or m.shape[-2:] != (3, 3):
            raise ValueError(
                f"Expected `matrix` to have shape (..., 3, 3), got {m.shape}"
            )
        q, bad_det, bad_fin = _putar.from_matrix(_c(m), bool(assume_valid))
        flat = m.reshape(-1, 3, 3)
        if bad_det >= 0 and (bad_fin < 0 or bad_det < bad_fin):
            raise ValueError(
                "Non-positive determinant (left-handed or null coordinate frame) in "
                f"rotation matrix {bad_det}: {flat[bad_det]}."
            )
        if bad_fin >= 0:
            raise np.linalg.LinAlgError("SVD did not converge")
        return Rotation._raw(q)

    @staticmethod
    def from_rotvec(rotvec, degrees=False):
        """Initialize from rotation vectors (axis × angle), ``(3,)`` or ``(..., 3)``."""
        r = _fast_from_rotvec(Rotation, rotvec, degrees)
        if r is not None:
            return r
        v = _f64(rotvec)
        if v.ndim == 0 or v.shape[-1] != 3:
            want = "(3,) or (N, 3)" if v.ndim < 3 else "(..., 3)"
            raise ValueError(f"Expected `rot_vec` to have shape {want}, got {v.shape}")
        return Rotation._raw(_putar.from_rotvec(_c(v), math.pi / 180 if degrees else 1.0))

    @staticmethod
    def from_mrp(mrp):
        """Initialize from modified Rodrigues parameters ``(3,)`` or ``(..., 3)``."""
        r = _fast_from_mrp(Rotation, mrp)
        if r is not None:
            return r
        v = _f64(mrp)
        if v.ndim == 0 or v.shape[-1] != 3:
            want = "(3,) or (N, 3)" if v.ndim < 3 else "(..., 3)"
            raise ValueError(f"Expected `mrp` to have shape {want}, got {v.shape}")
        return Rotation._raw(_putar.from_mrp(_c(v)))

    @staticmethod
    def from_euler(seq, angles, degrees=False):
        """Initialize from Euler angles. ``seq``: up to 3 letters, lowercase extrinsic
        ('xyz') or uppercase intrinsic ('XYZ'); ``angles`` shape ``(len(seq),)`` for one
        rotation or ``(..., len(seq))`` (a scalar or ``(N,)`` for a 1-letter sequence)."""
        r = _fast_from_euler(Rotation, seq, angles, degrees)
        if r is not None:
            return r
        a = _f64(angles)
        if type(seq) is not str or seq not in _SEQ3:
            _check_seq(seq, upto=a.ndim < 3)
        n = len(seq)
        if a.ndim == 0:
            a = a[None]
        if a.shape[-1] != n:
            raise ValueError(
                "Expected last dimension of `angles` to match number of sequence axes "
                f"specified, got {a.shape[-1]}."
            )
        single = a.ndim == 1
        if n < 3:
            pad = np.zeros(a.shape[:-1] + (3 - n,))
            a = np.concatenate([a, pad], axis=-1)
            seq = _pad_seq(seq)
        q = _putar.from_euler(seq, _c(a), math.pi / 180 if degrees else 1.0)
        return Rotation._raw(q, single)

    @staticmethod
    def from_davenport(axes, order, angles, degrees=False):
        """Initialize from Davenport angles about 1 to 3 axes ``(n, 3)`` or ``(..., n, 3)``
        (consecutive axes must be orthogonal); ``order`` is 'e'/'extrinsic' or
        'i'/'intrinsic'; ``angles`` shape ``(n,)`` or ``(..., n)`` (broadcast with the axes)."""
        r = _fast_from_davenport(Rotation, axes, order, angles, degrees)
        if r is not None:
            return r
        extrinsic = _check_order(order)
        ax = _f64(axes)
        if ax.ndim == 0 or ax.shape[-1] != 3:
            raise ValueError("Axes must be vectors of length 3.")
        if ax.ndim == 1:
            ax = ax[None, :]
        a = _f64(angles)
        if a.ndim == 0:
            a = a[None]
        n = ax.shape[-2]
        if n < 1 or n > 3:
            raise ValueError(f"Expected up to 3 axes, got {n}")
        ax = ax / np.linalg.norm(ax, axis=-1, keepdims=True)
        bad = np.zeros(ax.shape[:-2], dtype=bool)
        for k in range(n - 1):
            bad |= np.abs(np.sum(ax[..., k, :] * ax[..., k + 1, :], axis=-1)) > 1e-7
        if np.any(bad):
            raise ValueError("Consecutive axes must be orthogonal.")
        if degrees:
            a = np.deg2rad(a)
        if not _broadcastable(ax.shape[:-1], a.shape) or ax.shape[-2] != a.shape[-1]:
            if ax.ndim < 3 and a.ndim < 2:
                raise ValueError(
                    f"Expected `angles` to match number of axes, got {a.shape[-1]} angles "
                    f"and {n} axes."
                )
            raise ValueError(
                f"Expected `angles` to match number of axes, got {a.shape} angles "
                f"and {ax.shape} axes."
            )
        lead = np.broadcast_shapes(ax.shape[:-2], a.shape[:-1])
        axb = _c(np.broadcast_to(ax, lead + (n, 3)).reshape(-1, n, 3)) if ax.shape[:-2] != () else _c(ax[None])
        anb = _c(np.broadcast_to(a, lead + (n,)).reshape(-1, n))
        q = _putar.from_davenport(axb, anb, extrinsic).reshape(lead + (4,))
        return Rotation._raw(q)

    @staticmethod
    def identity(num=None, *, shape=None):
        """The identity rotation: single (``num=None``), ``num`` of them, or ``shape``."""
        if num is None and shape is None:
            return _fast_identity(Rotation)
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` or `shape` can be specified.")
        if num is not None:
            shape = (operator.index(num),)
        else:
            shape = _check_shape(shape)
        q = np.zeros(tuple(shape) + (4,))
        q[..., 3] = 1.0
        return Rotation._raw(q)

    @staticmethod
    def random(num=None, rng=None, *, shape=None, random_state=None):
        """Uniformly distributed random rotations (normalized Gaussian 4-vectors; the same
        stream as scipy for the same ``rng``)."""
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` or `shape` can be specified.")
        if random_state is not None:
            if rng is not None:
                raise TypeError("Cannot pass both `rng` and `random_state`.")
            if isinstance(random_state, (np.random.Generator, np.random.RandomState)):
                gen = random_state
            elif random_state is None:
                gen = np.random.mtrand._rand
            else:
                gen = np.random.RandomState(random_state)
        else:
            gen = _as_rng(rng)
        if num is not None:
            size = (num, 4)
        elif shape is not None:
            size = _check_shape(shape) + (4,)
        else:
            size = (4,)
        return Rotation(gen.normal(size=size), normalize=True, copy=False)

    @staticmethod
    def concatenate(rotations):
        """Concatenate a sequence of Rotation objects (single ones count as one each)."""
        if isinstance(rotations, Rotation):
            return Rotation(rotations.as_quat(), normalize=False, copy=True)
        if not all(isinstance(x, Rotation) for x in rotations):
            raise TypeError("input must contain Rotation objects only")
        quats = np.concatenate([np.atleast_2d(x.as_quat()) for x in rotations])
        return Rotation._raw(quats, False)

    @staticmethod
    def align_vectors(a, b, weights=None, return_sensitivity=False):
        """Estimate the rotation C minimising Σ wᵢ |aᵢ − C bᵢ|² (Wahba's problem).

        Returns ``(rotation, rssd)`` or ``(rotation, rssd, sensitivity)``. One pair, or one
        infinite weight, aligns that primary pair exactly."""
        a_in = _f64(a)
        b_in = _f64(b)
        a2 = np.atleast_2d(a_in)
        b2 = np.atleast_2d(b_in)
        if a2.shape[-1] != 3:
            raise ValueError(f"Expected input `a` to have shape (3,) or (N, 3), got {a_in.shape}")
        if b2.shape[-1] != 3:
            raise ValueError(f"Expected input `b` to have shape (3,) or (N, 3), got {b_in.shape}")
        if a2.shape != b2.shape:
            raise ValueError(
                "Expected inputs `a` and `b` to have same shapes"
                f", got {a_in.shape} and {b_in.shape} respectively."
            )
        if a2.ndim > 2:
            raise ValueError(
                "Expected inputs `a` and `b` to have shape (3,) or (N, 3), got "
                f"{a_in.shape} and {b_in.shape} respectively."
            )
        n = a2.shape[0]
        if weights is None:
            w = np.ones(n)
        else:
            w = _f64(weights)
            if w.ndim != 1:
                raise ValueError(f"Expected `weights` to be 1 dimensional, got shape {w.shape}.")
            if n > 1 and w.shape[0] != n:
                raise ValueError(
                    "Expected `weights` to have number of values equal to number of input "
                    f"vectors, got {w.shape[0]} values and {n} vectors."
                )
            if np.any(w < 0):
                raise ValueError("`weights` may not contain negative values")
            if n == 1 and w.shape[0] != 1:
                w = w[:1]
        n_inf = 1 if n == 1 else int(np.sum(w == np.inf))
        if n_inf > 1:
            raise ValueError("Only one infinite weight is allowed")
        if n_inf == 1 and return_sensitivity:
            raise ValueError(
                "Cannot return sensitivity matrix with an infinite weight or one vector pair"
            )
        if n_inf == 1:
            idx = 0 if n == 1 else int(np.argmax(w == np.inf))
            if np.linalg.norm(a2[idx]) == 0 or np.linalg.norm(b2[idx]) == 0:
                raise ValueError("Cannot align zero length primary vectors")
        if not (np.all(np.isfinite(a2)) and np.all(np.isfinite(b2))):
            q = np.full(4, np.nan)
            res = (Rotation._raw(q), np.nan)
            return res + (np.full((3, 3), np.nan),) if return_sensitivity else res
        q, rssd, sens = _putar.align_vectors(_c(a2), _c(b2), _c(w))
        rot = Rotation._raw(q)
        if return_sensitivity:
            return rot, float(rssd), sens
        return rot, float(rssd)

    @staticmethod
    def create_group(group, axis="Z"):
        """The rotation group 'I' (icosahedral), 'O' (octahedral), 'T' (tetrahedral), 'Dn'
        (dihedral) or 'Cn' (cyclic, n ≥ 1); ``axis`` is the main axis of Cn and Dn."""
        if not isinstance(group, str):
            raise ValueError("`group` argument must be a string")
        permitted = ["x", "y", "z", "X", "Y", "Z"]
        if axis not in permitted:
            raise ValueError("`axis` must be one of " + ", ".join(permitted))
        if not (group in ("I", "O", "T") or (group[:1] in ("C", "D") and group[1:].isdigit())):
            raise ValueError("`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'")
        if group[:1] in ("C", "D") and int(group[1:]) < 1:
            raise ValueError("Group order must be positive")
        return Rotation._raw(_putar.group(group, "xyz".index(axis.lower())), False)

    # ----------------------------------------------------------------- conversions
    def as_quat(self, canonical=False, *, scalar_first=False):
        """Quaternions (x, y, z, w; or w, x, y, z with ``scalar_first``), shape ``(4,)`` or
        ``(..., 4)``. ``canonical=True`` picks w ≥ 0 (first non-zero of x, y, z positive
        when w = 0)."""
        if self._single:
            q = _fast_as_quat(self, canonical, scalar_first)
            if q is not None:
                return q
        if canonical or scalar_first:
            q = _putar.as_quat(self._quat, bool(canonical), bool(scalar_first))
        else:
            q = self._quat.copy()
        return self._out(q)

    def as_matrix(self):
        """Rotation matrices, shape ``(3, 3)`` or ``(..., 3, 3)``."""
        if self._single:
            m = _fast_as_matrix(self)
            if m is not None:
                return m
        return self._out(_putar.as_matrix(self._quat))

    def as_rotvec(self, degrees=False):
        """Rotation vectors (unit axis × angle, angle in [0, π])."""
        if self._single:
            v = _fast_as_rotvec(self, degrees)
            if v is not None:
                return v
        return self._out(_putar.as_rotvec(self._quat, 180 / math.pi if degrees else 1.0))

    def as_mrp(self):
        """Modified Rodrigues parameters (|p| ≤ 1)."""
        if self._single:
            v = _fast_as_mrp(self)
            if v is not None:
                return v
        return self._out(_putar.as_mrp(self._quat))

    def as_euler(self, seq, degrees=False, *, suppress_warnings=False):
        """Euler angles in the 3-letter sequence ``seq`` (scipy's ranges: first and third in
        [−π, π], middle in [−π/2, π/2] or [0, π]). At gimbal lock the third angle is set to
        zero and a UserWarning is issued unless ``suppress_warnings``."""
        if self._single:
            e = _fast_as_euler(self, seq, degrees)
            if e is not None:
                return e
        if type(seq) is not str or seq not in _SEQ3:
            _check_seq(seq, exact=True)
        e, lock = _putar.as_euler(self._quat, seq, 180 / math.pi if degrees else 1.0)
        if lock and not suppress_warnings:
            warnings.warn(_GIMBAL_MSG, UserWarning, stacklevel=2)
        return self._out(e)

    def as_davenport(self, axes, order, degrees=False, *, suppress_warnings=False):
        """Davenport angles about ``axes`` ``(3, 3)`` or ``(..., 3, 3)`` (axis 1 ⊥ axis 2 ⊥
        axis 3; broadcast with the rotations), in the order of the axes. At gimbal lock the
        third angle is set to zero and a UserWarning is issued unless ``suppress_warnings``."""
        if self._single:
            e = _fast_as_davenport(self, axes, order, degrees)
            if e is not None:
                return e
        extrinsic = _check_order(order)
        ax = _f64(axes)
        if ax.ndim < 2 or ax.shape[-2] != 3:
            if ax.ndim == 2 and self._quat.ndim < 3:
                raise ValueError(f"Expected 3 axes, got {ax.shape[0]}.")
            raise ValueError(f"Expected 3 axes, got {ax.shape}.")
        if ax.shape[-1] != 3:
            raise ValueError("Axes must be vectors of length 3.")
        qlead = self._quat.shape[:-1]
        if not _broadcastable(ax.shape[:-2], qlead):
            raise ValueError(
                f"Expected `axes` to match number of rotations, got {ax.shape} axes "
                f"and {self._quat.shape} rotations."
            )
        ax = ax / np.linalg.norm(ax, axis=-1, keepdims=True)
        d01 = np.sum(ax[..., 0, :] * ax[..., 1, :], axis=-1)
        d12 = np.sum(ax[..., 1, :] * ax[..., 2, :], axis=-1)
        if np.any((d01 >= 1e-7) | (d12 >= 1e-7)):
            raise ValueError("Consecutive axes must be orthogonal.")
        lead = np.broadcast_shapes(ax.shape[:-2], qlead)
        qb = _c(np.broadcast_to(self._quat, lead + (4,)).reshape(-1, 4))
        if ax.shape[:-2] == ():
            axb = _c(ax[None])
        else:
            axb = _c(np.broadcast_to(ax, lead + (3, 3)).reshape(-1, 3, 3))
        e, lock = _putar.as_davenport(qb, axb, extrinsic, 180 / math.pi if degrees else 1.0)
        if lock and not suppress_warnings:
            warnings.warn(_GIMBAL_MSG, UserWarning, stacklevel=2)
        e = e.reshape(lead + (3,))
        return self._out(e)

    # ----------------------------------------------------------------- operations
    def apply(self, vectors, inverse=False):
        """Rotate vectors ``(3,)`` or ``(..., 3)`` (broadcast against the rotation shape);
        ``inverse=True`` applies the inverse rotation."""
        r = _fast_apply(self, vectors, inverse)
        if r is not None:
            return r
        v = _f64(vectors)
        single_vector = v.ndim == 1
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected input of shape (..., 3), got {v.shape}.")
        if single_vector:
            v = v[None, :]
        qs = self._quat.shape[:-1]
        vs = v.shape[:-1]
        if qs == vs or qs == (1,) or vs == (1,) and len(qs) == 1:
            out_lead = vs if qs == (1,) else qs
            qa, va = self._quat, v
        else:
            try:
                out_lead = np.broadcast_shapes(qs, vs)
            except ValueError:
                if len(qs) < 2 and len(vs) < 2:
                    msg = f"Cannot broadcast {qs[0]} rotations to {vs[0]} vectors."
                else:
                    msg = f"Cannot broadcast {qs} rotations to {v.shape} vectors."
                raise ValueError(msg) from None
            qa = np.broadcast_to(self._quat, out_lead + (4,))
            va = np.broadcast_to(v, out_lead + (3,))
        qa = qa if qa.shape[:-1] in ((1,), out_lead) and qa.flags.c_contiguous else _c(qa)
        va = va if va.shape[:-1] in ((1,), out_lead) and va.flags.c_contiguous else _c(va)
        if not va.flags.c_contiguous or va.dtype != np.float64:
            va = _c(va)
        r = _putar.apply(qa, va, bool(inverse), list(out_lead) + [3])
        if self._single and single_vector:
            return r[0]
        return r

    def __mul__(self, other):
        """Composition: ``(p * q).apply(v) == p.apply(q.apply(v))``."""
        r = _fast_mul(Rotation, self, other)
        if r is not None:
            return r
        if not isinstance(other, Rotation):
            return NotImplemented
        s1, s2 = self._quat.shape, other._quat.shape
        if s1 == s2 or s1[:-1] == (1,) or s2[:-1] == (1,):
            q = _putar.compose(self._quat, other._quat)
        else:
            if not _broadcastable(s1, s2):
                raise ValueError(
                    f"Cannot broadcast {s1[:-1]} rotations in first to {s2[:-1]} rotations "
                    "in second object."
                )
            sh = np.broadcast_shapes(s1, s2)
            q = _putar.compose(_c(np.broadcast_to(self._quat, sh)), _c(np.broadcast_to(other._quat, sh)))
        return Rotation._raw(q, self._single and other._single)

    def __pow__(self, n, modulus=None):
        """Rotation about the same axis by ``n`` times the angle (angle taken in [0, π])."""
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if self._single:
            r = _fast_pow(Rotation, self, n)
            if r is not None:
                return r
        if isinstance(n, np.ndarray) or (hasattr(n, "shape") and hasattr(n, "dtype")):
            n = np.asarray(n)
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        n = float(n)
        if n == 0:
            q = np.zeros_like(self._quat)
            q[..., 3] = 1
        elif n == -1:
            q = _putar.inv(self._quat)
        elif n == 1:
            q = self._quat.copy()
        else:
            q = _putar.power(self._quat, n)
        return Rotation._raw(q, self._single)

    def inv(self):
        """The inverse rotations."""
        if self._single:
            r = _fast_inv(Rotation, self)
            if r is not None:
                return r
        return Rotation._raw(_putar.inv(self._quat), self._single)

    def magnitude(self):
        """Rotation angles in radians, in [0, π]."""
        if self._single:
            m = _fast_magnitude(self)
            if m is not None:
                return m
        m = _putar.magnitude(self._quat)
        return m[0] if self._single else m

    def approx_equal(self, other, atol=None, degrees=False):
        """Whether each rotation is within ``atol`` (default 1e-8 rad) of ``other``."""
        if atol is None:
            if degrees:
                warnings.warn(
                    "atol must be set to use the degrees flag, defaulting to 1e-8 radians.",
                    stacklevel=2,
                )
            atol = 1e-8
        elif degrees:
            atol = np.deg2rad(atol)
        if self._single:
            r = _fast_approx_equal(self, other, atol)
            if r is not None:
                return r
        s1, s2 = self._quat.shape, other._quat.shape
        if not _broadcastable(s1, s2):
            if len(s1) < 3 and len(s2) < 3:
                raise ValueError(
                    f"Expected broadcastable shapes in both rotations, got {s1[0]} "
                    f"rotations in first and {s2[0]} rotations in second object."
                )
            raise ValueError(
                f"Expected broadcastable shapes in both rotations, got {s1[:-1]} "
                f"rotations in first and {s2[:-1]} rotations in second object."
            )
        sh = np.broadcast_shapes(s1, s2)
        a = self._quat if s1 == sh or s1[:-1] == (1,) else _c(np.broadcast_to(self._quat, sh))
        b = other._quat if s2 == sh or s2[:-1] == (1,) else _c(np.broadcast_to(other._quat, sh))
        ang = _putar.angle_between(a, b, list(sh[:-1]))
        res = ang < atol
        if self._single and other._single:
            return res[0]
        return res

    def mean(self, weights=None, axis=None):
        """Markley's weighted mean rotation (dominant eigenvector of Σ wᵢ qᵢ qᵢᵀ), reduced
        over ``axis`` (None: all axes)."""
        quat = self._quat
        if quat.shape[0] == 0 and quat.ndim == 2:
            raise ValueError("Mean of an empty rotation set is undefined.")
        if quat.size == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        nd = quat.ndim - 1
        all_axes = tuple(range(nd))
        if axis is None:
            axis = all_axes
        elif isinstance(axis, (int, np.integer)) and not isinstance(axis, bool):
            axis = (int(axis),)
        if not isinstance(axis, tuple):
            raise ValueError("`axis` must be None, int, or tuple of ints.")
        if axis != () and (min(axis) < -nd or max(axis) > nd - 1):
            raise ValueError(
                f"axis {axis} is out of bounds for rotation with shape {quat.shape[:-1]}."
            )
        axis = tuple(sorted(set(x % nd for x in axis)))
        if weights is None:
            w = np.ones(quat.shape[:-1])
        else:
            w = _f64(weights)
            if quat.ndim < 3:
                if w.ndim != 1:
                    raise ValueError(f"Expected `weights` to be 1 dimensional, got {w.shape}.")
                if w.shape[0] != quat.shape[0]:
                    raise ValueError(
                        "Expected `weights` to have number of values equal to number of "
                        f"rotations, got {w.shape[0]} values and {quat.shape[0]} rotations."
                    )
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            if not _broadcastable(quat.shape[:-1], w.shape):
                raise ValueError(
                    "Expected `weights` to be broadcastable to rotation shape, got shape "
                    f"{w.shape} for {quat.shape[:-1]} rotations."
                )
            w = np.broadcast_to(w, quat.shape[:-1])
        keep = tuple(i for i in all_axes if i not in axis)
        order = keep + axis
        qm = np.transpose(quat, order + (nd,))
        wm = np.transpose(w, order)
        keep_shape = qm.shape[: len(keep)]
        g = int(np.prod(keep_shape)) if keep_shape else 1
        qm = _c(qm.reshape(g, -1, 4))
        wm = _c(wm.reshape(g, -1))
        res = _putar.mean(qm, wm).reshape(keep_shape + (4,))
        return Rotation._raw(res)

    def reduce(self, left=None, right=None, return_indices=False):
        """Reduce each rotation by the groups ``left``/``right`` to its smallest-magnitude
        equivalent l * r * rt (l from ``left``, rt from ``right``)."""
        if left is None and right is None:
            reduced, li, ri = self._quat.copy(), None, None
        else:
            empty = np.zeros((0, 4))
            lq = _c(np.atleast_2d(left.as_quat())) if left is not None else empty
            rq = _c(np.atleast_2d(right.as_quat())) if right is not None else empty
            reduced, li, ri = _putar.reduce(_c(self._quat.reshape(-1, 4)), lq, rq)
            li = li.astype(np.intp) if left is not None else None
            ri = ri.astype(np.intp) if right is not None else None
        rot = Rotation._raw(reduced, self._single)
        if return_indices:
            return rot, li, ri
        return rot

    # ----------------------------------------------------------------- container protocol
    @property
    def single(self):
        """Whether this object holds a single rotation."""
        return self._single

    @property
    def shape(self):
        """Leading shape of the rotation array (``()`` for a single rotation)."""
        return () if self._single else self._quat.shape[:-1]

    def __len__(self):
        if self._single:
            raise TypeError("Single rotation has no len().")
        return self._quat.shape[0]

    def __bool__(self):
        return True

    def __getitem__(self, indexer):
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        if isinstance(indexer, np.ndarray) and indexer.dtype.kind in "iu" and self._quat.shape[0] == 0:
            raise IndexError("cannot do a non-empty take from an empty axes.")
        # Like scipy: the index applies to the leading axes as one item (a tuple index is a
        # fancy index along axis 0).
        q = self._quat[indexer, ...]
        if q.ndim == 1:
            return Rotation._raw(q.copy(), True)
        return Rotation._raw(np.array(q, copy=True), False)

    def __setitem__(self, indexer, value):
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        if not isinstance(value, Rotation):
            raise TypeError("value must be a Rotation object")
        q = self._quat.copy()
        q[indexer] = value.as_quat()
        self._quat = q

    def __iter__(self):
        if self._single:
            raise TypeError("Single rotation is not iterable.")
        for i in range(self._quat.shape[0]):
            yield self[i]

    def __getstate__(self):
        return (self._quat, self._single)

    def __setstate__(self, state):
        quat, single = state
        self._quat = np.array(quat, dtype=np.float64, copy=True)
        self._single = single

    def __reduce__(self):
        return (_rebuild, (type(self), self._quat, self._single))

    def __copy__(self):
        return Rotation._raw(self._quat.copy(), self._single)

    def __deepcopy__(self, memo):
        return Rotation._raw(self._quat.copy(), self._single)

    def __repr__(self):
        m = f"{self.as_matrix()!r}".splitlines()
        m[1:] = [" " * 21 + line for line in m[1:]]
        return "Rotation.from_matrix(" + "\n".join(m) + ")"


def _rebuild(cls, quat, single):
    return Rotation._raw(np.array(quat, dtype=np.float64, copy=True), single)


class Slerp:
    """Spherical linear interpolation of rotations at strictly increasing ``times``
    (scipy-compatible ``scipy.spatial.transform.Slerp``)."""

    def __init__(self, times, rotations):
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single or len(rotations) <= 1:
            raise ValueError("`rotations` must be a sequence of at least 2 rotations.")
        q = rotations._quat
        if q.ndim > 2:
            raise ValueError("Rotations with more than 1 leading dimension are not supported.")
        times = _f64(times)
        if times.ndim != 1:
            raise ValueError(
                "Expected times to be specified in a 1 dimensional array, got "
                f"{times.ndim} dimensions."
            )
        if times.shape[0] != len(rotations):
            raise ValueError(
                "Expected number of rotations to be equal to number of timestamps given, "
                f"got {len(rotations)} rotations and {times.shape[0]} timestamps."
            )
        self.times = times
        self.timedelta = np.diff(times)
        if np.any(self.timedelta <= 0):
            raise ValueError("Times must be in strictly increasing order.")
        self._keys = _c(q)
        self._times = _c(times)
        self.rotations = rotations[:-1]
        self.rotvecs = (self.rotations.inv() * rotations[1:]).as_rotvec()

    def __call__(self, times):
        """Interpolated rotations at ``times`` (scalar → single rotation; 1-d array)."""
        r = _fast_slerp(Rotation, self._keys, self._times, times)
        if r is not None:
            return r
        t = _f64(times)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = t.ndim == 0
        if single:
            t = t.reshape(1)
        q = _putar.slerp(self._keys, self._times, _c(t))
        if q is None:  # a time outside the key range, or NaN
            t0, t1 = self.times[0], self.times[-1]
            raise ValueError(
                f"Interpolation times must be within the range [{t0}, {t1}], both inclusive."
            )
        if single:
            return Rotation._raw(q[0], True)
        return Rotation._raw(q, False)


class RotationSpline:
    """Interpolate rotations with continuous angular rate and acceleration
    (scipy-compatible ``scipy.spatial.transform.RotationSpline``): cubic in the rotation
    vector of each segment, computed by the core's ``putar::RotationSpline``."""

    def __init__(self, times, rotations):
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single:
            raise ValueError("`rotations` must be a sequence of rotations.")
        if rotations._quat.ndim > 2:
            raise ValueError("Rotations with more than 1 leading dimension are not supported.")
        if len(rotations) == 1:
            raise ValueError("`rotations` must contain at least 2 rotations.")
        times = np.asarray(times, dtype=float)
        if times.ndim != 1:
            raise ValueError("`times` must be 1-dimensional.")
        if len(times) != len(rotations):
            raise ValueError(
                "Expected number of rotations to be equal to number of timestamps given, "
                f"got {len(rotations)} rotations and {len(times)} timestamps."
            )
        if np.any(np.diff(times) <= 0):
            raise ValueError("Values in `times` must be in a strictly increasing order.")
        self.times = times
        self.rotations = rotations
        self._core = _putar.SplineCore(_c(times), _c(rotations._quat))

    def __call__(self, times, order=0):
        """Rotations (``order=0``), angular rates (1) or angular accelerations (2) at
        ``times`` (scalar or 1-d; outside the key range the end segments extrapolate)."""
        if order not in [0, 1, 2]:
            raise ValueError("`order` must be 0, 1 or 2.")
        r = self._core.single(Rotation, times, order)
        if r is not None:
            return r
        t = np.asarray(times, dtype=float)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = t.ndim == 0
        t = np.atleast_1d(t)
        r = self._core.eval(_c(t), order)
        if order == 0:
            return Rotation._raw(r[0], True) if single else Rotation._raw(r, False)
        return r[0] if single else r


# --------------------------------------------------------------------- extras (not in scipy)

_ENGINES = ("unity", "unreal", "godot", "blender", "threejs")


def _quats_of(rotation):
    if not isinstance(rotation, Rotation):
        raise TypeError("`rotation` must be a `Rotation` instance.")
    return rotation._quat.reshape(-1, 4), rotation._quat.shape, rotation._single


def swing_twist(rotation, axis):
    """Split rotations into ``(swing, twist)`` with ``swing * twist == rotation``: ``twist``
    turns about ``axis`` (applied first), ``swing`` about an axis perpendicular to it. When a
    rotation turns ``axis`` by exactly 180° the twist is the identity."""
    q, shape, single = _quats_of(rotation)
    ax = _f64(axis)
    if ax.shape != (3,):
        raise ValueError(f"Expected `axis` to have shape (3,), got {ax.shape}")
    s, t = _putar.swing_twist(_c(q), [float(x) for x in ax])
    return Rotation._raw(s.reshape(shape), single), Rotation._raw(t.reshape(shape), single)


def convert_frame(rotation, src, dst):
    """Re-express rotations given in engine frame ``src`` in frame ``dst`` (names: 'unity',
    'unreal', 'godot', 'blender', 'gltf', 'maya', '3dsmax', 'source', 'bevy', 'threejs').
    The result rotates ``convert_vectors(v, src, dst)`` to ``convert_vectors(r.apply(v), …)``."""
    q, shape, single = _quats_of(rotation)
    return Rotation._raw(_putar.frame_quats(_c(q), src, dst).reshape(shape), single)


def convert_vectors(vectors, src, dst):
    """Re-express vectors ``(3,)`` or ``(..., 3)`` from engine frame ``src`` in ``dst``."""
    v = _f64(vectors)
    if v.ndim == 0 or v.shape[-1] != 3:
        raise ValueError(f"Expected input of shape (..., 3), got {v.shape}.")
    return _putar.frame_vectors(_c(v.reshape(-1, 3)), src, dst).reshape(v.shape)


def from_engine_euler(engine, angles, order=None):
    """Rotations from an engine's Euler angles ``(3,)`` or ``(..., 3)``: 'unity' (x, y, z
    degrees, ``Quaternion.Euler``), 'unreal' (roll, pitch, yaw degrees,
    ``FQuat::MakeFromEuler``), 'godot' / 'blender' / 'threejs' (radians; ``order`` such as
    'YXZ', default the engine's own)."""
    if engine not in _ENGINES:
        raise ValueError(f"`engine` must be one of {', '.join(_ENGINES)}, got {engine!r}")
    a = _f64(angles)
    if a.ndim == 0 or a.shape[-1] != 3:
        raise ValueError(f"Expected `angles` to have shape (..., 3), got {a.shape}")
    q = _putar.engine_euler_to_quats(engine, _c(a.reshape(-1, 3)), order)
    return Rotation._raw(q.reshape(a.shape[:-1] + (4,)), a.ndim == 1)


def as_engine_euler(rotation, engine, order=None):
    """An engine's Euler angles of rotations (the inverse of :func:`from_engine_euler`, in the
    engine's own ranges)."""
    if engine not in _ENGINES:
        raise ValueError(f"`engine` must be one of {', '.join(_ENGINES)}, got {engine!r}")
    q, shape, single = _quats_of(rotation)
    e = _putar.quats_to_engine_euler(engine, _c(q), order).reshape(shape[:-1] + (3,))
    return e[0] if single else e


def slerp(a, b, t, *, fast=False):
    """Pairwise shortest-path slerp between rotations ``a`` and ``b`` at fractions ``t``
    (each broadcast: one item or N). ``fast=True`` uses the core's trig-free polynomial slerp
    (max error about 4.8e-7 rad, several times cheaper)."""
    qa, _, sa = _quats_of(a)
    qb, _, sb = _quats_of(b)
    tt = _f64(t)
    single = sa and sb and tt.ndim == 0
    q = _putar.slerp_pairs(_c(qa), _c(qb), _c(tt.reshape(-1)), bool(fast))
    return Rotation._raw(q[0] if single else q, single)


def squad(keys, u):
    """C¹ curve through ``keys`` (uniformly spaced: key i at u = i) built from Shoemake's
    squad with Catmull-Rom-like tangents; ``u`` is clamped to [0, len(keys) − 1]."""
    return _key_curve(keys, u, False)


def bspline(controls, u):
    """C² cumulative cubic B-spline (Kim, Kim & Shin 1995) with ``controls`` as control
    rotations on uniform knots; segment i covers u in [i, i + 1], i = 0 … len − 4."""
    return _key_curve(controls, u, True)


def _key_curve(keys, u, bsp):
    q, _, single = _quats_of(keys)
    if single:
        raise ValueError("`keys` must be a sequence of rotations.")
    uu = _f64(u)
    r = _putar.key_curve(_c(q), _c(uu.reshape(-1)), bsp)
    return Rotation._raw(r[0], True) if uu.ndim == 0 else Rotation._raw(r, False)


class RotationTrack:
    """A glTF 2.0 rotation animation channel: key ``times`` and ``values`` sampled with
    'STEP', 'LINEAR' (shortest-path slerp) or 'CUBICSPLINE' (Hermite then normalize; values
    are in-tangent, value, out-tangent per key as raw ``(3k, 4)`` xyzw rows), clamped outside
    the key range."""

    def __init__(self, times, values, interpolation="LINEAR"):
        t = _f64(times)
        if isinstance(values, Rotation):
            v = values._quat.reshape(-1, 4)
        else:
            v = _f64(values)
            if v.ndim != 2 or v.shape[-1] != 4:
                raise ValueError(f"Expected `values` to have shape (N, 4), got {v.shape}")
        if t.ndim != 1:
            raise ValueError("`times` must be 1-dimensional.")
        self.times = t
        self.interpolation = interpolation
        self._core = _putar.TrackCore(_c(t), _c(v), interpolation)

    def __call__(self, times):
        """Sampled rotations at ``times`` (scalar → single rotation)."""
        tt = _f64(times)
        r = self._core.sample(_c(tt.reshape(-1)))
        return Rotation._raw(r[0], True) if tt.ndim == 0 else Rotation._raw(r, False)

    sample = __call__


_PACKED = {32: (np.uint32, ()), 48: (np.uint16, (3,)), 64: (np.uint64, ())}


def compress(rotation, bits=32):
    """Smallest-three compression: 32 bits (max error 0.152°), 48 bits (0.0047°) or 64 bits
    (0.000147°) per rotation. Returns uint32 ``shape``, uint16 ``shape + (3,)`` or uint64
    ``shape`` arrays."""
    if bits not in _PACKED:
        raise ValueError(f"`bits` must be 32, 48 or 64, got {bits}")
    q, shape, single = _quats_of(rotation)
    out = _putar.pack(_c(q), int(bits))
    lead = () if single else shape[:-1]
    return out.reshape(lead + _PACKED[bits][1])


def decompress(data, bits=32):
    """Rotations from :func:`compress` output; ValueError for bit patterns no packer makes."""
    if bits not in _PACKED:
        raise ValueError(f"`bits` must be 32, 48 or 64, got {bits}")
    dtype, tail = _PACKED[bits]
    a = np.asarray(data, dtype=dtype)  # (ascontiguousarray would turn 0-d into 1-d)
    lead = a.shape[: a.ndim - len(tail)]
    if a.shape[len(lead):] != tail:
        raise ValueError(f"Expected {bits}-bit packed data of shape (..., {', '.join(map(str, tail))}), got {a.shape}")
    flat = np.ascontiguousarray(a.reshape((-1,) + tail))
    q = {32: _putar.unpack32, 48: _putar.unpack48, 64: _putar.unpack64}[bits](flat)
    return Rotation._raw(q.reshape(lead + (4,)), len(lead) == 0)
