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
//! combinatorics and the location decided exactly. Observed accuracy against the exact
//! path on random integer polytopes at random interior points (`tests/wachspress_props.rs`,
//! recorded in `BENCHMARKS.md`): absolute error of a coordinate at most 1.8e-15 in 2D,
//! 2.2e-15 in 3D, 6.9e-15 in 4D, 1.4e-14 in 5D.

use crate::linalg::{det_int, independent_columns};
use crate::polytope::triangulation::{pulling_triangulation_within, Pull};
use crate::polytope::{EdgeEnd, Generator, Polytope, PolytopeError};
use crate::scalar::{ExactInt, ExactScalar, Scalar};
use std::cmp::Ordering;

/// Where a point lies relative to the polytope.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Location {
    /// Strictly inside.
    Interior,
    /// On the boundary, not at a vertex.
    Boundary,
    /// At a vertex.
    Vertex,
    /// Outside (only with [`Options::extend`]).
    Exterior,
}

impl Location {
    /// The lowercase name used in JSON output.
    pub fn name(&self) -> &'static str {
        match self {
            Location::Interior => "interior",
            Location::Boundary => "boundary",
            Location::Vertex => "vertex",
            Location::Exterior => "exterior",
        }
    }
}

/// What to compute besides the coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Also compute gradients `∇b_i` (interior and exterior points only).
    pub gradient: bool,
    /// Evaluate the signed rational extension outside `P` instead of failing.
    pub extend: bool,
}

/// Why coordinates cannot be computed at a point.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CoordError {
    /// The point has the wrong number of coordinates.
    #[error("the point has {got} coordinates, expected {expected}")]
    WrongDimension {
        /// The dimension of the polytope.
        expected: usize,
        /// The number of coordinates given.
        got: usize,
    },
    /// The point is outside and the extension was not asked for.
    #[error("the point is outside the polytope: it violates facet {facet} ({inequality}); use --extend for the exterior extension")]
    Outside {
        /// The first violated facet.
        facet: usize,
        /// The facet inequality, in words.
        inequality: String,
    },
    /// The exterior extension is undefined on facet hyperplanes.
    #[error("the point is outside the polytope and on the hyperplane of facet {facet} ({inequality}), where the exterior extension is undefined")]
    OnFacetHyperplane {
        /// The facet whose hyperplane contains the point.
        facet: usize,
        /// The facet inequality, in words.
        inequality: String,
    },
    /// The exterior extension has a pole (the weights sum to zero).
    #[error(
        "the point is a pole of the exterior extension: the Wachspress weights sum to 0 there"
    )]
    Pole,
    /// The `f64` path was asked for, but the data (or the result) does not survive rounding
    /// to `f64`: a value overflows, underflows to 0, or the result is not finite.
    #[error("the polytope or the point is not representable in f64 ({0}); use the exact path")]
    NotRepresentableInF64(&'static str),
    /// The closed form needs more simplices than allowed ([`Polytope::try_wachspress`]).
    #[error("the Wachspress closed form of this polytope needs more than {limit} simplices (its vertex figures triangulate into too many pieces; a cross-polytope in d ≥ 10 does); raise the limit with --max-simplices")]
    TooLarge {
        /// The limit that was exceeded.
        limit: usize,
    },
    /// A face could not be built (an internal error; please report).
    #[error("internal error while building a face: {0}")]
    Face(#[from] PolytopeError),
}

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

/// Weights, coordinates and (optionally) gradients at one point.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinates<T> {
    /// Where the point lies.
    pub location: Location,
    /// Unnormalized weights, one per vertex (in vertex order). On the boundary these are the
    /// weights of the smallest face containing the point, in its own affine hull (0 off it).
    pub weights: Vec<T>,
    /// Weights `μ_j` of the rays (empty for a bounded polytope), on the same scale as
    /// `weights`: `Σ w_i (v_i − x) + Σ μ_j r_j = 0`.
    pub ray_weights: Vec<T>,
    /// Coordinates `b_i = w_i / Σ w`: `Σ b_i = 1` and `Σ b_i v_i + Σ (μ_j/Σw) r_j = x`.
    pub coordinates: Vec<T>,
    /// `∇b_i` (interior and exterior points, when asked for).
    pub gradients: Option<Vec<Vec<T>>>,
    /// The vertices of the smallest face containing the point (all vertices inside).
    pub face: Vec<usize>,
}

/// A per-polytope precomputation for Wachspress coordinates at many points.
#[derive(Clone, Debug)]
pub struct Wachspress<Q: ExactScalar> {
    p: Polytope<Q>,
    exact: Terms<Q>,
    float: Terms<f64>,
    /// `true` if every value of `float` is finite and non-zero exactly where `exact` is.
    float_ok: bool,
}

