//! The two V→H routes against each other: the randomized incremental hull
//! (`HullAlgorithm::Incremental`) and the double description (`HullAlgorithm::Dd`) are
//! independent implementations (they share only the construction of the homogeneous rows
//! and the post-processing of the facets' incidences), so on every input they must build
//! the identical `Polytope` — vertices, rays, facets in the same order, every incidence,
//! edges, row roles — or fail with the identical error.
//!
//! The inputs go beyond the brute-force oracle's reach of `hull_props.rs` (at most 14
//! points): up to 80 points in 2–6D, degenerate on purpose (grids, boxes with points on
//! their facets, many cocircular and coplanar points, interior points), and rays.
//!
//! Case counts: the default of each property is given in its `proptest_config`; the
//! environment variable `PROPTEST_CASES` overrides all of them.

use polardual::polytope::{HullAlgorithm, Limits};
use polardual::progress::Progress;
use polardual::{Generator, Polytope, PolytopeError, Rational, Scalar};
use proptest::prelude::*;
use std::collections::BTreeSet;

#[cfg(feature = "proptest")]
use polardual::strategies;
#[cfg(not(feature = "proptest"))]
#[allow(dead_code)]
#[path = "../src/strategies.rs"]
mod strategies;
#[cfg(not(feature = "proptest"))]
use polardual::linalg;

fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn build(
    rows: &[Generator<Rational>],
    algorithm: HullAlgorithm,
) -> Result<Polytope<Rational>, PolytopeError> {
    let limits = Limits {
        algorithm,
        ..Limits::default()
    };
    Polytope::from_generators_with(rows, &limits, &Progress::none())
}

/// Everything a `Polytope` exposes, as plain data.
type Everything = (
    Vec<Vec<Rational>>,
    Vec<Vec<Rational>>,
    Vec<(Rational, Vec<Rational>)>,
    Vec<Vec<usize>>,
    Vec<Vec<usize>>,
    Vec<Vec<usize>>,
    Vec<Vec<usize>>,
    Vec<(usize, usize)>,
    Vec<(usize, usize)>,
    Vec<polardual::polytope::RowRole>,
);

fn everything(p: &Polytope<Rational>) -> Everything {
    (
        p.vertices().to_vec(),
        p.rays().to_vec(),
        p.facets()
            .iter()
            .map(|f| (f.b.clone(), f.a.clone()))
            .collect(),
        p.facet_vertices().to_vec(),
        p.facet_rays().to_vec(),
        p.vertex_facets().to_vec(),
        p.ray_facets().to_vec(),
        p.edges().to_vec(),
        p.ray_edges().to_vec(),
        p.input_roles().to_vec(),
    )
}

/// Both routes, compared field by field (the expected value is the double description's:
/// an independent route).
fn same(rows: &[Generator<Rational>]) -> Result<(), TestCaseError> {
    let dd = build(rows, HullAlgorithm::Dd);
    let inc = build(rows, HullAlgorithm::Incremental);
    let auto = build(rows, HullAlgorithm::Auto);
    match (&dd, &inc, &auto) {
        (Ok(a), Ok(b), Ok(c)) => {
            prop_assert_eq!(everything(a), everything(b));
            prop_assert_eq!(everything(a), everything(c));
        }
        (Err(a), Err(b), Err(c)) => {
            prop_assert_eq!(a, b);
            prop_assert_eq!(a, c);
        }
        _ => prop_assert!(
            false,
            "the routes disagree: dd {:?}, incremental {:?}, auto {:?}",
            dd.as_ref().map(|_| ()),
            inc.as_ref().map(|_| ()),
            auto.as_ref().map(|_| ())
        ),
    }
    Ok(())
}

fn q(n: i64) -> Rational {
    Rational::from_i64(n)
}

fn points(rows: Vec<Vec<Rational>>) -> Vec<Generator<Rational>> {
    rows.into_iter().map(Generator::Point).collect()
}

