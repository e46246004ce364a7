//! Convex polyhedra in any dimension with their exact combinatorics.
//!
//! A [`Polytope`] is a full-dimensional, pointed convex polyhedron `P ⊂ R^d` (bounded, or
//! unbounded with rays). It is built exactly from a V-representation
//! ([`Polytope::from_generators`], [`Polytope::from_vertices`]) or an H-representation
//! ([`Polytope::from_inequalities`]) by the double description method over big integers
//! (see [`dd`]) or, from generators, by a randomized incremental hull (see
//! [`incremental`]; [`HullAlgorithm`] chooses), and carries: its vertices and extreme rays, its facets as primitive
//! integer inequalities, vertex–facet and ray–facet incidences, the edge graph, vertex
//! figures and the face lattice.
//!
//! `Polytope<f64>` is made from an exact one with [`Polytope::from_exact`]: the same
//! combinatorics, the coordinates rounded, so floating point never decides a predicate.

mod bitset;
pub mod dd;
mod faces;
mod hull2d;
pub mod incremental;
mod input;
mod small_rank;
pub mod triangulation;

pub use faces::FaceLattice;
pub(crate) use faces::FACE_WORK;
pub use input::{Generator, Inequality};

use crate::progress::Progress;
use crate::scalar::{ExactScalar, Scalar};

/// Why an input does not describe a full-dimensional pointed polyhedron.
///
/// Row indices are 0-based positions in the input slice.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PolytopeError {
    /// No rows at all.
    #[error("the input has no rows")]
    Empty,
    /// The ambient dimension is below the supported minimum.
    #[error("dimension {dim} is not supported (need at least 1)")]
    DimensionTooSmall {
        /// The dimension given.
        dim: usize,
    },
    /// The ambient dimension is above the configured limit.
    #[error("dimension {dim} exceeds the limit of {limit}")]
    DimensionTooLarge {
        /// The dimension given.
        dim: usize,
        /// The limit.
        limit: usize,
    },
    /// A row has a different number of coordinates than the first row.
    #[error("row {row} has {got} coordinates, expected {expected}")]
    WrongLength {
        /// The row.
        row: usize,
        /// The number of coordinates of row 0.
        expected: usize,
        /// The number of coordinates of this row.
        got: usize,
    },
    /// Two generator rows are equal (points) or positively parallel (rays).
    #[error("row {row} duplicates row {first}")]
    Duplicate {
        /// The later row.
        row: usize,
        /// The earlier row it repeats.
        first: usize,
    },
    /// A ray with direction 0.
    #[error("row {row} is a ray with zero direction")]
    ZeroRay {
        /// The row.
        row: usize,
    },
    /// An inequality `0·y ≤ b` with `b < 0`: nothing satisfies it.
    #[error("row {row} is an inequality with zero normal and negative right-hand side: the polyhedron is empty")]
    ContradictoryRow {
        /// The row.
        row: usize,
    },
    /// A V-representation of a bounded polytope needs at least `d + 1` points.
    #[error("{got} points and no rays cannot span dimension {dim}: need at least {}", dim + 1)]
    TooFewPoints {
        /// The ambient dimension.
        dim: usize,
        /// The number of points.
        got: usize,
    },
    /// The input lies in a proper affine subspace.
    #[error(
        "the input is not full-dimensional: its affine hull has dimension {affine_dim} in R^{dim}"
    )]
    NotFullDimensional {
        /// The ambient dimension.
        dim: usize,
        /// The dimension of the affine hull of the polyhedron.
        affine_dim: usize,
    },
    /// The polyhedron contains a line: it is not pointed.
    #[error("the polyhedron contains a line (lineality space of dimension {lineality_dim}); only pointed polyhedra are supported")]
    Lineality {
        /// The dimension of the lineality space.
        lineality_dim: usize,
    },
    /// The H-representation has no solution.
    #[error("the inequalities have no common solution: the polyhedron is empty")]
    Infeasible,
    /// A size limit of the exact engine was exceeded.
    #[error("{what} exceeds the limit of {limit}")]
    LimitExceeded {
        /// What was too large.
        what: &'static str,
        /// The limit.
        limit: usize,
    },
    /// A work budget of the exact engine would be exceeded: detected *before* the work is
    /// done, from an estimate (see [`Limits::max_dd_work`]).
    #[error("{what} would reach {needed}, more than the limit of {limit}")]
    BudgetExceeded {
        /// Which budget, naming its [`Limits`] field.
        what: &'static str,
        /// The amount spent so far plus the estimate of the next step.
        needed: u64,
        /// The limit.
        limit: u64,
    },
}

