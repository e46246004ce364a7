//! Colin de Verdière matrices of convex polytopes by the cone construction (eqs. (7), (8)).
//!
//! For a bounded full-dimensional polytope `P` with 0 in its interior, vertices `v_i` and
//! edge graph `E`: at each vertex the cone of `P` at `v_i` (rays `v_j − v_i`, `ij ∈ E`)
//! contains `−v_i` in its interior, and the vector coordinates of [`crate::cone`] give
//! `Σ_j μ_ij (v_j − v_i) = −ω_i v_i` (eq. (7)). Then
//!
//! ```text
//! M_ij = μ_ij (ij ∈ E),   M_ij = 0 (i ≠ j, ij ∉ E),   M_ii = ω_i − Σ_j μ_ij     (eq. (8))
//! ```
//!
//! and `M V = 0` (V the vertex matrix), row sums `ω_i = w_i(0)` (the Wachspress weights at
//! 0), `1ᵀ M 1 = d · vol(d[P])`, `M = Mᵀ` and, by Lovász (d = 3) and Izmestiev (any d),
//! exactly one positive eigenvalue and corank exactly `d`. This paper's sign convention has
//! **positive** off-diagonal entries (`M_paper = −M_Lovász / 2` in 3D).
//!
//! Independent routes for the off-diagonal entries, tested equal to the cone route:
//! - [`dual_wall_weights`] (any d): `M_ij = d · vol_d(conv(0, G*_ij, v_j − v_i)) / |v_j − v_i|²`,
//!   `G*_ij` the dual vertices `a_f / b_f` of the facets through both ends (the wall
//!   shared by the dual pyramids of `v_i` and `v_j`);
//! - [`lovasz_weights`] (d = 3): `M_ij = |p_f − p_g| / (2 |v_i × v_j|)` for the two facets
//!   `f, g` at the edge, a ratio of parallel vectors;
//! - [`closed_form_2d`] (d = 2): the paper's tridiagonal (cyclic) formula, diagonal included.
//!
//! The checks ([`CdvMatrix::checks`]) are exact `==`.
//!
//! In 3D the cone at a vertex that is not simple has a closed form (the edges in cyclic
//! order, integer normals from the rays at the vertex; see [`cdv_matrix_with`]), linear in
//! the number of edges; in other dimensions the polar dual of the cone ([`crate::dual`])
//! gives its coordinates. [`cdv_matrix_by_polar_duals`] takes the polar dual in 3D too and
//! is the reference route the closed form is tested equal to.

use crate::cone::ConeError;
use crate::dual::{dual_simplex_count, polar_dual_with, DualOptions, DualRoute};
use crate::linalg::inertia::{
    inertia_certificate, ldl_operation_count, Inertia, InertiaCertificate, SymmetricMatrix,
    MAX_LDL_OPERATIONS,
};
use crate::linalg::schur::{
    schur_certificate, schur_certificate_within, SchurCertificate, SchurError, MAX_SCHUR_WORK,
};
use crate::linalg::{det, det_int, dot, solve};
use crate::polytope::triangulation::{pulling_triangulation, Pull};
use crate::polytope::{Inequality, Polytope, RowRole};
use crate::progress::Progress;
use crate::scalar::{primitive_integer_vector, ExactInt, ExactScalar, Scalar};
use std::cmp::Ordering;

/// Why the Colin de Verdière matrix of a polytope cannot be built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CdvError {
    /// `P` has rays.
    #[error("the polyhedron is unbounded (it has {rays} extreme ray(s)): a Colin de Verdière matrix needs a bounded polytope")]
    Unbounded {
        /// The number of extreme rays.
        rays: usize,
    },
    /// The origin is not strictly inside `P`.
    #[error("the origin is not in the interior of the polytope: it is {where_} facet {facet} ({inequality}); translate the polytope so that 0 is interior")]
    OriginNotInterior {
        /// "on" or "outside".
        where_: &'static str,
        /// The first facet with `b_f ≤ 0`.
        facet: usize,
        /// The facet inequality, in words.
        inequality: String,
    },
    /// The origin is a vertex of `P`.
    #[error("the origin is vertex {vertex} of the polytope, not an interior point; translate the polytope so that 0 is interior")]
    OriginIsVertex {
        /// The vertex at 0.
        vertex: usize,
    },
    /// A vertex lies on more facets than allowed ([`CdvLimits::max_facets_at_a_vertex`],
    /// default [`MAX_FACETS_AT_A_VERTEX`]): the polar dual of the cone at that vertex has
    /// one vertex per such facet (e.g. the 9-dimensional cross-polytope, 256 facets at
    /// every vertex). Checked for every vertex before any cone is built.
    #[error("vertex {vertex} lies on {facets} facets, above the limit of {limit} facets at a vertex: the cone construction at that vertex would triangulate the polar dual of a cone with {facets} facets")]
    TooLarge {
        /// The vertex.
        vertex: usize,
        /// The number of facets through it.
        facets: usize,
        /// The limit.
        limit: usize,
    },
    /// The triangulations of the polar duals of the cones at the vertices that are not
    /// simple need more simplices than allowed ([`CdvLimits::max_simplices`], default
    /// [`MAX_CDV_SIMPLICES`]); counted from the face lattice of `P` before any exact
    /// arithmetic. Simple vertices (`d` edges) use a closed form and need none.
    #[error("the cone construction needs more than {limit} simplices (the simplex limit) to triangulate the polar duals of the cones at the vertices that are not simple: counted from the face lattice of the polytope, before any exact arithmetic, the count passes the limit at vertex {vertex}, which has {edges} edges and lies on {facets} facets")]
    TooManySimplices {
        /// The limit.
        limit: usize,
        /// The vertex at which the count passed the limit.
        vertex: usize,
        /// Its number of edges (the rays of its cone).
        edges: usize,
        /// Its number of facets (the facets of its cone).
        facets: usize,
    },
    /// An internal inconsistency (please report).
    #[error("internal error: {0}")]
    Internal(String),
    /// No Schur certificate of the inertia was found (the exact `L D Lᵀ` still applies).
    #[error("{0}")]
    NoSchurCertificate(SchurError),
    /// The exact `L D Lᵀ` would need more multiply-adds than allowed
    /// ([`InertiaLimits::max_ldl_operations`], default [`MAX_LDL_OPERATIONS`]): counted by a
    /// symbolic minimum-degree elimination of the pattern of `M`
    /// ([`ldl_operation_count`]) before any exact arithmetic.
    #[error("the certified inertia by the exact L D Lᵀ needs more than {limit} multiply-adds (the limit): counted by a symbolic minimum-degree elimination of the {n}×{n} matrix ({nnz} nonzeros) before any exact arithmetic; raise the limit with --max-ldl-operations, or skip the inertia with --no-inertia")]
    LdlTooCostly {
        /// The number of rows of `M` (the vertices).
        n: usize,
        /// The number of stored nonzeros of `M` (both triangles and the diagonal).
        nnz: usize,
        /// The limit.
        limit: u64,
    },
    /// The Schur certificate's exact inertia of its dense Schur complement would take it
    /// past its limit ([`InertiaLimits::max_schur_work`], default [`MAX_SCHUR_WORK`]):
    /// estimated by [`crate::linalg::schur::dense_bareiss_work`] before those eliminations
    /// start ([`crate::linalg::schur::schur_certificate_within`]). With
    /// [`InertiaMethod::Auto`] this is reported only if the exact `L D Lᵀ` is over its
    /// limit too.
    #[error("the certified inertia by the Schur certificate needs about {work} word operations to eliminate its {separator}×{separator} Schur complement (entries of up to {bits} bits) exactly, more than its limit of {limit} allows: estimated before the elimination starts; raise the limit with --max-schur-work, or skip the inertia with --no-inertia")]
    SchurTooCostly {
        /// The size of the separator.
        separator: usize,
        /// The largest bit length of its integer entries.
        bits: u64,
        /// The estimated word operations of the eliminations that did not fit.
        work: u64,
        /// The limit.
        limit: u64,
    },
}

