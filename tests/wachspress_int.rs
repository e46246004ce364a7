//! The integer route of exact Wachspress evaluation (MATH.md, "Fast exact evaluation")
//! against the generic rational route (`Wachspress::coordinates_generic`, the closed form
//! evaluated in the exact rational type with every operation reduced), with `==` on every
//! weight, coordinate, ray weight, ray coordinate and gradient, and on every error:
//!
//! - on every case of the built-in corpus, at its sample points (interior, boundary,
//!   vertices), at exterior points, and at the same points with the polytope and the point
//!   scaled by `2^100` (which overflows `i128`, so the big-integer fallback runs);
//! - on random bounded and unbounded polyhedra of the proptest strategies
//!   (`polardual::strategies`, feature `proptest`, or the same file included by path), at
//!   interior and exterior points, unscaled and scaled by `2^100`;
//! - and which route is taken: `i128` on small data, big integers past `i128`, the
//!   generic route at vertices and on the boundary.
//!
//! The expected values are the generic route's (an independent evaluation of the same
//! closed form: it shares only the per-polytope terms, which `tests/wachspress.rs` and
//! `tests/wachspress_props.rs` check against published values and the dual-pyramid route).
//!
//! Case counts: the default of each property is in its `proptest_config`; the environment
//! variable `PROPTEST_CASES` overrides all of them.

mod common;
use common::lattice_polygon;
use polardual::check::sample_points;
use polardual::corpus::{corpus, CaseInput};
#[cfg(not(feature = "proptest"))]
use polardual::linalg;
#[cfg(feature = "proptest")]
use polardual::strategies;
use polardual::wachspress::{ExactRoute, Location, Options};
use polardual::{Generator, Inequality, Polytope, Rational, Scalar};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[cfg(not(feature = "proptest"))]
#[allow(dead_code)]
#[path = "../src/strategies.rs"]
mod strategies;

fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/wachspress_int.txt",
        ))),
        ..ProptestConfig::default()
    }
}

fn r(p: i64, q: i64) -> Rational {
    Rational::from_ratio(p, q)
}

/// `2^k` exactly.
fn pow2(k: u32) -> Rational {
    (0..k).fold(Rational::one(), |s, _| s.mul(&r(2, 1)))
}

const OPTIONS: [Options; 4] = [
    Options {
        gradient: false,
        extend: false,
    },
    Options {
        gradient: true,
        extend: false,
    },
    Options {
        gradient: false,
        extend: true,
    },
    Options {
        gradient: true,
        extend: true,
    },
];

/// Both routes at `x` under every option set: identical results (values and errors); the
/// routes taken.
fn routes_agree(p: &Polytope<Rational>, x: &[Rational]) -> Vec<Option<ExactRoute>> {
    let w = p.wachspress();
    OPTIONS
        .iter()
        .map(|o| {
            let fast = w.coordinates_route(x, o);
            let generic = w.coordinates_generic(x, o);
            let route = fast.as_ref().ok().map(|(_, r)| *r);
            if !o.gradient {
                ratios_agree(&w, x, generic.as_ref().ok());
                fixed_agree(&w, x, generic.as_ref().ok());
            }
            assert_eq!(
                fast.map(|(c, _)| c),
                generic,
                "integer and generic routes differ at {x:?} with {o:?}"
            );
            route
        })
        .collect()
}

/// `Wachspress::coordinates_ratios` at `x`, when it returns, gives the generic route's
/// coordinates (`generic`, without gradients); it returns only at interior points.
fn ratios_agree(
    w: &polardual::wachspress::Wachspress<Rational>,
    x: &[Rational],
    generic: Option<&polardual::wachspress::Coordinates<Rational>>,
) -> bool {
    let Some(ratios) = w.coordinates_ratios(x) else {
        return false;
    };
    let c = generic.expect("coordinates_ratios returned where the generic route failed");
    assert_eq!(c.location, Location::Interior, "{x:?}");
    let exact: Vec<Rational> = ratios.iter().map(|q| q.to_exact()).collect();
    assert_eq!(exact, c.coordinates, "coordinates_ratios differs at {x:?}");
    true
}

