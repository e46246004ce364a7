//! Exact inertia of a sparse symmetric rational matrix, with a certificate that anyone can
//! re-multiply (MATH.md, "Exact inertia").
//!
//! The matrix `M` is factored as `P M Pᵀ = L D Lᵀ` with `P` a permutation, `L` unit lower
//! triangular and `D` block diagonal with 1×1 and 2×2 blocks. By Sylvester's law of
//! inertia `M` and `D` have the same numbers of positive, zero and negative eigenvalues,
//! and those of `D` are read off block by block. The factorization is the
//! [`InertiaCertificate`]; [`InertiaCertificate::verify`] checks it by exact sparse
//! re-multiplication.
//!
//! The elimination is right-looking on the sparse active Schur complement, with the next
//! pivot chosen by minimum degree, so that graph-Laplacian-like matrices of planar graphs
//! (the Colin de Verdière matrices of 3-polytopes) stay sparse. An independent, dense,
//! exact oracle for small matrices is [`characteristic_polynomial`] (division-free
//! Berkowitz) with [`descartes_inertia`].

use crate::scalar::{ExactScalar, Scalar};
use std::cmp::{Ordering, Reverse};
use std::collections::btree_map::Entry;
use std::collections::{BTreeMap, BTreeSet, BinaryHeap};
use thiserror::Error;

/// Why a matrix could not be built as a [`SymmetricMatrix`].
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum InertiaError {
    /// A row of a dense matrix has the wrong length.
    #[error("row {row} has {len} entries but the matrix has {n} rows: a symmetric matrix must be square")]
    NotSquare {
        /// The first row of the wrong length.
        row: usize,
        /// Its length.
        len: usize,
        /// The number of rows.
        n: usize,
    },
    /// `M_ij ≠ M_ji` (the first such pair in row-major order, `i < j` for dense input).
    #[error("entry ({i}, {j}) differs from entry ({j}, {i}): the matrix is not symmetric (give both triangles)")]
    NotSymmetric {
        /// Row of the first asymmetric entry.
        i: usize,
        /// Column of the first asymmetric entry.
        j: usize,
    },
    /// An entry lies outside the `n × n` matrix.
    #[error("entry ({i}, {j}) is out of range for a {n}×{n} matrix")]
    OutOfRange {
        /// Row of the entry.
        i: usize,
        /// Column of the entry.
        j: usize,
        /// The size of the matrix.
        n: usize,
    },
    /// The same position is given twice.
    #[error("entry ({i}, {j}) is given more than once")]
    Duplicate {
        /// Row of the entry.
        i: usize,
        /// Column of the entry.
        j: usize,
    },
}

/// A sparse symmetric matrix: per row, the nonzero `(column, value)` pairs sorted by
/// column, with both triangles stored (so `row(i)` lists every nonzero of row `i`).
///
/// Symmetry is checked when the matrix is built and cannot be broken afterwards.
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricMatrix<Q> {
    rows: Vec<Vec<(usize, Q)>>,
}

