//! Golden files (`"format": "polardual-golden"`, version 1, `docs/GOLDEN.md` of polardual):
//! for every point, partition of unity, linear precision `Σ b_i v_i + Σ c_j r_j = x`,
//! non-negativity inside, weights proportional to coordinates, the reported location
//! recomputed from the facets, `δ_ij` at vertices, zero for redundant rows, and the
//! gradient identities (`Σ ∇b_i = 0`; without rays also `Σ v_i ⊗ ∇b_i = I`).
//!
//! Read with this crate's own JSON helpers and `num-rational`; nothing is shared with
//! polardual's reader.

pub use crate::coords::Location;
use crate::coords::{read_gradients, read_point_fields, PointFields};
use crate::json::{self, dot, show, show_vec, Malformed, Read};
use crate::{Kind, Outcome};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use serde_json::{Map, Value};

/// The format tag of a golden file.
pub const GOLDEN_FORMAT: &str = "polardual-golden";

/// The only version this checker reads.
pub const GOLDEN_VERSION: usize = 1;

/// One point of the golden file.
#[derive(Clone, Debug)]
pub struct Point {
    /// The point.
    pub x: Vec<BigRational>,
    /// Its written location.
    pub location: Location,
    /// Weights.
    pub weights: Vec<BigRational>,
    /// Coordinates.
    pub coordinates: Vec<BigRational>,
    /// Ray coefficients (empty without rays).
    pub ray_coordinates: Vec<BigRational>,
    /// Gradients, when given and not null.
    pub gradients: Option<Vec<Vec<BigRational>>>,
}

/// A golden file.
#[derive(Clone, Debug)]
pub struct Golden {
    /// `d`.
    pub dimension: usize,
    /// The reported vertex rows.
    pub vertices: Vec<Vec<BigRational>>,
    /// The reported ray rows.
    pub rays: Vec<Vec<BigRational>>,
    /// Indices of vertex rows that are not vertices.
    pub redundant_vertices: Vec<usize>,
    /// Indices of ray rows that are not extreme rays.
    pub redundant_rays: Vec<usize>,
    /// Facet rows `[b, a...]` meaning `a·y ≤ b`.
    pub facets: Vec<Vec<BigRational>>,
    /// `options.extend`.
    pub extend: bool,
    /// `options.gradient`.
    pub gradient: bool,
    /// The points.
    pub points: Vec<Point>,
}

fn boolean(v: &Value, path: &str) -> Read<bool> {
    v.as_bool()
        .ok_or_else(|| Malformed(format!("{path}: expected true or false")))
}

/// Reads the document (format and version already dispatched on by the caller, checked
/// again here).
///
/// # Errors
/// Wrong format or version, missing fields, wrong JSON types, bad numbers, an unknown
/// location.
pub fn read(o: &Map<String, Value>) -> Read<Golden> {
    let format = json::string(json::field(o, "format", "document")?, "format")?;
    if format != GOLDEN_FORMAT {
        return Err(Malformed(format!(
            "format {format:?} is not {GOLDEN_FORMAT:?}"
        )));
    }
    let version = json::index(json::field(o, "version", "document")?, "version")?;
    if version != GOLDEN_VERSION {
        return Err(Malformed(format!(
            "golden version {version}: this checker reads version {GOLDEN_VERSION}"
        )));
    }
    let p = json::object(json::field(o, "polytope", "document")?, "polytope")?;
    let dimension = json::index(
        json::field(p, "dimension", "polytope")?,
        "polytope.dimension",
    )?;
    let vertices =
        json::rational_rows(json::field(p, "vertices", "polytope")?, "polytope.vertices")?;
    let rays = json::rational_rows(json::field(p, "rays", "polytope")?, "polytope.rays")?;
    let redundant_vertices = json::index_vec(
        json::field(p, "redundant_vertices", "polytope")?,
        "polytope.redundant_vertices",
    )?;
    let redundant_rays = json::index_vec(
        json::field(p, "redundant_rays", "polytope")?,
        "polytope.redundant_rays",
    )?;
    let facets = json::rational_rows(json::field(p, "facets", "polytope")?, "polytope.facets")?;
    let opts = json::object(json::field(o, "options", "document")?, "options")?;
    let extend = boolean(json::field(opts, "extend", "options")?, "options.extend")?;
    let gradient = boolean(
        json::field(opts, "gradient", "options")?,
        "options.gradient",
    )?;
    let mut points = Vec::new();
    for (k, v) in json::array(json::field(o, "points", "document")?, "points")?
        .iter()
        .enumerate()
    {
        let path = format!("points[{k}]");
        let po = json::object(v, &path)?;
        let sub = |name: &str| format!("{path}.{name}");
        let PointFields {
            x,
            location,
            weights,
            coordinates,
        } = read_point_fields(po, &path)?;
        let ray_coordinates = match po.get("ray_coordinates") {
            None => Vec::new(),
            Some(v) => json::rational_vec(v, &sub("ray_coordinates"))?,
        };
        let gradients = read_gradients(po, &path)?;
        points.push(Point {
            x,
            location,
            weights,
            coordinates,
            ray_coordinates,
            gradients,
        });
    }
    Ok(Golden {
        dimension,
        vertices,
        rays,
        redundant_vertices,
        redundant_rays,
        facets,
        extend,
        gradient,
        points,
    })
}

