//! `check FILE --points PTS --values VALS [--tol T] [--relative] [--weights]
//! [--gradients GRADS] [--extend] [--json]`: judges another implementation's values against
//! the exact coordinates, streaming PTS, VALS (and GRADS) in lockstep. A thin caller of
//! `polardual::oracle`: this file reads, pairs rows and maps errors to `error:` lines; the
//! judging and the report are the library's.

use super::common::*;
use super::coords::{coord_error_message, progress_bar};
use polardual::io::PointReader;
use polardual::oracle::{Judge, Options, OracleError, Sample, ValuesReader, ValuesRow};
use polardual::wachspress::Location;
use polardual::{Rational, Scalar};
use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The arguments of `check`.
pub(crate) struct CheckArgs {
    pub(crate) file: Option<PathBuf>,
    pub(crate) points: Option<PathBuf>,
    pub(crate) values: PathBuf,
    pub(crate) gradients: Option<PathBuf>,
    pub(crate) golden: Option<PathBuf>,
    pub(crate) opts: Options,
    pub(crate) json: bool,
    pub(crate) max_simplices: usize,
}

/// `check --golden G --values VALS …`: judging against a golden file without recomputing
/// (`cli::check_golden`).
fn run_golden(golden: &Path, values: &Path, opts: &Options, json: bool) -> ExitCode {
    super::check_golden::run(golden, values, opts.clone(), json)
}

/// The lockstep reader of a values file (VALS or GRADS): the next row for the point at
/// `pts_at` (`PTS:LINE`), or the one `error:` line naming both files.
struct Lockstep {
    name: String,
    reader: ValuesReader<Box<dyn BufRead>>,
    rows: usize,
    last_line: usize,
}

impl Lockstep {
    fn new(path: &Path) -> Result<Self, ExitCode> {
        let (name, src) = open_stream(path)?;
        Ok(Lockstep {
            reader: ValuesReader::new(&name, src),
            name,
            rows: 0,
            last_line: 0,
        })
    }

    fn next_for(&mut self, pts_at: &str, index: u64) -> Result<ValuesRow, String> {
        match self.reader.next() {
            Some(Ok(row)) => {
                self.rows += 1;
                self.last_line = row.line;
                Ok(row)
            }
            Some(Err(e)) => Err(format!("{e} (the values of the point at {pts_at})")),
            None => Err(format!(
                "{}: no row for the point at {pts_at} (point {index}): the file ends after {} rows{}",
                self.name,
                self.rows,
                if self.last_line > 0 {
                    format!(", the last at line {}", self.last_line)
                } else {
                    String::new()
                }
            )),
        }
    }

    /// After the last point: an extra row is an error naming both files.
    fn finish(&mut self, pts: &str, points: u64, pts_last: Option<usize>) -> Result<(), String> {
        match self.reader.next() {
            None => Ok(()),
            Some(Err(e)) => Err(format!("{e} (after the last point of {pts})")),
            Some(Ok(row)) => Err(format!(
                "{}:{}: an extra row: {pts} has only {points} points{}",
                self.name,
                row.line,
                pts_last.map_or_else(String::new, |l| format!(", the last at line {l}"))
            )),
        }
    }
}

