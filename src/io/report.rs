//! The writers of the command line's results: everything `polardual hull`, `dual`,
//! `coords`, `cone` and `verify` print, as text or JSON (DESIGN.md, "Command line"), built
//! here so that the front end only parses flags, calls the library and hands the results
//! to one of these functions. Numbers are printed by [`Print`].
//!
//! Every function returns the text to print; none writes anything itself.

use super::points::{InputOrder, Reported};
use super::print::write_ratio_vec;
use super::print::{json_exact_vec, json_mat, json_vec, text_vec, write_text_vec, Print};
use super::Kind;
use crate::cone::{Cone, VectorCoordinates};
use crate::coordinates::Location;
use crate::dual::PolarDual;
use crate::polytope::{Generator, Polytope, PolytopeError};
use crate::scalar::Rational;
use crate::wachspress::Ratio128;
use serde_json::Value;

/// `hull --out json`: [`super::write_json_within`] pretty-printed, with a final newline
/// (refused when the face lattice needs more than `max_work` units).
pub fn hull_json(p: &Polytope<Rational>, max_work: u64) -> Result<String, PolytopeError> {
    Ok(format!("{:#}\n", super::write_json_within(p, max_work)?))
}

/// `dual --out ext`: the vertices of the dual polytope itself (one per facet of `P`, and
/// the origin when `P` is unbounded) in cdd `.ext` format.
pub fn dual_ext(pd: &PolarDual<Rational>) -> String {
    let rows: Vec<Generator<Rational>> = pd
        .dual
        .vertices()
        .iter()
        .cloned()
        .map(Generator::Point)
        .collect();
    super::write_ext_rows(pd.dim, &rows)
}

/// `dual --out json`: `dimension`, the point `x`, the vertices and rays of `P`, the dual
/// vertices (one per facet of `P`), whether the origin is a dual vertex, the pyramid
/// weights and area vectors (one per vertex), the ray weights and ray area vectors (one
/// per ray) and the dual volume; pretty-printed, keys sorted, with a final newline.
pub fn dual_json(p: &Polytope<Rational>, x: &[Rational], pd: &PolarDual<Rational>) -> String {
    let mut json = dual_json_common(p, x, pd.origin_vertex.is_some());
    json.extend(
        [
            ("dual_vertices", json_mat(&pd.dual_vertices)),
            ("pyramid_weights", json_vec(&pd.pyramid_weights)),
            ("area_vectors", json_mat(&pd.area_vectors)),
            ("ray_weights", json_vec(&pd.ray_weights)),
            ("ray_area_vectors", json_mat(&pd.ray_area_vectors)),
            ("volume", pd.volume.json()),
        ]
        .map(|(k, v)| (k.to_string(), v)),
    );
    format!("{:#}\n", serde_json::Value::Object(json))
}

/// The fields of [`dual_json`] that are exact in every output of `dual` (also
/// `dual --out json --interval`): `dimension`, `x`, `vertices`, `rays`,
/// `origin_is_dual_vertex`.
pub(super) fn dual_json_common(
    p: &Polytope<Rational>,
    x: &[Rational],
    origin_is_dual_vertex: bool,
) -> serde_json::Map<String, serde_json::Value> {
    [
        ("dimension", serde_json::json!(p.dim())),
        ("x", json_vec(x)),
        ("vertices", json_mat(p.vertices())),
        ("rays", json_mat(p.rays())),
        ("origin_is_dual_vertex", origin_is_dual_vertex.into()),
    ]
    .map(|(k, v)| (k.to_string(), v))
    .into_iter()
    .collect()
}

/// `cone --json`: `{"dimension", "rays", "vector", "location", "mu", "omega",
/// "redundant"}` (`Σ mu_j rays_j = omega · vector`), pretty-printed, with a final newline.
pub fn cone_json(
    cone: &Cone<Rational>,
    v: &[Rational],
    vc: &VectorCoordinates<Rational>,
) -> String {
    let mut out = cone_json_common(cone, v, vc.location);
    out.insert("mu".into(), json_vec(&vc.mu));
    out.insert("omega".into(), vc.omega.json());
    format!("{:#}\n", serde_json::Value::Object(out))
}

