//! Exact rank and simplex computations in `i128` for the small integer rows of most
//! inputs (cubes, cross-polytopes, lattice points), with overflow checks: every function
//! answers `None` when a value does not fit, and its caller then takes the big-integer
//! route of [`crate::linalg`]. Nothing here is approximate: an answer is exact or absent.

use super::incremental::make_primitive_i128;
use crate::scalar::ExactInt;

/// `p·x − f·y` in `i128` (`None` on overflow).
#[inline]
fn cross(p: i128, x: i128, f: i128, y: i128) -> Option<i128> {
    p.checked_mul(x)?.checked_sub(f.checked_mul(y)?)
}

/// An integer row echelon form grown one row at a time: [`Echelon::insert`] tells whether
/// a row is independent of the rows inserted before it, exactly.
///
/// Each stored row has a pivot column (its first nonzero entry) where every later stored
/// row is zero. A new row `v` is reduced by `v ← e_c·v − v_c·e` against each stored row
/// `e` with pivot `c` and divided by the gcd of its entries; `e_c ≠ 0`, so `v` becomes zero
/// exactly when it lies in the span of the stored rows (over `Q`). `O(r·D)` products per
/// insertion for `r` stored rows of length `D`.
#[derive(Debug, Default)]
pub(crate) struct Echelon {
    rows: Vec<(usize, Vec<i128>)>,
    buf: Vec<i128>,
}

impl Echelon {
    /// An empty echelon form.
    pub(crate) fn new() -> Self {
        Self::default()
    }

    /// The number of stored (independent) rows.
    pub(crate) fn rank(&self) -> usize {
        self.rows.len()
    }

    /// Whether `v` is independent of the stored rows (then stored); `None` when an entry or
    /// an intermediate value does not fit in `i128` (the form is then unchanged).
    pub(crate) fn insert<I: ExactInt>(&mut self, v: &[I]) -> Option<bool> {
        self.buf.clear();
        for x in v {
            self.buf.push(x.to_i128()?);
        }
        self.reduce_buf()
    }

    /// [`Echelon::insert`] of a row already in `i128`.
    pub(crate) fn insert_small(&mut self, v: &[i128]) -> Option<bool> {
        self.buf.clear();
        self.buf.extend_from_slice(v);
        self.reduce_buf()
    }

    fn reduce_buf(&mut self) -> Option<bool> {
        let mut w = std::mem::take(&mut self.buf);
        let out = self.reduce(&mut w);
        if out == Some(true) {
            let pivot = w.iter().position(|&x| x != 0).unwrap_or(0);
            self.rows.push((pivot, w.clone()));
        }
        self.buf = w;
        out
    }

    /// Reduces `w` against every stored row; `Some(true)` when it stays nonzero.
    fn reduce(&self, w: &mut [i128]) -> Option<bool> {
        for (c, e) in &self.rows {
            let f = w[*c];
            if f == 0 {
                continue;
            }
            let p = e[*c];
            for (x, &y) in w.iter_mut().zip(e) {
                *x = cross(p, *x, f, y)?;
            }
            make_primitive_i128(w);
        }
        Some(w.iter().any(|&x| x != 0))
    }
}

/// The rank of the rows `sel` of `m` in `i128` (`None` when something does not fit),
/// stopping as soon as it reaches `stop`.
pub(crate) fn rank_small<I: ExactInt>(
    m: &[Vec<I>],
    sel: impl IntoIterator<Item = usize>,
    stop: usize,
) -> Option<usize> {
    let mut e = Echelon::new();
    for i in sel {
        if e.rank() >= stop {
            break;
        }
        e.insert(&m[i])?;
    }
    Some(e.rank())
}

