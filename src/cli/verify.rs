//! `verify [--json] [--emit DIR]`: every identity on the built-in corpus.

use super::common::*;
use polardual::check::verify_corpus;
use polardual::io::report::{verify_json, verify_table, verify_totals, CaseLine};
use std::process::ExitCode;

/// Runs every identity on the corpus and prints the report (exit 1 if one fails).
pub(crate) fn verify(json: bool) -> ExitCode {
    let reports = verify_corpus();
    let lines: Vec<CaseLine<'_>> = reports.iter().map(|r| r.line()).collect();
    emit(&if json {
        verify_json(&lines)
    } else {
        verify_table(&lines)
    });
    if verify_totals(&lines).1 == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}
