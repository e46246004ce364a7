//! `cone FILE --vector V [--json] [--interval]`: vector coordinates in a pointed cone.

use super::common::*;
use polardual::cone::{Cone, ConeError};
use polardual::io::{self, Kind};
use std::path::Path;
use std::process::ExitCode;

/// `cone FILE --vector V [--json]`: vector coordinates `Σ mu_j r_j = omega · v` (eqs. (4)–(6))
/// in the cone given by ray rows (apex 0; the point row 0 is allowed) or by inequalities
/// `a·y ≤ 0`; one `mu` per input ray row (or per extreme ray of an H-representation). With
/// `interval`, enclosures of `mu` and `omega` ([`Cone::vector_coordinates_interval`]).
pub(crate) fn cone(file: &Path, vector: &str, json: bool, interval: bool) -> ExitCode {
    let parsed = match read_input(file) {
        Ok(p) => p,
        Err(code) => return code,
    };
    let built = match parsed.kind() {
        Kind::V => Cone::from_generators(&parsed.clone().into_generators().unwrap_or_default()),
        Kind::H => Cone::from_inequalities(&parsed.clone().into_inequalities().unwrap_or_default()),
    };
    let at = |row: usize| match parsed.line_of_row(row) {
        Some(l) => format!("{}:{l}", parsed.file),
        None => parsed.file.clone(),
    };
    let cone = match built {
        Ok(c) => c,
        Err(ConeError::Polytope(e)) => return usage_error(&parsed.polytope_error_message(&e)),
        Err(e @ (ConeError::PointRow { row } | ConeError::NotThroughOrigin { row, .. })) => {
            return usage_error(&format!("{}: {e}", at(row)))
        }
        Err(e) => return usage_error(&format!("{}: {e}", parsed.file)),
    };
    let d = cone.dim();
    let v = match parse_point("--vector", "vector", vector, d, "cone") {
        Ok(v) => v,
        Err(code) => return code,
    };
    if interval {
        let vc = match cone.vector_coordinates_interval(&v) {
            Ok(vc) => vc,
            Err(e) => return usage_error(&format!("{}: --vector: {e}", parsed.file)),
        };
        emit(&if json {
            io::interval::cone_interval_json(&cone, &v, &vc)
        } else {
            io::interval::cone_interval_text(parsed.kind(), &cone, &vc)
        });
        return ExitCode::SUCCESS;
    }
    let vc = match cone.vector_coordinates(&v) {
        Ok(vc) => vc,
        Err(e) => return usage_error(&format!("{}: --vector: {e}", parsed.file)),
    };
    emit(&if json {
        io::report::cone_json(&cone, &v, &vc)
    } else {
        io::report::cone_text(parsed.kind(), &cone, &vc)
    });
    ExitCode::SUCCESS
}
