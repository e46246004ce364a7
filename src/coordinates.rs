//! The result types of generalized barycentric coordinates at a point, shared by both
//! routes and everything above them: [`Location`], [`Options`], [`Coordinates`] and
//! [`CoordError`].
//!
//! This module sits below [`crate::dual`] (route (a), the polar dual's pyramids) and
//! [`crate::wachspress`] (route (b), Warren's closed form), so that neither route imports
//! from the other; they meet only in [`crate::check`]. [`crate::wachspress`] re-exports
//! these types, so `polardual::wachspress::Coordinates` keeps working.

use crate::polytope::PolytopeError;
use crate::scalar::{ExactScalar, Interval};

/// Where a point lies relative to the polytope.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Location {
    /// Strictly inside.
    Interior,
    /// On the boundary, not at a vertex.
    Boundary,
    /// At a vertex.
    Vertex,
    /// Outside (only with [`Options::extend`]).
    Exterior,
}

impl Location {
    /// The lowercase name used in JSON output.
    pub fn name(&self) -> &'static str {
        match self {
            Location::Interior => "interior",
            Location::Boundary => "boundary",
            Location::Vertex => "vertex",
            Location::Exterior => "exterior",
        }
    }
}

/// What to compute besides the coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Also compute gradients `∇b_i` (interior and exterior points only).
    pub gradient: bool,
    /// Evaluate the signed rational extension outside `P` instead of failing.
    pub extend: bool,
}

/// Why coordinates cannot be computed at a point.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CoordError {
    /// The point has the wrong number of coordinates.
    #[error("the point has {got} coordinates, expected {expected}")]
    WrongDimension {
        /// The dimension of the polytope.
        expected: usize,
        /// The number of coordinates given.
        got: usize,
    },
    /// The point is outside and the extension was not asked for.
    #[error("the point is outside the polytope: it violates facet {facet} ({inequality}); use --extend for the exterior extension")]
    Outside {
        /// The first violated facet.
        facet: usize,
        /// The facet inequality, in words.
        inequality: String,
    },
    /// The exterior extension is undefined on facet hyperplanes.
    #[error("the point is outside the polytope and on the hyperplane of facet {facet} ({inequality}), where the exterior extension is undefined")]
    OnFacetHyperplane {
        /// The facet whose hyperplane contains the point.
        facet: usize,
        /// The facet inequality, in words.
        inequality: String,
    },
    /// The exterior extension has a pole (the weights sum to zero).
    #[error(
        "the point is a pole of the exterior extension: the Wachspress weights sum to 0 there"
    )]
    Pole,
    /// The `f64` path
    /// ([`Wachspress::coordinates_f64`](crate::wachspress::Wachspress::coordinates_f64))
    /// was asked for, but a value of the result is outside the normal range of `f64`: a
    /// non-zero weight, coordinate, ray weight or ray coordinate would overflow or underflow to a subnormal number or 0, or the
    /// largest gradient component would be below `2^-969` (where rounding to `f64` starts to
    /// lose accuracy relative to it) or overflow. The field names the quantity. The exact path
    /// has no such limit.
    #[error("the {0} at this point would not be a normal f64 number (overflow, or underflow to a subnormal or 0); use the exact path")]
    NotRepresentableInF64(&'static str),
    /// The closed form needs more simplices than allowed
    /// ([`Polytope::try_wachspress`](crate::Polytope::try_wachspress)). Decided by counting
    /// the pulling triangulations from `P`'s face lattice
    /// ([`Polytope::wachspress_simplex_count`](crate::Polytope::wachspress_simplex_count))
    /// before any triangulation is built; the fields name the vertex at which the running count (over the vertices in order)
    /// passes the limit, and its vertex figure.
    #[error("the Wachspress closed form needs more than {limit} simplices (the limit): counted from the face lattice of the polytope before any triangulation is built, the count passes the limit at vertex {vertex}, whose vertex figure has dimension {dim}, {edges} vertices (the edges at the vertex) and {facets} facets (the facets of the polytope through the vertex); raise the limit with --max-simplices")]
    TooLarge {
        /// The limit that was exceeded.
        limit: usize,
        /// The vertex at which the count passed the limit.
        vertex: usize,
        /// The dimension of its vertex figure (`d − 1`).
        dim: usize,
        /// The number of vertices of its vertex figure: the edges (and rays) at the vertex.
        edges: usize,
        /// The number of facets of its vertex figure: the facets of `P` through the vertex.
        facets: usize,
    },
    /// A face could not be built (an internal error; please report).
    #[error("internal error while building a face: {0}")]
    Face(#[from] PolytopeError),
}

/// Weights, coordinates and (optionally) gradients at one point.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinates<T> {
    /// Where the point lies.
    pub location: Location,
    /// Unnormalized weights, one per vertex (in vertex order). On the boundary these are the
    /// weights of the smallest face containing the point, in its own affine hull (0 off it).
    pub weights: Vec<T>,
    /// Weights `μ_j` of the rays (empty for a bounded polytope), on the same scale as
    /// `weights`: `Σ w_i (v_i − x) + Σ μ_j r_j = 0`.
    pub ray_weights: Vec<T>,
    /// Coordinates `b_i = w_i / Σ w`: `Σ b_i = 1` and `Σ b_i v_i + Σ c_j r_j = x`.
    pub coordinates: Vec<T>,
    /// Normalized ray coefficients `c_j = μ_j / Σ w` (empty for a bounded polytope), the
    /// coefficients of the rays `r_j` as stored in the polytope
    /// ([`Polytope::rays`](crate::Polytope::rays), in its
    /// order) in the exact reconstruction `Σ b_i v_i + Σ c_j r_j = x`, `Σ b_i = 1` (MATH.md,
    /// "With rays"); also outside with [`Options::extend`]. On the boundary they come from
    /// the smallest face (0 for rays off it); at a vertex they are 0.
    /// [`crate::io::InputOrder::report`] maps them to the input's ray rows.
    pub ray_coordinates: Vec<T>,
    /// `∇b_i` (interior and exterior points, when asked for).
    pub gradients: Option<Vec<Vec<T>>>,
    /// The vertices of the smallest face containing the point (all vertices inside).
    pub face: Vec<usize>,
}

