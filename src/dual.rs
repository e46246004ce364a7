//! The polar dual of `P − x`, built geometrically: dual vertices, the dual polytope from the
//! exact hull engine, area vectors of its facets, dual pyramids and the Stokes identity
//! (eq. (1)) — route (a) to the Wachspress weights (eq. (2)).
//!
//! For `x` strictly inside `P` (facets `a_f·y ≤ b_f`, slacks `ℓ_f(x) = b_f − a_f·x > 0`),
//! the polar dual `d[P − x] = {y : y·z ≤ 1 ∀ z ∈ P − x}` has
//!
//! - one vertex `p_f(x) = a_f / ℓ_f(x)` per facet `f` of `P` (and, when `P` is unbounded,
//!   `0` lies on its boundary: `d[P − x] = conv({0} ∪ {p_f})`);
//! - one facet `F*_i` per vertex `v_i`, in the hyperplane `y·(v_i − x) = 1`, with vertex set
//!   `{p_f : f ∋ v_i}`;
//! - one facet `R*_j` per extreme ray `r_j`, in the hyperplane `y·r_j = 0` (it contains 0).
//!
//! This module does **not** use [`crate::wachspress`] nor the vertex figures of `P`. The
//! dual polytope's face structure is `P`'s face lattice reversed; by default
//! ([`DualRoute::Combinatorial`]) it is read off `P` directly, so every triangulation is
//! counted against the simplex budget ([`dual_simplex_count`]) before any exact
//! arithmetic. [`DualRoute::Hull`] ([`polar_dual_by_hull`], used by `verify`) instead
//! builds the dual with [`Polytope::from_vertices`] from the points `p_f` (and 0), matches
//! its facets to the vertices and rays of `P` by their normals, checks them against the
//! theory and triangulates them from the **dual polytope's own** face lattice. Facets are
//! triangulated by pulling triangulations ([`Pull::Max`]), the whole dual by
//! [`Pull::Min`]. Each `(d − 1)`-simplex `(q_0, …, q_{d−1})` of a facet contributes
//!
//! - to the facet's area vector: `cof(q_1 − q_0, …, q_{d−1} − q_0) / (d − 1)!`, oriented
//!   outward (the generalized cross product, see [`crate::linalg::cofactor_vector`]);
//! - to the dual-pyramid weight: `|det(q_0, …, q_{d−1})| / (d − 1)!`, which is
//!   `d · vol(conv(0, q_0, …, q_{d−1}))`.
//!
//! Eq. (1) of the paper, `Σ_i α_i (v_i − x)/|v_i − x| + Σ_j β_j r_j/|r_j| = 0`, is then
//! Stokes' theorem `Σ_i A_i + Σ_j B_j = 0` for the area vectors; with `A_i = w_i (v_i − x)`,
//! `w_i = α_i / |v_i − x|` (eq. (2), the pyramid weight) and `B_j = μ_j r_j`,
//! `μ_j = B_j·r_j / |r_j|²`, everything is rational and is checked with `==` by
//! [`stokes`], [`area_vectors_are_weighted_normals`], [`weights_balance`],
//! [`canonical_function`] (all four: [`check_all`]); the comparison with Warren's closed
//! form of [`crate::wachspress`] (route (b)) is [`crate::check::routes_agree`], where the
//! two routes meet.
//!
//! Cost: a memoized count of the pulling triangulations (pure combinatorics), then the
//! triangulations of each dual facet and of the whole dual polytope (and, for
//! [`DualRoute::Hull`] only, one exact hull in dimension `d` of `#facets(P) (+ 1)`
//! points), and per simplex
//! `d + 1` integer determinants of size `d` on the homogeneous integer coordinates of the
//! dual vertices (fraction-free; the rational formula above is the test oracle).

#[cfg(test)]
use crate::linalg::{cofactor_vector, det};
use crate::linalg::{cofactor_vector_int, det_int, dot, rank, rank_int_of};
use crate::polytope::triangulation::{pulling_triangulation_within, Pull, PullingCounter};
use crate::polytope::{EdgeEnd, Inequality, Polytope, PolytopeError, RowRole};
use crate::progress::Progress;
use crate::scalar::{primitive_integer_vector, ExactInt, ExactScalar, Interval, Scalar};
use std::cmp::Ordering;
use std::collections::HashMap;

/// Why the polar dual of `P − x` cannot be built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DualError {
    /// The point has the wrong number of coordinates.
    #[error("the point has {got} coordinates, expected {expected}")]
    WrongDimension {
        /// The dimension of the polytope.
        expected: usize,
        /// The number of coordinates given.
        got: usize,
    },
    /// The point is not strictly inside `P`: `ℓ_f(x) ≤ 0` for this facet (the first such
    /// facet in facet order). The polar dual of `P − x` is only a polytope with the
    /// vertices `a_f / ℓ_f(x)` when `x` is interior.
    #[error("the point is not strictly inside the polytope: it is on or beyond facet {facet} ({inequality}); the polar dual needs an interior point")]
    NotInterior {
        /// The first facet with `ℓ_f(x) ≤ 0`.
        facet: usize,
        /// The facet inequality, in words.
        inequality: String,
    },
    /// The hull engine rejected the dual vertices: a size limit of the hull engine was
    /// exceeded (e.g. a dimension above the default limit), or an internal error.
    #[error("the hull of the dual vertices failed: {0}")]
    DualHull(PolytopeError),
    /// The dual polytope does not have the structure the theory predicts (an internal
    /// error; please report).
    #[error("internal error: {0}")]
    Internal(String),
    /// The dimension is 0 or above [`MAX_PLAN_DIM`], the largest that [`DualPlan`] (the
    /// interval evaluation) expands its determinants in.
    #[error("the interval evaluation of the polar dual works in dimensions 1 to {limit} (the polytope has dimension {dim}); use the exact route")]
    PlanDimension {
        /// The dimension of the polytope.
        dim: usize,
        /// [`MAX_PLAN_DIM`].
        limit: usize,
    },
    /// The triangulations of the dual facets and of the dual need more simplices than
    /// allowed ([`polar_dual_within`], [`DualOptions::max_simplices`]). Decided from `P`'s
    /// face lattice before any hull or exact arithmetic; a dual facet that is a `k`-cube
    /// alone needs `k!`.
    #[error("the triangulations of the polar dual need more than {limit} simplices (the limit): counted from the face lattice of the polytope, before any exact arithmetic, the count passes the limit in {part} (dimension {part_dim}, {part_vertices} vertices); raise the limit with --max-simplices")]
    TooLarge {
        /// The limit that was exceeded.
        limit: usize,
        /// The triangulation during which the count passed the limit.
        part: DualPart,
        /// The number of vertices of that face of the dual.
        part_vertices: usize,
        /// Its dimension.
        part_dim: usize,
    },
}

/// A face of the dual polytope that [`polar_dual`] triangulates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DualPart {
    /// The dual facet of a vertex or a ray of `P`.
    Facet(DualFacet),
    /// The whole dual polytope (for its volume).
    Whole,
}

impl std::fmt::Display for DualPart {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DualPart::Facet(DualFacet::Vertex(i)) => write!(f, "the dual facet of vertex {i}"),
            DualPart::Facet(DualFacet::Ray(j)) => write!(f, "the dual facet of ray {j}"),
            DualPart::Whole => write!(f, "the whole dual polytope"),
        }
    }
}

/// The default simplex budget of [`polar_dual`] ([`DualOptions::max_simplices`]): about 5 s
/// and 100 MB of exact work.
pub const MAX_DUAL_SIMPLICES: usize = 250_000;

/// What a facet of the dual polytope is dual to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DualFacet {
    /// The facet `F*_i` dual to vertex `v_i` (outward normal a positive multiple of `v_i − x`).
    Vertex(usize),
    /// The facet `R*_j` dual to ray `r_j` (it contains 0; outward normal a positive multiple
    /// of `r_j`).
    Ray(usize),
}

/// The polar dual `d[P − x]` with its area vectors and dual-pyramid weights (eqs. (1), (2)).
///
/// Indices: `i` runs over the vertices of `P`, `j` over its rays, `f` over its facets (all
/// in `P`'s order); "dual vertex" and "dual facet" indices refer to [`PolarDual::dual`].
#[derive(Clone, Debug)]
pub struct PolarDual<Q> {
    /// The ambient dimension `d`.
    pub dim: usize,
    /// The point `x`.
    pub x: Vec<Q>,
    /// The vertices `v_i` of `P`.
    pub vertices: Vec<Vec<Q>>,
    /// The rays `r_j` of `P` (primitive integer directions).
    pub rays: Vec<Vec<Q>>,
    /// The slacks `ℓ_f(x) = b_f − a_f·x > 0`, one per facet of `P`.
    pub slacks: Vec<Q>,
    /// The dual vertices `p_f(x) = a_f / ℓ_f(x)`, one per facet of `P`, in facet order.
    pub dual_vertices: Vec<Vec<Q>>,
    /// The dual polytope `d[P − x]`, built by the exact hull engine from the points
    /// `dual_vertices` (and the origin when `P` is unbounded).
    pub dual: Polytope<Q>,
    /// For each facet `f` of `P`, the index of `p_f` among `dual.vertices()`.
    pub dual_vertex_of_facet: Vec<usize>,
    /// The index of the origin among `dual.vertices()`, if it is a vertex of the dual
    /// (only possible for unbounded `P`).
    pub origin_vertex: Option<usize>,
    /// For each vertex `v_i` of `P`, the index of its dual facet `F*_i` in `dual.facets()`.
    pub vertex_facet_of_dual: Vec<usize>,
    /// For each ray `r_j` of `P`, the index of its dual facet `R*_j` in `dual.facets()`.
    pub ray_facet_of_dual: Vec<usize>,
    /// For each facet of the dual, what it is dual to (the inverse of the two maps above).
    pub dual_facet_kind: Vec<DualFacet>,
    /// For each vertex `v_i`, the pulling triangulation ([`Pull::Max`]) of `F*_i` into
    /// `(d − 1)`-simplices, as sorted lists of dual vertex indices.
    pub triangulations: Vec<Vec<Vec<usize>>>,
    /// For each ray `r_j`, the pulling triangulation of `R*_j`, likewise.
    pub ray_triangulations: Vec<Vec<Vec<usize>>>,
    /// The outward area vectors `A_i` of the dual facets `F*_i` (eq. (1): `α_i` times the
    /// outward unit normal `(v_i − x)/|v_i − x|`), computed from the triangulation.
    pub area_vectors: Vec<Vec<Q>>,
    /// The outward area vectors `B_j` of the dual facets `R*_j` (`β_j r_j/|r_j|` in eq. (1)).
    pub ray_area_vectors: Vec<Vec<Q>>,
    /// The dual-pyramid weights `w_i = d · vol(conv(0, F*_i)) = α_i / |v_i − x|` (eq. (2)),
    /// summed over the same simplices as `area_vectors`.
    pub pyramid_weights: Vec<Q>,
    /// The ray weights `μ_j = B_j·r_j / |r_j|² = β_j / |r_j|`.
    pub ray_weights: Vec<Q>,
    /// `vol(d[P − x])`, from a separate pulling triangulation ([`Pull::Min`]) of the whole
    /// dual polytope.
    pub volume: Q,
}

