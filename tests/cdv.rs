//! Colin de Verdière matrices (eqs. (7), (8)), exact (`==` on rationals): the reference
//! matrices of MATH.md, the independent routes (2D closed form, Lovász's 3D formula, the
//! dual-wall formula in any dimension) against the cone construction, and the exact checks.

use polardual::cdv::{closed_form_2d, dual_volume, dual_wall_weights, lovasz_weights, CdvError};
use polardual::dual::polar_dual;
use polardual::{Generator, Polytope, Rational, Scalar};
use proptest::prelude::*;

#[cfg(not(feature = "proptest"))]
#[allow(dead_code)]
#[path = "../src/strategies.rs"]
mod strategies;
#[cfg(not(feature = "proptest"))]
use polardual::linalg;
#[cfg(feature = "proptest")]
use polardual::strategies;

use strategies::{polytope_with_interior_point, rational_point_set};

mod common;
use common::{centred, q, qr, qv};

fn config(cases: u32) -> ProptestConfig {
    common::config(cases, "proptest-regressions/cdv.txt")
}

/// The adjacency matrix of the polytope's edge graph.
fn adjacency(p: &Polytope<Rational>) -> Vec<Vec<Rational>> {
    let n = p.vertices().len();
    let mut a = vec![vec![q(0); n]; n];
    for &(i, j) in p.edges() {
        a[i][j] = q(1);
        a[j][i] = q(1);
    }
    a
}

fn cube() -> Polytope<Rational> {
    let pts: Vec<Vec<Rational>> = (0..8)
        .map(|m| {
            (0..3)
                .map(|k| q(if (m >> k) & 1 == 1 { 1 } else { -1 }))
                .collect()
        })
        .collect();
    Polytope::from_vertices(&pts).unwrap()
}

fn octahedron() -> Polytope<Rational> {
    let mut pts = Vec::new();
    for k in 0..3 {
        for s in [1, -1] {
            let mut v = qv(&[0, 0, 0]);
            v[k] = q(s);
            pts.push(v);
        }
    }
    Polytope::from_vertices(&pts).unwrap()
}

fn tetrahedron() -> Polytope<Rational> {
    let pts = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]];
    Polytope::from_vertices(&pts.iter().map(|v| qv(v)).collect::<Vec<_>>()).unwrap()
}

#[test]
fn reference_matrices() {
    // MATH.md, "Public reference values": cube [−1,1]³: M = (A − I)/4
    let p = cube();
    let a = adjacency(&p);
    let m = p.cdv_matrix().unwrap();
    let expected: Vec<Vec<Rational>> = (0..8)
        .map(|i| {
            (0..8)
                .map(|j| a[i][j].sub(&q(if i == j { 1 } else { 0 })).div(&q(4)))
                .collect()
        })
        .collect();
    assert_eq!(m.dense(), expected);
    assert!(m.checks().all_hold());
    // octahedron ±e_k: M = A
    let p = octahedron();
    let m = p.cdv_matrix().unwrap();
    assert_eq!(m.dense(), adjacency(&p));
    assert!(m.checks().all_hold());
    // tetrahedron (1,1,1),(1,−1,−1),(−1,1,−1),(−1,−1,1): every entry 1/2
    let m = tetrahedron().cdv_matrix().unwrap();
    assert_eq!(m.dense(), vec![vec![qr(1, 2); 4]; 4]);
    assert!(m.checks().all_hold());
}

#[test]
fn square_by_hand() {
    // the square [−1,1]²: by the paper's 2D formula, consecutive vertices v_i, v_{i+1}
    // have Det = 2, so M_{i,i±1} = 1/2, and v_{i−1}, v_{i+1} are opposite (Det = 0), so
    // M_ii = 0; the row sums 1 are the Wachspress weights at 0 (= 2·area(conv(0, e_1, e_2)) = 1).
    let pts: Vec<Vec<Rational>> = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
        .iter()
        .map(|v| qv(v))
        .collect();
    let p = Polytope::from_vertices(&pts).unwrap();
    let m = p.cdv_matrix().unwrap();
    let h = qr(1, 2);
    let z = q(0);
    let expected = vec![
        vec![z.clone(), h.clone(), z.clone(), h.clone()],
        vec![h.clone(), z.clone(), h.clone(), z.clone()],
        vec![z.clone(), h.clone(), z.clone(), h.clone()],
        vec![h.clone(), z.clone(), h.clone(), z.clone()],
    ];
    assert_eq!(m.dense(), expected);
    assert_eq!(closed_form_2d(&p).unwrap().unwrap(), expected);
}

