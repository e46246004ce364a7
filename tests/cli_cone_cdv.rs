//! End-to-end tests of `polardual cone` and `polardual cdv` (DESIGN.md, "Command line"):
//! the JSON fields, exact values with stated provenance, certificates, and exit status 2
//! with one `error:` line on bad input.
#![allow(clippy::needless_range_loop)]

mod common;
use common::{assert_one_line_error, json_ok, run, stdout, temp_dir, write_temp};
use serde_json::Value;

const ORTHANT_EXT: &str = "V-representation\nbegin\n3 4 integer\n0 1 0 0\n0 0 1 0\n0 0 0 1\nend\n";

fn strings(v: &Value) -> Vec<String> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_str().expect("exact numbers are strings").to_string())
        .collect()
}

#[test]
fn cone_orthant_exact_values() {
    // hand derivation (tests/cone.rs, quadrant_and_orthant_by_hand): orthant, v = (1,1,1):
    // μ = (1/2, 1/2, 1/2), ω = 1/2
    let f = write_temp("orthant.ext", ORTHANT_EXT);
    let j = json_ok(&run(&["cone", &f, "--vector", "1,1,1", "--json"]));
    assert_eq!(strings(&j["mu"]), ["1/2", "1/2", "1/2"]);
    assert_eq!(j["omega"], "1/2");
    assert_eq!(strings(&j["vector"]), ["1", "1", "1"]);
    assert_eq!(j["rays"].as_array().unwrap().len(), 3);
    assert_eq!(j["location"], "interior");
    // the text form
    let o = run(&["cone", &f, "--vector", "1 1 1"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(
        stdout(&o).contains("omega 1/2\nmu 1/2 1/2 1/2\n"),
        "{}",
        stdout(&o)
    );
    // on the facet y_2 = 0: the quadrant construction, μ = (1, 1, 0), ω = 1
    let j = json_ok(&run(&["cone", &f, "--vector", "1,1,0", "--json"]));
    assert_eq!(
        (strings(&j["mu"]), j["omega"].clone()),
        (
            vec!["1".to_string(), "1".into(), "0".into()],
            Value::from("1")
        )
    );
    assert_eq!(j["location"], "boundary");
    // the same orthant by inequalities −y_k ≤ 0 (cdd rows `0 1 0 0` …)
    let h = write_temp(
        "orthant.ine",
        "H-representation\nbegin\n3 4 integer\n0 1 0 0\n0 0 1 0\n0 0 0 1\nend\n",
    );
    let j = json_ok(&run(&["cone", &h, "--vector", "1,1,1", "--json"]));
    assert_eq!(strings(&j["mu"]), ["1/2", "1/2", "1/2"]);
}

#[test]
fn cone_bad_input_exit_2() {
    let f = write_temp("orthant.ext", ORTHANT_EXT);
    for (args, needle) in [
        (vec!["--vector", "-1,1,1"], "outside the cone"),
        (vec!["--vector", "0,0,0"], "the vector is 0"),
        (vec!["--vector", "1,1"], "2 coordinates, expected 3"),
        (vec!["--vector", "1,x,1"], "--vector"),
    ] {
        let mut a = vec!["cone", f.as_str()];
        a.extend(args);
        assert_one_line_error(&run(&a), &[needle]);
    }
    let np = write_temp(
        "np.ext",
        "V-representation\nbegin\n3 3 integer\n0 1 0\n0 -1 0\n0 0 1\nend\n",
    );
    assert_one_line_error(&run(&["cone", &np, "--vector", "0,1"]), &["not pointed"]);
    let low = write_temp(
        "low.ext",
        "V-representation\nbegin\n2 4 integer\n0 1 0 0\n0 0 1 0\nend\n",
    );
    assert_one_line_error(
        &run(&["cone", &low, "--vector", "1,1,0"]),
        &["not full-dimensional"],
    );
    let pt = write_temp(
        "pt.ext",
        "V-representation\nbegin\n3 3 integer\n1 1 0\n0 1 0\n0 0 1\nend\n",
    );
    assert_one_line_error(
        &run(&["cone", &pt, "--vector", "1,1"]),
        &["pt.ext:4", "point other than the origin"],
    );
    let h = write_temp(
        "h.ine",
        "H-representation\nbegin\n2 3 integer\n1 1 0\n0 0 1\nend\n",
    );
    assert_one_line_error(
        &run(&["cone", &h, "--vector", "1,1"]),
        &["h.ine:4", "does not pass through the origin"],
    );
}

#[test]
fn cdv_cube_matrix_inertia_and_certificate() {
    // MATH.md: the cube [−1,1]³ has M = (A − I)/4 and inertia (1, 3, 4); the centre row is
    // redundant, so vertex k is input row k (k < 3) or k + 1 (k ≥ 3)
    let f = write_temp("cube.ext", common::CUBE_REDUNDANT_EXT);
    let cert = temp_dir().join("cube.cert.json");
    let cert_s = cert.display().to_string();
    let j = json_ok(&run(&["cdv", &f, "--json", "--certificate", &cert_s]));
    let n = 8;
    let edges: Vec<(usize, usize)> = j["edges"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e[0].as_u64().unwrap() as usize,
                e[1].as_u64().unwrap() as usize,
            )
        })
        .collect();
    assert_eq!(edges.len(), 12);
    let m: Vec<Vec<String>> = j["matrix"]
        .as_array()
        .unwrap()
        .iter()
        .map(strings)
        .collect();
    for i in 0..n {
        for k in 0..n {
            let want = if i == k {
                "-1/4"
            } else if edges.contains(&(i.min(k), i.max(k))) {
                "1/4"
            } else {
                "0"
            };
            assert_eq!(m[i][k], want, "M[{i}][{k}]");
        }
    }
    assert_eq!(
        j["inertia"],
        serde_json::json!({"positive": 1, "zero": 3, "negative": 4})
    );
    for k in [
        "symmetric",
        "edge_pattern",
        "mv_zero",
        "row_sums",
        "total",
        "cdv_theorem",
    ] {
        assert_eq!(j["checks"][k], true, "{k}");
    }
    assert_eq!(j["redundant"], serde_json::json!([3]));
    assert_eq!(
        j["vertex_rows"],
        serde_json::json!([0, 1, 2, 4, 5, 6, 7, 8])
    );
    // the certificate is the checker's format
    let c: Value = serde_json::from_str(&std::fs::read_to_string(&cert).unwrap()).unwrap();
    assert_eq!(c["format"], "polardual-cdv-certificate-1");
    assert_eq!(c["n"], 8);
    assert_eq!(c["inertia"], j["inertia"]);
    assert_eq!(c["permutation"].as_array().unwrap().len(), 8);
}

