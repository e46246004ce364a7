//! `hull FILE [--out ine|ext|json]`: exact V <-> H conversion.

use super::args::HullOut;
use super::common::*;
use polardual::io::{self, Kind};
use std::path::Path;
use std::process::ExitCode;

/// `hull FILE [--out ine|ext|json]`: reads the file, computes the exact hull and prints
/// the other representation (or JSON).
pub(crate) fn hull(file: &Path, out: Option<HullOut>, max_face_work: u64) -> ExitCode {
    let (parsed, p) = match load(file) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let out = out.unwrap_or(match parsed.kind() {
        Kind::V => HullOut::Ine,
        Kind::H => HullOut::Ext,
    });
    match out {
        HullOut::Ine => emit(&io::write_ine(&p)),
        HullOut::Ext => emit(&io::write_ext(&p)),
        HullOut::Json => match io::report::hull_json(&p, max_face_work) {
            Ok(text) => emit(&text),
            Err(e) => return usage_error(&parsed.polytope_error_message(&e)),
        },
    }
    ExitCode::SUCCESS
}