/// Work limits of [`CdvMatrix::certified_inertia_within`], each checked before the exact
/// step it bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InertiaLimits {
    /// The largest number of exact multiply-adds of the `L D Lᵀ`, counted symbolically
    /// ([`ldl_operation_count`]) before it starts ([`CdvError::LdlTooCostly`]); default
    /// [`MAX_LDL_OPERATIONS`].
    pub max_ldl_operations: u64,
    /// The largest estimated word operations of the exact inertia of the Schur
    /// certificate's dense Schur complement
    /// ([`crate::linalg::schur::dense_bareiss_work`]), checked before each elimination
    /// ([`CdvError::SchurTooCostly`]); default [`MAX_SCHUR_WORK`].
    pub max_schur_work: u64,
}

impl Default for InertiaLimits {
    fn default() -> Self {
        InertiaLimits {
            max_ldl_operations: MAX_LDL_OPERATIONS,
            max_schur_work: MAX_SCHUR_WORK,
        }
    }
}

impl InertiaLimits {
    /// No limits (as [`CdvMatrix::certified_inertia`]).
    pub fn none() -> Self {
        InertiaLimits {
            max_ldl_operations: u64::MAX,
            max_schur_work: u64::MAX,
        }
    }
}

/// The default of [`CdvLimits::max_facets_at_a_vertex`] (the 8-cross-polytope, 128
/// facets at a vertex, is accepted; the 9-cross-polytope, 256, is not).
pub const MAX_FACETS_AT_A_VERTEX: usize = 128;

/// The default of [`CdvLimits::max_simplices`]: the total number of simplices in the
/// triangulations of the cones' polar duals at the vertices that are not simple.
pub const MAX_CDV_SIMPLICES: usize = 1_000_000;

/// The default of [`CdvLimits::max_simplices`] for 3-polytopes
/// ([`CdvLimits::for_dimension`]). In 3D no polar dual is built: a vertex with `k` edges
/// takes a closed form in `O(k)` integer operations and is charged the `3k − 4` simplices
/// its polar dual would need, so a triangulated 3-polytope of `n` vertices is charged
/// about `14 n` (the hull of 100 000 sphere points: 1 399 964, over the general default).
/// Measured (2 cores, loaded): the closed form costs about 12 µs per charged simplex
/// (10 000 sphere vertices), a polar dual in `d ≥ 4` about 190 µs per simplex (the
/// 7-cross-polytope, 40 320 simplices), so 4 000 000 charged simplices in 3D (about
/// 285 000 vertices of a triangulated polytope) bound the cone construction to less time
/// than [`MAX_CDV_SIMPLICES`] does in `d ≥ 4`.
pub const MAX_CDV_SIMPLICES_3D: usize = 4_000_000;

/// Work limits of [`cdv_matrix_within`], checked from the face lattice of `P` before any
/// cone is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CdvLimits {
    /// The largest number of facets through one vertex ([`CdvError::TooLarge`]); default
    /// [`MAX_FACETS_AT_A_VERTEX`].
    pub max_facets_at_a_vertex: usize,
    /// The largest total number of simplices in the pulling triangulations of the polar
    /// duals of the cones at the vertices that are not simple
    /// ([`CdvError::TooManySimplices`]; see [`crate::dual::dual_simplex_count`]); default
    /// [`MAX_CDV_SIMPLICES`] ([`MAX_CDV_SIMPLICES_3D`] in 3D by
    /// [`CdvLimits::for_dimension`]).
    pub max_simplices: usize,
}

impl Default for CdvLimits {
    fn default() -> Self {
        CdvLimits {
            max_facets_at_a_vertex: MAX_FACETS_AT_A_VERTEX,
            max_simplices: MAX_CDV_SIMPLICES,
        }
    }
}

impl CdvLimits {
    /// The default limits for a polytope of dimension `d`: [`CdvLimits::default`], with
    /// [`MAX_CDV_SIMPLICES_3D`] simplices in 3D (where the cone construction has a closed
    /// form) instead of [`MAX_CDV_SIMPLICES`].
    pub fn for_dimension(d: usize) -> Self {
        CdvLimits {
            max_simplices: if d == 3 {
                MAX_CDV_SIMPLICES_3D
            } else {
                MAX_CDV_SIMPLICES
            },
            ..CdvLimits::default()
        }
    }
}

/// Progress stage of [`cdv_matrix_with`]: one unit per vertex.
pub const STAGE_CDV_VERTICES: &str = "cdv: vertices";

impl From<ConeError> for CdvError {
    fn from(e: ConeError) -> Self {
        CdvError::Internal(format!("the cone at a vertex: {e}"))
    }
}

/// The outcome of the exact checks of a [`CdvMatrix`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CdvChecks {
    /// `μ_ij = μ_ji` for every edge (the two cones computed them independently).
    pub symmetric: Result<(), String>,
    /// `M_ij > 0` on every edge and `M_ij = 0` off the edges.
    pub edge_pattern: Result<(), String>,
    /// `M V = 0`.
    pub mv_zero: Result<(), String>,
    /// `Σ_j M_ij = w_i(0)`, the Wachspress weights at 0 by Warren's closed form.
    pub row_sums: Result<(), String>,
    /// `1ᵀ M 1 = d · vol(d[P])`, the volume from a triangulation of the polar dual.
    pub total: Result<(), String>,
}

impl CdvChecks {
    /// `true` if every check held.
    pub fn all_hold(&self) -> bool {
        [
            &self.symmetric,
            &self.edge_pattern,
            &self.mv_zero,
            &self.row_sums,
            &self.total,
        ]
        .iter()
        .all(|c| c.is_ok())
    }
}

/// Up to this many vertices [`InertiaMethod::Auto`] certifies the inertia by the exact
/// `L D Lᵀ` (fast there, and checked by `proofs/checker` in seconds).
pub const LDL_MAX_VERTICES: usize = 64;

/// How [`CdvMatrix::certified_inertia`] certifies the inertia.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InertiaMethod {
    /// `L D Lᵀ` up to [`LDL_MAX_VERTICES`] vertices, the Schur certificate above.
    #[default]
    Auto,
    /// The exact `L D Lᵀ` ([`crate::linalg::inertia`]).
    Ldl,
    /// The Schur certificate ([`crate::linalg::schur`]).
    Schur,
}

/// A certified inertia of a Colin de Verdière matrix.
#[derive(Debug, Clone, PartialEq)]
pub enum CdvInertia<Q> {
    /// `P M Pᵀ = L D Lᵀ`.
    Ldl(InertiaCertificate<Q>),
    /// Kernel, M-matrix block and bounded Schur complement.
    Schur(SchurCertificate),
}

impl<Q: ExactScalar> CdvInertia<Q> {
    /// The inertia the certificate claims.
    pub fn inertia(&self) -> Inertia {
        match self {
            CdvInertia::Ldl(c) => c.inertia,
            CdvInertia::Schur(c) => c.inertia,
        }
    }

    /// Re-checks the certificate exactly against `m` and its kernel basis `v` (the vertex
    /// matrix; used by the Schur certificate only).
    pub fn verify(&self, m: &SymmetricMatrix<Q>, v: &[Vec<Q>]) -> Result<(), String> {
        match self {
            CdvInertia::Ldl(c) => c.verify(m),
            CdvInertia::Schur(c) => c.verify(m, v).map(|_| ()),
        }
    }