impl<Q: Scalar> PolarDual<Q> {
    /// The dual vertices `p_f(x) = a_f / ℓ_f(x)`, in facet order of `P`.
    pub fn dual_vertices(&self) -> &[Vec<Q>] {
        &self.dual_vertices
    }
    /// The dual polytope `d[P − x]`.
    pub fn dual(&self) -> &Polytope<Q> {
        &self.dual
    }
    /// The area vectors `A_i` of the facets dual to the vertices (eq. (1)).
    pub fn area_vectors(&self) -> &[Vec<Q>] {
        &self.area_vectors
    }
    /// The area vectors `B_j` of the facets dual to the rays (eq. (1)).
    pub fn ray_area_vectors(&self) -> &[Vec<Q>] {
        &self.ray_area_vectors
    }
    /// The dual-pyramid weights `w_i` (eq. (2)).
    pub fn pyramid_weights(&self) -> &[Q] {
        &self.pyramid_weights
    }
    /// The ray weights `μ_j`.
    pub fn ray_weights(&self) -> &[Q] {
        &self.ray_weights
    }
    /// `vol(d[P − x])`.
    pub fn volume(&self) -> &Q {
        &self.volume
    }
    /// `Σ_i w_i`, which is `d · vol(d[P − x])`: the canonical function of `P` at `x`.
    pub fn total_weight(&self) -> Q {
        self.pyramid_weights.iter().fold(Q::zero(), |s, w| s.add(w))
    }
    /// The Wachspress coordinates `b_i = w_i / Σ_k w_k` (eq. (3)) from the pyramid weights.
    pub fn coordinates(&self) -> Vec<Q> {
        let total = self.total_weight();
        self.pyramid_weights.iter().map(|w| w.div(&total)).collect()
    }
}

/// A facet's triangulation, area vector and pyramid weight.
type FacetTerms<Q> = (Vec<Vec<usize>>, Vec<Q>, Q);

/// An identity check on a polar dual.
type Check<Q> = fn(&PolarDual<Q>) -> Result<(), String>;

fn factorial<Q: Scalar>(n: usize) -> Q {
    (1..=n).fold(Q::one(), |acc, k| acc.mul(&Q::from_i64(k as i64)))
}

fn sub<Q: Scalar>(a: &[Q], b: &[Q]) -> Vec<Q> {
    a.iter().zip(b).map(|(x, y)| x.sub(y)).collect()
}

fn fmt_vec<Q: Scalar>(v: &[Q]) -> String {
    let s: Vec<String> = v.iter().map(Q::to_exact_string).collect();
    format!("({})", s.join(", "))
}

fn fmt_ineq<Q: Scalar>(a: &[Q], b: &Q) -> String {
    format!("{}·y ≤ {}", fmt_vec(a), b.to_exact_string())
}

/// Homogeneous integer coordinates of a point: the primitive integer vector `(h_0, h')`
/// with `h_0 > 0` and `q = h'/h_0`.
fn homogeneous<Q: ExactScalar>(q: &[Q]) -> Vec<Q::Int> {
    let mut v = Vec::with_capacity(q.len() + 1);
    v.push(Q::one());
    v.extend(q.iter().cloned());
    primitive_integer_vector(&v)
}

/// Area vector and pyramid weight of one `(d − 1)`-simplex `(q_0, …, q_{d−1})` of a dual
/// facet: `A = cof(q_1 − q_0, …, q_{d−1} − q_0) / (d − 1)!`, oriented so that
/// `A·(q_0 − c) > 0` for the interior point `c`, and `w = |det(q_0, …, q_{d−1})| / (d − 1)!`.
///
/// Evaluated on the homogeneous integer coordinates `h_k = h_{k0} (1, q_k)` of the points
/// (fraction-free, so that huge rational coordinates stay cheap): with `C` the generalized
/// cross product of `h_0, …, h_{d−1}` in `R^{d+1}`,
/// `det[q_1 − q_0; …; q_{d−1} − q_0; y] = det[(1, q_0); …; (1, q_{d−1}); (0, y)]
/// = (C_1, …, C_d)·y / Π h_{k0}`, and `det(q_0, …, q_{d−1}) = C_0 / Π h_{k0}` up to sign.
/// The rational route ([`simplex_terms_rational`]) is the test oracle for this one.
fn simplex_terms<Q: ExactScalar>(
    h: &[&Vec<Q::Int>],
    hc: &[Q::Int],
    scale: &Q,
) -> Result<(Vec<Q>, Q), DualError> {
    let cof = cofactor_vector_int(h);
    // C·h_c = Π h_{k0} · h_{c0} · (d − 1)! · A·(c − q_0) before orientation
    let side = cof.iter().zip(hc).fold(Q::Int::zero(), |mut acc, (a, b)| {
        acc.add_mul_assign(a, b);
        acc
    });
    let den = h.iter().fold(Q::Int::one(), |acc, hk| acc.mul(&hk[0]));
    let den = Q::from_int(&den).mul(scale);
    let den = match side.sign() {
        Ordering::Less => den,
        Ordering::Greater => den.neg(),
        Ordering::Equal => return Err(degenerate()),
    };
    let area: Vec<Q> = cof[1..].iter().map(|x| Q::from_int(x).div(&den)).collect();
    let pyramid = Q::from_int(&cof[0]).div(&den).abs();
    Ok((area, pyramid))
}

fn degenerate() -> DualError {
    DualError::Internal(
        "a simplex of a dual facet is degenerate or its hyperplane meets the interior point".into(),
    )
}

/// [`simplex_terms`] by rational Gaussian elimination on the points themselves: the naive
/// reference the fraction-free version is tested against.
#[cfg(test)]
fn simplex_terms_rational<Q: Scalar>(
    q: &[&Vec<Q>],
    c: &[Q],
    scale: &Q,
) -> Result<(Vec<Q>, Q), DualError> {
    let q0 = q[0];
    let rows: Vec<Vec<Q>> = q[1..].iter().map(|qk| sub(qk, q0)).collect();
    let mut area: Vec<Q> = cofactor_vector(&rows)
        .iter()
        .map(|x| x.div(scale))
        .collect();
    match dot(&area, &sub(q0, c)).sign() {
        Ordering::Less => area = area.iter().map(Q::neg).collect(),
        Ordering::Greater => {}
        Ordering::Equal => return Err(degenerate()),
    }
    let m: Vec<Vec<Q>> = q.iter().map(|v| v.to_vec()).collect();
    let pyramid = det(&m).abs().div(scale);
    Ok((area, pyramid))
}

impl<Q: ExactScalar> Polytope<Q> {
    /// The polar dual of `P − x` with area vectors and dual pyramids; see [`polar_dual`].
    pub fn polar_dual(&self, x: &[Q]) -> Result<PolarDual<Q>, DualError> {
        polar_dual(self, x)
    }
}

/// How [`polar_dual_with`] obtains the face structure of the dual polytope.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DualRoute {
    /// From the face lattice of `P`, reversed (the theory of the module documentation: one
    /// dual facet per vertex and per ray of `P`, one dual vertex per facet), without a hull
    /// in the dual. The default: the dual's combinatorics is known before any exact
    /// arithmetic, and an exact hull of `#facets(P)` points can cost minutes (the cyclic
    /// polytope C(30, 6) has 3 250 facets).
    #[default]
    Combinatorial,
    /// By the exact hull engine from the dual vertices, whose facets are then matched to
    /// the vertices and rays of `P` by their normals and checked against the theory, and
    /// triangulated from the hull's own face lattice: the independent route that
    /// `verify` ([`crate::check`]) compares with Warren's closed form.
    Hull,
}

/// Options of [`polar_dual_with`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DualOptions {
    /// The largest number of simplices in all the triangulations (one per dual facet and
    /// one of the whole dual; see [`dual_simplex_count`]). Default [`MAX_DUAL_SIMPLICES`].
    pub max_simplices: usize,
    /// How the dual polytope is built. Default [`DualRoute::Combinatorial`].
    pub route: DualRoute,
}

impl Default for DualOptions {
    fn default() -> Self {
        DualOptions {
            max_simplices: MAX_DUAL_SIMPLICES,
            route: DualRoute::Combinatorial,
        }
    }
}

