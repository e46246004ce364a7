//! Replays the committed fuzz corpus (`fuzz/corpus/<target>/`) through the same target
//! bodies that cargo-fuzz runs, so every input that once mattered stays a regression test.

use std::path::Path;

fn replay(target: &str, body: fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).expect("corpus directory") {
        let path = entry.unwrap().path();
        if path.is_file() {
            body(&std::fs::read(&path).unwrap());
            n += 1;
        }
    }
    n
}

#[test]
fn parse_corpus() {
    assert!(replay("parse", polardual::fuzz::parse) > 0);
}

#[test]
fn hull_corpus() {
    assert!(replay("hull", polardual::fuzz::hull) > 0);
}

#[test]
fn coords_corpus() {
    assert!(replay("coords", polardual::fuzz::coords) > 0);
}

#[test]
fn hull_seeds_decode_to_the_intended_cases() {
    // the seed `square_centre`: head 0 = dimension 2, points; 5 rows
    let bytes =
        std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/hull/square_centre"))
            .unwrap();
    match polardual::fuzz::decode_hull_case(&bytes) {
        Some(polardual::corpus::CaseInput::Generators(g)) => assert_eq!(g.len(), 5),
        other => panic!("unexpected decoding {other:?}"),
    }
}

#[test]
fn cdv_corpus() {
    assert!(replay("cdv", polardual::fuzz::cdv) > 0);
}

#[test]
fn hull_brute_corpus() {
    assert!(replay("hull_brute", polardual::fuzz::hull_brute) > 0);
}

#[test]
fn wachspress_corpus() {
    assert!(replay("wachspress", polardual::fuzz::wachspress) > 0);
}

#[test]
fn f64_corpus() {
    assert!(replay("f64", polardual::fuzz::float) > 0);
}

#[test]
fn interval_corpus() {
    assert!(replay("interval", polardual::fuzz::interval) > 0);
}

#[test]
fn cone_corpus() {
    assert!(replay("cone", polardual::fuzz::cone) > 0);
}

/// Campaign finding (cone, 2026-12-17): a cone whose only ray is zero. The decoder drops
/// zero rays and then picked ray 0 of an empty list (a panic in the fuzz body, not in the
/// library). Bytes: `d = 2 + 0 % 3 = 2`, `1 + 0 % 8 = 1` ray, `03 03` with `b % 7 − 3 = 0`:
/// the ray (0, 0), dropped.
#[test]
fn cone_of_zero_rays_only_decodes_to_nothing() {
    let bytes = [
        0x00, 0x00, 0x03, 0x03, 0xa5, 0xa5, 0x02, 0x04, 0xff, 0xff, 0xa5, 0xa5, 0x00, 0x04, 0x04,
        0x02, 0x01, 0x01, 0x14, 0x00,
    ];
    assert_eq!(polardual::fuzz::decode_cone(&bytes), None);
    polardual::fuzz::cone(&bytes);
}

/// Campaign finding (f64, 2026-12-17): the body claimed that the `f64` coordinates are
/// bitwise invariant under scaling by `2^k` for negative `k` too; at `k = −56` one
/// coordinate differed in the last bit. Not a library bug: the facet rows `(b, a)` are
/// made primitive as a whole, so shrinking changes the normals by facet-dependent powers
/// of two (and the order of the facets), and the products of slacks are rounded in another
/// order. The body now scales by `2^k`, `k ≥ 0`, only. The case: the cube `[0, 2]^3` with
/// the vertex (2, 2, 0) moved to (2, 1, −2) (8 points, bytes `b % 7 − 3`).
#[test]
fn f64_shrinking_is_not_bitwise_invariant() {
    use polardual::{Generator, Polytope, Rational, Scalar};
    let bytes = [
        0x01, 0x04, 0x03, 0x03, 0x03, 0x03, 0x03, 0x05, 0x03, 0x05, 0x03, 0x03, 0x05, 0x05, 0x05,
        0x03, 0x03, 0x05, 0x03, 0x05, 0x05, 0x04, 0xfd, 0xfa, 0xfa, 0x05, 0x00, 0x01, 0x00, 0x00,
        0x00, 0x00, 0x00, 0x00, 0x00, 0x33, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x60, 0x00, 0x00,
        0x00, 0x00, 0x00, 0x00, 0x00, 0xc8,
    ];
    // the body passes (now scaling by 2^(200 % 128) = 2^72)
    polardual::fuzz::float(&bytes);
    // and the cause: the facet z ≤ 2 of P is, shrunk by 2^-56, z ≤ 2^-55, whose primitive
    // integer row is 2^55 z ≤ 1 (by hand): the normal changed from (0, 0, 1)
    let (p, _) = polardual::fuzz::decode_polytope(&bytes).unwrap();
    let q = |v: [i64; 3]| v.iter().map(|&x| Rational::from_i64(x)).collect::<Vec<_>>();
    assert!(p
        .facets()
        .iter()
        .any(|f| f.a == q([0, 0, 1]) && f.b == Rational::from_i64(2)));
    let s = Rational::from_ratio(1, 1 << 56);
    let rows: Vec<Generator<Rational>> = p
        .vertices()
        .iter()
        .map(|v| Generator::Point(v.iter().map(|c| c.mul(&s)).collect()))
        .collect();
    let shrunk = Polytope::from_generators(&rows).unwrap();
    let big = Rational::from_i64(1 << 55);
    assert!(shrunk.facets().iter().any(|f| f.a
        == vec![Rational::zero(), Rational::zero(), big.clone()]
        && f.b == Rational::one()));
}
