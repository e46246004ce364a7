//! Certified inertia of large sparse symmetric matrices with a known kernel and
//! non-negative off-diagonal entries — Colin de Verdière matrices — without the exact
//! elimination of the whole matrix.
//!
//! The exact `L D Lᵀ` of [`crate::linalg::inertia`] is a certificate anyone can
//! re-multiply, but its entries are ratios of minors: on the planar graphs of 3-polytopes
//! they reach `c · n` bits and its cost grows like `n^3` (BENCHMARKS.md). This module
//! certifies the same inertia with exact arithmetic on numbers of bounded size, guided by
//! floating point. Let `M` be symmetric `n × n`, `V` an `n × d` matrix with `M V = 0`.
//! The certificate partitions the rows into three sets:
//!
//! 1. **`S₀`, `d` kernel rows** with `det V[S₀] ≠ 0`. Every `z` is uniquely `V a + y`
//!    with `y` zero on `S₀`, and `zᵀ M z = yᵀ M y`, so
//!    `inertia(M) = inertia(M[R, R]) + (0, d, 0)`, `R` the other rows.
//! 2. **`T`, the interior**, where `K = −M[T, T]` has non-positive off-diagonal entries
//!    (a Z-matrix), and a vector `x > 0` with `K x > 0` entrywise. Then `K` is a
//!    non-singular M-matrix: positive definite (scaled by `diag(x)` it is strictly
//!    diagonally dominant) with `K⁻¹ ≥ 0` entrywise, so `|K⁻¹ r| ≤ ‖r‖∞ x / ν` for every
//!    `r`, `ν = min (K x)`. `M[T, T]` contributes `|T|` negative eigenvalues.
//! 3. **`S`, the separator**, the rest. Haynsworth: `inertia(M[R, R]) =
//!    inertia(M[T, T]) + inertia(C)` with the Schur complement
//!    `C = M[S, S] + M[S, T] K⁻¹ M[T, S]`. With an approximate solve `Y ≈ K⁻¹ M[T, S]`
//!    (dyadic) and its exact residual `E = K Y − M[T, S]`,
//!    `C = M[S, S] + M[S, T] Y − M[S, T] K⁻¹ E`, and the last term has entries at most
//!    `g_a h_b / ν` (`g = |M[S, T]| x`, `h_b = ‖E_b‖∞`), so spectral norm at most
//!    `τ₁ ≥ ‖g‖ ‖h‖ / ν`. Rounding `C_a = M[S, S] + M[S, T] Y` to a dyadic `C_r` costs
//!    `τ₂ ≥ ‖C_a − C_r‖_F`. By Weyl's inequality, with `τ = τ₁ + τ₂`, every eigenvalue of
//!    `C_r` above `τ` belongs to a positive eigenvalue of `C`, every one below `−τ` to a
//!    negative one; the exact inertias of the small matrices `C_r ∓ τ I` count them, and
//!    if the counts add up to `|S|` they are the inertia of `C`.
//!
//! The floating-point part only proposes `S₀`, `S`, `x` and `Y`; every inequality above
//! is decided exactly. The separator is grown until `K` is numerically positive definite
//! (in 3D a few vertices do not suffice: a point has zero capacity on a surface, so `S`
//! is a spread-out sample, found by farthest-point sampling in the graph of `M`).
//! `proofs/notes/cdv-inertia.md` has the argument in full.

use crate::linalg::det;
use crate::linalg::inertia::{inertia, Inertia, SymmetricMatrix};
use crate::scalar::{ExactInt, ExactScalar, Scalar};
use std::cmp::Ordering;
use std::collections::VecDeque;
use thiserror::Error;

/// The largest separator [`schur_certificate`] tries: the Schur complement is dense and
/// its exact inertia costs `O(|S|³)` operations on numbers of up to `30·|S|` bits.
pub const MAX_SEPARATOR: usize = 300;

/// The largest separator [`schur_certificate`] starts with (it starts at `⌊√n⌋` rows up
/// to this many, and grows by half while `−M[T, T]` is not positive definite in `f64`).
/// A spread-out sample of about 35–40 rows makes `−M[T, T]` positive definite on the hulls
/// of 10 000 and 100 000 sphere points (measured), and every row of the separator costs
/// one solve and one exact residual over all of `M`, so the start stays small; before,
/// the start was `⌊√n⌋` up to [`MAX_SEPARATOR`], whose dense elimination alone was over
/// the default work limit at 100 000 vertices.
pub const SEPARATOR_START: usize = 32;

/// Why [`schur_certificate`] gave up (the exact [`crate::linalg::inertia`] still applies).
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum SchurError {
    /// The input does not have the structure the certificate needs.
    #[error("no Schur certificate: {0}")]
    NotApplicable(String),
    /// Floating point could not propose a certificate that holds exactly.
    #[error("no Schur certificate found: {0}")]
    NotFound(String),
    /// The exact inertia of the dense Schur complement would take the certificate past its
    /// work limit ([`schur_certificate_within`]): its two fraction-free eliminations
    /// (of `C_r ∓ shift·I`) are estimated by [`dense_bareiss_work`] and charged, with those
    /// of earlier tries, before either starts.
    #[error("the exact inertia of the {separator}×{separator} Schur complement (entries of up to {bits} bits) needs about {work} word operations (two eliminations, estimated before they start), which would take the Schur certificate past its limit of {limit}")]
    TooCostly {
        /// The size of the separator.
        separator: usize,
        /// The largest bit length of the integer entries to eliminate.
        bits: u64,
        /// The estimate of [`dense_bareiss_work`].
        work: u64,
        /// The limit.
        limit: u64,
    },
}

/// The default work limit of [`schur_certificate_within`] (and of
/// `cdv::InertiaLimits::max_schur_work`), in the word operations of
/// [`dense_bareiss_work`]: 2·10¹⁰, about 15 s of exact eliminations on one core
/// (measured: the 9-cube's separator of 179 rows with 30-bit entries, 3.5·10⁹ per
/// elimination, takes 2.3 s each; the 10-cube's 254 rows, 2.0·10¹⁰ each, 13 s each, so
/// the 10-cube's pair, 4.0·10¹⁰, is refused before it starts).
pub const MAX_SCHUR_WORK: u64 = 20_000_000_000;

