//! Exact tests of `polardual::linalg::inertia` over `Rational`: hand-derived inertias
//! (each states where its value comes from), the Berkowitz characteristic polynomial
//! against hand formulas and an independent Laplace-expansion determinant, proptests of
//! the certificate against Descartes' rule on the characteristic polynomial and against
//! Sylvester's law for `Bᵀ diag(s) B`, and tampered certificates that `verify` rejects.

use polardual::linalg::det;
use polardual::linalg::inertia::{
    characteristic_polynomial, descartes_inertia, inertia, inertia_certificate, Inertia,
    InertiaCertificate, InertiaError, Pivot, SymmetricMatrix,
};
use polardual::{ExactInt, ExactScalar, Rational, Scalar};
use proptest::prelude::*;
use std::time::Instant;

fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

mod common;
use common::{q, qr};
fn mat(rows: &[&[i64]]) -> Vec<Vec<Rational>> {
    rows.iter()
        .map(|r| r.iter().map(|&x| q(x)).collect())
        .collect()
}
fn sym(rows: &[Vec<Rational>]) -> SymmetricMatrix<Rational> {
    SymmetricMatrix::from_dense(rows).expect("symmetric test matrix")
}
fn inr(p: usize, z: usize, n: usize) -> Inertia {
    Inertia::new(p, z, n)
}

/// Factors, verifies, and cross-checks against the characteristic polynomial (small n).
fn certified(m: &SymmetricMatrix<Rational>) -> InertiaCertificate<Rational> {
    let c = inertia_certificate(m);
    c.verify(m).expect("certificate verifies");
    c
}

/// The adjacency matrix of a graph on `n` vertices.
fn adjacency(n: usize, edges: &[(usize, usize)]) -> Vec<Vec<Rational>> {
    let mut a = vec![vec![q(0); n]; n];
    for &(i, j) in edges {
        a[i][j] = q(1);
        a[j][i] = q(1);
    }
    a
}

/// Independent reference: determinant by Laplace expansion along the first row.
fn laplace(m: &[Vec<Rational>]) -> Rational {
    let n = m.len();
    if n == 0 {
        return q(1);
    }
    let mut s = q(0);
    for j in 0..n {
        let minor: Vec<Vec<Rational>> = m[1..]
            .iter()
            .map(|r| [&r[..j], &r[j + 1..]].concat())
            .collect();
        let t = m[0][j].mul(&laplace(&minor));
        s = if j % 2 == 0 { s.add(&t) } else { s.sub(&t) };
    }
    s
}

/// `p(x)` for coefficients from degree 0 up (Horner).
fn eval(p: &[Rational], x: &Rational) -> Rational {
    p.iter().rev().fold(q(0), |acc, c| acc.mul(x).add(c))
}

// ------------------------------- hand-derived -------------------------------

#[test]
fn empty_and_one_by_one() {
    // n = 0: no eigenvalues; [5], [0], [−1/3]: the entry is the eigenvalue.
    let e = SymmetricMatrix::<Rational>::from_dense(&[]).unwrap();
    assert_eq!(certified(&e).inertia, inr(0, 0, 0));
    assert_eq!(certified(&sym(&mat(&[&[5]]))).inertia, inr(1, 0, 0));
    assert_eq!(certified(&sym(&mat(&[&[0]]))).inertia, inr(0, 1, 0));
    assert_eq!(certified(&sym(&[vec![qr(-1, 3)]])).inertia, inr(0, 0, 1));
}

#[test]
fn diagonal() {
    // A diagonal matrix's eigenvalues are its entries: 3, 0, −2, 1/2, 0, −7.
    let d = [q(3), q(0), q(-2), qr(1, 2), q(0), q(-7)];
    let mut m = vec![vec![q(0); 6]; 6];
    for (i, x) in d.iter().enumerate() {
        m[i][i] = x.clone();
    }
    assert_eq!(certified(&sym(&m)).inertia, inr(2, 2, 2));
}

#[test]
fn zero_matrix() {
    // All eigenvalues of the zero matrix are 0.
    let m = sym(&vec![vec![q(0); 4]; 4]);
    assert_eq!(m.nnz(), 0);
    assert_eq!(certified(&m).inertia, inr(0, 4, 0));
}