/// The extreme rays of the simplicial cone `{x : B x ≥ 0}` of a square matrix `B` of
/// independent rows, in `i128`: ray `j` is the primitive integer vector `r_j` with
/// `B r_j = λ_j e_j`, `λ_j > 0` (tight on every row but `j`), a positive multiple of the
/// `j`-th column of `B⁻¹`. `None` on overflow or when `B` is singular.
///
/// By Gauss–Jordan elimination on `[B | I]` with fraction-free row operations
/// (`row ← p·row − f·pivot_row`, each row then divided by its gcd): it ends at
/// `[diag(δ) | L]` with `L B = diag(δ)`, so `B⁻¹ = diag(δ)⁻¹ L` and
/// `r_j ∝ (L_ij · Λ/δ_i)_i` with `Λ = lcm |δ_i|`. `O(D³)` products; every ray is then
/// checked against its defining equations (`B r_j = λ_j e_j`, `λ_j > 0`) before it is
/// returned.
pub(crate) fn simplex_rays(b: &[&[i128]]) -> Option<Vec<Vec<i128>>> {
    let n = b.len();
    if n == 0 || b.iter().any(|r| r.len() != n) {
        return None;
    }
    let w = 2 * n;
    let mut m = vec![0i128; n * w];
    for (i, r) in b.iter().enumerate() {
        m[i * w..i * w + n].copy_from_slice(r);
        m[i * w + n + i] = 1;
    }
    for c in 0..n {
        let piv = (c..n).find(|&r| m[r * w + c] != 0)?;
        if piv != c {
            for k in 0..w {
                m.swap(c * w + k, piv * w + k);
            }
        }
        let (p, prow) = (m[c * w + c], m[c * w..(c + 1) * w].to_vec());
        for r in (0..n).filter(|&r| r != c) {
            let row = &mut m[r * w..(r + 1) * w];
            let f = row[c];
            if f == 0 {
                continue;
            }
            for (x, &y) in row.iter_mut().zip(&prow) {
                *x = cross(p, *x, f, y)?;
            }
            make_primitive_i128(row);
        }
    }
    // Λ = lcm |δ_i| and the scale Λ/δ_i of row i (its sign that of δ_i)
    let mut lcm: i128 = 1;
    for i in 0..n {
        let d = m[i * w + i].checked_abs()?;
        let g = crate::scalar::gcd_u128(lcm as u128, d as u128) as i128;
        lcm = (lcm / g).checked_mul(d)?;
    }
    let scale: Vec<i128> = (0..n).map(|i| lcm / m[i * w + i]).collect();
    let mut rays = Vec::with_capacity(n);
    for j in 0..n {
        let mut r: Vec<i128> = (0..n)
            .map(|i| m[i * w + n + j].checked_mul(scale[i]))
            .collect::<Option<_>>()?;
        make_primitive_i128(&mut r);
        // B r = λ e_j with λ > 0, exactly
        for (k, row) in b.iter().enumerate() {
            let mut s: i128 = 0;
            for (x, y) in row.iter().zip(&r) {
                s = s.checked_add(x.checked_mul(*y)?)?;
            }
            if (k == j && s <= 0) || (k != j && s != 0) {
                return None;
            }
        }
        rays.push(r);
    }
    Some(rays)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::rank_int;
    use crate::scalar::Int;

    fn ints(rows: &[&[i64]]) -> Vec<Vec<Int>> {
        rows.iter()
            .map(|r| r.iter().map(|&x| Int::from_i64(x)).collect())
            .collect()
    }

    /// By hand: `(1,2,3)` and `(2,4,6)` are parallel, `e1, e2, e1 + e2` span a plane; the
    /// echelon agrees with the big-integer rank and refuses entries beyond `i128`.
    #[test]
    fn echelon_decides_independence() {
        let m = ints(&[&[1, 2, 3], &[2, 4, 6], &[0, 1, 0], &[1, 3, 3], &[0, 0, 5]]);
        let mut e = Echelon::new();
        let got: Vec<bool> = m.iter().map(|r| e.insert(r).unwrap()).collect();
        // (1,3,3) = (1,2,3) + (0,1,0); (0,0,5) is new
        assert_eq!(got, vec![true, false, true, false, true]);
        assert_eq!(e.rank(), rank_int(&m));
        assert_eq!(rank_small(&m, [0, 1, 3], 3), Some(2));
        assert_eq!(rank_small(&m, 0..5, 2), Some(2));
        let huge = Int::from_i128(i128::MAX).mul(&Int::from_i64(4));
        assert_eq!(Echelon::new().insert(&[huge, Int::from_i64(1)]), None);
    }

    /// By hand: for `B = [[1,1],[1,−1]]`, `B⁻¹ = ½[[1,1],[1,−1]]`: the rays are `(1,1)`
    /// (`B r = (2, 0)`) and `(1,−1)` (`B r = (0, 2)`); for a diagonal `B = diag(2, 3)` the
    /// unit vectors; a singular `B` has none.
    #[test]
    fn simplex_rays_by_hand() {
        let b: [&[i128]; 2] = [&[1, 1], &[1, -1]];
        assert_eq!(simplex_rays(&b), Some(vec![vec![1, 1], vec![1, -1]]));
        let b: [&[i128]; 2] = [&[2, 0], &[0, 3]];
        assert_eq!(simplex_rays(&b), Some(vec![vec![1, 0], vec![0, 1]]));
        let b: [&[i128]; 2] = [&[1, 2], &[2, 4]];
        assert_eq!(simplex_rays(&b), None);
        // a row swap is needed first: B = [[0,1],[1,0]], rays e2 (B e2 = e1) and e1
        let b: [&[i128]; 2] = [&[0, 1], &[1, 0]];
        assert_eq!(simplex_rays(&b), Some(vec![vec![0, 1], vec![1, 0]]));
    }
}
