//! The identities of the polar dual (route (a)) at the interior samples, and where the
//! two routes meet.

use super::hull::fmt_vec;
use super::samples::{Sample, SampleKind};
use super::Check;
use crate::coordinates::Coordinates;
use crate::dual::{self, polar_dual_by_hull, PolarDual};
use crate::polytope::Polytope;
use crate::scalar::{ExactScalar, Scalar};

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
/// coordinate sample of the same kind ([`routes_agree`]), and the dual's
/// normalized weights equal the sample's coordinates.
pub fn check_routes_agree<Q: ExactScalar>(duals: &[DualSample<Q>], samples: &[Sample<Q>]) -> Check {
    Check::from_result(ROUTES_AGREE, routes_agree_at_samples(duals, samples))
}

fn routes_agree_at_samples<Q: ExactScalar>(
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
        routes_agree(&d.dual, &s.coords).map_err(|e| format!("at {label}: {e}"))?;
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

/// The two routes agree exactly: the dual-pyramid weights `w_i = d · vol(conv(0, F*_i))`
/// (route (a), eq. (2)) equal the Wachspress weights of Warren's closed form (route (b),
/// [`crate::wachspress`]), and the ray weights are equal. `c` must be the interior
/// coordinates at the same point `x`. On failure, names the first differing index.
pub fn routes_agree<Q: Scalar>(pd: &PolarDual<Q>, c: &Coordinates<Q>) -> Result<(), String> {
    if c.weights.len() != pd.pyramid_weights.len() {
        return Err(format!(
            "{} Wachspress weights but {} pyramid weights",
            c.weights.len(),
            pd.pyramid_weights.len()
        ));
    }
    if c.ray_weights.len() != pd.ray_weights.len() {
        return Err(format!(
            "{} Wachspress ray weights but {} dual ray weights",
            c.ray_weights.len(),
            pd.ray_weights.len()
        ));
    }
    for (i, (a, b)) in pd.pyramid_weights.iter().zip(&c.weights).enumerate() {
        if a != b {
            return Err(format!(
                "vertex {i}: pyramid weight {} ≠ Wachspress weight {}",
                a.to_exact_string(),
                b.to_exact_string()
            ));
        }
    }
    for (j, (a, b)) in pd.ray_weights.iter().zip(&c.ray_weights).enumerate() {
        if a != b {
            return Err(format!(
                "ray {j}: dual ray weight {} ≠ Wachspress ray weight {}",
                a.to_exact_string(),
                b.to_exact_string()
            ));
        }
    }
    Ok(())
}