/// An upper estimate, in 64-bit word operations (schoolbook products and exact
/// divisions), of the fraction-free elimination of a dense symmetric `s × s` integer
/// matrix with entries of at most `bits` bits (as in the exact inertia of the Schur
/// complement): step `k` updates `(s − k)(s − k + 1) / 2` entries by two products and an
/// exact division of numbers of at most `w_k` words, each `≈ w_k²` word operations, where
/// `w_k = ⌈k (bits + ⌈log₂ s⌉) / 64⌉ + 1` from Hadamard's bound on the `k`-th leading
/// minor. Saturates at `u64::MAX`.
///
/// ```
/// use polardual::linalg::schur::dense_bareiss_work;
/// // a 1×1 matrix needs no update; 2×2 with 1-bit entries: one step, 1 entry, 3·2² = 12
/// assert_eq!(dense_bareiss_work(1, 1), 0);
/// assert_eq!(dense_bareiss_work(2, 1), 12);
/// ```
pub fn dense_bareiss_work(s: usize, bits: u64) -> u64 {
    let log = u64::from(usize::BITS - s.leading_zeros());
    let per = u128::from(bits) + u128::from(log);
    let mut total: u128 = 0;
    for k in 1..s as u128 {
        let m = s as u128 - k;
        let w = (k * per).div_ceil(64) + 1;
        total = total.saturating_add(3 * (m * (m + 1) / 2) * w * w);
        if total > u128::from(u64::MAX) {
            return u64::MAX;
        }
    }
    total as u64
}

/// Why one try of [`schur_certificate_within`] failed: a reason to try a larger separator,
/// or the work limit (a larger separator would cost more).
enum Fail {
    Why(String),
    Budget(SchurError),
}

impl From<String> for Fail {
    fn from(s: String) -> Self {
        Fail::Why(s)
    }
}

impl From<&str> for Fail {
    fn from(s: &str) -> Self {
        Fail::Why(s.to_string())
    }
}

/// A certificate of the inertia of `M` with `M V = 0` (module documentation). Indices are
/// rows of `M`; `interior` and `separator` are sorted.
#[derive(Debug, Clone, PartialEq)]
pub struct SchurCertificate {
    /// `S₀`: `d` rows with `det V[S₀] ≠ 0`.
    pub kernel_rows: Vec<usize>,
    /// `S`: the rows of the Schur complement.
    pub separator: Vec<usize>,
    /// `T`: the rows where `−M[T, T]` is certified an M-matrix.
    pub interior: Vec<usize>,
    /// `x > 0` on `interior` with `−M[T, T] x > 0` (dyadic, so exact as `f64`).
    pub x: Vec<f64>,
    /// `Y ≈ (−M[T, T])⁻¹ M[T, S]`, row-major `|T| × |S|` (dyadic).
    pub y: Vec<f64>,
    /// `C_r`, a symmetric dyadic rounding of `C_a = M[S, S] + M[S, T] Y`, row-major
    /// `|S| × |S|`.
    pub schur: Vec<f64>,
    /// `τ₁ ≥ ‖g‖ ‖h‖ / ν`, the bound on the solve error.
    pub tau_solve: f64,
    /// `τ₂ ≥ ‖C_a − C_r‖_F`, the bound on the rounding.
    pub tau_round: f64,
    /// The shift `≥ τ₁ + τ₂` (on the grid of `C_r`, so that `C_r ∓ shift·I` is exact).
    pub shift: f64,
    /// The inertia of `M`.
    pub inertia: Inertia,
}

/// A fill-reducing elimination order of the symmetric pattern `adj` (both triangles, the
/// diagonal ignored): nested dissection by breadth-first level sets. A part is split at
/// the middle level of a breadth-first search from a pseudo-peripheral vertex (edges join
/// only equal or adjacent levels, so the two sides are disconnected once that level is
/// removed); the sides are ordered first, the level last. Disconnected parts are split
/// into their components, and parts of at most 32 rows keep their index order. Only the
/// fill depends on it (the `f64` factorization guides the certificate and is never
/// trusted). Cost `O(nnz log n)` for planar patterns.
fn dissection_order(adj: &[Vec<(usize, f64)>]) -> Vec<usize> {
    const LEAF: usize = 32;
    let n = adj.len();
    // `part[i]` is the id of the part row `i` is in while it is being split
    let mut part = vec![usize::MAX; n];
    let mut level = vec![usize::MAX; n];
    let mut order = Vec::with_capacity(n);
    enum Job {
        Split(Vec<usize>),
        Emit(Vec<usize>),
    }
    let mut jobs = vec![Job::Split((0..n).collect())];
    let mut next_id = 0usize;
    // breadth-first levels from `s` inside part `id`; returns the rows reached in order
    let bfs = |s: usize, id: usize, part: &[usize], level: &mut [usize], out: &mut Vec<usize>| {
        out.clear();
        level[s] = 0;
        out.push(s);
        let mut h = 0;
        while h < out.len() {
            let u = out[h];
            h += 1;
            for &(w, _) in &adj[u] {
                if part[w] == id && level[w] == usize::MAX {
                    level[w] = level[u] + 1;
                    out.push(w);
                }
            }
        }
    };
    let mut reached = Vec::new();
    while let Some(job) = jobs.pop() {
        let rows = match job {
            Job::Emit(rows) => {
                order.extend(rows);
                continue;
            }
            Job::Split(rows) => rows,
        };
        if rows.len() <= LEAF {
            order.extend(rows);
            continue;
        }
        let id = next_id;
        next_id += 1;
        for &i in &rows {
            part[i] = id;
        }
        // a pseudo-peripheral start: the last row reached, twice
        let mut start = rows[0];
        for _ in 0..2 {
            bfs(start, id, &part, &mut level, &mut reached);
            for &i in &reached {
                level[i] = usize::MAX;
            }
            start = *reached.last().expect("the start is reached");
        }
        bfs(start, id, &part, &mut level, &mut reached);
        if reached.len() < rows.len() {
            // not connected: this component, then the rest
            let rest: Vec<usize> = rows
                .iter()
                .copied()
                .filter(|&i| level[i] == usize::MAX)
                .collect();
            let comp = reached.clone();
            for &i in &rows {
                level[i] = usize::MAX;
                part[i] = usize::MAX;
            }
            jobs.push(Job::Split(rest));
            jobs.push(Job::Split(comp));
            continue;
        }
        let depth = level[*reached.last().expect("not empty")];
        // the level at which half of the rows are reached
        let half = reached.len() / 2;
        let mid = level[reached[half]];
        let (mut a, mut b, mut sep) = (Vec::new(), Vec::new(), Vec::new());
        if depth < 2 {
            // no level separates (e.g. a clique): keep the part as it is
            order.extend(rows.iter().copied());
            for &i in &rows {
                level[i] = usize::MAX;
                part[i] = usize::MAX;
            }
            continue;
        }
        let mid = mid.clamp(1, depth - 1);
        for &i in &reached {
            match level[i].cmp(&mid) {
                Ordering::Less => a.push(i),
                Ordering::Equal => sep.push(i),
                Ordering::Greater => b.push(i),
            }
        }
        for &i in &rows {
            level[i] = usize::MAX;
            part[i] = usize::MAX;
        }
        a.sort_unstable();
        b.sort_unstable();
        sep.sort_unstable();
        jobs.push(Job::Emit(sep));
        jobs.push(Job::Split(b));
        jobs.push(Job::Split(a));
    }
    order
}