/// What became of one input row.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RowRole {
    /// A point row that is vertex number `i` of the polytope.
    Vertex(usize),
    /// A ray row that is extreme ray number `j`.
    Ray(usize),
    /// A point or ray row that is not extreme (inside, or on a face but not a vertex/ray).
    RedundantGenerator,
    /// An inequality row that defines facet number `k` (the first such row for `k`).
    Facet(usize),
    /// An inequality row that defines no facet (implied by the others, or a repeat).
    RedundantInequality,
}

/// Limits of the exact engine (to bound time and memory on hostile input).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Largest ambient dimension accepted.
    pub max_dim: usize,
    /// Largest number of intermediate rays kept by the double description method.
    pub max_dd_rays: usize,
    /// Largest estimated work of one double description run, in units of about one
    /// 64-bit limb product, checked *before* each step of the work. Inserting row `a`
    /// into the current rays `R` is charged, in turn: `|R| · D · M(a, R)` before the dot
    /// products; `|R⁺| · |R⁻| · words` before screening the pairs of a positive and a
    /// negative ray by their common tight rows; and, before testing and combining the
    /// pairs that pass (counted first, by the same cheap screen), per pair the adjacency
    /// test (`c · D² · M(a, a)` by rank for `c` common rows, or `|R| · D · words` by
    /// incidences, whichever the engine runs) plus `2D · M(a·r, R) + D · M(2 (a·r, R))`
    /// for the combination and its gcd. Here `D` is the homogeneous dimension, `M` the
    /// cost of one product of the largest entries involved (schoolbook below 64 limbs,
    /// quasi-linear above, plus a constant), `words` the size of an incidence set. The
    /// charges are deterministic (never time-based) and accumulate over the run; on the
    /// reference machine one unit is about 1–2 ns. The incremental hull
    /// ([`HullAlgorithm::Incremental`]) charges the same budget: `D · M` per predicate and
    /// `D⁴ · M` per new simplex, each before the work.
    pub max_dd_work: u64,
    /// Which route finds the facets of a V-representation.
    pub algorithm: HullAlgorithm,
}

/// The route from generators to facets ([`Limits::algorithm`]). Every route gives the
/// same [`Polytope`]: the same vertices, rays, facets (in the same order), incidences,
/// edges and row roles.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum HullAlgorithm {
    /// Chosen by measurement: the monotone chain for bounded polygons, the incremental
    /// hull for bounded polytopes in 3D and for bounded polytopes in dimension `d ≥ 4`
    /// given by at least `8 d` points (`16 d` from 7D on) that no sampled hyperplane
    /// crowds (an exact test before the work: degenerate input such as cubes and grids
    /// goes to the double description), the double description otherwise (input with
    /// rays, dimension 1, few points in high dimension, and input the incremental hull
    /// runs out of budget on).
    #[default]
    Auto,
    /// The randomized incremental hull ([`incremental`]) for bounded input in dimension 2
    /// and more; input with rays, and dimension 1, use the double description.
    Incremental,
    /// Always the double description ([`dd`]).
    Dd,
}

/// The default of [`Limits::max_dd_work`]: `2^33` ≈ 8.6·10⁹ units, about 10–20 s of
/// work. Measured (release build, one core of a shared 2-core machine): the
/// 14-cross-polytope is charged 2.4·10⁸ (0.5 s); 30 random points in R^6 with 3000-digit
/// coordinates 7.5·10⁹ (17 s); the 20-cross-polytope (2^20 facets) would need more than
/// 1.1·10¹⁰ by its 38th of 40 rows and stops there after 9.5 s.
pub const DEFAULT_MAX_DD_WORK: u64 = 1 << 33;

