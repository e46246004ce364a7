//! Identity checks of vector coordinates in cones ([`crate::cone`]) and of Colin de
//! Verdière matrices ([`crate::cdv`]), run by `verify` on every corpus case of dimension 2
//! to [`super::COORDINATE_CHECKS_MAX_DIM`].
//!
//! Cones: at every vertex `v_i` of `P`, the tangent cone (rays `v_j − v_i` along the edges
//! and the rays of `P` at `v_i`) with the interior vector `c − v_i`, `c` a point with all
//! generator weights positive (so interior to `P`), and two boundary vectors (twice the
//! first ray; the sum of the rays of the cone's first facet).
//!
//! | identity | definition |
//! |---|---|
//! | [`CONE_IDENTITY`] | `Σ μ_j r_j = ω v`, `ω > 0`, `μ_j > 0` on the smallest face containing `v` and `0` off it (interior and boundary vectors) |
//! | [`CONE_ROUTES_AGREE`] | interior: the dual's area vectors (route (a)) equal Warren's closed form (route (b)) and, in 2D/3D, MATH.md's closed forms; boundary: `μ_j/ω` of routes (a) and (b) agree |
//!
//! Colin de Verdière matrices, bounded `P` only, translated so that the vertex centroid is 0
//! when 0 is not interior:
//!
//! | identity | definition |
//! |---|---|
//! | [`CDV_BUILDS`] | the cone construction succeeds at every vertex |
//! | [`CDV_SYMMETRIC`] | `μ_ij` (cone at `v_i`) `= μ_ji` (cone at `v_j`) |
//! | [`CDV_EDGE_PATTERN`] | `M_ij > 0` on edges, `0` off edges |
//! | [`CDV_MV_ZERO`] | `M V = 0` |
//! | [`CDV_ROW_SUMS`] | `Σ_j M_ij = w_i(0)` (Warren's closed form) |
//! | [`CDV_TOTAL`] | `1ᵀ M 1 = d · vol(d[P])` |
//! | [`CDV_ROUTES_AGREE`] | off-diagonal entries equal the dual-wall formula; in 3D Lovász's formula; in 2D the paper's closed form (diagonal included) |
//! | [`CDV_INERTIA`] | the exact `L D Lᵀ` certificate of [`crate::linalg::inertia`] re-multiplies to `P M Pᵀ`, and the inertia is `(1, d, n − d − 1)` (Lovász, Izmestiev) |
//! | [`CDV_INERTIA_SCHUR`] | the Schur certificate of [`crate::linalg::schur`] (kernel `V`, M-matrix block, bounded Schur complement) verifies exactly and gives the same inertia |
//! | [`CDV_REFERENCE`] | `cube_3`: `M = (A − I)/4`; `cross_3`: `M = A`; `tetrahedron_alt`: every entry `1/2` (MATH.md) |

use super::Check;
use crate::cdv::{closed_form_2d, dual_wall_weights, lovasz_weights, CdvMatrix};
use crate::cone::{Cone, VectorCoordinates};
use crate::coordinates::Location;
use crate::linalg::inertia::Inertia;
use crate::polytope::{EdgeEnd, Polytope};
use crate::scalar::ExactScalar;
use std::cmp::Ordering;

/// `cone_identity`: `Σ μ_j r_j = ω v` with the sign pattern of the smallest face.
pub const CONE_IDENTITY: &str = "cone_identity";
/// `cone_routes_agree`: the routes to the vector coordinates agree.
pub const CONE_ROUTES_AGREE: &str = "cone_routes_agree";
/// `cdv_builds`: the CdV matrix is built.
pub const CDV_BUILDS: &str = "cdv_builds";
/// `cdv_symmetric`: `M = Mᵀ`.
pub const CDV_SYMMETRIC: &str = "cdv_symmetric";
/// `cdv_edge_pattern`: positive exactly on the edges.
pub const CDV_EDGE_PATTERN: &str = "cdv_edge_pattern";
/// `cdv_mv_zero`: `M V = 0`.
pub const CDV_MV_ZERO: &str = "cdv_mv_zero";
/// `cdv_row_sums`: the row sums are the Wachspress weights at 0.
pub const CDV_ROW_SUMS: &str = "cdv_row_sums";
/// `cdv_total`: `1ᵀ M 1 = d · vol(d[P])`.
pub const CDV_TOTAL: &str = "cdv_total";
/// `cdv_routes_agree`: the independent formulas give the same entries.
pub const CDV_ROUTES_AGREE: &str = "cdv_routes_agree";
/// `cdv_inertia`: certified inertia `(1, d, n − d − 1)`.
pub const CDV_INERTIA: &str = "cdv_inertia";
/// `cdv_inertia_schur`: the Schur certificate verifies and agrees with `L D Lᵀ`.
pub const CDV_INERTIA_SCHUR: &str = "cdv_inertia_schur";
/// `cdv_reference`: the reference matrices of MATH.md.
pub const CDV_REFERENCE: &str = "cdv_reference";