fn dedup(rows: Vec<Vec<i64>>) -> Vec<Vec<Rational>> {
    let mut seen = BTreeSet::new();
    rows.into_iter()
        .filter(|r| seen.insert(r.clone()))
        .map(|r| r.into_iter().map(q).collect())
        .collect()
}

/// A random subset of the grid `{0..=m}^d` (coplanar and collinear points everywhere).
fn grid(d: usize) -> impl Strategy<Value = Vec<Vec<Rational>>> {
    (1i64..=3).prop_flat_map(move |m| {
        proptest::collection::vec(proptest::collection::vec(0..=m, d), d + 1..60).prop_map(dedup)
    })
}

/// Integer points on the circle `x² + y² = 25` (12 of them) at a few heights `z`, with
/// extra coordinates from a small range, plus some points inside: cocircular and coplanar
/// sets, interior points.
fn cocircular(d: usize) -> impl Strategy<Value = Vec<Vec<Rational>>> {
    const CIRCLE: [(i64, i64); 12] = [
        (5, 0),
        (4, 3),
        (3, 4),
        (0, 5),
        (-3, 4),
        (-4, 3),
        (-5, 0),
        (-4, -3),
        (-3, -4),
        (0, -5),
        (3, -4),
        (4, -3),
    ];
    proptest::collection::vec(
        (
            0usize..12,
            proptest::bool::weighted(0.8),
            proptest::collection::vec(-1i64..=1, d - 2),
        ),
        d + 1..70,
    )
    .prop_map(move |picks| {
        let rows = picks
            .into_iter()
            .map(|(k, on, rest)| {
                let (x, y) = CIRCLE[k];
                let (x, y) = if on { (x, y) } else { (x / 2, y / 2) };
                let mut r = vec![x, y];
                r.extend(rest);
                r
            })
            .collect();
        dedup(rows)
    })
}

/// Random integer points in a small box, many of them inside the hull.
fn dense(d: usize) -> impl Strategy<Value = Vec<Vec<Rational>>> {
    proptest::collection::vec(proptest::collection::vec(-4i64..=4, d), d + 1..80).prop_map(|rows| {
        let mut seen = BTreeSet::new();
        rows.into_iter()
            .filter(|r| seen.insert(r.clone()))
            .map(|r| r.into_iter().map(q).collect())
            .collect()
    })
}

fn dims(lo: usize, hi: usize) -> impl Strategy<Value = usize> {
    lo..=hi
}

proptest! {
    #![proptest_config(config(96))]

    /// Grid subsets, 2–6D (including sets that are not full-dimensional: the same error).
    #[test]
    fn grid_points(pts in dims(2, 6).prop_flat_map(grid)) {
        same(&points(pts))?;
    }

    /// Cocircular and coplanar points with interior points, 3–6D.
    #[test]
    fn cocircular_points(pts in dims(3, 6).prop_flat_map(cocircular)) {
        same(&points(pts))?;
    }

    /// Random small-integer points (many interior), 2–6D.
    #[test]
    fn dense_points(pts in dims(2, 6).prop_flat_map(dense)) {
        same(&points(pts))?;
    }

    /// Rational points with small denominators, 2–5D.
    #[test]
    fn rational_points(
        pts in dims(2, 5).prop_flat_map(|d| strategies::rational_point_set(d, d + 1..40))
    ) {
        same(&points(pts))?;
    }

    /// The degenerate sets of the brute-force tests (boxes, heavy hyperplanes, grids).
    #[test]
    fn coplanar_heavy(pts in dims(2, 5).prop_flat_map(strategies::coplanar_heavy_point_set)) {
        same(&points(pts))?;
    }

    /// Points with rays (the incremental route hands these to the double description:
    /// still the same result).
    #[test]
    fn with_rays(rows in dims(2, 5).prop_flat_map(strategies::unbounded_generators)) {
        same(&rows)?;
    }
}

