//! Work limits checked before the work (issue 9): the simplex budget of the polar dual
//! (`dual::polar_dual_within`, `dual::dual_simplex_count`) and the limits of the
//! Colin de Verdière construction (`cdv::cdv_matrix_within`) are exact at the boundary,
//! are decided from the face lattice of `P` (so the slow cases stop at once), name the
//! input at hand in their messages, and the `_with` variants report progress. The same
//! for the simplex count of Warren's closed form (`Polytope::wachspress_simplex_count`,
//! checked by `Polytope::try_wachspress` before any triangulation is built), and for the
//! certified inertia of a CdV matrix (`CdvMatrix::certified_inertia_within`).
//!
//! Every expected count is derived by hand in the comment above it: a pulling triangulation
//! of a segment or a simplex has 1 simplex, of a `k`-cube `k!`, of a polygon with `m`
//! vertices `m − 2`.

mod common;
use common::q;
use polardual::cdv::{
    cdv_matrix, cdv_matrix_with, cdv_matrix_within, dual_wall_weights, CdvError, CdvLimits,
    InertiaLimits, InertiaMethod, STAGE_CDV_VERTICES,
};
use polardual::check::{centred, COORDINATE_CHECKS_MAX_DIM};
use polardual::cone::Cone;
use polardual::corpus::{corpus, CaseInput};
use polardual::dual::{
    dual_simplex_count, polar_dual, polar_dual_by_hull, polar_dual_with, polar_dual_within,
    DualError, DualFacet, DualOptions, DualPart, MAX_DUAL_SIMPLICES, STAGE_SIMPLICES,
    STAGE_TRIANGULATIONS,
};
use polardual::linalg::inertia::{ldl_operation_count, Inertia};
use polardual::linalg::schur::dense_bareiss_work;
use polardual::progress::Progress;
use polardual::wachspress::{CoordError, MAX_WACHSPRESS_SIMPLICES};
use polardual::{Generator, Polytope, Rational, Scalar};
use std::sync::Mutex;

fn poly(pts: &[Vec<i64>]) -> Polytope<Rational> {
    let v: Vec<Vec<Rational>> = pts
        .iter()
        .map(|p| p.iter().map(|&c| q(c)).collect())
        .collect();
    Polytope::from_vertices(&v).unwrap()
}

fn square() -> Polytope<Rational> {
    poly(&[vec![-1, -1], vec![1, -1], vec![1, 1], vec![-1, 1]])
}

/// `conv(±e_k)` in `R^d`, vertices `e_0, −e_0, e_1, −e_1, …`.
fn cross(d: usize) -> Polytope<Rational> {
    let mut pts = Vec::new();
    for k in 0..d {
        for s in [1, -1] {
            let mut v = vec![0; d];
            v[k] = s;
            pts.push(v);
        }
    }
    poly(&pts)
}

/// The cube `[−1, 1]^d`.
fn cube(d: usize) -> Polytope<Rational> {
    let pts: Vec<Vec<i64>> = (0..1usize << d)
        .map(|m| {
            (0..d)
                .map(|k| if m >> k & 1 == 1 { 1 } else { -1 })
                .collect()
        })
        .collect();
    poly(&pts)
}

fn zero(d: usize) -> Vec<Rational> {
    vec![Rational::zero(); d]
}