fn sub<Q: ExactScalar>(a: &[Q], b: &[Q]) -> Vec<Q> {
    a.iter().zip(b).map(|(x, y)| x.sub(y)).collect()
}

/// A point of `P` with every generator weight positive: the vertex centroid plus the sum
/// of the rays; interior because `P` is full-dimensional.
pub fn interior_point<Q: ExactScalar>(p: &Polytope<Q>) -> Vec<Q> {
    let d = p.dim();
    let n = Q::from_i64(p.vertices().len() as i64);
    (0..d)
        .map(|k| {
            let c = p
                .vertices()
                .iter()
                .fold(Q::zero(), |s, v| s.add(&v[k]))
                .div(&n);
            p.rays().iter().fold(c, |s, r| s.add(&r[k]))
        })
        .collect()
}

/// `Σ μ_j r_j = ω v`, `ω > 0`, `μ_j > 0` on the face, `0` off it.
pub fn cone_identity<Q: ExactScalar>(
    cone: &Cone<Q>,
    v: &[Q],
    vc: &VectorCoordinates<Q>,
) -> Result<(), String> {
    if vc.omega.sign() != Ordering::Greater {
        return Err(format!(
            "ω = {} is not positive",
            vc.omega.to_exact_string()
        ));
    }
    for (j, m) in vc.mu.iter().enumerate() {
        let want = if vc.face.contains(&j) {
            Ordering::Greater
        } else {
            Ordering::Equal
        };
        if m.sign() != want {
            return Err(format!(
                "μ_{j} = {} has the wrong sign",
                m.to_exact_string()
            ));
        }
    }
    for (k, vk) in v.iter().enumerate() {
        let lhs = cone
            .rays()
            .iter()
            .zip(&vc.mu)
            .fold(Q::zero(), |s, (r, m)| s.add(&r[k].mul(m)));
        if lhs != vc.omega.mul(vk) {
            return Err(format!("Σ μ_j r_j ≠ ω v in coordinate {k}"));
        }
    }
    Ok(())
}

fn normalized<Q: ExactScalar>(vc: &VectorCoordinates<Q>) -> Vec<Q> {
    vc.mu.iter().map(|m| m.div(&vc.omega)).collect()
}

/// The tangent cone of `P` at vertex `i`: rays along the edges and the rays of `P` there.
pub fn tangent_cone<Q: ExactScalar>(p: &Polytope<Q>, i: usize) -> Result<Cone<Q>, String> {
    tangent_cone_from(p, i, &p.vertex_neighbours()[i])
}

/// [`tangent_cone`] with the neighbours of `v_i` already known.
fn tangent_cone_from<Q: ExactScalar>(
    p: &Polytope<Q>,
    i: usize,
    neighbours: &[EdgeEnd],
) -> Result<Cone<Q>, String> {
    let vi = &p.vertices()[i];
    let rays: Vec<Vec<Q>> = neighbours
        .iter()
        .map(|e| match *e {
            EdgeEnd::Vertex(j) => sub(&p.vertices()[j], vi),
            EdgeEnd::Ray(r) => p.rays()[r].clone(),
        })
        .collect();
    let cone =
        Cone::from_rays(&rays).map_err(|e| format!("the tangent cone at vertex {i}: {e}"))?;
    if !cone.redundant().is_empty() {
        return Err(format!(
            "an edge at vertex {i} is not an extreme ray of the tangent cone"
        ));
    }
    Ok(cone)
}