/// The widest relative width an enclosure may have and still count as useful
/// ([`Coordinates::is_useful`]): `2^-20 ≈ 9.5e-7`.
pub const USEFUL_WIDTH: f64 = 1.0 / (1u64 << 20) as f64;

impl Coordinates<Interval> {
    /// The widest enclosure of a coordinate or ray coordinate ([`Interval::width`], `+∞`
    /// when one is unbounded; 0 when there are none).
    pub fn max_width(&self) -> f64 {
        self.coordinates
            .iter()
            .chain(&self.ray_coordinates)
            .map(Interval::width)
            .fold(0.0, f64::max)
    }

    /// `true` if every enclosure is bounded and every coordinate, ray coordinate and
    /// gradient component has `width ≤ USEFUL_WIDTH · max(1, magnitude)` (relative to
    /// its size above 1, absolute below; coordinates sum to 1). Points near a pole of the
    /// exterior extension fail it (the enclosure of `Σ w` then contains or nearly
    /// contains 0); `coords --interval=exact-fallback` evaluates those exactly.
    pub fn is_useful(&self) -> bool {
        let ok = |i: &Interval| i.width() <= USEFUL_WIDTH * i.magnitude().max(1.0);
        self.weights
            .iter()
            .chain(&self.ray_weights)
            .all(Interval::is_bounded)
            && self.coordinates.iter().chain(&self.ray_coordinates).all(ok)
            && self.gradients.iter().flatten().flatten().all(ok)
    }
}

impl<Q: ExactScalar> Coordinates<Q> {
    /// Every exact value replaced by its tightest enclosure ([`Interval::enclose`]: the
    /// value itself if it is a double, else the two doubles around it).
    pub fn enclose(&self) -> Coordinates<Interval> {
        let v = |x: &Vec<Q>| x.iter().map(Interval::enclose).collect::<Vec<_>>();
        Coordinates {
            location: self.location,
            weights: v(&self.weights),
            ray_weights: v(&self.ray_weights),
            coordinates: v(&self.coordinates),
            ray_coordinates: v(&self.ray_coordinates),
            gradients: self.gradients.as_ref().map(|g| g.iter().map(v).collect()),
            face: self.face.clone(),
        }
    }
}
