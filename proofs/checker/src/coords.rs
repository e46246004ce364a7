//! `polardual coords --json` output: partition of unity, linear precision (with rays),
//! weights proportional to coordinates, signs by location, redundant rows, gradients.

use crate::json::{self, show, show_vec, Read};
use crate::{Kind, Outcome};
use num_rational::BigRational;
use num_traits::{One, Zero};
use serde_json::{Map, Value};
use std::collections::HashSet;

/// Where the point lies, as reported.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// In the interior of P.
    Interior,
    /// On the boundary, not a vertex.
    Boundary,
    /// At a vertex.
    Vertex,
    /// Outside P (the exterior extension).
    Exterior,
}

/// One evaluated point.
#[derive(Clone, Debug)]
pub struct Point {
    /// The point.
    pub x: Vec<BigRational>,
    /// Its reported location.
    pub location: Location,
    /// Weights `w_i`, one per reported vertex.
    pub weights: Vec<BigRational>,
    /// Coordinates `b_i`, one per reported vertex.
    pub coordinates: Vec<BigRational>,
    /// Ray weights `ρ_j`, one per reported ray (when the input has rays).
    pub ray_weights: Option<Vec<BigRational>>,
    /// Normalized ray coefficients `c_j = ρ_j / Σw`, when reported.
    pub ray_coordinates: Option<Vec<BigRational>>,
    /// Gradients `∇b_i`, when present and not null.
    pub gradients: Option<Vec<Vec<BigRational>>>,
}

/// A whole `coords --json` document.
#[derive(Clone, Debug)]
pub struct Coords {
    /// `d`.
    pub dimension: usize,
    /// The reported vertices.
    pub vertices: Vec<Vec<BigRational>>,
    /// The reported rays (empty when bounded).
    pub rays: Vec<Vec<BigRational>>,
    /// Input rows that are not vertices (or not extreme rays).
    pub redundant: Vec<usize>,
    /// The points.
    pub points: Vec<Point>,
}

/// The fields a point has both in a `coords --json` document and in a golden file, read
/// in this order with the same paths in the messages.
pub(crate) struct PointFields {
    /// `x`.
    pub x: Vec<BigRational>,
    /// `location`.
    pub location: Location,
    /// `weights`.
    pub weights: Vec<BigRational>,
    /// `coordinates`.
    pub coordinates: Vec<BigRational>,
}

/// Reads `x`, `location`, `weights` and `coordinates` of the point object `po` at `path`
/// (`points[k]`).
///
/// # Errors
/// A missing field, a wrong JSON type, a bad number, an unknown location.
pub(crate) fn read_point_fields(po: &Map<String, Value>, path: &str) -> Read<PointFields> {
    let sub = |name: &str| format!("{path}.{name}");
    let x = json::rational_vec(json::field(po, "x", path)?, &sub("x"))?;
    let loc = json::string(json::field(po, "location", path)?, &sub("location"))?;
    let location = match loc {
        "interior" => Location::Interior,
        "boundary" => Location::Boundary,
        "vertex" => Location::Vertex,
        "exterior" => Location::Exterior,
        other => {
            return Err(json::Malformed(format!(
                "{path}.location: {other:?} is not interior, boundary, vertex or exterior"
            )))
        }
    };
    let weights = json::rational_vec(json::field(po, "weights", path)?, &sub("weights"))?;
    let coordinates =
        json::rational_vec(json::field(po, "coordinates", path)?, &sub("coordinates"))?;
    Ok(PointFields {
        x,
        location,
        weights,
        coordinates,
    })
}

/// Reads the optional `gradients` of the point object `po` at `path`: absent or null is
/// `None`.
///
/// # Errors
/// A wrong JSON type or a bad number.
pub(crate) fn read_gradients(
    po: &Map<String, Value>,
    path: &str,
) -> Read<Option<Vec<Vec<BigRational>>>> {
    match po.get("gradients") {
        None | Some(Value::Null) => Ok(None),
        Some(v) => Ok(Some(json::rational_rows(v, &format!("{path}.gradients"))?)),
    }
}