/// Reads and checks.
///
/// # Errors
/// As in [`read`].
pub fn check(o: &Map<String, Value>) -> Read<Outcome> {
    let g = read(o)?;
    let (summary, failures) = verify(&g);
    Ok(Outcome {
        kind: Kind::Golden,
        summary,
        failures,
    })
}

/// Shapes of the polytope section; the first problem, if any.
fn shape_problem(g: &Golden) -> Option<String> {
    let d = g.dimension;
    if d == 0 {
        return Some("dimension 0".to_string());
    }
    if g.vertices.is_empty() {
        return Some("no vertices".to_string());
    }
    if let Some(k) = g.vertices.iter().position(|v| v.len() != d) {
        return Some(format!(
            "vertices[{k}] has length {}, not d = {d}",
            g.vertices[k].len()
        ));
    }
    if let Some(k) = g.rays.iter().position(|v| v.len() != d) {
        return Some(format!(
            "rays[{k}] has length {}, not d = {d}",
            g.rays[k].len()
        ));
    }
    if let Some(k) = g.facets.iter().position(|f| f.len() != d + 1) {
        return Some(format!(
            "facets[{k}] has length {}, not d + 1",
            g.facets[k].len()
        ));
    }
    if g.facets.is_empty() {
        return Some("no facets".to_string());
    }
    if let Some(&i) = g
        .redundant_vertices
        .iter()
        .find(|&&i| i >= g.vertices.len())
    {
        return Some(format!("redundant vertex row {i} out of range"));
    }
    if let Some(&j) = g.redundant_rays.iter().find(|&&j| j >= g.rays.len()) {
        return Some(format!("redundant ray row {j} out of range"));
    }
    None
}

