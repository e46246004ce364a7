//! `draw FILE [--at X] [--field i] -o OUT.svg`: SVG pictures of P, d[P − x], the dual
//! pyramids and coordinate fields (`polardual::draw`).

use super::common::*;
use polardual::draw::{self, DrawOptions};
use polardual::io;
use std::path::Path;
use std::process::ExitCode;

/// `draw FILE [--at X] [--field i] -o OUT.svg`: the output path is checked before any
/// work, the picture is built by `polardual::draw` and written atomically.
pub(crate) fn draw(
    file: &Path,
    at: Option<&str>,
    field: Option<usize>,
    output: &Path,
    opts: &DrawOptions,
) -> ExitCode {
    if let Err(e) = io::check_output(output, &[file], false) {
        return usage_error(&e.to_string());
    }
    let (parsed, p) = match load(file) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let name = &parsed.file;
    if let Err(e) = draw::check_drawable(&p, field.is_some(), opts) {
        return usage_error(&format!("{name}: {e}"));
    }
    let x = match at {
        None => None,
        Some(text) => match parse_point("--at", "point", text, p.dim(), "polytope") {
            Ok(x) => Some(x),
            Err(code) => return code,
        },
    };
    let svg = match field {
        Some(i) => draw::field_svg(&p, i, x.as_deref(), opts),
        None => {
            let x = x.unwrap_or_else(|| draw::vertex_centroid(&p));
            draw::polar_dual_svg(&p, &x, opts)
        }
    };
    let svg = match svg {
        Ok(s) => s,
        Err(e) => return usage_error(&format!("{name}: {e}")),
    };
    if let Err(e) = io::write_atomic(output, &[file], false, |w| w.write_all(svg.as_bytes())) {
        return usage_error(&e.to_string());
    }
    ExitCode::SUCCESS
}
