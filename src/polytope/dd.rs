//! The double description method over big integers, and the construction of a
//! [`Polytope`] from either representation.
//!
//! Everything here is exact. A polyhedron `P ⊂ R^d` is handled through its homogenization
//! `C = cone{(1, v) : v point} + cone{(0, r) : r ray} ⊂ R^{d+1}`:
//! - **V→H**: the facets of `C` are the extreme rays of the dual cone
//!   `{h : h·g ≥ 0 for every generator g}`; `h = (b, −a)` is the facet `a·y ≤ b`, and the
//!   facet `h = (1, 0…0)` ("`1 ≥ 0`", the face at infinity) is dropped.
//! - **H→V**: the extreme rays of `{(t, y) : t ≥ 0, b t − a·y ≥ 0}` are `(1, v)` for the
//!   vertices and `(0, r)` for the rays; the facets are then the input rows whose tight
//!   generators span a hyperplane (rank `D − 1`), which removes redundant inequalities and
//!   gives the incidences (with a forced [`HullAlgorithm`], recomputed from the generators
//!   by that route, V→H, as an independent check).
//!
//! [`extreme_rays`] is the double description method of Motzkin et al. with the
//! combinatorial adjacency test (two extreme rays are adjacent iff no third ray is tight on
//! every constraint both are tight on), on primitive integer vectors.

use super::bitset::BitSet;
use super::hull2d;
use super::incremental;
use super::small_rank;
use super::{Generator, HullAlgorithm, Inequality, Limits, Polytope, PolytopeError, RowRole};
use crate::linalg::{cofactor_vector_int, null_space_int, rank_int, rank_int_of};
use crate::progress::Progress;
use crate::scalar::{make_primitive, primitive_integer_vector, ExactInt, ExactScalar};
use std::cmp::Ordering;
use std::collections::HashMap;

/// The stage name of the double description's progress reports (`done` of `total` rows
/// inserted).
pub const DD_STAGE: &str = "double description";

/// Which engine finds the facets of a V-representation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Engine {
    /// The monotone chain for bounded polygons, the double description otherwise.
    Auto,
    /// Always the double description (the reference the fast paths are tested against).
    Dd,
    /// The incremental hull for bounded input in dimension 2 and more.
    Incremental,
}

impl Engine {
    pub(crate) fn of(a: HullAlgorithm) -> Self {
        match a {
            HullAlgorithm::Auto => Engine::Auto,
            HullAlgorithm::Incremental => Engine::Incremental,
            HullAlgorithm::Dd => Engine::Dd,
        }
    }
}

/// The number of generators from which [`HullAlgorithm::Auto`] takes the incremental hull
/// in dimension `d ≥ 4` (it always does in 3D), unless the input is [`crowded`]: `8 d` up
/// to 6D, `16 d` above. Measured here (release CLI, whole process, rational sphere points
/// and cyclic polytopes, same run): the incremental hull is as fast as the double
/// description at about `7 d`–`8 d` points in 4–6D (sphere5_40 0.048 s against 0.049 s,
/// sphere6_48 0.22 against 0.24) and 1.5–6× faster beyond (cyclic_60_4, sphere6_70,
/// cyclic_60_5); in 7D and 8D the crossover lies higher (sphere7_56: 2.8 s against 1.5 s,
/// sphere7_80: 6.4 s against 13 s; cyclic_30_8: 7.2 s against 2.6 s).
pub(crate) fn auto_incremental_from(d: usize) -> usize {
    if d <= 6 {
        8 * d
    } else {
        16 * d
    }
}

/// A sampled hyperplane holding `AUTO_CROWDED_PER_DIM · d` input points or more makes
/// [`HullAlgorithm::Auto`] take the double description in `d ≥ 4` (see [`crowded`]).
pub(crate) const AUTO_CROWDED_PER_DIM: usize = 2;

/// Whether a cheap sample of hyperplanes holds at least `AUTO_CROWDED_PER_DIM · d` of the
/// points `gens` (homogeneous `(t, t·v)`, `coords` the `v`): the supporting hyperplanes
/// `x_i = min` and `x_i = max` of every coordinate, and the `d + 1` hyperplanes of the
/// simplex of a greedy basis in `order`. Exact, `O(n d²)` integer operations, decided
/// before any hull work.
///
/// Points in general position put one point on each axis-supporting hyperplane and `d` on
/// each simplex hyperplane. Degenerate input (cubes, grids, cross-polytopes, lattice
/// polytopes) crowds them: the incremental hull then triangulates facets of many points
/// (the 8-cube: 16 facets of 128 points, 2.4 s against 0.04 s by the double description;
/// the 10-cube 284 s and 3.5 GB against 0.4 s), while the double description keeps each
/// facet as one ray. Input of rank below `d + 1` counts as crowded (the double
/// description then reports the rank).
pub(crate) fn crowded<Q: ExactScalar>(
    gens: &[Vec<Q::Int>],
    coords: &[Vec<Q>],
    order: &[usize],
) -> bool {
    let dd = gens.first().map_or(0, Vec::len);
    let d = dd.saturating_sub(1);
    let limit = AUTO_CROWDED_PER_DIM * d;
    // the faces in the coordinate directions: the points attaining each extreme value
    for i in 0..d {
        let (mut lo, mut hi) = (&coords[0][i], &coords[0][i]);
        let (mut n_lo, mut n_hi) = (0usize, 0usize);
        for c in coords {
            let x = &c[i];
            match x.cmp(lo) {
                Ordering::Less => (lo, n_lo) = (x, 1),
                Ordering::Equal => n_lo += 1,
                Ordering::Greater => {}
            }
            match x.cmp(hi) {
                Ordering::Greater => (hi, n_hi) = (x, 1),
                Ordering::Equal => n_hi += 1,
                Ordering::Less => {}
            }
        }
        if n_lo >= limit || n_hi >= limit {
            return true;
        }
    }
    // the hyperplanes of a simplex: a greedy basis in `order`
    let basis = greedy_basis(gens, order, dd);
    if basis.len() < dd {
        return true;
    }
    (0..dd).any(|j| {
        let others: Vec<&Vec<Q::Int>> = (0..dd)
            .filter(|&k| k != j)
            .map(|k| &gens[basis[k]])
            .collect();
        let h = cofactor_vector_int(&others);
        let mut on = 0usize;
        gens.iter().any(|g| {
            on += usize::from(dot(&h, g).is_zero());
            on >= limit
        })
    })
}

/// A polytope and its homogeneous facet rows `(b, −a)` in facet order.
type Built<Q> = (Polytope<Q>, Vec<Vec<<Q as ExactScalar>::Int>>);

fn dot<I: ExactInt>(a: &[I], b: &[I]) -> I {
    let mut s = I::zero();
    for (x, y) in a.iter().zip(b) {
        s.add_mul_assign(x, y);
    }
    s
}

/// `a · b` in `i128` with overflow checks (`None` when an entry of `b` or a partial sum
/// does not fit).
fn dot_i128<I: ExactInt>(a: &[i128], b: &[I]) -> Option<i128> {
    let mut s: i128 = 0;
    for (x, y) in a.iter().zip(b) {
        s = s.checked_add(x.checked_mul(y.to_i128()?)?)?;
    }
    Some(s)
}

/// `a · b` in `i128` with overflow checks (`None` on overflow).
fn dot_small(a: &[i128], b: &[i128]) -> Option<i128> {
    let mut s: i128 = 0;
    for (x, y) in a.iter().zip(b) {
        s = s.checked_add(x.checked_mul(*y)?)?;
    }
    Some(s)
}

/// The extreme rays of the pointed cone `{x ∈ R^D : a_i · x ≥ 0 for every row i}`, as
/// primitive integer vectors, in no particular order. Rows are inserted in the order
/// `order` (which must list every row index once).
///
/// Requires `rank(a) = D` (the cone is then pointed); returns
/// [`PolytopeError::NotFullDimensional`] with the rank otherwise (callers translate).
/// Fails with [`PolytopeError::LimitExceeded`] when more than `limits.max_dd_rays`
/// intermediate rays would be kept.
pub fn extreme_rays<I: ExactInt>(
    a: &[Vec<I>],
    order: &[usize],
    limits: &Limits,
) -> Result<Vec<Vec<I>>, PolytopeError> {
    Ok(extreme_rays_with_incidence(a, order, limits, &Progress::none())?.0)
}

