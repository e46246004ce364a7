//! Judging another implementation's numbers against the exact Wachspress coordinates: the
//! report behind `polardual check`.
//!
//! A [`Judge`] receives one point at a time — the point `x`, polardual's exact expected
//! values and the other side's values — and keeps only running maxima, counts, a histogram
//! and the worst point, so millions of points are judged in constant memory. Its
//! [`Report`] is printed as text ([`Report::write_text`]) or JSON ([`Report::to_json`]);
//! the command line only feeds the judge and prints the report.
//!
//! **Exactness of the verdict.** Every error is computed in exact rational arithmetic:
//! `|given − expected|` (and, for the relative error, divided exactly by `|expected|`), and
//! compared *exactly* with the tolerance (the exact rational value of the `f64` `tol`).
//! Only the numbers shown in the report (`max_abs_error`, …) are rounded, to the nearest
//! `f64`. So the verdict never depends on float cancellation. An `f64` value of the other
//! side is converted to the exact dyadic rational it denotes ([`Judge::add_f64`]); a value
//! read from text (`0.1`, `1e-3`, `1/3`) is the exact rational it spells.
//!
//! **Per-point error.** The error of a point is the largest error over its coordinates
//! (the `∞`-norm of the difference); the point is *beyond tolerance* when that is `> tol`
//! (strictly). With [`Options::relative`] the verdict, the histogram and the worst point
//! use the relative error, otherwise the absolute one; both maxima are always reported.
//!
//! **Relative error** of one coordinate: `|g − e| / |e|` when the exact value `e` is not 0.
//! Where `e = 0` (a coordinate of a vertex off the smallest face of a boundary point, at a
//! vertex), there is no scale to be relative to, and the relative error is defined as the
//! absolute error `|g|` (denominator 1): an exact zero computed as `1e-17` is then an error
//! of `1e-17`, not an infinite one.
//!
//! **Weights** ([`Options::weights`]): the other side gives unnormalized weights `w'`. They
//! are normalized exactly, `b'_i = w'_i / Σ w'` (the sum over the vertex entries, see
//! [`Judge::add_sample`]), before the comparison with the exact coordinates. The *scale* of
//! a point is `Σ w' / Σ w` where `w` are polardual's weights (when the caller passes their
//! sum, as `check` does), else `Σ w'` itself; the report gives its minimum and maximum over
//! the points. Wachspress weights are unique only up to a factor, which may depend on the
//! point only through a common normalization; a scale spread `max/min` far from 1 says that
//! the other side's weights differ from polardual's by a point-dependent factor (harmless
//! for the coordinates, but not the same weights).
//!
//! **Gradients** ([`Judge::add_gradients`]) are judged in a section of their own with the
//! same rules; the values compared are `∂b_i/∂x_k`, flattened row by row (vertex `i`, then
//! direction `k`).
//!
//! ```
//! use polardual::oracle::{Judge, Options};
//! use polardual::{Rational, Scalar};
//! let q = |p, d| Rational::from_ratio(p, d);
//! let mut judge = Judge::new(Options::default());
//! // the segment [0, 1] at x = 3/4: exact coordinates 1/4, 3/4 (linear interpolation)
//! let x = [q(3, 4)];
//! judge.add_f64(&x, &[q(1, 4), q(3, 4)], &[0.25, 0.75]).unwrap();
//! judge.add_f64(&x, &[q(1, 4), q(3, 4)], &[0.25 + 1e-9, 0.75]).unwrap();
//! let report = judge.report();
//! assert_eq!(report.points, 2);
//! assert_eq!(report.beyond_tolerance, 1);
//! assert_eq!(report.worst_point.as_ref().map(|w| w.index), Some(1));
//! assert!(!report.passed());
//! ```

pub mod certified;
pub mod golden;

use crate::polytope::Polytope;
use crate::scalar::Scalar;
use crate::wachspress::{CoordError, Location};
use crate::Rational;
use certified::{CertTally, CertifiedReport};
use serde_json::{json, Value};

#[cfg(feature = "proptest")]
pub mod proptest;
pub mod values;
pub use values::{RawValues, ValuesError, ValuesErrorKind, ValuesParser, ValuesReader, ValuesRow};

/// The default tolerance, `1e-10`, on the absolute (or relative) error of a coordinate.
///
/// Why this value: a correct `f64` implementation of the closed form loses a few units in
/// the last place per operation; for the moderately conditioned points of a test (slacks
/// not below about `1e-4` of the polytope's size) that is below `1e-13`, and polardual's own
/// `coords --f64` output is within a few ulps (`2.2e-16` each) of the exact value. An error
/// of `1e-9` — a real bug, or a value printed with 9 digits — must fail. `1e-10` sits three
/// decades above honest rounding and one decade below `1e-9`.
pub const DEFAULT_TOL: f64 = 1e-10;

/// How to judge.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// The tolerance: a point is beyond tolerance when its error is `> tol` (strictly),
    /// compared exactly. Default [`DEFAULT_TOL`].
    pub tol: f64,
    /// Judge by the relative error (see the module documentation) instead of the absolute.
    pub relative: bool,
    /// The given values are unnormalized weights: normalize before comparing.
    pub weights: bool,
    /// For [`compare`]: points outside the polytope are judged against the exterior
    /// extension of the coordinates instead of being refused.
    pub extend: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            tol: DEFAULT_TOL,
            relative: false,
            weights: false,
            extend: false,
        }
    }
}