#[test]
fn square_dual_budget_is_exact_and_its_message_describes_the_square() {
    // The square's dual is a quadrilateral: 4 dual facets (segments, 1 simplex each) and
    // the whole dual (a quadrilateral: 4 − 2 = 2 triangles): 6 simplices.
    let p = square();
    assert_eq!(dual_simplex_count(&p, usize::MAX), Ok(6));
    assert!(polar_dual_within(&p, &zero(2), 6).is_ok());
    // with 5, the four segments fit (4) and the whole dual (2 more) passes the limit
    let e = polar_dual_within(&p, &zero(2), 5).unwrap_err();
    assert_eq!(
        e,
        DualError::TooLarge {
            limit: 5,
            part: DualPart::Whole,
            part_vertices: 4,
            part_dim: 2,
        }
    );
    // with 0, the first dual facet (of vertex 0, a segment with 2 vertices) passes it
    let e = polar_dual_within(&p, &zero(2), 0).unwrap_err();
    assert_eq!(
        e,
        DualError::TooLarge {
            limit: 0,
            part: DualPart::Facet(DualFacet::Vertex(0)),
            part_vertices: 2,
            part_dim: 1,
        }
    );
    let msg = e.to_string();
    assert!(!msg.contains("cross"), "{msg}");
    assert!(!msg.contains("cube"), "{msg}");
    assert!(msg.contains("more than 0 simplices"), "{msg}");
    assert!(
        msg.contains("the dual facet of vertex 0 (dimension 1, 2 vertices)"),
        "{msg}"
    );
}

#[test]
fn cross4_dual_budget_is_exact() {
    // The dual of the 4-cross-polytope is the 4-cube: 8 dual facets (3-cubes, 3! = 6
    // simplices each: 48) and the 4-cube itself (4! = 24): 72.
    let p = cross(4);
    assert_eq!(dual_simplex_count(&p, usize::MAX), Ok(72));
    assert_eq!(dual_simplex_count(&p, 72), Ok(72));
    assert!(polar_dual_within(&p, &zero(4), 72).is_ok());
    assert!(matches!(
        polar_dual_within(&p, &zero(4), 71),
        Err(DualError::TooLarge {
            limit: 71,
            part: DualPart::Whole,
            ..
        })
    ));
}

#[test]
fn cross9_dual_is_refused_from_the_face_lattice() {
    // Every dual facet of the 9-cross-polytope is an 8-cube (2^8 = 256 vertices): 8! =
    // 40 320 simplices each. Six facets take 241 920 ≤ 250 000; the seventh (vertex 6)
    // passes the default limit. No hull of the 2^9 = 512 dual points is computed.
    let p = cross(9);
    let e = polar_dual(&p, &zero(9)).unwrap_err();
    assert_eq!(
        e,
        DualError::TooLarge {
            limit: MAX_DUAL_SIMPLICES,
            part: DualPart::Facet(DualFacet::Vertex(6)),
            part_vertices: 256,
            part_dim: 8,
        }
    );
    // the count does not depend on the point, nor does it stop later with a larger limit
    // than the first facets need: 7 facets (282 240) fit in 300 000, the 8th does not
    assert!(matches!(
        dual_simplex_count(&p, 300_000),
        Err(DualError::TooLarge {
            part: DualPart::Facet(DualFacet::Vertex(7)),
            ..
        })
    ));
}

/// The combinatorial route (the default) and the hull route compute the same dual.
fn routes_match(p: &Polytope<Rational>, x: &[Rational]) {
    let a = polar_dual(p, x).unwrap();
    let b = polar_dual_by_hull(p, x).unwrap();
    assert_eq!(a.pyramid_weights, b.pyramid_weights);
    assert_eq!(a.area_vectors, b.area_vectors);
    assert_eq!(a.ray_weights, b.ray_weights);
    assert_eq!(a.ray_area_vectors, b.ray_area_vectors);
    assert_eq!(a.volume, b.volume);
    assert_eq!(a.origin_vertex, b.origin_vertex);
    assert_eq!(a.dual.vertices(), b.dual.vertices());
    assert_eq!(a.dual.edges(), b.dual.edges());
    assert_eq!(a.dual.input_roles(), b.dual.input_roles());
    // the same facets (as inequalities with their vertex sets), in another order
    let facets = |d: &polardual::dual::PolarDual<Rational>| {
        let mut f: Vec<(Vec<Rational>, Rational, Vec<usize>)> = d
            .dual
            .facets()
            .iter()
            .zip(d.dual.facet_vertices())
            .map(|(g, s)| (g.a.clone(), g.b.clone(), s.clone()))
            .collect();
        f.sort();
        f
    };
    assert_eq!(facets(&a), facets(&b));
    for (i, &k) in b.vertex_facet_of_dual.iter().enumerate() {
        assert_eq!(
            a.dual.facet_vertices()[a.vertex_facet_of_dual[i]],
            b.dual.facet_vertices()[k]
        );
    }
}