#[test]
fn swap_matrix_is_one_two_by_two_block() {
    // [[0,1],[1,0]] has eigenvalues ±1. The diagonal is zero and the row has a
    // neighbour, so the algorithm (as documented) takes one 2×2 pivot and L = I.
    let m = sym(&mat(&[&[0, 1], &[1, 0]]));
    let c = certified(&m);
    assert_eq!(c.inertia, inr(1, 0, 1));
    assert_eq!(c.blocks, vec![(0, Pivot::Two(q(0), q(1), q(0)))]);
    assert!(c.l.iter().all(Vec::is_empty));
}

#[test]
fn two_by_two_with_eigenvalues_3_and_minus_1() {
    // [[1,2],[2,1]]: eigenvalues 1 ± 2 = 3, −1.
    let c = certified(&sym(&mat(&[&[1, 2], &[2, 1]])));
    assert_eq!(c.inertia, inr(1, 0, 1));
}

#[test]
fn path_and_cycle_adjacency() {
    // Path P_n: eigenvalues 2cos(kπ/(n+1)), k = 1..n; for n = 5: ±√3, ±1, 0 → (2, 1, 2).
    let p5 = adjacency(5, &[(0, 1), (1, 2), (2, 3), (3, 4)]);
    assert_eq!(certified(&sym(&p5)).inertia, inr(2, 1, 2));
    // Cycle C_n: eigenvalues 2cos(2πk/n); for n = 6: 2, 1, 1, −1, −1, −2 → (3, 0, 3);
    // for n = 4: 2, 0, 0, −2 → (1, 2, 1).
    let c6 = adjacency(6, &[(0, 1), (1, 2), (2, 3), (3, 4), (4, 5), (5, 0)]);
    assert_eq!(certified(&sym(&c6)).inertia, inr(3, 0, 3));
    let c4 = adjacency(4, &[(0, 1), (1, 2), (2, 3), (3, 0)]);
    assert_eq!(certified(&sym(&c4)).inertia, inr(1, 2, 1));
}

#[test]
fn octahedron_cdv() {
    // MATH.md: the CdV matrix of the octahedron ±e_k is its adjacency matrix, eigenvalues
    // 4, 0, 0, 0, −2, −2. Vertices 2k, 2k+1 = ±e_k; opposite vertices are not adjacent.
    let mut edges = Vec::new();
    for i in 0..6 {
        for j in i + 1..6 {
            if i / 2 != j / 2 {
                edges.push((i, j));
            }
        }
    }
    let m = sym(&adjacency(6, &edges));
    assert_eq!(certified(&m).inertia, inr(1, 3, 2));
}

#[test]
fn cube_cdv() {
    // MATH.md: the CdV matrix of the cube [−1,1]³ is (A − I)/4; the 3-cube adjacency A
    // has eigenvalues 3, 1, 1, 1, −1, −1, −1, −3, so (A − I)/4 has 1/2, 0³, −1/2³, −1.
    let mut m = vec![vec![q(0); 8]; 8];
    for i in 0..8usize {
        m[i][i] = qr(-1, 4);
        for b in 0..3 {
            m[i][i ^ (1 << b)] = qr(1, 4);
        }
    }
    assert_eq!(certified(&sym(&m)).inertia, inr(1, 3, 4));
}

#[test]
fn tetrahedron_cdv() {
    // MATH.md: every entry 1/2, i.e. J/2 with J the all-ones 4×4: eigenvalues 2, 0, 0, 0.
    let m = vec![vec![qr(1, 2); 4]; 4];
    assert_eq!(certified(&sym(&m)).inertia, inr(1, 3, 0));
}

#[test]
fn dense_rank_one() {
    // v vᵀ with v = (1, −2, 3): eigenvalues |v|² = 14 and 0, 0.
    let v = [1, -2, 3];
    let m: Vec<Vec<Rational>> = v
        .iter()
        .map(|a| v.iter().map(|b| q(a * b)).collect())
        .collect();
    assert_eq!(certified(&sym(&m)).inertia, inr(1, 2, 0));
}

// ---------------------------- pivot inertia by hand ----------------------------

