//! The writers of the command line's results (`polardual::io::report`): each document they
//! compose is valid JSON holding the exact values derived by hand here, and the text forms
//! carry the counts the module documents. (The byte-exact command output is pinned by the
//! `tests/cli*.rs` files, which run the binary.)

use polardual::cone::Cone;
use polardual::io::print::{text_vec, Print};
use polardual::io::report::{self, CaseLine, CheckLine, CoordsFormat};
use polardual::io::{InputOrder, Rows};
use polardual::{Generator, Polytope, Rational, Scalar};
use serde_json::Value;

fn q(a: i64, b: i64) -> Rational {
    Rational::from_ratio(a, b)
}

fn square_rows() -> Vec<Generator<Rational>> {
    [[-1, -1], [1, -1], [1, 1], [-1, 1]]
        .iter()
        .map(|v| Generator::Point(v.iter().map(|&c| q(c, 1)).collect()))
        .collect()
}

fn strings(v: &Value) -> Vec<String> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap().to_string())
        .collect()
}

#[test]
fn numbers_print_exactly_and_shortest() {
    // exact: lowest terms, "p" when q = 1; f64: Rust's shortest round-trip text, exponent
    // form below 1e-5
    assert_eq!(q(6, -4).text(), "-3/2");
    assert_eq!(q(4, 2).json(), Value::String("2".into()));
    assert_eq!(0.25f64.text(), "0.25");
    assert_eq!(1e-91f64.text(), "1e-91");
    assert_eq!(text_vec(&[q(1, 2), q(0, 1)], ","), "1/2,0");
    assert_eq!(<f64 as Print>::of(&q(1, 4)), 0.25);
}

#[test]
fn coords_writers_compose_valid_json_with_the_exact_values() {
    let rows = square_rows();
    let p = Polytope::from_generators(&rows).unwrap();
    let order = InputOrder::new(&p, &Rows::Generators(rows));
    // bilinear on [-1, 1]²: at (1/2, 1/3), b = ((1−x)(1−y), (1+x)(1−y), (1+x)(1+y),
    // (1−x)(1+y))/4 = (1/12, 1/4, 1/2, 1/6) (hand derivation, as in README)
    let x = [q(1, 2), q(1, 3)];
    let c = p.wachspress().at(&x).unwrap();
    let f = CoordsFormat {
        json: true,
        gradient: false,
    };
    let mut doc = report::coords_header::<Rational>(f, 2, &order);
    for first in [true, false] {
        doc.push_str(report::coords_separator(f, first));
        doc.push_str(&report::coords_entry(
            f,
            &x,
            c.location,
            &order.report(&c),
            false,
        ));
    }
    doc.push_str(report::coords_footer(f));
    let v: Value = serde_json::from_str(&doc).unwrap();
    assert_eq!(v["dimension"], 2);
    assert_eq!(v["points"].as_array().unwrap().len(), 2);
    let pt = &v["points"][1];
    assert_eq!(pt["location"], "interior");
    assert_eq!(strings(&pt["x"]), ["1/2", "1/3"]);
    assert_eq!(strings(&pt["coordinates"]), ["1/12", "1/4", "1/2", "1/6"]);
    assert_eq!(pt.get("gradients"), None, "no gradients unless asked for");

    // cut short after one point: still valid JSON, saying so
    let mut cut = report::coords_header::<Rational>(f, 2, &order);
    cut.push_str(report::coords_separator(f, true));
    cut.push_str(&report::coords_entry(
        f,
        &x,
        c.location,
        &order.report(&c),
        false,
    ));
    cut.push_str(&report::coords_incomplete(f, 1, Some(2), "bad point"));
    let v: Value = serde_json::from_str(&cut).unwrap();
    assert_eq!(v["incomplete"]["points_written"], 1);
    assert_eq!(v["incomplete"]["line"], 2);
    assert_eq!(v["incomplete"]["error"], "bad point");

    // text: one line per point, the location then the four coordinates
    let t = CoordsFormat {
        json: false,
        gradient: false,
    };
    let line = report::coords_entry(t, &x, c.location, &order.report(&c), false);
    assert_eq!(line, "interior 1/12 1/4 1/2 1/6\n");
    let header = report::coords_header::<Rational>(t, 2, &order);
    assert!(header.lines().all(|l| l.starts_with('#')));
    assert!(report::coords_incomplete(t, 1, Some(2), "bad point").starts_with("# incomplete:"));
}

