//! `verify --emit DIR`: the built-in corpus written as files, so that the command-line
//! tool can be run on it and its output re-checked by the independent checker in
//! `proofs/checker` (see `proofs/check-corpus.sh`, run by CI).
//!
//! For every case of dimension 2 to [`super::COORDINATE_CHECKS_MAX_DIM`] named `NAME`:
//! - `NAME.ext` or `NAME.ine`: the input rows (cdd format);
//! - `NAME.points`: the sample points of [`super::sample_points`] (interior, boundary,
//!   vertices), one per line, for `coords --points`;
//! - `NAME.cone.ext` and `NAME.cone.vector`: the tangent cone at the first vertex (rays)
//!   and an interior vector of it, for `cone --vector`;
//! - bounded cases only: `NAME.cdv.ext`, the vertices translated so that 0 is interior
//!   ([`super::centred`]), for `cdv --certificate`.

use super::{centred, interior_point, sample_points, tangent_cone, COORDINATE_CHECKS_MAX_DIM};
use crate::corpus::{corpus, CaseInput};
use crate::io::{write_atomic, write_ext_rows, write_ine_rows};
use crate::polytope::{Generator, Polytope};
use crate::scalar::{Rational, Scalar};
use std::path::Path;

fn row(v: &[Rational]) -> String {
    v.iter()
        .map(Scalar::to_exact_string)
        .collect::<Vec<_>>()
        .join(" ")
}

/// Writes the corpus files into `dir` (created if missing; an existing path that is not a
/// directory is refused); returns the number of cases written. Each file is written
/// atomically ([`write_atomic`]): a failed write leaves an earlier version of that file as
/// it was. Errors are I/O errors or a case that does not build (a bug: `verify` fails too).
pub fn emit_corpus(dir: &Path) -> Result<usize, String> {
    if let Ok(m) = std::fs::metadata(dir) {
        if !m.is_dir() {
            return Err(format!(
                "{}: --emit expects a directory (created if missing), and this is an existing file",
                dir.display()
            ));
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let write = |name: String, text: String| {
        let path = dir.join(&name);
        write_atomic(&path, &[], false, |w| w.write_all(text.as_bytes())).map_err(|e| e.to_string())
    };
    let mut count = 0;
    for case in corpus() {
        let Some(d) = case.input.dim() else { continue };
        if !(2..=COORDINATE_CHECKS_MAX_DIM).contains(&d) {
            continue;
        }
        let built = match &case.input {
            CaseInput::Generators(rows) => {
                write(format!("{}.ext", case.name), write_ext_rows(d, rows))?;
                Polytope::from_generators(rows)
            }
            CaseInput::Inequalities(rows) => {
                write(format!("{}.ine", case.name), write_ine_rows(d, rows))?;
                Polytope::from_inequalities(rows)
            }
        };
        let p = built.map_err(|e| format!("case {}: {e}", case.name))?;
        let pts: Vec<String> = sample_points(&p).iter().map(|(_, x)| row(x)).collect();
        write(format!("{}.points", case.name), pts.join("\n") + "\n")?;
        let cone = tangent_cone(&p, 0)?;
        let rays: Vec<Generator<Rational>> =
            cone.rays().iter().cloned().map(Generator::Ray).collect();
        write(format!("{}.cone.ext", case.name), write_ext_rows(d, &rays))?;
        let v: Vec<Rational> = interior_point(&p)
            .iter()
            .zip(&p.vertices()[0])
            .map(|(a, b)| a.sub(b))
            .collect();
        write(format!("{}.cone.vector", case.name), row(&v) + "\n")?;
        if p.is_bounded() {
            let c = centred(&p)?;
            let pts: Vec<Generator<Rational>> =
                c.vertices().iter().cloned().map(Generator::Point).collect();
            write(format!("{}.cdv.ext", case.name), write_ext_rows(d, &pts))?;
        }
        count += 1;
    }
    Ok(count)
}
