//! The polar dual, route (a): dual polytopes, area vectors and pyramid weights against
//! hand-computed values, the identities of eq. (1), and exact agreement with Warren's
//! closed form (route (b), `wachspress`).

use polardual::check::routes_agree;
use polardual::dual::{
    area_vectors_are_weighted_normals, canonical_function, check_all, polar_dual, stokes,
    weights_balance, DualError, DualFacet, PolarDual,
};
use polardual::wachspress::{Location, Options};
use polardual::{Generator, Polytope, Rational, Scalar};
use proptest::prelude::*;

fn r(p: i64, q: i64) -> Rational {
    Rational::from_ratio(p, q)
}
fn ints(v: &[Vec<i64>]) -> Vec<Vec<Rational>> {
    v.iter()
        .map(|p| p.iter().map(|&a| r(a, 1)).collect())
        .collect()
}
fn vector(v: &[i64]) -> Vec<Rational> {
    v.iter().map(|&a| r(a, 1)).collect()
}
fn cube(d: usize) -> Vec<Vec<i64>> {
    (0..1u32 << d)
        .map(|m| {
            (0..d)
                .map(|k| if m >> k & 1 == 1 { 1 } else { -1 })
                .collect()
        })
        .collect()
}
fn cross(d: usize) -> Vec<Vec<i64>> {
    let mut out = Vec::new();
    for k in 0..d {
        for s in [1, -1] {
            let mut v = vec![0; d];
            v[k] = s;
            out.push(v);
        }
    }
    out
}
fn centroid(p: &Polytope<Rational>) -> Vec<Rational> {
    let n = r(p.vertices().len() as i64, 1);
    (0..p.dim())
        .map(|k| {
            p.vertices()
                .iter()
                .fold(Rational::zero(), |s, v| s.add(&v[k]))
                .div(&n)
        })
        .collect()
}
fn facet_index(p: &Polytope<Rational>, a: &[i64], b: i64) -> usize {
    let a = vector(a);
    p.facets()
        .iter()
        .position(|f| f.a == a && f.b == r(b, 1))
        .expect("the facet exists")
}

/// Builds the dual, checks every identity of `polardual::dual` and agreement with the
/// closed form at the same point, and returns the dual.
fn dual_checked(p: &Polytope<Rational>, x: &[Rational]) -> PolarDual<Rational> {
    let pd = polar_dual(p, x).expect("x is interior");
    check_all(&pd).unwrap();
    let c = p.wachspress().coordinates(x, &Options::default()).unwrap();
    assert_eq!(c.location, Location::Interior);
    routes_agree(&pd, &c).unwrap();
    assert_eq!(pd.coordinates(), c.coordinates);
    // structural facts of the construction
    assert_eq!(pd.dual_vertices.len(), p.facets().len());
    assert_eq!(pd.vertex_facet_of_dual.len(), p.vertices().len());
    assert_eq!(pd.ray_facet_of_dual.len(), p.rays().len());
    assert_eq!(
        pd.dual.facets().len(),
        p.vertices().len() + p.rays().len(),
        "facets of the dual ↔ vertices and rays of P"
    );
    for (i, &k) in pd.vertex_facet_of_dual.iter().enumerate() {
        assert_eq!(pd.dual_facet_kind[k], DualFacet::Vertex(i));
    }
    for (j, &k) in pd.ray_facet_of_dual.iter().enumerate() {
        assert_eq!(pd.dual_facet_kind[k], DualFacet::Ray(j));
    }
    assert!(pd.pyramid_weights.iter().all(|w| *w > Rational::zero()));
    assert!(pd.ray_weights.iter().all(|m| *m > Rational::zero()));
    pd
}

#[test]
fn square_at_the_centre_has_the_diamond_as_dual() {
    // hand computation: [−1,1]² at 0 has facets ±x_k ≤ 1, so p_f = ±e_k: the dual is the
    // diamond conv{±e_1, ±e_2} (area 2). The facet dual to v = (1,1) is the segment from
    // (1,0) to (0,1): w = 2 · area(conv(0, e_1, e_2)) = 1, A = (1,1) (length √2 times the
    // unit normal (1,1)/√2) = w (v − 0)
    let p = Polytope::from_vertices(&ints(&cube(2))).unwrap();
    let x = vec![r(0, 1), r(0, 1)];
    let pd = dual_checked(&p, &x);
    let mut dv: Vec<Vec<Rational>> = pd.dual.vertices().to_vec();
    dv.sort();
    let mut diamond = ints(&cross(2));
    diamond.sort();
    assert_eq!(dv, diamond);
    assert_eq!(pd.pyramid_weights, vec![r(1, 1); 4]);
    for (a, v) in pd.area_vectors.iter().zip(p.vertices()) {
        assert_eq!(a, v);
    }
    assert_eq!(pd.volume, r(2, 1));
    assert_eq!(pd.origin_vertex, None);
}

