//! Tests of `polardual::check` and `polardual::corpus`: every identity holds on the corpus,
//! every identity CAN fail (corrupted hull data or wrong input make it fail), and the hull
//! agrees with a brute-force facet enumeration on the small cases.
//!
//! Hand-made hulls below are written down from the definitions (the square `[-1,1]²` and
//! the positive orthant of R³), so the checks are tested independently of the hull engine.

use polardual::check::{self, view_checks, Check, HullView};
use polardual::corpus::{corpus, CaseInput};
use polardual::linalg::null_space;
use polardual::polytope::RowRole;
use polardual::scalar::primitive_integer_vector;
use polardual::{Generator, Inequality, Polytope, Rational, Scalar};
use std::collections::BTreeSet;

fn q(n: i64) -> Rational {
    Rational::from_i64(n)
}
fn v(x: &[i64]) -> Vec<Rational> {
    x.iter().map(|&a| q(a)).collect()
}
fn ineq(a: &[i64], b: i64) -> Inequality<Rational> {
    Inequality { a: v(a), b: q(b) }
}

fn holds(cs: &[Check], id: &str) -> bool {
    let c = cs
        .iter()
        .find(|c| c.identity == id)
        .unwrap_or_else(|| panic!("no check {id} in {cs:?}"));
    c.holds
}

/// The square `[-1,1]²`, written down by hand: vertices in the order of the input rows,
/// facets `x ≤ 1, −x ≤ 1, y ≤ 1, −y ≤ 1`.
fn square() -> (CaseInput<Rational>, HullView<Rational>) {
    let pts = [[-1, -1], [1, -1], [1, 1], [-1, 1]];
    let mut rows: Vec<Generator<Rational>> = pts.iter().map(|p| Generator::Point(v(p))).collect();
    rows.push(Generator::Point(v(&[0, 0]))); // redundant centre
    let facets = vec![
        ineq(&[1, 0], 1),
        ineq(&[-1, 0], 1),
        ineq(&[0, 1], 1),
        ineq(&[0, -1], 1),
    ];
    let h = HullView {
        dim: 2,
        vertices: pts.iter().map(|p| v(p)).collect(),
        rays: vec![],
        facets,
        facet_vertices: vec![vec![1, 2], vec![0, 3], vec![2, 3], vec![0, 1]],
        facet_rays: vec![vec![]; 4],
        vertex_facets: vec![vec![1, 3], vec![0, 3], vec![0, 2], vec![1, 2]],
        ray_facets: vec![],
        edges: vec![(0, 1), (0, 3), (1, 2), (2, 3)],
        ray_edges: vec![],
        input_roles: vec![
            RowRole::Vertex(0),
            RowRole::Vertex(1),
            RowRole::Vertex(2),
            RowRole::Vertex(3),
            RowRole::RedundantGenerator,
        ],
        f_vector: vec![4, 4],
    };
    (CaseInput::Generators(rows), h)
}

/// The positive orthant of R³ given by its rays `e_1, e_2, e_3`: vertex 0, facets
/// `−x_i ≤ 0`, three unbounded edges, f = (1, 3, 3).
fn orthant() -> (CaseInput<Rational>, HullView<Rational>) {
    let rays: Vec<Vec<Rational>> = vec![v(&[1, 0, 0]), v(&[0, 1, 0]), v(&[0, 0, 1])];
    let rows: Vec<Generator<Rational>> = rays.iter().cloned().map(Generator::Ray).collect();
    let h = HullView {
        dim: 3,
        vertices: vec![v(&[0, 0, 0])],
        rays,
        facets: vec![
            ineq(&[-1, 0, 0], 0),
            ineq(&[0, -1, 0], 0),
            ineq(&[0, 0, -1], 0),
        ],
        facet_vertices: vec![vec![0]; 3],
        facet_rays: vec![vec![1, 2], vec![0, 2], vec![0, 1]],
        vertex_facets: vec![vec![0, 1, 2]],
        ray_facets: vec![vec![1, 2], vec![0, 2], vec![0, 1]],
        edges: vec![],
        ray_edges: vec![(0, 0), (0, 1), (0, 2)],
        input_roles: vec![RowRole::Ray(0), RowRole::Ray(1), RowRole::Ray(2)],
        f_vector: vec![1, 3, 3],
    };
    (CaseInput::Generators(rows), h)
}

/// Every check except the round trip (which needs the hull engine) holds on the
/// hand-made hulls.
#[test]
fn hand_made_hulls_pass_the_engine_free_checks() {
    for (name, (input, h)) in [("square", square()), ("orthant", orthant())] {
        for c in view_checks(&input, &h) {
            if c.identity == check::V_H_V_ROUNDTRIP {
                continue;
            }
            assert!(c.holds, "{name}: {c:?}");
        }
    }
}

