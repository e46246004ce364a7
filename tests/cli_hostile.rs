//! The inputs of issue 9 that ran for minutes, took the machine down or needed hours,
//! each run as a user would under a 2 GB address-space limit (`ulimit -v`): every one
//! either gives its answer (exit 0) or stops with exit 2 and one `error:` line naming the
//! limit and its flag. The expensive members of the family (the 20-cross-polytope's
//! hull, 3 000-digit 6D points) are in `benches/hostile.sh`, which prints their times.

mod common;
use std::process::{Command, Output};

/// Runs the binary under `ulimit -v` 2 GB.
fn run_limited(args: &[&str]) -> Output {
    let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
    Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v 2000000; exec \"$P\" {}",
            quoted.join(" ")
        ))
        .env("P", env!("CARGO_BIN_EXE_polardual"))
        .output()
        .expect("sh runs")
}

/// A cdd V-representation of the points `rows`.
fn ext(rows: &[Vec<String>]) -> String {
    let d = rows[0].len();
    let mut s = format!(
        "V-representation\nbegin\n{} {} rational\n",
        rows.len(),
        d + 1
    );
    for r in rows {
        s.push_str(&format!("1 {}\n", r.join(" ")));
    }
    s + "end\n"
}

fn ints(rows: Vec<Vec<i64>>) -> Vec<Vec<String>> {
    rows.into_iter()
        .map(|r| r.into_iter().map(|x| x.to_string()).collect())
        .collect()
}

/// The cross-polytope conv(±e_k) in R^d.
fn cross(d: usize) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    for k in 0..d {
        for s in [1, -1] {
            let mut v = vec![0; d];
            v[k] = s;
            rows.push(v);
        }
    }
    ints(rows)
}

/// The cyclic polytope C(n, d): the points (t, t², …, t^d), t = 1..n, and its vertex
/// centroid (an interior point) as `p/q` strings.
fn cyclic(n: i64, d: u32) -> (Vec<Vec<String>>, String) {
    let rows: Vec<Vec<i64>> = (1..=n)
        .map(|t| (1..=d).map(|k| t.pow(k)).collect())
        .collect();
    let centroid: Vec<String> = (1..=d)
        .map(|k| format!("{}/{n}", (1..=n).map(|t| t.pow(k)).sum::<i64>()))
        .collect();
    (ints(rows), centroid.join(","))
}

/// Asserts success, or exit 2 with one `error:` line that mentions every needle.
fn assert_answer_or_clean_refusal(o: &Output, needles: &[&str]) {
    let e = common::stderr(o);
    match o.status.code() {
        Some(0) => {}
        Some(2) => {
            let lines: Vec<&str> = e.lines().collect();
            assert_eq!(lines.len(), 1, "{e}");
            assert!(lines[0].starts_with("error: "), "{e}");
            for n in needles {
                assert!(lines[0].contains(n), "{e:?} should mention {n:?}");
            }
        }
        other => panic!("exit {other:?} (killed by the memory limit?): {e}"),
    }
}

#[test]
fn duals_of_cross_and_cyclic_polytopes_refuse_before_the_work() {
    // cross12: each dual facet is an 11-cube, 11! simplices alone (by hand) > 250 000
    let f = common::write_temp("cross12.ext", &ext(&cross(12)));
    let o = run_limited(&["dual", &f]);
    assert_eq!(o.status.code(), Some(2));
    assert_answer_or_clean_refusal(&o, &["cross12.ext", "--max-simplices"]);
    let o = run_limited(&["dual", &f, "--max-simplices", "0"]);
    assert_eq!(o.status.code(), Some(2));
    for (n, d) in [(30, 6), (16, 10)] {
        let (rows, x) = cyclic(n, d);
        let f = common::write_temp(&format!("c{n}_{d}.ext"), &ext(&rows));
        let o = run_limited(&["dual", &f, "--at", &x]);
        assert_answer_or_clean_refusal(&o, &["--max-simplices"]);
        // coords at the same point is the cheaper route: C(30,6) answers; C(16,10)'s vertex
        // figures need more than the default 250 000 simplices
        let o = run_limited(&["coords", &f, "--at", &x]);
        if n == 30 {
            assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
        }
        assert_answer_or_clean_refusal(&o, &["--max-simplices"]);
    }
}

#[test]
fn cdv_of_the_32_simplex_and_the_10_cube_answers() {
    // the 32-simplex e_1..e_32, −(1,…,1): 0 is interior, every vertex is simple
    let mut rows: Vec<Vec<i64>> = (0..32)
        .map(|k| (0..32).map(|j| i64::from(j == k)).collect())
        .collect();
    rows.push(vec![-1; 32]);
    let f = common::write_temp("simplex32.ext", &ext(&ints(rows)));
    let o = run_limited(&["cdv", &f, "--no-inertia"]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    // the 10-cube [-1,1]^10: 1 024 simple vertices
    let rows: Vec<Vec<i64>> = (0..1024)
        .map(|m| {
            (0..10)
                .map(|k| if m >> k & 1 == 1 { 1 } else { -1 })
                .collect()
        })
        .collect();
    let f = common::write_temp("cube10.ext", &ext(&ints(rows)));
    let o = run_limited(&["cdv", &f, "--no-inertia"]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    // the 11-cross-polytope: each vertex lies on 2^10 = 1 024 facets, above the 128 default
    let f = common::write_temp("cross11.ext", &ext(&cross(11)));
    let o = run_limited(&["cdv", &f]);
    assert_eq!(o.status.code(), Some(2));
    assert_answer_or_clean_refusal(&o, &["lies on 1024 facets", "--max-facets-at-vertex"]);
}

#[test]
fn a_polygon_of_20_000_rational_points_on_a_circle_has_an_exact_hull() {
    // ((1−t²)/(1+t²), 2t/(1+t²)) for t = k/20011, k = 1..20 000: distinct points on the
    // unit circle, all of them vertices (by the parametrization, injective for t > 0).
    let q = 20_011_i64;
    let rows: Vec<Vec<String>> = (1..=20_000_i64)
        .map(|k| {
            let (a, b) = (q * q - k * k, q * q + k * k);
            vec![format!("{a}/{b}"), format!("{}/{b}", 2 * k * q)]
        })
        .collect();
    let f = common::write_temp("circle20k.ext", &ext(&rows));
    let o = run_limited(&["hull", &f]);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    // 20 000 vertices in convex position: 20 000 edges, so 20 000 facets
    assert!(common::stdout(&o).contains("\n20000 3 integer\n"));
}