#[test]
fn square_off_centre() {
    // hand computation: on [−1,1]² each vertex v is on the facets v_1 y_1 ≤ 1, v_2 y_2 ≤ 1
    // (|det| = 1), so w_v = 1 / ((1 − v_1 x_1)(1 − v_2 x_2)); at x = (1/2, 1/3):
    // v = (1,1): 1/((1/2)(2/3)) = 3; (−1,1): 1/((3/2)(2/3)) = 1; (1,−1): 1/((1/2)(4/3)) = 3/2;
    // (−1,−1): 1/((3/2)(4/3)) = 1/2
    let p = Polytope::from_vertices(&ints(&cube(2))).unwrap();
    let x = vec![r(1, 2), r(1, 3)];
    let pd = dual_checked(&p, &x);
    for (w, v) in pd.pyramid_weights.iter().zip(p.vertices()) {
        let expect = match (v[0] == r(1, 1), v[1] == r(1, 1)) {
            (true, true) => r(3, 1),
            (false, true) => r(1, 1),
            (true, false) => r(3, 2),
            (false, false) => r(1, 2),
        };
        assert_eq!(*w, expect, "vertex {v:?}");
    }
    // Σ w = 6 = 2 · vol(dual)
    assert_eq!(pd.volume, r(3, 1));
}

#[test]
fn cgal_pentagon() {
    // CGAL Barycentric_coordinates_2 documentation/tests (MATH.md, public reference values):
    // the pentagon (0,0),(1,0),(5/4,3/4),(1/2,3/2),(−1/4,3/4) at (1/2,1/2) has Wachspress
    // coordinates 1/4, 1/4, 1/6, 1/6, 1/6, so the pyramid weights are proportional to them
    let v = vec![
        vec![r(0, 1), r(0, 1)],
        vec![r(1, 1), r(0, 1)],
        vec![r(5, 4), r(3, 4)],
        vec![r(1, 2), r(3, 2)],
        vec![r(-1, 4), r(3, 4)],
    ];
    let p = Polytope::from_vertices(&v).unwrap();
    let x = vec![r(1, 2), r(1, 2)];
    let pd = dual_checked(&p, &x);
    assert_eq!(
        pd.coordinates(),
        vec![r(1, 4), r(1, 4), r(1, 6), r(1, 6), r(1, 6)]
    );
    let w0 = pd.pyramid_weights[0].clone();
    for (w, b) in pd
        .pyramid_weights
        .iter()
        .zip([r(1, 4), r(1, 4), r(1, 6), r(1, 6), r(1, 6)])
    {
        assert_eq!(w.div(&w0), b.div(&r(1, 4)));
    }
}

/// Hand computation for the box [−1,1]^d: every vertex is simple, on the facets
/// v_k y_k ≤ 1 (|det| = 1), so w_v = 1 / ((d−1)! Π_k (1 − v_k x_k)), and the coordinates
/// are the multilinear ones Π_k (1 + v_k x_k) / 2^d (MATH.md).
fn check_box(d: usize, x: &[Rational]) {
    let v = cube(d);
    let p = Polytope::from_vertices(&ints(&v)).unwrap();
    let pd = dual_checked(&p, x);
    let fact = (1..d as i64).product::<i64>();
    for (i, vi) in v.iter().enumerate() {
        let den = (0..d).fold(r(fact, 1), |acc, k| {
            acc.mul(&Rational::one().sub(&r(vi[k], 1).mul(&x[k])))
        });
        assert_eq!(pd.pyramid_weights[i], den.recip(), "vertex {vi:?}");
        let b = (0..d).fold(r(1, 1 << d), |acc, k| {
            acc.mul(&Rational::one().add(&r(vi[k], 1).mul(&x[k])))
        });
        assert_eq!(pd.coordinates()[i], b, "vertex {vi:?}");
    }
}

