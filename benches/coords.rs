//! Wachspress evaluation per point, after the same per-polytope precomputation: the exact
//! route (`exact`: integers, i128 or big, MATH.md "Fast exact evaluation"), the generic
//! exact route it replaced (`exact-generic`: the closed form in the rational type, every
//! operation reduced), and the `f64` path, each without and with gradients. Cases: the
//! CGAL reference pentagon, a 20-gon and a 100-gon (rational points on the unit circle),
//! the cube, the octahedron (non-simple vertices), the truncated octahedron (a
//! small-integer 3D polytope), the 24-cell (4D) and the 5-cube.
//!
//! Run with `cargo bench --bench coords`; BENCHMARKS.md records the ratios of the routes
//! in the same run, and the f64 path against its `WideF64` route alone (`f64-wide`).

#[path = "common/cases.rs"]
mod cases;
use cases::cases;

use criterion::{criterion_group, criterion_main, Criterion};
use polardual::wachspress::Options;
use polardual::Polytope;
use std::hint::black_box;
use std::time::Duration;

fn per_point(c: &mut Criterion) {
    let mut g = c.benchmark_group("coords");
    g.sample_size(20)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2));
    for (name, v, x) in cases() {
        let w = Polytope::from_vertices(&v).unwrap().wachspress();
        for gradient in [false, true] {
            let opts = Options {
                gradient,
                extend: false,
            };
            let tag = if gradient { "+gradient" } else { "" };
            g.bench_function(format!("{name}/exact{tag}"), |b| {
                b.iter(|| w.coordinates(black_box(&x), &opts).unwrap())
            });
            g.bench_function(format!("{name}/exact-generic{tag}"), |b| {
                b.iter(|| w.coordinates_generic(black_box(&x), &opts).unwrap())
            });
            g.bench_function(format!("{name}/f64{tag}"), |b| {
                b.iter(|| w.coordinates_f64(black_box(&x), &opts).unwrap())
            });
        }
        // the f64 path with its fast path (plain f64) disabled: the WideF64 route alone
        let opts = Options::default();
        g.bench_function(format!("{name}/f64-wide"), |b| {
            b.iter(|| {
                w.coordinates_f64_route(black_box(&x), &opts, false)
                    .unwrap()
            })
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
