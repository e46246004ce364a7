//! Integer evaluation of Warren's closed form (MATH.md, "Fast exact evaluation"): the exact
//! route of [`Wachspress::coordinates`](super::Wachspress::coordinates) off every facet
//! hyperplane.
//!
//! Per polytope, each facet `a_f·y ≤ b_f` is scaled by the least `D_f > 0` that makes it an
//! integer row `(A_f, B_f) = D_f (a_f, b_f)`, and every closed-form coefficient `c_S` (a
//! simplex `S` of a vertex or a ray) becomes an integer `K_S = c_S Π_{f∈S} D_f · den` over
//! one common denominator `den` (one for all vertices, one per ray).
//!
//! Per point, `x = X/q` with integer `X` and the least common `q > 0`; the integer slacks
//! `L_f = q B_f − A_f·X` satisfy `ℓ_f = L_f / (q D_f)`, so with `F_g` the facets of a vertex
//! or ray `g`, `D_g = Π_{f∈F_g} L_f`, `N_g = Σ_S K_S Π_{f∈F_g∖S} L_f` and
//! `C_g = Π_{f∉F_g} L_f`, `M_i = N_i C_i` (`Δ = Π_f L_f = D_g C_g`):
//!
//! - `w_i = q^d N_i / (den D_i)` and `μ_j = q^(d−1) N_j / (den_j D_j)`, each reduced once
//!   (small: the slacks of one vertex or ray);
//! - `1/W = den Δ / (q^d Σ_k M_k)`, reduced once per point (the one big reduction: `Σ w` is
//!   the canonical function `adjoint / Π ℓ_f`, whose denominator is all of `Δ`);
//! - `b_i = w_i · (1/W)`, `c_j = μ_j · (1/W)`: products of two reduced fractions, which
//!   cancel crosswise (each gcd pairs a big integer with a small one of one vertex);
//! - `∇b_i = b_i (∇w_i / w_i − ∇W / W)` with `∇w_i / w_i = q G_i / (N_i D_i)` per vertex,
//!   `G_i = Σ_{f∈F_i} (Σ_{S∋f} K_S Π_{F_i∖S} L) (D_i / L_f) A_f`, and
//!   `∇W / W = q Σ_k H_k / (Δ Σ_k M_k)`, `H_k = G_k C_k²`, reduced once per component and
//!   point (from `∇w_i = Σ_S (c_S / Π_S ℓ) Σ_{f∈S} a_f / ℓ_f` and `a_f / ℓ_f = q A_f / L_f`);
//!   where `w_i = 0` (outside only), `∇b_i = ∇w_i / W`.
//!
//! Polygons have a shorter route ([`ExactRoute::Polygon`], interior points without
//! gradients): one simplex per vertex, so `b_i = M_i / Σ_k M_k` directly, in `i128`, each
//! coordinate reduced by one machine gcd; on overflow (or outside, or with gradients) the
//! general route below runs.
//!
//! The integers are accumulated without any reduction, first in `i128` with checked
//! operations (the common case on small data); the first overflow sends the point to the
//! backend's big integers, which cannot overflow. Denominators are per vertex the product of
//! its own slacks; the product of all slacks appears only in `1/W` and `∇W / W`, which have
//! it.

use super::{Terms, Wachspress};
use crate::coordinates::{Coordinates, Location, Options};
use crate::scalar::gcd_u64;
use crate::scalar::{ExactInt, ExactScalar};
use crate::wide::{Wide, WideRatios};
use std::cmp::Ordering;

#[path = "wide2d.rs"]
mod wide2d;

/// Which route [`Wachspress::coordinates`](super::Wachspress::coordinates) took at a
/// point (for tests and benchmarks).
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExactRoute {
    /// The integer closed form in `i128` (no overflow).
    I128,
    /// The polygon route: the 2D closed form in `i128` at an interior point without
    /// gradients, `b_i = M_i / Σ M` with `M_i = K_i Π_{f ∉ F_i} L_f`, each coordinate one
    /// reduction of machine integers.
    Polygon,
    /// The integer closed form in the backend's big integers (an `i128` overflowed, or
    /// the data do not fit in `i128`).
    Big,
    /// The generic rational route: at a vertex, on the boundary, on a facet hyperplane, or
    /// outside without [`Options::extend`] (where it reports the error).
    Generic,
}

/// Integer arithmetic that may refuse (overflow): `i128` with checked operations, or a
/// backend's big integers (never refused).
trait Word<Q: ExactScalar>: Clone + Sized {
    /// `true` for machine words (products are cheap, divisions dear).
    const MACHINE: bool;
    fn zero() -> Self;
    fn one() -> Self;
    fn add(&self, o: &Self) -> Option<Self>;
    fn sub(&self, o: &Self) -> Option<Self>;
    fn mul(&self, o: &Self) -> Option<Self>;
    /// `self / o`, `o` a non-zero divisor of `self`.
    fn div_exact(&self, o: &Self) -> Option<Self>;
    fn gcd(&self, o: &Self) -> Self;
    fn sign(&self) -> Ordering;
    /// The rational `n / d` (`d ≠ 0`) in lowest terms.
    fn ratio(n: &Self, d: &Self) -> Q;
    /// Numerator and denominator of `x` in lowest terms.
    fn parts(x: &Q) -> Option<(Self, Self)>;
}

impl<Q: ExactScalar> Word<Q> for i128 {
    const MACHINE: bool = true;
    fn zero() -> Self {
        0
    }
    fn one() -> Self {
        1
    }
    fn add(&self, o: &Self) -> Option<Self> {
        self.checked_add(*o)
    }
    fn sub(&self, o: &Self) -> Option<Self> {
        self.checked_sub(*o)
    }
    fn mul(&self, o: &Self) -> Option<Self> {
        // the product of two values of 64 bits never overflows, and is much cheaper than
        // the general checked product
        match (i64::try_from(*self), i64::try_from(*o)) {
            (Ok(a), Ok(b)) => Some(i128::from(a) * i128::from(b)),
            _ => self.checked_mul(*o),
        }
    }
    fn div_exact(&self, o: &Self) -> Option<Self> {
        self.checked_div(*o)
    }
    fn gcd(&self, o: &Self) -> Self {
        // binary gcd on the magnitudes; the callers' values are never i128::MIN in
        // magnitude (they are at most 2^127 − 1 in absolute value, or the operation that
        // made them overflowed)
        crate::scalar::gcd_u128(self.unsigned_abs(), o.unsigned_abs()) as i128
    }
    fn sign(&self) -> Ordering {
        self.cmp(&0)
    }
    fn ratio(n: &Self, d: &Self) -> Q {
        Q::from_i128_ratio(*n, *d)
    }
    fn parts(x: &Q) -> Option<(Self, Self)> {
        x.to_i128_ratio()
    }
}

/// A backend's big integer as a [`Word`].
struct Big<Q: ExactScalar>(Q::Int);

impl<Q: ExactScalar> Clone for Big<Q> {
    fn clone(&self) -> Self {
        Big(self.0.clone())
    }
}

impl<Q: ExactScalar> Word<Q> for Big<Q> {
    const MACHINE: bool = false;
    fn zero() -> Self {
        Big(Q::Int::zero())
    }
    fn one() -> Self {
        Big(Q::Int::one())
    }
    fn add(&self, o: &Self) -> Option<Self> {
        Some(Big(self.0.add(&o.0)))
    }
    fn sub(&self, o: &Self) -> Option<Self> {
        Some(Big(self.0.sub(&o.0)))
    }
    fn mul(&self, o: &Self) -> Option<Self> {
        Some(Big(self.0.mul(&o.0)))
    }
    fn div_exact(&self, o: &Self) -> Option<Self> {
        Some(Big(self.0.div_exact(&o.0)))
    }
    fn gcd(&self, o: &Self) -> Self {
        Big(self.0.gcd(&o.0))
    }
    fn sign(&self) -> Ordering {
        self.0.sign()
    }
    fn ratio(n: &Self, d: &Self) -> Q {
        Q::from_ints(&n.0, &d.0)
    }
    fn parts(x: &Q) -> Option<(Self, Self)> {
        Some((Big(x.numer()), Big(x.denom())))
    }
}

/// One simplex of a vertex or a ray: `K_S` and the facets of the group not in `S`.
#[derive(Clone, Debug)]
struct Simplex<W> {
    coef: W,
    /// `S` itself (for gradients).
    facets: Vec<usize>,
    /// `F_g ∖ S`.
    outside: Vec<usize>,
}

/// The simplices of one vertex or ray over the facets `F_g` they use.
#[derive(Clone, Debug)]
struct Group<W> {
    /// `F_g`, ascending.
    facets: Vec<usize>,
    /// The facets of `P` not in `F_g`.
    others: Vec<usize>,
    simplices: Vec<Simplex<W>>,
    /// The common denominator of the group's `K_S` (`den`, or `den_j` for a ray).
    den: W,
}

/// The integer closed form in one integer type.
#[derive(Clone, Debug)]
struct IntTerms<W> {
    dim: usize,
    a: Vec<Vec<W>>,
    b: Vec<W>,
    vertices: Vec<Group<W>>,
    rays: Vec<Group<W>>,
}

impl<W> IntTerms<W> {
    fn try_map<V>(&self, f: &impl Fn(&W) -> Option<V>) -> Option<IntTerms<V>> {
        let groups = |gs: &[Group<W>]| -> Option<Vec<Group<V>>> {
            gs.iter()
                .map(|g| {
                    Some(Group {
                        facets: g.facets.clone(),
                        others: g.others.clone(),
                        simplices: g
                            .simplices
                            .iter()
                            .map(|s| {
                                Some(Simplex {
                                    coef: f(&s.coef)?,
                                    facets: s.facets.clone(),
                                    outside: s.outside.clone(),
                                })
                            })
                            .collect::<Option<_>>()?,
                        den: f(&g.den)?,
                    })
                })
                .collect()
        };
        Some(IntTerms {
            dim: self.dim,
            a: self
                .a
                .iter()
                .map(|r| r.iter().map(f).collect::<Option<_>>())
                .collect::<Option<_>>()?,
            b: self.b.iter().map(f).collect::<Option<_>>()?,
            vertices: groups(&self.vertices)?,
            rays: groups(&self.rays)?,
        })
    }
}

