//! Identity checks as data, used by `verify`, the tests and the fuzz targets.
//!
//! A [`Check`] is the outcome of one exact identity on one input: its stable name, whether
//! it holds, and on failure a sentence naming the first counterexample. Nothing here uses
//! floating point: every predicate is decided in the exact scalar type.
//!
//! The hull identities ([`hull_checks`]) re-derive every piece of combinatorics of a
//! [`Polytope`] from its coordinates alone — incidences from `a·v = b`, edges from ranks of
//! facet normals, the face count from Euler's relation — so that a wrong hull is caught
//! even when it is self-consistent. They work on a [`HullView`], a plain copy of the
//! polytope's data, so that tests can corrupt it and watch the checks fail.
//!
//! Stable identifiers (the `identity` field, also in `verify --json`):
//!
//! | identity | definition |
//! |---|---|
//! | [`HULL_BUILDS`] | the exact hull of the input is computed without error |
//! | [`V_H_V_ROUNDTRIP`] | V input: `from_inequalities(facets)` has the same vertex set (exact points) and ray set (primitive directions) |
//! | [`H_V_H_ROUNDTRIP`] | H input: `from_generators(vertices, rays)` has the same facet set (primitive `(b, a)`) |
//! | [`EULER_POINCARE`] | bounded: `Σ_{i<d} (−1)^i f_i = 1 − (−1)^d`; unbounded: `Σ_{i<d} (−1)^i f_i + (−1)^d = 0` |
//! | [`F_VECTOR_CONSISTENT`] | `f_0 = #vertices`, `f_1 = #bounded + #unbounded edges`, `f_{d−1} = #facets` (and `f_d = 1` if listed) |
//! | [`INCIDENCES_EXACT`] | the stored vertex–facet and ray–facet incidences equal `{a·v = b}` and `{a·r = 0}` |
//! | [`FACETS_PRIMITIVE`] | each facet row `(b, a)` is integral with gcd 1 and `a ≠ 0`; no two facets are equal |
//! | [`FACETS_TIGHT`] | each facet contains a vertex `v_0`, and `rank({v − v_0 : v on it} ∪ {rays on it}) = d − 1` |
//! | [`VERTICES_SIMPLE_OR_MORE`] | each vertex lies on facets whose normals have rank `d` (so on at least `d` facets) |
//! | [`RAYS_EXTREME`] | each ray is a non-zero primitive direction on facets whose normals have rank `d − 1` |
//! | [`EDGES_ALGEBRAIC`] | `{i, j}` is a bounded edge iff the facets through `v_i` and `v_j` have normals of rank `d − 1`; likewise `(i, r)` for unbounded edges |
//! | [`INPUT_SATISFIES_FACETS`] | V input: every input point has `a·v ≤ b` and every input ray `a·r ≤ 0`, for every facet |
//! | [`GENERATORS_SATISFY_INPUT`] | H input: every vertex has `a·v ≤ b` and every ray `a·r ≤ 0`, for every input row |
//! | [`INPUT_ROLES_CONSISTENT`] | every row has a role of its kind; vertex/ray/facet roles point at an equal object, each object exactly once; redundant rows are independently not extreme |
//!
//! The Wachspress coordinate identities ([`coordinate_checks`], run on every corpus case of
//! dimension 2 to [`COORDINATE_CHECKS_MAX_DIM`]) work on [`Sample`]s: the exact
//! coordinates at deterministic points ([`sample_points`]: the centroid, a generic interior
//! point, points in the relative interiors of the first and last facets and of the first
//! edge, every vertex). Stable identifiers:
//!
//! | identity | definition |
//! |---|---|
//! | [`COORDINATES_EVALUATE`] | the exact coordinates are computed at every sample |
//! | [`PARTITION_OF_UNITY`] | `Σ b_i = 1` and `b_i · Σ w = w_i`, `Σ w ≠ 0` |
//! | [`LINEAR_PRECISION`] | `Σ b_i v_i + Σ_j (μ_j / Σ w) r_j = x` |
//! | [`RAY_COORDINATES`] | unbounded only: the reported `c_j` equal `μ_j / Σ w` and `Σ b_i v_i + Σ_j c_j r_j = x` |
//! | [`NON_NEGATIVE_INSIDE`] | `b_i, w_i, μ_j ≥ 0` at every sample; at interior samples location `interior` and all `> 0` |
//! | [`DELTA_AT_VERTICES`] | at `v_j`: location `vertex`, face `{j}`, `b_i = δ_ij`, `μ = 0` |
//! | [`BOUNDARY_AGREEMENT`] | on a facet / edge point: location `boundary`, face = the generators on it; 0 off it; on it the coordinates of the face as its own polytope in an affine chart built here (segment: linear interpolation); and `max |β(x_t) − β(x_b)|`, `β = (b, μ/Σw)`, `x_t = (1 − t) x_b + t c`, strictly decreases over `t = 10^{-3..8}` with a last step `≥ 5×` |
//! | [`GRADIENT_IDENTITIES`] | at interior samples `Σ ∇b_i = 0`; bounded: `Σ v_i ⊗ ∇b_i = I` |
//! | [`AFFINE_INVARIANCE`] | under the fixed `y ↦ A y + t` of [`affine_map`]: the image polytope's coordinates at the image points equal `b` (input order), `(μ'_j/Σw') r'_j = A (μ_j/Σw) r_j` |
//! | [`SIMPLEX_BARYCENTRIC`] | simplices only: `b` = the solution of `Σ λ_i v_i = x`, `Σ λ_i = 1` |
//! | [`BOX_MULTILINEAR`] | axis-parallel boxes only: `b_v = Π_k (x_k − lo_k or hi_k − x_k)/(hi_k − lo_k)` |
//! | [`STOKES`] | at interior samples, the polar dual of `P − x` ([`crate::dual`]): `Σ_i A_i + Σ_j B_j = 0` for its area vectors (eq. (1)) |
//! | [`WEIGHTED_NORMALS`] | `A_i = w_i (v_i − x)` with `w_i` the dual-pyramid weight, `B_j = μ_j r_j` |
//! | [`ROUTES_AGREE`] | the dual-pyramid weights and ray weights (route (a)) equal Warren's closed form (route (b)), and so do the coordinates |
//! | [`CANONICAL_FUNCTION`] | `Σ_i w_i = d · vol(d[P − x])` (the volume from an independent triangulation of the dual) |

mod cone_cdv;
mod emit;
pub use cone_cdv::*;
pub use emit::emit_corpus;

use crate::corpus::{corpus, Case, CaseInput};
use crate::dual::{self, polar_dual_by_hull, PolarDual};
use crate::linalg::{dot, null_space, rank, solve};
use crate::polytope::{EdgeEnd, Generator, Inequality, Polytope, RowRole};
use crate::scalar::{primitive_integer_vector, ExactInt, ExactScalar, Rational, Scalar};
use crate::wachspress::{CoordError, Coordinates, Location, Options, Wachspress};
use std::cmp::Ordering;
use std::collections::BTreeSet;

/// `hull_builds`: the exact hull is computed without error.
pub const HULL_BUILDS: &str = "hull_builds";
/// `v_h_v_roundtrip`: V → H → V returns the vertex and ray sets.
pub const V_H_V_ROUNDTRIP: &str = "v_h_v_roundtrip";
/// `h_v_h_roundtrip`: H → V → H returns the facet set.
pub const H_V_H_ROUNDTRIP: &str = "h_v_h_roundtrip";
/// `euler_poincare`: the Euler–Poincaré relation of the f-vector.
pub const EULER_POINCARE: &str = "euler_poincare";
/// `f_vector_consistent`: the f-vector agrees with the vertex, edge and facet lists.
pub const F_VECTOR_CONSISTENT: &str = "f_vector_consistent";
/// `incidences_exact`: stored incidences equal the exact ones.
pub const INCIDENCES_EXACT: &str = "incidences_exact";
/// `facets_primitive`: facets are distinct primitive integer rows with non-zero normal.
pub const FACETS_PRIMITIVE: &str = "facets_primitive";
/// `facets_tight`: every facet is tight at generators spanning dimension `d − 1`.
pub const FACETS_TIGHT: &str = "facets_tight";
/// `vertices_simple_or_more`: every vertex lies on facets with normals of rank `d`.
pub const VERTICES_SIMPLE_OR_MORE: &str = "vertices_simple_or_more";
/// `rays_extreme`: every ray lies on facets with normals of rank `d − 1`.
pub const RAYS_EXTREME: &str = "rays_extreme";
/// `edges_algebraic`: the edge lists equal the algebraically determined edges.
pub const EDGES_ALGEBRAIC: &str = "edges_algebraic";
/// `input_satisfies_facets`: every input generator satisfies every facet.
pub const INPUT_SATISFIES_FACETS: &str = "input_satisfies_facets";
/// `generators_satisfy_input`: every vertex and ray satisfies every input inequality.
pub const GENERATORS_SATISFY_INPUT: &str = "generators_satisfy_input";
/// `input_roles_consistent`: the role of every input row is right.
pub const INPUT_ROLES_CONSISTENT: &str = "input_roles_consistent";

/// The outcome of one identity check.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Check {
    /// A short stable identifier, e.g. `"euler_poincare"`.
    pub identity: String,
    /// Whether the identity holds exactly.
    pub holds: bool,
    /// On failure, the first counterexample in words; `None` when the identity holds.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
}

impl Check {
    /// A check that holds.
    pub fn pass(identity: &str) -> Self {
        Check {
            identity: identity.to_string(),
            holds: true,
            detail: None,
        }
    }
    /// A check that fails, with the reason.
    pub fn fail(identity: &str, detail: impl Into<String>) -> Self {
        Check {
            identity: identity.to_string(),
            holds: false,
            detail: Some(detail.into()),
        }
    }
    /// From a result: `Ok` holds, `Err` carries the counterexample.
    pub fn from_result(identity: &str, r: Result<(), String>) -> Self {
        match r {
            Ok(()) => Check::pass(identity),
            Err(e) => Check::fail(identity, e),
        }
    }
}

/// The checks run on one corpus case, with a summary of the hull.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CaseReport {
    /// The case name.
    pub name: String,
    /// The ambient dimension.
    pub dimension: usize,
    /// The number of vertices (0 if the hull failed).
    pub vertices: usize,
    /// The number of extreme rays.
    pub rays: usize,
    /// The number of facets.
    pub facets: usize,
    /// The f-vector as reported by the face lattice.
    pub f_vector: Vec<usize>,
    /// The checks, in a fixed order.
    pub checks: Vec<Check>,
}

impl CaseReport {
    /// The number of checks that hold.
    pub fn passed(&self) -> usize {
        self.checks.iter().filter(|c| c.holds).count()
    }
    /// `true` if every check holds.
    pub fn ok(&self) -> bool {
        self.checks.iter().all(|c| c.holds)
    }
}

/// A plain copy of everything a [`Polytope`] reports, on which the hull checks run.
///
/// Built with [`HullView::of`]; its fields are public so that tests can corrupt one piece
/// and see that the corresponding check fails.
#[derive(Clone, Debug, PartialEq)]
pub struct HullView<Q> {
    /// The ambient dimension.
    pub dim: usize,
    /// The vertices.
    pub vertices: Vec<Vec<Q>>,
    /// The extreme rays.
    pub rays: Vec<Vec<Q>>,
    /// The facets `a·y ≤ b`.
    pub facets: Vec<Inequality<Q>>,
    /// For each facet, the vertices on it.
    pub facet_vertices: Vec<Vec<usize>>,
    /// For each facet, the rays parallel to it.
    pub facet_rays: Vec<Vec<usize>>,
    /// For each vertex, the facets through it.
    pub vertex_facets: Vec<Vec<usize>>,
    /// For each ray, the facets parallel to it.
    pub ray_facets: Vec<Vec<usize>>,
    /// The bounded edges `(i, j)`.
    pub edges: Vec<(usize, usize)>,
    /// The unbounded edges `(vertex, ray)`.
    pub ray_edges: Vec<(usize, usize)>,
    /// The role of each input row.
    pub input_roles: Vec<RowRole>,
    /// The f-vector from the face lattice.
    pub f_vector: Vec<usize>,
}

