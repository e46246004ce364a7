//! SVG pictures of a polytope `P`, its polar dual `d[P − x]`, the dual pyramids and a
//! coordinate field — the paper's Figure 1 — as text, with no rendering dependency.
//!
//! - [`polar_dual_svg`], dimension 2: two panels side by side, each at its own scale with
//!   a scale bar. Left, `P` with the point `x` and a thin line from `x` to every vertex
//!   `v_i` (the direction `v_i − x` is the normal of the dual facet `F*_i`). Right, the
//!   dual `d[P − x]` with the origin (the image of `x`), its vertices `p_f = a_f / ℓ_f(x)`
//!   (one per facet `f` of `P`, labelled `f`), and the dual pyramid `conv(0, F*_i)` of
//!   every vertex (a triangle, labelled `i`), shaded by the Wachspress coordinate
//!   `b_i(x)`: twice its area is the weight `w_i` (eq. (2)). Below, the legend lists every
//!   `b_i` exactly as `p/q` (computed from the pyramid weights, eq. (3)).
//! - [`polar_dual_svg`], dimension 3: orthographic wireframes of `P` and of `d[P − x]`,
//!   seen from the fixed direction [`VIEW_DIRECTION`] (z up); edges whose two facets both
//!   face away are dashed and lighter. The dual facets `F*_i` that face the viewer are
//!   shaded by `b_i` as in 2D, with the same legend.
//! - [`field_svg`], dimension 2: a heat map of `b_i` over `P`, sampled on a grid by the
//!   `f64` path, with contour lines at `0.1, 0.2, …, 0.9` (marching squares) and vertex `i`
//!   marked.
//!
//! Every panel is a `<g>` whose attributes `data-scale`, `data-x0`, `data-y0` state its
//! transform ([`Frame`]): a point `(u, v)` is drawn at pixel `(x0 + scale·u, y0 − scale·v)`,
//! where `(u, v)` are the world coordinates in 2D (in the dual panel, those of `d[P − x]`,
//! whose origin is the pole `x`) and in 3D the projected coordinates `(y·right, y·up)`
//! ([`view_basis`], also stated as `data-right`, `data-up`). Pixel coordinates are printed
//! with 2 decimals.
//!
//! Above 40 vertices (or dual vertices) the vertex labels are left out; the legend always
//! lists every coordinate.
//!
//! The combinatorics (which triangle belongs to which vertex, which edges are hidden) are
//! decided exactly; only positions on the picture are rounded.

mod field;
mod svg;
mod wire;

pub use svg::Frame;
pub use wire::view_basis;

use crate::dual::{polar_dual_within, DualError, PolarDual, MAX_DUAL_SIMPLICES};
use crate::polytope::Polytope;
use crate::scalar::{ExactScalar, Scalar};
use crate::wachspress::CoordError;
use std::fmt::Write as _;

/// The direction from `P` towards the viewer of the 3D pictures, `(3, −5, 4)`: from the
/// front right (`+x`, `−y`) and above, chosen so that no facet of a box or a cross-polytope
/// is seen edge-on. The picture's "up" is the projection of `+z`.
pub const VIEW_DIRECTION: [i64; 3] = [3, -5, 4];

/// The default largest number of vertices drawn ([`DrawOptions::max_vertices`]).
pub const MAX_DRAW_VERTICES: usize = 200;

/// The default number of grid cells along the longer side of `P` in [`field_svg`].
pub const FIELD_GRID: usize = 160;

/// Limits and resolution of the pictures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawOptions {
    /// Refuse polytopes with more vertices (or, in 3D, more facets) than this: the
    /// picture and its legend would be unreadable. Default [`MAX_DRAW_VERTICES`].
    pub max_vertices: usize,
    /// The simplex budget of the polar dual ([`crate::dual::DualOptions::max_simplices`]).
    pub max_simplices: usize,
    /// Grid cells along the longer side of `P` for [`field_svg`] (at most 1 000).
    pub grid: usize,
}

impl Default for DrawOptions {
    fn default() -> Self {
        DrawOptions {
            max_vertices: MAX_DRAW_VERTICES,
            max_simplices: MAX_DUAL_SIMPLICES,
            grid: FIELD_GRID,
        }
    }
}