#[test]
fn combinatorial_and_hull_routes_agree() {
    // bounded: the square off-centre, the 3-cube, the 4-cross-polytope
    routes_match(
        &square(),
        &[Rational::from_ratio(1, 3), Rational::from_ratio(-1, 2)],
    );
    routes_match(
        &cube(3),
        &[
            q(0),
            Rational::from_ratio(1, 5),
            Rational::from_ratio(-2, 3),
        ],
    );
    routes_match(
        &cross(4),
        &[
            Rational::from_ratio(1, 7),
            q(0),
            q(0),
            Rational::from_ratio(-1, 9),
        ],
    );
    // unbounded, rays spanning R^2: {x ≥ 0, y ≥ 0, x + y ≥ 1}; 0 is a dual vertex
    let gens = vec![
        Generator::Point(vec![q(1), q(0)]),
        Generator::Point(vec![q(0), q(1)]),
        Generator::Ray(vec![q(1), q(0)]),
        Generator::Ray(vec![q(0), q(1)]),
    ];
    let p = Polytope::from_generators(&gens).unwrap();
    routes_match(&p, &[q(1), q(1)]);
    assert!(polar_dual(&p, &[q(1), q(1)])
        .unwrap()
        .origin_vertex
        .is_some());
    // unbounded, one ray: the half-strip {0 ≤ x ≤ 1, y ≥ 0}; 0 is not a dual vertex
    let gens = vec![
        Generator::Point(vec![q(0), q(0)]),
        Generator::Point(vec![q(1), q(0)]),
        Generator::Ray(vec![q(0), q(1)]),
    ];
    let p = Polytope::from_generators(&gens).unwrap();
    let x = [Rational::from_ratio(1, 2), q(1)];
    routes_match(&p, &x);
    assert!(polar_dual(&p, &x).unwrap().origin_vertex.is_none());
}

#[test]
fn polar_dual_reports_progress() {
    // the square: 5 triangulations (4 dual facets and the whole dual), 6 simplices
    let seen = Mutex::new(Vec::new());
    let hook = |s: &str, d: u64, t: u64| seen.lock().unwrap().push((s.to_string(), d, t));
    let pd = polar_dual_with(
        &square(),
        &zero(2),
        &DualOptions::default(),
        &Progress::new(&hook),
    )
    .unwrap();
    assert_eq!(pd.volume, q(2));
    let seen = seen.into_inner().unwrap();
    let of = |stage: &str| -> Vec<(u64, u64)> {
        seen.iter()
            .filter(|(s, _, _)| s == stage)
            .map(|&(_, d, t)| (d, t))
            .collect()
    };
    assert_eq!(
        of(STAGE_TRIANGULATIONS),
        (1..=5).map(|d| (d, 5)).collect::<Vec<_>>()
    );
    assert_eq!(
        of(STAGE_SIMPLICES),
        (1..=6).map(|d| (d, 6)).collect::<Vec<_>>()
    );
}

