//! End-to-end tests of `polardual coords` (DESIGN.md, "Command line"): the binary is run on
//! temporary files and its stdout, stderr and exit status are checked. Exact values are
//! compared with `==` as rationals; only the `--f64` output is compared with a tolerance.

use polardual::io::parse_number;
use polardual::{Rational, Scalar};
use serde_json::Value;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};

mod common;
use common::CUBE_REDUNDANT_EXT;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polardual"))
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

static SEQ: AtomicUsize = AtomicUsize::new(0);

/// A fresh unique temp directory.
fn temp_dir() -> PathBuf {
    let n = SEQ.fetch_add(1, Ordering::SeqCst);
    let dir = std::env::temp_dir().join(format!("polardual-cli-coords-{}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Writes `text` to a fresh file named `name`; returns its path as a string.
fn write_temp(name: &str, text: &str) -> String {
    let p = temp_dir().join(name);
    std::fs::write(&p, text).expect("write temp file");
    p.display().to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts exit status 0 and parses stdout as JSON.
fn json_ok(o: &Output) -> Value {
    assert_eq!(o.status.code(), Some(0), "stderr: {}", stderr(o));
    serde_json::from_slice(&o.stdout).expect("stdout is JSON")
}

/// Asserts exit status 2, empty stdout, and exactly one stderr line `error: …` containing
/// every needle.
fn assert_one_line_error(o: &Output, needles: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(2), "stderr: {e}");
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 1, "expected one line on stderr, got: {e:?}");
    assert!(lines[0].starts_with("error: "), "{e:?}");
    for n in needles {
        assert!(lines[0].contains(n), "{e:?} should mention {n:?}");
    }
}

fn q(s: &Value) -> Rational {
    parse_number(s.as_str().expect("an exact number is a JSON string")).expect("p/q")
}

fn qs(v: &Value) -> Vec<Rational> {
    v.as_array().expect("an array").iter().map(q).collect()
}

fn strs(v: &Value) -> Vec<&str> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|s| s.as_str().expect("a string"))
        .collect()
}

