//! Vector coordinates in a pointed polyhedral cone (eqs. (4)–(6)): a vector `v` inside a
//! full-dimensional pointed cone `C` with apex 0 and extreme rays `r_j` is written as
//!
//! ```text
//! Σ_j μ_j r_j = ω v,   μ_j ≥ 0, ω > 0.
//! ```
//!
//! Construction (eq. (1) applied to `C − v`, which has the single vertex `−v` and the rays
//! `r_j`): `ω` is the dual-pyramid weight of the vertex `−v` and `μ_j = B_j·r_j / |r_j|²`,
//! where `B_j` is the area vector of the facet of the polar dual `d[C − v]` dual to `r_j`.
//! Everything is rational; no square root is taken.
//!
//! Three routes compute the same numbers and are tested equal:
//! - [`Cone::vector_coordinates`]: route (a), area vectors of the polar dual built by the
//!   exact hull engine ([`crate::dual`]);
//! - [`Cone::vector_coordinates_warren`]: route (b), Warren's closed form with ray terms
//!   ([`crate::wachspress`]), which uses the cone's own vertex figure;
//! - [`Cone::vector_coordinates_closed_form`]: the closed forms of MATH.md in dimensions 2
//!   (`μ_1 = 1/Det[r_1, v]`, `μ_2 = 1/Det[v, r_2]`) and 3
//!   (`μ_j = |det(r_{j−1}, r_j, r_{j+1})| / (2 |det(r_{j−1}, r_j, v)| |det(r_j, r_{j+1}, v)|)`).
//!
//! **Boundary.** For `v ≠ 0` on the boundary of `C`, the coordinates are those of the
//! smallest face `G` of `C` containing `v` (a lower-dimensional pointed cone), and `μ_j = 0`
//! for the rays not in `G`. `G` is evaluated in a chart of its linear span: the coordinate
//! projection onto the first independent coordinate axes ([`independent_columns`]). The
//! ratios `μ_j / ω` do not depend on that choice (they are linear invariants); the common
//! scale of `(μ, ω)` does. On a ray (`v = t r_j`), `ω = 1` and `μ_j = t`.
//!
//! **Scales.** `μ_j` refers to the ray vectors as given (an input row `r` and `2r` get
//! coefficients differing by a factor 2), so `Σ μ_j r_j = ω v` holds for [`Cone::rays`].

use crate::coordinates::{Location, Options};
use crate::dual::{polar_dual, DualError, DualPart, DualPlan, DualValues};
use crate::linalg::{det, dot, independent_columns};
use crate::polytope::{Generator, Inequality, Polytope, PolytopeError, RowRole};
use crate::scalar::{ExactScalar, Interval, Scalar};
use crate::wachspress::Wachspress;
use std::cmp::Ordering;

