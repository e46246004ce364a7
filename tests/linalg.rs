//! Exact tests of `polardual::linalg` over `Rational`: hand-computed values (each says
//! where it came from), identities checked by proptest against an independent `i128`
//! Laplace expansion, and a tolerance-based smoke test of the same generic code on `f64`.

use polardual::linalg::{
    cofactor_vector, det, det_int, dot, null_space, null_space_int, rank, rank_int, rank_int_of,
    solve,
};
use polardual::{ExactInt, ExactScalar, Int, Rational, Scalar};
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/linalg.txt",
        ))),
        ..ProptestConfig::default()
    }
}

fn q(n: i64) -> Rational {
    Rational::from_i64(n)
}
fn qr(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}
fn mat(rows: &[&[i64]]) -> Vec<Vec<Rational>> {
    rows.iter()
        .map(|r| r.iter().map(|&x| q(x)).collect())
        .collect()
}
fn to_q(m: &[Vec<i64>]) -> Vec<Vec<Rational>> {
    m.iter()
        .map(|r| r.iter().map(|&x| q(x)).collect())
        .collect()
}
fn mat_vec(a: &[Vec<Rational>], x: &[Rational]) -> Vec<Rational> {
    a.iter().map(|r| dot(r, x)).collect()
}

/// Independent reference: determinant by Laplace expansion along the first row, in i128.
fn laplace(m: &[Vec<i64>]) -> i128 {
    let n = m.len();
    if n == 0 {
        return 1;
    }
    (0..n)
        .map(|j| {
            let minor: Vec<Vec<i64>> = m[1..]
                .iter()
                .map(|r| [&r[..j], &r[j + 1..]].concat())
                .collect();
            let t = m[0][j] as i128 * laplace(&minor);
            if j % 2 == 0 {
                t
            } else {
                -t
            }
        })
        .sum()
}

fn int_q(x: &Rational) -> i128 {
    assert!(x.is_integer());
    x.numer().to_string().parse().unwrap()
}

// ------------------------------------ det ------------------------------------

#[test]
fn det_hand_3x3() {
    // hand: expansion along the first row, 2(3·4 − 2·1) − (−1)(1·4 − 2·0) + 0 = 20 + 4 = 24
    let m = mat(&[&[2, -1, 0], &[1, 3, 2], &[0, 1, 4]]);
    assert_eq!(det(&m), q(24));
    // hand: 1/2 (1·1 − 1/4·0) − 1/3 (0·1 − 1/4·2) = 1/2 + 1/6 = 2/3
    let m = vec![
        vec![qr(1, 2), qr(1, 3), q(0)],
        vec![q(0), q(1), qr(1, 4)],
        vec![q(2), q(0), q(1)],
    ];
    assert_eq!(det(&m), qr(2, 3));
    // hand: the third row is the sum of the first two
    assert_eq!(det(&mat(&[&[1, 2, 3], &[4, 5, 6], &[5, 7, 9]])), q(0));
}

#[test]
fn det_hand_4x4() {
    // hand: block diagonal, (1·4 − 2·3)(5·8 − 6·7) = (−2)(−2) = 4
    let m = mat(&[&[1, 2, 0, 0], &[3, 4, 0, 0], &[0, 0, 5, 6], &[0, 0, 7, 8]]);
    assert_eq!(det(&m), q(4));
    // hand: the permutation matrix of a 4-cycle has sign −1
    let m = mat(&[&[0, 1, 0, 0], &[0, 0, 1, 0], &[0, 0, 0, 1], &[1, 0, 0, 0]]);
    assert_eq!(det(&m), q(-1));
    // hand: zero pivot first, expansion along column 0: −1·2 + 2·(−7) − 1·(−1) = −15
    // (minors 2, −7, −1 of rows {0,2,3}, {0,1,3}, {0,1,2}); also Python `fractions`
    let m = mat(&[&[0, 2, 1, 3], &[1, 0, 2, 1], &[2, 1, 0, 1], &[1, 1, 1, 0]]);
    assert_eq!(det(&m), q(-15));
    // rational entries: 73/30, by Laplace expansion in Python's `fractions` module
    let m = vec![
        vec![qr(1, 2), q(1), q(0), q(0)],
        vec![q(0), qr(-1, 3), q(2), q(0)],
        vec![q(1), q(0), q(1), qr(1, 5)],
        vec![q(0), q(3), q(0), q(1)],
    ];
    assert_eq!(det(&m), qr(73, 30));
}

