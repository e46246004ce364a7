//! `coords --interval[=exact-fallback]` from the command line.
//!
//! Provenance: the pentagon's coordinates 1/4, 1/4, 1/6, 1/6, 1/6 are from MATH.md (CGAL's
//! documentation and tests); near the pole the exact values are those of the exact route
//! (`coords --extend --json`, exact `"p/q"` strings), an independent evaluation in
//! integers. Every containment is checked exactly on rationals.

use polardual::{Rational, Scalar};
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polardual"))
}

/// A fresh directory for this test's files.
fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("polardual-interval-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

const PENTAGON: &str =
    "V-representation\nbegin\n5 3 rational\n1 0 0\n1 1 0\n1 5/4 3/4\n1 1/2 3/2\n1 -1/4 3/4\nend\n";
/// (0,0), (2,0), (1,1), (0,1): the exterior extension has its pole on the line y = 2
/// (the adjoint vanishes on the line through (0, 2), where the left and right edge lines
/// meet, parallel to the bottom and top edges).
const TRAPEZOID: &str = "V-representation\nbegin\n4 3 integer\n1 0 0\n1 2 0\n1 1 1\n1 0 1\nend\n";

fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

fn q(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

/// The bounds of one enclosure, as exact rationals.
type Bounds = (Rational, Rational);

/// One `[lo,hi]` token of the text output, parsed by Rust's correctly rounded `f64`
/// parser (the JSON reader of the tests is not guaranteed to round correctly).
fn pair(t: &str) -> (Rational, Rational) {
    let (lo, hi) = t
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .and_then(|t| t.split_once(','))
        .unwrap_or_else(|| panic!("not an interval: {t}"));
    let r = |x: &str| Rational::from_f64(x.parse().unwrap()).unwrap();
    (r(lo), r(hi))
}

/// The coordinate enclosures and the gradient enclosures (one vector per coordinate) of
/// a text line of `coords --interval`.
fn text_line(line: &str) -> (Vec<Bounds>, Vec<Vec<Bounds>>) {
    let mut coords = Vec::new();
    let mut grads = Vec::new();
    let mut in_grads = false;
    for t in line.split(' ').skip(1) {
        match t {
            "gradients" => in_grads = true,
            "width" => break,
            "none" if in_grads => {}
            _ if in_grads => {
                let inner = t.strip_prefix('[').unwrap().strip_suffix(']').unwrap();
                grads.push(
                    inner
                        .split("],[")
                        .map(|g| pair(&format!("[{g}]")))
                        .collect(),
                );
            }
            _ => coords.push(pair(t)),
        }
    }
    (coords, grads)
}

/// The `[[lo, hi], …]` array after `"key": ` in raw JSON text (the first occurrence).
fn raw_intervals(raw: &str, key: &str) -> Vec<(Rational, Rational)> {
    let start = raw.find(&format!("\"{key}\": [[")).unwrap() + key.len() + 4;
    let end = start + raw[start..].find("]]").unwrap() + 2;
    let inner = &raw[start + 1..end - 1];
    inner
        .split("],[")
        .map(|t| {
            let t = t.trim_start_matches('[').trim_end_matches(']');
            pair(&format!("[{t}]"))
        })
        .collect()
}

fn exact(s: &Value) -> Rational {
    polardual::io::parse_number(s.as_str().unwrap()).unwrap()
}

#[test]
fn pentagon_text_and_json() {
    let d = dir("pentagon");
    let f = d.join("p.ext");
    std::fs::write(&f, PENTAGON).unwrap();
    let f = f.to_str().unwrap();
    let expected = [q(1, 4), q(1, 4), q(1, 6), q(1, 6), q(1, 6)];
    let out = run(&["coords", f, "--at", "1/2,1/2", "--interval", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let p = &v["points"][0];
    assert_eq!(p["location"], "interior");
    assert_eq!(p["exact"], false);
    // the bounds read from the raw text by Rust's correctly rounded parser
    let raw = String::from_utf8(out.stdout.clone()).unwrap();
    let iv = raw_intervals(&raw, "intervals");
    assert_eq!(iv.len(), 5);
    let mut widest: f64 = 0.0;
    for ((lo, hi), e) in iv.iter().zip(&expected) {
        assert!(lo <= e && e <= hi, "[{lo}, {hi}] does not contain {e}");
        widest = widest.max(hi.to_f64() - lo.to_f64());
    }
    let mw = p["max_width"].as_f64().unwrap();
    assert!(mw >= widest && mw < 1e-14, "{mw}");
    assert_eq!(raw_intervals(&raw, "weight_intervals").len(), 5);
    // text: one line, location then five [lo,hi] tokens and the width
    let out = run(&["coords", f, "--at", "1/2,1/2", "--interval"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let line = text.lines().find(|l| !l.starts_with('#')).unwrap();
    let tok: Vec<&str> = line.split(' ').collect();
    assert_eq!(tok[0], "interior");
    assert_eq!(tok[6], "width");
    let (c, _) = text_line(line);
    for ((lo, hi), e) in c.iter().zip(&expected) {
        assert!(lo <= e && e <= hi, "[{lo}, {hi}] vs {e}");
    }
}

#[test]
fn batches_and_threads_agree() {
    // the same enclosures for one point at a time and for a batch on 1 or 2 threads
    let d = dir("batch");
    let f = d.join("p.ext");
    std::fs::write(&f, PENTAGON).unwrap();
    let pts = d.join("pts.txt");
    std::fs::write(&pts, "1/2 1/2\n1/3 1/4\n0 0\n1/2 0\n3 3\n").unwrap();
    let (f, pts) = (f.to_str().unwrap(), pts.to_str().unwrap());
    let args = |t: &'static str| {
        vec![
            "coords",
            f,
            "--points",
            pts,
            "--interval",
            "--extend",
            "--gradient",
            "--json",
            "--threads",
            t,
        ]
    };
    let one = run(&args("1"));
    let two = run(&args("2"));
    assert!(
        one.status.success(),
        "{}",
        String::from_utf8_lossy(&one.stderr)
    );
    assert_eq!(one.stdout, two.stdout);
    let v: Value = serde_json::from_slice(&one.stdout).unwrap();
    let locs: Vec<&str> = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["location"].as_str().unwrap())
        .collect();
    assert_eq!(
        locs,
        ["interior", "interior", "vertex", "boundary", "exterior"]
    );
    // the exact route's values at every point lie in the enclosures (text output)
    let ex = run(&[
        "coords",
        f,
        "--points",
        pts,
        "--extend",
        "--gradient",
        "--json",
    ]);
    let ev: Value = serde_json::from_slice(&ex.stdout).unwrap();
    let text = run(&[
        "coords",
        f,
        "--points",
        pts,
        "--interval",
        "--extend",
        "--gradient",
    ]);
    let text = String::from_utf8(text.stdout).unwrap();
    let lines: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(lines.len(), 5);
    for (line, e) in lines.iter().zip(ev["points"].as_array().unwrap()) {
        let (c, g) = text_line(line);
        for ((lo, hi), x) in c.iter().zip(e["coordinates"].as_array().unwrap()) {
            let x = exact(x);
            assert!(*lo <= x && x <= *hi, "{line}: {x}");
        }
        if let Some(eg) = e["gradients"].as_array() {
            for (gv, iv) in eg.iter().zip(&g) {
                for (x, (lo, hi)) in gv.as_array().unwrap().iter().zip(iv) {
                    let x = exact(x);
                    assert!(*lo <= x && x <= *hi, "{line}: {x}");
                }
            }
        } else {
            assert!(g.is_empty());
        }
    }
}

#[test]
fn exact_fallback_near_a_pole() {
    let d = dir("pole");
    let f = d.join("t.ext");
    std::fs::write(&f, TRAPEZOID).unwrap();
    let f = f.to_str().unwrap();
    // 10^-12 above the pole line y = 2
    let at = "1/2,2.000000000001";
    let plain = run(&["coords", f, "--at", at, "--extend", "--interval", "--json"]);
    assert!(plain.status.success());
    let pv: Value = serde_json::from_slice(&plain.stdout).unwrap();
    let p = &pv["points"][0];
    assert_eq!(p["exact"], false);
    let ex = run(&["coords", f, "--at", at, "--extend", "--json"]);
    let ev: Value = serde_json::from_slice(&ex.stdout).unwrap();
    let exact_c: Vec<Rational> = ev["points"][0]["coordinates"]
        .as_array()
        .unwrap()
        .iter()
        .map(exact)
        .collect();
    // plain: still enclosures, but wider than 2^-20 relative (not useful)
    let mag = exact_c.iter().map(|e| e.to_f64().abs()).fold(1.0, f64::max);
    assert!(p["max_width"].as_f64().unwrap() > mag / (1 << 20) as f64);
    let text = |mode: &str| {
        let out = run(&["coords", f, "--at", at, "--extend", mode]);
        assert!(out.status.success());
        let t = String::from_utf8(out.stdout).unwrap();
        t.lines().find(|l| !l.starts_with('#')).unwrap().to_string()
    };
    let line = text("--interval");
    assert!(!line.ends_with(" exact"));
    for ((lo, hi), e) in text_line(&line).0.iter().zip(&exact_c) {
        assert!(lo <= e && e <= hi, "{line}: {e}");
    }
    // exact-fallback: flagged, and each enclosure is the exact value's two neighbours
    let fb = run(&[
        "coords",
        f,
        "--at",
        at,
        "--extend",
        "--interval=exact-fallback",
        "--json",
    ]);
    assert!(fb.status.success());
    let fv: Value = serde_json::from_slice(&fb.stdout).unwrap();
    assert_eq!(fv["points"][0]["exact"], true);
    let line = text("--interval=exact-fallback");
    assert!(line.ends_with(" exact"), "{line}");
    for ((lo, hi), e) in text_line(&line).0.iter().zip(&exact_c) {
        assert!(lo <= e && e <= hi, "{line}: {e}");
        let (l, h) = (lo.to_f64(), hi.to_f64());
        assert!(l == h || l.next_up() == h, "{line}: not tight");
    }
    // far from the pole the fallback is not taken
    let far = run(&[
        "coords",
        f,
        "--at",
        "1/2,5",
        "--extend",
        "--interval=exact-fallback",
    ]);
    let text = String::from_utf8(far.stdout).unwrap();
    assert!(!text.trim_end().ends_with(" exact"), "{text}");
    // on the pole: the exact error, exit 2, one error line
    let pole = run(&["coords", f, "--at", "1/2,2", "--extend", "--interval"]);
    assert_eq!(pole.status.code(), Some(2));
    let err = String::from_utf8(pole.stderr).unwrap();
    assert_eq!(err.lines().count(), 1);
    assert!(err.starts_with("error: ") && err.contains("pole"), "{err}");
}

#[test]
fn usage_errors_exit_2() {
    let d = dir("usage");
    let f = d.join("p.ext");
    std::fs::write(&f, PENTAGON).unwrap();
    let f = f.to_str().unwrap();
    for args in [
        vec!["coords", f, "--at", "1/2,1/2", "--interval", "--f64"],
        vec!["coords", f, "--at", "1/2,1/2", "--interval=bogus"],
        vec!["coords", f, "--at", "3,3", "--interval"],
    ] {
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.starts_with("error:"), "{args:?}: {err}");
    }
}