/// `check …`.
pub(crate) fn check(a: &CheckArgs) -> ExitCode {
    if !(a.opts.tol.is_finite() && a.opts.tol >= 0.0) {
        return usage_error(&format!(
            "--tol {}: the tolerance must be a finite number >= 0",
            a.opts.tol
        ));
    }
    if let Some(g) = &a.golden {
        return run_golden(g, &a.values, &a.opts, a.json);
    }
    let (Some(file), Some(pts)) = (&a.file, &a.points) else {
        return usage_error("check needs FILE and --points PTS (or --golden G)");
    };
    let stdin_uses = [Some(pts), Some(&a.values), a.gradients.as_ref()]
        .iter()
        .filter(|p| p.is_some_and(|p| p.as_os_str() == "-"))
        .count();
    if stdin_uses > 1 {
        return usage_error(
            "check: at most one of --points, --values, --gradients can be - (standard input)",
        );
    }
    let Loaded {
        parsed,
        p: _,
        order,
        eval,
    } = match load_wachspress(file, a.max_simplices) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let (pts_name, pts_src) = match open_stream(pts) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let mut vals = match Lockstep::new(&a.values) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let mut grads = match a.gradients.as_deref().map(Lockstep::new).transpose() {
        Ok(x) => x,
        Err(code) => return code,
    };
    let d = parsed.dim;
    let n_v = order.vertices().len();
    let n_r = order.rays().len();
    let wopts = polardual::wachspress::Options {
        gradient: grads.is_some(),
        extend: a.opts.extend,
    };
    let mut judge = Judge::new(a.opts.clone());
    let mut reader = PointReader::<_, Rational>::new(&pts_name, pts_src, Some(d));
    let bar = progress_bar(pts);
    let mut pts_last = None;
    let mut n: u64 = 0;
    let fail = |msg: String| {
        bar.finish_and_clear();
        usage_error(&msg)
    };
    while let Some(item) = reader.next() {
        let pt = match item {
            Ok(pt) => pt,
            Err(e) => return fail(format!("{e} (values: {})", vals.name)),
        };
        pts_last = Some(pt.line);
        let pts_at = format!("{pts_name}:{}", pt.line);
        let row = match vals.next_for(&pts_at, n) {
            Ok(r) => r,
            Err(msg) => return fail(msg),
        };
        let vals_at = format!("{}:{}", vals.name, row.line);
        let c = match eval.coordinates(&pt.coords, &wopts) {
            Ok(c) => c,
            Err(e) => {
                let msg = coord_error_message(&pts_at, &e, &order, &parsed);
                return fail(format!("{msg} (values: {vals_at})"));
            }
        };
        let r = order.report(&c);
        // the values: the vertex entries, then the ray coefficients when given
        let mut expected = r.coordinates.clone();
        let mut given = row.values;
        match row.rays {
            Some(rays) => {
                given.extend(rays);
                expected.extend(r.ray_coordinates.iter().cloned());
            }
            None if n_r > 0 && given.len() == n_v + n_r => {
                expected.extend(r.ray_coordinates.iter().cloned());
            }
            None => {}
        }
        if given.len() != expected.len() {
            let with_rays = if n_r > 0 {
                format!(" (or {} with the {n_r} ray coefficients)", n_v + n_r)
            } else {
                String::new()
            };
            return fail(format!(
                "{vals_at}: the row has {} values, expected {n_v}{with_rays}: one per input vertex row of {} (the values of the point at {pts_at})",
                given.len(),
                parsed.file
            ));
        }
        let open_point = matches!(c.location, Location::Interior | Location::Exterior);
        let weight_sum = if open_point {
            r.weights.iter().fold(Rational::zero(), |s, w| s.add(w))
        } else {
            // polardual's weights are the face's own there: not on the same scale
            Rational::zero()
        };
        let sample = Sample {
            x: &pt.coords,
            expected: &expected,
            given: &given,
            vertex_entries: Some(n_v),
            weight_sum: Some(&weight_sum),
            location: Some(c.location),
            lines: Some((pt.line, row.line)),
        };
        if let Err(e) = judge.add_sample(&sample) {
            return fail(oracle_message(&e, &vals_at, &pts_at));
        }
        if let Some(g) = grads.as_mut() {
            let grow = match g.next_for(&pts_at, n) {
                Ok(r) => r,
                Err(msg) => return fail(msg),
            };
            let g_at = format!("{}:{}", g.name, grow.line);
            match &r.gradients {
                Some(exact) if open_point => {
                    let given = grow.gradients.unwrap_or(grow.values);
                    let res = judge.add_gradients_at(
                        &pt.coords,
                        exact,
                        &given,
                        Some(c.location),
                        Some((pt.line, grow.line)),
                    );
                    if let Err(e) = res {
                        return fail(oracle_message(&e, &g_at, &pts_at));
                    }
                }
                _ => judge.skip_gradients(),
            }
        }
        n += 1;
        if n.is_multiple_of(512) {
            bar.set_position(reader.bytes_read());
            bar.set_message(format!("{n} points"));
        }
    }
    bar.finish_and_clear();
    if let Err(msg) = vals.finish(&pts_name, n, pts_last) {
        return usage_error(&msg);
    }
    if let Some(g) = grads.as_mut() {
        if let Err(msg) = g.finish(&pts_name, n, pts_last) {
            return usage_error(&msg);
        }
    }
    let report = judge.report();
    let text = if a.json {
        let mut s = serde_json::to_string_pretty(&report.to_json()).unwrap_or_default();
        s.push('\n');
        s
    } else {
        report.to_text()
    };
    emit(&text);
    if report.passed() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// The `error:` text of a judge error at a row of a values file.
fn oracle_message(e: &OracleError, at: &str, pts_at: &str) -> String {
    let what = match e {
        OracleError::ZeroWeightSum { .. } => {
            "the given weights sum to 0, so they cannot be normalized".to_string()
        }
        OracleError::Length {
            expected,
            got,
            what,
            ..
        } => format!("the row has {got} values, expected {expected} (one per {what})"),
        OracleError::NotFinite { entry, value, .. } => {
            format!("entry {} is {value}, not a finite number", entry + 1)
        }
        e => e.to_string(),
    };
    format!("{at}: {what} (the point at {pts_at})")
}
