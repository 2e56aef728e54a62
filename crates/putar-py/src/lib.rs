//! `putar._putar`: the compiled kernels behind the Python package `putar`.
//!
//! Every function takes C-contiguous float64 numpy arrays whose last axis holds one item
//! (4 quaternion components x, y, z, w; 3 vector components; 9 matrix entries), loops over the
//! items with the GIL released (splitting large batches over the cores) and calls the core crate
//! `putar` for the math. Shapes, broadcasting rules and scipy's error messages live in the Python
//! layer (`python/putar/__init__.py`); this file only checks what it needs to stay memory-safe.
//!
//! The `fast_*` functions (and `SplineCore.single`) are the exception: each takes one rotation's
//! Python inputs as they come (a small float64 array or a list of numbers), runs the same
//! per-item code as the batch function and builds the result object in one call, so a
//! single-rotation method costs one Python→Rust call instead of several numpy operations. They
//! return None for any input they do not handle (batches, other dtypes, bad values), and the
//! Python layer then takes the general path, which raises scipy's errors.

// `!(a > b)` routes NaN to the error branch on purpose, as in the core crate.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use numpy::ndarray::IxDyn;
use numpy::{PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use putar::batch::Batch;
use putar::{DMat3, DQuat, DVec3, EulerSeq};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Below this many items a batch runs on the calling thread.
const PAR_THRESHOLD: usize = 1 << 15;

type Arr<'py> = PyReadonlyArrayDyn<'py, f64>;
type Out<'py> = Bound<'py, PyArrayDyn<f64>>;

fn data<'a>(a: &'a Arr<'_>, width: usize, what: &str) -> PyResult<&'a [f64]> {
    let s = a.as_slice().map_err(|_| PyValueError::new_err(format!("{what}: array must be C-contiguous")))?;
    if s.len() % width != 0 {
        return Err(PyValueError::new_err(format!("{what}: last dimension must be {width}")));
    }
    Ok(s)
}

fn lead_shape(a: &Arr<'_>) -> Vec<usize> {
    let sh = a.shape();
    sh[..sh.len().saturating_sub(1)].to_vec()
}

fn new_out<'py>(py: Python<'py>, shape: &[usize]) -> Out<'py> {
    // SAFETY: every kernel writes each element of its output before Python sees it, and any
    // bit pattern is a valid f64, so skipping numpy's zero fill (a full extra pass over
    // memory for large batches) cannot expose uninitialised values.
    unsafe { PyArrayDyn::<f64>::new(py, IxDyn(shape), false) }
}

fn threads_for(n: usize) -> usize {
    if n < PAR_THRESHOLD {
        1
    } else {
        std::thread::available_parallelism().map_or(1, |p| p.get()).min(8)
    }
}

/// Runs `f(i, out_item)` for every item, splitting over threads for large batches.
fn for_each_out<const O: usize, F>(out: &mut [f64], f: F)
where
    F: Fn(usize, &mut [f64; O]) + Sync,
{
    let n = out.len() / O;
    let t = threads_for(n);
    let run = |start: usize, chunk: &mut [f64]| {
        for (k, o) in chunk.chunks_exact_mut(O).enumerate() {
            f(start + k, o.try_into().expect("chunk of width O"));
        }
    };
    if t <= 1 {
        run(0, out);
        return;
    }
    let per = n.div_ceil(t);
    std::thread::scope(|s| {
        for (c, chunk) in out.chunks_mut(per * O).enumerate() {
            let run = &run;
            s.spawn(move || run(c * per, chunk));
        }
    });
}

/// Runs `f(inputs, outputs)` on matching pieces of the items (`I` input and `O` output values
/// per item) and returns the sum of its results. Large batches are cut into pieces of
/// `PIECE` items that the threads (the calling one included) take one after the other, so a
/// thread the OS preempts on a busy machine does not hold the others up at the end.
fn for_each_chunk<const I: usize, const O: usize, F>(inp: &[f64], out: &mut [f64], f: F) -> usize
where
    F: Fn(&[f64], &mut [f64]) -> usize + Sync,
{
    const PIECE: usize = 1 << 13;
    let n = out.len() / O;
    let t = threads_for(n);
    if t <= 1 {
        return f(inp, out);
    }
    let work = std::sync::Mutex::new(out.chunks_mut(PIECE * O).zip(inp.chunks(PIECE * I)));
    let worker = || {
        let mut sum = 0;
        loop {
            // The lock is released before the piece is processed.
            let next = work.lock().ok().and_then(|mut w| w.next());
            match next {
                Some((o, i)) => sum += f(i, o),
                None => return sum,
            }
        }
    };
    std::thread::scope(|s| {
        let others: Vec<_> = (1..t).map(|_| s.spawn(worker)).collect();
        let mine = worker();
        mine + others
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .sum::<usize>()
    })
}

/// A flat xyzw slice (length a multiple of 4, checked by `data`) as quaternions.
fn quats(s: &[f64]) -> &[DQuat] {
    putar::batch::quats_from_flat(s).unwrap_or(&[])
}

/// A flat xyzw output slice (length a multiple of 4) as quaternions.
fn quats_mut(s: &mut [f64]) -> &mut [DQuat] {
    putar::batch::quats_from_flat_mut(s).unwrap_or(&mut [])
}

#[inline(always)]
fn quat_at(s: &[f64], i: usize) -> DQuat {
    DQuat::from_xyzw(s[4 * i], s[4 * i + 1], s[4 * i + 2], s[4 * i + 3])
}

#[inline(always)]
fn vec_at(s: &[f64], i: usize) -> DVec3 {
    DVec3::new(s[3 * i], s[3 * i + 1], s[3 * i + 2])
}

#[inline(always)]
fn mat_at(s: &[f64], i: usize) -> DMat3 {
    let m = &s[9 * i..9 * i + 9];
    DMat3::from_rows([[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]])
}

#[inline(always)]
fn put_quat(o: &mut [f64; 4], q: DQuat) {
    *o = q.to_array();
}

#[inline(always)]
fn put_vec(o: &mut [f64; 3], v: DVec3) {
    *o = v.to_array();
}

fn with_tail(lead: &[usize], tail: &[usize]) -> Vec<usize> {
    let mut s = lead.to_vec();
    s.extend_from_slice(tail);
    s
}

/// Normalizes quaternions (x, y, z, w; or w, x, y, z with `scalar_first`) to unit length.
/// Raises ValueError("Found zero norm quaternions in `quat`.") for zero or NaN norms.
#[pyfunction]
#[pyo3(signature = (quat, scalar_first=false, normalize=true))]
fn from_quat<'py>(
    py: Python<'py>,
    quat: Arr<'py>,
    scalar_first: bool,
    normalize: bool,
) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, quat.shape());
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    let bad = std::sync::atomic::AtomicBool::new(false);
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            let mut v = quat_at(q, i);
            if scalar_first {
                v = DQuat::from_xyzw(v.y, v.z, v.w, v.x);
            }
            if normalize {
                let n = v.length();
                if n > 0.0 && n.is_finite() {
                    v /= n;
                } else {
                    // Squares under- or overflowed (|q| near 1e±160): the core's rescaling
                    // normalize is exact there; zero and NaN norms are errors, as in scipy.
                    if !(v.length_scaled() > 0.0) {
                        bad.store(true, std::sync::atomic::Ordering::Relaxed);
                    }
                    v = v.normalize();
                }
            }
            put_quat(o, v);
        })
    });
    drop(w);
    if bad.into_inner() {
        return Err(PyValueError::new_err("Found zero norm quaternions in `quat`."));
    }
    Ok(out)
}

/// Quaternions, optionally canonical (w ≥ 0, first non-zero of x, y, z positive when w = 0)
/// and/or scalar-first.
#[pyfunction]
fn as_quat<'py>(py: Python<'py>, quat: Arr<'py>, canonical: bool, scalar_first: bool) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, quat.shape());
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            let mut v = quat_at(q, i);
            if canonical {
                v = v.canonical();
            }
            *o = if scalar_first { v.to_wxyz_array() } else { v.to_array() };
        })
    });
    drop(w);
    Ok(out)
}

/// Rotation matrices (…, 3, 3) of unit quaternions (…, 4).
#[pyfunction]
fn as_matrix<'py>(py: Python<'py>, quat: Arr<'py>) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, &with_tail(&lead_shape(&quat), &[3, 3]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| {
        for_each_out::<9, _>(o, |i, o| {
            let r = quat_at(q, i).to_mat3_homogeneous().to_rows();
            *o = [r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]];
        })
    });
    drop(w);
    Ok(out)
}

/// scipy's sign for `from_matrix`: the component of its Shepperd case (the first largest of
/// m00, m11, m22 and the trace) is positive. The core's `from_mat3` picks its case by two sign
/// tests instead, which gives −q for about 3% of random matrices; q and −q are the same
/// rotation, and this keeps `as_quat()` equal to scipy's.
fn scipy_sign(m: &DMat3, q: DQuat) -> DQuat {
    let d = [m.get(0, 0), m.get(1, 1), m.get(2, 2)];
    let (mut k, mut best) = (0, d[0]);
    for (i, v) in [d[1], d[2], d[0] + d[1] + d[2]].into_iter().enumerate() {
        if v > best {
            (k, best) = (i + 1, v);
        }
    }
    if q.to_array()[k] < 0.0 {
        -q
    } else {
        q
    }
}

/// scipy's sign for a matrix it first orthogonalizes: Shepperd's case on the orthogonal factor
/// R(q) is the first largest of R00, R11, R22 and the trace, which for a unit q is the first
/// largest of x², y², z², w² (R00 − R11 = 2x² − 2y², trace − R00 = 2w² − 2x², …), and that
/// component is made positive.
fn largest_positive(q: DQuat) -> DQuat {
    let a = q.to_array();
    let mut k = 0;
    for i in 1..4 {
        if a[i] * a[i] > a[k] * a[k] {
            k = i;
        }
    }
    if a[k] < 0.0 {
        -q
    } else {
        q
    }
}