/// Why a point cannot be judged. The index is the 0-based index of the point in the order
/// the points were added.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OracleError {
    /// The given values have the wrong number of entries.
    #[error("point {index}: {got} values given, expected {expected} (one per {what})")]
    Length {
        /// The point.
        index: u64,
        /// The expected count.
        expected: usize,
        /// The count given.
        got: usize,
        /// What each value stands for ("coordinate", "vertex and ray", "gradient entry").
        what: &'static str,
    },
    /// A given value is NaN or infinite.
    #[error("point {index}: value {} is {value}, not a finite number", entry + 1)]
    NotFinite {
        /// The point.
        index: u64,
        /// The 0-based entry within the point's values.
        entry: usize,
        /// The value (NaN or ±inf).
        value: f64,
    },
    /// Weights that sum to 0 cannot be normalized.
    #[error("point {index}: the given weights sum to 0, so they cannot be normalized")]
    ZeroWeightSum {
        /// The point.
        index: u64,
    },
    /// The point has the wrong dimension.
    #[error("point {index}: the point has {got} coordinates, expected {expected}")]
    Dimension {
        /// The point.
        index: u64,
        /// The dimension of the polytope.
        expected: usize,
        /// The number of coordinates given.
        got: usize,
    },
    /// polardual cannot compute the exact coordinates at the point ([`compare`]), e.g. it is
    /// outside and [`Options::extend`] is off.
    #[error("point {index}: {error}")]
    Coordinates {
        /// The point.
        index: u64,
        /// Why.
        error: CoordError,
    },
}

/// The error histogram: how many points have their error (in the judged measure) in each
/// decade. Bins: exactly 0; `(0, 1e-16)`; `[1e-16, 1e-15)`, …, `[1e-2, 1e-1)`; `≥ 1e-1`.
/// A point falls in the bin of its exact error (no rounding at a bin edge).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Histogram {
    /// Points whose values are exactly right.
    pub exact: u64,
    /// Points with `0 < error < 1e-16`.
    pub below: u64,
    /// `decades[k]`: points with `1e-(16−k) ≤ error < 1e-(15−k)`, `k = 0..15`
    /// (`decades[0]` is `[1e-16, 1e-15)`, `decades[14]` is `[1e-2, 1e-1)`).
    pub decades: [u64; 15],
    /// Points with `error ≥ 1e-1`.
    pub large: u64,
}

impl Histogram {
    /// The bins as `(label, lower, upper, count)`, in increasing order (`upper` is `None`
    /// for the last bin).
    pub fn bins(&self) -> Vec<(String, f64, Option<f64>, u64)> {
        let mut out = vec![
            ("0".to_string(), 0.0, Some(0.0), self.exact),
            ("(0, 1e-16)".to_string(), 0.0, Some(1e-16), self.below),
        ];
        for (k, &c) in self.decades.iter().enumerate() {
            let lo = 16 - k as i32;
            out.push((
                format!("[1e-{lo}, 1e-{})", lo - 1),
                10f64.powi(-lo),
                Some(10f64.powi(1 - lo)),
                c,
            ));
        }
        out.push((">= 1e-1".to_string(), 0.1, None, self.large));
        out
    }

    fn to_json(&self) -> Value {
        Value::Array(
            self.bins()
                .into_iter()
                .map(|(label, lo, hi, count)| {
                    json!({ "bin": label, "lower": lo, "upper": hi, "count": count })
                })
                .collect(),
        )
    }
}

/// The worst point of a report (largest error in the judged measure; the first such).
#[derive(Clone, Debug, PartialEq)]
pub struct Worst {
    /// 0-based index of the point (the line index in PTS for `check`).
    pub index: u64,
    /// The 1-based lines of the point and of its values in their files, when known.
    pub lines: Option<(usize, usize)>,
    /// Where the point lies, when known.
    pub location: Option<Location>,
    /// The point.
    pub x: Vec<Rational>,
    /// The exact expected values.
    pub expected: Vec<Rational>,
    /// The given values, as compared (normalized for [`Options::weights`]).
    pub given: Vec<Rational>,
    /// The 0-based entry with the largest error.
    pub entry: usize,
    /// The point's error in the judged measure (nearest `f64`).
    pub error: f64,
    /// The point's largest absolute error (nearest `f64`).
    pub abs_error: f64,
    /// The point's largest relative error (nearest `f64`).
    pub rel_error: f64,
}

/// The spread of the weight scale over the points ([`Options::weights`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Scale {
    /// Smallest scale (nearest `f64`).
    pub min: f64,
    /// Largest scale (nearest `f64`).
    pub max: f64,
    /// `true` when the scale is `Σ given / Σ polardual's weights` at every point; `false`
    /// when polardual's weight sums were not supplied and it is `Σ given`.
    pub relative_to_polardual: bool,
}

/// The gradient section of a report ([`Judge::add_gradients`]).
#[derive(Clone, Debug, PartialEq)]
pub struct GradientReport {
    /// Points whose gradients were judged.
    pub points: u64,
    /// Points whose gradients were not judged (no exact gradient there, e.g. on the
    /// boundary, see [`Judge::skip_gradients`]).
    pub skipped: u64,
    /// Largest absolute error of a gradient entry.
    pub max_abs_error: f64,
    /// Largest relative error of a gradient entry.
    pub max_rel_error: f64,
    /// The worst point.
    pub worst_point: Option<Worst>,
    /// Points whose gradient error is beyond the tolerance.
    pub beyond_tolerance: u64,
    /// The histogram of the gradient errors.
    pub histogram: Histogram,
}

