//! OFF reader (Geomview's Object File Format, ASCII): the polytope is the convex hull of
//! the vertices; face lines are checked for shape and otherwise ignored.
//!
//! ```text
//! OFF                 optional header word (also `4OFF`: 4D, `nOFF`: dimension follows)
//! nv nf ne            counts (ne optional and ignored); may follow the header word on its line
//! x y z               nv vertex lines of exactly d numbers (d = 3 unless 4OFF / nOFF)
//! k i1 … ik …         nf face lines: k, then k vertex indices < nv (extra tokens, e.g.
//!                     colours, ignored)
//! ```
//!
//! `#` starts a comment up to the end of the line; blank lines are skipped; anything after
//! the last face is ignored. Numbers are read exactly
//! ([`parse_number`](super::parse_number)). Variants with colours, normals or texture
//! coordinates per vertex (`COFF`, `NOFF`, `STOFF`, …) and `OFF BINARY` are rejected.

use super::cdd::parse_count;
use super::error::{ErrorKind, ParseError};
use super::number::{parse_number_with, snippet};
use super::{Parsed, ReadLimits, Rows};
use crate::polytope::Generator;
use crate::scalar::ExactScalar;

/// Reads an OFF file with the default [`ReadLimits`]: all vertices as points.
pub fn read_off<Q: ExactScalar>(text: &str) -> Result<Parsed<Q>, ParseError> {
    read_off_with(text, &ReadLimits::default())
}

/// [`read_off`] with explicit limits.
pub fn read_off_with<Q: ExactScalar>(
    text: &str,
    limits: &ReadLimits,
) -> Result<Parsed<Q>, ParseError> {
    // Non-blank lines with comments removed, with their 1-based numbers.
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.split('#').next().unwrap_or("")))
        .filter(|(_, l)| !l.trim().is_empty());
    let last_line = text.lines().count().max(1);

    let Some((first_no, first)) = lines.next() else {
        return Err(ParseError::nowhere(ErrorKind::Empty));
    };
    let mut toks: Vec<&str> = first.split_ascii_whitespace().collect();
    let mut count_no = first_no;
    let mut dim = 3;
    let header_word = toks.first().copied().unwrap_or("");
    let has_header = header_word.chars().any(|c| c.is_ascii_alphabetic());
    if has_header {
        match header_word {
            "OFF" => {}
            "4OFF" => dim = 4,
            "nOFF" => {}
            _ => {
                return Err(ParseError::at(
                    first_no,
                    ErrorKind::BadHeader {
                        reason: format!(
                            "`{}` is not a supported OFF header (OFF, 4OFF or nOFF; no colours, normals or texture coordinates)",
                            snippet(header_word, 40)
                        ),
                    },
                ))
            }
        }
        toks.remove(0);
        if toks
            .first()
            .is_some_and(|t| t.eq_ignore_ascii_case("BINARY"))
        {
            return Err(ParseError::at(
                first_no,
                ErrorKind::BadHeader {
                    reason: "binary OFF is not supported".into(),
                },
            ));
        }
        if toks.is_empty() {
            match lines.next() {
                Some((no, l)) => {
                    count_no = no;
                    toks = l.split_ascii_whitespace().collect();
                }
                None => {
                    return Err(ParseError::at(
                        last_line,
                        ErrorKind::BadHeader {
                            reason: "the file ends before the counts `nv nf ne`".into(),
                        },
                    ))
                }
            }
        }
        if header_word == "nOFF" {
            // The dimension is the first word after the header.
            let d = parse_count(
                toks.first().copied().unwrap_or(""),
                "the dimension of nOFF",
                count_no,
                limits.max_columns.saturating_sub(1),
                false,
                false,
            )?;
            dim = d;
            if !toks.is_empty() {
                toks.remove(0);
            }
            if toks.is_empty() {
                match lines.next() {
                    Some((no, l)) => {
                        count_no = no;
                        toks = l.split_ascii_whitespace().collect();
                    }
                    None => {
                        return Err(ParseError::at(
                            last_line,
                            ErrorKind::BadHeader {
                                reason: "the file ends before the counts `nv nf ne`".into(),
                            },
                        ))
                    }
                }
            }
        }
    }
    if !(2..=3).contains(&toks.len()) {
        return Err(ParseError::at(
            count_no,
            ErrorKind::BadHeader {
                reason: format!("expected the counts `nv nf ne`, found {} words", toks.len()),
            },
        ));
    }
    let nv = parse_count(
        toks[0],
        "the vertex count",
        count_no,
        limits.max_rows,
        false,
        false,
    )?;
    let nf = parse_count(
        toks[1],
        "the face count",
        count_no,
        limits.max_rows,
        true,
        false,
    )?;
    if let Some(ne) = toks.get(2) {
        parse_count(ne, "the edge count", count_no, usize::MAX, true, false)?;
    }

    let mut gens = Vec::new();
    let mut row_lines = Vec::new();
    while row_lines.len() < nv {
        let row = row_lines.len();
        let Some((no, l)) = lines.next() else {
            return Err(ParseError::at(
                last_line,
                ErrorKind::TooFewRows {
                    expected: nv,
                    got: row,
                    at_eof: true,
                },
            ));
        };
        let got = l.split_ascii_whitespace().take(dim + 1).count();
        if got != dim {
            return Err(ParseError::at(
                no,
                ErrorKind::WrongEntryCount {
                    row,
                    expected: dim,
                    got: l.split_ascii_whitespace().count(),
                },
            ));
        }
        let mut v = Vec::with_capacity(dim);
        for (entry, tok) in l.split_ascii_whitespace().enumerate() {
            let x = parse_number_with::<Q>(tok, &limits.number)
                .map_err(|error| ParseError::at(no, ErrorKind::BadNumber { row, entry, error }))?;
            v.push(x);
        }
        gens.push(Generator::Point(v));
        row_lines.push(no);
    }
    for f in 0..nf {
        let Some((no, l)) = lines.next() else {
            return Err(ParseError::at(
                last_line,
                ErrorKind::BadFace {
                    reason: format!("expected {nf} faces, the file ends after {f}"),
                },
            ));
        };
        let bad = |reason: String| ParseError::at(no, ErrorKind::BadFace { reason });
        let mut it = l.split_ascii_whitespace();
        let k = it
            .next()
            .and_then(|t| t.parse::<usize>().ok())
            .ok_or_else(|| {
                bad("the first word must be the number of vertices of the face".into())
            })?;
        for j in 0..k {
            match it.next().map(|t| t.parse::<usize>()) {
                Some(Ok(i)) if i < nv => {}
                Some(_) => {
                    return Err(bad(format!(
                        "vertex index {} is not an integer in 0..{nv}",
                        j + 1
                    )))
                }
                None => return Err(bad(format!("{k} vertex indices announced, {j} given"))),
            }
        }
    }
    Ok(Parsed {
        file: "<input>".to_string(),
        dim,
        rows: Rows::Generators(gens),
        lines: row_lines,
        linearity: Vec::new(),
    })
}
