//! `proptest` strategies producing exact inputs for [`Polytope`](super::Polytope)
//! (feature `proptest`).
//!
//! Every strategy yields *valid* input for the exact engine: rational coordinates built
//! from small integers (never from float literals), no duplicate rows, full-dimensional
//! (affine span `R^dim`), and, for unbounded input, a pointed recession cone. Sizes are
//! kept small (at most [`max_generators`]`(dim)` rows) so that one case, including a
//! brute-force oracle over all `dim`-subsets of the rows, runs in milliseconds.
//!
//! ```
//! use polardual::strategies::integer_point_set;
//! use polardual::{Polytope, Rational};
//! use proptest::strategy::{Strategy, ValueTree};
//! use proptest::test_runner::TestRunner;
//!
//! let mut runner = TestRunner::deterministic();
//! let pts = integer_point_set(3, 4..10, -5..=5)
//!     .new_tree(&mut runner)
//!     .unwrap()
//!     .current();
//! let p = Polytope::<Rational>::from_vertices(&pts).unwrap();
//! assert!(p.facets().len() >= 4);
//! ```

// Written so that it also compiles when included by path into an integration test (the
// tests run in the default build, where this module is not compiled): everything from the
// crate is reached through `super::`, which is the crate root in both cases.
use super::{linalg, Generator, Rational, Scalar};
use proptest::collection::vec;
use proptest::prelude::*;
use std::collections::BTreeSet;
use std::ops::{Range, RangeInclusive};

/// The largest number of rows the strategies of this module produce in dimension `dim`:
/// 14 in dimensions 2 and 3, 9 above (so that enumerating all `dim`-subsets of the rows,
/// as a brute-force oracle does, stays below a few hundred subsets).
pub fn max_generators(dim: usize) -> usize {
    if dim <= 3 {
        14
    } else {
        9
    }
}

fn q(n: i64) -> Rational {
    Rational::from_i64(n)
}

fn to_rationals(rows: Vec<Vec<i64>>) -> Vec<Vec<Rational>> {
    rows.into_iter()
        .map(|r| r.into_iter().map(q).collect())
        .collect()
}

/// Removes repeated rows, keeping the first occurrence of each (order preserved).
fn dedup<T: Ord + Clone>(rows: Vec<Vec<T>>) -> Vec<Vec<T>> {
    let mut seen = BTreeSet::new();
    rows.into_iter()
        .filter(|r| seen.insert(r.clone()))
        .collect()
}

/// The primitive integer direction of a non-zero integer vector (divided by the gcd of
/// its entries); used to drop positively parallel rays.
fn primitive_direction(r: &[i64]) -> Vec<i64> {
    fn gcd(a: i64, b: i64) -> i64 {
        if b == 0 {
            a.abs()
        } else {
            gcd(b, a % b)
        }
    }
    let g = r.iter().fold(0, |g, &x| gcd(g, x));
    r.iter().map(|&x| x / g.max(1)).collect()
}

/// `true` if the points affinely span `R^dim` (`dim` = the length of the rows): the rows
/// `(1, p)` have rank `dim + 1`. Cost: one exact rank computation.
pub fn is_full_dimensional(points: &[Vec<Rational>]) -> bool {
    let Some(dim) = points.first().map(Vec::len) else {
        return false;
    };
    let hom: Vec<Vec<Rational>> = points
        .iter()
        .map(|p| std::iter::once(q(1)).chain(p.iter().cloned()).collect())
        .collect();
    linalg::rank(&hom) == dim + 1
}

/// `true` if the generators span `R^dim` as a polyhedron: the homogeneous rows `(1, v)`
/// for points and `(0, r)` for rays have rank `dim + 1` (for a list of rays only, the
/// apex 0 is counted as a point, as [`Polytope::from_generators`](super::Polytope) does).
pub fn generators_full_dimensional(rows: &[Generator<Rational>]) -> bool {
    let Some(dim) = rows.first().map(|g| g.coords().len()) else {
        return false;
    };
    let mut hom: Vec<Vec<Rational>> = rows
        .iter()
        .map(|g| {
            let t = if g.is_ray() { q(0) } else { q(1) };
            std::iter::once(t)
                .chain(g.coords().iter().cloned())
                .collect()
        })
        .collect();
    if rows.iter().all(Generator::is_ray) {
        let mut apex = vec![q(0); dim + 1];
        apex[0] = q(1);
        hom.push(apex);
    }
    linalg::rank(&hom) == dim + 1
}