#[test]
fn cube_at_a_generic_point_is_trilinear() {
    check_box(3, &[r(1, 3), r(-1, 5), r(2, 7)]);
}

#[test]
fn five_cube_at_a_generic_point_is_multilinear() {
    check_box(5, &[r(1, 3), r(-1, 5), r(2, 7), r(-3, 4), r(1, 9)]);
}

#[test]
fn octahedron_non_simple_vertices() {
    // hand computation: the octahedron ±e_k at 0 has facets ±y_1 ± y_2 ± y_3 ≤ 1, so the dual
    // is the cube [−1,1]^3 (volume 8); the facet dual to e_1 is its square face y_1 = 1
    // (area 4, distance 1): w = 3 · (4 · 1 / 3) = 4 and A = 4 e_1
    let p = Polytope::from_vertices(&ints(&cross(3))).unwrap();
    let pd = dual_checked(&p, &[r(0, 1), r(0, 1), r(0, 1)]);
    assert_eq!(pd.pyramid_weights, vec![r(4, 1); 6]);
    for (a, v) in pd.area_vectors.iter().zip(p.vertices()) {
        assert_eq!(*a, v.iter().map(|c| c.mul(&r(4, 1))).collect::<Vec<_>>());
    }
    assert_eq!(pd.volume, r(8, 1));
    // every dual facet is a square: 2 triangles in each pulling triangulation
    assert!(pd.triangulations.iter().all(|t| t.len() == 2));
    // and at a generic point
    dual_checked(&p, &[r(1, 5), r(-1, 7), r(1, 3)]);
}

#[test]
fn square_pyramid_apex_is_non_simple() {
    // hand computation: the pyramid with base [−1,1]² × {0} and apex (0,0,1) has facets
    // −z ≤ 0 and ±x + z ≤ 1, ±y + z ≤ 1. At x = (0,0,1/4): ℓ = 1/4 (base), 3/4 (sides), so
    // the apex's dual facet is the square with vertices (±4/3, 0, 4/3), (0, ±4/3, 4/3) in the
    // plane z = 4/3: area (8/3)²/2 = 32/9, pyramid volume (1/3)(32/9)(4/3) = 128/81,
    // w_apex = 3 · 128/81 = 128/27 and A_apex = (0, 0, 32/9). A base vertex (±1,±1,0) is
    // simple with |det| = 1: w = 1 / (2! · (1/4)(3/4)²) = 32/9.
    let v = ints(&[
        vec![-1, -1, 0],
        vec![1, -1, 0],
        vec![1, 1, 0],
        vec![-1, 1, 0],
        vec![0, 0, 1],
    ]);
    let p = Polytope::from_vertices(&v).unwrap();
    let pd = dual_checked(&p, &[r(0, 1), r(0, 1), r(1, 4)]);
    assert_eq!(
        pd.pyramid_weights,
        vec![r(32, 9), r(32, 9), r(32, 9), r(32, 9), r(128, 27)]
    );
    assert_eq!(pd.area_vectors[4], vec![r(0, 1), r(0, 1), r(32, 9)]);
    // Σ w = 512/27 = 3 vol(dual)
    assert_eq!(pd.volume, r(512, 81));
    // b_apex = 1/4 = the height of x (linear precision in z)
    assert_eq!(pd.coordinates()[4], r(1, 4));
    dual_checked(&p, &[r(1, 5), r(-1, 7), r(1, 3)]);
}

#[test]
fn four_cross_polytope() {
    // hand computation: the cross-polytope ±e_k in R^4 at 0 has the 4-cube [−1,1]^4 as dual
    // (volume 16); the facet dual to e_1 is the 3-cube y_1 = 1 (volume 8, distance 1):
    // w = 4 · (8 · 1 / 4) = 8, A = 8 e_1, and Σ w = 64 = 4 · 16
    let p = Polytope::from_vertices(&ints(&cross(4))).unwrap();
    let pd = dual_checked(&p, &vec![r(0, 1); 4]);
    assert_eq!(pd.pyramid_weights, vec![r(8, 1); 8]);
    for (a, v) in pd.area_vectors.iter().zip(p.vertices()) {
        assert_eq!(*a, v.iter().map(|c| c.mul(&r(8, 1))).collect::<Vec<_>>());
    }
    assert_eq!(pd.volume, r(16, 1));
    dual_checked(&p, &[r(1, 5), r(-1, 7), r(1, 3), r(-1, 11)]);
}