/// The integer data of the exact route, in big integers and (when everything fits) `i128`.
#[derive(Clone, Debug)]
pub(super) struct IntEval<Q: ExactScalar> {
    big: IntTerms<Big<Q>>,
    word: Option<IntTerms<i128>>,
    /// The polygon route's data, for a polygon whose data fit in `i128`.
    polygon: Option<Polygon>,
    /// The data of [`Wachspress::coordinates_ratios`], for a bounded polytope whose data
    /// fit (see [`RatioRoute::new`]).
    ratios: Option<RatioRoute>,
    /// The data of [`Wachspress::coordinates_fixed`] (see [`WideRoute::new`]).
    wide: Option<WideRoute>,
}

/// A polygon's integer data for [`ExactRoute::Polygon`]: per edge `f` its row
/// `(A_f, B_f)`, per vertex `i` its two edges `F_i`, `K_i` (the one simplex of a polygon's
/// vertex: its dual facet is a segment) and the edges not at it; `den` the common
/// denominator. With `M_i = K_i C_i = K_i Π_{f ∉ F_i} L_f`, `w_i = q² K_i / (den D_i)` and
/// `b_i = w_i / Σ_k w_k = M_i / Σ_k M_k` (multiply numerator and denominator by
/// `den Δ / q²`, `Δ = D_i C_i`), so each coordinate is one fraction of machine integers,
/// reduced once, and the big product `Δ` never appears.
#[derive(Clone, Debug)]
struct Polygon {
    rows: Vec<([i128; 2], i128)>,
    vertices: Vec<PolygonVertex>,
    den: i128,
}

/// One vertex of [`Polygon`].
#[derive(Clone, Debug)]
struct PolygonVertex {
    edges: [usize; 2],
    coef: i128,
    others: Vec<usize>,
}

impl Polygon {
    /// The polygon route's data from the `i128` closed form, or `None` unless it is a
    /// polygon's (dimension 2, no rays, two edges and one simplex per vertex).
    fn new(t: &IntTerms<i128>) -> Option<Polygon> {
        if t.dim != 2 || !t.rays.is_empty() || t.vertices.is_empty() {
            return None;
        }
        let vertices = t
            .vertices
            .iter()
            .map(|g| match (g.facets.as_slice(), g.simplices.as_slice()) {
                (&[e, f], [s]) if s.outside.is_empty() => Some(PolygonVertex {
                    edges: [e, f],
                    coef: s.coef,
                    others: g.others.clone(),
                }),
                _ => None,
            })
            .collect::<Option<Vec<_>>>()?;
        Some(Polygon {
            rows: t
                .a
                .iter()
                .zip(&t.b)
                .map(|(a, &b)| ([a[0], a[1]], b))
                .collect(),
            vertices,
            den: t.vertices[0].den,
        })
    }

    /// The coordinates at `x` (two coordinates) by the polygon route; `None` when it does
    /// not apply (a slack is not positive: the other routes decide) or an `i128`
    /// operation overflows.
    fn eval<Q: ExactScalar>(&self, x: &[Q]) -> Option<Coordinates<Q>> {
        let (n0, d0) = x[0].to_i128_ratio()?;
        let (n1, d1) = x[1].to_i128_ratio()?;
        // x = X / q, q = lcm(d0, d1)
        let g = <i128 as Word<Q>>::gcd(&d0, &d1);
        let m0 = d1 / g;
        let q = d0.checked_mul(m0)?;
        let x0 = n0.checked_mul(m0)?;
        let x1 = n1.checked_mul(d0 / g)?;
        let mut ell = Vec::with_capacity(self.rows.len());
        for ([a0, a1], b) in &self.rows {
            let l = q
                .checked_mul(*b)?
                .checked_sub(a0.checked_mul(x0)?)?
                .checked_sub(a1.checked_mul(x1)?)?;
            if l <= 0 {
                return None;
            }
            ell.push(l);
        }
        // the integers first (an overflow declines before any rational is built)
        let q2 = q.checked_mul(q)?;
        let mut w = Vec::with_capacity(self.vertices.len());
        let mut m = Vec::with_capacity(self.vertices.len());
        let mut total: i128 = 0;
        for v in &self.vertices {
            let dv = ell[v.edges[0]].checked_mul(ell[v.edges[1]])?;
            w.push((q2.checked_mul(v.coef)?, self.den.checked_mul(dv)?));
            let mut mi = v.coef;
            for &f in &v.others {
                mi = mi.checked_mul(ell[f])?;
            }
            total = total.checked_add(mi)?;
            m.push(mi);
        }
        let weights = w.iter().map(|&(n, d)| Q::from_i128_ratio(n, d)).collect();
        // every term is positive inside, so 0 < M_i ≤ Σ M; each b_i = M_i / Σ M reduced
        // once: by the backend alone when Σ M fits in 64 bits (its machine-word gcd), else
        // first by a gcd of machine integers (so the backend gets small values)
        let small = u64::try_from(total).is_ok();
        let coordinates = m
            .iter()
            .map(|&mi| {
                if small {
                    Q::from_i128_ratio(mi, total)
                } else {
                    let g = <i128 as Word<Q>>::gcd(&mi, &total);
                    Q::from_i128_ratio(mi / g, total / g)
                }
            })
            .collect();
        Some(Coordinates {
            location: Location::Interior,
            weights,
            ray_weights: Vec::new(),
            coordinates,
            ray_coordinates: Vec::new(),
            gradients: None,
            face: (0..self.vertices.len()).collect(),
        })
    }
}

impl<Q: ExactScalar> std::fmt::Debug for Big<Q> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

fn lcm<I: ExactInt>(a: &I, b: &I) -> I {
    a.mul(&b.div_exact(&a.gcd(b)))
}

/// The integer groups of one list of closed-form term lists, over the common denominator
/// `den` of all their `c_S Π_{f∈S} D_f` if `shared`, else one per group.
fn groups<Q: ExactScalar>(
    terms: &[Vec<super::Term<Q>>],
    scale: &[Q::Int],
    nfacets: usize,
    shared: bool,
) -> Vec<Group<Big<Q>>> {
    let scaled: Vec<Vec<Q>> = terms
        .iter()
        .map(|ts| {
            ts.iter()
                .map(|t| {
                    t.facets
                        .iter()
                        .fold(t.coef.clone(), |c, &f| c.mul(&Q::from_int(&scale[f])))
                })
                .collect()
        })
        .collect();
    let den_of = |cs: &[Q]| cs.iter().fold(Q::Int::one(), |l, c| lcm(&l, &c.denom()));
    let common = shared.then(|| {
        scaled
            .iter()
            .fold(Q::Int::one(), |l, cs| lcm(&l, &den_of(cs)))
    });
    terms
        .iter()
        .zip(&scaled)
        .map(|(ts, cs)| {
            let den = common.clone().unwrap_or_else(|| den_of(cs));
            let mut facets: Vec<usize> = ts.iter().flat_map(|t| t.facets.clone()).collect();
            facets.sort_unstable();
            facets.dedup();
            let others = (0..nfacets)
                .filter(|f| facets.binary_search(f).is_err())
                .collect();
            let simplices = ts
                .iter()
                .zip(cs)
                .map(|(t, c)| Simplex {
                    coef: Big(c.mul(&Q::from_int(&den)).numer()),
                    facets: t.facets.clone(),
                    outside: facets
                        .iter()
                        .copied()
                        .filter(|f| !t.facets.contains(f))
                        .collect(),
                })
                .collect();
            Group {
                facets,
                others,
                simplices,
                den: Big(den),
            }
        })
        .collect()
}

/// The most facet indices the integer data of one polytope may hold (about 8 MB of them):
/// beyond, [`IntEval::new`] declines and the generic route evaluates every point.
pub(super) const MAX_INT_ENTRIES: usize = 1 << 20;

impl<Q: ExactScalar> IntEval<Q> {
    /// The integer data of the closed form `t`, or `None` when it would hold more than
    /// [`MAX_INT_ENTRIES`] facet indices (then every point takes the generic route: the
    /// integer data keeps, per simplex, the facets of its vertex that are not in it, which
    /// for polytopes with many facets per vertex, such as the cyclic polytope C(30,6) with
    /// 374 840 simplices, would take gigabytes).
    pub(super) fn new(t: &Terms<Q>) -> Option<IntEval<Q>> {
        let m = t.a.len();
        let entries = |groups: &[Vec<super::Term<Q>>]| -> usize {
            groups
                .iter()
                .map(|ts| {
                    let mut fs: Vec<usize> = ts.iter().flat_map(|t| t.facets.clone()).collect();
                    fs.sort_unstable();
                    fs.dedup();
                    m + ts.len() * (fs.len() + t.dim)
                })
                .fold(0usize, usize::saturating_add)
        };
        if entries(&t.vertex_terms).saturating_add(entries(&t.ray_terms)) > MAX_INT_ENTRIES {
            return None;
        }
        // D_f: the least positive integer making (a_f, b_f) integral
        let scale: Vec<Q::Int> =
            t.a.iter()
                .zip(&t.b)
                .map(|(a, b)| {
                    a.iter()
                        .chain(std::iter::once(b))
                        .fold(Q::Int::one(), |l, x| lcm(&l, &x.denom()))
                })
                .collect();
        let int = |x: &Q, s: &Q::Int| Big(x.mul(&Q::from_int(s)).numer());
        let big = IntTerms {
            dim: t.dim,
            a: t.a
                .iter()
                .zip(&scale)
                .map(|(a, s)| a.iter().map(|x| int(x, s)).collect())
                .collect(),
            b: t.b.iter().zip(&scale).map(|(b, s)| int(b, s)).collect(),
            vertices: groups(&t.vertex_terms, &scale, m, true),
            rays: groups(&t.ray_terms, &scale, m, false),
        };
        let word = big.try_map(&|x: &Big<Q>| x.0.to_i128());
        let polygon = word.as_ref().and_then(Polygon::new);
        let ratios = word.as_ref().and_then(RatioRoute::new);
        let wide = word.as_ref().and_then(WideRoute::new);
        Some(IntEval {
            big,
            word,
            polygon,
            ratios,
            wide,
        })
    }
}

