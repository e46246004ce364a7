//! 3D: orthographic wireframes of `P` and `d[P − x]` seen from [`super::VIEW_DIRECTION`].

use super::svg::{self, Frame};
use super::{
    close_dual_panel, header, legend, point_text, to_f64, MAX_LABELLED, PANEL, TOP, VIEW_DIRECTION,
    WIDTH,
};
use crate::dual::PolarDual;
use crate::polytope::Polytope;
use crate::scalar::{ExactScalar, Scalar};
use std::cmp::Ordering;
use std::fmt::Write as _;

/// The orthonormal picture basis `(right, up)` of the 3D pictures: with `ŵ` the unit
/// [`VIEW_DIRECTION`], `up` is the unit projection of `+z` onto the plane `ŵ⊥` and
/// `right = up × ŵ`. A point `y` is drawn at `(u, v) = (y·right, y·up)`.
pub fn view_basis() -> ([f64; 3], [f64; 3]) {
    let w = VIEW_DIRECTION.map(|c| c as f64);
    let norm = |a: [f64; 3]| {
        let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        a.map(|c| c / l)
    };
    let w = norm(w);
    let up = norm([-w[2] * w[0], -w[2] * w[1], 1.0 - w[2] * w[2]]);
    let right = [
        up[1] * w[2] - up[2] * w[1],
        up[2] * w[0] - up[0] * w[2],
        up[0] * w[1] - up[1] * w[0],
    ];
    (right, up)
}

fn project(y: &[f64], basis: &([f64; 3], [f64; 3])) -> (f64, f64) {
    let dot = |a: &[f64; 3]| a[0] * y[0] + a[1] * y[1] + a[2] * y[2];
    (dot(&basis.0), dot(&basis.1))
}

/// `a · VIEW_DIRECTION`, exactly.
fn towards_viewer<Q: Scalar>(a: &[Q]) -> Ordering {
    a.iter()
        .zip(VIEW_DIRECTION)
        .fold(Q::zero(), |s, (ai, w)| s.add(&ai.mul(&Q::from_i64(w))))
        .sign()
}

/// The edges of `p` with `true` for those seen: an edge is hidden when both of its facets
/// face away from the viewer (decided exactly).
fn edges_seen<Q: Scalar>(p: &Polytope<Q>) -> Vec<(usize, usize, bool)> {
    let vf = p.vertex_facets();
    let front: Vec<bool> = p
        .facets()
        .iter()
        .map(|h| towards_viewer(&h.a) != Ordering::Less)
        .collect();
    p.edges()
        .iter()
        .map(|&(i, j)| {
            let seen = vf[i].iter().any(|f| vf[j].contains(f) && front[*f]);
            (i, j, seen)
        })
        .collect()
}

/// The polygon through `pts` (convex once projected) in angular order around its mean.
fn convex_ring(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let n = pts.len().max(1) as f64;
    let (cu, cv) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), &(u, v)| (a + u / n, b + v / n));
    pts.sort_by(|a, b| {
        let ta = (a.1 - cv).atan2(a.0 - cu);
        let tb = (b.1 - cv).atan2(b.0 - cu);
        ta.total_cmp(&tb)
    });
    pts
}

fn mean(pts: &[(f64, f64)]) -> (f64, f64) {
    let n = pts.len().max(1) as f64;
    pts.iter()
        .fold((0.0, 0.0), |(a, b), &(u, v)| (a + u / n, b + v / n))
}

/// Edges (hidden first, dashed and light; then the seen ones) of one wireframe.
fn draw_edges(
    out: &mut String,
    frame: &Frame,
    at: &[(f64, f64)],
    edges: &[(usize, usize, bool)],
    seen: bool,
) {
    for &(i, j, s) in edges.iter().filter(|e| e.2 == seen) {
        let (a, b) = frame.map(at[i].0, at[i].1);
        let (c, d) = frame.map(at[j].0, at[j].1);
        let style = if s {
            "class=\"edge\" stroke=\"black\" stroke-width=\"1.8\""
        } else {
            "class=\"hidden-edge\" stroke=\"#999999\" stroke-width=\"1\" stroke-dasharray=\"5 4\""
        };
        let _ = writeln!(
            out,
            "<line {style} data-ends=\"{i} {j}\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke-linecap=\"round\"/>",
            svg::num(a),
            svg::num(b),
            svg::num(c),
            svg::num(d)
        );
    }
}

