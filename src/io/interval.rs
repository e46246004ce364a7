//! The writers of `coords --interval`, `dual --interval` and `cone --interval`: certified
//! enclosures `[lo, hi]` per number (the last two at the end of the file).
//!
//! JSON: each point is the `--f64` object of [`crate::io::report::coords_entry`] with the
//! midpoints of the enclosures as its numbers (`weights`, `coordinates`, …), followed by
//! `"weight_intervals"`, `"intervals"` (the coordinates), `"ray_intervals"` (with rays),
//! `"gradient_intervals"` (with `--gradient`; `null` where the point has none),
//! `"max_width"` (the widest coordinate or ray-coordinate enclosure) and `"exact"` (`true`
//! when `--interval=exact-fallback` evaluated the point exactly). Each enclosure is
//! `[lo, hi]` with JSON numbers, `lo ≤ exact ≤ hi`; an unbounded side is `null`.
//!
//! Text: one line per point, `location [lo,hi]… [rays [lo,hi]…] [gradients
//! [lo,hi],…] width W [exact]`, numbers as `--f64` prints them (`inf` when unbounded).

use super::points::Reported;
use super::print::text_vec;
use super::print::Print;
use super::report::{self, CoordsFormat};
use super::Kind;
use crate::cone::{Cone, VectorCoordinates};
use crate::coordinates::Location;
use crate::dual::DualValues;
use crate::polytope::Polytope;
use crate::scalar::{Interval, Rational};
use serde_json::Value;

/// The `#` line that the text output of `coords --interval` adds after the `coords` header.
pub fn coords_interval_note(f: CoordsFormat) -> &'static str {
    if f.json {
        ""
    } else {
        "# --interval: every number is an enclosure [lo,hi] with lo <= exact <= hi; `width` is the widest coordinate enclosure; `exact` marks a point evaluated exactly (--interval=exact-fallback)\n"
    }
}

/// A bound as JSON: a number, `null` when infinite.
fn json_bound(x: f64) -> Value {
    x.json()
}

/// `[lo, hi]` as a JSON array.
fn json_interval(i: &Interval) -> Value {
    Value::Array(vec![json_bound(i.lo()), json_bound(i.hi())])
}

fn json_intervals(v: &[Interval]) -> Value {
    Value::Array(v.iter().map(json_interval).collect())
}

fn write_interval(out: &mut String, i: &Interval) {
    out.push('[');
    i.lo().write_text(out);
    out.push(',');
    i.hi().write_text(out);
    out.push(']');
}

fn write_intervals(out: &mut String, v: &[Interval], sep: &str) {
    for (k, i) in v.iter().enumerate() {
        if k > 0 {
            out.push_str(sep);
        }
        write_interval(out, i);
    }
}

/// The midpoints of reported enclosures ([`Interval::mid`]).
fn midpoints(r: &Reported<Interval>) -> Reported<f64> {
    let m = |v: &Vec<Interval>| v.iter().map(Interval::mid).collect::<Vec<f64>>();
    Reported {
        weights: m(&r.weights),
        coordinates: m(&r.coordinates),
        ray_weights: m(&r.ray_weights),
        ray_coordinates: m(&r.ray_coordinates),
        gradients: r.gradients.as_ref().map(|g| g.iter().map(m).collect()),
    }
}

