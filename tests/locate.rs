//! The certified float filter of the `f64` path (`polardual::locate`): wherever it decides,
//! `coordinates_f64` gives bit for bit what the exact location and exact slacks give (the
//! independent route here is the same call with the filter switched off,
//! `coordinates_f64_located(.., filter = false)`, which computes every slack in rationals).

mod common;
use common::Lcg;
use polardual::check::{sample_points, SampleKind};
use polardual::corpus::{corpus, CaseInput};
use polardual::locate::{split, Filter, Filtered};
use polardual::wachspress::{Coordinates, Locate, Options, Wachspress};
use polardual::{Polytope, Rational, Scalar};
use std::path::Path;

fn bits(c: &Coordinates<f64>) -> Vec<u64> {
    c.coordinates
        .iter()
        .chain(&c.weights)
        .chain(&c.ray_weights)
        .chain(&c.ray_coordinates)
        .chain(c.gradients.iter().flatten().flatten())
        .map(|v| v.to_bits())
        .collect()
}

/// Both routes at `x` under both option sets: the same result or the same error. `Some(true)`
/// if both evaluations succeeded through the filter, `None` if one was an error.
fn same_with_and_without(w: &Wachspress<Rational>, x: &[Rational], what: &str) -> Option<bool> {
    let mut filtered = Some(true);
    for opts in [
        Options::default(),
        Options {
            gradient: true,
            extend: true,
        },
    ] {
        let with = w.coordinates_f64_located(x, &opts, true, true);
        let without = w.coordinates_f64_located(x, &opts, true, false);
        match (&with, &without) {
            (Ok((a, ra, la)), Ok((b, rb, lb))) => {
                assert_eq!(bits(a), bits(b), "{what}");
                assert_eq!(
                    (a.location, &a.face, ra),
                    (b.location, &b.face, rb),
                    "{what}"
                );
                assert_eq!(*lb, Locate::Exact, "{what}");
                filtered = filtered.map(|f| f && *la == Locate::Filter);
            }
            (Err(a), Err(b)) => {
                assert_eq!(a, b, "{what}");
                filtered = None;
            }
            _ => panic!("{what}: with the filter {with:?}, without {without:?}"),
        }
    }
    filtered
}

fn polytope(input: &CaseInput<Rational>) -> Option<Polytope<Rational>> {
    match input {
        CaseInput::Generators(g) => Polytope::from_generators(g).ok(),
        CaseInput::Inequalities(h) => Polytope::from_inequalities(h).ok(),
    }
}

/// Each coordinate moved to the next double up (or down): within one ulp of `x`.
fn nudge(x: &[Rational], up: bool) -> Vec<Rational> {
    x.iter()
        .map(|q| {
            let f = q.to_f64();
            Rational::from_f64(if up { f.next_up() } else { f.next_down() }).unwrap()
        })
        .collect()
}

fn scaled(p: &Polytope<Rational>, x: &[Rational], k: i32) -> (Polytope<Rational>, Vec<Rational>) {
    let s = Rational::from_f64(2f64.powi(k)).unwrap();
    let rows: Vec<Vec<Rational>> = p
        .vertices()
        .iter()
        .map(|v| v.iter().map(|c| c.mul(&s)).collect())
        .collect();
    let q = Polytope::from_vertices(&rows).unwrap();
    (q, x.iter().map(|c| c.mul(&s)).collect())
}

#[test]
fn corpus_points_agree_bit_for_bit_and_the_filter_decides_the_interior() {
    let mut decided = 0;
    for case in corpus() {
        let Some(p) = polytope(&case.input) else {
            continue;
        };
        if p.vertices().len() > 40 || p.wachspress_simplex_count(5_000).is_err() {
            continue;
        }
        let w = p.wachspress();
        for (kind, x) in sample_points(&p) {
            let what = format!("{} at {kind:?}", case.name);
            let f = same_with_and_without(&w, &x, &what);
            // the centroid of a bounded polytope with small integer data: every slack is a
            // rational with a small denominator, far from a tie, so the filter decides
            if kind == SampleKind::Centroid && p.rays().is_empty() {
                assert_eq!(f, Some(true), "{what}: the filter did not decide");
                decided += 1;
            }
            // on a facet, an edge, a vertex: never decided by the filter (a zero slack)
            if matches!(
                kind,
                SampleKind::Facet(_) | SampleKind::Edge { .. } | SampleKind::Vertex(_)
            ) {
                assert_ne!(
                    f,
                    Some(true),
                    "{what}: a boundary point went through the filter"
                );
            }
            // within one ulp of each sample (in and out of P near facets and vertices)
            for up in [true, false] {
                same_with_and_without(&w, &nudge(&x, up), &format!("{what}, nudged {up}"));
            }
        }
    }
    assert!(decided >= 10, "only {decided} corpus centroids");
}

