//! CdV inertia certificates: `P M Pᵀ = L D Lᵀ` re-multiplied sparsely and exactly,
//! the inertia recounted from the pivot blocks of `D` (Sylvester's law of inertia),
//! `M V = 0`, and the Colin de Verdière inertia `(1, d, n − d − 1)`.

use crate::json::{self, show, Malformed, Read};
use crate::{Kind, Outcome};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use serde_json::{Map, Value};
use std::cmp::Ordering;
use std::collections::HashSet;

/// Inertia of a symmetric matrix: numbers of positive, zero and negative eigenvalues.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Inertia {
    /// Positive eigenvalues.
    pub positive: usize,
    /// Zero eigenvalues (the corank).
    pub zero: usize,
    /// Negative eigenvalues.
    pub negative: usize,
}

impl std::fmt::Display for Inertia {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "(+{}, 0×{}, −{})",
            self.positive, self.zero, self.negative
        )
    }
}

impl Inertia {
    fn add_sign(&mut self, s: Ordering) {
        match s {
            Ordering::Greater => self.positive += 1,
            Ordering::Equal => self.zero += 1,
            Ordering::Less => self.negative += 1,
        }
    }
}

fn sign(x: &BigRational) -> Ordering {
    x.cmp(&BigRational::zero())
}

/// A diagonal block of `D`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Block {
    /// `[a]`.
    One(BigRational),
    /// `[[a, b], [b, c]]`.
    Two(BigRational, BigRational, BigRational),
}

impl Block {
    fn size(&self) -> usize {
        match self {
            Block::One(_) => 1,
            Block::Two(..) => 2,
        }
    }

    /// The block's inertia, from signs only: a 1×1 block is its sign; a 2×2 block with
    /// `det < 0` has one eigenvalue of each sign, with `det > 0` two of the sign of `a`,
    /// with `det = 0` one zero and the sign of the trace (two zeros if the block is 0).
    pub fn inertia(&self) -> Inertia {
        let mut i = Inertia::default();
        match self {
            Block::One(a) => i.add_sign(sign(a)),
            Block::Two(a, b, c) => {
                let det = a * c - b * b;
                match sign(&det) {
                    Ordering::Less => {
                        i.positive += 1;
                        i.negative += 1;
                    }
                    Ordering::Greater => {
                        i.add_sign(sign(a));
                        i.add_sign(sign(a));
                    }
                    Ordering::Equal => {
                        i.zero += 1;
                        i.add_sign(sign(&(a + c)));
                    }
                }
            }
        }
        i
    }

    /// Entry `(r, s)` of the block, `r, s ∈ {0, 1}` relative to its start.
    fn at(&self, r: usize, s: usize) -> &BigRational {
        match (self, r + s) {
            (Block::One(a), _) => a,
            (Block::Two(a, _, _), 0) => a,
            (Block::Two(_, b, _), 1) => b,
            (Block::Two(_, _, c), _) => c,
        }
    }
}

/// A certificate as read from JSON (shapes checked, meaning not yet).
#[derive(Clone, Debug)]
pub struct Certificate {
    /// `d`.
    pub dimension: usize,
    /// `n`.
    pub n: usize,
    /// The polytope's vertices, when given.
    pub vertices: Option<Vec<Vec<BigRational>>>,
    /// Nonzero entries `(i, j, M_ij)` of `M`, both triangles.
    pub matrix: Vec<(usize, usize, BigRational)>,
    /// Row `k` of `P M Pᵀ` is row `permutation[k]` of `M`.
    pub permutation: Vec<usize>,
    /// Strictly lower entries `(i, j, L_ij)` of `L`, in permuted indices.
    pub l: Vec<(usize, usize, BigRational)>,
    /// Diagonal blocks of `D`: `(start, block)`.
    pub d: Vec<(usize, Block)>,
    /// The claimed inertia.
    pub inertia: Inertia,
}

/// Read a certificate's fields.
///
/// # Errors
/// A missing field, a wrong JSON type or a bad number.
pub fn read(o: &Map<String, Value>) -> Read<Certificate> {
    let dimension = json::index(json::field(o, "dimension", "document")?, "dimension")?;
    let n = json::index(json::field(o, "n", "document")?, "n")?;
    let vertices = match o.get("vertices") {
        None | Some(Value::Null) => None,
        Some(v) => Some(json::rational_rows(v, "vertices")?),
    };
    let triples = |name: &str| -> Read<Vec<(usize, usize, BigRational)>> {
        json::array(json::field(o, name, "document")?, name)?
            .iter()
            .enumerate()
            .map(|(k, t)| json::triple(t, &format!("{name}[{k}]")))
            .collect()
    };
    let matrix = triples("matrix")?;
    let l = triples("l")?;
    let permutation = json::index_vec(json::field(o, "permutation", "document")?, "permutation")?;
    let mut d = Vec::new();
    for (k, b) in json::array(json::field(o, "d", "document")?, "d")?
        .iter()
        .enumerate()
    {
        let path = format!("d[{k}]");
        let bo = json::object(b, &path)?;
        let start = json::index(json::field(bo, "start", &path)?, &format!("{path}.start"))?;
        let e = json::rational_vec(
            json::field(bo, "entries", &path)?,
            &format!("{path}.entries"),
        )?;
        let block = match e.len() {
            1 => Block::One(e[0].clone()),
            3 => Block::Two(e[0].clone(), e[1].clone(), e[2].clone()),
            m => {
                return Err(Malformed(format!(
                    "{path}.entries: a block has 1 entry [a] or 3 entries [a, b, c], found {m}"
                )))
            }
        };
        d.push((start, block));
    }
    let inertia = read_inertia(o)?;
    Ok(Certificate {
        dimension,
        n,
        vertices,
        matrix,
        permutation,
        l,
        d,
        inertia,
    })
}

