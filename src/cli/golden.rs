//! `golden FILE --points PTS -o OUT.json [--gradient] [--extend] [--note TEXT]...`: an exact
//! golden file (`docs/GOLDEN.md`), written atomically, the points streamed from PTS.

use super::common::{load_wachspress, open_stream, usage_error, Loaded};
use super::coords::{point_origin, progress_bar};
use polardual::io::{check_output, write_atomic, PointReader};
use polardual::oracle::golden::{
    golden_point, golden_polytope, write_head, write_point, write_tail, Golden, GoldenOptions,
    Provenance,
};
use polardual::Rational;
use std::path::PathBuf;
use std::process::ExitCode;

/// The arguments of `golden`.
pub(crate) struct GoldenArgs {
    pub(crate) file: PathBuf,
    pub(crate) points: PathBuf,
    pub(crate) output: PathBuf,
    pub(crate) opts: GoldenOptions,
    pub(crate) notes: Vec<String>,
    pub(crate) max_simplices: usize,
}

/// `golden FILE --points PTS -o OUT.json`: exit 0 when written, 2 on bad input (nothing
/// written then: an existing OUT keeps its content).
pub(crate) fn golden(a: &GoldenArgs) -> ExitCode {
    let inputs = [a.file.as_path(), a.points.as_path()];
    // before any work: OUT may be written and is not an input
    if let Err(e) = check_output(&a.output, &inputs, false) {
        return usage_error(&e.to_string());
    }
    let Loaded {
        parsed,
        p,
        order,
        eval,
    } = match load_wachspress(&a.file, a.max_simplices) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let (name, src) = match open_stream(&a.points) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let head = Golden {
        polardual: env!("CARGO_PKG_VERSION").to_string(),
        provenance: Provenance {
            input: parsed.file.clone(),
            points: name.clone(),
            notes: a.notes.clone(),
        },
        polytope: golden_polytope(&p, &order, &parsed.rows),
        options: a.opts,
        points: Vec::new(),
    };
    let with_rays = !head.polytope.rays.is_empty();
    let bar = progress_bar(&a.points);
    let mut reader = PointReader::<_, Rational>::new(&name, src, Some(parsed.dim));
    // the first bad point: its message, reported instead of the write's error
    let mut failure: Option<String> = None;
    let written = write_atomic(&a.output, &inputs, false, |w| {
        write_head(w, &head)?;
        let mut n = 0usize;
        while let Some(item) = reader.next() {
            let pt = match item {
                Ok(pt) => pt,
                Err(e) => {
                    failure = Some(e.to_string());
                    return Err(std::io::Error::other("bad point"));
                }
            };
            let gp = match golden_point(&eval, &order, &pt.coords, &a.opts) {
                Ok(gp) => gp,
                Err(e) => {
                    let origin = point_origin(Some((&name, pt.line)));
                    failure = Some(parsed.coord_error_message(&origin, &e, &order));
                    return Err(std::io::Error::other("bad point"));
                }
            };
            write_point(w, n, &gp, &a.opts, with_rays)?;
            n += 1;
            if n.is_multiple_of(512) {
                bar.set_position(reader.bytes_read());
                bar.set_message(format!("{n} points"));
            }
        }
        write_tail(w, n)
    });
    bar.finish_and_clear();
    match (failure, written) {
        (Some(msg), _) => usage_error(&msg),
        (None, Err(e)) => usage_error(&e.to_string()),
        (None, Ok(())) => ExitCode::SUCCESS,
    }
}