/// The polar dual `d[P − x]` of a full-dimensional pointed polyhedron `P` (bounded or with
/// rays) at a strictly interior point `x`, with the area vectors of its facets and the
/// dual-pyramid weights (eqs. (1), (2)); independent of [`crate::wachspress`].
///
/// Defaults: [`MAX_DUAL_SIMPLICES`], [`DualRoute::Combinatorial`]; see [`polar_dual_with`].
///
/// Errors: [`DualError::WrongDimension`], [`DualError::NotInterior`] (naming the first facet
/// with `ℓ_f(x) ≤ 0`), [`DualError::TooLarge`]; [`DualError::DualHull`] and
/// [`DualError::Internal`] only on an internal bug.
///
/// ```
/// use polardual::{Polytope, Rational, Scalar};
/// use polardual::dual::{polar_dual, stokes};
/// // the square [−1,1]² at 0: the dual is the diamond conv{±e_1, ±e_2}, every pyramid
/// // weight is 2 · area(conv(0, e_1, e_2)) = 1
/// let sq: Vec<Vec<Rational>> = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
///     .iter()
///     .map(|v| v.iter().map(|&c| Rational::from_i64(c)).collect())
///     .collect();
/// let p = Polytope::from_vertices(&sq).unwrap();
/// let d = polar_dual(&p, &[Rational::zero(), Rational::zero()]).unwrap();
/// assert_eq!(d.pyramid_weights, vec![Rational::one(); 4]);
/// assert_eq!(d.volume, Rational::from_i64(2));
/// assert_eq!(stokes(&d), Ok(()));
/// ```
pub fn polar_dual<Q: ExactScalar>(p: &Polytope<Q>, x: &[Q]) -> Result<PolarDual<Q>, DualError> {
    polar_dual_with(p, x, &DualOptions::default(), &Progress::none())
}

/// [`polar_dual`] with a limit on the number of simplices in all its triangulations
/// (one per dual facet and one of the dual); [`DualError::TooLarge`] beyond it, decided
/// from `P`'s face lattice before any exact arithmetic ([`dual_simplex_count`]).
pub fn polar_dual_within<Q: ExactScalar>(
    p: &Polytope<Q>,
    x: &[Q],
    max_simplices: usize,
) -> Result<PolarDual<Q>, DualError> {
    let opts = DualOptions {
        max_simplices,
        ..DualOptions::default()
    };
    polar_dual_with(p, x, &opts, &Progress::none())
}

/// [`polar_dual`] by the exact hull of the dual vertices ([`DualRoute::Hull`]), with the
/// default simplex limit: the route that is independent of `P`'s face lattice.
pub fn polar_dual_by_hull<Q: ExactScalar>(
    p: &Polytope<Q>,
    x: &[Q],
) -> Result<PolarDual<Q>, DualError> {
    let opts = DualOptions {
        route: DualRoute::Hull,
        ..DualOptions::default()
    };
    polar_dual_with(p, x, &opts, &Progress::none())
}

/// The number of simplices in the triangulations that [`polar_dual`] computes (the pulling
/// triangulations of the dual facets and of the whole dual), counted from `P`'s face
/// lattice alone — it does not depend on the point `x`. `Ok(count)` if it is at most
/// `max_simplices`, otherwise [`DualError::TooLarge`]; the cost is that of counting up to
/// `max_simplices + 1`, pure combinatorics.
///
/// ```
/// use polardual::{Polytope, Rational, Scalar};
/// use polardual::dual::dual_simplex_count;
/// // the square's dual is a quadrilateral: 4 facets (segments, 1 simplex each), and
/// // the whole dual cut into 2 triangles
/// let sq: Vec<Vec<Rational>> = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
///     .iter()
///     .map(|v| v.iter().map(|&c| Rational::from_i64(c)).collect())
///     .collect();
/// let p = Polytope::from_vertices(&sq).unwrap();
/// assert_eq!(dual_simplex_count(&p, 6), Ok(6));
/// assert!(dual_simplex_count(&p, 5).is_err());
/// ```
pub fn dual_simplex_count<Q: ExactScalar>(
    p: &Polytope<Q>,
    max_simplices: usize,
) -> Result<usize, DualError> {
    let comb = Combinatorics::of(p);
    let t = comb.triangulate(p, max_simplices, &Progress::none())?;
    Ok(t.size())
}

/// The face structure of `d[P − x]` read off `P`: labels `0..#facets(P)` are the dual
/// vertices `p_f`, label `#facets(P)` the origin when it is a dual vertex; `sets[i]` is the
/// vertex set of `F*_i` (`i < #vertices(P)`), `sets[#vertices(P) + j]` that of `R*_j`.
struct Combinatorics {
    nv: usize,
    nr: usize,
    /// The label of the origin, if it is a vertex of the dual.
    origin: Option<usize>,
    n_labels: usize,
    sets: Vec<Vec<usize>>,
}

impl Combinatorics {
    fn of<Q: ExactScalar>(p: &Polytope<Q>) -> Self {
        let (nv, nr, nf) = (p.vertices().len(), p.rays().len(), p.facets().len());
        // `0 ∈ conv{p_f}` iff some convex combination of the normals a_f vanishes iff the
        // recession cone {z : a_f·z ≤ 0} has an empty interior (Gordan), i.e. iff the
        // rays do not span R^d; otherwise 0 is a vertex of conv({0} ∪ {p_f})
        let origin = (nr > 0 && rank(p.rays()) == p.dim()).then_some(nf);
        let mut sets: Vec<Vec<usize>> = p.vertex_facets().to_vec();
        sets.extend(
            p.ray_facets()
                .iter()
                .map(|fs| fs.iter().copied().chain(origin).collect()),
        );
        Combinatorics {
            nv,
            nr,
            origin,
            n_labels: nf + usize::from(origin.is_some()),
            sets,
        }
    }

    /// The pulling triangulations of every dual facet ([`Pull::Max`]) and of the whole dual
    /// ([`Pull::Min`]) within `max` simplices in all: first counted ([`PullingCounter`],
    /// memoized on faces, so a cube's `k!` simplices cost about `3^k` face visits and a
    /// refusal stops at the first face whose count passes the limit), then generated.
    /// A dual facet `F*_i` is triangulated against its own facets `F*_i ∩ F*_j` (one per
    /// edge of `P` at `v_i`), which gives the same triangulation as the whole list (every
    /// face of a polytope is an intersection of its facets) at a fraction of the cost.
    fn triangulate<Q: ExactScalar>(
        &self,
        p: &Polytope<Q>,
        max: usize,
        progress: &Progress,
    ) -> Result<Triangulations, DualError> {
        let d = p.dim();
        let k = d.saturating_sub(1);
        let neighbours = p.vertex_neighbours();
        let local: Vec<Vec<Vec<usize>>> = (0..self.nv)
            .map(|i| {
                let fi = &self.sets[i];
                neighbours[i]
                    .iter()
                    .map(|e| {
                        let other = match *e {
                            EdgeEnd::Vertex(j) => &self.sets[j],
                            EdgeEnd::Ray(r) => &self.sets[self.nv + r],
                        };
                        fi.iter()
                            .copied()
                            .filter(|f| other.binary_search(f).is_ok())
                            .collect()
                    })
                    .collect()
            })
            .collect();
        let parts: Vec<Part> = (0..self.nv)
            .map(|i| {
                let part = DualPart::Facet(DualFacet::Vertex(i));
                (&self.sets[i][..], &local[i][..], k, Pull::Max, part)
            })
            .chain((0..self.nr).map(|j| {
                let part = DualPart::Facet(DualFacet::Ray(j));
                (
                    &self.sets[self.nv + j][..],
                    &self.sets[..],
                    k,
                    Pull::Max,
                    part,
                )
            }))
            .collect();
        let all: Vec<usize> = (0..self.n_labels).collect();
        let whole = (&all[..], &self.sets[..], d, Pull::Min, DualPart::Whole);
        triangulate_parts(&parts, whole, max, progress)
    }
}

/// A face to triangulate: its labels, a list of sets containing all its facets, its
/// dimension, the pulling rule and what it is.
type Part<'a> = (&'a [usize], &'a [Vec<usize>], usize, Pull, DualPart);

/// Counts (memoized), then generates the pulling triangulations of `parts` and `whole`.
fn triangulate_parts(
    parts: &[Part],
    whole: Part,
    max: usize,
    progress: &Progress,
) -> Result<Triangulations, DualError> {
    let mut count_max = PullingCounter::new(Pull::Max);
    let mut count_min = PullingCounter::new(Pull::Min);
    let mut left = max;
    for &(face, sets, k, pull, part) in parts.iter().chain([&whole]) {
        let counter = match pull {
            Pull::Max => &mut count_max,
            Pull::Min => &mut count_min,
        };
        let n = counter
            .count(face, k, sets, left)
            .ok_or(DualError::TooLarge {
                limit: max,
                part,
                part_vertices: face.len(),
                part_dim: k,
            })?;
        left -= n;
    }
    drop((count_max, count_min));
    let total = (parts.len() + 1) as u64;
    let mut budget = max;
    let mut out = Vec::with_capacity(parts.len() + 1);
    for (done, &(face, sets, k, pull, _)) in parts.iter().chain([&whole]).enumerate() {
        let t =
            pulling_triangulation_within(face, k, sets, pull, &mut budget).ok_or_else(|| {
                DualError::Internal("a triangulation has more simplices than counted".into())
            })?;
        out.push(t);
        progress.report(STAGE_TRIANGULATIONS, done as u64 + 1, total);
    }
    let whole = out.pop().unwrap_or_default();
    let (mut vertex, mut ray) = (Vec::new(), Vec::new());
    for (t, part) in out.into_iter().zip(parts) {
        match part.4 {
            DualPart::Facet(DualFacet::Ray(_)) => ray.push(t),
            _ => vertex.push(t),
        }
    }
    Ok(Triangulations { vertex, ray, whole })
}

/// The triangulations of [`polar_dual`], as sorted label lists.
struct Triangulations {
    vertex: Vec<Vec<Vec<usize>>>,
    ray: Vec<Vec<Vec<usize>>>,
    whole: Vec<Vec<usize>>,
}

impl Triangulations {
    fn size(&self) -> usize {
        self.vertex
            .iter()
            .chain(&self.ray)
            .map(Vec::len)
            .sum::<usize>()
            + self.whole.len()
    }
}

/// Progress stage of the triangulations of [`polar_dual_with`] (one unit per dual facet,
/// and one for the whole dual).
pub const STAGE_TRIANGULATIONS: &str = "dual: triangulations";
/// Progress stage of the exact area vectors and volumes of [`polar_dual_with`] (one unit
/// per simplex).
pub const STAGE_SIMPLICES: &str = "dual: simplices";

