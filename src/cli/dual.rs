//! `dual FILE [--at X] [--out ext|json] [--interval]`: the polar dual of `P − x`.

use super::args::DualOut;
use super::common::*;
use polardual::io;
use polardual::{Rational, Scalar};
use std::path::Path;
use std::process::ExitCode;

/// `dual FILE [--at X] [--out ext|json]`: the polar dual of `P − x` (x default 0, which
/// must be interior): its vertices `a_f/ℓ_f(x)` (one per facet of P, in facet order), the
/// pyramid weights and area vectors of the dual facets (one per vertex of P, in vertex
/// order), the ray weights and ray area vectors (one per ray), and the dual volume. With
/// `interval`, enclosures of these numbers (and of the coordinates) by the polytope's
/// [`polardual::dual::DualPlan`], as text or JSON (`--out ext` is a usage error).
pub(crate) fn dual(
    file: &Path,
    at: Option<&str>,
    out: Option<DualOut>,
    max_simplices: usize,
    interval: bool,
) -> ExitCode {
    if interval && out == Some(DualOut::Ext) {
        return usage_error(
            "dual: --interval prints enclosures [lo,hi] as text or with --out json; --out ext writes exact cdd rows (drop one of the two flags)",
        );
    }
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
    if interval {
        // the interior test first (exact), as on the exact route, then the budget
        let plan = polardual::dual::interior_slacks(&p, &x)
            .and_then(|_| polardual::dual::DualPlan::new_within(&p, max_simplices));
        let dv = match plan.and_then(|plan| plan.evaluate_interval(&x)) {
            Ok(dv) => dv,
            Err(e) => return usage_error(&format!("{}: {e}", file.display())),
        };
        emit(&if out == Some(DualOut::Json) {
            io::interval::dual_interval_json(&p, &x, &dv)
        } else {
            io::interval::dual_interval_text(&p, &x, &dv)
        });
        return ExitCode::SUCCESS;
    }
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