/// Why a picture cannot be drawn.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DrawError {
    /// The dimension is not one that is drawn.
    #[error("draw pictures polygons and 3-polytopes; this polytope has dimension {0}")]
    Dimension(usize),
    /// [`field_svg`] needs a polygon.
    #[error("--field draws a heat map over a polygon; this polytope has dimension {0} (use draw without --field for a 3D wireframe)")]
    FieldDimension(usize),
    /// `P` has rays.
    #[error("draw needs a bounded polytope; this one has {0} rays")]
    Unbounded(usize),
    /// Too many vertices or facets to draw.
    #[error("the polytope has {count} {what}, more than {limit} (the limit of draw)")]
    TooLarge {
        /// `"vertices"` or `"facets"`.
        what: &'static str,
        /// How many it has.
        count: usize,
        /// The limit ([`DrawOptions::max_vertices`]).
        limit: usize,
    },
    /// The vertex index of [`field_svg`] is out of range.
    #[error("--field {index}: the polytope has {count} vertices (indices 0 to {})", count.saturating_sub(1))]
    NoSuchVertex {
        /// The index asked for.
        index: usize,
        /// The number of vertices.
        count: usize,
    },
    /// The grid of [`field_svg`] is 0 or above 1 000.
    #[error("the field grid must have 1 to 1000 cells, not {0}")]
    Grid(usize),
    /// The point is outside `P` (for [`field_svg`], where it is only marked).
    #[error("the point is outside the polytope: it violates facet {0}")]
    Outside(usize),
    /// A coordinate to draw is beyond the range of `f64` (or the picture would collapse to
    /// a point): `P`, or `d[P − x]` when `x` is extremely close to the boundary.
    #[error("the {0} cannot be drawn: a coordinate is beyond the range of f64")]
    Range(&'static str),
    /// The polar dual could not be built (e.g. `x` not interior).
    #[error("{0}")]
    Dual(#[from] DualError),
    /// The coordinates could not be evaluated.
    #[error("{0}")]
    Coordinates(#[from] CoordError),
}

/// Checks that `p` can be drawn (by [`polar_dual_svg`], or by [`field_svg`] when
/// `field`): dimension 2 or 3 (2 for a field), bounded, at most `opts.max_vertices`
/// vertices and facets. Cheap; call it before parsing a point of `p`'s dimension.
pub fn check_drawable<Q: Scalar>(
    p: &Polytope<Q>,
    field: bool,
    opts: &DrawOptions,
) -> Result<(), DrawError> {
    let d = p.dim();
    if field && d != 2 {
        return Err(DrawError::FieldDimension(d));
    }
    if d != 2 && d != 3 {
        return Err(DrawError::Dimension(d));
    }
    if !p.is_bounded() {
        return Err(DrawError::Unbounded(p.rays().len()));
    }
    for (what, count) in [
        ("vertices", p.vertices().len()),
        ("facets", p.facets().len()),
    ] {
        if count > opts.max_vertices {
            return Err(DrawError::TooLarge {
                what,
                count,
                limit: opts.max_vertices,
            });
        }
    }
    Ok(())
}

/// The vertex centroid `Σ v_i / n` of `p` (an interior point of a bounded polytope): the
/// default point of the pictures.
pub fn vertex_centroid<Q: Scalar>(p: &Polytope<Q>) -> Vec<Q> {
    let n = Q::from_i64(p.vertices().len().max(1) as i64);
    (0..p.dim())
        .map(|k| {
            p.vertices()
                .iter()
                .fold(Q::zero(), |s, v| s.add(&v[k]))
                .div(&n)
        })
        .collect()
}

/// The picture of `P`, `x` and the polar dual `d[P − x]` with its dual pyramids shaded by
/// the coordinates `b_i(x)` (module documentation), as an SVG document.
///
/// Errors: those of [`check_drawable`]; [`DualError::NotInterior`] (inside
/// [`DrawError::Dual`]) unless `x` is strictly inside `P`; the simplex budget.
///
/// ```
/// use polardual::{Polytope, Rational, Scalar};
/// use polardual::draw::{polar_dual_svg, DrawOptions};
/// let sq: Vec<Vec<Rational>> = [[0, 0], [1, 0], [1, 1], [0, 1]]
///     .iter()
///     .map(|v| v.iter().map(|&c| Rational::from_i64(c)).collect())
///     .collect();
/// let p = Polytope::from_vertices(&sq).unwrap();
/// let half = Rational::from_ratio(1, 2);
/// let svg = polar_dual_svg(&p, &[half.clone(), half], &DrawOptions::default()).unwrap();
/// // four dual pyramids, each with coordinate 1/4 (bilinear interpolation at the centre)
/// assert_eq!(svg.matches("class=\"pyramid\"").count(), 4);
/// assert_eq!(svg.matches("data-value=\"1/4\"").count(), 4);
/// ```
pub fn polar_dual_svg<Q: ExactScalar>(
    p: &Polytope<Q>,
    x: &[Q],
    opts: &DrawOptions,
) -> Result<String, DrawError> {
    check_drawable(p, false, opts)?;
    drawable_range(p.vertices(), "polytope")?;
    let pd = polar_dual_within(p, x, opts.max_simplices)?;
    drawable_range(&pd.dual_vertices, "polar dual")?;
    let b = pd.coordinates();
    Ok(match p.dim() {
        2 => dual_2d(p, &pd, &b),
        _ => wire::dual_3d(p, &pd, &b),
    })
}

/// The heat map of `b_i` over the polygon `p` with contour lines every 0.1 and vertex `i`
/// marked (and `x`, if given, which must lie in `P`), as an SVG document. The values are
/// sampled by the `f64` path ([`crate::wachspress::Wachspress::coordinates_f64`]) at the
/// corners of a square grid of `opts.grid` cells along the longer side of the bounding
/// box; a corner outside `P` takes the value at the point `c + t(y − c)` (`c` the vertex
/// centroid) just inside the boundary, and the picture is clipped to `P`.
pub fn field_svg<Q: ExactScalar>(
    p: &Polytope<Q>,
    i: usize,
    x: Option<&[Q]>,
    opts: &DrawOptions,
) -> Result<String, DrawError> {
    check_drawable(p, true, opts)?;
    drawable_range(p.vertices(), "polytope")?;
    if i >= p.vertices().len() {
        return Err(DrawError::NoSuchVertex {
            index: i,
            count: p.vertices().len(),
        });
    }
    if opts.grid == 0 || opts.grid > 1000 {
        return Err(DrawError::Grid(opts.grid));
    }
    if let Some(x) = x {
        if x.len() != 2 {
            return Err(DualError::WrongDimension {
                expected: 2,
                got: x.len(),
            }
            .into());
        }
        let outside = |h: &crate::polytope::Inequality<Q>| {
            slack(&h.a, &h.b, x).sign() == std::cmp::Ordering::Less
        };
        if let Some(f) = p.facets().iter().position(outside) {
            return Err(DrawError::Outside(f));
        }
    }
    field::field(p, i, x, opts.grid)
}

/// [`DrawError::Range`] unless every coordinate of `points` is a finite `f64` and their
/// spread is a normal `f64` (so that the scale of the picture is finite).
fn drawable_range<Q: Scalar>(points: &[Vec<Q>], what: &'static str) -> Result<(), DrawError> {
    let f: Vec<Vec<f64>> = points.iter().map(|v| to_f64(v)).collect();
    let dim = f.first().map_or(0, Vec::len);
    for k in 0..dim {
        let lo = f.iter().map(|v| v[k]).fold(f64::INFINITY, f64::min);
        let hi = f.iter().map(|v| v[k]).fold(f64::NEG_INFINITY, f64::max);
        if !(lo.is_finite() && hi.is_finite() && (hi - lo).is_normal()) {
            return Err(DrawError::Range(what));
        }
    }
    Ok(())
}

/// `b − a·x`.
fn slack<Q: Scalar>(a: &[Q], b: &Q, x: &[Q]) -> Q {
    a.iter()
        .zip(x)
        .fold(b.clone(), |s, (ai, xi)| s.sub(&ai.mul(xi)))
}

/// The vertices and facets of a polygon in boundary order: `(vertices, facets)` with
/// facet `facets[k]` the edge from `vertices[k]` to `vertices[k + 1]` (cyclically).
/// Exact combinatorics (the incidences), no geometry.
pub(crate) fn polygon_cycle<Q: Scalar>(p: &Polytope<Q>) -> (Vec<usize>, Vec<usize>) {
    let n = p.vertices().len();
    let (vf, fv) = (p.vertex_facets(), p.facet_vertices());
    let (mut verts, mut facets) = (Vec::with_capacity(n), Vec::with_capacity(n));
    if n == 0 || vf[0].is_empty() {
        return (verts, facets);
    }
    let (mut v, mut f) = (0, vf[0][0]);
    for _ in 0..n {
        verts.push(v);
        facets.push(f);
        let Some(&w) = fv[f].iter().find(|&&w| w != v) else {
            break;
        };
        let Some(&g) = vf[w].iter().find(|&&g| g != f) else {
            break;
        };
        (v, f) = (w, g);
    }
    (verts, facets)
}

pub(crate) fn to_f64<Q: Scalar>(v: &[Q]) -> Vec<f64> {
    v.iter().map(Scalar::to_f64).collect()
}

/// The opening of a document `width × height` pixels, with a white background and a
/// comment stating the transforms.
fn header(out: &mut String, width: f64, height: f64, what: &str) {
    let _ = writeln!(
        out,
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"DejaVu Sans, Verdana, sans-serif\" font-size=\"13\">\n<!-- polardual draw: {what}. Each panel <g data-scale data-x0 data-y0> draws the point (u, v) at pixel (x0 + scale*u, y0 - scale*v). -->\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>",
        w = svg::num(width),
        h = svg::num(height),
    );
}

/// Above this many vertices (or dual vertices) the pictures carry no vertex labels (the
/// legend still lists every coordinate).
const MAX_LABELLED: usize = 40;

/// Width of a picture with two panels.
const WIDTH: f64 = 1000.0;
/// Side of a panel.
const PANEL: f64 = 460.0;
/// Top of the panels (below the titles).
const TOP: f64 = 56.0;

/// The shade of each `b_i`: `(b_i − min b)/(max b − min b)` in `[0, 1]` (all `1/2` when
/// they are equal), so that the smallest coordinate is lightest and the largest darkest.
pub(crate) fn shades<Q: Scalar>(b: &[Q]) -> Vec<f64> {
    let f: Vec<f64> = b.iter().map(Scalar::to_f64).collect();
    let lo = f.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = f.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    f.iter()
        .map(|&v| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 })
        .collect()
}

/// About the width of one character of the legend's 13-pixel font.
const CHAR: f64 = 8.3;

/// The legend: one swatch and `v_i: b = p/q ≈ decimal` per vertex, in up to three
/// columns, starting at pixel row `top`: `(svg, height)`. An entry too long for one line
/// is wrapped (the `data-value` attribute always holds the whole exact value).
fn legend<Q: Scalar>(b: &[Q], top: f64) -> (String, f64) {
    let mut out = String::new();
    let shade = shades(b);
    let entries: Vec<(String, String)> = b
        .iter()
        .enumerate()
        .map(|(i, bi)| {
            let exact = bi.to_exact_string();
            let f = bi.to_f64();
            let approx = if f == 0.0 || f >= 1e-4 {
                format!("{f:.6}")
            } else {
                format!("{f:.4e}")
            };
            let text = format!("v{i}: b = {exact} ≈ {approx}");
            (exact, text)
        })
        .collect();
    let longest = entries
        .iter()
        .map(|(_, t)| t.chars().count())
        .max()
        .unwrap_or(0);
    let usable = WIDTH - 40.0;
    let cols = ((usable / (longest as f64 * CHAR + 40.0)).floor() as usize).clamp(1, 3);
    let per_line = ((usable - 30.0) / CHAR).floor().max(20.0) as usize;
    let rows = b.len().div_ceil(cols);
    let _ = writeln!(
        out,
        "<g id=\"legend\"><text x=\"20\" y=\"{}\" font-size=\"13\">Wachspress coordinates b_i(x), exact; shades from the smallest (lightest) to the largest (darkest)</text>",
        svg::num(top + 4.0),
    );
    let mut y = top + 16.0;
    let mut height = 20.0;
    for (i, (exact, text)) in entries.iter().enumerate() {
        let (col, row) = (i / rows.max(1), i % rows.max(1));
        let x = 20.0 + col as f64 * usable / cols as f64;
        let lines: Vec<String> = if cols == 1 {
            let chars: Vec<char> = text.chars().collect();
            chars.chunks(per_line).map(|c| c.iter().collect()).collect()
        } else {
            vec![text.clone()]
        };
        if cols > 1 {
            y = top + 16.0 + row as f64 * 20.0;
        }
        let _ = write!(
            out,
            "<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"14\" fill=\"{}\" stroke=\"black\" stroke-width=\"0.5\"/><text class=\"coordinate\" data-vertex=\"{i}\" data-value=\"{}\" x=\"{}\" y=\"{}\">",
            svg::num(x),
            svg::num(y),
            svg::colour(shade[i]),
            svg::escape(exact),
            svg::num(x + 20.0),
            svg::num(y + 12.0),
        );
        if lines.len() == 1 {
            out.push_str(&svg::escape(&lines[0]));
        } else {
            for (k, l) in lines.iter().enumerate() {
                let _ = write!(
                    out,
                    "<tspan x=\"{}\" dy=\"{}\">{}</tspan>",
                    svg::num(x + 20.0),
                    if k == 0 { 0 } else { 16 },
                    svg::escape(l)
                );
            }
        }
        out.push_str("</text>\n");
        if cols == 1 {
            let h = 20.0 + 16.0 * (lines.len() - 1) as f64;
            y += h;
            height += h;
        }
    }
    if cols > 1 {
        height += rows as f64 * 20.0;
    }
    out.push_str("</g>\n");
    (out, height)
}

/// A short form of a point for titles: exact if short, else decimals.
fn point_text<Q: Scalar>(x: &[Q]) -> String {
    let exact: Vec<String> = x.iter().map(Scalar::to_exact_string).collect();
    let s = exact.join(", ");
    if s.len() <= 40 {
        format!("({s})")
    } else {
        let dec: Vec<String> = x.iter().map(|q| format!("{:.4}", q.to_f64())).collect();
        format!("≈ ({})", dec.join(", "))
    }
}

fn dual_2d<Q: ExactScalar>(p: &Polytope<Q>, pd: &PolarDual<Q>, b: &[Q]) -> String {
    let (verts, facets) = polygon_cycle(p);
    let v: Vec<Vec<f64>> = p.vertices().iter().map(|v| to_f64(v)).collect();
    let q: Vec<Vec<f64>> = pd.dual_vertices.iter().map(|v| to_f64(v)).collect();
    let x = to_f64(&pd.x);
    let n = verts.len();
    let (legend_svg, legend_height) = legend(b, TOP + PANEL + 30.0);
    let height = TOP + PANEL + 30.0 + legend_height + 10.0;
    let mut out = String::new();
    header(
        &mut out,
        WIDTH,
        height,
        "a polygon P with the point x, and its polar dual d[P - x] with the dual pyramids",
    );
    let _ = writeln!(
        out,
        "<text x=\"{}\" y=\"30\" text-anchor=\"middle\" font-size=\"16\">P and x = {}</text>\n<text x=\"{}\" y=\"30\" text-anchor=\"middle\" font-size=\"16\">d[P − x], dual pyramids shaded by b_i(x)</text>",
        svg::num(20.0 + PANEL / 2.0),
        svg::escape(&point_text(&pd.x)),
        svg::num(WIDTH - 20.0 - PANEL / 2.0),
    );
    // left: P
    let mut pts: Vec<(f64, f64)> = v.iter().map(|v| (v[0], v[1])).collect();
    pts.push((x[0], x[1]));
    let left = Frame::fit(&pts, (20.0, TOP, PANEL, PANEL), 40.0);
    let _ = writeln!(
        out,
        "<g id=\"primal\" {}>\n<rect x=\"20\" y=\"{TOP}\" width=\"{PANEL}\" height=\"{PANEL}\" fill=\"none\" stroke=\"#bbbbbb\"/>",
        left.attributes()
    );
    let ring: Vec<(f64, f64)> = verts.iter().map(|&i| (v[i][0], v[i][1])).collect();
    let _ = writeln!(
        out,
        "<polygon id=\"P\" points=\"{}\" fill=\"#eeeeee\" stroke=\"black\" stroke-width=\"2\" stroke-linejoin=\"round\"/>",
        svg::points_attr(&left, &ring)
    );
    let (xp, yp) = left.map(x[0], x[1]);
    let c = centroid(&ring);
    let labels = n <= MAX_LABELLED;
    for &i in verts.iter().filter(|_| labels) {
        let (a, bb) = left.map(v[i][0], v[i][1]);
        let _ = writeln!(
            out,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#888888\" stroke-width=\"0.8\" stroke-dasharray=\"3 3\"/>",
            svg::num(xp),
            svg::num(yp),
            svg::num(a),
            svg::num(bb)
        );
    }
    for &i in &verts {
        let (a, bb) = left.map(v[i][0], v[i][1]);
        let _ = writeln!(
            out,
            "<circle class=\"vertex\" data-vertex=\"{i}\" cx=\"{}\" cy=\"{}\" r=\"3\" fill=\"black\"/>",
            svg::num(a),
            svg::num(bb)
        );
        if labels {
            let (lx, ly) = outward(&left, c, (v[i][0], v[i][1]), 14.0);
            svg::label(&mut out, lx, ly, 13.0, "vertex-label", &format!("v{i}"));
        }
    }
    let _ = writeln!(
        out,
        "<circle id=\"x\" cx=\"{}\" cy=\"{}\" r=\"4.5\" fill=\"#d62728\"/>",
        svg::num(xp),
        svg::num(yp)
    );
    svg::label(&mut out, xp + 12.0, yp - 10.0, 14.0, "point-label", "x");
    svg::scale_bar(&mut out, &left, 32.0, TOP + PANEL - 14.0, PANEL);
    if labels {
        let _ = writeln!(
            out,
            "<text x=\"20\" y=\"{}\" font-size=\"11\" fill=\"#555555\">dashed: from x to each vertex v_i (v_i − x is normal to the dual edge F*_i)</text>",
            svg::num(TOP + PANEL + 14.0)
        );
    }
    out.push_str("</g>\n");
    // right: d[P − x]
    let mut pts: Vec<(f64, f64)> = q.iter().map(|q| (q[0], q[1])).collect();
    pts.push((0.0, 0.0));
    let rx = WIDTH - 20.0 - PANEL;
    let right = Frame::fit(&pts, (rx, TOP, PANEL, PANEL), 40.0);
    let _ = writeln!(
        out,
        "<g id=\"dual\" {}>\n<rect x=\"{}\" y=\"{TOP}\" width=\"{PANEL}\" height=\"{PANEL}\" fill=\"none\" stroke=\"#bbbbbb\"/>",
        right.attributes(),
        svg::num(rx)
    );
    let shade = shades(b);
    for k in 0..n {
        // the pyramid of vertex verts[k + 1] is conv(0, p_{f_k}, p_{f_{k+1}})
        let (f, g) = (facets[k], facets[(k + 1) % n]);
        let i = verts[(k + 1) % n];
        let tri = [(0.0, 0.0), (q[f][0], q[f][1]), (q[g][0], q[g][1])];
        let t = shade[i];
        let _ = writeln!(
            out,
            "<polygon class=\"pyramid\" data-vertex=\"{i}\" data-facets=\"{f} {g}\" points=\"{}\" fill=\"{}\" stroke=\"white\" stroke-width=\"{}\"/>",
            svg::points_attr(&right, &tri),
            svg::colour(t),
            if labels { 1.0 } else { 0.3 }
        );
    }
    let dual_ring: Vec<(f64, f64)> = facets.iter().map(|&f| (q[f][0], q[f][1])).collect();
    let _ = writeln!(
        out,
        "<polygon id=\"dual-polygon\" points=\"{}\" fill=\"none\" stroke=\"black\" stroke-width=\"2\" stroke-linejoin=\"round\"/>",
        svg::points_attr(&right, &dual_ring)
    );
    for k in (0..n).filter(|_| labels) {
        let (f, g) = (facets[k], facets[(k + 1) % n]);
        let i = verts[(k + 1) % n];
        let (cx, cy) = centroid(&[(0.0, 0.0), (q[f][0], q[f][1]), (q[g][0], q[g][1])]);
        let (a, bb) = right.map(cx, cy);
        let t = shade[i];
        let ink = if t > 0.45 { "white" } else { "black" };
        let _ = writeln!(
            out,
            "<text class=\"pyramid-label\" x=\"{}\" y=\"{}\" font-size=\"12\" fill=\"{ink}\" text-anchor=\"middle\" dominant-baseline=\"central\">{i}</text>",
            svg::num(a),
            svg::num(bb)
        );
    }
    for &f in &facets {
        let (a, bb) = right.map(q[f][0], q[f][1]);
        let _ = writeln!(
            out,
            "<circle class=\"dual-vertex\" data-facet=\"{f}\" cx=\"{}\" cy=\"{}\" r=\"3\" fill=\"black\"/>",
            svg::num(a),
            svg::num(bb)
        );
        if labels {
            let (lx, ly) = outward(&right, (0.0, 0.0), (q[f][0], q[f][1]), 16.0);
            svg::label(
                &mut out,
                lx,
                ly,
                12.0,
                "dual-vertex-label",
                &format!("p{f}"),
            );
        }
    }
    close_dual_panel(
        &mut out,
        &right,
        rx,
        4.0,
        "p_f = a_f / ℓ_f(x), one per edge f of P; red: the origin (x); label i: the pyramid of v_i",
        &legend_svg,
    );
    out
}

/// Ends the dual panel whose frame is `right` (left edge `rx`) and the picture: the
/// origin (the point x) as a red dot of radius `origin_r`, the scale bar, the `caption`
/// under the panel, the panel's `</g>`, the legend and `</svg>`. Shared by the 2D picture
/// and the 3D wireframes.
fn close_dual_panel(
    out: &mut String,
    right: &Frame,
    rx: f64,
    origin_r: f64,
    caption: &str,
    legend_svg: &str,
) {
    let (ox, oy) = right.map(0.0, 0.0);
    let _ = writeln!(
        out,
        "<circle id=\"origin\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#d62728\"/>",
        svg::num(ox),
        svg::num(oy),
        svg::num(origin_r)
    );
    svg::scale_bar(out, right, rx + 12.0, TOP + PANEL - 14.0, PANEL);
    let _ = writeln!(
        out,
        "<text x=\"{}\" y=\"{}\" font-size=\"11\" fill=\"#555555\">{caption}</text>",
        svg::num(rx),
        svg::num(TOP + PANEL + 14.0)
    );
    out.push_str("</g>\n");
    out.push_str(legend_svg);
    out.push_str("</svg>\n");
}

/// The mean of the points.
fn centroid(pts: &[(f64, f64)]) -> (f64, f64) {
    let n = pts.len().max(1) as f64;
    let (su, sv) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), &(u, v)| (a + u, b + v));
    (su / n, sv / n)
}

/// The pixel `gap` pixels beyond `p`, away from `from` (both in world coordinates).
fn outward(frame: &Frame, from: (f64, f64), p: (f64, f64), gap: f64) -> (f64, f64) {
    let (a, b) = frame.map(p.0, p.1);
    let (c, d) = frame.map(from.0, from.1);
    let (dx, dy) = (a - c, b - d);
    let len = (dx * dx + dy * dy).sqrt();
    if len > 0.0 && len.is_finite() {
        (a + gap * dx / len, b + gap * dy / len)
    } else {
        (a, b - gap)
    }
}