impl<Q: Scalar> SymmetricMatrix<Q> {
    /// The sparse form of a dense square symmetric matrix (zeros are dropped).
    ///
    /// Errors: [`InertiaError::NotSquare`] naming the first row of the wrong length,
    /// [`InertiaError::NotSymmetric`] naming the first `(i, j)`, `i < j`, in row-major
    /// order with `M_ij ≠ M_ji`. Cost: `O(n²)`.
    pub fn from_dense(rows: &[Vec<Q>]) -> Result<Self, InertiaError> {
        let n = rows.len();
        if let Some((row, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != n) {
            return Err(InertiaError::NotSquare {
                row,
                len: r.len(),
                n,
            });
        }
        for i in 0..n {
            for j in i + 1..n {
                if rows[i][j] != rows[j][i] {
                    return Err(InertiaError::NotSymmetric { i, j });
                }
            }
        }
        let rows = rows
            .iter()
            .map(|r| {
                r.iter()
                    .enumerate()
                    .filter(|(_, x)| !x.is_zero())
                    .map(|(j, x)| (j, x.clone()))
                    .collect()
            })
            .collect();
        Ok(SymmetricMatrix { rows })
    }

    /// The `n × n` matrix with the given entries `(i, j, M_ij)`, in any order.
    ///
    /// Convention: **both triangles** are given — every off-diagonal nonzero `(i, j)` must
    /// come with its mirror `(j, i)` of the same value. Zero values are dropped (a zero may
    /// be given for one triangle only if the mirror is absent or zero too).
    ///
    /// Errors, checked in this order: [`InertiaError::OutOfRange`] (the first such entry
    /// in input order), [`InertiaError::Duplicate`] (a position given twice, also with
    /// zero values; the smallest in row-major order), [`InertiaError::NotSymmetric`] (the
    /// first nonzero in row-major order without an equal mirror).
    /// Cost: `O(e log e)` for `e` entries.
    pub fn from_entries(n: usize, entries: Vec<(usize, usize, Q)>) -> Result<Self, InertiaError> {
        if let Some(&(i, j, _)) = entries.iter().find(|(i, j, _)| *i >= n || *j >= n) {
            return Err(InertiaError::OutOfRange { i, j, n });
        }
        let mut entries = entries;
        entries.sort_by_key(|&(i, j, _)| (i, j));
        if let Some(w) = entries
            .windows(2)
            .find(|w| (w[0].0, w[0].1) == (w[1].0, w[1].1))
        {
            return Err(InertiaError::Duplicate {
                i: w[0].0,
                j: w[0].1,
            });
        }
        let mut rows: Vec<Vec<(usize, Q)>> = vec![Vec::new(); n];
        for (i, j, x) in entries {
            if !x.is_zero() {
                rows[i].push((j, x));
            }
        }
        let m = SymmetricMatrix { rows };
        for (i, j, x) in m.entries() {
            if i != j && m.lookup(j, i) != Some(x) {
                return Err(InertiaError::NotSymmetric { i, j });
            }
        }
        Ok(m)
    }

    /// The size `n` of the `n × n` matrix.
    pub fn n(&self) -> usize {
        self.rows.len()
    }

    /// The number of stored nonzeros (both triangles).
    pub fn nnz(&self) -> usize {
        self.rows.iter().map(Vec::len).sum()
    }

    /// The stored value at `(i, j)`, if nonzero. `O(log deg)`.
    fn lookup(&self, i: usize, j: usize) -> Option<&Q> {
        let r = &self.rows[i];
        r.binary_search_by_key(&j, |&(c, _)| c)
            .ok()
            .map(|k| &r[k].1)
    }

    /// The entry `M_ij` (zero if not stored). `O(log deg)`.
    ///
    /// # Panics
    /// If `i ≥ n`.
    pub fn get(&self, i: usize, j: usize) -> Q {
        self.lookup(i, j).cloned().unwrap_or_else(Q::zero)
    }

    /// The nonzeros of row `i` as `(column, value)`, sorted by column.
    ///
    /// # Panics
    /// If `i ≥ n`.
    pub fn row(&self, i: usize) -> &[(usize, Q)] {
        &self.rows[i]
    }

    /// The dense matrix. `O(n²)`.
    pub fn to_dense(&self) -> Vec<Vec<Q>> {
        let n = self.n();
        self.rows
            .iter()
            .map(|r| {
                let mut d = vec![Q::zero(); n];
                for (j, x) in r {
                    d[*j] = x.clone();
                }
                d
            })
            .collect()
    }

    /// All stored nonzeros `(i, j, M_ij)`, both triangles, in row-major order.
    pub fn entries(&self) -> impl Iterator<Item = (usize, usize, &Q)> + '_ {
        self.rows
            .iter()
            .enumerate()
            .flat_map(|(i, r)| r.iter().map(move |(j, x)| (i, *j, x)))
    }
}

/// The inertia of a symmetric matrix: the numbers of positive, zero and negative
/// eigenvalues (with multiplicity).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Inertia {
    /// The number of positive eigenvalues.
    pub positive: usize,
    /// The number of zero eigenvalues (the corank).
    pub zero: usize,
    /// The number of negative eigenvalues.
    pub negative: usize,
}

impl Inertia {
    /// The inertia `(positive, zero, negative)`.
    pub fn new(positive: usize, zero: usize, negative: usize) -> Self {
        Inertia {
            positive,
            zero,
            negative,
        }
    }

    /// The size of the matrix, `positive + zero + negative`.
    pub fn n(&self) -> usize {
        self.positive + self.zero + self.negative
    }

    /// The rank, `positive + negative`.
    pub fn rank(&self) -> usize {
        self.positive + self.negative
    }

    /// The inertia of a direct sum.
    pub(crate) fn plus(self, o: Inertia) -> Inertia {
        Inertia::new(
            self.positive + o.positive,
            self.zero + o.zero,
            self.negative + o.negative,
        )
    }

