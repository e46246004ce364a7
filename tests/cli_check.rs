//! End-to-end tests of `polardual check` (DESIGN.md, "Command line"; issue 10): the binary
//! judges values written by the test against the exact coordinates.
//!
//! Provenance of the expected coordinates: on the square `[-1, 1]^2` the Wachspress
//! coordinates are bilinear (MATH.md, "Box": `b_v(x) = Π_k (1 + v_k x_k) / 2^d`), so the
//! tests compute them by that independent formula — in `f64` for "another implementation",
//! and as exact rationals by hand where a value is asserted. Every verdict asserted follows
//! from an error the test put in on purpose.

use serde_json::Value;
use std::process::Output;

mod common;
use common::{assert_one_line_error, json_ok, run, stderr, stdout, write_temp};

/// The square `[-1, 1]^2`, vertices in this order: (-1,-1), (1,-1), (1,1), (-1,1).
const SQUARE: &str = "V-representation\nbegin\n4 3 integer\n1 -1 -1\n1 1 -1\n1 1 1\n1 -1 1\nend\n";
const SQUARE_V: [[f64; 2]; 4] = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];

/// The bilinear coordinates in f64: an independent correct implementation.
fn bilinear(x: f64, y: f64) -> [f64; 4] {
    SQUARE_V.map(|v| (1.0 + v[0] * x) * (1.0 + v[1] * y) / 4.0)
}

/// `n` points `(a/97, b/89)` inside the square (deterministic), as text and as f64.
fn points(n: usize) -> (String, Vec<(f64, f64)>) {
    let mut s = String::new();
    let mut v = Vec::new();
    let mut state: u64 = 12345;
    for _ in 0..n {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let a = ((state >> 33) % 193) as i64 - 96; // -96..=96
        let b = ((state >> 17) % 177) as i64 - 88; // -88..=88
        s.push_str(&format!("{a}/97 {b}/89\n"));
        v.push((a as f64 / 97.0, b as f64 / 89.0));
    }
    (s, v)
}

