//! Wachspress weights, coordinates and gradients in any dimension (eqs. (2)–(3)).
//!
//! For `x` inside `P`, the polar dual of `P − x` is partitioned into one pyramid per vertex
//! `v_i` (apex 0, base the dual facet `F*_i(x) = conv{p_f(x) : f ∋ v_i}` with
//! `p_f(x) = a_f / ℓ_f(x)`, `ℓ_f(x) = b_f − a_f·x`). The Wachspress weight is
//! `w_i(x) = d · vol(pyramid)` and the coordinates are `b_i = w_i / Σ_k w_k`.
//!
//! This module evaluates the weights by Warren's closed form: the dual facet is
//! triangulated **once per polytope**, combinatorially (a pulling triangulation of the
//! vertex figure, see [`crate::polytope::triangulation`]), into simplices `S` of `d` facets,
//! and
//!
//! `w_i(x) = Σ_S |det(a_f : f ∈ S)| / ((d − 1)! · Π_{f ∈ S} ℓ_f(x))`.
//!
//! The independent route, `d · vol` of the pyramids of the actual dual polytope, is in
//! [`crate::dual`]; the tests prove both equal. For unbounded `P` each ray `r_j` also gets a
//! weight `μ_j` (from the dual facet of `r_j`, which contains 0), with
//! `Σ_i w_i (v_i − x) + Σ_j μ_j r_j = 0` (eq. (1)).
//!
//! Location classes, all decided exactly: interior; boundary (the coordinates of the
//! smallest face `G ∋ x` in its own affine hull, 0 off `G`); vertex (`δ_ij`); exterior,
//! only when asked ([`Options::extend`]): the same rational function with signed `ℓ_f`.
//! `f64` evaluation ([`Wachspress::coordinates_f64`]) uses the same generic code with the
//! combinatorics, the location and the slacks decided exactly, and 53-bit rounding with an
//! unbounded exponent (so no intermediate overflow or underflow at any scale); a result that
//! is not a normal `f64` is refused. Where that provably changes no bit, the closed form
//! runs in plain `f64` instead (the fast path, the common case). Inside, weights and coordinates have a proven relative
//! error bound ([`Wachspress::f64_relative_error_bound`]); gradients are checked norm-wise
//! by `tests/wachspress_props.rs` at scales `10^-300` to `10^300`.

pub use crate::coordinates::{CoordError, Coordinates, Location, Options};
use crate::linalg::{det_int, independent_columns};
use crate::locate::{Filter, Filtered};
use crate::polytope::triangulation::{pulling_triangulation, Pull, PullingCounter};
use crate::polytope::{EdgeEnd, Generator, Polytope};
use crate::scalar::{ExactInt, ExactScalar, Field, Interval, Scalar, WideF64};
use std::cmp::Ordering;
use std::sync::OnceLock;

#[path = "wachspress_int.rs"]
mod int;
pub use int::{ExactRoute, Ratio128};

/// A simplex budget for [`Polytope::try_wachspress`] on user input (the CLI's default for
/// `coords --max-simplices`): about 5 s and 80 MB of exact work.
pub const MAX_WACHSPRESS_SIMPLICES: usize = 250_000;

/// One simplex of a triangulated dual facet: `coef / Π_{f ∈ facets} ℓ_f(x)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Term<T> {
    /// The facets whose dual vertices span the simplex.
    pub facets: Vec<usize>,
    /// `|det(a_f : f ∈ facets)| / (d − 1)!` for a vertex; for a ray `r`,
    /// `|det(a_f …, r)| / ((d − 1)! |r|²)`.
    pub coef: T,
}

/// The closed-form data of a polytope in one scalar type: facet rows and per-vertex /
/// per-ray terms. The same generic code evaluates it in every backend.
#[derive(Clone, Debug)]
pub struct Terms<T> {
    dim: usize,
    a: Vec<Vec<T>>,
    b: Vec<T>,
    vertex_terms: Vec<Vec<Term<T>>>,
    ray_terms: Vec<Vec<Term<T>>>,
}

/// A per-polytope precomputation for Wachspress coordinates at many points.
#[derive(Clone, Debug)]
pub struct Wachspress<Q: ExactScalar> {
    p: Polytope<Q>,
    exact: Terms<Q>,
    /// The same terms rounded to 53 bits, with an unbounded exponent (never out of range).
    float: Terms<WideF64>,
    /// `float` in plain `f64` with the exponent data of the fast path of
    /// [`Wachspress::coordinates_f64`]; `None` if a rounded normal entry or coefficient is
    /// not a normal `f64` (then every point takes the `WideF64` route).
    fast: Option<Fast>,
    /// The integer data of the exact route ([`Wachspress::coordinates`]); `None` when it
    /// would be too large (see `wachspress_int::MAX_INT_ENTRIES`).
    int: Option<int::IntEval<Q>>,
    /// The certified float filter for the location and the rounded slacks of the `f64`
    /// path ([`crate::locate`]); `None` if a facet entry is not exactly an `f64`.
    filter: Option<Filter>,
    /// The exact terms enclosed in intervals (each value by [`Interval::enclose`]), built
    /// on the first call of [`Wachspress::coordinates_interval`].
    interval: OnceLock<Terms<Interval>>,
}

/// How [`Wachspress::coordinates_f64_located`] decided the location and the slacks.
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Locate {
    /// The certified float filter ([`crate::locate`]).
    Filter,
    /// Exact rationals.
    Exact,
}

/// Which route [`Wachspress::coordinates_f64`] took at a point (for tests and benchmarks).
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum F64Route {
    /// The closed form in plain `f64` (the fast path).
    Fast,
    /// The closed form in `WideF64` (unbounded exponent).
    Wide,
    /// A vertex or a boundary point: no closed form of `P` (the face is evaluated in
    /// `WideF64`, a vertex is exact).
    Face,
}

fn factorial<Q: Scalar>(n: usize) -> Q {
    (1..=n).fold(Q::one(), |acc, k| acc.mul(&Q::from_i64(k as i64)))
}

impl<T: Scalar> Terms<T> {
    /// The same terms with every value mapped by `f` (the facet lists unchanged).
    fn map<U: Scalar>(&self, f: impl Fn(&T) -> U) -> Terms<U> {
        let cv = |v: &Vec<T>| v.iter().map(&f).collect::<Vec<U>>();
        let ct = |ts: &Vec<Vec<Term<T>>>| {
            ts.iter()
                .map(|t| {
                    t.iter()
                        .map(|s| Term {
                            facets: s.facets.clone(),
                            coef: f(&s.coef),
                        })
                        .collect()
                })
                .collect()
        };
        Terms {
            dim: self.dim,
            a: self.a.iter().map(cv).collect(),
            b: cv(&self.b),
            vertex_terms: ct(&self.vertex_terms),
            ray_terms: ct(&self.ray_terms),
        }
    }

    /// The same terms in another scalar type, each value by [`Scalar::from_exact`].
    fn convert<U: Scalar>(&self) -> Terms<U>
    where
        T: ExactScalar,
    {
        self.map(U::from_exact)
    }