/// Both cone identities at every vertex of `P` (see the module documentation).
pub fn cone_checks<Q: ExactScalar>(p: &Polytope<Q>) -> Vec<Check> {
    let (identity, routes) = match cone_run(p) {
        Ok(pair) => pair,
        Err(e) => (Err(e.clone()), Err(e)),
    };
    vec![
        Check::from_result(CONE_IDENTITY, identity),
        Check::from_result(CONE_ROUTES_AGREE, routes),
    ]
}

type Outcome = Result<(), String>;

fn cone_run<Q: ExactScalar>(p: &Polytope<Q>) -> Result<(Outcome, Outcome), String> {
    let c = interior_point(p);
    let mut identity = Ok(());
    let mut routes = Ok(());
    for (i, nb) in p.vertex_neighbours().iter().enumerate() {
        let cone = tangent_cone_from(p, i, nb)?;
        let cp = cone.polyhedron();
        let inside = sub(&c, &p.vertices()[i]);
        let on_ray: Vec<Q> = cone.rays()[0].iter().map(|x| x.add(x)).collect();
        let on_facet: Vec<Q> = (0..p.dim())
            .map(|k| {
                cp.facet_rays()[0]
                    .iter()
                    .fold(Q::zero(), |s, &r| s.add(&cp.rays()[r][k]))
            })
            .collect();
        for (what, v) in [
            ("interior", &inside),
            ("on a ray", &on_ray),
            ("on a facet", &on_facet),
        ] {
            if p.dim() == 1 && what == "on a facet" {
                continue; // d = 1: the cone's only facet is its apex 0
            }
            let at = |e: String| format!("vertex {i}, vector {what}: {e}");
            let a = cone.vector_coordinates(v).map_err(|e| at(e.to_string()))?;
            let b = cone
                .vector_coordinates_warren(v)
                .map_err(|e| at(e.to_string()))?;
            if identity.is_ok() {
                identity = cone_identity(&cone, v, &a).map_err(at);
            }
            if routes.is_ok() {
                routes = if a.location == Location::Interior {
                    let closed = cone
                        .vector_coordinates_closed_form(v)
                        .map_err(|e| at(e.to_string()))?;
                    if a != b {
                        Err(at(
                            "the dual's area vectors and Warren's closed form differ".into(),
                        ))
                    } else if closed.is_some_and(|c| c != a) {
                        Err(at("the closed form of MATH.md differs".into()))
                    } else {
                        Ok(())
                    }
                } else if normalized(&a) != normalized(&b) || a.face != b.face {
                    Err(at("μ/ω of the two routes differ on the boundary".into()))
                } else {
                    Ok(())
                };
            }
        }
    }
    Ok((identity, routes))
}

/// `P` itself if 0 is interior, else `P` translated by its vertex centroid (vertex order
/// kept).
pub fn centred<Q: ExactScalar>(p: &Polytope<Q>) -> Result<Polytope<Q>, String> {
    if p.facets().iter().all(|f| f.b.sign() == Ordering::Greater) {
        return Ok(p.clone());
    }
    let c = interior_point(p);
    let pts: Vec<Vec<Q>> = p.vertices().iter().map(|v| sub(v, &c)).collect();
    Polytope::from_vertices(&pts).map_err(|e| e.to_string())
}

/// The CdV identities on a bounded polytope (after [`centred`]); `name` selects the
/// reference matrix of [`CDV_REFERENCE`].
pub fn cdv_checks<Q: ExactScalar>(name: &str, p: &Polytope<Q>) -> Vec<Check> {
    let built = centred(p).and_then(|p| p.cdv_matrix().map_err(|e| e.to_string()));
    let m = match built {
        Ok(m) => m,
        Err(e) => return vec![Check::fail(CDV_BUILDS, e)],
    };
    let c = m.checks();
    let mut out = vec![
        Check::pass(CDV_BUILDS),
        Check::from_result(CDV_SYMMETRIC, c.symmetric),
        Check::from_result(CDV_EDGE_PATTERN, c.edge_pattern),
        Check::from_result(CDV_MV_ZERO, c.mv_zero),
        Check::from_result(CDV_ROW_SUMS, c.row_sums),
        Check::from_result(CDV_TOTAL, c.total),
        Check::from_result(CDV_ROUTES_AGREE, routes_agree(&m)),
        Check::from_result(CDV_INERTIA, inertia(&m)),
        Check::from_result(CDV_INERTIA_SCHUR, inertia_schur(&m)),
    ];
    if let Some(r) = reference(name, &m) {
        out.push(Check::from_result(CDV_REFERENCE, r));
    }
    out
}

