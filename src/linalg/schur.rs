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
use crate::linalg::inertia::{
    factor, inertia, Inertia, InertiaCertificate, Pivot, SymmetricMatrix,
};
use crate::scalar::{ExactScalar, Scalar};
use std::collections::VecDeque;
use thiserror::Error;

/// Why [`schur_certificate`] gave up (the exact [`crate::linalg::inertia`] still applies).
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum SchurError {
    /// The input does not have the structure the certificate needs.
    #[error("no Schur certificate: {0}")]
    NotApplicable(String),
    /// Floating point could not propose a certificate that holds exactly.
    #[error("no Schur certificate found: {0}")]
    NotFound(String),
}

/// A certificate of the inertia of `M` with `M V = 0` (module documentation). Indices are
/// rows of `M`; `interior` and `separator` are sorted.
#[derive(Debug, Clone, PartialEq)]
pub struct SchurCertificate<Q> {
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
    /// `C_r`, the dyadic rounding of `M[S, S] + M[S, T] Y`, row-major `|S| × |S|`.
    pub schur: Vec<f64>,
    /// `τ₁ ≥ ‖g‖ ‖h‖ / ν`, the bound on the solve error.
    pub tau_solve: Q,
    /// `τ₂ ≥ ‖C_a − C_r‖_F`, the bound on the rounding.
    pub tau_round: Q,
    /// The inertia of `M`.
    pub inertia: Inertia,
}

/// Solves `K z = b` with an unpivoted `f64` factorization of [`factor`] (1×1 pivots only).
fn solve_f64(f: &InertiaCertificate<f64>, diag: &[f64], b: &[f64]) -> Vec<f64> {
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
        c[k] /= diag[k];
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

/// Vertices in farthest-point order (hops in the graph of `M`) from the seeds, seeds
/// excluded; ties to the smallest index. Unreachable rows come last.
fn farthest_order<Q: Scalar>(m: &SymmetricMatrix<Q>, seeds: &[usize]) -> Vec<usize> {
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
    while order.len() + seeds.len() < n {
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

fn exact_part<Q: ExactScalar>(
    m: &SymmetricMatrix<Q>,
    interior: &[usize],
    separator: &[usize],
    x: &[f64],
    y: &[f64],
) -> Result<Exact<Q>, String> {
    let n = m.n();
    let (nt, ns) = (interior.len(), separator.len());
    let tpos = positions(n, interior);
    let spos = positions(n, separator);
    let dy = |v: f64| Q::from_f64(v).ok_or_else(|| format!("{v} is not finite"));
    let xq: Vec<Q> = x.iter().map(|&v| dy(v)).collect::<Result<_, _>>()?;
    // K = −M[T, T] is a Z-matrix, x > 0, K x > 0.
    let mut nu: Option<Q> = None;
    for (a, &i) in interior.iter().enumerate() {
        if xq[a].sign().is_le() {
            return Err(format!("x[{a}] (row {i}) is not positive"));
        }
        let mut kx = Q::zero();
        for (j, v) in m.row(i) {
            let b = tpos[*j];
            if b == usize::MAX {
                continue;
            }
            if *j != i && v.sign().is_lt() {
                return Err(format!("M[{i}][{j}] < 0 inside the interior rows"));
            }
            kx.sub_assign(&v.mul(&xq[b]));
        }
        if kx.sign().is_le() {
            return Err(format!("(K x) at row {i} is not positive"));
        }
        if nu.as_ref().is_none_or(|n| kx < *n) {
            nu = Some(kx);
        }
    }
    // h_b = ‖K Y_b − M[T, b]‖∞, one column at a time.
    let mut h_sq = Q::zero();
    let mut col: Vec<Q> = Vec::with_capacity(nt);
    for b in 0..ns {
        col.clear();
        for a in 0..nt {
            col.push(dy(y[a * ns + b])?);
        }
        let mut hb = Q::zero();
        for (a, &i) in interior.iter().enumerate() {
            let mut r = Q::zero();
            for (j, v) in m.row(i) {
                let t = tpos[*j];
                if t != usize::MAX {
                    r.sub_assign(&v.mul(&col[t]));
                } else if spos[*j] == b {
                    r.sub_assign(v);
                }
            }
            let _ = a;
            let r = r.abs();
            if r > hb {
                hb = r;
            }
        }
        h_sq.add_mul_assign(&hb, &hb);
    }
    // g_a = Σ_t |M_at| x_t and C_a = M[S, S] + M[S, T] Y.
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
                        schur[a * ns + b].add_assign(&v.mul(&dy(yv)?));
                    }
                }
            } else if spos[*j] != usize::MAX {
                schur[a * ns + spos[*j]].add_assign(v);
            }
        }
        g_sq.add_mul_assign(&g, &g);
    }
    let solve_sq = match nu {
        Some(nu) => g_sq.mul(&h_sq).div(&nu.mul(&nu)),
        None => Q::zero(),
    };
    Ok(Exact { schur, solve_sq })
}