impl<Q: ExactScalar> HullView<Q> {
    /// Copies the data of a polytope (computes its face lattice once for the f-vector).
    pub fn of(p: &Polytope<Q>) -> Self {
        HullView {
            dim: p.dim(),
            vertices: p.vertices().to_vec(),
            rays: p.rays().to_vec(),
            facets: p.facets().to_vec(),
            facet_vertices: p.facet_vertices().to_vec(),
            facet_rays: p.facet_rays().to_vec(),
            vertex_facets: p.vertex_facets().to_vec(),
            ray_facets: p.ray_facets().to_vec(),
            edges: p.edges().to_vec(),
            ray_edges: p.ray_edges().to_vec(),
            input_roles: p.input_roles().to_vec(),
            f_vector: p.f_vector(),
        }
    }
}

/// Every hull identity of the table in the module documentation, for the input `input`
/// and its hull `p`, in a fixed order.
pub fn hull_checks<Q: ExactScalar>(input: &CaseInput<Q>, p: &Polytope<Q>) -> Vec<Check> {
    view_checks(input, &HullView::of(p))
}

/// [`hull_checks`] on a [`HullView`].
pub fn view_checks<Q: ExactScalar>(input: &CaseInput<Q>, h: &HullView<Q>) -> Vec<Check> {
    let mut out = Vec::new();
    match input {
        CaseInput::Generators(_) => out.push(check_v_h_v(h)),
        CaseInput::Inequalities(_) => out.push(check_h_v_h(h)),
    }
    out.push(check_euler_poincare(h));
    out.push(check_f_vector_consistent(h));
    out.push(check_incidences_exact(h));
    out.push(check_facets_primitive(h));
    out.push(check_facets_tight(h));
    out.push(check_vertices_simple_or_more(h));
    out.push(check_rays_extreme(h));
    out.push(check_edges_algebraic(h));
    match input {
        CaseInput::Generators(rows) => out.push(check_input_satisfies_facets(rows, h)),
        CaseInput::Inequalities(rows) => out.push(check_generators_satisfy_input(rows, h)),
    }
    out.push(check_input_roles(input, h));
    out
}

/// Builds the hull of one case and runs every check on it.
pub fn check_case<Q: ExactScalar>(case: &Case<Q>) -> CaseReport {
    let dim = case.input.dim().unwrap_or(0);
    let built = match &case.input {
        CaseInput::Generators(rows) => Polytope::from_generators(rows),
        CaseInput::Inequalities(rows) => Polytope::from_inequalities(rows),
    };
    match built {
        Ok(p) => {
            let h = HullView::of(&p);
            let mut checks = vec![Check::pass(HULL_BUILDS)];
            checks.extend(view_checks(&case.input, &h));
            if h.dim <= COORDINATE_CHECKS_MAX_DIM {
                checks.extend(coordinate_checks(&p));
                checks.extend(cone_checks(&p));
                if p.is_bounded() {
                    checks.extend(cdv_checks(&case.name, &p));
                }
            }
            CaseReport {
                name: case.name.clone(),
                dimension: h.dim,
                vertices: h.vertices.len(),
                rays: h.rays.len(),
                facets: h.facets.len(),
                f_vector: h.f_vector.clone(),
                checks,
            }
        }
        Err(e) => CaseReport {
            name: case.name.clone(),
            dimension: dim,
            vertices: 0,
            rays: 0,
            facets: 0,
            f_vector: Vec::new(),
            checks: vec![Check::fail(HULL_BUILDS, e.to_string())],
        },
    }
}

/// Runs every hull identity on every case of the built-in corpus ([`crate::corpus`]).
pub fn verify_corpus() -> Vec<CaseReport> {
    corpus().iter().map(check_case::<Rational>).collect()
}

// ---------------------------------------------------------------------------------------
// helpers

/// `b − a·v`: positive strictly inside, zero on the hyperplane, negative outside.
fn slack<Q: ExactScalar>(f: &Inequality<Q>, v: &[Q]) -> Q {
    f.b.sub(&dot(&f.a, v))
}

/// The primitive integer direction of a vector, as a comparable key.
fn dir_key<Q: ExactScalar>(v: &[Q]) -> Vec<Q::Int> {
    primitive_integer_vector(v)
}

/// The primitive integer row `(b, a)` of an inequality, as a comparable key.
fn facet_key<Q: ExactScalar>(f: &Inequality<Q>) -> Vec<Q::Int> {
    let mut row = Vec::with_capacity(f.a.len() + 1);
    row.push(f.b.clone());
    row.extend(f.a.iter().cloned());
    primitive_integer_vector(&row)
}

fn fmt_vec<Q: Scalar>(v: &[Q]) -> String {
    let parts: Vec<String> = v.iter().map(|x| x.to_exact_string()).collect();
    format!("({})", parts.join(", "))
}

fn fmt_facet<Q: Scalar>(f: &Inequality<Q>) -> String {
    format!("{}·y ≤ {}", fmt_vec(&f.a), f.b.to_exact_string())
}

/// The rank of `{v − v_0 : v ∈ points} ∪ dirs` (0 for no points and no directions).
fn affine_rank<Q: ExactScalar>(points: &[&Vec<Q>], dirs: &[&Vec<Q>]) -> usize {
    let mut m: Vec<Vec<Q>> = Vec::new();
    if let Some(v0) = points.first() {
        for v in &points[1..] {
            m.push(v.iter().zip(v0.iter()).map(|(x, y)| x.sub(y)).collect());
        }
    }
    m.extend(dirs.iter().map(|r| r.to_vec()));
    rank(&m)
}

/// The rank of the normals of the facets `sel`.
fn normal_rank<Q: ExactScalar>(h: &HullView<Q>, sel: &[usize]) -> usize {
    let m: Vec<Vec<Q>> = sel.iter().map(|&k| h.facets[k].a.clone()).collect();
    rank(&m)
}

/// The facets tight at a point, recomputed exactly.
fn tight_at_point<Q: ExactScalar>(h: &HullView<Q>, v: &[Q]) -> Vec<usize> {
    (0..h.facets.len())
        .filter(|&k| slack(&h.facets[k], v).is_zero())
        .collect()
}

/// The facets parallel to a direction, recomputed exactly.
fn tight_at_dir<Q: ExactScalar>(h: &HullView<Q>, r: &[Q]) -> Vec<usize> {
    (0..h.facets.len())
        .filter(|&k| dot(&h.facets[k].a, r).is_zero())
        .collect()
}

fn sorted_set<T: Ord + Clone>(v: &[T]) -> Result<BTreeSet<T>, ()> {
    let s: BTreeSet<T> = v.iter().cloned().collect();
    if s.len() == v.len() {
        Ok(s)
    } else {
        Err(())
    }
}

fn intersect(a: &[usize], b: &[usize]) -> Vec<usize> {
    a.iter().copied().filter(|x| b.contains(x)).collect()
}

fn has_wrong_length<Q>(h: &HullView<Q>) -> Option<String> {
    let d = h.dim;
    if let Some(i) = h.vertices.iter().position(|v| v.len() != d) {
        return Some(format!(
            "vertex {i} has {} coordinates, expected {d}",
            h.vertices[i].len()
        ));
    }
    if let Some(i) = h.rays.iter().position(|v| v.len() != d) {
        return Some(format!(
            "ray {i} has {} coordinates, expected {d}",
            h.rays[i].len()
        ));
    }
    if let Some(k) = h.facets.iter().position(|f| f.a.len() != d) {
        return Some(format!(
            "facet {k} has {} coefficients, expected {d}",
            h.facets[k].a.len()
        ));
    }
    None
}

// ---------------------------------------------------------------------------------------
// the checks

/// V → H → V: rebuilding from the facets gives back the same vertex set (exact points) and
/// ray set (primitive directions).
pub fn check_v_h_v<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(V_H_V_ROUNDTRIP, v_h_v(h))
}

fn v_h_v<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    let q = Polytope::from_inequalities(&h.facets)
        .map_err(|e| format!("rebuilding from the {} facets failed: {e}", h.facets.len()))?;
    let a = sorted_set(&h.vertices).map_err(|_| "the vertex list has repeats".to_string())?;
    let b =
        sorted_set(q.vertices()).map_err(|_| "the rebuilt vertex list has repeats".to_string())?;
    if a != b {
        let missing = a.difference(&b).next();
        let extra = b.difference(&a).next();
        return Err(match (missing, extra) {
            (Some(v), _) => format!(
                "vertex {} is not a vertex of the facets' polyhedron",
                fmt_vec(v)
            ),
            (None, Some(v)) => {
                format!("the facets' polyhedron has the extra vertex {}", fmt_vec(v))
            }
            (None, None) => "vertex sets differ".to_string(),
        });
    }
    let ka: Vec<_> = h.rays.iter().map(|r| dir_key(r)).collect();
    let kb: Vec<_> = q.rays().iter().map(|r| dir_key(r)).collect();
    let ra = sorted_set(&ka).map_err(|_| "the ray list has parallel repeats".to_string())?;
    let rb = sorted_set(&kb).map_err(|_| "the rebuilt ray list has repeats".to_string())?;
    if ra != rb {
        return Err(format!(
            "ray sets differ: {} rays, the facets' polyhedron has {}",
            ra.len(),
            rb.len()
        ));
    }
    Ok(())
}

/// H → V → H: rebuilding from the vertices and rays gives back the same facet set
/// (primitive integer rows `(b, a)`).
pub fn check_h_v_h<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(H_V_H_ROUNDTRIP, h_v_h(h))
}

fn h_v_h<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    let mut rows: Vec<Generator<Q>> = h.vertices.iter().cloned().map(Generator::Point).collect();
    rows.extend(h.rays.iter().cloned().map(Generator::Ray));
    let q = Polytope::from_generators(&rows).map_err(|e| {
        format!(
            "rebuilding from {} vertices and {} rays failed: {e}",
            h.vertices.len(),
            h.rays.len()
        )
    })?;
    let ka: Vec<_> = h.facets.iter().map(facet_key).collect();
    let kb: Vec<_> = q.facets().iter().map(facet_key).collect();
    let a = sorted_set(&ka).map_err(|_| "the facet list has repeats".to_string())?;
    let b = sorted_set(&kb).map_err(|_| "the rebuilt facet list has repeats".to_string())?;
    if a != b {
        if let Some(k) = ka.iter().position(|x| !b.contains(x)) {
            return Err(format!(
                "facet {k} ({}) is not a facet of the hull of the vertices and rays",
                fmt_facet(&h.facets[k])
            ));
        }
        if let Some(k) = kb.iter().position(|x| !a.contains(x)) {
            return Err(format!(
                "the hull of the vertices and rays has the extra facet {}",
                fmt_facet(&q.facets()[k])
            ));
        }
        return Err("facet sets differ".to_string());
    }
    Ok(())
}