    /// The same terms as `f64`, each value by [`Scalar::to_f64`].
    fn convert_to_f64(&self) -> Terms<f64> {
        self.map(T::to_f64)
    }
}

/// The evaluation of the closed form, bounded by [`Field`] alone: no comparison can be
/// written here, so an [`crate::Interval`] evaluation never needs one (the location and
/// the combinatorics are decided exactly before, as on the `f64` path).
impl<T: Field> Terms<T> {
    /// `ℓ_f(x) = b_f − a_f·x` for every facet.
    pub fn slacks(&self, x: &[T]) -> Vec<T> {
        self.a
            .iter()
            .zip(&self.b)
            .map(|(a, b)| {
                let mut s = b.clone();
                for (ai, xi) in a.iter().zip(x) {
                    s.sub_assign(&ai.mul(xi));
                }
                s
            })
            .collect()
    }

    fn eval(terms: &[Vec<Term<T>>], ell: &[T]) -> Vec<T> {
        terms
            .iter()
            .map(|ts| {
                let mut w = T::zero();
                for t in ts {
                    let mut den = T::one();
                    for &f in &t.facets {
                        den.mul_assign(&ell[f]);
                    }
                    w.add_assign(&t.coef.div(&den));
                }
                w
            })
            .collect()
    }

    /// Vertex weights and ray weights from the slacks `ℓ` (all non-zero).
    pub fn weights(&self, ell: &[T]) -> (Vec<T>, Vec<T>) {
        (
            Self::eval(&self.vertex_terms, ell),
            Self::eval(&self.ray_terms, ell),
        )
    }

    /// `∇w_i = Σ_S (c_S / Π ℓ) Σ_{f ∈ S} a_f / ℓ_f`, per vertex.
    pub fn weight_gradients(&self, ell: &[T]) -> Vec<Vec<T>> {
        let d = self.dim;
        self.vertex_terms
            .iter()
            .map(|ts| {
                let mut g = vec![T::zero(); d];
                for t in ts {
                    let mut den = T::one();
                    for &f in &t.facets {
                        den.mul_assign(&ell[f]);
                    }
                    let c = t.coef.div(&den);
                    for &f in &t.facets {
                        let s = c.div(&ell[f]);
                        for (gk, ak) in g.iter_mut().zip(&self.a[f]) {
                            gk.add_mul_assign(&s, ak);
                        }
                    }
                }
                g
            })
            .collect()
    }
}

/// The facets of the dual facet `F*_i` (combinatorially the polar of the vertex figure of
/// `v_i`): one per edge (or ray) at `v_i`, labelled by the facets of `P` through both ends.
fn edge_sets<Q: ExactScalar>(p: &Polytope<Q>, i: usize, edges: &[EdgeEnd]) -> Vec<Vec<usize>> {
    let fi = &p.vertex_facets()[i];
    edges
        .iter()
        .map(|e| {
            let other: &[usize] = match *e {
                EdgeEnd::Vertex(j) => &p.vertex_facets()[j],
                EdgeEnd::Ray(r) => &p.ray_facets()[r],
            };
            fi.iter()
                .copied()
                .filter(|f| other.binary_search(f).is_ok())
                .collect()
        })
        .collect()
}

/// The number of simplices (terms) of [`closed_form`] if at most `max`, counted vertex by
/// vertex (each vertex's ray terms, then its own) with one memo for all vertices; else
/// [`CoordError::TooLarge`] naming the vertex at which the running count passes `max`.
fn closed_form_count<Q: ExactScalar>(p: &Polytope<Q>, max: usize) -> Result<usize, CoordError> {
    let d = p.dim();
    let neighbours = p.vertex_neighbours();
    let mut counter = PullingCounter::new(Pull::Min);
    let mut left = max;
    for (i, nb) in neighbours.iter().enumerate() {
        let fi = &p.vertex_facets()[i];
        let too_large = CoordError::TooLarge {
            limit: max,
            vertex: i,
            dim: d - 1,
            edges: nb.len(),
            facets: fi.len(),
        };
        let sets = edge_sets(p, i, nb);
        for (e, set) in nb.iter().zip(&sets) {
            if let EdgeEnd::Ray(_) = e {
                let n = counter
                    .count(set, d - 2, &sets, left)
                    .ok_or_else(|| too_large.clone())?;
                left -= n;
            }
        }
        let n = counter.count(fi, d - 1, &sets, left).ok_or(too_large)?;
        left -= n;
    }
    Ok(max - left)
}

/// Builds the closed-form terms of a polytope (exact, once). Its size is that of
/// [`closed_form_count`], which callers check first.
fn closed_form<Q: ExactScalar>(p: &Polytope<Q>) -> Terms<Q> {
    let d = p.dim();
    let normals: Vec<Vec<Q::Int>> = p
        .facets()
        .iter()
        .map(|f| f.a.iter().map(|x| x.numer()).collect())
        .collect();
    let scale = factorial::<Q>(d - 1);
    let neighbours = p.vertex_neighbours();
    let mut ray_terms: Vec<Vec<Term<Q>>> = vec![Vec::new(); p.rays().len()];
    let vertex_terms = (0..p.vertices().len())
        .map(|i| {
            let fi = &p.vertex_facets()[i];
            let edge_sets = edge_sets(p, i, &neighbours[i]);
            for (e, set) in neighbours[i].iter().zip(&edge_sets) {
                if let EdgeEnd::Ray(r) = *e {
                    let ray: Vec<Q::Int> = p.rays()[r].iter().map(|x| x.numer()).collect();
                    let r2 = ray.iter().fold(Q::Int::zero(), |mut s, x| {
                        s.add_mul_assign(x, x);
                        s
                    });
                    let rscale = scale.mul(&Q::from_int(&r2));
                    for s in pulling_triangulation(set, d - 2, &edge_sets, Pull::Min) {
                        let mut m: Vec<Vec<Q::Int>> =
                            s.iter().map(|&f| normals[f].clone()).collect();
                        m.push(ray.clone());
                        let c = Q::from_int(&det_int(&m).abs()).div(&rscale);
                        ray_terms[r].push(Term { facets: s, coef: c });
                    }
                }
            }
            pulling_triangulation(fi, d - 1, &edge_sets, Pull::Min)
                .into_iter()
                .map(|s| {
                    let m: Vec<Vec<Q::Int>> = s.iter().map(|&f| normals[f].clone()).collect();
                    Term {
                        coef: Q::from_int(&det_int(&m).abs()).div(&scale),
                        facets: s,
                    }
                })
                .collect()
        })
        .collect::<Vec<_>>();
    Terms {
        dim: d,
        a: p.facets().iter().map(|f| f.a.clone()).collect(),
        b: p.facets().iter().map(|f| f.b.clone()).collect(),
        vertex_terms,
        ray_terms,
    }
}

fn fmt_ineq<Q: ExactScalar>(a: &[Q], b: &Q) -> String {
    let lhs: Vec<String> = a.iter().map(|x| x.to_exact_string()).collect();
    format!("({})·y ≤ {}", lhs.join(", "), b.to_exact_string())
}

