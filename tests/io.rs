//! Integration tests of `polardual::io`: number syntax, the cdd / OFF / JSON readers, the
//! writers' round trips, file dispatch and error messages, and property tests.
//!
//! Every expected value is derived by hand in the comment next to it.

use polardual::io::{
    fuzz_parse, parse_number, parse_number_with, read_cdd, read_cdd_with, read_file, read_json,
    read_json_with, read_off, read_str, sniff, write_ext_rows, write_ine_rows, ErrorKind, Format,
    IoError, Kind, NumberError, NumberLimits, ParseError, Parsed, ReadLimits, Rows,
};
use polardual::{Generator, Inequality, Rational, Scalar};
use proptest::prelude::*;
use std::path::PathBuf;

fn r(p: i64, q: i64) -> Rational {
    Rational::from_ratio(p, q)
}
fn z(n: i64) -> Rational {
    Rational::from_i64(n)
}
fn zs(v: &[i64]) -> Vec<Rational> {
    v.iter().map(|&n| z(n)).collect()
}
fn num(s: &str) -> Result<Rational, NumberError> {
    parse_number::<Rational>(s)
}
fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/io")
        .join(name)
}
fn cdd(text: &str, hint: Option<Kind>) -> Result<Parsed<Rational>, ParseError> {
    read_cdd::<Rational>(text, hint)
}
/// The error of a cdd text that must fail: (line, kind).
fn cdd_err(text: &str, hint: Option<Kind>) -> (Option<usize>, ErrorKind) {
    match cdd(text, hint) {
        Ok(p) => panic!("expected an error, read {p:?}"),
        Err(e) => (e.line, e.kind),
    }
}
fn gens(p: &Parsed<Rational>) -> &[Generator<Rational>] {
    match &p.rows {
        Rows::Generators(g) => g,
        Rows::Inequalities(_) => panic!("expected generators"),
    }
}
fn ineqs(p: &Parsed<Rational>) -> &[Inequality<Rational>] {
    match &p.rows {
        Rows::Inequalities(h) => h,
        Rows::Generators(_) => panic!("expected inequalities"),
    }
}
fn pt(v: &[i64]) -> Generator<Rational> {
    Generator::Point(zs(v))
}
fn ray(v: &[i64]) -> Generator<Rational> {
    Generator::Ray(zs(v))
}
fn ineq(a: &[i64], b: i64) -> Inequality<Rational> {
    Inequality { a: zs(a), b: z(b) }
}

// ---------------------------------------------------------------- number syntax

#[test]
fn numbers_integers_and_fractions() {
    assert_eq!(num("-12"), Ok(z(-12)));
    assert_eq!(num("+3"), Ok(z(3)));
    assert_eq!(num("007"), Ok(z(7))); // leading zeros are just digits
    assert_eq!(num("-0"), Ok(z(0)));
    assert_eq!(num("-3/4"), Ok(r(-3, 4)));
    assert_eq!(num("+3/4"), Ok(r(3, 4)));
    assert_eq!(num("6/8"), Ok(r(3, 4))); // 6/8 = 3/4 in lowest terms
    assert_eq!(num("0/5"), Ok(z(0)));
    assert_eq!(num("  5/1 \t"), Ok(z(5))); // surrounding whitespace is trimmed
}

#[test]
fn numbers_decimals_are_exact() {
    assert_eq!(num("0.1"), Ok(r(1, 10))); // 1/10, not the double 0.1000000000000000055…
    assert_eq!(num(".5"), Ok(r(1, 2)));
    assert_eq!(num("5."), Ok(z(5)));
    assert_eq!(num("1.50"), Ok(r(3, 2))); // 150/100
    assert_eq!(num("-0.125"), Ok(r(-1, 8))); // 125/1000 = 1/8
    assert_eq!(num("1e-3"), Ok(r(1, 1000)));
    assert_eq!(num("2.5E+4"), Ok(z(25000))); // 25 · 10^(4−1)
    assert_eq!(num("-1.25e2"), Ok(z(-125))); // 125 · 10^(2−2)
    assert_eq!(num("1e+0"), Ok(z(1)));
    assert_eq!(num("12.5e-1"), Ok(r(5, 4))); // 125 · 10^(−1−1) = 125/100
    assert_eq!(num("3e0004"), Ok(z(30000))); // leading zeros in the exponent
                                             // 0.3333333333333333333333 (22 threes) = 3333333333333333333333 / 10^22, beyond f64.
    let third22 = num("0.3333333333333333333333").unwrap();
    assert_eq!(
        third22,
        Rational::from_decimal_ratio("3333333333333333333333", "10000000000000000000000").unwrap()
    );
    assert_ne!(third22, r(1, 3));
}

#[test]
fn numbers_rejected() {
    for s in [
        "nan",
        "NaN",
        "-nan",
        "inf",
        "-inf",
        "+INF",
        "Infinity",
        "-infinity",
        "iNfInItY",
    ] {
        assert_eq!(num(s), Err(NumberError::NanOrInfinity), "{s}");
    }
    assert_eq!(num(""), Err(NumberError::Empty));
    assert_eq!(num("   "), Err(NumberError::Empty));
    assert!(matches!(
        num("1/0"),
        Err(NumberError::ZeroDenominator { .. })
    ));
    assert!(matches!(
        num("-7/000"),
        Err(NumberError::ZeroDenominator { .. })
    ));
    for s in [
        "0x10", "0x1e5", "1//2", "1e", "1e+", "e5", "--1", "+-1", "-", "+", ".", "1.2.3", "1/-2",
        "1.5/2", "1/2e3", "1/", "/2", "1 2", "1_000", "1,5", "١", "1e5e3", "1.e", "abc", "∞",
    ] {
        assert!(
            matches!(num(s), Err(NumberError::Malformed { .. })),
            "{s:?} gave {:?}",
            num(s)
        );
    }
}

#[test]
fn numbers_limits() {
    let d = NumberLimits::default();
    assert_eq!(d.max_digits, 10_000);
    assert_eq!(d.max_exponent, 10_000);
    // 10 000 digits are allowed, 10 001 are not.
    assert!(num(&"9".repeat(10_000)).is_ok());
    assert_eq!(
        num(&"9".repeat(10_001)),
        Err(NumberError::TooManyDigits {
            digits: 10_001,
            limit: 10_000
        })
    );
    assert!(matches!(
        num(&format!("1/{}", "3".repeat(10_001))),
        Err(NumberError::TooManyDigits { .. })
    ));
    assert!(matches!(
        num(&format!("0.{}", "3".repeat(10_000))),
        Err(NumberError::TooManyDigits { digits: 10_001, .. })
    ));
    // |exponent| ≤ 10 000.
    let big = num("1e10000").unwrap();
    assert_eq!(big.to_exact_string(), format!("1{}", "0".repeat(10_000)));
    let tiny = num("1e-10000").unwrap();
    assert_eq!(tiny.to_exact_string(), format!("1/1{}", "0".repeat(10_000)));
    let too = Err(NumberError::ExponentTooLarge { limit: 10_000 });
    assert_eq!(num("1e10001"), too);
    assert_eq!(num("1e-10001"), too);
    assert_eq!(num("1e1000000000"), too); // never builds 10^(10^9)
    assert_eq!(num("1e99999999999999999999999999"), too);
    // Custom limits.
    let small = NumberLimits {
        max_digits: 3,
        max_exponent: 2,
    };
    assert_eq!(parse_number_with::<Rational>("123", &small), Ok(z(123)));
    assert!(parse_number_with::<Rational>("1234", &small).is_err());
    assert_eq!(parse_number_with::<Rational>("1e2", &small), Ok(z(100)));
    assert_eq!(
        parse_number_with::<Rational>("1e3", &small),
        Err(NumberError::ExponentTooLarge { limit: 2 })
    );
}