/// All the checks: `(summary, failures)`.
pub fn verify(g: &Golden) -> (String, Vec<String>) {
    if let Some(p) = shape_problem(g) {
        return (String::new(), vec![p]);
    }
    let mut failures = Vec::new();
    let d = g.dimension;
    let nv = g.vertices.len();
    let nr = g.rays.len();
    let zero = BigRational::zero();
    let one = BigRational::one();
    // facets: every vertex row satisfies a·v ≤ b, every ray a·r ≤ 0
    for (k, f) in g.facets.iter().enumerate() {
        let (b, a) = (&f[0], &f[1..]);
        if let Some(i) = g.vertices.iter().position(|v| &dot(a, v) > b) {
            failures.push(format!("vertices[{i}] violates facets[{k}]"));
        }
        if let Some(j) = g.rays.iter().position(|r| dot(a, r) > zero) {
            failures.push(format!("rays[{j}] leaves facets[{k}]"));
        }
    }
    let mut counts = [0usize; 4];
    let mut gradients = 0usize;
    for (k, p) in g.points.iter().enumerate() {
        counts[p.location as usize] += 1;
        let at = format!("points[{k}] (x = {})", show_vec(&p.x));
        let mut fail = |m: String| failures.push(format!("{at}: {m}"));
        if p.x.len() != d
            || p.weights.len() != nv
            || p.coordinates.len() != nv
            || p.ray_coordinates.len() != nr
        {
            fail(format!(
                "lengths x {}, weights {}, coordinates {}, ray_coordinates {}; expected {d}, {nv}, {nv}, {nr}",
                p.x.len(),
                p.weights.len(),
                p.coordinates.len(),
                p.ray_coordinates.len()
            ));
            continue;
        }
        let b = &p.coordinates;
        let c = &p.ray_coordinates;
        // partition of unity
        let s: BigRational = b.iter().sum();
        if s != one {
            fail(format!("coordinates sum to {}, not 1", show(&s)));
        }
        // weights: b_i Σw = w_i
        let sw: BigRational = p.weights.iter().sum();
        if sw.is_zero() {
            fail("the weights sum to 0".to_string());
        } else if let Some(i) = (0..nv).find(|&i| &b[i] * &sw != p.weights[i]) {
            fail(format!("weights[{i}] / Σw is not coordinates[{i}]"));
        }
        // linear precision
        let rec: Vec<BigRational> = (0..d)
            .map(|t| {
                let a = (0..nv).fold(zero.clone(), |a, i| a + &b[i] * &g.vertices[i][t]);
                (0..nr).fold(a, |a, j| a + &c[j] * &g.rays[j][t])
            })
            .collect();
        if rec != p.x {
            fail(format!(
                "linear precision fails: Σ b_i v_i{} = {}",
                if nr > 0 { " + Σ c_j r_j" } else { "" },
                show_vec(&rec)
            ));
        }
        // location from the facets' slacks
        let slacks: Vec<BigRational> = g
            .facets
            .iter()
            .map(|f| &f[0] - dot(&f[1..], &p.x))
            .collect();
        let negative = slacks.iter().any(Signed::is_negative);
        let on = slacks.iter().any(Zero::is_zero);
        let vertex = (0..nv).find(|i| g.vertices[*i] == p.x && !g.redundant_vertices.contains(i));
        let actual = if negative {
            Location::Exterior
        } else if !on {
            Location::Interior
        } else if vertex.is_some() {
            Location::Vertex
        } else {
            Location::Boundary
        };
        if actual != p.location {
            fail(format!(
                "written as {:?} but the facets say {actual:?}",
                p.location
            ));
        }
        if p.location == Location::Exterior && !g.extend {
            fail("an exterior point but options.extend is false".to_string());
        }
        // non-negativity inside, δ_ij at a vertex
        if p.location != Location::Exterior {
            if let Some(i) = b.iter().position(Signed::is_negative) {
                fail(format!(
                    "coordinate b_{i} = {} < 0 at a point of P",
                    show(&b[i])
                ));
            }
            if let Some(j) = c.iter().position(Signed::is_negative) {
                fail(format!(
                    "ray coefficient c_{j} = {} < 0 at a point of P",
                    show(&c[j])
                ));
            }
        }
        if let (Location::Vertex, Some(v)) = (p.location, vertex) {
            if (0..nv).any(|i| b[i] != if i == v { one.clone() } else { zero.clone() }) {
                fail(format!("at vertex {v} the coordinates are not δ_{v}j"));
            }
        }
        // redundant rows
        for &i in &g.redundant_vertices {
            if !b[i].is_zero() {
                fail(format!(
                    "redundant vertex row {i} has coordinate {}",
                    show(&b[i])
                ));
            }
        }
        for &j in &g.redundant_rays {
            if !c[j].is_zero() {
                fail(format!(
                    "redundant ray row {j} has coefficient {}",
                    show(&c[j])
                ));
            }
        }
        // gradients
        let wants = g.gradient && matches!(p.location, Location::Interior | Location::Exterior);
        match (&p.gradients, wants) {
            (None, true) => fail("gradients missing at an interior or exterior point".to_string()),
            (Some(_), false) => fail("gradients given where none are defined".to_string()),
            (Some(gr), true) => {
                if gr.len() != nv || gr.iter().any(|r| r.len() != d) {
                    fail(format!("gradients must be {nv} rows of length {d}"));
                    continue;
                }
                gradients += 1;
                for t in 0..d {
                    let s: BigRational = gr.iter().map(|r| &r[t]).sum();
                    if !s.is_zero() {
                        fail(format!("Σ_i ∂b_i/∂x_{t} = {}, not 0", show(&s)));
                    }
                    if nr == 0 {
                        for u in 0..d {
                            let m: BigRational =
                                (0..nv).map(|i| &g.vertices[i][u] * &gr[i][t]).sum();
                            let want = if u == t { &one } else { &zero };
                            if &m != want {
                                fail(format!(
                                    "Σ_i v_i[{u}] ∂b_i/∂x_{t} = {}, not {}",
                                    show(&m),
                                    show(want)
                                ));
                            }
                        }
                    }
                }
            }
            (None, false) => {}
        }
    }
    let summary = format!(
        "golden file, dimension {d}, {nv} vertex rows, {nr} rays, {} facets: {} points ({} interior, {} boundary, {} vertex, {} exterior); partition of unity, linear precision, non-negativity inside, weights ∝ coordinates, locations against the facets{}",
        g.facets.len(),
        g.points.len(),
        counts[0],
        counts[1],
        counts[2],
        counts[3],
        if gradients > 0 {
            format!(", gradient identities at {gradients} points")
        } else {
            String::new()
        }
    );
    (summary, failures)
}