/// Euler–Poincaré for a `d`-dimensional pointed polyhedron with f-vector `f_0 … f_{d−1}`.
///
/// *Bounded:* `Σ_{i<d} (−1)^i f_i = 1 − (−1)^d` — the classical relation
/// `Σ_{i≤d} (−1)^i f_i = 1` with the polytope itself counted as its one `d`-face.
///
/// *Unbounded (pointed):* `Σ_{i<d} (−1)^i f_i + (−1)^d = 0`. Derivation: pointedness gives a
/// `c` with `c·r > 0` for every ray `r`; for `M` larger than `c·v` at every vertex, the cut
/// `P_M = P ∩ {c·y ≤ M}` is a bounded `d`-polytope and `Q = P ∩ {c·y = M}` a bounded
/// `(d−1)`-polytope. The faces of `P_M` are: every face of `P` (bounded ones unchanged,
/// unbounded ones cut), one face `F ∩ {c·y = M}` of dimension `k − 1` for each unbounded
/// face `F` of dimension `k ≥ 1` — these are exactly the proper faces of `Q` — and `Q`
/// itself, a facet. So `χ(P_M) = χ(P) + χ(∂Q) + (−1)^{d−1}` where `χ(·)` is the alternating
/// sum over dimensions `< d`. The bounded relation gives `χ(P_M) = 1 − (−1)^d` and
/// `χ(∂Q) = 1 − (−1)^{d−1}`, hence `χ(P) = −(−1)^d`.
///
/// Example: the positive orthant of R³ has `f = (1, 3, 3)`, `1 − 3 + 3 − 1 = 0`.
pub fn check_euler_poincare<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(EULER_POINCARE, euler(h))
}

fn euler<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    let d = h.dim;
    if h.f_vector.len() < d {
        return Err(format!(
            "the f-vector {:?} has {} entries, expected at least d = {d}",
            h.f_vector,
            h.f_vector.len()
        ));
    }
    let sign = |i: usize| if i.is_multiple_of(2) { 1i128 } else { -1i128 };
    let chi: i128 = (0..d).map(|i| sign(i) * h.f_vector[i] as i128).sum();
    let expected = if h.rays.is_empty() {
        1 - sign(d)
    } else {
        -sign(d)
    };
    if chi == expected {
        Ok(())
    } else {
        Err(format!(
            "f = {:?} ({}): Σ_(i<{d}) (−1)^i f_i = {chi}, expected {expected}",
            &h.f_vector[..d],
            if h.rays.is_empty() {
                "bounded"
            } else {
                "unbounded"
            }
        ))
    }
}

/// The f-vector agrees with the explicit lists: `f_0` vertices, `f_1` bounded plus
/// unbounded edges, `f_{d−1}` facets, and at most one more entry `f_d = 1`.
pub fn check_f_vector_consistent<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(F_VECTOR_CONSISTENT, f_consistent(h))
}

fn f_consistent<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    let d = h.dim;
    let f = &h.f_vector;
    if d < 1 || f.len() < d || f.len() > d + 1 {
        return Err(format!("f-vector {f:?} has the wrong length for d = {d}"));
    }
    if f.len() == d + 1 && f[d] != 1 {
        return Err(format!(
            "f_{d} = {}, expected 1 (the polyhedron itself)",
            f[d]
        ));
    }
    if f[0] != h.vertices.len() {
        return Err(format!(
            "f_0 = {} but there are {} vertices",
            f[0],
            h.vertices.len()
        ));
    }
    let e = h.edges.len() + h.ray_edges.len();
    // d = 1: the only 1-face is the polyhedron itself, absent from f
    let f1 = f.get(1).copied().unwrap_or(1);
    if f1 != e {
        return Err(format!(
            "f_1 = {} but there are {} bounded and {} unbounded edges",
            f1,
            h.edges.len(),
            h.ray_edges.len()
        ));
    }
    if f[d - 1] != h.facets.len() {
        return Err(format!(
            "f_{} = {} but there are {} facets",
            d - 1,
            f[d - 1],
            h.facets.len()
        ));
    }
    Ok(())
}

/// The stored incidences equal the exact ones: vertex `i` is on facet `k` iff
/// `a_k·v_i = b_k`, ray `r` is on facet `k` iff `a_k·r = 0`; both directions of each
/// incidence are listed, ascending.
pub fn check_incidences_exact<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(INCIDENCES_EXACT, incidences(h))
}

fn incidences<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    let nf = h.facets.len();
    if h.facet_vertices.len() != nf || h.facet_rays.len() != nf {
        return Err(format!(
            "{} facets but {} vertex lists and {} ray lists",
            nf,
            h.facet_vertices.len(),
            h.facet_rays.len()
        ));
    }
    if h.vertex_facets.len() != h.vertices.len() || h.ray_facets.len() != h.rays.len() {
        return Err("vertex_facets / ray_facets have the wrong length".to_string());
    }
    for (k, f) in h.facets.iter().enumerate() {
        let fv: Vec<usize> = (0..h.vertices.len())
            .filter(|&i| slack(f, &h.vertices[i]).is_zero())
            .collect();
        if fv != h.facet_vertices[k] {
            return Err(format!(
                "facet {k} ({}) contains vertices {fv:?}, stored {:?}",
                fmt_facet(f),
                h.facet_vertices[k]
            ));
        }
        let fr: Vec<usize> = (0..h.rays.len())
            .filter(|&r| dot(&f.a, &h.rays[r]).is_zero())
            .collect();
        if fr != h.facet_rays[k] {
            return Err(format!(
                "facet {k} ({}) contains rays {fr:?}, stored {:?}",
                fmt_facet(f),
                h.facet_rays[k]
            ));
        }
    }
    for (i, v) in h.vertices.iter().enumerate() {
        let t = tight_at_point(h, v);
        if t != h.vertex_facets[i] {
            return Err(format!(
                "vertex {i} {} is on facets {t:?}, stored {:?}",
                fmt_vec(v),
                h.vertex_facets[i]
            ));
        }
    }
    for (r, ray) in h.rays.iter().enumerate() {
        let t = tight_at_dir(h, ray);
        if t != h.ray_facets[r] {
            return Err(format!(
                "ray {r} {} is on facets {t:?}, stored {:?}",
                fmt_vec(ray),
                h.ray_facets[r]
            ));
        }
    }
    Ok(())
}

/// Every facet row `(b, a)` is integral with gcd 1 and `a ≠ 0`, and no two facets are
/// equal.
pub fn check_facets_primitive<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(FACETS_PRIMITIVE, facets_primitive(h))
}

fn facets_primitive<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    let mut seen = BTreeSet::new();
    for (k, f) in h.facets.iter().enumerate() {
        if f.a.iter().all(|x| x.is_zero()) {
            return Err(format!("facet {k} has normal 0"));
        }
        if !f.b.is_integer() || !f.a.iter().all(|x| x.is_integer()) {
            return Err(format!("facet {k} ({}) is not integral", fmt_facet(f)));
        }
        let mut g = f.b.numer().abs();
        for x in &f.a {
            g = g.gcd(&x.numer());
        }
        if g != Q::Int::one() {
            return Err(format!(
                "facet {k} ({}) is not primitive: gcd {g}",
                fmt_facet(f)
            ));
        }
        if !seen.insert(facet_key(f)) {
            return Err(format!(
                "facet {k} ({}) repeats an earlier facet",
                fmt_facet(f)
            ));
        }
    }
    Ok(())
}

/// Every facet is tight at generators spanning its hyperplane: it contains a vertex `v_0`,
/// and `rank({v − v_0 : v a vertex on it} ∪ {rays on it}) = d − 1` (incidences recomputed
/// from the coordinates).
pub fn check_facets_tight<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(FACETS_TIGHT, facets_tight(h))
}

fn facets_tight<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    let d = h.dim;
    if h.facets.len() < d.min(2) {
        return Err(format!("only {} facets", h.facets.len()));
    }
    for (k, f) in h.facets.iter().enumerate() {
        let pts: Vec<&Vec<Q>> = h
            .vertices
            .iter()
            .filter(|v| slack(f, v).is_zero())
            .collect();
        let dirs: Vec<&Vec<Q>> = h.rays.iter().filter(|r| dot(&f.a, r).is_zero()).collect();
        if pts.is_empty() {
            return Err(format!("facet {k} ({}) contains no vertex", fmt_facet(f)));
        }
        let r = affine_rank(&pts, &dirs);
        if r != d - 1 {
            return Err(format!(
                "facet {k} ({}): its {} vertices and {} rays span dimension {r}, expected {}",
                fmt_facet(f),
                pts.len(),
                dirs.len(),
                d - 1
            ));
        }
    }
    Ok(())
}

/// Every vertex lies on facets whose normals have rank `d` (so on at least `d` facets): it
/// is a 0-dimensional face of the facets' polyhedron.
pub fn check_vertices_simple_or_more<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(VERTICES_SIMPLE_OR_MORE, vertices_simple(h))
}

fn vertices_simple<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    if h.vertices.is_empty() {
        return Err("no vertices: a pointed polyhedron has at least one".to_string());
    }
    for (i, v) in h.vertices.iter().enumerate() {
        let t = tight_at_point(h, v);
        let r = normal_rank(h, &t);
        if r != h.dim {
            return Err(format!(
                "vertex {i} {} lies on {} facets with normals of rank {r}, expected {}",
                fmt_vec(v),
                t.len(),
                h.dim
            ));
        }
    }
    Ok(())
}

/// Every ray is a non-zero primitive integer direction, and the facets parallel to it have
/// normals of rank `d − 1`: it spans a 1-dimensional face of the recession cone.
pub fn check_rays_extreme<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(RAYS_EXTREME, rays_extreme(h))
}

fn rays_extreme<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    for (j, r) in h.rays.iter().enumerate() {
        if r.iter().all(|x| x.is_zero()) {
            return Err(format!("ray {j} is zero"));
        }
        let key = dir_key(r);
        let prim: Vec<Q> = key.iter().map(Q::from_int).collect();
        if &prim != r {
            return Err(format!(
                "ray {j} {} is not a primitive integer vector",
                fmt_vec(r)
            ));
        }
        let t = tight_at_dir(h, r);
        let rk = normal_rank(h, &t);
        if rk + 1 != h.dim {
            return Err(format!(
                "ray {j} {} lies on {} facets with normals of rank {rk}, expected {}",
                fmt_vec(r),
                t.len(),
                h.dim - 1
            ));
        }
    }
    Ok(())
}

/// The edges are exactly the algebraic ones: `{i, j}` (`i < j`) is a bounded edge iff the
/// facets containing both `v_i` and `v_j` have normals of rank `d − 1` (the smallest face
/// containing both then has dimension 1); `(i, r)` is an unbounded edge iff the facets
/// containing `v_i` and parallel to ray `r` have normals of rank `d − 1`.
pub fn check_edges_algebraic<Q: ExactScalar>(h: &HullView<Q>) -> Check {
    Check::from_result(EDGES_ALGEBRAIC, edges_algebraic(h))
}

