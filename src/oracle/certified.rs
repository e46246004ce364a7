//! `check --tol certified`: the accepted band of a coordinate is the interval enclosure of a
//! plain floating-point evaluation of Warren's closed form at the point, widened by a stated
//! factor (`proofs/interval-inclusion.md`).
//!
//! **The evaluation enclosed** ([`ClosedForm`]). The point `x` (exact, as read) is enclosed
//! coordinate by coordinate in the tightest `f64` interval; the slacks
//! `ℓ_f = b_f − Σ_k a_fk x_k` are evaluated in that interval arithmetic (the subtraction in
//! the order of the coordinates), then, per vertex `i`, each simplex term
//! `c_S / Π_{f∈S} ℓ_f` (the product from 1, in the order of the facets of `S`) is added to
//! the weight `w_i` (from 0, in the order of the terms), the weights are summed
//! (`W = Σ w_i`, from 0, in vertex order) and `b_i = w_i / W`. The facet rows `(a_f, b_f)`
//! and the coefficients `c_S` are polardual's (primitive integer rows, exact `|det| / (d−1)!`),
//! each enclosed once. This is the operation sequence of a straightforward `f64`
//! implementation of the closed form that computes its slacks in `f64` from the point
//! rounded to `f64`, and the one [`ClosedForm`] runs with `T = f64`.
//!
//! **What the enclosure contains.** Every interval operation returns an interval containing
//! the exact result of the operation on any members of its operands, and the `f64` result
//! of rounding to nearest. By induction over the sequence above, the enclosure of `b_i`
//! contains the exact `b_i(x)` and the `f64` result of the same sequence (with `x` rounded to
//! nearest) — the proof is `proofs/interval-inclusion.md`, the tests are named there.
//!
//! **The widening.** Another correct implementation of the same closed form uses another
//! operation order (another association of the products and sums, normals scaled
//! differently, determinants of normals in `f64`, the slacks as `n_f·(v − x)` …): its
//! rounding errors are of the same order as the enclosure's radius, but its result need not
//! lie inside the enclosure. The band of a coordinate with enclosure `[lo, hi]` (midpoint
//! `m`, radius `r`) is `[m − K r, m + K r]`, `K` = `--widen` (default [`DEFAULT_WIDEN`]).
//! The report says how many points passed only by the widening (a value outside `[lo, hi]`
//! but inside the band), and how wide the bands were.
//!
//! **Degenerate and unbounded bands.** At a vertex the coordinates are `δ_ij`, exactly,
//! and the band is that single value: a correct float implementation recognizes a vertex by
//! an exact comparison of the point with the vertex (both are exact in `f64` when the input
//! is) and prints 1 and 0; any other value is outside. On the boundary (a point of a proper
//! face, off its vertices) the band is that of the same evaluation of the smallest face as a
//! polytope of its own (in the chart polardual uses, [`crate::linalg::independent_columns`]
//! of the face's directions), and the coordinates of the vertices off the face are exactly
//! 0. Where a slack's enclosure or the enclosure of `W` contains 0, the evaluation would
//! divide by an interval containing 0: the band is unbounded (every finite value passes) and
//! the report counts these points apart — a float implementation cannot even tell on which
//! side of a facet such a point lies.

use crate::linalg::independent_columns;
use crate::polytope::{Generator, Polytope};
use crate::scalar::Scalar;
use crate::wachspress::{Location, Wachspress};
use crate::Rational;

use super::{entry_error, Sample, Worst};

/// The default widening factor `K` of `check --tol certified` (`--widen K`): the band of a
/// coordinate is its enclosure's midpoint ± `K` times its radius.
///
/// Why 4: the enclosure's radius is, to first order, the sum over the operations of the
/// sequence of the rounding of each (one outward rounding per bound and operation,
/// propagated); a round-to-nearest implementation of the same closed form in another order
/// has a first-order error bound of the same sum over its own operations, each at most half
/// as large per operation and with about as many operations (a different association of a
/// product or a sum of `n` terms does not change the number of operations; scaled normals
/// or determinants evaluated in `f64` add a few). `K = 4` covers such an implementation
/// with the operation count doubled, and still leaves the band within about
/// `4 · 10^-14` relative on well-conditioned points: a `1e-9` error is five decades beyond
/// it. `tests/certified.rs` measures how many points two independent implementations pass
/// only by the widening.
pub const DEFAULT_WIDEN: f64 = 4.0;

