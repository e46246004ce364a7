//! `check --golden OUT.json --values VALS [--tol T] [--relative] [--weights] [--json]`: judges
//! another implementation's values against a golden file's exact coordinates, without
//! recomputing anything. The golden file is read whole (bounded by `--max-input-bytes`)
//! and validated; VALS is streamed row by row, in lockstep with the golden's points.

use super::common::{
    emit, judge_chunks, open_stream_send, thread_pool, usage_error, Chunk, Limits, Shard, CHUNK,
    CHUNK_BYTES, LIMITS,
};
use super::coords::progress_bar;
use polardual::oracle::golden::read_golden_file;
use polardual::oracle::golden::GoldenFile;
use polardual::oracle::{Judge, Options, RawValues, Sample, ValuesReader, ValuesRow};
use polardual::{Rational, Scalar};

use std::path::Path;
use std::process::ExitCode;

/// `check --golden GOLDEN --values VALS`: exit 0 when every point is within the tolerance,
/// 1 when some point is not, 2 on bad input (an invalid golden file, an unreadable value,
/// a row of the wrong length, a missing or extra row — naming both files and lines).
///
/// A VALS row has one value per vertex of the golden file (`polytope.vertices`, in order),
/// or, for a polyhedron with rays, optionally followed by one per ray
/// (`ray_coordinates`).
///
/// With `shard`, only the golden's points of that slice are judged, against the same rows
/// of VALS (which still holds one row per point of the whole golden file; the rows before
/// the slice are read and skipped). The work runs on `threads` threads (`None`: one per
/// core) with the same report for every number.
pub(crate) fn run(
    golden: &Path,
    values: &Path,
    opts: Options,
    json: bool,
    threads: Option<usize>,
    shard: Option<Shard>,
) -> ExitCode {
    let limit = LIMITS.get_or_init(Limits::default).read.max_file_bytes;
    let pool = match thread_pool(threads) {
        Ok(p) => p,
        Err(code) => return code,
    };
    // the golden's points are validated on the pool's threads too
    let mut file = match pool.install(|| read_golden_file(golden, limit)) {
        Ok(f) => f,
        Err(e) => return usage_error(&e.to_string()),
    };
    let gname = if golden.as_os_str() == "-" {
        "<stdin>".to_string()
    } else {
        golden.display().to_string()
    };
    let g = &file.golden;
    if values.as_os_str() == "-" && golden.as_os_str() == "-" {
        return usage_error("--golden and --values cannot both be standard input");
    }
    let (vname, src) = match open_stream_send(values) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let total = g.points.len();
    let (lo, hi, last) = match shard {
        None => (0, total, true),
        Some(s) => {
            let r = s.range(total as u64);
            (r.start as usize, r.end as usize, s.is_last())
        }
    };
    let ctx = RowContext {
        file: &file,
        gname: &gname,
        vname: &vname,
    };
    let bar = progress_bar(values);
    let mut judge = Judge::new(opts).fresh_at(lo as u64);
    let mut reader = ValuesReader::new(&vname, src);
    let parser = reader.row_parser();
    let mut k = 0usize;
    // read: the rows of VALS, a chunk of rows cut (not parsed) at a time; rows before the
    // slice are cut too, and only parsed (the last shard reads on to the end, where an
    // extra row is an error)
    let read = |chunk: &mut Rows| {
        while chunk.items.len() < CHUNK && chunk.text.len() < CHUNK_BYTES && (last || k < hi) {
            let row = match reader.next_raw(&mut chunk.text) {
                None => return false,
                Some(Ok(row)) => row,
                Some(Err(e)) => {
                    chunk.items.push(Err(e.to_string()));
                    return false;
                }
            };
            // a row beyond the golden's points is judged as an error (after it parses)
            chunk.items.push(Ok((k, k >= lo, row)));
            k += 1;
            if k > total {
                return false;
            }
        }
        bar.set_position(reader.bytes_read());
        bar.set_message(format!("{k} points"));
        last || k < hi
    };
    // work: a chunk's rows parsed and judged by a judge of its own (chunks run in parallel);
    // write: merged in order, the first error (of the earliest row) stops
    let first = |chunk: &Rows| {
        chunk
            .items
            .iter()
            .find_map(|r| r.as_ref().ok().filter(|r| r.1))
            .map_or(0, |r| r.0 as u64)
    };
    let judge_chunk = |j: &mut Judge, chunk: Rows| {
        let Rows { text, items } = chunk;
        items.into_iter().try_for_each(|item| {
            let (k, judged, raw) = item?;
            let row = parser.parse(raw, &text).map_err(|e| e.to_string())?;
            if judged || k >= total {
                ctx.judge(j, k, &row)?;
            }
            Ok(())
        })
    };
    let failed = judge_chunks(&pool, &mut judge, read, first, judge_chunk);
    bar.finish_and_clear();
    if let Some(msg) = failed {
        return usage_error(&msg);
    }
    if k < hi {
        let gline = file.point_lines.get(k).copied().unwrap_or(0);
        return usage_error(&format!(
            "{vname}: ends after {k} rows, but {gname} has {} points (point {k} is on {gname}:{gline})",
            g.points.len()
        ));
    }
    // the golden's points freed on the pool's threads (a few per cent of the run, on one
    // thread otherwise)
    let points = std::mem::take(&mut file.golden.points);
    pool.install(|| {
        use rayon::prelude::*;
        points.into_par_iter().with_min_len(256).for_each(drop)
    });
    let report = judge.report();
    if json {
        emit(&format!(
            "{}\n",
            serde_json::to_string_pretty(&report.to_json()).unwrap_or_default()
        ));
    } else {
        let mut out = Vec::new();
        let _ = report.write_text(&mut out);
        emit(&String::from_utf8_lossy(&out));
    }
    if report.passed() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// A chunk of VALS cut by the reading stage: the rows' text and the rows (0-based index,
/// whether it is in the slice, the row cut), or the read error that ends the input.
#[derive(Default)]
struct Rows {
    text: Vec<u8>,
    items: Vec<Result<(usize, bool, RawValues), String>>,
}

impl Chunk for Rows {
    fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
}

/// What judging one row of VALS needs besides the judge.
struct RowContext<'a> {
    file: &'a GoldenFile,
    gname: &'a str,
    vname: &'a str,
}