/// A point outside: `c + 3 (v_0 − c)` plus a small rational offset.
fn outside(p: &Polytope<Rational>, c: &[Rational]) -> Vec<Rational> {
    c.iter()
        .zip(&p.vertices()[0])
        .enumerate()
        .map(|(k, (ck, vk))| ck.add(&r(3, 1).mul(&vk.sub(ck))).add(&r(k as i64 + 1, 11)))
        .collect()
}

/// The polyhedron with its generators scaled by `s` (a positive rational).
fn scaled(p: &Polytope<Rational>, s: &Rational) -> Polytope<Rational> {
    let mut rows: Vec<Generator<Rational>> = p
        .vertices()
        .iter()
        .map(|v| Generator::Point(v.iter().map(|x| x.mul(s)).collect()))
        .collect();
    rows.extend(p.rays().iter().map(|v| Generator::Ray(v.clone())));
    Polytope::from_generators(&rows).expect("a scaled polyhedron")
}

fn polytope(input: &CaseInput<Rational>) -> Polytope<Rational> {
    match input {
        CaseInput::Generators(rows) => Polytope::from_generators(rows).unwrap(),
        CaseInput::Inequalities(rows) => Polytope::from_inequalities(rows).unwrap(),
    }
}

fn check_polytope(p: &Polytope<Rational>) {
    let pts = sample_points(p);
    let centroid = pts[0].1.clone();
    let mut xs: Vec<Vec<Rational>> = pts.into_iter().map(|(_, x)| x).collect();
    xs.push(outside(p, &centroid));
    for x in &xs {
        routes_agree(p, x);
    }
    let s = pow2(100);
    let big = scaled(p, &s);
    for x in &xs[..2] {
        let y: Vec<Rational> = x.iter().map(|v| v.mul(&s)).collect();
        routes_agree(&big, &y);
    }
}

#[test]
fn corpus_integer_route_equals_generic_route() {
    for case in corpus() {
        // the larger cases (cyclic polytopes, the 6D ones) make the generic gradients slow
        // in a debug build; every case runs in release
        let p = polytope(&case.input);
        check_polytope(&p);
    }
}

fn pentagon() -> Polytope<Rational> {
    // the CGAL reference pentagon of tests/wachspress.rs
    let v = [
        (0, 1, 0, 1),
        (1, 1, 0, 1),
        (5, 4, 3, 4),
        (1, 2, 3, 2),
        (-1, 4, 3, 4),
    ];
    let rows: Vec<Vec<Rational>> = v
        .iter()
        .map(|&(a, b, c, d)| vec![r(a, b), r(c, d)])
        .collect();
    Polytope::from_vertices(&rows).unwrap()
}

#[test]
fn routes_taken() {
    let p = pentagon();
    let w = p.wachspress();
    let x = [r(1, 2), r(1, 2)];
    // small data: every option set stays in i128 (the polygon route without gradients)
    for o in &OPTIONS {
        let (c, route) = w.coordinates_route(&x, o).unwrap();
        let expected = if o.gradient {
            ExactRoute::I128
        } else {
            ExactRoute::Polygon
        };
        assert_eq!(route, expected, "{o:?}");
        // CGAL's published values (tests/wachspress.rs, cgal_pentagon)
        assert_eq!(
            c.coordinates,
            vec![r(1, 4), r(1, 4), r(1, 6), r(1, 6), r(1, 6)]
        );
    }
    // outside, with extend: i128 too
    let y = [r(3, 1), r(-1, 3)];
    let ext = Options {
        gradient: true,
        extend: true,
    };
    let (c, route) = w.coordinates_route(&y, &ext).unwrap();
    assert_eq!(route, ExactRoute::I128);
    assert_eq!(c.location, Location::Exterior);
    // a vertex and an edge point: the generic route
    for z in [vec![r(1, 1), r(0, 1)], vec![r(1, 2), r(0, 1)]] {
        let (_, route) = w.coordinates_route(&z, &Options::default()).unwrap();
        assert_eq!(route, ExactRoute::Generic);
    }
    // a point with 2^100-scale coordinates (outside, with extend): past i128, big integers
    let far = [pow2(100), r(1, 3)];
    let (_, route) = w.coordinates_route(&far, &ext).unwrap();
    assert_eq!(route, ExactRoute::Big);
    assert_eq!(routes_agree(&p, &far)[3], Some(ExactRoute::Big));
    // the pentagon and its point scaled by 2^100: the facet data overflow i128
    let s = pow2(100);
    let big = scaled(&p, &s);
    let xb: Vec<Rational> = x.iter().map(|v| v.mul(&s)).collect();
    let (c, route) = big
        .wachspress()
        .coordinates_route(&xb, &Options::default())
        .unwrap();
    assert_eq!(route, ExactRoute::Big);
    // Wachspress coordinates are invariant under scaling P and x together (MATH.md)
    assert_eq!(
        c.coordinates,
        vec![r(1, 4), r(1, 4), r(1, 6), r(1, 6), r(1, 6)]
    );
    // a point whose denominator alone needs more than 127 bits
    let tiny = [r(1, 2).add(&r(1, 1).div(&pow2(130))), r(1, 2)];
    let (_, route) = w.coordinates_route(&tiny, &Options::default()).unwrap();
    assert_eq!(route, ExactRoute::Big);
    routes_agree(&p, &tiny);
}