/// Why a cone or a vector cannot be used.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ConeError {
    /// The rows do not describe a full-dimensional polyhedral cone (empty input, wrong row
    /// lengths, duplicate or zero rays, dimension limits).
    #[error("{0}")]
    Polytope(PolytopeError),
    /// The cone contains a line.
    #[error("the cone is not pointed: it contains a line (lineality space of dimension {lineality_dim})")]
    NotPointed {
        /// The dimension of the lineality space.
        lineality_dim: usize,
    },
    /// The rays span a proper subspace.
    #[error("the cone is not full-dimensional: its rays span a subspace of dimension {span_dim} in R^{dim}")]
    NotFullDimensional {
        /// The ambient dimension.
        dim: usize,
        /// The dimension of the linear span of the cone.
        span_dim: usize,
    },
    /// A V-representation row is a point other than the origin.
    #[error("row {row} is a point other than the origin: a cone is given by rays (rows `0 r…`) with apex 0")]
    PointRow {
        /// The row.
        row: usize,
    },
    /// An H-representation row does not pass through the origin.
    #[error("row {row} ({inequality}) does not pass through the origin: a cone is given by inequalities a·y ≤ 0")]
    NotThroughOrigin {
        /// The row.
        row: usize,
        /// The inequality, in words.
        inequality: String,
    },
    /// The vector has the wrong number of coordinates.
    #[error("the vector has {got} coordinates, expected {expected}")]
    WrongDimension {
        /// The dimension of the cone.
        expected: usize,
        /// The number of coordinates given.
        got: usize,
    },
    /// The vector is 0 (the apex): it has no vector coordinates.
    #[error("the vector is 0 (the apex of the cone): vector coordinates need v ≠ 0")]
    ZeroVector,
    /// The vector is outside the cone.
    #[error("the vector is outside the cone: it violates facet {facet} ({inequality})")]
    Outside {
        /// The first violated facet.
        facet: usize,
        /// The facet inequality, in words.
        inequality: String,
    },
    /// The cone has more facets than [`MAX_CONE_FACETS`]: its polar dual would have that
    /// many vertices to triangulate.
    #[error("the cone has {facets} facets, above the limit of {limit}")]
    TooLarge {
        /// The number of facets.
        facets: usize,
        /// The limit.
        limit: usize,
    },
    /// The triangulations of the polar dual of `C − v` need more simplices than
    /// [`crate::dual::MAX_DUAL_SIMPLICES`] (counted from the cone's face lattice before any
    /// exact arithmetic; see [`crate::dual::dual_simplex_count`]).
    #[error("the polar dual of the cone needs more than {limit} simplices in its triangulations (the limit): counted from the face lattice of the cone, before any exact arithmetic, the count passes the limit in {part}")]
    TooManySimplices {
        /// The limit.
        limit: usize,
        /// The face of the polar dual where the count passed the limit.
        part: DualPart,
    },
    /// The interval evaluation ([`Cone::vector_coordinates_interval`]) is limited to
    /// dimension [`crate::dual::MAX_PLAN_DIM`].
    #[error("the interval evaluation of vector coordinates is limited to dimension {limit} (the cone has dimension {dim}); use the exact route")]
    IntervalDimension {
        /// The dimension of the cone.
        dim: usize,
        /// [`crate::dual::MAX_PLAN_DIM`].
        limit: usize,
    },
    /// An internal inconsistency (please report).
    #[error("internal error: {0}")]
    Internal(String),
}

/// A [`DualError`] of the polar dual of a cone: the budget keeps its type, anything else
/// is an internal error (the vector was located inside the cone before).
fn from_dual(e: DualError) -> ConeError {
    match e {
        DualError::TooLarge { limit, part, .. } => ConeError::TooManySimplices { limit, part },
        DualError::PlanDimension { dim, limit } => ConeError::IntervalDimension { dim, limit },
        e => ConeError::Internal(e.to_string()),
    }
}

/// How [`Cone::vector_coordinates_in`] evaluates a [`DualPlan`] at a point, in `F`.
type PlanEval<Q, F> = dyn Fn(&DualPlan<Q>, &[Q]) -> Result<DualValues<F>, DualError>;

/// How [`Cone::vector_coordinates_by`] evaluates a cone at an interior vector: the
/// coefficients on the cone's primitive extreme rays and `ω`.
type Interior<'a, Q, F> = dyn Fn(&Cone<Q>, &[Q]) -> Result<(Vec<F>, F), ConeError> + 'a;

/// The largest number of facets of a cone that [`Cone`] accepts (same bound as
/// [`crate::cdv::MAX_FACETS_AT_A_VERTEX`]).
pub const MAX_CONE_FACETS: usize = 128;

impl From<PolytopeError> for ConeError {
    fn from(e: PolytopeError) -> Self {
        match e {
            PolytopeError::Lineality { lineality_dim } => ConeError::NotPointed { lineality_dim },
            PolytopeError::NotFullDimensional { dim, affine_dim } => {
                ConeError::NotFullDimensional {
                    dim,
                    span_dim: affine_dim,
                }
            }
            other => ConeError::Polytope(other),
        }
    }
}

/// A full-dimensional pointed polyhedral cone with apex 0.
#[derive(Clone, Debug)]
pub struct Cone<Q: ExactScalar> {
    p: Polytope<Q>,
    apex: usize,
    rays: Vec<Vec<Q>>,
    extreme: Vec<Option<usize>>,
    /// `rays[k] = scale[k] · p.rays()[extreme[k]]` (1 for non-extreme rows).
    scale: Vec<Q>,
    /// Warren's closed form of the cone, built on first use by
    /// [`Cone::vector_coordinates_warren`].
    warren: std::sync::OnceLock<Wachspress<Q>>,
    /// The plan of the polar duals `d[C − v]` ([`DualPlan`]), built on first use by
    /// [`Cone::vector_coordinates_interval`].
    plan: std::sync::OnceLock<Result<DualPlan<Q>, DualError>>,
}