/// Large rows (beyond `i128` in the cofactors: the big-integer path and the float
/// filter) on a simple polytope: the 3-cube scaled by `2^80 + 1`, with its centre and
/// face centres (hand: 6 facets, 8 vertices, the 7 other rows redundant).
#[test]
fn huge_coordinates() {
    let big = {
        let mut x = q(1);
        for _ in 0..80 {
            x = x.add(&x);
        }
        x.add(&q(1))
    };
    let mut rows: Vec<Vec<Rational>> = (0..8)
        .map(|k| (0..3).map(|b| q((k >> b) & 1).mul(&big)).collect())
        .collect();
    let half = big.div(&q(2));
    rows.push(vec![half.clone(), half.clone(), half.clone()]);
    for axis in 0..3 {
        for side in [q(0), big.clone()] {
            let mut c = vec![half.clone(), half.clone(), half.clone()];
            c[axis] = side;
            rows.push(c);
        }
    }
    let rows = points(rows);
    let p = build(&rows, HullAlgorithm::Incremental).unwrap();
    assert_eq!(p.facets().len(), 6);
    assert_eq!(p.vertices().len(), 8);
    assert_eq!(p.redundant_rows(), (8..15).collect::<Vec<_>>());
    let dd = build(&rows, HullAlgorithm::Dd).unwrap();
    assert_eq!(everything(&p), everything(&dd));
}

/// Exactness where a float would fail: `(1, 0, 0)`, `(0, 1, 0)`, `(0, 0, 1)`, the origin
/// and the point `(1/3 + ε, 1/3, 1/3)` with `ε = 10^-30`, just outside the facet
/// `x + y + z = 1` (hand: it is a vertex; `(1/3, 1/3, 1/3)` instead would be redundant).
#[test]
fn nearly_coplanar_point_is_decided_exactly() {
    let third = Rational::from_ratio(1, 3);
    let mut eps = q(1);
    for _ in 0..30 {
        eps = eps.div(&q(10));
    }
    let base = vec![
        vec![q(1), q(0), q(0)],
        vec![q(0), q(1), q(0)],
        vec![q(0), q(0), q(1)],
        vec![q(0), q(0), q(0)],
    ];
    let mut out = base.clone();
    out.push(vec![third.add(&eps), third.clone(), third.clone()]);
    let p = build(&points(out.clone()), HullAlgorithm::Incremental).unwrap();
    assert_eq!(p.vertices().len(), 5);
    assert_eq!(
        everything(&p),
        everything(&build(&points(out), HullAlgorithm::Dd).unwrap())
    );
    let mut on = base;
    on.push(vec![third.clone(), third.clone(), third]);
    let p = build(&points(on), HullAlgorithm::Incremental).unwrap();
    assert_eq!(p.vertices().len(), 4);
    assert_eq!(p.redundant_rows(), vec![4]);
}

/// The incremental route reports one step per point under its own stage, and its work
/// budget stops it before the work, deterministically.
#[test]
fn progress_and_budget() {
    use polardual::polytope::incremental::INCREMENTAL_STAGE;
    use std::sync::Mutex;
    let cube: Vec<Generator<Rational>> = points(
        (0..8)
            .map(|k| (0..3).map(|b| q((k >> b) & 1)).collect())
            .collect(),
    );
    let seen = Mutex::new(Vec::new());
    let hook = |s: &str, d: u64, t: u64| seen.lock().unwrap().push((s.to_string(), d, t));
    let limits = Limits {
        algorithm: HullAlgorithm::Incremental,
        ..Limits::default()
    };
    Polytope::from_generators_with(&cube, &limits, &Progress::new(&hook)).unwrap();
    // hand: one report before each of the 8 points, then 8 of 8
    let want: Vec<(String, u64, u64)> = (0..=8)
        .map(|d| (INCREMENTAL_STAGE.to_string(), d, 8))
        .collect();
    assert_eq!(*seen.lock().unwrap(), want);
    let tight = |max_dd_work| {
        Polytope::from_generators_with(
            &cube,
            &Limits {
                max_dd_work,
                ..limits.clone()
            },
            &Progress::none(),
        )
    };
    let e = tight(10).unwrap_err();
    assert_eq!(tight(10).unwrap_err(), e);
    assert!(matches!(e, PolytopeError::BudgetExceeded { limit: 10, .. }));
}

