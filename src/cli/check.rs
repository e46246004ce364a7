//! `check FILE --points PTS --values VALS [--tol T|certified [--widen K]] [--relative] [--weights]
//! [--gradients GRADS] [--extend] [--json]`: judges another implementation's values against
//! the exact coordinates, streaming PTS, VALS (and GRADS) in lockstep. A thin caller of
//! `polardual::oracle`: this file reads, pairs rows and maps errors to `error:` lines; the
//! judging and the report are the library's.

use super::common::*;
use super::coords::progress_bar;
use polardual::io::points::{RawRow, RowParser};
use polardual::io::PointReader;
use polardual::oracle::{
    Judge, Options, OracleError, RawValues, Sample, ValuesParser, ValuesReader,
};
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
    /// `--threads N` (`None`: one per core).
    pub(crate) threads: Option<usize>,
    /// `--shard k/n`.
    pub(crate) shard: Option<Shard>,
    /// `--tol certified`.
    pub(crate) certified: bool,
    /// `--widen K` (only with `--tol certified`).
    pub(crate) widen: Option<f64>,
}

/// `check --golden G --values VALS …`: judging against a golden file without recomputing
/// (`cli::check_golden`).
fn run_golden(a: &CheckArgs, golden: &Path) -> ExitCode {
    super::check_golden::run(
        golden,
        &a.values,
        a.opts.clone(),
        a.json,
        a.threads,
        a.shard,
    )
}

/// The lockstep reader of a values file (VALS or GRADS): the next row for the point at
/// `pts_at` (`PTS:LINE`), or the one `error:` line naming both files.
struct Lockstep {
    name: String,
    reader: ValuesReader<Box<dyn BufRead + Send>>,
    rows: usize,
    last_line: usize,
}

impl Lockstep {
    fn new(path: &Path) -> Result<Self, ExitCode> {
        let (name, src) = open_stream_send(path)?;
        Ok(Lockstep {
            reader: ValuesReader::new(&name, src),
            name,
            rows: 0,
            last_line: 0,
        })
    }