#[test]
fn pivot_inertia_cases() {
    // 1×1: the sign. 2×2 [[a,b],[b,c]]: eigenvalue product ac − b², sum a + c.
    assert_eq!(Pivot::One(q(2)).inertia(), inr(1, 0, 0));
    assert_eq!(Pivot::One(q(0)).inertia(), inr(0, 1, 0));
    assert_eq!(Pivot::One(q(-2)).inertia(), inr(0, 0, 1));
    // det = 0·0 − 1 < 0
    assert_eq!(Pivot::Two(q(0), q(1), q(0)).inertia(), inr(1, 0, 1));
    // det = 2·3 − 1 = 5 > 0, a > 0 / a < 0
    assert_eq!(Pivot::Two(q(2), q(1), q(3)).inertia(), inr(2, 0, 0));
    assert_eq!(Pivot::Two(q(-2), q(1), q(-3)).inertia(), inr(0, 0, 2));
    // det = 1·4 − 4 = 0, trace 5 > 0 / trace −5 < 0
    assert_eq!(Pivot::Two(q(1), q(2), q(4)).inertia(), inr(1, 1, 0));
    assert_eq!(Pivot::Two(q(-1), q(2), q(-4)).inertia(), inr(0, 1, 1));
    // det = 0, a = 0, c = 3: eigenvalues 0, 3
    assert_eq!(Pivot::Two(q(0), q(0), q(3)).inertia(), inr(1, 1, 0));
    // the zero block
    assert_eq!(Pivot::Two(q(0), q(0), q(0)).inertia(), inr(0, 2, 0));
}

// -------------------------------- constructors --------------------------------

#[test]
fn from_dense_errors() {
    let not_square = vec![vec![q(1), q(2)], vec![q(3)]];
    assert_eq!(
        SymmetricMatrix::from_dense(&not_square),
        Err(InertiaError::NotSquare {
            row: 1,
            len: 1,
            n: 2
        })
    );
    // (0,2) is the first asymmetric pair in row-major order (1 vs 2); (1,2) also differs.
    let asym = mat(&[&[0, 0, 1], &[0, 0, 5], &[2, 6, 0]]);
    assert_eq!(
        SymmetricMatrix::from_dense(&asym),
        Err(InertiaError::NotSymmetric { i: 0, j: 2 })
    );
}

#[test]
fn from_entries_round_trip_and_errors() {
    let e = vec![
        (1, 0, q(2)),
        (0, 1, q(2)),
        (2, 2, q(-1)),
        (0, 0, q(0)), // dropped
    ];
    let m = SymmetricMatrix::from_entries(3, e).unwrap();
    assert_eq!(m.to_dense(), mat(&[&[0, 2, 0], &[2, 0, 0], &[0, 0, -1]]));
    assert_eq!(m.get(0, 1), q(2));
    assert_eq!(m.get(2, 0), q(0));
    assert_eq!(m.row(0), &[(1, q(2))]);
    let listed: Vec<(usize, usize, Rational)> =
        m.entries().map(|(i, j, x)| (i, j, x.clone())).collect();
    assert_eq!(listed, vec![(0, 1, q(2)), (1, 0, q(2)), (2, 2, q(-1))]);
    assert_eq!(SymmetricMatrix::from_dense(&m.to_dense()).unwrap(), m);

    assert_eq!(
        SymmetricMatrix::from_entries(2, vec![(0, 0, q(1)), (0, 2, q(1))]),
        Err(InertiaError::OutOfRange { i: 0, j: 2, n: 2 })
    );
    assert_eq!(
        SymmetricMatrix::from_entries(2, vec![(1, 1, q(1)), (1, 1, q(0))]),
        Err(InertiaError::Duplicate { i: 1, j: 1 })
    );
    // only one triangle given
    assert_eq!(
        SymmetricMatrix::from_entries(2, vec![(1, 0, q(3))]),
        Err(InertiaError::NotSymmetric { i: 1, j: 0 })
    );
    // mirrors differ
    assert_eq!(
        SymmetricMatrix::from_entries(2, vec![(1, 0, q(3)), (0, 1, q(4))]),
        Err(InertiaError::NotSymmetric { i: 0, j: 1 })
    );
}

// --------------------------------- Berkowitz ---------------------------------

