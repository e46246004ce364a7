//! Exact hull benchmarks on the files of `tests/data/hull/` (the same inputs that
//! `benches/compare/hull.sh` gives to cdd and lrs), plus random points on the 2-sphere
//! to show how the double description scales with n in 3D, and rational points on the
//! unit circle for the `O(n log n)` monotone chain in 2D.
//!
//! Run with `cargo bench --bench hull`.

use criterion::{criterion_group, criterion_main, Criterion};
use polardual::io::read_file;
use polardual::{Generator, Polytope, Rational, Scalar};
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

fn load(name: &str) -> Vec<Generator<Rational>> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/hull")
        .join(name);
    read_file::<Rational>(&path)
        .expect("bench input parses")
        .into_generators()
        .expect("a V-representation")
}

#[path = "common/sphere.rs"]
mod sphere;
use sphere::sphere3;

/// `n` distinct rational points `((1 − t²)/(1 + t²), 2t/(1 + t²))` of the unit circle,
/// `t = (2i + 1 − n)/(n + 7)` (all of them vertices).
fn circle(n: i64) -> Vec<Generator<Rational>> {
    let one = Rational::one();
    (0..n)
        .map(|i| {
            let t = Rational::from_i64(2 * i + 1 - n).div(&Rational::from_i64(n + 7));
            let t2 = t.mul(&t);
            let den = one.add(&t2);
            Generator::Point(vec![one.sub(&t2).div(&den), t.add(&t).div(&den)])
        })
        .collect()
}

fn hull(c: &mut Criterion) {
    let mut g = c.benchmark_group("hull");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for name in [
        "cube6.ext",
        "cross6.ext",
        "cell24.ext",
        "cyclic_12_4.ext",
        "cyclic_30_6.ext",
        "sphere4_100.ext",
    ] {
        let rows = load(name);
        g.bench_function(name, |b| {
            b.iter(|| Polytope::from_generators(black_box(&rows)).unwrap())
        });
    }
    for n in [1000, 10000] {
        let rows = circle(n);
        g.bench_function(format!("circle_{n}"), |b| {
            b.iter(|| Polytope::from_generators(black_box(&rows)).unwrap())
        });
    }
    for n in [100, 300, 1000] {
        let rows = sphere3(n);
        g.bench_function(format!("sphere3_{n}"), |b| {
            b.iter(|| Polytope::from_generators(black_box(&rows)).unwrap())
        });
    }
    g.finish();
}

fn face_lattice(c: &mut Criterion) {
    let mut g = c.benchmark_group("face_lattice");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for name in ["cube6.ext", "cyclic_30_6.ext", "sphere4_100.ext"] {
        let p = Polytope::from_generators(&load(name)).unwrap();
        g.bench_function(name, |b| b.iter(|| black_box(&p).f_vector()));
    }
    g.finish();
}

/// `n` distinct rational points of the cube `[−1, 1]^3` with denominator 10^6 (a fixed
/// LCG; few are vertices).
fn cube3(n: usize) -> Vec<Generator<Rational>> {
    let mut seen = std::collections::HashSet::new();
    let mut out = Vec::new();
    let mut s: u64 = 12345;
    while out.len() < n {
        let mut v = [0i64; 3];
        for x in &mut v {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            *x = ((s >> 20) % 2_000_001) as i64 - 1_000_000;
        }
        if seen.insert(v) {
            out.push(Generator::Point(
                v.iter()
                    .map(|&x| Rational::from_ratio(x, 1_000_000))
                    .collect(),
            ));
        }
    }
    out
}

/// The two V→H routes in the same run: the randomized incremental hull against the
/// double description (the double description only where it takes below about a second
/// per run).
fn routes(c: &mut Criterion) {
    use polardual::polytope::{HullAlgorithm, Limits};
    use polardual::progress::Progress;
    let build = |rows: &[Generator<Rational>], algorithm| {
        let limits = Limits {
            algorithm,
            ..Limits::default()
        };
        Polytope::from_generators_with(rows, &limits, &Progress::none()).unwrap()
    };
    let mut g = c.benchmark_group("routes");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    let mut inputs: Vec<(String, Vec<Generator<Rational>>, bool)> = Vec::new();
    for name in [
        "cube6.ext",
        "cross6.ext",
        "cell24.ext",
        "cyclic_12_4.ext",
        "cyclic_30_6.ext",
        "sphere4_100.ext",
    ] {
        inputs.push((name.to_string(), load(name), true));
    }
    // (100 000 sphere points take seconds per run here: timed with the release CLI
    // instead, see BENCHMARKS.md)
    for n in [1000, 10000] {
        inputs.push((format!("sphere3_{n}"), sphere3(n), n <= 1000));
    }
    for n in [1000, 10000, 100000] {
        inputs.push((format!("cube3_{n}"), cube3(n), n <= 10000));
    }
    for (name, rows, with_dd) in &inputs {
        g.bench_function(format!("{name}/incremental"), |b| {
            b.iter(|| build(black_box(rows), HullAlgorithm::Incremental))
        });
        if *with_dd {
            g.bench_function(format!("{name}/dd"), |b| {
                b.iter(|| build(black_box(rows), HullAlgorithm::Dd))
            });
        }
    }
    g.finish();
}

/// `HullAlgorithm::Auto` in 4–8D against both routes, same run: the route decision made
/// before the work (the 7- and 8-cube: crowded, straight to the double description; it
/// used to spend a budgeted incremental trial first) and the double description's
/// adjacency test on cyclic polytopes, the points `(t, t², …, t^d)`, `t = 1..n` (C(60,4)
/// now takes the incremental hull).
fn auto_hd(c: &mut Criterion) {
    use polardual::polytope::{HullAlgorithm, Limits};
    use polardual::progress::Progress;
    let build = |rows: &[Generator<Rational>], algorithm| {
        let limits = Limits {
            algorithm,
            ..Limits::default()
        };
        Polytope::from_generators_with(rows, &limits, &Progress::none()).unwrap()
    };
    let cube = |d: u32| -> Vec<Generator<Rational>> {
        (0..1u32 << d)
            .map(|m| {
                Generator::Point(
                    (0..d)
                        .map(|k| Rational::from_i64(if m >> k & 1 == 1 { 1 } else { -1 }))
                        .collect(),
                )
            })
            .collect()
    };
    let cyclic = |n: i64, d: u32| -> Vec<Generator<Rational>> {
        (1..=n)
            .map(|t| Generator::Point((1..=d).map(|k| Rational::from_i64(t.pow(k))).collect()))
            .collect()
    };
    let mut g = c.benchmark_group("auto_hd");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    let inputs = [
        ("cube7".to_string(), cube(7)),
        ("cube8".to_string(), cube(8)),
        ("cyclic_60_4".to_string(), cyclic(60, 4)),
        ("cyclic_20_6".to_string(), cyclic(20, 6)),
        ("cyclic_18_8".to_string(), cyclic(18, 8)),
    ];
    for (name, rows) in &inputs {
        for (route, a) in [
            ("auto", HullAlgorithm::Auto),
            ("dd", HullAlgorithm::Dd),
            ("incremental", HullAlgorithm::Incremental),
        ] {
            g.bench_function(format!("{name}/{route}"), |b| {
                b.iter(|| build(black_box(rows), a))
            });
        }
    }
    g.finish();
}

criterion_group!(benches, hull, face_lattice, routes, auto_hd);
criterion_main!(benches);