/// The verdict on a set of points.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// Points judged.
    pub points: u64,
    /// Largest absolute error of a value (nearest `f64`).
    pub max_abs_error: f64,
    /// Largest relative error of a value (nearest `f64`; see the module documentation).
    pub max_rel_error: f64,
    /// The worst point in the judged measure (`None` without points).
    pub worst_point: Option<Worst>,
    /// Points whose error is beyond the tolerance.
    pub beyond_tolerance: u64,
    /// The 0-based index of the first point beyond the tolerance.
    pub first_beyond: Option<u64>,
    /// The error histogram in the judged measure.
    pub histogram: Histogram,
    /// The options judged with.
    pub options: Options,
    /// The weight scale spread ([`Options::weights`] only, with at least one point).
    pub scale: Option<Scale>,
    /// The gradient section (when gradients were added or skipped).
    pub gradients: Option<GradientReport>,
    /// The band verdict of `--tol certified` ([`Judge::certified`]); then
    /// `beyond_tolerance`, `first_beyond` count the points outside their band and
    /// `worst_point` is the worst of them (if any, else the largest error as always).
    pub certified: Option<CertifiedReport>,
}

/// One point with everything known about it, for [`Judge::add_sample`].
#[derive(Clone, Copy, Debug)]
pub struct Sample<'a> {
    /// The point.
    pub x: &'a [Rational],
    /// The exact expected coordinates (input vertex order), optionally followed by the
    /// exact ray coefficients.
    pub expected: &'a [Rational],
    /// The given values, in the same order.
    pub given: &'a [Rational],
    /// How many leading entries are vertex values (the rest are ray coefficients); in
    /// weights mode only these are summed to normalize. `None`: all.
    pub vertex_entries: Option<usize>,
    /// polardual's weight sum `Σ w` at the point, for the weight scale (weights mode):
    /// `Some(w)` with `w ≠ 0` records the scale `Σ given / w`; `Some(0)` records no scale
    /// for this point (a boundary point, where polardual's weights are the face's own and
    /// not on the scale of the interior); `None` records `Σ given` itself.
    pub weight_sum: Option<&'a Rational>,
    /// Where the point lies, for the report.
    pub location: Option<Location>,
    /// The 1-based lines of the point and of its values, for the report.
    pub lines: Option<(usize, usize)>,
}

/// Running statistics of one family of values (coordinates or gradients).
#[derive(Clone, Debug, Default)]
struct Tally {
    points: u64,
    max_abs: Option<Rational>,
    max_rel: Option<Rational>,
    /// The worst point's error in the judged measure, exact.
    worst_err: Option<Rational>,
    worst: Option<Worst>,
    beyond: u64,
    first_beyond: Option<u64>,
    histogram: Histogram,
}

/// The exact decade thresholds `10^-16 … 10^-1`, ascending.
fn thresholds() -> Vec<Rational> {
    (1..=16)
        .rev()
        .map(|k| Rational::from_ratio(1, 10i64.pow(k)))
        .collect()
}

/// The absolute and relative errors `(|g − e|, |g − e| / |e|)` of a given entry `g`
/// against the exact `e` (the relative error is the absolute one where `e = 0`); `None`
/// where `g = e` (both errors are 0).
pub(crate) fn entry_error(e: &Rational, g: &Rational) -> Option<(Rational, Rational)> {
    let abs = g.sub(e).abs();
    if abs.is_zero() {
        return None;
    }
    let rel = if e.is_zero() {
        abs.clone()
    } else {
        abs.div(&e.abs())
    };
    Some((abs, rel))
}

fn bigger(slot: &mut Option<Rational>, v: &Rational) {
    if slot.as_ref().is_none_or(|m| v > m) {
        *slot = Some(v.clone());
    }
}

impl Tally {
    /// Judges one point's values; `index` is the point's index.
    fn judge(&mut self, ctx: &Context, index: u64, s: &Sample, given: &[Rational]) {
        let mut abs_max = Rational::zero();
        let mut rel_max = Rational::zero();
        let mut judged_max = Rational::zero();
        let mut entry = 0usize;
        for (k, (e, g)) in s.expected.iter().zip(given).enumerate() {
            let Some((abs, rel)) = entry_error(e, g) else {
                continue;
            };
            let judged = if ctx.relative { &rel } else { &abs };
            if *judged > judged_max {
                judged_max = judged.clone();
                entry = k;
            }
            if abs > abs_max {
                abs_max = abs;
            }
            if rel > rel_max {
                rel_max = rel;
            }
        }
        self.points += 1;
        bigger(&mut self.max_abs, &abs_max);
        bigger(&mut self.max_rel, &rel_max);
        if judged_max > ctx.tol {
            self.beyond += 1;
            self.first_beyond.get_or_insert(index);
        }
        // histogram bin, decided exactly
        if judged_max.is_zero() {
            self.histogram.exact += 1;
        } else {
            let above = ctx.thresholds.partition_point(|t| *t <= judged_max);
            match above {
                0 => self.histogram.below += 1,
                16 => self.histogram.large += 1,
                k => self.histogram.decades[k - 1] += 1,
            }
        }
        if self.worst_err.as_ref().is_none_or(|w| judged_max > *w) {
            self.worst = Some(Worst::new(
                index,
                s,
                given,
                entry,
                &judged_max,
                &abs_max,
                &rel_max,
            ));
            self.worst_err = Some(judged_max);
        }
    }
}

impl Histogram {
    /// Adds `other`'s counts bin by bin.
    fn absorb(&mut self, other: &Histogram) {
        self.exact += other.exact;
        self.below += other.below;
        for (a, b) in self.decades.iter_mut().zip(&other.decades) {
            *a += b;
        }
        self.large += other.large;
    }
}