/// The number of 64-bit limbs of the largest entry of `v` (at least 1).
fn limbs<I: ExactInt>(v: &[I]) -> u64 {
    v.iter().map(ExactInt::bit_length).max().unwrap_or(0) / 64 + 1
}

/// The estimated cost of multiplying integers of `a` and `b` limbs, in limb products:
/// schoolbook below 64 limbs, quasi-linear (FFT-like, `4 (a + b) log₂(a + b)`) above,
/// plus 4 for the allocation and dispatch of any big-integer operation (measured: with
/// one-limb entries the double description spends about 5 limb products' time per
/// product; without that overhead the 20-cross-polytope was charged 4 times too little
/// compared with 3000-digit entries).
fn mul_cost(a: u64, b: u64) -> u64 {
    let core = if a.min(b) <= 64 {
        a.saturating_mul(b)
    } else {
        let n = a.saturating_add(b);
        n.saturating_mul(4 * u64::from(64 - n.leading_zeros()))
    };
    core.saturating_add(4)
}

/// Charges `cost` work units against [`Limits::max_dd_work`], before the work is done.
fn charge(spent: &mut u64, cost: u64, limits: &Limits) -> Result<(), PolytopeError> {
    *spent = spent.saturating_add(cost);
    if *spent > limits.max_dd_work {
        return Err(PolytopeError::BudgetExceeded {
            what: "the estimated work of the double description (Limits::max_dd_work)",
            needed: *spent,
            limit: limits.max_dd_work,
        });
    }
    Ok(())
}

/// The most screened pairs of one insertion kept in memory (12 bytes each) for the work
/// after the budget's charge; past it the pairs are screened a second time instead.
const CACHED_PAIRS: usize = 1 << 21;

/// [`combine_with`] finding the rays' `i128` entries itself (the form the tests call).
#[cfg(test)]
fn combine<I: ExactInt>(vp: &I, vn: &I, rn: &[I], rp: &[I]) -> Vec<I> {
    let (sn, sp) = (small_row(rn), small_row(rp));
    combine_with(vp, vn, rn, rp, sn.as_deref(), sp.as_deref()).0
}

/// The entries of `r` as `i128`, when every one fits.
fn small_row<I: ExactInt>(r: &[I]) -> Option<Vec<i128>> {
    r.iter().map(ExactInt::to_i128).collect()
}

/// A greedy basis of the rows `a` in `order`: each row is kept when it is independent of
/// the rows kept before it, until `dd` are kept. Decided exactly in `i128`
/// ([`small_rank::Echelon`]) while the entries fit, by big-integer ranks otherwise.
fn greedy_basis<I: ExactInt>(a: &[Vec<I>], order: &[usize], dd: usize) -> Vec<usize> {
    let mut basis: Vec<usize> = Vec::with_capacity(dd);
    let mut echelon = Some(small_rank::Echelon::new());
    for &i in order {
        if basis.len() == dd {
            break;
        }
        let independent = match echelon.as_mut().and_then(|e| e.insert(&a[i])) {
            Some(b) => b,
            None => {
                echelon = None;
                basis.push(i);
                let ok = rank_int_of(a, basis.iter().copied()) == basis.len();
                basis.pop();
                ok
            }
        };
        if independent {
            basis.push(i);
        }
    }
    basis
}

/// The primitive integer vector of `vp·xn − vn·xp` (entrywise, `xn ∈ rn`, `xp ∈ rp`): the
/// combination of two rays of the double description that is tight on the inserted row.
/// In `i128` when every input is below `2^63` in magnitude (each entry is then below
/// `2^127`; gcd in 64 bits while the entries fit, else by the binary algorithm in 128),
/// else in big integers. `sn`, `sp` are [`small_row`] of `rn`, `rp` (kept with the rays);
/// returns the combination with its entries as `i128` when they all fit.
fn combine_with<I: ExactInt>(
    vp: &I,
    vn: &I,
    rn: &[I],
    rp: &[I],
    sn: Option<&[i128]>,
    sp: Option<&[i128]>,
) -> (Vec<I>, Option<Vec<i128>>) {
    const SMALL: u128 = 1 << 63;
    let small = |x: &I| x.to_i128().filter(|v| v.unsigned_abs() < SMALL);
    if let (Some(a), Some(b), Some(sn), Some(sp)) = (small(vp), small(vn), sn, sp) {
        let mut out: Vec<i128> = Vec::with_capacity(sn.len());
        let fits = sn.iter().zip(sp).all(|(&xn, &xp)| {
            if xn.unsigned_abs() < SMALL && xp.unsigned_abs() < SMALL {
                out.push(a * xn - b * xp);
                true
            } else {
                false
            }
        });
        if fits {
            // g divides every entry, and |x| / g ≤ |x| < 2^127
            incremental::make_primitive_i128(&mut out);
            return (out.iter().map(|&x| I::from_i128(x)).collect(), Some(out));
        }
    }
    let neg_vn = vn.neg();
    let mut r: Vec<I> = rn
        .iter()
        .zip(rp)
        .map(|(xn, xp)| {
            let mut t = vp.mul(xn);
            t.add_mul_assign(&neg_vn, xp);
            t
        })
        .collect();
    make_primitive(&mut r);
    let s = small_row(&r);
    (r, s)
}