#[test]
fn number_error_messages() {
    assert_eq!(
        num("nan").unwrap_err().to_string(),
        "NaN or infinity is not a number here"
    );
    let m = num("1e").unwrap_err().to_string();
    assert!(m.contains("`1e`") && m.contains("exponent"), "{m}");
    assert!(num("1e10001")
        .unwrap_err()
        .to_string()
        .contains("max_exponent"));
    // Long garbage is shortened in the message.
    let m = num(&"x".repeat(1000)).unwrap_err().to_string();
    assert!(m.len() < 250, "{m}");
}

// ---------------------------------------------------------------- cdd

#[test]
fn cdd_cube_fixture() {
    let p = read_file::<Rational>(&data("cube.ext")).unwrap();
    assert_eq!(p.kind(), Kind::V);
    assert_eq!(p.dim, 3);
    assert!(p.file.ends_with("cube.ext"));
    // The eight rows of the file, in order: x varies fastest, then y, then z.
    let expected: Vec<_> = [
        [-1, -1, -1],
        [1, -1, -1],
        [-1, 1, -1],
        [1, 1, -1],
        [-1, -1, 1],
        [1, -1, 1],
        [-1, 1, 1],
        [1, 1, 1],
    ]
    .iter()
    .map(|v| pt(v))
    .collect();
    assert_eq!(gens(&p), expected.as_slice());
    // Lines 8–11, the comment on line 12, 13, the blank line 14, then 15–17.
    assert_eq!(p.lines, vec![8, 9, 10, 11, 13, 15, 16, 17]);
    assert!(p.linearity.is_empty());
}

#[test]
fn cdd_cross_polytope_fixture_with_trailing_options() {
    let p = read_file::<Rational>(&data("cross.ine")).unwrap();
    assert_eq!(p.kind(), Kind::H);
    assert_eq!(p.dim, 3);
    // Row "1 c1 c2 c3" is 1 + c·y ≥ 0, i.e. (−c)·y ≤ 1.
    let h = ineqs(&p);
    assert_eq!(h.len(), 8);
    assert_eq!(h[0], ineq(&[-1, -1, -1], 1));
    assert_eq!(h[1], ineq(&[1, -1, -1], 1));
    assert_eq!(h[7], ineq(&[1, 1, 1], 1));
    // Lines 1–2 comments, 3 title, 4 keyword, 5 begin, 6 header, 7–14 the rows.
    assert_eq!(p.lines, (7..=14).collect::<Vec<_>>());
}

#[test]
fn cdd_real_numtype_decimals_and_homogeneous_point() {
    let p = read_file::<Rational>(&data("square_real.ext")).unwrap();
    let t = r(1, 10);
    assert_eq!(
        gens(&p),
        &[
            Generator::Point(vec![z(0), z(0)]),
            Generator::Point(vec![t.clone(), z(0)]), // 1.0e-1 = 1/10
            Generator::Point(vec![t.clone(), t.clone()]), // .1 and 1.0E-1
            Generator::Point(vec![z(0), t.clone()]),
            Generator::Point(vec![r(1, 2), r(1, 2)]), // "2 1 1" is the point (1/2, 1/2)
        ]
    );
}

#[test]
fn cdd_linearity_h_equalities() {
    let p = read_file::<Rational>(&data("triangle_linearity.ine")).unwrap();
    assert_eq!(p.linearity, vec![0]); // "linearity 1 1": row 1 (1-based) = index 0
                                      // Row "1 -1 -1 -1": 1 − x − y − z ≥ 0, i.e. x + y + z ≤ 1.
    assert_eq!(ineqs(&p)[0], ineq(&[1, 1, 1], 1));
    // Row "0 1 0 0": x ≥ 0, i.e. −x ≤ 0.
    assert_eq!(ineqs(&p)[1], ineq(&[-1, 0, 0], 0));
    let lines = p.lines.clone();
    assert_eq!(p.line_of_row(4), Some(lines[0])); // the appended reverse row
    assert_eq!(p.line_of_row(5), None);
    let h = p.into_inequalities().unwrap();
    // The equality becomes two inequalities: x+y+z ≤ 1 (row 0) and −x−y−z ≤ −1 (appended).
    assert_eq!(h.len(), 5);
    assert_eq!(h[0], ineq(&[1, 1, 1], 1));
    assert_eq!(h[4], ineq(&[-1, -1, -1], -1));
}

#[test]
fn cdd_linearity_v_lines() {
    let p = read_file::<Rational>(&data("halfplane_line.ext")).unwrap();
    assert_eq!(p.linearity, vec![1]);
    assert!(p.clone().into_inequalities().is_none());
    let g = p.into_generators().unwrap();
    // Rows as read, then −(1, 0) for the line along x.
    assert_eq!(
        g,
        vec![pt(&[0, 0]), ray(&[1, 0]), ray(&[0, 1]), ray(&[-1, 0])]
    );
}

#[test]
fn cdd_hint_decides_without_keyword() {
    let p = read_file::<Rational>(&data("nokeyword.ine")).unwrap();
    // Row "1 -1 0": 1 − x ≥ 0, i.e. x ≤ 1.
    assert_eq!(ineqs(&p)[0], ineq(&[1, 0], 1));
    let text = "begin\n1 3 integer\n1 2 3\nend\n";
    assert_eq!(gens(&cdd(text, Some(Kind::V)).unwrap()), &[pt(&[2, 3])]);
    // H row "1 2 3": 1 + 2x + 3y ≥ 0, i.e. −2x − 3y ≤ 1.
    assert_eq!(
        ineqs(&cdd(text, Some(Kind::H)).unwrap()),
        &[ineq(&[-2, -3], 1)]
    );
    // A keyword in the file wins over the hint.
    let text = "V-representation\nbegin\n1 3 integer\n1 2 3\nend\n";
    assert_eq!(cdd(text, Some(Kind::H)).unwrap().kind(), Kind::V);
}

#[test]
fn cdd_free_text_and_case() {
    // Titles, "filename:", comments with keywords in them and blank lines before begin.
    let text = "my polytope\nfilename: x.ext\n* H-representation (only a comment)\n\nv-representation\nBEGIN\n1 2 Integer\n1 5\nEND\n";
    let p = cdd(text, None).unwrap();
    assert_eq!(p.kind(), Kind::V);
    assert_eq!(p.dim, 1); // d = 1 is accepted here; the polytope layer rejects it
    assert_eq!(gens(&p), &[pt(&[5])]);
    assert_eq!(p.lines, vec![8]);
}

#[test]
fn cdd_error_empty_and_no_begin() {
    assert_eq!(cdd_err("", None), (None, ErrorKind::Empty));
    assert_eq!(
        cdd_err("\n  \n* only comments\n", None),
        (None, ErrorKind::Empty)
    );
    assert_eq!(
        cdd_err("V-representation\n2 3 integer\n1 0 0\n", None),
        (None, ErrorKind::NoBegin)
    );
    // No keyword, no hint: reported at the `begin` line (3).
    assert_eq!(
        cdd_err("* x\n\nbegin\n1 2 integer\n1 1\nend\n", None),
        (Some(3), ErrorKind::NoRepresentation)
    );
    assert_eq!(
        cdd_err("V-representation\nH-representation\nbegin\n", None),
        (Some(2), ErrorKind::ConflictingRepresentation)
    );
}