#[test]
fn cdv_square_text() {
    // the square [−1,1]² by inequalities: M_{i,i±1} = 1/2, M_ii = 0 (tests/cdv.rs,
    // square_by_hand); inertia (1, 2, 1)
    let f = write_temp(
        "sq.ine",
        "H-representation\nbegin\n4 3 integer\n1 1 0\n1 -1 0\n1 0 1\n1 0 -1\nend\n",
    );
    let o = run(&["cdv", &f]);
    assert_eq!(o.status.code(), Some(0));
    let s = stdout(&o);
    assert_eq!(s.lines().filter(|l| l.starts_with("M ")).count(), 4, "{s}");
    assert!(
        s.lines()
            .filter(|l| l.starts_with("M "))
            .all(|l| l.ends_with(" 1/2")),
        "{s}"
    );
    assert!(s.contains("inertia positive 1 zero 2 negative 1"), "{s}");
    // --no-inertia: the same checks, no inertia, cdv_theorem null
    let j = json_ok(&run(&["cdv", &f, "--json", "--no-inertia"]));
    assert_eq!(j["inertia"], Value::Null);
    assert_eq!(j["checks"]["cdv_theorem"], Value::Null);
    assert_eq!(j["checks"]["mv_zero"], true);
}

#[test]
fn cdv_bad_input_exit_2() {
    let sq01 = write_temp(
        "sq01.ext",
        "V-representation\nbegin\n4 3 integer\n1 0 0\n1 1 0\n1 1 1\n1 0 1\nend\n",
    );
    assert_one_line_error(&run(&["cdv", &sq01]), &["origin is vertex 0"]);
    let edge = write_temp(
        "edge.ext",
        "V-representation\nbegin\n4 3 integer\n1 -1 0\n1 1 0\n1 1 1\n1 -1 1\nend\n",
    );
    assert_one_line_error(
        &run(&["cdv", &edge]),
        &["origin is not in the interior", "on facet"],
    );
    let out = write_temp(
        "out.ext",
        "V-representation\nbegin\n3 3 integer\n1 1 1\n1 2 1\n1 1 2\nend\n",
    );
    assert_one_line_error(
        &run(&["cdv", &out, "--json"]),
        &["origin is not in the interior", "outside"],
    );
    let unb = write_temp(
        "unb.ext",
        "V-representation\nbegin\n3 3 integer\n1 -1 -1\n0 1 0\n0 0 1\nend\n",
    );
    assert_one_line_error(&run(&["cdv", &unb]), &["unbounded"]);
    let low = write_temp(
        "low.ext",
        "V-representation\nbegin\n4 4 integer\n1 0 0 0\n1 1 0 0\n1 0 1 0\n1 1 1 0\nend\n",
    );
    assert_one_line_error(&run(&["cdv", &low]), &["not full-dimensional"]);
    let bad = write_temp(
        "bad.ext",
        "V-representation\nbegin\n3 3 integer\n1 0 0\n1 x 0\nend\n",
    );
    assert_one_line_error(&run(&["cdv", &bad]), &["bad.ext:5"]);
}

