//! `cdv --json --matrix dense|sparse|auto`: the sparse `"entries"` form of the Colin de
//! Verdière matrix (DESIGN.md, "cdv: above a size, `matrix` may be replaced by the sparse
//! entries"), its equality with the dense form, the automatic threshold, and the
//! certificate path, which the flag leaves alone.

mod common;
use common::{assert_one_line_error, json_ok, run, temp_dir, write_temp};
use serde_json::Value;
use std::collections::BTreeMap;

/// `cdv --matrix auto` is dense up to this many vertices (`cli::cdv::DENSE_MATRIX_MAX_VERTICES`,
/// as documented in `--help` and README).
const THRESHOLD: usize = 1000;

const SQUARE_EXT: &str =
    "V-representation\nbegin\n4 3 integer\n1 -1 -1\n1 1 -1\n1 1 1\n1 -1 1\nend\n";

/// The dense matrix as strings.
fn dense(j: &Value) -> Vec<Vec<String>> {
    j["matrix"]
        .as_array()
        .expect("a dense \"matrix\"")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("a row")
                .iter()
                .map(|x| x.as_str().expect("exact numbers are strings").to_string())
                .collect()
        })
        .collect()
}

/// The sparse entries, keyed by `(i, j)`; each key must appear once.
fn entries(j: &Value) -> BTreeMap<(usize, usize), String> {
    let mut m = BTreeMap::new();
    let mut last = None;
    for e in j["entries"].as_array().expect("sparse \"entries\"") {
        let e = e.as_array().expect("an entry is [i, j, value]");
        assert_eq!(e.len(), 3);
        let key = (
            e[0].as_u64().unwrap() as usize,
            e[1].as_u64().unwrap() as usize,
        );
        // documented order: rows in order, j ascending
        assert!(last < Some(key), "entries out of order at {key:?}");
        last = Some(key);
        let v = e[2]
            .as_str()
            .expect("exact numbers are strings")
            .to_string();
        assert_ne!(v, "0", "a zero entry is listed at {key:?}");
        assert!(m.insert(key, v).is_none());
    }
    m
}

/// The dense matrix rebuilt from the sparse entries.
fn rebuild(n: usize, e: &BTreeMap<(usize, usize), String>) -> Vec<Vec<String>> {
    let mut m = vec![vec!["0".to_string(); n]; n];
    for (&(i, j), v) in e {
        assert!(i < n && j < n, "entry ({i}, {j}) outside {n} x {n}");
        m[i][j] = v.clone();
    }
    m
}

/// Every field but the matrix and its format name.
fn rest(j: &Value) -> Value {
    let mut j = j.clone();
    let o = j.as_object_mut().unwrap();
    o.remove("matrix");
    o.remove("entries");
    o.remove("matrix_format");
    j
}

#[test]
fn square_sparse_by_hand() {
    // MATH.md, d = 2 closed form for the square (±1, ±1) counter-clockwise around 0:
    // M_{i,i+1} = 1/Det[v_i, v_{i+1}] = 1/2 (Det[(−1,−1),(1,−1)] = 1 + 1 = 2, and every
    // edge alike by symmetry), M_ii = −Det[v_{i−1}, v_{i+1}]/(…) = 0 since v_{i−1} = −v_{i+1};
    // so the non-zero entries are exactly the 4 edges, both ways, each 1/2
    let f = write_temp("square.ext", SQUARE_EXT);
    let j = json_ok(&run(&["cdv", &f, "--json", "--matrix", "sparse"]));
    assert_eq!(j["matrix_format"], "sparse");
    assert!(j.get("matrix").is_none());
    let want: BTreeMap<(usize, usize), String> = [
        (0, 1),
        (0, 3),
        (1, 0),
        (1, 2),
        (2, 1),
        (2, 3),
        (3, 0),
        (3, 2),
    ]
    .into_iter()
    .map(|k| (k, "1/2".to_string()))
    .collect();
    assert_eq!(entries(&j), want);
    // the same square, small: auto is dense
    let d = json_ok(&run(&["cdv", &f, "--json"]));
    assert_eq!(d["matrix_format"], "dense");
    assert!(d.get("entries").is_none());
    assert_eq!(dense(&d), rebuild(4, &want));
    assert_eq!(rest(&d), rest(&j));
}