/// Random distinct integer points in `R^dim`, full-dimensional.
///
/// `n` is the range of the number of points drawn *before* removing repeats; sets that
/// end up with fewer than `dim + 1` points or that lie in a hyperplane are rejected (for
/// small `coords` in high dimension choose `n` well above `dim + 1` to keep rejections
/// rare).
pub fn integer_point_set(
    dim: usize,
    n: Range<usize>,
    coords: RangeInclusive<i64>,
) -> impl Strategy<Value = Vec<Vec<Rational>>> {
    vec(vec(coords, dim), n)
        .prop_map(|rows| to_rationals(dedup(rows)))
        .prop_filter("points must be full-dimensional", move |p| {
            p.len() > dim && is_full_dimensional(p)
        })
}

/// Random distinct rational points with small denominators (numerators in `−6..=6`,
/// denominators in `1..=4`), full-dimensional; `n` as in [`integer_point_set`].
pub fn rational_point_set(
    dim: usize,
    n: Range<usize>,
) -> impl Strategy<Value = Vec<Vec<Rational>>> {
    vec(vec((-6i64..=6, 1i64..=4), dim), n)
        .prop_map(|rows| {
            let rows: Vec<Vec<Rational>> = rows
                .into_iter()
                .map(|r| {
                    r.into_iter()
                        .map(|(p, d)| Rational::from_ratio(p, d))
                        .collect()
                })
                .collect();
            dedup(rows)
        })
        .prop_filter("points must be full-dimensional", move |p| {
            p.len() > dim && is_full_dimensional(p)
        })
}

/// Degenerate full-dimensional point sets: many points on few hyperplanes. One of
/// - points on the boundary of the box `[0, m]^dim` (`m ≤ 3`): many points per facet,
///   points on facets that are not vertices, non-simplicial facets;
/// - many points on a random integer hyperplane `c·x = k` (rational coordinates) and one
///   or two points on one side of it, so that it is a facet with many points on it and
///   the apexes are non-simple vertices;
/// - a random subset of the grid `{0, 1, 2}^dim` (coplanar quadruples everywhere).
///
/// At most [`max_generators`]`(dim)` points.
pub fn coplanar_heavy_point_set(dim: usize) -> BoxedStrategy<Vec<Vec<Rational>>> {
    let cap = max_generators(dim);
    let on_box = (1i64..=3)
        .prop_flat_map(move |m| {
            vec((0..dim, prop::bool::ANY, vec(0..=m, dim)), dim + 1..cap + 1).prop_map(move |pts| {
                let rows = pts
                    .into_iter()
                    .map(|(i, upper, mut x)| {
                        x[i] = if upper { m } else { 0 };
                        x
                    })
                    .collect();
                to_rationals(dedup(rows))
            })
        })
        .boxed();
    let on_hyperplane = (
        vec(-3i64..=3, dim),
        prop_oneof![1i64..=3, -3i64..=-1],
        -3i64..=3,
        vec(vec(-3i64..=3, dim - 1), dim..cap - 1),
        vec((0usize..cap, 1i64..=2), 1..=2),
    )
        .prop_map(move |(mut c, c0, k, free, off)| {
            c[0] = c0;
            // x_0 = (k − Σ_{i≥1} c_i x_i) / c_0 puts the point on c·x = k
            let on: Vec<Vec<Rational>> = free
                .iter()
                .map(|f| {
                    let s: i64 = f.iter().zip(&c[1..]).map(|(x, ci)| x * ci).sum();
                    std::iter::once(Rational::from_ratio(k - s, c0))
                        .chain(f.iter().map(|&x| q(x)))
                        .collect()
                })
                .collect();
            // off the plane: a point of the plane plus s·c, so c·x = k + s|c|² > k
            let mut rows = on.clone();
            for (j, s) in off {
                let base = &on[j % on.len()];
                let p: Vec<Rational> = base
                    .iter()
                    .zip(&c)
                    .map(|(x, &ci)| x.add(&q(s * ci)))
                    .collect();
                rows.push(p);
            }
            dedup(rows)
        })
        .boxed();
    let grid = vec(vec(0i64..=2, dim), dim + 1..cap + 1)
        .prop_map(|rows| to_rationals(dedup(rows)))
        .boxed();
    prop_oneof![on_box, on_hyperplane, grid]
        .prop_filter("points must be full-dimensional", move |p| {
            p.len() > dim && is_full_dimensional(p)
        })
        .boxed()
}