/// A dyadic `t ≥ √a` close to it (`a ≥ 0`).
fn sqrt_up<Q: ExactScalar>(a: &Q) -> Q {
    if a.is_zero() {
        return Q::zero();
    }
    let mut t = a.to_f64().sqrt() * (1.0 + 1e-12);
    if t.is_nan() || t <= 0.0 || !t.is_finite() {
        t = f64::MIN_POSITIVE;
    }
    loop {
        let tq = Q::from_f64(t).expect("finite");
        if tq.mul(&tq) >= *a {
            return tq;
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

/// The exact inertia of `C_r + shift · I` (row-major `C_r`, dyadic).
fn shifted_inertia<Q: ExactScalar>(c: &[f64], ns: usize, shift: &Q) -> Inertia {
    let rows: Vec<Vec<Q>> = (0..ns)
        .map(|a| {
            (0..ns)
                .map(|b| {
                    let v = Q::from_f64(c[a * ns + b]).expect("finite");
                    if a == b {
                        v.add(shift)
                    } else {
                        v
                    }
                })
                .collect()
        })
        .collect();
    inertia(&SymmetricMatrix::from_dense(&rows).expect("C_r is symmetric"))
}

/// The inertia of `C` from `C_r` and `τ` (Weyl), or `None` if an eigenvalue of `C_r` may
/// lie in `[−τ, τ]`.
fn schur_inertia<Q: ExactScalar>(c: &[f64], ns: usize, tau: &Q) -> Option<Inertia> {
    let above = shifted_inertia(c, ns, &tau.neg()).positive;
    let below = shifted_inertia(c, ns, tau).negative;
    (above + below == ns).then(|| Inertia::new(above, 0, below))
}

/// Proposes (in `f64`) and proves (exactly) a [`SchurCertificate`] for the inertia of `m`,
/// given `v` (`n` rows of length `d`) with `m v = 0`.
///
/// Errors: [`SchurError::NotApplicable`] if `v` has the wrong shape or rank, or
/// [`SchurError::NotFound`] if no separator of at most `n / 2` rows gives a certificate
/// (then use [`crate::linalg::inertia::inertia_certificate`]). Cost: `O(|S| · nnz(L))`
/// floating point for the solves, `O(|S| · nnz(M))` exact operations on numbers of the
/// size of the entries of `M` times 53 bits, and the exact inertia of two dense `|S| × |S|`
/// matrices.
pub fn schur_certificate<Q: ExactScalar>(
    m: &SymmetricMatrix<Q>,
    v: &[Vec<Q>],
) -> Result<SchurCertificate<Q>, SchurError> {
    let n = m.n();
    if v.len() != n {
        return Err(SchurError::NotApplicable(format!(
            "the kernel basis has {} rows, the matrix {n}",
            v.len()
        )));
    }
    let d = v.first().map_or(0, Vec::len);
    let s0 = kernel_rows(v, d)?;
    let order = farthest_order(m, &s0);
    let mf: Vec<Vec<(usize, f64)>> = (0..n)
        .map(|i| m.row(i).iter().map(|(j, v)| (*j, v.to_f64())).collect())
        .collect();
    let limit = n / 2;
    let mut size = ((n as f64).sqrt() as usize).clamp(1, limit.max(1));
    loop {
        if size > limit {
            return Err(SchurError::NotFound(format!(
                "−M stays indefinite off every farthest-point separator of up to {limit} rows"
            )));
        }
        let mut separator: Vec<usize> = order[..size].to_vec();
        separator.sort_unstable();
        let mut in_s = vec![false; n];
        for &i in s0.iter().chain(&separator) {
            in_s[i] = true;
        }
        let interior: Vec<usize> = (0..n).filter(|&i| !in_s[i]).collect();
        let tpos = positions(n, &interior);
        let mut entries = Vec::new();
        for (a, &i) in interior.iter().enumerate() {
            for &(j, val) in &mf[i] {
                if tpos[j] != usize::MAX {
                    entries.push((a, tpos[j], -val));
                }
            }
        }
        let k = SymmetricMatrix::from_entries(interior.len(), entries)
            .map_err(|e| SchurError::NotApplicable(e.to_string()))?;
        let f = factor(&k);
        let diag: Option<Vec<f64>> = f
            .blocks
            .iter()
            .map(|(_, p)| match p {
                Pivot::One(d) if *d > 0.0 => Some(*d),
                _ => None,
            })
            .collect();
        let Some(diag) = diag else {
            size = size * 3 / 2 + 1;
            continue;
        };
        let nt = interior.len();
        let ns = separator.len();
        let x = solve_f64(&f, &diag, &vec![1.0; nt]);
        let spos = positions(n, &separator);
        let mut y = vec![0.0; nt * ns];
        let mut rhs = vec![0.0; nt];
        for b in 0..ns {
            rhs.iter_mut().for_each(|r| *r = 0.0);
            for &(j, val) in &mf[separator[b]] {
                if tpos[j] != usize::MAX {
                    rhs[tpos[j]] = val;
                }
            }
            let _ = &spos;
            for (a, z) in solve_f64(&f, &diag, &rhs).into_iter().enumerate() {
                y[a * ns + b] = z;
            }
        }
        let exact = exact_part(m, &interior, &separator, &x, &y).map_err(SchurError::NotFound)?;
        let schur: Vec<f64> = exact.schur.iter().map(Scalar::to_f64).collect();
        // Symmetrize the rounding (C_a is only symmetric up to the solve error).
        let schur: Vec<f64> = (0..ns * ns)
            .map(|e| {
                let (a, b) = (e / ns, e % ns);
                if a <= b {
                    schur[e]
                } else {
                    schur[b * ns + a]
                }
            })
            .collect();
        let tau_solve = sqrt_up(&exact.solve_sq);
        let tau_round = sqrt_up(&frobenius_sq(&exact.schur, &schur));
        let tau = tau_solve.add(&tau_round);
        let Some(c_inertia) = schur_inertia(&schur, ns, &tau) else {
            return Err(SchurError::NotFound(format!(
                "an eigenvalue of the {ns}×{ns} Schur complement is within τ = {:e} of 0",
                tau.to_f64()
            )));
        };
        let inertia = Inertia::new(c_inertia.positive, d, nt + c_inertia.negative);
        return Ok(SchurCertificate {
            kernel_rows: s0,
            separator,
            interior,
            x,
            y,
            schur,
            tau_solve,
            tau_round,
            inertia,
        });
    }
}
