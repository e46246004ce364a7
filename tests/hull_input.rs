//! The input stage of the exact hull: the fast paths that read and prepare the points
//! (short fractions in the cdd reader, the machine-integer homogeneous rows, the
//! lexicographic insertion order by doubles, the duplicate scan) against the general
//! routes they stand in for, and the 3D hull of a cube with interior points (the input the
//! extreme-points-first insertion order is for) against its hand-derived facets.
//!
//! Provenance of the expected values: every fast path is compared with `==` to the
//! general route it replaces (named in each test), which stays in the library; the cube's
//! facets and incidences are derived by hand in the test.

mod common;
use common::Lcg;
use polardual::io::{read_str, read_str_with, Format, IoError, ReadLimits};
use polardual::polytope::incremental::{first_duplicate, lex_order, point_row};
use polardual::polytope::{HullAlgorithm, Limits};
use polardual::progress::Progress;
use polardual::scalar::primitive_integer_vector;
use polardual::{ExactScalar, Generator, Int, Polytope, PolytopeError, Rational, Scalar};

/// Rationals of every kind the fast paths must tell apart: small fractions, integers,
/// zero, numerators and denominators near and beyond 2^53 and 2^62 (whose doubles
/// coincide), and huge ones (beyond i128).
fn sample(rng: &mut Lcg) -> Rational {
    let big = |e: u32, k: i64| -> Int {
        let mut s = String::from("1");
        s.push_str(&"0".repeat(e as usize));
        let x = <Int as polardual::ExactInt>::parse_decimal(&s).unwrap();
        polardual::ExactInt::add(&x, &<Int as polardual::ExactInt>::from_i64(k))
    };
    match rng.below(6) {
        0 => Rational::from_ratio(rng.below(2001) - 1000, rng.below(1000) + 1),
        1 => Rational::from_i64(rng.below(5) - 2),
        2 => Rational::from_ratio(
            (1 << 53) + rng.below(7) - 3,
            (1 << 53) + rng.below(5) - 2 + (rng.below(2) << 40),
        ),
        3 => Rational::from_ratio((1 << 62) + rng.below(5), (1 << 61) + rng.below(3)),
        4 => {
            let s = if rng.below(2) == 0 { 1 } else { -1 };
            Rational::from_ints(&big(40, s * rng.below(3)), &big(40, rng.below(3) + 1))
        }
        _ => Rational::from_ints(&big(19, rng.below(9) - 4), &big(0, rng.below(4))),
    }
}

#[test]
fn lex_order_is_the_exact_lexicographic_order() {
    // independent route: a stable sort by (is_ray, coordinates) with the exact order of
    // the rationals (what the double description sorted by before the fast path)
    let mut rng = Lcg(1);
    for case in 0..200 {
        let n = 1 + rng.below(60) as usize;
        let d = 1 + rng.below(4) as usize;
        // few distinct values per coordinate, so that ties go deep into the rows
        let pool: Vec<Rational> = (0..1 + rng.below(6)).map(|_| sample(&mut rng)).collect();
        let coords: Vec<Vec<Rational>> = (0..n)
            .map(|_| {
                (0..d)
                    .map(|_| pool[rng.below(pool.len() as u64) as usize].clone())
                    .collect()
            })
            .collect();
        let is_ray: Vec<bool> = (0..n).map(|_| rng.below(4) == 0).collect();
        let mut want: Vec<usize> = (0..n).collect();
        want.sort_by(|&i, &j| {
            is_ray[i]
                .cmp(&is_ray[j])
                .then_with(|| coords[i].cmp(&coords[j]))
        });
        assert_eq!(lex_order(&coords, &is_ray), want, "case {case}");
    }
}

#[test]
fn lex_order_separates_rationals_with_the_same_double() {
    // 2^60 + 1 and 2^60 + 2 have the same nearest double 2^60; by hand: (2^60+1)/1 <
    // (2^60+2)/1, and the second coordinate decides between rows equal on the first
    let a = Rational::from_i64((1 << 60) + 2);
    let b = Rational::from_i64((1 << 60) + 1);
    assert_eq!(a.to_f64(), b.to_f64());
    let coords = vec![
        vec![a.clone(), Rational::from_i64(0)],
        vec![b.clone(), Rational::from_i64(1)],
        vec![b.clone(), Rational::from_i64(0)],
    ];
    assert_eq!(lex_order(&coords, &[false; 3]), vec![2, 1, 0]);
}