fn edges_algebraic<Q: ExactScalar>(h: &HullView<Q>) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    let d = h.dim;
    let vt: Vec<Vec<usize>> = h.vertices.iter().map(|v| tight_at_point(h, v)).collect();
    let rt: Vec<Vec<usize>> = h.rays.iter().map(|r| tight_at_dir(h, r)).collect();
    let mut edges = Vec::new();
    for i in 0..vt.len() {
        for j in i + 1..vt.len() {
            let common = intersect(&vt[i], &vt[j]);
            if common.len() + 1 >= d && normal_rank(h, &common) + 1 == d {
                edges.push((i, j));
            }
        }
    }
    let mut stored = h.edges.clone();
    stored.sort();
    if stored != edges {
        let missing = edges.iter().find(|e| !stored.contains(e));
        let extra = stored.iter().find(|e| !edges.contains(e));
        return Err(match (missing, extra) {
            (Some(e), _) => format!(
                "vertices {} and {} span an edge that is not listed",
                e.0, e.1
            ),
            (None, Some(e)) => format!("the listed edge ({}, {}) is not an edge", e.0, e.1),
            (None, None) => "the edge list has repeats".to_string(),
        });
    }
    let mut ray_edges = Vec::new();
    for (i, t) in vt.iter().enumerate() {
        for (r, s) in rt.iter().enumerate() {
            let common = intersect(t, s);
            if common.len() + 1 >= d && normal_rank(h, &common) + 1 == d {
                ray_edges.push((i, r));
            }
        }
    }
    let mut stored = h.ray_edges.clone();
    stored.sort();
    if stored != ray_edges {
        let missing = ray_edges.iter().find(|e| !stored.contains(e));
        let extra = stored.iter().find(|e| !ray_edges.contains(e));
        return Err(match (missing, extra) {
            (Some(e), _) => format!(
                "vertex {} and ray {} span an unbounded edge that is not listed",
                e.0, e.1
            ),
            (None, Some(e)) => format!(
                "the listed unbounded edge ({}, {}) is not an edge",
                e.0, e.1
            ),
            (None, None) => "the unbounded edge list has repeats".to_string(),
        });
    }
    Ok(())
}

/// V input: every input point `v` has `a·v ≤ b` and every input ray `r` has `a·r ≤ 0`,
/// for every facet.
pub fn check_input_satisfies_facets<Q: ExactScalar>(
    rows: &[Generator<Q>],
    h: &HullView<Q>,
) -> Check {
    Check::from_result(INPUT_SATISFIES_FACETS, input_satisfies(rows, h))
}

fn input_satisfies<Q: ExactScalar>(rows: &[Generator<Q>], h: &HullView<Q>) -> Result<(), String> {
    for (i, g) in rows.iter().enumerate() {
        if g.coords().len() != h.dim {
            return Err(format!(
                "input row {i} has {} coordinates",
                g.coords().len()
            ));
        }
        for (k, f) in h.facets.iter().enumerate() {
            if f.a.len() != h.dim {
                return Err(format!("facet {k} has {} coefficients", f.a.len()));
            }
            let bad = match g {
                Generator::Point(v) => slack(f, v).sign() == Ordering::Less,
                Generator::Ray(r) => dot(&f.a, r).sign() == Ordering::Greater,
            };
            if bad {
                return Err(format!(
                    "input {} {i} {} violates facet {k} ({})",
                    if g.is_ray() { "ray" } else { "point" },
                    fmt_vec(g.coords()),
                    fmt_facet(f)
                ));
            }
        }
    }
    Ok(())
}

/// H input: every vertex `v` has `a·v ≤ b` and every ray `r` has `a·r ≤ 0`, for every input
/// inequality.
pub fn check_generators_satisfy_input<Q: ExactScalar>(
    rows: &[Inequality<Q>],
    h: &HullView<Q>,
) -> Check {
    Check::from_result(GENERATORS_SATISFY_INPUT, generators_satisfy(rows, h))
}

fn generators_satisfy<Q: ExactScalar>(
    rows: &[Inequality<Q>],
    h: &HullView<Q>,
) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    for (k, f) in rows.iter().enumerate() {
        if f.a.len() != h.dim {
            return Err(format!("input row {k} has {} coefficients", f.a.len()));
        }
        if let Some(i) = h
            .vertices
            .iter()
            .position(|v| slack(f, v).sign() == Ordering::Less)
        {
            return Err(format!(
                "vertex {i} {} violates input row {k} ({})",
                fmt_vec(&h.vertices[i]),
                fmt_facet(f)
            ));
        }
        if let Some(j) = h
            .rays
            .iter()
            .position(|r| dot(&f.a, r).sign() == Ordering::Greater)
        {
            return Err(format!(
                "ray {j} {} violates input row {k} ({})",
                fmt_vec(&h.rays[j]),
                fmt_facet(f)
            ));
        }
    }
    Ok(())
}

/// The role of every input row is right.
///
/// V input: a point row is `Vertex(i)` with `vertices[i]` equal to it, or
/// `RedundantGenerator` with the facets tight at it of normal rank `< d` (independently not
/// a vertex); a ray row is `Ray(j)` with `rays[j]` positively parallel to it, or redundant
/// with the facets parallel to it of normal rank `< d − 1`. Every vertex and every ray is
/// named by exactly one row — except that a list of rays only has the single vertex 0.
///
/// H input: a row is `Facet(k)` with facet `k` a positive multiple of it, or
/// `RedundantInequality`: a positive multiple of an earlier row, or tight at vertices and
/// rays spanning less than dimension `d − 1`. Every facet is named by exactly one row.
pub fn check_input_roles<Q: ExactScalar>(input: &CaseInput<Q>, h: &HullView<Q>) -> Check {
    let r = match input {
        CaseInput::Generators(rows) => roles_v(rows, h),
        CaseInput::Inequalities(rows) => roles_h(rows, h),
    };
    Check::from_result(INPUT_ROLES_CONSISTENT, r)
}

fn roles_v<Q: ExactScalar>(rows: &[Generator<Q>], h: &HullView<Q>) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    if h.input_roles.len() != rows.len() {
        return Err(format!(
            "{} input rows but {} roles",
            rows.len(),
            h.input_roles.len()
        ));
    }
    let d = h.dim;
    let mut vertex_row = vec![None; h.vertices.len()];
    let mut ray_row = vec![None; h.rays.len()];
    for (i, (g, role)) in rows.iter().zip(&h.input_roles).enumerate() {
        match (g, role) {
            (Generator::Point(v), RowRole::Vertex(j)) => {
                let Some(w) = h.vertices.get(*j) else {
                    return Err(format!("row {i} is vertex {j}, which does not exist"));
                };
                if w != v {
                    return Err(format!(
                        "row {i} {} is said to be vertex {j} {}",
                        fmt_vec(v),
                        fmt_vec(w)
                    ));
                }
                if let Some(first) = vertex_row[*j].replace(i) {
                    return Err(format!("rows {first} and {i} are both vertex {j}"));
                }
            }
            (Generator::Ray(r), RowRole::Ray(j)) => {
                let Some(w) = h.rays.get(*j) else {
                    return Err(format!("row {i} is ray {j}, which does not exist"));
                };
                if dir_key(w) != dir_key(r) {
                    return Err(format!(
                        "row {i} {} is said to be ray {j} {}",
                        fmt_vec(r),
                        fmt_vec(w)
                    ));
                }
                if let Some(first) = ray_row[*j].replace(i) {
                    return Err(format!("rows {first} and {i} are both ray {j}"));
                }
            }
            (Generator::Point(v), RowRole::RedundantGenerator) => {
                if let Some(j) = h.vertices.iter().position(|w| w == v) {
                    return Err(format!("redundant row {i} {} is vertex {j}", fmt_vec(v)));
                }
                let t = tight_at_point(h, v);
                let rk = normal_rank(h, &t);
                if rk >= d {
                    return Err(format!(
                        "redundant row {i} {} lies on facets of normal rank {rk}: it is a vertex",
                        fmt_vec(v)
                    ));
                }
            }
            (Generator::Ray(r), RowRole::RedundantGenerator) => {
                let k = dir_key(r);
                if let Some(j) = h.rays.iter().position(|w| dir_key(w) == k) {
                    return Err(format!("redundant ray row {i} {} is ray {j}", fmt_vec(r)));
                }
                let t = tight_at_dir(h, r);
                let rk = normal_rank(h, &t);
                if rk + 1 >= d {
                    return Err(format!(
                        "redundant ray row {i} {} lies on facets of normal rank {rk}: it is extreme",
                        fmt_vec(r)
                    ));
                }
            }
            (g, role) => {
                return Err(format!(
                    "{} row {i} has the role {role:?}",
                    if g.is_ray() { "ray" } else { "point" }
                ))
            }
        }
    }
    let rays_only = rows.iter().all(Generator::is_ray);
    if rays_only {
        let origin = vec![Q::zero(); d];
        if h.vertices != [origin] {
            return Err(format!(
                "a list of rays only must have the single vertex 0, found {} vertices",
                h.vertices.len()
            ));
        }
    } else if let Some(j) = vertex_row.iter().position(Option::is_none) {
        return Err(format!(
            "vertex {j} {} is not an input row",
            fmt_vec(&h.vertices[j])
        ));
    }
    if let Some(j) = ray_row.iter().position(Option::is_none) {
        return Err(format!(
            "ray {j} {} is not an input row",
            fmt_vec(&h.rays[j])
        ));
    }
    Ok(())
}