#[test]
fn errors_agree() {
    let p = pentagon();
    // outside without extend; on a facet hyperplane outside; wrong dimension
    for x in [
        vec![r(3, 1), r(-1, 3)],
        vec![r(2, 1), r(0, 1)],
        vec![r(1, 2)],
        vec![r(1, 2), r(1, 2), r(0, 1)],
    ] {
        let w = p.wachspress();
        for o in &OPTIONS {
            let fast = w.coordinates(&x, o);
            assert_eq!(fast, w.coordinates_generic(&x, o));
            assert!(fast.is_err() || o.extend, "{x:?} {o:?}");
        }
    }
}

#[test]
fn pole_agrees() {
    // the trapezoid (0,0), (4,0), (3,1), (1,1), edges on y = 0, x + y = 4, y = 1, y = x: the
    // sum of the weights is adjoint/Π ℓ (MATH.md), and the adjoint of a quadrilateral is
    // the line through the meeting points of its opposite edge lines, here (2, 2) (of
    // x + y = 4 and y = x) and the point at infinity in direction (1, 0) (of the parallel
    // y = 0 and y = 1): the line y = 2. So (7, 2), on no edge line, is a pole.
    let rows: Vec<Vec<Rational>> = [(0, 0), (4, 0), (3, 1), (1, 1)]
        .iter()
        .map(|&(a, b)| vec![r(a, 1), r(b, 1)])
        .collect();
    let p = Polytope::from_vertices(&rows).unwrap();
    let w = p.wachspress();
    let x = [r(7, 1), r(2, 1)];
    let ext = Options {
        gradient: false,
        extend: true,
    };
    assert_eq!(
        w.coordinates(&x, &ext),
        Err(polardual::wachspress::CoordError::Pole)
    );
    assert_eq!(w.coordinates(&x, &ext), w.coordinates_generic(&x, &ext));
}

#[test]
fn h_representation_with_rational_rows() {
    // a triangle given by rows with rational right-hand sides and non-primitive normals:
    // the integer route scales each facet row to integers itself
    let rows = vec![
        Inequality {
            a: vec![r(-2, 1), r(0, 1)],
            b: r(1, 3),
        },
        Inequality {
            a: vec![r(0, 1), r(-1, 1)],
            b: r(1, 5),
        },
        Inequality {
            a: vec![r(3, 1), r(3, 1)],
            b: r(7, 2),
        },
    ];
    let p = Polytope::from_inequalities(&rows).unwrap();
    let routes = routes_agree(&p, &[r(1, 7), r(1, 9)]);
    assert_eq!(routes[0], Some(ExactRoute::Polygon));
    assert_eq!(routes[1], Some(ExactRoute::I128));
    routes_agree(&p, &[r(5, 1), r(-2, 3)]);
}