#[test]
fn det_of_empty_and_1x1() {
    assert_eq!(det::<Rational>(&[]), q(1));
    assert_eq!(det(&[vec![qr(-7, 3)]]), qr(-7, 3));
    assert_eq!(det_int::<Int>(&[]), Int::one());
}

#[test]
#[should_panic(expected = "not square")]
fn det_of_non_square_panics() {
    det(&mat(&[&[1, 2, 3], &[4, 5, 6]]));
}

/// Distinct small rationals.
fn distinct_rationals(n: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Vec<Rational>> {
    vec((-6i64..=6, 1i64..=4), n).prop_map(|v| {
        let mut seen = std::collections::BTreeSet::new();
        v.into_iter()
            .map(|(p, d)| qr(p, d))
            .filter(|x| seen.insert(x.clone()))
            .collect()
    })
}

proptest! {
    #![proptest_config(config(256))]

    /// Vandermonde: det[x_i^j] = Π_{i<j} (x_j − x_i).
    #[test]
    fn vandermonde(x in distinct_rationals(1..=6)) {
        let n = x.len();
        let m: Vec<Vec<Rational>> = x
            .iter()
            .map(|xi| {
                let mut row = vec![q(1)];
                for j in 1..n {
                    let t = row[j - 1].mul(xi);
                    row.push(t);
                }
                row
            })
            .collect();
        let mut prod = q(1);
        for i in 0..n {
            for j in i + 1..n {
                prod.mul_assign(&x[j].sub(&x[i]));
            }
        }
        prop_assert_eq!(det(&m), prod);
    }

    /// `det_int` (Bareiss) = `det` (Gaussian elimination over Q) = Laplace expansion.
    #[test]
    fn det_int_agrees_with_det(m in (0usize..=6).prop_flat_map(|n| vec(vec(-9i64..=9, n), n))) {
        let ints: Vec<Vec<Int>> = m.iter().map(|r| r.iter().map(|&x| Int::from_i64(x)).collect()).collect();
        let di = det_int(&ints);
        let dq = det(&to_q(&m));
        prop_assert_eq!(Rational::from_int(&di), dq.clone());
        prop_assert_eq!(int_q(&dq), laplace(&m));
    }

    /// det is multiplicative and changes sign under a row swap.
    #[test]
    fn det_multiplicative_and_alternating(
        (a, b, i, j) in (2usize..=5).prop_flat_map(|n| (
            vec(vec(-5i64..=5, n), n), vec(vec(-5i64..=5, n), n), 0..n, 0..n))
    ) {
        let (a, b) = (to_q(&a), to_q(&b));
        let n = a.len();
        let ab: Vec<Vec<Rational>> = (0..n)
            .map(|r| (0..n).map(|c| (0..n).fold(q(0), |s, k| s.add(&a[r][k].mul(&b[k][c])))).collect())
            .collect();
        prop_assert_eq!(det(&ab), det(&a).mul(&det(&b)));
        let mut s = a.clone();
        s.swap(i, j);
        let expect = if i == j { det(&a) } else { det(&a).neg() };
        prop_assert_eq!(det(&s), expect);
    }
}

// ------------------------------------ rank ------------------------------------

#[test]
fn rank_hand() {
    // hand: row 1 = 2·row 0; row 2 is independent of row 0
    assert_eq!(rank(&mat(&[&[1, 2, 3], &[2, 4, 6], &[1, 0, 1]])), 2);
    assert_eq!(rank(&mat(&[&[0, 0], &[0, 0]])), 0);
    assert_eq!(rank::<Rational>(&[]), 0);
    // hand: rank 1 (every row a multiple of (1, −1, 2, 0))
    assert_eq!(
        rank(&mat(&[&[1, -1, 2, 0], &[-3, 3, -6, 0], &[0, 0, 0, 0]])),
        1
    );
    // hand: the 4 × 4 identity with a zero column inserted
    assert_eq!(
        rank(&mat(&[
            &[1, 0, 0, 0, 0],
            &[0, 0, 1, 0, 0],
            &[0, 0, 0, 1, 0],
            &[0, 0, 0, 0, 1]
        ])),
        4
    );
}

/// Reference rank: the size of the largest square submatrix with a non-zero Laplace
/// determinant (every submatrix is tried; the matrices are tiny).
fn rank_by_minors(m: &[Vec<i64>]) -> usize {
    let rows = m.len();
    let cols = m.first().map_or(0, Vec::len);
    fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
        if k == 0 {
            return vec![vec![]];
        }
        if n < k {
            return vec![];
        }
        let mut out = subsets(n - 1, k);
        for mut s in subsets(n - 1, k - 1) {
            s.push(n - 1);
            out.push(s);
        }
        out
    }
    (1..=rows.min(cols))
        .rev()
        .find(|&k| {
            subsets(rows, k).iter().any(|rs| {
                subsets(cols, k).iter().any(|cs| {
                    let sub: Vec<Vec<i64>> = rs
                        .iter()
                        .map(|&r| cs.iter().map(|&c| m[r][c]).collect())
                        .collect();
                    laplace(&sub) != 0
                })
            })
        })
        .unwrap_or(0)
}

