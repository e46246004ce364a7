//! `verify [--json] [--emit DIR]`: every identity on the built-in corpus.

use super::common::*;
use polardual::check::{verify_corpus, CaseReport};
use std::process::ExitCode;

pub(crate) fn verify(json: bool) -> ExitCode {
    let reports = verify_corpus();
    let checks: usize = reports.iter().map(|r| r.checks.len()).sum();
    let failed: usize = reports.iter().map(|r| r.checks.len() - r.passed()).sum();
    if json {
        let cases: Vec<serde_json::Value> = reports
            .iter()
            .map(|r| {
                serde_json::json!({
                    "name": r.name,
                    "dimension": r.dimension,
                    "checks": r.checks,
                })
            })
            .collect();
        let doc = serde_json::json!({
            "cases": cases,
            "summary": {"cases": reports.len(), "checks": checks, "failed": failed},
        });
        emit(&format!("{doc:#}\n"));
    } else {
        emit(&table(&reports, checks, failed));
    }
    if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// The human-readable `verify` table, failures listed under their case.
pub(crate) fn table(reports: &[CaseReport], checks: usize, failed: usize) -> String {
    let fv = |r: &CaseReport| {
        let parts: Vec<String> = r.f_vector.iter().map(usize::to_string).collect();
        format!("({})", parts.join(", "))
    };
    let w = reports
        .iter()
        .map(|r| r.name.len())
        .max()
        .unwrap_or(4)
        .max(4);
    let wf = reports
        .iter()
        .map(|r| fv(r).len())
        .max()
        .unwrap_or(8)
        .max(8);
    let mut s = format!(
        "{:<w$}  {:>3}  {:>5}  {:>4}  {:>6}  {:<wf$}  {:>7}  result\n",
        "case", "dim", "verts", "rays", "facets", "f-vector", "checks"
    );
    let failed_cases = reports.iter().filter(|r| !r.ok()).count();
    for r in reports {
        s.push_str(&format!(
            "{:<w$}  {:>3}  {:>5}  {:>4}  {:>6}  {:<wf$}  {:>7}  {}\n",
            r.name,
            r.dimension,
            r.vertices,
            r.rays,
            r.facets,
            fv(r),
            format!("{}/{}", r.passed(), r.checks.len()),
            if r.ok() { "OK" } else { "FAIL" }
        ));
        for c in r.checks.iter().filter(|c| !c.holds) {
            s.push_str(&format!(
                "    FAIL {}: {}\n",
                c.identity,
                c.detail.as_deref().unwrap_or("")
            ));
        }
    }
    s.push_str(&format!(
        "summary: {} cases, {} checks, {} failed ({} cases failing)\n",
        reports.len(),
        checks,
        failed,
        failed_cases
    ));
    s
}