/// Why `from_matrix` cannot convert a matrix (the Python layer raises scipy's errors).
enum MatrixFault {
    /// An entry is NaN or infinite.
    NonFinite,
    /// det ≤ 0: a reflection or a singular matrix.
    Determinant,
}

/// One matrix's quaternion, shared by the batch and the single-rotation paths so both give
/// the same bits. Orthogonal matrices (scipy's tolerance: M Mᵀ ≈ I with rtol 1e-5, atol
/// 1e-12) use the exact Shepperd conversion, others the nearest rotation (orthogonal polar
/// factor); `assume_valid` skips the checks.
#[inline(always)]
fn matrix_quat(mat: &DMat3, assume_valid: bool) -> Result<DQuat, MatrixFault> {
    if assume_valid {
        return Ok(scipy_sign(mat, DQuat::from_mat3(mat).normalize()));
    }
    if !mat.is_finite() {
        return Err(MatrixFault::NonFinite);
    }
    if mat.determinant() <= 0.0 {
        return Err(MatrixFault::Determinant);
    }
    let g = *mat * mat.transpose();
    let mut ortho = true;
    for r in 0..3 {
        for c in 0..3 {
            let e = if r == c { 1.0 } else { 0.0 };
            if !((g.get(r, c) - e).abs() <= 1e-12 + 1e-5 * e) {
                ortho = false;
            }
        }
    }
    Ok(if ortho {
        scipy_sign(mat, DQuat::from_mat3(mat).normalize())
    } else {
        DQuat::from_mat3_nearest(mat).map_or(DQuat::NAN, largest_positive)
    })
}

/// Quaternions of matrices (…, 3, 3) (see `matrix_quat`). Returns (quats, first index with
/// det ≤ 0 or −1, first index with non-finite entries or −1).
#[pyfunction]
fn from_matrix<'py>(py: Python<'py>, matrix: Arr<'py>, assume_valid: bool) -> PyResult<(Out<'py>, i64, i64)> {
    let m = data(&matrix, 9, "matrix")?;
    let sh = matrix.shape();
    if sh.len() < 2 || sh[sh.len() - 1] != 3 || sh[sh.len() - 2] != 3 {
        return Err(PyValueError::new_err("matrix: expected shape (..., 3, 3)"));
    }
    let lead = &sh[..sh.len() - 2];
    let out = new_out(py, &with_tail(lead, &[4]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    let bad_det = std::sync::atomic::AtomicI64::new(i64::MAX);
    let bad_fin = std::sync::atomic::AtomicI64::new(i64::MAX);
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            let q = match matrix_quat(&mat_at(m, i), assume_valid) {
                Ok(q) => q,
                Err(MatrixFault::NonFinite) => {
                    bad_fin.fetch_min(i as i64, std::sync::atomic::Ordering::Relaxed);
                    DQuat::NAN
                }
                Err(MatrixFault::Determinant) => {
                    bad_det.fetch_min(i as i64, std::sync::atomic::Ordering::Relaxed);
                    DQuat::NAN
                }
            };
            put_quat(o, q);
        })
    });
    drop(w);
    let f = |a: std::sync::atomic::AtomicI64| {
        let v = a.into_inner();
        if v == i64::MAX {
            -1
        } else {
            v
        }
    };
    Ok((out, f(bad_det), f(bad_fin)))
}

/// Rotation vectors (…, 3) → quaternions; `scale` multiplies first (π/180 for degrees).
#[pyfunction]
fn from_rotvec<'py>(py: Python<'py>, rotvec: Arr<'py>, scale: f64) -> PyResult<Out<'py>> {
    let v = data(&rotvec, 3, "rotvec")?;
    let out = new_out(py, &with_tail(&lead_shape(&rotvec), &[4]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| put_quat(o, DQuat::from_rotation_vector(vec_at(v, i) * scale)))
    });
    drop(w);
    Ok(out)
}

/// Quaternions → rotation vectors (angle in [0, π]), times `scale`.
#[pyfunction]
fn as_rotvec<'py>(py: Python<'py>, quat: Arr<'py>, scale: f64) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, &with_tail(&lead_shape(&quat), &[3]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| {
        for_each_out::<3, _>(o, |i, o| put_vec(o, quat_at(q, i).to_rotation_vector() * scale))
    });
    drop(w);
    Ok(out)
}

/// Modified Rodrigues parameters (…, 3) → quaternions.
#[pyfunction]
fn from_mrp<'py>(py: Python<'py>, mrp: Arr<'py>) -> PyResult<Out<'py>> {
    let v = data(&mrp, 3, "mrp")?;
    let out = new_out(py, &with_tail(&lead_shape(&mrp), &[4]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| for_each_out::<4, _>(o, |i, o| put_quat(o, DQuat::from_mrp(vec_at(v, i)))));
    drop(w);
    Ok(out)
}

/// Quaternions → modified Rodrigues parameters (|p| ≤ 1).
#[pyfunction]
fn as_mrp<'py>(py: Python<'py>, quat: Arr<'py>) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, &with_tail(&lead_shape(&quat), &[3]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| for_each_out::<3, _>(o, |i, o| put_vec(o, quat_at(q, i).to_mrp())));
    drop(w);
    Ok(out)
}

fn parse_seq(seq: &str) -> PyResult<EulerSeq> {
    seq.parse::<EulerSeq>().map_err(|e| PyValueError::new_err(e.to_string()))
}

/// Euler angles (…, 3) in the 3-letter sequence `seq` → quaternions; `scale` multiplies first.
/// Runs the core's SIMD batch kernel (`batch::euler_to_quats`) on each thread's share.
#[pyfunction]
fn from_euler<'py>(py: Python<'py>, seq: &str, angles: Arr<'py>, scale: f64) -> PyResult<Out<'py>> {
    let s = parse_seq(seq)?;
    let a = data(&angles, 3, "angles")?;
    let out = new_out(py, &with_tail(&lead_shape(&angles), &[4]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    let b = Batch::best();
    py.allow_threads(|| {
        for_each_chunk::<3, 4, _>(a, o, |a, o| {
            let (a, _) = a.as_chunks::<3>();
            let o = quats_mut(o);
            if scale == 1.0 {
                let _ = b.euler_to_quats(s, a, o);
            } else {
                // Scaled copies of cache-sized pieces, so the kernel still reads each input once.
                let mut buf: Vec<[f64; 3]> = Vec::with_capacity(a.len().min(512));
                for (a, o) in a.chunks(512).zip(o.chunks_mut(512)) {
                    buf.clear();
                    buf.extend(a.iter().map(|x| [x[0] * scale, x[1] * scale, x[2] * scale]));
                    let _ = b.euler_to_quats(s, &buf, o);
                }
            }
            0
        })
    });
    drop(w);
    Ok(out)
}

/// Quaternions → Euler angles (…, 3) times `scale`, and whether any was in gimbal lock.
/// Runs the core's SIMD batch kernel (`batch::quats_to_euler`) on each thread's share.
#[pyfunction]
fn as_euler<'py>(py: Python<'py>, quat: Arr<'py>, seq: &str, scale: f64) -> PyResult<(Out<'py>, bool)> {
    let s = parse_seq(seq)?;
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, &with_tail(&lead_shape(&quat), &[3]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    let b = Batch::best();
    let locked = py.allow_threads(|| {
        for_each_chunk::<4, 3, _>(q, o, |q, o| {
            let (e, _) = o.as_chunks_mut::<3>();
            let locked = b.quats_to_euler(s, quats(q), e).unwrap_or(0);
            if scale != 1.0 {
                o.iter_mut().for_each(|x| *x *= scale);
            }
            locked
        })
    });
    drop(w);
    Ok((out, locked > 0))
}

/// Hamilton products p * q (normalized), items broadcast: each of p, q has 1 or n items.
#[pyfunction]
fn compose<'py>(py: Python<'py>, p: Arr<'py>, q: Arr<'py>) -> PyResult<Out<'py>> {
    let a = data(&p, 4, "p")?;
    let b = data(&q, 4, "q")?;
    let (na, nb) = (a.len() / 4, b.len() / 4);
    if !(na == nb || na == 1 || nb == 1) {
        return Err(PyValueError::new_err("compose: item counts do not broadcast"));
    }
    // The side with one item broadcasts (an empty side gives an empty result).
    let shape = if na == 1 && nb != 1 { q.shape().to_vec() } else { p.shape().to_vec() };
    let out = new_out(py, &shape);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            let x = quat_at(a, if na == 1 { 0 } else { i });
            let y = quat_at(b, if nb == 1 { 0 } else { i });
            put_quat(o, (x * y).normalize())
        })
    });
    drop(w);
    Ok(out)
}

/// Rotates vectors: q (1 or n items) applied to v (1 or n items); `inverse` applies q⁻¹.
/// `out_shape` is the broadcast shape (…, 3) chosen by the caller.
#[pyfunction]
fn apply<'py>(
    py: Python<'py>,
    quat: Arr<'py>,
    vectors: Arr<'py>,
    inverse: bool,
    out_shape: Vec<usize>,
) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let v = data(&vectors, 3, "vectors")?;
    let (nq, nv) = (q.len() / 4, v.len() / 3);
    let n: usize = out_shape.iter().product::<usize>() / 3;
    if !((nq == n || nq == 1) && (nv == n || nv == 1)) {
        return Err(PyValueError::new_err("apply: item counts do not broadcast"));
    }
    let out = new_out(py, &out_shape);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    if !inverse && nq == n && nv == n && n >= PAR_THRESHOLD {
        // One rotation per vector, large batch: the core's SIMD batch kernel (all cores).
        let qs = putar::batch::quats_from_flat(q).map_err(|e| PyValueError::new_err(e.to_string()))?;
        let vs = putar::batch::vec3s_from_flat(v).map_err(|e| PyValueError::new_err(e.to_string()))?;
        let os = putar::batch::vec3s_from_flat_mut(o).map_err(|e| PyValueError::new_err(e.to_string()))?;
        py.allow_threads(|| putar::batch::rotate_each(qs, vs, os))
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        drop(w);
        return Ok(out);
    }
    py.allow_threads(|| {
        for_each_out::<3, _>(o, |i, o| {
            let r = quat_at(q, if nq == 1 { 0 } else { i });
            let x = vec_at(v, if nv == 1 { 0 } else { i });
            put_vec(o, if inverse { r.inverse_rotate(x) } else { r.rotate(x) })
        })
    });
    drop(w);
    Ok(out)
}