/// A scalar that encloses: intervals (the enclosure is the interval itself) and `f64` (a
/// single point, the round-to-nearest evaluation).
pub trait Enclosure: Scalar {
    /// The scalar standing for an exact rational: for intervals, the tightest enclosing
    /// interval; for `f64`, the nearest double.
    fn enclose(q: &Rational) -> Self;
    /// The bounds `(lo, hi)`, `lo ≤ hi` (for `f64`: the value twice).
    fn bounds(&self) -> (f64, f64);
    /// `true` when 0 is certainly not in the value (for `f64`: when it is not 0).
    fn excludes_zero(&self) -> bool {
        let (lo, hi) = self.bounds();
        lo > 0.0 || hi < 0.0
    }
}

impl Enclosure for f64 {
    fn enclose(q: &Rational) -> f64 {
        q.to_f64()
    }
    fn bounds(&self) -> (f64, f64) {
        (*self, *self)
    }
}

impl Enclosure for crate::Interval {
    fn enclose(q: &Rational) -> crate::Interval {
        crate::Interval::enclose(q)
    }
    fn bounds(&self) -> (f64, f64) {
        (self.lo(), self.hi())
    }
}

/// Why a polytope cannot be judged with `--tol certified`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CertifiedError {
    /// The polytope has rays (the closed form of the ray coefficients is not enclosed).
    #[error("--tol certified: unbounded polytopes (with rays) are not supported; use --tol T")]
    Rays,
}

/// Warren's closed form of a bounded polytope in a scalar type `T`, evaluated from the point
/// (slacks included) by the sequence of the module documentation.
#[derive(Clone, Debug)]
pub struct ClosedForm<T> {
    a: Vec<Vec<T>>,
    b: Vec<T>,
    /// Per vertex, its simplices: facets and coefficient.
    terms: Vec<Vec<(Vec<usize>, T)>>,
}

/// The values of [`ClosedForm::evaluate`] at a point.
#[derive(Clone, Debug)]
pub struct Evaluated<T> {
    /// The slacks `ℓ_f`, in facet order.
    pub slacks: Vec<T>,
    /// The weights `w_i`, in vertex order (of the polytope, not of the input file).
    pub weights: Vec<T>,
    /// The coordinates `b_i = w_i / W`.
    pub coordinates: Vec<T>,
}

impl<T: Enclosure> ClosedForm<T> {
    /// The closed form of `eval`'s polytope, every number enclosed once.
    ///
    /// Errors: [`CertifiedError::Rays`] for an unbounded polytope.
    pub fn new(eval: &Wachspress<Rational>) -> Result<Self, CertifiedError> {
        let p = eval.polytope();
        if !p.rays().is_empty() {
            return Err(CertifiedError::Rays);
        }
        let a = p
            .facets()
            .iter()
            .map(|f| f.a.iter().map(T::enclose).collect())
            .collect();
        let b = p.facets().iter().map(|f| T::enclose(&f.b)).collect();
        let terms = (0..p.vertices().len())
            .map(|i| {
                eval.vertex_terms(i)
                    .iter()
                    .map(|t| (t.facets.clone(), T::enclose(&t.coef)))
                    .collect()
            })
            .collect();
        Ok(ClosedForm { a, b, terms })
    }

    /// The sequence of the module documentation at the point `x` (each coordinate
    /// enclosed by [`Enclosure::enclose`]); `None` when a slack or the weight sum may be 0
    /// (the division would not be defined).
    pub fn evaluate(&self, x: &[Rational]) -> Option<Evaluated<T>> {
        let x: Vec<T> = x.iter().map(T::enclose).collect();
        let slacks: Vec<T> = self
            .a
            .iter()
            .zip(&self.b)
            .map(|(a, b)| {
                let mut s = b.clone();
                for (ak, xk) in a.iter().zip(&x) {
                    s.sub_assign(&ak.mul(xk));
                }
                s
            })
            .collect();
        if !slacks.iter().all(Enclosure::excludes_zero) {
            return None;
        }
        let weights: Vec<T> = self
            .terms
            .iter()
            .map(|ts| {
                let mut w = T::zero();
                for (facets, coef) in ts {
                    let mut den = T::one();
                    for &f in facets {
                        den.mul_assign(&slacks[f]);
                    }
                    w.add_assign(&coef.div(&den));
                }
                w
            })
            .collect();
        let total = weights.iter().fold(T::zero(), |s, w| s.add(w));
        if !total.excludes_zero() {
            return None;
        }
        let coordinates = weights.iter().map(|w| w.div(&total)).collect();
        Some(Evaluated {
            slacks,
            weights,
            coordinates,
        })
    }
}