/// Read the claimed `inertia` field `{"positive", "zero", "negative"}` of a certificate.
///
/// # Errors
/// A missing field or a count that is not a non-negative integer.
pub fn read_inertia(o: &Map<String, Value>) -> Read<Inertia> {
    let io = json::object(json::field(o, "inertia", "document")?, "inertia")?;
    let count = |name: &str| -> Read<usize> {
        json::index(
            json::field(io, name, "inertia")?,
            &format!("inertia.{name}"),
        )
    };
    Ok(Inertia {
        positive: count("positive")?,
        zero: count("zero")?,
        negative: count("negative")?,
    })
}

/// Read and check a certificate.
///
/// # Errors
/// As in [`read`].
pub fn check(o: &Map<String, Value>) -> Read<Outcome> {
    let c = read(o)?;
    let (summary, failures) = verify(&c);
    Ok(Outcome {
        kind: Kind::CdvCertificate,
        summary,
        failures,
    })
}

/// A sparse symmetric-or-not matrix stored by rows, each row sorted by column.
pub(crate) type Rows = Vec<Vec<(usize, BigRational)>>;

/// Sparse rows of an `n×n` matrix from its `(i, j, value)` entries (zeros dropped);
/// an entry out of range or given twice is an error naming it.
pub(crate) fn by_rows(
    n: usize,
    entries: &[(usize, usize, BigRational)],
    what: &str,
) -> Result<Rows, String> {
    let mut rows: Rows = vec![Vec::new(); n];
    for (k, (i, j, v)) in entries.iter().enumerate() {
        if *i >= n || *j >= n {
            return Err(format!(
                "{what}[{k}] = [{i}, {j}, ..] is outside the {n}×{n} matrix"
            ));
        }
        if !v.is_zero() {
            rows[*i].push((*j, v.clone()));
        }
    }
    for (i, row) in rows.iter_mut().enumerate() {
        row.sort_by_key(|e| e.0);
        if let Some(w) = row.windows(2).find(|w| w[0].0 == w[1].0) {
            return Err(format!("{what}: entry ({i}, {}) is given twice", w[0].0));
        }
    }
    Ok(rows)
}

/// Entry `j` of a sorted sparse row, if stored.
pub(crate) fn lookup(row: &[(usize, BigRational)], j: usize) -> Option<&BigRational> {
    row.binary_search_by_key(&j, |e| e.0)
        .ok()
        .map(|k| &row[k].1)
}

/// The failure line when `claimed` is not the Colin de Verdière inertia
/// `(1, d, n − d − 1)` (shared by both certificate formats).
pub(crate) fn theorem_failure(n: usize, d: usize, claimed: Inertia) -> Option<String> {
    let cdv = Inertia {
        positive: 1,
        zero: d,
        negative: n.saturating_sub(d + 1),
    };
    (!(n > d && claimed == cdv)).then(|| {
        format!(
            "the CdV inertia theorem predicts (+1, 0×{d}, −{}) for n = {n}, d = {d}; the certificate claims {claimed}",
            n.saturating_sub(d + 1)
        )
    })
}

