//! The exact convex hull of points in any dimension `d ≥ 2` by randomized incremental
//! construction (beneath–beyond with a conflict graph).
//!
//! Everything happens in the homogeneous space `R^D`, `D = d + 1`: every point is the
//! primitive integer row `g = (t, t·x)`, `t > 0`, that [`super::dd`] builds, and every facet
//! hyperplane a primitive integer row `h` with `h·g ≥ 0` on the hull (`h = (b, −a)` is the
//! facet `a·y ≤ b`). The only predicate is the sign of `h·g`.
//!
//! **The boundary as a triangulation.** The hull's boundary is kept as a simplicial
//! complex: `d` generators per simplex and, across each ridge, its neighbour. Inserting a
//! point `p` removes the simplices `p` sees *strictly* (`h·p < 0`) and joins `p` to each
//! ridge of the horizon (between a removed and a kept simplex). A simplex whose hyperplane
//! contains `p` (`h·p = 0`) is kept, so points on the hyperplane of a facet extend that
//! facet by new simplices in the same hyperplane: the complex stays a triangulation of the
//! boundary (the placing triangulation), every simplex non-degenerate (`p` is strictly
//! beyond the removed simplex through the ridge), and no perturbation is needed. At the
//! end the simplices with the same primitive hyperplane are merged into one facet.
//!
//! **Conflicts.** Each point not yet inserted keeps one simplex it sees strictly; each
//! simplex the list of those points. When simplices are removed, their points are
//! re-tested against the new simplices only: a point outside the new hull sees one of them
//! (the new part of the boundary separates it from the removed simplex it saw). A point that
//! sees no new simplex is inside; if it lies on the hyperplane of one it is kept as a
//! *coplanar* point of that simplex (it lies on that facet of the current hull), and
//! re-tested the same way when the simplex goes. Points are inserted in a biased
//! randomized order (random rounds of doubling size, each in the caller's order, fixed
//! seed), so the expected work in 3D is `O(n log n)` predicates with good locality.
//!
//! **Incidences.** A generator is on a final facet iff it is a vertex of one of its
//! simplices (a triangulation vertex on a facet lies in its star, which meets the facet's
//! relative interior), or, for a coplanar point, iff the facet is reachable from the facet
//! it was kept on through adjacent facets that contain it (the facets through a face are
//! connected by ridges through it). No pass over all pairs of points and facets.
//!
//! **Predicates.** Rows are kept as `i128` when they fit (the cofactors and dot products
//! are evaluated with overflow checks), otherwise as [`ExactInt`]; a dot product that
//! cannot be done in `i128` is first decided by a floating-point filter with a static
//! error bound and evaluated exactly only when the filter cannot decide.

use super::{Limits, PolytopeError};
use crate::linalg::{cofactor_vector_int, rank_int_of};
use crate::progress::Progress;
use crate::scalar::{make_primitive, primitive_integer_vector, ExactInt, ExactScalar};
use std::cell::OnceCell;
use std::cmp::Ordering;

/// The stage name of the incremental hull's progress reports (`done` of `total` points
/// inserted).
pub const INCREMENTAL_STAGE: &str = "incremental hull";

/// Facets as primitive rows with the ascending indices of the generators on each.
pub(crate) type FacetData<I> = Vec<(Vec<I>, Vec<usize>)>;

/// No simplex (a point that is inserted, inside, or coplanar).
const NONE: u32 = u32::MAX;

/// A primitive integer row, as `i128` when it fits, with its nearest doubles.
struct Row<I> {
    small: Option<Vec<i128>>,
    big: OnceCell<Vec<I>>,
    approx: Vec<f64>,
    /// The number of 64-bit limbs of the largest entry (for the work budget).
    limbs: u64,
}

fn i128_to_int<I: ExactInt>(v: i128) -> I {
    // every backend converts an i128 natively
    I::from_i128(v)
}

fn int_to_i128<I: ExactInt>(x: &I) -> Option<i128> {
    if x.bit_length() <= 53 {
        return Some(x.to_f64() as i128);
    }
    if x.bit_length() > 126 {
        return None;
    }
    x.to_i128()
}

impl<I: ExactInt> Row<I> {
    fn from_big(v: Vec<I>) -> Self {
        let small: Option<Vec<i128>> = v.iter().map(int_to_i128).collect();
        let approx = v.iter().map(ExactInt::to_f64).collect();
        let limbs = v.iter().map(ExactInt::bit_length).max().unwrap_or(0) / 64 + 1;
        let big = OnceCell::new();
        let _ = big.set(v);
        Row {
            small,
            big,
            approx,
            limbs,
        }
    }
    /// The row of `v`, without a copy of its big integers when every entry fits in
    /// `i128` (they are rebuilt on demand).
    fn of(v: &[I]) -> Self {
        match v.iter().map(int_to_i128).collect::<Option<Vec<i128>>>() {
            Some(s) => Self::from_small(s),
            None => Self::from_big(v.to_vec()),
        }
    }
    fn from_small(v: Vec<i128>) -> Self {
        let approx = v.iter().map(|&x| x as f64).collect();
        let bits = v
            .iter()
            .map(|x| 128 - x.unsigned_abs().leading_zeros())
            .max()
            .unwrap_or(0);
        Row {
            small: Some(v),
            big: OnceCell::new(),
            approx,
            limbs: u64::from(bits) / 64 + 1,
        }
    }
    fn big(&self) -> &[I] {
        self.big.get_or_init(|| {
            self.small
                .as_ref()
                .map(|s| s.iter().map(|&x| i128_to_int(x)).collect())
                .unwrap_or_default()
        })
    }
}