/// Pulling triangulations of the facets `sets[vertex_facet[i]]`, `sets[ray_facet[j]]` and
/// of the whole polytope on `n_labels` labels, within `max` simplices in all, each against
/// the whole list `sets`.
fn triangulate(
    sets: &[Vec<usize>],
    vertex_facet: &[usize],
    ray_facet: &[usize],
    n_labels: usize,
    d: usize,
    max: usize,
    progress: &Progress,
) -> Result<Triangulations, DualError> {
    let k = d.saturating_sub(1);
    let vertex = vertex_facet.iter().enumerate().map(|(i, &f)| {
        let part = DualPart::Facet(DualFacet::Vertex(i));
        (&sets[f][..], sets, k, Pull::Max, part)
    });
    let ray = ray_facet.iter().enumerate().map(|(j, &f)| {
        let part = DualPart::Facet(DualFacet::Ray(j));
        (&sets[f][..], sets, k, Pull::Max, part)
    });
    let parts: Vec<Part> = vertex.chain(ray).collect();
    let all: Vec<usize> = (0..n_labels).collect();
    let whole = (&all[..], sets, d, Pull::Min, DualPart::Whole);
    triangulate_parts(&parts, whole, max, progress)
}

/// The edges of a polytope from its incidences (`vertex_facets[u]` sorted facet indices,
/// `facet_vertices[f]` sorted vertex indices): `u` and `w` span an edge iff the facets of
/// `u` through `w` form a set contained in no other such set for another vertex `w'`
/// (then the smallest face containing both is `{u, w}`). Per vertex `u`, the candidates
/// are grouped by that set and each group is tested only against the maximal sets found so
/// far (largest first): `O(Σ_u k_u (log k_u + m_u))` word operations, `k_u` the vertices
/// sharing a facet with `u` and `m_u` the number of maximal sets (the degree of `u` plus
/// repeated sets).
fn edges_of(vertex_facets: &[Vec<usize>], facet_vertices: &[Vec<usize>]) -> Vec<(usize, usize)> {
    let n = vertex_facets.len();
    let mut slot = vec![usize::MAX; n];
    let mut edges = Vec::new();
    let mut cand: Vec<usize> = Vec::new();
    let mut masks: Vec<u64> = Vec::new();
    for (u, fu) in vertex_facets.iter().enumerate() {
        let words = fu.len().div_ceil(64).max(1);
        cand.clear();
        masks.clear();
        for (k, &f) in fu.iter().enumerate() {
            for &w in &facet_vertices[f] {
                if w == u {
                    continue;
                }
                if slot[w] == usize::MAX {
                    slot[w] = cand.len();
                    cand.push(w);
                    masks.extend(std::iter::repeat_n(0, words));
                }
                masks[slot[w] * words + k / 64] |= 1u64 << (k % 64);
            }
        }
        let mask = |s: usize| &masks[s * words..(s + 1) * words];
        let ones = |m: &[u64]| m.iter().map(|x| x.count_ones()).sum::<u32>();
        let mut order: Vec<usize> = (0..cand.len()).collect();
        order.sort_by(|&a, &b| {
            ones(mask(b))
                .cmp(&ones(mask(a)))
                .then_with(|| mask(a).cmp(mask(b)))
        });
        let mut maximal: Vec<usize> = Vec::new();
        let mut start = 0;
        while start < order.len() {
            let m = mask(order[start]);
            let mut end = start + 1;
            while end < order.len() && mask(order[end]) == m {
                end += 1;
            }
            let covered = maximal
                .iter()
                .any(|&t| m.iter().zip(mask(t)).all(|(a, b)| a & !b == 0));
            if !covered {
                maximal.push(order[start]);
                let w = cand[order[start]];
                if end - start == 1 && w > u {
                    edges.push((u, w));
                }
            }
            start = end;
        }
        for &w in &cand {
            slot[w] = usize::MAX;
        }
    }
    edges.sort_unstable();
    edges
}

/// The dual polytope from `P`'s face lattice ([`DualRoute::Combinatorial`]): vertices the
/// points (`p_f` in facet order, then the origin if it is a vertex), facets `F*_i`
/// (`(v_i − x)·y ≤ 1`) in vertex order, then `R*_j` (`r_j·y ≤ 0`) in ray order, each as a
/// primitive integer row.
fn dual_from_combinatorics<Q: ExactScalar>(
    p: &Polytope<Q>,
    x: &[Q],
    comb: &Combinatorics,
    points: &[Vec<Q>],
) -> Polytope<Q> {
    let d = p.dim();
    let nf = p.facets().len();
    let row = |b: Q, a: Vec<Q>| {
        let mut h = Vec::with_capacity(d + 1);
        h.push(b);
        h.extend(a);
        let h = primitive_integer_vector(&h);
        Inequality {
            b: Q::from_int(&h[0]),
            a: h[1..].iter().map(Q::from_int).collect(),
        }
    };
    let mut facets: Vec<Inequality<Q>> = p
        .vertices()
        .iter()
        .map(|v| row(Q::one(), sub(v, x)))
        .collect();
    facets.extend(p.rays().iter().map(|r| row(Q::zero(), r.clone())));
    let facet_vertices = comb.sets.clone();
    let mut vertex_facets = vec![Vec::new(); comb.n_labels];
    for (k, set) in facet_vertices.iter().enumerate() {
        for &l in set {
            vertex_facets[l].push(k);
        }
    }
    let edges = edges_of(&vertex_facets, &facet_vertices);
    let mut input_roles: Vec<RowRole> = (0..nf).map(RowRole::Vertex).collect();
    if !p.is_bounded() {
        input_roles.push(match comb.origin {
            Some(k) => RowRole::Vertex(k),
            None => RowRole::RedundantGenerator,
        });
    }
    let mut vertices: Vec<Vec<Q>> = points[..nf].to_vec();
    if comb.origin.is_some() {
        vertices.push(vec![Q::zero(); d]);
    }
    Polytope {
        dim: d,
        vertices,
        rays: Vec::new(),
        facet_rays: vec![Vec::new(); facets.len()],
        facets,
        facet_vertices,
        vertex_facets,
        ray_facets: Vec::new(),
        edges,
        ray_edges: Vec::new(),
        input_roles,
    }
}

/// The dual polytope by the exact hull ([`DualRoute::Hull`]), its facets matched to the
/// vertices and rays of `P` and checked against `comb`: `(dual, origin vertex, facet of
/// each vertex, facet of each ray, kind of each facet)`.
#[allow(clippy::type_complexity)]
fn dual_by_hull<Q: ExactScalar>(
    p: &Polytope<Q>,
    x: &[Q],
    points: &[Vec<Q>],
) -> Result<
    (
        Polytope<Q>,
        Option<usize>,
        Vec<usize>,
        Vec<usize>,
        Vec<DualFacet>,
    ),
    DualError,
> {
    let nf = p.facets().len();
    let dual = Polytope::from_vertices(points).map_err(DualError::DualHull)?;
    if !dual.is_bounded() {
        return Err(DualError::Internal(
            "the hull of the dual vertices has rays".into(),
        ));
    }
    let roles = dual.input_roles();
    let mut dual_vertex_of_facet = Vec::with_capacity(nf);
    for (f, role) in roles.iter().take(nf).enumerate() {
        match *role {
            RowRole::Vertex(k) => dual_vertex_of_facet.push(k),
            _ => {
                return Err(DualError::Internal(format!(
                    "the dual point p_{f} = {} of facet {f} is not a vertex of the dual",
                    fmt_vec(&points[f])
                )))
            }
        }
    }
    if dual_vertex_of_facet
        .iter()
        .enumerate()
        .any(|(f, &k)| f != k)
    {
        return Err(DualError::Internal(
            "the hull reordered the dual vertices".into(),
        ));
    }
    let origin_vertex = match roles.get(nf) {
        Some(RowRole::Vertex(k)) => Some(*k),
        _ => None,
    };
    let n_dual_vertices = nf + usize::from(origin_vertex.is_some());
    if dual.vertices().len() != n_dual_vertices {
        return Err(DualError::Internal(format!(
            "the dual has {} vertices, expected {n_dual_vertices}",
            dual.vertices().len()
        )));
    }

    // match the dual facets to the vertices and rays of P by their normals
    let key = |v: &[Q]| primitive_integer_vector(v);
    let mut by_vertex: HashMap<Vec<Q::Int>, usize> = HashMap::new();
    for (i, v) in p.vertices().iter().enumerate() {
        by_vertex.insert(key(&sub(v, x)), i);
    }
    let by_ray: HashMap<Vec<Q::Int>, usize> = p
        .rays()
        .iter()
        .enumerate()
        .map(|(j, r)| (key(r), j))
        .collect();
    let nv = p.vertices().len();
    let nr = p.rays().len();
    let mut vertex_facet_of_dual = vec![usize::MAX; nv];
    let mut ray_facet_of_dual = vec![usize::MAX; nr];
    let mut dual_facet_kind = Vec::with_capacity(dual.facets().len());
    for (k, g) in dual.facets().iter().enumerate() {
        let dir = key(&g.a);
        let mut expected: Vec<usize>;
        let kind = match g.b.sign() {
            Ordering::Greater => {
                let Some(&i) = by_vertex.get(&dir) else {
                    return Err(DualError::Internal(format!(
                        "dual facet {k} ({}) has a normal parallel to no v_i − x",
                        fmt_ineq(&g.a, &g.b)
                    )));
                };
                if vertex_facet_of_dual[i] != usize::MAX {
                    return Err(DualError::Internal(format!(
                        "vertex {i} is dual to two facets of the dual"
                    )));
                }
                vertex_facet_of_dual[i] = k;
                expected = p.vertex_facets()[i].clone();
                DualFacet::Vertex(i)
            }
            Ordering::Equal => {
                let Some(&j) = by_ray.get(&dir) else {
                    return Err(DualError::Internal(format!(
                        "dual facet {k} ({}) contains 0 but its normal is parallel to no ray",
                        fmt_ineq(&g.a, &g.b)
                    )));
                };
                if ray_facet_of_dual[j] != usize::MAX {
                    return Err(DualError::Internal(format!(
                        "ray {j} is dual to two facets of the dual"
                    )));
                }
                ray_facet_of_dual[j] = k;
                expected = p.ray_facets()[j]
                    .iter()
                    .copied()
                    .chain(origin_vertex)
                    .collect();
                DualFacet::Ray(j)
            }
            Ordering::Less => {
                return Err(DualError::Internal(format!(
                    "dual facet {k} ({}) excludes the origin",
                    fmt_ineq(&g.a, &g.b)
                )))
            }
        };
        expected.sort_unstable();
        if dual.facet_vertices()[k] != expected {
            return Err(DualError::Internal(format!(
                "dual facet {k}, dual to {kind:?}, has vertices {:?}, expected {expected:?}",
                dual.facet_vertices()[k]
            )));
        }
        dual_facet_kind.push(kind);
    }
    if let Some(i) = vertex_facet_of_dual.iter().position(|&k| k == usize::MAX) {
        return Err(DualError::Internal(format!(
            "vertex {i} of P is dual to no facet of the dual"
        )));
    }
    if let Some(j) = ray_facet_of_dual.iter().position(|&k| k == usize::MAX) {
        return Err(DualError::Internal(format!(
            "ray {j} of P is dual to no facet of the dual"
        )));
    }
    Ok((
        dual,
        origin_vertex,
        vertex_facet_of_dual,
        ray_facet_of_dual,
        dual_facet_kind,
    ))
}