/// All the checks on a read certificate: `(summary, failures)`.
pub fn verify(c: &Certificate) -> (String, Vec<String>) {
    let mut failures = Vec::new();
    let n = c.n;
    let d = c.dimension;

    // --- M: in range, no duplicates, symmetric
    let m = match by_rows(n, &c.matrix, "matrix") {
        Ok(m) => m,
        Err(e) => return (String::new(), vec![e]),
    };
    let nnz_m: usize = m.iter().map(Vec::len).sum();
    if let Some(e) = asymmetry(&m) {
        failures.push(e);
    }

    // --- the vertices: shape, rank d, M V = 0
    let mut mv_note = String::new();
    if let Some(vs) = &c.vertices {
        if vs.len() != n || vs.iter().any(|v| v.len() != d) {
            failures.push(format!(
                "\"vertices\" must be {n} rows of length {d} (dimension), found {} rows",
                vs.len()
            ));
        } else {
            let r = rank(vs);
            if r != d {
                failures.push(format!(
                    "the vertices span a space of dimension {r}, not {d}: not a full-dimensional polytope"
                ));
            }
            if let Some((i, k, s)) = mv_nonzero(&m, vs) {
                failures.push(format!(
                    "M V ≠ 0: (M V)[{i}][{k}] = {} (row {i} of M applied to coordinate {k} of the vertices)",
                    show(&s)
                ));
            } else {
                mv_note = ", M V = 0".to_string();
            }
        }
    }

    // --- P: a permutation of 0..n
    let mut inv = vec![usize::MAX; n];
    let mut perm_ok = c.permutation.len() == n;
    if !perm_ok {
        failures.push(format!(
            "\"permutation\" has {} entries, expected n = {n}",
            c.permutation.len()
        ));
    }
    for (k, &p) in c.permutation.iter().enumerate() {
        if p >= n || inv[p] != usize::MAX {
            if perm_ok {
                failures.push(format!(
                    "\"permutation\" is not a permutation of 0..{n}: entry {k} is {p}{}",
                    if p < n {
                        " (repeated)"
                    } else {
                        " (out of range)"
                    }
                ));
            }
            perm_ok = false;
            break;
        }
        inv[p] = k;
    }

    // --- L: strictly lower, in range, no duplicates; stored by rows and by columns
    let mut l_ok = true;
    let mut l_rows: Rows = vec![Vec::new(); n];
    let mut l_cols: Rows = vec![Vec::new(); n];
    for (k, (i, j, v)) in c.l.iter().enumerate() {
        if *i >= n || *j >= n {
            failures.push(format!(
                "l[{k}] = [{i}, {j}, ..] is outside the {n}×{n} matrix"
            ));
            l_ok = false;
            break;
        }
        if i <= j {
            failures.push(format!(
                "l[{k}] = [{i}, {j}, ..] is not strictly lower (L must be unit lower triangular)"
            ));
            l_ok = false;
            break;
        }
        if !v.is_zero() {
            l_rows[*i].push((*j, v.clone()));
            l_cols[*j].push((*i, v.clone()));
        }
    }
    for row in l_rows.iter_mut().chain(l_cols.iter_mut()) {
        row.sort_by_key(|e| e.0);
    }
    if l_ok {
        'dup: for (i, row) in l_rows.iter().enumerate() {
            if let Some(w) = row.windows(2).find(|w| w[0].0 == w[1].0) {
                failures.push(format!("l: entry ({i}, {}) is given twice", w[0].0));
                l_ok = false;
                break 'dup;
            }
        }
    }
    let nnz_l: usize = l_rows.iter().map(Vec::len).sum();
    // the unit diagonal, added here so that the product loop needs no special case
    for (j, col) in l_cols.iter_mut().enumerate() {
        col.insert(0, (j, BigRational::from_integer(1.into())));
    }
    for (i, row) in l_rows.iter_mut().enumerate() {
        row.push((i, BigRational::from_integer(1.into())));
    }

    // --- D: blocks tile 0..n; L zero inside a 2×2 block; inertia from the blocks
    let mut block_of = vec![usize::MAX; n];
    let mut next = 0usize;
    let mut d_ok = true;
    let mut counted = Inertia::default();
    for (k, (start, b)) in c.d.iter().enumerate() {
        if *start != next || start + b.size() > n {
            failures.push(format!(
                "the blocks of D do not tile 0..{n}: d[{k}] starts at {start}, expected {next}{}",
                if start + b.size() > n {
                    " (or it runs past n)"
                } else {
                    ""
                }
            ));
            d_ok = false;
            break;
        }
        for r in 0..b.size() {
            block_of[start + r] = k;
        }
        if b.size() == 2 {
            if let Some(v) = lookup(&l_rows[start + 1], *start) {
                failures.push(format!(
                    "L[{}][{start}] = {} inside the 2×2 block d[{k}]; it must be 0",
                    start + 1,
                    show(v)
                ));
                l_ok = false;
            }
        }
        let bi = b.inertia();
        counted.positive += bi.positive;
        counted.zero += bi.zero;
        counted.negative += bi.negative;
        next = start + b.size();
    }
    if d_ok && next != n {
        failures.push(format!("the blocks of D cover 0..{next}, not 0..{n}"));
        d_ok = false;
    }

    // --- P M Pᵀ = L D Lᵀ, row by row, upper triangle (both sides are symmetric)
    let mut product_ok = false;
    if perm_ok && l_ok && d_ok {
        match compare_product(&m, &inv, &c.permutation, &l_rows, &l_cols, &c.d, &block_of) {
            Ok(()) => product_ok = true,
            Err(e) => failures.push(e),
        }
    }

    // --- inertia
    if d_ok && counted != c.inertia {
        failures.push(format!(
            "claimed inertia {} but the blocks of D give {counted}",
            c.inertia
        ));
    }
    failures.extend(theorem_failure(n, d, c.inertia));
    let summary = if product_ok {
        format!(
            "CdV certificate, n = {n}, d = {d}: M symmetric ({nnz_m} nonzeros), \
             P M Pᵀ = L D Lᵀ exactly ({nnz_l} nonzeros below the diagonal of L, {} blocks), \
             inertia {counted} as claimed{mv_note}, CdV inertia (1, d, n − d − 1) holds{}",
            c.d.len(),
            if c.vertices.is_none() {
                " (no vertices given: M V = 0 not checked)"
            } else {
                ""
            }
        )
    } else {
        String::new()
    };
    (summary, failures)
}

/// Compare `P M Pᵀ` with `L D Lᵀ` on and above the diagonal, row by row. Row `i` of
/// `L D` is formed sparsely, then `(L D Lᵀ)_{ik} = Σ_j (L D)_{ij} L_{kj}` is accumulated
/// over the columns `j` of `L` for `k ≥ i`. The work is about `Σ_j nnz(column j)²/2`.
#[allow(clippy::too_many_arguments)]
fn compare_product(
    m: &Rows,
    inv: &[usize],
    perm: &[usize],
    l_rows: &Rows,
    l_cols: &Rows,
    blocks: &[(usize, Block)],
    block_of: &[usize],
) -> Result<(), String> {
    let n = m.len();
    let mut acc: Vec<BigRational> = vec![BigRational::zero(); n];
    let mut touched: Vec<usize> = Vec::new();
    let mut mark = vec![false; n];
    let mut ld: Vec<(usize, BigRational)> = Vec::new();
    for i in 0..n {
        // row i of L D: (L D)_{ij} = Σ_{m in block(j)} L_{im} D_{mj}
        ld.clear();
        for (mcol, lim) in &l_rows[i] {
            let (start, b) = &blocks[block_of[*mcol]];
            for s in 0..b.size() {
                let j = start + s;
                let v = lim * b.at(mcol - start, s);
                // entries of the current block are the last (at most two) of `ld`
                match ld.iter_mut().rev().take(2).find(|e| e.0 == j) {
                    Some(e) => e.1 += v,
                    None => ld.push((j, v)),
                }
            }
        }
        for (j, u) in &ld {
            if u.is_zero() {
                continue;
            }
            let col = &l_cols[*j];
            let from = col.partition_point(|e| e.0 < i);
            for (k, lkj) in &col[from..] {
                if !mark[*k] {
                    mark[*k] = true;
                    touched.push(*k);
                }
                acc[*k] += u * lkj;
            }
        }
        // compare with row i of P M Pᵀ: entry (i, k) is M[perm[i]][perm[k]]
        for (c, v) in &m[perm[i]] {
            let k = inv[*c];
            if k < i {
                continue;
            }
            if acc[k] != *v {
                return Err(mismatch(i, k, perm, v, &acc[k]));
            }
            mark[k] = false; // matched
        }
        for &k in &touched {
            if mark[k] && !acc[k].is_zero() {
                return Err(mismatch(i, k, perm, &BigRational::zero(), &acc[k]));
            }
            mark[k] = false;
            acc[k] = BigRational::zero();
        }
        touched.clear();
    }
    Ok(())
}