/// `P K Pᵀ = L D Lᵀ` in `f64` with 1×1 pivots, `L` by columns: `l[k]` holds `(i, L_ik)`,
/// `i > k`, in increasing `i` (indices in the permuted order).
struct FactorF64 {
    /// Row `k` of `P K Pᵀ` is row `permutation[k]` of `K`.
    permutation: Vec<usize>,
    l: Vec<Vec<(usize, f64)>>,
    d: Vec<f64>,
}

/// The up-looking sparse `L D Lᵀ` of the symmetric `K` (rows with both triangles) in the
/// [`dissection_order`]: the elimination tree gives the pattern of each row of `L`, which
/// is then solved for against the columns already computed. `None` as soon as a pivot is
/// not above `min_pivot` (then `K` is not positive definite in `f64`).
fn ldl_f64(k: &[Vec<(usize, f64)>], min_pivot: f64) -> Option<FactorF64> {
    let n = k.len();
    let permutation = dissection_order(k);
    let mut inv = vec![0; n];
    for (p, &i) in permutation.iter().enumerate() {
        inv[i] = p;
    }
    // the upper triangle of P K Pᵀ by rows of the lower one: for row p, the entries (q, v)
    // with q <= p
    let lower: Vec<Vec<(usize, f64)>> = permutation
        .iter()
        .enumerate()
        .map(|(p, &i)| {
            k[i].iter()
                .map(|&(j, v)| (inv[j], v))
                .filter(|&(q, _)| q <= p)
                .collect()
        })
        .collect();
    const NONE: usize = usize::MAX;
    let mut parent = vec![NONE; n];
    let mut flag = vec![NONE; n];
    let mut l: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
    let mut d = vec![0.0; n];
    let mut y = vec![0.0; n];
    let mut stack = Vec::new();
    let mut pattern = Vec::new();
    for p in 0..n {
        // the pattern of row p of L: the paths of the elimination tree from the entries of
        // row p up to p, in topological order
        pattern.clear();
        flag[p] = p;
        for &(q, v) in &lower[p] {
            y[q] += v;
            let mut i = q;
            stack.clear();
            while flag[i] != p {
                stack.push(i);
                flag[i] = p;
                if parent[i] == NONE {
                    parent[i] = p;
                }
                i = parent[i];
            }
            while let Some(i) = stack.pop() {
                pattern.push(i);
            }
        }
        // `pattern` lists each path top-down after the paths found before it; solving in
        // reverse order is a topological order (descendants first)
        let mut dp = y[p];
        y[p] = 0.0;
        for &i in pattern.iter().rev() {
            let yi = y[i];
            y[i] = 0.0;
            for &(r, lv) in &l[i] {
                y[r] -= lv * yi;
            }
            let lpi = yi / d[i];
            dp -= lpi * yi;
            l[i].push((p, lpi));
        }
        if dp.is_nan() || dp <= min_pivot {
            return None;
        }
        d[p] = dp;
    }
    Some(FactorF64 { permutation, l, d })
}

/// Solves `K z = b` with a [`FactorF64`].
fn solve_ldl(f: &FactorF64, b: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut c: Vec<f64> = f.permutation.iter().map(|&i| b[i]).collect();
    for k in 0..n {
        let ck = c[k];
        if ck != 0.0 {
            for &(i, l) in &f.l[k] {
                c[i] -= l * ck;
            }
        }
    }
    for k in 0..n {
        c[k] /= f.d[k];
    }
    for k in (0..n).rev() {
        let mut ck = c[k];
        for &(i, l) in &f.l[k] {
            ck -= l * c[i];
        }
        c[k] = ck;
    }
    let mut z = vec![0.0; n];
    for (k, &i) in f.permutation.iter().enumerate() {
        z[i] = c[k];
    }
    z
}

/// `d` rows of `V` with `det V[S₀] ≠ 0`, spread out: greedy pivoting on the largest
/// residual norm in `f64`, confirmed (or, if it fails, replaced) exactly.
fn kernel_rows<Q: ExactScalar>(v: &[Vec<Q>], d: usize) -> Result<Vec<usize>, SchurError> {
    let mut res: Vec<Vec<f64>> = v
        .iter()
        .map(|r| r.iter().map(Scalar::to_f64).collect())
        .collect();
    let mut chosen = Vec::with_capacity(d);
    for _ in 0..d {
        let (k, norm) = res
            .iter()
            .enumerate()
            .filter(|(i, _)| !chosen.contains(i))
            .map(|(i, r)| (i, r.iter().map(|x| x * x).sum::<f64>()))
            .fold((usize::MAX, -1.0), |a, b| if b.1 > a.1 { b } else { a });
        if k == usize::MAX || norm <= 0.0 {
            break;
        }
        chosen.push(k);
        let p = res[k].clone();
        for r in res.iter_mut() {
            let t = r.iter().zip(&p).map(|(a, b)| a * b).sum::<f64>() / norm;
            for (a, b) in r.iter_mut().zip(&p) {
                *a -= t * b;
            }
        }
    }
    let sub = |rows: &[usize]| -> Vec<Vec<Q>> { rows.iter().map(|&i| v[i].clone()).collect() };
    if chosen.len() == d && !det(&sub(&chosen)).is_zero() {
        chosen.sort_unstable();
        return Ok(chosen);
    }
    let vt: Vec<Vec<Q>> = (0..d)
        .map(|c| v.iter().map(|r| r[c].clone()).collect())
        .collect();
    let cols = crate::linalg::independent_columns(&vt);
    if cols.len() < d {
        return Err(SchurError::NotApplicable(format!(
            "the kernel basis has rank {} < {d}",
            cols.len()
        )));
    }
    Ok(cols)
}

