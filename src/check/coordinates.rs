//! The Wachspress coordinate identities at the [`Sample`]s (see the table in
//! [`crate::check`]).

use super::dual::dual_checks;
use super::hull::fmt_vec;
use super::samples::{on_facet, samples, scaled_sum, sum_all, Sample, SampleKind};
use super::Check;
use crate::coordinates::{CoordError, Coordinates, Location, Options};
use crate::linalg::{dot, null_space, solve};
use crate::polytope::{EdgeEnd, Generator, Polytope, RowRole};
use crate::scalar::{ExactScalar, Scalar};
use crate::wachspress::Wachspress;
use std::cmp::Ordering;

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

/// Every coordinate identity on one polyhedron, in a fixed order: [`COORDINATES_EVALUATE`],
/// [`PARTITION_OF_UNITY`], [`LINEAR_PRECISION`], [`NON_NEGATIVE_INSIDE`],
/// [`DELTA_AT_VERTICES`], [`BOUNDARY_AGREEMENT`], [`GRADIENT_IDENTITIES`],
/// [`AFFINE_INVARIANCE`], the dual identities of [`dual_checks`]
/// ([`STOKES`](super::STOKES), [`WEIGHTED_NORMALS`](super::WEIGHTED_NORMALS),
/// [`ROUTES_AGREE`](super::ROUTES_AGREE), [`CANONICAL_FUNCTION`](super::CANONICAL_FUNCTION)),
/// then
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