/// Small pseudo-random integers in `-m..=m` (a fixed linear congruential generator, so the
/// test input is reproducible and stated by its seed).
fn lcg_points(seed: u64, n: usize, d: usize, m: i64) -> Vec<Vec<i64>> {
    let mut s = seed;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 33) % (2 * m as u64 + 1)) as i64 - m
    };
    (0..n).map(|_| (0..d).map(|_| next()).collect()).collect()
}

#[test]
fn random_four_polytope_at_its_vertex_centroid() {
    // 14 points in [−5,5]^4 from the LCG with seed 2005
    let p = Polytope::from_vertices(&ints(&lcg_points(2005, 14, 4, 5))).unwrap();
    assert!(p.vertices().len() >= 5);
    let x = centroid(&p);
    dual_checked(&p, &x);
}

#[test]
fn quadrant_hand_computed() {
    // hand computation: the quadrant y ≥ 0 (vertex 0, rays e_1, e_2) at x = (a, b) = (1, 2):
    // ℓ = a, b; the dual is the triangle 0, (−1/a, 0), (0, −1/b); w = 2 · 1/(2ab) = 1/(ab) =
    // 1/2; the ray facet of e_1 is the segment 0 – (0, −1/b), B_1 = (1/b) e_1, μ_1 = 1/b = 1/2,
    // μ_2 = 1/a = 1; Σ w (v − x) + Σ μ r = (−1/2)(1, 2) + (1/2, 1) = 0
    let g = vec![
        Generator::Point(vector(&[0, 0])),
        Generator::Ray(vector(&[1, 0])),
        Generator::Ray(vector(&[0, 1])),
    ];
    let p = Polytope::from_generators(&g).unwrap();
    let pd = dual_checked(&p, &[r(1, 1), r(2, 1)]);
    assert_eq!(pd.pyramid_weights, vec![r(1, 2)]);
    let e1 = p
        .rays()
        .iter()
        .position(|ray| *ray == vector(&[1, 0]))
        .unwrap();
    assert_eq!(pd.ray_weights[e1], r(1, 2));
    assert_eq!(pd.ray_weights[1 - e1], r(1, 1));
    assert_eq!(pd.ray_area_vectors[e1], vec![r(1, 2), r(0, 1)]);
    assert!(pd.origin_vertex.is_some());
    assert_eq!(pd.volume, r(1, 4));
}

#[test]
fn unbounded_3d_with_three_rays() {
    // conv{0, e_1, e_2} + cone{e_3, e_1 + e_3, e_2 + e_3}: facets x ≥ 0, y ≥ 0, z ≥ 0 and
    // x + y − z ≤ 1 (derived by hand), 3 vertices, 3 rays
    let g = vec![
        Generator::Point(vector(&[0, 0, 0])),
        Generator::Point(vector(&[1, 0, 0])),
        Generator::Point(vector(&[0, 1, 0])),
        Generator::Ray(vector(&[0, 0, 1])),
        Generator::Ray(vector(&[1, 0, 1])),
        Generator::Ray(vector(&[0, 1, 1])),
    ];
    let p = Polytope::from_generators(&g).unwrap();
    assert_eq!(p.facets().len(), 4);
    for x in [
        vec![r(1, 4), r(1, 4), r(1, 1)],
        vec![r(1, 3), r(1, 5), r(1, 7)],
        vec![r(2, 1), r(1, 1), r(5, 1)],
    ] {
        let pd = dual_checked(&p, &x);
        weights_balance(&pd).unwrap();
        assert!(pd.origin_vertex.is_some());
    }
}