/// The first `count` rows in farthest-point order (hops in the graph of `M`) from the
/// seeds, seeds excluded; ties to the smallest index; unreachable rows first. Cost
/// `O(count · (n + nnz))`.
fn farthest_order<Q: Scalar>(m: &SymmetricMatrix<Q>, seeds: &[usize], count: usize) -> Vec<usize> {
    let n = m.n();
    let mut dist = vec![usize::MAX; n];
    let mut queue = VecDeque::new();
    let relax = |dist: &mut Vec<usize>, queue: &mut VecDeque<usize>, s: usize| {
        dist[s] = 0;
        queue.push_back(s);
        while let Some(u) = queue.pop_front() {
            for &(w, _) in m.row(u) {
                if dist[u] + 1 < dist[w] {
                    dist[w] = dist[u] + 1;
                    queue.push_back(w);
                }
            }
        }
    };
    for &s in seeds {
        relax(&mut dist, &mut queue, s);
    }
    let mut order = Vec::with_capacity(n);
    let mut taken = vec![false; n];
    for &s in seeds {
        taken[s] = true;
    }
    while order.len() < count.min(n - seeds.len()) {
        let mut best = usize::MAX;
        for i in 0..n {
            if !taken[i] && (best == usize::MAX || dist[i] > dist[best]) {
                best = i;
            }
        }
        taken[best] = true;
        order.push(best);
        relax(&mut dist, &mut queue, best);
    }
    order
}

/// `v = m · 2^e` exactly, `m` odd (or `v = 0`, `m = 0`). `None` for NaN and infinities.
fn dyadic(v: f64) -> Option<(i64, i32)> {
    if !v.is_finite() {
        return None;
    }
    if v == 0.0 {
        return Some((0, 0));
    }
    let bits = v.to_bits();
    let neg = bits >> 63 == 1;
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let frac = (bits & ((1u64 << 52) - 1)) as i64;
    let (mut m, mut e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1i64 << 52), exp - 1075)
    };
    let tz = m.trailing_zeros() as i32;
    m >>= tz;
    e += tz;
    Some((if neg { -m } else { m }, e))
}

/// Powers of two as big integers, built on demand.
struct Pow2<I>(Vec<I>);

impl<I: ExactInt> Pow2<I> {
    fn new() -> Self {
        Pow2(vec![I::one()])
    }
    fn get(&mut self, k: usize) -> &I {
        let two = I::from_i64(2);
        while self.0.len() <= k {
            let next = self.0.last().expect("not empty").mul(&two);
            self.0.push(next);
        }
        &self.0[k]
    }
}

/// Dyadic values as integers over one power of two: `vals[k] = num[k] / 2^shift`.
struct Fixed<I> {
    num: Vec<I>,
    shift: usize,
}

fn fixed<I: ExactInt>(
    vals: impl IntoIterator<Item = f64>,
    pow2: &mut Pow2<I>,
) -> Result<Fixed<I>, String> {
    let parts: Vec<(i64, i32)> = vals
        .into_iter()
        .map(|v| dyadic(v).ok_or_else(|| format!("{v} is not finite")))
        .collect::<Result<_, _>>()?;
    let low = parts
        .iter()
        .filter(|p| p.0 != 0)
        .map(|p| p.1)
        .min()
        .unwrap_or(0)
        .min(0);
    let num = parts
        .iter()
        .map(|&(m, e)| I::from_i64(m).mul(pow2.get((e - low) as usize)))
        .collect();
    Ok(Fixed {
        num,
        shift: (-low) as usize,
    })
}

/// A row of `M` over a common denominator: `M_ij = num_j / den`, `den > 0`.
struct IntRow<I> {
    den: I,
    num: Vec<(usize, I)>,
}

fn int_rows<Q: ExactScalar>(m: &SymmetricMatrix<Q>, rows: &[usize]) -> Vec<IntRow<Q::Int>> {
    rows.iter()
        .map(|&i| {
            let mut den = Q::Int::one();
            for (_, v) in m.row(i) {
                let d = v.denom();
                let g = den.gcd(&d);
                den = den.mul(&d.div_exact(&g));
            }
            let num = m
                .row(i)
                .iter()
                .map(|(j, v)| (*j, v.numer().mul(&den.div_exact(&v.denom()))))
                .collect();
            IntRow { den, num }
        })
        .collect()
}

/// `a/b < c/d` for `b, d > 0`.
fn frac_lt<I: ExactInt>(a: &I, b: &I, c: &I, d: &I) -> bool {
    a.mul(d) < c.mul(b)
}

/// The exact quantities of the certificate that do not depend on the rounding of `C`.
struct Exact<Q> {
    /// `C_a = M[S, S] + M[S, T] Y`, row-major.
    schur: Vec<Q>,
    /// `‖g‖² ‖h‖² / ν²`.
    solve_sq: Q,
}

/// Index of each row in `rows` (or `usize::MAX`).
fn positions(n: usize, rows: &[usize]) -> Vec<usize> {
    let mut pos = vec![usize::MAX; n];
    for (k, &i) in rows.iter().enumerate() {
        pos[i] = k;
    }
    pos
}