/// Inverse rotations (conjugates of unit quaternions).
#[pyfunction]
fn inv<'py>(py: Python<'py>, quat: Arr<'py>) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, quat.shape());
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| for_each_out::<4, _>(o, |i, o| put_quat(o, quat_at(q, i).conjugate())));
    drop(w);
    Ok(out)
}

/// Rotation angles in [0, π].
#[pyfunction]
fn magnitude<'py>(py: Python<'py>, quat: Arr<'py>) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, &lead_shape(&quat));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| for_each_out::<1, _>(o, |i, o| o[0] = quat_at(q, i).angle()));
    drop(w);
    Ok(out)
}

/// Angles of p⁻¹ q... for approx_equal: the angle between each pair (broadcast 1 or n).
#[pyfunction]
fn angle_between<'py>(
    py: Python<'py>,
    p: Arr<'py>,
    q: Arr<'py>,
    out_shape: Vec<usize>,
) -> PyResult<Out<'py>> {
    let a = data(&p, 4, "p")?;
    let b = data(&q, 4, "q")?;
    let (na, nb) = (a.len() / 4, b.len() / 4);
    let n: usize = out_shape.iter().product();
    if !((na == n || na == 1) && (nb == n || nb == 1)) {
        return Err(PyValueError::new_err("angle_between: item counts do not broadcast"));
    }
    let out = new_out(py, &out_shape);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| {
        for_each_out::<1, _>(o, |i, o| {
            let x = quat_at(a, if na == 1 { 0 } else { i });
            let y = quat_at(b, if nb == 1 { 0 } else { i });
            o[0] = (y * x.conjugate()).angle()
        })
    });
    drop(w);
    Ok(out)
}

/// Powers: the rotation about the same axis by n times the angle (angle taken in [0, π]).
#[pyfunction]
fn power<'py>(py: Python<'py>, quat: Arr<'py>, n: f64) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, quat.shape());
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            put_quat(o, DQuat::from_rotation_vector(quat_at(q, i).to_rotation_vector() * n))
        })
    });
    drop(w);
    Ok(out)
}

/// The relative rotation of keys i and i + 1 as (unit axis, angle in [0, π]).
fn key_delta(k: &[f64], i: usize) -> (DVec3, f64) {
    (quat_at(k, i).conjugate() * quat_at(k, i + 1)).to_axis_angle()
}

/// Index of the segment holding time `x`: the last i with times[i] <= x, clamped to a valid
/// segment (at least 2 key times).
#[inline(always)]
fn segment_of(tk: &[f64], x: f64) -> usize {
    tk.partition_point(|&v| v < x).saturating_sub(1).min(tk.len() - 2)
}

/// Slerp inside segment `seg` (with its `key_delta`) at time `x`, for 3 or more keys.
#[inline(always)]
fn slerp_in_segment(k: &[f64], tk: &[f64], seg: usize, delta: (DVec3, f64), x: f64) -> DQuat {
    let alpha = (x - tk[seg]) / (tk[seg + 1] - tk[seg]);
    let (axis, angle) = delta;
    (quat_at(k, seg) * DQuat::from_axis_angle(axis, angle * alpha)).normalize()
}

/// Slerp through key rotations at strictly increasing `times`, evaluated at `t`; None when a
/// time is outside [times[0], times[-1]] or NaN (the caller raises scipy's error). Segment i
/// uses keys i, i+1 with the relative rotation's rotation vector scaled by the fraction, as
/// scipy does.
#[pyfunction]
fn slerp<'py>(py: Python<'py>, keys: Arr<'py>, times: Arr<'py>, t: Arr<'py>) -> PyResult<Option<Out<'py>>> {
    let k = data(&keys, 4, "keys")?;
    let tk = data(&times, 1, "times")?;
    let tt = data(&t, 1, "t")?;
    let nk = k.len() / 4;
    if tk.len() != nk || nk < 2 {
        return Err(PyValueError::new_err("slerp: need at least 2 keys, one time per key"));
    }
    // The range check in one pass here instead of two numpy reductions in Python;
    // `x >= lo && x <= hi` is false for NaN, which scipy reports as out of range too.
    let (lo, hi) = (tk[0], tk[nk - 1]);
    if !tt.iter().all(|&x| x >= lo && x <= hi) {
        return Ok(None);
    }
    // Per segment: the relative rotation as (unit axis, angle in [0, π]); then each sample is
    // one sin/cos (from_axis_angle) and one product.
    let deltas: Vec<(DVec3, f64)> = (0..nk - 1).map(|i| key_delta(k, i)).collect();
    let out = new_out(py, &[tt.len(), 4]);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    if nk == 2 {
        // One segment: the core's SIMD pair kernel on each thread's share of the times,
        // mapped to fractions in cache-sized pieces.
        let (k0, k1) = (quat_at(k, 0), quat_at(k, 1));
        let (t0, dt) = (tk[0], tk[1] - tk[0]);
        let b = Batch::best();
        py.allow_threads(|| {
            for_each_chunk::<1, 4, _>(tt, o, |t, o| {
                let o = quats_mut(o);
                if t0 == 0.0 && dt == 1.0 {
                    let _ = b.slerp_pair_at(k0, k1, t, o);
                    return 0;
                }
                let mut buf: Vec<f64> = Vec::with_capacity(t.len().min(1024));
                for (t, o) in t.chunks(1024).zip(o.chunks_mut(1024)) {
                    buf.clear();
                    buf.extend(t.iter().map(|&x| (x - t0) / dt));
                    let _ = b.slerp_pair_at(k0, k1, &buf, o);
                }
                0
            })
        });
        drop(w);
        return Ok(Some(out));
    }
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            let seg = segment_of(tk, tt[i]);
            put_quat(o, slerp_in_segment(k, tk, seg, deltas[seg], tt[i]))
        })
    });
    drop(w);
    Ok(Some(out))
}

/// Markley means of groups: quats (g, m, 4) and weights (g, m) → (g, 4).
#[pyfunction]
fn mean<'py>(py: Python<'py>, quats: Arr<'py>, weights: Arr<'py>) -> PyResult<Out<'py>> {
    let q = data(&quats, 4, "quats")?;
    let w = data(&weights, 1, "weights")?;
    let sh = quats.shape();
    if sh.len() != 3 || weights.shape() != &sh[..2] {
        return Err(PyValueError::new_err("mean: expected quats (g, m, 4) and weights (g, m)"));
    }
    let (g, m) = (sh[0], sh[1]);
    let out = new_out(py, &[g, 4]);
    let mut wr = out.readwrite();
    let o = wr.as_slice_mut()?;
    let err = std::sync::Mutex::new(None::<String>);
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            let qs: Vec<DQuat> = (0..m).map(|j| quat_at(q, i * m + j)).collect();
            match DQuat::try_weighted_mean(&qs, &w[i * m..(i + 1) * m]) {
                Ok(r) => put_quat(o, r.canonical()),
                Err(e) => {
                    *err.lock().unwrap_or_else(|p| p.into_inner()) = Some(e.to_string());
                    put_quat(o, DQuat::NAN)
                }
            }
        })
    });
    drop(wr);
    if let Some(e) = err.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(PyValueError::new_err(e));
    }
    Ok(out)
}

/// Wahba fit: a, b (n, 3), weights (n,) → (quat (4,), rssd, sensitivity (3, 3) or None).
#[pyfunction]
#[allow(clippy::type_complexity)]
fn align_vectors<'py>(
    py: Python<'py>,
    a: Arr<'py>,
    b: Arr<'py>,
    weights: Arr<'py>,
) -> PyResult<(Out<'py>, f64, Option<Out<'py>>)> {
    let av = data(&a, 3, "a")?;
    let bv = data(&b, 3, "b")?;
    let w = data(&weights, 1, "weights")?;
    let n = av.len() / 3;
    let aa: Vec<DVec3> = (0..n).map(|i| vec_at(av, i)).collect();
    let bb: Vec<DVec3> = (0..bv.len() / 3).map(|i| vec_at(bv, i)).collect();
    let fit = py
        .allow_threads(|| putar::align_vectors(&aa, &bb, Some(w)))
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let q = new_out(py, &[4]);
    q.readwrite().as_slice_mut()?.copy_from_slice(&fit.rotation.to_array());
    let sens = match fit.sensitivity {
        Some(m) => {
            let s = new_out(py, &[3, 3]);
            let r = m.to_rows();
            s.readwrite().as_slice_mut()?.copy_from_slice(&[
                r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
            ]);
            Some(s)
        }
        None => None,
    };
    Ok((q, fit.rssd, sens))
}

/// Davenport angles → quaternions: axes (ma, n, 3) unit and checked by the caller, ma = 1 or m;
/// angles (m, n) radians.
#[pyfunction]
fn from_davenport<'py>(
    py: Python<'py>,
    axes: Arr<'py>,
    angles: Arr<'py>,
    extrinsic: bool,
) -> PyResult<Out<'py>> {
    let ax = data(&axes, 3, "axes")?;
    let an = data(&angles, 1, "angles")?;
    let sh = angles.shape();
    if sh.len() != 2 || axes.shape().len() != 3 || axes.shape()[1] != sh[1] || sh[1] == 0 || sh[1] > 3 {
        return Err(PyValueError::new_err("from_davenport: expected axes (m, n, 3) and angles (m, n)"));
    }
    let (m, n) = (sh[0], sh[1]);
    let ma = axes.shape()[0];
    if !(ma == 1 || ma == m) {
        return Err(PyValueError::new_err("from_davenport: axes do not broadcast"));
    }
    let out = new_out(py, &[m, 4]);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            let j = if ma == 1 { 0 } else { i };
            let mut axv = [DVec3::ZERO; 3];
            for (k, a) in axv.iter_mut().enumerate().take(n) {
                *a = vec_at(ax, j * n + k);
            }
            put_quat(o, DQuat::from_davenport(&axv[..n], &an[i * n..(i + 1) * n], extrinsic))
        })
    });
    drop(w);
    Ok(out)
}

