//! `oracle::Judge::fresh_at` / `Judge::merge` and `oracle::compare_parallel`: judging a
//! batch in consecutive pieces and merging them in order gives exactly the report of one
//! sequential judge. Provenance: the sequential judge (`Judge::add_sample` in order, and
//! `compare`) is the reference; the pieces are cut at every position.

use polardual::oracle::{compare, compare_parallel, Judge, Options, Sample};
use polardual::wachspress::Location;
use polardual::{Polytope, Rational, Scalar};

fn q(p: i64, d: i64) -> Rational {
    Rational::from_ratio(p, d)
}

/// One point of the batch: the segment [0, 1] at x = k/16 (exact coordinates
/// `1 − x, x`, linear interpolation), given values off by a planted error that varies
/// with `k` (several points share the largest error, so the "first worst" rule matters;
/// in the weights mode the values are also scaled by a factor that varies with `k`),
/// gradients `(−1, 1)` off by a smaller error, every third point a vertex-like skip.
struct Point {
    x: Vec<Rational>,
    expected: Vec<Rational>,
    given: Vec<Rational>,
    weight_sum: Rational,
    grads_given: Option<Vec<Rational>>,
}

fn batch(weights: bool) -> Vec<Point> {
    (0..40i64)
        .map(|k| {
            let x = q(k % 17, 16);
            let expected = vec![Rational::one().sub(&x), x.clone()];
            // errors: 0, 1e-12·(k mod 5), and the largest 1e-6 at k = 7, 19, 31
            let err = if k % 12 == 7 {
                q(1, 1_000_000)
            } else {
                q(k % 5, 1_000_000_000_000)
            };
            // in the weights mode, unnormalized: scaled by (k mod 3) + 1, a spread
            let scale = if weights {
                q(k % 3 + 1, 1)
            } else {
                Rational::one()
            };
            let given = vec![expected[0].add(&err).mul(&scale), expected[1].mul(&scale)];
            let grads_given = (k % 3 != 0).then(|| vec![q(-1, 1).add(&err), q(1, 1)]);
            Point {
                x: vec![x],
                expected,
                given,
                weight_sum: q(k % 2 + 1, 1),
                grads_given,
            }
        })
        .collect()
}

fn add(judge: &mut Judge, p: &Point) {
    judge
        .add_sample(&Sample {
            x: &p.x,
            expected: &p.expected,
            given: &p.given,
            vertex_entries: Some(2),
            weight_sum: Some(&p.weight_sum),
            location: Some(Location::Interior),
            lines: Some((1, 1)),
        })
        .expect("a valid sample");
    match &p.grads_given {
        Some(g) => judge
            .add_gradients(&p.x, &[vec![q(-1, 1)], vec![q(1, 1)]], g)
            .expect("valid gradients"),
        None => judge.skip_gradients(),
    }
}

#[test]
fn merged_pieces_report_what_one_sequential_judge_reports() {
    for opts in [
        Options::default(),
        Options {
            relative: true,
            ..Options::default()
        },
        Options {
            weights: true,
            tol: 0.0,
            ..Options::default()
        },
    ] {
        let pts = batch(opts.weights);
        let mut whole = Judge::new(opts.clone());
        for p in &pts {
            add(&mut whole, p);
        }
        let expected = whole.report();
        // absolute errors: the planted largest error 1e-6 at k = 7, 19, 31 ties, and the
        // worst point is the first of them
        if !opts.relative && !opts.weights {
            assert_eq!(expected.worst_point.as_ref().map(|w| w.index), Some(7));
            assert_eq!(expected.beyond_tolerance, 3);
        }
        // one cut at every position, and pieces of every length
        for cut in 0..=pts.len() {
            let mut first = Judge::new(opts.clone());
            for p in &pts[..cut] {
                add(&mut first, p);
            }
            let mut second = first.fresh_at(cut as u64);
            for p in &pts[cut..] {
                add(&mut second, p);
            }
            first.merge(second);
            assert_eq!(first.report(), expected, "cut at {cut}");
            assert_eq!(first.points(), pts.len() as u64);
        }
        for len in 1..=7 {
            let template = Judge::new(opts.clone());
            let mut merged = template.fresh_at(0);
            for (c, chunk) in pts.chunks(len).enumerate() {
                let mut piece = template.fresh_at((c * len) as u64);
                for p in chunk {
                    add(&mut piece, p);
                }
                merged.merge(piece);
            }
            assert_eq!(merged.report(), expected, "pieces of {len}");
        }
    }
}

#[test]
fn compare_parallel_gives_compares_report_and_error() {
    // the triangle (0,0), (1,0), (0,1): coordinates 1 − x − y, x, y
    let p = Polytope::from_vertices(&[
        vec![q(0, 1), q(0, 1)],
        vec![q(1, 1), q(0, 1)],
        vec![q(0, 1), q(1, 1)],
    ])
    .expect("a triangle");
    let pts: Vec<Vec<Rational>> = (0..3000i64)
        .map(|k| vec![q(k % 13, 32), q(k % 11, 32)])
        .collect();
    let f = |x: &[f64]| vec![1.0 - x[0] - x[1], x[0] * (1.0 + 1e-13), x[1]];
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("a pool");
    let opts = Options::default();
    let par = pool.install(|| compare_parallel(&p, &pts, f, &opts));
    assert_eq!(par, compare(&p, &pts, f, &opts));
    // two points outside, at 1000 and 2500: both report the first
    let mut bad = pts.clone();
    bad[2500] = vec![q(2, 1), q(0, 1)];
    bad[1000] = vec![q(1, 1), q(1, 1)];
    let par = pool.install(|| compare_parallel(&p, &bad, f, &opts));
    let seq = compare(&p, &bad, f, &opts);
    assert!(seq.is_err());
    assert_eq!(par, seq);
}