#[test]
fn point_row_is_the_primitive_integer_vector() {
    // independent route: `primitive_integer_vector` of (1, x) by big integers
    let mut rng = Lcg(2);
    for case in 0..2000 {
        let d = 1 + rng.below(5) as usize;
        let x: Vec<Rational> = (0..d).map(|_| sample(&mut rng)).collect();
        let mut h = vec![Rational::one()];
        h.extend(x.iter().cloned());
        assert_eq!(
            point_row(&x),
            primitive_integer_vector(&h),
            "case {case}: {x:?}"
        );
    }
    // by hand: (1/2, -2/3, 0) -> lcm 6: (6, 3, -4, 0), gcd 1
    let x = [
        Rational::from_ratio(1, 2),
        Rational::from_ratio(-2, 3),
        Rational::zero(),
    ];
    let want: Vec<Int> = [6, 3, -4, 0]
        .iter()
        .map(|&v| <Int as polardual::ExactInt>::from_i64(v))
        .collect();
    assert_eq!(point_row(&x), want);
}

#[test]
fn first_duplicate_is_the_first_repeated_row() {
    // independent route: the quadratic scan
    let mut rng = Lcg(3);
    for case in 0..300 {
        let n = rng.below(30) as usize;
        let rows: Vec<Vec<Int>> = (0..n)
            .map(|_| {
                (0..2)
                    .map(|_| <Int as polardual::ExactInt>::from_i64(rng.below(4)))
                    .collect()
            })
            .collect();
        let want = (0..n).find_map(|r| (0..r).find(|&f| rows[f] == rows[r]).map(|f| (r, f)));
        assert_eq!(first_duplicate(&rows), want, "case {case}");
    }
}

fn point(v: &[(i64, i64)]) -> Generator<Rational> {
    Generator::Point(v.iter().map(|&(p, q)| Rational::from_ratio(p, q)).collect())
}

#[test]
fn errors_keep_their_row_order() {
    // by hand: row 2 repeats row 0 (1/2 = 2/4), row 3 has the wrong length
    let dup_then_short = [
        point(&[(1, 2), (0, 1)]),
        point(&[(1, 1), (0, 1)]),
        point(&[(2, 4), (0, 1)]),
        point(&[(1, 1)]),
    ];
    assert_eq!(
        Polytope::from_vertices(
            &dup_then_short
                .iter()
                .map(|g| g.coords().to_vec())
                .collect::<Vec<_>>()
        )
        .unwrap_err(),
        PolytopeError::Duplicate { row: 2, first: 0 }
    );
    // the short row first: it is reported, although a duplicate comes later
    let short_then_dup = vec![
        point(&[(1, 2), (0, 1)]),
        point(&[(1, 1)]),
        point(&[(2, 4), (0, 1)]),
    ];
    assert_eq!(
        Polytope::from_generators(&short_then_dup).unwrap_err(),
        PolytopeError::WrongLength {
            row: 1,
            expected: 2,
            got: 1
        }
    );
    // a zero ray after a duplicate: the duplicate (rows 1 and 0 are both (0, 1))
    let dup_then_zero = vec![
        point(&[(0, 1), (1, 1)]),
        point(&[(0, 5), (3, 3)]),
        Generator::Ray(vec![Rational::zero(), Rational::zero()]),
    ];
    assert_eq!(
        Polytope::from_generators(&dup_then_zero).unwrap_err(),
        PolytopeError::Duplicate { row: 1, first: 0 }
    );
}

fn cdd(rows: &str, m: usize) -> String {
    format!("V-representation\nbegin\n{m} 3 rational\n{rows}end\n")
}

#[test]
fn short_fractions_read_as_the_general_parser_reads_them() {
    // independent route: `io::parse_number`, the general number parser, on each token
    let tokens = [
        "0",
        "-0",
        "7",
        "-12/8",
        "007/010",
        "123456789012345678",
        "-123456789012345678/999999999999999999",
        "1234567890123456789",
        "1/1234567890123456789",
        "+3",
        "0.25",
        "-1e3",
        "1/3",
    ];
    let mut rows = String::new();
    for t in &tokens {
        rows.push_str(&format!("1 {t} {t}\n"));
    }
    let parsed = read_str::<Rational>("t.ext", &cdd(&rows, tokens.len()), Some(Format::Cdd(None)))
        .unwrap()
        .into_generators()
        .unwrap();
    for (t, g) in tokens.iter().zip(&parsed) {
        let x: Rational = polardual::io::parse_number(t).unwrap();
        assert_eq!(g.coords(), &[x.clone(), x], "{t}");
    }
}