/// Quaternions (m, 4) → Davenport angles (m, 3) times `scale` about axes (ma, 3, 3) (unit,
/// ma = 1 or m), and whether any was in gimbal lock.
#[pyfunction]
fn as_davenport<'py>(
    py: Python<'py>,
    quat: Arr<'py>,
    axes: Arr<'py>,
    extrinsic: bool,
    scale: f64,
) -> PyResult<(Out<'py>, bool)> {
    let q = data(&quat, 4, "quat")?;
    let ax = data(&axes, 9, "axes")?;
    let (m, ma) = (q.len() / 4, ax.len() / 9);
    if !(ma == 1 || ma == m) {
        return Err(PyValueError::new_err("as_davenport: axes do not broadcast"));
    }
    let out = new_out(py, &[m, 3]);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    let lock = std::sync::atomic::AtomicBool::new(false);
    py.allow_threads(|| {
        for_each_out::<3, _>(o, |i, o| {
            let j = if ma == 1 { 0 } else { i };
            let axv = [vec_at(ax, 3 * j), vec_at(ax, 3 * j + 1), vec_at(ax, 3 * j + 2)];
            let (a, l) = quat_at(q, i).to_davenport(axv, extrinsic);
            if l {
                lock.store(true, std::sync::atomic::Ordering::Relaxed);
            }
            *o = [a[0] * scale, a[1] * scale, a[2] * scale];
        })
    });
    drop(w);
    Ok((out, lock.into_inner()))
}

/// The core's [`putar::RotationSpline`] behind `putar.RotationSpline`.
#[pyclass(frozen, module = "putar._putar")]
struct SplineCore {
    inner: putar::RotationSpline<f64>,
}

#[pymethods]
impl SplineCore {
    /// Builds the spline from times (n,) and unit quaternions (n, 4).
    #[new]
    fn new(times: Arr<'_>, keys: Arr<'_>) -> PyResult<Self> {
        let t = data(&times, 1, "times")?;
        let k = data(&keys, 4, "keys")?;
        let qs: Vec<DQuat> = (0..k.len() / 4).map(|i| quat_at(k, i)).collect();
        let inner =
            putar::RotationSpline::try_new(t, &qs).map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(Self { inner })
    }

    /// At one scalar time `t` (float or int): a single rotation (order 0, built by `cls`), or
    /// the angular rate (1) / acceleration (2) as a (3,) array; None for other inputs.
    fn single<'py>(
        &self,
        cls: &Bound<'py, PyAny>,
        t: &Bound<'py, PyAny>,
        order: &Bound<'py, PyAny>,
    ) -> PyResult<Option<Bound<'py, PyAny>>> {
        let (Some(x), Ok(order)) = (scalar_of(t), order.extract::<u8>()) else { return Ok(None) };
        let s = &self.inner;
        match order {
            0 => make_single(cls, s.rotation(x)).map(Some),
            1 => array_of(cls.py(), &[3], &s.angular_rate(x).to_array()).map(Some),
            2 => array_of(cls.py(), &[3], &s.angular_acceleration(x).to_array()).map(Some),
            _ => Ok(None),
        }
    }

    /// Rotations (order 0: (n, 4)), angular rates (1) or accelerations (2: (n, 3)) at `t`.
    fn eval<'py>(&self, py: Python<'py>, t: Arr<'py>, order: u8) -> PyResult<Out<'py>> {
        let tt = data(&t, 1, "t")?;
        let width = if order == 0 { 4 } else { 3 };
        let out = new_out(py, &[tt.len(), width]);
        let mut w = out.readwrite();
        let o = w.as_slice_mut()?;
        let s = &self.inner;
        py.allow_threads(|| match order {
            0 => for_each_out::<4, _>(o, |i, o| put_quat(o, s.rotation(tt[i]))),
            1 => for_each_out::<3, _>(o, |i, o| put_vec(o, s.angular_rate(tt[i]))),
            _ => for_each_out::<3, _>(o, |i, o| put_vec(o, s.angular_acceleration(tt[i]))),
        });
        drop(w);
        Ok(out)
    }
}

/// Elements (n, 4) of the rotation group `name` ("I", "O", "T", "Dn", "Cn") about `axis`.
#[pyfunction]
fn group<'py>(py: Python<'py>, name: &str, axis: usize) -> PyResult<Out<'py>> {
    let g = putar::RotationGroup::parse(name).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let els: Vec<DQuat> = g.elements(axis);
    let out = new_out(py, &[els.len(), 4]);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    for (k, q) in els.iter().enumerate() {
        o[4 * k..4 * k + 4].copy_from_slice(&q.to_array());
    }
    drop(w);
    Ok(out)
}

/// Reduction of quats (m, 4) by left (nl, 4) and right (nr, 4) groups (nl or nr may be 0 for
/// "none") → (reduced (m, 4), left indices (m,), right indices (m,)) as float arrays.
#[pyfunction]
#[allow(clippy::type_complexity)]
fn reduce<'py>(
    py: Python<'py>,
    quat: Arr<'py>,
    left: Arr<'py>,
    right: Arr<'py>,
) -> PyResult<(Out<'py>, Out<'py>, Out<'py>)> {
    let q = data(&quat, 4, "quat")?;
    let l = data(&left, 4, "left")?;
    let r = data(&right, 4, "right")?;
    let lq: Vec<DQuat> = (0..l.len() / 4).map(|i| quat_at(l, i)).collect();
    let rq: Vec<DQuat> = (0..r.len() / 4).map(|i| quat_at(r, i)).collect();
    let m = q.len() / 4;
    let out = new_out(py, &[m, 4]);
    let li = new_out(py, &[m]);
    let ri = new_out(py, &[m]);
    {
        let mut w = out.readwrite();
        let o = w.as_slice_mut()?;
        let mut wl = li.readwrite();
        let ol = wl.as_slice_mut()?;
        let mut wr = ri.readwrite();
        let or = wr.as_slice_mut()?;
        py.allow_threads(|| {
            for i in 0..m {
                let (red, a, b) = quat_at(q, i).reduce_by(&lq, &rq);
                o[4 * i..4 * i + 4].copy_from_slice(&red.to_array());
                ol[i] = a as f64;
                or[i] = b as f64;
            }
        });
    }
    Ok((out, li, ri))
}

// ---------------------------------------------------------------------------------------
// Single-rotation fast paths: skip numpy's borrow tracking and Python-level shape logic when
// the input is one rotation / one vector. They return None when the input is anything else,
// and the Python layer then takes the general path.

/// Reads exactly N floats from a 1-d float64 contiguous ndarray or a list/tuple of numbers.
fn small_floats<const N: usize>(obj: &Bound<'_, PyAny>) -> Option<[f64; N]> {
    if let Ok(a) = obj.downcast::<numpy::PyArray1<f64>>() {
        if a.len() != N || !a.is_contiguous() {
            return None;
        }
        // SAFETY: a contiguous f64 array of length N; read-only access while holding the GIL,
        // copied out immediately.
        let s = unsafe { a.as_slice() }.ok()?;
        let mut out = [0.0; N];
        out.copy_from_slice(s);
        return Some(out);
    }
    if obj.is_instance_of::<pyo3::types::PyList>() || obj.is_instance_of::<pyo3::types::PyTuple>() {
        let seq = obj.downcast::<pyo3::types::PySequence>().ok()?;
        if seq.len().ok()? != N {
            return None;
        }
        let mut out = [0.0; N];
        for (k, o) in out.iter_mut().enumerate() {
            let item = seq.get_item(k).ok()?;
            if !(item.is_exact_instance_of::<pyo3::types::PyFloat>()
                || item.is_exact_instance_of::<pyo3::types::PyInt>())
            {
                return None;
            }
            *o = item.extract::<f64>().ok()?;
        }
        return Some(out);
    }
    None
}

fn single_quat(obj: &Bound<'_, PyAny>) -> Option<DQuat> {
    let py = obj.py();
    if !obj.getattr(pyo3::intern!(py, "_single")).ok()?.is_truthy().ok()? {
        return None;
    }
    let q = obj.getattr(pyo3::intern!(py, "_quat")).ok()?;
    let a = q.downcast::<numpy::PyArray2<f64>>().ok()?;
    if a.len() != 4 || !a.is_contiguous() {
        return None;
    }
    // SAFETY: contiguous f64 array of 4 elements, read while holding the GIL.
    let s = unsafe { a.as_slice() }.ok()?;
    Some(DQuat::from_xyzw(s[0], s[1], s[2], s[3]))
}

fn make_single<'py>(cls: &Bound<'py, PyAny>, q: DQuat) -> PyResult<Bound<'py, PyAny>> {
    let py = cls.py();
    // SAFETY: the 4 elements are written right below, before the array is shared.
    let arr = unsafe { numpy::PyArray2::<f64>::new(py, [1, 4], false) };
    unsafe { arr.as_slice_mut() }
        .map_err(|e| PyValueError::new_err(e.to_string()))?
        .copy_from_slice(&q.to_array());
    // object.__new__(cls) without the Python-level call: cls is a plain Python class with
    // __slots__ (checked by the caller passing `Rotation`), so the generic allocator is what
    // object.__new__ would use.
    let tp = cls.downcast::<pyo3::types::PyType>()?;
    // SAFETY: tp is a valid type object; PyType_GenericAlloc returns a new reference or NULL
    // with an exception set, which from_owned_ptr_or_err turns into a PyErr.
    let obj =
        unsafe { Bound::from_owned_ptr_or_err(py, pyo3::ffi::PyType_GenericAlloc(tp.as_type_ptr(), 0))? };
    obj.setattr(pyo3::intern!(py, "_quat"), arr)?;
    obj.setattr(pyo3::intern!(py, "_single"), true)?;
    Ok(obj)
}

