//! Exact hull benchmarks on the files of `tests/data/hull/` (the same inputs that
//! `benches/compare/hull.sh` gives to cdd and lrs), plus random points on the 2-sphere
//! to show how the double description scales with n in 3D.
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

/// `n` distinct rational points on the unit 2-sphere, by the inverse stereographic
/// projection of grid points `(a, b)/97` (a small LCG picks them; deterministic).
fn sphere3(n: usize) -> Vec<Generator<Rational>> {
    let mut seen = std::collections::HashSet::new();
    let mut out = Vec::new();
    let mut s: u64 = 0x2545_f491_4f6c_dd1d;
    while out.len() < n {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let a = ((s >> 33) % 401) as i64 - 200;
        let b = ((s >> 13) % 401) as i64 - 200;
        if !seen.insert((a, b)) {
            continue;
        }
        let (qa, qb) = (Rational::from_ratio(a, 97), Rational::from_ratio(b, 97));
        let r2 = qa.mul(&qa).add(&qb.mul(&qb));
        let den = Rational::one().add(&r2);
        let two = Rational::from_i64(2);
        out.push(Generator::Point(vec![
            two.mul(&qa).div(&den),
            two.mul(&qb).div(&den),
            Rational::one().sub(&r2).div(&den),
        ]));
    }
    out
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

criterion_group!(benches, hull, face_lattice);
criterion_main!(benches);