impl Tally {
    /// Appends `later`, whose points all come after this tally's: the result is what
    /// judging all of them here, in order, would have given (the worst point stays the
    /// first of the largest errors, since `later` replaces it only when strictly worse).
    fn absorb(&mut self, later: Tally) {
        self.points += later.points;
        if let Some(v) = &later.max_abs {
            bigger(&mut self.max_abs, v);
        }
        if let Some(v) = &later.max_rel {
            bigger(&mut self.max_rel, v);
        }
        self.beyond += later.beyond;
        if self.first_beyond.is_none() {
            self.first_beyond = later.first_beyond;
        }
        self.histogram.absorb(&later.histogram);
        if let Some(w) = later.worst_err {
            if self.worst_err.as_ref().is_none_or(|mine| w > *mine) {
                self.worst_err = Some(w);
                self.worst = later.worst;
            }
        }
    }
}

/// What every tally needs to know.
#[derive(Clone, Debug)]
struct Context {
    tol: Rational,
    relative: bool,
    thresholds: Vec<Rational>,
}

/// Judges points one at a time; see the module documentation.
#[derive(Clone, Debug)]
pub struct Judge {
    opts: Options,
    ctx: Context,
    values: Tally,
    gradients: Option<Tally>,
    gradients_skipped: u64,
    /// Smallest and largest weight scale (exact).
    scale: Option<(Rational, Rational)>,
    scale_relative: bool,
    /// Index of the next point.
    next: u64,
    /// `--tol certified`: the band verdict ([`Judge::certified`]).
    certified: Option<Box<CertTally>>,
}

/// Converts `f64` values exactly, refusing NaN and infinities.
fn exact_values(index: u64, given: &[f64]) -> Result<Vec<Rational>, OracleError> {
    given
        .iter()
        .enumerate()
        .map(|(entry, &v)| {
            Rational::from_f64(v).ok_or(OracleError::NotFinite {
                index,
                entry,
                value: v,
            })
        })
        .collect()
}

impl Judge {
    /// A judge with these options. A `tol` that is NaN or negative is treated as 0 (every
    /// inexact value fails); `+inf` passes every finite error.
    pub fn new(opts: Options) -> Judge {
        let tol = if opts.tol.is_nan() || opts.tol < 0.0 {
            Rational::zero()
        } else {
            // +inf: larger than any error that can occur in practice
            Rational::from_f64(opts.tol)
                .unwrap_or_else(|| Rational::from_f64(f64::MAX).unwrap_or_else(Rational::one))
        };
        Judge {
            ctx: Context {
                tol,
                relative: opts.relative,
                thresholds: thresholds(),
            },
            opts,
            values: Tally::default(),
            gradients: None,
            gradients_skipped: 0,
            scale: None,
            scale_relative: true,
            next: 0,
            certified: None,
        }
    }

    /// A judge for `check --tol certified` ([`certified`]): every value is judged against
    /// its band, the enclosure given to [`Judge::add_certified`] widened by `widen` (`K`,
    /// finite and at least 1, else [`certified::DEFAULT_WIDEN`]); the errors against the
    /// exact values and their histogram are reported as always (in the measure of
    /// `opts.relative`), `opts.tol` is not used.
    pub fn certified(opts: Options, widen: f64) -> Judge {
        let widen = if widen.is_finite() && widen >= 1.0 {
            widen
        } else {
            certified::DEFAULT_WIDEN
        };
        let mut j = Judge::new(Options {
            tol: f64::INFINITY,
            ..opts
        });
        j.certified = Some(Box::new(CertTally::new(widen)));
        j
    }

    /// The options.
    pub fn options(&self) -> &Options {
        &self.opts
    }

    /// The number of points added so far (the index of the next one).
    pub fn points(&self) -> u64 {
        self.next
    }

    /// Judges one point, in file order: the point `x`, the exact expected coordinates (input
    /// vertex order) and the caller's values (exact rationals, e.g. read from text).
    ///
    /// Errors: [`OracleError::Length`] when the lengths differ, [`OracleError::ZeroWeightSum`]
    /// in weights mode. A failed point is not counted.
    pub fn add(
        &mut self,
        x: &[Rational],
        expected: &[Rational],
        given: &[Rational],
    ) -> Result<(), OracleError> {
        self.add_sample(&Sample {
            x,
            expected,
            given,
            vertex_entries: None,
            weight_sum: None,
            location: None,
            lines: None,
        })
    }

    /// [`Judge::add`] with `f64` values, converted exactly; NaN or an infinity is
    /// [`OracleError::NotFinite`].
    pub fn add_f64(
        &mut self,
        x: &[Rational],
        expected: &[Rational],
        given: &[f64],
    ) -> Result<(), OracleError> {
        let g = exact_values(self.next, given)?;
        self.add(x, expected, &g)
    }

    /// Judges one point with everything known about it (lines, location, ray entries,
    /// polardual's weight sum); see [`Sample`].
    pub fn add_sample(&mut self, s: &Sample) -> Result<(), OracleError> {
        self.add_sample_banded(s, None)
    }

    /// [`Judge::add_sample`] for a judge made by [`Judge::certified`]: `bands` holds the
    /// enclosure `(lo, hi)` of each expected value (the same order and length), or is
    /// `None` when the enclosure is unbounded (see [`certified`]). The value is judged
    /// against the exact one as always (errors, histogram) and against its band (the
    /// verdict). On a judge without `certified` the bands are ignored.
    pub fn add_certified(
        &mut self,
        s: &Sample,
        bands: Option<&[(f64, f64)]>,
    ) -> Result<(), OracleError> {
        self.add_sample_banded(s, Some(bands))
    }

