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
fn cone_corpus() {
    assert!(replay("cone", polardual::fuzz::cone) > 0);
}