/// The sign of `h·g` from the nearest doubles of the rows, when a static error bound
/// decides it (`None` otherwise).
///
/// `|fl(Σ h̃ g̃) − Σ h g| ≤ (D + 2.1)·2^-53·Σ|h̃ g̃|` for entries rounded to nearest (two
/// roundings per product, `D − 1` additions); the bound taken is twice that, on the
/// computed sum of magnitudes. Infinite or NaN sums are left undecided.
fn filter(h: &[f64], g: &[f64]) -> Option<Ordering> {
    let (mut s, mut m) = (0.0f64, 0.0f64);
    for (x, y) in h.iter().zip(g) {
        let p = x * y;
        s += p;
        m += p.abs();
    }
    if !(s.is_finite() && m.is_finite()) {
        return None;
    }
    if m == 0.0 {
        // every product is 0, so one factor of each is (a nonzero integer never rounds
        // to 0)
        return Some(Ordering::Equal);
    }
    let err = m * (h.len() as f64 + 4.0) * f64::EPSILON;
    if s > err {
        Some(Ordering::Greater)
    } else if s < -err {
        Some(Ordering::Less)
    } else {
        None
    }
}

/// The sign of `h·g` exactly: in `i128` with overflow checks when both rows fit, else
/// in big integers.
fn sign_exact<I: ExactInt>(h: &Row<I>, g: &Row<I>) -> Ordering {
    if let (Some(a), Some(b)) = (&h.small, &g.small) {
        let mut s: i128 = 0;
        let mut ok = true;
        for (x, y) in a.iter().zip(b) {
            match x.checked_mul(*y).and_then(|p| s.checked_add(p)) {
                Some(t) => s = t,
                None => {
                    ok = false;
                    break;
                }
            }
        }
        if ok {
            return s.cmp(&0);
        }
    }
    let mut s = I::zero();
    for (x, y) in h.big().iter().zip(g.big()) {
        s.add_mul_assign(x, y);
    }
    s.sign()
}

/// The sign of `h·g`: by the floating-point [`filter`], else exactly.
fn sign<I: ExactInt>(h: &Row<I>, g: &Row<I>) -> Ordering {
    filter(&h.approx, &g.approx).unwrap_or_else(|| sign_exact(h, g))
}

/// The determinant of a square `i128` matrix by fraction-free elimination with overflow
/// checks (`None` on overflow).
fn det_i128(a: &mut [Vec<i128>]) -> Option<i128> {
    let n = a.len();
    let mut negate = false;
    let mut prev: i128 = 1;
    for k in 0..n {
        if a[k][k] == 0 {
            let Some(p) = (k + 1..n).find(|&i| a[i][k] != 0) else {
                return Some(0);
            };
            a.swap(k, p);
            negate = !negate;
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let t = a[k][k]
                    .checked_mul(a[i][j])?
                    .checked_sub(a[i][k].checked_mul(a[k][j])?)?;
                // the exact division in 64 bits when both fit (a hardware division; the
                // 128-bit one is a library call)
                a[i][j] = match (i64::try_from(t), i64::try_from(prev)) {
                    (Ok(t), Ok(q)) if q != -1 => i128::from(t / q),
                    _ => t / prev,
                };
            }
        }
        prev = a[k][k];
    }
    let d = a[n - 1][n - 1];
    Some(if negate { d.checked_neg()? } else { d })
}

/// The most columns [`cofactor_minors`] takes (its table has `2^n` entries).
const MINORS_MAX_COLS: usize = 10;

/// The primitive cofactor vector of `D − 1` rows of length `D` in `i128` (`None` on
/// overflow), up to sign: a nonzero multiple of the hyperplane through the rows when they
/// are independent, `0` otherwise. `scratch` is reused between calls.
///
/// When every row has the same first entry `t > 0` (points with a common denominator:
/// every integer input), the hyperplane is that of the affine points `y_i / t`: with `a`
/// the cofactor vector of the `d − 1` differences `y_i − y_0` (of length `d`, orthogonal
/// to each), `(−a·y_0, t·a)` is orthogonal to every row `(t, y_i)` — one dimension less,
/// and smaller entries, than the homogeneous rows. Otherwise the rows themselves.
fn cofactor_i128(rows: &[&[i128]], scratch: &mut Vec<i128>) -> Option<Vec<i128>> {
    let dd = rows.len() + 1;
    let d = dd - 1;
    let t = rows[0][0];
    let mut out = if t > 0 && d <= MINORS_MAX_COLS && rows.iter().all(|r| r[0] == t) {
        let y0 = &rows[0][1..];
        scratch.clear();
        for r in &rows[1..] {
            for (x, x0) in r[1..].iter().zip(y0) {
                scratch.push(x.checked_sub(*x0)?);
            }
        }
        let at = scratch.len();
        let a = cofactor_minors(scratch, at, d)?;
        let mut h = Vec::with_capacity(dd);
        let mut b: i128 = 0;
        for (x, y) in a.iter().zip(y0) {
            b = b.checked_sub(x.checked_mul(*y)?)?;
        }
        h.push(b);
        for x in a {
            h.push(x.checked_mul(t)?);
        }
        h
    } else if rows.len() == 3 {
        cofactor4(rows[0], rows[1], rows[2])?
    } else if dd <= MINORS_MAX_COLS {
        scratch.clear();
        for r in rows {
            scratch.extend_from_slice(r);
        }
        let at = scratch.len();
        cofactor_minors(scratch, at, dd)?
    } else {
        cofactor_any(rows)?
    };
    make_primitive_i128(&mut out);
    Some(out)
}

