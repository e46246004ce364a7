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
    let mut cube = Vec::new();
    for m in 0..8 {
        cube.push(
            (0..3)
                .map(|k| r(if m >> k & 1 == 1 { 1 } else { -1 }, 1))
                .collect(),
        );
    }
    let mut cube5 = Vec::new();
    for m in 0..32 {
        cube5.push(
            (0..5)
                .map(|k| r(if m >> k & 1 == 1 { 1 } else { -1 }, 1))
                .collect(),
        );
    }
    // the truncated octahedron: every permutation of (0, ±1, ±2)
    let mut trunc = Vec::new();
    for perm in [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ] {
        for s1 in [1, -1] {
            for s2 in [1, -1] {
                let base = [0, s1, 2 * s2];
                trunc.push(perm.iter().map(|&i| r(base[i], 1)).collect());
            }
        }
    }
    vec![
        ("pentagon", pentagon, vec![r(1, 2), r(1, 2)]),
        ("20-gon", circle(20), vec![r(1, 7), r(-1, 5)]),
        ("100-gon", circle(100), vec![r(1, 7), r(-1, 5)]),
        ("cube", cube, vec![r(1, 5), r(-1, 7), r(1, 3)]),
        ("octahedron", octahedron, vec![r(1, 5), r(-1, 7), r(1, 3)]),
        ("trunc-octahedron", trunc, vec![r(1, 5), r(-1, 7), r(1, 3)]),
        ("cell24", cell24, vec![r(1, 5), r(-1, 7), r(1, 3), r(2, 9)]),
        (
            "5-cube",
            cube5,
            vec![r(1, 5), r(-1, 7), r(1, 3), r(2, 9), r(-1, 11)],
        ),
    ]
}

/// `n` rational points on the unit circle, `((1 − t²)/(1 + t²), 2t/(1 + t²))` for
/// `t = (k − n/2)/(n/4)`, `k = 0..n` (distinct `t`, so a convex `n`-gon).
fn circle(n: i64) -> Vec<Vec<Rational>> {
    (0..n)
        .map(|k| {
            let (a, b) = (4 * k - 2 * n, n); // t = a/b
            let den = a * a + b * b;
            vec![r(b * b - a * a, den), r(2 * a * b, den)]
        })
        .collect()
}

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