/// Checks that `−M[T, T]` is a Z-matrix with `x > 0`, `−M[T, T] x > 0`, and computes `C_a`
/// and the solve bound, in integer arithmetic over the rows' common denominators.
fn exact_part<Q: ExactScalar>(
    m: &SymmetricMatrix<Q>,
    interior: &[usize],
    separator: &[usize],
    x: &[f64],
    y: &[f64],
) -> Result<Exact<Q>, String> {
    let n = m.n();
    let (nt, ns) = (interior.len(), separator.len());
    if x.len() != nt || y.len() != nt * ns {
        return Err(format!(
            "x has {} entries and Y {}, expected {nt} and {nt}×{ns}",
            x.len(),
            y.len()
        ));
    }
    let tpos = positions(n, interior);
    let spos = positions(n, separator);
    let rows = int_rows(m, interior);
    let mut pow2 = Pow2::<Q::Int>::new();
    // K = −M[T, T] is a Z-matrix, x > 0, K x > 0; ν = min K x.
    let xf = fixed(x.iter().copied(), &mut pow2)?;
    let mut nu: Option<(Q::Int, Q::Int)> = None;
    for (a, row) in rows.iter().enumerate() {
        let i = interior[a];
        if xf.num[a].sign().is_le() {
            return Err(format!("x at row {i} is not positive"));
        }
        let mut kx = Q::Int::zero();
        for (j, v) in &row.num {
            let t = tpos[*j];
            if t == usize::MAX {
                continue;
            }
            if *j != i && v.sign().is_lt() {
                return Err(format!("M[{i}][{j}] < 0 between two interior rows"));
            }
            kx.sub_mul_assign(v, &xf.num[t]);
        }
        if kx.sign().is_le() {
            return Err(format!("(−M[T, T] x) at row {i} is not positive"));
        }
        if nu
            .as_ref()
            .is_none_or(|(a, b)| frac_lt(&kx, &row.den, a, b))
        {
            nu = Some((kx, row.den.clone()));
        }
    }
    // h_b = ‖K Y_b − M[T, b]‖∞, one column at a time.
    let mut h_sq = Q::zero();
    for b in 0..ns {
        let yf = fixed((0..nt).map(|a| y[a * ns + b]), &mut pow2)?;
        let scale = pow2.get(yf.shift).clone();
        let mut best: Option<(Q::Int, Q::Int)> = None;
        for row in &rows {
            let mut r = Q::Int::zero();
            for (j, v) in &row.num {
                let t = tpos[*j];
                if t != usize::MAX {
                    r.sub_mul_assign(v, &yf.num[t]);
                } else if spos[*j] == b {
                    r.sub_mul_assign(v, &scale);
                }
            }
            let r = r.abs();
            if best
                .as_ref()
                .is_none_or(|(a, d)| frac_lt(a, d, &r, &row.den))
            {
                best = Some((r, row.den.clone()));
            }
        }
        if let Some((r, d)) = best {
            let hb = Q::from_ints(&r, &d.mul(&scale));
            h_sq.add_mul_assign(&hb, &hb);
        }
    }
    // g_a = Σ_t |M_at| x_t and C_a = M[S, S] + M[S, T] Y.
    let xq: Vec<Q> = x
        .iter()
        .map(|&v| Q::from_f64(v).expect("finite, checked"))
        .collect();
    let mut g_sq = Q::zero();
    let mut schur = vec![Q::zero(); ns * ns];
    for (a, &i) in separator.iter().enumerate() {
        let mut g = Q::zero();
        for (j, v) in m.row(i) {
            let t = tpos[*j];
            if t != usize::MAX {
                g.add_assign(&v.abs().mul(&xq[t]));
                for b in 0..ns {
                    let yv = y[t * ns + b];
                    if yv != 0.0 {
                        let yq = Q::from_f64(yv).expect("finite, checked");
                        schur[a * ns + b].add_assign(&v.mul(&yq));
                    }
                }
            } else if spos[*j] != usize::MAX {
                schur[a * ns + spos[*j]].add_assign(v);
            }
        }
        g_sq.add_mul_assign(&g, &g);
    }
    let solve_sq = match nu {
        Some((k, d)) => {
            let nu = Q::from_ints(&k, &d.mul(pow2.get(xf.shift)));
            g_sq.mul(&h_sq).div(&nu.mul(&nu))
        }
        None => Q::zero(),
    };
    Ok(Exact { schur, solve_sq })
}

/// A dyadic `t ≥ √a`, close to it (`a ≥ 0`); `None` if `√a` exceeds the `f64` range.
fn sqrt_up<Q: ExactScalar>(a: &Q) -> Option<f64> {
    if a.is_zero() {
        return Some(0.0);
    }
    let mut t = a.to_f64().sqrt() * (1.0 + 1e-12);
    if t.is_nan() || t <= 0.0 {
        t = f64::MIN_POSITIVE;
    }
    loop {
        let tq = Q::from_f64(t)?;
        if tq.mul(&tq) >= *a {
            return Some(t);
        }
        t *= 2.0;
    }
}

/// `‖A − B‖_F²` for row-major `A` exact and `B` dyadic.
fn frobenius_sq<Q: ExactScalar>(a: &[Q], b: &[f64]) -> Q {
    let mut s = Q::zero();
    for (u, &v) in a.iter().zip(b) {
        let e = u.sub(&Q::from_f64(v).expect("finite"));
        s.add_mul_assign(&e, &e);
    }
    s
}

/// The exact inertia of the symmetric integer matrix `a` (row-major, `s × s`) by
/// fraction-free (Bareiss) elimination with diagonal pivoting: the pivots are leading
/// principal minors `Δ_k` of a symmetric permutation, and `sign(Δ_k / Δ_{k−1})` are the
/// signs of `D` in `L D Lᵀ` (Jacobi). `None` if every remaining diagonal entry is zero
/// while the remaining block is not (a 2×2 pivot would be needed).
fn bareiss_inertia<I: ExactInt>(mut a: Vec<I>, s: usize) -> Option<Inertia> {
    let mut prev = I::one();
    let mut out = Inertia::default();
    for k in 0..s {
        let p = match (k..s).find(|&p| !a[p * s + p].is_zero()) {
            Some(p) => p,
            None => {
                let zero_block = (k..s).all(|i| (k..s).all(|j| a[i * s + j].is_zero()));
                return zero_block.then(|| out.plus(Inertia::new(0, s - k, 0)));
            }
        };
        if p != k {
            for j in 0..s {
                a.swap(k * s + j, p * s + j);
            }
            for i in 0..s {
                a.swap(i * s + k, i * s + p);
            }
        }
        let piv = a[k * s + k].clone();
        out = out.plus(Inertia::of_sign(if piv.sign() == prev.sign() {
            std::cmp::Ordering::Greater
        } else {
            std::cmp::Ordering::Less
        }));
        for i in k + 1..s {
            for j in i..s {
                let mut v = a[i * s + j].mul(&piv);
                v.sub_mul_assign(&a[i * s + k], &a[k * s + j]);
                let v = v.div_exact(&prev);
                a[j * s + i] = v.clone();
                a[i * s + j] = v;
            }
        }
        prev = piv;
    }
    Some(out)
}