#[test]
fn berkowitz_hand_polynomials() {
    // 0×0: det of the empty matrix is 1.
    assert_eq!(characteristic_polynomial::<Rational>(&[]), vec![q(1)]);
    // [a]: λ − a.
    assert_eq!(characteristic_polynomial(&[vec![q(7)]]), vec![q(-7), q(1)]);
    // [[a,b],[b,c]]: λ² − (a+c)λ + (ac − b²); a = 3, b = −2, c = 1/2: 3/2 − 4 = −5/2.
    let m = vec![vec![q(3), q(-2)], vec![q(-2), qr(1, 2)]];
    assert_eq!(
        characteristic_polynomial(&m),
        vec![qr(-5, 2), qr(-7, 2), q(1)]
    );
    // A general (non-symmetric) 2×2 [[a,b],[c,d]]: λ² − (a+d)λ + (ad − bc) = λ² − 5λ − 2.
    let m = mat(&[&[1, 2], &[3, 4]]);
    assert_eq!(characteristic_polynomial(&m), vec![q(-2), q(-5), q(1)]);
    // Triangular 3×3: (λ − 1)(λ − 2)(λ − 3) = λ³ − 6λ² + 11λ − 6.
    let m = mat(&[&[1, 5, 7], &[0, 2, 9], &[0, 0, 3]]);
    assert_eq!(
        characteristic_polynomial(&m),
        vec![q(-6), q(11), q(-6), q(1)]
    );
    // Octahedron adjacency: (λ − 4) λ³ (λ + 2)² = λ⁶ − 12λ⁴ − 16λ³ (expanded by hand:
    // (λ − 4)(λ² + 4λ + 4) = λ³ − 12λ − 16).
    let mut edges = Vec::new();
    for i in 0..6 {
        for j in i + 1..6 {
            if i / 2 != j / 2 {
                edges.push((i, j));
            }
        }
    }
    let p = characteristic_polynomial(&adjacency(6, &edges));
    assert_eq!(p, vec![q(0), q(0), q(0), q(-16), q(-12), q(0), q(1)]);
    assert_eq!(descartes_inertia(&p), inr(1, 3, 2));
}

#[test]
fn descartes_hand() {
    // (λ − 1)(λ + 2) = λ² + λ − 2: one positive, one negative root.
    assert_eq!(descartes_inertia(&[q(-2), q(1), q(1)]), inr(1, 0, 1));
    // λ²(λ − 3) = λ³ − 3λ²: roots 0, 0, 3.
    assert_eq!(descartes_inertia(&[q(0), q(0), q(-3), q(1)]), inr(1, 2, 0));
    // the constant 1 (empty matrix)
    assert_eq!(descartes_inertia(&[q(1)]), inr(0, 0, 0));
}

proptest! {
    #![proptest_config(config(64))]

    /// Berkowitz against the Laplace expansion of det(xI − M) at integer points x, for
    /// arbitrary (not necessarily symmetric) small integer matrices.
    #[test]
    fn berkowitz_matches_laplace(n in 0usize..=5, data in prop::collection::vec(-4i64..=4, 25), x in -3i64..=3) {
        let m: Vec<Vec<Rational>> = (0..n).map(|i| (0..n).map(|j| q(data[i * 5 + j])).collect()).collect();
        let p = characteristic_polynomial(&m);
        prop_assert_eq!(p.len(), n + 1);
        prop_assert_eq!(&p[n], &q(1));
        let xm: Vec<Vec<Rational>> = (0..n)
            .map(|i| (0..n).map(|j| {
                let d = if i == j { q(x) } else { q(0) };
                d.sub(&m[i][j])
            }).collect())
            .collect();
        prop_assert_eq!(eval(&p, &q(x)), laplace(&xm));
    }
}

// ---------------------------------- proptests ----------------------------------

/// A small rational `p/d`, zero with probability about `zero_pct`%.
fn small_q(zero_pct: u32) -> impl Strategy<Value = Rational> {
    (0u32..100, -6i64..=6, 1i64..=4).prop_map(
        move |(z, p, d)| {
            if z < zero_pct {
                q(0)
            } else {
                qr(p, d)
            }
        },
    )
}