/// [`extreme_rays`] together with, for each ray, the set of rows it is tight on (exact:
/// a row processed before a ray was created is tight on it iff tight on both rays it was
/// combined from, and later rows are tested directly).
fn extreme_rays_with_incidence<I: ExactInt>(
    a: &[Vec<I>],
    order: &[usize],
    limits: &Limits,
    progress: &Progress,
) -> Result<(Vec<Vec<I>>, Vec<BitSet>), PolytopeError> {
    let m = a.len();
    let dd = a.first().map_or(0, Vec::len);
    // a greedy basis in insertion order
    let basis = greedy_basis(a, order, dd);
    if basis.len() < dd {
        return Err(PolytopeError::NotFullDimensional {
            dim: dd,
            affine_dim: basis.len(),
        });
    }
    // initial simplicial cone: ray j is tight on every basis row but j
    let mut rays: Vec<Vec<I>> = Vec::with_capacity(dd);
    // each ray's entries as i128 when they all fit (the dot products and combinations in
    // machine words without converting big integers each time)
    let mut small: Vec<Option<Vec<i128>>> = Vec::with_capacity(dd);
    let mut zeros: Vec<BitSet> = Vec::with_capacity(dd);
    // in i128 when the basis rows fit (one elimination for all rays), else each ray by
    // big-integer cofactors
    let basis_small: Option<Vec<Vec<i128>>> = basis.iter().map(|&k| small_row(&a[k])).collect();
    let rays_small = basis_small.and_then(|b| {
        let rows: Vec<&[i128]> = b.iter().map(Vec::as_slice).collect();
        small_rank::simplex_rays(&rows)
    });
    for j in 0..dd {
        let r = if let Some(rs) = &rays_small {
            rs[j].iter().map(|&x| I::from_i128(x)).collect()
        } else {
            let others: Vec<&Vec<I>> = (0..dd).filter(|&k| k != j).map(|k| &a[basis[k]]).collect();
            let mut r = cofactor_vector_int(&others);
            if dot(&a[basis[j]], &r).sign() == Ordering::Less {
                r = r.iter().map(ExactInt::neg).collect();
            }
            make_primitive(&mut r);
            r
        };
        small.push(small_row(&r));
        rays.push(r);
        zeros.push(BitSet::from_indices(
            m,
            (0..dd).filter(|&k| k != j).map(|k| basis[k]),
        ));
    }
    let in_basis = BitSet::from_indices(m, basis.iter().copied());
    let words = m.div_ceil(64) as u64;
    let dd64 = dd as u64;
    // the rank test of adjacency eliminates rows of `a`: its products are of their size
    let a_limbs = a.iter().map(|r| limbs(r)).max().unwrap_or(1);
    // the rows modulo a prime (when every entry fits an i128), for a proof of adjacency
    // without big integers (see `rank_mod_p`)
    let a_mod: Option<Vec<Vec<u64>>> = a
        .iter()
        .map(|r| r.iter().map(|x| x.to_i128().map(residue)).collect())
        .collect();
    let mut spent = 0u64;
    for (done, &i) in order.iter().enumerate() {
        progress.report(DD_STAGE, done as u64, m as u64);
        if in_basis.contains(i) {
            continue;
        }
        let row = &a[i];
        // the budget, before the work: one dot product per ray
        let (row_limbs, ray_limbs) = (limbs(row), rays.iter().map(|r| limbs(r)).max().unwrap_or(1));
        charge(
            &mut spent,
            (rays.len() as u64).saturating_mul(dd64.saturating_mul(mul_cost(row_limbs, ray_limbs))),
            limits,
        )?;
        let row_small: Option<Vec<i128>> = row.iter().map(ExactInt::to_i128).collect();
        let vals: Vec<I> = rays
            .iter()
            .zip(&small)
            .map(|(r, rsm)| {
                row_small
                    .as_deref()
                    .and_then(|rs| match rsm {
                        Some(x) => dot_small(rs, x),
                        None => dot_i128(rs, r),
                    })
                    .map_or_else(|| dot(row, r), I::from_i128)
            })
            .collect();
        let (mut pos, mut neg, mut zer) = (Vec::new(), Vec::new(), Vec::new());
        for (k, v) in vals.iter().enumerate() {
            match v.sign() {
                Ordering::Greater => pos.push(k),
                Ordering::Less => neg.push(k),
                Ordering::Equal => zer.push(k),
            }
        }
        if neg.is_empty() {
            for &k in &zer {
                zeros[k].insert(i);
            }
            continue;
        }
        // a pair (p, n) needs D − 2 common tight rows; rows tight at no negative ray cannot
        // count, so one intersection with their union screens every positive ray at once
        let mut tight_at_neg = BitSet::new(m);
        for &n in &neg {
            tight_at_neg.union_with(&zeros[n]);
        }
        let (zs, ns, tn) = (&zeros, &neg, &tight_at_neg);
        // the negative rays n sharing at least D − 2 tight rows with p, with that number
        let candidates = move |p: usize| {
            let ns: &[usize] = if zs[p].and_count(tn) + 2 < dd {
                &[]
            } else {
                ns
            };
            ns.iter().filter_map(move |&n| {
                let c = zs[p].and_count(&zs[n]);
                (c + 2 >= dd).then_some((n, c as u64))
            })
        };
        // two tests of adjacency, both exact and equivalent for extreme rays of a pointed
        // cone: the algebraic one (the c common tight rows have rank D − 2) costs about
        // c·D² products of constraint entries, the combinatorial one (no third ray is tight on
        // all of them) one pass over the rays' incidence words; the cheaper is taken
        let val_limbs = limbs(&vals);
        let by_rank_cost =
            |c: u64| c.saturating_mul((dd64 * dd64).saturating_mul(mul_cost(a_limbs, a_limbs)));
        let by_incidence_cost = (rays.len() as u64).saturating_mul(words.saturating_mul(dd64));
        let by_rank = |c: u64| c <= 2 * dd64 && by_rank_cost(c) <= by_incidence_cost;
        // a combination: 2D products of a value and a ray entry, then D gcds
        let combine_cost = (2 * dd64)
            .saturating_mul(mul_cost(val_limbs, ray_limbs))
            .saturating_add(dd64.saturating_mul(mul_cost(
                val_limbs.saturating_add(ray_limbs),
                val_limbs.saturating_add(ray_limbs),
            )));
        // the budget, before the work: screening every pair (incidence words), then the
        // adjacency test and the combination of every pair that passes the screen
        charge(
            &mut spent,
            (pos.len() as u64)
                .saturating_mul(neg.len() as u64)
                .saturating_mul(words),
            limits,
        )?;
        // the pairs that pass the screen, kept for the work below (up to a cap; past it they
        // are screened again) so that each pair's incidence words are counted once
        let mut pair_work = 0u64;
        let mut pairs: Vec<(u32, u32, u32)> = Vec::new();
        let mut cached = true;
        for &p in &pos {
            for (n, c) in candidates(p) {
                let test = if by_rank(c) {
                    by_rank_cost(c)
                } else {
                    by_incidence_cost
                };
                pair_work = pair_work.saturating_add(test.saturating_add(combine_cost));
                if cached {
                    if pairs.len() < CACHED_PAIRS {
                        pairs.push((p as u32, n as u32, c as u32));
                    } else {
                        cached = false;
                        pairs = Vec::new();
                    }
                }
            }
        }
        charge(&mut spent, pair_work, limits)?;
        let mut new_rays = Vec::new();
        let mut new_small = Vec::new();
        let mut new_zeros = Vec::new();
        let mut scratch = Vec::new();
        let mut visit = |p: usize, n: usize, c: u64| -> Result<(), PolytopeError> {
            let by_incidence = || {
                (0..rays.len())
                    .all(|k| k == p || k == n || !zeros[p].and_is_subset(&zeros[n], &zeros[k]))
            };
            let adjacent = if by_rank(c) {
                // rank mod p ≤ rank ≤ D − 2 (p and n span a plane of the common
                // rows' kernel): D − 2 mod p proves it; otherwise the exact rank decides,
                // or the equivalent combinatorial test when its pass over the rays'
                // words costs less than the rank's charge (a big-integer elimination,
                // most of the time on the non-adjacent pairs of neighbourly polytopes)
                a_mod.as_ref().is_some_and(|am| {
                    rank_mod_p_in(am, zeros[p].and_iter(&zeros[n]), dd, &mut scratch) + 2 == dd
                }) || if (rays.len() as u64).saturating_mul(words) <= by_rank_cost(c) {
                    by_incidence()
                } else {
                    rank_int_of(a, zeros[p].and_iter(&zeros[n])) + 2 == dd
                }
            } else {
                by_incidence()
            };
            if !adjacent {
                return Ok(());
            }
            // (a·p) n − (a·n) p is tight on row i and a positive combination
            let (r, rs) = combine_with(
                &vals[p],
                &vals[n],
                &rays[n],
                &rays[p],
                small[n].as_deref(),
                small[p].as_deref(),
            );
            new_rays.push(r);
            new_small.push(rs);
            let mut z = zeros[p].and(&zeros[n]);
            z.insert(i);
            new_zeros.push(z);
            if pos.len() + zer.len() + new_rays.len() > limits.max_dd_rays {
                return Err(PolytopeError::LimitExceeded {
                    what: "the number of intermediate rays of the double description",
                    limit: limits.max_dd_rays,
                });
            }
            Ok(())
        };
        if cached {
            for &(p, n, c) in &pairs {
                visit(p as usize, n as usize, u64::from(c))?;
            }
        } else {
            for &p in &pos {
                for (n, c) in candidates(p) {
                    visit(p, n, c)?;
                }
            }
        }
        drop(pairs);
        let kept = pos.len() + zer.len() + new_rays.len();
        if kept > limits.max_dd_rays {
            return Err(PolytopeError::LimitExceeded {
                what: "the number of intermediate rays of the double description",
                limit: limits.max_dd_rays,
            });
        }
        let mut next_rays = Vec::with_capacity(kept);
        let mut next_small = Vec::with_capacity(kept);
        let mut next_zeros = Vec::with_capacity(kept);
        let mut old_rays: Vec<Option<Vec<I>>> = rays.into_iter().map(Some).collect();
        let mut old_zeros: Vec<Option<BitSet>> = zeros.into_iter().map(Some).collect();
        for &k in &pos {
            next_rays.extend(old_rays[k].take());
            next_small.push(small[k].take());
            next_zeros.extend(old_zeros[k].take());
        }
        for &k in &zer {
            next_rays.extend(old_rays[k].take());
            next_small.push(small[k].take());
            let mut z = old_zeros[k].take().unwrap_or_else(|| BitSet::new(m));
            z.insert(i);
            next_zeros.push(z);
        }
        next_rays.extend(new_rays);
        next_small.extend(new_small);
        next_zeros.extend(new_zeros);
        rays = next_rays;
        small = next_small;
        zeros = next_zeros;
    }
    progress.report(DD_STAGE, m as u64, m as u64);
    Ok((rays, zeros))
}

/// The Mersenne prime `2^61 − 1`, the modulus of [`rank_mod_p`].
const RANK_PRIME: u64 = (1 << 61) - 1;

/// `x mod RANK_PRIME` in `0..RANK_PRIME`.
fn residue(x: i128) -> u64 {
    x.rem_euclid(i128::from(RANK_PRIME)) as u64
}

/// `a · b mod RANK_PRIME` for `a, b < RANK_PRIME`, without a 128-bit division: with
/// `p = 2^61 − 1`, `2^61 ≡ 1`, so `x = hi·2^61 + lo ≡ hi + lo`, and for `x < p²`
/// that sum is below `2p`, one subtraction from reduced.
#[inline]
fn mul_mod(a: u64, b: u64) -> u64 {
    let x = u128::from(a) * u128::from(b);
    let r = (x as u64 & RANK_PRIME) + (x >> 61) as u64;
    if r >= RANK_PRIME {
        r - RANK_PRIME
    } else {
        r
    }
}