    /// The next row, cut but not parsed, for the point of PTS on `pts_line` (its `index`),
    /// its text appended to `buf`; a row that cannot be cut, or no row, is the message.
    fn next_raw_for(
        &mut self,
        pts_name: &str,
        pts_line: usize,
        index: u64,
        buf: &mut Vec<u8>,
    ) -> Result<RawValues, String> {
        match self.reader.next_raw(buf) {
            Some(Ok(row)) => {
                self.rows += 1;
                self.last_line = row.line();
                Ok(row)
            }
            Some(Err(e)) => Err(format!(
                "{e} (the values of the point at {pts_name}:{pts_line})"
            )),
            None => Err(format!(
                "{}: no row for the point at {pts_name}:{pts_line} (point {index}): the file ends after {} rows{}",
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

/// The scalar of the certified bands.
type Enc = polardual::Interval;

/// The usage errors of `--tol certified` and `--widen` (see `polardual::oracle::certified`):
/// `--widen` needs `--tol certified`, is a finite number ≥ 1, and `--tol certified` does not
/// judge gradients or golden files.
fn certified_usage(a: &CheckArgs) -> Option<String> {
    if !a.certified {
        return a
            .widen
            .map(|k| format!("--widen {k}: only with --tol certified"));
    }
    if let Some(k) = a.widen {
        if !(k.is_finite() && k >= 1.0) {
            return Some(format!(
                "--widen {k}: the widening factor must be a finite number >= 1"
            ));
        }
    }
    if a.golden.is_some() {
        return Some(
            "--tol certified with --golden is not supported: a golden file holds exact values, not the polytope's closed form; use --tol T".to_string(),
        );
    }
    if a.gradients.is_some() {
        return Some(
            "--tol certified with --gradients is not supported (only the coordinates are enclosed); use --tol T for gradients".to_string(),
        );
    }
    None
}

/// `check …`.
pub(crate) fn check(a: &CheckArgs) -> ExitCode {
    if !(a.opts.tol.is_finite() && a.opts.tol >= 0.0) {
        return usage_error(&format!(
            "--tol {}: the tolerance must be a finite number >= 0",
            a.opts.tol
        ));
    }
    if let Some(msg) = certified_usage(a) {
        return usage_error(&msg);
    }
    if let Some(g) = &a.golden {
        return run_golden(a, g);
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
    let d = parsed.dim;
    let form = if a.certified {
        match polardual::oracle::certified::ClosedForm::<Enc>::new(&eval) {
            Ok(f) => Some(f),
            Err(e) => return usage_error(&format!("{}: {e}", parsed.file)),
        }
    } else {
        None
    };
    let pool = match thread_pool(a.threads) {
        Ok(p) => p,
        Err(code) => return code,
    };
    // the slice of PTS to judge: all, or the shard's (its rows counted first)
    let (lo, hi, last) = match a.shard {
        None => (0, u64::MAX, true),
        Some(shard) => {
            let values_name = if a.values.as_os_str() == "-" {
                "<stdin>".to_string()
            } else {
                a.values.display().to_string()
            };
            match count_rows(pts, d, &format!(" (values: {values_name})")) {
                Ok(rows) => {
                    let r = shard.range(rows);
                    (r.start, r.end, shard.is_last())
                }
                Err(code) => return code,
            }
        }
    };
    let (pts_name, pts_src) = match open_stream_send(pts) {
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
    let vals_name = vals.name.clone();
    let pts_reader = PointReader::<_, Rational>::new(&pts_name, pts_src, Some(d));
    let ctx = PointContext {
        pts_name: &pts_name,
        vals_name: &vals_name,
        grads_name: grads.as_ref().map(|g| g.name.clone()),
        pts: pts_reader.row_parser(),
        vals: vals.reader.row_parser(),
        grads: grads.as_ref().map(|g| g.reader.row_parser()),
        n_v: order.vertices().len(),
        n_r: order.rays().len(),
        parsed: &parsed,
        order: &order,
        eval: &eval,
        wopts: polardual::wachspress::Options {
            gradient: grads.is_some(),
            extend: a.opts.extend,
        },
        form: form.as_ref(),
    };
    let mut judge = if a.certified {
        let k = a
            .widen
            .unwrap_or(polardual::oracle::certified::DEFAULT_WIDEN);
        Judge::certified(a.opts.clone(), k).fresh_at(lo)
    } else {
        Judge::new(a.opts.clone()).fresh_at(lo)
    };
    let mut reader = pts_reader;
    let bar = progress_bar(pts);
    let mut pts_last = None;
    let mut n: u64 = 0;
    // read: PTS, VALS (and GRADS) in lockstep, a chunk of rows cut (not parsed) at a time;
    // rows before the slice are cut too, and only parsed; a read error ends the input
    let read = |chunk: &mut Lots| {
        while chunk.items.len() < CHUNK && chunk.text.len() < CHUNK_BYTES && n < hi {
            let pt = match reader.next_raw(&mut chunk.text) {
                None => return false,
                Some(Ok(pt)) => pt,
                Some(Err(e)) => {
                    chunk
                        .items
                        .push(Input::Fail(format!("{e} (values: {})", vals.name)));
                    return false;
                }
            };
            let line = match &pt {
                RawRow::Text { line, .. } => *line,
                RawRow::Parsed(p) => p.line,
            };
            pts_last = Some(line);
            let row = vals.next_raw_for(&pts_name, line, n, &mut chunk.text);
            let grow = match (&row, grads.as_mut()) {
                (Ok(_), Some(g)) => Some(g.next_raw_for(&pts_name, line, n, &mut chunk.text)),
                _ => None,
            };
            let failed = row.is_err() || grow.as_ref().is_some_and(Result::is_err);
            chunk.items.push(Input::Point(Box::new(PointRows {
                index: n,
                judged: n >= lo,
                pt,
                row,
                grow,
            })));
            n += 1;
            if failed {
                return false;
            }
        }
        bar.set_position(reader.bytes_read());
        bar.set_message(format!("{n} points"));
        n < hi
    };
    // work: a chunk's rows parsed and judged by a judge of its own (chunks run in parallel);
    // write: the judges merged in input order, the first error (of the earliest point) stops
    let first = |chunk: &Lots| chunk.items.iter().find_map(Input::index).unwrap_or(0);
    let judge_chunk = |j: &mut Judge, chunk: Lots| {
        let Lots { text, items } = chunk;
        items
            .into_iter()
            .try_for_each(|item| ctx.judge(j, item, &text))
    };
    let failed = judge_chunks(&pool, &mut judge, read, first, judge_chunk);
    bar.finish_and_clear();
    if let Some(msg) = failed {
        return usage_error(&msg);
    }
    if last {
        if let Err(msg) = vals.finish(&pts_name, n, pts_last) {
            return usage_error(&msg);
        }
        if let Some(g) = grads.as_mut() {
            if let Err(msg) = g.finish(&pts_name, n, pts_last) {
                return usage_error(&msg);
            }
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

/// A chunk of the lockstep read of `check`: the rows' text (of PTS, VALS and GRADS) and
/// the rows.
#[derive(Default)]
struct Lots {
    text: Vec<u8>,
    items: Vec<Input>,
}

impl Chunk for Lots {
    fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
}

/// One row of the lockstep read of `check`.
enum Input {
    /// A point: its rows cut, with their text in the chunk's.
    Point(Box<PointRows>),
    /// A read error: the input ends here.
    Fail(String),
}

/// The rows of one point of [`Input::Point`], cut but not parsed: PTS's, then VALS's (or
/// the error cutting it, or its absence), then with `--gradients` GRADS's. Their errors
/// are reported in the order of the sequential read: PTS, VALS, then GRADS after the
/// point's values are judged.
struct PointRows {
    /// The 0-based index of the point in PTS.
    index: u64,
    /// Whether it is in the slice (else its rows are only parsed, as the whole run does).
    judged: bool,
    pt: RawRow<Rational>,
    row: Result<RawValues, String>,
    grow: Option<Result<RawValues, String>>,
}

impl Input {
    fn index(&self) -> Option<u64> {
        match self {
            Input::Point(p) if p.judged => Some(p.index),
            _ => None,
        }
    }
}

/// What judging one point needs besides the judge.
struct PointContext<'a> {
    pts_name: &'a str,
    vals_name: &'a str,
    grads_name: Option<String>,
    /// The parsers of the rows of PTS, VALS and GRADS.
    pts: RowParser,
    vals: ValuesParser,
    grads: Option<ValuesParser>,
    n_v: usize,
    n_r: usize,
    parsed: &'a polardual::io::Parsed<Rational>,
    order: &'a polardual::io::InputOrder<Rational>,
    eval: &'a polardual::wachspress::Wachspress<Rational>,
    wopts: polardual::wachspress::Options,
    /// The closed form enclosed (`--tol certified`).
    form: Option<&'a polardual::oracle::certified::ClosedForm<Enc>>,
}

impl PointContext<'_> {
    /// Judges one point (exact coordinates, then the values, then the gradients); the
    /// error is the one `error:` line's text.
    /// Judges one point (parses its rows, then the exact coordinates, then the values, then
    /// the gradients); `text` is the chunk's text; the error is the one `error:` line's text.
    fn judge(&self, judge: &mut Judge, item: Input, text: &[u8]) -> Result<(), String> {
        let p = match item {
            Input::Point(p) => p,
            Input::Fail(msg) => return Err(msg),
        };
        let pt = self
            .pts
            .parse(p.pt, text)
            .map_err(|e| format!("{e} (values: {})", self.vals_name))?;
        let pts_at = format!("{}:{}", self.pts_name, pt.line);
        let values_of = |r: RawValues, parser: &ValuesParser| {
            parser
                .parse(r, text)
                .map_err(|e| format!("{e} (the values of the point at {pts_at})"))
        };
        let row = values_of(p.row?, &self.vals)?;
        let grow = match (p.grow, &self.grads) {
            (Some(g), Some(parser)) => Some(g.and_then(|r| values_of(r, parser))),
            _ => None,
        };
        if !p.judged {
            // a row before the slice: only read, its errors reported as the whole run does
            return match grow {
                Some(Err(msg)) => Err(msg),
                _ => Ok(()),
            };
        }
        let (n_v, n_r) = (self.n_v, self.n_r);
        let vals_at = format!("{}:{}", self.vals_name, row.line);
        let c = match self.eval.coordinates(&pt.coords, &self.wopts) {
            Ok(c) => c,
            Err(e) => {
                let msg = self.parsed.coord_error_message(&pts_at, &e, self.order);
                return Err(format!("{msg} (values: {vals_at})"));
            }
        };
        let r = self.order.report(&c);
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
            return Err(format!(
                "{vals_at}: the row has {} values, expected {n_v}{with_rays}: one per input vertex row of {} (the values of the point at {pts_at})",
                given.len(),
                self.parsed.file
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
        let added = match self.form {
            None => judge.add_sample(&sample),
            Some(form) => {
                let bands = polardual::oracle::certified::enclosures(
                    form, self.eval, &pt.coords, c.location, &c.face,
                )
                .map(|b| self.order.by_vertex(&b, &(0.0, 0.0)));
                judge.add_certified(&sample, bands.as_deref())
            }
        };
        if let Err(e) = added {
            return Err(oracle_message(&e, &vals_at, &pts_at));
        }
        if let (Some(grow), Some(gname)) = (grow, &self.grads_name) {
            let grow = grow?;
            let g_at = format!("{gname}:{}", grow.line);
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
                        return Err(oracle_message(&e, &g_at, &pts_at));
                    }
                }
                _ => judge.skip_gradients(),
            }
        }
        Ok(())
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
