//! cdd `.ext` / `.ine` reader.
//!
//! Layout (as in cddlib):
//!
//! ```text
//! * free text before `begin`: comments, `filename: …`, titles, blank lines
//! V-representation            (or H-representation; optional if the caller gives a hint)
//! linearity k i1 … ik         (optional; 1-based row numbers)
//! begin
//! m n numtype                 (numtype: integer | rational | real; m may be lrs's `*****`)
//! m rows of n numbers each, as one stream of numbers: a row may continue on the next line
//! end
//! options after `end`: `linearity` as before `begin`, `hull` (below); the rest is ignored
//! ```
//!
//! The options that change the polyhedron are read as cddlib and lrslib read them:
//! `linearity k i1 … ik` (also spelled `equality` or `partial_enum`, cddlib's synonyms)
//! before `begin` or after `end` (both cddlib and lrs read it there; given more than once,
//! in either place, the lines must list the same rows: cddlib takes their union, lrs the
//! last one, so other lists are an error); lrs's `hull` before `begin`, alone on its line,
//! is the V keyword; lrs's
//! `nonnegative` before `begin` adds the rows `x_i ≥ 0` (`0 e_i`) after the file's rows
//! (H only; their line is that of `nonnegative`). cddlib's `hull` after `end` (which reads
//! the rows as a V-representation, where lrs ignores it) is refused for an
//! H-representation, so that no reading of the file is silently chosen. Other options
//! (`maximize`, `minimize`, `incidence`, lrs's `project`, `printcobasis`, …) do not change
//! the polyhedron and are ignored.
//!
//! Before `begin`, a line counts as the keyword or `linearity` only if that is its first
//! word (`begin`, `end`, keywords and numtypes are matched case-insensitively); lines
//! starting with `*` are comments. The header `m n numtype` is one line. After it, as
//! cddlib reads them, the numbers form one stream regardless of line breaks (cddlib's own
//! `kkd*.ine` examples wrap long rows): every `n` consecutive numbers are a row, until the
//! word `end`; blank lines and `*` lines are skipped. Each number is in the syntax of
//! [`parse_number`](super::parse_number) under every numtype (tolerant and exact). The
//! header `***** n numtype` that lrs writes (the row count unknown) means: rows until
//! `end`. A row's source line is the line of its first entry; an error names the line of
//! the token where it is detected (a bad number, a row beyond `m`), and a short last row
//! the line of `end`.
//!
//! V rows `t v…`: `t = 0` is the ray `v`, `t > 0` the point `v/t` (cdd's homogeneous
//! form; usually `t = 1`), `t < 0` an error. H rows `b c…` mean `b + c·y ≥ 0`, i.e. the
//! [`Inequality`] `{ a: −c, b }`.

use super::error::{ErrorKind, ParseError};
use super::number::{parse_number_with, snippet};
use super::{Kind, Parsed, ReadLimits, Rows};
use crate::polytope::{Generator, Inequality};
use crate::scalar::ExactScalar;
use std::cmp::Ordering;

/// The value `p/q` of a short integer `[-]digits` or fraction `[-]digits/digits` (at most
/// 18 digits in each part, within `max_digits`, `q ≠ 0`) as machine integers, the same
/// value [`parse_number_with`] gives; `None` for anything else, which that parser then reads
/// (or rejects with its message).
fn short_ratio(tok: &str, max_digits: usize) -> Option<(i128, i128)> {
    fn digits(s: &[u8], max_digits: usize) -> Option<i128> {
        if s.is_empty() || s.len() > 18 || s.len() > max_digits {
            return None;
        }
        let mut v: i128 = 0;
        for &b in s {
            if !b.is_ascii_digit() {
                return None;
            }
            v = v * 10 + i128::from(b - b'0');
        }
        Some(v)
    }
    let b = tok.as_bytes();
    let (negative, body) = match b.first()? {
        b'-' => (true, &b[1..]),
        _ => (false, b),
    };
    let (p, q) = match body.iter().position(|&c| c == b'/') {
        Some(k) => (
            digits(&body[..k], max_digits)?,
            digits(&body[k + 1..], max_digits)?,
        ),
        None => (digits(body, max_digits)?, 1),
    };
    if q == 0 {
        return None;
    }
    Some((if negative { -p } else { p }, q))
}

