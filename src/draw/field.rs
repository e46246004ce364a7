//! The heat map of one coordinate `b_i` over a polygon, with contour lines (marching
//! squares) every 0.1.

use super::svg::{self, Frame};
use super::{header, point_text, polygon_cycle, slack, to_f64, vertex_centroid, DrawError, TOP};
use crate::polytope::Polytope;
use crate::scalar::ExactScalar;
use crate::wachspress::Options;
use std::cmp::Ordering;
use std::fmt::Write as _;

/// Pixels per grid cell.
const CELL: f64 = 3.0;
/// Colour levels of the heat map (cells are merged into runs of equal level).
const LEVELS: f64 = 64.0;

/// The grid point `lo + k·h` in each coordinate, moved just inside `P` along the segment
/// from the vertex centroid `c` if it is outside: `c + t(y − c)` with `t` 1023/1024 of the
/// largest value that stays in `P`, so strictly interior.
fn inside<Q: ExactScalar>(p: &Polytope<Q>, c: &[Q], y: Vec<Q>) -> Vec<Q> {
    let mut t: Option<Q> = None;
    for h in p.facets() {
        let ly = slack(&h.a, &h.b, &y);
        if ly.sign() == Ordering::Less {
            let lc = slack(&h.a, &h.b, c);
            // ℓ(c + s(y − c)) = ℓ(c) + s(ℓ(y) − ℓ(c)) vanishes at s = ℓ(c)/(ℓ(c) − ℓ(y))
            let s = lc.div(&lc.sub(&ly));
            if t.as_ref().is_none_or(|t| s < *t) {
                t = Some(s);
            }
        }
    }
    match t {
        None => y,
        Some(t) => {
            let t = t.mul(&Q::from_ratio(1023, 1024));
            c.iter()
                .zip(&y)
                .map(|(ci, yi)| ci.add(&t.mul(&yi.sub(ci))))
                .collect()
        }
    }
}

/// A segment between two pixels.
type Segment = ((f64, f64), (f64, f64));

/// One marching-squares segment per crossing pair in the cell with corner values
/// `c = [bottom-left, bottom-right, top-right, top-left]` at pixel positions `at`, for the
/// level `level`; a saddle is resolved by the mean of the corners.
fn cell_segments(c: [f64; 4], at: [(f64, f64); 4], level: f64, out: &mut Vec<Segment>) {
    let above: Vec<bool> = c.iter().map(|&v| v >= level).collect();
    let cross = |e: usize| -> Option<(f64, f64)> {
        let (a, b) = (e, (e + 1) % 4);
        if above[a] == above[b] {
            return None;
        }
        let t = (level - c[a]) / (c[b] - c[a]);
        Some((
            at[a].0 + t * (at[b].0 - at[a].0),
            at[a].1 + t * (at[b].1 - at[a].1),
        ))
    };
    let e: Vec<Option<(f64, f64)>> = (0..4).map(cross).collect();
    let hits: Vec<(f64, f64)> = e.iter().flatten().copied().collect();
    match hits.len() {
        2 => out.push((hits[0], hits[1])),
        4 => {
            let centre = c.iter().sum::<f64>() / 4.0 >= level;
            if let [Some(e0), Some(e1), Some(e2), Some(e3)] = e[..] {
                if centre == above[0] {
                    // corners 0 and 2 connect through the centre: cut off 1 and 3
                    out.push((e0, e1));
                    out.push((e2, e3));
                } else {
                    out.push((e3, e0));
                    out.push((e1, e2));
                }
            }
        }
        _ => {}
    }
}

