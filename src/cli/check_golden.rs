//! `check --golden OUT.json --values VALS [--tol T] [--relative] [--weights] [--json]`: judges
//! another implementation's values against a golden file's exact coordinates, without
//! recomputing anything. The golden file is read whole (bounded by `--max-input-bytes`)
//! and validated; VALS is streamed row by row, in lockstep with the golden's points.

use super::common::{emit, open_stream, usage_error, Limits, LIMITS};
use super::coords::progress_bar;
use polardual::oracle::golden::read_golden_file;
use polardual::oracle::{Judge, Options, Sample, ValuesReader};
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
pub(crate) fn run(golden: &Path, values: &Path, opts: Options, json: bool) -> ExitCode {
    let limit = LIMITS.get_or_init(Limits::default).read.max_file_bytes;
    let file = match read_golden_file(golden, limit) {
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
    let (vname, src) = match open_stream(values) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let n = g.polytope.vertices.len();
    let r = g.polytope.rays.len();
    let bar = progress_bar(values);
    let mut judge = Judge::new(opts);
    let mut reader = ValuesReader::new(&vname, src);
    let mut k = 0usize;
    while let Some(item) = reader.next() {
        let row = match item {
            Ok(row) => row,
            Err(e) => {
                bar.finish_and_clear();
                return usage_error(&e.to_string());
            }
        };
        let (Some(pt), Some(&gline)) = (g.points.get(k), file.point_lines.get(k)) else {
            bar.finish_and_clear();
            return usage_error(&format!(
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
            bar.finish_and_clear();
            let expected = if r > 0 {
                format!("{n} (one per vertex) or {} (then one per ray)", n + r)
            } else {
                format!("{n} (one per vertex)")
            };
            return usage_error(&format!(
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
            bar.finish_and_clear();
            return usage_error(&format!(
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
                    bar.finish_and_clear();
                    return usage_error(&format!(
                        "{vname}:{}: {e} (the point on {gname}:{gline})",
                        row.line
                    ));
                }
            }
            (Some(_), _) => judge.skip_gradients(),
            (None, _) => {}
        }
        k += 1;
        if k.is_multiple_of(512) {
            bar.set_position(reader.bytes_read());
            bar.set_message(format!("{k} points"));
        }
    }
    bar.finish_and_clear();
    if k < g.points.len() {
        let gline = file.point_lines.get(k).copied().unwrap_or(0);
        return usage_error(&format!(
            "{vname}: ends after {k} rows, but {gname} has {} points (point {k} is on {gname}:{gline})",
            g.points.len()
        ));
    }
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