/// One point of `coords --interval` (without separator): see the module documentation.
/// `max_width` is [`crate::coordinates::Coordinates::max_width`], `exact` whether the
/// point was evaluated exactly.
pub fn coords_interval_entry(
    f: CoordsFormat,
    x: &[Rational],
    location: Location,
    r: &Reported<Interval>,
    with_rays: bool,
    max_width: f64,
    exact: bool,
) -> String {
    if f.json {
        let mut s = report::coords_entry::<f64>(f, x, location, &midpoints(r), with_rays);
        s.pop(); // the closing brace
        s.push_str(&format!(
            ", \"weight_intervals\": {}, \"intervals\": {}",
            json_intervals(&r.weights),
            json_intervals(&r.coordinates)
        ));
        if with_rays {
            s.push_str(&format!(
                ", \"ray_intervals\": {}",
                json_intervals(&r.ray_coordinates)
            ));
        }
        if f.gradient {
            let g = match &r.gradients {
                Some(g) => Value::Array(g.iter().map(|v| json_intervals(v)).collect()),
                None => Value::Null,
            };
            s.push_str(&format!(", \"gradient_intervals\": {g}"));
        }
        s.push_str(&format!(
            ", \"max_width\": {}, \"exact\": {exact}}}",
            json_bound(max_width)
        ));
        s
    } else {
        let mut s = String::with_capacity(128);
        s.push_str(location.name());
        s.push(' ');
        write_intervals(&mut s, &r.coordinates, " ");
        if with_rays {
            s.push_str(" rays ");
            write_intervals(&mut s, &r.ray_coordinates, " ");
        }
        if f.gradient {
            match &r.gradients {
                Some(g) => {
                    s.push_str(" gradients ");
                    for (k, v) in g.iter().enumerate() {
                        if k > 0 {
                            s.push(' ');
                        }
                        write_intervals(&mut s, v, ",");
                    }
                }
                None => s.push_str(" gradients none"),
            }
        }
        s.push_str(" width ");
        max_width.write_text(&mut s);
        if exact {
            s.push_str(" exact");
        }
        s.push('\n');
        s
    }
}

/// The widest of the enclosures (`0` for none; `+∞` when one is unbounded).
fn widest<'a>(v: impl IntoIterator<Item = &'a Interval>) -> f64 {
    v.into_iter().map(Interval::width).fold(0.0, f64::max)
}

fn json_interval_mat(m: &[Vec<Interval>]) -> Value {
    Value::Array(m.iter().map(|v| json_intervals(v)).collect())
}

fn json_mids(v: &[Interval]) -> Value {
    Value::Array(v.iter().map(|i| json_bound(i.mid())).collect())
}

fn json_mid_mat(m: &[Vec<Interval>]) -> Value {
    Value::Array(m.iter().map(|v| json_mids(v)).collect())
}

/// `dual --interval` as text: a `#` header, then `dual_vertex f [lo,hi]…` (one per facet of
/// `P`), `vertex i weight [lo,hi] coordinate [lo,hi] area [lo,hi]…` (one per vertex),
/// `ray j weight [lo,hi] area [lo,hi]…` (one per ray), `volume [lo,hi]` and `width W` (the
/// widest coordinate enclosure), numbers as `--f64` prints them (`inf` when unbounded).
pub fn dual_interval_text(
    p: &Polytope<Rational>,
    x: &[Rational],
    dv: &DualValues<Interval>,
) -> String {
    let mut s = format!(
        "# polardual dual --interval: dimension {}, x = {}; the polar dual of P - x, every number an enclosure [lo,hi] with lo <= exact <= hi; `width` is the widest coordinate enclosure\n",
        p.dim(),
        text_vec(x, ",")
    );
    for (f, q) in dv.dual_vertices.iter().enumerate() {
        s.push_str(&format!("dual_vertex {f} "));
        write_intervals(&mut s, q, " ");
        s.push('\n');
    }
    let b = dv.coordinates();
    for (i, ((w, a), c)) in dv
        .pyramid_weights
        .iter()
        .zip(&dv.area_vectors)
        .zip(&b)
        .enumerate()
    {
        s.push_str(&format!("vertex {i} weight "));
        write_interval(&mut s, w);
        s.push_str(" coordinate ");
        write_interval(&mut s, c);
        s.push_str(" area ");
        write_intervals(&mut s, a, " ");
        s.push('\n');
    }
    for (j, (mu, a)) in dv.ray_weights.iter().zip(&dv.ray_area_vectors).enumerate() {
        s.push_str(&format!("ray {j} weight "));
        write_interval(&mut s, mu);
        s.push_str(" area ");
        write_intervals(&mut s, a, " ");
        s.push('\n');
    }
    s.push_str("volume ");
    write_interval(&mut s, &dv.volume);
    s.push_str("\nwidth ");
    widest(&b).write_text(&mut s);
    s.push('\n');
    s
}

