//! Tests of `polardual::oracle` (the library behind `check`): exact errors, the exact
//! verdict, the histogram bins, weights and the scale, gradients, and `compare`.
//!
//! Provenance: every expected error is derived by hand in the test from the values put in
//! (e.g. the distance of the nearest `f64` to 1/3); coordinates of the triangle
//! `(0,0), (1,0), (0,1)` are its barycentric coordinates `1 − x − y, x, y` (Wachspress
//! coordinates reproduce simplex barycentric coordinates, MATH.md).

use polardual::oracle::{compare, Judge, Options, OracleError, Sample, DEFAULT_TOL};
use polardual::wachspress::Location;
use polardual::{Polytope, Rational, Scalar};

fn q(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

fn pow10(k: u32) -> Rational {
    Rational::from_ratio(1, 10i64.pow(k))
}

fn triangle() -> Polytope<Rational> {
    Polytope::from_vertices(&[
        vec![q(0, 1), q(0, 1)],
        vec![q(1, 1), q(0, 1)],
        vec![q(0, 1), q(1, 1)],
    ])
    .expect("a triangle")
}

#[test]
fn the_error_is_exact_not_a_float_difference() {
    // nearest f64 to 1/3 is 6004799503160661 / 2^54; 2^54 = 3 · 6004799503160661 + 1, so
    // |f64(1/3) − 1/3| = 1 / (3 · 2^54)
    let mut j = Judge::new(Options::default());
    j.add_f64(&[], &[q(1, 3)], &[1.0 / 3.0]).unwrap();
    let r = j.report();
    let exact = Rational::from_ratio(1, 3).div(&Rational::from_i64(1 << 54));
    assert_eq!(r.max_abs_error, exact.to_f64());
    // relative: (1/(3·2^54)) / (1/3) = 2^-54
    assert_eq!(r.max_rel_error, 2f64.powi(-54));
    assert_eq!(r.histogram.below, 1, "2e-17 is below 1e-16");
}

#[test]
fn the_verdict_compares_with_the_tolerance_exactly() {
    let opts = Options {
        tol: 0.5,
        ..Options::default()
    };
    let mut j = Judge::new(opts);
    // error exactly 1/2: not beyond (strict)
    j.add(&[], &[q(0, 1)], &[q(1, 2)]).unwrap();
    // 1/2 + 10^-40: beyond, although 0.5 + 1e-40 == 0.5 in f64
    j.add(&[], &[q(0, 1)], &[q(1, 2).add(&pow10(20).mul(&pow10(20)))])
        .unwrap();
    let r = j.report();
    assert_eq!(r.beyond_tolerance, 1);
    assert_eq!(r.first_beyond, Some(1));
    assert_eq!(r.worst_point.as_ref().map(|w| w.index), Some(1));
    assert!(!r.passed());
}

#[test]
fn default_tolerance_passes_rounding_and_fails_1e9() {
    const { assert!(DEFAULT_TOL < 1e-9 && DEFAULT_TOL > 1e-14) };
    let mut j = Judge::new(Options::default());
    let e = [q(1, 3), q(2, 3)];
    j.add_f64(&[], &e, &[1.0 / 3.0, 2.0 / 3.0]).unwrap();
    assert!(j.report().passed());
    j.add_f64(&[], &e, &[1.0 / 3.0 + 1e-9, 2.0 / 3.0]).unwrap();
    assert!(!j.report().passed());
}

#[test]
fn histogram_bins_are_decided_exactly_at_their_edges() {
    let mut j = Judge::new(Options::default());
    let zero = [q(0, 1)];
    // 10^-10 exactly: bin [1e-10, 1e-9) = decades[6]; 10^-10 − 10^-30: bin [1e-11, 1e-10)
    j.add(&[], &zero, &[pow10(10)]).unwrap();
    j.add(&[], &zero, &[pow10(10).sub(&pow10(30))]).unwrap();
    j.add(&[], &zero, &[q(0, 1)]).unwrap();
    j.add(&[], &zero, &[q(1, 10)]).unwrap();
    j.add(&[], &zero, &[pow10(17)]).unwrap();
    let h = j.report().histogram;
    assert_eq!(h.decades[6], 1);
    assert_eq!(h.decades[5], 1);
    assert_eq!(h.exact, 1);
    assert_eq!(h.large, 1);
    assert_eq!(h.below, 1);
    assert_eq!(h.bins().len(), 18);
    // the f64 tolerance 1e-10 is slightly above 10^-10: that point is within it
    assert_eq!(j.report().beyond_tolerance, 1, "only the 1/10");
}

#[test]
fn relative_error_at_an_exact_zero_is_the_absolute_error() {
    let mut j = Judge::new(Options {
        relative: true,
        ..Options::default()
    });
    j.add(&[], &[q(0, 1), q(1, 1)], &[pow10(17), q(1, 1)])
        .unwrap();
    let r = j.report();
    assert_eq!(r.max_rel_error, pow10(17).to_f64());
    assert!(r.passed());
    // a relative error of 10^-9 on a value 1/64: beyond in relative mode only
    let g = q(1, 64).add(&q(1, 64).mul(&pow10(9)));
    let mut rel = Judge::new(Options {
        relative: true,
        ..Options::default()
    });
    rel.add(&[], &[q(1, 64)], std::slice::from_ref(&g)).unwrap();
    assert_eq!(rel.report().beyond_tolerance, 1);
    assert_eq!(rel.report().max_rel_error, 1e-9);
    let mut abs = Judge::new(Options::default());
    abs.add(&[], &[q(1, 64)], &[g]).unwrap();
    assert_eq!(abs.report().beyond_tolerance, 0);
}

#[test]
fn weights_are_normalized_and_the_scale_is_relative_to_polardual() {
    let mut j = Judge::new(Options {
        weights: true,
        ..Options::default()
    });
    let e = [q(1, 4), q(3, 4)];
    // weights 2, 6 normalize to 1/4, 3/4; polardual's weights sum to 4 → scale 2
    let s = |given: &[Rational], sum: &Rational, j: &mut Judge| {
        j.add_sample(&Sample {
            x: &[],
            expected: &e,
            given,
            vertex_entries: None,
            weight_sum: Some(sum),
            location: Some(Location::Interior),
            lines: None,
        })
    };
    s(&[q(2, 1), q(6, 1)], &q(4, 1), &mut j).unwrap();
    s(&[q(1, 1), q(3, 1)], &q(8, 1), &mut j).unwrap();
    let r = j.report();
    assert_eq!(r.max_abs_error, 0.0);
    let scale = r.scale.expect("weights mode reports the scale");
    assert_eq!((scale.min, scale.max), (0.5, 2.0));
    assert!(scale.relative_to_polardual);
    assert_eq!(
        s(&[q(0, 1), q(0, 1)], &q(1, 1), &mut j),
        Err(OracleError::ZeroWeightSum { index: 2 })
    );
}

#[test]
fn bad_values_are_errors_naming_the_point() {
    let mut j = Judge::new(Options::default());
    let e = [q(1, 2), q(1, 2)];
    j.add_f64(&[], &e, &[0.5, 0.5]).unwrap();
    assert_eq!(
        j.add_f64(&[], &e, &[0.5]),
        Err(OracleError::Length {
            index: 1,
            expected: 2,
            got: 1,
            what: "coordinate"
        })
    );
    let err = j.add_f64(&[], &e, &[0.5, f64::NAN]).unwrap_err();
    assert!(matches!(
        err,
        OracleError::NotFinite {
            index: 1,
            entry: 1,
            ..
        }
    ));
    assert_eq!(
        err.to_string(),
        "point 1: value 2 is NaN, not a finite number"
    );
    assert!(j.add_f64(&[], &e, &[f64::INFINITY, 0.5]).is_err());
    assert_eq!(j.report().points, 1, "failed points are not counted");
}

#[test]
fn gradients_have_a_section_of_their_own() {
    let mut j = Judge::new(Options::default());
    let x = [q(1, 4), q(1, 4)];
    // the triangle's barycentric gradients: (-1,-1), (1,0), (0,1)
    let grads = vec![
        vec![q(-1, 1), q(-1, 1)],
        vec![q(1, 1), q(0, 1)],
        vec![q(0, 1), q(1, 1)],
    ];
    j.add(
        &x,
        &[q(1, 2), q(1, 4), q(1, 4)],
        &[q(1, 2), q(1, 4), q(1, 4)],
    )
    .unwrap();
    j.add_gradients_f64(&x, &grads, &[-1.0, -1.0, 1.0, 0.0, 0.0, 1.0 + 1e-6])
        .unwrap();
    j.add(
        &x,
        &[q(1, 2), q(1, 4), q(1, 4)],
        &[q(1, 2), q(1, 4), q(1, 4)],
    )
    .unwrap();
    j.skip_gradients();
    let r = j.report();
    assert_eq!(r.beyond_tolerance, 0);
    let g = r.gradients.as_ref().expect("a gradient section");
    assert_eq!((g.points, g.skipped, g.beyond_tolerance), (1, 1, 1));
    assert_eq!(
        g.worst_point.as_ref().map(|w| (w.index, w.entry)),
        Some((0, 5))
    );
    assert!(!r.passed());
    assert!(j.add_gradients_f64(&x, &grads, &[1.0]).is_err());
    let json = r.to_json();
    assert_eq!(json["gradients"]["beyond_tolerance"], 1);
    assert_eq!(json["passed"], false);
}

#[test]
fn compare_judges_a_function_on_interior_boundary_and_vertex_points() {
    let p = triangle();
    let pts = vec![
        vec![q(1, 4), q(1, 2)],
        vec![q(1, 2), q(0, 1)], // on an edge
        vec![q(0, 1), q(1, 1)], // a vertex
        vec![q(1, 3), q(1, 3)], // not a dyadic point: judged at its f64 rounding
    ];
    let good = compare(
        &p,
        &pts,
        |x| vec![1.0 - x[0] - x[1], x[0], x[1]],
        &Options::default(),
    )
    .unwrap();
    assert_eq!(good.points, 4);
    assert!(good.passed(), "{}", good.to_text());
    // vertices 1 and 2 swapped: caught everywhere but on the diagonal x = y (the centroid)
    let swapped = compare(
        &p,
        &pts,
        |x| vec![1.0 - x[0] - x[1], x[1], x[0]],
        &Options::default(),
    )
    .unwrap();
    assert_eq!(swapped.beyond_tolerance, 3);
    // unnormalized weights with a point-dependent scale
    let weights = compare(
        &p,
        &pts,
        |x| {
            let s = 1.0 + x[0];
            vec![s * (1.0 - x[0] - x[1]), s * x[0], s * x[1]]
        },
        &Options {
            weights: true,
            ..Options::default()
        },
    )
    .unwrap();
    assert!(weights.passed(), "{}", weights.to_text());
    assert!(weights.scale.is_some());
}

#[test]
fn compare_refuses_exterior_points_unless_extended() {
    let p = triangle();
    let pts = vec![vec![q(1, 1), q(1, 1)]];
    let f = |x: &[f64]| vec![1.0 - x[0] - x[1], x[0], x[1]];
    let e = compare(&p, &pts, f, &Options::default()).unwrap_err();
    assert!(
        matches!(e, OracleError::Coordinates { index: 0, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("outside"));
    // the extension of barycentric coordinates is the same affine functions
    let r = compare(
        &p,
        &pts,
        f,
        &Options {
            extend: true,
            ..Options::default()
        },
    )
    .unwrap();
    assert!(r.passed());
    assert_eq!(r.worst_point.unwrap().location, Some(Location::Exterior));
    let e = compare(&p, &[vec![q(1, 1)]], f, &Options::default()).unwrap_err();
    assert_eq!(
        e,
        OracleError::Dimension {
            index: 0,
            expected: 2,
            got: 1
        }
    );
}

#[test]
fn text_and_json_reports_say_the_same() {
    let mut j = Judge::new(Options::default());
    j.add(
        &[q(1, 2)],
        &[q(1, 2), q(1, 2)],
        &[q(1, 2), q(1, 2).add(&q(1, 1000))],
    )
    .unwrap();
    let r = j.report();
    let t = r.to_text();
    assert!(t.contains("beyond tolerance:   1 (first: point 0)"), "{t}");
    assert!(t.contains("verdict: FAIL"), "{t}");
    let v = r.to_json();
    assert_eq!(v["points"], 1);
    assert_eq!(v["worst_point"], 0);
    assert_eq!(v["beyond_tolerance"], 1);
    assert_eq!(v["max_abs_error"], 0.001);
    assert_eq!(v["worst"]["expected"][1], "1/2");
    assert_eq!(v["worst"]["entry"], 1);
}
