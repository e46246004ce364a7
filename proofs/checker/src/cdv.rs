//! CdV inertia certificates: `P M Pᵀ = L D Lᵀ` re-multiplied sparsely and exactly,
//! the inertia recounted from the pivot blocks of `D` (Sylvester's law of inertia),
//! `M V = 0`, and the Colin de Verdière inertia `(1, d, n − d − 1)`.

use crate::json::{self, show, Malformed, Read};
use crate::{Kind, Outcome};
use num_rational::BigRational;
use num_traits::Zero;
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
    let io = json::object(json::field(o, "inertia", "document")?, "inertia")?;
    let count = |name: &str| -> Read<usize> {
        json::index(
            json::field(io, name, "inertia")?,
            &format!("inertia.{name}"),
        )
    };
    let inertia = Inertia {
        positive: count("positive")?,
        zero: count("zero")?,
        negative: count("negative")?,
    };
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
type Rows = Vec<Vec<(usize, BigRational)>>;

fn by_rows(n: usize, entries: &[(usize, usize, BigRational)], what: &str) -> Result<Rows, String> {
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

fn lookup(row: &[(usize, BigRational)], j: usize) -> Option<&BigRational> {
    row.binary_search_by_key(&j, |e| e.0)
        .ok()
        .map(|k| &row[k].1)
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
    'sym: for (i, row) in m.iter().enumerate() {
        for (j, v) in row {
            if lookup(&m[*j], i) != Some(v) {
                let other = lookup(&m[*j], i).map_or_else(|| "0".to_string(), show);
                failures.push(format!(
                    "M is not symmetric: M[{i}][{j}] = {} but M[{j}][{i}] = {other}",
                    show(v)
                ));
                break 'sym;
            }
        }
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
    let cdv = Inertia {
        positive: 1,
        zero: d,
        negative: n.saturating_sub(d + 1),
    };
    let theorem = n > d && c.inertia == cdv;
    if !theorem {
        failures.push(format!(
            "the CdV inertia theorem predicts (+1, 0×{d}, −{}) for n = {n}, d = {d}; the certificate claims {}",
            n.saturating_sub(d + 1),
            c.inertia
        ));
    }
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

/// First nonzero entry `(i, k, (M V)_{ik})`, if any.
#[allow(clippy::needless_range_loop)] // matrix indices read best as indices
fn mv_nonzero(m: &Rows, vs: &[Vec<BigRational>]) -> Option<(usize, usize, BigRational)> {
    let d = vs.first().map_or(0, Vec::len);
    for (i, row) in m.iter().enumerate() {
        for k in 0..d {
            let s = row
                .iter()
                .fold(BigRational::zero(), |a, (j, v)| a + v * &vs[*j][k]);
            if !s.is_zero() {
                return Some((i, k, s));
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