/// [`polar_dual`] with options and progress reports ([`STAGE_TRIANGULATIONS`] per dual
/// facet, [`STAGE_SIMPLICES`] per simplex).
///
/// Order of the work: the point is checked (one slack per facet), then every triangulation
/// is computed from `P`'s face lattice within `opts.max_simplices` ([`DualError::TooLarge`]
/// otherwise, before any hull or exact determinant), then the dual polytope is built
/// ([`DualRoute`]) and the exact area vectors, pyramid weights and volume are summed over
/// the simplices (`d + 1` integer determinants of size `d` each).
pub fn polar_dual_with<Q: ExactScalar>(
    p: &Polytope<Q>,
    x: &[Q],
    opts: &DualOptions,
    progress: &Progress,
) -> Result<PolarDual<Q>, DualError> {
    let d = p.dim();
    // slacks and dual vertices
    let slacks = slacks_of(d, p.facets(), x)?;
    // the budget, from P's face lattice alone, before anything exact
    let comb = Combinatorics::of(p);
    let tri = comb.triangulate(p, opts.max_simplices, progress)?;

    let dual_vertices: Vec<Vec<Q>> = p
        .facets()
        .iter()
        .zip(&slacks)
        .map(|(facet, s)| facet.a.iter().map(|a| a.div(s)).collect())
        .collect();
    let (nv, nr) = (p.vertices().len(), p.rays().len());
    let mut points = dual_vertices.clone();
    if !p.is_bounded() {
        points.push(vec![Q::zero(); d]);
    }
    let (dual, origin_vertex, vertex_facet_of_dual, ray_facet_of_dual, dual_facet_kind, tri) =
        match opts.route {
            DualRoute::Combinatorial => {
                let dual = dual_from_combinatorics(p, x, &comb, &points);
                let kinds = (0..nv)
                    .map(DualFacet::Vertex)
                    .chain((0..nr).map(DualFacet::Ray))
                    .collect();
                let (vf, rf) = ((0..nv).collect(), (nv..nv + nr).collect());
                (dual, comb.origin, vf, rf, kinds, tri)
            }
            DualRoute::Hull => {
                let (dual, origin, vf, rf, kinds) = dual_by_hull(p, x, &points)?;
                if origin != comb.origin {
                    return Err(DualError::Internal(format!(
                        "the hull says the origin is {}a dual vertex, the face lattice of P says otherwise",
                        if origin.is_some() { "" } else { "not " }
                    )));
                }
                // the triangulations again, from the hull's own face lattice
                let n = dual.vertices().len();
                let tri = triangulate(
                    dual.facet_vertices(),
                    &vf,
                    &rf,
                    n,
                    d,
                    opts.max_simplices,
                    &Progress::none(),
                )?;
                (dual, origin, vf, rf, kinds, tri)
            }
        };
    let dual_vertex_of_facet: Vec<usize> = (0..p.facets().len()).collect();

    // homogeneous integer coordinates of the dual vertices, and an interior point of the
    // dual: the centroid of d + 1 affinely independent dual vertices (chosen greedily), which
    // is interior to that simplex, hence to the dual
    let hom: Vec<Vec<Q::Int>> = dual.vertices().iter().map(|v| homogeneous(v)).collect();
    let mut basis: Vec<usize> = Vec::with_capacity(d + 1);
    for k in 0..hom.len() {
        basis.push(k);
        if rank_int_of(&hom, basis.iter().copied()) < basis.len() {
            basis.pop();
        }
        if basis.len() == d + 1 {
            break;
        }
    }
    if basis.len() != d + 1 {
        return Err(DualError::Internal(
            "the dual vertices are not affinely spanning".into(),
        ));
    }
    let n = Q::from_i64(basis.len() as i64);
    let mut c = vec![Q::zero(); d];
    for &k in &basis {
        for (ck, vk) in c.iter_mut().zip(&dual.vertices()[k]) {
            ck.add_assign(vk);
        }
    }
    let c: Vec<Q> = c.iter().map(|ck| ck.div(&n)).collect();
    let hc = homogeneous(&c);

    let scale = factorial::<Q>(d - 1);
    let total = tri.size() as u64;
    let mut done = 0u64;
    let mut facet_terms = |simplices: Vec<Vec<usize>>,
                           kind: DualFacet|
     -> Result<FacetTerms<Q>, DualError> {
        let mut area = vec![Q::zero(); d];
        let mut weight = Q::zero();
        for s in &simplices {
            if s.len() != d {
                return Err(DualError::Internal(format!(
                    "the triangulation of the dual facet of {kind:?} has a cell {s:?} that is not a (d−1)-simplex"
                )));
            }
            let h: Vec<&Vec<Q::Int>> = s.iter().map(|&l| &hom[l]).collect();
            let (a, w) = simplex_terms::<Q>(&h, &hc, &scale)?;
            for (ak, sk) in area.iter_mut().zip(&a) {
                ak.add_assign(sk);
            }
            weight.add_assign(&w);
            done += 1;
            progress.report(STAGE_SIMPLICES, done, total);
        }
        Ok((simplices, area, weight))
    };

    let mut triangulations = Vec::with_capacity(nv);
    let mut area_vectors = Vec::with_capacity(nv);
    let mut pyramid_weights = Vec::with_capacity(nv);
    for (i, t) in tri.vertex.into_iter().enumerate() {
        let (t, a, w) = facet_terms(t, DualFacet::Vertex(i))?;
        triangulations.push(t);
        area_vectors.push(a);
        pyramid_weights.push(w);
    }
    let mut ray_triangulations = Vec::with_capacity(nr);
    let mut ray_area_vectors = Vec::with_capacity(nr);
    let mut ray_weights = Vec::with_capacity(nr);
    for (j, t) in tri.ray.into_iter().enumerate() {
        let (t, b, _) = facet_terms(t, DualFacet::Ray(j))?;
        let r = &p.rays()[j];
        let mu = dot(&b, r).div(&dot(r, r));
        ray_triangulations.push(t);
        ray_area_vectors.push(b);
        ray_weights.push(mu);
    }

    // the volume of the dual from its own triangulation, pulled from its first vertex
    let dfact = factorial::<Q>(d);
    let mut volume = Q::zero();
    for s in tri.whole {
        if s.len() != d + 1 {
            return Err(DualError::Internal(format!(
                "the triangulation of the dual has a cell {s:?} that is not a d-simplex"
            )));
        }
        // det[q_1 − q_0; …; q_d − q_0] = det[(1, q_k)]_k = det[h_k]_k / Π h_{k0}
        let rows: Vec<Vec<Q::Int>> = s.iter().map(|&l| hom[l].clone()).collect();
        let den = s.iter().fold(Q::Int::one(), |acc, &l| acc.mul(&hom[l][0]));
        let den = Q::from_int(&den).mul(&dfact);
        volume.add_assign(&Q::from_int(&det_int(&rows).abs()).div(&den));
        done += 1;
        progress.report(STAGE_SIMPLICES, done, total);
    }

    Ok(PolarDual {
        dim: d,
        x: x.to_vec(),
        vertices: p.vertices().to_vec(),
        rays: p.rays().to_vec(),
        slacks,
        dual_vertices,
        dual,
        dual_vertex_of_facet,
        origin_vertex,
        vertex_facet_of_dual,
        ray_facet_of_dual,
        dual_facet_kind,
        triangulations,
        ray_triangulations,
        area_vectors,
        ray_area_vectors,
        pyramid_weights,
        ray_weights,
        volume,
    })
}

/// The exact slacks `ℓ_f(x) = b_f − a_f·x` of `P` at `x`, all `> 0`, or the error of
/// [`polar_dual`] for a point that is not strictly inside ([`DualError::WrongDimension`],
/// [`DualError::NotInterior`] naming the first facet with `ℓ_f(x) ≤ 0`).
pub fn interior_slacks<Q: ExactScalar>(p: &Polytope<Q>, x: &[Q]) -> Result<Vec<Q>, DualError> {
    slacks_of(p.dim(), p.facets(), x)
}

fn slacks_of<Q: ExactScalar>(
    d: usize,
    facets: &[Inequality<Q>],
    x: &[Q],
) -> Result<Vec<Q>, DualError> {
    if x.len() != d {
        return Err(DualError::WrongDimension {
            expected: d,
            got: x.len(),
        });
    }
    let mut slacks = Vec::with_capacity(facets.len());
    for (f, facet) in facets.iter().enumerate() {
        let s = facet.b.sub(&dot(&facet.a, x));
        if s.sign() != Ordering::Greater {
            return Err(DualError::NotInterior {
                facet: f,
                inequality: fmt_ineq(&facet.a, &facet.b),
            });
        }
        slacks.push(s);
    }
    Ok(slacks)
}

/// The largest dimension that [`DualPlan`] evaluates: its determinants are expanded over
/// column subsets (`2^(d+1)` minors per simplex), which is cheap up to here.
pub const MAX_PLAN_DIM: usize = 12;

