//! The deterministic sample points of a polyhedron and the exact coordinates there, on
//! which the coordinate and dual identities run.

use super::hull::{fmt_vec, slack};
use crate::coordinates::{Coordinates, Options};
use crate::linalg::dot;
use crate::polytope::{EdgeEnd, Polytope};
use crate::scalar::{ExactScalar, Scalar};
use crate::wachspress::Wachspress;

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

pub(super) fn sum_all<Q: Scalar>(v: &[Q]) -> Q {
    v.iter().fold(Q::zero(), |s, x| s.add(x))
}

pub(super) fn scaled_sum<Q: Scalar>(
    d: usize,
    terms: impl IntoIterator<Item = (Q, Vec<Q>)>,
) -> Vec<Q> {
    let mut out = vec![Q::zero(); d];
    for (c, v) in terms {
        for (o, x) in out.iter_mut().zip(&v) {
            o.add_mul_assign(&c, x);
        }
    }
    out
}

/// The vertices and rays on facet `k`, recomputed exactly from `a·v = b` and `a·r = 0`.
pub(super) fn on_facet<Q: ExactScalar>(p: &Polytope<Q>, k: usize) -> (Vec<usize>, Vec<usize>) {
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