/// The enclosure of every coordinate of a point, in polytope vertex order: `Some(bounds)`,
/// or `None` when unbounded (see the module documentation).
pub type Enclosures = Option<Vec<(f64, f64)>>;

/// The enclosures of the coordinates of `eval`'s polytope at `x`, located at `location`
/// (decided exactly by the caller), in the polytope's vertex order; `face` is the smallest
/// face (vertex indices) for a boundary point.
///
/// At a vertex: `δ_ij` as degenerate intervals. On the boundary: the smallest face as a
/// polytope of its own (its hull is built here, once per call: boundary points cost an
/// exact hull each), 0 off it.
pub fn enclosures<T: Enclosure>(
    form: &ClosedForm<T>,
    eval: &Wachspress<Rational>,
    x: &[Rational],
    location: Location,
    face: &[usize],
) -> Enclosures {
    let p = eval.polytope();
    let n = p.vertices().len();
    match location {
        Location::Interior | Location::Exterior => form
            .evaluate(x)
            .map(|e| e.coordinates.iter().map(Enclosure::bounds).collect()),
        Location::Vertex => Some(
            (0..n)
                .map(|i| {
                    if face.contains(&i) {
                        (1.0, 1.0)
                    } else {
                        (0.0, 0.0)
                    }
                })
                .collect(),
        ),
        Location::Boundary => {
            let inner = face_enclosures::<T>(p, x, face)?;
            let mut out = vec![(0.0, 0.0); n];
            for (pos, &i) in face.iter().enumerate() {
                out[i] = inner[pos];
            }
            Some(out)
        }
    }
}

/// The enclosures of the face `face` of `p` (vertex indices) at its point `x`, in the
/// face's own chart, face vertex order.
fn face_enclosures<T: Enclosure>(
    p: &Polytope<Rational>,
    x: &[Rational],
    face: &[usize],
) -> Option<Vec<(f64, f64)>> {
    let verts = p.vertices();
    let base = &verts[face[0]];
    let dirs: Vec<Vec<Rational>> = face[1..]
        .iter()
        .map(|&i| verts[i].iter().zip(base).map(|(a, b)| a.sub(b)).collect())
        .collect();
    let cols = independent_columns(&dirs);
    let proj = |v: &[Rational]| cols.iter().map(|&c| v[c].clone()).collect::<Vec<_>>();
    let rows: Vec<Generator<Rational>> = face
        .iter()
        .map(|&i| Generator::Point(proj(&verts[i])))
        .collect();
    let g = Polytope::from_generators(&rows).ok()?;
    let geval = g.wachspress();
    let gform = ClosedForm::<T>::new(&geval).ok()?;
    let xg = proj(x);
    let e = gform.evaluate(&xg)?;
    // the face's hull may list its vertices in another order
    let bounds: Vec<(f64, f64)> = e.coordinates.iter().map(Enclosure::bounds).collect();
    face.iter()
        .map(|&i| {
            let v = proj(&verts[i]);
            g.vertices().iter().position(|u| *u == v).map(|k| bounds[k])
        })
        .collect()
}

/// The band verdict of a [`super::Judge`] made by [`super::Judge::certified`].
#[derive(Clone, Debug)]
pub(crate) struct CertTally {
    widen: f64,
    k: Rational,
    points: u64,
    inside: u64,
    widened: u64,
    outside: u64,
    unbounded: u64,
    degenerate: u64,
    first_outside: Option<u64>,
    worst: Option<(Rational, Worst)>,
    abs_widths: Vec<f64>,
    rel_widths: Vec<f64>,
}