/// Read the document.
///
/// # Errors
/// Missing fields, wrong JSON types, bad numbers, an unknown location.
pub fn read(o: &Map<String, Value>) -> Read<Coords> {
    let dimension = json::index(json::field(o, "dimension", "document")?, "dimension")?;
    let vertices = json::rational_rows(json::field(o, "vertices", "document")?, "vertices")?;
    let rays = match o.get("rays") {
        None | Some(Value::Null) => Vec::new(),
        Some(v) => json::rational_rows(v, "rays")?,
    };
    let redundant = match o.get("redundant") {
        None | Some(Value::Null) => Vec::new(),
        Some(v) => json::index_vec(v, "redundant")?,
    };
    let mut points = Vec::new();
    for (k, p) in json::array(json::field(o, "points", "document")?, "points")?
        .iter()
        .enumerate()
    {
        let path = format!("points[{k}]");
        let po = json::object(p, &path)?;
        let sub = |name: &str| format!("{path}.{name}");
        let PointFields {
            x,
            location,
            weights,
            coordinates,
        } = read_point_fields(po, &path)?;
        let ray_weights = match po.get("ray_weights") {
            None | Some(Value::Null) => None,
            Some(v) => Some(json::rational_vec(v, &sub("ray_weights"))?),
        };
        if !rays.is_empty() && ray_weights.is_none() {
            return Err(json::Malformed(format!(
                "{path}: missing field \"ray_weights\" (the document has rays)"
            )));
        }
        let ray_coordinates = match po.get("ray_coordinates") {
            None | Some(Value::Null) => None,
            Some(v) => Some(json::rational_vec(v, &sub("ray_coordinates"))?),
        };
        let gradients = read_gradients(po, &path)?;
        points.push(Point {
            x,
            location,
            weights,
            coordinates,
            ray_weights,
            ray_coordinates,
            gradients,
        });
    }
    Ok(Coords {
        dimension,
        vertices,
        rays,
        redundant,
        points,
    })
}

/// Read and check.
///
/// # Errors
/// As in [`read`].
pub fn check(o: &Map<String, Value>) -> Read<Outcome> {
    let c = read(o)?;
    let (summary, failures) = verify(&c);
    Ok(Outcome {
        kind: Kind::Coords,
        summary,
        failures,
    })
}