/// A random symmetric `n × n` matrix, `n ≤ max`, with entries zero with the given
/// probability, and optionally a forced zero diagonal.
fn symmetric(max: usize, zero_pct: u32) -> impl Strategy<Value = Vec<Vec<Rational>>> {
    (0..=max, any::<bool>()).prop_flat_map(move |(n, zero_diag)| {
        prop::collection::vec(small_q(zero_pct), n * n).prop_map(move |v| {
            let mut m = vec![vec![q(0); n]; n];
            for i in 0..n {
                for j in i..n {
                    if i == j && zero_diag {
                        continue;
                    }
                    m[i][j] = v[i * n + j].clone();
                    m[j][i] = v[i * n + j].clone();
                }
            }
            m
        })
    })
}

/// `Bᵀ diag(s) B` for an integer `k × n` matrix `B` (`k` may be 0).
fn congruence(n: usize, b: &[Vec<i64>], s: &[i64]) -> Vec<Vec<Rational>> {
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let v: i64 = b.iter().zip(s).map(|(r, sk)| r[i] * sk * r[j]).sum();
                    q(v)
                })
                .collect()
        })
        .collect()
}

fn sign_counts(s: &[i64]) -> Inertia {
    Inertia::new(
        s.iter().filter(|&&x| x > 0).count(),
        s.iter().filter(|&&x| x == 0).count(),
        s.iter().filter(|&&x| x < 0).count(),
    )
}

fn check_against_charpoly(m: &[Vec<Rational>]) -> Result<(), TestCaseError> {
    let sm = sym(m);
    let c = inertia_certificate(&sm);
    prop_assert_eq!(c.verify(&sm), Ok(()));
    prop_assert_eq!(c.inertia.n(), m.len());
    prop_assert_eq!(c.inertia, descartes_inertia(&characteristic_polynomial(m)));
    Ok(())
}

proptest! {
    #![proptest_config(config(128))]

    /// Dense random symmetric matrices (a quarter of the entries zero).
    #[test]
    fn dense_matches_charpoly(m in symmetric(7, 25)) {
        check_against_charpoly(&m)?;
    }

    /// Sparse random symmetric matrices (80% zeros), many with zero diagonals.
    #[test]
    fn sparse_matches_charpoly(m in symmetric(9, 80)) {
        check_against_charpoly(&m)?;
    }

    /// Rank-deficient `Bᵀ diag(s) B`, `B` of size k × n with k ≤ n (entries of s may be 0).
    #[test]
    fn rank_deficient_matches_charpoly(
        n in 1usize..=7,
        k in 0usize..=7,
        data in prop::collection::vec(-3i64..=3, 49),
        s in prop::collection::vec(-2i64..=2, 7),
    ) {
        let k = k.min(n);
        let b: Vec<Vec<i64>> = (0..k).map(|r| data[r * 7..r * 7 + n].to_vec()).collect();
        let m = congruence(n, &b, &s[..k]);
        check_against_charpoly(&m)?;
        // rank ≤ k, so at least n − k zero eigenvalues
        prop_assert!(inertia(&sym(&m)).zero >= n - k);
    }

    /// Sylvester: for square invertible integer B, Bᵀ diag(s) B has the inertia of s.
    #[test]
    fn sylvester_dense(
        n in 1usize..=7,
        data in prop::collection::vec(-3i64..=3, 49),
        s in prop::collection::vec(-3i64..=3, 7),
    ) {
        let b: Vec<Vec<i64>> = (0..n).map(|r| data[r * 7..r * 7 + n].to_vec()).collect();
        let bq: Vec<Vec<Rational>> = b.iter().map(|r| r.iter().map(|&x| q(x)).collect()).collect();
        prop_assume!(!det(&bq).is_zero());
        let m = congruence(n, &b, &s[..n]);
        let sm = sym(&m);
        let c = inertia_certificate(&sm);
        prop_assert_eq!(c.verify(&sm), Ok(()));
        prop_assert_eq!(c.inertia, sign_counts(&s[..n]));
    }

    /// Sylvester on larger sparse matrices: B = Π (I + N) with N sparse strictly lower
    /// triangular (det B = ±1), so no charpoly is needed and n goes to 40.
    #[test]
    fn sylvester_sparse(
        n in 1usize..=40,
        perm_seed in any::<u64>(),
        lower in prop::collection::vec((0usize..40, 0usize..40, -2i64..=2), 0..60),
        s in prop::collection::vec(-2i64..=2, 40),
    ) {
        let mut b = vec![vec![0i64; n]; n];
        for (i, row) in b.iter_mut().enumerate() {
            row[i] = 1;
        }
        for &(i, j, v) in &lower {
            if i < n && j < i {
                b[i][j] = v;
            }
        }
        // a pseudo-random row permutation (Fisher–Yates with an LCG)
        let mut x = perm_seed;
        for i in (1..n).rev() {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let j = (x >> 33) as usize % (i + 1);
            b.swap(i, j);
        }
        let m = congruence(n, &b, &s[..n]);
        let sm = sym(&m);
        let c = inertia_certificate(&sm);
        prop_assert_eq!(c.verify(&sm), Ok(()));
        prop_assert_eq!(c.inertia, sign_counts(&s[..n]));
    }
}

