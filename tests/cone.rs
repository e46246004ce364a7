//! Vector coordinates in cones (eqs. (4)–(6)), exact (`==` on rationals).
//!
//! Three routes are compared: the area vectors of the polar dual (route (a),
//! `Cone::vector_coordinates`), Warren's closed form with ray terms (route (b),
//! `Cone::vector_coordinates_warren`) and the 2D / 3D closed forms of MATH.md
//! (`Cone::vector_coordinates_closed_form`). Every result is also checked against the
//! defining identity `Σ μ_j r_j = ω v` with `μ_j ≥ 0`, `ω > 0`, computed here.

use polardual::cone::{Cone, ConeError, VectorCoordinates};
use polardual::wachspress::Location;
use polardual::{Generator, Inequality, Rational, Scalar};
use proptest::prelude::*;

#[cfg(not(feature = "proptest"))]
#[allow(dead_code)]
#[path = "../src/strategies.rs"]
mod strategies;
#[cfg(feature = "proptest")]
use polardual::strategies;

#[cfg(not(feature = "proptest"))]
use polardual::linalg;
use strategies::pointed_cone;

mod common;
use common::{q, qr, qv};

fn config(cases: u32) -> ProptestConfig {
    common::config(cases, "proptest-regressions/cone.txt")
}

/// `Σ_k c_k r_k` for the given rays.
fn combination(rays: &[Vec<Rational>], c: &[i64]) -> Vec<Rational> {
    let d = rays[0].len();
    (0..d)
        .map(|k| {
            rays.iter()
                .zip(c)
                .fold(q(0), |s, (r, &ck)| s.add(&r[k].mul(&q(ck))))
        })
        .collect()
}

/// The defining identity, checked here: `Σ μ_j r_j = ω v`, `μ_j ≥ 0`, `ω > 0`, and
/// `μ_j = 0` off the reported face.
fn assert_identity(cone: &Cone<Rational>, v: &[Rational], vc: &VectorCoordinates<Rational>) {
    let rays = cone.rays();
    assert_eq!(vc.mu.len(), rays.len());
    assert!(vc.omega > q(0), "ω = {:?}", vc.omega);
    for (j, m) in vc.mu.iter().enumerate() {
        assert!(*m >= q(0), "μ_{j} < 0");
        if !vc.face.contains(&j) {
            assert_eq!(*m, q(0), "μ_{j} off the face");
        } else {
            assert!(*m > q(0), "μ_{j} = 0 on the face");
        }
    }
    for k in 0..v.len() {
        let lhs = rays
            .iter()
            .zip(&vc.mu)
            .fold(q(0), |s, (r, m)| s.add(&r[k].mul(m)));
        assert_eq!(
            lhs,
            vc.omega.mul(&v[k]),
            "Σ μ r = ω v fails in coordinate {k}"
        );
    }
}

/// `μ_j / ω`, the chart-independent normalization.
fn normalized(vc: &VectorCoordinates<Rational>) -> Vec<Rational> {
    vc.mu.iter().map(|m| m.div(&vc.omega)).collect()
}

#[test]
fn quadrant_and_orthant_by_hand() {
    // d = 2, rays e_1, e_2, v = (1, 1): μ_1 = 1/Det[e_1, v] = 1, μ_2 = 1/Det[v, e_2] = 1,
    // ω = Det[e_1, e_2]/(1·1) = 1 (MATH.md's closed form, evaluated by hand).
    let c = Cone::from_rays(&[qv(&[1, 0]), qv(&[0, 1])]).unwrap();
    let vc = c.vector_coordinates(&qv(&[1, 1])).unwrap();
    assert_eq!(vc.mu, vec![q(1), q(1)]);
    assert_eq!(vc.omega, q(1));
    // the same cone with the first ray given as (2, 0): its coefficient halves
    let c2 = Cone::from_rays(&[qv(&[2, 0]), qv(&[0, 1])]).unwrap();
    assert_eq!(
        c2.vector_coordinates(&qv(&[1, 1])).unwrap().mu,
        vec![qr(1, 2), q(1)]
    );
    // d = 3, the orthant, v = (1, 1, 1). By hand on the dual: C − v has facets
    // −y_k ≤ 0 with slack ℓ_k(v) = 1, dual vertices p_k = −e_k; the dual facet of ray e_j
    // is the triangle (0, −e_a, −e_b) with area vector e_j/2, so μ_j = (e_j/2)·e_j = 1/2;
    // the dual facet of the apex is the triangle (−e_1, −e_2, −e_3) and ω = 3·vol of its
    // pyramid with 0 = 3 · 1/6 = 1/2.
    let o = Cone::from_rays(&[qv(&[1, 0, 0]), qv(&[0, 1, 0]), qv(&[0, 0, 1])]).unwrap();
    let vc = o.vector_coordinates(&qv(&[1, 1, 1])).unwrap();
    assert_eq!(vc.mu, vec![qr(1, 2); 3]);
    assert_eq!(vc.omega, qr(1, 2));
    assert_eq!(vc.location, Location::Interior);
}