fn mismatch(i: usize, k: usize, perm: &[usize], pm: &BigRational, ldl: &BigRational) -> String {
    format!(
        "P M Pᵀ ≠ L D Lᵀ at permuted ({i}, {k}) = M[{}][{}]: M has {}, L D Lᵀ gives {}",
        perm[i],
        perm[k],
        show(pm),
        show(ldl)
    )
}

/// The first pair with `M_ij ≠ M_ji`, in words, if any.
pub(crate) fn asymmetry(m: &Rows) -> Option<String> {
    for (i, row) in m.iter().enumerate() {
        for (j, v) in row {
            if lookup(&m[*j], i) != Some(v) {
                let other = lookup(&m[*j], i).map_or_else(|| "0".to_string(), show);
                return Some(format!(
                    "M is not symmetric: M[{i}][{j}] = {} but M[{j}][{i}] = {other}",
                    show(v)
                ));
            }
        }
    }
    None
}

/// First nonzero entry `(i, k, (M V)_{ik})`, if any. Each entry is summed as an
/// unreduced fraction (numerator and the product of the denominators): a row has few
/// terms, and skipping the gcd of every rational addition makes this several times
/// faster on CdV matrices. Only a nonzero entry is reduced, for the message.
#[allow(clippy::needless_range_loop)] // matrix indices read best as indices
pub(crate) fn mv_nonzero(m: &Rows, vs: &[Vec<BigRational>]) -> Option<(usize, usize, BigRational)> {
    let d = vs.first().map_or(0, Vec::len);
    for (i, row) in m.iter().enumerate() {
        for k in 0..d {
            let mut num = BigInt::zero();
            let mut den = BigInt::one();
            for (j, v) in row {
                let x = &vs[*j][k];
                if x.is_zero() {
                    continue;
                }
                let (tn, td) = (v.numer() * x.numer(), v.denom() * x.denom());
                if td == den {
                    num += tn;
                } else {
                    num = num * &td + tn * &den;
                    den *= td;
                }
            }
            if !num.is_zero() {
                return Some((i, k, BigRational::new(num, den)));
            }
        }
    }
    None
}

/// Rank of a list of rows, by exact Gaussian elimination (cost `O(rows · cols²)`).
pub fn rank(rows: &[Vec<BigRational>]) -> usize {
    let cols = rows.first().map_or(0, Vec::len);
    let mut basis: Vec<(usize, Vec<BigRational>)> = Vec::new(); // (pivot column, row)
    for r in rows {
        let mut r = r.clone();
        for (p, b) in &basis {
            if !r[*p].is_zero() {
                let f = &r[*p] / &b[*p];
                for (x, y) in r.iter_mut().zip(b) {
                    *x -= &f * y;
                }
            }
        }
        if let Some(p) = r.iter().position(|x| !x.is_zero()) {
            basis.push((p, r));
            if basis.len() == cols {
                break;
            }
        }
    }
    basis.len()
}

/// The distinct indices of a list (used by tests and the coords check).
pub fn distinct(xs: &[usize]) -> bool {
    let mut seen = HashSet::new();
    xs.iter().all(|x| seen.insert(*x))
}

#[cfg(test)]
pub(crate) mod tests {
    //! Hand-made certificates. Provenance of every expected value is stated; the
    //! factorizations are produced by `ldl`, a dense textbook elimination written here for
    //! the tests (not polardual's), and are re-checked by the code under test.
    use super::*;
    use crate::check_value;
    use crate::json::parse_rational;
    use serde_json::json;

    fn q(p: i64, r: i64) -> BigRational {
        BigRational::new(p.into(), r.into())
    }