pub(crate) fn field<Q: ExactScalar>(
    p: &Polytope<Q>,
    i: usize,
    x: Option<&[Q]>,
    grid: usize,
) -> Result<String, DrawError> {
    let eval = p.wachspress();
    let c = vertex_centroid(p);
    // the bounding box, exactly
    let mut lo = p.vertices()[0].clone();
    let mut hi = lo.clone();
    for v in p.vertices() {
        for k in 0..2 {
            if v[k] < lo[k] {
                lo[k] = v[k].clone();
            }
            if v[k] > hi[k] {
                hi[k] = v[k].clone();
            }
        }
    }
    let span = [hi[0].sub(&lo[0]), hi[1].sub(&lo[1])];
    let long = if span[0] >= span[1] {
        &span[0]
    } else {
        &span[1]
    };
    let h = long.div(&Q::from_i64(grid as i64));
    let cells = |s: &Q| -> usize {
        // ⌈s / h⌉, at most `grid`
        let r = s.div(&h).to_f64().ceil();
        (r.max(1.0) as usize).min(grid)
    };
    let (nx, ny) = (cells(&span[0]), cells(&span[1]));
    // values at the (nx + 1) × (ny + 1) corners, row by row from the bottom
    let mut val = vec![vec![0.0; nx + 1]; ny + 1];
    for (r, row) in val.iter_mut().enumerate() {
        for (k, cell) in row.iter_mut().enumerate() {
            let y = vec![
                lo[0].add(&h.mul(&Q::from_i64(k as i64))),
                lo[1].add(&h.mul(&Q::from_i64(r as i64))),
            ];
            let y = inside(p, &c, y);
            let b = eval.coordinates_f64(&y, &Options::default())?;
            *cell = b.coordinates[i];
        }
    }
    // picture: a panel of (nx, ny) cells of CELL pixels, the colour bar to its right
    let (left, top) = (50.0, TOP + 30.0);
    let (pw, ph) = (nx as f64 * CELL, ny as f64 * CELL);
    let width = left + pw + 160.0;
    let height = top + ph.max(300.0) + 60.0;
    let (lo_f, h_f) = (to_f64(&lo), h.to_f64());
    // world (u, v) ↦ pixel: the bottom-left corner of the grid at (left, top + ph)
    let frame = Frame {
        scale: CELL / h_f,
        x0: left - CELL / h_f * lo_f[0],
        y0: top + ph + CELL / h_f * lo_f[1],
    };
    let mut out = String::new();
    header(
        &mut out,
        width,
        height,
        "a heat map of one Wachspress coordinate over a polygon",
    );
    let _ = writeln!(
        out,
        "<text x=\"{}\" y=\"24\" font-size=\"16\">b_{i} over P{}</text>\n<text x=\"{}\" y=\"42\" font-size=\"11\" fill=\"#555555\">f64 path on a {nx} × {ny} grid; contours every 0.1 (marching squares)</text>",
        svg::num(left),
        x.map_or(String::new(), |x| format!(", x = {}", point_text(x))),
        svg::num(left)
    );
    let (verts, _) = polygon_cycle(p);
    let vf: Vec<Vec<f64>> = p.vertices().iter().map(|v| to_f64(v)).collect();
    let ring: Vec<(f64, f64)> = verts.iter().map(|&k| (vf[k][0], vf[k][1])).collect();
    let _ = writeln!(
        out,
        "<defs><clipPath id=\"inside-P\"><polygon points=\"{}\"/></clipPath></defs>",
        svg::points_attr(&frame, &ring)
    );
    let _ = writeln!(
        out,
        "<g id=\"field\" data-vertex=\"{i}\" {}>\n<g clip-path=\"url(#inside-P)\" shape-rendering=\"crispEdges\">",
        frame.attributes()
    );
    // cells, merged into runs of equal colour level along each row
    for r in 0..ny {
        let py = top + ph - (r + 1) as f64 * CELL;
        let mut k = 0;
        while k < nx {
            let level = |k: usize| {
                let m = (val[r][k] + val[r][k + 1] + val[r + 1][k] + val[r + 1][k + 1]) / 4.0;
                (m.clamp(0.0, 1.0) * LEVELS).round()
            };
            let l = level(k);
            let mut e = k + 1;
            while e < nx && level(e) == l {
                e += 1;
            }
            let _ = writeln!(
                out,
                "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>",
                svg::num(left + k as f64 * CELL),
                svg::num(py),
                svg::num((e - k) as f64 * CELL),
                svg::num(CELL),
                svg::colour(l / LEVELS)
            );
            k = e;
        }
    }
    out.push_str("</g>\n<g clip-path=\"url(#inside-P)\">\n");
    // contours
    for step in 1..10 {
        let level = f64::from(step) / 10.0;
        let mut segs = Vec::new();
        for r in 0..ny {
            for k in 0..nx {
                let px = |k: usize, r: usize| (left + k as f64 * CELL, top + ph - r as f64 * CELL);
                cell_segments(
                    [val[r][k], val[r][k + 1], val[r + 1][k + 1], val[r + 1][k]],
                    [px(k, r), px(k + 1, r), px(k + 1, r + 1), px(k, r + 1)],
                    level,
                    &mut segs,
                );
            }
        }
        if segs.is_empty() {
            continue;
        }
        let mut d = String::new();
        for (a, b) in segs {
            let _ = write!(
                d,
                "M{} {}L{} {}",
                svg::num(a.0),
                svg::num(a.1),
                svg::num(b.0),
                svg::num(b.1)
            );
        }
        let (ink, width) = if step == 5 {
            ("black", 1.4)
        } else {
            ("#222222", 0.7)
        };
        let _ = writeln!(
            out,
            "<path class=\"contour\" data-level=\"{}\" d=\"{d}\" fill=\"none\" stroke=\"{ink}\" stroke-width=\"{width}\" stroke-opacity=\"0.75\" stroke-linecap=\"round\"/>",
            svg::num(level)
        );
    }
    out.push_str("</g>\n");
    let _ = writeln!(
        out,
        "<polygon id=\"P\" points=\"{}\" fill=\"none\" stroke=\"black\" stroke-width=\"2\" stroke-linejoin=\"round\"/>",
        svg::points_attr(&frame, &ring)
    );
    let cf = {
        let n = ring.len().max(1) as f64;
        ring.iter()
            .fold((0.0, 0.0), |(a, b), &(u, v)| (a + u / n, b + v / n))
    };
    for (k, v) in vf.iter().enumerate() {
        let (a, b) = frame.map(v[0], v[1]);
        let (r, fill) = if k == i {
            (6.0, "#d62728")
        } else {
            (3.0, "black")
        };
        let _ = writeln!(
            out,
            "<circle class=\"vertex\" data-vertex=\"{k}\" cx=\"{}\" cy=\"{}\" r=\"{r}\" fill=\"{fill}\" stroke=\"white\" stroke-width=\"1\"/>",
            svg::num(a),
            svg::num(b)
        );
        if k == i || vf.len() <= super::MAX_LABELLED {
            let (lx, ly) =
                super::outward(&frame, cf, (v[0], v[1]), if k == i { 22.0 } else { 14.0 });
            let text = if k == i {
                format!("v{k} (b = 1)")
            } else {
                format!("v{k}")
            };
            svg::label(&mut out, lx, ly, 12.0, "vertex-label", &text);
        }
    }
    if let Some(x) = x {
        let xf = to_f64(x);
        let (a, b) = frame.map(xf[0], xf[1]);
        let _ = writeln!(
            out,
            "<circle id=\"x\" cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"white\" stroke=\"black\" stroke-width=\"1.5\"/>",
            svg::num(a),
            svg::num(b)
        );
        svg::label(&mut out, a + 10.0, b - 9.0, 13.0, "point-label", "x");
    }
    out.push_str("</g>\n");
    // colour bar
    let (bx, by, bh) = (left + pw + 60.0, top, 260.0);
    out.push_str("<g id=\"colour-bar\">\n");
    for s in 0..64 {
        let t = f64::from(s) / 64.0;
        let _ = writeln!(
            out,
            "<rect x=\"{}\" y=\"{}\" width=\"18\" height=\"{}\" fill=\"{}\"/>",
            svg::num(bx),
            svg::num(by + bh - (t + 1.0 / 64.0) * bh),
            svg::num(bh / 64.0 + 1.0),
            svg::colour(t + 0.5 / 64.0)
        );
    }
    for step in 0..=10 {
        let t = f64::from(step) / 10.0;
        let y = by + bh - t * bh;
        let _ = writeln!(
            out,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\" stroke-width=\"0.8\"/><text x=\"{}\" y=\"{}\" font-size=\"11\" dominant-baseline=\"central\">{}</text>",
            svg::num(bx + 18.0),
            svg::num(y),
            svg::num(bx + 23.0),
            svg::num(y),
            svg::num(bx + 27.0),
            svg::num(y),
            svg::num(t)
        );
    }
    let _ = writeln!(
        out,
        "<rect x=\"{}\" y=\"{}\" width=\"18\" height=\"{}\" fill=\"none\" stroke=\"black\" stroke-width=\"0.8\"/>\n<text x=\"{}\" y=\"{}\" font-size=\"12\">b_{i}</text>\n</g>",
        svg::num(bx),
        svg::num(by),
        svg::num(bh),
        svg::num(bx),
        svg::num(by + bh + 20.0)
    );
    svg::scale_bar(&mut out, &frame, left, height - 14.0, pw.max(120.0));
    out.push_str("</svg>\n");
    Ok(out)
}