/// One simplex of a [`DualPlan`]: its labels (dual vertices `p_f` by facet index `f`, the
/// origin by `#facets(P)`) and the signs decided exactly once, at the reference point.
#[derive(Clone, Debug, PartialEq, Eq)]
struct PlanSimplex {
    labels: Vec<usize>,
    /// The generalized cross product of the simplex points the cofactors give points
    /// inward (so it is negated to be the outward area vector); for a `d`-simplex of the
    /// whole dual, the determinant is negative.
    flip_area: bool,
    /// The cofactor `C_0` (`det(q_0, …, q_{d−1})` up to a positive factor) is negative, so
    /// the pyramid weight is `−C_0 / den` (vertex facets only).
    flip_weight: bool,
}

/// The per-polytope plan of the polar dual's evaluation in any [`crate::Field`]: the
/// combinatorics of `d[P − x]` read off `P`'s face lattice, the pulling triangulations of
/// its facets and of the whole dual, and the orientation of every simplex, all decided
/// **exactly, once**. None of it depends on the interior point `x`
/// (proofs/interval-inclusion.md, "The polar dual and the cone"): so
/// [`DualPlan::evaluate`] takes the slacks `ℓ_f(x)` and only adds, subtracts, multiplies
/// and divides — no comparison, no equality test, no absolute value — and runs unchanged on
/// exact rationals, on `f64` and on [`Interval`].
///
/// Route: with the homogeneous rows `h_f = (ℓ_f, a_f) = ℓ_f (1, p_f)` (no division), each
/// `(d − 1)`-simplex has the cofactors `C` of its `d × (d + 1)` matrix (expanded over
/// column subsets): area vector `±(C_1, …, C_d) / (Π ℓ · (d − 1)!)`, pyramid
/// weight `±C_0 / (Π ℓ · (d − 1)!)`; each `d`-simplex of the dual the volume
/// `±det / (Π ℓ · d!)`; the signs are the plan's. These are the formulas of
/// [`polar_dual_with`], on rows that differ from its primitive integer rows by positive
/// factors, which cancel.
///
/// ```
/// use polardual::{Interval, Polytope, Rational, Scalar};
/// use polardual::dual::{polar_dual, DualPlan};
/// let q = |v: &[i64]| v.iter().map(|&c| Rational::from_i64(c)).collect::<Vec<_>>();
/// let sq: Vec<Vec<Rational>> = [[-1, -1], [1, -1], [1, 1], [-1, 1]].iter().map(|v| q(v)).collect();
/// let p = Polytope::from_vertices(&sq).unwrap();
/// let plan = DualPlan::new(&p).unwrap();
/// let x = vec![Rational::from_ratio(1, 3), Rational::from_ratio(-1, 5)];
/// let exact = polar_dual(&p, &x).unwrap();
/// // the generic code on rationals is the exact route
/// assert_eq!(plan.evaluate_exact(&x).unwrap().pyramid_weights, exact.pyramid_weights);
/// // on intervals, every enclosure contains the exact value
/// let iv = plan.evaluate_interval(&x).unwrap();
/// assert!(iv.volume.contains_exact(&exact.volume));
/// ```
#[derive(Clone, Debug)]
pub struct DualPlan<Q> {
    dim: usize,
    /// The facets of `P` (for the exact slacks).
    facets: Vec<Inequality<Q>>,
    /// The rays of `P`, and `r_j · r_j`.
    rays: Vec<Vec<Q>>,
    ray_norms: Vec<Q>,
    /// Whether the origin is a dual vertex (label `#facets(P)`).
    origin: bool,
    vertex: Vec<Vec<PlanSimplex>>,
    ray: Vec<Vec<PlanSimplex>>,
    whole: Vec<PlanSimplex>,
    /// Per label, the mask of its structurally non-zero homogeneous columns (the slack or
    /// the origin's 1 in column 0, the non-zero entries of `a_f` after it), known exactly.
    nonzero: Vec<u32>,
    /// The column subsets by size (`levels[k]`: the masks with `k` bits of `d + 1`).
    levels: Vec<Vec<u32>>,
    /// The exact constants enclosed, built on the first [`DualPlan::evaluate_interval`].
    interval: std::sync::OnceLock<PlanConstants<Interval>>,
}

/// The constants of a [`DualPlan`] in a field `F`: the facet normals `a_f`, the rays
/// `r_j`, `r_j·r_j`, `(d − 1)!` and `d!`.
#[derive(Clone, Debug)]
pub struct PlanConstants<F> {
    normals: Vec<Vec<F>>,
    rays: Vec<Vec<F>>,
    ray_norms: Vec<F>,
    facet_scale: F,
    whole_scale: F,
}

/// The numbers of a polar dual evaluated by [`DualPlan::evaluate`] in a field `F`, with the
/// meanings (and indices) of the fields of [`PolarDual`] of the same names.
#[derive(Clone, Debug, PartialEq)]
pub struct DualValues<F> {
    /// The dual vertices `p_f = a_f / ℓ_f`, in facet order.
    pub dual_vertices: Vec<Vec<F>>,
    /// The outward area vectors `A_i` of the dual facets `F*_i`.
    pub area_vectors: Vec<Vec<F>>,
    /// The outward area vectors `B_j` of the dual facets `R*_j`.
    pub ray_area_vectors: Vec<Vec<F>>,
    /// The dual-pyramid weights `w_i` (eq. (2)).
    pub pyramid_weights: Vec<F>,
    /// The ray weights `μ_j = B_j·r_j / |r_j|²`.
    pub ray_weights: Vec<F>,
    /// `vol(d[P − x])`.
    pub volume: F,
    /// Whether the origin is a vertex of the dual (only for unbounded `P`, when its rays
    /// span `R^d`), as [`PolarDual::origin_vertex`]`.is_some()`.
    pub origin_is_dual_vertex: bool,
}

impl<F: crate::scalar::Field> DualValues<F> {
    /// The Wachspress coordinates `w_i / Σ_k w_k` (eq. (3)), as [`PolarDual::coordinates`].
    pub fn coordinates(&self) -> Vec<F> {
        let total = self.pyramid_weights.iter().fold(F::zero(), |s, w| s.add(w));
        self.pyramid_weights.iter().map(|w| w.div(&total)).collect()
    }
}

/// The cofactor expansion of the first `m` rows of `rows` (each of `n = levels.len() − 1`
/// columns) over column subsets: `minor[S]` for every mask `S` of `k ≤ m` columns is the
/// determinant of the first `k` rows on the columns `S`, expanded along row `k − 1` (no
/// pivot, hence no decision on a value). Terms on a structurally zero entry
/// (`nonzero[row]`) are skipped: a decision on exact data, not on the values.
/// `O(Σ_k C(n, k) · k)` products.
fn minors<F: crate::scalar::Field>(
    rows: &[&[F]],
    nonzero: &[u32],
    levels: &[Vec<u32>],
    minor: &mut [F],
) {
    minor[0] = F::one();
    for (k, (row, &nz)) in rows.iter().zip(nonzero).enumerate() {
        for &mask in &levels[k + 1] {
            let mut acc = F::zero();
            let mut bits = mask & nz;
            while bits != 0 {
                let j = bits.trailing_zeros();
                bits &= bits - 1;
                // the position of column j in the subset decides the sign of its cofactor
                let t = (mask & ((1u32 << j) - 1)).count_ones() as usize;
                let term = row[j as usize].mul(&minor[(mask ^ (1u32 << j)) as usize]);
                if (k + t).is_multiple_of(2) {
                    acc.add_assign(&term);
                } else {
                    acc.sub_assign(&term);
                }
            }
            minor[mask as usize] = acc;
        }
    }
}

/// The cofactors `C_j = (−1)^j det(H without column j)` of the `d × (d + 1)` matrix `H`
/// whose minors [`minors`] left in `minor`: `(C_1, …, C_d)` is the generalized cross
/// product of the rows' differences, `C_0` the determinant of their last `d` columns.
fn cofactors<F: crate::scalar::Field>(n: usize, minor: &[F]) -> Vec<F> {
    let full = (1u32 << n) - 1;
    (0..n)
        .map(|j| {
            let m = &minor[(full ^ (1u32 << j)) as usize];
            if j.is_multiple_of(2) {
                m.clone()
            } else {
                m.neg()
            }
        })
        .collect()
}

impl<Q: ExactScalar> DualPlan<Q> {
    /// The plan of `P` with the default simplex budget ([`MAX_DUAL_SIMPLICES`]).
    ///
    /// Errors as [`DualPlan::new_within`].
    pub fn new(p: &Polytope<Q>) -> Result<Self, DualError> {
        Self::new_within(p, MAX_DUAL_SIMPLICES)
    }