#[test]
fn euler_poincare_can_fail() {
    let (input, mut h) = square();
    h.f_vector = vec![4, 5];
    let cs = view_checks(&input, &h);
    assert!(!holds(&cs, check::EULER_POINCARE));
    assert!(!holds(&cs, check::F_VECTOR_CONSISTENT));
    // the bounded formula applied to an unbounded polyhedron fails: the orthant with its
    // rays removed from the view is "bounded" with f = (1, 3, 3): 1 − 3 + 3 = 1 ≠ 2
    let (_, mut o) = orthant();
    o.rays.clear();
    assert!(!check::check_euler_poincare(&o).holds);
    // too short an f-vector
    let (_, mut h) = square();
    h.f_vector = vec![4];
    assert!(!check::check_euler_poincare(&h).holds);
}

#[test]
fn f_vector_consistency_can_fail() {
    let (input, mut h) = square();
    h.f_vector = vec![4, 4, 2];
    assert!(!holds(&view_checks(&input, &h), check::F_VECTOR_CONSISTENT));
}

#[test]
fn incidences_can_fail() {
    let (_, mut h) = square();
    h.facet_vertices[0] = vec![1];
    assert!(!check::check_incidences_exact(&h).holds);
    let (_, mut h) = square();
    h.vertex_facets[2] = vec![0, 1, 2];
    assert!(!check::check_incidences_exact(&h).holds);
    let (_, mut o) = orthant();
    o.ray_facets[0] = vec![1];
    assert!(!check::check_incidences_exact(&o).holds);
    let (_, mut o) = orthant();
    o.facet_rays[0] = vec![0, 1, 2];
    assert!(!check::check_incidences_exact(&o).holds);
}

#[test]
fn facets_primitive_can_fail() {
    let (_, mut h) = square();
    h.facets[0] = ineq(&[2, 0], 2);
    assert!(!check::check_facets_primitive(&h).holds);
    let (_, mut h) = square();
    h.facets[0].b = Rational::from_ratio(1, 2);
    assert!(!check::check_facets_primitive(&h).holds);
    let (_, mut h) = square();
    h.facets[1] = h.facets[0].clone();
    assert!(!check::check_facets_primitive(&h).holds);
}

#[test]
fn facets_tight_can_fail() {
    // x + y ≤ 2 is valid for the square but touches it only at (1, 1)
    let (_, mut h) = square();
    h.facets[0] = ineq(&[1, 1], 2);
    assert!(!check::check_facets_tight(&h).holds);
    // a hyperplane missing every vertex
    let (_, mut h) = square();
    h.facets[0] = ineq(&[1, 0], 2);
    assert!(!check::check_facets_tight(&h).holds);
    // unbounded: −x ≤ 0 without its rays is tight only at the apex
    let (_, mut o) = orthant();
    o.rays.truncate(1);
    assert!(!check::check_facets_tight(&o).holds);
}

#[test]
fn vertices_simple_or_more_can_fail() {
    // dropping facet x ≤ 1 leaves (1, ±1) on a single facet
    let (_, mut h) = square();
    h.facets.remove(0);
    assert!(!check::check_vertices_simple_or_more(&h).holds);
    // a point that is no vertex listed as one
    let (_, mut h) = square();
    h.vertices.push(v(&[1, 0]));
    assert!(!check::check_vertices_simple_or_more(&h).holds);
}

#[test]
fn rays_extreme_can_fail() {
    let (_, mut o) = orthant();
    o.rays.push(v(&[1, 1, 0])); // on one facet only: not extreme
    assert!(!check::check_rays_extreme(&o).holds);
    let (_, mut o) = orthant();
    o.rays[0] = v(&[2, 0, 0]); // not primitive
    assert!(!check::check_rays_extreme(&o).holds);
    let (_, mut o) = orthant();
    o.rays[0] = v(&[0, 0, 0]);
    assert!(!check::check_rays_extreme(&o).holds);
}

#[test]
fn edges_algebraic_can_fail() {
    let (_, mut h) = square();
    h.edges.pop();
    assert!(!check::check_edges_algebraic(&h).holds);
    let (_, mut h) = square();
    h.edges.push((0, 2)); // a diagonal
    assert!(!check::check_edges_algebraic(&h).holds);
    let (_, mut o) = orthant();
    o.ray_edges.pop();
    assert!(!check::check_edges_algebraic(&o).holds);
}

#[test]
fn input_satisfies_facets_can_fail() {
    let (mut input, h) = square();
    if let CaseInput::Generators(rows) = &mut input {
        rows.push(Generator::Point(v(&[2, 0])));
        rows.push(Generator::Ray(v(&[1, 0])));
    }
    assert!(!holds(
        &view_checks(&input, &h),
        check::INPUT_SATISFIES_FACETS
    ));
    let (mut input, h) = orthant();
    if let CaseInput::Generators(rows) = &mut input {
        rows.push(Generator::Ray(v(&[-1, 1, 1])));
    }
    assert!(!holds(
        &view_checks(&input, &h),
        check::INPUT_SATISFIES_FACETS
    ));
}