#[test]
fn cdd_error_header() {
    let h = |hdr: &str| {
        cdd_err(
            &format!("V-representation\nbegin\n{hdr}\n1 0 0\nend\n"),
            None,
        )
    };
    assert!(matches!(h("2 3"), (Some(3), ErrorKind::BadHeader { .. })));
    assert!(matches!(
        h("2 3 integer extra"),
        (Some(3), ErrorKind::BadHeader { .. })
    ));
    assert!(matches!(
        h("x 3 integer"),
        (Some(3), ErrorKind::BadCount { what, .. }) if what.starts_with("m ")
    ));
    assert!(matches!(
        h("1 -3 integer"),
        (Some(3), ErrorKind::BadCount { what, .. }) if what.starts_with("n ")
    ));
    assert!(matches!(
        h("0 3 integer"),
        (Some(3), ErrorKind::BadCount { .. })
    ));
    assert!(matches!(
        h("1.5 3 integer"),
        (Some(3), ErrorKind::BadCount { .. })
    ));
    assert_eq!(
        h("1 1 integer"),
        (Some(3), ErrorKind::TooFewColumns { n: 1 })
    );
    assert!(
        matches!(h("1 3 float"), (Some(3), ErrorKind::UnknownNumtype { numtype }) if numtype == "float")
    );
    // The file ends right after begin: reported at the last line.
    assert!(matches!(
        cdd_err("V-representation\nbegin\n\n", None),
        (Some(3), ErrorKind::BadHeader { .. })
    ));
}

#[test]
fn cdd_error_limits_before_allocation() {
    let text = |m: &str, n: &str| format!("V-representation\nbegin\n{m} {n} integer\n1 0 0\nend\n");
    // m beyond 1 000 000 (the default, io::ReadLimits::max_rows) and beyond u64.
    assert!(matches!(
        cdd_err(&text("1000001", "3"), None),
        (
            Some(3),
            ErrorKind::LimitExceeded {
                limit: 1_000_000,
                ..
            }
        )
    ));
    assert!(matches!(
        cdd_err(&text("99999999999999999999999999999", "3"), None),
        (Some(3), ErrorKind::LimitExceeded { .. })
    ));
    // n beyond 1000.
    assert!(matches!(
        cdd_err(&text("1", "1001"), None),
        (Some(3), ErrorKind::LimitExceeded { limit: 1000, .. })
    ));
    // m at the limit with a single row: fails fast on the missing rows, allocating nothing
    // for the 1 000 000 promised ones.
    assert_eq!(
        cdd_err(&text("1000000", "3"), None),
        (
            Some(5),
            ErrorKind::TooFewRows {
                expected: 1_000_000,
                got: 1,
                at_eof: false
            }
        )
    );
    // Custom limits.
    let small = ReadLimits {
        max_rows: 2,
        max_columns: 3,
        ..ReadLimits::default()
    };
    assert!(read_cdd_with::<Rational>(&text("2", "3"), None, &small).is_err()); // too few rows, but m ok
    let e = read_cdd_with::<Rational>(&text("3", "3"), None, &small).unwrap_err();
    assert!(matches!(e.kind, ErrorKind::LimitExceeded { limit: 2, .. }));
}

#[test]
fn cdd_error_rows() {
    let v = |body: &str| format!("V-representation\nbegin\n2 3 rational\n{body}");
    // Rows are a stream of numbers (as cddlib reads them): "1 0 0" is row 0 and "1 2" the
    // start of row 1, which `end` on line 6 cuts short at 2 of 3 entries.
    assert_eq!(
        cdd_err(&v("1 0 0\n1 2\nend\n"), None),
        (
            Some(6),
            ErrorKind::ShortLastRow {
                row: 1,
                start: 5,
                expected: 3,
                got: 2,
                at_eof: false
            }
        )
    );
    // "1 0 0 0": row 0 is "1 0 0", row 1 starts with "0" and the file ends (line 4).
    assert_eq!(
        cdd_err(&v("1 0 0 0\n"), None),
        (
            Some(4),
            ErrorKind::ShortLastRow {
                row: 1,
                start: 4,
                expected: 3,
                got: 1,
                at_eof: true
            }
        )
    );
    // Bad number: row 1, entry 2 ("1/0") on line 5.
    assert!(matches!(
        cdd_err(&v("1 0 0\n1 0 1/0\nend\n"), None),
        (
            Some(5),
            ErrorKind::BadNumber {
                row: 1,
                entry: 2,
                error: NumberError::ZeroDenominator { .. }
            }
        )
    ));
    assert!(matches!(
        cdd_err(&v("1 nan 0\n"), None),
        (
            Some(4),
            ErrorKind::BadNumber {
                row: 0,
                entry: 1,
                error: NumberError::NanOrInfinity
            }
        )
    ));
    // Fewer rows than m before `end` (line 5) and before the end of the file (line 4).
    assert_eq!(
        cdd_err(&v("1 0 0\nend\n"), None),
        (
            Some(5),
            ErrorKind::TooFewRows {
                expected: 2,
                got: 1,
                at_eof: false
            }
        )
    );
    assert_eq!(
        cdd_err(&v("1 0 0\n"), None),
        (
            Some(4),
            ErrorKind::TooFewRows {
                expected: 2,
                got: 1,
                at_eof: true
            }
        )
    );
    // More rows than m: the third row (line 6) sits where `end` was expected.
    assert_eq!(
        cdd_err(&v("1 0 0\n1 1 0\n1 0 1\nend\n"), None),
        (Some(6), ErrorKind::TooManyRows { expected: 2 })
    );
    // Missing `end`: reported at the last line (6, a blank line).
    assert_eq!(
        cdd_err(&v("1 0 0\n1 1 0\n\n"), None),
        (Some(6), ErrorKind::MissingEnd)
    );
    // Negative leading entry in a V-row.
    assert_eq!(
        cdd_err(&v("1 0 0\n-1 1 0\nend\n"), None),
        (Some(5), ErrorKind::NegativeLeadingEntry { row: 1 })
    );
}

#[test]
fn cdd_error_linearity() {
    let t = |lin: &str, kind: &str| {
        format!("{kind}-representation\n{lin}\nbegin\n2 3 integer\n1 0 0\n0 1 0\nend\n")
    };
    assert_eq!(
        cdd_err(&t("linearity 1 3", "V"), None),
        (
            Some(2),
            ErrorKind::LinearityOutOfRange {
                index: "3".into(),
                m: 2
            }
        )
    );
    assert!(matches!(
        cdd_err(&t("linearity 1 0", "H"), None),
        (Some(2), ErrorKind::LinearityOutOfRange { .. })
    ));
    assert!(matches!(
        cdd_err(&t("linearity 1 -1", "H"), None),
        (Some(2), ErrorKind::LinearityOutOfRange { .. })
    ));
    assert!(matches!(
        cdd_err(&t("linearity 2 1", "H"), None),
        (Some(2), ErrorKind::BadLinearity { .. })
    ));
    assert!(matches!(
        cdd_err(&t("linearity", "H"), None),
        (Some(2), ErrorKind::BadLinearity { .. })
    ));
    assert!(matches!(
        cdd_err(&t("linearity x 1", "H"), None),
        (Some(2), ErrorKind::BadLinearity { .. })
    ));
    assert!(matches!(
        cdd_err(&t("linearity 1 1\nlinearity 1 2", "H"), None),
        (Some(3), ErrorKind::BadLinearity { .. })
    ));
    // A V linearity row must be a ray: row 1 (line 5) is the point (0, 0).
    assert_eq!(
        cdd_err(&t("linearity 1 1", "V"), None),
        (Some(5), ErrorKind::LinearityPoint { row: 0 })
    );
    // Repeated indices are merged.
    let p = cdd(&t("linearity 3 2 2 1", "H"), None).unwrap();
    assert_eq!(p.linearity, vec![0, 1]);
}