/// `B·C` with `B` `r × k` and `C` `k × n` random: rank at most `k`, usually deficient.
fn low_rank() -> impl Strategy<Value = Vec<Vec<i64>>> {
    (1usize..=5, 1usize..=5, 0usize..=4).prop_flat_map(|(r, n, k)| {
        (vec(vec(-3i64..=3, k), r), vec(vec(-3i64..=3, n), k)).prop_map(move |(b, c)| {
            (0..r)
                .map(|i| {
                    (0..n)
                        .map(|j| (0..k).map(|l| b[i][l] * c[l][j]).sum())
                        .collect()
                })
                .collect()
        })
    })
}

proptest! {
    #![proptest_config(config(256))]

    /// rank of products `B·C` (rank ≤ inner size): `rank`, `rank_int`, `rank_int_of`
    /// agree with the largest non-zero minor.
    #[test]
    fn rank_of_rank_deficient_products(m in low_rank()) {
        let expect = rank_by_minors(&m);
        prop_assert_eq!(rank(&to_q(&m)), expect);
        let ints: Vec<Vec<Int>> = m.iter().map(|r| r.iter().map(|&x| Int::from_i64(x)).collect()).collect();
        prop_assert_eq!(rank_int(&ints), expect);
        prop_assert_eq!(rank_int_of(&ints, 0..m.len()), expect);
        // a subset of rows: the rows at even positions
        let even: Vec<Vec<i64>> = m.iter().step_by(2).cloned().collect();
        prop_assert_eq!(rank_int_of(&ints, (0..m.len()).step_by(2)), rank_by_minors(&even));
    }

    /// Null space: each basis vector solves A x = 0, there are n − rank of them, they are
    /// independent and in reduced form (one 1 and zeros on the free columns);
    /// `null_space_int` gives primitive integer vectors of the same space.
    #[test]
    fn null_space_is_a_basis(m in low_rank()) {
        let n = m.first().map_or(0, Vec::len);
        let a = to_q(&m);
        let basis = null_space(&a, n);
        let r = rank(&a);
        prop_assert_eq!(basis.len(), n - r);
        for x in &basis {
            prop_assert!(mat_vec(&a, x).iter().all(|v| v.is_zero()));
        }
        prop_assert_eq!(rank(&basis), basis.len());
        let ones: Vec<usize> = basis.iter().map(|x| x.iter().filter(|v| **v == q(1)).count()).collect();
        prop_assert!(ones.iter().all(|&c| c >= 1));
        let ints: Vec<Vec<Int>> = m.iter().map(|r| r.iter().map(|&x| Int::from_i64(x)).collect()).collect();
        let bi = null_space_int::<Int, Rational>(&ints, n);
        prop_assert_eq!(bi.len(), basis.len());
        for x in &bi {
            let xq: Vec<Rational> = x.iter().map(Rational::from_int).collect();
            prop_assert!(mat_vec(&a, &xq).iter().all(|v| v.is_zero()));
            let g = x.iter().fold(Int::zero(), |g, v| g.gcd(v));
            prop_assert_eq!(g, Int::one());
        }
    }
}