impl<Q: ExactScalar> Polytope<Q> {
    /// The per-polytope precomputation for Wachspress coordinates (eq. (3), Warren's form).
    pub fn wachspress(&self) -> Wachspress<Q> {
        self.try_wachspress(usize::MAX)
            .expect("an unbounded budget is never exhausted")
    }

    /// [`Polytope::wachspress`] with a limit on the number of simplices in the
    /// triangulations of the closed form (one term each; a vertex figure that is a
    /// `k`-cross-polytope, whose polar is a `k`-cube, alone has `k!`, so the cross-polytope
    /// in 10 dimensions needs 20 · 9! = 7 257 600).
    ///
    /// The simplices are counted first ([`Polytope::wachspress_simplex_count`], pure
    /// combinatorics, stopping as soon as the count passes the limit); the triangulations
    /// and their exact determinants are built only within the limit.
    ///
    /// Errors: [`CoordError::TooLarge`] when more than `max_simplices` would be needed.
    pub fn try_wachspress(&self, max_simplices: usize) -> Result<Wachspress<Q>, CoordError> {
        closed_form_count(self, max_simplices)?;
        let exact = closed_form(self);
        let float = exact.convert();
        let fast = Fast::new(&float);
        let int = int::IntEval::new(&exact);
        let filter = Filter::new(self.dim(), self.facets().iter().map(|f| (&f.a[..], &f.b)));
        Ok(Wachspress {
            p: self.clone(),
            exact,
            float,
            fast,
            int,
            filter,
            interval: OnceLock::new(),
        })
    }

    /// The number of simplices (terms) of Warren's closed form that
    /// [`Polytope::try_wachspress`] would build — the pulling triangulations of the polars
    /// of the vertex figures, and for a vertex with rays of their faces dual to the ray
    /// edges — counted from the face lattice alone, without building any triangulation.
    /// `Ok(count)` if it is at most `max_simplices`, else [`CoordError::TooLarge`] naming
    /// the vertex at which the running count (vertices in order) passes the limit. Cost:
    /// that of counting up to `max_simplices + 1` on a memo of faces.
    ///
    /// ```
    /// use polardual::{Polytope, Rational, Scalar};
    /// // the square: every vertex figure is a segment, 1 simplex each
    /// let sq: Vec<Vec<Rational>> = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    ///     .iter()
    ///     .map(|v| v.iter().map(|&c| Rational::from_i64(c)).collect())
    ///     .collect();
    /// let p = Polytope::from_vertices(&sq).unwrap();
    /// assert_eq!(p.wachspress_simplex_count(4), Ok(4));
    /// assert!(p.wachspress_simplex_count(3).is_err());
    /// ```
    pub fn wachspress_simplex_count(&self, max_simplices: usize) -> Result<usize, CoordError> {
        closed_form_count(self, max_simplices)
    }

    /// Exact Wachspress coordinates at one point `x` of `P` (eq. (3)), the common case in
    /// one call: [`Polytope::try_wachspress`] with the default budget
    /// [`MAX_WACHSPRESS_SIMPLICES`], then [`Wachspress::at`] (no gradients, no exterior
    /// extension). For many points build the evaluator once ([`Polytope::wachspress`])
    /// and call [`Wachspress::at`] for each; for gradients or points outside use
    /// [`Wachspress::coordinates`] with [`Options`].
    ///
    /// ```
    /// use polardual::{Polytope, Rational, Scalar};
    /// let q = |a: i64, b: i64| Rational::from_ratio(a, b);
    /// // the triangle (0,0), (1,0), (0,1): Wachspress coordinates on a simplex are the
    /// // barycentric ones, (1 − x − y, x, y)
    /// let tri = vec![vec![q(0, 1), q(0, 1)], vec![q(1, 1), q(0, 1)], vec![q(0, 1), q(1, 1)]];
    /// let p = Polytope::from_vertices(&tri).unwrap();
    /// let c = p.wachspress_at(&[q(1, 4), q(1, 2)]).unwrap();
    /// assert_eq!(c.coordinates, vec![q(1, 4), q(1, 4), q(1, 2)]);
    /// ```
    ///
    /// # Errors
    /// [`CoordError::TooLarge`] beyond the simplex budget; [`CoordError::WrongDimension`];
    /// [`CoordError::Outside`] for a point outside `P`.
    pub fn wachspress_at(&self, x: &[Q]) -> Result<Coordinates<Q>, CoordError> {
        self.try_wachspress(MAX_WACHSPRESS_SIMPLICES)?.at(x)
    }
}

impl<Q: ExactScalar> Wachspress<Q> {
    /// The polytope.
    pub fn polytope(&self) -> &Polytope<Q> {
        &self.p
    }

    /// The exact closed-form terms.
    pub fn terms(&self) -> &Terms<Q> {
        &self.exact
    }

    /// The closed-form terms of vertex `i`.
    pub fn vertex_terms(&self, i: usize) -> &[Term<Q>] {
        &self.exact.vertex_terms[i]
    }

    /// Exact weights and coordinates at a point `x` of `P`, with the default [`Options`]:
    /// no gradients (`gradients` is `None`) and no exterior extension (a point outside `P`
    /// is [`CoordError::Outside`]). The same as
    /// `self.coordinates(x, &Options::default())`.
    ///
    /// # Errors
    /// [`CoordError::WrongDimension`], [`CoordError::Outside`].
    pub fn at(&self, x: &[Q]) -> Result<Coordinates<Q>, CoordError> {
        self.coordinates(x, &Options::default())
    }

    /// [`Wachspress::at`] evaluated in `f64` ([`Wachspress::coordinates_f64`] with the
    /// default [`Options`]): the location and the combinatorics are decided exactly, the
    /// numbers rounded.
    ///
    /// # Errors
    /// As [`Wachspress::at`], and [`CoordError::NotRepresentableInF64`].
    pub fn at_f64(&self, x: &[Q]) -> Result<Coordinates<f64>, CoordError> {
        self.coordinates_f64(x, &Options::default())
    }

    /// Exact weights, coordinates and (optionally) gradients at `x`.
    ///
    /// Off every facet hyperplane (interior, and exterior with [`Options::extend`]) the
    /// closed form is evaluated in integers (MATH.md, "Fast exact evaluation"): `x = X/q`,
    /// integer slacks `q b_f − a_f·X` of the integer facet rows, every weight, coordinate
    /// and gradient a ratio of integers accumulated without reduction (in `i128` with
    /// checked operations while they fit, else in the backend's big integers), reduced
    /// once. At a vertex, on the boundary, and for the errors, the generic rational route
    /// decides, as [`Wachspress::coordinates_generic`]. Both give the same numbers.
    pub fn coordinates(&self, x: &[Q], opts: &Options) -> Result<Coordinates<Q>, CoordError> {
        self.coordinates_route(x, opts).map(|(c, _)| c)
    }