#[test]
fn closed_form_2d_route() {
    proptest!(config(128), |(pts in rational_point_set(2, 3..12))| {
        let p = Polytope::from_vertices(&centred(&pts)).unwrap();
        let m = p.cdv_matrix().unwrap();
        prop_assert_eq!(m.dense(), closed_form_2d(&p).unwrap().unwrap());
        prop_assert!(m.checks().all_hold(), "{:?}", m.checks());
    });
}

#[test]
fn lovasz_route_3d() {
    proptest!(config(48), |(pts in rational_point_set(3, 4..20))| {
        let p = Polytope::from_vertices(&centred(&pts)).unwrap();
        let m = p.cdv_matrix().unwrap();
        let lov = lovasz_weights(&p).unwrap().unwrap();
        prop_assert_eq!(&m.mu_ij, &lov);
        prop_assert_eq!(&m.mu_ji, &lov);
        prop_assert_eq!(&dual_wall_weights(&p).unwrap(), &lov);
        prop_assert!(m.checks().all_hold(), "{:?}", m.checks());
    });
}

#[test]
fn dual_wall_route_any_dimension() {
    for dim in [2usize, 3, 4, 5] {
        proptest!(config(if dim < 5 { 24 } else { 8 }), |((pts, _) in polytope_with_interior_point(dim))| {
            let p = Polytope::from_vertices(&centred(&pts)).unwrap();
            let m = p.cdv_matrix().unwrap();
            let wall = dual_wall_weights(&p).unwrap();
            prop_assert_eq!(&m.mu_ij, &wall);
            prop_assert_eq!(&m.mu_ji, &wall);
        });
    }
}

#[test]
fn symmetric_and_mv_zero() {
    for dim in [2usize, 3, 4] {
        proptest!(config(16), |((pts, _) in polytope_with_interior_point(dim))| {
            let p = Polytope::from_vertices(&centred(&pts)).unwrap();
            let m = p.cdv_matrix().unwrap();
            let c = m.checks();
            prop_assert!(c.all_hold(), "{:?}", c);
            // the dual volume of the `total` check against the polar dual's own hull and
            // triangulation
            let zero = vec![q(0); dim];
            prop_assert_eq!(dual_volume(&p), polar_dual(&p, &zero).unwrap().volume);
            // each check can fail: perturb one μ, then symmetry, M V = 0 fail; the row sums
            // fail because ω no longer matches; perturbing ω breaks the row sums and M V = 0
            let mut bad = m.clone();
            bad.mu_ij[0] = bad.mu_ij[0].add(&q(1));
            let c = bad.checks();
            prop_assert!(c.symmetric.is_err() && c.mv_zero.is_err(), "{:?}", c);
            let mut bad = m.clone();
            bad.omega[0] = bad.omega[0].add(&q(1));
            let c = bad.checks();
            prop_assert!(c.row_sums.is_err() && c.mv_zero.is_err() && c.total.is_err(), "{:?}", c);
            let mut bad = m.clone();
            bad.mu_ij[0] = q(0);
            bad.mu_ji[0] = q(0);
            prop_assert!(bad.checks().edge_pattern.is_err());
        });
    }
}

