//! The proptest helper `polardual::oracle::proptest::check_implementation` (feature
//! `proptest`; run with `cargo test --features proptest --test oracle_proptest`): a correct
//! implementation passes, broken ones fail and shrink to the smallest failing polytope.
//!
//! Provenance: the "correct" implementation is polardual's own `f64` path (its error is a
//! few ulps, `tests/wachspress_props.rs`); each broken one is that plus an error of 1e-6
//! under a stated condition, so the smallest failing polytope is known in advance.
#![cfg(feature = "proptest")]

use polardual::oracle::proptest::{check_implementation, Config};
use polardual::{Polytope, Rational, Scalar};

fn polardual_f64(p: &Polytope<Rational>, x: &[f64], extend: bool) -> Vec<f64> {
    let xr: Vec<Rational> = x.iter().filter_map(|&v| Rational::from_f64(v)).collect();
    let opts = polardual::wachspress::Options {
        gradient: false,
        extend,
    };
    p.wachspress()
        .coordinates_f64(&xr, &opts)
        .map(|c| c.coordinates)
        .unwrap_or_default()
}

#[test]
fn a_correct_implementation_passes_in_2_to_5_dimensions() {
    let config = Config {
        cases: 24,
        ..Config::default()
    };
    let r = check_implementation(|p, x| polardual_f64(p, x, false), &config);
    assert!(r.is_ok(), "{}", r.unwrap_err());
    let exterior = Config {
        cases: 16,
        exterior: true,
        ..Config::default()
    };
    let r = check_implementation(|p, x| polardual_f64(p, x, true), &exterior);
    assert!(r.is_ok(), "{}", r.unwrap_err());
}

#[test]
fn an_error_everywhere_shrinks_to_a_triangle() {
    let wrong = |p: &Polytope<Rational>, x: &[f64]| {
        let mut c = polardual_f64(p, x, false);
        c[0] += 1e-6;
        c
    };
    let f = check_implementation(wrong, &Config::default()).unwrap_err();
    // the smallest polytope of the strategies: a triangle in the lowest dimension
    assert_eq!(f.polytope.dim(), 2, "{f}");
    assert_eq!(f.polytope.vertices().len(), 3, "{f}");
    let report = f.report.as_ref().expect("a report");
    assert!(report.beyond_tolerance > 0);
    assert!(f
        .to_string()
        .contains("smallest failing polytope: dimension 2, 3 vertices"));
}

#[test]
fn an_error_only_on_polytopes_with_six_vertices_shrinks_to_six() {
    let wrong = |p: &Polytope<Rational>, x: &[f64]| {
        let mut c = polardual_f64(p, x, false);
        if p.vertices().len() >= 6 {
            c[0] += 1e-6;
        }
        c
    };
    let config = Config {
        cases: 256,
        dims: 2..=3,
        ..Config::default()
    };
    let f = check_implementation(wrong, &config).unwrap_err();
    assert_eq!(f.polytope.vertices().len(), 6, "{f}");
    assert_eq!(f.polytope.dim(), 2, "{f}");
}

#[test]
fn nan_and_panics_are_failures_too() {
    let nan = |p: &Polytope<Rational>, x: &[f64]| {
        let mut c = polardual_f64(p, x, false);
        c[0] = f64::NAN;
        c
    };
    let f = check_implementation(nan, &Config::default()).unwrap_err();
    assert!(f.error.is_some(), "{f}");
    assert!(f.to_string().contains("NaN"), "{f}");
    let panics = |_: &Polytope<Rational>, _: &[f64]| -> Vec<f64> { panic!("not implemented") };
    let f = check_implementation(panics, &Config::default()).unwrap_err();
    assert!(f.message.contains("not implemented"), "{f}");
}