    /// The inertia of the 1×1 matrix `[x]`.
    pub(crate) fn of_sign(s: Ordering) -> Inertia {
        match s {
            Ordering::Greater => Inertia::new(1, 0, 0),
            Ordering::Equal => Inertia::new(0, 1, 0),
            Ordering::Less => Inertia::new(0, 0, 1),
        }
    }
}

/// A diagonal block of `D` in `L D Lᵀ`.
#[derive(Debug, Clone, PartialEq)]
pub enum Pivot<Q> {
    /// The 1×1 block `[d]`.
    One(Q),
    /// The 2×2 block `[[a, b], [b, c]]`, given as `Two(a, b, c)`.
    Two(Q, Q, Q),
}

impl<Q: Scalar> Pivot<Q> {
    /// The number of rows of the block (1 or 2).
    pub fn size(&self) -> usize {
        match self {
            Pivot::One(_) => 1,
            Pivot::Two(..) => 2,
        }
    }

    /// The inertia of the block, exactly from signs: `[d]` by the sign of `d`; for
    /// `[[a, b], [b, c]]` with `δ = ac − b²`: `δ < 0` gives `(1, 0, 1)`, `δ > 0` two
    /// eigenvalues of the sign of `a`, `δ = 0` one zero and one of the sign of the trace
    /// `a + c` (both zero when `a = b = c = 0`). Constant number of operations.
    pub fn inertia(&self) -> Inertia {
        match self {
            Pivot::One(d) => Inertia::of_sign(d.sign()),
            Pivot::Two(a, b, c) => {
                let det = a.mul(c).sub(&b.mul(b));
                match det.sign() {
                    Ordering::Less => Inertia::new(1, 0, 1),
                    Ordering::Greater => {
                        if a.sign() == Ordering::Greater {
                            Inertia::new(2, 0, 0)
                        } else {
                            Inertia::new(0, 0, 2)
                        }
                    }
                    Ordering::Equal => {
                        Inertia::of_sign(a.add(c).sign()).plus(Inertia::new(0, 1, 0))
                    }
                }
            }
        }
    }
}

/// A factorization `P M Pᵀ = L D Lᵀ` that certifies the inertia of `M` (Sylvester's law
/// of inertia): `L` is unit lower triangular, `D` block diagonal with 1×1 and 2×2 blocks.
///
/// All row and column indices of `L` and of the blocks are in the permuted order.
#[derive(Debug, Clone, PartialEq)]
pub struct InertiaCertificate<Q> {
    /// Row `k` of `P M Pᵀ` is row `permutation[k]` of `M`.
    pub permutation: Vec<usize>,
    /// Column `k` of `L` below the unit diagonal: the nonzeros `(i, L_ik)`, `i > k`, sorted
    /// by `i`. Inside a 2×2 block starting at `k`, `L_{k+1,k} = 0` (not stored).
    pub l: Vec<Vec<(usize, Q)>>,
    /// The diagonal blocks of `D` as `(first row, pivot)`, in order, tiling `0..n`.
    pub blocks: Vec<(usize, Pivot<Q>)>,
    /// The inertia of `D`, hence of `M`.
    pub inertia: Inertia,
}

/// The next pivot key of an active row: `(degree, diagonal is zero, index)`, smallest
/// first. The degree counts the off-diagonal nonzeros of the row in the active Schur
/// complement; at equal degree a nonzero diagonal (a 1×1 pivot) is preferred.
fn pivot_key<Q>(rows: &[BTreeMap<usize, Q>], i: usize) -> (usize, bool, usize) {
    let diag = rows[i].contains_key(&i);
    (rows[i].len() - usize::from(diag), !diag, i)
}

/// `S_ij −= δ` and `S_ji −= δ` in the active Schur complement, removing an exact zero.
fn subtract<Q: Scalar>(rows: &mut [BTreeMap<usize, Q>], i: usize, j: usize, delta: &Q) {
    let mirrored = match rows[i].entry(j) {
        Entry::Vacant(e) => {
            let v = delta.neg();
            if i == j {
                e.insert(v);
                return;
            }
            Some(e.insert(v).clone())
        }
        Entry::Occupied(mut e) => {
            e.get_mut().sub_assign(delta);
            if e.get().is_zero() {
                e.remove();
                None
            } else if i == j {
                return;
            } else {
                Some(e.get().clone())
            }
        }
    };
    if i != j {
        match mirrored {
            Some(v) => {
                rows[j].insert(i, v);
            }
            None => {
                rows[j].remove(&i);
            }
        }
    }
}