fn roles_h<Q: ExactScalar>(rows: &[Inequality<Q>], h: &HullView<Q>) -> Result<(), String> {
    if let Some(e) = has_wrong_length(h) {
        return Err(e);
    }
    if h.input_roles.len() != rows.len() {
        return Err(format!(
            "{} input rows but {} roles",
            rows.len(),
            h.input_roles.len()
        ));
    }
    let d = h.dim;
    let keys: Vec<Vec<Q::Int>> = rows.iter().map(facet_key).collect();
    let mut facet_row = vec![None; h.facets.len()];
    for (i, (f, role)) in rows.iter().zip(&h.input_roles).enumerate() {
        if f.a.len() != d {
            return Err(format!("input row {i} has {} coefficients", f.a.len()));
        }
        match role {
            RowRole::Facet(k) => {
                let Some(g) = h.facets.get(*k) else {
                    return Err(format!("row {i} is facet {k}, which does not exist"));
                };
                if facet_key(g) != keys[i] {
                    return Err(format!(
                        "row {i} ({}) is said to be facet {k} ({})",
                        fmt_facet(f),
                        fmt_facet(g)
                    ));
                }
                if let Some(first) = facet_row[*k].replace(i) {
                    return Err(format!("rows {first} and {i} are both facet {k}"));
                }
            }
            RowRole::RedundantInequality => {
                if let Some(k) = h.facets.iter().position(|g| facet_key(g) == keys[i]) {
                    // a repeat of a facet: allowed only after the row that names it
                    match keys[..i].iter().position(|x| *x == keys[i]) {
                        Some(_) => {}
                        None => {
                            return Err(format!(
                                "row {i} ({}) is facet {k} but marked redundant, and no earlier row repeats it",
                                fmt_facet(f)
                            ))
                        }
                    }
                } else if f.a.iter().all(|x| x.is_zero()) {
                    // 0·y ≤ b with b ≥ 0 holds everywhere: trivially redundant (b < 0 is
                    // rejected as contradictory before a polytope exists)
                    if f.b.sign() == Ordering::Less {
                        return Err(format!("row {i} (0·y ≤ {}) is infeasible", f.b));
                    }
                } else {
                    let pts: Vec<&Vec<Q>> = h
                        .vertices
                        .iter()
                        .filter(|v| slack(f, v).is_zero())
                        .collect();
                    let dirs: Vec<&Vec<Q>> =
                        h.rays.iter().filter(|r| dot(&f.a, r).is_zero()).collect();
                    if !pts.is_empty() && affine_rank(&pts, &dirs) + 1 >= d {
                        return Err(format!(
                            "redundant row {i} ({}) is tight at generators spanning a facet",
                            fmt_facet(f)
                        ));
                    }
                }
            }
            other => return Err(format!("inequality row {i} has the role {other:?}")),
        }
    }
    if let Some(k) = facet_row.iter().position(Option::is_none) {
        return Err(format!(
            "facet {k} ({}) is not an input row",
            fmt_facet(&h.facets[k])
        ));
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Wachspress coordinate identities

/// `coordinates_evaluate`: the exact coordinates are computed at every sample point.
pub const COORDINATES_EVALUATE: &str = "coordinates_evaluate";
/// `partition_of_unity`: `Σ b_i = 1` and `b_i = w_i / Σ w` at every sample point.
pub const PARTITION_OF_UNITY: &str = "partition_of_unity";
/// `linear_precision`: `Σ b_i v_i + Σ (μ_j / Σ w) r_j = x` at every sample point.
pub const LINEAR_PRECISION: &str = "linear_precision";
/// `ray_coordinates` (unbounded polyhedra only): the normalized ray coefficients `c_j` of
/// [`crate::wachspress::Coordinates::ray_coordinates`] are `μ_j / Σ w` and reconstruct the
/// point, `Σ b_i v_i + Σ c_j r_j = x` (MATH.md, "With rays"), at every sample.
pub const RAY_COORDINATES: &str = "ray_coordinates";
/// `non_negative_inside`: `b_i, w_i, μ_j ≥ 0` in `P`, and `> 0` at interior points.
pub const NON_NEGATIVE_INSIDE: &str = "non_negative_inside";
/// `delta_at_vertices`: `b_i(v_j) = δ_ij`.
pub const DELTA_AT_VERTICES: &str = "delta_at_vertices";
/// `boundary_agreement`: on a face, the coordinates of the face in its own affine hull,
/// and the limit of the interior formula.
pub const BOUNDARY_AGREEMENT: &str = "boundary_agreement";
/// `gradient_identities`: `Σ ∇b_i = 0` and (bounded) `Σ v_i ⊗ ∇b_i = I`.
pub const GRADIENT_IDENTITIES: &str = "gradient_identities";
/// `affine_invariance`: the coordinates are unchanged by an affine map of `P` and `x`.
pub const AFFINE_INVARIANCE: &str = "affine_invariance";
/// `simplex_barycentric`: on a simplex, the barycentric coordinates.
pub const SIMPLEX_BARYCENTRIC: &str = "simplex_barycentric";
/// `box_multilinear`: on an axis-parallel box, the tensor-product multilinear interpolant.
pub const BOX_MULTILINEAR: &str = "box_multilinear";

/// The largest dimension in which [`check_case`] runs the coordinate identities (above it
/// the corpus cases are there for the hull engine only, and would make `verify` slow).
pub const COORDINATE_CHECKS_MAX_DIM: usize = 5;

/// Which deterministic point of a polyhedron a [`Sample`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SampleKind {
    /// The vertex centroid (bounded) or the vertex centroid plus the sum of the rays
    /// (unbounded): an interior point.
    Centroid,
    /// `Σ λ_i v_i / Σ λ_i + Σ_j r_j / (j + 2)` with distinct `λ_i = (i + 1)(i + 3)`: a
    /// generic interior point.
    Generic,
    /// A point in the relative interior of facet `k`: a combination of the generators on
    /// it with distinct positive weights.
    Facet(usize),
    /// A point in the relative interior of an edge at vertex `from`: `(2 v_from + 5 v_j)/7`
    /// for a bounded edge to `v_j`, `v_from + (2/7) r` for an unbounded one along ray `r`.
    Edge {
        /// The vertex at which the edge starts.
        from: usize,
        /// The far end.
        to: EdgeEnd,
    },
    /// Vertex `j`.
    Vertex(usize),
}

impl SampleKind {
    /// A short label for messages, e.g. `facet 3` or `edge 0–2`.
    pub fn label(&self) -> String {
        match self {
            SampleKind::Centroid => "the centroid".into(),
            SampleKind::Generic => "the generic interior point".into(),
            SampleKind::Facet(k) => format!("the point on facet {k}"),
            SampleKind::Edge {
                from,
                to: EdgeEnd::Vertex(j),
            } => format!("the point on edge {from}–{j}"),
            SampleKind::Edge {
                from,
                to: EdgeEnd::Ray(r),
            } => format!("the point on the unbounded edge of vertex {from} along ray {r}"),
            SampleKind::Vertex(j) => format!("vertex {j}"),
        }
    }
    /// `true` for the interior points ([`SampleKind::Centroid`], [`SampleKind::Generic`]).
    pub fn is_interior(&self) -> bool {
        matches!(self, SampleKind::Centroid | SampleKind::Generic)
    }
}

/// One evaluation of the exact coordinates at a deterministic point; the coordinate checks
/// work on these so that tests can corrupt them and watch the checks fail.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample<Q> {
    /// Which point it is.
    pub kind: SampleKind,
    /// The point.
    pub x: Vec<Q>,
    /// The coordinates there (with gradients at interior points).
    pub coords: Coordinates<Q>,
}

fn sum_all<Q: Scalar>(v: &[Q]) -> Q {
    v.iter().fold(Q::zero(), |s, x| s.add(x))
}

fn scaled_sum<Q: Scalar>(d: usize, terms: impl IntoIterator<Item = (Q, Vec<Q>)>) -> Vec<Q> {
    let mut out = vec![Q::zero(); d];
    for (c, v) in terms {
        for (o, x) in out.iter_mut().zip(&v) {
            o.add_mul_assign(&c, x);
        }
    }
    out
}

/// The vertices and rays on facet `k`, recomputed exactly from `a·v = b` and `a·r = 0`.
fn on_facet<Q: ExactScalar>(p: &Polytope<Q>, k: usize) -> (Vec<usize>, Vec<usize>) {
    let f = &p.facets()[k];
    let vs = (0..p.vertices().len())
        .filter(|&i| slack(f, &p.vertices()[i]).is_zero())
        .collect();
    let rs = (0..p.rays().len())
        .filter(|&j| dot(&f.a, &p.rays()[j]).is_zero())
        .collect();
    (vs, rs)
}

/// `Σ λ_i v_i / Σ λ_i + Σ_j ρ_j r_j` over the given vertices and rays.
fn combination<Q: ExactScalar>(
    p: &Polytope<Q>,
    vs: &[usize],
    lambda: impl Fn(usize) -> i64,
    rs: &[usize],
    rho: impl Fn(usize) -> Q,
) -> Vec<Q> {
    let total: i64 = (0..vs.len()).map(&lambda).sum();
    let t = Q::from_i64(total);
    let mut x = scaled_sum(
        p.dim(),
        vs.iter()
            .enumerate()
            .map(|(pos, &i)| (Q::from_i64(lambda(pos)).div(&t), p.vertices()[i].clone())),
    );
    let r = scaled_sum(
        p.dim(),
        rs.iter()
            .enumerate()
            .map(|(pos, &j)| (rho(pos), p.rays()[j].clone())),
    );
    for (a, b) in x.iter_mut().zip(&r) {
        a.add_assign(b);
    }
    x
}

/// The deterministic sample points of a polyhedron, in a fixed order: the centroid, the
/// generic interior point, points on the first and last facets, on the first edge, and
/// every vertex (see [`SampleKind`]).
pub fn sample_points<Q: ExactScalar>(p: &Polytope<Q>) -> Vec<(SampleKind, Vec<Q>)> {
    let nv = p.vertices().len();
    let nr = p.rays().len();
    let all_v: Vec<usize> = (0..nv).collect();
    let all_r: Vec<usize> = (0..nr).collect();
    let mut out = vec![
        (
            SampleKind::Centroid,
            combination(p, &all_v, |_| 1, &all_r, |_| Q::one()),
        ),
        (
            SampleKind::Generic,
            combination(
                p,
                &all_v,
                |i| ((i + 1) * (i + 3)) as i64,
                &all_r,
                |j| Q::from_ratio(1, j as i64 + 2),
            ),
        ),
    ];
    let nf = p.facets().len();
    // d = 1: the facets are vertices and the only edge is P itself (no boundary samples)
    let boundary = p.dim() > 1;
    let mut facets = if boundary { vec![0] } else { vec![] };
    if nf > 1 && boundary {
        facets.push(nf - 1);
    }
    for k in facets {
        let (vs, rs) = on_facet(p, k);
        let x = combination(
            p,
            &vs,
            |i| i as i64 + 1,
            &rs,
            |j| Q::from_ratio(1, j as i64 + 3),
        );
        out.push((SampleKind::Facet(k), x));
    }
    if let Some(&(i, j)) = p.edges().first().filter(|_| boundary) {
        let x = combination(p, &[i, j], |pos| [2, 5][pos], &[], |_| Q::zero());
        out.push((
            SampleKind::Edge {
                from: i,
                to: EdgeEnd::Vertex(j),
            },
            x,
        ));
    } else if let Some(&(i, r)) = p.ray_edges().first().filter(|_| boundary) {
        let x = combination(p, &[i], |_| 1, &[r], |_| Q::from_ratio(2, 7));
        out.push((
            SampleKind::Edge {
                from: i,
                to: EdgeEnd::Ray(r),
            },
            x,
        ));
    }
    for j in 0..nv {
        out.push((SampleKind::Vertex(j), p.vertices()[j].clone()));
    }
    out
}

/// Evaluates the exact coordinates at every point of [`sample_points`] (gradients at the
/// interior points).
///
/// # Errors
/// The first point where the evaluation fails, in words.
pub fn samples<Q: ExactScalar>(w: &Wachspress<Q>) -> Result<Vec<Sample<Q>>, String> {
    sample_points(w.polytope())
        .into_iter()
        .map(|(kind, x)| {
            let opts = Options {
                gradient: kind.is_interior(),
                extend: false,
            };
            let coords = w
                .coordinates(&x, &opts)
                .map_err(|e| format!("at {} {}: {e}", kind.label(), fmt_vec(&x)))?;
            Ok(Sample { kind, x, coords })
        })
        .collect()
}

/// Every coordinate identity on one polyhedron, in a fixed order: [`COORDINATES_EVALUATE`],
/// [`PARTITION_OF_UNITY`], [`LINEAR_PRECISION`], [`NON_NEGATIVE_INSIDE`],
/// [`DELTA_AT_VERTICES`], [`BOUNDARY_AGREEMENT`], [`GRADIENT_IDENTITIES`],
/// [`AFFINE_INVARIANCE`], the dual identities of [`dual_checks`] ([`STOKES`],
/// [`WEIGHTED_NORMALS`], [`ROUTES_AGREE`], [`CANONICAL_FUNCTION`]), then
/// [`SIMPLEX_BARYCENTRIC`] on simplices,
/// [`BOX_MULTILINEAR`] on axis-parallel boxes and [`RAY_COORDINATES`] on unbounded
/// polyhedra.
pub fn coordinate_checks<Q: ExactScalar>(p: &Polytope<Q>) -> Vec<Check> {
    let w = p.wachspress();
    let s = match samples(&w) {
        Ok(s) => s,
        Err(e) => return vec![Check::fail(COORDINATES_EVALUATE, e)],
    };
    let mut out = vec![
        Check::pass(COORDINATES_EVALUATE),
        check_partition_of_unity(&s),
        check_linear_precision(p, &s),
        check_non_negative_inside(p, &s),
        check_delta_at_vertices(p, &s),
        check_boundary_agreement(&w, &s),
        check_gradient_identities(p, &s),
        check_affine_invariance(p, &s),
    ];
    out.extend(dual_checks(p, &s));
    if is_simplex(p) {
        out.push(check_simplex_barycentric(p, &s));
    }
    if box_bounds(p).is_some() {
        out.push(check_box_multilinear(p, &s));
    }
    if !p.is_bounded() {
        out.push(check_ray_coordinates(p, &s));
    }
    out
}