/// Vector coordinates `Σ_j μ_j r_j = ω v` of one vector (eq. (4)).
#[derive(Clone, Debug, PartialEq)]
pub struct VectorCoordinates<Q> {
    /// [`Location::Interior`] or [`Location::Boundary`].
    pub location: Location,
    /// `μ_j`, one per entry of [`Cone::rays`] (0 for rays not in the smallest face
    /// containing `v`, and for input rays that are not extreme).
    pub mu: Vec<Q>,
    /// `ω`, the dual-pyramid (Wachspress) weight of the vertex `−v` of `C − v` (eq. (6)).
    pub omega: Q,
    /// The rays (indices into [`Cone::rays`]) of the smallest face containing `v`.
    pub face: Vec<usize>,
}

fn fmt_ineq<Q: Scalar>(a: &[Q], b: &Q) -> String {
    let lhs: Vec<String> = a.iter().map(Q::to_exact_string).collect();
    format!("({})·y ≤ {}", lhs.join(", "), b.to_exact_string())
}

impl<Q: ExactScalar> Cone<Q> {
    /// The cone spanned by `rays` (apex 0). Errors: not pointed, not full-dimensional,
    /// duplicate (positively parallel) or zero rays, empty input.
    ///
    /// ```
    /// use polardual::cone::Cone;
    /// use polardual::{Rational, Scalar};
    /// let q = |v: [i64; 2]| v.iter().map(|&c| Rational::from_i64(c)).collect::<Vec<_>>();
    /// // the quadrant cone(e_1, e_2) and v = (1, 1): μ = (1, 1), ω = 1 (MATH.md, d = 2)
    /// let c = Cone::from_rays(&[q([1, 0]), q([0, 1])]).unwrap();
    /// let vc = c.vector_coordinates(&q([1, 1])).unwrap();
    /// assert_eq!(vc.mu, vec![Rational::one(), Rational::one()]);
    /// assert_eq!(vc.omega, Rational::one());
    /// ```
    pub fn from_rays(rays: &[Vec<Q>]) -> Result<Self, ConeError> {
        let rows: Vec<Generator<Q>> = rays.iter().cloned().map(Generator::Ray).collect();
        Self::from_generators(&rows)
    }

    /// The cone of a V-representation: ray rows, and optionally the apex 0 as a point row.
    /// Any other point row is an error ([`ConeError::PointRow`]). [`Cone::rays`] are the
    /// ray rows, in input order.
    pub fn from_generators(rows: &[Generator<Q>]) -> Result<Self, ConeError> {
        if rows.is_empty() {
            return Err(ConeError::Polytope(PolytopeError::Empty));
        }
        for (row, g) in rows.iter().enumerate() {
            if let Generator::Point(v) = g {
                if v.iter().any(|c| !c.is_zero()) {
                    return Err(ConeError::PointRow { row });
                }
            }
        }
        if !rows.iter().any(Generator::is_ray) {
            return Err(ConeError::Polytope(PolytopeError::Empty));
        }
        // the apex rows (if any) go to the hull engine too, so that its row indices are the
        // input's
        let p = Polytope::from_generators(rows)?;
        let rays: Vec<Vec<Q>> = rows
            .iter()
            .filter(|g| g.is_ray())
            .map(|g| g.coords().to_vec())
            .collect();
        let extreme: Vec<Option<usize>> = rows
            .iter()
            .zip(p.input_roles())
            .filter(|(g, _)| g.is_ray())
            .map(|(_, r)| match r {
                RowRole::Ray(j) => Some(*j),
                _ => None,
            })
            .collect();
        Self::assemble(p, rays, extreme)
    }

    /// The cone `{y : a·y ≤ 0 for every row}`. Every row must have `b = 0`
    /// ([`ConeError::NotThroughOrigin`]). [`Cone::rays`] are the extreme rays, primitive
    /// integer vectors, in the hull engine's order.
    pub fn from_inequalities(rows: &[Inequality<Q>]) -> Result<Self, ConeError> {
        for (row, r) in rows.iter().enumerate() {
            if !r.b.is_zero() {
                return Err(ConeError::NotThroughOrigin {
                    row,
                    inequality: fmt_ineq(&r.a, &r.b),
                });
            }
        }
        let p = Polytope::from_inequalities(rows)?;
        let rays = p.rays().to_vec();
        let extreme = (0..rays.len()).map(Some).collect();
        Self::assemble(p, rays, extreme)
    }

