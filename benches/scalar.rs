//! Scalar backend benchmarks: the same generic code for `f64`, malachite, and (when their
//! features are on) num-rational and rug.
//!
//! - `det3`: the 3×3 determinant of a matrix of small rationals (cofactor expansion).
//! - `harmonic_10000`: the running sum 1/1 + 1/2 + … + 1/10000, whose denominators grow
//!   to thousands of digits; the terms are built outside the timed loop.
//!
//! Run with e.g. `cargo bench --bench scalar --features num,rug`.

use criterion::{criterion_group, criterion_main, Criterion};
use polardual::scalar::Scalar;
use std::hint::black_box;
use std::time::Duration;

/// The number of terms of the harmonic sum.
const TERMS: i64 = 10_000;

/// `det` of a 3×3 matrix by cofactor expansion along the first row.
fn det3<T: Scalar>(m: &[[T; 3]; 3]) -> T {
    let minor = |r0: usize, c0: usize, r1: usize, c1: usize| {
        m[r0][c0].mul(&m[r1][c1]).sub(&m[r0][c1].mul(&m[r1][c0]))
    };
    let mut d = m[0][0].mul(&minor(1, 1, 2, 2));
    d.sub_assign(&m[0][1].mul(&minor(1, 0, 2, 2)));
    d.add_assign(&m[0][2].mul(&minor(1, 0, 2, 1)));
    d
}

/// A fixed matrix of small rationals with distinct denominators.
fn small_matrix<T: Scalar>() -> [[T; 3]; 3] {
    let r = |p, q| T::from_ratio(p, q);
    [
        [r(3, 7), r(-2, 5), r(1, 3)],
        [r(5, 11), r(4, 9), r(-7, 13)],
        [r(-1, 2), r(6, 17), r(8, 19)],
    ]
}

/// `Σ_{k=1}^{n} terms[k]`, accumulated in place.
fn sum<T: Scalar>(terms: &[T]) -> T {
    let mut s = T::zero();
    for t in terms {
        s.add_assign(t);
    }
    s
}

fn bench_backend<T: Scalar>(c: &mut Criterion) {
    let m = small_matrix::<T>();
    c.benchmark_group("det3")
        .bench_function(T::NAME, |b| b.iter(|| det3(black_box(&m))));

    let terms: Vec<T> = (1..=TERMS).map(|k| T::from_ratio(1, k)).collect();
    let mut g = c.benchmark_group("harmonic_10000");
    // One iteration takes milliseconds (malachite, rug) to seconds (num).
    g.sample_size(10);
    g.bench_function(T::NAME, |b| b.iter(|| sum(black_box(&terms))));
    g.finish();
}

fn benches(c: &mut Criterion) {
    bench_backend::<f64>(c);
    #[cfg(feature = "malachite")]
    bench_backend::<malachite_q::Rational>(c);
    #[cfg(feature = "rug")]
    bench_backend::<rug::Rational>(c);
    #[cfg(feature = "num")]
    bench_backend::<num_rational::BigRational>(c);
}

criterion_group! {
    name = scalar;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    targets = benches
}
criterion_main!(scalar);