fn centroid(pts: &[Vec<Rational>]) -> Vec<Rational> {
    let n = r(pts.len() as i64, 1);
    (0..pts[0].len())
        .map(|k| {
            pts.iter()
                .fold(Rational::zero(), |s, p| s.add(&p[k]))
                .div(&n)
        })
        .collect()
}

/// The routes at `x` without gradients, in and outside: the same result as the generic
/// route (`routes_agree`); the route of the first option set.
fn polygon_route(p: &Polytope<Rational>, x: &[Rational]) -> Option<ExactRoute> {
    routes_agree(p, x)[0]
}

#[test]
fn polygon_route_on_a_grid() {
    // the points k/64 of the pentagon's bounding box [-1/4, 5/4] × [0, 3/2] (the point
    // files of benches/compare/wachspress2d.sh are such points), and k/7 + 1/64 (unequal
    // denominators): every interior one by the polygon route, every value equal to the
    // generic route's; boundary points (k/64 on the bottom edge) take the generic route
    let p = pentagon();
    let mut interior = 0;
    for (den, shift) in [(64, r(0, 1)), (7, r(1, 64))] {
        for i in -den / 4..=5 * den / 4 {
            for j in 0..=3 * den / 2 {
                let x = [r(i, den).add(&shift), r(j, den).add(&shift)];
                let route = polygon_route(&p, &x);
                let inside = p.wachspress().coordinates(&x, &Options::default());
                if matches!(&inside, Ok(c) if c.location == Location::Interior) {
                    assert_eq!(route, Some(ExactRoute::Polygon), "{x:?}");
                    interior += 1;
                } else {
                    assert_ne!(route, Some(ExactRoute::Polygon), "{x:?}");
                }
            }
        }
    }
    // the pentagon covers about 60 % of its box: thousands of interior points were met
    assert!(interior > 2000, "{interior}");
}

#[test]
fn polygon_route_overflow_falls_back() {
    // a lattice 24-gon (the points (±a, ±b), (±b, ±a) for (a, b) in (1, 9), (4, 8),
    // (6, 7): slopes −1/3, −1/2, −1, −2, −3 in the first quadrant, so all 24 are
    // vertices): at a point p/64 the products of 22 slacks exceed i128, so the polygon
    // route declines and the general route (big integers) answers; and the pentagon
    // scaled by 2^60 at a point of denominator 64, whose slacks are near 2^66: the product
    // of two of them overflows already, the general route takes over (big integers too)
    let mut rows = Vec::new();
    for (a, b) in [(1, 9), (4, 8), (6, 7)] {
        for (sa, sb) in [(1, 1), (-1, 1), (1, -1), (-1, -1)] {
            rows.push(vec![r(sa * a, 1), r(sb * b, 1)]);
            rows.push(vec![r(sb * b, 1), r(sa * a, 1)]);
        }
    }
    let big_gon = Polytope::from_vertices(&rows).unwrap();
    assert_eq!(big_gon.vertices().len(), 24);
    let route = polygon_route(&big_gon, &[r(13, 64), r(-25, 64)]);
    assert_eq!(route, Some(ExactRoute::Big));
    let s = pow2(60);
    let p = scaled(&pentagon(), &s);
    let x = [r(13, 32).mul(&s).add(&r(1, 64)), r(25, 32).mul(&s)];
    let route = polygon_route(&p, &x);
    assert_eq!(route, Some(ExactRoute::Big));
}