    /// `"ldl"` or `"schur"`.
    pub fn method(&self) -> &'static str {
        match self {
            CdvInertia::Ldl(_) => "ldl",
            CdvInertia::Schur(_) => "schur",
        }
    }
}

/// The Colin de Verdière matrix of a polytope, as built by the cone construction.
#[derive(Clone, Debug)]
pub struct CdvMatrix<Q> {
    p: Polytope<Q>,
    /// The edges `(i, j)`, `i < j`, sorted (as [`Polytope::edges`]).
    pub edges: Vec<(usize, usize)>,
    /// `μ_ij`, from the cone at `v_i`, one per edge.
    pub mu_ij: Vec<Q>,
    /// `μ_ji`, from the cone at `v_j`, one per edge.
    pub mu_ji: Vec<Q>,
    /// `ω_i`, the dual-pyramid weight of the cone at `v_i`.
    pub omega: Vec<Q>,
}

fn fmt_ineq<Q: Scalar>(a: &[Q], b: &Q) -> String {
    let lhs: Vec<String> = a.iter().map(Q::to_exact_string).collect();
    format!("({})·y ≤ {}", lhs.join(", "), b.to_exact_string())
}

fn sub<Q: Scalar>(a: &[Q], b: &[Q]) -> Vec<Q> {
    a.iter().zip(b).map(|(x, y)| x.sub(y)).collect()
}

fn factorial<Q: Scalar>(n: usize) -> Q {
    (1..=n).fold(Q::one(), |acc, k| acc.mul(&Q::from_i64(k as i64)))
}

/// The vertices `p_f = a_f / b_f` of the polar dual `d[P]` (0 inside `P`), in facet order.
fn dual_points<Q: ExactScalar>(p: &Polytope<Q>) -> Vec<Vec<Q>> {
    p.facets()
        .iter()
        .map(|f| f.a.iter().map(|a| a.div(&f.b)).collect())
        .collect()
}

/// Checks that `P` is bounded with 0 strictly inside.
fn validate<Q: ExactScalar>(p: &Polytope<Q>) -> Result<(), CdvError> {
    if !p.is_bounded() {
        return Err(CdvError::Unbounded {
            rays: p.rays().len(),
        });
    }
    if let Some(vertex) = p.vertices().iter().position(|v| v.iter().all(Q::is_zero)) {
        return Err(CdvError::OriginIsVertex { vertex });
    }
    for (f, facet) in p.facets().iter().enumerate() {
        let where_ = match facet.b.sign() {
            Ordering::Greater => continue,
            Ordering::Equal => "on",
            Ordering::Less => "outside",
        };
        return Err(CdvError::OriginNotInterior {
            where_,
            facet: f,
            inequality: fmt_ineq(&facet.a, &facet.b),
        });
    }
    Ok(())
}

impl<Q: ExactScalar> Polytope<Q> {
    /// The Colin de Verdière matrix by the cone construction; see [`cdv_matrix`].
    pub fn cdv_matrix(&self) -> Result<CdvMatrix<Q>, CdvError> {
        cdv_matrix(self)
    }
}

/// The Colin de Verdière matrix of a bounded polytope with 0 in its interior, by the cone
/// construction at every vertex (eqs. (7), (8)).
///
/// Default limits for its dimension ([`CdvLimits::for_dimension`]); see
/// [`cdv_matrix_with`].
///
/// Errors: [`CdvError::Unbounded`], [`CdvError::OriginNotInterior`],
/// [`CdvError::OriginIsVertex`], [`CdvError::TooLarge`], [`CdvError::TooManySimplices`].
///
/// ```
/// use polardual::{Polytope, Rational, Scalar};
/// // the octahedron ±e_k: M = A, the adjacency matrix (MATH.md)
/// let mut pts = Vec::new();
/// for k in 0..3 {
///     for s in [1, -1] {
///         let mut v = vec![Rational::zero(); 3];
///         v[k] = Rational::from_i64(s);
///         pts.push(v);
///     }
/// }
/// let m = Polytope::from_vertices(&pts).unwrap().cdv_matrix().unwrap();
/// let dense = m.dense();
/// assert_eq!(dense[0][2], Rational::one());  // e_1 and e_2 are adjacent
/// assert_eq!(dense[0][1], Rational::zero()); // e_1 and −e_1 are not
/// assert_eq!(dense[0][0], Rational::zero());
/// assert!(m.checks().all_hold());
/// ```
pub fn cdv_matrix<Q: ExactScalar>(p: &Polytope<Q>) -> Result<CdvMatrix<Q>, CdvError> {
    cdv_matrix_with(p, &CdvLimits::for_dimension(p.dim()), &Progress::none())
}

/// [`cdv_matrix`] within explicit [`CdvLimits`].
pub fn cdv_matrix_within<Q: ExactScalar>(
    p: &Polytope<Q>,
    limits: &CdvLimits,
) -> Result<CdvMatrix<Q>, CdvError> {
    cdv_matrix_with(p, limits, &Progress::none())
}

/// [`cdv_matrix`] within `limits`, reporting [`STAGE_CDV_VERTICES`] once per vertex.
///
/// Order of the work: `P` is validated; every vertex is checked against
/// [`CdvLimits::max_facets_at_a_vertex`]; the cone at every vertex that is not simple is
/// built from `P`'s face lattice (its facets are the facets of `P` through the vertex, its
/// rays the edges; no hull) and the simplices of its polar dual's triangulations are
/// counted ([`dual_simplex_count`]) against [`CdvLimits::max_simplices`]; only then does
/// the exact work start. At a simple vertex (`d` edges `r_k = v_j − v_i`, a simplicial
/// cone) the coordinates have a closed form: with `R = [r_1 … r_d]` and `R c = −v_i`
/// (all `c_k > 0`), `ω = 1 / (|det R| (d − 1)! Π_k c_k)` (the dual-pyramid weight
/// `|det A| / ((d − 1)! Π_k ℓ_k)` with the facet normals `A = −R⁻¹`, whose slacks at
/// `−v_i` are `c`) and `μ_k = ω c_k` (eq. (7): `Σ_k μ_k r_k = −ω v_i`). Elsewhere the
/// polar dual of the cone at `−v_i` ([`crate::dual`]) gives `ω` and `μ`, except in 3D,
/// where a closed form in integers does (`cone_3d` in the source: cyclic edge order, the
/// area vectors of the dual facets and the fan volume of the dual polygon); there no cone
/// is built and a vertex with `k` edges is charged the `3k − 4` simplices its polar dual
/// would need against [`CdvLimits::max_simplices`], so the limit means the same in 3D as
/// elsewhere.
pub fn cdv_matrix_with<Q: ExactScalar>(
    p: &Polytope<Q>,
    limits: &CdvLimits,
    progress: &Progress,
) -> Result<CdvMatrix<Q>, CdvError> {
    build(p, limits, progress, true)
}

/// [`cdv_matrix`] with every vertex that is not simple done by the polar dual of its cone
/// ([`crate::dual`]), in 3D too (where [`cdv_matrix_with`] uses the closed form of
/// [`CdvMatrix`]'s module documentation): the general route, kept as the reference the
/// 3D closed form is tested equal to.
pub fn cdv_matrix_by_polar_duals<Q: ExactScalar>(
    p: &Polytope<Q>,
    limits: &CdvLimits,
) -> Result<CdvMatrix<Q>, CdvError> {
    build(p, limits, &Progress::none(), false)
}

/// The simplices that the polar dual of the cone at a 3D vertex with `k` edges is charged
/// against [`CdvLimits::max_simplices`]: `k − 2` for its base (the dual facet, a `k`-gon),
/// `k` for its side triangles and `k − 2` for its volume (pulled from a base vertex), as
/// [`dual_simplex_count`] counts them.
fn simplices_3d(k: usize) -> usize {
    3 * k - 4
}