/// The default budget of [`Polytope::face_lattice_within`] and
/// [`Polytope::f_vector_within`] (and of `hull --out json --max-face-work`): `2^28` ≈
/// 2.7·10⁸ units (one 64-bit word of an incidence set touched, four per word kept), a few
/// seconds of work and under 1 GB of face sets. Measured (release build, one core of the
/// 2-core machine): the 10-cube's f-vector (59 049 faces) passes; the cut polytope of
/// `K_6` (15D, 32 vertices, 368 facets) is refused after about 1.4 s, the 12-cube (531 441
/// faces, 4 096 vertices) after 0.3 s (with `--max-face-work 10^11` it finishes in 5.6 s).
pub const DEFAULT_MAX_FACE_WORK: u64 = 1 << 28;

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_dim: 32,
            max_dd_rays: 2_000_000,
            max_dd_work: DEFAULT_MAX_DD_WORK,
            algorithm: HullAlgorithm::Auto,
        }
    }
}

/// A full-dimensional pointed convex polyhedron with exact combinatorics.
///
/// Vertices keep the order of the input rows that produced them (for an H-representation:
/// lexicographic order); facets keep the order of the input inequalities (for a
/// V-representation: lexicographic order of their primitive integer rows `(b, a)`).
#[derive(Clone, Debug)]
pub struct Polytope<T> {
    pub(crate) dim: usize,
    pub(crate) vertices: Vec<Vec<T>>,
    pub(crate) rays: Vec<Vec<T>>,
    pub(crate) facets: Vec<Inequality<T>>,
    pub(crate) facet_vertices: Vec<Vec<usize>>,
    pub(crate) facet_rays: Vec<Vec<usize>>,
    pub(crate) vertex_facets: Vec<Vec<usize>>,
    pub(crate) ray_facets: Vec<Vec<usize>>,
    pub(crate) edges: Vec<(usize, usize)>,
    pub(crate) ray_edges: Vec<(usize, usize)>,
    pub(crate) input_roles: Vec<RowRole>,
}

/// The facets and edges around one vertex: combinatorially the vertex figure (its
/// facets are the facets of `P` through the vertex, its vertices the edges at the vertex).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexFigure {
    /// The vertex.
    pub vertex: usize,
    /// Facets of `P` through the vertex, ascending.
    pub facets: Vec<usize>,
    /// Edges at the vertex: `Edge::Bounded(j)` to vertex `j`, `Edge::Unbounded(r)` along ray `r`.
    pub edges: Vec<EdgeEnd>,
    /// For each entry of `edges`, the positions in `facets` of the facets containing that edge.
    pub edge_facets: Vec<Vec<usize>>,
}

/// The far end of an edge at a vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum EdgeEnd {
    /// A bounded edge to this vertex.
    Vertex(usize),
    /// An unbounded edge in the direction of this ray.
    Ray(usize),
}

impl<T: Scalar> Polytope<T> {
    /// The ambient dimension `d`.
    pub fn dim(&self) -> usize {
        self.dim
    }
    /// The vertices.
    pub fn vertices(&self) -> &[Vec<T>] {
        &self.vertices
    }
    /// The extreme rays, as primitive integer directions.
    pub fn rays(&self) -> &[Vec<T>] {
        &self.rays
    }
    /// `true` if there are no rays.
    pub fn is_bounded(&self) -> bool {
        self.rays.is_empty()
    }
    /// The facets `a·y ≤ b`, with `(b, a)` a primitive integer vector.
    pub fn facets(&self) -> &[Inequality<T>] {
        &self.facets
    }
    /// For each facet, the vertices on it (ascending).
    pub fn facet_vertices(&self) -> &[Vec<usize>] {
        &self.facet_vertices
    }
    /// For each facet, the rays parallel to it (ascending).
    pub fn facet_rays(&self) -> &[Vec<usize>] {
        &self.facet_rays
    }
    /// For each vertex, the facets through it (ascending).
    pub fn vertex_facets(&self) -> &[Vec<usize>] {
        &self.vertex_facets
    }
    /// For each ray, the facets parallel to it (ascending).
    pub fn ray_facets(&self) -> &[Vec<usize>] {
        &self.ray_facets
    }
    /// The bounded edges `(i, j)`, `i < j`, sorted.
    pub fn edges(&self) -> &[(usize, usize)] {
        &self.edges
    }
    /// The unbounded edges `(vertex, ray)`, sorted.
    pub fn ray_edges(&self) -> &[(usize, usize)] {
        &self.ray_edges
    }
    /// What became of each input row.
    pub fn input_roles(&self) -> &[RowRole] {
        &self.input_roles
    }
    /// The input rows (generators) that are not extreme.
    pub fn redundant_rows(&self) -> Vec<usize> {
        self.input_roles
            .iter()
            .enumerate()
            .filter(|(_, r)| matches!(r, RowRole::RedundantGenerator))
            .map(|(i, _)| i)
            .collect()
    }

