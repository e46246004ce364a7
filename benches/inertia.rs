//! Exact inertia benchmarks: [`inertia_certificate`] and [`InertiaCertificate::verify`] on
//! the negated weighted Laplacian of a triangulated `r × r` grid (planar, interior degree
//! 6) with random weights `p/d`, `p, d ∈ 1..=9` — the sparsity of a Colin de Verdière
//! matrix of a 3-polytope. Inertia `(0, 1, n − 1)`.
//!
//! Larger sizes (n = 1000, 10000) are timing tests in `tests/inertia.rs`
//! (`cargo test --release --test inertia -- --ignored --nocapture`).

use criterion::{criterion_group, criterion_main, Criterion};
use polardual::linalg::inertia::{inertia_certificate, SymmetricMatrix};
use polardual::{Rational, Scalar};
use std::hint::black_box;
use std::time::Duration;

/// `W − diag(W 1)` for the triangulated `r × r` grid with pseudo-random weights.
fn grid(r: usize, seed: u64) -> SymmetricMatrix<Rational> {
    let mut s = seed | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s % 9 + 1) as i64
    };
    let n = r * r;
    let mut entries = Vec::new();
    let mut diag = vec![Rational::zero(); n];
    for y in 0..r {
        for x in 0..r {
            let v = y * r + x;
            let mut nb = Vec::new();
            if x + 1 < r {
                nb.push(v + 1);
            }
            if y + 1 < r {
                nb.push(v + r);
            }
            if x + 1 < r && y + 1 < r {
                nb.push(v + r + 1);
            }
            for u in nb {
                let (p, d) = (next(), next());
                let w = Rational::from_ratio(p, d);
                diag[v] = diag[v].sub(&w);
                diag[u] = diag[u].sub(&w);
                entries.push((v, u, w.clone()));
                entries.push((u, v, w));
            }
        }
    }
    for (i, d) in diag.into_iter().enumerate() {
        entries.push((i, i, d));
    }
    SymmetricMatrix::from_entries(n, entries).expect("grid matrix")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("inertia");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for r in [10, 20] {
        let m = grid(r, 0x9e37_79b9_7f4a_7c15);
        g.bench_function(format!("factor_grid_n{}", r * r), |b| {
            b.iter(|| inertia_certificate(black_box(&m)))
        });
        let cert = inertia_certificate(&m);
        g.bench_function(format!("verify_grid_n{}", r * r), |b| {
            b.iter(|| cert.verify(black_box(&m)))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