/// Divides `v` by the gcd of its entries (`gcd_u128`: in 64 bits while they fit; stopping
/// at 1).
pub(crate) fn make_primitive_i128(v: &mut [i128]) {
    let mut g: u128 = 0;
    for x in v.iter() {
        g = crate::scalar::gcd_u128(g, x.unsigned_abs());
        if g == 1 {
            return;
        }
    }
    if g > 1 {
        match i64::try_from(g) {
            Ok(g64) if v.iter().all(|x| i64::try_from(*x).is_ok()) => {
                for x in v.iter_mut() {
                    *x = i128::from(*x as i64 / g64);
                }
            }
            _ => {
                let g = g as i128;
                for x in v.iter_mut() {
                    *x /= g;
                }
            }
        }
    }
}

/// The cofactor vector `c_j = (−1)^j det(rows without column j)` of the `n − 1` rows of
/// length `n` stored in `buf[..at]` (row-major), by expanding every minor along its last
/// row: the `k × k` minor of the first `k` rows on the column set `S` is
/// `Σ_{j ∈ S} ± row_{k−1}[j] · minor_{k−1}(S ∖ {j})`, so every minor on the first rows is
/// computed once (`n·2^(n−1)` products in all, no division), in a table indexed by the
/// column set kept in `buf[at..]`. `None` on overflow.
fn cofactor_minors(buf: &mut Vec<i128>, at: usize, n: usize) -> Option<Vec<i128>> {
    debug_assert!((1..=MINORS_MAX_COLS).contains(&n) && at == (n - 1) * n);
    let full = (1usize << n) - 1;
    if buf.len() < at + full {
        buf.resize(at + full, 0);
    }
    let (rows, table) = buf.split_at_mut(at);
    table[0] = 1;
    for mask in 1..full {
        let k = mask.count_ones() as usize;
        let r = &rows[(k - 1) * n..k * n];
        let mut bits = mask;
        let mut odd = (k - 1) % 2 == 1;
        let mut s: i128 = 0;
        while bits != 0 {
            let j = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let x = r[j];
            if x != 0 {
                let term = x.checked_mul(table[mask & !(1 << j)])?;
                s = if odd {
                    s.checked_sub(term)?
                } else {
                    s.checked_add(term)?
                };
            }
            odd = !odd;
        }
        table[mask] = s;
    }
    (0..n)
        .map(|j| {
            let v = table[full & !(1 << j)];
            if j % 2 == 0 {
                Some(v)
            } else {
                v.checked_neg()
            }
        })
        .collect()
}

/// The cofactor vector of three rows of length 4 (the 3D case), with the sign
/// convention of [`cofactor_any`].
fn cofactor4(a: &[i128], b: &[i128], c: &[i128]) -> Option<Vec<i128>> {
    // 2×2 minors of the rows a, b on columns (i, j)
    let m2 = |i: usize, j: usize| -> Option<i128> {
        a[i].checked_mul(b[j])?.checked_sub(a[j].checked_mul(b[i])?)
    };
    let (m01, m02, m03) = (m2(0, 1)?, m2(0, 2)?, m2(0, 3)?);
    let (m12, m13, m23) = (m2(1, 2)?, m2(1, 3)?, m2(2, 3)?);
    // the determinant of a, b, c on columns (i, j, k), expanded along c
    let m3 = |i: usize, j: usize, k: usize, mjk: i128, mik: i128, mij: i128| -> Option<i128> {
        c[i].checked_mul(mjk)?
            .checked_sub(c[j].checked_mul(mik)?)?
            .checked_add(c[k].checked_mul(mij)?)
    };
    let d0 = m3(1, 2, 3, m23, m13, m12)?;
    let d1 = m3(0, 2, 3, m23, m03, m02)?;
    let d2 = m3(0, 1, 3, m13, m03, m01)?;
    let d3 = m3(0, 1, 2, m12, m02, m01)?;
    // the cofactor of entry (3, k) has the sign (−1)^(3 + k)
    Some(vec![d0.checked_neg()?, d1, d2.checked_neg()?, d3])
}

/// The cofactor vector of `D − 1` rows of length `D` by fraction-free determinants.
fn cofactor_any(rows: &[&[i128]]) -> Option<Vec<i128>> {
    let n = rows.len() + 1;
    let mut out = Vec::with_capacity(n);
    let mut minor: Vec<Vec<i128>> = vec![Vec::with_capacity(n - 1); n - 1];
    for k in 0..n {
        for (m, r) in minor.iter_mut().zip(rows) {
            m.clear();
            m.extend(
                r.iter()
                    .enumerate()
                    .filter(|&(j, _)| j != k)
                    .map(|(_, x)| *x),
            );
        }
        let d = det_i128(&mut minor)?;
        out.push(if (n - 1 + k) % 2 == 1 {
            d.checked_neg()?
        } else {
            d
        });
    }
    Some(out)
}