/// What the integer route found at a point.
pub(super) enum Found<Q> {
    /// The coordinates and the route.
    Done(Coordinates<Q>, ExactRoute),
    /// Outside with [`Options::extend`], off every facet hyperplane, and `Σ w = 0`.
    Pole,
    /// Not for this route (a slack is 0, or negative without [`Options::extend`]): the
    /// generic route decides.
    Generic,
}

impl<Q: ExactScalar> Wachspress<Q> {
    /// The integer route at `x` (of the right dimension).
    pub(super) fn coordinates_int(&self, x: &[Q], opts: &Options) -> Found<Q> {
        let Some(int) = &self.int else {
            return Found::Generic;
        };
        if let Some(poly) = int.polygon.as_ref().filter(|_| !opts.gradient) {
            if let Some(c) = poly.eval(x) {
                return Found::Done(c, ExactRoute::Polygon);
            }
        }
        if let Some(w) = &int.word {
            if let Some(f) = eval(w, x, opts) {
                return f.with(ExactRoute::I128);
            }
        }
        eval(&int.big, x, opts)
            .expect("big integers never overflow")
            .with(ExactRoute::Big)
    }
}

impl<Q> Found<Q> {
    fn with(self, route: ExactRoute) -> Found<Q> {
        match self {
            Found::Done(c, _) => Found::Done(c, route),
            f => f,
        }
    }
}

/// `Π_{f ∈ fs} ℓ_f`.
fn product<Q: ExactScalar, W: Word<Q>>(ell: &[W], fs: &[usize]) -> Option<W> {
    let mut p = W::one();
    for &f in fs {
        p = p.mul(&ell[f])?;
    }
    Some(p)
}

fn power<Q: ExactScalar, W: Word<Q>>(q: &W, k: usize) -> Option<W> {
    let mut p = W::one();
    for _ in 0..k {
        p = p.mul(q)?;
    }
    Some(p)
}

/// One vertex or ray at a point: `D_g`, `N_g`, `C_g` and the terms `K_S Π_{F_g∖S} L`.
struct Parts<W> {
    den: W,
    num: W,
    rest: W,
    terms: Vec<W>,
}

fn parts<Q: ExactScalar, W: Word<Q>>(
    g: &Group<W>,
    ell: &[W],
    with_rest: bool,
    divide: Option<&W>,
    keep_terms: bool,
) -> Option<Parts<W>> {
    let den = product(ell, &g.facets)?;
    let mut num = W::zero();
    let mut terms = Vec::with_capacity(if keep_terms { g.simplices.len() } else { 0 });
    for s in &g.simplices {
        let t = if s.outside.is_empty() {
            s.coef.clone()
        } else {
            s.coef.mul(&product(ell, &s.outside)?)?
        };
        num = num.add(&t)?;
        if keep_terms {
            terms.push(t);
        }
    }
    // C_g, for vertices only: Δ / D_g by one exact division when `divide` (big integers),
    // else a product
    let rest = match (with_rest, divide) {
        (false, _) => W::zero(),
        (true, Some(delta)) if g.others.len() > 2 => delta.div_exact(&den)?,
        (true, _) => product(ell, &g.others)?,
    };
    Some(Parts {
        den,
        num,
        rest,
        terms,
    })
}

/// `G_i = Σ_{f∈F_i} (Σ_{S∋f} K_S Π_{F_i∖S} L) (D_i / L_f) A_f` for one vertex, with `D_i / L_f`
/// by prefix and suffix products over `F_i`.
fn gradient_numerator<Q: ExactScalar, W: Word<Q>>(
    g: &Group<W>,
    v: &Parts<W>,
    ell: &[W],
    a: &[Vec<W>],
    d: usize,
) -> Option<Vec<W>> {
    let k = g.facets.len();
    let mut prefix = Vec::with_capacity(k + 1);
    prefix.push(W::one());
    for &f in &g.facets {
        let p = prefix.last().expect("non-empty").mul(&ell[f])?;
        prefix.push(p);
    }
    let mut coef = vec![W::zero(); k];
    for (s, term) in g.simplices.iter().zip(&v.terms) {
        for f in &s.facets {
            let pos = g.facets.binary_search(f).expect("S ⊂ F_g");
            coef[pos] = coef[pos].add(term)?;
        }
    }
    let mut gi = vec![W::zero(); d];
    let mut suffix = W::one();
    for pos in (0..k).rev() {
        let f = g.facets[pos];
        if coef[pos].sign() != Ordering::Equal {
            let e = prefix[pos].mul(&suffix)?.mul(&coef[pos])?;
            for (gk, ak) in gi.iter_mut().zip(&a[f]) {
                *gk = gk.add(&e.mul(ak)?)?;
            }
        }
        suffix = suffix.mul(&ell[f])?;
    }
    Some(gi)
}

/// The integer closed form at `x`; `None` on overflow (machine words only).
fn eval<Q: ExactScalar, W: Word<Q>>(t: &IntTerms<W>, x: &[Q], opts: &Options) -> Option<Found<Q>> {
    let d = t.dim;
    // x = X / q
    let mut num = Vec::with_capacity(d);
    let mut q = W::one();
    for xi in x {
        let (n, dn) = W::parts(xi)?;
        let g = q.gcd(&dn);
        q = q.mul(&dn.div_exact(&g)?)?;
        num.push((n, dn));
    }
    let big_x: Vec<W> = num
        .iter()
        .map(|(n, dn)| n.mul(&q.div_exact(dn)?))
        .collect::<Option<_>>()?;
    // L_f = q B_f − A_f·X
    let mut ell = Vec::with_capacity(t.a.len());
    let mut negative = false;
    for (a, b) in t.a.iter().zip(&t.b) {
        let mut s = q.mul(b)?;
        for (ai, xi) in a.iter().zip(&big_x) {
            s = s.sub(&ai.mul(xi)?)?;
        }
        match s.sign() {
            Ordering::Equal => return Some(Found::Generic),
            Ordering::Less => negative = true,
            Ordering::Greater => {}
        }
        ell.push(s);
    }
    if negative && !opts.extend {
        return Some(Found::Generic);
    }
    // Δ = Π_f L_f (the denominator of Σ w, with Σ M)
    let mut delta = W::one();
    for l in &ell {
        delta = delta.mul(l)?;
    }
    let divide = (!W::MACHINE).then_some(&delta);
    let vs: Vec<Parts<W>> = t
        .vertices
        .iter()
        .map(|g| parts(g, &ell, true, divide, opts.gradient))
        .collect::<Option<_>>()?;
    let mut total = W::zero();
    for v in &vs {
        total = total.add(&v.num.mul(&v.rest)?)?;
    }
    if total.sign() == Ordering::Equal {
        // only outside: inside every term is positive
        return Some(Found::Pole);
    }
    let qd = power(&q, d)?;
    let vden = t.vertices.first().map_or_else(W::one, |g| g.den.clone());
    // each weight reduced once; 1/W = den Δ / (q^d Σ M) reduced once, and every coordinate
    // the product of two reduced fractions (which cancels crosswise, so the big integers
    // of Δ and Σ M meet only the small ones of one vertex)
    let weights = vs
        .iter()
        .map(|v| Some(W::ratio(&qd.mul(&v.num)?, &vden.mul(&v.den)?)))
        .collect::<Option<Vec<Q>>>()?;
    let w_inv = W::ratio(&vden.mul(&delta)?, &qd.mul(&total)?);
    let coordinates: Vec<Q> = weights.iter().map(|w| w.mul(&w_inv)).collect();
    let mut ray_weights = Vec::with_capacity(t.rays.len());
    if !t.rays.is_empty() {
        let qd1 = power(&q, d - 1)?;
        for g in &t.rays {
            let r = parts(g, &ell, false, None, false)?;
            ray_weights.push(W::ratio(&qd1.mul(&r.num)?, &g.den.mul(&r.den)?));
        }
    }
    let ray_coordinates = ray_weights.iter().map(|m| m.mul(&w_inv)).collect();
    let gradients = if opts.gradient {
        // ∇b_i = b_i (∇w_i / w_i − ∇W / W), with ∇w_i / w_i = q G_i / (N_i D_i) per vertex and
        // ∇W / W = q Σ H / (Δ Σ M) reduced once per component (H_i = G_i C_i²)
        let mut gs = Vec::with_capacity(vs.len());
        let mut sum_h = vec![W::zero(); d];
        for (g, v) in t.vertices.iter().zip(&vs) {
            let gi = gradient_numerator(g, v, &ell, &t.a, d)?;
            let c2 = v.rest.mul(&v.rest)?;
            for (sk, gk) in sum_h.iter_mut().zip(&gi) {
                *sk = sk.add(&gk.mul(&c2)?)?;
            }
            gs.push(gi);
        }
        let dm = delta.mul(&total)?;
        let sigma = sum_h
            .iter()
            .map(|sk| Some(W::ratio(&q.mul(sk)?, &dm)))
            .collect::<Option<Vec<Q>>>()?;
        let qd1 = qd.mul(&q)?;
        let mut grads = Vec::with_capacity(vs.len());
        for ((gi, v), b) in gs.iter().zip(&vs).zip(&coordinates) {
            let row = if v.num.sign() == Ordering::Equal {
                // w_i = 0 (outside only): ∇b_i = ∇w_i / W, ∇w_i = q^(d+1) G_i / (den D_i²)
                let dd = vden.mul(&v.den)?.mul(&v.den)?;
                gi.iter()
                    .map(|gk| Some(W::ratio(&qd1.mul(gk)?, &dd).mul(&w_inv)))
                    .collect::<Option<Vec<Q>>>()?
            } else {
                let nd = v.num.mul(&v.den)?;
                gi.iter()
                    .zip(&sigma)
                    .map(|(gk, sk)| Some(b.mul(&W::ratio(&q.mul(gk)?, &nd).sub(sk))))
                    .collect::<Option<Vec<Q>>>()?
            };
            grads.push(row);
        }
        Some(grads)
    } else {
        None
    };
    Some(Found::Done(
        Coordinates {
            location: if negative {
                Location::Exterior
            } else {
                Location::Interior
            },
            weights,
            ray_weights,
            coordinates,
            ray_coordinates,
            gradients,
            face: (0..t.vertices.len()).collect(),
        },
        ExactRoute::Generic,
    ))
}

