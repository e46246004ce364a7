//! End-to-end tests of the `polardual` binary: exit status, stdout and the one-line
//! `error:` messages of the stable interface (DESIGN.md, "Command line").

use polardual::scalar::primitive_integer_vector;
use polardual::{Rational, Scalar};
use std::collections::BTreeSet;
use std::path::PathBuf;
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polardual"))
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

static SEQ: AtomicUsize = AtomicUsize::new(0);

/// Writes `text` to a fresh file named `name` in a unique temp directory; returns its path.
fn write_temp(name: &str, text: &str) -> PathBuf {
    let n = SEQ.fetch_add(1, Ordering::SeqCst);
    let dir = std::env::temp_dir().join(format!("polardual-cli-{}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write temp file");
    p
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Asserts exit status 2 and exactly one stderr line `error: …` containing every needle.
fn assert_one_line_error(o: &Output, needles: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(2), "stderr: {e}");
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 1, "expected one line on stderr, got: {e:?}");
    assert!(lines[0].starts_with("error: "), "{e:?}");
    for n in needles {
        assert!(
            lines[0].to_lowercase().contains(&n.to_lowercase()),
            "{e:?} should mention {n:?}"
        );
    }
}

/// The cube [-1,1]^3 as a cdd V-representation (rows on lines 5–12).
const CUBE_EXT: &str = "* the cube [-1,1]^3
V-representation
begin
8 4 integer
1 -1 -1 -1
1 -1 -1 1
1 -1 1 -1
1 -1 1 1
1 1 -1 -1
1 1 -1 1
1 1 1 -1
1 1 1 1
end
";

/// Parses the rows between `begin` and `end` of a cdd file (after the size line) as exact
/// rationals.
fn cdd_rows(text: &str) -> Vec<Vec<Rational>> {
    let mut rows = Vec::new();
    let mut inside = false;
    let mut size_seen = false;
    for line in text.lines() {
        let t = line.trim();
        if t == "begin" {
            inside = true;
            continue;
        }
        if t == "end" {
            break;
        }
        if !inside || t.is_empty() || t.starts_with('*') {
            continue;
        }
        if !size_seen {
            size_seen = true;
            continue;
        }
        rows.push(
            t.split_whitespace()
                .map(|w| {
                    let (n, d) = w.split_once('/').unwrap_or((w, "1"));
                    Rational::from_decimal_ratio(n, d)
                        .unwrap_or_else(|| panic!("not a rational: {w}"))
                })
                .collect(),
        );
    }
    rows
}

fn key(row: &[Rational]) -> Vec<String> {
    primitive_integer_vector(row)
        .iter()
        .map(|x| x.to_string())
        .collect()
}

// ---------------------------------------------------------------------------------------
// verify

#[test]
fn verify_prints_table_and_summary_and_exits_0() {
    let o = run(&["verify"]);
    let out = stdout(&o);
    assert_eq!(
        o.status.code(),
        Some(0),
        "stdout:\n{out}\nstderr:\n{}",
        stderr(&o)
    );
    assert!(
        out.lines().next().unwrap_or("").starts_with("case"),
        "{out}"
    );
    assert!(out.contains("cube_3"), "{out}");
    let last = out.lines().last().unwrap_or("");
    assert!(
        last.starts_with("summary:") && last.contains(" 0 failed"),
        "{last}"
    );
}