    /// [`Wachspress::coordinates`] and the route it took (for tests and benchmarks).
    #[doc(hidden)]
    pub fn coordinates_route(
        &self,
        x: &[Q],
        opts: &Options,
    ) -> Result<(Coordinates<Q>, ExactRoute), CoordError> {
        if x.len() == self.p.dim() {
            match self.coordinates_int(x, opts) {
                int::Found::Done(c, route) => return Ok((c, route)),
                int::Found::Pole => return Err(CoordError::Pole),
                int::Found::Generic => {}
            }
        }
        self.coordinates_generic(x, opts)
            .map(|c| (c, ExactRoute::Generic))
    }

    /// [`Wachspress::coordinates`] by the generic rational route alone: the closed form
    /// evaluated in the exact rational type, every operation reduced (the independent
    /// reference of the integer route, for tests and benchmarks).
    #[doc(hidden)]
    pub fn coordinates_generic(
        &self,
        x: &[Q],
        opts: &Options,
    ) -> Result<Coordinates<Q>, CoordError> {
        match self.evaluate(x, opts, &Q::clone, &|p, y, o| {
            p.wachspress().coordinates_generic(y, o)
        })? {
            Located::Open(location, ell) => Ok(interior(
                location,
                &ell,
                &self.exact,
                opts,
                (0..self.p.vertices().len()).collect(),
            )),
            Located::Face(c) => Ok(c),
        }
    }

    /// The same as [`Wachspress::coordinates`], evaluated in floating point; refused with
    /// [`CoordError::NotRepresentableInF64`] when a returned number would be outside the
    /// normal range of `f64`.
    ///
    /// How: the location, the smallest face and the slacks `ℓ_f(x)` are decided and computed
    /// exactly; the slacks, facet normals and closed-form coefficients are rounded once to 53
    /// bits, and the closed form is evaluated by the same generic code with every operation
    /// rounded to 53 bits (round to nearest, as IEEE 754 doubles) but an unbounded exponent,
    /// so that no intermediate value overflows or underflows, whatever the scale of `P` and
    /// `x` (Wachspress coordinates are invariant under scaling both by `s`, gradients scale by
    /// `1/s`: the evaluation works as if `P` were rescaled by an exact power of two at every
    /// operation). Each returned number is then rounded to `f64`.
    ///
    /// Which route: off every facet hyperplane (interior, and exterior with
    /// [`Options::extend`]) the closed form runs in **plain `f64`** (the fast path, at float
    /// speed) whenever that provably gives the `WideF64` values bit for bit, and in
    /// `WideF64` otherwise; at a vertex the values are exact and on the boundary the
    /// smallest face is evaluated in `WideF64`. The decision costs a few integer operations
    /// per point: from the exponents of the rounded slacks and per-polytope bounds on the
    /// exponents of the coefficients and normal entries (and the dimension, the number of
    /// vertices and the largest number of terms of one vertex or ray), every intermediate
    /// of the evaluation (`Π ℓ_f` over a simplex, the terms, the weights and their sum, the
    /// coordinates and, if asked for, every gradient term, sum and difference) is bounded
    /// to be 0 or between `2^-1022` and `2^1023` in magnitude; sums, whose terms may cancel,
    /// are bounded below by the grid `2^k Z` that all their terms lie on. In that range an
    /// IEEE `f64` operation rounds exactly as the unbounded exponent does, so the same
    /// operations in the same order on the same rounded data give the same numbers (and
    /// zeros arise only exactly, with the same signs). The bounds are far from tight (they
    /// allow about 52 bits of cancellation at every sum), but on ordinary data the
    /// exponents stay within a few hundred of 0 and the fast path is taken: the 24-cell of
    /// `benches/coords.rs` with its point, both scaled by `2^k`, takes it for
    /// `−250 ≤ k ≤ 240` without gradients and `−185 ≤ k ≤ 100` with them (scanned in
    /// steps of 5), and is refused beyond `|k| ≈ 255`, where its weights (near `2^-4k`)
    /// leave the range of `f64`. Both routes give the same result, so everything promised
    /// below holds for both.
    ///
    /// What it promises, with `u = 2^-53` and `γ_N = N u / (1 − N u)`:
    /// - no result is wrong because of the range of `f64`: the point is refused if a non-zero
    ///   weight, coordinate, ray weight or ray coordinate would overflow or underflow to a
    ///   subnormal number or 0, or if the largest gradient component (in absolute value)
    ///   would overflow or be below `2^-969`;
    /// - inside `P`, every weight, coordinate, ray weight and ray coordinate has relative
    ///   error at most `γ_N` with `N = 4d + 2m + n + 2`, `d` the dimension, `m` the largest
    ///   number of closed-form terms of one vertex or ray, `n` the number of vertices: every
    ///   term is positive there, so products and sums of positive numbers, each rounded once,
    ///   are all there is ([`Wachspress::f64_relative_error_bound`] returns this bound). On
    ///   the boundary the same holds with `d`, `m`, `n` of the smallest face (it is evaluated
    ///   as a polytope of its own); at a vertex the values are exact;
    /// - gradients (and the exterior extension, whose terms have signs) are sums of terms
    ///   of both signs: they keep the accuracy of their terms but can lose relative accuracy
    ///   by cancellation, so there is no per-component relative bound. The error of a gradient
    ///   component is at most about `γ_{N+2d}` times the same expression evaluated with
    ///   absolute values (not computed); `tests/wachspress_props.rs` measures it relative to
    ///   the largest gradient component of the point (norm-wise) on random polytopes at
    ///   scales `10^-300` to `10^300`. A component far below the largest one (below
    ///   `2^-53` times it) may come out as a subnormal number or 0, within that norm-wise
    ///   error.
    pub fn coordinates_f64(&self, x: &[Q], opts: &Options) -> Result<Coordinates<f64>, CoordError> {
        self.coordinates_f64_route(x, opts, true).map(|(c, _)| c)
    }

    /// [`Wachspress::coordinates_f64`] and the route it took; with `fast == false` the fast
    /// path is never taken (the `WideF64` route alone, for tests and benchmarks).
    #[doc(hidden)]
    pub fn coordinates_f64_route(
        &self,
        x: &[Q],
        opts: &Options,
        fast: bool,
    ) -> Result<(Coordinates<f64>, F64Route), CoordError> {
        self.coordinates_f64_located(x, opts, fast, true)
            .map(|(c, route, _)| (c, route))
    }

    /// [`Wachspress::coordinates_f64_route`] and whether the location and the slacks came
    /// from the certified float filter ([`crate::locate`]: the same location and the same
    /// correctly rounded slacks as the exact route, so bit for bit the same result) or
    /// from exact rationals; with `filter == false` the filter is never tried.
    #[doc(hidden)]
    pub fn coordinates_f64_located(
        &self,
        x: &[Q],
        opts: &Options,
        fast: bool,
        filter: bool,
    ) -> Result<(Coordinates<f64>, F64Route, Locate), CoordError> {
        let face = || (0..self.p.vertices().len()).collect();
        if let Some(flt) = self.filter.as_ref().filter(|_| filter) {
            if let Filtered::Interior(ell) = flt.locate(x) {
                let location = Location::Interior;
                if let Some(f) = self.fast.as_ref().filter(|_| fast) {
                    if let Some(c) = f.interior_rounded(location, ell.clone(), opts, face()) {
                        return Ok((narrow(c)?, F64Route::Fast, Locate::Filter));
                    }
                }
                // (the filter's slacks are finite, so every one converts)
                let wide: Option<Vec<WideF64>> =
                    ell.iter().map(|&l| WideF64::from_f64(l)).collect();
                if let Some(ell) = wide {
                    let c = interior(location, &ell, &self.float, opts, face());
                    return Ok((narrow(c)?, F64Route::Wide, Locate::Filter));
                }
            }
        }
        let (c, route) = self.coordinates_f64_exact_slacks(x, opts, fast)?;
        Ok((c, route, Locate::Exact))
    }