/// A non-negative rational `numer / denom` of machine integers in lowest terms
/// (`denom > 0`; `denom = 1` for an integer): one coordinate of
/// [`Wachspress::coordinates_ratios`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Ratio128 {
    /// The numerator.
    pub numer: u128,
    /// The denominator (positive).
    pub denom: u128,
}

impl Ratio128 {
    /// `0 = 0/1` (the coordinate of a redundant input row).
    pub const ZERO: Ratio128 = Ratio128 { numer: 0, denom: 1 };

    /// The same number in an exact rational type.
    pub fn to_exact<Q: ExactScalar>(&self) -> Q {
        let int = |x: u128| {
            let hi = Q::Int::from_i128((x >> 64) as i128);
            let lo = Q::Int::from_i128(i128::from(x as u64));
            hi.mul(&Q::Int::from_i128(1 << 64)).add(&lo)
        };
        Q::from_ints(&int(self.numer), &int(self.denom))
    }
}

/// The most facets, vertices and the largest dimension [`Wachspress::coordinates_ratios`]
/// takes (its per-point data but the result lives on the stack).
const RATIO_MAX_FACETS: usize = 64;
const RATIO_MAX_VERTICES: usize = 256;
const RATIO_MAX_DIM: usize = 16;

/// Slacks below this bound are factored by [`factor_table`]; a larger slack declines the
/// route. At most 6 distinct primes divide a number below `2^16` (`2·3·5·7·11·13·17 > 2^16`).
const SLACK_LIMIT: u64 = 1 << 16;
const MAX_SLACK_PRIMES: usize = 6;

/// The most distinct primes of the slacks at one point the route keeps, and the most of
/// them that divide `Σ M` (beyond, it declines).
const MAX_POINT_PRIMES: usize = 96;
const MAX_SHARED_PRIMES: usize = 16;
/// The slots of the set of primes seen at one point (more than twice
/// [`MAX_POINT_PRIMES`], so that probing stays short).
const PRIME_SLOTS: usize = 256;

/// `x = X / q` with `q > 0` the least common denominator of `x`'s coordinates (at most
/// [`RATIO_MAX_DIM`] of them) and `X` integer, in `i128`; `None` on overflow or in a
/// higher dimension.
fn integer_point<Q: ExactScalar>(x: &[Q]) -> Option<([i128; RATIO_MAX_DIM], i128)> {
    if x.len() > RATIO_MAX_DIM {
        return None;
    }
    let mut parts = [(0i128, 1i128); RATIO_MAX_DIM];
    let mut q: i128 = 1;
    for (slot, xk) in parts.iter_mut().zip(x) {
        let (n, dn) = xk.to_i128_ratio()?;
        if dn != q {
            // (denominators are positive)
            let g = crate::scalar::gcd_u128(q.unsigned_abs(), dn.unsigned_abs()) as i128;
            q = q.checked_mul(quotient(dn, g))?;
        }
        *slot = (n, dn);
    }
    let mut big_x = [0i128; RATIO_MAX_DIM];
    for (xk, &(n, dn)) in big_x.iter_mut().zip(&parts[..x.len()]) {
        *xk = if dn == q {
            n
        } else {
            n.checked_mul(quotient(q, dn))?
        };
    }
    Some((big_x, q))
}

/// `a / b` for `a, b > 0`: a `u64` division when both fit (an `i128` division is a
/// library call, `__divti3`).
fn quotient(a: i128, b: i128) -> i128 {
    match (u64::try_from(a), u64::try_from(b)) {
        (Ok(a), Ok(b)) => i128::from(a / b),
        _ => a / b,
    }
}

/// For `2 ≤ n < SLACK_LIMIT`, the smallest prime factor `p` of `n` in the low 16 bits and
/// `n / p` in the high 16 bits (a sieve, built on first use: 256 KiB).
fn factor_table() -> &'static [u32] {
    static TABLE: std::sync::OnceLock<Vec<u32>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let n = SLACK_LIMIT as usize;
        let mut spf = vec![0u32; n];
        for i in 2..n {
            if spf[i] == 0 {
                for j in (i..n).step_by(i) {
                    if spf[j] == 0 {
                        spf[j] = i as u32;
                    }
                }
            }
        }
        spf.iter()
            .enumerate()
            .map(|(i, &p)| if i < 2 { 0 } else { p | ((i as u32 / p) << 16) })
            .collect()
    })
}

/// The inverse of the odd `p` modulo `2^128` (Newton's iteration `y ← y (2 − p y)`, which
/// doubles the correct low bits: `p·p ≡ 1 mod 8` gives 3 of them).
fn inverse_mod_2_128(p: u64) -> u128 {
    let mut y = p;
    for _ in 0..5 {
        y = y.wrapping_mul(2u64.wrapping_sub(p.wrapping_mul(y)));
    }
    let (p, y) = (u128::from(p), u128::from(y));
    y.wrapping_mul(2u128.wrapping_sub(p.wrapping_mul(y)))
}

/// The exponent of the prime `p` in `s > 0`. For odd `p`, `t = s · p⁻¹ mod 2^128` is
/// `s / p` when `p | s`, and otherwise `t · p` overflows (it is `≡ s`, so without overflow
/// it would equal `s`): one multiplication per test, no division.
/// Also returns `p⁻¹ mod 2^128` (1 for `p = 2`); for odd `p < 2^12` from a table.
fn valuation(mut s: u128, p: u16) -> (u32, u128) {
    if p == 2 {
        return (s.trailing_zeros(), 1);
    }
    let inv = inverse_table()
        .get(usize::from(p) >> 1)
        .copied()
        .unwrap_or_else(|| inverse_mod_2_128(u64::from(p)));
    let mut v = 0;
    loop {
        let t = s.wrapping_mul(inv);
        match t.checked_mul(u128::from(p)) {
            Some(back) if back == s => {
                s = t;
                v += 1;
            }
            _ => return (v, inv),
        }
    }
}

/// `n⁻¹ mod 2^128` for the odd `n < 2^12`, at index `n >> 1` (32 KiB, built on first
/// use).
fn inverse_table() -> &'static [u128] {
    static TABLE: std::sync::OnceLock<Vec<u128>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        (0..1u64 << 11)
            .map(|i| inverse_mod_2_128(2 * i + 1))
            .collect()
    })
}

/// The data of [`Wachspress::coordinates_ratios`]: a bounded polytope (no rays) with at
/// most [`RATIO_MAX_FACETS`] facets and [`RATIO_MAX_VERTICES`] vertices whose integer rows
/// fit in `i64`.
///
/// At an interior point every coefficient `b_i = M_i / Σ_k M_k` with
/// `M_i = N_i C_i`, `N_i = Σ_S K_S Π_{F_i∖S} L`, `C_i = Π_{f∉F_i} L_f` (multiply
/// `w_i = q^d N_i / (den D_i)` and `Σ w` by `den Δ / q^d`, `Δ = D_i C_i`), all in `u128`.
/// Its reduction needs `gcd(M_i, S)`, `S = Σ M`, which is `gcd(C_i, S) · gcd(N_i, S / gcd(C_i, S))`
/// (for any `a, b, c`: `gcd(ab, c) = gcd(a, c) gcd(b, c / gcd(a, c))`, prime by prime
/// `min(α + β, γ) = min(α, γ) + min(β, γ − min(α, γ))`). `C_i` is a product of slacks, which
/// are small: each is factored by a table, the primes dividing `S` are found by one
/// multiplication per test ([`valuation`]), and `gcd(C_i, S)` is `Π p^min(v_p(C_i), v_p(S))`
/// over them, with `v_p(C_i) = Σ_f v_p(L_f) − Σ_{f∈F_i} v_p(L_f)`: no 128-bit gcd at all.
/// `gcd(N_i, ·)` is skipped when `N_i = 1` (a simple vertex with `K_i = 1`, the common
/// case), else one remainder and a binary gcd of small numbers.
#[derive(Clone, Debug)]
struct RatioRoute {
    dim: usize,
    /// Per facet, `B_f` then `A_f` (`d + 1` entries each).
    rows: Vec<i64>,
    vertices: Vec<RatioVertex>,
    /// The bits of the largest `K_S` and the number of terms `T` (for the bit bound).
    k_bits: u32,
    terms: usize,
}

/// One vertex of [`RatioRoute`].
#[derive(Clone, Debug)]
struct RatioVertex {
    /// `F_i`.
    facets: Vec<usize>,
    /// The facets not in `F_i`.
    others: Vec<usize>,
    /// Per simplex `S`: `K_S > 0` and `F_i ∖ S`.
    simplices: Vec<(u128, Vec<usize>)>,
}

/// `Π_{f ∈ fs} ell[f]` for slacks below `2^16`: in `u64` while it cannot overflow, then
/// in `u128`; `None` on overflow.
fn slack_product(ell: &[u64], fs: &[usize]) -> Option<u128> {
    let mut wide: u128 = 1;
    let mut small: u64 = 1;
    for &f in fs {
        if small < 1 << 48 {
            small *= ell[f];
        } else {
            wide = wide.checked_mul(u128::from(small))?;
            small = ell[f];
        }
    }
    wide.checked_mul(u128::from(small))
}

