//! Certified interval evaluation per point against the `f64` path and the exact route,
//! after the same per-polytope precomputation (issue 13, item 5): the pentagon of MATH.md,
//! the octahedron (non-simple vertices), the 24-cell (4D) and the 5-cube, at one interior
//! point each (as `benches/coords.rs`). Goals: interval within 4× of `f64` on the 24-cell,
//! and at least 5× faster than exact there.
//!
//! Before the timings it prints the enclosure width statistics of
//! `Wachspress::coordinates_interval` on 2 000 pseudo-random interior points of each
//! polytope (convex combinations of the vertices with weights in `(0, 1]`): the median and
//! the largest relative width `(hi − lo) / |mid|` over all coordinates, and the largest
//! absolute width.
//!
//! The `dual` group times the polar dual of the 24-cell: exact `polar_dual` against the
//! evaluation of its `DualPlan` (issue 13, the dual and the cone).
//!
//! Run with `nice cargo bench --bench interval`; send the ratios of the same run.

#[path = "common/cases.rs"]
mod cases;
use cases::{r, Case};

use criterion::{criterion_group, criterion_main, Criterion};
use polardual::dual::{polar_dual, DualPlan};
use polardual::wachspress::Options;
use polardual::{Polytope, Rational, Scalar};
use std::hint::black_box;
use std::time::Duration;

/// The cases of `benches/coords.rs` this bench times.
fn cases() -> Vec<Case> {
    const NAMES: [&str; 4] = ["pentagon", "octahedron", "cell24", "5-cube"];
    cases::cases()
        .into_iter()
        .filter(|(name, _, _)| NAMES.contains(name))
        .collect()
}

/// `n` interior points of the polytope with vertices `v`: `Σ λ_i v_i / Σ λ_i`, `λ_i` in
/// `(0, 1]` from a fixed LCG, as exact rationals (small denominators).
fn random_interior(v: &[Vec<Rational>], n: usize) -> Vec<Vec<Rational>> {
    let mut s: u64 = 2026;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 33) % 1000 + 1
    };
    (0..n)
        .map(|_| {
            let lam: Vec<Rational> = v.iter().map(|_| r(next() as i64, 1)).collect();
            let tot = lam.iter().fold(Rational::zero(), |a, l| a.add(l));
            (0..v[0].len())
                .map(|k| {
                    v.iter()
                        .zip(&lam)
                        .fold(Rational::zero(), |a, (vi, l)| a.add(&vi[k].mul(l)))
                        .div(&tot)
                })
                .collect()
        })
        .collect()
}

/// Prints the enclosure width statistics (see the module documentation).
fn widths() {
    for (name, v, _) in cases() {
        let w = Polytope::from_vertices(&v).unwrap().wachspress();
        let mut rel = Vec::new();
        let mut max_abs: f64 = 0.0;
        for x in random_interior(&v, 2000) {
            let c = w.coordinates_interval(&x, &Options::default()).unwrap();
            for b in &c.coordinates {
                max_abs = max_abs.max(b.width());
                rel.push(b.width() / b.mid().abs());
            }
        }
        rel.sort_by(f64::total_cmp);
        println!(
            "interval widths {name}: {} coordinates of 2000 interior points, relative width median {:.3e}, max {:.3e}; absolute max {:.3e}",
            rel.len(),
            rel[(rel.len() - 1) / 2],
            rel[rel.len() - 1],
            max_abs
        );
    }
}

fn per_point(c: &mut Criterion) {
    widths();
    let mut g = c.benchmark_group("interval");
    g.sample_size(20)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2));
    let opts = Options::default();
    for (name, v, x) in cases() {
        let w = Polytope::from_vertices(&v).unwrap().wachspress();
        // build the lazily enclosed terms before timing
        w.coordinates_interval(&x, &opts).unwrap();
        g.bench_function(format!("{name}/exact"), |b| {
            b.iter(|| w.coordinates(black_box(&x), &opts).unwrap())
        });
        g.bench_function(format!("{name}/f64"), |b| {
            b.iter(|| w.coordinates_f64(black_box(&x), &opts).unwrap())
        });
        g.bench_function(format!("{name}/interval"), |b| {
            b.iter(|| w.coordinates_interval(black_box(&x), &opts).unwrap())
        });
    }
    g.finish();
}

/// The `dual` group: the polar dual of the 24-cell at its interior point, exact
/// (`polar_dual`, the integer route: triangulations from the face lattice and fraction-free
/// determinants per call) against the evaluation of its [`DualPlan`] (combinatorics,
/// triangulations and orientations once, outside the timing) on intervals and on `f64`.
fn dual(c: &mut Criterion) {
    let mut g = c.benchmark_group("dual");
    g.sample_size(20)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2));
    for (name, v, x) in cases().into_iter().filter(|(n, _, _)| *n == "cell24") {
        let p = Polytope::from_vertices(&v).unwrap();
        let plan = DualPlan::new(&p).unwrap();
        plan.evaluate_interval(&x).unwrap(); // the enclosed constants, built once
        g.bench_function(format!("{name}/exact"), |b| {
            b.iter(|| polar_dual(&p, black_box(&x)).unwrap())
        });
        g.bench_function(format!("{name}/plan-exact"), |b| {
            b.iter(|| plan.evaluate_exact(black_box(&x)).unwrap())
        });
        g.bench_function(format!("{name}/plan-f64"), |b| {
            b.iter(|| plan.evaluate_f64(black_box(&x)).unwrap())
        });
        g.bench_function(format!("{name}/plan-interval"), |b| {
            b.iter(|| plan.evaluate_interval(black_box(&x)).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, per_point, dual);
criterion_main!(benches);