#[test]
fn cdv_simple_vertices_closed_form_matches_the_cone_route() {
    // Every vertex of the 4-cube is simple (4 edges), so cdv_matrix uses the closed form
    // there; route (a) of `Cone` (the polar dual of the cone, built by the hull engine) and
    // the dual-wall formula compute the same entries independently.
    let p = cube(4);
    let m = cdv_matrix(&p).unwrap();
    assert!(m.checks().all_hold());
    let wall = dual_wall_weights(&p).unwrap();
    assert_eq!(m.mu_ij, wall);
    assert_eq!(m.mu_ji, wall);
    for i in [0, 5, 15] {
        let vi = &p.vertices()[i];
        let nb: Vec<(usize, usize)> = m
            .edges
            .iter()
            .enumerate()
            .filter_map(|(e, &(a, b))| (a == i).then_some((b, e)).or((b == i).then_some((a, e))))
            .collect();
        let rays: Vec<Vec<Rational>> = nb
            .iter()
            .map(|&(j, _)| {
                p.vertices()[j]
                    .iter()
                    .zip(vi)
                    .map(|(a, b)| a.sub(b))
                    .collect()
            })
            .collect();
        let minus: Vec<Rational> = vi.iter().map(Rational::neg).collect();
        let vc = Cone::from_rays(&rays)
            .unwrap()
            .vector_coordinates(&minus)
            .unwrap();
        assert_eq!(vc.omega, m.omega[i]);
        for (k, &(j, e)) in nb.iter().enumerate() {
            let mine = if i < j { &m.mu_ij[e] } else { &m.mu_ji[e] };
            assert_eq!(&vc.mu[k], mine);
        }
    }
    // a simplex: every vertex simple, with awkward coordinates
    let s = poly(&[
        vec![3, 0, 0, -1],
        vec![0, 2, 0, -1],
        vec![0, 0, 5, -1],
        vec![-1, -1, -1, -1],
        vec![0, 0, 0, 4],
    ]);
    let m = cdv_matrix(&s).unwrap();
    assert!(m.checks().all_hold());
    assert_eq!(m.mu_ij, dual_wall_weights(&s).unwrap());
}

#[test]
fn cdv_simplex_budget_is_exact() {
    // The octahedron: every vertex has 4 edges and lies on 4 facets (not simple in 3D).
    // The polar dual of its cone is a pyramid with apex 0 over a quadrilateral (the dual
    // facet of the apex: 4 − 2 = 2 triangles), 4 triangular side facets dual to the rays
    // (1 each) and, for the volume, the pyramid itself pulled from a base vertex: cones
    // over the 2 side triangles missing it, 2 tetrahedra. 8 per vertex, 48 for 6 vertices.
    let p = cross(3);
    let at = |max_simplices| CdvLimits {
        max_simplices,
        ..CdvLimits::default()
    };
    assert!(cdv_matrix_within(&p, &at(48)).is_ok());
    // with 47, five vertices take 40 and the sixth (vertex 5) needs 8 more
    let e = cdv_matrix_within(&p, &at(47)).unwrap_err();
    assert_eq!(
        e,
        CdvError::TooManySimplices {
            limit: 47,
            vertex: 5,
            edges: 4,
            facets: 4,
        }
    );
    let msg = e.to_string();
    assert!(msg.contains("more than 47 simplices"), "{msg}");
    assert!(!msg.contains("cross"), "{msg}");
    // simple vertices need no simplex: the 4-cube passes with a limit of 0
    assert!(cdv_matrix_within(&cube(4), &at(0)).is_ok());
}

#[test]
fn cdv_facets_at_a_vertex_limit_is_exact_and_checked_first() {
    // every vertex of the octahedron lies on 4 facets
    let p = cross(3);
    let at = |max_facets_at_a_vertex| CdvLimits {
        max_facets_at_a_vertex,
        max_simplices: 0,
    };
    // 4 passes the facet limit (then the simplex limit 0 stops it at vertex 0)
    assert!(matches!(
        cdv_matrix_within(&p, &at(4)),
        Err(CdvError::TooManySimplices { vertex: 0, .. })
    ));
    let e = cdv_matrix_within(&p, &at(3)).unwrap_err();
    assert_eq!(
        e,
        CdvError::TooLarge {
            vertex: 0,
            facets: 4,
            limit: 3,
        }
    );
    let msg = e.to_string();
    assert!(!msg.contains("every vertex"), "{msg}");
    assert!(msg.contains("vertex 0 lies on 4 facets"), "{msg}");
}