/// `C_r + shift · I` (row-major `C_r`, all dyadic) as integers on a common grid, and the
/// largest bit length of its entries.
fn shifted_integers<Q: ExactScalar>(
    c: &[f64],
    ns: usize,
    shift: f64,
) -> Result<(Vec<Q::Int>, u64), String> {
    let vals = (0..ns * ns).map(|e| if e / ns == e % ns { c[e] + shift } else { c[e] });
    // `c[e] + shift` must be exact: checked below against the exact sum.
    let mut pow2 = Pow2::<Q::Int>::new();
    let f = fixed(vals, &mut pow2)?;
    for a in 0..ns {
        let exact = Q::from_f64(c[a * ns + a])
            .and_then(|v| Q::from_f64(shift).map(|s| v.add(&s)))
            .ok_or("not finite")?;
        if Q::from_f64(c[a * ns + a] + shift) != Some(exact) {
            return Err("the shifted diagonal is not exact in f64".into());
        }
    }
    let bits = f.num.iter().map(ExactInt::bit_length).max().unwrap_or(0);
    Ok((f.num, bits))
}

/// The exact inertia of `C_r + shift · I` from its integers ([`shifted_integers`]).
fn shifted_inertia<Q: ExactScalar>(
    num: Vec<Q::Int>,
    c: &[f64],
    ns: usize,
    shift: f64,
) -> Result<Inertia, String> {
    match bareiss_inertia(num, ns) {
        Some(i) => Ok(i),
        None => {
            let rows: Vec<Vec<Q>> = (0..ns)
                .map(|a| {
                    (0..ns)
                        .map(|b| {
                            let v = Q::from_f64(c[a * ns + b]).expect("finite");
                            if a == b {
                                v.add(&Q::from_f64(shift).expect("finite"))
                            } else {
                                v
                            }
                        })
                        .collect()
                })
                .collect();
            let m = SymmetricMatrix::from_dense(&rows).map_err(|e| e.to_string())?;
            Ok(inertia(&m))
        }
    }
}

/// The inertia of `C` from `C_r` and `shift ≥ τ` (Weyl), or `None` if an eigenvalue of
/// `C_r` may lie in `[−shift, shift]`. Both eliminations are estimated
/// ([`dense_bareiss_work`]) and charged to `*left` before either starts;
/// [`SchurError::TooCostly`] if they do not fit (`limit` is the caller's whole budget).
fn schur_inertia<Q: ExactScalar>(
    c: &[f64],
    ns: usize,
    shift: f64,
    left: &mut u64,
    limit: u64,
) -> Result<Option<Inertia>, Fail> {
    let (up, bits_up) = shifted_integers::<Q>(c, ns, -shift)?;
    let (down, bits_down) = shifted_integers::<Q>(c, ns, shift)?;
    let bits = bits_up.max(bits_down);
    let work = dense_bareiss_work(ns, bits_up).saturating_add(dense_bareiss_work(ns, bits_down));
    *left = left
        .checked_sub(work)
        .ok_or(Fail::Budget(SchurError::TooCostly {
            separator: ns,
            bits,
            work,
            limit,
        }))?;
    let above = shifted_inertia::<Q>(up, c, ns, -shift)?.positive;
    let below = shifted_inertia::<Q>(down, c, ns, shift)?.negative;
    Ok((above + below == ns).then(|| Inertia::new(above, 0, below)))
}

/// `C_a` rounded to `bits` significant bits of its largest entry, on a common grid, and
/// symmetrized from the upper triangle; plus a shift `≥ τ₁ + ‖C_a − C_r‖_F` on that grid.
fn round_schur<Q: ExactScalar>(
    ca: &[Q],
    ns: usize,
    tau_solve: f64,
    bits: i32,
) -> Option<(Vec<f64>, f64, f64)> {
    let cf: Vec<f64> = ca.iter().map(Scalar::to_f64).collect();
    if !cf.iter().all(|v| v.is_finite()) {
        return None;
    }
    let top = cf.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
    let grid = if top > 0.0 {
        2f64.powi(top.log2().ceil() as i32 - bits)
    } else {
        1.0
    };
    let cr: Vec<f64> = (0..ns * ns)
        .map(|e| {
            let (a, b) = (e / ns, e % ns);
            let v = if a <= b { cf[e] } else { cf[b * ns + a] };
            (v / grid).round() * grid
        })
        .collect();
    if !cr.iter().all(|v| v.is_finite()) {
        return None;
    }
    let tau_round = sqrt_up(&frobenius_sq(ca, &cr))?;
    let shift = ((tau_solve + tau_round) * (1.0 + 1e-9) / grid).ceil() * grid;
    shift.is_finite().then_some((cr, tau_round, shift))
}

/// `V` has `n` rows of one length `d` and `M V = 0`, exactly.
fn check_kernel<Q: ExactScalar>(m: &SymmetricMatrix<Q>, v: &[Vec<Q>]) -> Result<(), String> {
    let n = m.n();
    let d = v.first().map_or(0, Vec::len);
    if v.len() != n || v.iter().any(|r| r.len() != d) {
        return Err(format!("V must have {n} rows of equal length"));
    }
    for i in 0..n {
        for k in 0..d {
            let s = m
                .row(i)
                .iter()
                .fold(Q::zero(), |s, (j, x)| s.add(&x.mul(&v[*j][k])));
            if !s.is_zero() {
                return Err(format!("(M V)[{i}][{k}] ≠ 0: V is not in the kernel"));
            }
        }
    }
    Ok(())
}

/// Proposes (in `f64`) and proves (exactly) a [`SchurCertificate`] for the inertia of `m`,
/// given `v` (`n` rows of length `d`) with `m v = 0`.
///
/// The separator starts at `⌊√n⌋` rows, at most [`SEPARATOR_START`], and grows by half
/// until `−M[T, T]` is positive definite in `f64`, up to [`MAX_SEPARATOR`] rows; on small matrices it may become
/// everything but the kernel rows (then the certificate is the exact inertia of a rounded
/// `M[R, R]`).
///
/// Errors: [`SchurError::NotApplicable`] if `v` has the wrong shape or rank or
/// `m v ≠ 0`, or [`SchurError::NotFound`] if the floating-point proposal does not hold
/// exactly, e.g. `M` has negative off-diagonal entries, or `M[R, R]` is singular or
/// nearly so (then use [`crate::linalg::inertia::inertia_certificate`]). Cost: `O(|S| · nnz(L))`
/// floating point for the solves, `O(|S| · nnz(M))` exact operations on numbers of the
/// size of the entries of `M` times 53 bits, and the exact inertia of two dense `|S| × |S|`
/// matrices.
pub fn schur_certificate<Q: ExactScalar>(
    m: &SymmetricMatrix<Q>,
    v: &[Vec<Q>],
) -> Result<SchurCertificate, SchurError> {
    schur_certificate_within(m, v, u64::MAX)
}