#[test]
fn cone_routes_agree_2d() {
    proptest!(config(256), |(rows in pointed_cone(2), a in 1i64..20, b in 1i64..20)| {
        let cone = Cone::from_generators(&rows).unwrap();
        let prim = cone.polyhedron().rays().to_vec();
        prop_assert_eq!(prim.len(), 2);
        let v = combination(&prim, &[a, b]);
        let ra = cone.vector_coordinates(&v).unwrap();
        let rb = cone.vector_coordinates_warren(&v).unwrap();
        let rc = cone.vector_coordinates_closed_form(&v).unwrap().unwrap();
        assert_identity(&cone, &v, &ra);
        prop_assert_eq!(&ra, &rb);
        prop_assert_eq!(&ra, &rc);
    });
}

#[test]
fn cone_routes_agree_3d() {
    proptest!(config(128), |(rows in pointed_cone(3), c in proptest::collection::vec(1i64..9, 12))| {
        let cone = Cone::from_generators(&rows).unwrap();
        let prim = cone.polyhedron().rays().to_vec();
        let v = combination(&prim, &c[..prim.len()]);
        let ra = cone.vector_coordinates(&v).unwrap();
        let rb = cone.vector_coordinates_warren(&v).unwrap();
        let rc = cone.vector_coordinates_closed_form(&v).unwrap().unwrap();
        assert_identity(&cone, &v, &ra);
        prop_assert_eq!(&ra, &rb);
        prop_assert_eq!(&ra, &rc);
    });
}

#[test]
fn cone_routes_agree_any_dimension() {
    for dim in [4usize, 5] {
        proptest!(config(24), |(rows in pointed_cone(dim), c in proptest::collection::vec(1i64..9, 40))| {
            let cone = Cone::from_generators(&rows).unwrap();
            let prim = cone.polyhedron().rays().to_vec();
            let v = combination(&prim, &c[..prim.len()]);
            let ra = cone.vector_coordinates(&v).unwrap();
            let rb = cone.vector_coordinates_warren(&v).unwrap();
            assert_identity(&cone, &v, &ra);
            prop_assert_eq!(&ra, &rb);
            // redundant input rays get 0
            for k in cone.redundant() {
                prop_assert_eq!(&ra.mu[k], &q(0));
            }
            prop_assert!(cone.vector_coordinates_closed_form(&v).unwrap().is_none());
        });
    }
}

#[test]
fn cone_boundary_face() {
    // the orthant: v = (1, 1, 0) is inside the facet cone(e_1, e_2), whose chart is (y_0, y_1):
    // there the quadrant construction gives μ = (1, 1), ω = 1 (see the hand case above);
    // v = (0, 0, 3) is on the ray e_3: ω = 1, μ_3 = 3 (the documented convention)
    let o = Cone::from_rays(&[qv(&[1, 0, 0]), qv(&[0, 1, 0]), qv(&[0, 0, 1])]).unwrap();
    let vc = o.vector_coordinates(&qv(&[1, 1, 0])).unwrap();
    assert_eq!(vc.location, Location::Boundary);
    assert_eq!((vc.mu.clone(), vc.omega.clone()), (qv(&[1, 1, 0]), q(1)));
    assert_eq!(vc.face, vec![0, 1]);
    let vc = o.vector_coordinates(&qv(&[0, 0, 3])).unwrap();
    assert_eq!((vc.mu.clone(), vc.omega.clone()), (qv(&[0, 0, 3]), q(1)));
    // random cones: a point in the relative interior of a facet and on a ray
    for dim in [3usize, 4] {
        proptest!(config(48), |(rows in pointed_cone(dim), c in proptest::collection::vec(1i64..9, 40), t in 1i64..7)| {
            let cone = Cone::from_generators(&rows).unwrap();
            let p = cone.polyhedron();
            let f = 0;
            let face_rays: Vec<Vec<Rational>> = p.facet_rays()[f].iter().map(|&r| p.rays()[r].clone()).collect();
            let v = combination(&face_rays, &c[..face_rays.len()]);
            let ra = cone.vector_coordinates(&v).unwrap();
            let rb = cone.vector_coordinates_warren(&v).unwrap();
            prop_assert_eq!(ra.location, Location::Boundary);
            assert_identity(&cone, &v, &ra);
            prop_assert_eq!(ra.face.len(), face_rays.len());
            prop_assert_eq!(normalized(&ra), normalized(&rb));
            prop_assert!(cone.vector_coordinates_closed_form(&v).unwrap().is_none());
            let r0 = p.rays()[0].iter().map(|x| x.mul(&q(t))).collect::<Vec<_>>();
            let on_ray = cone.vector_coordinates(&r0).unwrap();
            assert_identity(&cone, &r0, &on_ray);
            prop_assert_eq!(on_ray.face.len(), 1);
            prop_assert_eq!(normalized(&on_ray), normalized(&cone.vector_coordinates_warren(&r0).unwrap()));
        });
    }
}

