//! `polardual cone --json` output: `Σ_j mu_j rays_j = omega · vector`, `mu_j ≥ 0`,
//! `omega > 0`.

use crate::json::{self, show, Read};
use crate::{Kind, Outcome};
use num_rational::BigRational;
use num_traits::Zero;
use serde_json::{Map, Value};

/// A cone document.
#[derive(Clone, Debug)]
pub struct ConeCoords {
    /// Extreme rays `r_j`.
    pub rays: Vec<Vec<BigRational>>,
    /// The vector `v`.
    pub vector: Vec<BigRational>,
    /// `μ_j`, one per ray.
    pub mu: Vec<BigRational>,
    /// `ω`.
    pub omega: BigRational,
}

/// Read the document.
///
/// # Errors
/// Missing fields, wrong JSON types, bad numbers.
pub fn read(o: &Map<String, Value>) -> Read<ConeCoords> {
    Ok(ConeCoords {
        rays: json::rational_rows(json::field(o, "rays", "document")?, "rays")?,
        vector: json::rational_vec(json::field(o, "vector", "document")?, "vector")?,
        mu: json::rational_vec(json::field(o, "mu", "document")?, "mu")?,
        omega: json::rational(json::field(o, "omega", "document")?, "omega")?,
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
        kind: Kind::Cone,
        summary,
        failures,
    })
}

/// All the checks: `(summary, failures)`.
pub fn verify(c: &ConeCoords) -> (String, Vec<String>) {
    let mut failures = Vec::new();
    let d = c.vector.len();
    if c.mu.len() != c.rays.len() {
        failures.push(format!(
            "{} values of mu for {} rays",
            c.mu.len(),
            c.rays.len()
        ));
    }
    if let Some(k) = c.rays.iter().position(|r| r.len() != d) {
        failures.push(format!(
            "rays[{k}] has length {}, the vector has length {d}",
            c.rays[k].len()
        ));
    }
    if !failures.is_empty() {
        return (String::new(), failures);
    }
    let zero = BigRational::zero();
    if c.omega <= zero {
        failures.push(format!("omega = {} is not positive", show(&c.omega)));
    }
    if let Some(j) = c.mu.iter().position(|m| *m < zero) {
        failures.push(format!("mu[{j}] = {} is negative", show(&c.mu[j])));
    }
    for t in 0..d {
        let lhs =
            c.mu.iter()
                .zip(&c.rays)
                .fold(zero.clone(), |a, (m, r)| a + m * &r[t]);
        let rhs = &c.omega * &c.vector[t];
        if lhs != rhs {
            failures.push(format!(
                "Σ mu_j rays_j ≠ omega · vector in component {t}: {} vs {}",
                show(&lhs),
                show(&rhs)
            ));
        }
    }
    let summary = format!(
        "cone, d = {d}, {} rays: Σ mu_j r_j = omega v exactly, mu ≥ 0, omega > 0",
        c.rays.len()
    );
    (summary, failures)
}

#[cfg(test)]
mod tests {
    //! Provenance: MATH.md's 2D closed form. Rays r₁ = (1,0), r₂ = (0,1) (counter-
    //! clockwise), v = (1,2): Det[r₁,v] = 2, Det[v,r₂] = 1, Det[r₁,r₂] = 1, so μ₁ = 1/2,
    //! μ₂ = 1, ω = 1/2; check: (1/2)(1,0) + 1·(0,1) = (1/2)(1,2).
    use crate::check_value;
    use serde_json::{json, Value};

    fn quadrant() -> Value {
        json!({"rays": [["1","0"],["0","1"]], "vector": ["1","2"], "mu": ["1/2","1"], "omega": "1/2"})
    }

    fn fails_with(doc: &Value, what: &str) {
        let f = check_value(doc).unwrap().failures;
        assert!(
            f.iter().any(|m| m.contains(what)),
            "no failure with {what:?}: {f:?}"
        );
    }

    #[test]
    fn quadrant_passes() {
        let o = check_value(&quadrant()).unwrap();
        assert!(o.ok(), "{:?}", o.failures);
        assert_eq!(o.kind, crate::Kind::Cone);
    }

    #[test]
    fn tampered_cone_output_fails() {
        let mut d = quadrant();
        d["mu"][1] = json!("2");
        fails_with(&d, "component 1");
        let mut d = quadrant();
        d["omega"] = json!("0");
        fails_with(&d, "not positive");
        // negate everything: the identity still holds, the signs do not
        let d = json!({"rays": [["1","0"],["0","1"]], "vector": ["1","2"], "mu": ["-1/2","-1"], "omega": "-1/2"});
        fails_with(&d, "negative");
        fails_with(&d, "not positive");
        let mut d = quadrant();
        d["mu"] = json!(["1"]);
        fails_with(&d, "values of mu");
    }

    #[test]
    fn malformed_cone_output_is_an_error() {
        let mut d = quadrant();
        d["omega"] = json!(0.5);
        assert!(check_value(&d).unwrap_err().0.contains("omega"));
        let mut d = quadrant();
        d.as_object_mut().unwrap().remove("vector");
        assert!(check_value(&d).is_err());
    }
}