/// The insertion order of the hull's generators: the points first, then the rays, each
/// group in lexicographic order of `coords` (a stable sort: the same permutation as sorting
/// by `(is_ray, coords)` with the exact order of `Q`).
///
/// Each coordinate is compared first by a nearest double, which is exact for a fraction
/// whose numerator and denominator are below `2^53` (one correctly rounded division) and
/// comes from [`Scalar::to_f64`](crate::scalar::Scalar::to_f64) (rounding to nearest)
/// otherwise. Rounding to nearest is monotone, so two different doubles order their
/// rationals the same way; only equal doubles are compared exactly.
pub fn lex_order<Q: ExactScalar>(coords: &[Vec<Q>], is_ray: &[bool]) -> Vec<usize> {
    const EXACT: i128 = 1 << 53;
    let near = |x: &Q| match x.to_i128_ratio() {
        Some((n, d)) if n.abs() < EXACT && d < EXACT => n as f64 / d as f64,
        _ => x.to_f64(),
    };
    let d = coords.iter().map(Vec::len).max().unwrap_or(0);
    // the doubles in one flat array, d per row (NaN pads a short row: compared exactly)
    let mut approx = vec![f64::NAN; coords.len() * d];
    for (a, c) in approx.chunks_mut(d.max(1)).zip(coords) {
        for (y, x) in a.iter_mut().zip(c) {
            *y = near(x);
        }
    }
    // (is_ray, the first double, index): most comparisons end at the first coordinate
    let mut keyed: Vec<(bool, f64, usize)> = (0..coords.len())
        .map(|i| (is_ray[i], approx.get(i * d).copied().unwrap_or(f64::NAN), i))
        .collect();
    let exact = |i: usize, j: usize| -> Ordering {
        let (a, b) = (&approx[i * d..(i + 1) * d], &approx[j * d..(j + 1) * d]);
        for k in 0..d {
            let o = match a[k].partial_cmp(&b[k]) {
                Some(Ordering::Equal) | None => coords[i].get(k).cmp(&coords[j].get(k)),
                Some(o) => o,
            };
            if o != Ordering::Equal {
                return o;
            }
        }
        Ordering::Equal
    };
    keyed.sort_by(|x, y| {
        x.0.cmp(&y.0).then_with(|| match x.1.partial_cmp(&y.1) {
            Some(o @ (Ordering::Less | Ordering::Greater)) => o,
            _ => exact(x.2, y.2),
        })
    });
    keyed.into_iter().map(|(_, _, i)| i).collect()
}

/// The first row of `rows` equal to an earlier one, as `(row, first)` with `first` the
/// earliest row equal to it; `None` when the rows are pairwise distinct. (What a scan in
/// row order with a set of the rows seen so far reports.)
pub fn first_duplicate<I: ExactInt>(rows: &[Vec<I>]) -> Option<(usize, usize)> {
    let mut seen: std::collections::HashMap<&[I], usize> =
        std::collections::HashMap::with_capacity(rows.len());
    for (row, r) in rows.iter().enumerate() {
        if let Some(&first) = seen.get(r.as_slice()) {
            return Some((row, first));
        }
        seen.insert(r, row);
    }
    None
}

/// The primitive integer row `(t, t·x)`, `t > 0`, of the point `x` (what
/// [`primitive_integer_vector`] gives for `(1, x)`), in `i128` when every numerator and
/// denominator is below `2^62` and nothing overflows, else by big integers.
pub fn point_row<Q: ExactScalar>(x: &[Q]) -> Vec<Q::Int> {
    fn gcd(mut a: u128, mut b: u128) -> u128 {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    }
    const SMALL: i128 = 1 << 62;
    let fast = || -> Option<Vec<i128>> {
        let ratios: Vec<(i128, i128)> = x
            .iter()
            .map(|v| {
                v.to_i128_ratio()
                    .filter(|&(n, d)| n.abs() < SMALL && d < SMALL)
            })
            .collect::<Option<_>>()?;
        // t = lcm of the denominators
        let mut t: i128 = 1;
        for &(_, d) in &ratios {
            t = t.checked_mul(d / gcd(t as u128, d as u128) as i128)?;
        }
        let mut row = Vec::with_capacity(x.len() + 1);
        row.push(t);
        for &(n, d) in &ratios {
            row.push(n.checked_mul(t / d)?);
        }
        // t is the lcm, so the entries are coprime: gcd(t, t·n_i/d_i) = 1 for all i
        // (a prime dividing t divides some d_i to its full power in t, and then not n_i·t/d_i)
        Some(row)
    };
    match fast() {
        Some(row) => row.into_iter().map(Q::Int::from_i128).collect(),
        None => {
            let mut h = Vec::with_capacity(x.len() + 1);
            h.push(Q::one());
            h.extend(x.iter().cloned());
            primitive_integer_vector(&h)
        }
    }
}