#[test]
fn bad_polytopes() {
    // origin at a vertex: the square [0,1]²
    let sq: Vec<Vec<Rational>> = [[0, 0], [1, 0], [1, 1], [0, 1]]
        .iter()
        .map(|v| qv(v))
        .collect();
    let p = Polytope::from_vertices(&sq).unwrap();
    assert!(matches!(
        p.cdv_matrix(),
        Err(CdvError::OriginIsVertex { vertex: 0 })
    ));
    // origin inside an edge: [−1,1] × [0,1]
    let r: Vec<Vec<Rational>> = [[-1, 0], [1, 0], [1, 1], [-1, 1]]
        .iter()
        .map(|v| qv(v))
        .collect();
    let p = Polytope::from_vertices(&r).unwrap();
    assert!(matches!(
        p.cdv_matrix(),
        Err(CdvError::OriginNotInterior { where_: "on", .. })
    ));
    // origin outside
    let sq: Vec<Vec<Rational>> = [[1, 1], [2, 1], [2, 2], [1, 2]]
        .iter()
        .map(|v| qv(v))
        .collect();
    let p = Polytope::from_vertices(&sq).unwrap();
    assert!(matches!(
        p.cdv_matrix(),
        Err(CdvError::OriginNotInterior {
            where_: "outside",
            ..
        })
    ));
    // unbounded
    let rows = vec![
        Generator::Point(qv(&[-1, -1])),
        Generator::Ray(qv(&[1, 0])),
        Generator::Ray(qv(&[0, 1])),
    ];
    let p = Polytope::from_generators(&rows).unwrap();
    assert!(matches!(
        p.cdv_matrix(),
        Err(CdvError::Unbounded { rays: 2 })
    ));
}

#[test]
fn inertia_cdv_theorem() {
    use polardual::linalg::inertia::{characteristic_polynomial, descartes_inertia, Inertia};
    // MATH.md's reference spectra: cube (A − I)/4: A has eigenvalues 3, 1 (×3), −1 (×3),
    // −3, so (A − I)/4 has 1/2, 0 (×3), −1/2 (×3), −1: inertia (1, 3, 4); octahedron A:
    // 4, 0 (×3), −2 (×2): (1, 3, 2); tetrahedron J/2: 2, 0 (×3): (1, 3, 0).
    for (p, want) in [
        (cube(), Inertia::new(1, 3, 4)),
        (octahedron(), Inertia::new(1, 3, 2)),
        (tetrahedron(), Inertia::new(1, 3, 0)),
    ] {
        let m = p.cdv_matrix().unwrap();
        let cert = m.inertia().unwrap();
        assert_eq!(cert.inertia, want);
        assert_eq!(cert.verify(&m.symmetric_matrix().unwrap()), Ok(()));
        assert_eq!(
            descartes_inertia(&characteristic_polynomial(&m.dense())),
            want
        );
    }
    // the theorem (Lovász d = 3, Izmestiev any d) on random polytopes: (1, d, n − d − 1),
    // the certificate re-multiplies exactly, and Descartes' rule on the characteristic
    // polynomial (an independent exact computation) gives the same counts
    for dim in [2usize, 3, 4, 5] {
        proptest!(config(if dim < 5 { 16 } else { 6 }), |((pts, _) in polytope_with_interior_point(dim))| {
            let p = Polytope::from_vertices(&centred(&pts)).unwrap();
            let m = p.cdv_matrix().unwrap();
            let n = p.vertices().len();
            let cert = m.inertia().unwrap();
            prop_assert_eq!(cert.inertia, Inertia::new(1, dim, n - dim - 1));
            prop_assert_eq!(cert.verify(&m.symmetric_matrix().unwrap()), Ok(()));
            if n <= 16 {
                prop_assert_eq!(descartes_inertia(&characteristic_polynomial(&m.dense())), cert.inertia);
            }
        });
    }
    proptest!(config(16), |(pts in rational_point_set(3, 4..24))| {
        let p = Polytope::from_vertices(&centred(&pts)).unwrap();
        let m = p.cdv_matrix().unwrap();
        let n = p.vertices().len();
        prop_assert_eq!(m.inertia().unwrap().inertia, Inertia::new(1, 3, n - 4));
    });
}

#[test]
fn too_many_facets_at_a_vertex() {
    // the 9-cross-polytope: each vertex lies on 2^8 = 256 facets, above the limit of 128
    // (the 8-cross-polytope, 128 facets per vertex, is accepted)
    let d = 9;
    let mut pts = Vec::new();
    for k in 0..d {
        for s in [1, -1] {
            let mut v = vec![q(0); d];
            v[k] = q(s);
            pts.push(v);
        }
    }
    let p = Polytope::from_vertices(&pts).unwrap();
    assert!(matches!(
        p.cdv_matrix(),
        Err(CdvError::TooLarge {
            facets: 256,
            limit: 128,
            ..
        })
    ));
}