#[test]
fn cdv_11_cross_stops_before_any_cone() {
    // each vertex of the 11-cross-polytope lies on 2^10 = 1024 facets, above 128: refused
    // from the face lattice before any cone (its polar dual would hold a 10-cube, 10!)
    let p = cross(11);
    assert_eq!(
        cdv_matrix(&p).unwrap_err(),
        CdvError::TooLarge {
            vertex: 0,
            facets: 1024,
            limit: 128,
        }
    );
}

#[test]
fn cdv_reports_progress_per_vertex() {
    let seen = Mutex::new(Vec::new());
    let hook = |s: &str, d: u64, t: u64| seen.lock().unwrap().push((s.to_string(), d, t));
    let m = cdv_matrix_with(&cross(3), &CdvLimits::default(), &Progress::new(&hook)).unwrap();
    assert!(m.checks().all_hold());
    let seen = seen.into_inner().unwrap();
    let expect: Vec<(String, u64, u64)> = (1..=6)
        .map(|d| (STAGE_CDV_VERTICES.to_string(), d, 6))
        .collect();
    assert_eq!(seen, expect);
}

// Warren's closed form (`Polytope::try_wachspress`): one term per simplex of the pulling
// triangulation of the polar of every vertex figure (for a vertex with rays, also of its
// faces dual to the ray edges), counted from the face lattice before any is built.

/// The count of `wachspress_simplex_count` is the number of terms `try_wachspress` builds.
fn terms_built(p: &Polytope<Rational>) -> usize {
    let w = p.try_wachspress(usize::MAX).unwrap();
    (0..p.vertices().len())
        .map(|i| w.vertex_terms(i).len())
        .sum()
}

#[test]
fn wachspress_count_of_the_3_cube_is_exact() {
    // Every vertex of the 3-cube lies on 3 facets and 3 edges: its vertex figure is a
    // triangle, 1 simplex each, 8 in all. With a limit of 7 the first 7 vertices take
    // the whole budget and vertex 7 (the last) passes it.
    let p = cube(3);
    assert_eq!(p.wachspress_simplex_count(8), Ok(8));
    assert_eq!(terms_built(&p), 8);
    let e = CoordError::TooLarge {
        limit: 7,
        vertex: 7,
        dim: 2,
        edges: 3,
        facets: 3,
    };
    assert_eq!(p.wachspress_simplex_count(7), Err(e.clone()));
    assert_eq!(p.try_wachspress(7).unwrap_err(), e);
}

#[test]
fn wachspress_count_names_the_vertex_where_it_passes_the_limit() {
    // The square pyramid, apex last (vertex 4). A base vertex lies on 3 facets (the base
    // and two triangles) and 3 edges: 1 simplex. The apex lies on the 4 triangles and 4
    // edges: its vertex figure is a quadrilateral, whose polar (a quadrilateral) is cut
    // into 2 triangles. Total 4 · 1 + 2 = 6; with 5 the apex passes the limit.
    let p = poly(&[
        vec![-1, -1, 0],
        vec![1, -1, 0],
        vec![1, 1, 0],
        vec![-1, 1, 0],
        vec![0, 0, 1],
    ]);
    assert_eq!(p.wachspress_simplex_count(6), Ok(6));
    assert_eq!(terms_built(&p), 6);
    let e = p.try_wachspress(5).unwrap_err();
    assert_eq!(
        e,
        CoordError::TooLarge {
            limit: 5,
            vertex: 4,
            dim: 2,
            edges: 4,
            facets: 4,
        }
    );
    assert_eq!(
        e.to_string(),
        "the Wachspress closed form needs more than 5 simplices (the limit): counted from the \
         face lattice of the polytope before any triangulation is built, the count passes the \
         limit at vertex 4, whose vertex figure has dimension 2, 4 vertices (the edges at the \
         vertex) and 4 facets (the facets of the polytope through the vertex); raise the \
         limit with --max-simplices"
    );
}