/// One simplex of the boundary.
struct Simplex<I> {
    /// Its `d` generators.
    verts: Vec<u32>,
    /// `nb[k]`: the simplex across the ridge opposite `verts[k]`.
    nb: Vec<u32>,
    /// Its hyperplane, `h·g ≥ 0` on the hull.
    h: Row<I>,
    /// Points not yet inserted that see it strictly.
    outside: Vec<u32>,
    /// Points inside the hull on its hyperplane.
    coplanar: Vec<u32>,
    alive: bool,
    /// The last insertion that tested it, and whether that point sees it strictly.
    mark: u32,
    seen: bool,
}

/// The work budget of the incremental hull, charged before each step.
struct Budget<'a> {
    spent: u64,
    limits: &'a Limits,
}

impl Budget<'_> {
    fn charge(&mut self, cost: u64) -> Result<(), PolytopeError> {
        self.spent = self.spent.saturating_add(cost);
        if self.spent > self.limits.max_dd_work {
            return Err(PolytopeError::BudgetExceeded {
                what: "the estimated work of the incremental hull (Limits::max_dd_work)",
                needed: self.spent,
                limit: self.limits.max_dd_work,
            });
        }
        Ok(())
    }
}

/// The estimated cost of one product of entries of `a` and `b` limbs (as in the double
/// description: schoolbook plus 4 for the dispatch).
fn mul_cost(a: u64, b: u64) -> u64 {
    a.saturating_mul(b).saturating_add(4)
}

struct Hull<'a, I> {
    d: usize,
    gens: Vec<Row<I>>,
    simplices: Vec<Simplex<I>>,
    free: Vec<u32>,
    /// The simplex each point not yet inserted sees, or [`NONE`].
    conflict: Vec<u32>,
    /// The nearest doubles of every generator, `D` per generator.
    approx: Vec<f64>,
    budget: Budget<'a>,
    gen_limbs: u64,
    /// The number of insertions so far (marks the simplices tested by the current one).
    epoch: u32,
    /// Reused by [`cofactor_i128`].
    scratch: Vec<i128>,
}