    /// The plan of `P`: [`polar_dual`]'s combinatorics and triangulations (within
    /// `max_simplices`, [`DualError::TooLarge`] beyond, counted before any arithmetic), and
    /// the orientation of each simplex, decided exactly at the reference point
    /// [`DualPlan::reference_point`]. [`DualError::PlanDimension`] above
    /// [`MAX_PLAN_DIM`] dimensions; [`DualError::Internal`]
    /// if a simplex is degenerate there (a bug: it cannot be, see the type's documentation).
    ///
    /// Cost: that of the triangulations plus one exact evaluation.
    pub fn new_within(p: &Polytope<Q>, max_simplices: usize) -> Result<Self, DualError> {
        let d = p.dim();
        if d > MAX_PLAN_DIM || d == 0 {
            return Err(DualError::PlanDimension {
                dim: d,
                limit: MAX_PLAN_DIM,
            });
        }
        let comb = Combinatorics::of(p);
        let tri = comb.triangulate(p, max_simplices, &Progress::none())?;
        let n = d + 1;
        let mut levels = vec![Vec::new(); n + 1];
        for mask in 0u32..(1 << n) {
            levels[mask.count_ones() as usize].push(mask);
        }
        let nz_of = |a: &[Q]| {
            a.iter()
                .enumerate()
                .filter(|(_, c)| !c.is_zero())
                .fold(1u32, |m, (k, _)| m | (1 << (k + 1)))
        };
        let mut nonzero: Vec<u32> = p.facets().iter().map(|f| nz_of(&f.a)).collect();
        if comb.origin.is_some() {
            nonzero.push(1);
        }
        let simplex = |labels: Vec<usize>| PlanSimplex {
            labels,
            flip_area: false,
            flip_weight: false,
        };
        let mut plan = DualPlan {
            dim: d,
            facets: p.facets().to_vec(),
            rays: p.rays().to_vec(),
            ray_norms: p.rays().iter().map(|r| dot(r, r)).collect(),
            origin: comb.origin.is_some(),
            vertex: tri
                .vertex
                .into_iter()
                .map(|t| t.into_iter().map(simplex).collect())
                .collect(),
            ray: tri
                .ray
                .into_iter()
                .map(|t| t.into_iter().map(simplex).collect())
                .collect(),
            whole: tri.whole.into_iter().map(simplex).collect(),
            nonzero,
            levels,
            interval: std::sync::OnceLock::new(),
        };
        let cells = plan
            .vertex
            .iter()
            .chain(&plan.ray)
            .flatten()
            .map(|s| (s, d));
        for (s, want) in cells.chain(plan.whole.iter().map(|s| (s, d + 1))) {
            if s.labels.len() != want {
                return Err(DualError::Internal(format!(
                    "a cell {:?} of a triangulation of the dual is not a simplex",
                    s.labels
                )));
            }
        }
        let x0 = plan.reference_point(p);
        let signs = plan.orientations(&x0)?;
        let mut it = signs.into_iter();
        for s in plan
            .vertex
            .iter_mut()
            .chain(plan.ray.iter_mut())
            .flatten()
            .chain(plan.whole.iter_mut())
        {
            let (a, w) = it
                .next()
                .ok_or_else(|| DualError::Internal("orientation count".into()))?;
            s.flip_area = a;
            s.flip_weight = w;
        }
        Ok(plan)
    }

    /// The reference point where the orientations are decided: the vertex centroid of `P`
    /// plus the sum of its rays, strictly inside `P` (a facet holding it with equality
    /// would hold every vertex and every ray, so `P` would lie in its hyperplane).
    pub fn reference_point(&self, p: &Polytope<Q>) -> Vec<Q> {
        let d = self.dim;
        let nv = Q::from_i64(p.vertices().len() as i64);
        let mut c = vec![Q::zero(); d];
        for v in p.vertices() {
            for (ck, vk) in c.iter_mut().zip(v) {
                ck.add_assign(vk);
            }
        }
        let mut c: Vec<Q> = c.iter().map(|ck| ck.div(&nv)).collect();
        for r in p.rays() {
            for (ck, rk) in c.iter_mut().zip(r) {
                ck.add_assign(rk);
            }
        }
        c
    }

    /// The dimension `d`.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The number of simplices in the plan's triangulations.
    pub fn simplex_count(&self) -> usize {
        self.vertex
            .iter()
            .chain(&self.ray)
            .map(Vec::len)
            .sum::<usize>()
            + self.whole.len()
    }

    /// The exact slacks `ℓ_f(x) = b_f − a_f·x`, all `> 0`, or the error of
    /// [`polar_dual`] ([`DualError::WrongDimension`], [`DualError::NotInterior`]): the
    /// interior test stays exact.
    pub fn slacks(&self, x: &[Q]) -> Result<Vec<Q>, DualError> {
        slacks_of(self.dim, &self.facets, x)
    }

    /// The orientation of every simplex at the interior point `x`, decided exactly, in plan
    /// order (vertex facets, ray facets, the whole dual): `(flip_area, flip_weight)`.
    /// [`DualError::Internal`] if one is degenerate (zero).
    fn orientations(&self, x: &[Q]) -> Result<Vec<(bool, bool)>, DualError> {
        let slacks = self.slacks(x)?;
        let k = self.constants(&|q: &Q| q.clone());
        let rows = self.rows(&k, &slacks);
        let n = self.dim + 1;
        let mut minor = vec![Q::zero(); 1 << n];
        let mut out = Vec::with_capacity(self.simplex_count());
        let sign = |q: &Q| match q.sign() {
            Ordering::Equal => Err(degenerate()),
            o => Ok(o == Ordering::Less),
        };
        for (facet, simplices) in self.vertex.iter().chain(&self.ray).enumerate() {
            // the outward normal of the dual facet: v_i − x, or r_j
            let nv = self.vertex.len();
            for s in simplices {
                let r: Vec<&[Q]> = s.labels.iter().map(|&l| &rows[l][..]).collect();
                let nz: Vec<u32> = s.labels.iter().map(|&l| self.nonzero[l]).collect();
                minors(&r, &nz, &self.levels, &mut minor);
                let c = cofactors(n, &minor);
                // C' = (C_1, …, C_d) = λ n for the outward normal n of the facet; the sign
                // of λ is the orientation
                let normal_dot = if facet < nv {
                    // n = v_i − x with n·q = 1 on F*_i, so C'·q_0 = λ; q_0 = a_f / ℓ_f with
                    // ℓ_f > 0 (the origin is on no F*_i): sign λ = sign C'·a_f
                    dot(&c[1..], &rows[s.labels[0]][1..])
                } else {
                    dot(&c[1..], &self.rays[facet - nv])
                };
                let w = if facet < nv { sign(&c[0])? } else { false };
                out.push((sign(&normal_dot)?, w));
            }
        }
        for s in &self.whole {
            let r: Vec<&[Q]> = s.labels.iter().map(|&l| &rows[l][..]).collect();
            let nz: Vec<u32> = s.labels.iter().map(|&l| self.nonzero[l]).collect();
            minors(&r, &nz, &self.levels, &mut minor);
            out.push((sign(&minor[(1usize << n) - 1])?, false));
        }
        Ok(out)
    }

    /// Checks the plan's claim at the interior point `x`: the exact orientation of every
    /// simplex there is the one decided at the reference point. `Ok(())` if so; the first
    /// disagreement otherwise. The errors of [`DualPlan::slacks`] for a point not inside.
    pub fn check_orientations(&self, x: &[Q]) -> Result<Result<(), String>, DualError> {
        let at = self.orientations(x)?;
        let planned = self
            .vertex
            .iter()
            .chain(&self.ray)
            .flatten()
            .chain(&self.whole);
        for (k, (s, o)) in planned.zip(at).enumerate() {
            let is_whole = s.labels.len() == self.dim + 1;
            if s.flip_area != o.0 || (!is_whole && s.flip_weight != o.1) {
                return Ok(Err(format!(
                    "simplex {k} {:?}: planned (flip area {}, flip weight {}), at x ({}, {})",
                    s.labels, s.flip_area, s.flip_weight, o.0, o.1
                )));
            }
        }
        Ok(Ok(()))
    }

    /// The constants of the plan in `F`, each exact value converted by `conv` (the exact
    /// value itself, its rounding to nearest, its tightest enclosure).
    pub fn constants<F: crate::scalar::Field>(&self, conv: &dyn Fn(&Q) -> F) -> PlanConstants<F> {
        PlanConstants {
            normals: self
                .facets
                .iter()
                .map(|f| f.a.iter().map(conv).collect())
                .collect(),
            rays: self
                .rays
                .iter()
                .map(|r| r.iter().map(conv).collect())
                .collect(),
            ray_norms: self.ray_norms.iter().map(conv).collect(),
            facet_scale: conv(&factorial::<Q>(self.dim - 1)),
            whole_scale: conv(&factorial::<Q>(self.dim)),
        }
    }

    /// The homogeneous rows `(ℓ_f, a_f)` and, for the origin, `(1, 0, …, 0)`.
    fn rows<F: crate::scalar::Field>(&self, k: &PlanConstants<F>, slacks: &[F]) -> Vec<Vec<F>> {
        let mut rows: Vec<Vec<F>> = k
            .normals
            .iter()
            .zip(slacks)
            .map(|(a, l)| {
                std::iter::once(l.clone())
                    .chain(a.iter().cloned())
                    .collect()
            })
            .collect();
        if self.origin {
            let mut o = vec![F::zero(); self.dim + 1];
            o[0] = F::one();
            rows.push(o);
        }
        rows
    }