    /// Symmetric elimination over Q: a nonzero diagonal pivot if one remains (1×1),
    /// else a nonzero off-diagonal pair (2×2 block with zero diagonal, det < 0), else the
    /// rest is zero. Returns (permutation, strictly lower L entries, blocks).
    #[allow(clippy::type_complexity, clippy::needless_range_loop)]
    fn ldl(
        a: &[Vec<BigRational>],
    ) -> (
        Vec<usize>,
        Vec<(usize, usize, BigRational)>,
        Vec<(usize, Block)>,
    ) {
        let n = a.len();
        let mut perm: Vec<usize> = (0..n).collect();
        let mut s = a.to_vec(); // the working (permuted) matrix, Schur complements below
        let mut l = vec![vec![BigRational::zero(); n]; n];
        let mut blocks = Vec::new();
        let swap = |s: &mut Vec<Vec<BigRational>>,
                    l: &mut Vec<Vec<BigRational>>,
                    perm: &mut Vec<usize>,
                    i: usize,
                    j: usize| {
            s.swap(i, j);
            for row in s.iter_mut() {
                row.swap(i, j);
            }
            l.swap(i, j); // only the already computed columns (< current k) are nonzero
            perm.swap(i, j);
        };
        let mut k = 0;
        while k < n {
            if let Some(p) = (k..n).find(|&p| !s[p][p].is_zero()) {
                swap(&mut s, &mut l, &mut perm, k, p);
                let a = s[k][k].clone();
                for i in k + 1..n {
                    l[i][k] = &s[i][k] / &a;
                }
                for i in k + 1..n {
                    for j in k + 1..n {
                        let t = &l[i][k] * &s[k][j];
                        s[i][j] -= t;
                    }
                }
                blocks.push((k, Block::One(a)));
                k += 1;
            } else if let Some((p, r)) = (k..n)
                .flat_map(|p| (p + 1..n).map(move |r| (p, r)))
                .find(|&(p, r)| !s[p][r].is_zero())
            {
                swap(&mut s, &mut l, &mut perm, k, p);
                swap(&mut s, &mut l, &mut perm, k + 1, r);
                let (a, b, c) = (
                    s[k][k].clone(),
                    s[k][k + 1].clone(),
                    s[k + 1][k + 1].clone(),
                );
                let det = &a * &c - &b * &b;
                for i in k + 2..n {
                    // [l_ik, l_i,k+1] = [s_ik, s_i,k+1] · inverse([[a,b],[b,c]])
                    let (x, y) = (s[i][k].clone(), s[i][k + 1].clone());
                    l[i][k] = (&x * &c - &y * &b) / &det;
                    l[i][k + 1] = (&y * &a - &x * &b) / &det;
                }
                for i in k + 2..n {
                    for j in k + 2..n {
                        let t = &l[i][k] * &s[k][j] + &l[i][k + 1] * &s[k + 1][j];
                        s[i][j] -= t;
                    }
                }
                blocks.push((k, Block::Two(a, b, c)));
                k += 2;
            } else {
                for r in k..n {
                    blocks.push((r, Block::One(BigRational::zero())));
                }
                k = n;
            }
        }
        let mut entries = Vec::new();
        for (i, row) in l.iter().enumerate() {
            for (j, v) in row.iter().enumerate().take(i) {
                if !v.is_zero() {
                    entries.push((i, j, v.clone()));
                }
            }
        }
        (perm, entries, blocks)
    }

    fn s(x: &BigRational) -> Value {
        Value::String(show(x))
    }