/// The guard and the rows of [`RatioRoute::new`] and [`WideRoute::new`]: for a bounded
/// polytope (no rays, some vertex) of dimension at most [`RATIO_MAX_DIM`], at most
/// `max_facets` facets and [`RATIO_MAX_VERTICES`] vertices whose integer rows fit in `i64`,
/// per facet `B_f` then `A_f` (`d + 1` entries each); else `None`.
fn i64_rows(t: &IntTerms<i128>, max_facets: usize) -> Option<Vec<i64>> {
    if !t.rays.is_empty()
        || t.vertices.is_empty()
        || t.dim > RATIO_MAX_DIM
        || t.a.len() > max_facets
        || t.vertices.len() > RATIO_MAX_VERTICES
    {
        return None;
    }
    let mut rows = Vec::with_capacity(t.a.len() * (t.dim + 1));
    for (a, b) in t.a.iter().zip(&t.b) {
        rows.push(i64::try_from(*b).ok()?);
        for x in a {
            rows.push(i64::try_from(*x).ok()?);
        }
    }
    Some(rows)
}

impl RatioRoute {
    /// The route's data from the `i128` closed form, or `None` when it does not apply.
    fn new(t: &IntTerms<i128>) -> Option<RatioRoute> {
        let rows = i64_rows(t, RATIO_MAX_FACETS)?;
        let vertices: Vec<RatioVertex> = t
            .vertices
            .iter()
            .map(|g| {
                Some(RatioVertex {
                    facets: g.facets.clone(),
                    others: g.others.clone(),
                    simplices: g
                        .simplices
                        .iter()
                        .map(|s| {
                            let k = u128::try_from(s.coef).ok().filter(|&k| k > 0)?;
                            Some((k, s.outside.clone()))
                        })
                        .collect::<Option<_>>()?,
                })
            })
            .collect::<Option<_>>()?;
        let simplices = || vertices.iter().flat_map(|v: &RatioVertex| &v.simplices);
        let k_bits = simplices().map(|(k, _)| 128 - k.leading_zeros()).max()?;
        let terms = simplices().count();
        Some(RatioRoute {
            dim: t.dim,
            rows,
            vertices,
            k_bits,
            terms,
        })
    }

    /// The coordinates at `x` in lowest terms, in vertex order; `None` unless `x` is
    /// interior, its slacks are below [`SLACK_LIMIT`] and every `M_i` and `Σ M` fit in
    /// `u128`.
    fn eval<Q: ExactScalar>(&self, x: &[Q]) -> Option<Vec<Ratio128>> {
        let d = self.dim;
        if x.len() != d {
            return None;
        }
        // x = X / q, q the least common denominator
        let (big_x, q) = integer_point(x)?;
        // the slacks L_f = q B_f − A_f·X (factored below)
        let m = self.rows.len() / (d + 1);
        let mut ell = [0u64; RATIO_MAX_FACETS];
        for (f, row) in self.rows.chunks_exact(d + 1).enumerate() {
            let mut s = q.checked_mul(i128::from(row[0]))?;
            for (a, xk) in row[1..].iter().zip(&big_x[..d]) {
                s = s.checked_sub(i128::from(*a).checked_mul(*xk)?)?;
            }
            if s <= 0 || s >= i128::from(SLACK_LIMIT) {
                return None;
            }
            ell[f] = s as u64;
        }
        // decided from bits before any product: when Σ_f bits L_f + max bits K_S + ⌈log2 T⌉
        // ≤ 128 every M_i and S fit; else a term K_S Π_{f ∉ S} L_f of M_i is at least
        // 2^(bits K_S − 1 + Σ_{f ∉ S} (bits L_f − 1)), and when that reaches 2^128, M_i does
        // not fit: declined at once (in between, the checked products decide)
        let mut low = [0u32; RATIO_MAX_FACETS];
        let mut all_low = 0;
        for (slot, &l) in low.iter_mut().zip(&ell[..m]) {
            *slot = bits(l) - 1;
            all_low += *slot;
        }
        if all_low + m as u32 + self.k_bits + ceil_log2(self.terms) > 128 {
            for v in &self.vertices {
                let others = all_low - v.facets.iter().map(|&f| low[f]).sum::<u32>();
                for (k, outside) in &v.simplices {
                    let k_low = 127 - k.leading_zeros();
                    if k_low + others + outside.iter().map(|&f| low[f]).sum::<u32>() >= 128 {
                        return None;
                    }
                }
            }
        }
        // N_i and M_i = N_i C_i (kept in `out` until reduced) and S = Σ M
        let mut out = Vec::with_capacity(self.vertices.len());
        let mut total: u128 = 0;
        for v in &self.vertices {
            let mut ni: u128 = 0;
            for (k, outside) in &v.simplices {
                let t = if outside.is_empty() {
                    *k
                } else {
                    k.checked_mul(slack_product(&ell, outside)?)?
                };
                ni = ni.checked_add(t)?;
            }
            let mi = ni.checked_mul(slack_product(&ell, &v.others)?)?;
            total = total.checked_add(mi)?;
            out.push(Ratio128 {
                numer: mi,
                denom: ni,
            });
        }
        // the slacks factored (after the products: a point whose products overflow
        // declines before this work)
        let table = factor_table();
        let mut factors = [[(0u16, 0u8); MAX_SLACK_PRIMES]; RATIO_MAX_FACETS];
        let mut primes = [0u16; MAX_POINT_PRIMES];
        let mut seen = [0u16; PRIME_SLOTS];
        let mut np = 0;
        for (f, &l) in ell[..m].iter().enumerate() {
            let mut n = l as usize;
            let mut len = 0;
            while n > 1 {
                let e = table[n];
                let p = (e & 0xffff) as u16;
                n = (e >> 16) as usize;
                if len > 0 && factors[f][len - 1].0 == p {
                    factors[f][len - 1].1 += 1;
                } else {
                    factors[f][len] = (p, 1);
                    len += 1;
                    // a small open-addressing set of the primes seen (0 marks a free slot)
                    let mut h = (usize::from(p).wrapping_mul(0x9e37) >> 4) % PRIME_SLOTS;
                    loop {
                        if seen[h] == p {
                            break;
                        }
                        if seen[h] == 0 {
                            if np == MAX_POINT_PRIMES {
                                return None;
                            }
                            seen[h] = p;
                            primes[np] = p;
                            np += 1;
                            break;
                        }
                        h = (h + 1) % PRIME_SLOTS;
                    }
                }
            }
        }
        // the primes of the slacks that divide S: p, p⁻¹ mod 2^128 (1 for p = 2), v_p(S),
        // v_p(Δ) and v_p(L_f) per facet
        let mut shared = [(0u16, 0u128, 0u32, 0u32); MAX_SHARED_PRIMES];
        let mut vals = [[0u8; RATIO_MAX_FACETS]; MAX_SHARED_PRIMES];
        let mut nsh = 0;
        for &p in &primes[..np] {
            let (vs, inv) = valuation(total, p);
            if vs > 0 {
                if nsh == MAX_SHARED_PRIMES {
                    return None;
                }
                let mut vd = 0;
                for (f, slot) in vals[nsh][..m].iter_mut().enumerate() {
                    let e = factors[f].iter().find(|e| e.0 == p).map_or(0, |e| e.1);
                    *slot = e;
                    vd += u32::from(e);
                }
                shared[nsh] = (p, inv, vs, vd);
                nsh += 1;
            }
        }
        for (v, r) in self.vertices.iter().zip(out.iter_mut()) {
            let (mi, ni) = (r.numer, r.denom);
            // g = gcd(C_i, S) = 2^t o from the valuations; dividing by it is a shift and a
            // multiplication by o⁻¹ mod 2^128 (exact: g divides both)
            let mut t = 0;
            let mut o_inv: u128 = 1;
            for (&(p, inv, vs, vd), val) in shared[..nsh].iter().zip(&vals) {
                let at: u32 = v.facets.iter().map(|&f| u32::from(val[f])).sum();
                let k = (vd - at).min(vs);
                if p == 2 {
                    t = k;
                } else {
                    for _ in 0..k {
                        o_inv = o_inv.wrapping_mul(inv);
                    }
                }
            }
            let mut numer = (mi >> t).wrapping_mul(o_inv);
            let mut denom = (total >> t).wrapping_mul(o_inv);
            if ni != 1 {
                // gcd(N_i, S / g), N_i | numer
                let h = crate::scalar::gcd_u128(ni, denom % ni);
                if h != 1 {
                    numer /= h;
                    denom /= h;
                }
            }
            *r = Ratio128 { numer, denom };
        }
        Some(out)
    }
}

impl<Q: ExactScalar> Wachspress<Q> {
    /// The Wachspress coordinates `b_i(x)` (eq. (3)) in lowest terms as fractions of
    /// machine integers, in the polytope's vertex order, for the common case of the exact
    /// batch: a bounded polytope with small integer data (at most 64 facets and 256
    /// vertices) and `x` strictly inside with integer slacks `q b_f − a_f·X` below `2^16`
    /// (`x = X / q`); `None` when that does not hold or a `u128` would overflow (then
    /// [`Wachspress::coordinates`] evaluates the point). Where it returns, the numbers
    /// are those of [`Wachspress::coordinates`], without building a rational: each
    /// coordinate is `M_i / Σ M` in `u128`, reduced through the factored slacks (see
    /// `RatioRoute` in `src/wachspress_int.rs`), with no 128-bit gcd.
    ///
    /// ```
    /// use polardual::{Polytope, Rational, Scalar};
    /// let q = |a: i64, b: i64| Rational::from_ratio(a, b);
    /// // the square [-1, 1]²: b_v(x) = (1 + v_1 x_1)(1 + v_2 x_2) / 4
    /// let sq: Vec<Vec<Rational>> = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    ///     .iter()
    ///     .map(|v| v.iter().map(|&c| Rational::from_i64(c)).collect())
    ///     .collect();
    /// let w = Polytope::from_vertices(&sq).unwrap().wachspress();
    /// let x = [q(1, 2), q(0, 1)];
    /// let b = w.coordinates_ratios(&x).unwrap();
    /// assert_eq!((b[1].numer, b[1].denom), (3, 8)); // (1 + 1/2)(1 + 0) / 4
    /// let exact: Vec<Rational> = b.iter().map(|r| r.to_exact()).collect();
    /// assert_eq!(exact, w.at(&x).unwrap().coordinates);
    /// ```
    pub fn coordinates_ratios(&self, x: &[Q]) -> Option<Vec<Ratio128>> {
        self.int.as_ref()?.ratios.as_ref()?.eval(x)
    }
}