#[test]
fn polytopes_scaled_by_two_to_the_500_agree() {
    // the pentagon of CGAL's documentation and a 3-cube, with a point inside and points
    // one ulp off a vertex and off an edge midpoint, scaled by 2^500 and 2^-500 (their
    // primitive facet rows then have entries 2^±500 times small integers: exact doubles)
    let q = |n: i64, d: i64| Rational::from_ratio(n, d);
    let pent = vec![
        vec![q(0, 1), q(0, 1)],
        vec![q(1, 1), q(0, 1)],
        vec![q(5, 4), q(3, 4)],
        vec![q(1, 2), q(3, 2)],
        vec![q(-1, 4), q(3, 4)],
    ];
    let cube: Vec<Vec<Rational>> = (0..8)
        .map(|i| (0..3).map(|k| q(((i >> k) & 1) * 2 - 1, 1)).collect())
        .collect();
    // (the cube at 2^±300 only: at 2^±500 its weights, near 2^∓1500, leave f64)
    for (vs, inside, ks) in [
        (pent, vec![q(1, 2), q(1, 2)], [500, -500]),
        (cube, vec![q(1, 3), q(-1, 7), q(2, 5)], [300, -300]),
    ] {
        let p = Polytope::from_vertices(&vs).unwrap();
        let v0 = vs[0].clone();
        let mid: Vec<Rational> = vs[0]
            .iter()
            .zip(&vs[1])
            .map(|(a, b)| a.add(b).div(&q(2, 1)))
            .collect();
        let mut taken = 0;
        for k in ks {
            for x in [
                inside.clone(),
                nudge(&v0, true),
                nudge(&mid, false),
                mid.clone(),
            ] {
                let (ps, xs) = scaled(&p, &x, k);
                let w = ps.wachspress();
                let f = same_with_and_without(&w, &xs, &format!("2^{k} at {x:?}"));
                if x == inside {
                    // far from every facet: the filter decides at both scales
                    assert_eq!(f, Some(true), "2^{k}: the filter did not decide at {x:?}");
                    taken += usize::from(f == Some(true));
                }
            }
        }
        assert_eq!(taken, 2);
    }
}

#[test]
fn random_decimal_points_in_the_pentagon_take_the_filter() {
    // 17-significant-digit decimals as Python's repr prints doubles (what a point file
    // from another tool holds), read exactly: numerators above 2^53 take the split with a
    // remainder. Inside the pentagon every one is decided; outside and near facets the
    // routes agree.
    let q = |n: i64, d: i64| Rational::from_ratio(n, d);
    let p = Polytope::from_vertices(&[
        vec![q(0, 1), q(0, 1)],
        vec![q(1, 1), q(0, 1)],
        vec![q(5, 4), q(3, 4)],
        vec![q(1, 2), q(3, 2)],
        vec![q(-1, 4), q(3, 4)],
    ])
    .unwrap();
    let w = p.wachspress();
    let mut rng = Lcg(11);
    let (mut inside, mut decided) = (0, 0);
    for _ in 0..3000 {
        let x: Vec<Rational> = [(-0.25, 1.5), (0.0, 1.5)]
            .iter()
            .map(|&(lo, len)| {
                let f = lo + len * rng.unit_53_bits();
                let t = format!("{f:.16e}");
                let (m, e) = t.split_once('e').unwrap();
                let digits = m.replace('.', "");
                let e: i32 = e.parse::<i32>().unwrap() - 16;
                let (n, d) = if e >= 0 {
                    (
                        format!("{digits}{}", "0".repeat(e as usize)),
                        "1".to_string(),
                    )
                } else {
                    (digits, format!("1{}", "0".repeat((-e) as usize)))
                };
                Rational::from_decimal_ratio(&n, &d).unwrap()
            })
            .collect();
        let f = same_with_and_without(&w, &x, &format!("{x:?}"));
        if w.at(&x).is_ok() {
            inside += 1;
            decided += usize::from(f == Some(true));
        }
    }
    assert!(inside > 1000, "{inside}");
    assert_eq!(decided, inside);
}

