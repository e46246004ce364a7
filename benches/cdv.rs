//! Colin de Verdière matrices on hulls of rational points on the 2-sphere
//! (`common/sphere.rs`): the matrix by the cone construction (the 3D closed form in
//! integers, and the general route through the polar dual of every vertex's cone) against
//! Lovász's closed formula on the same polytope (the baseline: one rational division per
//! edge), the exact checks against the same baseline, and the certified inertia: the exact sparse `L D Lᵀ`
//! (baseline) against the Schur certificate (`linalg::schur`) on the same matrix, plus the
//! Schur certificate alone at 1 000 vertices.
//!
//! Run with `cargo bench --bench cdv`. The one-shot scaling table up to 10 000 vertices is
//! `cargo run --release --example cdv_scaling` (see BENCHMARKS.md).

use criterion::{criterion_group, criterion_main, Criterion};
use polardual::cdv::{cdv_matrix_by_polar_duals, lovasz_weights, CdvLimits};
use polardual::Polytope;
use std::hint::black_box;
use std::time::Duration;

#[path = "common/sphere.rs"]
mod sphere;
use sphere::sphere3;

fn cdv(c: &mut Criterion) {
    let mut g = c.benchmark_group("cdv");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    for n in [100usize, 1000] {
        let p = Polytope::from_generators(&sphere3(n)).expect("sphere points span R^3");
        g.bench_function(format!("matrix_cone_sphere3_{n}"), |b| {
            b.iter(|| black_box(p.cdv_matrix().expect("0 is interior")))
        });
        g.bench_function(format!("matrix_polar_duals_sphere3_{n}"), |b| {
            b.iter(|| {
                black_box(
                    cdv_matrix_by_polar_duals(&p, &CdvLimits::default()).expect("0 is interior"),
                )
            })
        });
        g.bench_function(format!("matrix_lovasz_sphere3_{n}"), |b| {
            b.iter(|| black_box(lovasz_weights(&p).expect("0 is interior")))
        });
        let m = p.cdv_matrix().expect("0 is interior");
        g.bench_function(format!("checks_sphere3_{n}"), |b| {
            b.iter(|| black_box(m.checks().all_hold()))
        });
    }
    for n in [100usize, 200] {
        let p = Polytope::from_generators(&sphere3(n)).expect("sphere points span R^3");
        let m = p.cdv_matrix().expect("0 is interior");
        g.bench_function(format!("inertia_sphere3_{n}"), |b| {
            b.iter(|| black_box(m.inertia().expect("M is symmetric")))
        });
        g.bench_function(format!("schur_inertia_sphere3_{n}"), |b| {
            b.iter(|| black_box(m.schur_inertia().expect("a Schur certificate")))
        });
    }
    let p = Polytope::from_generators(&sphere3(1000)).expect("sphere points span R^3");
    let m = p.cdv_matrix().expect("0 is interior");
    g.bench_function("schur_inertia_sphere3_1000", |b| {
        b.iter(|| black_box(m.schur_inertia().expect("a Schur certificate")))
    });
    g.finish();
}

criterion_group!(benches, cdv);
criterion_main!(benches);