#[test]
fn verify_json_has_the_documented_fields() {
    let o = run(&["verify", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    let cases = v["cases"].as_array().expect("cases array");
    assert!(cases.len() >= 30);
    let mut total = 0;
    for c in cases {
        assert!(c["name"].is_string());
        assert!(c["dimension"].as_u64().is_some());
        for ch in c["checks"].as_array().expect("checks array") {
            assert!(ch["identity"].is_string());
            assert!(ch["holds"].is_boolean());
            total += 1;
        }
    }
    let s = &v["summary"];
    assert_eq!(s["cases"].as_u64(), Some(cases.len() as u64));
    assert_eq!(s["checks"].as_u64(), Some(total));
    assert_eq!(s["failed"].as_u64(), Some(0));
}

// ---------------------------------------------------------------------------------------
// usage

#[test]
fn every_command_of_design_md_is_offered() {
    // DESIGN.md, "Command line": every command listed there is a subcommand in `--help`
    // (issue 9: nothing is offered before it works; issue 10 built check, golden, draw).
    let o = run(&["--help"]);
    assert!(o.status.success());
    let help = String::from_utf8_lossy(&o.stdout);
    for cmd in [
        "verify", "hull", "dual", "coords", "cone", "cdv", "check", "golden", "draw",
    ] {
        assert!(
            help.lines()
                .any(|l| l.trim_start().starts_with(&format!("{cmd} "))),
            "`{cmd}` missing from --help:
{help}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// hull

#[test]
fn hull_of_cube_ext_gives_its_6_facets() {
    let f = write_temp("cube.ext", CUBE_EXT);
    let o = run(&["hull", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("H-representation"), "{out}");
    // cdd rows `b −a…` of x_i ≤ 1 and −x_i ≤ 1
    let got: BTreeSet<Vec<String>> = cdd_rows(&out).iter().map(|r| key(r)).collect();
    let mut want = BTreeSet::new();
    for i in 0..3 {
        for s in [1i64, -1] {
            let mut row = vec![Rational::from_i64(1); 1];
            row.extend((0..3).map(|j| Rational::from_i64(if j == i { -s } else { 0 })));
            want.insert(key(&row));
        }
    }
    assert_eq!(got, want, "{out}");
}

#[test]
fn hull_of_cube_ine_gives_its_8_vertices_and_json_is_exact() {
    let ine = "H-representation
begin
6 4 rational
1 -1 0 0
1 1 0 0
1 0 -1 0
1 0 1 0
1 0 0 -1
1 0 0 1
end
";
    let f = write_temp("cube.ine", ine);
    let o = run(&["hull", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("V-representation"), "{out}");
    let got: BTreeSet<Vec<String>> = cdd_rows(&out)
        .iter()
        .map(|r| r.iter().map(|x| x.to_string()).collect())
        .collect();
    let mut want = BTreeSet::new();
    for m in 0..8 {
        let mut row = vec!["1".to_string()];
        row.extend((0..3).map(|i| if m >> i & 1 == 1 { "1" } else { "-1" }.to_string()));
        want.insert(row);
    }
    assert_eq!(got, want, "{out}");
    // the same through the V input and JSON output: 6 inequalities, all exact strings
    let f = write_temp("cube.ext", CUBE_EXT);
    let o = run(&["hull", f.to_str().unwrap(), "--out", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let rows = v["inequalities"].as_array().expect("inequalities");
    assert_eq!(rows.len(), 6);
    assert!(rows.iter().all(|r| r
        .as_array()
        .is_some_and(|r| r.len() == 4 && r.iter().all(|x| x.is_string()))));
}

#[test]
fn hull_bad_inputs_exit_2_naming_file_and_line() {
    // empty file
    let f = write_temp("empty.ext", "");
    assert_one_line_error(&run(&["hull", f.to_str().unwrap()]), &["empty.ext"]);

    // wrong column count: the row of line 7 has 3 entries, expected 4; rows may continue on
    // the next line (as cddlib reads them), so it is cut short by `end` on line 8
    let f = write_temp(
        "cols.ext",
        "V-representation\nbegin\n4 4 integer\n1 0 0 0\n1 1 0 0\n1 0 1 0\n1 0 1\nend\n",
    );
    assert_one_line_error(
        &run(&["hull", f.to_str().unwrap()]),
        &["cols.ext:8:", "from line 7"],
    );

    // duplicate point: line 8 repeats line 4
    let f = write_temp(
        "dup.ext",
        "V-representation\nbegin\n5 4 integer\n1 0 0 0\n1 1 0 0\n1 0 1 0\n1 0 0 1\n1 0 0 0\nend\n",
    );
    assert_one_line_error(&run(&["hull", f.to_str().unwrap()]), &["dup.ext:8:"]);

    // lower-dimensional: a square in the plane z = 0 of R^3 — affine dimension 2
    let f = write_temp(
        "flat.ext",
        "V-representation\nbegin\n4 4 integer\n1 0 0 0\n1 1 0 0\n1 1 1 0\n1 0 1 0\nend\n",
    );
    assert_one_line_error(
        &run(&["hull", f.to_str().unwrap()]),
        &["flat.ext", "dimension 2"],
    );

    // lineality, two ways: a `linearity` line, and rays r and −r
    let f = write_temp(
        "lin.ext",
        "V-representation\nlinearity 1 4\nbegin\n4 3 integer\n1 0 0\n1 1 0\n1 0 1\n0 1 1\nend\n",
    );
    assert_one_line_error(&run(&["hull", f.to_str().unwrap()]), &["lin.ext", "line"]);
    let f = write_temp(
        "pm.ext",
        "V-representation\nbegin\n5 3 integer\n1 0 0\n1 1 0\n1 0 1\n0 1 1\n0 -1 -1\nend\n",
    );
    assert_one_line_error(&run(&["hull", f.to_str().unwrap()]), &["pm.ext", "line"]);

    // NaN on line 5
    let f = write_temp(
        "nan.ext",
        "V-representation\nbegin\n3 3 real\n1 0 0\n1 NaN 0\n1 0 1\nend\n",
    );
    assert_one_line_error(&run(&["hull", f.to_str().unwrap()]), &["nan.ext:5:"]);

    // infeasible: x ≤ 0 and x ≥ 1 (and y bounded)
    let f = write_temp(
        "infeasible.ine",
        "H-representation\nbegin\n4 3 integer\n0 -1 0\n-1 1 0\n1 0 -1\n1 0 1\nend\n",
    );
    assert_one_line_error(
        &run(&["hull", f.to_str().unwrap()]),
        &["infeasible.ine", "empty"],
    );

    // a file that does not exist
    assert_one_line_error(
        &run(&["hull", "/nonexistent/nothere.ext"]),
        &["nothere.ext"],
    );
}