    /// The neighbours of every vertex along edges: `EdgeEnd::Vertex` and `EdgeEnd::Ray`.
    pub fn vertex_neighbours(&self) -> Vec<Vec<EdgeEnd>> {
        let mut out = vec![Vec::new(); self.vertices.len()];
        for &(i, j) in &self.edges {
            out[i].push(EdgeEnd::Vertex(j));
            out[j].push(EdgeEnd::Vertex(i));
        }
        for &(i, r) in &self.ray_edges {
            out[i].push(EdgeEnd::Ray(r));
        }
        for v in &mut out {
            v.sort();
        }
        out
    }

    /// The vertex figure of vertex `i`: the facets and edges at `v_i` and which facets
    /// contain which edge.
    ///
    /// # Panics
    /// If `i` is not a vertex index.
    pub fn vertex_figure(&self, i: usize) -> VertexFigure {
        let facets = self.vertex_facets[i].clone();
        let edges = self.vertex_neighbours().swap_remove(i);
        let edge_facets = edges
            .iter()
            .map(|e| {
                let other: &[usize] = match *e {
                    EdgeEnd::Vertex(j) => &self.vertex_facets[j],
                    EdgeEnd::Ray(r) => &self.ray_facets[r],
                };
                facets
                    .iter()
                    .enumerate()
                    .filter(|(_, f)| other.binary_search(f).is_ok())
                    .map(|(k, _)| k)
                    .collect()
            })
            .collect();
        VertexFigure {
            vertex: i,
            facets,
            edges,
            edge_facets,
        }
    }

    /// The face lattice (all non-empty faces, by dimension). The number of faces can be
    /// exponential in the vertices and facets (the 15-dimensional cut polytope of `K_6`,
    /// 32 vertices and 368 facets, has more than a million): for input from outside, use
    /// [`face_lattice_within`](Self::face_lattice_within).
    pub fn face_lattice(&self) -> FaceLattice {
        FaceLattice::new(self, u64::MAX).expect("no budget of u64::MAX units runs out")
    }

    /// [`face_lattice`](Self::face_lattice), refused with [`PolytopeError::BudgetExceeded`]
    /// before its work would pass `max_work` units (one unit per 64-bit word of an
    /// incidence set touched or stored: see [`DEFAULT_MAX_FACE_WORK`]), so that the work
    /// and memory spent before a refusal stay proportional to `max_work`.
    pub fn face_lattice_within(&self, max_work: u64) -> Result<FaceLattice, PolytopeError> {
        FaceLattice::new(self, max_work)
    }

    /// The f-vector `(f_0, …, f_{d−1})`: the number of faces of each dimension below `d`
    /// (from the face lattice, without a limit: see
    /// [`f_vector_within`](Self::f_vector_within)).
    pub fn f_vector(&self) -> Vec<usize> {
        self.f_vector_within(u64::MAX)
            .expect("no budget of u64::MAX units runs out")
    }

    /// [`f_vector`](Self::f_vector) within [`face_lattice_within`](Self::face_lattice_within)'s
    /// budget of `max_work` units (the faces are counted level by level, without their
    /// index lists).
    pub fn f_vector_within(&self, max_work: u64) -> Result<Vec<usize>, PolytopeError> {
        let mut f = vec![0; self.dim];
        faces::face_levels(self, max_work, &mut 0, |k, level| f[k] = level.len())?;
        Ok(f)
    }