/// `a − b mod RANK_PRIME` for `a, b < RANK_PRIME`.
#[inline]
fn sub_mod(a: u64, b: u64) -> u64 {
    if a >= b {
        a - b
    } else {
        a + RANK_PRIME - b
    }
}

#[cfg(test)]
/// `a^-1 mod RANK_PRIME` for `a ≠ 0` (Fermat: `a^(p−2)`).
fn inv_mod(a: u64) -> u64 {
    let (mut r, mut b, mut e) = (1u64, a, RANK_PRIME - 2);
    while e > 0 {
        if e & 1 == 1 {
            r = mul_mod(r, b);
        }
        b = mul_mod(b, b);
        e >>= 1;
    }
    r
}

/// The rank over `Z/p` (`p =` [`RANK_PRIME`]) of the rows `sel` of `m` (residues, `cols`
/// columns), by fraction-free Gaussian elimination (each row below the pivot becomes
/// `piv · row − row[c] · prow`, which keeps the rank since `piv ≠ 0`; no inverses). Never
/// above the rank over `Q` (a nonzero minor mod `p` is a nonzero integer minor), so it
/// proves a lower bound on the rational rank.
#[cfg(test)]
fn rank_mod_p(m: &[Vec<u64>], sel: impl IntoIterator<Item = usize>, cols: usize) -> usize {
    rank_mod_p_in(m, sel, cols, &mut Vec::new())
}

/// [`rank_mod_p`] with the rows copied into `buf` (one flat buffer, reused across calls).
fn rank_mod_p_in(
    m: &[Vec<u64>],
    sel: impl IntoIterator<Item = usize>,
    cols: usize,
    buf: &mut Vec<u64>,
) -> usize {
    buf.clear();
    for i in sel {
        buf.extend_from_slice(&m[i][..cols]);
    }
    let n = buf.len() / cols.max(1);
    let mut rank = 0;
    for c in 0..cols {
        let Some(piv) = (rank..n).find(|&r| buf[r * cols + c] != 0) else {
            continue;
        };
        if piv != rank {
            for k in 0..cols {
                buf.swap(rank * cols + k, piv * cols + k);
            }
        }
        let (top, rest) = buf.split_at_mut((rank + 1) * cols);
        let prow = &top[rank * cols..];
        let pc = prow[c];
        for row in rest.chunks_exact_mut(cols) {
            let f = row[c];
            if f != 0 {
                for k in c..cols {
                    row[k] = sub_mod(mul_mod(pc, row[k]), mul_mod(f, prow[k]));
                }
            }
        }
        rank += 1;
        if rank == n {
            break;
        }
    }
    rank
}

/// The homogeneous generators of a polyhedron, as given or derived.
struct Homogeneous<Q: ExactScalar> {
    d: usize,
    /// Primitive integer `(t, t·v)` for points (t > 0) and `(0, r)` for rays.
    gens: Vec<Vec<Q::Int>>,
    /// The exact coordinates of each generator (the point, or the primitive ray direction).
    coords: Vec<Vec<Q>>,
    is_ray: Vec<bool>,
    /// The number of leading generators that are input rows (the rest are synthetic: the
    /// apex 0 of a cone given by rays only).
    n_input: usize,
    /// Distinct homogeneous rows `(b, −a)` among which every facet is (the inequalities of
    /// an H-representation these generators were computed from), or `None`.
    facet_candidates: Option<Vec<Vec<Q::Int>>>,
}

fn check_dim(d: usize, limits: &Limits) -> Result<(), PolytopeError> {
    if d < 1 {
        return Err(PolytopeError::DimensionTooSmall { dim: d });
    }
    if d > limits.max_dim {
        return Err(PolytopeError::DimensionTooLarge {
            dim: d,
            limit: limits.max_dim,
        });
    }
    Ok(())
}

pub(crate) fn from_generators<Q: ExactScalar>(
    rows: &[Generator<Q>],
    limits: &Limits,
    progress: &Progress,
    engine: Engine,
) -> Result<Polytope<Q>, PolytopeError> {
    let first = rows.first().ok_or(PolytopeError::Empty)?;
    let d = first.coords().len();
    check_dim(d, limits)?;
    // a repeated row is reported at its row, before a later row's error (one scan)
    let dup = |gens: &[Vec<Q::Int>]| {
        incremental::first_duplicate(gens)
            .map(|(row, first)| PolytopeError::Duplicate { row, first })
    };
    let mut h = Homogeneous::<Q> {
        d,
        gens: Vec::with_capacity(rows.len()),
        coords: Vec::with_capacity(rows.len()),
        is_ray: Vec::with_capacity(rows.len()),
        n_input: rows.len(),
        facet_candidates: None,
    };
    for (row, g) in rows.iter().enumerate() {
        let c = g.coords();
        if c.len() != d {
            return Err(dup(&h.gens).unwrap_or(PolytopeError::WrongLength {
                row,
                expected: d,
                got: c.len(),
            }));
        }
        let (hom, coords) = match g {
            Generator::Point(v) => (incremental::point_row(v), v.clone()),
            Generator::Ray(r) => {
                if r.iter().all(|x| x.is_zero()) {
                    return Err(dup(&h.gens).unwrap_or(PolytopeError::ZeroRay { row }));
                }
                let mut x = Vec::with_capacity(d + 1);
                x.push(Q::zero());
                x.extend(r.iter().cloned());
                let p = primitive_integer_vector(&x);
                let dir = p[1..].iter().map(Q::from_int).collect();
                (p, dir)
            }
        };
        h.gens.push(hom);
        h.coords.push(coords);
        h.is_ray.push(g.is_ray());
    }
    if let Some(e) = dup(&h.gens) {
        return Err(e);
    }
    let n_points = h.is_ray.iter().filter(|&&r| !r).count();
    if n_points == 0 {
        // a list of rays only: the cone with apex 0
        let mut apex = vec![Q::Int::zero(); d + 1];
        apex[0] = Q::Int::one();
        h.gens.push(apex);
        h.coords.push(vec![Q::zero(); d]);
        h.is_ray.push(false);
    } else if n_points == rows.len() && n_points < d + 1 {
        return Err(PolytopeError::TooFewPoints {
            dim: d,
            got: n_points,
        });
    }
    let (p, _) = build(h, limits, progress, engine)?;
    Ok(p)
}