    fn add_sample_banded(
        &mut self,
        s: &Sample,
        bands: Option<Option<&[(f64, f64)]>>,
    ) -> Result<(), OracleError> {
        let index = self.next;
        if s.given.len() != s.expected.len() {
            return Err(OracleError::Length {
                index,
                expected: s.expected.len(),
                got: s.given.len(),
                what: if s.vertex_entries.is_some_and(|n| n < s.expected.len()) {
                    "vertex and ray"
                } else {
                    "coordinate"
                },
            });
        }
        let normalized;
        let given = if self.opts.weights {
            let n = s.vertex_entries.unwrap_or(s.given.len()).min(s.given.len());
            let mut sum = Rational::zero();
            for g in &s.given[..n] {
                sum.add_assign(g);
            }
            if sum.is_zero() {
                return Err(OracleError::ZeroWeightSum { index });
            }
            let scale = match s.weight_sum {
                Some(w) if !w.is_zero() => Some(sum.div(w)),
                // polardual's weights are not on the scale of the others (boundary)
                Some(_) => None,
                None => {
                    self.scale_relative = false;
                    Some(sum.clone())
                }
            };
            if let Some(scale) = scale {
                self.scale = Some(match self.scale.take() {
                    None => (scale.clone(), scale),
                    Some((lo, hi)) => (
                        if scale < lo { scale.clone() } else { lo },
                        if scale > hi { scale } else { hi },
                    ),
                });
            }
            normalized = s.given.iter().map(|g| g.div(&sum)).collect::<Vec<_>>();
            &normalized[..]
        } else {
            s.given
        };
        self.values.judge(&self.ctx, index, s, given);
        if let (Some(c), Some(bands)) = (self.certified.as_mut(), bands) {
            c.judge(index, s, given, bands);
        }
        self.next += 1;
        Ok(())
    }

    /// Judges the gradients of the point added last: `expected[i]` is the exact `∇b_i`
    /// (length `d`), `given` the other side's, flattened (`n · d` entries, vertex by vertex).
    /// Call it after the point's [`Judge::add`]; the point index in the gradient section is
    /// that point's.
    pub fn add_gradients(
        &mut self,
        x: &[Rational],
        expected: &[Vec<Rational>],
        given: &[Rational],
    ) -> Result<(), OracleError> {
        self.add_gradients_at(x, expected, given, None, None)
    }

    /// [`Judge::add_gradients`] with `f64` values (converted exactly; NaN or an infinity
    /// is an error).
    pub fn add_gradients_f64(
        &mut self,
        x: &[Rational],
        expected: &[Vec<Rational>],
        given: &[f64],
    ) -> Result<(), OracleError> {
        let index = self.next.saturating_sub(1);
        let g = exact_values(index, given)?;
        self.add_gradients(x, expected, &g)
    }

    /// [`Judge::add_gradients`] with the lines and location for the report.
    pub fn add_gradients_at(
        &mut self,
        x: &[Rational],
        expected: &[Vec<Rational>],
        given: &[Rational],
        location: Option<Location>,
        lines: Option<(usize, usize)>,
    ) -> Result<(), OracleError> {
        let index = self.next.saturating_sub(1);
        let flat: Vec<Rational> = expected.iter().flatten().cloned().collect();
        if flat.len() != given.len() {
            return Err(OracleError::Length {
                index,
                expected: flat.len(),
                got: given.len(),
                what: "gradient entry",
            });
        }
        let s = Sample {
            x,
            expected: &flat,
            given,
            vertex_entries: None,
            weight_sum: None,
            location,
            lines,
        };
        self.gradients
            .get_or_insert_with(Tally::default)
            .judge(&self.ctx, index, &s, given);
        Ok(())
    }

    /// Records that the last point's gradients were not judged (polardual has no gradient
    /// there: boundary points and vertices).
    pub fn skip_gradients(&mut self) {
        self.gradients.get_or_insert_with(Tally::default);
        self.gradients_skipped += 1;
    }

    /// An empty judge with the same options whose first point gets the index `first`: the
    /// piece of a batch that starts at point `first`, judged apart (on another thread, say)
    /// and appended with [`Judge::merge`]. Cheaper than [`Judge::new`] (nothing is
    /// recomputed).
    ///
    /// ```
    /// use polardual::oracle::{Judge, Options};
    /// use polardual::{Rational, Scalar};
    /// let q = |p, d| Rational::from_ratio(p, d);
    /// let (x, e) = ([q(3, 4)], [q(1, 4), q(3, 4)]);
    /// // the segment [0, 1] at x = 3/4: coordinates 1/4, 3/4 (linear interpolation)
    /// let mut whole = Judge::new(Options::default());
    /// whole.add_f64(&x, &e, &[0.25, 0.75]).unwrap();
    /// whole.add_f64(&x, &e, &[0.25 + 1e-9, 0.75]).unwrap();
    /// // the same two points judged as two pieces
    /// let mut first = Judge::new(Options::default());
    /// first.add_f64(&x, &e, &[0.25, 0.75]).unwrap();
    /// let mut second = first.fresh_at(1);
    /// second.add_f64(&x, &e, &[0.25 + 1e-9, 0.75]).unwrap();
    /// first.merge(second);
    /// assert_eq!(first.report(), whole.report());
    /// assert_eq!(first.report().worst_point.map(|w| w.index), Some(1));
    /// ```
    pub fn fresh_at(&self, first: u64) -> Judge {
        Judge {
            opts: self.opts.clone(),
            ctx: self.ctx.clone(),
            values: Tally::default(),
            gradients: None,
            gradients_skipped: 0,
            scale: None,
            scale_relative: true,
            next: first,
            certified: self.certified.as_ref().map(|c| Box::new(c.fresh())),
        }
    }