/// 121 rational points on the unit sphere, `(2a, 2b, 1 − a² − b²)/(1 + a² + b²)` for
/// `(a, b) = (i, j)/4`, `|i|, |j| ≤ 5`: all are vertices of their hull, 0 is interior.
fn sphere_cap_ext() -> String {
    let mut s = String::from("V-representation\nbegin\n121 4 rational\n");
    for i in -5i64..=5 {
        for j in -5i64..=5 {
            // with a = i/4, b = j/4: denominator 16 + i² + j², numerators 8i, 8j, 16 − i² − j²
            let den = 16 + i * i + j * j;
            s.push_str(&format!(
                "1 {}/{den} {}/{den} {}/{den}\n",
                8 * i,
                8 * j,
                16 - i * i - j * j
            ));
        }
    }
    s.push_str("end\n");
    s
}

#[test]
fn cdv_inertia_methods_agree() {
    // Expected: the CdV theorem (1, d, n − d − 1) = (1, 3, 117) for both certificates.
    let f = write_temp("cap121.ext", &sphere_cap_ext());
    let want = serde_json::json!({"positive": 1, "zero": 3, "negative": 117});
    for (method, used, format) in [
        ("auto", "schur", "polardual-cdv-schur-certificate-1"),
        ("schur", "schur", "polardual-cdv-schur-certificate-1"),
        ("ldl", "ldl", "polardual-cdv-certificate-1"),
    ] {
        let cert = temp_dir().join(format!("cap121.{method}.json"));
        let cert_s = cert.display().to_string();
        let j = json_ok(&run(&[
            "cdv",
            &f,
            "--json",
            "--inertia",
            method,
            "--certificate",
            &cert_s,
        ]));
        assert_eq!(j["inertia"], want, "{method}");
        assert_eq!(j["inertia_method"], used, "{method}");
        assert_eq!(j["checks"]["cdv_theorem"], true, "{method}");
        let c: Value = serde_json::from_str(&std::fs::read_to_string(&cert).unwrap()).unwrap();
        assert_eq!(c["format"], format, "{method}");
        assert_eq!(c["inertia"], want, "{method}");
        if used == "schur" {
            let (s, t) = (
                c["separator"].as_array().unwrap(),
                c["interior"].as_array().unwrap(),
            );
            assert_eq!(s.len() + t.len() + 3, 121);
            assert_eq!(c["y"].as_array().unwrap().len(), t.len());
        }
    }
    let text = stdout(&run(&["cdv", &f, "--inertia", "schur"]));
    assert!(
        text.contains("inertia positive 1 zero 3 negative 117 (certified by schur)"),
        "{text}"
    );
    // A small polytope: auto takes L D Lᵀ.
    let cube = write_temp("cube_m.ext", common::CUBE_REDUNDANT_EXT);
    let j = json_ok(&run(&["cdv", &cube, "--json"]));
    assert_eq!(j["inertia_method"], "ldl");
    let j = json_ok(&run(&["cdv", &cube, "--json", "--inertia", "schur"]));
    assert_eq!(j["inertia_method"], "schur");
    assert_eq!(
        j["inertia"],
        serde_json::json!({"positive": 1, "zero": 3, "negative": 4})
    );
}

#[test]
fn cdv_inertia_usage_errors() {
    let cube = write_temp("cube_u.ext", common::CUBE_REDUNDANT_EXT);
    assert_one_line_error(&run(&["cdv", &cube, "--inertia", "qr"]), &["qr"]);
    assert_one_line_error(
        &run(&["cdv", &cube, "--inertia", "schur", "--no-inertia"]),
        &["--no-inertia"],
    );
}