impl RowContext<'_> {
    /// Judges row `k` of VALS against point `k` of the golden file; the error is the one
    /// `error:` line's text.
    fn judge(&self, judge: &mut Judge, k: usize, row: &ValuesRow) -> Result<(), String> {
        let (gname, vname) = (self.gname, self.vname);
        let g = &self.file.golden;
        let n = g.polytope.vertices.len();
        let r = g.polytope.rays.len();
        let (Some(pt), Some(&gline)) = (g.points.get(k), self.file.point_lines.get(k)) else {
            return Err(format!(
                "{vname}:{}: row {} of the values has no point in {gname}, which has {} points",
                row.line,
                k + 1,
                g.points.len()
            ));
        };
        // the values, then the ray coefficients: a `rays` section of a `coords` row, or
        // n + r plain values
        let mut given = row.values.clone();
        if let Some(rays) = &row.rays {
            given.extend(rays.iter().cloned());
        }
        let expected: Vec<Rational> = if r > 0 && given.len() == n + r {
            pt.coordinates
                .iter()
                .chain(&pt.ray_coordinates)
                .cloned()
                .collect()
        } else if given.len() == n && row.rays.is_none() {
            pt.coordinates.clone()
        } else {
            let expected = if r > 0 {
                format!("{n} (one per vertex) or {} (then one per ray)", n + r)
            } else {
                format!("{n} (one per vertex)")
            };
            return Err(format!(
                "{vname}:{}: the row has {} values, expected {expected} for point {k} on {gname}:{gline}",
                row.line,
                given.len()
            ));
        };
        let mut wsum = Rational::zero();
        for w in &pt.weights {
            wsum.add_assign(w);
        }
        let sample = Sample {
            x: &pt.x,
            expected: &expected,
            given: &given,
            vertex_entries: Some(n),
            weight_sum: Some(&wsum),
            location: Some(pt.location),
            lines: Some((gline, row.line)),
        };
        if let Err(e) = judge.add_sample(&sample) {
            return Err(format!(
                "{vname}:{}: {e} (the point on {gname}:{gline})",
                row.line
            ));
        }
        // gradients, when the row has them (`coords --gradient` output) and the golden too
        match (&row.gradients, &pt.gradients) {
            (Some(gv), Some(ge)) if !gv.is_empty() => {
                if let Err(e) = judge.add_gradients_at(
                    &pt.x,
                    ge,
                    gv,
                    Some(pt.location),
                    Some((gline, row.line)),
                ) {
                    return Err(format!(
                        "{vname}:{}: {e} (the point on {gname}:{gline})",
                        row.line
                    ));
                }
            }
            (Some(_), _) => judge.skip_gradients(),
            (None, _) => {}
        }
        Ok(())
    }
}
