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
//! | [`HULL_ROUTES_AGREE`] | the input built with `HullAlgorithm::Dd` and with `HullAlgorithm::Incremental` gives the identical polytope (vertices, facets in order, incidences, edges, row roles) or the same error; input with rays and dimension 1 take the DD on both |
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
mod coordinates;
mod dual;
mod emit;
mod hull;
mod samples;
pub use cone_cdv::*;
pub use coordinates::*;
pub use dual::*;
pub use emit::emit_corpus;
pub use hull::*;
pub use samples::*;

use crate::corpus::{corpus, Case, CaseInput};
use crate::polytope::Polytope;
use crate::scalar::{ExactScalar, Rational};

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
    /// The case as the `verify` writers ([`crate::io::report`]) see it.
    pub fn line(&self) -> crate::io::report::CaseLine<'_> {
        crate::io::report::CaseLine {
            name: &self.name,
            dimension: self.dimension,
            vertices: self.vertices,
            rays: self.rays,
            facets: self.facets,
            f_vector: &self.f_vector,
            checks: self
                .checks
                .iter()
                .map(|c| crate::io::report::CheckLine {
                    identity: &c.identity,
                    holds: c.holds,
                    detail: c.detail.as_deref(),
                })
                .collect(),
        }
    }
}

/// The largest dimension in which [`check_case`] runs the coordinate identities (above it
/// the corpus cases are there for the hull engine only, and would make `verify` slow).
pub const COORDINATE_CHECKS_MAX_DIM: usize = 5;

/// Builds the hull of one case and runs every check on it.
pub fn check_case<Q: ExactScalar>(case: &Case<Q>) -> CaseReport {
    match build_case(case) {
        Ok((p, h)) => {
            // the groups of checks are independent: on the threads of the current pool
            // (one case can be a large share of the corpus), reported in this fixed order
            let groups: Vec<Vec<Check>> = {
                use rayon::prelude::*;
                (0..CHECK_GROUPS)
                    .into_par_iter()
                    .with_max_len(1)
                    .map(|k| group_checks(case, &p, &h, k))
                    .collect()
            };
            built_report(case, &h, groups)
        }
        Err(e) => failed_report(case, &e),
    }
}

/// The number of independent groups of checks of a case ([`group_checks`]).
const CHECK_GROUPS: usize = 4;

/// The exact hull of a case and its [`HullView`].
fn build_case<Q: ExactScalar>(
    case: &Case<Q>,
) -> Result<(Polytope<Q>, HullView<Q>), crate::polytope::PolytopeError> {
    let p = match &case.input {
        CaseInput::Generators(rows) => Polytope::from_generators(rows),
        CaseInput::Inequalities(rows) => Polytope::from_inequalities(rows),
    }?;
    let h = HullView::of(&p);
    Ok((p, h))
}

/// Group `k` (`0 ≤ k <` [`CHECK_GROUPS`]) of the checks of a case whose hull built: the
/// hull identities, the coordinate identities, the cone identities, the Colin de Verdière
/// identities (the last three up to [`COORDINATE_CHECKS_MAX_DIM`], the last on bounded
/// polytopes only; empty otherwise).
fn group_checks<Q: ExactScalar>(
    case: &Case<Q>,
    p: &Polytope<Q>,
    h: &HullView<Q>,
    k: usize,
) -> Vec<Check> {
    let low = h.dim <= COORDINATE_CHECKS_MAX_DIM;
    match k {
        0 => view_checks(&case.input, h),
        1 if low => coordinate_checks(p),
        2 if low => cone_checks(p),
        3 if low && p.is_bounded() => cdv_checks(&case.name, p),
        _ => Vec::new(),
    }
}