    /// The same polyhedron with coordinates converted to another scalar type (exactly
    /// between rational backends, rounded to nearest for `f64`); the combinatorics are
    /// copied, never recomputed.
    pub fn convert<U: Scalar>(&self) -> Polytope<U>
    where
        T: ExactScalar,
    {
        let cv = |v: &Vec<T>| v.iter().map(U::from_exact).collect::<Vec<U>>();
        Polytope {
            dim: self.dim,
            vertices: self.vertices.iter().map(cv).collect(),
            rays: self.rays.iter().map(cv).collect(),
            facets: self
                .facets
                .iter()
                .map(|f| Inequality {
                    a: cv(&f.a),
                    b: U::from_exact(&f.b),
                })
                .collect(),
            facet_vertices: self.facet_vertices.clone(),
            facet_rays: self.facet_rays.clone(),
            vertex_facets: self.vertex_facets.clone(),
            ray_facets: self.ray_facets.clone(),
            edges: self.edges.clone(),
            ray_edges: self.ray_edges.clone(),
            input_roles: self.input_roles.clone(),
        }
    }
}

impl Polytope<f64> {
    /// The floating-point twin of an exact polytope: same combinatorics, coordinates
    /// rounded to nearest.
    pub fn from_exact<Q: ExactScalar>(p: &Polytope<Q>) -> Self {
        p.convert()
    }
}

impl<Q: ExactScalar> Polytope<Q> {
    /// The convex hull of points (no rays), exactly. See [`Polytope::from_generators`].
    pub fn from_vertices(points: &[Vec<Q>]) -> Result<Self, PolytopeError> {
        let rows: Vec<Generator<Q>> = points.iter().cloned().map(Generator::Point).collect();
        Self::from_generators(&rows)
    }

    /// The polyhedron `conv(points) + cone(rays)`, exactly. A list of rays only denotes the
    /// cone with apex 0. Uses the default [`Limits`] and reports no progress; see
    /// [`Polytope::from_generators_with`].
    pub fn from_generators(rows: &[Generator<Q>]) -> Result<Self, PolytopeError> {
        Self::from_generators_with(rows, &Limits::default(), &Progress::none())
    }

    /// [`Polytope::from_generators`] with explicit limits and a progress sink.
    ///
    /// The route is `limits.algorithm` ([`HullAlgorithm`]); every route gives the same
    /// result. With [`HullAlgorithm::Auto`], a bounded polygon (`d = 2`, points only) is
    /// built by an exact monotone chain in `O(n log n)` (the limits do not apply to it);
    /// bounded polytopes in 3D (and in `d ≥ 4` as described at [`HullAlgorithm::Auto`]) by
    /// the randomized incremental hull ([`incremental`]), reporting each point to `progress` under
    /// [`incremental::INCREMENTAL_STAGE`]; otherwise the double description runs,
    /// reporting each inserted row under the stage [`dd::DD_STAGE`] (`done` of `total`
    /// generators). Both fail with [`PolytopeError::BudgetExceeded`] (and the double
    /// description with [`PolytopeError::LimitExceeded`]) when `limits` would be
    /// exceeded.
    pub fn from_generators_with(
        rows: &[Generator<Q>],
        limits: &Limits,
        progress: &Progress,
    ) -> Result<Self, PolytopeError> {
        dd::from_generators(rows, limits, progress, dd::Engine::of(limits.algorithm))
    }

    /// The polyhedron `{y : a·y ≤ b for every row}`, exactly. Uses the default [`Limits`]
    /// and reports no progress; see [`Polytope::from_inequalities_with`].
    pub fn from_inequalities(rows: &[Inequality<Q>]) -> Result<Self, PolytopeError> {
        Self::from_inequalities_with(rows, &Limits::default(), &Progress::none())
    }

    /// [`Polytope::from_inequalities`] with explicit limits and a progress sink: the
    /// double description reports each inserted row to `progress` under the stage
    /// [`dd::DD_STAGE`] (`done` of `total` constraints). The facets are then the rows
    /// whose tight vertices and rays span a hyperplane; with a forced
    /// [`Limits::algorithm`] they are recomputed from the vertices instead, a second run
    /// reported the same way.
    pub fn from_inequalities_with(
        rows: &[Inequality<Q>],
        limits: &Limits,
        progress: &Progress,
    ) -> Result<Self, PolytopeError> {
        dd::from_inequalities(rows, limits, progress)
    }
}