#[test]
fn wachspress_count_of_cross_polytopes() {
    // The vertex figure of the d-cross-polytope at e_0 is the (d−1)-cross-polytope
    // (2(d − 1) vertices: every vertex but ±e_0; 2^(d−1) facets), whose polar is the
    // (d−1)-cube: (d − 1)! simplices per vertex, 2d vertices. d = 3: 6 · 2 = 12;
    // d = 4: 8 · 6 = 48; d = 5: 10 · 24 = 240.
    for (d, total, per_vertex) in [(3usize, 12usize, 2usize), (4, 48, 6), (5, 240, 24)] {
        let p = cross(d);
        assert_eq!(p.wachspress_simplex_count(total), Ok(total));
        assert_eq!(terms_built(&p), total);
        // one below: the last vertex (2d − 1) passes the limit, the others fit
        assert_eq!(
            p.wachspress_simplex_count(total - 1),
            Err(CoordError::TooLarge {
                limit: total - 1,
                vertex: 2 * d - 1,
                dim: d - 1,
                edges: 2 * (d - 1),
                facets: 1 << (d - 1),
            })
        );
        // exactly the first 2d − 1 vertices' worth: the last vertex passes; one less:
        // the one before it does
        assert!(matches!(
            p.wachspress_simplex_count(total - per_vertex),
            Err(CoordError::TooLarge { vertex, .. }) if vertex == 2 * d - 1
        ));
        assert!(matches!(
            p.wachspress_simplex_count(total - per_vertex - 1),
            Err(CoordError::TooLarge { vertex, .. }) if vertex == 2 * d - 2
        ));
    }
}

#[test]
fn wachspress_count_with_rays() {
    // {x ≥ 0, y ≥ 0, x + y ≥ 1}: vertices (1, 0), (0, 1), rays (1, 0), (0, 1). At (1, 0)
    // the edges are the segment to (0, 1) and the ray (1, 0): the polar of the vertex
    // figure is a segment (1 simplex) and the ray edge's face of it a point (1 simplex
    // of the ray term); the same at (0, 1). Total 4; with 3, vertex 1 passes the limit.
    let gens = vec![
        Generator::Point(vec![q(1), q(0)]),
        Generator::Point(vec![q(0), q(1)]),
        Generator::Ray(vec![q(1), q(0)]),
        Generator::Ray(vec![q(0), q(1)]),
    ];
    let p = Polytope::from_generators(&gens).unwrap();
    assert_eq!(p.wachspress_simplex_count(4), Ok(4));
    assert_eq!(
        p.try_wachspress(3).unwrap_err(),
        CoordError::TooLarge {
            limit: 3,
            vertex: 1,
            dim: 1,
            edges: 2,
            facets: 2,
        }
    );
}

#[test]
fn wachspress_refuses_the_12_cross_polytope_at_its_first_vertex() {
    // The polar of the vertex figure at vertex 0 is the 11-cube: 11! = 39 916 800
    // simplices for that vertex alone, far beyond MAX_WACHSPRESS_SIMPLICES = 250 000, so
    // the count stops inside vertex 0 (the cap is passed after at most 250 001 simplices
    // of it have been counted). Its vertex figure, the 11-cross-polytope, has 22 vertices
    // (the 24 vertices but ±e_0) and 2^11 = 2048 facets. The refusal comes from the count,
    // which builds no triangulation: try_wachspress returns exactly the count's error.
    let p = cross(12);
    let e = CoordError::TooLarge {
        limit: MAX_WACHSPRESS_SIMPLICES,
        vertex: 0,
        dim: 11,
        edges: 22,
        facets: 2048,
    };
    assert_eq!(
        p.wachspress_simplex_count(MAX_WACHSPRESS_SIMPLICES),
        Err(e.clone())
    );
    assert_eq!(p.try_wachspress(MAX_WACHSPRESS_SIMPLICES).unwrap_err(), e);
}

// The certified inertia of a Colin de Verdière matrix (`CdvMatrix::certified_inertia_within`):
// the exact L D Lᵀ is counted symbolically before it starts, the Schur certificate's dense
// eliminations are estimated before they start.