#[test]
fn half_strip_origin_not_a_dual_vertex() {
    // [−1,1] × [0,∞) at (0,1): the dual is the triangle (±1, 0), (0, −1) and 0 lies inside
    // its edge y_2 = 0 (dual to the ray e_2), so 0 is not a vertex of the dual. Hand
    // computation: the ray facet is the segment (−1,0) – (1,0), B = (0, 2), μ = 2; each vertex
    // (±1, 0) has w = |det((±1,0),(0,−1))| / (1 · 1) = 1, and 1·(±1, −1) + 2 (0,1) = 0
    let g = vec![
        Generator::Point(vector(&[-1, 0])),
        Generator::Point(vector(&[1, 0])),
        Generator::Ray(vector(&[0, 1])),
    ];
    let p = Polytope::from_generators(&g).unwrap();
    let pd = dual_checked(&p, &[r(0, 1), r(1, 1)]);
    assert_eq!(pd.origin_vertex, None);
    assert_eq!(pd.pyramid_weights, vec![r(1, 1), r(1, 1)]);
    assert_eq!(pd.ray_weights, vec![r(2, 1)]);
    assert_eq!(pd.ray_area_vectors, vec![vec![r(0, 1), r(2, 1)]]);
    // the same in 3D: [−1,1]² × [0,∞) at (1/3, −1/2, 2): 0 in the relative interior of the
    // ray facet
    let mut g: Vec<Generator<Rational>> = ints(&cube(2))
        .into_iter()
        .map(|mut v| {
            v.push(r(0, 1));
            Generator::Point(v)
        })
        .collect();
    g.push(Generator::Ray(vector(&[0, 0, 1])));
    let p = Polytope::from_generators(&g).unwrap();
    let pd = dual_checked(&p, &[r(1, 3), r(-1, 2), r(2, 1)]);
    assert_eq!(pd.origin_vertex, None);
}

#[test]
fn not_interior_names_the_facet() {
    let p = Polytope::from_vertices(&ints(&cube(2))).unwrap();
    let right = facet_index(&p, &[1, 0], 1);
    let top = facet_index(&p, &[0, 1], 1);
    // on the edge x = 1
    match polar_dual(&p, &[r(1, 1), r(1, 2)]) {
        Err(DualError::NotInterior { facet, inequality }) => {
            assert_eq!(facet, right);
            assert_eq!(inequality, "(1, 0)·y ≤ 1");
        }
        other => panic!("expected NotInterior, got {other:?}"),
    }
    // outside beyond y = 1 only
    match polar_dual(&p, &[r(0, 1), r(3, 2)]) {
        Err(DualError::NotInterior { facet, .. }) => assert_eq!(facet, top),
        other => panic!("expected NotInterior, got {other:?}"),
    }
    // at the vertex (1,1): the first of the two facets through it
    match polar_dual(&p, &[r(1, 1), r(1, 1)]) {
        Err(DualError::NotInterior { facet, .. }) => assert_eq!(facet, right.min(top)),
        other => panic!("expected NotInterior, got {other:?}"),
    }
    // unbounded: the quadrant at a point of the boundary ray
    let g = vec![
        Generator::Point(vector(&[0, 0])),
        Generator::Ray(vector(&[1, 0])),
        Generator::Ray(vector(&[0, 1])),
    ];
    let q = Polytope::from_generators(&g).unwrap();
    let bottom = facet_index(&q, &[0, -1], 0);
    match polar_dual(&q, &[r(5, 1), r(0, 1)]) {
        Err(DualError::NotInterior { facet, .. }) => assert_eq!(facet, bottom),
        other => panic!("expected NotInterior, got {other:?}"),
    }
    // the error message names the facet
    let e = polar_dual(&p, &[r(1, 1), r(1, 2)]).unwrap_err();
    assert!(e
        .to_string()
        .contains(&format!("facet {right} ((1, 0)·y ≤ 1)")));
}

#[test]
fn wrong_dimension() {
    let p = Polytope::from_vertices(&ints(&cube(2))).unwrap();
    assert_eq!(
        polar_dual(&p, &[r(0, 1)]).unwrap_err(),
        DualError::WrongDimension {
            expected: 2,
            got: 1
        }
    );
}

