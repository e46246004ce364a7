//! The exact convex hull of points in the plane in `O(n log n)` (Andrew's monotone chain).
//!
//! The double description method inserts one point at a time and, without conflict
//! lists, compares every new point with every current edge: quadratic work in the number
//! of hull edges (and more, through the incidence screening). A polygon needs none of
//! that: after sorting the points lexicographically, one sweep builds the lower and the
//! upper chain, and a second sweep finds the points lying on an edge between its ends.
//!
//! Every predicate is the sign of a 3×3 integer determinant `det[g_a; g_b; g_c]` of the
//! homogeneous rows `g = (t, t·x, t·y)` (`t > 0`) that [`super::dd`] builds; its sign is
//! the orientation of the three points, since each row is a positive multiple of
//! `(1, x, y)`. The facet of an edge `a → b` (counter-clockwise) is the primitive part of
//! the cross product `g_a × g_b`, which is the unique primitive extreme ray of the dual
//! cone the double description would find for it: `(g_a × g_b)·g = det[g_a; g_b; g] ≥ 0`
//! for every generator, with equality exactly on the edge's line.

use crate::scalar::{make_primitive, ExactInt};
use std::cmp::Ordering;

/// `g_a × g_b` for homogeneous rows of length 3.
fn cross<I: ExactInt>(a: &[I], b: &[I]) -> Vec<I> {
    let c = |i: usize, j: usize| {
        let mut t = a[i].mul(&b[j]);
        t.sub_mul_assign(&a[j], &b[i]);
        t
    };
    vec![c(1, 2), c(2, 0), c(0, 1)]
}

/// The sign of `det[a; b; c]`: `Greater` iff `c` lies to the left of the line `a → b`.
fn orientation<I: ExactInt>(a: &[I], b: &[I], c: &[I]) -> Ordering {
    let h = cross(a, b);
    let mut s = I::zero();
    for (x, y) in h.iter().zip(c) {
        s.add_mul_assign(x, y);
    }
    s.sign()
}

/// The strict chain (no three consecutive points collinear) of the points
/// `sorted[k]`, `k` running through `ks`, turning left at every inner vertex. Returns the
/// chain as positions `k` in `sorted`.
fn chain<I: ExactInt>(
    gens: &[Vec<I>],
    sorted: &[usize],
    ks: impl Iterator<Item = usize>,
) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::new();
    for k in ks {
        while out.len() >= 2 {
            let (a, b) = (out[out.len() - 2], out[out.len() - 1]);
            if orientation(&gens[sorted[a]], &gens[sorted[b]], &gens[sorted[k]])
                == Ordering::Greater
            {
                break;
            }
            out.pop();
        }
        out.push(k);
    }
    out
}

/// The facets of the polygon `conv{g : g ∈ gens}` of homogeneous point rows
/// `(t, t·x, t·y)`, `t > 0`, pairwise distinct, not all collinear.
///
/// `sorted` lists every row index once, in lexicographic order of the points `(x, y)`.
/// Returns, in counter-clockwise order from the lexicographically smallest point, each
/// facet as its primitive homogeneous row `h = (b, −a)` (`h·g ≥ 0` for every row, meaning
/// `a·y ≤ b`) together with the ascending row indices `g` with `h·g = 0` (the edge's two
/// ends and every point between them). Returns `None` if the points are collinear.
///
/// Time `O(n log n)` for the caller's sort plus `O(n)` orientation tests here, each a
/// handful of products of the rows' integers.
pub(crate) fn polygon_facets<I: ExactInt>(
    gens: &[Vec<I>],
    sorted: &[usize],
) -> Option<Vec<(Vec<I>, Vec<usize>)>> {
    let n = sorted.len();
    if n < 3 {
        return None;
    }
    let lower = chain(gens, sorted, 0..n);
    let upper = chain(gens, sorted, (0..n).rev());
    // the two chains share their ends; a polygon has at least three edges
    if lower.len() + upper.len() < 5 {
        return None;
    }
    let mut facets: Vec<(Vec<I>, Vec<usize>)> = Vec::with_capacity(lower.len() + upper.len());
    for c in [&lower, &upper] {
        for w in c.windows(2) {
            let (a, b) = (sorted[w[0]], sorted[w[1]]);
            let mut h = cross(&gens[a], &gens[b]);
            make_primitive(&mut h);
            facets.push((h, vec![a, b]));
        }
    }
    // points strictly between the ends of an edge (in lexicographic order, which orders
    // the points of a line along it) and on its line lie on that edge
    let n_lower = lower.len() - 1;
    let up_asc: Vec<usize> = upper.iter().rev().copied().collect();
    for (c, first_facet, ascending) in [(&lower, 0, true), (&up_asc, n_lower, false)] {
        let mut e = 0;
        for k in 0..n {
            while e + 2 < c.len() && c[e + 1] <= k {
                e += 1;
            }
            if k <= c[e] || k >= c[e + 1] {
                continue;
            }
            let (a, b) = (sorted[c[e]], sorted[c[e + 1]]);
            if orientation(&gens[a], &gens[b], &gens[sorted[k]]) == Ordering::Equal {
                // up_asc runs against the upper chain's facet order
                let f = if ascending {
                    first_facet + e
                } else {
                    first_facet + (c.len() - 2 - e)
                };
                facets[f].1.push(sorted[k]);
            }
        }
    }
    for (_, tight) in &mut facets {
        tight.sort_unstable();
    }
    Some(facets)
}

