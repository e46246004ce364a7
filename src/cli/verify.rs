//! `verify [--json] [--emit DIR] [--threads N] [--shard k/n]`: every identity on the
//! built-in corpus, the cases checked in parallel and reported in corpus order.

use super::common::*;
use polardual::check::{corpus_len, verify_cases};
use polardual::io::report::{verify_json, verify_table, verify_totals, CaseLine};
use std::process::ExitCode;

/// Runs every identity on the corpus (or on the cases of `shard`) on `threads` threads
/// and prints the report (exit 1 if one fails).
pub(crate) fn verify(json: bool, threads: Option<usize>, shard: Option<Shard>) -> ExitCode {
    let pool = match thread_pool(threads) {
        Ok(p) => p,
        Err(code) => return code,
    };
    let all = corpus_len();
    let range = shard.map_or(0..all, |s| {
        let r = s.range(all as u64);
        r.start as usize..r.end as usize
    });
    let reports = pool.install(|| verify_cases(range));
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