#[test]
fn generators_satisfy_input_can_fail() {
    let (_, h) = square();
    let rows = vec![ineq(&[1, 0], 1), ineq(&[1, 1], 1)];
    assert!(!check::check_generators_satisfy_input(&rows, &h).holds);
    let (_, o) = orthant();
    let rows = vec![ineq(&[1, 0, 0], 5)]; // bounds x: the ray e_1 violates it
    assert!(!check::check_generators_satisfy_input(&rows, &o).holds);
}

#[test]
fn input_roles_can_fail() {
    // a vertex row marked redundant
    let (input, mut h) = square();
    h.input_roles[2] = RowRole::RedundantGenerator;
    assert!(!check::check_input_roles(&input, &h).holds);
    // the centre marked as a vertex
    let (input, mut h) = square();
    h.input_roles[4] = RowRole::Vertex(0);
    assert!(!check::check_input_roles(&input, &h).holds);
    // two rows claiming the same vertex
    let (input, mut h) = square();
    h.input_roles[1] = RowRole::Vertex(0);
    assert!(!check::check_input_roles(&input, &h).holds);
    // a vertex that is no input row
    let (input, mut h) = square();
    h.vertices[3] = v(&[-1, 2]);
    assert!(!check::check_input_roles(&input, &h).holds);
    // a redundant point that is independently a vertex of the facets' polyhedron
    let (mut input, mut h) = square();
    if let CaseInput::Generators(rows) = &mut input {
        rows[4] = Generator::Point(v(&[1, 1]));
        rows[2] = Generator::Point(v(&[0, 0]));
    }
    h.input_roles[2] = RowRole::RedundantGenerator;
    h.input_roles[4] = RowRole::RedundantGenerator;
    assert!(!check::check_input_roles(&input, &h).holds);
    // wrong number of roles
    let (input, mut h) = square();
    h.input_roles.pop();
    assert!(!check::check_input_roles(&input, &h).holds);
    // rays only, but the apex is not 0
    let (input, mut o) = orthant();
    o.vertices[0] = v(&[1, 0, 0]);
    assert!(!check::check_input_roles(&input, &o).holds);
    // a ray row marked redundant although it is extreme
    let (input, mut o) = orthant();
    o.input_roles[0] = RowRole::RedundantGenerator;
    assert!(!check::check_input_roles(&input, &o).holds);
    // H input: a facet-defining row marked redundant, and a redundant row marked facet
    let (_, h) = square();
    let rows = vec![
        ineq(&[1, 0], 1),
        ineq(&[-1, 0], 1),
        ineq(&[0, 1], 1),
        ineq(&[0, -1], 1),
        ineq(&[1, 1], 5),
    ];
    let good = vec![
        RowRole::Facet(0),
        RowRole::Facet(1),
        RowRole::Facet(2),
        RowRole::Facet(3),
        RowRole::RedundantInequality,
    ];
    let hin = CaseInput::Inequalities(rows);
    let mut hh = h.clone();
    hh.input_roles = good.clone();
    assert!(check::check_input_roles(&hin, &hh).holds);
    hh.input_roles[0] = RowRole::RedundantInequality;
    assert!(!check::check_input_roles(&hin, &hh).holds);
    let mut hh = h.clone();
    hh.input_roles = good;
    hh.input_roles[4] = RowRole::Facet(0);
    assert!(!check::check_input_roles(&hin, &hh).holds);
}

// ---------------------------------------------------------------------------------------
// tests that need the exact hull engine

/// Every identity holds on every case of the built-in corpus.
#[test]
fn corpus_verifies() {
    let reports = check::verify_corpus();
    assert_eq!(reports.len(), corpus().len());
    let mut bad = Vec::new();
    for r in &reports {
        for c in r.checks.iter().filter(|c| !c.holds) {
            bad.push(format!("{}: {} — {:?}", r.name, c.identity, c.detail));
        }
    }
    assert!(bad.is_empty(), "failing checks:\n{}", bad.join("\n"));
    // every V case has the V round trip, every H case the H round trip
    for (case, r) in corpus().iter().zip(&reports) {
        let id = match case.input {
            CaseInput::Generators(_) => check::V_H_V_ROUNDTRIP,
            CaseInput::Inequalities(_) => check::H_V_H_ROUNDTRIP,
        };
        assert!(holds(&r.checks, id), "{}", case.name);
    }
}