#[test]
fn checks_catch_corruption() {
    // the identity checks can fail: perturb one area vector / weight / the volume
    let p = Polytope::from_vertices(&ints(&cube(3))).unwrap();
    let x = vec![r(1, 3), r(-1, 5), r(2, 7)];
    let pd = polar_dual(&p, &x).unwrap();
    let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
    let mut bad = pd.clone();
    bad.area_vectors[3][1].add_assign(&r(1, 1000));
    assert!(stokes(&bad).unwrap_err().contains("coordinate 1"));
    assert!(area_vectors_are_weighted_normals(&bad)
        .unwrap_err()
        .starts_with("vertex 3"));
    let mut bad = pd.clone();
    bad.pyramid_weights[5].add_assign(&r(1, 1000));
    assert!(routes_agree(&bad, &c).unwrap_err().starts_with("vertex 5"));
    assert!(canonical_function(&bad).is_err());
    assert!(weights_balance(&bad).is_err());
    let mut bad = pd;
    bad.volume = bad.volume.add(&r(1, 1));
    assert!(check_all(&bad)
        .unwrap_err()
        .starts_with("canonical_function"));
}

/// The convex combination of the vertices with weights `mix[i]` (1 past the end of
/// `mix`), all positive: a strictly interior point.
fn mixed_point(p: &Polytope<Rational>, mix: &[i64]) -> Vec<Rational> {
    let n = p.vertices().len();
    let total: i64 = (0..n).map(|i| mix.get(i).copied().unwrap_or(1)).sum();
    let mut x = vec![Rational::zero(); p.dim()];
    for (i, v) in p.vertices().iter().enumerate() {
        let t = r(mix.get(i).copied().unwrap_or(1), total);
        for (xk, vk) in x.iter_mut().zip(v) {
            xk.add_assign(&t.mul(vk));
        }
    }
    x
}