/// Builds the polytope of homogeneous generators: facets by [`extreme_rays`], then the
/// extreme generators, incidences and edges. Returns the polytope and the homogeneous
/// facet rows `(b, −a)` in the polytope's facet order.
fn build<Q: ExactScalar>(
    mut h: Homogeneous<Q>,
    limits: &Limits,
    progress: &Progress,
    engine: Engine,
) -> Result<Built<Q>, PolytopeError> {
    let d = h.d;
    let ng = h.gens.len();
    let bounded = !h.is_ray.iter().any(|&r| r);
    // generators of an H-representation: its facets are among its rows (Auto only: a
    // forced route recomputes them, as the independent check of this shortcut)
    let known = match engine {
        Engine::Auto => h.facet_candidates.take(),
        _ => None,
    };
    let incremental = known.is_none()
        && bounded
        && match engine {
            // measured (BENCHMARKS: benches/hull.rs, same run): in 3D the incremental hull
            // wins from a few dozen points on; in 4–8D the double description wins on
            // small degenerate inputs (the 6-cube: 64 points, 12 facets of 32 points) and
            // the incremental hull on many points in general position
            Engine::Auto => d == 3,
            Engine::Incremental => d >= 2,
            Engine::Dd => false,
        };
    // insertion order: points in lexicographic order, then rays
    let order = if known.is_none() {
        incremental::lex_order(&h.coords, &h.is_ray)
    } else {
        Vec::new()
    };
    // d ≥ 4: the incremental hull on many points unless a sampled hyperplane is crowded
    // (degenerate input: cubes, grids; their triangulated facets explode), decided before
    // any hull work; if it runs out of budget, the double description gets the whole budget
    // again, so Auto refuses exactly what the double description refuses
    let mut tried = None;
    if bounded
        && known.is_none()
        && engine == Engine::Auto
        && d >= 4
        && ng >= auto_incremental_from(d)
        && !crowded(&h.gens, &h.coords, &order)
    {
        match incremental::facets(&h.gens, &order, limits, progress) {
            Ok(f) => tried = Some(f),
            Err(PolytopeError::BudgetExceeded { .. }) => {}
            Err(e) => return Err(e),
        }
    }
    // the incremental hull finds the rank itself (a greedy basis, the same error)
    let rank = if incremental || tried.is_some() {
        d + 1
    } else {
        small_rank::rank_small(&h.gens, 0..ng, d + 1).unwrap_or_else(|| rank_int(&h.gens))
    };
    if rank < d + 1 {
        return Err(PolytopeError::NotFullDimensional {
            dim: d,
            affine_dim: rank.saturating_sub(1),
        });
    }
    // the facet rows (b, −a) with the generators tight on each, ascending
    let mut facet_data: Vec<(Vec<Q::Int>, Vec<usize>)> = if let Some(f) = tried {
        f
    } else if let Some(candidates) = known {
        facets_among(&h.gens, candidates)
    } else if incremental {
        incremental::facets(&h.gens, &order, limits, progress)?
    } else if engine == Engine::Auto && d == 2 && bounded {
        // a polygon: O(n log n) by the monotone chain (the rank test above excluded
        // collinear input, so the chain closes)
        hull2d::polygon_facets(&h.gens, &order).ok_or(PolytopeError::NotFullDimensional {
            dim: d,
            affine_dim: 1,
        })?
    } else {
        let (dual, dual_zeros) = extreme_rays_with_incidence(&h.gens, &order, limits, progress)?;
        // drop the face at infinity (1, 0, …, 0)
        dual.into_iter()
            .zip(dual_zeros)
            .filter(|(f, _)| f[1..].iter().any(|x| !x.is_zero()))
            .map(|(f, z)| (f, z.iter().collect()))
            .collect()
    };
    // sort the facets lexicographically: (b, a), i.e. b ascending, then −a descending
    facet_data.sort_by(|(x, _), (y, _)| x[0].cmp(&y[0]).then_with(|| y[1..].cmp(&x[1..])));
    let (facets, facet_gens): (Vec<Vec<Q::Int>>, Vec<Vec<usize>>) = facet_data.into_iter().unzip();
    let normals: Vec<Vec<Q::Int>> = facets.iter().map(|f| f[1..].to_vec()).collect();
    // with points only, the homogeneous rank d + 1 makes P a full-dimensional polytope,
    // whose facet normals span R^d; only rays can make a lineality space
    if h.is_ray.iter().any(|&r| r) {
        let nrank = rank_int(&normals);
        if nrank < d {
            return Err(PolytopeError::Lineality {
                lineality_dim: d - nrank,
            });
        }
    }
    let nf = facets.len();
    // tight sets of every generator (ascending): the transpose of the facets' incidences
    let mut tight: Vec<Vec<usize>> = vec![Vec::new(); ng];
    for (f, gens) in facet_gens.iter().enumerate() {
        for &g in gens {
            tight[g].push(f);
        }
    }
    debug_assert!((0..ng).all(|g| (0..nf)
        .all(|f| tight[g].binary_search(&f).is_ok() == dot(&facets[f], &h.gens[g]).is_zero())));
    // a generator is extreme iff the normals of its facets have rank d (point) or d − 1
    // (ray); equivalently (a pointed polyhedron, no duplicate generators), iff no other
    // generator — for a ray: no other ray, as the face at infinity was dropped — is tight
    // on every facet through it. The rank is cheap for few facets, the count for many.
    let mut count = vec![0usize; ng];
    let normals_small: Option<Vec<Vec<i128>>> = normals.iter().map(|r| small_row(r)).collect();
    let extreme: Vec<bool> = (0..ng)
        .map(|g| {
            let need = if h.is_ray[g] { d - 1 } else { d };
            let t = &tight[g];
            if t.len() < need {
                return false;
            }
            if t.len() <= 2 * (d + 1) {
                let small = normals_small.as_ref().and_then(|ns| {
                    let mut e = small_rank::Echelon::new();
                    for &f in t {
                        if e.rank() == need {
                            break;
                        }
                        e.insert_small(&ns[f])?;
                    }
                    Some(e.rank())
                });
                let rank = small.unwrap_or_else(|| rank_int_of(&normals, t.iter().copied()));
                return rank == need;
            }
            // many facets: the count (a rank stopping at `need` is no cheaper in general:
            // the cross-polytope's normals (±1, …) in lexicographic order reach rank `need`
            // only after 2^(need − 1) of them)
            for &f in t {
                for &o in &facet_gens[f] {
                    count[o] += 1;
                }
            }
            let covered = facet_gens[t[0]]
                .iter()
                .any(|&o| o != g && count[o] == t.len() && (h.is_ray[o] || !h.is_ray[g]));
            for &f in t {
                for &o in &facet_gens[f] {
                    count[o] = 0;
                }
            }
            !covered
        })
        .collect();
    debug_assert!((0..ng).all(|g| {
        let need = if h.is_ray[g] { d - 1 } else { d };
        extreme[g] == (rank_int_of(&normals, tight[g].iter().copied()) == need)
    }));
    // vertices and rays in generator (= input) order
    let mut input_roles = Vec::with_capacity(h.n_input);
    let mut vertex_gen = Vec::new();
    let mut ray_gen = Vec::new();
    for (g, &is_extreme) in extreme.iter().enumerate() {
        let role = if !is_extreme {
            RowRole::RedundantGenerator
        } else if h.is_ray[g] {
            ray_gen.push(g);
            RowRole::Ray(ray_gen.len() - 1)
        } else {
            vertex_gen.push(g);
            RowRole::Vertex(vertex_gen.len() - 1)
        };
        if g < h.n_input {
            input_roles.push(role);
        }
    }
    let vertex_facets: Vec<Vec<usize>> = vertex_gen.iter().map(|&g| tight[g].clone()).collect();
    let ray_facets: Vec<Vec<usize>> = ray_gen.iter().map(|&g| tight[g].clone()).collect();
    let mut facet_vertices = vec![Vec::new(); nf];
    for (i, fs) in vertex_facets.iter().enumerate() {
        for &f in fs {
            facet_vertices[f].push(i);
        }
    }
    let mut facet_rays = vec![Vec::new(); nf];
    for (r, fs) in ray_facets.iter().enumerate() {
        for &f in fs {
            facet_rays[f].push(r);
        }
    }
    let (edges, ray_edges) = if d == 1 {
        // a segment or a half-line: the polyhedron itself is the only 1-face, and its two
        // extreme generators share no facet (each facet is one endpoint)
        let nv = vertex_gen.len();
        let pairs = (0..nv).flat_map(|i| (i + 1..nv).map(move |j| (i, j)));
        let to_rays = (0..nv).flat_map(|i| (0..ray_gen.len()).map(move |r| (i, r)));
        (pairs.collect(), to_rays.collect())
    } else {
        edges(d, &vertex_facets, &ray_facets, &facet_vertices, &facet_rays)
    };
    let inequalities = facets
        .iter()
        .map(|f| Inequality {
            b: Q::from_int(&f[0]),
            a: f[1..].iter().map(|x| Q::from_int(&x.neg())).collect(),
        })
        .collect();
    let p = Polytope {
        dim: d,
        vertices: vertex_gen.iter().map(|&g| h.coords[g].clone()).collect(),
        rays: ray_gen.iter().map(|&g| h.coords[g].clone()).collect(),
        facets: inequalities,
        facet_vertices,
        facet_rays,
        vertex_facets,
        ray_facets,
        edges,
        ray_edges,
        input_roles,
    };
    Ok((p, facets))
}