/// `Σ b_i v_i + Σ c_j r_j` over the vertices and rays of `p`.
fn reconstruction<Q: ExactScalar>(p: &Polytope<Q>, b: &[Q], c: impl Iterator<Item = Q>) -> Vec<Q> {
    let mut terms: Vec<(Q, Vec<Q>)> = b
        .iter()
        .cloned()
        .zip(p.vertices().iter().cloned())
        .collect();
    terms.extend(c.zip(p.rays().iter().cloned()));
    scaled_sum(p.dim(), terms)
}

/// [`RAY_COORDINATES`] at every sample.
pub fn check_ray_coordinates<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Check {
    Check::from_result(RAY_COORDINATES, ray_coordinates(p, samples))
}

fn ray_coordinates<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Result<(), String> {
    for s in samples {
        let c = &s.coords;
        let at = || format!("at {} {}", s.kind.label(), fmt_vec(&s.x));
        if c.ray_coordinates.len() != p.rays().len() {
            return Err(format!(
                "{}: {} ray coordinates for {} rays",
                at(),
                c.ray_coordinates.len(),
                p.rays().len()
            ));
        }
        let wsum = sum_all(&c.weights);
        if wsum.is_zero() {
            return Err(format!("{}: the weights sum to 0", at()));
        }
        for (j, (cj, mu)) in c.ray_coordinates.iter().zip(&c.ray_weights).enumerate() {
            if cj.mul(&wsum) != *mu {
                return Err(format!(
                    "{}: c_{j} = {cj} is not μ_{j} / Σ w = {mu} / {wsum}",
                    at()
                ));
            }
        }
        let y = reconstruction(p, &c.coordinates, c.ray_coordinates.iter().cloned());
        if y != s.x {
            return Err(format!("{}: Σ b_i v_i + Σ c_j r_j = {}", at(), fmt_vec(&y)));
        }
    }
    Ok(())
}

/// `Σ b_i = 1`, and `b_i · Σ w = w_i` with `Σ w ≠ 0` (the coordinates are the normalized
/// weights), at every sample.
pub fn check_partition_of_unity<Q: ExactScalar>(samples: &[Sample<Q>]) -> Check {
    Check::from_result(PARTITION_OF_UNITY, partition_of_unity(samples))
}

fn partition_of_unity<Q: ExactScalar>(samples: &[Sample<Q>]) -> Result<(), String> {
    for s in samples {
        let c = &s.coords;
        let total = sum_all(&c.coordinates);
        if total != Q::one() {
            return Err(format!(
                "at {}: the coordinates sum to {total}",
                s.kind.label()
            ));
        }
        let wsum = sum_all(&c.weights);
        if wsum.is_zero() {
            return Err(format!("at {}: the weights sum to 0", s.kind.label()));
        }
        if c.weights.len() != c.coordinates.len() {
            return Err(format!(
                "at {}: {} weights but {} coordinates",
                s.kind.label(),
                c.weights.len(),
                c.coordinates.len()
            ));
        }
        for (i, (b, w)) in c.coordinates.iter().zip(&c.weights).enumerate() {
            if b.mul(&wsum) != *w {
                return Err(format!(
                    "at {}: b_{i} = {b} is not w_{i} / Σ w = {w} / {wsum}",
                    s.kind.label()
                ));
            }
        }
    }
    Ok(())
}

/// `Σ b_i v_i + Σ_j (μ_j / Σ w) r_j = x` at every sample (eq. (1) normalized).
pub fn check_linear_precision<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Check {
    Check::from_result(LINEAR_PRECISION, linear_precision(p, samples))
}

fn linear_precision<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Result<(), String> {
    for s in samples {
        let c = &s.coords;
        if c.coordinates.len() != p.vertices().len() || c.ray_weights.len() != p.rays().len() {
            return Err(format!(
                "at {}: {} coordinates and {} ray weights for {} vertices and {} rays",
                s.kind.label(),
                c.coordinates.len(),
                c.ray_weights.len(),
                p.vertices().len(),
                p.rays().len()
            ));
        }
        let wsum = sum_all(&c.weights);
        let y = reconstruction(
            p,
            &c.coordinates,
            c.ray_weights.iter().map(|m| m.div(&wsum)),
        );
        if y != s.x {
            return Err(format!(
                "at {} {}: Σ b_i v_i + Σ (μ_j/Σw) r_j = {}",
                s.kind.label(),
                fmt_vec(&s.x),
                fmt_vec(&y)
            ));
        }
    }
    Ok(())
}

/// At every sample (all lie in `P`): `b_i ≥ 0`, `w_i ≥ 0`, `μ_j ≥ 0`. At the interior
/// samples additionally: the location is `interior` and every `b_i`, `w_i` and `μ_j` is
/// strictly positive (every dual pyramid and every dual ray facet has positive volume).
pub fn check_non_negative_inside<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Check {
    Check::from_result(NON_NEGATIVE_INSIDE, non_negative(p, samples))
}

fn non_negative<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Result<(), String> {
    for s in samples {
        let c = &s.coords;
        let strict = s.kind.is_interior();
        if strict && c.location != Location::Interior {
            return Err(format!(
                "{} {} is reported {}",
                s.kind.label(),
                fmt_vec(&s.x),
                c.location.name()
            ));
        }
        if strict && c.coordinates.len() != p.vertices().len() {
            return Err(format!(
                "at {}: {} coordinates for {} vertices",
                s.kind.label(),
                c.coordinates.len(),
                p.vertices().len()
            ));
        }
        let bad = |v: &Q| {
            if strict {
                v.sign() != Ordering::Greater
            } else {
                v.sign() == Ordering::Less
            }
        };
        let rel = if strict { "> 0" } else { "≥ 0" };
        for (name, vals) in [
            ("b", &c.coordinates),
            ("w", &c.weights),
            ("μ", &c.ray_weights),
        ] {
            if let Some(i) = vals.iter().position(bad) {
                return Err(format!(
                    "at {}: {name}_{i} = {} is not {rel}",
                    s.kind.label(),
                    vals[i]
                ));
            }
        }
    }
    Ok(())
}

/// At every vertex `v_j`: the location is `vertex`, the smallest face is `{j}`, and
/// `b_i(v_j) = δ_ij`.
pub fn check_delta_at_vertices<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Check {
    Check::from_result(DELTA_AT_VERTICES, delta(p, samples))
}

fn delta<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Result<(), String> {
    let mut seen = vec![false; p.vertices().len()];
    for s in samples {
        let SampleKind::Vertex(j) = s.kind else {
            continue;
        };
        seen[j] = true;
        let c = &s.coords;
        if c.location != Location::Vertex || c.face != [j] {
            return Err(format!(
                "vertex {j} is reported {} with face {:?}",
                c.location.name(),
                c.face
            ));
        }
        if c.coordinates.len() != p.vertices().len() {
            return Err(format!(
                "at vertex {j}: {} coordinates",
                c.coordinates.len()
            ));
        }
        for (i, b) in c.coordinates.iter().enumerate() {
            let expect = if i == j { Q::one() } else { Q::zero() };
            if *b != expect {
                return Err(format!("b_{i}(v_{j}) = {b}, expected {expect}"));
            }
        }
        if let Some(r) = c.ray_weights.iter().position(|m| !m.is_zero()) {
            return Err(format!("at vertex {j}: μ_{r} = {} ≠ 0", c.ray_weights[r]));
        }
    }
    if let Some(j) = seen.iter().position(|s| !s) {
        return Err(format!("vertex {j} was not sampled"));
    }
    Ok(())
}

/// The vertices of a face, the rays on it, and an injective affine coordinate map of its
/// affine hull: `y ↦ (u_k · (y − v_0))_k` over a basis `u_k` of the face's direction space.
struct FaceChart<Q> {
    vertices: Vec<usize>,
    rays: Vec<usize>,
    origin: Vec<Q>,
    basis: Vec<Vec<Q>>,
}

impl<Q: ExactScalar> FaceChart<Q> {
    /// The chart of a face given by its generators: the basis is a row-reduced basis of the
    /// span of `v − v_0` and the rays (computed here, independently of the library's own
    /// face recursion, which drops coordinates).
    fn new(p: &Polytope<Q>, vertices: Vec<usize>, rays: Vec<usize>) -> Self {
        let origin = p.vertices()[vertices[0]].clone();
        let mut dirs: Vec<Vec<Q>> = vertices[1..]
            .iter()
            .map(|&i| {
                p.vertices()[i]
                    .iter()
                    .zip(&origin)
                    .map(|(a, b)| a.sub(b))
                    .collect()
            })
            .collect();
        dirs.extend(rays.iter().map(|&r| p.rays()[r].clone()));
        // a basis of the span: the orthogonal complement of the orthogonal complement
        let complement = null_space(&dirs, p.dim());
        let basis = null_space(&complement, p.dim());
        FaceChart {
            vertices,
            rays,
            origin,
            basis,
        }
    }
    fn point(&self, y: &[Q]) -> Vec<Q> {
        let d: Vec<Q> = y.iter().zip(&self.origin).map(|(a, b)| a.sub(b)).collect();
        self.basis.iter().map(|u| dot(u, &d)).collect()
    }
    fn direction(&self, r: &[Q]) -> Vec<Q> {
        self.basis.iter().map(|u| dot(u, r)).collect()
    }
}

/// `max_i |a_i − b_i|` (0 for empty vectors).
fn max_abs_diff<Q: ExactScalar>(a: &[Q], b: &[Q]) -> Q {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.sub(y).abs())
        .max()
        .unwrap_or_else(Q::zero)
}

/// The parameters `t = 10^{-k}`, `k = LIMIT_FIRST..=LIMIT_LAST`, of the approach to a
/// boundary point. The coordinates are smooth up to the boundary, so the difference
/// behaves like `|∂b| t` once `t` is small against the polytope's shape; larger `t` need
/// not give a monotone sequence (random 4-polytopes with non-monotone steps at `t = 1/10`
/// and `1/100` exist), hence the first step `10^{-3}`.
const LIMIT_FIRST: u32 = 3;
/// See [`LIMIT_FIRST`].
const LIMIT_LAST: u32 = 8;
/// The last step of the approach must shrink the difference by at least this factor (≈ 10
/// in the asymptotic regime).
const LIMIT_FINAL_RATIO: i64 = 5;

/// On every facet and edge sample `x_b`:
/// - the location is `boundary` and the smallest face is the set of vertices on that
///   facet / edge (recomputed exactly);
/// - `b_i = 0` and `μ_j = 0` for the generators off the face;
/// - on the face, `b` equals the coordinates of the face **as its own polytope**: its
///   generators are mapped into `R^{dim G}` by an injective affine chart built here (a
///   basis of the direction space), the hull is rebuilt, and its coordinates are
///   evaluated at the image of `x_b`; a bounded edge gives the linear interpolation, an
///   unbounded edge `b = 1` at its vertex;
/// - the interior formula tends to `b(x_b)`: with `c` the centroid sample and
///   `x_t = (1 − t) x_b + t c`, `e(t) = max |β(x_t) − β(x_b)|` over the entries of
///   `β = (b_i, μ_j / Σ w)` strictly decreases over `t = 1/10^3, …, 1/10^8` (or stays 0),
///   and the last step shrinks it at least fivefold: `5 e(10^{-8}) ≤ e(10^{-7})`.
pub fn check_boundary_agreement<Q: ExactScalar>(w: &Wachspress<Q>, samples: &[Sample<Q>]) -> Check {
    check_boundary_agreement_with(w.polytope(), samples, &|x| {
        w.coordinates(x, &Options::default())
    })
}