/// The fields of [`cone_json`] that are exact in every output of `cone` (also
/// `cone --json --interval`): `dimension`, `rays`, `vector`, `location`, `redundant`.
pub(super) fn cone_json_common(
    cone: &Cone<Rational>,
    v: &[Rational],
    location: crate::coordinates::Location,
) -> serde_json::Map<String, serde_json::Value> {
    [
        ("dimension", serde_json::json!(cone.dim())),
        ("rays", json_mat(cone.rays())),
        ("vector", json_vec(v)),
        ("location", location.name().into()),
        ("redundant", serde_json::json!(cone.redundant())),
    ]
    .map(|(k, v)| (k.to_string(), v))
    .into_iter()
    .collect()
}

/// `cone` as text: a `#` header (what the `mu` are, per input ray row for a V-input `kind`
/// or per extreme ray for an H-input; the rays that are not extreme), one `ray j r…` line
/// per ray, then `location`, `omega` and `mu` lines.
pub fn cone_text(kind: Kind, cone: &Cone<Rational>, vc: &VectorCoordinates<Rational>) -> String {
    let mut s = cone_text_header(kind, cone);
    s.push_str(&format!(
        "location {}\nomega {}\nmu {}\n",
        vc.location.name(),
        vc.omega.text(),
        text_vec(&vc.mu, " ")
    ));
    s
}

/// The lines of [`cone_text`] before `location`: the `#` header and the `ray` lines.
pub fn cone_text_header(kind: Kind, cone: &Cone<Rational>) -> String {
    let mut s = format!(
        "# polardual cone: dimension {}; sum of mu_j r_j = omega v, one mu per {}\n",
        cone.dim(),
        match kind {
            Kind::V => "input ray row",
            Kind::H => "extreme ray (hull order)",
        }
    );
    let redundant = cone.redundant();
    if !redundant.is_empty() {
        s.push_str(&format!(
            "# rays that are not extreme (mu 0): {}\n",
            joined(&redundant)
        ));
    }
    for (j, r) in cone.rays().iter().enumerate() {
        s.push_str(&format!("ray {j} {}\n", text_vec(r, " ")));
    }
    s
}

fn joined(v: &[usize]) -> String {
    v.iter().map(usize::to_string).collect::<Vec<_>>().join(" ")
}

/// What the `coords` writers print besides the coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CoordsFormat {
    /// JSON instead of text lines.
    pub json: bool,
    /// The gradients were asked for (`--gradient`).
    pub gradient: bool,
}

/// The header of `coords`: JSON up to `"points": [` (`dimension`, `vertices`, `rays` when
/// there are any, `redundant`), or `#` comment lines for text saying what each column is.
/// Exact values are printed as `T` ([`Print::of`]).
pub fn coords_header<T: Print>(f: CoordsFormat, d: usize, order: &InputOrder<Rational>) -> String {
    if f.json {
        let vertices: Vec<Value> = order
            .vertices()
            .iter()
            .map(|v| json_exact_vec::<T>(v))
            .collect();
        let mut s = format!(
            "{{\n  \"dimension\": {d},\n  \"vertices\": {},\n",
            Value::Array(vertices)
        );
        if !order.rays().is_empty() {
            let rays: Vec<Value> = order
                .rays()
                .iter()
                .map(|v| json_exact_vec::<T>(v))
                .collect();
            s.push_str(&format!("  \"rays\": {},\n", Value::Array(rays)));
        }
        s.push_str(&format!(
            "  \"redundant\": {},\n  \"points\": [",
            serde_json::json!(order.redundant())
        ));
        s
    } else {
        let who = match order.vertex_rows() {
            Some(rows) => format!("input point rows {}", joined(rows)),
            None => format!("the {} vertices in hull order", order.vertices().len()),
        };
        let mut s = format!(
            "# polardual coords: dimension {d}; per point: location, then one coordinate for each of {who}"
        );
        if !order.rays().is_empty() {
            s.push_str(
                ", then `rays` and one coefficient per input ray row (sum of coordinate times vertex plus coefficient times ray = the point)",
            );
        }
        if f.gradient {
            s.push_str(", then `gradients` and one comma-separated gradient per coordinate");
        }
        s.push('\n');
        if !order.redundant().is_empty() {
            s.push_str(&format!(
                "# redundant input rows (coordinate 0): {}\n",
                joined(order.redundant())
            ));
        }
        s
    }
}