    fn assemble(
        p: Polytope<Q>,
        rays: Vec<Vec<Q>>,
        extreme: Vec<Option<usize>>,
    ) -> Result<Self, ConeError> {
        if p.facets().len() > MAX_CONE_FACETS {
            return Err(ConeError::TooLarge {
                facets: p.facets().len(),
                limit: MAX_CONE_FACETS,
            });
        }
        if p.vertices().len() != 1 || p.vertices()[0].iter().any(|c| !c.is_zero()) {
            return Err(ConeError::Internal(
                "a pointed cone must have the origin as its only vertex".into(),
            ));
        }
        let scale = rays
            .iter()
            .zip(&extreme)
            .map(|(r, e)| match e {
                Some(j) => {
                    let prim = &p.rays()[*j];
                    let k = prim.iter().position(|c| !c.is_zero()).unwrap_or(0);
                    r[k].div(&prim[k])
                }
                None => Q::one(),
            })
            .collect();
        Ok(Cone {
            p,
            apex: 0,
            rays,
            extreme,
            scale,
            warren: std::sync::OnceLock::new(),
            plan: std::sync::OnceLock::new(),
        })
    }

    /// The ambient dimension.
    pub fn dim(&self) -> usize {
        self.p.dim()
    }

    /// The rays that the coordinates refer to (input ray rows, or the extreme rays of an
    /// H-representation).
    pub fn rays(&self) -> &[Vec<Q>] {
        &self.rays
    }

    /// The indices (into [`Cone::rays`]) of the rays that are not extreme.
    pub fn redundant(&self) -> Vec<usize> {
        (0..self.rays.len())
            .filter(|&k| self.extreme[k].is_none())
            .collect()
    }

    /// The cone as a polyhedron (one vertex, the origin, and its extreme rays).
    pub fn polyhedron(&self) -> &Polytope<Q> {
        &self.p
    }

    /// The facets `a·y ≤ 0` of the cone through `v`, or the reason `v` has no coordinates.
    fn locate(&self, v: &[Q]) -> Result<Vec<usize>, ConeError> {
        let d = self.dim();
        if v.len() != d {
            return Err(ConeError::WrongDimension {
                expected: d,
                got: v.len(),
            });
        }
        if v.iter().all(Q::is_zero) {
            return Err(ConeError::ZeroVector);
        }
        let mut on = Vec::new();
        for (f, facet) in self.p.facets().iter().enumerate() {
            match dot(&facet.a, v).sign() {
                Ordering::Greater => {
                    return Err(ConeError::Outside {
                        facet: f,
                        inequality: fmt_ineq(&facet.a, &facet.b),
                    })
                }
                Ordering::Equal => on.push(f),
                Ordering::Less => {}
            }
        }
        Ok(on)
    }

    /// The extreme rays (indices into `p.rays()`) of the smallest face through `on`.
    fn face_of(&self, on: &[usize]) -> Vec<usize> {
        (0..self.p.rays().len())
            .filter(|&r| {
                on.iter()
                    .all(|f| self.p.ray_facets()[r].binary_search(f).is_ok())
            })
            .collect()
    }

    /// Coefficients on the primitive extreme rays → coefficients on [`Cone::rays`].
    fn to_input(
        &self,
        mu_prim: &[Q],
        omega: Q,
        location: Location,
        face_prim: &[usize],
    ) -> VectorCoordinates<Q> {
        self.to_input_in(mu_prim, omega, location, face_prim, &Q::clone)
    }