/// `Rotation.from_quat` for one quaternion given as a float64 (4,) array or 4 numbers; None
/// otherwise (or for a zero/NaN norm, which the general path reports).
#[pyfunction]
fn fast_from_quat<'py>(
    cls: &Bound<'py, PyAny>,
    quat: &Bound<'py, PyAny>,
    scalar_first: bool,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(v) = small_floats::<4>(quat) else { return Ok(None) };
    let q = if scalar_first { DQuat::from_xyzw(v[1], v[2], v[3], v[0]) } else { DQuat::from_array(v) };
    let n = q.length();
    if !(n > 0.0 && n.is_finite()) {
        return Ok(None);
    }
    make_single(cls, q / n).map(Some)
}

/// `Rotation.apply` for a single rotation and one vector; None otherwise.
#[pyfunction]
fn fast_apply<'py>(
    rot: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    inverse: bool,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(q) = single_quat(rot) else { return Ok(None) };
    let Some(x) = small_floats::<3>(v) else { return Ok(None) };
    let x = DVec3::from_array(x);
    let r = if inverse { q.inverse_rotate(x) } else { q.rotate(x) };
    Ok(Some(numpy::PyArray1::from_slice(rot.py(), &r.to_array()).into_any()))
}

/// `p * q` for two single rotations; None otherwise.
#[pyfunction]
fn fast_mul<'py>(
    cls: &Bound<'py, PyAny>,
    p: &Bound<'py, PyAny>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(a), Some(b)) = (single_quat(p), single_quat(q)) else { return Ok(None) };
    make_single(cls, (a * b).normalize()).map(Some)
}

/// The truth value of a Python object (`degrees`, `canonical`, … accept any object, as in
/// scipy); an object whose `__bool__` raises sends the call to the general path.
fn truthy(obj: &Bound<'_, PyAny>) -> Option<bool> {
    obj.is_truthy().ok()
}

/// A 3-letter Euler sequence given as a str ("xyz", "ZXZ", …); None for anything else, so the
/// general path raises scipy's error for it.
fn seq3(seq: &Bound<'_, PyAny>) -> Option<EulerSeq> {
    let s = seq.downcast::<pyo3::types::PyString>().ok()?.to_str().ok()?;
    if s.len() != 3 {
        return None;
    }
    s.parse::<EulerSeq>().ok()
}

const DEG: f64 = std::f64::consts::PI / 180.0;

/// A fresh float64 numpy array of shape `shape` holding `v` (row-major).
fn array_of<'py>(py: Python<'py>, shape: &[usize], v: &[f64]) -> PyResult<Bound<'py, PyAny>> {
    let out = new_out(py, shape);
    // SAFETY: `out` was just created and is not shared yet; its length is the product of
    // `shape`, which the callers make equal to v.len() (checked by copy_from_slice).
    unsafe { out.as_slice_mut() }.map_err(|e| PyValueError::new_err(e.to_string()))?.copy_from_slice(v);
    Ok(out.into_any())
}

/// One 3×3 matrix, row-major: a float64 (3, 3) C-contiguous array, or a list/tuple of 3 rows
/// that `small_floats` reads (lists/tuples of numbers or float64 (3,) arrays).
fn small_matrix(obj: &Bound<'_, PyAny>) -> Option<[f64; 9]> {
    if let Ok(a) = obj.downcast::<numpy::PyArray2<f64>>() {
        if a.shape() != [3, 3] || !a.is_c_contiguous() {
            return None;
        }
        // SAFETY: a C-contiguous f64 array of 9 elements, read while holding the GIL (no Rust
        // code holds a mutable borrow of a Python-visible array then), copied out at once.
        let s = unsafe { a.as_slice() }.ok()?;
        return s.try_into().ok();
    }
    if obj.is_instance_of::<pyo3::types::PyList>() || obj.is_instance_of::<pyo3::types::PyTuple>() {
        let seq = obj.downcast::<pyo3::types::PySequence>().ok()?;
        if seq.len().ok()? != 3 {
            return None;
        }
        let mut m = [0.0; 9];
        for (r, row) in m.chunks_exact_mut(3).enumerate() {
            row.copy_from_slice(&small_floats::<3>(&seq.get_item(r).ok()?)?);
        }
        return Some(m);
    }
    None
}

/// `Rotation.from_matrix` for one 3×3 matrix (see `small_matrix`); None otherwise and for the
/// matrices the general path reports (non-finite, det ≤ 0).
#[pyfunction]
fn fast_from_matrix<'py>(
    cls: &Bound<'py, PyAny>,
    matrix: &Bound<'py, PyAny>,
    assume_valid: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(m), Some(assume_valid)) = (small_matrix(matrix), truthy(assume_valid)) else { return Ok(None) };
    match matrix_quat(&mat_at(&m, 0), assume_valid) {
        Ok(q) => make_single(cls, q).map(Some),
        Err(_) => Ok(None),
    }
}

/// A valid 1- or 2-letter sequence ("z", "XY", …) padded to 3 letters the way the Python
/// layer's `_pad_seq` does (the added axes get angle 0); None otherwise.
fn short_seq(seq: &Bound<'_, PyAny>) -> Option<EulerSeq> {
    let s = seq.downcast::<pyo3::types::PyString>().ok()?.to_str().ok()?.as_bytes();
    let letters: &[u8] = if s.first()?.is_ascii_lowercase() { b"xyz" } else { b"XYZ" };
    if s.len() > 2 || !s.iter().all(|c| letters.contains(c)) || (s.len() == 2 && s[0] == s[1]) {
        return None;
    }
    let mut p = [s[0], 0, 0];
    let mut n = s.len();
    if n == 2 {
        p[1] = s[1];
    }
    for &c in letters {
        if n == 3 {
            break;
        }
        if c != p[n - 1] {
            p[n] = c;
            n += 1;
        }
    }
    std::str::from_utf8(&p).ok()?.parse::<EulerSeq>().ok()
}

/// The angles of a single rotation for `from_euler` with a sequence of `n` letters: n numbers
/// (float64 (n,) array or list/tuple), or one number for a 1-letter sequence; zero-padded.
fn euler_angles(angles: &Bound<'_, PyAny>, n: usize) -> Option<[f64; 3]> {
    match n {
        3 => small_floats::<3>(angles),
        2 => small_floats::<2>(angles).map(|a| [a[0], a[1], 0.0]),
        1 => scalar_of(angles).or_else(|| small_floats::<1>(angles).map(|a| a[0])).map(|a| [a, 0.0, 0.0]),
        _ => None,
    }
}

/// `Rotation.from_euler` for one rotation: a 1- to 3-letter sequence and as many angles
/// (float64 array or list/tuple of numbers; a number for 1 letter). Runs the same batch kernel
/// on one item as the general path; None for any other input.
#[pyfunction]
fn fast_from_euler<'py>(
    cls: &Bound<'py, PyAny>,
    seq: &Bound<'py, PyAny>,
    angles: &Bound<'py, PyAny>,
    degrees: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    // The angles first: rejecting an array of many rotations is then one type check.
    let Some(n) = seq.downcast::<pyo3::types::PyString>().ok().and_then(|s| s.len().ok()) else {
        return Ok(None);
    };
    let Some(mut a) = euler_angles(angles, n) else { return Ok(None) };
    let seq = if n == 3 { seq3(seq) } else { short_seq(seq) };
    let (Some(s), Some(degrees)) = (seq, truthy(degrees)) else { return Ok(None) };
    if degrees {
        a = [a[0] * DEG, a[1] * DEG, a[2] * DEG];
    }
    let mut q = [DQuat::IDENTITY];
    if Batch::best().euler_to_quats(s, &[a], &mut q).is_err() {
        return Ok(None);
    }
    make_single(cls, q[0]).map(Some)
}

/// `Rotation.as_euler` of a single rotation in a 3-letter sequence: the same batch kernel on
/// one item; None otherwise and at gimbal lock (the general path warns).
#[pyfunction]
fn fast_as_euler<'py>(
    rot: &Bound<'py, PyAny>,
    seq: &Bound<'py, PyAny>,
    degrees: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(q), Some(s)) = (single_quat(rot), seq3(seq)) else { return Ok(None) };
    let Some(degrees) = truthy(degrees) else { return Ok(None) };
    let mut e = [[0.0; 3]];
    match Batch::best().quats_to_euler(s, &[q], &mut e) {
        Ok(0) => {}
        _ => return Ok(None),
    }
    let mut e = e[0];
    if degrees {
        let scale = 180.0 / std::f64::consts::PI;
        e = [e[0] * scale, e[1] * scale, e[2] * scale];
    }
    array_of(rot.py(), &[3], &e).map(Some)
}

/// `Rotation.as_quat` of a single rotation: a (4,) array; None otherwise.
#[pyfunction]
fn fast_as_quat<'py>(
    rot: &Bound<'py, PyAny>,
    canonical: &Bound<'py, PyAny>,
    scalar_first: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(mut q) = single_quat(rot) else { return Ok(None) };
    let (Some(canonical), Some(scalar_first)) = (truthy(canonical), truthy(scalar_first)) else {
        return Ok(None);
    };
    if canonical {
        q = q.canonical();
    }
    let v = if scalar_first { q.to_wxyz_array() } else { q.to_array() };
    array_of(rot.py(), &[4], &v).map(Some)
}

/// `Rotation.as_matrix` of a single rotation: a (3, 3) array; None otherwise.
#[pyfunction]
fn fast_as_matrix<'py>(rot: &Bound<'py, PyAny>) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(q) = single_quat(rot) else { return Ok(None) };
    let r = q.to_mat3_homogeneous().to_rows();
    let v = [r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]];
    array_of(rot.py(), &[3, 3], &v).map(Some)
}

/// `Rotation.inv` of a single rotation; None otherwise.
#[pyfunction]
fn fast_inv<'py>(cls: &Bound<'py, PyAny>, rot: &Bound<'py, PyAny>) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(q) = single_quat(rot) else { return Ok(None) };
    make_single(cls, q.conjugate()).map(Some)
}