    /// The certificate document of a dense symmetric matrix, factorized by `ldl`.
    fn certificate(
        d: usize,
        vertices: Option<&[Vec<BigRational>]>,
        m: &[Vec<BigRational>],
        inertia: (usize, usize, usize),
    ) -> Value {
        let (perm, l, blocks) = ldl(m);
        let mut matrix = Vec::new();
        for (i, row) in m.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                if !v.is_zero() {
                    matrix.push(json!([i, j, s(v)]));
                }
            }
        }
        let mut doc = json!({
            "format": crate::CDV_FORMAT,
            "dimension": d,
            "n": m.len(),
            "matrix": matrix,
            "permutation": perm,
            "l": l.iter().map(|(i, j, v)| json!([i, j, s(v)])).collect::<Vec<_>>(),
            "d": blocks.iter().map(|(start, b)| match b {
                Block::One(a) => json!({"start": start, "entries": [s(a)]}),
                Block::Two(a, b, c) => json!({"start": start, "entries": [s(a), s(b), s(c)]}),
            }).collect::<Vec<_>>(),
            "inertia": {"positive": inertia.0, "zero": inertia.1, "negative": inertia.2},
        });
        if let Some(v) = vertices {
            doc["vertices"] = json!(v
                .iter()
                .map(|r| r.iter().map(s).collect::<Vec<_>>())
                .collect::<Vec<_>>());
        }
        doc
    }

    /// The cube [−1,1]³ in binary order (vertex k has coordinate t equal to +1 iff bit t
    /// of k is set) and its CdV matrix (A − I)/4 from MATH.md's reference values: edges
    /// join vertices differing in one bit. The eigenvalues of the 3-cube's adjacency A
    /// are 3, 1 (×3), −1 (×3), −3, so (A − I)/4 has 1/2, 0 (×3), −1/2 (×3), −1: inertia
    /// (1, 3, 4).
    pub(crate) fn cube() -> (Vec<Vec<BigRational>>, Vec<Vec<BigRational>>) {
        let v: Vec<Vec<BigRational>> = (0..8)
            .map(|k| {
                (0..3)
                    .map(|t| q(if k >> t & 1 == 1 { 1 } else { -1 }, 1))
                    .collect()
            })
            .collect();
        let m = (0..8)
            .map(|i: usize| {
                (0..8)
                    .map(|j: usize| match (i ^ j).count_ones() {
                        0 => q(-1, 4),
                        1 => q(1, 4),
                        _ => q(0, 1),
                    })
                    .collect()
            })
            .collect();
        (v, m)
    }

    /// The square (1,−1), (1,1), (−1,1), (−1,−1), counter-clockwise around 0. By the
    /// paper's 2D closed form M_{i,i±1} = 1/Det[v_i, v_{i+1}] = 1/2 and
    /// M_ii = −Det[v_{i−1}, v_{i+1}]/(2·2) = 0 (v_{i−1} = −v_{i+1}); so M = C₄/2 with C₄
    /// the 4-cycle, eigenvalues 1, 0, 0, −1: inertia (1, 2, 1).
    fn square() -> (Vec<Vec<BigRational>>, Vec<Vec<BigRational>>) {
        let v = [(1, -1), (1, 1), (-1, 1), (-1, -1)]
            .iter()
            .map(|&(a, b)| vec![q(a, 1), q(b, 1)])
            .collect();
        let m = (0..4)
            .map(|i: usize| {
                (0..4)
                    .map(|j: usize| {
                        if (i + 4 - j) % 4 == 1 || (j + 4 - i) % 4 == 1 {
                            q(1, 2)
                        } else {
                            q(0, 1)
                        }
                    })
                    .collect()
            })
            .collect();
        (v, m)
    }

    fn run(doc: &Value) -> Outcome {
        check_value(doc).expect("readable")
    }

    fn failures_mention(doc: &Value, what: &str) {
        let o = run(doc);
        assert!(!o.ok(), "tampered certificate accepted");
        assert!(
            o.failures.iter().any(|f| f.contains(what)),
            "no failure mentions {what:?}: {:?}",
            o.failures
        );
    }

    #[test]
    fn two_by_two_swap_matrix() {
        // [[0,1],[1,0]] = L D Lᵀ with L = I, D one 2×2 block (no diagonal pivot exists);
        // eigenvalues ±1: inertia (1, 0, 1). With d = 0 the CdV pattern (1, d, n − d − 1)
        // is (1, 0, 1), so the whole certificate holds; with d = 1 only the theorem fails.
        let m = vec![vec![q(0, 1), q(1, 1)], vec![q(1, 1), q(0, 1)]];
        let doc = certificate(0, None, &m, (1, 0, 1));
        assert_eq!(doc["d"], json!([{"start": 0, "entries": ["0", "1", "0"]}]));
        assert_eq!(doc["l"], json!([]));
        let o = run(&doc);
        assert!(o.ok(), "{:?}", o.failures);
        // the same matrix claimed as a 1-dimensional CdV matrix: inertia right, theorem not
        let mut doc1 = doc.clone();
        doc1["dimension"] = json!(1);
        failures_mention(&doc1, "CdV inertia theorem");
        assert_eq!(run(&doc1).failures.len(), 1);
    }

    #[test]
    fn block_inertia_rules() {
        // sign rules, each against the eigenvalues of the block
        let one = |a| Block::One(q(a, 1)).inertia();
        let two = |a, b, c| Block::Two(q(a, 1), q(b, 1), q(c, 1)).inertia();
        let i = |p, z, n| Inertia {
            positive: p,
            zero: z,
            negative: n,
        };
        assert_eq!(one(3), i(1, 0, 0));
        assert_eq!(one(0), i(0, 1, 0));
        assert_eq!(one(-2), i(0, 0, 1));
        assert_eq!(two(0, 1, 0), i(1, 0, 1)); // eigenvalues ±1
        assert_eq!(two(2, 1, 2), i(2, 0, 0)); // 3, 1
        assert_eq!(two(-2, 1, -2), i(0, 0, 2)); // −1, −3
        assert_eq!(two(1, 1, 1), i(1, 1, 0)); // 2, 0
        assert_eq!(two(-1, 1, -1), i(0, 1, 1)); // 0, −2
        assert_eq!(two(0, 0, 0), i(0, 2, 0));
    }

    #[test]
    fn cube_certificate_holds() {
        let (v, m) = cube();
        let doc = certificate(3, Some(&v), &m, (1, 3, 4));
        let o = run(&doc);
        assert!(o.ok(), "{:?}", o.failures);
        assert!(o.summary.contains("M V = 0"), "{}", o.summary);
        // without vertices it still holds, and says M V = 0 was not checked
        let mut nv = doc.clone();
        nv.as_object_mut().unwrap().remove("vertices");
        let o = run(&nv);
        assert!(o.ok() && o.summary.contains("not checked"), "{o:?}");
    }

    #[test]
    fn octahedron_needs_two_by_two_pivots_and_a_permutation() {
        // Octahedron ±e_k in the order e1, −e1, e2, −e2, e3, −e3; MATH.md: M = A, the
        // adjacency (all pairs but antipodes), eigenvalues 4, 0 (×3), −2 (×2): inertia
        // (1, 3, 2). The diagonal is 0, so elimination must use 2×2 pivots.
        let v: Vec<Vec<BigRational>> = (0..6)
            .map(|k| {
                (0..3)
                    .map(|t| {
                        q(
                            if t == k / 2 {
                                1 - 2 * (k as i64 % 2)
                            } else {
                                0
                            },
                            1,
                        )
                    })
                    .collect()
            })
            .collect();
        let m: Vec<Vec<BigRational>> = (0..6)
            .map(|i: usize| {
                (0..6)
                    .map(|j: usize| q(i64::from(i / 2 != j / 2), 1))
                    .collect()
            })
            .collect();
        let doc = certificate(3, Some(&v), &m, (1, 3, 2));
        let blocks = doc["d"].as_array().unwrap();
        assert!(blocks
            .iter()
            .any(|b| b["entries"].as_array().unwrap().len() == 3));
        assert_ne!(doc["permutation"], json!([0, 1, 2, 3, 4, 5]));
        let o = run(&doc);
        assert!(o.ok(), "{:?}", o.failures);
        // a wrong permutation (two rows exchanged) breaks the product
        let mut bad = doc.clone();
        let p = bad["permutation"].as_array_mut().unwrap();
        p.swap(0, 5);
        failures_mention(&bad, "P M Pᵀ ≠ L D Lᵀ");
    }

    #[test]
    fn square_certificate_holds() {
        let (v, m) = square();
        let doc = certificate(2, Some(&v), &m, (1, 2, 1));
        let o = run(&doc);
        assert!(o.ok(), "{:?}", o.failures);
    }

    #[test]
    fn changed_l_entry_fails() {
        let (v, m) = cube();
        let mut doc = certificate(3, Some(&v), &m, (1, 3, 4));
        let l = doc["l"].as_array_mut().unwrap();
        assert!(!l.is_empty());
        let old = parse_rational(l[0][2].as_str().unwrap()).unwrap();
        l[0][2] = s(&(old + q(1, 7)));
        failures_mention(&doc, "P M Pᵀ ≠ L D Lᵀ");
    }

    #[test]
    fn dropped_l_entry_and_extra_l_entry_fail() {
        let (v, m) = cube();
        let good = certificate(3, Some(&v), &m, (1, 3, 4));
        let mut doc = good.clone();
        doc["l"].as_array_mut().unwrap().pop();
        failures_mention(&doc, "P M Pᵀ ≠ L D Lᵀ");
        let mut doc = good.clone();
        doc["l"].as_array_mut().unwrap().push(json!([7, 0, "1/3"]));
        // (7, 0) may already be present: then it is a duplicate, otherwise a wrong product
        let o = run(&doc);
        assert!(!o.ok());
        let mut doc = good;
        doc["l"].as_array_mut().unwrap().push(json!([0, 5, "1"]));
        failures_mention(&doc, "not strictly lower");
    }

    #[test]
    fn changed_d_entry_fails() {
        let (v, m) = cube();
        let mut doc = certificate(3, Some(&v), &m, (1, 3, 4));
        doc["d"][0]["entries"][0] = json!("17");
        failures_mention(&doc, "P M Pᵀ ≠ L D Lᵀ");
    }

    #[test]
    fn wrong_inertia_claim_fails() {
        let (v, m) = cube();
        let doc = certificate(3, Some(&v), &m, (2, 2, 4));
        failures_mention(&doc, "claimed inertia (+2, 0×2, −4)");
    }

    #[test]
    fn mv_nonzero_fails() {
        // a vertex moved: the factorization is still right, M V is not 0
        let (mut v, m) = cube();
        v[0][0] = q(-2, 1);
        let doc = certificate(3, Some(&v), &m, (1, 3, 4));
        failures_mention(&doc, "M V ≠ 0");
        assert_eq!(run(&doc).failures.len(), 1);
    }

    #[test]
    fn asymmetric_matrix_fails() {
        let (v, m) = cube();
        let mut doc = certificate(3, Some(&v), &m, (1, 3, 4));
        let e = doc["matrix"].as_array_mut().unwrap();
        let k = e
            .iter()
            .position(|t| t[0] == json!(0) && t[1] == json!(1))
            .unwrap();
        e[k][2] = json!("1/3");
        failures_mention(&doc, "not symmetric");
    }

    #[test]
    fn non_cdv_inertia_fails_the_theorem_only() {
        // diag(1, 1, −1) is its own factorization (P = L = I, D = three 1×1 blocks);
        // inertia (2, 0, 1) is right, but a d = 1 CdV matrix on 3 vertices needs (1, 1, 1)
        let m = vec![
            vec![q(1, 1), q(0, 1), q(0, 1)],
            vec![q(0, 1), q(1, 1), q(0, 1)],
            vec![q(0, 1), q(0, 1), q(-1, 1)],
        ];
        let doc = certificate(1, None, &m, (2, 0, 1));
        let o = run(&doc);
        assert_eq!(o.failures.len(), 1, "{:?}", o.failures);
        assert!(o.failures[0].contains("CdV inertia theorem"));
    }

    #[test]
    fn structural_faults_fail() {
        let (v, m) = cube();
        let good = certificate(3, Some(&v), &m, (1, 3, 4));
        let mut doc = good.clone();
        doc["permutation"][0] = doc["permutation"][1].clone();
        failures_mention(&doc, "not a permutation");
        let mut doc = good.clone();
        doc["d"].as_array_mut().unwrap().pop();
        failures_mention(&doc, "cover");
        let mut doc = good.clone();
        doc["d"][1]["start"] = json!(5);
        failures_mention(&doc, "do not tile");
        let mut doc = good.clone();
        doc["matrix"]
            .as_array_mut()
            .unwrap()
            .push(json!([8, 0, "1"]));
        failures_mention(&doc, "outside");
        let mut doc = good;
        let first = doc["matrix"][0].clone();
        doc["matrix"].as_array_mut().unwrap().push(first);
        failures_mention(&doc, "given twice");
    }

    #[test]
    fn l_inside_a_two_by_two_block_fails() {
        let m = vec![vec![q(0, 1), q(1, 1)], vec![q(1, 1), q(0, 1)]];
        let mut doc = certificate(0, None, &m, (1, 0, 1));
        doc["l"] = json!([[1, 0, "2"]]);
        failures_mention(&doc, "inside the 2×2 block");
    }

    #[test]
    fn malformed_certificates_are_errors() {
        let (v, m) = cube();
        let good = certificate(3, Some(&v), &m, (1, 3, 4));
        let mut doc = good.clone();
        doc["matrix"][0][2] = json!(0.25);
        let e = check_value(&doc).unwrap_err();
        assert!(
            e.0.contains("matrix[0][2]") && e.0.contains("JSON number"),
            "{e}"
        );
        let mut doc = good.clone();
        doc["l"][0][2] = json!("2/4");
        assert!(check_value(&doc).unwrap_err().0.contains("lowest terms"));
        let mut doc = good.clone();
        doc.as_object_mut().unwrap().remove("inertia");
        assert!(check_value(&doc).unwrap_err().0.contains("\"inertia\""));
        let mut doc = good.clone();
        doc["d"][0]["entries"] = json!(["1", "2"]);
        assert!(check_value(&doc).is_err());
        let mut doc = good;
        doc["format"] = json!("polardual-cdv-certificate-9");
        assert!(check_value(&doc).unwrap_err().0.contains("unknown format"));
    }

    #[test]
    fn large_sparse_certificate_is_checked_quickly() {
        // n = 10 000: L bidiagonal (L_{i,i−1} = 1/i), D alternating 1×1 and 2×2 blocks;
        // M = L D Lᵀ is formed here entry by entry from the definition (banded, width 2).
        let n = 10_000usize;
        let mut blocks = Vec::new();
        let mut k = 0;
        while k < n {
            if k % 3 == 0 && k + 1 < n {
                blocks.push((k, Block::Two(q(1, 1), q(2, 1), q(-1, 3))));
                k += 2;
            } else {
                blocks.push((k, Block::One(q(if k % 2 == 0 { 2 } else { -5 }, 7))));
                k += 1;
            }
        }
        let mut dm = vec![
            [
                BigRational::zero(),
                BigRational::zero(),
                BigRational::zero()
            ];
            n
        ]; // D[i][i−1], D[i][i], D[i][i+1]
        for (start, b) in &blocks {
            match b {
                Block::One(a) => dm[*start][1] = a.clone(),
                Block::Two(a, bb, c) => {
                    dm[*start][1] = a.clone();
                    dm[*start][2] = bb.clone();
                    dm[start + 1][0] = bb.clone();
                    dm[start + 1][1] = c.clone();
                }
            }
        }
        let lv = |i: usize, j: usize| -> BigRational {
            if i == j {
                q(1, 1)
            } else if i == j + 1
                && !matches!(blocks.iter().find(|b| b.0 == j), Some((_, Block::Two(..))))
            {
                q(1, i as i64)
            } else {
                q(0, 1)
            }
        };
        let dv = |i: usize, j: usize| -> BigRational {
            if i == j {
                dm[i][1].clone()
            } else if j + 1 == i {
                dm[i][0].clone()
            } else if i + 1 == j {
                dm[i][2].clone()
            } else {
                q(0, 1)
            }
        };
        let mut matrix = Vec::new();
        let mut l = Vec::new();
        for i in 0..n {
            if i > 0 && !lv(i, i - 1).is_zero() {
                l.push(json!([i, i - 1, s(&lv(i, i - 1))]));
            }
            for j in i.saturating_sub(3)..(i + 4).min(n) {
                // (L D Lᵀ)_ij = Σ_{a,b} L_ia D_ab L_jb, L_ia ≠ 0 only for a ∈ {i−1, i}
                let mut t = BigRational::zero();
                for a in i.saturating_sub(1)..=i {
                    for b in j.saturating_sub(1)..=j {
                        t += lv(i, a) * dv(a, b) * lv(j, b);
                    }
                }
                if !t.is_zero() {
                    matrix.push(json!([i, j, s(&t)]));
                }
            }
        }
        let counted = blocks.iter().fold(Inertia::default(), |mut acc, (_, b)| {
            let i = b.inertia();
            acc.positive += i.positive;
            acc.zero += i.zero;
            acc.negative += i.negative;
            acc
        });
        let doc = json!({
            "format": crate::CDV_FORMAT, "dimension": 3, "n": n, "matrix": matrix,
            "permutation": (0..n).collect::<Vec<_>>(), "l": l,
            "d": blocks.iter().map(|(start, b)| match b {
                Block::One(a) => json!({"start": start, "entries": [s(a)]}),
                Block::Two(a, b, c) => json!({"start": start, "entries": [s(a), s(b), s(c)]}),
            }).collect::<Vec<_>>(),
            "inertia": {"positive": counted.positive, "zero": counted.zero, "negative": counted.negative},
        });
        let t = std::time::Instant::now();
        let o = run(&doc);
        // the factorization and the inertia check out; it is no CdV matrix
        assert_eq!(
            o.failures.len(),
            1,
            "{:?}",
            &o.failures[..o.failures.len().min(3)]
        );
        assert!(o.failures[0].contains("CdV inertia theorem"));
        assert!(t.elapsed().as_secs() < 30, "took {:?}", t.elapsed());
    }
}