impl<I: ExactInt> Hull<'_, I> {
    /// Charges and evaluates the sign of `h_s · g`.
    fn side(&mut self, s: u32, g: u32) -> Result<Ordering, PolytopeError> {
        let h = &self.simplices[s as usize].h;
        let cost = (self.d as u64 + 1).saturating_mul(mul_cost(h.limbs, self.gen_limbs));
        self.budget.charge(cost)?;
        let h = &self.simplices[s as usize].h;
        let dd = self.d + 1;
        let g = g as usize;
        // the doubles of the points in one flat array: one cache line per point in 3D
        Ok(filter(&h.approx, &self.approx[g * dd..(g + 1) * dd])
            .unwrap_or_else(|| sign_exact(h, &self.gens[g])))
    }

    /// A new simplex on `verts`, oriented so that `h·inner > 0`.
    fn make(&mut self, verts: Vec<u32>, inner: u32) -> Result<u32, PolytopeError> {
        let dd = self.d as u64 + 1;
        // D minors of size d by elimination: D·d³ products of entries of about d times
        // the generators' size
        let cost = dd
            .saturating_mul(dd.pow(3))
            .saturating_mul(mul_cost(dd * self.gen_limbs, self.gen_limbs));
        self.budget.charge(cost)?;
        let small: Option<Vec<&[i128]>> = verts
            .iter()
            .map(|&v| self.gens[v as usize].small.as_deref())
            .collect();
        let mut h = match small.and_then(|rows| cofactor_i128(&rows, &mut self.scratch)) {
            Some(s) => Row::from_small(s),
            None => {
                let rows: Vec<&[I]> = verts.iter().map(|&v| self.gens[v as usize].big()).collect();
                let mut c = cofactor_vector_int(&rows);
                make_primitive(&mut c);
                Row::from_big(c)
            }
        };
        match sign(&h, &self.gens[inner as usize]) {
            Ordering::Greater => {}
            Ordering::Less => {
                h = match h.small {
                    Some(s) => Row::from_small(s.into_iter().map(|x| -x).collect()),
                    None => Row::from_big(h.big().iter().map(ExactInt::neg).collect()),
                };
            }
            Ordering::Equal => unreachable!("a simplex of the hull spans a hyperplane"),
        }
        let n = verts.len();
        let s = Simplex {
            verts,
            nb: vec![NONE; n],
            h,
            outside: Vec::new(),
            coplanar: Vec::new(),
            alive: true,
            mark: 0,
            seen: false,
        };
        Ok(match self.free.pop() {
            Some(k) => {
                self.simplices[k as usize] = s;
                k
            }
            None => {
                self.simplices.push(s);
                (self.simplices.len() - 1) as u32
            }
        })
    }

    /// Files point `q` (not inserted) under the first of `cands` it sees strictly, else as
    /// coplanar on the first whose hyperplane holds it, else drops it (inside).
    fn file(&mut self, q: u32, cands: &[u32]) -> Result<(), PolytopeError> {
        let mut on = NONE;
        for &s in cands {
            match self.side(s, q)? {
                Ordering::Less => {
                    self.simplices[s as usize].outside.push(q);
                    self.conflict[q as usize] = s;
                    return Ok(());
                }
                Ordering::Equal if on == NONE => on = s,
                _ => {}
            }
        }
        self.conflict[q as usize] = NONE;
        if on != NONE {
            self.simplices[on as usize].coplanar.push(q);
        }
        Ok(())
    }

    /// Inserts point `p`, which sees simplex `start` strictly.
    fn insert(&mut self, p: u32, start: u32) -> Result<(), PolytopeError> {
        // the simplices p sees strictly (connected), and the horizon ridges
        self.epoch += 1;
        let epoch = self.epoch;
        let mut visible = vec![start];
        self.simplices[start as usize].mark = epoch;
        self.simplices[start as usize].seen = true;
        let mut horizon: Vec<(u32, usize)> = Vec::new();
        let mut k = 0;
        while k < visible.len() {
            let v = visible[k];
            k += 1;
            for j in 0..self.d {
                let n = self.simplices[v as usize].nb[j];
                let ns = &self.simplices[n as usize];
                let seen = if ns.mark == epoch {
                    ns.seen
                } else {
                    let b = self.side(n, p)? == Ordering::Less;
                    let ns = &mut self.simplices[n as usize];
                    ns.mark = epoch;
                    ns.seen = b;
                    if b {
                        visible.push(n);
                    }
                    b
                };
                if !seen {
                    horizon.push((v, j));
                }
            }
        }
        // one new simplex per horizon ridge: p in place of the vertex opposite the ridge
        let mut made: Vec<u32> = Vec::with_capacity(horizon.len());
        for &(v, j) in &horizon {
            let (mut verts, inner, n) = {
                let s = &self.simplices[v as usize];
                (s.verts.clone(), s.verts[j], s.nb[j])
            };
            verts[j] = p;
            let f = self.make(verts, inner)?;
            made.push(f);
            self.simplices[f as usize].nb[j] = n;
            let ns = &mut self.simplices[n as usize];
            if let Some(slot) = ns.nb.iter_mut().find(|x| **x == v) {
                *slot = f;
            }
        }
        // the ridges through p, keyed by their other d − 2 generators (sorted, in one
        // flat buffer): each is shared by exactly two new simplices
        let w = self.d - 2;
        let mut kbuf: Vec<u32> = Vec::with_capacity(made.len() * (self.d - 1) * w);
        let mut keys: Vec<(usize, u32, usize)> = Vec::with_capacity(made.len() * (self.d - 1));
        for (&f, &(_, j)) in made.iter().zip(&horizon) {
            for i in 0..self.d {
                if i == j {
                    continue;
                }
                let at = kbuf.len();
                let verts = &self.simplices[f as usize].verts;
                kbuf.extend(
                    verts
                        .iter()
                        .enumerate()
                        .filter(|&(t, _)| t != i && t != j)
                        .map(|(_, &x)| x),
                );
                kbuf[at..].sort_unstable();
                keys.push((at, f, i));
            }
        }
        keys.sort_unstable_by(|a, b| kbuf[a.0..a.0 + w].cmp(&kbuf[b.0..b.0 + w]));
        for pair in keys.chunks(2) {
            debug_assert!(
                pair.len() == 2 && kbuf[pair[0].0..pair[0].0 + w] == kbuf[pair[1].0..pair[1].0 + w],
                "the horizon is a closed manifold"
            );
            if let [(_, f1, i1), (_, f2, i2)] = pair {
                self.simplices[*f1 as usize].nb[*i1] = *f2;
                self.simplices[*f2 as usize].nb[*i2] = *f1;
            }
        }
        // retire the visible simplices and re-file their points
        let mut outside = Vec::new();
        let mut coplanar = Vec::new();
        for &v in &visible {
            let s = &mut self.simplices[v as usize];
            s.alive = false;
            outside.append(&mut s.outside);
            coplanar.append(&mut s.coplanar);
        }
        for q in outside {
            if q != p {
                self.file(q, &made)?;
            }
        }
        for q in coplanar {
            self.file(q, &made)?;
        }
        self.conflict[p as usize] = NONE;
        self.free.extend(visible);
        Ok(())
    }
}