proptest! {
    #![proptest_config(config(48))]

    /// Random polygons (integer vertices in [-4, 4]², and scaled by 2^20 and 2^100) at
    /// random interior points `c + t (v − c)` between the centroid `c` and a vertex `v`,
    /// `t = k / m`, and at the centroid: the polygon route (or its fallback on overflow)
    /// equals the generic route; unscaled, the polygon route is taken inside.
    #[test]
    fn random_polygons(
        (pts, c) in strategies::polytope_with_interior_point(2),
        k in 0i64..50, m in 51i64..200, vi in 0usize..64, scale in 0usize..3,
    ) {
        let s = pow2([0, 20, 100][scale]);
        let p = scaled(&Polytope::from_vertices(&pts).unwrap(), &s);
        let c: Vec<Rational> = c.iter().map(|v| v.mul(&s)).collect();
        let v = p.vertices()[vi % p.vertices().len()].clone();
        let t = r(k, m);
        let x: Vec<Rational> = c.iter().zip(&v).map(|(a, b)| a.add(&t.mul(&b.sub(a)))).collect();
        for y in [&x, &c] {
            let route = polygon_route(&p, y);
            prop_assert!(route.is_some());
        }
        // at the centroid of a small polygon (denominator at most 8, slacks below 2^10,
        // products of at most 4 of them) nothing overflows: the polygon route is taken
        if scale == 0 && p.vertices().len() <= 6 && pts.len() <= 8 {
            prop_assert_eq!(polygon_route(&p, &c), Some(ExactRoute::Polygon));
        }
        routes_agree(&p, &outside(&p, &c));
    }

    /// Random bounded polytopes in 2–5D: the routes agree at the centroid, at an exterior
    /// point, and at both scaled by `2^100` with the polytope.
    #[test]
    fn random_polytopes(
        (pts, x) in (2usize..=5).prop_flat_map(strategies::polytope_with_interior_point),
    ) {
        let p = Polytope::from_vertices(&pts).unwrap();
        let routes = routes_agree(&p, &x);
        prop_assert!(routes.iter().all(|r| *r != Some(ExactRoute::Generic)));
        let y = outside(&p, &x);
        routes_agree(&p, &y);
        let s = pow2(100);
        let big = scaled(&p, &s);
        let xs: Vec<Rational> = x.iter().map(|v| v.mul(&s)).collect();
        let routes = routes_agree(&big, &xs);
        prop_assert_eq!(routes[0], Some(ExactRoute::Big));
        let ys: Vec<Rational> = y.iter().map(|v| v.mul(&s)).collect();
        routes_agree(&big, &ys);
    }

    /// Random unbounded pointed polyhedra in 2–4D (rays: ray weights and coordinates): the
    /// routes agree at the centroid of the generators, at an exterior point, and scaled.
    #[test]
    fn random_unbounded(rows in (2usize..=4).prop_flat_map(strategies::unbounded_generators)) {
        let p = Polytope::from_generators(&rows).unwrap();
        let mut pts: Vec<Vec<Rational>> = p.vertices().to_vec();
        for ray in p.rays() {
            pts.push(p.vertices()[0].iter().zip(ray).map(|(a, b)| a.add(b)).collect());
        }
        let x = centroid(&pts);
        routes_agree(&p, &x);
        routes_agree(&p, &outside(&p, &x));
        let s = pow2(100);
        let big = scaled(&p, &s);
        let xs: Vec<Rational> = x.iter().map(|v| v.mul(&s)).collect();
        routes_agree(&big, &xs);
    }
}

#[test]
fn zero_weight_outside() {
    // the octahedron: the vertex v = (1, 0, 0) has four facets (1, ±1, ±1)·y ≤ 1, its
    // vertex figure a square split into two triangles along a diagonal, so (the two
    // simplices have equal |det|) w_v ∝ (ℓ_f + ℓ_g) / (ℓ_1 ℓ_2 ℓ_3 ℓ_4) with f, g the two
    // opposite facets (1, 1, 1), (1, −1, −1) or (1, 1, −1), (1, −1, 1) off the diagonal:
    // in both cases ℓ_f + ℓ_g = 2 − 2 y_1, which vanishes on the plane y_1 = 1. So at the
    // exterior point (1, 1/3, 1/5), on no facet hyperplane, w_v = 0 exactly, and the
    // gradient of b_v is ∇w_v / W (the branch of the integer route for w_i = 0)
    let mut rows = Vec::new();
    for k in 0..3 {
        for s in [1, -1] {
            let mut v = vec![r(0, 1); 3];
            v[k] = r(s, 1);
            rows.push(v);
        }
    }
    let p = Polytope::from_vertices(&rows).unwrap();
    let v = p
        .vertices()
        .iter()
        .position(|v| *v == [r(1, 1), r(0, 1), r(0, 1)])
        .unwrap();
    let x = [r(1, 1), r(1, 3), r(1, 5)];
    let o = Options {
        gradient: true,
        extend: true,
    };
    let (c, route) = p.wachspress().coordinates_route(&x, &o).unwrap();
    assert_eq!(route, ExactRoute::I128);
    assert_eq!(c.location, Location::Exterior);
    assert_eq!(c.weights[v], Rational::zero());
    assert!(c.gradients.as_ref().unwrap()[v]
        .iter()
        .any(|g| *g != Rational::zero()));
    routes_agree(&p, &x);
}