/// The widths (in 64-bit limbs) of the wide ratio route: the least one that holds a
/// point's bit bound is used; beyond the last the route declines (4096 bits, the
/// printer's stack limit as well).
const WIDE_WIDTHS: [usize; 11] = [2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64];

/// The most facets [`Wachspress::coordinates_fixed`] takes (its per-point data live on
/// the stack).
const WIDE_MAX_FACETS: usize = 128;

/// The most distinct primes of `gcd(L_f, Σ M)` over the facets at one point the wide route
/// keeps (beyond, it declines).
const WIDE_SHARED_PRIMES: usize = 32;

/// The data of [`Wachspress::coordinates_fixed`]: as [`RatioRoute`] (a bounded polytope of
/// at most [`WIDE_MAX_FACETS`] facets and [`RATIO_MAX_VERTICES`] vertices, integer rows in
/// `i64`), with every `K_S` in `u64`.
///
/// At an interior point `b_i = M_i / S`, `S = Σ_k M_k`, `M_i = N_i C_i`, evaluated in
/// fixed-width integers ([`crate::wide::Wide`]) of the least width that holds the bound
/// `max_S (bits K_S + Σ_{f ∉ S} bits L_f) + ⌈log2 T⌉` (`T` terms in all; `f ∉ S` are
/// `(F_i∖S) ∪ others`, so the sum is `Σ_f bits L_f − Σ_{f∈S} bits L_f`), computed from the
/// slacks before any product. Each term is the product of its slacks, packed in `u64`
/// words; it is `Δ / Π_{f∈S} L_f` (`Δ = Π_f L_f`, a few exact divisions) instead when `S`
/// has fewer than half as many facets as its complement and `Δ` fits the same width
/// (polygons with many vertices), so `Δ` never widens the numbers. The reduction is
/// `RatioRoute`'s (`gcd(M_i, S) = gcd(C_i, S) · gcd(N_i, S / gcd(C_i, S))`, the first from
/// the valuations of the primes shared by the slacks and `S`), but the slacks are not
/// factored: only `g_f = gcd(L_f, S)` is, one Hensel pass over `S` per facet
/// ([`crate::wide::Wide::residue_odd`]: `gcd(L, S) = gcd(L, c)` for odd `L`) with the
/// inverse of `L_f`'s odd part mod `2^64` computed once per point, and a prime `p` of them
/// divides `L_f` only if it divides `g_f` (divisibility by a multiplication with
/// `p⁻¹ mod 2^64`, no division). A `g_f` below `2^16` is factored by the sieve table, a
/// larger one by trial division by the primes below `2^12` (a composite cofactor above
/// `2^24` declines). Vertices with the same `gcd(C_i, S)` share one quotient `S / gcd`.
/// So the slacks only need to fit in `u64`.
#[derive(Clone, Debug)]
struct WideRoute {
    dim: usize,
    /// Per facet, `B_f` then `A_f` (`d + 1` entries each).
    rows: Vec<i64>,
    vertices: Vec<WideVertex>,
    /// The number of terms `K_S Π L` of `S` (for the bit bound).
    terms: usize,
    /// `true` when some simplex prefers the division of `Δ` ([`WideSimplex::divide`]).
    divides: bool,
}

/// One vertex of [`WideRoute`].
#[derive(Clone, Debug)]
struct WideVertex {
    /// `F_i`.
    facets: Vec<usize>,
    simplices: Vec<WideSimplex>,
}

/// One simplex `S` of a [`WideVertex`].
#[derive(Clone, Debug)]
struct WideSimplex {
    /// `K_S > 0`.
    k: u64,
    /// `F_i ∖ S`.
    outside: Vec<usize>,
    /// `(F_i ∖ S) ∪ others` (the facets not in `S`): the slacks of its term of `M_i`.
    all: Vec<usize>,
    /// `S` itself.
    own: Vec<usize>,
    /// `true` when `S` has fewer than half as many facets as its complement: its term is
    /// `K_S Δ / Π_{f∈S} L_f` where `Δ` fits (one division pass costs about two products).
    divide: bool,
}

/// The bits of `x` (`0` for 0).
fn bits(x: u64) -> u32 {
    64 - x.leading_zeros()
}

/// `⌈log2 n⌉` for `n ≥ 1` (`0` for 1).
fn ceil_log2(n: usize) -> u32 {
    usize::BITS - (n.max(1) - 1).leading_zeros()
}

impl WideRoute {
    /// The route's data from the `i128` closed form, or `None` when it does not apply.
    fn new(t: &IntTerms<i128>) -> Option<WideRoute> {
        let rows = i64_rows(t, WIDE_MAX_FACETS)?;
        let mut terms = 0;
        let mut divides = false;
        let vertices = t
            .vertices
            .iter()
            .map(|g| {
                Some(WideVertex {
                    facets: g.facets.clone(),
                    simplices: g
                        .simplices
                        .iter()
                        .map(|s| {
                            terms += 1;
                            let k = u64::try_from(s.coef).ok().filter(|&k| k > 0)?;
                            let mut all = s.outside.clone();
                            all.extend_from_slice(&g.others);
                            let divide = 2 * s.facets.len() < all.len();
                            divides |= divide;
                            Some(WideSimplex {
                                k,
                                outside: s.outside.clone(),
                                all,
                                own: s.facets.clone(),
                                divide,
                            })
                        })
                        .collect::<Option<_>>()?,
                })
            })
            .collect::<Option<_>>()?;
        Some(WideRoute {
            dim: t.dim,
            rows,
            vertices,
            terms,
            divides,
        })
    }

    /// The coordinates at `x` in lowest terms, in vertex order; `None` unless `x` is
    /// interior with slacks in `u64` and the bound fits the widest width.
    fn eval<Q: ExactScalar>(&self, x: &[Q]) -> Option<WideRatios> {
        let d = self.dim;
        if x.len() != d {
            return None;
        }
        let (big_x, q) = integer_point(x)?;
        let m = self.rows.len() / (d + 1);
        let mut ell = [0u64; WIDE_MAX_FACETS];
        let mut lbits = [0u32; WIDE_MAX_FACETS];
        for (f, row) in self.rows.chunks_exact(d + 1).enumerate() {
            let mut s = q.checked_mul(i128::from(row[0]))?;
            for (a, xk) in row[1..].iter().zip(&big_x[..d]) {
                s = s.checked_sub(i128::from(*a).checked_mul(*xk)?)?;
            }
            if s <= 0 {
                return None;
            }
            ell[f] = u64::try_from(s).ok()?;
            lbits[f] = bits(ell[f]);
        }
        let ell = &ell[..m];
        // the bit bound of S: each term below 2^(bits K + Σ_{f ∉ S} bits L), T terms
        let all_bits: u32 = lbits[..m].iter().sum();
        let mut top: u32 = 0;
        for v in &self.vertices {
            for WideSimplex { k, own, .. } in &v.simplices {
                let b: u32 = bits(*k) + all_bits - own.iter().map(|&f| lbits[f]).sum::<u32>();
                top = top.max(b);
            }
        }
        let bound = top + ceil_log2(self.terms);
        let limbs = (bound as usize).div_ceil(64);
        // Δ < 2^(Σ bits L), for the terms that divide it, when it fits the same width
        let fits = |n: usize| self.divides && all_bits as usize <= 64 * n;
        match WIDE_WIDTHS.iter().find(|&&w| w >= limbs)? {
            2 => self.eval_n::<2>(ell, fits(2)),
            3 => self.eval_n::<3>(ell, fits(3)),
            4 => self.eval_n::<4>(ell, fits(4)),
            6 => self.eval_n::<6>(ell, fits(6)),
            8 => self.eval_n::<8>(ell, fits(8)),
            12 => self.eval_n::<12>(ell, fits(12)),
            16 => self.eval_n::<16>(ell, fits(16)),
            24 => self.eval_n::<24>(ell, fits(24)),
            32 => self.eval_n::<32>(ell, fits(32)),
            48 => self.eval_n::<48>(ell, fits(48)),
            _ => self.eval_n::<64>(ell, fits(64)),
        }
    }

