//! Helpers shared by the end-to-end tests of the `polardual` binary.
#![allow(dead_code)]

use polardual::{Polytope, Rational, Scalar};
use proptest::test_runner::{Config as ProptestConfig, FileFailurePersistence};
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The binary under test.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_polardual"))
}

/// Runs the binary with `args`.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

static SEQ: AtomicUsize = AtomicUsize::new(0);

/// A fresh unique temp directory. Each test module compiles its own copy of this file (with
/// its own counter) into the one test binary, so the name carries the module's path too.
pub fn temp_dir() -> PathBuf {
    let n = SEQ.fetch_add(1, Ordering::SeqCst);
    let module = module_path!().replace("::", "-");
    let dir = std::env::temp_dir().join(format!(
        "polardual-test-{}-{module}-{n}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Writes `text` to a fresh file named `name`; returns its path as a string.
pub fn write_temp(name: &str, text: &str) -> String {
    let p = temp_dir().join(name);
    std::fs::write(&p, text).expect("write temp file");
    p.display().to_string()
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Asserts exit status 0 and parses stdout as JSON.
pub fn json_ok(o: &Output) -> Value {
    assert_eq!(o.status.code(), Some(0), "stderr: {}", stderr(o));
    serde_json::from_slice(&o.stdout).expect("stdout is JSON")
}

/// Asserts exit status 2 and exactly one stderr line `error: …` containing every needle
/// (case-insensitively).
pub fn assert_one_line_error(o: &Output, needles: &[&str]) {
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

/// A proptest config of `cases` cases (`PROPTEST_CASES` overrides it) whose failures are
/// persisted to `proptest-regressions/FILE`.
pub fn config(cases: u32, file: &'static str) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(file))),
        ..ProptestConfig::default()
    }
}

/// The integer `n` as a rational.
pub fn q(n: i64) -> Rational {
    Rational::from_i64(n)
}

/// The rational `n/d`.
pub fn qr(n: i64, d: i64) -> Rational {
    Rational::from_ratio(n, d)
}

/// The points translated so that their vertex centroid (an interior point of their
/// hull) is 0.
pub fn centred(points: &[Vec<Rational>]) -> Vec<Vec<Rational>> {
    let n = q(points.len() as i64);
    let c: Vec<Rational> = (0..points[0].len())
        .map(|k| points.iter().fold(q(0), |s, p| s.add(&p[k])).div(&n))
        .collect();
    points
        .iter()
        .map(|p| p.iter().zip(&c).map(|(a, b)| a.sub(b)).collect())
        .collect()
}

/// A vector of integers as rationals.
pub fn qv(v: &[i64]) -> Vec<Rational> {
    v.iter().map(|&x| q(x)).collect()
}

/// The cube [-1,1]^3 with the interior point (0,0,0) as row 3 (line 8).
pub const CUBE_REDUNDANT_EXT: &str = "V-representation
begin
9 4 integer
1 -1 -1 -1
1 -1 -1 1
1 -1 1 -1
1 0 0 0
1 -1 1 1
1 1 -1 -1
1 1 -1 1
1 1 1 -1
1 1 1 1
end
";

/// A deterministic generator of test data: the 64-bit linear congruential generator with
/// Knuth's MMIX constants, of which each draw keeps the top 53 bits of the state.
pub struct Lcg(pub u64);

impl Lcg {
    /// The next draw: the top 53 bits of the next state, in `0 .. 2^53`.
    pub fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 11
    }

    /// A multiple of `10^-6` in `(0, 1]`: `(k + 1) / 10^6` for the next draw `k` modulo
    /// `10^6`.
    pub fn unit_millionths(&mut self) -> f64 {
        (self.next() % 1_000_000 + 1) as f64 / 1_000_000.0
    }

    /// A multiple of `2^-53` in `[0, 1)`: the next draw divided by `2^53` (exact).
    pub fn unit_53_bits(&mut self) -> f64 {
        self.next() as f64 / (1u64 << 53) as f64
    }

    /// An integer in `0 .. n`: the next draw modulo `n` (`n ≥ 1`).
    pub fn below(&mut self, n: u64) -> i64 {
        (self.next() % n) as i64
    }
}

/// The strictly convex lattice `n`-gon of `benches/compare/gen.py polygon` (`n` even): the
/// `n / 2` shortest primitive integer directions of the upper half-plane and their
/// negatives, sorted by angle, summed (distinct directions: every partial sum is a
/// vertex). Its Wachspress values exceed `2^128` from 20 vertices on.
pub fn lattice_polygon(n: usize) -> Polytope<Rational> {
    let gcd = |mut a: i64, mut b: i64| {
        (a, b) = (a.abs(), b.abs());
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let mut dirs: Vec<(i64, i64)> = Vec::new();
    for a in -20i64..=20 {
        for b in 0i64..=20 {
            if gcd(a, b) == 1 && (b > 0 || a > 0) {
                dirs.push((a, b));
            }
        }
    }
    dirs.sort_by_key(|&(a, b)| (a * a + b * b, a, b));
    dirs.truncate(n / 2);
    let neg: Vec<(i64, i64)> = dirs.iter().map(|&(a, b)| (-a, -b)).collect();
    dirs.extend(neg);
    dirs.sort_by(|p, q| {
        (p.1 as f64)
            .atan2(p.0 as f64)
            .total_cmp(&(q.1 as f64).atan2(q.0 as f64))
    });
    let (mut x, mut y) = (0i64, 0i64);
    let vs: Vec<Vec<Rational>> = dirs
        .iter()
        .map(|&(a, b)| {
            x += a;
            y += b;
            vec![q(x), q(y)]
        })
        .collect();
    let p = Polytope::from_vertices(&vs).unwrap();
    assert_eq!(p.vertices().len(), n);
    p
}