    /// Appends `later`, a judge of the points that come right after this one's (made by
    /// [`Judge::fresh_at`]`(self.points())`, or a continuation of such a piece): afterwards
    /// this judge reports exactly what it would have reported had every point of `later`
    /// been added to it, in order. Merging pieces in their order is how a batch is judged
    /// in parallel with the same report, worst point and first index beyond the
    /// tolerance as one sequential judge.
    pub fn merge(&mut self, later: Judge) {
        debug_assert!(
            later.values.points == 0 || later.next - later.values.points == self.next,
            "Judge::merge: the pieces must be consecutive"
        );
        self.values.absorb(later.values);
        if let Some(g) = later.gradients {
            self.gradients.get_or_insert_with(Tally::default).absorb(g);
        }
        self.gradients_skipped += later.gradients_skipped;
        if let Some((lo, hi)) = later.scale {
            self.scale = Some(match self.scale.take() {
                None => (lo, hi),
                Some((a, b)) => (if lo < a { lo } else { a }, if hi > b { hi } else { b }),
            });
        }
        self.scale_relative &= later.scale_relative;
        self.next = self.next.max(later.next);
        if let (Some(mine), Some(theirs)) = (self.certified.as_mut(), later.certified) {
            mine.absorb(*theirs);
        }
    }

    /// The report so far.
    pub fn report(&self) -> Report {
        let f = |m: &Option<Rational>| m.as_ref().map_or(0.0, Scalar::to_f64);
        let cert = self.certified.as_ref().map(|c| c.report());
        let (beyond, first_beyond, worst) = match (&self.certified, &cert) {
            (Some(c), Some(r)) => {
                let (n, first) = c.outside();
                let worst = r
                    .worst_outside
                    .clone()
                    .or_else(|| self.values.worst.clone());
                (n, first, worst)
            }
            _ => (
                self.values.beyond,
                self.values.first_beyond,
                self.values.worst.clone(),
            ),
        };
        Report {
            points: self.values.points,
            max_abs_error: f(&self.values.max_abs),
            max_rel_error: f(&self.values.max_rel),
            worst_point: worst,
            beyond_tolerance: beyond,
            first_beyond,
            histogram: self.values.histogram.clone(),
            options: self.opts.clone(),
            scale: self.scale.as_ref().map(|(lo, hi)| Scale {
                min: lo.to_f64(),
                max: hi.to_f64(),
                relative_to_polardual: self.scale_relative,
            }),
            gradients: self.gradients.as_ref().map(|t| GradientReport {
                points: t.points,
                skipped: self.gradients_skipped,
                max_abs_error: f(&t.max_abs),
                max_rel_error: f(&t.max_rel),
                worst_point: t.worst.clone(),
                beyond_tolerance: t.beyond,
                histogram: t.histogram.clone(),
            }),
            certified: cert,
        }
    }
}

fn exact_strings(v: &[Rational]) -> Value {
    Value::Array(
        v.iter()
            .map(|q| Value::String(q.to_exact_string()))
            .collect(),
    )
}

fn f64_numbers(v: &[Rational]) -> Value {
    Value::Array(v.iter().map(|q| num(q.to_f64())).collect())
}