/// [`schur_certificate`] with a limit on the exact work of the dense Schur complement's
/// inertia: before the two fraction-free eliminations of each try their cost is estimated
/// by [`dense_bareiss_work`] from the separator size and the entries' bit length and
/// charged to `max_work` (cumulatively over the tries), and [`SchurError::TooCostly`] is
/// returned instead of starting them when they do not fit (the separator is not grown
/// further: a larger one would cost more). The floating-point proposals and the exact
/// checks of `O(|S| · nnz(M))` before that are not charged. Default [`MAX_SCHUR_WORK`].
pub fn schur_certificate_within<Q: ExactScalar>(
    m: &SymmetricMatrix<Q>,
    v: &[Vec<Q>],
    max_work: u64,
) -> Result<SchurCertificate, SchurError> {
    let n = m.n();
    if v.len() != n {
        return Err(SchurError::NotApplicable(format!(
            "the kernel basis has {} rows, the matrix {n}",
            v.len()
        )));
    }
    check_kernel(m, v).map_err(SchurError::NotApplicable)?;
    let d = v.first().map_or(0, Vec::len);
    let s0 = kernel_rows(v, d)?;
    let mf: Vec<Vec<(usize, f64)>> = (0..n)
        .map(|i| m.row(i).iter().map(|(j, v)| (*j, v.to_f64())).collect())
        .collect();
    let limit = (n - d).min(MAX_SEPARATOR);
    let mut size = ((n as f64).sqrt() as usize).min(SEPARATOR_START).min(limit);
    let mut left = max_work;
    loop {
        let separator = {
            let mut s = farthest_order(m, &s0, size);
            s.sort_unstable();
            s
        };
        let why = match attempt(m, &mf, &s0, separator, &mut left, max_work) {
            Ok(c) => return Ok(c),
            Err(Fail::Budget(e)) => return Err(e),
            Err(Fail::Why(why)) => why,
        };
        if size == limit {
            return Err(SchurError::NotFound(format!(
                "{why} (with the largest separator tried, {limit} rows)"
            )));
        }
        size = (size * 3 / 2 + 1).min(limit);
    }
}

/// One try of [`schur_certificate`] with the given separator; `Err` says why it failed.
fn attempt<Q: ExactScalar>(
    m: &SymmetricMatrix<Q>,
    mf: &[Vec<(usize, f64)>],
    s0: &[usize],
    separator: Vec<usize>,
    left: &mut u64,
    limit: u64,
) -> Result<SchurCertificate, Fail> {
    let n = m.n();
    let d = s0.len();
    let mut in_s = vec![false; n];
    for &i in s0.iter().chain(&separator) {
        in_s[i] = true;
    }
    let interior: Vec<usize> = (0..n).filter(|&i| !in_s[i]).collect();
    let tpos = positions(n, &interior);
    let mut top = 0.0f64;
    let k: Vec<Vec<(usize, f64)>> = interior
        .iter()
        .map(|&i| {
            mf[i]
                .iter()
                .filter(|&&(j, _)| tpos[j] != usize::MAX)
                .map(|&(j, val)| {
                    top = top.max(val.abs());
                    (tpos[j], -val)
                })
                .collect()
        })
        .collect();
    // Positive pivots, and not tiny ones: a singular K would pass with rounding noise.
    let f = ldl_f64(&k, 1e-9 * top).ok_or("−M[T, T] is not positive definite in f64")?;
    let nt = interior.len();
    let ns = separator.len();
    let x = solve_ldl(&f, &vec![1.0; nt]);
    let mut y = vec![0.0; nt * ns];
    let mut rhs = vec![0.0; nt];
    for b in 0..ns {
        rhs.iter_mut().for_each(|r| *r = 0.0);
        for &(j, val) in &mf[separator[b]] {
            if tpos[j] != usize::MAX {
                rhs[tpos[j]] = val;
            }
        }
        for (a, z) in solve_ldl(&f, &rhs).into_iter().enumerate() {
            y[a * ns + b] = z;
        }
    }
    let exact = exact_part(m, &interior, &separator, &x, &y)?;
    let tau_solve = sqrt_up(&exact.solve_sq).ok_or("the solve bound exceeds the f64 range")?;
    for bits in [30, 52] {
        let (schur, tau_round, shift) = round_schur(&exact.schur, ns, tau_solve, bits)
            .ok_or("the Schur complement or its bounds exceed the f64 range")?;
        if let Some(c) = schur_inertia::<Q>(&schur, ns, shift, left, limit)? {
            return Ok(SchurCertificate {
                kernel_rows: s0.to_vec(),
                separator,
                interior,
                x,
                y,
                schur,
                tau_solve,
                tau_round,
                shift,
                inertia: Inertia::new(c.positive, d, nt + c.negative),
            });
        }
    }
    Err(Fail::Why(format!(
        "an eigenvalue of the {ns}×{ns} Schur complement is within {tau_solve:e} of 0"
    )))
}