/// The report of a case whose hull built, from its groups of checks in order.
fn built_report<Q: ExactScalar>(
    case: &Case<Q>,
    h: &HullView<Q>,
    groups: Vec<Vec<Check>>,
) -> CaseReport {
    let mut checks = vec![Check::pass(HULL_BUILDS)];
    checks.extend(groups.into_iter().flatten());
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

/// The report of a case whose hull failed.
fn failed_report<Q: ExactScalar>(case: &Case<Q>, e: &crate::polytope::PolytopeError) -> CaseReport {
    CaseReport {
        name: case.name.clone(),
        dimension: case.input.dim().unwrap_or(0),
        vertices: 0,
        rays: 0,
        facets: 0,
        f_vector: Vec::new(),
        checks: vec![Check::fail(HULL_BUILDS, e.to_string())],
    }
}

/// A rough relative cost of the groups of checks of a case after its hull: `v · f · 2^d`
/// (vertices, facets, dimension; the cones, triangulations and sample points grow with
/// each). Only the order in which [`verify_cases`] starts the groups depends on it.
fn cost_estimate<Q>(h: &HullView<Q>) -> u64 {
    let n = (h.vertices.len() + h.rays.len()) as u64;
    let f = h.facets.len() as u64;
    n.saturating_mul(f).saturating_mul(1u64 << h.dim.min(32))
}

/// Runs every hull identity on every case of the built-in corpus ([`crate::corpus`]).
pub fn verify_corpus() -> Vec<CaseReport> {
    corpus().iter().map(check_case::<Rational>).collect()
}

/// [`verify_corpus`] on the cases `range` of the corpus (0-based, in corpus order; clipped
/// to the corpus), the cases checked in parallel on the threads of the current `rayon`
/// pool. The reports come back in corpus order and each is the one [`check_case`] gives,
/// so the result does not depend on the number of threads.
///
/// The hulls are built first (in parallel; each is a small share of its case), then the
/// groups of checks of all cases form one list, the most expensive first by a rough
/// estimate (`v · f · 2^d`), that the pool's threads take in turn: a large group no longer
/// starts last, when the other threads have nothing left to do.
pub fn verify_cases(range: std::ops::Range<usize>) -> Vec<CaseReport> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;
    let cases = corpus();
    let end = range.end.min(cases.len());
    let start = range.start.min(end);
    let cases = &cases[start..end];
    let built: Vec<_> = cases
        .par_iter()
        .with_max_len(1)
        .map(build_case::<Rational>)
        .collect();
    // (estimate, case, group), largest estimate first, then in corpus order
    let mut tasks: Vec<(u64, usize, usize)> = built
        .iter()
        .enumerate()
        .filter_map(|(c, b)| b.as_ref().ok().map(|(_, h)| (c, cost_estimate(h))))
        .flat_map(|(c, e)| (0..CHECK_GROUPS).map(move |k| (e, c, k)))
        .collect();
    tasks.sort_by_key(|&(e, c, k)| (std::cmp::Reverse(e), c, k));
    let results: Vec<Mutex<Vec<Vec<Check>>>> = (0..cases.len())
        .map(|_| Mutex::new(vec![Vec::new(); CHECK_GROUPS]))
        .collect();
    let next = AtomicUsize::new(0);
    let run = || {
        while let Some(&(_, c, k)) = tasks.get(next.fetch_add(1, Ordering::Relaxed)) {
            if let Ok((p, h)) = &built[c] {
                let checks = group_checks(&cases[c], p, h, k);
                if let Ok(mut r) = results[c].lock() {
                    r[k] = checks;
                }
            }
        }
    };
    rayon::scope(|s| {
        for _ in 0..rayon::current_num_threads() {
            s.spawn(|_| run());
        }
    });
    cases
        .iter()
        .zip(built)
        .zip(results)
        .map(|((case, b), r)| match b {
            Ok((_, h)) => {
                let groups = r.into_inner().unwrap_or_else(|e| e.into_inner());
                built_report(case, &h, groups)
            }
            Err(e) => failed_report(case, &e),
        })
        .collect()
}

/// The number of cases of the built-in corpus (what `verify --shard k/n` slices).
pub fn corpus_len() -> usize {
    corpus().len()
}