    /// Vector coordinates of `v` (eqs. (4)–(6)) from the area vectors of the polar dual
    /// `d[C − v]` (route (a)); on the boundary, those of the smallest face containing `v`.
    ///
    /// Errors: [`ConeError::WrongDimension`], [`ConeError::ZeroVector`],
    /// [`ConeError::Outside`], [`ConeError::TooManySimplices`]. Cost: one exact hull in
    /// dimension `d` (the cone's, done once in the constructor) and, per vector, the
    /// triangulations of the polar dual (read off the cone's face lattice, within
    /// [`crate::dual::MAX_DUAL_SIMPLICES`]) with `d + 1` integer determinants per simplex.
    pub fn vector_coordinates(&self, v: &[Q]) -> Result<VectorCoordinates<Q>, ConeError> {
        self.vector_coordinates_by(
            v,
            &|cone, x| {
                let pd = polar_dual(&cone.p, x).map_err(from_dual)?;
                let omega = pd.pyramid_weights[cone.apex].clone();
                Ok((pd.ray_weights, omega))
            },
            &Q::clone,
        )
    }

    /// [`Cone::vector_coordinates`] in the field `F` by the cone's [`DualPlan`] (evaluated by
    /// `eval`, exact values converted by `conv`): the location, the smallest face and its
    /// chart are decided exactly, as on the exact route, and only the numbers are `F`'s.
    fn vector_coordinates_in<F: crate::scalar::Field>(
        &self,
        v: &[Q],
        eval: &PlanEval<Q, F>,
        conv: &dyn Fn(&Q) -> F,
    ) -> Result<VectorCoordinates<F>, ConeError> {
        self.vector_coordinates_by(
            v,
            &|cone, x| {
                let plan = cone
                    .plan
                    .get_or_init(|| DualPlan::new(&cone.p))
                    .as_ref()
                    .map_err(|e| from_dual(e.clone()))?;
                let dv = eval(plan, x).map_err(from_dual)?;
                let omega = dv.pyramid_weights[cone.apex].clone();
                Ok((dv.ray_weights, omega))
            },
            conv,
        )
    }

    /// The one recursion of [`Cone::vector_coordinates`] and [`Cone::vector_coordinates_in`]:
    /// the location, the smallest face through `v` and its chart decided exactly; inside a
    /// cone (this one, or a face's sub-cone) the coefficients on its primitive rays and `ω`
    /// come from `interior`, on a ray they are the exact quotient, converted by `conv`.
    fn vector_coordinates_by<F: crate::scalar::Field>(
        &self,
        v: &[Q],
        interior: &Interior<'_, Q, F>,
        conv: &dyn Fn(&Q) -> F,
    ) -> Result<VectorCoordinates<F>, ConeError> {
        let on = self.locate(v)?;
        if on.is_empty() {
            let (mu, omega) = interior(self, v)?;
            let all: Vec<usize> = (0..self.p.rays().len()).collect();
            return Ok(self.to_input_in(&mu, omega, Location::Interior, &all, conv));
        }
        let face = self.face_of(&on);
        let prim: Vec<Vec<Q>> = face.iter().map(|&r| self.p.rays()[r].clone()).collect();
        let cols = independent_columns(&prim);
        let proj = |u: &[Q]| cols.iter().map(|&c| u[c].clone()).collect::<Vec<Q>>();
        let mut mu_prim: Vec<F> = vec![F::zero(); self.p.rays().len()];
        let omega = if cols.len() == 1 {
            // v = t r on a ray: ω = 1, μ = t (the division exact, then converted)
            let c = cols[0];
            mu_prim[face[0]] = conv(&v[c].div(&prim[0][c]));
            F::one()
        } else {
            let sub = Cone::from_rays(&prim.iter().map(|r| proj(r)).collect::<Vec<_>>())?;
            let vc = sub.vector_coordinates_by(&proj(v), interior, conv)?;
            if vc.location != Location::Interior {
                return Err(ConeError::Internal(
                    "the vector is not interior to its smallest face".into(),
                ));
            }
            for (k, &r) in face.iter().enumerate() {
                mu_prim[r] = vc.mu[k].clone();
            }
            vc.omega
        };
        Ok(self.to_input_in(&mu_prim, omega, Location::Boundary, &face, conv))
    }