impl SchurCertificate {
    /// Re-checks the certificate against `m` and `v` exactly (module documentation) and
    /// returns the inertia it proves; `Err` names the first thing that fails.
    ///
    /// Checks: the three row sets partition `0..n`; `M V = 0`; `det V[S₀] ≠ 0`; the
    /// off-diagonal entries of `M[T, T]` are `≥ 0`, `x > 0` and `−M[T, T] x > 0`;
    /// `τ₁² ≥ ‖g‖²‖h‖²/ν²` and `τ₂² ≥ ‖C_a − C_r‖_F²` with `C_a` recomputed from `Y`;
    /// `C_r` symmetric and `shift ≥ τ₁ + τ₂`; the exact inertias of `C_r ∓ shift·I`
    /// account for all of `S`. Same cost as building it, without the floating point.
    pub fn verify<Q: ExactScalar>(
        &self,
        m: &SymmetricMatrix<Q>,
        v: &[Vec<Q>],
    ) -> Result<Inertia, String> {
        let n = m.n();
        let d = v.first().map_or(0, Vec::len);
        if v.len() != n || v.iter().any(|r| r.len() != d) {
            return Err(format!("V must have {n} rows of equal length"));
        }
        let mut seen = vec![false; n];
        for &i in self
            .kernel_rows
            .iter()
            .chain(&self.separator)
            .chain(&self.interior)
        {
            if i >= n || std::mem::replace(&mut seen[i], true) {
                return Err(format!("row {i} is out of range or in two sets"));
            }
        }
        if seen.iter().any(|s| !s) || self.kernel_rows.len() != d {
            return Err(format!(
                "the row sets must partition 0..{n} with {d} kernel rows"
            ));
        }
        if !self.separator.is_sorted() || !self.interior.is_sorted() {
            return Err("the separator and interior rows must be sorted".into());
        }
        check_kernel(m, v)?;
        let sub: Vec<Vec<Q>> = self.kernel_rows.iter().map(|&i| v[i].clone()).collect();
        if d > 0 && det(&sub).is_zero() {
            return Err("det V[kernel rows] = 0".into());
        }
        let ns = self.separator.len();
        let nt = self.interior.len();
        let exact = exact_part(m, &self.interior, &self.separator, &self.x, &self.y)?;
        let sq = |t: f64| {
            Q::from_f64(t)
                .map(|q| q.mul(&q))
                .ok_or("a bound is not finite")
        };
        if sq(self.tau_solve)? < exact.solve_sq {
            return Err("τ₁² < ‖g‖²‖h‖²/ν²".into());
        }
        if self.schur.len() != ns * ns || !self.schur.iter().all(|v| v.is_finite()) {
            return Err(format!("C_r must have {ns}×{ns} finite entries"));
        }
        if (0..ns).any(|a| (0..a).any(|b| self.schur[a * ns + b] != self.schur[b * ns + a])) {
            return Err("C_r is not symmetric".into());
        }
        if sq(self.tau_round)? < frobenius_sq(&exact.schur, &self.schur) {
            return Err("τ₂² < ‖C_a − C_r‖_F²".into());
        }
        let bound = Q::from_f64(self.tau_solve)
            .zip(Q::from_f64(self.tau_round))
            .map(|(a, b)| a.add(&b))
            .ok_or("a bound is not finite")?;
        if self.shift.is_nan() || Q::from_f64(self.shift).is_none_or(|s| s < bound) {
            return Err("shift < τ₁ + τ₂".into());
        }
        let mut unlimited = u64::MAX;
        let c = schur_inertia::<Q>(&self.schur, ns, self.shift, &mut unlimited, u64::MAX)
            .map_err(|e| match e {
                Fail::Why(s) => s,
                Fail::Budget(e) => e.to_string(),
            })?
            .ok_or("an eigenvalue of C_r lies within the shift of 0")?;
        let found = Inertia::new(c.positive, d, nt + c.negative);
        if found != self.inertia {
            return Err(format!(
                "the certificate proves {found:?}, not {:?}",
                self.inertia
            ));
        }
        Ok(found)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows (both triangles and the diagonal) of the `w × h` grid graph's Laplacian plus
    /// `shift` on the diagonal: positive definite for `shift > 0` (the Laplacian is
    /// positive semidefinite).
    fn grid(w: usize, h: usize, shift: f64) -> Vec<Vec<(usize, f64)>> {
        let id = |x: usize, y: usize| y * w + x;
        let mut rows = vec![Vec::new(); w * h];
        for y in 0..h {
            for x in 0..w {
                let mut r = Vec::new();
                let mut deg = 0.0;
                for (dx, dy) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                    if nx >= 0 && ny >= 0 && (nx as usize) < w && (ny as usize) < h {
                        r.push((id(nx as usize, ny as usize), -1.0));
                        deg += 1.0;
                    }
                }
                r.push((id(x, y), deg + shift));
                r.sort_by_key(|e| e.0);
                rows[id(x, y)] = r;
            }
        }
        rows
    }

    #[test]
    fn dissection_order_is_a_permutation() {
        for (w, h) in [(1, 1), (7, 3), (40, 25)] {
            let mut order = dissection_order(&grid(w, h, 1.0));
            order.sort_unstable();
            assert_eq!(order, (0..w * h).collect::<Vec<_>>(), "{w}×{h}");
        }
        // two disjoint 20×3 grids: split into components first
        let mut rows = grid(20, 3, 1.0);
        rows.extend(
            grid(20, 3, 1.0)
                .into_iter()
                .map(|r| r.into_iter().map(|(j, v)| (j + 60, v)).collect::<Vec<_>>()),
        );
        let mut order = dissection_order(&rows);
        order.sort_unstable();
        assert_eq!(order, (0..120).collect::<Vec<_>>());
    }

    #[test]
    fn ldl_f64_pivots_of_a_path_by_hand() {
        // [[2, −1, 0], [−1, 2, −1], [0, −1, 2]] (3 rows: index order): pivots 2, 2 − 1/2
        // and 2 − 1/(3/2) = 4/3 (Gaussian elimination by hand).
        let k = vec![
            vec![(0, 2.0), (1, -1.0)],
            vec![(0, -1.0), (1, 2.0), (2, -1.0)],
            vec![(1, -1.0), (2, 2.0)],
        ];
        let f = ldl_f64(&k, 0.0).expect("positive definite");
        assert_eq!(f.permutation, vec![0, 1, 2]);
        assert_eq!(f.d[0], 2.0);
        assert_eq!(f.d[1], 1.5);
        assert!((f.d[2] - 4.0 / 3.0).abs() < 1e-15);
        // [[1, 2], [2, 1]]: the second pivot is 1 − 4 = −3, so not positive definite
        let k = vec![vec![(0, 1.0), (1, 2.0)], vec![(0, 2.0), (1, 1.0)]];
        assert!(ldl_f64(&k, 0.0).is_none());
    }

    #[test]
    fn ldl_f64_solves_a_grid() {
        // the residual of K z = b, recomputed from K's rows, is at rounding level
        let k = grid(45, 30, 0.01);
        let f = ldl_f64(&k, 0.0).expect("positive definite");
        let b: Vec<f64> = (0..k.len())
            .map(|i| ((i * 7919) % 13) as f64 - 6.0)
            .collect();
        let z = solve_ldl(&f, &b);
        let worst = k
            .iter()
            .zip(&b)
            .map(|(r, bi)| (r.iter().map(|&(j, v)| v * z[j]).sum::<f64>() - bi).abs())
            .fold(0.0f64, f64::max);
        assert!(worst < 1e-9, "residual {worst}");
        // the Laplacian alone is singular (constants in its kernel): refused
        assert!(ldl_f64(&grid(45, 30, 0.0), 1e-9).is_none());
    }
}