/// The exact factorization `P M Pᵀ = L D Lᵀ` of a symmetric matrix, certifying its
/// inertia.
///
/// Right-looking symmetric elimination on the sparse active Schur complement (one
/// ordered map per row, both triangles, exact zeros from cancellation removed). The next
/// pivot is a row of minimum degree in the current Schur complement (lazy binary heap;
/// at equal degree a nonzero diagonal first, then the smallest index — deterministic).
/// A row with nonzero diagonal `d` is a 1×1 pivot; a row with zero diagonal and no other
/// nonzero is a zero 1×1 pivot with an empty column of `L`; a row `k` with zero diagonal
/// and a neighbour is a 2×2 pivot with its neighbour `j` of smallest degree (smallest
/// index among those), whose determinant `−M_kj²` is nonzero. Exact arithmetic needs no
/// numerical pivoting.
///
/// Cost: `O(Σ_k f_k²)` field operations and `O(Σ_k f_k² log n)` for the structure, where
/// `f_k` is the degree of pivot `k` at its elimination (the fill); for a dense matrix
/// `O(n³)`. On exact backends the operations are on rationals whose size grows with the
/// elimination: entries of the Schur complement are ratios of minors of `M`, so on
/// planar patterns the last pivots have about `c · n` bits (measured: `c ≈ 6.7` for
/// weights `p/d`, `p, d ≤ 9`) and the rational `gcd`s dominate the running time.
///
/// ```
/// use polardual::linalg::inertia::{inertia_certificate, Inertia, SymmetricMatrix};
/// use polardual::{Rational, Scalar};
/// let q = Rational::from_i64;
/// // [[1, 2], [2, 1]] has eigenvalues 3 and −1.
/// let m = SymmetricMatrix::from_dense(&[vec![q(1), q(2)], vec![q(2), q(1)]]).unwrap();
/// let c = inertia_certificate(&m);
/// assert_eq!(c.inertia, Inertia::new(1, 0, 1));
/// assert_eq!(c.verify(&m), Ok(()));
/// ```
pub fn inertia_certificate<Q: ExactScalar>(m: &SymmetricMatrix<Q>) -> InertiaCertificate<Q> {
    factor(m)
}