    /// The `f64` path with the location and the slacks decided exactly.
    fn coordinates_f64_exact_slacks(
        &self,
        x: &[Q],
        opts: &Options,
        fast: bool,
    ) -> Result<(Coordinates<f64>, F64Route), CoordError> {
        let face = || (0..self.p.vertices().len()).collect();
        match self.evaluate(x, opts, &WideF64::from_exact, &|p, y, o| {
            p.wachspress().coordinates_wide(y, o)
        })? {
            Located::Open(location, ell) => {
                if let Some(f) = self.fast.as_ref().filter(|_| fast) {
                    if let Some(c) = f.interior(location, &ell, opts, face()) {
                        return Ok((narrow(c)?, F64Route::Fast));
                    }
                }
                // (after a refused fast path the slacks are rounded a second time: rare)
                let ell: Vec<WideF64> = ell.iter().map(WideF64::from_exact).collect();
                let c = interior(location, &ell, &self.float, opts, face());
                Ok((narrow(c)?, F64Route::Wide))
            }
            Located::Face(c) => Ok((narrow(c)?, F64Route::Face)),
        }
    }

    /// The `f64` path before the final rounding to `f64`, always in `WideF64` (the face
    /// recursion of [`Wachspress::coordinates_f64`]).
    fn coordinates_wide(
        &self,
        x: &[Q],
        opts: &Options,
    ) -> Result<Coordinates<WideF64>, CoordError> {
        match self.evaluate(x, opts, &WideF64::from_exact, &|p, y, o| {
            p.wachspress().coordinates_wide(y, o)
        })? {
            Located::Open(location, ell) => {
                let ell: Vec<WideF64> = ell.iter().map(WideF64::from_exact).collect();
                Ok(interior(
                    location,
                    &ell,
                    &self.float,
                    opts,
                    (0..self.p.vertices().len()).collect(),
                ))
            }
            Located::Face(c) => Ok(c),
        }
    }

    /// The closed-form terms enclosed in intervals: every facet entry and coefficient by
    /// its tightest enclosure ([`Interval::enclose`]), which contains the value the `f64`
    /// path rounds it to. Built once, on first use.
    pub fn interval_terms(&self) -> &Terms<Interval> {
        self.interval
            .get_or_init(|| self.exact.map(Interval::enclose))
    }

    /// Certified enclosures of [`Wachspress::coordinates`]: every weight, coordinate, ray
    /// weight, ray coordinate and gradient component is an [`Interval`] that contains the
    /// exact value **and** the value [`Wachspress::coordinates_f64`] returns (whichever of
    /// its routes it takes), unless that call is refused.
    ///
    /// How, mirroring the `f64` path step by step: the location, the smallest face and
    /// the exterior pole are decided exactly (or by the certified filter of
    /// [`crate::locate`] at interior points, as the `f64` path does); the slacks are
    /// enclosed (the filter's correctly rounded slack `r` as `[next_down r, next_up r]`,
    /// an exact slack by its tightest enclosure), so each contains the rounded slack the
    /// `f64` path uses; the closed form is then evaluated by the **same generic code**
    /// (`interior`, bounded by [`Field`]: no comparison is possible there) in the same
    /// order on enclosures of the same data. Outward rounding contains every
    /// round-to-nearest result of the same operation on members of the operands (rounding
    /// is monotone), so by induction each intermediate of the plain-`f64` route and of the
    /// `WideF64` route (53 bits, unbounded exponent) lies in the matching enclosure. On the
    /// boundary the smallest face is evaluated the same way as a polytope of its own (as
    /// the `f64` path's face route); at a vertex the values are exact (`[1, 1]`, `[0, 0]`).
    ///
    /// Outside `P` ([`Options::extend`]): the exact pole (`Σ w = 0`) is still
    /// [`CoordError::Pole`]; near it the enclosure of `Σ w` may contain 0, and then the
    /// coordinates are [`Interval::ENTIRE`] (too wide to be useful, not an error: the
    /// caller may fall back to the exact value, as `coords --interval=exact-fallback`
    /// does). The bounds stay in the range of `f64` (no unbounded exponent): at extreme
    /// scales an enclosure may become unbounded or very wide, never wrong.
    ///
    /// ```
    /// use polardual::{Interval, Polytope, Rational, Scalar};
    /// use polardual::coordinates::Options;
    /// let q = |a: i64, b: i64| Rational::from_ratio(a, b);
    /// let tri = vec![vec![q(0, 1), q(0, 1)], vec![q(1, 1), q(0, 1)], vec![q(0, 1), q(1, 1)]];
    /// let w = Polytope::from_vertices(&tri).unwrap().wachspress();
    /// let x = [q(1, 4), q(1, 2)];
    /// let c = w.coordinates_interval(&x, &Options::default()).unwrap();
    /// // barycentric coordinates (1/4, 1/4, 1/2), each inside its enclosure
    /// for (i, b) in c.coordinates.iter().enumerate() {
    ///     assert!(b.contains_exact(&[q(1, 4), q(1, 4), q(1, 2)][i]));
    ///     assert!(b.width() < 1e-14);
    /// }
    /// ```
    ///
    /// # Errors
    /// As [`Wachspress::coordinates`]: [`CoordError::WrongDimension`],
    /// [`CoordError::Outside`], [`CoordError::OnFacetHyperplane`], [`CoordError::Pole`]
    /// (never [`CoordError::NotRepresentableInF64`]).
    pub fn coordinates_interval(
        &self,
        x: &[Q],
        opts: &Options,
    ) -> Result<Coordinates<Interval>, CoordError> {
        self.coordinates_interval_located(x, opts, true)
            .map(|(c, _)| c)
    }

    /// [`Wachspress::coordinates_interval`], or where its enclosure is not useful
    /// ([`Coordinates::is_useful`]: unbounded, or wider than
    /// [`crate::coordinates::USEFUL_WIDTH`], e.g. near a pole of the exterior extension)
    /// the exact coordinates ([`Wachspress::coordinates`]) enclosed as tightly as possible
    /// ([`Coordinates::enclose`]); the flag says which (`true`: exact). The
    /// `coords --interval=exact-fallback` route.
    ///
    /// # Errors
    /// As [`Wachspress::coordinates_interval`].
    pub fn coordinates_interval_or_exact(
        &self,
        x: &[Q],
        opts: &Options,
    ) -> Result<(Coordinates<Interval>, bool), CoordError> {
        let c = self.coordinates_interval(x, opts)?;
        if c.is_useful() {
            return Ok((c, false));
        }
        Ok((self.coordinates(x, opts)?.enclose(), true))
    }

