//! Property tests of *your* implementation against the exact coordinates (feature
//! `proptest`): [`check_implementation`] drives a function over random polytopes in 2–5D
//! (from [`crate::strategies`]) and over interior, boundary, vertex and (optionally)
//! exterior points of each, judges every polytope with [`compare`], and on
//! a failure shrinks to the smallest failing polytope (fewest vertices, lowest dimension,
//! smallest coordinates — the strategies shrink the number of points, since a point set is
//! a `proptest` `vec`, and every coordinate towards 0).
//!
//! ```
//! use polardual::oracle::proptest::{check_implementation, Config};
//! use polardual::{Polytope, Rational, Scalar};
//! // "your" implementation: here polardual's own f64 path, which passes
//! let mine = |p: &Polytope<Rational>, x: &[f64]| -> Vec<f64> {
//!     let xr: Vec<Rational> = x.iter().filter_map(|&v| Rational::from_f64(v)).collect();
//!     p.wachspress()
//!         .coordinates_f64(&xr, &Default::default())
//!         .map(|c| c.coordinates)
//!         .unwrap_or_default()
//! };
//! let config = Config { cases: 8, ..Config::default() };
//! assert!(check_implementation(mine, &config).is_ok());
//! // a wrong one fails, shrunk to a small polytope
//! let wrong = |p: &Polytope<Rational>, x: &[f64]| -> Vec<f64> {
//!     let mut c = mine(p, x);
//!     c[0] += 1e-6;
//!     c
//! };
//! let failure = check_implementation(wrong, &config).unwrap_err();
//! assert_eq!(failure.polytope.dim(), 2);
//! ```

use super::{compare, Options, OracleError, Report};
use crate::polytope::Polytope;
use crate::scalar::Scalar;
use crate::strategies::{integer_point_set, max_generators};
use crate::Rational;
use ::proptest::collection::vec;
use ::proptest::prelude::*;
use ::proptest::test_runner::{TestCaseError, TestError, TestRunner};
use std::ops::RangeInclusive;

/// What [`check_implementation`] tries.
#[derive(Clone, Debug)]
pub struct Config {
    /// Dimensions of the random polytopes. Default `2..=5`.
    pub dims: RangeInclusive<usize>,
    /// Random polytopes to try (proptest cases). Default 64.
    pub cases: u32,
    /// Interior points per polytope (random positive combinations of the vertices).
    /// Default 8.
    pub interior: usize,
    /// Also boundary points (facet centroids, edge midpoints) and the vertices. Default on.
    pub boundary: bool,
    /// Also exterior points (each vertex reflected through the centroid of the vertices:
    /// `2 v − c`), judged against the exterior extension. Default off.
    pub exterior: bool,
    /// How to judge (tolerance, relative, weights). `extend` is set from `exterior`.
    pub options: Options,
    /// The seed of proptest's random number generator (deterministic runs). Default 0.
    pub seed: u64,
    /// The most shrinking steps after a failure (set here, not from `PROPTEST_*`
    /// environment variables, so the smallest case does not depend on the environment).
    /// Default 4096.
    pub max_shrink_iters: u32,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            dims: 2..=5,
            cases: 64,
            interior: 8,
            boundary: true,
            exterior: false,
            options: Options::default(),
            seed: 0,
            max_shrink_iters: 4096,
        }
    }
}

/// The smallest failing case found.
#[derive(Clone, Debug)]
pub struct Failure {
    /// The vertex list of the polytope (integer coordinates), as given to
    /// [`Polytope::from_vertices`]; paste it into a test.
    pub points: Vec<Vec<Rational>>,
    /// The polytope.
    pub polytope: Polytope<Rational>,
    /// The oracle's report on it (`None` when the implementation made `compare` fail, e.g.
    /// with NaN; then `error` says why).
    pub report: Option<Report>,
    /// The error of `compare`, when there is one.
    pub error: Option<OracleError>,
    /// proptest's message (including a panic of the implementation).
    pub message: String,
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let rows: Vec<String> = self
            .points
            .iter()
            .map(|r| {
                let c: Vec<String> = r.iter().map(Scalar::to_exact_string).collect();
                format!("[{}]", c.join(", "))
            })
            .collect();
        writeln!(
            f,
            "smallest failing polytope: dimension {}, {} vertices, from the points [{}]",
            self.polytope.dim(),
            self.polytope.vertices().len(),
            rows.join(", ")
        )?;
        if let Some(r) = &self.report {
            write!(f, "{}", r.to_text())?;
        }
        if let Some(e) = &self.error {
            writeln!(f, "error: {e}")?;
        }
        write!(f, "{}", self.message)
    }
}