/// The elimination of [`inertia_certificate`] over any [`Scalar`]. Over `f64` it is an
/// unpivoted sparse `L D Lᵀ` in minimum-degree order, backward stable for positive
/// definite matrices; its inertia is only meaningful over an exact field.
pub(crate) fn factor<Q: Scalar>(m: &SymmetricMatrix<Q>) -> InertiaCertificate<Q> {
    let n = m.n();
    let mut rows: Vec<BTreeMap<usize, Q>> =
        m.rows.iter().map(|r| r.iter().cloned().collect()).collect();
    let mut active = vec![true; n];
    let mut heap: BinaryHeap<Reverse<(usize, bool, usize)>> =
        (0..n).map(|i| Reverse(pivot_key(&rows, i))).collect();
    let mut order: Vec<usize> = Vec::with_capacity(n);
    // Columns of L with original row indices, aligned with `order`.
    let mut cols: Vec<Vec<(usize, Q)>> = Vec::with_capacity(n);
    let mut pivots: Vec<(usize, Pivot<Q>)> = Vec::new();
    let mut inertia = Inertia::default();

    while let Some(Reverse(key)) = heap.pop() {
        let k = key.2;
        if !active[k] || pivot_key(&rows, k) != key {
            continue; // stale heap entry
        }
        active[k] = false;
        let mut row_k = std::mem::take(&mut rows[k]);
        let d = row_k.remove(&k);
        for j in row_k.keys() {
            rows[*j].remove(&k);
        }
        let touched: Vec<usize>;
        if let Some(d) = d {
            // 1×1 pivot: L_ik = a_ik / d, S_ij −= L_ik a_kj.
            let nb: Vec<(usize, Q)> = row_k.into_iter().collect();
            let l: Vec<(usize, Q)> = nb.iter().map(|(i, a)| (*i, a.div(&d))).collect();
            for (x, (i, li)) in l.iter().enumerate() {
                for (j, akj) in &nb[x..] {
                    let delta = li.mul(akj);
                    subtract(&mut rows, *i, *j, &delta);
                }
            }
            touched = nb.iter().map(|(i, _)| *i).collect();
            inertia = inertia.plus(Inertia::of_sign(d.sign()));
            pivots.push((order.len(), Pivot::One(d)));
            order.push(k);
            cols.push(l);
        } else if row_k.is_empty() {
            // Zero row in the Schur complement: a zero eigenvalue.
            inertia = inertia.plus(Inertia::new(0, 1, 0));
            pivots.push((order.len(), Pivot::One(Q::zero())));
            order.push(k);
            cols.push(Vec::new());
            touched = Vec::new();
        } else {
            // 2×2 pivot with the neighbour j of smallest degree: E = [[0, b], [b, c]].
            let j = *row_k
                .keys()
                .min_by_key(|&&j| (pivot_key(&rows, j).0, j))
                .expect("row_k is not empty");
            active[j] = false;
            let b = row_k.remove(&j).expect("j is a neighbour of k");
            let mut row_j = std::mem::take(&mut rows[j]);
            let c = row_j.remove(&j).unwrap_or_else(Q::zero);
            for i in row_j.keys() {
                rows[*i].remove(&j);
            }
            // Merge the neighbourhoods: (i, a_ik, a_ij).
            let mut nb: BTreeMap<usize, (Option<Q>, Option<Q>)> = BTreeMap::new();
            for (i, a) in row_k {
                nb.entry(i).or_default().0 = Some(a);
            }
            for (i, a) in row_j {
                nb.entry(i).or_default().1 = Some(a);
            }
            let nb: Vec<(usize, Option<Q>, Option<Q>)> =
                nb.into_iter().map(|(i, (x, y))| (i, x, y)).collect();
            // [L_ik, L_ij] = [a_ik, a_ij] E⁻¹: L_ij = a_ik / b, L_ik = (a_ij − c L_ij) / b.
            let l: Vec<(usize, Option<Q>, Option<Q>)> = nb
                .iter()
                .map(|(i, x, y)| {
                    let lj = x.as_ref().map(|x| x.div(&b));
                    let num = match (y, &lj) {
                        (Some(y), Some(lj)) if !c.is_zero() => Some(y.sub(&c.mul(lj))),
                        (Some(y), _) => Some(y.clone()),
                        (None, Some(lj)) if !c.is_zero() => Some(c.mul(lj).neg()),
                        (None, _) => None,
                    };
                    let lk = num.filter(|v| !v.is_zero()).map(|v| v.div(&b));
                    (*i, lk, lj)
                })
                .collect();
            // S_il −= L_ik a_lk + L_ij a_lj.
            for (x, (i, lk, lj)) in l.iter().enumerate() {
                for (l_, ak, aj) in &nb[x..] {
                    let mut delta: Option<Q> = None;
                    for (f, a) in [(lk, ak), (lj, aj)] {
                        if let (Some(f), Some(a)) = (f, a) {
                            let p = f.mul(a);
                            delta = Some(match delta {
                                Some(s) => s.add(&p),
                                None => p,
                            });
                        }
                    }
                    if let Some(delta) = delta.filter(|v| !v.is_zero()) {
                        subtract(&mut rows, *i, *l_, &delta);
                    }
                }
            }
            touched = nb.iter().map(|(i, _, _)| *i).collect();
            let (col_k, col_j): (Vec<_>, Vec<_>) = l
                .into_iter()
                .map(|(i, lk, lj)| (lk.map(|v| (i, v)), lj.map(|v| (i, v))))
                .unzip();
            inertia = inertia.plus(Inertia::new(1, 0, 1));
            pivots.push((order.len(), Pivot::Two(Q::zero(), b, c)));
            order.push(k);
            order.push(j);
            cols.push(col_k.into_iter().flatten().collect());
            cols.push(col_j.into_iter().flatten().collect());
        }
        for i in touched {
            heap.push(Reverse(pivot_key(&rows, i)));
        }
    }

    let mut pos = vec![0; n];
    for (p, &i) in order.iter().enumerate() {
        pos[i] = p;
    }
    let l = cols
        .into_iter()
        .map(|c| {
            let mut c: Vec<(usize, Q)> = c.into_iter().map(|(i, v)| (pos[i], v)).collect();
            c.sort_unstable_by_key(|&(i, _)| i);
            c
        })
        .collect();
    InertiaCertificate {
        permutation: order,
        l,
        blocks: pivots,
        inertia,
    }
}