#[test]
fn cdd_and_lrs_options_that_change_the_polyhedron_are_read_as_the_peers_read_them() {
    // The unit square 0 ≤ x, y ≤ 1 as rows `b c…` (b + c·y ≥ 0), one option added.
    let square = |pre: &str, post: &str| {
        format!(
            "H-representation\n{pre}begin\n4 3 integer\n0 1 0\n0 0 1\n1 -1 0\n1 0 -1\nend\n{post}"
        )
    };
    // `linearity` after `end`: cddlib (dd_ProcessCommandLine) and lrs (its options after
    // `end`) both make row 3 (x ≤ 1, 0-based 2) an equality; before this reading the file
    // was the square, for both peers the segment x = 1 (lrslib's `perm4.ine` is written so)
    let p = cdd(&square("", "linearity 1 3\n"), None).unwrap();
    assert_eq!(p.linearity, vec![2]);
    // cddlib's synonyms, before `begin` and after `end`
    for (pre, post) in [
        ("equality 1 3\n", ""),
        ("partial_enum 1 3\n", ""),
        ("", "equality 1 3\n"),
        ("", "* a comment\n\npartial_enum 1 3\nincidence\n"),
    ] {
        assert_eq!(
            cdd(&square(pre, post), None).unwrap().linearity,
            vec![2],
            "{pre:?} {post:?}"
        );
    }
    // given twice with the same rows (lrslib's perm5–9.ine repeat theirs after `end`): the
    // one reading of both peers
    for (pre, post) in [
        ("linearity 1 3\n", "linearity 1 3\n"),
        ("linearity 1 3\nequality 1 3\n", ""),
    ] {
        assert_eq!(cdd(&square(pre, post), None).unwrap().linearity, vec![2]);
    }
    // other rows (in either place): an error on the second, never a choice of one (cddlib
    // takes the union, lrs the last)
    assert!(matches!(
        cdd_err(&square("linearity 1 3\n", "linearity 1 4\n"), None),
        (Some(10), ErrorKind::BadLinearity { .. })
    ));
    // after `end` the range is the rows read (4), the line the option's
    assert_eq!(
        cdd_err(&square("", "linearity 1 5\n"), None),
        (
            Some(9),
            ErrorKind::LinearityOutOfRange {
                index: "5".into(),
                m: 4
            }
        )
    );
    // a V linearity row after `end` must be a ray too: row 1 (line 4) is a point
    let v = "V-representation\nbegin\n2 3 integer\n1 0 0\n0 1 0\nend\nlinearity 1 1\n";
    assert_eq!(
        cdd_err(v, None),
        (Some(4), ErrorKind::LinearityPoint { row: 0 })
    );
    let v_ray = "V-representation\nbegin\n2 3 integer\n1 0 0\n0 1 0\nend\nlinearity 1 2\n";
    assert_eq!(cdd(v_ray, None).unwrap().linearity, vec![1]);
    // lrs's `nonnegative` before `begin`: the rows x_i ≥ 0 (`0 e_i`, i.e. −e_i·y ≤ 0)
    // appended, on the option's line (lrs's kq20_11.ine and zfw91.ine use it)
    let nn = "H-representation\nnonnegative\nbegin\n2 3 integer\n1 -1 0\n1 0 -1\nend\n";
    let p = cdd(nn, None).unwrap();
    assert_eq!(
        ineqs(&p),
        &[
            ineq(&[1, 0], 1),
            ineq(&[0, 1], 1),
            ineq(&[-1, 0], 0),
            ineq(&[0, -1], 0)
        ]
    );
    assert_eq!(p.lines, vec![5, 6, 2, 2]);
    // … an H option only (lrs: "for H-representations only")
    let nn_v = "V-representation\nnonnegative\nbegin\n1 3 integer\n1 0 0\nend\n";
    assert!(matches!(
        cdd_err(nn_v, None),
        (Some(2), ErrorKind::BadOption { .. })
    ));
    // … after `end` lrs skips it ("must come before begin"): so do we
    let p = cdd(&square("", "nonnegative\n"), None).unwrap();
    assert_eq!(ineqs(&p).len(), 4);
    // lrs's `hull` before `begin` is the V keyword
    let hull = "hull\nbegin\n1 3 integer\n1 0 0\nend\n";
    assert_eq!(cdd(hull, Some(Kind::H)).unwrap().kind(), Kind::V);
    // … alone on its line: a title that starts with the word stays free text
    let title = "hull of a square\nH-representation\nbegin\n1 3 integer\n1 0 0\nend\n";
    assert_eq!(cdd(title, None).unwrap().kind(), Kind::H);
    assert_eq!(
        cdd_err(
            "hull\nH-representation\nbegin\n1 3 integer\n1 0 0\nend\n",
            None
        ),
        (Some(2), ErrorKind::ConflictingRepresentation)
    );
    // cddlib's `hull` after `end` reads the rows as V, lrs ignores it: refused for H, a
    // no-op for V
    assert!(matches!(
        cdd_err(&square("", "hull\n"), None),
        (Some(9), ErrorKind::BadOption { .. })
    ));
    let v_hull = "V-representation\nbegin\n1 3 integer\n1 0 0\nend\nhull\n";
    assert_eq!(cdd(v_hull, None).unwrap().kind(), Kind::V);
    // options that do not change the polyhedron stay ignored (an objective row on two
    // lines, lrs's projection and printing options)
    let p = cdd(
        &square("", "maximize\n0 1\n1\nproject 1 1\nprintcobasis 10\n"),
        None,
    )
    .unwrap();
    assert_eq!((ineqs(&p).len(), p.linearity.len()), (4, 0));
}

// ---------------------------------------------------------------- OFF

#[test]
fn off_tetrahedron_fixture() {
    let p = read_file::<Rational>(&data("tetra.off")).unwrap();
    assert_eq!(p.dim, 3);
    assert_eq!(
        gens(&p),
        &[
            pt(&[0, 0, 0]),
            pt(&[1, 0, 0]),
            pt(&[0, 1, 0]),
            pt(&[0, 0, 1])
        ]
    );
    assert_eq!(p.lines, vec![4, 5, 6, 7]);
}

#[test]
fn off_variants() {
    // No header word, counts and exact decimals.
    let p = read_off::<Rational>("2 0 0\n0.5 0 -1e-1\n1/3 2 3\n").unwrap();
    assert_eq!(
        gens(&p),
        &[
            Generator::Point(vec![r(1, 2), z(0), r(-1, 10)]),
            Generator::Point(vec![r(1, 3), z(2), z(3)])
        ]
    );
    // Counts on the header line; comments; faces with colours after the indices.
    let p = read_off::<Rational>("# c\nOFF 1 1 0 # x\n1 2 3\n1 0 255 0 0\n").unwrap();
    assert_eq!(gens(&p), &[pt(&[1, 2, 3])]);
    assert_eq!(p.lines, vec![3]);
    // 4OFF: four coordinates.
    let p = read_off::<Rational>("4OFF\n1 0 0\n1 2 3 4\n").unwrap();
    assert_eq!(p.dim, 4);
    // nOFF: the dimension follows the header.
    let p = read_off::<Rational>("nOFF\n2\n3 1 3\n0 0\n1 0\n0 1\n3 0 1 2\n").unwrap();
    assert_eq!(p.dim, 2);
    assert_eq!(gens(&p), &[pt(&[0, 0]), pt(&[1, 0]), pt(&[0, 1])]);
}