/// All the checks: `(summary, failures)`.
#[allow(clippy::needless_range_loop)] // matrix indices read best as indices
pub fn verify(c: &Coords) -> (String, Vec<String>) {
    let mut failures = Vec::new();
    let d = c.dimension;
    let nv = c.vertices.len();
    let nr = c.rays.len();
    if let Some(k) = c.vertices.iter().position(|v| v.len() != d) {
        failures.push(format!(
            "vertices[{k}] has length {}, not d = {d}",
            c.vertices[k].len()
        ));
    }
    if let Some(k) = c.rays.iter().position(|v| v.len() != d) {
        failures.push(format!(
            "rays[{k}] has length {}, not d = {d}",
            c.rays[k].len()
        ));
    }
    if !failures.is_empty() {
        return (String::new(), failures);
    }
    // Redundant rows are input row indices. Without rays they are exactly the indices of
    // the reported vertices; with rays the JSON does not record how point and ray rows
    // were interleaved in the input, so only their number can be checked (see below).
    let mapped = nr == 0;
    let mut seen = HashSet::new();
    for &r in &c.redundant {
        if !seen.insert(r) {
            failures.push(format!("redundant row {r} is listed twice"));
        }
        if r >= nv + nr {
            failures.push(format!(
                "redundant row {r} is out of range ({nv} vertex and {nr} ray rows)"
            ));
        }
    }
    if !failures.is_empty() {
        return (String::new(), failures);
    }
    let redundant: HashSet<usize> = if mapped {
        c.redundant.iter().copied().collect()
    } else {
        HashSet::new()
    };

    let zero = BigRational::zero();
    let one = BigRational::one();
    let mut counts = [0usize; 4];
    let mut gradients_checked = 0usize;
    for (k, p) in c.points.iter().enumerate() {
        counts[p.location as usize] += 1;
        let at = format!("points[{k}] (x = {})", show_vec(&p.x));
        let mut fail = |msg: String| failures.push(format!("{at}: {msg}"));
        // shapes
        let rho_len = p.ray_weights.as_ref().map_or(0, Vec::len);
        if p.x.len() != d || p.weights.len() != nv || p.coordinates.len() != nv || rho_len != nr {
            fail(format!(
                "lengths x {}, weights {}, coordinates {}, ray_weights {rho_len}; expected {d}, {nv}, {nv}, {nr}",
                p.x.len(),
                p.weights.len(),
                p.coordinates.len()
            ));
            continue;
        }
        let b = &p.coordinates;
        let w = &p.weights;
        let rho: &[BigRational] = p.ray_weights.as_deref().unwrap_or(&[]);
        // partition of unity
        let s: BigRational = b.iter().sum();
        if s != one {
            fail(format!("coordinates sum to {}, not 1", show(&s)));
        }
        // weights proportional to coordinates: w_i Σb = b_i Σw, with Σw ≠ 0
        let big_w: BigRational = w.iter().sum();
        if big_w.is_zero() {
            fail("the weights sum to 0 (coordinates w / Σw are undefined)".to_string());
            continue;
        }
        if let Some(i) = (0..nv).find(|&i| &w[i] * &s != &b[i] * &big_w) {
            fail(format!(
                "weights not proportional to coordinates at vertex {i}: w = {}, b = {}, Σw = {}, Σb = {}",
                show(&w[i]),
                show(&b[i]),
                show(&big_w),
                show(&s)
            ));
        }
        // linear precision: Σ b_i v_i + Σ (ρ_j / Σw) r_j = x
        let ray_coef: Vec<BigRational> = rho.iter().map(|r| r / &big_w).collect();
        // the reported ray coefficients are those: c_j = ρ_j / Σw
        if let Some(cs) = &p.ray_coordinates {
            if cs != &ray_coef {
                fail(format!(
                    "ray_coordinates {} are not ray_weights / Σw = {}",
                    show_vec(cs),
                    show_vec(&ray_coef)
                ));
            }
        }
        let lp: Vec<BigRational> = (0..d)
            .map(|t| {
                let a = (0..nv).fold(zero.clone(), |a, i| a + &b[i] * &c.vertices[i][t]);
                (0..nr).fold(a, |a, j| a + &ray_coef[j] * &c.rays[j][t])
            })
            .collect();
        if lp != p.x {
            fail(format!(
                "linear precision fails: Σ b_i v_i{} = {}",
                if nr > 0 { " + Σ (ρ_j/Σw) r_j" } else { "" },
                show_vec(&lp)
            ));
        }
        // redundant rows carry nothing
        for &i in &redundant {
            if !b[i].is_zero() || !w[i].is_zero() {
                fail(format!(
                    "redundant row {i} has weight {} and coordinate {}, not 0",
                    show(&w[i]),
                    show(&b[i])
                ));
            }
        }
        // signs by location
        let all: Vec<&BigRational> = b.iter().chain(ray_coef.iter()).collect();
        let zeros = all.iter().filter(|x| x.is_zero()).count();
        let neg = all.iter().position(|x| **x < zero);
        match p.location {
            Location::Exterior => {}
            _ => {
                if let Some(i) = neg {
                    fail(format!(
                        "negative {} at a point reported {:?}",
                        if i < nv {
                            format!("coordinate b_{i}")
                        } else {
                            format!("ray coefficient ρ_{}/Σw", i - nv)
                        },
                        p.location
                    ));
                }
            }
        }
        match p.location {
            Location::Interior => {
                // Wachspress weights are strictly positive inside: only redundant rows are 0
                if zeros != c.redundant.len() {
                    fail(format!(
                        "interior point with {zeros} zero coordinates/ray coefficients, but {} redundant rows",
                        c.redundant.len()
                    ));
                }
            }
            Location::Boundary => {
                // some generator off the supporting facet gets 0
                if zeros <= c.redundant.len() {
                    fail(
                        "boundary point but no vertex or ray outside its face has coefficient 0"
                            .to_string(),
                    );
                }
            }
            Location::Vertex => {
                let ones = b.iter().filter(|x| x.is_one()).count();
                if ones != 1 || zeros != nv + nr - 1 {
                    fail(
                        "vertex point but the coordinates are not a unit vector (δ_ij)".to_string(),
                    );
                }
            }
            Location::Exterior => {}
        }
        // gradients: Σ ∇b_i = 0, and without rays Σ v_i ⊗ ∇b_i = I
        if let Some(g) = &p.gradients {
            if g.len() != nv || g.iter().any(|r| r.len() != d) {
                fail(format!("gradients must be {nv} vectors of length {d}"));
                continue;
            }
            gradients_checked += 1;
            for t in 0..d {
                let s: BigRational = g.iter().map(|r| &r[t]).sum();
                if !s.is_zero() {
                    fail(format!(
                        "Σ_i ∇b_i has component {t} equal to {}, not 0",
                        show(&s)
                    ));
                }
            }
            if nr == 0 {
                for a in 0..d {
                    for t in 0..d {
                        let s = (0..nv).fold(zero.clone(), |s, i| s + &c.vertices[i][a] * &g[i][t]);
                        let want = if a == t { &one } else { &zero };
                        if &s != want {
                            fail(format!(
                                "Σ_i v_i ⊗ ∇b_i ≠ I: entry ({a}, {t}) is {}",
                                show(&s)
                            ));
                        }
                    }
                }
            }
            for &i in &redundant {
                if g[i].iter().any(|x| !x.is_zero()) {
                    fail(format!("redundant row {i} has a nonzero gradient"));
                }
            }
        }
    }
    let summary = format!(
        "coords, d = {d}, {nv} vertices, {nr} rays, {} points ({} interior, {} boundary, {} vertex, {} exterior): \
         Σ b = 1, linear precision{}, weights ∝ coordinates, signs by location, redundant rows{}{}",
        c.points.len(),
        counts[0],
        counts[1],
        counts[2],
        counts[3],
        if nr > 0 { " with ray weights" } else { "" },
        if mapped { " zero" } else { " counted (mixed point/ray input: rows not mapped)" },
        if gradients_checked > 0 {
            format!(
                ", gradients at {gradients_checked} points (Σ ∇b = 0{})",
                if nr == 0 { ", Σ v ⊗ ∇b = I" } else { "" }
            )
        } else {
            String::new()
        }
    );
    (summary, failures)
}