    /// [`WideRoute::eval`] once the slacks `ell` are known, in `N` limbs; `with_delta`:
    /// the simplices that prefer it divide `Δ` (which fits).
    fn eval_n<const N: usize>(&self, ell: &[u64], with_delta: bool) -> Option<WideRatios> {
        let m = ell.len();
        let nv = self.vertices.len();
        // per facet: L_f = 2^twos · odd, odd⁻¹ mod 2^64 (once per point) and later the odd
        // part of g_f = gcd(L_f, S); per vertex N_i. One allocation, nothing larger zeroed.
        let mut scratch = vec![0u64; 4 * m + nv];
        let (odd, rest) = scratch.split_at_mut(m);
        let (inv, rest) = rest.split_at_mut(m);
        let (twos, rest) = rest.split_at_mut(m);
        let (gs, ns) = rest.split_at_mut(m);
        for (f, &l) in ell.iter().enumerate() {
            let tz = l.trailing_zeros();
            twos[f] = u64::from(tz);
            odd[f] = l >> tz;
            inv[f] = crate::wide::inverse_u64(odd[f]);
        }
        let slacks = Slacks {
            ell,
            odd,
            inv,
            twos,
        };
        let delta = if with_delta {
            Some(slacks.product::<N>(1, 0..m)?)
        } else {
            None
        };
        // M_i (and N_i in u64) and S; M_i is kept in the numerator slots of `out`
        let mut out = WideRatios::with_capacity(N, nv);
        let mut total = Wide::<N>::from_u64(0);
        let zero = Wide::<N>::from_u64(0);
        for (v, ni) in self.vertices.iter().zip(ns.iter_mut()) {
            let mut mi = Wide::<N>::from_u64(0);
            for (j, s) in v.simplices.iter().enumerate() {
                let t = match &delta {
                    Some(delta) if s.divide => {
                        let mut t = slacks.divide(delta, &s.own)?;
                        if !t.mul_u64(s.k) {
                            return None;
                        }
                        t
                    }
                    _ => slacks.product::<N>(s.k, s.all.iter().copied())?,
                };
                if j == 0 {
                    mi = t;
                } else if !mi.add_assign(&t) {
                    return None;
                }
                let mut nt = s.k;
                for &f in &s.outside {
                    nt = nt.checked_mul(ell[f])?;
                }
                *ni = ni.checked_add(nt)?;
            }
            if !total.add_assign(&mi) {
                return None;
            }
            out.push(&mi, &zero);
        }
        // the primes shared by S and the slacks: those of g_f = gcd(L_f, S) (odd parts)
        let s_twos = total.trailing_zeros();
        let mut primes = [0u64; WIDE_SHARED_PRIMES];
        let mut np = 0;
        let mut add_prime = |p: u64| -> bool {
            if primes[..np].contains(&p) {
                return true;
            }
            if np == WIDE_SHARED_PRIMES {
                return false;
            }
            primes[np] = p;
            np += 1;
            true
        };
        let mut factored = [0u64; 8];
        let mut nf = 0;
        for (((slot, &tz), &o), &oi) in gs.iter_mut().zip(&*twos).zip(&*odd).zip(&*inv) {
            *slot = 1;
            if tz > 0 && s_twos > 0 && !add_prime(2) {
                return None;
            }
            if o == 1 {
                continue;
            }
            let c = total.residue_odd(o, oi);
            let g = if c == 0 { o } else { gcd_u64(o, c) };
            *slot = g;
            // the same gcd recurs on the facets of a symmetric point: factored once
            if g > 1 && !factored.contains(&g) {
                if !factor_into(g, &mut add_prime) {
                    return None;
                }
                factored[nf % factored.len()] = g;
                nf += 1;
            }
        }
        // per shared prime: p, p⁻¹ mod 2^64 (1 for 2), v_p(S), v_p(Δ) = Σ_f v_p(L_f), and
        // v_p(L_f) per facet at `vals[j * m + f]` (non-zero only where p divides g_f)
        let mut shared = [(0u64, 0u64, 0u32, 0u32); WIDE_SHARED_PRIMES];
        let mut vals = vec![0u8; np * m];
        for ((&p, sh), val) in primes[..np]
            .iter()
            .zip(shared.iter_mut())
            .zip(vals.chunks_exact_mut(m.max(1)))
        {
            let mut vd = 0;
            if p == 2 {
                for (slot, &tz) in val.iter_mut().zip(&*twos) {
                    *slot = tz as u8;
                    vd += tz as u32;
                }
                *sh = (2, 1, s_twos, vd);
                continue;
            }
            let pinv = crate::wide::inverse_u64(p);
            // x ≡ 0 mod p exactly when x p⁻¹ mod 2^64 ≤ (2^64 − 1) / p (then it is x / p)
            let lim = u64::MAX / p;
            let mut s = total;
            let mut vs = 0;
            while let Some(t) = s.div_exact_odd(p, pinv) {
                s = t;
                vs += 1;
            }
            for ((slot, &g), &o) in val.iter_mut().zip(&*gs).zip(&*odd) {
                if g.wrapping_mul(pinv) <= lim {
                    let mut l = o;
                    let mut e = 0u8;
                    while l.wrapping_mul(pinv) <= lim {
                        l = l.wrapping_mul(pinv);
                        e += 1;
                    }
                    *slot = e;
                    vd += u32::from(e);
                }
            }
            *sh = (p, pinv, vs, vd);
        }
        let shared = &shared[..np];
        // the quotients S / gcd(C_i, S) already made, by their divisor (a few: the vertices
        // of a symmetric point repeat them)
        let mut made = [(Divisor::ONE, zero); 4];
        let mut nmade = 0;
        for (i, (v, &ni)) in self.vertices.iter().zip(&*ns).enumerate() {
            // g = gcd(C_i, S) = Π p^k, k = min(v_p(C_i), v_p(S)),
            // v_p(C_i) = v_p(Δ) − Σ_{f∈F_i} v_p(L_f)
            let at = |j: usize| v.facets.iter().map(|&f| u32::from(vals[j * m + f])).sum();
            let mut numer: Wide<N> = out.part(2 * i);
            let mut denom = match Divisor::new(shared, at) {
                Some(g) => {
                    g.divide(&mut numer)?;
                    match made[..nmade.min(made.len())]
                        .iter()
                        .find(|(key, _)| *key == g)
                    {
                        Some((_, s)) => *s,
                        None => {
                            let mut s = total;
                            g.divide(&mut s)?;
                            made[nmade % made.len()] = (g, s);
                            nmade += 1;
                            s
                        }
                    }
                }
                None => {
                    // more chunks than a Divisor holds: divided as they come
                    let mut s = total;
                    Divisor::divide_each(&mut numer, shared, at)?;
                    Divisor::divide_each(&mut s, shared, at)?;
                    s
                }
            };
            if ni != 1 {
                // h = gcd(N_i, S / g) (N_i divides numer): its power of 2 and odd part
                let t = ni.trailing_zeros().min(denom.trailing_zeros());
                if t > 0 {
                    numer.shr_assign(t);
                    denom.shr_assign(t);
                }
                let o = ni >> ni.trailing_zeros();
                if o != 1 {
                    let oi = crate::wide::inverse_u64(o);
                    let c = denom.residue_odd(o, oi);
                    let h = if c == 0 { o } else { gcd_u64(o, c) };
                    if h != 1 {
                        let hi = crate::wide::inverse_u64(h);
                        numer = numer.div_exact_odd(h, hi)?;
                        denom = denom.div_exact_odd(h, hi)?;
                    }
                }
            }
            out.set(i, &numer, &denom);
        }
        Some(out)
    }
}

/// The most `u64` chunks of one [`Divisor`] (beyond, about 64 bits of odd primes,
/// [`Divisor::divide_each`] divides without keeping them: the common divisors are smaller,
/// and a small `Divisor` is cheap to copy and compare).
const DIVISOR_CHUNKS: usize = 2;

/// A divisor `2^twos · Π chunks` of the wide route (`gcd(C_i, S)`), its odd part in `u64`
/// chunks with their inverses mod `2^64`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Divisor {
    twos: u32,
    len: usize,
    chunks: [(u64, u64); DIVISOR_CHUNKS],
}

impl Divisor {
    /// `1`.
    const ONE: Divisor = Divisor {
        twos: 0,
        len: 0,
        chunks: [(1, 1); DIVISOR_CHUNKS],
    };

    /// `Π p^min(v_p(Δ) − at(j), v_p(S))` over the shared primes `(p, p⁻¹, v_p(S), v_p(Δ))`
    /// (`j` their index): its power of 2 returned, its odd part handed to `each` in `u64`
    /// chunks with their inverses mod `2^64`, in order; `None` when `each` refuses one.
    #[inline(always)]
    fn for_each_chunk(
        shared: &[(u64, u64, u32, u32)],
        at: impl Fn(usize) -> u32,
        mut each: impl FnMut(u64, u64) -> Option<()>,
    ) -> Option<u32> {
        let mut twos = 0;
        let (mut chunk, mut chunk_inv) = (1u64, 1u64);
        for (j, &(p, pinv, vs, vd)) in shared.iter().enumerate() {
            let k = (vd - at(j)).min(vs);
            if p == 2 {
                twos = k;
                continue;
            }
            for _ in 0..k {
                match chunk.checked_mul(p) {
                    Some(c) => {
                        chunk = c;
                        chunk_inv = chunk_inv.wrapping_mul(pinv);
                    }
                    None => {
                        each(chunk, chunk_inv)?;
                        (chunk, chunk_inv) = (p, pinv);
                    }
                }
            }
        }
        if chunk != 1 {
            each(chunk, chunk_inv)?;
        }
        Some(twos)
    }

    /// The divisor of [`Divisor::for_each_chunk`]; `None` beyond [`DIVISOR_CHUNKS`]
    /// chunks (then [`Divisor::divide_each`]).
    fn new(shared: &[(u64, u64, u32, u32)], at: impl Fn(usize) -> u32) -> Option<Divisor> {
        let mut d = Divisor::ONE;
        d.twos = Self::for_each_chunk(shared, at, |c, ci| {
            *d.chunks.get_mut(d.len)? = (c, ci);
            d.len += 1;
            Some(())
        })?;
        Some(d)
    }

    /// `x / Π p^k` as [`Divisor::new`] would make it, dividing by each chunk as it is
    /// made (any number of them; exact divisions by odd chunks keep the power of 2, which
    /// is shifted out last).
    fn divide_each<const N: usize>(
        x: &mut Wide<N>,
        shared: &[(u64, u64, u32, u32)],
        at: impl Fn(usize) -> u32,
    ) -> Option<()> {
        let twos = Self::for_each_chunk(shared, at, |c, ci| {
            *x = x.div_exact_odd(c, ci)?;
            Some(())
        })?;
        if twos > 0 {
            if twos >= 64 * N as u32 || x.trailing_zeros() < twos {
                return None;
            }
            x.shr_assign(twos);
        }
        Some(())
    }

    /// `x / self` (`self` divides `x`): one shift, one exact division
    /// ([`Wide::div_exact_odd`]) per chunk; `None` if a division is not exact (never, for
    /// a divisor).
    fn divide<const N: usize>(&self, x: &mut Wide<N>) -> Option<()> {
        if self.twos > 0 {
            if self.twos >= 64 * N as u32 || x.trailing_zeros() < self.twos {
                return None;
            }
            x.shr_assign(self.twos);
        }
        for &(c, ci) in &self.chunks[..self.len] {
            *x = x.div_exact_odd(c, ci)?;
        }
        Some(())
    }
}

/// The slacks of one point for [`WideRoute::eval_n`]: `L_f`, its odd part, that part's
/// inverse mod `2^64` and its power of 2.
struct Slacks<'a> {
    ell: &'a [u64],
    odd: &'a [u64],
    inv: &'a [u64],
    twos: &'a [u64],
}