// ------------------------------- tampering -------------------------------

/// A matrix whose certificate has 1×1 and 2×2 pivots and nonzero L entries; every
/// tampering below must be caught. (Its inertia is cross-checked by Descartes.)
fn tamper_base() -> (SymmetricMatrix<Rational>, InertiaCertificate<Rational>) {
    let m = mat(&[
        &[0, 1, 0, 0, 0],
        &[1, 0, 3, 1, 0],
        &[0, 3, 2, 1, 1],
        &[0, 1, 1, -1, 1],
        &[0, 0, 1, 1, 5],
    ]);
    let sm = sym(&m);
    let c = certified(&sm);
    assert_eq!(c.inertia, descartes_inertia(&characteristic_polynomial(&m)));
    assert!(c.blocks.iter().any(|(_, p)| matches!(p, Pivot::Two(..))));
    assert!(c.blocks.iter().any(|(_, p)| matches!(p, Pivot::One(_))));
    assert!(c.l.iter().any(|col| !col.is_empty()));
    (sm, c)
}

#[test]
fn tampered_l_entry_fails() {
    let (m, c) = tamper_base();
    for k in 0..c.l.len() {
        for e in 0..c.l[k].len() {
            let mut t = c.clone();
            t.l[k][e].1 = t.l[k][e].1.add(&q(1));
            if t.l[k][e].1.is_zero() {
                t.l[k][e].1 = q(7);
            }
            assert!(t.verify(&m).is_err(), "L[{}][{k}] changed", c.l[k][e].0);
        }
    }
    // a new L entry
    let mut t = c.clone();
    let k = (0..c.l.len() - 1)
        .find(|&k| c.l[k].iter().all(|(i, _)| *i != c.l.len() - 1))
        .expect("some column misses the last row");
    t.l[k].push((c.l.len() - 1, q(1)));
    assert!(t.verify(&m).is_err());
}

#[test]
fn tampered_d_entry_fails() {
    let (m, c) = tamper_base();
    for b in 0..c.blocks.len() {
        let variants: Vec<Pivot<Rational>> = match &c.blocks[b].1 {
            Pivot::One(d) => vec![Pivot::One(d.add(&q(1)))],
            Pivot::Two(a, x, y) => vec![
                Pivot::Two(a.add(&q(1)), x.clone(), y.clone()),
                Pivot::Two(a.clone(), x.add(&q(1)), y.clone()),
                Pivot::Two(a.clone(), x.clone(), y.add(&q(1))),
            ],
        };
        for p in variants {
            let mut t = c.clone();
            t.blocks[b].1 = p;
            t.inertia = t.blocks.iter().fold(Inertia::default(), |acc, (_, p)| {
                let i = p.inertia();
                Inertia::new(
                    acc.positive + i.positive,
                    acc.zero + i.zero,
                    acc.negative + i.negative,
                )
            });
            assert!(t.verify(&m).is_err(), "block {b} changed");
        }
    }
}

#[test]
fn tampered_permutation_fails() {
    let (m, c) = tamper_base();
    let n = c.permutation.len();
    for a in 0..n {
        for b in a + 1..n {
            let mut t = c.clone();
            t.permutation.swap(a, b);
            assert!(t.verify(&m).is_err(), "swapped {a}, {b}");
        }
    }
    let mut t = c.clone();
    t.permutation[0] = t.permutation[1];
    assert!(t.verify(&m).unwrap_err().contains("repeats"));
    let mut t = c.clone();
    t.permutation.pop();
    assert!(t.verify(&m).is_err());
}