/// The points judged on `p` (see [`Config`]): `weights[k]` gives the positive integer
/// weights of the `k`-th interior point (reused cyclically over the vertices; the first
/// vertex's weight is raised so that the total is a power of two). Every point is a
/// combination of the (integer) vertices with a power-of-two denominator, hence exactly an
/// `f64` (for coordinates of the strategies' size): boundary points stay on the boundary.
/// Facet points are such combinations of the facet's vertices, edge points of the edge's.
pub fn sample_points(
    p: &Polytope<Rational>,
    weights: &[Vec<u8>],
    config: &Config,
) -> Vec<Vec<Rational>> {
    let d = p.dim();
    let vs = p.vertices();
    // weights with a power-of-two total, so that every point is dyadic with a small
    // denominator: exactly an f64, and a boundary point stays on the boundary in f64
    let combine = |idx: &[usize], w: &[u8]| -> Vec<Rational> {
        let mut ws: Vec<i64> = (0..idx.len())
            .map(|n| i64::from(w.get(n % w.len().max(1)).copied().unwrap_or(1).max(1)))
            .collect();
        let sum: i64 = ws.iter().sum();
        let total = (sum as u64).next_power_of_two() as i64;
        if let Some(first) = ws.first_mut() {
            *first += total - sum;
        }
        let mut x = vec![Rational::zero(); d];
        for (&i, &wi) in idx.iter().zip(&ws) {
            let wi = Rational::from_i64(wi);
            for (xk, vk) in x.iter_mut().zip(&vs[i]) {
                xk.add_assign(&wi.mul(vk));
            }
        }
        let total = Rational::from_i64(total);
        x.iter().map(|xk| xk.div(&total)).collect()
    };
    let all: Vec<usize> = (0..vs.len()).collect();
    let mut out: Vec<Vec<Rational>> = weights
        .iter()
        .take(config.interior)
        .map(|w| combine(&all, w))
        .collect();
    if config.boundary {
        for f in p.facet_vertices() {
            out.push(combine(f, &[1]));
        }
        for &(i, j) in p.edges() {
            out.push(combine(&[i, j], &[1]));
        }
        out.extend(vs.iter().cloned());
    }
    if config.exterior {
        let c = combine(&all, &[1]);
        for v in vs {
            out.push(
                v.iter()
                    .zip(&c)
                    .map(|(vk, ck)| vk.add(vk).sub(ck))
                    .collect(),
            );
        }
    }
    out
}