#[cfg(test)]
mod tests {
    use super::polygon_facets;
    use crate::polytope::dd::{from_generators, Engine};
    use crate::polytope::{Generator, Limits, Polytope, PolytopeError, RowRole};
    use crate::progress::Progress;
    use crate::scalar::{ExactInt, Int, Rational, Scalar};
    use proptest::prelude::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::from_i64(n).div(&Rational::from_i64(d))
    }

    fn both(pts: &[Vec<Rational>]) -> [Result<Polytope<Rational>, PolytopeError>; 2] {
        let rows: Vec<Generator<Rational>> = pts.iter().cloned().map(Generator::Point).collect();
        let l = Limits::default();
        let none = Progress::none();
        [
            from_generators(&rows, &l, &none, Engine::Auto),
            from_generators(&rows, &l, &none, Engine::Dd),
        ]
    }

    /// Every field of the two polytopes (or the two errors) is equal; the `Debug` text
    /// lists every field of `Polytope`, exactly (rationals print as `n/d`).
    fn assert_same(pts: &[Vec<Rational>]) -> Result<Polytope<Rational>, PolytopeError> {
        let [fast, dd] = both(pts);
        assert_eq!(format!("{fast:?}"), format!("{dd:?}"), "on {pts:?}");
        fast
    }

    #[test]
    fn facets_list_every_point_on_their_edge() {
        // hand: homogeneous rows (1, x, y) of the square [0, 2]^2 with (1, 0) and (1/2, 0)
        // on the bottom edge, (0, 1) on the left edge and (1, 1) inside; sorted order by
        // hand. CCW from (0,0): bottom (y ≥ 0: h = (0, 0, 1)), right (x ≤ 2: (2, −1, 0)),
        // top (y ≤ 2: (2, 0, −1)), left (x ≥ 0: (0, 1, 0)); the row (2, 1, 0) is (1/2, 0)
        let rows: Vec<Vec<Int>> = [
            [1, 0, 0],
            [1, 2, 0],
            [1, 1, 0],
            [1, 2, 2],
            [1, 0, 2],
            [1, 0, 1],
            [1, 1, 1],
            [2, 1, 0],
        ]
        .iter()
        .map(|r| r.iter().map(|&x| Int::from_i64(x)).collect())
        .collect();
        // (0,0) (0,1) (0,2) (1/2,0) (1,0) (1,1) (2,0) (2,2)
        let sorted = [0, 5, 4, 7, 2, 6, 1, 3];
        let f = polygon_facets(&rows, &sorted).unwrap();
        let h = |v: [i64; 3]| v.iter().map(|&x| Int::from_i64(x)).collect::<Vec<Int>>();
        assert_eq!(
            f,
            vec![
                (h([0, 0, 1]), vec![0, 1, 2, 7]),
                (h([2, -1, 0]), vec![1, 3]),
                (h([2, 0, -1]), vec![3, 4]),
                (h([0, 1, 0]), vec![0, 4, 5]),
            ]
        );
        // hand: three collinear rows have no polygon
        assert_eq!(polygon_facets(&rows, &[0, 7, 2]), None);
    }

    fn int_pts(v: &[(i64, i64)]) -> Vec<Vec<Rational>> {
        v.iter().map(|&(x, y)| vec![q(x, 1), q(y, 1)]).collect()
    }

    #[test]
    fn square_with_points_on_every_edge_and_inside() {
        // hand: the square [0, 2]^2 listed out of order, with the midpoint of every edge,
        // a second point on the bottom edge and the centre; the midpoints, (1/2, 0) and the
        // centre are redundant, the corners are vertices in input order
        let mut pts = int_pts(&[(1, 0), (2, 2), (0, 1), (1, 1), (0, 0), (2, 1), (2, 0)]);
        pts.push(vec![q(1, 2), q(0, 1)]);
        pts.extend(int_pts(&[(1, 2), (0, 2)]));
        let p = assert_same(&pts).unwrap();
        use RowRole::{RedundantGenerator as R, Vertex as V};
        assert_eq!(p.input_roles(), &[R, V(0), R, R, V(1), R, V(2), R, R, V(3)]);
        // facets a·y ≤ b sorted by (b, a): −x ≤ 0, −y ≤ 0, y ≤ 2, x ≤ 2
        let rows: Vec<(Rational, Vec<Rational>)> = p
            .facets()
            .iter()
            .map(|f| (f.b.clone(), f.a.clone()))
            .collect();
        let z = q(0, 1);
        assert_eq!(
            rows,
            vec![
                (z.clone(), vec![q(-1, 1), z.clone()]),
                (z.clone(), vec![z.clone(), q(-1, 1)]),
                (q(2, 1), vec![z.clone(), q(1, 1)]),
                (q(2, 1), vec![q(1, 1), z.clone()]),
            ]
        );
        // vertices (2,2), (0,0), (2,0), (0,2) = 0, 1, 2, 3
        assert_eq!(
            p.facet_vertices(),
            &[vec![1, 3], vec![1, 2], vec![0, 3], vec![0, 2]]
        );
        assert_eq!(p.edges(), &[(0, 2), (0, 3), (1, 2), (1, 3)]);
    }

    #[test]
    fn vertical_edges_and_a_triangle_with_rational_points() {
        // hand: vertical left and right edges (x = 0 and x = 3 carry three points each),
        // where the chains start and end
        assert_same(&int_pts(&[
            (0, 0),
            (0, 1),
            (0, 2),
            (3, 0),
            (3, 1),
            (3, 2),
            (1, 1),
        ]))
        .unwrap();
        // hand: the triangle (0,0), (1,0), (0,1) with (1/3, 1/3) inside and (1/2, 1/2) on
        // the hypotenuse x + y ≤ 1
        let pts = vec![
            vec![q(1, 2), q(1, 2)],
            vec![q(0, 1), q(1, 1)],
            vec![q(1, 3), q(1, 3)],
            vec![q(1, 1), q(0, 1)],
            vec![q(0, 1), q(0, 1)],
        ];
        let p = assert_same(&pts).unwrap();
        assert_eq!(p.redundant_rows(), vec![0, 2]);
        assert_eq!(p.facets()[2].b, q(1, 1));
        assert_eq!(p.facets()[2].a, vec![q(1, 1), q(1, 1)]);
    }

    #[test]
    fn degenerate_inputs_fail_alike() {
        // hand: collinear points (affine hull a line), too few points, a duplicate
        let line = int_pts(&[(0, 0), (2, 1), (4, 2), (-2, -1)]);
        assert_eq!(
            assert_same(&line).unwrap_err(),
            PolytopeError::NotFullDimensional {
                dim: 2,
                affine_dim: 1
            }
        );
        assert_eq!(
            assert_same(&int_pts(&[(0, 0), (1, 0)])).unwrap_err(),
            PolytopeError::TooFewPoints { dim: 2, got: 2 }
        );
        assert_eq!(
            assert_same(&int_pts(&[(0, 0), (1, 0), (0, 1), (1, 0)])).unwrap_err(),
            PolytopeError::Duplicate { row: 3, first: 1 }
        );
    }

    /// Points on a small grid with small denominators (many collinear triples, repeated
    /// points kept: both engines must then report the same duplicate), or all on one line
    /// (with `line`), or on a line plus one point near it.
    fn point_set() -> impl Strategy<Value = Vec<Vec<Rational>>> {
        let grid = prop::collection::vec((-4i64..=4, -4i64..=4, 1i64..=3), 1..40);
        (grid, 0u8..4, -3i64..=3, -3i64..=3).prop_map(|(v, mode, dx, dy)| {
            let mut pts: Vec<Vec<Rational>> = match mode {
                // all on the line through (x0/den, y0/den) with direction (dx, dy)
                0 | 1 => v
                    .iter()
                    .map(|&(t, x0, den)| vec![q(x0 + t * dx, den), q(x0 * 2 + t * dy, den)])
                    .collect(),
                _ => v
                    .iter()
                    .map(|&(x, y, den)| vec![q(x, den), q(y, den)])
                    .collect(),
            };
            if mode == 1 {
                // one point at distance about 1/1000 off the line through the first point
                let base = pts[0].clone();
                pts.push(vec![
                    base[0].add(&q(dx, 1)).sub(&q(dy, 1000)),
                    base[1].add(&q(dy, 1)).add(&q(dx, 1000)),
                ]);
            }
            if mode == 3 {
                let mut seen = std::collections::BTreeSet::new();
                pts.retain(|p| seen.insert(p.clone()));
            }
            pts
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(
            std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(512)
        ))]
        /// The monotone chain gives exactly the double description's polytope, or error.
        #[test]
        fn monotone_chain_equals_double_description(pts in point_set()) {
            let _ = assert_same(&pts);
        }
    }
}
