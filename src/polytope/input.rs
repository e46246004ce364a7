//! Input rows of a polytope: generators (points and rays) and inequalities.

/// One row of a V-representation: a point or a ray direction, in input order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Generator<T> {
    /// A point `v` (cdd row `1 v…`).
    Point(Vec<T>),
    /// A ray direction `r` (cdd row `0 r…`): the polyhedron contains `p + t r` for `t ≥ 0`.
    Ray(Vec<T>),
}

impl<T> Generator<T> {
    /// The coordinates of the point or the direction of the ray.
    pub fn coords(&self) -> &[T] {
        match self {
            Generator::Point(v) | Generator::Ray(v) => v,
        }
    }
    /// `true` for a ray.
    pub fn is_ray(&self) -> bool {
        matches!(self, Generator::Ray(_))
    }
}

/// One row of an H-representation: the half-space `a·y ≤ b`.
///
/// (cdd's `.ine` row `b −a…` and the JSON row `[b, a…]` both denote this inequality.)
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Inequality<T> {
    /// The outward normal `a`.
    pub a: Vec<T>,
    /// The right-hand side `b`.
    pub b: T,
}