fn build<Q: ExactScalar>(
    p: &Polytope<Q>,
    limits: &CdvLimits,
    progress: &Progress,
    closed_form_3d: bool,
) -> Result<CdvMatrix<Q>, CdvError> {
    validate(p)?;
    for (vertex, f) in p.vertex_facets().iter().enumerate() {
        if f.len() > limits.max_facets_at_a_vertex {
            return Err(CdvError::TooLarge {
                vertex,
                facets: f.len(),
                limit: limits.max_facets_at_a_vertex,
            });
        }
    }
    let d = p.dim();
    let n = p.vertices().len();
    let edges = p.edges().to_vec();
    let mut nbrs: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
    for (e, &(i, j)) in edges.iter().enumerate() {
        nbrs[i].push((j, e));
        nbrs[j].push((i, e));
    }
    // the budget, from the face lattice alone
    let mut left = limits.max_simplices;
    let mut cones: Vec<Option<VertexCone<Q>>> = Vec::with_capacity(n);
    for (i, nb) in nbrs.iter().enumerate() {
        if nb.len() == d {
            cones.push(None);
            continue;
        }
        if closed_form_3d && d == 3 {
            let count = simplices_3d(nb.len());
            if count > left {
                return Err(CdvError::TooManySimplices {
                    limit: limits.max_simplices,
                    vertex: i,
                    edges: nb.len(),
                    facets: p.vertex_facets()[i].len(),
                });
            }
            left -= count;
            cones.push(None);
            continue;
        }
        let (cone, scale) = tangent_cone(p, i, nb);
        let count = dual_simplex_count(&cone, left).map_err(|_| CdvError::TooManySimplices {
            limit: limits.max_simplices,
            vertex: i,
            edges: nb.len(),
            facets: p.vertex_facets()[i].len(),
        })?;
        left -= count;
        cones.push(Some((cone, scale, count)));
    }
    let mut mu_ij = vec![Q::zero(); edges.len()];
    let mut mu_ji = vec![Q::zero(); edges.len()];
    let mut omega = Vec::with_capacity(n);
    for (i, (nb, cone)) in nbrs.iter().zip(cones).enumerate() {
        let vi = &p.vertices()[i];
        let minus: Vec<Q> = vi.iter().map(Q::neg).collect();
        let (mu, w) = match cone {
            None if nb.len() > d => cone_3d(p, i, nb).ok_or_else(|| {
                CdvError::Internal(format!(
                    "the cone at vertex {i} is not a 3D cone with −v_{i} in its interior"
                ))
            })?,
            None => {
                let rays: Vec<Vec<Q>> =
                    nb.iter().map(|&(j, _)| sub(&p.vertices()[j], vi)).collect();
                simplicial_coordinates(&rays, &minus).ok_or_else(|| {
                    CdvError::Internal(format!(
                        "the edges at the simple vertex {i} do not span a cone containing −v_{i} in its interior"
                    ))
                })?
            }
            Some((cone, scale, count)) => {
                let opts = DualOptions {
                    max_simplices: count,
                    route: DualRoute::Combinatorial,
                };
                let pd = polar_dual_with(&cone, &minus, &opts, &Progress::none())
                    .map_err(|e| CdvError::Internal(format!("the cone at vertex {i}: {e}")))?;
                let w = pd.pyramid_weights.first().cloned().ok_or_else(|| {
                    CdvError::Internal(format!("the cone at vertex {i} has no apex"))
                })?;
                let mu: Vec<Q> = pd
                    .ray_weights
                    .iter()
                    .zip(&scale)
                    .map(|(m, s)| m.div(s))
                    .collect();
                (mu, w)
            }
        };
        if mu.len() != nb.len() {
            return Err(CdvError::Internal(format!(
                "the cone at vertex {i} has {} ray weights for {} edges",
                mu.len(),
                nb.len()
            )));
        }
        for (k, &(j, e)) in nb.iter().enumerate() {
            if i < j {
                mu_ij[e] = mu[k].clone();
            } else {
                mu_ji[e] = mu[k].clone();
            }
        }
        omega.push(w);
        progress.report(STAGE_CDV_VERTICES, i as u64 + 1, n as u64);
    }
    Ok(CdvMatrix {
        p: p.clone(),
        edges,
        mu_ij,
        mu_ji,
        omega,
    })
}

/// The cone at a vertex that is not simple: the cone, the scales of its rays, and the
/// number of simplices its polar dual needs.
type VertexCone<Q> = (Polytope<Q>, Vec<Q>, usize);

/// Vector coordinates `Σ_k μ_k r_k = ω v` in the simplicial cone spanned by `d` linearly
/// independent `rays` in `R^d`, for `v` in its interior: with `R c = v`,
/// `ω = 1 / (|det R| (d − 1)! Π_k c_k)` and `μ_k = ω c_k` (see [`cdv_matrix_with`]).
/// `None` if the rays are not `d` independent vectors or `v` is not interior (some
/// `c_k ≤ 0`).
fn simplicial_coordinates<Q: ExactScalar>(rays: &[Vec<Q>], v: &[Q]) -> Option<(Vec<Q>, Q)> {
    let d = v.len();
    if rays.len() != d || rays.iter().any(|r| r.len() != d) {
        return None;
    }
    // R has the rays as columns
    let r: Vec<Vec<Q>> = (0..d)
        .map(|row| rays.iter().map(|ray| ray[row].clone()).collect())
        .collect();
    let c = solve(&r, v)?;
    if c.iter().any(|ck| ck.sign() != Ordering::Greater) {
        return None;
    }
    let denom = c
        .iter()
        .fold(det(&r).abs().mul(&factorial::<Q>(d - 1)), |acc, ck| {
            acc.mul(ck)
        });
    let omega = denom.recip();
    let mu = c.iter().map(|ck| omega.mul(ck)).collect();
    Some((mu, omega))
}