impl Slacks<'_> {
    /// `k Π_{f ∈ fs} L_f`, the factors packed in `u64` words while they fit (one pass of
    /// [`Wide::mul_u64`] per word); `None` on overflow of `N` limbs.
    fn product<const N: usize>(
        &self,
        k: u64,
        fs: impl IntoIterator<Item = usize>,
    ) -> Option<Wide<N>> {
        let mut t: Option<Wide<N>> = None;
        let mut acc = k;
        for f in fs {
            let l = self.ell[f];
            match acc.checked_mul(l) {
                Some(a) => acc = a,
                None => {
                    match &mut t {
                        Some(t) => {
                            if !t.mul_u64(acc) {
                                return None;
                            }
                        }
                        None => t = Some(Wide::from_u64(acc)),
                    }
                    acc = l;
                }
            }
        }
        match t {
            Some(mut t) => t.mul_u64(acc).then_some(t),
            None => Some(Wide::from_u64(acc)),
        }
    }

    /// `Δ / Π_{f ∈ fs} L_f` (a divisor of `Δ`): the odd parts divided out in `u64` chunks
    /// ([`Wide::div_exact_odd`], a chunk's inverse the product of its slacks'), the powers
    /// of 2 by one shift; `None` if a division is not exact (never, for a divisor).
    fn divide<const N: usize>(&self, delta: &Wide<N>, fs: &[usize]) -> Option<Wide<N>> {
        let mut t = *delta;
        let mut twos = 0;
        let mut acc: u64 = 1;
        let mut acc_inv: u64 = 1;
        for &f in fs {
            twos += self.twos[f] as u32;
            let o = self.odd[f];
            match acc.checked_mul(o) {
                Some(a) => {
                    acc = a;
                    acc_inv = acc_inv.wrapping_mul(self.inv[f]);
                }
                None => {
                    t = t.div_exact_odd(acc, acc_inv)?;
                    acc = o;
                    acc_inv = self.inv[f];
                }
            }
        }
        if acc != 1 {
            t = t.div_exact_odd(acc, acc_inv)?;
        }
        if twos > 0 {
            if twos >= 64 * N as u32 || t.trailing_zeros() < twos {
                return None;
            }
            t.shr_assign(twos);
        }
        Some(t)
    }
}

/// `true` when the odd `n > 2^32` is prime: the Miller–Rabin test to the first twelve
/// prime bases, which is deterministic for every `n < 2^64` (Jiang and Deng, 2014:
/// the least strong pseudoprime to them all exceeds `3.1 · 10^23`).
fn is_prime_u64(n: u64) -> bool {
    let mul = |a: u64, b: u64| (u128::from(a) * u128::from(b) % u128::from(n)) as u64;
    let s = (n - 1).trailing_zeros();
    let d = (n - 1) >> s;
    [2u64, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37]
        .iter()
        .all(|&a| {
            let (mut x, mut e, mut base) = (1u64, d, a % n);
            while e > 0 {
                if e & 1 == 1 {
                    x = mul(x, base);
                }
                base = mul(base, base);
                e >>= 1;
            }
            if x == 1 || x == n - 1 {
                return true;
            }
            (1..s).any(|_| {
                x = mul(x, x);
                x == n - 1
            })
        })
}

/// Trial division in [`factor_into`] stops below this bound (a point's work stays small
/// however its slacks' gcds factor; beyond, a primality test decides or the route declines).
const TRIAL_LIMIT: u64 = 1 << 12;

/// Adds the prime factors of `2 ≤ g` (odd) by `add`: by the sieve table below `2^16`,
/// else by trial division by the primes below `2^12` and then the cofactor, by the table
/// when it is below `2^16`, as a prime when it is below `2^24` (no factor below its square
/// root) or the deterministic Miller–Rabin test says so; `false` when `add` refuses or the
/// cofactor is composite with every prime factor above `2^12` (not split here: the route
/// declines).
fn factor_into(mut g: u64, add: &mut impl FnMut(u64) -> bool) -> bool {
    let table = factor_table();
    if g >= SLACK_LIMIT {
        let mut p: u64 = 3;
        while p < TRIAL_LIMIT && p * p <= g {
            if table[p as usize] & 0xffff == p as u32 && g.is_multiple_of(p) {
                if !add(p) {
                    return false;
                }
                while g.is_multiple_of(p) {
                    g /= p;
                }
                if g < SLACK_LIMIT {
                    break;
                }
            }
            p += 2;
        }
        if g >= SLACK_LIMIT {
            // no prime factor below min(2^12, √g): g is prime when g < 2^24, else when the
            // deterministic Miller–Rabin test says so (else declined)
            return (g < 1 << 24 || is_prime_u64(g)) && add(g);
        }
    }
    let mut n = g as usize;
    while n > 1 {
        let e = table[n];
        let p = u64::from(e & 0xffff);
        if !add(p) {
            return false;
        }
        n = (e >> 16) as usize;
    }
    true
}

impl<Q: ExactScalar> Wachspress<Q> {
    /// The Wachspress coordinates `b_i(x)` in lowest terms as fractions of fixed-width
    /// integers (up to 4096 bits), in the polytope's vertex order: the wide sibling of
    /// [`Wachspress::coordinates_ratios`] for a bounded polytope with small integer data
    /// (at most 128 facets and 256 vertices, integer rows in `i64`, closed-form
    /// coefficients in `u64`) and `x` strictly inside with integer slacks in `u64`;
    /// `None` otherwise (then [`Wachspress::coordinates`] evaluates the point). Where it
    /// returns, the numbers are those of [`Wachspress::coordinates`], without building a
    /// rational and without a big gcd (see `WideRoute` in `src/wachspress_int.rs`).
    ///
    /// ```
    /// use polardual::{Polytope, Rational, Scalar};
    /// let q = |a: i64, b: i64| Rational::from_ratio(a, b);
    /// let sq: Vec<Vec<Rational>> = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    ///     .iter()
    ///     .map(|v| v.iter().map(|&c| Rational::from_i64(c)).collect())
    ///     .collect();
    /// let w = Polytope::from_vertices(&sq).unwrap().wachspress();
    /// let x = [q(1, 2), q(0, 1)];
    /// let b = w.coordinates_fixed(&x).unwrap();
    /// // (1 + 1/2)(1 + 0) / 4 = 3/8
    /// assert_eq!((b.numer(1), b.denom(1)), (&[3u64][..], &[8u64][..]));
    /// let exact: Vec<Rational> = (0..b.len()).map(|i| b.to_exact(i)).collect();
    /// assert_eq!(exact, w.at(&x).unwrap().coordinates);
    /// ```
    pub fn coordinates_fixed(&self, x: &[Q]) -> Option<WideRatios> {
        if let Some(r) =
            (self.int.as_ref()?.polygon.as_ref()).and_then(|p| wide2d::coordinates(p, x))
        {
            return Some(r);
        }
        self.int.as_ref()?.wide.as_ref()?.eval(x)
    }
}

#[cfg(test)]
mod tests {
    use super::{factor_into, is_prime_u64};

    /// The Miller–Rabin test against trial division (the independent route) on the odd
    /// numbers just above `2^32`, and on known values: the strong pseudoprime
    /// 3 215 031 751 = 151 · 751 · 28 351 (to the bases 2, 3, 5, 7), 65 537 · 65 539,
    /// the Mersenne prime `2^61 − 1` and `2^64 − 59`, the largest prime below `2^64`.
    #[test]
    fn miller_rabin_equals_trial_division() {
        let trial = |n: u64| {
            (3..)
                .step_by(2)
                .take_while(|p| p * p <= n)
                .all(|p| !n.is_multiple_of(p))
        };
        for n in ((1u64 << 32) + 1..(1 << 32) + 4000).step_by(2) {
            assert_eq!(is_prime_u64(n), trial(n), "{n}");
        }
        assert!(!is_prime_u64(3_215_031_751));
        assert!(!is_prime_u64(65_537 * 65_539));
        assert!(is_prime_u64((1 << 61) - 1));
        assert!(is_prime_u64(u64::MAX - 58));
        assert!(!is_prime_u64(((1u64 << 31) - 1) * ((1 << 31) + 11)));
    }

    /// `factor_into` adds exactly the distinct prime factors of `g` (checked against trial
    /// division, the independent route), or refuses — only when the cofactor left after
    /// the primes below `2^12` is a composite of at least `2^24` (every factor above
    /// `2^12`), which the route declines: odd `g` around `2^16`, `2^24` and `2^32`, products
    /// with primes just above `2^12` and `2^16`, and large primes (with cofactors).
    #[test]
    fn factor_into_gives_the_distinct_primes_or_declines() {
        let primes_of = |mut n: u64| {
            let mut v = Vec::new();
            let mut p = 3;
            while p * p <= n {
                if n.is_multiple_of(p) {
                    v.push(p);
                    while n.is_multiple_of(p) {
                        n /= p;
                    }
                }
                p += 2;
            }
            if n > 1 {
                v.push(n);
            }
            v
        };
        let mut cases: Vec<u64> = Vec::new();
        for base in [1u64 << 16, 1 << 24, 1 << 32] {
            cases.extend((base - 301..base + 301).step_by(2));
        }
        // 4099, 4111 and 65537, 65539 are primes just above 2^12 and 2^16
        cases.extend([
            4099 * 4111,
            3 * 4099 * 4111,
            4099 * 65537,
            9 * 65537,
            65537 * 65539,
        ]);
        cases.extend([1_000_000_007, 3 * ((1 << 31) - 1), 4_294_967_291]);
        let mut declined = 0;
        for g in cases {
            let mut got = Vec::new();
            let ok = factor_into(g, &mut |p| {
                got.push(p);
                true
            });
            let want = primes_of(g);
            if ok {
                got.sort_unstable();
                got.dedup();
                assert_eq!(got, want, "{g}");
            } else {
                // refused: what is left after the primes below 2^12 is composite, >= 2^24
                let rest = want.iter().filter(|&&p| p >= 1 << 12).product::<u64>();
                assert!(rest >= 1 << 24 && !is_prime_u64(rest), "{g} refused");
                declined += 1;
            }
        }
        assert!(
            declined >= 3,
            "the products of two primes above 2^12 are declined"
        );
    }
}