/// The dual volume built one dual facet at a time (faces found among that facet's ridges)
/// equals the reference route, the pulling triangulation of the whole dual with all dual
/// facets as the face structure ([`dual_volume_global`]), with `==` on every bounded corpus
/// case (centred so that 0 is interior) and on random polytopes in 2–5D.
#[test]
fn dual_volume_local_equals_global_route() {
    use polardual::cdv::dual_volume_global;
    use polardual::corpus::{corpus, CaseInput};
    let mut compared = 0;
    for case in corpus() {
        let p = match &case.input {
            CaseInput::Generators(g) => Polytope::from_generators(g),
            CaseInput::Inequalities(h) => Polytope::from_inequalities(h),
        };
        let Ok(p) = p else { continue };
        if !p.is_bounded() {
            continue;
        }
        // translated by its vertex centroid (an interior point), so that 0 is interior
        let p = Polytope::from_vertices(&centred(p.vertices())).unwrap();
        assert_eq!(dual_volume(&p), dual_volume_global(&p), "{}", case.name);
        compared += 1;
    }
    assert!(compared >= 20, "only {compared} corpus cases compared");
    for dim in [2usize, 3, 4, 5] {
        proptest!(config(if dim < 5 { 16 } else { 6 }), |((pts, _) in polytope_with_interior_point(dim))| {
            let p = Polytope::from_vertices(&centred(&pts)).unwrap();
            prop_assert_eq!(dual_volume(&p), dual_volume_global(&p));
        });
    }
}

/// The 3D closed form of the cone construction (integer, from the rays at each vertex)
/// equals the general route (the polar dual of every non-simple vertex's cone, as before
/// the closed form) with `==` on `μ_ij`, `μ_ji` and `ω`: on every bounded 3D corpus case
/// (centred), on random 3D polytopes and on rational points of the sphere.
#[test]
fn cone_3d_closed_form_equals_polar_dual_route() {
    use polardual::cdv::{cdv_matrix_by_polar_duals, CdvLimits};
    use polardual::corpus::{corpus, CaseInput};
    let same = |p: &Polytope<Rational>| {
        let fast = p.cdv_matrix().unwrap();
        let slow = cdv_matrix_by_polar_duals(p, &CdvLimits::default()).unwrap();
        fast.mu_ij == slow.mu_ij && fast.mu_ji == slow.mu_ji && fast.omega == slow.omega
    };
    let mut compared = 0;
    for case in corpus() {
        let p = match &case.input {
            CaseInput::Generators(g) => Polytope::from_generators(g),
            CaseInput::Inequalities(h) => Polytope::from_inequalities(h),
        };
        let Ok(p) = p else { continue };
        if p.dim() != 3 || !p.is_bounded() {
            continue;
        }
        let p = Polytope::from_vertices(&centred(p.vertices())).unwrap();
        assert!(same(&p), "{}", case.name);
        compared += 1;
    }
    assert!(compared >= 5, "only {compared} 3D corpus cases compared");
    proptest!(config(32), |((pts, _) in polytope_with_interior_point(3))| {
        let p = Polytope::from_vertices(&centred(&pts)).unwrap();
        prop_assert!(same(&p));
    });
    // 200 rational points of the unit sphere (stereographic images of (a, b)/7): most
    // vertices have more than 3 edges, so the closed form does most of the work
    let mut pts = Vec::new();
    'grid: for a in -7i64..=7 {
        for b in -7i64..=7 {
            let (qa, qb) = (qr(a, 7), qr(b, 7));
            let r2 = qa.mul(&qa).add(&qb.mul(&qb));
            let den = q(1).add(&r2);
            pts.push(vec![
                q(2).mul(&qa).div(&den),
                q(2).mul(&qb).div(&den),
                q(1).sub(&r2).div(&den),
            ]);
            if pts.len() == 200 {
                break 'grid;
            }
        }
    }
    let p = Polytope::from_vertices(&pts).unwrap();
    assert!(p.vertices().len() == 200 && same(&p));
}