#[cfg(test)]
mod tests {
    //! Documents in the exact shape `polardual coords --json` prints (copied from real
    //! runs of `polardual coords`, then checked by hand as stated), and tampered copies.
    use crate::check_value;
    use serde_json::{json, Value};

    /// Triangle (0,0), (1,0), (0,1) at x = (1/4, 1/4): barycentric coordinates are
    /// (1 − x − y, x, y) = (1/2, 1/4, 1/4); the weights 16, 8, 8 are proportional.
    fn triangle() -> Value {
        json!({"dimension": 2, "vertices": [["0","0"],["1","0"],["0","1"]], "redundant": [],
          "points": [{"x": ["1/4","1/4"], "location": "interior", "weights": ["16","8","8"],
                      "coordinates": ["1/2","1/4","1/4"]}]})
    }

    /// Unit square with the redundant centre row 4, at an interior point, a vertex, a
    /// boundary point and an exterior point (the box's Wachspress coordinates are
    /// bilinear: b = ((1−x)(1−y), x(1−y), xy, (1−x)y); at (1/3, 1/5) that is
    /// (8/15, 4/15, 1/15, 2/15), gradients by differentiating; at (2, 3): (2, −4, 6, −3)).
    fn square() -> Value {
        json!({"dimension": 2,
          "vertices": [["0","0"],["1","0"],["1","1"],["0","1"],["1/2","1/2"]], "redundant": [4],
          "points": [
            {"x": ["1/3","1/5"], "location": "interior", "weights": ["15","15/2","15/8","15/4","0"],
             "coordinates": ["8/15","4/15","1/15","2/15","0"],
             "gradients": [["-4/5","-2/3"],["4/5","-1/3"],["1/5","1/3"],["-1/5","2/3"],["0","0"]]},
            {"x": ["0","0"], "location": "vertex", "weights": ["1","0","0","0","0"], "coordinates": ["1","0","0","0","0"]},
            {"x": ["1/2","1"], "location": "boundary", "weights": ["0","0","1/2","1/2","0"],
             "coordinates": ["0","0","1/2","1/2","0"], "gradients": null},
            {"x": ["2","3"], "location": "exterior", "weights": ["1/6","-1/3","1/2","-1/4","0"],
             "coordinates": ["2","-4","6","-3","0"],
             "gradients": [["2","1"],["-2","-2"],["3","2"],["-3","-1"],["0","0"]]}]})
    }

    /// Apex 0 with rays (1,0), (1,1) at x = (1, 1/2): 0 + (2/4)(1,0) + (2/4)(1,1) = x.
    /// Exterior (2, −1): Σw = −1/3, (−1)/(−1/3)(1,0) + (1/3)/(−1/3)(1,1) = (2, −1).
    fn wedge() -> Value {
        json!({"dimension": 2, "vertices": [["0","0"]], "rays": [["1","0"],["1","1"]], "redundant": [],
          "points": [
            {"x": ["1","1/2"], "location": "interior", "weights": ["4"], "coordinates": ["1"], "ray_weights": ["2","2"]},
            {"x": ["1","0"], "location": "boundary", "weights": ["1"], "coordinates": ["1"], "ray_weights": ["1","0"]},
            {"x": ["2","-1"], "location": "exterior", "weights": ["-1/3"], "coordinates": ["1"], "ray_weights": ["-1","1/3"]}]})
    }

    fn failures(doc: &Value) -> Vec<String> {
        check_value(doc).expect("readable").failures
    }

    fn fails_with(doc: &Value, what: &str) {
        let f = failures(doc);
        assert!(
            f.iter().any(|m| m.contains(what)),
            "no failure with {what:?}: {f:?}"
        );
    }