#[test]
fn null_space_hand() {
    // hand: x + y + z = 0 has basis (−1, 1, 0), (−1, 0, 1) in reduced form
    let b = null_space(&mat(&[&[1, 1, 1]]), 3);
    assert_eq!(b, vec![vec![q(-1), q(1), q(0)], vec![q(-1), q(0), q(1)]]);
    // the empty system: the whole space, the unit vectors
    let b = null_space::<Rational>(&[], 2);
    assert_eq!(b, vec![vec![q(1), q(0)], vec![q(0), q(1)]]);
    // non-singular: trivial null space
    assert!(null_space(&mat(&[&[1, 2], &[3, 4]]), 2).is_empty());
}

// ------------------------------------ cofactor_vector ------------------------------------

#[test]
fn cofactor_vector_hand() {
    // hand: n = 2, the row (3, 5): det[[3, 5], [y1, y2]] = 3 y2 − 5 y1, so c = (−5, 3)
    assert_eq!(cofactor_vector(&mat(&[&[3, 5]])), vec![q(-5), q(3)]);
    // hand: n = 3, the cross product (1,2,3) × (4,5,6) = (2·6 − 3·5, 3·4 − 1·6, 1·5 − 2·4)
    assert_eq!(
        cofactor_vector(&mat(&[&[1, 2, 3], &[4, 5, 6]])),
        vec![q(-3), q(6), q(-3)]
    );
    // hand: e1 × e2 = e3
    assert_eq!(
        cofactor_vector(&mat(&[&[1, 0, 0], &[0, 1, 0]])),
        vec![q(0), q(0), q(1)]
    );
    // dependent rows: the zero vector
    assert_eq!(
        cofactor_vector(&mat(&[&[1, 2, 3], &[2, 4, 6]])),
        vec![q(0), q(0), q(0)]
    );
}

proptest! {
    #![proptest_config(config(256))]

    /// c is orthogonal to every row and det[rows; y] = c·y for a random rational y.
    #[test]
    fn cofactor_vector_identities(
        (rows, y) in (2usize..=6).prop_flat_map(|n| (
            vec(vec((-5i64..=5, 1i64..=3), n), n - 1),
            vec((-5i64..=5, 1i64..=3), n),
        ))
    ) {
        let rows: Vec<Vec<Rational>> = rows.iter().map(|r| r.iter().map(|&(p, d)| qr(p, d)).collect()).collect();
        let y: Vec<Rational> = y.iter().map(|&(p, d)| qr(p, d)).collect();
        let c = cofactor_vector(&rows);
        for r in &rows {
            prop_assert!(dot(r, &c).is_zero());
        }
        let mut full = rows.clone();
        full.push(y.clone());
        prop_assert_eq!(det(&full), dot(&c, &y));
        prop_assert_eq!(c.iter().all(|x| x.is_zero()), rank(&rows) < rows.len());
    }

    /// solve: A x = b exactly for non-singular A (x random, b = A x); `None` for singular A.
    #[test]
    fn solve_exact(
        (a, x) in (1usize..=6).prop_flat_map(|n| (
            vec(vec(-6i64..=6, n), n),
            vec((-5i64..=5, 1i64..=4), n),
        ))
    ) {
        let a = to_q(&a);
        let x: Vec<Rational> = x.iter().map(|&(p, d)| qr(p, d)).collect();
        let b = mat_vec(&a, &x);
        let got = solve(&a, &b);
        if det(&a).is_zero() {
            prop_assert_eq!(got, None);
        } else {
            prop_assert_eq!(got, Some(x));
        }
    }

    /// solve on rank-deficient square matrices, consistent or not: always `None`.
    #[test]
    fn solve_singular_is_none(
        (m, b) in (2usize..=5).prop_flat_map(|n| (1..n).prop_flat_map(move |k| (
            (vec(vec(-3i64..=3, k), n), vec(vec(-3i64..=3, n), k)),
            vec(-4i64..=4, n),
        )))
    ) {
        let ((bm, cm), rhs) = (m, b);
        let n = bm.len();
        let k = cm.len();
        let a: Vec<Vec<i64>> = (0..n)
            .map(|i| (0..n).map(|j| (0..k).map(|l| bm[i][l] * cm[l][j]).sum()).collect())
            .collect();
        let a = to_q(&a);
        let rhs: Vec<Rational> = rhs.iter().map(|&v| q(v)).collect();
        prop_assert_eq!(solve(&a, &rhs), None);
        // consistent right-hand side: still singular, still None
        let consistent = mat_vec(&a, &rhs);
        prop_assert_eq!(solve(&a, &consistent), None);
    }
}