/// A JSON number, or `null` for a non-finite value.
fn num(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

fn text_f64(v: &[Rational]) -> String {
    v.iter()
        .map(|q| format!("{:e}", q.to_f64()))
        .collect::<Vec<_>>()
        .join(" ")
}

impl Worst {
    /// The record of point `index` (the sample `s`, with `given` its values as compared),
    /// whose worst entry `entry` has the judged error `error` and whose largest absolute
    /// and relative errors are `abs_error` and `rel_error` (exact; kept as the nearest
    /// `f64`). Both the tolerance verdict and the certified band verdict build theirs here.
    pub(crate) fn new(
        index: u64,
        s: &Sample,
        given: &[Rational],
        entry: usize,
        error: &Rational,
        abs_error: &Rational,
        rel_error: &Rational,
    ) -> Worst {
        Worst {
            index,
            lines: s.lines,
            location: s.location,
            x: s.x.to_vec(),
            expected: s.expected.to_vec(),
            given: given.to_vec(),
            entry,
            error: error.to_f64(),
            abs_error: abs_error.to_f64(),
            rel_error: rel_error.to_f64(),
        }
    }

    fn to_json(&self) -> Value {
        let mut o = json!({
            "index": self.index,
            "x": exact_strings(&self.x),
            "expected": exact_strings(&self.expected),
            "expected_f64": f64_numbers(&self.expected),
            "given": f64_numbers(&self.given),
            "entry": self.entry,
            "error": num(self.error),
            "abs_error": num(self.abs_error),
            "rel_error": num(self.rel_error),
        });
        if let Some((pl, vl)) = self.lines {
            o["points_line"] = json!(pl);
            o["values_line"] = json!(vl);
        }
        if let Some(l) = self.location {
            o["location"] = json!(l.name());
        }
        o
    }

    fn write_text(&self, w: &mut impl std::io::Write, indent: &str) -> std::io::Result<()> {
        let lines = self.lines.map_or_else(String::new, |(pl, vl)| {
            format!(" (points line {pl}, values line {vl})")
        });
        let loc = self
            .location
            .map_or_else(String::new, |l| format!(", {}", l.name()));
        writeln!(
            w,
            "{indent}worst point: {}{lines}{loc}, entry {}, error {:e} (absolute {:e}, relative {:e})",
            self.index, self.entry, self.error, self.abs_error, self.rel_error
        )?;
        let x: Vec<String> = self.x.iter().map(Scalar::to_exact_string).collect();
        let e: Vec<String> = self.expected.iter().map(Scalar::to_exact_string).collect();
        writeln!(w, "{indent}  x        = {}", x.join(" "))?;
        writeln!(w, "{indent}  expected = {}", e.join(" "))?;
        writeln!(w, "{indent}           ~ {}", text_f64(&self.expected))?;
        writeln!(w, "{indent}  given    ~ {}", text_f64(&self.given))
    }
}

fn write_histogram(
    h: &Histogram,
    w: &mut impl std::io::Write,
    indent: &str,
) -> std::io::Result<()> {
    for (label, _, _, count) in h.bins() {
        if count > 0 {
            writeln!(w, "{indent}  {label:<18} {count}")?;
        }
    }
    Ok(())
}

impl Report {
    /// `true` when no point (and no gradient) is beyond the tolerance.
    pub fn passed(&self) -> bool {
        self.beyond_tolerance == 0
            && self
                .gradients
                .as_ref()
                .is_none_or(|g| g.beyond_tolerance == 0)
    }

    /// The JSON form (DESIGN.md: `points`, `max_abs_error`, `max_rel_error`, `worst_point`
    /// — the 0-based index, or `null` —, `beyond_tolerance`, `histogram`; then `passed`,
    /// `tol`, `relative`, `weights`, `first_beyond`, `worst` with the details, `scale` in
    /// weights mode and `gradients` when judged). Errors are JSON numbers (nearest `f64`).
    pub fn to_json(&self) -> Value {
        let mut o = json!({
            "points": self.points,
            "max_abs_error": num(self.max_abs_error),
            "max_rel_error": num(self.max_rel_error),
            "worst_point": self.worst_point.as_ref().map(|w| w.index),
            "beyond_tolerance": self.beyond_tolerance,
            "histogram": self.histogram.to_json(),
            "passed": self.passed(),
            "tol": num(self.options.tol),
            "relative": self.options.relative,
            "weights": self.options.weights,
            "first_beyond": self.first_beyond,
            "worst": self.worst_point.as_ref().map(Worst::to_json),
        });
        if let Some(s) = &self.scale {
            o["scale"] = json!({
                "min": num(s.min),
                "max": num(s.max),
                "of": if s.relative_to_polardual { "sum of given weights / sum of polardual's weights" } else { "sum of given weights" },
            });
        }
        if let Some(c) = &self.certified {
            o["tol"] = json!("certified");
            o["certified"] = c.to_json();
        }
        if let Some(g) = &self.gradients {
            o["gradients"] = json!({
                "points": g.points,
                "skipped": g.skipped,
                "max_abs_error": num(g.max_abs_error),
                "max_rel_error": num(g.max_rel_error),
                "worst_point": g.worst_point.as_ref().map(|w| w.index),
                "beyond_tolerance": g.beyond_tolerance,
                "histogram": g.histogram.to_json(),
                "worst": g.worst_point.as_ref().map(Worst::to_json),
            });
        }
        o
    }

    /// The text form, a few lines for a person.
    pub fn write_text(&self, w: &mut impl std::io::Write) -> std::io::Result<()> {
        let measure = if self.options.relative {
            "relative"
        } else {
            "absolute"
        };
        let what = if self.options.weights {
            "weights, normalized before comparing"
        } else {
            "coordinates"
        };
        match &self.certified {
            Some(c) => writeln!(
                w,
                "polardual check: {} points ({what}), tolerance certified: the enclosure of a float evaluation widened by {} (errors below are {measure} errors against the exact values)",
                self.points, c.widen
            )?,
            None => writeln!(
                w,
                "polardual check: {} points ({what}), tolerance {:e} on the {measure} error",
                self.points, self.options.tol
            )?,
        }
        writeln!(w, "max absolute error: {:e}", self.max_abs_error)?;
        writeln!(w, "max relative error: {:e}", self.max_rel_error)?;
        writeln!(
            w,
            "beyond tolerance:   {}{}",
            self.beyond_tolerance,
            self.first_beyond
                .map_or_else(String::new, |i| format!(" (first: point {i})"))
        )?;
        if let Some(c) = &self.certified {
            c.write_text(w)?;
        }
        if let Some(s) = &self.scale {
            let of = if s.relative_to_polardual {
                "sum of given weights / sum of polardual's weights"
            } else {
                "sum of given weights"
            };
            writeln!(w, "weight scale ({of}): min {:e}, max {:e}", s.min, s.max)?;
        }
        if let Some(worst) = &self.worst_point {
            worst.write_text(w, "")?;
        }
        writeln!(w, "histogram of point errors ({measure}):")?;
        write_histogram(&self.histogram, w, "")?;
        if let Some(g) = &self.gradients {
            writeln!(
                w,
                "gradients: {} points judged, {} skipped (no exact gradient on the boundary)",
                g.points, g.skipped
            )?;
            writeln!(w, "  max absolute error: {:e}", g.max_abs_error)?;
            writeln!(w, "  max relative error: {:e}", g.max_rel_error)?;
            writeln!(w, "  beyond tolerance:   {}", g.beyond_tolerance)?;
            if let Some(worst) = &g.worst_point {
                worst.write_text(w, "  ")?;
            }
            writeln!(w, "  histogram ({measure}):")?;
            write_histogram(&g.histogram, w, "  ")?;
        }
        writeln!(
            w,
            "verdict: {}",
            if self.passed() { "PASS" } else { "FAIL" }
        )
    }

    /// The text form as a `String`.
    pub fn to_text(&self) -> String {
        let mut v = Vec::new();
        // writing to a Vec cannot fail
        let _ = self.write_text(&mut v);
        String::from_utf8_lossy(&v).into_owned()
    }
}

/// Judges a caller's `f64` implementation `f` of the Wachspress coordinates of `p` at
/// `points` (exact), in the order of `p`'s vertices ([`Polytope::vertices`]).
///
/// `f` receives each point rounded to the nearest `f64`; it is judged against the exact
/// coordinates **at that rounded point** (the exact dyadic rational of the `f64`s), so the
/// comparison is fair whatever the points. Points on the boundary and at vertices are
/// judged against the exact limit values (0 off the smallest face, the face's own
/// coordinates on it). Points outside are judged against the exterior extension with
/// [`Options::extend`], and are an [`OracleError::Coordinates`] error without it. With
/// [`Options::weights`], `f` returns unnormalized weights.
///
/// Errors: a point of the wrong dimension, outside without `extend` (also when rounding to
/// `f64` moved it outside), on a pole or facet hyperplane of the extension; `f` returning
/// the wrong number of values, NaN or an infinity.
///
/// ```
/// use polardual::oracle::{compare, Options};
/// use polardual::{Polytope, Rational, Scalar};
/// let q = |p, d| Rational::from_ratio(p, d);
/// // the triangle (0,0), (1,0), (0,1): the coordinates are 1 − x − y, x, y
/// let p = Polytope::from_vertices(&[vec![q(0, 1), q(0, 1)], vec![q(1, 1), q(0, 1)], vec![q(0, 1), q(1, 1)]]).unwrap();
/// let pts = vec![vec![q(1, 4), q(1, 2)], vec![q(1, 2), q(0, 1)], vec![q(0, 1), q(0, 1)]];
/// let good = compare(&p, &pts, |x| vec![1.0 - x[0] - x[1], x[0], x[1]], &Options::default()).unwrap();
/// assert!(good.passed());
/// let bad = compare(&p, &pts, |x| vec![1.0 - x[0] - x[1], x[0] + 1e-6, x[1]], &Options::default()).unwrap();
/// assert_eq!(bad.beyond_tolerance, 3);
/// ```
pub fn compare<F: Fn(&[f64]) -> Vec<f64>>(
    p: &Polytope<Rational>,
    points: &[Vec<Rational>],
    f: F,
    opts: &Options,
) -> Result<Report, OracleError> {
    let eval = p.wachspress();
    let mut judge = Judge::new(opts.clone());
    for (i, x) in points.iter().enumerate() {
        compare_one(&mut judge, &eval, p.dim(), i as u64, x, &f)?;
    }
    Ok(judge.report())
}

/// [`compare`] on all threads of the current `rayon` pool: the points are judged in
/// consecutive pieces merged in order ([`Judge::merge`]), so the report is identical to
/// [`compare`]'s, and so is the error (that of the first failing point, in order).
///
/// ```
/// use polardual::oracle::{compare, compare_parallel, Options};
/// use polardual::{Polytope, Rational, Scalar};
/// let q = |p, d| Rational::from_ratio(p, d);
/// // the triangle (0,0), (1,0), (0,1): the coordinates are 1 − x − y, x, y
/// let p = Polytope::from_vertices(&[vec![q(0, 1), q(0, 1)], vec![q(1, 1), q(0, 1)], vec![q(0, 1), q(1, 1)]]).unwrap();
/// let pts: Vec<Vec<Rational>> = (0..1000).map(|k| vec![q(k % 7, 8), q(k % 3, 8)]).collect();
/// let f = |x: &[f64]| vec![1.0 - x[0] - x[1], x[0] + x[0] * 1e-12, x[1]];
/// let par = compare_parallel(&p, &pts, f, &Options::default()).unwrap();
/// assert_eq!(par, compare(&p, &pts, f, &Options::default()).unwrap());
/// ```
pub fn compare_parallel<F: Fn(&[f64]) -> Vec<f64> + Sync>(
    p: &Polytope<Rational>,
    points: &[Vec<Rational>],
    f: F,
    opts: &Options,
) -> Result<Report, OracleError> {
    use rayon::prelude::*;
    /// Points per piece: large enough that a piece's bookkeeping is negligible.
    const PIECE: usize = 256;
    let eval = p.wachspress();
    let mut judge = Judge::new(opts.clone());
    let template = &judge;
    let pieces: Vec<Result<Judge, OracleError>> = points
        .par_chunks(PIECE)
        .enumerate()
        .map(|(c, chunk)| {
            let first = (c * PIECE) as u64;
            let mut piece = template.fresh_at(first);
            for (k, x) in chunk.iter().enumerate() {
                compare_one(&mut piece, &eval, p.dim(), first + k as u64, x, &f)?;
            }
            Ok(piece)
        })
        .collect();
    for piece in pieces {
        judge.merge(piece?);
    }
    Ok(judge.report())
}

/// One point of [`compare`], at index `index`.
fn compare_one<F: Fn(&[f64]) -> Vec<f64>>(
    judge: &mut Judge,
    eval: &crate::wachspress::Wachspress<Rational>,
    d: usize,
    index: u64,
    x: &[Rational],
    f: &F,
) -> Result<(), OracleError> {
    let wopts = crate::wachspress::Options {
        gradient: false,
        extend: judge.opts.extend,
    };
    if x.len() != d {
        return Err(OracleError::Dimension {
            index,
            expected: d,
            got: x.len(),
        });
    }
    let xf: Vec<f64> = x.iter().map(Scalar::to_f64).collect();
    // the exact value of the point the function sees
    let xr = exact_values(index, &xf).map_err(|_| OracleError::Coordinates {
        index,
        error: CoordError::NotRepresentableInF64("point"),
    })?;
    let c = eval
        .coordinates(&xr, &wopts)
        .map_err(|error| OracleError::Coordinates { index, error })?;
    let given = exact_values(index, &f(&xf))?;
    // on the boundary polardual's weights are the face's own: no scale there
    let sum = if matches!(c.location, Location::Interior | Location::Exterior) {
        c.weights.iter().fold(Rational::zero(), |acc, w| acc.add(w))
    } else {
        Rational::zero()
    };
    judge.add_sample(&Sample {
        x: &xr,
        expected: &c.coordinates,
        given: &given,
        vertex_entries: None,
        weight_sum: Some(&sum),
        location: Some(c.location),
        lines: None,
    })
}
