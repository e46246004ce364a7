//! Linear algebra, generic over [`Scalar`] (Gaussian elimination) and over [`ExactInt`]
//! (fraction-free Bareiss elimination on integer data).
//!
//! Matrices are slices of rows. On exact backends every result is exact; on `f64` the
//! same code runs with partial pivoting (the largest pivot in absolute value) and the
//! result is only as good as floating point allows — no predicate of the exact engine is
//! ever decided here in `f64`.

// Index loops over rows and columns read best in elimination code.
#![allow(clippy::needless_range_loop)]

pub mod inertia;
pub mod schur;

use crate::scalar::{ExactInt, Scalar};
use std::cmp::Ordering;

/// Row-reduces `m` in place to row echelon form and returns the pivot columns, together
/// with the sign of the row permutation that was applied (`true` = odd).
///
/// Exact backends take the first non-zero pivot; `f64` takes the largest in absolute
/// value. Cost: `O(rows · cols · min(rows, cols))` field operations.
fn echelon<T: Scalar>(m: &mut [Vec<T>]) -> (Vec<usize>, bool) {
    let rows = m.len();
    let cols = m.first().map_or(0, Vec::len);
    let mut pivots = Vec::new();
    let mut odd = false;
    let mut r = 0;
    for c in 0..cols {
        if r == rows {
            break;
        }
        let pick = if T::EXACT {
            (r..rows).find(|&i| !m[i][c].is_zero())
        } else {
            (r..rows).filter(|&i| !m[i][c].is_zero()).max_by(|&i, &j| {
                m[i][c]
                    .abs()
                    .partial_cmp(&m[j][c].abs())
                    .unwrap_or(Ordering::Equal)
            })
        };
        let Some(p) = pick else { continue };
        if p != r {
            m.swap(p, r);
            odd = !odd;
        }
        let inv = m[r][c].recip();
        for i in r + 1..rows {
            if m[i][c].is_zero() {
                continue;
            }
            let f = m[i][c].mul(&inv);
            m[i][c] = T::zero();
            for k in c + 1..cols {
                let t = f.mul(&m[r][k]);
                m[i][k].sub_assign(&t);
            }
        }
        pivots.push(c);
        r += 1;
    }
    (pivots, odd)
}

/// The determinant of a square matrix.
///
/// # Panics
/// If the matrix is not square.
pub fn det<T: Scalar>(m: &[Vec<T>]) -> T {
    let n = m.len();
    assert!(m.iter().all(|r| r.len() == n), "det: matrix is not square");
    let mut a = m.to_vec();
    let (pivots, odd) = echelon(&mut a);
    if pivots.len() < n {
        return T::zero();
    }
    let mut d = T::one();
    for (i, row) in a.iter().enumerate() {
        d.mul_assign(&row[i]);
    }
    if odd {
        d.neg()
    } else {
        d
    }
}

/// The rank of a matrix (rows may be empty).
pub fn rank<T: Scalar>(m: &[Vec<T>]) -> usize {
    let mut a = m.to_vec();
    echelon(&mut a).0.len()
}

/// A basis of the null space `{x : A x = 0}` of an `r × n` matrix with `n` columns (`n` is
/// given so that an empty `A` has the whole space as null space). Basis vectors are in
/// reduced form: each has a 1 in one free column and 0 in the other free columns.
pub fn null_space<T: Scalar>(a: &[Vec<T>], n: usize) -> Vec<Vec<T>> {
    let mut m = a.to_vec();
    let (pivots, _) = echelon(&mut m);
    // back-substitute to reduced row echelon form
    for (r, &c) in pivots.iter().enumerate().rev() {
        let inv = m[r][c].recip();
        for k in c..n {
            let t = m[r][k].mul(&inv);
            m[r][k] = t;
        }
        for i in 0..r {
            if m[i][c].is_zero() {
                continue;
            }
            let f = m[i][c].clone();
            for k in c..n {
                let t = f.mul(&m[r][k]);
                m[i][k].sub_assign(&t);
            }
        }
    }
    let mut basis = Vec::new();
    for free in (0..n).filter(|c| !pivots.contains(c)) {
        let mut x = vec![T::zero(); n];
        x[free] = T::one();
        for (r, &c) in pivots.iter().enumerate() {
            x[c] = m[r][free].neg();
        }
        basis.push(x);
    }
    basis
}

