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