fn r(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

/// The pentagon of CGAL's `Wachspress_coordinates_2` documentation (via MATH.md).
const PENTAGON_EXT: &str = "* CGAL pentagon
V-representation
begin
5 3 rational
1 0 0
1 1 0
1 5/4 3/4
1 1/2 3/2
1 -1/4 3/4
end
";

/// The unit square [0,1]^2.
const SQUARE_EXT: &str = "V-representation
begin
4 3 integer
1 0 0
1 1 0
1 1 1
1 0 1
end
";

#[test]
fn cgal_pentagon_at_one_half() {
    let f = write_temp("pentagon.ext", PENTAGON_EXT);
    let doc = json_ok(&run(&["coords", &f, "--at", "1/2,1/2", "--json"]));
    assert_eq!(doc["dimension"], 2);
    assert_eq!(doc["redundant"], serde_json::json!([]));
    assert_eq!(doc["vertices"].as_array().map(Vec::len), Some(5));
    assert_eq!(strs(&doc["vertices"][4]), ["-1/4", "3/4"]);
    let pts = doc["points"].as_array().expect("points");
    assert_eq!(pts.len(), 1);
    let p = &pts[0];
    assert_eq!(strs(&p["x"]), ["1/2", "1/2"]);
    assert_eq!(p["location"], "interior");
    // CGAL documentation example (via MATH.md): 1/4, 1/4, 1/6, 1/6, 1/6
    assert_eq!(strs(&p["coordinates"]), ["1/4", "1/4", "1/6", "1/6", "1/6"]);
    // weights are proportional to the coordinates
    let w = qs(&p["weights"]);
    let total = w.iter().fold(Rational::zero(), |s, x| s.add(x));
    let b: Vec<Rational> = w.iter().map(|x| x.div(&total)).collect();
    assert_eq!(b, qs(&p["coordinates"]));
    assert!(p.get("gradients").is_none(), "no gradients unless asked");
    assert!(
        p.get("ray_weights").is_none(),
        "no ray weights for a polytope"
    );

    // the same with spaces in --at, as text
    let o = run(&["coords", &f, "--at", "1/2 1/2"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    let lines: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(lines, ["interior 1/4 1/4 1/6 1/6 1/6"]);
}

#[test]
fn a_redundant_input_row_gets_zero_and_is_listed() {
    let f = write_temp("cube.ext", CUBE_REDUNDANT_EXT);
    let doc = json_ok(&run(&["coords", &f, "--at", "1/2,0,0", "--json"]));
    assert_eq!(doc["redundant"], serde_json::json!([3]));
    assert_eq!(doc["vertices"].as_array().map(Vec::len), Some(9));
    assert_eq!(strs(&doc["vertices"][3]), ["0", "0", "0"]);
    let p = &doc["points"][0];
    let b = qs(&p["coordinates"]);
    assert_eq!(b.len(), 9);
    assert_eq!(p["coordinates"][3], "0");
    assert_eq!(p["weights"][3], "0");
    // the cube's Wachspress coordinates are trilinear (MATH.md): at (1/2,0,0) the four
    // vertices with x = -1 get (1/4)(1/2)(1/2) = 1/16, those with x = 1 get 3/16
    let expect = [1, 1, 1, 0, 1, 3, 3, 3, 3].map(|k| r(k, 16));
    assert_eq!(b, expect);
    // linear precision over the input rows: Σ b_i v_i = x
    let verts: Vec<Vec<Rational>> = doc["vertices"]
        .as_array()
        .expect("vertices")
        .iter()
        .map(qs)
        .collect();
    for k in 0..3 {
        let s = b
            .iter()
            .zip(&verts)
            .fold(Rational::zero(), |s, (bi, v)| s.add(&bi.mul(&v[k])));
        assert_eq!(s, [r(1, 2), r(0, 1), r(0, 1)][k].clone());
    }
}

#[test]
fn gradients_have_one_vector_per_vertex_and_are_exact() {
    let f = write_temp("pentagon.ext", PENTAGON_EXT);
    let doc = json_ok(&run(&[
        "coords",
        &f,
        "--at",
        "1/3,2/5",
        "--json",
        "--gradient",
    ]));
    let p = &doc["points"][0];
    let g: Vec<Vec<Rational>> = p["gradients"]
        .as_array()
        .expect("gradients")
        .iter()
        .map(qs)
        .collect();
    assert_eq!(g.len(), 5);
    assert!(g.iter().all(|v| v.len() == 2));
    let verts: Vec<Vec<Rational>> = doc["vertices"]
        .as_array()
        .expect("vertices")
        .iter()
        .map(qs)
        .collect();
    // Σ ∇b_i = 0 (partition of unity) and Σ v_i ⊗ ∇b_i = I (linear precision), exactly
    for k in 0..2 {
        let s = g.iter().fold(Rational::zero(), |s, v| s.add(&v[k]));
        assert_eq!(s, Rational::zero());
        for l in 0..2 {
            let s = g
                .iter()
                .zip(&verts)
                .fold(Rational::zero(), |s, (gi, v)| s.add(&v[k].mul(&gi[l])));
            assert_eq!(
                s,
                if k == l {
                    Rational::one()
                } else {
                    Rational::zero()
                }
            );
        }
    }
    // at a vertex or on the boundary gradients are not computed: null
    let doc = json_ok(&run(&["coords", &f, "--at", "0,0", "--json", "--gradient"]));
    assert_eq!(doc["points"][0]["location"], "vertex");
    assert_eq!(doc["points"][0]["gradients"], Value::Null);
    assert_eq!(
        strs(&doc["points"][0]["coordinates"]),
        ["1", "0", "0", "0", "0"]
    );
}

#[test]
fn f64_gives_json_numbers_close_to_the_exact_ones() {
    let f = write_temp("pentagon.ext", PENTAGON_EXT);
    let exact = json_ok(&run(&[
        "coords",
        &f,
        "--at",
        "1/3,2/5",
        "--json",
        "--gradient",
    ]));
    let float = json_ok(&run(&[
        "coords",
        &f,
        "--at",
        "1/3,2/5",
        "--json",
        "--gradient",
        "--f64",
    ]));
    let (e, x) = (&exact["points"][0], &float["points"][0]);
    assert!(x["x"][0].is_f64(), "x is a JSON number with --f64");
    assert!(float["vertices"][0][0].is_number());
    for key in ["weights", "coordinates"] {
        let ev = qs(&e[key]);
        let fv = x[key].as_array().expect("numbers");
        assert_eq!(ev.len(), fv.len());
        for (a, b) in ev.iter().zip(fv) {
            let b = b.as_f64().expect("a JSON number");
            assert!(
                (a.to_f64() - b).abs() <= 1e-12 * (1.0 + b.abs()),
                "{key}: {a} vs {b}"
            );
        }
    }
    for (ge, gf) in e["gradients"]
        .as_array()
        .expect("exact gradients")
        .iter()
        .zip(x["gradients"].as_array().expect("f64 gradients"))
    {
        for (a, b) in qs(ge).iter().zip(gf.as_array().expect("numbers")) {
            let b = b.as_f64().expect("a JSON number");
            assert!((a.to_f64() - b).abs() <= 1e-12 * (1.0 + b.abs()));
        }
    }
}

#[test]
fn points_file_gives_one_result_per_line_in_order() {
    let f = write_temp("pentagon.ext", PENTAGON_EXT);
    let pts = write_temp(
        "pts.txt",
        "# three points\n1/2,1/2\n\n1/2 0   # on an edge\n1 0\n",
    );
    let doc = json_ok(&run(&["coords", &f, "--points", &pts, "--json"]));
    let p = doc["points"].as_array().expect("points");
    assert_eq!(p.len(), 3);
    assert_eq!(strs(&p[0]["x"]), ["1/2", "1/2"]);
    assert_eq!(strs(&p[1]["x"]), ["1/2", "0"]);
    assert_eq!(strs(&p[2]["x"]), ["1", "0"]);
    assert_eq!(
        [&p[0]["location"], &p[1]["location"], &p[2]["location"]],
        ["interior", "boundary", "vertex"]
    );
    assert_eq!(
        strs(&p[0]["coordinates"]),
        ["1/4", "1/4", "1/6", "1/6", "1/6"]
    );
    assert_eq!(strs(&p[1]["coordinates"]), ["1/2", "1/2", "0", "0", "0"]);
    assert_eq!(strs(&p[2]["coordinates"]), ["0", "1", "0", "0", "0"]);

    // text form: one line per point, in order
    let o = run(&["coords", &f, "--points", &pts]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    let lines: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(
        lines,
        [
            "interior 1/4 1/4 1/6 1/6 1/6",
            "boundary 1/2 1/2 0 0 0",
            "vertex 0 1 0 0 0"
        ]
    );

    // the same points as a JSON array of arrays (numbers or exact strings)
    let pj = write_temp("pts.json", "[[\"1/2\", 0.5],\n [0.5, 0],\n [1, 0]]\n");
    let doc2 = json_ok(&run(&["coords", &f, "--points", &pj, "--json"]));
    assert_eq!(doc2["points"], doc["points"]);

    // and from standard input
    let mut child = bin()
        .args(["coords", &f, "--points", "-", "--json"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(b"1/2 1/2\n1/2 0\n1 0\n")
        .expect("write stdin");
    let o = child.wait_with_output().expect("wait");
    assert_eq!(json_ok(&o)["points"], doc["points"]);
}

#[test]
fn a_point_outside_fails_naming_the_facet_and_extend_evaluates_it() {
    let f = write_temp("pentagon.ext", PENTAGON_EXT);
    // (1,1) lies on the edge x + y = 2 from (5/4,3/4) to (1/2,3/2): boundary, not outside
    let doc = json_ok(&run(&["coords", &f, "--at", "1,1", "--json"]));
    assert_eq!(doc["points"][0]["location"], "boundary");
    // (3/2,1) violates x + y ≤ 2 and 3x − y ≤ 3
    let o = run(&["coords", &f, "--at", "3/2,1", "--json"]);
    assert_one_line_error(&o, &["--at", "outside", "facet ", "·y ≤ ", "--extend"]);
    assert!(o.stdout.is_empty());

    let doc = json_ok(&run(&["coords", &f, "--at", "3/2,1", "--json", "--extend"]));
    let p = &doc["points"][0];
    assert_eq!(p["location"], "exterior");
    let b = qs(&p["coordinates"]);
    assert_eq!(
        b.iter().fold(Rational::zero(), |s, x| s.add(x)),
        Rational::one()
    );

    // in a points file the message names the point's line; evaluation stops there
    let pts = write_temp("pts.txt", "1/2 1/2\n\n3/2 1\n1/2 1/2\n");
    let o = run(&["coords", &f, "--points", &pts]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.starts_with(&format!("error: {pts}:3: ")), "{e}");
    assert!(e.contains("facet"), "{e}");
    assert_eq!(e.lines().count(), 1);
    // the point before the bad one was already printed (streaming), the one after not
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    let lines: Vec<&str> = out.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(lines, ["interior 1/4 1/4 1/6 1/6 1/6"]);

    // on a facet hyperplane outside P: no extension there
    let o = run(&["coords", &f, "--at", "2,0", "--extend"]);
    assert_one_line_error(&o, &["--at", "hyperplane of facet"]);
}

#[test]
fn bad_numbers_and_wrong_dimensions_name_file_and_line() {
    let f = write_temp("pentagon.ext", PENTAGON_EXT);
    let bad = write_temp("bad.txt", "1/2 1/2\n# comment\n1/2 x\n");
    let o = run(&["coords", &f, "--points", &bad, "--json"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.starts_with(&format!("error: {bad}:3: entry 2: ")), "{e}");
    assert!(e.contains("`x` is not a number"), "{e}");

    let wrong = write_temp("wrong.txt", "1/2 1/2\n1/2 1/2 1/2\n");
    let o = run(&["coords", &f, "--points", &wrong]);
    assert_one_line_error(&o, &[&format!("{wrong}:2:"), "3 coordinates, expected 2"]);

    let zero = write_temp("zero.txt", "1/0 1\n");
    let o = run(&["coords", &f, "--points", &zero]);
    assert_one_line_error(&o, &[&format!("{zero}:1:"), "zero denominator"]);

    let j = write_temp("bad.json", "[[0.5, 0.5],\n [0.5, true]]");
    let o = run(&["coords", &f, "--points", &j]);
    assert_one_line_error(&o, &[&format!("{j}:2:"), "invalid JSON"]);

    let empty = write_temp("empty.txt", "# nothing here\n");
    let o = run(&["coords", &f, "--points", &empty]);
    assert_one_line_error(&o, &[&empty, "no points"]);

    let o = run(&["coords", &f, "--at", "1,2,3"]);
    assert_one_line_error(&o, &["--at", "3 coordinates, expected 2"]);
    let o = run(&["coords", &f, "--at", "1,,2"]);
    assert_one_line_error(&o, &["--at", "empty entry"]);
    let o = run(&["coords", &f, "--at", "nan,1"]);
    assert_one_line_error(&o, &["--at", "NaN"]);

    let o = run(&["coords", &f, "--points", "/nonexistent/pts.txt"]);
    assert_one_line_error(&o, &["/nonexistent/pts.txt", "cannot read"]);

    // a bad FILE is reported as for `hull`
    let dup = write_temp(
        "dup.ext",
        "V-representation\nbegin\n4 3 integer\n1 0 0\n1 1 0\n1 0 1\n1 1 0\nend\n",
    );
    let o = run(&["coords", &dup, "--at", "1/4,1/4"]);
    assert_one_line_error(&o, &[&format!("{dup}:7:"), "duplicates"]);

    // --at and --points together, or neither, are usage errors
    let o = run(&["coords", &f, "--at", "0,0", "--points", &bad]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["coords", &f]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn h_representation_reports_hull_vertices_and_facet_lines() {
    // the square 0 ≤ x, y ≤ 1 (rows on lines 4, 6, 7, 8) with a redundant row x ≤ 2 (line 5)
    let f = write_temp(
        "square.ine",
        "H-representation\nbegin\n5 3 integer\n0 1 0\n2 -1 0\n0 0 1\n1 -1 0\n1 0 -1\nend\n",
    );
    let doc = json_ok(&run(&["coords", &f, "--at", "1/4,1/2", "--json"]));
    assert_eq!(doc["redundant"], serde_json::json!([]));
    let verts: Vec<Vec<Rational>> = doc["vertices"]
        .as_array()
        .expect("vertices")
        .iter()
        .map(qs)
        .collect();
    assert_eq!(verts.len(), 4);
    let b = qs(&doc["points"][0]["coordinates"]);
    // bilinear on the square (MATH.md): b_v = Π (x_k or 1 − x_k)
    for (v, bi) in verts.iter().zip(&b) {
        let fx = if v[0] == Rational::one() {
            r(1, 4)
        } else {
            r(3, 4)
        };
        let fy = r(1, 2);
        assert_eq!(*bi, fx.mul(&fy));
    }
    // outside: the facet is also named by its line in FILE (x ≤ 1 is on line 7)
    let o = run(&["coords", &f, "--at", "3/2,1/2"]);
    assert_one_line_error(&o, &["--at", "outside", &format!("{f}:7")]);
}

#[test]
fn unbounded_polyhedra_report_ray_weights() {
    // conv{0, e1, e2} + cone{e3, e1+e3, e2+e3}, the rays written scaled (2 e3 on line 6)
    let f = write_temp(
        "unbounded.ext",
        "V-representation\nbegin\n6 4 integer\n1 0 0 0\n1 1 0 0\n1 0 1 0\n0 0 0 2\n0 1 0 1\n0 0 1 1\nend\n",
    );
    let x = [r(1, 4), r(1, 4), r(1, 1)];
    let doc = json_ok(&run(&["coords", &f, "--at", "1/4,1/4,1", "--json"]));
    assert_eq!(doc["rays"].as_array().map(Vec::len), Some(3));
    assert_eq!(strs(&doc["rays"][0]), ["0", "0", "2"]);
    let p = &doc["points"][0];
    assert_eq!(p["location"], "interior");
    let w = qs(&p["weights"]);
    let mu = qs(&p["ray_weights"]);
    assert_eq!((w.len(), mu.len()), (3, 3));
    let verts: Vec<Vec<Rational>> = doc["vertices"]
        .as_array()
        .expect("vertices")
        .iter()
        .map(qs)
        .collect();
    let rays: Vec<Vec<Rational>> = doc["rays"]
        .as_array()
        .expect("rays")
        .iter()
        .map(qs)
        .collect();
    // eq. (1): Σ w_i (v_i − x) + Σ μ_j r_j = 0, with the rays as written in the input
    for k in 0..3 {
        let mut s = Rational::zero();
        for (wi, v) in w.iter().zip(&verts) {
            s = s.add(&wi.mul(&v[k].sub(&x[k])));
        }
        for (m, rr) in mu.iter().zip(&rays) {
            s = s.add(&m.mul(&rr[k]));
        }
        assert_eq!(s, Rational::zero(), "component {k}");
    }
    // MATH.md: b_i = w_i/W and c_j = mu_j/W reconstruct the point, Σ b_i v_i + Σ c_j r_j = x
    let b = qs(&p["coordinates"]);
    let c = qs(&p["ray_coordinates"]);
    for k in 0..3 {
        let mut s = Rational::zero();
        for (bi, v) in b.iter().zip(&verts) {
            s = s.add(&bi.mul(&v[k]));
        }
        for (cj, rr) in c.iter().zip(&rays) {
            s = s.add(&cj.mul(&rr[k]));
        }
        assert_eq!(s, x[k], "component {k}");
    }
}

#[test]
fn text_output_prints_normalized_ray_coefficients() {
    // The strip [-1,1] × [-1,∞) at (0,5) (issue 9): by symmetry b = (1/2, 1/2), so
    // Σ b_i v_i = (0,-1) and the ray (0,1) needs c = 6 to reach (0,5) — not the raw
    // weight mu = 2 that was printed before.
    let f = write_temp(
        "strip.ext",
        "V-representation\nbegin\n3 3 integer\n1 -1 -1\n1 1 -1\n0 0 1\nend\n",
    );
    let o = run(&["coords", &f, "--at", "0,5"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        String::from_utf8_lossy(&o.stdout).lines().nth(1),
        Some("interior 1/2 1/2 rays 6")
    );
    let o = run(&["coords", &f, "--at", "0,5", "--f64"]);
    assert_eq!(
        String::from_utf8_lossy(&o.stdout).lines().nth(1),
        Some("interior 0.5 0.5 rays 6")
    );
}

/// Peak resident memory of a running process, in kB, from `/proc` (Linux only).
fn vm_hwm_kb(pid: u32) -> Option<u64> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_ascii_whitespace().nth(1)?.parse().ok()
}

#[test]
fn two_hundred_thousand_points_stream_in_bounded_memory() {
    const N: usize = 200_000;
    let f = write_temp("square.ext", SQUARE_EXT);
    let dir = temp_dir();
    let pts = dir.join("many.txt");
    let mut text = String::with_capacity(N * 12);
    for i in 0..N {
        // points (a/1000, b/1000) with 1 ≤ a, b ≤ 999: all interior
        let a = 1 + (i * 7919) % 999;
        let b = 1 + (i * 104_729) % 999;
        text.push_str(&format!("{a}/1000 {b}/1000\n"));
    }
    std::fs::write(&pts, &text).expect("write points");
    drop(text);
    let out_path = dir.join("out.json");
    let pts = pts.to_str().expect("UTF-8 path");
    let (peak, status) = peak_of(&["coords", &f, "--points", pts, "--json"], &out_path);
    assert!(status.success());
    let doc: Value =
        serde_json::from_slice(&std::fs::read(&out_path).expect("read output")).expect("JSON");
    let p = doc["points"].as_array().expect("points");
    assert_eq!(p.len(), N);
    assert_eq!(strs(&p[0]["x"]), ["1/1000", "1/1000"]);
    assert!(p.iter().all(|e| e["location"] == "interior"));
    // The points file is 2.6 MB and the output about 60 MB; a reader that held all points
    // or an output built in memory would exceed this bound many times over.
    if cfg!(target_os = "linux") && peak > 0 {
        assert!(peak < 32 * 1024, "peak resident memory {peak} kB");
    }
}

/// The cdd V-representation of the `n` integer points `(i, i²)`, `0 ≤ i < n` (in convex
/// position: on a parabola, so an `n`-gon).
fn parabola_ext(n: u64) -> String {
    let mut ext = format!("V-representation\nbegin\n{n} 3 integer\n");
    for i in 0..n {
        ext.push_str(&format!("1 {i} {}\n", i * i));
    }
    ext + "end\n"
}

/// Peak resident memory (kB, polled from `/proc`) and exit status of `polardual ARGS` with
/// standard output to `out`.
fn peak_of(args: &[&str], out: &std::path::Path) -> (u64, std::process::ExitStatus) {
    let out = std::fs::File::create(out).expect("output file");
    let mut child = bin()
        .args(args)
        .stdout(Stdio::from(out))
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut peak = 0;
    loop {
        if let Some(kb) = vm_hwm_kb(child.id()) {
            peak = peak.max(kb);
        }
        if let Some(s) = child.try_wait().expect("try_wait") {
            return (peak, s);
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
}

#[test]
fn wide_exact_rows_stream_in_bounded_memory() {
    // The 100 points (i, i²), 0 ≤ i < 100, are in convex position (on a parabola): a
    // 100-gon whose exact coordinates at points p/64 take about 65 KB of text per point.
    // With chunks of 512 rows, the chunks in flight held 30 MB each (126 MB peak with two
    // threads); chunks sized by their printed bytes keep it near the narrow case's.
    let f = write_temp("parabola100.ext", &parabola_ext(100));
    // interior points: 1 ≤ x ≤ 98 and x² < y < 99 x (below the chord from (0, 0) to
    // (99, 9801)), in 64ths, on a deterministic pseudo-random sequence
    let mut s: u64 = 7;
    let mut pts = String::new();
    let mut k = 0;
    while k < 2000 {
        s = s
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        let x = 64 + (s >> 33) % (97 * 64);
        let (lo, hi) = (x * x / 64 + 1, 99 * x - 1);
        let y = lo + (s >> 7) % (hi - lo);
        pts.push_str(&format!("{x}/64 {y}/64\n"));
        k += 1;
    }
    let p = write_temp("parabola100.pts", &pts);
    let dir = temp_dir();
    let out_path = dir.join("wide.txt");
    let (peak, status) = peak_of(&["coords", &f, "--points", &p, "--threads", "2"], &out_path);
    assert!(status.success());
    let text = std::fs::read_to_string(&out_path).expect("read output");
    let lines: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(lines.len(), 2000);
    assert!(lines.iter().all(|l| l.starts_with("interior ")));
    // the same rows as one point at a time (`coords --at`, no pipeline), sampled
    for i in [0, 15, 16, 17, 1999] {
        let at = pts.lines().nth(i).expect("row").replace(' ', ",");
        let one = run(&["coords", &f, "--at", &at]);
        assert_eq!(
            String::from_utf8_lossy(&one.stdout).lines().nth(1),
            Some(lines[i]),
            "row {i}"
        );
    }
    assert!(text.len() > 100_000_000, "{} bytes", text.len());
    if cfg!(target_os = "linux") && peak > 0 {
        assert!(peak < 48 * 1024, "peak resident memory {peak} kB");
    }
}

/// The `n` point lines (after the header) of `coords f --points p --threads threads`, which
/// must succeed.
fn batch_lines(f: &str, p: &str, threads: &str, n: usize) -> Vec<String> {
    let o = run(&["coords", f, "--points", p, "--threads", threads]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = String::from_utf8(o.stdout).expect("UTF-8");
    let lines: Vec<String> = text.lines().skip(1).map(str::to_string).collect();
    assert_eq!(lines.len(), n);
    lines
}

#[test]
fn narrow_and_wide_points_in_one_batch_are_the_single_point_lines() {
    // `coords` tries the fixed-width route first after a point that needed more than two
    // limbs, until one fits two again: the order of the routes must not show in the text.
    // The 12-gon (i, i²), 0 ≤ i < 12 (in convex position: on a parabola); points p/64
    // (the u128 route) alternate with runs of points of denominator 10^12 + 39 (slacks
    // beyond 2^16: the fixed-width route, several limbs), on a deterministic sequence.
    let f = write_temp("parabola12.ext", &parabola_ext(12));
    let mut s: u64 = 99;
    let mut rows = Vec::new();
    for k in 0..48 {
        s = s
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        // x in (1, 10), y between the parabola and the chord y = 11 x, strictly
        let q: u64 = if k % 5 < 2 { 64 } else { 1_000_000_000_039 };
        let x = q + (s >> 20) % (9 * q);
        let lo = (u128::from(x) * u128::from(x) / u128::from(q)) as u64 + 1;
        let hi = 11 * x - 1;
        let y = lo + (s >> 3) % (hi - lo);
        rows.push(format!("{x}/{q} {y}/{q}"));
    }
    let p = write_temp("parabola12.pts", &(rows.join("\n") + "\n"));
    for threads in ["1", "2"] {
        let lines = batch_lines(&f, &p, threads, rows.len());
        for (i, row) in rows.iter().enumerate() {
            let one = run(&["coords", &f, "--at", &row.replace(' ', ",")]);
            assert_eq!(
                String::from_utf8_lossy(&one.stdout).lines().nth(1),
                Some(lines[i].as_str()),
                "row {i} ({row}), {threads} threads"
            );
            assert!(lines[i].starts_with("interior "), "row {i}: {}", lines[i]);
        }
    }
}

#[test]
fn runs_of_large_denominators_in_two_limbs_are_the_rational_routes_text() {
    // Points of denominator 999 983 in the rectangle [0, 7] × [0, 5]: slacks beyond 2^16,
    // so the u128 route declines, while the coordinates fit two limbs; `coords` then runs
    // the fixed-width route first for a count of points and tries the u128 route again
    // (a run of 70 such points crosses that count), and p/64 points in between go back to
    // the u128 route. The text must be the exact rational route's (`--json`, the
    // coordinates as "p/q" strings) on every row, with 1 and 2 threads.
    let f = write_temp(
        "rect75.ext",
        "V-representation\nbegin\n4 3 integer\n1 0 0\n1 7 0\n1 7 5\n1 0 5\nend\n",
    );
    let mut s: u64 = 5;
    let mut rows = Vec::new();
    for k in 0..150 {
        s = s
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        let q: u64 = if (70..80).contains(&k) { 64 } else { 999_983 };
        // strictly inside: 1 ≤ numerator ≤ 7q − 1 (resp. 5q − 1)
        let x = 1 + (s >> 20) % (7 * q - 1);
        let y = 1 + (s >> 3) % (5 * q - 1);
        rows.push(format!("{x}/{q} {y}/{q}"));
    }
    let p = write_temp("rect75.pts", &(rows.join("\n") + "\n"));
    let o = run(&["coords", &f, "--points", &p, "--json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let json: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let exact: Vec<Vec<String>> = json["points"]
        .as_array()
        .expect("points")
        .iter()
        .map(|pt| {
            pt["coordinates"]
                .as_array()
                .expect("coordinates")
                .iter()
                .map(|c| c.as_str().expect("a string").to_string())
                .collect()
        })
        .collect();
    assert_eq!(exact.len(), rows.len());
    for threads in ["1", "2"] {
        let lines = batch_lines(&f, &p, threads, rows.len());
        for (i, (line, want)) in lines.iter().zip(&exact).enumerate() {
            let got: Vec<&str> = line.split(' ').collect();
            assert_eq!(got[0], "interior", "row {i}");
            assert_eq!(
                &got[1..],
                want.as_slice(),
                "row {i} ({}), {threads} threads",
                rows[i]
            );
        }
    }
}

#[test]
fn dual_of_the_square() {
    // by hand: the polar dual of [−1,1]² is the diamond conv{±e_k} (area 2); each vertex's
    // pyramid is a right triangle of area 1/2, so w = 2·(1/2) = 1 and A_i = v_i
    let f = write_temp(
        "dual_square.ext",
        "V-representation\nbegin\n4 3 integer\n1 -1 -1\n1 1 -1\n1 1 1\n1 -1 1\nend\n",
    );
    let o = run(&["dual", &f, "--out", "json"]);
    let j = json_ok(&o);
    assert_eq!(strs(&j["pyramid_weights"]), vec!["1", "1", "1", "1"]);
    assert_eq!(q(&j["volume"]), r(2, 1));
    let mut dv: Vec<Vec<&str>> = j["dual_vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(strs)
        .collect();
    dv.sort();
    assert_eq!(
        dv,
        vec![
            vec!["-1", "0"],
            vec!["0", "-1"],
            vec!["0", "1"],
            vec!["1", "0"]
        ]
    );
    // at (1/2, 1/3) Stokes holds: the area vectors sum to 0
    let j = json_ok(&run(&["dual", &f, "--at", "1/2,1/3", "--out", "json"]));
    for k in 0..2 {
        let s = j["area_vectors"]
            .as_array()
            .unwrap()
            .iter()
            .fold(Rational::zero(), |s, a| s.add(&q(&a[k])));
        assert_eq!(s, Rational::zero());
    }
    // a boundary point is not allowed: exit 2, naming the facet
    assert_one_line_error(&run(&["dual", &f, "--at", "1,0"]), &["facet", "interior"]);
    // the default output is a cdd V-representation
    let o = run(&["dual", &f]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("V-representation"));
}

#[test]
fn rays_only_input_reports_the_apex() {
    // the quadrant given by its rays only is the cone with apex 0 (a vertex without an
    // input row): at (2,1) the apex has coordinate 1 and eq. (1) reads −w·x + Σ μ r = 0,
    // as for the same cone given by inequalities
    let f = write_temp("rays_only.json", r#"{"rays": [[1,0],[0,1]]}"#);
    let j = json_ok(&run(&["coords", &f, "--at", "2,1", "--json"]));
    assert_eq!(j["vertices"], serde_json::json!([["0", "0"]]));
    let pt = &j["points"][0];
    assert_eq!(strs(&pt["coordinates"]), vec!["1"]);
    let w = q(&pt["weights"][0]);
    let mu = qs(&pt["ray_weights"]);
    assert_eq!(mu[0].div(&w), r(2, 1));
    assert_eq!(mu[1].div(&w), r(1, 1));
}

#[test]
fn dual_of_an_unbounded_polyhedron_includes_the_origin() {
    // P = conv{0, e1, e2} + cone{e3, e1+e3, e2+e3}: 3 vertices and 3 rays, so the dual of
    // P − x has 3 facets dual to vertices and 3 through the origin (dual to rays); the
    // printed V-representation must be the whole dual, origin included
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/hull/unbounded3.ext");
    let o = run(&["dual", p.to_str().unwrap(), "--at", "1/4,1/4,1"]);
    assert!(o.status.success());
    let d = write_temp("dual_unbounded3.ext", &String::from_utf8_lossy(&o.stdout));
    let j = json_ok(&run(&["hull", &d, "--out", "json"]));
    let facets = j["inequalities"].as_array().unwrap();
    assert_eq!(facets.len(), 6);
    assert_eq!(facets.iter().filter(|f| f[0] == "0").count(), 3);
}

#[test]
fn f64_path_refuses_data_that_does_not_survive_rounding() {
    // the triangle (0,0), (1e-400, 0), (0, 1e-400): exact coordinates at (1e-401, 1e-401)
    // are 4/5, 1/10, 1/10 (barycentric, by hand); the f64 path evaluates with an unbounded
    // exponent, but the weights (|det| / Π ℓ with slacks near 10^-401, so near 10^802) are
    // beyond f64, and a wrong number is never printed
    let f = write_temp(
        "tiny.ext",
        "begin\n3 3 rational\n1 0 0\n1 1e-400 0\n1 0 1e-400\nend\n",
    );
    let o = run(&["coords", &f, "--at", "1e-401,1e-401", "--json"]);
    assert_eq!(
        strs(&json_ok(&o)["points"][0]["coordinates"]),
        vec!["4/5", "1/10", "1/10"]
    );
    let o = run(&["coords", &f, "--at", "1e-401,1e-401", "--f64"]);
    assert_one_line_error(&o, &["weight", "would not be a normal f64 number"]);
}

#[test]
fn f64_gradients_of_a_pyramid_scaled_by_1e90_are_right_and_short() {
    // Issue 9: this printed all-zero gradients with exit 0. Coordinates are invariant
    // under scaling P and x together; gradients scale by 1/s (s = 10^90), so the exact
    // gradients of the unit pyramid, divided by s, are the reference.
    let s = "1".to_string() + &"0".repeat(90);
    let rows = [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0], [0, 0, 1]];
    let file = |scale: &str| {
        let mut t = "V-representation\nbegin\n5 4 integer\n".to_string();
        for r in rows {
            let c: Vec<String> = r
                .iter()
                .map(|&v| match v {
                    0 => "0".to_string(),
                    1 => scale.to_string(),
                    _ => format!("-{scale}"),
                })
                .collect();
            t.push_str(&format!("1 {}\n", c.join(" ")));
        }
        t + "end\n"
    };
    let big = write_temp("pyr90.ext", &file(&s));
    let unit = write_temp("pyr1.ext", &file("1"));
    let at_big = format!("{s}/10,{s}/5,{s}/4");
    let o = run(&["coords", &big, "--at", &at_big, "--f64", "--gradient"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let line = String::from_utf8_lossy(&o.stdout)
        .lines()
        .nth(1)
        .unwrap()
        .to_string();
    assert!(line.len() < 600, "numbers in exponent form: {line}");
    let exact = run(&["coords", &unit, "--at", "1/10,1/5,1/4", "--gradient"]);
    let eline = String::from_utf8_lossy(&exact.stdout)
        .lines()
        .nth(1)
        .unwrap()
        .to_string();
    let grads = |l: &str| -> Vec<Rational> {
        let words: Vec<&str> = l.split_whitespace().collect();
        let k = words.iter().position(|w| *w == "gradients").unwrap();
        words[k + 1..]
            .iter()
            .flat_map(|g| g.split(','))
            .map(|x| parse_number::<Rational>(x).unwrap())
            .collect()
    };
    let (got, want) = (grads(&line), grads(&eline));
    assert_eq!(got.len(), 15);
    let scale = parse_number::<Rational>(&s).unwrap();
    let largest = want
        .iter()
        .map(Scalar::abs)
        .fold(Rational::zero(), |a, b| if b > a { b } else { a });
    // error relative to the largest component, 1e-14 (about 50 units in the last place;
    // the library documents the norm-wise promise)
    let tol = largest
        .div(&scale)
        .mul(&Rational::from_ratio(1, 100_000_000_000_000));
    for (g, w) in got.iter().zip(&want) {
        let e = g.sub(&w.div(&scale)).abs();
        assert!(e <= tol, "{g} vs {}", w.div(&scale));
    }
}