/// An evaluator of exact coordinates at a point (normally
/// `|x| w.coordinates(x, &Options::default())`).
pub type Evaluator<'a, Q> = dyn Fn(&[Q]) -> Result<Coordinates<Q>, CoordError> + 'a;

/// [`check_boundary_agreement`] with the interior evaluations `x_t ↦ b(x_t)` of the limit
/// done by `eval` (so that tests can feed a wrong interior formula).
pub fn check_boundary_agreement_with<Q: ExactScalar>(
    p: &Polytope<Q>,
    samples: &[Sample<Q>],
    eval: &Evaluator<'_, Q>,
) -> Check {
    Check::from_result(BOUNDARY_AGREEMENT, boundary_agreement(p, samples, eval))
}

fn boundary_agreement<Q: ExactScalar>(
    p: &Polytope<Q>,
    samples: &[Sample<Q>],
    eval: &Evaluator<'_, Q>,
) -> Result<(), String> {
    let centre = samples
        .iter()
        .find(|s| s.kind == SampleKind::Centroid)
        .ok_or("no centroid sample")?;
    for s in samples {
        let (vs, rs) = match s.kind {
            SampleKind::Facet(k) => on_facet(p, k),
            SampleKind::Edge {
                from,
                to: EdgeEnd::Vertex(j),
            } => {
                let mut v = vec![from, j];
                v.sort();
                (v, vec![])
            }
            SampleKind::Edge {
                from,
                to: EdgeEnd::Ray(r),
            } => (vec![from], vec![r]),
            _ => continue,
        };
        let label = s.kind.label();
        let c = &s.coords;
        if c.location != Location::Boundary || c.face != vs {
            return Err(format!(
                "{label} {} is reported {} with face {:?}, expected boundary with face {vs:?}",
                fmt_vec(&s.x),
                c.location.name(),
                c.face
            ));
        }
        if c.coordinates.len() != p.vertices().len() || c.ray_weights.len() != p.rays().len() {
            return Err(format!("at {label}: wrong number of coordinates"));
        }
        if let Some(i) =
            (0..p.vertices().len()).find(|i| !vs.contains(i) && !c.coordinates[*i].is_zero())
        {
            return Err(format!(
                "at {label}: b_{i} = {} ≠ 0 for a vertex off the face",
                c.coordinates[i]
            ));
        }
        if let Some(j) =
            (0..p.rays().len()).find(|j| !rs.contains(j) && !c.ray_weights[*j].is_zero())
        {
            return Err(format!(
                "at {label}: μ_{j} = {} ≠ 0 for a ray off the face",
                c.ray_weights[j]
            ));
        }
        let on: Vec<Q> = vs.iter().map(|&i| c.coordinates[i].clone()).collect();
        let expect = face_coordinates(p, vs.clone(), rs, &s.x)
            .map_err(|e| format!("at {label}: the face as its own polytope: {e}"))?;
        if on != expect {
            return Err(format!(
                "at {label}: the coordinates on the face {} differ from those of the face as its own polytope {}",
                fmt_vec(&on),
                fmt_vec(&expect)
            ));
        }
        // the limit of the interior formula along the segment to the centroid
        let scaled = |c: &Coordinates<Q>| -> Vec<Q> {
            let ws = sum_all(&c.weights);
            let mut v = c.coordinates.clone();
            v.extend(c.ray_weights.iter().map(|m| m.div(&ws)));
            v
        };
        let at_b = scaled(c);
        let mut errs: Vec<Q> = Vec::new();
        for k in LIMIT_FIRST..=LIMIT_LAST {
            let t = Q::from_ratio(1, 10i64.pow(k));
            let one_t = Q::one().sub(&t);
            let xt: Vec<Q> =
                s.x.iter()
                    .zip(&centre.x)
                    .map(|(b, c)| one_t.mul(b).add(&t.mul(c)))
                    .collect();
            let ct = eval(&xt).map_err(|e| format!("at {label}, t = 1/10^{k}: {e}"))?;
            if ct.location != Location::Interior {
                return Err(format!(
                    "at {label}: x_t for t = 1/10^{k} is reported {}",
                    ct.location.name()
                ));
            }
            let e = max_abs_diff(&scaled(&ct), &at_b);
            if let Some(prev) = errs.last() {
                if !prev.is_zero() && e >= *prev || prev.is_zero() && !e.is_zero() {
                    return Err(format!(
                        "at {label}: |b(x_t) − b(x_b)| = {e} at t = 1/10^{k} is not below {prev} at t = 1/10^{}",
                        k - 1
                    ));
                }
            }
            errs.push(e);
        }
        let last = &errs[errs.len() - 1];
        let before = &errs[errs.len() - 2];
        if last.mul(&Q::from_i64(LIMIT_FINAL_RATIO)) > *before {
            return Err(format!(
                "at {label}: |b(x_t) − b(x_b)| = {last} at t = 1/10^{LIMIT_LAST} is not below 1/{LIMIT_FINAL_RATIO} of {before} at t = 1/10^{}",
                LIMIT_LAST - 1
            ));
        }
    }
    Ok(())
}

/// The coordinates of a face (given by its vertices and rays) at `x`, computed on the face
/// as its own polytope in an affine chart of its hull; one value per face vertex.
fn face_coordinates<Q: ExactScalar>(
    p: &Polytope<Q>,
    vs: Vec<usize>,
    rs: Vec<usize>,
    x: &[Q],
) -> Result<Vec<Q>, String> {
    let chart = FaceChart::new(p, vs, rs);
    let k = chart.basis.len();
    let xk = chart.point(x);
    if k == 1 {
        if chart.vertices.len() == 1 {
            return Ok(vec![Q::one()]);
        }
        // a segment: linear interpolation in the chart coordinate
        let a = chart.point(&p.vertices()[chart.vertices[0]]);
        let b = chart.point(&p.vertices()[chart.vertices[1]]);
        let t = xk[0].sub(&a[0]).div(&b[0].sub(&a[0]));
        return Ok(vec![Q::one().sub(&t), t]);
    }
    let mut rows: Vec<Generator<Q>> = chart
        .vertices
        .iter()
        .map(|&i| Generator::Point(chart.point(&p.vertices()[i])))
        .collect();
    rows.extend(
        chart
            .rays
            .iter()
            .map(|&r| Generator::Ray(chart.direction(&p.rays()[r]))),
    );
    let g = Polytope::from_generators(&rows).map_err(|e| e.to_string())?;
    if g.vertices().len() != chart.vertices.len() {
        return Err(format!(
            "{} generators but {} vertices",
            chart.vertices.len(),
            g.vertices().len()
        ));
    }
    let c = g
        .wachspress()
        .coordinates(&xk, &Options::default())
        .map_err(|e| e.to_string())?;
    if c.location != Location::Interior {
        return Err(format!("the point is {} in the face", c.location.name()));
    }
    // vertices keep the order of the input rows
    Ok(c.coordinates)
}

/// At the interior samples (gradients present): `Σ_i ∇b_i = 0`; for bounded `P` also
/// `Σ_i v_i ⊗ ∇b_i = I`, i.e. `Σ_i (v_i)_k ∂_l b_i = δ_kl` (the gradient of linear
/// precision; with rays the ray terms would enter, and their gradients are not reported).
pub fn check_gradient_identities<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Check {
    Check::from_result(GRADIENT_IDENTITIES, gradient_identities(p, samples))
}