fn values_text(pts: &[(f64, f64)]) -> Vec<String> {
    pts.iter()
        .map(|&(x, y)| {
            bilinear(x, y)
                .iter()
                .map(|c| format!("{c:e}"))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect()
}

fn check(args: &[&str]) -> Output {
    let mut a = vec!["check"];
    a.extend_from_slice(args);
    run(&a)
}

fn json(o: &Output, code: i32) -> Value {
    assert_eq!(o.status.code(), Some(code), "stderr: {}", stderr(o));
    serde_json::from_slice(&o.stdout).expect("stdout is JSON")
}

#[test]
fn ten_thousand_correct_f64_points_pass_and_one_1e9_error_is_caught_at_its_index() {
    let file = write_temp("square.ext", SQUARE);
    let (pts_text, pts) = points(10_000);
    let pts_file = write_temp("pts.txt", &pts_text);
    let mut rows = values_text(&pts);
    let good = write_temp("vals.txt", &(rows.join("\n") + "\n"));
    let o = check(&[&file, "--points", &pts_file, "--values", &good, "--json"]);
    let r = json(&o, 0);
    assert_eq!(r["points"], 10_000);
    assert_eq!(r["beyond_tolerance"], 0);
    // f64 rounding of a handful of operations: far below the default tolerance 1e-10
    assert!(r["max_abs_error"].as_f64().unwrap() < 1e-15, "{r}");
    assert_eq!(r["passed"], true);

    // one coordinate of point 6789 off by 1e-9: exit 1 and the right index
    let (x, y) = pts[6789];
    let mut c = bilinear(x, y);
    c[2] += 1e-9;
    rows[6789] = c
        .iter()
        .map(|v| format!("{v:e}"))
        .collect::<Vec<_>>()
        .join(" ");
    let bad = write_temp("vals.txt", &(rows.join("\n") + "\n"));
    let o = check(&[&file, "--points", &pts_file, "--values", &bad, "--json"]);
    let r = json(&o, 1);
    assert_eq!(r["beyond_tolerance"], 1);
    assert_eq!(r["worst_point"], 6789);
    assert_eq!(r["first_beyond"], 6789);
    assert_eq!(r["worst"]["entry"], 2);
    assert_eq!(r["worst"]["points_line"], 6790);
    assert_eq!(r["worst"]["values_line"], 6790);
    let e = r["max_abs_error"].as_f64().unwrap();
    assert!((0.99e-9..1.01e-9).contains(&e), "{e}");
    // the text report says the same
    let o = check(&[&file, "--points", &pts_file, "--values", &bad]);
    assert_eq!(o.status.code(), Some(1));
    let t = stdout(&o);
    assert!(t.contains("worst point: 6789"), "{t}");
    assert!(
        t.contains("beyond tolerance:   1 (first: point 6789)"),
        "{t}"
    );
    assert!(t.contains("verdict: FAIL"), "{t}");
}

#[test]
fn json_report_has_the_design_fields_and_a_histogram_that_counts_every_point() {
    let file = write_temp("square.ext", SQUARE);
    // (0,0): coordinates 1/4 each, exact; (1/2, 0): 1/8 3/8 3/8 1/8 (bilinear by hand)
    let pts = write_temp("pts.txt", "0 0\n1/2 0\n");
    let vals = write_temp("vals.txt", "0.25 0.25 0.25 0.25\n1/8 3/8 3/8 1/8\n");
    let r = json_ok(&check(&[
        &file, "--points", &pts, "--values", &vals, "--json",
    ]));
    for k in [
        "points",
        "max_abs_error",
        "max_rel_error",
        "worst_point",
        "beyond_tolerance",
        "histogram",
    ] {
        assert!(r.get(k).is_some(), "missing {k}: {r}");
    }
    assert_eq!(r["points"], 2);
    assert_eq!(r["max_abs_error"], 0.0);
    let bins = r["histogram"].as_array().unwrap();
    // bins: exact 0, (0, 1e-16), 15 decades from 1e-16 to 1e-1, >= 1e-1
    assert_eq!(bins.len(), 18);
    assert_eq!(bins[0]["bin"], "0");
    assert_eq!(bins[0]["count"], 2);
    let total: u64 = bins.iter().map(|b| b["count"].as_u64().unwrap()).sum();
    assert_eq!(total, 2);
}

#[test]
fn boundary_and_vertex_points_are_judged_against_the_exact_limits() {
    let file = write_temp("square.ext", SQUARE);
    // vertex (1,1): delta; edge midpoint (0,1) between (1,1) and (-1,1): 1/2, 1/2, 0 elsewhere
    let pts = write_temp("pts.txt", "1 1\n0 1\n");
    let vals = write_temp("vals.txt", "0 0 1 0\n0 0 0.5 0.5\n");
    let r = json_ok(&check(&[
        &file, "--points", &pts, "--values", &vals, "--json",
    ]));
    assert_eq!(r["histogram"][0]["count"], 2, "both exact: {r}");
    // the interior formula's value is not the limit: a wrong boundary value fails
    let wrong = write_temp("vals.txt", "0 0 1 0\n0 0.5 0 0.5\n");
    let r = json(
        &check(&[&file, "--points", &pts, "--values", &wrong, "--json"]),
        1,
    );
    assert_eq!(r["worst_point"], 1);
    assert_eq!(r["worst"]["location"], "boundary");
    assert_eq!(r["max_abs_error"], 0.5);
}

#[test]
fn exterior_points_need_extend() {
    let file = write_temp("square.ext", SQUARE);
    let pts = write_temp("pts.txt", "0 0\n2 0\n");
    // at (2,0) the bilinear polynomial, the rational extension: (1∓2)(1)/4 → -1/4 3/4 3/4 -1/4
    let vals = write_temp("vals.txt", "1/4 1/4 1/4 1/4\n-1/4 3/4 3/4 -1/4\n");
    let o = check(&[&file, "--points", &pts, "--values", &vals]);
    assert_one_line_error(&o, &["pts.txt:2", "outside", "--extend", "vals.txt:2"]);
    let r = json_ok(&check(&[
        &file, "--points", &pts, "--values", &vals, "--extend", "--json",
    ]));
    assert_eq!(r["max_abs_error"], 0.0);
    assert_eq!(r["worst"]["location"], "interior");
}

#[test]
fn weights_are_normalized_and_the_scale_spread_is_reported() {
    let file = write_temp("square.ext", SQUARE);
    // polardual's weights on the square: w = 1/(ℓ ℓ') per vertex, Σ w = 4/((1-x²)(1-y²)):
    // 4 at (0,0), 16/3 at (1/2,0). Given weights s·b with s = 4 and 8: scales 4/4 = 1 and
    // 8/(16/3) = 3/2.
    let pts = write_temp("pts.txt", "0 0\n1/2 0\n");
    let vals = write_temp("vals.txt", "1 1 1 1\n1 3 3 1\n");
    let r = json_ok(&check(&[
        &file,
        "--points",
        &pts,
        "--values",
        &vals,
        "--weights",
        "--json",
    ]));
    assert_eq!(r["max_abs_error"], 0.0);
    assert_eq!(r["scale"]["min"], 1.0);
    assert_eq!(r["scale"]["max"], 1.5);
    // without --weights the same rows are not coordinates
    let o = check(&[&file, "--points", &pts, "--values", &vals]);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn relative_mode_catches_a_small_coordinate_that_absolute_mode_lets_pass() {
    let file = write_temp("square.ext", SQUARE);
    // at (3/4, 3/4): b = 1/64, 7/64, 49/64, 7/64 (bilinear by hand); the first is given
    // with a relative error of exactly 1e-9: (1/64)(1 + 10^-9) = 1000000001/64000000000,
    // an absolute error of 1/(64·10^9) ≈ 1.6e-11 < 1e-10.
    let pts = write_temp("pts.txt", "3/4 3/4\n");
    let vals = write_temp("vals.txt", "1000000001/64000000000 7/64 49/64 7/64\n");
    let r = json_ok(&check(&[
        &file, "--points", &pts, "--values", &vals, "--json",
    ]));
    assert_eq!(r["beyond_tolerance"], 0);
    let o = check(&[
        &file,
        "--points",
        &pts,
        "--values",
        &vals,
        "--relative",
        "--json",
    ]);
    let r = json(&o, 1);
    assert_eq!(r["beyond_tolerance"], 1);
    assert_eq!(r["max_rel_error"], 1e-9);
    assert_eq!(r["relative"], true);
    // an exact zero given as 1e-17 has relative error 1e-17 (the absolute error stands in)
    let pts = write_temp("pts.txt", "1 0\n");
    let vals = write_temp("vals.txt", "1e-17 0.5 0.5 0\n");
    let r = json_ok(&check(&[
        &file,
        "--points",
        &pts,
        "--values",
        &vals,
        "--relative",
        "--json",
    ]));
    assert_eq!(r["max_rel_error"], 1e-17);
}

#[test]
fn tolerance_is_compared_exactly() {
    let file = write_temp("square.ext", SQUARE);
    let pts = write_temp("pts.txt", "0 0\n");
    // error exactly 1/2 = T passes; 1/2 + 10^-30 fails (a float sum would round it away)
    let at = write_temp("vals.txt", "3/4 1/4 1/4 1/4\n");
    assert_eq!(
        check(&[&file, "--points", &pts, "--values", &at, "--tol", "0.5"])
            .status
            .code(),
        Some(0)
    );
    let above = write_temp("vals.txt", "0.750000000000000000000000000001 1/4 1/4 1/4\n");
    assert_eq!(
        check(&[&file, "--points", &pts, "--values", &above, "--tol", "0.5"])
            .status
            .code(),
        Some(1)
    );
    let o = check(&[&file, "--points", &pts, "--values", &at, "--tol", "-1"]);
    assert_one_line_error(&o, &["--tol"]);
}

#[test]
fn gradients_are_judged_and_boundary_points_skipped() {
    let file = write_temp("square.ext", SQUARE);
    // ∇b_v = (v1 (1 + v2 y), v2 (1 + v1 x)) / 4: at (0,0) (v1, v2)/4
    let pts = write_temp("pts.txt", "0 0\n1 0\n");
    let vals = write_temp("vals.txt", "1/4 1/4 1/4 1/4\n0 1/2 1/2 0\n");
    let grads = write_temp("grads.txt", "-1/4 -1/4 1/4 -1/4 1/4 1/4 -1/4 1/4\nnone\n");
    let r = json_ok(&check(&[
        &file,
        "--points",
        &pts,
        "--values",
        &vals,
        "--gradients",
        &grads,
        "--json",
    ]));
    assert_eq!(r["gradients"]["points"], 1);
    assert_eq!(r["gradients"]["skipped"], 1);
    assert_eq!(r["gradients"]["max_abs_error"], 0.0);
    let bad = write_temp("grads.txt", "-1/4 -1/4 1/4 -1/4 1/4 0.26 -1/4 1/4\n0\n");
    let r = json(
        &check(&[
            &file,
            "--points",
            &pts,
            "--values",
            &vals,
            "--gradients",
            &bad,
            "--json",
        ]),
        1,
    );
    assert_eq!(r["beyond_tolerance"], 0);
    assert_eq!(r["gradients"]["beyond_tolerance"], 1);
    assert_eq!(r["gradients"]["worst"]["entry"], 5);
    assert_eq!(r["passed"], false);
    let short = write_temp("grads.txt", "1 2 3\n0\n");
    let o = check(&[
        &file,
        "--points",
        &pts,
        "--values",
        &vals,
        "--gradients",
        &short,
    ]);
    assert_one_line_error(&o, &["grads.txt:1", "3 values, expected 8", "pts.txt:1"]);
}

#[test]
fn coords_output_text_and_json_is_accepted_as_values() {
    let file = write_temp("square.ext", SQUARE);
    let (pts_text, _) = points(50);
    let pts = write_temp("pts.txt", &(pts_text + "1 1\n1 0\n"));
    for extra in [&[][..], &["--json"][..], &["--gradient"][..]] {
        let mut args = vec!["coords", &file, "--points", &pts, "--f64"];
        args.extend_from_slice(extra);
        let o = run(&args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let vals = write_temp("vals.txt", &stdout(&o));
        let mut c = vec![file.as_str(), "--points", &pts, "--values", &vals, "--json"];
        if extra == ["--gradient"] {
            c.extend_from_slice(&["--gradients", &vals]);
        }
        let r = json_ok(&check(&c));
        assert_eq!(r["points"], 52, "{extra:?}");
        if extra == ["--gradient"] {
            assert_eq!(r["gradients"]["points"], 50);
            assert_eq!(r["gradients"]["skipped"], 2);
        }
    }
}

#[test]
fn redundant_input_rows_get_a_value_too() {
    // the square with its centre as a fifth (redundant) row: coords reports 5 values, the
    // centre's always 0
    let file = write_temp(
        "sq5.ext",
        "V-representation\nbegin\n5 3 integer\n1 -1 -1\n1 1 -1\n1 1 1\n1 -1 1\n1 0 0\nend\n",
    );
    let pts = write_temp("pts.txt", "0 0\n");
    let four = write_temp("vals.txt", "1/4 1/4 1/4 1/4\n");
    let o = check(&[&file, "--points", &pts, "--values", &four]);
    assert_one_line_error(
        &o,
        &["vals.txt:1", "4 values, expected 5", "sq5.ext", "pts.txt:1"],
    );
    let five = write_temp("vals.txt", "1/4 1/4 1/4 1/4 0\n");
    assert_eq!(
        check(&[&file, "--points", &pts, "--values", &five])
            .status
            .code(),
        Some(0)
    );
}

#[test]
fn every_bad_input_class_is_one_error_line_naming_both_files() {
    let file = write_temp("square.ext", SQUARE);
    let pts = write_temp("pts.txt", "0 0\n1/2 0\n");
    let case = |vals: &str, needles: &[&str]| {
        let v = write_temp("vals.txt", vals);
        let o = check(&[&file, "--points", &pts, "--values", &v]);
        assert_one_line_error(&o, needles);
        assert!(o.stdout.is_empty(), "no report on bad input");
    };
    let good = "1/4 1/4 1/4 1/4\n";
    case(
        &format!("{good}1 2 3\n"),
        &["vals.txt:2", "3 values, expected 4", "pts.txt:2"],
    );
    case(
        &format!("{good}1 NaN 0 0\n"),
        &["vals.txt:2", "entry 2 is NaN", "pts.txt:2"],
    );
    case(
        &format!("{good}1 0 -inf 0\n"),
        &["vals.txt:2", "entry 3 is -inf", "pts.txt:2"],
    );
    case(
        &format!("{good}1 0 zero 0\n"),
        &["vals.txt:2", "entry 3", "pts.txt:2"],
    );
    case(
        good,
        &["vals.txt", "pts.txt:2", "ends after 1 rows", "line 1"],
    );
    case(
        &format!("{good}{good}{good}"),
        &["vals.txt:3", "extra row", "pts.txt", "2 points", "line 2"],
    );
    case("", &["vals.txt", "no row", "pts.txt:1"]);
    // a bad point names PTS's line and the values file
    let bad_pts = write_temp("pts.txt", "0 0\n1 2 3\n");
    let v = write_temp("vals.txt", &format!("{good}{good}"));
    let o = check(&[&file, "--points", &bad_pts, "--values", &v]);
    assert_one_line_error(&o, &["pts.txt:2", "vals.txt"]);
    // zero weights cannot be normalized
    let z = write_temp("vals.txt", "0 0 0 0\n1 1 1 1\n");
    let o = check(&[&file, "--points", &pts, "--values", &z, "--weights"]);
    assert_one_line_error(&o, &["vals.txt:1", "sum to 0", "pts.txt:1"]);
    // a missing file
    let o = check(&[&file, "--points", &pts, "--values", "/nonexistent/vals.txt"]);
    assert_one_line_error(&o, &["/nonexistent/vals.txt", "cannot read"]);
}

#[test]
fn check_golden_names_a_missing_golden_file() {
    // `--golden` replaces FILE and --points; its own tests are in tests/golden_check.rs
    let v = write_temp("vals.txt", "1\n");
    let o = check(&["--golden", "no-such-golden.json", "--values", &v]);
    assert_one_line_error(&o, &["no-such-golden.json"]);
}

#[test]
fn boundary_points_do_not_enter_the_weight_scale() {
    let file = write_temp("square.ext", SQUARE);
    // (0,0): Σ w = 4 (see above), given weights 1 1 1 1 → scale 1; the edge point (1,0),
    // coordinates 0 1/2 1/2 0, given weights 0 5 5 0: judged, but polardual's weights
    // there are the edge's own, so it sets no scale
    let pts = write_temp("pts.txt", "0 0\n1 0\n");
    let vals = write_temp("vals.txt", "1 1 1 1\n0 5 5 0\n");
    let r = json_ok(&check(&[
        &file,
        "--points",
        &pts,
        "--values",
        &vals,
        "--weights",
        "--json",
    ]));
    assert_eq!(r["max_abs_error"], 0.0);
    assert_eq!(
        (r["scale"]["min"].as_f64(), r["scale"]["max"].as_f64()),
        (Some(1.0), Some(1.0))
    );
}

#[test]
fn unbounded_input_with_ray_coefficients_and_h_input() {
    // the quadrant x, y >= 0 with vertex 0 and rays e1, e2: at (1, 2) the vertex coordinate
    // is 1 and the ray coefficients are 1, 2 (x = 1·0 + 1·e1 + 2·e2, the only way)
    let file = write_temp(
        "quadrant.ext",
        "V-representation\nbegin\n3 3 integer\n1 0 0\n0 1 0\n0 0 1\nend\n",
    );
    let pts = write_temp("pts.txt", "1 2\n");
    for vals in ["1\n", "1 1 2\n", "interior 1 rays 1 2\n"] {
        let v = write_temp("vals.txt", vals);
        let r = json_ok(&check(&[&file, "--points", &pts, "--values", &v, "--json"]));
        assert_eq!(r["max_abs_error"], 0.0, "{vals:?}");
    }
    let v = write_temp("vals.txt", "interior 1 rays 1 3\n");
    let r = json(
        &check(&[&file, "--points", &pts, "--values", &v, "--json"]),
        1,
    );
    assert_eq!(r["worst"]["entry"], 2);
    // an H-representation: the square as 4 inequalities; coordinates in the hull's
    // vertex order, which `coords` prints — so its output is the reference order
    let h = write_temp(
        "square.ine",
        "H-representation\nbegin\n4 3 integer\n1 -1 0\n1 1 0\n1 0 -1\n1 0 1\nend\n",
    );
    let pts = write_temp("pts.txt", "1/2 1/3\n");
    let o = run(&["coords", &h, "--points", &pts, "--f64"]);
    let v = write_temp("vals.txt", &stdout(&o));
    assert_eq!(
        check(&[&h, "--points", &pts, "--values", &v]).status.code(),
        Some(0)
    );
}

#[test]
fn endless_or_huge_values_stop_with_an_error() {
    let file = write_temp("square.ext", SQUARE);
    let pts = write_temp("pts.txt", "0 0\n0 0\n");
    // a 2 MiB line, and 2 MiB of blank lines after a good row: both over the 1 MiB row limit
    let long = write_temp(
        "vals.txt",
        &format!("1/4 1/4 1/4 1/4\n{}\n", "1 ".repeat(1 << 20)),
    );
    let o = check(&[&file, "--points", &pts, "--values", &long]);
    assert_one_line_error(&o, &["vals.txt:2", "longer than", "pts.txt:2"]);
    let blank = write_temp(
        "vals.txt",
        &format!("1/4 1/4 1/4 1/4\n{}", "\n".repeat(2 << 20)),
    );
    let o = check(&[&file, "--points", &pts, "--values", &blank]);
    assert_one_line_error(&o, &["vals.txt:", "longer than", "pts.txt:2"]);
}