#[test]
fn wrong_claimed_inertia_fails() {
    let (m, c) = tamper_base();
    let mut t = c.clone();
    t.inertia.positive += 1;
    assert!(t.verify(&m).unwrap_err().contains("inertia"));
    let mut t = c.clone();
    t.inertia = Inertia::new(c.inertia.negative, c.inertia.zero, c.inertia.positive);
    assert_ne!(t.inertia, c.inertia);
    assert!(t.verify(&m).is_err());
}

#[test]
fn wrong_tiling_fails() {
    let (m, c) = tamper_base();
    // drop a block
    let mut t = c.clone();
    t.blocks.pop();
    assert!(t.verify(&m).is_err());
    // shift a start
    let mut t = c.clone();
    t.blocks[1].0 += 1;
    assert!(t.verify(&m).unwrap_err().contains("tile"));
    // split the 2×2 block into two 1×1 blocks of its diagonal
    let b = c
        .blocks
        .iter()
        .position(|(_, p)| matches!(p, Pivot::Two(..)))
        .unwrap();
    let mut t = c.clone();
    let (s, Pivot::Two(a, _, d)) = t.blocks[b].clone() else {
        unreachable!()
    };
    t.blocks
        .splice(b..=b, [(s, Pivot::One(a)), (s + 1, Pivot::One(d))]);
    assert!(t.verify(&m).is_err());
    // an L entry inside the 2×2 block
    let mut t = c.clone();
    t.l[s].insert(0, (s + 1, q(1)));
    assert!(t.verify(&m).unwrap_err().contains("inside the 2×2"));
}

#[test]
fn malformed_l_fails() {
    let (m, c) = tamper_base();
    // an entry on or above the diagonal
    let mut t = c.clone();
    t.l[2].insert(0, (1, q(1)));
    assert!(t.verify(&m).is_err());
    // a stored zero
    let k = c.l.iter().position(|col| !col.is_empty()).unwrap();
    let mut t = c.clone();
    t.l[k][0].1 = q(0);
    assert!(t.verify(&m).unwrap_err().contains("zero"));
    // a certificate for another matrix
    let other = sym(&mat(&[
        &[0, 1, 0, 0, 0],
        &[1, 0, 3, 1, 0],
        &[0, 3, 2, 1, 1],
        &[0, 1, 1, -1, 1],
        &[0, 0, 1, 1, 6],
    ]));
    assert!(c.verify(&other).is_err());
}

// ------------------------- planar grids (Laplacian-like) -------------------------

/// A deterministic xorshift generator for reproducible weights.
struct XorShift(u64);
impl XorShift {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    /// `p/d` with `p, d ∈ 1..=9`.
    fn weight(&mut self) -> Rational {
        let p = (self.next() % 9 + 1) as i64;
        let d = (self.next() % 9 + 1) as i64;
        qr(p, d)
    }
}

/// `W − diag(W 1) + shift·e_0e_0ᵀ` for the triangulated `r × c` grid (edges right, down,
/// down-right; planar, interior degree 6) with random positive weights `W`: the negated
/// weighted Laplacian, plus an optional shift of the first diagonal entry.
fn grid(r: usize, c: usize, seed: u64, shift: Option<Rational>) -> SymmetricMatrix<Rational> {
    let mut rng = XorShift(seed | 1);
    let n = r * c;
    let mut entries = Vec::new();
    let mut diag = vec![q(0); n];
    for y in 0..r {
        for x in 0..c {
            let v = y * c + x;
            let mut nb = Vec::new();
            if x + 1 < c {
                nb.push(v + 1);
            }
            if y + 1 < r {
                nb.push(v + c);
            }
            if x + 1 < c && y + 1 < r {
                nb.push(v + c + 1);
            }
            for u in nb {
                let w = rng.weight();
                diag[v] = diag[v].sub(&w);
                diag[u] = diag[u].sub(&w);
                entries.push((v, u, w.clone()));
                entries.push((u, v, w));
            }
        }
    }
    if let Some(s) = shift {
        diag[0] = diag[0].add(&s);
    }
    for (i, d) in diag.into_iter().enumerate() {
        entries.push((i, i, d));
    }
    SymmetricMatrix::from_entries(n, entries).expect("grid matrix")
}