fn inertia<Q: ExactScalar>(m: &CdvMatrix<Q>) -> Result<(), String> {
    let sym = m.symmetric_matrix().map_err(|e| e.to_string())?;
    let cert = m.inertia().map_err(|e| e.to_string())?;
    cert.verify(&sym)?;
    let (n, d) = (m.n(), m.polytope().dim());
    let want = Inertia::new(1, d, n - d - 1);
    if cert.inertia != want {
        return Err(format!(
            "inertia (+{}, 0×{}, −{}), expected (+1, 0×{d}, −{})",
            cert.inertia.positive,
            cert.inertia.zero,
            cert.inertia.negative,
            n - d - 1
        ));
    }
    Ok(())
}

fn inertia_schur<Q: ExactScalar>(m: &CdvMatrix<Q>) -> Result<(), String> {
    let sym = m.symmetric_matrix().map_err(|e| e.to_string())?;
    let cert = m.schur_inertia().map_err(|e| e.to_string())?;
    let proved = cert.verify(&sym, m.polytope().vertices())?;
    let (n, d) = (m.n(), m.polytope().dim());
    if proved != Inertia::new(1, d, n - d - 1) {
        return Err(format!("the Schur certificate proves {proved:?}"));
    }
    Ok(())
}

fn routes_agree<Q: ExactScalar>(m: &CdvMatrix<Q>) -> Result<(), String> {
    let p = m.polytope();
    let e = |x: crate::cdv::CdvError| x.to_string();
    let wall = dual_wall_weights(p).map_err(e)?;
    let first_diff = |name: &str, other: &[Q]| -> Result<(), String> {
        match (0..m.edges.len()).find(|&k| m.mu_ij[k] != other[k] || m.mu_ji[k] != other[k]) {
            Some(k) => Err(format!(
                "edge {:?}: the cone construction gives {} / {}, {name} gives {}",
                m.edges[k],
                m.mu_ij[k].to_exact_string(),
                m.mu_ji[k].to_exact_string(),
                other[k].to_exact_string()
            )),
            None => Ok(()),
        }
    };
    first_diff("the dual-wall formula", &wall)?;
    if let Some(lov) = lovasz_weights(p).map_err(e)? {
        first_diff("Lovász's formula", &lov)?;
    }
    if let Some(closed) = closed_form_2d(p).map_err(e)? {
        if closed != m.dense() {
            return Err("the paper's 2D closed form differs".into());
        }
    }
    Ok(())
}

fn reference<Q: ExactScalar>(name: &str, m: &CdvMatrix<Q>) -> Option<Result<(), String>> {
    let n = m.n();
    let adj = |i: usize, j: usize| m.edges.binary_search(&(i.min(j), i.max(j))).is_ok();
    let expected: Vec<Vec<Q>> = match name {
        // MATH.md: the cube [−1,1]³ has M = (A − I)/4
        "cube_3" => (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        let a = if i != j && adj(i, j) { 1 } else { 0 };
                        Q::from_ratio(a - i64::from(i == j), 4)
                    })
                    .collect()
            })
            .collect(),
        // MATH.md: the octahedron ±e_k has M = A
        "cross_3" => (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| Q::from_i64(i64::from(i != j && adj(i, j))))
                    .collect()
            })
            .collect(),
        // MATH.md: the tetrahedron (1,1,1),(1,−1,−1),(−1,1,−1),(−1,−1,1): every entry 1/2
        "tetrahedron_alt" => vec![vec![Q::from_ratio(1, 2); n]; n],
        _ => return None,
    };
    Some(if m.dense() == expected {
        Ok(())
    } else {
        Err(format!(
            "{name}: the matrix differs from MATH.md's reference"
        ))
    })
}