    /// [`Wachspress::coordinates_interval`] and where the location and the slacks came
    /// from ([`Locate::Filter`] or [`Locate::Exact`]); with `filter == false` the filter is
    /// never tried (for tests: both sources give valid enclosures).
    #[doc(hidden)]
    pub fn coordinates_interval_located(
        &self,
        x: &[Q],
        opts: &Options,
        filter: bool,
    ) -> Result<(Coordinates<Interval>, Locate), CoordError> {
        let face = || (0..self.p.vertices().len()).collect();
        if let Some(flt) = self.filter.as_ref().filter(|_| filter) {
            if let Filtered::Interior(ell) = flt.locate(x) {
                // (the filter's slacks are finite)
                let ell: Option<Vec<Interval>> = ell.iter().map(|&r| Interval::around(r)).collect();
                if let Some(ell) = ell {
                    let c = interior(
                        Location::Interior,
                        &ell,
                        self.interval_terms(),
                        opts,
                        face(),
                    );
                    return Ok((c, Locate::Filter));
                }
            }
        }
        let c = match self.evaluate(x, opts, &Interval::enclose, &|p, y, o| {
            p.wachspress()
                .coordinates_interval_located(y, o, filter)
                .map(|(c, _)| c)
        })? {
            Located::Open(location, ell) => {
                let ell: Vec<Interval> = ell.iter().map(Interval::enclose).collect();
                interior(location, &ell, self.interval_terms(), opts, face())
            }
            Located::Face(c) => c,
        };
        Ok((c, Locate::Exact))
    }

    /// The relative error bound `γ_N` of [`Wachspress::coordinates_f64`] at interior points:
    /// `N = 4d + 2m + n + 2` (see there), `γ_N = N u / (1 − N u)`, `u = 2^-53`, rounded up.
    pub fn f64_relative_error_bound(&self) -> f64 {
        let m = self
            .exact
            .vertex_terms
            .iter()
            .chain(&self.exact.ray_terms)
            .map(Vec::len)
            .max()
            .unwrap_or(0);
        let n = 4 * self.p.dim() + 2 * m + self.p.vertices().len() + 2;
        let nu = n as f64 * f64::EPSILON / 2.0;
        // the quotient rounded, then enlarged by a few ulps so that it is an upper bound
        nu / (1.0 - nu) * (1.0 + 4.0 * f64::EPSILON)
    }

    /// The location of `x`, decided exactly: off every facet hyperplane (interior, or
    /// exterior with [`Options::extend`]) the exact slacks, for the caller to evaluate the
    /// closed form in its scalar type; at a vertex or on the boundary the coordinates
    /// themselves (the smallest face evaluated by `face_coords` as a polytope of its own).
    #[allow(clippy::type_complexity)]
    fn evaluate<T: Field>(
        &self,
        x: &[Q],
        opts: &Options,
        to_t: &dyn Fn(&Q) -> T,
        face_coords: &dyn Fn(&Polytope<Q>, &[Q], &Options) -> Result<Coordinates<T>, CoordError>,
    ) -> Result<Located<Q, T>, CoordError> {
        let d = self.p.dim();
        if x.len() != d {
            return Err(CoordError::WrongDimension {
                expected: d,
                got: x.len(),
            });
        }
        let ell = self.exact.slacks(x);
        let outside = ell.iter().position(|s| s.sign() == Ordering::Less);
        let on: Vec<usize> = (0..ell.len()).filter(|&f| ell[f].is_zero()).collect();
        let nv = self.p.vertices().len();
        let nr = self.p.rays().len();
        if let Some(f) = outside {
            let facet = &self.p.facets()[f];
            if !opts.extend {
                return Err(CoordError::Outside {
                    facet: f,
                    inequality: fmt_ineq(&facet.a, &facet.b),
                });
            }
            if let Some(&g) = on.first() {
                let facet = &self.p.facets()[g];
                return Err(CoordError::OnFacetHyperplane {
                    facet: g,
                    inequality: fmt_ineq(&facet.a, &facet.b),
                });
            }
            // the pole is decided exactly, whatever T is
            let (w, _) = self.exact.weights(&ell);
            let total = w.iter().fold(Q::zero(), |s, x| s.add(x));
            if total.is_zero() {
                return Err(CoordError::Pole);
            }
            return Ok(Located::Open(Location::Exterior, ell));
        }
        if on.is_empty() {
            return Ok(Located::Open(Location::Interior, ell));
        }
        // the smallest face containing x: the generators on every facet through x
        let face: Vec<usize> = (0..nv)
            .filter(|&i| {
                on.iter()
                    .all(|f| self.p.vertex_facets()[i].binary_search(f).is_ok())
            })
            .collect();
        let face_rays: Vec<usize> = (0..nr)
            .filter(|&r| {
                on.iter()
                    .all(|f| self.p.ray_facets()[r].binary_search(f).is_ok())
            })
            .collect();
        let zero = || vec![T::zero(); nv];
        if face.len() == 1 && face_rays.is_empty() {
            let mut c = zero();
            c[face[0]] = T::one();
            return Ok(Located::Face(Coordinates {
                location: Location::Vertex,
                weights: c.clone(),
                ray_weights: vec![T::zero(); nr],
                coordinates: c,
                ray_coordinates: vec![T::zero(); nr],
                gradients: None,
                face,
            }));
        }
        // the face in its own affine hull: an injective coordinate projection
        let base = &self.p.vertices()[face[0]];
        let mut dirs: Vec<Vec<Q>> = face[1..]
            .iter()
            .map(|&i| {
                self.p.vertices()[i]
                    .iter()
                    .zip(base)
                    .map(|(a, b)| a.sub(b))
                    .collect()
            })
            .collect();
        dirs.extend(face_rays.iter().map(|&r| self.p.rays()[r].clone()));
        let cols = independent_columns(&dirs);
        let k = cols.len();
        let proj = |v: &[Q]| cols.iter().map(|&j| v[j].clone()).collect::<Vec<Q>>();
        let (mut w, mut b) = (zero(), zero());
        let (mut mu, mut c) = (vec![T::zero(); nr], vec![T::zero(); nr]);
        let xk = proj(x);
        if k == 1 {
            // an edge: linear interpolation (bounded) or v + t·r (unbounded), weights on the
            // scale Σ w = 1
            let v0 = proj(&self.p.vertices()[face[0]]);
            if face.len() == 2 {
                let v1 = proj(&self.p.vertices()[face[1]]);
                let t = xk[0].sub(&v0[0]).div(&v1[0].sub(&v0[0]));
                w[face[0]] = to_t(&Q::one().sub(&t));
                w[face[1]] = to_t(&t);
                b = w.clone();
            } else {
                let r = proj(&self.p.rays()[face_rays[0]]);
                w[face[0]] = T::one();
                b[face[0]] = T::one();
                mu[face_rays[0]] = to_t(&xk[0].sub(&v0[0]).div(&r[0]));
                c[face_rays[0]] = mu[face_rays[0]].clone();
            }
        } else {
            let mut rows: Vec<Generator<Q>> = face
                .iter()
                .map(|&i| Generator::Point(proj(&self.p.vertices()[i])))
                .collect();
            rows.extend(
                face_rays
                    .iter()
                    .map(|&r| Generator::Ray(proj(&self.p.rays()[r]))),
            );
            let g = Polytope::from_generators(&rows)?;
            let fc = face_coords(&g, &xk, &Options::default())?;
            for (pos, &i) in face.iter().enumerate() {
                w[i] = fc.weights[pos].clone();
                b[i] = fc.coordinates[pos].clone();
            }
            // rays of the face: their projected directions were made primitive by the
            // face's own hull; rescale μ and c so that Σ μ_j r_j and Σ c_j r_j are unchanged
            for (pos, &r) in face_rays.iter().enumerate() {
                let full = proj(&self.p.rays()[r]);
                let prim = &g.rays()[pos];
                let j = full.iter().position(|x| !x.is_zero()).unwrap_or(0);
                let s = to_t(&prim[j].div(&full[j]));
                mu[r] = fc.ray_weights[pos].mul(&s);
                c[r] = fc.ray_coordinates[pos].mul(&s);
            }
        }
        Ok(Located::Face(Coordinates {
            location: Location::Boundary,
            weights: w,
            ray_weights: mu,
            coordinates: b,
            ray_coordinates: c,
            gradients: None,
            face,
        }))
    }
}