#[test]
fn the_filter_is_exact_where_it_decides_on_near_facet_points() {
    // points within a few ulps of the facet x + y ≤ 1 of the triangle (0,0), (1,0), (0,1):
    // t + (1 − t) nudged by k ulps, for many t; the filter may decide only with the exact
    // sign and the correctly rounded slack (checked against the exact rational slack)
    let q = |n: i64, d: i64| Rational::from_ratio(n, d);
    let p = Polytope::from_vertices(&[
        vec![q(0, 1), q(0, 1)],
        vec![q(1, 1), q(0, 1)],
        vec![q(0, 1), q(1, 1)],
    ])
    .unwrap();
    let flt = Filter::new(2, p.facets().iter().map(|f| (&f.a[..], &f.b))).unwrap();
    let mut rng = Lcg(5);
    let mut seen = [0usize; 3];
    for _ in 0..2000 {
        let t = rng.unit_53_bits();
        let mut y = 1.0 - t;
        for _ in 0..(rng.next() % 5) {
            y = if rng.next().is_multiple_of(2) {
                y.next_up()
            } else {
                y.next_down()
            };
        }
        let x = [
            Rational::from_f64(t).unwrap(),
            Rational::from_f64(y).unwrap(),
        ];
        let exact: Vec<Rational> = p
            .facets()
            .iter()
            .map(|f| {
                f.a.iter()
                    .zip(&x)
                    .fold(f.b.clone(), |s, (a, xi)| s.sub(&a.mul(xi)))
            })
            .collect();
        match flt.locate(&x) {
            Filtered::Interior(ell) => {
                seen[0] += 1;
                for (l, e) in ell.iter().zip(&exact) {
                    assert!(e.sign().is_gt());
                    assert_eq!(Rational::from_f64(*l).unwrap(), {
                        // the nearest double of e, from the exact rational by malachite
                        Rational::from_f64(e.to_f64()).unwrap()
                    });
                }
            }
            Filtered::Exterior => {
                seen[1] += 1;
                assert!(exact.iter().all(|e| !e.is_zero()));
                assert!(exact.iter().any(|e| e.sign().is_lt()));
            }
            Filtered::Undecided => seen[2] += 1,
        }
    }
    // all three outcomes occur (the slack of x + y ≤ 1 is an exact multiple of 2^-53 or
    // 0, or a few ulps off: decided inside, decided outside, and on the facet undecided)
    assert!(seen.iter().all(|&n| n > 0), "{seen:?}");
}

#[test]
fn splits_of_decimals_hold_their_error_bounds() {
    // every split x = hi + lo + ε has |ε| ≤ err, checked exactly in rationals
    let mut rng = Lcg(3);
    for _ in 0..2000 {
        let n = (rng.next() as i64) * if rng.next().is_multiple_of(2) { 1 } else { -1 };
        let d = 1 + (rng.next() as i64 % 1_000_000_000_000_000);
        let x = Rational::from_ratio(n, d);
        let s = split(&x).unwrap();
        let sum = Rational::from_f64(s.hi)
            .unwrap()
            .add(&Rational::from_f64(s.lo).unwrap());
        assert!(
            x.sub(&sum).abs() <= Rational::from_f64(s.err).unwrap(),
            "{x}"
        );
    }
}

#[test]
fn fuzz_corpora_replay_through_the_filter_body() {
    // the committed inputs of the f64, wachspress and coords targets, read by the filter
    // target's decoder (any bytes are a case)
    let mut n = 0;
    for target in ["f64", "wachspress", "coords", "filter"] {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fuzz/corpus")
            .join(target);
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries {
            let path = e.unwrap().path();
            if path.is_file() {
                polardual::fuzz::filter(&std::fs::read(&path).unwrap());
                n += 1;
            }
        }
    }
    assert!(n > 0);
}
