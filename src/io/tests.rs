//! Unit tests that need crate-private access: the writers on a hand-built `Polytope`
//! (construction lives in another module; the fields are filled in by hand here).

use super::*;
use crate::polytope::{Polytope, RowRole};
use crate::scalar::Scalar;

fn z(n: i64) -> Rational {
    Rational::from_i64(n)
}

/// The unit square `[0,1]^2` from the input rows (0,0), (1,0), (1,1), (0,1), (1/2,1/2).
///
/// Facets, as primitive integer `(b, a)` in lexicographic order (the V→H convention of
/// `Polytope`): (0; −1, 0) i.e. −x ≤ 0, (0; 0, −1) i.e. −y ≤ 0, (1; 0, 1) i.e. y ≤ 1,
/// (1; 1, 0) i.e. x ≤ 1. Vertex (0,0) lies on f0, f1; (1,0) on f1, f3; (1,1) on f2, f3;
/// (0,1) on f0, f2. Edges join consecutive corners. Row 4, the centre, is redundant.
fn square() -> Polytope<Rational> {
    let v = |x: i64, y: i64| vec![z(x), z(y)];
    let f = |b: i64, a0: i64, a1: i64| Inequality {
        a: vec![z(a0), z(a1)],
        b: z(b),
    };
    Polytope {
        dim: 2,
        vertices: vec![v(0, 0), v(1, 0), v(1, 1), v(0, 1)],
        rays: vec![],
        facets: vec![f(0, -1, 0), f(0, 0, -1), f(1, 0, 1), f(1, 1, 0)],
        facet_vertices: vec![vec![0, 3], vec![0, 1], vec![2, 3], vec![1, 2]],
        facet_rays: vec![vec![]; 4],
        vertex_facets: vec![vec![0, 1], vec![1, 3], vec![2, 3], vec![0, 2]],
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
    }
}

/// The quadrant `y ≥ 0, x ≥ 0` shifted to apex (1/2, 0): one vertex, rays (1,0), (0,1).
fn quadrant() -> Polytope<Rational> {
    Polytope {
        dim: 2,
        vertices: vec![vec![Rational::from_ratio(1, 2), z(0)]],
        rays: vec![vec![z(1), z(0)], vec![z(0), z(1)]],
        // −2x ≤ −1 (x ≥ 1/2) and −y ≤ 0.
        facets: vec![
            Inequality {
                a: vec![z(-2), z(0)],
                b: z(-1),
            },
            Inequality {
                a: vec![z(0), z(-1)],
                b: z(0),
            },
        ],
        facet_vertices: vec![vec![0], vec![0]],
        facet_rays: vec![vec![1], vec![0]],
        vertex_facets: vec![vec![0, 1]],
        ray_facets: vec![vec![1], vec![0]],
        edges: vec![],
        ray_edges: vec![(0, 0), (0, 1)],
        input_roles: vec![RowRole::Vertex(0), RowRole::Ray(0), RowRole::Ray(1)],
    }
}

#[test]
fn write_ine_of_square() {
    let text = write_ine(&square());
    // Row b −a: −x ≤ 0 is "0 1 0"; x ≤ 1 is "1 -1 0".
    assert!(
        text.contains("H-representation\nbegin\n4 3 integer\n0 1 0\n0 0 1\n1 0 -1\n1 -1 0\nend\n"),
        "{text}"
    );
    let back = read_cdd::<Rational>(&text, None).unwrap();
    assert_eq!(back.rows, Rows::Inequalities(square().facets().to_vec()));
}

#[test]
fn write_ext_of_quadrant() {
    let text = write_ext(&quadrant());
    assert!(
        text.contains("V-representation\nbegin\n3 3 rational\n1 1/2 0\n0 1 0\n0 0 1\nend\n"),
        "{text}"
    );
    let back = read_cdd::<Rational>(&text, None).unwrap();
    assert_eq!(
        back.rows,
        Rows::Generators(vec![
            Generator::Point(vec![Rational::from_ratio(1, 2), z(0)]),
            Generator::Ray(vec![z(1), z(0)]),
            Generator::Ray(vec![z(0), z(1)]),
        ])
    );
}

#[test]
fn write_json_fields_and_read_back() {
    let p = square();
    let j = write_json(&p);
    assert_eq!(j["dimension"], 2);
    assert_eq!(j["vertices"][2], serde_json::json!(["1", "1"]));
    assert_eq!(j["rays"], serde_json::json!([]));
    assert_eq!(j["inequalities"][3], serde_json::json!(["1", "1", "0"])); // x ≤ 1
    assert_eq!(j["vertex_facets"][1], serde_json::json!([1, 3]));
    assert_eq!(j["edges"][1], serde_json::json!([0, 3]));
    assert_eq!(j["ray_edges"], serde_json::json!([]));
    assert_eq!(j["f_vector"], serde_json::json!(p.f_vector()));
    assert_eq!(j["redundant"], serde_json::json!([4]));
    // Read back: the generators (vertices win over inequalities).
    let back = read_json::<Rational>(&serde_json::to_string_pretty(&j).unwrap()).unwrap();
    let expected: Vec<_> = p.vertices().iter().cloned().map(Generator::Point).collect();
    assert_eq!(back.rows, Rows::Generators(expected));

    let q = quadrant();
    let j = write_json(&q);
    assert_eq!(j["vertices"], serde_json::json!([["1/2", "0"]]));
    assert_eq!(j["inequalities"][0], serde_json::json!(["-1", "-2", "0"]));
    assert_eq!(j["ray_edges"], serde_json::json!([[0, 0], [0, 1]]));
    let back = read_json::<Rational>(&j.to_string()).unwrap();
    assert_eq!(
        back.rows,
        Rows::Generators(vec![
            Generator::Point(vec![Rational::from_ratio(1, 2), z(0)]),
            Generator::Ray(vec![z(1), z(0)]),
            Generator::Ray(vec![z(0), z(1)]),
        ])
    );
    // Only the inequalities: read as the H-representation.
    let h = serde_json::json!({"inequalities": j["inequalities"].clone()});
    let back = read_json::<Rational>(&h.to_string()).unwrap();
    assert_eq!(back.rows, Rows::Inequalities(q.facets().to_vec()));
}