/// `Rotation.magnitude` of a single rotation as a numpy float64 scalar (what indexing the
/// general path's (1,) result gives, and what scipy returns); None otherwise.
#[pyfunction]
fn fast_magnitude<'py>(rot: &Bound<'py, PyAny>) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(q) = single_quat(rot) else { return Ok(None) };
    let py = rot.py();
    let mut x = q.angle();
    let descr = numpy::dtype::<f64>(py);
    // SAFETY: PyArray_Scalar copies one f64 from `x` into a new numpy scalar of dtype float64
    // (no base object, descr is borrowed, not stolen); it returns a new reference or NULL
    // with an exception set, which from_owned_ptr_or_err turns into a PyErr.
    let obj = unsafe {
        let p = numpy::PY_ARRAY_API.PyArray_Scalar(
            py,
            (&mut x as *mut f64).cast(),
            descr.as_dtype_ptr(),
            std::ptr::null_mut(),
        );
        Bound::from_owned_ptr_or_err(py, p)?
    };
    Ok(Some(obj))
}

/// `Rotation.from_rotvec` for one rotation vector (float64 (3,) array or list/tuple of 3
/// numbers), degrees if `degrees` is truthy; None otherwise.
#[pyfunction]
fn fast_from_rotvec<'py>(
    cls: &Bound<'py, PyAny>,
    rotvec: &Bound<'py, PyAny>,
    degrees: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(v), Some(degrees)) = (small_floats::<3>(rotvec), truthy(degrees)) else { return Ok(None) };
    // The same product as `from_rotvec` (whose scale is 1.0 without degrees).
    let scale = if degrees { DEG } else { 1.0 };
    make_single(cls, DQuat::from_rotation_vector(DVec3::from_array(v) * scale)).map(Some)
}

/// `Rotation.as_rotvec` of a single rotation: a (3,) array; None otherwise.
#[pyfunction]
fn fast_as_rotvec<'py>(
    rot: &Bound<'py, PyAny>,
    degrees: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(q), Some(degrees)) = (single_quat(rot), truthy(degrees)) else { return Ok(None) };
    let scale = if degrees { 180.0 / std::f64::consts::PI } else { 1.0 };
    array_of(rot.py(), &[3], &(q.to_rotation_vector() * scale).to_array()).map(Some)
}

/// `Rotation.from_mrp` for one parameter vector (float64 (3,) array or list/tuple of 3
/// numbers); None otherwise.
#[pyfunction]
fn fast_from_mrp<'py>(
    cls: &Bound<'py, PyAny>,
    mrp: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(v) = small_floats::<3>(mrp) else { return Ok(None) };
    make_single(cls, DQuat::from_mrp(DVec3::from_array(v))).map(Some)
}

/// `Rotation.as_mrp` of a single rotation: a (3,) array; None otherwise.
#[pyfunction]
fn fast_as_mrp<'py>(rot: &Bound<'py, PyAny>) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(q) = single_quat(rot) else { return Ok(None) };
    array_of(rot.py(), &[3], &q.to_mrp().to_array()).map(Some)
}

/// A numpy bool scalar (`numpy.True_` / `numpy.False_`, what indexing a bool array gives).
fn np_bool(py: Python<'_>, b: bool) -> PyResult<Bound<'_, PyAny>> {
    let mut x = u8::from(b);
    let descr = numpy::dtype::<bool>(py);
    // SAFETY: PyArray_Scalar copies one byte (0 or 1, a valid numpy bool) from `x` into a
    // numpy bool scalar (descr borrowed, no base); it returns a new reference or NULL with an
    // exception set, which from_owned_ptr_or_err turns into a PyErr.
    unsafe {
        let p = numpy::PY_ARRAY_API.PyArray_Scalar(
            py,
            (&mut x as *mut u8).cast(),
            descr.as_dtype_ptr(),
            std::ptr::null_mut(),
        );
        Bound::from_owned_ptr_or_err(py, p)
    }
}

/// `Rotation.approx_equal` of two single rotations with a scalar `atol` (radians): the angle of
/// other · self⁻¹ below atol, as a numpy bool; None otherwise.
#[pyfunction]
fn fast_approx_equal<'py>(
    p: &Bound<'py, PyAny>,
    q: &Bound<'py, PyAny>,
    atol: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(a), Some(b), Some(tol)) = (single_quat(p), single_quat(q), scalar_of(atol)) else {
        return Ok(None);
    };
    np_bool(p.py(), (b * a.conjugate()).angle() < tol).map(Some)
}

/// `Rotation.__pow__` of a single rotation with a float or int exponent (as the general path:
/// 0 → identity, −1 → inverse, 1 → copy, else the rotation vector scaled); None otherwise.
#[pyfunction]
fn fast_pow<'py>(
    cls: &Bound<'py, PyAny>,
    rot: &Bound<'py, PyAny>,
    n: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(q), Some(n)) = (single_quat(rot), scalar_of(n)) else { return Ok(None) };
    let r = if n == 0.0 {
        DQuat::IDENTITY
    } else if n == -1.0 {
        q.conjugate()
    } else if n == 1.0 {
        q
    } else {
        DQuat::from_rotation_vector(q.to_rotation_vector() * n)
    };
    make_single(cls, r).map(Some)
}

/// `Rotation.identity()`: one identity rotation.
#[pyfunction]
fn fast_identity<'py>(cls: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    make_single(cls, DQuat::IDENTITY)
}

/// `Rotation.__init__` for one quaternion (float64 (4,) array or 4 numbers): sets `_quat`
/// and `_single` on `obj` and returns True; False (nothing set) for other inputs, zero or
/// NaN norms, or `normalize=False, copy=False` (which keeps the caller's array).
#[pyfunction]
fn fast_init(
    obj: &Bound<'_, PyAny>,
    quat: &Bound<'_, PyAny>,
    normalize: &Bound<'_, PyAny>,
    copy: &Bound<'_, PyAny>,
    scalar_first: &Bound<'_, PyAny>,
) -> PyResult<bool> {
    let Some(v) = small_floats::<4>(quat) else { return Ok(false) };
    let (Some(normalize), Some(copy), Some(scalar_first)) =
        (truthy(normalize), truthy(copy), truthy(scalar_first))
    else {
        return Ok(false);
    };
    if !normalize && !copy {
        return Ok(false);
    }
    let mut q = if scalar_first { DQuat::from_xyzw(v[1], v[2], v[3], v[0]) } else { DQuat::from_array(v) };
    if normalize {
        let n = q.length();
        if !(n > 0.0 && n.is_finite()) {
            return Ok(false);
        }
        q /= n;
    }
    let py = obj.py();
    obj.setattr(pyo3::intern!(py, "_quat"), array_of(py, &[1, 4], &q.to_array())?)?;
    obj.setattr(pyo3::intern!(py, "_single"), true)?;
    Ok(true)
}

/// `order` of the Davenport functions: "e"/"extrinsic" → true, "i"/"intrinsic" → false.
fn davenport_order(order: &Bound<'_, PyAny>) -> Option<bool> {
    match order.downcast::<pyo3::types::PyString>().ok()?.to_str().ok()? {
        "e" | "extrinsic" => Some(true),
        "i" | "intrinsic" => Some(false),
        _ => None,
    }
}

/// 1 to 3 axes for a single Davenport rotation: a float64 (n, 3) C-contiguous array, one (3,)
/// axis, or a list/tuple of n axes that `small_floats` reads; with n.
fn davenport_axes(obj: &Bound<'_, PyAny>) -> Option<([DVec3; 3], usize)> {
    let mut ax = [DVec3::ZERO; 3];
    if let Some(v) = small_floats::<3>(obj) {
        // One axis given as a vector, unless it is a list of three 3-vectors (handled below).
        ax[0] = DVec3::from_array(v);
        return Some((ax, 1));
    }
    if let Ok(a) = obj.downcast::<numpy::PyArray2<f64>>() {
        let n = a.shape()[0];
        if a.shape()[1] != 3 || !(1..=3).contains(&n) || !a.is_c_contiguous() {
            return None;
        }
        // SAFETY: a C-contiguous f64 array of 3n elements, read while holding the GIL (no Rust
        // code holds a mutable borrow of a Python-visible array then), copied out at once.
        let s = unsafe { a.as_slice() }.ok()?;
        for (k, a) in ax.iter_mut().enumerate().take(n) {
            *a = vec_at(s, k);
        }
        return Some((ax, n));
    }
    if obj.is_instance_of::<pyo3::types::PyList>() || obj.is_instance_of::<pyo3::types::PyTuple>() {
        let seq = obj.downcast::<pyo3::types::PySequence>().ok()?;
        let n = seq.len().ok()?;
        if !(1..=3).contains(&n) {
            return None;
        }
        for (k, a) in ax.iter_mut().enumerate().take(n) {
            *a = DVec3::from_array(small_floats::<3>(&seq.get_item(k).ok()?)?);
        }
        return Some((ax, n));
    }
    None
}

/// Axes divided by their norms and checked for orthogonality of consecutive axes the way the
/// Python layer does it with numpy (norm √((x² + y²) + z²), dot (a₀b₀ + a₁b₁) + a₂b₂), so a
/// fast-path result is bit-identical; None when a norm is zero or non-finite or a check fails
/// (`symmetric`: |dot| > 1e-7 fails, as in from_davenport; otherwise dot ≥ 1e-7, as in
/// as_davenport), which leaves the input to the general path and its errors.
fn unit_orthogonal_axes(ax: &mut [DVec3], symmetric: bool) -> Option<()> {
    for a in ax.iter_mut() {
        let n = (a.x * a.x + a.y * a.y + a.z * a.z).sqrt();
        if !(n > 0.0 && n.is_finite()) {
            return None;
        }
        *a = DVec3::new(a.x / n, a.y / n, a.z / n);
    }
    for w in ax.windows(2) {
        let d = w[0].x * w[1].x + w[0].y * w[1].y + w[0].z * w[1].z;
        let bad = if symmetric { d.abs() > 1e-7 } else { d >= 1e-7 };
        if bad || d.is_nan() {
            return None;
        }
    }
    Some(())
}