fn is_comment(line: &str) -> bool {
    line.trim_start().starts_with('*')
}

/// `linearity` or its cddlib synonyms `equality` and `partial_enum`.
fn is_linearity_word(w: &str) -> bool {
    ["linearity", "equality", "partial_enum"]
        .iter()
        .any(|t| w.eq_ignore_ascii_case(t))
}

/// The error of a second linearity line (before `begin` or after `end`) that lists other
/// rows than the first: cddlib takes the union of all of them, lrs the last one.
fn second_linearity(no: usize) -> ParseError {
    ParseError::at(
        no,
        ErrorKind::BadLinearity {
            reason: "a second `linearity` line lists other rows than the first (cddlib takes their union, lrs the last one)".into(),
        },
    )
}

/// The 0-based row indices of `linearity k i1 … ik` (`toks`: the words after the keyword,
/// on line `lno`), each in `1..=bound`; sorted, without repetitions.
fn parse_linearity(lno: usize, toks: &[&str], bound: usize) -> Result<Vec<usize>, ParseError> {
    let bad = |reason: String| ParseError::at(lno, ErrorKind::BadLinearity { reason });
    let Some(k_text) = toks.first() else {
        return Err(bad("expected `linearity k i1 … ik`".into()));
    };
    let k: usize = match k_text.parse::<usize>() {
        Ok(k) => k,
        Err(_) => {
            return Err(bad(format!(
                "the count k must be a non-negative integer, found `{}`",
                snippet(k_text, 40)
            )))
        }
    };
    let idx = &toks[1..];
    if idx.len() != k {
        return Err(bad(format!(
            "the count says {k} indices but {} follow",
            idx.len()
        )));
    }
    let mut linearity = Vec::with_capacity(k);
    for t in idx {
        match t.parse::<usize>() {
            Ok(i) if (1..=bound).contains(&i) => linearity.push(i - 1),
            _ => {
                return Err(ParseError::at(
                    lno,
                    ErrorKind::LinearityOutOfRange {
                        index: snippet(t, 40),
                        m: bound,
                    },
                ))
            }
        }
    }
    linearity.sort_unstable();
    linearity.dedup();
    Ok(linearity)
}

fn first_word(line: &str) -> Option<&str> {
    line.split_ascii_whitespace().next()
}

fn is_numtype(w: &str) -> bool {
    ["integer", "rational", "real"]
        .iter()
        .any(|t| w.eq_ignore_ascii_case(t))
}

/// lrs's header `***** n numtype` (the row count unknown): stars only, then two words, the
/// last a numtype.
fn is_lrs_header(line: &str) -> bool {
    let w: Vec<&str> = line.split_ascii_whitespace().take(4).collect();
    w.len() == 3 && w[0].bytes().all(|b| b == b'*') && is_numtype(w[2])
}

/// A last row with fewer than `n` entries, found at `end` or at the end of the file.
fn short_row(
    line: usize,
    row: usize,
    start: usize,
    expected: usize,
    got: usize,
    at_eof: bool,
) -> ParseError {
    ParseError::at(
        line,
        ErrorKind::ShortLastRow {
            row,
            start,
            expected,
            got,
            at_eof,
        },
    )
}

/// Parses a count within `limit`: decimal digits (a leading `+` only if `plus_ok`; the
/// value 0 only if `zero_ok`). Shared by the cdd header and the OFF counts.
pub(super) fn parse_count(
    text: &str,
    what: &'static str,
    line: usize,
    limit: usize,
    zero_ok: bool,
    plus_ok: bool,
) -> Result<usize, ParseError> {
    let tok = if plus_ok {
        text.strip_prefix('+').unwrap_or(text)
    } else {
        text
    };
    let bad = || {
        ParseError::at(
            line,
            ErrorKind::BadCount {
                what,
                text: snippet(text, 40),
            },
        )
    };
    if tok.is_empty() || !tok.bytes().all(|b| b.is_ascii_digit()) {
        return Err(bad());
    }
    let significant = tok.trim_start_matches('0');
    if significant.is_empty() && !zero_ok {
        return Err(bad());
    }
    let too_large = || {
        ParseError::at(
            line,
            ErrorKind::LimitExceeded {
                what,
                value: snippet(significant, 40),
                limit,
            },
        )
    };
    if significant.len() > 19 {
        return Err(too_large());
    }
    let v: u64 = if significant.is_empty() {
        0
    } else {
        significant.parse().map_err(|_| too_large())?
    };
    match usize::try_from(v) {
        Ok(v) if v <= limit => Ok(v),
        _ => Err(too_large()),
    }
}