    /// The polar dual's numbers from the slacks `ℓ_f(x)` (in facet order) in the field `F`,
    /// with the constants `k` of [`DualPlan::constants`]: additions, subtractions,
    /// products and divisions only, in an order that depends on the plan alone (so the
    /// `f64` run and the [`Interval`] run perform the same sequence). The divisors are the
    /// products of slacks times `(d − 1)!` or `d!`, the sum-free `r_j·r_j` and the slacks.
    ///
    /// # Panics
    /// If `slacks` or `k` do not belong to this plan (lengths).
    pub fn evaluate<F: crate::scalar::Field>(
        &self,
        k: &PlanConstants<F>,
        slacks: &[F],
    ) -> DualValues<F> {
        assert_eq!(slacks.len(), self.facets.len(), "one slack per facet");
        let d = self.dim;
        let n = d + 1;
        let rows = self.rows(k, slacks);
        let mut minor = vec![F::zero(); 1 << n];
        let mut r: Vec<&[F]> = Vec::with_capacity(n);
        let mut nz: Vec<u32> = Vec::with_capacity(n);
        let mut facet_terms = |simplices: &[PlanSimplex], want_weight: bool| {
            let mut area = vec![F::zero(); d];
            let mut weight = F::zero();
            for s in simplices {
                r.clear();
                nz.clear();
                r.extend(s.labels.iter().map(|&l| &rows[l][..]));
                nz.extend(s.labels.iter().map(|&l| self.nonzero[l]));
                minors(&r, &nz, &self.levels, &mut minor);
                let c = cofactors(n, &minor);
                let den = s
                    .labels
                    .iter()
                    .fold(k.facet_scale.clone(), |acc, &l| acc.mul(&rows[l][0]));
                let inv = F::one().div(&den);
                for (ak, ck) in area.iter_mut().zip(&c[1..]) {
                    let t = ck.mul(&inv);
                    if s.flip_area {
                        ak.sub_assign(&t);
                    } else {
                        ak.add_assign(&t);
                    }
                }
                if want_weight {
                    let t = c[0].mul(&inv);
                    if s.flip_weight {
                        weight.sub_assign(&t);
                    } else {
                        weight.add_assign(&t);
                    }
                }
            }
            (area, weight)
        };
        let mut area_vectors = Vec::with_capacity(self.vertex.len());
        let mut pyramid_weights = Vec::with_capacity(self.vertex.len());
        for t in &self.vertex {
            let (a, w) = facet_terms(t, true);
            area_vectors.push(a);
            pyramid_weights.push(w);
        }
        let mut ray_area_vectors = Vec::with_capacity(self.ray.len());
        let mut ray_weights = Vec::with_capacity(self.ray.len());
        for (j, t) in self.ray.iter().enumerate() {
            let (b, _) = facet_terms(t, false);
            let mut bd = F::zero();
            for (bk, rk) in b.iter().zip(&k.rays[j]) {
                bd.add_mul_assign(bk, rk);
            }
            ray_weights.push(bd.div(&k.ray_norms[j]));
            ray_area_vectors.push(b);
        }
        let mut volume = F::zero();
        let full = (1usize << n) - 1;
        for s in &self.whole {
            r.clear();
            nz.clear();
            r.extend(s.labels.iter().map(|&l| &rows[l][..]));
            nz.extend(s.labels.iter().map(|&l| self.nonzero[l]));
            minors(&r, &nz, &self.levels, &mut minor);
            let den = s
                .labels
                .iter()
                .fold(k.whole_scale.clone(), |acc, &l| acc.mul(&rows[l][0]));
            let t = minor[full].div(&den);
            if s.flip_area {
                volume.sub_assign(&t);
            } else {
                volume.add_assign(&t);
            }
        }
        let dual_vertices = k
            .normals
            .iter()
            .zip(slacks)
            .map(|(a, l)| a.iter().map(|ak| ak.div(l)).collect())
            .collect();
        DualValues {
            dual_vertices,
            area_vectors,
            ray_area_vectors,
            pyramid_weights,
            ray_weights,
            volume,
            origin_is_dual_vertex: self.origin,
        }
    }

    /// [`DualPlan::evaluate`] on the exact rationals: the numbers of [`polar_dual`] at `x`
    /// by the generic code (its test oracle is the integer route).
    pub fn evaluate_exact(&self, x: &[Q]) -> Result<DualValues<Q>, DualError> {
        let slacks = self.slacks(x)?;
        Ok(self.evaluate(&self.constants(&|q: &Q| q.clone()), &slacks))
    }

    /// [`DualPlan::evaluate`] on `f64`: the slacks computed exactly and rounded to nearest,
    /// the constants likewise; every result lies in the enclosure of
    /// [`DualPlan::evaluate_interval`] (same operation sequence).
    pub fn evaluate_f64(&self, x: &[Q]) -> Result<DualValues<f64>, DualError> {
        let slacks: Vec<f64> = self.slacks(x)?.iter().map(Q::to_f64).collect();
        Ok(self.evaluate(&self.constants(&|q: &Q| q.to_f64()), &slacks))
    }

    /// [`DualPlan::evaluate`] on [`Interval`]: the slacks computed exactly (the interior test
    /// stays exact) and each enclosed tightly ([`Interval::enclose`]), the constants
    /// likewise; every enclosure contains the exact value of [`polar_dual`] and the `f64`
    /// value of [`DualPlan::evaluate_f64`] (proofs/interval-inclusion.md).
    pub fn evaluate_interval(&self, x: &[Q]) -> Result<DualValues<Interval>, DualError> {
        let slacks: Vec<Interval> = self.slacks(x)?.iter().map(Interval::enclose).collect();
        let k = self
            .interval
            .get_or_init(|| self.constants(&|q: &Q| Interval::enclose(q)));
        Ok(self.evaluate(k, &slacks))
    }
}

/// Stokes' theorem on the dual polytope, eq. (1): `Σ_i A_i + Σ_j B_j = 0` exactly. On
/// failure, names the first non-zero coordinate of the sum.
pub fn stokes<Q: Scalar>(pd: &PolarDual<Q>) -> Result<(), String> {
    let mut s = vec![Q::zero(); pd.dim];
    for a in pd.area_vectors.iter().chain(&pd.ray_area_vectors) {
        for (sk, ak) in s.iter_mut().zip(a) {
            sk.add_assign(ak);
        }
    }
    match s.iter().position(|v| !v.is_zero()) {
        None => Ok(()),
        Some(k) => Err(format!(
            "Σ A_i + Σ B_j = {} ≠ 0 (coordinate {k} is {})",
            fmt_vec(&s),
            s[k].to_exact_string()
        )),
    }
}

/// The area vectors are the weighted normals: `A_i = w_i (v_i − x)` with `w_i` the
/// dual-pyramid weight (eq. (2)), and `B_j = μ_j r_j`. On failure, names the first vertex or
/// ray where the two sides differ.
pub fn area_vectors_are_weighted_normals<Q: Scalar>(pd: &PolarDual<Q>) -> Result<(), String> {
    for (i, ((a, w), v)) in pd
        .area_vectors
        .iter()
        .zip(&pd.pyramid_weights)
        .zip(&pd.vertices)
        .enumerate()
    {
        let expect: Vec<Q> = sub(v, &pd.x).iter().map(|t| t.mul(w)).collect();
        if *a != expect {
            return Err(format!(
                "vertex {i}: A_{i} = {} but w_{i} (v_{i} − x) = {} (w_{i} = {})",
                fmt_vec(a),
                fmt_vec(&expect),
                w.to_exact_string()
            ));
        }
    }
    for (j, ((b, mu), r)) in pd
        .ray_area_vectors
        .iter()
        .zip(&pd.ray_weights)
        .zip(&pd.rays)
        .enumerate()
    {
        let expect: Vec<Q> = r.iter().map(|t| t.mul(mu)).collect();
        if *b != expect {
            return Err(format!(
                "ray {j}: B_{j} = {} but μ_{j} r_{j} = {} (μ_{j} = {})",
                fmt_vec(b),
                fmt_vec(&expect),
                mu.to_exact_string()
            ));
        }
    }
    Ok(())
}

/// Eq. (1) in weight form: `Σ_i w_i (v_i − x) + Σ_j μ_j r_j = 0` exactly, with the
/// pyramid weights and ray weights. On failure, names the first non-zero coordinate.
pub fn weights_balance<Q: Scalar>(pd: &PolarDual<Q>) -> Result<(), String> {
    let mut s = vec![Q::zero(); pd.dim];
    for (w, v) in pd.pyramid_weights.iter().zip(&pd.vertices) {
        for ((sk, vk), xk) in s.iter_mut().zip(v).zip(&pd.x) {
            sk.add_assign(&w.mul(&vk.sub(xk)));
        }
    }
    for (mu, r) in pd.ray_weights.iter().zip(&pd.rays) {
        for (sk, rk) in s.iter_mut().zip(r) {
            sk.add_mul_assign(mu, rk);
        }
    }
    match s.iter().position(|v| !v.is_zero()) {
        None => Ok(()),
        Some(k) => Err(format!(
            "Σ w_i (v_i − x) + Σ μ_j r_j = {} ≠ 0 (coordinate {k})",
            fmt_vec(&s)
        )),
    }
}

/// The pyramids partition the dual: `Σ_i w_i = d · vol(d[P − x])` exactly, the canonical
/// function of `P` at `x` (the volume from an independent triangulation of the whole dual).
pub fn canonical_function<Q: Scalar>(pd: &PolarDual<Q>) -> Result<(), String> {
    let total = pd.total_weight();
    let dv = Q::from_i64(pd.dim as i64).mul(&pd.volume);
    if total == dv {
        Ok(())
    } else {
        Err(format!(
            "Σ w_i = {} but d · vol(dual) = {}",
            total.to_exact_string(),
            dv.to_exact_string()
        ))
    }
}

/// All identities of this module that need nothing but the dual: [`stokes`],
/// [`area_vectors_are_weighted_normals`], [`weights_balance`], [`canonical_function`]; the
/// first failure, prefixed with the identity's name.
pub fn check_all<Q: Scalar>(pd: &PolarDual<Q>) -> Result<(), String> {
    let checks: [(&str, Check<Q>); 4] = [
        ("stokes", stokes),
        (
            "area_vectors_are_weighted_normals",
            area_vectors_are_weighted_normals,
        ),
        ("weights_balance", weights_balance),
        ("canonical_function", canonical_function),
    ];
    for (name, check) in checks {
        check(pd).map_err(|e| format!("{name}: {e}"))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::Rational;

    /// The fraction-free simplex terms equal the naive rational ones, on simplices with
    /// awkward rational vertices in 2..5 dimensions (a fixed pseudo-random sequence).
    #[test]
    fn fraction_free_simplex_terms_match_rational_elimination() {
        let mut s: u64 = 7;
        let mut next = |m: u64| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 33) % m
        };
        let mut tested = 0;
        for d in 2..=5usize {
            for _ in 0..40 {
                let pts: Vec<Vec<Rational>> = (0..d)
                    .map(|_| {
                        (0..d)
                            .map(|_| {
                                Rational::from_ratio(next(41) as i64 - 20, next(17) as i64 + 1)
                            })
                            .collect()
                    })
                    .collect();
                let c: Vec<Rational> = (0..d)
                    .map(|_| Rational::from_ratio(next(9) as i64 - 4, next(5) as i64 + 1))
                    .collect();
                let scale = factorial::<Rational>(d - 1);
                let q: Vec<&Vec<Rational>> = pts.iter().collect();
                let hom: Vec<Vec<_>> = pts.iter().map(|p| homogeneous(p)).collect();
                let h: Vec<&Vec<_>> = hom.iter().collect();
                let naive = simplex_terms_rational(&q, &c, &scale);
                let fast = simplex_terms::<Rational>(&h, &homogeneous(&c), &scale);
                assert_eq!(naive, fast, "d = {d}, points {pts:?}");
                tested += usize::from(naive.is_ok());
            }
        }
        assert!(tested > 150);
    }
}