    /// [`Cone::to_input`] in the field `F`: the scales are exact, converted by `conv`.
    fn to_input_in<F: crate::scalar::Field>(
        &self,
        mu_prim: &[F],
        omega: F,
        location: Location,
        face_prim: &[usize],
        conv: &dyn Fn(&Q) -> F,
    ) -> VectorCoordinates<F> {
        let mu = self
            .extreme
            .iter()
            .zip(&self.scale)
            .map(|(e, s)| match e {
                Some(j) => mu_prim[*j].div(&conv(s)),
                None => F::zero(),
            })
            .collect();
        let face = (0..self.rays.len())
            .filter(|&k| self.extreme[k].is_some_and(|j| face_prim.contains(&j)))
            .collect();
        VectorCoordinates {
            location,
            mu,
            omega,
            face,
        }
    }

    /// Certified enclosures of [`Cone::vector_coordinates`]: each `μ_j` and `ω` is an
    /// [`Interval`] containing the exact value, computed by the cone's [`DualPlan`] (built on
    /// the first call) from the exact slacks, each enclosed; the location, the smallest face
    /// through `v` and the chart of its span are decided exactly (on the boundary the
    /// recursion into the face's sub-cone runs on that sub-cone's plan).
    ///
    /// Errors: those of [`Cone::vector_coordinates`], and [`ConeError::IntervalDimension`]
    /// above [`crate::dual::MAX_PLAN_DIM`].
    ///
    /// ```
    /// use polardual::cone::Cone;
    /// use polardual::{Rational, Scalar};
    /// let q = |v: [i64; 2]| v.iter().map(|&c| Rational::from_i64(c)).collect::<Vec<_>>();
    /// let c = Cone::from_rays(&[q([1, 0]), q([1, 3])]).unwrap();
    /// let v = q([2, 1]);
    /// let (e, i) = (c.vector_coordinates(&v).unwrap(), c.vector_coordinates_interval(&v).unwrap());
    /// assert!(i.omega.contains_exact(&e.omega));
    /// assert!(i.mu.iter().zip(&e.mu).all(|(b, m)| b.contains_exact(m)));
    /// ```
    pub fn vector_coordinates_interval(
        &self,
        v: &[Q],
    ) -> Result<VectorCoordinates<Interval>, ConeError> {
        self.vector_coordinates_in(v, &|p, x| p.evaluate_interval(x), &Interval::enclose)
    }

    /// [`Cone::vector_coordinates_interval`]'s operation sequence on `f64` (slacks and
    /// constants computed exactly, then rounded to nearest): every result lies in the
    /// corresponding enclosure.
    pub fn vector_coordinates_f64(&self, v: &[Q]) -> Result<VectorCoordinates<f64>, ConeError> {
        self.vector_coordinates_in(v, &|p, x| p.evaluate_f64(x), &|q: &Q| q.to_f64())
    }

    /// [`Cone::vector_coordinates_interval`]'s code on the exact rationals (its test
    /// oracle is [`Cone::vector_coordinates`], which it equals).
    pub fn vector_coordinates_plan(&self, v: &[Q]) -> Result<VectorCoordinates<Q>, ConeError> {
        self.vector_coordinates_in(v, &|p, x| p.evaluate_exact(x), &|q: &Q| q.clone())
    }

    /// The same coordinates from Warren's closed form with ray terms (route (b),
    /// [`crate::wachspress`]): `ω` is the weight of the apex and `μ_j` the ray weights of the
    /// Wachspress coordinates of `C` at `v`.
    pub fn vector_coordinates_warren(&self, v: &[Q]) -> Result<VectorCoordinates<Q>, ConeError> {
        let on = self.locate(v)?;
        let c = self
            .warren
            .get_or_init(|| self.p.wachspress())
            .coordinates(v, &Options::default())
            .map_err(|e| ConeError::Internal(e.to_string()))?;
        let location = if on.is_empty() {
            Location::Interior
        } else {
            Location::Boundary
        };
        let face = self.face_of(&on);
        Ok(self.to_input(
            &c.ray_weights,
            c.weights[self.apex].clone(),
            location,
            &face,
        ))
    }