/// The vector coordinates `Σ_j μ_ij (v_j − v_i) = −ω_i v_i` at a vertex `v_i` of a
/// 3-polytope with `k ≥ 3` edges, in the order of `nb`, by the cone construction in closed
/// form (MATH.md, vector coordinates in a cone), in integers.
///
/// The edges at `v_i` are put in cyclic order `r_0, …, r_{k−1}` (consecutive edges share a
/// facet of `P`; the facets through both ends of an edge, read off `P`'s incidences). Each
/// `r_l` is replaced by its primitive integer direction `ρ_l` (`r_l = s_l ρ_l`), `v_i` by
/// `V = q v_i` with `q` the common denominator. The cone's facet between `r_l` and
/// `r_{l+1}` has the normal `n_l = ρ_l × ρ_{l+1}` (computed from the rays at `v_i`, not
/// taken from `P`), oriented so that `T_l = n_l · V > 0`; its dual vertex is
/// `p_l = q n_l / T_l`. The dual facet of `r_l` is the triangle `(0, p_{l−1}, p_l)`, with
/// area vector `B_l = (p_{l−1} × p_l)/2 = q² det(ρ_{l−1}, ρ_l, ρ_{l+1}) ρ_l / (2 T_{l−1} T_l)`
/// (by `(a × b) × (b × c) = det(a, b, c) b`), so
/// `μ_l = |B_l · ρ_l| / |ρ_l|² / s_l = q² |det(ρ_{l−1}, ρ_l, ρ_{l+1})| / (2 T_{l−1} T_l s_l)`;
/// `ω_i = 3 vol(conv(0, p_0, …, p_{k−1}))`, by the fan of the dual polygon from `p_0`:
/// `ω_i = (q³/2) Σ_{l=1}^{k−2} |det(n_0, n_l, n_{l+1})| / (T_0 T_l T_{l+1})`. Only `μ_l` and
/// `ω_i` are rationals. `None` if an edge does not lie on exactly two facets through `v_i`,
/// the edges do not form one cycle, or some `T_l = 0`.
fn cone_3d<Q: ExactScalar>(
    p: &Polytope<Q>,
    i: usize,
    nb: &[(usize, usize)],
) -> Option<(Vec<Q>, Q)> {
    type I<Q> = <Q as ExactScalar>::Int;
    let k = nb.len();
    let vf = p.vertex_facets();
    let fi = &vf[i];
    // the two facets through each edge, as positions in fi
    let mut at_facet: Vec<Vec<usize>> = vec![Vec::new(); fi.len()];
    let mut edge_facets: Vec<[usize; 2]> = Vec::with_capacity(k);
    for (e, &(j, _)) in nb.iter().enumerate() {
        // (vf[j] is searched in fi, not fi in vf[j]: a vertex of degree k has k facets,
        // so scanning fi for each of its edges would be quadratic in k)
        let both: Vec<usize> = vf[j]
            .iter()
            .filter_map(|f| fi.binary_search(f).ok())
            .collect();
        if both.len() != 2 {
            return None;
        }
        at_facet[both[0]].push(e);
        at_facet[both[1]].push(e);
        edge_facets.push([both[0], both[1]]);
    }
    if at_facet.iter().any(|a| a.len() != 2) {
        return None;
    }
    // cyclic order of the edges
    let mut order = Vec::with_capacity(k);
    let (mut cur, mut via) = (0usize, edge_facets[0][1]);
    for _ in 0..k {
        order.push(cur);
        let f = if edge_facets[cur][0] == via {
            edge_facets[cur][1]
        } else {
            edge_facets[cur][0]
        };
        let next = if at_facet[f][0] == cur {
            at_facet[f][1]
        } else {
            at_facet[f][0]
        };
        via = f;
        cur = next;
    }
    if cur != order[0] {
        return None;
    }
    let mut seen = vec![false; k];
    for &e in &order {
        if std::mem::replace(&mut seen[e], true) {
            return None;
        }
    }
    let vi = &p.vertices()[i];
    // V = q v_i
    let mut q = I::<Q>::one();
    for x in vi {
        let den = x.denom();
        q = q.mul(&den.div_exact(&q.gcd(&den)));
    }
    let big_v: Vec<I<Q>> = vi
        .iter()
        .map(|x| x.numer().mul(&q.div_exact(&x.denom())))
        .collect();
    let mut rho: Vec<Vec<I<Q>>> = Vec::with_capacity(k);
    let mut scale: Vec<Q> = Vec::with_capacity(k);
    for &e in &order {
        let r = sub(&p.vertices()[nb[e].0], vi);
        let prim = primitive_integer_vector(&r);
        let c = prim.iter().position(|x| !x.is_zero())?;
        scale.push(r[c].div(&Q::from_int(&prim[c])));
        rho.push(prim);
    }
    let cross = |a: &[I<Q>], b: &[I<Q>]| -> Vec<I<Q>> {
        let mut x = a[1].mul(&b[2]);
        x.sub_mul_assign(&a[2], &b[1]);
        let mut y = a[2].mul(&b[0]);
        y.sub_mul_assign(&a[0], &b[2]);
        let mut z = a[0].mul(&b[1]);
        z.sub_mul_assign(&a[1], &b[0]);
        vec![x, y, z]
    };
    let dot = |a: &[I<Q>], b: &[I<Q>]| -> I<Q> {
        let mut s = I::<Q>::zero();
        for (x, y) in a.iter().zip(b) {
            s.add_mul_assign(x, y);
        }
        s
    };
    // n_l between rho_l and rho_{l+1}, with T_l = n_l·V > 0
    let mut n: Vec<Vec<I<Q>>> = Vec::with_capacity(k);
    let mut t: Vec<I<Q>> = Vec::with_capacity(k);
    for l in 0..k {
        let mut nl = cross(&rho[l], &rho[(l + 1) % k]);
        let mut tl = dot(&nl, &big_v);
        match tl.sign() {
            Ordering::Equal => return None,
            Ordering::Less => {
                nl = nl.iter().map(I::<Q>::neg).collect();
                tl = tl.neg();
            }
            Ordering::Greater => {}
        }
        n.push(nl);
        t.push(tl);
    }
    let two = I::<Q>::from_i64(2);
    let q2 = q.mul(&q);
    let mut mu_cyclic = Vec::with_capacity(k);
    for l in 0..k {
        let prev = (l + k - 1) % k;
        let det = dot(&cross(&rho[prev], &rho[l]), &rho[(l + 1) % k]).abs();
        let num = q2.mul(&det);
        let den = two.mul(&t[prev]).mul(&t[l]);
        mu_cyclic.push(Q::from_ints(&num, &den).div(&scale[l]));
    }
    let mut omega = Q::zero();
    for l in 1..k - 1 {
        let det = dot(&cross(&n[0], &n[l]), &n[l + 1]).abs();
        let den = two.mul(&t[0]).mul(&t[l]).mul(&t[l + 1]);
        omega.add_assign(&Q::from_ints(&det, &den));
    }
    omega = omega.mul(&Q::from_int(&q2.mul(&q)));
    let mut mu = vec![Q::zero(); k];
    for (l, &e) in order.iter().enumerate() {
        mu[e] = mu_cyclic[l].clone();
    }
    Some((mu, omega))
}

/// The cone of `P` at vertex `i` (apex 0, rays the primitive edge directions `v_j − v_i` in
/// the order of `nb`, facets `a_f·y ≤ 0` for the facets of `P` through `v_i` in `P`'s
/// order), built from `P`'s incidences without a hull; with the scales `s_k` such that
/// `v_j − v_i = s_k · ray_k`.
fn tangent_cone<Q: ExactScalar>(
    p: &Polytope<Q>,
    i: usize,
    nb: &[(usize, usize)],
) -> (Polytope<Q>, Vec<Q>) {
    let d = p.dim();
    let vi = &p.vertices()[i];
    let fi = &p.vertex_facets()[i];
    let mut rays = Vec::with_capacity(nb.len());
    let mut scale = Vec::with_capacity(nb.len());
    for &(j, _) in nb {
        let r = sub(&p.vertices()[j], vi);
        let prim: Vec<Q> = primitive_integer_vector(&r)
            .iter()
            .map(Q::from_int)
            .collect();
        let k = prim.iter().position(|c| !c.is_zero()).unwrap_or(0);
        scale.push(r[k].div(&prim[k]));
        rays.push(prim);
    }
    let facets: Vec<Inequality<Q>> = fi
        .iter()
        .map(|&f| {
            let mut h = vec![Q::zero()];
            h.extend(p.facets()[f].a.iter().cloned());
            let h = primitive_integer_vector(&h);
            Inequality {
                b: Q::zero(),
                a: h[1..].iter().map(Q::from_int).collect(),
            }
        })
        .collect();
    let ray_facets: Vec<Vec<usize>> = nb
        .iter()
        .map(|&(j, _)| {
            let fj = &p.vertex_facets()[j];
            (0..fi.len())
                .filter(|&l| fj.binary_search(&fi[l]).is_ok())
                .collect()
        })
        .collect();
    let mut facet_rays = vec![Vec::new(); fi.len()];
    for (k, ls) in ray_facets.iter().enumerate() {
        for &l in ls {
            facet_rays[l].push(k);
        }
    }
    let cone = Polytope {
        dim: d,
        vertices: vec![vec![Q::zero(); d]],
        rays,
        facet_vertices: vec![vec![0]; fi.len()],
        facets,
        facet_rays,
        vertex_facets: vec![(0..fi.len()).collect()],
        ray_facets,
        edges: Vec::new(),
        ray_edges: (0..nb.len()).map(|k| (0, k)).collect(),
        input_roles: (0..nb.len()).map(RowRole::Ray).collect(),
    };
    (cone, scale)
}