#[test]
fn ratios_are_linear_invariants() {
    // μ_j/ω is invariant under an invertible linear map applied to the rays and v together
    // (the vector coordinates are Wachspress coordinates of a cross-section); the map
    // A = [[2,1,0],[0,1,1],[1,0,3]] (det 7) on a 4-ray cone.
    let rays = [
        qv(&[1, 0, 1]),
        qv(&[0, 1, 1]),
        qv(&[-1, 0, 1]),
        qv(&[0, -2, 2]),
    ];
    let v = qv(&[1, 1, 5]);
    let a = [[2i64, 1, 0], [0, 1, 1], [1, 0, 3]];
    let map = |u: &[Rational]| -> Vec<Rational> {
        a.iter()
            .map(|row| {
                row.iter()
                    .zip(u)
                    .fold(q(0), |s, (&x, y)| s.add(&q(x).mul(y)))
            })
            .collect()
    };
    let c1 = Cone::from_rays(&rays).unwrap();
    let c2 = Cone::from_rays(&rays.iter().map(|r| map(r)).collect::<Vec<_>>()).unwrap();
    let n1 = normalized(&c1.vector_coordinates(&v).unwrap());
    let n2 = normalized(&c2.vector_coordinates(&map(&v)).unwrap());
    assert_eq!(n1, n2);
}

#[test]
fn inequality_input() {
    // the orthant as −y_k ≤ 0: the same coordinates as from its rays
    let rows: Vec<Inequality<Rational>> = (0..3)
        .map(|k| {
            let mut a = qv(&[0, 0, 0]);
            a[k] = q(-1);
            Inequality { a, b: q(0) }
        })
        .collect();
    let c = Cone::from_inequalities(&rows).unwrap();
    let vc = c.vector_coordinates(&qv(&[1, 2, 3])).unwrap();
    assert_identity(&c, &qv(&[1, 2, 3]), &vc);
    // a row not through 0
    let mut bad = rows.clone();
    bad[1].b = q(1);
    assert!(matches!(
        Cone::from_inequalities(&bad),
        Err(ConeError::NotThroughOrigin { row: 1, .. })
    ));
}

#[test]
fn bad_cones_and_vectors() {
    // not pointed: e_1, −e_1, e_2 span a half-plane containing a line
    assert!(matches!(
        Cone::from_rays(&[qv(&[1, 0]), qv(&[-1, 0]), qv(&[0, 1])]),
        Err(ConeError::NotPointed { lineality_dim: 1 })
    ));
    // not full-dimensional
    assert!(matches!(
        Cone::from_rays(&[qv(&[1, 0, 0]), qv(&[0, 1, 0])]),
        Err(ConeError::NotFullDimensional {
            dim: 3,
            span_dim: 2
        })
    ));
    // a point row other than 0
    let rows = vec![Generator::Point(qv(&[1, 1])), Generator::Ray(qv(&[1, 0]))];
    assert!(matches!(
        Cone::from_generators(&rows),
        Err(ConeError::PointRow { row: 0 })
    ));
    // the apex given explicitly is accepted
    let rows = vec![
        Generator::Point(qv(&[0, 0])),
        Generator::Ray(qv(&[1, 0])),
        Generator::Ray(qv(&[0, 1])),
    ];
    let c = Cone::from_generators(&rows).unwrap();
    assert_eq!(c.rays().len(), 2);
    assert!(matches!(
        c.vector_coordinates(&qv(&[0, 0])),
        Err(ConeError::ZeroVector)
    ));
    assert!(matches!(
        c.vector_coordinates(&qv(&[-1, 1])),
        Err(ConeError::Outside { .. })
    ));
    assert!(matches!(
        c.vector_coordinates(&qv(&[1, 1, 1])),
        Err(ConeError::WrongDimension {
            expected: 2,
            got: 3
        })
    ));
    // duplicate (positively parallel) rays
    assert!(matches!(
        Cone::from_rays(&[qv(&[1, 0]), qv(&[2, 0]), qv(&[0, 1])]),
        Err(ConeError::Polytope(_))
    ));
}
