//! The Schur-complement inertia certificate (`linalg::schur`): it must agree with the
//! exact `L D Lᵀ` of `linalg::inertia` (the oracle, itself checked against Berkowitz and
//! Descartes in tests/inertia.rs) whenever it is found, it must be found on Colin de
//! Verdière matrices, and `verify` must reject every tampered certificate.

use polardual::linalg::inertia::{inertia_certificate, Inertia, SymmetricMatrix};
use polardual::linalg::schur::{schur_certificate, SchurCertificate, SchurError};
use polardual::{Polytope, Rational, Scalar};
use proptest::prelude::*;

#[cfg(not(feature = "proptest"))]
#[allow(dead_code)]
#[path = "../src/strategies.rs"]
mod strategies;
#[cfg(feature = "proptest")]
use polardual::strategies;
#[cfg(not(feature = "proptest"))]
use polardual::{linalg, Generator};

use strategies::polytope_with_interior_point;

#[allow(dead_code)]
#[path = "../benches/common/sphere.rs"]
mod sphere;

mod common;
use common::{centred, q, qr};

fn config(cases: u32) -> ProptestConfig {
    common::config(cases, "proptest-regressions/schur.txt")
}

/// The CdV matrix of `p` and its vertex matrix `V` (`M V = 0`).
fn cdv(p: &Polytope<Rational>) -> (SymmetricMatrix<Rational>, Vec<Vec<Rational>>) {
    let m = p.cdv_matrix().unwrap().symmetric_matrix().unwrap();
    (m, p.vertices().to_vec())
}

/// A certificate of the CdV matrix of the hull of `n` rational points on the sphere.
fn sphere_case(
    n: usize,
) -> (
    SymmetricMatrix<Rational>,
    Vec<Vec<Rational>>,
    SchurCertificate,
) {
    let p = Polytope::from_generators(&sphere::sphere3(n)).unwrap();
    let (m, v) = cdv(&p);
    let c = schur_certificate(&m, &v).unwrap();
    (m, v, c)
}

#[test]
fn cdv_theorem_on_random_polytopes_agrees_with_exact_ldl() {
    for dim in [2usize, 3, 4] {
        proptest!(config(if dim == 4 { 8 } else { 24 }), |((pts, _) in polytope_with_interior_point(dim))| {
            let p = Polytope::from_vertices(&centred(&pts)).unwrap();
            let (m, v) = cdv(&p);
            let n = m.n();
            let c = schur_certificate(&m, &v).unwrap();
            prop_assert_eq!(c.verify(&m, &v), Ok(c.inertia));
            // The oracle: exact L D Lᵀ; the expected value: Lovász/Izmestiev's theorem.
            prop_assert_eq!(c.inertia, inertia_certificate(&m).inertia);
            prop_assert_eq!(c.inertia, Inertia::new(1, dim, n - dim - 1));
        });
    }
}

#[test]
fn sphere_hull_needs_a_small_separator_only() {
    let (m, v, c) = sphere_case(400);
    // Expected: the CdV theorem (1, 3, n − 4), and the exact L D Lᵀ agrees.
    assert_eq!(c.inertia, Inertia::new(1, 3, 396));
    assert_eq!(inertia_certificate(&m).inertia, c.inertia);
    assert_eq!(c.verify(&m, &v), Ok(c.inertia));
    assert_eq!(c.kernel_rows.len(), 3);
    assert!(c.separator.len() <= 60, "|S| = {}", c.separator.len());
    assert_eq!(c.interior.len(), 400 - 3 - c.separator.len());
}