fn hexagon() -> Polytope<Rational> {
    poly(&[
        vec![2, 0],
        vec![1, 2],
        vec![-1, 2],
        vec![-2, 0],
        vec![-1, -2],
        vec![1, -2],
    ])
}

#[test]
fn ldl_operation_count_of_a_cycle_is_exact_and_checked_first() {
    // The CdV matrix of a polygon with n vertices has the pattern of the n-cycle. A
    // symbolic elimination of a cycle removes a vertex of degree 2 (2·3/2 = 3
    // multiply-adds) and joins its two neighbours, leaving the (n − 1)-cycle, down to the
    // triangle (3, then 1, then 0): 3(n − 3) + 4 = 3n − 5. Hexagon: 13; square: 7.
    let m = cdv_matrix(&hexagon()).unwrap();
    let s = m.symmetric_matrix().unwrap();
    assert_eq!(ldl_operation_count(&s, 13), Some(13));
    assert_eq!(ldl_operation_count(&s, 12), None);
    let limits = |max_ldl_operations| InertiaLimits {
        max_ldl_operations,
        ..InertiaLimits::default()
    };
    let c = m
        .certified_inertia_within(InertiaMethod::Ldl, &limits(13))
        .unwrap();
    // Lovász / Izmestiev: (1, d, n − d − 1) = (1, 2, 3)
    assert_eq!(c.inertia(), Inertia::new(1, 2, 3));
    let e = m
        .certified_inertia_within(InertiaMethod::Ldl, &limits(12))
        .unwrap_err();
    assert_eq!(
        e,
        CdvError::LdlTooCostly {
            n: 6,
            nnz: s.nnz(),
            limit: 12,
        }
    );
    assert!(e.to_string().contains("more than 12 multiply-adds"));
    assert!(e.to_string().contains("--max-ldl-operations"));
    // a budget of 0 refuses the square (7 multiply-adds) before any exact arithmetic;
    // Auto takes the L D Lᵀ at 4 ≤ LDL_MAX_VERTICES vertices
    let sq = cdv_matrix(&square()).unwrap();
    let nnz = sq.symmetric_matrix().unwrap().nnz();
    for method in [InertiaMethod::Ldl, InertiaMethod::Auto] {
        assert_eq!(
            sq.certified_inertia_within(method, &limits(0)).unwrap_err(),
            CdvError::LdlTooCostly {
                n: 4,
                nnz,
                limit: 0
            }
        );
    }
    assert!(sq
        .certified_inertia_within(InertiaMethod::Ldl, &limits(7))
        .is_ok());
}

#[test]
fn schur_work_budget_of_0_refuses_before_the_elimination() {
    // The square: n = 4, d = 2; the separator starts at ⌊√4⌋ = 2 = n − d rows (no
    // interior). Its two 2×2 eliminations (C_r ∓ shift·I) have one step updating one
    // entry: dense_bareiss_work(2, bits) = 3 · w², w = ⌈(bits + 2)/64⌉ + 1 = 2 for entries
    // of at most 62 bits (C_r is rounded to 30 significant bits): 12 each, 24 in all.
    assert_eq!(dense_bareiss_work(2, 30), 12);
    let sq = cdv_matrix(&square()).unwrap();
    let limits = |max_schur_work| InertiaLimits {
        max_schur_work,
        ..InertiaLimits::default()
    };
    let e = sq
        .certified_inertia_within(InertiaMethod::Schur, &limits(0))
        .unwrap_err();
    let CdvError::SchurTooCostly {
        separator,
        bits,
        work,
        limit,
    } = e.clone()
    else {
        panic!("expected SchurTooCostly, got {e:?}");
    };
    assert_eq!((separator, work, limit), (2, 24, 0));
    assert!(bits <= 62);
    assert!(e.to_string().contains("--max-schur-work"));
    // one below its own estimate is refused, the estimate itself suffices
    assert!(matches!(
        sq.certified_inertia_within(InertiaMethod::Schur, &limits(23)),
        Err(CdvError::SchurTooCostly { limit: 23, .. })
    ));
    let c = sq
        .certified_inertia_within(InertiaMethod::Schur, &limits(24))
        .unwrap();
    assert_eq!((c.method(), c.inertia()), ("schur", Inertia::new(1, 2, 1)));
}

