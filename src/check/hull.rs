//! The hull identities: every piece of combinatorics of a [`Polytope`] re-derived from its
//! coordinates alone (see the table in [`crate::check`]).

use super::Check;
use crate::corpus::CaseInput;
use crate::linalg::{dot, rank};
use crate::polytope::{Generator, HullAlgorithm, Inequality, Limits, Polytope, RowRole};
use crate::progress::Progress;
use crate::scalar::{primitive_integer_vector, ExactInt, ExactScalar, Scalar};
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
/// `hull_routes_agree`: the incremental hull and the double description build the
/// identical polytope from the input (facets in the same order, every incidence, edges,
/// row roles), or fail with the same error.
pub const HULL_ROUTES_AGREE: &str = "hull_routes_agree";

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
    out.push(check_hull_routes_agree(input));
    out
}

/// [`HULL_ROUTES_AGREE`]: builds the input again with [`HullAlgorithm::Dd`] and with
/// [`HullAlgorithm::Incremental`] and compares everything; for inequalities also with
/// [`HullAlgorithm::Auto`], whose facets are chosen among the input rows (the forced
/// double description finds them by a second run instead).
pub fn check_hull_routes_agree<Q: ExactScalar>(input: &CaseInput<Q>) -> Check {
    Check::from_result(HULL_ROUTES_AGREE, hull_routes_agree(input))
}

fn hull_routes_agree<Q: ExactScalar>(input: &CaseInput<Q>) -> Result<(), String> {
    let with = |algorithm| {
        let limits = Limits {
            algorithm,
            ..Limits::default()
        };
        let none = Progress::none();
        match input {
            CaseInput::Generators(rows) => Polytope::from_generators_with(rows, &limits, &none),
            CaseInput::Inequalities(rows) => Polytope::from_inequalities_with(rows, &limits, &none),
        }
    };
    let dd = with(HullAlgorithm::Dd);
    routes_agree(
        &dd,
        &with(HullAlgorithm::Incremental),
        "the double description",
        "the incremental hull",
    )?;
    if let CaseInput::Inequalities(_) = input {
        routes_agree(
            &dd,
            &with(HullAlgorithm::Auto),
            "the double description",
            "the default route",
        )?;
    }
    Ok(())
}

fn routes_agree<Q: ExactScalar, E: PartialEq + std::fmt::Display>(
    a: &Result<Polytope<Q>, E>,
    b: &Result<Polytope<Q>, E>,
    a_name: &str,
    b_name: &str,
) -> Result<(), String> {
    match (a, b) {
        (Ok(a), Ok(b)) => {
            let (a, b) = (HullView::of(a), HullView::of(b));
            let fields = [
                ("vertices", a.vertices == b.vertices),
                ("rays", a.rays == b.rays),
                ("facets", a.facets == b.facets),
                ("facet_vertices", a.facet_vertices == b.facet_vertices),
                ("facet_rays", a.facet_rays == b.facet_rays),
                ("vertex_facets", a.vertex_facets == b.vertex_facets),
                ("ray_facets", a.ray_facets == b.ray_facets),
                ("edges", a.edges == b.edges),
                ("ray_edges", a.ray_edges == b.ray_edges),
                ("input_roles", a.input_roles == b.input_roles),
                ("f_vector", a.f_vector == b.f_vector),
            ];
            match fields.iter().find(|(_, same)| !same) {
                None => Ok(()),
                Some((name, _)) => Err(format!("{a_name} and {b_name} differ in {name}")),
            }
        }
        (Err(a), Err(b)) if a == b => Ok(()),
        (a, b) => Err(format!(
            "{a_name} gives {}, {b_name} {}",
            a.as_ref()
                .map_or_else(|e| format!("the error `{e}`"), |_| "a polytope".into()),
            b.as_ref()
                .map_or_else(|e| format!("the error `{e}`"), |_| "a polytope".into()),
        )),
    }
}

// ---------------------------------------------------------------------------------------
// helpers

/// `b − a·v`: positive strictly inside, zero on the hyperplane, negative outside.
pub(super) fn slack<Q: ExactScalar>(f: &Inequality<Q>, v: &[Q]) -> Q {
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

pub(super) fn fmt_vec<Q: Scalar>(v: &[Q]) -> String {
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