#[cfg(test)]
mod tests {
    use crate::check_str;

    // The triangle (0,0), (2,0), (0,2) at (1/2, 1/2): barycentric (1/2, 1/4, 1/4) (hand:
    // λ_1 = x/2, λ_2 = y/2); on the edge y = 0 at (1, 0): (1/2, 1/2, 0); gradients of the
    // affine λ: (-1/2,-1/2), (1/2,0), (0,1/2).
    const TRIANGLE: &str = r#"{"format": "polardual-golden", "version": 1, "polardual": "x",
      "provenance": {"input": "", "points": "", "notes": []},
      "polytope": {"dimension": 2, "vertices": [["0","0"],["2","0"],["0","2"]], "rays": [],
        "redundant_vertices": [], "redundant_rays": [],
        "facets": [["0","-1","0"],["0","0","-1"],["2","1","1"]]},
      "options": {"extend": false, "gradient": true},
      "points": [
        {"x": ["1/2","1/2"], "location": "interior", "weights": ["2","1","1"], "coordinates": ["1/2","1/4","1/4"],
         "gradients": [["-1/2","-1/2"],["1/2","0"],["0","1/2"]]},
        {"x": ["1","0"], "location": "boundary", "weights": ["1","1","0"], "coordinates": ["1/2","1/2","0"], "gradients": null},
        {"x": ["2","0"], "location": "vertex", "weights": ["0","1","0"], "coordinates": ["0","1","0"], "gradients": null}
      ]}"#;

    #[test]
    fn a_correct_golden_checks_out() {
        let o = check_str(TRIANGLE).unwrap();
        assert!(o.ok(), "{:?}", o.failures);
        assert_eq!(o.kind, crate::Kind::Golden);
        assert!(o
            .summary
            .contains("3 points (1 interior, 1 boundary, 1 vertex, 0 exterior)"));
    }

    #[test]
    fn each_broken_identity_is_reported() {
        let cases = [
            // partition of unity (and weights)
            (
                r#""coordinates": ["1/2","1/4","1/4"]"#,
                r#""coordinates": ["1/2","1/4","1/2"]"#,
                "sum to 5/4",
            ),
            // linear precision: sum 1 but the wrong point
            (
                r#""weights": ["2","1","1"], "coordinates": ["1/2","1/4","1/4"]"#,
                r#""weights": ["2","2","0"], "coordinates": ["1/2","1/2","0"]"#,
                "linear precision",
            ),
            // location
            (
                r#""location": "interior""#,
                r#""location": "boundary""#,
                "the facets say Interior",
            ),
            // gradients
            (r#"["0","1/2"]]"#, r#"["0","1"]]"#, "not 0"),
            // a vertex that is not δ (still summing to 1 and reproducing x: impossible, so
            // break the vertex's location instead)
            (
                r#""x": ["2","0"], "location": "vertex""#,
                r#""x": ["2","0"], "location": "boundary""#,
                "the facets say Vertex",
            ),
        ];
        for (from, to, want) in cases {
            assert_eq!(TRIANGLE.matches(from).count(), 1, "{from}");
            let o = check_str(&TRIANGLE.replacen(from, to, 1)).unwrap();
            assert!(!o.ok(), "{to}");
            assert!(
                o.failures.iter().any(|f| f.contains(want)),
                "{want}: {:?}",
                o.failures
            );
        }
        // negative coordinates at a point of P: (1, 0) written with b = (1, 0, ... ) impossible
        // without breaking linear precision; a negative one is caught by its sign check
        let neg = TRIANGLE.replacen(
            r#""weights": ["1","1","0"], "coordinates": ["1/2","1/2","0"]"#,
            r#""weights": ["-1/2","1/2","1"], "coordinates": ["-1/2","1/2","1"]"#,
            1,
        );
        let o = check_str(&neg).unwrap();
        assert!(
            o.failures.iter().any(|f| f.contains("< 0 at a point of P")),
            "{:?}",
            o.failures
        );
    }

    #[test]
    fn a_wrong_version_or_a_json_number_is_malformed() {
        assert!(check_str(&TRIANGLE.replacen(r#""version": 1"#, r#""version": 2"#, 1)).is_err());
        assert!(
            check_str(&TRIANGLE.replacen(r#"["2","0"],["0","2"]"#, r#"[2,0],["0","2"]"#, 1))
                .is_err()
        );
    }
}