#[test]
fn corpus_sparse_equals_dense_entry_by_entry() {
    // `verify --emit` writes the built-in corpus, with each polytope centred for cdv
    let dir = temp_dir().join("corpus");
    let o = run(&["verify", "--emit", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0));
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.display().to_string();
        if !name.ends_with(".cdv.ext") {
            continue;
        }
        let d = json_ok(&run(&["cdv", &name, "--json", "--matrix", "dense"]));
        let s = json_ok(&run(&["cdv", &name, "--json", "--matrix", "sparse"]));
        let n = d["vertices"].as_array().unwrap().len();
        let m = dense(&d);
        assert_eq!(m.len(), n, "{name}");
        assert!(m.iter().all(|r| r.len() == n), "{name}");
        assert_eq!(rebuild(n, &entries(&s)), m, "{name}");
        assert_eq!(rest(&d), rest(&s), "{name}");
        seen += 1;
    }
    assert!(seen >= 10, "only {seen} corpus polytopes");
}

/// A convex polygon of `n ≥ 8` vertices `(t, t² − c)`, `t = k − ⌊n/2⌋` for `k < n`
/// (strictly convex, so every point is a vertex). The origin is interior: it lies above the
/// point `(0, −c)` and below the chord between the two ends, whose heights `t² − c` are
/// positive for `c = ⌊n/2⌋²/4`.
fn parabola(n: usize) -> String {
    let h = (n / 2) as i64;
    let c = h * h / 4;
    let mut s = format!("V-representation\nbegin\n{n} 3 integer\n");
    for k in 0..n as i64 {
        let t = k - h;
        s.push_str(&format!("1 {t} {}\n", t * t - c));
    }
    s.push_str("end\n");
    s
}

#[test]
fn auto_threshold() {
    // n = THRESHOLD: dense; n = THRESHOLD + 1: sparse
    for (n, form) in [(THRESHOLD, "dense"), (THRESHOLD + 1, "sparse")] {
        let f = write_temp("parabola.ext", &parabola(n));
        let j = json_ok(&run(&["cdv", &f, "--json", "--no-inertia"]));
        assert_eq!(j["vertices"].as_array().unwrap().len(), n);
        assert_eq!(j["matrix_format"], form, "n = {n}");
        assert_eq!(j["checks"]["symmetric"], true);
        // a polygon has n edges; off the diagonal exactly the edges are non-zero
        // (MATH.md: M_ij > 0 on edges, 0 off E), both ways
        let e = match form {
            "dense" => {
                let m = dense(&j);
                assert_eq!(m.len(), n);
                let mut e = BTreeMap::new();
                for (i, r) in m.iter().enumerate() {
                    assert_eq!(r.len(), n);
                    for (k, v) in r.iter().enumerate() {
                        if v != "0" {
                            e.insert((i, k), v.clone());
                        }
                    }
                }
                e
            }
            _ => entries(&j),
        };
        assert_eq!(e.keys().filter(|(i, k)| i != k).count(), 2 * n);
    }
}

#[test]
fn certificate_is_unchanged_by_the_matrix_form() {
    let f = write_temp("cube.ext", common::CUBE_REDUNDANT_EXT);
    let dir = temp_dir();
    let mut certs = Vec::new();
    for form in ["dense", "sparse"] {
        let c = dir.join(format!("{form}.cert.json"));
        let j = json_ok(&run(&[
            "cdv",
            &f,
            "--json",
            "--matrix",
            form,
            "--certificate",
            c.to_str().unwrap(),
        ]));
        assert_eq!(j["matrix_format"], form);
        certs.push(std::fs::read(&c).unwrap());
    }
    assert_eq!(certs[0], certs[1]);
    // and it is still the checker's format (proofs/checker/README.md)
    let c: Value = serde_json::from_slice(&certs[0]).unwrap();
    assert!(c["format"].is_string() && c["matrix"].is_array());
}

#[test]
fn bad_matrix_value_exit_2() {
    let f = write_temp("square.ext", SQUARE_EXT);
    assert_one_line_error(
        &run(&["cdv", &f, "--json", "--matrix", "diagonal"]),
        &["--matrix", "diagonal"],
    );
}