/// The widths of the accepted bands over the points: per point the widest band of its
/// entries (absolute: `hi − lo` of the band; relative: that divided by `|midpoint|`, over the
/// entries whose midpoint is not 0), then the maximum and the median over the points with a
/// bounded band.
#[derive(Clone, Debug, PartialEq)]
pub struct BandWidths {
    /// Largest absolute width.
    pub max_abs: f64,
    /// Median (the lower one for an even count) absolute width.
    pub median_abs: f64,
    /// Largest relative width.
    pub max_rel: f64,
    /// Median relative width.
    pub median_rel: f64,
}

/// The certified section of a [`super::Report`].
#[derive(Clone, Debug, PartialEq)]
pub struct CertifiedReport {
    /// The widening factor `K`.
    pub widen: f64,
    /// Points whose every value lies in its enclosure.
    pub in_enclosure: u64,
    /// Points that passed only by the widening: every value in its band, some outside its
    /// enclosure.
    pub only_by_widening: u64,
    /// Points with a value outside its band (the verdict).
    pub outside: u64,
    /// Points whose enclosure is unbounded (a slack or the weight sum may be 0): they pass.
    pub unbounded: u64,
    /// Points whose every band is a single value (vertices, exact values).
    pub degenerate: u64,
    /// The widths of the bands (`None` without a bounded band).
    pub widths: Option<BandWidths>,
    /// The worst point outside its band: largest distance to the band (the `error` of the
    /// [`Worst`] is that distance).
    pub worst_outside: Option<Worst>,
}