    #[test]
    fn valid_documents_pass() {
        for doc in [triangle(), square(), wedge()] {
            let o = check_value(&doc).unwrap();
            assert!(o.ok(), "{:?}", o.failures);
        }
        assert!(check_value(&square())
            .unwrap()
            .summary
            .contains("Σ v ⊗ ∇b = I"));
    }

    #[test]
    fn coordinates_not_summing_to_one_fail() {
        let mut d = triangle();
        d["points"][0]["coordinates"][0] = json!("1/3");
        fails_with(&d, "sum to 5/6");
    }

    #[test]
    fn linear_precision_failure() {
        // (1/2, 1/4, 1/4) → (1/2, 1/2, 0): still sums to 1, but reproduces (1/2, 0)
        let mut d = triangle();
        d["points"][0]["coordinates"] = json!(["1/2", "1/2", "0"]);
        d["points"][0]["weights"] = json!(["1", "1", "0"]);
        fails_with(&d, "linear precision");
        // the rays matter: dropping a ray weight breaks it too
        let mut d = wedge();
        d["points"][0]["ray_weights"] = json!(["2", "1"]);
        fails_with(&d, "linear precision");
    }

    #[test]
    fn ray_coordinates_must_be_the_normalized_ray_weights() {
        // the wedge's first point: Σw = 4, ρ = (2, 2), so c = (1/2, 1/2)
        let mut d = wedge();
        d["points"][0]["ray_coordinates"] = json!(["1/2", "1/2"]);
        assert!(failures(&d).is_empty(), "{:?}", failures(&d));
        d["points"][0]["ray_coordinates"] = json!(["2", "2"]);
        fails_with(&d, "ray_coordinates");
    }

    #[test]
    fn weights_not_proportional_fail() {
        let mut d = triangle();
        d["points"][0]["weights"][1] = json!("9");
        fails_with(&d, "not proportional");
    }

    #[test]
    fn negative_coordinate_inside_fails_and_is_fine_outside() {
        // exterior point, labelled boundary: its negative coordinates are now an error
        let mut d = square();
        d["points"][3]["location"] = json!("boundary");
        fails_with(&d, "negative coordinate");
        let mut d = wedge();
        d["points"][2]["location"] = json!("interior");
        fails_with(&d, "negative");
    }

    #[test]
    fn redundant_rows_must_be_zero() {
        // claim the corner row 3 redundant instead of the centre row 4: its coordinate
        // 2/15 at the interior point is then a nonzero redundant entry
        let mut d = square();
        d["redundant"] = json!([3]);
        fails_with(&d, "redundant row 3");
    }

    #[test]
    fn location_claims_are_checked() {
        let mut d = square();
        d["points"][0]["location"] = json!("boundary");
        fails_with(&d, "boundary point");
        let mut d = square();
        d["points"][2]["location"] = json!("interior");
        fails_with(&d, "interior point");
        let mut d = square();
        d["points"][2]["location"] = json!("vertex");
        fails_with(&d, "unit vector");
    }

    #[test]
    fn gradients_are_checked() {
        let mut d = square();
        d["points"][0]["gradients"][0] = json!(["-4/5", "-1/3"]);
        fails_with(&d, "Σ_i ∇b_i");
        let mut d = square();
        // keep Σ ∇b = 0 (shift two gradients oppositely) but break Σ v ⊗ ∇b = I
        d["points"][0]["gradients"][1] = json!(["1", "-1/3"]);
        d["points"][0]["gradients"][0] = json!(["-1", "-2/3"]);
        let f = failures(&d);
        assert!(
            f.iter().any(|m| m.contains("≠ I")) && !f.iter().any(|m| m.contains("Σ_i ∇b_i")),
            "{f:?}"
        );
    }

    #[test]
    fn wrong_lengths_fail() {
        let mut d = triangle();
        d["points"][0]["x"] = json!(["1/4"]);
        fails_with(&d, "lengths");
    }

    #[test]
    fn malformed_documents_are_errors() {
        let mut d = triangle();
        d["points"][0]["x"][0] = json!(0.25);
        assert!(check_value(&d).unwrap_err().0.contains("points[0].x[0]"));
        let mut d = triangle();
        d["points"][0]["location"] = json!("inside");
        assert!(check_value(&d).unwrap_err().0.contains("location"));
        let mut d = wedge();
        d["points"][0]
            .as_object_mut()
            .unwrap()
            .remove("ray_weights");
        assert!(check_value(&d).unwrap_err().0.contains("ray_weights"));
        let mut d = triangle();
        d.as_object_mut().unwrap().remove("vertices");
        assert!(check_value(&d).is_err());
        assert!(crate::check_str("{\"points\": [").is_err());
        assert!(check_value(&json!({"hello": 1})).is_err());
    }
}