/// The facets among `candidates` (distinct homogeneous rows `(b, −a)` that include every
/// facet of the cone of `gens`, of rank `D`): the rows whose tight generators span a
/// hyperplane (rank `D − 1`), each with those generators, ascending. Exact: zero tests of
/// dot products and ranks, in `i128` while the entries fit.
fn facets_among<I: ExactInt>(
    gens: &[Vec<I>],
    candidates: Vec<Vec<I>>,
) -> Vec<(Vec<I>, Vec<usize>)> {
    let dd = gens.first().map_or(0, Vec::len);
    let small: Option<Vec<Vec<i128>>> = gens.iter().map(|g| small_row(g)).collect();
    candidates
        .into_iter()
        .filter_map(|c| {
            let cs = small_row(&c);
            let tight: Vec<usize> = (0..gens.len())
                .filter(|&g| {
                    match (&cs, &small) {
                        (Some(a), Some(s)) => dot_small(a, &s[g]).map(|v| v == 0),
                        _ => None,
                    }
                    .unwrap_or_else(|| dot(&c, &gens[g]).is_zero())
                })
                .collect();
            let need = dd - 1;
            let rank = small
                .as_ref()
                .and_then(|s| {
                    let mut e = small_rank::Echelon::new();
                    for &g in &tight {
                        if e.rank() == need {
                            break;
                        }
                        e.insert_small(&s[g])?;
                    }
                    Some(e.rank())
                })
                .unwrap_or_else(|| rank_int_of(gens, tight.iter().copied()));
            (rank == need).then_some((c, tight))
        })
        .collect()
}

/// The edges of a polyhedron from its incidences: `u` and `w` span an edge iff the smallest
/// face containing both (the generators tight on every facet through both) is `{u, w}`.
/// Works per vertex on the generators sharing at least `d − 1` facets with it (an edge of
/// a `d`-polyhedron lies on at least `d − 1` facets, and a set of common facets that is a
/// superset of an edge's is at least as large, so the others can neither be an edge nor
/// hide one), in time `O(Σ_u (Σ_{f ∋ u} |f| + k_u² · deg_u / 64))` with `k_u` that number.
#[allow(clippy::type_complexity)]
fn edges(
    d: usize,
    vertex_facets: &[Vec<usize>],
    ray_facets: &[Vec<usize>],
    facet_vertices: &[Vec<usize>],
    facet_rays: &[Vec<usize>],
) -> (Vec<(usize, usize)>, Vec<(usize, usize)>) {
    let nv = vertex_facets.len();
    let ng = nv + ray_facets.len();
    let need = d.saturating_sub(1).max(1);
    let mut edges = Vec::new();
    let mut ray_edges = Vec::new();
    // few generators on many facets (cross-polytopes, simplicial polytopes with few
    // vertices): one facet set per generator and word operations are cheaper than the
    // counting below, which visits every generator of every facet at u (Σ_f |f|² in all)
    let nf = facet_vertices.len();
    let words = nf.div_ceil(64);
    let counting: usize = facet_vertices
        .iter()
        .zip(facet_rays)
        .map(|(v, r)| v.len() * (v.len() + r.len()))
        .sum();
    if nv.saturating_mul(ng).saturating_mul(words) <= counting {
        let sets: Vec<BitSet> = vertex_facets
            .iter()
            .chain(ray_facets)
            .map(|fs| BitSet::from_indices(nf, fs.iter().copied()))
            .collect();
        let mut cand: Vec<usize> = Vec::new();
        for u in 0..nv {
            // the generators sharing at least d − 1 facets with u
            cand.clear();
            cand.extend((0..ng).filter(|&w| w != u && sets[u].and_count(&sets[w]) >= need));
            for &w in &cand {
                if w < u {
                    continue; // each bounded edge once, from its smaller end
                }
                // maximal: no other candidate lies on every facet through u and w
                let maximal = cand
                    .iter()
                    .all(|&o| o == w || !sets[u].and_is_subset(&sets[w], &sets[o]));
                if maximal {
                    if w < nv {
                        edges.push((u, w));
                    } else {
                        ray_edges.push((u, w - nv));
                    }
                }
            }
        }
        edges.sort_unstable();
        ray_edges.sort_unstable();
        return (edges, ray_edges);
    }
    // generator ids: vertices 0..nv, rays nv..; `shared[w]`: facets of u through w
    let mut shared = vec![0usize; ng];
    let mut touched: Vec<usize> = Vec::new();
    let mut slot = vec![usize::MAX; ng];
    for (u, fu) in vertex_facets.iter().enumerate() {
        let others = |f: usize| {
            facet_vertices[f]
                .iter()
                .copied()
                .filter(move |&w| w != u)
                .chain(facet_rays[f].iter().map(move |&r| nv + r))
        };
        for &f in fu {
            for w in others(f) {
                if shared[w] == 0 {
                    touched.push(w);
                }
                shared[w] += 1;
            }
        }
        // the local incidences of the generators with enough common facets: which facets
        // of u each lies on
        touched.sort_unstable();
        let mut cand: Vec<(usize, BitSet)> = Vec::new();
        for &w in &touched {
            if shared[w] >= need {
                slot[w] = cand.len();
                cand.push((w, BitSet::new(fu.len())));
            }
        }
        for (k, &f) in fu.iter().enumerate() {
            for w in others(f) {
                if slot[w] != usize::MAX {
                    cand[slot[w]].1.insert(k);
                }
            }
        }
        for &w in &touched {
            shared[w] = 0;
            slot[w] = usize::MAX;
        }
        touched.clear();
        for (i, (w, s)) in cand.iter().enumerate() {
            if *w < u && *w < nv {
                continue; // each bounded edge once, from its smaller end
            }
            let maximal = cand
                .iter()
                .enumerate()
                .all(|(j, (_, t))| j == i || !s.is_subset(t));
            if maximal {
                if *w < nv {
                    edges.push((u, *w));
                } else {
                    ray_edges.push((u, *w - nv));
                }
            }
        }
    }
    edges.sort_unstable();
    ray_edges.sort_unstable();
    (edges, ray_edges)
}

pub(crate) fn from_inequalities<Q: ExactScalar>(
    rows: &[Inequality<Q>],
    limits: &Limits,
    progress: &Progress,
) -> Result<Polytope<Q>, PolytopeError> {
    let first = rows.first().ok_or(PolytopeError::Empty)?;
    let d = first.a.len();
    check_dim(d, limits)?;
    // homogeneous constraint rows (b, −a): b·t − a·y ≥ 0; row 0 is t ≥ 0
    let mut cons: Vec<Vec<Q::Int>> = Vec::with_capacity(rows.len() + 1);
    let mut t_row = vec![Q::Int::zero(); d + 1];
    t_row[0] = Q::Int::one();
    cons.push(t_row);
    let mut row_key: Vec<Option<Vec<Q::Int>>> = Vec::with_capacity(rows.len());
    for (row, ineq) in rows.iter().enumerate() {
        if ineq.a.len() != d {
            return Err(PolytopeError::WrongLength {
                row,
                expected: d,
                got: ineq.a.len(),
            });
        }
        if ineq.a.iter().all(|x| x.is_zero()) {
            if ineq.b.sign() == Ordering::Less {
                return Err(PolytopeError::ContradictoryRow { row });
            }
            row_key.push(None);
            continue;
        }
        let mut x = Vec::with_capacity(d + 1);
        x.push(ineq.b.clone());
        x.extend(ineq.a.iter().map(|v| v.neg()));
        let p = primitive_integer_vector(&x);
        cons.push(p.clone());
        row_key.push(Some(p));
    }
    let rank = rank_int(&cons);
    if rank < d + 1 {
        // the normals leave a lineality space L; the polyhedron is empty iff its section
        // by L^⊥ is, and that section is pointed, so decide emptiness there
        let lineality_dim = d + 1 - rank;
        let mut pointed = cons.clone();
        for l in null_space_int::<Q::Int, Q>(&cons, d + 1) {
            pointed.push(l.iter().map(ExactInt::neg).collect());
            pointed.push(l);
        }
        let order: Vec<usize> = (0..pointed.len()).collect();
        let ext = extreme_rays_with_incidence(&pointed, &order, limits, progress)?.0;
        return Err(if ext.iter().all(|r| r[0].is_zero()) {
            PolytopeError::Infeasible
        } else {
            PolytopeError::Lineality { lineality_dim }
        });
    }
    let order: Vec<usize> = (0..cons.len()).collect();
    let ext = extreme_rays_with_incidence(&cons, &order, limits, progress)?.0;
    // generators: (t, y) with t > 0 a vertex y/t, t = 0 a ray y; vertices sorted. Each
    // extreme ray is primitive with t ≥ 0, so it is already the homogeneous generator
    // (the primitive integer vector of (1, y/t), resp. (0, y)).
    let mut pts: Vec<(Vec<Q>, Vec<Q::Int>)> = Vec::new();
    let mut rys: Vec<Vec<Q::Int>> = Vec::new();
    for r in ext {
        if r[0].is_zero() {
            rys.push(r);
        } else {
            let t = Q::from_int(&r[0]);
            pts.push((r[1..].iter().map(|x| Q::from_int(x).div(&t)).collect(), r));
        }
    }
    if pts.is_empty() {
        return Err(PolytopeError::Infeasible);
    }
    pts.sort_by(|a, b| a.0.cmp(&b.0));
    rys.sort();
    // the facets are among the distinct input rows (kept in row order)
    let mut seen = std::collections::HashSet::new();
    let candidates: Vec<Vec<Q::Int>> = row_key
        .iter()
        .flatten()
        .filter(|k| seen.insert(*k))
        .cloned()
        .collect();
    let mut h = Homogeneous::<Q> {
        d,
        gens: Vec::with_capacity(pts.len() + rys.len()),
        coords: Vec::with_capacity(pts.len() + rys.len()),
        is_ray: Vec::with_capacity(pts.len() + rys.len()),
        n_input: 0,
        facet_candidates: Some(candidates),
    };
    for (p, g) in pts {
        h.gens.push(g);
        h.coords.push(p);
        h.is_ray.push(false);
    }
    for r in rys {
        h.coords.push(r[1..].iter().map(Q::from_int).collect());
        h.gens.push(r);
        h.is_ray.push(true);
    }
    let (mut p, facet_rows) = build(h, limits, progress, Engine::of(limits.algorithm))?;
    // every facet is defined by some input row; facets follow the first such row
    let index: HashMap<&Vec<Q::Int>, usize> =
        facet_rows.iter().enumerate().map(|(k, f)| (f, k)).collect();
    let mut first_row = vec![usize::MAX; facet_rows.len()];
    let mut row_facet = vec![None; rows.len()];
    for (row, key) in row_key.iter().enumerate() {
        if let Some(&k) = key.as_ref().and_then(|key| index.get(key)) {
            if first_row[k] == usize::MAX {
                first_row[k] = row;
                row_facet[row] = Some(k);
            }
        }
    }
    debug_assert!(first_row.iter().all(|&r| r != usize::MAX));
    let mut perm: Vec<usize> = (0..facet_rows.len()).collect();
    perm.sort_by_key(|&k| first_row[k]);
    let mut new_of_old = vec![0; perm.len()];
    for (new, &old) in perm.iter().enumerate() {
        new_of_old[old] = new;
    }
    p.reorder_facets(&perm, &new_of_old);
    p.input_roles = row_facet
        .iter()
        .map(|f| match f {
            Some(k) => RowRole::Facet(new_of_old[*k]),
            None => RowRole::RedundantInequality,
        })
        .collect();
    Ok(p)
}