impl<Q: ExactScalar> CdvMatrix<Q> {
    /// The polytope.
    pub fn polytope(&self) -> &Polytope<Q> {
        &self.p
    }

    /// The number of vertices `n`.
    pub fn n(&self) -> usize {
        self.p.vertices().len()
    }

    /// The diagonal `M_ii = ω_i − Σ_j μ_ij` (eq. (8)), with `μ_ij` from the cone at `v_i`.
    pub fn diagonal(&self) -> Vec<Q> {
        let mut diag = self.omega.clone();
        for (e, &(i, j)) in self.edges.iter().enumerate() {
            diag[i] = diag[i].sub(&self.mu_ij[e]);
            diag[j] = diag[j].sub(&self.mu_ji[e]);
        }
        diag
    }

    /// Row `i` of `M` as computed at vertex `i`: sorted `(column, value)` pairs, the
    /// diagonal included (entry `(i, j)` is `μ_ij` from the cone at `v_i`).
    pub fn rows(&self) -> Vec<Vec<(usize, Q)>> {
        let diag = self.diagonal();
        let mut rows: Vec<Vec<(usize, Q)>> = diag
            .into_iter()
            .enumerate()
            .map(|(i, d)| vec![(i, d)])
            .collect();
        for (e, &(i, j)) in self.edges.iter().enumerate() {
            rows[i].push((j, self.mu_ij[e].clone()));
            rows[j].push((i, self.mu_ji[e].clone()));
        }
        for r in &mut rows {
            r.sort_by_key(|(c, _)| *c);
            r.retain(|(_, v)| !v.is_zero());
        }
        rows
    }

    /// `M` as a dense `n × n` matrix (rows as computed at each vertex).
    pub fn dense(&self) -> Vec<Vec<Q>> {
        let n = self.n();
        let mut m = vec![vec![Q::zero(); n]; n];
        for (i, row) in self.rows().into_iter().enumerate() {
            for (j, v) in row {
                m[i][j] = v;
            }
        }
        m
    }

    /// `M` as a sparse symmetric matrix; an error if `μ_ij ≠ μ_ji` for some edge.
    pub fn symmetric_matrix(&self) -> Result<SymmetricMatrix<Q>, CdvError> {
        self.check_symmetric().map_err(CdvError::Internal)?;
        let entries: Vec<(usize, usize, Q)> = self
            .rows()
            .into_iter()
            .enumerate()
            .flat_map(|(i, r)| r.into_iter().map(move |(j, v)| (i, j, v)))
            .collect();
        SymmetricMatrix::from_entries(self.n(), entries)
            .map_err(|e| CdvError::Internal(e.to_string()))
    }

    /// The exact inertia of `M` with a certificate `P M Pᵀ = L D Lᵀ` (see
    /// [`crate::linalg::inertia`]). The Colin de Verdière theorem says it is `(1, d, n − d − 1)`.
    ///
    /// Cost: the entries of `L` grow to `c · n` bits; about 25 s at 1 000 vertices of a
    /// 3-polytope, hours at 10 000 (BENCHMARKS.md). [`CdvMatrix::schur_inertia`] scales.
    pub fn inertia(&self) -> Result<InertiaCertificate<Q>, CdvError> {
        Ok(inertia_certificate(&self.symmetric_matrix()?))
    }

    /// The inertia of `M` with a [`SchurCertificate`] (see [`crate::linalg::schur`]): the
    /// kernel `V` (the vertex matrix, `M V = 0`) is split off exactly, `−M` is certified an
    /// M-matrix off a small separator, and the separator's Schur complement is bounded
    /// exactly. About 5 s at 10 000 vertices of a 3-polytope.
    ///
    /// Errors: [`CdvError::Internal`] if `M` is not symmetric; [`CdvError::NoSchurCertificate`]
    /// if floating point does not find a certificate that holds exactly.
    pub fn schur_inertia(&self) -> Result<SchurCertificate, CdvError> {
        let m = self.symmetric_matrix()?;
        schur_certificate(&m, self.p.vertices()).map_err(CdvError::NoSchurCertificate)
    }

    /// The certified inertia by `method`, without work limits (see
    /// [`CdvMatrix::certified_inertia_within`]): [`InertiaMethod::Auto`] takes the exact
    /// `L D Lᵀ` up to [`LDL_MAX_VERTICES`] vertices and the Schur certificate above, falling
    /// back to `L D Lᵀ` if no Schur certificate is found.
    pub fn certified_inertia(&self, method: InertiaMethod) -> Result<CdvInertia<Q>, CdvError> {
        self.certified_inertia_within(method, &InertiaLimits::none())
    }

    /// [`CdvMatrix::certified_inertia`] within `limits`, each checked before the exact step
    /// it bounds: the `L D Lᵀ` after a symbolic count of its multiply-adds
    /// ([`CdvError::LdlTooCostly`]), the Schur certificate before each exact elimination of
    /// its dense Schur complement ([`CdvError::SchurTooCostly`]). [`InertiaMethod::Auto`]
    /// falls back from a Schur certificate that is not found or over its limit to the
    /// `L D Lᵀ` within its limit; if both are over, the Schur refusal is returned.
    pub fn certified_inertia_within(
        &self,
        method: InertiaMethod,
        limits: &InertiaLimits,
    ) -> Result<CdvInertia<Q>, CdvError> {
        let m = self.symmetric_matrix()?;
        let ldl = |m: &SymmetricMatrix<Q>| -> Result<CdvInertia<Q>, CdvError> {
            if ldl_operation_count(m, limits.max_ldl_operations).is_none() {
                return Err(CdvError::LdlTooCostly {
                    n: m.n(),
                    nnz: m.nnz(),
                    limit: limits.max_ldl_operations,
                });
            }
            Ok(CdvInertia::Ldl(inertia_certificate(m)))
        };
        let schur = |m: &SymmetricMatrix<Q>| -> Result<CdvInertia<Q>, CdvError> {
            match schur_certificate_within(m, self.p.vertices(), limits.max_schur_work) {
                Ok(c) => Ok(CdvInertia::Schur(c)),
                Err(SchurError::TooCostly {
                    separator,
                    bits,
                    work,
                    limit,
                }) => Err(CdvError::SchurTooCostly {
                    separator,
                    bits,
                    work,
                    limit,
                }),
                Err(e) => Err(CdvError::NoSchurCertificate(e)),
            }
        };
        match method {
            InertiaMethod::Ldl => ldl(&m),
            InertiaMethod::Schur => schur(&m),
            InertiaMethod::Auto if self.n() <= LDL_MAX_VERTICES => ldl(&m),
            InertiaMethod::Auto => match schur(&m) {
                Ok(c) => Ok(c),
                Err(CdvError::NoSchurCertificate(_)) => ldl(&m),
                Err(e @ CdvError::SchurTooCostly { .. }) => match ldl(&m) {
                    Err(CdvError::LdlTooCostly { .. }) => Err(e),
                    other => other,
                },
                Err(e) => Err(e),
            },
        }
    }

    fn check_symmetric(&self) -> Result<(), String> {
        for (e, &(i, j)) in self.edges.iter().enumerate() {
            if self.mu_ij[e] != self.mu_ji[e] {
                return Err(format!(
                    "M[{i}][{j}] = {} but M[{j}][{i}] = {}",
                    self.mu_ij[e].to_exact_string(),
                    self.mu_ji[e].to_exact_string()
                ));
            }
        }
        Ok(())
    }

