//! The binary: one line per file, exit status 0 / 1 / 2.

use std::path::PathBuf;
use std::process::Command;

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("polardual-checker-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(name: &str, text: &str) -> String {
    let p = dir().join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

fn run(files: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_polardual-checker"))
        .args(files)
        .output()
        .unwrap();
    (
        o.status.code().unwrap(),
        String::from_utf8(o.stdout).unwrap(),
        String::from_utf8(o.stderr).unwrap(),
    )
}

// 2D closed form (see src/cone.rs): (1/2)(1,0) + 1·(0,1) = (1/2)(1,2)
const CONE_OK: &str =
    r#"{"rays": [["1","0"],["0","1"]], "vector": ["1","2"], "mu": ["1/2","1"], "omega": "1/2"}"#;
const CONE_BAD: &str =
    r#"{"rays": [["1","0"],["0","1"]], "vector": ["1","2"], "mu": ["1/2","2"], "omega": "1/2"}"#;
// [[0,1],[1,0]] = L D Lᵀ, L = I, D one 2×2 block; eigenvalues ±1; d = 0: CdV pattern (1,0,1)
const CERT_OK: &str = r#"{"format": "polardual-cdv-certificate-1", "dimension": 0, "n": 2,
  "matrix": [[0, 1, "1"], [1, 0, "1"]], "permutation": [0, 1], "l": [],
  "d": [{"start": 0, "entries": ["0", "1", "0"]}],
  "inertia": {"positive": 1, "zero": 0, "negative": 1}}"#;

// M = [[-2,1,0],[1,2,1],[0,1,-2]], d = 0, interior {0, 2} (K = 2I, x = (1, 1), K x = 2),
// separator {1}: the exact solve is Y = (1/2, 1/2) and C = 2 + 1 = 3 > 0, inertia
// (1, 0, 2). Here Y = (1/2, 1/4): E = K Y − M[T,S] = (0, −1/2), h = 1/2, g = 2, ν = 2, so
// tau_solve ≥ 1/2; C_a = 2 + 1/2 + 1/4 = 11/4 = C_r. SCHUR_BAD claims tau_solve = 1/3.
const SCHUR_OK: &str = r#"{"format": "polardual-cdv-schur-certificate-1", "dimension": 0, "n": 3,
  "vertices": [[], [], []],
  "matrix": [[0, 0, "-2"], [0, 1, "1"], [1, 0, "1"], [1, 1, "2"], [1, 2, "1"], [2, 1, "1"], [2, 2, "-2"]],
  "kernel_rows": [], "separator": [1], "interior": [0, 2],
  "x": ["1", "1"], "y": [["1/2"], ["1/4"]], "schur": [["11/4"]],
  "tau_solve": "1/2", "tau_round": "0", "shift": "1/2",
  "inertia": {"positive": 1, "zero": 0, "negative": 2}}"#;

#[test]
fn schur_certificates_check_out_or_fail() {
    let good = write("s.json", SCHUR_OK);
    let bad = write(
        "t.json",
        &SCHUR_OK.replace(r#""tau_solve": "1/2""#, r#""tau_solve": "1/3""#),
    );
    let (code, out, err) = run(&[&good]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.starts_with(&format!("{good}: ok: CdV Schur certificate")),
        "{out}"
    );
    let (code, out, _) = run(&[&good, &bad]);
    assert_eq!(code, 1);
    assert!(
        out.contains(&format!("{bad}: FAILED: solve bound fails")),
        "{out}"
    );
    let malformed = write(
        "u.json",
        &SCHUR_OK.replace(r#""shift": "1/2""#, r#""shift": 0.5"#),
    );
    let (code, _, err) = run(&[&bad, &malformed]);
    assert_eq!(code, 2);
    assert!(
        err.starts_with(&format!("error: {malformed}: shift: JSON number")),
        "{err}"
    );
}

#[test]
fn all_ok_exits_0_one_line_each() {
    let a = write("a.json", CONE_OK);
    let b = write("b.json", CERT_OK);
    let (code, out, err) = run(&[&a, &b]);
    assert_eq!(code, 0, "{out}{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 2);
    assert!(lines[0].starts_with(&format!("{a}: ok: ")));
    assert!(lines[1].starts_with(&format!("{b}: ok: ")));
    assert!(err.is_empty());
}

#[test]
fn a_failed_check_exits_1() {
    let a = write("c.json", CONE_OK);
    let b = write("d.json", CONE_BAD);
    let (code, out, _) = run(&[&a, &b]);
    assert_eq!(code, 1);
    assert!(out.contains(&format!("{b}: FAILED: ")), "{out}");
}

#[test]
fn malformed_or_unreadable_exits_2_with_an_error_line() {
    let bad = write("e.json", CONE_BAD);
    let float = write(
        "f.json",
        r#"{"rays": [[1,0]], "vector": [1,0], "mu": [1], "omega": 1}"#,
    );
    let (code, _, err) = run(&[&bad, &float]);
    assert_eq!(code, 2);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with(&format!("error: {float}: ")) && err.contains("JSON number"),
        "{err}"
    );
    let missing = dir()
        .join("no-such-file.json")
        .to_string_lossy()
        .into_owned();
    let (code, _, err) = run(&[&missing]);
    assert_eq!(code, 2);
    assert!(
        err.starts_with(&format!("error: {missing}: cannot read")),
        "{err}"
    );
    let truncated = write("g.json", r#"{"points": [{"x": ["#);
    let (code, _, err) = run(&[&truncated]);
    assert_eq!(code, 2);
    assert!(err.contains("invalid JSON"), "{err}");
    let (code, _, err) = run(&[]);
    assert_eq!(code, 2);
    assert!(err.starts_with("error: usage"));
}

#[test]
fn a_closed_or_full_standard_output_never_panics() {
    let ok = write("cone_ok_out.json", CONE_OK);
    let bad = write("cone_bad_out.json", CONE_BAD);
    // /dev/full: the write fails with ENOSPC; one error line, exit 2 (not a panic, 101)
    let full = std::fs::File::create("/dev/full").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_polardual-checker"))
        .args([&ok, &bad])
        .stdout(full)
        .output()
        .unwrap();
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.starts_with("error: standard output:"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // a pipe closed before the first line: every file is still checked, and the status
    // says a check failed (CONE_BAD's mu_2 = 2 breaks Σ mu_j r_j = omega v)
    let mut child = Command::new(env!("CARGO_BIN_EXE_polardual-checker"))
        .args([&ok, &bad])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}