/// Known f-vectors (from the literature: cyclic polytopes by Gale's evenness condition /
/// the upper bound theorem; the 24-cell (24, 96, 96, 24)).
#[test]
fn corpus_known_f_vectors() {
    let want: &[(&str, &[usize])] = &[
        ("simplex_3", &[4, 6, 4]),
        ("cube_3", &[8, 12, 6]),
        ("cube_4", &[16, 32, 24, 8]),
        ("cross_3", &[6, 12, 8]),
        ("cross_4", &[8, 24, 32, 16]),
        ("cyclic_12_4", &[12, 66, 108, 54]),
        ("cell_24", &[24, 96, 96, 24]),
        ("prism_pentagon", &[10, 15, 7]),
        ("pyramid_cube_4", &[9, 20, 18, 7]),
        ("cube_3_redundant", &[8, 12, 6]),
        ("cube_3_h_redundant", &[8, 12, 6]),
        ("orthant_3", &[1, 3, 3]),
        ("orthant_3_h", &[1, 3, 3]),
        ("parabola_2", &[7, 8]),
        ("triangle_times_ray", &[3, 6, 4]),
        ("cone_square_apex_111", &[1, 4, 4]),
    ];
    let reports = check::verify_corpus();
    for (name, f) in want {
        let r = reports
            .iter()
            .find(|r| r.name == *name)
            .unwrap_or_else(|| panic!("no case {name}"));
        assert_eq!(&r.f_vector[..f.len()], *f, "{name}");
    }
}

/// The V → H → V round trip fails when a vertex is dropped from or added to the view.
#[test]
fn roundtrip_can_fail() {
    let rows: Vec<Vec<Rational>> = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
        .iter()
        .map(|p| v(p))
        .collect();
    let p = Polytope::from_vertices(&rows).expect("square");
    let mut h = HullView::of(&p);
    assert!(check::check_v_h_v(&h).holds);
    h.vertices.pop();
    assert!(!check::check_v_h_v(&h).holds);
    let mut h = HullView::of(&p);
    h.vertices.push(v(&[0, 0]));
    assert!(!check::check_v_h_v(&h).holds);
    // H → V → H: a facet too many
    let mut h = HullView::of(&p);
    assert!(check::check_h_v_h(&h).holds);
    h.facets.push(ineq(&[1, 1], 2));
    assert!(!check::check_h_v_h(&h).holds);
    // unbounded: a ray missing
    let (_, o) = orthant();
    assert!(check::check_v_h_v(&o).holds);
    let mut o2 = o.clone();
    o2.rays.pop();
    assert!(!check::check_v_h_v(&o2).holds);
}

/// A wrong input fed to the checks of a right hull: the cube's hull against the input of
/// a larger cube.
#[test]
fn wrong_input_fails() {
    let c = corpus();
    let cube = c.iter().find(|c| c.name == "cube_3").expect("cube_3");
    let CaseInput::Generators(rows) = &cube.input else {
        panic!()
    };
    let p = Polytope::from_generators(rows).expect("cube hull");
    let bigger: Vec<Generator<Rational>> = rows
        .iter()
        .map(|g| Generator::Point(g.coords().iter().map(|x| x.mul(&q(2))).collect()))
        .collect();
    let cs = check::hull_checks(&CaseInput::Generators(bigger), &p);
    assert!(!holds(&cs, check::INPUT_SATISFIES_FACETS));
    assert!(!holds(&cs, check::INPUT_ROLES_CONSISTENT));
}

/// The facets of `conv(points) + cone(rays)` by brute force: every d-subset of the
/// homogenized generators `(1, v)`, `(0, r)` of rank d spans a hyperplane; it is a facet if
/// all generators lie on one side. Returns primitive integer rows `(b, a)` of `a·y ≤ b`.
fn brute_force_facets(rows: &[Generator<Rational>], d: usize) -> BTreeSet<Vec<String>> {
    let mut rows = rows.to_vec();
    if rows.iter().all(Generator::is_ray) {
        // a list of rays only is the cone with apex 0
        rows.push(Generator::Point(vec![q(0); d]));
    }
    let hom: Vec<Vec<Rational>> = rows
        .iter()
        .map(|g| {
            let mut h = vec![if g.is_ray() { q(0) } else { q(1) }];
            h.extend(g.coords().iter().cloned());
            h
        })
        .collect();
    let n = hom.len();
    let mut out = BTreeSet::new();
    let mut idx: Vec<usize> = (0..d).collect();
    loop {
        let m: Vec<Vec<Rational>> = idx.iter().map(|&i| hom[i].clone()).collect();
        let ns = null_space(&m, d + 1);
        if ns.len() == 1 {
            // normal c with c·(t, y) = 0 on the subset; the facet is c·(t, y) ≥ 0 or ≤ 0
            let c = &ns[0];
            let vals: Vec<Rational> = hom.iter().map(|g| polardual::linalg::dot(c, g)).collect();
            let pos = vals.iter().any(|x| *x > q(0));
            let neg = vals.iter().any(|x| *x < q(0));
            if !(pos && neg) {
                // orient so that every generator has c·g ≥ 0: c_0 t + c'·y ≥ 0 means
                // (−c')·y ≤ c_0 t, i.e. b = c_0, a = −c'
                let c: Vec<Rational> = if neg {
                    c.iter().map(|x| x.neg()).collect()
                } else {
                    c.clone()
                };
                let mut row = vec![c[0].clone()];
                row.extend(c[1..].iter().map(|x| x.neg()));
                let key = primitive_integer_vector(&row);
                // t ≥ 0 (the face at infinity of the homogenization) is no facet of P
                if key[1..].iter().any(|x| x.to_string() != "0") {
                    out.insert(key.iter().map(|x| x.to_string()).collect());
                }
            }
        }
        // next d-subset in lexicographic order
        let mut k = d;
        loop {
            if k == 0 {
                return out;
            }
            k -= 1;
            if idx[k] < n - d + k {
                idx[k] += 1;
                for j in k + 1..d {
                    idx[j] = idx[j - 1] + 1;
                }
                break;
            }
        }
    }
}

