//! polardual's committed golden files (`tests/data/golden/*.json` of the main crate) check
//! out, and a damaged one does not. The files are read as data; no polardual code is used.

use std::path::PathBuf;

fn goldens() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/golden");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("the main crate's tests/data/golden")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_committed_golden_checks_out() {
    let files = goldens();
    assert!(files.len() >= 11);
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let o = polardual_checker::check_str(&text).unwrap_or_else(|e| panic!("{f:?}: {e}"));
        assert_eq!(o.kind, polardual_checker::Kind::Golden);
        assert!(o.ok(), "{f:?}: {:?}", o.failures);
    }
}

#[test]
fn a_golden_with_a_wrong_coordinate_fails() {
    let f = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/golden/pentagon.json");
    let text = std::fs::read_to_string(f).unwrap();
    // CGAL's 1/6 for the last vertex at (1/2, 1/2) replaced by 1/3
    let from = "\"1/4\", \"1/4\", \"1/6\", \"1/6\", \"1/6\"";
    assert_eq!(text.matches(from).count(), 1);
    let bad = text.replacen(from, "\"1/4\", \"1/4\", \"1/6\", \"1/6\", \"1/3\"", 1);
    let o = polardual_checker::check_str(&bad).unwrap();
    assert!(!o.ok());
    assert!(
        o.failures[0].contains("coordinates sum to 7/6, not 1"),
        "{:?}",
        o.failures
    );
}