/// The facets of `conv{g : g ∈ gens}` for homogeneous point rows `g = (t, t·x)`, `t > 0`,
/// pairwise distinct, spanning `R^D` (`D = d + 1`, `d ≥ 2`; the caller checks the rank):
/// each facet as its primitive row `h` (`h·g ≥ 0` for every row, `= 0` exactly on the
/// facet) with the ascending indices of the rows on it, in no particular order.
///
/// `order` lists every row once (lexicographic is best: the insertion order is a biased
/// randomized order built from it with a fixed seed). Reports each point to `progress` under [`INCREMENTAL_STAGE`] and fails with
/// [`PolytopeError::BudgetExceeded`] before a predicate or a new simplex would pass
/// [`Limits::max_dd_work`].
pub(crate) fn facets<I: ExactInt>(
    gens: &[Vec<I>],
    order: &[usize],
    limits: &Limits,
    progress: &Progress,
) -> Result<FacetData<I>, PolytopeError> {
    let n = gens.len();
    let dd = gens.first().map_or(0, Vec::len);
    let d = dd - 1;
    debug_assert!(d >= 2 && n <= u32::MAX as usize);
    // a biased randomized insertion order (fixed seed): each point falls in round k with
    // probability 2^-(k+1) (a 64-bit LCG's trailing zeros), rounds are inserted from the
    // highest down, and within a round in the caller's (lexicographic) order, so that
    // consecutive points are near each other while the rounds keep the expected work of a
    // random order
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut keyed: Vec<(u32, usize)> = order
        .iter()
        .map(|&i| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (u32::MAX - (state >> 16).trailing_zeros().min(24), i)
        })
        .collect();
    keyed.sort_by_key(|&(k, _)| k);
    let mut order: Vec<usize> = keyed.into_iter().map(|(_, i)| i).collect();
    let approx: Vec<f64> = gens
        .iter()
        .flat_map(|g| g.iter().map(ExactInt::to_f64))
        .collect();
    if d == 3 {
        extremes_first(&approx, &mut order);
    }
    let mut budget = Budget { spent: 0, limits };
    // the initial simplex: a greedy basis in insertion order
    let mut basis: Vec<usize> = Vec::with_capacity(dd);
    let gen_limbs = gens
        .iter()
        .flat_map(|g| g.iter().map(ExactInt::bit_length))
        .max()
        .unwrap_or(0)
        / 64
        + 1;
    for &i in &order {
        if basis.len() == dd {
            break;
        }
        budget.charge(
            (dd as u64)
                .pow(3)
                .saturating_mul(mul_cost(dd as u64 * gen_limbs, gen_limbs)),
        )?;
        basis.push(i);
        if rank_int_of(gens, basis.iter().copied()) < basis.len() {
            basis.pop();
        }
    }
    if basis.len() < dd {
        return Err(PolytopeError::NotFullDimensional {
            dim: d,
            affine_dim: basis.len().saturating_sub(1),
        });
    }
    let mut hull = Hull {
        d,
        approx,
        gens: gens.iter().map(|g| Row::of(g)).collect(),
        simplices: Vec::new(),
        free: Vec::new(),
        conflict: vec![NONE; n],
        budget,
        gen_limbs,
        epoch: 0,
        scratch: Vec::new(),
    };
    for j in 0..dd {
        let verts: Vec<u32> = (0..dd)
            .filter(|&k| k != j)
            .map(|k| basis[k] as u32)
            .collect();
        let f = hull.make(verts, basis[j] as u32)?;
        debug_assert_eq!(f as usize, j);
        // simplex j lacks basis[j]; across basis[k] it meets simplex k
        let nb: Vec<u32> = (0..dd).filter(|&k| k != j).map(|k| k as u32).collect();
        hull.simplices[f as usize].nb = nb;
    }
    let first: Vec<u32> = (0..dd as u32).collect();
    for &q in &order {
        if !basis.contains(&q) {
            hull.file(q as u32, &first)?;
        }
    }
    for (done, &q) in order.iter().enumerate() {
        progress.report(INCREMENTAL_STAGE, done as u64, n as u64);
        let s = hull.conflict[q];
        if s != NONE {
            hull.insert(q as u32, s)?;
        }
    }
    progress.report(INCREMENTAL_STAGE, n as u64, n as u64);
    collect(&mut hull)
}

/// Moves to the front of `order` (3D points, `approx` their rows' doubles, 4 per point) the
/// points that are extreme, by their doubles, in 14 directions: `±e_i` and `(±1, ±1, ±1)`;
/// the rest keep their order. Inserted first, they span most of the hull when many points
/// are inside it (a cube of 8 corners and interior points: the whole hull), and every point
/// they already contain is then dropped after a few predicates, before the randomized
/// insertions. Only the order changes (any order gives the same hull); the doubles only
/// choose.
fn extremes_first(approx: &[f64], order: &mut Vec<usize>) {
    let mut dirs: Vec<[f64; 3]> = Vec::with_capacity(14);
    for i in 0..3 {
        for s in [1.0, -1.0] {
            let mut e = [0.0; 3];
            e[i] = s;
            dirs.push(e);
        }
    }
    for m in 0..8 {
        dirs.push([0, 1, 2].map(|i| if m >> i & 1 == 1 { -1.0 } else { 1.0 }));
    }
    let mut best = vec![(f64::NEG_INFINITY, usize::MAX); dirs.len()];
    for &i in order.iter() {
        let g = &approx[4 * i..4 * i + 4];
        let x = [g[1] / g[0], g[2] / g[0], g[3] / g[0]];
        for (b, u) in best.iter_mut().zip(&dirs) {
            let v = u[0] * x[0] + u[1] * x[1] + u[2] * x[2];
            if v > b.0 {
                *b = (v, i);
            }
        }
    }
    let mut front: Vec<usize> = Vec::with_capacity(dirs.len());
    for &(_, i) in &best {
        if i != usize::MAX && !front.contains(&i) {
            front.push(i);
        }
    }
    order.retain(|i| !front.contains(i));
    front.append(order);
    *order = front;
}