/// `dual --out json --interval`: the fields of [`report::dual_json`], the exact ones
/// (`dimension`, `x`, `vertices`, `rays`, `origin_is_dual_vertex`) unchanged and the
/// numbers (`dual_vertices`, `pyramid_weights`, `area_vectors`, `ray_weights`,
/// `ray_area_vectors`, `volume`) as the midpoints of their enclosures, followed by the
/// enclosures `"dual_vertex_intervals"`, `"pyramid_weight_intervals"`,
/// `"area_vector_intervals"`, `"ray_weight_intervals"`, `"ray_area_vector_intervals"`,
/// `"volume_interval"`, `"coordinate_intervals"` and `"max_width"` (the widest coordinate
/// enclosure); each `[lo, hi]` with JSON numbers, `null` for an unbounded side.
pub fn dual_interval_json(
    p: &Polytope<Rational>,
    x: &[Rational],
    dv: &DualValues<Interval>,
) -> String {
    let b = dv.coordinates();
    let mut json = report::dual_json_common(p, x, dv.origin_is_dual_vertex);
    json.extend(
        [
            ("dual_vertices", json_mid_mat(&dv.dual_vertices)),
            ("pyramid_weights", json_mids(&dv.pyramid_weights)),
            ("area_vectors", json_mid_mat(&dv.area_vectors)),
            ("ray_weights", json_mids(&dv.ray_weights)),
            ("ray_area_vectors", json_mid_mat(&dv.ray_area_vectors)),
            ("volume", json_bound(dv.volume.mid())),
            (
                "dual_vertex_intervals",
                json_interval_mat(&dv.dual_vertices),
            ),
            (
                "pyramid_weight_intervals",
                json_intervals(&dv.pyramid_weights),
            ),
            ("area_vector_intervals", json_interval_mat(&dv.area_vectors)),
            ("ray_weight_intervals", json_intervals(&dv.ray_weights)),
            (
                "ray_area_vector_intervals",
                json_interval_mat(&dv.ray_area_vectors),
            ),
            ("volume_interval", json_interval(&dv.volume)),
            ("coordinate_intervals", json_intervals(&b)),
            ("max_width", json_bound(widest(&b))),
        ]
        .map(|(k, v)| (k.to_string(), v)),
    );
    format!("{:#}\n", Value::Object(json))
}

/// `cone --interval` as text: the lines of [`report::cone_text`] with `omega [lo,hi]` and
/// `mu [lo,hi]…`, then `width W` (the widest enclosure of `mu` and `omega`).
pub fn cone_interval_text(
    kind: Kind,
    cone: &Cone<Rational>,
    vc: &VectorCoordinates<Interval>,
) -> String {
    let mut s = report::cone_text_header(kind, cone);
    s.push_str("# --interval: every number is an enclosure [lo,hi] with lo <= exact <= hi; `width` is the widest of them\n");
    s.push_str(&format!("location {}\nomega ", vc.location.name()));
    write_interval(&mut s, &vc.omega);
    s.push_str("\nmu ");
    write_intervals(&mut s, &vc.mu, " ");
    s.push_str("\nwidth ");
    widest(vc.mu.iter().chain([&vc.omega])).write_text(&mut s);
    s.push('\n');
    s
}

/// `cone --json --interval`: the fields of [`report::cone_json`] (`mu` and `omega` as
/// midpoints), followed by `"mu_intervals"`, `"omega_interval"` and `"max_width"` (the
/// widest enclosure of `mu` and `omega`).
pub fn cone_interval_json(
    cone: &Cone<Rational>,
    v: &[Rational],
    vc: &VectorCoordinates<Interval>,
) -> String {
    let mut out = report::cone_json_common(cone, v, vc.location);
    out.extend(
        [
            ("mu", json_mids(&vc.mu)),
            ("omega", json_bound(vc.omega.mid())),
            ("mu_intervals", json_intervals(&vc.mu)),
            ("omega_interval", json_interval(&vc.omega)),
            (
                "max_width",
                json_bound(widest(vc.mu.iter().chain([&vc.omega]))),
            ),
        ]
        .map(|(k, v)| (k.to_string(), v)),
    );
    format!("{:#}\n", Value::Object(out))
}