/// The cube `[-1, 1]^3`, the octahedron `conv(±e_k)` and the truncated octahedron (the
/// permutations of `(0, ±1, ±2)`), as `benches/filter/gen3d.py` writes them.
fn small_3d() -> Vec<(&'static str, Polytope<Rational>)> {
    let cube: Vec<Vec<i64>> = (0..8)
        .map(|k| {
            (0..3)
                .map(|j| if k >> j & 1 == 1 { 1 } else { -1 })
                .collect()
        })
        .collect();
    let octa: Vec<Vec<i64>> = (0..6)
        .map(|k| {
            (0..3)
                .map(|j| {
                    if j == k / 2 {
                        1 - 2 * (k as i64 % 2)
                    } else {
                        0
                    }
                })
                .collect()
        })
        .collect();
    let mut trunc = Vec::new();
    for perm in [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ] {
        for (a, b) in [(1, 2), (1, -2), (-1, 2), (-1, -2)] {
            let vals = [0, a, b];
            trunc.push((0..3).map(|j| vals[perm[j]]).collect::<Vec<i64>>());
        }
    }
    let poly = |vs: Vec<Vec<i64>>| {
        let rows: Vec<Vec<Rational>> = vs
            .iter()
            .map(|v| v.iter().map(|&c| r(c, 1)).collect())
            .collect();
        Polytope::from_vertices(&rows).unwrap()
    };
    vec![
        ("cube", poly(cube)),
        ("octahedron", poly(octa)),
        ("truncated octahedron", poly(trunc)),
    ]
}

/// The machine-integer route against the generic route at 300 points `p/64` of each
/// small 3D polytope (a walk through a box around it: interior points, where it
/// must return, and boundary and exterior points, where it must decline), and the cube's
/// trilinear closed form `b_v(x) = Π_k (1 + v_k x_k) / 8` (MATH.md) by hand.
#[test]
fn ratios_route_on_small_3d_polytopes() {
    for ((name, p), radius) in small_3d().into_iter().zip([96i64, 64, 192]) {
        let w = p.wachspress();
        let (mut inside, mut declined) = (0, 0);
        for k in 0..300i64 {
            // a deterministic walk over the lattice (1/64) Z^3 in a box 1.5, 1 and 1.5 times
            // the polytope's
            let x: Vec<Rational> = (0..3)
                .map(|j| {
                    r(
                        (k * [37, 91, 53][j] + 11 * j as i64) % (2 * radius + 1) - radius,
                        64,
                    )
                })
                .collect();
            let generic = w.coordinates_generic(&x, &Options::default()).ok();
            let interior = generic
                .as_ref()
                .is_some_and(|c| c.location == Location::Interior);
            if ratios_agree(&w, &x, generic.as_ref()) {
                inside += 1;
            } else {
                assert!(!interior, "{name}: declined at the interior point {x:?}");
                declined += 1;
            }
        }
        assert!(
            inside > 20 && declined > 20,
            "{name}: {inside} / {declined}"
        );
    }
    let (_, cube) = &small_3d()[0];
    let x = [r(1, 2), r(-1, 4), r(3, 64)];
    let b = cube.wachspress().coordinates_ratios(&x).unwrap();
    for (v, bv) in cube.vertices().iter().zip(&b) {
        let expect = v
            .iter()
            .zip(&x)
            .fold(r(1, 8), |acc, (vk, xk)| acc.mul(&r(1, 1).add(&vk.mul(xk))));
        assert_eq!(bv.to_exact::<Rational>(), expect);
    }
    // vertex (1, -1, 1): (3/2)(5/4)(67/64)/8 = 1005/4096, numerator and denominator as
    // integers in lowest terms
    let i = cube
        .vertices()
        .iter()
        .position(|v| *v == [r(1, 1), r(-1, 1), r(1, 1)])
        .unwrap();
    assert_eq!((b[i].numer, b[i].denom), (1005, 4096));
}

