//! Exact hull benchmarks on the files of `tests/data/hull/` (the same inputs that
//! `benches/compare/hull.sh` gives to cdd and lrs), plus random points on the 2-sphere
//! to show how the double description scales with n in 3D.
//!
//! Run with `cargo bench --bench hull`.

use criterion::{criterion_group, criterion_main, Criterion};
use polardual::io::read_file;
use polardual::{Generator, Polytope, Rational};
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
