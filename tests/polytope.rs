//! Exact hull: combinatorics of classical polytopes against hand-derived counts.

use polardual::polytope::{Generator, Inequality, Polytope, PolytopeError, RowRole};
use polardual::{Rational, Scalar};

fn q(n: i64) -> Rational {
    Rational::from_i64(n)
}
fn rows(v: &[Vec<i64>]) -> Vec<Vec<Rational>> {
    v.iter()
        .map(|r| r.iter().map(|&x| q(x)).collect())
        .collect()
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
fn binom(n: usize, k: usize) -> usize {
    (0..k).fold(1, |acc, i| acc * (n - i) / (i + 1))
}

#[test]
fn cubes_have_the_cube_f_vector() {
    // f_k of the d-cube is 2^(d-k) C(d,k) (count: choose the k free coordinates, fix the rest)
    for d in 2..=5 {
        let p = Polytope::from_vertices(&rows(&cube(d))).unwrap();
        let expect: Vec<usize> = (0..d).map(|k| (1 << (d - k)) * binom(d, k)).collect();
        assert_eq!(p.f_vector(), expect, "d = {d}");
        assert_eq!(p.edges().len(), expect[1]);
        assert!(p.vertex_facets().iter().all(|f| f.len() == d));
    }
}

#[test]
fn the_face_lattice_within_a_budget_is_the_face_lattice_or_a_refusal() {
    use polardual::polytope::DEFAULT_MAX_FACE_WORK;
    use polardual::PolytopeError;
    // The 5-cube: 32 vertices (one 64-bit word of incidences per face) and 10 facets. The
    // first charge is the facets' storage, 10 × 4 (1 + 4) = 200 units: 199 refuses before
    // any face is built, for the f-vector and the lattice alike.
    let p = Polytope::from_vertices(&rows(&cube(5))).unwrap();
    let refused = |e: PolytopeError| match e {
        PolytopeError::BudgetExceeded { needed, limit, .. } => needed > limit,
        _ => false,
    };
    assert!(p.f_vector_within(199).is_err_and(refused));
    assert!(p.face_lattice_within(199).is_err_and(refused));
    // within the default budget: the same answers as without a budget
    assert_eq!(
        p.f_vector_within(DEFAULT_MAX_FACE_WORK).unwrap(),
        p.f_vector()
    );
    assert_eq!(
        p.face_lattice_within(DEFAULT_MAX_FACE_WORK).unwrap(),
        p.face_lattice()
    );
    // a budget either gives the f-vector of the unbounded call or refuses: never another
    // answer (the charges grow with the levels built, so every budget is one or the other)
    // (the 5-cube's lattice is charged a few 10^4 units: the sweep sees both outcomes)
    let full = p.f_vector();
    let (mut answered, mut refusals) = (0, 0);
    for budget in (0..60_000).step_by(293) {
        match p.f_vector_within(budget) {
            Ok(f) => {
                assert_eq!(f, full, "budget {budget}");
                answered += 1;
            }
            Err(e) => {
                assert!(refused(e), "budget {budget}");
                assert!(
                    answered == 0,
                    "a larger budget refused after a smaller one answered"
                );
                refusals += 1;
            }
        }
    }
    assert!(answered > 0 && refusals > 0);
    assert!(
        p.f_vector_within(50).is_err(),
        "50 units hold the facets, not their ridges"
    );
}

#[test]
fn cross_polytopes_have_the_cross_f_vector() {
    // f_k of the d-cross-polytope is 2^(k+1) C(d, k+1) (a k-face picks k+1 axes and a sign each)
    for d in 2..=5 {
        let p = Polytope::from_vertices(&rows(&cross(d))).unwrap();
        let expect: Vec<usize> = (0..d).map(|k| (1 << (k + 1)) * binom(d, k + 1)).collect();
        assert_eq!(p.f_vector(), expect, "d = {d}");
        // every facet is ±x1 ± … ± xd ≤ 1
        for f in p.facets() {
            assert_eq!(f.b, q(1));
            assert!(f.a.iter().all(|x| *x == q(1) || *x == q(-1)));
        }
    }
}

#[test]
fn the_24_cell() {
    // the 24-cell (permutations of (±1,±1,0,0)) is self-dual with f = (24, 96, 96, 24)
    let mut v = Vec::new();
    for i in 0..4 {
        for j in i + 1..4 {
            for si in [1, -1] {
                for sj in [1, -1] {
                    let mut x = vec![0; 4];
                    x[i] = si;
                    x[j] = sj;
                    v.push(x);
                }
            }
        }
    }
    let p = Polytope::from_vertices(&rows(&v)).unwrap();
    assert_eq!(p.f_vector(), vec![24, 96, 96, 24]);
}

#[test]
fn cyclic_polytope_c12_4() {
    // C(12,4): 2-neighbourly, so f_1 = C(12,2) = 66; Gale's evenness condition gives
    // n(n-3)/2 = 54 facets; simplicial, so f_2 = 4·54/2 = 108.
    let v: Vec<Vec<i64>> = (1..=12i64)
        .map(|t| (1..=4).map(|k| t.pow(k)).collect())
        .collect();
    let p = Polytope::from_vertices(&rows(&v)).unwrap();
    assert_eq!(p.f_vector(), vec![12, 66, 108, 54]);
}

#[test]
fn simplices() {
    // the standard d-simplex has f_k = C(d+1, k+1)
    for d in 2..=6 {
        let mut v = vec![vec![0; d]];
        for k in 0..d {
            let mut e = vec![0; d];
            e[k] = 1;
            v.push(e);
        }
        let p = Polytope::from_vertices(&rows(&v)).unwrap();
        let expect: Vec<usize> = (0..d).map(|k| binom(d + 1, k + 1)).collect();
        assert_eq!(p.f_vector(), expect);
    }
}

#[test]
fn h_representation_with_redundant_and_repeated_rows() {
    // the square |x| ≤ 1, |y| ≤ 1 given with x + y ≤ 5 (redundant) and 2x ≤ 2 (repeat of x ≤ 1)
    let ineq = |a: [i64; 2], b: i64| Inequality {
        a: vec![q(a[0]), q(a[1])],
        b: q(b),
    };
    let h = vec![
        ineq([1, 0], 1),
        ineq([1, 1], 5),
        ineq([-1, 0], 1),
        ineq([2, 0], 2),
        ineq([0, 1], 1),
        ineq([0, -1], 1),
    ];
    let p = Polytope::from_inequalities(&h).unwrap();
    assert_eq!(p.vertices().len(), 4);
    assert_eq!(
        p.input_roles(),
        &[
            RowRole::Facet(0),
            RowRole::RedundantInequality,
            RowRole::Facet(1),
            RowRole::RedundantInequality,
            RowRole::Facet(2),
            RowRole::Facet(3),
        ]
    );
    // vertices sorted lexicographically
    assert_eq!(
        p.vertices(),
        &rows(&[vec![-1, -1], vec![-1, 1], vec![1, -1], vec![1, 1]])[..]
    );
}

#[test]
fn orthant_given_by_rays_only_is_a_cone_with_apex_0() {
    let g: Vec<Generator<Rational>> = cross(3)
        .into_iter()
        .filter(|v| v.iter().all(|&x| x >= 0))
        .map(|v| Generator::Ray(v.into_iter().map(q).collect()))
        .collect();
    let p = Polytope::from_generators(&g).unwrap();
    assert_eq!(p.vertices(), &[vec![q(0), q(0), q(0)]]);
    assert_eq!(p.rays().len(), 3);
    assert_eq!(p.ray_edges().len(), 3);
    // apex, 3 unbounded edges, 3 unbounded 2-faces
    assert_eq!(p.f_vector(), vec![1, 3, 3]);
}

#[test]
fn errors() {
    let e = Polytope::from_vertices(&rows(&[
        vec![0, 0, 0],
        vec![1, 0, 0],
        vec![0, 1, 0],
        vec![1, 1, 0],
    ]));
    assert_eq!(
        e.unwrap_err(),
        PolytopeError::NotFullDimensional {
            dim: 3,
            affine_dim: 2
        }
    );
    let e = Polytope::from_vertices(&rows(&[vec![0, 0], vec![1, 0], vec![0, 1], vec![1, 0]]));
    assert_eq!(
        e.unwrap_err(),
        PolytopeError::Duplicate { row: 3, first: 1 }
    );
    let e = Polytope::from_vertices(&rows(&[vec![0, 0], vec![1, 0]]));
    assert_eq!(
        e.unwrap_err(),
        PolytopeError::TooFewPoints { dim: 2, got: 2 }
    );
    let g = vec![
        Generator::Point(vec![q(0), q(0)]),
        Generator::Ray(vec![q(1), q(0)]),
        Generator::Ray(vec![q(-1), q(0)]),
        Generator::Ray(vec![q(0), q(1)]),
    ];
    assert_eq!(
        Polytope::from_generators(&g).unwrap_err(),
        PolytopeError::Lineality { lineality_dim: 1 }
    );
    let ineq = |a: [i64; 2], b: i64| Inequality {
        a: vec![q(a[0]), q(a[1])],
        b: q(b),
    };
    let e = Polytope::from_inequalities(&[
        ineq([1, 0], 0),
        ineq([-1, 0], -1),
        ineq([0, 1], 1),
        ineq([0, -1], 1),
    ]);
    assert_eq!(e.unwrap_err(), PolytopeError::Infeasible);
    // the strip |x| ≤ 1 contains the line x = 0
    let e = Polytope::from_inequalities(&[ineq([1, 0], 1), ineq([-1, 0], 1)]);
    assert_eq!(
        e.unwrap_err(),
        PolytopeError::Lineality { lineality_dim: 1 }
    );
    // the half-strip |x| ≤ 1, y ≤ 1 is pointed: vertices (±1, 1), ray (0, −1)
    let p =
        Polytope::from_inequalities(&[ineq([1, 0], 1), ineq([-1, 0], 1), ineq([0, 1], 1)]).unwrap();
    assert_eq!(p.vertices(), &rows(&[vec![-1, 1], vec![1, 1]])[..]);
    assert_eq!(p.rays(), &rows(&[vec![0, -1]])[..]);
    assert_eq!(p.f_vector(), vec![2, 3]);
}

#[test]
fn vertex_figure_of_a_square_pyramid_apex() {
    // apex (0,0,1) over the square [-1,1]^2 × {0}: 4 side facets and 4 edges meet at the
    // apex (a non-simple vertex); each edge lies on exactly 2 of those facets
    let p = Polytope::from_vertices(&rows(&[
        vec![-1, -1, 0],
        vec![1, -1, 0],
        vec![1, 1, 0],
        vec![-1, 1, 0],
        vec![0, 0, 1],
    ]))
    .unwrap();
    let vf = p.vertex_figure(4);
    assert_eq!(vf.facets.len(), 4);
    assert_eq!(vf.edges.len(), 4);
    assert!(vf.edge_facets.iter().all(|f| f.len() == 2));
    // every facet at the apex contains exactly 2 of its edges
    for k in 0..4 {
        assert_eq!(vf.edge_facets.iter().filter(|f| f.contains(&k)).count(), 2);
    }
    // a base vertex is simple: 3 facets, 3 edges
    let vf = p.vertex_figure(0);
    assert_eq!((vf.facets.len(), vf.edges.len()), (3, 3));
}