    /// Every exact check of the module documentation.
    ///
    /// The rows of `M` are built once ([`CdvMatrix::rows`], sparse, sorted) and shared by
    /// the checks; each check is one pass over them.
    pub fn checks(&self) -> CdvChecks {
        let rows = self.rows();
        CdvChecks {
            symmetric: self.check_symmetric(),
            edge_pattern: self.check_edge_pattern(&rows),
            mv_zero: self.check_mv_zero(&rows),
            row_sums: self.check_row_sums(&rows),
            total: self.check_total(&rows),
        }
    }

    fn check_edge_pattern(&self, rows: &[Vec<(usize, Q)>]) -> Result<(), String> {
        let n = self.n();
        let mut adjacent = vec![Vec::new(); n];
        for &(i, j) in &self.edges {
            adjacent[i].push(j);
            adjacent[j].push(i);
        }
        for a in &mut adjacent {
            a.sort_unstable();
        }
        for (i, row) in rows.iter().enumerate() {
            for (j, _) in row {
                if *j != i && adjacent[i].binary_search(j).is_err() {
                    return Err(format!("M[{i}][{j}] ≠ 0 but v_{i}v_{j} is not an edge"));
                }
            }
            for &j in &adjacent[i] {
                match row.binary_search_by_key(&j, |(c, _)| *c) {
                    Ok(k) if row[k].1.sign() == Ordering::Greater => {}
                    _ => {
                        return Err(format!(
                            "M[{i}][{j}] is not positive on the edge v_{i}v_{j}"
                        ))
                    }
                }
            }
        }
        Ok(())
    }

    fn check_mv_zero(&self, rows: &[Vec<(usize, Q)>]) -> Result<(), String> {
        let d = self.p.dim();
        for (i, row) in rows.iter().enumerate() {
            for k in 0..d {
                let s = row.iter().fold(Q::zero(), |s, (j, m)| {
                    s.add(&m.mul(&self.p.vertices()[*j][k]))
                });
                if !s.is_zero() {
                    return Err(format!("(M V)[{i}][{k}] = {}", s.to_exact_string()));
                }
            }
        }
        Ok(())
    }

    /// Row sums against the Wachspress weights `w_i(0)` of Warren's closed form, evaluated
    /// directly from the slacks `ℓ_f(0) = b_f` (all positive: 0 is interior, checked by
    /// `validate`). The coordinates `w_i / Σ_j w_j` are not formed: their common
    /// denominator grows with `n`, which made this check quadratic (10⁵ vertices: minutes).
    fn check_row_sums(&self, rows: &[Vec<(usize, Q)>]) -> Result<(), String> {
        let zero = vec![Q::zero(); self.p.dim()];
        let wachspress = self.p.wachspress();
        let terms = wachspress.terms();
        let (w, _) = terms.weights(&terms.slacks(&zero));
        for (i, row) in rows.iter().enumerate() {
            let s = row.iter().fold(Q::zero(), |s, (_, m)| s.add(m));
            if s != w[i] {
                return Err(format!(
                    "row {i} sums to {} but the Wachspress weight w_{i}(0) is {}",
                    s.to_exact_string(),
                    w[i].to_exact_string()
                ));
            }
        }
        Ok(())
    }

    fn check_total(&self, rows: &[Vec<(usize, Q)>]) -> Result<(), String> {
        let expected = Q::from_i64(self.p.dim() as i64).mul(&dual_volume(&self.p));
        let total = sum_balanced(
            rows.iter()
                .map(|row| row.iter().fold(Q::zero(), |s, (_, m)| s.add(m)))
                .collect(),
        );
        if total != expected {
            return Err(format!(
                "1ᵀM1 = {} but d·vol(d[P]) = {}",
                total.to_exact_string(),
                expected.to_exact_string()
            ));
        }
        Ok(())
    }
}

/// `vol(d[P])` for a bounded `P` with 0 inside: the polar dual has the vertices
/// `p_f = a_f / b_f` and one facet `{p_f : f ∋ v_i}` per vertex of `P`, so a pulling
/// triangulation ([`Pull::Min`], pulling a dual vertex, not the origin) of that face
/// structure gives the volume without a new hull and without the dual pyramids.
///
/// The triangulation is the one [`pulling_triangulation`] gives for the whole dual, built
/// one dual facet at a time: the pulled dual vertex `p_0` is joined to the triangulation of
/// every dual facet not containing it, and that facet's own faces are found among its
/// facets only (the ridges `{p_f : f ∋ v_i, v_j}`, one per edge `v_i v_j` of `P`), not
/// among all `n` dual facets, so the cost is linear in the size of the face lattice
/// (the same simplices, so the same exact sum, as [`dual_volume_global`]).
pub fn dual_volume<Q: ExactScalar>(p: &Polytope<Q>) -> Q {
    let d = p.dim();
    // each simplex's volume in integers: with the primitive rows h_f = (b_f, a_f)
    // (b_f > 0), det(p_{f_k} − p_{f_0}) = det[h_{f_0}; …; h_{f_d}] / Π_k b_{f_k}
    let h: Vec<Vec<Q::Int>> = p
        .facets()
        .iter()
        .map(|f| {
            let mut row = vec![f.b.clone()];
            row.extend(f.a.iter().cloned());
            primitive_integer_vector(&row)
        })
        .collect();
    let vf = p.vertex_facets();
    let mut nbrs: Vec<Vec<usize>> = vec![Vec::new(); vf.len()];
    for &(i, j) in p.edges() {
        nbrs[i].push(j);
        nbrs[j].push(i);
    }
    let all: Vec<usize> = (0..h.len()).collect();
    let mut terms = Vec::new();
    let mut add = |s: &[usize]| {
        let rows: Vec<Vec<Q::Int>> = s.iter().map(|&f| h[f].clone()).collect();
        let den = s.iter().fold(Q::Int::one(), |acc, &f| acc.mul(&h[f][0]));
        terms.push(Q::from_ints(&det_int(&rows).abs(), &den));
    };
    if all.len() == d + 1 {
        // the dual is a simplex (as in `pulling_triangulation`)
        add(&all);
    } else {
        // Pull::Min pulls the smallest label of the whole dual
        let a = 0;
        for (i, f) in vf.iter().enumerate() {
            if f.binary_search(&a).is_ok() {
                continue;
            }
            let ridges: Vec<Vec<usize>> = nbrs[i].iter().map(|&j| vf[j].clone()).collect();
            for mut s in pulling_triangulation(f, d - 1, &ridges, Pull::Min) {
                s.push(a);
                s.sort_unstable();
                add(&s);
            }
        }
    }
    sum_balanced(terms).div(&factorial::<Q>(d))
}

/// `Σ terms`, added in a balanced tree: rationals with unrelated denominators grow to the
/// size of the whole sum, so adding them one by one to a running total costs
/// quadratically in their number; pairwise rounds keep both operands of most additions
/// small.
fn sum_balanced<Q: Scalar>(mut terms: Vec<Q>) -> Q {
    while terms.len() > 1 {
        let mut next = Vec::with_capacity(terms.len().div_ceil(2));
        let mut it = terms.into_iter();
        while let Some(a) = it.next() {
            next.push(match it.next() {
                Some(b) => a.add(&b),
                None => a,
            });
        }
        terms = next;
    }
    terms.pop().unwrap_or_else(Q::zero)
}

/// [`dual_volume`] by [`pulling_triangulation`] of the whole dual with all `n` dual facets
/// as the face structure at every level (quadratic in `n`): the reference route that
/// [`dual_volume`] is tested equal to.
pub fn dual_volume_global<Q: ExactScalar>(p: &Polytope<Q>) -> Q {
    let d = p.dim();
    let dual = dual_points(p);
    let all: Vec<usize> = (0..dual.len()).collect();
    let mut vol = Q::zero();
    for s in pulling_triangulation(&all, d, p.vertex_facets(), Pull::Min) {
        let q0 = &dual[s[0]];
        let rows: Vec<Vec<Q>> = s[1..].iter().map(|&k| sub(&dual[k], q0)).collect();
        vol.add_assign(&det(&rows).abs());
    }
    vol.div(&factorial::<Q>(d))
}