/// Where the machine-integer route declines: slacks of `2^16` or more (a point `p/2^20`),
/// and a polytope with rays; the coordinates are then the other routes' (checked by
/// `routes_agree` everywhere above).
#[test]
fn ratios_route_declines_beyond_its_words() {
    let (_, cube) = &small_3d()[0];
    let w = cube.wachspress();
    // slacks 2^20 ± X: beyond the factor table
    assert!(w
        .coordinates_ratios(&[r(1, 1 << 20), r(0, 1), r(0, 1)])
        .is_none());
    // 2^15 ± X stays below 2^16
    assert!(w
        .coordinates_ratios(&[r(1, 1 << 15), r(0, 1), r(0, 1)])
        .is_some());
    // the truncated octahedron at x = (1/q, 0, 0), q = 16381: slacks 2q ∓ 1 and 3q ∓ 1,
    // all below 2^16, but each M_i has 11 of them (at least 2^(11·14) > 2^128): declined
    // before any product (by the bit bound), and the fixed-width route answers
    let (_, trunc) = &small_3d()[2];
    let w = trunc.wachspress();
    let x = [r(1, 16381), r(0, 1), r(0, 1)];
    assert!(w.coordinates_ratios(&x).is_none());
    let exact = w.coordinates(&x, &Options::default()).unwrap();
    assert!(fixed_agree(&w, &x, Some(&exact)));
    let quadrant = Polytope::from_generators(&[
        Generator::Point(vec![r(0, 1), r(0, 1)]),
        Generator::Ray(vec![r(1, 1), r(0, 1)]),
        Generator::Ray(vec![r(0, 1), r(1, 1)]),
    ])
    .unwrap();
    assert!(quadrant
        .wachspress()
        .coordinates_ratios(&[r(1, 2), r(1, 3)])
        .is_none());
}

/// `Wachspress::coordinates_fixed` at `x`, when it returns: every coordinate's numerator
/// and denominator (as integers from the route's limbs) `==` those of `expected` (the
/// exact rational route's, which keeps lowest terms), so the route's fractions are the
/// same numbers and already in lowest terms; it returns only at interior points.
fn fixed_agree(
    w: &polardual::wachspress::Wachspress<Rational>,
    x: &[Rational],
    expected: Option<&polardual::wachspress::Coordinates<Rational>>,
) -> bool {
    use polardual::wide::limbs_to_int;
    use polardual::ExactScalar;
    let Some(f) = w.coordinates_fixed(x) else {
        return false;
    };
    let c = expected.expect("coordinates_fixed returned where the exact route failed");
    assert_eq!(c.location, Location::Interior, "{x:?}");
    assert_eq!(f.len(), c.coordinates.len());
    for (i, b) in c.coordinates.iter().enumerate() {
        assert_eq!(
            (
                limbs_to_int::<polardual::Int>(f.numer(i)),
                limbs_to_int::<polardual::Int>(f.denom(i))
            ),
            (ExactScalar::numer(b), ExactScalar::denom(b)),
            "coordinates_fixed b_{i} differs (or is not in lowest terms) at {x:?}"
        );
    }
    true
}