#[test]
fn tampered_certificates_are_rejected() {
    let (m, v, c) = sphere_case(150);
    assert_eq!(c.verify(&m, &v), Ok(c.inertia));
    let ns = c.separator.len();
    let mut bad: Vec<(&str, SchurCertificate)> = Vec::new();
    let mut t = c.clone();
    t.x[0] = -t.x[0];
    bad.push(("x not positive", t));
    let mut t = c.clone();
    t.x[3] = 0.0;
    bad.push(("x zero", t));
    let mut t = c.clone();
    t.x.iter_mut().for_each(|x| *x = 1.0);
    bad.push(("K 1 is not positive", t));
    let mut t = c.clone();
    t.y[5] += 1.0;
    bad.push(("Y changed, C_r not", t));
    let mut t = c.clone();
    t.schur[1] += 0.5;
    t.schur[ns] += 0.5;
    bad.push(("C_r off by 1/2 (symmetric)", t));
    let mut t = c.clone();
    t.schur[1] += t.shift;
    bad.push(("C_r asymmetric", t));
    let mut t = c.clone();
    t.schur[0] = f64::NAN;
    bad.push(("C_r NaN", t));
    let mut t = c.clone();
    t.y[0] = f64::INFINITY;
    bad.push(("Y infinite", t));
    let mut t = c.clone();
    t.tau_round = f64::INFINITY;
    bad.push(("τ₂ infinite", t));
    let mut t = c.clone();
    t.tau_solve = 0.0;
    bad.push(("τ₁ = 0", t));
    let mut t = c.clone();
    t.tau_round /= 4.0;
    bad.push(("τ₂ too small", t));
    let mut t = c.clone();
    t.shift = t.tau_round;
    bad.push(("shift < τ₁ + τ₂", t));
    let mut t = c.clone();
    t.shift = f64::NAN;
    bad.push(("shift NaN", t));
    let mut t = c.clone();
    t.shift = 1e6;
    bad.push(("shift swallows eigenvalues", t));
    let mut t = c.clone();
    t.inertia = Inertia::new(2, 3, 145);
    bad.push(("wrong claim", t));
    let mut t = c.clone();
    let moved = t.interior.pop().unwrap();
    t.separator.push(moved);
    bad.push(("row moved, sizes wrong", t));
    let mut t = c.clone();
    t.kernel_rows[1] = t.kernel_rows[0];
    bad.push(("kernel row repeated", t));
    let mut t = c.clone();
    t.kernel_rows.pop();
    bad.push(("kernel row missing", t));
    let mut t = c.clone();
    t.interior.swap(0, 1);
    bad.push(("interior unsorted", t));
    for (what, t) in &bad {
        assert!(t.verify(&m, &v).is_err(), "{what} was accepted");
    }
    // A kernel basis that is not one: V with an entry changed.
    let mut w = v.clone();
    w[0][0] = w[0][0].add(&q(1));
    assert!(c.verify(&m, &w).is_err());
    assert!(matches!(
        schur_certificate(&m, &w),
        Err(SchurError::NotApplicable(_))
    ));
}

#[test]
fn kernel_of_lower_rank_is_not_applicable() {
    let p = Polytope::from_generators(&sphere::sphere3(40)).unwrap();
    let (m, v) = cdv(&p);
    // Columns (x, y, x): still M V = 0, but rank 2 < 3.
    let w: Vec<Vec<Rational>> = v
        .iter()
        .map(|r| vec![r[0].clone(), r[1].clone(), r[0].clone()])
        .collect();
    assert!(matches!(
        schur_certificate(&m, &w),
        Err(SchurError::NotApplicable(_))
    ));
    let short: Vec<Vec<Rational>> = v[1..].to_vec();
    assert!(matches!(
        schur_certificate(&m, &short),
        Err(SchurError::NotApplicable(_))
    ));
}

/// `−L` for the Laplacian `L` of the `w × h` grid graph (unit weights).
fn minus_grid_laplacian(w: usize, h: usize) -> SymmetricMatrix<Rational> {
    let id = |i: usize, j: usize| i * h + j;
    let mut e = Vec::new();
    for i in 0..w {
        for j in 0..h {
            let mut deg = 0;
            for (a, b) in [
                (i + 1, j),
                (i, j + 1),
                (i.wrapping_sub(1), j),
                (i, j.wrapping_sub(1)),
            ] {
                if a < w && b < h {
                    e.push((id(i, j), id(a, b), q(1)));
                    deg += 1;
                }
            }
            e.push((id(i, j), id(i, j), q(-deg)));
        }
    }
    SymmetricMatrix::from_entries(w * h, e).unwrap()
}

#[test]
fn negated_graph_laplacian_with_constant_kernel() {
    // A connected graph's Laplacian is positive semidefinite with kernel the constants
    // (hand fact), so −L has inertia (0, 1, n − 1).
    let m = minus_grid_laplacian(12, 9);
    let ones = vec![vec![q(1)]; 108];
    let c = schur_certificate(&m, &ones).unwrap();
    assert_eq!(c.inertia, Inertia::new(0, 1, 107));
    assert_eq!(c.verify(&m, &ones), Ok(c.inertia));
    // Shifted by +1/50 on the diagonal: no kernel; −L + I/50 has exactly one positive
    // eigenvalue (1/50 from the constants; the next is 1/50 − λ₂(L) < 0 since
    // λ₂ = 2 − 2cos(π/12) ≈ 0.068 for the 12-path factor).
    let e: Vec<(usize, usize, Rational)> = m
        .entries()
        .map(|(i, j, x)| (i, j, if i == j { x.add(&qr(1, 50)) } else { x.clone() }))
        .collect();
    let shifted = SymmetricMatrix::from_entries(108, e).unwrap();
    let c = schur_certificate(&shifted, &[]).err();
    // Without a kernel basis V must still have n rows (of length 0).
    assert!(matches!(c, Some(SchurError::NotApplicable(_))));
    let none = vec![Vec::new(); 108];
    let c = schur_certificate(&shifted, &none).unwrap();
    assert_eq!(c.inertia, Inertia::new(1, 0, 107));
    assert_eq!(c.inertia, inertia_certificate(&shifted).inertia);
}