pub(crate) fn dual_3d<Q: ExactScalar>(p: &Polytope<Q>, pd: &PolarDual<Q>, b: &[Q]) -> String {
    let basis = view_basis();
    let v2: Vec<(f64, f64)> = p
        .vertices()
        .iter()
        .map(|v| project(&to_f64(v), &basis))
        .collect();
    let x2 = project(&to_f64(&pd.x), &basis);
    let dual = &pd.dual;
    let d2: Vec<(f64, f64)> = dual
        .vertices()
        .iter()
        .map(|v| project(&to_f64(v), &basis))
        .collect();
    let labels = p.vertices().len() <= MAX_LABELLED && dual.vertices().len() <= MAX_LABELLED;
    let (legend_svg, legend_height) = legend(b, TOP + PANEL + 30.0);
    let height = TOP + PANEL + 30.0 + legend_height + 10.0;
    let mut out = String::new();
    header(
        &mut out,
        WIDTH,
        height,
        "orthographic wireframes of a 3-polytope P and of its polar dual d[P - x]",
    );
    let w = VIEW_DIRECTION;
    let _ = writeln!(
        out,
        "<text x=\"{}\" y=\"30\" text-anchor=\"middle\" font-size=\"16\">P and x = {}</text>\n<text x=\"{}\" y=\"30\" text-anchor=\"middle\" font-size=\"16\">d[P − x], facets F*_i shaded by b_i(x)</text>\n<text x=\"{}\" y=\"48\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555555\">orthographic, seen from direction ({}, {}, {}), z up; dashed: hidden edges</text>",
        svg::num(20.0 + PANEL / 2.0),
        svg::escape(&point_text(&pd.x)),
        svg::num(WIDTH - 20.0 - PANEL / 2.0),
        svg::num(WIDTH / 2.0),
        w[0],
        w[1],
        w[2]
    );
    let basis_attr = |out: &mut String| {
        let f = |a: [f64; 3]| format!("{} {} {}", a[0], a[1], a[2]);
        let _ = write!(
            out,
            " data-right=\"{}\" data-up=\"{}\"",
            f(basis.0),
            f(basis.1)
        );
    };
    // left: P
    let mut pts = v2.clone();
    pts.push(x2);
    let left = Frame::fit(&pts, (20.0, TOP, PANEL, PANEL), 40.0);
    let _ = write!(out, "<g id=\"primal\" {}", left.attributes());
    basis_attr(&mut out);
    let _ = writeln!(
        out,
        ">\n<rect x=\"20\" y=\"{TOP}\" width=\"{PANEL}\" height=\"{PANEL}\" fill=\"none\" stroke=\"#bbbbbb\"/>"
    );
    let pe = edges_seen(p);
    draw_edges(&mut out, &left, &v2, &pe, false);
    for (f, h) in p.facets().iter().enumerate() {
        if towards_viewer(&h.a) == Ordering::Greater {
            let ring = convex_ring(p.facet_vertices()[f].iter().map(|&i| v2[i]).collect());
            let _ = writeln!(
                out,
                "<polygon class=\"facet\" data-facet=\"{f}\" points=\"{}\" fill=\"#dddddd\" fill-opacity=\"0.45\" stroke=\"none\"/>",
                svg::points_attr(&left, &ring)
            );
        }
    }
    draw_edges(&mut out, &left, &v2, &pe, true);
    let c = mean(&v2);
    for (i, &(u, v)) in v2.iter().enumerate() {
        let (a, bb) = left.map(u, v);
        let _ = writeln!(
            out,
            "<circle class=\"vertex\" data-vertex=\"{i}\" cx=\"{}\" cy=\"{}\" r=\"2.5\" fill=\"black\"/>",
            svg::num(a),
            svg::num(bb)
        );
        if labels {
            let (lx, ly) = super::outward(&left, c, (u, v), 12.0);
            svg::label(&mut out, lx, ly, 12.0, "vertex-label", &format!("v{i}"));
        }
    }
    let (xp, yp) = left.map(x2.0, x2.1);
    let _ = writeln!(
        out,
        "<circle id=\"x\" cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"#d62728\"/>",
        svg::num(xp),
        svg::num(yp)
    );
    svg::label(&mut out, xp + 10.0, yp - 9.0, 13.0, "point-label", "x");
    // the axes, from the lower right corner
    let (ox, oy) = (20.0 + PANEL - 50.0, TOP + PANEL - 40.0);
    for (k, name) in ["x", "y", "z"].iter().enumerate() {
        let (u, v) = (basis.0[k], basis.1[k]);
        let (ex, ey) = (ox + 26.0 * u, oy - 26.0 * v);
        let _ = writeln!(
            out,
            "<line class=\"axis\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#1f77b4\" stroke-width=\"1.5\"/>",
            svg::num(ox),
            svg::num(oy),
            svg::num(ex),
            svg::num(ey)
        );
        svg::label(
            &mut out,
            ox + 36.0 * u,
            oy - 36.0 * v,
            11.0,
            "axis-label",
            name,
        );
    }
    svg::scale_bar(&mut out, &left, 32.0, TOP + PANEL - 14.0, PANEL);
    out.push_str("</g>\n");
    // right: d[P − x]
    let mut pts = d2.clone();
    pts.push((0.0, 0.0));
    let rx = WIDTH - 20.0 - PANEL;
    let right = Frame::fit(&pts, (rx, TOP, PANEL, PANEL), 40.0);
    let _ = write!(out, "<g id=\"dual\" {}", right.attributes());
    basis_attr(&mut out);
    let _ = writeln!(
        out,
        ">\n<rect x=\"{}\" y=\"{TOP}\" width=\"{PANEL}\" height=\"{PANEL}\" fill=\"none\" stroke=\"#bbbbbb\"/>",
        svg::num(rx)
    );
    let de = edges_seen(dual);
    draw_edges(&mut out, &right, &d2, &de, false);
    let shade = super::shades(b);
    let mut facet_labels = Vec::new();
    for (i, vi) in p.vertices().iter().enumerate() {
        // F*_i has outward normal v_i − x; it faces the viewer when (v_i − x)·w > 0
        let normal: Vec<Q> = vi.iter().zip(&pd.x).map(|(a, c)| a.sub(c)).collect();
        if towards_viewer(&normal) != Ordering::Greater {
            continue;
        }
        let ring = convex_ring(
            p.vertex_facets()[i]
                .iter()
                .map(|&f| d2[pd.dual_vertex_of_facet[f]])
                .collect(),
        );
        let t = shade[i];
        let _ = writeln!(
            out,
            "<polygon class=\"dual-facet\" data-vertex=\"{i}\" points=\"{}\" fill=\"{}\" fill-opacity=\"0.9\" stroke=\"none\"/>",
            svg::points_attr(&right, &ring),
            svg::colour(t)
        );
        facet_labels.push((i, mean(&ring), t));
    }
    draw_edges(&mut out, &right, &d2, &de, true);
    let mut facet_of = vec![None; d2.len()];
    for (f, &k) in pd.dual_vertex_of_facet.iter().enumerate() {
        facet_of[k] = Some(f);
    }
    let c = mean(&d2);
    for (k, &(u, v)) in d2.iter().enumerate() {
        let (a, bb) = right.map(u, v);
        let _ = writeln!(
            out,
            "<circle class=\"dual-vertex\" data-facet=\"{}\" cx=\"{}\" cy=\"{}\" r=\"2.5\" fill=\"black\"/>",
            facet_of[k].map_or(String::new(), |f| f.to_string()),
            svg::num(a),
            svg::num(bb)
        );
        if let (true, Some(f)) = (labels, facet_of[k]) {
            let (lx, ly) = super::outward(&right, c, (u, v), 12.0);
            svg::label(
                &mut out,
                lx,
                ly,
                11.0,
                "dual-vertex-label",
                &format!("p{f}"),
            );
        }
    }
    if labels {
        for (i, (u, v), t) in facet_labels {
            let (a, bb) = right.map(u, v);
            let ink = if t > 0.45 { "white" } else { "black" };
            let _ = writeln!(
                out,
                "<text class=\"pyramid-label\" x=\"{}\" y=\"{}\" font-size=\"12\" fill=\"{ink}\" text-anchor=\"middle\" dominant-baseline=\"central\">{i}</text>",
                svg::num(a),
                svg::num(bb)
            );
        }
    }
    close_dual_panel(
        &mut out,
        &right,
        rx,
        3.5,
        "p_f = a_f / ℓ_f(x), one per facet f of P; red: the origin (x); label i: the facet F*_i of v_i",
        &legend_svg,
    );
    out
}