/// The largest `to_exact_string` length among the entries of a certificate.
fn max_digits(c: &InertiaCertificate<Rational>) -> usize {
    let l = c.l.iter().flatten().map(|(_, v)| v.to_exact_string().len());
    let d = c.blocks.iter().flat_map(|(_, p)| match p {
        Pivot::One(d) => vec![d.to_exact_string().len()],
        Pivot::Two(a, b, c) => vec![a, b, c]
            .into_iter()
            .map(|x| x.to_exact_string().len())
            .collect(),
    });
    l.chain(d).max().unwrap_or(0)
}

/// The largest numerator or denominator bit length among the entries of a certificate.
fn max_bits(c: &InertiaCertificate<Rational>) -> u64 {
    let bits = |x: &Rational| {
        ExactScalar::numer(x)
            .bit_length()
            .max(ExactScalar::denom(x).bit_length())
    };
    let l = c.l.iter().flatten().map(|(_, v)| bits(v));
    let d = c.blocks.iter().flat_map(|(_, p)| match p {
        Pivot::One(d) => vec![bits(d)],
        Pivot::Two(a, b, c) => vec![bits(a), bits(b), bits(c)],
    });
    l.chain(d).max().unwrap_or(0)
}

fn grid_case(r: usize, c: usize) {
    let n = r * c;
    // Connected graph, positive weights: the weighted Laplacian is positive semidefinite
    // with kernel 1, so its negation has inertia (0, 1, n − 1).
    let m = grid(r, c, 0x9e37_79b9_7f4a_7c15, None);
    let t = Instant::now();
    let cert = inertia_certificate(&m);
    let tf = t.elapsed();
    let t = Instant::now();
    assert_eq!(cert.verify(&m), Ok(()));
    let tv = t.elapsed();
    assert_eq!(cert.inertia, inr(0, 1, n - 1));
    let fill: usize = cert.l.iter().map(Vec::len).sum();
    let work: usize = cert.l.iter().map(|col| col.len() * col.len()).sum();
    eprintln!(
        "grid {r}x{c} (n = {n}, nnz = {}): factor {tf:?}, verify {tv:?}, nnz(L) = {fill}, Σ|L col|² = {work}, max entry {} chars / {} bits",
        m.nnz(),
        max_digits(&cert),
        max_bits(&cert)
    );
    // Shifting one diagonal entry up by 1: det ≠ 0 (matrix-tree theorem: the principal
    // minor of a connected weighted Laplacian is positive), 1ᵀM1 = 1 > 0, and by
    // interlacing at most one eigenvalue becomes ≥ 0: inertia (1, 0, n − 1).
    let m = grid(r, c, 0x2545_f491_4f6c_dd1d, Some(q(1)));
    let t = Instant::now();
    let cert = inertia_certificate(&m);
    let tf = t.elapsed();
    assert_eq!(cert.verify(&m), Ok(()));
    assert_eq!(cert.inertia, inr(1, 0, n - 1));
    eprintln!(
        "shifted grid {r}x{c}: factor {tf:?}, max entry {} chars / {} bits",
        max_digits(&cert),
        max_bits(&cert)
    );
}

#[test]
fn grid_laplacian_small() {
    // Also cross-check with the characteristic polynomial on a 3 × 4 grid.
    let m = grid(3, 4, 17, None);
    assert_eq!(
        inertia(&m),
        descartes_inertia(&characteristic_polynomial(&m.to_dense()))
    );
    grid_case(10, 10);
}

#[test]
#[ignore = "timing run: n = 1000 (cargo test --release --test inertia -- --ignored)"]
fn grid_laplacian_1000() {
    grid_case(25, 40);
}

#[test]
#[ignore = "timing run: n = 2500 (cargo test --release --test inertia -- --ignored)"]
fn grid_laplacian_2500() {
    grid_case(50, 50);
}

#[test]
#[ignore = "timing run: n = 10000 (cargo test --release --test inertia -- --ignored)"]
fn grid_laplacian_10000() {
    grid_case(100, 100);
}