/// `Rotation.from_davenport` for one rotation: 1 to 3 axes and as many angles (a number for one
/// axis); None for any other input and for inputs the general path rejects.
#[pyfunction]
fn fast_from_davenport<'py>(
    cls: &Bound<'py, PyAny>,
    axes: &Bound<'py, PyAny>,
    order: &Bound<'py, PyAny>,
    angles: &Bound<'py, PyAny>,
    degrees: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(extrinsic), Some((mut ax, n))) = (davenport_order(order), davenport_axes(axes)) else {
        return Ok(None);
    };
    let (Some(mut an), Some(degrees)) = (euler_angles(angles, n), truthy(degrees)) else { return Ok(None) };
    if unit_orthogonal_axes(&mut ax[..n], true).is_none() {
        return Ok(None);
    }
    if degrees {
        an = an.map(|x| x * DEG);
    }
    make_single(cls, DQuat::from_davenport(&ax[..n], &an[..n], extrinsic)).map(Some)
}

/// `Rotation.as_davenport` of a single rotation about 3 axes; None otherwise, for inputs the
/// general path rejects, and at gimbal lock (the general path warns).
#[pyfunction]
fn fast_as_davenport<'py>(
    rot: &Bound<'py, PyAny>,
    axes: &Bound<'py, PyAny>,
    order: &Bound<'py, PyAny>,
    degrees: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let (Some(q), Some(extrinsic), Some((mut ax, 3)), Some(degrees)) =
        (single_quat(rot), davenport_order(order), davenport_axes(axes), truthy(degrees))
    else {
        return Ok(None);
    };
    if unit_orthogonal_axes(&mut ax, false).is_none() {
        return Ok(None);
    }
    let (a, lock) = q.to_davenport(ax, extrinsic);
    if lock {
        return Ok(None);
    }
    let scale = if degrees { 180.0 / std::f64::consts::PI } else { 1.0 };
    array_of(rot.py(), &[3], &a.map(|x| x * scale)).map(Some)
}

/// A Python float (or float subclass such as numpy.float64) or int as f64.
fn scalar_of(obj: &Bound<'_, PyAny>) -> Option<f64> {
    if let Ok(f) = obj.downcast::<pyo3::types::PyFloat>() {
        return Some(f.value());
    }
    if obj.is_exact_instance_of::<pyo3::types::PyInt>() {
        return obj.extract::<f64>().ok();
    }
    None
}

/// `Slerp.__call__` at one scalar time inside [times[0], times[-1]]: keys (k, 4) and times
/// (k,) as stored by `Slerp`, the same computation as `slerp` on one item; None otherwise
/// (arrays of times, times out of range or NaN: the general path handles or reports them).
#[pyfunction]
fn fast_slerp<'py>(
    cls: &Bound<'py, PyAny>,
    keys: &Bound<'py, PyAny>,
    times: &Bound<'py, PyAny>,
    t: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(x) = scalar_of(t) else { return Ok(None) };
    let (Ok(ka), Ok(ta)) =
        (keys.downcast::<numpy::PyArray2<f64>>(), times.downcast::<numpy::PyArray1<f64>>())
    else {
        return Ok(None);
    };
    if !ka.is_c_contiguous() || !ta.is_contiguous() {
        return Ok(None);
    }
    // SAFETY: contiguous f64 arrays read while holding the GIL (no Rust code holds a mutable
    // borrow of a Python-visible array then).
    let (Ok(k), Ok(tk)) = (unsafe { ka.as_slice() }, unsafe { ta.as_slice() }) else { return Ok(None) };
    let nk = tk.len();
    if nk < 2 || k.len() != 4 * nk || ka.shape()[1] != 4 {
        return Ok(None);
    }
    // `!(a >= b)` sends NaN to the general path, which raises the range error for it.
    if !(x >= tk[0]) || !(x <= tk[nk - 1]) {
        return Ok(None);
    }
    let q = if nk == 2 {
        // As `slerp`'s one-segment branch: the pair kernel at the fraction.
        let (t0, dt) = (tk[0], tk[1] - tk[0]);
        let u = if t0 == 0.0 && dt == 1.0 { x } else { (x - t0) / dt };
        let mut o = [DQuat::IDENTITY];
        if Batch::best().slerp_pair_at(quat_at(k, 0), quat_at(k, 1), &[u], &mut o).is_err() {
            return Ok(None);
        }
        o[0]
    } else {
        let seg = segment_of(tk, x);
        slerp_in_segment(k, tk, seg, key_delta(k, seg), x)
    };
    make_single(cls, q).map(Some)
}

// ---------------------------------------------------------------------------------------
// Extras scipy does not have: swing–twist, engine frames and Euler presets.

fn val_err(e: putar::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Swing–twist split of quats (n, 4) about `axis` (non-zero): (swing (n, 4), twist (n, 4))
/// with swing * twist == q and twist a rotation about the axis.
#[pyfunction]
fn swing_twist<'py>(py: Python<'py>, quat: Arr<'py>, axis: [f64; 3]) -> PyResult<(Out<'py>, Out<'py>)> {
    let q = data(&quat, 4, "quat")?;
    let ax = DVec3::from_array(axis).try_normalize().map_err(val_err)?;
    let swing = new_out(py, quat.shape());
    let twist = new_out(py, quat.shape());
    {
        let mut ws = swing.readwrite();
        let mut wt = twist.readwrite();
        let os = ws.as_slice_mut()?;
        let ot = wt.as_slice_mut()?;
        py.allow_threads(|| {
            for i in 0..q.len() / 4 {
                let (a, b) = quat_at(q, i).swing_twist(ax);
                os[4 * i..4 * i + 4].copy_from_slice(&a.to_array());
                ot[4 * i..4 * i + 4].copy_from_slice(&b.to_array());
            }
        });
    }
    Ok((swing, twist))
}

fn frame_change(src: &str, dst: &str) -> PyResult<putar::FrameChange> {
    let a: putar::Frame = src.parse().map_err(val_err)?;
    let b: putar::Frame = dst.parse().map_err(val_err)?;
    Ok(a.to(b))
}

/// Rotations (n, 4) re-expressed from engine frame `src` to `dst` (e.g. "unity", "unreal").
#[pyfunction]
fn frame_quats<'py>(py: Python<'py>, quat: Arr<'py>, src: &str, dst: &str) -> PyResult<Out<'py>> {
    let c = frame_change(src, dst)?;
    let q = data(&quat, 4, "quat")?;
    let out = new_out(py, quat.shape());
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| for_each_out::<4, _>(o, |i, o| put_quat(o, c.quat(quat_at(q, i)))));
    drop(w);
    Ok(out)
}

/// Vectors (n, 3) re-expressed from engine frame `src` to `dst`.
#[pyfunction]
fn frame_vectors<'py>(py: Python<'py>, vectors: Arr<'py>, src: &str, dst: &str) -> PyResult<Out<'py>> {
    let c = frame_change(src, dst)?;
    let v = data(&vectors, 3, "vectors")?;
    let out = new_out(py, vectors.shape());
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| for_each_out::<3, _>(o, |i, o| put_vec(o, c.vector(vec_at(v, i)))));
    drop(w);
    Ok(out)
}

/// Engine Euler angles (n, 3) → quaternions. unity: (x, y, z) degrees; unreal: (roll, pitch,
/// yaw) degrees; godot / blender / threejs: radians in `order` (default: the engine's).
#[pyfunction]
#[pyo3(signature = (engine, angles, order=None))]
fn engine_euler_to_quats<'py>(
    py: Python<'py>,
    engine: &str,
    angles: Arr<'py>,
    order: Option<&str>,
) -> PyResult<Out<'py>> {
    let a = data(&angles, 3, "angles")?;
    let engine = putar::convention::EngineEuler::parse(engine, order).map_err(val_err)?;
    let out = new_out(py, &with_tail(&lead_shape(&angles), &[4]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| for_each_out::<4, _>(o, |i, o| put_quat(o, engine.from_euler(vec_at(a, i)))));
    drop(w);
    Ok(out)
}

/// Quaternions (n, 4) → engine Euler angles (n, 3), the inverse of `engine_euler_to_quats`.
#[pyfunction]
#[pyo3(signature = (engine, quat, order=None))]
fn quats_to_engine_euler<'py>(
    py: Python<'py>,
    engine: &str,
    quat: Arr<'py>,
    order: Option<&str>,
) -> PyResult<Out<'py>> {
    let q = data(&quat, 4, "quat")?;
    let engine = putar::convention::EngineEuler::parse(engine, order).map_err(val_err)?;
    let out = new_out(py, &with_tail(&lead_shape(&quat), &[3]));
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| for_each_out::<3, _>(o, |i, o| put_vec(o, engine.to_euler(quat_at(q, i)))));
    drop(w);
    Ok(out)
}

// ---------------------------------------------------------------------------------------
// Animation extras: pairwise (fast) slerp, squad / C² B-spline through keys, glTF tracks.

/// Pairwise shortest-path slerp of a (na, 4) and b (nb, 4) at t (nt,), each count 1 or n;
/// `fast` uses the core's trig-free `slerp_fast` (max error ~4.8e-7 rad in f64).
#[pyfunction]
fn slerp_pairs<'py>(
    py: Python<'py>,
    a: Arr<'py>,
    b: Arr<'py>,
    t: Arr<'py>,
    fast: bool,
) -> PyResult<Out<'py>> {
    let qa = data(&a, 4, "a")?;
    let qb = data(&b, 4, "b")?;
    let tt = data(&t, 1, "t")?;
    let (na, nb, nt) = (qa.len() / 4, qb.len() / 4, tt.len());
    let n = na.max(nb).max(nt);
    let n = if na == 0 || nb == 0 || nt == 0 { 0 } else { n };
    if [na, nb, nt].iter().any(|&k| !(k == 1 || k == n)) && n != 0 {
        return Err(PyValueError::new_err("slerp: a, b and t must have 1 or the same number of items"));
    }
    let out = new_out(py, &[n, 4]);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    let pick = |k: usize, i: usize| if k == 1 { 0 } else { i };
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            let (x, y, u) = (quat_at(qa, pick(na, i)), quat_at(qb, pick(nb, i)), tt[pick(nt, i)]);
            put_quat(o, if fast { x.slerp_fast(y, u) } else { x.slerp(y, u) })
        })
    });
    drop(w);
    Ok(out)
}