/// Merges the simplices with the same hyperplane into facets and finds every generator
/// on each.
fn collect<I: ExactInt>(hull: &mut Hull<'_, I>) -> Result<FacetData<I>, PolytopeError> {
    let alive: Vec<u32> = (0..hull.simplices.len() as u32)
        .filter(|&s| hull.simplices[s as usize].alive)
        .collect();
    let mut facet_of = vec![NONE; hull.simplices.len()];
    // one primitive row per hyperplane; a row that fits in i128 always has its `small`
    let mut rows: Vec<Vec<I>> = Vec::new();
    let mut small: std::collections::HashMap<&[i128], u32> = std::collections::HashMap::new();
    let mut big: std::collections::HashMap<Vec<I>, u32> = std::collections::HashMap::new();
    for &s in &alive {
        let h = &hull.simplices[s as usize].h;
        let next = rows.len() as u32;
        let f = match &h.small {
            Some(key) => *small.entry(key).or_insert_with(|| {
                rows.push(h.big().to_vec());
                next
            }),
            None => *big.entry(h.big().to_vec()).or_insert_with_key(|k| {
                rows.push(k.clone());
                next
            }),
        };
        facet_of[s as usize] = f;
    }
    drop(small);
    let nf = rows.len();
    let mut tight: Vec<Vec<usize>> = vec![Vec::new(); nf];
    let mut adj: Vec<Vec<u32>> = vec![Vec::new(); nf];
    let mut coplanar: Vec<(u32, u32)> = Vec::new();
    for &s in &alive {
        let f = facet_of[s as usize];
        let sx = &hull.simplices[s as usize];
        tight[f as usize].extend(sx.verts.iter().map(|&v| v as usize));
        for &n in &sx.nb {
            let g = facet_of[n as usize];
            if g != f {
                adj[f as usize].push(g);
            }
        }
        coplanar.extend(sx.coplanar.iter().map(|&q| (q, f)));
    }
    for a in &mut adj {
        a.sort_unstable();
        a.dedup();
    }
    // a coplanar point is on its facet and on the facets around it that hold it
    let facet_rows: Vec<Row<I>> = if coplanar.is_empty() {
        Vec::new()
    } else {
        rows.iter().map(|r| Row::from_big(r.clone())).collect()
    };
    let mut stamp = vec![NONE; nf];
    for (q, f) in coplanar {
        let mut stack = vec![f];
        stamp[f as usize] = q;
        while let Some(g) = stack.pop() {
            tight[g as usize].push(q as usize);
            for &h in &adj[g as usize] {
                if stamp[h as usize] == q {
                    continue;
                }
                stamp[h as usize] = q;
                hull.budget.charge(
                    (hull.d as u64 + 1)
                        .saturating_mul(mul_cost(facet_rows[h as usize].limbs, hull.gen_limbs)),
                )?;
                if sign(&facet_rows[h as usize], &hull.gens[q as usize]) == Ordering::Equal {
                    stack.push(h);
                }
            }
        }
    }
    Ok(rows
        .into_iter()
        .zip(tight)
        .map(|(r, mut t)| {
            t.sort_unstable();
            t.dedup();
            (r, t)
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::Int;

    /// `v` primitive with its first nonzero entry positive (the hyperplane up to sign).
    fn canon(mut v: Vec<i128>) -> Vec<i128> {
        let g = v
            .iter()
            .fold(0u128, |g, x| crate::scalar::gcd_u128(g, x.unsigned_abs()));
        if g > 1 {
            v.iter_mut().for_each(|x| *x /= g as i128);
        }
        if v.iter().find(|x| **x != 0).is_some_and(|x| *x < 0) {
            v.iter_mut().for_each(|x| *x = -*x);
        }
        v
    }

    #[test]
    fn cofactor_of_the_standard_simplex_facet() {
        // hand derivation: the points e_1, e_2, e_3 of R^3 span the plane x + y + z = 1,
        // i.e. h = (b, −a) = (1, −1, −1, −1) up to sign, for both the affine route (t = 1)
        // and the homogeneous one (the same points with t = 2: (2, 2e_i))
        let one: [&[i128]; 3] = [&[1, 1, 0, 0], &[1, 0, 1, 0], &[1, 0, 0, 1]];
        let two: [&[i128]; 3] = [&[2, 2, 0, 0], &[2, 0, 2, 0], &[2, 0, 0, 2]];
        for rows in [one, two] {
            let h = cofactor_i128(&rows, &mut Vec::new()).unwrap();
            assert_eq!(canon(h), vec![1, -1, -1, -1]);
        }
    }

    #[test]
    fn cofactor_routes_agree_with_big_integer_determinants() {
        // independent route: `linalg::cofactor_vector_int` (fraction-free determinants in
        // big integers), made primitive; rows from a fixed LCG, in D = 3..=12 (the affine
        // table, the homogeneous table, cofactor4 and the elimination past 10 columns),
        // with a common first entry (affine) and with mixed ones (homogeneous)
        let mut s: u64 = 7;
        let mut next = |m: u64| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 33) % m) as i128
        };
        for dd in 3..=12usize {
            for case in 0..40 {
                let rows: Vec<Vec<i128>> = (0..dd - 1)
                    .map(|_| {
                        let t = if case % 2 == 0 { 1 } else { 1 + next(3) };
                        let mut r = vec![t];
                        r.extend((1..dd).map(|_| next(41) - 20));
                        r
                    })
                    .collect();
                let refs: Vec<&[i128]> = rows.iter().map(Vec::as_slice).collect();
                let big: Vec<Vec<Int>> = rows
                    .iter()
                    .map(|r| r.iter().map(|&x| Int::from_i128(x)).collect())
                    .collect();
                let mut want = cofactor_vector_int(&big);
                make_primitive(&mut want);
                let want: Vec<i128> = want.iter().map(|x| x.to_i128().unwrap()).collect();
                let got = cofactor_i128(&refs, &mut Vec::new()).unwrap();
                assert_eq!(canon(got), canon(want), "D = {dd}, case {case}");
            }
        }
    }
}