#[test]
fn negative_off_diagonals_leave_only_the_dense_route() {
    // L itself (off-diagonal −1, positive semidefinite, kernel the constants): −L[T, T]
    // is never positive definite, so the separator grows to every non-kernel row and the
    // certificate is the exact inertia of the grounded L, (107, 0, 0) + the kernel.
    let minus = |m: &SymmetricMatrix<Rational>| {
        let e: Vec<(usize, usize, Rational)> =
            m.entries().map(|(i, j, x)| (i, j, x.neg())).collect();
        SymmetricMatrix::from_entries(m.n(), e).unwrap()
    };
    let l = minus(&minus_grid_laplacian(12, 9));
    let ones = vec![vec![q(1)]; 108];
    let c = schur_certificate(&l, &ones).unwrap();
    assert!(c.interior.is_empty());
    assert_eq!(c.inertia, Inertia::new(107, 1, 0));
    assert_eq!(c.verify(&l, &ones), Ok(c.inertia));
    // Too large for the dense route: no certificate, and no hang.
    let big = minus(&minus_grid_laplacian(40, 40));
    let ones = vec![vec![q(1)]; 1600];
    assert!(matches!(
        schur_certificate(&big, &ones),
        Err(SchurError::NotFound(_))
    ));
}

#[test]
fn small_and_degenerate_matrices() {
    let none = |n: usize| vec![Vec::<Rational>::new(); n];
    // [[0, 1], [1, 0]]: eigenvalues ±1; the rounded Schur complement needs a 2×2 pivot.
    let swap = SymmetricMatrix::from_dense(&[vec![q(0), q(1)], vec![q(1), q(0)]]).unwrap();
    let c = schur_certificate(&swap, &none(2)).unwrap();
    assert_eq!(c.inertia, Inertia::new(1, 0, 1));
    assert_eq!(c.verify(&swap, &none(2)), Ok(c.inertia));
    // The zero matrix is singular: no certificate (the eigenvalue 0 cannot be separated).
    let zero = SymmetricMatrix::from_dense(&vec![vec![q(0); 4]; 4]).unwrap();
    assert!(matches!(
        schur_certificate(&zero, &none(4)),
        Err(SchurError::NotFound(_))
    ));
    // The empty matrix.
    let empty = SymmetricMatrix::<Rational>::from_dense(&[]).unwrap();
    let c = schur_certificate(&empty, &[]).unwrap();
    assert_eq!(c.inertia, Inertia::new(0, 0, 0));
}

#[test]
fn random_z_matrices_agree_with_exact_ldl() {
    // Symmetric matrices with non-negative off-diagonal entries (sparse, small rationals)
    // and any diagonal; whenever a certificate is found it must give the exact inertia.
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = |k: u64| {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 33) % k
    };
    let mut found = 0;
    let cases = 120;
    for _ in 0..cases {
        let n = 3 + next(30) as usize;
        let mut e = Vec::new();
        for i in 0..n {
            e.push((i, i, qr(next(41) as i64 - 20, 1 + next(5) as i64)));
            for j in i + 1..n {
                if next(4) == 0 {
                    let v = qr(1 + next(9) as i64, 1 + next(7) as i64);
                    e.push((i, j, v.clone()));
                    e.push((j, i, v));
                }
            }
        }
        let m = SymmetricMatrix::from_entries(n, e).unwrap();
        let exact = inertia_certificate(&m).inertia;
        match schur_certificate(&m, &vec![Vec::new(); n]) {
            Ok(c) => {
                // Without a kernel basis only non-singular matrices can be certified.
                assert_eq!(exact.zero, 0);
                assert_eq!(c.inertia, exact);
                assert_eq!(c.verify(&m, &vec![Vec::new(); n]), Ok(exact));
                found += 1;
            }
            Err(e) => assert!(matches!(e, SchurError::NotFound(_)), "{e}"),
        }
    }
    assert!(found * 10 >= cases * 8, "only {found} of {cases} certified");
}