/// Drives `f` — your implementation: the polytope (its vertices in
/// [`Polytope::vertices`] order, which is the order of the returned values) and a point in
/// `f64` — over random polytopes and points (see [`Config`]), judging each polytope with
/// [`compare`]. `Ok(())` when every case passed; otherwise the smallest
/// failing case after shrinking. A panic of `f` counts as a failure.
///
/// Exterior points where the extension is undefined (on a facet hyperplane, at a pole) are
/// left out.
pub fn check_implementation<F>(f: F, config: &Config) -> Result<(), Box<Failure>>
where
    F: Fn(&Polytope<Rational>, &[f64]) -> Vec<f64>,
{
    let opts = Options {
        extend: config.exterior,
        ..config.options.clone()
    };
    let n_interior = config.interior;
    let dims = config.dims.clone();
    let strategy = dims.prop_flat_map(move |d| {
        (
            integer_point_set(d, d + 1..max_generators(d) + 1, -4..=4),
            vec(vec(1u8..=5, 1..=6), n_interior),
        )
    });
    let judge = |pts: &[Vec<Rational>], w: &[Vec<u8>]| -> Result<Option<Report>, Failed> {
        let Ok(p) = Polytope::from_vertices(pts) else {
            return Ok(None);
        };
        let mut points = sample_points(&p, w, config);
        if config.exterior {
            let eval = p.wachspress();
            let wopts = crate::wachspress::Options {
                gradient: false,
                extend: true,
            };
            points.retain(|x| {
                let xf: Option<Vec<Rational>> =
                    x.iter().map(|v| Rational::from_f64(v.to_f64())).collect();
                xf.is_some_and(|xf| eval.coordinates(&xf, &wopts).is_ok())
            });
        }
        match compare(&p, &points, |x| f(&p, x), &opts) {
            Ok(r) if r.passed() => Ok(Some(r)),
            Ok(r) => Err(Box::new((p, Some(r), None))),
            Err(e) => Err(Box::new((p, None, Some(e)))),
        }
    };
    let mut runner = TestRunner::new_with_rng(
        ::proptest::test_runner::Config {
            cases: config.cases,
            failure_persistence: None,
            max_shrink_iters: config.max_shrink_iters,
            ..::proptest::test_runner::Config::default()
        },
        ::proptest::test_runner::TestRng::from_seed(
            ::proptest::test_runner::RngAlgorithm::ChaCha,
            &seed_bytes(config.seed),
        ),
    );
    let result = runner.run(&strategy, |(pts, w)| match judge(&pts, &w) {
        Ok(_) => Ok(()),
        Err(b) => {
            let (p, r, e) = *b;
            Err(TestCaseError::fail(format!(
                "{} vertices in dimension {}: {}",
                p.vertices().len(),
                p.dim(),
                e.map_or_else(
                    || r.map_or_else(String::new, |r| format!(
                        "{} points beyond tolerance",
                        r.beyond_tolerance
                    )),
                    |e| e.to_string()
                )
            )))
        }
    });
    match result {
        Ok(()) => Ok(()),
        Err(TestError::Fail(reason, (pts, w))) => {
            let message = reason.to_string();
            let again = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| judge(&pts, &w)));
            let (polytope, report, error) = match again {
                Ok(Err(x)) => *x,
                // a panic of `f` (or a flaky `f` that passed this time): no report
                _ => match Polytope::from_vertices(&pts) {
                    Ok(p) => (p, None, None),
                    Err(_) => unreachable_polytope(&pts),
                },
            };
            Err(Box::new(Failure {
                points: pts,
                polytope,
                report,
                error,
                message,
            }))
        }
        Err(TestError::Abort(reason)) => Err(Box::new(Failure {
            points: Vec::new(),
            polytope: simplex(2),
            report: None,
            error: None,
            message: format!("proptest aborted: {reason}"),
        })),
    }
}

/// A failing case: the polytope, the report or the error of `compare`.
type Failed = Box<(Polytope<Rational>, Option<Report>, Option<OracleError>)>;

fn seed_bytes(seed: u64) -> [u8; 32] {
    let mut b = [0u8; 32];
    b[..8].copy_from_slice(&seed.to_le_bytes());
    b
}

/// The standard simplex of dimension `d` (a placeholder polytope for a failure report
/// without a polytope).
fn simplex(d: usize) -> Polytope<Rational> {
    let mut pts = vec![vec![Rational::zero(); d]];
    for k in 0..d {
        let mut e = vec![Rational::zero(); d];
        e[k] = Rational::one();
        pts.push(e);
    }
    Polytope::from_vertices(&pts).unwrap_or_else(|_| unreachable!("the standard simplex is valid"))
}

/// The strategies only yield full-dimensional point sets, so `from_vertices` succeeds on
/// every failing case; this is the fallback if it ever did not.
fn unreachable_polytope(
    pts: &[Vec<Rational>],
) -> (Polytope<Rational>, Option<Report>, Option<OracleError>) {
    (simplex(pts.first().map_or(2, Vec::len).max(1)), None, None)
}