impl<Q: ExactScalar> Polytope<Q> {
    /// Renumbers the facets: new facet `k` is old facet `perm[k]`.
    fn reorder_facets(&mut self, perm: &[usize], new_of_old: &[usize]) {
        self.facets = perm.iter().map(|&k| self.facets[k].clone()).collect();
        self.facet_vertices = perm
            .iter()
            .map(|&k| self.facet_vertices[k].clone())
            .collect();
        self.facet_rays = perm.iter().map(|&k| self.facet_rays[k].clone()).collect();
        for fs in self
            .vertex_facets
            .iter_mut()
            .chain(self.ray_facets.iter_mut())
        {
            for f in fs.iter_mut() {
                *f = new_of_old[*f];
            }
            fs.sort_unstable();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::{gcd_u128, Int, Rational, Scalar};

    fn q(n: i64) -> Rational {
        Rational::from_i64(n)
    }
    fn pts(v: &[&[i64]]) -> Vec<Vec<Rational>> {
        v.iter()
            .map(|r| r.iter().map(|&x| q(x)).collect())
            .collect()
    }

    #[test]
    fn square_from_points_with_interior_and_edge_points() {
        // hand: the square [0,2]^2; (1,1) is interior, (1,0) lies on the edge y = 0
        let p = Polytope::from_vertices(&pts(&[
            &[0, 0],
            &[2, 0],
            &[1, 1],
            &[2, 2],
            &[1, 0],
            &[0, 2],
        ]))
        .unwrap();
        assert_eq!(p.vertices().len(), 4);
        assert_eq!(p.facets().len(), 4);
        assert_eq!(p.redundant_rows(), vec![2, 4]);
        assert_eq!(p.edges().len(), 4);
        // facets sorted by (b, a) with a·y ≤ b: (0;-1,0) (0;0,-1) (2;0,1) (2;1,0)
        let rows: Vec<(Rational, Vec<Rational>)> = p
            .facets()
            .iter()
            .map(|f| (f.b.clone(), f.a.clone()))
            .collect();
        assert_eq!(
            rows,
            vec![
                (q(0), vec![q(-1), q(0)]),
                (q(0), vec![q(0), q(-1)]),
                (q(2), vec![q(0), q(1)]),
                (q(2), vec![q(1), q(0)]),
            ]
        );
    }

    fn cube() -> Vec<Vec<Rational>> {
        (0..8)
            .map(|k| (0..3).map(|b| q((k >> b) & 1)).collect())
            .collect()
    }

    /// Everything a polytope carries, for comparing two constructions.
    #[allow(clippy::type_complexity)]
    fn parts(
        p: &Polytope<Rational>,
    ) -> (
        Vec<Vec<Rational>>,
        Vec<Vec<Rational>>,
        Vec<(Rational, Vec<Rational>)>,
        Vec<Vec<usize>>,
        Vec<Vec<usize>>,
        Vec<(usize, usize)>,
        Vec<(usize, usize)>,
        Vec<RowRole>,
    ) {
        (
            p.vertices().to_vec(),
            p.rays().to_vec(),
            p.facets()
                .iter()
                .map(|f| (f.b.clone(), f.a.clone()))
                .collect(),
            p.vertex_facets().to_vec(),
            p.ray_facets().to_vec(),
            p.edges().to_vec(),
            p.ray_edges().to_vec(),
            p.input_roles().to_vec(),
        )
    }

    /// The shortcuts of the default route (ranks and the initial cone in `i128`, edges by
    /// facet sets, the facets of an H-representation found among its rows) give the same
    /// polytope as the forced double description, which recomputes all of it the plain
    /// way: cross-polytopes and cubes in 2–8D (by hand: the d-cross-polytope has 2d
    /// vertices, 2^d facets and 2d(d − 1) edges, every pair but the antipodal ones; the
    /// d-cube 2^d vertices, 2d facets, d·2^(d−1) edges), from points with a redundant
    /// centre, from their inequalities with a repeated and an implied row, scaled by 2^100
    /// (beyond i128), and unbounded (the orthant cut by x_1 + x_2 ≤ 1).
    #[test]
    fn default_shortcuts_agree_with_the_double_description() {
        let none = Progress::none();
        let dd_limits = Limits {
            algorithm: crate::polytope::HullAlgorithm::Dd,
            ..Limits::default()
        };
        let check_v = |rows: &[Generator<Rational>]| {
            let a = Polytope::from_generators(rows).unwrap();
            let b = Polytope::from_generators_with(rows, &dd_limits, &none).unwrap();
            assert_eq!(parts(&a), parts(&b));
            a
        };
        let check_h = |rows: &[Inequality<Rational>]| {
            let a = Polytope::from_inequalities(rows).unwrap();
            let b = Polytope::from_inequalities_with(rows, &dd_limits, &none).unwrap();
            assert_eq!(parts(&a), parts(&b));
            a
        };
        let unit = |d: usize, i: usize, s: i64| -> Vec<Rational> {
            (0..d).map(|j| q(if j == i { s } else { 0 })).collect()
        };
        for d in 2..=8usize {
            for scale in [q(1), Rational::from_int(&Int::from_i128(1 << 100))] {
                // the cross-polytope ±scale·e_i and its centre
                let mut cross: Vec<Generator<Rational>> = (0..2 * d)
                    .map(|k| {
                        let v = unit(d, k / 2, if k % 2 == 0 { 1 } else { -1 });
                        Generator::Point(v.iter().map(|x| x.mul(&scale)).collect())
                    })
                    .collect();
                cross.push(Generator::Point(vec![q(0); d]));
                let p = check_v(&cross);
                assert_eq!(
                    (p.vertices().len(), p.facets().len(), p.edges().len()),
                    (2 * d, 1 << d, 2 * d * (d - 1))
                );
                assert_eq!(p.redundant_rows(), vec![2 * d]);
                let mut ineqs = p.facets().to_vec();
                ineqs.push(ineqs[0].clone());
                ineqs.push(Inequality {
                    a: unit(d, 0, 1),
                    b: scale.mul(&q(2)),
                });
                let h = check_h(&ineqs);
                assert_eq!(h.vertices().len(), 2 * d);
                if d <= 6 {
                    let cube: Vec<Generator<Rational>> = (0..1usize << d)
                        .map(|k| {
                            let v = (0..d).map(|b| q(((k >> b) & 1) as i64).mul(&scale));
                            Generator::Point(v.collect())
                        })
                        .collect();
                    let c = check_v(&cube);
                    assert_eq!(
                        (c.vertices().len(), c.facets().len(), c.edges().len()),
                        (1 << d, 2 * d, d << (d - 1))
                    );
                    check_h(c.facets());
                }
            }
            // unbounded: y ≥ 0 and y_1 + y_2 ≤ 1
            let mut ineqs: Vec<Inequality<Rational>> = (0..d)
                .map(|i| Inequality {
                    a: unit(d, i, -1),
                    b: q(0),
                })
                .collect();
            let mut cut = unit(d, 0, 1);
            cut[1] = q(1);
            ineqs.push(Inequality { a: cut, b: q(1) });
            let u = check_h(&ineqs);
            assert_eq!(u.rays().len(), d - 2);
        }
    }

    #[test]
    fn progress_reports_every_inserted_row() {
        use std::sync::Mutex;
        let seen = Mutex::new(Vec::new());
        let hook = |s: &str, d: u64, t: u64| seen.lock().unwrap().push((s.to_string(), d, t));
        let progress = Progress::new(&hook);
        let rows: Vec<Generator<Rational>> = cube().into_iter().map(Generator::Point).collect();
        let dd_limits = Limits {
            algorithm: crate::polytope::HullAlgorithm::Dd,
            ..Limits::default()
        };
        let p = Polytope::from_generators_with(&rows, &dd_limits, &progress).unwrap();
        assert_eq!(p.facets().len(), 6);
        // hand: one report before each of the 8 generators is inserted, then 8 of 8
        let dd = |n: u64| (0..=n).map(move |d| (DD_STAGE.to_string(), d, n));
        assert_eq!(*seen.lock().unwrap(), dd(8).collect::<Vec<_>>());
        seen.lock().unwrap().clear();
        // hand: the cube's 6 inequalities plus t ≥ 0 are 7 rows (H→V), then the facets
        // are recomputed from the 8 vertices (V→H)
        let ineqs: Vec<Inequality<Rational>> = p.facets().to_vec();
        Polytope::from_inequalities_with(&ineqs, &dd_limits, &progress).unwrap();
        assert_eq!(
            *seen.lock().unwrap(),
            dd(7).chain(dd(8)).collect::<Vec<_>>()
        );
    }

    #[test]
    fn work_budget_fails_before_the_work_and_deterministically() {
        let rows: Vec<Generator<Rational>> = cube().into_iter().map(Generator::Point).collect();
        let none = Progress::none();
        let with = |max_dd_work| {
            let limits = Limits {
                max_dd_work,
                ..Limits::default()
            };
            Polytope::from_generators_with(&rows, &limits, &none)
        };
        // a budget of 0 fails at the first charge, and the same way every time
        let e = with(0).unwrap_err();
        assert_eq!(with(0).unwrap_err(), e);
        let PolytopeError::BudgetExceeded {
            needed, limit: 0, ..
        } = e
        else {
            panic!("expected BudgetExceeded, got {e:?}");
        };
        assert!(needed > 0);
        // raising the budget to what was needed passes that charge: the run gets further
        // (needs more) or succeeds; the cube needs far less than the default
        match with(needed) {
            Err(PolytopeError::BudgetExceeded { needed: more, .. }) => assert!(more > needed),
            Err(other) => panic!("unexpected {other:?}"),
            Ok(_) => {}
        }
        assert!(with(crate::polytope::DEFAULT_MAX_DD_WORK).is_ok());
        // the 2D monotone chain does no double description and ignores the budget
        let square: Vec<Generator<Rational>> = pts(&[&[0, 0], &[1, 0], &[0, 1], &[1, 1]])
            .into_iter()
            .map(Generator::Point)
            .collect();
        let limits = Limits {
            max_dd_work: 0,
            ..Limits::default()
        };
        assert!(Polytope::from_generators_with(&square, &limits, &none).is_ok());
    }

    #[test]
    fn extreme_rays_of_orthant() {
        // hand: {x ≥ 0} in R^3 has the unit vectors as extreme rays
        let a: Vec<Vec<Int>> = (0..3)
            .map(|i| (0..3).map(|j| Int::from_i64((i == j) as i64)).collect())
            .collect();
        let mut r = extreme_rays(&a, &[0, 1, 2], &Limits::default()).unwrap();
        r.sort();
        assert_eq!(r, {
            let mut e = a.clone();
            e.sort();
            e
        });
    }

    /// The modular rank is a lower bound of the rational rank, equal on small entries.
    /// By hand: `(1,2,3), (2,4,6)` are parallel (rank 1); `e1, e2, e1 + e2` span a plane
    /// (rank 2); `(1,0,0), (0,1,0), (0,0,1)` rank 3; the row `(p, 0, 0)` is nonzero over Q
    /// (rank 1) but zero mod p (rank 0); residues of negative entries are `p − |x|`.
    #[test]
    fn rank_mod_p_is_a_lower_bound() {
        let p = i128::from(RANK_PRIME);
        let res = |rows: &[&[i128]]| -> Vec<Vec<u64>> {
            rows.iter()
                .map(|r| r.iter().map(|&x| residue(x)).collect())
                .collect()
        };
        assert_eq!(rank_mod_p(&res(&[&[1, 2, 3], &[2, 4, 6]]), 0..2, 3), 1);
        let plane = res(&[&[1, 0, 0], &[0, 1, 0], &[1, 1, 0]]);
        assert_eq!(rank_mod_p(&plane, 0..3, 3), 2);
        assert_eq!(rank_mod_p(&plane, [0, 2], 3), 2);
        let id = res(&[&[1, 0, 0], &[0, 1, 0], &[0, 0, 1]]);
        assert_eq!(rank_mod_p(&id, 0..3, 3), 3);
        assert_eq!(rank_mod_p(&res(&[&[p, 0, 0]]), 0..1, 3), 0);
        assert_eq!(residue(-1), RANK_PRIME - 1);
        assert_eq!(rank_mod_p(&res(&[&[-1, 1], &[1, -1]]), 0..2, 2), 1);
        assert_eq!(mul_mod(inv_mod(12345), 12345), 1);
        // the reduction without division against u128 `%`, at the extremes of its range
        for (a, b) in [
            (RANK_PRIME - 1, RANK_PRIME - 1),
            (RANK_PRIME - 1, 2),
            (1 << 60, 1 << 60),
            (0, 5),
            (123_456_789, 987_654_321),
        ] {
            let by_div = (u128::from(a) * u128::from(b) % u128::from(RANK_PRIME)) as u64;
            assert_eq!(mul_mod(a, b), by_div);
        }
        assert_eq!(sub_mod(3, 5), RANK_PRIME - 2);
    }

    /// The machine-word combination equals the big-integer one (by hand: `3·(2, 4) −
    /// (−1)·(−2, 6) = (4, 18)`, primitive `(2, 9)`), also when one entry is too large for it.
    #[test]
    fn combine_small_and_big_agree() {
        let v = |x: &[i64]| x.iter().map(|&y| Int::from_i64(y)).collect::<Vec<Int>>();
        let r = combine(
            &Int::from_i64(3),
            &Int::from_i64(-1),
            &v(&[2, 4]),
            &v(&[-2, 6]),
        );
        assert_eq!(r, v(&[2, 9]));
        // 2^62 · 4 is beyond the i128 route's inputs: the same value by big integers
        let big = Int::from_i128(1 << 62).mul(&Int::from_i64(4));
        let r = combine(
            &Int::from_i64(3),
            &Int::from_i64(-1),
            &[big.clone(), Int::from_i64(4)],
            &v(&[0, 6]),
        );
        let expect_first = big.mul(&Int::from_i64(3));
        // gcd(3·2^64, 18) = 6: (2^63, 3)
        assert_eq!(
            r,
            vec![expect_first.div_exact(&Int::from_i64(6)), Int::from_i64(3)]
        );
        assert_eq!(gcd_u128(12, 18), 6);
        assert_eq!(gcd_u128(0, 7), 7);
        assert_eq!(gcd_u128(1 << 100, 3 << 90), 1 << 90);
    }
}