/// The off-diagonal entries by the dual-wall formula (any d), one per edge of
/// [`Polytope::edges`]: `M_ij = d · vol_d(conv(0, G*_ij, r)) / |r|²`, `r = v_j − v_i`,
/// `G*_ij = {a_f / b_f : f through v_i and v_j}`. The volume comes from a pulling
/// triangulation of the hull of those points.
pub fn dual_wall_weights<Q: ExactScalar>(p: &Polytope<Q>) -> Result<Vec<Q>, CdvError> {
    validate(p)?;
    let d = p.dim();
    let dual = dual_points(p);
    let mut out = Vec::with_capacity(p.edges().len());
    for &(i, j) in p.edges() {
        let r = sub(&p.vertices()[j], &p.vertices()[i]);
        let wall: Vec<usize> = p.vertex_facets()[i]
            .iter()
            .copied()
            .filter(|f| p.vertex_facets()[j].binary_search(f).is_ok())
            .collect();
        let mut pts = vec![vec![Q::zero(); d], r.clone()];
        pts.extend(wall.iter().map(|&f| dual[f].clone()));
        let pyramid = Polytope::from_vertices(&pts)
            .map_err(|e| CdvError::Internal(format!("the dual wall of edge {i}-{j}: {e}")))?;
        let vol = volume(&pyramid);
        out.push(Q::from_i64(d as i64).mul(&vol).div(&dot(&r, &r)));
    }
    Ok(out)
}

/// The volume of a bounded polytope, from a pulling triangulation of its face lattice.
pub fn volume<Q: ExactScalar>(p: &Polytope<Q>) -> Q {
    let d = p.dim();
    let all: Vec<usize> = (0..p.vertices().len()).collect();
    let scale = factorial::<Q>(d);
    let mut vol = Q::zero();
    for s in pulling_triangulation(&all, d, p.facet_vertices(), Pull::Min) {
        let v0 = &p.vertices()[s[0]];
        let rows: Vec<Vec<Q>> = s[1..].iter().map(|&k| sub(&p.vertices()[k], v0)).collect();
        vol.add_assign(&det(&rows).abs());
    }
    vol.div(&scale)
}

/// The off-diagonal entries by Lovász's formula (d = 3 only; `None` otherwise), one per
/// edge: `M_ij = |p_f − p_g| / (2 |v_i × v_j|)` with `p_f = a_f / b_f` for the two facets
/// `f, g` at the edge; since `p_f − p_g ∥ v_i × v_j`, this is the ratio of any non-zero
/// component, in absolute value.
pub fn lovasz_weights<Q: ExactScalar>(p: &Polytope<Q>) -> Result<Option<Vec<Q>>, CdvError> {
    validate(p)?;
    if p.dim() != 3 {
        return Ok(None);
    }
    let dual = dual_points(p);
    let pf = |f: usize| -> Vec<Q> { dual[f].clone() };
    let mut out = Vec::with_capacity(p.edges().len());
    for &(i, j) in p.edges() {
        let (a, b) = (&p.vertices()[i], &p.vertices()[j]);
        let cross = [
            a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
            a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
            a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
        ];
        let wall: Vec<usize> = p.vertex_facets()[i]
            .iter()
            .copied()
            .filter(|f| p.vertex_facets()[j].binary_search(f).is_ok())
            .collect();
        if wall.len() != 2 {
            return Err(CdvError::Internal(format!(
                "edge {i}-{j} of a 3-polytope lies on {} facets",
                wall.len()
            )));
        }
        let diff = sub(&pf(wall[0]), &pf(wall[1]));
        let k = (0..3)
            .find(|&k| !cross[k].is_zero())
            .ok_or_else(|| CdvError::Internal("v_i × v_j = 0".into()))?;
        let ratio = diff[k].div(&cross[k]);
        for c in 0..3 {
            if diff[c] != ratio.mul(&cross[c]) {
                return Err(CdvError::Internal(format!(
                    "p_f − p_g is not parallel to v_i × v_j at edge {i}-{j}"
                )));
            }
        }
        out.push(ratio.abs().div(&Q::from_i64(2)));
    }
    Ok(Some(out))
}

/// The paper's 2D closed form (d = 2 only; `None` otherwise), as a dense matrix: with the
/// vertices in counter-clockwise order around 0, `M_{i,i±1} = 1/Det[…]` (the two
/// consecutive vertices, in order) and
/// `M_ii = −Det[v_{i−1}, v_{i+1}] / (Det[v_{i−1}, v_i] Det[v_i, v_{i+1}])`.
pub fn closed_form_2d<Q: ExactScalar>(p: &Polytope<Q>) -> Result<Option<Vec<Vec<Q>>>, CdvError> {
    validate(p)?;
    if p.dim() != 2 {
        return Ok(None);
    }
    let n = p.vertices().len();
    let v = p.vertices();
    let det2 = |a: &[Q], b: &[Q]| a[0].mul(&b[1]).sub(&a[1].mul(&b[0]));
    // the cycle of the polygon from its edges
    let mut nb = vec![Vec::new(); n];
    for &(i, j) in p.edges() {
        nb[i].push(j);
        nb[j].push(i);
    }
    let mut cycle = vec![0usize];
    let mut prev = usize::MAX;
    while cycle.len() < n {
        let cur = cycle[cycle.len() - 1];
        let next = *nb[cur]
            .iter()
            .find(|&&j| j != prev)
            .ok_or_else(|| CdvError::Internal("the polygon's edges are not a cycle".into()))?;
        prev = cur;
        cycle.push(next);
    }
    if det2(&v[cycle[0]], &v[cycle[1]]).sign() == Ordering::Less {
        cycle.reverse();
    }
    let mut m = vec![vec![Q::zero(); n]; n];
    for k in 0..n {
        let (a, b, c) = (cycle[(k + n - 1) % n], cycle[k], cycle[(k + 1) % n]);
        let dab = det2(&v[a], &v[b]);
        let dbc = det2(&v[b], &v[c]);
        m[b][a] = dab.recip();
        m[b][c] = dbc.recip();
        m[b][b] = det2(&v[a], &v[c]).neg().div(&dab.mul(&dbc));
    }
    Ok(Some(m))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::corpus::{corpus, CaseInput};
    use crate::Rational;

    /// The 3D charge `3k − 4` per vertex with `k` edges is the count of
    /// [`dual_simplex_count`] on the vertex's cone, at every non-simple vertex of the
    /// bounded 3D corpus cases.
    #[test]
    fn simplices_3d_is_the_polar_dual_count() {
        let mut seen = 0;
        for case in corpus() {
            let CaseInput::Generators(g) = &case.input else {
                continue;
            };
            let Ok(p) = Polytope::<Rational>::from_generators(g) else {
                continue;
            };
            if p.dim() != 3 || !p.is_bounded() {
                continue;
            }
            let n = p.vertices().len();
            let mut nbrs: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
            for (e, &(i, j)) in p.edges().iter().enumerate() {
                nbrs[i].push((j, e));
                nbrs[j].push((i, e));
            }
            for (i, nb) in nbrs.iter().enumerate() {
                if nb.len() == 3 {
                    continue;
                }
                let (cone, _) = tangent_cone(&p, i, nb);
                let count = dual_simplex_count(&cone, usize::MAX).unwrap();
                assert_eq!(simplices_3d(nb.len()), count, "{} vertex {i}", case.name);
                seen += 1;
            }
        }
        assert!(seen > 0);
    }
}