#[test]
fn off_errors() {
    let e = |t: &str| {
        let e = read_off::<Rational>(t).unwrap_err();
        (e.line, e.kind)
    };
    assert_eq!(e(""), (None, ErrorKind::Empty));
    assert_eq!(e("# only a comment\n"), (None, ErrorKind::Empty));
    assert!(matches!(
        e("COFF\n1 0 0\n1 2 3 0 0 0 1\n"),
        (Some(1), ErrorKind::BadHeader { .. })
    ));
    assert!(matches!(
        e("OFF BINARY\n"),
        (Some(1), ErrorKind::BadHeader { .. })
    ));
    assert!(matches!(e("OFF\n"), (Some(1), ErrorKind::BadHeader { .. })));
    assert!(matches!(
        e("OFF\n1\n"),
        (Some(2), ErrorKind::BadHeader { .. })
    ));
    assert!(matches!(
        e("OFF\n0 0 0\n"),
        (Some(2), ErrorKind::BadCount { .. })
    ));
    assert!(matches!(
        e("OFF\n-1 0 0\n"),
        (Some(2), ErrorKind::BadCount { .. })
    ));
    assert!(matches!(
        e("OFF\n99999999 0 0\n"),
        (Some(2), ErrorKind::LimitExceeded { .. })
    ));
    assert_eq!(
        e("OFF\n2 0 0\n1 2 3\n1 2\n"),
        (
            Some(4),
            ErrorKind::WrongEntryCount {
                row: 1,
                expected: 3,
                got: 2
            }
        )
    );
    assert!(matches!(
        e("OFF\n1 0 0\n1 inf 3\n"),
        (
            Some(3),
            ErrorKind::BadNumber {
                row: 0,
                entry: 1,
                error: NumberError::NanOrInfinity
            }
        )
    ));
    assert_eq!(
        e("OFF\n3 0 0\n1 2 3\n"),
        (
            Some(3),
            ErrorKind::TooFewRows {
                expected: 3,
                got: 1,
                at_eof: true
            }
        )
    );
    assert!(matches!(
        e("OFF\n1 1 0\n1 2 3\n"),
        (Some(3), ErrorKind::BadFace { .. })
    ));
    assert!(matches!(
        e("OFF\n1 1 0\n1 2 3\n1 1\n"),
        (Some(4), ErrorKind::BadFace { .. })
    ));
    assert!(matches!(
        e("OFF\n1 1 0\n1 2 3\n2 0\n"),
        (Some(4), ErrorKind::BadFace { .. })
    ));
    assert!(matches!(
        e("OFF\n1 1 0\n1 2 3\nx 0\n"),
        (Some(4), ErrorKind::BadFace { .. })
    ));
    assert!(matches!(
        e("nOFF\n0 1 0 0\n"),
        (Some(2), ErrorKind::BadCount { .. })
    ));
}

// ---------------------------------------------------------------- JSON

#[test]
fn json_fixture_and_exact_numbers() {
    let p = read_file::<Rational>(&data("square.json")).unwrap();
    assert_eq!(
        gens(&p),
        &[
            Generator::Point(vec![z(0), z(0)]),
            Generator::Point(vec![z(1), z(0)]),
            Generator::Point(vec![z(1), r(1, 2)]),
            Generator::Point(vec![r(1, 10), z(1)]), // the JSON number 0.1 is exactly 1/10
        ]
    );
    assert_eq!(p.lines, vec![3, 4, 5, 6]);
    // Literals beyond f64: read from their text, exactly.
    let p = read_json::<Rational>(
        r#"{"vertices": [[0.12345678901234567890123, 1e400, 123456789012345678901234567890]]}"#,
    )
    .unwrap();
    let v = gens(&p)[0].coords();
    assert_eq!(
        v[0],
        Rational::from_decimal_ratio("12345678901234567890123", &format!("1{}", "0".repeat(23)))
            .unwrap()
    );
    assert_eq!(v[1].to_exact_string(), format!("1{}", "0".repeat(400)));
    assert_eq!(v[2].to_exact_string(), "123456789012345678901234567890");
}