/// The generalized cross product of `n − 1` vectors in `R^n`: the vector `c` with
/// `det[rows; y] = c · y` for every `y`. For `n = 3` it is the cross product; for `n = 2`
/// and the single row `(a, b)` it is `(−b, a)`.
///
/// # Panics
/// If there are not exactly `n − 1` rows of length `n`, `n ≥ 2`.
pub fn cofactor_vector<T: Scalar>(rows: &[Vec<T>]) -> Vec<T> {
    let n = rows.len() + 1;
    assert!(
        n >= 2 && rows.iter().all(|r| r.len() == n),
        "cofactor_vector: need n-1 rows of length n"
    );
    (0..n)
        .map(|k| {
            let minor: Vec<Vec<T>> = rows
                .iter()
                .map(|r| {
                    r.iter()
                        .enumerate()
                        .filter(|&(j, _)| j != k)
                        .map(|(_, x)| x.clone())
                        .collect()
                })
                .collect();
            let d = if minor.is_empty() {
                T::one()
            } else {
                det(&minor)
            };
            // the cofactor of entry (n-1, k): sign (-1)^(n-1+k)
            if (n - 1 + k) % 2 == 1 {
                d.neg()
            } else {
                d
            }
        })
        .collect()
}

/// The lexicographically first set of columns of `rows` that are linearly independent and
/// span the column space: the pivot columns of a row echelon form (one elimination pass).
///
/// The coordinate projection onto these columns is injective on the row space of `rows`,
/// so it is a chart of the linear span of the rows (used to rebuild a face of a polytope in
/// its own affine hull). Cost: one Gaussian elimination.
///
/// ```
/// use polardual::linalg::independent_columns;
/// // rows spanning {y : y_0 = y_1}: columns 0 and 2 suffice (column 1 repeats column 0)
/// let rows = vec![vec![1.0, 1.0, 0.0], vec![2.0, 2.0, 1.0]];
/// assert_eq!(independent_columns(&rows), vec![0, 2]);
/// ```
pub fn independent_columns<T: Scalar>(rows: &[Vec<T>]) -> Vec<usize> {
    let mut m = rows.to_vec();
    echelon(&mut m).0
}

/// Solves `A x = b` for a square non-singular `A`; `None` if `A` is singular.
///
/// # Panics
/// If the shapes disagree.
pub fn solve<T: Scalar>(a: &[Vec<T>], b: &[T]) -> Option<Vec<T>> {
    let n = a.len();
    assert!(
        b.len() == n && a.iter().all(|r| r.len() == n),
        "solve: shape mismatch"
    );
    let mut m: Vec<Vec<T>> = a
        .iter()
        .zip(b)
        .map(|(r, bi)| {
            let mut row = r.clone();
            row.push(bi.clone());
            row
        })
        .collect();
    let (pivots, _) = echelon(&mut m);
    if pivots.len() < n || pivots[n - 1] != n - 1 {
        return None;
    }
    let mut x = vec![T::zero(); n];
    for i in (0..n).rev() {
        let mut s = m[i][n].clone();
        for k in i + 1..n {
            let t = m[i][k].mul(&x[k]);
            s.sub_assign(&t);
        }
        x[i] = s.div(&m[i][i]);
    }
    Some(x)
}

/// The dot product of two equally long vectors.
pub fn dot<T: Scalar>(a: &[T], b: &[T]) -> T {
    let mut s = T::zero();
    for (x, y) in a.iter().zip(b) {
        s.add_mul_assign(x, y);
    }
    s
}