/// The separator before the `first` or a later point of `coords`: JSON entries are
/// indented and comma-separated inside `"points": [`; text lines need none.
pub fn coords_separator(f: CoordsFormat, first: bool) -> &'static str {
    match (f.json, first) {
        (true, true) => "\n    ",
        (true, false) => ",\n    ",
        (false, _) => "",
    }
}

/// One point of `coords`: a JSON object `{"x", "location", "weights", "coordinates",
/// "ray_weights"?, "ray_coordinates"?, "gradients"?}` (without separator), or a text line
/// `location b… [rays c…] [gradients g,…]`.
pub fn coords_entry<T: Print>(
    f: CoordsFormat,
    x: &[Rational],
    location: Location,
    r: &Reported<T>,
    with_rays: bool,
) -> String {
    if f.json {
        let mut s = format!(
            "{{\"x\": {}, \"location\": \"{}\", \"weights\": {}, \"coordinates\": {}",
            json_exact_vec::<T>(x),
            location.name(),
            json_vec(&r.weights),
            json_vec(&r.coordinates)
        );
        if with_rays {
            s.push_str(&format!(
                ", \"ray_weights\": {}, \"ray_coordinates\": {}",
                json_vec(&r.ray_weights),
                json_vec(&r.ray_coordinates)
            ));
        }
        if f.gradient {
            let g = match &r.gradients {
                Some(g) => json_mat(g),
                None => Value::Null,
            };
            s.push_str(&format!(", \"gradients\": {g}"));
        }
        s.push('}');
        s
    } else {
        // one String for the line, every number appended to it
        let mut s = String::with_capacity(64);
        s.push_str(location.name());
        s.push(' ');
        write_text_vec(&mut s, &r.coordinates, " ");
        if with_rays {
            s.push_str(" rays ");
            write_text_vec(&mut s, &r.ray_coordinates, " ");
        }
        if f.gradient {
            match &r.gradients {
                Some(g) => {
                    s.push_str(" gradients ");
                    for (i, v) in g.iter().enumerate() {
                        if i > 0 {
                            s.push(' ');
                        }
                        write_text_vec(&mut s, v, ",");
                    }
                }
                None => s.push_str(" gradients none"),
            }
        }
        s.push('\n');
        s
    }
}

/// [`coords_entry`] in text form without rays and gradients for an interior point whose
/// coordinates are fractions of machine integers ([`Ratio128`], reported in input order,
/// from [`Wachspress::coordinates_ratios`](crate::wachspress::Wachspress::coordinates_ratios)):
/// the same line, without building a rational.
pub fn coords_ratio_entry(coordinates: &[Ratio128]) -> String {
    // about 40 characters per coordinate of small-integer 3D data: one allocation
    let mut s = String::with_capacity(16 + 48 * coordinates.len());
    s.push_str(Location::Interior.name());
    s.push(' ');
    write_ratio_vec(&mut s, coordinates, " ");
    s.push('\n');
    s
}

/// The end of a complete `coords` output: JSON closes `points` and the document.
pub fn coords_footer(f: CoordsFormat) -> &'static str {
    if f.json {
        "\n  ]\n}\n"
    } else {
        ""
    }
}

/// The end of a `coords --points` output cut short by a bad point after `n` good ones:
/// text gets a last `# incomplete:` line; JSON closes the `points` array and adds an
/// `"incomplete"` object (`points_written`, `line` of PTS, `error`), so the document
/// stays valid JSON and says that it is not complete.
pub fn coords_incomplete(f: CoordsFormat, n: u64, line: Option<usize>, msg: &str) -> String {
    if f.json {
        let obj = serde_json::json!({ "points_written": n, "line": line, "error": msg });
        format!("\n  ],\n  \"incomplete\": {obj}\n}}\n")
    } else {
        let at = line.map_or_else(String::new, |l| format!(" at line {l} of the points"));
        format!("# incomplete: output stopped{at} ({n} points written above): {msg}\n")
    }
}

