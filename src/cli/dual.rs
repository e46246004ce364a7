//! `dual FILE [--at X] [--out ext|json]`: the polar dual of `P − x`.

use super::args::DualOut;
use super::common::*;
use polardual::io;
use polardual::{Rational, Scalar};
use serde_json::Value;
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
    match out.unwrap_or(DualOut::Ext) {
        DualOut::Ext => {
            // the vertices of the dual polytope itself: one per facet of P, and the origin
            // when P is unbounded
            let rows: Vec<polardual::Generator<Rational>> = pd
                .dual
                .vertices()
                .iter()
                .cloned()
                .map(polardual::Generator::Point)
                .collect();
            emit(&io::write_ext_rows(d, &rows));
        }
        DualOut::Json => {
            let vec = |v: &[Rational]| Value::Array(v.iter().map(Print::json).collect());
            let mat = |m: &[Vec<Rational>]| Value::Array(m.iter().map(|r| vec(r)).collect());
            let json = serde_json::json!({
                "dimension": d,
                "x": vec(&x),
                "vertices": mat(p.vertices()),
                "rays": mat(p.rays()),
                "dual_vertices": mat(&pd.dual_vertices),
                "origin_is_dual_vertex": pd.origin_vertex.is_some(),
                "pyramid_weights": vec(&pd.pyramid_weights),
                "area_vectors": mat(&pd.area_vectors),
                "ray_weights": vec(&pd.ray_weights),
                "ray_area_vectors": mat(&pd.ray_area_vectors),
                "volume": pd.volume.json(),
            });
            emit(&format!("{json:#}\n"));
        }
    }
    ExitCode::SUCCESS
}