/// The default limit of [`ldl_operation_count`] as used by `cdv::InertiaLimits`
/// (`max_ldl_operations`): 4·10⁶ multiply-adds. Measured on Colin de Verdière matrices of
/// cubes: the 9-cube needs 1.8·10⁶ (8.5 s), the 10-cube 1.4·10⁷ (more than 100 s; refused).
/// A dense `n × n` matrix needs about `n³/6`. Every case of the built-in corpus needs
/// fewer than 10³.
pub const MAX_LDL_OPERATIONS: u64 = 4_000_000;

/// The number of multiply-adds `Σ_k f_k (f_k + 1) / 2` of a symbolic `L D Lᵀ` of the
/// pattern of `m` (`f_k` the degree of pivot `k` in the filled graph when it is
/// eliminated) in minimum-degree order (ties to the smallest index, 1×1 pivots, no
/// cancellation) — the estimate of the work of [`inertia_certificate`], which uses the
/// same ordering rule on the exact values. `Some(count)` if it is at most `cap`, else
/// `None` as soon as the partial count passes `cap`; no arithmetic on the entries, and
/// the cost of the pass is `O(cap · log n)` set operations at most.
///
/// ```
/// use polardual::linalg::inertia::{ldl_operation_count, SymmetricMatrix};
/// use polardual::{Rational, Scalar};
/// let q = Rational::from_i64;
/// // a dense 3×3 matrix: pivot degrees 2, 1, 0, so 3 + 1 + 0 = 4 multiply-adds
/// let rows = [[2, 1, 1], [1, 2, 1], [1, 1, 2]].map(|r| r.map(q).to_vec());
/// let m = SymmetricMatrix::from_dense(&rows).unwrap();
/// assert_eq!(ldl_operation_count(&m, 4), Some(4));
/// assert_eq!(ldl_operation_count(&m, 3), None);
/// ```
pub fn ldl_operation_count<Q: Scalar>(m: &SymmetricMatrix<Q>, cap: u64) -> Option<u64> {
    let n = m.n();
    let mut adj: Vec<BTreeSet<usize>> = (0..n)
        .map(|i| {
            m.row(i)
                .iter()
                .map(|(j, _)| *j)
                .filter(|&j| j != i)
                .collect()
        })
        .collect();
    let mut heap: BinaryHeap<Reverse<(usize, usize)>> =
        (0..n).map(|i| Reverse((adj[i].len(), i))).collect();
    let mut done = vec![false; n];
    let mut total: u64 = 0;
    while let Some(Reverse((deg, k))) = heap.pop() {
        if done[k] || adj[k].len() != deg {
            continue;
        }
        done[k] = true;
        let f = deg as u64;
        total = total.checked_add(f * (f + 1) / 2).filter(|&t| t <= cap)?;
        let nb: Vec<usize> = std::mem::take(&mut adj[k]).into_iter().collect();
        for &i in &nb {
            adj[i].remove(&k);
        }
        for (x, &i) in nb.iter().enumerate() {
            for &j in &nb[x + 1..] {
                adj[i].insert(j);
                adj[j].insert(i);
            }
        }
        for &i in &nb {
            heap.push(Reverse((adj[i].len(), i)));
        }
    }
    Some(total)
}

/// The inertia of a symmetric matrix, exactly: [`inertia_certificate`] without the
/// certificate. Same cost.
pub fn inertia<Q: ExactScalar>(m: &SymmetricMatrix<Q>) -> Inertia {
    inertia_certificate(m).inertia
}

/// `acc[i][j] += v` for the lower triangle (`j ≤ i`).
fn accumulate<Q: Scalar>(acc: &mut [BTreeMap<usize, Q>], i: usize, j: usize, v: Q) {
    match acc[i].entry(j) {
        Entry::Vacant(e) => {
            e.insert(v);
        }
        Entry::Occupied(mut e) => e.get_mut().add_assign(&v),
    }
}