/// What [`Wachspress::evaluate`] found at a point.
enum Located<Q, T> {
    /// Off every facet hyperplane (interior or exterior): the exact slacks.
    Open(Location, Vec<Q>),
    /// At a vertex or on the boundary: the coordinates.
    Face(Coordinates<T>),
}

/// The closed form at a point off every facet hyperplane, from its slacks `ell`: interior
/// (all positive) or exterior (signed).
fn interior<T: Field>(
    location: Location,
    ell: &[T],
    terms: &Terms<T>,
    opts: &Options,
    face: Vec<usize>,
) -> Coordinates<T> {
    let (w, mu) = terms.weights(ell);
    let total = w.iter().fold(T::zero(), |s, x| s.add(x));
    let coordinates: Vec<T> = w.iter().map(|x| x.div(&total)).collect();
    let ray_coordinates = mu.iter().map(|x| x.div(&total)).collect();
    let gradients = opts.gradient.then(|| {
        let gw = terms.weight_gradients(ell);
        let d = terms.dim;
        let mut gtot = vec![T::zero(); d];
        for g in &gw {
            for (s, x) in gtot.iter_mut().zip(g) {
                s.add_assign(x);
            }
        }
        gw.iter()
            .zip(&coordinates)
            .map(|(g, b)| {
                g.iter()
                    .zip(&gtot)
                    .map(|(gi, ti)| gi.sub(&b.mul(ti)).div(&total))
                    .collect()
            })
            .collect()
    });
    Coordinates {
        location,
        weights: w,
        ray_weights: mu,
        coordinates,
        ray_coordinates,
        gradients,
        face,
    }
}

/// The final rounding of the `f64` path: every number to the nearest `f64`, refused when a
/// non-zero value would not be a normal `f64`, or when the largest gradient component would
/// overflow or be below `2^-969` (see [`Wachspress::coordinates_f64`]).
///
/// Generic so that the fast path (`T = f64`) and the `WideF64` route make the same decisions
/// on the same values.
fn narrow<T: Scalar>(c: Coordinates<T>) -> Result<Coordinates<f64>, CoordError> {
    // by value, so that for `T = f64` the vectors are converted in place
    let values = |v: Vec<T>, what: &'static str| -> Result<Vec<f64>, CoordError> {
        v.into_iter()
            .map(|x| {
                if x.is_zero() {
                    return Ok(0.0);
                }
                let f = x.to_f64();
                if f.is_normal() {
                    Ok(f)
                } else {
                    Err(CoordError::NotRepresentableInF64(what))
                }
            })
            .collect()
    };
    let gradients = match c.gradients {
        None => None,
        Some(g) => {
            let mut largest = T::zero();
            for x in g.iter().flatten() {
                let a = x.abs();
                // NaN (never produced from finite data) makes the check below fail
                if a.partial_cmp(&largest) != Some(Ordering::Less) {
                    largest = a;
                }
            }
            let top = largest.to_f64();
            let floor = f64::MIN_POSITIVE * 2f64.powi(53); // 2^-969
            let in_range = top.is_finite() && top >= floor;
            if !largest.is_zero() && !in_range {
                return Err(CoordError::NotRepresentableInF64(
                    "largest gradient component",
                ));
            }
            Some(
                g.into_iter()
                    .map(|v| v.into_iter().map(|x| x.to_f64()).collect())
                    .collect(),
            )
        }
    };
    Ok(Coordinates {
        location: c.location,
        weights: values(c.weights, "weight")?,
        ray_weights: values(c.ray_weights, "ray weight")?,
        coordinates: values(c.coordinates, "coordinate")?,
        ray_coordinates: values(c.ray_coordinates, "ray coordinate")?,
        gradients,
        face: c.face,
    })
}

/// The fast path of [`Wachspress::coordinates_f64`]: the closed form evaluated by the same
/// generic code in plain `f64`, taken only where it provably gives the values of the
/// `WideF64` route bit for bit (see [`Fast::in_range`]).
#[derive(Clone, Debug)]
struct Fast {
    /// The `WideF64` terms as `f64` (exact: every non-zero normal entry and coefficient is a
    /// normal `f64`; the right-hand sides `b` are never used by the closed form).
    terms: Terms<f64>,
    /// The non-zero closed-form coefficients of every vertex and ray.
    coef: Span,
    /// The non-zero entries of the facet normals.
    normal: Span,
    /// The largest number of terms of one vertex or ray.
    max_terms: u64,
    /// The number of vertices.
    vertices: u64,
}

impl Fast {
    fn new(float: &Terms<WideF64>) -> Option<Fast> {
        let coefs = float.vertex_terms.iter().chain(&float.ray_terms).flatten();
        let coef = Span::of(coefs.map(|t| &t.coef))?;
        let normal = Span::of(float.a.iter().flatten())?;
        let max_terms = float
            .vertex_terms
            .iter()
            .chain(&float.ray_terms)
            .map(Vec::len)
            .max()
            .unwrap_or(0) as u64;
        Some(Fast {
            terms: float.convert_to_f64(),
            coef,
            normal,
            max_terms,
            vertices: float.vertex_terms.len() as u64,
        })
    }