#[test]
fn cube_7_inertia_refused_by_both_budgets_or_certified_within_them() {
    // The small analogue of the 10-cube (measured: its Schur certificate needs a 254-row
    // separator, 4·10¹⁰ word operations, its L D Lᵀ 1.4·10⁷ multiply-adds, both over the
    // defaults; too slow for the test suite). n = 128 > LDL_MAX_VERTICES, so Auto tries the Schur
    // certificate first; with a Schur budget of 0 it falls back to the L D Lᵀ, and with
    // that one below its own symbolic count both are refused: Auto reports the Schur
    // refusal.
    let m = cdv_matrix(&cube(7)).unwrap();
    let ops = ldl_operation_count(&m.symmetric_matrix().unwrap(), u64::MAX).unwrap();
    let both = InertiaLimits {
        max_ldl_operations: ops - 1,
        max_schur_work: 0,
    };
    let e = m
        .certified_inertia_within(InertiaMethod::Auto, &both)
        .unwrap_err();
    assert!(
        matches!(e, CdvError::SchurTooCostly { limit: 0, .. }),
        "{e}"
    );
    assert!(matches!(
        m.certified_inertia_within(InertiaMethod::Ldl, &both),
        Err(CdvError::LdlTooCostly {
            n: 128,
            limit,
            ..
        }) if limit == ops - 1
    ));
    // the L D Lᵀ at exactly its count: Auto falls back to it
    let ldl_only = InertiaLimits {
        max_ldl_operations: ops,
        max_schur_work: 0,
    };
    let c = m
        .certified_inertia_within(InertiaMethod::Auto, &ldl_only)
        .unwrap();
    // (1, d, n − d − 1) = (1, 7, 120)
    assert_eq!((c.method(), c.inertia()), ("ldl", Inertia::new(1, 7, 120)));
    // the defaults certify it by the Schur route
    let c = m
        .certified_inertia_within(InertiaMethod::Auto, &InertiaLimits::default())
        .unwrap();
    assert_eq!(
        (c.method(), c.inertia()),
        ("schur", Inertia::new(1, 7, 120))
    );
}

#[test]
fn default_inertia_limits_accept_every_corpus_case() {
    // The cases `verify` builds a CdV matrix for (bounded, dimension at most
    // COORDINATE_CHECKS_MAX_DIM, centred): each is certified (1, d, n − d − 1) within
    // the default limits by every method.
    let mut tried = 0;
    for case in corpus() {
        let built = match &case.input {
            CaseInput::Generators(r) => Polytope::from_generators(r),
            CaseInput::Inequalities(r) => Polytope::from_inequalities(r),
        };
        let Ok(p) = built else { continue };
        if !p.is_bounded() || p.dim() > COORDINATE_CHECKS_MAX_DIM {
            continue;
        }
        let p = centred(&p).unwrap();
        let m = cdv_matrix(&p).unwrap();
        let (n, d) = (m.n(), p.dim());
        for method in [
            InertiaMethod::Auto,
            InertiaMethod::Ldl,
            InertiaMethod::Schur,
        ] {
            let c = m
                .certified_inertia_within(method, &InertiaLimits::default())
                .unwrap_or_else(|e| panic!("{} {method:?}: {e}", case.name));
            assert_eq!(c.inertia(), Inertia::new(1, d, n - d - 1), "{}", case.name);
        }
        tried += 1;
    }
    // not vacuous: the corpus has dozens of such cases (34 when this test was written)
    assert!(tried >= 30, "{tried}");
}