#[test]
fn solve_hand() {
    // hand: 2x + y = 5, x − y = 1 gives x = 2, y = 1
    assert_eq!(
        solve(&mat(&[&[2, 1], &[1, -1]]), &[q(5), q(1)]),
        Some(vec![q(2), q(1)])
    );
    // hand: zero leading pivot, y = 3, x = 1/2
    assert_eq!(
        solve(&mat(&[&[0, 1], &[2, 0]]), &[q(3), q(1)]),
        Some(vec![qr(1, 2), q(3)])
    );
    assert_eq!(solve(&mat(&[&[1, 2], &[2, 4]]), &[q(1), q(2)]), None);
}

#[test]
fn dot_hand() {
    assert_eq!(dot(&[qr(1, 2), q(3)], &[q(4), qr(-1, 3)]), q(1));
    assert_eq!(dot::<Rational>(&[], &[]), q(0));
}

// ------------------------------------ f64 smoke test ------------------------------------

#[test]
fn f64_smoke() {
    // f64 is not the exact path: the same generic code, checked with a tolerance
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + b.abs());
    let m: Vec<Vec<f64>> = vec![
        vec![2.0, -1.0, 0.0],
        vec![1.0, 3.0, 2.0],
        vec![0.0, 1.0, 4.0],
    ];
    assert!(close(det(&m), 24.0));
    assert_eq!(rank(&m), 3);
    let x = solve(&m, &[1.0, 2.0, 3.0]).unwrap();
    let b: Vec<f64> = m.iter().map(|r| dot(r, &x)).collect();
    for (bi, e) in b.iter().zip([1.0, 2.0, 3.0]) {
        assert!(close(*bi, e));
    }
    let c = cofactor_vector(&[vec![1.0, 2.0, 3.0], vec![4.0, 5.0, 6.0]]);
    for (ci, e) in c.iter().zip([-3.0, 6.0, -3.0]) {
        assert!(close(*ci, e));
    }
    let ns = null_space(&[vec![1.0, 1.0, 1.0]], 3);
    assert_eq!(ns.len(), 2);
    for v in &ns {
        assert!(close(v.iter().sum::<f64>(), 0.0));
    }
    // Vandermonde on 0.5, 1.5, 2.5, 4: Π (x_j − x_i) = 1·2·3.5·1·2.5·1.5 = 26.25
    let xs = [0.5f64, 1.5, 2.5, 4.0];
    let v: Vec<Vec<f64>> = xs
        .iter()
        .map(|&x| (0..4).map(|j| x.powi(j)).collect())
        .collect();
    assert!(close(det(&v), 26.25));
    // a singular matrix (second row = 2 × first) is detected exactly here
    assert_eq!(solve(&[vec![1.0, 2.0], vec![2.0, 4.0]], &[1.0, 1.0]), None);
}
