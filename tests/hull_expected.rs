//! Exact agreement of the hull with cddlib on the files of `tests/data/hull/`.
//!
//! Provenance of every expected value: `tests/data/hull/*.expected.json`, written by
//! `benches/compare/expected.py` from the output of `scdd_gmp` (cddlib 0.94m, Debian
//! package libcdd-tools), normalized by `benches/compare/normalize.py`; lrs 7.1 agrees with
//! cdd on all these files (`bash benches/compare/hull.sh --peers-only`).

use polardual::io::read_file;
use polardual::polytope::{Polytope, PolytopeError, RowRole};
use polardual::{Rational, Scalar};
use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/hull")
        .join(name)
}

fn build(path: &Path) -> Result<Polytope<Rational>, PolytopeError> {
    let parsed = read_file::<Rational>(path).expect("test data parses");
    match parsed.kind() {
        polardual::io::Kind::V => Polytope::from_generators(&parsed.into_generators().unwrap()),
        polardual::io::Kind::H => Polytope::from_inequalities(&parsed.into_inequalities().unwrap()),
    }
}

fn facet_rows(p: &Polytope<Rational>) -> BTreeSet<Vec<Rational>> {
    p.facets()
        .iter()
        .map(|f| {
            std::iter::once(f.b.clone())
                .chain(f.a.iter().cloned())
                .collect()
        })
        .collect()
}

fn num(v: &Value) -> Rational {
    let s = v.as_str().expect("numbers are strings");
    polardual::io::parse_number(s).expect("exact number")
}

fn check_against_cdd(name: &str) {
    let p = build(&data(&format!("{name}.ext"))).unwrap();
    let text = std::fs::read_to_string(data(&format!("{name}.expected.json"))).unwrap();
    let e: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(e["dimension"].as_u64().unwrap() as usize, p.dim(), "{name}");
    let facets: BTreeSet<Vec<Rational>> = e["facets"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_array().unwrap().iter().map(num).collect())
        .collect();
    assert_eq!(facet_rows(&p), facets, "{name}: facets");
    // vertices as input rows
    let vertex_row: Vec<usize> = {
        let mut v = vec![usize::MAX; p.vertices().len()];
        for (row, role) in p.input_roles().iter().enumerate() {
            if let RowRole::Vertex(i) = role {
                v[*i] = row;
            }
        }
        v
    };
    let expect_vertices: Vec<usize> = e["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap() as usize)
        .collect();
    let mut got = vertex_row.clone();
    got.sort();
    assert_eq!(got, expect_vertices, "{name}: vertices");
    // incidences: (facet row, input rows on it), as a set
    let expect_inc: BTreeSet<(Vec<Rational>, Vec<usize>)> = e["facets"]
        .as_array()
        .unwrap()
        .iter()
        .zip(e["facet_vertices"].as_array().unwrap())
        .map(|(f, vs)| {
            (
                f.as_array().unwrap().iter().map(num).collect(),
                vs.as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_u64().unwrap() as usize)
                    .collect(),
            )
        })
        .collect();
    let got_inc: BTreeSet<(Vec<Rational>, Vec<usize>)> = p
        .facets()
        .iter()
        .zip(p.facet_vertices())
        .map(|(f, vs)| {
            let mut rows: Vec<usize> = vs.iter().map(|&i| vertex_row[i]).collect();
            rows.sort();
            (
                std::iter::once(f.b.clone())
                    .chain(f.a.iter().cloned())
                    .collect(),
                rows,
            )
        })
        .collect();
    assert_eq!(got_inc, expect_inc, "{name}: incidences");
    let fv: Vec<usize> = e["f_vector"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap() as usize)
        .collect();
    assert_eq!(p.f_vector(), fv, "{name}: f-vector");
}

macro_rules! cdd_cases {
    ($($name:ident),* $(,)?) => {$(
        #[test]
        fn $name() {
            check_against_cdd(stringify!($name));
        }
    )*};
}

cdd_cases!(
    cube6,
    cross6,
    cyclic_12_4,
    cyclic_30_6,
    cell24,
    sphere4_100,
    cube3_redundant,
    pyramid_square,
    prism_pentagon,
    coplanar4,
);

#[test]
fn lower_dimensional_square_is_an_error_with_its_affine_dimension() {
    // cdd reports dimension 2 with one equality (expected.json: "dimension": 2)
    assert_eq!(
        build(&data("lowdim_square3.ext")).unwrap_err(),
        PolytopeError::NotFullDimensional {
            dim: 3,
            affine_dim: 2
        }
    );
}

#[test]
fn h_and_v_forms_agree() {
    // the generator wrote both forms of the same polyhedron
    for name in ["cube6", "unbounded3"] {
        let v = build(&data(&format!("{name}.ext"))).unwrap();
        let h = build(&data(&format!("{name}.ine"))).unwrap();
        assert_eq!(facet_rows(&v), facet_rows(&h), "{name}");
        let set = |p: &Polytope<Rational>| p.vertices().iter().cloned().collect::<BTreeSet<_>>();
        assert_eq!(set(&v), set(&h), "{name}");
        let rays = |p: &Polytope<Rational>| p.rays().iter().cloned().collect::<BTreeSet<_>>();
        assert_eq!(rays(&v), rays(&h), "{name}");
        assert_eq!(v.f_vector(), h.f_vector(), "{name}");
    }
}

#[test]
fn redundant_inequalities() {
    // [0,2]^3 cut by x+y+z ≤ 5 (file comment): 7 facets, 10 vertices; of the 13 rows, 7 are
    // facets (first occurrences), the repeat, the multiples and the redundant rows are not
    let p = build(&data("polytope3_redundant.ine")).unwrap();
    assert_eq!(p.facets().len(), 7);
    assert_eq!(p.vertices().len(), 10);
    let facet_rows: Vec<usize> = p
        .input_roles()
        .iter()
        .enumerate()
        .filter(|(_, r)| matches!(r, RowRole::Facet(_)))
        .map(|(i, _)| i)
        .collect();
    assert_eq!(facet_rows, vec![0, 1, 2, 3, 4, 5, 6]);
    // a rebuilt V-form gives the same facets
    let q = Polytope::from_vertices(p.vertices()).unwrap();
    assert_eq!(facet_rows(&q), facet_rows(&p));
    // and x+y+z ≤ 5 is one of them
    assert!(p
        .facets()
        .iter()
        .any(|f| f.b == Rational::from_i64(5) && f.a.iter().all(|x| *x == Rational::from_i64(1))));
}