impl<Q: Scalar> InertiaCertificate<Q> {
    /// Checks the certificate against `m`: `permutation` is a permutation of `0..n`;
    /// every column of `L` is sorted, strictly below the diagonal and free of stored
    /// zeros; the blocks tile `0..n` in order, with `L_{k+1,k} = 0` inside a 2×2 block;
    /// `inertia` is the sum of the block inertias ([`Pivot::inertia`]); and
    /// `P M Pᵀ = L D Lᵀ` holds exactly (lower triangles compared entry by entry — both
    /// sides are symmetric by construction). The error message says what failed, and
    /// where.
    ///
    /// Cost: `O(Σ_b c_b²)` field operations for blocks `b` whose columns of `L` have
    /// `c_b` nonzeros in all — the same as the factorization — plus `O(nnz(M) log n)`.
    pub fn verify(&self, m: &SymmetricMatrix<Q>) -> Result<(), String> {
        let n = m.n();
        if self.permutation.len() != n {
            return Err(format!(
                "the permutation has {} entries, the matrix {n} rows",
                self.permutation.len()
            ));
        }
        let mut pos = vec![usize::MAX; n];
        for (k, &i) in self.permutation.iter().enumerate() {
            if i >= n {
                return Err(format!("permutation[{k}] = {i} is out of range 0..{n}"));
            }
            if pos[i] != usize::MAX {
                return Err(format!(
                    "permutation[{k}] = {i} repeats permutation[{}]",
                    pos[i]
                ));
            }
            pos[i] = k;
        }
        if self.l.len() != n {
            return Err(format!("L has {} columns, the matrix {n}", self.l.len()));
        }
        for (k, col) in self.l.iter().enumerate() {
            let mut last = k;
            for (i, v) in col {
                if *i <= last || *i >= n {
                    return Err(format!(
                        "column {k} of L: row {i} is not strictly increasing in {}..{n}",
                        k + 1
                    ));
                }
                if v.is_zero() {
                    return Err(format!("column {k} of L stores a zero at row {i}"));
                }
                last = *i;
            }
        }
        let mut next = 0;
        let mut inertia = Inertia::default();
        for (b, (start, p)) in self.blocks.iter().enumerate() {
            if *start != next {
                return Err(format!(
                    "block {b} starts at row {start}, expected {next}: the blocks must tile 0..{n} in order"
                ));
            }
            next += p.size();
            if next > n {
                return Err(format!("block {b} at row {start} runs past row {n}"));
            }
            if p.size() == 2 && self.l[*start].first().is_some_and(|(i, _)| *i == start + 1) {
                return Err(format!(
                    "L[{}][{start}] is nonzero inside the 2×2 block {b}",
                    start + 1
                ));
            }
            inertia = inertia.plus(p.inertia());
        }
        if next != n {
            return Err(format!("the blocks cover rows 0..{next}, not 0..{n}"));
        }
        if inertia != self.inertia {
            return Err(format!(
                "claimed inertia {:?} differs from the inertia {:?} of the blocks",
                self.inertia, inertia
            ));
        }
        // L D Lᵀ, lower triangle, block by block as sums of outer products.
        let mut acc: Vec<BTreeMap<usize, Q>> = vec![BTreeMap::new(); n];
        let with_unit = |k: usize| {
            std::iter::once((k, Q::one())).chain(self.l[k].iter().map(|(i, v)| (*i, v.clone())))
        };
        for (start, p) in &self.blocks {
            let k = *start;
            match p {
                Pivot::One(d) => {
                    if d.is_zero() {
                        continue;
                    }
                    let col: Vec<(usize, Q)> = with_unit(k).collect();
                    let dc: Vec<Q> = col.iter().map(|(_, v)| v.mul(d)).collect();
                    for (x, (i, _)) in col.iter().enumerate() {
                        for (j, v) in &col[..=x] {
                            accumulate(&mut acc, *i, *j, dc[x].mul(v));
                        }
                    }
                }
                Pivot::Two(a, b, c) => {
                    // rows with (u_i, w_i) = (L_ik, L_i,k+1), and D applied to them.
                    let mut uw: BTreeMap<usize, (Q, Q)> = BTreeMap::new();
                    for (i, v) in with_unit(k) {
                        uw.entry(i).or_insert_with(|| (Q::zero(), Q::zero())).0 = v;
                    }
                    for (i, v) in with_unit(k + 1) {
                        uw.entry(i).or_insert_with(|| (Q::zero(), Q::zero())).1 = v;
                    }
                    let uw: Vec<(usize, Q, Q)> =
                        uw.into_iter().map(|(i, (u, w))| (i, u, w)).collect();
                    let dy: Vec<(Q, Q)> = uw
                        .iter()
                        .map(|(_, u, w)| (a.mul(u).add(&b.mul(w)), b.mul(u).add(&c.mul(w))))
                        .collect();
                    for (i, ui, wi) in &uw {
                        for ((j, _, _), (p, q)) in uw.iter().zip(&dy) {
                            if j > i {
                                break;
                            }
                            let mut t = ui.mul(p);
                            t.add_mul_assign(wi, q);
                            accumulate(&mut acc, *i, *j, t);
                        }
                    }
                }
            }
        }
        for (r, row) in acc.iter().enumerate() {
            let orig = self.permutation[r];
            let mut want: BTreeMap<usize, &Q> = BTreeMap::new();
            for (c, v) in m.row(orig) {
                if pos[*c] <= r {
                    want.insert(pos[*c], v);
                }
            }
            let zero = Q::zero();
            let keys: std::collections::BTreeSet<usize> =
                row.keys().chain(want.keys()).copied().collect();
            for c in keys {
                let got = row.get(&c).unwrap_or(&zero);
                let exp = want.get(&c).copied().unwrap_or(&zero);
                if got != exp {
                    return Err(format!(
                        "(L D Lᵀ)[{r}][{c}] = {} but (P M Pᵀ)[{r}][{c}] = M[{orig}][{}] = {}",
                        got.to_exact_string(),
                        self.permutation[c],
                        exp.to_exact_string()
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The characteristic polynomial `det(λI − M)` of a square matrix, as its `n + 1`
/// coefficients from degree 0 to degree `n` (the last is 1), by Berkowitz's
/// division-free algorithm: ring operations only, so it is exact over any exact
/// backend and needs no pivoting. An exact oracle for small `n`.
///
/// Cost: `O(n⁴)` ring operations (a dense matrix–vector product per coefficient).
///
/// # Panics
/// If the matrix is not square.
pub fn characteristic_polynomial<Q: Scalar>(m: &[Vec<Q>]) -> Vec<Q> {
    let n = m.len();
    assert!(
        m.iter().all(|r| r.len() == n),
        "characteristic_polynomial: matrix is not square"
    );
    // p: coefficients of the characteristic polynomial of the leading r×r block, from
    // the highest degree down.
    let mut p = vec![Q::one()];
    for r in 0..n {
        // Toeplitz column: 1, −a_rr, −R C, −R A C, …, −R A^{r−1} C, with R = m[r][..r],
        // C = m[..r][r] and A the leading r×r block.
        let mut t = Vec::with_capacity(r + 2);
        t.push(Q::one());
        t.push(m[r][r].neg());
        let mut v: Vec<Q> = (0..r).map(|i| m[i][r].clone()).collect();
        for step in 0..r {
            let mut s = Q::zero();
            for (x, y) in m[r][..r].iter().zip(&v) {
                s.add_mul_assign(x, y);
            }
            t.push(s.neg());
            if step + 1 < r {
                v = (0..r)
                    .map(|i| {
                        let mut s = Q::zero();
                        for (x, y) in m[i][..r].iter().zip(&v) {
                            s.add_mul_assign(x, y);
                        }
                        s
                    })
                    .collect();
            }
        }
        let q: Vec<Q> = (0..r + 2)
            .map(|i| {
                let mut s = Q::zero();
                for j in 0..=i.min(r) {
                    s.add_mul_assign(&t[i - j], &p[j]);
                }
                s
            })
            .collect();
        p = q;
    }
    p.reverse();
    p
}

/// The inertia of a symmetric matrix from its characteristic polynomial (coefficients
/// from degree 0 up, as [`characteristic_polynomial`] returns them), by Descartes' rule
/// of signs, which is exact for a polynomial with only real roots: `zero` is the
/// multiplicity of the root 0 (the number of leading zero coefficients), `positive` the
/// number of sign changes of the coefficients of `p(λ)`, `negative` that of `p(−λ)`.
///
/// The result is meaningful only for real-rooted polynomials (as characteristic
/// polynomials of real symmetric matrices are); the zero polynomial and the empty slice
/// give zero counts of roots besides `zero = len − 1` (resp. 0). Cost: `O(n)` signs.
pub fn descartes_inertia<Q: Scalar>(charpoly: &[Q]) -> Inertia {
    let deg = charpoly.len().saturating_sub(1);
    let zero = charpoly
        .iter()
        .position(|c| !c.is_zero())
        .unwrap_or(deg)
        .min(deg);
    let changes = |alternate: bool| {
        let mut last = Ordering::Equal;
        let mut count = 0;
        for (i, c) in charpoly.iter().enumerate() {
            let mut s = c.sign();
            if alternate && i % 2 == 1 {
                s = s.reverse();
            }
            if s != Ordering::Equal {
                if last != Ordering::Equal && s != last {
                    count += 1;
                }
                last = s;
            }
        }
        count
    };
    Inertia::new(changes(false), zero, changes(true))
}