/// One identity check as the `verify` writers see it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CheckLine<'a> {
    /// The stable identifier.
    pub identity: &'a str,
    /// Whether it holds.
    pub holds: bool,
    /// On failure, the counterexample in words.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detail: Option<&'a str>,
}

/// One case of the `verify` report as its writers see it (`polardual::check::CaseReport`
/// provides one through `CaseReport::line`; `io` sits below `check` and does not import
/// it).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CaseLine<'a> {
    /// The case name.
    pub name: &'a str,
    /// The ambient dimension.
    pub dimension: usize,
    /// The number of vertices.
    pub vertices: usize,
    /// The number of extreme rays.
    pub rays: usize,
    /// The number of facets.
    pub facets: usize,
    /// The f-vector.
    pub f_vector: &'a [usize],
    /// The checks, in order.
    pub checks: Vec<CheckLine<'a>>,
}

impl CaseLine<'_> {
    fn passed(&self) -> usize {
        self.checks.iter().filter(|c| c.holds).count()
    }
    fn failed(&self) -> usize {
        self.checks.len() - self.passed()
    }
}

/// The totals of a `verify` report: `(checks, failed)`.
pub fn verify_totals(cases: &[CaseLine<'_>]) -> (usize, usize) {
    (
        cases.iter().map(|c| c.checks.len()).sum(),
        cases.iter().map(CaseLine::failed).sum(),
    )
}

/// `verify --json`: `{"cases": [{"name", "dimension", "checks": [{"identity", "holds",
/// "detail"?}]}], "summary": {"cases", "checks", "failed"}}`, pretty-printed, keys
/// sorted, with a final newline.
pub fn verify_json(cases: &[CaseLine<'_>]) -> String {
    let (checks, failed) = verify_totals(cases);
    let list: Vec<Value> = cases
        .iter()
        .map(|r| {
            serde_json::json!({
                "name": r.name,
                "dimension": r.dimension,
                "checks": r.checks,
            })
        })
        .collect();
    let doc = serde_json::json!({
        "cases": list,
        "summary": {"cases": cases.len(), "checks": checks, "failed": failed},
    });
    format!("{doc:#}\n")
}

/// The human-readable `verify` table: one row per case (name, dimension, vertices, rays,
/// facets, f-vector, checks passed, `OK`/`FAIL`), failures listed under their case, and a
/// summary line.
pub fn verify_table(cases: &[CaseLine<'_>]) -> String {
    let (checks, failed) = verify_totals(cases);
    let fv = |r: &CaseLine<'_>| {
        let parts: Vec<String> = r.f_vector.iter().map(usize::to_string).collect();
        format!("({})", parts.join(", "))
    };
    let w = cases.iter().map(|r| r.name.len()).max().unwrap_or(4).max(4);
    let wf = cases.iter().map(|r| fv(r).len()).max().unwrap_or(8).max(8);
    let mut s = format!(
        "{:<w$}  {:>3}  {:>5}  {:>4}  {:>6}  {:<wf$}  {:>7}  result\n",
        "case", "dim", "verts", "rays", "facets", "f-vector", "checks"
    );
    let failed_cases = cases.iter().filter(|r| r.failed() > 0).count();
    for r in cases {
        s.push_str(&format!(
            "{:<w$}  {:>3}  {:>5}  {:>4}  {:>6}  {:<wf$}  {:>7}  {}\n",
            r.name,
            r.dimension,
            r.vertices,
            r.rays,
            r.facets,
            fv(r),
            format!("{}/{}", r.passed(), r.checks.len()),
            if r.failed() == 0 { "OK" } else { "FAIL" }
        ));
        for c in r.checks.iter().filter(|c| !c.holds) {
            s.push_str(&format!(
                "    FAIL {}: {}\n",
                c.identity,
                c.detail.unwrap_or("")
            ));
        }
    }
    s.push_str(&format!(
        "summary: {} cases, {} checks, {} failed ({} cases failing)\n",
        cases.len(),
        checks,
        failed,
        failed_cases
    ));
    s
}