#[cfg(test)]
mod timing {
    //! `cargo test --release -- --ignored banded`: a certificate of the size the brief
    //! names (n = 10 000, 300 000 nonzeros below the diagonal of L), checked once.
    use serde_json::json;

    #[test]
    #[ignore = "timing: a few seconds in release mode"]
    fn banded_300k() {
        let (n, w) = (10_000usize, 30usize);
        // L_ij = ((i + 2j) mod 5) − 2 for 0 < i − j ≤ w (zeros skipped), D = diag(±1, ±2)
        let lij = |i: usize, j: usize| -> i64 {
            if i == j {
                1
            } else if j < i && i - j <= w {
                ((i + 2 * j) % 5) as i64 - 2
            } else {
                0
            }
        };
        let dj = |j: usize| -> i64 { [1, -1, 2, -2][j % 4] };
        let mut matrix = Vec::new();
        let mut l = Vec::new();
        for i in 0..n {
            for j in i.saturating_sub(w)..i {
                if lij(i, j) != 0 {
                    l.push(json!([i, j, lij(i, j).to_string()]));
                }
            }
            for k in i.saturating_sub(w)..(i + w + 1).min(n) {
                // (L D Lᵀ)_ik = Σ_j L_ij D_j L_kj over j ≤ min(i, k)
                let lo = i.max(k).saturating_sub(w);
                let t: i64 = (lo..=i.min(k)).map(|j| lij(i, j) * dj(j) * lij(k, j)).sum();
                if t != 0 {
                    matrix.push(json!([i, k, t.to_string()]));
                }
            }
        }
        let doc = json!({
            "format": crate::CDV_FORMAT, "dimension": 3, "n": n, "matrix": matrix,
            "permutation": (0..n).collect::<Vec<_>>(), "l": l,
            "d": (0..n).map(|j| json!({"start": j, "entries": [dj(j).to_string()]})).collect::<Vec<_>>(),
            "inertia": {"positive": n / 2, "zero": 0, "negative": n / 2},
        });
        let t = std::time::Instant::now();
        let o = crate::check_value(&doc).unwrap();
        eprintln!(
            "nnz(L) = {}, checked in {:?}",
            doc["l"].as_array().unwrap().len(),
            t.elapsed()
        );
        assert_eq!(o.failures.len(), 1, "{:?}", o.failures);
        assert!(o.failures[0].contains("CdV inertia theorem"));
    }
}
