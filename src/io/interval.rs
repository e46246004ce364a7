//! The writers of `coords --interval`: certified enclosures `[lo, hi]` per number.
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
use super::print::Print;
use super::report::{self, CoordsFormat};
use crate::coordinates::Location;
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