/// A full-dimensional integer V-list (at most [`max_generators`]`(dim)` points, possibly
/// with points that are not vertices) together with a point strictly inside its convex
/// hull: the centroid of the points, which is interior because it is a combination with
/// all weights positive of points that affinely span `R^dim`.
pub fn polytope_with_interior_point(
    dim: usize,
) -> impl Strategy<Value = (Vec<Vec<Rational>>, Vec<Rational>)> {
    integer_point_set(dim, dim + 1..max_generators(dim) + 1, -4..=4).prop_map(move |pts| {
        let n = Rational::from_i64(pts.len() as i64);
        let centroid = (0..dim)
            .map(|k| pts.iter().fold(q(0), |s, p| s.add(&p[k])).div(&n))
            .collect();
        (pts, centroid)
    })
}

/// Random integer rays lying in the open half-space `c·x > 0` of a random integer `c`
/// (so their cone is pointed), no two positively parallel; `n` as for `vec`.
fn pointed_rays(dim: usize, n: Range<usize>) -> impl Strategy<Value = Vec<Vec<i64>>> {
    (vec(-2i64..=2, dim), vec(vec(-3i64..=3, dim), n)).prop_map(move |(mut c, rays)| {
        if c.iter().all(|&x| x == 0) {
            c[0] = 1;
        }
        let oriented = rays
            .into_iter()
            .filter_map(|r| {
                let s: i64 = r.iter().zip(&c).map(|(x, y)| x * y).sum();
                match s.signum() {
                    1 => Some(primitive_direction(&r)),
                    -1 => Some(primitive_direction(
                        &r.iter().map(|x| -x).collect::<Vec<_>>(),
                    )),
                    _ => None,
                }
            })
            .collect();
        dedup(oriented)
    })
}

/// An unbounded pointed polyhedron `conv(points) + cone(rays)` in `R^dim` as a shuffled
/// list of [`Generator`]s: one to three distinct integer points (sometimes one more, placed
/// at a first point plus a ray, so on an unbounded face) and at least one ray, all
/// rays in an open half-space (hence a pointed recession cone), no two rays positively
/// parallel, full-dimensional; at most [`max_generators`]`(dim)` rows. Points and rays may
/// be redundant.
pub fn unbounded_generators(dim: usize) -> impl Strategy<Value = Vec<Generator<Rational>>> {
    let cap = max_generators(dim);
    (1usize..=3)
        .prop_flat_map(move |np| {
            (
                vec(vec(-3i64..=3, dim), np),
                pointed_rays(dim, 1..cap - np),
                prop::bool::ANY,
            )
        })
        .prop_map(|(mut pts, rays, on_ray)| {
            if on_ray && !rays.is_empty() {
                // a point on the unbounded edge (or face) from the first point along a ray
                let p = pts[0].iter().zip(&rays[0]).map(|(x, r)| x + r).collect();
                pts.push(p);
            }
            let mut rows: Vec<Generator<Rational>> = to_rationals(dedup(pts))
                .into_iter()
                .map(Generator::Point)
                .collect();
            rows.extend(to_rationals(rays).into_iter().map(Generator::Ray));
            rows
        })
        .prop_filter(
            "needs a ray and a full-dimensional span",
            |rows: &Vec<Generator<Rational>>| {
                rows.iter().any(Generator::is_ray) && generators_full_dimensional(rows)
            },
        )
        .prop_shuffle()
}

/// A full-dimensional pointed cone with apex 0 in `R^dim`, given by rays only (all
/// [`Generator::Ray`]), in an open half-space, no two positively parallel; at most
/// [`max_generators`]`(dim) − 1` rays (the apex counts as one more generator).
pub fn pointed_cone(dim: usize) -> impl Strategy<Value = Vec<Generator<Rational>>> {
    pointed_rays(dim, dim..max_generators(dim))
        .prop_map(|rays| to_rationals(rays).into_iter().map(Generator::Ray).collect())
        .prop_filter("rays must span R^dim", |rows: &Vec<Generator<Rational>>| {
            generators_full_dimensional(rows)
        })
}
