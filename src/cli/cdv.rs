//! `cdv FILE [--json] [--certificate OUT]`: the Colin de Verdière matrix and its
//! certified inertia.

use super::args::MatrixArg;
use super::common::*;
use polardual::cdv::{
    cdv_matrix_with, CdvError, CdvInertia, CdvLimits, InertiaLimits, InertiaMethod,
};
use polardual::io::{self, Kind};
use polardual::Rational;
use serde_json::Value;
use std::path::Path;
use std::process::ExitCode;

/// `cdv --json --matrix auto` writes the dense `"matrix"` up to this many vertices and the
/// sparse `"entries"` above (a dense matrix of 1 000 vertices is about 4 MB of JSON; of
/// 10 000, about 400 MB).
pub(crate) const DENSE_MATRIX_MAX_VERTICES: usize = 1000;

/// `cdv FILE [--json] [--certificate OUT]`: the Colin de Verdière matrix by the cone
/// construction (eqs. (7), (8)), its exact checks and its certified inertia. Indices are
/// vertex indices (vertices in the order of their input rows; for an H-representation,
/// hull order). Exit 1 if a check fails or the inertia is not `(1, d, n − d − 1)`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn cdv(
    file: &Path,
    json: bool,
    certificate: Option<&Path>,
    max_simplices: Option<usize>,
    max_facets_at_vertex: usize,
    inertia_limits: &InertiaLimits,
    method: Option<InertiaMethod>,
    matrix: MatrixArg,
) -> ExitCode {
    let with_inertia = method.is_some();
    // refuse a bad --certificate path before minutes of work
    if let Some(out) = certificate {
        if let Err(e) = io::check_output(out, &[file], true) {
            return usage_error(&e.to_string());
        }
    }
    let (parsed, p) = match load(file) {
        Ok(x) => x,
        Err(code) => return code,
    };
    // `--max-simplices` defaults by dimension (CdvLimits::for_dimension)
    let limits = CdvLimits {
        max_simplices: max_simplices.unwrap_or(CdvLimits::for_dimension(p.dim()).max_simplices),
        max_facets_at_a_vertex: max_facets_at_vertex,
    };
    let m = match with_progress(|progress| cdv_matrix_with(&p, &limits, progress)) {
        Ok(m) => m,
        Err(e @ CdvError::TooLarge { .. }) => {
            return usage_error(&format!(
                "{}: {e}; raise the limit with --max-facets-at-vertex N",
                parsed.file
            ))
        }
        Err(e @ CdvError::TooManySimplices { .. }) => {
            return usage_error(&format!(
                "{}: {e}; raise the limit with --max-simplices N",
                parsed.file
            ))
        }
        Err(e) => return usage_error(&format!("{}: {e}", parsed.file)),
    };
    let (n, d) = (m.n(), p.dim());
    let checks = m.checks();
    let sym = m.symmetric_matrix().ok();
    let cert = match (&sym, method) {
        (Some(s), Some(method)) => match m.certified_inertia_within(method, inertia_limits) {
            Ok(c) => Some((s, c)),
            Err(e @ (CdvError::LdlTooCostly { .. } | CdvError::SchurTooCostly { .. })) => {
                return usage_error(&format!("{}: {e}", parsed.file))
            }
            Err(e) => {
                return usage_error(&format!(
                    "{}: {e} (--inertia ldl always applies)",
                    parsed.file
                ))
            }
        },
        _ => None,
    };
    let verified = cert.as_ref().map(|(s, c)| c.verify(s, p.vertices()));
    let inertia = cert.as_ref().map(|(_, c)| c.inertia());
    let theorem = inertia.is_some_and(|i| (i.positive, i.zero, i.negative) == (1, d, n - d - 1))
        && matches!(verified, Some(Ok(())));
    let all_ok = checks.all_hold() && (theorem || !with_inertia);
    if let Some(out) = certificate {
        match &cert {
            Some((s, c)) => {
                let text = match c {
                    CdvInertia::Ldl(c) => io::write_cdv_certificate(p.vertices(), s, c),
                    CdvInertia::Schur(c) => io::write_cdv_schur_certificate(p.vertices(), s, c),
                };
                if let Err(e) =
                    io::write_atomic(out, &[file], true, |w| w.write_all(text.as_bytes()))
                {
                    return usage_error(&e.to_string());
                }
            }
            None => {
                eprintln!(
                    "error: {}: M is not symmetric, so no inertia certificate was written",
                    parsed.file
                );
                return ExitCode::from(1);
            }
        }
    }
    let vertex_rows: Option<Vec<usize>> = match parsed.kind() {
        Kind::V => {
            let mut rows = vec![0; n];
            for (r, role) in p.input_roles().iter().enumerate() {
                if let polardual::polytope::RowRole::Vertex(i) = role {
                    rows[*i] = r;
                }
            }
            Some(rows)
        }
        Kind::H => None,
    };
    let check_list = [
        ("symmetric", checks.symmetric.is_ok()),
        ("edge_pattern", checks.edge_pattern.is_ok()),
        ("mv_zero", checks.mv_zero.is_ok()),
        ("row_sums", checks.row_sums.is_ok()),
        ("total", checks.total.is_ok()),
    ];
    let theorem_value = with_inertia.then_some(theorem);
    if json {
        let vec = |v: &[Rational]| Value::Array(v.iter().map(Print::json).collect());
        let mut checks_obj = serde_json::Map::new();
        for (k, v) in check_list {
            checks_obj.insert(k.to_string(), Value::Bool(v));
        }
        checks_obj.insert("cdv_theorem".to_string(), serde_json::json!(theorem_value));
        let out = serde_json::json!({
            "dimension": d,
            "vertices": p.vertices().iter().map(|v| vec(v)).collect::<Vec<_>>(),
            "vertex_rows": vertex_rows,
            "redundant": p.redundant_rows(),
            "edges": m.edges.iter().map(|&(i, j)| [i, j]).collect::<Vec<_>>(),
            "omega": vec(&m.omega),
            "inertia": inertia.map(|i| serde_json::json!({
                "positive": i.positive, "zero": i.zero, "negative": i.negative
            })),
            "inertia_method": cert.as_ref().map(|(_, c)| c.method()),
            "checks": Value::Object(checks_obj),
        });
        let sparse = match matrix {
            MatrixArg::Dense => false,
            MatrixArg::Sparse => true,
            MatrixArg::Auto => n > DENSE_MATRIX_MAX_VERTICES,
        };
        let mut out = out;
        out["matrix_format"] = Value::from(if sparse { "sparse" } else { "dense" });
        let rest = out.to_string();
        if sparse {
            // every non-zero entry, (i, j) and (j, i) alike, rows in order and j ascending
            emit("{\"entries\":[");
            let mut first = true;
            for (i, row) in m.rows().iter().enumerate() {
                let mut line = String::new();
                for (j, x) in row {
                    line.push_str(if first { "[" } else { ",[" });
                    first = false;
                    line.push_str(&format!("{i},{j},{}]", x.json()));
                }
                emit(&line);
            }
        } else {
            // the dense matrix is written row by row from the sparse rows (n² strings would
            // not fit a JSON tree in memory for large n)
            emit("{\"matrix\":[");
            for (i, row) in m.rows().iter().enumerate() {
                let mut line = String::with_capacity(4 * n + 2);
                line.push_str(if i == 0 { "[" } else { ",[" });
                let mut next = row.iter().peekable();
                for j in 0..n {
                    if j > 0 {
                        line.push(',');
                    }
                    match next.peek() {
                        Some((c, x)) if *c == j => {
                            line.push_str(&x.json().to_string());
                            next.next();
                        }
                        _ => line.push_str("\"0\""),
                    }
                }
                line.push(']');
                emit(&line);
            }
        }
        emit(&format!("],{}\n", &rest[1..]));
    } else {
        let mut s = format!(
            "# polardual cdv: dimension {d}, {n} vertices ({}), {} edges; entries `M i j value` for j >= i, zeros omitted\n",
            match &vertex_rows {
                Some(r) => format!(
                    "input point rows {}",
                    r.iter().map(usize::to_string).collect::<Vec<_>>().join(" ")
                ),
                None => "in hull order".to_string(),
            },
            m.edges.len()
        );
        for (i, row) in m.rows().iter().enumerate() {
            for (j, x) in row.iter().filter(|(j, _)| *j >= i) {
                s.push_str(&format!("M {i} {j} {}\n", x.text()));
            }
        }
        match inertia {
            Some(i) => s.push_str(&format!(
                "inertia positive {} zero {} negative {} (certified by {})\n",
                i.positive,
                i.zero,
                i.negative,
                cert.as_ref().map_or("", |(_, c)| c.method())
            )),
            None if !with_inertia => s.push_str("inertia not computed (--no-inertia)\n"),
            None => s.push_str("inertia not computed (M is not symmetric)\n"),
        }
        s.push_str("checks");
        for (k, v) in check_list {
            s.push_str(&format!(" {k} {v}"));
        }
        if let Some(t) = theorem_value {
            s.push_str(&format!(" cdv_theorem {t}"));
        }
        s.push('\n');
        emit(&s);
    }
    if all_ok {
        ExitCode::SUCCESS
    } else {
        for (k, r) in [
            ("symmetric", &checks.symmetric),
            ("edge_pattern", &checks.edge_pattern),
            ("mv_zero", &checks.mv_zero),
            ("row_sums", &checks.row_sums),
            ("total", &checks.total),
        ] {
            if let Err(e) = r {
                eprintln!("{k} failed: {e}");
            }
        }
        if let Some(Err(e)) = &verified {
            eprintln!("the inertia certificate does not verify: {e}");
        }
        ExitCode::from(1)
    }
}