#[test]
fn short_fractions_keep_the_readers_errors() {
    let err = |text: &str, limits: &ReadLimits| -> String {
        match read_str_with::<Rational>("t.ext", text, Some(Format::Cdd(None)), limits) {
            Err(IoError::Parse { error, .. }) => error.to_string(),
            other => panic!("expected a parse error, got {other:?}"),
        }
    };
    let limits = ReadLimits::default();
    // by hand: the zero denominator and the sign-only token are errors of the general
    // parser (the fast path leaves them to it)
    assert!(err(&cdd("1 1/0 2\n", 1), &limits).contains("zero denominator"));
    assert!(err(&cdd("1 - 2\n", 1), &limits).contains("not a number"));
    // a digit limit of 2: `123` has 3 digits, `1/123` has 3 in its denominator
    let mut tight = ReadLimits::default();
    tight.number.max_digits = 2;
    for row in ["1 123 2\n", "1 1/123 2\n"] {
        let e = err(&cdd(row, 1), &tight);
        assert!(
            e.contains("3 digits, more than the limit of 2"),
            "{row}: {e}"
        );
    }
    assert_eq!(
        read_str_with::<Rational>(
            "t.ext",
            &cdd("1 12 -99/10\n", 1),
            Some(Format::Cdd(None)),
            &tight
        )
        .unwrap()
        .len(),
        1
    );
}

#[test]
fn cube_with_interior_points_has_the_six_cube_facets() {
    // [-1,1]^3: the 8 corners, then 500 points strictly inside and the 6 face centres.
    // By hand: the facets are x_i <= 1 and -x_i <= 1, each through the 4 corners with
    // that coordinate and its face centre; the interior points are on no facet.
    let mut rng = Lcg(4);
    let mut pts: Vec<Vec<Rational>> = Vec::new();
    for m in 0..8 {
        pts.push(
            (0..3)
                .map(|i| Rational::from_i64(if m >> i & 1 == 1 { 1 } else { -1 }))
                .collect(),
        );
    }
    let mut seen = std::collections::BTreeSet::new();
    while pts.len() < 508 {
        let q: Vec<i64> = (0..3).map(|_| 2 + rng.below(999)).collect();
        let p: Vec<Rational> = q
            .iter()
            .map(|&q| Rational::from_ratio(rng.below(2 * q as u64 - 1) - (q - 1), q))
            .collect();
        if seen.insert(p.clone()) {
            pts.push(p);
        }
    }
    for i in 0..3 {
        for s in [1, -1] {
            let mut c = vec![Rational::zero(); 3];
            c[i] = Rational::from_i64(s);
            pts.push(c);
        }
    }
    for alg in [
        HullAlgorithm::Incremental,
        HullAlgorithm::Auto,
        HullAlgorithm::Dd,
    ] {
        let limits = Limits {
            algorithm: alg,
            ..Limits::default()
        };
        let gens: Vec<Generator<Rational>> = pts.iter().cloned().map(Generator::Point).collect();
        let p = Polytope::from_generators_with(&gens, &limits, &Progress::none()).unwrap();
        assert_eq!(p.facets().len(), 6, "{alg:?}");
        assert_eq!(p.vertices().len(), 8, "{alg:?}");
        for (f, on) in p.facets().iter().zip(p.facet_vertices()) {
            // a_i = ±1 on one coordinate, b = 1
            let k = (0..3).find(|&k| !f.a[k].is_zero()).unwrap();
            let s = f.a[k].clone();
            assert!(
                s == Rational::one() || s == Rational::from_i64(-1),
                "{alg:?} {f:?}"
            );
            assert_eq!(f.b, Rational::one(), "{alg:?}");
            assert!((0..3).all(|j| j == k || f.a[j].is_zero()), "{alg:?} {f:?}");
            let want: Vec<usize> = (0..p.vertices().len())
                .filter(|&v| p.vertices()[v][k] == s)
                .collect();
            assert_eq!(on, &want, "{alg:?} {f:?}");
        }
        // the input rows on each facet: 4 corners and the face centre (row roles)
        let redundant = p.redundant_rows();
        assert_eq!(redundant.len(), 500 + 6, "{alg:?}");
        assert!(redundant.iter().all(|&r| r >= 8), "{alg:?}");
    }
}