#[test]
fn dual_json_of_the_square() {
    // d[[-1, 1]²] is the diamond |y_1| + |y_2| ≤ 1, of area 2 (diagonals 2 and 2); its four
    // pyramids from 0 are equal, area 1/2 each, so w_i = d · vol = 2 · 1/2 = 1
    let p = Polytope::from_generators(&square_rows()).unwrap();
    let x = [q(0, 1), q(0, 1)];
    let pd = polardual::dual::polar_dual(&p, &x).unwrap();
    let v: Value = serde_json::from_str(&report::dual_json(&p, &x, &pd)).unwrap();
    assert_eq!(v["volume"], "2");
    assert_eq!(strings(&v["pyramid_weights"]), ["1", "1", "1", "1"]);
    assert_eq!(v["origin_is_dual_vertex"], false);
    // the .ext form lists the 4 dual vertices (one per facet of the square)
    let ext = report::dual_ext(&pd);
    assert!(ext.contains("\n4 3 integer\n"), "{ext}");
}

#[test]
fn cone_writers_of_the_orthant() {
    // the orthant at v = (1, 1, 1): μ_j = ω = 1/2 (hand derivation in tests/cone.rs)
    let e = |k: usize| (0..3).map(|i| q(i64::from(i == k), 1)).collect::<Vec<_>>();
    let cone = Cone::from_rays(&[e(0), e(1), e(2)]).unwrap();
    let v = [q(1, 1), q(1, 1), q(1, 1)];
    let vc = cone.vector_coordinates(&v).unwrap();
    let j: Value = serde_json::from_str(&report::cone_json(&cone, &v, &vc)).unwrap();
    assert_eq!(j["omega"], "1/2");
    assert_eq!(strings(&j["mu"]), ["1/2", "1/2", "1/2"]);
    assert_eq!(j["location"], "interior");
    let t = report::cone_text(polardual::io::Kind::V, &cone, &vc);
    assert!(t.ends_with("omega 1/2\nmu 1/2 1/2 1/2\n"), "{t}");
}

#[test]
fn verify_writers_count_and_list_failures() {
    let checks = [
        CheckLine {
            identity: "a",
            holds: true,
            detail: None,
        },
        CheckLine {
            identity: "b",
            holds: false,
            detail: Some("why"),
        },
    ];
    let case = |name, checks: &[CheckLine<'static>]| CaseLine {
        name,
        dimension: 2,
        vertices: 3,
        rays: 0,
        facets: 3,
        f_vector: &[3, 3],
        checks: checks.to_vec(),
    };
    let cases = [case("tri", &checks), case("ok", &checks[..1])];
    // 3 checks in all, 1 failed, in 1 case
    assert_eq!(report::verify_totals(&cases), (3, 1));
    let table = report::verify_table(&cases);
    assert!(table.contains("\n    FAIL b: why\n"), "{table}");
    assert!(table.ends_with("summary: 2 cases, 3 checks, 1 failed (1 cases failing)\n"));
    let v: Value = serde_json::from_str(&report::verify_json(&cases)).unwrap();
    assert_eq!(v["summary"]["checks"], 3);
    assert_eq!(v["summary"]["failed"], 1);
    assert_eq!(v["cases"][0]["checks"][1]["detail"], "why");
    assert_eq!(v["cases"][1]["checks"][0].get("detail"), None);
}