    /// `true` if, with every slack in `ell` (non-zero), every intermediate value of
    /// [`interior`] (weights, and gradients if asked for) is provably 0 or between
    /// `2^-1022` and `2^1023` in magnitude, exactly and after rounding.
    ///
    /// Why that makes plain `f64` and `WideF64` agree bit for bit: both round every
    /// operation to nearest with 53 bits, and IEEE `f64` differs from the unbounded
    /// exponent only outside that range (overflow, or gradual underflow below `2^-1022`).
    /// The generic code performs the same operations in the same order on the same values
    /// (the `f64` data are the `WideF64` data, exactly), so by induction every
    /// intermediate value, and every result, is the same number. Zeros arise only exactly
    /// (a sum that cancels, a product with a zero normal entry) and have the same sign in
    /// both: the accumulators start at `+0` and never become `−0`, and `WideF64` follows
    /// IEEE signs in products and quotients. The ranges are bounded by [`Span`]s:
    /// products and quotients by the exponents of their operands; sums, whose terms may
    /// cancel, by the grid `2^unit · Z` that all their terms lie on (a non-zero sum is at
    /// least `2^unit`, and rounding to 53 bits keeps a value on the grid).
    fn in_range(&self, ell: Span, gradient: bool) -> bool {
        let d = self.terms.dim as i64;
        // Π ℓ_f over 1 ≤ k ≤ d slacks, each step a product
        let den = Span::product(
            ell.lo.min(ell.lo.saturating_mul(d)),
            ell.hi.max(ell.hi.saturating_mul(d)),
        );
        let q = self.coef.div(den); // coef / Π ℓ
        let w = q.sum(self.max_terms); // weights, ray weights
        let total = w.sum(self.vertices); // Σ w
        let b = w.div(total); // coordinates, ray coordinates
        let weights = [ell, den, q, w, total, b].iter().all(Span::fits);
        if !gradient || !weights {
            return weights;
        }
        let s = q.div(ell); // (coef / Π ℓ) / ℓ_f
        let sa = s.mul(self.normal); // … · a_fk
        let g = sa.sum(self.max_terms.saturating_mul(self.terms.dim as u64)); // ∇w_i
        let gt = g.sum(self.vertices); // Σ ∇w_i
        let bt = b.mul(gt); // b_i Σ ∇w
        let diff = g.join(bt); // ∇w_i − b_i Σ ∇w
        let grad = diff.div(total); // ∇b_i
        [s, sa, g, gt, bt, diff, grad].iter().all(Span::fits)
    }

    /// The closed form in plain `f64` from the rounded slacks, or `None` when the fast path
    /// is not provably equal to the `WideF64` route (then the caller takes that route).
    fn interior<Q: ExactScalar>(
        &self,
        location: Location,
        ell: &[Q],
        opts: &Options,
        face: Vec<usize>,
    ) -> Option<Coordinates<f64>> {
        // the slacks rounded once, as the `WideF64` route rounds them (`to_f64` is exact
        // when the exponent is in the normal range, which `Span::exponents` checks)
        let ell: Vec<f64> = ell
            .iter()
            .map(|q| WideF64::from_exact(q).to_f64())
            .collect();
        self.interior_rounded(location, ell, opts, face)
    }

    /// [`Fast::interior`] from non-zero slacks already rounded to `f64` (as the `WideF64`
    /// route rounds them; a slack that is not a normal `f64` refuses the fast path).
    fn interior_rounded(
        &self,
        location: Location,
        ell: Vec<f64>,
        opts: &Options,
        face: Vec<usize>,
    ) -> Option<Coordinates<f64>> {
        let (mut lo, mut hi) = (i64::MAX, i64::MIN);
        for &l in &ell {
            // every slack is non-zero here: one that rounded to a subnormal number, to 0
            // or to ±∞ has an exponent out of the normal range, refused as before
            if !l.is_normal() {
                return None;
            }
            let e = WideF64::from_f64(l)?.exponent();
            lo = lo.min(e);
            hi = hi.max(e);
        }
        let span = Span::exponents(lo, hi)?;
        if !self.in_range(span, opts.gradient) {
            return None;
        }
        let c = interior(location, &ell, &self.terms, opts, face);
        // a zero Σ w (possible outside only) divides by 0: then an infinite or NaN
        // coordinate, and the `WideF64` route decides
        c.coordinates.iter().all(|x| x.is_finite()).then_some(c)
    }
}

/// Bounds on a set of values: each is 0, or `2^lo ≤ |v| ≤ 2^hi` and `v ∈ 2^unit · Z`.
#[derive(Clone, Copy, Debug)]
struct Span {
    lo: i64,
    hi: i64,
    unit: i64,
}

impl Span {
    /// The values of a product or quotient with `2^lo ≤ |v| ≤ 2^hi`: rounding to 53 bits is
    /// monotone and keeps powers of two, and a 53-bit number of magnitude at least `2^lo`
    /// lies on `2^(lo − 52) · Z`.
    fn product(lo: i64, hi: i64) -> Span {
        Span {
            lo,
            hi,
            unit: lo.saturating_sub(52),
        }
    }

    /// The span of the non-zero values, `None` if there are none or one is not a normal
    /// `f64` (exponent outside `−1022..=1023`).
    fn of<'a>(xs: impl Iterator<Item = &'a WideF64>) -> Option<Span> {
        let (mut lo, mut hi) = (i64::MAX, i64::MIN);
        for x in xs {
            if !x.is_zero() {
                let e = x.exponent();
                lo = lo.min(e);
                hi = hi.max(e);
            }
        }
        Span::exponents(lo, hi)
    }

    /// The span of values with binary exponents `lo..=hi` (see [`WideF64::exponent`]),
    /// `None` unless both are normal exponents of `f64` (`−1022..=1023`; an empty set has
    /// `lo > hi` out of that range).
    fn exponents(lo: i64, hi: i64) -> Option<Span> {
        ((-1022..=1023).contains(&lo) && (-1022..=1023).contains(&hi))
            .then(|| Span::product(lo, hi.saturating_add(1)))
    }

    fn mul(self, o: Span) -> Span {
        Span::product(self.lo.saturating_add(o.lo), self.hi.saturating_add(o.hi))
    }

    /// `self / o`, `o` non-zero.
    fn div(self, o: Span) -> Span {
        Span::product(self.lo.saturating_sub(o.hi), self.hi.saturating_sub(o.lo))
    }

    /// Every partial sum of at most `k` values of `self`, from 0: on the grid of `self`
    /// (the exact sum of two grid points is one, and so is its rounding: above
    /// `2^(unit + 52)` the spacing of 53-bit numbers is a multiple of `2^unit`, below it
    /// the sum is exact), so at least `2^unit` if non-zero; at most `k 2^hi (1 + 2^-53)^k
    /// ≤ 2^(hi + ⌈log2 k⌉ + 1)`.
    fn sum(self, k: u64) -> Span {
        let log = i64::from(64 - k.saturating_sub(1).leading_zeros());
        Span {
            lo: self.unit,
            hi: self.hi.saturating_add(log).saturating_add(1),
            unit: self.unit,
        }
    }

    /// `a ± b` for `a` in `self` and `b` in `o`.
    fn join(self, o: Span) -> Span {
        let unit = self.unit.min(o.unit);
        Span {
            lo: unit,
            hi: self.hi.max(o.hi).saturating_add(1),
            unit,
        }
    }

    /// Within the normal range of `f64`, with room for the rounding: `2^-1022 ≤ |v| ≤
    /// 2^1023`.
    fn fits(&self) -> bool {
        self.lo >= -1022 && self.hi <= 1023
    }
}