/// Reads a cdd file with the default [`ReadLimits`]. `kind_hint` decides the
/// representation when the file has no `V-representation` / `H-representation` keyword
/// (`.ext` → [`Kind::V`], `.ine` → [`Kind::H`]); a keyword in the file wins over the hint.
///
/// ```
/// use polardual::io::{read_cdd, Rows};
/// use polardual::{Generator, Rational, Scalar};
/// let text = "V-representation\nbegin\n2 3 rational\n1 1/2 0\n0 0 1\nend\n";
/// let p = read_cdd::<Rational>(text, None).unwrap();
/// assert_eq!(p.lines, vec![4, 5]);
/// assert_eq!(p.rows, Rows::Generators(vec![
///     Generator::Point(vec![Rational::from_ratio(1, 2), Rational::from_i64(0)]),
///     Generator::Ray(vec![Rational::from_i64(0), Rational::from_i64(1)]),
/// ]));
/// ```
pub fn read_cdd<Q: ExactScalar>(
    text: &str,
    kind_hint: Option<Kind>,
) -> Result<Parsed<Q>, ParseError> {
    read_cdd_with(text, kind_hint, &ReadLimits::default())
}

/// [`read_cdd`] with explicit limits. Cost: linear in the size of the text plus the
/// size of the numbers; memory proportional to the rows actually present.
pub fn read_cdd_with<Q: ExactScalar>(
    text: &str,
    kind_hint: Option<Kind>,
    limits: &ReadLimits,
) -> Result<Parsed<Q>, ParseError> {
    if text.lines().all(|l| l.trim().is_empty() || is_comment(l)) {
        return Err(ParseError::nowhere(ErrorKind::Empty));
    }
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));

    // Preamble.
    let mut kind: Option<(Kind, usize)> = None;
    // (line, tokens after `linearity`)
    let mut linearity_line: Option<(usize, Vec<&str>)> = None;
    // further linearity lines before `begin`: accepted when they list the same rows
    let mut more_linearity: Vec<(usize, Vec<&str>)> = Vec::new();
    // lrs's `nonnegative` (its line)
    let mut nonnegative: Option<usize> = None;
    let mut begin_line = None;
    for (no, line) in lines.by_ref() {
        if is_comment(line) {
            continue;
        }
        let Some(w) = first_word(line) else { continue };
        // lrs's `hull` option on a line of its own (a title such as "hull of …" stays text)
        let hull = w.eq_ignore_ascii_case("hull") && line.split_ascii_whitespace().count() == 1;
        let this = if w.eq_ignore_ascii_case("V-representation") || hull {
            Some(Kind::V)
        } else if w.eq_ignore_ascii_case("H-representation") {
            Some(Kind::H)
        } else {
            None
        };
        if let Some(k) = this {
            match kind {
                Some((old, _)) if old != k => {
                    return Err(ParseError::at(no, ErrorKind::ConflictingRepresentation))
                }
                _ => kind = Some((k, no)),
            }
        } else if is_linearity_word(w) {
            let toks = line.split_ascii_whitespace().skip(1).collect();
            if linearity_line.is_some() {
                more_linearity.push((no, toks));
            } else {
                linearity_line = Some((no, toks));
            }
        } else if w.eq_ignore_ascii_case("nonnegative") {
            nonnegative = Some(no);
        } else if w.eq_ignore_ascii_case("begin") {
            begin_line = Some(no);
            break;
        }
    }
    let Some(begin_no) = begin_line else {
        return Err(ParseError::nowhere(ErrorKind::NoBegin));
    };
    let kind = match (kind, kind_hint) {
        (Some((k, _)), _) => k,
        (None, Some(k)) => k,
        (None, None) => return Err(ParseError::at(begin_no, ErrorKind::NoRepresentation)),
    };
    if let (Some(no), Kind::V) = (nonnegative, kind) {
        return Err(ParseError::at(
            no,
            ErrorKind::BadOption {
                reason: "lrs's `nonnegative` (the rows x_i ≥ 0) applies to an H-representation, and this is a V-representation".into(),
            },
        ));
    }

    // Header: the first non-blank, non-comment line after `begin` (lrs writes its
    // `***** n numtype`, which looks like a comment, where the row count is unknown).
    let mut header = None;
    let mut last_no = begin_no;
    for (no, line) in lines.by_ref() {
        last_no = no;
        if line.trim().is_empty() || (is_comment(line) && !is_lrs_header(line)) {
            continue;
        }
        header = Some((no, line));
        break;
    }
    let Some((hno, hline)) = header else {
        return Err(ParseError::at(
            last_no,
            ErrorKind::BadHeader {
                reason: "the file ends after `begin`; expected `m n numtype`".into(),
            },
        ));
    };
    let tokens: Vec<&str> = hline.split_ascii_whitespace().collect();
    if tokens.len() != 3 {
        return Err(ParseError::at(
            hno,
            ErrorKind::BadHeader {
                reason: format!(
                    "expected `m n numtype` (3 words) on this line, found {} word{}",
                    tokens.len(),
                    if tokens.len() == 1 { "" } else { "s" }
                ),
            },
        ));
    }
    // `None`: lrs's `*****`, rows counted until `end`
    let m = if is_lrs_header(hline) {
        None
    } else {
        Some(parse_count(
            tokens[0],
            "m (the row count)",
            hno,
            limits.max_rows,
            false,
            true,
        )?)
    };
    let n = parse_count(
        tokens[1],
        "n (the column count)",
        hno,
        limits.max_columns,
        false,
        true,
    )?;
    if n < 2 {
        return Err(ParseError::at(hno, ErrorKind::TooFewColumns { n }));
    }
    let numtype = tokens[2];
    if !is_numtype(numtype) {
        return Err(ParseError::at(
            hno,
            ErrorKind::UnknownNumtype {
                numtype: snippet(numtype, 40),
            },
        ));
    }

    // Linearity: the indices now, their range against m (or, for `*****`, against the
    // rows found, after reading them).
    let bound = m.unwrap_or(limits.max_rows);
    let mut linearity = match &linearity_line {
        Some((lno, toks)) => parse_linearity(*lno, toks, bound)?,
        None => Vec::new(),
    };
    for (lno, toks) in &more_linearity {
        if parse_linearity(*lno, toks, bound)? != linearity {
            return Err(second_linearity(*lno));
        }
    }

    // Rows: as cddlib, a stream of numbers regardless of line breaks, `n` to a row, up to
    // `end`. A row's line is the line of its first entry; an error names the line of the
    // token where it is found (for a short last row, the line of `end`).
    let mut gens: Vec<Generator<Q>> = Vec::new();
    let mut ineqs: Vec<Inequality<Q>> = Vec::new();
    let mut row_lines: Vec<usize> = Vec::new();
    let mut entries: Vec<Q> = Vec::with_capacity(n);
    let mut ended = false;
    'lines: for (no, line) in lines.by_ref() {
        last_no = no;
        if is_comment(line) {
            continue;
        }
        for tok in line.split_ascii_whitespace() {
            let row = gens.len() + ineqs.len(); // rows completed; row_lines may hold one more
            if tok.eq_ignore_ascii_case("end") {
                if !entries.is_empty() {
                    return Err(short_row(no, row, row_lines[row], n, entries.len(), false));
                }
                if let Some(m) = m.filter(|&m| row < m) {
                    return Err(ParseError::at(
                        no,
                        ErrorKind::TooFewRows {
                            expected: m,
                            got: row,
                            at_eof: false,
                        },
                    ));
                }
                ended = true;
                break 'lines;
            }
            if entries.is_empty() {
                match m {
                    Some(m) if row == m => {
                        return Err(ParseError::at(no, ErrorKind::TooManyRows { expected: m }))
                    }
                    None if row == limits.max_rows => {
                        return Err(ParseError::at(
                            no,
                            ErrorKind::LimitExceeded {
                                what: "the number of rows (counted until `end`)",
                                value: (row + 1).to_string(),
                                limit: limits.max_rows,
                            },
                        ))
                    }
                    _ => row_lines.push(no),
                }
            }
            let entry = entries.len();
            let x = match short_ratio(tok, limits.number.max_digits) {
                Some((p, q)) => Q::from_i128_ratio(p, q),
                None => parse_number_with::<Q>(tok, &limits.number).map_err(|error| {
                    ParseError::at(no, ErrorKind::BadNumber { row, entry, error })
                })?,
            };
            entries.push(x);
            if entries.len() < n {
                continue;
            }
            let start = row_lines[row];
            let mut rest = entries.split_off(1);
            let lead = entries.pop().unwrap_or_else(Q::zero);
            match kind {
                Kind::V => match lead.sign() {
                    Ordering::Equal => gens.push(Generator::Ray(rest)),
                    Ordering::Greater => {
                        if linearity.binary_search(&row).is_ok() {
                            return Err(ParseError::at(start, ErrorKind::LinearityPoint { row }));
                        }
                        if lead != Q::one() {
                            rest = rest.iter().map(|x| x.div(&lead)).collect();
                        }
                        gens.push(Generator::Point(rest));
                    }
                    Ordering::Less => {
                        return Err(ParseError::at(
                            start,
                            ErrorKind::NegativeLeadingEntry { row },
                        ))
                    }
                },
                Kind::H => ineqs.push(Inequality {
                    a: rest.iter().map(|c| c.neg()).collect(),
                    b: lead,
                }),
            }
        }
    }
    let got = gens.len() + ineqs.len();
    if !ended {
        if !entries.is_empty() {
            return Err(short_row(
                last_no,
                got,
                row_lines[got],
                n,
                entries.len(),
                true,
            ));
        }
        if let Some(m) = m.filter(|&m| got < m) {
            return Err(ParseError::at(
                last_no,
                ErrorKind::TooFewRows {
                    expected: m,
                    got,
                    at_eof: true,
                },
            ));
        }
        return Err(ParseError::at(last_no, ErrorKind::MissingEnd));
    }
    // options after `end`, as cddlib and lrs read them
    for (no, line) in lines {
        if is_comment(line) {
            continue;
        }
        let Some(w) = first_word(line) else { continue };
        if is_linearity_word(w) {
            let toks: Vec<&str> = line.split_ascii_whitespace().skip(1).collect();
            let listed = parse_linearity(no, &toks, got)?;
            if linearity_line.is_some() {
                if listed != linearity {
                    return Err(second_linearity(no));
                }
                continue;
            }
            linearity = listed;
            if kind == Kind::V {
                if let Some(&row) = linearity
                    .iter()
                    .find(|&&r| matches!(gens[r], Generator::Point(_)))
                {
                    return Err(ParseError::at(
                        row_lines[row],
                        ErrorKind::LinearityPoint { row },
                    ));
                }
            }
            linearity_line = Some((no, toks));
        } else if w.eq_ignore_ascii_case("hull") && kind == Kind::H {
            return Err(ParseError::at(
                no,
                ErrorKind::BadOption {
                    reason: "`hull` after `end` makes cddlib read the rows as a V-representation (lrs ignores it there) but they are read as an H-representation here: write `V-representation` before `begin`, or remove `hull`".into(),
                },
            ));
        }
    }
    // lrs's `nonnegative`: the rows x_i ≥ 0 after the file's
    if let Some(no) = nonnegative {
        for i in 0..n - 1 {
            let mut a = vec![Q::zero(); n - 1];
            a[i] = Q::one().neg();
            ineqs.push(Inequality { a, b: Q::zero() });
            row_lines.push(no);
        }
    }
    if m.is_none() {
        if let (Some((lno, _)), Some(&last)) = (&linearity_line, linearity.last()) {
            if last >= got {
                return Err(ParseError::at(
                    *lno,
                    ErrorKind::LinearityOutOfRange {
                        index: (last + 1).to_string(),
                        m: got,
                    },
                ));
            }
        }
    }
    Ok(Parsed {
        file: "<input>".to_string(),
        dim: n - 1,
        rows: match kind {
            Kind::V => Rows::Generators(gens),
            Kind::H => Rows::Inequalities(ineqs),
        },
        lines: row_lines,
        linearity,
    })
}