fn median(v: &[f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    let mut w = v.to_vec();
    let mid = (w.len() - 1) / 2;
    let (_, m, _) = w.select_nth_unstable_by(mid, f64::total_cmp);
    *m
}

fn max_of(v: &[f64]) -> f64 {
    v.iter().copied().fold(0.0, f64::max)
}

impl CertTally {
    /// A tally with widening factor `widen` (finite, ≥ 1).
    pub(crate) fn new(widen: f64) -> Self {
        CertTally {
            widen,
            k: Rational::from_f64(widen).unwrap_or_else(Rational::one),
            points: 0,
            inside: 0,
            widened: 0,
            outside: 0,
            unbounded: 0,
            degenerate: 0,
            first_outside: None,
            worst: None,
            abs_widths: Vec::new(),
            rel_widths: Vec::new(),
        }
    }

    /// An empty tally with the same factor.
    pub(crate) fn fresh(&self) -> Self {
        CertTally::new(self.widen)
    }

    /// Judges one point's (normalized) values against their bands.
    pub(crate) fn judge(
        &mut self,
        index: u64,
        s: &Sample,
        given: &[Rational],
        bands: Option<&[(f64, f64)]>,
    ) {
        self.points += 1;
        let Some(bands) = bands else {
            self.unbounded += 1;
            return;
        };
        let two = Rational::from_i64(2);
        let mut in_enclosure = true;
        let mut worst: Option<(Rational, usize)> = None;
        let mut wmax_abs = Rational::zero();
        let mut wmax_rel: Option<Rational> = None;
        for (k, (&(lo, hi), g)) in bands.iter().zip(given).enumerate() {
            let (Some(l), Some(h)) = (Rational::from_f64(lo), Rational::from_f64(hi)) else {
                // an infinite bound: the band is unbounded on that side
                continue;
            };
            let m = l.add(&h).div(&two);
            let r = h.sub(&l).div(&two);
            let kr = self.k.mul(&r);
            let (bl, bh) = (m.sub(&kr), m.add(&kr));
            if *g < l || *g > h {
                in_enclosure = false;
            }
            let excess = if *g < bl {
                Some(bl.sub(g))
            } else if *g > bh {
                Some(g.sub(&bh))
            } else {
                None
            };
            if let Some(e) = excess {
                if worst.as_ref().is_none_or(|(w, _)| e > *w) {
                    worst = Some((e, k));
                }
            }
            let width = bh.sub(&bl);
            if !m.is_zero() {
                let rel = width.div(&m.abs());
                if wmax_rel.as_ref().is_none_or(|w| rel > *w) {
                    wmax_rel = Some(rel);
                }
            }
            if width > wmax_abs {
                wmax_abs = width;
            }
        }
        if wmax_abs.is_zero() {
            self.degenerate += 1;
        }
        self.abs_widths.push(wmax_abs.to_f64());
        if let Some(r) = wmax_rel {
            self.rel_widths.push(r.to_f64());
        }
        match worst {
            None if in_enclosure => self.inside += 1,
            None => self.widened += 1,
            Some((excess, entry)) => {
                self.outside += 1;
                self.first_outside.get_or_insert(index);
                if self.worst.as_ref().is_none_or(|(w, _)| excess > *w) {
                    let mut abs_max = Rational::zero();
                    let mut rel_max = Rational::zero();
                    for (e, g) in s.expected.iter().zip(given) {
                        if let Some((abs, rel)) = entry_error(e, g) {
                            if abs > abs_max {
                                abs_max = abs;
                            }
                            if rel > rel_max {
                                rel_max = rel;
                            }
                        }
                    }
                    let w = Worst::new(index, s, given, entry, &excess, &abs_max, &rel_max);
                    self.worst = Some((excess, w));
                }
            }
        }
    }

    /// Appends `later` (the points after this tally's).
    pub(crate) fn absorb(&mut self, later: CertTally) {
        self.points += later.points;
        self.inside += later.inside;
        self.widened += later.widened;
        self.outside += later.outside;
        self.unbounded += later.unbounded;
        self.degenerate += later.degenerate;
        if self.first_outside.is_none() {
            self.first_outside = later.first_outside;
        }
        if let Some((e, w)) = later.worst {
            if self.worst.as_ref().is_none_or(|(mine, _)| e > *mine) {
                self.worst = Some((e, w));
            }
        }
        self.abs_widths.extend(later.abs_widths);
        self.rel_widths.extend(later.rel_widths);
    }

    /// The points outside their band, and the first of them.
    pub(crate) fn outside(&self) -> (u64, Option<u64>) {
        (self.outside, self.first_outside)
    }

    /// The section of the report.
    pub(crate) fn report(&self) -> CertifiedReport {
        CertifiedReport {
            widen: self.widen,
            in_enclosure: self.inside,
            only_by_widening: self.widened,
            outside: self.outside,
            unbounded: self.unbounded,
            degenerate: self.degenerate,
            widths: (!self.abs_widths.is_empty()).then(|| BandWidths {
                max_abs: max_of(&self.abs_widths),
                median_abs: median(&self.abs_widths),
                max_rel: max_of(&self.rel_widths),
                median_rel: median(&self.rel_widths),
            }),
            worst_outside: self.worst.as_ref().map(|(_, w)| w.clone()),
        }
    }
}

/// A JSON number, or `null` for a non-finite value.
fn num(v: f64) -> serde_json::Value {
    serde_json::Number::from_f64(v).map_or(serde_json::Value::Null, serde_json::Value::Number)
}

impl CertifiedReport {
    /// The JSON form: `widen`, `in_enclosure`, `only_by_widening`, `outside`, `unbounded`,
    /// `degenerate`, `band_width` (`max_abs`, `median_abs`, `max_rel`, `median_rel`, or
    /// `null`).
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "widen": num(self.widen),
            "in_enclosure": self.in_enclosure,
            "only_by_widening": self.only_by_widening,
            "outside": self.outside,
            "unbounded": self.unbounded,
            "degenerate": self.degenerate,
            "band_width": self.widths.as_ref().map(|b| serde_json::json!({
                "max_abs": num(b.max_abs),
                "median_abs": num(b.median_abs),
                "max_rel": num(b.max_rel),
                "median_rel": num(b.median_rel),
            })),
        })
    }

    /// The text lines of the section.
    pub fn write_text(&self, w: &mut impl std::io::Write) -> std::io::Result<()> {
        writeln!(
            w,
            "certified bands: {} points in the enclosure, {} only by the widening, {} outside, {} unbounded (pass), {} degenerate",
            self.in_enclosure, self.only_by_widening, self.outside, self.unbounded, self.degenerate
        )?;
        if let Some(b) = &self.widths {
            writeln!(
                w,
                "band width: absolute max {:e}, median {:e}; relative max {:e}, median {:e}",
                b.max_abs, b.median_abs, b.max_rel, b.median_rel
            )?;
        }
        Ok(())
    }
}