fn point_sets() -> impl Strategy<Value = Vec<Vec<i64>>> {
    (2usize..=5).prop_flat_map(|d| {
        let max = match d {
            2 | 3 => 12,
            4 => 10,
            _ => 9,
        };
        proptest::collection::vec(proptest::collection::vec(-4i64..=4, d), d + 1..=max)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn random_polytopes_identities_and_routes_agree(points in point_sets()) {
        let p = Polytope::from_vertices(&ints(&points));
        prop_assume!(p.is_ok());
        let p = p.unwrap();
        let x = centroid(&p);
        let pd = polar_dual(&p, &x).unwrap();
        prop_assert_eq!(check_all(&pd), Ok(()));
        let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
        prop_assert_eq!(routes_agree(&pd, &c), Ok(()));
    }
}

/// Random pointed unbounded polyhedra: points in `[−3,3]^d` plus rays whose last coordinate
/// is at least 1 (so the recession cone is pointed), `d` = 2..5.
fn unbounded_sets() -> impl Strategy<Value = (Vec<Vec<i64>>, Vec<Vec<i64>>)> {
    (2usize..=5).prop_flat_map(|d| {
        let ray = (proptest::collection::vec(-2i64..=2, d - 1), 1i64..=3).prop_map(|(mut v, t)| {
            v.push(t);
            v
        });
        (
            proptest::collection::vec(proptest::collection::vec(-3i64..=3, d), 1..=8),
            proptest::collection::vec(ray, 1..=5),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]
    #[test]
    fn random_unbounded_polyhedra_identities_and_routes_agree(sets in unbounded_sets()) {
        let (points, rays) = sets;
        let mut g: Vec<Generator<Rational>> =
            points.iter().map(|v| Generator::Point(vector(v))).collect();
        g.extend(rays.iter().map(|v| Generator::Ray(vector(v))));
        let p = Polytope::from_generators(&g);
        prop_assume!(p.is_ok());
        let p = p.unwrap();
        prop_assume!(!p.is_bounded());
        // the vertex centroid plus the sum of the extreme rays is interior: a facet through
        // it would contain every vertex and be parallel to every ray
        let mut x = centroid(&p);
        for ray in p.rays() {
            for (xk, rk) in x.iter_mut().zip(ray) {
                xk.add_assign(rk);
            }
        }
        let pd = polar_dual(&p, &x).unwrap();
        prop_assert_eq!(check_all(&pd), Ok(()));
        let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
        prop_assert_eq!(routes_agree(&pd, &c), Ok(()));
    }

    #[test]
    fn random_interior_points_routes_agree(
        points in point_sets(),
        mix in proptest::collection::vec(1i64..=9, 12),
    ) {
        // x = a convex combination of the vertices with positive weights: strictly interior
        let p = Polytope::from_vertices(&ints(&points));
        prop_assume!(p.is_ok());
        let p = p.unwrap();
        let x = mixed_point(&p, &mix);
        let pd = polar_dual(&p, &x).unwrap();
        prop_assert_eq!(check_all(&pd), Ok(()));
        let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
        prop_assert_eq!(routes_agree(&pd, &c), Ok(()));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]
    #[test]
    fn degenerate_lattice_polytopes_routes_agree(
        points in (3usize..=5).prop_flat_map(|d| {
            proptest::collection::vec(proptest::collection::vec(-1i64..=1, d), d + 1..=16)
        }),
    ) {
        // points of {−1,0,1}^d: many coplanar points, non-simple vertices, non-simplicial facets
        let p = Polytope::from_vertices(&ints(&points));
        prop_assume!(p.is_ok());
        let p = p.unwrap();
        let x = centroid(&p);
        let pd = polar_dual(&p, &x).unwrap();
        prop_assert_eq!(check_all(&pd), Ok(()));
        let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
        prop_assert_eq!(routes_agree(&pd, &c), Ok(()));
    }
}

#[test]
fn hull_data_files_at_their_vertex_centroid() {
    // the exact-hull golden files (tests/data/hull, cdd format): every full-dimensional one
    // except cyclic_30_6 (its dual has 3250 vertices in 6D: too slow for a unit test) and
    // sphere4_100 (its own test below)
    use polardual::io::{read_file, Rows};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/hull");
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("ext" | "ine")))
        .collect();
    names.sort();
    let mut done = 0;
    for path in names {
        let stem = path.file_stem().unwrap().to_str().unwrap();
        if ["lowdim_square3", "cyclic_30_6", "sphere4_100"].contains(&stem) {
            continue;
        }
        let parsed = read_file::<Rational>(&path).unwrap();
        let p = match parsed.rows {
            Rows::Generators(g) => Polytope::from_generators(&g).unwrap(),
            Rows::Inequalities(h) => Polytope::from_inequalities(&h).unwrap(),
        };
        let mut x = centroid(&p);
        for ray in p.rays() {
            for (xk, rk) in x.iter_mut().zip(ray) {
                xk.add_assign(rk);
            }
        }
        let pd = polar_dual(&p, &x).unwrap_or_else(|e| panic!("{stem}: {e}"));
        check_all(&pd).unwrap_or_else(|e| panic!("{stem}: {e}"));
        let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
        routes_agree(&pd, &c).unwrap_or_else(|e| panic!("{stem}: {e}"));
        done += 1;
    }
    assert_eq!(done, 12);
}

#[test]
fn sphere4_100_at_its_vertex_centroid() {
    // 100 rational points on S^3 (tests/data/hull/sphere4_100.ext): 99 vertices, 564 facets,
    // so the dual has 564 vertices with ~200-digit coordinates at the vertex centroid
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/hull/sphere4_100.ext");
    let g = polardual::io::read_file::<Rational>(&path)
        .unwrap()
        .into_generators()
        .unwrap();
    let p = Polytope::from_generators(&g).unwrap();
    let x = centroid(&p);
    let pd = dual_checked(&p, &x);
    assert_eq!(pd.dual.vertices().len(), 564);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]
    /// Issue 3, "done when": in 4D and 5D both routes agree on random **rational**
    /// polytopes (vertex coordinates p/q, q ≤ 7) at random rational interior points.
    #[test]
    fn random_rational_polytopes_4d_5d_routes_agree(
        points in (4usize..=5).prop_flat_map(|d| {
            proptest::collection::vec(
                proptest::collection::vec((-9i64..=9, 1i64..=7), d),
                d + 1..=9,
            )
        }),
        mix in proptest::collection::vec(1i64..=9, 9),
    ) {
        let rows: Vec<Vec<Rational>> = points
            .iter()
            .map(|v| v.iter().map(|&(p, q)| r(p, q)).collect())
            .collect();
        let mut rows = rows;
        rows.sort();
        rows.dedup();
        let p = Polytope::from_vertices(&rows);
        prop_assume!(p.is_ok());
        let p = p.unwrap();
        let x = mixed_point(&p, &mix);
        let pd = polar_dual(&p, &x).unwrap();
        prop_assert_eq!(check_all(&pd), Ok(()));
        let c = p.wachspress().coordinates(&x, &Options::default()).unwrap();
        prop_assert_eq!(routes_agree(&pd, &c), Ok(()));
    }
}