/// The fixed-width route on the lattice 20-gon and 100-gon (their values exceed `2^128`:
/// the `u128` route declines) at interior points `c + t (v − c)`, `t = k/m`, between the
/// centroid and a vertex, with denominators `m · 64`: it answers at each and gives the
/// exact route's fractions; a point whose slacks make the bound exceed 4096 bits
/// (denominator `2^40` on the 100-gon: 98 slacks of about 48 bits) declines.
#[test]
fn fixed_route_on_lattice_polygons() {
    for (n, points) in [(20usize, 120i64), (100, 12)] {
        let p = lattice_polygon(n);
        let w = p.wachspress();
        let c = centroid(p.vertices());
        let mut wide = 0;
        for k in 0..points {
            let v = &p.vertices()[(k as usize * 7) % n];
            let t = r(k % 61 + 1, 64 * (k % 5 + 1) + 1);
            let x: Vec<Rational> = c
                .iter()
                .zip(v)
                .map(|(a, b)| a.add(&t.mul(&b.sub(a))))
                .collect();
            let exact = w.coordinates(&x, &Options::default()).unwrap();
            assert!(
                fixed_agree(&w, &x, Some(&exact)),
                "{n}-gon declined at {x:?}"
            );
            if w.coordinates_ratios(&x).is_none() {
                wide += 1;
            }
        }
        assert!(wide > points / 2, "{n}-gon: only {wide} beyond u128");
    }
    let p = lattice_polygon(100);
    let w = p.wachspress();
    let x = [r(1, 1 << 40), r(3, 1 << 40)];
    assert!(w.coordinates_fixed(&x).is_none());
}

/// The fixed-width route on the small 3D polytopes with points of denominator `10^6`
/// (slacks beyond `2^16`, where the `u128` route declines): it answers at every interior
/// point with the exact route's fractions, and declines on the boundary and outside. And
/// at points of denominators `2^k ± 1`, `k = 1 … 61`, whose bit bound
/// `max_S (bits K_S + Σ_{f ∉ S} bits L_f) + ⌈log2 T⌉` sweeps the widths 2, 3, 4 and 6 limbs
/// (2 and 3 on the cube, whose terms have 3 slacks) across their boundaries: where it answers the fractions are the exact route's, and it answers at
/// nearly all of them (it declines when a `gcd(L_f, S)` above `2^32` has two prime
/// factors above `2^16`, which these structured points can have).
#[test]
fn fixed_route_on_small_3d_polytopes() {
    for (name, p) in small_3d() {
        let w = p.wachspress();
        let (mut inside, mut declined) = (0, 0);
        let mut xs: Vec<Vec<Rational>> = (0..60i64)
            .map(|k| {
                (0..3)
                    .map(|j| {
                        r(
                            (k * [337, 911, 533][j] * 1009 + 7 * j as i64) % 1_400_001 - 700_000,
                            1_000_000,
                        )
                    })
                    .collect()
            })
            .collect();
        // the boundary and outside: declines
        xs.push(vec![r(1, 1), r(0, 1), r(0, 1)]);
        xs.push(vec![r(2, 1), r(0, 1), r(0, 1)]);
        xs.push(vec![r(5, 1), r(1, 1_000_000), r(0, 1)]);
        for x in &xs {
            let exact = w.coordinates(x, &Options::default()).ok();
            let interior = exact
                .as_ref()
                .is_some_and(|c| c.location == Location::Interior);
            if fixed_agree(&w, x, exact.as_ref()) {
                inside += 1;
            } else {
                assert!(!interior, "{name}: declined at the interior point {x:?}");
                declined += 1;
            }
        }
        assert!(
            inside > 20 && declined >= 2,
            "{name}: {inside} / {declined}"
        );
        let (mut answered, mut widths) = (0, std::collections::BTreeSet::new());
        for k in 1..62u32 {
            for q in [(1i64 << k) - 1, (1i64 << k) + 1] {
                let a = q / 3;
                let x = vec![r(a, q), r(-a / 2, q), r(a / 5, q)];
                let exact = w.coordinates(&x, &Options::default()).unwrap();
                assert_eq!(exact.location, Location::Interior);
                if fixed_agree(&w, &x, Some(&exact)) {
                    answered += 1;
                    widths.insert(w.coordinates_fixed(&x).unwrap().width());
                }
            }
        }
        assert!(answered >= 110, "{name}: answered {answered} of 122");
        // the cube's terms have 3 slacks of at most 63 bits (at most 4 limbs), the
        // octahedron's 5 and the truncated octahedron's 11
        let reached: &[usize] = if name == "cube" {
            &[2, 3]
        } else {
            &[2, 3, 4, 6]
        };
        for &n in reached {
            assert!(
                widths.contains(&n),
                "{name}: width {n} not reached: {widths:?}"
            );
        }
    }
}