/// The stages `Auto` reported progress under: which route(s) it ran, and its polytope.
fn auto_route(rows: &[Generator<Rational>]) -> (BTreeSet<String>, Polytope<Rational>) {
    use std::sync::Mutex;
    let seen = Mutex::new(BTreeSet::new());
    let hook = |s: &str, _: u64, _: u64| {
        seen.lock().unwrap().insert(s.to_string());
    };
    let p = Polytope::from_generators_with(rows, &Limits::default(), &Progress::new(&hook))
        .expect("the input builds");
    (seen.into_inner().unwrap(), p)
}

/// `Auto` in d ≥ 4 decides its route before any hull work: input with a crowded hyperplane
/// goes straight to the double description (no incremental progress at all), points in
/// general position from `8 d` on take the incremental hull only. Both give the DD's
/// polytope. Expected values by hand: the 8-cube has the 16 facets `±y_k ≤ 1` and all
/// 256 points are vertices (128 of them on each coordinate-supporting hyperplane, the
/// crowding); the 200-point grid is the box `[0,4]×[0,4]×[0,3]×[0,1]` (8 facets, 16
/// vertices; 40 points on `y_4 = 0`); the 40 points `(t, t², t³, t⁴)`, `t = 1..40`, are
/// all vertices of the cyclic polytope (every point of the moment curve is), no `d + 1` of
/// them on a hyperplane (a Vandermonde determinant), so no sampled hyperplane holds more
/// than 4 of them.
#[test]
fn auto_route_is_decided_before_the_work() {
    use polardual::polytope::dd::DD_STAGE;
    use polardual::polytope::incremental::INCREMENTAL_STAGE;
    let dd_only: BTreeSet<String> = [DD_STAGE.to_string()].into();
    let inc_only: BTreeSet<String> = [INCREMENTAL_STAGE.to_string()].into();
    let cube: Vec<Vec<Rational>> = (0..256u32)
        .map(|m| {
            (0..8)
                .map(|k| q(if m >> k & 1 == 1 { 1 } else { -1 }))
                .collect()
        })
        .collect();
    let rows = points(cube);
    let (stages, auto) = auto_route(&rows);
    assert_eq!(stages, dd_only);
    assert_eq!(auto.facets().len(), 16);
    assert_eq!(auto.vertices().len(), 256);
    let dd = build(&rows, HullAlgorithm::Dd).expect("the 8-cube builds");
    assert_eq!(everything(&auto), everything(&dd));
    let grid: Vec<Vec<Rational>> = (0..200i64)
        .map(|i| vec![q(i % 5), q(i / 5 % 5), q(i / 25 % 4), q(i / 100)])
        .collect();
    let rows = points(grid);
    let (stages, auto) = auto_route(&rows);
    assert_eq!(stages, dd_only);
    assert_eq!(auto.facets().len(), 8);
    assert_eq!(auto.vertices().len(), 16);
    assert_eq!(
        everything(&auto),
        everything(&build(&rows, HullAlgorithm::Dd).expect("the grid builds"))
    );
    let cyclic: Vec<Vec<Rational>> = (1..=40i64)
        .map(|t| (1..=4).map(|k| q(t.pow(k))).collect())
        .collect();
    let rows = points(cyclic);
    let (stages, auto) = auto_route(&rows);
    assert_eq!(stages, inc_only);
    assert_eq!(auto.vertices().len(), 40);
    assert_eq!(
        everything(&auto),
        everything(&build(&rows, HullAlgorithm::Dd).expect("C(40,4) builds"))
    );
    // below 8 d points the double description runs: the first 31 of them
    let (stages, _) = auto_route(&rows[..31]);
    assert_eq!(stages, dd_only);
}