/// Keys (k, 4) sampled at parameters u (n,) with the C¹ squad (Catmull-Rom-like) curve
/// (`bspline = false`) or the C² cumulative cubic B-spline of the keys as control points.
#[pyfunction]
fn key_curve<'py>(py: Python<'py>, keys: Arr<'py>, u: Arr<'py>, bspline: bool) -> PyResult<Out<'py>> {
    let k = data(&keys, 4, "keys")?;
    let uu = data(&u, 1, "u")?;
    let ks: Vec<DQuat> = (0..k.len() / 4).map(|i| quat_at(k, i)).collect();
    let out = new_out(py, &[uu.len(), 4]);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    py.allow_threads(|| {
        for_each_out::<4, _>(o, |i, o| {
            put_quat(
                o,
                if bspline { putar::cubic_bspline(&ks, uu[i]) } else { putar::catmull_rom(&ks, uu[i]) },
            )
        })
    });
    drop(w);
    Ok(out)
}

/// The core's glTF-style [`putar::track::RotationTrack`] behind `putar.RotationTrack`.
#[pyclass(frozen, module = "putar._putar")]
struct TrackCore {
    inner: putar::track::RotationTrack<f64>,
}

#[pymethods]
impl TrackCore {
    /// times (k,), values (k, 4) or (3k, 4) for CUBICSPLINE, interpolation "STEP" / "LINEAR" /
    /// "CUBICSPLINE".
    #[new]
    fn new(times: Arr<'_>, values: Arr<'_>, interpolation: &str) -> PyResult<Self> {
        use putar::track::Interpolation;
        let mode = match interpolation {
            "STEP" => Interpolation::Step,
            "LINEAR" => Interpolation::Linear,
            "CUBICSPLINE" => Interpolation::CubicSpline,
            other => {
                return Err(PyValueError::new_err(format!(
                    "interpolation must be 'STEP', 'LINEAR' or 'CUBICSPLINE', got {other:?}"
                )))
            }
        };
        let t = data(&times, 1, "times")?.to_vec();
        let v = data(&values, 4, "values")?;
        let qs: Vec<DQuat> = (0..v.len() / 4).map(|i| quat_at(v, i)).collect();
        let inner = putar::track::RotationTrack::try_new(t, qs, mode).map_err(val_err)?;
        Ok(Self { inner })
    }

    /// Samples (n, 4) at times t (n,), clamped outside the key range.
    fn sample<'py>(&self, py: Python<'py>, t: Arr<'py>) -> PyResult<Out<'py>> {
        let tt = data(&t, 1, "t")?;
        let out = new_out(py, &[tt.len(), 4]);
        let mut w = out.readwrite();
        let o = w.as_slice_mut()?;
        let os = putar::batch::quats_from_flat_mut(o).map_err(val_err)?;
        let s = &self.inner;
        py.allow_threads(|| s.sample_into(tt, os)).map_err(val_err)?;
        drop(w);
        Ok(out)
    }
}

// ---------------------------------------------------------------------------------------
// Smallest-three compression (32, 48 or 64 bits per rotation).

/// Packs quats (n, 4) with the core's smallest-three encoder: uint32 (n,) for 32 bits,
/// uint16 (n, 3) for 48, uint64 (n,) for 64.
#[pyfunction]
fn pack<'py>(py: Python<'py>, quat: Arr<'py>, bits: u32) -> PyResult<Bound<'py, PyAny>> {
    let q = data(&quat, 4, "quat")?;
    let n = q.len() / 4;
    match bits {
        32 => {
            let v: Vec<u32> = py.allow_threads(|| (0..n).map(|i| quat_at(q, i).pack32()).collect());
            Ok(numpy::PyArray1::from_vec(py, v).into_any())
        }
        48 => {
            let v: Vec<u16> = py.allow_threads(|| (0..n).flat_map(|i| quat_at(q, i).pack48()).collect());
            Ok(numpy::PyArray1::from_vec(py, v).reshape([n, 3])?.into_any())
        }
        64 => {
            let v: Vec<u64> = py.allow_threads(|| (0..n).map(|i| quat_at(q, i).pack64()).collect());
            Ok(numpy::PyArray1::from_vec(py, v).into_any())
        }
        other => Err(PyValueError::new_err(format!("`bits` must be 32, 48 or 64, got {other}"))),
    }
}

fn unpacked<'py>(py: Python<'py>, qs: Result<Vec<DQuat>, (usize, putar::Error)>) -> PyResult<Out<'py>> {
    let qs = qs.map_err(|(i, e)| PyValueError::new_err(format!("item {i}: {e}")))?;
    let out = new_out(py, &[qs.len(), 4]);
    let mut w = out.readwrite();
    let o = w.as_slice_mut()?;
    for (k, q) in qs.iter().enumerate() {
        o[4 * k..4 * k + 4].copy_from_slice(&q.to_array());
    }
    drop(w);
    Ok(out)
}

/// Unpacks uint32 (n,) words from `pack(.., 32)`, rejecting bit patterns no packer produces.
#[pyfunction]
fn unpack32<'py>(py: Python<'py>, words: numpy::PyReadonlyArray1<'py, u32>) -> PyResult<Out<'py>> {
    let w = words.as_slice()?;
    unpacked(py, w.iter().enumerate().map(|(i, &b)| DQuat::try_unpack32(b).map_err(|e| (i, e))).collect())
}

/// Unpacks uint16 (n, 3) words from `pack(.., 48)`.
#[pyfunction]
fn unpack48<'py>(py: Python<'py>, words: numpy::PyReadonlyArray2<'py, u16>) -> PyResult<Out<'py>> {
    let w = words.as_slice()?;
    if words.shape()[1] != 3 {
        return Err(PyValueError::new_err("48-bit packed rotations must have shape (N, 3)"));
    }
    unpacked(
        py,
        w.chunks_exact(3)
            .enumerate()
            .map(|(i, c)| DQuat::try_unpack48([c[0], c[1], c[2]]).map_err(|e| (i, e)))
            .collect(),
    )
}

/// Unpacks uint64 (n,) words from `pack(.., 64)`.
#[pyfunction]
fn unpack64<'py>(py: Python<'py>, words: numpy::PyReadonlyArray1<'py, u64>) -> PyResult<Out<'py>> {
    let w = words.as_slice()?;
    unpacked(py, w.iter().enumerate().map(|(i, &b)| DQuat::try_unpack64(b).map_err(|e| (i, e))).collect())
}

/// The compiled half of the `putar` Python package.
#[pymodule]
fn _putar(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<SplineCore>()?;
    m.add_class::<TrackCore>()?;
    m.add_function(wrap_pyfunction!(pack, m)?)?;
    m.add_function(wrap_pyfunction!(unpack32, m)?)?;
    m.add_function(wrap_pyfunction!(unpack48, m)?)?;
    m.add_function(wrap_pyfunction!(unpack64, m)?)?;
    m.add_function(wrap_pyfunction!(slerp_pairs, m)?)?;
    m.add_function(wrap_pyfunction!(key_curve, m)?)?;
    m.add_function(wrap_pyfunction!(swing_twist, m)?)?;
    m.add_function(wrap_pyfunction!(frame_quats, m)?)?;
    m.add_function(wrap_pyfunction!(frame_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(engine_euler_to_quats, m)?)?;
    m.add_function(wrap_pyfunction!(quats_to_engine_euler, m)?)?;
    m.add_function(wrap_pyfunction!(fast_from_quat, m)?)?;
    m.add_function(wrap_pyfunction!(fast_apply, m)?)?;
    m.add_function(wrap_pyfunction!(fast_mul, m)?)?;
    m.add_function(wrap_pyfunction!(fast_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(fast_from_euler, m)?)?;
    m.add_function(wrap_pyfunction!(fast_as_euler, m)?)?;
    m.add_function(wrap_pyfunction!(fast_as_quat, m)?)?;
    m.add_function(wrap_pyfunction!(fast_as_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(fast_inv, m)?)?;
    m.add_function(wrap_pyfunction!(fast_magnitude, m)?)?;
    m.add_function(wrap_pyfunction!(fast_slerp, m)?)?;
    m.add_function(wrap_pyfunction!(fast_from_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(fast_as_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(fast_from_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(fast_as_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(fast_approx_equal, m)?)?;
    m.add_function(wrap_pyfunction!(fast_pow, m)?)?;
    m.add_function(wrap_pyfunction!(fast_identity, m)?)?;
    m.add_function(wrap_pyfunction!(fast_init, m)?)?;
    m.add_function(wrap_pyfunction!(fast_from_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(fast_as_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(from_quat, m)?)?;
    m.add_function(wrap_pyfunction!(as_quat, m)?)?;
    m.add_function(wrap_pyfunction!(as_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(from_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(as_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(from_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(as_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(from_euler, m)?)?;
    m.add_function(wrap_pyfunction!(as_euler, m)?)?;
    m.add_function(wrap_pyfunction!(compose, m)?)?;
    m.add_function(wrap_pyfunction!(apply, m)?)?;
    m.add_function(wrap_pyfunction!(inv, m)?)?;
    m.add_function(wrap_pyfunction!(magnitude, m)?)?;
    m.add_function(wrap_pyfunction!(angle_between, m)?)?;
    m.add_function(wrap_pyfunction!(power, m)?)?;
    m.add_function(wrap_pyfunction!(slerp, m)?)?;
    m.add_function(wrap_pyfunction!(mean, m)?)?;
    m.add_function(wrap_pyfunction!(align_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(group, m)?)?;
    m.add_function(wrap_pyfunction!(reduce, m)?)?;
    m.add_function(wrap_pyfunction!(from_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(as_davenport, m)?)?;
    Ok(())
}