#[test]
fn json_shapes() {
    // Rays only.
    let p = read_json::<Rational>(r#"{"rays": [[1, 0], [0, "1"]]}"#).unwrap();
    assert_eq!(gens(&p), &[ray(&[1, 0]), ray(&[0, 1])]);
    // Vertices then rays, whatever the key order.
    let p = read_json::<Rational>(r#"{"rays": [[0, 1]], "vertices": [[0, 0]]}"#).unwrap();
    assert_eq!(gens(&p), &[pt(&[0, 0]), ray(&[0, 1])]);
    // Inequalities [b, a…] mean a·y ≤ b.
    let p = read_json::<Rational>(r#"{"inequalities": [[1, -1, 0], ["1/2", 0, "-0.5"]]}"#).unwrap();
    assert_eq!(
        ineqs(&p),
        &[
            ineq(&[-1, 0], 1),
            Inequality {
                a: vec![z(0), r(-1, 2)],
                b: r(1, 2)
            }
        ]
    );
    assert_eq!(p.dim, 2);
    // Generators win over inequalities; other fields are ignored.
    let p = read_json::<Rational>(
        r#"{"dimension": 1, "vertices": [[0], [1]], "inequalities": [[0, -1]], "edges": [[0, 1]]}"#,
    )
    .unwrap();
    assert_eq!(p.kind(), Kind::V);
    // A top-level array of arrays is a list of vertices.
    let p = read_json::<Rational>("[[1, 2], [3, 4]]").unwrap();
    assert_eq!(gens(&p), &[pt(&[1, 2]), pt(&[3, 4])]);
    // Escapes in strings.
    let p = read_json::<Rational>(r#"{"vertices": [["\u0031\/2"]]}"#).unwrap();
    assert_eq!(gens(&p), &[Generator::Point(vec![r(1, 2)])]);
}

#[test]
fn json_errors() {
    let e = |t: &str| {
        let e = read_json::<Rational>(t).unwrap_err();
        (e.line, e.kind)
    };
    assert_eq!(e(""), (None, ErrorKind::Empty));
    // Malformed JSON with line and column: the `]` on line 2 is column 10 ("  [[1, 2,]]}").
    assert!(matches!(
        e("{\"vertices\":\n  [[1, 2,]]}"),
        (Some(2), ErrorKind::Json { column: 10, .. })
    ));
    assert!(matches!(
        e("{\"vertices\": [[1, 2]]"),
        (Some(1), ErrorKind::Json { .. })
    ));
    assert!(matches!(
        e("{\"vertices\": [[1, 2]]} x"),
        (Some(1), ErrorKind::Json { .. })
    ));
    assert!(matches!(
        e("{\"vertices\": [[01]]}"),
        (Some(1), ErrorKind::Json { .. })
    ));
    assert!(matches!(
        e("{\"vertices\": [[.5]]}"),
        (Some(1), ErrorKind::Json { .. })
    ));
    assert!(matches!(
        e("{\"vertices\": [[\"1\n\"]]}"),
        (Some(1), ErrorKind::Json { .. })
    ));
    assert!(matches!(
        e("{\"a\": 1, \"a\": 2}"),
        (Some(1), ErrorKind::Json { .. })
    ));
    assert!(matches!(
        e("{'vertices': []}"),
        (Some(1), ErrorKind::Json { .. })
    ));
    // Wrong types.
    assert!(matches!(
        e("{\"vertices\": \"x\"}"),
        (Some(1), ErrorKind::JsonShape { .. })
    ));
    assert!(matches!(
        e("{\"vertices\": [1, 2]}"),
        (Some(1), ErrorKind::JsonShape { .. })
    ));
    assert!(matches!(
        e("{\"vertices\": [[true]]}"),
        (Some(1), ErrorKind::JsonShape { .. })
    ));
    assert!(matches!(
        e("{\"vertices\": [[null]]}"),
        (Some(1), ErrorKind::JsonShape { .. })
    ));
    assert!(matches!(e("42"), (Some(1), ErrorKind::JsonShape { .. })));
    assert!(matches!(e("{}"), (Some(1), ErrorKind::JsonShape { .. })));
    assert!(matches!(
        e("{\"vertices\": []}"),
        (Some(1), ErrorKind::JsonShape { .. })
    ));
    assert!(matches!(
        e("{\"vertices\": [[]]}"),
        (Some(1), ErrorKind::JsonShape { .. })
    ));
    assert!(matches!(
        e("{\"inequalities\": [[1]]}"),
        (Some(1), ErrorKind::JsonShape { .. })
    ));
    // Rows of differing length: row 2 of vertices on line 4.
    assert_eq!(
        e("{\"vertices\": [\n [0, 0],\n [1, 0],\n [1]\n]}"),
        (
            Some(4),
            ErrorKind::JsonRowLength {
                key: "vertices",
                row: 2,
                expected: 2,
                got: 1
            }
        )
    );
    // Rays must match the vertices' length.
    assert!(matches!(
        e("{\"vertices\": [[0, 0]], \"rays\": [[1, 0, 0]]}"),
        (
            Some(1),
            ErrorKind::JsonRowLength {
                key: "rays",
                row: 0,
                ..
            }
        )
    ));
    // A bad number in a string.
    assert!(matches!(
        e("{\"inequalities\": [[1, 0],\n [\"nan\", 1]]}"),
        (
            Some(2),
            ErrorKind::JsonBadNumber {
                key: "inequalities",
                row: 1,
                entry: 0,
                error: NumberError::NanOrInfinity
            }
        )
    ));
    // Nesting beyond the depth limit.
    let deep = format!("{}{}", "[".repeat(100), "]".repeat(100));
    assert!(matches!(e(&deep), (Some(1), ErrorKind::Json { .. })));
    let limits = ReadLimits {
        max_rows: 1,
        ..ReadLimits::default()
    };
    assert!(matches!(
        read_json_with::<Rational>("[[1], [2]]", &limits)
            .unwrap_err()
            .kind,
        ErrorKind::LimitExceeded { .. }
    ));
}

// ---------------------------------------------------------------- dispatch, messages

#[test]
fn read_file_dispatch_and_sniffing() {
    // Unknown extension: `begin` in the content means cdd.
    let p = read_file::<Rational>(&data("sniff_cube.txt")).unwrap();
    assert_eq!(ineqs(&p), &[ineq(&[1], 1), ineq(&[-1], 0)]); // 1 − x ≥ 0, 0 + x ≥ 0
    assert_eq!(sniff("  {\"a\": 1}"), Some(Format::Json));
    assert_eq!(sniff("[[1]]"), Some(Format::Json));
    assert_eq!(sniff("# c\nOFF\n"), Some(Format::Off));
    assert_eq!(sniff("x\nbegin\n"), Some(Format::Cdd(None)));
    assert_eq!(sniff("hello"), None);
    assert_eq!(
        Format::from_extension("EXT"),
        Some(Format::Cdd(Some(Kind::V)))
    );
    assert_eq!(
        Format::from_extension("ine"),
        Some(Format::Cdd(Some(Kind::H)))
    );
    assert_eq!(Format::from_extension("txt"), None);
    // read_str with an explicit format and with sniffing.
    let p = read_str::<Rational>("a.off", "OFF\n1 0 0\n1 2 3\n", None).unwrap();
    assert_eq!(p.file, "a.off");
    let p = read_str::<Rational>(
        "x",
        "begin\n1 2 integer\n1 7\nend\n",
        Some(Format::Cdd(Some(Kind::V))),
    )
    .unwrap();
    assert_eq!(gens(&p), &[pt(&[7])]);
    assert!(matches!(
        read_str::<Rational>("x", "hello", None),
        Err(IoError::UnknownFormat { .. })
    ));
    assert!(matches!(
        read_str::<Rational>("x", "  \n", None),
        Err(IoError::Parse { .. })
    ));
    assert!(matches!(
        read_file::<Rational>(&data("does_not_exist.ext")),
        Err(IoError::Read { .. })
    ));
}

#[test]
fn io_error_display_is_one_line_file_line_cause() {
    let err = read_str::<Rational>(
        "cube.ext",
        "V-representation\nbegin\n2 3 integer\n1 0 0\n1 2\nend\n",
        None,
    )
    .unwrap_err();
    // row 1 ("1 2", line 5) is cut short by `end` on line 6
    assert_eq!(
        err.to_string(),
        "cube.ext:6: the last row (from line 5) has only 2 of its 3 entries before `end`"
    );
    assert_eq!(err.parse_error().and_then(|e| e.line), Some(6));
    let err = read_str::<Rational>("a.ext", "", Some(Format::Cdd(None))).unwrap_err();
    assert_eq!(err.to_string(), "a.ext: the file is empty");
    let err = read_str::<Rational>("p.json", "{\"vertices\": [[\"inf\"]]}", None).unwrap_err();
    assert_eq!(
        err.to_string(),
        "p.json:1: `vertices` row 0 entry 0: NaN or infinity is not a number here"
    );
    // Untrusted text with newlines never breaks the one-line form.
    let err = read_str::<Rational>("p.json", "{\"vertices\": [[\"1\\n2\"]]}", None).unwrap_err();
    assert!(!err.to_string().contains('\n'), "{err}");
    let err = read_file::<Rational>(&data("does_not_exist.ext")).unwrap_err();
    assert!(err.to_string().contains("does_not_exist.ext: cannot read"));
    assert!(!err.to_string().contains('\n'));
    // Invalid UTF-8 is reported with its line.
    let err = polardual::io::read_bytes_with::<Rational>(
        "b.ext",
        b"begin\n\xff\n",
        None,
        &ReadLimits::default(),
    )
    .unwrap_err();
    assert_eq!(err.to_string(), "b.ext:2: the file is not valid UTF-8 text");
}

// ---------------------------------------------------------------- writers

#[test]
fn write_ine_rows_round_trip() {
    // The cross-polytope: a = (±1, ±1, ±1), b = 1.
    let p = read_file::<Rational>(&data("cross.ine")).unwrap();
    let h = ineqs(&p).to_vec();
    let text = write_ine_rows(3, &h);
    assert!(text.starts_with("* polardual"));
    assert!(text.contains("\nH-representation\nbegin\n8 4 integer\n1 1 1 1\n"));
    assert!(text.ends_with("end\n"));
    assert_eq!(ineqs(&cdd(&text, None).unwrap()), h.as_slice());
    // Rational entries switch the numtype.
    let h = vec![Inequality {
        a: vec![r(1, 2), z(0)],
        b: r(-3, 4),
    }];
    let text = write_ine_rows(2, &h);
    assert!(text.contains("1 3 rational\n-3/4 -1/2 0\n"), "{text}");
    assert_eq!(ineqs(&cdd(&text, None).unwrap()), h.as_slice());
}

#[test]
fn write_ext_rows_round_trip() {
    let g = vec![
        Generator::Point(vec![r(1, 2), z(-1)]),
        Generator::Ray(vec![z(0), z(1)]),
        Generator::Point(vec![z(3), r(-7, 3)]),
    ];
    let text = write_ext_rows(2, &g);
    assert!(
        text.contains("V-representation\nbegin\n3 3 rational\n1 1/2 -1\n0 0 1\n1 3 -7/3\nend\n"),
        "{text}"
    );
    assert_eq!(gens(&cdd(&text, None).unwrap()), g.as_slice());
    let cube = read_file::<Rational>(&data("cube.ext")).unwrap();
    let text = write_ext_rows(3, gens(&cube));
    assert!(text.contains("8 4 integer\n1 -1 -1 -1\n"));
    assert_eq!(gens(&cdd(&text, None).unwrap()), gens(&cube));
}

#[test]
fn fuzz_parse_on_fixtures_and_garbage() {
    for f in [
        "cube.ext",
        "cross.ine",
        "square_real.ext",
        "triangle_linearity.ine",
        "halfplane_line.ext",
        "nokeyword.ine",
        "tetra.off",
        "square.json",
        "sniff_cube.txt",
    ] {
        fuzz_parse(&std::fs::read(data(f)).unwrap());
    }
    fuzz_parse(b"");
    fuzz_parse(b"\xff\xfe");
    fuzz_parse(b"begin\n1 2 real\n1e10000 1\nend\n");
}

// ---------------------------------------------------------------- properties

fn rational() -> impl Strategy<Value = Rational> {
    (any::<i64>(), 1..=i64::MAX).prop_map(|(p, q)| r(p, q))
}

proptest! {
    #[test]
    fn rationals_print_then_parse(x in rational()) {
        prop_assert_eq!(num(&x.to_exact_string()), Ok(x.clone()));
        prop_assert_eq!(num(&format!("+{}", x.to_exact_string()).replace("+-", "-")), Ok(x));
    }

    #[test]
    fn decimals_are_digits_times_a_power_of_ten(
        neg in any::<bool>(),
        int in "[0-9]{0,30}",
        frac in "[0-9]{0,30}",
        exp in -60i64..60,
    ) {
        prop_assume!(!(int.is_empty() && frac.is_empty()));
        let text = format!("{}{int}.{frac}e{exp}", if neg { "-" } else { "" });
        // Expected: ±(int frac as an integer) · 10^(exp − len(frac)), by repeated ×10.
        let digits = format!("{int}{frac}");
        let mut v = Rational::from_decimal_ratio(&digits, "1").unwrap();
        let ten = z(10);
        let scale = exp - frac.len() as i64;
        for _ in 0..scale.unsigned_abs() {
            v = if scale > 0 { v.mul(&ten) } else { v.div(&ten) };
        }
        if neg { v = v.neg(); }
        prop_assert_eq!(num(&text), Ok(v));
    }

    #[test]
    fn readers_never_panic_on_text(s in "\\PC{0,200}") {
        for f in [None, Some(Format::Cdd(None)), Some(Format::Cdd(Some(Kind::H))), Some(Format::Off), Some(Format::Json)] {
            let _ = read_str::<Rational>("x", &s, f);
        }
        fuzz_parse(s.as_bytes());
    }

    #[test]
    fn readers_never_panic_on_bytes(b in proptest::collection::vec(any::<u8>(), 0..200)) {
        fuzz_parse(&b);
    }

    #[test]
    fn begin_blocks_never_panic(
        pre in prop::sample::select(vec!["", "V-representation\n", "H-representation\n", "linearity 1 1\nH-representation\n", "linearity 2 1 2\nV-representation\n"]),
        m in "[0-9]{1,3}|x|-1|99999999999",
        n in "[0-9]{1,2}|1/2|",
        numtype in prop::sample::select(vec!["integer", "rational", "real", "float", ""]),
        rows in proptest::collection::vec(
            proptest::collection::vec(
                prop::sample::select(vec!["0", "1", "-1", "2", "1/2", "0.5", "1e3", "nan", "1/0", "*", "end", "x", "-3/7", "2.5E-2"]),
                0..5),
            0..6),
        end in any::<bool>(),
        tail in "[a-z \n]{0,20}",
    ) {
        let mut text = format!("{pre}begin\n{m} {n} {numtype}\n");
        for row in rows {
            text.push_str(&row.join(" "));
            text.push('\n');
        }
        if end { text.push_str("end\n"); }
        text.push_str(&tail);
        fuzz_parse(text.as_bytes());
        for hint in [None, Some(Kind::V), Some(Kind::H)] {
            let _ = read_cdd::<Rational>(&text, hint);
        }
    }

    #[test]
    fn json_rows_round_trip_through_strings(
        rows in proptest::collection::vec(proptest::collection::vec(rational(), 2), 1..5)
    ) {
        let body: Vec<String> = rows
            .iter()
            .map(|r| format!("[{}]", r.iter().map(|x| format!("\"{}\"", x.to_exact_string())).collect::<Vec<_>>().join(", ")))
            .collect();
        let text = format!("{{\"vertices\": [{}]}}", body.join(",\n"));
        let p = read_json::<Rational>(&text).unwrap();
        let expected: Vec<Generator<Rational>> = rows.into_iter().map(Generator::Point).collect();
        prop_assert_eq!(gens(&p), expected.as_slice());
    }
}

/// cdd rows continue on the next line: cddlib reads a stream of numbers, `n` to a row.
#[test]
fn cdd_rows_continue_on_next_line() {
    // Hand layout: line 4 "0 1" starts row 0; line 5 "0 0 0" ends row 0 = (0, 1, 0) and
    // starts row 1; line 6 "1 1 -1 -1" ends row 1 = (0, 0, 1) and holds row 2 = (1, -1, -1)
    // from its second number. H rows `b c…` are `b + c·y ≥ 0`, i.e. a = −c.
    let wrapped = cdd(
        "H-representation\nbegin\n3 3 rational\n0 1\n0 0 0\n1 1 -1 -1\nend\n",
        None,
    )
    .unwrap();
    let one_per_line = cdd(
        "H-representation\nbegin\n3 3 rational\n0 1 0\n0 0 1\n1 -1 -1\nend\n",
        None,
    )
    .unwrap();
    let triangle = vec![
        Inequality {
            a: zs(&[-1, 0]),
            b: z(0),
        },
        Inequality {
            a: zs(&[0, -1]),
            b: z(0),
        },
        Inequality {
            a: zs(&[1, 1]),
            b: z(1),
        },
    ];
    assert_eq!(wrapped.rows, Rows::Inequalities(triangle));
    assert_eq!(wrapped.rows, one_per_line.rows);
    // each row's line is the line of its first entry
    assert_eq!(wrapped.lines, vec![4, 5, 6]);
    assert_eq!(one_per_line.lines, vec![4, 5, 6]);

    // A file fixture (written by hand, see its comments): the 3-simplex with sides
    // N = 123456789012345678901234567890, rows split across lines, a comment and a blank
    // line inside a row. Hand count of the numbers: line 7: 0 | line 8: 1 0 0 | line 9:
    // 0 0 1 0 0 0 | (10 comment, 11 blank) | line 12: 0 1 | line 13: N | line 14: -1 -1 -1.
    // Stream: 0 1 0 0 · 0 0 1 0 · 0 0 0 1 · N -1 -1 -1, rows starting on lines 7, 9, 9, 13.
    let p = read_file::<Rational>(&data("wrapped_simplex.ine")).unwrap();
    let n: Rational = "123456789012345678901234567890".parse().unwrap();
    let neg = |k: usize| -> Vec<Rational> { (0..3).map(|i| z(-((i == k) as i64))).collect() };
    assert_eq!(
        p.rows,
        Rows::Inequalities(vec![
            Inequality { a: neg(0), b: z(0) },
            Inequality { a: neg(1), b: z(0) },
            Inequality { a: neg(2), b: z(0) },
            Inequality {
                a: zs(&[1, 1, 1]),
                b: n.clone()
            },
        ])
    );
    assert_eq!(p.lines, vec![7, 9, 9, 13]);
    // and the hull of it: the vertices 0 and N e_i (hand: the simplex's corners)
    let poly = polardual::Polytope::from_inequalities(&p.into_inequalities().unwrap()).unwrap();
    let mut got = poly.vertices().to_vec();
    got.sort();
    let e = |k: usize| -> Vec<Rational> {
        (0..3)
            .map(|i| if i == k { n.clone() } else { z(0) })
            .collect()
    };
    assert_eq!(got, vec![zs(&[0, 0, 0]), e(2), e(1), e(0)]);
}

/// Errors in a stream of wrapped rows name the line of the offending token.
#[test]
fn cdd_wrapped_row_errors_name_the_line() {
    let v = |m: usize, body: &str| format!("V-representation\nbegin\n{m} 3 rational\n{body}");
    // row 0 = (1, 0, 0) over lines 4–5; row 1 = (1, 1/0, …): the bad number is entry 1 of
    // row 1, on line 5
    assert!(matches!(
        cdd_err(&v(2, "1 0\n0 1 1/0\nend\n"), None),
        (
            Some(5),
            ErrorKind::BadNumber {
                row: 1,
                entry: 1,
                error: NumberError::ZeroDenominator { .. }
            }
        )
    ));
    // row 1 starts on line 4 with the leading entry −1 and ends on line 5: reported at 4
    assert_eq!(
        cdd_err(&v(2, "1 0 0 -1\n1 0\nend\n"), None),
        (Some(4), ErrorKind::NegativeLeadingEntry { row: 1 })
    );
    // m = 1: row 0 = (1, 0, 0) ends with the first number of line 5; its second number "5"
    // is where `end` was expected
    assert_eq!(
        cdd_err(&v(1, "1 0\n0 5\nend\n"), None),
        (Some(5), ErrorKind::TooManyRows { expected: 1 })
    );
    // `end` in the middle of a line cuts row 1 short (2 of 3 numbers): the line of `end`
    assert_eq!(
        cdd_err(&v(2, "1 0 0\n1 2 end\n"), None),
        (
            Some(5),
            ErrorKind::ShortLastRow {
                row: 1,
                start: 5,
                expected: 3,
                got: 2,
                at_eof: false
            }
        )
    );
    // a linearity point is reported at the line where its row starts
    assert_eq!(
        cdd_err(
            "V-representation\nlinearity 1 2\nbegin\n2 3 rational\n0 1 0 1\n1 1\nend\n",
            None
        ),
        (Some(5), ErrorKind::LinearityPoint { row: 1 })
    );
    // the header is one line of exactly 3 words; the count is reported
    let e = cdd(
        "V-representation\nbegin\n2 3 integer extra\n1 0 0\nend\n",
        None,
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "line 3: malformed header: expected `m n numtype` (3 words) on this line, found 4 words"
    );
}

/// lrs writes `***** n numtype` (row count unknown): rows are counted until `end`.
#[test]
fn cdd_lrs_header_counts_rows_until_end() {
    // tests/data/io/lrs_square.ext is what `lrs` 7.1 printed for the H-representation of
    // [−1, 1]² (its `|x| ≤ 1, |y| ≤ 1` rows), kept verbatim as an input; before this
    // header was understood, polardual skipped `*****` as a comment, took ` 1 -1 -1 ` for
    // the header and reported "found more". The four corners, in lrs's order (hand).
    let p = read_file::<Rational>(&data("lrs_square.ext")).unwrap();
    let pt = |x: i64, y: i64| Generator::Point(zs(&[x, y]));
    assert_eq!(
        p.rows,
        Rows::Generators(vec![pt(-1, -1), pt(1, -1), pt(-1, 1), pt(1, 1)])
    );
    assert_eq!(p.lines, vec![8, 9, 10, 11]);
    assert_eq!(p.dim, 2);
    // the same with wrapped rows and a ray: "1 0 0 0" is the point (0, 0) and the
    // start of the ray (0, 1) (lines 4, 4)
    let q = cdd(
        "V-representation\nbegin\n***** 3 rational\n1 0 0 0\n0 1\nend\n",
        None,
    )
    .unwrap();
    assert_eq!(
        q.rows,
        Rows::Generators(vec![pt(0, 0), Generator::Ray(zs(&[0, 1]))])
    );
    assert_eq!(q.lines, vec![4, 4]);
    // a short last row, at `end` (line 5) and at the end of the file (line 4)
    assert_eq!(
        cdd_err(
            "V-representation\nbegin\n***** 3 rational\n1 0 0 1\nend\n",
            None
        ),
        (
            Some(5),
            ErrorKind::ShortLastRow {
                row: 1,
                start: 4,
                expected: 3,
                got: 1,
                at_eof: false
            }
        )
    );
    assert_eq!(
        cdd_err("V-representation\nbegin\n***** 3 rational\n1 0 0\n", None),
        (Some(4), ErrorKind::MissingEnd)
    );
    // zero rows is a valid read (the polytope layer reports the emptiness)
    let empty = cdd("V-representation\nbegin\n***** 3 rational\nend\n", None).unwrap();
    assert!(empty.is_empty());
    // the row count is still bounded: with max_rows = 2 the third row (line 6) fails
    let small = ReadLimits {
        max_rows: 2,
        ..ReadLimits::default()
    };
    let e = read_cdd_with::<Rational>(
        "V-representation\nbegin\n***** 3 rational\n1 0 0\n1 1 0\n1 0 1\nend\n",
        None,
        &small,
    )
    .unwrap_err();
    assert_eq!(e.line, Some(6));
    assert!(matches!(e.kind, ErrorKind::LimitExceeded { limit: 2, .. }));
    // linearity indices are checked against the rows found: row 3 of 2 (the line of
    // `linearity`, 2)
    assert!(matches!(
        cdd_err(
            "V-representation\nlinearity 1 3\nbegin\n***** 3 rational\n0 1 0\n0 0 1\nend\n",
            None
        ),
        (Some(2), ErrorKind::LinearityOutOfRange { m: 2, .. })
    ));
    // and accepted when in range: row 2 (1-based) is the ray (0, 1), a line
    let lin = cdd(
        "V-representation\nlinearity 1 2\nbegin\n***** 3 rational\n1 0 0\n0 0 1\nend\n",
        None,
    )
    .unwrap();
    assert_eq!(lin.linearity, vec![1]);
}