    /// The closed forms of MATH.md for an interior `v` in dimension 2 or 3; `Ok(None)` in
    /// other dimensions or on the boundary.
    ///
    /// - d = 2, rays `r_1, r_2` counter-clockwise: `μ_1 = 1/Det[r_1, v]`,
    ///   `μ_2 = 1/Det[v, r_2]`, `ω = Det[r_1, r_2] / (Det[r_1, v] Det[v, r_2])`.
    /// - d = 3, rays in cyclic order around the cone, `n_k = r_k × r_{k+1}`:
    ///   `μ_j = |det(r_{j−1}, r_j, r_{j+1})| / (2 |det(r_{j−1}, r_j, v)| |det(r_j, r_{j+1}, v)|)`,
    ///   `ω = Σ_{k=1}^{m−2} |det(n_0, n_k, n_{k+1})| / (2 |n_0·v| |n_k·v| |n_{k+1}·v|)`
    ///   (a fan triangulation of the dual facet of the apex).
    pub fn vector_coordinates_closed_form(
        &self,
        v: &[Q],
    ) -> Result<Option<VectorCoordinates<Q>>, ConeError> {
        let on = self.locate(v)?;
        if !on.is_empty() {
            return Ok(None);
        }
        let r = self.p.rays();
        let m = r.len();
        let all: Vec<usize> = (0..m).collect();
        let det2 = |a: &[Q], b: &[Q]| a[0].mul(&b[1]).sub(&a[1].mul(&b[0]));
        let det3 = |a: &[Q], b: &[Q], c: &[Q]| det(&[a.to_vec(), b.to_vec(), c.to_vec()]);
        let two = Q::from_i64(2);
        match self.dim() {
            2 => {
                if m != 2 {
                    return Err(ConeError::Internal("a pointed 2D cone has two rays".into()));
                }
                let (i1, i2) = if det2(&r[0], &r[1]).sign() == Ordering::Greater {
                    (0, 1)
                } else {
                    (1, 0)
                };
                let (a, b) = (det2(&r[i1], v), det2(v, &r[i2]));
                let mut mu = vec![Q::zero(); 2];
                mu[i1] = a.recip();
                mu[i2] = b.recip();
                let omega = det2(&r[i1], &r[i2]).div(&a.mul(&b));
                Ok(Some(self.to_input(&mu, omega, Location::Interior, &all)))
            }
            3 => {
                let cycle = self.ray_cycle()?;
                let mut mu = vec![Q::zero(); m];
                for k in 0..m {
                    let (a, b, c) = (
                        &r[cycle[(k + m - 1) % m]],
                        &r[cycle[k]],
                        &r[cycle[(k + 1) % m]],
                    );
                    let num = det3(a, b, c).abs();
                    let den = two.mul(&det3(a, b, v).abs()).mul(&det3(b, c, v).abs());
                    mu[cycle[k]] = num.div(&den);
                }
                let cross = |a: &[Q], b: &[Q]| {
                    vec![
                        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
                        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
                        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
                    ]
                };
                let n: Vec<Vec<Q>> = (0..m)
                    .map(|k| cross(&r[cycle[k]], &r[cycle[(k + 1) % m]]))
                    .collect();
                let l: Vec<Q> = n.iter().map(|nk| dot(nk, v).abs()).collect();
                let mut omega = Q::zero();
                for k in 1..m - 1 {
                    let num = det3(&n[0], &n[k], &n[k + 1]).abs();
                    let den = two.mul(&l[0]).mul(&l[k]).mul(&l[k + 1]);
                    omega.add_assign(&num.div(&den));
                }
                Ok(Some(self.to_input(&mu, omega, Location::Interior, &all)))
            }
            _ => Ok(None),
        }
    }

    /// The extreme rays of a 3D cone in cyclic order (consecutive rays share a facet).
    fn ray_cycle(&self) -> Result<Vec<usize>, ConeError> {
        let p = &self.p;
        let m = p.rays().len();
        let bad = || ConeError::Internal("the rays of a 3D cone do not form a cycle".into());
        if m < 3 || p.facets().len() != m {
            return Err(bad());
        }
        let mut cycle = vec![0];
        let mut prev_facet = usize::MAX;
        while cycle.len() < m {
            let cur = *cycle.last().unwrap_or(&0);
            let f = *p.ray_facets()[cur]
                .iter()
                .find(|&&f| f != prev_facet)
                .ok_or_else(bad)?;
            let next = *p.facet_rays()[f]
                .iter()
                .find(|&&r| r != cur)
                .ok_or_else(bad)?;
            if p.facet_rays()[f].len() != 2 || cycle.contains(&next) {
                return Err(bad());
            }
            cycle.push(next);
            prev_facet = f;
        }
        Ok(cycle)
    }
}