fn binom(n: usize, k: usize) -> u128 {
    (0..k).fold(1u128, |acc, i| acc * (n - i) as u128 / (i + 1) as u128)
}

/// The hull engine agrees with brute force on every small V case of the corpus.
#[test]
fn facets_match_brute_force() {
    let mut compared = 0;
    for case in corpus() {
        let CaseInput::Generators(rows) = &case.input else {
            continue;
        };
        let d = rows[0].coords().len();
        if rows.len() < d || binom(rows.len(), d) > 30_000 {
            continue;
        }
        let p = Polytope::from_generators(rows)
            .unwrap_or_else(|e| panic!("{}: hull failed: {e}", case.name));
        let got: BTreeSet<Vec<String>> = p
            .facets()
            .iter()
            .map(|f| {
                let mut row = vec![f.b.clone()];
                row.extend(f.a.iter().cloned());
                primitive_integer_vector(&row)
                    .iter()
                    .map(|x| x.to_string())
                    .collect()
            })
            .collect();
        assert_eq!(got, brute_force_facets(rows, d), "{}", case.name);
        compared += 1;
    }
    assert!(compared >= 20, "only {compared} cases compared");
}

// ---------------------------------------------------------------------------------------
// the Wachspress coordinate checks: each holds on good data and fails on corrupted data

use polardual::check::{samples, Sample, SampleKind};
use polardual::wachspress::{CoordError, Coordinates, Location};

