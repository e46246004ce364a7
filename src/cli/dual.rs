//! `dual FILE [--at X] [--out ext|json]`: the polar dual of `P − x`.

use super::args::DualOut;
use super::common::*;
use polardual::io;
use polardual::{Rational, Scalar};
use std::path::Path;
use std::process::ExitCode;

/// `dual FILE [--at X] [--out ext|json]`: the polar dual of `P − x` (x default 0, which
/// must be interior): its vertices `a_f/ℓ_f(x)` (one per facet of P, in facet order), the
/// pyramid weights and area vectors of the dual facets (one per vertex of P, in vertex
/// order), the ray weights and ray area vectors (one per ray), and the dual volume.
pub(crate) fn dual(
    file: &Path,
    at: Option<&str>,
    out: Option<DualOut>,
    max_simplices: usize,
) -> ExitCode {
    let (_, p) = match load(file) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let d = p.dim();
    let x = match at {
        None => vec![Rational::zero(); d],
        Some(text) => match parse_point("--at", "point", text, d, "polytope") {
            Ok(x) => x,
            Err(code) => return code,
        },
    };
    let opts = polardual::dual::DualOptions {
        max_simplices,
        ..Default::default()
    };
    let pd =
        match with_progress(|progress| polardual::dual::polar_dual_with(&p, &x, &opts, progress)) {
            Ok(pd) => pd,
            Err(e) => return usage_error(&format!("{}: {e}", file.display())),
        };
    emit(&match out.unwrap_or(DualOut::Ext) {
        DualOut::Ext => io::report::dual_ext(&pd),
        DualOut::Json => io::report::dual_json(&p, &x, &pd),
    });
    ExitCode::SUCCESS
}