/// `true` if `f` is finite and is zero exactly when `q` is.
fn survives<Q: ExactScalar>(q: &Q, f: f64) -> bool {
    f.is_finite() && (f == 0.0) == q.is_zero()
}

fn factorial<Q: Scalar>(n: usize) -> Q {
    (1..=n).fold(Q::one(), |acc, k| acc.mul(&Q::from_i64(k as i64)))
}

impl<T: Scalar> Terms<T> {
    fn convert<U: Scalar>(&self) -> Terms<U>
    where
        T: ExactScalar,
    {
        let cv = |v: &Vec<T>| v.iter().map(U::from_exact).collect::<Vec<U>>();
        let ct = |ts: &Vec<Vec<Term<T>>>| {
            ts.iter()
                .map(|t| {
                    t.iter()
                        .map(|s| Term {
                            facets: s.facets.clone(),
                            coef: U::from_exact(&s.coef),
                        })
                        .collect()
                })
                .collect()
        };
        Terms {
            dim: self.dim,
            a: self.a.iter().map(cv).collect(),
            b: self.b.iter().map(U::from_exact).collect(),
            vertex_terms: ct(&self.vertex_terms),
            ray_terms: ct(&self.ray_terms),
        }
    }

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

/// Builds the closed-form terms of a polytope (exact, once); `None` if the triangulations
/// would have more than `*budget` simplices in all.
fn closed_form<Q: ExactScalar>(p: &Polytope<Q>, budget: &mut usize) -> Option<Terms<Q>> {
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
            // facets of the dual facet F*_i: one per edge at v_i, labelled by facets
            let edge_sets: Vec<Vec<usize>> = neighbours[i]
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
                .collect();
            for (e, set) in neighbours[i].iter().zip(&edge_sets) {
                if let EdgeEnd::Ray(r) = *e {
                    let ray: Vec<Q::Int> = p.rays()[r].iter().map(|x| x.numer()).collect();
                    let r2 = ray.iter().fold(Q::Int::zero(), |mut s, x| {
                        s.add_mul_assign(x, x);
                        s
                    });
                    let rscale = scale.mul(&Q::from_int(&r2));
                    for s in
                        pulling_triangulation_within(set, d - 2, &edge_sets, Pull::Min, budget)?
                    {
                        let mut m: Vec<Vec<Q::Int>> =
                            s.iter().map(|&f| normals[f].clone()).collect();
                        m.push(ray.clone());
                        let c = Q::from_int(&det_int(&m).abs()).div(&rscale);
                        ray_terms[r].push(Term { facets: s, coef: c });
                    }
                }
            }
            let terms = pulling_triangulation_within(fi, d - 1, &edge_sets, Pull::Min, budget)?
                .into_iter()
                .map(|s| {
                    let m: Vec<Vec<Q::Int>> = s.iter().map(|&f| normals[f].clone()).collect();
                    Term {
                        coef: Q::from_int(&det_int(&m).abs()).div(&scale),
                        facets: s,
                    }
                })
                .collect();
            Some(terms)
        })
        .collect::<Option<Vec<_>>>()?;
    Some(Terms {
        dim: d,
        a: p.facets().iter().map(|f| f.a.clone()).collect(),
        b: p.facets().iter().map(|f| f.b.clone()).collect(),
        vertex_terms,
        ray_terms,
    })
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
    /// triangulations of the closed form (one term each; a vertex figure that is a `k`-cube
    /// alone has `k!`, so the cross-polytope in 10 dimensions needs 7 257 600).
    ///
    /// Errors: [`CoordError::TooLarge`] when more than `max_simplices` would be needed.
    pub fn try_wachspress(&self, max_simplices: usize) -> Result<Wachspress<Q>, CoordError> {
        let mut budget = max_simplices;
        let exact = closed_form(self, &mut budget).ok_or(CoordError::TooLarge {
            limit: max_simplices,
        })?;
        let float: Terms<f64> = exact.convert();
        let rows_ok = exact
            .a
            .iter()
            .zip(&float.a)
            .all(|(e, f)| e.iter().zip(f).all(|(q, x)| survives(q, *x)))
            && exact.b.iter().zip(&float.b).all(|(q, x)| survives(q, *x));
        let terms_ok = |e: &[Vec<Term<Q>>], f: &[Vec<Term<f64>>]| {
            e.iter()
                .flatten()
                .zip(f.iter().flatten())
                .all(|(q, x)| survives(&q.coef, x.coef))
        };
        let float_ok = rows_ok
            && terms_ok(&exact.vertex_terms, &float.vertex_terms)
            && terms_ok(&exact.ray_terms, &float.ray_terms);
        Ok(Wachspress {
            p: self.clone(),
            exact,
            float,
            float_ok,
        })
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

    /// Exact weights, coordinates and (optionally) gradients at `x`.
    pub fn coordinates(&self, x: &[Q], opts: &Options) -> Result<Coordinates<Q>, CoordError> {
        self.evaluate(x, opts, &self.exact, &|v: &[Q]| v.to_vec(), &|p, y, o| {
            p.wachspress().coordinates(y, o)
        })
    }

    /// The same as [`Wachspress::coordinates`], evaluated in `f64`: the location and the
    /// smallest face are decided exactly from `x`, the formula is evaluated in floating
    /// point from the rounded data.
    pub fn coordinates_f64(&self, x: &[Q], opts: &Options) -> Result<Coordinates<f64>, CoordError> {
        if !self.float_ok {
            return Err(CoordError::NotRepresentableInF64("the facet data"));
        }
        if !x.iter().all(|q| survives(q, q.to_f64())) {
            return Err(CoordError::NotRepresentableInF64("the point"));
        }
        let c = self.evaluate(
            x,
            opts,
            &self.float,
            &|v: &[Q]| v.iter().map(Q::to_f64).collect(),
            &|p, y, o| p.wachspress().coordinates_f64(y, o),
        )?;
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        let all_finite = finite(&c.weights)
            && finite(&c.ray_weights)
            && finite(&c.coordinates)
            && c.gradients.iter().flatten().all(|g| finite(g));
        if !all_finite {
            return Err(CoordError::NotRepresentableInF64("the result"));
        }
        Ok(c)
    }

    #[allow(clippy::type_complexity)]
    fn evaluate<T: Scalar>(
        &self,
        x: &[Q],
        opts: &Options,
        terms: &Terms<T>,
        to_t: &dyn Fn(&[Q]) -> Vec<T>,
        face_coords: &dyn Fn(&Polytope<Q>, &[Q], &Options) -> Result<Coordinates<T>, CoordError>,
    ) -> Result<Coordinates<T>, CoordError> {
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
            return Ok(self.interior(Location::Exterior, &to_t(x), terms, opts, (0..nv).collect()));
        }
        if on.is_empty() {
            return Ok(self.interior(Location::Interior, &to_t(x), terms, opts, (0..nv).collect()));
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
            return Ok(Coordinates {
                location: Location::Vertex,
                weights: c.clone(),
                ray_weights: vec![T::zero(); nr],
                coordinates: c,
                gradients: None,
                face,
            });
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
        let (mut w, mut mu) = (zero(), vec![T::zero(); nr]);
        let xk = proj(x);
        if k == 1 {
            // an edge: linear interpolation (bounded) or v + t·r (unbounded)
            let v0 = proj(&self.p.vertices()[face[0]]);
            if face.len() == 2 {
                let v1 = proj(&self.p.vertices()[face[1]]);
                let t = xk[0].sub(&v0[0]).div(&v1[0].sub(&v0[0]));
                w[face[0]] = T::from_exact(&Q::one().sub(&t));
                w[face[1]] = T::from_exact(&t);
            } else {
                let r = proj(&self.p.rays()[face_rays[0]]);
                w[face[0]] = T::one();
                mu[face_rays[0]] = T::from_exact(&xk[0].sub(&v0[0]).div(&r[0]));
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
            let c = face_coords(&g, &xk, &Options::default())?;
            for (pos, &i) in face.iter().enumerate() {
                w[i] = c.weights[pos].clone();
            }
            // rays of the face: their projected directions were made primitive by the
            // face's own hull; rescale μ so that Σ μ_j r_j is unchanged
            for (pos, &r) in face_rays.iter().enumerate() {
                let full = proj(&self.p.rays()[r]);
                let prim = &g.rays()[pos];
                let j = full.iter().position(|x| !x.is_zero()).unwrap_or(0);
                let s = prim[j].div(&full[j]);
                mu[r] = c.ray_weights[pos].mul(&T::from_exact(&s));
            }
        }
        let total = w.iter().fold(T::zero(), |s, x| s.add(x));
        let coordinates = w.iter().map(|x| x.div(&total)).collect();
        Ok(Coordinates {
            location: Location::Boundary,
            weights: w,
            ray_weights: mu,
            coordinates,
            gradients: None,
            face,
        })
    }

    fn interior<T: Scalar>(
        &self,
        location: Location,
        x: &[T],
        terms: &Terms<T>,
        opts: &Options,
        face: Vec<usize>,
    ) -> Coordinates<T> {
        let ell = terms.slacks(x);
        let (w, mu) = terms.weights(&ell);
        let total = w.iter().fold(T::zero(), |s, x| s.add(x));
        let coordinates: Vec<T> = w.iter().map(|x| x.div(&total)).collect();
        let gradients = opts.gradient.then(|| {
            let gw = terms.weight_gradients(&ell);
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
            gradients,
            face,
        }
    }
}