fn r(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

/// The CGAL pentagon (MATH.md) and its samples.
fn pentagon() -> (Polytope<Rational>, Vec<Sample<Rational>>) {
    let pts = vec![
        vec![r(0, 1), r(0, 1)],
        vec![r(1, 1), r(0, 1)],
        vec![r(5, 4), r(3, 4)],
        vec![r(1, 2), r(3, 2)],
        vec![r(-1, 4), r(3, 4)],
    ];
    let p = Polytope::from_vertices(&pts).expect("pentagon");
    let s = samples(&p.wachspress()).expect("samples");
    (p, s)
}

/// A polytope from generator rows and its samples.
fn sampled(rows: &[Generator<Rational>]) -> (Polytope<Rational>, Vec<Sample<Rational>>) {
    let p = Polytope::from_generators(rows).expect("hull");
    let s = samples(&p.wachspress()).expect("samples");
    (p, s)
}

/// The box `[−1/2, 3/4] × [0, 5/3] × [1/3, 2]` and its samples.
fn rational_box() -> (Polytope<Rational>, Vec<Sample<Rational>>) {
    let mut rows = Vec::new();
    for m in 0..8 {
        let pick = |k: usize, lo: Rational, hi: Rational| if m >> k & 1 == 1 { hi } else { lo };
        rows.push(Generator::Point(vec![
            pick(0, r(-1, 2), r(3, 4)),
            pick(1, r(0, 1), r(5, 3)),
            pick(2, r(1, 3), r(2, 1)),
        ]));
    }
    sampled(&rows)
}

/// A triangle × ray (unbounded) and its samples.
fn prism_ray() -> (Polytope<Rational>, Vec<Sample<Rational>>) {
    sampled(&[
        Generator::Point(v(&[0, 0, 0])),
        Generator::Point(v(&[1, 0, 0])),
        Generator::Point(v(&[0, 1, 0])),
        Generator::Ray(v(&[0, 0, 1])),
    ])
}

fn index_of(s: &[Sample<Rational>], pred: impl Fn(&SampleKind) -> bool) -> usize {
    s.iter().position(|x| pred(&x.kind)).expect("sample kind")
}

fn generic(s: &[Sample<Rational>]) -> usize {
    index_of(s, |k| *k == SampleKind::Generic)
}

fn all_coordinate_checks_hold(p: &Polytope<Rational>) {
    for c in check::coordinate_checks(p) {
        assert!(c.holds, "{c:?}");
    }
}

#[test]
fn coordinate_checks_hold_on_good_data() {
    let (p, _) = pentagon();
    all_coordinate_checks_hold(&p);
    let (p, _) = rational_box();
    let cs = check::coordinate_checks(&p);
    assert!(holds(&cs, check::BOX_MULTILINEAR));
    let (p, _) = prism_ray();
    all_coordinate_checks_hold(&p);
}

#[test]
fn partition_of_unity_can_fail() {
    let (_, s) = pentagon();
    assert!(check::check_partition_of_unity(&s).holds);
    let g = generic(&s);
    let mut bad = s.clone();
    bad[g].coords.coordinates[0].add_assign(&r(1, 1000));
    assert!(!check::check_partition_of_unity(&bad).holds);
    // weights that are not proportional to the coordinates
    let mut bad = s.clone();
    let w0 = bad[g].coords.weights[0].mul(&q(2));
    bad[g].coords.weights[0] = w0;
    assert!(!check::check_partition_of_unity(&bad).holds);
}

#[test]
fn linear_precision_can_fail() {
    let (p, s) = pentagon();
    assert!(check::check_linear_precision(&p, &s).holds);
    let g = generic(&s);
    let mut bad = s.clone();
    bad[g].coords.coordinates.swap(0, 2);
    assert!(!check::check_linear_precision(&p, &bad).holds);
    // unbounded: a wrong ray weight
    let (p, s) = prism_ray();
    assert!(check::check_linear_precision(&p, &s).holds);
    let g = generic(&s);
    let mut bad = s.clone();
    let m = bad[g].coords.ray_weights[0].mul(&r(3, 2));
    bad[g].coords.ray_weights[0] = m;
    assert!(!check::check_linear_precision(&p, &bad).holds);
}

#[test]
fn ray_coordinates_can_fail() {
    let (p, s) = prism_ray();
    assert!(check::check_ray_coordinates(&p, &s).holds);
    assert!(check::coordinate_checks(&p)
        .iter()
        .any(|c| c.identity == check::RAY_COORDINATES && c.holds));
    let g = generic(&s);
    // the raw μ reported as the coefficient (the issue-9 bug)
    let mut bad = s.clone();
    bad[g].coords.ray_coordinates[0] = bad[g].coords.ray_weights[0].clone();
    assert!(!check::check_ray_coordinates(&p, &bad).holds);
    // c and μ consistent, but not reconstructing x
    let mut bad = s.clone();
    let c = bad[g].coords.ray_coordinates[0].mul(&r(3, 2));
    let m = bad[g].coords.ray_weights[0].mul(&r(3, 2));
    bad[g].coords.ray_coordinates[0] = c;
    bad[g].coords.ray_weights[0] = m;
    assert!(!check::check_ray_coordinates(&p, &bad).holds);
}

#[test]
fn non_negative_inside_can_fail() {
    let (p, s) = pentagon();
    assert!(check::check_non_negative_inside(&p, &s).holds);
    let g = generic(&s);
    // zero at an interior point
    let mut bad = s.clone();
    bad[g].coords.coordinates[1] = q(0);
    assert!(!check::check_non_negative_inside(&p, &bad).holds);
    // negative on the boundary
    let f = index_of(&s, |k| matches!(k, SampleKind::Facet(_)));
    let mut bad = s.clone();
    let i = (0..5)
        .find(|i| bad[f].coords.coordinates[*i].is_zero())
        .unwrap();
    bad[f].coords.coordinates[i] = r(-1, 7);
    assert!(!check::check_non_negative_inside(&p, &bad).holds);
    // an interior point reported on the boundary
    let mut bad = s.clone();
    bad[g].coords.location = Location::Boundary;
    assert!(!check::check_non_negative_inside(&p, &bad).holds);
    // a negative ray weight
    let (p, s) = prism_ray();
    let g = generic(&s);
    let mut bad = s.clone();
    bad[g].coords.ray_weights[0] = bad[g].coords.ray_weights[0].neg();
    assert!(!check::check_non_negative_inside(&p, &bad).holds);
}

#[test]
fn delta_at_vertices_can_fail() {
    let (p, s) = pentagon();
    assert!(check::check_delta_at_vertices(&p, &s).holds);
    let k = index_of(&s, |k| *k == SampleKind::Vertex(2));
    let mut bad = s.clone();
    bad[k].coords.coordinates.swap(2, 3);
    assert!(!check::check_delta_at_vertices(&p, &bad).holds);
    let mut bad = s.clone();
    bad[k].coords.location = Location::Boundary;
    assert!(!check::check_delta_at_vertices(&p, &bad).holds);
    // a vertex that was not sampled
    let mut bad = s.clone();
    bad.remove(k);
    assert!(!check::check_delta_at_vertices(&p, &bad).holds);
}

#[test]
fn boundary_agreement_can_fail() {
    let (p, s) = rational_box();
    let w = p.wachspress();
    assert!(check::check_boundary_agreement(&w, &s).holds);
    let f = index_of(&s, |k| matches!(k, SampleKind::Facet(_)));
    let face = s[f].coords.face.clone();
    assert_eq!(face.len(), 4);
    // on the face, two coordinates exchanged (still a partition of unity)
    let mut bad = s.clone();
    bad[f].coords.coordinates.swap(face[0], face[1]);
    assert!(!check::check_boundary_agreement(&w, &bad).holds);
    // mass moved off the face
    let off = (0..8).find(|i| !face.contains(i)).unwrap();
    let mut bad = s.clone();
    let c = &mut bad[f].coords.coordinates;
    let half = c[face[0]].div(&q(2));
    c[face[0]] = half.clone();
    c[off] = half;
    assert!(!check::check_boundary_agreement(&w, &bad).holds);
    // the wrong face reported
    let mut bad = s.clone();
    bad[f].coords.face.pop();
    assert!(!check::check_boundary_agreement(&w, &bad).holds);
    // an edge point with its interpolation reversed
    let e = index_of(&s, |k| matches!(k, SampleKind::Edge { .. }));
    let mut bad = s.clone();
    let ends = bad[e].coords.face.clone();
    bad[e].coords.coordinates.swap(ends[0], ends[1]);
    assert!(!check::check_boundary_agreement(&w, &bad).holds);
    // an interior formula whose limit is not the boundary value: right everywhere except
    // a constant offset moved between two vertices
    let shifted = |x: &[Rational]| -> Result<Coordinates<Rational>, CoordError> {
        let mut c = w.coordinates(x, &Default::default())?;
        c.coordinates[0].add_assign(&r(1, 100_000));
        c.coordinates[1].sub_assign(&r(1, 100_000));
        Ok(c)
    };
    assert!(
        check::check_boundary_agreement_with(&p, &s, &|x| w.coordinates(x, &Default::default()))
            .holds
    );
    assert!(!check::check_boundary_agreement_with(&p, &s, &shifted).holds);
    // an interior formula that converges too slowly: at t = 10^-m the difference is scaled
    // by 3^m, so it still shrinks at every step but only by ≈ 10/3 < 5
    let (p2, s2) = pentagon();
    let w2 = p2.wachspress();
    let fb = index_of(&s2, |k| matches!(k, SampleKind::Facet(_)));
    let xb = s2[fb].x.clone();
    let bb = s2[fb].coords.coordinates.clone();
    let centre = s2[index_of(&s2, |k| *k == SampleKind::Centroid)].x.clone();
    let slow = |x: &[Rational]| -> Result<Coordinates<Rational>, CoordError> {
        let mut c = w2.coordinates(x, &Default::default())?;
        let k = (0..2).find(|&k| centre[k] != xb[k]).unwrap();
        let mut t = x[k].sub(&xb[k]).div(&centre[k].sub(&xb[k]));
        let mut scale = q(1);
        while t < q(1) {
            t = t.mul(&q(10));
            scale = scale.mul(&q(3));
        }
        for (ci, bi) in c.coordinates.iter_mut().zip(&bb) {
            *ci = bi.add(&ci.sub(bi).mul(&scale));
        }
        Ok(c)
    };
    assert!(!check::check_boundary_agreement_with(&p2, &s2, &slow).holds);
}

#[test]
fn gradient_identities_can_fail() {
    let (p, s) = pentagon();
    assert!(check::check_gradient_identities(&p, &s).holds);
    let g = generic(&s);
    let mut bad = s.clone();
    bad[g].coords.gradients.as_mut().unwrap()[0][1].add_assign(&r(1, 3));
    assert!(!check::check_gradient_identities(&p, &bad).holds);
    // Σ ∇b_i = 0 kept, Σ v_i ⊗ ∇b_i = I broken: move a gradient between two vertices
    let mut bad = s.clone();
    let gr = bad[g].coords.gradients.as_mut().unwrap();
    gr.swap(0, 3);
    assert!(!check::check_gradient_identities(&p, &bad).holds);
    let mut bad = s.clone();
    bad[g].coords.gradients = None;
    assert!(!check::check_gradient_identities(&p, &bad).holds);
}

#[test]
fn affine_invariance_can_fail() {
    let (p, s) = pentagon();
    assert!(check::check_affine_invariance(&p, &s).holds);
    let g = generic(&s);
    let mut bad = s.clone();
    bad[g].coords.coordinates.swap(0, 1);
    assert!(!check::check_affine_invariance(&p, &bad).holds);
    // unbounded: the ray term
    let (p, s) = prism_ray();
    assert!(check::check_affine_invariance(&p, &s).holds);
    let g = generic(&s);
    let mut bad = s.clone();
    let m = bad[g].coords.ray_weights[0].mul(&q(2));
    bad[g].coords.ray_weights[0] = m;
    assert!(!check::check_affine_invariance(&p, &bad).holds);
    // the map is not a similarity and has det ≠ 0
    let (a, _) = check::affine_map::<Rational>(3);
    assert_ne!(polardual::linalg::det(&a), q(0));
    assert_ne!(a[1][0], q(0));
}

#[test]
fn simplex_barycentric_can_fail() {
    let (p, s) = sampled(&[
        Generator::Point(vec![r(1, 2), r(0, 1), r(-1, 3)]),
        Generator::Point(v(&[3, 1, 0])),
        Generator::Point(vec![r(0, 1), r(7, 4), r(1, 1)]),
        Generator::Point(v(&[1, 1, 3])),
    ]);
    assert!(check::is_simplex(&p));
    assert!(check::check_simplex_barycentric(&p, &s).holds);
    let g = generic(&s);
    let mut bad = s.clone();
    bad[g].coords.coordinates.swap(1, 2);
    assert!(!check::check_simplex_barycentric(&p, &bad).holds);
    // not a simplex
    let (p, s) = pentagon();
    assert!(!check::is_simplex(&p));
    assert!(!check::check_simplex_barycentric(&p, &s).holds);
}

#[test]
fn box_multilinear_can_fail() {
    let (p, s) = rational_box();
    assert!(check::box_bounds(&p).is_some());
    assert!(check::check_box_multilinear(&p, &s).holds);
    let g = generic(&s);
    let mut bad = s.clone();
    bad[g].coords.coordinates.swap(0, 7);
    assert!(!check::check_box_multilinear(&p, &bad).holds);
    // not a box
    let (p, s) = pentagon();
    assert!(check::box_bounds(&p).is_none());
    assert!(!check::check_box_multilinear(&p, &s).holds);
}

/// Every corpus case in dimensions 1–5 gets the coordinate checks, simplices and boxes
/// their closed-form comparison.
#[test]
fn corpus_has_the_coordinate_checks() {
    let reports = check::verify_corpus();
    let find = |n: &str| reports.iter().find(|r| r.name == n).unwrap();
    for r in &reports {
        let has = r
            .checks
            .iter()
            .any(|c| c.identity == check::PARTITION_OF_UNITY);
        assert_eq!(has, (1..=5).contains(&r.dimension), "{}", r.name);
    }
    for n in [
        "simplex_2",
        "simplex_5",
        "simplex_4_h",
        "simplex_5_rational",
    ] {
        assert!(holds(&find(n).checks, check::SIMPLEX_BARYCENTRIC), "{n}");
    }
    for n in [
        "cube_3",
        "cube_5",
        "cube_3_redundant",
        "cube_3_h_redundant",
        "box_3_rational",
        "box_4_rational_h",
    ] {
        assert!(holds(&find(n).checks, check::BOX_MULTILINEAR), "{n}");
    }
}

#[test]
fn dual_checks_can_fail() {
    let (p, s) = pentagon();
    let duals = check::dual_samples(&p, &s).expect("duals");
    assert_eq!(duals.len(), 2);
    assert!(check::check_stokes(&duals).holds);
    assert!(check::check_weighted_normals(&duals).holds);
    assert!(check::check_canonical_function(&duals).holds);
    assert!(check::check_routes_agree(&duals, &s).holds);
    // an area vector off by a little
    let mut bad = duals.clone();
    bad[1].dual.area_vectors[0][0].add_assign(&r(1, 97));
    assert!(!check::check_stokes(&bad).holds);
    assert!(!check::check_weighted_normals(&bad).holds);
    // a pyramid weight off: the volume no longer matches, the routes disagree
    let mut bad = duals.clone();
    let w = bad[0].dual.pyramid_weights[2].mul(&r(5, 4));
    bad[0].dual.pyramid_weights[2] = w;
    assert!(!check::check_canonical_function(&bad).holds);
    assert!(!check::check_routes_agree(&bad, &s).holds);
    assert!(!check::check_weighted_normals(&bad).holds);
    // the closed-form weights off (route (b) corrupted)
    let g = generic(&s);
    let mut bads = s.clone();
    let w = bads[g].coords.weights[0].mul(&q(2));
    bads[g].coords.weights[0] = w;
    assert!(!check::check_routes_agree(&duals, &bads).holds);
    // no duals at all
    assert!(!check::check_stokes::<Rational>(&[]).holds);
    // unbounded: a ray area vector off
    let (p, s) = prism_ray();
    let duals = check::dual_samples(&p, &s).expect("duals");
    assert!(check::check_stokes(&duals).holds);
    let mut bad = duals.clone();
    bad[0].dual.ray_area_vectors[0][2].add_assign(&r(1, 3));
    assert!(!check::check_stokes(&bad).holds);
    assert!(!check::check_weighted_normals(&bad).holds);
}