/// The generalized cross product of `n − 1` integer rows of length `n` (see
/// [`cofactor_vector`]), by fraction-free determinants: `det[rows; y] = c · y`.
pub fn cofactor_vector_int<I: ExactInt, R: AsRef<[I]>>(rows: &[R]) -> Vec<I> {
    let n = rows.len() + 1;
    (0..n)
        .map(|k| {
            let minor: Vec<Vec<I>> = rows
                .iter()
                .map(|r| {
                    r.as_ref()
                        .iter()
                        .enumerate()
                        .filter(|&(j, _)| j != k)
                        .map(|(_, x)| x.clone())
                        .collect()
                })
                .collect();
            let d = det_int(&minor);
            // the cofactor of entry (n-1, k): sign (-1)^(n-1+k)
            if (n - 1 + k) % 2 == 1 {
                d.neg()
            } else {
                d
            }
        })
        .collect()
}

/// Fraction-free (Bareiss) elimination of an integer matrix in place; returns the pivot
/// columns and the permutation parity. Every intermediate entry is a minor of the input,
/// so entries stay as small as the data allow.
fn bareiss<I: ExactInt>(m: &mut [Vec<I>]) -> (Vec<usize>, bool) {
    let rows = m.len();
    let cols = m.first().map_or(0, Vec::len);
    let mut pivots = Vec::new();
    let mut odd = false;
    let mut prev = I::one();
    let mut r = 0;
    for c in 0..cols {
        if r == rows {
            break;
        }
        let Some(p) = (r..rows).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        if p != r {
            m.swap(p, r);
            odd = !odd;
        }
        let (top, rest) = m.split_at_mut(r + 1);
        let piv = &top[r];
        for row in rest.iter_mut() {
            for k in c + 1..cols {
                // row[k] = (piv[c]*row[k] - row[c]*piv[k]) / prev
                let mut t = piv[c].mul(&row[k]);
                t.sub_mul_assign(&row[c], &piv[k]);
                row[k] = t.div_exact(&prev);
            }
            row[c] = I::zero();
        }
        prev = top[r][c].clone();
        pivots.push(c);
        r += 1;
    }
    (pivots, odd)
}

/// The determinant of a square integer matrix, by fraction-free elimination.
///
/// # Panics
/// If the matrix is not square.
pub fn det_int<I: ExactInt>(m: &[Vec<I>]) -> I {
    let n = m.len();
    assert!(
        m.iter().all(|r| r.len() == n),
        "det_int: matrix is not square"
    );
    if n == 0 {
        return I::one();
    }
    let mut a = m.to_vec();
    let (pivots, odd) = bareiss(&mut a);
    if pivots.len() < n {
        return I::zero();
    }
    let d = a[n - 1][n - 1].clone();
    if odd {
        d.neg()
    } else {
        d
    }
}

/// The rank of an integer matrix, by fraction-free elimination.
pub fn rank_int<I: ExactInt>(m: &[Vec<I>]) -> usize {
    let mut a = m.to_vec();
    bareiss(&mut a).0.len()
}

/// The rank of the rows of `m` selected by `sel`, by fraction-free elimination.
pub fn rank_int_of<I: ExactInt>(m: &[Vec<I>], sel: impl IntoIterator<Item = usize>) -> usize {
    let mut a: Vec<Vec<I>> = sel.into_iter().map(|i| m[i].clone()).collect();
    bareiss(&mut a).0.len()
}

/// An integer basis of the null space of an integer matrix with `n` columns: each basis
/// vector is primitive and integral.
pub fn null_space_int<I: ExactInt, Q>(a: &[Vec<I>], n: usize) -> Vec<Vec<I>>
where
    Q: crate::scalar::ExactScalar<Int = I>,
{
    let rows: Vec<Vec<Q>> = a
        .iter()
        .map(|r| r.iter().map(Q::from_int).collect())
        .collect();
    null_space(&rows, n)
        .iter()
        .map(|v| crate::scalar::primitive_integer_vector(v))
        .collect()
}
