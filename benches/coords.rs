//! Wachspress evaluation per point, exact and `f64`, through the same generic code and the
//! same per-polytope precomputation: a pentagon (the CGAL reference pentagon), a 3D
//! polytope with non-simple vertices (the octahedron) and a 4D polytope (the 24-cell).
//!
//! Run with `cargo bench --bench coords`; BENCHMARKS.md records the exact/f64 ratio and
//! the f64 path against its `WideF64` route alone (`f64-wide`).

use criterion::{criterion_group, criterion_main, Criterion};
use polardual::wachspress::Options;
use polardual::{Polytope, Rational, Scalar};
use std::hint::black_box;
use std::time::Duration;

fn r(p: i64, q: i64) -> Rational {
    Rational::from_ratio(p, q)
}

/// A named polytope (its vertices) with an interior point.
type Case = (&'static str, Vec<Vec<Rational>>, Vec<Rational>);

fn cases() -> Vec<Case> {
    let pentagon = vec![
        vec![r(0, 1), r(0, 1)],
        vec![r(1, 1), r(0, 1)],
        vec![r(5, 4), r(3, 4)],
        vec![r(1, 2), r(3, 2)],
        vec![r(-1, 4), r(3, 4)],
    ];
    let mut octahedron = Vec::new();
    for k in 0..3 {
        for s in [1, -1] {
            let mut v = vec![r(0, 1); 3];
            v[k] = r(s, 1);
            octahedron.push(v);
        }
    }
    let mut cell24 = Vec::new();
    for i in 0..4 {
        for j in i + 1..4 {
            for si in [1, -1] {
                for sj in [1, -1] {
                    let mut v = vec![r(0, 1); 4];
                    v[i] = r(si, 1);
                    v[j] = r(sj, 1);
                    cell24.push(v);
                }
            }
        }
    }
    vec![
        ("pentagon", pentagon, vec![r(1, 2), r(1, 2)]),
        ("octahedron", octahedron, vec![r(1, 5), r(-1, 7), r(1, 3)]),
        ("cell24", cell24, vec![r(1, 5), r(-1, 7), r(1, 3), r(2, 9)]),
    ]
}

fn per_point(c: &mut Criterion) {
    let mut g = c.benchmark_group("coords");
    g.sample_size(20).measurement_time(Duration::from_secs(2));
    let opts = Options::default();
    for (name, v, x) in cases() {
        let w = Polytope::from_vertices(&v).unwrap().wachspress();
        g.bench_function(format!("{name}/exact"), |b| {
            b.iter(|| w.coordinates(black_box(&x), &opts).unwrap())
        });
        g.bench_function(format!("{name}/f64"), |b| {
            b.iter(|| w.coordinates_f64(black_box(&x), &opts).unwrap())
        });
        // the f64 path with its fast path (plain f64) disabled: the WideF64 route alone
        g.bench_function(format!("{name}/f64-wide"), |b| {
            b.iter(|| {
                w.coordinates_f64_route(black_box(&x), &opts, false)
                    .unwrap()
            })
        });
        let grad = Options {
            gradient: true,
            extend: false,
        };
        g.bench_function(format!("{name}/exact+gradient"), |b| {
            b.iter(|| w.coordinates(black_box(&x), &grad).unwrap())
        });
    }
    g.finish();
}

fn precompute(c: &mut Criterion) {
    let mut g = c.benchmark_group("wachspress_precompute");
    g.sample_size(20).measurement_time(Duration::from_secs(2));
    for (name, v, _) in cases() {
        let p = Polytope::from_vertices(&v).unwrap();
        g.bench_function(name, |b| b.iter(|| black_box(&p).wachspress()));
    }
    g.finish();
}

criterion_group!(benches, per_point, precompute);
criterion_main!(benches);