fn gradient_identities<Q: ExactScalar>(
    p: &Polytope<Q>,
    samples: &[Sample<Q>],
) -> Result<(), String> {
    let d = p.dim();
    for s in samples.iter().filter(|s| s.kind.is_interior()) {
        let label = s.kind.label();
        let g = s
            .coords
            .gradients
            .as_ref()
            .ok_or_else(|| format!("no gradients at {label}"))?;
        if g.len() != p.vertices().len() || g.iter().any(|gi| gi.len() != d) {
            return Err(format!("at {label}: gradients of the wrong shape"));
        }
        let total = scaled_sum(d, g.iter().map(|gi| (Q::one(), gi.clone())));
        if total.iter().any(|x| !x.is_zero()) {
            return Err(format!("at {label}: Σ ∇b_i = {}", fmt_vec(&total)));
        }
        if !p.is_bounded() {
            continue;
        }
        for k in 0..d {
            let row = scaled_sum(
                d,
                g.iter()
                    .zip(p.vertices())
                    .map(|(gi, v)| (v[k].clone(), gi.clone())),
            );
            for (l, x) in row.iter().enumerate() {
                let expect = if k == l { Q::one() } else { Q::zero() };
                if *x != expect {
                    return Err(format!(
                        "at {label}: (Σ v_i ⊗ ∇b_i)[{k}][{l}] = {x}, expected {expect}"
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The fixed affine map of [`check_affine_invariance`]: `A = L U` with `L` unit lower
/// triangular, `L_kl = 1/(k + l + 1)` below the diagonal, and `U` upper triangular with
/// `U_kk = (−1)^k (k + 2)/(k + 1)` and `U_kl = 1/(l − k + 2)` above the diagonal (so
/// `det A = Π U_kk ≠ 0`; neither orthogonal nor orientation-preserving in general);
/// `t_k = (k + 1)/3 − 1/2`.
pub fn affine_map<Q: ExactScalar>(d: usize) -> (Vec<Vec<Q>>, Vec<Q>) {
    let l = |k: usize, j: usize| -> Q {
        match k.cmp(&j) {
            Ordering::Greater => Q::from_ratio(1, (k + j + 1) as i64),
            Ordering::Equal => Q::one(),
            Ordering::Less => Q::zero(),
        }
    };
    let u = |k: usize, j: usize| -> Q {
        match k.cmp(&j) {
            Ordering::Less => Q::from_ratio(1, (j - k + 2) as i64),
            Ordering::Equal => {
                let s = if k.is_multiple_of(2) { 1 } else { -1 };
                Q::from_ratio(s * (k as i64 + 2), k as i64 + 1)
            }
            Ordering::Greater => Q::zero(),
        }
    };
    let a = (0..d)
        .map(|k| {
            (0..d)
                .map(|j| {
                    (0..d).fold(Q::zero(), |mut s, m| {
                        s.add_mul_assign(&l(k, m), &u(m, j));
                        s
                    })
                })
                .collect()
        })
        .collect();
    let t = (0..d)
        .map(|k| Q::from_ratio(k as i64 + 1, 3).sub(&Q::from_ratio(1, 2)))
        .collect();
    (a, t)
}

fn apply<Q: Scalar>(a: &[Vec<Q>], v: &[Q]) -> Vec<Q> {
    a.iter().map(|row| dot(row, v)).collect()
}

/// Maps `P` and every sample point by the fixed exact affine map `y ↦ A y + t` of
/// [`affine_map`] (`det A ≠ 0`): the image polytope is rebuilt from the images of the
/// vertices and rays (in that order), and at the image of every sample the location and
/// the coordinates are unchanged (vertex `i` ↦ vertex `i`), and each ray term transforms
/// linearly: `(μ'_j/Σw') r'_j = A (μ_j/Σw) r_j` (eq. (1) is covariant).
pub fn check_affine_invariance<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Check {
    Check::from_result(AFFINE_INVARIANCE, affine_invariance(p, samples))
}

fn affine_invariance<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Result<(), String> {
    let (a, t) = affine_map::<Q>(p.dim());
    let map = |v: &[Q]| -> Vec<Q> { apply(&a, v).iter().zip(&t).map(|(x, y)| x.add(y)).collect() };
    let mut rows: Vec<Generator<Q>> = p
        .vertices()
        .iter()
        .map(|v| Generator::Point(map(v)))
        .collect();
    rows.extend(p.rays().iter().map(|r| Generator::Ray(apply(&a, r))));
    let q = Polytope::from_generators(&rows).map_err(|e| format!("the image polytope: {e}"))?;
    let nv = p.vertices().len();
    let mut vmap = vec![usize::MAX; nv];
    let mut rmap = vec![usize::MAX; p.rays().len()];
    for (row, role) in q.input_roles().iter().enumerate() {
        match *role {
            RowRole::Vertex(i) if row < nv => vmap[row] = i,
            RowRole::Ray(j) if row >= nv => rmap[row - nv] = j,
            other => return Err(format!("the image of generator row {row} became {other:?}")),
        }
    }
    let wq = q.wachspress();
    for s in samples {
        let label = s.kind.label();
        let y = map(&s.x);
        let c = wq
            .coordinates(&y, &Options::default())
            .map_err(|e| format!("at the image of {label}: {e}"))?;
        if c.location != s.coords.location {
            return Err(format!(
                "{label} is {} but its image is {}",
                s.coords.location.name(),
                c.location.name()
            ));
        }
        if s.coords.coordinates.len() != nv || s.coords.ray_weights.len() != p.rays().len() {
            return Err(format!("at {label}: wrong number of coordinates"));
        }
        for (i, (b, &k)) in s.coords.coordinates.iter().zip(&vmap).enumerate() {
            if c.coordinates[k] != *b {
                return Err(format!(
                    "at {label}: b_{i} = {b} but {} at the image",
                    c.coordinates[k]
                ));
            }
        }
        let ws = sum_all(&s.coords.weights);
        let wt = sum_all(&c.weights);
        for (j, r) in p.rays().iter().enumerate() {
            let before = apply(&a, r)
                .iter()
                .map(|x| x.mul(&s.coords.ray_weights[j]).div(&ws))
                .collect::<Vec<Q>>();
            let k = rmap[j];
            let after: Vec<Q> = q.rays()[k]
                .iter()
                .map(|x| x.mul(&c.ray_weights[k]).div(&wt))
                .collect();
            if before != after {
                return Err(format!(
                    "at {label}: A (μ_{j}/Σw) r_{j} = {} but the image has {}",
                    fmt_vec(&before),
                    fmt_vec(&after)
                ));
            }
        }
    }
    Ok(())
}

/// `true` for a bounded polytope with `d + 1` vertices.
pub fn is_simplex<Q: ExactScalar>(p: &Polytope<Q>) -> bool {
    p.is_bounded() && p.vertices().len() == p.dim() + 1
}

/// On a simplex: at every sample `b` is the solution `λ` of `Σ λ_i v_i = x`, `Σ λ_i = 1`
/// (solved exactly here as a `(d + 1) × (d + 1)` linear system).
pub fn check_simplex_barycentric<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Check {
    Check::from_result(SIMPLEX_BARYCENTRIC, simplex_barycentric(p, samples))
}

fn simplex_barycentric<Q: ExactScalar>(
    p: &Polytope<Q>,
    samples: &[Sample<Q>],
) -> Result<(), String> {
    if !is_simplex(p) {
        return Err(format!(
            "not a simplex: {} vertices, {} rays in dimension {}",
            p.vertices().len(),
            p.rays().len(),
            p.dim()
        ));
    }
    let d = p.dim();
    let mut m: Vec<Vec<Q>> = (0..d)
        .map(|k| p.vertices().iter().map(|v| v[k].clone()).collect())
        .collect();
    m.push(vec![Q::one(); d + 1]);
    for s in samples {
        let mut rhs = s.x.clone();
        rhs.push(Q::one());
        let lambda = solve(&m, &rhs).ok_or("the vertices are affinely dependent")?;
        if s.coords.coordinates != lambda {
            return Err(format!(
                "at {}: b = {}, barycentric λ = {}",
                s.kind.label(),
                fmt_vec(&s.coords.coordinates),
                fmt_vec(&lambda)
            ));
        }
    }
    Ok(())
}

/// If `P` is an axis-parallel box `Π_k [lo_k, hi_k]` (bounded, `2d` facets each with a
/// single non-zero normal coefficient, `2^d` vertices), its bounds `(lo, hi)`.
pub fn box_bounds<Q: ExactScalar>(p: &Polytope<Q>) -> Option<(Vec<Q>, Vec<Q>)> {
    let d = p.dim();
    if !p.is_bounded()
        || p.facets().len() != 2 * d
        || d >= usize::BITS as usize - 1
        || p.vertices().len() != 1 << d
        || p.facets()
            .iter()
            .any(|f| f.a.iter().filter(|x| !x.is_zero()).count() != 1)
    {
        return None;
    }
    let lo: Vec<Q> = (0..d)
        .map(|k| p.vertices().iter().map(|v| v[k].clone()).min())
        .collect::<Option<_>>()?;
    let hi: Vec<Q> = (0..d)
        .map(|k| p.vertices().iter().map(|v| v[k].clone()).max())
        .collect::<Option<_>>()?;
    Some((lo, hi))
}

/// On an axis-parallel box `Π [lo_k, hi_k]`: at every sample
/// `b_v(x) = Π_k (v_k = hi_k ? (x_k − lo_k) : (hi_k − x_k)) / (hi_k − lo_k)`.
pub fn check_box_multilinear<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Check {
    Check::from_result(BOX_MULTILINEAR, box_multilinear(p, samples))
}

fn box_multilinear<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Result<(), String> {
    let (lo, hi) = box_bounds(p).ok_or("not an axis-parallel box")?;
    for s in samples {
        for (i, v) in p.vertices().iter().enumerate() {
            let mut e = Q::one();
            for k in 0..p.dim() {
                let num = if v[k] == hi[k] {
                    s.x[k].sub(&lo[k])
                } else {
                    hi[k].sub(&s.x[k])
                };
                e.mul_assign(&num.div(&hi[k].sub(&lo[k])));
            }
            if s.coords.coordinates.get(i) != Some(&e) {
                return Err(format!(
                    "at {}: b_{i} = {:?}, the multilinear interpolant gives {e}",
                    s.kind.label(),
                    s.coords.coordinates.get(i).map(|x| x.to_exact_string())
                ));
            }
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// identities of the polar dual (route (a)) at the interior samples

/// `stokes`: `Σ_i A_i + Σ_j B_j = 0` for the area vectors of the dual facets (eq. (1)).
pub const STOKES: &str = "stokes";
/// `weighted_normals`: `A_i = w_i (v_i − x)` and `B_j = μ_j r_j` (eq. (2)).
pub const WEIGHTED_NORMALS: &str = "weighted_normals";
/// `routes_agree`: dual-pyramid weights (route (a)) equal Warren's closed form (route (b)).
pub const ROUTES_AGREE: &str = "routes_agree";
/// `canonical_function`: `Σ_i w_i = d · vol(d[P − x])`.
pub const CANONICAL_FUNCTION: &str = "canonical_function";

/// The polar dual of `P − x` at one interior sample.
#[derive(Clone, Debug)]
pub struct DualSample<Q> {
    /// Which sample it is (an interior kind).
    pub kind: SampleKind,
    /// The dual, built by [`crate::dual::polar_dual_by_hull`] (the exact hull of the dual
    /// vertices, independent of `P`'s face lattice).
    pub dual: PolarDual<Q>,
}

/// The polar duals at the interior samples ([`SampleKind::is_interior`]), in sample order.
///
/// # Errors
/// The first sample where the dual cannot be built, in words.
pub fn dual_samples<Q: ExactScalar>(
    p: &Polytope<Q>,
    samples: &[Sample<Q>],
) -> Result<Vec<DualSample<Q>>, String> {
    samples
        .iter()
        .filter(|s| s.kind.is_interior())
        .map(|s| {
            polar_dual_by_hull(p, &s.x)
                .map(|dual| DualSample { kind: s.kind, dual })
                .map_err(|e| format!("the polar dual at {}: {e}", s.kind.label()))
        })
        .collect()
}

/// The four dual identities ([`STOKES`], [`WEIGHTED_NORMALS`], [`ROUTES_AGREE`],
/// [`CANONICAL_FUNCTION`]) at the interior samples; all four fail if a dual cannot be built.
pub fn dual_checks<Q: ExactScalar>(p: &Polytope<Q>, samples: &[Sample<Q>]) -> Vec<Check> {
    match dual_samples(p, samples) {
        Ok(d) => vec![
            check_stokes(&d),
            check_weighted_normals(&d),
            check_routes_agree(&d, samples),
            check_canonical_function(&d),
        ],
        Err(e) => [STOKES, WEIGHTED_NORMALS, ROUTES_AGREE, CANONICAL_FUNCTION]
            .iter()
            .map(|id| Check::fail(id, e.clone()))
            .collect(),
    }
}

fn each_dual<Q: ExactScalar>(
    duals: &[DualSample<Q>],
    f: impl Fn(&PolarDual<Q>) -> Result<(), String>,
) -> Result<(), String> {
    if duals.is_empty() {
        return Err("no dual samples".into());
    }
    for d in duals {
        f(&d.dual).map_err(|e| format!("at {}: {e}", d.kind.label()))?;
    }
    Ok(())
}

/// Stokes' theorem on the dual at every dual sample ([`crate::dual::stokes`]).
pub fn check_stokes<Q: ExactScalar>(duals: &[DualSample<Q>]) -> Check {
    Check::from_result(STOKES, each_dual(duals, dual::stokes))
}

/// The area vectors are the weighted normals at every dual sample
/// ([`crate::dual::area_vectors_are_weighted_normals`]).
pub fn check_weighted_normals<Q: ExactScalar>(duals: &[DualSample<Q>]) -> Check {
    Check::from_result(
        WEIGHTED_NORMALS,
        each_dual(duals, dual::area_vectors_are_weighted_normals),
    )
}

/// `Σ w_i = d · vol(d[P − x])` at every dual sample ([`crate::dual::canonical_function`]).
pub fn check_canonical_function<Q: ExactScalar>(duals: &[DualSample<Q>]) -> Check {
    Check::from_result(
        CANONICAL_FUNCTION,
        each_dual(duals, dual::canonical_function),
    )
}

/// At every dual sample, the pyramid and ray weights of the dual equal the weights of the
/// coordinate sample of the same kind ([`crate::dual::routes_agree`]), and the dual's
/// normalized weights equal the sample's coordinates.
pub fn check_routes_agree<Q: ExactScalar>(duals: &[DualSample<Q>], samples: &[Sample<Q>]) -> Check {
    Check::from_result(ROUTES_AGREE, routes_agree(duals, samples))
}

fn routes_agree<Q: ExactScalar>(
    duals: &[DualSample<Q>],
    samples: &[Sample<Q>],
) -> Result<(), String> {
    if duals.is_empty() {
        return Err("no dual samples".into());
    }
    for d in duals {
        let label = d.kind.label();
        let s = samples
            .iter()
            .find(|s| s.kind == d.kind)
            .ok_or_else(|| format!("no coordinate sample for {label}"))?;
        dual::routes_agree(&d.dual, &s.coords).map_err(|e| format!("at {label}: {e}"))?;
        if d.dual.coordinates() != s.coords.coordinates {
            return Err(format!(
                "at {label}: the dual's coordinates {} differ from {}",
                fmt_vec(&d.dual.coordinates()),
                fmt_vec(&s.coords.coordinates)
            ));
        }
    }
    Ok(())
}
